//! The crawl environments: determinism, batched = single, bad actions change nothing, random
//! policies stay finite, and the reward terms follow their formulas.

use littledog::controller::ControllerKind;
use littledog::env::{ActionMode, AutoReset, CrawlBatch, CrawlEnv, EnvOptions, OBS_DIM};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn actions(seed: u64, n: usize, dim: usize) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| (0..dim).map(|_| rng.random_range(-1.0..1.0)).collect())
        .collect()
}

fn rollout(env: &mut CrawlEnv, seed: u64, acts: &[Vec<f64>]) -> Vec<u32> {
    env.reset(Some(seed)).unwrap();
    let mut trace = Vec::new();
    let mut obs = vec![0.0f32; OBS_DIM];
    for a in acts {
        if env.done() {
            env.reset(None).unwrap();
        }
        let out = env.step(a).unwrap();
        env.observe(&mut obs);
        trace.extend(obs.iter().map(|x| x.to_bits()));
        trace.push((out.terms.total() as f32).to_bits());
        trace.push(out.terminated as u32);
    }
    trace
}

#[test]
fn same_seed_same_trajectory() {
    for mode in [ActionMode::Task(ControllerKind::Hybrid), ActionMode::Joint] {
        let opts = EnvOptions {
            mode,
            ..EnvOptions::default()
        };
        let acts = actions(1, 200, mode.dim());
        let mut a = CrawlEnv::new(opts).unwrap();
        let mut b = CrawlEnv::new(opts).unwrap();
        assert_eq!(rollout(&mut a, 7, &acts), rollout(&mut b, 7, &acts));
        assert_ne!(rollout(&mut a, 7, &acts), rollout(&mut b, 8, &acts));
    }
}

/// The reward terms against the documented formulas, recomputed from the public state before
/// and after each step and from the action as given (out of range, so the clipping counts):
/// forward = w·min(ΔCOM_x/Δt, cap), alive = w unless the episode ended, control = −w·mean of the
/// clipped action squared, tilt = −w·(angle of the body's z axis from the vertical)².
#[test]
fn reward_terms_follow_their_formulas() {
    let opts = EnvOptions::default();
    let w = opts.reward;
    let dt = opts.sim.control_dt;
    let mut env = CrawlEnv::new(opts).unwrap();
    env.reset(Some(4)).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let mut ended = 0;
    for _ in 0..400 {
        if env.done() {
            env.reset(None).unwrap();
        }
        let a: Vec<f64> = (0..6).map(|_| rng.random_range(-1.5..1.5)).collect();
        let x_before = env.state().com.x;
        let out = env.step(&a).unwrap();
        let s = env.state();
        let t = out.terms;
        if out.diverged {
            continue;
        }
        let speed = (s.com.x - x_before) / dt;
        assert!(
            (t.forward - w.forward_reward_weight * speed.min(w.forward_speed_cap)).abs() < 1e-9
        );
        assert_eq!(
            t.survive,
            if out.terminated {
                0.0
            } else {
                w.healthy_reward
            }
        );
        let mean_sq = a.iter().map(|x| x.clamp(-1.0, 1.0).powi(2)).sum::<f64>() / 6.0;
        assert!((t.ctrl + w.ctrl_cost_weight * mean_sq).abs() < 1e-12);
        let q = s.base_orientation.quaternion();
        let tilt = (1.0 - 2.0 * (q.i * q.i + q.j * q.j))
            .clamp(-1.0, 1.0)
            .acos();
        assert!((t.tilt + w.tilt_cost_weight * tilt * tilt).abs() < 1e-9);
        assert!(t.stability.abs() <= w.stability_reward_weight * 0.05 + 1e-12);
        ended += usize::from(out.terminated);
    }
    assert!(
        ended > 0,
        "some episode ended, so the survive term's zero is checked"
    );
}

