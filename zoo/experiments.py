"""The resumable queue of training runs behind the benchmarks: trials, training, scoring, keeping,
packaging agents.

A ``Trial`` is one ``zoo.train`` run (its env id, steps, warm start, stage, env kwargs and
``-params``) and the Passive-SE trial it is compared with. A queue is a list of trials in the
order they train; ``run`` trains each that is not kept yet (an interrupted one goes on from its
newest complete checkpoint), scores it with ``zoo.evaluate_estimation`` and keeps what loading
needs in ``<out>/runs/<name>/ppo/<env>_1/`` (committed: log folders need not outlive a session).
Queues are data: ``load_trials`` reads a YAML file of trials (``benchmarks/trials/*.yml``).
Drivers (``benchmarks/asmp_recipe.py``, ``benchmarks/asmp_paper.py``) build their tables and
figures on top.
"""

from __future__ import annotations

import json
import os
import shlex
import shutil
import subprocess
import sys
import time
import zipfile
from collections.abc import Iterable
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Any

import yaml

from asmp_envs.agents import STAGE_FILE
from asmp_envs.checkpoints import latest_checkpoint
from asmp_envs.commands import REPOSITORY, shown_path

ROOT = REPOSITORY  # the drivers run zoo.train from the checkout, so that recorded paths are relative to it


@dataclass(frozen=True)
class Trial:
    name: str
    env: str
    partner: str  # the Passive-SE trial this one is compared with (itself for a Passive trial)
    steps: int = 5_000_000
    warm_start: str | None = None
    env_kwargs: tuple[str, ...] = ()
    params: tuple[str, ...] = ()
    what: str = ""
    before: str = "+10M warm start"  # what the warm-start run had been trained for, for the table
    seed: int = 0
    logs: Path = Path("logs")  # the trial trains in <logs>/<name>/
    out: Path = ROOT / "benchmarks" / "results"  # trials.json, estimation/<name>.json and runs/ go here
    walk_checks: int | None = None  # zoo.train --walk-checks (training curves)
    stage: str | None = None  # zoo.train --stage: estimator (policy frozen) or policy (estimator frozen)
    deterministic_rollouts: bool = False  # zoo.train --deterministic-rollouts (an estimator stage only)
    estimator_lr_schedule: str | None = None  # zoo.train --estimator-lr-schedule (None: the config's)
    fresh_estimator: bool = False  # zoo.train --fresh-estimator (with a warm start)
    scored: bool = True  # scored by zoo.evaluate_estimation once trained

    @property
    def log_folder(self) -> Path:
        return self.logs / self.name

    @property
    def run_dir(self) -> Path:
        """The newest run folder (a resumed trial goes on in ``<env>_2``, ...)."""
        runs = sorted((self.log_folder / "ppo").glob(f"{self.env}_*"), key=lambda p: int(p.name.rsplit("_", 1)[1]))
        return runs[-1] if runs else self.log_folder / "ppo" / f"{self.env}_1"

    def command(self) -> list[str]:
        cmd = ["-m", "zoo.train", "--algo", "ppo", "--env", self.env, "--seed", str(self.seed), "-n", str(self.steps)]
        cmd += ["-f", str(self.log_folder), "--eval-freq", "-1", "--save-freq", "1000000"]
        if self.walk_checks:
            cmd += ["--walk-checks", str(self.walk_checks)]
        if self.warm_start:
            cmd += ["--warm-start", self.warm_start]
        if self.stage:
            cmd += ["--stage", self.stage]
        if self.deterministic_rollouts:
            cmd += ["--deterministic-rollouts"]
        if self.estimator_lr_schedule:
            cmd += ["--estimator-lr-schedule", self.estimator_lr_schedule]
        if self.fresh_estimator:
            cmd += ["--fresh-estimator"]
        if self.env_kwargs:
            cmd += ["--env-kwargs", *self.env_kwargs]
        if self.params:
            cmd += ["-params", *self.params]
        return cmd


def is_base(trial: Trial) -> bool:
    """A base run trains from scratch and is kept only for its curve (its branches keep their own)."""
    return "_base_" in trial.name


