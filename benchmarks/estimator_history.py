"""Ablation of the estimator's history length on frozen behaviours (the notebook's last section).

    python benchmarks/estimator_history.py logs/recipe/passive_critic_robot/ppo/ASMP-Go1-Passive-v0_1 \
        logs/recipe/active_critic_robot_w3/ppo/ASMP-Go1-Active-v0_2 --labels passive_critic_robot \
        active_critic_robot_w3 --out benchmarks/results/asmp/estimator_history

For each agent: its rollouts on ``zoo.evaluate_estimation``'s constant-μ grid, then a fresh
estimator per history length H (default 1, 5, 10, 20 and 30 observations, i.e. 0.02–0.6 s; H may
exceed the agent's own 30, and every H is scored on the same steps, those with the longest H's
observations behind them), fitted and scored as that command's refit measure is
(``asmp_envs.estimation.evaluation.history_ablation``). The policies
are not retrained per H: this measures how much of the past the estimate needs from a given
behaviour. Writes ``<out>/estimator_history.json`` and ``.png``; a label already in the JSON is
reused unless ``--force``.
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path

from asmp_envs.estimation.evaluation import EvaluationGrid, history_ablation


def plot(results: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    for label, r in results.items():
        lengths = [int(n) for n in r["lengths"]]
        for k, key in enumerate(("friction_loss", "roughness_loss")):
            ax[k].plot(lengths, [r["lengths"][str(n)][key] for n in lengths], "o-", label=label)
    ax[0].set(xlabel="estimator history (observations, 50 Hz)", ylabel="friction loss (refit, grid)")
    ax[1].set(xlabel="estimator history (observations, 50 Hz)", ylabel="roughness loss (refit, grid)")
    for a in ax:
        a.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv: list[str] | None = None) -> dict:
    from asmp_envs.agents import load_agent

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", type=Path, nargs="+")
    p.add_argument("--labels", nargs="+", default=None)
    p.add_argument("--lengths", type=int, nargs="+", default=[1, 5, 10, 20, 30])
    p.add_argument("--out", type=Path, default=Path("estimator_history"))
    default = EvaluationGrid()
    p.add_argument("--frictions", type=float, nargs="+", default=list(default.frictions))
    p.add_argument("--roughness", type=float, nargs="+", default=list(default.roughness))
    p.add_argument("--robots", type=int, default=default.robots)
    p.add_argument("--seconds", type=float, default=default.seconds)
    p.add_argument("--refit-max-epochs", type=int, default=30)
    p.add_argument("--force", action="store_true")
    args = p.parse_args(argv)
    labels = args.labels or [r.name for r in args.runs]
    if len(labels) != len(args.runs):
        p.error(f"{len(args.runs)} runs but {len(labels)} labels")
    grid = EvaluationGrid(
        frictions=tuple(args.frictions), roughness=tuple(args.roughness), robots=args.robots, seconds=args.seconds,
        tiled=False,
    )  # fmt: skip
    path = args.out / "estimator_history.json"
    saved = json.loads(path.read_text()) if path.is_file() else {"results": {}}
    results = saved["results"]
    same_grid = json.loads(json.dumps(grid.to_dict()))  # as it reads back from the JSON
    for run, label in zip(args.runs, labels, strict=True):
        if label in results and not args.force and results[label]["grid"] == same_grid:
            print(f"{label}: kept from {path}")
            continue
        results[label] = history_ablation(load_agent(run), grid, tuple(args.lengths), max_epochs=args.refit_max_epochs)
        results[label]["run"] = str(run)
        args.out.mkdir(parents=True, exist_ok=True)
        command = "python benchmarks/estimator_history.py " + shlex.join(sys.argv[1:] if argv is None else argv)
        path.write_text(json.dumps({"command": command, "results": results}, indent=1) + "\n")
    for label, r in results.items():
        cells = ", ".join(f"H={n}: {v['friction_loss']:.3f}" for n, v in r["lengths"].items())
        print(f"{label}: friction loss {cells}")
    plot(results, args.out / "estimator_history.png")
    return results


if __name__ == "__main__":
    main()
