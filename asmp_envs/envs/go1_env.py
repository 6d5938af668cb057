"""The single-robot Gymnasium env: the N = 1 view of ``Go1TerrainTask``."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces

from asmp_envs.envs.rendering import RENDER_MODES, SceneRenderer, check_render_mode
from asmp_envs.tasks.config import TaskConfig
from asmp_envs.tasks.locomotion import OBS_DIM, Go1TerrainTask


def observation_space() -> spaces.Box:
    return spaces.Box(-np.inf, np.inf, shape=(OBS_DIM,), dtype=np.float64)


def action_space() -> spaces.Box:
    return spaces.Box(-1.0, 1.0, shape=(12,), dtype=np.float32)


class Go1Env(gym.Env):
    r"""
    ## Description

    A Unitree Go1 (12.7 kg, 12 position-controlled joints) walks on a world of square terrain
    tiles (default 16 x 16 tiles of 2 m), each with its own friction μ and roughness. It tracks a
    velocity command (forward, lateral, yaw rate) while following a fixed 3 Hz trotting contact
    schedule. This is the locomotion task of Margolis et al., "Learning to See Physical Properties
    with Active Sensing Motor Policies" (CoRL 2023), Appendix A, with rewards written as
    walk-these-ways implements them. The privileged terrain parameters under the feet are in
    ``info`` for the state estimator (``ASMP-Go1-*`` ids).

    Physics: MuJoCo, 5 ms step, 4 substeps per action (a 50 Hz policy), implicitfast
    integrator, PGS solver with 10 iterations, elliptic friction cones (pyramidal cones make
    contact soft at high μ: the feet sank 9.5 cm at μ = 3 in a zero-action stance,
    ``benchmarks/results/friction_cones.json``). Tiles win MuJoCo's friction priority,
    so the tile's μ is the contact's μ.

    Registered ids: ``Go1Friction-v0`` (flat, μ ~ U(0.25, 3.0) per tile), ``Go1Roughness-v0``
    (μ = 1, roughness varies), ``Go1Terrain-v0`` (both).

    ## Action Space

    ``Box(-1, 1, (12,), float32)``: joint position targets around the default pose,
    ``q_target = q_default + action_scale * a`` (``action_scale = 0.5`` rad; walk-these-ways uses
    0.25 but clips actions at ±10, while this env bounds them at ±1). Order FR, FL, RR, RL, each
    (hip, thigh, calf). Non-finite actions raise ``ValueError``.

    | index | joint | default (rad) | range (rad) | torque limit (N·m) |
    |-------|-------|---------------|-------------|--------------------|
    | 0, 3, 6, 9 | hip abduction | ±0.1 | [-0.863, 0.863] | 23.7 |
    | 1, 4, 7, 10 | thigh | 0.9 | [-0.686, 4.501] | 23.7 |
    | 2, 5, 8, 11 | calf (knee) | -1.8 | [-2.818, -0.888] | 35.55 |

    ## Observation Space

    ``Box(-inf, inf, (47,), float64)``, Appendix Table 2 plus the command, in physical units
    (normalise with ``VecNormalize``); ``asmp_envs.tasks.locomotion.OBS_SLICES`` names the parts.

    | slice | name | description | unit |
    |-------|------|-------------|------|
    | 0:12 | joint_pos | q − q_default | rad |
    | 12:24 | joint_vel | q̇ | rad/s |
    | 24:27 | projected_gravity | unit gravity in the trunk frame | – |
    | 27 | yaw | trunk yaw in the world frame, in [-π, π) | rad |
    | 28:40 | last_action | the action applied at the previous step | – |
    | 40:44 | clock | sin(2π φ_foot), the timing reference of the trot | – |
    | 44:47 | command | vx, vy (trunk yaw frame), yaw rate | m/s, rad/s |

    ## Rewards

    Each term r_k is computed unscaled, multiplied by its weight w_k (``reward_scales``) and by
    the control step dt = 0.02 s; ``info["reward_<k>"]`` holds w_k · r_k · dt. Defaults:

    | term | r_k | w_k |
    |------|-----|-----|
    | tracking_lin_vel | exp(−‖v_xy − v^cmd_xy‖² / σ_lin), σ_lin = 0.25 | +1.0 |
    | tracking_ang_vel | exp(−(ω_z − ω^cmd_z)² / σ_ang), σ_ang = 0.25 | +0.5 |
    | feet_swing | −mean_feet (1 − κ) · (1 − exp(−f² / 100)), f the foot's normal force (N) | +4.0 |
    | feet_stance | −mean_feet κ · (1 − exp(−‖v^foot‖² / 10)), v^foot the foot's 3-D velocity | +4.0 |
    | dof_pos_limits | Σ_j max(q_lo' − q, 0) + max(q − q_hi', 0), soft limits at 0.9 of the range | −10.0 |
    | torques | Σ τ² | −1e-4 |
    | dof_vel | Σ q̇² | −1e-4 |
    | dof_acc | Σ ((q̇_t − q̇_{t−1}) / dt)² | −2.5e-7 |
    | collision | number of hips and thighs touching the ground | −5.0 |
    | orientation | ‖g_xy‖², g the projected gravity | −5.0 |
    | action_rate | ‖a_t − a_{t−1}‖² | −0.1 |
    | action_smoothness | ‖a_t − 2a_{t−1} + a_{t−2}‖² | −0.1 |
    | feet_clearance | Σ_feet (1 − κ) · (h · l(φ) + r_foot − z_foot)², l rising 0 → 1 → 0 over the swing | 0 (off) |
    | feet_stumble | 1 if any foot's contact force is ‖F_xy‖ > 5 · |F_z| (world frame), else 0 | 0 (off) |

    ``feet_clearance`` is not in the paper's table: walk-these-ways' ``feet_clearance_cmd_linear``
    (its scale −30), with h = ``foot_clearance_height`` (0.08 m) and z_foot the foot centre's world
    height (the terrain is centred on z = 0), switched on with ``reward_scales={"feet_clearance": -30}``.
    ``feet_stumble`` is not in it either: legged_gym's stumble penalty (``_reward_stumble``, a foot that
    hits the side of a bump instead of standing on it; its scale 0 there too).

    κ is the desired contact state of each foot: with φ the foot's clock phase (offsets FR 0,
    FL 0.5, RR 0.5, RL 0: a trot), remapped so that stance is φ ∈ [0, 0.5),
    κ = Φ(φ)(1 − Φ(φ − 0.5)) + Φ(φ − 1)(1 − Φ(φ − 1.5)) with Φ the normal CDF of σ = 0.07.
    The two gait terms are walk-these-ways' ``tracking_contacts_shaped_force`` and
    ``tracking_contacts_shaped_vel`` (``go1_gym/envs/rewards/corl_rewards.py``): penalties, ≤ 0,
    with scale +4: force on a foot that should swing, motion of a foot that should stand. The
    paper's Table 1 prints them as [1−κ]·exp(−|f|²/100) and κ·exp(−|v|²/10) with weight −4,
    which differs from these by a term that depends on the clock alone. walk-these-ways takes
    |f| as the norm of the foot's contact force; here f is the touch sensor's normal force (the
    tangential part is at most μ times it, and the term saturates at a few newtons either way).

    Total (``reward_combination``), with s_k = w_k r_k dt the scaled terms:

    * ``"positive_exp"`` (default, walk-these-ways' ``only_positive_rewards_ji22_style``, the
      paper's base): each s_k joins the positive or the negative group **by the sign of its
      value**, r = (Σ_{s_k>0} s_k) · exp((Σ_{s_k<0} s_k) / 0.02). With the defaults the positive
      group is the two tracking terms alone; the gait terms, the penalties and Active-SE's
      estimation term scale the tracking reward down.
    * ``"sum"``: r = Σ_k w_k r_k dt (pays a robot that does badly to fall early).
    * ``"clip"``: r = max(Σ_k w_k r_k dt, 0) (legged_gym).

    A fall's step then gets ``fall_penalty`` (0 by default) added, outside the combination, as
    legged_gym and walk-these-ways add their termination term after clipping.

    ## Starting State

    The robot spawns at a uniformly random point at least ``spawn_margin`` (3 m) from the
    world's edge, with a uniform yaw, the default pose plus U(±0.05) rad joint noise, 1 cm above
    the tallest point its tile can have, at rest. Every reset draws, from the robot's generator:
    μ for every tile (U(``friction_range``); one U(``friction_range``) for all of the robot's tiles
    with ``friction_source="robot"``; or the tile type's μ with ``friction_source="type"``), an
    added trunk mass U(``added_mass_range``), a motor strength U(``motor_strength_range``) that
    scales Kp, Kd and the torque limits, a gait phase U(0, 1) and a command (U over
    ``command_*_range``, resampled every ``command_resample_s``).
    ``reset(options=...)`` takes ``tile_friction`` (scalar or grid of μ), ``tile_types`` (grid of
    type names), ``spawn_xy``, ``spawn_yaw`` and ``command``.

    ## Episode End

    * Termination (a fall): the trunk's tilt exceeds ``fall_tilt`` (1.0 rad) or the trunk
      touches the ground.
    * Truncation: ``episode_length_s`` (20 s, 1000 steps); the trunk comes within
      ``edge_margin`` (1 m) of the world's edge; or the simulation diverged (MuJoCo found NaN or
      huge values, or a joint speed exceeded 1e3): then ``info["diverged"]`` is True and
      ``info["num_diverged"]`` counts such events.

    ## Info

    ``reward_<term>`` for every term; ``terrain_friction`` / ``terrain_roughness`` (mean over the
    feet in contact, the trunk's tile when none is); ``foot_friction``, ``foot_roughness``,
    ``foot_tile`` (flat tile id, row-major), ``trunk_tile``, ``foot_contact``, ``foot_pos``
    (world), ``base_pos``, ``base_quat`` (wxyz), ``base_yaw``, ``base_lin_vel`` and
    ``base_ang_vel`` (trunk frame), ``displacement`` (planar displacement since the last step in
    the previous step's yaw frame: the odometry target), ``command``, ``added_mass``,
    ``motor_strength``, ``fell``, ``diverged``, ``num_diverged``. ``reset`` returns the same keys.
    ``env.unwrapped.tile_geom_ids`` maps tile ids to geom ids.

    ## Arguments

    Every field of ``asmp_envs.tasks.config.TaskConfig`` is a keyword argument:

    ```python
    import gymnasium as gym
    import asmp_envs
    env = gym.make("Go1Terrain-v0", friction_range=(0.5, 3.0), command=(1.0, 0.0, 0.0))
    ```

    | argument | default | meaning |
    |----------|---------|---------|
    | friction_range | (0.25, 3.0) | μ range per tile (> 0) |
    | friction_source | "uniform" | "uniform" (per tile), "robot" (one μ per robot, episode) or "type" |
    | friction_redraw_s | None | s between redraws of a robot's μ (None: once); (low, high): each ~ U(low, high) |
    | roughness_levels | None / id | bank of roughness amplitudes (m); None is flat |
    | terrain_curriculum | False | legged_gym's: columns banded by roughness, a level per robot (info terrain_level) |
    | curriculum_promote_m | 4.0 | m walked from the start that moves a robot up a level |
    | tile_layout | None | grid of type names: ice 0.25, gravel 1.17, brick 2.08, grass 3.0, pavement 1.6, dirt 0.8 |
    | tile_roughness | None | grid of roughness values (m) |
    | tile_rows, tile_cols, tile_size | 16, 16, 2.0 | world grid |
    | world_seed | 0 | seed of the world's types, roughness and heightfields |
    | action_scale | 0.5 | rad per unit action |
    | substeps | 4 | physics steps of 5 ms per action |
    | gait_frequency | 3.0 | Hz |
    | gait_phase_offsets | (0, 0.5, 0.5, 0) | FR FL RR RL |
    | gait_stance_fraction | 0.5 | |
    | gait_kappa | 0.07 | smoothing σ of κ |
    | reward_scales | table above | weights by term name |
    | reward_combination | "positive_exp" | "positive_exp", "sum", "clip" |
    | negative_reward_sigma | 0.02 | |
    | fall_penalty | 0 | added to the reward of a fall, after the combination (legged_gym's termination term) |
    | tracking_sigma_lin, tracking_sigma_ang | 0.25, 0.25 | |
    | foot_force_sigma, foot_vel_sigma | 100, 10 | |
    | soft_joint_limit | 0.9 | fraction of the joint range |
    | command_vx_range, command_vy_range, command_yaw_range | (-1, 1.5), (-0.6, 0.6), (-1, 1) | |
    | command_resample_s | 10 | s |
    | command | None | fixed (vx, vy, yaw rate) |
    | episode_length_s | 20 | s |
    | fall_tilt | 1.0 | rad |
    | edge_margin, spawn_margin | 1.0, 3.0 | m |
    | added_mass_range | (-0.5, 1.5) | kg on the trunk |
    | motor_strength_range | (0.9, 1.1) | |
    | payload_mass | 0 | kg of a box towed behind the trunk (foot-like material; 0: none) |
    | joint_noise | 0.05 | rad at reset |
    | nthread | 2 | threads of mujoco.batch |

    ``render_mode="rgb_array"`` renders headless (EGL) from the ``"track"`` camera;
    ``render_mode="human"`` opens MuJoCo's interactive viewer (it needs a display) and draws
    every step, as Gymnasium's MuJoCo envs do;
    ``render_camera`` picks ``"track"``, ``"overhead"`` or ``"robot_camera"``.

    ## Version History

    * v0: initial release.
    """

    metadata = {"render_modes": RENDER_MODES, "render_fps": 50}

    def __init__(
        self,
        render_mode: str | None = None,
        render_camera: str = "track",
        render_size: tuple[int, int] = (480, 640),
        **kwargs: Any,
    ) -> None:
        check_render_mode(render_mode)
        self.config = TaskConfig.from_kwargs(**kwargs)
        self.task = Go1TerrainTask(1, self.config)
        self.observation_space = observation_space()
        self.action_space = action_space()
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": int(round(1 / self.task.dt))}
        self._renderer = SceneRenderer(self.task, render_camera, render_size)

    @property
    def tile_geom_ids(self) -> np.ndarray:
        return self.task.scene.tile_geom_ids

    @property
    def model(self) -> mujoco.MjModel:
        return self.task.model

    def set_command(self, command: np.ndarray) -> None:
        """Pin the command (vx, vy, yaw rate); NaN returns to sampled commands."""
        self.task.set_command(0, command)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.task.seed([0], [self.np_random])
        self.task.reset(None, options)
        if self.render_mode == "human":
            self.render()
        return self.task.obs[0].copy(), first_of_batch(self.task.reset_info())

    def step(self, action):
        action = np.asarray(action, dtype=float)
        if action.shape != (12,):
            raise ValueError(f"action must have shape (12,), got {action.shape}")
        obs, reward, terminated, truncated, info = self.task.step(action[None], autoreset=False)
        if self.render_mode == "human":
            self.render()
        return obs[0], float(reward[0]), bool(terminated[0]), bool(truncated[0]), first_of_batch(info)

    def render(self):
        if self.render_mode == "rgb_array":
            return self._renderer.render(0)
        if self.render_mode == "human":
            self._renderer.show(0)
        return None

    def close(self) -> None:
        self._renderer.close()


def first_of_batch(info: dict[str, np.ndarray]) -> dict[str, Any]:
    """The N = 1 view of a batched info dict: numbers as Python scalars, arrays as arrays."""
    out = {}
    for key, value in info.items():
        v = value[0]
        out[key] = v.item() if np.ndim(v) == 0 else v
    return out
