"""The Go1 model against Unitree's published parameters, and its zero-action stance."""

import mujoco
import numpy as np
import pytest

from asmp_envs.sim import go1
from asmp_envs.sim.scene import build_scene
from asmp_envs.sim.terrain import make_tile_world
from asmp_envs.tasks.config import TaskConfig
from asmp_envs.tasks.locomotion import Go1TerrainTask


@pytest.fixture(scope="module")
def model():
    return build_scene(make_tile_world(rows=2, cols=2)).model


def test_masses(model):
    assert mujoco.mj_getTotalmass(model) == pytest.approx(12.7, rel=0.01)
    assert model.body("trunk").mass[0] == pytest.approx(5.2, rel=0.01)


def test_link_lengths_and_hip_offsets(model):
    for leg in go1.LEGS:
        sx = 1 if leg[0] == "F" else -1
        sy = -1 if leg[1] == "R" else 1
        np.testing.assert_allclose(model.body(f"{leg}_hip").pos, [sx * 0.188, sy * 0.047, 0], atol=1e-3)
        np.testing.assert_allclose(model.body(f"{leg}_calf").pos, [0, 0, -0.213], atol=1e-6)
        foot = model.geom(f"{leg}_foot_geom")
        assert foot.bodyid[0] == model.body(f"{leg}_calf").id
        np.testing.assert_allclose(foot.pos, [0, 0, -0.213], atol=1e-6)


def test_joint_ranges_and_torque_limits(model):
    expected_range = {"hip": (-0.863, 0.863), "thigh": (-0.686, 4.501), "calf": (-2.818, -0.888)}
    expected_torque = {"hip": 23.7, "thigh": 23.7, "calf": 35.55}
    assert model.nu == 12
    for name in go1.JOINT_NAMES:
        kind = name.split("_")[1]
        np.testing.assert_allclose(model.joint(name).range, expected_range[kind])
        act = model.actuator(name.replace("_joint", ""))
        assert model.joint(act.trnid[0]).name == name
        np.testing.assert_allclose(act.forcerange, [-expected_torque[kind], expected_torque[kind]])
        assert act.gainprm[0] == go1.KP and act.biasprm[2] == -go1.KD


def test_sensors_cameras_and_collision_geoms(model):
    names = {model.sensor(i).name for i in range(model.nsensor)}
    for required in (
        "gyro",
        "accelerometer",
        "orientation",
        "FR_touch",
        "RL_foot_vel",
        "FR_hip_joint_pos",
    ):
        assert required in names
    for cam in ("robot_camera", "overhead", "track"):
        assert model.camera(cam).id >= 0
    colliding = {model.geom(g).name for g in range(model.ngeom) if model.geom_contype[g]}
    for leg in go1.LEGS:
        assert {f"{leg}_foot_geom", f"{leg}_hip_geom", f"{leg}_thigh_geom"} <= colliding
    assert "trunk_geom" in colliding


def test_zero_action_stands_20s_at_nominal_height():
    cfg = TaskConfig(
        friction_range=(1.0, 1.0), added_mass_range=(0, 0), motor_strength_range=(1, 1),
        joint_noise=0.0, command=(0, 0, 0),
    )  # fmt: skip
    task = Go1TerrainTask(1, cfg)
    task.seed([0], [np.random.default_rng(0)])
    task.reset()
    heights, tilts = [], []
    for _ in range(task.max_episode_steps):
        _, _, term, trunc, info = task.step(np.zeros((1, 12)), autoreset=False)
        assert not term[0]
        heights.append(info["base_pos"][0, 2])
        tilts.append(np.arccos(-task._kinematics()["gravity"][0, 2]))
    assert trunc[0]  # the 20 s time limit
    settled = np.array(heights[50:])
    # Within 12 % of the kinematic height of the default pose (Kp 35 sags about 3 cm).
    assert settled.min() > 0.88 * go1.NOMINAL_HEIGHT
    assert settled.max() < go1.NOMINAL_HEIGHT + 0.01
    assert settled.std() < 2e-3
    assert max(tilts[50:]) < np.deg2rad(6)
