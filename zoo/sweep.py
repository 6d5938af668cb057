"""Grids of zoo trainings on Ray Tune: one trial per ``zoo.train`` run, resumable, one table at the end.

    python -m zoo.sweep --name variants_x_seeds --grid env=ASMP-Go1-Passive-v0,ASMP-Go1-Active-v0 \\
        --grid seed=0,1,2 -n 5000000
    python -m zoo.sweep --name weights --grid env-kwargs:reward_scale=-0.3,-1.0,-3.0 -n 5000000 \\
        -- --warm-start logs/ppo/ASMP-Go1-Passive-v0_1          # after "--": passed to every zoo.train
    python -m zoo.sweep --name variants_x_seeds ...               # again: finished trials are kept,
                                                                  # interrupted ones resume

Grid axes (``--grid AXIS=V1,V2,...``, the product of all axes is the grid): ``env``, ``seed``,
``algo``, ``env-kwargs:KEY`` (``--env-kwargs KEY:V``) and ``params:KEY`` (``-params KEY:V``), the
values written as on zoo.train's command line. Everything lands in ``<out>/<name>/``: Ray's
experiment folder, ``runs/<trial>/`` (each trial's zoo log folder, with its checkpoints every
``--save-freq`` steps), ``results.csv``, ``results.md`` and ``results.png`` (mean episode return
of each trial's last 100 episodes, env steps, wall-clock).

Resuming: running the same command again restores Ray's experiment (``Tuner.restore``): finished
trials are not run again; a trial whose training was interrupted resumes from its newest zoo
checkpoint (``zoo.train --resume``) for the steps it still has to do.

One trial at a time by default (``--max-concurrent 1``, ``--cpus-per-trial`` = all local
cores): on a 2-core machine two trainings at once only slow each other down. On a multi-node
cluster: start Ray on the nodes (``ray start --head`` on one, ``ray start --address HEAD:6379``
on the others), install this package on every node, put ``--out`` on storage that every node
mounts (NFS, or an ``s3://`` / ``gs://`` URI for Ray's own files), and run
``python -m zoo.sweep --address auto --cpus-per-trial 8 --max-concurrent 16 ...`` on the head.

Hyperparameter search is rl-zoo3's Optuna (``python -m zoo.train -optimize``); several machines
share one study through an RDB storage, see the README's "Sweeps and hyperparameter search".
Needs the ``sweep`` extra (``pip install 'asmp-gym[sweep]'``: Ray Tune).
"""

from __future__ import annotations

import argparse
import csv
import itertools
import json
import os
import shlex
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from asmp_envs.extras import require
from zoo.cli import split_passthrough

AXES = ("env", "seed", "algo")
AXIS_PREFIXES = ("env-kwargs:", "params:")


def parse_grid(specs: list[str]) -> dict[str, list[str]]:
    """``["env=A,B", "seed=0,1"]`` -> ``{"env": ["A", "B"], "seed": ["0", "1"]}``, checked."""
    grid: dict[str, list[str]] = {}
    for spec in specs:
        axis, sep, values = spec.partition("=")
        if not sep or not values:
            raise ValueError(f"--grid takes AXIS=V1,V2,..., got {spec!r}")
        if axis not in AXES and not (axis.startswith(AXIS_PREFIXES) and axis.split(":", 1)[1]):
            raise ValueError(f"unknown grid axis {axis!r}: use one of {AXES} or env-kwargs:KEY / params:KEY")
        if axis in grid:
            raise ValueError(f"grid axis {axis!r} given twice")
        grid[axis] = [v for v in values.split(",") if v]
    return grid


def trial_configs(grid: dict[str, list[str]]) -> list[dict[str, str]]:
    axes = list(grid)
    return [dict(zip(axes, combo, strict=True)) for combo in itertools.product(*(grid[a] for a in axes))]


def trial_key(config: dict[str, str]) -> str:
    """A folder name that says what the trial is (and is the same on every resume)."""
    parts = [f"{k.split(':')[-1]}={v}" for k, v in sorted(config.items()) if not k.startswith("_")]
    return ",".join(parts).replace("/", "_").replace(" ", "") or "default"


