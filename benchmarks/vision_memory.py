"""Peak memory and time of the vision evaluation against the minutes of training data.

    python benchmarks/vision_memory.py --rows 5x1 5x2 15x1 --data ../data --out benchmarks/results/vision/memory.json

Each row ``MINUTESxLABELLERS``: a training set of that many minutes collected with the shipped
Passive-SE (kept in ``--data``; an existing one is reused) and a 1.2-minute test set, then
``python -m asmp_envs.vision.evaluate`` with that many labellers (the same set given under
several names) in a fresh process; it records the evaluation's peak resident memory
(``ru_maxrss`` of the child) and wall clock. The evaluation keeps features on disk
(``asmp_envs.vision.features``), reads shards one at a time and the heads' minibatches with
positional reads, so neither the minutes nor the number of labellers should raise its resident
memory. ``ru_maxrss`` would also count the pages of files the process maps (they stay resident in
it once read, until the kernel reclaims them), so the anonymous (allocated) and file-backed parts
are recorded apart.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

from asmp_envs.commands import recorded_command, shown_path

ROOT = Path(__file__).resolve().parent.parent


def collect(out: Path, minutes: float, world_seed: int, seed: int, robots: int, episode_s: float) -> None:
    if (out / "manifest.json").is_file():
        return
    cmd = [sys.executable, "-m", "asmp_envs.vision.collect", "--out", str(out), "--minutes", str(minutes),
           "--robots", str(robots), "--episode-s", str(episode_s), "--world-seed", str(world_seed),
           "--seed", str(seed)]  # fmt: skip
    subprocess.run(cmd, cwd=ROOT, check=True)


def _status_kb(pid: int) -> dict[str, int]:
    """Resident memory of a live process from ``/proc/<pid>/status`` (kB): its anonymous part (what
    the process allocated) and its file-backed part (pages of files it maps, which the kernel may
    drop and read again)."""
    try:
        lines = Path(f"/proc/{pid}/status").read_text().splitlines()
    except OSError:
        return {}
    keys = {"RssAnon:": "anon", "RssFile:": "file"}
    return {keys[p[0]]: int(p[1]) for p in (line.split() for line in lines) if p and p[0] in keys}


def measured(cmd: list[str], every_s: float = 0.2) -> dict[str, float]:
    """Wall clock and peak memory (MB) of one child process: ``ru_maxrss`` (run alone:
    RUSAGE_CHILDREN keeps the maximum) and the peaks of its anonymous and file-backed resident
    memory, sampled every ``every_s``."""
    t0 = time.time()
    proc = subprocess.Popen(cmd, cwd=ROOT)
    peak = {"anon": 0, "file": 0}
    while True:
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        if pid:
            break
        for k, v in _status_kb(proc.pid).items():
            peak[k] = max(peak[k], v)
        time.sleep(every_s)
    if status != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({status})")
    return {
        "wall_s": time.time() - t0,
        "peak_rss_mb": usage.ru_maxrss / 1024,
        "peak_anon_rss_mb": peak["anon"] / 1024,
        "peak_file_rss_mb": peak["file"] / 1024,
    }


def _row(text: str) -> tuple[float, int]:
    try:
        minutes, labellers = text.lower().split("x")
        return float(minutes), int(labellers)
    except ValueError:
        raise argparse.ArgumentTypeError(f"a row is MINUTESxLABELLERS (e.g. 5x2), got {text!r}") from None


def main(argv: list[str] | None = None) -> dict:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--rows", nargs="+", type=_row, default=[(5.0, 1), (5.0, 2), (15.0, 1), (15.0, 2)],
                   help="MINUTESxLABELLERS, e.g. 5x1 15x2 (default: 5x1 5x2 15x1 15x2)")  # fmt: skip
    p.add_argument("--data", type=Path, default=ROOT.parent / "data")
    p.add_argument("--out", type=Path, required=True)
    args = p.parse_args(argv)
    test = args.data / "memory_test_world1"
    collect(test, 1.2, world_seed=1, seed=100, robots=2, episode_s=36)
    rows = []
    for minutes, labellers in args.rows:
        train = args.data / f"memory_train_{minutes:g}min"
        collect(train, minutes, world_seed=0, seed=0, robots=4, episode_s=75)
        sets = [f"passive{k}={train}" for k in range(labellers)]
        out = args.data / f"memory_eval_{minutes:g}min_{labellers}"
        cmd = [sys.executable, "-m", "asmp_envs.vision.evaluate", "--train", *sets, "--test", str(test),
               "--out", str(out)]  # fmt: skip
        row = {"minutes": minutes, "labellers": labellers, **measured(cmd)}
        rows.append(row)
        print(row, flush=True)
    result = {
        "rows": rows,
        "data": shown_path(args.data.resolve()),
        "peak_rss": "ru_maxrss of the evaluation process, MB; peak_anon_rss / peak_file_rss: the peaks of its "
        "RssAnon (allocated) and RssFile (pages of files mapped into the process) in "
        "/proc/<pid>/status, sampled every 0.2 s",
        "resource_limit_note": f"RLIMIT_AS {resource.getrlimit(resource.RLIMIT_AS)}",
        "command": recorded_command("benchmarks/vision_memory.py", argv).replace("-m ", "", 1),
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1) + "\n")
    return result


if __name__ == "__main__":
    main()
