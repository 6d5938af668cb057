"""Concurrent estimation, batch-first: observation history, estimates, targets, the ASMP reward.

One implementation shared by the batched SB3 wrapper (training) and the single-env Gymnasium
wrapper (``gym.make("ASMP-Go1-Active-v0")``). Variants (the paper's Section 3):

* ``nose``: the policy does not observe ê and gets no estimation reward; the estimator is still
  trained alongside so that its error can be measured.
* ``passive``: the policy observes ê.
* ``active``: passive plus the estimation reward on the targeted parameters.
* ``oracle`` (an ablation, not in the paper): the policy observes the true e in place of ê,
  the upper bound of what Passive-SE could get from a perfect estimator.

Estimation reward (Appendix Table 1, the default ``form="squared"``):
``r_est = w · Σ_{p in targets} ((e_p − ê_p) / s_p)²`` with w = −0.3 and s_p the fixed target scale;
the bounded form of Section 2.1 (``form="exp"``) is ``r_est = c · exp(−Σ_p ((e_p − ê_p)/s_p)² / σ)``;
ours, ``form="log"``, is ``r_est = w · Σ_p log((e_p + o_p) / (ê_p + o_p))²``: a relative error, so that
missing μ = 3 by 10 % costs about what missing μ = 0.5 by 10 % does (the squared form pays most for the high
μ that a walking foot can hardly tell apart; o_p keeps the log finite at ê = 0 and on flat ground).
Like every task term it is multiplied by dt and joins the task's reward combination by the sign
of its value (the squared form is negative, so it goes inside walk-these-ways' exp(Σ negative / 0.02)).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from asmp_envs.estimation.estimator import ESTIMATE_NAMES, OUTPUT_NAMES, TARGET_SCALES, Estimator
from asmp_envs.tasks.locomotion import OBS_DIM, total_reward

VARIANTS = ("nose", "passive", "active", "oracle")
TARGETABLE = ("friction", "roughness")
REWARD_FORMS = ("squared", "exp", "log")
LOG_OFFSETS = {"friction": 0.1, "roughness": 0.01}  # o_p of the log form, in the target's units


@dataclass(frozen=True)
class EstimationConfig:
    variant: str = "active"
    targets: tuple[str, ...] = ("friction",)
    history_length: int = 30
    reward_scale: float = -0.3
    reward_form: str = "squared"
    reward_sigma: float = 1.0
    privileged_critic: bool = False  # append PRIVILEGED_NAMES for the value network only
    policy_history: int = 1  # how many of the last observations the policy sees (walk-these-ways: 30)

    def __post_init__(self) -> None:
        if self.variant not in VARIANTS:
            raise ValueError(f"variant must be one of {VARIANTS}, got {self.variant!r}")
        object.__setattr__(self, "targets", tuple(self.targets))
        bad = [t for t in self.targets if t not in TARGETABLE]
        if bad or (self.variant == "active" and not self.targets):
            raise ValueError(f"targets must be a non-empty subset of {TARGETABLE}, got {self.targets}")
        if self.history_length < 1:
            raise ValueError(f"history_length must be >= 1, got {self.history_length}")
        if self.reward_form not in REWARD_FORMS:
            raise ValueError(f"reward_form must be one of {REWARD_FORMS}, got {self.reward_form!r}")
        if self.reward_form == "exp" and not self.reward_sigma > 0:
            raise ValueError(f"reward_sigma must be > 0, got {self.reward_sigma}")
        if not 1 <= self.policy_history <= self.history_length:
            raise ValueError(
                f"policy_history must be in [1, history_length={self.history_length}], got {self.policy_history}"
            )
        object.__setattr__(self, "privileged_critic", bool(self.privileged_critic))

    @classmethod
    def from_kwargs(cls, kwargs: dict) -> EstimationConfig:
        """From an env id's estimation kwargs (JSON lists allowed for ``targets``)."""
        given: dict[str, Any] = {k: tuple(v) if k == "targets" else v for k, v in kwargs.items()}
        return cls(**given)

    @property
    def observes_estimate(self) -> bool:
        return self.variant in ("passive", "active", "oracle")

    @property
    def rewarded(self) -> bool:
        return self.variant == "active"

    @property
    def actor_obs_dim(self) -> int:
        """What the policy sees: ``policy_history`` observations, plus ê where it observes it."""
        return self.policy_history * OBS_DIM + (len(ESTIMATE_NAMES) if self.observes_estimate else 0)

    @property
    def obs_dim(self) -> int:
        """The env's observation: the policy's part, then the critic's privileged part."""
        return self.actor_obs_dim + (PRIVILEGED_DIM if self.privileged_critic else 0)


