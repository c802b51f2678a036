//! Many crawl environments stepped together in one call, with autoreset: the calling thread
//! and `threads - 1` workers of the batch's own ([`Workers`], made on first use, living as long
//! as the batch) take the environments one at a time from a shared queue until none is left.
//! The workers hand a step over by spinning rather than by waking sleeping threads
//! (`super::workers`; at about 0.18 ms per environment step, rayon's pool, whose idle threads
//! sleep, held two threads to about 1.58x one on four environments, these to 1.75x:
//! docs/PERFORMANCE.md). A forked child process
//! (gymnasium's `AsyncVectorEnv`) inherits the workers' state but not their threads: the batch
//! notices the new process id and starts new ones. Results do not depend on the thread count
//! or on which thread took which environment: each environment is stepped by exactly one
//! thread and environments share nothing.
//!
//! Autoreset (gymnasium 1.x semantics):
//! - [`AutoReset::NextStep`]: an environment that ended on step t is reset on step t+1, which
//!   ignores its action and returns the first observation with reward 0 and no flags.
//! - [`AutoReset::SameStep`]: it is reset within step t; the returned observation is the new
//!   episode's first, and the last observation of the ended episode is in `final_obs`.
//!
//! Truncation: an episode is truncated after `max_episode_steps` steps (if set), since
//! `gymnasium.make_vec` applies no `TimeLimit` to a vector entry point.

use super::crawl::CrawlEnv;
use super::info::StepInfo;
use super::options::EnvOptions;
use super::reward::RewardTerms;
use super::workers::Workers;
use crate::error::Error;
use std::sync::Mutex;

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
    /// Observations, `n × obs_dim`.
    pub obs: Vec<f32>,
    /// Rewards.
    pub rewards: Vec<f64>,
    /// Episode ended by a fall (or a divergence: `info[i].diverged`).
    pub terminated: Vec<bool>,
    /// Episode ended by the step limit.
    pub truncated: Vec<bool>,
    /// Reward terms.
    pub terms: Vec<RewardTerms>,
    /// This step was an autoreset (NextStep mode): action ignored, `obs` is a first observation.
    pub reset: Vec<bool>,
    /// Same-step mode: last observations of episodes that ended this step, `n × obs_dim`
    /// (zeros where nothing ended).
    pub final_obs: Vec<f32>,
    /// Gait and body facts after the step, as the rewards: of the step taken (in same-step
    /// mode, of the episode that ended, before its reset), or after a next-step autoreset, of
    /// the new episode.
    pub info: Vec<StepInfo>,
}

/// A batch of crawl environments.
pub struct CrawlBatch {
    envs: Vec<CrawlEnv>,
    ended: Vec<bool>,
    mode: AutoReset,
    max_episode_steps: Option<u64>,
    threads: usize,
    pool: Pool,
}

/// The batch's worker threads ([`Workers`]), made on first use and remade in a forked child
/// (a fork copies their state but not the threads).
#[derive(Default)]
struct Pool {
    pool: Option<(u32, Workers)>,
}

impl Pool {
    fn get(&mut self, threads: usize) -> Result<&Workers, Error> {
        let pid = std::process::id();
        if self.pool.as_ref().is_some_and(|(owner, _)| *owner != pid) {
            // Its threads do not exist in this process: dropping it would wait on them.
            std::mem::forget(self.pool.take());
        }
        if self.pool.is_none() {
            let workers =
                Workers::new(threads).map_err(|e| Error::invalid("threads", e.to_string()))?;
            self.pool = Some((pid, workers));
        }
        Ok(&self.pool.as_ref().expect("made above").1)
    }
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
            pool: Pool::default(),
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

    /// Observation length of each environment.
    pub fn obs_dim(&self) -> usize {
        self.envs[0].obs_dim()
    }

