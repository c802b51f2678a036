//! The crawl gait scheduler: which foot swings, when a swing starts and when it ends.
//!
//! A crawl moves one foot at a time, in the lateral-sequence order HR → FR → HL → FL, each
//! swing preceded by a four-foot support phase in which the COM moves (over the coming support
//! triangle, if the policy is any good). Phases:
//!
//! - **Shift** (four feet down): lasts `shift_s`; then the next foot lifts.
//! - **Swing** (three feet down): ends at touch-down — the swing foot touches the ground after
//!   having left it and after at least `min_swing_s` — or at the timeout `max_swing_s`,
//!   whichever comes first; then the next shift starts. With a touch-down search
//!   ([`GaitOptions::search`]) a swing whose foot is still in the air at the timeout
//!   goes on for up to [`TOUCHDOWN_SEARCH_S`], the foot lowered straight down, until it lands.
//!
//! The progress of a phase is its elapsed time over its nominal length (`shift_s`, or
//! `max_swing_s` for a swing), in [0, 1].

use super::options::{GaitOptions, LiftGate};
use crate::error::Error;
use crate::model::Leg;
use crate::stance::StanceSet;

/// The crawl order (lateral sequence).
pub const CRAWL_ORDER: [Leg; 4] = [Leg::HR, Leg::FR, Leg::HL, Leg::FL];

/// Longest touch-down search after a swing's timeout, s ([`GaitOptions::search`]).
/// Project choice: at the 0.2 m/s the rough-ground policies use, 8 cm of descent, more than
/// the foot's lift-off height, so that a foot that found no ground by then is over none it
/// can reach.
pub const TOUCHDOWN_SEARCH_S: f64 = 0.4;

/// The placing foot's downward speed per metre of its height above the ground, 1/s
/// ([`GaitScheduler::placing`]). Project choice: a foot 1 cm up or more goes down at the
/// 0.2 m/s touch-down speed the rough-ground crawls use; with a constant 0.2 m/s, the reference crawl
/// with the timed swing (`swing_duration=0.25`) pushed its lightly loaded front feet, whose
/// contacts flickered 1–3 mm above the flat board, into the board, and tipped over backwards
/// on its start pad in every episode.
pub const PLACING_GAIN: f64 = 20.0;

/// How far below the ground the placing foot aims, m ([`GaitScheduler::placing`]): a foot
/// resting on the ground goes on down at `PLACING_GAIN × PLACING_SINK` = 4 cm/s until its
/// contact holds. Project choice: a fifth of the foot's radius.
pub const PLACING_SINK: f64 = 0.002;

/// The first foot (FL, FR, HL, HR order) of the triangle left when `next` lifts that is off
/// the ground.
fn lifted_in_coming_triangle(next: Leg, contacts: [bool; 4]) -> Option<Leg> {
    Leg::ALL
        .into_iter()
        .find(|&l| l != next && !contacts[l.index()])
}

/// The current phase.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Four feet down; `next` lifts when it ends.
    Shift {
        /// The foot that swings next.
        next: Leg,
    },
    /// `leg` is in the air.
    Swing {
        /// The swing foot.
        leg: Leg,
    },
}

/// What ended a swing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SwingEnd {
    /// The foot touched down.
    TouchDown,
    /// The swing timed out.
    Timeout,
}

/// The scheduler's state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitScheduler {
    options: GaitOptions,
    order_index: usize,
    phase: Phase,
    elapsed: f64,
    airborne: bool,
    steps_taken: u64,
}

