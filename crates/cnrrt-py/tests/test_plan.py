"""Every planner by name under both profiles, each result checked by code that shares
nothing with the planners: the validity rule by dense sampling and by the exact supercover
(`_independent.check_path`), the metrics recomputed in NumPy, determinism, and LTA*'s
optimality over corner paths.

What LTA* guarantees (docs/conventions.md, docs/decisions.md): it is the exact optimum over
*corner paths* (start, convex-corner centres, goal). Another planner's path can be shorter
when it bends elsewhere: the practical profile tightens paths off the corner centres
(measured ratios down to 0.994 of LTA*), and RRT*'s steered nodes are not corners either. So
`LTA* <= other + 1e-9` is asserted only for results whose intermediate points are all convex
corners; every path is checked to be no shorter than the straight line.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import _independent as ref
import cnrrt
from _support import SHIPPED_MODEL, band_mask, scenario, split_map

LEARNED = {"neural-rrt-star", "neural-informed-rrt-star", "convex-neural-rrt-star"}
STOP_REASONS = {"max-iterations", "time-limit", "cost-plateau", "first-solution", "callback", "search-complete"}
QUERY_MAPS = ["sparse/map1.png", "medium/map1.png", "hard/map1.png"]
SEED = 1


def check_result(m: cnrrt.Map, r: cnrrt.PlanResult, start, goal, planner, profile, seed, learned_with_model):
    """Everything a result promises, checked independently."""
    # Read before `path` is: the array is made on its first read, and the dict from the points.
    path_before_any_read = r.to_dict()["path"]
    assert (r.planner, r.profile, r.seed, r.margin) == (planner, profile, seed, m.margin)
    assert r.start == (float(start[0]), float(start[1])) and r.goal == (float(goal[0]), float(goal[1]))
    assert r.path.dtype == np.float64 and r.path.ndim == 2 and r.path.shape[1] == 2
    assert r.path is r.path, "the path array is made once and kept"
    assert path_before_any_read == r.path.tolist()
    assert r.stop_reason in STOP_REASONS, r.stop_reason
    assert r.time >= 0.0 and r.iterations >= 0
    if planner in LEARNED:
        region = r.region
        assert region is not None and region.dtype == np.bool_ and region.shape == (m.height, m.width)
    else:
        assert r.region is None
    if learned_with_model and planner in LEARNED:
        assert r.inference_time is not None and 0.0 <= r.inference_time <= r.time
    else:
        assert r.inference_time is None
    if planner == "lta-star":
        assert r.stop_reason == "search-complete"
    d = r.to_dict()
    assert d["planner"] == planner and d["profile"] == profile and d["seed"] == seed
    assert d["margin"] == m.margin and d["success"] == r.success and d["iterations"] == r.iterations
    assert d["start"] == list(r.start) and d["goal"] == list(r.goal)
    assert d["path"] == r.path.tolist() and d["time_s"] == r.time and d["inference_s"] == r.inference_time
    if not r.success:
        assert r.path.shape == (0, 2)
        assert math.isinf(r.length) and math.isinf(r.smoothness)
        assert d["length"] is None and d["smoothness"] is None
        return
    problem = ref.check_path(m.planning, r.path, start, goal)
    assert problem is None, f"{planner}/{profile}: {problem}"
    assert r.length == pytest.approx(ref.path_length(r.path), rel=1e-12, abs=1e-9)
    assert r.smoothness == pytest.approx(ref.path_smoothness(r.path), rel=1e-9, abs=1e-9)
    assert r.length >= math.dist(start, goal) - 1e-9
    assert d["length"] == r.length and d["smoothness"] == r.smoothness


@pytest.fixture(scope="module")
def prepared(scenarios):
    """Each query map prepared once, with its scenario and LTA*'s answer."""
    out = {}
    for name in QUERY_MAPS:
        s = scenario(scenarios, name)
        m = cnrrt.Map(s["path"], s["margin"])
        out[name] = (m, s, m.plan(s["start"], s["goal"], "lta-star"))
    return out


