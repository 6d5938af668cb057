"""How much estimator training the data needs, and how much capacity: an offline fit.

    python benchmarks/estimator_fit.py logs/asmp/ppo/ASMP-Go1-Passive-v0_1
    python benchmarks/estimator_fit.py RUN --robots 256 --seconds 6 --updates 1000 --configs 128,64

Freezes a trained agent, collects its data under the training distribution (Go1Terrain tiles,
sampled commands, held-out world), and fits fresh estimators (one per ``--configs`` entry:
hidden sizes, with the concurrent trainer's batch and Adam settings) for ``--updates`` Adam
steps on 4/5 of the robots, scoring R² per target on the other 1/5 every ``--every`` steps.
This is what chose the concurrent estimator's capacity and updates per rollout. Writes
benchmarks/results/estimator_fit.json and .png.
"""

from __future__ import annotations

import argparse
import json
import platform
import shlex
import sys
import time
from pathlib import Path

import numpy as np
import torch

from asmp_envs.estimation.estimator import OUTPUT_NAMES, Estimator
from asmp_envs.estimation.refit import Histories
from asmp_envs.estimation.rollouts import EvaluationGrid, rollout
from asmp_envs.estimation.training import regression_metrics

RESULTS = Path(__file__).parent / "results"


def fit(data: dict, h: int, hidden: tuple[int, ...], updates: int, every: int, batch: int, clip: float | None) -> list:
    torch.manual_seed(0)
    est = Estimator(h, hidden)
    opt = torch.optim.Adam(est.parameters(), lr=1e-3)
    gen = torch.Generator().manual_seed(0)
    scale = est.target_scale
    test_hist, test_target = data["test"].batch(torch.arange(len(data["test"])))
    curve = []
    t0 = time.time()
    for step in range(1, updates + 1):
        hist, target = data["train"].batch(torch.randint(len(data["train"]), (batch,), generator=gen))
        loss = ((est(hist) - target / scale) ** 2).mean(dim=0).sum()
        opt.zero_grad(set_to_none=True)
        loss.backward()
        if clip:
            torch.nn.utils.clip_grad_norm_(est.parameters(), clip)
        opt.step()
        if step % every == 0 or step == updates:
            with torch.no_grad():
                pred = est(test_hist) * scale
            m = regression_metrics(pred, test_target)
            curve.append({"updates": step, "wall_s": time.time() - t0, **{k: m[k] for k in m if k.startswith("r2_")}})
            print(f"  {hidden} clip {clip}: {step} updates: " + ", ".join(
                f"{n} {m['r2_' + n]:.3f}" for n in ("friction", "roughness", "lin_vel_x")))  # fmt: skip
    return curve


def main() -> None:
    from asmp_envs.agents import load_agent

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir", type=Path)
    p.add_argument("--robots", type=int, default=1024)
    p.add_argument("--seconds", type=float, default=12.0)
    p.add_argument("--updates", type=int, default=4000)
    p.add_argument("--every", type=int, default=500)
    p.add_argument("--batch", type=int, default=1024)
    p.add_argument("--configs", nargs="+", default=["128,64", "256,128"])
    p.add_argument("--clip", type=float, nargs="+", default=[1.0], help="grad-norm clips to try (0: none)")
    p.add_argument("--out", type=Path, default=RESULTS / "estimator_fit.json")
    args = p.parse_args()
    torch.set_num_threads(2)
    agent = load_agent(args.run_dir)
    grid = EvaluationGrid(
        frictions=(1.0,), roughness=(0.0,), robots=1, seconds=args.seconds, command_vx=None, tiled=True,
        tiled_robots=args.robots,
    )  # fmt: skip
    t0 = time.time()
    data_roll = rollout(agent, grid, None)
    collect_s = time.time() - t0
    h = agent.estimator.history_length
    robots = np.arange(args.robots)
    data = {
        "train": Histories([data_roll], h, robots[robots % 5 != 0], stride=1),
        "test": Histories([data_roll], h, robots[robots % 5 == 0], stride=3),
    }
    print(f"collected {data_roll.valid.sum():,} valid pairs in {collect_s:.0f} s; "
          f"train {len(data['train']):,}, test {len(data['test']):,}")  # fmt: skip
    runs = []
    for config in args.configs:
        hidden = tuple(int(x) for x in config.split(","))
        for clip in args.clip:
            curve = fit(data, h, hidden, args.updates, args.every, args.batch, clip or None)
            runs.append({"hidden_sizes": list(hidden), "grad_clip": clip or None, "curve": curve})
    result = {
        "command": "python benchmarks/estimator_fit.py " + shlex.join(sys.argv[1:]),
        "machine": f"{platform.machine()}, 2 cores, torch threads 2",
        "run": str(args.run_dir),
        "data": {
            "robots": args.robots,
            "seconds": args.seconds,
            "commands": "sampled (training distribution)",
            "world": "Go1Terrain tiles, world_seed 1000",
            "train_pairs": len(data["train"]),
            "test_pairs": len(data["test"]),
            "collect_s": collect_s,
        },  # fmt: skip
        "batch_size": args.batch,
        "learning_rate": 1e-3,
        "outputs": list(OUTPUT_NAMES),
        "runs": runs,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1) + "\n")
    plot(result, args.out.with_suffix(".png"))
    print(f"wrote {args.out}")


def plot(result: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.5))
    for ax, name in zip(axes, ("friction", "roughness", "lin_vel_x"), strict=True):
        for run in result["runs"]:
            c = run["curve"]
            ax.plot([x["updates"] for x in c], [x[f"r2_{name}"] for x in c], "o-",
                    label=f"{run['hidden_sizes']} clip {run['grad_clip']}")  # fmt: skip
        ax.set(xlabel="Adam steps (batch 1024)", ylabel="held-out R²", title=name)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    main()
