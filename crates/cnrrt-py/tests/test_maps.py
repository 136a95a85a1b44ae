"""Maps from every file format and from arrays; the raw grid, the planning grid and the convex
corners as arrays, each checked against an independent NumPy implementation of the rule in
docs/conventions.md (and, where the binary is built, against `cnrrt corners --json`)."""

from __future__ import annotations

import glob
from pathlib import Path

import numpy as np
import pytest

import _independent as ref
import cnrrt
from _support import cli_json

FIXTURE_PNGS = ["fixtures/maps/sparse/map1.png", "fixtures/maps/medium/map3.png", "fixtures/maps/hard/map1.png"]
MOVINGAI = "fixtures/movingai/Berlin_0_256.map"


def check_arrays(m: cnrrt.Map, raw: np.ndarray, margin: float):
    """Shapes, dtypes, raw as given, planning = the brute-force inflation (so planning ⊇ raw),
    corners = the brute-force 3x3 rule, each a free cell of the planning grid."""
    h, w = raw.shape
    assert (m.height, m.width, m.margin) == (h, w, margin)
    assert m.prepare_time >= 0.0
    got_raw, planning, corners = m.raw, m.planning, m.corners
    assert got_raw.shape == (h, w) and got_raw.dtype == np.bool_
    assert planning.shape == (h, w) and planning.dtype == np.bool_
    assert corners.ndim == 2 and corners.shape[1] == 2 and corners.dtype == np.int64
    np.testing.assert_array_equal(got_raw, raw)
    assert np.all(planning[raw]), "the planning grid must contain every raw obstacle"
    np.testing.assert_array_equal(planning, ref.inflate(raw, margin))
    if len(corners):
        xs, ys = corners[:, 0], corners[:, 1]
        assert np.all((0 <= xs) & (xs < w) & (0 <= ys) & (ys < h))
        assert not np.any(planning[ys, xs]), "a corner on an occupied cell"
    np.testing.assert_array_equal(corners, ref.convex_corners(planning))
    # Row-major: sorted by row, then column.
    order = np.lexsort((corners[:, 0], corners[:, 1]))
    np.testing.assert_array_equal(order, np.arange(len(corners)))
    # A new array each time: writing to one leaves the map as it was.
    planning[...] = True
    got_raw[...] = True
    np.testing.assert_array_equal(m.planning, ref.inflate(raw, margin))
    np.testing.assert_array_equal(m.raw, raw)


@pytest.mark.parametrize("path", FIXTURE_PNGS)
def test_png_maps_equal_an_independent_decoder(path):
    raw = cnrrt.load_map(path)
    assert raw.dtype == np.bool_ and raw.shape == (224, 224)
    np.testing.assert_array_equal(raw, ref.occupancy_of_grey(ref.decode_png_grey8(Path(path))))
    check_arrays(cnrrt.Map(path, 2.0), raw, 2.0)


def test_every_fixture_png_loads_as_its_pixels(root):
    files = sorted(glob.glob("fixtures/maps/*/*.png")) + sorted(glob.glob("fixtures/families/*/*.png"))[::20]
    assert len(files) >= 18
    for f in files:
        np.testing.assert_array_equal(
            cnrrt.load_map(f), ref.occupancy_of_grey(ref.decode_png_grey8(Path(f))), err_msg=f
        )


def test_moving_ai_map_equals_its_text(root):
    raw = cnrrt.load_map(MOVINGAI)
    expected = ref.parse_movingai(Path(MOVINGAI).read_text())
    np.testing.assert_array_equal(raw, expected)
    check_arrays(cnrrt.Map(MOVINGAI, 1.5), expected, 1.5)


def test_pgm_ros_yaml_and_written_moving_ai_maps(tmp_path, root):
    raw = cnrrt.load_map(FIXTURE_PNGS[2])
    grey = ref.grey_of_occupancy(raw)
    # A mid-grey pixel (205, map_server's "unknown"): free in an image (>= 128), occupied in
    # map_server's trinary mode (occupancy 0.196.. is not below free_thresh 0.196).
    grey[5, 7] = 205
    pgm = ref.write_pgm(tmp_path / "map.pgm", grey)
    yaml = ref.write_ros_yaml(tmp_path / "map.yaml", "map.pgm")
    mai = ref.write_movingai(tmp_path / "map.map", raw)
    from_pgm = cnrrt.load_map(str(pgm))
    np.testing.assert_array_equal(from_pgm, ref.occupancy_of_grey(grey))
    assert not from_pgm[5, 7]
    from_yaml = cnrrt.load_map(yaml)  # a pathlib.Path works too
    np.testing.assert_array_equal(from_yaml, ref.ros_trinary_occupancy(grey))
    assert from_yaml[5, 7]
    np.testing.assert_array_equal(cnrrt.load_map(mai), raw)
    for file, expected in ((pgm, from_pgm), (yaml, from_yaml), (mai, raw)):
        check_arrays(cnrrt.Map(file, 2.0), expected, 2.0)


