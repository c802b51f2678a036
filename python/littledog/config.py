"""The crawl environments' configuration as typed, immutable groups.

An environment takes one value per group (``physics=``, ``reward=``, ``gait=``, ``terrain=``,
``domain_randomization=``, ``action_scale=``), each a frozen dataclass of this module, a
mapping of its fields (``{"difficulty": 0.6}``, what YAML gives) or, for ``gait``, the name of
a preset (:mod:`littledog.gaits`). An option that only means something with another lives in
that other's group: the reference swing's widening is ``gait.swing.widening`` and exists only
where ``gait.swing`` (a :class:`ReferenceSwing`, with its stride) does.

Every group checks its fields' names and types when it is made, and raises
:class:`littledog.InvalidArgument` naming the full path (``gait.swing.stride``); the ranges are
the Rust core's (``EnvOptions::validate``), checked when an environment is made, with the same
paths. The groups have the Rust options' field names (``GaitOptions``, ``LiftGate``,
``ReferenceSwing``, ...): :func:`core_kwargs` hands each over as the dict of its fields, which
the binding parses by name, the one conversion between them; every default here is the core's
(``littledog._core.ENV_DEFAULTS`` and ``GROUP_DEFAULTS``).

``replace`` returns a copy with fields changed; a mapping given for a group field changes
that group's fields (``gaits.LONG.replace(swing={"stride": 0.14})``), None turns an optional
group off. ``to_dict`` gives the plain nested dict (lists for tuples) that YAML stores.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from typing import Any, ClassVar

import numpy as np

from littledog import _core

InvalidArgument = _core.InvalidArgument
#: The core's defaults of its keywords, groups as dicts (the one source of every default below),
#: and those of the optional sub-groups' fields.
_D = _core.ENV_DEFAULTS
_G = _core.GROUP_DEFAULTS
#: The full set of domain randomisation.
_R = _core.RANDOMIZATION_DEFAULTS


def _default(path: str) -> Any:
    """The core's default of the option at ``path``."""
    group, _, name = path.rpartition(".")
    if group in _G:
        return _G[group][name]
    value = _D
    for part in path.split("."):
        value = value[part]
    return value


def invalid(path: str, message: str) -> InvalidArgument:
    """An InvalidArgument for ``path`` (its ``argument``), the message naming it."""
    err = InvalidArgument(f"invalid {path}: {message}")
    err.argument = path
    return err


# --- field kinds: each checks a value and returns it normalised (floats, tuples) ----------


class _Kind:
    optional = False

    def check(self, value: Any, path: str) -> Any:
        if value is None and self.optional:
            return None
        return self._check(value, path)

    def _check(self, value: Any, path: str) -> Any:  # pragma: no cover - abstract
        raise NotImplementedError

    def describe(self) -> str:
        return self._describe() + (" or None" if self.optional else "")


def _is_real(value: Any) -> bool:
    return not isinstance(value, bool | np.bool_) and isinstance(
        value, int | float | np.integer | np.floating
    )


class _Real(_Kind):
    def __init__(self, optional: bool = False):
        self.optional = optional

    def _check(self, value, path):
        if not _is_real(value):
            raise invalid(path, f"must be a real number{' or None' * self.optional}, got {value!r}")
        return float(value)

    def _describe(self):
        return "float"


class _Int(_Kind):
    def _check(self, value, path):
        if isinstance(value, bool | np.bool_) or not isinstance(value, int | np.integer):
            raise invalid(path, f"must be an int, got {value!r}")
        return int(value)

    def _describe(self):
        return "int"


class _Flag(_Kind):
    def _check(self, value, path):
        if not isinstance(value, bool | np.bool_):
            raise invalid(path, f"must be a bool, got {value!r}")
        return bool(value)

    def _describe(self):
        return "bool"