def stage_tag(name: str, tags: Iterable[str]) -> str | None:
    """The stage tag that ends a run's name (``active_redraw_staged_s0`` → ``redraw_staged``, the longest
    that fits, not ``staged``), or None for a run that is not a stage."""
    rest = name.rsplit("_s", 1)[0]
    return next((t for t in sorted(tags, key=len, reverse=True) if rest.endswith(f"_{t}")), None)


def _per_seed(item: dict, where: str) -> list[dict]:
    """A trial mapping with ``seeds: [0, 1, 2]`` stands for one trial per seed, in that order:
    ``{seed}`` in its strings (name, partner, warm start, kwargs, ...) is that seed."""
    if not isinstance(item, dict):
        raise ValueError(f"{where}: a trial is a mapping of Trial's fields, got {item!r}")
    if "seeds" not in item:
        return [item]
    seeds = item["seeds"]
    if "seed" in item or not isinstance(seeds, list) or not seeds or not all(type(s) is int for s in seeds):
        raise ValueError(f"{where}: seeds must be a non-empty list of integers, without a seed beside it")
    if "{seed}" not in str(item.get("name", "")):
        raise ValueError(f"{where}: a trial with seeds needs {{seed}} in its name")

    def put(value: Any, seed: int) -> Any:
        if isinstance(value, str):
            return value.replace("{seed}", str(seed))  # not str.format: kwargs hold literal braces
        if isinstance(value, list):
            return [put(v, seed) for v in value]
        return value

    return [{**{k: put(v, s) for k, v in item.items() if k != "seeds"}, "seed": s} for s in seeds]


def load_trials(path: str | Path, **common: Any) -> dict[str, Trial]:
    """The trials of a YAML queue file: ``logs`` and ``out`` (relative to the repository) at the
    top, then ``trials``, a list of mappings of ``Trial``'s fields (YAML anchors welcome for the
    kwargs they share; ``seeds``, a list, makes one trial per seed of a mapping whose strings say
    ``{seed}``). ``common`` overrides the file's ``logs`` / ``out`` (the tests shrink it)."""
    path = Path(path)
    data = yaml.safe_load(path.read_text())
    if not isinstance(data, dict) or not isinstance(data.get("trials"), list):
        raise ValueError(f"{path}: a queue file holds a mapping with a list under 'trials'")
    known = {f.name for f in fields(Trial)} - {"logs", "out"}
    settings: dict[str, Any] = {
        "logs": Path(data.get("logs", "logs")),
        "out": ROOT / data.get("out", "benchmarks/results"),
    }
    settings.update(common)
    trials: dict[str, Trial] = {}
    items = [(i, one) for i, item in enumerate(data["trials"]) for one in _per_seed(item, f"{path}: trial {i}")]
    for i, item in items:
        unknown = set(item) - known
        if unknown or "name" not in item or "env" not in item:
            raise ValueError(
                f"{path}: trial {i} ({item.get('name')}) needs name and env; unknown keys {sorted(unknown)}"
            )
        kwargs: dict[str, Any] = {k: tuple(v) if k in ("env_kwargs", "params") else v for k, v in item.items()}
        kwargs.setdefault("partner", item["name"])
        if kwargs["name"] in trials:
            raise ValueError(f"{path}: trial {kwargs['name']} is defined twice")
        trials[kwargs["name"]] = Trial(**kwargs, **settings)
    return trials


def trials_log(out: Path) -> dict:
    """Commands, steps and training minutes of the trials that trained into ``out``."""
    path = out / "trials.json"
    return json.loads(path.read_text()) if path.is_file() else {}


