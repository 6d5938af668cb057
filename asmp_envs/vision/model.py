"""Per-pixel friction: a frozen backbone's dense features and one linear layer over 20 μ bins.

The backbone is any torch module mapping images (B, 3, H, W) in [0, 1] to a dense feature map
(B, C, h, w) at any resolution; features are sampled bilinearly at pixel centres. Load one from
a TorchScript file or from a state dict of ``ConvBackbone`` (``load_backbone``); nothing is
fetched from a model hub. The head is ``Linear(C, 20)`` with a softmax over 20 equal-width bins
of μ on [0.25, 3.0] (labels clipped into it), trained with cross-entropy on labelled pixels
only (the paper's Appendix: Adam, lr 1e-3, batches of 64 labelled pixels, 20 epochs). A pixel's
μ is the expectation over the bins; its spread (standard deviation) is the uncertainty.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from asmp_envs.checkpoints import safe_torch_load
from asmp_envs.vision.bins import FRICTION_BIN_CENTERS, FRICTION_BIN_EDGES
from asmp_envs.vision.features import FeatureRows

NUM_BINS = len(FRICTION_BIN_CENTERS)


class ConvBackbone(nn.Module):
    """A small convolutional feature pyramid, concatenated at full resolution with the RGB itself.

    Channels: RGB (3) + 16 at 1/1 + 32 at 1/2 + 64 at 1/4 (upsampled): 115. Random weights from
    ``seed`` unless a state dict is loaded.
    """

    out_channels = 115

    def __init__(self, seed: int = 0) -> None:
        super().__init__()
        gen = torch.Generator().manual_seed(seed)
        self.c1 = nn.Conv2d(3, 16, 3, padding=1)
        self.c2 = nn.Conv2d(16, 32, 3, stride=2, padding=1)
        self.c3 = nn.Conv2d(32, 64, 3, stride=2, padding=1)
        self.c4 = nn.Conv2d(64, 64, 3, padding=2, dilation=2)
        for conv in (self.c1, self.c2, self.c3, self.c4):
            fan_in = conv.in_channels * 9
            with torch.no_grad():
                conv.weight.copy_(torch.randn(conv.weight.shape, generator=gen) * (2.0 / fan_in) ** 0.5)
                if conv.bias is not None:
                    conv.bias.zero_()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        f1 = F.relu(self.c1(x))
        f2 = F.relu(self.c2(f1))
        f4 = F.relu(self.c4(F.relu(self.c3(f2))))
        size = x.shape[-2:]
        up = [F.interpolate(f, size=size, mode="bilinear", align_corners=False) for f in (f2, f4)]
        return torch.cat([x, f1, *up], 1)


class RGBBackbone(nn.Module):
    """The floor: the pixel's colour alone."""

    out_channels = 3

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x


