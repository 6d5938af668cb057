"""The paper's planning experiment (Section 4, Figure 7), in simulation.

The scene is fixed here, before anything ran on it: an L-shaped pavement sidewalk (μ 1.6, one
1 m tile wide) around a grass patch (μ 3.0, everywhere else), on a 30 × 12 m world of 1 m
tiles. The robot goes from the sidewalk's west end S to its north end G: along the sidewalk
21 m east then 3 m north (24 m), or straight across the grass (21.2 m), a ratio of 1.13 (the
paper's 26 s / 23 s). An overhead camera 21 m up sees the whole scene.

For each task (free walking; dragging a payload) the planner builds the cost map from the
overhead image's per-pixel μ (the true μ, and with ``--vision-model`` the vision model's 20-bin
prediction of the overhead image), runs A*, and both candidate paths (sidewalk and shortcut) are
walked ``runs`` times in both tasks by the path follower.

    python -m asmp_envs.planning.experiment --costs benchmarks/results/planning/cost_functions.json \\
        --out benchmarks/results/planning/figure7
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from asmp_envs.commands import recorded_command, shown_path
from asmp_envs.planning.costmap import CostMap, GroundGrid, polyline_cost
from asmp_envs.planning.costs import DEFAULT_AGENT, CostFunction

TILE = 1.0
ROWS, COLS = 12, 30
SIDEWALK_ROW = 2  # tile row of the east-west arm (y = -3.5)
WEST_COL, EAST_COL = 4, 25  # x = -10.5 and 10.5
NORTH_ROW = 5  # the north-south arm ends here (y = -0.5)
OVERHEAD = {"pos": [0.0, 0.0, 21.0], "xyaxes": [1, 0, 0, 0, 1, 0]}
IMAGE_SIZE = (480, 640)


def tile_centre(row: int, col: int) -> np.ndarray:
    return np.array([(col + 0.5) * TILE - COLS * TILE / 2, (row + 0.5) * TILE - ROWS * TILE / 2])


def layout() -> list[list[str]]:
    grid = [["grass"] * COLS for _ in range(ROWS)]
    for c in range(WEST_COL, EAST_COL + 1):
        grid[SIDEWALK_ROW][c] = "pavement"
    for r in range(SIDEWALK_ROW, NORTH_ROW + 1):
        grid[r][EAST_COL] = "pavement"
    return grid


START = tile_centre(SIDEWALK_ROW, WEST_COL)
GOAL = tile_centre(NORTH_ROW, EAST_COL)
CORNER = tile_centre(SIDEWALK_ROW, EAST_COL)
CANDIDATES = {"sidewalk": np.stack([START, CORNER, GOAL]), "shortcut": np.stack([START, GOAL])}


def world_kwargs(payload_mass: float) -> dict[str, Any]:
    return {
        "tile_layout": layout(), "tile_size": TILE, "friction_source": "type", "roughness_levels": None,
        "tile_roughness": None, "payload_mass": payload_mass, "edge_margin": 0.5, "spawn_margin": 0.5,
    }  # fmt: skip


def overhead_view(agent) -> tuple[np.ndarray, np.ndarray, Any]:
    """The scene from the overhead camera: RGB, the true μ of every pixel's ground point, calibration."""
    from asmp_envs.envs.rendering import SceneRenderer
    from asmp_envs.envs.vector import batched_base
    from asmp_envs.planning.follower import overhead_camera
    from asmp_envs.sim.scene import OVERHEAD_CAMERA

    env = agent.make_env(1, 0, **world_kwargs(0.0))
    base = batched_base(env)
    base.set_options([{"spawn_xy": START.tolist(), "spawn_yaw": 0.0}])
    env.reset()
    task = base.task
    renderer = SceneRenderer(task, OVERHEAD_CAMERA, size=IMAGE_SIZE)
    renderer.set_camera_pose(OVERHEAD_CAMERA, OVERHEAD["pos"], OVERHEAD["xyaxes"])
    rgb = renderer.render(0)
    camera = overhead_camera(task, *IMAGE_SIZE)
    renderer.close()
    xy = camera.ground_points()
    mu = task.tile_friction[0][task.world.tile_at(np.nan_to_num(xy))]
    ex, ey = task.world.extent
    off = ~np.isfinite(xy).all(-1) | (np.abs(xy[..., 0]) > ex) | (np.abs(xy[..., 1]) > ey)
    mu = np.where(off, np.nan, mu)
    env.close()
    return rgb, mu, camera


