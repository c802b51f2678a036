//! `littledog bench`: steps per second of one environment at each physics setting (with the
//! crate feature `profile`, the share in physics, IK and the rest), then of a batch on one
//! thread and on several, beside the machine's ceiling. docs/PERFORMANCE.md quotes it.

use littledog::env::{AutoReset, CrawlBatch, CrawlEnv, EnvOptions};
use littledog::sim::SimOptions;

/// One environment's steps/s at each physics step in `dts`, the rest of the physics from `sim`.
pub fn step_table(steps: u64, dts: &[f64], sim: &SimOptions) -> Result<(), String> {
    println!(
        "{} joints, mass matrix once per {}",
        sim.joints.name(),
        sim.mass_matrix.name()
    );
    println!(
        "{:>8} {:>6} {:>4} {:>12} {:>10}{}",
        "dt_ms",
        "iters",
        "pgs",
        "steps/s",
        "sim_s/s",
        Split::HEADER
    );
    for &dt in dts {
        let opts = EnvOptions {
            sim: SimOptions {
                physics_dt: dt,
                ..*sim
            },
            ..EnvOptions::default()
        };
        let mut env = CrawlEnv::new(opts).map_err(|e| e.to_string())?;
        env.reset(Some(0)).map_err(|e| e.to_string())?;
        // A running gait, not the home pose.
        let action = bench_action;
        for k in 0..100 {
            if env.done() {
                env.reset(None).map_err(|e| e.to_string())?;
            }
            env.step(&action(k)).map_err(|e| e.to_string())?;
        }
        let split = Split::start(&mut env);
        let started = std::time::Instant::now();
        for k in 0..steps {
            if env.done() {
                env.reset(None).map_err(|e| e.to_string())?;
            }
            env.step(&action(k)).map_err(|e| e.to_string())?;
        }
        let wall = started.elapsed().as_secs_f64();
        println!(
            "{:>8} {:>6} {:>4} {:>12.0} {:>10.2}{}",
            dt * 1e3,
            opts.sim.solver_iterations,
            opts.sim.pgs_iterations,
            steps as f64 / wall,
            steps as f64 * opts.sim.control_dt / wall,
            split.row(&env, wall)
        );
    }
    println!(
        "(one hybrid Crawl-v0 environment on one thread{})",
        Split::NOTE
    );
    Ok(())
}

/// The share of a bench's wall time in physics, IK and the rest: columns only in a build with
/// the crate feature `profile` (`cargo run --release --features profile -- bench`), whose
/// step times its phases; the product's step reads no clock.
struct Split;

impl Split {
    #[cfg(feature = "profile")]
    const HEADER: &str = "   physics      ik    rest";
    #[cfg(not(feature = "profile"))]
    const HEADER: &str = "";
    #[cfg(feature = "profile")]
    const NOTE: &str = "; 'rest' includes resets, gait, reward, readout";
    #[cfg(not(feature = "profile"))]
    const NOTE: &str = "; build with --features profile for the physics/IK split";

    fn start(env: &mut CrawlEnv) -> Split {
        #[cfg(feature = "profile")]
        env.reset_timings();
        let _ = env;
        Split
    }

    #[cfg(feature = "profile")]
    fn row(&self, env: &CrawlEnv, wall: f64) -> String {
        let t = env.timings();
        let rest = wall - t.physics - t.controller;
        format!(
            " {:>8.1}% {:>6.1}% {:>6.1}%",
            100.0 * t.physics / wall,
            100.0 * t.controller / wall,
            100.0 * rest / wall
        )
    }

    #[cfg(not(feature = "profile"))]
    fn row(&self, _env: &CrawlEnv, _wall: f64) -> String {
        String::new()
    }
}

/// A running gait's action for step `k`: a forward COM push and a forward-up swing.
fn bench_action(k: u64) -> [f64; 6] {
    let p = (k as f64 * 0.05).sin();
    [0.4, 0.1 * p, 0.0, 0.5, 0.0, 0.3 * p]
}

