//! The LittleDog robot as one value: geometry, masses, joint limits, servo gains and the home
//! pose.
//!
//! Every number comes from the sources listed in `docs/DESIGN.md` §6 (the MIT simulation model
//! behind Drake's LittleDog example, Boston Dynamics' SDK examples and CMU's kinematics code)
//! unless its doc comment says it is this project's choice. Units are SI (m, kg, kg·m², rad, rad/s, N·m).
//!
//! Conventions (public API, see `docs/DESIGN.md` §1): body frame x forward, y left, z up, origin at
//! the centre of the four hip-roll joints; legs in the order FL, FR, HL, HR; each leg's joints
//! in chain order hip_roll (axis +x), hip_pitch (axis +y), knee (axis +y), axes not mirrored;
//! joint index `j = 3 * leg + joint`.

use nalgebra::{SVector, Vector3};

use crate::error::Error;

/// Number of legs.
pub const NUM_LEGS: usize = 4;
/// Actuated joints per leg (hip roll, hip pitch, knee).
pub const JOINTS_PER_LEG: usize = 3;
/// Actuated joints of the robot.
pub const NUM_JOINTS: usize = NUM_LEGS * JOINTS_PER_LEG;

/// A vector over the 12 actuated joints, leg-major (FL, FR, HL, HR), each (roll, pitch, knee).
pub type JointVector = SVector<f64, NUM_JOINTS>;

/// One of the four legs, in the project's public order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Leg {
    /// Front left.
    FL = 0,
    /// Front right.
    FR = 1,
    /// Hind left.
    HL = 2,
    /// Hind right.
    HR = 3,
}

impl Leg {
    /// All legs in public order.
    pub const ALL: [Leg; NUM_LEGS] = [Leg::FL, Leg::FR, Leg::HL, Leg::HR];

    /// Index 0..4 in public order.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The leg with index `i` (0..4).
    pub fn from_index(i: usize) -> Result<Leg, Error> {
        Leg::ALL
            .get(i)
            .copied()
            .ok_or_else(|| Error::invalid("leg", format!("index {i} is not in 0..4")))
    }

    /// Upper-case short name: "FL", "FR", "HL", "HR" ([`str::parse`] takes it in any case).
    pub fn name(self) -> &'static str {
        ["FL", "FR", "HL", "HR"][self.index()]
    }

    /// True for FL and FR.
    pub fn is_front(self) -> bool {
        matches!(self, Leg::FL | Leg::FR)
    }

    /// True for FL and HL.
    pub fn is_left(self) -> bool {
        matches!(self, Leg::FL | Leg::HL)
    }

    /// Index of this leg's first joint in a [`JointVector`].
    pub fn first_joint(self) -> usize {
        JOINTS_PER_LEG * self.index()
    }
}

crate::names::public_names!(Leg, "leg", str::to_ascii_uppercase);

/// A joint's place in its leg's chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// Hip roll, axis +x of the body.
    HipRoll = 0,
    /// Hip pitch, axis +y of the hip-roll link.
    HipPitch = 1,
    /// Knee, axis +y of the hip-roll link (parallel to the hip pitch).
    Knee = 2,
}

impl JointKind {
    /// The three kinds in chain order.
    pub const ALL: [JointKind; JOINTS_PER_LEG] =
        [JointKind::HipRoll, JointKind::HipPitch, JointKind::Knee];

    /// Snake-case name used in joint names: "hip_roll", "hip_pitch", "knee".
    pub fn name(self) -> &'static str {
        ["hip_roll", "hip_pitch", "knee"][self as usize]
    }
}

/// Name of joint `j` (0..12), e.g. `FL_hip_roll`. These are the URDF's joint names.
pub fn joint_name(j: usize) -> String {
    let leg = Leg::ALL[j / JOINTS_PER_LEG];
    format!(
        "{}_{}",
        leg.name(),
        JointKind::ALL[j % JOINTS_PER_LEG].name()
    )
}

