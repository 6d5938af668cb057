"""Walk a planned path: pure pursuit turns it into velocity commands for a trained agent.

Each robot tracks the path's point ``lookahead`` metres ahead of its closest point (searched
forward from its progress so far, so that it never skips a corner), and gets the command
vx = ``speed`` and yaw rate 2·v·sin(α)/lookahead (α: the bearing of that point in the trunk's
heading), clipped to what the policy was trained on. A robot arrives within ``goal_tolerance``
of the path's end. Recorded per robot: time to arrive (NaN if not within ``max_seconds`` or
fallen), deviation from the path (mean and max), fall, trajectory.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from asmp_envs.tasks.locomotion import heading


def densify(xy: np.ndarray, spacing: float = 0.05) -> tuple[np.ndarray, np.ndarray]:
    """The polyline resampled every ``spacing`` m, and the arc length at each point."""
    xy = np.asarray(xy, dtype=float)
    if xy.ndim != 2 or xy.shape[1] != 2 or len(xy) < 2:
        raise ValueError(f"a path needs at least 2 xy points, got shape {xy.shape}")
    seg = np.hypot(*np.diff(xy, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] <= 0:
        raise ValueError("the path has zero length")
    fine = np.linspace(0.0, s[-1], max(int(math.ceil(s[-1] / spacing)) + 1, 2))
    return np.stack([np.interp(fine, s, xy[:, 0]), np.interp(fine, s, xy[:, 1])], 1), fine


@dataclass
class PurePursuit:
    lookahead: float = 0.8  # m
    speed: float = 1.0  # m/s
    max_yaw_rate: float = 1.0  # rad/s (the training commands' range)
    goal_tolerance: float = 0.3  # m
    window: float = 2.0  # m of path searched ahead of the progress for the closest point

    def start(self, path_xy: np.ndarray, n: int) -> None:
        self.pts, self.s = densify(path_xy)
        self.progress = np.zeros(n, dtype=int)
        self.spacing = self.s[1] - self.s[0]

    def commands(self, xy: np.ndarray, yaw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(N, 3) commands and (N,) distance to the path for robots at ``xy`` (N, 2) facing ``yaw``."""
        n = len(xy)
        w = int(self.window / self.spacing) + 1
        idx = np.clip(self.progress[:, None] + np.arange(w)[None, :], 0, len(self.pts) - 1)
        d = np.linalg.norm(self.pts[idx] - xy[:, None, :], axis=-1)
        self.progress = idx[np.arange(n), d.argmin(axis=1)]
        deviation = d.min(axis=1)
        target_s = self.s[self.progress] + self.lookahead
        tx, ty = np.interp(target_s, self.s, self.pts[:, 0]), np.interp(target_s, self.s, self.pts[:, 1])
        alpha = np.arctan2(ty - xy[:, 1], tx - xy[:, 0]) - yaw
        alpha = (alpha + np.pi) % (2 * np.pi) - np.pi
        yaw_rate = np.clip(2 * self.speed * np.sin(alpha) / self.lookahead, -self.max_yaw_rate, self.max_yaw_rate)
        vx = np.where(np.abs(alpha) < np.pi / 2, self.speed, 0.2)  # facing away: turn nearly on the spot
        return np.stack([vx, np.zeros(n), yaw_rate], 1), deviation

    def arrived(self, xy: np.ndarray) -> np.ndarray:
        at_end = self.s[self.progress] >= self.s[-1] - 2 * self.goal_tolerance
        return at_end & (np.linalg.norm(xy - self.pts[-1], axis=1) < self.goal_tolerance)


@dataclass
class Execution:
    times: np.ndarray  # (N,) s to arrive, NaN if it did not
    fell: np.ndarray  # (N,)
    mean_deviation: np.ndarray  # (N,) m
    max_deviation: np.ndarray  # (N,) m
    trajectories: list = field(default_factory=list)  # per robot (T_i, 2)

    def summary(self) -> dict[str, Any]:
        ok = np.isfinite(self.times)
        return {
            "runs": len(self.times),
            "arrived": int(ok.sum()),
            "falls": int(self.fell.sum()),
            "time_mean_s": float(np.mean(self.times[ok])) if ok.any() else None,
            "time_std_s": float(np.std(self.times[ok])) if ok.any() else None,
            "times_s": [None if not np.isfinite(t) else float(t) for t in self.times],
            "mean_deviation_m": float(self.mean_deviation.mean()),
            "max_deviation_m": float(self.max_deviation.max()),
        }