def train_command(config: dict[str, Any], log_folder: Path) -> list[str]:
    """zoo.train's arguments for one trial (a fresh run, or the resume of its newest checkpoint)."""
    from asmp_envs.checkpoints import latest_checkpoint

    algo = config.get("algo", "ppo")
    cmd = ["-m", "zoo.train", "--algo", algo, "-f", str(log_folder), "-n", str(config["_steps"])]
    cmd += ["--save-freq", str(config["_save_freq"]), "--eval-freq", "-1"]
    if "env" in config:
        cmd += ["--env", config["env"]]
    if "seed" in config:
        cmd += ["--seed", config["seed"]]
    env_kwargs = [f"{k.split(':', 1)[1]}:{v}" for k, v in config.items() if k.startswith("env-kwargs:")]
    params = [f"{k.split(':', 1)[1]}:{v}" for k, v in config.items() if k.startswith("params:")]
    extra = list(config.get("_train_args", []))
    found = (log_folder / algo).glob("*_*") if (log_folder / algo).is_dir() else []
    runs = sorted((p for p in found if p.is_dir() and p.name.rsplit("_", 1)[1].isdigit()),
                  key=lambda p: int(p.name.rsplit("_", 1)[1]))  # fmt: skip
    ckpt = latest_checkpoint(runs[-1]) if runs else None
    if ckpt is not None:
        done = int(ckpt.stem.split("_")[2])
        cmd[cmd.index("-n") + 1] = str(max(int(config["_steps"]) - done, 1))
        cmd += ["-i", str(ckpt)]
        extra = [a for i, a in enumerate(extra) if a != "--warm-start" and (i == 0 or extra[i - 1] != "--warm-start")]
    extra, given = _take_flag_values(extra, "--env-kwargs")
    env_kwargs = given + env_kwargs  # one flag (argparse keeps only the last); the grid's value wins
    extra, given = _take_flag_values(extra, "-params", "--hyperparams")
    params = given + params
    if env_kwargs:
        cmd += ["--env-kwargs", *env_kwargs]
    if params:
        cmd += ["-params", *params]
    return cmd + extra


def _take_flag_values(args: list[str], *flags: str) -> tuple[list[str], list[str]]:
    """``args`` without ``flag V1 V2 ...`` (values up to the next option), and those values."""
    rest, values, i = [], [], 0
    while i < len(args):
        if args[i] in flags:
            i += 1
            while i < len(args) and not args[i].startswith("-"):
                values.append(args[i])
                i += 1
        else:
            rest.append(args[i])
            i += 1
    return rest, values


def summarise(log_folder: Path) -> dict[str, float]:
    """Env steps, episodes and the mean return of the last 100 episodes, from the runs' monitors."""
    episodes = []
    for path in sorted(log_folder.glob("*/*/batched.monitor.csv")):
        with open(path) as f:
            rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
        episodes += [(float(r["r"]), int(r["l"])) for r in rows]
    last = episodes[-100:]
    return {
        "episodes": len(episodes),
        "mean_return_last_100": sum(r for r, _ in last) / len(last) if last else float("nan"),
        "mean_length_last_100": sum(n for _, n in last) / len(last) if last else float("nan"),
    }


def run_trial(config: dict[str, Any]) -> None:
    """Ray Tune's function trainable: one zoo.train run in a subprocess, then its summary."""
    from ray import tune

    log_folder = Path(config["_root"]) / "runs" / trial_key(config)
    log_folder.mkdir(parents=True, exist_ok=True)
    cmd = train_command(config, log_folder)
    (log_folder / "command.txt").write_text("python " + shlex.join(cmd) + "\n")
    t0 = time.time()
    with open(log_folder / "train.log", "a") as log:
        subprocess.run([sys.executable, *cmd], cwd=config["_cwd"], stdout=log, stderr=subprocess.STDOUT, check=True)
    metrics: dict[str, Any] = dict(summarise(log_folder))
    metrics.update(train_minutes=(time.time() - t0) / 60, steps=int(config["_steps"]), trial=trial_key(config))
    tune.report(metrics)


