"""The asymmetric actor-critic policy: the actor never reads the privileged part."""

import numpy as np
import pytest
import torch
from gymnasium import spaces
from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env

from asmp_envs.policies import AsymmetricActorCriticPolicy


def make_model(tmp_path=None):
    import gymnasium as gym

    class Toy(gym.Env):
        observation_space = spaces.Box(-np.inf, np.inf, (9,), np.float64)
        action_space = spaces.Box(-1, 1, (2,), np.float32)

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            return self.np_random.normal(size=9), {}

        def step(self, action):
            return self.np_random.normal(size=9), float(-np.sum(action**2)), False, False, {}

    env = make_vec_env(Toy, n_envs=2, seed=0)
    return PPO(AsymmetricActorCriticPolicy, env, n_steps=16, batch_size=16, policy_kwargs={"privileged_dim": 3}, seed=0)


def test_actor_ignores_the_privileged_part_and_the_critic_reads_it(tmp_path):
    model = make_model()
    policy = model.policy
    obs = torch.randn(5, 9)
    other = obs.clone()
    other[:, 6:] = torch.randn(5, 3) * 10
    with torch.no_grad():
        a1 = policy.get_distribution(obs).distribution.mean
        a2 = policy.get_distribution(other).distribution.mean
        v1, v2 = policy.predict_values(obs), policy.predict_values(other)
    torch.testing.assert_close(a1, a2)
    assert not torch.allclose(v1, v2)
    assert policy.mlp_extractor.policy_net[0].in_features == 6
    assert policy.mlp_extractor.value_net[0].in_features == 9


def test_predicts_from_the_policy_observation_alone_and_survives_save_load(tmp_path):
    model = make_model()
    model.learn(64)
    rng = np.random.default_rng(0)
    full = rng.normal(size=(4, 9))
    act_full, _ = model.predict(full, deterministic=True)
    act_policy_only, _ = model.predict(full[:, :6], deterministic=True)
    np.testing.assert_array_equal(act_full, act_policy_only)
    model.save(tmp_path / "m.zip")
    loaded = PPO.load(tmp_path / "m.zip")
    assert isinstance(loaded.policy, AsymmetricActorCriticPolicy) and loaded.policy.privileged_dim == 3
    np.testing.assert_allclose(loaded.predict(full[:, :6], deterministic=True)[0], act_full, atol=1e-6)
    with torch.no_grad():
        obs = torch.as_tensor(full, dtype=torch.float32)
        torch.testing.assert_close(loaded.policy.predict_values(obs), model.policy.predict_values(obs))


def test_bad_configuration_is_refused():
    with pytest.raises(ValueError, match="share_features_extractor"):
        model = make_model()
        AsymmetricActorCriticPolicy(
            model.observation_space, model.action_space, lambda _: 1e-3, share_features_extractor=False
        )
    with pytest.raises(ValueError, match="actor_obs_dim"):
        make_model().policy.__class__(
            spaces.Box(-1, 1, (3,)), spaces.Box(-1, 1, (2,)), lambda _: 1e-3, privileged_dim=3
        )
