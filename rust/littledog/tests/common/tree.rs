//! Multibody trees for the sparse-versus-dense tests and benchmarks of the vendored rapier3d
//! (vendor/README.md): LittleDog's tree and random trees, with random states.

use littledog::model::{Leg, Model, JOINTS_PER_LEG};
use nalgebra::{DMatrix, DVector};
use rand::Rng;
use rapier3d::dynamics::MassMatrixInverse;
use rapier3d::prelude::*;

/// A tree of rigid bodies joined by multibody joints.
pub struct Tree {
    pub world: PhysicsWorld,
    pub root: RigidBodyHandle,
    pub joints: Vec<MultibodyJointHandle>,
}

fn random_unit(rng: &mut impl Rng) -> Vector {
    loop {
        let v = Vector::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        if v.length() > 0.2 {
            return v.normalize();
        }
    }
}

fn random_mass(rng: &mut impl Rng, mass: f32) -> MassProperties {
    let r = rng.random_range(0.01..0.1f32);
    let i = 0.4 * mass * r * r;
    MassProperties::new(
        Vector::new(
            rng.random_range(-0.02..0.02),
            rng.random_range(-0.02..0.02),
            rng.random_range(-0.02..0.02),
        ),
        mass,
        Vector::new(
            i * rng.random_range(0.5..2.0),
            i * rng.random_range(0.5..2.0),
            i * rng.random_range(0.5..2.0),
        ),
    )
}

fn dynamic(mass: MassProperties) -> RigidBodyBuilder {
    RigidBodyBuilder::dynamic()
        .can_sleep(false)
        .additional_mass_properties(mass)
}

/// LittleDog's tree: the body and four legs of three revolute joints, with the model's
/// masses, anchors and limits, and servo-like PD motors.
pub fn littledog_tree() -> Tree {
    let model = Model::littledog();
    let mut world = PhysicsWorld::new();
    let v = |x: &nalgebra::Vector3<f64>| Vector::new(x.x as f32, x.y as f32, x.z as f32);
    let inertial = |i: &littledog::model::Inertial| {
        MassProperties::new(v(&i.com), i.mass as f32, v(&i.inertia))
    };
    let root = world.bodies.insert(dynamic(inertial(&model.body)));
    let mut joints = Vec::new();
    for leg in Leg::ALL {
        let p = model.leg(leg);
        let anchors = [p.hip_position, p.roll_to_pitch, p.pitch_to_knee];
        let mut parent = root;
        for (k, link) in [p.hip, p.upper, p.lower].iter().enumerate() {
            let child = world.bodies.insert(dynamic(inertial(link)));
            let axis = if k == 0 { Vector::X } else { Vector::Y };
            let joint = RevoluteJointBuilder::new(axis)
                .local_anchor1(v(&anchors[k]))
                .limits([p.lower_limits[k] as f32, p.upper_limits[k] as f32])
                .motor_model(MotorModel::ForceBased)
                .motor_position(p.home[k] as f32, 7.5, 0.1)
                .motor_max_force(3.0);
            joints.push(
                world
                    .multibody_joints
                    .insert(parent, child, joint, true)
                    .unwrap(),
            );
            parent = child;
        }
    }
    assert_eq!(joints.len(), 4 * JOINTS_PER_LEG);
    Tree {
        world,
        root,
        joints,
    }
    .settle()
}

