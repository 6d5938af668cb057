"""Do an agent's falls come from its estimate or from its gait? Falls on one constant-roughness world
with the policy reading its own estimator's ê (as trained), and the same robots with the policy
reading the true parameters in ê's place (the ``oracle`` variant's observation: true μ, roughness
and trunk velocity). Same seeds, same deterministic policy: only what ê holds differs.

    python benchmarks/falls_true_estimate.py RUN [RUN ...] --labels a b --roughness 0.04 --robots 96 \
        --seed 777 --out benchmarks/results/asmp/falls_true_estimate.json

If the falls drop to the partner's with the true parameters, the estimate's error on that ground is
what trips the policy; if not, the behaviour itself is.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

import numpy as np

from asmp_envs.agents import load_agent
from asmp_envs.estimation.rollouts import EvaluationGrid, rollout

MUS = (0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0)


def falls_by_mu(agent, grid: EvaluationGrid, roughness: float) -> dict:
    r = rollout(agent, grid, roughness, show_progress=False)
    by_mu = {f"{m:g}": int(r.fell[r.robot_mu == m].sum()) for m in grid.frictions}
    # the estimator's friction error over the robots' first episode (what the policy reads when not swapped)
    err = (r.estimate[..., 0] - r.target[..., 0])[r.valid]
    return {"falls": int(r.fell.sum()), "robots": int(len(r.fell)), "falls_by_mu": by_mu,
            "friction_loss": float(np.mean(err**2))}  # fmt: skip


def main(argv: list[str] | None = None) -> dict:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="+")
    p.add_argument("--labels", nargs="+")
    p.add_argument("--roughness", type=float, default=0.04)
    p.add_argument("--frictions", type=float, nargs="+", default=list(MUS))
    p.add_argument("--robots", type=int, default=96, help="robots per μ")
    p.add_argument("--seconds", type=float, default=20.0)
    p.add_argument("--seed", type=int, default=777)
    p.add_argument("--out", type=Path)
    a = p.parse_args(argv)
    labels = a.labels or [Path(r).parent.parent.name for r in a.runs]
    if len(labels) != len(a.runs):
        p.error("give one label per run")
    grid = EvaluationGrid(frictions=tuple(a.frictions), roughness=(a.roughness,), robots=a.robots,
                          seconds=a.seconds, tiled=False, seed=a.seed)  # fmt: skip
    result: dict = {"command": " ".join(["python", "benchmarks/falls_true_estimate.py", *sys.argv[1:]])
                    if argv is None else None, "grid": grid.to_dict(), "agents": {}}  # fmt: skip
    for run, label in zip(a.runs, labels, strict=True):
        agent = load_agent(run)
        if agent.estimation is None or not agent.estimation.observes_estimate:
            p.error(f"{run}: its policy does not read an estimate")
        t0 = time.time()
        own = falls_by_mu(agent, grid, a.roughness)
        agent.estimation = dataclasses.replace(agent.estimation, variant="oracle")
        true = falls_by_mu(agent, grid, a.roughness)
        result["agents"][label] = {"run": run, "own_estimate": own, "true_parameters": true,
                                   "wall_clock_s": round(time.time() - t0, 1)}  # fmt: skip
        print(f"{label}: falls {own['falls']} reading ê, {true['falls']} reading the truth, of {own['robots']}"
              f" (ê's friction loss {own['friction_loss']:.3f})", flush=True)
    if a.out:
        a.out.parent.mkdir(parents=True, exist_ok=True)
        a.out.write_text(json.dumps(result, indent=1) + "\n")
    return result


if __name__ == "__main__":
    main()