impl GaitScheduler {
    /// Starts in a shift phase before the first foot of [`CRAWL_ORDER`].
    pub fn new(options: GaitOptions) -> Result<GaitScheduler, Error> {
        options.validate()?;
        Ok(GaitScheduler {
            options,
            order_index: 0,
            phase: Phase::Shift {
                next: CRAWL_ORDER[0],
            },
            elapsed: 0.0,
            airborne: false,
            steps_taken: 0,
        })
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The feet that should bear weight now.
    pub fn stance(&self) -> StanceSet {
        match self.phase {
            Phase::Shift { .. } => StanceSet::ALL,
            Phase::Swing { leg } => StanceSet::without(leg),
        }
    }

    /// The swinging foot, or during a shift the one that swings next.
    pub fn leg(&self) -> Leg {
        match self.phase {
            Phase::Shift { next } => next,
            Phase::Swing { leg } => leg,
        }
    }

    /// A foot to put back down during a four-foot phase, with its downward speed, m/s: with
    /// the lift-off gate waiting without a limit ([`LiftGate::wait_s`] `None`) and a
    /// touch-down search speed, the first foot of the coming triangle (in FL, FR, HL, HR
    /// order) that is off the ground. The whole-body IK holds a stance foot where it is, so a
    /// foot the body's sway lifted would otherwise stay up, and the gate would wait for good.
    ///
    /// `gap` gives a foot's height above the ground under it (m, the foot's lowest point over
    /// the lowest ground within its radius). The foot goes down at [`PLACING_GAIN`] times its
    /// gap plus [`PLACING_SINK`], at most the touch-down speed: a foot a centimetre up at the
    /// full speed, one that rests on the ground without a contact (the contact flickers at
    /// a light load) at a few cm/s, so that the IK does not drive it into the ground and
    /// lever the body up.
    pub fn placing(&self, contacts: [bool; 4], gap: impl Fn(Leg) -> f64) -> Option<(Leg, f64)> {
        let Phase::Shift { next } = self.phase else {
            return None;
        };
        let strict = matches!(self.options.gate, Some(LiftGate { wait_s: None, .. }));
        if !strict || self.options.touchdown_speed() <= 0.0 {
            return None;
        }
        lifted_in_coming_triangle(next, contacts).map(|l| (l, self.options.placing_speed(gap(l))))
    }

    /// The contacts [`GaitScheduler::update`] reads: `contacts`, but for the swing foot with
    /// [`GaitOptions::touchdown_force`], which counts as down only while its vertical ground
    /// force (`vertical_forces`, N, by leg) exceeds that.
    pub fn touchdown_contacts(&self, contacts: [bool; 4], vertical_forces: [f64; 4]) -> [bool; 4] {
        let mut out = contacts;
        if let (Phase::Swing { leg }, Some(f)) = (self.phase, self.options.touchdown_force) {
            out[leg.index()] = contacts[leg.index()] && vertical_forces[leg.index()] > f;
        }
        out
    }

    /// Whether a foot is swinging.
    pub fn swinging(&self) -> bool {
        matches!(self.phase, Phase::Swing { .. })
    }

    /// Whether the lift-off gate holds the current shift: a four-foot phase past its nominal
    /// `shift_s`.
    pub fn gate_waiting(&self) -> bool {
        !self.swinging() && self.elapsed > self.options.shift_s
    }

    /// The swing foot's downward speed while a touch-down search lowers it
    /// ([`GaitOptions::search`]), m/s; `None` outside a search.
    pub fn search_speed(&self) -> Option<f64> {
        (self.swinging()
            && self.options.touchdown_speed() > 0.0
            && self.elapsed >= self.options.max_swing_s - 1e-9)
            .then_some(self.options.touchdown_speed())
    }

    /// Time since the current phase started, s.
    pub fn elapsed(&self) -> f64 {
        self.elapsed
    }

    /// Elapsed time over the phase's nominal length, in [0, 1].
    pub fn progress(&self) -> f64 {
        let nominal = match self.phase {
            Phase::Shift { .. } => self.options.shift_s,
            Phase::Swing { .. } => self.options.max_swing_s,
        };
        (self.elapsed / nominal).clamp(0.0, 1.0)
    }

    /// Completed swings since the start.
    pub fn steps_taken(&self) -> u64 {
        self.steps_taken
    }

    /// Advances by `dt` given the feet's contacts after the step and, for the lift-off gate
    /// ([`GaitOptions::gate`]), the COM's margin in the
    /// support triangle without the foot that swings next; returns how a swing ended, if one
    /// did.
    pub fn update(
        &mut self,
        dt: f64,
        contacts: [bool; 4],
        next_margin: impl FnOnce(Leg) -> f64,
    ) -> Option<SwingEnd> {
        self.elapsed += dt;
        match self.phase {
            Phase::Shift { next } => {
                let shifted = self.elapsed >= self.options.shift_s - 1e-9;
                let ready = shifted
                    && match self.options.gate {
                        None => true,
                        Some(LiftGate { margin: m, wait_s }) => match wait_s {
                            Some(wait) => {
                                self.elapsed >= self.options.shift_s + wait - 1e-9
                                    || next_margin(next) >= m
                            }
                            None => {
                                next_margin(next) >= m
                                    && lifted_in_coming_triangle(next, contacts).is_none()
                            }
                        },
                    };
                if ready {
                    self.phase = Phase::Swing { leg: next };
                    self.elapsed = 0.0;
                    self.airborne = false;
                }
                None
            }
            Phase::Swing { leg } => {
                let down = contacts[leg.index()];
                if !down {
                    self.airborne = true;
                }
                // A search goes on past the timeout while the foot is in the air.
                let limit = if self.options.touchdown_speed() > 0.0 && !down {
                    self.options.max_swing_s + TOUCHDOWN_SEARCH_S
                } else {
                    self.options.max_swing_s
                };
                let end =
                    if self.airborne && down && self.elapsed >= self.options.min_swing_s - 1e-9 {
                        Some(SwingEnd::TouchDown)
                    } else if self.elapsed >= limit - 1e-9 {
                        Some(SwingEnd::Timeout)
                    } else {
                        None
                    };
                if end.is_some() {
                    self.order_index = (self.order_index + 1) % CRAWL_ORDER.len();
                    self.phase = Phase::Shift {
                        next: CRAWL_ORDER[self.order_index],
                    };
                    self.elapsed = 0.0;
                    self.steps_taken += 1;
                }
                end
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gait::{ComGuard, TouchdownSearch};

    #[test]
    fn crawl_cycles_through_the_legs_with_touch_down_and_timeout() {
        let mut g = GaitScheduler::new(GaitOptions {
            shift_s: 0.4,
            ..GaitOptions::default()
        })
        .unwrap();
        let dt = 0.01;
        let mut order = Vec::new();
        for _ in 0..40 {
            assert_eq!(g.update(dt, [true; 4], |_| 0.0), None);
        }
        assert_eq!(g.phase(), Phase::Swing { leg: Leg::HR });
        assert_eq!(g.stance(), StanceSet::without(Leg::HR));
        order.push(g.leg());
        // Lift off for 0.2 s, then touch down.
        let mut air = [true; 4];
        air[Leg::HR.index()] = false;
        for _ in 0..20 {
            assert_eq!(g.update(dt, air, |_| 0.0), None);
        }
        assert_eq!(g.update(dt, [true; 4], |_| 0.0), Some(SwingEnd::TouchDown));
        assert_eq!(g.phase(), Phase::Shift { next: Leg::FR });
        // Next swing never leaves the ground: it times out after 0.8 s.
        for _ in 0..40 {
            g.update(dt, [true; 4], |_| 0.0);
        }
        order.push(g.leg());
        let mut ended = None;
        for _ in 0..80 {
            ended = ended.or(g.update(dt, [true; 4], |_| 0.0));
        }
        assert_eq!(ended, Some(SwingEnd::Timeout));
        assert_eq!(order, vec![Leg::HR, Leg::FR]);
        assert_eq!(g.steps_taken(), 2);
        assert!(GaitScheduler::new(GaitOptions {
            min_swing_s: 2.0,
            ..Default::default()
        })
        .is_err());
    }

    #[test]
    fn the_lift_off_gate_waits_for_the_margin_and_then_for_at_most_a_swing() {
        let options = GaitOptions {
            gate: Some(LiftGate::new(0.02)),
            ..GaitOptions::default()
        };
        let dt = 0.01;
        // Steps until the first foot lifts, with the margin the closure reports.
        let lift_after = |margin: f64| {
            let mut g = GaitScheduler::new(options).unwrap();
            let mut asked = Vec::new();
            let mut k = 0;
            while !g.swinging() {
                g.update(dt, [true; 4], |leg| {
                    asked.push(leg);
                    margin
                });
                k += 1;
            }
            assert!(asked.iter().all(|&l| l == Leg::HR));
            k
        };
        assert_eq!(lift_after(0.03), 10); // shift_s
        assert_eq!(lift_after(0.01), 90); // shift_s + the 0.8 s wait

        // Without a wait limit: never with too small a margin, nor with a foot of the coming
        // triangle off the ground; at once when both are right.
        let strict = GaitOptions {
            gate: Some(LiftGate {
                margin: 0.02,
                wait_s: None,
            }),
            ..options
        };
        let mut g = GaitScheduler::new(strict).unwrap();
        for _ in 0..1000 {
            g.update(dt, [true; 4], |_| 0.01);
        }
        let mut fl_up = [true; 4];
        fl_up[Leg::FL.index()] = false;
        for _ in 0..1000 {
            g.update(dt, fl_up, |_| 0.05);
        }
        assert!(!g.swinging());
        g.update(dt, [true; 4], |_| 0.05);
        assert_eq!(g.phase(), Phase::Swing { leg: Leg::HR });
        // Meanwhile a foot of the coming triangle off the ground is put back down, given a
        // touch-down speed; the foot that lifts next, and a gate with a limit, put none down.
        let placing = |options: GaitOptions, contacts: [bool; 4]| {
            GaitScheduler::new(options)
                .unwrap()
                .placing(contacts, |_| 0.01)
        };
        let search = Some(TouchdownSearch {
            speed: 0.2,
            stance_placing: false,
        });
        let searching = GaitOptions { search, ..strict };
        let mut hr_up = [true; 4];
        hr_up[Leg::HR.index()] = false;
        assert_eq!(placing(searching, fl_up), Some((Leg::FL, 0.2)));
        // Its speed: the gain times its gap above the ground plus the sink, at most the
        // touch-down speed, never upwards.
        let g = GaitScheduler::new(searching).unwrap();
        let speed_at = |gap: f64| g.placing(fl_up, |_| gap).map(|(_, v)| v).unwrap();
        assert_eq!(speed_at(0.05), 0.2);
        assert!((speed_at(0.001) - 20.0 * 0.003).abs() < 1e-12);
        assert!((speed_at(0.0) - 0.04).abs() < 1e-12);
        assert_eq!(speed_at(-0.01), 0.0);
        assert_eq!(placing(searching, hr_up), None);
        assert_eq!(placing(searching, [true; 4]), None);
        assert_eq!(placing(strict, fl_up), None);
        assert_eq!(placing(GaitOptions { search, ..options }, fl_up), None);
        for bad in [Some(f64::NAN), Some(-1.0), Some(11.0)] {
            let gate = Some(LiftGate {
                margin: 0.02,
                wait_s: bad,
            });
            assert!(GaitScheduler::new(GaitOptions { gate, ..options }).is_err());
        }
        for bad in [f64::NAN, 0.2] {
            let gate = Some(LiftGate::new(bad));
            assert!(GaitScheduler::new(GaitOptions { gate, ..options }).is_err());
        }
        for bad in [f64::NAN, -0.01, 0.2] {
            let guard = Some(ComGuard {
                margin: bad,
                next_triangle: false,
            });
            assert!(GaitScheduler::new(GaitOptions { guard, ..options }).is_err());
        }
    }

    #[test]
    fn the_gate_counts_as_waiting_only_in_a_shift_past_its_nominal_length() {
        let options = GaitOptions {
            gate: Some(LiftGate::new(0.02)),
            ..GaitOptions::default()
        };
        let dt = 0.01;
        let mut g = GaitScheduler::new(options).unwrap();
        // A margin short of the gate's: the first shift goes on past shift_s (0.1 s).
        let mut waiting = Vec::new();
        for _ in 0..30 {
            g.update(dt, [true; 4], |_| 0.01);
            waiting.push(g.gate_waiting());
        }
        assert!(!g.swinging());
        let first = waiting.iter().position(|&w| w).unwrap();
        assert!((g.elapsed() - 0.3).abs() < 1e-9);
        // Steps 1..10 are the nominal shift; from the 11th on (elapsed 0.11 s) it waits.
        assert_eq!(first, 10, "{waiting:?}");
        assert!(waiting[first..].iter().all(|&w| w));
        // Once the margin is there the foot lifts, and a swing never counts as waiting.
        g.update(dt, [true; 4], |_| 0.03);
        assert!(g.swinging() && !g.gate_waiting());
    }

    #[test]
    fn a_touch_down_search_lowers_a_foot_in_the_air_past_the_timeout_until_it_lands() {
        let dt = 0.01;
        let mut air = [true; 4];
        air[Leg::HR.index()] = false;
        // Steps from lift-off to the swing's end with the foot in the air for `up` steps and
        // down after them, and whether a search was under way at each step.
        let swing = |speed: f64, up: usize| {
            let search = (speed > 0.0).then_some(TouchdownSearch {
                speed,
                stance_placing: false,
            });
            let mut g = GaitScheduler::new(GaitOptions {
                search,
                ..GaitOptions::default()
            })
            .unwrap();
            while !g.swinging() {
                g.update(dt, [true; 4], |_| 0.0);
            }
            let (mut k, mut searching) = (0, Vec::new());
            loop {
                searching.push(g.search_speed());
                let contacts = if k < up { air } else { [true; 4] };
                k += 1;
                if let Some(end) = g.update(dt, contacts, |_| 0.0) {
                    return (k, end, searching);
                }
            }
        };
        // Off: the swing ends at the 0.8 s timeout with the foot in the air.
        let (k, end, searching) = swing(0.0, 1000);
        assert_eq!((k, end), (80, SwingEnd::Timeout));
        assert!(searching.iter().all(Option::is_none));
        // On: it goes on past 0.8 s and ends when the foot lands, at 1.0 s ...
        let (k, end, searching) = swing(0.2, 100);
        assert_eq!((k, end), (101, SwingEnd::TouchDown));
        assert!(searching[..80].iter().all(Option::is_none));
        assert!(searching[80..].iter().all(|s| *s == Some(0.2)));
        // ... or at the search's end, 0.4 s later, if it never does.
        let (k, end, _) = swing(0.2, 1000);
        assert_eq!((k, end), (120, SwingEnd::Timeout));
        // A foot that lands before the timeout ends its swing as without a search.
        assert_eq!(swing(0.2, 30).0, swing(0.0, 30).0);
        for bad in [f64::NAN, -0.1, 0.0, 2.0] {
            let search = Some(TouchdownSearch {
                speed: bad,
                stance_placing: false,
            });
            let o = GaitOptions {
                search,
                ..GaitOptions::default()
            };
            assert!(GaitScheduler::new(o).is_err());
        }
    }

    #[test]
    fn with_a_touch_down_force_a_graze_does_not_end_the_swing_and_a_load_does() {
        let dt = 0.01;
        // The swing foot (HR) leaves the ground for 0.2 s, grazes it (1 N) for 0.1 s, then
        // bears 6 N; the scheduler reads `touchdown_contacts` as the environment gives it.
        let swing = |force: Option<f64>| {
            let mut g = GaitScheduler::new(GaitOptions {
                touchdown_force: force,
                ..GaitOptions::default()
            })
            .unwrap();
            while !g.swinging() {
                g.update(dt, [true; 4], |_| 0.0);
            }
            assert_eq!(g.leg(), Leg::HR);
            for k in 0.. {
                let load = match k {
                    0..20 => 0.0,
                    20..30 => 1.0,
                    _ => 6.0,
                };
                let mut forces = [9.0; 4];
                forces[Leg::HR.index()] = load;
                let contacts = forces.map(|f| f > crate::sim::CONTACT_FORCE_THRESHOLD);
                let seen = g.touchdown_contacts(contacts, forces);
                if let Some(end) = g.update(dt, seen, |_| 0.0) {
                    return (k, end);
                }
            }
            unreachable!()
        };
        assert_eq!(swing(None), (20, SwingEnd::TouchDown));
        assert_eq!(swing(Some(5.0)), (30, SwingEnd::TouchDown));
        // Above every load it never lands: the 0.8 s timeout ends it.
        assert_eq!(swing(Some(7.0)), (79, SwingEnd::Timeout));
        // Outside a swing, and for the stance feet, the contacts pass through.
        let g = GaitScheduler::new(GaitOptions {
            touchdown_force: Some(5.0),
            ..GaitOptions::default()
        })
        .unwrap();
        let c = [true, false, true, false];
        assert_eq!(g.touchdown_contacts(c, [0.1; 4]), c);
        for bad in [f64::NAN, 0.0, -1.0, 31.0, f64::INFINITY] {
            let o = GaitOptions {
                touchdown_force: Some(bad),
                ..GaitOptions::default()
            };
            assert!(GaitScheduler::new(o).is_err(), "{bad}");
        }
    }
}
