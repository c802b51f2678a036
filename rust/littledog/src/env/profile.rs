//! Where a step's wall time goes, for `littledog bench` and `python -m littledog.bench`: only
//! with the crate feature `profile`. Without it [`Stopwatch`] is an empty type whose methods do
//! nothing, so the product's step reads no clock; with it the step accumulates
//! [`StepTimings`].

/// A phase of [`super::CrawlEnv::step`] that is timed on its own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Phase {
    /// The controller (kinematics, whole-body Jacobians, pseudo-inverses).
    Controller,
    /// The physics engine (`Simulation::step`).
    Physics,
}

/// Wall time spent in each part of [`super::CrawlEnv::step`], accumulated since the last
/// reset of the timings.
#[cfg(feature = "profile")]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepTimings {
    /// Steps timed.
    pub steps: u64,
    /// In the physics engine (`Simulation::step`), s.
    pub physics: f64,
    /// In the controller (kinematics, whole-body Jacobians, pseudo-inverses), s.
    pub controller: f64,
    /// The whole step, s.
    pub total: f64,
}

/// Times one step's phases (with the `profile` feature; otherwise does nothing).
#[cfg(feature = "profile")]
pub(crate) struct Stopwatch {
    started: std::time::Instant,
    lap: std::time::Instant,
    physics: f64,
    controller: f64,
}

#[cfg(feature = "profile")]
impl Stopwatch {
    /// Starts the step's clock.
    pub fn start() -> Stopwatch {
        let now = std::time::Instant::now();
        Stopwatch {
            started: now,
            lap: now,
            physics: 0.0,
            controller: 0.0,
        }
    }

    /// Starts timing a phase.
    pub fn begin(&mut self) {
        self.lap = std::time::Instant::now();
    }

    /// Adds the time since [`Stopwatch::begin`] to `phase`.
    pub fn end(&mut self, phase: Phase) {
        let t = self.lap.elapsed().as_secs_f64();
        match phase {
            Phase::Controller => self.controller += t,
            Phase::Physics => self.physics += t,
        }
    }

    /// Adds this step to `timings`.
    pub fn finish(self, timings: &mut StepTimings) {
        timings.steps += 1;
        timings.physics += self.physics;
        timings.controller += self.controller;
        timings.total += self.started.elapsed().as_secs_f64();
    }
}

/// Without the `profile` feature: no clock, no timings.
#[cfg(not(feature = "profile"))]
pub(crate) struct Stopwatch;

#[cfg(not(feature = "profile"))]
impl Stopwatch {
    #[inline(always)]
    pub fn start() -> Stopwatch {
        Stopwatch
    }

    #[inline(always)]
    pub fn begin(&mut self) {}

    #[inline(always)]
    pub fn end(&mut self, _phase: Phase) {}
}
