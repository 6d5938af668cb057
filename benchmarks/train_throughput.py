"""End-to-end SB3 PPO env steps/s on ASMP-Go1-Active-v0: batched env vs 64 single envs.

    python benchmarks/train_throughput.py            # 1024 robots batched, 64 in DummyVecEnv
    python benchmarks/train_throughput.py --quick

Both paths train PPO with the committed hyperparameters (zoo/hyperparams/ppo.yml: 21 steps per
rollout, 5 epochs, 4 minibatches, 128-128 ELU) on the same task and estimator wrapper, with
VecNormalize and the estimator's training callback, in this process one after the other. The
DummyVecEnv path runs the single-env ``gym.make`` id (each robot its own N = 1 batch) under
SB3's wrappers, so its estimator runs per robot. Writes benchmarks/results/train_throughput.json.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import gymnasium as gym
import torch
import yaml
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import DummyVecEnv, VecMonitor, VecNormalize
from torch import nn

import asmp_envs  # noqa: F401
from asmp_envs.envs.vector import Go1SB3VecEnv
from asmp_envs.estimation.concurrent import EstimationConfig
from asmp_envs.estimation.estimator import Estimator
from asmp_envs.estimation.training import EstimatorCallback
from asmp_envs.estimation.wrappers import EstimatorVecEnv, split_kwargs

ENV_ID = "ASMP-Go1-Active-v0"
ROOT = Path(__file__).resolve().parent.parent


def ppo_kwargs(num_envs: int) -> dict:
    hp = yaml.safe_load((ROOT / "zoo" / "hyperparams" / "ppo.yml").read_text())["default"]
    n_steps = hp["n_steps"]
    return dict(
        n_steps=n_steps,
        batch_size=max(n_steps * num_envs // 4, 1),  # 4 minibatches, as in the YAML
        n_epochs=hp["n_epochs"],
        gamma=hp["gamma"],
        gae_lambda=hp["gae_lambda"],
        clip_range=hp["clip_range"],
        ent_coef=hp["ent_coef"],
        vf_coef=hp["vf_coef"],
        learning_rate=1e-3,
        max_grad_norm=hp["max_grad_norm"],
        policy_kwargs=dict(net_arch=dict(pi=[128, 128], vf=[128, 128]), activation_fn=nn.ELU, log_std_init=-0.69),
        verbose=0,
        seed=0,
    )


class Timer(BaseCallback):
    def __init__(self, warmup_steps: int) -> None:
        super().__init__()
        self.warmup_steps = warmup_steps
        self.t0 = None
        self.s0 = 0

    def _on_step(self) -> bool:
        if self.t0 is None and self.num_timesteps >= self.warmup_steps:
            self.t0, self.s0 = time.perf_counter(), self.num_timesteps
        return True

    def rate(self) -> float:
        return (self.num_timesteps - self.s0) / (time.perf_counter() - self.t0)


def estimator_kwargs() -> dict:
    """The EstimatorCallback settings of zoo/hyperparams/ppo.yml."""
    hp = yaml.safe_load((ROOT / "zoo" / "hyperparams" / "ppo.yml").read_text())["asmp"]
    (entry,) = hp["callback"]
    return dict(entry["asmp_envs.estimation.training.EstimatorCallback"])


# The estimator training before the replay (one epoch of 4096-batches over each rollout's
# ~18.8k training pairs: 5 Adam steps), run in the same process as the baseline.
ONE_EPOCH = {"updates_per_rollout": 5, "batch_size": 4096, "replay_rollouts": 1, "heldout_every": 8}


def run(env, steps: int, warmup: int, estimator: dict | None) -> float:
    model = PPO("MlpPolicy", env, **ppo_kwargs(env.num_envs))
    timer = Timer(warmup)
    callbacks = [timer] + ([EstimatorCallback(**estimator)] if estimator is not None else [])
    model.learn(steps + warmup, callback=callbacks)
    env.close()
    return timer.rate()


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--num-envs", type=int, default=1024)
    p.add_argument("--num-single", type=int, default=64)
    p.add_argument("--iterations", type=int, default=10, help="PPO iterations timed on the batched env")
    p.add_argument("--quick", action="store_true")
    p.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "train_throughput.json")
    args = p.parse_args()
    if args.quick:
        args.num_envs, args.num_single, args.iterations = 128, 8, 3
    torch.set_num_threads(2)
    spec = gym.spec(ENV_ID)
    est_kwargs, task_kwargs = split_kwargs(dict(spec.kwargs))
    cfg = EstimationConfig.from_kwargs(est_kwargs)
    n_steps = ppo_kwargs(1)["n_steps"]

    def batched_env():
        est = Estimator(cfg.history_length)
        return VecNormalize(VecMonitor(EstimatorVecEnv(Go1SB3VecEnv(args.num_envs, seed=0, **task_kwargs), cfg, est)))

    per_iter = n_steps * args.num_envs
    b = run(batched_env(), args.iterations * per_iter, per_iter, estimator=estimator_kwargs())
    b_epoch = run(batched_env(), args.iterations * per_iter, per_iter, estimator=ONE_EPOCH)

    dummy = VecNormalize(VecMonitor(DummyVecEnv([lambda: gym.make(ENV_ID) for _ in range(args.num_single)])))
    per_iter_d = n_steps * args.num_single
    budget = max(int(args.iterations * per_iter / 16), 4 * per_iter_d)  # same order of wall-clock
    d = run(dummy, budget, per_iter_d, estimator=None)
    result = {
        "command": "python benchmarks/train_throughput.py" + (" --quick" if args.quick else ""),
        "machine": f"{platform.machine()}, 2 cores, torch threads 2",
        "date": time.strftime("%Y-%m-%d"),
        "env_id": ENV_ID,
        "batched": {
            "num_envs": args.num_envs,
            "env_steps_per_s": b,
            "estimator_trained": True,
            "estimator": estimator_kwargs(),
        },
        "batched_one_epoch_estimator": {
            "env_steps_per_s": b_epoch,
            "estimator": ONE_EPOCH,
            "note": "the estimator training of before the replay, same process",
        },
        "replay_vs_one_epoch": b / b_epoch,
        "dummy_vec_env": {
            "num_envs": args.num_single,
            "env_steps_per_s": d,
            "estimator_trained": False,
            "note": "each single env runs its own estimator inference; its training is left out (a lower bound)",
        },
        "speedup": b / d,
        "target_env_steps_per_s": 12000,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(
        f"batched {b:,.0f} env steps/s (one-epoch estimator {b_epoch:,.0f}), "
        f"DummyVecEnv {d:,.0f} env steps/s: {b / d:.1f}x; wrote {args.out}"
    )


if __name__ == "__main__":
    main()
