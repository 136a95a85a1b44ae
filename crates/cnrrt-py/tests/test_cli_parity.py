"""The package answers exactly as the `cnrrt` binary does (crates/cnrrt-cli): the same
query, planner, profile, seed and margin give the same path, length, smoothness and
iteration count as `cnrrt plan --json` (docs/conventions.md "The command-line contract").

LTA* is compared by length with `cnrrt plan` (which prepares its one map lightly, without the
corner graph: the same optimum, but equally short paths may be tied apart differently) and
by path with `cnrrt batch` (which prepares the map fully, as `cnrrt.Map` does). Skipped when
the binary is not built.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import _independent as ref
import cnrrt
from _support import run_cli, scenario

CASES = [
    ("hard/map1.png", "convex-neural-rrt-star", "practical", 1),
    ("hard/map1.png", "convex-neural-rrt-star", "paper", 1),
    ("sparse/map2.png", "rrt-star", "paper", 3),
    ("medium/map3.png", "neural-informed-rrt-star", "practical", 2),
    ("medium/map4.png", "informed-rrt-star", "practical", 0),
]


def xy(p) -> str:
    return f"{float(p[0])!r},{float(p[1])!r}"


def plan_args(s, planner, profile, seed):
    return [
        "--map", s["path"], "--planner", planner, "--profile", profile,
        "--seed", str(seed), "--margin", repr(float(s["margin"])),
    ]  # fmt: skip


def assert_same(py: cnrrt.PlanResult, rust: dict, exact_path: bool = True):
    what = f"{rust['planner']} {rust['profile']} seed {rust['seed']}"
    assert py.success == rust["success"], what
    for key in ("planner", "profile", "seed", "margin", "start", "goal", "success"):
        assert py.to_dict()[key] == rust[key], f"{what}: {key}"
    assert (py.inference_time is None) == (rust["inference_s"] is None), what
    if exact_path:
        np.testing.assert_array_equal(py.path, np.array(rust["path"], dtype=np.float64).reshape(-1, 2), err_msg=what)
        assert py.iterations == rust["iterations"], what
        assert py.to_dict()["length"] == rust["length"] and py.to_dict()["smoothness"] == rust["smoothness"], what
    elif py.success:
        assert py.length == pytest.approx(rust["length"], rel=1e-9), what
    assert set(py.to_dict()) | {"map"} == set(rust), what


@pytest.mark.parametrize("name,planner,profile,seed", CASES)
def test_plan_equals_cnrrt_plan(cli, scenarios, name, planner, profile, seed):
    s = scenario(scenarios, name)
    rust = json.loads(
        run_cli(cli, ["plan", *plan_args(s, planner, profile, seed), "--start", xy(s["start"]), "--goal", xy(s["goal"]), "--json"]).stdout
    )
    assert rust["map"] == s["path"]
    py = cnrrt.Map(s["path"], s["margin"]).plan(s["start"], s["goal"], planner, seed, profile=profile)
    assert_same(py, rust)
    one_call = cnrrt.plan(s["path"], s["start"], s["goal"], planner, s["margin"], seed, profile=profile)
    assert_same(one_call, rust)


def test_lta_star_equals_cnrrt_plan_and_batch(cli, scenarios, tmp_path):
    for name in ("sparse/map1.png", "hard/map1.png", "hard/map4.png"):
        s = scenario(scenarios, name)
        m = cnrrt.Map(s["path"], s["margin"])
        py = m.plan(s["start"], s["goal"], "lta-star")
        args = plan_args(s, "lta-star", "practical", 0)
        single = json.loads(run_cli(cli, ["plan", *args, "--start", xy(s["start"]), "--goal", xy(s["goal"]), "--json"]).stdout)
        assert_same(py, single, exact_path=False)
        queries = tmp_path / "queries.json"
        queries.write_text(json.dumps([{"start": s["start"], "goal": s["goal"]}]))
        lines = run_cli(cli, ["batch", *args, "--scen", str(queries)]).stdout.splitlines()
        header, rust = json.loads(lines[0]), json.loads(lines[1])
        assert header["queries"] == 1 and rust["query"] == 0
        rust.pop("query")
        assert_same(py, rust)


def test_a_mask_file_gives_the_same_plan_as_cnrrt_plan_mask(cli, scenarios, tmp_path):
    s = scenario(scenarios, "hard/map2.png")
    m = cnrrt.Map(s["path"], s["margin"])
    mask = m.lta_star(s["start"], s["goal"]).path_mask.astype(bool)
    file = ref.write_pgm(tmp_path / "mask.pgm", np.where(mask, 255, 0).astype(np.uint8))
    for planner in ("neural-rrt-star", "convex-neural-rrt-star"):
        rust = json.loads(
            run_cli(
                cli,
                ["plan", *plan_args(s, planner, "paper", 6), "--start", xy(s["start"]), "--goal", xy(s["goal"]),
                 "--mask", str(file), "--json"],
            ).stdout
        )  # fmt: skip
        assert rust["inference_s"] is None
        for given in (mask, str(file)):
            assert_same(m.plan(s["start"], s["goal"], planner, 6, profile="paper", mask=given), rust)
