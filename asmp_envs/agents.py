"""Load a trained agent from an rl-zoo3 run folder and build the envs it runs in.

A run folder holds ``<env>.zip`` (or ``best_model.zip`` / ``rl_model_<N>_steps.zip``),
``<env>/vecnormalize.pkl``, ``<env>/args.yml`` (with the env kwargs) and ``estimator.pt``.
Needs Stable-Baselines3 but not the training zoo, so that vision and planning can load agents.
"""

from __future__ import annotations

import copy
import dataclasses
import hashlib
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import yaml
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

import asmp_envs  # noqa: F401  (registers the ids)
from asmp_envs.checkpoints import estimator_checkpoint_for
from asmp_envs.envs.vector import Go1SB3VecEnv
from asmp_envs.estimation.concurrent import EstimationConfig
from asmp_envs.estimation.estimator import Estimator, estimator_from_checkpoint
from asmp_envs.estimation.wrappers import EstimatorVecEnv, split_kwargs

# The shipped Passive-SE of a checkout (trained_agents/ is not in the wheel): what vision collects
# with and planning measures costs with unless told another agent.
DEFAULT_AGENT = Path(__file__).resolve().parents[1] / "trained_agents" / "ppo" / "ASMP-Go1-Passive-v0_1"

# Task settings that schedule training (μ redrawn within an episode, the terrain curriculum), not
# the agent: an agent's env leaves them out, so that the world an evaluation asks for (a constant-μ
# grid, type tiles, a fixed spawn) is the world it gets; a caller may still pass them as overrides.
TRAINING_SCHEDULES = ("friction_redraw_s", "terrain_curriculum")

# An estimator stage (zoo.train --stage estimator) records in its run's stage.json the task kwargs its
# frozen policy was trained with: the stage's own commands and tiles fit the estimator, and an
# agent's default world (zoo.evaluate, zoo.enjoy, export) is its policy's.
STAGE_FILE = "stage.json"
POLICY_TASK_KWARGS = "policy_task_kwargs"


@dataclass
class Agent:
    env_id: str
    algo: str
    model: BaseAlgorithm
    model_path: Path
    obs_rms: Any | None  # VecNormalize's running statistics, or None
    clip_obs: float
    estimation: EstimationConfig | None
    estimator: Estimator | None
    task_kwargs: dict[str, Any] = field(default_factory=dict)

    def world_kwargs(self, **overrides: Any) -> dict[str, Any]:
        """The task kwargs of the agent's world, ``TRAINING_SCHEDULES`` left out, with ``overrides``
        (for ``gym.make`` of its id as for ``make_env``: a flat world, say, which the terrain
        curriculum's rough bands would refuse)."""
        return {k: v for k, v in self.task_kwargs.items() if k not in TRAINING_SCHEDULES} | overrides

    def make_env(self, num_envs: int, seed: int, **overrides: Any) -> VecEnv:
        """A batched env like the training one (frozen normalisation, ``world_kwargs``), with task
        overrides.

        Its observation is the policy's alone: a privileged critic's part is left out (the
        policy pads it and never reads it), so the agent is evaluated on what a robot senses.
        """
        base = Go1SB3VecEnv(num_envs=num_envs, seed=seed, info_keys=(), **self.world_kwargs(**overrides))
        env: VecEnv = base
        if self.estimation is not None and self.estimator is not None:
            env = EstimatorVecEnv(base, dataclasses.replace(self.estimation, privileged_critic=False), self.estimator)
        obs_rms = self.policy_obs_rms()
        if obs_rms is not None:
            env = VecNormalize(env, training=False, norm_obs=True, norm_reward=False, clip_obs=self.clip_obs)
            env.obs_rms = obs_rms
        return env

    def policy_obs_rms(self) -> Any | None:
        """The normalisation statistics of the policy's observation: a privileged critic's part cut off."""
        obs_rms = self.obs_rms
        if obs_rms is None or self.estimation is None:
            return obs_rms
        width = dataclasses.replace(self.estimation, privileged_critic=False).obs_dim
        if obs_rms.mean.shape[0] > width:
            obs_rms = copy.deepcopy(obs_rms)
            obs_rms.mean, obs_rms.var = obs_rms.mean[:width], obs_rms.var[:width]
        return obs_rms


