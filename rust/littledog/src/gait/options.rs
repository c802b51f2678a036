//! The crawl's options ([`GaitOptions`]): the scheduler's phases and the reference gait the
//! task actions add to, grouped as Python's `littledog.config.Gait` is, field for field (the
//! binding parses one into the other by name). An option that needs another lives in that
//! other's group: the reference swing's widening exists only where [`GaitOptions::swing`] does.
//!
//! Every reference part is off by default (the policy's actions alone, the paper's setting).
//! Each was a project choice for crossing rough ground; its doc comment gives the measurement
//! behind it, and `docs/presets.md` names the record and the command of each.

use crate::error::Error;

/// The lift-off gate ([`super::GaitScheduler::update`]): a four-foot phase also waits until
/// the COM is at least `margin` inside the coming three-foot support triangle (its static
/// stability margin), as a statically stable crawl lifts a foot only then. Project choice for
/// rough ground: with 0.1 s shifts the COM moves at most 1.5 cm before a lift-off, and the
/// policies lifted feet with the COM on the triangle's edge, leaning on the dragged foot on
/// flat ground and tipping over on rocks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiftGate {
    /// The COM's margin in the coming triangle a lift-off waits for, m, in [−0.1, 0.1].
    pub margin: f64,
    /// The longest the gate waits beyond [`GaitOptions::shift_s`], s; then the foot lifts
    /// wherever the COM is. `None`: no limit, and the gate also waits for the coming
    /// triangle's three feet to be on the ground (putting one that is off it back down, with
    /// a [`TouchdownSearch`]), so that every lift-off leaves the COM at least `margin` inside
    /// three feet that bear weight. Default `Some(0.8)` ([`LiftGate::DEFAULT_WAIT_S`]).
    /// Project choice: a static crawl trained with the 0.8 s limit fell on the flat board
    /// when the gate gave up with the COM 1.3 cm outside the coming triangle.
    pub wait_s: Option<f64>,
}

impl LiftGate {
    /// [`LiftGate::wait_s`]'s default: the default swing timeout.
    pub const DEFAULT_WAIT_S: Option<f64> = Some(0.8);

    /// A gate of `margin` with the default wait.
    pub fn new(margin: f64) -> LiftGate {
        LiftGate {
            margin,
            wait_s: Self::DEFAULT_WAIT_S,
        }
    }
}

/// The COM guard ([`super::com_guard`], the paper's proposed stability potential with a flat
/// region): the COM command may bring the COM no nearer than `margin` to the edges of the
/// support polygon (the four feet in a shift, the three stance feet in a swing): its velocity
/// is damped before that limit, a COM beyond it is sent back in, and the COM target is kept
/// inside it. Project choice for rough ground: the policies let the COM drift out of the
/// triangle during swings, or past the front feet while a lift-off waited, and tipped over
/// the polygon's edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComGuard {
    /// The least distance of the COM from the support's edges, m, in [0, 0.1].
    pub margin: f64,
    /// In four-foot phases guard the coming three-foot triangle instead of the four feet (and
    /// aim [`ReferenceCom::centering`] at it): the guard then moves the COM into that
    /// triangle before the lift-off, as a static crawl's COM plan does. Default false.
    /// Project choice: with the four-foot polygon guarded, a static crawl's policy left the
    /// COM outside the coming triangle while the gate waited.
    pub next_triangle: bool,
}

/// The touch-down search: a swing whose foot is still in the air at
/// [`GaitOptions::max_swing_s`] goes on for up to [`super::TOUCHDOWN_SEARCH_S`], its foot
/// lowered straight down at `speed` (the policy's swing action ignored), until it touches the
/// ground. Project choice for rough ground, as a crawl controller's foot-placement phase
/// lowers the foot until it feels the ground: the policies' swings over rocks timed out with
/// the foot 2–4 cm up, the IK then held it there as a stance foot, and the next lift-off left
/// the body on two feet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TouchdownSearch {
    /// The search's downward speed, m/s, in (0, 1]; also the most a foot is put back down at
    /// ([`GaitOptions::placing_speed`]).
    pub speed: f64,
    /// Every stance foot without a contact moves down at the placing speed, added to the
    /// controller's joint rates (`crate::controller::stance_descent`), in swings and four-foot
    /// phases alike. Default false (the paper's assumption: the IK holds a stance foot where
    /// it is, on the ground or not). Project choice for the timed reference crawl under a
    /// forward COM command, where a stance foot the body's roll lifted stayed up and the body
    /// tipped over the two feet left: at difficulty 0.4 it fell in 1 of 40 episodes instead
    /// of 12 with a 0.2 push, and it made slow crawls fall more.
    pub stance_placing: bool,
}

