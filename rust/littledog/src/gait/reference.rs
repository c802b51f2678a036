//! The reference crawl ([`ReferenceCrawl`]): what the [`GaitOptions`] add to the task action's
//! commands each control step, and the state they keep between steps (the swing's chosen
//! foothold and planned path, the COM's measured velocity).
//!
//! The COM: a forward push ([`super::push`]), a shift towards the guarded support's centroid
//! ([`super::foothold::reference_com_velocity`]) and a height over the stance feet
//! ([`super::com_height`]) add to the commanded velocity, and the COM guard
//! ([`super::com_guard`]) bounds the sum and the target, on the COM or its extrapolation
//! ([`super::capture_point`]). The swing foot: the reference swing to a (searched, spread)
//! foothold, untimed ([`super::foothold`]) or along a timed path ([`super::swing_path`]), the
//! lift-off and the touch-down search; the reach box bounds the target. The stance feet: those
//! without a contact put back down, and the servos' load deflections
//! ([`super::load_compensation`]).
//!
//! With every option off each function returns what it was given: the policy's commands as
//! they are.

use nalgebra::{UnitQuaternion, Vector2, Vector3};

use super::capture_point::extrapolated_com;
use super::com_guard::{clamp_point, guard_velocity};
use super::com_height::reference_height_velocity;
use super::foothold::{
    clamp_to_reach, lowest_ground_under, nominal_footholds, path_clearance_height,
    reference_com_velocity, reference_swing_velocity, reference_target, select_foothold,
    spread_foothold,
};
use super::load_compensation::{servo_offsets, support_loads};
use super::push::{com_lead, push_paused};
use super::swing_path::SwingPath;
use super::{GaitOptions, GaitScheduler, ReferenceSwing};
use crate::model::{JointVector, Leg, Model, NUM_LEGS};
use crate::sim::SimState;
use crate::stance::StanceSet;
use crate::support::stance_hull;
use crate::terrain::HeightMap;

/// What the reference reads of a control step: the robot's measured state, the scheduler's
/// phase, the episode's terrain (`None` on the flat ground), the body's heading (its yaw
/// alone) and the model.
pub struct Situation<'a> {
    /// The measured state.
    pub state: &'a SimState,
    /// The gait scheduler.
    pub gait: &'a GaitScheduler,
    /// The episode's board.
    pub terrain: Option<&'a HeightMap>,
    /// The world turned by the body's yaw.
    pub heading: UnitQuaternion<f64>,
    /// The robot.
    pub model: &'a Model,
}

impl Situation<'_> {
    /// A foot's height above the lowest ground under it, m.
    fn gap(&self, l: Leg) -> f64 {
        let r = self.model.foot_radius;
        let f = self.state.feet[l.index()];
        f.z - r - self.terrain.map_or(0.0, |m| lowest_ground_under(m, &f, r))
    }
}

/// The COM guard of this step: its margin and the polygon it guards.
pub struct Guard {
    margin: f64,
    hull: Vec<Vector2<f64>>,
}

/// The reference crawl's state.
#[derive(Clone, Debug)]
pub struct ReferenceCrawl {
    options: GaitOptions,
    /// The home pose's footholds about its COM ([`nominal_footholds`]), the centres of the
    /// reach boxes.
    nominal_footholds: [Vector2<f64>; NUM_LEGS],
    /// The current swing's foothold chosen on the terrain at its start
    /// ([`ReferenceSwing::foothold_search`]; `None` outside swings and without it).
    swing_foothold: Option<Vector2<f64>>,
    /// The current swing's timed path, planned at its start ([`ReferenceSwing::duration`];
    /// `None` outside swings and without it).
    swing_path: Option<SwingPath>,
    /// The COM's velocity over the last control step, m/s (zero after a reset): what
    /// [`GaitOptions::capture_point`]'s extrapolated COM extrapolates with.
    com_velocity: Vector3<f64>,
}

impl ReferenceCrawl {
    /// The reference of `options` for `model` (the options are checked by the scheduler).
    pub fn new(model: &Model, options: GaitOptions) -> ReferenceCrawl {
        ReferenceCrawl {
            options,
            nominal_footholds: nominal_footholds(model),
            swing_foothold: None,
            swing_path: None,
            com_velocity: Vector3::zeros(),
        }
    }

