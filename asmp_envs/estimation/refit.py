"""Data informativeness: a fresh estimator fitted on a frozen policy's rollouts, then scored.

The policy's per-step observations are stored and histories built from them on demand (stored
histories would be gigabytes). A variant is then judged by what its behaviour reveals, not by
how well its concurrent estimator trained.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch
from tqdm import tqdm

from asmp_envs.estimation.estimator import Estimator
from asmp_envs.estimation.metrics import estimate_scores
from asmp_envs.estimation.rollouts import Rollout


class Histories:
    """(history, target) pairs built on demand from the rollouts' per-step observations."""

    def __init__(self, rollouts: list[Rollout], h: int, robots: np.ndarray, stride: int) -> None:
        self.h = h
        self.obs = [torch.from_numpy(r.obs) for r in rollouts]
        self.target = [torch.from_numpy(r.target) for r in rollouts]
        idx = []
        for c, r in enumerate(rollouts):
            keep = r.valid.copy()  # valid steps have h observations of the first episode behind them
            keep[np.arange(len(keep)) % stride != 0] = False
            keep[:, ~np.isin(np.arange(keep.shape[1]), robots)] = False
            t, i = np.nonzero(keep)
            idx.append(np.stack([np.full(len(t), c), t, i], axis=1))
        self.index = torch.from_numpy(np.concatenate(idx)).long()
        self.offsets = torch.arange(-h + 1, 1)

    def __len__(self) -> int:
        return len(self.index)

    def batch(self, rows: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        idx = self.index[rows]
        hists, targets = [], []
        for c in idx[:, 0].unique():
            sel = idx[idx[:, 0] == c]
            t, i = sel[:, 1], sel[:, 2]
            hists.append(self.obs[int(c)][t[:, None] + self.offsets, i[:, None]])
            targets.append(self.target[int(c)][t, i])
        return torch.cat(hists), torch.cat(targets)

    def all(self, chunk: int = 8192):
        for start in range(0, len(self), chunk):
            yield self.batch(torch.arange(start, min(start + chunk, len(self))))


def predict_histories(estimator: Estimator, data: Histories) -> tuple[np.ndarray, np.ndarray]:
    """(prediction, target) in physical units for every pair of ``data``."""
    preds, targets = [], []
    with torch.no_grad():
        for hist, target in data.all():
            preds.append((estimator(hist) * estimator.target_scale).numpy())
            targets.append(target.numpy())
    return np.concatenate(preds), np.concatenate(targets)


def refit(
    rollouts: list[Rollout],
    history_length: int,
    hidden_sizes: tuple[int, ...],
    stride: int = 4,
    max_epochs: int = 30,
    batch_size: int = 1024,
    learning_rate: float = 1e-3,
    max_grad_norm: float = 1.0,
    lr_schedule: str = "cosine",
    seed: int = 0,
    show_progress: bool = True,
    fit_on: list[Rollout] | None = None,
) -> dict[str, Any]:
    """Fit a fresh estimator on the frozen policy's data; score it on held-out robots.

    Robots ``i % 5 == 0`` are held out for the score, ``i % 5 == 1`` pick the epoch whose weights
    are scored (the lowest validation loss), the rest train. Every ``stride``-th valid step is used.
    ``fit_on``: other rollouts of the same policy to train and validate on (split alike), the score
    still on ``rollouts``' held-out robots. The grid's constant worlds have 12 μ values, the same for
    the held-out robots as for the training ones, so a refit on them may learn that support; fitted
    on rollouts with μ drawn from the continuous range (as the concurrent estimator trains), it
    cannot.

    The schedule is fixed so that two scorings of one agent agree: ``max_epochs`` epochs of Adam
    with the learning rate annealed from ``learning_rate`` to 0 on a cosine, and gradients clipped
    at ``max_grad_norm``. An earlier version stopped after 3 epochs without improvement at a
    constant learning rate: on two rollouts of the same agent that differed by 0.3 % its
    validation loss spiked (0.58 -> 1.08) and stopped at epoch 6 in one scoring and ran 40 in the
    other, and the refit friction loss came out 0.256 against 0.085. ``lr_schedule="constant"``
    keeps the learning rate, as the concurrent estimator's trainer does (for comparison).
    """
    if max_epochs < 1:
        raise ValueError(f"max_epochs must be >= 1, got {max_epochs}")
    if lr_schedule not in ("cosine", "constant"):
        raise ValueError(f"lr_schedule must be 'cosine' or 'constant', got {lr_schedule!r}")
    fit_rollouts = rollouts if fit_on is None else fit_on
    if not fit_rollouts:
        raise ValueError("fit_on must hold at least one rollout")
    fit_robots, robots = np.arange(fit_rollouts[0].obs.shape[1]), np.arange(rollouts[0].obs.shape[1])
    split = {
        "train": fit_robots[fit_robots % 5 >= 2],
        "val": fit_robots[fit_robots % 5 == 1],
        "test": robots[robots % 5 == 0],
    }
    data = {
        "train": Histories(fit_rollouts, history_length, split["train"], stride),
        "val": Histories(fit_rollouts, history_length, split["val"], stride),
        "test": Histories(rollouts, history_length, split["test"], stride),
    }
    gen = torch.Generator().manual_seed(seed)
    with torch.random.fork_rng():
        torch.manual_seed(seed)
        est = Estimator(history_length, hidden_sizes)
    opt = torch.optim.Adam(est.parameters(), lr=learning_rate)
    steps_per_epoch = -(-len(data["train"]) // batch_size)
    schedule: torch.optim.lr_scheduler.LRScheduler = (
        torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=max(max_epochs * steps_per_epoch, 1))
        if lr_schedule == "cosine"
        else torch.optim.lr_scheduler.LambdaLR(opt, lambda _: 1.0)
    )
    scale = est.target_scale

    def loss_on(d: Histories) -> float:
        est.eval()
        total, count = 0.0, 0
        with torch.no_grad():
            for hist, target in d.all():
                total += float(((est(hist) - target / scale) ** 2).sum(dim=1).sum())
                count += len(hist)
        return total / max(count, 1)

    best, curve = np.inf, []
    best_state: dict[str, torch.Tensor] = {}
    bar = tqdm(range(max_epochs), desc="refit", leave=False, disable=not show_progress)
    for _ in bar:
        est.train()
        order = torch.randperm(len(data["train"]), generator=gen)
        for start in range(0, len(order), batch_size):
            hist, target = data["train"].batch(order[start : start + batch_size])
            loss = ((est(hist) - target / scale) ** 2).mean(dim=0).sum()
            opt.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(est.parameters(), max_grad_norm)
            opt.step()
            schedule.step()
        val = loss_on(data["val"])
        curve.append(val)
        bar.set_postfix(val=f"{val:.4f}")
        if val < best:
            best = val
            best_state = {k: v.clone() for k, v in est.state_dict().items()}
    est.load_state_dict(best_state)
    est.eval()
    result: dict[str, Any] = {
        "epochs": len(curve),
        "best_epoch": int(np.argmin(curve)) + 1,
        "validation_curve": curve,
        "schedule": f"Adam, lr {learning_rate:g} "
        + (f"cosine-annealed to 0 over {max_epochs} epochs" if lr_schedule == "cosine" else "constant")
        + f", grad norm {max_grad_norm:g}",
        "samples": {k: len(v) for k, v in data.items()},
        "hidden_sizes": list(hidden_sizes),
        "history_length": history_length,
        "stride": stride,
        "fitted_on": [r.name for r in fit_rollouts] if fit_on is not None else "the scored rollouts' other robots",
    }
    for subset, rolls in (
        ("grid", [r for r in rollouts if r.name != "tiled"]),
        ("tiled", [r for r in rollouts if r.name == "tiled"]),
    ):
        if not rolls:
            continue
        scored = Histories(rolls, history_length, split["test"], 1)
        pred, targets = predict_histories(est, scored)
        # on a constant-μ world the target μ is the robot's μ
        mu = np.round(targets[:, 0].astype(float), 4) if subset == "grid" else None
        result[subset] = estimate_scores(pred, targets, mu)
        if subset == "grid":
            result["grid_worst_robots"] = worst_robots(rolls, scored.index.numpy(), pred[:, 0] - targets[:, 0])
    return result


def worst_robots(rollouts: list[Rollout], index: np.ndarray, error: np.ndarray, k: int = 5) -> list[dict[str, Any]]:
    """The ``k`` held-out robots with the largest share of the squared friction error: a mean over
    robots can be one robot's (a refit scored 0.108 where 230 of its 231 held-out robots gave 0.016)."""
    keys, inverse = np.unique(index[:, [0, 2]], axis=0, return_inverse=True)  # (rollout, robot) pairs
    sse = np.bincount(inverse.ravel(), weights=error.astype(float) ** 2, minlength=len(keys))
    steps = np.bincount(inverse.ravel(), minlength=len(keys))
    total = sse.sum() or 1.0  # an exact refit: every share 0
    out = []
    for j in np.argsort(-sse)[:k]:
        c, i = (int(x) for x in keys[j])
        r = rollouts[c]
        out.append({"world": r.name, "robot": i, "mu": float(r.robot_mu[i]), "roughness": float(r.robot_roughness[i]),
                    "fell": bool(r.fell[i]), "steps": int(steps[j]), "share_of_squared_error": float(sse[j] / total),
                    "mean_squared_error": float(sse[j] / steps[j])})  # fmt: skip
    return out
