"""The suite as ``dm_env`` environments, for dm_control and Acme users.

    from asmp_envs.dm import load
    env = load("ASMP-Go1-Active-v0", seed=0, command=(1.0, 0.0, 0.0))
    timestep = env.reset()
    while not timestep.last():
        timestep = env.step(policy(timestep.observation))
    env.info["terrain_friction"]   # the privileged terrain parameters of the last step

Any registered id and its kwargs. ``dm_env`` has no info dict: the Gymnasium env's last ``info``
(privileged terrain parameters, reward terms, estimates) is ``env.info``. A fall ends the episode
with discount 0 (``dm_env.termination``); the time limit, the world's edge and a diverged
simulation end it with discount 1 (``dm_env.truncation``), as Gymnasium's truncation means.
After a last step, ``step`` starts a new episode, as the ``dm_env`` interface requires.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from asmp_envs.extras import require

dm_env: Any = require("dm_env", "dm", "the dm_env interface (it comes with dm-control)")
specs = dm_env.specs


class Go1DmEnv(dm_env.Environment):
    """A registered Gymnasium id behind the ``dm_env.Environment`` interface."""

    def __init__(self, env_id: str = "ASMP-Go1-Active-v0", seed: int | None = None, **kwargs: Any) -> None:
        self._env = gym.make(env_id, **kwargs)
        self.env_id = env_id
        self._seed = seed
        self._needs_reset = True
        self._closed = False
        self.info: dict[str, Any] = {}
        space = self._env.observation_space
        self._obs_spec = specs.Array(space.shape, np.float64, name="observation")
        act = self._env.action_space
        assert isinstance(act, gym.spaces.Box)
        self._action_spec = specs.BoundedArray(act.shape, np.float32, act.low, act.high, name="action")

    def reset(self) -> Any:  # a dm_env.TimeStep
        obs, self.info = self._env.reset(seed=self._seed)
        self._seed = None  # seed once; later episodes follow from the env's generator
        self._needs_reset = False
        return dm_env.restart(np.asarray(obs, dtype=np.float64))

    def step(self, action) -> Any:  # a dm_env.TimeStep
        if self._needs_reset:
            return self.reset()
        action = np.asarray(action, dtype=np.float32)
        if action.shape != self._action_spec.shape:
            raise ValueError(f"action must have shape {self._action_spec.shape}, got {action.shape}")
        obs, reward, terminated, truncated, self.info = self._env.step(action)
        obs = np.asarray(obs, dtype=np.float64)
        reward = float(reward)
        if terminated:
            self._needs_reset = True
            return dm_env.termination(reward, obs)
        if truncated:
            self._needs_reset = True
            return dm_env.truncation(reward, obs)
        return dm_env.transition(reward, obs)

    def observation_spec(self):
        return self._obs_spec

    def action_spec(self):
        return self._action_spec

    def reward_spec(self):
        return specs.Array((), np.float64, name="reward")

    def discount_spec(self):
        return specs.BoundedArray((), np.float64, 0.0, 1.0, name="discount")

    def close(self) -> None:
        if not self._closed:
            self._env.close()
            self._closed = True


def load(env_id: str = "ASMP-Go1-Active-v0", seed: int | None = None, **kwargs: Any) -> Go1DmEnv:
    """Like ``dm_control.suite.load``: a ready ``dm_env.Environment`` for one of the ids."""
    return Go1DmEnv(env_id, seed=seed, **kwargs)
