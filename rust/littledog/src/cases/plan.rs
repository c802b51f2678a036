//! The paper's four simulated test cases (§V-A) as reference plans, with every size, period
//! and duration the paper leaves open chosen once in [`CaseParameters`] and shared by all three
//! controllers.
//!
//! Every case starts from the settled home pose. Cases 2–4 first move the COM over the
//! centroid of the support triangle of FL, HL and HR (four feet down), then raise the
//! front-right foot. Two protocols ([`CaseParameters::paper`] and the default,
//! [`CaseParameters::robustness`]): the paper's, one traversal of each figure-8 in its period,
//! rest to rest, all of it measured; and the robustness table's, each figure-8 fading in over a first
//! period that is not measured, then `periods` measured periods.

use nalgebra::Vector3;

use super::trajectory::{transfer, Figure8, Sample};
use crate::model::{Leg, NUM_LEGS};
use crate::stance::StanceSet;

/// One of the paper's four cases.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Case {
    /// COM figure-8, four feet on the ground, 2 s period.
    One = 1,
    /// COM figure-8, three feet on the ground, 3 s period.
    Two = 2,
    /// Small, fast swing-foot figure-8 (front right), 1 s period, COM over the support
    /// triangle's centroid.
    Three = 3,
    /// Very large, slow swing-foot figure-8, 15 s period, large enough that the body must
    /// pitch to reach it.
    Four = 4,
}

impl Case {
    /// The four cases in order.
    pub const ALL: [Case; 4] = [Case::One, Case::Two, Case::Three, Case::Four];

    /// 1..=4.
    pub fn number(self) -> u8 {
        self as u8
    }

    /// The case with number `n`.
    pub fn from_number(n: u8) -> Option<Case> {
        Case::ALL.into_iter().find(|c| c.number() == n)
    }

    /// Whether the commanded (primary) task is the swing foot (cases 3 and 4) rather than the
    /// COM (cases 1 and 2).
    pub fn tracks_swing_foot(self) -> bool {
        matches!(self, Case::Three | Case::Four)
    }

    /// One-line description.
    pub fn description(self) -> &'static str {
        match self {
            Case::One => "COM figure-8, 4 feet down, 2 s period",
            Case::Two => "COM figure-8, 3 feet down, 3 s period",
            Case::Three => "small fast FR-foot figure-8, 1 s period",
            Case::Four => "very large slow FR-foot figure-8, 15 s period",
        }
    }
}

/// Sizes, periods and durations of the cases. The paper gives the periods (2, 3, 1 and 15 s)
/// and qualities only ("small, fast", "very large, slower", "requiring the robot to pitch its
/// body"); everything else is this project's choice, made once per protocol for all
/// controllers. LittleDog's support at the settled home pose: the four feet span a rectangle
/// of ±6.7 cm × ±7.4 cm about the COM; the FL–HL–HR triangle's centroid is 3.3 cm from its
/// nearest edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CaseParameters {
    /// Standing time at the home pose before any controller runs, s.
    pub settle_s: f64,
    /// Duration of the COM move over the support triangle's centroid (cases 2–4), s.
    pub shift_s: f64,
    /// Duration of the swing-foot lift (cases 2–4), s.
    pub lift_s: f64,
    /// Case 1 figure-8 half-sizes (x, y), m.
    pub case1_size: (f64, f64),
    /// Case 2 figure-8 half-sizes (x, y), m.
    pub case2_size: (f64, f64),
    /// Case 2 swing-foot lift, m.
    pub case2_lift: f64,
    /// Case 3 swing-foot figure-8 half-sizes (x, z), m.
    pub case3_size: (f64, f64),
    /// Case 3 figure-8 centre above the foot's ground position, m.
    pub case3_lift: f64,
    /// Case 4 swing-foot figure-8 half-sizes (x, z), m.
    pub case4_size: (f64, f64),
    /// Case 4 figure-8 centre offset from the foot's ground position (x forward, z up), m.
    pub case4_offset: (f64, f64),
    /// Whether each figure-8 fades in over an unmeasured first period.
    pub fade_in: bool,
    /// Measured periods per case (1, 2, 3, 4).
    pub periods: [u32; 4],
}

impl Default for CaseParameters {
    fn default() -> Self {
        CaseParameters::robustness()
    }
}

