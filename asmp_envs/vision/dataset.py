"""The traversal data set on disk: a manifest and one compressed NumPy shard per robot episode.

Readable with NumPy alone (``np.load``), no part of this package needed::

    <dataset>/manifest.json      format, camera model, frame rate, world, agent, list of shards
    <dataset>/shard_00012.npz    one robot's episode:
        rgb        (F, H, W, 3) uint8   camera images at ``fps``
        seg        (F, H, W)    int16   per pixel: tile id (>= 0), -1 not ground (sky), -2 the robot
        tile_mu    (num_tiles,) float32 the true μ of every tile in this episode (mu image = tile_mu[seg])
        cam_pos    (F, 3), cam_rot (F, 3, 3) float32  true camera pose (columns: camera axes in world)
        frame_step (F,) int32   the step (index into the per-step arrays) each frame was taken at
        true_xy (T, 2), true_yaw (T,), trunk_z (T,)  the true trunk pose after each step
        est_xy (T, 2), est_yaw (T,)   pose integrated from the estimator's displacement head (IMU yaw),
                                      started at the true pose of step 0
        estimate (T, 7)  the estimator's output after each step (``OUTPUT_NAMES`` order, physical units)
        alive (T,) bool  False after the robot fell (the rest of the episode is not used)

Shards are written whole to a temporary name and renamed, and the manifest is rewritten after
each: an interrupted collection keeps every shard it finished.
"""

from __future__ import annotations

import json
import os
import zipfile
from pathlib import Path
from typing import Any

import numpy as np

FORMAT = "asmp-traversal-v1"
MANIFEST = "manifest.json"
SHARD_KEYS = (
    "rgb", "seg", "tile_mu", "cam_pos", "cam_rot", "frame_step", "true_xy", "true_yaw", "trunk_z",
    "est_xy", "est_yaw", "estimate", "alive",
)  # fmt: skip
SEG_SKY, SEG_ROBOT = -1, -2


def write_manifest(root: Path, manifest: dict[str, Any]) -> None:
    tmp = root / (MANIFEST + ".tmp")
    tmp.write_text(json.dumps(manifest, indent=2) + "\n")
    os.replace(tmp, root / MANIFEST)


def write_shard(root: Path, manifest: dict[str, Any], arrays: dict[str, np.ndarray]) -> Path:
    """Add one shard (all of ``SHARD_KEYS``) and record it in the manifest."""
    missing = set(SHARD_KEYS) - set(arrays)
    if missing:
        raise ValueError(f"a shard needs {sorted(missing)}")
    name = f"shard_{len(manifest['shards']):05d}.npz"
    tmp = root / (name + ".tmp.npz")
    np.savez_compressed(tmp, **{k: arrays[k] for k in SHARD_KEYS})  # type: ignore[arg-type]  # numpy's stub
    os.replace(tmp, root / name)
    manifest["shards"].append(
        {"file": name, "frames": int(len(arrays["frame_step"])), "steps": int(len(arrays["alive"]))}
    )
    write_manifest(root, manifest)
    return root / name


class TraversalDataset:
    """Read a traversal data set; checks the manifest, the camera and each shard as it opens it."""

    def __init__(self, root: str | Path, camera: dict[str, Any] | None = None) -> None:
        self.root = Path(root)
        path = self.root / MANIFEST
        if not path.is_file():
            raise FileNotFoundError(f"{path} does not exist: not a traversal data set")
        try:
            self.manifest = json.loads(path.read_text())
        except json.JSONDecodeError as e:
            raise ValueError(f"{path} is not valid JSON: {e}") from e
        if self.manifest.get("format") != FORMAT:
            raise ValueError(f"{path}: format {self.manifest.get('format')!r}, expected {FORMAT!r}")
        if camera is not None and self.manifest["camera"] != camera:
            raise ValueError(f"{path} was recorded with camera {self.manifest['camera']}, this model expects {camera}")

    @property
    def camera(self) -> dict[str, Any]:
        return self.manifest["camera"]

    def __len__(self) -> int:
        return len(self.manifest["shards"])

    def shard(self, i: int) -> dict[str, np.ndarray]:
        path = self.root / self.manifest["shards"][i]["file"]
        try:
            with np.load(path) as z:
                data = {k: z[k] for k in z.files}
        except (OSError, ValueError, zipfile.BadZipFile, EOFError) as e:
            raise ValueError(f"shard {path} is corrupt or unreadable: {e}") from e
        missing = set(SHARD_KEYS) - set(data)
        if missing:
            raise ValueError(f"shard {path} lacks {sorted(missing)}")
        h, w = self.camera["height"], self.camera["width"]
        if data["rgb"].shape[1:] != (h, w, 3):
            raise ValueError(f"shard {path} holds {data['rgb'].shape[1:3]} images; the manifest's camera is {(h, w)}")
        return data

    def shards(self):
        for i in range(len(self)):
            yield self.shard(i)
