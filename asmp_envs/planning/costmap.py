"""Cost maps: per-pixel friction of an overhead image -> seconds per metre on a ground grid.

A cell's cost for a task is the *expected* cost over the predicted μ distribution,
Σ_k p_k · c(μ_k) over the 20 bins (not the cost of the expected μ: c is not linear). The camera
calibration (MuJoCo pinhole: looks along its -z, image up = its +y) maps each ground cell
(z = 0) into the image; cells the camera does not see are impassable (``inf``). A true μ image
can stand in for a prediction (``from_mu_image``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from asmp_envs.cameras import Camera
from asmp_envs.planning.astar import astar, check_cost_grid
from asmp_envs.planning.costs import CostFunction
from asmp_envs.vision.bins import FRICTION_BIN_CENTERS


@dataclass
class GroundGrid:
    """A grid on the ground: cell (row, col) centre at origin + (col, row) * resolution; rows along +y."""

    origin: tuple[float, float]  # world xy of cell (0, 0)'s centre
    resolution: float  # m per cell
    shape: tuple[int, int]  # (rows, cols)

    @classmethod
    def covering(cls, x_range: tuple[float, float], y_range: tuple[float, float], resolution: float) -> GroundGrid:
        cols = int(round((x_range[1] - x_range[0]) / resolution))
        rows = int(round((y_range[1] - y_range[0]) / resolution))
        return cls((x_range[0] + resolution / 2, y_range[0] + resolution / 2), resolution, (rows, cols))

    def centers(self) -> np.ndarray:
        """(rows, cols, 2) world xy of every cell centre."""
        r, c = np.mgrid[0 : self.shape[0], 0 : self.shape[1]].astype(float)
        return np.stack([self.origin[0] + c * self.resolution, self.origin[1] + r * self.resolution], -1)

    def cell_of(self, xy) -> tuple[int, int]:
        x, y = (float(a) for a in xy)
        return int(round((y - self.origin[1]) / self.resolution)), int(round((x - self.origin[0]) / self.resolution))

    def xy_of(self, cells: np.ndarray) -> np.ndarray:
        cells = np.asarray(cells, dtype=float)
        return np.stack(
            [self.origin[0] + cells[..., 1] * self.resolution, self.origin[1] + cells[..., 0] * self.resolution], -1
        )


def image_to_grid(image: np.ndarray, camera: Camera, grid: GroundGrid) -> np.ndarray:
    """Sample a per-pixel map (H, W) or (H, W, C) at every ground cell (bilinear); NaN off the image."""
    import cv2

    image = np.asarray(image, dtype=np.float32)
    if image.shape[:2] != (camera.height, camera.width):
        raise ValueError(f"the map is {image.shape[:2]}, the camera's image is {(camera.height, camera.width)}")
    xy = grid.centers()
    u, v, depth = camera.project(np.concatenate([xy, np.zeros((*xy.shape[:2], 1))], -1))
    inside = (depth > 0) & (u >= -0.5) & (u <= camera.width - 0.5) & (v >= -0.5) & (v <= camera.height - 0.5)
    map_u = np.where(inside, u, -10).astype(np.float32)
    map_v = np.where(inside, v, -10).astype(np.float32)
    channels = image[..., None] if image.ndim == 2 else image
    out = np.stack(
        [
            cv2.remap(channels[..., k], map_u, map_v, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
            for k in range(channels.shape[-1])
        ],
        -1,
    ).astype(float)
    out[~inside] = np.nan
    return out[..., 0] if image.ndim == 2 else out


@dataclass
class CostMap:
    """Seconds per metre of each ground cell for one task (``inf``: impassable or unseen)."""

    cost: np.ndarray  # (rows, cols)
    grid: GroundGrid
    task: str = ""

    def __post_init__(self) -> None:
        self.cost = np.asarray(self.cost, dtype=float)
        if self.cost.shape != tuple(self.grid.shape):
            raise ValueError(f"cost grid {self.cost.shape} does not match the ground grid {self.grid.shape}")

    @classmethod
    def from_distribution(cls, probs: np.ndarray, camera: Camera, grid: GroundGrid, cost_fn: CostFunction) -> CostMap:
        """From per-pixel probabilities over ``FRICTION_BIN_CENTERS`` (H, W, 20): expected cost per cell."""
        probs = np.asarray(probs, dtype=float)
        if probs.ndim != 3 or probs.shape[-1] != len(FRICTION_BIN_CENTERS):
            raise ValueError(f"probabilities must be (H, W, {len(FRICTION_BIN_CENTERS)}), got {probs.shape}")
        if not np.isfinite(probs).all() or (probs < 0).any():
            raise ValueError("probabilities must be finite and >= 0")
        per_pixel = probs @ cost_fn.seconds_per_metre(FRICTION_BIN_CENTERS) / np.maximum(probs.sum(-1), 1e-12)
        return cls._from_pixels(per_pixel, camera, grid, cost_fn.task)

    @classmethod
    def from_mu_image(cls, mu: np.ndarray, camera: Camera, grid: GroundGrid, cost_fn: CostFunction) -> CostMap:
        """From a per-pixel μ image (the true μ, say): cost c(μ) per pixel, sampled per cell."""
        mu = np.asarray(mu, dtype=float)
        return cls._from_pixels(cost_fn.seconds_per_metre(mu), camera, grid, cost_fn.task)

    @classmethod
    def _from_pixels(cls, per_pixel: np.ndarray, camera: Camera, grid: GroundGrid, task: str) -> CostMap:
        cost = image_to_grid(per_pixel, camera, grid)
        cost[np.isnan(cost)] = np.inf  # not seen: not planned through
        return cls(cost, grid, task)

    def plan(self, start_xy, goal_xy) -> PlannedPath:
        """The A* path between two world points (their cells)."""
        cost = check_cost_grid(self.cost)
        start, goal = self.grid.cell_of(start_xy), self.grid.cell_of(goal_xy)
        for name, cell, xy in (("start", start, start_xy), ("goal", goal, goal_xy)):
            rows, cols = cost.shape
            if not (0 <= cell[0] < rows and 0 <= cell[1] < cols):
                raise ValueError(f"{name} {tuple(xy)} is off the cost map (cell {cell}, grid {rows}x{cols})")
        path = astar(cost, start, goal, self.grid.resolution)
        xy = self.grid.xy_of(path.cells)
        smooth = self.smooth(xy, path.cells)
        return PlannedPath(
            xy,
            path.cost,
            path.length_cells * self.grid.resolution,
            path.cells,
            smooth,
            self.segment_cost(smooth),
            self.task,
        )

    def segment_cost(self, xy: np.ndarray) -> float:
        """Predicted time (s) along a polyline, sampled every half cell (inf if it crosses an impassable cell)."""
        xy = np.asarray(xy, dtype=float)
        total = 0.0
        for a, b in zip(xy[:-1], xy[1:], strict=True):
            length = float(np.hypot(*(b - a)))
            k = max(int(math.ceil(2 * length / self.grid.resolution)), 1)
            pts = a + (b - a) * ((np.arange(k) + 0.5) / k)[:, None]
            r = np.round((pts[:, 1] - self.grid.origin[1]) / self.grid.resolution).astype(int)
            c = np.round((pts[:, 0] - self.grid.origin[0]) / self.grid.resolution).astype(int)
            rows, cols = self.cost.shape
            if (r < 0).any() or (r >= rows).any() or (c < 0).any() or (c >= cols).any():
                return math.inf
            total += float(self.cost[r, c].sum()) * length / k
        return total

    def smooth(self, xy: np.ndarray, cells: np.ndarray) -> np.ndarray:
        """String pulling for the follower: drop waypoints while the straight line costs no more than
        the grid path it replaces. An 8-connected optimum is one of many equal staircases (a path
        along one edge then diagonal costs what the straight line's staircase costs); the robot walks
        any angle, so it gets the straight line wherever that is no dearer."""
        c = self.cost[cells[:, 0], cells[:, 1]]
        step = np.hypot(*np.diff(cells, axis=0).T) * self.grid.resolution
        along = np.concatenate([[0.0], np.cumsum(step * 0.5 * (c[:-1] + c[1:]))])
        keep, anchor, last_ok = [0], 0, 1
        for j in range(2, len(xy)):
            if self.segment_cost(xy[[anchor, j]]) <= (along[j] - along[anchor]) * (1 + 1e-9):
                last_ok = j
            else:
                keep.append(last_ok)
                anchor, last_ok = last_ok, j
        keep.append(len(xy) - 1)
        return xy[sorted(set(keep))]


@dataclass
class PlannedPath:
    xy: np.ndarray  # (K, 2) world coordinates of the A* cells' centres
    cost_s: float  # A*'s optimal time on the grid
    length_m: float
    cells: np.ndarray
    smooth_xy: np.ndarray  # (L, 2) waypoints after string pulling: what the robot walks
    smooth_cost_s: float  # the map's predicted time along them
    task: str = ""


def polyline_cost(cost_map: CostMap, xy: np.ndarray) -> tuple[float, float]:
    """Predicted time (s) and length (m) of any polyline on a cost map."""
    xy = np.asarray(xy, dtype=float)
    return cost_map.segment_cost(xy), float(np.hypot(*np.diff(xy, axis=0).T).sum())
