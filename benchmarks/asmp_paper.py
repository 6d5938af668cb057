"""The paper's estimation results with seeds (Figure 5, Figure 8's table) and the agents we ship.

    python benchmarks/asmp_paper.py run                 # the whole queue, seed by seed; resumable
    python benchmarks/asmp_paper.py run --seeds 1       # one seed's runs
    python benchmarks/asmp_paper.py figures             # figure5.png, figure8.md / paper.json from what finished
    python benchmarks/asmp_paper.py agents              # the median seed of every variant into trained_agents/
    python benchmarks/asmp_paper.py agents --variants passive active   # only these; the others' entries kept
    python benchmarks/asmp_paper.py cards               # each shipped agent's README.md card, from agents.json
    python benchmarks/asmp_paper.py list                # every run and its command
    python benchmarks/asmp_paper.py run --seeds 1 0 --staged passive active   # seeds in this order, two staged

The schedule is data, ``benchmarks/trials/paper.yml``; ``zoo.experiments`` trains, scores and keeps
its runs. The committed recipe (``benchmarks/results/asmp/recipe/README.md``): a base run trained from
scratch with the paper's reward on tiles for ``BASE_STEPS``, then every variant trained
``BRANCH_STEPS`` more from it with one μ per robot and episode (``friction_source='robot'``),
the Active variants with estimation-reward weight ``ESTIMATION_WEIGHT``, every run with the
privileged critic (``CRITIC``: the value function also sees the true terrain). Passive-SE, Active-SE,
Active-Roughness and Active-Joint all branch from the same Passive-SE base of their seed (the
variants differ only by the reward, so the comparison is of the reward); No-SE, whose policy does
not see the estimate, has its own base. Every run checks itself on held-out robots every
``CHECK_EVERY`` env steps (``zoo.train --walk-checks``: Figure 5's curves), and every branch is
scored by ``zoo.evaluate_estimation`` (Figure 5's histograms, Figure 8's table). Then the staged
variants' branches go through ``STAGES`` (``zoo.train --stage``), both partners alike, and the
tables, figures and agents use each variant's last stage. One seed is two bases and five branches,
about 45M env steps (2 h on a 2-core CPU), and 14M more for the stages of each staged variant.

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
import dataclasses
import json
import shlex
from pathlib import Path
from typing import NamedTuple

import numpy as np
import yaml

from asmp_envs.commands import shown_path
from zoo.experiments import (
    ROOT,
    Trial,
    base_of,
    branches,
    chain_steps,
    is_base,
    is_kept,
    kept,
    link_loading_files,
    package_agent,
    resolved,
    run,
    stage_tag,
)

SCHEDULE_FILE = ROOT / "benchmarks" / "trials" / "paper.yml"
SCHEDULE = yaml.safe_load(SCHEDULE_FILE.read_text())  # the queue as data; its comments say why
OUT = ROOT / SCHEDULE["out"]
LOGS = Path(SCHEDULE["logs"])
AGENTS = ROOT / SCHEDULE["agents"]
SEEDS = tuple(SCHEDULE["seeds"])
BASE_STEPS = int(SCHEDULE["base_steps"])
BRANCH_STEPS = int(SCHEDULE["branch_steps"])
CHECK_EVERY = int(SCHEDULE["check_every"])
ESTIMATION_WEIGHT = float(SCHEDULE["estimation_weight"])
CRITIC, *_ = SCHEDULE["env_kwargs"]
ROBOT_MU, *_ = SCHEDULE["branch_env_kwargs"]


class Stage(NamedTuple):
    tag: str
    stage: str  # zoo.train --stage
    steps: int  # env steps
    env_kwargs: tuple[str, ...] = ()  # what the stage adds: they carry on to the stages after it
    deterministic_rollouts: bool = False  # zoo.train --deterministic-rollouts (an estimator stage only)
    estimator_lr_schedule: str | None = None  # zoo.train --estimator-lr-schedule (None: the config's)
    drop_env_kwargs: tuple[str, ...] = ()  # keys of the carried kwargs this stage and those after it go without
    scored: bool | None = None  # None: a policy stage and the last stage are scored (see plan)
    params: tuple[str, ...] = ()  # zoo.train -params for this stage only (after the queue's own)


def _stage(spec: dict) -> Stage:
    """One stage of ``paper.yml``'s ``stages``."""
    unknown = set(spec) - set(Stage._fields)
    if unknown:
        raise ValueError(f"{SCHEDULE_FILE}: stage {spec.get('tag')}: unknown keys {sorted(unknown)}")
    scored = spec.get("scored")
    if scored is not None and not isinstance(scored, bool):
        raise ValueError(f"{SCHEDULE_FILE}: stage {spec['tag']}: scored is true, false or absent, not {scored!r}")
    return Stage(spec["tag"], spec["stage"], int(spec["steps"]), tuple(spec.get("env_kwargs", ())),
                 bool(spec.get("deterministic_rollouts")), spec.get("estimator_lr_schedule"),
                 tuple(spec.get("drop_env_kwargs", ())), scored, tuple(spec.get("params", ())))  # fmt: skip


