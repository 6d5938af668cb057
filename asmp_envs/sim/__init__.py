"""The MuJoCo side: the Go1 model, the tiled terrain, the scene."""

from __future__ import annotations

from pathlib import Path

import mujoco


def set_mujoco_log_file(path: str | Path) -> None:
    """Where MuJoCo appends its warnings (a diverging simulation, say). Its default is
    ``MUJOCO_LOG.TXT`` in the current folder; the zoo points it into the run folder."""
    cfg = mujoco.MjLogConfig.get()
    cfg.logfile = str(path)
    cfg.set()