/// Mass properties of one rigid link.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertial {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in the link frame, m.
    pub com: Vector3<f64>,
    /// Principal moments about the COM (Ixx, Iyy, Izz), kg·m², axes aligned with the link frame.
    pub inertia: Vector3<f64>,
}

/// Geometry, mass and limits of one leg. All vectors are in the parent link's frame at zero
/// joint angles (legs hanging straight down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegParams {
    /// Which leg.
    pub leg: Leg,
    /// Hip-roll joint position in the body frame, m.
    pub hip_position: Vector3<f64>,
    /// Hip-roll joint to hip-pitch joint, in the hip-roll link frame, m.
    pub roll_to_pitch: Vector3<f64>,
    /// Hip-pitch joint to knee, in the upper-leg frame, m.
    pub pitch_to_knee: Vector3<f64>,
    /// Knee to foot centre, in the lower-leg frame, m.
    pub knee_to_foot: Vector3<f64>,
    /// Hip (roll) link.
    pub hip: Inertial,
    /// Upper leg (thigh), frame at the hip-pitch joint.
    pub upper: Inertial,
    /// Lower leg (shin), frame at the knee.
    pub lower: Inertial,
    /// Lower position limits (roll, pitch, knee), rad.
    pub lower_limits: [f64; JOINTS_PER_LEG],
    /// Upper position limits (roll, pitch, knee), rad.
    pub upper_limits: [f64; JOINTS_PER_LEG],
    /// Home (standing) pose (roll, pitch, knee), rad.
    pub home: [f64; JOINTS_PER_LEG],
}

impl LegParams {
    /// Total mass of the leg's three links, kg.
    pub fn mass(&self) -> f64 {
        self.hip.mass + self.upper.mass + self.lower.mass
    }
}

/// Joint servo parameters (position-controlled PD).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServoParams {
    /// Proportional gains (roll, pitch, knee), N·m/rad. Boston Dynamics example programs.
    pub kp: [f64; JOINTS_PER_LEG],
    /// Derivative gains (roll, pitch, knee), N·m·s/rad. Boston Dynamics example programs.
    pub kd: [f64; JOINTS_PER_LEG],
    /// Torque limit of every joint, N·m.
    ///
    /// Project choice: no public figure exists. 3 N·m is what the hardware gains (7.5 N·m/rad)
    /// produce at a 0.4 rad tracking error, and about six times the knee torque needed to
    /// stand (about 0.5 N·m).
    pub torque_limit: f64,
}

/// The whole robot.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// Body (trunk) mass properties, frame = body frame.
    pub body: Inertial,
    /// Body box size (x, y, z) for collision and drawing, m.
    pub body_size: Vector3<f64>,
    /// The four legs in public order.
    pub legs: [LegParams; NUM_LEGS],
    /// Radius of the spherical point foot, m.
    pub foot_radius: f64,
    /// Joint speed limits (roll, pitch, knee), rad/s (CMU: hips 7, knee 10).
    pub speed_limits: [f64; JOINTS_PER_LEG],
    /// Servo gains and torque limit.
    pub servo: ServoParams,
    /// Foot-ground friction coefficient (rubber feet; what published simulations use).
    pub friction: f64,
    /// Gravitational acceleration, m/s².
    pub gravity: f64,
}

impl Default for Model {
    fn default() -> Self {
        Model::littledog()
    }
}

fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
    Vector3::new(x, y, z)
}

