//! The `robot:` section of a world file.

use super::*;

impl Validator<'_> {
    /// The `robot:` section: the motion generator's limits and rates, defaults for what is left out.
    pub(super) fn robot(&mut self, r: &RobotDef) -> Robot {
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
                            Code::NotPositive,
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
            constants: self.constant_rule(r.constants.as_ref()),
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
                    Code::NotPositive,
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
                Code::Rates,
                format!(
                    "the controller rate ({} Hz) must be a whole multiple of the tick rate ({} Hz)",
                    robot.controller_rate, robot.tick_rate
                ),
                "e.g. a 1000 Hz controller under a 20 Hz tree",
            );
        }
        robot.controller_rate = robot.tick_rate * ratio.round().max(1.0);
        robot
    }

    /// `robot.constants`: `override` (the default) or `sum`.
    fn constant_rule(&mut self, rule: Option<&Spanned<String>>) -> ConstantRule {
        let Some(rule) = rule else {
            return ConstantRule::Override;
        };
        match rule.value.trim() {
            "override" => ConstantRule::Override,
            "sum" => ConstantRule::Sum,
            other => {
                let near = ebt_lang::did_you_mean(other, ["override", "sum"]);
                let help = match near {
                    Some(n) => format!("{n} (`override` or `sum`)"),
                    None => "`override` (later contributions win) or `sum` (eq. 5)".into(),
                };
                self.err(
                    &rule.referenced,
                    Code::UnknownConstantRule,
                    format!("robot.constants is `override` or `sum`, not `{other}`"),
                    &help,
                );
                ConstantRule::Override
            }
        }
    }
}
