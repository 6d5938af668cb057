"""Zero-action stance height and tilt for several PD gains: why Kp is 35.

    python benchmarks/stance_gains.py

Stands the Go1 in the default pose on flat ground (μ = 1) for 20 s with Kd 0.5 and each Kp,
and writes benchmarks/results/stance_gains.json.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import mujoco
import numpy as np

from asmp_envs.sim import go1
from asmp_envs.sim.scene import build_scene
from asmp_envs.sim.terrain import make_tile_world


def stance(kp: float, seconds: float = 20.0) -> dict:
    scene = build_scene(make_tile_world(rows=1, cols=1, tile_size=10.0, layout=[["dirt"]]))
    m = scene.model
    m.geom_friction[scene.tile_geom_ids, 0] = 1.0
    m.actuator_gainprm[:, 0] = kp
    m.actuator_biasprm[:, 1] = -kp
    d = mujoco.MjData(m)
    d.qpos[2] = go1.NOMINAL_HEIGHT + 0.01
    d.qpos[scene.joint_qpos_adr] = go1.DEFAULT_POSE
    d.ctrl[:] = go1.DEFAULT_POSE
    heights, tilts = [], []
    for _ in range(int(seconds / m.opt.timestep)):
        mujoco.mj_step(m, d)
        heights.append(d.qpos[2])
        tilts.append(np.degrees(np.arccos(np.clip(d.xmat[scene.trunk_body_id][8], -1, 1))))
    settled = slice(len(heights) // 10, None)
    return {
        "kp": kp,
        "kd": go1.KD,
        "height_m": float(np.mean(heights[settled])),
        "kinematic_height_m": go1.NOMINAL_HEIGHT,
        "max_tilt_deg": float(np.max(tilts[settled])),
        "max_knee_torque_Nm": float(np.abs(d.actuator_force[2::3]).max()),
    }


def main(argv: list[str] | None = None) -> None:
    # no options: argparse for --help (which must not run the benchmark and overwrite its result)
    argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter).parse_args(argv)
    rows = [stance(kp) for kp in (20.0, 35.0, 50.0)]
    for r in rows:
        print(
            f"Kp {r['kp']:4.0f}: height {r['height_m']:.3f} m "
            f"(kinematic {r['kinematic_height_m']:.3f}), tilt {r['max_tilt_deg']:.1f} deg"
        )
    out = Path(__file__).parent / "results" / "stance_gains.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"command": "python benchmarks/stance_gains.py", "rows": rows}, indent=2) + "\n")


if __name__ == "__main__":
    main()
