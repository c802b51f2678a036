//! The batch's worker threads: a fixed set of threads that run one job together with the
//! calling thread, and between jobs spin for a short while before they sleep.
//!
//! Why not a general pool. A batched step of a few environments takes a few hundred
//! microseconds, and a pool whose idle workers sleep at once (rayon's, after a few rounds of
//! yielding) costs two wake-ups per step: the worker's when the step starts, the caller's
//! when the worker's share ends, each tens of microseconds on a virtual machine, a fifth of a
//! step (docs/PERFORMANCE.md, "The batch beside its ceiling"). Here the caller waits for the
//! workers by spinning (it has nothing else to do: its Python thread is blocked in the call),
//! and a worker that has finished spins for [`IDLE_SPIN`] before it sleeps, so back-to-back
//! steps hand over without a system call while a worker never burns a core for long when the
//! batch is not being stepped. The caller too sleeps once it has spun for [`FINISH_SPIN`],
//! for a machine with more runnable threads than cores.

use std::cell::UnsafeCell;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// How long an idle worker spins for the next job before it sleeps. Project choice: above
/// the gap between back-to-back batched steps (a few microseconds), below the time a
/// training loop spends between steps on its policy (hundreds of microseconds), so it is
/// mostly spent only where it pays.
pub const IDLE_SPIN: Duration = Duration::from_micros(50);

/// How long the caller spins for the workers' shares to end before it sleeps until they do
/// (on a machine with more runnable threads than cores, spinning longer would hold a core
/// the workers need).
const FINISH_SPIN: Duration = Duration::from_micros(30);

/// A job as the workers see it: a borrowed closure whose lifetime [`Workers::run`] guarantees
/// (it returns only once no worker can touch it).
type Job = *const (dyn Fn() + Sync);

struct Shared {
    /// Bumped once per job (and once to stop).
    generation: AtomicU64,
    /// The current job, written before `generation` is bumped.
    job: UnsafeCell<Option<Job>>,
    /// Workers that have not finished the current job.
    running: AtomicUsize,
    /// A worker's panic in the current job, re-raised on the caller.
    panic: Mutex<Option<Box<dyn std::any::Any + Send>>>,
    stop: AtomicBool,
    /// Sleeping workers wait here for the next generation.
    sleep: Mutex<()>,
    wake: Condvar,
    /// A caller that stopped spinning waits here for `running` to reach 0.
    finish: Mutex<()>,
    finished: Condvar,
}

// SAFETY: `job` is written only by the caller of `run`, before the Release store of a new
// generation and while no worker reads it (all finished the previous job); workers read it
// after an Acquire load of that generation. The closure it points to is `Sync`.
unsafe impl Sync for Shared {}
unsafe impl Send for Shared {}

/// `n` worker threads that run jobs with the caller.
pub struct Workers {
    shared: Arc<Shared>,
    threads: Vec<JoinHandle<()>>,
}

impl Workers {
    /// Starts `n` workers (named `littledog-batch-i`). Fails if the system cannot start a
    /// thread.
    pub fn new(n: usize) -> std::io::Result<Workers> {
        let shared = Arc::new(Shared {
            generation: AtomicU64::new(0),
            job: UnsafeCell::new(None),
            running: AtomicUsize::new(0),
            panic: Mutex::new(None),
            stop: AtomicBool::new(false),
            sleep: Mutex::new(()),
            wake: Condvar::new(),
            finish: Mutex::new(()),
            finished: Condvar::new(),
        });
        let mut threads = Vec::with_capacity(n);
        for i in 0..n {
            let theirs = Arc::clone(&shared);
            let spawned = std::thread::Builder::new()
                .name(format!("littledog-batch-{i}"))
                .spawn(move || worker(&theirs));
            match spawned {
                Ok(t) => threads.push(t),
                Err(e) => {
                    // Stop the ones already started.
                    drop(Workers {
                        shared: Arc::clone(&shared),
                        threads,
                    });
                    return Err(e);
                }
            }
        }
        Ok(Workers { shared, threads })
    }