    /// Sets environment `index`'s terrain difficulty from its next reset on (a curriculum's
    /// level); fails, changing nothing, on a bad index or a difficulty outside [0, 1].
    pub fn set_terrain_difficulty(&mut self, index: usize, difficulty: f64) -> Result<(), Error> {
        let n = self.envs.len();
        self.envs
            .get_mut(index)
            .ok_or_else(|| Error::invalid("index", format!("must be in 0..{n}, got {index}")))?
            .set_terrain_difficulty(difficulty)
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
    /// Returns the observations, `n × obs_dim`.
    pub fn reset(&mut self, seeds: &[Option<u64>]) -> Result<Vec<f32>, Error> {
        if seeds.len() != self.envs.len() {
            return Err(Error::invalid(
                "seed",
                format!("expected {} seeds, got {}", self.envs.len(), seeds.len()),
            ));
        }
        let d = self.obs_dim();
        let mut obs = vec![0.0f32; self.envs.len() * d];
        for ((env, seed), out) in self.envs.iter_mut().zip(seeds).zip(obs.chunks_mut(d)) {
            env.reset(*seed)?;
            env.observe(out);
        }
        self.ended.iter_mut().for_each(|e| *e = false);
        Ok(obs)
    }

    /// Each environment's gait and body facts (after a reset: the new episode's).
    pub fn infos(&self) -> Vec<StepInfo> {
        self.envs.iter().map(CrawlEnv::info).collect()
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
            obs: vec![0.0; n * self.obs_dim()],
            rewards: vec![0.0; n],
            terminated: vec![false; n],
            truncated: vec![false; n],
            terms: vec![RewardTerms::default(); n],
            reset: vec![false; n],
            final_obs: vec![0.0; n * self.obs_dim()],
            info: vec![StepInfo::default(); n],
        };
        let (mode, limit) = (self.mode, self.max_episode_steps);
        let slots = Slot::all(&mut self.envs, &mut self.ended, actions, &mut out);
        // Environments are handed out one at a time to whichever thread is free (the calling
        // thread and the pool's), so a slow one (a reset rebuilds its rapier world) does not
        // hold up a fixed share of the rest.
        let queue = Mutex::new(slots.into_iter().enumerate());
        // Errors by environment index, so the one returned does not depend on the threads.
        let errors: Mutex<Vec<(usize, Error)>> = Mutex::new(Vec::new());
        let work = || loop {
            let next = queue.lock().expect("batch queue lock").next();
            let Some((i, slot)) = next else {
                return;
            };
            if let Err(e) = slot.step(mode, limit) {
                errors.lock().expect("batch error lock").push((i, e));
            }
        };
        let workers = self.threads.min(n);
        if workers == 1 {
            work();
        } else {
            self.pool.get(workers - 1)?.run(&work);
        }
        let mut errors = errors.into_inner().expect("batch error lock");
        errors.sort_by_key(|(i, _)| *i);
        if let Some((_, e)) = errors.into_iter().next() {
            return Err(e);
        }
        Ok(out)
    }
}

/// One environment's share of a batched step: the environment, its ended flag and action, and
/// where its results go in the [`BatchStep`].
struct Slot<'a> {
    env: &'a mut CrawlEnv,
    ended: &'a mut bool,
    action: &'a [f64],
    obs: &'a mut [f32],
    final_obs: &'a mut [f32],
    reward: &'a mut f64,
    terms: &'a mut RewardTerms,
    terminated: &'a mut bool,
    truncated: &'a mut bool,
    reset: &'a mut bool,
    info: &'a mut StepInfo,
}

impl<'a> Slot<'a> {
    /// The slots of every environment, in order.
    fn all(
        envs: &'a mut [CrawlEnv],
        ended: &'a mut [bool],
        actions: &'a [f64],
        out: &'a mut BatchStep,
    ) -> Vec<Slot<'a>> {
        let a = actions.len() / envs.len().max(1);
        let mut slots = Vec::with_capacity(envs.len());
        let d = out.obs.len() / envs.len().max(1);
        let mut obs = out.obs.chunks_mut(d);
        let mut final_obs = out.final_obs.chunks_mut(d);
        let mut rewards = out.rewards.iter_mut();
        let mut terms = out.terms.iter_mut();
        let mut terminated = out.terminated.iter_mut();
        let mut truncated = out.truncated.iter_mut();
        let mut reset = out.reset.iter_mut();
        let mut info = out.info.iter_mut();
        for ((env, ended), action) in envs.iter_mut().zip(ended).zip(actions.chunks(a)) {
            let missing = "a BatchStep has a row per environment";
            slots.push(Slot {
                env,
                ended,
                action,
                obs: obs.next().expect(missing),
                final_obs: final_obs.next().expect(missing),
                reward: rewards.next().expect(missing),
                terms: terms.next().expect(missing),
                terminated: terminated.next().expect(missing),
                truncated: truncated.next().expect(missing),
                reset: reset.next().expect(missing),
                info: info.next().expect(missing),
            });
        }
        slots
    }

    /// Steps (or, in NextStep mode after an end, resets) this environment.
    fn step(self, mode: AutoReset, limit: Option<u64>) -> Result<(), Error> {
        let env = self.env;
        if mode == AutoReset::NextStep && *self.ended {
            env.reset(None)?;
            env.observe(self.obs);
            *self.info = env.info();
            *self.ended = false;
            *self.reset = true;
            return Ok(());
        }
        let outcome = env.step(self.action)?;
        let truncated = !outcome.terminated && limit.is_some_and(|l| env.steps() >= l);
        *self.reward = outcome.terms.total();
        *self.terms = outcome.terms;
        *self.terminated = outcome.terminated;
        *self.truncated = truncated;
        *self.info = env.info();
        env.observe(self.obs);
        if outcome.terminated || truncated {
            match mode {
                AutoReset::NextStep => *self.ended = true,
                AutoReset::SameStep => {
                    self.final_obs.copy_from_slice(self.obs);
                    env.reset(None)?;
                    env.observe(self.obs);
                }
            }
        }
        Ok(())
    }
}