/// A random tree of `links` links on a free or fixed root: each link hangs from a random
/// earlier one by a revolute joint about a random axis (with limits and a motor), a spherical
/// joint or a prismatic one, with random masses from 10 g to 2 kg.
pub fn random_tree(rng: &mut impl Rng, links: usize, fixed_root: bool) -> Tree {
    let mut world = PhysicsWorld::new();
    let root_mass = random_mass(rng, 2.0);
    let root = world.bodies.insert(if fixed_root {
        RigidBodyBuilder::fixed()
    } else {
        dynamic(root_mass)
    });
    let mut bodies = vec![root];
    let mut joints = Vec::new();
    for _ in 0..links {
        let parent = bodies[rng.random_range(0..bodies.len())];
        let mass = rng.random_range(0.01..2.0);
        let child = world.bodies.insert(dynamic(random_mass(rng, mass)));
        let anchor = random_unit(rng) * rng.random_range(0.02..0.1);
        let joint: GenericJoint = match rng.random_range(0..3) {
            0 => RevoluteJointBuilder::new(random_unit(rng))
                .local_anchor1(anchor)
                .limits([-0.3, 0.3])
                .motor_model(MotorModel::ForceBased)
                .motor_position(0.1, 5.0, 0.1)
                .into(),
            1 => SphericalJointBuilder::new().local_anchor1(anchor).into(),
            _ => PrismaticJointBuilder::new(random_unit(rng))
                .local_anchor1(anchor)
                .into(),
        };
        joints.push(
            world
                .multibody_joints
                .insert(parent, child, joint, true)
                .unwrap(),
        );
        bodies.push(child);
    }
    Tree {
        world,
        root,
        joints,
    }
    .settle()
}

impl Tree {
    pub fn multibody(&mut self) -> &mut Multibody {
        self.world
            .multibody_joints
            .get_mut(self.joints[0])
            .unwrap()
            .0
    }

    /// A zero-length step, which computes the bodies' mass properties.
    fn settle(mut self) -> Tree {
        let dt = self.world.integration_parameters.dt;
        self.world.integration_parameters.dt = 0.0;
        self.world.step();
        self.world.integration_parameters.dt = dt;
        self
    }

    /// Random joint coordinates (±0.4 rad or m, limited joints from 0.1 rad below to 0.1 rad
    /// above their range), generalized velocities (±2) and root pose.
    pub fn randomize(&mut self, rng: &mut impl Rng) {
        let pose = Pose::from_parts(
            Vector::new(0.0, 0.0, 0.3),
            Rotation::from_scaled_axis(random_unit(rng) * rng.random_range(0.0..0.5)),
        );
        self.world.bodies[self.root].set_position(pose, true);
        for h in self.joints.clone() {
            let (mb, id) = self.world.multibody_joints.get_mut(h).unwrap();
            let joint = &mut mb.link_mut(id).unwrap().joint;
            // A limited revolute joint goes anywhere from 0.1 rad below its range to 0.1 rad
            // above it, so that some limits start violated.
            let disp: Vec<f32> = if joint.data.limit_axes.contains(JointAxesMask::ANG_X) {
                let lim = joint.data.limits[3];
                let q = rng.random_range(lim.min - 0.1..lim.max + 0.1);
                vec![q - joint.coords()[3]]
            } else {
                (0..joint.ndofs())
                    .map(|_| rng.random_range(-0.4..0.4))
                    .collect()
            };
            joint.apply_displacement(&disp);
        }
        let w = &mut self.world;
        let mb = w.multibody_joints.get_mut(self.joints[0]).unwrap().0;
        for x in mb.generalized_velocity_mut().iter_mut() {
            *x = rng.random_range(-2.0..2.0);
        }
        mb.forward_kinematics(&w.bodies, true);
        mb.update_rigid_bodies(&mut w.bodies, true);
    }

    /// The two augmented mass matrices of the current state, assembled on the dense or the
    /// sparse path, and the solution of `M·x = b` by that path's factorization.
    pub fn assemble(
        &mut self,
        dense: bool,
        b: &DVector<f32>,
    ) -> (DMatrix<f32>, DMatrix<f32>, DVector<f32>) {
        let w = &mut self.world;
        let mb = w.multibody_joints.get_mut(self.joints[0]).unwrap().0;
        mb.set_dense_mass_matrix(dense);
        mb.forward_kinematics(&w.bodies, false);
        mb.update_velocities(&mut w.bodies);
        mb.update_mass_matrix(1e-3, &w.bodies);
        let is_ltdl = matches!(mb.inv_augmented_mass(), MassMatrixInverse::Ltdl(_));
        assert_eq!(is_ltdl, !dense, "the sparse path factors along the tree");
        let (m, acc) = mb.augmented_mass();
        let mut x = b.clone();
        assert!(mb.inv_augmented_mass().solve_mut(&mut x));
        (m.clone(), acc.clone(), x)
    }
}
