//! The LittleDog in a rapier3d world: a reduced-coordinate multibody with a floating body and
//! 12 revolute joints (the hip-roll link is its own body: rapier has no two-axis multibody
//! joint), position-controlled by force-based PD motors with the model's gains and torque
//! limit, spherical point feet with friction on the ground (flat, or with a terrain's mesh:
//! `super::ground`), and massless sensors on the body box and the knees that detect any
//! non-foot contact with the ground. Only the feet collide.
//!
//! rapier's maths types are glam `f32`; the conversions to the project's `f64` nalgebra types
//! are `super::convert`'s. Settings found by the prototypes (docs/DESIGN.md §4):
//! `friction_in_bias_pass = true` (else the feet creep), force-based motors (acceleration-based
//! ones scale gains by effective mass and collapse), the multibody's default 0.1 N·m·s/rad
//! damping removed (the servo's kd is the only damping), and no sleeping. Joint rates are read
//! out as (q − q_prev)/Δt over the control period, like differentiated encoders: rapier's
//! multibody velocity after its stabilisation pass is not the rate the positions moved at
//! (it reads 0.02 rad/s standing still), and without that pass the welded feet slip.
//!
//! Feet as their own bodies. With the foot collider on the lower-leg link, rapier 0.36's
//! recycled contacts anchor friction at the link's centre of mass plus a lever arm frozen in
//! world space (`GenericContactConstraintBuilder::generate`), 8 cm above the contact: the
//! stance feet slid 15 mm whenever a leg rotated, although friction stayed far below μN. Each
//! foot is therefore a small rigid body ([`FOOT_MASS`], taken from the lower leg so the leg's
//! mass and COM are unchanged) welded to its lower-leg link by a fixed impulse joint; contact
//! recycling is off so the anchor follows the contact; and the static contact stiffness is
//! raised (its natural frequency scales with the mass the contact sees, now the light foot).
//! Stance feet then hold to 0.2 mm in the prototype's leg sweeps.

use nalgebra::{UnitQuaternion, Vector3};
use rapier3d::prelude::*;

use std::sync::Arc;

use super::command::JointCommand;
use super::convert::{q32, q64, v32, v64};
use super::foot_slip::{contact_direction, foot_poses, ContactPoints};
use super::ground::{add_ground, TerrainGround, GROUND_GROUP};
use super::options::{JointModel, MassMatrixUpdate, SimOptions};
use super::state::SimState;
use super::variation::PhysicsVariation;
use crate::error::Error;
use crate::kinematics::Kinematics;
use crate::model::{JointVector, Leg, Model, JOINTS_PER_LEG, NUM_JOINTS, NUM_LEGS};
use crate::terrain::HeightMap;

const FOOT_GROUP: Group = Group::GROUP_2;
const SENSOR_GROUP: Group = Group::GROUP_3;
/// Radius of the knee sensors that flag a knee touching the ground, m (the lower-leg
/// capsule's radius, `docs/DESIGN.md` §6).
const KNEE_SENSOR_RADIUS: f64 = 0.012;
/// Gap left under the lowest foot when the robot is placed at reset, m.
const PLACEMENT_GAP: f64 = 1e-4;
/// Mass of each foot body, kg, taken from the lower leg (project choice: 5 g sank 9.5 mm into
/// the soft contact and fell under a 5 N push, 20 g jittered). The lower leg keeps its
/// inertia; the foot adds 2/5·m·r² about its own centre and m·d² about the leg's COM, so the
/// lower leg's pitch inertia about its COM grows from 3.5e-5 to about 1.1e-4 kg·m².
pub const FOOT_MASS: f64 = 0.01;
/// Natural frequency of rapier's static contact softness, Hz (rapier's default 60). Project
/// choice: with a 10 g foot, 60 Hz let it sink 4.8 mm; 120 Hz keeps it under 1.2 mm.
const CONTACT_NATURAL_FREQUENCY: f32 = 120.0;

/// The 12 leg joints, in either of the [`JointModel`] models.
enum Joints {
    Multibody([MultibodyJointHandle; NUM_JOINTS]),
    Impulse([ImpulseJointHandle; NUM_JOINTS]),
}

