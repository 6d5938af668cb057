"""Replay a trained agent headless and write an MP4.

    python -m zoo.enjoy logs/ppo/ASMP-Go1-Active-v0_1                 # 10 s at vx = 1 m/s
    python -m zoo.enjoy logs/ppo/ASMP-Go1-Active-v0_1 --command 0.5 0 0.5 --seconds 20 --camera overhead

Writes ``<run>/videos/<env>_<model>.mp4`` (or ``--out``) with the tracking camera following robot 0.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import imageio.v2 as imageio
import numpy as np
from tqdm import tqdm

from asmp_envs.agents import load_agent, predict
from asmp_envs.envs.rendering import CAMERAS, SceneRenderer
from asmp_envs.envs.vector import batched_base


def main(argv: list[str] | None = None) -> Path:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir", type=Path)
    p.add_argument("--model", default="final", help="final, best, or a zip file name in the run folder")
    p.add_argument("--command", type=float, nargs=3, default=[1.0, 0.0, 0.0], metavar=("VX", "VY", "YAW"))
    p.add_argument("--seconds", type=float, default=10.0)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--camera", choices=CAMERAS, default="track")
    p.add_argument("--size", type=int, nargs=2, default=[360, 480], metavar=("H", "W"))
    p.add_argument("--out", type=Path, default=None)
    args = p.parse_args(argv)
    agent = load_agent(args.run_dir, args.model)
    env = agent.make_env(1, args.seed, command=tuple(args.command), episode_length_s=args.seconds + 1)
    base = batched_base(env)
    base.set_options([{"spawn_xy": [-(base.task.world.extent[0] - 3.0), 0.0], "spawn_yaw": 0.0}])
    renderer = SceneRenderer(base.task, args.camera, tuple(args.size))
    out = args.out or args.run_dir / "videos" / f"{agent.env_id}_{agent.model_path.stem}.mp4"
    out.parent.mkdir(parents=True, exist_ok=True)
    fps = int(round(1 / base.task.dt))
    obs = env.reset()
    speeds = []
    with imageio.get_writer(out, fps=fps, codec="libx264", macro_block_size=8) as writer:
        for _ in tqdm(range(int(args.seconds * fps)), desc="enjoy"):
            obs, _, dones, _ = env.step(predict(agent, obs))  # type: ignore[arg-type]  # a Box observation
            writer.append_data(renderer.render(0))  # type: ignore[attr-defined]  # imageio's v2 writer
            speeds.append(base.last_info["base_lin_vel"][0, 0])
            if dones[0]:
                break
    renderer.close()
    env.close()
    print(f"mean forward speed {np.mean(speeds):.2f} m/s over {len(speeds) / fps:.1f} s; wrote {out}")
    return out


if __name__ == "__main__":
    main()
