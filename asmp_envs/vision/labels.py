"""Self-supervised labels as the paper makes them: where the robot walked, what it felt there.

For a frame taken at step t, the robot's own positions 1–5 m along its path before and after t
come from the estimated odometry (the displacement head integrated with the IMU's yaw), made
relative to the pose at t and placed in the camera's view with the true camera pose at t (which
a real robot knows: its camera is bolted on). Each position is painted as a trunk-wide footprint
on the ground (z = 0) and projected with the camera model; quads behind the camera or off the
image are dropped, and pixels where the segmentation render shows the robot are skipped.

Which ê a position gets: ê at step τ summarises the last 0.6 s (the estimator's 30-step
history), so the position passed at step τ gets ê of step τ + 0.3 s, the middle of the window
that contains it (``delay_s``). Positions whose τ + delay falls after a fall or the episode's end
are dropped.

Optionally (``max_yaw_rate``) only positions passed while the robot walked nearly straight are
labelled: the robot's mean yaw rate over the estimator's window ending at τ + delay, from its own
heading estimate (the IMU's yaw), at most ``max_yaw_rate``. Why: an estimator fitted on straight
walks reads turning walks much worse. The shipped agents' concurrent estimators, fitted last at
1 m/s straight, had per-step friction RMSE 0.59 (Active-SE) and 1.35 (Passive-SE) against the tile
under the trunk where the yaw rate was below 0.15 rad/s, and 1.30 and 2.15 above 0.5 rad/s, in their
vision collections of world 0 (``--seed 1``, steps more than 1 s into a tile).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asmp_envs.cameras import camera_from_dict
from asmp_envs.vision.dataset import SEG_ROBOT

TRUNK_WIDTH = 0.3  # m: the Go1 trunk with its hips
ESTIMATOR_HISTORY_S = 0.6  # the shipped agents' estimator window (30 steps at 50 Hz), for data sets that omit it


@dataclass
class FrameLabels:
    rows: np.ndarray  # (K,) pixel rows
    cols: np.ndarray  # (K,) pixel columns
    mu: np.ndarray  # (K,) the label: ê's friction at the position's step + delay
    true_mu: np.ndarray  # (K,) the true μ of the tile under the footprint's centre (for checks only)
    tile: np.ndarray  # (K,) tile id under the footprint's centre
    crossed: np.ndarray  # (K, 5) tile ids under the footprint quad's corners and centre (the tiles it crossed)
    step: np.ndarray  # (K,) the step the position was passed at


def _path_samples(xy: np.ndarray, t: int, direction: int, near: float, far: float, spacing: float, last: int):
    """Arc-length samples of the path from step t forwards (+1) or backwards (-1): xy, step index."""
    idx = np.arange(t, last + 1) if direction > 0 else np.arange(t, -1, -1)
    if len(idx) < 2:
        return np.zeros((0, 2)), np.zeros(0, int)
    pts = xy[idx]
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    targets = np.arange(near, min(far, s[-1]) + 1e-9, spacing)
    if len(targets) == 0:
        return np.zeros((0, 2)), np.zeros(0, int)
    k = np.clip(np.searchsorted(s, targets), 0, len(s) - 1)
    sample = np.stack([np.interp(targets, s, pts[:, 0]), np.interp(targets, s, pts[:, 1])], 1)
    return sample, idx[k]


def frame_labels(
    shard: dict[str, np.ndarray],
    f: int,
    camera_spec: dict,
    world,
    true_pose: bool = False,
    dt: float = 0.02,
    near: float = 1.0,
    far: float = 5.0,
    spacing: float = 0.1,
    width: float = TRUNK_WIDTH,
    delay_s: float = 0.3,
    max_yaw_rate: float | None = None,
    window_s: float = ESTIMATOR_HISTORY_S,
) -> FrameLabels:
    """The label pixels of frame ``f`` of a shard (``world``: the ``TileWorld`` it was recorded in).
    ``max_yaw_rate`` (rad/s): label only positions whose estimate was made while the robot's mean yaw
    rate over the last ``window_s`` (the estimator's history) was at most this; None labels all."""
    import cv2

    t = int(shard["frame_step"][f])
    alive = shard["alive"]
    last = int(np.flatnonzero(alive)[-1]) if alive.any() else -1
    delay = int(round(delay_s / dt))
    straight = None
    if max_yaw_rate is not None:
        if not max_yaw_rate > 0:
            raise ValueError(f"max_yaw_rate must be > 0 rad/s (or None for every position), got {max_yaw_rate}")
        window = max(int(round(window_s / dt)), 1)
        yaw = np.unwrap(shard["est_yaw"])
        rate = np.full(len(yaw), np.inf)  # the first window's steps have no full window: not labelled
        rate[window:] = np.abs(yaw[window:] - yaw[:-window]) / (window * dt)
        straight = rate <= max_yaw_rate
    if true_pose:
        path = shard["true_xy"]
    else:  # the estimated path, relative to step t, placed at the true pose of step t
        e, y = shard["est_xy"] - shard["est_xy"][t], shard["est_yaw"][t]
        c, s = np.cos(-y), np.sin(-y)
        rel = np.stack([c * e[:, 0] - s * e[:, 1], s * e[:, 0] + c * e[:, 1]], 1)
        y0 = shard["true_yaw"][t]
        c, s = np.cos(y0), np.sin(y0)
        path = shard["true_xy"][t] + np.stack([c * rel[:, 0] - s * rel[:, 1], s * rel[:, 0] + c * rel[:, 1]], 1)
    camera = camera_from_dict(camera_spec, shard["cam_pos"][f].astype(float), shard["cam_rot"][f].astype(float))
    h, w = camera_spec["height"], camera_spec["width"]
    index = np.full((h, w), -1, np.int32)  # which footprint quad painted each pixel
    quads: list[tuple[np.ndarray, int, np.ndarray]] = []  # (centre, step, corners)
    for direction in (1, -1):
        pts, steps = _path_samples(path, t, direction, near, far, spacing, last)
        for a, b, step in zip(pts[:-1], pts[1:], steps[:-1], strict=True):
            if step + delay > last or (straight is not None and not straight[step + delay]):
                continue
            d = b - a
            n = np.array([-d[1], d[0]]) / max(np.hypot(*d), 1e-9) * width / 2
            corners = np.array([a + n, b + n, b - n, a - n])
            u, v, depth = camera.project(np.concatenate([corners, np.zeros((4, 1))], 1))
            if (depth <= 0.05).any() or np.ptp(u) > w / 2:  # behind the camera, or across a 360° seam
                continue
            if u.max() < 0 or u.min() >= w or v.max() < 0 or v.min() >= h:
                continue
            poly = np.round(np.stack([u, v], 1)).astype(np.int32)
            cv2.fillPoly(index, [poly], len(quads))
            quads.append(((a + b) / 2, int(step), corners))
    seg = shard["seg"][f]
    rr, cc = np.nonzero((index >= 0) & (seg != SEG_ROBOT))
    q = index[rr, cc]
    if len(quads) == 0:
        e = np.zeros(0)
        return FrameLabels(e.astype(int), e.astype(int), e, e, e.astype(int), np.zeros((0, 5), int), e.astype(int))
    centres = np.array([c for c, _, _ in quads])
    crossed = world.tile_at(np.concatenate([np.array([k for _, _, k in quads]), centres[:, None]], 1))[q]
    steps = np.array([s for _, s, _ in quads])[q]
    tile = world.tile_at(centres[q])
    mu = shard["estimate"][steps + delay, 0]
    return FrameLabels(rr, cc, mu.astype(float), shard["tile_mu"][tile].astype(float), tile, crossed, steps)


def dataset_world(manifest: dict):
    """The ``TileWorld`` a data set was recorded in (from its manifest)."""
    from asmp_envs.sim.terrain import make_tile_world

    w = manifest["world"]
    return make_tile_world(layout=w["layout"], tile_size=w["tile_size"], seed=w["world_seed"])


def overlay(rgb: np.ndarray, labels: FrameLabels, lo: float = 0.25, hi: float = 3.0) -> np.ndarray:
    """The frame with its label pixels coloured by μ (OpenCV's viridis, lo..hi)."""
    import cv2

    out = rgb.copy()
    if len(labels.mu):
        level = np.clip((labels.mu - lo) / (hi - lo), 0, 1)
        colours = cv2.applyColorMap((255 * level).astype(np.uint8)[:, None], cv2.COLORMAP_VIRIDIS)[:, 0, ::-1]
        out[labels.rows, labels.cols] = (0.3 * out[labels.rows, labels.cols] + 0.7 * colours).astype(np.uint8)
    return out
