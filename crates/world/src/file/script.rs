//! The `script:` section of a world file.

use super::*;

impl Validator<'_> {
    /// The `script:` section: disturbances and sensed values, applied under every runtime.
    pub(super) fn script(
        &mut self,
        raw: &WorldFile,
        index: &IndexMap<&str, usize>,
    ) -> Vec<ScriptEvent> {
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
                    match self.object_index(o, index, "the script", Code::MissingObject) {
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
                    self.err(&ev.referenced, Code::BadEvent, "a script event is a disturbance (`force`/`torque`) or a sensed value (`object`, `property`, `value`)".into(), "e.g. `{ at: 3 s, for: 0.2 s, force: [0, 0, 15] }`");
                    continue;
                }
            };
            script.push(ScriptEvent {
                at,
                until: at + duration,
                what,
            });
        }
        script
    }
}