/// The joint's rotation axis in both link frames (hip roll about x, the others about y).
fn joint_axis(k: usize) -> Vector {
    if k == 0 {
        Vector::X
    } else {
        Vector::Y
    }
}

/// The joint's anchor in its parent link's frame (the child's anchor is its origin).
fn joint_anchor(p: &crate::model::LegParams, k: usize) -> Vector3<f64> {
    [p.hip_position, p.roll_to_pitch, p.pitch_to_knee][k]
}

struct Handles {
    body: RigidBodyHandle,
    foot_bodies: [RigidBodyHandle; NUM_LEGS],
    /// The child link of each joint (its parent is the body for a hip-roll joint, else the
    /// previous joint's child).
    links: [RigidBodyHandle; NUM_JOINTS],
    joints: Joints,
    feet: [ColliderHandle; NUM_LEGS],
    sensors: Vec<ColliderHandle>,
    /// The ground's colliders (`super::ground`).
    ground: Vec<ColliderHandle>,
}

/// Height of the body at the zero configuration, before [`Simulation::reset`] places it, m.
const BUILD_HEIGHT: f32 = 0.2;

/// The solver settings: the options' step and iterations, and the settings docs/DESIGN.md §4
/// explains (friction in the bias pass, one stabilisation pass, no contact recycling, the
/// stiffer static contacts).
fn configure_solver(ip: &mut IntegrationParameters, options: &SimOptions) {
    ip.dt = options.physics_dt as f32;
    ip.num_solver_iterations = options.solver_iterations;
    ip.num_internal_pgs_iterations = options.pgs_iterations;
    ip.friction_in_bias_pass = true;
    ip.num_internal_stabilization_iterations = 1;
    ip.contact_recycling = false;
    ip.static_contact_softness.natural_frequency = CONTACT_NATURAL_FREQUENCY;
}

fn mass_properties(i: &crate::model::Inertial) -> MassProperties {
    MassProperties::new(v32(&i.com), i.mass as f32, v32(&i.inertia))
}

/// The floating body (the multibody's root), with the episode's physical variation.
fn add_body(
    world: &mut PhysicsWorld,
    model: &Model,
    variation: &PhysicsVariation,
) -> RigidBodyHandle {
    let mut body = model.body;
    if *variation != PhysicsVariation::default() {
        body.mass *= variation.body_mass_scale;
        body.inertia *= variation.body_mass_scale;
        body.com += variation.body_com_offset;
    }
    world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(0.0, 0.0, BUILD_HEIGHT))
            .can_sleep(false)
            .additional_mass_properties(mass_properties(&body)),
    )
}

/// A massless sensor that reports overlapping the ground.
fn sensor(shape: ColliderBuilder) -> ColliderBuilder {
    shape
        .density(0.0)
        .sensor(true)
        .collision_groups(InteractionGroups::new(
            SENSOR_GROUP,
            GROUND_GROUP,
            InteractionTestMode::And,
        ))
}

/// The 12 leg joints as they are inserted, in the chosen [`JointModel`].
struct JointsBuilder {
    model: JointModel,
    multibody: Vec<MultibodyJointHandle>,
    impulse: Vec<ImpulseJointHandle>,
}

impl JointsBuilder {
    fn new(model: JointModel) -> JointsBuilder {
        JointsBuilder {
            model,
            multibody: Vec::with_capacity(NUM_JOINTS),
            impulse: Vec::with_capacity(NUM_JOINTS),
        }
    }

    fn insert(
        &mut self,
        world: &mut PhysicsWorld,
        parent: RigidBodyHandle,
        child: RigidBodyHandle,
        joint: RevoluteJointBuilder,
    ) -> Result<(), Error> {
        match self.model {
            JointModel::Multibody => self.multibody.push(
                world
                    .multibody_joints
                    .insert(parent, child, joint, true)
                    .ok_or_else(|| Error::invalid("model", "multibody joint would close a loop"))?,
            ),
            JointModel::Impulse => self
                .impulse
                .push(world.impulse_joints.insert(parent, child, joint, true)),
        }
        Ok(())
    }

