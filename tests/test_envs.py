"""Gymnasium / SB3 conformance, seeding, batched == single, rewards, errors, divergence."""

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

from asmp_envs.envs import Go1Env, Go1SB3VecEnv, Go1VectorEnv
from asmp_envs.registration import BASE_TASKS
from asmp_envs.sim import go1
from asmp_envs.tasks.config import DEFAULT_REWARD_SCALES, TaskConfig
from asmp_envs.tasks.locomotion import OBS_DIM, Go1TerrainTask, combine_rewards, stumbling

ENV_IDS = list(BASE_TASKS)
SMALL = {"tile_rows": 6, "tile_cols": 6}


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_gymnasium_and_sb3_check_env(env_id):
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*Box observation space.*")
        check_env(gym.make(env_id).unwrapped, skip_render_check=True)
        sb3_check_env(gym.make(env_id), warn=False)


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_make_with_no_arguments_and_reset_info_keys(env_id):
    env = gym.make(env_id)
    obs, info = env.reset(seed=1)
    assert obs.shape == (OBS_DIM,)
    _, _, _, _, step_info = env.step(env.action_space.sample())
    assert set(info) == set(step_info)
    for key in ("terrain_friction", "terrain_roughness", "foot_friction", "foot_tile", "displacement",
                "base_lin_vel", "base_pos", "foot_pos", "foot_contact"):  # fmt: skip
        assert key in info
    for term in DEFAULT_REWARD_SCALES:
        assert f"reward_{term}" in step_info
    assert env.unwrapped.tile_geom_ids.shape == (256,)


def _rollout(env, seed, steps=60):
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    out = [obs]
    for _ in range(steps):
        obs, *_ = env.step(0.3 * rng.uniform(-1, 1, 12))
        out.append(obs)
    return np.array(out)


def test_same_seed_same_trajectory():
    env = gym.make("Go1Terrain-v0", **SMALL)
    a, b = _rollout(env, 3), _rollout(env, 3)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, _rollout(env, 4))


def test_batched_env_matches_single_envs():
    n, seed, steps = 4, 10, 60
    vec = gym.make_vec("Go1Terrain-v0", num_envs=n, **SMALL)
    assert isinstance(vec.unwrapped, Go1VectorEnv)
    singles = [gym.make("Go1Terrain-v0", **SMALL) for _ in range(n)]
    vobs, vinfo = vec.reset(seed=seed)
    sobs = np.array([e.reset(seed=seed + i)[0] for i, e in enumerate(singles)])
    np.testing.assert_allclose(vobs, sobs, rtol=0, atol=1e-12)
    rng = np.random.default_rng(0)
    for _ in range(steps):
        actions = 0.3 * rng.uniform(-1, 1, (n, 12))
        vobs, vrew, vterm, vtrunc, vinfo = vec.step(actions)
        results = [e.step(a) for e, a in zip(singles, actions, strict=True)]
        assert not vterm.any() and not vtrunc.any()
        np.testing.assert_allclose(vobs, np.array([r[0] for r in results]), rtol=0, atol=1e-12)
        np.testing.assert_allclose(vrew, [r[1] for r in results], rtol=0, atol=1e-12)
        np.testing.assert_allclose(vinfo["terrain_friction"], [r[4]["terrain_friction"] for r in results])


def test_every_reward_term_fires_in_a_random_rollout_and_total_is_the_combination():
    fired = dict.fromkeys(DEFAULT_REWARD_SCALES, False)
    for combination in ("positive_exp", "sum", "clip"):
        scales = {"feet_clearance": -30.0, "feet_stumble": -1.0}  # off by default; on here so that they can fire
        task = Go1TerrainTask(64, TaskConfig(reward_combination=combination, reward_scales=scales, **SMALL))
        task.seed(range(64), [np.random.default_rng(i) for i in range(64)])
        task.reset()
        rng = np.random.default_rng(0)
        for _ in range(40):
            _, reward, _, _, info = task.step(rng.uniform(-1, 1, (64, 12)))
            scaled = {t: info[f"reward_{t}"] for t in DEFAULT_REWARD_SCALES}
            for t, v in scaled.items():
                fired[t] |= bool(np.any(v != 0))
                # only the tracking terms are rewards; the gait terms are penalties at scale +4
                assert np.all(v >= 0) if t.startswith("tracking") else np.all(v <= 0), t
            pos = sum(v for t, v in scaled.items() if t.startswith("tracking"))
            neg = sum(v for t, v in scaled.items() if not t.startswith("tracking"))
            expected = {
                "positive_exp": pos * np.exp(neg / 0.02),
                "sum": pos + neg,
                "clip": np.maximum(pos + neg, 0),
            }[combination]
            ok = ~info["diverged"]
            np.testing.assert_allclose(reward[ok], expected[ok], rtol=1e-12, atol=1e-15)
    assert all(fired.values()), {t: f for t, f in fired.items() if not f}