def train(trial: Trial) -> None:
    final = trial.run_dir / f"{trial.env}.zip"
    if final.is_file():
        print(f"{trial.name}: trained ({final})")
        return
    cmd = trial.command()
    ckpt = latest_checkpoint(trial.run_dir) if trial.run_dir.is_dir() else None
    if ckpt is not None:  # go on from the checkpoint in a new run folder; the lr schedule restarts
        done = int(ckpt.stem.split("_")[2])
        cmd = [c for c in cmd if c not in ("--warm-start", trial.warm_start, "--fresh-estimator")]
        cmd[cmd.index("-n") + 1] = str(trial.steps - done)
        cmd += ["-i", str(ckpt)]
        print(f"{trial.name}: resuming from {ckpt}")
    print(f"{trial.name}: {' '.join(['python', *cmd])}", flush=True)
    t0 = time.time()
    subprocess.run([sys.executable, *cmd], cwd=ROOT, check=True)
    log = trials_log(trial.out)
    entry = log.get(trial.name, {"train_minutes": 0.0})
    entry.update(
        command="python " + shlex.join(trial.command()), steps=trial.steps, run=str(trial.run_dir), what=trial.what
    )
    entry["train_minutes"] = entry.get("train_minutes", 0.0) + (time.time() - t0) / 60
    log[trial.name] = entry
    trial.out.mkdir(parents=True, exist_ok=True)
    (trial.out / "trials.json").write_text(json.dumps(log, indent=1) + "\n")


def evaluate(trial: Trial, extra: tuple[str, ...] = ()) -> None:
    cmd = ["-m", "zoo.evaluate_estimation", str(trial.run_dir), "--labels", trial.name]
    cmd += ["--out", str(trial.out / "estimation"), "--no-summary", *extra]  # the tables come from the run JSONs
    subprocess.run([sys.executable, *cmd], cwd=ROOT, check=True)


def branches(runs: list[Trial]) -> list[Trial]:
    """The runs that are not bases (branches and their stages)."""
    return [t for t in runs if not is_base(t)]


def base_of(trial: Trial, runs: list[Trial]) -> Trial | None:
    """The run a branch or stage warm-starts from (named by its log folder, or once resolved the
    folder it starts from)."""
    return next((b for b in runs if b is not trial and trial.warm_start in _start_folders(b)), None)


def _start_folders(source: Trial) -> tuple[str, ...]:
    """Every way a trial's warm start may name ``source``: its log folder, its newest run folder, its
    kept folder (absolute, or as ``resolved`` writes it, relative to the repository)."""
    return (str(source.log_folder), str(source.run_dir), str(kept(source)), shown_path(kept(source)))


def resolved(trial: Trial, runs: list[Trial]) -> Trial:
    """A run with its warm start pointed at its source's newest run folder (a resumed base
    finishes in ``<env>_2``, ...), or for a kept branch at its kept folder (the log folders may
    not outlive a session; a base is not kept with its model)."""
    source = base_of(trial, runs)
    if source is None:
        return trial
    folder = shown_path(kept(source)) if not is_base(source) and is_kept(source) else source.run_dir
    return replace(trial, warm_start=str(folder))


def kept(trial: Trial) -> Path:
    """Where a finished run is kept (committed): ``<out>/runs/<name>/ppo/<env>_1/``, a run folder
    that ``load_agent``, ``zoo.evaluate`` and ``zoo.train --warm-start`` take as it is."""
    return trial.out / "runs" / trial.name / "ppo" / f"{trial.env}_1"


def is_kept(trial: Trial) -> bool:
    folder = kept(trial)
    if is_base(trial):
        return (folder / "walk_checks.json").is_file()
    scored = not trial.scored or (trial.out / "estimation" / f"{trial.name}.json").is_file()
    return (folder / f"{trial.env}.zip").is_file() and scored


def keep(trial: Trial) -> Path:
    """Copy what the figures and the agents need from the run's log folders into ``kept(trial)``."""
    import torch

    from asmp_envs.estimation.estimator import load_checkpoint

    src, folder = trial.run_dir, kept(trial)
    folder.mkdir(parents=True, exist_ok=True)
    first = src.parent / f"{trial.env}_1"  # a resumed run's first folder holds warm_start.json
    for f in (src / "walk_checks.json", first / "warm_start.json", first / STAGE_FILE):
        if f.is_file():
            shutil.copy2(f, folder / f.name)
    if is_base(trial):  # a base is needed again only by its branches, which are kept themselves
        return folder
    (folder / trial.env).mkdir(exist_ok=True)
    copy_run_settings(src, folder, trial.env)
    ckpt = load_checkpoint(src / "estimator.pt")
    torch.save(dict(ckpt, optimizer=None), folder / "estimator.pt")  # the optimiser state is 2/3 of the file
    slim_model(src / f"{trial.env}.zip", folder / f"{trial.env}.zip")  # last: its presence marks the run kept
    return folder


