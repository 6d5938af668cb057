"""The estimator, the variants and the estimation reward."""

import gymnasium as gym
import numpy as np
import pytest
import torch

from asmp_envs.envs.vector import Go1SB3VecEnv
from asmp_envs.estimation.concurrent import (
    ConcurrentEstimation,
    EstimationConfig,
    estimation_error,
    estimation_reward,
)
from asmp_envs.estimation.estimator import OUTPUT_NAMES, Estimator, save_checkpoint
from asmp_envs.estimation.training import EstimatorTrainer
from asmp_envs.estimation.wrappers import EstimatorVecEnv
from asmp_envs.registration import ASMP_VARIANTS
from asmp_envs.tasks.config import DEFAULT_REWARD_SCALES

SMALL = {"tile_rows": 6, "tile_cols": 6}


def test_estimation_reward_formula_on_hand_made_values():
    est = np.zeros((2, 7))
    tgt = np.zeros((2, 7))
    est[:, 0], tgt[:, 0] = [1.0, 2.0], [1.5, 0.5]  # friction errors 0.5 and 1.5 (scale 1)
    est[:, 1], tgt[:, 1] = [0.01, 0.0], [0.03, 0.0]  # roughness error 0.02 m = 1 scale unit
    np.testing.assert_allclose(estimation_error(est, tgt, ("friction",)), [0.25, 2.25])
    np.testing.assert_allclose(estimation_error(est, tgt, ("friction", "roughness")), [1.25, 2.25])
    sq = EstimationConfig("active", ("friction",))
    np.testing.assert_allclose(estimation_reward(est, tgt, sq), [-0.075, -0.675])
    ex = EstimationConfig("active", ("friction",), reward_scale=2.0, reward_form="exp", reward_sigma=0.5)
    np.testing.assert_allclose(estimation_reward(est, tgt, ex), 2.0 * np.exp([-0.5, -4.5]))
    lg = EstimationConfig("active", ("friction", "roughness"), reward_scale=-3.0, reward_form="log")
    expected = np.log([1.6 / 1.1, 0.6 / 2.1]) ** 2 + np.log([0.04 / 0.02, 1.0]) ** 2  # offsets 0.1 and 0.01
    np.testing.assert_allclose(estimation_reward(est, tgt, lg), -3.0 * expected)


def test_log_form_weighs_relative_errors_alike_across_friction():
    est, tgt = np.zeros((3, 7)), np.zeros((3, 7))
    tgt[:, 0] = [0.5, 1.5, 3.0]
    est[:, 0] = 0.9 * tgt[:, 0]  # 10 % under at every μ
    lg = EstimationConfig("active", ("friction",), reward_scale=-1.0, reward_form="log")
    sq = EstimationConfig("active", ("friction",), reward_scale=-1.0)
    r_log, r_sq = estimation_reward(est, tgt, lg), estimation_reward(est, tgt, sq)
    assert r_sq[2] / r_sq[0] == pytest.approx(36.0)  # the squared form pays 36x more at μ = 3
    assert 0.6 < r_log[0] / r_log[2] < 1.0  # the log form nearly alike (the offset 0.1 lowers small μ's)
    est[:, 0] = -1.0  # a negative estimate counts as 0: finite
    assert np.isfinite(estimation_reward(est, tgt, lg)).all()


def test_active_reward_puts_the_estimation_term_inside_the_combination():
    class Cfg:
        reward_scales = DEFAULT_REWARD_SCALES
        reward_combination = "positive_exp"
        negative_reward_sigma = 0.02
        fall_penalty = -2.0

    cfg = EstimationConfig("active", ("friction",), history_length=2)
    ce = ConcurrentEstimation(1, cfg, Estimator(2))
    ce.estimate = np.zeros((1, 7))
    ce.estimate[0, 0] = 1.0
    info = {f"reward_{t}": np.zeros(1) for t in DEFAULT_REWARD_SCALES}
    info["reward_tracking_lin_vel"] = np.array([0.02])
    info["reward_torques"] = np.array([-0.001])
    info.update(
        terrain_friction=np.array([2.0]), terrain_roughness=np.zeros(1),
        base_lin_vel=np.zeros((1, 3)), displacement=np.zeros((1, 2)), fell=np.array([False]),
    )  # fmt: skip
    target, total, extra = ce.score(info, Cfg, dt=0.02)
    r_est = -0.3 * 1.0**2 * 0.02
    np.testing.assert_allclose(extra["reward_estimation"], [r_est])
    np.testing.assert_allclose(total, [0.02 * np.exp((-0.001 + r_est) / 0.02)])
    assert target[0, 0] == 2.0
    # a fall's step gets the fall penalty added after the combination, not inside the exp
    info["fell"] = np.array([True])
    _, total_fell, _ = ce.score(info, Cfg, dt=0.02)
    np.testing.assert_allclose(total_fell, total - 2.0)