def load_backbone(path: str | Path) -> nn.Module:
    """A frozen backbone from a local TorchScript file or a ``ConvBackbone`` state dict."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no backbone file {path}")
    try:
        module = torch.jit.load(str(path), map_location="cpu")
    except RuntimeError:
        state = safe_torch_load(path)
        if not isinstance(state, dict):
            raise ValueError(f"{path} is neither TorchScript nor a state dict") from None
        module = ConvBackbone()
        try:
            module.load_state_dict(state)
        except RuntimeError as e:
            raise ValueError(f"{path} is not a ConvBackbone state dict: {e}") from e
    for param in module.parameters():
        param.requires_grad_(False)
    return module.eval()


def to_tensor(rgb: np.ndarray) -> torch.Tensor:
    """(H, W, 3) or (B, H, W, 3) uint8 -> (B, 3, H, W) float in [0, 1]."""
    x = torch.from_numpy(np.ascontiguousarray(rgb)).float() / 255.0
    if x.ndim == 3:
        x = x[None]
    return x.permute(0, 3, 1, 2)


@torch.no_grad()
def features_at(backbone: nn.Module, rgb: np.ndarray, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """(K, C) features of one image at pixels (rows, cols), sampled bilinearly from the feature map."""
    fmap = backbone(to_tensor(rgb))
    h, w = rgb.shape[:2]
    grid = torch.stack(
        [torch.as_tensor((cols + 0.5) / w * 2 - 1), torch.as_tensor((rows + 0.5) / h * 2 - 1)], -1
    ).float()[None, None]
    return F.grid_sample(fmap, grid, mode="bilinear", align_corners=False)[0, :, 0].T.numpy()


def mu_to_bin(mu: np.ndarray) -> np.ndarray:
    """Bin index of each μ, clipped into [0.25, 3.0]."""
    mu = np.clip(np.asarray(mu, dtype=float), FRICTION_BIN_EDGES[0], FRICTION_BIN_EDGES[-1])
    return np.clip(np.searchsorted(FRICTION_BIN_EDGES, mu, side="right") - 1, 0, NUM_BINS - 1)


class FrictionHead(nn.Module):
    """Standardise features (fixed statistics of the training set), then Linear(C, 20)."""

    mean: torch.Tensor
    std: torch.Tensor

    def __init__(self, channels: int) -> None:
        super().__init__()
        self.register_buffer("mean", torch.zeros(channels))
        self.register_buffer("std", torch.ones(channels))
        self.linear = nn.Linear(channels, NUM_BINS)

    def forward(self, feats: torch.Tensor) -> torch.Tensor:  # (..., C) -> logits (..., 20)
        return self.linear((feats - self.mean) / self.std)


def column_stats(x: np.ndarray | FeatureRows, chunk: int = 65536) -> tuple[np.ndarray, np.ndarray]:
    """Mean and (unbiased) standard deviation of every column of (K, C) rows, read ``chunk`` rows at a
    time: ``x`` may be rows of a file larger than memory."""
    n = len(x)
    total = np.zeros(x.shape[1])
    for start in range(0, n, chunk):
        total += np.asarray(x[start : start + chunk], dtype=np.float64).sum(0)
    mean = total / n
    sq = np.zeros(x.shape[1])
    for start in range(0, n, chunk):
        sq += ((np.asarray(x[start : start + chunk], dtype=np.float64) - mean) ** 2).sum(0)
    return mean, np.sqrt(sq / max(n - 1, 1))


def train_head(
    feats: np.ndarray | FeatureRows,
    labels: np.ndarray,
    epochs: int = 20,
    batch_size: int = 64,
    lr: float = 1e-3,
    seed: int = 0,
) -> tuple[FrictionHead, list[float]]:
    """Fit the head with cross-entropy on (K, C) features and their μ labels; per-epoch mean loss.

    ``feats`` may be ``FeatureRows`` (``vision.evaluate`` keeps them on disk): only a minibatch of
    rows is in memory at a time."""
    if len(feats) != len(labels) or len(feats) == 0:
        raise ValueError(f"need as many labels as features (> 0), got {len(feats)} and {len(labels)}")
    torch.manual_seed(seed)
    y = torch.as_tensor(mu_to_bin(labels))
    head = FrictionHead(feats.shape[1])
    mean, std = column_stats(feats)
    head.mean.copy_(torch.as_tensor(mean, dtype=torch.float32))
    head.std.copy_(torch.as_tensor(std, dtype=torch.float32).clamp_min(1e-6))
    opt = torch.optim.Adam(head.linear.parameters(), lr=lr)
    losses = []
    for _ in range(epochs):
        order = torch.randperm(len(feats))
        total = 0.0
        for i in range(0, len(feats), batch_size):
            idx = order[i : i + batch_size]
            rows = torch.as_tensor(np.asarray(feats[idx.numpy()]), dtype=torch.float32)
            loss = F.cross_entropy(head(rows), y[idx])
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += float(loss.detach()) * len(idx)
        losses.append(total / len(feats))
    return head, losses


class FrictionModel(nn.Module):
    """Backbone + head: full-image μ (expectation over bins) and its spread."""

    centers: torch.Tensor

    def __init__(self, backbone: nn.Module, head: FrictionHead) -> None:
        super().__init__()
        self.backbone, self.head = backbone.eval(), head.eval()
        self.register_buffer("centers", torch.as_tensor(FRICTION_BIN_CENTERS, dtype=torch.float32))

    @torch.no_grad()
    def forward(self, images: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(B, 3, H, W) in [0, 1] -> probabilities (B, H, W, 20), μ (B, H, W), spread (B, H, W)."""
        fmap = self.backbone(images)
        if fmap.shape[-2:] != images.shape[-2:]:
            fmap = F.interpolate(fmap, size=images.shape[-2:], mode="bilinear", align_corners=False)
        probs = torch.softmax(self.head(fmap.permute(0, 2, 3, 1)), -1)
        mu = probs @ self.centers
        spread = (probs @ self.centers**2 - mu**2).clamp_min(0).sqrt()
        return probs, mu, spread

    def predict(self, rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        probs, mu, spread = self(to_tensor(rgb))
        return probs.numpy(), mu.numpy(), spread.numpy()


def save_model(path: str | Path, head: FrictionHead, backbone: str = "conv", seed: int = 0, note: str = "") -> None:
    """Save a head with the name of its backbone (``conv`` with its seed, ``rgb``, or a backbone file)."""
    torch.save({"backbone": backbone, "seed": seed, "channels": head.linear.in_features, "head": head.state_dict(),
                "note": note}, path)  # fmt: skip


def load_model(path: str | Path) -> FrictionModel:
    """A ``FrictionModel`` saved by ``save_model``."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no friction model {path}")
    saved = safe_torch_load(path)
    name = saved["backbone"]
    backbone: nn.Module
    if name == "conv":
        backbone = ConvBackbone(saved["seed"])
    else:
        backbone = RGBBackbone() if name == "rgb" else load_backbone(name)
    head = FrictionHead(saved["channels"])
    head.load_state_dict(saved["head"])
    return FrictionModel(backbone, head)
