"""Version 0 of the environments: ``littledog/Crawl-v0`` and ``littledog/JointCrawl-v0``,
whose arguments are the core's flat keywords (48 of them).

Kept registered, as Gymnasium keeps older versions, so that runs and scripts written for v0
go on working and replay bit for bit; new work should use version 1 (:mod:`littledog.envs`),
whose grouped arguments set the same options: :data:`littledog.config.CORE_KEYWORDS` maps each
keyword here to its path there (``swing_stride`` is ``gait.swing.stride``). The same
configuration steps exactly alike in both versions; ``docs/versions.md`` has v0's history.
"""

from __future__ import annotations

from typing import Any

from littledog import envs

#: Every keyword of version 0, with the core's default.
ENV_DEFAULTS = dict(envs._D)


class CrawlEnv(envs.CrawlEnv):
    """``littledog/Crawl-v0``: :class:`littledog.envs.CrawlEnv` with the flat keywords of
    :data:`ENV_DEFAULTS` (each the v1 option at ``littledog.config.CORE_KEYWORDS[keyword]``)
    and ``render_mode``. An unknown keyword, a wrong type or a value out of range raises
    ``littledog.InvalidArgument`` naming the keyword."""

    def __init__(self, render_mode: str | None = None, **kwargs: Any):
        self._setup(self._core_kwargs(kwargs), render_mode)

    @classmethod
    def _core_kwargs(cls, args: dict[str, Any]) -> dict[str, Any]:
        """The core's keywords: ``mode`` says which action; a controller of None is left to
        the core's default (and any controller given with joint actions goes to the core,
        which refuses it)."""
        args = dict(args)
        controller = args.pop("controller", None)
        given = {} if controller is None else {"controller": controller}
        return {"mode": cls._mode, **args, **given}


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
        self._setup(num_envs, max_episode_steps, autoreset_mode, threads, core)


class JointCrawlVectorEnv(CrawlVectorEnv):
    """``make_vec("littledog/JointCrawl-v0")``: the batched v0 :class:`JointCrawlEnv`."""

    _single = JointCrawlEnv