@pytest.mark.parametrize("env_id", list(ASMP_VARIANTS))
def test_every_variant_makes_standalone_and_reports_estimates(env_id):
    env = gym.make(env_id, **SMALL)
    obs, info = env.reset(seed=0)
    variant = ASMP_VARIANTS[env_id]["variant"]
    assert obs.shape == ((47,) if variant == "nose" else (52,))
    obs, reward, _, _, info = env.step(env.action_space.sample())
    assert info["estimate"].shape == (7,)
    assert np.isfinite(info["estimation_error"])
    assert ("reward_estimation" in info) == (variant == "active")
    if variant != "nose":
        np.testing.assert_allclose(obs[47:], info["estimate"][:5])


def _collect(env: EstimatorVecEnv, steps: int, seed: int, frictions: np.ndarray) -> None:
    """Half the robots on μ = 0.25, half on μ = 2.0, stamping with sideways-pushing legs."""
    base = env.venv
    base.set_options([{"tile_friction": float(mu)} for mu in frictions])
    rng = np.random.default_rng(seed)
    env.reset()
    phase = rng.uniform(0, 2 * np.pi, (env.num_envs, 1))
    for t in range(steps):
        a = 0.7 * np.sin(0.6 * t + phase + np.arange(12) * np.pi / 3)
        env.step(np.clip(a + 0.1 * rng.normal(size=a.shape), -1, 1))


@pytest.mark.slow
def test_briefly_trained_estimator_beats_a_constant_on_heldout_friction():
    torch.manual_seed(0)
    n = 48
    cfg = EstimationConfig("passive", ("friction", "roughness"), history_length=10)
    env = EstimatorVecEnv(Go1SB3VecEnv(n, seed=0, episode_length_s=30.0, **SMALL), cfg, Estimator(10))
    trainer = EstimatorTrainer(
        env.estimator,
        n,
        learning_rate=2e-3,
        updates_per_rollout=200,
        batch_size=512,
        replay_rollouts=2,
        heldout_every=4,
    )
    env.recorder = trainer
    frictions = np.where(np.arange(n) % 2 == 0, 0.25, 2.0)
    for seed in range(2):
        _collect(env, 120, seed, frictions)
        stats = trainer.fit()
    _collect(env, 120, 99, frictions)
    hist, target, held = trainer.rollout_data()
    pred = env.estimator.predict(hist[held].numpy())[:, 0]
    mu = target[held][:, 0].numpy()
    constant = float(target[~held][:, 0].mean())
    mse_est, mse_const = np.mean((pred - mu) ** 2), np.mean((constant - mu) ** 2)
    assert stats["heldout_loss"] > 0
    assert stats["heldout_r2_friction"] > 0.2 and stats["heldout_nmse_friction"] < 0.8
    assert mse_est < 0.8 * mse_const, (mse_est, mse_const)


def test_trainer_replays_the_last_rollouts_and_scores_only_the_newest_heldout_robots():
    n, h = 8, 3
    trainer = EstimatorTrainer(
        Estimator(h), n, updates_per_rollout=4, batch_size=16, replay_rollouts=2, heldout_every=4
    )
    rng = np.random.default_rng(0)

    def rollout(value: float, steps: int = 5) -> None:
        for _ in range(steps):
            hist = rng.normal(size=(n, h, 47)).astype(np.float32)
            target = np.full((n, 7), value)
            target[:, 0] += rng.normal(size=n)  # a target with variance, for R²
            trainer.record(hist, target, invalid=np.zeros(n, bool))

    rollout(1.0)
    stats = trainer.fit()
    assert trainer.replay_size == 40 and trainer.num_updates == 4
    assert {"heldout_r2_friction", "heldout_nmse_roughness", "heldout_mse_displacement_x"} <= set(stats)
    rollout(2.0)
    trainer.fit()
    rollout(3.0)  # overwrites the first rollout
    assert trainer.replay_size == 80
    values = sorted(set(np.round(trainer._target[:, 1].numpy(), 3)))
    assert values == [2.0, 3.0]
    _, target, held = trainer.rollout_data()
    assert len(target) == 40 and int(held.sum()) == 10  # robots 0 and 4 of 8, 5 steps
    trainer.fit()
    assert trainer.num_updates == 12 and trainer.num_samples == 3 * 30
    with pytest.raises(RuntimeError, match="must not grow"):
        rollout(4.0, steps=6)


