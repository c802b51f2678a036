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
//!   ([`GaitOptions::touchdown_speed`]) a swing whose foot is still in the air at the timeout
//!   goes on for up to [`TOUCHDOWN_SEARCH_S`], the foot lowered straight down, until it lands.
//!
//! The progress of a phase is its elapsed time over its nominal length (`shift_s`, or
//! `max_swing_s` for a swing), in [0, 1].

use crate::error::Error;
use crate::model::Leg;
use crate::stance::StanceSet;

/// The crawl order (lateral sequence).
pub const CRAWL_ORDER: [Leg; 4] = [Leg::HR, Leg::FR, Leg::HL, Leg::FL];

/// Longest touch-down search after a swing's timeout, s ([`GaitOptions::touchdown_speed`]).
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

/// Phase durations, s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitOptions {
    /// Four-foot support phase (Python's `shift_duration`), the least a shift lasts: with the
    /// lift-off gate it goes on until the gate opens. Default 0.1 s. Project choice: a crawl
    /// cycle is four shifts and four swings, so the shift bounds the speed. With 0.4 s shifts
    /// a cycle took at least 2 s and the 7.2 cm/s target needed 15 cm steps, beyond
    /// LittleDog's reach (about ±6 cm about the hip at standing height); with 0.1 s and 0.2 s
    /// swings a cycle is 1.2 s and 9 cm steps make 7.5 cm/s. The COM still moves during
    /// swings. The compensated crawl's gate opens at once at the end of every 0.1 s shift,
    /// so 0.4 s of its 1.9 s cycle is the shifts' floor; with 0.02 s shifts and the push's
    /// pauses it crosses the rocks faster (`docs/presets.md`).
    pub shift_s: f64,
    /// Earliest touch-down. Default 0.1 s.
    pub min_swing_s: f64,
    /// Swing timeout. Default 0.8 s (a real LittleDog crawl step takes 0.3–0.6 s).
    pub max_swing_s: f64,
    /// Lift-off: for the first `min_swing_s` of a swing the swing foot rises at least at
    /// `lift_height / min_swing_s` (the policy may lift it faster, not slower), so that it
    /// clears the ground by `lift_height` before it may touch down; after that its vertical
    /// velocity is the policy's alone. Default 0 (off: the swing as it was). Project choice
    /// for rough ground (a crawl controller's lift-off phase, as LittleDog's swing
    /// trajectories have): without it the flat policy drags its swing foot, 1 mm up on
    /// average, and trips on rocks of 5 mm.
    pub lift_height: f64,
    /// Lift-off gate: a shift phase also waits, up to `max_swing_s` beyond `shift_s`, until
    /// the COM is at least this far inside the coming three-foot support triangle (its
    /// static stability margin, m), as a statically stable crawl lifts a foot only then.
    /// Default `None` (off: a shift lasts `shift_s`). Project choice for rough ground: with
    /// 0.1 s shifts the COM moves at most 1.5 cm before a lift-off, and the policies lifted
    /// feet with the COM on the triangle's edge, leaning on the dragged foot on flat ground
    /// and tipping over on rocks.
    pub lift_margin: Option<f64>,
    /// The longest the lift-off gate waits beyond `shift_s`, s; then the foot lifts wherever
    /// the COM is. `None`: no limit, and the gate also waits for the coming triangle's three
    /// feet to be on the ground, so that every lift-off leaves the COM at least `lift_margin`
    /// inside three feet that bear weight (a statically stable crawl; a policy that does not
    /// move its COM then stands still). Default `Some(0.8)` (= the default `max_swing_s`).
    /// Project choice: a static crawl trained with the 0.8 s limit fell on the flat board
    /// when the gate gave up with the COM 1.3 cm outside the coming triangle.
    pub lift_wait_s: Option<f64>,
    /// COM guard ([`crate::com_guard`]): the COM command may bring the COM no nearer than
    /// this to the edges of the support polygon (the four feet in a shift, the three stance
    /// feet in a swing), m: its velocity is damped before that limit, a COM beyond it is sent
    /// back in, and the COM target is kept inside it. Default `None` (off:
    /// the COM command as the policy gives it). Project choice for rough ground, after the
    /// paper's proposed stability potential with a flat region: the policies let the COM
    /// drift out of the triangle during swings, or past the front feet while a lift-off
    /// waited, and tipped over the polygon's edge.
    pub com_margin: Option<f64>,
    /// With the COM guard, in four-foot phases guard the coming three-foot triangle (the feet
    /// that stay down when the next foot lifts) instead of the four feet: the guard then
    /// moves the COM into that triangle before the lift-off, as a static crawl's COM plan
    /// does, and the policy's COM command acts within it. Default false. Project choice, for
    /// the same static crawl: with the four-foot polygon guarded, the policy left the COM
    /// outside the coming triangle while the gate waited.
    pub com_guard_next: bool,
    /// Touch-down search: a swing whose foot is still in the air at `max_swing_s` goes on for
    /// up to [`TOUCHDOWN_SEARCH_S`], its foot lowered straight down at this speed (m/s, the
    /// policy's swing action ignored), until it touches the ground; then the next shift
    /// starts, as at any touch-down. Default 0 (off: the swing ends at the timeout wherever
    /// the foot is). Project choice for rough ground, as a crawl controller's foot-placement
    /// phase lowers the foot until it feels the ground: the policies' swings over rocks timed
    /// out with the foot 2–4 cm up, the IK then held it there as a stance foot, and the next
    /// lift-off left the body on two feet.
    pub touchdown_speed: f64,
    /// The lift-off gate and the COM guard measure the extrapolated COM
    /// ([`crate::capture_point`], ξ = COM + v/ω₀ with the COM's measured velocity) instead of
    /// the COM: a COM moving towards an edge counts as that much nearer to it. Default false
    /// (the COM itself, as before). Project choice for rough ground: the static crawl
    /// (the static crawl's policy, `docs/presets.md`) lifted feet with the COM 1.2 cm inside the coming
    /// triangle and moving towards its edge at 15 cm/s, ξ 0.5 cm outside, and tipped over the
    /// edge with no foot slipping.
    pub capture_point: bool,
    /// The swing foot's reach box ([`super::foothold`]): half-sizes (forward, sideways), m,
    /// of a rectangle about the leg's nominal foothold (the home pose's, relative to the COM
    /// and turned by the body's yaw) that the swing target is kept in. Default `None` (off:
    /// the swing goes where the policy sends it). Project choice for rough ground: the
    /// learned crawls land feet up to 12 cm ahead of and 7 cm outside their nominal
    /// footholds, asymmetrically, and the static crawl's policy tipped over a sliver of a
    /// support polygon whose four feet lay nearly on one diagonal.
    pub swing_reach: Option<[f64; 2]>,
    /// A reference swing ([`super::foothold::reference_swing_velocity`]) that the policy's
    /// swing action adds to: towards the leg's nominal foothold advanced by half this stride
    /// (m) along the heading, then down, so that zero actions crawl forward (with the static
    /// crawl's gate and guard) and a policy learns a residual. Default `None` (off: the
    /// policy's swing velocity alone). Project choice for rough ground: the learned crawls'
    /// footholds drift far from nominal, and from scratch a policy spends millions of steps
    /// before it steps at all.
    pub swing_stride: Option<f64>,
    /// The reference swing reads the terrain ([`super::foothold::select_foothold`],
    /// [`super::foothold::path_clearance_height`]): at the swing's start its target moves to
    /// the nearest level spot within this radius (m), and the foot rises until it clears the
    /// ground between it and the target before it heads there. Needs `swing_stride`; on the
    /// flat ground it changes nothing. Default `None` (off). Project choice for rough ground:
    /// the reference crawl fell on the rough board at difficulty 0.4 with feet sliding off the
    /// rocks' edges they had landed on.
    pub foothold_search: Option<f64>,
    /// The reference swing's targets this far (m) outside the home pose's footholds on each
    /// side, away from the body's midline ([`super::foothold::spread_foothold`]); the
    /// `swing_reach` box stays about the home pose's. Needs `swing_stride`. Default `None`
    /// (the home pose's width). Project choice for rough ground: two thirds of the lowered
    /// crawl's falls began in a hind swing, and most of those rolled over the stance side of
    /// the narrow triangle a hind swing stands on; 1 cm wider, its falls over the 800 unseen
    /// episodes at difficulty 0.4 that 1 cm was not chosen on came down from 63 to 38
    /// (`docs/presets.md`).
    pub swing_widening: Option<f64>,
    /// The reference swing's targets this far (m) ahead of the home pose's front footholds
    /// and behind its hind ones ([`super::foothold::spread_foothold`]); the `swing_reach` box
    /// stays about the home pose's. Needs `swing_stride`. Default `None` (the home pose's
    /// length). Project choice for rough ground: the wide crawl's falls mostly pitched, nose
    /// down over the front feet or back over a hind corner; a longer stance has more room
    /// for the COM along the heading (`docs/presets.md`).
    pub swing_lengthening: Option<f64>,
    /// A reference COM shift that the COM action adds to
    /// ([`super::foothold::reference_com_velocity`]): towards the centroid of the support the
    /// COM guard watches (the coming triangle in a shift, with `com_guard_next`), so that
    /// with zero actions the COM heads into each triangle instead of waiting for the guard to
    /// push it in. Default false. Project choice for the reference crawl (`swing_stride`):
    /// with zero actions only the guard moved the COM, and the crawl made 1.7 cm/s on the
    /// rocks; with the shift, 2.0 cm/s with as many falls (README).
    pub com_centering: bool,
    /// A timed reference swing ([`super::swing_path`]): with `swing_stride`, the reference
    /// swing follows a path of this duration (s) from the lift-off point, over the ground
    /// between, to its target (chosen at the swing's start), instead of the untimed rise,
    /// approach and descent of [`super::foothold::reference_swing_velocity`]. Default `None`
    /// (off). Needs `swing_stride`; at least `min_swing_s` and at most `max_swing_s`. Project
    /// choice for a fast crawl on rough ground: the untimed swing takes 0.66 s a step in the
    /// reference crawl on the rocks (`docs/DESIGN.md` §4), and a crawl of four of them and
    /// four 0.1 s shifts cannot make 7.2 cm/s on LittleDog's reach.
    pub swing_duration: Option<f64>,
    /// A reference COM height ([`super::com_height`]) that the vertical COM action adds to:
    /// the COM is held this high (m) above the mean height of the stance feet's centres.
    /// Default `None` (off: the COM's height is the policy's alone, and with zero vertical
    /// action it stays wherever it sagged to). In [0.05, 0.2] m; the home pose's is 0.130 m.
    /// Project choice for the reference crawl on the timed swing: with zero actions its body
    /// sank by 4 cm over the rocks in 6 s, and a knee hit one. A lower body stands better on
    /// rocks: the untimed reference crawl, which sinks slowly, falls more with the home pose's
    /// height held (`docs/presets.md`).
    pub com_height: Option<f64>,
    /// Stance feet put back on the ground: every stance foot without a contact moves down at
    /// the gate's placing speed ([`GaitOptions::placing_speed`]), added to the controller's
    /// joint rates (`crate::controller::stance_descent`), in swings and four-foot phases
    /// alike. Default false (the paper's assumption: the IK holds a stance foot where it is,
    /// on the ground or not). Needs `touchdown_speed` > 0, its largest speed. Project choice
    /// for the timed reference crawl under a forward COM command, where a stance foot the
    /// body's roll lifted stayed up and the body tipped over the two feet left: at difficulty
    /// 0.4 it fell in 1 of 40 episodes instead of 12 with a 0.2 push, and it made slow crawls
    /// fall more (`docs/presets.md`).
    pub stance_placing: bool,
    /// A reference forward COM speed (m/s, along the body's heading) that the forward COM
    /// action adds to, under the COM guard like the action itself: with zero actions the COM
    /// is pushed forward at this speed all the time. Default `None` (off). In [0, 0.15] m/s,
    /// the forward action's default scale. Project choice for the timed reference crawl at
    /// difficulty 0.4 with `stance_placing`: a steady push of 4.5 cm/s (`com_speed=0.045`)
    /// fell in none of 20 episodes at 5.0 cm/s, where the policy that learned its push from zero
    /// (a policy on the timed crawl, `docs/presets.md`) fell in 2 at 3.9 cm/s; with the push as a reference a
    /// policy's forward action is a residual on it (`docs/presets.md`).
    pub com_speed: Option<f64>,
    /// With `com_speed`, the reference push waits while the lift-off gate holds a shift
    /// beyond `shift_s` ([`GaitScheduler::gate_waiting`]): the COM shift (`com_centering`)
    /// and the guard then take the COM into the coming triangle. Default false (the push all
    /// the time). Project choice for the compensated crawl on rocks, whose falls began with
    /// the gate waiting for seconds, the push holding the COM against the coming triangle's
    /// front edge 3 mm inside it (the gate asks for 3.9 mm) while the stance feet slid back,
    /// until the body pitched over the front feet; with it the crawl fell in 1 of 40
    /// episodes instead of 3 at the same speed (`docs/presets.md`).
    pub com_speed_waits: bool,
    /// With `com_speed`, the reference push pauses while the COM is more than this (m) ahead
    /// of the mean of the four feet along the heading ([`super::push::com_lead`]), so that a
    /// COM the feet have fallen behind waits for them. Default `None` (off). In [0, 0.1] m.
    /// Project choice for pushed crawls on rocks: pushed at 6 cm/s the compensated crawl
    /// walks with the COM a median 1.2 cm ahead of the feet (3.2 cm at the 99th percentile;
    /// 0.6 and 2.5 cm at its own push), and its falls came with it 8–9 cm ahead; at 2 cm,
    /// with `com_speed_waits`, the compensated crawl pushed at 6 cm/s fell in 2 of 40
    /// episodes instead of 9 (`docs/presets.md`).
    pub com_speed_lead: Option<f64>,
    /// Touch-down by load: the swing foot counts as down only once the vertical ground force
    /// on it exceeds this (N), not at the first contact (more than
    /// [`crate::sim::CONTACT_FORCE_THRESHOLD`], 0.03 N); until then the reference swing, the
    /// touch-down search or the policy go on lowering it. Default `None` (the first contact).
    /// In (0, 30] N (LittleDog weighs 27 N). Project choice for the timed reference crawl on
    /// long strides (LittleDog's feet carry force sensors): at 14 cm strides at difficulty 0.4
    /// a hind swing ended at a graze on a rock, with the foot then 4–8 mm above the ground and
    /// its contact flickering, and the body tipped over that corner in the next shift
    /// (`docs/presets.md`).
    pub touchdown_force: Option<f64>,
    /// Load compensation ([`crate::load_compensation`]): in task mode the stance legs' servo
    /// targets are offset by the deflection their share of the weight (from statics over the
    /// stance feet) causes at the servos' gains, so that the loads a lift-off moves onto the
    /// three stance legs do not let the body sag towards the lifted corner. Default false
    /// (the servo targets as the controller integrates them). Project choice for the static
    /// crawl on rocks, whose falls at longer strides began with a lift-off after which the
    /// body rolled towards the lifted corner and the opposite foot rose
    /// (`docs/presets.md`).
    pub load_compensation: bool,
}

