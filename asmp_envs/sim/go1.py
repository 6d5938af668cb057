"""Unitree Go1, written with MjSpec from Unitree's published kinematic and inertial parameters.

Every number the rest of the package relies on (leg order, default pose, joint ranges, torque
limits, PD gains, geom names) lives here, in one place, as in MuJoCo Playground's
``go1_constants.py``.

Sources: Unitree's Go1 URDF (``go1_description``) for link offsets, joint ranges and masses;
Unitree's motor datasheet for the torque limits (23.7 N·m hip/thigh, 35.55 N·m knee through the
1.5 : 1 knee linkage). Masses follow the URDF (trunk 5.204 kg, hip 0.680 kg, thigh 1.009 kg) with the
calf and foot rounded so that the whole robot is 12.70 kg, the figure Unitree publishes. Inertia
tensors are the URDF's principal moments, axis-aligned (the URDF's small products of inertia are
dropped, which changes nothing a controller can feel at 50 Hz).

PD gains: position actuators with Kp 35 N·m/rad and Kd 0.5 N·m·s/rad (MuJoCo Playground's Go1).
walk-these-ways uses Kp 20 in Isaac Gym, but there its actions are not bounded to ±1; in MuJoCo
with this model and Kp 20 the zero-action stance sags to about 0.2 m and tilts, while Kp 35 holds
the nominal height (``benchmarks/stance_gains.py`` measures both and writes
``benchmarks/results/stance_gains.json``). Kd is the actuator's ``kv``, so the implicitfast
integrator treats the damping implicitly and stays stable at a 5 ms step.
"""

from __future__ import annotations

import mujoco
import numpy as np

# Leg order everywhere in this package: FR, FL, RR, RL (MuJoCo Menagerie / Playground order).
LEGS = ("FR", "FL", "RR", "RL")
JOINTS_PER_LEG = ("hip", "thigh", "calf")
JOINT_NAMES = tuple(f"{leg}_{j}_joint" for leg in LEGS for j in JOINTS_PER_LEG)
FOOT_SITES = tuple(f"{leg}_foot" for leg in LEGS)
FOOT_GEOMS = tuple(f"{leg}_foot_geom" for leg in LEGS)
HIP_GEOMS = tuple(f"{leg}_hip_geom" for leg in LEGS)
THIGH_GEOMS = tuple(f"{leg}_thigh_geom" for leg in LEGS)
TRUNK_GEOM = "trunk_geom"
TRUNK_BODY = "trunk"
IMU_SITE = "imu"
ROBOT_CAMERA = "robot_camera"

# Published geometry (m).
HIP_OFFSET_X = 0.1881
HIP_OFFSET_Y = 0.04675
THIGH_OFFSET_Y = 0.08
THIGH_LENGTH = 0.213
CALF_LENGTH = 0.213
FOOT_RADIUS = 0.023

# Published masses (kg); the sum is 12.70 kg.
TRUNK_MASS = 5.204
HIP_MASS = 0.680
THIGH_MASS = 1.009
CALF_MASS = 0.136
FOOT_MASS = 0.050
FOOT_FRICTION = (1.0, 0.02, 0.01)  # unused on the terrain: a tile (priority 1) sets its contacts' friction
TOTAL_MASS = TRUNK_MASS + 4 * (HIP_MASS + THIGH_MASS + CALF_MASS + FOOT_MASS)

# Joint ranges (rad), per joint of one leg: hip abduction, thigh, knee.
JOINT_RANGE = {
    "hip": (-0.863, 0.863),
    "thigh": (-0.686, 4.501),
    "calf": (-2.818, -0.888),
}
TORQUE_LIMIT = {"hip": 23.7, "thigh": 23.7, "calf": 35.55}
# Rotor inertia 1.118e-4 kg·m² times the gear ratio squared (6.33 hip/thigh, 9.1 knee).
ARMATURE = {"hip": 0.0045, "thigh": 0.0045, "calf": 0.0093}

KP = 35.0
KD = 0.5

# Default (stance) pose, FR FL RR RL x (hip, thigh, calf). Hip sign mirrors left and right.
DEFAULT_POSE = np.array([0.1, 0.9, -1.8, -0.1, 0.9, -1.8, 0.1, 0.9, -1.8, -0.1, 0.9, -1.8])
# Trunk height above flat ground in the default pose with the feet touching (computed below).
NOMINAL_HEIGHT = float(THIGH_LENGTH * np.cos(0.9) + CALF_LENGTH * np.cos(0.9 - 1.8) + FOOT_RADIUS)

JOINT_LOWER = np.array([JOINT_RANGE[j][0] for _ in LEGS for j in JOINTS_PER_LEG])
JOINT_UPPER = np.array([JOINT_RANGE[j][1] for _ in LEGS for j in JOINTS_PER_LEG])
TORQUE_LIMITS = np.array([TORQUE_LIMIT[j] for _ in LEGS for j in JOINTS_PER_LEG])