STAGES = tuple(_stage(spec) for spec in SCHEDULE["stages"])
STAGED = tuple(SCHEDULE["staged"])  # No-SE's policy never reads the estimate: not staged
STAGE_SCORED_SEEDS = tuple(SCHEDULE["stage_scored_seeds"])
VARIANTS = dict(SCHEDULE["variants"])  # label -> env id
FIGURE5 = ("nose", "passive", "active")
FIGURE8 = ("passive", "active", "active_roughness", "active_joint")
PAPER_FIGURE8 = SCHEDULE["paper_figure8"]
MAIN_LOSS = dict(SCHEDULE["main_loss"])  # the loss a variant is meant to improve (the median seed is chosen by it)


def plan(
    seeds=SEEDS,
    base_steps: int = BASE_STEPS,
    branch_steps: int = BRANCH_STEPS,
    check_every: int = CHECK_EVERY,
    logs: Path = LOGS,
    out: Path = OUT,
    env_kwargs: tuple[str, ...] = (),
    params: tuple[str, ...] = (),
    stages: tuple[Stage | tuple, ...] = STAGES,
    staged: tuple[str, ...] = STAGED,
    scored_seeds: tuple[int, ...] = STAGE_SCORED_SEEDS,
) -> list[Trial]:
    """Every run in the order it trains: per seed, the Passive-SE base, its four branches, then
    No-SE's base and branch; then the stages of ``staged`` variants' branches, seed by seed
    (``stages``: ``Stage`` tuples, ``STAGES`` unless given; the
    policy stages and the last stage are scored on every seed, the other estimator stages on
    ``scored_seeds`` only). ``env_kwargs`` / ``params`` go to every run
    (the tests shrink it)."""
    runs, stage_runs = [], []
    common = dict(logs=logs, out=out, walk_checks=check_every, params=params)
    env_kwargs = (*env_kwargs, CRITIC)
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
            for i, spec in enumerate(Stage(*st) for st in stages):
                tag, stage, n, stage_kwargs, deterministic, lr_schedule, drop, scored, stage_params = spec
                # a policy stage ends a fit / fine-tune pair; the last stage is what a variant ends as
                if scored is None:
                    scored = stage == "policy" or i == len(stages) - 1 or s in scored_seeds
                # a stage is the run before it, continued: same env, seed and kwargs, less those it drops
                carried = tuple(k for k in branch.env_kwargs if k.split(":", 1)[0] not in drop)
                branch = dataclasses.replace(
                    branch, name=f"{v}_{tag}_s{s}", partner=f"passive_{tag}_s{s}", steps=n,
                    env_kwargs=(*carried, *stage_kwargs), params=(*params, *stage_params),
                    warm_start=str(branch.log_folder), stage=stage, deterministic_rollouts=deterministic,
                    estimator_lr_schedule=lr_schedule, before=before,
                    what=f"{branch.name}, then {STAGE_WHAT[stage]}{', acting deterministically' * deterministic}"
                    f"{', its step size decayed to 0' * (lr_schedule == 'linear')}"
                    f"{''.join(f', {k}' for k in (*stage_kwargs, *stage_params))}"
                    f"{', without ' + ', '.join(drop) if drop else ''}",
                    scored=scored,
                )  # fmt: skip
                stage_runs.append(branch)
                before = f"{before}, +{n / 1e6:g}M {branch.name}"
    return runs + stage_runs