class _Choice(_Kind):
    def __init__(self, choices: tuple[str, ...]):
        self.choices = tuple(choices)

    def _check(self, value, path):
        if value not in self.choices:
            raise invalid(path, f"must be one of {list(self.choices)}, got {value!r}")
        return str(value)

    def _describe(self):
        return " or ".join(f'"{c}"' for c in self.choices)


class _Reals(_Kind):
    """``n`` real numbers (a list, tuple or array), kept as a tuple of floats."""

    def __init__(self, n: int, what: str, optional: bool = False):
        self.n, self.what, self.optional = n, what, optional

    def _check(self, value, path):
        wrong = invalid(path, f"must be {self.what}{' or None' * self.optional}, got {value!r}")
        if isinstance(value, str | bytes | Mapping):
            raise wrong
        try:
            items = list(value)
        except TypeError:
            raise wrong from None
        if len(items) != self.n or not all(_is_real(x) for x in items):
            raise wrong
        return tuple(float(x) for x in items)

    def _describe(self):
        return f"({', '.join(['float'] * self.n)})"


class _Sub(_Kind):
    """A nested group: an instance of ``cls`` or a mapping of its fields."""

    def __init__(self, cls: type, optional: bool = False):
        self.cls, self.optional = cls, optional

    def _check(self, value, path):
        return self.cls.build(value, path)

    def _describe(self):
        return self.cls.__name__


def _field(kind: _Kind, doc: str, default: Any = dataclasses.MISSING, factory=None) -> Any:
    """A dataclass field with its kind and one line of documentation."""
    meta = {"kind": kind, "doc": doc}
    if factory is not None:
        return field(default_factory=factory, metadata=meta)
    if default is dataclasses.MISSING:
        return field(metadata=meta)
    return field(default=default, metadata=meta)


class Group:
    """What every configuration group shares: checks, ``replace``, ``to_dict``, ``build``.

    ``PATH`` is where the group sits in an environment's arguments (``"gait.swing"``), so
    that its errors name the full path whichever way it was made.
    """

    PATH: ClassVar[str] = ""

    def __post_init__(self):
        for f in fields(self):
            value = f.metadata["kind"].check(getattr(self, f.name), f"{self.PATH}.{f.name}")
            object.__setattr__(self, f.name, value)

    @classmethod
    def build(cls, value: Any, path: str | None = None):
        """``value`` as an instance: an instance as it is, a mapping of fields made into one."""
        path = path or cls.PATH
        if isinstance(value, cls):
            return value
        if isinstance(value, Mapping):
            return cls._from_mapping(value)
        raise invalid(path, f"must be a {cls.__name__} or a mapping of its fields, got {value!r}")

    @classmethod
    def _from_mapping(cls, mapping: Mapping[str, Any]):
        names = [f.name for f in fields(cls)]
        for key in mapping:
            if key not in names:
                raise invalid(f"{cls.PATH}.{key}", f"unknown option; {cls.PATH} has {names}")
        missing = [
            f.name
            for f in fields(cls)
            if f.default is dataclasses.MISSING
            and f.default_factory is dataclasses.MISSING
            and f.name not in mapping
        ]
        if missing:
            raise invalid(f"{cls.PATH}.{missing[0]}", "is required")
        return cls(**dict(mapping))

    def replace(self, **changes: Any):
        """A copy with ``changes``; a mapping for a group field changes that group's fields
        (from its defaults where the group is off), None turns an optional group off."""
        kinds = {f.name: f.metadata["kind"] for f in fields(self)}
        out = {}
        for key, value in changes.items():
            if key not in kinds:
                raise invalid(
                    f"{self.PATH}.{key}", f"unknown option; {self.PATH} has {list(kinds)}"
                )
            kind, current = kinds[key], getattr(self, key)
            if isinstance(kind, _Sub) and isinstance(value, Mapping):
                value = (
                    current.replace(**value)
                    if current is not None
                    else kind.cls._from_mapping(value)
                )
            out[key] = value
        return dataclasses.replace(self, **out)

    def to_dict(self) -> dict[str, Any]:
        """The group as plain nested dicts, lists and numbers (YAML's and JSON's types)."""

        def plain(v):
            if isinstance(v, Group):
                return v.to_dict()
            if isinstance(v, tuple):
                return list(v)
            return v

        return {f.name: plain(getattr(self, f.name)) for f in fields(self)}


