"""Camera models: where a world point lands in an image, and which ground point a pixel sees.

``Camera`` is MuJoCo's pinhole (it looks along its -z axis, image up = its +y, square pixels,
pixel centres at integer coordinates). Vision projects footprints with it; planning maps an
overhead image onto the ground with it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass
class Camera:
    """A pinhole camera: image size, vertical field of view, and its pose in the world."""

    width: int
    height: int
    fovy_deg: float
    pos: np.ndarray  # (3,) world position
    rot: np.ndarray  # (3, 3) columns: the camera's x, y, z axes in world coordinates

    @classmethod
    def from_data(cls, model, data, name: str, height: int, width: int) -> Camera:
        """The calibration of camera ``name`` after ``mj_forward`` (its pose in ``data``)."""
        cam = model.camera(name).id
        return cls(
            width,
            height,
            float(model.cam_fovy[cam]),
            data.cam_xpos[cam].copy(),
            data.cam_xmat[cam].reshape(3, 3).copy(),
        )

    @property
    def focal(self) -> float:
        """Focal length in pixels (square pixels)."""
        return 0.5 * self.height / math.tan(math.radians(self.fovy_deg) / 2)

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """World points (..., 3) -> pixel column u, row v (pixel centres at integers) and depth."""
        p = (np.asarray(points, dtype=float) - self.pos) @ self.rot  # camera frame
        depth = -p[..., 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = (self.width - 1) / 2 + self.focal * p[..., 0] / depth
            v = (self.height - 1) / 2 - self.focal * p[..., 1] / depth
        return u, v, depth

    def ground_points(self) -> np.ndarray:
        """(H, W, 2) world xy where each pixel's ray meets z = 0 (NaN where it does not)."""
        v, u = np.mgrid[0 : self.height, 0 : self.width].astype(float)
        d_cam = np.stack(
            [(u - (self.width - 1) / 2) / self.focal, -(v - (self.height - 1) / 2) / self.focal, -np.ones_like(u)], -1
        )
        d = d_cam @ self.rot.T
        with np.errstate(divide="ignore", invalid="ignore"):
            s = -self.pos[2] / d[..., 2]
        xy = self.pos[:2] + s[..., None] * d[..., :2]
        xy[~(s > 0)] = np.nan
        return xy