    /// Forgets the episode: no swing's choices, the COM at rest.
    pub fn reset(&mut self) {
        self.swing_restarted();
        self.com_velocity = Vector3::zeros();
    }

    /// A swing ended or the next one starts: its foothold and path are chosen anew.
    pub fn swing_restarted(&mut self) {
        self.swing_foothold = None;
        self.swing_path = None;
    }

    /// Records the COM's velocity over the control step just taken, m/s.
    pub fn set_com_velocity(&mut self, v: Vector3<f64>) {
        self.com_velocity = v;
    }

    /// The current swing's chosen foothold, if any.
    pub fn swing_foothold(&self) -> Option<Vector2<f64>> {
        self.swing_foothold
    }

    /// The point whose margin the lift-off gate and the COM guard measure: the COM, or with
    /// [`GaitOptions::capture_point`] the extrapolated COM over the local ground.
    pub fn stability_point(&self, s: &SimState, gravity: f64) -> Vector3<f64> {
        if self.options.capture_point {
            extrapolated_com(&s.com, &self.com_velocity, s.ground_height, gravity)
        } else {
            s.com
        }
    }

    /// A foot the scheduler's gate puts back down now, with its speed
    /// ([`GaitScheduler::placing`]).
    pub fn placing(&self, sit: &Situation) -> Option<(Leg, f64)> {
        sit.gait.placing(sit.state.contacts, |l| sit.gap(l))
    }

    /// The COM velocity command: `commanded` (the action's, world frame) plus the push, the
    /// shift and the height, guarded; and the guard, which [`ReferenceCrawl::clamp_com_target`]
    /// applies to the target once it has moved. `placing`: [`ReferenceCrawl::placing`]'s foot.
    pub fn com_velocity(
        &self,
        sit: &Situation,
        commanded: Vector3<f64>,
        placing: Option<Leg>,
    ) -> (Vector3<f64>, Option<Guard>) {
        let (s, o) = (sit.state, &self.options);
        let mut v = commanded;
        if let Some(push) = self.push(sit) {
            v += push;
        }
        // The guarded support: without a foot being put back down, or in a shift the coming
        // triangle ([`super::ComGuard::next_triangle`]), else the stance.
        let guarded = match placing {
            Some(foot) => StanceSet::without(foot),
            None if o.guards_next_triangle() && !sit.gait.swinging() => {
                StanceSet::without(sit.gait.leg())
            }
            None => sit.gait.stance(),
        };
        let hull = (o.com.centering || o.guard.is_some()).then(|| stance_hull(guarded, &s.feet));
        if let (true, Some(hull)) = (o.com.centering, &hull) {
            v += reference_com_velocity(hull, &s.com);
        }
        if let Some(height) = o.com.height {
            let feet = sit.gait.stance().legs().map(|l| &s.feet[l.index()]);
            v.z += reference_height_velocity(height, feet, &s.com);
        }
        let guard = o.guard.zip(hull).map(|(g, hull)| Guard {
            margin: g.margin,
            hull,
        });
        if let Some(g) = &guard {
            let point = self.stability_point(s, sit.model.gravity).xy();
            let guarded = guard_velocity(&g.hull, &point, &v.xy(), g.margin);
            v.x = guarded.x;
            v.y = guarded.y;
        }
        (v, guard)
    }

    /// The reference push along the heading; `None` without one or while it pauses (module
    /// doc of [`super::push`]).
    fn push(&self, sit: &Situation) -> Option<Vector3<f64>> {
        let p = self.options.com.push?;
        let s = sit.state;
        let lead = || com_lead(&s.com, &s.feet, &sit.heading);
        let paused = push_paused(p.waits, sit.gait.gate_waiting(), p.lead, lead);
        (!paused).then(|| sit.heading * Vector3::new(p.speed, 0.0, 0.0))
    }

    /// `target` kept in the guard's flat region (horizontally).
    pub fn clamp_com_target(guard: Option<&Guard>, target: &mut Vector3<f64>) {
        if let Some(g) = guard {
            let t = clamp_point(&g.hull, &target.xy(), g.margin);
            target.x = t.x;
            target.y = t.y;
        }
    }