/// A reference swing ([`super::foothold::reference_swing_velocity`]) that the policy's swing
/// action adds to: after the lift-off the foot heads for the leg's nominal foothold advanced
/// by half the stride along the heading, then down, so that zero actions crawl forward (with
/// the static crawl's gate and guard) and a policy learns a residual. Project choice for rough
/// ground: the learned crawls' footholds drift far from nominal, and from scratch a policy
/// spends millions of steps before it steps at all.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceSwing {
    /// The stride, m, in [0, 0.2].
    pub stride: f64,
    /// The reference swing reads the terrain ([`super::foothold::select_foothold`],
    /// [`super::foothold::path_clearance_height`]): at the swing's start its target moves to
    /// the nearest level spot within this radius (m, in [0, 0.1]), and the foot rises until it
    /// clears the ground between it and the target before it heads there. On the flat ground
    /// it changes nothing. Default `None`. Project choice: the reference crawl fell on the
    /// rough board at difficulty 0.4 with feet sliding off the rocks' edges they had landed on.
    pub foothold_search: Option<f64>,
    /// The targets this far (m, in [0, 0.05]) outside the home pose's footholds on each side
    /// ([`super::foothold::spread_foothold`]); the [`GaitOptions::reach`] box stays about the
    /// home pose's. Default `None`. Project choice: two thirds of the lowered crawl's falls
    /// began in a hind swing, most of them rolling over the stance side of the narrow triangle
    /// a hind swing stands on; 1 cm wider, its falls over 800 unseen episodes at difficulty
    /// 0.4 came down from 63 to 38.
    pub widening: Option<f64>,
    /// The targets this far (m, in [0, 0.05]) ahead of the home pose's front footholds and
    /// behind its hind ones ([`super::foothold::spread_foothold`]). Default `None`. Project
    /// choice: the wide crawl's falls mostly pitched, nose down over the front feet or back
    /// over a hind corner; a longer stance has more room for the COM along the heading.
    pub lengthening: Option<f64>,
    /// A timed reference swing ([`super::swing_path`]): the swing follows a path of this
    /// duration (s, from [`GaitOptions::min_swing_s`] to [`GaitOptions::max_swing_s`]) from
    /// the lift-off point, over the ground between, to its target (chosen at the swing's
    /// start), instead of the untimed rise, approach and descent. Default `None`. Project
    /// choice for a fast crawl on rough ground: the untimed swing takes 0.68 s a step in the
    /// reference crawl on the rocks (`docs/DESIGN.md` §4), and a crawl of four of them and
    /// four 0.1 s shifts cannot make 7.2 cm/s on LittleDog's reach.
    pub duration: Option<f64>,
}

impl ReferenceSwing {
    /// A reference swing of `stride` with nothing else.
    pub fn new(stride: f64) -> ReferenceSwing {
        ReferenceSwing {
            stride,
            foothold_search: None,
            widening: None,
            lengthening: None,
            duration: None,
        }
    }
}

