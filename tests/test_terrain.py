"""Friction really governs the foot contact; tiles, layouts and roughness are what they say."""

import mujoco
import numpy as np
import pytest

from asmp_envs.sim import go1
from asmp_envs.sim.scene import build_scene
from asmp_envs.sim.terrain import TERRAIN_TYPES, TYPE_NAMES, make_tile_world
from asmp_envs.tasks.config import TaskConfig
from asmp_envs.tasks.locomotion import Go1TerrainTask


def _foot_contact_mu(task, sim):
    """(tile geom, μ) of every foot-tile contact of one simulation, read from data.contact."""
    m = task.batch.get_model(sim)
    d = task.batch.get_data(sim)
    mujoco.mj_forward(m, d)
    feet = set(task.scene.foot_geom_ids.tolist())
    tiles = set(task.scene.tile_geom_ids.tolist())
    out = []
    for c in d.contact[: d.ncon]:
        g = set(c.geom.tolist())
        if g & feet and g & tiles:
            out.append(((g & tiles).pop(), c.friction[0]))
    return out


def test_effective_contact_mu_equals_tile_mu_for_every_type():
    layout = [list(TYPE_NAMES)]
    task = Go1TerrainTask(
        len(TYPE_NAMES),
        TaskConfig(
            tile_layout=layout,
            friction_source="type",
            spawn_margin=1.0,
            edge_margin=0.1,
            tile_size=3.0,
        ),
    )
    task.seed(range(task.num_robots), [np.random.default_rng(i) for i in range(task.num_robots)])
    for i in range(task.num_robots):
        task.reset([i], {"spawn_xy": task.world.tile_centers[i]})
    for _ in range(10):
        task.step(np.zeros((task.num_robots, 12)), autoreset=False)
    for i, name in enumerate(TYPE_NAMES):
        contacts = _foot_contact_mu(task, i)
        assert len(contacts) >= 3, name
        for geom, mu in contacts:
            assert geom == task.scene.tile_geom_ids[i]
            assert mu == pytest.approx(TERRAIN_TYPES[name].friction), name


def test_per_robot_sampled_friction_reaches_the_contact():
    task = Go1TerrainTask(3, TaskConfig(tile_rows=4, tile_cols=4, spawn_margin=1.5))
    task.seed(range(3), [np.random.default_rng(i) for i in range(3)])
    task.reset()
    task.step(np.zeros((3, 12)), autoreset=False)
    _, _, _, _, info = task.step(np.zeros((3, 12)), autoreset=False)
    mus = []
    for i in range(3):
        for geom, mu in _foot_contact_mu(task, i):
            tile = int(np.flatnonzero(task.scene.tile_geom_ids == geom)[0])
            assert mu == pytest.approx(task.tile_friction[i, tile])
            mus.append(mu)
        assert 0.25 <= info["terrain_friction"][i] <= 3.0
    assert len(set(np.round(mus, 6))) > 1  # robots really differ


def test_robot_friction_source_gives_one_mu_per_robot_and_episode():
    task = Go1TerrainTask(4, TaskConfig(tile_rows=4, tile_cols=4, spawn_margin=1.5, friction_source="robot"))
    task.seed(range(4), [np.random.default_rng(i) for i in range(4)])
    task.reset()
    first = task.tile_friction.copy()
    assert np.all(first == first[:, :1])  # every tile of a robot's world has its μ
    assert len(np.unique(first[:, 0])) == 4 and np.all((first >= 0.25) & (first <= 3.0))
    task.step(np.zeros((4, 12)), autoreset=False)
    _, _, _, _, info = task.step(np.zeros((4, 12)), autoreset=False)
    np.testing.assert_allclose(info["terrain_friction"], first[:, 0])
    for i in range(4):
        for _, mu in _foot_contact_mu(task, i):
            assert mu == pytest.approx(first[i, 0])
    task.reset([1])
    assert task.tile_friction[1, 0] != first[1, 0] and np.all(task.tile_friction[1] == task.tile_friction[1, 0])
    np.testing.assert_array_equal(task.tile_friction[[0, 2, 3]], first[[0, 2, 3]])
    with pytest.raises(ValueError, match="friction_source must be one of"):
        TaskConfig(friction_source="robots")


