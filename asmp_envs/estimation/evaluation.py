"""What the paper measures of an estimator: on-policy error, and how informative the behaviour is.

Two measures, both on a stated grid of constant-terrain worlds (every tile of a world has the
same μ and the same roughness; one μ per robot) and on tiled worlds like the training ones:

* **on-policy**: the agent's own concurrent estimator, scored only once its history holds
  ``history_length`` observations of the current episode (the first 0.6 s of an episode the
  history is copies of its first observation), until the robot's episode ends.
* **data informativeness**: the policy is frozen, its per-step observations are stored
  (histories are built from them on demand: stored histories would be gigabytes), a fresh
  estimator of the same architecture is fitted on the training robots until its loss on
  validation robots stops improving, and it is scored on held-out robots. A variant is then
  judged by what its behaviour reveals, not by how well its concurrent estimator trained.

Units and conventions (written into every result):

* friction loss: mean squared error of the μ estimate; roughness loss: in (m / 0.02)², the
  estimator's normalised units. Ratios to a reference agent (Passive-SE) are the paper's
  Figure 8 units.
* torque penalty: Appendix Table 1's torque term over a 20 s episode, −1e-4 · Σ_t Σ_j τ_j² · dt
  = −1e-4 · 20 s · mean_t Σ_j τ_j², averaged over robots (the paper reports −0.34 for
  Passive-SE and −0.87 for Active-SE, 2.6×).
* foot slip: the mean horizontal speed (m/s) of the feet in contact.
* rank correlation: Spearman's ρ between estimated and true μ over the constant-μ grid.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import torch
from tqdm import tqdm

from asmp_envs.estimation.estimator import OUTPUT_NAMES, TARGET_SCALES, Estimator
from asmp_envs.estimation.training import find_estimator_env, regression_metrics
from asmp_envs.tasks.config import DEFAULT_REWARD_SCALES, FRICTION_MAX, ROUGHNESS_MAX

TORQUE_CONVENTION = "-1e-4 * sum_t sum_j tau_j^2 * dt over a 20 s episode (Appendix Table 1's torque term)"


@dataclass
class EvaluationGrid:
    """The conditions an agent is evaluated on (all robots commanded ``command_vx`` forward, or with
    ``command_vx=None`` the env's own sampled commands; the speed error is against each robot's command)."""

    frictions: tuple[float, ...] = tuple(np.round(np.arange(0.25, 3.01, 0.25), 2))
    roughness: tuple[float, ...] = (0.0, 0.02, 0.04)
    robots: int = 32  # per (μ, roughness) cell
    seconds: float = 20.0
    command_vx: float | None = 1.0  # None: the env's sampled commands (the training distribution)
    tiled: bool = True  # also a tiled world like the training one (random μ and roughness per tile)
    tiled_robots: int | None = None  # robots on the tiled world (None: as many as on each grid world)
    seed: int = 123_456
    world_seed: int = 1000  # never the training world (0)

    def __post_init__(self) -> None:
        self.frictions = tuple(float(m) for m in self.frictions)
        self.roughness = tuple(float(r) for r in self.roughness)
        bad = [m for m in self.frictions if not (0 < m <= FRICTION_MAX)]
        if bad or not self.frictions:
            raise ValueError(f"friction values must lie in (0, {FRICTION_MAX}] (what the env can make), got {bad}")
        bad = [r for r in self.roughness if not (0 <= r <= ROUGHNESS_MAX)]
        if bad or not self.roughness:
            raise ValueError(f"roughness values must lie in [0, {ROUGHNESS_MAX}] m (what the env can make), got {bad}")
        if self.robots < 1 or not self.seconds > 0:
            raise ValueError("robots must be >= 1 and seconds > 0")

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


@dataclass
class Rollout:
    """One condition's frozen-policy data, (T, N, ...) per step and robot."""

    name: str
    robot_mu: np.ndarray  # (N,) the robot's constant μ, NaN on a tiled world
    robot_roughness: np.ndarray  # (N,)
    obs: np.ndarray  # (T, N, 47) float32: the raw observation pushed into the history
    target: np.ndarray  # (T, N, 7) float32
    estimate: np.ndarray  # (T, N, 7) float32: the concurrent estimator's output
    valid: np.ndarray  # (T, N): in the first episode with a full history of it
    alive: np.ndarray  # (T, N): in the first episode
    torque_sq: np.ndarray  # (T, N) Σ_j τ_j²
    slip: np.ndarray  # (T, N) mean horizontal speed of the feet in contact (NaN: none)
    vx: np.ndarray  # (T, N) trunk-frame forward speed
    command_vx: np.ndarray  # (T, N) the forward speed the robot was commanded during the step
    fell: np.ndarray  # (N,)
    extra: dict = field(default_factory=dict)