def test_every_reward_term_fires_in_a_constructed_state():
    task = Go1TerrainTask(1, TaskConfig(command=(1.0, 0.0, 0.5), **SMALL))
    task.seed([0], [np.random.default_rng(0)])
    task.reset()
    # Lying on its side, low: hips/thighs touch the ground; joints past their soft limits;
    # moving; different consecutive actions.
    task.qpos[0, 2] = 0.1
    task.qpos[0, 3:7] = [np.cos(0.7), np.sin(0.7), 0, 0]
    task.qpos[0, 7:] = task.soft_upper + 0.05
    task.qvel[0, :] = 0.5
    task.batch.forward()
    task.action[:] = 0.5
    task.last_action[:] = -0.5
    task.last_last_action[:] = 0.2
    task.gait_phase[:] = 0.3
    terms = task._reward_terms(task._kinematics())
    for name, value in terms.items():
        if name != "feet_stumble":  # lying on its side, no foot pushes against a bump (its own tests below)
            assert value[0] != 0, name
    assert terms["collision"][0] >= 1
    np.testing.assert_allclose(terms["action_rate"], 12 * 1.0**2)
    np.testing.assert_allclose(terms["action_smoothness"], 12 * (0.5 + 1.0 + 0.2) ** 2)
    np.testing.assert_allclose(terms["dof_pos_limits"], 12 * 0.05)


def test_gait_terms_are_penalties_that_land_in_the_negative_group():
    """walk-these-ways' shaped contact terms: force while swinging, motion while standing."""
    task = Go1TerrainTask(2, TaskConfig(command=(0.0, 0.0, 0.0), **SMALL))
    task.seed([0, 1], [np.random.default_rng(i) for i in range(2)])
    task.reset()
    for _ in range(50):  # settle: all four feet on the ground
        task.step(np.zeros((2, 12)), autoreset=False)
    k = task._kinematics()
    assert (k["foot_force"] > 10).all()
    # robot 0: every foot should swing (κ = 0) yet carries force; robot 1: every foot should
    # stand (κ = 1), so force costs nothing, and its feet are given a velocity
    task.desired_contact = lambda phase=None: (np.full((2, 4), 0.25), np.stack([np.zeros(4), np.ones(4)]))
    k["foot_vel"] = np.zeros((2, 4, 3))
    k["foot_vel"][1, :, 2] = 2.0  # vertical foot speed counts too (walk-these-ways' 3-D norm)
    terms = task._reward_terms(k)
    f = k["foot_force"][0]
    np.testing.assert_allclose(terms["feet_swing"][0], -np.mean(1 - np.exp(-(f**2) / 100)))
    assert terms["feet_swing"][0] < -0.99 and terms["feet_swing"][1] == 0
    np.testing.assert_allclose(terms["feet_stance"][1], -(1 - np.exp(-4.0 / 10)))
    assert terms["feet_stance"][0] == 0
    # combined: the gait penalties sit inside exp(negative / 0.02), scaling the tracking reward
    scaled = {name: task.cfg.reward_scales[name] * v * task.dt for name, v in terms.items()}
    total = task.combine_rewards(scaled)
    pos = scaled["tracking_lin_vel"] + scaled["tracking_ang_vel"]
    neg = sum(v for name, v in scaled.items() if not name.startswith("tracking"))
    np.testing.assert_allclose(total, pos * np.exp(neg / 0.02))
    assert (scaled["feet_swing"] <= 0).all() and (total < pos).all()