def write_results(root: Path, rows: list[dict[str, Any]], axes: list[str]) -> None:
    cols = [*axes, "steps", "episodes", "mean_return_last_100", "mean_length_last_100", "train_minutes", "status"]
    with open(root / "results.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        cells = [f"{r.get(c):.3f}" if isinstance(r.get(c), float) else str(r.get(c, "–")) for c in cols]
        lines.append("| " + " | ".join(cells) + " |")
    (root / "results.md").write_text("\n".join(lines) + "\n")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(max(4, 0.9 * len(rows) + 2), 3.5))
    labels = [",".join(str(r.get(a)) for a in axes) for r in rows]
    ax.bar(range(len(rows)), [r.get("mean_return_last_100", float("nan")) for r in rows])
    ax.set_xticks(range(len(rows)), labels, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("mean return, last 100 episodes")
    ax.set_title(root.name)
    fig.tight_layout()
    fig.savefig(root / "results.png", dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> list[dict[str, Any]]:
    argv, train_args = split_passthrough(argv)
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--name", required=True, help="the sweep's name (its folder under --out)")
    p.add_argument("--grid", action="append", default=[], metavar="AXIS=V1,V2", help="one per axis")
    p.add_argument("-n", "--n-timesteps", type=int, default=2_000_000, help="env steps per trial")
    p.add_argument("--save-freq", type=int, default=1_000_000, help="zoo checkpoint every N env steps")
    p.add_argument("--out", default="sweeps", help="folder (or storage URI for Ray's files)")
    p.add_argument("--address", default=None, help="a running Ray cluster ('auto', 'ray://host:10001')")
    p.add_argument("--cpus-per-trial", type=float, default=None, help="default: every local core")
    p.add_argument("--max-concurrent", type=int, default=1)
    args = p.parse_args(argv)
    try:
        grid = parse_grid(args.grid)
    except ValueError as e:
        p.error(str(e))
    ray = require("ray", "sweep", "zoo.sweep")
    from ray import tune

    root = Path(args.out).resolve() / args.name
    root.mkdir(parents=True, exist_ok=True)
    spec = {"grid": grid, "steps": args.n_timesteps, "train_args": train_args, "save_freq": args.save_freq}
    spec_path = root / "sweep.json"
    if spec_path.is_file() and json.loads(spec_path.read_text()) != json.loads(json.dumps(spec)):
        p.error(f"{root} holds a different sweep ({spec_path}); choose another --name")
    spec_path.write_text(json.dumps(spec, indent=1) + "\n")
    configs = trial_configs(grid)
    fixed: dict[str, Any] = {"_root": str(root), "_cwd": os.getcwd(), "_steps": args.n_timesteps,
                             "_save_freq": args.save_freq, "_train_args": train_args}  # fmt: skip
    param_space = {**fixed, "trial": tune.grid_search(configs)}
    ray.init(address=args.address, include_dashboard=False, log_to_driver=False, ignore_reinit_error=True)
    cpus = args.cpus_per_trial or (os.cpu_count() if args.address is None else 1)

    def trainable(config: dict[str, Any]) -> None:
        run_trial({**{k: v for k, v in config.items() if k != "trial"}, **config["trial"]})

    resources = tune.with_resources(trainable, {"cpu": float(cpus or 1)})
    experiment = str(root / "ray")
    if tune.Tuner.can_restore(experiment):
        print(f"Resuming the sweep in {experiment}")
        tuner = tune.Tuner.restore(experiment, resources, resume_errored=True)
    else:
        tuner = tune.Tuner(
            resources,
            param_space=param_space,
            tune_config=tune.TuneConfig(max_concurrent_trials=args.max_concurrent),
            run_config=tune.RunConfig(name="ray", storage_path=str(root), verbose=1),
        )
    results = tuner.fit()
    rows = []
    for i in range(len(results)):
        result = results[i]
        trial = (result.config or {})["trial"]
        row = {**trial, **(result.metrics or {}), "status": "error" if result.error else "done"}
        rows.append(row)
    rows.sort(key=lambda r: trial_key({a: r.get(a, "") for a in grid}))
    write_results(root, rows, list(grid))
    print((root / "results.md").read_text())
    ray.shutdown()
    return rows


if __name__ == "__main__":
    main()
