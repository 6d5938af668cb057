"""Pretrain the ``ConvBackbone`` without labels on rendered frames of many worlds.

    python -m asmp_envs.vision.pretrain --out pretrained/conv_pretrained.pt --minutes 25

Frames: worlds of random terrain-type tiles (all six types, seeds ``--world-seeds``, never the
vision benchmarks' worlds 0–3), seen from free cameras at random places, heights (0.3–9 m) and
pitches (from 12° below the horizon to straight down), so that the robot's view and a drone's are
both in the data. No μ, no segmentation: nothing but pixels.

Objective: dense contrastive learning (a pixel-level InfoNCE, as in PixPro / DenseCL). Two views
of the same frame: crops of the same centre at scales differing up to 1.6×, each with its own
colour jitter, both resized to 96 × 96. Features at the same ground points of the two views are
pulled together through a small projection head (1 × 1 convolutions, dropped afterwards); every
other sampled point of the batch is a negative. What this teaches is what the head needs: a
texture descriptor that does not change with scale and lighting, i.e. with the viewpoint.

Writes the backbone's state dict (``asmp_envs.vision.model.load_backbone`` reads it) and a JSON
beside it with the loss curve, the frames and the wall-clock.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import mujoco
import numpy as np
import torch
from torch import nn
from torch.nn import functional as F
from tqdm import tqdm

from asmp_envs.commands import recorded_command
from asmp_envs.vision.model import ConvBackbone, to_tensor

TYPES = ("ice", "gravel", "brick", "grass", "pavement", "dirt")
VIEW = 96  # side of a training view (pixels)


def render_frames(world_seeds, per_world: int, size=(240, 320), seed: int = 0, show_progress=True) -> np.ndarray:
    """(N, H, W, 3) uint8 frames from free cameras over tiled worlds of the six terrain types."""
    from asmp_envs.tasks.config import TaskConfig
    from asmp_envs.tasks.locomotion import Go1TerrainTask
    from asmp_envs.vision.collect import type_layout

    rng = np.random.default_rng(seed)
    frames = []
    for w in tqdm(list(world_seeds), desc="render worlds", disable=not show_progress):
        layout = type_layout(TYPES, 12, 12, int(w))
        cfg = TaskConfig(tile_layout=layout, tile_rows=12, tile_cols=12, friction_source="type", world_seed=int(w))
        task = Go1TerrainTask(1, cfg)
        task.seed([0], [np.random.default_rng(int(w))])
        task.reset()
        data = mujoco.MjData(task.model)
        task.batch.get_data(0, data)
        mujoco.mj_forward(task.model, data)
        renderer = mujoco.Renderer(task.model, *size)
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        ex, ey = task.world.extent
        for _ in range(per_world):
            elevation = -rng.uniform(12.0, 90.0)  # degrees below the horizon
            height = rng.uniform(0.3, 9.0)
            cam.distance = height / math.sin(math.radians(-elevation))
            cam.elevation, cam.azimuth = elevation, rng.uniform(0.0, 360.0)
            cam.lookat[:] = (rng.uniform(-0.7 * ex, 0.7 * ex), rng.uniform(-0.7 * ey, 0.7 * ey), 0.0)
            renderer.update_scene(data, camera=cam)
            frames.append(renderer.render().copy())
        renderer.close()
    return np.stack(frames)


def _jitter(x: torch.Tensor, gen: torch.Generator) -> torch.Tensor:
    """Brightness, contrast and saturation jitter per image (B, 3, h, w) in [0, 1]."""
    b = x.shape[0]

    def u(lo, hi):
        return lo + (hi - lo) * torch.rand(b, 1, 1, 1, generator=gen)

    x = x * u(0.7, 1.3)
    mean = x.mean(dim=(1, 2, 3), keepdim=True)
    x = (x - mean) * u(0.7, 1.3) + mean
    grey = x.mean(dim=1, keepdim=True)
    x = (x - grey) * u(0.6, 1.4) + grey
    return x.clamp(0, 1)


def two_views(images: torch.Tensor, points: int, gen: torch.Generator):
    """Two scaled crops of each image and ``points`` corresponding positions in both, in [-1, 1]."""
    b, _, h, w = images.shape
    base = torch.empty(b).uniform_(0.3, 0.7, generator=gen) * min(h, w)  # crop side A (pixels)
    ratio = torch.exp(torch.empty(b).uniform_(-math.log(1.6), math.log(1.6), generator=gen))
    sides = torch.stack([base, (base * ratio).clamp(max=min(h, w))], 1)  # (b, 2)
    half = sides.max(dim=1).values / 2
    cx = half + torch.rand(b, generator=gen) * (w - 2 * half)
    cy = half + torch.rand(b, generator=gen) * (h - 2 * half)
    # the points lie inside the smaller crop, which both views contain
    inner = sides.min(dim=1).values / 2
    px = cx[:, None] + (torch.rand(b, points, generator=gen) * 2 - 1) * inner[:, None] * 0.9
    py = cy[:, None] + (torch.rand(b, points, generator=gen) * 2 - 1) * inner[:, None] * 0.9
    views, coords = [], []
    lin = torch.linspace(-1, 1, VIEW)
    for k in range(2):
        s = sides[:, k] / 2
        gx = (cx[:, None] + lin[None] * s[:, None]) / w * 2 - 1  # (b, VIEW), pixel centres roughly
        gy = (cy[:, None] + lin[None] * s[:, None]) / h * 2 - 1
        grid = torch.stack(torch.broadcast_tensors(gx[:, None, :], gy[:, :, None]), -1)
        views.append(_jitter(F.grid_sample(images, grid, mode="bilinear", align_corners=True), gen))
        coords.append(torch.stack([(px - cx[:, None]) / s[:, None], (py - cy[:, None]) / s[:, None]], -1))
    return views, coords


class Projector(nn.Module):
    def __init__(self, channels: int, dim: int = 32) -> None:
        super().__init__()
        self.net = nn.Sequential(nn.Conv2d(channels, 64, 1), nn.ReLU(), nn.Conv2d(64, dim, 1))

    def forward(self, f: torch.Tensor) -> torch.Tensor:
        return self.net(f)


def dense_infonce(backbone, projector, views, coords, temperature: float = 0.1) -> torch.Tensor:
    zs = []
    for view, xy in zip(views, coords, strict=True):
        z = projector(backbone(view))  # (b, d, VIEW, VIEW)
        z = F.grid_sample(z, xy[:, None], mode="bilinear", align_corners=True)[:, :, 0]  # (b, d, k)
        zs.append(F.normalize(z.permute(0, 2, 1).reshape(-1, z.shape[1]), dim=1))
    logits = zs[0] @ zs[1].T / temperature
    target = torch.arange(len(logits))
    return 0.5 * (F.cross_entropy(logits, target) + F.cross_entropy(logits.T, target))


def pretrain(
    frames: np.ndarray, minutes: float, max_steps: int | None = None, batch: int = 16, points: int = 32,
    lr: float = 1e-3, seed: int = 0, show_progress: bool = True,
) -> tuple[ConvBackbone, list[dict]]:  # fmt: skip
    """Train a fresh ``ConvBackbone`` (weights of ``seed``) for ``minutes`` (or ``max_steps``)."""
    torch.manual_seed(seed)
    gen = torch.Generator().manual_seed(seed)
    backbone = ConvBackbone(seed=seed)
    projector = Projector(ConvBackbone.out_channels)
    opt = torch.optim.Adam([*backbone.parameters(), *projector.parameters()], lr=lr)
    images = to_tensor(frames)
    curve: list[dict] = []
    t0, step, running = time.time(), 0, None
    bar = tqdm(desc="pretrain", unit="step", disable=not show_progress)
    while (time.time() - t0) < 60 * minutes and (max_steps is None or step < max_steps):
        idx = torch.randint(len(images), (batch,), generator=gen)
        views, coords = two_views(images[idx], points, gen)
        loss = dense_infonce(backbone, projector, views, coords)
        opt.zero_grad()
        loss.backward()
        opt.step()
        step += 1
        value = loss.item()
        running = value if running is None else 0.98 * running + 0.02 * value
        if step % 10 == 0 or step == 1:
            curve.append({"step": step, "seconds": time.time() - t0, "loss": value, "smoothed": running})
            bar.set_postfix(loss=f"{running:.3f}")
        bar.update()
    bar.close()
    return backbone.eval(), curve


def main(argv: list[str] | None = None) -> dict:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", type=Path, required=True, help="the state dict (.pt); a .json goes beside it")
    p.add_argument("--world-seeds", type=int, nargs=2, default=[10, 34], metavar=("FIRST", "END"))
    p.add_argument("--per-world", type=int, default=48, help="frames per world")
    p.add_argument("--minutes", type=float, default=25.0, help="training wall-clock (rendering not counted)")
    p.add_argument("--max-steps", type=int, default=None)
    p.add_argument("--batch", type=int, default=16, help="frames per step (two views each)")
    p.add_argument("--points", type=int, default=32, help="corresponding points per frame")
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args(argv)
    if args.world_seeds[0] < 4:
        p.error("world seeds 0-3 are the vision benchmarks' train and test worlds: start at 4 or above")
    torch.set_num_threads(2)
    t0 = time.time()
    frames = render_frames(range(*args.world_seeds), args.per_world, seed=args.seed)
    render_s = time.time() - t0
    backbone, curve = pretrain(frames, args.minutes, args.max_steps, args.batch, args.points, seed=args.seed)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    torch.save(backbone.state_dict(), args.out)
    report = {
        "command": recorded_command("asmp_envs.vision.pretrain", argv),
        "frames": int(len(frames)), "worlds": list(range(*args.world_seeds)), "render_s": render_s,
        "train_s": curve[-1]["seconds"] if curve else 0.0, "steps": curve[-1]["step"] if curve else 0,
        "curve": curve,
    }  # fmt: skip
    args.out.with_suffix(".json").write_text(json.dumps(report, indent=1) + "\n")
    return report


if __name__ == "__main__":
    main()
