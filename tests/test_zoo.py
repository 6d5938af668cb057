"""The zoo through its CLI in subprocesses, as rl-zoo3's own tests do."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from asmp_envs.agents import weights_sha256
from asmp_envs.estimation.estimator import load_checkpoint
from tests.conftest import ROOT, TINY, TINY_KWARGS, TINY_PARAMS, run, subprocess_env, tiny_hook


def run_refused(args: list[str], cwd: Path) -> str:
    """``python -m zoo.train args`` that must exit non-zero; its output."""
    proc = subprocess.run([sys.executable, "-m", "zoo.train", *args], cwd=cwd, env=subprocess_env(),
                          capture_output=True, text=True)  # fmt: skip
    assert proc.returncode != 0, proc.stdout[-3000:]
    return proc.stdout + proc.stderr


def train(tmp: Path, env_id: str, steps: int = 2048, extra: list[str] = ()) -> Path:
    run(["--algo", "ppo", "--env", env_id, "-n", str(steps), "-f", "logs", "--eval-freq", "-1", *TINY, *extra], tmp)
    runs = sorted((tmp / "logs" / "ppo").glob(f"{env_id}_*"), key=lambda p: int(p.name.rsplit("_", 1)[1]))
    return runs[-1]


@pytest.fixture(scope="module")
def active_run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("zoo")
    return train(tmp, "ASMP-Go1-Active-v0", steps=4096, extra=["--save-freq", "1024", "--seed", "3"])


@pytest.mark.slow
def test_active_run_folder(active_run):
    env_id = "ASMP-Go1-Active-v0"
    # nothing stray in the folder the training ran in (estimator.pt, MUJOCO_LOG.TXT): only -f's folder
    assert [p.name for p in active_run.parents[2].iterdir()] == ["logs"]
    for name in (f"{env_id}.zip", "estimator.pt", f"{env_id}/vecnormalize.pkl", f"{env_id}/config.yml"):
        assert (active_run / name).is_file(), name
    ckpts = sorted(active_run.glob("rl_model_*_steps.zip"))
    assert ckpts
    for ckpt in ckpts:
        steps = ckpt.stem.split("_")[2]
        assert (active_run / f"estimator_{steps}_steps.pt").is_file()
        assert (active_run / f"rl_model_vecnormalize_{steps}_steps.pkl").is_file()
    ckpt = torch.load(active_run / "estimator.pt", weights_only=True)
    assert ckpt["metadata"]["variant"] == "active" and ckpt["extra"]["num_updates"] > 0


PROBE = """
import sys, numpy as np, torch
from asmp_envs.agents import load_agent, predict
agent = load_agent(sys.argv[1])
rng = np.random.default_rng(0)
hist = rng.normal(size=(8, agent.estimator.history_length, 47)).astype(np.float32)
obs = rng.normal(size=(8, agent.model.observation_space.shape[0]))
np.savez(sys.argv[2], actions=predict(agent, obs), estimates=agent.estimator.predict(hist))
"""


@pytest.mark.slow
def test_reload_in_a_fresh_process_gives_the_same_actions_and_estimates(active_run, tmp_path):
    outs = []
    for i in range(2):
        out = tmp_path / f"probe{i}.npz"
        run(["-c", PROBE, str(active_run), str(out)], tmp_path, module=None)
        outs.append(np.load(out))
    np.testing.assert_array_equal(outs[0]["actions"], outs[1]["actions"])
    np.testing.assert_array_equal(outs[0]["estimates"], outs[1]["estimates"])
    from asmp_envs.agents import load_agent, predict

    agent = load_agent(active_run)
    rng = np.random.default_rng(0)
    hist = rng.normal(size=(8, agent.estimator.history_length, 47)).astype(np.float32)
    obs = rng.normal(size=(8, agent.model.observation_space.shape[0]))
    np.testing.assert_allclose(predict(agent, obs), outs[0]["actions"], rtol=0, atol=1e-6)
    np.testing.assert_allclose(agent.estimator.predict(hist), outs[0]["estimates"], rtol=0, atol=1e-6)


@pytest.mark.slow
def test_continue_training_restores_steps_estimator_and_optimizer(active_run, tmp_path):
    from stable_baselines3 import PPO

    ckpt = sorted(active_run.glob("rl_model_*_steps.zip"), key=lambda p: int(p.stem.split("_")[2]))[-1]
    steps = int(ckpt.stem.split("_")[2])
    old = torch.load(active_run / f"estimator_{steps}_steps.pt", weights_only=True)
    new_run = train(
        tmp_path, "ASMP-Go1-Active-v0", steps=1024, extra=["-i", str(ckpt), "-tb", "runs", "--save-freq", "512"]
    )
    model = PPO.load(new_run / "ASMP-Go1-Active-v0.zip")
    assert model.num_timesteps >= steps + 1024
    from stable_baselines3.common.save_util import load_from_zip_file

    for saved in [new_run / "ASMP-Go1-Active-v0.zip", *new_run.glob("rl_model_*_steps.zip")]:
        data, _, _ = load_from_zip_file(saved)
        assert "learn" not in data  # nothing of the resume machinery is pickled into a checkpoint
    new = torch.load(new_run / "estimator.pt", weights_only=True)
    assert new["extra"]["num_updates"] > old["extra"]["num_updates"]
    assert new["extra"]["num_samples"] > old["extra"]["num_samples"]
    adam_old = old["optimizer"]["state"][0]["step"]
    adam_new = new["optimizer"]["state"][0]["step"]
    assert float(adam_new) > float(adam_old)


@pytest.mark.slow
def test_resume_skips_a_checkpoint_left_half_written_by_a_kill(active_run, tmp_path):
    import shutil

    from asmp_envs.checkpoints import latest_checkpoint

    run_dir = tmp_path / "ASMP-Go1-Active-v0_1"
    shutil.copytree(active_run, run_dir)
    good = latest_checkpoint(run_dir)
    steps = int(good.stem.split("_")[2])
    # killed while writing the next checkpoint: a truncated zip, no estimator, no statistics
    data = good.read_bytes()
    (run_dir / f"rl_model_{steps + 1024}_steps.zip").write_bytes(data[: len(data) // 2])
    assert latest_checkpoint(run_dir) == good
    # killed between the model and the estimator: a whole zip without its estimator
    (run_dir / f"rl_model_{steps + 2048}_steps.zip").write_bytes(data)
    (run_dir / f"rl_model_vecnormalize_{steps + 2048}_steps.pkl").write_bytes(b"")
    assert latest_checkpoint(run_dir) == good


@pytest.mark.slow
def test_resume_flag_continues_from_the_last_checkpoint(active_run, tmp_path):
    from stable_baselines3 import PPO

    from asmp_envs.checkpoints import latest_checkpoint

    ckpt = latest_checkpoint(active_run)
    steps = int(ckpt.stem.split("_")[2])
    old = torch.load(active_run / f"estimator_{steps}_steps.pt", weights_only=True)
    proc = run(
        ["--resume", str(active_run), "-n", "512", "-f", str(tmp_path / "logs"), "--eval-freq", "-1", *TINY], tmp_path
    )
    assert f"Resuming from {ckpt}" in proc.stdout
    (new_run,) = (tmp_path / "logs" / "ppo").glob("ASMP-Go1-Active-v0_*")
    assert PPO.load(new_run / "ASMP-Go1-Active-v0.zip").num_timesteps >= steps + 512  # the checkpoint's count, on
    new = torch.load(new_run / "estimator.pt", weights_only=True)
    assert new["extra"]["num_updates"] > old["extra"]["num_updates"]  # the checkpoint's estimator, trained on
    assert float(new["optimizer"]["state"][0]["step"]) > float(old["optimizer"]["state"][0]["step"])


@pytest.mark.slow
def test_continuing_another_variants_run_is_refused_without_the_warm_start_flag(active_run, tmp_path):
    ckpt = sorted(active_run.glob("rl_model_*_steps.zip"))[-1]
    base = ["--algo", "ppo", "--env", "ASMP-Go1-Passive-v0", "-n", "512", "-f", "logs", "--eval-freq", "-1", *TINY]
    out = run_refused([*base, "-i", str(ckpt)], tmp_path)
    assert "ASMP-Go1-Active-v0" in out and "ASMP-Go1-Passive-v0" in out and "--warm-start" in out
    out = run_refused(["--resume", str(active_run), "--env", "ASMP-Go1-Passive-v0", *base[4:]], tmp_path)
    assert "refused" in out
    assert not (tmp_path / "logs").exists() or not any((tmp_path / "logs").rglob("*.zip"))


@pytest.mark.slow
def test_warm_start_takes_policy_normalisation_and_estimator_of_another_variant(active_run, tmp_path):
    import pickle

    from stable_baselines3 import PPO

    # learning rates 0: whatever the new run ends with, it started with
    callback = "callback:[{'asmp_envs.estimation.training.EstimatorCallback': {'learning_rate': 0.0}}]"
    frozen = ["learning_rate:0.0", callback]
    new_run = train(tmp_path, "ASMP-Go1-Passive-v0", steps=512, extra=["--warm-start", str(active_run), *frozen])
    report = json.loads((new_run / "warm_start.json").read_text())
    assert report["source_env_id"] == "ASMP-Go1-Active-v0" and len(report["taken"]) == 3
    src, new = PPO.load(active_run / "ASMP-Go1-Active-v0.zip"), PPO.load(new_run / "ASMP-Go1-Passive-v0.zip")
    for (k, a), b in zip(src.policy.state_dict().items(), new.policy.state_dict().values(), strict=True):
        torch.testing.assert_close(a, b, rtol=0, atol=0, msg=k)
    assert new.num_timesteps < src.num_timesteps  # a new run: its own step count
    src_est = torch.load(active_run / "estimator.pt", weights_only=True)
    new_est = torch.load(new_run / "estimator.pt", weights_only=True)
    assert new_est["metadata"]["variant"] == "passive"
    for k, v in src_est["state_dict"].items():
        torch.testing.assert_close(v, new_est["state_dict"][k], rtol=0, atol=0, msg=k)
    with open(active_run / "ASMP-Go1-Active-v0" / "vecnormalize.pkl", "rb") as f:
        src_norm = pickle.load(f)
    with open(new_run / "ASMP-Go1-Passive-v0" / "vecnormalize.pkl", "rb") as f:
        new_norm = pickle.load(f)
    assert new_norm.obs_rms.count > src_norm.obs_rms.count  # went on from the source's statistics
    # a variant whose policy sees something else is refused, naming the shapes
    base = ["--algo", "ppo", "--env", "ASMP-Go1-NoSE-v0", "-n", "512", "-f", "logs", "--eval-freq", "-1", *TINY]
    out = run_refused([*base, "--warm-start", str(active_run)], tmp_path)
    assert "--warm-start" in out and "ASMP-Go1-Active-v0" in out


@pytest.mark.slow
def test_an_estimator_stage_with_a_fresh_estimator_of_another_history_keeps_the_policy(active_run, tmp_path):
    from stable_baselines3 import PPO

    from asmp_envs.agents import load_agent

    kwargs = ["--env-kwargs", *TINY_KWARGS, "history_length:45"]
    run_dir = train(tmp_path, "ASMP-Go1-Active-v0", steps=1024,
                    extra=["--warm-start", str(active_run), "--fresh-estimator", "--stage", "estimator",
                           "--deterministic-rollouts", *kwargs])  # fmt: skip
    report = json.loads((run_dir / "warm_start.json").read_text())
    assert any("--fresh-estimator" in t and "45 observations" in t and "30" in t for t in report["taken"])
    src, new = PPO.load(active_run / "ASMP-Go1-Active-v0.zip"), PPO.load(run_dir / "ASMP-Go1-Active-v0.zip")
    for (k, a), b in zip(src.policy.state_dict().items(), new.policy.state_dict().values(), strict=True):
        torch.testing.assert_close(a, b, rtol=0, atol=0, msg=k)
    est = load_checkpoint(run_dir / "estimator.pt")
    assert est["metadata"]["history_length"] == 45 and est["extra"]["num_updates"] > 0
    agent = load_agent(run_dir)  # loads with its own history length
    assert agent.estimation.history_length == 45 and agent.estimator.history_length == 45
    # without the flag a shorter history is refused, and the flag alone (no warm start) is refused
    base = ["--algo", "ppo", "--env", "ASMP-Go1-Active-v0", "-n", "512", "-f", "logs", "--eval-freq", "-1"]
    short = ["--env-kwargs", *TINY_KWARGS, "history_length:20", "-params", *TINY_PARAMS]
    out = run_refused([*base, "--warm-start", str(active_run), *short], tmp_path)
    assert "history_length" in out
    out = run_refused([*base, "--fresh-estimator", *TINY], tmp_path)
    assert "--fresh-estimator needs --warm-start" in out


@pytest.mark.slow
def test_a_warm_start_to_a_longer_history_widens_the_sources_estimator(active_run, tmp_path):
    from asmp_envs.agents import load_agent

    # learning rates 0: the new run ends with the estimator it started with
    callback = "callback:[{'asmp_envs.estimation.training.EstimatorCallback': {'learning_rate': 0.0}}]"
    extra = ["--warm-start", str(active_run), "--env-kwargs", *TINY_KWARGS, "history_length:45",
             "-params", *TINY_PARAMS, "learning_rate:0.0", callback]  # fmt: skip
    run(["--algo", "ppo", "--env", "ASMP-Go1-Active-v0", "-n", "512", "-f", "logs", "--eval-freq", "-1", *extra],
        tmp_path)  # fmt: skip
    (run_dir,) = (tmp_path / "logs" / "ppo").glob("ASMP-Go1-Active-v0_*")
    report = json.loads((run_dir / "warm_start.json").read_text())
    assert any("widened from 30 to 45 observations" in t for t in report["taken"])
    source, new = load_agent(active_run).estimator, load_agent(run_dir).estimator
    assert new.history_length == 45
    history = torch.randn(8, 45, source.input_scale.shape[0])
    torch.testing.assert_close(new(history), source(history[:, 15:]))  # the same estimates from the last 30


@pytest.mark.slow
def test_a_deterministic_estimator_stage_moves_the_estimator_and_nothing_of_the_policy(active_run, tmp_path):
    from stable_baselines3 import PPO

    from asmp_envs.agents import load_agent

    straight = ["--env-kwargs", *TINY_KWARGS, "command_vx_range:[1.0,1.0]", "tile_size:8.0"]
    run_dir = train(tmp_path, "ASMP-Go1-Active-v0", steps=1024,
                    extra=["--warm-start", str(active_run), "--stage", "estimator", "--deterministic-rollouts",
                           "--estimator-lr-schedule", "linear", *straight])  # fmt: skip
    stage = json.loads((run_dir / "stage.json").read_text())
    assert stage["deterministic_rollouts"] is True and stage["estimator_lr_schedule"] == "linear"
    # the stage's own commands and tiles fitted the estimator; the agent's world stays its policy's
    source_world = load_agent(active_run).task_kwargs
    assert source_world.get("tile_size") != 8.0 and source_world.get("command_vx_range") != [1.0, 1.0]
    assert load_agent(run_dir).task_kwargs == source_world
    src, new = PPO.load(active_run / "ASMP-Go1-Active-v0.zip"), PPO.load(run_dir / "ASMP-Go1-Active-v0.zip")
    for (k, a), b in zip(src.policy.state_dict().items(), new.policy.state_dict().values(), strict=True):
        torch.testing.assert_close(a, b, rtol=0, atol=0, msg=k)  # frozen, and no NaN from the mean's log-prob
    src_est = torch.load(active_run / "estimator.pt", weights_only=True)["state_dict"]
    new_est = torch.load(run_dir / "estimator.pt", weights_only=True)["state_dict"]
    assert any(not torch.equal(v, new_est[k]) for k, v in src_est.items())  # the estimator learned


@pytest.mark.slow
def test_rl_zoo3_train_runs_our_id_with_the_estimator(tmp_path):
    conf = str(ROOT / "zoo" / "hyperparams" / "ppo.yml")
    args = ["--algo", "ppo", "--env", "ASMP-Go1-Active-v0", "--gym-packages", "asmp_envs", "-conf", conf,
            "-n", "1024", "-f", "logs", "--eval-freq", "-1", *TINY]  # fmt: skip
    run(args, tmp_path, module="rl_zoo3.train")
    run_dir = next((tmp_path / "logs" / "ppo").glob("ASMP-Go1-Active-v0_*"))
    assert (run_dir / "estimator.pt").is_file()
    assert (run_dir / "ASMP-Go1-Active-v0" / "vecnormalize.pkl").is_file()


@pytest.mark.slow
def test_evaluate_and_enjoy(active_run, tmp_path):
    run(
        [str(active_run), "--num-envs", "4", "--seconds", "1", "--commands", "1.0", "--out", str(tmp_path)],
        tmp_path,
        module="zoo.evaluate",
    )
    result = json.loads((tmp_path / "evaluation.json").read_text())
    cmd = result["commands"][0]
    for key in ("mean_speed_error", "survival", "mean_return", "mean_abs_torque", "friction_error_by_bin", "odometry"):
        assert key in cmd
    assert {"r2_friction", "nmse_roughness", "r2_lin_vel_x", "r2_displacement_x"} <= set(cmd["estimator_metrics"])
    assert (tmp_path / "tracking.png").is_file() and (tmp_path / "estimator_error.png").is_file()
    video = tmp_path / "v.mp4"
    run(
        [str(active_run), "--seconds", "0.5", "--size", "120", "160", "--out", str(video)], tmp_path, module="zoo.enjoy"
    )
    assert video.stat().st_size > 1000


@pytest.mark.slow
def test_privileged_critic_is_one_yaml_switch_and_the_agent_runs_on_policy_observations(tmp_path):
    from asmp_envs.agents import load_agent, predict
    from asmp_envs.policies import AsymmetricActorCriticPolicy

    hook = tiny_hook(privileged_critic=True)
    tiny = [a if not a.startswith("vec_env_wrapper") else hook for a in TINY]
    run(["--algo", "ppo", "--env", "ASMP-Go1-Passive-v0", "-n", "2048", "-f", "logs", "--eval-freq", "-1",
         "--save-freq", "1024", *tiny], tmp_path)  # fmt: skip
    run_dir = next((tmp_path / "logs" / "ppo").glob("ASMP-Go1-Passive-v0_*"))
    agent = load_agent(run_dir)
    assert isinstance(agent.model.policy, AsymmetricActorCriticPolicy)
    assert agent.model.observation_space.shape == (68,) and agent.estimation.privileged_critic
    env = agent.make_env(4, seed=0, tile_rows=6, tile_cols=6)
    obs = env.reset()
    assert obs.shape == (4, 52)  # what the robot senses, normalised with the first 52 statistics
    assert predict(agent, obs).shape == (4, 12)
    env.close()
    # resume: the critic comes back with the model, the estimator and the step count with it
    ckpt = sorted(run_dir.glob("rl_model_*_steps.zip"), key=lambda p: int(p.stem.split("_")[2]))[-1]
    run(["--algo", "ppo", "--env", "ASMP-Go1-Passive-v0", "-n", "1024", "-f", "logs2", "--eval-freq", "-1",
         "-i", str(ckpt), *tiny], tmp_path)  # fmt: skip
    resumed = load_agent(next((tmp_path / "logs2" / "ppo").glob("ASMP-Go1-Passive-v0_*")))
    assert isinstance(resumed.model.policy, AsymmetricActorCriticPolicy)
    assert resumed.model.num_timesteps >= int(ckpt.stem.split("_")[2]) + 1024
    run([str(run_dir), "--num-envs", "4", "--seconds", "1", "--commands", "1.0", "--out", str(tmp_path / "ev")],
        tmp_path, module="zoo.evaluate")  # fmt: skip


@pytest.mark.slow
def test_evaluate_estimation_cli_writes_results_ratios_and_figures(active_run, tmp_path):
    out = tmp_path / "est"
    args = [str(active_run), str(active_run), "--labels", "a", "b", "--reference", "a", "--frictions", "0.5", "2",
            "--roughness", "0", "--robots", "3", "--seconds", "1.2", "--no-tiled", "--refit-max-epochs", "2",
            "--refit-stride", "1", "--out", str(out)]  # fmt: skip
    run(args, tmp_path, module="zoo.evaluate_estimation")
    summary = json.loads((out / "summary.json").read_text())
    assert summary["table"]["b"]["on_policy_grid_friction_loss_ratio"] == pytest.approx(1.0)
    result = json.loads((out / "a.json").read_text())
    assert result["on_policy"]["grid"]["robots"] == 6 and result["refit"]["epochs"] >= 1
    assert (out / "error_histograms.png").is_file() and (out / "friction_estimate_vs_mu.png").is_file()
    proc = run(args, tmp_path, module="zoo.evaluate_estimation")  # kept results are reused
    assert proc.stdout.count("reusing") == 2
    one = tmp_path / "one"  # a driver's call: the run's JSON, nothing shared with other runs
    grid = args[args.index("--frictions") : args.index("--out")]
    run([str(active_run), "--labels", "a", *grid, "--out", str(one), "--no-summary"], tmp_path,
        module="zoo.evaluate_estimation")  # fmt: skip
    assert sorted(p.name for p in one.iterdir()) == ["a.json"]
    # the same folder trained again (a stage rerun into its log folder) is scored again, not reused
    retrained = tmp_path / "retrained" / "ppo" / active_run.name
    shutil.copytree(active_run, retrained)
    again = [str(retrained), "--labels", "r", *grid, "--out", str(tmp_path / "re"), "--no-summary"]
    run(again, tmp_path, module="zoo.evaluate_estimation")
    assert "reusing" in run(again, tmp_path, module="zoo.evaluate_estimation").stdout
    ckpt = load_checkpoint(retrained / "estimator.pt")
    torch.save(dict(ckpt, optimizer=None), retrained / "estimator.pt")  # another estimator, as a stage leaves
    proc = run(again, tmp_path, module="zoo.evaluate_estimation")
    assert "reusing" not in proc.stdout and "evaluating" in proc.stdout
    assert json.loads((tmp_path / "re" / "r.json").read_text())["weights_sha256"] == weights_sha256(retrained)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    bad = subprocess.run(
        [sys.executable, "-m", "zoo.evaluate_estimation", str(active_run), "--frictions", "0.5", "12"],
        cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert bad.returncode != 0 and "(0, 10.0]" in bad.stderr


def test_unknown_env_id_suggests_the_closest(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "zoo.train", "--env", "ASMP-Go1-Activ-v0", "-n", "10"],
        cwd=tmp_path, env=subprocess_env(), capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert proc.returncode != 0
    assert "ASMP-Go1-Active-v0" in proc.stdout + proc.stderr


def test_train_defaults_and_explicit_flags_win():
    from zoo.train import DEFAULT_ENV, build_argv

    argv = build_argv([])
    assert argv[argv.index("--env") + 1] == DEFAULT_ENV == "ASMP-Go1-Active-v0"
    assert argv[argv.index("--algo") + 1] == "ppo"
    assert argv[argv.index("--gym-packages") + 1] == "asmp_envs"
    assert argv[argv.index("-conf") + 1].endswith("zoo/hyperparams/ppo.yml") and "-P" in argv
    assert argv[argv.index("--eval-freq") + 1] == "2000000" and argv[argv.index("--save-freq") + 1] == "1000000"
    argv = build_argv(["--eval-freq", "-1", "--save-freq=5"])
    assert argv.count("--eval-freq") == 1 and argv[argv.index("--eval-freq") + 1] == "-1"
    assert "--save-freq=5" in argv and "--save-freq" not in argv
    argv = build_argv(["--env", "ASMP-Go1-Passive-v0", "-conf", "x.yml"])
    assert argv.count("--env") == 1 and argv[argv.index("--env") + 1] == "ASMP-Go1-Passive-v0"
    assert argv.count("-conf") == 1
    with pytest.raises(SystemExit, match="no hyperparameters"):
        build_argv(["--algo", "qrdqn"])


def test_deterministic_rollouts_only_in_an_estimator_stage(tmp_path):
    from zoo.train import build_argv

    with pytest.raises(SystemExit, match="needs --stage estimator"):
        build_argv(["--deterministic-rollouts"])
    with pytest.raises(SystemExit, match="needs --stage estimator"):
        build_argv(["--warm-start", str(tmp_path), "--stage", "policy", "--deterministic-rollouts"])
    argv = build_argv(["--warm-start", str(tmp_path), "--stage", "estimator", "--deterministic-rollouts"])
    assert "--deterministic-rollouts" not in argv  # ours, not rl-zoo3's


def test_estimator_lr_schedule_takes_a_known_schedule_and_is_ours():
    from zoo.exp_manager import ASMPExperimentManager
    from zoo.train import build_argv

    with pytest.raises(SystemExit, match="takes one of constant, linear"):
        build_argv(["--estimator-lr-schedule", "cosine"])
    argv = build_argv(["--estimator-lr-schedule", "linear"])
    assert "--estimator-lr-schedule" not in argv and "linear" not in argv
    assert ASMPExperimentManager.estimator_lr_schedule == "linear"
    build_argv([])
    assert ASMPExperimentManager.estimator_lr_schedule is None


def test_act_deterministically_makes_ppo_collect_the_mean_action():
    import gymnasium as gym
    from stable_baselines3 import PPO

    from zoo.exp_manager import act_deterministically

    def collected(deterministic: bool) -> tuple[np.ndarray, np.ndarray]:
        model = PPO("MlpPolicy", gym.make("Pendulum-v1"), n_steps=64, batch_size=64, n_epochs=1, learning_rate=0.0,
                    seed=0, device="cpu")  # fmt: skip
        if deterministic:
            act_deterministically(model)
        model.learn(64)
        buf = model.rollout_buffer
        obs = torch.as_tensor(buf.observations.reshape(64, -1))
        with torch.no_grad():
            mean = model.policy.get_distribution(obs).distribution.mean.numpy()
        return buf.actions.reshape(64, -1), mean

    actions, mean = collected(True)
    np.testing.assert_allclose(actions, mean, atol=1e-6)
    actions, mean = collected(False)
    assert np.abs(actions - mean).mean() > 0.1  # sampled: the check above can fail


def test_train_records_the_config_relative_to_the_checkout(tmp_path, monkeypatch):
    from zoo.train import build_argv

    monkeypatch.chdir(ROOT)  # args.yml then names zoo/hyperparams/ppo.yml, valid in any clone
    argv = build_argv([])
    assert argv[argv.index("-conf") + 1] == str(Path("zoo") / "hyperparams" / "ppo.yml")
    monkeypatch.chdir(tmp_path)  # trained from elsewhere: the absolute path, which still opens
    argv = build_argv([])
    conf = Path(argv[argv.index("-conf") + 1])
    assert conf.is_absolute() and conf.is_file()


ALGO_TINY = {  # what makes each config tiny; the rest is zoo/hyperparams/<algo>.yml as committed
    "a2c": ["n_steps:8"],
    "ppo_lstm": ["n_steps:8", "batch_size:64", "n_epochs:1"],
    **{a: ["learning_starts:64", "batch_size:64", "gradient_steps:1"] for a in ("sac", "td3", "tqc", "crossq")},
}


@pytest.mark.slow
@pytest.mark.parametrize("algo", list(ALGO_TINY))
def test_other_algorithms_train_on_the_batched_env_and_load(algo, tmp_path):
    from asmp_envs.agents import Actor, load_agent

    hook = tiny_hook(num_envs=16)
    run(["--algo", algo, "--env", "ASMP-Go1-Active-v0", "-n", "512", "-f", "logs", "--eval-freq", "-1",
         "--env-kwargs", "tile_rows:6", "tile_cols:6", "-params", hook, *ALGO_TINY[algo]], tmp_path)  # fmt: skip
    run_dir = next((tmp_path / "logs" / algo).glob("ASMP-Go1-Active-v0_*"))
    assert (run_dir / "estimator.pt").is_file()
    agent = load_agent(run_dir)
    env = agent.make_env(3, seed=0, tile_rows=6, tile_cols=6)
    actor, obs = Actor(agent.model), env.reset()
    observations, actions = [], []
    for _ in range(3):
        observations.append(obs)
        actions.append(actor(obs))
        obs, _, dones, _ = env.step(actions[-1])
        actor.episodes_ended(dones)
    env.close()
    # saved and loaded again, the agent acts as it did before saving, on the same observations
    agent.model.save(run_dir / "resaved.zip")
    again = load_agent(run_dir, "resaved.zip")
    twin = Actor(again.model)
    for o, a in zip(observations, actions, strict=True):
        np.testing.assert_allclose(twin(o), a, atol=1e-6)
    assert again.model.num_timesteps == agent.model.num_timesteps >= 512


@pytest.mark.slow
def test_walk_checks_write_training_curves_and_carry_them_over_a_resume(tmp_path):
    checks = ["--walk-checks", "1024", "--save-freq", "1024"]
    run_dir = train(tmp_path, "ASMP-Go1-Passive-v0", steps=2048, extra=checks)
    rows = json.loads((run_dir / "walk_checks.json").read_text())["checks"]
    assert [r["timesteps"] for r in rows] == [1024, 2048]
    for r in rows:
        assert 0 <= r["mean_speed_error"] < 10 and 0 <= r["falls"] <= r["num_robots"] == 64
        assert np.isfinite(r["check_mse_friction"]) and np.isfinite(r["check_mse_roughness"])
    ckpt = run_dir / "rl_model_1024_steps.zip"
    resumed = train(tmp_path, "ASMP-Go1-Passive-v0", steps=1024, extra=["-i", str(ckpt), *checks])
    rows = json.loads((resumed / "walk_checks.json").read_text())["checks"]
    assert [r["timesteps"] for r in rows] == [1024, 2048]  # the earlier check at 1024, then the resumed run's
    assert "--walk-checks" in run_refused(["--env", "ASMP-Go1-Passive-v0", "--walk-checks", "1e6"], tmp_path)


@pytest.mark.slow
def test_estimator_history_benchmark_writes_every_length_and_keeps_what_it_has(active_run, tmp_path):
    args = [str(ROOT / "benchmarks" / "estimator_history.py"), str(active_run), "--labels", "tiny", "--lengths", "1",
            "10", "--frictions", "0.5", "2", "--roughness", "0", "--robots", "4", "--seconds", "1.2",
            "--refit-max-epochs", "2", "--out", str(tmp_path / "out")]  # fmt: skip
    run(args, tmp_path, module=None)
    result = json.loads((tmp_path / "out" / "estimator_history.json").read_text())["results"]["tiny"]
    assert list(result["lengths"]) == ["1", "10"] and result["agent_history_length"] == 30
    assert (tmp_path / "out" / "estimator_history.png").is_file()
    assert "kept" in run(args, tmp_path, module=None).stdout


def test_recorded_commands_paste_into_a_shell_as_the_arguments_they_ran():
    import shlex

    from asmp_envs.commands import recorded_command

    assert recorded_command("zoo.benchmark", []) == "python -m zoo.benchmark"  # no trailing space
    argv = ["--out", "a dir/x", "-params", "policy_kwargs:dict(net_arch=[64, 64])"]
    assert shlex.split(recorded_command("asmp_envs.planning.costs", argv)) == [
        "python", "-m", "asmp_envs.planning.costs", *argv,
    ]  # fmt: skip
    # a default that changes over time (the shipped agent) is written out when left to its default
    shipped = ROOT / "trained_agents" / "ppo" / "ASMP-Go1-Passive-v0_1"
    assert shlex.split(recorded_command("asmp_envs.planning.costs", ["--out", "x"], explicit={"--agent": shipped})) == [
        "python", "-m", "asmp_envs.planning.costs", "--out", "x", "--agent", "trained_agents/ppo/ASMP-Go1-Passive-v0_1",
    ]  # fmt: skip
    for given in (["--agent", "mine"], ["--agent=mine"]):  # given: recorded as given, not twice
        assert recorded_command("m", given, explicit={"--agent": shipped}) == shlex.join(["python", "-m", "m", *given])


@pytest.mark.slow
def test_evaluate_resensing_cli_scores_a_shipped_agent(tmp_path):
    agent = ROOT / "trained_agents" / "ppo" / "ASMP-Go1-Active-v0_1"
    run([str(agent), "--labels", "active", "--rows", "2", "--robots-per-row", "2", "--seconds", "4",
         "--out", str(tmp_path)], tmp_path, module="zoo.evaluate_resensing")  # fmt: skip
    r = json.loads((tmp_path / "active.json").read_text())
    assert r["robots"] == 4 and r["entries"] > 0
    assert set(r["mean_estimate_by_type"]) == {"ice", "gravel", "brick", "grass"}
    assert len(r["by_time_since_entry"]) == 5 and r["command"].startswith("python -m zoo.evaluate_resensing")