#[test]
fn bad_actions_are_errors_and_change_nothing() {
    let mut env = CrawlEnv::new(EnvOptions::default()).unwrap();
    let acts = actions(2, 30, 6);
    let reference = rollout(&mut env, 3, &acts);
    env.reset(Some(3)).unwrap();
    let mut trace = Vec::new();
    let mut obs = vec![0.0f32; OBS_DIM];
    for a in &acts {
        assert!(env.step(&[0.0; 5]).is_err());
        assert!(env.step(&[f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0]).is_err());
        assert!(env.step(&[f64::INFINITY, 0.0, 0.0, 0.0, 0.0, 0.0]).is_err());
        let out = env.step(a).unwrap();
        env.observe(&mut obs);
        trace.extend(obs.iter().map(|x| x.to_bits()));
        trace.push((out.terms.total() as f32).to_bits());
        trace.push(out.terminated as u32);
    }
    assert_eq!(trace, reference);
}

#[test]
fn batch_equals_single_environments_for_any_thread_count() {
    let opts = EnvOptions::default();
    let n = 3;
    let steps = 150;
    let acts: Vec<Vec<Vec<f64>>> = (0..n).map(|i| actions(10 + i as u64, steps, 6)).collect();
    let mut singles: Vec<Vec<f32>> = Vec::new();
    for i in 0..n {
        let mut env = CrawlEnv::new(opts).unwrap();
        env.reset(Some(100 + i as u64)).unwrap();
        let mut obs = vec![0.0f32; OBS_DIM];
        let mut trace = Vec::new();
        for a in &acts[i] {
            if env.done() {
                break;
            }
            env.step(a).unwrap();
            env.observe(&mut obs);
            trace.extend_from_slice(&obs);
        }
        singles.push(trace);
    }
    for threads in [1, 2, 3] {
        let mut batch = CrawlBatch::new(n, opts, AutoReset::NextStep, None, threads).unwrap();
        let seeds: Vec<Option<u64>> = (0..n).map(|i| Some(100 + i as u64)).collect();
        batch.reset(&seeds).unwrap();
        let mut traces = vec![Vec::new(); n];
        let mut alive = vec![true; n];
        for k in 0..steps {
            let flat: Vec<f64> = (0..n).flat_map(|i| acts[i][k].clone()).collect();
            let out = batch.step(&flat).unwrap();
            for i in 0..n {
                if alive[i] {
                    traces[i].extend_from_slice(&out.obs[i * OBS_DIM..(i + 1) * OBS_DIM]);
                    alive[i] = !(out.terminated[i] || out.truncated[i]);
                }
            }
        }
        for i in 0..n {
            let bits = |v: &Vec<f32>| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(
                bits(&traces[i]),
                bits(&singles[i]),
                "env {i}, {threads} threads"
            );
        }
    }
}

#[test]
fn same_step_autoreset_starts_each_episode_as_a_fresh_env_would() {
    // A random joint policy with a 300-step limit: an episode is truncated exactly at its
    // 300th step unless it fell first, and the observation returned with its end is the first
    // observation of a separately made environment reset with the episode's next seed.
    let limit = 300;
    let mut batch = CrawlBatch::new(
        2,
        EnvOptions::default(),
        AutoReset::SameStep,
        Some(limit),
        2,
    )
    .unwrap();
    batch.reset(&[Some(1), Some(2)]).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut length = [0u64; 2];
    let mut restarts = 0;
    for _ in 0..1500 {
        let a: Vec<f64> = (0..12).map(|_| rng.random_range(-1.0..1.0)).collect();
        let out = batch.step(&a).unwrap();
        for i in 0..2 {
            length[i] += 1;
            assert_eq!(
                out.truncated[i],
                !out.terminated[i] && length[i] == limit,
                "env {i} at step {}",
                length[i]
            );
            if out.terminated[i] || out.truncated[i] {
                let seed = batch.envs()[i].episode().0;
                let mut fresh = CrawlEnv::new(EnvOptions::default()).unwrap();
                fresh.reset(Some(seed)).unwrap();
                let mut first = vec![0.0f32; OBS_DIM];
                fresh.observe(&mut first);
                assert_eq!(out.obs[i * OBS_DIM..(i + 1) * OBS_DIM], first[..]);
                length[i] = 0;
                restarts += 1;
            }
        }
    }
    assert!(
        restarts >= 4,
        "at least the truncations at 300 and 600 of each env"
    );
}

