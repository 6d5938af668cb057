"""Rendering one robot of a batch: headless frames (EGL when there is no display), or MuJoCo's
interactive viewer for ``render_mode="human"``, as Gymnasium's MuJoCo envs do."""

from __future__ import annotations

import os
import sys
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from asmp_envs.sim.go1 import ROBOT_CAMERA
from asmp_envs.sim.scene import OVERHEAD_CAMERA, TRACKING_CAMERA

if TYPE_CHECKING:
    from asmp_envs.tasks.locomotion import Go1TerrainTask

CAMERAS = (TRACKING_CAMERA, OVERHEAD_CAMERA, ROBOT_CAMERA)
RENDER_MODES = ["human", "rgb_array"]


def has_display() -> bool:
    """Whether a window can open (an X11 or Wayland display on Linux; always elsewhere)."""
    if not sys.platform.startswith("linux"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def check_render_mode(render_mode: str | None) -> None:
    if render_mode is not None and render_mode not in RENDER_MODES:
        raise ValueError(f"render_mode must be one of {RENDER_MODES} or None, got {render_mode!r}")
    if render_mode == "human" and not has_display():
        raise RuntimeError(
            "render_mode='human' opens MuJoCo's viewer, which needs a display (neither DISPLAY nor "
            "WAYLAND_DISPLAY is set); headless, use render_mode='rgb_array'"
        )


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
        self._viewer: Any = None  # mujoco.viewer's passive handle, opened by show()
        self._view_data: mujoco.MjData | None = None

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

    def show(self, sim: int = 0) -> None:
        """Draw simulation ``sim`` in MuJoCo's interactive viewer (opened at the first call)."""
        model = self.task.model
        self._view_data = self.task.batch.get_data(sim, self._view_data)
        mujoco.mj_forward(model, self._view_data)
        if self._viewer is None:
            check_render_mode("human")
            from mujoco import viewer

            self._viewer = viewer.launch_passive(model, self._view_data)
        self._viewer.sync()

    def __getstate__(self) -> dict:
        # an OpenGL context or a window cannot be copied: a copy makes its own when it renders
        return {**self.__dict__, "_renderer": None, "_data": None, "_viewer": None, "_view_data": None}

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None