impl Default for GaitOptions {
    fn default() -> Self {
        GaitOptions {
            shift_s: 0.1,
            min_swing_s: 0.1,
            max_swing_s: 0.8,
            lift_height: 0.0,
            lift_margin: None,
            lift_wait_s: Some(0.8),
            com_margin: None,
            com_guard_next: false,
            touchdown_speed: 0.0,
            capture_point: false,
            swing_reach: None,
            swing_stride: None,
            foothold_search: None,
            swing_widening: None,
            swing_lengthening: None,
            com_centering: false,
            swing_duration: None,
            com_height: None,
            stance_placing: false,
            com_speed: None,
            com_speed_waits: false,
            com_speed_lead: None,
            touchdown_force: None,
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

impl GaitOptions {
    /// Fails unless 0 < min_swing ≤ max_swing and shift > 0, all finite and at most 10 s.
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
        within(
            "gait.touchdown_speed",
            self.touchdown_speed,
            0.0,
            1.0,
            "m/s",
        )?;
        for (what, value, lo, hi, unit) in [
            ("gait.lift_margin", self.lift_margin, -0.1, 0.1, "m"),
            ("gait.lift_wait_s", self.lift_wait_s, 0.0, 10.0, "s"),
            ("gait.com_margin", self.com_margin, 0.0, 0.1, "m"),
            ("gait.swing_stride", self.swing_stride, 0.0, 0.2, "m"),
            ("gait.foothold_search", self.foothold_search, 0.0, 0.1, "m"),
            ("gait.swing_widening", self.swing_widening, 0.0, 0.05, "m"),
            (
                "gait.swing_lengthening",
                self.swing_lengthening,
                0.0,
                0.05,
                "m",
            ),
            ("gait.com_height", self.com_height, 0.05, 0.2, "m"),
            ("gait.com_speed", self.com_speed, 0.0, 0.15, "m/s"),
            ("gait.com_speed_lead", self.com_speed_lead, 0.0, 0.1, "m"),
        ] {
            if let Some(x) = value {
                within(what, x, lo, hi, &format!("{unit} or None"))?;
            }
        }
        if let Some(r) = self.swing_reach {
            if !r.iter().all(|x| x.is_finite() && (0.0..=0.2).contains(x)) {
                return Err(Error::invalid(
                    "gait.swing_reach",
                    "must be two lengths in [0, 0.2] m or None",
                ));
            }
        }
        if let Some(d) = self.swing_duration {
            within(
                "gait.swing_duration",
                d,
                self.min_swing_s,
                self.max_swing_s,
                "s (min_swing_s to max_swing_s) or None",
            )?;
            if self.swing_stride.is_none() {
                return Err(Error::invalid(
                    "gait.swing_duration",
                    "needs swing_stride (it times the reference swing)",
                ));
            }
        }
        if self.stance_placing && self.touchdown_speed <= 0.0 {
            return Err(Error::invalid(
                "gait.stance_placing",
                "needs swing_touchdown_speed > 0 (its largest speed)",
            ));
        }
        for (what, asked) in [
            ("gait.com_speed_waits", self.com_speed_waits),
            ("gait.com_speed_lead", self.com_speed_lead.is_some()),
        ] {
            if asked && self.com_speed.is_none() {
                return Err(Error::invalid(
                    what,
                    "needs com_speed (it pauses that push)",
                ));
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
        for (what, asked) in [
            ("gait.foothold_search", self.foothold_search.is_some()),
            ("gait.swing_widening", self.swing_widening.is_some()),
            ("gait.swing_lengthening", self.swing_lengthening.is_some()),
        ] {
            if asked && self.swing_stride.is_none() {
                return Err(Error::invalid(
                    what,
                    "needs swing_stride (it moves the reference swing's target)",
                ));
            }
        }
        Ok(())
    }

    /// The speed, m/s, at which a foot `gap` m above the ground is put back down:
    /// [`PLACING_GAIN`] × (`gap` + [`PLACING_SINK`]), in [0, `touchdown_speed`].
    pub fn placing_speed(&self, gap: f64) -> f64 {
        (PLACING_GAIN * (gap + PLACING_SINK)).clamp(0.0, self.touchdown_speed)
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
    /// the lift-off gate waiting without a limit ([`GaitOptions::lift_wait_s`] `None`) and a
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
        let strict = self.options.lift_margin.is_some() && self.options.lift_wait_s.is_none();
        if !strict || self.options.touchdown_speed <= 0.0 {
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
    /// ([`GaitOptions::touchdown_speed`]), m/s; `None` outside a search.
    pub fn search_speed(&self) -> Option<f64> {
        (self.swinging()
            && self.options.touchdown_speed > 0.0
            && self.elapsed >= self.options.max_swing_s - 1e-9)
            .then_some(self.options.touchdown_speed)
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
    /// ([`GaitOptions::lift_margin`], [`GaitOptions::lift_wait_s`]), the COM's margin in the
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
                    && match self.options.lift_margin {
                        None => true,
                        Some(m) => match self.options.lift_wait_s {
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
                let limit = if self.options.touchdown_speed > 0.0 && !down {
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
            lift_margin: Some(0.02),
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
            lift_wait_s: None,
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
        let searching = GaitOptions {
            touchdown_speed: 0.2,
            ..strict
        };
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
        assert_eq!(
            placing(
                GaitOptions {
                    touchdown_speed: 0.2,
                    ..options
                },
                fl_up
            ),
            None
        );
        for bad in [Some(f64::NAN), Some(-1.0), Some(11.0)] {
            let o = GaitOptions {
                lift_wait_s: bad,
                ..options
            };
            assert!(GaitScheduler::new(o).is_err());
        }
        for bad in [f64::NAN, 0.2] {
            let o = GaitOptions {
                lift_margin: Some(bad),
                ..GaitOptions::default()
            };
            assert!(GaitScheduler::new(o).is_err());
        }
        for bad in [f64::NAN, -0.01, 0.2] {
            let o = GaitOptions {
                com_margin: Some(bad),
                ..GaitOptions::default()
            };
            assert!(GaitScheduler::new(o).is_err());
        }
    }

    #[test]
    fn the_gate_counts_as_waiting_only_in_a_shift_past_its_nominal_length() {
        let options = GaitOptions {
            lift_margin: Some(0.02),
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
        // The push's pause needs the push.
        let lone = GaitOptions {
            com_speed_waits: true,
            ..GaitOptions::default()
        };
        assert!(lone.validate().is_err());
        let paired = GaitOptions {
            com_speed: Some(0.05),
            ..lone
        };
        assert!(paired.validate().is_ok());
    }

    #[test]
    fn a_touch_down_search_lowers_a_foot_in_the_air_past_the_timeout_until_it_lands() {
        let dt = 0.01;
        let mut air = [true; 4];
        air[Leg::HR.index()] = false;
        // Steps from lift-off to the swing's end with the foot in the air for `up` steps and
        // down after them, and whether a search was under way at each step.
        let swing = |speed: f64, up: usize| {
            let mut g = GaitScheduler::new(GaitOptions {
                touchdown_speed: speed,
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
        for bad in [f64::NAN, -0.1, 2.0] {
            let o = GaitOptions {
                touchdown_speed: bad,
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
