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
    register_base_envs()
    register_asmp_envs()


def _register(env_id: str, kwargs: dict, entry_point: str, vector_entry_point: str) -> None:
    if env_id not in gym.registry:
        gym.register(id=env_id, entry_point=entry_point, vector_entry_point=vector_entry_point,
                     max_episode_steps=MAX_EPISODE_STEPS, kwargs=dict(kwargs))  # fmt: skip


def register_base_envs() -> None:
    for env_id, kwargs in BASE_TASKS.items():
        _register(
            env_id,
            kwargs,
            entry_point="asmp_envs.envs.go1_env:Go1Env",
            vector_entry_point="asmp_envs.envs.vector:make_go1_vec_env",
        )


# The paper's variants, all on Go1Terrain-v0 so that their estimates compare (Figure 6 ablation).
ASMP_VARIANTS: dict[str, dict] = {
    "ASMP-Go1-NoSE-v0": {"variant": "nose", "targets": ["friction", "roughness"]},
    "ASMP-Go1-Passive-v0": {"variant": "passive", "targets": ["friction", "roughness"]},
    "ASMP-Go1-Active-v0": {"variant": "active", "targets": ["friction"]},
    "ASMP-Go1-ActiveRoughness-v0": {"variant": "active", "targets": ["roughness"]},
    "ASMP-Go1-ActiveJoint-v0": {"variant": "active", "targets": ["friction", "roughness"]},
}


def register_asmp_envs() -> None:
    for env_id, kwargs in ASMP_VARIANTS.items():
        _register(
            env_id,
            {**BASE_TASKS["Go1Terrain-v0"], **kwargs},
            entry_point="asmp_envs.estimation.wrappers:make_asmp_env",
            vector_entry_point="asmp_envs.estimation.wrappers:make_asmp_vec_env",
        )