# --- the groups ------------------------------------------------------------------------------


@dataclass(frozen=True)
class Physics(Group):
    """The simulation: rates, rapier's solver and the ground's friction."""

    PATH: ClassVar[str] = "physics"
    control_hz: float = _field(
        _Real(),
        "control rate, Hz (LittleDog's host ran about 100 Hz)",
        _default("physics.control_hz"),
    )
    physics_dt: float = _field(
        _Real(),
        "physics step, s (1/control_hz must be a multiple)",
        _default("physics.physics_dt"),
    )
    solver_iterations: int = _field(
        _Int(),
        "rapier substeps per physics step",
        _default("physics.solver_iterations"),
    )
    pgs_iterations: int = _field(
        _Int(),
        "PGS sweeps over the constraints in each substep",
        _default("physics.pgs_iterations"),
    )
    mass_matrix: str = _field(
        _Choice(("step", "substep")),
        "multibody mass matrix rebuilt per physics step or substep",
        _default("physics.mass_matrix"),
    )
    friction: float = _field(
        _Real(),
        "foot-ground friction coefficient",
        _default("physics.friction"),
    )


@dataclass(frozen=True)
class Reward(Group):
    """The reward's weights: ``reward`` is the sum of the terms ``info`` reports."""

    PATH: ClassVar[str] = "reward"
    forward_reward_weight: float = _field(
        _Real(),
        "per m/s of COM velocity along world +x",
        _default("reward.forward_reward_weight"),
    )
    forward_speed_cap: float = _field(
        _Real(),
        "largest rewarded forward speed, m/s (> 0)",
        _default("reward.forward_speed_cap"),
    )
    healthy_reward: float = _field(
        _Real(),
        "per step that does not terminate",
        _default("reward.healthy_reward"),
    )
    ctrl_cost_weight: float = _field(
        _Real(),
        "per mean squared action",
        _default("reward.ctrl_cost_weight"),
    )
    tilt_cost_weight: float = _field(
        _Real(),
        "per rad² of body tilt",
        _default("reward.tilt_cost_weight"),
    )
    stability_reward_weight: float = _field(
        _Real(),
        "per m of static stability margin (clipped to ±5 cm)",
        _default("reward.stability_reward_weight"),
    )
    slip_cost_weight: float = _field(
        _Real(),
        "per m/s of foot slip on the ground",
        _default("reward.slip_cost_weight"),
    )
    swing_contact_cost_weight: float = _field(
        _Real(),
        "per step of a swing foot on the ground",
        _default("reward.swing_contact_cost_weight"),
    )
    action_rate_cost_weight: float = _field(
        _Real(),
        "per mean squared change of the action from the step before",
        _default("reward.action_rate_cost_weight"),
    )
    clearance_cost_weight: float = _field(
        _Real(),
        "per m of swing clearance below clearance_target, per swing step",
        _default("reward.clearance_cost_weight"),
    )
    clearance_target: float = _field(
        _Real(),
        "the swing clearance the clearance cost asks for, m (0 to 0.2)",
        _default("reward.clearance_target"),
    )
    stance_off_cost_weight: float = _field(
        _Real(),
        "per step and stance foot without ground contact",
        _default("reward.stance_off_cost_weight"),
    )
    contact_change_cost_weight: float = _field(
        _Real(),
        "per foot that touches down or lifts off in a step",
        _default("reward.contact_change_cost_weight"),
    )


