"""Train the friction head on traversal labels and measure it against the true μ of every pixel.

Rows (each a head on the same frozen backbone unless said):
    <labeller>   labels from an agent's own estimator at its footprints (one per ``--train`` set)
    oracle       the true μ at the same sparse footprints (of the first training set)
    rgb_floor    a linear head on raw RGB, trained on the oracle labels
    dense_ceiling  a head trained on the true μ of ground pixels everywhere in the frames
Scored on held-out trajectories in a held-out world (``--test``): per-pixel RMSE of the predicted
μ over all ground pixels (sky and robot masked), and over tiles no test robot walked on; a
per-type confusion (the type whose μ is nearest the prediction); how well each pair of types is told
apart (``pair_auc``, named lower μ first); the same model on overhead (drone) views of the
test world, which it never trained on.

    python -m asmp_envs.vision.evaluate --train passive=data/passive active=data/active \\
        --test data/test --out benchmarks/results/vision
"""

from __future__ import annotations

import argparse
import itertools
import json
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch
from tqdm import tqdm

from asmp_envs.commands import recorded_command, shown_path
from asmp_envs.vision.bins import FRICTION_BIN_EDGES
from asmp_envs.vision.dataset import TraversalDataset
from asmp_envs.vision.features import FeatureRows, FeatureStore
from asmp_envs.vision.labels import ESTIMATOR_HISTORY_S, dataset_world, frame_labels
from asmp_envs.vision.model import (
    ConvBackbone,
    FrictionModel,
    RGBBackbone,
    features_at,
    load_backbone,
    load_model,
    save_model,
    train_head,
)

KINDS = ("footprint", "dense")  # label pixels at the robot's footprints; ground pixels anywhere (the ceiling)


def gather(
    ds: TraversalDataset,
    backbones: dict[str, torch.nn.Module],
    scratch: Path,
    per_frame: int = 256,
    seed: int = 0,
    show: bool = True,
    max_yaw_rate: float | None = None,
) -> dict[str, dict[str, np.ndarray | FeatureRows]]:
    """Features (per backbone, ``FeatureRows`` of files in ``scratch``) and labels of sampled label pixels
    and of sampled ground pixels. Shards are read one at a time. ``max_yaw_rate``: ``frame_labels``'."""
    rng = np.random.default_rng(seed)
    world = dataset_world(ds.manifest)
    dt = ds.manifest["dt"]
    window_s = ds.manifest.get("estimator_history_s") or ESTIMATOR_HISTORY_S
    stores = {
        kind: {b: FeatureStore(scratch / f"{kind}_{b}.f32") for b in backbones} for kind in ("footprint", "dense")
    }
    out: dict[str, dict[str, list]] = {"footprint": {"est": [], "true": []}, "dense": {"true": []}}
    for shard in tqdm(ds.shards(), total=len(ds), desc=f"features {ds.root.name}", disable=not show):
        for f in range(len(shard["frame_step"])):
            lab = frame_labels(shard, f, ds.camera, world, dt=dt, max_yaw_rate=max_yaw_rate, window_s=window_s)
            seg = shard["seg"][f]
            picks = {}
            if len(lab.mu):
                k = rng.choice(len(lab.mu), size=min(per_frame, len(lab.mu)), replace=False)
                picks["footprint"] = (lab.rows[k], lab.cols[k])
                out["footprint"]["est"].append(lab.mu[k])
                out["footprint"]["true"].append(shard["tile_mu"][seg[lab.rows[k], lab.cols[k]]])
            gr, gc = np.nonzero(seg >= 0)
            if len(gr):
                k = rng.choice(len(gr), size=min(per_frame, len(gr)), replace=False)
                picks["dense"] = (gr[k], gc[k])
                out["dense"]["true"].append(shard["tile_mu"][seg[gr[k], gc[k]]])
            for name, net in backbones.items():
                for kind, (r, c) in picks.items():
                    stores[kind][name].append(features_at(net, shard["rgb"][f], r, c))
    result: dict[str, dict[str, np.ndarray | FeatureRows]] = {
        kind: {k: np.concatenate(v) if v else np.zeros(0) for k, v in d.items()} for kind, d in out.items()
    }
    for kind, by_backbone in stores.items():
        result[kind].update({name: store.array() for name, store in by_backbone.items()})
    return result


