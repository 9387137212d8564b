//! The `--set KEY=VALUE` language: overrides applied to the raw file before validation.

use super::*;

/// `--set KEY=VALUE`: `robot.FIELD`, `OBJECT.FIELD[.x|y|z]` (position, orientation, size,
/// error.position, error.orientation, body.FIELD, id), `values.NAME` or a bare value name.
pub(super) fn apply_set(raw: &mut WorldFile, set: &str) -> Result<(), Diagnostic> {
    let bad =
        |why: String| Diagnostic::error(Code::BadSet, format!("cannot apply `--set {set}`: {why}"));
    let (key, value) = set.split_once('=').ok_or_else(|| {
        bad("expected KEY=VALUE".into())
            .help("e.g. `--set robot.mass=2` or `--set block.error.position.x=1.5mm`")
    })?;
    let value = RawNum::Text(value.trim().to_string());
    let parts: Vec<&str> = key.trim().split('.').collect();
    let here = || Location::UNKNOWN;
    let num = |v: &RawNum| Spanned::new(v.clone(), here(), here());
    let set_vec = |slot: &mut Option<Vec3>, axis: Option<&str>| -> Result<(), SetProblem> {
        match axis {
            None => {
                // A whole vector as `[x, y, z]` with an optional unit after it.
                let RawNum::Text(t) = &value else {
                    unreachable!()
                };
                let (body, unit) = match t.rsplit_once(']') {
                    Some((b, u)) => (b.trim_start_matches('['), u.trim()),
                    None => return Err(SetProblem::NotAVector),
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
                    .ok_or_else(|| SetProblem::UnknownAxis(a.to_string()))?
                    as usize;
                let v = slot
                    .get_or_insert_with(|| Spanned::new(vec![RawNum::Num(0.0); 3], here(), here()));
                if v.value.len() != 3 {
                    return Err(SetProblem::VectorSize);
                }
                v.value[i] = value.clone();
                Ok(())
            }
        }
    };
    let result: Result<(), SetProblem> = match parts.as_slice() {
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
                    .map(String::as_str);
                Err(SetProblem::NoValue {
                    name: name.to_string(),
                    near: ebt_lang::did_you_mean(name, names),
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
                (None, "constants", []) => {
                    let text = value.as_text().unwrap_or_default().to_string();
                    r.constants = Some(Spanned::new(text, here(), here()));
                    Ok(())
                }
                (None, "angular_stiffness", r2) => {
                    set_vec(&mut r.angular_stiffness, r2.first().copied())
                }
                _ => Err(SetProblem::NoRobotSetting(parts[1..].join("."))),
            }
        }
        [object, field, rest @ ..] => match raw.objects.get_mut(*object) {
            None => Err(SetProblem::NoObject(object.to_string())),
            Some(o) => {
                let o = &mut o.value;
                match (*field, rest) {
                    ("id", []) => {
                        match value.as_text().and_then(|t| t.trim().parse::<i64>().ok()) {
                            Some(id) => {
                                o.id.value = id;
                                Ok(())
                            }
                            None => Err(SetProblem::NotAnId),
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
                            _ => Err(SetProblem::NoErrorField(what.to_string())),
                        }
                    }
                    ("body", [what]) => match o.body.as_mut() {
                        None => Err(SetProblem::NoBody(object.to_string())),
                        Some(b) => {
                            let b = &mut b.value;
                            let slot = match *what {
                                "mass" => Some(&mut b.mass),
                                "friction" => Some(&mut b.friction),
                                "radius" => Some(&mut b.radius),
                                "height" => Some(&mut b.height),
                                "chamfer" => Some(&mut b.chamfer),
                                "edge_radius" => Some(&mut b.edge_radius),
                                "segments" => Some(&mut b.segments),
                                _ => None,
                            };
                            match slot {
                                Some(slot) => {
                                    *slot = Some(num(&value));
                                    Ok(())
                                }
                                None => Err(SetProblem::NoBodyField(what.to_string())),
                            }
                        }
                    },
                    _ => Err(SetProblem::NoObjectField {
                        object: object.to_string(),
                        field: parts[1..].join("."),
                    }),
                }
            }
        },
        _ => Err(SetProblem::UnknownKey(key.to_string())),
    };
    result.map_err(|why| {
        let near = match &why {
            SetProblem::NoRobotSetting(f) => ebt_lang::did_you_mean(f, ROBOT_FIELDS),
            SetProblem::NoObject(o) => ebt_lang::did_you_mean(o, raw.objects.keys().map(String::as_str)),
            SetProblem::NoObjectField { field, .. } => {
                ebt_lang::did_you_mean(field.split('.').next().unwrap_or(field), OBJECT_FIELDS)
            }
            SetProblem::NoBodyField(f) => ebt_lang::did_you_mean(f, BODY_FIELDS),
            SetProblem::NoErrorField(f) => ebt_lang::did_you_mean(f, ["position", "orientation"]),
            _ => None,
        };
        bad(why.to_string()).help(near.unwrap_or_else(|| "keys are `robot.FIELD`, `OBJECT.position.x`, `OBJECT.error.position.x`, `values.NAME`, ... (docs/world.md)".into()))
    })
}

/// What `--set robot.FIELD` accepts, for suggestions.
const ROBOT_FIELDS: [&str; 15] = [
    "mass",
    "inertia",
    "v_max",
    "a_max",
    "omega_max",
    "alpha_max",
    "tick_rate",
    "controller_rate",
    "settle_speed",
    "settle_time",
    "max_time",
    "tolerance",
    "stiffness",
    "constants",
    "angular_stiffness",
];
/// What `--set OBJECT.FIELD` accepts.
const OBJECT_FIELDS: [&str; 6] = ["id", "position", "orientation", "size", "error", "body"];
/// What `--set OBJECT.body.FIELD` accepts.
const BODY_FIELDS: [&str; 7] = [
    "mass",
    "friction",
    "radius",
    "height",
    "chamfer",
    "edge_radius",
    "segments",
];

/// Why a `--set` key or value does not apply; the message follows "cannot apply `--set ...`: ".
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) enum SetProblem {
    NotAVector,
    UnknownAxis(String),
    VectorSize,
    NoValue { name: String, near: Option<String> },
    NoRobotSetting(String),
    NoObject(String),
    NotAnId,
    NoErrorField(String),
    NoBody(String),
    NoBodyField(String),
    NoObjectField { object: String, field: String },
    UnknownKey(String),
}

