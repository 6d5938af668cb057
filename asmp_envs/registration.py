"""Registered ids and their default kwargs (all JSON-serialisable)."""

from __future__ import annotations

import gymnasium as gym

MAX_EPISODE_STEPS = 1000  # 20 s at 50 Hz; the task truncates there too
ROUGHNESS_LEVELS = [0.01, 0.02, 0.03, 0.04]  # m, peak-to-peak; plus flat tiles

BASE_TASKS: dict[str, dict] = {
    # Flat world; every tile's μ ~ U(0.25, 3.0) per robot and episode.
    "Go1Friction-v0": {"roughness_levels": None},
    # μ = 1 everywhere; tiles flat or rough up to 4 cm.
    "Go1Roughness-v0": {"roughness_levels": ROUGHNESS_LEVELS, "friction_range": [1.0, 1.0]},
    # Both vary: the base of the ASMP variants.
    "Go1Terrain-v0": {"roughness_levels": ROUGHNESS_LEVELS},
}


def register_envs() -> None:
    for env_id, kwargs in BASE_TASKS.items():
        if env_id in gym.registry:
            continue
        gym.register(
            id=env_id,
            entry_point="asmp_envs.envs.go1_env:Go1Env",
            vector_entry_point="asmp_envs.envs.vector:Go1VectorEnv",
            max_episode_steps=MAX_EPISODE_STEPS,
            kwargs=dict(kwargs),
        )
