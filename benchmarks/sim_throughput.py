"""Physics and env steps/s: the batched env vs the same task as single envs in DummyVecEnv.

    python benchmarks/sim_throughput.py            # N = 1024 batched, 64 single envs
    python benchmarks/sim_throughput.py --quick    # a smoke run

Both paths run the same task code (the single env is its N = 1 view) with uniform random
actions, in this process, one after the other; the ratio is what the batch buys. Writes
benchmarks/results/sim_throughput.json.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
from stable_baselines3.common.vec_env import DummyVecEnv

import asmp_envs  # noqa: F401
from asmp_envs.envs import Go1SB3VecEnv

RESULTS = Path(__file__).parent / "results"


def time_steps(env, n_envs: int, seconds: float, rng: np.random.Generator) -> dict:
    """Step an SB3 VecEnv with uniform random actions for ``seconds``; close it."""

    def step(a):
        env.step_async(a)
        env.step_wait()

    env.reset()
    actions = rng.uniform(-1, 1, (n_envs, 12)).astype(np.float32)
    for _ in range(5):  # warm up
        step(actions)
    steps, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        step(rng.uniform(-1, 1, (n_envs, 12)).astype(np.float32))
        steps += 1
    dt = time.perf_counter() - t0
    env.close()
    env_steps = steps * n_envs / dt
    return {"env_steps_per_s": env_steps, "physics_steps_per_s": 4 * env_steps, "seconds": dt}


def raw_physics(num_envs: int, seconds: float, feet_only: bool) -> float:
    """Physics steps/s of bare ``Batch.step`` on the flat world, robots trotting in place."""
    import mujoco.batch

    from asmp_envs.sim import go1
    from asmp_envs.sim.scene import build_scene
    from asmp_envs.sim.terrain import make_tile_world

    scene = build_scene(make_tile_world())
    m = scene.model
    if feet_only:
        for g in range(m.ngeom):
            if m.geom_contype[g] and g not in scene.foot_geom_ids:
                m.geom_contype[g] = 0
    batch = mujoco.batch.Batch(m, nsim=num_envs, nthread=2)
    qpos, ctrl = batch.bind("qpos"), batch.bind("ctrl")
    batch.reset(stage=0)
    rng = np.random.default_rng(0)
    qpos[:, 0:2] = rng.uniform(-12, 12, (num_envs, 2))
    qpos[:, 2] = go1.NOMINAL_HEIGHT + 0.01
    qpos[:, scene.joint_qpos_adr] = go1.DEFAULT_POSE
    batch.forward()
    steps, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        ctrl[:] = go1.DEFAULT_POSE + 0.3 * np.sin(steps / 5 + np.arange(12))
        batch.step(nstep=4)
        steps += 4
    return steps * num_envs / (time.perf_counter() - t0)


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--num-envs", type=int, default=1024)
    p.add_argument("--num-single", type=int, default=64)
    p.add_argument("--seconds", type=float, default=20.0)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--out", type=Path, default=RESULTS / "sim_throughput.json")
    args = p.parse_args()
    if args.quick:
        args.num_envs, args.num_single, args.seconds = 128, 8, 2.0
    rng = np.random.default_rng(0)
    result = {
        "command": "python benchmarks/sim_throughput.py" + (" --quick" if args.quick else ""),
        "machine": f"{platform.machine()}, {platform.processor() or 'cpu'}, nthread=2",
        "date": time.strftime("%Y-%m-%d"),
        "envs": {},
    }
    for env_id in ("Go1Friction-v0", "Go1Terrain-v0"):
        kwargs = asmp_envs.registration.BASE_TASKS[env_id]
        batched = Go1SB3VecEnv(num_envs=args.num_envs, seed=0, **kwargs)
        b = time_steps(batched, args.num_envs, args.seconds, rng)
        dummy = DummyVecEnv([lambda env_id=env_id: gym.make(env_id) for _ in range(args.num_single)])
        dummy.seed(0)
        d = time_steps(dummy, args.num_single, args.seconds, rng)
        result["envs"][env_id] = {
            "batched": {"num_envs": args.num_envs, **b},
            "dummy_vec_env": {"num_envs": args.num_single, **d},
            "speedup_env_steps": b["env_steps_per_s"] / d["env_steps_per_s"],
        }
        print(
            f"{env_id}: batched {b['env_steps_per_s']:,.0f} env steps/s "
            f"({b['physics_steps_per_s']:,.0f} physics steps/s), DummyVecEnv "
            f"{d['env_steps_per_s']:,.0f} env steps/s: {result['envs'][env_id]['speedup_env_steps']:.1f}x"
        )
    full = raw_physics(args.num_envs, args.seconds / 2, feet_only=False)
    feet = raw_physics(args.num_envs, args.seconds / 2, feet_only=True)
    result["raw_physics_flat"] = {
        "feet_hips_thighs_trunk_contacts": full,
        "feet_only_contacts": feet,
        "cost_of_collision_set": 1 - full / feet,
    }
    print(f"bare Batch.step, flat: {full:,.0f} physics steps/s with our collision set, {feet:,.0f} feet-only")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
