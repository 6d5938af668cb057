"""Vision: traversal collection, its on-disk format, and the labels projected into the frames."""

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from asmp_envs.vision.dataset import SEG_ROBOT, SEG_SKY, TraversalDataset


@pytest.fixture(scope="module")
def agent():
    from asmp_envs.agents import DEFAULT_AGENT, load_agent

    return load_agent(DEFAULT_AGENT)


@pytest.fixture(scope="module")
def dataset(agent, tmp_path_factory):
    from asmp_envs.vision.collect import collect

    out = tmp_path_factory.mktemp("traversals")
    collect(agent, out, minutes=0.2, robots=2, episode_s=6.0, show_progress=False)  # 60 frames
    return out


def test_collection_writes_a_numpy_readable_chunked_data_set(dataset):
    manifest = json.loads((dataset / "manifest.json").read_text())
    assert manifest["camera"]["model"] == "perspective" and len(manifest["shards"]) == 2
    assert (
        manifest["agent"] == "trained_agents/ppo/ASMP-Go1-Passive-v0_1/ASMP-Go1-Passive-v0.zip"
    )  # as in the repository
    with np.load(dataset / manifest["shards"][0]["file"]) as z:  # NumPy alone reads it
        rgb, seg, steps = z["rgb"], z["seg"], z["frame_step"]
        assert rgb.shape[1:] == (240, 320, 3) and rgb.dtype == np.uint8
        assert seg.shape == rgb.shape[:3] and len(steps) == len(rgb) == 30
        np.testing.assert_array_equal(np.diff(steps), 10)  # 5 fps at 50 Hz
        assert z["estimate"].shape == (len(z["alive"]), 7)
        assert (seg >= 0).mean() > 0.3 and (seg == SEG_SKY).any()
        mu = z["tile_mu"][seg[seg >= 0]]
        assert set(np.round(mu.astype(float), 2).tolist()) <= {0.25, 1.17, 2.08, 3.0}  # the terrain types' μ
        # the estimated odometry starts at the true pose and drifts from it
        drift = np.linalg.norm(z["est_xy"] - z["true_xy"], axis=1)
        assert drift[0] < 0.05 and np.isfinite(drift).all()


def test_labels_with_the_true_pose_fall_on_the_tiles_the_robot_crossed(dataset):
    from asmp_envs.vision.labels import dataset_world, frame_labels

    ds = TraversalDataset(dataset)
    world = dataset_world(ds.manifest)
    total = centre = crossed = 0
    for shard in ds.shards():
        for f in range(len(shard["frame_step"])):
            lab = frame_labels(shard, f, ds.camera, world, true_pose=True)
            seg = shard["seg"][f][lab.rows, lab.cols]
            assert (seg != SEG_ROBOT).all()  # hidden by the robot: skipped
            total += len(seg)
            centre += int((seg == lab.tile).sum())
            crossed += int((seg[:, None] == lab.crossed).any(axis=1).sum())
    assert total > 10_000
    assert crossed / total >= 0.95  # on a tile that the trunk-wide footprint crossed
    assert centre / total >= 0.85  # on the tile under the footprint's centre line (straddles lose the rest)


def test_labels_from_estimated_odometry_carry_the_estimate_felt_there(dataset):
    from asmp_envs.vision.labels import dataset_world, frame_labels, overlay

    ds = TraversalDataset(dataset)
    shard = ds.shard(0)
    world = dataset_world(ds.manifest)
    f = len(shard["frame_step"]) // 2
    lab = frame_labels(shard, f, ds.camera, world)
    assert len(lab.mu) > 0
    np.testing.assert_array_equal(lab.mu, shard["estimate"][lab.step + 15, 0])  # ê 0.3 s after passing
    assert (lab.step > shard["frame_step"][f]).all()  # a forward camera sees where it will walk
    img = overlay(shard["rgb"][f], lab)
    assert img.shape == shard["rgb"][f].shape and (img != shard["rgb"][f]).any()