/// Batched steps per second on one thread and on `threads`, and beside them the machine's
/// ceiling: the same environments split over `threads` threads that step on without waiting
/// for each other (a batch must wait for its slowest thread at every step). Measured in
/// `rounds` interleaved rounds of `steps` environment steps each (so a change in the
/// machine's load hits all three); medians are printed.
pub fn batch_table(steps: u64, n: usize, threads: usize, rounds: usize) -> Result<(), String> {
    let (mut one, mut many) = (seeded_batch(n, 1)?, seeded_batch(n, threads)?);
    let mut free = seeded_envs(n)?;
    let calls = (steps / n as u64).max(1);
    let mut k = 0u64;
    batch_rate(&mut one, 10, &mut k)?;
    batch_rate(&mut many, 10, &mut k)?;
    let (mut r1, mut rn, mut rf) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..rounds.max(1) {
        r1.push(batch_rate(&mut one, calls, &mut k)?);
        rn.push(batch_rate(&mut many, calls, &mut k)?);
        rf.push(free_rate(&mut free, calls, threads)?);
    }
    let ratio = |v: &[f64]| -> Vec<f64> { v.iter().zip(&r1).map(|(a, b)| a / b).collect() };
    let (batch, ceiling) = (ratio(&rn), ratio(&rf));
    println!(
        "batch of {n} at the default physics (medians of {} interleaved rounds):",
        r1.len()
    );
    println!(
        "  1 thread                      {:8.0} steps/s",
        median(&r1)
    );
    println!(
        "  {threads} threads                     {:8.0} steps/s  {:.2}x  (rounds: {})",
        median(&rn),
        median(&batch),
        listed(&batch)
    );
    println!(
        "  {threads} threads, no per-step wait   {:8.0} steps/s  {:.2}x  (rounds: {}; the ceiling)",
        median(&rf),
        median(&ceiling),
        listed(&ceiling)
    );
    Ok(())
}

fn err(e: littledog::Error) -> String {
    e.to_string()
}

/// A batch of `n` default environments on `threads` threads, reset with seeds 0..n.
fn seeded_batch(n: usize, threads: usize) -> Result<CrawlBatch, String> {
    let mut b = CrawlBatch::new(
        n,
        EnvOptions::default(),
        AutoReset::NextStep,
        Some(2000),
        threads,
    )
    .map_err(err)?;
    let seeds: Vec<Option<u64>> = (0..n as u64).map(Some).collect();
    b.reset(&seeds).map_err(err)?;
    Ok(b)
}

/// `n` separate default environments, reset with seeds 0..n.
fn seeded_envs(n: usize) -> Result<Vec<CrawlEnv>, String> {
    (0..n as u64)
        .map(|i| {
            let mut e = CrawlEnv::new(EnvOptions::default())?;
            e.reset(Some(i))?;
            Ok(e)
        })
        .collect::<Result<_, littledog::Error>>()
        .map_err(err)
}

/// Environment steps per second of `calls` batch steps; `k` counts the steps for the action.
fn batch_rate(b: &mut CrawlBatch, calls: u64, k: &mut u64) -> Result<f64, String> {
    let n = b.len();
    let started = std::time::Instant::now();
    for _ in 0..calls {
        *k += 1;
        let a: Vec<f64> = (0..n).flat_map(|_| bench_action(*k)).collect();
        b.step(&a).map_err(err)?;
    }
    Ok((calls * n as u64) as f64 / started.elapsed().as_secs_f64())
}

/// Environment steps per second of `envs` split over `threads` threads that each step their
/// share `calls` times without waiting for the others.
fn free_rate(envs: &mut [CrawlEnv], calls: u64, threads: usize) -> Result<f64, String> {
    let n = envs.len();
    let started = std::time::Instant::now();
    let results: Vec<Result<(), littledog::Error>> = std::thread::scope(|scope| {
        let handles: Vec<_> = envs
            .chunks_mut(n.div_ceil(threads))
            .map(|part| {
                scope.spawn(move || {
                    for k in 0..calls {
                        for e in part.iter_mut() {
                            if e.done() {
                                e.reset(None)?;
                            }
                            e.step(&bench_action(k))?;
                        }
                    }
                    Ok(())
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("benchmark thread panicked"))
            .collect()
    });
    results
        .into_iter()
        .collect::<Result<Vec<()>, _>>()
        .map_err(err)?;
    Ok((calls * n as u64) as f64 / started.elapsed().as_secs_f64())
}

fn median(v: &[f64]) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn listed(v: &[f64]) -> String {
    v.iter()
        .map(|r| format!("{r:.2}"))
        .collect::<Vec<_>>()
        .join(" ")
}
