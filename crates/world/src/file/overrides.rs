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
    let value = value.trim();
    let parts: Vec<&str> = key.trim().split('.').collect();
    let result = match parts.as_slice() {
        ["values", name] | [name] if !raw.objects.contains_key(*name) && *name != "robot" => {
            set_value(raw, name, value)
        }
        ["robot", _, ..] => set_robot(&mut raw.robot, &parts, value),
        [object, _, ..] => match raw.objects.get_mut(*object) {
            None => Err(SetProblem::NoObject(object.to_string())),
            Some(o) => set_object(&mut o.value, &parts, value),
        },
        _ => Err(SetProblem::UnknownKey(key.to_string())),
    };
    result.map_err(|why| {
        let near = suggestion(&why, raw);
        bad(why.to_string()).help(near.unwrap_or_else(|| KEYS.into()))
    })
}

/// The help for a key that is close to nothing.
const KEYS: &str = "keys are `robot.FIELD`, `OBJECT.position.x`, `OBJECT.error.position.x`, `values.NAME`, ... (docs/world.md)";

/// The value as the file would have written it, with no position (it comes from the command line).
fn given(value: &str) -> Num {
    Spanned::new(
        RawNum::Text(value.to_string()),
        Location::UNKNOWN,
        Location::UNKNOWN,
    )
}

/// `values.NAME` or `NAME`: a value of the file; a random value set so is drawn no more.
fn set_value(raw: &mut WorldFile, name: &str, value: &str) -> Result<(), SetProblem> {
    if raw.values.contains_key(name) || raw.random.shift_remove(name).is_some() {
        raw.values.insert(name.to_string(), given(value));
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

/// `robot.FIELD`: a number, a stiffness vector or one of its axes, or the constants rule.
fn set_robot(r: &mut RobotDef, parts: &[&str], value: &str) -> Result<(), SetProblem> {
    let (field, rest) = (parts[1], &parts[2..]);
    match (robot_number(r, field), field, rest) {
        (Some(slot), _, []) => {
            *slot = Some(given(value));
            Ok(())
        }
        (None, "stiffness", r2) => set_vec(&mut r.stiffness, r2.first().copied(), value),
        (None, "constants", []) => {
            r.constants = Some(Spanned::new(
                value.to_string(),
                Location::UNKNOWN,
                Location::UNKNOWN,
            ));
            Ok(())
        }
        (None, "angular_stiffness", r2) => {
            set_vec(&mut r.angular_stiffness, r2.first().copied(), value)
        }
        _ => Err(SetProblem::NoRobotSetting(parts[1..].join("."))),
    }
}

/// The robot's scalar setting `field`, if it has one.
pub(super) fn robot_number<'r>(r: &'r mut RobotDef, field: &str) -> Option<&'r mut Option<Num>> {
    match field {
        "mass" => Some(&mut r.mass),
        "inertia" => Some(&mut r.inertia),
        "v_max" => Some(&mut r.v_max),
        "a_max" => Some(&mut r.a_max),
        "omega_max" => Some(&mut r.omega_max),
        "alpha_max" => Some(&mut r.alpha_max),
        "tick_rate" => Some(&mut r.tick_rate),
        "controller_rate" => Some(&mut r.controller_rate),
        "substeps" => Some(&mut r.substeps),
        "settle_speed" => Some(&mut r.settle_speed),
        "settle_time" => Some(&mut r.settle_time),
        "max_time" => Some(&mut r.max_time),
        "tolerance" => Some(&mut r.tolerance),
        "force_noise" => Some(&mut r.force_noise),
        _ => None,
    }
}

/// `OBJECT.FIELD`: the id, a pose or size vector (or one axis), the error, a body's number.
fn set_object(o: &mut ObjectDef, parts: &[&str], value: &str) -> Result<(), SetProblem> {
    let (object, field, rest) = (parts[0], parts[1], &parts[2..]);
    match (field, rest) {
        ("id", []) => match value.trim().parse::<i64>() {
            Ok(id) => {
                o.id.value = id;
                Ok(())
            }
            Err(_) => Err(SetProblem::NotAnId),
        },
        ("position", r2) if r2.len() <= 1 => set_vec(&mut o.position, r2.first().copied(), value),
        ("orientation", r2) if r2.len() <= 1 => {
            set_vec(&mut o.orientation, r2.first().copied(), value)
        }
        ("size", r2) if r2.len() <= 1 => set_vec(&mut o.size, r2.first().copied(), value),
        ("error", [what, r2 @ ..]) if r2.len() <= 1 => {
            set_error(o, what, r2.first().copied(), value)
        }
        ("body", [what]) => match o.body.as_mut() {
            None => Err(SetProblem::NoBody(object.to_string())),
            Some(b) => set_body(&mut b.value, what, value),
        },
        _ => Err(SetProblem::NoObjectField {
            object: object.to_string(),
            field: parts[1..].join("."),
        }),
    }
}