def test_labels_where_the_robot_walked_straight_keep_only_low_yaw_rate_estimates(dataset):
    from asmp_envs.vision.labels import dataset_world, frame_labels

    ds = TraversalDataset(dataset)
    shard = ds.shard(0)
    world = dataset_world(ds.manifest)
    yaw = np.unwrap(shard["est_yaw"])
    rate = np.full(len(yaw), np.inf)
    rate[30:] = np.abs(yaw[30:] - yaw[:-30]) / 0.6  # over the estimator's 0.6 s history
    f = len(shard["frame_step"]) // 2
    every = frame_labels(shard, f, ds.camera, world)
    threshold = float(np.median(rate[every.step + 15]))  # some positions above it, some below
    straight = frame_labels(shard, f, ds.camera, world, max_yaw_rate=threshold)
    assert 0 < len(straight.mu) < len(every.mu)
    assert (rate[straight.step + 15] <= threshold).all()
    assert set(straight.step.tolist()) <= set(every.step.tolist())
    loose = frame_labels(shard, f, ds.camera, world, max_yaw_rate=float(rate[np.isfinite(rate)].max()) + 1)
    assert len(loose.mu) == len(frame_labels(shard, f, ds.camera, world, max_yaw_rate=1e9).mu)
    with pytest.raises(ValueError, match="max_yaw_rate"):
        frame_labels(shard, f, ds.camera, world, max_yaw_rate=0.0)


def test_bad_data_gives_errors_that_name_the_file(dataset, tmp_path):
    import shutil

    copy = tmp_path / "copy"
    shutil.copytree(dataset, copy)
    manifest = json.loads((copy / "manifest.json").read_text())
    bad = copy / manifest["shards"][1]["file"]
    bad.write_bytes(bad.read_bytes()[:1000])
    ds = TraversalDataset(copy)
    ds.shard(0)
    with pytest.raises(ValueError, match=bad.name):
        ds.shard(1)
    other = dict(manifest["camera"], fovy_deg=90.0)
    with pytest.raises(ValueError, match="was recorded with camera"):
        TraversalDataset(copy, camera=other)
    with pytest.raises(FileNotFoundError, match="not a traversal data set"):
        TraversalDataset(tmp_path)