def pavement_fraction(path_xy: np.ndarray) -> float:
    """The fraction of a path's length on the sidewalk's tiles."""
    from asmp_envs.planning.follower import densify

    pts, _ = densify(path_xy, 0.05)
    cols = np.floor((pts[:, 0] + COLS * TILE / 2) / TILE).astype(int).clip(0, COLS - 1)
    rows = np.floor((pts[:, 1] + ROWS * TILE / 2) / TILE).astype(int).clip(0, ROWS - 1)
    grid = np.array(layout())
    return float(np.mean(grid[rows, cols] == "pavement"))


def classify(path_xy: np.ndarray) -> str:
    """Which candidate a planned path follows (the smaller mean distance to it)."""
    from asmp_envs.planning.follower import densify

    path, _ = densify(path_xy, 0.25)
    dists = {}
    for name, cand in CANDIDATES.items():
        pts, _ = densify(cand, 0.25)
        dists[name] = float(np.mean(np.min(np.linalg.norm(path[:, None] - pts[None], axis=-1), axis=1)))
    return min(dists, key=lambda name: dists[name])


def run(
    agent_dir: Path,
    costs_path: Path,
    out: Path,
    runs: int = 5,
    seed: int = 0,
    video: bool = True,
    max_seconds: float = 120.0,
    vision_models: dict[str, Path] | None = None,
) -> dict:
    from asmp_envs.agents import load_agent
    from asmp_envs.planning.follower import execute_path
    from asmp_envs.vision.model import load_model

    agent = load_agent(agent_dir)
    costs = {task: CostFunction.load(costs_path, task) for task in ("free", "drag")}
    rgb, mu_image, camera = overhead_view(agent)
    grid = GroundGrid.covering((-COLS * TILE / 2, COLS * TILE / 2), (-ROWS * TILE / 2, ROWS * TILE / 2), 0.1)
    result: dict[str, Any] = {
        "agent": shown_path(agent_dir),
        "cost_functions": str(costs_path),
        "scene": {
            "tiles": f"{ROWS} x {COLS} of {TILE} m",
            "sidewalk": "pavement, mu 1.6",
            "elsewhere": "grass, mu 3.0",
            "start": START.tolist(),
            "goal": GOAL.tolist(),
            "sidewalk_length_m": float(np.linalg.norm(CORNER - START) + np.linalg.norm(GOAL - CORNER)),
            "shortcut_length_m": float(np.linalg.norm(GOAL - START)),
        },  # fmt: skip
        "map_source": "plans: true mu via the overhead camera; plans_from_prediction: each vision model's",
        "runs": runs,
        "plans": {},
        "executions": {},
    }
    result["scene"]["length_ratio"] = result["scene"]["sidewalk_length_m"] / result["scene"]["shortcut_length_m"]
    maps: dict[str, Any] = {}
    for label, model_path in (vision_models or {}).items():  # plans from the vision model's prediction
        probs, mu_pred, _ = load_model(model_path).predict(rgb)
        seen = np.isfinite(mu_image)
        pred_plans: dict[str, Any] = {}
        for task, cf in costs.items():
            plan = CostMap.from_distribution(probs[0], camera, grid, cf).plan(START, GOAL)
            pred_plans[task] = {
                "follows": classify(plan.smooth_xy), "on_pavement": pavement_fraction(plan.smooth_xy),
                "waypoints_cost_s": plan.smooth_cost_s, "waypoints_xy": plan.smooth_xy.round(3).tolist(),
            }  # fmt: skip
        on = {"pavement": seen & (np.abs(mu_image - 1.6) < 1e-6), "grass": seen & (np.abs(mu_image - 3.0) < 1e-6)}
        pred_plans["mean_predicted_mu"] = {kind: float(mu_pred[0][mask].mean()) for kind, mask in on.items()}
        pred_plans["rmse_vs_true_mu"] = float(np.sqrt(np.mean((mu_pred[0][seen] - mu_image[seen]) ** 2)))
        result.setdefault("plans_from_prediction", {})[label] = {"model": shown_path(model_path), **pred_plans}
    for task, cf in costs.items():
        cmap = CostMap.from_mu_image(mu_image, camera, grid, cf)
        maps[task] = cmap
        t0 = time.perf_counter()
        plan = cmap.plan(START, GOAL)
        plan_ms = 1000 * (time.perf_counter() - t0)
        predicted = {name: polyline_cost(cmap, cand)[0] for name, cand in CANDIDATES.items()}
        result["plans"][task] = {
            "follows": classify(plan.smooth_xy),
            "on_pavement": pavement_fraction(plan.smooth_xy),
            "astar_cost_s": plan.cost_s,
            "astar_length_m": plan.length_m,
            "waypoints_xy": plan.smooth_xy.round(3).tolist(),
            "waypoints_cost_s": plan.smooth_cost_s,
            "astar_ms": plan_ms,
            "predicted_time_s": predicted,
            "cost_s_per_m": {"pavement": float(cf.seconds_per_metre(1.6)), "grass": float(cf.seconds_per_metre(3.0))},
        }
        maps[task + "_path"] = plan.smooth_xy
    for task, cf in costs.items():
        for name, cand in CANDIDATES.items():
            ex = execute_path(
                agent, cand, runs=runs, seed=seed, max_seconds=max_seconds,
                video=out / f"{task}_{name}.mp4" if video else None, overhead=OVERHEAD, **world_kwargs(cf.payload_mass),
            )  # fmt: skip
            result["executions"][f"{task}/{name}"] = ex.summary()
    for task in costs:
        times = {n: result["executions"][f"{task}/{n}"]["time_mean_s"] for n in CANDIDATES}
        done = {n: t for n, t in times.items() if t is not None}
        result["plans"][task]["faster_when_walked"] = min(done, key=lambda n: done[n]) if done else None
    out.mkdir(parents=True, exist_ok=True)
    plot(rgb, camera, maps, result, out / "figure7.png")
    return result