@pytest.mark.parametrize("profile", ["paper", "practical"])
@pytest.mark.parametrize("planner", ["rrt-star", "informed-rrt-star", "neural-rrt-star", "neural-informed-rrt-star", "convex-neural-rrt-star", "lta-star"])
def test_every_planner_and_profile_on_the_fixtures(prepared, planner, profile):
    assert planner in cnrrt.PLANNERS and profile in cnrrt.PROFILES
    for name, (m, s, lta) in prepared.items():
        start, goal = s["start"], s["goal"]
        # Learned planners: no mask, no model given: the shipped model, found as `cnrrt` finds it.
        r = m.plan(start, goal, planner, SEED, profile=profile)
        check_result(m, r, start, goal, planner, profile, SEED, learned_with_model=True)
        if planner == "lta-star" or profile == "practical":
            # LTA* always; the practical profile solves every fixture (README, docs/results/practical.md).
            assert r.success, f"{planner}/{profile} on {name}"
        again = m.plan(start, goal, planner, SEED, profile=profile)
        np.testing.assert_array_equal(again.path, r.path, err_msg=f"{planner}/{profile} on {name}: same seed")
        assert (again.length, again.iterations, again.success) == (r.length, r.iterations, r.success)
        if r.success and ref.is_corner_path(r.path, m.corners):
            assert lta.length <= r.length + 1e-9, f"{planner}/{profile} on {name}: a corner path below LTA*"


def test_corner_only_convex_neural_paths_are_never_shorter_than_lta_star(scenarios):
    """The paper profile's Convex-Neural RRT* samples only convex corners (and the goal, by the
    goal bias); with a step beyond the map's diagonal every new node is the sample itself, so
    each path is a corner path and LTA*, the optimum over corner paths, bounds it from below.
    (With the default step of 5 the steered nodes are not corners and no such bound holds.)"""
    for s in scenarios:
        m = cnrrt.Map(s["path"], s["margin"])
        lta = m.plan(s["start"], s["goal"], "lta-star")
        assert lta.success, s["map"]
        for seed in (1, 2):
            for shortcut in (False, True):
                r = m.plan(
                    s["start"], s["goal"], "convex-neural-rrt-star", seed,
                    profile="paper", step=400.0, radius=400.0, shortcut=shortcut,
                )  # fmt: skip
                if not r.success:
                    continue
                assert ref.check_path(m.planning, r.path, s["start"], s["goal"]) is None
                assert ref.is_corner_path(r.path, m.corners), f"{s['map']} seed {seed}: not a corner path"
                assert lta.length <= r.length + 1e-9, f"{s['map']} seed {seed}: {r.length} < LTA* {lta.length}"


def test_the_full_planner_list(prepared):
    m, s, _ = prepared["sparse/map1.png"]
    names = {m.plan(s["start"], s["goal"], p, profile="paper").planner for p in cnrrt.PLANNERS}
    assert names == set(cnrrt.PLANNERS) and len(cnrrt.PLANNERS) == 6


def test_lta_star_bends_only_at_corners_and_is_the_labels_path(prepared):
    for name, (m, s, lta) in prepared.items():
        assert lta.success
        if not lta.grid_fallback:
            assert ref.is_corner_path(lta.path, m.corners), name
        labels = m.lta_star(s["start"], s["goal"])
        np.testing.assert_array_equal(labels.path, lta.path)
        assert labels.length == lta.length and labels.grid_fallback == lta.grid_fallback
        # The seed and the profile do not change LTA*.
        other = m.plan(s["start"], s["goal"], "lta-star", 99, profile="paper")
        np.testing.assert_array_equal(other.path, lta.path)


def _random_maps(n: int, size: int = 24, seed: int = 7):
    rng = np.random.default_rng(seed)
    for i in range(n):
        grid = np.zeros((size, size), dtype=bool)
        for _ in range(rng.integers(2, 6)):
            r, c = rng.integers(0, size - 3, size=2)
            h, w = rng.integers(1, 8, size=2)
            grid[r : r + h, c : c + w] = True
        margin = float(rng.choice([0.0, 1.0]))
        planning = ref.inflate(grid, margin)
        free = np.argwhere(~planning)
        if len(free) < 2:
            continue
        (r0, c0), (r1, c1) = free[rng.choice(len(free), size=2, replace=False)]
        yield i, grid, margin, (float(c0), float(r0)), (float(c1), float(r1))


def test_lta_star_is_the_exact_corner_path_optimum_on_small_maps():
    """Dijkstra over the full corner visibility graph (exact segment checks in Python) and a
    4-connected flood fill decide what LTA* must answer."""
    checked = 0
    for i, grid, margin, start, goal in _random_maps(14):
        m = cnrrt.Map(grid, margin)
        r = m.plan(start, goal, "lta-star")
        solvable = ref.connected(m.planning, ref.cell_of(start), ref.cell_of(goal))
        assert r.success == solvable, f"map {i}: LTA* success {r.success}, flood fill {solvable}"
        if not r.success:
            assert r.path.shape == (0, 2)
            continue
        assert ref.check_path(m.planning, r.path, start, goal) is None, f"map {i}"
        optimum = ref.corner_path_optimum(m.planning, start, goal)
        if r.grid_fallback:
            assert math.isinf(optimum), f"map {i}: a grid fallback although corners join the ends"
        else:
            assert r.length == pytest.approx(optimum, rel=1e-9, abs=1e-9), f"map {i}"
            checked += 1
    assert checked >= 5