@dataclass(frozen=True)
class Terrain(Group):
    """The ground: flat, or a board generated from each episode's seed."""

    PATH: ClassVar[str] = "terrain"
    kind: str = _field(
        _Choice(tuple(_core.TERRAINS)),
        "flat, or a board: rough, steps, slope, barrier, course (all four)",
        _default("terrain.kind"),
    )
    difficulty: float = _field(
        _Real(),
        "obstacle height / 10.7 cm, in [0, 1] (0.4: 4.3 cm)",
        _default("terrain.difficulty"),
    )


@dataclass(frozen=True)
class Randomization(Group):
    """Domain randomisation; each field's default is the full set's, None or 0 turns a part
    off. ``domain_randomization=True`` is ``Randomization()``."""

    PATH: ClassVar[str] = "domain_randomization"
    friction: tuple[float, float] | None = _field(
        _Reals(2, "a (lo, hi) pair", optional=True),
        "ground friction, uniform per episode",
        _R["friction"],
    )
    body_mass_scale: tuple[float, float] | None = _field(
        _Reals(2, "a (lo, hi) pair", optional=True),
        "factor on the body's mass and inertia",
        _R["body_mass_scale"],
    )
    body_com_offset: float = _field(
        _Real(), "largest body COM offset in x and y, m", _R["body_com_offset"]
    )
    servo_gain_scale: tuple[float, float] | None = _field(
        _Reals(2, "a (lo, hi) pair", optional=True),
        "factor on the servos' kp and kd",
        _R["servo_gain_scale"],
    )
    action_latency: bool = _field(
        _Flag(), "the action acts one control step late", _R["action_latency"]
    )
    observation_noise: float = _field(
        _Real(), "factor on the observation noise's scales", _R["observation_noise"]
    )
    push_impulse: float = _field(_Real(), "largest horizontal push, N·s", _R["push_impulse"])
    push_interval: tuple[float, float] = _field(
        _Reals(2, "a (lo, hi) pair"), "time between pushes, s", _R["push_interval"]
    )


@dataclass(frozen=True)
class ActionScale(Group):
    """The task action's scales: the velocity each of actions 0-5 commands at ±1."""

    PATH: ClassVar[str] = "action_scale"
    com_velocity: tuple[float, float, float] = _field(
        _Reals(3, "three real numbers"),
        "COM velocity (forward, left, up) at ±1, m/s",
        _default("action_scale.com_velocity"),
    )
    swing_velocity: tuple[float, float, float] = _field(
        _Reals(3, "three real numbers"),
        "swing-foot velocity (forward, left, up) at ±1, m/s",
        _default("action_scale.swing_velocity"),
    )


@dataclass(frozen=True)
class LiftGate(Group):
    """The lift-off gate: a four-foot phase lasts until the COM is ``margin`` inside the
    coming three-foot triangle (its static stability margin), at most ``wait_s`` beyond
    ``gait.shift_s``; with ``wait_s=None`` without limit, and also until that triangle's
    three feet are on the ground (a statically stable crawl)."""

    PATH: ClassVar[str] = "gait.gate"
    margin: float = _field(_Real(), "COM margin in the coming triangle a lift-off waits for, m")
    wait_s: float | None = _field(
        _Real(optional=True),
        "longest wait, s (None: no limit)",
        _default("gait.gate.wait_s"),
    )


@dataclass(frozen=True)
class ComGuard(Group):
    """The COM guard (the paper's stability potential with a flat region): the COM command
    may bring the COM no nearer than ``margin`` to an edge of the support polygon."""

    PATH: ClassVar[str] = "gait.guard"
    margin: float = _field(_Real(), "least distance of the COM from the support's edges, m")
    next_triangle: bool = _field(
        _Flag(),
        "in four-foot phases guard the coming triangle",
        _default("gait.guard.next_triangle"),
    )


