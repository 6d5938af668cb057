"""Every tunable of the locomotion task, typed, with its default and its allowed range.

``TaskConfig(**kwargs)`` is what ``gym.make(id, **kwargs)`` builds; unknown names and values out
of range raise ``ValueError`` with the allowed range in the message.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
from dataclasses import dataclass, field
from typing import Any

from asmp_envs.sim.terrain import TERRAIN_TYPES

# Weights of Appendix Table 1 (paper), with the gait terms as walk-these-ways implements them:
# penalty-valued terms (<= 0) with scale +4 (walk-these-ways, go1_gym/envs/rewards/corl_rewards.py:
# tracking_contacts_shaped_force/_vel). A scaled term's group in the
# "positive_exp" combination is the sign of its value, not of its weight.
DEFAULT_REWARD_SCALES: dict[str, float] = {
    "tracking_lin_vel": 1.0,
    "tracking_ang_vel": 0.5,
    "feet_swing": 4.0,
    "feet_stance": 4.0,
    "dof_pos_limits": -10.0,
    "torques": -1e-4,
    "dof_vel": -1e-4,
    "dof_acc": -2.5e-7,
    "collision": -5.0,
    "orientation": -5.0,
    "action_rate": -0.1,
    "action_smoothness": -0.1,
    # Not in the paper's table, off by default: walk-these-ways' feet_clearance_cmd_linear (its scale -30).
    "feet_clearance": 0.0,
    # Not in the paper's table, off by default: legged_gym's stumble penalty (feet_stumble, its scale 0),
    # 1 for a step where any foot hits the side of a bump (see asmp_envs.tasks.locomotion.stumbling).
    "feet_stumble": 0.0,
}
REWARD_COMBINATIONS = ("positive_exp", "sum", "clip")
FRICTION_SOURCES = ("uniform", "robot", "type")
# What the env can make: tile friction in (0, FRICTION_MAX], roughness in [0, ROUGHNESS_MAX] m.
FRICTION_MAX = 10.0
ROUGHNESS_MAX = 0.2
PAYLOAD_MASS_MAX = 50.0  # kg


def _pair(name: str, value: Any, lo: float = -math.inf, hi: float = math.inf) -> tuple:
    try:
        a, b = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a (low, high) pair, got {value!r}") from None
    if not (lo <= a <= b <= hi):
        raise ValueError(f"{name} must satisfy {lo} <= low <= high <= {hi}, got ({a}, {b})")
    return (a, b)


@dataclass
class TaskConfig:
    # terrain
    friction_range: tuple[float, float] = (0.25, 3.0)
    # "uniform": U(friction_range) per tile; "robot": one U(friction_range) for all of a robot's tiles
    # per episode (walk-these-ways' per-robot randomisation); "type": the tile type's μ
    friction_source: str = "uniform"
    # seconds between redraws of a robot's μ within its episode (by friction_source's rule; None: once per
    # episode), so that the estimate must follow μ when it changes under the robot, as on a path over tiles;
    # a (low, high) pair draws each interval from U(low, high) with the robot's generator
    friction_redraw_s: float | tuple[float, float] | None = None
    roughness_levels: tuple[float, ...] | None = None  # None: flat world
    # legged_gym's terrain curriculum (_update_terrain_curriculum), off by default: the world's tile
    # columns are bands of rising roughness (flat, then each level, west to east), a robot starts each
    # episode in the band of its level, and at the end of an episode it moves up a level when it walked
    # more than curriculum_promote_m from its start, down when it walked less than half its commanded
    # distance over a whole episode; past the last level it goes to a random one.
    terrain_curriculum: bool = False
    curriculum_promote_m: float = 4.0  # legged_gym: half its 8 m terrain block
    tile_layout: list | None = None  # grid of terrain type names
    tile_roughness: list | None = None  # grid of roughness values (m)
    tile_rows: int = 16
    tile_cols: int = 16
    tile_size: float = 2.0
    world_seed: int = 0
    # control
    action_scale: float = 0.5
    substeps: int = 4
    # gait clock (walk-these-ways trot)
    gait_frequency: float = 3.0
    gait_phase_offsets: tuple[float, float, float, float] = (0.0, 0.5, 0.5, 0.0)  # FR FL RR RL
    gait_stance_fraction: float = 0.5
    gait_kappa: float = 0.07
    # reward
    reward_scales: dict[str, float] = field(default_factory=lambda: dict(DEFAULT_REWARD_SCALES))
    reward_combination: str = "positive_exp"
    negative_reward_sigma: float = 0.02
    # Added to the reward of the step a robot falls, after the combination: legged_gym's and
    # walk-these-ways' "termination" term, which both add after their positive-only clipping / exp
    # (legged_robot.py compute_reward, "add termination reward after clipping"; scale 0 by default there).
    # Under "positive_exp" a fall otherwise costs only the reward the robot would have earned after it.
    fall_penalty: float = 0.0
    tracking_sigma_lin: float = 0.25
    tracking_sigma_ang: float = 0.25
    foot_force_sigma: float = 100.0
    foot_vel_sigma: float = 10.0
    foot_clearance_height: float = 0.08  # m, the feet_clearance term's swing apex (walk-these-ways' trot: 0.08)
    soft_joint_limit: float = 0.9
    # commands
    command_vx_range: tuple[float, float] = (-1.0, 1.5)
    command_vy_range: tuple[float, float] = (-0.6, 0.6)
    command_yaw_range: tuple[float, float] = (-1.0, 1.0)
    command_resample_s: float = 10.0
    # The chance that a command draw walks straight ahead (vx from its range, vy = yaw rate = 0): a mix of
    # the straight walks every estimation score uses and the turning walks a vision collection makes.
    command_straight_prob: float = 0.0
    command: tuple[float, float, float] | None = None  # fixed command for every robot
    # episode
    episode_length_s: float = 20.0
    fall_tilt: float = 1.0  # rad; also a fall: the trunk touches the ground
    edge_margin: float = 1.0  # m; an episode is truncated this close to the world's edge
    spawn_margin: float = 3.0  # m from the edge
    # payload: a box of foot-like material towed behind the trunk by a rope (0 = none)
    payload_mass: float = 0.0  # kg
    # domain randomisation
    added_mass_range: tuple[float, float] = (-0.5, 1.5)  # kg on the trunk
    motor_strength_range: tuple[float, float] = (0.9, 1.1)  # scales Kp, Kd and torque limit
    joint_noise: float = 0.05  # rad, uniform, at reset
    nthread: int = 2

    def curriculum_levels(self) -> tuple[float, ...]:
        """terrain_curriculum's levels (m): flat, then every roughness level, rising."""
        return (0.0, *sorted({float(x) for x in self.roughness_levels or () if x > 0}))

    def __post_init__(self) -> None:
        self.friction_range = _pair("friction_range", self.friction_range, 0.0, FRICTION_MAX)
        if self.friction_range[0] <= 0:
            raise ValueError(f"friction_range must be > 0, got {self.friction_range}")
        if self.friction_source not in FRICTION_SOURCES:
            raise ValueError(f"friction_source must be one of {FRICTION_SOURCES}, got {self.friction_source!r}")
        if self.friction_redraw_s is not None:
            if isinstance(self.friction_redraw_s, (list, tuple)):
                self.friction_redraw_s = _pair("friction_redraw_s", self.friction_redraw_s)
                shortest, longest = self.friction_redraw_s
            else:
                self.friction_redraw_s = shortest = longest = float(self.friction_redraw_s)
            if not (shortest > 0 and math.isfinite(longest)):
                raise ValueError(f"friction_redraw_s must be > 0 s and finite (or None), got {self.friction_redraw_s}")
            if self.friction_source == "type":
                raise ValueError("friction_redraw_s redraws a random μ: it needs friction_source 'uniform' or 'robot'")
        if self.roughness_levels is not None:
            self.roughness_levels = tuple(float(x) for x in self.roughness_levels)
            if any(not (0 <= x <= ROUGHNESS_MAX) for x in self.roughness_levels):
                raise ValueError(f"roughness_levels must lie in [0, {ROUGHNESS_MAX}] m, got {self.roughness_levels}")
        self.terrain_curriculum = bool(self.terrain_curriculum)
        if self.terrain_curriculum:
            if not any(x > 0 for x in self.roughness_levels or ()):
                raise ValueError("terrain_curriculum needs roughness_levels above 0 m (its levels)")
            if self.tile_roughness is not None:
                raise ValueError("terrain_curriculum lays out the roughness itself: leave tile_roughness None")
            levels = len(self.curriculum_levels())
            if int(self.tile_cols) < levels:
                raise ValueError(f"terrain_curriculum needs a tile column per level ({levels}), got {self.tile_cols}")
        if self.tile_layout is not None:
            for name in (n for row in self.tile_layout for n in row):
                if name not in TERRAIN_TYPES:
                    close = difflib.get_close_matches(str(name), TERRAIN_TYPES, n=1)
                    hint = f" (did you mean {close[0]!r}?)" if close else ""
                    raise ValueError(f"unknown terrain type {name!r}{hint}; known: {', '.join(TERRAIN_TYPES)}")
        for name in ("tile_rows", "tile_cols", "substeps"):
            if int(getattr(self, name)) < 1:
                raise ValueError(f"{name} must be >= 1, got {getattr(self, name)}")
        for name in (
            "tile_size", "action_scale", "gait_frequency", "gait_kappa", "negative_reward_sigma",
            "tracking_sigma_lin", "tracking_sigma_ang", "foot_force_sigma", "foot_vel_sigma",
            "command_resample_s", "episode_length_s", "fall_tilt", "foot_clearance_height", "curriculum_promote_m",
        ):  # fmt: skip
            if not float(getattr(self, name)) > 0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)}")
        if not 0 < self.gait_stance_fraction < 1:
            raise ValueError(f"gait_stance_fraction must be in (0, 1), got {self.gait_stance_fraction}")
        if not 0 < self.soft_joint_limit <= 1:
            raise ValueError(f"soft_joint_limit must be in (0, 1], got {self.soft_joint_limit}")
        if len(self.gait_phase_offsets) != 4:
            raise ValueError("gait_phase_offsets needs one offset per foot (FR, FL, RR, RL)")
        unknown = set(self.reward_scales) - set(DEFAULT_REWARD_SCALES)
        if unknown:
            raise ValueError(f"unknown reward terms {sorted(unknown)}; known: {', '.join(DEFAULT_REWARD_SCALES)}")
        self.reward_scales = {**DEFAULT_REWARD_SCALES, **self.reward_scales}
        if not (math.isfinite(self.fall_penalty) and self.fall_penalty <= 0):
            raise ValueError(
                f"fall_penalty is added to the reward of a fall: it must be finite and <= 0, got {self.fall_penalty}"
            )
        if self.reward_combination not in REWARD_COMBINATIONS:
            raise ValueError(
                f"reward_combination must be one of {REWARD_COMBINATIONS}, got {self.reward_combination!r}"
            )
        self.command_vx_range = _pair("command_vx_range", self.command_vx_range)
        self.command_vy_range = _pair("command_vy_range", self.command_vy_range)
        self.command_yaw_range = _pair("command_yaw_range", self.command_yaw_range)
        self.command_straight_prob = float(self.command_straight_prob)
        if not 0.0 <= self.command_straight_prob <= 1.0:
            raise ValueError(f"command_straight_prob is a probability in [0, 1], got {self.command_straight_prob}")
        if self.command is not None:
            command = tuple(float(c) for c in self.command)
            if len(command) != 3 or not all(math.isfinite(c) for c in command):
                raise ValueError(f"command must be 3 finite numbers (vx, vy, yaw rate), got {self.command}")
            self.command = (command[0], command[1], command[2])
        self.added_mass_range = _pair("added_mass_range", self.added_mass_range, -3.0, 20.0)
        self.motor_strength_range = _pair("motor_strength_range", self.motor_strength_range, 0.1, 3.0)
        self.payload_mass = float(self.payload_mass)
        if not (0.0 <= self.payload_mass <= PAYLOAD_MASS_MAX):
            raise ValueError(f"payload_mass must lie in [0, {PAYLOAD_MASS_MAX}] kg (0: none), got {self.payload_mass}")
        if self.joint_noise < 0:
            raise ValueError(f"joint_noise must be >= 0, got {self.joint_noise}")
        if self.spawn_margin < self.edge_margin:
            raise ValueError("spawn_margin must be >= edge_margin")

    @classmethod
    def from_kwargs(cls, **kwargs: Any) -> TaskConfig:
        names = {f.name for f in dataclasses.fields(cls)}
        for key in kwargs:
            if key not in names:
                close = difflib.get_close_matches(key, names, n=1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                raise TypeError(f"unknown env argument {key!r}{hint}")
        return cls(**kwargs)
