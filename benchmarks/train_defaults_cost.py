"""What ``zoo.train``'s evaluation and checkpoint defaults cost, against the same run with both off.

    python benchmarks/train_defaults_cost.py                 # 2.1M env steps per configuration
    python benchmarks/train_defaults_cost.py --steps 300000 --configs defaults off   # quick

Runs ``python -m zoo.train --algo ppo -n STEPS`` (the README's main job, shortened) in fresh
processes, one after the other, in a temporary folder: with the defaults (evaluation every 2M
env steps, a checkpoint every 1M), with evaluation and checkpoints off, and with rl-zoo3's own
defaults (5 episodes every 25k steps, no checkpoints) for comparison. Env steps per second is
the training's own count over the wall-clock of ``learn`` (read from the SB3 log: the
``time/fps`` of the last iteration), so start-up is not counted. Writes
``benchmarks/results/train_defaults_cost.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CONFIGS = {
    "defaults": [],  # zoo.train's: --eval-freq 2000000 --save-freq 1000000
    "off": ["--eval-freq", "-1", "--save-freq", "-1"],
    "rl_zoo3_defaults": ["--eval-freq", "25000", "--save-freq", "-1"],
}


def run(name: str, steps: int, folder: Path) -> dict:
    cmd = [sys.executable, "-m", "zoo.train", "--algo", "ppo", "-n", str(steps), "-f", str(folder / name),
           "--seed", "0", *CONFIGS[name]]  # fmt: skip
    t0 = time.time()
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env={**os.environ, "MUJOCO_GL": "egl"})
    wall = time.time() - t0
    if proc.returncode != 0:
        raise RuntimeError(proc.stdout[-2000:] + proc.stderr[-2000:])
    out = proc.stdout + proc.stderr
    fps = [int(m) for m in re.findall(r"\|\s+fps\s+\|\s+(\d+)", out)]
    total = [int(m) for m in re.findall(r"\|\s+total_timesteps\s+\|\s+(\d+)", out)]
    evals = len(re.findall(r"Eval num_timesteps=", out))
    return {"command": "python " + shlex.join(cmd[1:]).replace(str(folder) + "/", ""), "steps": total[-1],
            "fps": fps[-1], "process_wall_s": wall, "evaluations": evals}  # fmt: skip


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--steps", type=int, default=2_100_000)
    p.add_argument("--configs", nargs="+", choices=list(CONFIGS), default=list(CONFIGS))
    p.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "train_defaults_cost.json")
    args = p.parse_args()
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.configs:
            results[name] = run(name, args.steps, Path(tmp))
            print(name, results[name])
    if "off" in results:
        for r in results.values():
            r["fps_ratio_to_off"] = r["fps"] / results["off"]["fps"]
    report = {"command": "python " + shlex.join(sys.argv), "machine": f"{platform.machine()}, {os.cpu_count()} cores",
              "results": results}  # fmt: skip
    args.out.write_text(json.dumps(report, indent=1) + "\n")
    print(json.dumps(report, indent=1))


if __name__ == "__main__":
    main()