def test_trainer_with_settle_steps_trains_only_on_settled_pairs_and_scores_all_heldout():
    n, h = 8, 3
    trainer = EstimatorTrainer(Estimator(h), n, updates_per_rollout=1, batch_size=4, heldout_every=4, settle_steps=3)
    hist = np.zeros((n, h, 47), np.float32)
    for age in (1, 2, 3, 4):
        trainer.record(hist, np.full((n, 7), float(age)), np.zeros(n, bool), steps_unchanged=np.full(n, age))
    _, target, held = trainer.rollout_data()
    assert int(held.sum()) == 2 * 4 and len(target) == 2 * 4 + 6 * 2  # held-out robots: every step
    trainer.fit()
    train = trainer._train[: trainer.replay_size]
    assert sorted(set(trainer._target[: trainer.replay_size][train, 0].tolist())) == [3.0, 4.0]  # ages 1 and 2 left out
    assert int(train.sum()) == 6 * 2  # 6 training robots of 8, two settled steps
    with pytest.raises(ValueError, match="steps_unchanged"):
        trainer.record(hist, np.zeros((n, 7)), np.zeros(n, bool))
    with pytest.raises(ValueError, match="settle_steps"):
        EstimatorTrainer(Estimator(h), n, settle_steps=-1)


def test_steps_unchanged_restarts_at_a_redraw_and_at_an_episode_start():
    cfg = EstimationConfig("passive", ("friction",), history_length=5)
    base = Go1SB3VecEnv(6, seed=0, episode_length_s=1.0, friction_source="robot", friction_redraw_s=0.3, **SMALL)
    env = EstimatorVecEnv(base, cfg, Estimator(5))
    seen: list[tuple[np.ndarray, np.ndarray]] = []

    class Recorder:
        def record(self, history, target, invalid, steps_unchanged):
            seen.append((target[:, :2].copy(), steps_unchanged.copy()))

    env.recorder = Recorder()
    env.reset()
    dones_at = []
    for _ in range(80):  # 1.6 s: redraws every 0.3 s and one autoreset at 1 s
        _, _, dones, _ = env.step(np.zeros((6, 12)))
        dones_at.append(dones.copy())
    targets = np.stack([s[0] for s in seen])
    ages = np.stack([s[1] for s in seen])
    assert ages[0].tolist() == [1] * 6
    for t in range(1, len(seen)):
        after_reset = dones_at[t - 1]
        changed = np.any(targets[t] != targets[t - 1], axis=1) | after_reset
        np.testing.assert_array_equal(ages[t], np.where(changed, 1, ages[t - 1] + 1))
    assert (np.diff(targets[:, :, 0], axis=0) != 0).sum() >= 6 * 3  # μ did change under the robots
    assert ages.max() < 0.3 / base.task.dt + 2  # never longer than one redraw interval


def test_checkpoint_from_another_variant_is_refused(tmp_path):
    est = Estimator(30)
    path = tmp_path / "est.pt"
    save_checkpoint(path, est, "passive", ("friction", "roughness"))
    env = gym.make("ASMP-Go1-Passive-v0", estimator_path=str(path), **SMALL)
    loaded = env.get_wrapper_attr("estimator").state_dict()["estimate_head.weight"]
    torch.testing.assert_close(loaded, est.state_dict()["estimate_head.weight"])
    with pytest.raises(ValueError, match="variant: checkpoint has 'passive', the env needs 'active'"):
        gym.make("ASMP-Go1-Active-v0", estimator_path=str(path), **SMALL)
    with pytest.raises(ValueError, match="history_length"):
        gym.make("ASMP-Go1-Passive-v0", estimator_path=str(path), history_length=10, **SMALL)
    with pytest.raises(FileNotFoundError):
        gym.make("ASMP-Go1-Passive-v0", estimator_path=str(tmp_path / "missing.pt"), **SMALL)