def _slide_on_slope(mu, slope_deg=30.0, seconds=1.0):
    """A block of foot material on a tile of friction mu, on a slope (gravity tilted)."""

    def block(spec, trunk):
        body = spec.worldbody.add_body(name="block", pos=[0, 0, 0.051])
        body.add_freejoint()
        g = body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.05, 0.05, 0.05], mass=1.0)
        g.contype, g.conaffinity, g.priority = go1.ROBOT_CONTYPE, go1.ROBOT_CONAFFINITY, 0
        g.friction = [1.0, 0.02, 0.01]  # foot material; the tile's priority must win

    scene = build_scene(make_tile_world(rows=1, cols=1, tile_size=20.0, layout=[["dirt"]]), block)
    m = scene.model
    m.geom_friction[scene.tile_geom_ids[0], 0] = mu
    a = np.deg2rad(slope_deg)
    m.opt.gravity[:] = [9.81 * np.sin(a), 0, -9.81 * np.cos(a)]  # a slope rising towards -x
    d = mujoco.MjData(m)
    d.qpos[2] = 3.0  # the robot hangs out of the way
    jb = m.joint(m.body("block").jntadr[0]).qposadr[0]
    d.qpos[jb : jb + 3] = [0, 0, 0.05]
    x0 = d.qpos[jb]
    for _ in range(int(seconds / m.opt.timestep)):
        mujoco.mj_step(m, d)
    return abs(d.qpos[jb] - x0)


def test_slope_slip_depends_on_friction():
    assert _slide_on_slope(3.0) < 0.01
    assert _slide_on_slope(0.25) > 0.5


def test_explicit_layout_and_roughness_grid():
    world = make_tile_world(layout=[["ice", "grass"], ["brick", "gravel"]], roughness=[[0, 0.02], [0.04, 0]])
    assert world.rows == world.cols == 2
    np.testing.assert_allclose(world.type_frictions(), [0.25, 3.0, 2.08, 1.17])
    assert (world.hfield_of_tile >= 0).sum() == 2
    scene = build_scene(world)
    m = scene.model
    assert m.geom_type[scene.tile_geom_ids[1]] == mujoco.mjtGeom.mjGEOM_HFIELD
    assert m.geom_type[scene.tile_geom_ids[0]] == mujoco.mjtGeom.mjGEOM_BOX
    d = mujoco.MjData(m)
    d.qpos[0:3] = [10, 10, 3]  # the robot out of the rays' way
    mujoco.mj_forward(m, d)
    # heights under the rough tile span about its roughness; the flat one is level at 0
    hs = []
    for x in np.linspace(0.1, 1.9, 25):
        for y in np.linspace(-1.9, -0.1, 25):
            geomid = np.array([-1], dtype=np.int32)
            dist = mujoco.mj_ray(m, d, np.array([x, y, 1.0]), np.array([0, 0, -1.0]), None, 1, -1, geomid)
            hs.append(1.0 - dist)
    assert 0.012 < np.ptp(hs) <= 0.02 + 1e-6
    assert abs(np.mean(hs)) < 0.006


def test_tile_at_and_reset_options():
    task = Go1TerrainTask(2, TaskConfig(tile_rows=3, tile_cols=3, spawn_margin=1.0, edge_margin=0.5))
    task.seed([0, 1], [np.random.default_rng(0), np.random.default_rng(1)])
    grid = [["ice", "grass", "ice"], ["brick", "dirt", "ice"], ["ice", "ice", "pavement"]]
    task.reset(options={"tile_types": grid, "spawn_xy": [0.0, 0.0]})
    assert task.world.tile_at(np.array([0.0, 0.0])) == 4
    np.testing.assert_allclose(task.tile_friction[:, 4], 0.8)
    task.reset([1], options={"tile_friction": 0.6})
    np.testing.assert_allclose(task.tile_friction[1], 0.6)
    _, _, _, _, info = task.step(np.zeros((2, 12)), autoreset=False)
    assert info["terrain_friction"][0] == pytest.approx(0.8)
    assert (info["foot_tile"][0] == 4).all()
    with pytest.raises(ValueError, match="unknown terrain type"):
        task.reset(options={"tile_types": [["lava"] * 3] * 3})
    with pytest.raises(ValueError, match="unknown reset options"):
        task.reset(options={"friction": 1.0})