# Collision filtering: the robot's geoms (contype 1, conaffinity 0) touch only geoms with
# conaffinity 1, which the terrain has. No robot-robot or leg-leg pairs: they cost time and the
# paper's task does not need them.
ROBOT_CONTYPE, ROBOT_CONAFFINITY = 1, 0

_TRUNK_INERTIA = (0.0168101, 0.0630105, 0.0716565)
_HIP_INERTIA = (0.000469, 0.000804, 0.000504)
_THIGH_INERTIA = (0.00552, 0.00566, 0.00105)
_CALF_INERTIA = (0.00223, 0.00222, 0.0000322)

_GREY = (0.25, 0.25, 0.27, 1.0)
_DARK = (0.08, 0.08, 0.09, 1.0)
_ACCENT = (0.85, 0.55, 0.1, 1.0)


def _collision(geom: mujoco.MjsGeom) -> None:
    geom.contype = ROBOT_CONTYPE
    geom.conaffinity = ROBOT_CONAFFINITY
    geom.condim = 3
    geom.priority = 0  # the terrain (priority 1) sets the contact's friction


def _visual(geom: mujoco.MjsGeom) -> None:
    geom.contype = 0
    geom.conaffinity = 0
    geom.group = 2
    geom.density = 0  # visuals never change the published masses


def add_go1(spec: mujoco.MjSpec, height: float = NOMINAL_HEIGHT + 0.02) -> mujoco.MjsBody:
    """Add the Go1 (trunk with a free joint, four legs, sensors, actuators) to ``spec``.

    Returns the trunk body, to which callers may attach more bodies (see ``scene.add_payload``).
    """
    trunk = spec.worldbody.add_body(name=TRUNK_BODY, pos=[0, 0, height])
    trunk.add_freejoint(name="root")
    trunk.mass = TRUNK_MASS
    trunk.ipos = [0.0223, 0.002, -0.0005]
    trunk.inertia = _TRUNK_INERTIA
    trunk.explicitinertial = True
    g = trunk.add_geom(name=TRUNK_GEOM, type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.1881, 0.04675, 0.057])
    _collision(g)
    g.rgba = _GREY
    g = trunk.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.03, 0.04, 0.01], pos=[0.19, 0, 0.02], rgba=_ACCENT)
    _visual(g)
    trunk.add_site(name=IMU_SITE, pos=[0, 0, 0], size=[0.01, 0.01, 0.01])
    # Robot-mounted camera: front of the trunk, pitched down 20 degrees, looking forward (+x).
    # MuJoCo cameras look along their -z axis with +y up: xyaxes maps camera x to world -y.
    pitch = np.deg2rad(20.0)
    trunk.add_camera(
        name=ROBOT_CAMERA,
        pos=[0.25, 0, 0.06],
        xyaxes=[0, -1, 0, np.sin(pitch), 0, np.cos(pitch)],
        fovy=75.0,
    )

    for leg in LEGS:
        front = leg[0] == "F"
        right = leg[1] == "R"
        sx = 1.0 if front else -1.0
        sy = -1.0 if right else 1.0
        hip = trunk.add_body(name=f"{leg}_hip", pos=[sx * HIP_OFFSET_X, sy * HIP_OFFSET_Y, 0])
        hip.mass, hip.ipos, hip.inertia = HIP_MASS, [-0.0049 * sx, 0.0076 * -sy, 0], _HIP_INERTIA
        hip.explicitinertial = True
        _add_joint(hip, f"{leg}_hip_joint", [1, 0, 0], "hip")
        g = hip.add_geom(
            name=f"{leg}_hip_geom",
            type=mujoco.mjtGeom.mjGEOM_CYLINDER,
            size=[0.046, 0.02, 0],
            pos=[0, sy * 0.045, 0],
            quat=[np.sqrt(0.5), np.sqrt(0.5), 0, 0],
            rgba=_DARK,
        )
        _collision(g)

        thigh = hip.add_body(name=f"{leg}_thigh", pos=[0, sy * THIGH_OFFSET_Y, 0])
        thigh.mass, thigh.ipos = THIGH_MASS, [-0.003, -sy * 0.019, -0.031]
        thigh.inertia = _THIGH_INERTIA
        thigh.explicitinertial = True
        _add_joint(thigh, f"{leg}_thigh_joint", [0, 1, 0], "thigh")
        g = thigh.add_geom(
            name=f"{leg}_thigh_geom",
            type=mujoco.mjtGeom.mjGEOM_CAPSULE,
            size=[0.022, 0, 0],
            fromto=[0, 0, -0.02, 0, 0, -THIGH_LENGTH + 0.03],
            rgba=_GREY,
        )
        _collision(g)

        calf = thigh.add_body(name=f"{leg}_calf", pos=[0, 0, -THIGH_LENGTH])
        calf.mass, calf.ipos = CALF_MASS + FOOT_MASS, [0.004, 0, -0.13]
        calf.inertia = _CALF_INERTIA
        calf.explicitinertial = True
        _add_joint(calf, f"{leg}_calf_joint", [0, 1, 0], "calf")
        g = calf.add_geom(
            type=mujoco.mjtGeom.mjGEOM_CAPSULE,
            size=[0.012, 0, 0],
            fromto=[0, 0, 0, 0, 0, -CALF_LENGTH + 0.02],
            rgba=_DARK,
        )
        _visual(g)
        g = calf.add_geom(
            name=f"{leg}_foot_geom",
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            size=[FOOT_RADIUS, 0, 0],
            pos=[0, 0, -CALF_LENGTH],
            rgba=_DARK,
        )
        _collision(g)
        g.friction = list(FOOT_FRICTION)
        g.density = 0
        # The touch sensor's site is a little larger than the foot, so it sees the foot's contact.
        calf.add_site(
            name=f"{leg}_foot",
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            size=[FOOT_RADIUS + 0.003, 0, 0],
            pos=[0, 0, -CALF_LENGTH],
            rgba=[0, 0, 0, 0],
        )

    for name in JOINT_NAMES:
        kind = name.split("_")[1]
        act = spec.add_actuator(name=name.replace("_joint", ""), target=name)
        act.trntype = mujoco.mjtTrn.mjTRN_JOINT
        act.set_to_position(kp=KP, kv=KD)
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = [-TORQUE_LIMIT[kind], TORQUE_LIMIT[kind]]
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_FALSE

    _add_sensors(spec)
    return trunk