def foot_slip_speeds(task, info: dict[str, np.ndarray]) -> np.ndarray:
    """(N, 4) horizontal speed (m/s) of each foot in contact, NaN for a foot in the air."""
    speed = np.linalg.norm(task._kinematics()["foot_vel"][..., :2], axis=-1)
    return np.where(info["foot_contact"], speed, np.nan)


def contact_slip(foot_slip: np.ndarray) -> np.ndarray:
    """(N,) mean slip speed over the feet in contact (NaN when none is)."""
    n = np.sum(~np.isnan(foot_slip), axis=1)
    return np.where(n > 0, np.nansum(foot_slip, axis=1) / np.maximum(n, 1), np.nan)


def rollout(agent, grid: EvaluationGrid, roughness: float | None, show_progress: bool = True) -> Rollout:
    """Run the frozen agent on one world: constant ``roughness`` with one μ of the grid per robot
    (``grid.robots`` each), or (None) a tiled world of random μ and roughness per tile.

    ``agent`` needs ``make_env(num_envs, seed, **task_overrides)`` returning the SB3 env stack it
    acts in, and ``model.predict``.
    """
    from asmp_envs.envs.vector import batched_base, spawn_line

    mus = np.repeat(np.asarray(grid.frictions), grid.robots)
    n = len(mus) if roughness is not None or grid.tiled_robots is None else grid.tiled_robots
    overrides: dict[str, Any] = {"episode_length_s": grid.seconds, "world_seed": grid.world_seed}
    if grid.command_vx is not None:
        overrides["command"] = (grid.command_vx, 0.0, 0.0)
    if roughness is not None:
        rows = cols = 16
        overrides.update(tile_rows=rows, tile_cols=cols, tile_roughness=[[roughness] * cols for _ in range(rows)])
        overrides["roughness_levels"] = [roughness] if roughness > 0 else None
    env = agent.make_env(n, grid.seed, **overrides)
    base = batched_base(env)
    est_env = find_estimator_env(env)
    task = base.task
    # a fixed command walks every robot along +x from a line; sampled ones start anywhere
    options = spawn_line(n, task.world.extent) if grid.command_vx is not None else [{} for _ in range(n)]
    if roughness is not None:
        for opt, mu in zip(options, mus, strict=True):
            opt["tile_friction"] = float(mu)
    base.set_options(options)
    obs = env.reset()
    steps = int(round(grid.seconds / task.dt))
    h = est_env.cfg.history_length
    shape = (steps, n)
    out = {
        "obs": np.zeros((*shape, task.obs.shape[1]), np.float32),
        "target": np.zeros((*shape, len(OUTPUT_NAMES)), np.float32),
        "estimate": np.zeros((*shape, len(OUTPUT_NAMES)), np.float32),
        "valid": np.zeros(shape, bool),
        "alive": np.zeros(shape, bool),
        "torque_sq": np.zeros(shape, np.float32),
        "slip": np.full(shape, np.nan, np.float32),
        "vx": np.zeros(shape, np.float32),
        "command_vx": np.zeros(shape, np.float32),
    }
    alive = np.ones(n, dtype=bool)
    fell = np.zeros(n, dtype=bool)
    name = "tiled" if roughness is None else f"roughness {roughness:g} m"
    for t in tqdm(range(steps), desc=f"rollout, {name}", leave=False, disable=not show_progress):
        actions, _ = agent.model.predict(obs, deterministic=True)
        out["command_vx"][t] = task.command[:, 0]  # before the step: a sampled command may change in it
        obs, _, dones, _ = env.step(actions)
        info = base.last_info
        out["obs"][t] = est_env.estimation.history[:, -1]
        if dones.any():  # the history of an ended robot was refilled: its last obs is the final one
            out["obs"][t, dones] = info["final_obs"][dones]
        out["target"][t] = info["estimation_target"]
        out["estimate"][t] = info["estimate"]
        out["alive"][t] = alive
        out["valid"][t] = alive & (t + 1 >= h)  # the history holds h observations of this episode
        out["torque_sq"][t] = np.sum(task.actuator_force**2, axis=1)
        out["slip"][t] = contact_slip(foot_slip_speeds(task, info))
        out["vx"][t] = info["base_lin_vel"][:, 0]
        fell |= info["fell"] & alive
        alive &= ~dones
    env.close()
    rough = np.full(n, np.nan) if roughness is None else np.full(n, roughness)
    robot_mu = mus.astype(float) if roughness is not None else np.full(n, np.nan)
    return Rollout(name, robot_mu, rough, fell=fell, **out)


