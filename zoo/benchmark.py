"""Benchmark RL algorithms on the suite: the same wall-clock budget each, seeds, one table.

    python -m zoo.benchmark                                   # every algorithm, 3 seeds, 10 min each
    python -m zoo.benchmark --algos ppo sac --seeds 0 1 2 --minutes 10 --env Go1Terrain-v0
    python -m zoo.benchmark ... -- -params learning_starts:1000   # after "--": passed to every zoo.train
    python -m zoo.benchmark --algos ppo sac --summary-only        # the table from the kept runs, training nothing

Each run is ``python -m zoo.train --algo ALGO --env ENV --seed SEED`` with the algorithm's
``zoo/hyperparams/<algo>.yml``, stopped after ``--minutes`` of training (checks excluded), one run at
a time. Every ``--check-minutes`` of training (and at the end) ``zoo.walk_check`` runs 64 held-out
robots at vx = 1 m/s on μ in [0.5, 3.0] for 20 s: the speed error, the falls and the time to walk
(the first check with a speed error under 0.2 m/s and no fall) come from there; env steps per
second is the run's steps over its training wall-clock; the final return is the mean undiscounted
return of the run's last 100 training episodes (the env's own reward, before normalisation).

The runs' zoo folders and output go to ``--log-folder`` (default ``logs/benchmark``). Writes,
under ``--out`` (default ``benchmarks/results/algorithms``): ``runs/<algo>_seed<seed>.json``
per run (a finished run is not run again: a stopped benchmark continues with the next run; a run
stopped half-way starts again, its partial logs moved aside, because its budget is wall-clock),
``benchmark.json`` and ``benchmark.md`` (mean and 95 % bootstrap interval over seeds of each
measure; the interval is the 2.5–97.5 percentiles of the mean over 10,000 resamples of the seeds,
rliable's percentile bootstrap without its stratification, which needs several tasks) and
``benchmark.png`` (speed error against training minutes, mean over seeds, shaded from the lowest to the
highest seed).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from asmp_envs.commands import recorded_command, shown_path
from zoo.cli import split_passthrough

ROOT = Path(__file__).resolve().parent.parent
ALGOS = ("ppo", "a2c", "ppo_lstm", "sac", "td3", "tqc", "crossq")
DEFAULT_OUT = ROOT / "benchmarks" / "results" / "algorithms"


def bootstrap_interval(values: list[float], n: int = 10_000, seed: int = 0) -> tuple[float, float, float]:
    """(mean, low, high): the mean and the 2.5 / 97.5 percentiles of resampled means."""
    x = np.asarray([v for v in values if v is not None and np.isfinite(v)], dtype=float)
    if len(x) == 0:
        return (float("nan"),) * 3
    means = np.random.default_rng(seed).choice(x, size=(n, len(x)), replace=True).mean(axis=1)
    return float(x.mean()), float(np.percentile(means, 2.5)), float(np.percentile(means, 97.5))


def last_returns(run_dir: Path, k: int = 100) -> float:
    path = run_dir / "batched.monitor.csv"
    if not path.is_file():
        return float("nan")
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    r = [float(row["r"]) for row in rows[-k:]]
    return float(np.mean(r)) if r else float("nan")


def run_one(args: argparse.Namespace, train_args: list[str]) -> None:
    """In this process: train one (algo, seed) with the walk check, then write its result file."""
    from zoo import train
    from zoo.exp_manager import ASMPExperimentManager
    from zoo.walk_check import WalkCheck

    out = Path(args.out)
    name = f"{args.algo}_seed{args.seed}"
    logs = Path(args.log_folder) / name
    check = WalkCheck(
        check_every=10**12, max_minutes=args.minutes, out=out / "runs" / f"{name}.checks.json",
        num_robots=args.check_robots, stop_when_walking=False, env_id=args.env,
        check_every_minutes=args.check_minutes, seconds=args.check_seconds,
    )  # fmt: skip
    ASMPExperimentManager.extra_callbacks = [check]
    t0 = time.time()
    train.main(["--algo", args.algo, "--env", args.env, "--seed", str(args.seed), "-n", str(10**12), "-f", str(logs),
                "--eval-freq", "-1", "--save-freq", "-1", *train_args])  # fmt: skip
    run_dir = next((logs / args.algo).glob(f"{args.env}_*"))
    final = check.rows[-1]
    steps, train_s = final["timesteps"], final["train_wall_s"]
    result = {
        "algo": args.algo, "seed": args.seed, "env_id": args.env, "budget_minutes": args.minutes,
        "train_args": train_args, "run": shown_path(run_dir), "steps": steps, "train_minutes": train_s / 60,
        "process_minutes": (time.time() - t0) / 60, "steps_per_s": steps / train_s,
        "final_return": last_returns(run_dir), "speed_error": final["mean_speed_error"],
        "falls": final["falls"], "check_robots": final["num_robots"],
        "walked_at_minutes": check.passed_at["train_wall_s"] / 60 if check.passed_at else None,
        "walked_at_steps": check.passed_at["timesteps"] if check.passed_at else None,
        "checks": check.rows,
    }  # fmt: skip
    run_path(out, args.algo, args.seed).write_text(json.dumps(result, indent=1) + "\n")


MEASURES = {  # key -> (column title, format)
    "steps_per_s": ("env steps/s", ".0f"),
    "final_return": ("final return (last 100 episodes)", ".2f"),
    "speed_error": ("speed error at 1 m/s (m/s)", ".3f"),
    "falls": ("falls of 64", ".1f"),
}


def run_path(out: Path, algo: str, seed: int) -> Path:
    """A finished run's result file; it exists only once the run is done."""
    return out / "runs" / f"{algo}_seed{seed}.json"


def kept_runs(out: Path, algos: list[str], seeds: list[int]) -> dict[str, list[dict[str, Any]]]:
    """Every finished run of ``algos`` × ``seeds``, per algorithm (an algorithm with none is left out)."""
    runs = {a: [json.loads(p.read_text()) for s in seeds if (p := run_path(out, a, s)).is_file()] for a in algos}
    return {a: r for a, r in runs.items() if r}


def summarise(kept: dict[str, list[dict[str, Any]]]) -> dict[str, Any]:
    table: dict[str, Any] = {}
    for algo, runs in kept.items():
        row: dict[str, Any] = {"seeds": [r["seed"] for r in runs], "env_id": runs[0]["env_id"]}
        for key in MEASURES:
            row[key] = bootstrap_interval([r[key] for r in runs])
        walked = [r["walked_at_minutes"] for r in runs if r["walked_at_minutes"] is not None]
        row["walked"] = f"{len(walked)} of {len(runs)}"
        row["time_to_walk_minutes"] = bootstrap_interval(walked) if walked else None
        table[algo] = row
    return table


def write_table(out: Path, table: dict[str, Any], runs: list[dict[str, Any]], command: str, minutes: float) -> None:
    cols = ["algorithm", "seeds", *(t for t, _ in MEASURES.values()), "walked", "time to walk (min, of those)"]
    lines = [
        f"Each algorithm trained for {minutes:g} minutes of wall-clock (walk checks excluded), one run at a time, "
        "on this machine; mean [95 % bootstrap interval] over seeds.",
        "",
        f"Command: `{command}`",
        "",
        "| " + " | ".join(cols) + " |",
        "|" + "---|" * len(cols),
    ]

    def cell(v, fmt):
        return "–" if v is None or not np.isfinite(v[0]) else f"{v[0]:{fmt}} [{v[1]:{fmt}}, {v[2]:{fmt}}]"

    for algo, row in table.items():
        cells = [algo, ", ".join(map(str, row["seeds"]))]
        cells += [cell(row[k], fmt) for k, (_, fmt) in MEASURES.items()]
        cells += [row["walked"], cell(row["time_to_walk_minutes"], ".1f")]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "Each run (`runs/<run>.json`; its walk checks in `runs/<run>.checks.json`):", "",
              "| run | env steps | env steps/s | final return | speed error at 1 m/s (m/s) | falls | walked at |",
              "|" + "---|" * 7]  # fmt: skip
    for r in runs:
        walked = "–" if r["walked_at_minutes"] is None else (
            f"{r['walked_at_minutes']:.1f} min ({r['walked_at_steps'] / 1e6:.2f}M steps)")  # fmt: skip
        cells = [f"`{r['algo']}_seed{r['seed']}`", f"{r['steps'] / 1e6:.2f}M", f"{r['steps_per_s']:.0f}",
                 f"{r['final_return']:.2f}", f"{r['speed_error']:.3f}", f"{r['falls']} of {r['check_robots']}",
                 walked]  # fmt: skip
        lines.append("| " + " | ".join(cells) + " |")
    (out / "benchmark.md").write_text("\n".join(lines) + "\n")