def test_estimator_outputs_layout():
    assert OUTPUT_NAMES[:2] == ("friction", "roughness") and len(OUTPUT_NAMES) == 7
    x = torch.zeros(3, 30, 47)
    assert Estimator(30)(x).shape == (3, 7)


@pytest.mark.parametrize("hidden", [(32, 16), ()])
def test_a_widened_estimator_gives_the_same_estimates_whatever_the_older_observations(hidden):
    from asmp_envs.estimation.estimator import widened

    torch.manual_seed(0)
    source = Estimator(10, hidden)
    wide = widened(source, 25)
    assert wide.history_length == 25 and wide.hidden_sizes == source.hidden_sizes
    history = torch.randn(6, 25, 47)
    torch.testing.assert_close(wide(history), source(history[:, 15:]))
    history[:, :15] = torch.randn(6, 15, 47) * 10  # other older observations: the same estimates to start
    torch.testing.assert_close(wide(history), source(history[:, 15:]))
    assert widened(source, 10) is not source  # the same length: a copy
    with pytest.raises(ValueError, match="longer history only"):
        widened(source, 5)


def test_oracle_variant_observes_the_true_parameters():
    cfg = EstimationConfig("oracle", ("friction", "roughness"))
    env = EstimatorVecEnv(Go1SB3VecEnv(4, seed=0, episode_length_s=0.2, **SMALL), cfg, Estimator(30))
    obs = env.reset()
    info = env.last_info
    np.testing.assert_allclose(obs[:, 47], info["terrain_friction"])
    for _ in range(12):  # through an autoreset: the new episode's parameters, not the old ones
        obs, _, dones, _ = env.step(np.zeros((4, 12)))
        if dones.any():
            break
    assert dones.all()
    task = env.venv.task
    np.testing.assert_allclose(obs[:, 50:52], task.reset_info()["base_lin_vel"][:, :2])
    single = gym.make("ASMP-Go1-Passive-v0", variant="oracle", **SMALL)
    o, info = single.reset(seed=0)
    o, *_, info = single.step(np.zeros(12))
    assert o[47] == pytest.approx(info["terrain_friction"])


def test_wrapper_docstring_example_runs():
    import doctest

    from asmp_envs.estimation import wrappers

    result = doctest.testmod(wrappers)
    assert result.attempted > 0 and result.failed == 0


def test_batched_gymnasium_variant_matches_single_envs():
    n, seed = 4, 20
    vec = gym.make_vec("ASMP-Go1-Active-v0", num_envs=n, **SMALL)
    singles = [gym.make("ASMP-Go1-Active-v0", **SMALL) for _ in range(n)]
    assert vec.single_observation_space.shape == (52,)
    vobs, _ = vec.reset(seed=seed)
    sobs = np.array([e.reset(seed=seed + i)[0] for i, e in enumerate(singles)])
    np.testing.assert_allclose(vobs, sobs, atol=1e-5)
    rng = np.random.default_rng(0)
    for _ in range(30):
        actions = 0.3 * rng.uniform(-1, 1, (n, 12))
        vobs, vrew, vterm, vtrunc, vinfo = vec.step(actions)
        results = [e.step(a) for e, a in zip(singles, actions, strict=True)]
        assert not (vterm | vtrunc).any()
        np.testing.assert_allclose(vobs, np.array([r[0] for r in results]), atol=1e-5)
        np.testing.assert_allclose(vrew, [r[1] for r in results], rtol=1e-4, atol=1e-7)
        np.testing.assert_allclose(vinfo["reward_estimation"], [r[4]["reward_estimation"] for r in results], rtol=1e-4)


def test_batched_gymnasium_variant_autoreset_gives_final_policy_obs():
    vec = gym.make_vec("ASMP-Go1-Passive-v0", num_envs=3, episode_length_s=0.1, autoreset_mode="SameStep", **SMALL)
    vec.reset(seed=0)
    for _ in range(5):
        obs, _, term, trunc, info = vec.step(np.zeros((3, 12)))
        if (term | trunc).any():
            break
    assert (term | trunc).all()
    assert info["final_obs"].shape == (3, 52) and np.isfinite(info["final_obs"]).all()
    np.testing.assert_allclose(info["final_obs"][:, 47:], info["estimate"][:, :5])  # ê of the last step
    np.testing.assert_allclose(obs[:, 47:], vec.estimation.estimate[:, :5])  # ê of the fresh histories
    assert not np.allclose(obs[:, 47:], info["final_obs"][:, 47:])


