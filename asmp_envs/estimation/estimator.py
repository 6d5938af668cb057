"""The concurrent state estimator (Ji et al. 2022, as used by the paper's Section 2.1).

An MLP over the last H proprioceptive observations. Head 1 predicts ê, the 5 numbers the policy
may observe (Table 2): terrain friction, terrain roughness and the trunk-frame base velocity.
Head 2 predicts the planar displacement per step in the yaw frame (Section 2.2's odometry),
which the policy never sees. Targets are divided by fixed scales (``TARGET_SCALES``) so that
the regression and the estimation reward work in comparable units; the scales are recorded in
every checkpoint.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from asmp_envs.checkpoints import safe_torch_load
from asmp_envs.tasks.locomotion import OBS_DIM, OBS_LAYOUT

ESTIMATE_NAMES = ("friction", "roughness", "lin_vel_x", "lin_vel_y", "lin_vel_z")
DISPLACEMENT_NAMES = ("displacement_x", "displacement_y")
OUTPUT_NAMES = ESTIMATE_NAMES + DISPLACEMENT_NAMES
TARGET_SCALES = {
    "friction": 1.0,
    "roughness": 0.02,
    "lin_vel_x": 1.0,
    "lin_vel_y": 1.0,
    "lin_vel_z": 1.0,
    "displacement_x": 0.02,
    "displacement_y": 0.02,
}
# Fixed input scaling per observation part (joint speeds are ~10x the rest).
INPUT_SCALES = {"joint_vel": 0.1, "yaw": 1 / np.pi}
CHECKPOINT_VERSION = 1


def input_scale_vector() -> np.ndarray:
    return np.concatenate([np.full(dim, INPUT_SCALES.get(name, 1.0)) for name, dim in OBS_LAYOUT.items()])


class Estimator(nn.Module):
    """MLP: (N, H, 47) observation history -> (N, 7) normalised [ê (5), displacement (2)]."""

    input_scale: torch.Tensor
    target_scale: torch.Tensor

    def __init__(self, history_length: int = 30, hidden_sizes: tuple[int, ...] = (128, 64)):
        super().__init__()
        self.history_length = int(history_length)
        self.hidden_sizes = tuple(int(h) for h in hidden_sizes)
        layers: list[nn.Module] = []
        width = self.history_length * OBS_DIM
        for h in self.hidden_sizes:
            layers += [nn.Linear(width, h), nn.ELU()]
            width = h
        self.trunk = nn.Sequential(*layers)
        self.estimate_head = nn.Linear(width, len(ESTIMATE_NAMES))
        self.displacement_head = nn.Linear(width, len(DISPLACEMENT_NAMES))
        self.register_buffer("input_scale", torch.as_tensor(input_scale_vector(), dtype=torch.float32))
        self.register_buffer(
            "target_scale",
            torch.tensor([TARGET_SCALES[n] for n in OUTPUT_NAMES], dtype=torch.float32),
        )

    def forward(self, history: torch.Tensor) -> torch.Tensor:
        x = (history * self.input_scale).flatten(1)
        z = self.trunk(x)
        return torch.cat([self.estimate_head(z), self.displacement_head(z)], dim=1)

    @torch.inference_mode()
    def predict(self, history: np.ndarray) -> np.ndarray:
        """Physical-unit outputs (N, 7) for a numpy history; never builds a graph."""
        x = torch.as_tensor(history, dtype=torch.float32)
        return (self(x) * self.target_scale).numpy().astype(np.float64)

    def metadata(self, variant: str, targets: tuple[str, ...]) -> dict[str, Any]:
        return {
            "version": CHECKPOINT_VERSION,
            "variant": variant,
            "targets": list(targets),
            "history_length": self.history_length,
            "hidden_sizes": list(self.hidden_sizes),
            "obs_layout": dict(OBS_LAYOUT),
            "outputs": list(OUTPUT_NAMES),
            "target_scales": dict(TARGET_SCALES),
        }


def widened(source: Estimator, history_length: int) -> Estimator:
    """``source`` as an estimator of a longer history that computes the same function: the layers
    that read the history keep their weights on the last ``source.history_length`` observations and
    weigh the older ones 0, from where they can learn (a warm start to a longer history loses nothing)."""
    if history_length < source.history_length:
        raise ValueError(f"an estimator widens to a longer history only: {source.history_length} -> {history_length}")
    reading = ["trunk.0.weight"] if source.hidden_sizes else ["estimate_head.weight", "displacement_head.weight"]
    older = (history_length - source.history_length) * OBS_DIM  # the flattened history is oldest first
    state = source.state_dict()
    for key in reading:
        w = state[key]
        state[key] = torch.cat([torch.zeros(w.shape[0], older, dtype=w.dtype), w], dim=1)
    est = Estimator(history_length, source.hidden_sizes)
    est.load_state_dict(state)
    return est


def save_checkpoint(
    path: str | Path,
    estimator: Estimator,
    variant: str,
    targets: tuple[str, ...],
    optimizer: torch.optim.Optimizer | None = None,
    extra: dict[str, Any] | None = None,
) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    state = {
        "metadata": estimator.metadata(variant, targets),
        "state_dict": estimator.state_dict(),
        "optimizer": optimizer.state_dict() if optimizer is not None else None,
        "extra": extra or {},
    }
    tmp = path.with_suffix(path.suffix + ".tmp")
    torch.save(state, tmp)
    tmp.replace(path)  # never leave a half-written checkpoint


def load_checkpoint(path: str | Path) -> dict[str, Any]:
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no estimator checkpoint at {path}")
    return safe_torch_load(path)


def check_compatible(metadata: dict[str, Any], expected: dict[str, Any], path: str | Path = "") -> None:
    """Raise ValueError naming every field where a checkpoint differs from the env's estimator."""
    keys = ("variant", "targets", "history_length", "obs_layout", "outputs", "target_scales")
    diffs = [
        f"{k}: checkpoint has {metadata.get(k)!r}, the env needs {expected[k]!r}"
        for k in keys
        if metadata.get(k) != expected[k]
    ]
    if diffs:
        raise ValueError(f"estimator checkpoint {path} does not match this env:\n  " + "\n  ".join(diffs))


def estimator_from_checkpoint(
    path: str | Path, variant: str, targets: tuple[str, ...], history_length: int
) -> tuple[Estimator, dict[str, Any]]:
    ckpt = load_checkpoint(path)
    meta = ckpt["metadata"]
    est = Estimator(meta.get("history_length", history_length), tuple(meta.get("hidden_sizes", (128, 64))))
    check_compatible(meta, Estimator(history_length, est.hidden_sizes).metadata(variant, targets), path)
    est.load_state_dict(ckpt["state_dict"])
    return est, ckpt
