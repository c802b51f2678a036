//! Property tests over the environment step with arbitrary action sequences (the bounded
//! stand-in for a fuzzer: `cargo fuzz` needs a nightly toolchain this project does not use).
//! Whatever the actions — wrong lengths, NaN, ±inf, huge values, pushes — a step either
//! succeeds or returns an error, never panics, and the observation stays finite.

use littledog::controller::ControllerKind;
use littledog::env::{ActionMode, CrawlEnv, EnvOptions, OBS_DIM};
use nalgebra::Vector3;
use proptest::prelude::*;

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => -2.0..2.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => prop_oneof![Just(1e300), Just(-1e300), Just(f64::MAX), Just(f64::MIN_POSITIVE)],
    ]
}

#[derive(Clone, Debug)]
enum Op {
    Step(Vec<f64>),
    Push([f64; 3]),
    Reset(Option<u64>),
}

fn op(dim: usize) -> impl Strategy<Value = Op> {
    prop_oneof![
        12 => prop::collection::vec(value(), dim..=dim).prop_map(Op::Step),
        2 => prop::collection::vec(value(), 0..=14).prop_map(Op::Step),
        1 => (value(), value(), value()).prop_map(|(x, y, z)| Op::Push([x * 10.0, y * 10.0, z * 10.0])),
        1 => prop::option::of(any::<u64>()).prop_map(Op::Reset),
    ]
}

fn check(mode: ActionMode, ops: Vec<Op>) -> Result<(), TestCaseError> {
    let mut env = CrawlEnv::new(EnvOptions {
        mode,
        ..EnvOptions::default()
    })
    .unwrap();
    env.reset(Some(0)).unwrap();
    let mut obs = vec![0.0f32; OBS_DIM];
    for op in ops {
        match op {
            Op::Step(a) => {
                let valid =
                    a.len() == env.action_dim() && a.iter().all(|x| x.is_finite()) && !env.done();
                let out = env.step(&a);
                prop_assert_eq!(out.is_ok(), valid, "action {:?}", a);
            }
            Op::Push(p) => {
                let _ = env.push(&Vector3::from(p));
            }
            Op::Reset(seed) => env.reset(seed).unwrap(),
        }
        env.observe(&mut obs);
        // The observation reads the state (rows of observation.rs's table, recomputed here):
        // joint angles and contact flags as they are, the gait one-hot with a single 1.
        let s = env.state();
        for j in 0..12 {
            prop_assert_eq!(obs[11 + j], (s.q[j] as f32).clamp(-100.0, 100.0));
        }
        for (i, &c) in s.contacts.iter().enumerate() {
            prop_assert_eq!(obs[47 + i], f32::from(u8::from(c)));
        }
        let leg = env.gait().leg().index();
        for i in 0..4 {
            prop_assert_eq!(obs[51 + i], f32::from(u8::from(i == leg)));
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn task_env_never_panics(ops in prop::collection::vec(op(6), 1..40)) {
        check(ActionMode::Task(ControllerKind::Hybrid), ops)?;
    }

    #[test]
    fn joint_env_never_panics(ops in prop::collection::vec(op(12), 1..40)) {
        check(ActionMode::Joint, ops)?;
    }
}
