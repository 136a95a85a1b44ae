"""One prepared Map shared by a thread pool answers exactly as serial calls do (planning
releases the GIL; the map and the model are shared, read-only). The speed-up itself is
measured by benches/bench_overhead.py, not asserted here."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np

import cnrrt
from _support import scenario


def test_a_thread_pool_on_one_map_gives_the_serial_results(scenarios, shipped_model):
    s = scenario(scenarios, "hard/map1.png")
    m = cnrrt.Map(s["path"], s["margin"])
    jobs = [
        (planner, seed, profile)
        for planner in ("rrt-star", "convex-neural-rrt-star", "neural-rrt-star", "lta-star")
        for seed in range(4)
        for profile in cnrrt.PROFILES
    ]

    def run(job):
        planner, seed, profile = job
        return m.plan(s["start"], s["goal"], planner, seed, profile=profile, model=shipped_model)

    serial = [run(j) for j in jobs]
    with ThreadPoolExecutor(max_workers=4) as pool:
        pooled = list(pool.map(run, jobs))
    for job, a, b in zip(jobs, serial, pooled):
        np.testing.assert_array_equal(a.path, b.path, err_msg=str(job))
        assert (a.success, a.length, a.iterations, a.stop_reason) == (b.success, b.length, b.iterations, b.stop_reason), job
        if a.region is not None:
            np.testing.assert_array_equal(a.region, b.region, err_msg=str(job))


def test_labels_and_encodings_from_threads(scenarios):
    s = scenario(scenarios, "medium/map5.png")
    m = cnrrt.Map(s["path"], s["margin"])
    free = np.argwhere(~m.planning)
    rng = np.random.default_rng(3)
    queries = [tuple(map(tuple, free[rng.choice(len(free), 2, replace=False)][:, ::-1].astype(float))) for _ in range(24)]

    def run(q):
        return m.lta_star(*q), m.encode(*q)

    serial = [run(q) for q in queries]
    with ThreadPoolExecutor(max_workers=4) as pool:
        pooled = list(pool.map(run, queries))
    for q, (la, xa), (lb, xb) in zip(queries, serial, pooled):
        np.testing.assert_array_equal(xa, xb, err_msg=str(q))
        assert la.success == lb.success and (not la.success or la.length == lb.length), q
        np.testing.assert_array_equal(la.waypoint_mask, lb.waypoint_mask, err_msg=str(q))
        np.testing.assert_array_equal(la.path_mask, lb.path_mask, err_msg=str(q))
