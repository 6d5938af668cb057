"""The clients people already use, as they are: Gymnasium's vector wrappers and autoreset modes,
rl-zoo3's own scripts on a shipped agent, MuJoCo's viewer for render_mode="human"."""

import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode
from gymnasium.wrappers import vector as vw

from tests.conftest import ROOT, subprocess_env

SMALL = {"tile_rows": 6, "tile_cols": 6}
IDS = ["Go1Terrain-v0", "ASMP-Go1-Active-v0"]


def make(env_id: str, n: int = 3, **kwargs):
    return gym.make_vec(env_id, num_envs=n, episode_length_s=0.1, **SMALL, **kwargs)


@pytest.mark.parametrize("env_id", IDS)
def test_make_vec_takes_every_autoreset_mode_and_says_which(env_id):
    assert make(env_id).metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP  # Gymnasium's default
    for mode in AutoresetMode:
        for given in (mode, mode.value):
            assert make(env_id, autoreset_mode=given).metadata["autoreset_mode"] == mode
    with pytest.raises(ValueError, match="autoreset_mode must be one of"):
        make(env_id, autoreset_mode="every-step")


def _run_to_end(env, steps: int = 12):
    """Step zero actions until some robot's episode ends; the step results, ending step first."""
    env.reset(seed=0)
    for _ in range(steps):
        out = env.step(np.zeros(env.action_space.shape))
        if (out[2] | out[3]).any():
            return out
    raise AssertionError("no episode ended")


@pytest.mark.parametrize("env_id", IDS)
def test_next_step_returns_the_last_observation_then_a_fresh_episode(env_id):
    same, nxt = make(env_id, autoreset_mode="SameStep"), make(env_id)
    s_obs, _, s_term, s_trunc, s_info = _run_to_end(same)
    n_obs, n_rew, n_term, n_trunc, n_info = _run_to_end(nxt)
    done = n_term | n_trunc
    np.testing.assert_array_equal(done, s_term | s_trunc)
    np.testing.assert_allclose(n_obs[done], s_info["final_obs"][done], atol=1e-6)  # the last obs, in obs
    assert "final_obs" not in n_info
    obs, rew, term, trunc, info = nxt.step(np.full(nxt.action_space.shape, 0.5))  # the action is ignored
    assert not (term[done] | trunc[done]).any() and np.all(rew[done] == 0.0)
    assert not np.allclose(obs[done], n_obs[done])
    if env_id.startswith("ASMP"):  # the estimator's history restarted with the episode
        hist = nxt.estimation.history[done]
        np.testing.assert_allclose(hist, np.repeat(hist[:, -1:], hist.shape[1], axis=1))


@pytest.mark.parametrize("env_id", IDS)
def test_disabled_refuses_a_step_before_the_ended_robots_are_reset(env_id):
    env = make(env_id, autoreset_mode=AutoresetMode.DISABLED)
    _, _, term, trunc, _ = _run_to_end(env)
    with pytest.raises(RuntimeError, match="reset_mask"):
        env.step(np.zeros(env.action_space.shape))
    env.reset(options={"reset_mask": term | trunc})
    env.step(np.zeros(env.action_space.shape))


def _space_of(env):
    return env.single_observation_space


WRAPPERS = {  # every wrapper of gymnasium.wrappers.vector that applies to a Box observation
    "RecordEpisodeStatistics": lambda e: vw.RecordEpisodeStatistics(e),
    "DictInfoToList": lambda e: vw.DictInfoToList(e),
    "NormalizeObservation": lambda e: vw.NormalizeObservation(e),
    "NormalizeReward": lambda e: vw.NormalizeReward(e),
    "TransformObservation": lambda e: vw.TransformObservation(e, lambda o: 2 * o),
    "VectorizeTransformObservation": lambda e: vw.VectorizeTransformObservation(
        e, gym.wrappers.TransformObservation, func=lambda o: 2 * o, observation_space=_space_of(e)
    ),
    "FlattenObservation": lambda e: vw.FlattenObservation(e),
    "ReshapeObservation": lambda e: vw.ReshapeObservation(e, (1, _space_of(e).shape[0])),
    "DtypeObservation": lambda e: vw.DtypeObservation(e, np.float32),
    "TransformAction": lambda e: vw.TransformAction(e, lambda a: 0.5 * a, action_space=e.action_space),
    "VectorizeTransformAction": lambda e: vw.VectorizeTransformAction(
        e, gym.wrappers.TransformAction, func=lambda a: 0.5 * a, action_space=e.single_action_space
    ),
    "ClipAction": lambda e: vw.ClipAction(e),
    "RescaleAction": lambda e: vw.RescaleAction(e, -0.5, 0.5),
    "TransformReward": lambda e: vw.TransformReward(e, lambda r: 2 * r),
    "VectorizeTransformReward": lambda e: vw.VectorizeTransformReward(
        e, gym.wrappers.TransformReward, func=lambda r: 2 * r
    ),
    "ClipReward": lambda e: vw.ClipReward(e, -1.0, 1.0),
    "NumpyToTorch": lambda e: vw.NumpyToTorch(e),
}
NOT_APPLICABLE = {  # and why
    "FilterObservation": "needs a Dict or Tuple observation",
    "RescaleObservation": "needs a bounded observation space (proprioception is unbounded)",
    "GrayscaleObservation": "needs an image observation",
    "ResizeObservation": "needs an image observation",
    "JaxToNumpy": "needs JAX, not a dependency",
    "JaxToTorch": "needs JAX, not a dependency",
    "ArrayConversion": "the base of NumpyToTorch, tested there",
    "HumanRendering": "needs pygame and a display",
    "RecordVideo": "tested below with rgb_array frames",
}


