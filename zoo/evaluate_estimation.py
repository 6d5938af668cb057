"""Estimation evaluation of trained agents, in the paper's units (Figure 5b, Figure 8's table).

    python -m zoo.evaluate_estimation logs/ppo/ASMP-Go1-Passive-v0_1 logs/ppo/ASMP-Go1-Active-v0_1 \
        --labels passive active --reference passive --out benchmarks/results/asmp/estimation
    python -m zoo.evaluate_estimation RUN --frictions 0.5 1 2 --roughness 0 --robots 8 --seconds 5

For each run: on-policy scores of its own concurrent estimator, and a data-informativeness refit
(a fresh estimator of the same architecture fitted on the frozen policy's data), on a grid of
constant-terrain worlds (default μ every 0.25 from 0.25 to 3.0 × roughness 0, 2 and 4 cm, 32
robots per cell, 20 s at 1 m/s) and on a tiled world; see ``asmp_envs.estimation.evaluation``
for every convention. Writes ``<out>/<label>.json`` per run (kept: a later call with the same
grid reuses it unless ``--force``), ``<out>/summary.json`` with ratios to ``--reference``, and
PNG figures (``--no-summary``: the run JSONs only).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch

from asmp_envs.commands import recorded_command, shown_path
from asmp_envs.estimation.evaluation import EvaluationGrid, compare, evaluate_agent
from asmp_envs.estimation.plots import plot


def _fmt(x) -> str:
    return "–" if x is None else f"{x:.3f}"


def main(argv: list[str] | None = None) -> dict:
    from asmp_envs.agents import load_agent, weights_sha256

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", type=Path, nargs="+")
    p.add_argument("--labels", nargs="+", default=None, help="one per run (default: the run folder names)")
    p.add_argument("--reference", default=None, help="label whose losses the ratios divide by (default: the first)")
    p.add_argument("--model", default="final")
    p.add_argument("--out", type=Path, default=Path("estimation_evaluation"))
    default = EvaluationGrid()
    p.add_argument("--frictions", type=float, nargs="+", default=list(default.frictions))
    p.add_argument("--roughness", type=float, nargs="+", default=list(default.roughness))
    p.add_argument("--robots", type=int, default=default.robots, help="robots per (μ, roughness) cell")
    p.add_argument("--seconds", type=float, default=default.seconds)
    p.add_argument("--no-tiled", action="store_true", help="skip the tiled world")
    p.add_argument("--sampled-commands", action="store_true",
                   help="the env's sampled commands (the training distribution) instead of 1 m/s forward; "
                   "the speed error is then against each robot's own command")  # fmt: skip
    p.add_argument("--seed", type=int, default=default.seed)
    p.add_argument("--refit-stride", type=int, default=4, help="use every n-th valid step for the refit")
    p.add_argument("--refit-seed", type=int, default=0, help="the refit's initialisation and batch order")
    p.add_argument("--refit-max-epochs", type=int, default=30,
                   help="the refit's epochs (its learning rate is cosine-annealed to 0 over them)")  # fmt: skip
    p.add_argument("--continuous-refit", action="store_true",
                   help="also a refit fitted on rollouts with μ drawn from the grid's range per robot and the "
                   "roughness levels in between (not the grid's values), scored on the held-out robots")  # fmt: skip
    p.add_argument("--force", action="store_true", help="recompute runs that already have a result file")
    p.add_argument("--no-summary", action="store_true",
                   help="write each run's JSON only (no summary.json, no figures): for drivers that score one run "
                   "at a time into a shared folder and make their own tables")  # fmt: skip
    args = p.parse_args(argv)
    labels = args.labels or [r.name for r in args.runs]
    if len(labels) != len(args.runs) or len(set(labels)) != len(labels):
        p.error("--labels needs one distinct label per run")
    try:
        grid = EvaluationGrid(
            frictions=tuple(args.frictions), roughness=tuple(args.roughness), robots=args.robots,
            seconds=args.seconds, tiled=not args.no_tiled, seed=args.seed,
            command_vx=None if args.sampled_commands else default.command_vx,
        )  # fmt: skip
    except ValueError as e:
        p.error(str(e))
    torch.set_num_threads(2)
    args.out.mkdir(parents=True, exist_ok=True)
    results = {}
    for label, run_dir in zip(labels, args.runs, strict=True):
        path = args.out / f"{label}.json"
        if path.is_file() and not args.force:
            cached = json.loads(path.read_text())
            same_grid = cached.get("grid") == json.loads(json.dumps(grid.to_dict()))
            complete = "refit_continuous" in cached or not args.continuous_refit
            # the same folder retrained (a stage run again into its log folder) is not the same agent
            same_run = cached.get("run") == shown_path(run_dir) and run_dir.is_dir()
            same_agent = same_run and cached.get("weights_sha256") == weights_sha256(run_dir, args.model)
            if same_grid and complete and same_agent:
                print(f"{label}: reusing {path}")
                results[label] = cached
                continue
        agent = load_agent(run_dir, args.model)
        print(f"{label}: evaluating {run_dir} ({agent.env_id})")
        refit_kwargs = {"stride": args.refit_stride, "max_epochs": args.refit_max_epochs, "seed": args.refit_seed}
        r = evaluate_agent(agent, grid, refit_kwargs, continuous_refit=args.continuous_refit)
        r.update(run=shown_path(run_dir), model=shown_path(agent.model_path), env_id=agent.env_id, label=label)
        r["weights_sha256"] = weights_sha256(run_dir, args.model)
        path.write_text(json.dumps(r, indent=1, default=float) + "\n")
        results[label] = r
    if args.no_summary:
        return {"table": {}}
    summary = compare(results, args.reference or labels[0])
    summary["command"] = recorded_command("zoo.evaluate_estimation", argv)
    (args.out / "summary.json").write_text(json.dumps(summary, indent=1, default=float) + "\n")
    for path in plot(results, args.out):
        print(f"wrote {path}")
    print(f"\n{'label':<22} {'variant':<8} {'fric on-pol':>11} {'fric refit':>10} {'rough on-pol':>12} "
          f"{'ρ(μ)':>6} {'torque':>7} {'slip':>6} {'|vx-cmd|':>8} {'falls':>6}")  # fmt: skip
    for label, row in summary["table"].items():
        print(
            f"{label:<22} {row['variant']:<8} {_fmt(row.get('on_policy_grid_friction_loss_ratio')):>11} "
            f"{_fmt(row.get('refit_grid_friction_loss_ratio')):>10} "
            f"{_fmt(row.get('on_policy_grid_roughness_loss_ratio')):>12} "
            f"{_fmt(row.get('on_policy_grid_spearman_mu')):>6} {row['torque_ratio']:>7.2f} "
            f"{row['foot_slip_speed']:>6.3f} {row['mean_speed_error']:>8.3f} {row['falls_at_mu_ge_0_5']:>6d}"
        )
    print(f"wrote {args.out / 'summary.json'}")
    return summary


if __name__ == "__main__":
    np.set_printoptions(precision=3)
    main()
