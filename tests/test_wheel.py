"""The package as users install it: a wheel, installed non-editable into a fresh virtualenv, used
from an empty folder (no checkout on the path)."""

import json
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

from tests.conftest import ROOT, TINY

pytestmark = pytest.mark.slow

PROBE = """
import json, sys
import gymnasium as gym
import numpy as np
import asmp_envs
from asmp_envs.registration import ASMP_VARIANTS, BASE_TASKS

out = {"asmp_envs": asmp_envs.__file__, "ids": {}}
for env_id in [*BASE_TASKS, *ASMP_VARIANTS]:
    env = gym.make(env_id, tile_rows=6, tile_cols=6)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    out["ids"][env_id] = [list(obs.shape), bool(np.isfinite(reward))]
    env.close()
print(json.dumps(out))
"""

LOAD = """
import json, sys
from asmp_envs.agents import load_agent
agent = load_agent(sys.argv[1])
env = agent.make_env(2, seed=0, tile_rows=6, tile_cols=6)
actions, _ = agent.model.predict(env.reset(), deterministic=True)
print(json.dumps({"env_id": agent.env_id, "actions": list(actions.shape), "estimator": agent.estimator is not None}))
"""


def _python(venv: Path) -> Path:
    return venv / ("Scripts" if sys.platform == "win32" else "bin") / "python"


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """A fresh virtualenv with the wheel installed (no network: --no-deps, and the test env's own
    packages reachable through a .pth file, after the venv's own site-packages)."""
    tmp = tmp_path_factory.mktemp("wheel")
    source = tmp / "source"  # a copy: an in-tree build/ folder could carry stale modules into the wheel
    source.mkdir()
    for name in ("setup.cfg", "pyproject.toml", "README.md"):
        shutil.copy2(ROOT / name, source / name)
    for pkg in ("asmp_envs", "zoo"):
        shutil.copytree(ROOT / pkg, source / pkg, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    build = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", str(source), "--no-deps", "--no-build-isolation",
         "-w", str(tmp / "dist")], capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-3000:]
    (wheel,) = (tmp / "dist").glob("asmp_gym-*.whl")
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=300)
    py = _python(venv)
    site = subprocess.run([py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          capture_output=True, text=True, check=True).stdout.strip()  # fmt: skip
    (Path(site) / "test_env_packages.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    install = subprocess.run(
        [sys.executable, "-m", "pip", "--python", str(py), "install", "--no-deps", "--no-index", str(wheel)],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert install.returncode == 0, install.stdout[-3000:] + install.stderr[-3000:]
    empty = tmp / "empty"
    empty.mkdir()
    return wheel, py, empty


def _run(py: Path, args: list[str], cwd: Path) -> str:
    env = {"PATH": "/usr/bin:/bin", "MUJOCO_GL": "egl", "HOME": str(cwd)}  # no PYTHONPATH: no checkout
    proc = subprocess.run([str(py), *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc.stdout


def test_the_wheel_holds_every_package_and_the_configs(installed):
    import zipfile

    wheel, _, _ = installed
    names = set(zipfile.ZipFile(wheel).namelist())
    for pkg in (
        "asmp_envs",
        "asmp_envs/tasks",
        "asmp_envs/estimation",
        "asmp_envs/vision",
        "asmp_envs/planning",
        "zoo",
    ):
        assert f"{pkg}/__init__.py" in names, pkg
    assert {"zoo/hyperparams/ppo.yml", "asmp_envs/py.typed"} <= names


def test_every_id_makes_and_steps_from_an_empty_folder(installed):
    _, py, empty = installed
    out = json.loads(_run(py, ["-c", PROBE], empty).splitlines()[-1])
    assert str(py.parent.parent) in out["asmp_envs"]  # the installed copy, not the checkout
    assert len(out["ids"]) >= 8 and all(finite for _, finite in out["ids"].values())


def test_zoo_train_from_an_empty_folder_and_load_agent(installed):
    _, py, empty = installed
    _run(py, ["-m", "zoo.train", "--algo", "ppo", "--env", "ASMP-Go1-Passive-v0", "-n", "2048", "-f", "logs",
              "--eval-freq", "-1", *TINY], empty)  # fmt: skip
    (run_dir,) = (empty / "logs" / "ppo").glob("ASMP-Go1-Passive-v0_*")
    out = json.loads(_run(py, ["-c", LOAD, str(run_dir)], empty).splitlines()[-1])
    assert out == {"env_id": "ASMP-Go1-Passive-v0", "actions": [2, 12], "estimator": True}
