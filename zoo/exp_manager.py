"""rl-zoo3's ExperimentManager, extended for a batched env and a concurrently trained estimator."""

from __future__ import annotations

import functools
import json
import os
import pickle
import re
import shutil
from pathlib import Path
from typing import Any

import rl_zoo3.exp_manager
from rl_zoo3.exp_manager import ExperimentManager
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import CheckpointCallback
from stable_baselines3.common.vec_env import VecEnv, VecNormalize, unwrap_vec_normalize

import zoo.hooks
from asmp_envs.agents import POLICY_TASK_KWARGS, load_agent, normalization_path
from asmp_envs.commands import recorded_command, shown_path
from asmp_envs.estimation.estimator import check_compatible, widened
from asmp_envs.estimation.training import EstimatorCallback, find_estimator_env, has_estimator_env
from asmp_envs.sim import set_mujoco_log_file

HOOK = "zoo.hooks.batched_env"


ASYMMETRIC_POLICY = "asmp_envs.policies.AsymmetricActorCriticPolicy"
# The staged schedule (zoo.train --stage): what each stage freezes.
STAGES = {
    "estimator": "the policy is frozen (PPO learning rate 0, normalisation fixed); the estimator learns "
    "from rollouts it acts in",
    "policy": "the estimator is frozen (no estimator updates); the policy fine-tunes against it",
}