def walked_tiles(ds: TraversalDataset) -> set[int]:
    world = dataset_world(ds.manifest)
    tiles: set[int] = set()
    for shard in ds.shards():
        tiles |= set(world.tile_at(shard["true_xy"][shard["alive"]]).tolist())
    return tiles


# Predictions are binned this finely for ``pair_auc`` (the head's output lies within the bins' range).
AUC_EDGES = np.linspace(FRICTION_BIN_EDGES[0], FRICTION_BIN_EDGES[-1], 551)


def pair_auc(lower: np.ndarray, higher: np.ndarray) -> float | None:
    """The chance that a pixel of the higher-μ type is predicted above one of the lower-μ type (ties
    count half): the area under the ROC curve of telling the two apart by the prediction, from the two
    types' histograms of predictions over the same bins. 0.5 is no better than chance, 1 a clean split.
    A gap between the two mean predictions can be wide while the pixels overlap (and narrow with none
    overlapping): this scores the overlap. None when a type has no pixels."""
    n_lo, n_hi = lower.sum(), higher.sum()
    if n_lo == 0 or n_hi == 0:
        return None
    below = np.concatenate([[0.0], np.cumsum(lower)[:-1]])  # lower-type pixels in the bins under each bin
    return float((higher * (below + 0.5 * lower)).sum() / (n_lo * n_hi))


def score(model: FrictionModel, ds: TraversalDataset, type_mus: dict[str, float], frames_every: int = 1) -> dict:
    """RMSE over ground pixels, over never-walked tiles, the per-type confusion, the mean
    prediction on each type's pixels and ``pair_auc`` of every pair of types, named lower μ first."""
    walked = walked_tiles(ds)
    names = list(type_mus)
    mus = np.array([type_mus[n] for n in names])
    sq_all, n_all, sq_new, n_new = 0.0, 0, 0.0, 0
    confusion = np.zeros((len(names), len(names)))
    pred_sum = np.zeros(len(names))
    hist = np.zeros((len(names), len(AUC_EDGES) - 1))
    for shard in ds.shards():
        for f in range(0, len(shard["frame_step"]), frames_every):
            seg = shard["seg"][f]
            ground = seg >= 0
            _, mu, _ = model.predict(shard["rgb"][f])
            pred, true = mu[0][ground], shard["tile_mu"][seg[ground]]
            err = (pred - true) ** 2
            sq_all += float(err.sum())
            n_all += len(err)
            new = ~np.isin(seg[ground], list(walked))
            sq_new += float(err[new].sum())
            n_new += int(new.sum())
            t_idx = np.abs(true[:, None] - mus[None]).argmin(1)
            p_idx = np.abs(pred[:, None] - mus[None]).argmin(1)
            np.add.at(confusion, (t_idx, p_idx), 1)
            np.add.at(pred_sum, t_idx, pred)
            bins = np.clip(np.searchsorted(AUC_EDGES, pred, side="right") - 1, 0, hist.shape[1] - 1)
            np.add.at(hist, (t_idx, bins), 1)
    counts = confusion.sum(1)
    mean_pred = {n: float(pred_sum[i] / counts[i]) if counts[i] else None for i, n in enumerate(names)}
    confusion /= np.maximum(counts[:, None], 1)
    by_mu = sorted(range(len(names)), key=lambda i: mus[i])
    pairs = {f"{names[a]}-{names[b]}": pair_auc(hist[a], hist[b]) for a, b in itertools.combinations(by_mu, 2)}
    return {
        "rmse": float(np.sqrt(sq_all / max(n_all, 1))),
        "rmse_never_walked": float(np.sqrt(sq_new / n_new)) if n_new else None,
        "pixels": n_all,
        "pixels_never_walked": n_new,
        "confusion": {"types": names, "rows_true_cols_predicted": confusion.round(3).tolist()},
        "mean_prediction_by_type": mean_pred,
        "pair_auc": pairs,
    }