def _spearman(a: np.ndarray, b: np.ndarray) -> float:
    def ranks(x: np.ndarray) -> np.ndarray:  # average ranks (ties share theirs)
        order = np.argsort(x, kind="mergesort")
        r = np.empty(len(x))
        r[order] = np.arange(len(x))
        _, inv, counts = np.unique(x, return_inverse=True, return_counts=True)
        sums = np.bincount(inv, weights=r)
        return (sums / counts)[inv]

    ra, rb = ranks(a), ranks(b)
    return float(np.corrcoef(ra, rb)[0, 1])


def _losses(pred: np.ndarray, target: np.ndarray) -> dict[str, float]:
    """Friction loss (μ²), roughness loss ((m / 0.02)²) and the R² of every output."""
    m = regression_metrics(torch.as_tensor(pred), torch.as_tensor(target))
    out = {
        "friction_loss": float(np.mean((pred[:, 0] - target[:, 0]) ** 2)),
        "roughness_loss": float(np.mean(((pred[:, 1] - target[:, 1]) / TARGET_SCALES["roughness"]) ** 2)),
    }
    out.update({k: v for k, v in m.items() if k.startswith(("r2_", "nmse_"))})
    return out


def _per_mu(mu: np.ndarray, est: np.ndarray, frictions: tuple[float, ...]) -> list[dict[str, float]]:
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


HIST_EDGES = {"friction": np.linspace(-3, 3, 61), "roughness": np.linspace(-0.05, 0.05, 51)}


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
        part = _losses(pred, target)
        part["samples"] = int(len(pred))
        err = pred[:, :2] - target[:, :2]
        part["error_histogram"] = {
            name: np.histogram(err[:, i], bins=HIST_EDGES[name])[0].tolist() for i, name in enumerate(HIST_EDGES)
        }
        if subset == "grid":
            mu = np.concatenate([np.broadcast_to(r.robot_mu, r.valid.shape)[r.valid] for r in rolls])
            part["spearman_mu"] = _spearman(pred[:, 0], mu)
            part["friction_by_mu"] = _per_mu(mu, pred[:, 0], grid.frictions)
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
        if subset == "grid":
            part["falls_at_mu_ge_0.5"] = int(np.sum(fell_mu >= 0.5))
            part["falls_by_condition"] = falls_by_condition(rolls, grid)
            part["speed_error_by_mu"] = []
            for m in grid.frictions:
                sel = [np.abs(r.vx - r.command_vx)[r.alive & np.isclose(r.robot_mu, m)[None]] for r in rolls]
                part["speed_error_by_mu"].append({"mu": m, "mean_speed_error": float(np.concatenate(sel).mean())})
        result[subset] = part
    return result


# ------------------------------------------------------------------ data informativeness


class _Histories:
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