/// A reference forward COM speed along the body's heading that the forward COM action adds
/// to, under the COM guard like the action itself ([`super::push`]). Project choice for the
/// timed reference crawl at difficulty 0.4 with stance placing: a steady push of 4.5 cm/s fell
/// in none of 20 episodes at 5.0 cm/s, where a policy that learned its push from zero fell in
/// 2 at 3.9 cm/s; with the push as a reference a policy's forward action is a residual on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComPush {
    /// The push's speed, m/s, in [0, 0.15] (the forward action's default scale).
    pub speed: f64,
    /// The push waits while the lift-off gate holds a shift beyond [`GaitOptions::shift_s`]
    /// ([`super::GaitScheduler::gate_waiting`]): the COM shift and the guard then take the COM
    /// into the coming triangle. Default false. Project choice for the compensated crawl on
    /// rocks, whose falls began with the gate waiting for seconds, the push holding the COM
    /// against the coming triangle's front edge 3 mm inside it while the stance feet slid
    /// back, until the body pitched over the front feet; with it the crawl fell in 1 of 40
    /// episodes instead of 3 at the same speed.
    pub waits: bool,
    /// The push pauses while the COM is more than this (m, in [0, 0.1]) ahead of the mean of
    /// the four feet along the heading ([`super::push::com_lead`]), so that a COM the feet
    /// have fallen behind waits for them. Default `None`. Project choice for pushed crawls on
    /// rocks: pushed at 6 cm/s the compensated crawl walks with the COM a median 1.2 cm ahead
    /// of the feet, and its falls came with it 8–9 cm ahead; at 2 cm, with `waits`, it fell in
    /// 2 of 40 episodes instead of 9.
    pub lead: Option<f64>,
}

impl ComPush {
    /// A push of `speed` that never pauses.
    pub fn new(speed: f64) -> ComPush {
        ComPush {
            speed,
            waits: false,
            lead: None,
        }
    }
}

/// The reference COM motion the COM actions add to. Default: none.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ReferenceCom {
    /// A reference COM shift ([`super::foothold::reference_com_velocity`]) towards the
    /// centroid of the support the COM guard watches (the coming triangle in a shift, with
    /// [`ComGuard::next_triangle`]), so that with zero actions the COM heads into each
    /// triangle instead of waiting for the guard to push it in. Default false. Project choice
    /// for the reference crawl: with zero actions only the guard moved the COM, and the crawl
    /// made 1.7 cm/s on the rocks; with the shift, 2.0 cm/s with as many falls.
    pub centering: bool,
    /// A reference COM height ([`super::com_height`]) that the vertical COM action adds to:
    /// the COM is held this high (m, in [0.05, 0.2]; the home pose's is 0.130) above the mean
    /// height of the stance feet's centres. Default `None` (with zero vertical action the COM
    /// stays wherever it sagged to). Project choice for the reference crawl on the timed
    /// swing: with zero actions its body sank by 4 cm over the rocks in 6 s, and a knee hit
    /// one; a lower body stands better on rocks.
    pub height: Option<f64>,
    /// A steady forward push. Default `None`.
    pub push: Option<ComPush>,
}