def overhead_views(ds: TraversalDataset, count: int = 4, size=(240, 320), height: float = 8.0, seed: int = 0):
    """Drone views of the test world: RGB, true μ per pixel (NaN off the ground), ground mask."""
    import mujoco

    from asmp_envs.cameras import Camera
    from asmp_envs.sim.scene import OVERHEAD_CAMERA, build_scene

    world = dataset_world(ds.manifest)
    tile_mu = ds.shard(0)["tile_mu"]
    scene = build_scene(world)
    model = scene.model
    data = mujoco.MjData(model)
    data.qpos[2] = -5.0  # the robot out of sight, under the ground
    renderer = mujoco.Renderer(model, *size)
    cam = model.camera(OVERHEAD_CAMERA).id
    rng = np.random.default_rng(seed)
    ex, ey = world.extent
    views = []
    for _ in range(count):
        model.cam_pos[cam] = [rng.uniform(-ex / 2, ex / 2), rng.uniform(-ey / 2, ey / 2), height]
        mujoco.mj_forward(model, data)
        renderer.update_scene(data, camera=cam)
        rgb = renderer.render()
        camera = Camera(size[1], size[0], float(model.cam_fovy[cam]), data.cam_xpos[cam].copy(),
                        data.cam_xmat[cam].reshape(3, 3).copy())  # fmt: skip
        xy = camera.ground_points()
        inside = (np.abs(xy[..., 0]) < ex) & (np.abs(xy[..., 1]) < ey)
        mu = np.where(inside, tile_mu[world.tile_at(np.nan_to_num(xy))], np.nan)
        views.append((rgb, mu))
    renderer.close()
    return views


def score_overhead(model: FrictionModel, views) -> float:
    sq, n = 0.0, 0
    for rgb, mu in views:
        ok = np.isfinite(mu)
        pred = model.predict(rgb)[1][0]
        sq += float(((pred[ok] - mu[ok]) ** 2).sum())
        n += int(ok.sum())
    return float(np.sqrt(sq / max(n, 1)))


