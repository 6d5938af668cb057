"""Cost functions from simulation: how fast an agent goes on each friction, per task.

The paper's protocol (Section 2.3, Figure 4): robots in parallel for 20 s, commanded 1.0 m/s
forward on constant friction, μ every 0.25 from 0.25 to 3.0, once walking freely and once
dragging a 1 kg payload. The metric is forward displacement per second along +x (a robot that
falls keeps the displacement it had made: it goes no further), with falls counted. The yaw-rate
command holds each robot's heading on +x (gain ``HEADING_GAIN``), as the path follower does
when the path is walked: under a plain straight command the policy drifts in heading by up to a
radian in 20 s, and that drift is not what a cost per metre of path should measure. Several seeds give
the spread; the curve through the seeds' mean (monotone-preserving cubic, PCHIP) evaluates at
any μ, and a cost map asks it for seconds per metre.

    python -m asmp_envs.planning.costs --agent trained_agents/ppo/ASMP-Go1-Passive-v0_1 \\
        --out benchmarks/results/planning/cost_functions.json
"""

from __future__ import annotations

import argparse
import hashlib
import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from asmp_envs.agents import DEFAULT_AGENT
from asmp_envs.commands import recorded_command, shown_path
from asmp_envs.extras import require

FRICTIONS = tuple(float(m) for m in np.round(np.arange(0.25, 3.01, 0.25), 2))
TASKS = {"free": 0.0, "drag": 1.0}  # task name -> payload mass (kg)
HEADING_GAIN = 2.0  # (rad/s) per rad of heading error
MIN_SPEED = 0.05  # m/s: below this a cell costs 20 s/m (the robot makes no real progress)


def file_sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def measure_speeds(
    agent,
    payload_mass: float,
    frictions: tuple[float, ...] = FRICTIONS,
    robots: int = 50,
    seconds: float = 20.0,
    seed: int = 0,
    command_vx: float = 1.0,
    world_seed: int = 2000,
    show_progress: bool = True,
) -> dict[str, Any]:
    """Forward displacement per second and falls of ``robots`` robots at each μ (one batch)."""
    from asmp_envs.envs.vector import batched_base
    from asmp_envs.tasks.locomotion import heading

    mus = np.repeat(np.asarray(frictions, dtype=float), robots)
    n = len(mus)
    rows = cols = 16  # 32 m: 20 s at 1 m/s from the spawn line stays off the edge
    env = agent.make_env(
        n, seed, command=(command_vx, 0.0, 0.0), episode_length_s=seconds, payload_mass=payload_mass,
        world_seed=world_seed, tile_rows=rows, tile_cols=cols, tile_size=2.0, roughness_levels=None,
        tile_roughness=None,
    )  # fmt: skip
    base = batched_base(env)
    task = base.task
    # every robot from the same spot (the simulations are independent): a line across the world
    # would start some near its side edges, and heading drift over 20 s takes them off the world
    start = [-(task.world.extent[0] - 3.0), 0.0]
    base.set_options([{"spawn_xy": start, "spawn_yaw": 0.0, "tile_friction": float(mu)} for mu in mus])
    obs = env.reset()
    x0 = task.qpos[:, 0].copy()
    x_end = x0.copy()
    alive = np.ones(n, dtype=bool)
    fell = np.zeros(n, dtype=bool)
    steps = int(round(seconds / task.dt))
    desc = f"payload {payload_mass:g} kg, seed {seed}"
    left = np.zeros(n, dtype=bool)
    ids = np.arange(n)
    for t in tqdm(range(steps), desc=desc, leave=False, disable=not show_progress):
        # hold the heading along +x with the yaw-rate command, as the path follower does: the
        # policy alone turns slowly under a straight command, which is not what is measured here
        yaw_rate = np.clip(-HEADING_GAIN * heading(task.qpos[:, 3:7]), -1.0, 1.0)
        base.set_command(ids, np.stack([np.full(n, command_vx), np.zeros(n), yaw_rate], 1))
        actions, _ = agent.model.predict(obs, deterministic=True)
        obs, _, dones, _ = env.step(actions)
        info = base.last_info
        x_end = np.where(alive, info["base_pos"][:, 0], x_end)  # taken before an autoreset moves the robot
        fell |= info["fell"] & alive
        left |= dones & alive & ~info["fell"] & (t + 1 < steps)  # truncated early: off the world's edge
        alive &= ~dones
    env.close()
    speed = (x_end - x0) / seconds
    per_mu = speed.reshape(len(frictions), robots)
    falls = fell.reshape(len(frictions), robots).sum(axis=1)
    return {
        "speed": per_mu.mean(axis=1).tolist(),
        "speed_robot_std": per_mu.std(axis=1).tolist(),
        "falls": falls.astype(int).tolist(),
        "left_world": left.reshape(len(frictions), robots).sum(axis=1).astype(int).tolist(),
    }


