"""Headless rendering of one robot of a batch (EGL when there is no display)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import mujoco
import numpy as np

from asmp_envs.sim.go1 import ROBOT_CAMERA
from asmp_envs.sim.scene import OVERHEAD_CAMERA, TRACKING_CAMERA

if TYPE_CHECKING:
    from asmp_envs.tasks.locomotion import Go1TerrainTask

CAMERAS = (TRACKING_CAMERA, OVERHEAD_CAMERA, ROBOT_CAMERA)


class SceneRenderer:
    """Renders simulation ``sim`` of a task's batch from a named camera, created lazily."""

    def __init__(self, task: Go1TerrainTask, camera: str = TRACKING_CAMERA, size=(480, 640)):
        if camera not in CAMERAS:
            raise ValueError(f"camera must be one of {CAMERAS}, got {camera!r}")
        self.task = task
        self.camera = camera
        self.height, self.width = int(size[0]), int(size[1])
        self._renderer: mujoco.Renderer | None = None
        self._data: mujoco.MjData | None = None

    def set_camera_pose(self, name: str, pos, xyaxes=None) -> None:
        """Move a world camera (the overhead one, say) anywhere before rendering."""
        cam = self.task.model.camera(name)
        cam.pos[:] = pos
        if xyaxes is not None:
            x, y = np.asarray(xyaxes[:3], float), np.asarray(xyaxes[3:], float)
            z = np.cross(x, y)
            mat = np.stack([x / np.linalg.norm(x), y / np.linalg.norm(y), z / np.linalg.norm(z)], 1)
            quat = np.zeros(4)
            mujoco.mju_mat2Quat(quat, mat.ravel())
            cam.quat[:] = quat

    def render(self, sim: int = 0, camera: str | None = None) -> np.ndarray:
        model = self.task.model
        if self._renderer is None:
            self._renderer = mujoco.Renderer(model, self.height, self.width)
        self._data = self.task.batch.get_data(sim, self._data)
        mujoco.mj_forward(model, self._data)
        self._renderer.update_scene(self._data, camera=camera or self.camera)
        return self._renderer.render()

    def __getstate__(self) -> dict:
        # an OpenGL context cannot be copied: a copy makes its own on its first render
        return {**self.__dict__, "_renderer": None, "_data": None}

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