@dataclass(frozen=True)
class TouchdownSearch(Group):
    """A swing whose foot is still in the air at its 0.8 s timeout goes on for up to 0.4 s,
    the foot lowered straight down at ``speed``; with ``stance_placing`` every stance foot
    without a contact is also moved back down (at most at ``speed``)."""

    PATH: ClassVar[str] = "gait.search"
    speed: float = _field(_Real(), "touch-down search speed, m/s (> 0)")
    stance_placing: bool = _field(
        _Flag(),
        "stance feet without a contact moved back down",
        _default("gait.search.stance_placing"),
    )


@dataclass(frozen=True)
class ReferenceSwing(Group):
    """A reference swing the swing actions add to (a residual policy): after the lift-off
    the foot heads for its nominal foothold advanced by ``stride``/2 along the heading."""

    PATH: ClassVar[str] = "gait.swing"
    stride: float = _field(_Real(), "stride of the reference swing, m")
    foothold_search: float | None = _field(
        _Real(optional=True),
        "radius in which the foothold seeks level ground, m",
        _default("gait.swing.foothold_search"),
    )
    widening: float | None = _field(
        _Real(optional=True),
        "targets this much wider on each side, m",
        _default("gait.swing.widening"),
    )
    lengthening: float | None = _field(
        _Real(optional=True),
        "front targets this much ahead, hind ones behind, m",
        _default("gait.swing.lengthening"),
    )
    duration: float | None = _field(
        _Real(optional=True),
        "a timed swing path of this duration, s",
        _default("gait.swing.duration"),
    )


@dataclass(frozen=True)
class ComPush(Group):
    """A reference forward COM speed the forward COM action adds to, under the guard."""

    PATH: ClassVar[str] = "gait.com.push"
    speed: float = _field(_Real(), "forward COM speed with zero actions, m/s")
    waits: bool = _field(
        _Flag(),
        "the push pauses while the lift-off gate waits",
        _default("gait.com.push.waits"),
    )
    lead: float | None = _field(
        _Real(optional=True),
        "the push pauses while the COM leads the feet by more, m",
        _default("gait.com.push.lead"),
    )


@dataclass(frozen=True)
class ReferenceCom(Group):
    """The reference COM motion the COM actions add to."""

    PATH: ClassVar[str] = "gait.com"
    centering: bool = _field(
        _Flag(),
        "a COM shift towards the guarded support's centroid",
        _default("gait.com.centering"),
    )
    height: float | None = _field(
        _Real(optional=True),
        "a COM height above the stance feet, m (home pose: 0.130)",
        _default("gait.com.height"),
    )
    push: ComPush | None = _field(_Sub(ComPush, optional=True), "a steady forward push", None)


@dataclass(frozen=True)
class Gait(Group):
    """The crawl: its phases and the reference gait the actions add to (all off by default:
    the policy's actions alone). :mod:`littledog.gaits` has named presets."""

    PATH: ClassVar[str] = "gait"
    shift_s: float = _field(
        _Real(),
        "the least a four-foot phase lasts, s",
        _default("gait.shift_s"),
    )
    lift_height: float = _field(
        _Real(),
        "lift-off height in a swing's first 0.1 s, m (0: off)",
        _default("gait.lift_height"),
    )
    gate: LiftGate | None = _field(_Sub(LiftGate, optional=True), "the lift-off gate", None)
    guard: ComGuard | None = _field(_Sub(ComGuard, optional=True), "the COM guard", None)
    capture_point: bool = _field(
        _Flag(),
        "the gate and the guard measure the extrapolated COM",
        _default("gait.capture_point"),
    )
    search: TouchdownSearch | None = _field(
        _Sub(TouchdownSearch, optional=True), "the touch-down search", None
    )
    touchdown_force: float | None = _field(
        _Real(optional=True),
        "the load a swing foot must bear to touch down, N",
        _default("gait.touchdown_force"),
    )
    reach: tuple[float, float] | None = _field(
        _Reals(2, "a (forward, sideways) pair", optional=True),
        "half-sizes of the swing foot's box about its nominal foothold, m",
        _default("gait.reach"),
    )
    swing: ReferenceSwing | None = _field(
        _Sub(ReferenceSwing, optional=True), "the reference swing", None
    )
    com: ReferenceCom = _field(_Sub(ReferenceCom), "the reference COM motion", factory=ReferenceCom)
    load_compensation: bool = _field(
        _Flag(),
        "stance servo targets offset by their load deflection",
        _default("gait.load_compensation"),
    )

    @classmethod
    def build(cls, value: Any, path: str | None = None):
        """As :meth:`Group.build`, and a preset's name (:mod:`littledog.gaits`) as that preset."""
        if isinstance(value, str):
            from littledog import gaits

            return gaits.get(value)
        return super().build(value, path)