@pytest.mark.slow
def test_an_interrupted_collection_keeps_the_shards_it_wrote(agent, tmp_path, monkeypatch):
    from asmp_envs.vision import collect as collect_module

    real, calls = collect_module.write_shard, []

    def write_then_die(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt  # killed while writing the second shard
        return real(*args, **kwargs)

    monkeypatch.setattr(collect_module, "write_shard", write_then_die)
    with pytest.raises(KeyboardInterrupt):
        collect_module.collect(agent, tmp_path, minutes=0.1, robots=2, episode_s=3.0, show_progress=False)
    ds = TraversalDataset(tmp_path)
    assert len(ds) == 1 and len(ds.shard(0)["frame_step"]) == 15


def test_a_camera_inside_the_body_or_at_the_sky_is_refused():
    from asmp_envs.vision.collect import check_camera

    seg = np.full((10, 10), 3, np.int16)
    check_camera(seg)
    seg[:6] = SEG_ROBOT
    with pytest.raises(ValueError, match="inside the robot"):
        check_camera(seg)
    seg[:] = SEG_SKY
    with pytest.raises(ValueError, match="sky"):
        check_camera(seg)


def test_the_equirectangular_camera_projects_where_its_cube_render_shows(agent, tmp_path):
    from asmp_envs.vision.collect import collect
    from asmp_envs.vision.labels import dataset_world, frame_labels

    camera = {"model": "equirect", "width": 256, "height": 128, "cube_size": 128}
    collect(agent, tmp_path, minutes=0.05, robots=1, episode_s=3.0, camera=camera, show_progress=False)
    ds = TraversalDataset(tmp_path)
    shard, world = ds.shard(0), dataset_world(ds.manifest)
    total = hit = 0
    for f in range(len(shard["frame_step"])):
        lab = frame_labels(shard, f, ds.camera, world, true_pose=True, near=0.5, far=3.0)
        seg = shard["seg"][f][lab.rows, lab.cols]
        total += len(seg)
        hit += int((seg[:, None] == lab.crossed).any(axis=1).sum())
    assert total > 100 and hit / total >= 0.9


def test_backbones_load_from_torchscript_and_from_a_state_dict(tmp_path):
    import torch

    from asmp_envs.vision.model import ConvBackbone, load_backbone

    net = ConvBackbone(seed=3).eval()
    x = torch.rand(1, 3, 24, 32)
    torch.jit.save(torch.jit.trace(net, x), tmp_path / "script.pt")
    torch.save(net.state_dict(), tmp_path / "state.pt")
    for name in ("script.pt", "state.pt"):
        loaded = load_backbone(tmp_path / name)
        torch.testing.assert_close(loaded(x), net(x))
        assert not any(p.requires_grad for p in loaded.parameters())  # frozen
    torch.save({"not": torch.zeros(2)}, tmp_path / "other.pt")
    with pytest.raises(ValueError, match="not a ConvBackbone"):
        load_backbone(tmp_path / "other.pt")
    with pytest.raises(FileNotFoundError):
        load_backbone(tmp_path / "missing.pt")


def test_the_head_learns_bins_and_the_model_reports_mean_and_spread():
    from asmp_envs.vision.bins import FRICTION_BIN_CENTERS
    from asmp_envs.vision.model import FrictionModel, RGBBackbone, mu_to_bin, train_head

    assert mu_to_bin([0.0, 0.25, 3.0, 9.0]).tolist() == [0, 0, 19, 19]  # labels clipped into [0.25, 3]
    rng = np.random.default_rng(0)
    palette = np.eye(3)  # three "terrain types": red, green, blue, each with its own μ
    type_mu = np.array([0.4, 1.6, 2.8])
    kind = rng.integers(3, size=3000)
    colour = palette[kind] * 0.8 + rng.uniform(0, 0.2, size=(3000, 3))
    head, losses = train_head(colour, type_mu[kind], epochs=20, lr=1e-2)  # few samples: a larger step
    assert losses[-1] < 0.5 * losses[0]
    model = FrictionModel(RGBBackbone(), head)
    img = (255 * (palette * 0.8 + 0.1))[None].astype(np.uint8)  # one pixel of each colour
    probs, pred, spread = model.predict(img)
    assert probs.shape == (1, 1, 3, 20) and np.allclose(probs.sum(-1), 1, atol=1e-5)
    np.testing.assert_allclose(pred[0, 0], type_mu, atol=0.3)
    assert (spread >= 0).all() and (spread < 0.5).all()
    np.testing.assert_allclose(pred, probs @ FRICTION_BIN_CENTERS, rtol=1e-5)
    with pytest.raises(ValueError, match="as many labels"):
        train_head(colour, type_mu[kind][:10])


def test_pair_auc_is_the_chance_a_higher_type_pixel_reads_above_a_lower_one():
    from asmp_envs.vision.evaluate import AUC_EDGES, pair_auc

    def hist(pred):
        return np.histogram(pred, bins=AUC_EDGES)[0].astype(float)

    rng = np.random.default_rng(0)
    lo, hi = rng.normal(1.0, 0.3, 400).clip(0.3, 2.9), rng.normal(1.4, 0.3, 300).clip(0.3, 2.9)
    brute = ((hi[:, None] > lo[None]) + 0.5 * (hi[:, None] == lo[None])).mean()  # every pair of pixels
    assert pair_auc(hist(lo), hist(hi)) == pytest.approx(brute, abs=0.01)  # to the bins' width
    assert pair_auc(hist(lo), hist(lo)) == pytest.approx(0.5)
    assert pair_auc(hist(np.full(5, 0.5)), hist(np.full(5, 2.5))) == 1.0
    assert pair_auc(hist(np.full(5, 2.5)), hist(np.full(5, 0.5))) == 0.0
    # a wide gap of means with overlapping pixels scores below a narrow gap with none
    wide = pair_auc(hist(np.r_[np.full(90, 0.5), np.full(10, 2.0)]), hist(np.r_[np.full(50, 1.0), np.full(50, 2.9)]))
    narrow = pair_auc(hist(np.full(100, 1.0)), hist(np.full(100, 1.2)))
    assert wide < narrow == 1.0
    assert pair_auc(hist(lo), np.zeros(len(AUC_EDGES) - 1)) is None


@pytest.mark.slow
def test_vision_evaluation_runs_end_to_end_at_a_tiny_size(dataset, tmp_path):
    from asmp_envs.vision import evaluate

    result = evaluate.main(
        ["--train", f"passive={dataset}", "--test", str(dataset), "--out", str(tmp_path), "--epochs", "1",
         "--per-frame", "16"]
    )  # fmt: skip
    assert set(result["rows"]) == {"passive", "oracle", "rgb_floor", "dense_ceiling"}
    for row in result["rows"].values():
        assert np.isfinite(row["rmse"]) and row["overhead_rmse"] > 0
        confusion = np.array(row["confusion"]["rows_true_cols_predicted"])  # rounded to 3 decimals
        assert np.allclose(confusion.sum(1)[:1], 1.0, atol=5e-4 * confusion.shape[1])
    assert (tmp_path / "vision.json").is_file() and (tmp_path / "predictions_oracle.png").is_file()
    assert result["inference_images_per_s_320x240"] > 0
    for row in result["rows"].values():  # the mean prediction on each type's pixels, where the type is seen
        means = [m for m in row["mean_prediction_by_type"].values() if m is not None]
        assert means and all(0.0 < m < 4.0 for m in means)
        aucs = [a for a in row["pair_auc"].values() if a is not None]
        assert all(0.0 <= a <= 1.0 for a in aucs)
    # the saved heads scored again on the test set: the same scores, without training
    again = evaluate.main(["--rescore", "--test", str(dataset), "--out", str(tmp_path)])
    for name, row in result["rows"].items():
        assert again["rows"][name]["rmse"] == pytest.approx(row["rmse"], rel=1e-5)
        assert again["rows"][name]["mean_prediction_by_type"] == pytest.approx(row["mean_prediction_by_type"], rel=1e-5)
        assert again["rows"][name]["pair_auc"] == pytest.approx(row["pair_auc"], abs=1e-3)
    assert json.loads((tmp_path / "vision.json").read_text())["rescore_command"].startswith("python -m")
    with pytest.raises(ValueError, match="scored on"):
        evaluate.rescore(tmp_path, tmp_path / "elsewhere")
    # a second draw's folder: every row scored, only the labellers' figures and the JSON written
    lean = tmp_path / "labellers_only"
    small = evaluate.main(
        ["--train", f"passive={dataset}", "--test", str(dataset), "--out", str(lean), "--epochs", "1",
         "--per-frame", "16", "--labellers-only"]
    )  # fmt: skip
    assert set(small["rows"]) == set(result["rows"])
    assert sorted(p.name for p in lean.iterdir()) == ["predictions_passive.png", "vision.json"]
    assert "--labellers-only" in json.loads((lean / "vision.json").read_text())["command"]


@pytest.mark.slow
def test_pretraining_without_labels_lowers_its_loss_and_the_evaluation_uses_the_file(dataset, tmp_path):
    from asmp_envs.vision import evaluate
    from asmp_envs.vision.model import ConvBackbone, load_backbone, load_model
    from asmp_envs.vision.pretrain import main as pretrain_main

    out = tmp_path / "bb.pt"
    report = pretrain_main(["--out", str(out), "--world-seeds", "10", "12", "--per-world", "3", "--max-steps", "40",
                            "--batch", "4", "--points", "16"])  # fmt: skip
    assert report["frames"] == 6 and report["steps"] == 40
    first, last = report["curve"][0]["loss"], np.mean([c["loss"] for c in report["curve"][-2:]])
    assert last < 0.8 * first  # the contrastive task is being learned
    bb = load_backbone(out)
    assert isinstance(bb, ConvBackbone) and not any(p.requires_grad for p in bb.parameters())
    assert not torch.equal(bb.c1.weight, ConvBackbone(seed=0).c1.weight)  # trained, not the random init
    with pytest.raises(SystemExit):
        pretrain_main(["--out", str(out), "--world-seeds", "0", "3"])  # the benchmarks' worlds are refused
    result = evaluate.main(["--train", f"passive={dataset}", "--test", str(dataset), "--out", str(tmp_path / "ev"),
                            "--epochs", "1", "--per-frame", "16", "--backbone", str(out)])  # fmt: skip
    assert result["backbone"] == str(out)
    model = load_model(tmp_path / "ev" / "model_oracle.pt")
    assert torch.equal(model.backbone.c1.weight, bb.c1.weight)


def test_features_stay_on_disk_and_the_head_trains_from_the_file(tmp_path):
    from asmp_envs.vision.features import FeatureRows, FeatureStore
    from asmp_envs.vision.model import column_stats, train_head

    rng = np.random.default_rng(0)
    store = FeatureStore(tmp_path / "f.f32")
    rows = [rng.normal(size=(n, 5)).astype(np.float32) for n in (7, 11, 3)]
    for r in rows:
        store.append(r)
    stored, every = store.array(), np.concatenate(rows)
    assert isinstance(stored, FeatureRows) and stored.shape == (21, 5) and len(stored) == 21
    np.testing.assert_array_equal(np.asarray(stored), every)
    np.testing.assert_array_equal(stored[3:9], every[3:9])
    picks = np.array([20, 0, 5, 5, -1])  # any order, repeats, from the end: as numpy indexes
    np.testing.assert_array_equal(stored[picks], every[picks])
    assert stored[np.zeros(0, int)].shape == (0, 5) and stored[30:40].shape == (0, 5)
    for bad in (np.array([21]), np.array([0.5]), slice(0, 10, 2)):
        with pytest.raises(IndexError):
            stored[bad]
    mean, std = column_stats(stored, chunk=4)  # chunked: the same as all at once
    np.testing.assert_allclose(mean, every.mean(0), rtol=1e-6)
    np.testing.assert_allclose(std, every.std(0, ddof=1), rtol=1e-6)
    with pytest.raises(ValueError, match="width"):
        store2 = FeatureStore(tmp_path / "g.f32")
        store2.append(np.zeros((2, 3)))
        store2.append(np.zeros((2, 4)))
    with pytest.raises(ValueError, match="not 22 rows"):
        FeatureRows(tmp_path / "f.f32", 22, 5)  # a file that does not hold what it is said to
    labels = np.where(every[:, 0] > 0, 2.5, 0.5)
    head, losses = train_head(stored, labels, epochs=30, lr=1e-2)
    assert losses[-1] < losses[0]
    in_memory, _ = train_head(every, labels, epochs=30, lr=1e-2)  # the same head as from an array
    assert torch.equal(head.linear.weight, in_memory.linear.weight)


def test_reading_feature_rows_leaves_no_file_pages_in_the_process(tmp_path):
    """A memory map kept every page a random minibatch touched resident, so the evaluation's resident
    size grew with the minutes of data; positional reads leave the pages to the kernel's cache."""
    import re

    from asmp_envs.vision.features import FeatureStore

    store = FeatureStore(tmp_path / "big.f32")
    for _ in range(16):
        store.append(np.ones((16384, 64), np.float32))  # 64 MB
    stored = store.array()

    def rss_file_kb() -> int:
        status = Path("/proc/self/status").read_text()
        return int(re.search(r"RssFile:\s+(\d+)", status).group(1))

    def grown_kb(rows) -> int:
        before = rss_file_kb()
        rng = np.random.default_rng(0)
        for _ in range(200):  # 200 minibatches of 64 random rows
            assert np.asarray(rows[rng.integers(0, len(rows), 64)]).sum() == 64 * 64
        return rss_file_kb() - before

    mapped = np.memmap(store.path, dtype=np.float32, mode="r", shape=stored.shape)
    assert grown_kb(mapped) > 16 * 1024  # the memory map's way: most of the file's pages resident
    assert grown_kb(stored) < 4 * 1024


def test_a_camera_close_to_the_ground_sees_it_in_a_full_size_world():
    """MuJoCo clips at vis.map.znear × the model's extent: 0.33 m in the default 32 m world, which
    rendered the ground under and just ahead of the robot camera (about 0.3 m up) as sky."""
    import mujoco

    from asmp_envs.tasks.config import TaskConfig
    from asmp_envs.tasks.locomotion import Go1TerrainTask

    task = Go1TerrainTask(1, TaskConfig())  # 16 × 16 tiles of 2 m
    model, data = task.model, mujoco.MjData(task.model)
    data.qpos[2] = -5.0  # the robot out of the way, below the ground
    mujoco.mj_forward(model, data)
    cam = mujoco.MjvCamera()
    cam.lookat[:], cam.distance, cam.elevation = (3.0, 3.0, 0.0), 0.25, -90.0  # 0.25 m above the ground
    with mujoco.Renderer(model, 48, 64) as r:
        r.enable_segmentation_rendering()
        r.update_scene(data, camera=cam)
        ids = r.render()[..., 0]
    assert np.isin(ids, task.scene.tile_geom_ids).all()  # every pixel a tile, none sky
