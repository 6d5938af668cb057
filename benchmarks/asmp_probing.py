"""What an Active-SE policy does that a Passive-SE one does not: a video side by side, and foot slip
and torque against time in one episode.

    python benchmarks/asmp_probing.py logs/recipe/passive_robot/ppo/ASMP-Go1-Passive-v0_1 \\
        logs/recipe/active_robot/ppo/ASMP-Go1-Active-v0_1 --labels Passive-SE Active-SE --mu 1.5 \\
        --out benchmarks/results/asmp/recipe/probing

Each agent walks one episode on a world of constant μ (``--mu``, flat; the tiles keep their
textures) at vx = 1 m/s from the same
spawn and seed. Writes ``<out>.mp4`` (the agents side by side, tracking camera, real time),
``<out>.png`` (per-foot slip speed in contact, Σ_j τ_j², forward speed and the μ estimate against
time) and ``<out>.json`` (the series' means and the command).
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path

import numpy as np
from tqdm import tqdm

from asmp_envs.agents import load_agent, predict
from asmp_envs.envs.rendering import SceneRenderer
from asmp_envs.envs.vector import batched_base
from asmp_envs.estimation.rollouts import contact_slip, foot_slip_speeds

FEET = ("FR", "FL", "RR", "RL")


def episode(run_dir: Path, mu: float, seconds: float, seed: int, size: tuple[int, int], frame_every: int) -> dict:
    """One robot of ``run_dir``'s agent on constant μ: per-step series and every frame_every-th frame."""
    agent = load_agent(run_dir)
    env = agent.make_env(1, seed, command=(1.0, 0.0, 0.0), episode_length_s=seconds + 1.0, roughness_levels=None)
    base = batched_base(env)
    task = base.task
    base.set_options([{"spawn_xy": [-(task.world.extent[0] - 3.0), 0.0], "spawn_yaw": 0.0, "tile_friction": mu}])
    renderer = SceneRenderer(task, "track", size)
    obs = env.reset()
    series: dict[str, list] = {"foot_slip": [], "torque_sq": [], "vx": [], "mu_estimate": []}
    frames = []
    steps = int(round(seconds / task.dt))
    fell_at = None
    for t in tqdm(range(steps), desc=run_dir.name, leave=False):
        obs, _, dones, _ = env.step(predict(agent, obs))
        info = base.last_info
        series["foot_slip"].append(foot_slip_speeds(task, info)[0])
        series["torque_sq"].append(float(np.sum(task.actuator_force[0] ** 2)))
        series["vx"].append(float(info["base_lin_vel"][0, 0]))
        series["mu_estimate"].append(float(info["estimate"][0, 0]))
        if t % frame_every == 0:
            frames.append(renderer.render(0))
        if dones[0]:
            fell_at = (t + 1) * task.dt if info["fell"][0] else None
            break
    renderer.close()
    env.close()
    out = {k: np.asarray(v) for k, v in series.items()}
    out.update(frames=frames, dt=task.dt, fell_at=fell_at, env_id=agent.env_id, model=str(agent.model_path))
    return out


def _path(out: Path, suffix: str) -> Path:
    return out.parent / (out.name + suffix)  # not with_suffix: "probing_mu1.5" keeps its ".5"


def _label(frame: np.ndarray, text: str) -> np.ndarray:
    import cv2

    frame = frame.copy()
    cv2.putText(frame, text, (10, 28), cv2.FONT_HERSHEY_SIMPLEX, 0.8, (255, 255, 255), 2, cv2.LINE_AA)
    return frame


def main(argv: list[str] | None = None) -> dict:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", type=Path, nargs="+")
    p.add_argument("--labels", nargs="+", default=None)
    p.add_argument("--mu", type=float, default=1.5)
    p.add_argument("--seconds", type=float, default=10.0)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--size", type=int, nargs=2, default=[300, 400], metavar=("H", "W"))
    p.add_argument("--out", type=Path, default=Path("probing"))
    args = p.parse_args(argv)
    labels = args.labels or [r.name for r in args.runs]
    if len(labels) != len(args.runs):
        p.error("--labels needs one label per run")
    for r in args.runs:
        if not r.is_dir():
            p.error(f"run folder {r} does not exist")
    import imageio.v2 as imageio
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    frame_every = 2
    eps = [episode(r, args.mu, args.seconds, args.seed, tuple(args.size), frame_every) for r in args.runs]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    n = min(len(e["frames"]) for e in eps)
    fps = int(round(1 / (frame_every * eps[0]["dt"])))
    with imageio.get_writer(_path(args.out, ".mp4"), fps=fps, codec="libx264", macro_block_size=8) as w:
        for i in range(n):
            row = [_label(e["frames"][i], lab) for e, lab in zip(eps, labels, strict=True)]
            w.append_data(np.concatenate(row, axis=1))

    fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    summary = {"command": "python " + shlex.join(sys.argv), "mu": args.mu, "seconds": args.seconds, "agents": {}}
    for e, lab in zip(eps, labels, strict=True):
        t = np.arange(len(e["vx"])) * e["dt"]
        slip = contact_slip(e["foot_slip"])
        axes[0].plot(t, slip, lw=0.8, label=lab)
        axes[1].plot(t, e["torque_sq"], lw=0.8, label=lab)
        axes[2].plot(t, e["vx"], lw=0.8, label=lab)
        axes[3].plot(t, e["mu_estimate"], lw=0.8, label=lab)
        per_foot = {f: float(np.nanmean(e["foot_slip"][:, j])) for j, f in enumerate(FEET)}
        summary["agents"][lab] = {
            "run": str(e["model"]), "env_id": e["env_id"], "fell_at_s": e["fell_at"],
            "mean_contact_slip": float(np.nanmean(slip)), "mean_foot_slip": per_foot,
            "mean_torque_sq": float(np.mean(e["torque_sq"])), "mean_vx": float(np.mean(e["vx"])),
            "mean_mu_estimate": float(np.mean(e["mu_estimate"])),
        }  # fmt: skip
    axes[3].axhline(args.mu, color="k", ls="--", lw=0.8, label="true μ")
    for ax, name in zip(axes, ["foot slip in contact (m/s)", "Σ τ² (N² m²)", "vx (m/s)", "μ estimate"], strict=True):
        ax.set_ylabel(name)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(f"one episode on constant μ = {args.mu:g}, command vx = 1 m/s")
    fig.tight_layout()
    fig.savefig(_path(args.out, ".png"), dpi=110)
    plt.close(fig)
    _path(args.out, ".json").write_text(json.dumps(summary, indent=1) + "\n")
    for lab, s in summary["agents"].items():
        print(f"{lab}: slip {s['mean_contact_slip']:.3f} m/s, Σ τ² {s['mean_torque_sq']:.0f}, vx {s['mean_vx']:.2f}")
    return summary


if __name__ == "__main__":
    main()