# What the privileged critic sees besides the policy's observation (asymmetric actor-critic, as in
# walk-these-ways and legged_gym): the true μ and roughness under each foot, the true trunk-frame
# velocity and the estimator's error e − ê on its five outputs.
PRIVILEGED_NAMES = (
    *(f"foot_friction_{leg}" for leg in ("FR", "FL", "RR", "RL")),
    *(f"foot_roughness_{leg}" for leg in ("FR", "FL", "RR", "RL")),
    "lin_vel_x", "lin_vel_y", "lin_vel_z",
    *(f"estimate_error_{name}" for name in ESTIMATE_NAMES),
)  # fmt: skip
PRIVILEGED_DIM = len(PRIVILEGED_NAMES)


def privileged_features(info: dict[str, np.ndarray], estimate: np.ndarray, target: np.ndarray) -> np.ndarray:
    """(N, PRIVILEGED_DIM) in ``PRIVILEGED_NAMES`` order; roughness in target-scale units."""
    k = len(ESTIMATE_NAMES)
    scale = np.array([TARGET_SCALES[n] for n in ESTIMATE_NAMES])
    return np.concatenate(
        [
            info["foot_friction"],
            info["foot_roughness"] / TARGET_SCALES["roughness"],
            info["base_lin_vel"],
            (target[:, :k] - estimate[:, :k]) / scale,
        ],
        axis=1,
    )


def targets_from_info(info: dict[str, np.ndarray]) -> np.ndarray:
    """(N, 7) physical targets in ``OUTPUT_NAMES`` order from a batched task info."""
    return np.concatenate(
        [
            info["terrain_friction"][:, None],
            info["terrain_roughness"][:, None],
            info["base_lin_vel"],
            info["displacement"],
        ],
        axis=1,
    )


def estimation_error(estimate: np.ndarray, target: np.ndarray, names: tuple[str, ...]) -> np.ndarray:
    """Σ over ``names`` of the squared error in normalised units, (N,)."""
    idx = [OUTPUT_NAMES.index(n) for n in names]
    scale = np.array([TARGET_SCALES[n] for n in names])
    return np.sum(((estimate[:, idx] - target[:, idx]) / scale) ** 2, axis=1)


def log_ratio_error(estimate: np.ndarray, target: np.ndarray, names: tuple[str, ...]) -> np.ndarray:
    """Σ over ``names`` of log((e + o) / (ê + o))², (N,); negative estimates count as 0."""
    idx = [OUTPUT_NAMES.index(n) for n in names]
    off = np.array([LOG_OFFSETS[n] for n in names])
    ratio = (np.maximum(target[:, idx], 0) + off) / (np.maximum(estimate[:, idx], 0) + off)
    return np.sum(np.log(ratio) ** 2, axis=1)


def estimation_reward(estimate: np.ndarray, target: np.ndarray, cfg: EstimationConfig) -> np.ndarray:
    """The unscaled-by-dt estimation reward of the targeted parameters, in ``cfg.reward_form``."""
    if cfg.reward_form == "log":
        return cfg.reward_scale * log_ratio_error(estimate, target, cfg.targets)
    err = estimation_error(estimate, target, cfg.targets)
    if cfg.reward_form == "squared":
        return cfg.reward_scale * err
    return cfg.reward_scale * np.exp(-err / cfg.reward_sigma)