/// The crawl: phase durations and the reference gait. Python's `littledog.config.Gait` has
/// the same fields but `min_swing_s` and `max_swing_s`, which are the scheduler's constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitOptions {
    /// Four-foot support phase, the least a shift lasts (with the lift-off gate it goes on
    /// until the gate opens), s, in (0, 10]. Default 0.1. Project choice: a crawl cycle is
    /// four shifts and four swings, so the shift bounds the speed. With 0.4 s shifts a cycle
    /// took at least 2 s and the 7.2 cm/s target needed 15 cm steps, beyond LittleDog's reach
    /// (about ±6 cm about the hip at standing height); with 0.1 s and 0.2 s swings a cycle is
    /// 1.2 s and 9 cm steps make 7.5 cm/s. The compensated crawl's gate opens at once at the
    /// end of every 0.1 s shift, so 0.4 s of its 1.9 s cycle was the shifts' floor; with
    /// 45 ms shifts and the push's pauses it crosses the rocks faster.
    pub shift_s: f64,
    /// Earliest touch-down, s. Default 0.1 (not a Python argument).
    pub min_swing_s: f64,
    /// Swing timeout, s. Default 0.8 (a real LittleDog crawl step takes 0.3–0.6 s; not a
    /// Python argument).
    pub max_swing_s: f64,
    /// Lift-off: for the first `min_swing_s` of a swing the swing foot rises at least at
    /// `lift_height / min_swing_s` (the policy may lift it faster, not slower), m, in
    /// [0, 0.1]. Default 0 (off). Project choice for rough ground (a crawl controller's
    /// lift-off phase): without it the flat policy drags its swing foot, 1 mm up on average,
    /// and trips on rocks of 5 mm.
    pub lift_height: f64,
    /// The lift-off gate. Default `None` (a shift lasts `shift_s`).
    pub gate: Option<LiftGate>,
    /// The COM guard. Default `None` (the COM command as the policy gives it).
    pub guard: Option<ComGuard>,
    /// The lift-off gate and the COM guard measure the extrapolated COM
    /// ([`super::capture_point`], ξ = COM + v/ω₀ with the COM's measured velocity) instead of
    /// the COM: a COM moving towards an edge counts as that much nearer to it. Default false.
    /// Project choice for rough ground: a static crawl's policy lifted feet with the COM
    /// 1.2 cm inside the coming triangle and moving towards its edge at 15 cm/s, ξ 0.5 cm
    /// outside, and tipped over the edge with no foot slipping.
    pub capture_point: bool,
    /// The touch-down search. Default `None` (a swing ends at its timeout wherever the foot
    /// is).
    pub search: Option<TouchdownSearch>,
    /// Touch-down by load: the swing foot counts as down only once the vertical ground force
    /// on it exceeds this (N, in (0, 30]; LittleDog weighs 27 N), not at the first contact
    /// (more than [`crate::sim::CONTACT_FORCE_THRESHOLD`]); until then the reference swing,
    /// the search or the policy go on lowering it. Default `None`. Project choice for the
    /// timed reference crawl on long strides (LittleDog's feet carry force sensors): at 14 cm
    /// strides a hind swing ended at a graze on a rock, the foot then 4–8 mm above the ground
    /// and its contact flickering, and the body tipped over that corner in the next shift.
    pub touchdown_force: Option<f64>,
    /// The swing foot's reach box ([`super::foothold`]): half-sizes (forward, sideways), m,
    /// each in [0, 0.2], of a rectangle about the leg's nominal foothold (the home pose's,
    /// relative to the COM and turned by the body's yaw) that the swing target is kept in.
    /// Default `None`. Project choice for rough ground: the learned crawls land feet up to
    /// 12 cm ahead of and 7 cm outside their nominal footholds, asymmetrically, and a static
    /// crawl's policy tipped over a sliver of a support polygon whose four feet lay nearly on
    /// one diagonal.
    pub reach: Option<[f64; 2]>,
    /// The reference swing. Default `None` (the policy's swing velocity alone).
    pub swing: Option<ReferenceSwing>,
    /// The reference COM motion. Default none.
    pub com: ReferenceCom,
    /// Load compensation ([`super::load_compensation`]): in task mode the stance legs' servo
    /// targets are offset by the deflection their share of the weight (from statics over the
    /// stance feet) causes at the servos' gains, so that the loads a lift-off moves onto the
    /// three stance legs do not let the body sag towards the lifted corner. Default false.
    /// Project choice for the searched crawl on rocks, whose falls at longer strides began
    /// with a lift-off after which the body rolled towards the lifted corner: at 14 cm strides
    /// it fell in 1 of 40 episodes with it and 5 without.
    pub load_compensation: bool,
}

impl Default for GaitOptions {
    fn default() -> Self {
        GaitOptions {
            shift_s: 0.1,
            min_swing_s: 0.1,
            max_swing_s: 0.8,
            lift_height: 0.0,
            gate: None,
            guard: None,
            capture_point: false,
            search: None,
            touchdown_force: None,
            reach: None,
            swing: None,
            com: ReferenceCom::default(),
            load_compensation: false,
        }
    }
}

/// Fails with `what` unless `x` is finite and in [`lo`, `hi`] (`unit` ends the message).
fn within(what: &str, x: f64, lo: f64, hi: f64, unit: &str) -> Result<(), Error> {
    if x.is_finite() && (lo..=hi).contains(&x) {
        Ok(())
    } else {
        Err(Error::invalid(
            what,
            format!("must be in [{lo}, {hi}] {unit}"),
        ))
    }
}

/// [`within`] for an optional value (`None` passes).
fn within_or_none(what: &str, x: Option<f64>, lo: f64, hi: f64, unit: &str) -> Result<(), Error> {
    x.map_or(Ok(()), |x| {
        within(what, x, lo, hi, &format!("{unit} or None"))
    })
}

