"""N > 1 views of the batched task: a Gymnasium ``VectorEnv`` and an SB3 ``VecEnv``.

The batched task autoresets in the same step (the ended episode's last observation is in
``info['final_obs']`` / ``terminal_observation``): that is what SB3 needs. ``gym.make_vec`` takes
Gymnasium's ``autoreset_mode`` (``NEXT_STEP``, Gymnasium's default and ours, ``SAME_STEP`` or
``DISABLED``; see https://farama.org/Vector-Autoreset-Mode), and ``AutoresetModeAdapter`` turns the
same-step core into the other two, so that the physics, the rewards and the estimator have one
implementation whatever the mode.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv, VectorWrapper
from gymnasium.vector.utils import batch_space
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvWrapper

from asmp_envs.envs.go1_env import action_space, observation_space
from asmp_envs.envs.rendering import SceneRenderer
from asmp_envs.sim.scene import PHYSICS_DT
from asmp_envs.tasks.config import TaskConfig
from asmp_envs.tasks.locomotion import Go1TerrainTask


def _seeds(seed: int | Sequence[int] | None, n: int) -> list[int | None]:
    if seed is None:
        return [None] * n
    if isinstance(seed, (int, np.integer)):
        return [int(seed) + i for i in range(n)]
    seeds: list[int | None] = [None if s is None else int(s) for s in seed]
    if len(seeds) != n:
        raise ValueError(f"expected {n} seeds, got {len(seeds)}")
    return seeds


def seed_task(task: Go1TerrainTask, ids: np.ndarray, seeds: list[int | None]) -> None:
    """Give each robot the generator gymnasium would give a single env with that seed."""
    task.seed(ids, [seeding.np_random(s)[0] for s in seeds])


class Go1VectorEnv(VectorEnv):
    """N robots stepped together on ``mujoco.batch``, same-step autoreset (``gym.make_vec(id,
    num_envs=N, autoreset_mode=AutoresetMode.SAME_STEP)``; other modes: ``make_go1_vec_env``).

    Info values are (N, ...) arrays with the keys of ``Go1Env``'s info. When robots finish an
    episode, ``info['final_obs']`` (N, 47) holds their last observations, ``info['final_info']``
    the step's info, and ``info['_final_obs']`` the mask of robots that finished.
    """

    metadata = {
        "render_modes": ["rgb_array"],
        "render_fps": 50,
        "autoreset_mode": AutoresetMode.SAME_STEP,
    }

    def __init__(
        self,
        num_envs: int = 256,
        render_mode: str | None = None,
        max_episode_steps: int | None = None,
        **kwargs: Any,
    ) -> None:
        if max_episode_steps is not None:  # gym.make_vec passes the registered time limit
            kwargs.setdefault("episode_length_s", max_episode_steps * PHYSICS_DT * kwargs.get("substeps", 4))
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        self.config = TaskConfig.from_kwargs(**kwargs)
        self.task = Go1TerrainTask(num_envs, self.config)
        self.num_envs = num_envs
        self.single_observation_space = observation_space()
        self.single_action_space = action_space()
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.render_mode = render_mode
        self._renderer = SceneRenderer(self.task)
        self._np_random = None

    def reset(self, *, seed: int | list[int] | None = None, options: dict | None = None):
        options = dict(options or {})
        mask = options.pop("reset_mask", None)
        ids = np.arange(self.num_envs) if mask is None else np.flatnonzero(mask)
        if seed is not None or self._np_random is None:
            seed_task(self.task, ids, _seeds(seed, len(ids)) if seed is not None else [None] * len(ids))
            self._np_random, _ = seeding.np_random(seed if isinstance(seed, int) else None)
        self.task.reset(ids, options)
        return self.task.obs.copy(), self.task.reset_info()

    def step(self, actions):
        obs, reward, terminated, truncated, info = self.task.step(np.asarray(actions), autoreset=True)
        done = terminated | truncated
        if done.any():
            info["_final_obs"] = done
            info["_final_info"] = done
            info["final_info"] = {k: v for k, v in info.items() if not k.startswith(("final", "_final"))}
        return obs, reward, terminated, truncated, info

    def set_command(self, ids, command) -> None:
        self.task.set_command(ids, command)

    def render(self) -> tuple[np.ndarray, ...] | None:
        """One frame per robot (Gymnasium's vector contract), with ``render_mode="rgb_array"``."""
        if self.render_mode == "rgb_array":
            return tuple(self._renderer.render(i) for i in range(self.num_envs))
        return None

    def close_extras(self, **kwargs: Any) -> None:
        self._renderer.close()


class AutoresetModeAdapter(VectorWrapper):
    """A same-step-autoreset vector env (``Go1VectorEnv``, or the estimator wrapper over it) seen
    through Gymnasium's ``NEXT_STEP`` or ``DISABLED`` autoreset mode.

    * ``NEXT_STEP``: the step in which a robot's episode ends returns its last observation (no
      ``final_obs``); the next step resets it and returns its first observation, reward 0, not
      terminated or truncated, and ignores its action.
    * ``DISABLED``: the ending step returns the last observation; the robot must be reset with
      ``reset(options={"reset_mask": mask})`` before the next step (a step before that is refused).

    Underneath, the ended robot was reset in the ending step already; ``NEXT_STEP`` resets it once
    more in the following step, so that what the user sees is the episode the robot is in.
    Other attributes (``task``, ``estimation``, ``set_command``...) are the wrapped env's.
    """

    def __init__(self, env: VectorEnv, autoreset_mode: AutoresetMode) -> None:
        super().__init__(env)
        if env.metadata.get("autoreset_mode") != AutoresetMode.SAME_STEP:
            raise ValueError("AutoresetModeAdapter wraps a SAME_STEP vector env")
        if autoreset_mode == AutoresetMode.SAME_STEP:
            raise ValueError("SAME_STEP is the wrapped env's own mode: use it without the adapter")
        self.autoreset_mode = autoreset_mode
        self.metadata = {**env.metadata, "autoreset_mode": autoreset_mode}
        self._ended = np.zeros(env.num_envs, dtype=bool)

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self.env, name)

    def reset(self, *, seed: int | list[int] | None = None, options: dict | None = None):
        obs, info = self.env.reset(seed=seed, options=options)  # type: ignore[arg-type]  # a seed per robot too
        mask = (options or {}).get("reset_mask")
        if mask is None:
            self._ended[:] = False
        else:
            self._ended[np.asarray(mask, dtype=bool)] = False
        return obs, info

    def step(self, actions):
        if self.autoreset_mode == AutoresetMode.DISABLED and self._ended.any():
            raise RuntimeError(
                f"robots {np.flatnonzero(self._ended).tolist()} ended their episodes: with autoreset_mode DISABLED "
                "reset them first, reset(options={'reset_mask': mask})"
            )
        obs, reward, terminated, truncated, info = self.env.step(actions)
        obs, reward, terminated, truncated = obs.copy(), reward.copy(), terminated.copy(), truncated.copy()
        done = terminated | truncated
        final = info.pop("final_obs", None)
        for key in ("_final_obs", "final_info", "_final_info"):
            info.pop(key, None)
        if done.any():
            obs[done] = final[done]
        pending = self._ended.copy() if self.autoreset_mode == AutoresetMode.NEXT_STEP else np.zeros_like(done)
        if pending.any():  # the step after the end: a fresh episode, the action ignored
            fresh, fresh_info = self.env.reset(options={"reset_mask": pending})
            obs[pending] = fresh[pending]
            reward[pending] = 0.0
            terminated[pending] = truncated[pending] = False
            for key, value in fresh_info.items():
                if key in info and np.shape(info[key])[:1] == (self.num_envs,):
                    info[key] = np.array(info[key], copy=True)
                    info[key][pending] = value[pending]
        self._ended = (terminated | truncated) & ~pending
        return obs, reward, terminated, truncated, info


