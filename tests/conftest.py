import os

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import asmp_envs  # noqa: E402,F401


@pytest.fixture
def rng():
    return np.random.default_rng(0)
