"""Active-SE recipe trials: train each trial with ``zoo.train``, score it with ``zoo.evaluate_estimation``.

    python benchmarks/asmp_recipe.py run passive_robot active_robot   # train, evaluate and keep, in order
    python benchmarks/asmp_recipe.py table                            # the markdown trial table
    python benchmarks/asmp_recipe.py list                             # the trials and their commands

The trials are data, ``benchmarks/trials/recipe.yml`` (run by ``zoo.experiments``). Every trial is
one seed (0 unless its name ends in another), a fixed number of env steps, and names the Passive-SE
trial it is compared with (the same recipe without the estimation reward): the loss ratios are Active-SE's
over that partner's, on the on-policy measure (the policy's own concurrent estimator) and the
data-informativeness measure (a fresh estimator refitted on the frozen policy's data), both on the
constant-μ grid of ``asmp_envs.estimation.evaluation``. The ``setup_*`` rows are the from-scratch
10M-step runs of ``benchmarks/results/asmp/setup/`` (their evaluation files are read from there).

Resumable: a trial whose final model exists is not trained again, one whose evaluation file exists
is not evaluated again, and an interrupted training resumes from its newest checkpoint. A finished
trial is kept in ``benchmarks/results/asmp/recipe/runs/<name>/`` (committed: the log folders may not
outlive a session), and a trial that warm-starts from a kept one starts from there. Training
minutes and steps go to ``benchmarks/results/asmp/recipe/trials.json``.

A trial compared with a run of the paper queue (``paper/<run>``) keeps that partner's grid scores as
they were when it was scored (``estimation/partners/<trial>.json``): the queue replaces its scoring
files when a stage is run again, and the table's ratios would otherwise change under the row.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import shlex
from pathlib import Path

import yaml

from zoo.experiments import ROOT, load_trials, run, stage_tag, trials_log

OUT = ROOT / "benchmarks" / "results" / "asmp" / "recipe"
SETUP = ROOT / "benchmarks" / "results" / "asmp" / "setup" / "estimation"
PAPER_RUNS = Path("benchmarks/results/asmp/paper/runs")  # kept runs of benchmarks/asmp_paper.py
TRIALS_FILE = ROOT / "benchmarks" / "trials" / "recipe.yml"
TRIALS = load_trials(TRIALS_FILE)


# The from-scratch runs of the setup issue, 10M steps each, tiles, weight −0.3 (label -> partner).
SETUP_ROWS = {
    "active": ("passive", "Active-SE from scratch, 10M, tiles, weight −0.3"),
    "active_critic": ("passive_critic", "privileged critic, Active-SE from scratch, 10M, tiles"),
    "active_history": ("passive_history", "policy sees 30 observations, Active-SE from scratch, 10M, tiles"),
}


PINNED = OUT / "estimation" / "partners"


def paper_scoring(partner: str) -> Path:
    """The scoring file of a run of benchmarks/asmp_paper.py, named ``paper/<run>``."""
    return ROOT / PAPER_RUNS.parent / "estimation" / f"{partner.removeprefix('paper/')}.json"


def grid_scores(scoring: dict) -> dict:
    """The grid's numbers a row divides by: every scalar of the on-policy and the refit grid score."""
    return {
        measure: {"grid": {k: v for k, v in scoring[measure]["grid"].items() if isinstance(v, (int, float))}}
        for measure in ("on_policy", "refit")
    }


def pin_partner(trial: str, partner: str) -> Path | None:
    """Keep a ``paper/*`` partner's grid scores beside ``trial``'s scoring, once (the first time both
    exist): what the trial was compared with when it was scored."""
    pinned, source = PINNED / f"{trial}.json", paper_scoring(partner)
    if pinned.is_file() or not (OUT / "estimation" / f"{trial}.json").is_file() or not source.is_file():
        return None
    text = source.read_text()
    record = {
        "partner": partner,
        "source": source.relative_to(ROOT).as_posix(),
        "source_sha256": hashlib.sha256(text.encode()).hexdigest(),
        **grid_scores(json.loads(text)),
    }
    PINNED.mkdir(parents=True, exist_ok=True)
    pinned.write_text(json.dumps(record, indent=1) + "\n")
    return pinned


