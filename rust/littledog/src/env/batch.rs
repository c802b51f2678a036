//! Many crawl environments stepped together in one call, with autoreset, on threads the batch
//! owns: each call splits the environments into `threads` contiguous chunks and steps them on
//! scoped threads that end with the call. No global pool and no thread outlives a call, so a
//! forked child process (gymnasium's `AsyncVectorEnv`) never inherits a pool it cannot use.
//! Results do not depend on the thread count: each environment is stepped by exactly one thread
//! and environments share nothing.
//!
//! Autoreset (gymnasium 1.x semantics):
//! - [`AutoReset::NextStep`]: an environment that ended on step t is reset on step t+1, which
//!   ignores its action and returns the first observation with reward 0 and no flags.
//! - [`AutoReset::SameStep`]: it is reset within step t; the returned observation is the new
//!   episode's first, and the last observation of the ended episode is in `final_obs`.
//!
//! Truncation: an episode is truncated after `max_episode_steps` steps (if set), since
//! `gymnasium.make_vec` applies no `TimeLimit` to a vector entry point.

use super::crawl::{CrawlEnv, RewardTerms};
use super::observation::OBS_DIM;
use super::options::EnvOptions;
use crate::error::Error;

/// When an ended environment is reset.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AutoReset {
    /// On the next step (gymnasium's default).
    NextStep,
    /// Within the step that ended it (SB3's semantics).
    SameStep,
}

/// Results of one batched step (row-major over environments).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BatchStep {
    /// Observations, `n × OBS_DIM`.
    pub obs: Vec<f32>,
    /// Rewards.
    pub rewards: Vec<f64>,
    /// Episode ended by a fall (or divergence).
    pub terminated: Vec<bool>,
    /// Episode ended by the step limit.
    pub truncated: Vec<bool>,
    /// Numerical blow-up detected.
    pub diverged: Vec<bool>,
    /// Reward terms.
    pub terms: Vec<RewardTerms>,
    /// This step was an autoreset (NextStep mode): action ignored, `obs` is a first observation.
    pub reset: Vec<bool>,
    /// Same-step mode: last observations of episodes that ended this step, `n × OBS_DIM`
    /// (zeros where nothing ended).
    pub final_obs: Vec<f32>,
}

/// A batch of crawl environments.
pub struct CrawlBatch {
    envs: Vec<CrawlEnv>,
    ended: Vec<bool>,
    mode: AutoReset,
    max_episode_steps: Option<u64>,
    threads: usize,
}

impl CrawlBatch {
    /// `n` environments with the same options.
    pub fn new(
        n: usize,
        options: EnvOptions,
        mode: AutoReset,
        max_episode_steps: Option<u64>,
        threads: usize,
    ) -> Result<CrawlBatch, Error> {
        if n == 0 || n > 4096 {
            return Err(Error::invalid(
                "num_envs",
                format!("must be in 1..=4096, got {n}"),
            ));
        }
        if threads == 0 || threads > 256 {
            return Err(Error::invalid(
                "threads",
                format!("must be in 1..=256, got {threads}"),
            ));
        }
        if max_episode_steps == Some(0) {
            return Err(Error::invalid("max_episode_steps", "must be at least 1"));
        }
        let envs = (0..n)
            .map(|_| CrawlEnv::new(options))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(CrawlBatch {
            envs,
            ended: vec![false; n],
            mode,
            max_episode_steps,
            threads,
        })
    }

    /// Number of environments.
    pub fn len(&self) -> usize {
        self.envs.len()
    }

    /// Always false (a batch has at least one environment).
    pub fn is_empty(&self) -> bool {
        self.envs.is_empty()
    }

    /// Action dimension of each environment.
    pub fn action_dim(&self) -> usize {
        self.envs[0].action_dim()
    }

    /// The environments.
    pub fn envs(&self) -> &[CrawlEnv] {
        &self.envs
    }

    /// Pushes environment `index`'s body with a linear impulse (N·s, world frame).
    pub fn push(&mut self, index: usize, impulse: &nalgebra::Vector3<f64>) -> Result<(), Error> {
        let n = self.envs.len();
        self.envs
            .get_mut(index)
            .ok_or_else(|| Error::invalid("index", format!("must be in 0..{n}, got {index}")))?
            .push(impulse)
    }

    /// Resets every environment; `seeds[i]` seeds environment i (None: continue its stream).
    /// Returns the observations, `n × OBS_DIM`.
    pub fn reset(&mut self, seeds: &[Option<u64>]) -> Result<Vec<f32>, Error> {
        if seeds.len() != self.envs.len() {
            return Err(Error::invalid(
                "seed",
                format!("expected {} seeds, got {}", self.envs.len(), seeds.len()),
            ));
        }
        let mut obs = vec![0.0f32; self.envs.len() * OBS_DIM];
        for ((env, seed), out) in self.envs.iter_mut().zip(seeds).zip(obs.chunks_mut(OBS_DIM)) {
            env.reset(*seed)?;
            env.observe(out);
        }
        self.ended.iter_mut().for_each(|e| *e = false);
        Ok(obs)
    }

