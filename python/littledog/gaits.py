"""Named gait presets: immutable :class:`littledog.config.Gait` values to pass as ``gait=``
(or by name, ``gait="long"``) and to change with ``replace``::

    import gymnasium as gym
    from littledog import gaits

    env = gym.make("littledog/Crawl-v1", gait=gaits.LONG.replace(swing={"stride": 0.12}))

Each preset is one step of the reference crawl (``docs/presets.md`` says what each replaced and
measures); with zero actions each crawls on its own (``training/evaluate.py RUN --zero-actions``).

- :data:`FREE`: no reference gait; the policy's actions alone (``Crawl-v1``'s default).
- :data:`STATIC`: the static crawl's safeguards for a learned gait: a 5 cm lift-off, the
  lift-off gate (1 cm in the coming triangle, no time limit), the COM guard (1 cm, the coming
  triangle in four-foot phases) and the touch-down search (0.2 m/s).
- :data:`REFERENCE`: ``STATIC`` with the gate and the guard on the extrapolated COM, the
  swing foot's reach box (±6 cm forward, ±4 cm sideways) and an untimed reference swing of
  10 cm strides to level footholds (searched within 3 cm).
- :data:`TIMED`: ``REFERENCE`` with 0.4 s timed swings, the COM shift into each coming
  triangle and a reference COM height of 11 cm.
- :data:`LONG`: the long crawl, ``CrawlRough-v1``'s gait: ``TIMED`` on 13.8 cm strides to
  footholds 1 cm wider and 1 cm longer at each end than the home pose's, four-foot phases of
  45 ms, a 7 cm/s push that waits for the gate and for feet that fall behind (2.4 cm), a
  10.6 cm COM height, stance feet put back down, touch-down at a 6 N load, load compensation,
  and smaller margins (gate 4 mm, guard 5 mm, reach ±8.8 cm forward).

- :data:`BRISK`: the flat crawl the learned crawl (``littledog/CrawlBrisk-v1``,
  ``policies/crawl-hybrid``) adds to: ``LONG`` with 0.3 s swings, four-foot phases of 30 ms,
  an 11 cm/s push, and the gate and the guard on the COM itself rather than the extrapolated
  one (a static crawl: the COM in the coming triangle before a foot lifts).

``LONG`` rounds the gait search's values (its trials gave, for example, a gate margin of
0.003922881176241727 m) to the millimetre, the millisecond and the newton; the episodes differ
from the search's unrounded crawl, not its statistics (``docs/presets.md`` has both).
"""

from __future__ import annotations

from littledog.config import (
    ComGuard,
    ComPush,
    Gait,
    LiftGate,
    ReferenceCom,
    ReferenceSwing,
    TouchdownSearch,
    invalid,
)

FREE = Gait()

STATIC = Gait(
    lift_height=0.05,
    gate=LiftGate(margin=0.01, wait_s=None),
    guard=ComGuard(margin=0.01, next_triangle=True),
    search=TouchdownSearch(speed=0.2),
)

REFERENCE = STATIC.replace(
    capture_point=True,
    reach=(0.06, 0.04),
    swing=ReferenceSwing(stride=0.1, foothold_search=0.03),
)

TIMED = REFERENCE.replace(
    swing={"duration": 0.4},
    com=ReferenceCom(centering=True, height=0.11),
)

LONG = TIMED.replace(
    shift_s=0.045,
    gate={"margin": 0.004},
    guard={"margin": 0.005},
    search={"stance_placing": True},
    touchdown_force=6.0,
    reach=(0.088, 0.04),
    swing={"stride": 0.138, "widening": 0.01, "lengthening": 0.01},
    com={"height": 0.106, "push": ComPush(speed=0.07, waits=True, lead=0.024)},
    load_compensation=True,
)

#: Project choices (issue 40), from 1 M-step PPO trials on the flat ground, seed 0 (its
#: ``docs/training.md`` section has each trial's figures): 0.35 s swings reached 10.5 cm/s,
#: 0.3 s ones 11.2; the capture-point gate let the COM lead out of the support in 4 % of the
#: steps and the stance feet lift off in a third of the hind swings, the COM gate in none.
BRISK = LONG.replace(
    shift_s=0.03,
    capture_point=False,
    swing={"duration": 0.3},
    com={"push": {"speed": 0.11}},
)

#: The presets by name (``gait="long"``).
PRESETS: dict[str, Gait] = {
    "free": FREE,
    "static": STATIC,
    "reference": REFERENCE,
    "timed": TIMED,
    "long": LONG,
    "brisk": BRISK,
}


def get(name: str) -> Gait:
    """The preset called ``name`` (a key of :data:`PRESETS`), or InvalidArgument."""
    if name not in PRESETS:
        raise invalid("gait", f"unknown preset {name!r}; the presets are {list(PRESETS)}")
    return PRESETS[name]
