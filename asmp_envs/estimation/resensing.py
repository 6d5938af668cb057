"""How fast an agent's own estimator re-senses friction when μ changes along its path.

The estimation grid (``evaluation``) holds μ constant for a robot's whole episode; the vision
labels come from robots crossing tiles of different types. This measure walks every robot
straight at ``command_vx`` over rows of type tiles (``friction_source="type"``: each tile has
its type's μ, flat), each row in another order so that every type is entered from several
others, and scores the concurrent estimate against the μ of the tile under the trunk by the
time since the trunk entered a tile of another μ:

* ``by_time_since_entry``: the mean estimate per type, and the mean absolute error, in bins of
  seconds since the entry (the first tile of an episode is not an entry: its μ never changed);
* ``at_1s``: for every entry the robot stayed in for at least ``horizon_s``, the error
  ``horizon_s`` after it (goal: within ``tolerance`` of the tile's μ);
* ``time_to_converge_s``: per entry, the time after which the estimate stays within
  ``tolerance`` for the rest of the stay (entries where it is not within at the stay's end are
  counted apart);
* ``mean_estimate_by_type``: over every step on a type (what a labeller would write).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from tqdm import tqdm

from asmp_envs.sim.terrain import TERRAIN_TYPES

TIME_BINS_S = (0.0, 0.5, 1.0, 2.0, 3.0, 5.0)


@dataclass
class ResensingWorld:
    """Rows of type tiles along +x; robots walk straight along row centres."""

    types: tuple[str, ...] = ("ice", "gravel", "brick", "grass")
    tile_size: float = 2.0  # m: the training tiles' and the vision worlds'
    rows: int = 8
    cols: int = 16
    robots_per_row: int = 8
    seconds: float = 20.0
    command_vx: float = 1.0
    tolerance: float = 0.3
    horizon_s: float = 1.0
    seed: int = 4321
    world_seed: int = 1000

    def __post_init__(self) -> None:
        unknown = [t for t in self.types if t not in TERRAIN_TYPES]
        if unknown or len(self.types) < 2:
            raise ValueError(f"types must be at least two of {sorted(TERRAIN_TYPES)}, got {list(self.types)}")
        if self.tile_size <= 0 or self.rows < 1 or self.cols < 2 or self.robots_per_row < 1 or self.seconds <= 0:
            raise ValueError("tile_size, seconds > 0; rows, robots_per_row >= 1; cols >= 2")

    def layout(self) -> list[list[str]]:
        """Row r cycles through the types starting at a row-specific offset and stride, so that
        consecutive tiles always differ and each type follows several others."""
        k = len(self.types)
        rows = []
        for r in range(self.rows):
            stride = 1 + (r % (k - 1)) if k > 2 else 1
            rows.append([self.types[(r + stride * c) % k] for c in range(self.cols)])
        return rows


def resensing_rollout(agent, world: ResensingWorld, show_progress: bool = True) -> dict[str, np.ndarray]:
    """(T, N) trunk μ, own estimate of μ, alive; (N,) fell. ``agent`` as for ``evaluation.rollout``."""
    from asmp_envs.envs.vector import batched_base
    from asmp_envs.estimation.training import find_estimator_env

    n = world.rows * world.robots_per_row
    overrides: dict[str, Any] = dict(
        episode_length_s=world.seconds, world_seed=world.world_seed, command=(world.command_vx, 0.0, 0.0),
        tile_rows=world.rows, tile_cols=world.cols, tile_size=world.tile_size, tile_layout=world.layout(),
        friction_source="type", roughness_levels=None, tile_roughness=None,
    )  # fmt: skip
    env = agent.make_env(n, world.seed, **overrides)
    base = batched_base(env)
    find_estimator_env(env)  # an agent without an estimator is refused here
    task = base.task
    ex, ey = task.world.extent
    options = []
    for k in range(n):  # robots_per_row robots on each row's centre line, a little apart in y
        r, j = divmod(k, world.robots_per_row)
        y = (r + 0.5) * world.tile_size - ey + (j / max(world.robots_per_row - 1, 1) - 0.5) * 0.4 * world.tile_size
        options.append({"spawn_xy": [-(ex - 1.0), float(y)], "spawn_yaw": 0.0})
    base.set_options(options)
    obs = env.reset()
    steps = int(round(world.seconds / task.dt))
    mu = np.zeros((steps, n), np.float32)
    est = np.zeros((steps, n), np.float32)
    alive = np.zeros((steps, n), bool)
    on = np.ones(n, bool)
    fell = np.zeros(n, bool)
    for t in tqdm(range(steps), desc="re-sensing rollout", leave=False, disable=not show_progress):
        actions, _ = agent.model.predict(obs, deterministic=True)
        obs, _, dones, _ = env.step(actions)
        info = base.last_info
        mu[t] = task.tile_friction[np.arange(n), info["trunk_tile"]]
        est[t] = info["estimate"][:, 0]
        alive[t] = on
        fell |= info["fell"] & on
        on &= ~dones
    env.close()
    return {"mu": mu, "estimate": est, "alive": alive, "fell": fell, "dt": np.asarray(task.dt)}


def resensing_metrics(data: dict[str, np.ndarray], world: ResensingWorld) -> dict[str, Any]:
    """The scores of the module docstring from one ``resensing_rollout``."""
    mu, est, alive, dt = data["mu"], data["estimate"], data["alive"], float(data["dt"])
    steps, n = mu.shape
    since = np.full((steps, n), np.nan)  # seconds since the trunk entered a tile of another μ
    entries = []  # (robot, first step, last step) of every stay after an entry
    for i in range(n):
        start = None
        for t in range(steps):
            if not alive[t, i]:
                break
            if t > 0 and not np.isclose(mu[t, i], mu[t - 1, i]):
                if start is not None:
                    entries.append((i, start, t - 1))
                start = t
            if start is not None:
                since[t, i] = (t - start) * dt
        if start is not None:
            last = int(np.flatnonzero(alive[:, i]).max()) if alive[:, i].any() else start
            entries.append((i, start, last))
    names = {TERRAIN_TYPES[t].friction: t for t in world.types}
    type_of = np.vectorize(lambda m: names.get(round(float(m), 4), "other"))

    def err(sel: np.ndarray) -> float:
        return float(np.mean(np.abs(est[sel] - mu[sel]))) if sel.any() else float("nan")

    by_bin = []
    for lo, hi in zip(TIME_BINS_S[:-1], TIME_BINS_S[1:], strict=True):
        sel = alive & (since >= lo) & (since < hi)
        row: dict[str, Any] = {"from_s": lo, "to_s": hi, "steps": int(sel.sum()), "mean_abs_error": err(sel)}
        row["mean_estimate_by_type"] = {}
        for name in world.types:
            s = sel & np.isclose(mu, TERRAIN_TYPES[name].friction)
            row["mean_estimate_by_type"][name] = float(est[s].mean()) if s.any() else None
        by_bin.append(row)
    h = int(round(world.horizon_s / dt))
    at = [(i, a + h) for i, a, b in entries if b - a >= h]
    errors = np.array([abs(est[t, i] - mu[t, i]) for i, t in at])
    at_types = [type_of(mu[t, i]).item() for i, t in at]
    converge, never = [], 0
    for i, a, b in entries:
        far = np.flatnonzero(np.abs(est[a : b + 1, i] - mu[a : b + 1, i]) > world.tolerance)
        if len(far) == 0:
            converge.append(0.0)
        elif far[-1] < b - a:
            converge.append((far[-1] + 1) * dt)
        else:
            never += 1
    result: dict[str, Any] = {
        "world": asdict(world),
        "robots": int(n),
        "falls": int(data["fell"].sum()),
        "entries": len(entries),
        "by_time_since_entry": by_bin,
        "at_1s": {
            "horizon_s": world.horizon_s,
            "tolerance": world.tolerance,
            "entries": len(at),
            "mean_abs_error": float(errors.mean()) if len(errors) else None,
            "fraction_within_tolerance": float(np.mean(errors <= world.tolerance)) if len(errors) else None,
            "mean_abs_error_by_type": {
                name: float(np.mean([e for e, ty in zip(errors, at_types, strict=True) if ty == name]))
                for name in world.types
                if name in at_types
            },
        },
        "time_to_converge_s": {
            "median": float(np.median(converge)) if converge else None,
            "mean": float(np.mean(converge)) if converge else None,
            "never_within_stay": never,
        },
        "mean_estimate_by_type": {},
    }
    for name in world.types:
        s = alive & np.isclose(mu, TERRAIN_TYPES[name].friction)
        result["mean_estimate_by_type"][name] = {
            "true_mu": TERRAIN_TYPES[name].friction,
            "mean_estimate": float(est[s].mean()) if s.any() else None,
            "steps": int(s.sum()),
        }
    return result


def evaluate_resensing(agent, world: ResensingWorld | None = None, show_progress: bool = True) -> dict[str, Any]:
    world = world or ResensingWorld()
    return resensing_metrics(resensing_rollout(agent, world, show_progress), world)
