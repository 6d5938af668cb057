"""The driver of the paper's seeded results (benchmarks/asmp_paper.py) on a tiny schedule."""

import importlib.util
import json
import shlex
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest
import torch

from tests.conftest import TINY_KWARGS, TINY_PARAMS
from zoo import experiments

ROOT = Path(__file__).resolve().parent.parent


def _driver(name: str):
    """A driver script of benchmarks/ as a module (they are scripts, not a package)."""
    spec = importlib.util.spec_from_file_location(name, ROOT / "benchmarks" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


asmp_paper = _driver("asmp_paper")
asmp_recipe = _driver("asmp_recipe")


# the tiny queue's stages: the redraw pair of the schedule, shortened (a stage's env kwargs carry on to the next)
TINY_STAGES = (
    ("redraw", "estimator", 256, ("friction_redraw_s:2.0",), True),
    ("redraw_staged", "policy", 512, (), False),
)
TINY_EVAL = ("--frictions", "0.5", "2.0", "--roughness", "0", "--robots", "4", "--seconds", "2", "--no-tiled",
             "--refit-max-epochs", "2")  # fmt: skip


def test_listed_trial_commands_paste_into_a_shell_as_the_arguments_they_run(capsys):
    asmp_recipe.main(["list"])
    printed = [line.strip() for line in capsys.readouterr().out.splitlines() if line.startswith("    python ")]
    trials = list(asmp_recipe.TRIALS.values())
    assert len(printed) == len(trials)
    for line, t in zip(printed, trials, strict=True):
        assert shlex.split(line) == ["python", *t.command()]  # -params with spaces and quotes survive


def test_median_seed_is_the_middle_one_not_the_best():
    rows = {0: {"loss": 0.3}, 1: {"loss": 0.1}, 2: {"loss": 0.2}}
    assert asmp_paper.median_seed(rows, "loss") == 2
    assert asmp_paper.median_seed({0: {"loss": 0.3}, 1: {"loss": 0.1}}, "loss") == 1  # the lower middle
    assert asmp_paper.median_seed({4: {"loss": 1.0}}, "loss") == 4


def test_the_plan_branches_every_variant_from_its_seeds_base():
    runs = asmp_paper.plan(seeds=(0, 1))
    names = [t.name for t in runs]
    assert names[:7] == ["passive_base_s0", "passive_s0", "active_s0", "active_roughness_s0", "active_joint_s0",
                         "nose_base_s0", "nose_s0"]  # fmt: skip
    for t in runs:
        assert asmp_paper.CRITIC in t.env_kwargs
        assert f"--walk-checks {asmp_paper.CHECK_EVERY}" in " ".join(t.command())
        if "_base_" in t.name:
            assert t.warm_start is None and t.steps == asmp_paper.BASE_STEPS
            continue
        assert "friction_source:'robot'" in t.env_kwargs
        assert any(k.startswith("reward_scale") for k in t.env_kwargs) == t.name.startswith("active")
        stage = asmp_paper.stage_of(t)
        if stage == "branch":
            base = "nose_base" if t.name.startswith("nose") else "passive_base"
            assert t.warm_start.endswith(f"{base}_s{t.seed}") and t.partner == f"passive_s{t.seed}"
            assert t.stage is None
            continue
        # a stage starts from the stage before it (or the branch) and is compared with Passive-SE's same stage
        variant = asmp_paper._variant(t)
        assert variant in asmp_paper.STAGED and t.partner == f"passive_{stage}_s{t.seed}"
        tags = [tag for tag, *_ in asmp_paper.STAGES]
        before = f"{variant}_s{t.seed}" if stage == tags[0] else f"{variant}_{tags[tags.index(stage) - 1]}_s{t.seed}"
        assert asmp_paper.base_of(t, runs).name == before
        assert t.stage == {tag: zoo_stage for tag, zoo_stage, *_ in asmp_paper.STAGES}[stage]
        assert f"--stage {t.stage}" in " ".join(t.command())
        spec = {st.tag: st for st in asmp_paper.STAGES}[stage]
        assert t.deterministic_rollouts == spec.deterministic_rollouts == ("--deterministic-rollouts" in t.command())
        schedule = " ".join(t.command()).partition("--estimator-lr-schedule ")[2].split(" ")[0] or None
        assert t.estimator_lr_schedule == spec.estimator_lr_schedule == schedule
        # a stage goes without the kwargs it drops, unless it sets them again; a stage may opt out of scoring
        keys = {k.split(":", 1)[0] for k in t.env_kwargs}
        assert not (set(spec.drop_env_kwargs) - {k.split(":", 1)[0] for k in spec.env_kwargs}) & keys
        assert spec.scored is None or t.scored == spec.scored
    staged = [t for t in runs if asmp_paper.stage_of(t) != "branch"]
    assert len(staged) == 2 * len(asmp_paper.STAGED) * len(asmp_paper.STAGES)  # every staged variant, both seeds
    assert not any(t.name.startswith("nose") for t in staged)  # No-SE's policy never reads the estimate
    # μ is redrawn within the episode from the redraw stage on, never before it
    redrawn = {t.name.rsplit("_s", 1)[0] for t in runs if "friction_redraw_s:2.0" in t.env_kwargs}
    tags = [tag for tag, *_ in asmp_paper.STAGES]
    assert redrawn == {f"{v}_{tag}" for v in asmp_paper.STAGED for tag in tags[tags.index("redraw") :]}
    assert {asmp_paper.stage_of(t) for t in staged} == {tag for tag, *_ in asmp_paper.STAGES}


def test_a_stage_drops_the_carried_kwargs_it_names_and_may_go_unscored():
    stages = (
        ("detfit", "estimator", 256, ("tile_size:8.0", "command_vx_range:[1.0,1.0]"), True),
        (
            "curriculum",
            "policy",
            512,
            ("terrain_curriculum:True",),
            False,
            None,
            ("tile_size", "command_vx_range"),
            False,
        ),
        ("curriculum_anneal", "estimator", 256, ("tile_size:8.0",), True, "linear", ("terrain_curriculum",)),
    )
    runs = {t.name: t for t in asmp_paper.plan(seeds=(0,), stages=stages, staged=("active",))}
    detfit, curriculum, last = (runs[f"active_{tag}_s0"] for tag in ("detfit", "curriculum", "curriculum_anneal"))
    assert "tile_size:8.0" in detfit.env_kwargs and "command_vx_range:[1.0,1.0]" in detfit.env_kwargs
    assert not any(k.startswith(("tile_size", "command_vx_range")) for k in curriculum.env_kwargs)
    assert "terrain_curriculum:True" in curriculum.env_kwargs and "friction_source:'robot'" in curriculum.env_kwargs
    assert not any(k.startswith("terrain_curriculum") for k in last.env_kwargs)
    assert "tile_size:8.0" in last.env_kwargs and "command_vx_range:[1.0,1.0]" not in last.env_kwargs
    assert not curriculum.scored and last.scored  # a policy stage is scored unless the schedule says not
    assert "without tile_size, command_vx_range" in curriculum.what


def test_a_stages_params_go_to_that_stage_only_after_the_queues_own():
    more_steps = "callback:[{'asmp_envs.estimation.training.EstimatorCallback': {'updates_per_rollout': 128}}]"
    stages = (
        ("anneal", "estimator", 256, (), True, "linear", (), None, (more_steps,)),
        ("staged", "policy", 512),
    )
    runs = {t.name: t for t in asmp_paper.plan(seeds=(0,), stages=stages, staged=("active",), params=("n_steps:16",))}
    anneal, staged = runs["active_anneal_s0"], runs["active_staged_s0"]
    assert anneal.params == ("n_steps:16", more_steps)  # later -params win in the zoo: the stage's over the queue's
    assert anneal.command()[-2:] == ["n_steps:16", more_steps] and more_steps in anneal.what
    assert staged.params == ("n_steps:16",)  # not carried on, unlike env kwargs
    with pytest.raises(ValueError, match="unknown keys"):
        asmp_paper._stage({"tag": "x", "stage": "estimator", "steps": 1, "param": ["n_steps:16"]})


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("paper")
    runs = asmp_paper.plan(seeds=(0,), base_steps=1024, branch_steps=512, check_every=1024, logs=tmp / "logs",
                           out=tmp / "out", env_kwargs=tuple(TINY_KWARGS), params=tuple(TINY_PARAMS),
                           stages=TINY_STAGES, staged=("passive", "active"))  # fmt: skip
    asmp_paper.run(runs, eval_args=TINY_EVAL)
    shutil.rmtree(tmp / "logs")  # log folders may not outlive a session: all below uses the kept runs
    return tmp, runs


@pytest.mark.slow
def test_every_finished_run_is_kept_with_what_loading_needs(tiny):
    from asmp_envs.agents import load_agent

    tmp, runs = tiny
    for t in runs:
        folder = tmp / "out" / "runs" / t.name / "ppo" / f"{t.env}_1"
        if "_base_" in t.name:  # (the tiny branches are shorter than one check)
            assert (folder / "walk_checks.json").is_file()
            assert not (folder / f"{t.env}.zip").exists()  # a base is not shipped
            continue
        # (this is also where every variant is trained through zoo.train's command line)
        for name in (f"{t.env}.zip", f"{t.env}/vecnormalize.pkl", f"{t.env}/config.yml", "estimator.pt"):
            assert (folder / name).is_file(), name
        stage = asmp_paper.stage_of(t)
        assert json.loads((folder / "warm_start.json").read_text())["source_timesteps"] >= (
            1024 if stage == "branch" else 256
        )
        if stage != "branch":  # a stage records what it froze
            assert json.loads((folder / "stage.json").read_text())["stage"] == t.stage
        est = torch.load(folder / "estimator.pt", weights_only=True)
        assert est["optimizer"] is None and est["state_dict"]
        assert load_agent(folder).env_id == t.env  # a run folder as zoo's commands take it
        with zipfile.ZipFile(folder / f"{t.env}.zip") as z:  # the training envs' last observations left out
            assert "_last_obs" not in json.loads(z.read("data")) and "policy.pth" in z.namelist()


@pytest.mark.slow
def test_tiny_queue_trains_evaluates_and_draws_both_figures(tiny, monkeypatch):
    tmp, runs = tiny

    def no_training(trial):
        raise AssertionError(f"{trial.name} trained again")

    monkeypatch.setattr(experiments, "train", no_training)
    asmp_paper.run(runs, eval_args=TINY_EVAL)  # again, without the logs: nothing left to do, nothing retrained
    trials = json.loads((tmp / "out" / "trials.json").read_text())
    assert sorted(trials) == sorted(t.name for t in runs)
    summary = asmp_paper.figures(runs, out=tmp / "out")
    assert set(summary) == set(asmp_paper.VARIANTS)
    # each variant at its last stage: the staged ones after both stages, the others as branched
    assert {v: s["stage"] for v, s in summary.items()} == {
        "nose": "branch", "passive": "redraw_staged", "active": "redraw_staged", "active_roughness": "branch",
        "active_joint": "branch",
    }  # fmt: skip
    assert summary["active"]["per_seed"][0]["steps"] == 1024 + 512 + 256 + 512  # the whole schedule's steps
    passive = summary["passive"]["mean_and_interval"]
    assert passive["on_policy_friction_loss_ratio"][0] == pytest.approx(1.0)
    active = summary["active"]["per_seed"][0]
    assert active["on_policy_friction_loss_ratio"] > 0 and np.isfinite(active["refit_friction_loss_ratio"])
    # the curve: the base's check, then the branch's on the whole schedule's steps
    base_steps = [r["timesteps"] for r in active["curve"] if r["stage"] == "base"]
    assert base_steps and base_steps[0] >= 1024 and "check_mse_friction" in active["curve"][0]
    table = (tmp / "out" / "tables.md").read_text()
    for env_id in asmp_paper.VARIANTS.values():
        assert f"`{env_id}`" in table
    assert "0.47 / 1.06 / -0.87" in table  # the paper's numbers beside ours
    falls, robots = active["falls_at_mu_ge_half"], active["robots"]
    assert f"| {falls} of {robots} ({falls}) |" in table  # the falls of each seed beside their sum
    assert (tmp / "out" / "figure5.png").stat().st_size > 10_000


@pytest.mark.slow
def test_agents_are_packaged_loadable_with_evaluation_and_video(tiny):
    from asmp_envs.agents import load_agent

    tmp, runs = tiny
    chosen = asmp_paper.agents(runs, dest=tmp / "agents", quick=True)
    assert set(chosen) == set(asmp_paper.VARIANTS)
    for v, entry in chosen.items():
        folder = tmp / "agents" / entry["folder"]
        env_id = asmp_paper.VARIANTS[v]
        assert entry["seed"] == 0 and "--warm-start" in entry["command"] and "--walk-checks" in entry["base_command"]
        assert (folder / "evaluation" / "evaluation.json").is_file() and list((folder / "videos").glob("*.mp4"))
        assert list((folder / "evaluation").glob("*.png"))
        agent = load_agent(folder)
        assert agent.env_id == env_id and agent.estimator is not None
        card = (folder / "README.md").read_text()  # the agent's card: what it is, how it was trained, its scores
        assert card.startswith(f"# `{env_id}`, seed 0") and entry["command"] in card and entry["base_command"] in card
        assert f"| {entry['by']} | {entry['scores'][entry['by']]:.3f} |" in card and "| 1.0 |" in card
    assert json.loads((tmp / "agents" / "agents.json").read_text()) == chosen
    readme = (tmp / "agents" / "README.md").read_text()
    assert all(f"`{entry['folder']}`" in readme for entry in chosen.values())
    asmp_paper.agents(runs, dest=tmp / "agents", quick=True)  # again: the table is replaced, not repeated
    assert (tmp / "agents" / "README.md").read_text().count(asmp_paper.BEGIN) == 1


def test_recipe_run_trains_scores_and_keeps_a_trial_from_its_kept_source_and_skips_a_kept_one(tmp_path, monkeypatch):
    queue = tmp_path / "recipe.yml"
    queue.write_text(
        "trials:\n"
        "- {name: first, env: ASMP-Go1-Active-v0, warm_start: null}\n"
        f"- {{name: second, env: ASMP-Go1-Active-v0, warm_start: {tmp_path}/logs/first/ppo/ASMP-Go1-Active-v0_1}}\n"
    )
    trials = experiments.load_trials(queue, logs=tmp_path / "logs", out=tmp_path / "out")
    first = experiments.kept(trials["first"])  # kept by an earlier session: its logs are gone
    first.mkdir(parents=True)
    (first / "ASMP-Go1-Active-v0.zip").write_bytes(b"")
    (tmp_path / "out" / "estimation").mkdir()
    (tmp_path / "out" / "estimation" / "first.json").write_text("{}")
    calls = []
    for step in ("train", "evaluate", "keep"):
        monkeypatch.setattr(experiments, step, lambda t, *a, step=step, **k: calls.append((step, t.name, t.warm_start)))
    monkeypatch.setattr(asmp_recipe, "TRIALS", trials)
    asmp_recipe.main(["run", "first", "second"])
    start = experiments.shown_path(first)  # the kept folder, not the log folder that is gone
    assert calls == [("train", "second", start), ("evaluate", "second", start), ("keep", "second", start)]


def _run_named(arg: str) -> str:
    """The trial a warm start names: a kept folder (``.../runs/<name>/ppo/<env>_1``, through the queue's link
    to a recipe trial) or a log folder (``logs/<queue>/<name>/ppo/<env>_1``)."""
    path = ROOT / arg
    return (path.resolve() if path.exists() else path).parents[1].name


def test_every_queue_run_linked_to_a_recipe_trial_ran_the_queues_command_but_for_its_log_folder():
    # benchmarks/trials/paper.yml links some of the queue's kept runs to recipe trials that trained them: that
    # is honest only while the trial's recorded command is the one the queue would run now
    runs = asmp_paper.plan()
    by_name = {t.name: t for t in runs}
    recipe_log = experiments.trials_log(asmp_recipe.OUT)
    linked = sorted(p for p in (asmp_paper.OUT / "runs").iterdir() if p.is_symlink())
    assert linked, "the queue links no recipe trial: this test checks nothing"

    def comparable(command: list[str]) -> list[str]:
        args = list(command)
        i = args.index("-f")
        del args[i : i + 2]
        i = args.index("--warm-start")
        args[i + 1] = _run_named(args[i + 1])
        return args

    for link in linked:
        trial = link.resolve().name
        assert trial in recipe_log, f"{link.name} links {trial}, which recipe/trials.json does not record"
        queue = ["python", *experiments.resolved(by_name[link.name], runs).command()]
        assert comparable(shlex.split(recipe_log[trial]["command"])) == comparable(queue), link.name


def test_a_trial_is_divided_by_its_paper_partner_as_scored_then_not_as_the_queue_rescored_it(tmp_path, monkeypatch):
    def scoring(loss: float) -> dict:
        grid = {"friction_loss": loss, "spearman_mu": 0.9, "mean_speed_error": 0.05, "falls_at_mu_ge_0.5": 1,
                "robots": 8, "torque_penalty": -1.0, "foot_slip_speed": 0.1, "by_roughness": {"0": {}}}  # fmt: skip
        return {"on_policy": {"grid": grid}, "refit": {"grid": dict(grid, friction_loss=loss / 2)}}

    out = tmp_path / "recipe"
    monkeypatch.setattr(asmp_recipe, "ROOT", tmp_path)
    monkeypatch.setattr(asmp_recipe, "OUT", out)
    monkeypatch.setattr(asmp_recipe, "PINNED", out / "estimation" / "partners")
    partner = tmp_path / asmp_recipe.PAPER_RUNS.parent / "estimation" / "passive_x_s0.json"
    partner.parent.mkdir(parents=True)
    partner.write_text(json.dumps(scoring(0.2)))
    (out / "estimation").mkdir(parents=True)
    assert asmp_recipe.pin_partner("trial", "paper/passive_x_s0") is None  # the trial is not scored yet
    (out / "estimation" / "trial.json").write_text(json.dumps(scoring(0.1)))

    def row() -> list[str]:
        line = asmp_recipe._row("trial", "trial", "paper/passive_x_s0", "", out / "estimation", "1M", "1")
        return [c.strip() for c in line.split("|")]

    assert row()[6:8] == ["0.50 (0.100)", "0.50 (0.050)"]  # not pinned: the partner's file as it is
    pinned = asmp_recipe.pin_partner("trial", "paper/passive_x_s0")
    record = json.loads(pinned.read_text())
    assert record["on_policy"]["grid"]["friction_loss"] == 0.2 and "by_roughness" not in record["on_policy"]["grid"]
    partner.write_text(json.dumps(scoring(0.4)))  # the queue runs that stage again
    assert asmp_recipe.pin_partner("trial", "paper/passive_x_s0") is None  # pinned once
    assert row()[6:8] == ["0.50 (0.100)", "0.50 (0.050)"]  # still against the partner it was scored with
    pinned.unlink()
    assert row()[6:8] == ["0.25 (0.100)", "0.25 (0.050)"]
