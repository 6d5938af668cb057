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


@dataclass
class EquirectCamera:
    """An equirectangular (360°) camera: column = longitude, row = latitude.

    ``rot``'s columns are the camera's forward (x), left (y) and up (z) axes in world
    coordinates; longitude 0 (forward) is the image centre, +180° (left) towards column 0.
    """

    width: int
    height: int
    pos: np.ndarray
    rot: np.ndarray

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        p = (np.asarray(points, dtype=float) - self.pos) @ self.rot
        depth = np.linalg.norm(p, axis=-1)
        lon = np.arctan2(p[..., 1], p[..., 0])
        lat = np.arctan2(p[..., 2], np.hypot(p[..., 0], p[..., 1]))
        u = (0.5 - lon / (2 * np.pi)) * self.width - 0.5
        v = (0.5 - lat / np.pi) * self.height - 0.5
        return u, v, depth

    def directions(self) -> np.ndarray:
        """(H, W, 3) unit view direction of every pixel, in the camera frame (x fwd, y left, z up)."""
        v, u = np.mgrid[0 : self.height, 0 : self.width].astype(float)
        lon = (0.5 - (u + 0.5) / self.width) * 2 * np.pi
        lat = (0.5 - (v + 0.5) / self.height) * np.pi
        return np.stack([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)], -1)


def camera_from_dict(spec: dict, pos: np.ndarray, rot: np.ndarray) -> Camera | EquirectCamera:
    """The camera a data set's manifest describes, at one frame's pose."""
    if spec["model"] == "perspective":
        return Camera(spec["width"], spec["height"], spec["fovy_deg"], pos, rot)
    if spec["model"] == "equirect":
        return EquirectCamera(spec["width"], spec["height"], pos, rot)
    raise ValueError(f"unknown camera model {spec['model']!r}: 'perspective' or 'equirect'")