    fn finish(self) -> Joints {
        match self.model {
            JointModel::Multibody => {
                Joints::Multibody(self.multibody.try_into().expect("12 joints"))
            }
            JointModel::Impulse => Joints::Impulse(self.impulse.try_into().expect("12 joints")),
        }
    }
}

/// What [`add_leg`] made for one leg.
struct LegHandles {
    /// Hip-roll link, upper leg, lower leg.
    links: [RigidBodyHandle; JOINTS_PER_LEG],
    foot_body: RigidBodyHandle,
    foot: ColliderHandle,
    knee_sensor: ColliderHandle,
}

/// One leg at the zero configuration: its three links and servoed revolute joints, its foot
/// (a [`FOOT_MASS`] body with the ball collider, welded to the lower leg: module doc) and its
/// knee sensor.
fn add_leg(
    world: &mut PhysicsWorld,
    joints: &mut JointsBuilder,
    model: &Model,
    leg: Leg,
    body: RigidBodyHandle,
    friction: f32,
) -> Result<LegHandles, Error> {
    let p = model.leg(leg);
    let root = Vector::new(0.0, 0.0, BUILD_HEIGHT);
    let origins = [
        root + v32(&p.hip_position),
        root + v32(&(p.hip_position + p.roll_to_pitch)),
        root + v32(&(p.hip_position + p.roll_to_pitch + p.pitch_to_knee)),
    ];
    // The lower leg without its foot: same total mass and COM.
    let lower_mass = p.lower.mass - FOOT_MASS;
    let lower = crate::model::Inertial {
        mass: lower_mass,
        com: (p.lower.com * p.lower.mass - p.knee_to_foot * FOOT_MASS) / lower_mass,
        inertia: p.lower.inertia,
    };
    let inertials = [p.hip, p.upper, lower];
    let links: [RigidBodyHandle; JOINTS_PER_LEG] = std::array::from_fn(|k| {
        world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(origins[k])
                .can_sleep(false)
                .additional_mass_properties(mass_properties(&inertials[k])),
        )
    });
    let parents = [body, links[0], links[1]];
    for k in 0..JOINTS_PER_LEG {
        let (kp, kd) = (model.servo.kp[k], model.servo.kd[k]);
        let joint = RevoluteJointBuilder::new(joint_axis(k))
            .local_anchor1(v32(&joint_anchor(p, k)))
            .local_anchor2(Vector::ZERO)
            .limits([p.lower_limits[k] as f32, p.upper_limits[k] as f32])
            .motor_model(MotorModel::ForceBased)
            .motor_position(p.home[k] as f32, kp as f32, kd as f32)
            .motor_max_force(model.servo.torque_limit as f32);
        joints.insert(world, parents[k], links[k], joint)?;
    }
    let foot_inertia = (0.4 * FOOT_MASS * model.foot_radius * model.foot_radius) as f32;
    let foot_body = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(origins[2] + v32(&p.knee_to_foot))
            .can_sleep(false)
            .additional_mass_properties(MassProperties::new(
                Vector::ZERO,
                FOOT_MASS as f32,
                Vector::splat(foot_inertia),
            )),
    );
    let foot = world.colliders.insert_with_parent(
        ColliderBuilder::ball(model.foot_radius as f32)
            .density(0.0)
            .friction(friction)
            .collision_groups(InteractionGroups::new(
                FOOT_GROUP,
                GROUND_GROUP,
                InteractionTestMode::And,
            )),
        foot_body,
        &mut world.bodies,
    );
    world.impulse_joints.insert(
        links[2],
        foot_body,
        FixedJointBuilder::new()
            .local_anchor1(v32(&p.knee_to_foot))
            .local_anchor2(Vector::ZERO),
        true,
    );
    let knee_sensor = world.colliders.insert_with_parent(
        sensor(ColliderBuilder::ball(KNEE_SENSOR_RADIUS as f32)),
        links[2],
        &mut world.bodies,
    );
    Ok(LegHandles {
        links,
        foot_body,
        foot,
        knee_sensor,
    })
}