def copy_run_settings(src: Path, folder: Path, env: str) -> None:
    """A run folder's ``<env>/`` files that loading needs: normalisation and the zoo's config."""
    for name in ("vecnormalize.pkl", "config.yml", "args.yml"):
        if (src / env / name).is_file():
            shutil.copy2(src / env / name, folder / env)


def slim_model(src: Path, dest: Path) -> None:
    """An SB3 model zip without the last observations of every training env (``_last_obs``,
    ``_last_original_obs``: two thirds of the file at 1024 robots; a new ``learn`` resets the env
    and sets them again), deflated."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dest.with_suffix(".tmp"), "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            payload = zin.read(item.filename)
            if item.filename == "data":
                data = json.loads(payload)
                for key in ("_last_obs", "_last_original_obs"):
                    data.pop(key, None)
                payload = json.dumps(data, indent=4).encode()
            zout.writestr(item.filename, payload)
    dest.with_suffix(".tmp").replace(dest)


def run(runs: list[Trial], eval_args: tuple[str, ...] = (), among: list[Trial] | None = None) -> None:
    """Train, score and keep each of ``runs`` in order, skipping what is kept. Warm starts resolve
    ``among`` the runs of the whole queue (default ``runs``): one may start from a kept run it does not train."""
    among = runs if among is None else among
    for t in runs:
        t = resolved(t, among)
        if is_kept(t) and (not is_base(t) or all(is_kept(b) for b in branches_of(t, among))):
            print(f"{t.name}: kept in {kept(t)}")
            continue
        train(t)
        if not is_base(t) and t.scored:
            evaluate(t, extra=eval_args)
        keep(t)


def branches_of(base: Trial, runs: list[Trial]) -> list[Trial]:
    return [t for t in runs if base_of(t, runs) == base]


def chain_steps(trial: Trial, runs: list[Trial]) -> int:
    """Env steps of the whole schedule up to the end of ``trial`` (its sources' and its own)."""
    source = base_of(trial, runs)
    return trial.steps + (chain_steps(source, runs) if source is not None else 0)


def loading_files(env: str) -> list[str]:
    """What loading a run folder needs, relative to it."""
    settings = (f"{env}/{name}" for name in ("vecnormalize.pkl", "config.yml", "args.yml"))
    return [f"{env}.zip", "estimator.pt", STAGE_FILE, *settings]


def link_loading_files(src: Path, folder: Path, env: str) -> None:
    """``folder``'s loading files as relative symbolic links to the kept run ``src``: the repository
    holds one copy of each (git stores the links; every loader follows them)."""
    for rel in loading_files(env):
        target, link = src / rel, folder / rel
        if not target.is_file():
            continue
        link.parent.mkdir(parents=True, exist_ok=True)
        if link.is_symlink() or link.exists():
            link.unlink()
        link.symlink_to(os.path.relpath(target, link.parent))


def package_agent(trial: Trial, dest: Path, quick: bool = False) -> Path:
    """Link what loading needs (model, normalisation, estimator, config) to the kept run, then
    evaluate it (``zoo.evaluate``: JSON + PNG) and record an MP4 (``zoo.enjoy``) into it."""
    src = kept(trial)
    folder = dest / "ppo" / f"{trial.env}_1"
    if folder.exists():
        shutil.rmtree(folder)
    (folder / trial.env).mkdir(parents=True)
    link_loading_files(src, folder, trial.env)
    (folder / trial.env / "command.txt").write_text("python " + shlex.join(trial.command()) + "\n")
    size = ["--num-envs", "4", "--seconds", "2"] if quick else []
    py = [sys.executable, "-m"]
    subprocess.run([*py, "zoo.evaluate", str(folder), "--commands", "0.5", "1.0", "1.5", *size], cwd=ROOT, check=True)
    video = ["--seconds", "1", "--size", "120", "160"] if quick else ["--seconds", "10"]
    subprocess.run([*py, "zoo.enjoy", str(folder), *video], cwd=ROOT, check=True)
    return folder
