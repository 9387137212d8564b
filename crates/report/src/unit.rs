//! The units a person reads: millimetres, degrees, newtons. Files stay SI; what is
//! drawn or printed for a person is scaled here.

use ebt_lang::units::Dim;

/// A unit to show a quantity in: its name and how many of it make one SI unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    /// As written after a number (`mm`); empty for a plain number.
    pub name: &'static str,
    /// The factor from SI: a length in metres times 1000 is in millimetres.
    pub scale: f64,
}

impl Unit {
    /// A plain number, or SI where the dimension is unknown.
    pub const PLAIN: Unit = Unit {
        name: "",
        scale: 1.0,
    };

    /// The unit a person reads a quantity of `dim` in: lengths in mm, angles in
    /// degrees, the rest in their SI unit.
    pub fn person(dim: Option<Dim>) -> Unit {
        match dim {
            Some(Dim::LENGTH) => Unit {
                name: "mm",
                scale: 1e3,
            },
            Some(Dim::ANGLE) => Unit {
                name: "deg",
                scale: 180.0 / std::f64::consts::PI,
            },
            Some(Dim::FORCE) => Unit {
                name: "N",
                scale: 1.0,
            },
            Some(Dim::STIFFNESS) => Unit {
                name: "N/m",
                scale: 1.0,
            },
            Some(Dim::TIME) => Unit {
                name: "s",
                scale: 1.0,
            },
            Some(Dim::VELOCITY) => Unit {
                name: "mm/s",
                scale: 1e3,
            },
            Some(d) if d != Dim::NONE => Unit {
                name: unit_name(d),
                scale: 1.0,
            },
            _ => Unit::PLAIN,
        }
    }

    /// A value given in SI, in this unit, without float noise (`0.30000000000000004`).
    pub fn number(&self, si: f64) -> String {
        let rounded = format!("{:.9}", si * self.scale);
        match rounded.trim_end_matches('0').trim_end_matches('.') {
            "-0" => "0".into(),
            t => t.into(),
        }
    }

    /// `key (unit)`, or the key alone for a plain number.
    pub fn label(&self, key: &str) -> String {
        if self.name.is_empty() {
            key.to_string()
        } else {
            format!("{key} ({})", self.name)
        }
    }
}

/// The SI unit of `d` as a static string, for the dimensions a world value has.
fn unit_name(d: Dim) -> &'static str {
    match d {
        Dim::MASS => "kg",
        Dim::FREQUENCY => "Hz",
        Dim::ACCELERATION => "m/s^2",
        Dim::ANGULAR_VELOCITY => "rad/s",
        Dim::TORQUE => "N m",
        Dim::ANGULAR_STIFFNESS => "N m/rad",
        Dim::DAMPING => "N s/m",
        _ => "SI",
    }
}
