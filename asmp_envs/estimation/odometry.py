"""Dead reckoning from the estimator's displacement head (the paper's Section 2.2 odometry)."""

from __future__ import annotations

import numpy as np


def integrate_odometry(displacements: np.ndarray, yaws: np.ndarray, start_xy: np.ndarray | None = None) -> np.ndarray:
    """Integrate per-step planar displacements into a 2-D trajectory.

    ``displacements[t]`` is the motion during step t in the yaw frame of the robot *before* the
    step (what ``info['displacement']`` and the estimator's head give); ``yaws[t]`` is that yaw
    (from the IMU). Shapes (T, 2) and (T,), or (T, N, 2) and (T, N) for N robots. Returns the
    positions after each step, (T, 2) or (T, N, 2), starting from ``start_xy`` (default 0).
    """
    d = np.asarray(displacements, dtype=float)
    yaw = np.asarray(yaws, dtype=float)
    if d.shape[:-1] != yaw.shape or d.shape[-1] != 2:
        raise ValueError(f"displacements {d.shape} and yaws {yaw.shape} do not match: need (..., 2) and (...)")
    c, s = np.cos(yaw), np.sin(yaw)
    world = np.stack([c * d[..., 0] - s * d[..., 1], s * d[..., 0] + c * d[..., 1]], axis=-1)
    start = np.zeros(d.shape[1:]) if start_xy is None else np.broadcast_to(start_xy, d.shape[1:])
    return start + np.cumsum(world, axis=0)
