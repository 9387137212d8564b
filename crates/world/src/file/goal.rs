//! Object references, the goal (the referee of a run) and contact monitors.

use super::*;

impl Validator<'_> {
    /// The object `n` names; else an error under `code`, suggesting a near name.
    pub(super) fn object_index(
        &mut self,
        n: &Spanned<String>,
        index: &IndexMap<&str, usize>,
        what: &str,
        code: Code,
    ) -> Option<usize> {
        let found = index.get(n.value.as_str()).copied();
        if found.is_none() {
            let near = ebt_lang::did_you_mean(&n.value, index.keys().copied());
            self.err(
                &n.referenced,
                code,
                format!("{what} names `{}`, which is not an object", n.value),
                near.as_deref().unwrap_or("name an object of this world"),
            );
        }
        found
    }

    pub(super) fn goal(&mut self, g: &GoalDef, index: &IndexMap<&str, usize>) -> Option<Goal> {
        let target = self.object_index(&g.target, index, "the goal", Code::MissingObject)?;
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
                    Code::NotPositive,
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

    pub(super) fn monitor(
        &mut self,
        name: &str,
        pair: &Spanned<Vec<Spanned<String>>>,
        index: &IndexMap<&str, usize>,
        objects: &[Object],
    ) -> Option<Monitor> {
        let [a, b] = pair.value.as_slice() else {
            self.err(
                &pair.referenced,
                Code::BadContact,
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
            self.object_index(a, index, &what, Code::MissingObject),
            self.object_index(b, index, &what, Code::MissingObject),
        );
        let (a, b) = (a?, b?);
        if objects[a].body.is_none() || objects[b].body.is_none() || a == b {
            self.err(
                &pair.referenced,
                Code::BadContact,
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
}
