"""ASMP-Gym: a batched MuJoCo Go1 on tiled friction/roughness terrain, as Gymnasium envs.

Importing this package registers the env ids (``Go1Friction-v0``, ``Go1Roughness-v0``,
``Go1Terrain-v0``) and selects headless EGL rendering when there is no display.
"""

import os

if not os.environ.get("DISPLAY") and "MUJOCO_GL" not in os.environ:
    os.environ["MUJOCO_GL"] = "egl"

from asmp_envs.registration import register_envs  # noqa: E402

__version__ = "0.1.0"

register_envs()
