"""Why the scene uses elliptic friction cones: foot penetration in a zero-action stance.

    python benchmarks/friction_cones.py

Stands the Go1 for 10 s on one tile of μ = 0.25, 1.0 and 3.0 with pyramidal and with elliptic
cones (PGS, 10 iterations, as the scene), and records the deepest foot penetration, the trunk
height and the physics steps/s of a plain mj_step loop. Writes
benchmarks/results/friction_cones.json.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import mujoco

from asmp_envs.sim import go1
from asmp_envs.sim.scene import build_scene
from asmp_envs.sim.terrain import make_tile_world


def stand(cone: int, mu: float, seconds: float = 10.0) -> dict:
    scene = build_scene(make_tile_world(rows=1, cols=1, tile_size=10.0, layout=[["dirt"]]))
    m = scene.model
    m.opt.cone = cone
    m.geom_friction[scene.tile_geom_ids, 0] = mu
    d = mujoco.MjData(m)
    d.qpos[2] = go1.NOMINAL_HEIGHT
    d.qpos[scene.joint_qpos_adr] = go1.DEFAULT_POSE
    d.ctrl[:] = go1.DEFAULT_POSE
    steps = int(seconds / m.opt.timestep)
    deepest = 0.0
    t0 = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(m, d)
        if d.ncon:
            deepest = min(deepest, min(c.dist for c in d.contact[: d.ncon]))
    rate = steps / (time.perf_counter() - t0)
    return {"mu": mu, "penetration_m": -deepest, "height_m": float(d.qpos[2]), "steps_per_s": rate}


def main(argv: list[str] | None = None) -> None:
    # no options: argparse for --help (which must not run the benchmark and overwrite its result)
    argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter).parse_args(argv)
    rows = {}
    for name, cone in (("pyramidal", mujoco.mjtCone.mjCONE_PYRAMIDAL), ("elliptic", mujoco.mjtCone.mjCONE_ELLIPTIC)):
        rows[name] = [stand(cone, mu) for mu in (0.25, 1.0, 3.0)]
        for r in rows[name]:
            mm = 1000 * r["penetration_m"]
            print(f"{name:9s} mu {r['mu']:4.2f}: penetration {mm:5.1f} mm, height {r['height_m']:.3f} m")
    out = Path(__file__).parent / "results" / "friction_cones.json"
    out.write_text(json.dumps({"command": "python benchmarks/friction_cones.py", "cones": rows}, indent=2) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
