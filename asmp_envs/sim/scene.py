"""The scene: Go1 + tiled terrain + cameras + lights, built with MjSpec and compiled once.

Adding bodies to the scene: pass ``extra_bodies``, a callable that receives the ``MjSpec`` and the
Go1 trunk body before compilation and adds whatever it needs. ``add_towed_box`` is the example the
payload-dragging work uses: a box with a free joint tied to the trunk by a rope (a spatial tendon
with an upper length limit). Added geoms should keep ``contype=1, conaffinity=0`` to touch the
terrain and nothing else; the robot's state stays first in ``qpos``/``qvel`` because the robot is
added first.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np

from asmp_envs.sim import go1
from asmp_envs.sim.terrain import TileWorld, add_terrain

PHYSICS_DT = 0.005
OVERHEAD_CAMERA = "overhead"
TRACKING_CAMERA = "track"
NEAR_CLIP_M = 0.02  # m: every camera renders from 2 cm on (the robot camera sits about 0.3 m above ground)


@dataclass
class Scene:
    """A compiled scene and the ids the task reads every step."""

    model: mujoco.MjModel
    world: TileWorld
    tile_geom_ids: np.ndarray  # (num_tiles,) geom id of each tile, flat tile order
    foot_geom_ids: np.ndarray  # (4,)
    joint_qpos_adr: np.ndarray  # (12,)
    joint_dof_adr: np.ndarray  # (12,)
    trunk_body_id: int
    sensor_slices: dict[str, slice]

    def sensor(self, sensordata: np.ndarray, name: str) -> np.ndarray:
        """The columns of a batch's (N, nsensordata) array that belong to sensor ``name``."""
        return sensordata[:, self.sensor_slices[name]]


