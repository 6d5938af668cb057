"""The suite as dm_env environments, checked by dm_env's own EnvironmentTestMixin."""

import numpy as np
import pytest
from absl.testing import absltest

dm_env = pytest.importorskip("dm_env")
from dm_env import test_utils  # noqa: E402

from asmp_envs.dm import load  # noqa: E402

SMALL = {"tile_rows": 6, "tile_cols": 6, "episode_length_s": 0.2}


class ActiveDmEnvTest(test_utils.EnvironmentTestMixin, absltest.TestCase):
    def make_object_under_test(self):
        return load("ASMP-Go1-Active-v0", seed=0, **SMALL)

    def make_action_sequence(self):  # long enough for two episode ends (10 steps each)
        for _ in range(25):
            yield self.make_action()


class FrictionDmEnvTest(test_utils.EnvironmentTestMixin, absltest.TestCase):
    def make_object_under_test(self):
        return load("Go1Friction-v0", seed=1, **SMALL)


def test_episode_end_restarts_and_info_holds_the_privileged_terrain():
    env = load("Go1Terrain-v0", seed=0, **SMALL)
    ts = env.reset()
    assert ts.first() and ts.observation.shape == env.observation_spec().shape
    steps = [env.step(np.zeros(12, np.float32)) for _ in range(12)]
    assert [s.step_type for s in steps[8:11]] == [dm_env.StepType.MID, dm_env.StepType.LAST, dm_env.StepType.FIRST]
    assert steps[9].discount == 1.0  # the time limit truncates: bootstrapping stays on
    assert 0.25 <= float(env.info["terrain_friction"]) <= 3.0
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(3))
    env.close()
    env.close()  # repeated close is harmless


def test_seed_makes_episodes_repeat():
    a, b = (load("Go1Friction-v0", seed=5, **SMALL) for _ in range(2))
    np.testing.assert_array_equal(a.reset().observation, b.reset().observation)
    act = np.full(12, 0.1, np.float32)
    np.testing.assert_array_equal(a.step(act).observation, b.step(act).observation)
    a.close(), b.close()
