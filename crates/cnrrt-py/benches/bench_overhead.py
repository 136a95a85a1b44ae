#!/usr/bin/env python3
"""What calling cnrrt from Python costs, and whether planning releases the GIL (issue 18).

    .venv/bin/python crates/cnrrt-py/benches/bench_overhead.py [--out FILE.md]

Run from anywhere inside the repository (or pass --root). Seven parts, each printed as a
markdown table with the parameters it used:

(a) Per-call overhead of Python over Rust: `Map.plan(..., "lta-star")` on a tiny map (the
    start in sight of the goal, so the Rust query is about a microsecond), wall time of each
    call minus the Rust-reported `PlanResult.call_time` (the whole Rust call); likewise `Map.lta_star` against
    `Labels.time`; and trivially cheap calls (`Map.width`, `Map.encode` on the tiny map)
    next to a pure-Python attribute read and function call. Medians over many calls. Issue
    18's target: overhead <= 20 us per call.
(b) LTA* and Convex-Neural RRT* per-query medians from Python on the fixture maps
    (fixtures/maps/scenarios.json), each map prepared once (`cnrrt.Map`), the model loaded
    once: Python wall time, the Rust time of the same calls, and, when the `cnrrt` binary is
    built, `cnrrt batch`'s own per-query time_s for the same queries (the Rust figure).
(c) GIL release: a fixed, seeded list of queries on one prepared Map, planned serially and
    by a ThreadPoolExecutor; wall times and speed-up (the results are checked to be equal).
(d) The overhead of a tiny call right after a model-guided plan, against right after another
    tiny call, after a NumPy matrix product, and after the same product on a worker thread.
(e) The same queries planned by a Python loop of `Map.plan` and by one `Map.plan_many`, whose
    loop runs in Rust: the per-query difference is the whole cost of calling from Python, the
    figure issue 18's target is about.
(f) Convex-Neural RRT*'s overhead with the model and with the LTA* label given as `mask`.
(g) The machine's floor: trivial calls (`math.sqrt`, NumPy's `np.zeros(3)`, the `Map.width`
    getter, a tiny `Map.plan`) timed right after 7 ms of pure-Python busy work, 7 ms of sleep,
    a model-guided plan, or themselves, next to the model-guided plan's own overhead in the
    same loop: what any call pays after a multi-millisecond stretch, cnrrt's or not.

This is a benchmark, not a test: it asserts nothing about time.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import statistics
import queue
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

import cnrrt

NS = 1e-9


def find_root(given: Optional[str]) -> Path:
    if given:
        return Path(given).resolve()
    for start in (Path(__file__).resolve(), Path.cwd().resolve()):
        for d in [start, *start.parents]:
            if (d / "fixtures" / "maps" / "scenarios.json").is_file():
                return d
    sys.exit("error: the repository root (with fixtures/maps/scenarios.json) was not found; pass --root")


def find_cli(root: Path, given: Optional[str]) -> Optional[Path]:
    candidates = [Path(given)] if given else []
    if os.environ.get("CNRRT_BIN"):
        candidates.append(Path(os.environ["CNRRT_BIN"]))
    if os.environ.get("CARGO_TARGET_DIR"):
        candidates.append(Path(os.environ["CARGO_TARGET_DIR"]) / "release" / "cnrrt")
    candidates.append(root / "target" / "release" / "cnrrt")
    return next((c for c in candidates if c.is_file() and os.access(c, os.X_OK)), None)


def model_path() -> str:
    try:
        return cnrrt.find_model()
    except cnrrt.ModelError as e:
        return f"none found ({e})"


def extension() -> str:
    """The extension module this run loaded, with its size (a release and a `wheel`-profile
    build differ by several MB: scripts/python_builds.sh)."""
    so = getattr(cnrrt, "cnrrt", None)
    path = Path(getattr(so, "__file__", "") or cnrrt.__file__)
    size = path.stat().st_size / 1e6 if path.is_file() else float("nan")
    return f"{path} ({size:.1f} MB)"


def us(seconds: float) -> str:
    return f"{seconds * 1e6:.2f}"


def ms(seconds: float) -> str:
    return f"{seconds * 1e3:.3f}"


def median(xs: Sequence[float]) -> float:
    return statistics.median(xs) if xs else float("nan")


def table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------
# (a) per-call overhead


def per_call(fn, calls: int) -> Tuple[List[float], list]:
    """Wall seconds of each call and its results."""
    walls, results = [], []
    clock = time.perf_counter_ns
    for _ in range(calls):
        t0 = clock()
        r = fn()
        t1 = clock()
        walls.append((t1 - t0) * NS)
        results.append(r)
    return walls, results


def per_call_batched(fn, calls: int, batch: int = 1000) -> List[float]:
    """Seconds per call, each figure the mean over a batch of `batch` calls (for calls that
    take less than the clock's own resolution)."""
    out = []
    clock = time.perf_counter_ns
    for _ in range(max(1, calls // batch)):
        t0 = clock()
        for _ in range(batch):
            fn()
        out.append((clock() - t0) * NS / batch)
    return out


def overhead_part(calls: int) -> Tuple[str, Dict[str, float]]:
    side = 8
    grid = np.zeros((side, side), dtype=bool)
    m = cnrrt.Map(grid, 0.0)
    start, goal = (1.0, 1.0), (6.0, 6.0)
    plan = lambda: m.plan(start, goal, "lta-star")  # noqa: E731
    labels = lambda: m.lta_star(start, goal)  # noqa: E731
    for _ in range(min(2000, calls)):  # warm-up
        plan()
    rows, figures = [], {}
    for name, fn in (("Map.plan(start, goal, \"lta-star\")", plan), ("Map.lta_star(start, goal)", labels)):
        walls, results = per_call(fn, calls)
        rust = [getattr(r, "call_time", r.time) for r in results]
        over = [w - t for w, t in zip(walls, rust)]
        rows.append([name, us(median(walls)), us(median(rust)), us(median(over)),
                     us(np.percentile(over, 90))])  # fmt: skip
        figures[name] = median(over)

    class Plain:
        width = side

    plain = Plain()

    def noop():
        return None

    cheap = [
        ("Map.width (a getter)", lambda: m.width),
        ("Map.encode(start, goal), 8x8", lambda: m.encode(start, goal)),
        ("Python: attribute read", lambda: plain.width),
        ("Python: call of an empty function", noop),
        ("time.perf_counter_ns() (the clock)", time.perf_counter_ns),
    ]
    cheap_rows = [[name, us(median(per_call_batched(fn, calls)))] for name, fn in cheap]
    text = "\n\n".join(
        [
            f"### (a) Per-call overhead of Python over Rust ({side}x{side} map, margin 0, start {start}, "
            f"goal {goal} in sight; {calls} calls each, medians)",
            table(["call", "wall (us)", "Rust time (us)", "overhead (us)", "overhead p90 (us)"], rows),
            f"Overhead = the call's wall time in Python minus the Rust-reported time of the same call "
            f"(`PlanResult.call_time`: the whole Rust call; `Labels.time`): argument conversion, releasing and "
            f"re-acquiring the GIL, building the result (its path array is made when first read). Issue 18's target: <= 20 us; "
            f"measured median {us(max(figures.values()))} us for the slower of the two.",
            "Cheap calls (each figure the mean of a batch of 1000 calls, median over "
            f"{max(1, calls // 1000)} batches; the lambda that makes the call is included):",
            table(["call", "per call (us)"], cheap_rows),
        ]
    )
    return text, figures


# ---------------------------------------------------------------------------------------------
# (b) per-query times on the fixture maps


def cli_batch_times(cli: Path, root: Path, s: dict, planner: str, profile: str, seed: int, repeats: int) -> List[float]:
    with tempfile.TemporaryDirectory() as tmp:
        queries = Path(tmp) / "queries.json"
        queries.write_text(json.dumps([{"start": s["start"], "goal": s["goal"]}] * repeats))
        out = subprocess.run(
            [str(cli), "batch", "--map", s["path"], "--scen", str(queries), "--planner", planner,
             "--margin", repr(float(s["margin"])), "--profile", profile, "--seed", str(seed)],
            cwd=root, capture_output=True, text=True, check=True,
        )  # fmt: skip
    lines = [json.loads(line) for line in out.stdout.splitlines()[1:]]
    return [line["time_s"] for line in lines]


def fixtures_part(root: Path, repeats: int, profiles: Sequence[str], cli: Optional[Path], seed: int) -> str:
    scenarios = json.loads((root / "fixtures" / "maps" / "scenarios.json").read_text())
    model = cnrrt.Model()
    rows = []
    by_density: Dict[Tuple[str, str, str], Dict[str, List[float]]] = {}
    for s in scenarios:
        s["path"] = f"fixtures/maps/{s['map']}"
        m = cnrrt.Map(s["path"], s["margin"])
        for planner, profile in [("lta-star", "practical")] + [("convex-neural-rrt-star", p) for p in profiles]:
            call = lambda: m.plan(s["start"], s["goal"], planner, seed, profile=profile, model=model)  # noqa: E731
            call()  # warm-up
            walls, results = per_call(call, repeats)
            # The same call reading `path` right after, since the array is made on first read.
            read = lambda: (lambda r: (r, r.path)[0])(call())  # noqa: E731
            walls_read, results_read = per_call(read, repeats)
            key = (s["density"], planner, profile if planner != "lta-star" else "-")
            d = by_density.setdefault(
                key, {"wall": [], "rust": [], "call": [], "inference": [], "success": [], "cli": [], "read": []}
            )
            d["read"] += [w - r.call_time for w, r in zip(walls_read, results_read)]
            d["wall"] += walls
            d["rust"] += [r.time for r in results]
            d["call"] += [r.call_time for r in results]
            d["inference"] += [r.inference_time or 0.0 for r in results]
            d["success"] += [float(r.success) for r in results]
            if cli is not None:
                d["cli"] += cli_batch_times(cli, root, s, planner, profile, seed, repeats)
    for (density, planner, profile), d in by_density.items():
        rows.append([
            density, planner, profile, ms(median(d["wall"])), ms(median(d["call"])), ms(median(d["rust"])),
            ms(median(d["inference"])) if planner != "lta-star" else "-",
            ms(median(d["cli"])) if d["cli"] else "n/a",
            us(median([w - c for w, c in zip(d["wall"], d["call"])])),
            us(median(d["read"])),
            f"{100 * statistics.mean(d['success']):.0f} %",
        ])  # fmt: skip
    return "\n\n".join(
        [
            f"### (b) Per-query times from Python on the {len(scenarios)} fixture maps "
            f"(each map prepared once, model `{model.path}` loaded once; {repeats} calls per map and "
            f"planner after one warm-up, seed {seed}; medians over the maps of each density)",
            table(
                ["density", "planner", "profile", "Python wall (ms)", "Rust call (ms)", "of which the query (ms)",
                 "of which inference (ms)", "`cnrrt batch` time_s (ms)", "overhead (us)",
                 "overhead with `.path` read (us)", "success"],
                rows,
            ),  # fmt: skip
            "Rust call = `PlanResult.call_time`, the whole Rust call (query check, options, model lookup, "
            "the plan, freeing the prediction); the query = `PlanResult.time`, what `cnrrt plan --json` reports "
            "as time_s; overhead = Python wall minus the Rust call; with `.path` read = the same for a call "
            "followed by reading `PlanResult.path`, whose NumPy array is made on that first read. "
            "`cnrrt batch` is the Rust binary planning the same query the same number of times on a map it "
            "prepares fully, as `cnrrt.Map` does ("
            + ("run here" if cli else "not run: the binary is not built")
            + ").",
        ]
    )


# ---------------------------------------------------------------------------------------------
# (d) what follows an inference


def hard_map1(root: Path) -> Tuple[dict, "cnrrt.Map"]:
    """The fixture scenario of hard/map1.png and its map, prepared (parts (d) and (g))."""
    s = next(x for x in json.loads((root / "fixtures" / "maps" / "scenarios.json").read_text()) if x["map"] == "hard/map1.png")
    return s, cnrrt.Map("fixtures/maps/hard/map1.png", s["margin"])


def after_inference_part(root: Path, rounds: int) -> str:
    """The overhead of a tiny LTA* call right after a model-guided plan, against right after
    another tiny call: the same binding code, run after several milliseconds of convolution or not."""
    s, m = hard_map1(root)
    tiny = cnrrt.Map(np.zeros((8, 8), dtype=bool), 0.0)
    model = cnrrt.Model()
    clock = time.perf_counter
    model_over, after_model, after_tiny, after_numpy, after_thread = [], [], [], [], []
    product = np.random.default_rng(0).random((600, 600), dtype=np.float32)
    # A waiting worker thread: if the cost were this core's cache, running the product on
    # another thread (scheduled on the idle core) while the caller waits would spare it.
    jobs, finished = queue.SimpleQueue(), queue.SimpleQueue()

    def worker():
        while (job := jobs.get()) is not None:
            finished.put(job())

    helper = threading.Thread(target=worker, daemon=True)
    helper.start()
    for _ in range(rounds):
        t = clock()
        r = m.plan(s["start"], s["goal"], "neural-rrt-star", 1, model=model)
        model_over.append(clock() - t - r.call_time)
        for bucket in (after_model, after_tiny):
            t = clock()
            r = tiny.plan((1, 1), (6, 6), "lta-star")
            bucket.append(clock() - t - r.call_time)
        product @ product  # a few ms of SIMD work in NumPy, no cnrrt code
        t = clock()
        r = tiny.plan((1, 1), (6, 6), "lta-star")
        after_numpy.append(clock() - t - r.call_time)
        jobs.put(lambda: product @ product)
        finished.get()
        t = clock()
        r = tiny.plan((1, 1), (6, 6), "lta-star")
        after_thread.append(clock() - t - r.call_time)
    jobs.put(None)
    helper.join()
    rows = [
        ["Map.plan, neural-rrt-star with the model, hard/map1", us(median(model_over))],
        ["Map.plan, lta-star on 8x8, right after it", us(median(after_model))],
        ["Map.plan, lta-star on 8x8, right after another such call", us(median(after_tiny))],
        ["Map.plan, lta-star on 8x8, right after a 600x600 float32 NumPy matrix product", us(median(after_numpy))],
        ["Map.plan, lta-star on 8x8, right after the same product on a worker thread the caller waited for",
         us(median(after_thread))],
    ]
    return "\n\n".join(
        [
            f"### (d) Overhead after an inference ({rounds} rounds, medians)",
            table(["call", "overhead (us)"], rows),
            "The same tiny call costs more right after a model-guided plan, and about as much more right "
            "after a NumPy matrix product that runs no cnrrt code, so most of the model calls' overhead is "
            "not work the binding does for them: it is the state a multi-millisecond stretch leaves the "
            "core in (part (g): a pure-Python busy loop or a sleep does it too), paid by whatever Python "
            "runs next (glibc's trim and mmap thresholds raised made no difference). Moving the product "
            "to a worker thread while the caller waits does not spare the caller (last row), so running "
            "each plan on a helper "
            "thread inside `Map.plan` would not remove it either; `Map.plan_many` does.",
        ]
    )


# ---------------------------------------------------------------------------------------------
# (g) what any Python code pays after a long stretch


# Part (g)'s row names, which scripts/python_builds.sh's summary (compare_builds.py) reads back.
FLOOR_PROBES = {
    "sqrt": "`math.sqrt(2.0)`, wall",
    "zeros": "`np.zeros(3)`, wall",
    "width": "`Map.width` (a getter), wall",
    "tiny": "`Map.plan` lta-star on 8x8, overhead",
}
FLOOR_MODEL_OVERHEAD = "Convex-Neural RRT* plan with the model (hard/map1, practical), overhead, in the same loop"
FLOOR_MODEL_CALL = "that plan's Rust call (`call_time`)"
FLOOR_STRETCH = 0.007


def floor_row(probe: str, before: str, stretch: float = FLOOR_STRETCH) -> str:
    """The name of part (g)'s row for `probe` (a key of FLOOR_PROBES) timed right after
    `before`: "warm" (itself), "busy", "sleep" or "plan"."""
    after = {
        "warm": "right after the same call",
        "busy": f"right after {stretch * 1e3:g} ms of a pure-Python busy loop (clock reads only)",
        "sleep": f"right after `time.sleep({stretch:g})`",
        "plan": "right after a Convex-Neural RRT* plan with the model (hard/map1, practical)",
    }[before]
    return f"{FLOOR_PROBES[probe]}, {after}"


def floor_part(root: Path, rounds: int, stretch: float = FLOOR_STRETCH) -> str:
    """Trivial calls (`math.sqrt`, `np.zeros(3)`, `Map.width`, a tiny `Map.plan`) timed right
    after themselves, after `stretch` seconds of a pure-Python busy loop or of sleep (no cnrrt
    code), and after a model-guided plan, with that plan's overhead measured in the same loop."""
    s, m = hard_map1(root)
    model = cnrrt.Model()
    clock = time.perf_counter
    sqrt = math.sqrt

    def busy():
        t = clock()
        while clock() - t < stretch:
            pass

    # Each probe is written out in its timed lines (no lambda), as part (f)'s call is.
    def bracket() -> float:
        t = clock()
        sqrt(2.0)
        return clock() - t

    def zeros() -> float:
        t = clock()
        np.zeros(3)
        return clock() - t

    def width() -> float:
        t = clock()
        tiny.width
        return clock() - t

    def tiny_plan() -> float:
        t = clock()
        r = tiny.plan((1, 1), (6, 6), "lta-star")
        return clock() - t - r.call_time

    tiny = cnrrt.Map(np.zeros((8, 8), dtype=bool), 0.0)
    stretches = {"warm": lambda: None, "busy": busy, "sleep": lambda: time.sleep(stretch),
                 "plan": lambda: m.plan(s["start"], s["goal"], "convex-neural-rrt-star", 1, model=model)}  # fmt: skip
    probes = (("sqrt", bracket), ("zeros", zeros), ("width", width), ("tiny", tiny_plan))
    rows: Dict[Tuple[str, str], List[float]] = {}
    overhead: List[float] = []
    call: List[float] = []
    for _ in range(rounds):
        for name, before in stretches.items():
            for probe, measure in probes:
                if name == "warm":
                    measure()
                before()
                rows.setdefault((name, probe), []).append(measure())
        t = clock()
        r = m.plan(s["start"], s["goal"], "convex-neural-rrt-star", 1, model=model)
        overhead.append(clock() - t - r.call_time)
        call.append(r.call_time)

    def q(xs: List[float], f: float) -> str:
        return us(sorted(xs)[int(f * (len(xs) - 1))])

    body = []
    for probe in FLOOR_PROBES:
        body += [[floor_row(probe, k, stretch), us(median(rows[(k, probe)])), q(rows[(k, probe)], 0.1),
                  q(rows[(k, probe)], 0.9)] for k in stretches]  # fmt: skip
    body.append([FLOOR_MODEL_OVERHEAD, us(median(overhead)), q(overhead, 0.1), q(overhead, 0.9)])
    body.append([FLOOR_MODEL_CALL, us(median(call)), q(call, 0.1), q(call, 0.9)])

    def at(stretch_name: str, probe: str) -> str:
        return us(median(rows[(stretch_name, probe)]))

    return "\n\n".join(
        [
            f"### (g) The machine's floor after a long stretch ({rounds} rounds; median, p10 and p90)",
            table(["what", "median (us)", "p10 (us)", "p90 (us)"], body),
            f"Right after themselves these calls take {at('warm', 'sqrt')}, {at('warm', 'zeros')}, "
            f"{at('warm', 'width')} and {at('warm', 'tiny')} us; after {stretch * 1e3:g} ms of a pure-Python "
            f"busy loop, which touches no new memory and runs no cnrrt code, {at('busy', 'sqrt')}, "
            f"{at('busy', 'zeros')}, {at('busy', 'width')} and {at('busy', 'tiny')} us, and after a "
            f"model-guided plan {at('plan', 'sqrt')}, {at('plan', 'zeros')}, {at('plan', 'width')} and "
            f"{at('plan', 'tiny')} us. The model-guided plan, timed right after the tiny `Map.plan` probe, "
            f"pays {us(median(overhead))} us over its Rust call of {ms(median(call))} ms.",
        ]
    )


# ---------------------------------------------------------------------------------------------
# (f) the same call with and without inference


def mask_part(root: Path, repeats: int, profiles: Sequence[str]) -> str:
    """Convex-Neural RRT*'s overhead on the fixtures with the model and with the LTA* label
    given as `mask` (no inference), the call written out in the timed line (no lambda)."""
    scenarios = json.loads((root / "fixtures" / "maps" / "scenarios.json").read_text())
    model = cnrrt.Model()
    clock = time.perf_counter_ns
    by: Dict[Tuple[str, str, str], List[float]] = {}
    calls: Dict[Tuple[str, str, str], List[float]] = {}
    for s in scenarios:
        m = cnrrt.Map(f"fixtures/maps/{s['map']}", s["margin"])
        start, goal = s["start"], s["goal"]
        label = m.lta_star(start, goal).waypoint_mask
        plan = m.plan
        for source, guidance in (("model", {"model": model}), ("label as mask", {"mask": label})):
            for profile in profiles:
                plan(start, goal, "convex-neural-rrt-star", 1, profile=profile, **guidance)  # warm-up
                over, rust = [], []
                for _ in range(repeats):
                    t0 = clock()
                    r = plan(start, goal, "convex-neural-rrt-star", 1, profile=profile, **guidance)
                    t1 = clock()
                    over.append((t1 - t0) * NS - r.call_time)
                    rust.append(r.call_time)
                by.setdefault((s["density"], profile, source), []).append(median(over))
                calls.setdefault((s["density"], profile, source), []).append(median(rust))
    call_of = {key: median(v) for key, v in calls.items()}
    rows = [[d, p, src, ms(call_of[(d, p, src)]), us(median(v))] for (d, p, src), v in by.items()]
    extra = [median(by[(d, p, "model")]) - median(by[(d, p, "label as mask")]) for (d, p, src) in by if src == "model"]
    short = [median(v) for key, v in by.items() if call_of[key] < 1e-3]
    long = [median(v) for key, v in by.items() if call_of[key] >= 1e-3]
    spans = "; ".join(
        f"{name} from {us(min(xs))} to {us(max(xs))} us"
        for name, xs in (("Rust calls under 1 ms", short), ("1 ms or more", long))
        if xs
    )
    split = (
        "every call of 1 ms or more pays more than every shorter one, model or mask (part (g): the time "
        "since the binding's code last ran)"
        if short and long and max(short) < min(long)
        else "the two groups overlap"
    )
    return "\n\n".join(
        [
            f"### (f) With and without inference ({len(scenarios)} fixture maps, {repeats} calls each after "
            "one warm-up, seed 1; medians over the maps of each density)",
            table(["density", "profile", "region", "Rust call (ms)", "overhead (us)"], rows),
            "The same planner and query, the region from the model or the LTA* label passed as `mask` "
            "(converted from its NumPy array inside the timed call, so the mask rows do more binding work). "
            f"The model's overhead minus the mask's, per density and profile: from {us(min(extra))} to "
            f"{us(max(extra))} us. By the length of the Rust call: {spans}; {split}.",
        ]
    )


# ---------------------------------------------------------------------------------------------
# (e) a Python loop against the same loop in Rust


def random_queries(m: "cnrrt.Map", n: int, seed: int, least: float = 100.0):
    """`n` seeded pairs of free cells of `m` at least `least` cells apart, as ((x, y), (x, y))."""
    free = np.argwhere(~m.planning)  # (row, col)
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        a, b = free[rng.choice(len(free), size=2, replace=False)]
        if np.hypot(*(a - b)) >= least:
            out.append(((float(a[1]), float(a[0])), (float(b[1]), float(b[0]))))
    return out


def loop_part(root: Path, map_name: str, n: int, rounds: int, profiles: Sequence[str]) -> Tuple[str, Dict[str, float]]:
    """The same `n` queries planned by a Python loop of `Map.plan` and by one `Map.plan_many`,
    whose loop runs in Rust with the GIL released: the difference per query is everything a
    Python call adds over calling the library from Rust, whatever state the previous query
    left the core in (both loops pay that state; only the Python one runs Python in it)."""
    s = next(x for x in json.loads((root / "fixtures" / "maps" / "scenarios.json").read_text()) if x["map"] == map_name)
    m = cnrrt.Map(f"fixtures/maps/{map_name}", s["margin"])
    model = cnrrt.Model()
    queries = random_queries(m, n, 2025)
    seed = 1
    rows, figures, totals = [], {}, []
    cases = [("lta-star", "practical")] + [(p, pr) for p in ("convex-neural-rrt-star", "neural-rrt-star") for pr in profiles]
    for planner, profile in cases:
        kw = dict(profile=profile, model=model)
        m.plan_many(queries[:4], planner, seed, **kw)  # warm-up
        py_wall, py_rust, many_wall, many_rust = [], [], [], []
        for r in range(rounds):
            for order in ((0, 1) if r % 2 == 0 else (1, 0)):
                if order == 0:
                    t0 = time.perf_counter()
                    results = [m.plan(a, b, planner, seed, **kw) for a, b in queries]
                    py_wall.append((time.perf_counter() - t0) / n)
                    py_rust.append(sum(x.call_time for x in results) / n)
                else:
                    t0 = time.perf_counter()
                    many = m.plan_many(queries, planner, seed, **kw)
                    many_wall.append((time.perf_counter() - t0) / n)
                    many_rust.append(sum(x.call_time for x in many) / n)
        assert [x.length for x in results] == [x.length for x in many], f"{planner}/{profile}: loops differ"
        # Paired figures: each loop's wall time minus the Rust calls of that same loop.
        loop_outside = median([w - r for w, r in zip(py_wall, py_rust)])
        many_outside = median([w - r for w, r in zip(many_wall, many_rust)])
        label = planner if planner == "lta-star" else f"{planner} ({profile})"
        figures[label] = many_outside
        totals.append(median(py_wall) - median(many_wall))
        rows.append([label, ms(median(py_wall)), us(loop_outside), ms(median(many_wall)), us(many_outside),
                     us(totals[-1])])  # fmt: skip
    text = "\n\n".join(
        [
            f"### (e) A Python loop against the same loop in Rust ({n} seeded queries on {map_name}, margin "
            f"{s['margin']}, free cells >= 100 apart, seed {seed}, model `{model.path}` loaded once; per query, "
            f"median of {rounds} rounds of each loop, the two loops alternating)",
            table(["planner", "Python loop of Map.plan (ms)", "of which outside the Rust calls (us)",
                   "one Map.plan_many (ms)", "of which outside the Rust calls (us)",
                   "loop minus plan_many (us)"], rows),  # fmt: skip
            "Outside the Rust calls = the loop's wall time per query minus the `call_time` of the same "
            "loop's results (paired, so the planners' own variation cancels). In `plan_many` that is the "
            "one call's argument parsing and the results it builds, spread over the queries; in the Python "
            "loop, each call's parsing, GIL hand-over, result, and the loop's own bytecode, run in whatever "
            "state the previous query left the core. The last column compares the two loops' totals; it "
            "is not paired and carries the planners' run-to-run variation (here from "
            f"{us(min(totals))} to {us(max(totals))} us), so it bounds the difference rather than measuring "
            "it. Issue 18's "
            f"target: <= 20 us per call; plan_many's largest here: {us(max(figures.values()))} us per query.",
        ]
    )
    return text, figures


# ---------------------------------------------------------------------------------------------
# (c) GIL release


def gil_part(root: Path, map_name: str, n: int, threads: int, planner: str, profile: str, repeats: int) -> str:
    s = next(x for x in json.loads((root / "fixtures" / "maps" / "scenarios.json").read_text()) if x["map"] == map_name)
    m = cnrrt.Map(f"fixtures/maps/{map_name}", s["margin"])
    model = cnrrt.Model()
    queries = [(a, b, i) for i, (a, b) in enumerate(random_queries(m, n, 2024))]

    def run(q):
        return m.plan(q[0], q[1], planner, q[2], profile=profile, model=model)

    for q in queries[:4]:
        run(q)  # warm-up: the model's first run
    serial_walls, pooled_walls = [], []
    serial = pooled = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        serial = [run(q) for q in queries]
        serial_walls.append(time.perf_counter() - t0)
        with ThreadPoolExecutor(max_workers=threads) as pool:
            t0 = time.perf_counter()
            pooled = list(pool.map(run, queries))
            pooled_walls.append(time.perf_counter() - t0)
    same = all(np.array_equal(a.path, b.path) for a, b in zip(serial, pooled))
    rust_sum = sum(r.time for r in serial)
    ws, wp = median(serial_walls), median(pooled_walls)
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:
        usable = os.cpu_count()
    return "\n\n".join(
        [
            f"### (c) GIL release: {n} {planner} queries ({profile} profile) on one prepared Map "
            f"({map_name}, margin {s['margin']}; seeded random free start/goal pairs >= 100 cells apart, "
            f"seed = query index; model loaded once; median of {repeats} rounds; {usable} usable cores)",
            table(
                ["run", "wall (s)", "queries/s", "speed-up"],
                [
                    ["serial", f"{ws:.3f}", f"{n / ws:.0f}", "1.00"],
                    [f"ThreadPoolExecutor({threads})", f"{wp:.3f}", f"{n / wp:.0f}", f"{ws / wp:.2f}"],
                ],
            ),
            f"Sum of the Rust times of the serial run: {rust_sum:.3f} s. Threaded results identical to "
            f"the serial ones: {'yes' if same else 'NO'}; successes {sum(r.success for r in serial)} of {n}.",
        ]
    )


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--root", help="repository root (default: found from this file or the current folder)")
    p.add_argument("--out", help="also write the markdown to this file")
    p.add_argument("--calls", type=int, default=20000, help="calls per overhead measurement (a)")
    p.add_argument("--repeats", type=int, default=20, help="calls per fixture map and planner (b)")
    p.add_argument("--profiles", default="practical,paper", help="Convex-Neural RRT* profiles for (b)")
    p.add_argument("--seed", type=int, default=1, help="seed of the (b) queries")
    p.add_argument("--cli", help="the cnrrt binary (default: $CNRRT_BIN, then target/release/cnrrt)")
    p.add_argument("--no-cli", action="store_true", help="do not run `cnrrt batch` for the Rust figures")
    p.add_argument("--gil-queries", type=int, default=200, help="queries of (c)")
    p.add_argument("--threads", type=int, default=2, help="ThreadPoolExecutor workers of (c)")
    p.add_argument("--gil-planner", default="convex-neural-rrt-star", choices=list(cnrrt.PLANNERS))
    p.add_argument("--gil-profile", default="practical", choices=list(cnrrt.PROFILES))
    p.add_argument("--gil-map", default="hard/map1.png", help="fixture map of (c), relative to fixtures/maps")
    p.add_argument("--rounds", type=int, default=3, help="rounds of (c)")
    p.add_argument("--after-rounds", type=int, default=300, help="rounds of (d)")
    p.add_argument("--loop-queries", type=int, default=50, help="queries of (e)")
    p.add_argument("--loop-rounds", type=int, default=7, help="rounds of each loop in (e)")
    p.add_argument("--floor-rounds", type=int, default=200, help="rounds of (g)")
    p.add_argument("--skip", default="", help="parts to skip, e.g. b,c (f uses --repeats and --profiles)")
    args = p.parse_args()

    root = find_root(args.root)
    out = Path(args.out).resolve() if args.out else None
    os.chdir(root)  # relative fixture paths; the model lookup's fixtures/models under the cwd
    cli = None if args.no_cli else find_cli(root, args.cli)
    skip = set(filter(None, args.skip.split(",")))
    profiles = [x for x in args.profiles.split(",") if x]
    params = {
        "cnrrt": cnrrt.__version__,
        "extension": extension(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "machine": f"{platform.machine()}, {os.cpu_count()} logical CPUs, {platform.platform()}",
        "model": model_path(),
        "cnrrt binary": str(cli) if cli else "not used",
        "calls (a)": args.calls,
        "repeats (b)": args.repeats,
        "profiles (b)": ",".join(profiles),
        "seed (b)": args.seed,
        "queries (c)": args.gil_queries,
        "threads (c)": args.threads,
        "planner (c)": f"{args.gil_planner}, {args.gil_profile}",
        "map (c)": args.gil_map,
        "rounds (c)": args.rounds,
        "rounds (d)": args.after_rounds,
        "queries (e)": args.loop_queries,
        "rounds (e)": args.loop_rounds,
        "rounds (g)": args.floor_rounds,
    }
    parts = [
        "## cnrrt from Python: call overhead, per-query times, GIL release",
        "Command: `" + " ".join([Path(sys.executable).name, *sys.argv]) + "`",
        table(["parameter", "value"], [[k, str(v)] for k, v in params.items()]),
    ]
    print("\n\n".join(parts), flush=True)
    for name, run in (
        ("a", lambda: overhead_part(args.calls)[0]),
        ("b", lambda: fixtures_part(root, args.repeats, profiles, cli, args.seed)),
        ("c", lambda: gil_part(root, args.gil_map, args.gil_queries, args.threads, args.gil_planner, args.gil_profile, args.rounds)),
        ("d", lambda: after_inference_part(root, args.after_rounds)),
        ("e", lambda: loop_part(root, args.gil_map, args.loop_queries, args.loop_rounds, profiles)[0]),
        ("f", lambda: mask_part(root, args.repeats, profiles)),
        ("g", lambda: floor_part(root, args.floor_rounds)),
    ):
        if name in skip:
            continue
        text = run()
        print("\n" + text, flush=True)
        parts.append(text)
    if out:
        out.write_text("\n\n".join(parts) + "\n")
        print(f"\nwritten to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