impl CaseParameters {
    /// The paper's protocol (§V-A): one traversal of each figure-8 in its period, all of it
    /// measured. Drawn rest to rest (a minimum-jerk phase, [`super::trajectory::Figure8`]):
    /// the paper says only that each figure took its period; starting it at full speed would
    /// be a velocity step of up to 0.38 m/s (case 1) that no servo follows. Sizes from what the
    /// paper says of each case:
    ///
    /// - cases 1 and 2 (COM figures, 2 s on four feet and 3 s on three, "fairly quickly"):
    ///   the paper's COM trajectories rest on the static stability assumption ("the static
    ///   stability margin is reasonable to use"), so each is as large as that assumption
    ///   allows: its peak commanded acceleration a moves the ZMP at most a·h/g = 1 cm from the
    ///   COM (h the settled COM height; a third of the 3.3 cm from the triangle's centroid to
    ///   its nearest edge). Case 1: half-sizes (0.4, 1.6) cm, case 2: (1.0, 1.5) cm with the
    ///   foot lifted 3 cm (`tests/cases.rs` checks the bound by finite differences);
    /// - case 3 (1 s, "small, fast"): (2, 1.5) cm (x, z) about a point 4 cm above the foot's
    ///   ground position: a figure smaller than the foot's 4 cm clearance, at up to 0.5 m/s;
    /// - case 4 (15 s, "very large … requiring the robot to pitch its body"): (7, 5) cm about
    ///   a point 3 cm ahead of and 7 cm above the foot: its front-top reaches 7.6 cm ahead of
    ///   the hip, beyond what the leg reaches with a level body at standing height without a
    ///   joint limit.
    ///
    /// Settle 0.5 s, COM shift 1.5 s and foot lift 1 s before cases 2–4, as in the robustness
    /// protocol.
    pub fn paper() -> Self {
        CaseParameters {
            settle_s: 0.5,
            shift_s: 1.5,
            lift_s: 1.0,
            case1_size: (0.004, 0.016),
            case2_size: (0.01, 0.015),
            case2_lift: 0.03,
            case3_size: (0.02, 0.015),
            case3_lift: 0.04,
            case4_size: (0.07, 0.05),
            case4_offset: (0.03, 0.07),
            fade_in: false,
            periods: [1, 1, 1, 1],
        }
    }

    /// The robustness protocol (the default, run at LittleDog's hardware servo gains): each
    /// figure-8 fades in over one unmeasured period, then 3, 3, 5 and 2 measured periods, with
    /// the COM figures shrunk until some controller could hold them on the compliant servos
    /// (case 1 (1, 2) cm, case 2 (1, 1) cm; the swing figures as [`Self::paper`]).
    pub fn robustness() -> Self {
        CaseParameters {
            case1_size: (0.01, 0.02),
            case2_size: (0.01, 0.01),
            fade_in: true,
            periods: [3, 3, 5, 2],
            ..CaseParameters::paper()
        }
    }
}

/// The swing foot of cases 2–4 (the paper's case 3 names the front-right foot).
pub const SWING_LEG: Leg = Leg::FR;

/// What the controller is asked for at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference {
    /// Commanded stance.
    pub stance: StanceSet,
    /// Desired COM.
    pub com: Sample,
    /// Desired swing foot (three-foot stance only).
    pub swing: Option<Sample>,
    /// Whether this instant is in the measured window.
    pub measuring: bool,
}

/// A case's reference over time, anchored at the settled robot's COM and feet.
#[derive(Clone, Debug)]
pub struct Plan {
    case: Case,
    com0: Vector3<f64>,
    centroid: Vector3<f64>,
    foot0: Vector3<f64>,
    lift_target: Vector3<f64>,
    figure: Figure8,
    params: CaseParameters,
}

fn still(p: Vector3<f64>) -> Sample {
    Sample {
        position: p,
        velocity: Vector3::zeros(),
    }
}