/// `OBJECT.error.position[.AXIS]` or `OBJECT.error.orientation[.AXIS]`; an error is added if absent.
fn set_error(
    o: &mut ObjectDef,
    what: &str,
    axis: Option<&str>,
    value: &str,
) -> Result<(), SetProblem> {
    let e = o.error.get_or_insert(ErrorDef {
        position: None,
        orientation: None,
        distance: None,
        direction: None,
    });
    match what {
        "position" => set_vec(&mut e.position, axis, value),
        "orientation" => set_vec(&mut e.orientation, axis, value),
        _ => Err(SetProblem::NoErrorField(what.to_string())),
    }
}

/// `OBJECT.body.FIELD`: one of the body's numbers, or its `surface`.
fn set_body(b: &mut BodyDef, what: &str, value: &str) -> Result<(), SetProblem> {
    if what == "surface" {
        let here = Location::UNKNOWN;
        b.surface = Some(Spanned::new(value.to_string(), here, here));
        return Ok(());
    }
    let slot = body_number(b, what).ok_or_else(|| SetProblem::NoBodyField(what.to_string()))?;
    *slot = Some(given(value));
    Ok(())
}

/// The body's number `what`, if it has one.
pub(super) fn body_number<'b>(b: &'b mut BodyDef, what: &str) -> Option<&'b mut Option<Num>> {
    Some(match what {
        "mass" => &mut b.mass,
        "friction" => &mut b.friction,
        "radius" => &mut b.radius,
        "height" => &mut b.height,
        "chamfer" => &mut b.chamfer,
        "edge_radius" => &mut b.edge_radius,
        "segments" => &mut b.segments,
        _ => return None,
    })
}

/// A vector key: whole as `[x, y, z]` with an optional unit after it, or one
/// axis of it (the others 0 when the file has none).
fn set_vec(slot: &mut Option<Vec3>, axis: Option<&str>, value: &str) -> Result<(), SetProblem> {
    let here = Location::UNKNOWN;
    match axis {
        None => {
            let (body, unit) = match value.rsplit_once(']') {
                Some((b, u)) => (b.trim_start_matches('['), u.trim()),
                None => return Err(SetProblem::NotAVector),
            };
            let items: Vec<RawNum> = body
                .split(',')
                .map(|x| RawNum::Text(format!("{}{unit}", x.trim())))
                .collect();
            *slot = Some(Spanned::new(items, here, here));
            Ok(())
        }
        Some(a) => {
            let i = ebt_lang::params::axis_index(a)
                .ok_or_else(|| SetProblem::UnknownAxis(a.to_string()))?
                as usize;
            let v = slot.get_or_insert_with(|| Spanned::new(vec![RawNum::Num(0.0); 3], here, here));
            if v.value.len() != 3 {
                return Err(SetProblem::VectorSize);
            }
            v.value[i] = RawNum::Text(value.to_string());
            Ok(())
        }
    }
}

/// The key the user may have meant, for the diagnostic's help.
fn suggestion(why: &SetProblem, raw: &WorldFile) -> Option<String> {
    match why {
        SetProblem::NoRobotSetting(f) => ebt_lang::did_you_mean(f, ROBOT_FIELDS),
        SetProblem::NoObject(o) => {
            ebt_lang::did_you_mean(o, raw.objects.keys().map(String::as_str))
        }
        SetProblem::NoObjectField { field, .. } => {
            ebt_lang::did_you_mean(field.split('.').next().unwrap_or(field), OBJECT_FIELDS)
        }
        SetProblem::NoBodyField(f) => ebt_lang::did_you_mean(f, BODY_FIELDS),
        SetProblem::NoErrorField(f) => ebt_lang::did_you_mean(f, ["position", "orientation"]),
        _ => None,
    }
}

/// What `--set robot.FIELD` accepts, for suggestions.
const ROBOT_FIELDS: [&str; 17] = [
    "mass",
    "inertia",
    "v_max",
    "a_max",
    "omega_max",
    "alpha_max",
    "tick_rate",
    "controller_rate",
    "substeps",
    "settle_speed",
    "settle_time",
    "max_time",
    "tolerance",
    "force_noise",
    "stiffness",
    "constants",
    "angular_stiffness",
];
/// What `--set OBJECT.FIELD` accepts.
const OBJECT_FIELDS: [&str; 6] = ["id", "position", "orientation", "size", "error", "body"];
/// What `--set OBJECT.body.FIELD` accepts.
const BODY_FIELDS: [&str; 8] = [
    "mass",
    "friction",
    "radius",
    "height",
    "chamfer",
    "edge_radius",
    "segments",
    "surface",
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