    /// Runs `job` on every worker and on the calling thread, and returns when all have
    /// returned; a panic in any of them is re-raised here, after all have returned.
    pub fn run(&self, job: &(dyn Fn() + Sync)) {
        let s = &*self.shared;
        // SAFETY: only the lifetime is erased; `job` outlives every use, since this function
        // returns only after every worker has finished with it (`running` back to 0).
        let erased: Job = unsafe { std::mem::transmute::<&(dyn Fn() + Sync), Job>(job) };
        // SAFETY: no worker reads `job` now (the previous run waited for all of them).
        unsafe { *s.job.get() = Some(erased) };
        s.running.store(self.threads.len(), Ordering::Relaxed);
        s.generation.fetch_add(1, Ordering::Release);
        {
            // A worker between its last check and its wait holds the lock: taking it here
            // orders the bump before its wait, so the notification is not lost.
            let _guard = s.sleep.lock().unwrap_or_else(|e| e.into_inner());
            s.wake.notify_all();
        }
        let mine = catch_unwind(AssertUnwindSafe(job));
        let started = Instant::now();
        while s.running.load(Ordering::Acquire) != 0 && started.elapsed() < FINISH_SPIN {
            std::hint::spin_loop();
        }
        if s.running.load(Ordering::Acquire) != 0 {
            let mut guard = s.finish.lock().unwrap_or_else(|e| e.into_inner());
            while s.running.load(Ordering::Acquire) != 0 {
                guard = s.finished.wait(guard).unwrap_or_else(|e| e.into_inner());
            }
        }
        let theirs = s.panic.lock().unwrap_or_else(|e| e.into_inner()).take();
        if let Err(p) = mine {
            resume_unwind(p);
        }
        if let Some(p) = theirs {
            resume_unwind(p);
        }
    }
}

impl Drop for Workers {
    fn drop(&mut self) {
        let s = &*self.shared;
        s.stop.store(true, Ordering::Release);
        s.generation.fetch_add(1, Ordering::Release);
        {
            let _guard = s.sleep.lock().unwrap_or_else(|e| e.into_inner());
            s.wake.notify_all();
        }
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
    }
}

fn worker(s: &Shared) {
    let mut seen = 0u64;
    loop {
        // Wait for the next generation: spin, then sleep.
        let started = Instant::now();
        let mut current = s.generation.load(Ordering::Acquire);
        while current == seen && started.elapsed() < IDLE_SPIN {
            std::hint::spin_loop();
            current = s.generation.load(Ordering::Acquire);
        }
        if current == seen {
            let mut guard = s.sleep.lock().unwrap_or_else(|e| e.into_inner());
            loop {
                current = s.generation.load(Ordering::Acquire);
                if current != seen {
                    break;
                }
                guard = s.wake.wait(guard).unwrap_or_else(|e| e.into_inner());
            }
        }
        seen = current;
        if s.stop.load(Ordering::Acquire) {
            return;
        }
        // SAFETY: written before the generation this thread just acquired, and not rewritten
        // until this worker has counted itself out of `running` below.
        let job = unsafe { (*s.job.get()).expect("a job comes with its generation") };
        // SAFETY: the caller of `run` keeps the closure alive until `running` is 0.
        let result = catch_unwind(AssertUnwindSafe(|| unsafe { (*job)() }));
        if let Err(p) = result {
            *s.panic.lock().unwrap_or_else(|e| e.into_inner()) = Some(p);
        }
        if s.running.fetch_sub(1, Ordering::AcqRel) == 1 {
            // The last one out: a caller that went to sleep holds or waits on `finish`; taking
            // it orders this count before its check, so the notification is not lost.
            let _guard = s.finish.lock().unwrap_or_else(|e| e.into_inner());
            s.finished.notify_one();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_thread_runs_each_job_once_and_run_waits_for_all() {
        for n in [1, 2, 3] {
            let w = Workers::new(n).unwrap();
            assert_eq!(w.threads.len(), n);
            for round in 0..2000u64 {
                let count = AtomicUsize::new(0);
                let sum = AtomicU64::new(0);
                w.run(&|| {
                    count.fetch_add(1, Ordering::Relaxed);
                    sum.fetch_add(round, Ordering::Relaxed);
                    if round % 500 == 0 {
                        // Some rounds long enough for the workers to have gone to sleep.
                        std::thread::sleep(Duration::from_micros(200));
                    }
                });
                assert_eq!(count.load(Ordering::Relaxed), n + 1);
                assert_eq!(sum.load(Ordering::Relaxed), round * (n as u64 + 1));
                if round % 700 == 0 {
                    std::thread::sleep(2 * IDLE_SPIN);
                }
            }
        }
    }

    #[test]
    fn a_panic_in_a_job_reaches_the_caller_and_the_workers_go_on() {
        let w = Workers::new(2).unwrap();
        let caller = std::thread::current().id();
        let hit = std::panic::catch_unwind(AssertUnwindSafe(|| {
            w.run(&|| {
                if std::thread::current().id() != caller {
                    panic!("a worker's panic");
                }
            })
        }));
        assert!(hit.is_err());
        let count = AtomicUsize::new(0);
        w.run(&|| {
            count.fetch_add(1, Ordering::Relaxed);
        });
        assert_eq!(count.load(Ordering::Relaxed), 3);
    }
}
