"""Shared fixtures and helpers: import the helpers with ``from tests.conftest import ...``."""

import os
import subprocess
import sys
from pathlib import Path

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


ROOT = Path(__file__).resolve().parent.parent


def tiny_hook(num_envs: int = 32, eval_num_envs: int = 4, **options) -> str:
    """A ``-params`` entry that sizes ``zoo.hooks.batched_env`` for a test (``options``: more of its
    arguments, for example ``privileged_critic=True``)."""
    opts = {"num_envs": num_envs, "eval_num_envs": eval_num_envs, **options}
    return f"vec_env_wrapper:[{{'zoo.hooks.batched_env': {opts!r}}}]"


TINY_KWARGS = ["tile_rows:6", "tile_cols:6"]
TINY_PARAMS = [tiny_hook(), "n_steps:16", "batch_size:128", "n_epochs:2"]
TINY = ["--env-kwargs", *TINY_KWARGS, "-params", *TINY_PARAMS]  # a zoo.train run of seconds


def subprocess_env() -> dict[str, str]:
    return {**os.environ, "MUJOCO_GL": "egl", "PYTHONPATH": str(ROOT)}


def run(
    args: list[str], cwd: Path, module: str | None = "zoo.train", timeout: int = 600
) -> subprocess.CompletedProcess:
    """``python -m module args`` (or ``python args`` for module None) in a fresh process; must succeed."""
    cmd = [sys.executable, *(["-m", module] if module else []), *args]
    proc = subprocess.run(cmd, cwd=cwd, env=subprocess_env(), capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc
