"""The locomotion task, batch-first: N Go1s on ``mujoco.batch``, everything else in numpy.

This is the one implementation of the physics stepping, observations, rewards, commands, gait
clock, terminations, resets and privileged terrain. ``Go1Env`` (gymnasium.Env) is the N = 1 view
of it, ``Go1VectorEnv`` and ``Go1SB3VecEnv`` the N > 1 views. The env docstring
(``asmp_envs.envs.go1_env.Go1Env``) documents every term.
"""

from __future__ import annotations

import math
from typing import Any

import mujoco
import mujoco.batch
import numpy as np

from asmp_envs.sim import go1
from asmp_envs.sim.scene import (
    PAYLOAD_JOINT,
    PAYLOAD_SIZE,
    PHYSICS_DT,
    Scene,
    add_towed_box,
    build_scene,
    payload_offset,
)
from asmp_envs.sim.terrain import TERRAIN_TYPES, TYPE_NAMES, make_tile_world
from asmp_envs.tasks.config import TaskConfig

# Observation layout (policy view), in order. Units are physical; normalise outside (VecNormalize).
OBS_LAYOUT: dict[str, int] = {
    "joint_pos": 12,  # q - default pose (rad)
    "joint_vel": 12,  # rad/s
    "projected_gravity": 3,  # unit gravity vector in the trunk frame
    "yaw": 1,  # trunk yaw in the world frame (rad, wrapped to [-pi, pi))
    "last_action": 12,  # the action applied at the previous step, in [-1, 1]
    "clock": 4,  # sin(2 pi phase_foot), FR FL RR RL
    "command": 3,  # vx, vy (m/s, trunk yaw frame), yaw rate (rad/s)
}
OBS_SLICES: dict[str, slice] = {}
_start = 0
for _name, _dim in OBS_LAYOUT.items():
    OBS_SLICES[_name] = slice(_start, _start + _dim)
    _start += _dim
OBS_DIM = _start

MAX_JOINT_SPEED = 1e3  # rad/s or m/s: beyond this a simulation counts as diverged


def _erf(x: np.ndarray) -> np.ndarray:
    """Abramowitz & Stegun 7.1.26 (|error| < 1.5e-7); numpy has no erf and we avoid scipy."""
    s = np.sign(x)
    x = np.abs(x)
    t = 1.0 / (1.0 + 0.3275911 * x)
    y = 1.0 - (
        ((((1.061405429 * t - 1.453152027) * t) + 1.421413741) * t - 0.284496736) * t + 0.254829592
    ) * t * np.exp(-x * x)
    return s * y


def stumbling(foot_contact_force: np.ndarray) -> np.ndarray:
    """(N, 4) bool from world-frame foot contact forces (N, 4, 3): horizontal > 5 x vertical
    (legged_gym's stumble test; a foot off the ground has no force and does not stumble)."""
    horizontal = np.linalg.norm(foot_contact_force[..., :2], axis=-1)
    return horizontal > 5.0 * np.abs(foot_contact_force[..., 2])


def _normal_cdf(x: np.ndarray, sigma: float) -> np.ndarray:
    return 0.5 * (1.0 + _erf(x / (sigma * math.sqrt(2.0))))


def heading(quat: np.ndarray) -> np.ndarray:
    """Yaw (rad) of (N, 4) w-x-y-z quaternions."""
    w, x, y, z = np.asarray(quat).T
    return np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def quat_to_mat(q: np.ndarray) -> np.ndarray:
    """(N, 4) wxyz unit quaternions -> (N, 3, 3) rotation matrices (body to world)."""
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    return np.stack(
        [
            1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
        ],
        axis=1,
    ).reshape(-1, 3, 3)  # fmt: skip


def combine_rewards(scaled: dict[str, np.ndarray], combination: str, sigma: float) -> np.ndarray:
    """Total reward from scaled terms (each weight x term x dt).

    ``positive_exp`` (walk-these-ways' ``only_positive_rewards_ji22_style``): every scaled term
    goes to the positive or the negative group by the sign of its value (not of its weight),
    total = (sum of the positive group) * exp((sum of the negative group) / sigma).
    walk-these-ways decides the group per term by the sign of its sum over the batch; here it is
    decided per robot, which is the same for every term whose sign does not vary (all of ours).
    ``sum``: the plain sum; ``clip``: the sum floored at zero.
    """
    values = list(scaled.values())
    total = np.asarray(values[0], dtype=float).copy() if values else np.zeros(0)
    for v in values[1:]:  # summed in order, as sum() would: bit for bit the same totals
        total = total + v
    if combination == "sum":
        return total
    if combination == "clip":
        return np.maximum(total, 0.0)
    pos = sum(np.maximum(v, 0.0) for v in values)
    neg = sum(np.minimum(v, 0.0) for v in values)
    return pos * np.exp(neg / sigma)


def total_reward(scaled: dict[str, np.ndarray], fell: np.ndarray, cfg) -> np.ndarray:
    """The step's reward: the scaled terms combined (``cfg.reward_combination``), then
    ``cfg.fall_penalty`` for every robot that fell in the step (outside the combination)."""
    total = combine_rewards(scaled, cfg.reward_combination, cfg.negative_reward_sigma)
    return total + cfg.fall_penalty * fell if cfg.fall_penalty else total


def column_levels(cols: int, num_levels: int) -> np.ndarray:
    """The curriculum level of every tile column: equal bands, west (flat) to east (roughest)."""
    return np.arange(cols) * num_levels // cols


def curriculum_bands(cfg: TaskConfig) -> np.ndarray:
    """(rows, cols) roughness grid of terrain_curriculum."""
    levels = np.array(cfg.curriculum_levels())
    return np.tile(levels[column_levels(cfg.tile_cols, len(levels))], (cfg.tile_rows, 1))


class Go1TerrainTask:
    """N robots, each in its own copy of one tiled world, stepped together.

    Per-robot randomness goes through ``rngs[i]`` (a ``numpy.random.Generator``), so robot ``i``
    of a batch seeded ``s + i`` follows exactly the trajectory of a single env seeded ``s + i``.
    """

    def __init__(self, num_robots: int, config: TaskConfig | None = None) -> None:
        if num_robots < 1:
            raise ValueError(f"num_robots must be >= 1, got {num_robots}")
        self.cfg = cfg = config or TaskConfig()
        self.num_robots = n = num_robots
        self.world = make_tile_world(
            rows=cfg.tile_rows,
            cols=cfg.tile_cols,
            tile_size=cfg.tile_size,
            roughness_levels=cfg.roughness_levels,
            layout=cfg.tile_layout,
            roughness=curriculum_bands(cfg) if cfg.terrain_curriculum else cfg.tile_roughness,
            seed=cfg.world_seed,
        )
        payload = add_towed_box(mass=cfg.payload_mass) if cfg.payload_mass > 0 else None
        self.scene: Scene = build_scene(self.world, extra_bodies=payload)
        self.model = self.scene.model
        self.dt = PHYSICS_DT * cfg.substeps
        self.max_episode_steps = int(round(cfg.episode_length_s / self.dt))
        self.batch = mujoco.batch.Batch(self.model, nsim=n, nthread=cfg.nthread)
        b = self.batch
        self.qpos, self.qvel, self.ctrl = b.bind("qpos"), b.bind("qvel"), b.bind("ctrl")
        self.time = b.bind("time")
        self.sensordata = b.bind("sensordata")
        self.actuator_force = b.bind("actuator_force")
        self.geom_friction = b.expand("geom_friction")
        self.body_mass = b.expand("body_mass")
        self.gainprm = b.expand("actuator_gainprm")
        self.biasprm = b.expand("actuator_biasprm")
        self.forcerange = b.expand("actuator_forcerange")
        self._nominal_mass = self.model.body_mass[self.scene.trunk_body_id]
        self._nominal_gain = self.model.actuator_gainprm[:, 0].copy()
        self._nominal_bias = self.model.actuator_biasprm[:, :3].copy()
        self._nominal_forcerange = self.model.actuator_forcerange.copy()

        s = self.scene
        self._jq, self._jv = s.joint_qpos_adr, s.joint_dof_adr
        self._touch = np.concatenate(
            [np.arange(s.sensor_slices[f"{leg}_touch"].start, s.sensor_slices[f"{leg}_touch"].stop) for leg in go1.LEGS]
        )
        self._foot_vel = [s.sensor_slices[f"{leg}_foot_vel"] for leg in go1.LEGS]
        self._foot_pos = [s.sensor_slices[f"{leg}_foot_pos"] for leg in go1.LEGS]
        self._foot_contact_force = [s.sensor_slices[f"{leg}_foot_contact_force"] for leg in go1.LEGS]
        self._collision_sensors = np.array(
            [s.sensor_slices[f"{b_}_contact"].start for b_ in go1.CONTACT_BODIES if "trunk" not in b_]
        )
        self._trunk_contact = s.sensor_slices[f"{go1.TRUNK_BODY}_contact"].start
        jr = np.stack([go1.JOINT_LOWER, go1.JOINT_UPPER], axis=1)
        mid, half = jr.mean(axis=1), (jr[:, 1] - jr[:, 0]) / 2
        self.soft_lower = mid - cfg.soft_joint_limit * half
        self.soft_upper = mid + cfg.soft_joint_limit * half
        self._payload_qpos = self.model.joint(PAYLOAD_JOINT).qposadr[0] if payload is not None else None
        self.tile_roughness = self.world.roughness.ravel().copy()
        self.tile_type_friction = self.world.type_frictions()

        self.rngs: list[np.random.Generator] = [np.random.default_rng() for _ in range(n)]
        self.tile_friction = np.ones((n, self.world.num_tiles))
        self.action = np.zeros((n, 12))
        self.last_action = np.zeros((n, 12))
        self.last_last_action = np.zeros((n, 12))
        self.last_joint_vel = np.zeros((n, 12))
        self.command = np.zeros((n, 3))
        self.command_timer = np.zeros(n, dtype=int)
        self.friction_timer = np.zeros(n, dtype=int)  # steps to the next redraw of μ (friction_redraw_s)
        self.gait_phase = np.zeros(n)
        self.step_count = np.zeros(n, dtype=int)
        self.added_mass = np.zeros(n)
        self.motor_strength = np.ones(n)
        self.prev_xy = np.zeros((n, 2))
        self.prev_yaw = np.zeros(n)
        self.num_diverged = 0
        self.obs = np.zeros((n, OBS_DIM))
        self.fixed_command = np.full((n, 3), np.nan)  # NaN: sampled; set_command pins a robot's
        if cfg.command is not None:
            self.fixed_command[:] = cfg.command
        # terrain_curriculum: each robot's level (its band of roughness), where its episode started,
        # and whether it has had one (the first reset places it, it does not move it)
        self.terrain_level = np.zeros(n, dtype=int)
        self.spawn_xy = np.zeros((n, 2))
        self._had_episode = np.zeros(n, dtype=bool)
        self._num_levels = len(cfg.curriculum_levels()) if cfg.terrain_curriculum else 0

    # ------------------------------------------------------------------ copies and pickling
    # The batch is a C++ object: a copy rebuilds the world and the batch from the config (both
    # deterministic in it) and restores every simulation's full MuJoCo state, the per-robot model
    # values and the task's own arrays and generators, so that the copy steps exactly as the
    # original would (tested).
    _REBUILT = ("world", "scene", "model", "batch")

    def __getstate__(self) -> dict[str, Any]:
        b = self.batch
        state = {k: v for k, v in self.__dict__.items() if k not in self._REBUILT}
        state["_mj_state"] = {name: b.bind(name).copy() for name in mujoco.batch._STATE_FIELDS}
        state["_mj_model"] = {name: b.expanded(name).copy() for name in mujoco.batch.MODEL_FIELDS
                              if b.expanded(name) is not None}  # fmt: skip
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        state = dict(state)
        mj_state, mj_model = state.pop("_mj_state"), state.pop("_mj_model")
        Go1TerrainTask.__init__(self, state["num_robots"], state["cfg"])
        b = self.batch
        for key, value in state.items():
            current = self.__dict__.get(key)
            if isinstance(current, np.ndarray) and not current.flags.writeable:
                continue  # an output of the batch (sensordata...): forward() below recomputes it
            if isinstance(current, np.ndarray) and current.base is not None and current.shape == np.shape(value):
                current[...] = value  # a live view into the batch: write through it
            else:
                self.__dict__[key] = value
        for name, value in mj_model.items():
            b.expand(name)[...] = value
        b.set_const()
        for name, value in mj_state.items():
            b.bind(name)[...] = value
        b.forward()

    # ------------------------------------------------------------------ reset
    def seed(self, ids: np.ndarray | list[int], rngs: list[np.random.Generator]) -> None:
        for i, rng in zip(ids, rngs, strict=True):
            self.rngs[int(i)] = rng

    def reset(self, ids: np.ndarray | list[int] | None = None, options: dict | None = None) -> None:
        """Reset robots ``ids`` (all by default) with their own generators.

        ``options`` (applied to every robot in ``ids``): ``tile_friction`` a grid of μ per tile;
        ``tile_types`` a grid of type names whose μ the tiles get; ``spawn_xy`` / ``spawn_yaw``;
        ``command`` (vx, vy, yaw rate) fixed for the episode.
        """
        ids = np.arange(self.num_robots) if ids is None else np.asarray(ids, dtype=int)
        if len(ids) == 0:
            return
        options = dict(options or {})
        known = {"tile_friction", "tile_types", "spawn_xy", "spawn_yaw", "command"}
        if set(options) - known:
            raise ValueError(f"unknown reset options {sorted(set(options) - known)}; known: {sorted(known)}")
        friction_override = self._friction_option(options)
        if self._num_levels:  # before the batch reset: it needs where each episode ended
            self._update_terrain_levels(ids)
        self.batch.reset(ids, stage=mujoco.mjtStage.mjSTAGE_NONE)
        for i in (int(k) for k in ids):  # each robot draws from its own generator, always in this order
            rng = self.rngs[i]
            self.tile_friction[i] = self._sample_friction(rng, friction_override)
            interval = self._redraw_interval(rng)  # drawn even under an override: the later draws stay put
            self.friction_timer[i] = interval if friction_override is None else -1
            xy, yaw = self._sample_spawn(i, rng, options)
            self.spawn_xy[i] = xy
            q = self._sample_body(i, rng)
            self._place_robot(i, xy, yaw, q)
            if "command" in options:
                self.fixed_command[i] = options["command"]
            self._resample_command(i)
        self._apply_to_batch(ids)

    def _sample_friction(self, rng: np.random.Generator, override: np.ndarray | None) -> np.ndarray:
        """μ of every tile for one robot's episode, by ``friction_source`` (or the reset option)."""
        cfg, w = self.cfg, self.world
        if override is not None:
            return override
        if cfg.friction_source == "type":
            return self.tile_type_friction
        if cfg.friction_source == "robot":
            return np.full(w.num_tiles, rng.uniform(*cfg.friction_range))
        return rng.uniform(*cfg.friction_range, size=w.num_tiles)

    def _redraw_interval(self, rng: np.random.Generator) -> int:
        """Steps to a robot's next redraw of μ (``friction_redraw_s``; 0: never). Only a (low, high)
        pair draws from ``rng``, so that a fixed interval leaves the robot's other draws as they were."""
        period = self.cfg.friction_redraw_s
        if period is None:
            return 0
        if isinstance(period, tuple):
            period = rng.uniform(*period)
        return max(int(round(period / self.dt)), 1)

    def _redraw_friction(self, ids: np.ndarray) -> None:
        """A new μ for robots ``ids`` (``friction_redraw_s``), from their own generators."""
        if len(ids) == 0:
            return
        for i in ids:
            rng = self.rngs[int(i)]
            self.tile_friction[i] = self._sample_friction(rng, None)
            self.friction_timer[i] = self._redraw_interval(rng)
        self.geom_friction[ids[:, None], self.scene.tile_geom_ids[None, :], 0] = self.tile_friction[ids]

    def _sample_spawn(self, i: int, rng: np.random.Generator, options: dict) -> tuple[np.ndarray, float]:
        """A spawn point away from the edges and a heading (the reset options win; drawn anyway,
        so that an option does not shift the robot's later draws)."""
        ex, ey = self.world.extent
        mx, my = max(ex - self.cfg.spawn_margin, 0.0), max(ey - self.cfg.spawn_margin, 0.0)
        if self._num_levels:  # in the band of the robot's level (its part within the margin)
            lo, hi = self._band_x(int(self.terrain_level[i]))
            lo, hi = min(max(lo, -mx), mx), max(min(hi, mx), -mx)
            xy = rng.uniform([lo, -my], [max(hi, lo), my])
        else:
            xy = rng.uniform([-mx, -my], [mx, my])
        yaw = rng.uniform(-np.pi, np.pi)
        if "spawn_xy" in options:
            xy = np.asarray(options["spawn_xy"], dtype=float)
        if "spawn_yaw" in options:
            yaw = float(options["spawn_yaw"])
        return xy, yaw

    def _update_terrain_levels(self, ids: np.ndarray) -> None:
        """legged_gym's ``_update_terrain_curriculum`` for robots ``ids``, whose episode ends here."""
        cfg, n_levels = self.cfg, self._num_levels
        for i in (int(k) for k in ids):
            rng = self.rngs[i]
            if not self._had_episode[i]:  # legged_gym starts robots up to level 5 of 10: here the lower half
                self.terrain_level[i] = rng.integers((n_levels + 1) // 2)
                self._had_episode[i] = True
                continue
            walked = float(np.linalg.norm(self.qpos[i, 0:2] - self.spawn_xy[i]))  # NaN (diverged): no move
            up = walked > cfg.curriculum_promote_m
            down = not up and walked < 0.5 * float(np.linalg.norm(self.command[i, 0:2])) * cfg.episode_length_s
            level = int(self.terrain_level[i]) + int(up) - int(down)
            self.terrain_level[i] = rng.integers(n_levels) if level >= n_levels else max(level, 0)

    def _band_x(self, level: int) -> tuple[float, float]:
        """The x range (m) of the tile columns of terrain_curriculum's ``level``."""
        w = self.world
        cols = np.flatnonzero(column_levels(w.cols, self._num_levels) == level)
        return cols[0] * w.tile_size - w.extent[0], (cols[-1] + 1) * w.tile_size - w.extent[0]

    def _sample_body(self, i: int, rng: np.random.Generator) -> np.ndarray:
        """Domain randomisation of robot ``i`` (added mass, motor strength, gait phase); its
        initial joint positions."""
        cfg = self.cfg
        self.added_mass[i] = rng.uniform(*cfg.added_mass_range)
        self.motor_strength[i] = rng.uniform(*cfg.motor_strength_range)
        q = go1.DEFAULT_POSE + rng.uniform(-cfg.joint_noise, cfg.joint_noise, size=12)
        self.gait_phase[i] = rng.uniform()
        return q

    def _place_robot(self, i: int, xy: np.ndarray, yaw: float, q: np.ndarray) -> None:
        """Robot ``i`` (and its payload, if any) at ``xy``, ``yaw``, above the tile's roughness."""
        w = self.world
        z = go1.NOMINAL_HEIGHT + self.tile_roughness[w.tile_at(xy)] / 2 + 0.01
        self.qpos[i, 0:3] = (xy[0], xy[1], z)
        self.qpos[i, 3:7] = (np.cos(yaw / 2), 0, 0, np.sin(yaw / 2))
        self.qpos[i, self._jq] = q
        if self._payload_qpos is not None:  # the box rests behind the robot, rope nearly taut
            a = self._payload_qpos
            bxy = xy + payload_offset() * np.array([np.cos(yaw), np.sin(yaw)])
            bz = PAYLOAD_SIZE[2] + self.tile_roughness[w.tile_at(bxy)] + 0.01
            self.qpos[i, a : a + 3] = (bxy[0], bxy[1], bz)
            self.qpos[i, a + 3 : a + 7] = (np.cos(yaw / 2), 0, 0, np.sin(yaw / 2))
        self.prev_xy[i] = xy
        self.prev_yaw[i] = yaw

    def _apply_to_batch(self, ids: np.ndarray) -> None:
        """Write the sampled friction, mass and motor strength into the batch's models, zero the
        velocities and action history, and compute the first observation."""
        b = self.batch
        self.geom_friction[ids[:, None], self.scene.tile_geom_ids[None, :], 0] = self.tile_friction[ids]
        self.body_mass[ids, self.scene.trunk_body_id] = self._nominal_mass + self.added_mass[ids]
        ms = self.motor_strength[ids][:, None]
        self.gainprm[ids, :, 0] = self._nominal_gain * ms
        self.biasprm[ids, :, 1:3] = self._nominal_bias[None, :, 1:3] * ms[..., None]
        self.forcerange[ids] = self._nominal_forcerange * ms[..., None]
        b.set_const(ids)
        self.qvel[ids] = 0.0
        self.ctrl[ids] = self.qpos[np.ix_(ids, self._jq)]
        b.forward(ids)
        self.action[ids] = 0.0
        self.last_action[ids] = 0.0
        self.last_last_action[ids] = 0.0
        self.last_joint_vel[ids] = 0.0
        self.step_count[ids] = 0
        self.obs[ids] = self._observe(ids)

    def _friction_option(self, options: dict) -> np.ndarray | None:
        w = self.world
        if "tile_types" in options:
            names = np.asarray(options["tile_types"], dtype=object)
            if names.shape != (w.rows, w.cols):
                raise ValueError(f"tile_types must be a {w.rows}x{w.cols} grid, got {names.shape}")
            for name in names.ravel():
                if name not in TERRAIN_TYPES:
                    raise ValueError(f"unknown terrain type {name!r}; known: {', '.join(TYPE_NAMES)}")
            return np.array([TERRAIN_TYPES[nm].friction for nm in names.ravel()])
        if "tile_friction" in options:
            mu = np.asarray(options["tile_friction"], dtype=float)
            if mu.size == 1:
                mu = np.full(w.num_tiles, float(mu))
            if mu.shape not in ((w.rows, w.cols), (w.num_tiles,)):
                raise ValueError(f"tile_friction must be a scalar or a {w.rows}x{w.cols} grid, got {mu.shape}")
            if not (np.isfinite(mu).all() and (mu > 0).all()):
                raise ValueError("tile_friction values must be finite and > 0")
            return mu.ravel()
        return None

    # --------------------------------------------------------------- commands
    def set_command(self, ids: np.ndarray | int, command: np.ndarray) -> None:
        """Pin the command of robots ``ids`` to (vx, vy, yaw rate); NaN unpins (sampled again)."""
        ids = np.atleast_1d(np.asarray(ids, dtype=int))
        command = np.broadcast_to(np.asarray(command, dtype=float), (len(ids), 3))
        self.fixed_command[ids] = command
        for i in ids:
            self._resample_command(int(i))
        self.obs[ids, OBS_SLICES["command"]] = self.command[ids]

    def _resample_command(self, i: int) -> None:
        cfg = self.cfg
        self.command_timer[i] = int(round(cfg.command_resample_s / self.dt))
        if not np.isnan(self.fixed_command[i]).any():
            self.command[i] = self.fixed_command[i]
            return
        rng = self.rngs[i]
        self.command[i] = (
            rng.uniform(*cfg.command_vx_range),
            rng.uniform(*cfg.command_vy_range),
            rng.uniform(*cfg.command_yaw_range),
        )
        # drawn only when asked for, so that every other configuration keeps its random stream
        if cfg.command_straight_prob > 0 and rng.random() < cfg.command_straight_prob:
            self.command[i, 1:] = 0.0

    # ------------------------------------------------------------------- step
    def step(self, action: np.ndarray, autoreset: bool = True) -> tuple:
        """Apply (N, 12) actions in [-1, 1]; return obs, reward, terminated, truncated, info.

        With ``autoreset``, robots whose episode ended are reset in the same call: ``obs`` holds
        their first observation and ``info['final_obs']`` the last one of the ended episode.
        """
        action = np.asarray(action, dtype=float)
        if action.shape != (self.num_robots, 12):
            raise ValueError(f"actions must have shape ({self.num_robots}, 12), got {action.shape}")
        if not np.isfinite(action).all():
            bad = np.flatnonzero(~np.isfinite(action).all(axis=1))
            raise ValueError(f"actions must be finite; NaN or inf for robot(s) {bad.tolist()}")
        cfg = self.cfg
        n = self.num_robots
        self.last_last_action[:] = self.last_action
        self.last_action[:] = self.action
        self.action[:] = np.clip(action, -1.0, 1.0)
        self.ctrl[:] = go1.DEFAULT_POSE + cfg.action_scale * self.action
        t_before = self.time.copy()
        self.batch.step(nstep=cfg.substeps)

        # A simulation MuJoCo found unstable was reset inside mj_step (its time went back).
        diverged = self.time < t_before + (cfg.substeps - 0.5) * PHYSICS_DT
        diverged |= ~np.isfinite(self.qpos).all(axis=1) | ~np.isfinite(self.qvel).all(axis=1)
        diverged |= np.abs(self.qvel).max(axis=1) > MAX_JOINT_SPEED
        self.step_count += 1
        self.gait_phase = (self.gait_phase + cfg.gait_frequency * self.dt) % 1.0

        k = self._kinematics()
        terms = self._reward_terms(k)
        scaled = {name: cfg.reward_scales[name] * value * self.dt for name, value in terms.items()}

        fell = (k["gravity"][:, 2] > -math.cos(cfg.fall_tilt)) | (self.sensordata[:, self._trunk_contact] > 0)
        ex, ey = self.world.extent
        xy = self.qpos[:, 0:2]
        out = (np.abs(xy[:, 0]) > ex - cfg.edge_margin) | (np.abs(xy[:, 1]) > ey - cfg.edge_margin)
        terminated = fell & ~diverged
        reward = total_reward(scaled, terminated, cfg)
        truncated = ((self.step_count >= self.max_episode_steps) | out | diverged) & ~terminated
        reward[diverged] = 0.0

        self.command_timer -= 1
        for i in np.flatnonzero(self.command_timer <= 0):
            self._resample_command(int(i))
        if self.cfg.friction_redraw_s is not None:  # μ redrawn within the episode: it applies from the next step
            self.friction_timer -= 1
            self._redraw_friction(np.flatnonzero(self.friction_timer == 0))
        obs = self._observe(None, k)
        obs[diverged] = self.obs[diverged]  # the last finite observation stands in
        info = self._info(k, scaled)
        info["diverged"] = diverged
        info["fell"] = terminated
        if self._num_levels:
            info["terrain_level"] = self.terrain_level.copy()  # the level of the episode this step belongs to
        self.last_joint_vel[:] = k["joint_vel"]
        self.prev_xy[:] = xy
        self.prev_yaw[:] = k["yaw"]
        self.obs = obs
        done = terminated | truncated
        if diverged.any():
            self.num_diverged += int(diverged.sum())
        info["num_diverged"] = np.full(n, self.num_diverged)
        if autoreset and done.any():
            ids = np.flatnonzero(done)
            info["final_obs"] = obs.copy()
            self.reset(ids)
            obs = self.obs.copy()
        else:
            obs = obs.copy()
        return obs, reward, terminated, truncated, info

    def combine_rewards(self, scaled: dict[str, np.ndarray]) -> np.ndarray:
        cfg = self.cfg
        return combine_rewards(scaled, cfg.reward_combination, cfg.negative_reward_sigma)

    # ------------------------------------------------------------- quantities
    def _kinematics(self, ids: np.ndarray | None = None) -> dict[str, np.ndarray]:
        sl = slice(None) if ids is None else ids
        qpos, qvel, sd = self.qpos[sl], self.qvel[sl], self.sensordata[sl]
        rot = quat_to_mat(qpos[:, 3:7])
        yaw = heading(qpos[:, 3:7])
        foot_pos = np.stack([sd[:, s] for s in self._foot_pos], axis=1)  # (N, 4, 3) world
        foot_vel = np.stack([sd[:, s] for s in self._foot_vel], axis=1)
        return {
            "rot": rot,
            "yaw": yaw,
            "gravity": -rot[:, 2, :],  # world -z in the trunk frame (rot^T @ [0, 0, -1])
            "lin_vel": np.einsum("nji,nj->ni", rot, qvel[:, 0:3]),  # trunk frame
            "ang_vel": qvel[:, 3:6].copy(),  # free-joint angular velocity is in the trunk frame
            "joint_pos": qpos[:, self._jq],
            "joint_vel": qvel[:, self._jv],
            "foot_pos": foot_pos,
            "foot_vel": foot_vel,
            "foot_force": sd[:, self._touch],
            "foot_contact_force": np.stack([sd[:, s] for s in self._foot_contact_force], axis=1),  # (N, 4, 3) world
        }

    def desired_contact(self, phase: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Per-foot clock phase (N, 4) and desired contact state κ (N, 4), walk-these-ways style."""
        cfg = self.cfg
        phase = self.gait_phase if phase is None else phase
        foot_phase = (phase[:, None] + np.asarray(cfg.gait_phase_offsets)[None]) % 1.0
        d = cfg.gait_stance_fraction
        # Remap so that stance fills [0, 0.5) and swing [0.5, 1) whatever the stance fraction.
        idx = np.where(foot_phase < d, foot_phase * (0.5 / d), 0.5 + (foot_phase - d) * (0.5 / (1 - d)))
        cdf = _normal_cdf
        k = cfg.gait_kappa
        kappa = cdf(idx, k) * (1 - cdf(idx - 0.5, k)) + cdf(idx - 1, k) * (1 - cdf(idx - 1.5, k))
        return idx, kappa

    def _reward_terms(self, k: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Unscaled reward terms, one (N,) array each. Formulas: see Go1Env's docstring."""
        cfg = self.cfg
        cmd = self.command
        phase, kappa = self.desired_contact()
        # swing height target: 0 in stance, the apex at mid-swing, + the foot radius (the sensor is at its centre)
        lift = 1 - np.abs(1 - 2 * np.clip(2 * phase - 1, 0, 1))
        target_z = cfg.foot_clearance_height * lift + go1.FOOT_RADIUS
        q, qd = k["joint_pos"], k["joint_vel"]
        force = k["foot_force"]
        foot_v2 = np.sum(k["foot_vel"] ** 2, axis=-1)
        collisions = (self.sensordata[:, self._collision_sensors] > 0).sum(axis=1)
        return {
            "tracking_lin_vel": np.exp(
                -np.sum((k["lin_vel"][:, :2] - cmd[:, :2]) ** 2, axis=1) / cfg.tracking_sigma_lin
            ),
            "tracking_ang_vel": np.exp(-((k["ang_vel"][:, 2] - cmd[:, 2]) ** 2) / cfg.tracking_sigma_ang),
            # walk-these-ways' tracking_contacts_shaped_force / _vel: penalties (<= 0), scale +4.
            "feet_swing": -np.mean((1 - kappa) * (1 - np.exp(-(force**2) / cfg.foot_force_sigma)), axis=1),
            "feet_stance": -np.mean(kappa * (1 - np.exp(-foot_v2 / cfg.foot_vel_sigma)), axis=1),
            "dof_pos_limits": np.sum(np.maximum(self.soft_lower - q, 0) + np.maximum(q - self.soft_upper, 0), axis=1),
            "torques": np.sum(self.actuator_force**2, axis=1),
            "dof_vel": np.sum(qd**2, axis=1),
            "dof_acc": np.sum(((qd - self.last_joint_vel) / self.dt) ** 2, axis=1),
            "collision": collisions.astype(float),
            "orientation": np.sum(k["gravity"][:, :2] ** 2, axis=1),
            "action_rate": np.sum((self.action - self.last_action) ** 2, axis=1),
            "action_smoothness": np.sum((self.action - 2 * self.last_action + self.last_last_action) ** 2, axis=1),
            "feet_clearance": np.sum((1 - kappa) * (target_z - k["foot_pos"][..., 2]) ** 2, axis=1),
            # legged_gym's _reward_stumble: a foot pushed sideways more than 5x as hard as it is held up,
            # i.e. it hit the side of a bump rather than stood on it.
            "feet_stumble": stumbling(k["foot_contact_force"]).any(axis=1).astype(float),
        }

    def _observe(self, ids: np.ndarray | None, k: dict | None = None) -> np.ndarray:
        sl = slice(None) if ids is None else ids
        k = self._kinematics(ids) if k is None else k
        phase = self.gait_phase[sl]
        foot_phase = (phase[:, None] + np.asarray(self.cfg.gait_phase_offsets)[None]) % 1.0
        return np.concatenate(
            [
                k["joint_pos"] - go1.DEFAULT_POSE,
                k["joint_vel"],
                k["gravity"],
                k["yaw"][:, None],
                self.action[sl],
                np.sin(2 * np.pi * foot_phase),
                self.command[sl],
            ],
            axis=1,
        )

    def _info(self, k: dict, scaled: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        n = self.num_robots
        rows = np.arange(n)[:, None]
        foot_tile = self.world.tile_at(k["foot_pos"][..., :2])  # (N, 4)
        trunk_tile = self.world.tile_at(self.qpos[:, 0:2])
        foot_mu = self.tile_friction[rows, foot_tile]
        foot_rough = self.tile_roughness[foot_tile]
        contact = k["foot_force"] > 0
        n_contact = contact.sum(axis=1)
        any_contact = n_contact > 0
        safe = np.maximum(n_contact, 1)
        mu = np.where(
            any_contact,
            (foot_mu * contact).sum(axis=1) / safe,
            self.tile_friction[np.arange(n), trunk_tile],
        )
        rough = np.where(any_contact, (foot_rough * contact).sum(axis=1) / safe, self.tile_roughness[trunk_tile])
        dxy = self.qpos[:, 0:2] - self.prev_xy
        c, s = np.cos(self.prev_yaw), np.sin(self.prev_yaw)
        displacement = np.stack([c * dxy[:, 0] + s * dxy[:, 1], -s * dxy[:, 0] + c * dxy[:, 1]], axis=1)
        info = {f"reward_{name}": v for name, v in scaled.items()}
        info.update(
            terrain_friction=mu,
            terrain_roughness=rough,
            foot_friction=foot_mu,
            foot_roughness=foot_rough,
            foot_tile=foot_tile,
            trunk_tile=trunk_tile,
            foot_contact=contact,
            foot_pos=k["foot_pos"],
            base_pos=self.qpos[:, 0:3].copy(),
            base_quat=self.qpos[:, 3:7].copy(),
            base_yaw=k["yaw"],
            base_lin_vel=k["lin_vel"],
            base_ang_vel=k["ang_vel"],
            displacement=displacement,
            command=self.command.copy(),
            added_mass=self.added_mass.copy(),
            motor_strength=self.motor_strength.copy(),
        )
        return info

    def reset_info(self, ids: np.ndarray | None = None) -> dict[str, np.ndarray]:
        """The step info's keys for the state right after a reset (rewards zero)."""
        k = self._kinematics()
        zero = {name: np.zeros(self.num_robots) for name in self.cfg.reward_scales}
        info = self._info(k, zero)
        info["diverged"] = np.zeros(self.num_robots, dtype=bool)
        info["fell"] = np.zeros(self.num_robots, dtype=bool)
        info["num_diverged"] = np.full(self.num_robots, self.num_diverged)
        if ids is not None:
            info = {key: v[ids] for key, v in info.items()}
        return info