def build_scene(
    world: TileWorld,
    extra_bodies: Callable[[mujoco.MjSpec, mujoco.MjsBody], None] | None = None,
    overhead_camera_pos: tuple[float, float, float] = (0.0, 0.0, 12.0),
    solver_iterations: int = 10,
) -> Scene:
    spec = mujoco.MjSpec()
    spec.modelname = "go1_tiled_terrain"
    spec.compiler.degree = False  # joint ranges are in radians
    opt = spec.option
    opt.timestep = PHYSICS_DT
    opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    opt.solver = mujoco.mjtSolver.mjSOL_PGS
    opt.iterations = solver_iterations
    opt.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.visual.global_.offwidth = 640
    spec.visual.global_.offheight = 480
    spec.visual.quality.shadowsize = 2048

    sky = spec.add_texture(name="sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX, width=64, height=64)
    sky.builtin = mujoco.mjtBuiltin.mjBUILTIN_GRADIENT
    sky.rgb1 = [0.55, 0.7, 0.9]
    sky.rgb2 = [0.1, 0.15, 0.25]
    spec.worldbody.add_light(
        name="sun",
        pos=[0, 0, 20],
        dir=[0.3, 0.2, -1],
        type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
        castshadow=1,
    )

    tile_names = add_terrain(spec, world)
    trunk = go1.add_go1(spec)
    # Overhead camera looking straight down (-z), image up = +y; move it with set_camera_pose.
    spec.worldbody.add_camera(name=OVERHEAD_CAMERA, pos=list(overhead_camera_pos), xyaxes=[1, 0, 0, 0, 1, 0], fovy=60.0)
    spec.worldbody.add_camera(
        name=TRACKING_CAMERA,
        pos=[-1.6, -1.6, 1.2],
        xyaxes=[1, -1, 0, 0.35, 0.35, 1],
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        fovy=50.0,
    )
    spec.worldbody.find_child(OVERHEAD_CAMERA)  # sanity: names are unique
    if extra_bodies is not None:
        extra_bodies(spec, trunk)

    model = spec.compile()
    # MuJoCo's near clipping plane is vis.map.znear × the model's extent: 1 % of a 32 m world is 0.33 m,
    # so the robot camera (about 0.3 m up) lost the ground right below and ahead of it (rendered as sky).
    model.vis.map.znear = NEAR_CLIP_M / model.stat.extent
    tile_ids = np.array([model.geom(n).id for n in tile_names])
    sensor_slices = {}
    for s in range(model.nsensor):
        adr, dim = model.sensor_adr[s], model.sensor_dim[s]
        sensor_slices[model.sensor(s).name] = slice(int(adr), int(adr + dim))
    return Scene(
        model=model,
        world=world,
        tile_geom_ids=tile_ids,
        foot_geom_ids=np.array([model.geom(n).id for n in go1.FOOT_GEOMS]),
        joint_qpos_adr=np.array([model.joint(n).qposadr[0] for n in go1.JOINT_NAMES]),
        joint_dof_adr=np.array([model.joint(n).dofadr[0] for n in go1.JOINT_NAMES]),
        trunk_body_id=model.body(go1.TRUNK_BODY).id,
        sensor_slices=sensor_slices,
    )


PAYLOAD_BODY, PAYLOAD_JOINT, PAYLOAD_GEOM = "payload", "payload_root", "payload_geom"
# Half-sizes (m) of a low sled: a taller box (0.2, 0.15, 0.1) pulled at mid-height tipped over and
# tumbled at μ above about 2 (friction at its base times its half-height beat its weight times its
# half-length), which made dragging faster on grippier ground.
PAYLOAD_SIZE = (0.25, 0.15, 0.04)
ROPE_LENGTH = 0.8
ROPE_TRUNK_X = -0.2  # the rope's anchor on the trunk, trunk frame (m)


def payload_offset(size: tuple[float, float, float] = PAYLOAD_SIZE, rope_length: float = ROPE_LENGTH) -> float:
    """x of the box centre in the trunk's heading frame at rest: behind the trunk, rope nearly taut."""
    return ROPE_TRUNK_X - rope_length + 0.05 - size[0]


def add_towed_box(
    mass: float = 5.0,
    size: tuple[float, float, float] = PAYLOAD_SIZE,
    rope_length: float = ROPE_LENGTH,
    friction: tuple[float, float, float] = go1.FOOT_FRICTION,
) -> Callable[[mujoco.MjSpec, mujoco.MjsBody], None]:
    """An ``extra_bodies`` callable: a box behind the robot, tied to the trunk by a rope.

    The box is of the feet's material: priority 0 under the terrain's 1, so every box–tile
    contact takes the tile's μ, as the feet's do (that contact is the whole drag effect).
    """
    if mass <= 0 or rope_length <= 0:
        raise ValueError(f"mass and rope_length must be > 0, got {mass}, {rope_length}")

    def add(spec: mujoco.MjSpec, trunk: mujoco.MjsBody) -> None:
        trunk.add_site(name="rope_trunk", pos=[ROPE_TRUNK_X, 0, 0])
        x = payload_offset(size, rope_length)
        box = spec.worldbody.add_body(name=PAYLOAD_BODY, pos=[x, 0, size[2] + 0.01])
        box.add_freejoint(name=PAYLOAD_JOINT)
        g = box.add_geom(name=PAYLOAD_GEOM, type=mujoco.mjtGeom.mjGEOM_BOX, size=list(size), mass=mass)
        g.contype, g.conaffinity, g.condim = go1.ROBOT_CONTYPE, go1.ROBOT_CONAFFINITY, 3
        g.priority = 0
        g.friction = list(friction)
        g.rgba = [0.6, 0.45, 0.25, 1]
        box.add_site(name="rope_box", pos=[size[0], 0, -size[2] / 2])  # pulled low: no tipping moment to speak of
        rope = spec.add_tendon(name="rope", limited=True, range=[0, rope_length])
        rope.wrap_site("rope_trunk")
        rope.wrap_site("rope_box")
        rope.width = 0.005

    return add
