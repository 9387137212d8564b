//! The `robot:` section of a world file.

use super::*;

/// Rates written in decimal (1000 Hz over 20 Hz) divide to a whole number within
/// rounding; a rate that is really a fraction of a step is off by far more.
const WHOLE_RATIO_SLACK: f64 = 1e-9;

impl Validator<'_> {
    /// The `robot:` section: the motion generator's limits and rates, defaults for what is left out.
    pub(super) fn robot(&mut self, r: &RobotDef) -> Robot {
        let mut robot = Robot::default();
        self.motion_settings(r, &mut robot);
        self.run_settings(r, &mut robot);
        robot.constants = self.constant_rule(r.constants.as_ref());
        robot.force_noise = self.force_noise(r.force_noise.as_ref());
        robot.noise_seed = crate::random::named(self.seed, "robot.force_noise");
        self.stiffness_not_negative(r, &robot);
        let ratio = self.steps_per_tick(r, &robot);
        robot.controller_rate = robot.tick_rate * ratio.round().max(1.0);
        robot
    }

    /// What the motion generator reads: mass, inertia, limits and stiffnesses
    /// (`robot` holds the defaults and takes what the file gives).
    fn motion_settings(&mut self, r: &RobotDef, robot: &mut Robot) {
        robot.mass = self.positive(&r.mass, Dim::MASS, "robot.mass", robot.mass);
        robot.inertia = self.positive(
            &r.inertia,
            Dim([2, 1, 0, 0]),
            "robot.inertia",
            robot.inertia,
        );
        robot.v_max = self.positive(&r.v_max, Dim::VELOCITY, "robot.v_max", robot.v_max);
        robot.a_max = self.positive(&r.a_max, Dim::ACCELERATION, "robot.a_max", robot.a_max);
        robot.omega_max = self.positive(
            &r.omega_max,
            Dim::ANGULAR_VELOCITY,
            "robot.omega_max",
            robot.omega_max,
        );
        robot.alpha_max = self.positive(
            &r.alpha_max,
            Dim::ANGULAR_ACCELERATION,
            "robot.alpha_max",
            robot.alpha_max,
        );
        robot.stiffness = self.vec3(
            &r.stiffness,
            Dim::STIFFNESS,
            "robot.stiffness",
            robot.stiffness,
        );
        robot.angular_stiffness = self.vec3(
            &r.angular_stiffness,
            Dim::ANGULAR_STIFFNESS,
            "robot.angular_stiffness",
            robot.angular_stiffness,
        );
    }

    /// How a run goes: the tick and controller rates, when it has settled or
    /// timed out, the Allen tolerance (`robot` holds the defaults).
    fn run_settings(&mut self, r: &RobotDef, robot: &mut Robot) {
        robot.tick_rate = self.positive(
            &r.tick_rate,
            Dim::FREQUENCY,
            "robot.tick_rate",
            robot.tick_rate,
        );
        robot.controller_rate = self.positive(
            &r.controller_rate,
            Dim::FREQUENCY,
            "robot.controller_rate",
            robot.controller_rate,
        );
        if let Some(n) = &r.substeps {
            robot.substeps = self.substeps(n).unwrap_or(robot.substeps);
        }
        robot.settle_speed = self.positive(
            &r.settle_speed,
            Dim::VELOCITY,
            "robot.settle_speed",
            robot.settle_speed,
        );
        robot.settle_time = self.settle_time(r.settle_time.as_ref(), robot.settle_time);
        robot.max_time = self.positive(&r.max_time, Dim::TIME, "robot.max_time", robot.max_time);
        robot.tolerance = self.positive(
            &r.tolerance,
            Dim::LENGTH,
            "robot.tolerance",
            robot.tolerance,
        );
    }

    /// `robot.substeps`: a whole number from 1 to 16.
    fn substeps(&mut self, n: &Num) -> Option<usize> {
        let v = self.num(n, Dim::NONE, "robot.substeps");
        if v.fract() == 0.0 && (1.0..=16.0).contains(&v) {
            Some(v as usize)
        } else {
            self.err(
                &n.referenced,
                Code::NotPositive,
                format!("robot.substeps is {v}"),
                "the contact solver takes 1 to 16 substeps a controller step (4 by default)",
            );
            None
        }
    }

    /// `robot.force_noise`: 0 or more newtons (0, the default, senses exactly).
    fn force_noise(&mut self, n: Option<&Num>) -> f64 {
        let Some(n) = n else { return 0.0 };
        let sigma = self.num(n, Dim::FORCE, "robot.force_noise");
        if sigma < 0.0 {
            self.err(
                &n.referenced,
                Code::NotPositive,
                format!("robot.force_noise must not be negative, not {sigma}"),
                "it is the noise's standard deviation per axis: 0 N senses exactly",
            );
        }
        sigma.max(0.0)
    }

    /// `robot.settle_time`: 0 or more seconds (0 settles at the first slow tick).
    fn settle_time(&mut self, n: Option<&Num>, default: f64) -> f64 {
        let Some(n) = n else { return default };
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

    /// Stiffness is at least 0 on every axis, linear and angular.
    fn stiffness_not_negative(&mut self, r: &RobotDef, robot: &Robot) {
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
    }

    /// The controller's steps per tick: a whole number, checked only on an
    /// otherwise valid file.
    fn steps_per_tick(&mut self, r: &RobotDef, robot: &Robot) -> f64 {
        let ratio = robot.controller_rate / robot.tick_rate;
        if self.diags.is_empty()
            && (ratio < 1.0 || (ratio - ratio.round()).abs() > WHOLE_RATIO_SLACK)
        {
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
        ratio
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
