"""Supervised training of the estimator on the data the policy collects, as an SB3 callback.

At every step ``EstimatorVecEnv`` hands (history, target) pairs to ``EstimatorTrainer``; at
every rollout end ``EstimatorCallback`` fits the estimator on them (robots whose index is a
multiple of ``heldout_every`` are held out and only scored), logs the train and held-out losses,
the estimation error and the mean of every reward term to TensorBoard, and writes estimator
checkpoints beside the model's. The policy gradient never reaches the estimator: its outputs
enter the policy's observation as numbers (θ' and θ of the paper are separate).
"""

from __future__ import annotations

import glob
import os
import re
from pathlib import Path
from typing import Any

import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper

from asmp_envs.estimation.estimator import (
    ESTIMATE_NAMES,
    OUTPUT_NAMES,
    Estimator,
    check_compatible,
    load_checkpoint,
    save_checkpoint,
)
from asmp_envs.estimation.wrappers import EstimatorVecEnv

ESTIMATOR_FILE = "estimator.pt"


class EstimatorTrainer:
    """Collects (history, target) pairs and fits the estimator by regression (MSE, normalised).

    The pairs of one rollout go into preallocated tensors (one copy per step, none at fit time);
    ``fit`` trains ``epochs`` passes over the training robots' pairs, scores the held-out ones
    and empties the buffer.
    """

    def __init__(
        self,
        estimator: Estimator,
        num_envs: int,
        learning_rate: float = 1e-3,
        epochs: int = 1,
        batch_size: int = 4096,
        heldout_every: int = 8,
        max_grad_norm: float = 1.0,
    ) -> None:
        self.estimator = estimator
        self.optimizer = torch.optim.Adam(estimator.parameters(), lr=learning_rate)
        self.epochs, self.batch_size = int(epochs), int(batch_size)
        self.max_grad_norm = max_grad_norm
        self.num_envs = num_envs
        self.heldout = np.zeros(num_envs, dtype=bool)
        if heldout_every > 0:
            self.heldout[::heldout_every] = True
        self.num_updates = 0
        self.num_samples = 0
        self._hist: torch.Tensor | None = None  # (capacity, H, D)
        self._target: torch.Tensor | None = None  # (capacity, 7)
        self._held = torch.zeros(0, dtype=torch.bool)
        self._valid = torch.zeros(0, dtype=torch.bool)
        self._size = 0

    def record(self, history: np.ndarray, target: np.ndarray, invalid: np.ndarray) -> None:
        n = len(history)
        if self._hist is None or self._size + n > len(self._hist):
            self._grow(self._size + n, history.shape[1:])
        sl = slice(self._size, self._size + n)
        self._hist[sl] = torch.from_numpy(history)
        self._target[sl] = torch.from_numpy(target.astype(np.float32))
        self._held[sl] = torch.from_numpy(self.heldout[:n])
        self._valid[sl] = torch.from_numpy(~invalid)
        self._size += n

    def _grow(self, needed: int, shape: tuple[int, ...]) -> None:
        capacity = max(needed, 2 * (len(self._hist) if self._hist is not None else 0))
        hist = torch.zeros((capacity, *shape), dtype=torch.float32)
        target = torch.zeros((capacity, len(OUTPUT_NAMES)), dtype=torch.float32)
        held = torch.zeros(capacity, dtype=torch.bool)
        valid = torch.zeros(capacity, dtype=torch.bool)
        if self._hist is not None and self._size:
            hist[: self._size] = self._hist[: self._size]
            target[: self._size] = self._target[: self._size]
            held[: self._size] = self._held[: self._size]
            valid[: self._size] = self._valid[: self._size]
        self._hist, self._target, self._held, self._valid = hist, target, held, valid

    def data(self) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(history, target, held-out mask) of the valid pairs recorded since the last fit."""
        keep = self._valid[: self._size]
        return self._hist[: self._size][keep], self._target[: self._size][keep], self._held[: self._size][keep]

    def _normalised_loss(self, hist: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
        pred = self.estimator(hist)
        return ((pred - target / self.estimator.target_scale) ** 2).mean(dim=0)  # per output

    def fit(self) -> dict[str, float]:
        """Train on everything recorded since the last call; return losses; clear the buffer."""
        if self._size == 0:
            return {}
        valid = self._valid[: self._size]
        train_idx = torch.nonzero(valid & ~self._held[: self._size]).squeeze(1)
        held_idx = torch.nonzero(valid & self._held[: self._size]).squeeze(1)
        stats: dict[str, float] = {}
        self.estimator.train()
        losses = []
        for _ in range(self.epochs):
            order = train_idx[torch.randperm(len(train_idx))]
            for start in range(0, len(order), self.batch_size):
                idx = order[start : start + self.batch_size]
                loss = self._normalised_loss(self._hist[idx], self._target[idx]).sum()
                self.optimizer.zero_grad(set_to_none=True)
                loss.backward()
                torch.nn.utils.clip_grad_norm_(self.estimator.parameters(), self.max_grad_norm)
                self.optimizer.step()
                losses.append(loss.item())
                self.num_updates += 1
        self.num_samples += len(train_idx)
        self.estimator.eval()
        if losses:
            stats["train_loss"] = float(np.mean(losses))
        if len(held_idx):
            with torch.no_grad():
                hist, target = self._hist[held_idx], self._target[held_idx]
                per_output = self._normalised_loss(hist, target)
                pred = self.estimator(hist) * self.estimator.target_scale
            stats["heldout_loss"] = float(per_output.sum())
            for i, name in enumerate(OUTPUT_NAMES):
                stats[f"heldout_mse_{name}"] = float(per_output[i])
            for i, name in enumerate(ESTIMATE_NAMES[:2]):
                stats[f"heldout_mae_{name}"] = float((pred[:, i] - target[:, i]).abs().mean())
        self._size = 0
        return stats

    def state(self) -> dict[str, Any]:
        return {"num_updates": self.num_updates, "num_samples": self.num_samples}

    def load(self, ckpt: dict[str, Any]) -> None:
        self.estimator.load_state_dict(ckpt["state_dict"])
        if ckpt.get("optimizer"):
            self.optimizer.load_state_dict(ckpt["optimizer"])
        self.num_updates = int(ckpt.get("extra", {}).get("num_updates", 0))
        self.num_samples = int(ckpt.get("extra", {}).get("num_samples", 0))


def find_estimator_env(env: VecEnv) -> EstimatorVecEnv:
    while not isinstance(env, EstimatorVecEnv):
        if not isinstance(env, VecEnvWrapper):
            raise TypeError("the training env has no EstimatorVecEnv: use an ASMP-Go1-* id")
        env = env.venv
    return env


def run_folder(env: VecEnv) -> str:
    """Where the env's monitor writes (rl-zoo3's run folder, via zoo.hooks), else the cwd."""
    while True:
        writer = getattr(env, "results_writer", None)
        if writer is not None:
            return os.path.dirname(writer.file_handler.name)
        if not isinstance(env, VecEnvWrapper):
            return "."
        env = env.venv


def estimator_checkpoint_for(agent_path: str | Path) -> Path:
    """The estimator file that belongs to a model zip (final or ``rl_model_<N>_steps``)."""
    agent_path = Path(agent_path)
    m = re.match(r"rl_model_(\d+)_steps\.zip$", agent_path.name)
    if m:
        return agent_path.parent / f"estimator_{m.group(1)}_steps.pt"
    return agent_path.parent / ESTIMATOR_FILE


class EstimatorCallback(BaseCallback):
    """Trains the estimator at each rollout end; logs; saves ``estimator.pt`` in the run folder.

    ``save_freq`` (in calls of the callback, like rl-zoo3's checkpoint callback) also writes
    ``estimator_<N>_steps.pt`` beside ``rl_model_<N>_steps.zip``. ``resume_from`` (a model zip;
    the zoo sets it for ``-i``) restores the estimator and its optimiser state.
    """

    def __init__(
        self,
        learning_rate: float = 1e-3,
        epochs: int = 1,
        batch_size: int = 4096,
        heldout_every: int = 8,
        save_freq: int = 0,
        save_path: str | None = None,
        resume_from: str | None = None,
        verbose: int = 0,
    ) -> None:
        super().__init__(verbose)
        self.trainer_kwargs = dict(
            learning_rate=learning_rate,
            epochs=epochs,
            batch_size=batch_size,
            heldout_every=heldout_every,
        )
        self.save_freq = int(save_freq)
        self.save_path = save_path
        self.resume_from = resume_from
        self.trainer: EstimatorTrainer | None = None
        self._term_sums: dict[str, float] = {}
        self._term_count = 0

    def _init_callback(self) -> None:
        env = find_estimator_env(self.training_env)
        self.env = env
        self.trainer = EstimatorTrainer(env.estimator, env.num_envs, **self.trainer_kwargs)
        env.recorder = self.trainer
        if self.save_path is None:
            self.save_path = run_folder(self.training_env)
        if self.resume_from:
            path = estimator_checkpoint_for(self.resume_from)
            ckpt = load_checkpoint(path)
            check_compatible(ckpt["metadata"], env.estimator.metadata(env.cfg.variant, env.cfg.targets), path)
            self.trainer.load(ckpt)
            if self.verbose:
                print(f"Loaded estimator from {path} ({self.trainer.num_updates} updates)")

    def _on_step(self) -> bool:
        info = self.env.last_info
        for key, value in info.items():
            if key.startswith("reward_") or key == "estimation_error":
                self._term_sums[key] = self._term_sums.get(key, 0.0) + float(np.mean(value))
        self._term_count += 1
        if self.save_freq > 0 and self.n_calls % self.save_freq == 0:
            self.save(Path(self.save_path) / f"estimator_{self.num_timesteps}_steps.pt")
        return True

    def _on_rollout_end(self) -> None:
        stats = self.trainer.fit()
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


def latest_checkpoint(run_dir: str | Path) -> Path | None:
    """The newest ``rl_model_<N>_steps.zip`` of a run folder, or None."""
    zips = glob.glob(os.path.join(run_dir, "rl_model_*_steps.zip"))
    if not zips:
        return None
    return Path(max(zips, key=lambda p: int(re.search(r"_(\d+)_steps", p).group(1))))
