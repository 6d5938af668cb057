"""zoo.experiments, the queue of runs behind the benchmarks: trials as data, resolution, stages."""

import pytest

from tests.conftest import ROOT
from zoo import experiments
from zoo.experiments import Trial, base_of, chain_steps, load_trials, resolved


def test_queue_files_load_and_every_trial_names_a_known_partner():
    trials = load_trials(ROOT / "benchmarks" / "trials" / "recipe.yml")
    assert len(trials) >= 40
    for t in trials.values():
        assert t.out == ROOT / "benchmarks" / "results" / "asmp" / "recipe"
        assert t.command()[:4] == ["-m", "zoo.train", "--algo", "ppo"]


def test_bad_queue_files_say_what_is_wrong(tmp_path):
    path = tmp_path / "q.yml"
    path.write_text("trials: [{name: a, env: ASMP-Go1-Passive-v0, colour: red}]\n")
    with pytest.raises(ValueError, match="unknown keys \\['colour'\\]"):
        load_trials(path)
    path.write_text("trials: [{name: a, env: E}, {name: a, env: E}]\n")
    with pytest.raises(ValueError, match="defined twice"):
        load_trials(path)
    path.write_text("runs: []\n")
    with pytest.raises(ValueError, match="list under 'trials'"):
        load_trials(path)


def test_a_chain_of_stages_resolves_to_the_runs_it_starts_from(tmp_path):
    common = dict(logs=tmp_path / "logs", out=tmp_path / "out", seed=0)
    base = Trial("p_base_s0", "ASMP-Go1-Passive-v0", "p_base_s0", steps=100, **common)
    branch = Trial("p_s0", "ASMP-Go1-Passive-v0", "p_s0", steps=50, warm_start=str(base.log_folder), **common)
    stage = Trial("p_estfit_s0", "ASMP-Go1-Passive-v0", "p_estfit_s0", steps=20, warm_start=str(branch.log_folder),
                  stage="estimator", **common)  # fmt: skip
    runs = [base, branch, stage]
    assert base_of(stage, runs) is branch and base_of(branch, runs) is base and base_of(base, runs) is None
    assert chain_steps(stage, runs) == 170
    assert resolved(branch, runs).warm_start == str(base.run_dir)  # a base: its newest run folder
    assert resolved(stage, runs).warm_start == str(branch.run_dir)  # a branch not kept yet: its run folder
    assert "--stage estimator" in " ".join(stage.command())
    # once its source is kept, a run starts from the kept folder, and the chain still resolves through it
    kept_folder = experiments.kept(branch)
    (kept_folder / "ASMP-Go1-Passive-v0").mkdir(parents=True)
    (kept_folder / "ASMP-Go1-Passive-v0.zip").write_bytes(b"")
    (tmp_path / "out" / "estimation").mkdir(parents=True)
    (tmp_path / "out" / "estimation" / "p_s0.json").write_text("{}")
    started = resolved(stage, runs)
    assert started.warm_start == experiments.shown_path(kept_folder)
    assert base_of(started, runs) is branch
    assert experiments.is_base(base) and not experiments.is_base(stage)


def test_a_stage_is_named_by_the_longest_tag_that_ends_the_run_name():
    tags = ("estfit", "staged", "redraw", "redraw_staged")
    assert experiments.stage_tag("active_redraw_staged_s0", tags) == "redraw_staged"
    assert experiments.stage_tag("active_staged_s2", tags) == "staged"
    assert experiments.stage_tag("active_roughness_redraw_s1", tags) == "redraw"
    assert experiments.stage_tag("active_roughness_s1", tags) is None