    /// The swing foot's velocity command during a swing: `commanded` (the action's, world
    /// frame) plus the reference swing, at least the lift-off's rise, or the touch-down
    /// search's descent alone.
    pub fn swing_velocity(&mut self, sit: &Situation, commanded: Vector3<f64>) -> Vector3<f64> {
        let mut v = commanded;
        if let Some(swing) = self.options.swing {
            v += self.reference_swing(sit, &swing);
        }
        let lift = self.options.lift_speed(sit.gait.elapsed());
        if lift > 0.0 {
            v.z = v.z.max(lift);
        }
        if let Some(down) = sit.gait.search_speed() {
            v = Vector3::new(0.0, 0.0, -down);
        }
        v
    }

    /// The reference swing's velocity for the current swing foot: towards its foothold (the
    /// nominal one advanced by half the stride, spread, and with a search the level spot
    /// chosen at the swing's start), untimed or along the path planned at the swing's start.
    fn reference_swing(&mut self, sit: &Situation, swing: &ReferenceSwing) -> Vector3<f64> {
        let (s, leg) = (sit.state, sit.gait.leg().index());
        let r = sit.model.foot_radius;
        // Without lengthening or widening, the nominal foothold bit for bit.
        let nominal = spread_foothold(
            &self.nominal_footholds[leg],
            swing.lengthening.unwrap_or(0.0),
            swing.widening.unwrap_or(0.0),
        );
        let mut target = reference_target(&s.com, &sit.heading, &nominal, swing.stride);
        let search = swing.foothold_search.zip(sit.terrain);
        if let Some((radius, map)) = search {
            // Chosen once, at the swing's start; the world spot stays put.
            target = *self
                .swing_foothold
                .get_or_insert_with(|| select_foothold(map, &target, radius));
        }
        // The height to clear between the foot and the target (with the search only).
        let clear = |foot: &Vector3<f64>| {
            search.map(|(_, map)| path_clearance_height(map, &foot.xy(), &target, r))
        };
        let foot = s.feet[leg];
        match swing.duration {
            Some(duration) => {
                // Planned once, at the swing's start, from the foot there.
                let path = self.swing_path.get_or_insert_with(|| {
                    let ground = sit.terrain.map_or(0.0, |m| m.height_at(target.x, target.y));
                    let end = Vector3::new(target.x, target.y, ground + r);
                    SwingPath::new(foot, end, clear(&foot), duration)
                });
                path.velocity(sit.gait.elapsed(), &foot)
            }
            None => {
                let lifted = sit.gait.elapsed() >= self.options.min_swing_s;
                reference_swing_velocity(&foot, &target, lifted, clear(&foot))
            }
        }
    }

    /// The swing target and velocity kept in the reach box ([`GaitOptions::reach`]).
    pub fn clamp_swing(&self, sit: &Situation, target: &mut Vector3<f64>, v: &mut Vector3<f64>) {
        if let Some(reach) = self.options.reach {
            let nominal = &self.nominal_footholds[sit.gait.leg().index()];
            clamp_to_reach(target, v, &sit.state.com, &sit.heading, nominal, reach);
        }
    }

    /// The downward speeds of the `stance` feet without a contact
    /// ([`super::TouchdownSearch::stance_placing`]), m/s by leg; zeros without it.
    pub fn stance_descent(&self, sit: &Situation, stance: StanceSet) -> [f64; NUM_LEGS] {
        let mut out = [0.0; NUM_LEGS];
        if self.options.stance_placing() {
            for l in stance.legs().filter(|l| !sit.state.contacts[l.index()]) {
                out[l.index()] = self.options.placing_speed(sit.gap(l));
            }
        }
        out
    }

    /// The stance legs' servo-target offsets for their loads
    /// ([`GaitOptions::load_compensation`]); `None` without it.
    pub fn load_offsets(
        &self,
        model: &Model,
        s: &SimState,
        stance: StanceSet,
    ) -> Option<JointVector> {
        self.options.load_compensation.then(|| {
            let weight = model.total_mass() * model.gravity;
            let loads = support_loads(&s.feet, stance, &s.com, weight);
            servo_offsets(model, &s.kinematics, &s.base_orientation, &loads)
        })
    }
}
