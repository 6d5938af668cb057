"""Where a labeller's vision labels go wrong: its estimate per step against the turn rate, and its
footprint labels per terrain type against the label delay.

    python benchmarks/vision_label_diagnostics.py ../data/ship_passive_world0 ../data/ship_active_world0 \
        --out benchmarks/results/vision/label_diagnostics.json

For each collected data set (``asmp_envs.vision.collect``):

- ``by_yaw_rate``: the per-step friction estimate against the μ of the tile under the trunk, on
  steps more than ``--settled-s`` into a tile, binned by the robot's true yaw rate (smoothed over
  0.5 s): RMSE and bias per bin.
- ``by_delay``: the footprint labels of every ``--frames-every``-th frame (``frame_labels``) for each
  label delay, clipped to the vision head's range (0.25–3.0, what its bins can hold): per type the
  mean and SD, and ``pair_auc`` of the labels themselves for every pair of types.
"""

from __future__ import annotations

import argparse
import itertools
import json
from pathlib import Path

import numpy as np

from asmp_envs.commands import recorded_command, shown_path
from asmp_envs.vision.bins import FRICTION_BIN_EDGES
from asmp_envs.vision.dataset import TraversalDataset
from asmp_envs.vision.evaluate import AUC_EDGES, pair_auc
from asmp_envs.vision.labels import dataset_world, frame_labels

YAW_BINS = (0.0, 0.15, 0.3, 0.5, np.inf)  # rad/s


def by_yaw_rate(ds: TraversalDataset, settled_s: float) -> list[dict]:
    world = dataset_world(ds.manifest)
    dt = ds.manifest["dt"]
    err, rate = [], []
    for shard in ds.shards():
        tile = world.tile_at(shard["true_xy"])
        entered = np.r_[True, tile[1:] != tile[:-1]]
        start = np.maximum.accumulate(np.where(entered, np.arange(len(tile)), 0))  # the step the tile was entered
        settled = (np.arange(len(tile)) - start) * dt > settled_s
        window = np.ones(int(round(0.5 / dt))) / round(0.5 / dt)
        yaw_rate = np.abs(np.convolve(np.gradient(np.unwrap(shard["true_yaw"])) / dt, window, "same"))
        keep = shard["alive"] & settled
        err.append(shard["estimate"][keep, 0] - shard["tile_mu"][tile[keep]])
        rate.append(yaw_rate[keep])
    err, rate = np.concatenate(err), np.concatenate(rate)
    rows = []
    for lo, hi in itertools.pairwise(YAW_BINS):
        e = err[(rate >= lo) & (rate < hi)]
        rows.append({"yaw_rate": [lo, None if np.isinf(hi) else hi], "steps": len(e),
                     "rmse": float(np.sqrt(np.mean(e**2))) if len(e) else None,
                     "bias": float(e.mean()) if len(e) else None})  # fmt: skip
    return rows


def by_delay(ds: TraversalDataset, delays: list[float], frames_every: int) -> dict[str, dict]:
    world = dataset_world(ds.manifest)
    out = {}
    for delay in delays:
        est, true = [], []
        for shard in ds.shards():
            for f in range(0, len(shard["frame_step"]), frames_every):
                lab = frame_labels(shard, f, ds.camera, world, dt=ds.manifest["dt"], delay_s=delay)
                est.append(lab.mu)
                true.append(lab.true_mu)
        label = np.clip(np.concatenate(est), FRICTION_BIN_EDGES[0], FRICTION_BIN_EDGES[-1])
        true = np.concatenate(true)
        types = {round(float(m), 2): np.isclose(true, m) for m in np.unique(true)}  # the types' μ (stored as float32)
        hists = {m: np.histogram(label[s], bins=AUC_EDGES)[0].astype(float) for m, s in types.items()}
        out[str(delay)] = {
            "by_true_mu": {
                str(m): {"pixels": int(s.sum()), "mean": float(label[s].mean()), "sd": float(label[s].std())}
                for m, s in types.items()
            },  # fmt: skip
            "pair_auc": {f"{a}-{b}": pair_auc(hists[a], hists[b]) for a, b in itertools.combinations(sorted(hists), 2)},
        }
    return out


def main(argv: list[str] | None = None) -> dict:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("datasets", nargs="+", type=Path)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--settled-s", type=float, default=1.0, help="steps this long into a tile count")
    p.add_argument("--delays", type=float, nargs="+", default=[0.0, 0.3, 0.6, 1.0], help="label delays (s)")
    p.add_argument("--frames-every", type=int, default=5)
    args = p.parse_args(argv)
    result = {
        "command": recorded_command("benchmarks/vision_label_diagnostics.py", argv).replace("-m ", "", 1),
        "datasets": {},
    }
    for path in args.datasets:
        ds = TraversalDataset(path)
        result["datasets"][shown_path(path)] = {
            "agent": ds.manifest.get("agent"),
            "by_yaw_rate": by_yaw_rate(ds, args.settled_s),
            "by_delay": by_delay(ds, args.delays, args.frames_every),
        }
        print(f"{path}: done")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    return result


if __name__ == "__main__":
    main()
