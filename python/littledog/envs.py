"""Gymnasium environments of the LittleDog crawl: ``littledog/Crawl-v0`` (6-D task action
through the paper's whole-body IK) and ``littledog/JointCrawl-v0`` (12-D joint targets), and
the natively batched vector environment behind ``gymnasium.make_vec``.

The simulation, gait scheduler, controller, observation and reward live in Rust
(:mod:`littledog._core`); this module adds Gymnasium's spaces, argument checking and the
vector-env protocol.
"""

from __future__ import annotations

import os
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from littledog import _core

#: Observation size, the bound of every entry (the Rust core clips to it) and the controller
#: names: the core's, as the binding exposes them.
OBS_DIM = _core.OBS_DIM
OBS_BOUND = _core.OBS_BOUND
#: Entries perception appends to the observation (``perception=True``).
PERCEPTION_DIM = _core.PERCEPTION_DIM
#: The terrain boards (``terrain=``), the flat ground first.
TERRAINS = tuple(_core.TERRAINS)
#: What ``domain_randomization=True`` randomises, and over which ranges.
RANDOMIZATION_DEFAULTS = dict(_core.RANDOMIZATION_DEFAULTS)
CONTROLLERS = tuple(_core.CONTROLLERS)
#: The ``info`` keys of the reward terms and of the gait and body facts (the core's names).
REWARD_TERMS = tuple(_core.REWARD_TERMS)
INFO_KEYS = tuple(_core.INFO_KEYS)
#: What every invalid argument raises: a ``ValueError`` whose ``argument`` names it.
InvalidArgument = _core.InvalidArgument
#: The environments' arguments with the Rust core's defaults (physics, reward weights, frame
#: size); the signatures below take them from here, and the core checks every range.
_D = _core.ENV_DEFAULTS
#: Episode length at registration: 20 s at the default 100 Hz.
MAX_EPISODE_STEPS = 2000


