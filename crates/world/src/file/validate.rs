//! Validation of a raw world file into a [`World`], section by section; every error keeps its position.

use super::*;

pub(super) struct Validator<'t> {
    pub(super) file: FileId,
    pub(super) text: &'t str,
    pub(super) diags: Vec<Diagnostic>,
    /// Named values, resolved first: any number may be written as a value's name.
    pub(super) values: Vec<(String, f64, Option<Dim>)>,
    pub(super) seed: u64,
}

impl Validator<'_> {
    pub(super) fn at(&self, loc: &Location) -> Option<Span> {
        (*loc != Location::UNKNOWN).then(|| span_of(self.file, self.text, loc))
    }

    pub(super) fn err(&mut self, loc: &Location, code: Code, msg: String, help: &str) {
        let mut d = Diagnostic::error(code, msg).help(help);
        match self.at(loc) {
            Some(span) => d = d.label(span, "here"),
            None => d.message.push_str(" (the value comes from `--set`)"),
        }
        self.diags.push(d);
    }

    /// An x-y offset in polar form: `distance` along `direction` (an angle from x,
    /// 0 when absent); `what` names the key in diagnostics (`block.error`).
    pub(super) fn polar(
        &mut self,
        distance: &Num,
        direction: Option<&Num>,
        what: &str,
    ) -> Vector3<f64> {
        let d = self.num(distance, Dim::LENGTH, &format!("{what}.distance"));
        let a = direction.map_or(0.0, |a| {
            self.num(a, Dim::ANGLE, &format!("{what}.direction"))
        });
        Vector3::new(d * a.cos(), d * a.sin(), 0.0)
    }

    /// A number of the given dimension; a bare number is SI.
    pub(super) fn num(&mut self, n: &Num, dim: Dim, what: &str) -> f64 {
        let named = match &n.value {
            RawNum::Text(t) => self.values.iter().find(|(k, ..)| k == t.trim()),
            RawNum::Num(_) => None,
        };
        let (value, given) = match (&n.value, named) {
            (_, Some((_, v, d))) => (*v, *d),
            (RawNum::Num(v), None) => (*v, None),
            (RawNum::Text(t), None) => match parse_quantity(t) {
                Ok(q) => q,
                Err(why) => {
                    self.err(
                        &n.referenced,
                        Code::WorldValue,
                        format!("{what}: {why}"),
                        "write a number, or a string with a unit: `\"4 cm\"`",
                    );
                    return 0.0;
                }
            },
        };
        if let Some(g) = given.filter(|g| *g != dim) {
            self.err(
                &n.referenced,
                Code::Dimension,
                format!("{what} is {}, given {}", dim.describe(), g.describe()),
                "use a unit of the right dimension",
            );
            return 0.0;
        }
        if !value.is_finite() {
            self.err(
                &n.referenced,
                Code::NotFinite,
                format!("{what} is not a finite number"),
                "NaN and infinity are not physical values",
            );
            return 0.0;
        }
        value
    }

    pub(super) fn positive(&mut self, n: &Option<Num>, dim: Dim, what: &str, default: f64) -> f64 {
        let Some(n) = n else { return default };
        let v = self.num(n, dim, what);
        if v <= 0.0 && self.diags.is_empty() {
            self.err(
                &n.referenced,
                Code::NotPositive,
                format!("{what} must be greater than zero, not {v}"),
                "give a positive value",
            );
        }
        v
    }

    pub(super) fn vec3(
        &mut self,
        v: &Option<Vec3>,
        dim: Dim,
        what: &str,
        default: Vector3<f64>,
    ) -> Vector3<f64> {
        let Some(v) = v else { return default };
        if v.value.len() != 3 {
            self.err(
                &v.referenced,
                Code::VectorSize,
                format!("{what} has {} elements, not 3", v.value.len()),
                "write `[x, y, z]`",
            );
            return default;
        }
        let mut out = Vector3::zeros();
        for (i, raw) in v.value.iter().enumerate() {
            let n = Spanned::new(raw.clone(), v.referenced, v.defined);
            out[i] = self.num(&n, dim, what);
        }
        out
    }

    pub(super) fn world(&mut self, raw: WorldFile) -> World {
        self.resolve_values(&raw);
        let r = &raw.robot;
        let robot = self.robot(r);
        // Objects: names to indices first, so that parents may come after their children.
        let index: IndexMap<&str, usize> = raw
            .objects
            .keys()
            .enumerate()
            .map(|(i, k)| (k.as_str(), i))
            .collect();
        let objects = self.objects(&raw, &index);
        let ee = match &r.ee {
            Some(e) => match index.get(e.value.as_str()) {
                Some(&i) => Some(i),
                None => {
                    self.err(
                        &e.referenced,
                        Code::MissingEe,
                        format!(
                            "the end effector `{}` is not an object of this world",
                            e.value
                        ),
                        "name the object the motion generator drives",
                    );
                    None
                }
            },
            None => None,
        };
        let script = self.script(&raw, &index);
        let mut joints = Vec::new();
        for j in &raw.joints {
            if let Some(joint) = self.joint(&j.value, &index, &objects) {
                joints.push(joint);
            }
        }
        let goal = raw.goal.as_ref().and_then(|g| self.goal(&g.value, &index));
        let mut monitors = Vec::new();
        for (name, pair) in &raw.contacts {
            if let Some(m) = self.monitor(name, pair, &index, &objects) {
                monitors.push(m);
            }
        }
        if self.diags.is_empty() {
            self.errors_move_something(&raw, &objects, goal.as_ref());
        }
        let values = self
            .values
            .iter()
            .map(|(k, v, _)| (k.clone(), *v))
            .collect();
        let mut world = World::new(objects, robot, ee, script, values);
        world.robot_span = Some(self.robot_block());
        world.joints = joints;
        world.goal = goal;
        world.monitors = monitors;
        world
    }

    /// The top-level `robot:` key, or the file's start when it has none: where a
    /// key missing from the block (`ee`) is reported.
    fn robot_block(&self) -> Span {
        let mut start = 0;
        for line in self.text.split_inclusive('\n') {
            let key = line.strip_prefix("robot").map(str::trim_start);
            if key.is_some_and(|k| k.starts_with(':')) {
                return Span::new(self.file, start, start + "robot".len());
            }
            start += line.len();
        }
        Span::new(self.file, 0, 0)
    }

    /// A perception error moves only what the physics or the referee reads: a body
    /// at or below the object, or the goal's target. Anywhere else (`--set
    /// hole.error.position.x=1mm` on a frame without a body) it would change nothing.
    fn errors_move_something(&mut self, raw: &WorldFile, objects: &[Object], goal: Option<&Goal>) {
        // What an error moves: an object that is, or contains, a body or the goal's target.
        let mut carries = vec![false; objects.len()];
        for (i, o) in objects.iter().enumerate() {
            if o.body.is_some() || goal.is_some_and(|g| g.target == i) {
                let mut at = Some(i);
                // Parents form a tree here (cycles were refused): at most n steps.
                for _ in 0..objects.len() {
                    let Some(a) = at else { break };
                    carries[a] = true;
                    at = objects[a].parent;
                }
            }
        }
        for (i, o) in objects.iter().enumerate() {
            let moved = o.error.position.norm() > 0.0 || o.error.orientation.angle() > 0.0;
            if !moved || carries[i] {
                continue;
            }
            let def = &raw.objects[i];
            let loc = def
                .value
                .error
                .as_ref()
                .and_then(|e| e.position.as_ref().or(e.orientation.as_ref()))
                .map_or(def.referenced, |v| v.referenced);
            // The nearest ancestor with a body is where the error was likely meant.
            let mut at = o.parent;
            let mut near = String::new();
            for _ in 0..objects.len() {
                let Some(a) = at else { break };
                if objects[a].body.is_some() {
                    near = format!("; e.g. on `{}`, which contains it", objects[a].name);
                    break;
                }
                at = objects[a].parent;
            }
            self.err(
                &loc,
                Code::ErrorMovesNothing,
                format!(
                    "`{}`'s perception error moves nothing: neither it nor anything it contains has a body or is the goal's target",
                    o.name
                ),
                &format!("put the error on an object whose body the physics moves{near}"),
            );
        }
    }
}
