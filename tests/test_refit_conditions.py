"""benchmarks/asmp_refit_conditions.py: the refit fitted in the estimator stage's world, on a tiny grid."""

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
spec = importlib.util.spec_from_file_location("asmp_refit_conditions", ROOT / "benchmarks" / "asmp_refit_conditions.py")
refit_conditions = importlib.util.module_from_spec(spec)
spec.loader.exec_module(refit_conditions)
AGENT = ROOT / "trained_agents" / "ppo" / "ASMP-Go1-Active-v0_1"


@pytest.mark.slow
def test_the_stage_world_redraws_mu_and_the_arms_score_the_same_held_out_grid_robots(tmp_path):
    from asmp_envs.agents import load_agent
    from asmp_envs.estimation.rollouts import EvaluationGrid, rollout

    agent = load_agent(AGENT)
    grid = EvaluationGrid(robots=1, seconds=5, tiled_robots=8, world_seed=0)
    world = refit_conditions.STAGE_WORLD
    redrawn = rollout(refit_conditions.InWorld(agent, friction_redraw_s=2.0, **world), grid, None, False, seed=5)
    kept = rollout(refit_conditions.InWorld(agent, friction_redraw_s=None, **world), grid, None, False, seed=5)
    changes = [len(np.unique(redrawn.target[:, i, 0])) for i in range(8)]
    assert changes == [3] * 8  # μ at 0 s, 2 s and 4 s
    assert all(len(np.unique(kept.target[:, i, 0])) == 1 for i in range(8))

    args = ["--label", "tiny", "--out", str(tmp_path), "--robots", "1", "--seconds", "3", "--stage-rollouts", "1",
            "--max-epochs", "1"]  # fmt: skip
    res = refit_conditions.main([str(AGENT), *args])
    assert json.loads((tmp_path / "tiny.json").read_text())["label"] == "tiny"
    samples = {arm: r["samples"] for arm, r in res["refits"].items()}
    assert set(samples) == {"grid", "stage", "stage_no_redraw"} and len(set(samples.values())) == 1
    for arm, ratio in res["own_over_refit"].items():
        assert ratio["friction_loss"] == res["own"]["friction_loss"] / res["refits"][arm]["friction_loss"]