def test_a_fall_gets_the_fall_penalty_outside_the_combination_and_only_its_own_step():
    cfg = TaskConfig(command=(0.0, 0.0, 0.0), fall_penalty=-2.0, **SMALL)
    task = Go1TerrainTask(2, cfg)
    task.seed([0, 1], [np.random.default_rng(i) for i in range(2)])
    task.reset()
    task.qpos[0, 3:7] = [0.0, 1.0, 0.0, 0.0]  # robot 0 upside down: it falls in the next step
    task.batch.forward()
    _, reward, terminated, _, info = task.step(np.zeros((2, 12)), autoreset=False)
    assert terminated.tolist() == [True, False]
    scaled = {k[len("reward_") :]: v for k, v in info.items() if k.startswith("reward_")}
    combined = combine_rewards(scaled, "positive_exp", 0.02)
    np.testing.assert_allclose(reward, combined + [-2.0, 0.0])
    with pytest.raises(ValueError, match="fall_penalty"):
        TaskConfig(fall_penalty=1.0)


def test_combination_groups_terms_by_the_sign_of_their_value():
    scaled = {"a": np.array([0.02, -0.01]), "b": np.array([-0.004, 0.03])}
    np.testing.assert_allclose(
        combine_rewards(scaled, "positive_exp", 0.02), [0.02 * np.exp(-0.2), 0.03 * np.exp(-0.5)]
    )
    np.testing.assert_allclose(combine_rewards(scaled, "sum", 0.02), [0.016, 0.02])
    np.testing.assert_allclose(combine_rewards({"a": np.array([-0.1])}, "clip", 0.02), [0.0])


def test_desired_contact_is_a_smoothed_trot():
    task = Go1TerrainTask(1, TaskConfig(**SMALL))
    phase = np.linspace(0, 1, 200, endpoint=False)
    _, kappa = task.desired_contact(phase)
    # FR and RL in phase, FL and RR in anti-phase; stance first half of each foot's cycle
    np.testing.assert_allclose(kappa[:, 0], kappa[:, 3])
    np.testing.assert_allclose(kappa[:, 1], kappa[:, 2])
    assert kappa[50, 0] > 0.99 and kappa[150, 0] < 0.01
    assert kappa[50, 1] < 0.01 and kappa[150, 1] > 0.99


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"friction_range": (-0.1, 1.0)}, "friction_range"),
        ({"tile_layout": [["ice", "lava"]]}, "unknown terrain type 'lava'"),
        ({"roughness_levels": [-0.01]}, "roughness_levels"),
        ({"reward_combination": "product"}, "reward_combination"),
        ({"reward_scales": {"speed": 1.0}}, "unknown reward terms"),
        ({"gait_frequency": 0}, "gait_frequency"),
    ],
)
def test_bad_kwargs_raise_clear_errors(kwargs, match):
    with pytest.raises(ValueError, match=match):
        gym.make("Go1Terrain-v0", **kwargs)


def test_unknown_kwarg_suggests_the_closest():
    with pytest.raises(TypeError, match="did you mean 'friction_range'"):
        gym.make("Go1Terrain-v0", friction_rang=(1, 2))


def test_bad_actions_raise():
    env = gym.make("Go1Friction-v0", **SMALL).unwrapped
    env.reset(seed=0)
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(11))
    with pytest.raises(ValueError, match="finite"):
        env.step(np.full(12, np.nan))
    vec = Go1VectorEnv(num_envs=3, **SMALL)
    vec.reset(seed=0)
    bad = np.zeros((3, 12))
    bad[1, 4] = np.inf
    with pytest.raises(ValueError, match=r"robot\(s\) \[1\]"):
        vec.step(bad)


def test_nan_in_one_robot_resets_it_and_leaves_the_others_bit_for_bit():
    def make():
        env = Go1VectorEnv(num_envs=4, **SMALL)
        env.reset(seed=5)
        return env

    ref, hit = make(), make()
    rng = np.random.default_rng(1)
    actions = [0.2 * rng.uniform(-1, 1, (4, 12)) for _ in range(30)]
    for t, a in enumerate(actions):
        if t == 10:
            hit.task.qpos[2, 9] = np.nan
        obs_r, _, _, _, info_r = ref.step(a)
        obs_h, _, _, trunc_h, info_h = hit.step(a)
        others = [0, 1, 3]
        np.testing.assert_array_equal(obs_r[others], obs_h[others])
        np.testing.assert_array_equal(ref.task.qpos[others], hit.task.qpos[others])
        if t == 10:
            assert info_h["diverged"].tolist() == [False, False, True, False]
            assert trunc_h[2] and info_h["num_diverged"][0] == 1
            assert np.isfinite(info_h["final_obs"]).all()
        assert np.isfinite(obs_h).all()
    assert hit.task.num_diverged == 1 and ref.task.num_diverged == 0