# --- the one conversion: groups -> the core's keywords ---------------------------------------


def core_kwargs(groups: Mapping[str, Any]) -> dict[str, Any]:
    """The core's keywords for an environment's checked arguments (``controller``, the groups
    as instances, ``perception``, ``reset_noise_scale``, ``width``, ``height``): each group as
    the dict of its fields, which the binding parses by the same names into the core's options
    (``rust/littledog-py/src/args.rs``); ``domain_randomization`` None is False."""
    out: dict[str, Any] = {}
    for key, value in groups.items():
        if isinstance(value, Group):
            value = value.to_dict()
        elif key == "domain_randomization" and value is None:
            value = False
        out[key] = value
    return out


#: Each version 0 keyword (the core's flat keywords before version 1) and the path of the
#: version 1 option it set: ``littledog.envs_v0`` converts with it, ``docs/arguments.md``
#: lists it.
#: The reward weights version 0 had (the later ones are version 1's only).
_V0_REWARD = (
    "forward_reward_weight",
    "forward_speed_cap",
    "healthy_reward",
    "ctrl_cost_weight",
    "tilt_cost_weight",
    "stability_reward_weight",
    "slip_cost_weight",
    "swing_contact_cost_weight",
    "action_rate_cost_weight",
)

CORE_KEYWORDS: dict[str, str] = {
    "controller": "controller",
    "control_hz": "physics.control_hz",
    "physics_dt": "physics.physics_dt",
    "solver_iterations": "physics.solver_iterations",
    "pgs_iterations": "physics.pgs_iterations",
    "mass_matrix": "physics.mass_matrix",
    "friction": "physics.friction",
    "reset_noise_scale": "reset_noise_scale",
    "terrain": "terrain.kind",
    "terrain_difficulty": "terrain.difficulty",
    "perception": "perception",
    **{name: f"reward.{name}" for name in _V0_REWARD},
    "shift_duration": "gait.shift_s",
    "swing_lift_height": "gait.lift_height",
    "swing_lift_margin": "gait.gate.margin",
    "swing_lift_wait": "gait.gate.wait_s",
    "com_guard_margin": "gait.guard.margin",
    "com_guard_next_triangle": "gait.guard.next_triangle",
    "capture_point": "gait.capture_point",
    "swing_touchdown_speed": "gait.search.speed",
    "stance_placing": "gait.search.stance_placing",
    "swing_touchdown_force": "gait.touchdown_force",
    "swing_reach": "gait.reach",
    "swing_stride": "gait.swing.stride",
    "foothold_search": "gait.swing.foothold_search",
    "swing_widening": "gait.swing.widening",
    "swing_lengthening": "gait.swing.lengthening",
    "swing_duration": "gait.swing.duration",
    "com_centering": "gait.com.centering",
    "com_height": "gait.com.height",
    "com_speed": "gait.com.push.speed",
    "com_speed_waits": "gait.com.push.waits",
    "com_speed_lead": "gait.com.push.lead",
    "load_compensation": "gait.load_compensation",
    "com_velocity_scale": "action_scale.com_velocity",
    "swing_velocity_scale": "action_scale.swing_velocity",
    "domain_randomization": "domain_randomization",
    "width": "width",
    "height": "height",
}
#: The optional groups and the field each needs (a group without it is off).
OPTIONAL_GROUPS: dict[str, str] = {
    "gait.gate": "margin",
    "gait.guard": "margin",
    "gait.search": "speed",
    "gait.swing": "stride",
    "gait.com.push": "speed",
}


