"""LTA*'s labels and the dataset encoding of one query, against NumPy re-implementations of
docs/dataset.md: the waypoint mask (discs of radius 6 around the intermediate waypoints), the
path mask (the supercover of the path widened by a disc of radius 3) and the three input
channels (free, occupied, discs of radius 3 around start and goal)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import _independent as ref
import cnrrt
from _support import scenario, split_map

NAMES = ["sparse/map3.png", "medium/map2.png", "hard/map1.png", "hard/map5.png"]


def check_labels(m: cnrrt.Map, labels: cnrrt.Labels, start, goal):
    h, w = m.height, m.width
    for mask in (labels.waypoint_mask, labels.path_mask):
        assert mask.shape == (h, w) and mask.dtype == np.uint8
        assert set(np.unique(mask).tolist()) <= {0, 1}
    assert labels.path.dtype == np.float64 and labels.path.shape[1] == 2
    assert labels.waypoints.dtype == np.float64 and labels.waypoints.shape[1] == 2
    assert labels.time >= 0.0
    if not labels.success:
        assert labels.path.shape == (0, 2) and labels.waypoints.shape == (0, 2)
        assert math.isinf(labels.length)
        assert not labels.waypoint_mask.any() and not labels.path_mask.any()
        return
    assert ref.check_path(m.planning, labels.path, start, goal) is None
    assert labels.length == pytest.approx(ref.path_length(labels.path), rel=1e-12)
    np.testing.assert_array_equal(labels.waypoints, labels.path[1:-1])
    np.testing.assert_array_equal(labels.waypoint_mask, ref.waypoint_mask((h, w), labels.waypoints))
    np.testing.assert_array_equal(labels.path_mask, ref.path_mask((h, w), labels.path))


@pytest.mark.parametrize("name", NAMES)
def test_labels_of_the_fixtures_equal_the_documented_masks(scenarios, name):
    s = scenario(scenarios, name)
    m = cnrrt.Map(s["path"], s["margin"])
    labels = m.lta_star(s["start"], s["goal"])
    assert labels.success and not labels.grid_fallback
    assert len(labels.waypoints) >= 1, "the fixtures' goals are out of the start's sight"
    check_labels(m, labels, s["start"], s["goal"])
    # Every waypoint is a convex corner, and lies in its own disc of the waypoint mask.
    assert ref.is_corner_path(labels.path, m.corners)
    xs, ys = labels.waypoints[:, 0].astype(int), labels.waypoints[:, 1].astype(int)
    assert labels.waypoint_mask[ys, xs].all()
    one_call = cnrrt.lta_star(s["path"], s["start"], s["goal"], s["margin"])
    np.testing.assert_array_equal(one_call.waypoint_mask, labels.waypoint_mask)
    np.testing.assert_array_equal(one_call.path_mask, labels.path_mask)


@pytest.mark.parametrize("name", NAMES)
def test_encoding_equals_the_documented_channels(scenarios, name):
    s = scenario(scenarios, name)
    m = cnrrt.Map(s["path"], s["margin"])
    x = m.encode(s["start"], s["goal"])
    assert x.shape == (3, m.height, m.width) and x.dtype == np.float32
    np.testing.assert_array_equal(x, ref.encode(m.planning, s["start"], s["goal"]))
    np.testing.assert_array_equal(x[0] + x[1], np.ones((m.height, m.width), np.float32))
    np.testing.assert_array_equal(cnrrt.encode(s["path"], s["start"], s["goal"], s["margin"]), x)


def test_points_off_the_cell_centres_encode_their_own_discs():
    m = cnrrt.Map(split_map(), 1.0)
    for start, goal in (((3.4, 10.25), (16.0, 12.7)), ((2.5, 9.5), (15.49, 15.5))):
        np.testing.assert_array_equal(m.encode(start, goal), ref.encode(m.planning, start, goal))
        labels = m.lta_star(start, goal)
        check_labels(m, labels, start, goal)


def test_labels_of_an_unreachable_goal_and_of_a_goal_in_sight():
    m = cnrrt.Map(split_map(), 1.0)
    cut = m.lta_star((3, 10), (36, 10))
    assert not cut.success
    check_labels(m, cut, (3, 10), (36, 10))
    seen = m.lta_star((3, 10), (15, 10))
    assert seen.success and seen.waypoints.shape == (0, 2)
    check_labels(m, seen, (3, 10), (15, 10))
    assert not seen.waypoint_mask.any() and seen.path_mask.any()