def test_gymnasium_vector_env_same_step_autoreset():
    env = gym.make_vec("Go1Friction-v0", num_envs=8, episode_length_s=0.2, autoreset_mode="SameStep", **SMALL)
    assert env.metadata["autoreset_mode"] == gym.vector.AutoresetMode.SAME_STEP
    env.reset(seed=0)
    for _ in range(10):
        obs, _, term, trunc, info = env.step(np.zeros((8, 12)))
    assert trunc.all()
    assert info["_final_obs"].all() and info["final_obs"].shape == (8, OBS_DIM)
    assert not np.array_equal(info["final_obs"], obs)


def test_sb3_vec_env_trains_ppo():
    from stable_baselines3 import PPO

    env = Go1SB3VecEnv(num_envs=16, seed=0, episode_length_s=0.3, **SMALL)
    model = PPO("MlpPolicy", env, n_steps=8, batch_size=64, n_epochs=1, verbose=0, seed=0)
    model.learn(256)
    obs = env.reset()
    _, _, dones, infos = env.step(np.zeros((16, 12)))
    assert obs.shape == (16, OBS_DIM) and len(infos) == 16
    for _ in range(20):
        _, _, dones, infos = env.step(np.zeros((16, 12)))
        if dones.any():
            i = int(np.flatnonzero(dones)[0])
            assert infos[i]["terminal_observation"].shape == (OBS_DIM,)
            assert infos[i]["TimeLimit.truncated"] is True
            break
    else:
        raise AssertionError("no episode ended")


def test_set_command_and_fixed_command():
    env = Go1Env(command=(1.0, 0.0, 0.0), **SMALL)
    obs, info = env.reset(seed=0)
    np.testing.assert_allclose(obs[44:47], [1, 0, 0])
    env.set_command([0.2, 0.1, -0.3])
    obs, *_ = env.step(np.zeros(12))
    np.testing.assert_allclose(obs[44:47], [0.2, 0.1, -0.3])


def _drawn_commands(**cfg) -> np.ndarray:
    """Every command four robots draw over 60 steps, drawn anew each step."""
    task = Go1TerrainTask(4, TaskConfig(command_resample_s=0.02, **cfg, **SMALL))
    task.seed(list(range(4)), [np.random.default_rng(i) for i in range(4)])
    task.reset()
    drawn = []
    for _ in range(60):
        task.step(np.zeros((4, 12)))
        drawn.append(task.command.copy())
    return np.concatenate(drawn)


def test_command_straight_prob_mixes_straight_draws_into_the_sampled_ones():
    ranges = {"command_vx_range": (0.6, 1.2), "command_vy_range": (-0.3, 0.3), "command_yaw_range": (-0.6, 0.6)}
    mixed = _drawn_commands(command_straight_prob=0.5, **ranges)
    straight = (mixed[:, 1] == 0) & (mixed[:, 2] == 0)
    assert 0.35 < straight.mean() < 0.65, straight.mean()
    assert ((mixed[:, 0] >= 0.6) & (mixed[:, 0] <= 1.2)).all()
    assert np.abs(mixed[~straight, 2]).max() > 0.3  # the others still turn
    assert ((_drawn_commands(command_straight_prob=1.0, **ranges)[:, 1:]) == 0).all()
    assert not ((_drawn_commands(**ranges)[:, 1:]) == 0).all(axis=1).any()
    for bad in (-0.1, 1.5):
        with pytest.raises(ValueError, match="command_straight_prob"):
            TaskConfig(command_straight_prob=bad)


def test_rgb_array_render_headless():
    env = gym.make("Go1Friction-v0", render_mode="rgb_array", **SMALL)
    env.reset(seed=0)
    img = env.render()
    assert img.shape == (480, 640, 3) and img.dtype == np.uint8 and img.std() > 10
    env.close()


def test_displacement_integrates_to_the_base_path():
    from asmp_envs.estimation.odometry import integrate_odometry

    env = Go1Env(command=(1.0, 0, 0), **SMALL)
    _, info = env.reset(seed=2)
    start, yaws, disps = info["base_pos"][:2].copy(), [info["base_yaw"]], []
    rng = np.random.default_rng(0)
    for _ in range(50):
        _, _, _, _, info = env.step(0.3 * rng.uniform(-1, 1, 12))
        disps.append(info["displacement"])
        yaws.append(info["base_yaw"])
    path = integrate_odometry(np.array(disps), np.array(yaws[:-1]), start)
    np.testing.assert_allclose(path[-1], info["base_pos"][:2], atol=1e-9)
    batched = integrate_odometry(np.stack([disps, disps], 1), np.stack([yaws[:-1]] * 2, 1))
    np.testing.assert_allclose(batched[:, 1], path - start, atol=1e-12)
    with pytest.raises(ValueError, match="do not match"):
        integrate_odometry(np.zeros((5, 2)), np.zeros(4))