def predict_histories(estimator: Estimator, data: _Histories) -> tuple[np.ndarray, np.ndarray]:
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
    seed: int = 0,
    show_progress: bool = True,
) -> dict[str, Any]:
    """Fit a fresh estimator on the frozen policy's data; score it on held-out robots.

    Robots ``i % 5 == 0`` are held out for the score, ``i % 5 == 1`` pick the epoch whose weights
    are scored (the lowest validation loss), the rest train. Every ``stride``-th valid step is used.

    The schedule is fixed so that two scorings of one agent agree: ``max_epochs`` epochs of Adam
    with the learning rate annealed from ``learning_rate`` to 0 on a cosine, and gradients clipped
    at ``max_grad_norm``. An earlier version stopped after 3 epochs without improvement at a
    constant learning rate: on two rollouts of the same agent that differed by 0.3 % its
    validation loss spiked (0.58 -> 1.08) and stopped at epoch 6 in one scoring and ran 40 in the
    other, and the refit friction loss came out 0.256 against 0.085.
    """
    if max_epochs < 1:
        raise ValueError(f"max_epochs must be >= 1, got {max_epochs}")
    n = rollouts[0].obs.shape[1]
    robots = np.arange(n)
    split = {"train": robots[robots % 5 >= 2], "val": robots[robots % 5 == 1], "test": robots[robots % 5 == 0]}
    data = {k: _Histories(rollouts, history_length, v, stride) for k, v in split.items()}
    gen = torch.Generator().manual_seed(seed)
    with torch.random.fork_rng():
        torch.manual_seed(seed)
        est = Estimator(history_length, hidden_sizes)
    opt = torch.optim.Adam(est.parameters(), lr=learning_rate)
    steps_per_epoch = -(-len(data["train"]) // batch_size)
    schedule = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=max(max_epochs * steps_per_epoch, 1))
    scale = est.target_scale

    def loss_on(d: _Histories) -> float:
        est.eval()
        total, count = 0.0, 0
        with torch.no_grad():
            for hist, target in d.all():
                total += float(((est(hist) - target / scale) ** 2).sum(dim=1).sum())
                count += len(hist)
        return total / max(count, 1)

    best, best_state, curve = np.inf, None, []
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
        "schedule": f"Adam, lr {learning_rate:g} cosine-annealed to 0 over {max_epochs} epochs, "
        f"grad norm {max_grad_norm:g}",
        "samples": {k: len(v) for k, v in data.items()},
        "hidden_sizes": list(hidden_sizes),
        "history_length": history_length,
        "stride": stride,
    }
    for subset, rolls in (
        ("grid", [r for r in rollouts if r.name != "tiled"]),
        ("tiled", [r for r in rollouts if r.name == "tiled"]),
    ):
        if not rolls:
            continue
        pred, target = predict_histories(est, _Histories(rolls, history_length, split["test"], 1))
        part = _losses(pred, target)
        part["samples"] = int(len(pred))
        err = pred[:, :2] - target[:, :2]
        part["error_histogram"] = {
            name: np.histogram(err[:, i], bins=HIST_EDGES[name])[0].tolist() for i, name in enumerate(HIST_EDGES)
        }
        if subset == "grid":  # on a constant-μ world the target μ is the robot's μ
            mu = np.round(target[:, 0].astype(float), 4)
            part["spearman_mu"] = _spearman(pred[:, 0], mu)
            part["friction_by_mu"] = _per_mu(mu, pred[:, 0], tuple(sorted({float(m) for m in np.unique(mu)})))
        result[subset] = part
    return result


# ------------------------------------------------------------------------ one agent, many


def evaluate_agent(
    agent, grid: EvaluationGrid, refit_kwargs: dict[str, Any] | None = None, show_progress: bool = True
) -> dict[str, Any]:
    """On-policy and data-informativeness results of one agent on ``grid``."""
    if agent.estimation is None or agent.estimator is None:
        raise ValueError("estimation evaluation needs an ASMP-Go1-* agent with its estimator")
    t0 = time.time()
    worlds: list[float | None] = list(grid.roughness) + ([None] if grid.tiled else [])
    rollouts = [rollout(agent, grid, r, show_progress) for r in worlds]
    t_roll = time.time() - t0
    result: dict[str, Any] = {
        "variant": agent.estimation.variant,
        "targets": list(agent.estimation.targets),
        "grid": grid.to_dict(),
        "conventions": {
            "friction_loss": "mean squared error of the mu estimate",
            "roughness_loss": "mean squared error of the roughness estimate in (m / 0.02)^2",
            "torque_penalty": TORQUE_CONVENTION,
            "foot_slip_speed": "mean horizontal speed (m/s) of the feet in contact",
            "scored_steps": f"once the history holds {agent.estimation.history_length} observations of the "
            "episode, until the robot's first episode ends",
        },
        "on_policy": on_policy_metrics(rollouts, grid),
    }
    t1 = time.time()
    result["refit"] = refit(
        rollouts,
        agent.estimator.history_length,
        agent.estimator.hidden_sizes,
        show_progress=show_progress,
        **(refit_kwargs or {}),
    )
    result["wall_clock_s"] = {"rollouts": t_roll, "refit": time.time() - t1}
    return result