class ConcurrentEstimation:
    """History buffers and estimates for N robots."""

    def __init__(self, num_envs: int, cfg: EstimationConfig, estimator: Estimator) -> None:
        if estimator.history_length != cfg.history_length:
            raise ValueError(f"estimator has history {estimator.history_length}, config needs {cfg.history_length}")
        self.cfg = cfg
        self.estimator = estimator
        self.num_envs = num_envs
        self.history = np.zeros((num_envs, cfg.history_length, OBS_DIM), np.float32)
        self.estimate = np.zeros((num_envs, len(OUTPUT_NAMES)))
        # Steps (this one included) for which each robot's μ and roughness targets have stayed as
        # they are, counted from its episode's start: the trainer can leave out the pairs whose
        # history began before a change (see ``EstimatorTrainer``'s ``settle_steps``).
        self.steps_unchanged = np.zeros(num_envs, dtype=np.int64)
        self._last_target = np.full((num_envs, 2), np.nan)

    def reset(self, ids: np.ndarray, obs: np.ndarray) -> None:
        """Fill the history of robots ``ids`` with their first observation and estimate."""
        self.history[ids] = obs[:, None, :]
        self.steps_unchanged[ids] = 0
        self._last_target[ids] = np.nan
        self.estimate[ids] = self.estimator.predict(self.history[ids])

    def reset_obs(self, obs: np.ndarray, info: dict[str, np.ndarray]) -> np.ndarray:
        """The env's observation of every robot right after a reset (``info`` from the reset)."""
        truth = targets_from_info(info)
        privileged = privileged_features(info, self.estimate, truth) if self.cfg.privileged_critic else None
        return self.policy_obs(obs, truth=truth, privileged=privileged)

    def push(self, obs: np.ndarray) -> np.ndarray:
        """Append one observation per robot; return and store the estimates (N, 7)."""
        self.history[:, :-1] = self.history[:, 1:]
        self.history[:, -1] = obs
        self.estimate = self.estimator.predict(self.history)
        return self.estimate

    def step(self, obs: np.ndarray, done: np.ndarray, info: dict[str, np.ndarray], task, recorder=None):
        """Follow one batched task step (same-step autoreset); ``info`` gains the estimates.

        Returns the policy observations, the reward with the estimation term combined in (None
        when the variant is not rewarded), the policy observations that ended the episodes of
        the robots in ``ended``, and ``ended``. ``recorder`` (an ``EstimatorTrainer``) gets the
        step's (history, target) pairs.
        """
        ended = np.flatnonzero(done)
        final = obs.copy()
        if len(ended):
            final[ended] = info["final_obs"][ended]
        est = self.push(final)
        target, total, extra = self.score(info, task.cfg, task.dt)
        if total is not None:
            total[info["diverged"]] = 0.0
        info.update(extra)
        changed = np.any(target[:, :2] != self._last_target, axis=1)  # NaN after a reset: changed
        self.steps_unchanged = np.where(changed, 1, self.steps_unchanged + 1)
        self._last_target = target[:, :2].copy()
        if recorder is not None:
            recorder.record(self.history, target, info["diverged"], self.steps_unchanged)
        truth, terminal = target, None
        privileged = privileged_features(info, est, target) if self.cfg.privileged_critic else None
        if len(ended):
            end_priv = privileged[ended] if privileged is not None else None
            terminal = self.policy_obs(
                final[ended], est[ended], target[ended], end_priv, history=self.history[ended].copy()
            )
            self.reset(ended, obs[ended])
            if self.cfg.variant == "oracle" or privileged is not None:  # the reset robots' own parameters
                reset_info = task.reset_info(ended)
                truth = target.copy()
                truth[ended] = targets_from_info(reset_info)
                if privileged is not None:
                    privileged = privileged.copy()
                    privileged[ended] = privileged_features(reset_info, self.estimate[ended], truth[ended])
        return self.policy_obs(obs, truth=truth, privileged=privileged), total, terminal, ended

    def policy_obs(
        self,
        obs: np.ndarray,
        estimate: np.ndarray | None = None,
        truth: np.ndarray | None = None,
        privileged: np.ndarray | None = None,
        history: np.ndarray | None = None,
    ) -> np.ndarray:
        """The env's observation for the rows of ``obs``: the policy's part (the last
        ``policy_history`` observations, ê or for ``oracle`` the true ``truth``), then, with a
        privileged critic, ``privileged``. ``history`` defaults to the stored one (all robots)."""
        cfg = self.cfg
        parts = [obs]
        if cfg.policy_history > 1:
            hist = self.history if history is None else history
            parts = [hist[:, -cfg.policy_history :].reshape(len(hist), -1).astype(np.float64)]
        if cfg.observes_estimate:
            est = self.estimate if estimate is None else estimate
            if cfg.variant == "oracle":
                if truth is None:
                    raise ValueError("the oracle variant needs the true parameters")
                est = truth
            parts.append(est[:, : len(ESTIMATE_NAMES)])
        if cfg.privileged_critic:
            if privileged is None:
                raise ValueError("a privileged critic needs the privileged features")
            parts.append(privileged)
        return np.concatenate(parts, axis=1) if len(parts) > 1 else parts[0]

    def score(
        self, info: dict[str, np.ndarray], task_cfg, dt: float
    ) -> tuple[np.ndarray, np.ndarray | None, dict[str, np.ndarray]]:
        """Targets, the reward with the estimation term combined in (None when the variant is not
        rewarded), and the info additions."""
        target = targets_from_info(info)
        err_all = estimation_error(self.estimate, target, ESTIMATE_NAMES)
        err = estimation_error(self.estimate, target, self.cfg.targets or ("friction",))
        extra = {
            "estimate": self.estimate.copy(),
            "estimation_target": target,
            "estimation_error": err,
            "estimation_error_all": err_all,
        }
        if not self.cfg.rewarded:
            return target, None, extra
        r_est = estimation_reward(self.estimate, target, self.cfg) * dt
        extra["reward_estimation"] = r_est
        scaled = {k[len("reward_") :]: v for k, v in info.items() if k.startswith("reward_")}
        scaled["estimation"] = r_est
        total = total_reward(scaled, info["fell"], task_cfg)
        return target, total, extra
