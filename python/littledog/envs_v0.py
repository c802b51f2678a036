"""Version 0 of the environments: ``littledog/Crawl-v0`` and ``littledog/JointCrawl-v0``,
whose arguments are 48 flat keywords.

Kept registered, as Gymnasium keeps older versions, so that runs and scripts written for v0
go on working and replay bit for bit; new work should use version 1 (:mod:`littledog.envs`).
Each keyword sets one option of version 1's groups, the one at
:data:`littledog.config.CORE_KEYWORDS`\\ ``[keyword]`` (``swing_stride`` is
``gait.swing.stride``), and :func:`core_arguments` converts; an option given without the one
its group needs (``swing_widening`` without ``swing_stride``) is refused, as it was, and one
left at its default changes nothing. Errors name the keyword. ``docs/versions.md`` has v0's
history.
"""

from __future__ import annotations

from typing import Any

from littledog import config, envs

_PATH = config.CORE_KEYWORDS
_KEYWORD = {path: key for key, path in _PATH.items()}


def _default(key: str) -> Any:
    """Version 0's default of ``key``: the core's, or for a field of an optional group its
    default in the group (its required field: None, the search's speed 0)."""
    path = _PATH[key]
    group, _, name = path.rpartition(".")
    if group in config.OPTIONAL_GROUPS:
        if name == config.OPTIONAL_GROUPS[group]:
            return 0.0 if group == "gait.search" else None
        return config._G[group][name]
    if key == "domain_randomization":
        return False
    return config._default(path)


#: Every keyword of version 0, with its default.
ENV_DEFAULTS: dict[str, Any] = {key: _default(key) for key in _PATH}


def _renamed(err: config.InvalidArgument) -> config.InvalidArgument:
    """A core error on a path, named by the keyword that set it."""
    path = getattr(err, "argument", None)
    key = _KEYWORD.get(path)
    if key is None or key == path:
        return err
    return envs._invalid(key, f"invalid {key}: {str(err).split(': ', 1)[-1]}")


def core_arguments(mode: str, flat: dict[str, Any]) -> dict[str, Any]:
    """The core's (version 1) keywords for version 0's ``flat`` ones."""
    out: dict[str, Any] = {"mode": mode}
    for key, value in flat.items():
        if key not in _PATH:
            raise envs._invalid(
                key, f"invalid {key}: unknown argument; the arguments are {['mode', *_PATH]}"
            )
        *parents, name = _PATH[key].split(".")
        node = out
        for p in parents:
            node = node.setdefault(p, {})
        node[name] = value
    for group, needed in config.OPTIONAL_GROUPS.items():
        *parents, name = group.split(".")
        parent = out
        for p in parents:
            parent = parent.get(p, {})
        given = parent.get(name)
        if given is None:
            continue
        value = given.get(needed)
        off = value is None or (group == "gait.search" and config._is_real(value) and value == 0)
        if off:
            defaults = config._G[group]
            changed = [k for k, v in given.items() if k != needed and v != defaults[k]]
            if changed:
                key, need = _KEYWORD[f"{group}.{changed[0]}"], _KEYWORD[f"{group}.{needed}"]
                what = "> 0" if group == "gait.search" else ""
                raise envs._invalid(key, f"invalid {key}: needs {need}{' ' + what if what else ''}")
            parent[name] = None
    return out


class CrawlEnv(envs.CrawlEnv):
    """``littledog/Crawl-v0``: :class:`littledog.envs.CrawlEnv` with the flat keywords of
    :data:`ENV_DEFAULTS` and ``render_mode``. An unknown keyword, a wrong type or a value out
    of range raises ``littledog.InvalidArgument`` naming the keyword."""

    def __init__(self, render_mode: str | None = None, **kwargs: Any):
        self._setup(self._core_kwargs(kwargs), render_mode, _renamed)

    @classmethod
    def _core_kwargs(cls, args: dict[str, Any]) -> dict[str, Any]:
        """The core's keywords: ``mode`` says which action; a controller of None is left to
        the core's default (and any controller given with joint actions goes to the core,
        which refuses it)."""
        args = dict(args)
        if args.get("controller", 1) is None:
            args.pop("controller")
        return core_arguments(cls._mode, args)


class JointCrawlEnv(CrawlEnv):
    """``littledog/JointCrawl-v0``: :class:`littledog.envs.JointCrawlEnv` with the flat
    keywords (no ``controller``)."""

    _mode = "joint"


class CrawlVectorEnv(envs.CrawlVectorEnv):
    """``make_vec("littledog/Crawl-v0")``: :class:`littledog.envs.CrawlVectorEnv` with the
    flat keywords (``render_mode``, ``width`` and ``height`` are ignored)."""

    _single = CrawlEnv

    def __init__(
        self,
        num_envs: int = 1,
        max_episode_steps: int | None = envs.MAX_EPISODE_STEPS,
        autoreset_mode: Any = envs.AutoresetMode.NEXT_STEP,
        threads: int | None = None,
        **kwargs: Any,
    ):
        if kwargs.get("render_mode") is not None:
            raise envs._invalid(
                "render_mode", "render_mode: the vector environment does not render"
            )
        for ignored in ("render_mode", "width", "height"):
            kwargs.pop(ignored, None)
        core = self._single._core_kwargs(kwargs)
        self._setup(num_envs, max_episode_steps, autoreset_mode, threads, core, _renamed)


class JointCrawlVectorEnv(CrawlVectorEnv):
    """``make_vec("littledog/JointCrawl-v0")``: the batched v0 :class:`JointCrawlEnv`."""

    _single = JointCrawlEnv
