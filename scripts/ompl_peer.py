"""OMPL's RRTstar, InformedRRTstar and BITstar on the 18 fixture problems, with cnrrt's
validity rule ported exactly (docs/conventions.md: a segment is valid when every cell whose
closed square the closed segment touches is free; exact rational arithmetic), side by side
with cnrrt.

    scripts/ompl-peer.sh            # creates .venv-ompl, builds cnrrt, runs this, writes
                                    # docs/results/ompl-peer.md and .json

Two budgets per planner: 1000 iterations (the paper's budget; OMPL counts one sample per
iteration) and wall time. OMPL's validity checks run in Python: their share of the time is
measured (calls x mean cost of a call, timed separately) and reported apart, so the planners'
own time can be compared fairly.
"""

import argparse
import json
import math
import sys
import time
from fractions import Fraction
from pathlib import Path

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

ROOT = Path(__file__).resolve().parent.parent


def read_pgm(path: Path) -> np.ndarray:
    """Binary P5 PGM -> bool array, True = occupied (grey < 128, as cnrrt reads images)."""
    data = path.read_bytes()
    fields, pos = [], 2
    assert data[:2] == b"P5", f"{path}: not a binary PGM"
    while len(fields) < 3:
        while data[pos : pos + 1].isspace():
            pos += 1
        if data[pos : pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        end = pos
        while not data[end : end + 1].isspace():
            end += 1
        fields.append(int(data[pos:end]))
        pos = end
    w, h, _ = fields
    pix = np.frombuffer(data[pos + 1 : pos + 1 + w * h], dtype=np.uint8).reshape(h, w)
    return pix < 128


class Grid:
    """The validity rule (docs/conventions.md) on an inflated grid (cell (r, c) centred at x=c, y=r)."""

    def __init__(self, occupied: np.ndarray):
        self.occ = occupied
        self.h, self.w = occupied.shape
        self.calls = 0

    def cell_free(self, r: int, c: int) -> bool:
        return 0 <= r < self.h and 0 <= c < self.w and not self.occ[r, c]

    @staticmethod
    def half_open(v) -> int:
        # k with k - 0.5 <= v < k + 0.5, exactly (v + 0.5 alone can round)
        k = math.floor(v + 0.5)
        if abs(v + 0.5 - k) < 1e-9 or abs(v + 0.5 - k - 1) < 1e-9:
            k = math.floor(Fraction(v) + Fraction(1, 2))
        return k

    def point_valid(self, x, y) -> bool:
        return self.cell_free(self.half_open(y), self.half_open(x))

    def segment_valid(self, ax, ay, bx, by) -> bool:
        self.calls += 1
        if not (self.point_valid(ax, ay) and self.point_valid(bx, by)):
            return False
        cells = self._cells_float(ax, ay, bx, by)
        if cells is None:  # a boundary too close to call in floating point: decide exactly
            cells = self._cells_exact(ax, ay, bx, by)
        return all(self.cell_free(r, c) for r, c in cells)

    @staticmethod
    def _near_half(v: float) -> bool:
        return abs((v - 0.5) - round(v - 0.5)) < 1e-9

    def _cells_float(self, ax, ay, bx, by):
        """The touched cells, or None when a comparison is within 1e-9 of a cell boundary."""
        if ax > bx:
            ax, ay, bx, by = bx, by, ax, ay
        if self._near_half(ax) or self._near_half(bx):
            return None
        out = []
        for c in range(math.ceil(ax - 0.5), math.floor(bx + 0.5) + 1):
            x0, x1 = max(ax, c - 0.5), min(bx, c + 0.5)
            if ax == bx:
                y0, y1 = min(ay, by), max(ay, by)
            else:
                t = (by - ay) / (bx - ax)
                ya, yb = ay + (x0 - ax) * t, ay + (x1 - ax) * t
                y0, y1 = min(ya, yb), max(ya, yb)
            if self._near_half(y0) or self._near_half(y1):
                return None
            out.extend((r, c) for r in range(math.ceil(y0 - 0.5), math.floor(y1 + 0.5) + 1))
        return out

    @staticmethod
    def _cells_exact(ax, ay, bx, by):
        ax, ay, bx, by = (Fraction(v) for v in (ax, ay, bx, by))
        half = Fraction(1, 2)
        if ax > bx:
            ax, ay, bx, by = bx, by, ax, ay
        out = []
        for c in range(math.ceil(ax - half), math.floor(bx + half) + 1):
            # The closed column strip [c - 1/2, c + 1/2] meets the closed segment in [x0, x1].
            x0, x1 = max(ax, c - half), min(bx, c + half)
            if x0 > x1:
                continue
            if ax == bx:
                y0, y1 = min(ay, by), max(ay, by)
            else:
                t = (by - ay) / (bx - ax)
                ya, yb = ay + (x0 - ax) * t, ay + (x1 - ax) * t
                y0, y1 = min(ya, yb), max(ya, yb)
            out.extend((r, c) for r in range(math.ceil(y0 - half), math.floor(y1 + half) + 1))
        return out


def smoothness(path):
    pts = [p for i, p in enumerate(path) if i == 0 or p != path[i - 1]]
    th = [math.atan2(b[1] - a[1], b[0] - a[0]) for a, b in zip(pts, pts[1:])]
    total = 0.0
    for a, b in zip(th, th[1:]):
        d = b - a
        while d <= -math.pi:
            d += 2 * math.pi
        while d > math.pi:
            d -= 2 * math.pi
        total += abs(d)
    return total


def plan(grid: Grid, start, goal, planner_cls, budget, seed):
    space = ob.RealVectorStateSpace(2)
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0, -0.5)
    bounds.setHigh(0, grid.w - 0.5)
    bounds.setLow(1, -0.5)
    bounds.setHigh(1, grid.h - 0.5)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(lambda s: grid.point_valid(s[0], s[1]))

    class Motion(ob.MotionValidator):
        def checkMotion(self, s1, s2, *rest):
            return grid.segment_valid(s1[0], s1[1], s2[0], s2[1])

    motion = Motion(si)
    si.setMotionValidator(motion)
    si.setup()
    pdef = ob.ProblemDefinition(si)
    s, g = space.allocState(), space.allocState()
    s[0], s[1] = start
    g[0], g[1] = goal
    pdef.setStartAndGoalStates(s, g)
    pdef.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    p = planner_cls(si)
    if hasattr(p, "setRange"):
        p.setRange(5.0)  # the paper's step eta
    p.setProblemDefinition(pdef)
    p.setup()
    grid.calls = 0
    t0 = time.perf_counter()
    if budget[0] == "iterations":
        # One RRT* iteration = one sample (BIT*: one batch step), as the planner counts them.
        limit = budget[1]
        status = p.solve(ob.PlannerTerminationCondition(lambda: p.numIterations() >= limit))
    else:
        status = p.solve(budget[1])
    elapsed = time.perf_counter() - t0
    calls = grid.calls
    path = []
    if pdef.hasExactSolution():
        sol = pdef.getSolutionPath()
        path = [(sol.getState(i)[0], sol.getState(i)[1]) for i in range(sol.getStateCount())]
    ok = bool(path) and path[0] == tuple(start) and path[-1] == tuple(goal) and all(
        grid.segment_valid(*a, *b) for a, b in zip(path, path[1:])
    )
    length = sum(math.dist(a, b) for a, b in zip(path, path[1:])) if ok else None
    return {
        "success": ok,
        "length": length,
        "smoothness": smoothness(path) if ok else None,
        "time_s": elapsed,
        "motion_checks": calls,
        "status": str(status),
    }


