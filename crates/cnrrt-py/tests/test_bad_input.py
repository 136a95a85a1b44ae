"""The bad-input list of docs/reliability.md, through Python: every bad map file, array,
problem, parameter and model is the specific exception class whose message names what was
wrong (the Rust error's message); an unreachable goal is a result with `success` False; and
no Rust panic ever crosses the boundary (`expect_error` fails on a pyo3 PanicException)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import cnrrt
from _support import ROOT, SHIPPED_MODEL, band_mask, expect_error, split_map

MAP_FILES = [
    # (name, bytes or None for "built from the fixture", needles) - the binary's list
    # (crates/cnrrt-cli/tests/bad_input.rs), the same messages.
    ("empty.png", b"", ["empty.png", "empty"]),
    ("truncated.png", "truncated", ["truncated.png", "cannot decode"]),
    ("corrupt.png", "corrupt", ["corrupt.png", "cannot decode"]),
    ("header.pgm", b"P7\n3 2\n255\n\0\0\0\0\0\0", ["header.pgm", "cannot decode"]),
    ("short.pgm", b"P5\n3 2\n255\n\0\0\0", ["short.pgm", "cannot decode"]),
    ("rows.map", b"type octile\nheight 3\nwidth 2\nmap\n..\n..\n", ["rows.map", "height 3", "2 rows"]),
    ("width.map", b"type octile\nheight 2\nwidth 3\nmap\n..\n..\n", ["width.map", "line 5", "width 3"]),
    ("char.map", b"type octile\nheight 1\nwidth 2\nmap\n.x\n", ["char.map", "'x'", "expected one of"]),
    ("missing.yaml", b"image: a.pgm\nresolution: 0.05\n", ["missing.yaml", "missing field `origin`"]),
    (
        "typed.yaml",
        b"image: a.pgm\nresolution: fast\norigin: [0,0,0]\noccupied_thresh: 0.6\nfree_thresh: 0.2\nnegate: 0\n",
        ["typed.yaml", "resolution", "expected f64"],
    ),
    (
        "noimage.yaml",
        b"image: nowhere.pgm\nresolution: 0.05\norigin: [0,0,0]\noccupied_thresh: 0.6\nfree_thresh: 0.2\nnegate: 0\n",
        ["noimage.yaml", "nowhere.pgm", "cannot read"],
    ),
    ("huge.pgm", b"P5\n100000 100000\n255\n\0", ["huge.pgm", "exceeds the limit of 67108864 cells"]),
    ("huge.map", b"type octile\nheight 100000\nwidth 100000\nmap\n", ["huge.map", "exceeds the limit"]),
    ("notes.txt", b"hello", ["notes.txt", "unknown map format"]),
]


def _bytes(kind):
    if isinstance(kind, bytes):
        return kind
    png = (ROOT / "fixtures" / "maps" / "sparse" / "map1.png").read_bytes()
    if kind == "truncated":
        return png[: len(png) // 2]
    corrupt = bytearray(png)
    for i in range(60, 120):
        corrupt[i] ^= 0x55
    return bytes(corrupt)


# ---------------------------------------------------------------------------------------------
# Map files and arrays


@pytest.mark.parametrize("name,content,needles", MAP_FILES, ids=[f[0] for f in MAP_FILES])
def test_every_bad_map_file_is_a_map_error_naming_the_file(tmp_path, root, name, content, needles):
    file = tmp_path / name
    file.write_bytes(_bytes(content))
    expect_error(cnrrt.MapError, lambda: cnrrt.load_map(str(file)), *needles)
    expect_error(cnrrt.MapError, lambda: cnrrt.Map(file), *needles)
    expect_error(cnrrt.MapError, lambda: cnrrt.plan(str(file), (0, 0), (1, 0), "lta-star"), *needles)
    expect_error(cnrrt.MapError, lambda: cnrrt.lta_star(file, (0, 0), (1, 0)), *needles)
    expect_error(cnrrt.MapError, lambda: cnrrt.encode(file, (0, 0), (1, 0)), *needles)


def test_a_missing_file_and_a_directory_are_map_errors(tmp_path):
    expect_error(cnrrt.MapError, lambda: cnrrt.load_map(tmp_path / "absent.png"), "absent.png", "no such file")
    expect_error(cnrrt.MapError, lambda: cnrrt.Map(str(tmp_path / "absent.map")), "absent.map", "no such file")
    folder = tmp_path / "maps"
    folder.mkdir()
    expect_error(cnrrt.MapError, lambda: cnrrt.load_map(folder), "maps", "is a directory")
    # A mask file that cannot be read is a MapError too.
    m = cnrrt.Map(split_map(), 1.0)
    expect_error(
        cnrrt.MapError, lambda: m.plan((3, 10), (16, 10), "neural-rrt-star", mask=str(tmp_path / "nomask.png")), "nomask.png"
    )


def test_bad_arrays_are_map_errors_or_type_errors():
    # Not 2-D: MapError naming the dimensions.
    expect_error(cnrrt.MapError, lambda: cnrrt.Map(np.zeros((4, 5, 3), dtype=bool)), "3 dimensions", "expected 2")
    expect_error(cnrrt.MapError, lambda: cnrrt.Map(np.zeros(7, dtype=np.uint8)), "1 dimensions", "expected 2")
    expect_error(cnrrt.MapError, lambda: cnrrt.Map(np.zeros((), dtype=bool)), "0 dimensions")
    # Empty: MapError.
    expect_error(cnrrt.MapError, lambda: cnrrt.Map(np.zeros((0, 5), dtype=bool)), "empty", "expected at least 1x1")
    expect_error(cnrrt.MapError, lambda: cnrrt.Map(np.zeros((3, 0), dtype=np.uint8)), "empty")
    # Over MAX_CELLS (2^26): refused from the shape alone (a zero-stride view: no memory).
    huge = np.broadcast_to(np.zeros(1, dtype=bool), (8193, 8192))
    expect_error(cnrrt.MapError, lambda: cnrrt.Map(huge), "exceeds the limit of 67108864 cells")
    # Wrong dtypes and wrong types: TypeError naming what was expected.
    expect_error(TypeError, lambda: cnrrt.Map(np.zeros((4, 4), dtype=np.float64)), "dtype", "bool or an integer")
    expect_error(TypeError, lambda: cnrrt.Map(np.zeros((4, 4), dtype=np.float32)), "dtype")
    expect_error(TypeError, lambda: cnrrt.Map(np.zeros((4, 4), dtype=object)), "dtype")
    expect_error(TypeError, lambda: cnrrt.Map([[0, 1], [0, 0]]), "file path", "numpy array", "list")
    expect_error(TypeError, lambda: cnrrt.Map(42), "file path")
    expect_error(TypeError, lambda: cnrrt.plan(np.zeros((4, 4), np.float64), (0, 0), (1, 0), "lta-star"), "dtype")
    # A prepared Map where the one-call functions want a map to prepare: TypeError saying what to do.
    m = cnrrt.Map(split_map(), 1.0)
    expect_error(TypeError, lambda: cnrrt.plan(m, (3, 10), (16, 10), "lta-star"), "map.plan")
    expect_error(TypeError, lambda: cnrrt.lta_star(m, (3, 10), (16, 10)), "map.lta_star")
    expect_error(TypeError, lambda: cnrrt.encode(m, (3, 10), (16, 10)), "map.encode")


def test_one_by_one_maps_work_and_every_margin_on_them():
    dot = cnrrt.Map(np.zeros((1, 1), dtype=bool), 1.0)
    assert dot.corners.shape == (0, 2)
    assert dot.plan((0, 0), (0, 0), "lta-star").length == 0.0


# ---------------------------------------------------------------------------------------------
# Problems


@pytest.fixture(scope="module")
def split() -> cnrrt.Map:
    return cnrrt.Map(split_map(), 1.0)


@pytest.mark.parametrize("planner", ["lta-star", "rrt-star", "convex-neural-rrt-star"])
def test_bad_starts_and_goals_are_plan_errors(split, planner):
    plan = lambda s, g: split.plan(s, g, planner, mask=band_mask())  # noqa: E731
    expect_error(cnrrt.PlanError, lambda: plan((-1, 10), (36, 10)), "start", "outside the map", "expected")
    expect_error(cnrrt.PlanError, lambda: plan((3, 10), (40, 10)), "goal", "outside the map")
    expect_error(cnrrt.PlanError, lambda: plan((3, 10), (36, -0.6)), "goal", "outside the map")
    for bad in (math.nan, math.inf, -math.inf):
        expect_error(cnrrt.PlanError, lambda: plan((bad, 10), (36, 10)), "start", "not finite", "expected finite")
        expect_error(cnrrt.PlanError, lambda: plan((3, 10), (36, bad)), "goal", "not finite")
    expect_error(cnrrt.PlanError, lambda: plan((6, 3), (36, 10)), "start", "occupied")
    expect_error(cnrrt.PlanError, lambda: plan((4, 3), (36, 10)), "start", "safety margin", "1 cells")
    expect_error(cnrrt.PlanError, lambda: plan((3, 10), (20, 10)), "goal", "occupied")
    # The same through the other entry points.
    expect_error(cnrrt.PlanError, lambda: split.lta_star((math.nan, 1), (3, 10)), "start", "not finite")
    expect_error(cnrrt.PlanError, lambda: split.encode((3, 10), (6, 3)), "goal", "occupied")
    expect_error(cnrrt.PlanError, lambda: cnrrt.plan(split_map(), (4, 3), (36, 10), planner, 1.0, mask=band_mask()), "safety margin")


def test_malformed_points_are_type_errors(split):
    for bad in ("3,10", (3,), (1, 2, 3), None, ("a", "b"), 5):
        expect_error(TypeError, lambda: split.plan(bad, (16, 10), "lta-star"), "start", "pair")
        expect_error(TypeError, lambda: split.plan((3, 10), bad, "lta-star"), "goal", "pair")
    # Any sequence of two numbers is a point: a list, a NumPy array, NumPy scalars.
    a = split.plan([3, 10], np.array([16.0, 10.0]), "lta-star")
    b = split.plan((np.int64(3), np.float32(10)), (16, 10), "lta-star")
    np.testing.assert_array_equal(a.path, b.path)


def test_start_equal_to_goal_and_an_unreachable_goal_for_every_planner(split, shipped_model):
    for planner in cnrrt.PLANNERS:
        for profile in cnrrt.PROFILES:
            for guidance in ({"mask": band_mask()}, {"model": shipped_model}):
                same = split.plan((3, 10), (3, 10), planner, 1, profile=profile, iterations=300, **guidance)
                assert same.success and same.length == 0.0, planner
                cut = split.plan((3, 10), (36, 10), planner, 1, profile=profile, iterations=300, **guidance)
                assert not cut.success, f"{planner}/{profile}: a path through the wall"
                assert cut.path.shape == (0, 2) and math.isinf(cut.length) and math.isinf(cut.smoothness)
                if planner == "lta-star":
                    continue
                # The practical profile answers from the free-cell search at once; the paper
                # profile spends its budget, as the paper's planner would.
                expected = 0 if profile == "practical" else 300
                assert cut.iterations == expected, f"{planner}/{profile}: {cut.iterations} iterations"
                assert (cut.stop_reason == "search-complete") == (profile == "practical"), cut.stop_reason
    labels = split.lta_star((3, 10), (36, 10))
    assert not labels.success and not labels.waypoint_mask.any()


# ---------------------------------------------------------------------------------------------
# Margins, settings, names, masks


def test_bad_margins(split):
    for bad in (-1.0, math.nan, math.inf, -math.inf):
        expect_error(cnrrt.PlanError, lambda: cnrrt.Map(split_map(), bad), "safety margin", "expected a finite")
        expect_error(cnrrt.PlanError, lambda: cnrrt.plan(split_map(), (3, 10), (16, 10), "lta-star", bad), "safety margin")
        expect_error(cnrrt.PlanError, lambda: cnrrt.lta_star(split_map(), (3, 10), (16, 10), bad), "safety margin")
    # Larger than the map: every cell is in the margin, so the start is.
    huge = cnrrt.Map(split_map(), 1e9)
    assert huge.planning.all() and huge.corners.shape == (0, 2)
    expect_error(cnrrt.PlanError, lambda: huge.plan((3, 10), (16, 10), "lta-star"), "start", "safety margin")
    expect_error(TypeError, lambda: cnrrt.Map(split_map(), "2"))


@pytest.mark.parametrize("planner", ["rrt-star", "informed-rrt-star", "neural-rrt-star", "neural-informed-rrt-star", "convex-neural-rrt-star", "lta-star"])
def test_bad_settings_are_plan_errors_for_every_planner(split, planner):
    plan = lambda **kw: split.plan((3, 10), (16, 10), planner, mask=band_mask(), **kw)  # noqa: E731
    for profile in cnrrt.PROFILES:
        for name in ("step", "radius"):
            for bad in (0.0, -5.0, math.nan, math.inf):
                expect_error(cnrrt.PlanError, lambda: plan(profile=profile, **{name: bad}), name, "expected a finite number > 0")
        expect_error(cnrrt.PlanError, lambda: plan(profile=profile, iterations=0), "max_iterations", "expected at least 1")
        expect_error(cnrrt.PlanError, lambda: plan(profile=profile, iterations=-3), "iterations", "-3")
        for name in ("alpha_explore", "alpha_pred", "neural_alpha"):
            for bad in (-0.1, 1.5, math.nan):
                expect_error(cnrrt.PlanError, lambda: plan(profile=profile, **{name: bad}), name, "[0, 1]")
        expect_error(cnrrt.PlanError, lambda: plan(profile=profile, rescue_after=-1), "rescue_after")
    expect_error(cnrrt.PlanError, lambda: plan(rescue_region="sideways"), "rescue region", "uniform or path-region")
    expect_error(cnrrt.PlanError, lambda: plan(frame="sideways"), "frame policy", "squash")
    expect_error(cnrrt.PlanError, lambda: plan(frame="native:100"), "frame policy", "n >= 224")
    expect_error(cnrrt.PlanError, lambda: plan(frame="auto:100"), "frame policy", "s and n >= 224")
    expect_error(cnrrt.PlanError, lambda: plan(frame="detail:512:x:2"), "frame policy", "a whole number of map cells")
    expect_error(cnrrt.PlanError, lambda: plan(profile="fast"), "unknown profile", "paper or practical")
    expect_error(TypeError, lambda: plan(iterations=10.5))


def test_unknown_planner_names(split):
    for bad in ("rrt", "RRT-star", "", "lta_star"):
        expect_error(cnrrt.PlanError, lambda: split.plan((3, 10), (16, 10), bad), "unknown planner", "rrt-star", "lta-star")
        expect_error(cnrrt.PlanError, lambda: cnrrt.plan(split_map(), (3, 10), (16, 10), bad, 1.0), "unknown planner")


def test_masks_of_the_wrong_size_shape_or_type(split, tmp_path):
    for planner in ("neural-rrt-star", "neural-informed-rrt-star", "convex-neural-rrt-star"):
        plan = lambda mask: split.plan((3, 10), (16, 10), planner, mask=mask)  # noqa: E731
        expect_error(cnrrt.PlanError, lambda: plan(np.ones((4, 4), dtype=bool)), "mask is 4x4", "40x20", "expected the same size")
        expect_error(cnrrt.PlanError, lambda: plan(np.ones((40, 20), dtype=bool)), "mask is 20x40", "40x20")
        expect_error(cnrrt.MapError, lambda: plan(np.ones((20, 40, 1), dtype=bool)), "mask", "3 dimensions")
        expect_error(cnrrt.MapError, lambda: plan(np.ones((0, 40), dtype=bool)), "empty")
        expect_error(TypeError, lambda: plan(np.ones((20, 40), dtype=np.float64)), "mask", "dtype")
        expect_error(TypeError, lambda: plan([[1]]), "mask")
    # The planners without a region take no mask into account at all (not an error).
    assert split.plan((3, 10), (16, 10), "rrt-star", mask=np.ones((20, 40), dtype=bool)).success


# ---------------------------------------------------------------------------------------------
# Models


def _bad_models(tmp_path: Path):
    shipped = SHIPPED_MODEL.read_bytes()
    tests = ROOT / "crates" / "cnrrt-predict" / "tests" / "models"

    def write(name, content):
        p = tmp_path / name
        p.write_bytes(content)
        return p

    cases = [
        (write("empty.onnx", b""), ["empty.onnx"]),
        (write("text.onnx", b"this is not a model\n"), ["text.onnx", "not a loadable onnx model"]),
        (write("truncated.onnx", shipped[: len(shipped) // 3]), ["truncated.onnx", "not a loadable onnx model"]),
    ]
    corrupt = bytearray(shipped)  # every 7th byte inverted from byte 100, as the binary's test does
    for i in range(100, min(len(corrupt), 100 + 7 * 4000), 7):
        corrupt[i] ^= 0xFF
    cases.append((write("corrupt.onnx", bytes(corrupt)), ["corrupt.onnx"]))
    for name, needle in (
        ("one_input_channel.onnx", "input channels"),
        ("wrong_input_size.onnx", "expected one float32 input of shape 1x3x224x224"),
        ("three_output_channels.onnx", "output channels"),
        ("half_size_output.onnx", "expected one float32 output of shape 1x2x224x224"),
    ):
        if (tests / name).is_file():
            cases.append((tests / name, [name, needle]))
    return cases


def test_every_bad_model_is_a_model_error_naming_the_file(tmp_path, split, root):
    absent = tmp_path / "absent.onnx"
    expect_error(cnrrt.ModelError, lambda: cnrrt.Model(str(absent)), "absent.onnx", "no guidance model found")
    expect_error(cnrrt.ModelError, lambda: cnrrt.find_model(absent), "absent.onnx")
    expect_error(cnrrt.ModelError, lambda: cnrrt.Model(tmp_path), str(tmp_path))
    expect_error(
        cnrrt.ModelError, lambda: split.plan((3, 10), (16, 10), "convex-neural-rrt-star", model=absent), "absent.onnx"
    )
    for file, needles in _bad_models(tmp_path):
        expect_error(cnrrt.ModelError, lambda: cnrrt.Model(file), *needles)
        for planner in ("neural-rrt-star", "convex-neural-rrt-star"):
            expect_error(cnrrt.ModelError, lambda: split.plan((3, 10), (16, 10), planner, model=str(file)), *needles)
    # A model error is a PlanError and a CnrrtError (and a ValueError) too.
    e = expect_error(cnrrt.ModelError, lambda: cnrrt.Model(str(absent)))
    assert isinstance(e, cnrrt.PlanError) and isinstance(e, cnrrt.CnrrtError) and isinstance(e, ValueError)
    expect_error(TypeError, lambda: split.plan((3, 10), (16, 10), "neural-rrt-star", model=3.5), "model")
    expect_error(cnrrt.PlanError, lambda: cnrrt.Model(SHIPPED_MODEL, frame="wide"), "frame policy")


def test_a_missing_model_from_the_environment_is_a_model_error(monkeypatch, tmp_path, split):
    monkeypatch.setenv("CNRRT_MODEL", str(tmp_path / "nowhere.onnx"))
    expect_error(cnrrt.ModelError, lambda: cnrrt.find_model(), "nowhere.onnx", "cnrrt_model")
    expect_error(cnrrt.ModelError, lambda: split.plan((3, 10), (16, 10), "neural-informed-rrt-star"), "nowhere.onnx")
    # Planners that need no model, and a learned planner given a mask, do not look for one.
    assert split.plan((3, 10), (16, 10), "lta-star").success
    assert split.plan((3, 10), (16, 10), "neural-rrt-star", mask=band_mask()).success


def test_errors_carry_one_line_messages_naming_what_was_expected(split):
    e = expect_error(cnrrt.PlanError, lambda: split.plan((3, 10), (16, 10), "rrt-star", step=0.0))
    assert "\n" not in str(e) and "expected" in str(e)
    assert not isinstance(e, cnrrt.MapError)
