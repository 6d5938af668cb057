"""Evaluate a trained agent: tracking, survival, return, torque, estimator error, odometry drift.

    python -m zoo.evaluate logs/ppo/ASMP-Go1-Active-v0_1
    python -m zoo.evaluate logs/ppo/ASMP-Go1-Active-v0_1 --commands 0.5 1.0 --num-envs 128 --seed 7

Runs on held-out terrain (``--world-seed``, default 1000, never the training world 0) and
held-out robot seeds. Each command runs ``--num-envs`` robots for ``--seconds`` from a line of
spawn points, walking along +x. Writes ``evaluation.json`` and PNG figures to ``--out``
(default ``<run>/evaluation/``).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch
from stable_baselines3.common.vec_env import VecEnv
from tqdm import tqdm

from asmp_envs.commands import shown_path
from asmp_envs.envs.vector import batched_base, spawn_line
from asmp_envs.estimation.estimator import OUTPUT_NAMES
from asmp_envs.estimation.odometry import integrate_odometry
from asmp_envs.estimation.training import find_estimator_env, has_estimator_env, regression_metrics

FRICTION_BINS = np.array([0.25, 0.75, 1.25, 1.75, 2.25, 2.75, 3.0001])
ROUGHNESS_BINS = np.array([0.0, 0.005, 0.015, 0.025, 0.035, 0.0451])


def evaluate_tracking(
    policy, env: VecEnv, seconds: float = 20.0, odometry_seconds: float = 10.0, show_progress: bool = True
) -> dict[str, Any]:
    """Run ``policy(obs) -> actions`` (an ``asmp_envs.agents.Actor``, or any callable) for one
    episode of every robot of ``env``.

    The env must be built with a fixed ``command`` and ``episode_length_s >= seconds``. Metrics
    count each robot until its episode ends (a fall ends it); estimates are scored once the
    estimator's history holds observations of the episode only (after ``history_length`` steps).
    """
    base = batched_base(env)
    task = base.task
    n = base.num_envs
    base.set_options(spawn_line(n, task.world.extent))
    obs = env.reset()
    steps = int(round(seconds / task.dt))
    alive = np.ones(n, dtype=bool)
    fell = np.zeros(n, dtype=bool)
    ret = np.zeros(n)
    sums = {"speed_error": np.zeros(n), "xy_error": np.zeros(n), "yaw_error": np.zeros(n), "torque": np.zeros(n)}
    counts = np.zeros(n)
    fr_err: list[list[float]] = [[] for _ in range(len(FRICTION_BINS) - 1)]
    ro_err: list[list[float]] = [[] for _ in range(len(ROUGHNESS_BINS) - 1)]
    odo_steps = int(round(odometry_seconds / task.dt))
    odo_est, odo_true, odo_yaw = [], [], []
    has_estimate = False
    prev_yaw = task.prev_yaw.copy()  # the displacement of a step is in the previous step's yaw frame
    est_env = find_estimator_env(env) if has_estimator_env(env) else None
    history = est_env.cfg.history_length if est_env is not None else 1
    scored_est, scored_tgt = [], []
    iterator = tqdm(range(steps), desc="evaluate", leave=False, disable=not show_progress)
    for t in iterator:
        actions = policy(obs)
        obs, reward, dones, _ = env.step(actions)
        if hasattr(policy, "episodes_ended"):  # a recurrent policy's state restarts with the episode
            policy.episodes_ended(dones)
        info = base.last_info
        cmd = info["command"]
        v = info["base_lin_vel"]
        a = alive.copy()
        ret[a] += reward[a]
        sums["speed_error"][a] += np.abs(v[a, 0] - cmd[a, 0])
        sums["xy_error"][a] += np.linalg.norm(v[a, :2] - cmd[a, :2], axis=1)
        sums["yaw_error"][a] += np.abs(info["base_ang_vel"][a, 2] - cmd[a, 2])
        sums["torque"][a] += np.abs(task.actuator_force[a]).mean(axis=1)
        counts[a] += 1
        if "estimate" in info and t < odo_steps:  # heading from the IMU, translation from the estimator
            odo_est.append(info["estimate"][:, 5:7] * a[:, None])
            odo_true.append(info["estimation_target"][:, 5:7] * a[:, None])
            odo_yaw.append(prev_yaw)
        if "estimate" in info and t + 1 >= history:
            has_estimate = True
            est, tgt = info["estimate"], info["estimation_target"]
            scored_est.append(est[a])
            scored_tgt.append(tgt[a])
            err_mu = np.abs(est[:, 0] - tgt[:, 0])
            err_r = np.abs(est[:, 1] - tgt[:, 1])
            bmu = np.clip(np.digitize(tgt[:, 0], FRICTION_BINS) - 1, 0, len(fr_err) - 1)
            br = np.clip(np.digitize(tgt[:, 1], ROUGHNESS_BINS) - 1, 0, len(ro_err) - 1)
            for i in np.flatnonzero(a):
                fr_err[bmu[i]].append(err_mu[i])
                ro_err[br[i]].append(err_r[i])
        prev_yaw = info["base_yaw"].copy()
        fell |= info["fell"] & a
        alive &= ~dones
    counts = np.maximum(counts, 1)
    out: dict[str, Any] = {
        "num_robots": n,
        "seconds": seconds,
        "command": task.command[0].tolist(),
        "survival": float(1 - fell.mean()),
        "falls": int(fell.sum()),
        "mean_speed_error": float(np.mean(sums["speed_error"] / counts)),
        "mean_xy_velocity_error": float(np.mean(sums["xy_error"] / counts)),
        "mean_yaw_rate_error": float(np.mean(sums["yaw_error"] / counts)),
        "mean_return": float(ret.mean()),
        "mean_abs_torque": float(np.mean(sums["torque"] / counts)),
    }
    if has_estimate:
        pred, target = np.concatenate(scored_est), np.concatenate(scored_tgt)
        out["estimator_metrics"] = regression_metrics(torch.as_tensor(pred), torch.as_tensor(target))
        out["friction_error_by_bin"] = _bins(FRICTION_BINS, fr_err)
        out["roughness_error_by_bin"] = _bins(ROUGHNESS_BINS, ro_err)
        yaws = np.array(odo_yaw)
        est_path = integrate_odometry(np.array(odo_est), yaws)[-1]
        true_path = integrate_odometry(np.array(odo_true), yaws)[-1]
        dist = np.linalg.norm(true_path, axis=1)
        drift = np.linalg.norm(est_path - true_path, axis=1)
        out["odometry"] = {
            "seconds": odometry_seconds,
            "mean_drift_m": float(drift.mean()),
            "mean_distance_m": float(dist.mean()),
            "drift_fraction": float(drift.sum() / max(dist.sum(), 1e-9)),
        }
    return out


def _bins(edges: np.ndarray, errors: list[list[float]]) -> list[dict[str, float | None]]:
    return [
        {"low": float(lo), "high": float(hi), "count": len(e), "mean_abs_error": float(np.mean(e)) if e else None}
        for lo, hi, e in zip(edges[:-1], edges[1:], errors, strict=True)
    ]


def plot(results: dict[str, Any], out_dir: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = []
    runs = results["commands"]
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    cmds = [r["command"][0] for r in runs]
    ax[0].bar([str(c) for c in cmds], [r["mean_speed_error"] for r in runs])
    ax[0].set(xlabel="commanded vx (m/s)", ylabel="mean |vx - cmd| (m/s)", title="tracking")
    ax[1].bar([str(c) for c in cmds], [r["survival"] for r in runs])
    ax[1].set(xlabel="commanded vx (m/s)", ylabel="fraction without a fall", ylim=(0, 1.05), title="survival")
    fig.tight_layout()
    paths.append(out_dir / "tracking.png")
    fig.savefig(paths[-1], dpi=100)
    plt.close(fig)
    if "friction_error_by_bin" in runs[0]:
        fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
        for key, axis, label in (
            ("friction_error_by_bin", ax[0], "friction μ"),
            ("roughness_error_by_bin", ax[1], "roughness (m)"),
        ):
            for r in runs:
                bins = r[key]
                mid = [(b["low"] + b["high"]) / 2 for b in bins]
                err = [b["mean_abs_error"] if b["mean_abs_error"] is not None else np.nan for b in bins]
                axis.plot(mid, err, "o-", label=f"vx {r['command'][0]}")
            axis.set(xlabel=f"true {label}", ylabel="mean |estimate - true|", title=f"estimator error vs {label}")
            axis.legend()
        fig.tight_layout()
        paths.append(out_dir / "estimator_error.png")
        fig.savefig(paths[-1], dpi=100)
        plt.close(fig)
    return paths


def main(argv: list[str] | None = None) -> None:
    from asmp_envs.agents import Actor, load_agent

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir", type=Path)
    p.add_argument("--model", default="final", help="final, best, or a zip file name in the run folder")
    p.add_argument("--commands", type=float, nargs="+", default=[0.5, 1.0])
    p.add_argument("--num-envs", type=int, default=64)
    p.add_argument("--seconds", type=float, default=20.0)
    p.add_argument("--seed", type=int, default=123_456)
    p.add_argument("--world-seed", type=int, default=1000)
    p.add_argument("--friction-range", type=float, nargs=2, default=None)
    p.add_argument("--out", type=Path, default=None)
    args = p.parse_args(argv)
    agent = load_agent(args.run_dir, args.model)
    out_dir = args.out or args.run_dir / "evaluation"
    out_dir.mkdir(parents=True, exist_ok=True)
    overrides: dict[str, Any] = {"world_seed": args.world_seed, "episode_length_s": args.seconds}
    if args.friction_range:
        overrides["friction_range"] = tuple(args.friction_range)
    runs = []
    t0 = time.time()
    for vx in args.commands:
        env = agent.make_env(args.num_envs, args.seed, command=(vx, 0.0, 0.0), **overrides)
        runs.append(evaluate_tracking(Actor(agent.model), env, seconds=args.seconds))
        env.close()
        print(f"vx {vx}: speed error {runs[-1]['mean_speed_error']:.3f} m/s, survival {runs[-1]['survival']:.2f}")
    results = {
        "run": shown_path(args.run_dir),
        "model": shown_path(agent.model_path),
        "env_id": agent.env_id,
        "seed": args.seed,
        "world_seed": args.world_seed,
        "estimator_outputs": list(OUTPUT_NAMES),
        "wall_clock_s": time.time() - t0,
        "commands": runs,
    }
    (out_dir / "evaluation.json").write_text(json.dumps(results, indent=2) + "\n")
    for path in plot(results, out_dir):
        print(f"wrote {path}")
    print(f"wrote {out_dir / 'evaluation.json'}")


if __name__ == "__main__":
    main()