def test_start_equal_to_goal_is_a_path_of_length_zero_for_every_planner():
    m = cnrrt.Map(split_map(), 1.0)
    for planner in cnrrt.PLANNERS:
        for profile in cnrrt.PROFILES:
            r = m.plan((3, 10), (3, 10), planner, 1, profile=profile, mask=band_mask(), iterations=300)
            assert r.success and r.length == 0.0, f"{planner}/{profile}"
            assert tuple(r.path[0]) == (3.0, 10.0) and tuple(r.path[-1]) == (3.0, 10.0)


@pytest.mark.parametrize("shape,goal", [((1, 9), (8.0, 0.0)), ((1, 1), (0.0, 0.0)), ((9, 1), (0.0, 8.0))])
def test_one_by_one_and_one_by_n_maps_plan_with_every_planner(shape, goal):
    m = cnrrt.Map(np.zeros(shape, dtype=bool), 0.0)
    mask = np.ones(shape, dtype=bool)
    for planner in cnrrt.PLANNERS:
        r = m.plan((0, 0), goal, planner, profile="paper", mask=mask)
        assert r.success, f"{planner} on {shape}"
        assert ref.check_path(m.planning, r.path, (0, 0), goal) is None
        assert r.length >= math.dist((0, 0), goal) - 1e-12
        if planner == "lta-star":
            assert r.length == math.dist((0, 0), goal)


def test_a_mask_as_an_array_or_a_file_and_the_model_three_ways_give_the_same_plan(prepared, tmp_path, shipped_model):
    m, s, lta = prepared["hard/map1.png"]
    start, goal = s["start"], s["goal"]
    labels = m.lta_star(start, goal)
    mask = labels.waypoint_mask.astype(bool)
    grey = np.where(mask, 255, 0).astype(np.uint8)  # a mask file: light pixels inside
    file = ref.write_pgm(tmp_path / "mask.pgm", grey)
    for planner in sorted(LEARNED):
        a = m.plan(start, goal, planner, 4, mask=mask)
        b = m.plan(start, goal, planner, 4, mask=str(file))
        c = m.plan(start, goal, planner, 4, mask=mask.astype(np.uint8))
        for other in (b, c):
            np.testing.assert_array_equal(a.path, other.path, err_msg=planner)
        assert a.inference_time is None, "a given mask runs no model"
        by_default = m.plan(start, goal, planner, 4)
        by_object = m.plan(start, goal, planner, 4, model=shipped_model)
        by_path = m.plan(start, goal, planner, 4, model=str(SHIPPED_MODEL))
        for other in (by_object, by_path):
            np.testing.assert_array_equal(by_default.path, other.path, err_msg=planner)
            np.testing.assert_array_equal(by_default.region, other.region, err_msg=planner)


def test_the_one_call_plan_equals_the_prepared_map(prepared):
    _, s, _ = prepared["medium/map1.png"]
    m = cnrrt.Map(s["path"], s["margin"])
    for planner in ("rrt-star", "convex-neural-rrt-star", "lta-star"):
        for profile in cnrrt.PROFILES:
            a = cnrrt.plan(s["path"], s["start"], s["goal"], planner, s["margin"], 5, profile=profile)
            b = m.plan(s["start"], s["goal"], planner, 5, profile=profile)
            assert a.length == pytest.approx(b.length, rel=1e-12), f"{planner}/{profile}"
            if planner != "lta-star":  # LTA* may break ties between equally short paths apart
                np.testing.assert_array_equal(a.path, b.path, err_msg=f"{planner}/{profile}")
    arr = cnrrt.plan(cnrrt.load_map(s["path"]), s["start"], s["goal"], "rrt-star", s["margin"], 5)
    np.testing.assert_array_equal(arr.path, m.plan(s["start"], s["goal"], "rrt-star", 5).path)


@pytest.mark.parametrize("planner", ["rrt-star", "convex-neural-rrt-star", "lta-star"])
def test_plan_many_equals_one_plan_per_query(prepared, planner):
    m, s, _ = prepared["hard/map1.png"]
    free = np.argwhere(~m.planning)  # (row, col)
    rng = np.random.default_rng(7)
    queries = [(s["start"], s["goal"])]
    for a, b in free[rng.choice(len(free), size=(5, 2), replace=False)]:
        queries.append(((float(a[1]), float(a[0])), (float(b[1]), float(b[0]))))
    for profile in cnrrt.PROFILES:
        many = m.plan_many(queries, planner, 3, profile=profile)
        assert len(many) == len(queries)
        for (start, goal), r in zip(queries, many):
            one = m.plan(start, goal, planner, 3, profile=profile)
            check_result(m, r, start, goal, planner, profile, 3, learned_with_model=True)
            np.testing.assert_array_equal(r.path, one.path, err_msg=f"{planner}/{profile} {start}->{goal}")
            assert (r.length, r.iterations, r.success) == (one.length, one.iterations, one.success)
    # A generator and an (N, 2, 2) array are iterables of pairs too; no queries, no results.
    gen = m.plan_many(((a, b) for a, b in queries), planner, 3)
    arr = m.plan_many(np.array(queries, dtype=float), planner, 3)
    for a, b in zip(gen, arr):
        np.testing.assert_array_equal(a.path, b.path)
    assert m.plan_many([], planner) == []