@dataclass
class CostFunction:
    """Speed against μ for one task, from measurements: a PCHIP curve through the seeds' mean.

    Outside the measured μ range the curve holds its end values.
    """

    task: str
    mu: np.ndarray  # (M,)
    speed: np.ndarray  # (M,) mean over seeds, m/s
    speed_std: np.ndarray  # (M,) spread over seeds
    payload_mass: float = 0.0

    def __post_init__(self) -> None:
        PchipInterpolator = require("scipy.interpolate", "planning", "cost curves").PchipInterpolator

        self.mu = np.asarray(self.mu, dtype=float)
        self.speed = np.asarray(self.speed, dtype=float)
        self.speed_std = np.asarray(self.speed_std, dtype=float)
        if self.mu.ndim != 1 or len(self.mu) < 2 or (np.diff(self.mu) <= 0).any():
            raise ValueError("a cost function needs at least 2 increasing μ values")
        if self.speed.shape != self.mu.shape or not np.isfinite(self.speed).all():
            raise ValueError("a cost function needs one finite speed per μ")
        self._curve = PchipInterpolator(self.mu, self.speed, extrapolate=False)

    def speed_at(self, mu) -> np.ndarray:
        """Expected forward speed (m/s) at any μ (array-like)."""
        mu = np.clip(np.asarray(mu, dtype=float), self.mu[0], self.mu[-1])
        return self._curve(mu)

    def seconds_per_metre(self, mu) -> np.ndarray:
        """Cost (s/m) at any μ: 1 / speed, speeds below ``MIN_SPEED`` counted as ``MIN_SPEED``."""
        return 1.0 / np.maximum(self.speed_at(mu), MIN_SPEED)

    @classmethod
    def from_result(cls, result: dict[str, Any], task: str) -> CostFunction:
        if task not in result.get("tasks", {}):
            raise ValueError(f"no task {task!r} in the cost-function file; it has {sorted(result.get('tasks', {}))}")
        t = result["tasks"][task]
        return cls(task, result["frictions"], t["speed_mean"], t["speed_std"], t["payload_mass"])

    @classmethod
    def load(cls, path: str | Path, task: str) -> CostFunction:
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"no cost-function file {path} (make one with python -m asmp_envs.planning.costs)")
        return cls.from_result(json.loads(path.read_text()), task)


