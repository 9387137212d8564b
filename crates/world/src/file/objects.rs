//! The `objects:` section of a world file: the scene graph.

use std::collections::HashMap;

use super::*;

/// The ids given so far, with where each was first written: an id may be used once.
type SeenIds<'r> = HashMap<i64, &'r Location>;

impl Validator<'_> {
    /// The `objects:` section: ids, parents (a tree), relations, sizes, poses, errors, bodies, properties.
    pub(super) fn objects(
        &mut self,
        raw: &WorldFile,
        index: &IndexMap<&str, usize>,
    ) -> Vec<Object> {
        let mut objects = Vec::with_capacity(raw.objects.len());
        let mut ids = SeenIds::default();
        for (name, def) in &raw.objects {
            let object = self.object(name, def, index, &mut ids);
            objects.push(object);
        }
        self.parents_form_a_tree(raw, &objects);
        objects
    }

    /// One object, its keys validated in file order (the order of their diagnostics).
    fn object<'r>(
        &mut self,
        name: &str,
        def: &'r Spanned<ObjectDef>,
        index: &IndexMap<&str, usize>,
        ids: &mut SeenIds<'r>,
    ) -> Object {
        let o = &def.value;
        self.check_id(name, o, ids);
        let parent = self.parent(name, o, index);
        let edge = self.edge(o);
        let size = self.size(name, o);
        let pose = self.placement(name, o);
        let error = self.perception_error(name, o);
        let body = o.body.as_ref().map(|b| {
            let body = self.body(name, &b.value);
            if self.diags.is_empty() {
                self.shape_fits(name, &body, &size, &b.referenced);
            }
            body
        });
        let properties = self.properties(name, o);
        Object {
            name: name.to_string(),
            id: o.id.value,
            ty: o.ty.clone(),
            label: o.label.clone().unwrap_or_else(|| name.to_string()),
            parent,
            edge,
            pose,
            error,
            size,
            body,
            properties,
            span: self.at(&def.referenced),
        }
    }

    /// `id`: -1 (abstract) or a whole number no other object has.
    fn check_id<'r>(&mut self, name: &str, o: &'r ObjectDef, ids: &mut SeenIds<'r>) {
        if o.id.value < -1 {
            self.err(
                &o.id.referenced,
                Code::BadId,
                format!("object `{name}` has id {}", o.id.value),
                "ids are -1 (abstract) or 0 and more",
            );
        } else if o.id.value >= 0 {
            if let Some(first) = ids.get(&o.id.value) {
                let mut d = Diagnostic::error(
                    Code::DuplicateId,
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
    }

    /// `parent`: the index of another object of the file, if given and declared.
    fn parent(
        &mut self,
        name: &str,
        o: &ObjectDef,
        index: &IndexMap<&str, usize>,
    ) -> Option<usize> {
        let p = o.parent.as_ref()?;
        if let Some(&i) = index.get(p.value.as_str()) {
            return Some(i);
        }
        let near = ebt_lang::did_you_mean(&p.value, index.keys().copied());
        self.err(
            &p.referenced,
            Code::MissingParent,
            format!(
                "`{name}`'s parent `{}` is not an object of this world",
                p.value
            ),
            near.as_deref()
                .unwrap_or("declare the parent under `objects:`"),
        );
        None
    }

    /// `relation`: how the object hangs from its parent, `contain` unless `hasA`.
    fn edge(&mut self, o: &ObjectDef) -> Edge {
        match &o.relation {
            None => Edge::Contain,
            Some(r) if r.value == "contain" => Edge::Contain,
            Some(r) if r.value == "hasA" => Edge::HasA,
            Some(r) => {
                let other = r.value.as_str();
                self.err(
                    &r.referenced,
                    Code::BadRelation,
                    format!("`{other}` is not a scene-graph relation"),
                    "write `contain` or `hasA`",
                );
                Edge::Contain
            }
        }
    }

    /// `size`: the cuboid's full extents, positive on every axis when given.
    fn size(&mut self, name: &str, o: &ObjectDef) -> Vector3<f64> {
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
                Code::NotPositive,
                format!("`{name}`'s size must be positive on every axis"),
                "sizes are full extents in metres",
            );
        }
        size
    }

    /// The believed pose: `position` moved by the polar `offset`, and `orientation`.
    fn placement(&mut self, name: &str, o: &ObjectDef) -> Pose {
        let mut position = self.vec3(
            &o.position,
            Dim::LENGTH,
            &format!("{name}.position"),
            Vector3::zeros(),
        );
        if let Some(off) = &o.offset {
            position += self.polar(
                &off.distance,
                off.direction.as_ref(),
                &format!("{name}.offset"),
            );
        }
        let rpy = self.vec3(
            &o.orientation,
            Dim::ANGLE,
            &format!("{name}.orientation"),
            Vector3::zeros(),
        );
        pose(position, rpy)
    }

    /// `error`: the perception error (the truth is the belief followed by it), its
    /// position and orientation plus a polar distance; none when absent.
    fn perception_error(&mut self, name: &str, o: &ObjectDef) -> Pose {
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
            err_p += self.polar(d, e.direction.as_ref(), &format!("{name}.error"));
        }
        pose(err_p, err_r)
    }

    /// The static properties: flags, numbers (a text with a unit is a number) and words.
    fn properties(&mut self, name: &str, o: &ObjectDef) -> Vec<(String, PropValue)> {
        o.properties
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
                        Code::NotFinite,
                        format!("property `{k}` of `{name}` is not finite"),
                        "NaN and infinity are not physical values",
                    );
                }
                (k.clone(), value)
            })
            .collect()
    }

    /// Parents must form a tree: follow each chain, at most n steps.
    fn parents_form_a_tree(&mut self, raw: &WorldFile, objects: &[Object]) {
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
                        Code::ParentCycle,
                        format!("`{}` is its own ancestor", objects[start].name),
                        "the scene graph is a tree: follow the parents and break the loop",
                    );
                    break;
                }
                at = objects[p].parent;
            }
        }
    }
}
