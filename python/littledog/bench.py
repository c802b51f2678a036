"""Step speed from Python, side by side in one process.

Usage::

    python -m littledog.bench [--steps 3000] [--num-envs 4] [--repeats 3] [--overhead-only]

Measures (medians of ``--repeats`` runs, one process, same machine):

- the Rust core alone (``littledog._core.CrawlEnv.step``) and the single Gymnasium environment
  through ``gymnasium.make``: steps/s, and the Python overhead per step (the wall time of a
  step minus the time the core spent inside its Rust step, measured on the same steps) through
  each layer (the binding, the ``CrawlEnv`` class, ``gymnasium.make``'s wrappers), at the
  default physics and with a short physics step (``SHORT_PHYSICS``): Python work that runs
  milliseconds after its last run costs several times more on a shared machine
  (``cold_cache_probe_us``); ``--overhead-only`` prints just this (to compare two builds:
  run ``python python/littledog/bench.py --overhead-only`` with ``PYTHONPATH`` at the other);
- the vector environment (``gymnasium.make_vec``) on 1 thread and on all threads, in
  interleaved rounds: steps/s and the median of the rounds' ratios;
- the SB3 adapter (``littledog.sb3.SB3CrawlVecEnv``): steps/s;
- when ``gymnasium[mujoco]`` is installed, Ant-v5 through ``gymnasium.make`` and ``make_vec``
  in the same process, its Python overhead measured the same way, and the ratios
  (littledog / Ant) in steps/s and simulated s/s.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import gymnasium as gym
import numpy as np

import littledog  # noqa: F401  (registers the environments)
from littledog import _core


def _median_rate(fn, repeats: int) -> float:
    return statistics.median(fn() for _ in range(repeats))


def single_rate(env, steps: int, actions: np.ndarray) -> float:
    env.reset(seed=0)
    t = time.perf_counter()
    for k in range(steps):
        _, _, term, trunc, _ = env.step(actions[k % len(actions)])
        if term or trunc:
            env.reset()
    return steps / (time.perf_counter() - t)


#: Physics settings for the overhead measured with a short physics step: one 10 ms step at one
#: solver iteration (about 0.15 ms of rapier instead of 3 ms), so the Python work runs again
#: within a fraction of a millisecond (see ``cold_cache_probe_us``).
SHORT_PHYSICS = {"physics": {"physics_dt": 0.01, "solver_iterations": 1}}


def python_overhead_us(steps: int, actions: np.ndarray, **kwargs) -> dict:
    """Median Python overhead per step, in µs, of the three layers a step goes through: the
    binding (``_core.CrawlEnv.step``: converting the action, building the observation and
    ``info``), the Gymnasium class (``CrawlEnv.step``) and ``gymnasium.make``'s wrappers
    (TimeLimit, OrderEnforcing, PassiveEnvChecker). In a build with the core's ``profile``
    feature (``_core.PROFILE``) each is the step's wall time minus the time the core spent
    inside its Rust step (timed by the core itself); the installed package's step reads no
    clock, and then the binding's share is NaN and the other two are their median wall time
    minus the binding's (the Python layers alone). The layers take turns step by step on one
    running episode (``steps`` steps each), so a change in the machine's load hits all three
    alike; the action is picked before the clock starts. ``kwargs`` go to ``gymnasium.make``
    (see ``SHORT_PHYSICS``)."""
    env = gym.make("littledog/Crawl-v1", **kwargs)
    core = env.unwrapped._env
    profiled = _core.PROFILE
    layers = [
        ("binding", core.step),
        ("CrawlEnv", env.unwrapped.step),
        ("gymnasium.make", env.step),
    ]
    samples: dict[str, list[float]] = {name: [] for name, _ in layers}
    pc = time.perf_counter
    env.reset(seed=0)
    for k in range(steps * len(layers)):
        name, step = layers[k % len(layers)]
        a = actions[k % len(actions)]
        if profiled:
            core.reset_timings()
        t = pc()
        r = step(a)
        wall = pc() - t
        samples[name].append(wall - core.timings()["total"] if profiled else wall)
        if r[2] or (len(r) == 5 and r[3]):
            env.reset()
    medians = {name: 1e6 * statistics.median(v) for name, v in samples.items()}
    if not profiled:
        below = medians["binding"]
        medians = {k: (float("nan") if k == "binding" else v - below) for k, v in medians.items()}
    return medians


def ant_overhead_us(steps: int, actions: np.ndarray) -> float:
    """Ant-v5's Python overhead measured the same way: the median wall time of
    ``gymnasium.make("Ant-v5").step`` minus the time inside MuJoCo's step
    (``MujocoEnv._step_mujoco_simulation``: copying the control, ``mj_step`` for the frame
    skip and ``mj_rnePostConstraint``; the control copy counted as physics favours Ant), µs."""
    env = gym.make("Ant-v5")
    inner = env.unwrapped
    physics = inner._step_mujoco_simulation
    spent = [0.0]
    pc = time.perf_counter

    def timed(ctrl, n_frames):
        t = pc()
        physics(ctrl, n_frames)
        spent[0] += pc() - t

    inner._step_mujoco_simulation = timed
    env.reset(seed=0)
    out = []
    for k in range(steps):
        a = actions[k % len(actions)]
        spent[0] = 0.0
        t = pc()
        _, _, term, trunc, _ = env.step(a)
        out.append(pc() - t - spent[0])
        if term or trunc:
            env.reset()
    return 1e6 * statistics.median(out)


def cold_cache_probe_us(steps: int, actions: np.ndarray) -> dict[str, float]:
    """Median time to build a 17-entry dict (about the size of a step's ``info``), in µs:
    right after a core step, right after a 3 ms Python busy-wait (no rapier), and in a tight
    loop. The evidence that Python work milliseconds after its last run is slower on this
    machine whatever ran in between, not because rapier's data evicted the interpreter's."""
    core = gym.make("littledog/Crawl-v1").unwrapped._env
    core.reset(0)
    pc = time.perf_counter

    def after_step(k):
        _, _, term, _ = core.step(actions[k % len(actions)])
        if term:
            core.reset(None)

    def busy_wait(_):
        t = pc()
        while pc() - t < 0.003:
            pass

    out = {}
    for name, before in (
        ("after a core step", after_step),
        ("after a 3 ms busy-wait", busy_wait),
        ("in a tight loop", lambda _: None),
    ):
        samples = []
        for k in range(steps):
            before(k)
            t = pc()
            {i: float(i) for i in range(17)}
            samples.append(pc() - t)
        out[name] = 1e6 * statistics.median(samples)
    return out


def core_rate(steps: int, actions: np.ndarray) -> float:
    env = gym.make("littledog/Crawl-v1").unwrapped._env
    env.reset(0)
    t = time.perf_counter()
    for k in range(steps):
        _, _, term, _ = env.step(actions[k % len(actions)])
        if term:
            env.reset(None)
    return steps / (time.perf_counter() - t)


def vector_rate(venv, steps: int, n: int, actions: np.ndarray) -> float:
    venv.reset(seed=0)
    batched = max(1, steps // n)
    t = time.perf_counter()
    for k in range(batched):
        venv.step(np.broadcast_to(actions[k % len(actions)], (n, actions.shape[1])))
    return batched * n / (time.perf_counter() - t)


def sb3_rate(steps: int, n: int, actions: np.ndarray) -> float:
    from littledog.sb3 import SB3CrawlVecEnv

    venv = SB3CrawlVecEnv(num_envs=n, seed=0)
    venv.reset()
    batched = max(1, steps // n)
    t = time.perf_counter()
    for k in range(batched):
        venv.step(np.broadcast_to(actions[k % len(actions)], (n, actions.shape[1])).copy())
    return batched * n / (time.perf_counter() - t)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m littledog.bench", description=__doc__)
    p.add_argument("--steps", type=int, default=3000)
    p.add_argument("--num-envs", type=int, default=4)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument(
        "--overhead-only",
        action="store_true",
        help="print only the Python overhead per layer and exit (to compare two builds)",
    )
    args = p.parse_args(argv)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-0.5, 0.5, (256, 6))
    cpus = os.cpu_count() or 1
    dt = 0.01  # simulated seconds per littledog step (100 Hz)

    if args.overhead_only:
        for label, kwargs in (("default physics", {}), ("short physics step", SHORT_PHYSICS)):
            o = python_overhead_us(args.steps, actions, **kwargs)
            print(f"{label}: " + ", ".join(f"{k} {v:.1f} µs" for k, v in o.items()))
        return 0
    core = _median_rate(lambda: core_rate(args.steps, actions), args.repeats)
    env = gym.make("littledog/Crawl-v1")
    single = _median_rate(lambda: single_rate(env, args.steps, actions), args.repeats)
    overhead = python_overhead_us(args.steps, actions)
    overhead_short = python_overhead_us(args.steps, actions, **SHORT_PHYSICS)
    probe = cold_cache_probe_us(min(args.steps, 500), actions)
    n = args.num_envs
    v1 = gym.make_vec("littledog/Crawl-v1", num_envs=n, threads=1)
    vn = gym.make_vec("littledog/Crawl-v1", num_envs=n, threads=min(n, cpus))
    # Interleaved rounds (1 thread, then all threads), so load changes hit both alike.
    rounds = [
        (vector_rate(v1, args.steps, n, actions), vector_rate(vn, args.steps, n, actions))
        for _ in range(args.repeats)
    ]
    r1 = statistics.median(a for a, _ in rounds)
    rn = statistics.median(b for _, b in rounds)
    ratio = statistics.median(b / a for a, b in rounds)
    try:
        sb3 = _median_rate(lambda: sb3_rate(args.steps, n, actions), args.repeats)
    except ImportError:
        sb3 = float("nan")
    print(f"machine: {cpus} CPUs; medians of {args.repeats} runs of {args.steps} steps")
    print(f"core CrawlEnv.step          {core:9.0f} steps/s  {core * dt:7.2f} sim s/s")
    print(f"gymnasium.make Crawl-v1     {single:9.0f} steps/s")
    what = "wall time minus the Rust step" if _core.PROFILE else "above the binding's step"
    print(f"Python overhead per step (µs; {what}), through each layer:")
    if not _core.PROFILE:
        print("  (the binding's own share needs a build with the core's 'profile' feature:")
        print("   maturin develop --release --features profile, in rust/littledog-py)")
    print(f"  {'':34s}" + "".join(f"{k:>16s}" for k in overhead))
    print(f"  {'default physics':34s}" + "".join(f"{v:16.1f}" for v in overhead.values()))
    print(f"  {'short physics step':34s}" + "".join(f"{v:16.1f}" for v in overhead_short.values()))
    print("a 17-entry dict: " + ", ".join(f"{v:.1f} µs {k}" for k, v in probe.items()))
    print(f"make_vec x{n}, 1 thread      {r1:9.0f} steps/s")
    print(
        f"make_vec x{n}, {min(n, cpus)} threads     {rn:9.0f} steps/s  ({ratio:.2f}x one thread; "
        f"rounds {' '.join(f'{b / a:.2f}' for a, b in rounds)})"
    )
    print(f"SB3CrawlVecEnv x{n}           {sb3:9.0f} steps/s")
    try:
        ant = gym.make("Ant-v5")
    except Exception as e:  # noqa: BLE001 - mujoco missing or broken: say so and stop
        print(f"Ant-v5 not measured ({type(e).__name__}: install gymnasium[mujoco] to compare)")
        return 0
    ant_actions = rng.uniform(-1, 1, (256, ant.action_space.shape[0]))
    ant_rate = _median_rate(lambda: single_rate(ant, args.steps, ant_actions), args.repeats)
    ant_dt = ant.unwrapped.dt
    ant_overhead = ant_overhead_us(args.steps, ant_actions)
    antv = gym.make_vec("Ant-v5", num_envs=n, vectorization_mode="sync")
    antv_rate = _median_rate(lambda: vector_rate(antv, args.steps, n, ant_actions), args.repeats)
    print(f"gymnasium.make Ant-v5       {ant_rate:9.0f} steps/s  {ant_rate * ant_dt:7.2f} sim s/s")
    print(
        f"Ant-v5 Python overhead (wall time minus MuJoCo's step): {ant_overhead:.1f} µs/step "
        f"(littledog through gymnasium.make: {overhead['gymnasium.make']:.1f})"
    )
    print(f"make_vec Ant-v5 x{n} (sync)  {antv_rate:9.0f} steps/s")
    print(
        f"ratios littledog/Ant: single {single / ant_rate:.3f} steps/s, "
        f"{single * dt / (ant_rate * ant_dt):.3f} sim s/s; vector {rn / antv_rate:.3f} steps/s"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
