"""Where an own estimator's gap to its refit comes from: the conditions it was fitted in, or how.

    python benchmarks/asmp_refit_conditions.py RUN --label LABEL --out benchmarks/results/asmp/paper/refit_conditions

``zoo.evaluate_estimation``'s refit fits a fresh estimator on the frozen policy's rollouts on the
grid's own worlds and scores it on their held-out robots. The concurrent estimator's last stage
fitted it elsewhere: 8 m tiles of random roughness (0–4 cm) on the training world (world 0), μ
drawn per robot and redrawn every 2 s, walking at 1 m/s. Here the same refit (schedule, shape, split sizes,
``asmp_envs.estimation.refit``) is fitted on rollouts of the frozen policy in those conditions,
once with the redraws (``stage``) and once without (``stage_no_redraw``), and scored on the same
held-out grid robots as the grid's refit (``grid``). If ``stage`` scores like the own estimator,
the conditions explain the gap; if like ``grid``, the way the concurrent estimator learns does.
Writes ``<out>/<label>.json``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from asmp_envs.agents import load_agent
from asmp_envs.commands import recorded_command, shown_path
from asmp_envs.estimation.metrics import on_policy_metrics
from asmp_envs.estimation.refit import refit
from asmp_envs.estimation.rollouts import EvaluationGrid, rollout

# The paper queue's curriculum_anneal stage (benchmarks/trials/paper.yml; the mixed stage after it keeps
# its tiles): its world.
STAGE_WORLD = {"tile_size": 8.0, "tile_rows": 4, "tile_cols": 4}  # on world 0, the training world
STAGE_REDRAW_S = 2.0
SCORES = ("friction_loss", "roughness_loss", "r2_friction", "r2_roughness", "spearman_mu", "samples")


class InWorld:
    """An agent whose envs get ``overrides`` on top of what a rollout asks for."""

    def __init__(self, agent, **overrides) -> None:
        self.agent, self.overrides = agent, overrides
        self.model, self.estimation, self.estimator = agent.model, agent.estimation, agent.estimator

    def make_env(self, num_envs: int, seed: int, **task_overrides):
        return self.agent.make_env(num_envs, seed, **(task_overrides | self.overrides))


def main(argv: list[str] | None = None) -> dict:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", type=Path)
    p.add_argument("--label", required=True)
    p.add_argument("--out", type=Path, default=Path("refit_conditions"))
    p.add_argument(
        "--stage-rollouts", type=int, default=4, help="rollouts per stage arm, as many robots as a grid world"
    )
    p.add_argument("--max-epochs", type=int, default=30)
    p.add_argument("--robots", type=int, default=EvaluationGrid().robots, help="robots per grid cell")
    p.add_argument("--seconds", type=float, default=EvaluationGrid().seconds)
    args = p.parse_args(argv)
    if args.stage_rollouts < 1:
        p.error("--stage-rollouts must be >= 1")
    torch.set_num_threads(2)
    agent = load_agent(args.run)
    grid = EvaluationGrid(robots=args.robots, seconds=args.seconds)
    scored = [rollout(agent, grid, r) for r in grid.roughness] + [rollout(agent, grid, None)]
    h, hidden = agent.estimator.history_length, agent.estimator.hidden_sizes
    fits = {"grid": refit(scored, h, hidden, max_epochs=args.max_epochs)}
    n = len(grid.frictions) * grid.robots
    for arm, redraw in (("stage", STAGE_REDRAW_S), ("stage_no_redraw", None)):
        world = InWorld(agent, friction_redraw_s=redraw, **STAGE_WORLD)
        stage_grid = EvaluationGrid(robots=args.robots, seconds=args.seconds, tiled_robots=n, world_seed=0)
        fit_on = [rollout(world, stage_grid, None, seed=grid.seed + 10 + k) for k in range(args.stage_rollouts)]
        fits[arm] = refit(scored, h, hidden, max_epochs=args.max_epochs, fit_on=fit_on)
    own = on_policy_metrics(scored, grid)["grid"]
    result = {
        "label": args.label,
        "run": shown_path(args.run),
        "command": recorded_command("benchmarks/asmp_refit_conditions.py", argv),
        "stage_world": {**STAGE_WORLD, "world_seed": 0, "friction_redraw_s": STAGE_REDRAW_S, "command": "1 m/s"},
        "own": {k: own[k] for k in SCORES if k in own},
        "refits": {arm: {k: f["grid"][k] for k in SCORES} | {"samples_fit": f["samples"]} for arm, f in fits.items()},
        "own_over_refit": {
            arm: {k: own[k] / f["grid"][k] for k in ("friction_loss", "roughness_loss")} for arm, f in fits.items()
        },
    }
    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / f"{args.label}.json"
    path.write_text(json.dumps(result, indent=1, default=float) + "\n")
    for arm, ratio in result["own_over_refit"].items():
        f = result["refits"][arm]
        print(f"{arm:<16} refit friction {f['friction_loss']:.4f} roughness {f['roughness_loss']:.4f}  "
              f"own / refit {ratio['friction_loss']:.2f} / {ratio['roughness_loss']:.2f}")  # fmt: skip
    print(f"wrote {path}")
    return result


if __name__ == "__main__":
    main()