def figure(model: FrictionModel, ds: TraversalDataset, views, path: Path, title: str) -> None:
    import cv2

    def colour(mu):
        level = np.clip((np.nan_to_num(mu, nan=0.25) - 0.25) / 2.75, 0, 1)
        img = cv2.applyColorMap((255 * level).astype(np.uint8), cv2.COLORMAP_VIRIDIS)[..., ::-1].copy()
        img[~np.isfinite(mu)] = 0
        return img

    rows = []
    shard = ds.shard(0)
    for f in (0, len(shard["frame_step"]) // 2):
        seg = shard["seg"][f]
        true = np.where(seg >= 0, shard["tile_mu"][np.maximum(seg, 0)], np.nan)
        pred = model.predict(shard["rgb"][f])[1][0]
        rows.append(np.concatenate([shard["rgb"][f], colour(np.where(seg >= 0, pred, np.nan)), colour(true)], 1))
    for rgb, mu in views[:2]:
        pred = model.predict(rgb)[1][0]
        rows.append(np.concatenate([rgb, colour(pred), colour(mu)], 1))
    img = np.concatenate(rows, 0)
    cv2.putText(img, f"{title}: image | predicted mu | true mu (0.25-3.0)", (6, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.45,
                (255, 255, 255), 1, cv2.LINE_AA)  # fmt: skip
    cv2.imwrite(str(path), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))


def label_figure(ds: TraversalDataset, path: Path, count: int = 4) -> None:
    """Frames with their labels (estimated odometry, ê 0.3 s after passing) painted in μ colours."""
    import cv2

    from asmp_envs.vision.labels import overlay

    world = dataset_world(ds.manifest)
    shard = ds.shard(0)
    frames = np.linspace(len(shard["frame_step"]) // 4, len(shard["frame_step"]) - 30, count).astype(int)
    dt = ds.manifest["dt"]
    tiles = [overlay(shard["rgb"][f], frame_labels(shard, int(f), ds.camera, world, dt=dt)) for f in frames]
    img = np.concatenate([np.concatenate(tiles[: count // 2], 1), np.concatenate(tiles[count // 2 :], 1)], 0)
    cv2.putText(img, "labels: footprints 1-5 m ahead, coloured by the estimate felt there (viridis 0.25-3.0)",
                (6, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (255, 255, 255), 1, cv2.LINE_AA)  # fmt: skip
    cv2.imwrite(str(path), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))


def inference_speed(model: FrictionModel, size=(240, 320), repeats: int = 20) -> float:
    x = torch.rand(1, 3, *size)
    model(x)
    t = time.perf_counter()
    for _ in range(repeats):
        model(x)
    return repeats / (time.perf_counter() - t)


def _heads_of(name: str, first: bool, data: dict, ds: TraversalDataset, result: dict, epochs: int) -> dict:
    """The heads one training set makes: its labeller's, and for the first set the oracle, floor and
    ceiling rows; the set's label statistics go into ``result["labels"]``."""
    fp = data["footprint"]
    result.setdefault("labels", {})[name] = {
        "pixels": int(len(fp["est"])),
        "frames": sum(s["frames"] for s in ds.manifest["shards"]),
        "label_rmse_vs_true": float(np.sqrt(np.mean((fp["est"] - fp["true"]) ** 2))),
    }
    heads: dict[str, tuple[str, Any]] = {name: ("conv", train_head(fp["conv"], fp["est"], epochs=epochs)[0])}
    if first:
        heads["oracle"] = ("conv", train_head(fp["conv"], fp["true"], epochs=epochs)[0])
        heads["rgb_floor"] = ("rgb", train_head(fp["rgb"], fp["true"], epochs=epochs)[0])
        dense = data["dense"]
        heads["dense_ceiling"] = ("conv", train_head(dense["conv"], dense["true"], epochs=epochs)[0])
    return heads


def type_frictions(ds: TraversalDataset) -> dict[str, float]:
    """The μ of each terrain type of a data set's world, in the world's order."""
    from asmp_envs.sim.terrain import TERRAIN_TYPES

    return {name: TERRAIN_TYPES[name].friction for name in ds.manifest["world"]["types"]}


def run(
    train_sets: dict[str, Path], test: Path, out: Path, per_frame: int = 256, epochs: int = 20,
    backbone: Path | None = None, max_yaw_rate: float | None = None, labellers_only: bool = False,
) -> dict[str, Any]:  # fmt: skip
    """``backbone``: a backbone file for the feature rows (default: ``ConvBackbone`` random weights, seed 0).
    ``max_yaw_rate`` (rad/s): label only where the robot walked nearly straight (``frame_labels``).
    ``labellers_only``: write only ``vision.json``'s rows and each labeller's prediction figure into ``out``
    (no heads, no label overlay, no reference rows' figures: a second collection draw's folder; such a
    folder cannot be scored again with ``rescore``)."""
    torch.set_num_threads(2)
    first = TraversalDataset(next(iter(train_sets.values())))
    test_ds = TraversalDataset(test, camera=first.camera)
    conv = load_backbone(backbone) if backbone is not None else ConvBackbone(seed=0).eval()
    backbones = {"conv": conv, "rgb": RGBBackbone()}
    conv_name = str(backbone) if backbone is not None else "conv"
    type_mus = type_frictions(test_ds)
    views = overhead_views(test_ds)
    result: dict[str, Any] = {
        "train_sets": {k: shown_path(v) for k, v in train_sets.items()},
        "test_set": shown_path(test),
    }
    result["backbone"] = conv_name if backbone is not None else "ConvBackbone(seed=0), random weights"
    result["label_max_yaw_rate"] = max_yaw_rate
    result["rows"] = {}
    heads: dict[str, tuple[str, Any]] = {}
    for i, (name, path) in enumerate(train_sets.items()):
        ds = TraversalDataset(path, camera=first.camera)
        with tempfile.TemporaryDirectory(prefix="asmp_features_") as scratch:
            data = gather(ds, backbones, Path(scratch), per_frame, max_yaw_rate=max_yaw_rate)
            heads.update(_heads_of(name, i == 0, data, ds, result, epochs))
    out.mkdir(parents=True, exist_ok=True)
    if not labellers_only:
        label_figure(first, out / "labels_overlay.png")
    for name, (bb, head) in tqdm(heads.items(), desc="score"):
        model = FrictionModel(backbones[bb], head)
        row = score(model, test_ds, type_mus)
        row["overhead_rmse"] = score_overhead(model, views)
        row["overhead_over_robot_view"] = row["overhead_rmse"] / row["rmse"]
        result["rows"][name] = row
        if labellers_only and name not in train_sets:
            continue
        figure(model, test_ds, views, out / f"predictions_{name}.png", name)
        if not labellers_only:
            note = f"head trained on {name} labels of {result['train_sets']}"
            save_model(out / f"model_{name}.pt", head, conv_name if bb == "conv" else bb, note=note)
    result["inference_images_per_s_320x240"] = inference_speed(FrictionModel(backbones["conv"], heads["oracle"][1]))
    return result


def rescore(out: Path, test: Path) -> dict[str, Any]:
    """Score the heads an evaluation saved (``<out>/model_<row>.pt``) on ``test`` again with ``score``,
    updating their rows of ``<out>/vision.json`` (its overhead scores kept): for measures added
    after the heads were trained, without training them again."""
    path = out / "vision.json"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no evaluation to score again")
    result = json.loads(path.read_text())
    if shown_path(test) != result["test_set"]:
        raise ValueError(f"{path} was scored on {result['test_set']}, not {shown_path(test)}")
    test_ds = TraversalDataset(test)
    type_mus = type_frictions(test_ds)
    for name, row in result["rows"].items():
        row.update(score(load_model(out / f"model_{name}.pt"), test_ds, type_mus))
    return result


def main(argv: list[str] | None = None) -> dict:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--train", nargs="+", help="name=dataset_dir, one per labeller")
    p.add_argument("--test", type=Path, required=True)
    p.add_argument("--out", type=Path, default=Path("vision_evaluation"))
    p.add_argument("--per-frame", type=int, default=256, help="label pixels sampled per frame")
    p.add_argument("--epochs", type=int, default=20)
    p.add_argument("--backbone", type=Path, default=None, help="a backbone file (default: random ConvBackbone)")
    p.add_argument("--label-max-yaw-rate", type=float, default=None,
                   help="rad/s: label only positions passed while the robot's mean yaw rate over the estimator's "
                        "history was at most this (default: every position, as the paper)")  # fmt: skip
    p.add_argument("--labellers-only", action="store_true",
                   help="write only vision.json and each labeller's prediction figure into --out (no heads: "
                        "such a folder cannot be --rescore'd)")  # fmt: skip
    p.add_argument("--rescore", action="store_true",
                   help="score the heads saved in --out on --test again (no training), in vision.json")  # fmt: skip
    args = p.parse_args(argv)
    if args.rescore:
        result = rescore(args.out, args.test)
        result["rescore_command"] = recorded_command("asmp_envs.vision.evaluate", argv)
        (args.out / "vision.json").write_text(json.dumps(result, indent=2) + "\n")
        return result
    if not args.train:
        p.error("--train is required (or --rescore)")
    sets = {}
    for item in args.train:
        if "=" not in item:
            raise SystemExit(f"--train takes name=dataset_dir, got {item!r}")
        name, path = item.split("=", 1)
        sets[name] = Path(path)
    result = run(sets, args.test, args.out, args.per_frame, args.epochs, args.backbone, args.label_max_yaw_rate,
                 labellers_only=args.labellers_only)  # fmt: skip
    result["command"] = recorded_command("asmp_envs.vision.evaluate", argv)
    (args.out / "vision.json").write_text(json.dumps(result, indent=2) + "\n")
    for name, row in result["rows"].items():
        new = row["rmse_never_walked"]
        print(f"{name}: RMSE {row['rmse']:.3f} (never walked {new}), overhead {row['overhead_rmse']:.3f}")
    return result


if __name__ == "__main__":
    main()