impl Model {
    /// LittleDog's parameters (`docs/DESIGN.md` §6).
    pub fn littledog() -> Model {
        let legs = Leg::ALL.map(|leg| {
            let sx = if leg.is_front() { 1.0 } else { -1.0 };
            let sy = if leg.is_left() { 1.0 } else { -1.0 };
            let (lower_limits, upper_limits) = if leg.is_front() {
                ([-0.6, -3.5, -3.1], [0.6, 2.4, 1.0])
            } else {
                ([-0.6, -2.4, -1.0], [0.6, 3.5, 3.1])
            };
            LegParams {
                leg,
                hip_position: v(sx * 0.101, sy * 0.03625, 0.0),
                roll_to_pitch: v(0.0, sy * 0.0236, 0.0),
                pitch_to_knee: v(0.0, 0.0, -0.0751),
                // Front knees bend rearward, hind knees forward: the foot sits behind the
                // front knee's axis line and ahead of the hind one's.
                knee_to_foot: v(-sx * 0.0265, 0.0, -0.0985),
                hip: Inertial {
                    mass: 0.0623,
                    com: v(0.0, sy * 0.0029, 0.0),
                    inertia: v(4e-6, 1.5e-5, 1.5e-5),
                },
                upper: Inertial {
                    mass: 0.1279,
                    com: v(0.0, 0.0, -0.0166),
                    inertia: v(8.2e-5, 8.9e-5, 1.5e-5),
                },
                lower: Inertial {
                    mass: 0.0464,
                    com: v(0.0, 0.0, -0.0202),
                    inertia: v(3.8e-5, 3.5e-5, 4e-6),
                },
                lower_limits,
                upper_limits,
                home: [0.1 * sy, sx * 1.0, -sx * 1.55],
            }
        });
        Model {
            body: Inertial {
                mass: 1.8,
                com: Vector3::zeros(),
                inertia: v(0.001625, 0.009178, 0.008794),
            },
            body_size: v(0.30, 0.12, 0.065),
            legs,
            foot_radius: 0.0103,
            speed_limits: [7.0, 7.0, 10.0],
            servo: ServoParams {
                kp: [7.5, 7.5, 6.7],
                kd: [0.32, 0.32, 0.32],
                torque_limit: 3.0,
            },
            friction: 1.0,
            gravity: 9.81,
        }
    }

    /// Parameters of one leg.
    pub fn leg(&self, leg: Leg) -> &LegParams {
        &self.legs[leg.index()]
    }

    /// Total mass of body and legs, kg (2.746 for LittleDog).
    pub fn total_mass(&self) -> f64 {
        self.body.mass + self.legs.iter().map(LegParams::mass).sum::<f64>()
    }

    /// The home (standing) pose.
    pub fn home_pose(&self) -> JointVector {
        JointVector::from_fn(|j, _| self.legs[j / JOINTS_PER_LEG].home[j % JOINTS_PER_LEG])
    }

    /// Lower position limits of the 12 joints, rad.
    pub fn lower_limits(&self) -> JointVector {
        JointVector::from_fn(|j, _| self.legs[j / JOINTS_PER_LEG].lower_limits[j % JOINTS_PER_LEG])
    }

    /// Upper position limits of the 12 joints, rad.
    pub fn upper_limits(&self) -> JointVector {
        JointVector::from_fn(|j, _| self.legs[j / JOINTS_PER_LEG].upper_limits[j % JOINTS_PER_LEG])
    }

    /// Speed limits of the 12 joints, rad/s.
    pub fn speed_limit_vector(&self) -> JointVector {
        JointVector::from_fn(|j, _| self.speed_limits[j % JOINTS_PER_LEG])
    }

    /// The 12 joint names in public order (`FL_hip_roll`, …, `HR_knee`).
    pub fn joint_names(&self) -> Vec<String> {
        (0..NUM_JOINTS).map(joint_name).collect()
    }

    /// True when every joint of `q` is within its position limits.
    pub fn within_limits(&self, q: &JointVector) -> bool {
        let (lo, hi) = (self.lower_limits(), self.upper_limits());
        (0..NUM_JOINTS).all(|j| q[j] >= lo[j] && q[j] <= hi[j])
    }

