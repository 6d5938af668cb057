"""Supervised training of the estimator on the data the policy collects, as an SB3 callback.

At every step ``EstimatorVecEnv`` hands (history, target) pairs to ``EstimatorTrainer``; at
every rollout end ``EstimatorCallback`` fits the estimator on them (robots whose index is a
multiple of ``heldout_every`` are held out and only scored), logs the train and held-out losses,
the estimation error and the mean of every reward term to TensorBoard, and writes estimator
checkpoints beside the model's. The policy gradient never reaches the estimator: its outputs
enter the policy's observation as numbers (θ' and θ of the paper are separate).
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper

from asmp_envs.checkpoints import ESTIMATOR_FILE, estimator_checkpoint_for
from asmp_envs.estimation.estimator import (
    ESTIMATE_NAMES,
    OUTPUT_NAMES,
    Estimator,
    check_compatible,
    load_checkpoint,
    save_checkpoint,
)
from asmp_envs.estimation.wrappers import EstimatorVecEnv


def regression_metrics(pred: torch.Tensor, target: torch.Tensor) -> dict[str, float]:
    """Per output: MSE in physical units, MSE / Var(target) and R² = 1 − that, on one data set."""
    mse = ((pred - target) ** 2).mean(dim=0)
    var = target.var(dim=0, unbiased=False).clamp_min(1e-12)
    stats: dict[str, float] = {}
    for i, name in enumerate(OUTPUT_NAMES):
        stats[f"mse_{name}"] = float(mse[i])
        stats[f"nmse_{name}"] = float(mse[i] / var[i])
        stats[f"r2_{name}"] = float(1 - mse[i] / var[i])
    return stats


class EstimatorTrainer:
    """Collects (history, target) pairs and fits the estimator by regression (MSE, normalised).

    Pairs go into a ring buffer that holds the last ``replay_rollouts`` rollouts (preallocated at
    the first rollout's size; one copy per step, none at fit time). Each ``fit`` (once per
    rollout) takes ``updates_per_rollout`` Adam steps on minibatches of ``batch_size`` drawn
    uniformly from the training robots' pairs in the buffer, then scores the newest rollout's
    held-out robots (never trained on). Why a replay and many small steps: the offline fit on a
    walking policy's data (410k pairs of the Passive-SE policy on tiles at 1 m/s, Adam 1e-3, batches
    of 1024) reached held-out R² 0.62 on roughness and 0.34 on friction only after ~40 epochs,
    ~10k steps, where the concurrent estimator had −0.03 and 0.06; one epoch
    over each rollout gave ~5 steps per rollout, ~1.4k in a 6M-step run.

    ``settle_steps`` > 0 trains only on pairs whose μ and roughness targets have stayed the same
    for at least that many steps (the history's length: every observation in it felt the target).
    Where μ is redrawn within the episode, a history that straddles the change looks like the old
    μ but is labelled with the new one; a regression fitted on such pairs shrinks every estimate
    towards the mean. Held-out robots are scored on all their pairs, as they are used.
    """

    def __init__(
        self,
        estimator: Estimator,
        num_envs: int,
        learning_rate: float = 1e-3,
        updates_per_rollout: int = 32,
        batch_size: int = 1024,
        replay_rollouts: int = 4,
        heldout_every: int = 8,
        max_grad_norm: float = 1.0,
        settle_steps: int = 0,
        seed: int = 0,
    ) -> None:
        if updates_per_rollout < 0 or batch_size < 1 or replay_rollouts < 1 or settle_steps < 0:
            raise ValueError(
                "updates_per_rollout >= 0, batch_size >= 1, replay_rollouts >= 1 and settle_steps >= 0 are required"
            )
        self.settle_steps = int(settle_steps)
        self.estimator = estimator
        self.optimizer = torch.optim.Adam(estimator.parameters(), lr=learning_rate)
        self.updates_per_rollout, self.batch_size = int(updates_per_rollout), int(batch_size)
        self.replay_rollouts = int(replay_rollouts)
        self.max_grad_norm = max_grad_norm
        self.num_envs = num_envs
        self.heldout = np.zeros(num_envs, dtype=bool)
        if heldout_every > 0:
            self.heldout[::heldout_every] = True
        self.num_updates = 0
        self.num_samples = 0
        self.last_stats: dict[str, float] = {}
        self.generator = torch.Generator().manual_seed(seed)
        self._hist = torch.zeros((0, 0, 0))  # (capacity, H, D), a ring; allocated by the first rollout
        self._target = torch.zeros((0, len(OUTPUT_NAMES)))  # (capacity, 7)
        self._train = torch.zeros(0, dtype=torch.bool)  # valid and not held out
        self._held_mask = torch.zeros(0, dtype=torch.bool)  # valid and held out
        self._pos = 0  # next write position
        self._filled = 0  # slots holding data
        self._rollout_start = 0  # write position at the start of the current rollout
        self._rollout_size = 0  # pairs recorded since the last fit
        self._rollout_capacity = 0  # set by the first rollout

    def record(
        self, history: np.ndarray, target: np.ndarray, invalid: np.ndarray, steps_unchanged: np.ndarray | None = None
    ) -> None:
        """One step's pairs; ``steps_unchanged`` (N,): for how many steps each robot's μ and
        roughness targets have been what they are (needed when ``settle_steps`` > 0)."""
        n = len(history)
        train = ~invalid & ~self.heldout[:n]
        if self.settle_steps:
            if steps_unchanged is None:
                raise ValueError("settle_steps > 0 needs steps_unchanged for every recorded step")
            train &= np.asarray(steps_unchanged) >= self.settle_steps
        if self._rollout_capacity == 0:  # first rollout: grow until its first fit fixes the size
            self._append_growing(history, target, invalid, train)
            return
        if self._rollout_size + n > self._rollout_capacity:  # a longer rollout than the first
            raise RuntimeError("rollouts must not grow after the first one; call fit() once per rollout")
        idx = (self._pos + torch.arange(n)) % len(self._hist)
        self._hist[idx] = torch.from_numpy(history)
        self._target[idx] = torch.from_numpy(target.astype(np.float32))
        self._train[idx] = torch.from_numpy(train)
        self._held_mask[idx] = torch.from_numpy(~invalid & self.heldout[:n])
        self._pos = int((self._pos + n) % len(self._hist))
        self._filled = min(self._filled + n, len(self._hist))
        self._rollout_size += n

    def _append_growing(self, history: np.ndarray, target: np.ndarray, invalid: np.ndarray, train: np.ndarray) -> None:
        n = len(history)
        size = self._rollout_size
        if size + n > len(self._hist):
            capacity = max(size + n, 2 * len(self._hist))
            self._allocate(capacity, history.shape[1:], keep=size)
        sl = slice(size, size + n)
        self._hist[sl] = torch.from_numpy(history)
        self._target[sl] = torch.from_numpy(target.astype(np.float32))
        self._train[sl] = torch.from_numpy(train)
        self._held_mask[sl] = torch.from_numpy(~invalid & self.heldout[:n])
        self._rollout_size += n
        self._filled = self._pos = self._rollout_size

    def _fix_capacity(self) -> None:
        """After the first rollout: a ring of ``replay_rollouts`` rollouts of its size."""
        r = self._rollout_size
        capacity = r * self.replay_rollouts
        self._allocate(capacity, self._hist.shape[1:], keep=r)
        self._rollout_capacity = r
        self._pos = r % capacity
        self._filled = r

    def _allocate(self, capacity: int, shape: tuple[int, ...], keep: int) -> None:
        """New buffers of ``capacity`` pairs holding the first ``keep`` pairs of the old ones."""
        hist = torch.zeros((capacity, *shape), dtype=torch.float32)
        tgt = torch.zeros((capacity, len(OUTPUT_NAMES)), dtype=torch.float32)
        train = torch.zeros(capacity, dtype=torch.bool)
        held = torch.zeros(capacity, dtype=torch.bool)
        if keep:
            hist[:keep], tgt[:keep] = self._hist[:keep], self._target[:keep]
            train[:keep], held[:keep] = self._train[:keep], self._held_mask[:keep]
        self._hist, self._target, self._train, self._held_mask = hist, tgt, train, held

    def _normalised_loss(self, hist: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
        pred = self.estimator(hist)
        return ((pred - target / self.estimator.target_scale) ** 2).mean(dim=0)  # per output

    def newest_rollout(self) -> torch.Tensor:
        """Ring indices of the pairs recorded since the last fit."""
        return (self._rollout_start + torch.arange(self._rollout_size)) % max(len(self._hist), 1)

    def rollout_data(self) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(history, target, held-out mask) of the valid pairs recorded since the last fit."""
        idx = self.newest_rollout()
        keep = self._train[idx] | self._held_mask[idx]
        idx = idx[keep]
        return self._hist[idx], self._target[idx], self._held_mask[idx]

    @property
    def replay_size(self) -> int:
        return self._filled

    def fit(self) -> dict[str, float]:
        """Train on the replay after one rollout; return losses and held-out metrics."""
        if self._rollout_size == 0:
            return {}
        if self._rollout_capacity == 0:
            self._fix_capacity()
        newest = self.newest_rollout()
        train_idx = torch.nonzero(self._train[: self._filled]).squeeze(1)
        held_idx = newest[self._held_mask[newest]]
        stats: dict[str, float] = {}
        self.estimator.train()
        losses = []
        if len(train_idx):
            for _ in range(self.updates_per_rollout):
                pick = torch.randint(len(train_idx), (min(self.batch_size, len(train_idx)),), generator=self.generator)
                idx = train_idx[pick]
                loss = self._normalised_loss(self._hist[idx], self._target[idx]).sum()
                self.optimizer.zero_grad(set_to_none=True)
                loss.backward()
                torch.nn.utils.clip_grad_norm_(self.estimator.parameters(), self.max_grad_norm)
                self.optimizer.step()
                losses.append(loss.item())
                self.num_updates += 1
        self.num_samples += int(self._train[newest].sum())
        self.estimator.eval()
        if losses:
            stats["train_loss"] = float(np.mean(losses))
        if len(held_idx):
            with torch.no_grad():
                hist, target = self._hist[held_idx], self._target[held_idx]
                stats["heldout_loss"] = float(self._normalised_loss(hist, target).sum())
                pred = self.estimator(hist) * self.estimator.target_scale
            stats.update({f"heldout_{k}": v for k, v in regression_metrics(pred, target).items()})
            for i, name in enumerate(ESTIMATE_NAMES[:2]):
                stats[f"heldout_mae_{name}"] = float((pred[:, i] - target[:, i]).abs().mean())
        self._rollout_start = self._pos
        self._rollout_size = 0
        self.last_stats = stats
        return stats

    def state(self) -> dict[str, Any]:
        return {"num_updates": self.num_updates, "num_samples": self.num_samples}

    def load(self, ckpt: dict[str, Any]) -> None:
        self.estimator.load_state_dict(ckpt["state_dict"])
        if ckpt.get("optimizer"):
            self.optimizer.load_state_dict(ckpt["optimizer"])
        self.num_updates = int(ckpt.get("extra", {}).get("num_updates", 0))
        self.num_samples = int(ckpt.get("extra", {}).get("num_samples", 0))


def has_estimator_env(env: VecEnv) -> bool:
    while isinstance(env, VecEnvWrapper):
        if isinstance(env, EstimatorVecEnv):
            return True
        env = env.venv
    return False


def find_estimator_env(env: VecEnv) -> EstimatorVecEnv:
    while not isinstance(env, EstimatorVecEnv):
        if not isinstance(env, VecEnvWrapper):
            raise TypeError("the training env has no EstimatorVecEnv: use an ASMP-Go1-* id")
        env = env.venv
    return env


def run_folder(env: VecEnv) -> str | None:
    """Where the env's monitor writes (rl-zoo3's run folder, via zoo.hooks), else None."""
    while True:
        writer = getattr(env, "results_writer", None)
        if writer is not None:
            return os.path.dirname(writer.file_handler.name) or "."
        if not isinstance(env, VecEnvWrapper):
            return None
        env = env.venv


ESTIMATOR_LR_SCHEDULES = ("constant", "linear")


class EstimatorCallback(BaseCallback):
    """Trains the estimator at each rollout end; logs; saves ``estimator.pt`` in the run folder.

    ``save_freq`` (in calls of the callback, like rl-zoo3's checkpoint callback) also writes
    ``estimator_<N>_steps.pt`` beside ``rl_model_<N>_steps.zip``. ``resume_from`` (a model zip;
    the zoo sets it for ``-i``) restores the estimator and its optimiser state.
    ``learning_rate_schedule``: ``"constant"``, or ``"linear"``, which decays the estimator's Adam
    step size from ``learning_rate`` to 0 over this ``learn`` call's steps (as PPO's ``lin_1e-3``
    does the policy's), so that the estimator a run ends with is not the last of a noisy walk.
    """

    def __init__(
        self,
        learning_rate: float = 1e-3,
        updates_per_rollout: int = 32,
        batch_size: int = 1024,
        replay_rollouts: int = 4,
        heldout_every: int = 8,
        save_freq: int = 0,
        save_path: str | None = None,
        resume_from: str | None = None,
        learning_rate_schedule: str = "constant",
        settle_steps: int = 0,
        verbose: int = 0,
    ) -> None:
        super().__init__(verbose)
        if learning_rate_schedule not in ESTIMATOR_LR_SCHEDULES:
            raise ValueError(f"learning_rate_schedule is 'constant' or 'linear', got {learning_rate_schedule!r}")
        self.learning_rate = float(learning_rate)
        self.learning_rate_schedule = learning_rate_schedule
        self._steps_span = (0, 0)  # (first, last) env step of this learn call, set at its start
        self.trainer_kwargs: dict[str, Any] = dict(
            learning_rate=learning_rate,
            updates_per_rollout=updates_per_rollout,
            batch_size=batch_size,
            replay_rollouts=replay_rollouts,
            heldout_every=heldout_every,
            settle_steps=settle_steps,
        )
        self.save_freq = int(save_freq)
        self.save_path = save_path
        self.resume_from = resume_from
        self.trainer: EstimatorTrainer  # made by _init_callback, when the env is known
        self._term_sums: dict[str, float] = {}
        self._term_count = 0

    def _init_callback(self) -> None:
        env = find_estimator_env(self.training_env)
        self.env = env
        self.trainer = EstimatorTrainer(env.estimator, env.num_envs, **self.trainer_kwargs)
        env.recorder = self.trainer
        if self.save_path is None:
            self.save_path = run_folder(self.training_env)
        if self.save_path is None:  # never the current folder: a stray estimator.pt helps nobody
            warnings.warn(
                "EstimatorCallback: no save_path and no run folder (no Monitor in the env): the estimator "
                "is trained but not written to disk; pass save_path to keep it",
                stacklevel=2,
            )
        if self.resume_from:
            path = estimator_checkpoint_for(self.resume_from)
            ckpt = load_checkpoint(path)
            check_compatible(ckpt["metadata"], env.estimator.metadata(env.cfg.variant, env.cfg.targets), path)
            self.trainer.load(ckpt)
            if self.verbose:
                print(f"Loaded estimator from {path} ({self.trainer.num_updates} updates)")

    def _on_training_start(self) -> None:
        # total_timesteps already counts the steps before this call where learn continues a count
        self._steps_span = (self.num_timesteps, int(self.locals.get("total_timesteps", self.num_timesteps)))

    def current_learning_rate(self) -> float:
        first, last = self._steps_span
        if self.learning_rate_schedule == "constant" or last <= first:
            return self.learning_rate
        return self.learning_rate * max(0.0, (last - self.num_timesteps) / (last - first))

    def _on_step(self) -> bool:
        info = self.env.last_info
        for key, value in info.items():
            if key.startswith("reward_") or key == "estimation_error":
                self._term_sums[key] = self._term_sums.get(key, 0.0) + float(np.mean(value))
        self._term_count += 1
        if self.save_path is not None and self.save_freq > 0 and self.n_calls % self.save_freq == 0:
            self.save(Path(self.save_path) / f"estimator_{self.num_timesteps}_steps.pt")
        return True

    def _on_rollout_end(self) -> None:
        lr = self.current_learning_rate()
        for group in self.trainer.optimizer.param_groups:
            group["lr"] = lr
        stats = self.trainer.fit()
        self.logger.record("estimator/learning_rate", lr)
        for key, value in stats.items():
            self.logger.record(f"estimator/{key}", value)
        self.logger.record("estimator/num_updates", self.trainer.num_updates)
        for key, total in self._term_sums.items():
            name = key[len("reward_") :] if key.startswith("reward_") else key
            prefix = "reward" if key.startswith("reward_") else "estimator"
            self.logger.record(f"{prefix}/{name}", total / max(self._term_count, 1))
        self.logger.record("env/num_diverged", int(self.env.last_info["num_diverged"][0]))
        self._term_sums, self._term_count = {}, 0

    def _on_training_end(self) -> None:
        if self.save_path is not None:
            self.save(Path(self.save_path) / ESTIMATOR_FILE)

    def save(self, path: Path) -> None:
        env = self.env
        save_checkpoint(
            path,
            env.estimator,
            env.cfg.variant,
            env.cfg.targets,
            self.trainer.optimizer,
            self.trainer.state(),
        )