def measure_cost_functions(
    agent_dir: str | Path = DEFAULT_AGENT,
    tasks: dict[str, float] = TASKS,
    seeds: tuple[int, ...] = (0, 1, 2),
    frictions: tuple[float, ...] = FRICTIONS,
    robots: int = 50,
    seconds: float = 20.0,
    show_progress: bool = True,
) -> dict[str, Any]:
    """Both tasks' speeds at every μ for every seed, their mean and spread, and the agent used."""
    from asmp_envs.agents import load_agent

    agent = load_agent(agent_dir)
    t0 = time.time()
    result: dict[str, Any] = {
        "agent": shown_path(agent_dir),
        "agent_model": agent.model_path.name,
        "agent_model_sha256": file_sha256(agent.model_path),
        "protocol": f"{robots} robots per μ in parallel, {seconds:g} s, commanded 1.0 m/s forward on constant μ, "
        f"heading held on +x by the yaw-rate command (gain {HEADING_GAIN}); metric: displacement along +x per "
        "second (a fallen robot keeps what it had made)",
        "frictions": list(frictions),
        "seeds": list(seeds),
        "robots": robots,
        "seconds": seconds,
        "tasks": {},
    }
    runs = [(name, mass, seed) for name, mass in tasks.items() for seed in seeds]
    by_task: dict[str, list] = {name: [] for name in tasks}
    for name, mass, seed in tqdm(runs, desc="cost functions", disable=not show_progress):
        by_task[name].append(measure_speeds(agent, mass, frictions, robots, seconds, seed, show_progress=show_progress))
    for name, mass in tasks.items():
        speeds = np.array([r["speed"] for r in by_task[name]])
        falls = np.array([r["falls"] for r in by_task[name]])
        left = np.array([r["left_world"] for r in by_task[name]])
        result["tasks"][name] = {
            "payload_mass": mass,
            "speed_by_seed": speeds.tolist(),
            "falls_by_seed": falls.tolist(),
            "speed_mean": speeds.mean(axis=0).tolist(),
            "speed_std": speeds.std(axis=0).tolist(),
            "falls_total": falls.sum(axis=0).tolist(),
            "left_world_total": left.sum(axis=0).tolist(),
            "robots_total": robots * len(seeds),
        }
    result["wall_s"] = time.time() - t0
    return result


def plot(result: dict[str, Any], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    fine = np.linspace(result["frictions"][0], result["frictions"][-1], 200)
    for name, colour in zip(result["tasks"], ("tab:blue", "tab:red"), strict=False):
        t = result["tasks"][name]
        cf = CostFunction.from_result(result, name)
        label = f"{name} ({t['payload_mass']:g} kg payload)"
        mu = np.array(result["frictions"])
        ax[0].errorbar(mu, t["speed_mean"], yerr=t["speed_std"], fmt="o", color=colour, capsize=3, label=label)
        ax[0].plot(fine, cf.speed_at(fine), color=colour)
        ax[1].plot(fine, cf.seconds_per_metre(fine), color=colour, label=label)
        for m, f in zip(mu, t["falls_total"], strict=True):
            if f:
                ax[0].annotate(f"{f}", (m, t["speed_mean"][list(mu).index(m)]), color=colour, fontsize=7)
    ax[0].set(xlabel="friction μ", ylabel="forward displacement / s (m/s)", title="speed (numbers: falls)")
    ax[1].set(xlabel="friction μ", ylabel="cost (s/m)", title="cost function")
    ax[0].legend(fontsize=8)
    ax[1].legend(fontsize=8)
    fig.suptitle(f"{Path(result['agent']).name}: {len(result['seeds'])} seeds × {result['robots']} robots per μ")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> dict[str, Any]:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--agent", type=Path, default=DEFAULT_AGENT, help="a trained run folder")
    p.add_argument("--out", type=Path, default=Path("cost_functions.json"))
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--robots", type=int, default=50, help="robots per μ")
    p.add_argument("--seconds", type=float, default=20.0)
    p.add_argument("--frictions", type=float, nargs="+", default=list(FRICTIONS))
    p.add_argument("--drag-mass", type=float, default=TASKS["drag"], help="payload of the drag task (kg)")
    args = p.parse_args(argv)
    tasks = {"free": 0.0, "drag": args.drag_mass}
    result = measure_cost_functions(
        args.agent, tasks, tuple(args.seeds), tuple(args.frictions), args.robots, args.seconds
    )
    result["command"] = recorded_command("asmp_envs.planning.costs", argv, explicit={"--agent": args.agent})
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    plot(result, args.out.with_suffix(".png"))
    print(f"wrote {args.out} and {args.out.with_suffix('.png')}")
    return result


if __name__ == "__main__":
    main()