class RunConfigLoader(yaml.SafeLoader):
    """YAML's safe loader plus the one Python tag rl-zoo3 writes into ``config.yml``
    (``!!python/object/apply:collections.OrderedDict``, a list of key-value pairs). Any other
    Python tag is refused: reading a run's settings must not construct arbitrary objects."""


def _ordered_dict(loader: yaml.SafeLoader, node: yaml.Node) -> dict[str, Any]:
    (pairs,) = loader.construct_sequence(node, deep=True) if isinstance(node, yaml.SequenceNode) else ([],)
    return dict(pairs)


RunConfigLoader.add_constructor("tag:yaml.org,2002:python/object/apply:collections.OrderedDict", _ordered_dict)


def _load_yaml(path: Path) -> dict[str, Any]:
    if not path.is_file():
        return {}
    with open(path) as f:
        try:
            return dict(yaml.load(f, Loader=RunConfigLoader) or {})
        except yaml.constructor.ConstructorError as e:
            raise ValueError(f"{path}: refusing a YAML tag that would construct a Python object ({e.problem})") from e


def hook_task_kwargs(config_path: Path) -> dict[str, Any]:
    """The env kwargs that a run's YAML gave ``zoo.hooks.batched_env`` (``task_kwargs``, and
    ``privileged_critic`` when set), if any."""
    if not config_path.is_file():
        return {}
    config = _load_yaml(config_path)
    wrappers = config.get("vec_env_wrapper") or []
    for item in wrappers if isinstance(wrappers, list) else [wrappers]:
        if isinstance(item, dict) and "zoo.hooks.batched_env" in item:
            options = item["zoo.hooks.batched_env"] or {}
            kwargs = dict(options.get("task_kwargs") or {})
            if options.get("privileged_critic"):
                kwargs["privileged_critic"] = True
            return kwargs
    return {}


def algorithm_class(algo: str) -> type[BaseAlgorithm]:
    """The SB3 / sb3-contrib class that rl-zoo3 names ``algo`` (its run folders' parent)."""
    import stable_baselines3 as sb3

    classes: dict[str, type[BaseAlgorithm]] = {
        "a2c": sb3.A2C,
        "ddpg": sb3.DDPG,
        "dqn": sb3.DQN,
        "ppo": sb3.PPO,
        "sac": sb3.SAC,
        "td3": sb3.TD3,
    }
    contrib = {"ars": "ARS", "crossq": "CrossQ", "qrdqn": "QRDQN", "ppo_lstm": "RecurrentPPO", "tqc": "TQC"}
    contrib["trpo"] = "TRPO"
    if algo in classes:
        return classes[algo]
    if algo in contrib:
        try:
            import sb3_contrib
        except ImportError as e:
            raise ImportError(f"loading a {algo} agent needs sb3-contrib: pip install sb3-contrib") from e
        return getattr(sb3_contrib, contrib[algo])
    raise ValueError(f"unknown algorithm {algo!r}; known: {sorted(classes) + sorted(contrib)}")


def find_model(run_dir: Path, env_id: str, which: str = "final") -> Path:
    candidates = {"final": run_dir / f"{env_id}.zip", "best": run_dir / "best_model.zip"}
    path = candidates.get(which, run_dir / which)
    if not path.is_file():
        raise FileNotFoundError(f"no model {path.name} in {run_dir}")
    return path


def run_env_id(run_dir: Path) -> str:
    """The env id an rl-zoo3 run folder (``<algo>/<env id>_<N>``) belongs to."""
    return run_dir.name.rsplit("_", 1)[0]


