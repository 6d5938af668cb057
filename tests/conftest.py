import os

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import asmp_envs  # noqa: E402,F401
from asmp_envs.sim import set_mujoco_log_file  # noqa: E402


@pytest.fixture(autouse=True, scope="session")
def _mujoco_log_in_a_temporary_folder(tmp_path_factory):
    """Tests that make a simulation diverge on purpose must not append to ./MUJOCO_LOG.TXT."""
    set_mujoco_log_file(tmp_path_factory.mktemp("mujoco") / "MUJOCO_LOG.TXT")


@pytest.fixture
def rng():
    return np.random.default_rng(0)
