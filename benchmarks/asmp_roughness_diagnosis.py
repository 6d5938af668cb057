"""Why the concurrent estimator scores worse than the mean on roughness on its own training data.

    python benchmarks/asmp_roughness_diagnosis.py --out benchmarks/results/asmp/roughness_diagnosis.json

Runs an agent (default the shipped Active-SE) on its training distribution (its own task
settings: tiles, sampled commands) and splits the roughness score of its own estimator by what
might explain it: the per-step target (the mean tile roughness under the feet in contact),
histories that span a tile border, standing or slow commands, the first steps of an episode,
and the held-out score as the training log computes it (R² over one rollout's held-out robots)
against R² pooled over all steps. Also the R² a perfect tile-level predictor would get against
the per-step target (how much of the target no estimator can know from its history).

With ``--refit H ...``: whether the information is in the data at all. The observations the
estimator saw are kept, and a fresh estimator of the same shape is fitted offline on them (the
refit of ``zoo.evaluate_estimation``: robots ``i % 5 == 0`` held out, 30 epochs, cosine schedule)
with a history of each H steps; it is scored on the held-out robots' full histories, beside the
concurrent estimator on the same steps.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from asmp_envs.agents import load_agent
from asmp_envs.commands import recorded_command, shown_path
from asmp_envs.envs.vector import batched_base
from asmp_envs.estimation.refit import refit
from asmp_envs.estimation.rollouts import Rollout
from asmp_envs.estimation.training import find_estimator_env

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = ROOT / "trained_agents" / "ppo" / "ASMP-Go1-Active-v0_1"


def r2(pred: np.ndarray, target: np.ndarray) -> float:
    var = target.var()
    return float(1 - np.mean((pred - target) ** 2) / var) if len(target) > 1 and var > 0 else float("nan")


class ObservationRecorder:
    """Keeps the observation each step pushes into the estimator's history, and its target (the
    estimator wrapper calls ``record`` before it resets the robots whose episode ended)."""

    def __init__(self) -> None:
        self.obs: list[np.ndarray] = []
        self.target: list[np.ndarray] = []

    def record(self, history: np.ndarray, target: np.ndarray, invalid: np.ndarray) -> None:
        self.obs.append(history[:, -1].copy())
        self.target.append(target.astype(np.float32))


def offline_fits(
    rec: ObservationRecorder,
    age: np.ndarray,
    concurrent_mu: np.ndarray,
    concurrent_roughness: np.ndarray,
    dt: float,
    lengths: list[int],
    schedules: list[str],
    hidden_sizes: tuple[int, ...],
    seed: int,
) -> dict[str, dict]:
    """A fresh estimator per history length and learning-rate schedule (refit's cosine, or constant as
    the concurrent trainer's) fitted on the recorded steps; held-out scores."""
    obs, target = np.stack(rec.obs), np.stack(rec.target)
    t, n = age.shape
    test = np.arange(n) % 5 == 0  # refit's held-out robots
    zeros = np.zeros((t, n), np.float32)  # the behaviour measures, which the refit does not read
    out = {}
    for h, schedule in ((h, sch) for h in lengths for sch in schedules):
        valid = age >= h  # h observations of this episode behind the step
        roll = Rollout(name="tiled", robot_mu=np.full(n, np.nan), robot_roughness=np.full(n, np.nan), obs=obs,
                       target=target, estimate=target, valid=valid, alive=valid, torque_sq=zeros, slip=zeros,
                       vx=zeros, command_vx=zeros, fell=np.zeros(n, bool))  # fmt: skip
        fit = refit([roll], h, hidden_sizes, stride=2, lr_schedule=schedule, seed=seed)
        sel = valid & test[None]
        key = f"history {h} steps ({h * dt:g} s), {schedule} learning rate"
        out[key] = {
            "refit_r2_roughness": fit["tiled"]["r2_roughness"], "refit_r2_friction": fit["tiled"]["r2_friction"],
            "refit_roughness_loss": fit["tiled"]["roughness_loss"],
            "refit_friction_loss": fit["tiled"]["friction_loss"],
            "concurrent_r2_roughness_same_steps": r2(concurrent_roughness[sel], target[sel][:, 1]),
            "concurrent_r2_friction_same_steps": r2(concurrent_mu[sel], target[sel][:, 0]),
            "samples": fit["samples"], "best_epoch": fit["best_epoch"], "epochs": fit["epochs"],
        }  # fmt: skip
        print(key, json.dumps(out[key]), flush=True)
    return out


def main(argv: list[str] | None = None) -> dict:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--agent", type=Path, default=DEFAULT)
    p.add_argument("--robots", type=int, default=256)
    p.add_argument("--seconds", type=float, default=10.0, help="at least 1.04 s")
    p.add_argument("--seed", type=int, default=777)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--stochastic", action="store_true",
                   help="sample the policy's actions, as the training rollouts that fit the estimator do "
                        "(default: deterministic, as every evaluation acts)")  # fmt: skip
    p.add_argument(
        "--refit",
        type=int,
        nargs="*",
        default=[],
        metavar="H",
        help="also fit a fresh estimator offline on the recorded steps with each history length H",
    )
    p.add_argument("--refit-schedules", nargs="+", default=["cosine"], choices=["cosine", "constant"],
                   help="learning-rate schedules of the offline fits (default: cosine, as the refit)")  # fmt: skip
    p.add_argument(
        "--command-vx",
        type=float,
        default=None,
        metavar="VX",
        help="command every robot VX m/s forward, as the evaluation grid does (default: the agent's sampled commands)",
    )
    p.add_argument("--tile-size", type=float, default=None, metavar="M",
                   help="tiles of M metres, the world kept at its size (default: the agent's)")  # fmt: skip
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    agent = load_agent(args.agent)
    overrides: dict = {}
    if args.command_vx is not None:
        overrides["command"] = (args.command_vx, 0.0, 0.0)
    if args.tile_size is not None:
        cfg = agent.task_kwargs
        size = float(cfg.get("tile_size", 2.0))
        for key in ("tile_rows", "tile_cols"):
            tiles = int(cfg.get(key, 16)) * size / args.tile_size
            if tiles != int(tiles) or tiles < 1:
                raise SystemExit(f"--tile-size {args.tile_size} does not divide the world ({key} of {size} m tiles)")
            overrides[key] = int(tiles)
        overrides["tile_size"] = args.tile_size
    env = agent.make_env(args.robots, args.seed, nthread=1, **overrides)
    base, est_env = batched_base(env), find_estimator_env(env)
    task = base.task
    h = est_env.cfg.history_length
    steps = int(round(args.seconds / task.dt))
    if steps < h + 22:
        raise SystemExit(f"--seconds {args.seconds} is too short: it needs {h + 22} steps ({(h + 22) * task.dt:g} s)")
    n = args.robots
    rec = {k: np.zeros((steps, n), np.float32) for k in ("est", "target", "trunk", "cmd", "speed", "est_mu", "mu")}
    since_reset = np.zeros(n, int)
    age = np.zeros((steps, n), int)
    recorder = ObservationRecorder()
    if args.refit:
        est_env.recorder = recorder
    obs = env.reset()
    for t in tqdm(range(steps), desc="rollout"):
        actions, _ = agent.model.predict(obs, deterministic=not args.stochastic)
        rec["cmd"][t] = np.linalg.norm(task.command[:, :2], axis=1)
        obs, _, dones, _ = env.step(actions)
        info = base.last_info
        rec["est"][t] = info["estimate"][:, 1]
        rec["target"][t] = info["estimation_target"][:, 1]
        rec["est_mu"][t], rec["mu"][t] = info["estimate"][:, 0], info["estimation_target"][:, 0]
        rec["trunk"][t] = task.tile_roughness[info["trunk_tile"]]
        rec["speed"][t] = np.linalg.norm(info["base_lin_vel"][:, :2], axis=1)
        since_reset += 1
        age[t] = since_reset
        since_reset[dones] = 0
    env.close()
    target, est, trunk = rec["target"], rec["est"], rec["trunk"]
    full = age >= h  # the history holds h observations of this episode
    # a history spans a border when the per-step target changed within its window
    changed = np.zeros_like(full)
    for t in range(steps):
        lo = max(0, t - h + 1)
        changed[t] = (target[lo : t + 1] != target[t]).any(axis=0)
    moving = rec["cmd"] >= 0.3
    rows: dict[str, dict] = {}

    def score(name: str, sel: np.ndarray) -> None:
        rows[name] = {"steps": int(sel.sum()), "r2": r2(est[sel], target[sel]),
                      "mean_target_cm": float(100 * target[sel].mean()),
                      "mean_estimate_cm": float(100 * est[sel].mean()),
                      "rmse_cm": float(100 * np.sqrt(np.mean((est[sel] - target[sel]) ** 2)))}  # fmt: skip

    score("all steps", np.ones_like(full, bool))
    score("history full (the first 30 steps of an episode left out)", full)
    score("history full, one tile level in the window", full & ~changed)
    score("history full, the window spans a border", full & changed)
    score("history full, commanded >= 0.3 m/s", full & moving)
    score("history full, commanded < 0.3 m/s", full & ~moving)
    score("history full, moving, one tile level", full & moving & ~changed)
    # the held-out score of the training log: R² over one rollout (21 steps) of every 8th robot
    held = np.arange(n) % 8 == 0
    batches = [r2(est[t : t + 21, held].ravel(), target[t : t + 21, held].ravel()) for t in range(h, steps - 21, 21)]
    per_level = {}
    for level in np.unique(np.round(trunk[full], 4)):
        sel = full & ~changed & np.isclose(target, level)
        if sel.any():
            mean = float(100 * est[sel].mean())
            per_level[f"{100 * level:g} cm"] = {"steps": int(sel.sum()), "mean_estimate_cm": mean}
    result = {
        "agent": shown_path(args.agent), "robots": n, "seconds": args.seconds, "history_length": h,
        "task_overrides": overrides,
        "actions": "sampled (as in training)" if args.stochastic else "deterministic (as in evaluation)",
        "scores": rows,
        "heldout_like_r2_per_rollout": {"mean": float(np.nanmean(batches)), "min": float(np.nanmin(batches)),
                                        "max": float(np.nanmax(batches)), "rollouts": len(batches)},
        "r2_pooled_history_full": rows["history full (the first 30 steps of an episode left out)"]["r2"],
        "tile_level_predictor_r2": r2(trunk[full], target[full]),
        "friction_r2_history_full": r2(rec["est_mu"][full], rec["mu"][full]),  # the same steps, the other target
        "fraction_of_full_histories_spanning_a_border": float(changed[full].mean()),
        "mean_estimate_by_level_one_level_windows": per_level,
        "command": recorded_command("benchmarks/asmp_roughness_diagnosis.py", argv).replace("-m ", "", 1),
    }  # fmt: skip
    if args.refit:
        torch.set_num_threads(2)
        result["offline_fit"] = offline_fits(
            recorder,
            age,
            rec["est_mu"],
            rec["est"],
            task.dt,
            args.refit,
            args.refit_schedules,
            agent.estimator.hidden_sizes,
            args.seed,
        )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps({k: v for k, v in result.items() if k != "command"}, indent=1))
    return result


if __name__ == "__main__":
    main()