def test_privileged_critic_observation_is_the_policy_part_then_the_true_state():
    from asmp_envs.estimation.concurrent import PRIVILEGED_DIM

    cfg = EstimationConfig("active", ("friction",), privileged_critic=True)
    assert cfg.actor_obs_dim == 52 and cfg.obs_dim == 52 + PRIVILEGED_DIM == 68
    env = EstimatorVecEnv(Go1SB3VecEnv(4, seed=0, episode_length_s=0.2, **SMALL), cfg, Estimator(30))
    assert env.observation_space.shape == (68,)
    obs = env.reset()
    info = env.last_info
    np.testing.assert_allclose(obs[:, 52:56], info["foot_friction"])
    for _ in range(12):
        obs, _, dones, infos = env.step(np.zeros((4, 12)))
        info = env.last_info
        if dones.any():
            break
        np.testing.assert_allclose(obs[:, 47:52], info["estimate"][:, :5])
        np.testing.assert_allclose(obs[:, 52:56], info["foot_friction"])
        np.testing.assert_allclose(obs[:, 56:60], info["foot_roughness"] / 0.02)
        np.testing.assert_allclose(obs[:, 60:63], info["base_lin_vel"])
        err = (info["estimation_target"][:, :5] - info["estimate"][:, :5]) / np.array([1, 0.02, 1, 1, 1])
        np.testing.assert_allclose(obs[:, 63:68], err, rtol=1e-6, atol=1e-9)
    assert dones.all()
    # the terminal observation carries the ended episode's state, the new one the reset robots'
    term = np.array([i["terminal_observation"] for i in infos])
    np.testing.assert_allclose(term[:, 52:56], info["foot_friction"])
    reset = env.venv.task.reset_info()
    np.testing.assert_allclose(obs[:, 52:56], reset["foot_friction"])
    np.testing.assert_allclose(obs[:, 60:63], reset["base_lin_vel"])
    single = gym.make("ASMP-Go1-Passive-v0", privileged_critic=True, **SMALL)
    o, _ = single.reset(seed=0)
    assert o.shape == (68,)
    o, *_ = single.step(np.zeros(12))
    assert o.shape == (68,) and np.isfinite(o).all()


def test_policy_history_observes_the_last_observations_through_an_autoreset():
    cfg = EstimationConfig("nose", ("friction", "roughness"), history_length=5, policy_history=3)
    assert cfg.obs_dim == 3 * 47
    env = EstimatorVecEnv(Go1SB3VecEnv(3, seed=0, episode_length_s=0.1, **SMALL), cfg, Estimator(5))
    first = env.reset()
    np.testing.assert_allclose(first[:, :47], first[:, 94:141])  # the history is the first obs
    raw = []
    for _ in range(8):
        obs, _, dones, infos = env.step(np.zeros((3, 12)))
        if dones.any():
            break
        raw.append(obs[:, 94:141])
        if len(raw) >= 2:
            np.testing.assert_allclose(obs[:, 47:94], raw[-2])
    assert dones.all()
    term = np.array([i["terminal_observation"] for i in infos])
    np.testing.assert_allclose(term[:, 47:94], raw[-1], rtol=1e-6)  # the ended episode's own history
    np.testing.assert_allclose(obs[:, :47], obs[:, 94:141])  # the fresh history of the reset robots
    with pytest.raises(ValueError, match="policy_history"):
        EstimationConfig("passive", policy_history=31)