def _int(name: str, value: Any, low: int, high: int | None = None) -> int:
    """An int (not a bool) in [low, high], or InvalidArgument naming the argument (for the
    vector environment's own arguments, which the core does not see)."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise _invalid(name, f"{name} must be an int, got {value!r}")
    if int(value) < low or (high is not None and int(value) > high):
        bounds = f"[{low}, {high}]" if high is not None else f">= {low}"
        raise _invalid(name, f"{name} must be an int {bounds}, got {value!r}")
    return int(value)


def _invalid(name: str, message: str) -> InvalidArgument:
    err = InvalidArgument(message)
    err.argument = name
    return err


class CrawlEnv(gym.Env):
    """LittleDog crawling forward on flat ground or a terrain board, commanded through
    whole-body IK.

    ## Description
    LittleDog is a 2.75 kg point-foot quadruped (Boston Dynamics). Each control step the
    agent commands the velocity of the whole robot's centre of mass (COM) and of the swing
    foot; one of the controllers of *Inverse Kinematics for a Point-Foot Quadruped Robot with
    Dynamic Redundancy Resolution* (the hybrid one by default) maps that 6-D command to the 12
    joints, whose position servos are simulated with rapier3d. A crawl gait scheduler
    decides which foot swings (order HR, FR, HL, FL, one at a time): a four-foot support
    phase of 0.1 s in which only the COM moves, then a swing that ends when the foot touches
    down (after at least 0.1 s) or after 0.8 s. The goal is to walk forward (+x) without
    falling.

    ``terrain`` puts a board in the robot's way, in the spirit of DARPA Learning Locomotion's
    (whose goal was 7.2 cm/s over obstacles up to 10.7 cm): ``"rough"`` (rocks 4-12 cm
    across), ``"steps"`` (three up, three down), ``"slope"`` (a ramp, a plateau and a ramp
    down), ``"barrier"`` (a bar across the path) or ``"course"`` (the four in sequence), each
    1.2 m long and 0.8 m wide after a flat start pad, its obstacle height
    ``terrain_difficulty`` × 10.7 cm, a new board every episode, generated from the episode's
    seed. Beyond the board the ground is flat.

    ## Action Space
    ``Box(-1, 1, (6,), float32)``; any real array-like of shape (6,) is accepted and clipped
    to the box; NaN or infinite values raise ``ValueError``.

    | Num | Action | Scale at ±1 | Unit |
    |-----|--------|-------------|------|
    | 0 | COM velocity forward (body heading frame) | 0.15 | m/s |
    | 1 | COM velocity left | 0.10 | m/s |
    | 2 | COM velocity up | 0.05 | m/s |
    | 3 | swing-foot velocity forward (ignored during four-foot phases) | 1.0 | m/s |
    | 4 | swing-foot velocity left (ignored during four-foot phases) | 0.3 | m/s |
    | 5 | swing-foot velocity up (ignored during four-foot phases) | 0.5 | m/s |

    ``com_velocity_scale`` sets the scales of actions 0–2, ``swing_velocity_scale`` those of
    actions 3–5 (the defaults above).

    The desired COM and swing-foot positions integrate these velocities and may lead the
    measured ones by at most 2 cm. With ``swing_lift_height`` = h > 0 the swing foot's upward
    velocity is at least h / 0.1 s for the first 0.1 s of a swing (a lift-off; the earliest
    touch-down is at 0.1 s), whatever action 5 asks. With ``swing_lift_margin`` = m a four-foot
    phase lasts until the COM's static stability margin in the coming three-foot triangle is
    at least m (and at most ``swing_lift_wait`` = 0.8 s beyond its 0.1 s), so a foot lifts
    only over a stable support; with ``swing_lift_wait=None`` it waits without limit, and also
    for the coming triangle's three feet to be on the ground, meanwhile putting one that is
    off it back down, straight down at ``swing_touchdown_speed`` (if that is set). With
    ``com_guard_margin`` = m, the COM command (actions 0–1) may bring the COM no nearer than
    m to an edge of the support polygon (the four feet, or the three stance feet during a
    swing): its speed towards each edge is at most the COM's distance from that
    limit over 0.2 s, a COM beyond it is sent back in at the shortfall over 0.2 s (at most
    10 cm/s), and the COM target is kept inside it. This is the paper's proposed stability
    potential with a flat region. With ``com_guard_next_triangle=True`` the guarded polygon
    in a four-foot phase is the coming triangle instead, so the guard brings the COM into it
    before the lift-off. With ``swing_touchdown_speed`` = v > 0, a swing whose foot
    is still in the air at its 0.8 s timeout goes on for up to 0.4 s more, the foot lowered
    straight down at v whatever actions 3–5 ask, until it touches the ground (a touch-down
    search). With ``capture_point=True`` the lift-off gate and the COM guard measure their
    margins on the extrapolated COM (Hof's XCoM: the COM plus its velocity over the last
    control step times √(h/g), h its height above the local ground) instead of the COM, so
    that a COM moving towards an edge counts as nearer to it. With ``swing_reach`` = (f, s)
    the swing foot's target stays within ±f forward and ±s sideways of the leg's nominal
    foothold (the home pose's foot relative to its COM, turned by the body's yaw, following
    the COM), and actions 3–4 cannot carry it further out. With ``swing_stride`` = d, actions
    3–5 add to a reference swing: after the 0.1 s lift-off the foot heads for its nominal
    foothold advanced by d/2 along the heading and is lowered once within 1 cm of it, so that
    zero actions crawl forward with the static crawl's gate and guard (a residual policy).
    With ``foothold_search`` = r as well, on a terrain the reference swing reads the board: at
    the swing's start its target moves to the nearest spot within r that is level over the
    foot's patch (±1.5 cm, within 3 mm), and after the lift-off the foot rises until it is
    1.5 cm above the highest ground between it and the target before it heads there.
    With ``swing_widening`` = w (m, in [0, 0.05]) as well as ``swing_stride``, the reference
    swing's targets lie w outside the nominal footholds on each side (the ``swing_reach`` box
    stays about the nominal ones): a wider stance, whose hind swings stand on a wider
    triangle. With ``swing_lengthening`` = l (m, in [0, 0.05]), likewise, the front feet's
    targets lie l ahead of their nominal footholds and the hind feet's l behind theirs: a
    longer stance, with more room for the COM along the heading.
    With ``com_centering=True`` the COM actions add to a reference COM shift towards the
    centroid of the support the COM guard watches (at 0.5 /s of the way, at most 3 cm/s), so
    that zero actions move the COM into each coming triangle without waiting for the guard.
    With ``swing_duration`` = T as well as ``swing_stride``, the reference swing is timed: at
    the swing's start it plans a path of T s from the foot to its target (the foothold
    search's, if any), rising over the first quarter to 2 cm above the higher end (or to the
    foothold search's clearance over the ground between, if higher), moving across between
    10 % and 90 % of T and coming down over the last quarter, each part a minimum-jerk
    blend, aimed 1 cm below the target's ground; the foot tracks it (the path's velocity plus
    15 /s times the way to it) and goes straight down at 0.3 m/s after T.
    With ``com_height`` = h, the vertical COM action adds to a reference COM height: the COM
    heads for h above the mean height of the stance feet's centres at 2 /s of the way, at
    most 3 cm/s (the home pose's h is 0.130 m), so that zero actions keep the body's height
    over the feet instead of keeping whatever it sagged to; on rocks a lower h stands better
    (``docs/timed-swing-training.md``).
    With ``stance_placing=True`` (it needs ``swing_touchdown_speed`` > 0) every stance foot
    without a contact, in swings and four-foot phases, is moved straight down at the gate's
    placing speed (20 /s × (its height above the lowest ground under it + 2 mm), at most
    ``swing_touchdown_speed``) on top of the controller's tasks, where the IK would hold it
    where it is; it made the timed reference crawl under a forward COM command fall far less
    on rocks and slow crawls fall more (``docs/timed-swing-training.md``).
    With ``com_speed`` = v (m/s, in [0, 0.15]) the forward COM action adds to a reference
    forward push: zero actions command the COM forward at v along the heading, under the COM
    guard like the action (``com_speed=0.0375`` and zero actions step exactly as
    ``action[0] = 0.25`` at the default scale), so that a policy's forward action is a
    residual on a steady push; on the timed reference crawl at difficulty 0.4 a 4.5 cm/s push
    fell less, and went faster, than a push learned from zero (``docs/timed-swing-training.md``).
    With ``com_speed_waits=True`` (it needs ``com_speed``) that push pauses while the lift-off
    gate holds a four-foot phase beyond its nominal 0.1 s, so that the COM shift and the guard
    take the COM into the coming triangle: under the push the compensated crawl's COM was
    held against that triangle's front edge, 3 mm inside it (short of both the guard's and
    the gate's margins), for seconds, until the body pitched over its front feet
    (``docs/timed-swing-training.md``).
    ``shift_duration`` (s, in (0, 10]; 0.1 by default) is the least a four-foot phase lasts
    (with the lift-off gate, until the gate opens): a crawl's cycle is four shifts and four
    swings, and the compensated crawl's gate opens at once at the end of each 0.1 s shift,
    so the shifts took 0.4 s of its 1.9 s cycle (``docs/timed-swing-training.md``).
    With ``com_speed_lead`` = d (m, in [0, 0.1]; it needs ``com_speed``) the push also pauses
    while the COM is more than d ahead of the mean of the four feet along the heading: the
    falls of the compensated crawl pushed at 6 cm/s came with the COM 8–9 cm ahead of feet
    that had fallen behind, where it walks a median 1.2 cm ahead (0.6 cm at its own push).
    With ``swing_touchdown_force`` = f (N, in (0, 30]) a swing ends at touch-down only once
    its foot bears more than f (the vertical ground force; LittleDog's feet carry force
    sensors), not at its first contact (0.03 N); until then the swing goes on lowering it. On
    long strides over rocks a swing that ended at a graze left its foot a few mm up, and the
    body tipped over that corner (``docs/timed-swing-training.md``).
    With ``load_compensation=True`` (task actions) the stance legs' servo targets are offset
    by the deflection their share of the weight causes at the servos' gains, Δq = τ / k_p with
    τ = −J_legᵀ Rᵀ (0, 0, f) and f each stance foot's vertical load from statics (the weight
    over the stance feet with no moment about the COM): LittleDog's soft position servos
    deflect 0.03 rad standing, and at each lift-off the three stance legs' loads jump, so the
    body sagged towards the lifted corner before the controller's feedback took it up; on
    the rocks at 14 cm strides the searched crawl fell in 1 of 40 episodes with it and 5
    without (``docs/timed-swing-training.md``).

    ## Observation Space
    ``Box(-100, 100, (60,), float32)``, or ``(145,)`` with ``perception=True``; always
    finite (entries are clipped to ±100, which only a diverging simulation reaches).
    "Heading frame": the world turned by the body's yaw.

    | Num | Observation | Unit |
    |-----|-------------|------|
    | 0 | body height above the local ground (the mean ground height under the feet) | m |
    | 1-4 | body orientation quaternion (w, x, y, z), w ≥ 0 | |
    | 5-7 | body linear velocity, body frame | m/s |
    | 8-10 | body angular velocity, body frame | rad/s |
    | 11-22 | joint angles, FL FR HL HR × (hip roll, hip pitch, knee) | rad |
    | 23-34 | joint rates | rad/s |
    | 35-46 | foot centres relative to the COM, heading frame, FL FR HL HR × (x, y, z) | m |
    | 47-50 | foot contact flags | |
    | 51-54 | gait leg one-hot (the swing foot, or the next one during a four-foot phase) | |
    | 55 | 1 while a foot swings, 0 in a four-foot phase | |
    | 56 | phase progress in [0, 1] | |
    | 57-58 | COM relative to the stance feet's centroid, heading frame (x, y) | m |
    | 59 | static stability margin of the COM over the stance feet | m |
    | 60-95 | perception: body height above the ground, 3 × 3 grid 4 cm apart at each foot | m |
    | 96-144 | perception: the same on x = 0, 5, …, 30 cm × y = −15, …, 15 cm ahead | m |

    ## Rewards
    ``reward = forward + survive + ctrl + tilt + stability + slip + swing_contact +
    action_rate``, each in ``info`` (``reward_forward``, ``reward_survive``, ``reward_ctrl``,
    ``reward_tilt``, ``reward_stability``, ``reward_slip``, ``reward_swing_contact``,
    ``reward_action_rate``, as Ant-v5 names its terms) and adding up to the reward exactly:

    - ``forward``: ``forward_reward_weight`` × COM velocity along world +x (m/s), at most
      ``forward_speed_cap`` (a fall forward earns no more than walking at that speed);
    - ``survive``: ``healthy_reward`` per step that does not terminate;
    - ``ctrl``: −``ctrl_cost_weight`` × mean squared action;
    - ``tilt``: −``tilt_cost_weight`` × tilt² (rad², angle between body and world z);
    - ``stability``: ``stability_reward_weight`` × stability margin clipped to ±5 cm;
    - ``slip``: −``slip_cost_weight`` × the summed horizontal speed (m/s) of the feet on the
      ground at both ends of the step (Isaac Lab's ``feet_slide``; off by default);
    - ``swing_contact``: −``swing_contact_cost_weight`` in a step whose swing foot touches the
      ground and goes on swinging (a dragged foot; off by default);
    - ``action_rate``: −``action_rate_cost_weight`` × mean squared change of the (clipped)
      action from the step before, zero before an episode's first (legged_gym's
      ``action_rate``; off by default).

    ## Info
    ``step`` returns, and ``reset`` returns all but the reward terms:

    | Key | Type | Meaning |
    |---|---|---|
    | ``reward_forward`` … ``reward_action_rate`` | float | the reward terms above |
    | ``swing_leg`` | str | ``"FL"``, ``"FR"``, ``"HL"`` or ``"HR"``: swinging or next |
    | ``swinging`` | bool | a foot is in the air (not a four-foot phase) |
    | ``phase_progress`` | float | progress of the current phase in [0, 1] |
    | ``steps_taken`` | int | swings completed this episode |
    | ``stability_margin`` | float | static stability margin over the stance feet, m |
    | ``com_position`` | ndarray (3,) float64 | COM, world frame, m |
    | ``x_position`` | float | COM x, m |
    | ``contacts`` | ndarray (4,) bool | foot contact flags, FL FR HL HR |
    | ``time`` | float | simulated time since reset, s |
    | ``mechanical_power`` | float | sum over the 12 joints of abs(torque × joint rate), W |
    | ``feet`` | ndarray (4, 3) float64 | foot positions, world frame, m |
    | ``limit_activations`` | int | joints whose position-limit task was active this step |
    | ``diverged`` | bool | the simulation blew up (the episode ends) |
    | ``fall_cause`` | str | why the episode ended (Episode End), else ``""`` |
    | ``swing_foothold`` | ndarray (2,) float64 | the swing's chosen foothold (x, y, m), else 0 |
    | ``swing_foothold_chosen`` | bool | ``swing_foothold`` holds a foothold |

    ``swing_foothold`` is the ground spot the swing foot aims at, chosen by the foothold
    search (``foothold_search`` on a terrain) at the swing's first command; where there is
    none it is (0, 0) and ``swing_foothold_chosen`` is false: without a search, in a four-foot
    phase, on the step that lifts the foot (``swinging`` turns true before that command), and
    from the step the swing ends (whose ``feet`` are where it landed).

    ## Starting State
    The home standing pose plus uniform noise of ±``reset_noise_scale`` rad on every joint,
    level, facing +x at the origin (on a terrain, on the board's flat start pad), settled for
    50 ms; the gait starts in a four-foot phase before the HR swing.

    ## Episode End
    Terminates when the robot falls (tilt above 40°, body below 7 cm above the local ground,
    or the body or a knee touching the ground) or the simulation diverges
    (``info["diverged"]``); ``info["fall_cause"]`` says which: ``"contact"`` (the body or a
    knee touched the ground), ``"tilt"``, ``"height"``, ``"ik"`` (the IK could not be
    solved) or ``"diverged"``. Truncates after
    ``max_episode_steps`` = 2000 steps (20 s at 100 Hz) when made with ``gymnasium.make``.

    ## Arguments
    | Argument | Default | Meaning |
    |---|---|---|
    | ``controller`` | ``"hybrid"`` | ``"single_leg"``, ``"workspace_centering"`` or ``"hybrid"`` |
    | ``control_hz`` | 100.0 | control rate (LittleDog's host ran about 100 Hz) |
    | ``physics_dt`` | 0.005 | physics step, s (1/control_hz must be a multiple) |
    | ``solver_iterations`` | 5 | rapier solver iterations (substeps per physics step) |
    | ``pgs_iterations`` | 4 | PGS sweeps over the constraints inside each substep |
    | ``mass_matrix`` | ``"step"`` | mass matrix rebuilt per physics ``"step"`` or ``"substep"`` |
    | ``friction`` | 1.0 | foot-ground friction coefficient |
    | ``reset_noise_scale`` | 0.02 | joint noise at reset, rad |
    | ``terrain`` | ``"flat"`` | or a board: rough, steps, slope, barrier, course (all four) |
    | ``terrain_difficulty`` | 0.4 | obstacle height / 10.7 cm, in [0, 1] (0.4: 4.3 cm) |
    | ``perception`` | False | append the terrain heights to the observation |
    | ``domain_randomization`` | False | True, or a dict of parts to change (below) |
    | ``forward_reward_weight`` | 10.0 | per m/s forward |
    | ``forward_speed_cap`` | 0.15 | largest rewarded forward speed, m/s (> 0) |
    | ``healthy_reward`` | 0.5 | per step |
    | ``ctrl_cost_weight`` | 0.02 | per mean squared action |
    | ``tilt_cost_weight`` | 2.0 | per rad² of tilt |
    | ``stability_reward_weight`` | 5.0 | per m of margin |
    | ``slip_cost_weight`` | 0.0 | per m/s of foot slip on the ground |
    | ``swing_contact_cost_weight`` | 0.0 | per step of a swing foot on the ground |
    | ``action_rate_cost_weight`` | 0.0 | per mean squared change of the action from the last step |
    | ``swing_lift_height`` | 0.0 | lift-off height in a swing's first 0.1 s (m, ≤ 0.1; 0: off) |
    | ``swing_lift_margin`` | None | COM margin (m) in the next triangle a lift-off waits for |
    | ``swing_lift_wait`` | 0.8 | longest wait of the lift-off gate (s; None: no limit) |
    | ``com_guard_margin`` | None | COM margin (m) in the support polygon the COM command keeps |
    | ``com_guard_next_triangle`` | False | in four-foot phases guard the coming triangle |
    | ``capture_point`` | False | the gate and the guard measure the extrapolated COM |
    | ``swing_reach`` | None | (forward, sideways) half-sizes (m) of the swing foot's box |
    | ``swing_stride`` | None | stride (m) of a reference swing the swing actions add to |
    | ``foothold_search`` | None | radius (m) in which the reference swing seeks level ground |
    | ``swing_widening`` | None | the reference swing's targets this much (m) wider each side |
    | ``swing_lengthening`` | None | … this much (m) further forward (front) and back (hind) |
    | ``com_centering`` | False | a reference COM shift towards the guarded support's centroid |
    | ``swing_duration`` | None | duration (s) of a timed reference swing (with ``swing_stride``) |
    | ``shift_duration`` | 0.1 | the least a four-foot phase lasts (s) |
    | ``com_height`` | None | a reference COM height (m) above the stance feet |
    | ``stance_placing`` | False | stance feet without a contact moved back down |
    | ``com_speed`` | None | a reference forward COM speed (m/s) the forward action adds to |
    | ``com_speed_waits`` | False | that push paused while the lift-off gate waits |
    | ``com_speed_lead`` | None | that push paused while the COM leads the feet by more (m) |
    | ``com_velocity_scale`` | (0.15, 0.1, 0.05) | COM velocity (m/s) at actions 0–2 = 1 |
    | ``swing_velocity_scale`` | (1.0, 0.3, 0.5) | swing-foot velocity (m/s) at actions 3–5 = 1 |
    | ``swing_touchdown_speed`` | 0.0 | touch-down search speed past a swing's timeout (m/s) |
    | ``swing_touchdown_force`` | None | the load (N) a swing foot must bear to touch down |
    | ``load_compensation`` | False | servo targets offset by the stance legs' load deflections |
    | ``render_mode`` | None | ``"rgb_array"`` for frames |
    | ``width``, ``height`` | 480, 360 | frame size |

    Invalid values raise ``littledog.InvalidArgument`` (a ``ValueError``) naming the argument
    in its message and its ``argument`` attribute; the Rust core checks every range.
    ``reset(options={"terrain_difficulty": d})`` sets the difficulty from that episode on (a
    curriculum's level; ``set_terrain_difficulty(d)`` does the same from the next reset);
    any other key raises ``ValueError``. ``ground_height(x, y)`` and ``terrain_map()`` give
    the episode's ground. ``reset(seed=None)`` continues
    the environment's own seed sequence, so a run is reproducible from its first seed. The
    ``dt`` property is the simulated time per step, 1/``control_hz`` s, as MujocoEnv's.

    ## Domain Randomisation
    Off by default. ``domain_randomization=True`` draws, each episode from its seed, the
    ground friction (uniform in [0.5, 1.25]), the body's mass and inertia (× [0.9, 1.1]) and
    its COM offset (±1 cm in x and y), and the servos' kp and kd (each × [0.8, 1.2]); and
    each step it applies the action one control step late, adds uniform noise to every
    observation entry (±5 mm heights and positions, ±0.01 quaternion and joint angles,
    ±0.05 m/s, ±0.1 rad/s, ±0.3 rad/s joint rates, ±1 cm perception; none on contacts and the
    gait's state) and pushes the body horizontally by up to 0.3 N·s every 2-5 s. A dict
    changes parts of that set (``RANDOMIZATION_DEFAULTS`` lists them): ``{"friction": (0.3,
    1.0), "push_impulse": 0}``, with ``None`` or 0 turning a part off. Only the simulated
    physics varies; the controllers use the nominal model. ``physics_variation()`` gives the
    episode's draw. The same seed gives the same draws.

    ## Version History
    - v0: initial version. Before the first release its reward was revised (forward speed
      capped at 0.15 m/s, alive bonus 0.1 → 0.5, stability weight 2 → 5) because the first
      weights made falling forward the best return, and its gait sped up (four-foot phases
      0.4 s → 0.1 s, swing-foot scale (0.6, 0.3, 0.4) → (1.0, 0.3, 0.5) m/s) because a
      0.4 s phase capped a crawl below the 7.2 cm/s target. Later its default physics became
      one substep of 4 PGS sweeps per 1 ms step (was 4 substeps of 1 sweep: the same case
      table, about 3× faster; ``physics_dt=0.001, solver_iterations=4, pgs_iterations=1,
      mass_matrix="substep"`` gives those dynamics), and rapier's multibody became
      tree-sparse (the same dynamics to f32 rounding); then a physics step of 5 ms, five
      1 ms substeps of 4 sweeps (contacts rebuilt every 5 ms instead of every 1 ms: the same
      case table, 1.2× faster;
      ``physics_dt=0.001, solver_iterations=1`` gives the previous one); then the multibody's
      mass matrix rebuilt once per physics step instead of at every substep (the same case
      table, about 1.4× faster; ``mass_matrix="substep"`` gives the previous physics). Its
      arguments and
      ``info`` keys were renamed to Gymnasium's MuJoCo names (``reset_noise`` →
      ``reset_noise_scale``, ``alive_reward`` → ``healthy_reward``, ``reward_alive`` →
      ``reward_survive``, ``reward_control`` → ``reward_ctrl``). Then the controllers were made
      the paper's (the hybrid's reference re-solved under the joint-limit locks, a continuous
      velocity-damper limit task instead of one switched on and off, pseudo-inverses damped
      by the joint speed limit instead of a constant 1e-3, a servo command that cannot lead
      the joints by more than the servos' saturation error), so the same action maps to
      other joint rates near limits and singularities; the committed policy was fine-tuned
      for it (``policies/crawl-hybrid/REPRODUCE.md``). Then the terrain boards
      (``terrain``, ``terrain_difficulty``), ``perception`` and ``domain_randomization``
      (off by default) were added, and the body
      height (observation 0 and the 7 cm fall rule) became the height above the local
      ground; on the flat ground (the default) the environment is unchanged, bit for bit.
      Then a foot-slip cost and a grounded-swing cost (``slip_cost_weight``,
      ``swing_contact_cost_weight``, 0 by default, so the reward is unchanged) and their
      ``info["reward_slip"]``, ``info["reward_swing_contact"]``, a swing lift-off
      (``swing_lift_height``, 0 by default: the swing as it was) and a lift-off gate on the
      stability margin (``swing_lift_margin``, off by default); then a COM guard
      (``com_guard_margin``, off by default); then a touch-down search
      (``swing_touchdown_speed``, off by default), the COM action's scale as an argument
      (``com_velocity_scale``, the same default) and ``info["fall_cause"]``; then a lift-off
      gate without a time limit (``swing_lift_wait=None``; 0.8 s by default, as before) and a
      guard of the coming triangle (``com_guard_next_triangle``, off by default); then margins
      on the extrapolated COM (``capture_point``, off by default) and the swing foot's reach
      box (``swing_reach``) and reference swing (``swing_stride``), both off by default; then
      the reference swing's terrain-aware footholds and clearance (``foothold_search``) and a
      reference COM shift (``com_centering``), both off by default; then a timed reference
      swing (``swing_duration``, off by default) and the swing action's scale as an argument
      (``swing_velocity_scale``, the same default); then a reference COM height
      (``com_height``, off by default), and a foot that the static crawl's gate puts back
      down goes at a speed set by its height above the ground (the touch-down speed at
      1 cm and more) instead of always at the touch-down speed; then stance feet put back
      down (``stance_placing``, off by default); then a reference forward COM speed
      (``com_speed``, off by default); then a touch-down by load (``swing_touchdown_force``,
      off by default); then the servos' load compensation (``load_compensation``, off by
      default); then the push's pauses at the lift-off gate (``com_speed_waits``) and ahead
      of the feet (``com_speed_lead``), both off by default, and the four-foot phase's length
      as an argument (``shift_duration``, the same default).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 100}
    #: The core's action mode: task space (a controller maps the 6-D action to the joints).
    _mode = "task"

    def __init__(
        self,
        controller: str | None = _D["controller"],
        control_hz: float = _D["control_hz"],
        physics_dt: float = _D["physics_dt"],
        solver_iterations: int = _D["solver_iterations"],
        pgs_iterations: int = _D["pgs_iterations"],
        mass_matrix: str = _D["mass_matrix"],
        friction: float = _D["friction"],
        reset_noise_scale: float = _D["reset_noise_scale"],
        terrain: str = _D["terrain"],
        terrain_difficulty: float = _D["terrain_difficulty"],
        perception: bool = _D["perception"],
        domain_randomization: bool | dict = _D["domain_randomization"],
        forward_reward_weight: float = _D["forward_reward_weight"],
        forward_speed_cap: float = _D["forward_speed_cap"],
        healthy_reward: float = _D["healthy_reward"],
        ctrl_cost_weight: float = _D["ctrl_cost_weight"],
        tilt_cost_weight: float = _D["tilt_cost_weight"],
        stability_reward_weight: float = _D["stability_reward_weight"],
        slip_cost_weight: float = _D["slip_cost_weight"],
        swing_lift_height: float = _D["swing_lift_height"],
        swing_lift_margin: float | None = _D["swing_lift_margin"],
        swing_lift_wait: float | None = _D["swing_lift_wait"],
        com_guard_margin: float | None = _D["com_guard_margin"],
        com_guard_next_triangle: bool = _D["com_guard_next_triangle"],
        capture_point: bool = _D["capture_point"],
        swing_reach: tuple[float, float] | None = _D["swing_reach"],
        swing_stride: float | None = _D["swing_stride"],
        foothold_search: float | None = _D["foothold_search"],
        swing_widening: float | None = _D["swing_widening"],
        swing_lengthening: float | None = _D["swing_lengthening"],
        com_centering: bool = _D["com_centering"],
        swing_duration: float | None = _D["swing_duration"],
        shift_duration: float = _D["shift_duration"],
        com_height: float | None = _D["com_height"],
        stance_placing: bool = _D["stance_placing"],
        com_speed: float | None = _D["com_speed"],
        com_speed_waits: bool = _D["com_speed_waits"],
        com_speed_lead: float | None = _D["com_speed_lead"],
        com_velocity_scale: tuple[float, float, float] = _D["com_velocity_scale"],
        swing_velocity_scale: tuple[float, float, float] = _D["swing_velocity_scale"],
        swing_touchdown_speed: float = _D["swing_touchdown_speed"],
        swing_touchdown_force: float | None = _D["swing_touchdown_force"],
        load_compensation: bool = _D["load_compensation"],
        swing_contact_cost_weight: float = _D["swing_contact_cost_weight"],
        action_rate_cost_weight: float = _D["action_rate_cost_weight"],
        render_mode: str | None = None,
        width: int = _D["width"],
        height: int = _D["height"],
    ):
        if render_mode not in (None, "rgb_array"):
            raise _invalid(
                "render_mode", f"render_mode must be None or 'rgb_array', got {render_mode!r}"
            )
        # Every other argument goes to the core as it was given (the core owns the checks).
        args = dict(locals())
        for name in ("self", "render_mode", "__class__"):
            args.pop(name, None)
        self._env = _core.CrawlEnv(**self._core_kwargs(args))
        self._dim = self._env.action_dim
        self.action_space = spaces.Box(-1.0, 1.0, (self._dim,), np.float32)
        self.observation_space = spaces.Box(-OBS_BOUND, OBS_BOUND, (self._env.obs_dim,), np.float32)
        self.render_mode = render_mode
        self.width, self.height = int(width), int(height)
        self.metadata = {**type(self).metadata, "render_fps": int(round(1.0 / self.dt))}
        self._closed = False

    @property
    def dt(self) -> float:
        """Simulated seconds per environment step, 1/``control_hz`` (as MujocoEnv's ``dt``)."""
        return self._env.dt

    @classmethod
    def _core_kwargs(cls, args: dict[str, Any]) -> dict[str, Any]:
        """The core's keywords for these arguments: ``mode`` says which action; a controller
        of None is left to the core's default (and any controller given with joint actions
        goes to the core, which refuses it)."""
        args = dict(args)
        controller = args.pop("controller", None)
        given = {} if controller is None else {"controller": controller}
        return {"mode": cls._mode, **args, **given}

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self._check_open()
        difficulty = _reset_difficulty(options)
        if seed is not None and (isinstance(seed, bool) or not 0 <= int(seed) < 2**64):
            raise _invalid("seed", f"seed must be an int in [0, 2**64), got {seed!r}")
        if difficulty is not None:
            self._env.set_terrain_difficulty(difficulty)
        obs = self._env.reset(None if seed is None else int(seed))
        return obs, self._env.info()

    def step(self, action):
        if self._closed:
            raise RuntimeError("the environment is closed")
        # The core takes any real array-like of shape (dim,) (float32/float64 arrays without
        # a conversion), rejects other shapes, complex, NaN or infinite values (ValueError,
        # nothing changes) and clips to [-1, 1]; it returns a float reward and a bool.
        obs, reward, terminated, info = self._env.step(action)
        return obs, reward, terminated, False, info

    def push(self, impulse) -> None:
        """Pushes the body with a linear impulse (3,) in N·s, world frame, before the next
        step (a disturbance for robustness tests; not replayed when pickling)."""
        self._check_open()
        self._env.push(np.asarray(impulse, dtype=np.float64))

    def set_terrain_difficulty(self, difficulty: float) -> None:
        """Sets the terrain difficulty, in [0, 1], from the next reset on."""
        self._check_open()
        self._env.set_terrain_difficulty(_real("terrain_difficulty", difficulty))

    def physics_variation(self) -> dict:
        """This episode's drawn physics (domain randomisation): ``friction`` (None: not
        randomised), ``body_mass_scale``, ``body_com_offset`` (3,), ``kp_scale``,
        ``kd_scale``."""
        return self._env.physics_variation()

    def ground_height(self, x: float, y: float) -> float:
        """The ground's height at (x, y) this episode, m (0 on the flat ground)."""
        return self._env.ground_height(float(x), float(y))

    def terrain_map(self):
        """This episode's board as ``(heights, x0, y0, cell)``, ``heights[i, j]`` the ground at
        x = x0 + j·cell, y = y0 + i·cell (float64, m); None on the flat ground."""
        return self._env.terrain_map()

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        self._check_open()
        return self._env.render()

    def close(self):
        self._closed = True

    def _check_open(self):
        if self._closed:
            raise RuntimeError("the environment is closed")


class JointCrawlEnv(CrawlEnv):
    """LittleDog crawling forward on flat ground, commanded joint by joint.

    The same robot, gait scheduler, observation, reward, start and end as
    :class:`CrawlEnv` (see there), as the baseline that shows what the low-dimensional task
    action buys.

    ## Action Space
    ``Box(-1, 1, (12,), float32)``: joint position targets, ``home + 0.6 rad × action``
    (clipped to the joint limits), FL FR HL HR × (hip roll, hip pitch, knee). The servo
    targets move towards them at no more than the joint speed limits (7, 7 and 10 rad/s for
    hip roll, hip pitch and knee; 0.07 or 0.1 rad per step) and lead the measured angles by
    at most the servos' saturation error, as the task action's targets do. Any real
    array-like of shape (12,) is accepted and clipped; NaN or infinite values raise
    ``ValueError``.

    ## Arguments
    As :class:`CrawlEnv` but without ``controller``.

    ## Version History
    - v0: initial version; its default physics changed with :class:`CrawlEnv`'s (see there).
      Then its servo targets became rate-limited at the joint speed limits: a policy trained
      without the limit moved its joints at up to 17 rad/s (above 7 rad/s in half its steps),
      which LittleDog's servos cannot, and the task action's controllers never asked for.
    """

    _mode = "joint"

    def __init__(self, **kwargs):
        super().__init__(controller=kwargs.pop("controller", None), **kwargs)


def _real(name: str, value: Any) -> float:
    """A real number (not a bool), or InvalidArgument naming the argument."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise _invalid(name, f"{name} must be a real number, got {value!r}")
    return float(value)


def _reset_difficulty(options: dict | None) -> float | None:
    """The terrain difficulty ``reset(options=...)`` sets, if any; any other key raises."""
    if not options:
        return None
    unknown = sorted(set(options) - {"terrain_difficulty"})
    if unknown:
        raise _invalid(
            "options",
            f"options: the only reset option is 'terrain_difficulty', got {unknown}",
        )
    return _real("terrain_difficulty", options["terrain_difficulty"])


def _autoreset_mode(mode: Any) -> AutoresetMode:
    if isinstance(mode, AutoresetMode):
        return mode
    if isinstance(mode, str):
        key = mode.replace("_", "").replace("-", "").lower()
        for m in AutoresetMode:
            if key in (m.value.lower(), m.name.replace("_", "").lower()):
                return m
    raise _invalid(
        "autoreset_mode",
        "autoreset_mode must be AutoresetMode.NEXT_STEP or SAME_STEP (or their names), "
        f"got {mode!r}",
    )


class CrawlVectorEnv(VectorEnv):
    """``num_envs`` crawl environments stepped in one Rust call on threads the batch owns.

    What ``gymnasium.make_vec("littledog/Crawl-v0", num_envs=N)`` returns. Same arguments as
    :class:`CrawlEnv` (``render_mode`` excepted; ``width`` and ``height`` are ignored), plus
    ``num_envs``, ``max_episode_steps`` (truncation; ``make_vec`` passes the registered 2000),
    ``autoreset_mode`` (NEXT_STEP, gymnasium's default, or SAME_STEP, whose
    ``info["final_obs"]`` holds the last observations of the episodes that ended) and
    ``threads`` (default: the CPU count, at most ``num_envs``). ``reset(seed=s)`` seeds the
    environments with s, s+1, …, s+N−1, so the vector env equals N single environments with
    those seeds.

    ``info`` has every key of :class:`CrawlEnv`'s, one array entry per environment (``feet``
    (N, 4, 3), ``com_position`` (N, 3), ``contacts`` (N, 4), ``swing_leg`` an array of str),
    each with gymnasium's ``_key`` mask (all True: every environment reports every key);
    ``reset`` gives the facts without the reward terms; ``reset(options={"terrain_difficulty":
    d})`` sets every environment's difficulty, ``set_terrain_difficulty(i, d)`` one's from its
    next reset. The facts are those of the step taken,
    like the rewards: in SAME_STEP mode, of the episode that ended (the observation is the new
    episode's); after a NEXT_STEP autoreset, of the new episode.
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}
    _single = CrawlEnv

    def __init__(
        self,
        num_envs: int = 1,
        max_episode_steps: int | None = MAX_EPISODE_STEPS,
        autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
        threads: int | None = None,
        **kwargs,
    ):
        num_envs = _int("num_envs", num_envs, 1)
        if kwargs.get("render_mode") is not None:
            raise _invalid("render_mode", "render_mode: the vector environment does not render")
        for ignored in ("render_mode", "width", "height"):
            kwargs.pop(ignored, None)
        self._autoreset = _autoreset_mode(autoreset_mode)
        if self._autoreset not in (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP):
            raise _invalid("autoreset_mode", f"autoreset_mode {self._autoreset} is not supported")
        if threads is None:
            threads = min(num_envs, os.cpu_count() or 1)
        threads = _int("threads", threads, 1)
        if max_episode_steps is not None:
            max_episode_steps = _int("max_episode_steps", max_episode_steps, 1)
        core = self._single._core_kwargs(kwargs)
        self._batch = _core.CrawlBatch(
            num_envs,
            self._autoreset == AutoresetMode.SAME_STEP,
            max_episode_steps,
            threads,
            **core,
        )
        self.num_envs = num_envs
        dim = self._batch.action_dim
        self.single_action_space = spaces.Box(-1.0, 1.0, (dim,), np.float32)
        self.single_observation_space = spaces.Box(
            -OBS_BOUND, OBS_BOUND, (self._batch.obs_dim,), np.float32
        )
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.metadata = {
            **type(self).metadata,
            "autoreset_mode": self._autoreset,
            "render_fps": int(round(1.0 / self._batch.dt)),
        }
        self._dim = dim
        self.render_mode = None
        self._closed = False

    def _infos(self, out: dict[str, Any], keys: tuple[str, ...]) -> dict[str, Any]:
        """Gymnasium's vector ``info``: each key's per-environment array and its ``_key`` mask."""
        infos: dict[str, Any] = {}
        every = np.ones(self.num_envs, dtype=bool)
        for key in keys:
            value = out[key]
            infos[key] = np.asarray(value) if key in ("swing_leg", "fall_cause") else value
            infos[f"_{key}"] = every.copy()
        return infos

    def reset(self, *, seed: int | list[int | None] | None = None, options: dict | None = None):
        super().reset(seed=seed if seed is None or isinstance(seed, int | np.integer) else None)
        if self._closed:
            raise RuntimeError("the environment is closed")
        difficulty = _reset_difficulty(options)
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, int | np.integer) and not isinstance(seed, bool):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise _invalid("seed", f"seed: expected {self.num_envs} seeds, got {len(seeds)}")
        if difficulty is not None:
            for i in range(self.num_envs):
                self._batch.set_terrain_difficulty(i, difficulty)
        obs, facts = self._batch.reset(seeds)
        return obs, self._infos(facts, INFO_KEYS)

    def step(self, actions):
        if self._closed:
            raise RuntimeError("the environment is closed")
        # The core takes any real array-like of shape (num_envs, dim), rejects other shapes,
        # complex, NaN or infinite values (InvalidArgument, nothing changes) and clips.
        out = self._batch.step(actions)
        infos = self._infos(out, REWARD_TERMS + INFO_KEYS)
        if self._autoreset == AutoresetMode.SAME_STEP:
            ended = out["terminated"] | out["truncated"]
            if ended.any():
                final = np.empty(self.num_envs, dtype=object)
                for i in range(self.num_envs):
                    final[i] = out["final_obs"][i].copy() if ended[i] else None
                infos["final_obs"] = final
                infos["_final_obs"] = ended.copy()
        return out["obs"], out["rewards"], out["terminated"], out["truncated"], infos

    def push(self, index: int, impulse) -> None:
        """Pushes environment ``index`` with a linear impulse (3,) in N·s, world frame."""
        if self._closed:
            raise RuntimeError("the environment is closed")
        index = _int("index", index, 0, self.num_envs - 1)
        self._batch.push(index, np.asarray(impulse, dtype=np.float64))

    def set_terrain_difficulty(self, index: int, difficulty: float) -> None:
        """Sets environment ``index``'s terrain difficulty, in [0, 1], from its next reset on
        (a curriculum: an environment whose policy succeeds moves up)."""
        if self._closed:
            raise RuntimeError("the environment is closed")
        index = _int("index", index, 0, self.num_envs - 1)
        self._batch.set_terrain_difficulty(index, _real("terrain_difficulty", difficulty))

    def terrain_difficulties(self) -> list[float]:
        """Each environment's terrain difficulty (what its next reset uses)."""
        return self._batch.terrain_difficulties()

    def close_extras(self, **kwargs):
        self._closed = True


class JointCrawlVectorEnv(CrawlVectorEnv):
    """The batched :class:`JointCrawlEnv`: ``make_vec("littledog/JointCrawl-v0", num_envs=N)``."""

    _single = JointCrawlEnv