@pytest.mark.parametrize("dtype", [np.bool_, np.uint8, np.int8, np.uint16, np.int16, np.int32, np.int64, np.uint64])
def test_arrays_of_bool_and_integer_dtypes(dtype):
    raw = ref.occupancy_of_grey(ref.decode_png_grey8(Path(FIXTURE_PNGS[1])))
    values = raw.astype(dtype)
    if dtype is not np.bool_:
        values = values * 7  # any non-zero value is occupied
    check_arrays(cnrrt.Map(values, 2.0), raw, 2.0)


def test_uint8_images_as_arrays_mean_nonzero_is_occupied():
    grey = ref.grey_of_occupancy(cnrrt.load_map(FIXTURE_PNGS[0]))
    # A grey image (255 = free) as an array is *not* a map: non-zero means occupied.
    m = cnrrt.Map(grey == 0, 0.0)
    np.testing.assert_array_equal(m.raw, grey == 0)
    assert np.all(cnrrt.Map(grey, 0.0).raw == (grey != 0))


def test_non_contiguous_arrays_read_in_row_column_order():
    raw = cnrrt.load_map(FIXTURE_PNGS[2])
    for view in (raw.T, raw[::2, ::3], np.asfortranarray(raw), raw[::-1]):
        m = cnrrt.Map(view, 1.0)
        np.testing.assert_array_equal(m.raw, np.ascontiguousarray(view))
        check_arrays(m, np.ascontiguousarray(view), 1.0)


@pytest.mark.parametrize("margin", [0.0, 0.5, 1.0, 1.5, 2.0, 3.5])
def test_inflation_and_corners_for_several_margins(margin):
    raw = cnrrt.load_map(FIXTURE_PNGS[1])
    check_arrays(cnrrt.Map(raw, margin), raw, margin)


def test_small_synthetic_maps():
    block = np.zeros((10, 10), dtype=bool)
    block[4:6, 4:6] = True
    m = cnrrt.Map(block, 0.0)
    np.testing.assert_array_equal(m.corners, [[3, 3], [6, 3], [3, 6], [6, 6]])
    check_arrays(m, block, 0.0)
    # An empty map has no corners: its border cells see the outside on three sides.
    assert cnrrt.Map(np.zeros((7, 5), dtype=bool), 2.0).corners.shape == (0, 2)
    for shape in ((1, 1), (1, 9), (9, 1)):
        check_arrays(cnrrt.Map(np.zeros(shape, dtype=bool), 0.0), np.zeros(shape, dtype=bool), 0.0)


def test_a_map_from_a_map_is_prepared_again_with_the_new_margin():
    a = cnrrt.Map(FIXTURE_PNGS[0], 1.0)
    b = cnrrt.Map(a, 3.0)
    c = cnrrt.prepare(a)
    np.testing.assert_array_equal(a.raw, b.raw)
    assert (a.margin, b.margin, c.margin) == (1.0, 3.0, cnrrt.DEFAULT_MARGIN)
    np.testing.assert_array_equal(b.planning, ref.inflate(a.raw, 3.0))
    assert isinstance(c, cnrrt.Map)


def test_the_default_margin_is_two_cells():
    raw = cnrrt.load_map(FIXTURE_PNGS[0])
    m = cnrrt.Map(FIXTURE_PNGS[0])
    assert m.margin == 2.0
    np.testing.assert_array_equal(m.planning, ref.inflate(raw, 2.0))


@pytest.mark.parametrize("path,margin", [(FIXTURE_PNGS[2], 2.0), (MOVINGAI, 0.0), (FIXTURE_PNGS[0], 3.5)])
def test_corners_equal_the_command_line(cli, path, margin):
    out = cli_json(cli, ["corners", "--map", path, "--margin", str(margin), "--json"])
    assert out["margin"] == margin
    expected = np.array(out["corners"], dtype=np.float64).reshape(-1, 2)
    np.testing.assert_array_equal(cnrrt.Map(path, margin).corners.astype(np.float64), expected)