/// A LittleDog standing on the ground (flat, or a terrain: [`Simulation::set_terrain`]),
/// stepped at the control rate.
pub struct Simulation {
    world: PhysicsWorld,
    handles: Handles,
    model: Model,
    options: SimOptions,
    terrain: Option<TerrainGround>,
    variation: PhysicsVariation,
    kp: JointVector,
    kd: JointVector,
    state: SimState,
    /// The feet's contact points at the last readout (`super::foot_slip`).
    contact_points: ContactPoints,
    /// Impulse to apply during the next physics step (as force × dt: rapier's multibody
    /// dynamics reads link forces, not impulses).
    pending_push: Vector3<f64>,
}

impl Simulation {
    /// Builds the world with the robot standing at the home pose.
    pub fn new(model: &Model, options: SimOptions) -> Result<Simulation, Error> {
        model.validate()?;
        options.validate()?;
        let (world, handles) = Self::build(model, &options, None, &PhysicsVariation::default())?;
        let mut sim = Simulation {
            world,
            handles,
            model: model.clone(),
            options,
            terrain: None,
            variation: PhysicsVariation::default(),
            kp: JointVector::from_fn(|j, _| model.servo.kp[j % JOINTS_PER_LEG]),
            kd: JointVector::from_fn(|j, _| model.servo.kd[j % JOINTS_PER_LEG]),
            state: SimState::default(),
            contact_points: ContactPoints::default(),
            pending_push: Vector3::zeros(),
        };
        sim.reset(&model.home_pose(), 0.0, 0.0, 0.0)?;
        Ok(sim)
    }

    /// A fresh world with the robot at its zero configuration (legs straight down; the home
    /// pose is applied by [`Simulation::reset`]). Bodies, colliders and joints are inserted in
    /// a fixed order (the ground, the body, then leg by leg), which is rapier's solver order:
    /// the same order gives the same trajectory, bit for bit.
    fn build(
        model: &Model,
        options: &SimOptions,
        terrain: Option<&TerrainGround>,
        variation: &PhysicsVariation,
    ) -> Result<(PhysicsWorld, Handles), Error> {
        let friction = variation
            .friction
            .or(options.friction)
            .unwrap_or(model.friction) as f32;
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::new(0.0, 0.0, -model.gravity as f32);
        configure_solver(&mut world.integration_parameters, options);
        let ground = add_ground(&mut world, friction, terrain);
        let body = add_body(&mut world, model, variation);
        let mut sensors = vec![world.colliders.insert_with_parent(
            sensor(ColliderBuilder::cuboid(
                (model.body_size.x / 2.0) as f32,
                (model.body_size.y / 2.0) as f32,
                (model.body_size.z / 2.0) as f32,
            )),
            body,
            &mut world.bodies,
        )];
        let mut joints = JointsBuilder::new(options.joints);
        let mut legs = Vec::with_capacity(NUM_LEGS);
        for leg in Leg::ALL {
            let handles = add_leg(&mut world, &mut joints, model, leg, body, friction)?;
            sensors.push(handles.knee_sensor);
            legs.push(handles);
        }
        let handles = Handles {
            body,
            foot_bodies: std::array::from_fn(|i| legs[i].foot_body),
            links: std::array::from_fn(|j| legs[j / JOINTS_PER_LEG].links[j % JOINTS_PER_LEG]),
            joints: joints.finish(),
            feet: std::array::from_fn(|i| legs[i].foot),
            sensors,
            ground,
        };
        Ok((world, handles))
    }

    /// The ground the next [`Simulation::reset`] builds: a terrain's height map, or `None`
    /// for the flat ground at z = 0 (the default). The world in use keeps its ground until
    /// then.
    pub fn set_terrain(&mut self, map: Option<Arc<HeightMap>>) {
        let same = match (&self.terrain, &map) {
            (Some(t), Some(m)) => Arc::ptr_eq(&t.map, m),
            (None, None) => true,
            _ => false,
        };
        if !same {
            self.terrain = map.map(TerrainGround::new);
        }
    }

