"""Does the policy walk yet? A training callback that checks it on held-out robots, on a clock.

Every ``check_every`` env steps or ``check_every_minutes`` of training (and when the training
wall-clock passes ``max_minutes``), 64 held-out robots (held-out world and seeds, μ in
[0.5, 3.0], command vx = 1.0 m/s, 20 s episodes) run the current policy. "Walks" means a mean
forward-speed error under 0.2 m/s and no fall. The check's own time is excluded from the
training wall-clock. Used by ``benchmarks/time_to_walk.py`` and ``zoo.benchmark``.
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from asmp_envs.agents import Actor
from asmp_envs.envs.vector import Go1SB3VecEnv, batched_base
from asmp_envs.estimation.training import find_estimator_env, has_estimator_env
from asmp_envs.estimation.wrappers import EstimatorVecEnv
from zoo.evaluate import evaluate_tracking

CRITERION = "mean |vx - 1.0| < 0.2 m/s and no falls, 64 held-out robots, 20 s, mu in [0.5, 3.0]"


def walked(row: dict) -> bool:
    return row["mean_speed_error"] < 0.2 and row["falls"] == 0


class WalkCheck(BaseCallback):
    """Checks at rollout ends; stops the training when it walks (``total_steps`` None), at
    ``total_steps``, or past ``max_minutes`` of training; writes ``out`` (JSON) after each check."""

    def __init__(
        self,
        check_every: int,
        max_minutes: float,
        out: Path,
        num_robots: int = 64,
        total_steps: int | None = None,
        stop_when_walking: bool | None = None,
        env_id: str = "",
        command: str = "",
        check_every_minutes: float | None = None,
        seconds: float = 20.0,
    ) -> None:
        super().__init__()
        self.check_every_s = None if check_every_minutes is None else 60 * check_every_minutes
        self.next_check_s = self.check_every_s
        self.seconds = seconds
        self.total_steps = total_steps
        self.stop_when_walking = total_steps is None if stop_when_walking is None else stop_when_walking
        self.check_every, self.max_s, self.out = check_every, 60 * max_minutes, Path(out)
        self.num_robots = num_robots
        self.env_id, self.command = env_id, command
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
            passed = [r for r in self.rows if walked(r)]
            self.passed_at = dict(passed[0]) if passed else None

    def train_seconds(self) -> float:
        return time.time() - self.t0 - self.eval_s

    def _on_step(self) -> bool:
        if self.train_seconds() > self.max_s:  # off-policy rollouts are one env step: check here too
            self._on_rollout_end()
        return not self.stop

    def _due(self, train_s: float) -> bool:
        by_time = self.next_check_s is not None and train_s >= self.next_check_s
        return self.num_timesteps >= self.next_check or by_time or train_s > self.max_s

    def _on_rollout_end(self) -> None:
        if self.stop:
            return
        train_s = self.train_seconds()
        if not self._due(train_s):
            return
        self.next_check = (self.num_timesteps // self.check_every + 1) * self.check_every
        if self.check_every_s is not None:
            self.next_check_s = (train_s // self.check_every_s + 1) * self.check_every_s
        t = time.time()
        row = self.check()
        self.eval_s += time.time() - t
        row.update(timesteps=self.num_timesteps, train_wall_s=train_s, total_wall_s=time.time() - self.t0)
        self.rows.append(row)
        print(
            f"[walk check] {self.num_timesteps:,} steps, {train_s / 60:.1f} min: speed error "
            f"{row['mean_speed_error']:.3f} m/s, falls {row['falls']}/{row['num_robots']}"
        )
        if walked(row) and self.passed_at is None:
            self.passed_at = dict(row)
            self.stop = self.stop_when_walking
        if self.total_steps is not None and self.num_timesteps >= self.total_steps:
            self.stop = True
        if train_s > self.max_s:
            self.stop = True
        self.write()

    def check(self) -> dict:
        train_env = self.training_env
        base = batched_base(train_env)
        env: VecEnv = Go1SB3VecEnv(
            num_envs=self.num_robots, seed=2_000_000, info_keys=(), command=(1.0, 0.0, 0.0),
            friction_range=(0.5, 3.0), world_seed=1000, episode_length_s=self.seconds,
            roughness_levels=base.config.roughness_levels,
        )  # fmt: skip
        est_env = find_estimator_env(train_env) if has_estimator_env(train_env) else None
        if est_env is not None:
            env = EstimatorVecEnv(batched_base(env), est_env.cfg, est_env.estimator)
        norm = train_env if isinstance(train_env, VecNormalize) else None
        if norm is not None:
            normalised = VecNormalize(env, training=False, norm_reward=False, clip_obs=norm.clip_obs)
            normalised.obs_rms = norm.obs_rms
            env = normalised
        result = evaluate_tracking(Actor(self.model), env, seconds=self.seconds, show_progress=False)
        env.close()
        row = {k: result[k] for k in ("mean_speed_error", "mean_xy_velocity_error", "falls", "survival", "num_robots")}
        if "estimator_metrics" in result:  # the estimate error on the check's robots (Figure 5's curves)
            m = result["estimator_metrics"]
            row.update(check_mse_friction=m["mse_friction"], check_mse_roughness=m["mse_roughness"])
        if est_env is not None and est_env.recorder is not None:  # the estimator's held-out R² at its last fit
            row.update({k: v for k, v in est_env.recorder.last_stats.items() if k.startswith("heldout_r2_")})
        return row

    def write(self) -> None:
        self.out.parent.mkdir(parents=True, exist_ok=True)
        result = {
            "command": self.command,
            "env_id": self.env_id,
            "machine": f"{platform.machine()}, 2 cores",
            "criterion": CRITERION,
            "walked": self.passed_at is not None,
            "walked_at": self.passed_at,
            "checks": self.rows,
        }
        self.out.write_text(json.dumps(result, indent=2) + "\n")


def plot_checks(rows: list[dict], path: Path, title: str) -> None:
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
    ax[0].set(xlabel="env steps (M)", ylabel="mean |vx - 1| (m/s)", title=f"{title}, vx = 1 m/s")
    ax[1].plot(minutes, [r["survival"] for r in rows], "o-")
    ax[1].set(xlabel="training wall-clock (min)", ylabel="fraction without a fall", ylim=(0, 1.05))
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
