"""Sweeps on a local Ray instance, and rl-zoo3's Optuna search shared through an SQLite study."""

import csv
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import TINY, subprocess_env, tiny_hook
from zoo.sweep import parse_grid, train_command, trial_configs, trial_key

pytest.importorskip("ray")


def test_grid_parsing_and_commands(tmp_path):
    grid = parse_grid(["seed=0,1", "env-kwargs:reward_scale=-0.3,-1.0"])
    configs = trial_configs(grid)
    assert len(configs) == 4 and trial_key(configs[0]) == "reward_scale=-0.3,seed=0"
    extra = ["--warm-start", "x", "--env-kwargs", "tile_rows:6", "reward_scale:-9"]
    cmd = train_command({**configs[0], "_steps": 100, "_save_freq": 50, "_train_args": extra}, tmp_path)
    assert cmd.count("--env-kwargs") == 1 and cmd[-2:] == ["--warm-start", "x"]
    i = cmd.index("--env-kwargs")  # one flag: the user's kwargs, then the grid's (which win)
    assert cmd[i + 1 : i + 4] == ["tile_rows:6", "reward_scale:-9", "reward_scale:-0.3"]
    for bad in (["seed"], ["colour=red"], ["seed=1", "seed=2"], ["params:=1"]):
        with pytest.raises(ValueError):
            parse_grid(bad)


def _sweep(tmp_path: Path, seeds: str) -> subprocess.CompletedProcess:
    env = {**subprocess_env(), "RAY_USAGE_STATS_ENABLED": "0"}
    cmd = [sys.executable, "-m", "zoo.sweep", "--name", "tiny", "--out", str(tmp_path / "sweeps"), "--grid",
           f"seed={seeds}", "-n", "512", "--save-freq", "256", "--", "--env", "ASMP-Go1-Passive-v0", *TINY,
           "--env-kwargs", "episode_length_s:0.2"]  # fmt: skip
    return subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)


@pytest.mark.slow
def test_tiny_sweep_on_local_ray_writes_one_row_per_trial_and_resumes(tmp_path):
    proc = _sweep(tmp_path, "0,1")
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    root = tmp_path / "sweeps" / "tiny"
    with open(root / "results.csv") as f:
        rows = list(csv.DictReader(f))
    assert [r["seed"] for r in rows] == ["0", "1"] and all(r["status"] == "done" for r in rows)
    assert all(int(r["episodes"]) > 0 for r in rows) and (root / "results.png").is_file()
    for seed in "01":
        run_dir = next((root / "runs" / f"seed={seed}" / "ppo").glob("ASMP-Go1-Passive-v0_*"))
        assert (run_dir / "ASMP-Go1-Passive-v0.zip").is_file() and (run_dir / "estimator.pt").is_file()
    # the same command again: Ray restores the experiment, the finished trials are not trained again
    proc = _sweep(tmp_path, "0,1")
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert len(list((root / "runs" / "seed=0" / "ppo").glob("ASMP-Go1-Passive-v0_*"))) == 1
    # another grid under the same name is refused, not mixed in
    proc = _sweep(tmp_path, "0,1,2")
    assert proc.returncode != 0 and "different sweep" in proc.stderr


@pytest.mark.slow
def test_two_optuna_workers_share_one_sqlite_study(tmp_path):
    import optuna

    env = subprocess_env()
    storage = f"sqlite:///{tmp_path / 'study.db'}"
    hook = tiny_hook(eval_num_envs=2)
    cmd = [sys.executable, "-m", "zoo.train", "--algo", "ppo", "--env", "ASMP-Go1-Passive-v0", "-n", "1024",
           "--env-kwargs", "tile_rows:6", "tile_cols:6", "episode_length_s:0.5", "-params", hook, "-optimize",
           "--n-trials", "1", "--n-jobs", "1", "--storage", storage, "--study-name", "shared", "--n-evaluations", "1",
           "--eval-episodes", "2", "--sampler", "random", "--pruner", "none"]  # fmt: skip
    # the study exists before the workers start, as on a cluster (else both would try to create it)
    optuna.create_study(study_name="shared", storage=storage, direction="maximize")
    workers = []
    for i in range(2):
        log = tmp_path / f"w{i}"
        log.mkdir()
        workers.append(subprocess.Popen([*cmd, "-f", str(log), "--seed", str(i)], cwd=log, env=env,
                                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True))  # fmt: skip
    outs = [w.communicate(timeout=300)[0] for w in workers]
    assert all(w.returncode == 0 for w in workers), "\n".join(o[-2000:] for o in outs)
    trials = optuna.load_study(study_name="shared", storage=storage).get_trials()
    assert len(trials) == 2 and all(t.state == optuna.trial.TrialState.COMPLETE for t in trials)
    assert all(np.isfinite(t.value) for t in trials)  # each trial was evaluated on the batched env
    assert {t.params["n_steps"] for t in trials} <= {16, 21, 32, 48}  # the batched env's search space


@pytest.mark.slow
def test_an_interrupted_trial_resumes_from_its_newest_checkpoint(tmp_path):
    import zipfile

    run = tmp_path / "ppo" / "ASMP-Go1-Passive-v0_1"
    run.mkdir(parents=True)
    (tmp_path / "ppo" / "report_ASMP-Go1-Passive-v0_1-trials-5").mkdir()  # not a run folder
    for steps in (30, 60):
        with zipfile.ZipFile(run / f"rl_model_{steps}_steps.zip", "w") as z:
            z.writestr("data", "{}")
        (run / f"rl_model_vecnormalize_{steps}_steps.pkl").write_bytes(b"x")
    config = {"seed": "0", "_steps": 100, "_save_freq": 30, "_train_args": ["--warm-start", "src", "--env", "E"]}
    cmd = train_command(config, tmp_path)
    assert cmd[cmd.index("-i") + 1] == str(run / "rl_model_60_steps.zip")
    assert cmd[cmd.index("-n") + 1] == "40" and "--warm-start" not in cmd and "src" not in cmd
