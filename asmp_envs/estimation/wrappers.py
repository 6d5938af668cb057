"""The No-SE / Passive-SE / Active-SE variants as wrappers around the locomotion env.

``EstimatorVecEnv`` wraps the batched SB3 env for training (and records the estimator's
training data); ``EstimatorWrapper`` wraps one ``Go1Env`` for ``gym.make``. Both run
``ConcurrentEstimation``, so their observations, estimates and rewards are the same code.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv, VectorWrapper
from gymnasium.vector.utils import batch_space
from stable_baselines3.common.vec_env import VecEnvWrapper

from asmp_envs.envs.go1_env import Go1Env, first_of_batch
from asmp_envs.envs.vector import Go1SB3VecEnv, Go1VectorEnv, autoreset_adapted
from asmp_envs.estimation.concurrent import ConcurrentEstimation, EstimationConfig
from asmp_envs.estimation.estimator import Estimator, estimator_from_checkpoint

ESTIMATION_KWARGS = (
    "variant",
    "targets",
    "history_length",
    "reward_scale",
    "reward_form",
    "reward_sigma",
    "privileged_critic",
    "policy_history",
)


def policy_observation_space(cfg: EstimationConfig) -> spaces.Box:
    """The env's observation space: the policy's part, then the privileged critic's (if any)."""
    return spaces.Box(-np.inf, np.inf, shape=(cfg.obs_dim,), dtype=np.float64)


def make_estimator(cfg: EstimationConfig, estimator_path: str | None, seed: int = 0) -> Estimator:
    """A fresh estimator (seeded) or one loaded from a checkpoint that must match ``cfg``."""
    if estimator_path:
        est, _ = estimator_from_checkpoint(estimator_path, cfg.variant, cfg.targets, cfg.history_length)
        return est
    import torch

    with torch.random.fork_rng():
        torch.manual_seed(seed)
        return Estimator(cfg.history_length)


class EstimatorVecEnv(VecEnvWrapper):
    """Batched variant wrapper over ``Go1SB3VecEnv``.

    ``last_info`` (the base env's batched info) gains ``estimate``, ``estimation_error`` and, for
    Active-SE, ``reward_estimation``. With ``recorder`` set (an ``EstimatorTrainer``), every step's
    (history, target) pair goes to the estimator's training data.
    """

    def __init__(self, venv: Go1SB3VecEnv, cfg: EstimationConfig, estimator: Estimator) -> None:
        if not isinstance(venv, Go1SB3VecEnv):
            raise TypeError(f"EstimatorVecEnv wraps a Go1SB3VecEnv, got {type(venv).__name__}")
        super().__init__(venv, observation_space=policy_observation_space(cfg))
        self.base: Go1SB3VecEnv = venv
        self.cfg = cfg
        self.estimation = ConcurrentEstimation(venv.num_envs, cfg, estimator)
        self.recorder: Any = None  # an EstimatorTrainer while one trains the estimator

    @property
    def estimator(self) -> Estimator:
        return self.estimation.estimator

    @property
    def last_info(self) -> dict[str, np.ndarray]:
        return self.base.last_info

    def reset(self) -> np.ndarray:
        obs = self.base.reset()
        self.estimation.reset(np.arange(self.num_envs), obs)
        return self.estimation.reset_obs(obs, self.base.last_info)

    def step_wait(self):
        obs, reward, dones, infos = self.venv.step_wait()
        pobs, total, terminal, ended = self.estimation.step(
            obs, dones, self.venv.last_info, self.venv.task, self.recorder
        )
        for k, i in enumerate(ended):
            infos[i]["terminal_observation"] = terminal[k]
        return pobs, reward if total is None else total.astype(np.float32), dones, infos


class EstimatorVectorEnv(VectorWrapper):
    """Batched variant wrapper over the Gymnasium ``Go1VectorEnv`` (``gym.make_vec`` of an ASMP id).

    Same-step autoreset like the env it wraps: ``info['final_obs']`` holds the policy
    observations (with ê) that ended the episodes of the robots in ``info['_final_obs']``.
    """

    def __init__(self, env: Go1VectorEnv, cfg: EstimationConfig, estimator: Estimator) -> None:
        super().__init__(env)
        self.cfg = cfg
        self.estimation = ConcurrentEstimation(env.num_envs, cfg, estimator)
        self.single_observation_space = policy_observation_space(cfg)
        self.observation_space = batch_space(self.single_observation_space, env.num_envs)

    @property
    def estimator(self) -> Estimator:
        return self.estimation.estimator

    def reset(self, *, seed=None, options=None):
        obs, info = self.env.reset(seed=seed, options=options)
        mask = (options or {}).get("reset_mask")
        ids = np.arange(self.num_envs) if mask is None else np.flatnonzero(mask)
        self.estimation.reset(ids, obs[ids])
        return self.estimation.reset_obs(obs, info), info

    def step(self, actions):
        obs, reward, terminated, truncated, info = self.env.step(actions)
        pobs, total, terminal, ended = self.estimation.step(obs, terminated | truncated, info, self.env.task)
        if len(ended):
            final = np.zeros_like(pobs)
            final[ended] = terminal
            info["final_obs"] = final
        return pobs, reward if total is None else total, terminated, truncated, info