def check_cost(grid: Grid, rng, n=2000):
    """Mean seconds of one Python motion check on random short segments (OMPL's range 5)."""
    segs = []
    while len(segs) < n:
        ax, ay = rng.uniform(0, grid.w - 1), rng.uniform(0, grid.h - 1)
        ang = rng.uniform(0, 2 * math.pi)
        bx, by = ax + 5 * math.cos(ang), ay + 5 * math.sin(ang)
        segs.append((ax, ay, bx, by))
    t0 = time.perf_counter()
    for sgm in segs:
        grid.segment_valid(*sgm)
    return (time.perf_counter() - t0) / n


def stat(v):
    v = [x for x in v if x is not None]
    if not v:
        return None
    m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0
    return (m, sd)


def show(s, scale=1.0, digits=1):
    return "–" if s is None else f"{s[0] * scale:.{digits}f} ± {s[1] * scale:.{digits}f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grids", type=Path, required=True, help="folder of inflated fixture grids (.pgm)")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--time", type=float, default=1.0, help="wall-time budget in seconds")
    ap.add_argument("--out", type=Path, default=ROOT / "docs/results")
    ap.add_argument("--maps", type=int, default=0, help="only the first N problems (smoke test)")
    args = ap.parse_args()
    ou.setLogLevel(ou.LogLevel.LOG_WARN)
    # OMPL seeds its generators once per process: runs are reproducible as a sequence.
    ou.RNG.setSeed(1)
    scenarios = json.loads((ROOT / "fixtures/maps/scenarios.json").read_text())
    if args.maps:
        scenarios = scenarios[: args.maps]
    planners = [("ompl-rrtstar", og.RRTstar), ("ompl-informed-rrtstar", og.InformedRRTstar), ("ompl-bitstar", og.BITstar)]
    budgets = [("iterations", 1000), ("time", args.time)]
    rng = np.random.default_rng(0)
    runs = []
    cost_per_check = []
    total = len(scenarios) * len(planners) * len(budgets) * args.seeds
    done = 0
    for sc in scenarios:
        grid = Grid(read_pgm(args.grids / (sc["map"].replace("/", "_").replace(".png", ".pgm"))))
        cost_per_check.append(check_cost(grid, rng))
        for name, cls in planners:
            for budget in budgets:
                for seed in range(args.seeds):
                    r = plan(grid, sc["start"], sc["goal"], cls, budget, seed)
                    r.update(map=sc["map"], density=sc["density"], planner=name, budget=budget[0], seed=seed)
                    runs.append(r)
                    done += 1
                    print(f"\r{done}/{total} runs", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    check_s = sum(cost_per_check) / len(cost_per_check)
    ours = {}
    tables = ROOT / "docs/results/paper-tables.json"
    if tables.exists():
        for r in json.loads(tables.read_text())["runs"]:
            ours.setdefault((r["density"], r["planner"]), []).append(r)
    lines = [
        "# OMPL side by side (fixture maps)\n",
        "Regenerate: `scripts/ompl-peer.sh` (creates `.venv-ompl` with the PyPI `ompl` package, "
        "writes the inflated grids with `cnrrt inflate`, runs `scripts/ompl_peer.py`; cnrrt's rows "
        "come from `docs/results/paper-tables.json`, made by `cnrrt-bench paper`).\n",
        f"OMPL {getattr(ob, '__version__', '2.0.1')} (PyPI `ompl`), Python {sys.version.split()[0]}; "
        f"{args.seeds} seeds per planner, map and budget; OMPL's range set to η = 5, other settings OMPL's defaults. "
        "The validity rule is cnrrt's (docs/conventions.md), ported to Python with exact rational arithmetic, "
        "as OMPL's state validity checker and motion validator; every returned path is re-checked "
        "and must start and end exactly at start and goal.\n",
        f"**Fairness.** OMPL's validity callback runs in Python: one motion check costs "
        f"{check_s * 1e6:.0f} µs on average here (timed on 2 000 random 5-cell segments per map). "
        "The column *time w/o checks* subtracts motion checks × that cost, an estimate of OMPL's "
        "own planning time with a native checker. cnrrt's checks are native Rust "
        "(0.6 µs for a 224-cell segment, docs/results/README.md).\n",
        "| difficulty | planner | budget | success | length (cells) | smoothness (rad) | time (ms) | time w/o checks (ms) | motion checks |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    json_rows = []
    for dens in ["sparse", "medium", "hard"]:
        for key, rows in sorted(ours.items()):
            if key[0] != dens:
                continue
            succ = sum(r["success"] for r in rows) / len(rows)
            lines.append(
                f"| {dens} | cnrrt {key[1]} | 1000 it | {100 * succ:.0f}% | {show(stat([r['length'] for r in rows]))} | "
                f"{show(stat([r['smoothness'] for r in rows]), 1, 2)} | {show(stat([r['time_s'] for r in rows]), 1e3, 2)} | – | – |"
            )
        for name, _ in planners:
            for budget in budgets:
                rows = [r for r in runs if r["density"] == dens and r["planner"] == name and r["budget"] == budget[0]]
                if not rows:
                    continue
                succ = sum(r["success"] for r in rows) / len(rows)
                own = [max(r["time_s"] - r["motion_checks"] * check_s, 0.0) for r in rows]
                label = "1000 it" if budget[0] == "iterations" else f"{budget[1]} s"
                lines.append(
                    f"| {dens} | {name} | {label} | {100 * succ:.0f}% | {show(stat([r['length'] for r in rows]))} | "
                    f"{show(stat([r['smoothness'] for r in rows]), 1, 2)} | {show(stat([r['time_s'] for r in rows]), 1e3, 1)} | "
                    f"{show(stat(own), 1e3, 1)} | {show(stat([r['motion_checks'] for r in rows]), 1, 0)} |"
                )
                json_rows.append({"density": dens, "planner": name, "budget": label, "success": succ})
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "ompl-peer.md").write_text("\n".join(lines) + "\n")
    (args.out / "ompl-peer.json").write_text(json.dumps({"check_cost_s": check_s, "summary": json_rows, "runs": runs}, indent=1) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