def test_domain_randomisation_reaches_the_model():
    task = Go1TerrainTask(2, TaskConfig(added_mass_range=(2.0, 2.0), motor_strength_range=(0.5, 0.5), **SMALL))
    task.seed([0, 1], [np.random.default_rng(0), np.random.default_rng(1)])
    task.reset()
    m = task.model
    trunk = task.scene.trunk_body_id
    np.testing.assert_allclose(task.batch.expanded("body_mass")[:, trunk], m.body_mass[trunk] + 2.0)
    gain, force = task.batch.expanded("actuator_gainprm")[:, :, 0], task.batch.expanded("actuator_forcerange")
    np.testing.assert_allclose(gain, np.broadcast_to(0.5 * m.actuator_gainprm[:, 0], gain.shape))
    np.testing.assert_allclose(force, np.broadcast_to(0.5 * m.actuator_forcerange, force.shape))
    _, _, _, _, info = task.step(np.zeros((2, 12)), autoreset=False)
    np.testing.assert_allclose(info["added_mass"], 2.0)


def test_towed_box_is_tied_by_its_rope():
    import mujoco

    from asmp_envs.sim.scene import add_towed_box, build_scene
    from asmp_envs.sim.terrain import make_tile_world

    scene = build_scene(make_tile_world(rows=2, cols=2), add_towed_box(mass=5.0, rope_length=0.8))
    m = scene.model
    m.opt.gravity[:] = 0  # the trunk flies forward at 1 m/s; only the rope can move the box
    d = mujoco.MjData(m)
    d.qpos[2] = 0.6
    mujoco.mj_forward(m, d)
    box = m.body("payload").id
    x0 = d.xpos[box][0]
    for _ in range(200):
        d.qvel[0] = 1.0
        mujoco.mj_step(m, d)
    assert m.body("payload").mass[0] == pytest.approx(5.0)
    assert d.ten_length[m.tendon("rope").id] <= 0.8 + 0.02
    assert d.xpos[box][0] - x0 > 0.5


def test_cameras_render_and_the_overhead_camera_moves():
    env = Go1Env(render_mode="rgb_array", render_size=(120, 160), **SMALL)
    env.reset(seed=0)
    renderer = env._renderer
    views = {cam: renderer.render(0, cam) for cam in ("track", "overhead", "robot_camera")}
    for img in views.values():
        assert img.shape == (120, 160, 3) and img.std() > 5
    renderer.set_camera_pose("overhead", [4.0, 4.0, 6.0], xyaxes=[1, 0, 0, 0, 1, 0])
    moved = renderer.render(0, "overhead")
    assert np.abs(moved.astype(int) - views["overhead"].astype(int)).mean() > 5
    env.close()


@pytest.mark.parametrize(
    "env_id,kwargs",
    [("Go1Terrain-v0", {}), ("ASMP-Go1-Active-v0", {}), ("Go1Friction-v0", {"payload_mass": 2.0})],
)
def test_copies_and_pickles_continue_exactly_and_independently(env_id, kwargs):
    import copy
    import pickle

    env = gym.make(env_id, **SMALL, **kwargs)
    env.reset(seed=3)
    a = np.full(12, 0.1, np.float32)
    for _ in range(5):
        env.step(a)
    for clone in (copy.deepcopy(env), pickle.loads(pickle.dumps(env))):
        original = [env.step(a) for _ in range(15)]
        copied = [clone.step(a) for _ in range(15)]
        for (o1, r1, t1, u1, i1), (o2, r2, t2, u2, i2) in zip(original, copied, strict=True):
            np.testing.assert_array_equal(o1, o2)
            assert (r1, t1, u1) == (r2, t2, u2) and i1["terrain_friction"] == i2["terrain_friction"]
        clone.close()
        env.reset(seed=3)
        for _ in range(5):
            env.step(a)
    env.close()


