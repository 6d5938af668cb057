"""The paper's estimation results with seeds (Figure 5, Figure 8's table) and the agents we ship.

    python benchmarks/asmp_paper.py run                 # the whole queue, seed by seed; resumable
    python benchmarks/asmp_paper.py run --seeds 1       # one seed's runs
    python benchmarks/asmp_paper.py figures             # figure5.png, figure8.md / paper.json from what finished
    python benchmarks/asmp_paper.py agents              # the median seed of every variant into trained_agents/
    python benchmarks/asmp_paper.py list                # every run and its command

The committed recipe (``benchmarks/results/asmp/recipe/README.md``): a base run trained from
scratch with the paper's reward on tiles for ``BASE_STEPS``, then every variant trained
``BRANCH_STEPS`` more from it with one μ per robot and episode (``friction_source='robot'``),
the Active variants with estimation-reward weight ``ESTIMATION_WEIGHT``, every run with the
privileged critic (``CRITIC``: the value function also sees the true terrain). Passive-SE, Active-SE,
Active-Roughness and Active-Joint all branch from the same Passive-SE base of their seed (the
variants differ only by the reward, so the comparison is of the reward); No-SE, whose policy does
not see the estimate, has its own base. Every run checks itself on held-out robots every
``CHECK_EVERY`` env steps (``zoo.train --walk-checks``: Figure 5's curves), and every branch is
scored by ``zoo.evaluate_estimation`` (Figure 5's histograms, Figure 8's table). One seed is
two bases and five branches: about 45M env steps, 2 h on this 2-core machine.

Resumable at every level: a finished run is not trained again, an interrupted one goes on from its
newest checkpoint, an evaluation file is reused; what finished stays whatever fails later. The log
folders (``logs/paper/``) are not committed and may not outlive a session, so every finished run is
also kept in ``<out>/runs/<name>/ppo/<env>_1/`` (committed): its training curve, warm-start report and, for a
branch, what loading the agent needs (model, normalisation, config, the estimator's weights without
its optimiser state). The figures and the agents are made from there, and a kept branch is not
trained again: seeds can be trained in different sessions.
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import shutil
import subprocess
import sys
import zipfile
from dataclasses import replace
from pathlib import Path

import numpy as np

from asmp_envs.commands import shown_path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from asmp_recipe import ROBOT_MU, ROOT, Trial, evaluate, train  # noqa: E402

OUT = ROOT / "benchmarks" / "results" / "asmp" / "paper"
LOGS = Path("logs/paper")
AGENTS = ROOT / "trained_agents"
SEEDS = (0, 1, 2)
BASE_STEPS = 10_000_000
BRANCH_STEPS = 5_000_000
CHECK_EVERY = 1_000_000
ESTIMATION_WEIGHT = -3.0  # the recipe's best trial: active_critic_robot_w3
CRITIC = "privileged_critic:True"  # every run's critic sees the privileged terrain (the recipe's best trials)
# The staged schedule after each branch (RMA / A-RMA; zoo.train --stage), for both partners alike:
# (i) the policy frozen while the estimator catches up with itself in the loop, then (ii) the estimator
# frozen while the policy fine-tunes against it. No-SE's policy never reads the estimate: not staged.
STAGES = (("estfit", "estimator", 1_000_000), ("staged", "policy", 3_000_000))  # (tag, zoo stage, env steps)
STAGED = ("passive", "active", "active_roughness", "active_joint")
STAGE_SCORED_SEEDS: tuple[int, ...] = ()  # seeds whose intermediate stage is scored too (~4 min each); its
# walk checks (the estimate's error on held-out robots every 1M steps) measure it on every seed

VARIANTS = {  # label -> env id
    "nose": "ASMP-Go1-NoSE-v0",
    "passive": "ASMP-Go1-Passive-v0",
    "active": "ASMP-Go1-Active-v0",
    "active_roughness": "ASMP-Go1-ActiveRoughness-v0",
    "active_joint": "ASMP-Go1-ActiveJoint-v0",
}
FIGURE5 = ("nose", "passive", "active")
FIGURE8 = ("passive", "active", "active_roughness", "active_joint")
# Figure 8's table in the paper: Passive, Friction, Roughness, Joint Fr.+Ro.
PAPER_FIGURE8 = {
    "passive": {"friction_loss": 1.00, "roughness_loss": 1.00, "torque_penalty": -0.34},
    "active": {"friction_loss": 0.47, "roughness_loss": 1.06, "torque_penalty": -0.87},
    "active_roughness": {"friction_loss": 0.99, "roughness_loss": 0.72, "torque_penalty": -0.84},
    "active_joint": {"friction_loss": 0.49, "roughness_loss": 0.80, "torque_penalty": -1.18},
}
# The loss a variant is meant to improve (the median seed is chosen by it).
MAIN_LOSS = {"active_roughness": "roughness_loss"}


def plan(
    seeds=SEEDS,
    base_steps: int = BASE_STEPS,
    branch_steps: int = BRANCH_STEPS,
    check_every: int = CHECK_EVERY,
    logs: Path = LOGS,
    out: Path = OUT,
    env_kwargs: tuple[str, ...] = (),
    params: tuple[str, ...] = (),
    stage_steps: tuple[int, ...] | None = None,
    staged: tuple[str, ...] = STAGED,
    scored_seeds: tuple[int, ...] = STAGE_SCORED_SEEDS,
) -> list[Trial]:
    """Every run in the order it trains: per seed, the Passive-SE base, its four branches, then
    No-SE's base and branch; then the stages of ``staged`` variants' branches, seed by seed
    (``stage_steps`` overrides the steps of ``STAGES``; the intermediate stages are scored on
    ``scored_seeds`` only, the last on every seed). ``env_kwargs`` / ``params`` go to every run
    (the tests shrink it)."""
    runs, stage_runs = [], []
    common = dict(logs=logs, out=out, walk_checks=check_every, params=params)
    env_kwargs = (*env_kwargs, CRITIC)
    steps_of = stage_steps or tuple(n for *_, n in STAGES)
    for s in seeds:
        base = {
            v: Trial(f"{v}_base_s{s}", VARIANTS[v], f"{v}_base_s{s}", steps=base_steps, warm_start=None, seed=s,
                     env_kwargs=env_kwargs, what=f"{VARIANTS[v]} from scratch, tiles", **common)
            for v in ("passive", "nose")
        }  # fmt: skip
        for v in ("passive", "active", "active_roughness", "active_joint", "nose"):
            source = base["nose" if v == "nose" else "passive"]
            if v in ("passive", "nose"):
                runs.append(source)
            weight = (f"reward_scale:{ESTIMATION_WEIGHT}",) if v.startswith("active") else ()
            # warm_start names the source's log folder here; resolved() points it at the run to start from
            branch = Trial(
                f"{v}_s{s}",
                VARIANTS[v],
                f"passive_s{s}",
                steps=branch_steps,
                warm_start=str(source.log_folder),
                seed=s,
                env_kwargs=(*env_kwargs, ROBOT_MU, *weight),
                before=f"+{base_steps / 1e6:g}M {source.name}",
                what=f"{VARIANTS[v]}, the recipe",
                **common,
            )
            runs.append(branch)  # fmt: skip
            if v not in staged:
                continue
            before = f"{branch.before}, +{branch_steps / 1e6:g}M {branch.name}"
            for (tag, stage, _), n in zip(STAGES, steps_of, strict=True):
                scored = stage == STAGES[-1][1] or s in scored_seeds
                branch = Trial(
                    f"{v}_{tag}_s{s}",
                    VARIANTS[v],
                    f"passive_{tag}_s{s}",
                    steps=n,
                    warm_start=str(branch.log_folder),
                    seed=s,
                    env_kwargs=branch.env_kwargs,
                    stage=stage,
                    before=before,
                    what=f"{branch.name}, then {STAGE_WHAT[stage]}",
                    scored=scored,
                    **common,
                )
                stage_runs.append(branch)  # fmt: skip
                before = f"{before}, +{n / 1e6:g}M {branch.name}"
    return runs + stage_runs


STAGE_WHAT = {"estimator": "the policy frozen while the estimator learns", "policy": "the estimator frozen while the "
              "policy fine-tunes"}  # fmt: skip


def stage_of(trial: Trial) -> str:
    """``branch`` or a tag of ``STAGES``."""
    rest = trial.name.rsplit("_s", 1)[0]
    return next((tag for tag, *_ in STAGES if rest.endswith(f"_{tag}")), "branch")


def branches(runs: list[Trial]) -> list[Trial]:
    return [t for t in runs if "_base_" not in t.name]


def base_of(trial: Trial, runs: list[Trial]) -> Trial | None:
    """The run a branch or stage warm-starts from (named by its log folder, or once resolved the
    folder it starts from)."""
    return next((b for b in runs if b is not trial and trial.warm_start in _start_folders(b)), None)


def _start_folders(source: Trial) -> tuple[str, ...]:
    return (str(source.log_folder), str(source.run_dir), str(kept(source)))


def resolved(trial: Trial, runs: list[Trial]) -> Trial:
    """A run with its warm start pointed at its source's newest run folder (a resumed base
    finishes in ``<env>_2``, ...), or for a kept branch at its kept folder (the log folders may
    not outlive a session; a base is not kept with its model)."""
    source = base_of(trial, runs)
    if source is None:
        return trial
    folder = shown_path(kept(source)) if "_base_" not in source.name and is_kept(source) else source.run_dir
    return replace(trial, warm_start=str(folder))


def kept(trial: Trial) -> Path:
    """Where a finished run is kept (committed): ``<out>/runs/<name>/ppo/<env>_1/``, a run folder
    that ``load_agent``, ``zoo.evaluate`` and ``zoo.train --warm-start`` take as it is."""
    return trial.out / "runs" / trial.name / "ppo" / f"{trial.env}_1"


def is_kept(trial: Trial) -> bool:
    folder = kept(trial)
    if "_base_" in trial.name:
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
    for f in (src / "walk_checks.json", first / "warm_start.json"):
        if f.is_file():
            shutil.copy2(f, folder / f.name)
    if "_base_" in trial.name:  # a base is needed again only by its branches, which are kept themselves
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


def run(runs: list[Trial], eval_args: tuple[str, ...] = ()) -> None:
    for t in runs:
        t = resolved(t, runs)
        if is_kept(t) and ("_base_" not in t.name or all(is_kept(b) for b in branches_of(t, runs))):
            print(f"{t.name}: kept in {kept(t)}")
            continue
        train(t)
        if "_base_" not in t.name and t.scored:
            evaluate(t, extra=eval_args)
        keep(t)


def branches_of(base: Trial, runs: list[Trial]) -> list[Trial]:
    return [t for t in runs if base_of(t, runs) == base]


def _variant(trial: Trial) -> str:
    rest = trial.name.rsplit("_s", 1)[0]
    stage = stage_of(trial)
    return rest if stage == "branch" else rest.removesuffix(f"_{stage}")


def _estimation(trial: Trial) -> dict | None:
    path = trial.out / "estimation" / f"{trial.name}.json"
    return json.loads(path.read_text()) if path.is_file() else None


def _checks(run_dir: Path) -> list[dict]:
    path = run_dir / "walk_checks.json"
    return json.loads(path.read_text())["checks"] if path.is_file() else []


def curve(trial: Trial, runs: list[Trial]) -> list[dict]:
    """The branch's checks after its base's, on the steps of the whole schedule (from the kept runs)."""
    folder = kept(trial)
    base = base_of(trial, runs)
    own = "base" if "_base_" in trial.name else stage_of(trial)
    if base is None:
        return [dict(r, stage=own) for r in _checks(folder)]
    before = curve(base, runs)
    offset = chain_steps(base, runs)
    return before + [dict(r, stage=own, timesteps=r["timesteps"] + offset) for r in _checks(folder)]


def chain_steps(trial: Trial, runs: list[Trial]) -> int:
    """Env steps of the whole schedule up to the end of ``trial`` (its sources' and its own)."""
    source = base_of(trial, runs)
    return trial.steps + (chain_steps(source, runs) if source is not None else 0)


def interval(values) -> tuple[float, float, float]:
    from zoo.benchmark import bootstrap_interval

    return bootstrap_interval(list(values))


STAGE_ORDER = ("branch", *(tag for tag, *_ in STAGES))


def summarise(runs: list[Trial], stage: str | None = None) -> dict:
    """Per variant and seed: final scores, ratios to the same seed's Passive-SE at the same stage,
    the curve; and the mean and bootstrap 95 % interval over seeds. Each variant at ``stage``, or
    (None) at the last stage of the schedule that has a scored run."""
    per_stage: dict[tuple[str, str], dict[int, dict]] = {}
    for t in branches(runs):
        r = _estimation(t)
        partner = next((p for p in runs if p.name == t.partner), None)
        ref = _estimation(partner) if partner is not None else None
        if r is None or ref is None or not is_kept(t):
            continue
        row = {"seed": t.seed, "run": shown_path(kept(t)), "steps": chain_steps(t, runs), "curve": curve(t, runs)}
        for measure in ("on_policy", "refit"):
            g, rg = r[measure]["grid"], ref[measure]["grid"]
            for loss in ("friction_loss", "roughness_loss"):
                row[f"{measure}_{loss}"] = g[loss]
                row[f"{measure}_{loss}_ratio"] = g[loss] / rg[loss]
        g = r["on_policy"]["grid"]
        row.update(
            torque_penalty=g["torque_penalty"], foot_slip_speed=g["foot_slip_speed"],
            speed_error=g["mean_speed_error"], falls_at_mu_ge_half=g["falls_at_mu_ge_0.5"], robots=g["robots"],
            error_histogram=g["error_histogram"],
        )  # fmt: skip
        per_stage.setdefault((_variant(t), stage_of(t)), {})[t.seed] = row
    summary = {}
    for v in VARIANTS:
        stages = [st for st in STAGE_ORDER if (v, st) in per_stage and (stage is None or st == stage)]
        if not stages:
            continue
        rows = per_stage[(v, stages[-1])]
        keys = [k for k, x in next(iter(rows.values())).items() if isinstance(x, (int, float)) and k != "seed"]
        summary[v] = {
            "env_id": VARIANTS[v],
            "stage": stages[-1],
            "seeds": sorted(rows),
            "mean_and_interval": {k: interval(r[k] for r in rows.values()) for k in keys},
            "per_seed": rows,
        }
    return summary


def median_seed(rows: dict[int, dict], key: str) -> int:
    """The seed whose ``key`` is the median (the lower of the two middle ones for an even count)."""
    order = sorted(rows, key=lambda s: (rows[s][key], s))
    return order[(len(order) - 1) // 2]


def _fmt(m: tuple[float, float, float], digits: int = 2) -> str:
    mean, lo, hi = m
    return f"{mean:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"


def figure8_table(summary: dict) -> str:
    lines = [
        "| variant | seeds | friction loss, on-policy / refit (÷ Passive-SE) | roughness loss, on-policy / refit "
        "(÷ Passive-SE) | torque penalty | foot slip (m/s) | \\|vx − 1\\| (m/s) | falls μ ≥ 0.5 | paper: friction / "
        "roughness / torque |",
        "|" + "---|" * 9,
    ]
    for v in FIGURE8:
        if v not in summary:
            continue
        m, p = summary[v]["mean_and_interval"], PAPER_FIGURE8[v]
        falls = sum(r["falls_at_mu_ge_half"] for r in summary[v]["per_seed"].values())
        robots = sum(r["robots"] for r in summary[v]["per_seed"].values())
        cells = [
            f"`{VARIANTS[v]}` ({summary[v]['stage']})", str(len(summary[v]["seeds"])),
            f"{_fmt(m['on_policy_friction_loss_ratio'])} / {_fmt(m['refit_friction_loss_ratio'])}",
            f"{_fmt(m['on_policy_roughness_loss_ratio'])} / {_fmt(m['refit_roughness_loss_ratio'])}",
            _fmt(m["torque_penalty"]), _fmt(m["foot_slip_speed"], 3), _fmt(m["speed_error"], 3),
            f"{falls} of {robots}",
            f"{p['friction_loss']:.2f} / {p['roughness_loss']:.2f} / {p['torque_penalty']:.2f}",
        ]  # fmt: skip
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def figure5_table(summary: dict) -> str:
    lines = [
        "| variant | seeds | \\|vx − 1\\| (m/s) | friction loss on-policy (abs.) | friction loss refit (abs.) "
        "| roughness loss on-policy (abs.) |",
        "|" + "---|" * 6,
    ]
    for v in FIGURE5:
        if v in summary:
            m = summary[v]["mean_and_interval"]
            cells = [f"`{VARIANTS[v]}` ({summary[v]['stage']})", str(len(summary[v]["seeds"])),
                     _fmt(m["speed_error"], 3),
                     _fmt(m["on_policy_friction_loss"], 3), _fmt(m["refit_friction_loss"], 3),
                     _fmt(m["on_policy_roughness_loss"], 3)]  # fmt: skip
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def plot_figure5(summary: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from asmp_envs.estimation.metrics import HIST_EDGES

    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    for v in FIGURE5:
        if v not in summary:
            continue
        curves = [r["curve"] for r in summary[v]["per_seed"].values()]
        n = min(len(c) for c in curves)
        if n:
            steps = np.array([r["timesteps"] for r in curves[0][:n]]) / 1e6
            for k, key in enumerate(("mean_speed_error", "check_mse_friction")):
                cells = [interval(c[i].get(key, np.nan) for c in curves) for i in range(n)]
                mean, lo, hi = (np.array(x) for x in zip(*cells, strict=True))
                ax[k].plot(steps, mean, "o-", ms=3, label=v)
                ax[k].fill_between(steps, lo, hi, alpha=0.25)
        edges = HIST_EDGES["friction"]
        hists = [np.asarray(r["error_histogram"]["friction"], float) for r in summary[v]["per_seed"].values()]
        density = np.mean([h / max(h.sum(), 1) for h in hists], axis=0)
        ax[2].plot((edges[:-1] + edges[1:]) / 2, density, label=v)
    ax[0].axhline(0.2, ls="--", c="k", lw=0.8)
    ax[0].set(xlabel="env steps (M)", ylabel="|vx − 1| (m/s), held-out robots", title="task performance")
    ax[1].set(xlabel="env steps (M)", ylabel="friction estimate MSE, held-out robots", title="estimate quality")
    ax[2].set(xlabel="μ̂ − μ (constant-μ grid, on-policy)", ylabel="fraction", title="error at the end")
    for a in ax:
        a.legend()
    fig.suptitle("mean and bootstrap 95 % interval over seeds; the base stage is shared by Passive and Active")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def figures(runs: list[Trial], out: Path = OUT) -> dict:
    summary = summarise(runs)
    out.mkdir(parents=True, exist_ok=True)
    by_stage = {st: summarise(runs, st) for st in STAGE_ORDER}
    (out / "paper.json").write_text(json.dumps({**summary, "by_stage": by_stage}, indent=1) + "\n")
    tables = "## Figure 5\n\n" + figure5_table(summary) + "\n\n## Figure 8\n\n" + figure8_table(summary) + "\n"
    (out / "tables.md").write_text(tables)
    plot_figure5(summary, out / "figure5.png")
    print(tables)
    return summary


def loading_files(env: str) -> list[str]:
    """What loading a run folder needs, relative to it."""
    return [f"{env}.zip", "estimator.pt", *(f"{env}/{name}" for name in ("vecnormalize.pkl", "config.yml", "args.yml"))]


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


def agents(runs: list[Trial], dest: Path = AGENTS, quick: bool = False, variants: tuple[str, ...] = ()) -> dict:
    """The median seed of every variant (by the loss it is meant to improve), packaged; a table.
    ``variants``: package only these, keeping the others' entries of ``agents.json``."""
    summary = summarise(runs)
    known = dest / "agents.json"
    chosen = json.loads(known.read_text()) if variants and known.is_file() else {}
    for v in VARIANTS:
        if v not in summary or (variants and v not in variants):
            continue
        key = "on_policy_" + MAIN_LOSS.get(v, "friction_loss")
        seed = median_seed(summary[v]["per_seed"], key)
        stage = summary[v]["stage"]
        name = f"{v}_s{seed}" if stage == "branch" else f"{v}_{stage}_s{seed}"
        trial = resolved(next(t for t in branches(runs) if t.name == name), runs)  # the command as it ran
        folder = package_agent(trial, dest, quick=quick)
        chosen[v] = {"folder": str(folder.relative_to(dest)), "seed": seed, "by": key, "seeds": summary[v]["seeds"],
                     "stage": stage}  # fmt: skip
        chosen[v]["scores"] = {k: summary[v]["per_seed"][seed][k] for k in (key, "speed_error", "torque_penalty")}
        chain = [trial]
        while (source := base_of(chain[0], runs)) is not None:
            chain.insert(0, resolved(source, runs))
        chosen[v]["base_command"] = "python " + shlex.join(chain[0].command())
        chosen[v]["commands"] = ["python " + shlex.join(t.command()) for t in chain[1:]]
        chosen[v]["command"] = chosen[v]["commands"][-1]
    (dest / "agents.json").write_text(json.dumps(chosen, indent=1) + "\n")
    write_agents_readme(chosen, dest)
    return chosen


def relink(runs: list[Trial], dest: Path = AGENTS) -> None:
    """Point the shipped agents' loading files at their kept runs again (``agents`` does it when it
    packages; this mends folders that hold copies)."""
    for v, entry in json.loads((dest / "agents.json").read_text()).items():
        stage = entry.get("stage", "branch")
        name = f"{v}_s{entry['seed']}" if stage == "branch" else f"{v}_{stage}_s{entry['seed']}"
        trial = next(t for t in runs if t.name == name)
        link_loading_files(kept(trial), dest / entry["folder"], trial.env)
        print(f"{entry['folder']}: linked to {shown_path(kept(trial))}")


BEGIN, END = "<!-- agents: benchmarks/asmp_paper.py agents -->", "<!-- end agents -->"


def agents_table(chosen: dict, dest: Path) -> str:
    lines = [
        "| agent | median seed of | chosen by | \\|vx − 1\\| at 0.5 / 1.0 / 1.5 m/s, falls (64 robots) "
        "| how it was trained |",
        "|---|---|---|---|---|",
    ]
    for entry in chosen.values():
        ev = json.loads((dest / entry["folder"] / "evaluation" / "evaluation.json").read_text())
        tracking = " / ".join(f"{c['mean_speed_error']:.3f}" for c in ev["commands"])
        falls = sum(c["falls"] for c in ev["commands"])
        score = entry["scores"][entry["by"]]
        cells = [
            f"`{entry['folder']}`", f"seeds {', '.join(map(str, entry['seeds']))}: seed {entry['seed']}",
            f"{entry['by']} {score:.3f}", f"{tracking}, {falls} falls",
            f"`{entry['base_command']}`, then "
            + ", then ".join(f"`{c}`" for c in entry.get("commands", [entry["command"]])),
        ]  # fmt: skip
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def write_agents_readme(chosen: dict, dest: Path) -> None:
    """The table between the markers of ``<dest>/README.md`` (appended if they are missing)."""
    path = dest / "README.md"
    text = path.read_text() if path.is_file() else "# Trained agents\n"
    block = f"{BEGIN}\n{agents_table(chosen, dest)}\n{END}"
    if BEGIN in text and END in text:
        text = text[: text.index(BEGIN)] + block + text[text.index(END) + len(END) :]
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    path.write_text(text)


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("action", choices=["run", "figures", "agents", "relink", "list"])
    p.add_argument("--seeds", type=int, nargs="+", default=list(SEEDS), help="in the order they train")
    p.add_argument("--staged", nargs="+", default=list(STAGED), choices=STAGED,
                   help="the variants whose branches are staged (default: all four)")  # fmt: skip
    p.add_argument("--variants", nargs="+", choices=list(VARIANTS), default=None,
                   help="agents: package only these variants (the others' entries are kept)")  # fmt: skip
    args = p.parse_args(argv)
    runs = plan(seeds=args.seeds, staged=tuple(args.staged))
    if args.action == "list":
        for t in runs:
            print(f"{t.name}: python {shlex.join(resolved(t, runs).command())}")
    elif args.action == "run":
        run(runs)
        figures(plan())
    elif args.action == "figures":
        figures(runs)
    elif args.action == "relink":
        relink(runs)
    else:
        print(json.dumps(agents(runs, variants=tuple(args.variants or ())), indent=1))


if __name__ == "__main__":
    main()