def _row(name: str, label: str, partner: str, what: str, folder: Path, steps: str, minutes: str) -> str | None:
    path, ref_path = folder / f"{label}.json", folder / f"{partner}.json"
    if partner.startswith("paper/"):  # a run of benchmarks/asmp_paper.py, as it was when the trial was scored
        pinned = PINNED / f"{label}.json"
        ref_path = pinned if pinned.is_file() else paper_scoring(partner)
    if not path.is_file() or not ref_path.is_file():
        return None
    r, ref = json.loads(path.read_text()), json.loads(ref_path.read_text())
    g, rg = r["on_policy"]["grid"], ref["on_policy"]["grid"]
    on = g["friction_loss"] / rg["friction_loss"]
    refit = r["refit"]["grid"]["friction_loss"] / ref["refit"]["grid"]["friction_loss"]
    cells = [
        f"`{name}`", what, partner, steps, minutes,
        f"{on:.2f} ({g['friction_loss']:.3f})", f"{refit:.2f} ({r['refit']['grid']['friction_loss']:.3f})",
        f"{g['spearman_mu']:.2f} / {r['refit']['grid']['spearman_mu']:.2f}",
        f"{g['mean_speed_error']:.3f}", f"{g['falls_at_mu_ge_0.5']} of {g['robots']}",
        f"{g['torque_penalty'] / rg['torque_penalty']:.2f}",
        f"{g['foot_slip_speed']:.3f} ({rg['foot_slip_speed']:.3f})",
    ]  # fmt: skip
    return "| " + " | ".join(cells) + " |"


def table() -> str:
    lines = [
        "| trial | what | compared with | env steps | train min | friction loss on-policy, ratio (abs.) "
        "| friction loss refit, ratio (abs.) | ρ(μ̂, μ) on-policy / refit | \\|vx − 1\\| (m/s) | falls μ ≥ 0.5 "
        "| torque ratio | foot slip m/s (partner) |",
        "|" + "---|" * 12,
    ]
    log = trials_log(OUT)
    for label, (partner, what) in SETUP_ROWS.items():
        row = _row(f"setup/{label}", label, partner, what, SETUP, "10M", "see setup")
        if row:
            lines.append(row)
    # The seeded runs of benchmarks/asmp_paper.py use the recipe on a base trained from scratch with the critic.
    paper = ROOT / PAPER_RUNS.parent
    paper_log = trials_log(paper)
    schedule = yaml.safe_load((ROOT / "benchmarks" / "trials" / "paper.yml").read_text())
    stage_tags = [s["tag"] for s in schedule["stages"]]
    for path in sorted((paper / "estimation").glob("*_s[0-9]*.json")):
        label, seed = path.stem, path.stem.rsplit("_s", 1)[1]
        # a recipe trial under its own name, or a queue stage linked to one (runs/<label> is a link to
        # recipe/runs/<trial>, the scoring a copy of the trial's): its own row below
        if label in TRIALS or (paper / "runs" / label).is_symlink():
            continue
        tag = stage_tag(label, stage_tags)  # a stage: its partner's same stage
        partner = f"passive_{tag}_s{seed}" if tag else f"passive_s{seed}"
        e = paper_log.get(label, {})
        minutes = f"{e['train_minutes']:.0f}" if "train_minutes" in e else "–"
        what = f"the paper queue, seed {seed}: {e.get('what', '')}"
        steps = f"5M (+10M base_s{seed})"
        if tag:
            steps = f"{e.get('steps', 0) / 1e6:g}M, stage {tag} (after the 5M branch of base_s{seed})"
        row = _row(f"paper/{label}", label, partner, what, path.parent, steps, minutes)
        if row and not label.startswith("nose"):  # No-SE has no estimator of its own to compare
            lines.append(row)
    for t in TRIALS.values():
        e = log.get(t.name, {})
        steps = f"{t.steps / 1e6:g}M" + (f" ({t.before})" if t.warm_start else "")
        minutes = f"{e['train_minutes']:.0f}" if "train_minutes" in e else "–"
        row = _row(t.name, t.name, t.partner, t.what, OUT / "estimation", steps, minutes)
        if row:
            lines.append(row)
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("action", choices=["run", "table", "list"])
    p.add_argument("trials", nargs="*")
    args = p.parse_args(argv)
    unknown = [t for t in args.trials if t not in TRIALS]
    if unknown:
        p.error(f"unknown trials {unknown}; known: {', '.join(TRIALS)}")
    if args.action == "list":
        for t in TRIALS.values():
            print(f"{t.name}: {t.what}\n    python {shlex.join(t.command())}")
    elif args.action == "table":
        print(table())
    else:
        run([TRIALS[name] for name in args.trials], among=list(TRIALS.values()))
        for name in args.trials:
            if TRIALS[name].partner.startswith("paper/"):
                pin_partner(name, TRIALS[name].partner)
        print(table())


if __name__ == "__main__":
    main()