def normalization_path(run_dir: Path, model_path: Path) -> Path:
    """The ``VecNormalize`` statistics saved with a model: a checkpoint's own, else the run's final ones."""
    m = re.match(r"rl_model_(\d+)_steps$", model_path.stem)
    if m:
        return run_dir / f"rl_model_vecnormalize_{m.group(1)}_steps.pkl"
    return run_dir / run_env_id(run_dir) / "vecnormalize.pkl"


def load_agent(run_dir: str | Path, which: str = "final", device: str = "cpu") -> Agent:
    """Load model, normalisation, estimator and env kwargs of a run folder."""
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise FileNotFoundError(f"run folder {run_dir} does not exist")
    env_id = run_env_id(run_dir)
    algo = run_dir.parent.name
    if env_id not in gym.registry:
        raise ValueError(f"{run_dir} is not a run of a registered env (got {env_id!r})")
    params = run_dir / env_id
    args = _load_yaml(params / "args.yml")
    env_kwargs = dict(gym.spec(env_id).kwargs)
    env_kwargs.update(hook_task_kwargs(params / "config.yml"))
    env_kwargs.update((args or {}).get("env_kwargs") or {})
    est_kwargs, task_kwargs = split_kwargs(env_kwargs)
    stage_file = run_dir / STAGE_FILE
    if stage_file.is_file():
        task_kwargs = dict(json.loads(stage_file.read_text()).get(POLICY_TASK_KWARGS, task_kwargs))
    model_path = find_model(run_dir, env_id, which)
    model = algorithm_class(algo).load(model_path, device=device)
    obs_rms, clip_obs = None, 10.0
    vn = normalization_path(run_dir, model_path)
    if vn.is_file():
        import pickle

        with open(vn, "rb") as f:
            saved = pickle.load(f)
        obs_rms, clip_obs = saved.obs_rms, saved.clip_obs
    estimation = estimator = None
    if est_kwargs:
        estimation = EstimationConfig.from_kwargs(est_kwargs)
        estimator, _ = estimator_from_checkpoint(
            estimator_path(run_dir, model_path), estimation.variant, estimation.targets, estimation.history_length
        )
    return Agent(env_id, algo, model, model_path, obs_rms, clip_obs, estimation, estimator, task_kwargs)


def estimator_path(run_dir: Path, model_path: Path) -> Path:
    """The estimator saved with a model: a checkpoint's own, else the run's final one."""
    path = estimator_checkpoint_for(model_path)
    return path if path.is_file() else run_dir / "estimator.pt"


def weights_sha256(run_dir: str | Path, which: str = "final") -> str:
    """One digest of what ``load_agent(run_dir, which)`` loads that training changes: the model, its
    normalisation and its estimator. An estimator stage retrained into the same folder changes it."""
    run_dir = Path(run_dir)
    model_path = find_model(run_dir, run_env_id(run_dir), which)
    digest = hashlib.sha256()
    for path in (model_path, normalization_path(run_dir, model_path), estimator_path(run_dir, model_path)):
        digest.update(path.name.encode())
        digest.update(path.read_bytes() if path.is_file() else b"")
    return digest.hexdigest()


def predict(agent: Agent, obs: Any) -> np.ndarray:
    """Deterministic actions of a feed-forward agent (a recurrent one needs an ``Actor``)."""
    actions, _ = agent.model.predict(obs, deterministic=True)
    return actions


class Actor:
    """Deterministic actions for a batch of robots, call after call; a recurrent policy's
    (RecurrentPPO's) hidden state is carried between calls and cleared where an episode ended
    (``episodes_ended(dones)`` after each env step). Feed-forward policies ignore the state."""

    def __init__(self, model: BaseAlgorithm) -> None:
        self.model = model
        self._state: tuple[np.ndarray, ...] | None = None
        self._start: np.ndarray | None = None

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        start = np.ones(len(obs), dtype=bool) if self._start is None else self._start
        actions, self._state = self.model.predict(obs, state=self._state, episode_start=start, deterministic=True)
        self._start = np.zeros(len(obs), dtype=bool)
        return actions

    def episodes_ended(self, dones: np.ndarray) -> None:
        self._start = np.asarray(dones, dtype=bool).copy()