impl Plan {
    /// The plan of `case` for a robot whose settled COM is `com0` and feet are `feet` (world).
    pub fn new(
        case: Case,
        params: &CaseParameters,
        com0: &Vector3<f64>,
        feet: &[Vector3<f64>; NUM_LEGS],
    ) -> Plan {
        let stance_feet: Vec<Vector3<f64>> = Leg::ALL
            .into_iter()
            .filter(|l| *l != SWING_LEG)
            .map(|l| feet[l.index()])
            .collect();
        let c = stance_feet.iter().sum::<Vector3<f64>>() / 3.0;
        let centroid = Vector3::new(c.x, c.y, com0.z);
        let foot0 = feet[SWING_LEG.index()];
        let p = params;
        let (lift_target, figure) = match case {
            Case::One => (
                foot0,
                Figure8 {
                    centre: *com0,
                    axis1: Vector3::x(),
                    axis2: Vector3::y(),
                    amplitude1: p.case1_size.0,
                    amplitude2: p.case1_size.1,
                    period: 2.0,
                    fade_in: p.fade_in,
                },
            ),
            Case::Two => (
                foot0 + Vector3::z() * p.case2_lift,
                Figure8 {
                    centre: centroid,
                    axis1: Vector3::x(),
                    axis2: Vector3::y(),
                    amplitude1: p.case2_size.0,
                    amplitude2: p.case2_size.1,
                    period: 3.0,
                    fade_in: p.fade_in,
                },
            ),
            Case::Three => {
                let centre = foot0 + Vector3::z() * p.case3_lift;
                (
                    centre,
                    Figure8 {
                        centre,
                        axis1: Vector3::z(),
                        axis2: Vector3::x(),
                        amplitude1: p.case3_size.1,
                        amplitude2: p.case3_size.0,
                        period: 1.0,
                        fade_in: p.fade_in,
                    },
                )
            }
            Case::Four => {
                let centre = foot0 + Vector3::new(p.case4_offset.0, 0.0, p.case4_offset.1);
                (
                    centre,
                    Figure8 {
                        centre,
                        axis1: Vector3::z(),
                        axis2: Vector3::x(),
                        amplitude1: p.case4_size.1,
                        amplitude2: p.case4_size.0,
                        period: 15.0,
                        fade_in: p.fade_in,
                    },
                )
            }
        };
        Plan {
            case,
            com0: *com0,
            centroid,
            foot0,
            lift_target,
            figure,
            params: *params,
        }
    }

    /// The case.
    pub fn case(&self) -> Case {
        self.case
    }

    /// The figure-8 the case tracks.
    pub fn figure(&self) -> &Figure8 {
        &self.figure
    }

    /// When the figure-8 starts (its fade-in period, if any, precedes the measured window), s
    /// after the controller starts.
    pub fn figure_start(&self) -> f64 {
        match self.case {
            Case::One => 0.0,
            _ => self.params.shift_s + self.params.lift_s,
        }
    }

    /// Start of the measured window, s after the controller starts.
    pub fn measure_start(&self) -> f64 {
        if self.figure.fade_in {
            self.figure_start() + self.figure.period
        } else {
            self.figure_start()
        }
    }

    /// End of the plan, s after the controller starts.
    pub fn duration(&self) -> f64 {
        self.measure_start()
            + self.figure.period * self.params.periods[self.case as usize - 1] as f64
    }

    /// The reference at `t` s after the controller starts.
    pub fn at(&self, t: f64) -> Reference {
        let p = &self.params;
        let measuring = t >= self.measure_start() - 1e-9 && t <= self.duration() + 1e-9;
        if self.case == Case::One {
            return Reference {
                stance: StanceSet::ALL,
                com: self.figure.sample(t),
                swing: None,
                measuring,
            };
        }
        if t < p.shift_s {
            return Reference {
                stance: StanceSet::ALL,
                com: transfer(&self.com0, &self.centroid, p.shift_s, t),
                swing: None,
                measuring: false,
            };
        }
        let three = StanceSet::without(SWING_LEG);
        let tf = t - self.figure_start();
        if tf < 0.0 {
            return Reference {
                stance: three,
                com: still(self.centroid),
                swing: Some(transfer(
                    &self.foot0,
                    &self.lift_target,
                    p.lift_s,
                    t - p.shift_s,
                )),
                measuring: false,
            };
        }
        match self.case {
            Case::Two => Reference {
                stance: three,
                com: self.figure.sample(tf),
                swing: Some(still(self.lift_target)),
                measuring,
            },
            _ => Reference {
                stance: three,
                com: still(self.centroid),
                swing: Some(self.figure.sample(tf)),
                measuring,
            },
        }
    }
}