impl std::fmt::Display for SetProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SetProblem::NotAVector => f.write_str("a vector is written `[x, y, z]`"),
            SetProblem::UnknownAxis(a) => write!(f, "unknown axis `{a}`"),
            SetProblem::VectorSize => f.write_str("the vector does not have 3 elements"),
            SetProblem::NoValue {
                name,
                near: Some(near),
            } => write!(f, "the world has no value `{name}`; {near}"),
            SetProblem::NoValue { name, near: None } => {
                write!(f, "the world has no value or object `{name}`")
            }
            SetProblem::NoRobotSetting(s) => write!(f, "the robot has no numeric setting `{s}`"),
            SetProblem::NoObject(o) => write!(f, "there is no object `{o}`"),
            SetProblem::NotAnId => f.write_str("an id is a whole number"),
            SetProblem::NoErrorField(w) => {
                write!(f, "an error has a position and an orientation, not `{w}`")
            }
            SetProblem::NoBody(o) => write!(f, "`{o}` has no body"),
            SetProblem::NoBodyField(w) => write!(f, "a body has no numeric field `{w}`"),
            SetProblem::NoObjectField { object, field } => {
                write!(f, "`{object}` has no numeric field `{field}`")
            }
            SetProblem::UnknownKey(k) => write!(f, "unknown key `{k}`"),
        }
    }
}