STAGE_WHAT = {"estimator": "the policy frozen while the estimator learns", "policy": "the estimator frozen while the "
              "policy fine-tunes"}  # fmt: skip


def stage_of(trial: Trial) -> str:
    """``branch`` or a tag of ``STAGES``."""
    return stage_tag(trial.name, (tag for tag, *_ in STAGES)) or "branch"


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
    own = "base" if is_base(trial) else stage_of(trial)
    if base is None:
        return [dict(r, stage=own) for r in _checks(folder)]
    before = curve(base, runs)
    offset = chain_steps(base, runs)
    return before + [dict(r, stage=own, timesteps=r["timesteps"] + offset) for r in _checks(folder)]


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
        "(÷ Passive-SE) | torque penalty | foot slip (m/s) | \\|vx − 1\\| (m/s) | falls μ ≥ 0.5 (per seed) | "
        "paper: friction / roughness / torque |",
        "|" + "---|" * 9,
    ]
    for v in FIGURE8:
        if v not in summary:
            continue
        m, p = summary[v]["mean_and_interval"], PAPER_FIGURE8[v]
        per_seed = [summary[v]["per_seed"][seed] for seed in sorted(summary[v]["per_seed"])]
        falls = sum(r["falls_at_mu_ge_half"] for r in per_seed)
        robots = sum(r["robots"] for r in per_seed)
        by_seed = " / ".join(str(r["falls_at_mu_ge_half"]) for r in per_seed)  # the goal is per seed
        cells = [
            f"`{VARIANTS[v]}` ({summary[v]['stage']})", str(len(summary[v]["seeds"])),
            f"{_fmt(m['on_policy_friction_loss_ratio'])} / {_fmt(m['refit_friction_loss_ratio'])}",
            f"{_fmt(m['on_policy_roughness_loss_ratio'])} / {_fmt(m['refit_roughness_loss_ratio'])}",
            _fmt(m["torque_penalty"]), _fmt(m["foot_slip_speed"], 3), _fmt(m["speed_error"], 3),
            f"{falls} of {robots} ({by_seed})",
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
        row = summary[v]["per_seed"][seed]
        chosen[v]["scores"] = {k: row[k] for k in (key, *CARD_SCORES) if k in row}
        chosen[v]["steps"] = row["steps"]
        chosen[v]["run"] = row["run"]
        chain = [trial]
        while (source := base_of(chain[0], runs)) is not None:
            chain.insert(0, resolved(source, runs))
        chosen[v]["base_command"] = "python " + shlex.join(chain[0].command())
        chosen[v]["commands"] = ["python " + shlex.join(t.command()) for t in chain[1:]]
        chosen[v]["command"] = chosen[v]["commands"][-1]
    (dest / "agents.json").write_text(json.dumps(chosen, indent=1) + "\n")
    write_agents_readme(chosen, dest)
    for v, entry in chosen.items():
        write_card(v, entry, dest)
    return chosen


# what an agent's card reports from its seed's grid scoring (zoo.evaluate_estimation, benchmarks/results/asmp/paper/)
CARD_SCORES = ("on_policy_friction_loss", "on_policy_friction_loss_ratio", "refit_friction_loss",
               "refit_friction_loss_ratio", "on_policy_roughness_loss", "on_policy_roughness_loss_ratio",
               "speed_error", "torque_penalty", "falls_at_mu_ge_half", "robots")  # fmt: skip


def write_card(variant: str, entry: dict, dest: Path) -> Path:
    """``<agent folder>/README.md``: what the agent is, how to load it, the commands that trained it,
    its grid scores and its held-out evaluation, all from ``agents.json`` and ``evaluation.json``."""
    folder = dest / entry["folder"]
    env_id = VARIANTS[variant]
    ev = json.loads((folder / "evaluation" / "evaluation.json").read_text())
    scores = entry["scores"]
    shown = shown_path(folder)  # relative to the repository when it is inside it
    lines = [
        f"# `{env_id}`, seed {entry['seed']}",
        "",
        f"The median seed of seeds {', '.join(map(str, entry['seeds']))} of the paper queue's `{env_id}` "
        f"(`benchmarks/asmp_paper.py agents`), chosen by `{entry['by']}` (the loss this variant is meant "
        f"to improve), not the best seed; stage: {entry.get('stage', 'branch')}"
        + (f", {entry['steps']:,} env steps in all." if "steps" in entry else "."),
        "",
        "    from asmp_envs.agents import load_agent",
        f'    agent = load_agent("{shown}")',
        f"    python -m zoo.enjoy {shown} --command 1.0 0 0",
        "",
        "The model zip and `vecnormalize.pkl` are pickles (as in Stable-Baselines3): load only a folder you",
        "trust as you would its code. `estimator.pt` loads with `torch.load(weights_only=True)`."
        + (f" The loading files are links to the kept run `{entry['run']}`." if "run" in entry else ""),
        "",
        "## How it was trained",
        "",
        *(f"{i}. `{c}`" for i, c in enumerate([entry["base_command"], *entry.get("commands", [entry["command"]])], 1)),
        "",
        "## Grid scores (`benchmarks/results/asmp/paper/`, `zoo.evaluate_estimation`)",
        "",
        "Constant worlds μ × roughness at 1 m/s. Friction loss: mean squared error of the μ estimate;",
        "roughness loss: of the roughness in units of 2 cm. Ratios divide by the same seed's Passive-SE at",
        "the same stage; the refit is a fresh estimator fitted on this agent's behaviour.",
        "",
        "| measure | value |",
        "|---|---|",
        *(f"| {k} | {scores[k]:.3f} |" if isinstance(scores[k], float) else f"| {k} | {scores[k]} |" for k in scores),
        "",
        f"## Held-out evaluation (`evaluation/`, `python -m zoo.evaluate {shown} --commands 0.5 1.0 1.5`)",
        "",
        f"{ev['commands'][0]['num_robots']} robots on world {ev['world_seed']}, {ev['commands'][0]['seconds']:g} s, "
        "μ in [0.25, 3.0]; the video is `videos/`.",
        "",
        "| command vx (m/s) | \\|vx − command\\| (m/s) | falls | estimator R² friction / roughness |",
        "|---|---|---|---|",
    ]
    for c in ev["commands"]:
        m = c.get("estimator_metrics", {})
        r2 = f"{m.get('r2_friction', float('nan')):.2f} / {m.get('r2_roughness', float('nan')):.2f}"
        lines.append(f"| {c.get('command', ['?'])[0]} | {c['mean_speed_error']:.3f} | {c['falls']} | {r2} |")
    path = folder / "README.md"
    path.write_text("\n".join(lines) + "\n")
    return path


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
    p.add_argument("action", choices=["run", "figures", "agents", "relink", "cards", "list"])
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
    elif args.action == "cards":  # the shipped agents' cards again, from agents.json (agents writes them)
        for v, entry in json.loads((AGENTS / "agents.json").read_text()).items():
            print(write_card(v, entry, AGENTS))
    else:
        print(json.dumps(agents(runs, variants=tuple(args.variants or ())), indent=1))


if __name__ == "__main__":
    main()
