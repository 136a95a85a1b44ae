"""The two routes to a training sample give identical samples (issue 18): the `.npy` files
`cnrrt dataset` writes (what training/ reads, docs/dataset.md) and the package's
`cnrrt.encode` and `cnrrt.lta_star` on the same planning grid and query.

`maps.npy` holds the *planning* grid (already inflated by the dataset's margin), so the
package is given that grid with margin 0: inflating by less than one cell changes nothing
(docs/conventions.md "Inflation"). The files are read with the training package's own reader
(`training/cnrrt_train/data.py`), which also asserts its NumPy encoding equals the Rust one in
`encoding_check.npy`; it imports torch at the top but uses it only to batch tensors, so a
stand-in module is put in its place when torch is not installed.
"""

from __future__ import annotations

import importlib
import json
import sys
import types
from pathlib import Path

import numpy as np
import pytest

import cnrrt
from _support import ROOT, has_torch, run_cli

MAPS, PAIRS, FIRST_SEED = 4, 3, 80_400  # the seeds 80 000-99 999 are the tests' (docs/dataset.md)


@pytest.fixture(scope="module")
def dataset(cli, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("dataset")
    run_cli(
        cli,
        ["dataset", "--out", str(out), "--maps", str(MAPS), "--pairs", str(PAIRS),
         "--first-seed", str(FIRST_SEED), "--families", "maze"],
    )  # fmt: skip
    return out


@pytest.fixture(scope="module")
def reader(dataset):
    """The training package's reader of the dataset."""
    training = ROOT / "training"
    if not (training / "cnrrt_train" / "data.py").is_file():
        pytest.skip("training/cnrrt_train/data.py not found")
    saved = {k: sys.modules.get(k) for k in ("torch", "cnrrt_train", "cnrrt_train.data")}
    sys.path.insert(0, str(training))
    try:
        if not has_torch():
            sys.modules["torch"] = types.ModuleType("torch")  # data.py uses torch only in batch()
        for k in ("cnrrt_train.data", "cnrrt_train"):
            sys.modules.pop(k, None)
        data = importlib.import_module("cnrrt_train.data")
        yield data.Dataset(dataset), data.Dataset(dataset, channels=4), data.Dataset(dataset, channels=5)
    finally:
        sys.path.remove(str(training))
        for k, v in saved.items():
            if v is None:
                sys.modules.pop(k, None)
            else:
                sys.modules[k] = v


def test_the_dataset_has_what_docs_dataset_md_says(dataset):
    index = json.loads((dataset / "index.json").read_text())
    assert index["format"] == "cnrrt-dataset 1"
    assert index["maps"] == MAPS and 0 < index["samples"] <= MAPS * PAIRS
    maps = np.load(dataset / "maps.npy")
    samples = np.load(dataset / "samples.npy")
    assert maps.dtype == np.uint8 and maps.shape == (MAPS, index["height"], index["width"])
    assert samples.dtype == np.int32 and samples.shape == (index["samples"], 5)


def test_encode_and_lta_star_reproduce_every_sample(dataset, reader):
    reader, walk_reader, octile_reader = reader
    maps = np.load(dataset / "maps.npy")
    samples = np.load(dataset / "samples.npy")
    waypoints_packed = np.load(dataset / "waypoints.npy")
    paths_packed = np.load(dataset / "paths.npy")
    check = np.load(dataset / "encoding_check.npy")
    walks = np.load(dataset / "walks.npy")
    octile_walks = np.load(dataset / "octile_walks.npy")
    index = json.loads((dataset / "index.json").read_text())
    h, w = maps.shape[1:]
    assert len(reader.samples) == len(samples) > 0
    prepared = {}
    for i, (map_index, sx, sy, gx, gy) in enumerate(samples.tolist()):
        start, goal = (float(sx), float(sy)), (float(gx), float(gy))
        planning = maps[map_index].astype(bool)
        # The input: the package, the training reader and (for samples 0 and 1) Rust's own.
        x = cnrrt.encode(planning, start, goal, margin=0.0)
        assert x.shape == (3, h, w) and x.dtype == np.float32
        np.testing.assert_array_equal(x, reader.encode(i), err_msg=f"sample {i}: encoding")
        if i < len(check):
            np.testing.assert_array_equal(x, check[i], err_msg=f"sample {i}: encoding_check.npy")
        # The labels, as the reader unpacks them and as the files store them.
        labels = cnrrt.lta_star(planning, start, goal, margin=0.0)
        assert labels.success, f"sample {i}: the dataset's pairs are reachable"
        np.testing.assert_array_equal(labels.waypoint_mask, reader.targets[i, 0], err_msg=f"sample {i}: waypoints")
        np.testing.assert_array_equal(labels.path_mask, reader.targets[i, 1], err_msg=f"sample {i}: paths")
        np.testing.assert_array_equal(np.packbits(labels.waypoint_mask, axis=-1), waypoints_packed[i])
        np.testing.assert_array_equal(np.packbits(labels.path_mask, axis=-1), paths_packed[i])
        np.testing.assert_array_equal(labels.waypoints.astype(np.int64), reader.waypoints[i].astype(np.int64))
        assert np.all(labels.waypoints == np.floor(labels.waypoints)), "waypoints are corner centres"
        # A prepared Map of the same grid answers the same (the route a training loop would use).
        if map_index not in prepared:
            prepared[map_index] = cnrrt.Map(planning, 0.0)
        m = prepared[map_index]
        np.testing.assert_array_equal(m.planning, planning)
        np.testing.assert_array_equal(m.encode(start, goal), x)
        # The walk encoding: the same three channels, then walks.npy's bytes / 255.
        xw = m.encode(start, goal, walk=True)
        assert xw.shape == (4, h, w) and xw.dtype == np.float32
        np.testing.assert_array_equal(xw[:3], x)
        np.testing.assert_array_equal(xw[3], walks[i].astype(np.float32) / np.float32(255), err_msg=f"sample {i}: walk")
        np.testing.assert_array_equal(xw, walk_reader.encode(i), err_msg=f"sample {i}: the reader's walk encoding")
        # The octile walk encoding: those four, then octile_walks.npy's bytes / 255.
        xo = m.encode(start, goal, octile=True)
        assert xo.shape == (5, h, w) and xo.dtype == np.float32
        np.testing.assert_array_equal(xo[:4], xw)
        np.testing.assert_array_equal(xo[4], octile_walks[i].astype(np.float32) / np.float32(255), err_msg=f"sample {i}: octile walk")
        np.testing.assert_array_equal(xo, octile_reader.encode(i), err_msg=f"sample {i}: the reader's octile walk encoding")
        np.testing.assert_array_equal(cnrrt.encode(planning, start, goal, margin=0.0, octile=True), xo)
        again = m.lta_star(start, goal)
        assert again.length == pytest.approx(labels.length, rel=1e-12)
    assert index["margin"] == 2.0