def randomization(value: Any) -> Randomization | None:
    """``domain_randomization=``: False/None (off), True (the full set), a
    :class:`Randomization` or a mapping of its fields."""
    if value is None or value is False:
        return None
    if value is True:
        return Randomization()
    return Randomization.build(value)


def merge(base: Mapping[str, Any], overrides: Mapping[str, Any]) -> dict[str, Any]:
    """``base`` (environment arguments) with ``overrides``, whose keys may be dotted paths
    (``"gait.swing.stride"``): a mapping merges into the group it changes (a group given as an
    instance or a preset's name is expanded to its fields first), anything else replaces."""

    def expand(key: str, value: Any) -> Any:
        if isinstance(value, Group):
            return value.to_dict()
        if key == "gait" and isinstance(value, str):
            return Gait.build(value).to_dict()
        return value

    out = dict(base)
    for key, value in overrides.items():
        head, _, rest = key.partition(".")
        if rest:
            value = {rest: value}
        current = expand(head, out.get(head))
        if isinstance(value, Mapping) and isinstance(current, Mapping):
            nested = dict(current)
            for k, v in value.items():
                nested = merge(nested, {k: v})
            out[head] = nested
        else:
            # As given (a preset stays a name, a group instance an instance) until a field of
            # it is changed.
            out[head] = value
    return out


def describe(cls: type[Group] = Gait, prefix: str | None = None) -> list[tuple[str, str, str, str]]:
    """(path, type, default, meaning) of every field below ``cls``, nested groups expanded:
    the argument reference in ``docs/arguments.md`` is generated from it."""
    prefix = cls.PATH if prefix is None else prefix
    rows = []
    for f in fields(cls):
        kind = f.metadata["kind"]
        path = f"{prefix}.{f.name}"
        if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            default = "required"
        elif isinstance(kind, _Sub):
            default = "None" if f.default is None else f"{kind.cls.__name__}()"
        elif f.default is None:
            default = "None"
        else:
            default = repr(f.default)
        rows.append((path, kind.describe(), default, f.metadata["doc"]))
        if isinstance(kind, _Sub):
            rows.extend(describe(kind.cls, path))
    return rows


def _document_fields() -> None:
    """Appends to each group's docstring a table of its fields (path, type, default, meaning),
    so that ``help(littledog.config.Gait)`` lists what the group takes."""
    for cls in Group.__subclasses__():
        rows = [
            (p, k, d, m) for p, k, d, m in describe(cls) if p.count(".") == cls.PATH.count(".") + 1
        ]
        lines = [f"    {path}: {kind} = {default}. {doc}." for path, kind, default, doc in rows]
        cls.__doc__ = f"{cls.__doc__}\n\n    Fields:\n\n" + "\n".join(lines)


GROUPS: dict[str, type[Group]] = {
    "physics": Physics,
    "reward": Reward,
    "gait": Gait,
    "terrain": Terrain,
    "domain_randomization": Randomization,
    "action_scale": ActionScale,
}


def env_arguments(env_id: str, *overrides: Mapping[str, Any]) -> dict[str, Any]:
    """The full arguments of registered ``env_id`` with ``overrides`` merged in order
    (:func:`merge`: dotted keys change one field): what the training and evaluation scripts
    pass to ``gymnasium.make``, so that a run's ``config.yml`` stores only its changes."""
    import gymnasium as gym

    out = merge(gym.spec(env_id).kwargs, {})
    for o in overrides:
        out = merge(out, o or {})
    return out


_document_fields()
