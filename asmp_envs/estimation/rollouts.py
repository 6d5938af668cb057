"""Frozen-policy rollouts on the evaluation grid: per step and robot what the scores need.

The grid is constant-terrain worlds (every tile of a world has the same μ and the same
roughness; one μ per robot) and, optionally, a tiled world like the training ones.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from tqdm import tqdm

from asmp_envs.estimation.estimator import OUTPUT_NAMES
from asmp_envs.estimation.training import find_estimator_env
from asmp_envs.tasks.config import FRICTION_MAX, ROUGHNESS_MAX
from asmp_envs.tasks.locomotion import stumbling

# The grid's constant worlds are 16 x 16 tiles of this size (32 m), whatever tiles the agent trained on:
# an agent's own tile_size would otherwise carry over (a stage trained on 8 m tiles was scored on a 128 m world).
GRID_TILE_SIZE = 2.0


@dataclass
class EvaluationGrid:
    """The conditions an agent is evaluated on (all robots commanded ``command_vx`` forward, or with
    ``command_vx=None`` the env's own sampled commands; the speed error is against each robot's command)."""

    frictions: tuple[float, ...] = tuple(np.round(np.arange(0.25, 3.01, 0.25), 2))
    roughness: tuple[float, ...] = (0.0, 0.02, 0.04)
    robots: int = 32  # per (μ, roughness) cell
    seconds: float = 20.0
    command_vx: float | None = 1.0  # None: the env's sampled commands (the training distribution)
    tiled: bool = True  # also a tiled world like the training one (random μ and roughness per tile)
    tiled_robots: int | None = None  # robots on the tiled world (None: as many as on each grid world)
    seed: int = 123_456
    world_seed: int = 1000  # never the training world (0)

    def __post_init__(self) -> None:
        self.frictions = tuple(float(m) for m in self.frictions)
        self.roughness = tuple(float(r) for r in self.roughness)
        bad = [m for m in self.frictions if not (0 < m <= FRICTION_MAX)]
        if bad or not self.frictions:
            raise ValueError(f"friction values must lie in (0, {FRICTION_MAX}] (what the env can make), got {bad}")
        bad = [r for r in self.roughness if not (0 <= r <= ROUGHNESS_MAX)]
        if bad or not self.roughness:
            raise ValueError(f"roughness values must lie in [0, {ROUGHNESS_MAX}] m (what the env can make), got {bad}")
        if self.robots < 1 or not self.seconds > 0:
            raise ValueError("robots must be >= 1 and seconds > 0")

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


@dataclass
class Rollout:
    """One condition's frozen-policy data, (T, N, ...) per step and robot."""

    name: str
    robot_mu: np.ndarray  # (N,) the robot's constant μ, NaN on a tiled world
    robot_roughness: np.ndarray  # (N,)
    obs: np.ndarray  # (T, N, 47) float32: the raw observation pushed into the history
    target: np.ndarray  # (T, N, 7) float32
    estimate: np.ndarray  # (T, N, 7) float32: the concurrent estimator's output
    valid: np.ndarray  # (T, N): in the first episode with a full history of it
    alive: np.ndarray  # (T, N): in the first episode
    torque_sq: np.ndarray  # (T, N) Σ_j τ_j²
    slip: np.ndarray  # (T, N) mean horizontal speed of the feet in contact (NaN: none)
    vx: np.ndarray  # (T, N) trunk-frame forward speed
    command_vx: np.ndarray  # (T, N) the forward speed the robot was commanded during the step
    fell: np.ndarray  # (N,)
    # (T, N) int8: how many feet stumbled in the step (legged_gym's test, locomotion.stumbling); None where
    # not recorded
    stumbles: np.ndarray | None = None
    extra: dict = field(default_factory=dict)


def foot_slip_speeds(task, info: dict[str, np.ndarray], kinematics: dict | None = None) -> np.ndarray:
    """(N, 4) horizontal speed (m/s) of each foot in contact, NaN for a foot in the air
    (``kinematics``: the task's ``_kinematics()`` of this step, where the caller has it)."""
    k = task._kinematics() if kinematics is None else kinematics
    speed = np.linalg.norm(k["foot_vel"][..., :2], axis=-1)
    return np.where(info["foot_contact"], speed, np.nan)


def contact_slip(foot_slip: np.ndarray) -> np.ndarray:
    """(N,) mean slip speed over the feet in contact (NaN when none is)."""
    n = np.sum(~np.isnan(foot_slip), axis=1)
    return np.where(n > 0, np.nansum(foot_slip, axis=1) / np.maximum(n, 1), np.nan)


