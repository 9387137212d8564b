//! Ending a run early at a fixed point, or at a cycle of up to 2 s, as the
//! time-out it would become (the argument: [`run`](crate::run), docs/cli.md).

use std::collections::VecDeque;

use ebt_exec::Memory;

use super::cycle::{Cycle, Tick};

/// The longest cycle looked for (ticks): Align and Push taking turns is 2, a piston
/// circling under Shake's 2 Hz is 10 at 20 Hz; 2 s covers an excitation down to 0.5 Hz.
pub(super) const MAX_PERIOD: usize = 40;

/// The last ticks' memories and, per period, the cycle it may be holding.
#[derive(Default)]
pub(super) struct Rest {
    /// The memories of the last `MAX_PERIOD` ticks, the latest last.
    past: VecDeque<Memory>,
    /// The cycle of period `k + 1` at index `k`.
    cycles: Vec<Cycle>,
}

impl Rest {
    /// Takes a tick; returns since when the run has held a fixed point (period 1) or
    /// a cycle (period 2 to `MAX_PERIOD`) if that has lasted the window, the time
    /// limit is still ahead and the limit's tick is at the same point of the cycle.
    pub(super) fn observe(&mut self, tick: &Tick<'_>) -> Option<f64> {
        if self.cycles.is_empty() {
            self.cycles = (1..=MAX_PERIOD).map(Cycle::new).collect();
        }
        let mut ended = None;
        for cycle in &mut self.cycles {
            let earlier = cycle.period().checked_sub(1).and_then(|k| {
                let back = self.past.len().checked_sub(k + 1)?;
                self.past.get(back)
            });
            let held = cycle.observe(tick, earlier);
            let ahead = tick.index < tick.last;
            let aligned = ahead && (tick.last - tick.index).is_multiple_of(cycle.period() as u64);
            if ended.is_none() && held.is_some() && aligned {
                ended = held;
            }
        }
        self.remember(tick.memory);
        ended
    }

