"""ONNX export: onnxruntime gives SB3's deterministic actions and the torch estimator's outputs."""

import json
from pathlib import Path

import numpy as np
import pytest

ort = pytest.importorskip("onnxruntime")

from asmp_envs.agents import load_agent  # noqa: E402
from asmp_envs.estimation.training import find_estimator_env  # noqa: E402
from zoo.export import main as export_main  # noqa: E402

SHIPPED = Path(__file__).resolve().parent.parent / "trained_agents" / "ppo" / "ASMP-Go1-Passive-v0_1"


def _compare(run_dir: Path, out: Path, steps: int = 40) -> None:
    report = export_main([str(run_dir), "--out", str(out), "--check-steps", "5"])
    agent = load_agent(run_dir)
    policy = ort.InferenceSession(str(out / "policy.onnx"), providers=["CPUExecutionProvider"])
    estimator = ort.InferenceSession(str(out / "estimator.onnx"), providers=["CPUExecutionProvider"])
    meta = json.loads((out / "export.json").read_text())
    assert meta == json.loads(json.dumps(report, default=float))
    width = meta["policy"]["input"]["shape"][1]
    env = agent.make_env(6, seed=11, tile_rows=6, tile_cols=6)
    est_env = find_estimator_env(env)
    obs = env.reset()
    for _ in range(steps):
        sb3_actions, _ = agent.model.predict(obs, deterministic=True)
        raw = env.get_original_obs().astype(np.float32)
        assert raw.shape[1] == width
        onnx_actions = policy.run(["action"], {"obs": raw})[0]
        np.testing.assert_allclose(onnx_actions, sb3_actions, atol=1e-5, rtol=0)
        history = est_env.estimation.history.astype(np.float32)
        onnx_est = estimator.run(["estimate"], {"history": history})[0]
        np.testing.assert_allclose(onnx_est, agent.estimator.predict(history), atol=1e-5, rtol=0)
        np.testing.assert_allclose(onnx_est[:, :5], raw[:, -5:], atol=1e-5)  # ê in the obs is the estimate
        obs, _, _, _ = env.step(sb3_actions)
    env.close()


def test_shipped_agent_exports_and_runs_in_onnxruntime(tmp_path):
    _compare(SHIPPED, tmp_path / "onnx")


@pytest.mark.slow
def test_privileged_critic_agent_exports_the_actor_alone(tmp_path):
    from tests.conftest import TINY, run, tiny_hook

    hook = tiny_hook(privileged_critic=True)
    tiny = [a if not a.startswith("vec_env_wrapper") else hook for a in TINY]
    run(["--algo", "ppo", "--env", "ASMP-Go1-Active-v0", "-n", "1024", "-f", "logs", "--eval-freq", "-1", *tiny],
        tmp_path)  # fmt: skip
    run_dir = next((tmp_path / "logs" / "ppo").glob("ASMP-Go1-Active-v0_*"))
    _compare(run_dir, tmp_path / "onnx", steps=10)
    assert json.loads((tmp_path / "onnx" / "export.json").read_text())["policy"]["input"]["shape"] == ["batch", 52]


def test_export_refuses_a_missing_run(tmp_path):
    with pytest.raises(SystemExit):
        export_main([str(tmp_path / "nope")])


def test_export_refuses_policies_it_cannot_write_faithfully():
    from types import SimpleNamespace

    from zoo.export import OnnxPolicy

    recurrent = type("RecurrentActorCriticPolicy", (), {})()
    with pytest.raises(SystemExit, match="feed-forward actor-critic"):
        OnnxPolicy(SimpleNamespace(model=SimpleNamespace(policy=recurrent)))
