"""Traversal data: an agent walks a world of terrain-type tiles and records what its camera saw.

Every tile's μ is its type's (``friction_source="type"``: ice 0.25, gravel 1.17, brick 2.08, grass
3.0, pavement 1.6, dirt 0.8), so that the look of the ground says something about friction.
Several robots walk at once under a command schedule that covers the world (speed and turn
rate drawn every 4 s, turned back towards the centre near the edge). At ``fps`` frames per
second each robot's camera is rendered (RGB and a segmentation render for the true μ, used for
evaluation only); after every step the true pose, the estimator's output and the pose integrated
from its displacement head are kept. Format: ``asmp_envs.vision.dataset``.

    python -m asmp_envs.vision.collect --out data/traversals --minutes 5
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
from tqdm import tqdm

from asmp_envs.commands import shown_path
from asmp_envs.vision.dataset import FORMAT, SEG_ROBOT, SEG_SKY, write_manifest, write_shard

DEFAULT_TYPES = ("ice", "gravel", "brick", "grass")  # the paper's simulated experiment
TURN_EVERY_S = 4.0
EDGE_TURN_M = 4.0  # closer than this to the world's edge: turn back towards the centre


def type_layout(types: tuple[str, ...], rows: int, cols: int, seed: int) -> list[list[str]]:
    """A random grid of terrain types (each tile one of ``types``)."""
    rng = np.random.default_rng([seed, 7])
    idx = rng.integers(len(types), size=(rows, cols))
    return [[types[i] for i in row] for row in idx]


class CommandSchedule:
    """Forward speed and turn rate drawn every ``TURN_EVERY_S``; near the edge, back to the centre."""

    def __init__(self, n: int, extent: tuple[float, float], dt: float, seed: int) -> None:
        self.rng = np.random.default_rng([seed, 11])
        self.n, self.extent, self.dt = n, extent, dt
        self.every = int(round(TURN_EVERY_S / dt))
        self.t = 0
        self.cmd = np.zeros((n, 3))

    def __call__(self, xy: np.ndarray, yaw: np.ndarray) -> np.ndarray:
        if self.t % self.every == 0:
            self.cmd[:, 0] = self.rng.uniform(0.6, 1.2, self.n)
            self.cmd[:, 2] = self.rng.uniform(-0.6, 0.6, self.n)
        self.t += 1
        cmd = self.cmd.copy()
        ex, ey = self.extent
        near = (np.abs(xy[:, 0]) > ex - EDGE_TURN_M) | (np.abs(xy[:, 1]) > ey - EDGE_TURN_M)
        to_centre = np.arctan2(-xy[:, 1], -xy[:, 0]) - yaw
        to_centre = (to_centre + np.pi) % (2 * np.pi) - np.pi
        cmd[near, 2] = np.clip(2.0 * to_centre[near], -1.0, 1.0)
        return cmd


class FrameRenderer:
    """RGB and segmentation of one robot's camera (perspective, or equirectangular from a cube)."""

    def __init__(self, task, camera: dict[str, Any]) -> None:
        from asmp_envs.sim.go1 import ROBOT_CAMERA
        from asmp_envs.sim.scene import OVERHEAD_CAMERA

        self.task, self.spec = task, camera
        model = task.model
        self.cam_id = model.camera(ROBOT_CAMERA).id
        self.cube_cam = model.camera(OVERHEAD_CAMERA).id
        if camera["model"] == "perspective":
            model.cam_fovy[self.cam_id] = camera["fovy_deg"]
            size = (camera["height"], camera["width"])
        else:
            size = (camera["cube_size"], camera["cube_size"])
            self._cube_maps()
        self.rgb = mujoco.Renderer(model, *size)
        self.seg = mujoco.Renderer(model, *size)
        self.seg.enable_segmentation_rendering()
        self.data = mujoco.MjData(model)
        # geom id -> segmentation label: tile id, sky, or robot (the Go1 and anything it tows)
        lut = np.full(model.ngeom + 1, SEG_SKY, dtype=np.int16)
        lut[task.scene.tile_geom_ids] = np.arange(len(task.scene.tile_geom_ids))
        robot = model.geom_bodyid >= task.scene.trunk_body_id  # the Go1's bodies, then what it tows, follow the terrain
        lut[:-1][robot & (lut[:-1] == SEG_SKY)] = SEG_ROBOT
        self.lut = lut

    def _labels(self, seg: np.ndarray) -> np.ndarray:
        ids = np.where(seg[..., 1] == mujoco.mjtObj.mjOBJ_GEOM, seg[..., 0], -1)
        return self.lut[ids]  # -1 indexes the LUT's last entry: sky

    def render(self, sim: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(rgb, seg labels, camera position, camera rotation) of robot ``sim``."""
        model, data = self.task.model, self.data
        self.task.batch.get_data(sim, data)
        mujoco.mj_forward(model, data)
        pos = data.cam_xpos[self.cam_id].copy()
        rot = data.cam_xmat[self.cam_id].reshape(3, 3).copy()
        if self.spec["model"] == "perspective":
            self.rgb.update_scene(data, camera=self.cam_id)
            self.seg.update_scene(data, camera=self.cam_id)
            return self.rgb.render(), self._labels(self.seg.render()), pos, rot
        # equirectangular: level frame at the camera, facing the trunk's heading
        yaw = math.atan2(rot[1, 2] * -1.0, rot[0, 2] * -1.0)  # the camera looks along its -z
        fwd, left, up = (
            np.array([math.cos(yaw), math.sin(yaw), 0.0]),
            np.array([-math.sin(yaw), math.cos(yaw), 0.0]),
            np.array([0.0, 0.0, 1.0]),
        )
        frame = np.stack([fwd, left, up], 1)
        faces_rgb, faces_seg = [], []
        for look, upv in self.FACES:
            d, w = frame @ look, frame @ upv
            x, y, z = np.cross(d, w), w, -d
            quat = np.zeros(4)
            mujoco.mju_mat2Quat(quat, np.stack([x, y, z], 1).ravel())
            model.cam_pos[self.cube_cam], model.cam_quat[self.cube_cam] = pos, quat
            model.cam_fovy[self.cube_cam] = 90.0
            mujoco.mj_camlight(model, data)
            self.rgb.update_scene(data, camera=self.cube_cam)
            self.seg.update_scene(data, camera=self.cube_cam)
            faces_rgb.append(self.rgb.render())
            faces_seg.append(self._labels(self.seg.render()))
        return self._equirect(faces_rgb, np.uint8), self._equirect(faces_seg, np.int16), pos, frame

    # cube faces in the camera's level frame (x fwd, y left, z up): (look direction, up vector)
    FACES = (
        (np.array([1.0, 0, 0]), np.array([0, 0, 1.0])),
        (np.array([0, -1.0, 0]), np.array([0, 0, 1.0])),
        (np.array([-1.0, 0, 0]), np.array([0, 0, 1.0])),
        (np.array([0, 1.0, 0]), np.array([0, 0, 1.0])),
        (np.array([0, 0, 1.0]), np.array([-1.0, 0, 0])),
        (np.array([0, 0, -1.0]), np.array([1.0, 0, 0])),
    )

    def _cube_maps(self) -> None:
        from asmp_envs.cameras import EquirectCamera

        spec = self.spec
        d = EquirectCamera(spec["width"], spec["height"], np.zeros(3), np.eye(3)).directions()
        s = spec["cube_size"]
        self.maps = []
        best = np.argmax(np.stack([d @ look for look, _ in self.FACES], -1), -1)
        for k, (look, upv) in enumerate(self.FACES):
            x, y, z = np.cross(look, upv), upv, -look
            px, py, pz = d @ x, d @ y, d @ z
            with np.errstate(divide="ignore", invalid="ignore"):
                u = (s - 1) / 2 + (s / 2) * px / (-pz)
                v = (s - 1) / 2 - (s / 2) * py / (-pz)
            self.maps.append((u.astype(np.float32), v.astype(np.float32), best == k))

    def _equirect(self, faces: list[np.ndarray], dtype) -> np.ndarray:
        import cv2

        out = np.zeros((self.spec["height"], self.spec["width"], *faces[0].shape[2:]), dtype=dtype)
        for face, (u, v, mask) in zip(faces, self.maps, strict=True):
            src = face if dtype == np.uint8 else face.astype(np.float32)
            sampled = cv2.remap(src, u, v, cv2.INTER_LINEAR if dtype == np.uint8 else cv2.INTER_NEAREST,
                                borderMode=cv2.BORDER_REPLICATE)  # fmt: skip
            out[mask] = sampled[mask].astype(dtype)
        return out

    def close(self) -> None:
        self.rgb.close()
        self.seg.close()


def check_camera(seg: np.ndarray, name: str = "camera") -> None:
    """Refuse a camera that sees mostly the robot (placed inside its body) or mostly sky."""
    robot, sky = float((seg == SEG_ROBOT).mean()), float((seg == SEG_SKY).mean())
    if robot > 0.5:
        raise ValueError(f"the {name} sees the robot in {robot:.0%} of its pixels: is it inside the robot's body?")
    if sky > 0.8:
        raise ValueError(f"the {name} sees sky in {sky:.0%} of its pixels: it does not look at the ground")


def collect(
    agent,
    out: Path,
    minutes: float = 5.0,
    robots: int = 4,
    fps: float = 5.0,
    episode_s: float = 60.0,
    camera: dict[str, Any] | None = None,
    types: tuple[str, ...] = DEFAULT_TYPES,
    rows: int = 16,
    cols: int = 16,
    tile_size: float = 2.0,
    world_seed: int = 0,
    seed: int = 0,
    show_progress: bool = True,
) -> dict[str, Any]:
    """Record ``minutes`` of camera time (over all robots) into the data set at ``out``."""
    from asmp_envs.envs.vector import batched_base
    from asmp_envs.tasks.locomotion import heading

    camera = dict(camera or {"model": "perspective", "width": 320, "height": 240, "fovy_deg": 75.0})
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    layout = type_layout(tuple(types), rows, cols, world_seed)
    env = agent.make_env(
        robots, seed, friction_source="type", tile_layout=layout, tile_size=tile_size, roughness_levels=None,
        tile_roughness=None, command=(0.0, 0.0, 0.0), episode_length_s=episode_s + 1.0, world_seed=world_seed,
    )  # fmt: skip
    base = batched_base(env)
    task = base.task
    renderer = FrameRenderer(task, camera)
    every = int(round(1.0 / (fps * task.dt)))
    if abs(every * task.dt * fps - 1.0) > 1e-6:
        raise ValueError(f"fps {fps} does not divide the control rate {1 / task.dt:g} Hz")
    steps = int(round(episode_s / task.dt))
    frames_per_episode = steps // every
    episodes = max(1, math.ceil(minutes * 60 * fps / (robots * frames_per_episode)))
    manifest: dict[str, Any] = {
        "format": FORMAT, "camera": camera, "fps": fps, "dt": task.dt,
        "agent": shown_path(getattr(agent, "model_path", "")),
        "world": {"layout": layout, "tile_size": tile_size, "types": list(types), "world_seed": world_seed},
        "estimator_history_s": agent.estimation.history_length * task.dt if agent.estimation else None,
        "shards": [],
    }  # fmt: skip
    write_manifest(out, manifest)
    bar = tqdm(total=episodes * steps, desc="collect", disable=not show_progress, unit="step")
    ids = np.arange(robots)
    for episode in range(episodes):
        base.set_options([{}] * robots)
        obs = env.reset()
        schedule = CommandSchedule(robots, task.world.extent, task.dt, seed=seed * 1000 + episode)
        rec: dict[str, list] = {
            k: [] for k in ("true_xy", "true_yaw", "trunk_z", "est_xy", "est_yaw", "estimate", "alive")
        }
        frames: dict[str, list[list]] = {
            k: [[] for _ in ids] for k in ("rgb", "seg", "cam_pos", "cam_rot", "frame_step")
        }
        est_xy = task.qpos[:, 0:2].copy()
        yaw = heading(task.qpos[:, 3:7])
        alive = np.ones(robots, dtype=bool)
        for t in range(steps):
            base.set_command(ids, schedule(task.qpos[:, 0:2], yaw))
            actions, _ = agent.model.predict(obs, deterministic=True)
            obs, _, dones, _ = env.step(actions)
            info = base.last_info
            est = np.asarray(info["estimate"], dtype=float)
            c, s = np.cos(yaw), np.sin(yaw)  # the displacement is in the yaw frame before the step
            est_xy = est_xy + np.stack([c * est[:, 5] - s * est[:, 6], s * est[:, 5] + c * est[:, 6]], 1)
            yaw = heading(info["base_quat"])
            alive &= ~dones
            step = {"true_xy": info["base_pos"][:, :2], "true_yaw": yaw, "trunk_z": info["base_pos"][:, 2],
                    "est_xy": est_xy, "est_yaw": yaw, "estimate": est, "alive": alive}  # fmt: skip
            for key, value in step.items():
                rec[key].append(np.array(value, copy=True))
            if (t + 1) % every == 0:
                for i in np.flatnonzero(alive):
                    rgb, seg, pos, rot = renderer.render(int(i))
                    if episode == 0 and t + 1 == every:
                        check_camera(seg)
                    for key, value in (
                        ("rgb", rgb),
                        ("seg", seg),
                        ("cam_pos", pos),
                        ("cam_rot", rot),
                        ("frame_step", t),
                    ):
                        frames[key][i].append(value)
            bar.update(1)
        for i in ids:
            if not frames["frame_step"][i]:
                continue
            arrays = {k: np.array([v[i] for v in rec[k]]) for k in rec}
            arrays.update({k: np.array(frames[k][i]) for k in frames})
            arrays["tile_mu"] = task.tile_friction[i].astype(np.float32)
            arrays["cam_pos"] = arrays["cam_pos"].astype(np.float32)
            arrays["cam_rot"] = arrays["cam_rot"].astype(np.float32)
            arrays["frame_step"] = arrays["frame_step"].astype(np.int32)
            write_shard(out, manifest, arrays)
    bar.close()
    renderer.close()
    env.close()
    return manifest


def main(argv: list[str] | None = None) -> None:
    from asmp_envs.agents import DEFAULT_AGENT, load_agent

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--agent", type=Path, default=DEFAULT_AGENT)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--minutes", type=float, default=5.0, help="camera time over all robots")
    p.add_argument("--robots", type=int, default=4)
    p.add_argument("--fps", type=float, default=5.0)
    p.add_argument("--episode-s", type=float, default=60.0)
    p.add_argument("--camera", choices=("perspective", "equirect"), default="perspective")
    p.add_argument("--size", type=int, nargs=2, default=None, metavar=("H", "W"))
    p.add_argument("--fovy", type=float, default=75.0, help="perspective camera's vertical field of view (deg)")
    p.add_argument("--types", nargs="+", default=list(DEFAULT_TYPES))
    p.add_argument("--world-seed", type=int, default=0)
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args(argv)
    if args.camera == "perspective":
        h, w = args.size or (240, 320)
        camera = {"model": "perspective", "width": w, "height": h, "fovy_deg": args.fovy}
    else:
        h, w = args.size or (256, 512)
        camera = {"model": "equirect", "width": w, "height": h, "cube_size": min(h, 480)}
    manifest = collect(
        load_agent(args.agent), args.out, args.minutes, args.robots, args.fps, args.episode_s, camera,
        tuple(args.types), world_seed=args.world_seed, seed=args.seed,
    )  # fmt: skip
    frames = sum(s["frames"] for s in manifest["shards"])
    print(f"wrote {len(manifest['shards'])} shards, {frames} frames to {args.out}")


if __name__ == "__main__":
    main()
