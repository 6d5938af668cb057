"""Hooks that rl-zoo3's YAML names: they put the batched simulator under SB3.

``vec_env_wrapper: [zoo.hooks.batched_env: {num_envs: 1024}]`` replaces the one-env
``DummyVecEnv`` that rl-zoo3 builds (``n_envs: 1``) with ``Go1SB3VecEnv`` stepping
``num_envs`` robots on ``mujoco.batch``, wrapped for the env id's ASMP variant and monitored in
the run folder. Because it is a plain ``vec_env_wrapper``, ``python -m rl_zoo3.train`` with our
YAML trains the same thing as ``python -m zoo.train``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv, VecMonitor

from asmp_envs.envs.vector import Go1SB3VecEnv
from asmp_envs.estimation.concurrent import EstimationConfig
from asmp_envs.estimation.estimator import Estimator
from asmp_envs.estimation.wrappers import EstimatorVecEnv, make_estimator, split_kwargs

EVAL_SEED_OFFSET = 1_000_000  # evaluation robots never share a seed with training robots
# One estimator per (env id, kwargs) in this process: the evaluation env made by rl-zoo3 before
# the training env must score the estimator that training updates, not a copy.
_SHARED_ESTIMATORS: dict[str, Estimator] = {}
# Set by the experiment manager while rl-zoo3 builds an env: True for an evaluation env. Without
# it (rl-zoo3's own scripts) an env with a monitor file is a training env, and one without is
# sized as the script asked (its --n-envs): rl_zoo3.enjoy and record_video step one robot
# per env they asked for, as they expect.
creating_eval_env: bool | None = None


def _monitor_path(venv: VecEnv) -> str | None:
    if not isinstance(venv, DummyVecEnv):
        return None
    writer = getattr(venv.envs[0], "results_writer", None)
    if writer is None:
        return None
    return str(Path(writer.file_handler.name).parent / "batched")


def batched_env(
    venv: VecEnv,
    num_envs: int = 1024,
    eval_num_envs: int = 16,
    info_keys: tuple[str, ...] = ("terrain_friction", "terrain_roughness"),
    task_kwargs: dict[str, Any] | None = None,
    privileged_critic: bool = False,
) -> VecEnv:
    """Build the batched env for ``venv``'s env id and kwargs (``venv``, rl-zoo3's
    ``DummyVecEnv`` or ``SubprocVecEnv`` of the id, is closed).

    ``task_kwargs`` are training-time task settings from the YAML (for example lighter action
    penalties); ``--env-kwargs`` on the command line still win over them. ``privileged_critic``
    appends the privileged state to the observation for the value network (the experiment
    manager then trains ``asmp_envs.policies.AsymmetricActorCriticPolicy``).
    """
    spec = venv.get_attr("spec", indices=0)[0]
    if spec is None or spec.id not in gym.registry:
        raise TypeError("zoo.hooks.batched_env needs the registered env rl-zoo3 built (an asmp_envs id)")
    registered = dict(gym.spec(spec.id).kwargs)
    given = {k: v for k, v in spec.kwargs.items() if k not in registered or registered[k] != v}
    kwargs = {**registered, **(task_kwargs or {}), **given}
    if privileged_critic:
        kwargs["privileged_critic"] = True
    render_mode = kwargs.pop("render_mode", None)
    est_kwargs, task_kwargs = split_kwargs(kwargs)
    estimator_path = kwargs.get("estimator_path")
    monitor = _monitor_path(venv)
    is_eval = monitor is None if creating_eval_env is None else creating_eval_env
    seeds = getattr(venv, "_seeds", [None])
    base_seed = seeds[0] if seeds and seeds[0] is not None else None
    seed = base_seed + EVAL_SEED_OFFSET if is_eval and base_seed is not None else base_seed
    if creating_eval_env is True:
        n = eval_num_envs
    elif monitor is not None or creating_eval_env is False:
        n = num_envs
    else:  # rl-zoo3's enjoy, record_video or evaluation outside this zoo: the robots it asked for
        n = venv.num_envs
    venv.close()
    base = Go1SB3VecEnv(num_envs=n, seed=seed, info_keys=() if is_eval else info_keys,
                        render_mode=render_mode, **task_kwargs)  # fmt: skip
    env: VecEnv = base
    if est_kwargs:
        cfg = EstimationConfig.from_kwargs(est_kwargs)
        key = f"{spec.id}:{sorted(kwargs.items())}"
        if key not in _SHARED_ESTIMATORS:
            _SHARED_ESTIMATORS[key] = make_estimator(cfg, estimator_path, seed=base_seed or 0)
        env = EstimatorVecEnv(base, cfg, _SHARED_ESTIMATORS[key])
    return VecMonitor(env, filename=monitor)
