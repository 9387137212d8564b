//! The world file: its YAML schema, `--set` overrides, and validation into a [`World`].
//!
//! Every value keeps the location it was written at, so that each error names
//! the file, line and column. Numbers are SI, or strings with a unit (`"4 cm"`).

use indexmap::IndexMap;
use nalgebra::{UnitQuaternion, Vector3};
use serde::Deserialize;
use serde_saphyr::{Location, Spanned};

use crate::*;
use ebt_lang::diag::{Diagnostic, FileId, SourceMap, Span};
use ebt_lang::units::{self, Dim};

/// A number as written: SI, or a string with a unit.
#[derive(Deserialize, Debug, Clone)]
#[serde(untagged)]
pub enum RawNum {
    Num(f64),
    Text(String),
}

impl RawNum {
    fn as_text(&self) -> Option<&str> {
        match self {
            RawNum::Text(t) => Some(t),
            RawNum::Num(_) => None,
        }
    }
}

type Num = Spanned<RawNum>;
type Vec3 = Spanned<Vec<RawNum>>;

#[derive(Deserialize, Debug, Default)]
#[serde(deny_unknown_fields)]
struct WorldFile {
    #[serde(default)]
    robot: RobotDef,
    #[serde(default)]
    objects: IndexMap<String, Spanned<ObjectDef>>,
    #[serde(default)]
    script: Vec<Spanned<EventDef>>,
    /// Named values the physics reads (e.g. `misalignment`), overridable with `--set`.
    #[serde(default)]
    values: IndexMap<String, Num>,
    /// Values drawn from the run's seed: `name: { uniform: [lo, hi] }`.
    #[serde(default)]
    random: IndexMap<String, Spanned<RandomDef>>,
    #[serde(default)]
    joints: Vec<Spanned<JointDef>>,
    /// What success means physically: the end effector's true pose at a target's.
    goal: Option<Spanned<GoalDef>>,
    /// Named pairs of bodies whose contact a run records (`rod_strike: [rod, block]`).
    #[serde(default)]
    contacts: IndexMap<String, Spanned<Vec<Spanned<String>>>>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct RandomDef {
    uniform: Vec3,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct GoalDef {
    target: Spanned<String>,
    depth: Option<Num>,
    radial: Option<Num>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct JointDef {
    kind: Spanned<String>,
    parent: Spanned<String>,
    child: Spanned<String>,
    anchor: Option<Vec3>,
    axis: Option<Vec3>,
    friction: Option<Num>,
    swing: Option<Num>,
    phase: Option<Num>,
}

#[derive(Deserialize, Debug, Default)]
#[serde(deny_unknown_fields)]
struct RobotDef {
    ee: Option<Spanned<String>>,
    mass: Option<Num>,
    inertia: Option<Num>,
    v_max: Option<Num>,
    a_max: Option<Num>,
    omega_max: Option<Num>,
    alpha_max: Option<Num>,
    stiffness: Option<Vec3>,
    angular_stiffness: Option<Vec3>,
    tick_rate: Option<Num>,
    controller_rate: Option<Num>,
    settle_speed: Option<Num>,
    settle_time: Option<Num>,
    max_time: Option<Num>,
    tolerance: Option<Num>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct ObjectDef {
    id: Spanned<i64>,
    #[serde(rename = "type")]
    ty: String,
    label: Option<String>,
    parent: Option<Spanned<String>>,
    relation: Option<Spanned<String>>,
    position: Option<Vec3>,
    orientation: Option<Vec3>,
    size: Option<Vec3>,
    body: Option<Spanned<BodyDef>>,
    #[serde(default)]
    properties: IndexMap<String, Spanned<PropDef>>,
    error: Option<ErrorDef>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct ErrorDef {
    position: Option<Vec3>,
    orientation: Option<Vec3>,
    /// An x-y offset in polar form, added to `position`.
    distance: Option<Num>,
    direction: Option<Num>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct BodyDef {
    kind: Spanned<String>,
    shape: Option<Spanned<String>>,
    mass: Option<Num>,
    friction: Option<Num>,
    radius: Option<Num>,
    height: Option<Num>,
    chamfer: Option<Num>,
    edge_radius: Option<Num>,
    segments: Option<Num>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(untagged)]
enum PropDef {
    Bool(bool),
    Num(f64),
    Text(String),
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct EventDef {
    at: Num,
    #[serde(rename = "for")]
    duration: Option<Num>,
    force: Option<Vec3>,
    torque: Option<Vec3>,
    object: Option<Spanned<String>>,
    property: Option<String>,
    value: Option<Num>,
}

/// Loads, overrides and validates a world file, drawing its random values from
/// `seed`; errors carry the file's positions.
pub fn load(
    path: &std::path::Path,
    sets: &[String],
    seed: u64,
    sources: &mut SourceMap,
) -> Result<World, Vec<Diagnostic>> {
    let name = path.display().to_string();
    let bytes = match std::fs::read(path) {
        Ok(b) => b,
        Err(e) => {
            return Err(vec![Diagnostic::error(
                "unreadable",
                format!("cannot read `{name}`: {e}"),
            )]);
        }
    };
    let text = match String::from_utf8(bytes) {
        Ok(t) => t,
        Err(_) => {
            return Err(vec![
                Diagnostic::error("not-utf8", format!("`{name}` is not UTF-8 text"))
                    .help("a world file is YAML text"),
            ]);
        }
    };
    let file = sources.add(name, text.clone().into());
    parse_seeded(file, &text, sets, seed)
}

/// Parses world text registered as `file`, with seed 0.
pub fn parse(file: FileId, text: &str, sets: &[String]) -> Result<World, Vec<Diagnostic>> {
    parse_seeded(file, text, sets, 0)
}

/// Parses world text registered as `file`, drawing its random values from `seed`.
pub fn parse_seeded(
    file: FileId,
    text: &str,
    sets: &[String],
    seed: u64,
) -> Result<World, Vec<Diagnostic>> {
    let mut raw: WorldFile = if text.trim().is_empty() {
        WorldFile::default()
    } else {
        serde_saphyr::from_str(text).map_err(|e| vec![yaml_error(file, text, &e)])?
    };
    let mut diags = Vec::new();
    for s in sets {
        if let Err(d) = apply_set(&mut raw, s) {
            diags.push(d);
        }
    }
    if !diags.is_empty() {
        return Err(diags);
    }
    let mut v = Validator {
        file,
        text,
        diags: Vec::new(),
        values: Vec::new(),
        seed,
    };
    let world = v.world(raw);
    if v.diags.is_empty() {
        Ok(world)
    } else {
        Err(v.diags)
    }
}

fn yaml_error(file: FileId, text: &str, e: &serde_saphyr::Error) -> Diagnostic {
    use serde_saphyr::MessageFormatter;
    let message = serde_saphyr::UserMessageFormatter
        .format_message(e)
        .into_owned();
    let mut d = Diagnostic::error("world-file", message.clone());
    if let Some(loc) = e.location() {
        let at = span_of(file, text, &loc);
        d = d.label(at, "here");
    }
    if message.contains("unknown field") {
        d = d.help("see docs/world.md for the keys a world file may have");
    }
    d
}

/// Our span of a YAML location: its byte range, or the line and column when no range is known.
fn span_of(file: FileId, text: &str, loc: &Location) -> Span {
    let sp = loc.span();
    if let (Some(start), Some(len)) = (sp.byte_offset(), sp.byte_len()) {
        let start = (start as usize).min(text.len());
        return Span::new(file, start, (start + len.max(1) as usize).min(text.len()));
    }
    let (line, col) = (loc.line() as usize, loc.column() as usize);
    let start: usize = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1))
        .map(str::len)
        .sum();
    let start = (start + col.saturating_sub(1)).min(text.len());
    Span::new(file, start, (start + 1).min(text.len()))
}

/// Reads `4 cm`, `1.5mm`, `0.2` or `90deg` into SI and its dimension (`None` for a bare number).
pub fn parse_quantity(text: &str) -> Result<(f64, Option<Dim>), String> {
    let t = text.trim();
    let split = t
        .char_indices()
        .find(|&(i, c)| {
            !(c.is_ascii_digit()
                || c == '.'
                || c == '-'
                || c == '+'
                || ((c == 'e' || c == 'E')
                    && i > 0
                    && t[i + 1..].starts_with(|d: char| d.is_ascii_digit() || d == '-')))
        })
        .map_or(t.len(), |(i, _)| i);
    let number: f64 = t[..split]
        .parse()
        .map_err(|_| format!("`{t}` is not a number"))?;
    let unit = t[split..].trim();
    if unit.is_empty() {
        return Ok((number, None));
    }
    let (factor, dim) =
        units::parse_unit(unit).map_err(|e| format!("unknown unit `{}`", e.word))?;
    Ok((number * factor, Some(dim)))
}

/// `--set KEY=VALUE`: `robot.FIELD`, `OBJECT.FIELD[.x|y|z]` (position, orientation, size,
/// error.position, error.orientation, body.FIELD, id), `values.NAME` or a bare value name.
fn apply_set(raw: &mut WorldFile, set: &str) -> Result<(), Diagnostic> {
    let bad =
        |why: String| Diagnostic::error("bad-set", format!("cannot apply `--set {set}`: {why}"));
    let (key, value) = set.split_once('=').ok_or_else(|| {
        bad("expected KEY=VALUE".into())
            .help("e.g. `--set robot.mass=2` or `--set hole.error.position.x=1.5mm`")
    })?;
    let value = RawNum::Text(value.trim().to_string());
    let parts: Vec<&str> = key.trim().split('.').collect();
    let here = || Location::UNKNOWN;
    let num = |v: &RawNum| Spanned::new(v.clone(), here(), here());
    let set_vec = |slot: &mut Option<Vec3>, axis: Option<&str>| -> Result<(), String> {
        match axis {
            None => {
                // A whole vector as `[x, y, z]` with an optional unit after it.
                let RawNum::Text(t) = &value else {
                    unreachable!()
                };
                let (body, unit) = match t.rsplit_once(']') {
                    Some((b, u)) => (b.trim_start_matches('['), u.trim()),
                    None => return Err("a vector is written `[x, y, z]`".into()),
                };
                let items: Vec<RawNum> = body
                    .split(',')
                    .map(|x| RawNum::Text(format!("{}{unit}", x.trim())))
                    .collect();
                *slot = Some(Spanned::new(items, here(), here()));
                Ok(())
            }
            Some(a) => {
                let i = ebt_lang::params::axis_index(a)
                    .ok_or_else(|| format!("unknown axis `{a}`"))? as usize;
                let v = slot
                    .get_or_insert_with(|| Spanned::new(vec![RawNum::Num(0.0); 3], here(), here()));
                if v.value.len() != 3 {
                    return Err("the vector does not have 3 elements".into());
                }
                v.value[i] = value.clone();
                Ok(())
            }
        }
    };
    let result: Result<(), String> = match parts.as_slice() {
        ["values", name] | [name] if !raw.objects.contains_key(*name) && *name != "robot" => {
            // A random value set from the command line is drawn no more.
            if raw.values.contains_key(*name) || raw.random.shift_remove(*name).is_some() {
                raw.values.insert(name.to_string(), num(&value));
                Ok(())
            } else {
                let names = raw
                    .values
                    .keys()
                    .chain(raw.random.keys())
                    .map(|k| k.as_str());
                Err(match ebt_lang::suggest::did_you_mean(name, names) {
                    Some(near) => format!("the world has no value `{name}`; {near}"),
                    None => format!("the world has no value or object `{name}`"),
                })
            }
        }
        ["robot", field, rest @ ..] => {
            let r = &mut raw.robot;
            let slot = match *field {
                "mass" => Some(&mut r.mass),
                "inertia" => Some(&mut r.inertia),
                "v_max" => Some(&mut r.v_max),
                "a_max" => Some(&mut r.a_max),
                "omega_max" => Some(&mut r.omega_max),
                "alpha_max" => Some(&mut r.alpha_max),
                "tick_rate" => Some(&mut r.tick_rate),
                "controller_rate" => Some(&mut r.controller_rate),
                "settle_speed" => Some(&mut r.settle_speed),
                "settle_time" => Some(&mut r.settle_time),
                "max_time" => Some(&mut r.max_time),
                "tolerance" => Some(&mut r.tolerance),
                _ => None,
            };
            match (slot, *field, rest) {
                (Some(slot), _, []) => {
                    *slot = Some(num(&value));
                    Ok(())
                }
                (None, "stiffness", r2) => set_vec(&mut r.stiffness, r2.first().copied()),
                (None, "angular_stiffness", r2) => {
                    set_vec(&mut r.angular_stiffness, r2.first().copied())
                }
                _ => Err(format!(
                    "the robot has no numeric setting `{}`",
                    parts[1..].join(".")
                )),
            }
        }
        [object, field, rest @ ..] => match raw.objects.get_mut(*object) {
            None => Err(format!("there is no object `{object}`")),
            Some(o) => {
                let o = &mut o.value;
                match (*field, rest) {
                    ("id", []) => {
                        match value.as_text().and_then(|t| t.trim().parse::<i64>().ok()) {
                            Some(id) => {
                                o.id.value = id;
                                Ok(())
                            }
                            None => Err("an id is a whole number".into()),
                        }
                    }
                    ("position", r2) if r2.len() <= 1 => {
                        set_vec(&mut o.position, r2.first().copied())
                    }
                    ("orientation", r2) if r2.len() <= 1 => {
                        set_vec(&mut o.orientation, r2.first().copied())
                    }
                    ("size", r2) if r2.len() <= 1 => set_vec(&mut o.size, r2.first().copied()),
                    ("error", [what, r2 @ ..]) if r2.len() <= 1 => {
                        let e = o.error.get_or_insert(ErrorDef {
                            position: None,
                            orientation: None,
                            distance: None,
                            direction: None,
                        });
                        match *what {
                            "position" => set_vec(&mut e.position, r2.first().copied()),
                            "orientation" => set_vec(&mut e.orientation, r2.first().copied()),
                            _ => Err(format!(
                                "an error has a position and an orientation, not `{what}`"
                            )),
                        }
                    }
                    ("body", [what]) => match o.body.as_mut() {
                        None => Err(format!("`{object}` has no body")),
                        Some(b) => {
                            let b = &mut b.value;
                            let slot = match *what {
                                "mass" => &mut b.mass,
                                "friction" => &mut b.friction,
                                "radius" => &mut b.radius,
                                "height" => &mut b.height,
                                "chamfer" => &mut b.chamfer,
                                "edge_radius" => &mut b.edge_radius,
                                "segments" => &mut b.segments,
                                _ => {
                                    return Err(bad(format!(
                                        "a body has no numeric field `{what}`"
                                    )));
                                }
                            };
                            *slot = Some(num(&value));
                            Ok(())
                        }
                    },
                    _ => Err(format!(
                        "`{object}` has no numeric field `{}`",
                        parts[1..].join(".")
                    )),
                }
            }
        },
        _ => Err(format!("unknown key `{key}`")),
    };
    result.map_err(|why| bad(why).help("keys are `robot.FIELD`, `OBJECT.position.x`, `OBJECT.error.position.x`, `values.NAME`, ... (docs/world.md)"))
}

struct Validator<'t> {
    file: FileId,
    text: &'t str,
    diags: Vec<Diagnostic>,
    /// Named values, resolved first: any number may be written as a value's name.
    values: Vec<(String, f64, Option<Dim>)>,
    seed: u64,
}

impl Validator<'_> {
    fn at(&self, loc: &Location) -> Option<Span> {
        (*loc != Location::UNKNOWN).then(|| span_of(self.file, self.text, loc))
    }

    fn err(&mut self, loc: &Location, code: &'static str, msg: String, help: &str) {
        let mut d = Diagnostic::error(code, msg).help(help);
        match self.at(loc) {
            Some(span) => d = d.label(span, "here"),
            None => d.message.push_str(" (the value comes from `--set`)"),
        }
        self.diags.push(d);
    }

    /// A number of the given dimension; a bare number is SI.
    fn num(&mut self, n: &Num, dim: Dim, what: &str) -> f64 {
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
                        "world-value",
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
                "dimension",
                format!("{what} is {}, given {}", dim.describe(), g.describe()),
                "use a unit of the right dimension",
            );
            return 0.0;
        }
        if !value.is_finite() {
            self.err(
                &n.referenced,
                "not-finite",
                format!("{what} is not a finite number"),
                "NaN and infinity are not physical values",
            );
            return 0.0;
        }
        value
    }

    fn positive(&mut self, n: &Option<Num>, dim: Dim, what: &str, default: f64) -> f64 {
        let Some(n) = n else { return default };
        let v = self.num(n, dim, what);
        if v <= 0.0 && self.diags.is_empty() {
            self.err(
                &n.referenced,
                "not-positive",
                format!("{what} must be greater than zero, not {v}"),
                "give a positive value",
            );
        }
        v
    }

    fn vec3(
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
                "vector-size",
                format!("{what} has 3 elements, not {}", v.value.len()),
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

    fn world(&mut self, raw: WorldFile) -> World {
        self.resolve_values(&raw);
        let r = &raw.robot;
        let defaults = Robot::default();
        let mut robot = Robot {
            mass: self.positive(&r.mass, Dim::MASS, "robot.mass", defaults.mass),
            inertia: self.positive(
                &r.inertia,
                Dim([2, 1, 0, 0]),
                "robot.inertia",
                defaults.inertia,
            ),
            v_max: self.positive(&r.v_max, Dim::VELOCITY, "robot.v_max", defaults.v_max),
            a_max: self.positive(&r.a_max, Dim::ACCELERATION, "robot.a_max", defaults.a_max),
            omega_max: self.positive(
                &r.omega_max,
                Dim::ANGULAR_VELOCITY,
                "robot.omega_max",
                defaults.omega_max,
            ),
            alpha_max: self.positive(
                &r.alpha_max,
                Dim::ANGULAR_ACCELERATION,
                "robot.alpha_max",
                defaults.alpha_max,
            ),
            stiffness: self.vec3(
                &r.stiffness,
                Dim::STIFFNESS,
                "robot.stiffness",
                defaults.stiffness,
            ),
            angular_stiffness: self.vec3(
                &r.angular_stiffness,
                Dim::ANGULAR_STIFFNESS,
                "robot.angular_stiffness",
                defaults.angular_stiffness,
            ),
            tick_rate: self.positive(
                &r.tick_rate,
                Dim::FREQUENCY,
                "robot.tick_rate",
                defaults.tick_rate,
            ),
            controller_rate: self.positive(
                &r.controller_rate,
                Dim::FREQUENCY,
                "robot.controller_rate",
                defaults.controller_rate,
            ),
            settle_speed: self.positive(
                &r.settle_speed,
                Dim::VELOCITY,
                "robot.settle_speed",
                defaults.settle_speed,
            ),
            settle_time: match &r.settle_time {
                Some(n) => {
                    let t = self.num(n, Dim::TIME, "robot.settle_time");
                    if t < 0.0 {
                        self.err(
                            &n.referenced,
                            "not-positive",
                            format!("robot.settle_time must not be negative, not {t}"),
                            "0 s settles at the first slow tick",
                        );
                    }
                    t
                }
                None => defaults.settle_time,
            },
            max_time: self.positive(&r.max_time, Dim::TIME, "robot.max_time", defaults.max_time),
            tolerance: self.positive(
                &r.tolerance,
                Dim::LENGTH,
                "robot.tolerance",
                defaults.tolerance,
            ),
        };
        for (k, what, loc) in [
            (
                robot.stiffness,
                "robot.stiffness",
                r.stiffness.as_ref().map(|s| s.referenced),
            ),
            (
                robot.angular_stiffness,
                "robot.angular_stiffness",
                r.angular_stiffness.as_ref().map(|s| s.referenced),
            ),
        ] {
            if k.iter().any(|v| *v < 0.0) {
                self.err(
                    &loc.unwrap_or(Location::UNKNOWN),
                    "not-positive",
                    format!("{what} must not be negative"),
                    "stiffness is at least 0",
                );
            }
        }
        let ratio = robot.controller_rate / robot.tick_rate;
        if self.diags.is_empty() && (ratio < 1.0 || (ratio - ratio.round()).abs() > 1e-9) {
            let loc = r
                .controller_rate
                .as_ref()
                .or(r.tick_rate.as_ref())
                .map_or(Location::UNKNOWN, |n| n.referenced);
            self.err(
                &loc,
                "rates",
                format!(
                    "the controller rate ({} Hz) must be a whole multiple of the tick rate ({} Hz)",
                    robot.controller_rate, robot.tick_rate
                ),
                "e.g. a 1000 Hz controller under a 20 Hz tree",
            );
        }
        robot.controller_rate = robot.tick_rate * ratio.round().max(1.0);

        // Objects: names to indices first, so that parents may come after their children.
        let index: IndexMap<&str, usize> = raw
            .objects
            .keys()
            .enumerate()
            .map(|(i, k)| (k.as_str(), i))
            .collect();
        let mut objects = Vec::with_capacity(raw.objects.len());
        let mut ids: std::collections::HashMap<i64, &Location> = Default::default();
        for (name, def) in &raw.objects {
            let o = &def.value;
            if o.id.value < -1 {
                self.err(
                    &o.id.referenced,
                    "bad-id",
                    format!("object `{name}` has id {}", o.id.value),
                    "ids are -1 (abstract) or 0 and more",
                );
            } else if o.id.value >= 0 {
                if let Some(first) = ids.get(&o.id.value) {
                    let mut d = Diagnostic::error(
                        "duplicate-id",
                        format!("two objects have id {}", o.id.value),
                    )
                    .help("give each instantiated object its own id");
                    if let Some(s) = self.at(&o.id.referenced) {
                        d = d.label(s, "used again here");
                    }
                    if let Some(s) = self.at(first) {
                        d = d.label(s, "first used here");
                    }
                    self.diags.push(d);
                } else {
                    ids.insert(o.id.value, &o.id.referenced);
                }
            }
            let parent = match &o.parent {
                None => None,
                Some(p) => match index.get(p.value.as_str()) {
                    Some(&i) => Some(i),
                    None => {
                        let near =
                            ebt_lang::suggest::did_you_mean(&p.value, index.keys().copied());
                        self.err(
                            &p.referenced,
                            "missing-parent",
                            format!(
                                "`{name}`'s parent `{}` is not an object of this world",
                                p.value
                            ),
                            near.as_deref()
                                .unwrap_or("declare the parent under `objects:`"),
                        );
                        None
                    }
                },
            };
            let edge = match o.relation.as_ref().map(|r| r.value.as_str()) {
                None | Some("contain") => Edge::Contain,
                Some("hasA") => Edge::HasA,
                Some(other) => {
                    let loc = o.relation.as_ref().unwrap().referenced;
                    self.err(
                        &loc,
                        "bad-relation",
                        format!("`{other}` is not a scene-graph relation"),
                        "write `contain` or `hasA`",
                    );
                    Edge::Contain
                }
            };
            let size = self.vec3(
                &o.size,
                Dim::LENGTH,
                &format!("{name}.size"),
                Vector3::zeros(),
            );
            if let Some(given) = &o.size
                && size.iter().any(|s| *s <= 0.0)
                && self.diags.is_empty()
            {
                self.err(
                    &given.referenced,
                    "not-positive",
                    format!("`{name}`'s size must be positive on every axis"),
                    "sizes are full extents in metres",
                );
            }
            let position = self.vec3(
                &o.position,
                Dim::LENGTH,
                &format!("{name}.position"),
                Vector3::zeros(),
            );
            let rpy = self.vec3(
                &o.orientation,
                Dim::ANGLE,
                &format!("{name}.orientation"),
                Vector3::zeros(),
            );
            let (mut err_p, err_r) = match &o.error {
                None => (Vector3::zeros(), Vector3::zeros()),
                Some(e) => (
                    self.vec3(
                        &e.position,
                        Dim::LENGTH,
                        &format!("{name}.error.position"),
                        Vector3::zeros(),
                    ),
                    self.vec3(
                        &e.orientation,
                        Dim::ANGLE,
                        &format!("{name}.error.orientation"),
                        Vector3::zeros(),
                    ),
                ),
            };
            if let Some(e) = &o.error
                && let Some(d) = &e.distance
            {
                let d = self.num(d, Dim::LENGTH, &format!("{name}.error.distance"));
                let a = e.direction.as_ref().map_or(0.0, |a| {
                    self.num(a, Dim::ANGLE, &format!("{name}.error.direction"))
                });
                err_p += Vector3::new(d * a.cos(), d * a.sin(), 0.0);
            }
            let body = o.body.as_ref().map(|b| {
                let body = self.body(name, &b.value);
                if self.diags.is_empty() {
                    self.shape_fits(name, &body, &size, &b.referenced);
                }
                body
            });
            let properties = o
                .properties
                .iter()
                .map(|(k, v)| {
                    let value = match &v.value {
                        PropDef::Bool(b) => PropValue::Bool(*b),
                        PropDef::Num(n) => PropValue::Num(*n),
                        PropDef::Text(t) => match parse_quantity(t) {
                            Ok((n, _)) => PropValue::Num(n),
                            Err(_) => PropValue::Text(t.clone()),
                        },
                    };
                    if let PropValue::Num(n) = value
                        && !n.is_finite()
                    {
                        self.err(
                            &v.referenced,
                            "not-finite",
                            format!("property `{k}` of `{name}` is not finite"),
                            "NaN and infinity are not physical values",
                        );
                    }
                    (k.clone(), value)
                })
                .collect();
            objects.push(Object {
                name: name.clone(),
                id: o.id.value,
                ty: o.ty.clone(),
                label: o.label.clone().unwrap_or_else(|| name.clone()),
                parent,
                edge,
                pose: pose(position, rpy),
                error: pose(err_p, err_r),
                size,
                body,
                properties,
                span: self.at(&def.referenced),
            });
        }
        // Parents must form a tree: follow each chain, at most n steps.
        let n = objects.len();
        for start in 0..n {
            let mut at = objects[start].parent;
            let mut steps = 0;
            while let Some(p) = at {
                steps += 1;
                if p == start || steps > n {
                    let loc = raw.objects[start]
                        .value
                        .parent
                        .as_ref()
                        .map_or(Location::UNKNOWN, |p| p.referenced);
                    self.err(
                        &loc,
                        "parent-cycle",
                        format!("`{}` is its own ancestor", objects[start].name),
                        "the scene graph is a tree: follow the parents and break the loop",
                    );
                    break;
                }
                at = objects[p].parent;
            }
        }
        let ee = match &r.ee {
            Some(e) => match index.get(e.value.as_str()) {
                Some(&i) => Some(i),
                None => {
                    self.err(
                        &e.referenced,
                        "missing-ee",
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
        let mut script = Vec::new();
        for ev in &raw.script {
            let e = &ev.value;
            let at = self.num(&e.at, Dim::TIME, "script.at");
            let duration = e
                .duration
                .as_ref()
                .map_or(f64::INFINITY, |d| self.num(d, Dim::TIME, "script.for"));
            let what = match (&e.force, &e.torque, &e.object, &e.property, &e.value) {
                (f, t, None, None, None) if f.is_some() || t.is_some() => ScriptKind::Disturbance {
                    force: self.vec3(f, Dim::FORCE, "script.force", Vector3::zeros()),
                    torque: self.vec3(t, Dim::TORQUE, "script.torque", Vector3::zeros()),
                },
                (None, None, Some(o), Some(p), Some(v)) => {
                    match self.object_index(o, &index, "the script", "missing-object") {
                        Some(i) => {
                            let dim = ebt_lang::sensed::dimension(p).unwrap_or(Dim::NONE);
                            let value = match &v.value {
                                RawNum::Num(x) => *x,
                                RawNum::Text(_) => self.num(v, dim, "script.value"),
                            };
                            ScriptKind::Sensed {
                                object: i,
                                property: p.clone(),
                                value,
                            }
                        }
                        None => continue,
                    }
                }
                _ => {
                    self.err(&ev.referenced, "bad-event", "a script event is a disturbance (`force`/`torque`) or a sensed value (`object`, `property`, `value`)".into(), "e.g. `{ at: 3 s, for: 0.2 s, force: [0, 0, 15] }`");
                    continue;
                }
            };
            script.push(ScriptEvent {
                at,
                until: at + duration,
                what,
            });
        }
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
        let values = self
            .values
            .iter()
            .map(|(k, v, _)| (k.clone(), *v))
            .collect();
        let mut world = World::new(objects, robot, ee, script, values);
        world.joints = joints;
        world.goal = goal;
        world.monitors = monitors;
        world
    }

    /// The file's `values`, then its `random` ones drawn from the seed.
    fn resolve_values(&mut self, raw: &WorldFile) {
        for (k, v) in &raw.values {
            let (x, dim) = match &v.value {
                RawNum::Num(x) => (*x, None),
                RawNum::Text(t) => parse_quantity(t).unwrap_or_else(|_| {
                    self.err(
                        &v.referenced,
                        "world-value",
                        format!("value `{k}`: `{t}` is not a number"),
                        "write a number, or a string with a unit",
                    );
                    (0.0, None)
                }),
            };
            if !x.is_finite() {
                self.err(
                    &v.referenced,
                    "not-finite",
                    format!("value `{k}` is not finite"),
                    "NaN and infinity are not physical values",
                );
            }
            self.values.push((k.clone(), x, dim));
        }
        for (k, r) in &raw.random {
            let at = &r.value.uniform.referenced;
            if raw.values.contains_key(k) {
                self.err(
                    &r.referenced,
                    "duplicate-value",
                    format!("`{k}` is both a value and a random value"),
                    "keep one of the two",
                );
                continue;
            }
            let ends: Vec<Result<(f64, Option<Dim>), String>> = r
                .value
                .uniform
                .value
                .iter()
                .map(|n| match n {
                    RawNum::Num(x) => Ok((*x, None)),
                    RawNum::Text(t) => parse_quantity(t),
                })
                .collect();
            let (lo, hi, dim) = match ends.as_slice() {
                [Ok((lo, d1)), Ok((hi, d2))]
                    if lo.is_finite()
                        && hi.is_finite()
                        && lo <= hi
                        && (d1 == d2 || d1.is_none() || d2.is_none()) =>
                {
                    (*lo, *hi, d1.or(*d2))
                }
                _ => {
                    self.err(
                        at,
                        "bad-random",
                        format!("random value `{k}` needs `uniform: [low, high]` with finite low <= high of one dimension"),
                        "e.g. `direction: { uniform: [0 deg, 360 deg] }`",
                    );
                    continue;
                }
            };
            let x = lo + (hi - lo) * crate::random::unit(crate::random::named(self.seed, k));
            self.values.push((k.clone(), x, dim));
        }
    }

    /// The object `n` names; else an error under `code`, suggesting a near name.
    fn object_index(
        &mut self,
        n: &Spanned<String>,
        index: &IndexMap<&str, usize>,
        what: &str,
        code: &'static str,
    ) -> Option<usize> {
        let found = index.get(n.value.as_str()).copied();
        if found.is_none() {
            let near = ebt_lang::suggest::did_you_mean(&n.value, index.keys().copied());
            self.err(
                &n.referenced,
                code,
                format!("{what} names `{}`, which is not an object", n.value),
                near.as_deref().unwrap_or("name an object of this world"),
            );
        }
        found
    }

    fn goal(&mut self, g: &GoalDef, index: &IndexMap<&str, usize>) -> Option<Goal> {
        let target = self.object_index(&g.target, index, "the goal", "missing-object")?;
        let mm = 0.001;
        let depth = g
            .depth
            .as_ref()
            .map_or(mm, |d| self.num(d, Dim::LENGTH, "goal.depth"));
        let radial = g
            .radial
            .as_ref()
            .map_or(mm, |d| self.num(d, Dim::LENGTH, "goal.radial"));
        for (v, n) in [(depth, &g.depth), (radial, &g.radial)] {
            if v <= 0.0
                && let Some(n) = n
            {
                self.err(
                    &n.referenced,
                    "not-positive",
                    "a goal's tolerance must be greater than zero".into(),
                    "e.g. `depth: 1 mm`",
                );
            }
        }
        Some(Goal {
            target,
            depth,
            radial,
        })
    }

    fn monitor(
        &mut self,
        name: &str,
        pair: &Spanned<Vec<Spanned<String>>>,
        index: &IndexMap<&str, usize>,
        objects: &[Object],
    ) -> Option<Monitor> {
        let [a, b] = pair.value.as_slice() else {
            self.err(
                &pair.referenced,
                "bad-contact",
                format!(
                    "contact `{name}` names two objects, not {}",
                    pair.value.len()
                ),
                "e.g. `rod_strike: [rod, block]`",
            );
            return None;
        };
        let what = format!("contact `{name}`");
        let (a, b) = (
            self.object_index(a, index, &what, "missing-object"),
            self.object_index(b, index, &what, "missing-object"),
        );
        let (a, b) = (a?, b?);
        if objects[a].body.is_none() || objects[b].body.is_none() || a == b {
            self.err(
                &pair.referenced,
                "bad-contact",
                format!("contact `{name}` needs two different objects with bodies"),
                "regions have no body to touch",
            );
            return None;
        }
        Some(Monitor {
            name: name.to_string(),
            a,
            b,
        })
    }

    /// A joint between two objects with bodies; the child swings, so it must be dynamic.
    fn joint(
        &mut self,
        j: &JointDef,
        index: &IndexMap<&str, usize>,
        objects: &[Object],
    ) -> Option<Joint> {
        let kind = match j.kind.value.as_str() {
            "revolute" => JointKind::Revolute,
            "spherical" => JointKind::Spherical,
            other => {
                self.err(
                    &j.kind.referenced,
                    "bad-joint",
                    format!("`{other}` is not a joint kind"),
                    "write `revolute` or `spherical`",
                );
                return None;
            }
        };
        let end = |n: &Spanned<String>, this: &mut Self| -> Option<usize> {
            let i = this.object_index(n, index, "the joint", "joint-body")?;
            if objects[i].body.is_none() {
                this.err(
                    &n.referenced,
                    "joint-body",
                    format!("`{}` has no body to join", n.value),
                    "a joint connects two objects with a `body`",
                );
                return None;
            }
            Some(i)
        };
        let (parent, child) = (end(&j.parent, self), end(&j.child, self));
        let (parent, child) = (parent?, child?);
        if parent == child
            || objects[child]
                .body
                .as_ref()
                .is_some_and(|b| b.kind != BodyKind::Dynamic)
        {
            self.err(
                &j.child.referenced,
                "joint-body",
                format!(
                    "the joint's child `{}` must be a dynamic body other than its parent",
                    j.child.value
                ),
                "the child is the part that swings",
            );
            return None;
        }
        let anchor = self.vec3(&j.anchor, Dim::LENGTH, "joint.anchor", Vector3::zeros());
        let axis = self.vec3(&j.axis, Dim::NONE, "joint.axis", Vector3::x());
        if axis.norm() == 0.0 {
            self.err(
                &j.axis.as_ref().map_or(Location::UNKNOWN, |a| a.referenced),
                "joint-axis",
                "a joint's axis must not be zero".into(),
                "e.g. `axis: [1, 0, 0]`",
            );
            return None;
        }
        let friction = j
            .friction
            .as_ref()
            .map_or(0.0, |f| self.num(f, Dim([2, 1, -1, -1]), "joint.friction"));
        let swing = j
            .swing
            .as_ref()
            .map_or(0.0, |a| self.num(a, Dim::ANGLE, "joint.swing"));
        let phase = j
            .phase
            .as_ref()
            .map_or(0.0, |a| self.num(a, Dim::ANGLE, "joint.phase"));
        if swing.abs() > std::f64::consts::PI
            && let Some(n) = &j.swing
        {
            self.err(
                &n.referenced,
                "bad-joint",
                format!("a swing of {swing:.3} rad is more than a half turn"),
                "a swing's amplitude is at most pi rad (180 deg)",
            );
        }
        Some(Joint {
            kind,
            parent,
            child,
            anchor,
            axis: axis.normalize(),
            friction,
            swing,
            phase,
        })
    }

    /// A body's dimensions must be physical and fit its object's box: caught here,
    /// with a position, rather than by the runtime.
    fn shape_fits(&mut self, name: &str, b: &Body, size: &Vector3<f64>, at: &Location) {
        let bad = |this: &mut Self, why: String, help: &str| {
            this.err(at, "bad-shape", format!("`{name}`'s body: {why}"), help);
        };
        for (what, v, strict) in [
            ("radius", b.radius, true),
            ("height", b.height, true),
            ("chamfer", b.chamfer, false),
            ("edge_radius", b.edge_radius, false),
        ] {
            if let Some(v) = v
                && (v < 0.0 || (strict && v == 0.0))
            {
                let must = if strict { "positive" } else { "at least 0" };
                return bad(
                    self,
                    format!("{what} is {v} m"),
                    &format!("a {what} is {must}"),
                );
            }
        }
        if b.friction < 0.0 {
            return bad(
                self,
                format!("friction is {}", b.friction),
                "a friction coefficient is at least 0",
            );
        }
        let half = size / 2.0;
        let radius = b.radius.unwrap_or(half.x.min(half.y));
        let height = b.height.unwrap_or(size.z);
        match b.shape {
            Shape::Bore => {
                let chamfer = b.chamfer.unwrap_or(0.0);
                if size.iter().any(|s| *s <= 0.0) {
                    bad(
                        self,
                        "a bore needs its block's `size`".into(),
                        "e.g. `size: [0.2, 0.2, 0.1]`",
                    );
                } else if radius + chamfer >= half.x.min(half.y)
                    || height > size.z
                    || height <= chamfer
                {
                    bad(
                        self,
                        format!(
                            "the bore (radius {}, chamfer {}, depth {}) does not fit the block ({} x {} x {})",
                            length(radius),
                            length(chamfer),
                            length(height),
                            length(size.x),
                            length(size.y),
                            length(size.z)
                        ),
                        "the hole with its chamfer must leave wall around it, and be no deeper than the block",
                    );
                }
            }
            Shape::Cylinder => {
                let e = b.edge_radius.unwrap_or(0.0);
                if e > 0.0 && (e >= radius || 2.0 * e >= height) {
                    bad(
                        self,
                        format!(
                            "the edge radius {} does not fit the radius {} and height {}",
                            length(e),
                            length(radius),
                            length(height)
                        ),
                        "an edge radius is smaller than the radius and half the height",
                    );
                }
            }
            Shape::Box if size.iter().any(|s| *s <= 0.0) => bad(
                self,
                "a box needs a positive `size` on every axis".into(),
                "e.g. `size: [0.1, 0.1, 0.05]`",
            ),
            Shape::Box | Shape::Sphere | Shape::Capsule => {}
        }
        if matches!(b.shape, Shape::Sphere | Shape::Cylinder | Shape::Capsule)
            && (radius <= 0.0 || (b.shape != Shape::Sphere && height <= 0.0))
        {
            bad(
                self,
                "its radius and height come from `size` when not given, and are not positive"
                    .into(),
                "give `radius` and `height`, or the object a `size`",
            );
        }
    }

    fn body(&mut self, name: &str, b: &BodyDef) -> Body {
        let kind = match b.kind.value.as_str() {
            "fixed" => BodyKind::Fixed,
            "dynamic" => BodyKind::Dynamic,
            other => {
                self.err(
                    &b.kind.referenced,
                    "bad-body",
                    format!("`{name}`'s body kind `{other}` is unknown"),
                    "write `fixed` or `dynamic`",
                );
                BodyKind::Fixed
            }
        };
        let shape = match b.shape.as_ref().map(|s| s.value.as_str()) {
            None | Some("box") => Shape::Box,
            Some("sphere") => Shape::Sphere,
            Some("cylinder") => Shape::Cylinder,
            Some("capsule") => Shape::Capsule,
            Some("bore") => Shape::Bore,
            Some(other) => {
                self.err(
                    &b.shape.as_ref().unwrap().referenced,
                    "bad-shape",
                    format!("`{name}`'s shape `{other}` is unknown"),
                    "shapes: box, sphere, cylinder, capsule, bore",
                );
                Shape::Box
            }
        };
        let mass = b
            .mass
            .as_ref()
            .map(|m| self.num(m, Dim::MASS, &format!("{name}.body.mass")));
        if let (Some(m), Some(def)) = (mass, &b.mass)
            && m <= 0.0
            && self.diags.is_empty()
        {
            self.err(
                &def.referenced,
                "not-positive",
                format!("`{name}`'s mass must be greater than zero"),
                "a body has a positive mass",
            );
        }
        Body {
            kind,
            shape,
            mass: mass.unwrap_or(1.0),
            friction: b
                .friction
                .as_ref()
                .map_or(0.5, |f| self.num(f, Dim::NONE, "friction")),
            radius: b
                .radius
                .as_ref()
                .map(|r| self.num(r, Dim::LENGTH, "radius")),
            height: b
                .height
                .as_ref()
                .map(|h| self.num(h, Dim::LENGTH, "height")),
            chamfer: b
                .chamfer
                .as_ref()
                .map(|h| self.num(h, Dim::LENGTH, "chamfer")),
            edge_radius: b
                .edge_radius
                .as_ref()
                .map(|h| self.num(h, Dim::LENGTH, "edge_radius")),
            segments: b.segments.as_ref().and_then(|n| {
                let v = self.num(n, Dim::NONE, "segments");
                if v.fract() == 0.0 && (8.0..=256.0).contains(&v) {
                    Some(v as usize)
                } else {
                    self.err(
                        &n.referenced,
                        "bad-shape",
                        format!("`{name}`'s bore has {v} segments"),
                        "a bore is a ring of 8 to 256 wedges (32 by default)",
                    );
                    None
                }
            }),
        }
    }
}

/// A length for a message: millimetres at a workpiece's scale, metres in
/// scientific notation beyond.
fn length(v: f64) -> String {
    if v.abs() < 10.0 {
        format!("{} mm", (v * 1e6).round() / 1e3)
    } else {
        format!("{v:.3e} m")
    }
}

fn pose(position: Vector3<f64>, rpy: Vector3<f64>) -> Pose {
    Pose {
        position,
        orientation: UnitQuaternion::from_euler_angles(rpy.x, rpy.y, rpy.z),
    }
}