def autoreset_adapted(env: VectorEnv, autoreset_mode: AutoresetMode | str) -> VectorEnv:
    """``env`` (same-step) in ``autoreset_mode``; a clear error for an unknown mode."""
    try:
        mode = autoreset_mode if isinstance(autoreset_mode, AutoresetMode) else AutoresetMode(autoreset_mode)
    except ValueError:
        known = ", ".join(m.name for m in AutoresetMode)
        raise ValueError(f"autoreset_mode must be one of {known}, got {autoreset_mode!r}") from None
    return env if mode == AutoresetMode.SAME_STEP else AutoresetModeAdapter(env, mode)


def make_go1_vec_env(
    num_envs: int = 256, autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP, **kwargs: Any
) -> VectorEnv:
    """Vector entry point of the base ids: ``Go1VectorEnv`` in ``autoreset_mode``."""
    return autoreset_adapted(Go1VectorEnv(num_envs=num_envs, **kwargs), autoreset_mode)


class Go1SB3VecEnv(VecEnv):
    """The batched task as a Stable-Baselines3 ``VecEnv`` that PPO trains directly.

    ``infos[i]`` carries ``terminal_observation`` and ``TimeLimit.truncated`` where robot ``i``
    finished, plus the keys named in ``info_keys`` (building 1024 dicts of every key each step
    would cost more than the physics). The full batched info of the last step is
    ``last_info`` (for callbacks that log reward terms).
    """

    def __init__(
        self,
        num_envs: int = 256,
        seed: int | None = None,
        info_keys: Sequence[str] = ("terrain_friction", "terrain_roughness"),
        render_mode: str | None = None,
        **kwargs: Any,
    ) -> None:
        self.config = TaskConfig.from_kwargs(**kwargs)
        self.task = Go1TerrainTask(num_envs, self.config)
        self.render_mode = render_mode
        super().__init__(num_envs, observation_space(), action_space())
        self.info_keys = tuple(info_keys)
        self._renderer = SceneRenderer(self.task)
        self._actions: np.ndarray | None = None
        self.last_info: dict[str, np.ndarray] = {}
        self._seeds = _seeds(seed, num_envs) if seed is not None else [None] * num_envs
        self._seeded = False

    def seed(self, seed: int | None = None) -> Sequence[None | int]:
        self._seeds = _seeds(seed, self.num_envs)
        self._seeded = False
        return self._seeds

    def reset(self) -> np.ndarray:
        ids = np.arange(self.num_envs)
        if not self._seeded:
            seed_task(self.task, ids, self._seeds)
            self._seeded = True
        plain = [i for i in ids if not self._options[i]]
        self.task.reset(np.array(plain, dtype=int))
        for i in ids:
            if self._options[i]:
                self.task.reset([int(i)], self._options[i])
        self._reset_options()
        self.last_info = self.task.reset_info()
        return self.task.obs.copy()

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions)

    def step_wait(self):
        obs, reward, terminated, truncated, info = self.task.step(self._actions, autoreset=True)
        self.last_info = info
        done = terminated | truncated
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for key in self.info_keys:
            values = info[key]
            for i in range(self.num_envs):
                infos[i][key] = values[i]
        for i in np.flatnonzero(done):
            infos[i]["terminal_observation"] = info["final_obs"][i]
            infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
        return obs, reward.astype(np.float32), done, infos

    def set_command(self, ids, command) -> None:
        self.task.set_command(ids, command)

    def close(self) -> None:
        self._renderer.close()

    def render(self, mode: str | None = None):
        return self._renderer.render(0)

    def get_images(self) -> Sequence[np.ndarray | None]:
        return [self._renderer.render(0)]

    # VecEnv's attribute plumbing: this env is one object, so every index sees the same one.
    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        return [getattr(self, attr_name)] * len(list(self._get_indices(indices)))

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        setattr(self, attr_name, value)

    def env_method(self, method_name: str, *args, indices=None, **kwargs) -> list[Any]:
        return [getattr(self, method_name)(*args, **kwargs)] * len(list(self._get_indices(indices)))

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper], indices=None) -> list[bool]:
        return [False] * len(list(self._get_indices(indices)))


def batched_base(env: VecEnv) -> Go1SB3VecEnv:
    """The ``Go1SB3VecEnv`` under any SB3 wrappers (VecNormalize, the estimator, a monitor)."""
    while isinstance(env, VecEnvWrapper):
        env = env.venv
    if not isinstance(env, Go1SB3VecEnv):
        raise TypeError(f"expected a Go1SB3VecEnv under the wrappers, got {type(env).__name__}")
    return env


def spawn_line(n: int, world_extent: tuple[float, float], margin: float = 3.0) -> list[dict[str, Any]]:
    """Reset options for ``n`` robots on a line at x = -(extent - margin), spread in y, facing +x."""
    ex, ey = world_extent
    ys = np.linspace(-(ey - margin), ey - margin, n) if n > 1 else np.zeros(1)
    return [{"spawn_xy": [-(ex - margin), float(y)], "spawn_yaw": 0.0} for y in ys]