def test_plan_many_checks_every_query_first(prepared):
    m, s, _ = prepared["hard/map1.png"]
    blocked = tuple(float(v) for v in np.argwhere(m.planning)[0][::-1])
    with pytest.raises(cnrrt.PlanError, match=r"^query 1: "):
        m.plan_many([(s["start"], s["goal"]), (blocked, s["goal"])], "lta-star")
    with pytest.raises(cnrrt.PlanError, match=r"^query 0: "):
        m.plan_many([((float("nan"), 1.0), s["goal"])], "lta-star")
    with pytest.raises(TypeError, match="query 0 must be a"):
        m.plan_many([(1.0, 2.0, 3.0)], "lta-star")
    with pytest.raises(TypeError, match="iterable"):
        m.plan_many(3, "lta-star")
    with pytest.raises(cnrrt.PlanError):
        m.plan_many([(s["start"], s["goal"])], "no-such-planner")


def test_overrides_take_effect(prepared):
    m, s, _ = prepared["sparse/map1.png"]
    start, goal = s["start"], s["goal"]
    few = m.plan(start, goal, "rrt-star", profile="paper", iterations=40)
    assert few.iterations <= 40
    many = m.plan(start, goal, "rrt-star", profile="paper", iterations=1500, step=8.0, radius=12.0, shortcut=True)
    assert many.iterations <= 1500
    check_result(m, many, start, goal, "rrt-star", "paper", 0, False)
    tuned = m.plan(
        start, goal, "convex-neural-rrt-star", 2, profile="paper",
        alpha_explore=0.1, alpha_pred=0.7, rescue_after=50, rescue_region="path-region", shortcut=True,
    )  # fmt: skip
    check_result(m, tuned, start, goal, "convex-neural-rrt-star", "paper", 2, True)
    for frame in ("squash", "native", "native:448", "auto", "auto:300:448", "detail", "detail:448:10:0"):
        r = m.plan(start, goal, "neural-rrt-star", profile="paper", frame=frame, neural_alpha=0.8)
        check_result(m, r, start, goal, "neural-rrt-star", "paper", 0, True)


def test_the_model_is_found_as_the_command_finds_it(root, monkeypatch, tmp_path):
    monkeypatch.delenv("CNRRT_MODEL", raising=False)
    found = cnrrt.find_model()
    assert (root / found).resolve() == SHIPPED_MODEL.resolve(), found
    assert cnrrt.find_model(str(SHIPPED_MODEL)) == str(SHIPPED_MODEL)
    monkeypatch.setenv("CNRRT_MODEL", str(SHIPPED_MODEL))
    assert cnrrt.find_model() == str(SHIPPED_MODEL)
    monkeypatch.delenv("CNRRT_MODEL")
    # From another folder the checkout the package was built from is the last place looked.
    monkeypatch.chdir(tmp_path)
    found = cnrrt.find_model()
    assert Path(found).resolve() == SHIPPED_MODEL.resolve(), (
        f"{found}: expected the model of the checkout the package was built from"
    )


def test_model_objects(shipped_model):
    assert shipped_model.path == str(SHIPPED_MODEL)
    assert shipped_model.load_time >= 0.0 and shipped_model.frame == "squash"
    assert repr(shipped_model).startswith("Model(")
    assert cnrrt.Model(str(SHIPPED_MODEL), frame="native").frame == "native:1024"
    assert cnrrt.Model(str(SHIPPED_MODEL), "native:300").frame == "native:300"
    assert cnrrt.Model(str(SHIPPED_MODEL), frame="auto").frame == "auto:512"
    assert cnrrt.Model(str(SHIPPED_MODEL), "auto:300:768").frame == "auto:300:768"
    assert cnrrt.Model(str(SHIPPED_MODEL), frame="detail").frame == "detail"
    assert cnrrt.Model(str(SHIPPED_MODEL), "detail:512:20:0").frame == "detail:512:20:0"
    assert cnrrt.Model().path  # found by the lookup