def plot(rgb, camera, maps: dict, result: dict, path: Path) -> None:
    import cv2

    from asmp_envs.planning.follower import draw_polyline

    panels = []
    for task in ("free", "drag"):
        cmap = maps[task]
        # the cost map drawn back onto the image: each pixel's ground cell
        xy = camera.ground_points()
        rows, cols = cmap.grid.shape
        cells = np.stack(
            [np.round((xy[..., 1] - cmap.grid.origin[1]) / cmap.grid.resolution),
             np.round((xy[..., 0] - cmap.grid.origin[0]) / cmap.grid.resolution)], -1
        )  # fmt: skip
        ok = np.isfinite(cells).all(-1)
        r = np.clip(np.nan_to_num(cells[..., 0]), 0, rows - 1).astype(int)
        c = np.clip(np.nan_to_num(cells[..., 1]), 0, cols - 1).astype(int)
        cost = np.where(ok, cmap.cost[r, c], np.nan)
        finite = np.isfinite(cost)
        lo, hi = np.nanmin(cost[finite]), np.nanmax(cost[finite])
        norm = np.zeros(cost.shape, np.uint8)
        norm[finite] = (255 * (cost[finite] - lo) / max(hi - lo, 1e-9)).astype(np.uint8)
        colour = cv2.applyColorMap(norm, cv2.COLORMAP_INFERNO)[..., ::-1]
        img = (0.45 * rgb + 0.55 * colour).astype(np.uint8)
        img = draw_polyline(img, camera, CANDIDATES["sidewalk"], (200, 200, 200), 1)
        img = draw_polyline(img, camera, CANDIDATES["shortcut"], (200, 200, 200), 1)
        img = draw_polyline(img, camera, maps[task + "_path"], (0, 255, 0), 3)
        plan = result["plans"][task]
        text = f"{task}: A* follows the {plan['follows']} ({lo:.2f}-{hi:.2f} s/m)"
        cv2.putText(img, text, (8, 24), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (255, 255, 255), 2, cv2.LINE_AA)
        panels.append(img)
    cv2.imwrite(str(path), cv2.cvtColor(np.concatenate([rgb, *panels], axis=0), cv2.COLOR_RGB2BGR))


def main(argv: list[str] | None = None) -> dict:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--agent", type=Path, default=DEFAULT_AGENT)
    p.add_argument("--costs", type=Path, required=True, help="cost_functions.json from asmp_envs.planning.costs")
    p.add_argument("--out", type=Path, default=Path("figure7"))
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--no-video", action="store_true")
    p.add_argument("--vision-model", nargs="*", default=[], help="name=model.pt: also plan from its prediction")
    args = p.parse_args(argv)
    models = dict(item.split("=", 1) for item in args.vision_model)
    result = run(args.agent, args.costs, args.out, args.runs, args.seed, video=not args.no_video, vision_models=models)
    result["command"] = recorded_command("asmp_envs.planning.experiment", argv, explicit={"--agent": args.agent})
    (args.out / "figure7.json").write_text(json.dumps(result, indent=2) + "\n")
    for key, ex in result["executions"].items():
        t = "did not arrive" if ex["time_mean_s"] is None else f"{ex['time_mean_s']:.1f} ± {ex['time_std_s']:.1f} s"
        print(f"{key}: {t}, {ex['arrived']}/{ex['runs']} arrived, {ex['falls']} falls")
    return result


if __name__ == "__main__":
    main()