def test_estimator_callback_without_a_run_folder_writes_nothing_into_the_current_folder(tmp_path, monkeypatch):
    from stable_baselines3 import PPO

    from asmp_envs.estimation.training import EstimatorCallback

    monkeypatch.chdir(tmp_path)
    cfg = EstimationConfig("active", ("friction",), history_length=5)
    env = EstimatorVecEnv(Go1SB3VecEnv(8, seed=0, tile_rows=4, tile_cols=4, episode_length_s=0.3), cfg, Estimator(5))
    model = PPO("MlpPolicy", env, n_steps=8, batch_size=64, n_epochs=1, verbose=0, seed=0)
    with pytest.warns(UserWarning, match="not written to disk; pass save_path"):
        model.learn(128, callback=EstimatorCallback(updates_per_rollout=2, batch_size=16))
    assert list(tmp_path.iterdir()) == []
    model.learn(64, callback=EstimatorCallback(updates_per_rollout=2, batch_size=16, save_path=str(tmp_path / "run")))
    assert (tmp_path / "run" / "estimator.pt").is_file()


class _Payload:
    """What a malicious checkpoint could carry: unpickling it would call os.system."""

    def __reduce__(self):
        import os

        return (os.system, ("echo owned > /dev/null",))


def test_a_checkpoint_carrying_an_object_is_refused_not_unpickled(tmp_path):
    from asmp_envs.estimation.estimator import Estimator, load_checkpoint, save_checkpoint
    from asmp_envs.vision.model import load_model

    est = Estimator(30)
    save_checkpoint(tmp_path / "ok.pt", est, "active", ("friction",))
    assert load_checkpoint(tmp_path / "ok.pt")["metadata"]["variant"] == "active"  # plain data loads
    bad = {"metadata": {"variant": "active", "note": _Payload()}, "state_dict": est.state_dict(), "optimizer": None}
    torch.save(bad, tmp_path / "bad.pt")
    with pytest.raises(ValueError, match="refusing to unpickle"):
        load_checkpoint(tmp_path / "bad.pt")
    torch.save({"backbone": "conv", "seed": 0, "channels": 3, "head": {}, "note": _Payload()}, tmp_path / "model.pt")
    with pytest.raises(ValueError, match="refusing to unpickle"):
        load_model(tmp_path / "model.pt")


def test_run_configs_load_with_a_safe_loader_that_knows_rl_zoo3s_ordered_dict(tmp_path):
    from asmp_envs.agents import _load_yaml

    good = tmp_path / "config.yml"
    good.write_text(
        "!!python/object/apply:collections.OrderedDict\n- - - n_steps\n    - 21\n  - - policy\n    - MlpPolicy\n"
    )
    assert _load_yaml(good) == {"n_steps": 21, "policy": "MlpPolicy"}
    bad = tmp_path / "bad.yml"
    bad.write_text("!!python/object/apply:os.system\n- echo owned\n")
    with pytest.raises(ValueError, match="refusing a YAML tag"):
        _load_yaml(bad)


def test_linear_estimator_schedule_decays_the_step_size_over_each_learn_call(tmp_path):
    from stable_baselines3 import PPO

    from asmp_envs.estimation.training import EstimatorCallback

    cfg = EstimationConfig("active", ("friction",), history_length=5)
    env = EstimatorVecEnv(Go1SB3VecEnv(8, seed=0, tile_rows=4, tile_cols=4, episode_length_s=0.3), cfg, Estimator(5))
    model = PPO("MlpPolicy", env, n_steps=8, batch_size=64, n_epochs=1, verbose=0, seed=0)
    seen: list[tuple[float, float]] = []

    class Recording(EstimatorCallback):
        def _on_rollout_end(self) -> None:
            super()._on_rollout_end()
            seen.append((self.trainer.optimizer.param_groups[0]["lr"], self.current_learning_rate()))

    kw = dict(updates_per_rollout=1, batch_size=16, save_path=str(tmp_path), learning_rate=1e-3)
    model.learn(256, callback=Recording(learning_rate_schedule="linear", **kw))  # 4 rollouts of 64 steps
    np.testing.assert_allclose([lr for lr, _ in seen], [0.75e-3, 0.5e-3, 0.25e-3, 0.0], atol=1e-12)
    seen.clear()  # a continued count (a warm start's learn) decays over its own steps, from the top again
    model.learn(128, callback=Recording(learning_rate_schedule="linear", **kw), reset_num_timesteps=False)
    np.testing.assert_allclose([lr for lr, _ in seen], [0.5e-3, 0.0], atol=1e-12)
    seen.clear()
    model.learn(128, callback=Recording(**kw))
    assert [lr for lr, _ in seen] == [1e-3, 1e-3]
    with pytest.raises(ValueError, match="'constant' or 'linear'"):
        EstimatorCallback(learning_rate_schedule="cosine")