def test_every_vector_wrapper_is_tested_or_said_why_not():
    assert set(vw.__all__) == set(WRAPPERS) | set(NOT_APPLICABLE)


@pytest.mark.parametrize("env_id", IDS)
@pytest.mark.parametrize("name", sorted(WRAPPERS))
def test_gymnasium_vector_wrapper_runs_on_every_mode(name, env_id):
    for mode in AutoresetMode:
        try:
            env = WRAPPERS[name](make(env_id, autoreset_mode=mode))
        except ValueError as e:  # some of Gymnasium's wrappers take only some modes; the default always
            assert mode != AutoresetMode.NEXT_STEP and "autoreset_mode" in str(e)
            continue
        env.reset(seed=0)
        for _ in range(8):
            action = np.zeros(env.action_space.shape, dtype=np.float32)
            if name == "NumpyToTorch":
                import torch

                action = torch.zeros(env.action_space.shape)
            obs, reward, term, trunc, info = env.step(action)
            if mode == AutoresetMode.DISABLED and bool((term | trunc).any()):
                env.reset(options={"reset_mask": np.asarray(term | trunc)})
        assert np.isfinite(np.asarray(obs)).all() and np.asarray(obs).shape[0] == 3
        env.close()


def test_record_episode_statistics_counts_whole_episodes():
    env = vw.RecordEpisodeStatistics(make("ASMP-Go1-Passive-v0"))
    env.reset(seed=0)
    for _ in range(12):
        _, _, term, trunc, info = env.step(np.zeros(env.action_space.shape))
        if (term | trunc).any():
            break
    assert "episode" in info and np.all(info["episode"]["l"][term | trunc] == 5)  # 0.1 s at 50 Hz


def test_record_video_writes_an_mp4(tmp_path):
    env = make("Go1Friction-v0", n=2, render_mode="rgb_array", autoreset_mode=AutoresetMode.NEXT_STEP)
    env = vw.RecordVideo(env, str(tmp_path), episode_trigger=lambda i: i == 0, video_length=6, disable_logger=True)
    env.reset(seed=0)
    for _ in range(8):
        env.step(np.zeros(env.action_space.shape))
    env.close()
    assert list(tmp_path.glob("*.mp4"))


def test_human_render_says_clearly_when_there_is_no_display(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    if not sys.platform.startswith("linux"):
        pytest.skip("a display is assumed off Linux")
    with pytest.raises(RuntimeError, match="needs a display.*rgb_array"):
        gym.make("Go1Friction-v0", render_mode="human", **SMALL)
    assert "human" in gym.make("Go1Friction-v0", **SMALL).metadata["render_modes"]  # no pygame wrapper


SHIPPED_FOLDER = ROOT / "trained_agents"


@pytest.mark.slow
@pytest.mark.parametrize("script", ["rl_zoo3.enjoy", "zoo.record_video"])
def test_rl_zoo3_scripts_run_a_shipped_agent(script, tmp_path):
    """rl-zoo3's enjoy as it is; its record_video through zoo.record_video, which only registers the
    ids first (record_video has no --gym-packages)."""
    args = ["--algo", "ppo", "--env", "ASMP-Go1-Passive-v0", "-f", str(SHIPPED_FOLDER)]
    if script == "rl_zoo3.enjoy":
        args += ["--gym-packages", "asmp_envs", "--no-render", "-n", "300"]
    else:
        args += ["-n", "20", "-o", str(tmp_path / "videos")]
    proc = subprocess.run([sys.executable, "-m", script, *args], cwd=tmp_path, env=subprocess_env(),
                          capture_output=True, text=True, timeout=600)  # fmt: skip
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    if script == "zoo.record_video":
        assert list((tmp_path / "videos").rglob("*.mp4"))