    /// The physical variation the next [`Simulation::reset`] builds (domain randomisation);
    /// fails, changing nothing, on a value out of its domain. The world in use keeps its
    /// physics until then.
    pub fn set_variation(&mut self, variation: PhysicsVariation) -> Result<(), Error> {
        variation.validate()?;
        self.variation = variation;
        Ok(())
    }

    /// The physical variation in use.
    pub fn variation(&self) -> &PhysicsVariation {
        &self.variation
    }

    /// The terrain's height map (`None` on the flat ground).
    pub fn terrain(&self) -> Option<&HeightMap> {
        self.terrain.as_ref().map(|t| t.map.as_ref())
    }

    /// The ground's height at (`x`, `y`), m (0 on the flat ground).
    pub fn ground_height(&self, x: f64, y: f64) -> f64 {
        self.terrain.as_ref().map_or(0.0, |t| t.map.height_at(x, y))
    }

    /// The top of the ground as rapier has it at (`x`, `y`): where a ray cast straight down
    /// from 10 m first meets one of the world's ground colliders, m. An independent check of
    /// [`Simulation::ground_height`] (`tests/terrain.rs`).
    pub fn ground_surface_at(&self, x: f64, y: f64) -> Option<f64> {
        let top = 10.0f32;
        let ray = Ray::new(
            Vector::new(x as f32, y as f32, top),
            Vector::new(0.0, 0.0, -1.0),
        );
        self.handles
            .ground
            .iter()
            .filter_map(|h| {
                let c = &self.world.colliders[*h];
                c.shape().cast_ray(c.position(), &ray, 2.0 * top, true)
            })
            .reduce(f32::min)
            .map(|toi| (top - toi) as f64)
    }

    /// The options in use.
    pub fn options(&self) -> &SimOptions {
        &self.options
    }

    /// The model simulated.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The latest readout.
    pub fn state(&self) -> &SimState {
        &self.state
    }

    /// Where rapier has the foot bodies' centres, m (the readout's `feet` come from the
    /// kinematics of the measured joint angles instead): for checking the joint model.
    pub fn foot_body_positions(&self) -> [Vector3<f64>; NUM_LEGS] {
        self.handles
            .foot_bodies
            .map(|h| v64(self.world.bodies[h].translation()))
    }

    /// Adds a linear impulse (N·s, world frame) to the body at its centre: an external push,
    /// felt at the next physics step. The impulse must be finite; an absurd one (used by the
    /// tests to provoke a blow-up) is applied as given.
    pub fn push(&mut self, impulse: &Vector3<f64>) -> Result<(), Error> {
        crate::error::ensure_finite("impulse", impulse.iter())?;
        self.pending_push += impulse;
        Ok(())
    }

