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


def _refused(path, text: str, message: str) -> None:
    """load_trials refuses the queue file ``text`` with an error matching ``message``."""
    path.write_text(text)
    with pytest.raises(ValueError, match=message):
        load_trials(path)


def test_bad_queue_files_say_what_is_wrong(tmp_path):
    path = tmp_path / "q.yml"
    _refused(path, "trials: [{name: a, env: ASMP-Go1-Passive-v0, colour: red}]\n", "unknown keys \\['colour'\\]")
    _refused(path, "trials: [{name: a, env: E}, {name: a, env: E}]\n", "defined twice")
    _refused(path, "runs: []\n", "list under 'trials'")


def test_a_trial_with_seeds_is_one_trial_per_seed_with_its_seed_in_every_string(tmp_path):
    path = tmp_path / "q.yml"
    path.write_text(
        "trials:\n"
        "- name: p_x_s{seed}\n  env: ASMP-Go1-Passive-v0\n  seeds: [2, 0]\n"
        "  warm_start: runs/p_s{seed}/ppo\n  what: p_s{seed}, then x\n"
        "  params: [\"callback:[{'C': {'n': 8}}]\"]\n"
        "- name: a_x_s{seed}\n  env: ASMP-Go1-Active-v0\n  partner: p_x_s{seed}\n  seeds: [2, 0]\n"
        "  env_kwargs: ['world_seed:{seed}', 'reward_scale:-3.0']\n"
        "- name: a_y_s1\n  env: ASMP-Go1-Active-v0\n  seed: 1\n"
    )
    trials = load_trials(path, logs=tmp_path / "logs", out=tmp_path / "out")
    assert list(trials) == ["p_x_s2", "p_x_s0", "a_x_s2", "a_x_s0", "a_y_s1"]  # the file's order, seeds as listed
    p2, a0 = trials["p_x_s2"], trials["a_x_s0"]
    assert (p2.seed, p2.warm_start, p2.what, p2.partner) == (2, "runs/p_s2/ppo", "p_s2, then x", "p_x_s2")
    assert p2.params == ("callback:[{'C': {'n': 8}}]",)  # literal braces left alone
    assert (a0.seed, a0.partner, a0.env_kwargs) == (0, "p_x_s0", ("world_seed:0", "reward_scale:-3.0"))
    assert trials["a_y_s1"].seed == 1
    assert a0.command()[a0.command().index("--seed") + 1] == "0"
    for bad, message in [
        ("seeds: [0, 1]\n  seed: 0", "without a seed beside it"),
        ("seeds: []", "non-empty list of integers"),
        ("seeds: [0, '1']", "non-empty list of integers"),
    ]:
        _refused(path, f"trials:\n- name: t_s{{seed}}\n  env: E\n  {bad}\n", message)
    _refused(path, "trials:\n- name: t_s0\n  env: E\n  seeds: [0, 1]\n", "needs \\{seed\\} in its name")
    _refused(path, "trials:\n- name: t_s{seed}\n  env: E\n  seeds: [0, 0]\n", "defined twice")
    _refused(path, "trials:\n- just a name\n", "a trial is a mapping")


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
