"""Open loop against closed loop: is a Passive-SE estimator that scores worse after more training
worse on the same data (it drifted), or only on the behaviour its new estimates cause (feedback)?

    python benchmarks/asmp_estimator_openloop.py \\
        benchmarks/results/asmp/paper/runs/passive_s0/ppo/ASMP-Go1-Passive-v0_1 \\
        logs/recipe/passive_paper_s0_estfit/ppo/ASMP-Go1-Passive-v0_1/estimator_999424_steps.pt \\
        logs/recipe/passive_paper_s0_estfit/ppo/ASMP-Go1-Passive-v0_1/estimator.pt \\
        --out benchmarks/results/asmp/recipe/estfit_openloop.json

The agent of RUN walks the evaluation's constant-μ grid (``zoo.evaluate_estimation``'s default:
μ 0.25 … 3.0 × roughness 0 / 2 / 4 cm, 32 robots per cell, 20 s at 1 m/s) with its own estimator
in the loop; then each estimator checkpoint given reads the same histories (open loop). The
friction loss per roughness and over all, for its own estimator (which reproduces the
on-policy score) and for each checkpoint.
"""

from __future__ import annotations

import argparse
import copy
import json
import shlex
import sys
from pathlib import Path

import numpy as np
import torch

from asmp_envs.agents import load_agent
from asmp_envs.estimation.estimator import load_checkpoint
from asmp_envs.estimation.refit import Histories, predict_histories
from asmp_envs.estimation.rollouts import EvaluationGrid, rollout


def friction_losses(estimator: torch.nn.Module, rollouts, history_length: int) -> dict[str, float]:
    """Mean squared friction error per rollout (every robot, every valid step) and over all."""
    out, sq = {}, []
    for r in rollouts:
        pred, target = predict_histories(estimator, Histories([r], history_length, np.arange(r.obs.shape[1]), 1))
        sq.append((pred[:, 0] - target[:, 0]) ** 2)
        out[r.name] = float(sq[-1].mean())
    out["all"] = float(np.concatenate(sq).mean())
    return out


def main(argv: list[str] | None = None) -> dict:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", type=Path, help="the run whose agent walks (its own estimator in the loop)")
    p.add_argument("checkpoints", type=Path, nargs="+", help="estimator checkpoints that read the same histories")
    p.add_argument("--out", type=Path, required=True)
    args = p.parse_args(argv)
    torch.set_num_threads(2)
    agent = load_agent(args.run)
    grid = EvaluationGrid()
    rollouts = [rollout(agent, grid, r, show_progress=False) for r in grid.roughness]
    h = agent.estimation.history_length
    command = "python benchmarks/asmp_estimator_openloop.py " + shlex.join(sys.argv[1:] if argv is None else argv)
    own = friction_losses(agent.estimator, rollouts, h)
    result = {"command": command, "grid": grid.to_dict(), "own estimator (closed loop)": own}
    for path in args.checkpoints:
        est = copy.deepcopy(agent.estimator)
        est.load_state_dict(load_checkpoint(path)["state_dict"])
        est.eval()
        result[str(path)] = friction_losses(est, rollouts, h)
    args.out.write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps(result, indent=1))
    return result


if __name__ == "__main__":
    main()