    /// Places the robot at rest with joint angles `q`, its body level at yaw `yaw` over
    /// (`x`, `y`), and its lowest foot just above the ground (on a terrain, above the highest
    /// ground under a foot); servo targets are set to `q`.
    /// The world is rebuilt from scratch (rapier keeps warm-start impulses and contact caches
    /// across steps), so what follows a reset does not depend on what came before it.
    pub fn reset(&mut self, q: &JointVector, x: f64, y: f64, yaw: f64) -> Result<(), Error> {
        crate::error::ensure_finite("q", q.iter())?;
        crate::error::ensure_finite("reset position", [x, y, yaw].iter())?;
        if !self.model.within_limits(q) {
            return Err(Error::invalid(
                "q",
                "joint angles outside the position limits",
            ));
        }
        let (world, handles) = Self::build(
            &self.model,
            &self.options,
            self.terrain.as_ref(),
            &self.variation,
        )?;
        let v = &self.variation;
        self.kp = JointVector::from_fn(|j, _| self.model.servo.kp[j % JOINTS_PER_LEG] * v.kp_scale);
        self.kd = JointVector::from_fn(|j, _| self.model.servo.kd[j % JOINTS_PER_LEG] * v.kd_scale);
        self.world = world;
        self.handles = handles;
        self.pending_push = Vector3::zeros();
        let kin = Kinematics::new(&self.model, q);
        let lowest = kin.feet.iter().map(|f| f.z).fold(f64::INFINITY, f64::min);
        let mut z = -lowest + self.model.foot_radius + PLACEMENT_GAP;
        if let Some(t) = &self.terrain {
            let yawed = UnitQuaternion::from_euler_angles(0.0, 0.0, yaw);
            let under = kin
                .feet
                .iter()
                .map(|f| {
                    let p = yawed * f;
                    t.map.height_at(x + p.x, y + p.y)
                })
                .fold(f64::NEG_INFINITY, f64::max);
            z += under;
        }
        self.place_body(&Vector3::new(x, y, z), yaw);
        match &self.handles.joints {
            Joints::Multibody(_) => self.pose_multibody(q),
            Joints::Impulse(_) => self.pose_impulse_links(q),
        }
        self.place_feet();
        // A zero-length step applies the new poses and runs collision detection.
        let w = &mut self.world;
        let dt = w.integration_parameters.dt;
        w.integration_parameters.dt = 0.0;
        w.step();
        w.integration_parameters.dt = dt;
        self.state = SimState {
            q_target: *q,
            ..SimState::default()
        };
        if !self.read_state(0.0, [Vector3::zeros(); NUM_LEGS], 0) {
            return Err(Error::invalid(
                "q",
                "the placed robot reads out non-finite values",
            ));
        }
        Ok(())
    }

    /// Puts the body at `position`, level at `yaw`, at rest.
    fn place_body(&mut self, position: &Vector3<f64>, yaw: f64) {
        let orientation = UnitQuaternion::from_euler_angles(0.0, 0.0, yaw);
        let b = &mut self.world.bodies[self.handles.body];
        b.set_position(Pose::from_parts(v32(position), q32(&orientation)), true);
        b.set_linvel(Vector::ZERO, true);
        b.set_angvel(Vector::ZERO, true);
    }

    /// Multibody joints: sets the coordinates to `q` and the servo targets to `q`, removes the
    /// multibody's default damping, zeroes its velocity, moves the links to match, and sets
    /// how often its mass matrix is rebuilt ([`SimOptions::mass_matrix`]).
    fn pose_multibody(&mut self, q: &JointVector) {
        let Joints::Multibody(joints) = &self.handles.joints else {
            return;
        };
        let w = &mut self.world;
        for (j, h) in joints.iter().enumerate() {
            let (mb, id) = w.multibody_joints.get_mut(*h).expect("joint handle");
            let link = mb.link_mut(id).expect("link");
            let current = link.joint.coords()[3];
            link.joint.apply_displacement(&[q[j] as f32 - current]);
            link.joint.data.set_motor(
                JointAxis::AngX,
                q[j] as f32,
                0.0,
                self.kp[j] as f32,
                self.kd[j] as f32,
            );
        }
        let (mb, _) = w.multibody_joints.get_mut(joints[0]).expect("joint handle");
        mb.set_mass_matrix_once_per_step(self.options.mass_matrix == MassMatrixUpdate::Step);
        mb.damping_mut().fill(0.0);
        mb.generalized_velocity_mut().fill(0.0);
        mb.forward_kinematics(&w.bodies, true);
        mb.update_rigid_bodies(&mut w.bodies, true);
    }

    /// Impulse joints: places every link at joint angles `q` by hand (child = parent ·
    /// (anchor, rotation about the axis by q); the child's anchor is its origin and both joint
    /// frames share the rotation taking x to the axis), at rest, with servo targets `q`.
    fn pose_impulse_links(&mut self, q: &JointVector) {
        let Joints::Impulse(joints) = &self.handles.joints else {
            return;
        };
        let w = &mut self.world;
        let root = *w.bodies[self.handles.body].position();
        for leg in Leg::ALL {
            let p = self.model.leg(leg);
            let mut parent = root;
            for k in 0..JOINTS_PER_LEG {
                let j = leg.first_joint() + k;
                let pose = parent
                    * Pose::from_parts(
                        v32(&joint_anchor(p, k)),
                        Rotation::from_axis_angle(joint_axis(k), q[j] as f32),
                    );
                let b = &mut w.bodies[self.handles.links[j]];
                b.set_position(pose, true);
                b.set_linvel(Vector::ZERO, true);
                b.set_angvel(Vector::ZERO, true);
                parent = pose;
            }
        }
        for (j, h) in joints.iter().enumerate() {
            w.impulse_joints
                .get_mut(*h, true)
                .expect("joint handle")
                .data
                .set_motor(
                    JointAxis::AngX,
                    q[j] as f32,
                    0.0,
                    self.kp[j] as f32,
                    self.kd[j] as f32,
                );
        }
    }