def test_payload_box_touches_each_tile_with_the_tiles_mu():
    """payload_mass tows a box of foot material: its contact with a tile takes the tile's μ."""
    from asmp_envs.sim.scene import PAYLOAD_GEOM, payload_offset

    task = Go1TerrainTask(3, TaskConfig(tile_rows=4, tile_cols=4, spawn_margin=1.5, payload_mass=1.0))
    task.seed(range(3), [np.random.default_rng(i) for i in range(3)])
    task.reset()
    a = task._payload_qpos
    trunk_to_box = np.linalg.norm(task.qpos[:, a : a + 2] - task.qpos[:, 0:2], axis=1)
    np.testing.assert_allclose(trunk_to_box, abs(payload_offset()), rtol=1e-9)  # behind each robot
    for _ in range(10):
        task.step(np.zeros((3, 12)), autoreset=False)
    box = task.model.geom(PAYLOAD_GEOM).id
    assert task.model.body_mass[task.model.geom_bodyid[box]] == pytest.approx(1.0)
    seen = 0
    for i in range(3):
        m, d = task.batch.get_model(i), task.batch.get_data(i)
        mujoco.mj_forward(m, d)
        for c in d.contact[: d.ncon]:
            if box in (c.geom1, c.geom2):
                geom = c.geom2 if c.geom1 == box else c.geom1
                tile = int(np.flatnonzero(task.scene.tile_geom_ids == geom)[0])
                assert c.friction[0] == pytest.approx(task.tile_friction[i, tile])
                seen += 1
    assert seen >= 3  # every box rests on the ground
    with pytest.raises(ValueError, match="payload_mass"):
        TaskConfig(payload_mass=-1.0)


def test_payload_mass_is_a_json_env_kwarg():
    import json

    import gymnasium as gym

    import asmp_envs  # noqa: F401

    env = gym.make("Go1Friction-v0", payload_mass=1.0, tile_rows=4, tile_cols=4, spawn_margin=1.5)
    assert json.loads(json.dumps(env.spec.kwargs))["payload_mass"] == 1.0
    env.reset(seed=0)
    obs, *_ = env.step(env.action_space.sample())
    assert obs.shape == env.observation_space.shape  # the robot's observation is unchanged by the box
    env.close()


def test_mujoco_warnings_go_to_the_chosen_log_file(tmp_path, monkeypatch):
    from asmp_envs.sim import set_mujoco_log_file

    previous = mujoco.MjLogConfig.get().logfile
    monkeypatch.chdir(tmp_path)
    try:
        set_mujoco_log_file(tmp_path / "run" / "MUJOCO_LOG.TXT")
        (tmp_path / "run").mkdir()
        m = mujoco.MjModel.from_xml_string(
            "<mujoco><worldbody><body><freejoint/><geom size='.1'/></body></worldbody></mujoco>"
        )
        d = mujoco.MjData(m)
        d.qpos[0] = np.nan
        mujoco.mj_step(m, d)
    finally:
        set_mujoco_log_file(previous)
    assert "unstable" in (tmp_path / "run" / "MUJOCO_LOG.TXT").read_text()
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()


def test_friction_redrawn_within_an_episode_reaches_the_simulation_at_its_interval():
    from asmp_envs.envs.vector import Go1VectorEnv

    env = Go1VectorEnv(num_envs=3, tile_rows=6, tile_cols=6, friction_source="robot", friction_redraw_s=0.1)
    env.reset(seed=0)
    task = env.task
    before = task.tile_friction.copy()
    steps = int(round(0.1 / task.dt))
    for t in range(1, steps + 1):
        env.step(np.zeros((3, 12)))
        if t < steps:
            np.testing.assert_array_equal(task.tile_friction, before)
    after = task.tile_friction
    assert not np.allclose(after[:, 0], before[:, 0])
    assert np.all(after == after[:, :1])  # still one μ per robot
    model_mu = task.geom_friction[:, task.scene.tile_geom_ids, 0]
    np.testing.assert_array_equal(model_mu, after)  # what the contacts will use
    fixed = Go1VectorEnv(num_envs=1, tile_rows=6, tile_cols=6, friction_source="robot", friction_redraw_s=0.1)
    fixed.reset(seed=0, options={"tile_friction": 1.5})  # an explicit μ is never redrawn
    for _ in range(2 * steps):
        fixed.step(np.zeros((1, 12)))
    assert np.all(fixed.task.tile_friction == 1.5)
    with pytest.raises(ValueError, match="friction_redraw_s"):
        Go1VectorEnv(num_envs=1, tile_rows=6, tile_cols=6, friction_source="type", friction_redraw_s=1.0)