    /// Keeps `memory` as the latest of the last `MAX_PERIOD`, reusing the oldest's room.
    fn remember(&mut self, memory: &Memory) {
        if self.past.len() == MAX_PERIOD
            && let Some(mut oldest) = self.past.pop_front()
        {
            oldest.clone_from(memory);
            self.past.push_back(oldest);
        } else {
            self.past.push_back(memory.clone());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::cycle::{REST_DRIFT, Tick};
    use super::{MAX_PERIOD, Rest};
    use ebt_exec::{Executor, Status, TickInput};
    use ebt_motion::EeState;
    use ebt_world::{State, World};
    use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

    const WORLD: &str =
        "robot: { ee: g }\nobjects:\n  g: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01] }\n";
    /// `a` contributes while the sensed force is above 10 N, `b` otherwise.
    const TURNS: &str = "
skill root { processor: Parallel children { turns, MotionCtrl } }
skill turns { processor: Selector children { a, b } }
skill a { params { g: Gripper } pre { property(> g[ForceNorm] 10 N) } children { ConfigMotion(k.x: 0 N/m) } }
skill b { children { ConfigMotion(k.y: 0 N/m) } }
";
    const TICK: f64 = 0.05;
    /// The tick at which the time limit passes (40 s at 20 Hz).
    const LAST: u64 = 800;

    fn tree(skills: &str) -> (Executor, World) {
        let checked = ebt_lang::check_bytes(
            "t.skill",
            skills.as_bytes(),
            &ebt_lang::Options {
                skill: Some("root".into()),
                ..Default::default()
            },
        );
        assert!(checked.is_valid(), "{:?}", checked.diags);
        let mut sources = ebt_lang::SourceMap::default();
        let file = sources.add("w.yaml".into(), WORLD.into());
        let world = ebt_world::parse(file, WORLD, &[]).unwrap_or_else(|d| panic!("{d:?}"));
        let root = checked.program.root.unwrap_or_else(|| panic!("no root"));
        let exec =
            ebt_exec::build(&checked.program, root, &world).unwrap_or_else(|d| panic!("{d:?}"));
        (exec, world)
    }

    /// What the tree did at each tick: the contributions in force and the root's status.
    struct Ran {
        alive: Vec<String>,
        root: Vec<Status>,
        /// The tick at which the detector ended the run, and since when it held.
        ended: Option<(u64, f64)>,
    }

    /// Ticks `skills` up to the limit, the sensed force at tick `n` being `force(n)`
    /// and the end effector at `x(n)`, every body at rest or not.
    fn run(
        skills: &str,
        force: impl Fn(u64) -> f64,
        x: impl Fn(u64) -> f64,
        at_rest: bool,
        last: u64,
        turns: &[f64],
    ) -> Ran {
        let (mut exec, world) = tree(skills);
        let mut state = State::new(&world);
        let mut rest = Rest::default();
        let mut ran = Ran {
            alive: Vec::new(),
            root: Vec::new(),
            ended: None,
        };
        for n in 0..last {
            let t = n as f64 * TICK;
            state.force = Vector3::new(0.0, 0.0, force(n));
            let ee = EeState {
                x: Vector3::new(x(n), 0.0, 0.0),
                v: Vector3::zeros(),
                q: UnitQuaternion::identity(),
                w: Vector3::zeros(),
            };
            let ctx = TickInput {
                world: &world,
                state: &state,
                ee: &ee,
                t,
                tick_period: TICK,
                settle_speed: 0.001,
                settle_time: 0.0,
            };
            ran.root.push(exec.tick(&ctx));
            let mut alive = String::new();
            exec.active_paths(&mut alive);
            ran.alive.push(alive);
            let poses = [Isometry3::from_parts(Translation3::from(ee.x), ee.q)];
            let tick = Tick {
                unclocked: !exec.clocked(),
                turns,
                at_rest,
                index: n,
                t,
                last,
                limit: last as f64 * TICK,
                memory: exec.memory(),
                poses: &poses,
            };
            if let Some(since) = rest.observe(&tick) {
                ran.ended = Some((n, since));
                return ran;
            }
            if ran.root[n as usize] != Status::Running {
                return ran;
            }
        }
        ran
    }

    /// Whether the sequence repeats with period `p` from index `from` on.
    fn periodic(seq: &[String], p: usize, from: usize) -> bool {
        (from + p..seq.len()).all(|n| seq[n] == seq[n - p])
    }

    fn still(_: u64) -> f64 {
        0.5
    }

    #[test]
    fn contributions_taking_turns_end_a_still_run_at_the_limits_phase() {
        // An odd number of ticks to the limit: the window is full at an even tick,
        // so the cycle of 2 must wait one tick for the limit's phase.
        let ran = run(
            TURNS,
            |n| if n.is_multiple_of(2) { 20.0 } else { 0.0 },
            still,
            false,
            LAST + 1,
            &[],
        );
        let (n, since) = ran
            .ended
            .unwrap_or_else(|| panic!("not ended: {:?}", ran.alive));
        assert!(periodic(&ran.alive, 2, 0) && ran.alive[0] != ran.alive[1]);
        assert!(n as f64 * TICK - since >= 1.0 - 1e-9, "held {since}..{n}");
        assert!(n < 30, "ended at tick {n}, the window being 20 ticks");
        assert_eq!(
            (LAST + 1 - n) % 2,
            0,
            "the limit's tick is the same point of the cycle"
        );
    }

    #[test]
    fn a_cycle_with_one_point_still_drifting_is_not_ended() {
        // A cycle of 10 whose third point creeps 2 um/s (1 um a period) while the
        // others stand: within the margin over the window, not when continued to
        // the limit. Every point must pass, so it ends, if at all, only in the
        // last seconds, when 2 um/s can no longer add up to 10 um.
        let creep = |n: u64| {
            if n % 10 == 3 {
                0.5 + n as f64 * REST_DRIFT / 100.0
            } else {
                0.5
            }
        };
        let turns = |n: u64| if n.is_multiple_of(2) { 20.0 } else { 0.0 };
        let ran = run(TURNS, turns, creep, false, LAST, &[0.1]);
        if let Some((n, _)) = ran.ended {
            let left = (LAST - n) as f64 * TICK;
            assert!(left <= 4.6, "ended {left} s before the limit");
        }
    }

    #[test]
    fn a_cycle_under_a_running_wait_is_not_ended() {
        // The TURNS cycle, which ends within its window on its own, beside a Wait
        // that outlasts the limit: its clock could end it, so the run goes on.
        let waiting = "
skill root { processor: Parallel children { turns, MotionCtrl, Wait(100 s) } }
skill turns { processor: Selector children { a, b } }
skill a { params { g: Gripper } pre { property(> g[ForceNorm] 10 N) } children { ConfigMotion(k.x: 0 N/m) } }
skill b { children { ConfigMotion(k.y: 0 N/m) } }
";
        let turns = |n: u64| if n.is_multiple_of(2) { 20.0 } else { 0.0 };
        let ran = run(waiting, turns, still, false, LAST, &[]);
        assert!(periodic(&ran.alive, 2, 0) && ran.alive[0] != ran.alive[1]);
        assert_eq!(ran.ended, None);
        assert_eq!(ran.alive.len() as u64, LAST, "ran to the limit");
    }

    #[test]
    fn a_fixed_point_at_rest_ends_at_once_and_one_moving_within_its_ticks_as_a_cycle() {
        // An odd number of ticks to the limit: a cycle of 2 ends only at an odd tick.
        let ran = run(TURNS, |_| 20.0, still, true, LAST + 1, &[]);
        assert_eq!(
            ran.ended,
            Some((20, 0.0)),
            "at rest: the window, at any tick"
        );
        // The same poses every tick with the bodies moving in between: a 20 Hz cycle,
        // a fixed point of period 1 only once a period apart, so ended as a cycle of 2.
        let ran = run(TURNS, |_| 20.0, still, false, LAST + 1, &[]);
        assert_eq!(ran.ended, Some((21, 0.0)));
    }

    #[test]
    fn a_cycle_whose_poses_drift_more_than_rest_allows_is_not_ended() {
        // 1 um a tick: 20 um over the window, twice the 10 um a body at rest may drift.
        let drift = |n: u64| 0.5 + n as f64 * REST_DRIFT / 10.0;
        let ran = run(
            TURNS,
            |n| if n.is_multiple_of(2) { 20.0 } else { 0.0 },
            drift,
            false,
            LAST,
            &[],
        );
        assert!(periodic(&ran.alive, 2, 0));
        assert_eq!(ran.ended, None);
        // A tenth of that drift (2 um/s) is within the margin over the window, but
        // not continued to the limit: it ends only once 2 um/s cannot add up to
        // 10 um before the limit, about 4 s before it.
        let slow = |n: u64| 0.5 + n as f64 * REST_DRIFT / 100.0;
        let ran = run(
            TURNS,
            |n| if n.is_multiple_of(2) { 20.0 } else { 0.0 },
            slow,
            false,
            LAST,
            &[],
        );
        let (n, _) = ran
            .ended
            .unwrap_or_else(|| panic!("a slow drift never ended"));
        let left = (LAST - n) as f64 * TICK;
        assert!(
            (3.0..=4.1).contains(&left),
            "ended {left} s before the limit"
        );
        // The same creep at a fixed point, every body slower than the rest speed.
        let ran = run(TURNS, |_| 20.0, slow, true, LAST, &[]);
        let (n, _) = ran
            .ended
            .unwrap_or_else(|| panic!("a slow creep never ended"));
        let left = (LAST - n) as f64 * TICK;
        assert!(
            (3.0..=4.1).contains(&left),
            "ended {left} s before the limit"
        );
    }

    #[test]
    fn a_cycle_converging_on_its_orbit_ends_once_its_latest_drift_cannot_add_up() {
        // The drift over each second halves, as a circling piston's converges:
        // 0.5^t (1 + 40 - t) * 10 um falls under 10 um at t = 5.3 s.
        let converging = |n: u64| 0.5 + REST_DRIFT * 0.5f64.powf(n as f64 * TICK);
        let ran = run(
            TURNS,
            |n| if n.is_multiple_of(2) { 20.0 } else { 0.0 },
            converging,
            false,
            LAST,
            &[],
        );
        let (n, since) = ran.ended.unwrap_or_else(|| panic!("never ended"));
        let t = n as f64 * TICK;
        assert!(
            (5.3..8.0).contains(&t),
            "ended at {t} s, held since {since} s"
        );
    }

    #[test]
    fn an_excitation_allows_only_cycles_of_whole_turns() {
        // Turns taken every 2 ticks under a 2 Hz excitation (0.1 turn a tick): the
        // shortest cycle of the whole state is 10 ticks, ending at the limit's phase.
        let turns = |n: u64| if n.is_multiple_of(2) { 20.0 } else { 0.0 };
        let ran = run(TURNS, turns, still, false, LAST + 3, &[0.1]);
        let (n, since) = ran.ended.unwrap_or_else(|| panic!("never ended"));
        assert_eq!((LAST + 3 - n) % 10, 0, "tick {n}: not the limit's phase");
        assert!(n as f64 * TICK - since >= 1.0 - 1e-9 && n < 50, "tick {n}");
        // An excitation that never comes back to its phase within 2 s: no cycle.
        let ran = run(TURNS, turns, still, false, LAST, &[0.1 * 2f64.sqrt()]);
        assert_eq!(ran.ended, None);
        // And a fixed point under an excitation is no fixed point.
        let ran = run(TURNS, |_| 20.0, still, true, LAST, &[0.1 * 2f64.sqrt()]);
        assert_eq!(ran.ended, None);
    }

    #[test]
    fn an_aperiodic_sequence_of_contributions_is_not_ended() {
        // Thue-Morse: no stretch of it longer than 2p repeats with period p.
        let ran = run(
            TURNS,
            |n| {
                if n.count_ones().is_multiple_of(2) {
                    20.0
                } else {
                    0.0
                }
            },
            still,
            false,
            LAST,
            &[],
        );
        assert!((1..=MAX_PERIOD).all(|p| !periodic(&ran.alive, p, 100)));
        assert_eq!(ran.ended, None);
        assert_eq!(ran.alive.len() as u64, LAST, "ran to the limit");
    }

    #[test]
    fn a_cycle_longer_than_the_longest_looked_for_is_not_ended() {
        // Thue-Morse over a period of 43 ticks: no stretch of it repeats with a
        // period of 40 or less for as long as the window asks.
        let long = |n: u64| {
            if (n % 43).count_ones().is_multiple_of(2) {
                20.0
            } else {
                0.0
            }
        };
        let ran = run(TURNS, long, still, false, LAST, &[]);
        assert!(periodic(&ran.alive, 43, 0) && !periodic(&ran.alive, 1, 0));
        assert_eq!(ran.ended, None);
    }

    #[test]
    fn contributions_that_repeat_over_a_memory_that_does_not_are_not_ended() {
        // Each high-force tick skips `y`, the Serial fails (halting `x`) and
        // RetryOnFail counts a try: the contributions repeat every 2 ticks, the
        // tries do not, and the root fails once they are used up.
        let counting = "
skill root { processor: Parallel children { retry, MotionCtrl } }
skill retry { processor: RetryOnFail(Serial, 100) children { y, x } }
skill y { params { g: Gripper } pre { property(< g[ForceNorm] 10 N) } children { ConfigMotion(k.x: 0 N/m) } }
skill x { processor: Parallel children { ConfigMotion(k.y: 0 N/m), MotionCtrl } }
";
        let ran = run(
            counting,
            |n| if n.is_multiple_of(2) { 0.0 } else { 20.0 },
            still,
            false,
            LAST,
            &[],
        );
        assert!(
            periodic(&ran.alive, 2, 0) && ran.alive[0] != ran.alive[1],
            "{:?}",
            &ran.alive[..4]
        );
        assert_eq!(ran.ended, None);
        assert_eq!(ran.root.last(), Some(&Status::Failure), "the tries ran out");
    }
}
