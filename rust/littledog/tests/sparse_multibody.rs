//! The vendored rapier3d's tree-sparse multibody (vendor/README.md) against rapier's own dense
//! path, on random states of random trees and of LittleDog's: the two mass matrices, the
//! solutions of the factorization (beside an f64 solve of the same matrix), and whole physics
//! steps with gravity, PD motors and active joint limits.

mod common;

use littledog::model::{Leg, Model, JOINTS_PER_LEG};
use nalgebra::{DMatrix, DVector};
use rand::Rng;
use rapier3d::dynamics::MassMatrixInverse;
use rapier3d::prelude::*;

/// A tree of rigid bodies joined by multibody joints.
struct Tree {
    world: PhysicsWorld,
    root: RigidBodyHandle,
    joints: Vec<MultibodyJointHandle>,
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
fn littledog_tree() -> Tree {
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
fn random_tree(rng: &mut impl Rng, links: usize, fixed_root: bool) -> Tree {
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
    fn multibody(&mut self) -> &mut Multibody {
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
    fn randomize(&mut self, rng: &mut impl Rng) {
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
    fn assemble(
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

/// How many joint limits are violated, so that their constraints are active in the next step.
fn active_limits(tree: &mut Tree) -> usize {
    let mut n = 0;
    for h in tree.joints.clone() {
        let (mb, id) = tree.world.multibody_joints.get(h).unwrap();
        let joint = &mb.link(id).unwrap().joint;
        if joint.data.limit_axes.contains(JointAxesMask::ANG_X) {
            let (lim, q) = (joint.data.limits[3], joint.coords()[3]);
            n += usize::from(q < lim.min || q > lim.max);
        }
    }
    n
}

fn rel_diff(a: &DMatrix<f32>, b: &DMatrix<f32>) -> f32 {
    (a - b).amax() / b.amax()
}

/// `‖x − x_ref‖ / ‖x_ref‖` with `x_ref` the f64 solve of `m·x = b`.
fn solve_error(m: &DMatrix<f32>, b: &DVector<f32>, x: &DVector<f32>) -> f64 {
    let m64 = m.map(f64::from);
    let x_ref = m64.lu().solve(&b.map(f64::from)).unwrap();
    (x.map(f64::from) - &x_ref).norm() / x_ref.norm()
}

fn check_against_dense(tree: &mut Tree, rng: &mut impl Rng, label: &str) {
    for state in 0..10 {
        tree.randomize(rng);
        let n = tree.multibody().ndofs();
        let b = DVector::from_fn(n, |_, _| rng.random_range(-1.0..1.0f32));
        let (m_d, acc_d, x_d) = tree.assemble(true, &b);
        let (m_s, acc_s, x_s) = tree.assemble(false, &b);
        let (dm, dacc) = (rel_diff(&m_s, &m_d), rel_diff(&acc_s, &acc_d));
        assert!(
            dm < 2e-6,
            "{label} state {state}: mass matrix differs by {dm:e}"
        );
        assert!(
            dacc < 2e-6,
            "{label} state {state}: Coriolis matrix differs by {dacc:e}"
        );
        assert!(
            (&m_s - m_s.transpose()).amax() == 0.0,
            "{label}: the sparse mass matrix is exactly symmetric"
        );
        // Both factorizations solve the same f32 matrix; measured against an f64 solve, the
        // tree LᵀDL is as accurate as rapier's LU (within 10x, or at f32's rounding).
        let (e_d, e_s) = (solve_error(&m_d, &b, &x_d), solve_error(&m_d, &b, &x_s));
        assert!(
            e_s <= 10.0 * e_d + 1e-5,
            "{label} state {state}: LTDL error {e_s:e}, LU error {e_d:e}"
        );
    }
}

#[test]
fn littledog_mass_matrix_and_solves_match_the_dense_path() {
    let mut rng = common::rng(1);
    let mut tree = littledog_tree();
    assert_eq!(tree.multibody().ndofs(), 18);
    check_against_dense(&mut tree, &mut rng, "littledog");
}

#[test]
fn random_trees_match_the_dense_path() {
    let mut rng = common::rng(2);
    for t in 0..8 {
        let fixed = t % 2 == 1;
        let mut tree = random_tree(&mut rng, 3 + 2 * t, fixed);
        check_against_dense(
            &mut tree,
            &mut rng,
            &format!("tree {t} (fixed root: {fixed})"),
        );
    }
}

/// Physics steps with gravity, motors and limits from the same random state, one world on
/// each path: the generalized velocities and the link positions agree to f32 rounding.
#[test]
fn physics_steps_match_the_dense_path() {
    let mut rng = common::rng(3);
    let builders: [&dyn Fn(&mut rand_chacha::ChaCha8Rng) -> Tree; 2] =
        [&|_| littledog_tree(), &|rng| random_tree(rng, 9, false)];
    for (t, build) in builders.iter().enumerate() {
        let seed: u64 = rng.random();
        let [mut dense, mut sparse] = [true, false].map(|dense| {
            let mut rng = common::rng(seed);
            let mut tree = build(&mut rng);
            tree.randomize(&mut rng);
            tree.multibody().set_dense_mass_matrix(dense);
            tree
        });
        let mut limited = 0;
        for _ in 0..20 {
            limited += active_limits(&mut dense);
            dense.world.step();
            sparse.world.step();
            let vd = dense.multibody().generalized_velocity().clone_owned();
            let vs = sparse.multibody().generalized_velocity().clone_owned();
            assert!(vd.amax() > 0.1, "tree {t}: the state moves");
            let dv = (&vs - &vd).amax() / vd.amax();
            assert!(dv < 1e-4, "tree {t}: velocities differ by {dv:e}");
            for (hd, hs) in dense.joints.iter().zip(&sparse.joints) {
                let link_position = |tree: &Tree, h: MultibodyJointHandle| {
                    let (mb, id) = tree.world.multibody_joints.get(h).unwrap();
                    tree.world.bodies[mb.link(id).unwrap().rigid_body_handle()].translation()
                };
                let d = (link_position(&dense, *hd) - link_position(&sparse, *hs)).length();
                assert!(d < 1e-5, "tree {t}: a link moved {d:e} m apart");
            }
        }
        assert!(
            limited > 0,
            "tree {t}: some joint limit is active during the steps"
        );
    }
}