def test_friction_redraw_intervals_drawn_from_a_range_per_robot():
    from asmp_envs.envs.vector import Go1VectorEnv

    env = Go1VectorEnv(num_envs=6, tile_rows=6, tile_cols=6, friction_source="robot", friction_redraw_s=(0.1, 0.4))
    env.reset(seed=0)
    task = env.task
    lo, hi = int(round(0.1 / task.dt)), int(round(0.4 / task.dt))
    first = task.friction_timer.copy()
    assert np.all((lo <= first) & (first <= hi)) and len(set(first.tolist())) > 1  # per robot, in the range
    before = task.tile_friction[:, 0].copy()
    for t in range(1, int(first.max()) + 1):
        env.step(np.zeros((6, 12)))
        changed = task.tile_friction[:, 0] != before
        np.testing.assert_array_equal(changed, first <= t)  # each robot at its own interval
    assert np.all((1 <= task.friction_timer) & (task.friction_timer <= hi))  # the next ones drawn again
    fixed = Go1VectorEnv(num_envs=6, tile_rows=6, tile_cols=6, friction_source="robot", friction_redraw_s=0.1)
    fixed.reset(seed=0)  # a fixed interval draws nothing: the robots' μ are those of no redraw
    plain = Go1VectorEnv(num_envs=6, tile_rows=6, tile_cols=6, friction_source="robot")
    plain.reset(seed=0)
    np.testing.assert_array_equal(fixed.task.tile_friction, plain.task.tile_friction)
    np.testing.assert_array_equal(fixed.task.spawn_xy, plain.task.spawn_xy)
    for bad in ((0.0, 1.0), (2.0, 1.0), (1.0, float("inf")), -1.0):
        with pytest.raises(ValueError, match="friction_redraw_s"):
            Go1VectorEnv(num_envs=1, tile_rows=6, tile_cols=6, friction_source="robot", friction_redraw_s=bad)


def test_terrain_curriculum_bands_the_world_and_moves_robots_as_legged_gym_does():
    from asmp_envs.envs.vector import Go1VectorEnv

    levels = (0.01, 0.02, 0.03, 0.04)
    env = Go1VectorEnv(num_envs=6, tile_rows=6, tile_cols=10, roughness_levels=levels, terrain_curriculum=True,
                       spawn_margin=1.0)  # fmt: skip
    env.reset(seed=0)
    task = env.task
    rough = task.world.roughness
    assert (rough == rough[:1]).all()  # every row alike: the bands are columns
    np.testing.assert_array_equal(rough[0], [0, 0, 0.01, 0.01, 0.02, 0.02, 0.03, 0.03, 0.04, 0.04])  # west to east
    assert set(task.terrain_level) <= {0, 1, 2}  # robots start in the lower half of the 5 levels
    for i in range(6):  # each starts in its level's band
        assert rough[0, task.world.tile_at(task.spawn_xy[i]) % 10] == (0.0, *levels)[task.terrain_level[i]]
    _, _, _, _, info = env.step(np.zeros((6, 12)))
    np.testing.assert_array_equal(info["terrain_level"], task.terrain_level)

    def end_episodes(walked_m, command):
        task.terrain_level[:] = 2
        for i in range(6):
            task.command[i] = command
            task.qpos[i, 0:2] = task.spawn_xy[i] + (walked_m, 0.0)
        task.reset()
        return task.terrain_level.copy()

    assert (end_episodes(4.5, (1.0, 0, 0)) == 3).all()  # walked more than curriculum_promote_m (4 m): up
    assert (end_episodes(2.0, (1.0, 0, 0)) == 1).all()  # less than half of 1 m/s × 20 s: down
    assert (end_episodes(2.0, (0.1, 0, 0)) == 2).all()  # neither: stays
    task.terrain_level[:] = 4
    for i in range(6):
        task.qpos[i, 0:2] = task.spawn_xy[i] + (4.5, 0.0)
    task.reset()  # past the last level: a random one
    assert set(task.terrain_level) <= set(range(5)) and len(set(task.terrain_level)) > 1
    off = Go1VectorEnv(num_envs=1, tile_rows=6, tile_cols=10, roughness_levels=levels)
    off.reset(seed=0)
    assert "terrain_level" not in off.step(np.zeros((1, 12)))[4]  # off by default
    for kwargs, match in [({"roughness_levels": None}, "roughness_levels"), ({"tile_cols": 4}, "column per level"),
                          ({"tile_roughness": [[0.0] * 10] * 6}, "tile_roughness")]:  # fmt: skip
        with pytest.raises(ValueError, match=match):
            TaskConfig(**{"tile_rows": 6, "tile_cols": 10, "roughness_levels": levels, "terrain_curriculum": True,
                          **kwargs})  # fmt: skip