def test_generic_gymnasium_and_sb3_clients():
    from gymnasium.wrappers import (
        ClipAction,
        FrameStackObservation,
        NormalizeObservation,
        RecordEpisodeStatistics,
        RescaleAction,
    )
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    env = gym.make("ASMP-Go1-Active-v0", render_mode="rgb_array", **SMALL)
    wrapped = ClipAction(
        RescaleAction(NormalizeObservation(FrameStackObservation(RecordEpisodeStatistics(env), 3)), -2.0, 2.0)
    )
    obs, _ = wrapped.reset(seed=0)
    assert obs.shape == (3, 52)
    wrapped.action_space.seed(0)
    for _ in range(3):
        wrapped.step(wrapped.action_space.sample())
    assert env.render().shape == (480, 640, 3) and copy_render_shape(env) == (480, 640, 3)
    o1, _ = env.reset(seed=9)
    o2, _ = env.reset(seed=9)
    np.testing.assert_array_equal(o1, o2)  # seeding repeats
    for _ in range(2):
        wrapped.close()  # repeated close is harmless
    vec = gym.make_vec("Go1Friction-v0", num_envs=2, vectorization_mode="async", **SMALL)
    vec.reset(seed=0)
    vec.step(vec.action_space.sample())
    vec.close()
    vec.close()
    # a fresh subprocess has not imported asmp_envs: Gymnasium's "module:id" form imports it
    sb3 = make_vec_env("asmp_envs:Go1Friction-v0", n_envs=2, seed=0, vec_env_cls=SubprocVecEnv, env_kwargs=SMALL)
    sb3.reset()
    sb3.step(np.zeros((2, 12), np.float32))
    sb3.close()


def copy_render_shape(env) -> tuple:
    import copy

    clone = copy.deepcopy(env)  # the copy makes its own OpenGL context on its first render
    try:
        return clone.render().shape
    finally:
        clone.close()


def test_feet_clearance_term_is_the_swing_height_error():
    task = Go1TerrainTask(2, TaskConfig(**SMALL))
    task.seed(range(2), [np.random.default_rng(i) for i in range(2)])
    task.reset()
    task.gait_phase[:] = 0.75  # FR and RL at mid-swing (lift 1), FL and RR at mid-stance (lift 0)
    k = task._kinematics()
    phase, kappa = task.desired_contact()
    assert np.allclose(phase[:, [0, 3]], 0.75) and np.allclose(phase[:, [1, 2]], 0.25)
    z = k["foot_pos"][..., 2]
    target = np.where(np.isclose(phase, 0.75), task.cfg.foot_clearance_height, 0.0) + go1.FOOT_RADIUS
    expected = np.sum((1 - kappa) * (target - z) ** 2, axis=1)
    term = task._reward_terms(k)["feet_clearance"]
    np.testing.assert_allclose(term, expected, rtol=1e-12)
    assert np.all(term > 2 * 0.05**2)  # the feet rest on the ground: most of the apex, on two feet
    _, _, _, _, info = task.step(np.zeros((2, 12)))
    assert np.all(info["reward_feet_clearance"] == 0)  # weight 0 by default: the paper's reward unchanged


def test_stumbling_is_a_foot_pushed_sideways_five_times_harder_than_up():
    f = np.zeros((3, 4, 3))
    f[0, 0] = [0.0, 0.0, -40.0]  # standing: held up
    f[1, 1] = [30.0, 40.0, 9.0]  # ‖F_xy‖ = 50 > 5 x 9: against the side of a bump
    f[2, 2] = [30.0, 40.0, 11.0]  # 50 < 55: a steep push, still standing on it
    s = stumbling(f)
    assert s.tolist() == [[False] * 4, [False, True, False, False], [False] * 4]


def test_foot_contact_force_is_the_world_frame_net_force_on_each_foot():
    task = Go1TerrainTask(2, TaskConfig(**{**SMALL, "roughness_levels": None}))
    task.seed(range(2), [np.random.default_rng(i) for i in range(2)])
    task.reset()
    for _ in range(100):  # settle standing on flat ground
        task.step(np.zeros((2, 12)))
    k = task._kinematics()
    f = k["foot_contact_force"]
    assert f.shape == (2, 4, 3)
    # on flat ground the normal is world z: the vertical part is the touch sensor's normal force
    assert np.all(k["foot_force"] > 10)
    np.testing.assert_allclose(np.abs(f[..., 2]), k["foot_force"], rtol=1e-6)
    assert np.all(np.linalg.norm(f[..., :2], axis=-1) < 0.5 * np.abs(f[..., 2]))  # inside the friction cone
    assert not stumbling(f).any()