    /// Checks that every parameter is finite and physically meaningful.
    pub fn validate(&self) -> Result<(), Error> {
        let positive = |name: &str, x: f64| {
            if x.is_finite() && x > 0.0 {
                Ok(())
            } else {
                Err(Error::invalid(
                    name,
                    format!("must be finite and > 0, got {x}"),
                ))
            }
        };
        let finite3 = |name: &str, x: &Vector3<f64>| {
            if x.iter().all(|c| c.is_finite()) {
                Ok(())
            } else {
                Err(Error::invalid(name, "must be finite"))
            }
        };
        let inertial = |name: &str, i: &Inertial| -> Result<(), Error> {
            positive(&format!("{name}.mass"), i.mass)?;
            finite3(&format!("{name}.com"), &i.com)?;
            for c in i.inertia.iter() {
                positive(&format!("{name}.inertia"), *c)?;
            }
            Ok(())
        };
        inertial("body", &self.body)?;
        for c in self.body_size.iter() {
            positive("body_size", *c)?;
        }
        for (i, p) in self.legs.iter().enumerate() {
            if p.leg.index() != i {
                return Err(Error::invalid(
                    "legs",
                    "legs must be in FL, FR, HL, HR order",
                ));
            }
            let n = p.leg.name();
            inertial(&format!("{n}.hip"), &p.hip)?;
            inertial(&format!("{n}.upper"), &p.upper)?;
            inertial(&format!("{n}.lower"), &p.lower)?;
            for (name, x) in [
                ("hip_position", &p.hip_position),
                ("roll_to_pitch", &p.roll_to_pitch),
                ("pitch_to_knee", &p.pitch_to_knee),
                ("knee_to_foot", &p.knee_to_foot),
            ] {
                finite3(&format!("{n}.{name}"), x)?;
            }
            // The pitch and knee axes are +y: the closed-form IK needs the chain below the hip
            // pitch to lie in one y = const plane.
            if p.pitch_to_knee.y != 0.0 || p.knee_to_foot.y != 0.0 {
                return Err(Error::invalid(
                    format!("{n}.pitch_to_knee/knee_to_foot"),
                    "must have no y offset (the leg below the hip pitch is planar)",
                ));
            }
            for k in 0..JOINTS_PER_LEG {
                let (lo, hi, h) = (p.lower_limits[k], p.upper_limits[k], p.home[k]);
                if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                    return Err(Error::invalid(
                        format!("{n}.limits"),
                        format!("need finite lower < upper, got [{lo}, {hi}]"),
                    ));
                }
                if !(h >= lo && h <= hi) {
                    return Err(Error::invalid(
                        format!("{n}.home"),
                        format!("home angle {h} outside [{lo}, {hi}]"),
                    ));
                }
            }
        }
        positive("foot_radius", self.foot_radius)?;
        for s in self.speed_limits {
            positive("speed_limits", s)?;
        }
        for k in 0..JOINTS_PER_LEG {
            positive("servo.kp", self.servo.kp[k])?;
            if !(self.servo.kd[k].is_finite() && self.servo.kd[k] >= 0.0) {
                return Err(Error::invalid("servo.kd", "must be finite and >= 0"));
            }
        }
        positive("servo.torque_limit", self.servo.torque_limit)?;
        if !(self.friction.is_finite() && self.friction >= 0.0) {
            return Err(Error::invalid("friction", "must be finite and >= 0"));
        }
        positive("gravity", self.gravity)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn littledog_total_mass_matches_model_file() {
        let m = Model::littledog();
        assert!((m.total_mass() - 2.7464).abs() < 1e-9, "{}", m.total_mass());
        m.validate().unwrap();
    }

    #[test]
    fn joint_names_are_leg_major() {
        let names = Model::littledog().joint_names();
        assert_eq!(names[0], "FL_hip_roll");
        assert_eq!(names[5], "FR_knee");
        assert_eq!(names[11], "HR_knee");
    }

    #[test]
    fn home_pose_is_within_limits() {
        let m = Model::littledog();
        assert!(m.within_limits(&m.home_pose()));
        assert_eq!(m.home_pose()[1], 1.0);
        assert_eq!(m.home_pose()[8], 1.55);
    }

    #[test]
    fn validate_rejects_bad_values() {
        let mut m = Model::littledog();
        m.legs[2].upper.mass = f64::NAN;
        assert!(m.validate().is_err());
        let mut m = Model::littledog();
        m.legs[0].home[0] = 2.0;
        assert!(m.validate().is_err());
    }
}
