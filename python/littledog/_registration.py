"""Registers the littledog environments with Gymnasium (idempotent): what people run, by name.

``ROUGH`` is the rough-terrain variants' configuration: the rocks at difficulty 0.4 (4.3 cm,
the terrain goal's height), perception, and the reward the rough-terrain policies train on (a
4× alive bonus and twice the stability weight keep a crawl over rocks the best return; the
forward reward capped at 10 cm/s). The task-action variant adds the long crawl
(:data:`littledog.gaits.LONG`) as its reference gait; the joint-action twin has none (the
reference gait acts on task actions).

``CRAWL`` is the learned flat crawl's reward (issue 40): the forward reward capped at 20 cm/s,
twice the stability weight, and costs that make a crawl of a fast gait (slip at the contacts,
a swing foot on the ground, a swing foot below 3 cm, a stance foot in the air, and a contact
made or broken: a crawl makes about 6 a second, a skitter 90), with the servos' gains drawn per
episode within ±25 % (the crawl must stand ±20 %; its reference gait alone falls in most
episodes at 0.8 times the gains).
``littledog/CrawlBrisk-v1`` adds it to the flat ground with :data:`littledog.gaits.BRISK` as the
reference gait; ``littledog/JointCrawlBrisk-v1`` is its joint-action twin (the same reward and
the same gait schedule, without the reference, which acts on task actions), the baseline of
the comparison on crawls.
"""

import gymnasium as gym

from littledog.envs import MAX_EPISODE_STEPS

ROUGH = {
    "terrain": {"kind": "rough", "difficulty": 0.4},
    "perception": True,
    "reward": {"forward_speed_cap": 0.1, "stability_reward_weight": 10.0, "healthy_reward": 2.0},
}

CRAWL = {
    "reward": {
        "forward_speed_cap": 0.2,
        "stability_reward_weight": 10.0,
        "slip_cost_weight": 10.0,
        "swing_contact_cost_weight": 1.0,
        "clearance_cost_weight": 30.0,
        "stance_off_cost_weight": 2.0,
        "contact_change_cost_weight": 1.0,
    },
    # Servo gains drawn per episode within ±25 % (project choice: a margin over the ±20 % the
    # crawl must stand, issue 40); every other randomisation off.
    "domain_randomization": {
        "friction": None,
        "body_mass_scale": None,
        "body_com_offset": 0.0,
        "servo_gain_scale": (0.75, 1.25),
        "action_latency": False,
        "observation_noise": 0.0,
        "push_impulse": 0.0,
    },
}

#: id -> (module, single class, vector class, registered arguments)
SPECS = {
    "littledog/Crawl-v1": ("envs", "CrawlEnv", "CrawlVectorEnv", {}),
    "littledog/CrawlRough-v1": ("envs", "CrawlEnv", "CrawlVectorEnv", {**ROUGH, "gait": "long"}),
    "littledog/JointCrawl-v1": ("envs", "JointCrawlEnv", "JointCrawlVectorEnv", {}),
    "littledog/JointCrawlRough-v1": ("envs", "JointCrawlEnv", "JointCrawlVectorEnv", ROUGH),
    "littledog/CrawlBrisk-v1": ("envs", "CrawlEnv", "CrawlVectorEnv", {**CRAWL, "gait": "brisk"}),
    "littledog/JointCrawlBrisk-v1": ("envs", "JointCrawlEnv", "JointCrawlVectorEnv", CRAWL),
    "littledog/Crawl-v0": ("envs_v0", "CrawlEnv", "CrawlVectorEnv", {}),
    "littledog/JointCrawl-v0": ("envs_v0", "JointCrawlEnv", "JointCrawlVectorEnv", {}),
}
ENV_IDS = tuple(SPECS)


def register_envs() -> None:
    """Registers every id of :data:`SPECS` once."""
    for env_id, (module, single, vector, kwargs) in SPECS.items():
        if env_id in gym.registry:
            continue
        gym.register(
            id=env_id,
            entry_point=f"littledog.{module}:{single}",
            vector_entry_point=f"littledog.{module}:{vector}",
            max_episode_steps=MAX_EPISODE_STEPS,
            kwargs=kwargs,
        )