def plot(out: Path, kept: dict[str, list[dict[str, Any]]]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for algo, runs in kept.items():
        checks = [run["checks"] for run in runs]
        curves = [([c["train_wall_s"] / 60 for c in rows], [c["mean_speed_error"] for c in rows]) for rows in checks]
        # from the first check to the last one every seed has: nothing is drawn where no check was
        grid = np.linspace(max(c[0][0] for c in curves), min(c[0][-1] for c in curves), 50)
        ys = np.array([np.interp(grid, t, y) for t, y in curves])
        (line,) = ax.plot(grid, ys.mean(axis=0), label=f"{algo} ({len(curves)} seeds)")
        ax.fill_between(grid, ys.min(axis=0), ys.max(axis=0), color=line.get_color(), alpha=0.15, lw=0)
    ax.axhline(0.2, ls="--", c="k", lw=0.8)
    ax.set(xlabel="training wall-clock (min)", ylabel="speed error at 1 m/s (m/s)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "benchmark.png", dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> dict[str, Any]:
    argv, train_args = split_passthrough(argv)
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--algos", nargs="+", default=list(ALGOS), choices=ALGOS)
    p.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    p.add_argument("--env", default="Go1Terrain-v0")
    p.add_argument("--minutes", type=float, default=10.0, help="training wall-clock per run")
    p.add_argument("--check-minutes", type=float, default=1.0, help="a walk check every this many minutes")
    p.add_argument("--check-robots", type=int, default=64)
    p.add_argument("--check-seconds", type=float, default=20.0)
    p.add_argument("--out", default=str(DEFAULT_OUT))
    p.add_argument("--log-folder", default="logs/benchmark", help="the runs' zoo log folders and output")
    p.add_argument("--summary-only", action="store_true",
                   help="write the table and figure from the kept runs; train no missing run")  # fmt: skip
    p.add_argument("--run-one", nargs=2, metavar=("ALGO", "SEED"), help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    out = Path(args.out)
    if args.run_one:
        args.algo, args.seed = args.run_one[0], int(args.run_one[1])
        run_one(args, train_args)
        return {}
    (out / "runs").mkdir(parents=True, exist_ok=True)
    command = recorded_command("zoo.benchmark", argv)
    for algo in args.algos:
        for seed in args.seeds:
            name = f"{algo}_seed{seed}"
            if run_path(out, algo, seed).is_file():
                print(f"{name}: done, kept")
                continue
            if args.summary_only:
                print(f"{name}: not run, left out of the table")
                continue
            partial = Path(args.log_folder) / name
            if partial.exists():  # stopped half-way: its wall-clock budget cannot be resumed fairly
                shutil.move(str(partial), str(Path(args.log_folder) / f"{name}.stopped-{int(time.time())}"))
            print(f"{name}: training {args.minutes:g} min on {args.env}", flush=True)
            cmd = [sys.executable, "-m", "zoo.benchmark", "--run-one", algo, str(seed), "--env", args.env,
                   "--minutes", str(args.minutes), "--check-minutes", str(args.check_minutes),
                   "--check-robots", str(args.check_robots), "--check-seconds", str(args.check_seconds),
                   "--out", str(out), "--log-folder", args.log_folder, "--", *train_args]  # fmt: skip
            Path(args.log_folder).mkdir(parents=True, exist_ok=True)
            log_path = Path(args.log_folder) / f"{name}.log"
            with open(log_path, "w") as log:
                proc = subprocess.run(cmd, cwd=os.getcwd(), stdout=log, stderr=subprocess.STDOUT)
            if proc.returncode != 0:
                print(f"{name}: failed (exit {proc.returncode}), see {log_path}")
    kept = kept_runs(out, args.algos, args.seeds)
    table = summarise(kept)
    report = {"command": command, "minutes": args.minutes, "env_id": args.env, "table": table}
    (out / "benchmark.json").write_text(json.dumps(report, indent=1) + "\n")
    write_table(out, table, [r for runs in kept.values() for r in runs], command, args.minutes)
    plot(out, kept)
    print((out / "benchmark.md").read_text())
    return report


if __name__ == "__main__":
    main()
