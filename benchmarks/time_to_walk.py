"""Wall-clock and env steps until Passive-SE walks, trained from scratch with the committed config.

    python benchmarks/time_to_walk.py                    # cap 60 min, check every 1M steps
    python benchmarks/time_to_walk.py --max-minutes 5 --check-every 200000 --out /tmp/ttw.json
    python benchmarks/time_to_walk.py --env ASMP-Go1-Active-v0 --total-steps 10000000   # walk, then on to 10M
    python benchmarks/time_to_walk.py ... --resume logs/time_to_walk/ppo/ASMP-Go1-Passive-v0_1  # go on, same --out

Trains ``ASMP-Go1-Passive-v0`` (or ``--env``) with ``python -m zoo.train``'s defaults (hyperparams/ppo.yml) and,
every ``--check-every`` steps, runs 64 held-out robots (held-out world and seeds, μ in
[0.5, 3.0], command vx = 1.0 m/s, 20 s episodes). "Walks" means a mean forward-speed error
under 0.2 m/s and no fall. Writes benchmarks/results/time_to_walk.json and time_to_walk.png;
the check's own time is excluded from the training wall-clock. A resumed run keeps the checks of
``--out`` up to its checkpoint and counts the wall-clock on from there. Not part of CI.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecNormalize

from asmp_envs.envs.vector import Go1SB3VecEnv
from asmp_envs.estimation.training import find_estimator_env
from asmp_envs.estimation.wrappers import EstimatorVecEnv
from zoo import train
from zoo.evaluate import evaluate_tracking
from zoo.exp_manager import ASMPExperimentManager

ENV_ID = "ASMP-Go1-Passive-v0"
RESULTS = Path(__file__).parent / "results"


class WalkCheck(BaseCallback):
    def __init__(
        self, check_every: int, max_minutes: float, out: Path, num_robots: int = 64, total_steps: int | None = None
    ) -> None:
        super().__init__()
        self.total_steps = total_steps  # None: stop once it walks; else train on to this many steps
        self.check_every, self.max_s, self.out = check_every, 60 * max_minutes, out
        self.num_robots = num_robots
        self.rows: list[dict] = []
        self.passed_at: dict | None = None
        self.eval_s = 0.0
        self.next_check = check_every
        self.stop = False

    def _on_training_start(self) -> None:
        self.t0 = time.time()
        self.next_check = (self.num_timesteps // self.check_every + 1) * self.check_every
        if self.num_timesteps > 0 and self.out.is_file():  # resumed (--resume): keep the checks made up to here
            rows = json.loads(self.out.read_text()).get("checks", [])
            self.rows = [r for r in rows if r["timesteps"] <= self.num_timesteps]
            if self.rows:  # the wall-clock goes on from the checkpoint's check
                self.t0 -= self.rows[-1]["train_wall_s"]
            walked = [r for r in self.rows if r["mean_speed_error"] < 0.2 and r["falls"] == 0]
            self.passed_at = dict(walked[0]) if walked else None

    def _on_step(self) -> bool:
        return not self.stop

    def _on_rollout_end(self) -> None:
        train_s = time.time() - self.t0 - self.eval_s
        if self.num_timesteps >= self.next_check or train_s > self.max_s:
            self.next_check += self.check_every
            t = time.time()
            row = self.check()
            self.eval_s += time.time() - t
            row.update(timesteps=self.num_timesteps, train_wall_s=train_s, total_wall_s=time.time() - self.t0)
            self.rows.append(row)
            print(
                f"[time_to_walk] {self.num_timesteps:,} steps, {train_s / 60:.1f} min: speed error "
                f"{row['mean_speed_error']:.3f} m/s, falls {row['falls']}/{row['num_robots']}"
            )
            walked = row["mean_speed_error"] < 0.2 and row["falls"] == 0
            if walked and self.passed_at is None:
                self.passed_at = dict(row)
                self.stop = self.total_steps is None
            if self.total_steps is not None and self.num_timesteps >= self.total_steps:
                self.stop = True
            if train_s > self.max_s:
                self.stop = True
            self.write()

    def check(self) -> dict:
        train_env = self.training_env
        est_env = find_estimator_env(train_env)
        task_kwargs = {"roughness_levels": est_env.venv.config.roughness_levels}
        env = Go1SB3VecEnv(
            num_envs=self.num_robots, seed=2_000_000, info_keys=(), command=(1.0, 0.0, 0.0),
            friction_range=(0.5, 3.0), world_seed=1000, episode_length_s=20.0, **task_kwargs,
        )  # fmt: skip
        env = EstimatorVecEnv(env, est_env.cfg, est_env.estimator)
        norm = train_env if isinstance(train_env, VecNormalize) else None
        if norm is not None:
            env = VecNormalize(env, training=False, norm_reward=False, clip_obs=norm.clip_obs)
            env.obs_rms = norm.obs_rms
        result = evaluate_tracking(
            lambda o: self.model.predict(o, deterministic=True)[0], env, seconds=20.0, show_progress=False
        )
        env.close()
        row = {k: result[k] for k in ("mean_speed_error", "mean_xy_velocity_error", "falls", "survival", "num_robots")}
        if est_env.recorder is not None:  # the concurrent estimator's held-out R² at its last fit
            row.update({k: v for k, v in est_env.recorder.last_stats.items() if k.startswith("heldout_r2_")})
        return row

    def write(self) -> None:
        self.out.parent.mkdir(parents=True, exist_ok=True)
        result = {
            "command": self.command,
            "env_id": self.env_id,
            "machine": f"{platform.machine()}, 2 cores",
            "criterion": "mean |vx - 1.0| < 0.2 m/s and no falls, 64 held-out robots, 20 s, mu in [0.5, 3.0]",
            "walked": self.passed_at is not None,
            "walked_at": self.passed_at,
            "checks": self.rows,
        }
        self.out.write_text(json.dumps(result, indent=2) + "\n")
        plot(self.rows, self.out.with_suffix(".png"), self.env_id)


def plot(rows: list[dict], path: Path, env_id: str = ENV_ID) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not rows:
        return
    steps = np.array([r["timesteps"] for r in rows]) / 1e6
    minutes = np.array([r["train_wall_s"] for r in rows]) / 60
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    ax[0].plot(steps, [r["mean_speed_error"] for r in rows], "o-")
    ax[0].axhline(0.2, ls="--", c="k")
    ax[0].set(xlabel="env steps (M)", ylabel="mean |vx - 1| (m/s)", title=f"{env_id}, vx = 1 m/s")
    ax[1].plot(minutes, [r["survival"] for r in rows], "o-")
    ax[1].set(xlabel="training wall-clock (min)", ylabel="fraction without a fall", ylim=(0, 1.05))
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--max-minutes", type=float, default=60.0)
    p.add_argument("--check-every", type=int, default=1_000_000)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--log-folder", default="logs/time_to_walk")
    p.add_argument("--out", type=Path, default=RESULTS / "time_to_walk.json")
    p.add_argument("--save-freq", type=int, default=2_000_000)
    p.add_argument("--env", default=ENV_ID)
    p.add_argument(
        "--total-steps",
        type=int,
        default=None,
        help="train on after walking until this many steps (one run, both measures)",
    )
    args, extra = p.parse_known_args()
    check = WalkCheck(args.check_every, args.max_minutes, args.out, total_steps=args.total_steps)
    check.env_id = args.env
    check.command = " ".join(["python", "benchmarks/time_to_walk.py", *sys.argv[1:]])
    ASMPExperimentManager.extra_callbacks = [check]
    train.main(
        ["--algo", "ppo", "--env", args.env, "--seed", str(args.seed), "-n", str(10**9), "-f", args.log_folder,
         "--eval-freq", "-1", "--save-freq", str(args.save_freq), *extra]
    )  # fmt: skip
    check.write()
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