def history_ablation(
    agent, grid: EvaluationGrid, lengths: tuple[int, ...], show_progress: bool = True, **refit_kwargs: Any
) -> dict[str, Any]:
    """The estimator's history length, on one frozen behaviour: for every H in ``lengths`` a fresh
    estimator that sees the last H observations is fitted and scored as the refit measure is, on
    the same rollouts of ``agent`` on ``grid`` and the same scored steps (so H is at most the
    agent's own history length: those are the steps that have it)."""
    h = agent.estimator.history_length
    bad = [n for n in lengths if not 1 <= n <= h]
    if bad:
        raise ValueError(f"history lengths {bad}: each must be in 1..{h}, the agent's own history length")
    worlds: list[float | None] = list(grid.roughness) + ([None] if grid.tiled else [])
    rollouts = [rollout(agent, grid, r, show_progress) for r in worlds]
    result: dict[str, Any] = {"grid": grid.to_dict(), "agent_history_length": h, "lengths": {}}
    for n in lengths:
        fit = refit(rollouts, n, agent.estimator.hidden_sizes, show_progress=show_progress, **refit_kwargs)
        keys = ("friction_loss", "roughness_loss", "r2_friction", "r2_roughness", "spearman_mu", "samples")
        result["lengths"][str(n)] = {"epochs": fit["epochs"], **{k: fit["grid"][k] for k in keys}}
    return result


def compare(results: dict[str, dict[str, Any]], reference: str) -> dict[str, Any]:
    """Losses, torque and slip of every result as ratios to the ``reference`` result's."""
    if reference not in results:
        raise ValueError(f"reference {reference!r} is not among the results {sorted(results)}")
    ref = results[reference]
    table = {}
    for label, r in results.items():
        row: dict[str, Any] = {"variant": r["variant"]}
        for measure in ("on_policy", "refit"):
            for subset in ("grid", "tiled"):
                if subset not in r[measure] or subset not in ref[measure]:
                    continue
                for loss in ("friction_loss", "roughness_loss"):
                    row[f"{measure}_{subset}_{loss}_ratio"] = r[measure][subset][loss] / ref[measure][subset][loss]
                row[f"{measure}_{subset}_spearman_mu"] = r[measure][subset].get("spearman_mu")
        g, rg = r["on_policy"]["grid"], ref["on_policy"]["grid"]
        row.update(
            torque_penalty=g["torque_penalty"],
            torque_ratio=g["torque_penalty"] / rg["torque_penalty"],
            foot_slip_speed=g["foot_slip_speed"],
            mean_speed_error=g["mean_speed_error"],
            falls_at_mu_ge_0_5=g["falls_at_mu_ge_0.5"],
            robots=g["robots"],
        )
        table[label] = row
    return {"reference": reference, "table": table}


def plot(results: dict[str, dict[str, Any]], out_dir) -> list:
    """Error histograms per variant (Figure 5b), estimate vs true μ, and the loss ratios."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = []
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    for row, measure in enumerate(("on_policy", "refit")):
        for col, name in enumerate(("friction", "roughness")):
            ax = axes[row, col]
            edges = HIST_EDGES[name]
            mids = (edges[:-1] + edges[1:]) / 2
            for label, r in results.items():
                counts = np.asarray(r[measure]["grid"]["error_histogram"][name], float)
                ax.plot(mids, counts / max(counts.sum(), 1), label=label)
            unit = "" if name == "friction" else " (m)"
            ax.set(
                xlabel=f"estimate − true {name}{unit}", ylabel="fraction", title=f"{measure.replace('_', '-')}: {name}"
            )
            ax.legend(fontsize=7)
    fig.tight_layout()
    paths.append(out_dir / "error_histograms.png")
    fig.savefig(paths[-1], dpi=100)
    plt.close(fig)

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, measure in zip(axes, ("on_policy", "refit"), strict=True):
        for label, r in results.items():
            rows = r[measure]["grid"]["friction_by_mu"]
            mu = [x["mu"] for x in rows]
            ax.errorbar(mu, [x["mean_estimate"] for x in rows], yerr=[x["std_estimate"] for x in rows],
                        fmt="o-", capsize=2, label=label)  # fmt: skip
        ax.plot([0, 3], [0, 3], "k--", lw=0.8)
        ax.set(xlabel="true μ", ylabel="estimated μ (mean ± std)", title=f"{measure.replace('_', '-')} estimate vs μ")
        ax.legend(fontsize=7)
    fig.tight_layout()
    paths.append(out_dir / "friction_estimate_vs_mu.png")
    fig.savefig(paths[-1], dpi=100)
    plt.close(fig)
    return paths