class EstimatorWrapper(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """Single-env variant wrapper: the N = 1 view of ``EstimatorVecEnv``.

    Example:
        >>> import gymnasium as gym
        >>> import asmp_envs
        >>> env = gym.make("ASMP-Go1-Active-v0")
        >>> obs, info = env.reset(seed=0)
        >>> obs.shape
        (52,)
        >>> obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        >>> sorted(k for k in info if k.startswith("estimat"))
        ['estimate', 'estimation_error', 'estimation_error_all', 'estimation_target']
        >>> info["estimate"].shape
        (7,)
    """

    def __init__(
        self,
        env: gym.Env,
        variant: str = "active",
        targets: tuple[str, ...] | list[str] = ("friction",),
        estimator_path: str | None = None,
        history_length: int = 30,
        reward_scale: float = -0.3,
        reward_form: str = "squared",
        reward_sigma: float = 1.0,
        privileged_critic: bool = False,
        policy_history: int = 1,
    ) -> None:
        gym.utils.RecordConstructorArgs.__init__(
            self, variant=variant, targets=list(targets), estimator_path=estimator_path,
            history_length=history_length, reward_scale=reward_scale, reward_form=reward_form,
            reward_sigma=reward_sigma, privileged_critic=privileged_critic, policy_history=policy_history,
        )  # fmt: skip
        gym.Wrapper.__init__(self, env)
        self.cfg = EstimationConfig(
            variant, tuple(targets), history_length, reward_scale, reward_form, reward_sigma,
            privileged_critic, policy_history,
        )  # fmt: skip
        self.estimation = ConcurrentEstimation(1, self.cfg, make_estimator(self.cfg, estimator_path))
        self.observation_space = policy_observation_space(self.cfg)

    @property
    def estimator(self) -> Estimator:
        return self.estimation.estimator

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        self.estimation.reset(np.array([0]), obs[None])
        info = dict(info)
        info["estimate"] = self.estimation.estimate[0].copy()
        batched = {k: np.asarray(v)[None] for k, v in info.items()}
        return self.estimation.reset_obs(obs[None], batched)[0], info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        batched = {k: np.asarray(v)[None] for k, v in info.items()}
        pobs, total, _, _ = self.estimation.step(obs[None], np.zeros(1, bool), batched, self.env.unwrapped.task)
        if total is not None:
            reward = float(total[0])
        extra = ("estimate", "estimation_target", "estimation_error", "estimation_error_all", "reward_estimation")
        info = {**info, **first_of_batch({k: batched[k] for k in extra if k in batched})}
        return pobs[0], reward, terminated, truncated, info


def make_asmp_env(**kwargs: Any) -> gym.Env:
    """Entry point of the ``ASMP-Go1-*`` ids: ``Go1Env`` in an ``EstimatorWrapper``.

    Estimation kwargs (``variant``, ``targets``, ``history_length``, ``reward_*``,
    ``estimator_path``) go to the wrapper, everything else to the task.
    """
    est_kwargs, task_kwargs = split_kwargs(kwargs)
    return EstimatorWrapper(Go1Env(**task_kwargs), estimator_path=kwargs.get("estimator_path"), **est_kwargs)


def make_asmp_vec_env(
    num_envs: int = 256,
    max_episode_steps: int | None = None,
    autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
    **kwargs: Any,
) -> VectorEnv:
    """Vector entry point of the ``ASMP-Go1-*`` ids: ``Go1VectorEnv`` in an ``EstimatorVectorEnv``
    (both same-step), seen in Gymnasium's ``autoreset_mode``: the estimator's histories restart
    with each robot's episode in every mode."""
    est_kwargs, task_kwargs = split_kwargs(kwargs)
    cfg = EstimationConfig.from_kwargs(est_kwargs)
    env = Go1VectorEnv(num_envs=num_envs, max_episode_steps=max_episode_steps, **task_kwargs)
    return autoreset_adapted(EstimatorVectorEnv(env, cfg, make_estimator(cfg, kwargs.get("estimator_path"))),
                             autoreset_mode)  # fmt: skip


def split_kwargs(kwargs: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """(estimation kwargs, task kwargs) of an ``ASMP-Go1-*`` id's kwargs."""
    est = {k: v for k, v in kwargs.items() if k in ESTIMATION_KWARGS}
    task = {k: v for k, v in kwargs.items() if k not in ESTIMATION_KWARGS and k != "estimator_path"}
    return est, task