def rollout(
    agent,
    grid: EvaluationGrid,
    roughness: float | None,
    show_progress: bool = True,
    mus: np.ndarray | None = None,
    seed: int | None = None,
) -> Rollout:
    """Run the frozen agent on one world: constant ``roughness`` with one μ of the grid per robot
    (``grid.robots`` each), or (None) a tiled world of random μ and roughness per tile.

    ``mus`` (one per robot, constant worlds only) replaces the grid's μ values and ``seed`` the
    grid's env seed: the continuous-μ rollouts the second refit is fitted on. ``agent`` needs
    ``make_env(num_envs, seed, **task_overrides)`` returning the SB3 env stack it acts in, and
    ``model.predict``.
    """
    from asmp_envs.envs.vector import batched_base, spawn_line

    if mus is None:
        mus = np.repeat(np.asarray(grid.frictions), grid.robots)
    elif roughness is None:
        raise ValueError("mus sets the μ of constant worlds; a tiled world draws its own")
    else:
        mus = np.asarray(mus, dtype=float)
        bad = mus[~((mus > 0) & (mus <= FRICTION_MAX))]
        if mus.ndim != 1 or not len(mus) or len(bad):
            raise ValueError(f"mus must be a non-empty 1-D array of values in (0, {FRICTION_MAX}], got {bad[:5]}")
    n = len(mus) if roughness is not None or grid.tiled_robots is None else grid.tiled_robots
    overrides: dict[str, Any] = {"episode_length_s": grid.seconds, "world_seed": grid.world_seed}
    if grid.command_vx is not None:
        overrides["command"] = (grid.command_vx, 0.0, 0.0)
    if roughness is not None:
        rows = cols = 16
        overrides.update(tile_rows=rows, tile_cols=cols, tile_size=GRID_TILE_SIZE,
                         tile_roughness=[[roughness] * cols for _ in range(rows)])  # fmt: skip
        overrides["roughness_levels"] = [roughness] if roughness > 0 else None
    env = agent.make_env(n, grid.seed if seed is None else seed, **overrides)
    base = batched_base(env)
    est_env = find_estimator_env(env)
    task = base.task
    # a fixed command walks every robot along +x from a line; sampled ones start anywhere
    options = spawn_line(n, task.world.extent) if grid.command_vx is not None else [{} for _ in range(n)]
    if roughness is not None:
        for opt, mu in zip(options, mus, strict=True):
            opt["tile_friction"] = float(mu)
    base.set_options(options)
    obs = env.reset()
    steps = int(round(grid.seconds / task.dt))
    h = est_env.cfg.history_length
    shape = (steps, n)
    out = {
        "obs": np.zeros((*shape, task.obs.shape[1]), np.float32),
        "target": np.zeros((*shape, len(OUTPUT_NAMES)), np.float32),
        "estimate": np.zeros((*shape, len(OUTPUT_NAMES)), np.float32),
        "valid": np.zeros(shape, bool),
        "alive": np.zeros(shape, bool),
        "torque_sq": np.zeros(shape, np.float32),
        "slip": np.full(shape, np.nan, np.float32),
        "vx": np.zeros(shape, np.float32),
        "command_vx": np.zeros(shape, np.float32),
        "stumbles": np.zeros(shape, np.int8),
    }
    alive = np.ones(n, dtype=bool)
    fell = np.zeros(n, dtype=bool)
    name = "tiled" if roughness is None else f"roughness {roughness:g} m"
    for t in tqdm(range(steps), desc=f"rollout, {name}", leave=False, disable=not show_progress):
        actions, _ = agent.model.predict(obs, deterministic=True)
        out["command_vx"][t] = task.command[:, 0]  # before the step: a sampled command may change in it
        obs, _, dones, _ = env.step(actions)
        info = base.last_info
        out["obs"][t] = est_env.estimation.history[:, -1]
        if dones.any():  # the history of an ended robot was refilled: its last obs is the final one
            out["obs"][t, dones] = info["final_obs"][dones]
        out["target"][t] = info["estimation_target"]
        out["estimate"][t] = info["estimate"]
        out["alive"][t] = alive
        out["valid"][t] = alive & (t + 1 >= h)  # the history holds h observations of this episode
        out["torque_sq"][t] = np.sum(task.actuator_force**2, axis=1)
        k = task._kinematics()
        out["slip"][t] = contact_slip(foot_slip_speeds(task, info, k))
        out["stumbles"][t] = stumbling(k["foot_contact_force"]).sum(axis=1)
        out["vx"][t] = info["base_lin_vel"][:, 0]
        fell |= info["fell"] & alive
        alive &= ~dones
    env.close()
    rough = np.full(n, np.nan) if roughness is None else np.full(n, roughness)
    robot_mu = mus.astype(float) if roughness is not None else np.full(n, np.nan)
    return Rollout(name, robot_mu, rough, fell=fell, **out)  # type: ignore[arg-type]  # out's keys are fields