def act_deterministically(model: BaseAlgorithm) -> None:
    """Make ``model``'s rollouts act with the policy's mean action (as every evaluation does) instead
    of sampling it. For an estimator stage: the frozen policy's exploration noise teaches nothing
    there, and it masks roughness in the histories (benchmarks/results/asmp/roughness_offline_fit*.json:
    a fresh fit on sampled actions finds held-out roughness R² 0.13, on deterministic ones 0.56, at
    1 m/s on 8 m tiles). PPO's rollouts call ``policy(obs)``, that is ``forward(obs, deterministic=False)``;
    the log-probabilities stay finite (those of the mean), so a learning rate of 0 still moves nothing.
    Set on the instance, which SB3 does not pickle (it saves the policy's state dict)."""
    policy = model.policy
    policy.forward = functools.partial(type(policy).forward, policy, deterministic=True)  # type: ignore[method-assign]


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

    * ``--save-freq`` / ``--eval-freq`` (and ``-optimize``'s evaluations) are divided by the
      batched robot count, not ``n_envs``;
    * checkpoints also save ``VecNormalize`` statistics and the estimator;
    * ``-i`` continues the step count (rl-zoo3 restarts it at 0), restores the estimator and its
      optimiser, and the checkpoint's own normalisation statistics;
    * ``warm_start`` (``zoo.train --warm-start RUN``) starts a new run from another run's weights.
    """

    batched_num_envs: int | None = None
    extra_callbacks: list = []  # appended to every run's callbacks (the benchmarks use it)
    warm_start: str | None = None  # a run folder whose policy, normalisation and estimator start this run
    walk_check_every: int | None = None  # env steps between zoo.walk_check checks (zoo.train --walk-checks)
    stage: str | None = None  # one of STAGES (zoo.train --stage), None: policy and estimator both learn
    deterministic_rollouts: bool = False  # zoo.train --deterministic-rollouts (with --stage estimator only)
    estimator_lr_schedule: str | None = None  # zoo.train --estimator-lr-schedule; None: the config's
    fresh_estimator: bool = False  # zoo.train --fresh-estimator: the warm start leaves the estimator out

    def setup_experiment(self):
        Path(self.save_path).mkdir(parents=True, exist_ok=True)
        set_mujoco_log_file(Path(self.save_path) / "MUJOCO_LOG.TXT")  # not the current folder
        result = super().setup_experiment()
        if result is not None and self.warm_start is not None:
            report = warm_start(result[0], self.warm_start, fresh_estimator=self.fresh_estimator)
            (Path(self.save_path) / "warm_start.json").write_text(json.dumps(report, indent=2) + "\n")
            print("Warm start: " + report["summary"])
        if result is not None and self.stage is not None:
            self._apply_stage(result[0])
        return result

    def _apply_stage(self, model: BaseAlgorithm) -> None:
        env = model.get_env()
        stage = self.stage
        if env is None or stage is None or not has_estimator_env(env):
            raise SystemExit(f"--stage {self.stage} needs an ASMP-Go1-* id (a run with an estimator)")
        if stage == "estimator":
            norm = unwrap_vec_normalize(env)
            if norm is not None:  # the policy's inputs must not drift either
                norm.training = False
            if self.deterministic_rollouts:
                act_deterministically(model)
        report: dict[str, Any] = {"stage": stage, "what": STAGES[stage], "learning_rate": model.learning_rate,
                  "deterministic_rollouts": self.deterministic_rollouts,
                  "estimator_lr_schedule": self.estimator_lr_schedule or "the config's"}  # fmt: skip
        source = self.warm_start or (os.path.dirname(self.trained_agent) if self.continue_training else None)
        if stage == "estimator" and source:
            # this stage's commands and tiles train the estimator, not the frozen policy: the agent's
            # default world (asmp_envs.agents.load_agent) stays the one its policy was trained in
            report[POLICY_TASK_KWARGS] = load_agent(source).task_kwargs
        (Path(self.save_path) / "stage.json").write_text(json.dumps(report, indent=2, default=str) + "\n")
        print(f"Stage {stage}: {STAGES[stage]}" + ", acting with the mean action" * self.deterministic_rollouts)

    def _preprocess_hyperparams(self, hyperparams: dict[str, Any]):
        if self.stage == "estimator":  # PPO's updates move nothing; the estimator has its own optimiser
            hyperparams["learning_rate"] = 0.0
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
        if self.walk_check_every:
            self.callbacks.append(self._walk_check())
        for cb in self.callbacks:
            if isinstance(cb, CheckpointCallback):
                cb.save_vecnormalize = True
            if isinstance(cb, EstimatorCallback):
                cb.save_path = self.save_path
                cb.save_freq = self.save_freq if self.save_freq > 0 else 0
                if self.continue_training:
                    cb.resume_from = self.trained_agent
                if self.stage == "policy":
                    cb.trainer_kwargs["updates_per_rollout"] = 0  # still records and scores held-out robots
                if self.estimator_lr_schedule is not None:
                    cb.learning_rate_schedule = self.estimator_lr_schedule
        if not any(isinstance(cb, EstimatorCallback) for cb in self.callbacks):
            if self.stage is not None:
                raise SystemExit(f"--stage {self.stage} needs the EstimatorCallback of an ASMP-Go1-* config")
            if self.estimator_lr_schedule is not None:
                raise SystemExit("--estimator-lr-schedule needs the EstimatorCallback of an ASMP-Go1-* config")

    def _walk_check(self):
        """Training curves for every run: speed error, falls and estimate error on held-out robots
        every ``walk_check_every`` env steps, in ``<run>/walk_checks.json`` (kept across ``-i``)."""
        from zoo.walk_check import WalkCheck

        out = Path(self.save_path) / "walk_checks.json"
        if self.continue_training:  # a resumed run goes on in a new folder: carry the earlier checks over
            earlier = Path(self.trained_agent).parent / "walk_checks.json"
            if earlier.is_file() and not out.is_file():
                shutil.copyfile(earlier, out)
        command = recorded_command("zoo.train")
        return WalkCheck(
            self.walk_check_every, max_minutes=float("inf"), out=out, stop_when_walking=False,
            env_id=self.env_name.gym_id, command=command,
        )  # fmt: skip

    def create_envs(self, n_envs: int, eval_env: bool = False, no_log: bool = False) -> VecEnv:
        zoo.hooks.creating_eval_env = eval_env  # the hook sizes the batched env by it
        try:
            return super().create_envs(n_envs, eval_env=eval_env, no_log=no_log)
        finally:
            zoo.hooks.creating_eval_env = None

    def objective(self, trial) -> float:
        # rl-zoo3 evaluates a trial every n_timesteps / n_evaluations / n_envs callback calls; one
        # call steps every batched robot, so divide by the robot count too (as --eval-freq is).
        # Its PPO sampler is sized for a few envs (rollouts of up to 4096 steps each): on the
        # batched env PPO samples from sample_batched_ppo_params instead.
        n_evaluations = self.n_evaluations
        sampler = rl_zoo3.exp_manager.HYPERPARAMS_SAMPLER.get("ppo")
        if self.batched_num_envs:
            self.n_evaluations = n_evaluations * self.batched_num_envs
            robots = self.batched_num_envs
            rl_zoo3.exp_manager.HYPERPARAMS_SAMPLER["ppo"] = lambda t, *_: sample_batched_ppo_params(t, robots)
        try:
            return super().objective(trial)
        finally:
            self.n_evaluations = n_evaluations
            if sampler is None:
                rl_zoo3.exp_manager.HYPERPARAMS_SAMPLER.pop("ppo", None)
            else:
                rl_zoo3.exp_manager.HYPERPARAMS_SAMPLER["ppo"] = sampler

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
        if not self.continue_training:
            return super().learn(model)
        # rl-zoo3 calls model.learn(n, ...): continue the step count. Patched on the class for this
        # call only: a bound partial in the instance would be pickled into every checkpoint.
        cls: Any = type(model)
        original = cls.learn
        cls.learn = functools.partialmethod(original, reset_num_timesteps=False)
        try:
            super().learn(model)
        finally:
            cls.learn = original


def sample_batched_ppo_params(trial, robots: int) -> dict[str, Any]:
    """PPO's search space on the batched env: walk-these-ways' range of short rollouts over many
    robots, minibatches as fractions of a rollout; the networks stay the config's (the paper's)."""
    n_steps = trial.suggest_categorical("n_steps", [16, 21, 32, 48])
    n_minibatches = trial.suggest_categorical("n_minibatches", [2, 4, 8])
    trial.set_user_attr("batch_size", n_steps * robots // n_minibatches)
    return {
        "n_steps": n_steps,
        "batch_size": max(n_steps * robots // n_minibatches, 1),
        "gamma": 1 - trial.suggest_float("one_minus_gamma", 0.003, 0.03, log=True),
        "gae_lambda": 1 - trial.suggest_float("one_minus_gae_lambda", 0.02, 0.1, log=True),
        "learning_rate": trial.suggest_float("learning_rate", 1e-4, 3e-3, log=True),
        "ent_coef": trial.suggest_float("ent_coef", 1e-4, 0.02, log=True),
        "clip_range": trial.suggest_categorical("clip_range", [0.1, 0.2, 0.3]),
        "n_epochs": trial.suggest_categorical("n_epochs", [3, 5, 10]),
    }


def warm_start(model: BaseAlgorithm, run_dir: str | Path, fresh_estimator: bool = False) -> dict[str, Any]:
    """Copy a trained run's policy and value weights, observation and return normalisation and
    estimator weights into a freshly built model and its env; report what was taken.
    ``fresh_estimator``: leave the estimator as this run built it (initialised afresh, e.g. with
    another history length) and take the rest.

    Not taken, on purpose: the step count, the learning-rate schedule and the optimisers' state
    (the new run starts at step 0 with its own settings). Refused with a message when the two
    runs' observations, actions, networks or estimators do not match.
    """
    source = load_agent(run_dir)
    src_space, dst_space = source.model.observation_space, model.observation_space
    if src_space.shape != dst_space.shape or source.model.action_space.shape != model.action_space.shape:
        raise SystemExit(
            f"--warm-start: {run_dir} ({source.env_id}) sees observations {src_space.shape} and acts "
            f"{source.model.action_space.shape}; this run needs {dst_space.shape} and {model.action_space.shape} "
            "(a privileged critic, a policy history or a variant without the estimate change the observation)"
        )
    if type(source.model.policy) is not type(model.policy):
        raise SystemExit(
            f"--warm-start: {run_dir} has a {type(source.model.policy).__name__}, this run a "
            f"{type(model.policy).__name__} (the privileged-critic switch must agree)"
        )
    try:
        model.policy.load_state_dict(source.model.policy.state_dict())
    except RuntimeError as e:
        raise SystemExit(f"--warm-start: the networks of {run_dir} and of this run differ: {e}") from e
    taken = [f"policy and value weights ({len(model.policy.state_dict())} tensors)"]
    env = model.get_env()
    if env is None:
        raise SystemExit("--warm-start: the new model has no env")
    norm = unwrap_vec_normalize(env)
    vn_path = normalization_path(Path(run_dir), source.model_path)
    if norm is not None:
        if not vn_path.is_file():
            raise SystemExit(f"--warm-start: this run normalises observations but {run_dir} has no {vn_path.name}")
        with open(vn_path, "rb") as f:
            saved = pickle.load(f)
        norm.obs_rms, norm.ret_rms = saved.obs_rms, saved.ret_rms
        taken.append(f"observation and return normalisation ({saved.obs_rms.count:.0f} samples, {vn_path.name})")
    est_env = find_estimator_env(env) if has_estimator_env(env) else None
    if fresh_estimator:
        if est_env is None:
            raise SystemExit("--fresh-estimator: this run has no estimator (it needs an ASMP-Go1-* id with one)")
        old = f"{source.estimator.history_length} observations" if source.estimator is not None else "none"
        taken.append(
            f"no estimator (--fresh-estimator: this run's, of {est_env.estimator.history_length} observations, "
            f"starts from initialisation; the source's: {old})"
        )
    elif est_env is not None and source.estimator is not None and source.estimation is not None:
        # variant and reward targets may differ (that is the point); what shapes the estimator must not,
        # but for a longer history, which the source's estimator widens to without changing its output
        variant, targets = source.estimation.variant, source.estimation.targets
        start, old_h, new_h = source.estimator, source.estimator.history_length, est_env.estimator.history_length
        if new_h > old_h and source.estimator.hidden_sizes == est_env.estimator.hidden_sizes:
            start = widened(source.estimator, new_h)
        check_compatible(start.metadata(variant, targets), est_env.estimator.metadata(variant, targets))
        try:
            est_env.estimator.load_state_dict(start.state_dict())
        except RuntimeError as e:
            raise SystemExit(f"--warm-start: the estimators of {run_dir} and of this run differ: {e}") from e
        widening = ""
        if start is not source.estimator:
            widening = f", widened from {old_h} to {new_h} observations (the older ones weighed 0)"
        taken.append(f"estimator weights ({source.estimation.variant} estimator{widening})")
    elif est_env is not None:
        taken.append("no estimator (the source run has none; this run's starts fresh)")
    summary = (
        f"from {run_dir} ({source.env_id}, {source.model_path.name}, {source.model.num_timesteps:,} steps): took "
        + "; ".join(taken)
        + ". Fresh: step count 0, learning-rate schedule, PPO and estimator optimiser state."
    )
    return {
        "source_run": shown_path(run_dir),
        "source_env_id": source.env_id,
        "source_model": shown_path(source.model_path),
        "source_timesteps": int(source.model.num_timesteps),
        "taken": taken,
        "summary": summary,
    }