    /// Puts each foot body at its lower leg's foot point, at rest.
    fn place_feet(&mut self) {
        let w = &mut self.world;
        for leg in Leg::ALL {
            let i = leg.index();
            let lower_link = self.handles.links[leg.first_joint() + JOINTS_PER_LEG - 1];
            let lower = *w.bodies[lower_link].position();
            let foot = lower * Pose::from_translation(v32(&self.model.leg(leg).knee_to_foot));
            let b = &mut w.bodies[self.handles.foot_bodies[i]];
            b.set_position(foot, true);
            b.set_linvel(Vector::ZERO, true);
            b.set_angvel(Vector::ZERO, true);
        }
    }

    /// Sets every joint's servo: position target, velocity reference, the model's gains.
    fn set_motors(&mut self, q_target: &JointVector, qdot_target: &JointVector) {
        for j in 0..NUM_JOINTS {
            let data = match &self.handles.joints {
                Joints::Multibody(joints) => {
                    let (mb, id) = self
                        .world
                        .multibody_joints
                        .get_mut(joints[j])
                        .expect("joint handle");
                    &mut mb.link_mut(id).expect("link").joint.data
                }
                Joints::Impulse(joints) => {
                    &mut self
                        .world
                        .impulse_joints
                        .get_mut(joints[j], true)
                        .expect("joint handle")
                        .data
                }
            };
            data.set_motor(
                JointAxis::AngX,
                q_target[j] as f32,
                qdot_target[j] as f32,
                self.kp[j] as f32,
                self.kd[j] as f32,
            );
        }
    }

