"""How fast trained agents' own estimators re-sense μ when it changes along the path.

    python -m zoo.evaluate_resensing trained_agents/ppo/ASMP-Go1-Passive-v0_1 trained_agents/ppo/ASMP-Go1-Active-v0_1 \\
        --labels passive active --out benchmarks/results/asmp/resensing

Every robot walks straight at 1 m/s for 20 s over rows of 2 m type tiles (ice, gravel, brick,
grass; each row in another order); see ``asmp_envs.estimation.resensing`` for every measure.
Writes ``<out>/<label>.json`` per run and prints the table.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from asmp_envs.commands import recorded_command, shown_path
from asmp_envs.estimation.resensing import ResensingWorld, evaluate_resensing


def main(argv: list[str] | None = None) -> dict:
    from asmp_envs.agents import load_agent

    default = ResensingWorld()
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", type=Path, nargs="+")
    p.add_argument("--labels", nargs="+", default=None)
    p.add_argument("--out", type=Path, default=Path("resensing"))
    p.add_argument("--types", nargs="+", default=list(default.types))
    p.add_argument("--tile-size", type=float, default=default.tile_size)
    p.add_argument("--rows", type=int, default=default.rows)
    p.add_argument("--robots-per-row", type=int, default=default.robots_per_row)
    p.add_argument("--seconds", type=float, default=default.seconds)
    args = p.parse_args(argv)
    labels = args.labels or [r.name for r in args.runs]
    if len(labels) != len(args.runs) or len(set(labels)) != len(labels):
        p.error("--labels needs one distinct label per run")
    try:
        world = ResensingWorld(types=tuple(args.types), tile_size=args.tile_size, rows=args.rows,
                               robots_per_row=args.robots_per_row, seconds=args.seconds)  # fmt: skip
    except ValueError as e:
        p.error(str(e))
    torch.set_num_threads(2)
    args.out.mkdir(parents=True, exist_ok=True)
    results = {}
    for label, run_dir in zip(labels, args.runs, strict=True):
        agent = load_agent(run_dir)
        r = evaluate_resensing(agent, world)
        command = recorded_command("zoo.evaluate_resensing", argv)
        r.update(run=shown_path(run_dir), label=label, env_id=agent.env_id, command=command)
        (args.out / f"{label}.json").write_text(json.dumps(r, indent=1) + "\n")
        results[label] = r
        at = r["at_1s"]
        means = " / ".join(f"{v['mean_estimate']:.2f}" if v["mean_estimate"] is not None else "–"
                           for v in r["mean_estimate_by_type"].values())  # fmt: skip
        print(f"{label}: |μ̂ − μ| {world.horizon_s:g} s after entry {at['mean_abs_error']:.3f} "
              f"({at['fraction_within_tolerance']:.0%} within {world.tolerance}); median time to converge "
              f"{r['time_to_converge_s']['median']} s; mean estimate {'/'.join(world.types)}: {means}; "
              f"falls {r['falls']} of {r['robots']}")  # fmt: skip
    return results


if __name__ == "__main__":
    main()