def _add_joint(body: mujoco.MjsBody, name: str, axis: list[float], kind: str) -> None:
    j = body.add_joint(name=name, type=mujoco.mjtJoint.mjJNT_HINGE, axis=axis)
    j.range = list(JOINT_RANGE[kind])
    j.limited = mujoco.mjtLimited.mjLIMITED_TRUE
    j.armature = ARMATURE[kind]


# Sensor names and the slices of sensordata they fill are read back from the compiled model.
SENSORS = {
    "gyro": (mujoco.mjtSensor.mjSENS_GYRO, IMU_SITE),
    "accelerometer": (mujoco.mjtSensor.mjSENS_ACCELEROMETER, IMU_SITE),
    "velocimeter": (mujoco.mjtSensor.mjSENS_VELOCIMETER, IMU_SITE),
    "orientation": (mujoco.mjtSensor.mjSENS_FRAMEQUAT, IMU_SITE),
    **{f"{leg}_touch": (mujoco.mjtSensor.mjSENS_TOUCH, f"{leg}_foot") for leg in LEGS},
    **{f"{leg}_foot_vel": (mujoco.mjtSensor.mjSENS_FRAMELINVEL, f"{leg}_foot") for leg in LEGS},
    **{f"{leg}_foot_pos": (mujoco.mjtSensor.mjSENS_FRAMEPOS, f"{leg}_foot") for leg in LEGS},
}
# Contact sensors ("found" = number of contacts) for the bodies whose contact the task watches:
# hips and thighs (the paper's collision penalty) and the trunk (a fall).
CONTACT_BODIES = (
    *(f"{leg}_hip" for leg in LEGS),
    *(f"{leg}_thigh" for leg in LEGS),
    TRUNK_BODY,
)


def _add_sensors(spec: mujoco.MjSpec) -> None:
    for name, (kind, site) in SENSORS.items():
        spec.add_sensor(name=name, type=kind, objtype=mujoco.mjtObj.mjOBJ_SITE, objname=site)
    for name in JOINT_NAMES:
        spec.add_sensor(
            name=f"{name}_pos",
            type=mujoco.mjtSensor.mjSENS_JOINTPOS,
            objtype=mujoco.mjtObj.mjOBJ_JOINT,
            objname=name,
        )
        spec.add_sensor(
            name=f"{name}_vel",
            type=mujoco.mjtSensor.mjSENS_JOINTVEL,
            objtype=mujoco.mjtObj.mjOBJ_JOINT,
            objname=name,
        )
    for body in CONTACT_BODIES:
        s = spec.add_sensor(
            name=f"{body}_contact",
            type=mujoco.mjtSensor.mjSENS_CONTACT,
            objtype=mujoco.mjtObj.mjOBJ_BODY,
            objname=body,
        )
        s.intprm = [1, 0, 1]  # data = found (bit 0), reduce = none, num = 1
    # The net contact force on each foot in the world frame (reduce = netforce gives the world axes:
    # checked on a resting box on a 30° slope): legged_gym's stumble test compares its horizontal and
    # vertical parts.
    for leg in LEGS:
        s = spec.add_sensor(
            name=f"{leg}_foot_contact_force",
            type=mujoco.mjtSensor.mjSENS_CONTACT,
            objtype=mujoco.mjtObj.mjOBJ_GEOM,
            objname=f"{leg}_foot_geom",
        )
        s.intprm = [2, 3, 1]  # data = force (bit 1), reduce = netforce, num = 1