def execute_path(
    agent,
    path_xy: np.ndarray,
    runs: int = 5,
    seed: int = 0,
    max_seconds: float = 90.0,
    follower: PurePursuit | None = None,
    video: Path | None = None,
    overhead: dict | None = None,
    show_progress: bool = True,
    **task_overrides: Any,
) -> Execution:
    """Walk ``runs`` robots (in parallel, seeds ``seed``...) along ``path_xy`` in the agent's env.

    ``task_overrides`` build the world (``tile_layout``, ``payload_mass``, ...). ``video`` writes
    an MP4 of robot 0 from the overhead camera (``overhead``: ``pos`` and ``xyaxes``) with the
    path and the trajectory drawn.
    """
    from asmp_envs.envs.vector import batched_base

    follower = follower or PurePursuit()
    path_xy = np.asarray(path_xy, dtype=float)
    env = agent.make_env(runs, seed, episode_length_s=max_seconds + 1.0, command=(0.0, 0.0, 0.0), **task_overrides)
    base = batched_base(env)
    task = base.task
    d0 = path_xy[min(1, len(path_xy) - 1)] - path_xy[0]
    yaw0 = float(math.atan2(d0[1], d0[0]))
    base.set_options([{"spawn_xy": path_xy[0].tolist(), "spawn_yaw": yaw0}] * runs)
    obs = env.reset()
    follower.start(path_xy, runs)
    steps = int(round(max_seconds / task.dt))
    times = np.full(runs, np.nan)
    fell = np.zeros(runs, dtype=bool)
    active = np.ones(runs, dtype=bool)
    dev_sum, dev_max, count = np.zeros(runs), np.zeros(runs), np.zeros(runs)
    traj: list[list] = [[] for _ in range(runs)]
    frames, camera = [], None
    if video is not None:
        from asmp_envs.envs.rendering import SceneRenderer
        from asmp_envs.sim.scene import OVERHEAD_CAMERA

        renderer = SceneRenderer(task, OVERHEAD_CAMERA, size=(480, 640))
        if overhead:
            renderer.set_camera_pose(OVERHEAD_CAMERA, overhead["pos"], overhead.get("xyaxes"))
        camera = overhead_camera(task, 480, 640)
    for t in tqdm(range(steps), desc="follow path", leave=False, disable=not show_progress):
        xy, yaw = task.qpos[:, 0:2].copy(), heading(task.qpos[:, 3:7])
        cmd, dev = follower.commands(xy, yaw)
        cmd[~active] = 0.0
        base.set_command(np.arange(runs), cmd)
        actions, _ = agent.model.predict(obs, deterministic=True)
        obs, _, dones, _ = env.step(actions)
        info = base.last_info
        pos = info["base_pos"][:, :2]
        for i in np.flatnonzero(active):
            traj[i].append(pos[i].copy())
        dev_sum += np.where(active, dev, 0.0)
        dev_max = np.where(active, np.maximum(dev_max, dev), dev_max)
        count += active
        arrived = active & follower.arrived(pos) & ~info["fell"]
        times[arrived] = (t + 1) * task.dt
        fell |= active & info["fell"]
        active &= ~(arrived | dones)
        if video is not None and t % 5 == 0:
            frames.append(_draw(renderer.render(0), camera, path_xy, np.array(traj[0])))
        if not active.any():
            break
    env.close()
    if video is not None:
        import imageio.v2 as imageio

        renderer.close()
        video.parent.mkdir(parents=True, exist_ok=True)
        imageio.mimwrite(video, list(frames), fps=int(round(1 / (5 * task.dt))), macro_block_size=8)
    return Execution(times, fell, dev_sum / np.maximum(count, 1), dev_max, [np.array(tr) for tr in traj])


def overhead_camera(task, height: int, width: int):
    """The calibration of the scene's overhead camera as the task's model places it now."""
    import mujoco

    from asmp_envs.cameras import Camera
    from asmp_envs.sim.scene import OVERHEAD_CAMERA

    data = mujoco.MjData(task.model)
    mujoco.mj_forward(task.model, data)
    return Camera.from_data(task.model, data, OVERHEAD_CAMERA, height, width)


def draw_polyline(image: np.ndarray, camera, xy: np.ndarray, colour, thickness: int = 2) -> np.ndarray:
    """Draw a world polyline (at ground height) into an image of ``camera``."""
    import cv2

    if len(xy) < 2:
        return image
    u, v, depth = camera.project(np.concatenate([xy, np.zeros((len(xy), 1))], 1))
    ok = depth > 0
    pts = np.stack([u[ok], v[ok]], 1).round().astype(np.int32)
    image = np.ascontiguousarray(image)
    cv2.polylines(image, [pts], False, colour, thickness, cv2.LINE_AA)
    return image


def _draw(frame: np.ndarray, camera, path_xy: np.ndarray, traj: np.ndarray) -> np.ndarray:
    frame = draw_polyline(frame, camera, path_xy, (255, 255, 255), 2)
    return draw_polyline(frame, camera, traj, (255, 60, 0), 2)
