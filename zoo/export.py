"""Export a trained agent to ONNX: the policy with its observation normalisation, and the estimator.

    python -m zoo.export trained_agents/ppo/ASMP-Go1-Passive-v0_1             # -> <run>/onnx/
    python -m zoo.export logs/ppo/ASMP-Go1-Active-v0_1 --out exported/ --model best

Writes, and then checks with onnxruntime against the SB3 policy and the torch estimator on a short
rollout of the agent's own env (the largest differences go into ``export.json``):

* ``policy.onnx``: input ``obs`` (batch, A) float32, the policy's raw (unnormalised) observation
  in the env's order: ``policy_history`` observations of 47 (oldest first), then ê (5) for the
  variants that observe it, A = ``policy_history`` · 47 + 5 (52 for the registered ids). A
  privileged critic's part is not an input: the actor never reads it. Inside: VecNormalize's
  ``clip((obs − mean) / sqrt(var + 1e-8), ±clip_obs)``, the actor MLP, the Gaussian's mean (the
  deterministic action), clipped to the action space like SB3's ``predict``. Output ``action``
  (batch, 12), scaled joint-position offsets (target = default pose + ``action_scale`` · action).
* ``estimator.onnx`` (agents with one): input ``history`` (batch, 30, 47) float32, the last 30
  raw observations, oldest first; output ``estimate`` (batch, 7) in physical units: μ,
  roughness (m), trunk-frame vx, vy, vz (m/s), then the odometry head's planar displacement per
  step (m). The policy's ê is the first 5.
* ``export.json``: the above, the observation layout, the source run and the check's results.

Needs the ``export`` extra (``pip install asmp-gym[export]``: onnx, onnxscript, onnxruntime).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch
from torch import nn

from asmp_envs.agents import Agent, load_agent
from asmp_envs.commands import shown_path
from asmp_envs.estimation.estimator import OUTPUT_NAMES, Estimator
from asmp_envs.extras import require
from asmp_envs.tasks.locomotion import OBS_LAYOUT

EXPORTABLE_POLICIES = ("ActorCriticPolicy", "AsymmetricActorCriticPolicy")
VECNORM_EPSILON = 1e-8  # VecNormalize's default, which the zoo's runs use


class OnnxPolicy(nn.Module):
    """Raw observation -> deterministic action, with the frozen normalisation inside."""

    mean: torch.Tensor
    std: torch.Tensor
    low: torch.Tensor
    high: torch.Tensor

    def __init__(self, agent: Agent) -> None:
        super().__init__()
        policy = agent.model.policy
        if type(policy).__name__ not in EXPORTABLE_POLICIES:
            raise SystemExit(
                f"zoo.export writes feed-forward actor-critic policies ({', '.join(EXPORTABLE_POLICIES)}: PPO, A2C); "
                f"this agent has a {type(policy).__name__}"
            )
        extractor: Any = policy.mlp_extractor  # SB3 types nn.Module attributes loosely
        actor = extractor.policy_net  # an nn.Sequential
        width = actor[0].in_features  # the actor's input (no privileged part)
        if agent.obs_rms is not None:
            mean, var = agent.obs_rms.mean[:width], agent.obs_rms.var[:width]
            clip = float(agent.clip_obs)
        else:
            mean, var, clip = np.zeros(width), np.ones(width) - VECNORM_EPSILON, float("inf")
        self.register_buffer("mean", torch.as_tensor(mean, dtype=torch.float32))
        self.register_buffer("std", torch.as_tensor(np.sqrt(var + VECNORM_EPSILON), dtype=torch.float32))
        self.clip_obs = clip
        self.actor = actor
        self.action_net: Any = policy.action_net
        space = agent.model.action_space
        assert isinstance(space, gym.spaces.Box)
        self.register_buffer("low", torch.as_tensor(space.low, dtype=torch.float32))
        self.register_buffer("high", torch.as_tensor(space.high, dtype=torch.float32))
        self.obs_dim = width

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        x = torch.clamp((obs - self.mean) / self.std, -self.clip_obs, self.clip_obs)
        return torch.clamp(self.action_net(self.actor(x)), self.low, self.high)


class OnnxEstimator(nn.Module):
    """Raw observation history -> estimates in physical units."""

    def __init__(self, estimator: Estimator) -> None:
        super().__init__()
        self.estimator = estimator

    def forward(self, history: torch.Tensor) -> torch.Tensor:
        return self.estimator(history) * self.estimator.target_scale


def _export(module: nn.Module, example: torch.Tensor, path: Path, input_name: str, output_name: str) -> None:
    module.eval()
    batch = torch.export.Dim("batch", min=1)
    torch.onnx.export(
        module, (example,), str(path), input_names=[input_name], output_names=[output_name],
        dynamic_shapes=({0: batch},), external_data=False, dynamo=True,
    )  # fmt: skip


def rollout_inputs(agent: Agent, steps: int = 50, robots: int = 8, seed: int = 0) -> dict[str, np.ndarray]:
    """Raw policy observations, normalised ones, SB3's actions and estimator histories of a rollout."""
    from asmp_envs.estimation.training import find_estimator_env, has_estimator_env

    env = agent.make_env(robots, seed)
    out: dict[str, list] = {"raw": [], "actions": [], "history": [], "estimate": []}
    obs = env.reset()
    for _ in range(steps):
        actions, _ = agent.model.predict(obs, deterministic=True)  # type: ignore[arg-type]  # a Box obs
        out["raw"].append(env.get_original_obs() if hasattr(env, "get_original_obs") else obs)
        out["actions"].append(actions)
        if has_estimator_env(env):
            est_env = find_estimator_env(env)
            out["history"].append(est_env.estimation.history.copy())
            out["estimate"].append(est_env.estimator.predict(est_env.estimation.history))
        obs, _, _, _ = env.step(actions)
    env.close()
    return {k: np.concatenate(v).astype(np.float32) for k, v in out.items() if v}


