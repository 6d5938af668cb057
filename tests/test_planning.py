"""Planning: A* against an independent Dijkstra, cost maps, cost functions, the path follower."""

import json
import math

import numpy as np
import pytest

from asmp_envs.cameras import Camera
from asmp_envs.planning.astar import astar, dijkstra_reference, path_cost
from asmp_envs.planning.costmap import (
    CostMap,
    GroundGrid,
    image_to_grid,
)
from asmp_envs.planning.costs import CostFunction
from asmp_envs.vision.bins import FRICTION_BIN_CENTERS


@pytest.mark.parametrize("seed", range(6))
def test_astar_finds_the_cost_of_an_independent_dijkstra_on_random_maps(seed):
    rng = np.random.default_rng(seed)
    shape = (int(rng.integers(5, 40)), int(rng.integers(5, 40)))
    cost = rng.uniform(0.2, 4.0, size=shape)
    cost[rng.random(shape) < 0.25] = np.inf
    cost[rng.random(shape) < 0.05] = 0.0  # free cells are allowed (the heuristic is then 0)
    start, goal = (0, 0), (shape[0] - 1, shape[1] - 1)
    cost[start] = cost[goal] = 1.0
    ref = dijkstra_reference(cost, start, goal, resolution=0.1)
    if not math.isfinite(ref):
        with pytest.raises(ValueError, match="cannot be reached"):
            astar(cost, start, goal, 0.1)
        return
    for heuristic in (True, False):
        path = astar(cost, start, goal, 0.1, heuristic=heuristic)
        assert path.cost == pytest.approx(ref, rel=1e-12, abs=1e-12)
        assert path.cost == pytest.approx(path_cost(cost, path.cells, 0.1), rel=1e-12, abs=1e-12)
        assert tuple(path.cells[0]) == start and tuple(path.cells[-1]) == goal
        assert np.isfinite(cost[path.cells[:, 0], path.cells[:, 1]]).all()


def test_astar_edge_cost_is_step_length_times_the_mean_of_the_two_cells():
    cost = np.array([[1.0, 3.0], [5.0, 2.0]])
    # straight: 0.5 m x (1 + 3) / 2; diagonal: 0.5 √2 m x (1 + 2) / 2 is cheaper than either L
    assert astar(cost, (0, 0), (0, 1), 0.5).cost == pytest.approx(0.5 * 2.0)
    path = astar(cost, (0, 0), (1, 1), 0.5)
    assert path.cost == pytest.approx(0.5 * math.sqrt(2) * 1.5) and len(path.cells) == 2
    # no cutting the corner of an impassable cell
    cost = np.array([[1.0, np.inf], [1.0, 1.0]])
    path = astar(cost, (0, 0), (1, 1), 1.0)
    assert len(path.cells) == 3 and path.cost == pytest.approx(2.0)


def test_astar_refuses_bad_input_clearly():
    cost = np.ones((4, 4))
    with pytest.raises(ValueError, match="off the map"):
        astar(cost, (0, 0), (4, 0))
    with pytest.raises(ValueError, match="off the map"):
        astar(cost, (-1, 0), (3, 3))
    blocked = cost.copy()
    blocked[3, 3] = np.inf
    with pytest.raises(ValueError, match="goal cell \\(3, 3\\) is impassable"):
        astar(blocked, (0, 0), (3, 3))
    wall = cost.copy()
    wall[:, 2] = np.inf
    with pytest.raises(ValueError, match="cannot be reached"):
        astar(wall, (0, 0), (0, 3))
    bad = cost.copy()
    bad[1, 1] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        astar(bad, (0, 0), (3, 3))
    bad[1, 1] = -1.0
    with pytest.raises(ValueError, match="negative"):
        astar(bad, (0, 0), (3, 3))
    with pytest.raises(ValueError, match="resolution"):
        astar(cost, (0, 0), (3, 3), resolution=0.0)


def _cost_function(task="drag"):
    mu = np.array([0.25, 1.0, 2.0, 3.0])
    return CostFunction(task, mu, np.array([0.3, 0.9, 0.7, 0.5]), np.zeros(4), 1.0)


