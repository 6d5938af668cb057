"""zoo.benchmark at a tiny size: runs, the resumed benchmark, the table; the bootstrap interval."""

import json
import subprocess
import sys

import numpy as np
import pytest

from tests.conftest import subprocess_env, tiny_hook
from zoo.benchmark import bootstrap_interval

HOOK = tiny_hook()


def test_bootstrap_interval_brackets_the_mean():
    mean, lo, hi = bootstrap_interval([1.0, 2.0, 3.0, None, float("nan")])
    assert mean == 2.0 and 1.0 <= lo < mean < hi <= 3.0
    assert bootstrap_interval([5.0]) == (5.0, 5.0, 5.0)
    assert np.isnan(bootstrap_interval([])[0])


def _bench(tmp_path, algos, *flags):
    env = subprocess_env()
    cmd = [sys.executable, "-m", "zoo.benchmark", *flags, "--algos", *algos, "--seeds", "0", "--env", "Go1Friction-v0",
           "--minutes", "0.15", "--check-minutes", "0.08", "--check-robots", "4", "--check-seconds", "0.5",
           "--out", str(tmp_path / "out"), "--log-folder", str(tmp_path / "logs"), "--",
           "--env-kwargs", "tile_rows:6", "tile_cols:6", "episode_length_s:0.5",
           "-params", HOOK, "n_steps:8"]  # fmt: skip
    proc = subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=400)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc


@pytest.mark.slow
def test_tiny_benchmark_writes_runs_table_and_figure_and_resumes(tmp_path):
    _bench(tmp_path, ["ppo", "a2c"])
    out = tmp_path / "out"
    for algo in ("ppo", "a2c"):
        run = json.loads((out / "runs" / f"{algo}_seed0.json").read_text())
        assert run["steps"] > 0 and run["steps_per_s"] > 0 and np.isfinite(run["final_return"])
        assert len(run["checks"]) >= 2 and run["train_minutes"] >= 0.15  # a check on the way and the last
    table = json.loads((out / "benchmark.json").read_text())["table"]
    assert set(table) == {"ppo", "a2c"} and (out / "benchmark.png").is_file()
    md = (out / "benchmark.md").read_text()
    assert "| ppo | 0 |" in md and "| `a2c_seed0` |" in md  # the summary row and each run's row
    # run again: both runs are kept, nothing is trained
    proc = _bench(tmp_path, ["ppo", "a2c"])
    assert proc.stdout.count("done, kept") == 2
    # a summary over a missing run trains nothing and leaves it out
    proc = _bench(tmp_path, ["ppo", "sac"], "--summary-only")
    assert "sac_seed0: not run" in proc.stdout and not (out / "runs" / "sac_seed0.json").exists()
    assert set(json.loads((out / "benchmark.json").read_text())["table"]) == {"ppo"}
