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
the bounded form of Section 2.1 (``form="exp"``) is ``r_est = c · exp(−Σ_p ((e_p − ê_p)/s_p)² / σ)``.
Like every task term it is multiplied by dt and joins the task's reward combination by the sign
of its value (the squared form is negative, so it goes inside walk-these-ways' exp(Σ negative / 0.02)).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asmp_envs.estimation.estimator import ESTIMATE_NAMES, OUTPUT_NAMES, TARGET_SCALES, Estimator
from asmp_envs.tasks.locomotion import combine_rewards

VARIANTS = ("nose", "passive", "active", "oracle")
TARGETABLE = ("friction", "roughness")
REWARD_FORMS = ("squared", "exp")


@dataclass(frozen=True)
class EstimationConfig:
    variant: str = "active"
    targets: tuple[str, ...] = ("friction",)
    history_length: int = 30
    reward_scale: float = -0.3
    reward_form: str = "squared"
    reward_sigma: float = 1.0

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

    @classmethod
    def from_kwargs(cls, kwargs: dict) -> EstimationConfig:
        """From an env id's estimation kwargs (JSON lists allowed for ``targets``)."""
        return cls(**{k: tuple(v) if k == "targets" else v for k, v in kwargs.items()})

    @property
    def observes_estimate(self) -> bool:
        return self.variant in ("passive", "active", "oracle")

    @property
    def rewarded(self) -> bool:
        return self.variant == "active"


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


def estimation_reward(err: np.ndarray, cfg: EstimationConfig) -> np.ndarray:
    """The unscaled-by-dt estimation reward of ``err`` (normalised squared error)."""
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
        self.history: np.ndarray | None = None
        self.estimate = np.zeros((num_envs, len(OUTPUT_NAMES)))

    def reset(self, ids: np.ndarray, obs: np.ndarray) -> None:
        """Fill the history of robots ``ids`` with their first observation and estimate."""
        if self.history is None:
            self.history = np.zeros((self.num_envs, self.cfg.history_length, obs.shape[-1]), np.float32)
        self.history[ids] = obs[:, None, :]
        self.estimate[ids] = self.estimator.predict(self.history[ids])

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
        if recorder is not None:
            recorder.record(self.history, target, info["diverged"])
        truth, terminal = target, None
        if len(ended):
            terminal = self.policy_obs(final[ended], est[ended], target[ended])
            self.reset(ended, obs[ended])
            if self.cfg.variant == "oracle":  # the reset robots' parameters, not the ended episodes'
                truth = target.copy()
                truth[ended] = targets_from_info(task.reset_info(ended))
        return self.policy_obs(obs, truth=truth), total, terminal, ended

    def policy_obs(self, obs: np.ndarray, estimate: np.ndarray | None = None, truth: np.ndarray | None = None):
        """The policy's observation: ``obs`` plus ê (or, for ``oracle``, the true ``truth``)."""
        if not self.cfg.observes_estimate:
            return obs
        est = self.estimate if estimate is None else estimate
        if self.cfg.variant == "oracle":
            if truth is None:
                raise ValueError("the oracle variant needs the true parameters")
            est = truth
        return np.concatenate([obs, est[:, : len(ESTIMATE_NAMES)]], axis=1)

    def score(
        self, info: dict[str, np.ndarray], task_cfg, dt: float
    ) -> tuple[np.ndarray, np.ndarray, dict[str, np.ndarray]]:
        """Targets, the reward with the estimation term combined in, and the info additions."""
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
        r_est = estimation_reward(err, self.cfg) * dt
        extra["reward_estimation"] = r_est
        scaled = {k[len("reward_") :]: v for k, v in info.items() if k.startswith("reward_")}
        scaled["estimation"] = r_est
        total = combine_rewards(scaled, task_cfg.reward_combination, task_cfg.negative_reward_sigma)
        return target, total, extra