impl GaitOptions {
    /// Fails on any value out of its domain, naming it by its path (`gait.swing.stride`).
    pub fn validate(&self) -> Result<(), Error> {
        let ok = |x: f64| x.is_finite() && x > 0.0 && x <= 10.0;
        if !ok(self.shift_s) {
            return Err(Error::invalid("gait.shift_s", "must be in (0, 10] s"));
        }
        if !ok(self.min_swing_s) || !ok(self.max_swing_s) || self.min_swing_s > self.max_swing_s {
            return Err(Error::invalid(
                "gait.min_swing_s/max_swing_s",
                "need 0 < min_swing_s <= max_swing_s <= 10 s",
            ));
        }
        within("gait.lift_height", self.lift_height, 0.0, 0.1, "m")?;
        if let Some(g) = self.gate {
            within("gait.gate.margin", g.margin, -0.1, 0.1, "m")?;
            within_or_none("gait.gate.wait_s", g.wait_s, 0.0, 10.0, "s")?;
        }
        if let Some(g) = self.guard {
            within("gait.guard.margin", g.margin, 0.0, 0.1, "m")?;
        }
        if let Some(s) = self.search {
            if !(s.speed.is_finite() && s.speed > 0.0 && s.speed <= 1.0) {
                return Err(Error::invalid("gait.search.speed", "must be in (0, 1] m/s"));
            }
        }
        if let Some(f) = self.touchdown_force {
            if !(f.is_finite() && f > 0.0 && f <= 30.0) {
                return Err(Error::invalid(
                    "gait.touchdown_force",
                    "must be in (0, 30] N or None",
                ));
            }
        }
        if let Some(r) = self.reach {
            if !r.iter().all(|x| x.is_finite() && (0.0..=0.2).contains(x)) {
                return Err(Error::invalid(
                    "gait.reach",
                    "must be two lengths in [0, 0.2] m or None",
                ));
            }
        }
        if let Some(s) = self.swing {
            self.validate_swing(&s)?;
        }
        self.validate_com()
    }

    fn validate_swing(&self, s: &ReferenceSwing) -> Result<(), Error> {
        within("gait.swing.stride", s.stride, 0.0, 0.2, "m")?;
        within_or_none(
            "gait.swing.foothold_search",
            s.foothold_search,
            0.0,
            0.1,
            "m",
        )?;
        within_or_none("gait.swing.widening", s.widening, 0.0, 0.05, "m")?;
        within_or_none("gait.swing.lengthening", s.lengthening, 0.0, 0.05, "m")?;
        let (lo, hi) = (self.min_swing_s, self.max_swing_s);
        within_or_none(
            "gait.swing.duration",
            s.duration,
            lo,
            hi,
            "s (a swing's least to most)",
        )
    }

    fn validate_com(&self) -> Result<(), Error> {
        let c = &self.com;
        within_or_none("gait.com.height", c.height, 0.05, 0.2, "m")?;
        if let Some(p) = c.push {
            within("gait.com.push.speed", p.speed, 0.0, 0.15, "m/s")?;
            within_or_none("gait.com.push.lead", p.lead, 0.0, 0.1, "m")?;
        }
        Ok(())
    }

    /// The touch-down search's speed, m/s; 0 without a search.
    pub fn touchdown_speed(&self) -> f64 {
        self.search.map_or(0.0, |s| s.speed)
    }

    /// Whether stance feet without a contact are put back down.
    pub fn stance_placing(&self) -> bool {
        self.search.is_some_and(|s| s.stance_placing)
    }

    /// Whether the guard watches the coming triangle in four-foot phases.
    pub fn guards_next_triangle(&self) -> bool {
        self.guard.is_some_and(|g| g.next_triangle)
    }

    /// The speed, m/s, at which a foot `gap` m above the ground is put back down:
    /// [`super::PLACING_GAIN`] × (`gap` + [`super::PLACING_SINK`]), in [0, the search's
    /// speed].
    pub fn placing_speed(&self, gap: f64) -> f64 {
        (super::PLACING_GAIN * (gap + super::PLACING_SINK)).clamp(0.0, self.touchdown_speed())
    }

    /// The least upward speed of the swing foot `elapsed` s into its swing, m/s: 0 once the
    /// lift-off is over or without one.
    pub fn lift_speed(&self, elapsed: f64) -> f64 {
        if self.lift_height > 0.0 && elapsed < self.min_swing_s - 1e-9 {
            self.lift_height / self.min_swing_s
        } else {
            0.0
        }
    }
}