    /// Steps every environment with its row of `actions` (`n × action_dim`, finite). Invalid
    /// actions fail before anything is stepped.
    pub fn step(&mut self, actions: &[f64]) -> Result<BatchStep, Error> {
        let n = self.envs.len();
        let a = self.action_dim();
        if actions.len() != n * a {
            return Err(Error::invalid(
                "actions",
                format!(
                    "expected {n} × {a} = {} values, got {}",
                    n * a,
                    actions.len()
                ),
            ));
        }
        crate::error::ensure_finite("actions", actions.iter())?;
        let mut out = BatchStep {
            obs: vec![0.0; n * OBS_DIM],
            rewards: vec![0.0; n],
            terminated: vec![false; n],
            truncated: vec![false; n],
            diverged: vec![false; n],
            terms: vec![RewardTerms::default(); n],
            reset: vec![false; n],
            final_obs: vec![0.0; n * OBS_DIM],
        };
        let chunk = n.div_ceil(self.threads);
        let (mode, limit) = (self.mode, self.max_episode_steps);
        let results: Vec<Result<(), Error>> = std::thread::scope(|scope| {
            let mut handles = Vec::new();
            let mut envs = &mut self.envs[..];
            let mut ended = &mut self.ended[..];
            let mut acts = actions;
            let mut o = OutputSlices::new(&mut out);
            while !envs.is_empty() {
                let k = chunk.min(envs.len());
                let (e_now, e_rest) = envs.split_at_mut(k);
                let (d_now, d_rest) = ended.split_at_mut(k);
                let (a_now, a_rest) = acts.split_at(k * a);
                let (o_now, o_rest) = o.split(k);
                envs = e_rest;
                ended = d_rest;
                acts = a_rest;
                o = o_rest;
                let work = move || step_chunk(e_now, d_now, a_now, o_now, mode, limit);
                if envs.is_empty() && handles.len() + 1 == self.threads.min(n) {
                    // The calling thread does the last chunk itself.
                    handles.push(Err(work()));
                } else {
                    handles.push(Ok(scope.spawn(work)));
                }
            }
            handles
                .into_iter()
                .map(|h| match h {
                    Ok(j) => j.join().expect("environment thread panicked"),
                    Err(r) => r,
                })
                .collect()
        });
        results.into_iter().collect::<Result<Vec<()>, Error>>()?;
        Ok(out)
    }
}

/// Disjoint mutable views of a [`BatchStep`] for one chunk of environments.
struct OutputSlices<'a> {
    obs: &'a mut [f32],
    rewards: &'a mut [f64],
    terminated: &'a mut [bool],
    truncated: &'a mut [bool],
    diverged: &'a mut [bool],
    terms: &'a mut [RewardTerms],
    reset: &'a mut [bool],
    final_obs: &'a mut [f32],
}

impl<'a> OutputSlices<'a> {
    fn new(b: &'a mut BatchStep) -> Self {
        OutputSlices {
            obs: &mut b.obs,
            rewards: &mut b.rewards,
            terminated: &mut b.terminated,
            truncated: &mut b.truncated,
            diverged: &mut b.diverged,
            terms: &mut b.terms,
            reset: &mut b.reset,
            final_obs: &mut b.final_obs,
        }
    }

    fn split(self, k: usize) -> (OutputSlices<'a>, OutputSlices<'a>) {
        let (o1, o2) = self.obs.split_at_mut(k * OBS_DIM);
        let (r1, r2) = self.rewards.split_at_mut(k);
        let (t1, t2) = self.terminated.split_at_mut(k);
        let (u1, u2) = self.truncated.split_at_mut(k);
        let (d1, d2) = self.diverged.split_at_mut(k);
        let (w1, w2) = self.terms.split_at_mut(k);
        let (s1, s2) = self.reset.split_at_mut(k);
        let (f1, f2) = self.final_obs.split_at_mut(k * OBS_DIM);
        (
            OutputSlices {
                obs: o1,
                rewards: r1,
                terminated: t1,
                truncated: u1,
                diverged: d1,
                terms: w1,
                reset: s1,
                final_obs: f1,
            },
            OutputSlices {
                obs: o2,
                rewards: r2,
                terminated: t2,
                truncated: u2,
                diverged: d2,
                terms: w2,
                reset: s2,
                final_obs: f2,
            },
        )
    }
}

fn step_chunk(
    envs: &mut [CrawlEnv],
    ended: &mut [bool],
    actions: &[f64],
    out: OutputSlices<'_>,
    mode: AutoReset,
    limit: Option<u64>,
) -> Result<(), Error> {
    let a = actions.len() / envs.len().max(1);
    for (i, env) in envs.iter_mut().enumerate() {
        let obs = &mut out.obs[i * OBS_DIM..(i + 1) * OBS_DIM];
        if mode == AutoReset::NextStep && ended[i] {
            env.reset(None)?;
            env.observe(obs);
            ended[i] = false;
            out.reset[i] = true;
            continue;
        }
        let outcome = env.step(&actions[i * a..(i + 1) * a])?;
        let truncated = !outcome.terminated && limit.is_some_and(|l| env.steps() >= l);
        out.rewards[i] = outcome.terms.total();
        out.terms[i] = outcome.terms;
        out.terminated[i] = outcome.terminated;
        out.truncated[i] = truncated;
        out.diverged[i] = outcome.diverged;
        env.observe(obs);
        if outcome.terminated || truncated {
            match mode {
                AutoReset::NextStep => ended[i] = true,
                AutoReset::SameStep => {
                    out.final_obs[i * OBS_DIM..(i + 1) * OBS_DIM].copy_from_slice(obs);
                    env.reset(None)?;
                    env.observe(obs);
                }
            }
        }
    }
    Ok(())
}