    /// One control period: the servos track `command`'s targets ([`JointCommand::target`], the
    /// position targets plus any offsets, with its velocity reference in their damping term)
    /// for `control_dt / physics_dt` physics steps.
    pub fn step(&mut self, command: &JointCommand) -> Result<(), Error> {
        let (q_target, qdot_target) = (command.target(), command.velocity());
        self.set_motors(&q_target, qdot_target);
        let n = self.options.substeps();
        let mut force_sum = [Vector3::zeros(); NUM_LEGS];
        let inv_dt = 1.0 / self.world.integration_parameters.dt as f64;
        if !self.state.diverged {
            for k in 0..n {
                let pushing = k == 0 && self.pending_push != Vector3::zeros();
                if pushing {
                    let force = self.pending_push / self.options.physics_dt;
                    self.world.bodies[self.handles.body].add_force(v32(&force), true);
                }
                // rapier panics (e.g. clamping with NaN bounds in its motor constraints) once
                // its state is no longer finite: treat that as the blow-up it is.
                let stepped =
                    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| self.world.step()));
                if pushing {
                    self.world.bodies[self.handles.body].reset_forces(true);
                    self.pending_push = Vector3::zeros();
                }
                let body = &self.world.bodies[self.handles.body];
                let finite = body.translation().is_finite()
                    && body.linvel().is_finite()
                    && body.angvel().is_finite();
                if stepped.is_err() || !finite {
                    self.state.diverged = true;
                    break;
                }
                for (i, foot) in self.handles.feet.iter().enumerate() {
                    for ground in &self.handles.ground {
                        if let Some(pair) = self.world.narrow_phase.contact_pair(*foot, *ground) {
                            let sign = if pair.collider2 == *foot { 1.0 } else { -1.0 };
                            force_sum[i] += v64(pair.total_impulse()) * (sign * inv_dt);
                        }
                    }
                }
            }
        }
        if self.state.diverged {
            // Keep the last finite readout; only the time advances.
            self.state.time += n as f64 * self.options.physics_dt;
            return Ok(());
        }
        let time = self.state.time + n as f64 * self.options.physics_dt;
        let mean = force_sum.map(|f| f / n as f64);
        let targets = (self.state.q_target, self.state.qdot_target);
        self.state.q_target = q_target;
        self.state.qdot_target = *qdot_target;
        if !self.read_state(time, mean, n) {
            // Joints or contact forces blew up while the body stayed finite: a blow-up too,
            // and the readout stays the last finite one.
            (self.state.q_target, self.state.qdot_target) = targets;
            self.state.diverged = true;
            self.state.time = time;
        }
        Ok(())
    }

    /// Reads the world into the state; returns false, writing nothing, if the readout has a
    /// NaN or infinite value.
    fn read_state(&mut self, time: f64, forces: [Vector3<f64>; NUM_LEGS], substeps: usize) -> bool {
        let w = &self.world;
        let b = &w.bodies[self.handles.body];
        let mut q = JointVector::zeros();
        let mut qdot = JointVector::zeros();
        for j in 0..NUM_JOINTS {
            q[j] = match &self.handles.joints {
                Joints::Multibody(joints) => {
                    let (mb, id) = w.multibody_joints.get(joints[j]).expect("joint handle");
                    mb.link(id).expect("link").joint.coords()[3] as f64
                }
                Joints::Impulse(joints) => {
                    let joint = w.impulse_joints.get(joints[j]).expect("joint handle");
                    let revolute = joint.data.as_revolute().expect("revolute joint");
                    revolute.angle(
                        w.bodies[joint.body1()].rotation(),
                        w.bodies[joint.body2()].rotation(),
                    ) as f64
                }
            };
        }
        if substeps > 0 {
            let elapsed = substeps as f64 * self.options.physics_dt;
            qdot = (q - self.state.q) / elapsed;
        }
        let finite = q.iter().chain(qdot.iter()).all(|x| x.is_finite())
            && forces.iter().all(|f| f.iter().all(|x| x.is_finite()))
            && b.translation().is_finite()
            && b.rotation().is_finite()
            && b.linvel().is_finite()
            && b.angvel().is_finite();
        if !finite {
            return false;
        }
        let non_foot_contact = self.handles.sensors.iter().any(|s| {
            self.handles
                .ground
                .iter()
                .any(|g| w.narrow_phase.intersection_pair(*s, *g) == Some(true))
        });
        let poses = foot_poses(&w.bodies, &self.handles.foot_bodies);
        let directions = std::array::from_fn(|i| {
            let (foot, ground) = (self.handles.feet[i], &self.handles.ground);
            contact_direction(&w.narrow_phase, foot, ground, self.model.foot_radius)
        });
        let slip = match substeps {
            0 => {
                self.contact_points = ContactPoints::new(&poses, &directions);
                [0.0; NUM_LEGS]
            }
            _ => self.contact_points.advance(&poses, &directions),
        };
        let limit = self.model.servo.torque_limit;
        let s = &mut self.state;
        s.foot_slip = slip;
        s.time = time;
        s.base_position = v64(b.translation());
        s.base_orientation = q64(b.rotation());
        s.base_linear_velocity = v64(b.linvel());
        s.base_angular_velocity = v64(b.angvel());
        s.torques = JointVector::from_fn(|j, _| {
            (self.kp[j] * (s.q_target[j] - q[j]) + self.kd[j] * (s.qdot_target[j] - qdot[j]))
                .clamp(-limit, limit)
        });
        s.q = q;
        s.qdot = qdot;
        s.foot_forces = forces;
        s.non_foot_contact = non_foot_contact;
        s.update_derived(&self.model);
        if let Some(t) = &self.terrain {
            let sum: f64 = s.feet.iter().map(|f| t.map.height_at(f.x, f.y)).sum();
            s.ground_height = sum / NUM_LEGS as f64;
        }
        true
    }
}
