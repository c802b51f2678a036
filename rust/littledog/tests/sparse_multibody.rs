//! The vendored rapier3d's tree-sparse multibody (vendor/README.md) against rapier's own dense
//! path, on random states of random trees and of LittleDog's: the two mass matrices, the
//! solutions of the factorization (beside an f64 solve of the same matrix), and whole physics
//! steps with gravity, PD motors and active joint limits.

mod common;

use common::tree::{littledog_tree, random_tree, Tree};
use nalgebra::{DMatrix, DVector};
use rand::Rng;
use rapier3d::prelude::*;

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

/// The mass matrix kept from a step's first substep (`Multibody::set_mass_matrix_once_per_step`,
/// the project's default through `SimOptions::mass_matrix`): with one substep it is rapier's
/// step bit for bit (there is no later substep), and with five its error against a step of
/// 50 substeps (every substep's mass matrix: the time-converged reference) is of the size of
/// the five-substep discretisation error itself, not larger.
#[test]
fn mass_matrix_once_per_step_keeps_the_discretisation_error() {
    let mut rng = common::rng(5);
    let builders: [&dyn Fn(&mut rand_chacha::ChaCha8Rng) -> Tree; 2] =
        [&|_| littledog_tree(), &|rng| random_tree(rng, 9, false)];
    for (t, build) in builders.iter().enumerate() {
        let seed: u64 = rng.random();
        let run = |substeps: usize, once: bool, steps: usize| {
            let mut rng = common::rng(seed);
            let mut tree = build(&mut rng);
            tree.randomize(&mut rng);
            tree.world.integration_parameters.dt = 0.005;
            tree.world.integration_parameters.num_solver_iterations = substeps;
            tree.multibody().set_mass_matrix_once_per_step(once);
            for _ in 0..steps {
                tree.world.step();
            }
            tree.multibody().generalized_velocity().clone_owned()
        };
        for steps in [1, 10] {
            let [a, b] = [false, true].map(|once| run(1, once, steps));
            assert_eq!(a, b, "tree {t}: one substep, {steps} steps: bit for bit");
            let reference = run(50, false, steps);
            let every = (run(5, false, steps) - &reference).amax();
            let once = (run(5, true, steps) - &reference).amax();
            assert!(
                every > 0.0,
                "tree {t}: five substeps are not converged in time"
            );
            assert!(
                once <= 1.25 * every,
                "tree {t}, {steps} steps: error {once:e} with the first substep's mass matrix, \
                 {every:e} with every substep's"
            );
        }
    }
}
