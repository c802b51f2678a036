"""Registers the littledog environments with Gymnasium (idempotent)."""

import gymnasium as gym

from littledog.envs import MAX_EPISODE_STEPS

ENV_IDS = ("littledog/Crawl-v0", "littledog/JointCrawl-v0")


def register_envs() -> None:
    """Registers ``littledog/Crawl-v0`` and ``littledog/JointCrawl-v0`` once."""
    specs = {
        "littledog/Crawl-v0": ("CrawlEnv", "CrawlVectorEnv"),
        "littledog/JointCrawl-v0": ("JointCrawlEnv", "JointCrawlVectorEnv"),
    }
    for env_id, (single, vector) in specs.items():
        if env_id in gym.registry:
            continue
        gym.register(
            id=env_id,
            entry_point=f"littledog.envs:{single}",
            vector_entry_point=f"littledog.envs:{vector}",
            max_episode_steps=MAX_EPISODE_STEPS,
        )
