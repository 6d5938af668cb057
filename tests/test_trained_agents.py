"""The agents we ship (``trained_agents/agents.json``): each one loads, with its estimator
checkpoint, into a plain ``gym.make`` env of its id and walks there."""

from __future__ import annotations

import json
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from asmp_envs.agents import load_agent
from asmp_envs.envs.vector import batched_base

AGENTS = Path(__file__).resolve().parent.parent / "trained_agents"
SHIPPED = json.loads((AGENTS / "agents.json").read_text())
IDS = (
    "ASMP-Go1-NoSE-v0",
    "ASMP-Go1-Passive-v0",
    "ASMP-Go1-Active-v0",
    "ASMP-Go1-ActiveRoughness-v0",
    "ASMP-Go1-ActiveJoint-v0",
)


def test_every_variant_is_shipped_with_what_loading_needs():
    folders = {entry["folder"] for entry in SHIPPED.values()}
    assert folders == {f"ppo/{env_id}_1" for env_id in IDS}
    readme = (AGENTS / "README.md").read_text()
    for entry in SHIPPED.values():
        folder = AGENTS / entry["folder"]
        env_id = folder.name.rsplit("_", 1)[0]
        for name in (f"{env_id}.zip", "estimator.pt", f"{env_id}/vecnormalize.pkl", f"{env_id}/config.yml",
                     "evaluation/evaluation.json"):  # fmt: skip
            assert (folder / name).is_file(), f"{folder / name} is missing"
        assert list((folder / "videos").glob("*.mp4")) and list((folder / "evaluation").glob("*.png"))
        assert f"`{entry['folder']}`" in readme and entry["command"] in readme
        assert entry["seed"] in entry["seeds"]


@pytest.mark.parametrize("variant", sorted(SHIPPED))
def test_shipped_agent_walks_in_gym_make_with_its_estimator_checkpoint(variant):
    folder = AGENTS / SHIPPED[variant]["folder"]
    agent = load_agent(folder)
    # The id's own env with the run's task settings and the shipped estimator, on flat ground at μ = 1.
    kwargs = agent.world_kwargs(roughness_levels=None, friction_range=(1.0, 1.0), command=(1.0, 0.0, 0.0))
    env = gym.make(agent.env_id, estimator_path=str(folder / "estimator.pt"), **kwargs)
    loaded = env.get_wrapper_attr("estimator").state_dict()
    for name, value in agent.estimator.state_dict().items():
        np.testing.assert_array_equal(loaded[name].numpy(), value.numpy())
    venv = VecNormalize(DummyVecEnv([lambda: env]), training=False, norm_reward=False, clip_obs=agent.clip_obs)
    venv.obs_rms = agent.policy_obs_rms()
    venv.seed(3)
    obs = venv.reset()
    speeds, estimates = [], []
    for _ in range(150):  # 3 s at 50 Hz
        actions, _ = agent.model.predict(obs, deterministic=True)
        obs, _, dones, infos = venv.step(actions)
        assert not dones[0], f"{agent.env_id}: the episode ended after {len(speeds)} steps"
        speeds.append(infos[0]["base_lin_vel"][0])
        estimates.append(infos[0]["estimate"][0])
    assert abs(np.mean(speeds[-50:]) - 1.0) < 0.3, f"{agent.env_id} walks at {np.mean(speeds[-50:]):.2f} m/s"
    assert np.isfinite(estimates).all() and 0.0 < np.mean(estimates[-50:]) < 4.0


def test_an_agent_trained_with_a_schedule_is_evaluated_in_the_world_asked_for():
    # An agent trained with μ redrawn within its episodes and the terrain curriculum: its env for an
    # evaluation (type tiles: a redraw would be refused there) has neither, unless asked explicitly.
    agent = load_agent(AGENTS / SHIPPED["active"]["folder"])
    agent.task_kwargs = {**agent.task_kwargs, "friction_source": "robot", "friction_redraw_s": 0.1,
                         "terrain_curriculum": True}  # fmt: skip
    assert agent.world_kwargs()["friction_source"] == "robot" and "terrain_curriculum" not in agent.world_kwargs()
    assert agent.world_kwargs(terrain_curriculum=True)["terrain_curriculum"]  # asked for explicitly
    for overrides in ({"friction_source": "type"}, {}):
        config = batched_base(agent.make_env(2, 0, tile_rows=4, tile_cols=4, **overrides)).config
        assert config.friction_redraw_s is None and not config.terrain_curriculum
    assert batched_base(agent.make_env(2, 0, tile_rows=4, tile_cols=4)).config.friction_source == "robot"
    redrawn = batched_base(agent.make_env(1, 0, tile_rows=4, tile_cols=4, friction_redraw_s=0.1)).config
    assert redrawn.friction_redraw_s == 0.1