#[test]
fn a_blow_up_ends_the_episode_as_diverged_and_spares_the_other_envs() {
    let opts = EnvOptions::default();
    let acts = actions(20, 40, 12);
    let run = |push: bool| {
        let mut batch = CrawlBatch::new(2, opts, AutoReset::NextStep, None, 2).unwrap();
        batch.reset(&[Some(1), Some(2)]).unwrap();
        let mut outs = Vec::new();
        for (k, a) in acts.iter().enumerate() {
            if push && k == 20 {
                batch
                    .push(0, &nalgebra::Vector3::new(1e4, 0.0, 3e4))
                    .unwrap();
            }
            outs.push(batch.step(a).unwrap());
        }
        outs
    };
    let quiet = run(false);
    let pushed = run(true);
    let hit = &pushed[20];
    assert!(
        hit.info[0].diverged && hit.terminated[0],
        "the pushed env diverged"
    );
    assert_eq!(hit.rewards[0], 0.0);
    // Environment 1 never noticed; environment 0 restarted on the next step.
    for (q, p) in quiet.iter().zip(&pushed) {
        assert_eq!(q.obs[OBS_DIM..], p.obs[OBS_DIM..]);
        assert_eq!(q.rewards[1], p.rewards[1]);
    }
    assert!(pushed[21].reset[0]);
    // The restarted episode is the one an environment that was never pushed starts next.
    let mut fresh = CrawlEnv::new(opts).unwrap();
    fresh.reset(Some(1)).unwrap();
    fresh.reset(None).unwrap();
    let mut first = vec![0.0f32; OBS_DIM];
    fresh.observe(&mut first);
    assert_eq!(pushed[21].obs[..OBS_DIM], first[..]);
}

#[test]
fn joint_actions_move_the_servo_targets_within_the_joint_speed_limits() {
    let opts = EnvOptions {
        mode: ActionMode::Joint,
        ..EnvOptions::default()
    };
    let mut env = CrawlEnv::new(opts).unwrap();
    env.reset(Some(3)).unwrap();
    let model = littledog::Model::littledog();
    let limits = model.speed_limit_vector();
    let dt = opts.sim.control_dt;
    let home = model.home_pose();
    let mut before = env.state().q_target;
    // Bang-bang: the whole action range every step, which a step of the targets to
    // home ± 0.6 rad would follow at up to 120 rad/s.
    for k in 0..60 {
        let sign = if (k / 3) % 2 == 0 { 1.0 } else { -1.0 };
        let a = [sign; 12];
        env.step(&a).unwrap();
        let after = env.state().q_target;
        for j in 0..12 {
            let rate = (after[j] - before[j]) / dt;
            assert!(
                rate.abs() <= limits[j] * (1.0 + 1e-9),
                "step {k}, joint {j}: the target moved at {rate} rad/s"
            );
        }
        before = after;
        if env.done() {
            break;
        }
    }
    // One step from the reset towards home + 0.18 rad: each target moves by its speed limit
    // times the step, or reaches the goal if nearer (the lead over the measured angle, at most
    // 0.1 rad here, is within the servo's 0.4 rad saturation error).
    env.reset(Some(3)).unwrap();
    let before = env.state().q_target;
    env.step(&[0.3; 12]).unwrap();
    let after = env.state().q_target;
    for j in 0..12 {
        let goal = home[j] + 0.3 * opts.scale.joint_offset;
        let max = limits[j] * dt;
        let expected = before[j] + (goal - before[j]).clamp(-max, max);
        assert!(
            (after[j] - expected).abs() < 1e-12,
            "joint {j}: target {} expected {expected}",
            after[j]
        );
    }
}
