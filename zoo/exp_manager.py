"""rl-zoo3's ExperimentManager, extended for a batched env and a concurrently trained estimator."""

from __future__ import annotations

import functools
import os
import re
from typing import Any

from rl_zoo3.exp_manager import ExperimentManager
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import CheckpointCallback
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from asmp_envs.estimation.training import EstimatorCallback

HOOK = "zoo.hooks.batched_env"


ASYMMETRIC_POLICY = "asmp_envs.policies.AsymmetricActorCriticPolicy"


def hook_options(wrappers: Any) -> dict[str, Any] | None:
    """The options of ``zoo.hooks.batched_env`` in a YAML ``vec_env_wrapper`` entry, or None."""
    for item in wrappers if isinstance(wrappers, list) else [wrappers]:
        if item == HOOK:
            return {}
        if isinstance(item, dict) and HOOK in item:
            return dict(item[HOOK] or {})
    return None


def hook_num_envs(wrappers: Any) -> int | None:
    """``num_envs`` of ``zoo.hooks.batched_env`` in a YAML ``vec_env_wrapper`` entry, or None."""
    options = hook_options(wrappers)
    return None if options is None else int(options.get("num_envs", 1024))


class ASMPExperimentManager(ExperimentManager):
    """Differences from rl-zoo3's manager, all because one VecEnv holds many robots:

    * ``--save-freq`` / ``--eval-freq`` are divided by the batched robot count, not ``n_envs``;
    * checkpoints also save ``VecNormalize`` statistics and the estimator;
    * ``-i`` continues the step count (rl-zoo3 restarts it at 0), restores the estimator and its
      optimiser, and the checkpoint's own normalisation statistics.
    """

    batched_num_envs: int | None = None
    extra_callbacks: list = []  # appended to every run's callbacks (the benchmarks use it)

    def _preprocess_hyperparams(self, hyperparams: dict[str, Any]):
        self.batched_num_envs = hook_num_envs(hyperparams.get("vec_env_wrapper"))
        options = hook_options(hyperparams.get("vec_env_wrapper")) or {}
        if options.get("privileged_critic") or self.env_kwargs.get("privileged_critic"):
            # one switch: the privileged observation and the policy whose critic reads it
            if hyperparams.get("policy", "MlpPolicy") != "MlpPolicy":
                raise ValueError(f"privileged_critic needs policy MlpPolicy, got {hyperparams['policy']!r}")
            hyperparams["policy"] = ASYMMETRIC_POLICY
        return super()._preprocess_hyperparams(hyperparams)

    def create_callbacks(self) -> None:
        n_envs = self.n_envs
        if self.batched_num_envs:
            self.n_envs = self.batched_num_envs
        try:
            super().create_callbacks()
        finally:
            self.n_envs = n_envs
        self.callbacks.extend(self.extra_callbacks)
        for cb in self.callbacks:
            if isinstance(cb, CheckpointCallback):
                cb.save_vecnormalize = True
            if isinstance(cb, EstimatorCallback):
                cb.save_path = self.save_path
                cb.save_freq = self.save_freq if self.save_freq > 0 else 0
                if self.continue_training:
                    cb.resume_from = self.trained_agent

    def _maybe_normalize(self, env: VecEnv, eval_env: bool) -> VecEnv:
        m = re.match(r"rl_model_(\d+)_steps\.zip$", os.path.basename(self.trained_agent or ""))
        if m:
            path = os.path.join(os.path.dirname(self.trained_agent), f"rl_model_vecnormalize_{m.group(1)}_steps.pkl")
            if os.path.exists(path):
                print(f"Loading VecNormalize stats of the checkpoint {path}")
                env = VecNormalize.load(path, env)
                if eval_env:
                    env.training = False
                    env.norm_reward = False
                return env
        return super()._maybe_normalize(env, eval_env)

    def learn(self, model: BaseAlgorithm) -> None:
        if self.continue_training:
            model.learn = functools.partial(model.learn, reset_num_timesteps=False)
        super().learn(model)