def test_cost_function_passes_through_its_points_and_holds_its_ends():
    cf = _cost_function()
    np.testing.assert_allclose(cf.speed_at([0.25, 1.0, 2.0, 3.0]), [0.3, 0.9, 0.7, 0.5])
    assert cf.speed_at(0.1) == pytest.approx(0.3) and cf.speed_at(5.0) == pytest.approx(0.5)
    fine = cf.speed_at(np.linspace(0.25, 3.0, 100))
    assert fine.max() <= 0.9 + 1e-9  # PCHIP does not overshoot the data
    np.testing.assert_allclose(cf.seconds_per_metre(2.0), 1 / 0.7)
    with pytest.raises(ValueError, match="increasing"):
        CostFunction("x", np.array([1.0, 1.0]), np.array([1.0, 1.0]), np.zeros(2))


def test_cost_map_is_the_expected_cost_over_bins_not_the_cost_of_the_expected_mu():
    cam = Camera(8, 6, 60.0, np.array([0.0, 0.0, 5.0]), np.eye(3))  # looking straight down
    grid = GroundGrid.covering((-0.5, 0.5), (-0.5, 0.5), 0.25)
    cf = _cost_function()
    probs = np.zeros((6, 8, 20))
    lo, hi = 0, 19  # half the mass on the lowest bin, half on the highest
    probs[..., lo] = probs[..., hi] = 0.5
    cmap = CostMap.from_distribution(probs, cam, grid, cf)
    expected = 0.5 * (cf.seconds_per_metre(FRICTION_BIN_CENTERS[lo]) + cf.seconds_per_metre(FRICTION_BIN_CENTERS[hi]))
    of_mean = cf.seconds_per_metre(0.5 * (FRICTION_BIN_CENTERS[lo] + FRICTION_BIN_CENTERS[hi]))
    np.testing.assert_allclose(cmap.cost, expected)
    assert abs(expected - of_mean) > 0.5  # the test can tell the two apart
    with pytest.raises(ValueError, match="probabilities"):
        CostMap.from_distribution(probs[..., :5], cam, grid, cf)


def test_camera_rays_meet_the_ground_where_projection_puts_them():
    rot = np.array([[1.0, 0, 0], [0, np.cos(0.4), -np.sin(0.4)], [0, np.sin(0.4), np.cos(0.4)]])  # tilted
    cam = Camera(64, 48, 50.0, np.array([1.0, -2.0, 6.0]), rot)
    xy = cam.ground_points()
    ok = np.isfinite(xy).all(-1)
    assert ok.mean() > 0.9
    u, v, depth = cam.project(np.concatenate([xy[ok], np.zeros((ok.sum(), 1))], -1))
    vv, uu = np.nonzero(ok)
    np.testing.assert_allclose(u, uu, atol=1e-6)
    np.testing.assert_allclose(v, vv, atol=1e-6)
    assert (depth > 0).all()
    # a per-pixel map sampled on the ground comes back where it was; off the image is NaN
    grid = GroundGrid.covering((-20.0, 20.0), (-20.0, 20.0), 0.5)
    sampled = image_to_grid(np.full((48, 64), 7.0), cam, grid)
    assert np.nanmin(sampled) == pytest.approx(7.0) and np.isnan(sampled).any()


def test_plan_on_a_cost_map_prefers_the_cheap_detour_and_refuses_points_off_the_map():
    grid = GroundGrid.covering((0.0, 10.0), (0.0, 10.0), 0.1)
    cost = np.ones(grid.shape)
    cost[20:80, 45:55] = 10.0  # a slow band across the straight line
    cmap = CostMap(cost, grid, "drag")
    plan = cmap.plan((2.0, 5.0), (8.0, 5.0))
    assert plan.length_m > 6.0 and plan.cost_s < 10.0 * 1.0 + 5.0  # it went round, not through
    assert plan.xy[0] == pytest.approx([2.05, 5.05], abs=0.06)
    assert plan.smooth_cost_s <= plan.cost_s * (1 + 1e-9) and len(plan.smooth_xy) >= 3  # still round the band
    # on uniform ground the 8-connected optimum is a staircase; the waypoints are the straight line
    flat = CostMap(np.ones(grid.shape), grid, "free").plan((1.0, 1.0), (9.0, 3.0))
    assert len(flat.smooth_xy) == 2 and flat.smooth_cost_s == pytest.approx(np.hypot(8.0, 2.0), rel=0.02)
    assert flat.cost_s > flat.smooth_cost_s
    with pytest.raises(ValueError, match="off the cost map"):
        cmap.plan((2.0, 5.0), (12.0, 5.0))