def export(agent: Agent, out: Path, check_steps: int = 50) -> dict:
    """Write the ONNX files of ``agent`` into ``out``, check them with onnxruntime, return the report."""
    ort = require("onnxruntime", "export", "checking the ONNX export")
    require("onnxscript", "export", "torch's ONNX exporter")
    out.mkdir(parents=True, exist_ok=True)
    policy = OnnxPolicy(agent)
    _export(policy, torch.zeros(2, policy.obs_dim), out / "policy.onnx", "obs", "action")
    report: dict = {
        "source_run": str(agent.model_path.parent),
        "model": shown_path(agent.model_path),
        "env_id": agent.env_id,
        "policy": {
            "file": "policy.onnx",
            "input": {"name": "obs", "shape": ["batch", policy.obs_dim], "dtype": "float32", "normalised": False},
            "output": {"name": "action", "shape": ["batch", 12], "dtype": "float32"},
            "clip_obs": policy.clip_obs,
            "policy_history": agent.estimation.policy_history if agent.estimation else 1,
            "observes_estimate": bool(agent.estimation and agent.estimation.observes_estimate),
        },
        "obs_layout": dict(OBS_LAYOUT),
    }
    if agent.estimator is not None:
        h = agent.estimator.history_length
        _export(OnnxEstimator(agent.estimator), torch.zeros(2, h, 47), out / "estimator.onnx", "history", "estimate")
        report["estimator"] = {
            "file": "estimator.onnx",
            "input": {"name": "history", "shape": ["batch", h, 47], "dtype": "float32", "order": "oldest first"},
            "output": {"name": "estimate", "shape": ["batch", len(OUTPUT_NAMES)], "names": list(OUTPUT_NAMES)},
            "units": "μ, roughness m, velocities m/s (trunk frame), displacement m per step (yaw frame)",
        }
    data = rollout_inputs(agent, steps=check_steps)
    sess = ort.InferenceSession(str(out / "policy.onnx"), providers=["CPUExecutionProvider"])
    onnx_actions = sess.run(None, {"obs": data["raw"][:, : policy.obs_dim]})[0]
    check = {"samples": len(data["raw"]), "max_abs_action_diff": float(np.max(np.abs(onnx_actions - data["actions"])))}
    if agent.estimator is not None:
        sess = ort.InferenceSession(str(out / "estimator.onnx"), providers=["CPUExecutionProvider"])
        onnx_est = sess.run(None, {"history": data["history"]})[0]
        check["max_abs_estimate_diff"] = float(np.max(np.abs(onnx_est - data["estimate"])))
    report["check"] = check
    (out / "export.json").write_text(json.dumps(report, indent=1, default=float) + "\n")
    return report


def main(argv: list[str] | None = None) -> dict:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir", type=Path)
    p.add_argument("--model", default="final", help="final, best, or a zip file name in the run folder")
    p.add_argument("--out", type=Path, default=None, help="default: <run>/onnx")
    p.add_argument("--check-steps", type=int, default=50, help="rollout steps of 8 robots for the onnxruntime check")
    args = p.parse_args(argv)
    if not args.run_dir.is_dir():
        p.error(f"run folder {args.run_dir} does not exist")
    torch.set_num_threads(2)
    agent = load_agent(args.run_dir, args.model)
    report = export(agent, args.out or args.run_dir / "onnx", args.check_steps)
    print(json.dumps(report["check"]))
    return report


if __name__ == "__main__":
    main()
