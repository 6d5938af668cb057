"""Scores of the grid rollouts: the estimator's losses, and the behaviour measures.

Units: friction loss, the mean squared error of the μ estimate; roughness loss, in
(m / 0.02)², the estimator's normalised units; torque penalty ``TORQUE_CONVENTION``; foot slip,
the mean horizontal speed (m/s) of the feet in contact; rank correlation, Spearman's ρ between
estimated and true μ over the constant-μ grid.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

from asmp_envs.estimation.estimator import TARGET_SCALES
from asmp_envs.estimation.rollouts import EvaluationGrid, Rollout
from asmp_envs.estimation.training import regression_metrics
from asmp_envs.tasks.config import DEFAULT_REWARD_SCALES

TORQUE_CONVENTION = "-1e-4 * sum_t sum_j tau_j^2 * dt over a 20 s episode (Appendix Table 1's torque term)"
HIST_EDGES = {"friction": np.linspace(-3, 3, 61), "roughness": np.linspace(-0.05, 0.05, 51)}


def spearman(a: np.ndarray, b: np.ndarray) -> float:
    def ranks(x: np.ndarray) -> np.ndarray:  # average ranks (ties share theirs)
        order = np.argsort(x, kind="mergesort")
        r = np.empty(len(x))
        r[order] = np.arange(len(x))
        _, inv, counts = np.unique(x, return_inverse=True, return_counts=True)
        sums = np.bincount(inv, weights=r)
        return (sums / counts)[inv]

    ra, rb = ranks(a), ranks(b)
    return float(np.corrcoef(ra, rb)[0, 1])


def losses(pred: np.ndarray, target: np.ndarray) -> dict[str, float]:
    """Friction loss (μ²), roughness loss ((m / 0.02)²) and the R² of every output."""
    m = regression_metrics(torch.as_tensor(pred), torch.as_tensor(target))
    out = {
        "friction_loss": float(np.mean((pred[:, 0] - target[:, 0]) ** 2)),
        "roughness_loss": float(np.mean(((pred[:, 1] - target[:, 1]) / TARGET_SCALES["roughness"]) ** 2)),
    }
    out.update({k: v for k, v in m.items() if k.startswith(("r2_", "nmse_"))})
    return out


def per_mu(mu: np.ndarray, est: np.ndarray, frictions: tuple[float, ...]) -> list[dict[str, float]]:
    rows = []
    for m in frictions:
        sel = np.isclose(mu, m)
        if sel.any():
            e = est[sel]
            rows.append({"mu": m, "count": int(sel.sum()), "mean_estimate": float(e.mean()),
                         "std_estimate": float(e.std()), "mse": float(np.mean((e - m) ** 2))})  # fmt: skip
    return rows


def falls_by_condition(rolls: list[Rollout], grid: EvaluationGrid) -> list[dict[str, Any]]:
    """Where the robots fell: μ, roughness, count and fall times (s) of every condition with a fall."""
    dt = grid.seconds / max(rolls[0].alive.shape[0], 1)
    rows = []
    for r in rolls:
        for m in grid.frictions:
            sel = r.fell & np.isclose(r.robot_mu, m)
            if sel.any():
                times = r.alive[:, sel].sum(axis=0) * dt  # a robot is alive until the step it fell
                rows.append({"mu": m, "roughness": float(r.robot_roughness[0]), "falls": int(sel.sum()),
                             "fall_times_s": [round(float(t), 2) for t in times]})  # fmt: skip
    return rows


def stumble_scores(rolls: list[Rollout], dt: float, window_s: float = 1.0) -> dict[str, float | None]:
    """Stumbling feet per robot and step (legged_gym's test) over the first episodes, and over the last
    ``window_s`` before each fall: whether the falls are trips. Empty where a rollout did not record them."""
    recorded = [r.stumbles for r in rolls if r.stumbles is not None]
    if len(recorded) < len(rolls):
        return {}
    alive = np.concatenate([r.alive.ravel() for r in rolls])
    stumbles = np.concatenate([c.ravel() for c in recorded]).astype(float)
    w = max(int(round(window_s / dt)), 1)
    before = []
    for r, c in zip(rolls, recorded, strict=True):
        for i in np.flatnonzero(r.fell):
            t = int(r.alive[:, i].sum())  # the step it fell in is its last alive one
            before.append(c[max(t - w, 0) : t, i].mean())
    return {
        "stumbles_per_step": float(stumbles[alive].mean()),
        "stumbling_step_share": float((stumbles[alive] > 0).mean()),
        f"stumbles_per_step_last_{window_s:g}s_before_a_fall": float(np.mean(before)) if before else None,
    }


def estimate_scores(
    pred: np.ndarray, target: np.ndarray, mu: np.ndarray | None = None, frictions: tuple[float, ...] | None = None
) -> dict[str, Any]:
    """Losses, R², the error histograms and, on constant-μ worlds (``mu``: each pair's robot μ), the
    rank correlation and the mean estimate per μ of ``frictions`` (default: those in ``mu``), of
    (prediction, target) pairs in physical units. The on-policy and the refit measures both score
    with it."""
    part: dict[str, Any] = dict(losses(pred, target))
    part["samples"] = int(len(pred))
    err = pred[:, :2] - target[:, :2]
    part["error_histogram"] = {
        name: np.histogram(err[:, i], bins=HIST_EDGES[name])[0].tolist() for i, name in enumerate(HIST_EDGES)
    }
    if mu is not None:
        part["spearman_mu"] = spearman(pred[:, 0], mu)
        frictions = frictions if frictions is not None else tuple(sorted({float(m) for m in np.unique(mu)}))
        part["friction_by_mu"] = per_mu(mu, pred[:, 0], frictions)
    return part


def on_policy_metrics(rollouts: list[Rollout], grid: EvaluationGrid) -> dict[str, Any]:
    """The concurrent estimator's own scores, and the behaviour measures, over the rollouts."""
    result: dict[str, Any] = {}
    for subset, rolls in (
        ("grid", [r for r in rollouts if r.name != "tiled"]),
        ("tiled", [r for r in rollouts if r.name == "tiled"]),
    ):
        if not rolls:
            continue
        pred = np.concatenate([r.estimate[r.valid] for r in rolls])
        target = np.concatenate([r.target[r.valid] for r in rolls])
        mu = None
        if subset == "grid":
            mu = np.concatenate([np.broadcast_to(r.robot_mu, r.valid.shape)[r.valid] for r in rolls])
        part = estimate_scores(pred, target, mu, grid.frictions if mu is not None else None)
        if subset == "grid":
            part["by_roughness"] = {}
            for r in rolls:
                v = r.valid
                part["by_roughness"][f"{r.robot_roughness[0]:g}"] = {
                    "friction_loss": float(np.mean((r.estimate[v][:, 0] - r.target[v][:, 0]) ** 2)),
                    "mean_roughness_estimate": float(r.estimate[v][:, 1].mean()),
                    "roughness_loss": float(np.mean(((r.estimate[v][:, 1] - r.target[v][:, 1]) / 0.02) ** 2)),
                }
        alive = np.concatenate([r.alive.ravel() for r in rolls])
        torque = np.concatenate([r.torque_sq.ravel() for r in rolls])[alive]
        slip = np.concatenate([r.slip.ravel() for r in rolls])[alive]
        speed_error = np.concatenate([np.abs(r.vx - r.command_vx).ravel() for r in rolls])[alive]
        fell_mu = np.concatenate([r.robot_mu[r.fell] for r in rolls])
        part.update(
            torque_penalty=float(DEFAULT_REWARD_SCALES["torques"] * 20.0 * torque.mean()),
            mean_torque_sq=float(torque.mean()),
            foot_slip_speed=float(np.nanmean(slip)),
            mean_speed_error=float(np.mean(speed_error)),
            falls=int(sum(r.fell.sum() for r in rolls)),
            robots=int(sum(len(r.fell) for r in rolls)),
        )
        part.update(stumble_scores(rolls, grid.seconds / max(rolls[0].alive.shape[0], 1)))
        if subset == "grid":
            part["falls_at_mu_ge_0.5"] = int(np.sum(fell_mu >= 0.5))
            part["falls_by_condition"] = falls_by_condition(rolls, grid)
            part["speed_error_by_mu"] = []
            for m in grid.frictions:
                sel = [np.abs(r.vx - r.command_vx)[r.alive & np.isclose(r.robot_mu, m)[None]] for r in rolls]
                part["speed_error_by_mu"].append({"mu": m, "mean_speed_error": float(np.concatenate(sel).mean())})
        result[subset] = part
    return result