def test_cost_function_command_writes_json_and_png(tmp_path):
    from asmp_envs.planning import costs

    out = tmp_path / "cf.json"
    costs.main(["--seeds", "0", "--robots", "2", "--seconds", "1", "--frictions", "0.5", "2.0", "--out", str(out)])
    result = json.loads(out.read_text())
    assert set(result["tasks"]) == {"free", "drag"} and result["tasks"]["drag"]["payload_mass"] == 1.0
    assert len(result["agent_model_sha256"]) == 64 and out.with_suffix(".png").is_file()
    for task in ("free", "drag"):
        t = result["tasks"][task]
        assert len(t["speed_mean"]) == 2 and all(np.isfinite(t["speed_mean"]))
        assert CostFunction.load(out, task).seconds_per_metre(1.0) > 0
    with pytest.raises(ValueError, match="no task"):
        CostFunction.load(out, "swim")


def test_the_follower_walks_the_shipped_agent_along_a_path_and_films_it(tmp_path):
    from asmp_envs.agents import DEFAULT_AGENT, load_agent
    from asmp_envs.planning.follower import execute_path

    agent = load_agent(DEFAULT_AGENT)
    path = np.array([[-5.0, 0.0], [-2.0, 0.0], [-1.0, 1.0]])
    video = tmp_path / "follow.mp4"
    ex = execute_path(
        agent, path, runs=2, max_seconds=10.0, video=video, overhead={"pos": [-3, 0, 8]},
        show_progress=False, tile_rows=8, tile_cols=8, roughness_levels=None, tile_roughness=None,
    )  # fmt: skip
    summary = ex.summary()
    assert summary["arrived"] == 2 and summary["falls"] == 0, summary
    assert 3.0 < summary["time_mean_s"] < 8.0  # 4.4 m at about 1 m/s
    assert summary["max_deviation_m"] < 0.5
    assert video.stat().st_size > 1000


def test_figure7_experiment_runs_end_to_end_at_a_tiny_size(tmp_path):
    from asmp_envs.planning import experiment

    mu = [0.25, 1.6, 3.0]
    tasks = {
        "free": {"payload_mass": 0.0, "speed_mean": [0.5, 1.0, 1.0], "speed_std": [0, 0, 0]},
        "drag": {"payload_mass": 1.0, "speed_mean": [0.9, 0.8, 0.4], "speed_std": [0, 0, 0]},
    }
    costs = tmp_path / "cf.json"
    costs.write_text(json.dumps({"frictions": mu, "tasks": tasks}))
    # a vision model that reads friction from colour: grey-ish pavement 1.6, green grass 3.0
    from asmp_envs.vision.model import save_model, train_head

    rng = np.random.default_rng(0)
    grey = rng.uniform(0.3, 0.45, size=(1500, 1)) * np.ones((1, 3))
    green = np.stack([rng.uniform(0.15, 0.5, 1500), rng.uniform(0.45, 0.8, 1500), rng.uniform(0.1, 0.3, 1500)], 1)
    head, _ = train_head(
        np.concatenate([grey, green]), np.r_[np.full(1500, 1.6), np.full(1500, 3.0)], epochs=20, lr=1e-2
    )
    save_model(tmp_path / "colour.pt", head, "rgb")
    result = experiment.run(
        experiment.DEFAULT_AGENT, costs, tmp_path, runs=1, video=False, max_seconds=1.0,
        vision_models={"colour": tmp_path / "colour.pt"},
    )  # fmt: skip
    predicted = result["plans_from_prediction"]["colour"]
    assert predicted["mean_predicted_mu"]["grass"] > predicted["mean_predicted_mu"]["pavement"]
    assert predicted["drag"]["follows"] in ("sidewalk", "shortcut") and predicted["rmse_vs_true_mu"] < 1.5
    assert 1.12 < result["scene"]["length_ratio"] < 1.14  # the paper's 26 s / 23 s, fixed before any run
    # grass costs 2.5 s/m dragging against 1.25 on pavement: the sidewalk; walking they cost the same
    assert result["plans"]["drag"]["follows"] == "sidewalk"
    assert result["plans"]["free"]["follows"] == "shortcut"
    assert set(result["executions"]) == {"free/sidewalk", "free/shortcut", "drag/sidewalk", "drag/shortcut"}
    assert (tmp_path / "figure7.png").is_file()
