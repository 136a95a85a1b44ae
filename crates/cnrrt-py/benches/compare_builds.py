#!/usr/bin/env python3
"""Part (g) of the overhead benchmark run with two builds of the extension in turn, as
scripts/python_builds.sh leaves it: one table of the rounds' medians per build, and how often
the second build's figure is lower in the same round.

    python crates/cnrrt-py/benches/compare_builds.py DIR ROUNDS [BUILD ...]

DIR holds `<build>-<round>.md`, each the markdown `bench_overhead.py --skip a,b,c,d,e,f`
wrote with that build loaded (the first build is the reference; default: release wheel).
This is a benchmark's summary, not a test: it asserts nothing about time.
"""

from __future__ import annotations

import statistics
import sys
from pathlib import Path
from typing import Dict, List

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_overhead import FLOOR_MODEL_CALL, FLOOR_MODEL_OVERHEAD, FLOOR_STRETCH, floor_row  # noqa: E402

# The rows compared, as part (g) names them, and how this summary names them.
ROWS = {
    floor_row("tiny", "busy"): f"tiny `Map.plan` overhead after a {FLOOR_STRETCH * 1e3:g} ms busy loop",
    floor_row("width", "busy"): f"`Map.width` after a {FLOOR_STRETCH * 1e3:g} ms busy loop",
    floor_row("tiny", "warm"): "tiny `Map.plan` overhead after itself",
    FLOOR_MODEL_OVERHEAD: "model-guided `Map.plan` overhead (hard/map1, practical)",
    FLOOR_MODEL_CALL: "that plan's Rust call",
}


def part_g(path: Path) -> Dict[str, float]:
    """The medians of part (g)'s rows in one file, by row name."""
    out: Dict[str, float] = {}
    for line in path.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 2 and cells[0] in ROWS:
            out[cells[0]] = float(cells[1])
    missing = [r for r in ROWS if r not in out]
    if missing:
        sys.exit(f"error: {path} lacks part (g)'s rows {missing}; run bench_overhead.py without skipping g")
    return out


def parameter(path: Path, name: str) -> str:
    """A line of the file's parameter table (`extension`: which build the run loaded)."""
    for line in path.read_text().splitlines():
        if line.startswith(f"| {name} |"):
            return line.split("|")[2].strip()
    return "unknown"


def main() -> int:
    if len(sys.argv) < 3 or not sys.argv[2].isdigit() or int(sys.argv[2]) < 1:
        sys.exit("usage: " + __doc__.split("\n\n")[1].strip() + " (ROUNDS a whole number, 1 or more)")
    folder, rounds = Path(sys.argv[1]), int(sys.argv[2])
    builds = sys.argv[3:] or ["release", "wheel"]
    runs: Dict[str, List[Dict[str, float]]] = {
        b: [part_g(folder / f"{b}-{r}.md") for r in range(1, rounds + 1)] for b in builds
    }
    ref = builds[0]
    lines = [
        "## The Python call's overhead by build of the extension",
        "",
        f"Command: `scripts/python_builds.sh {rounds}` (builds both wheels, then runs part (g) of "
        "`crates/cnrrt-py/benches/bench_overhead.py` with each in turn, "
        f"{rounds} rounds; this table: `crates/cnrrt-py/benches/compare_builds.py`).",
        "",
        "| build | extension (first round) |",
        "|---|---|",
    ]
    lines += [f"| {b} | {parameter(folder / f'{b}-1.md', 'extension')} |" for b in builds]
    header = ["what"] + [f"{b}: median of rounds (us)" for b in builds]
    header += [f"{b} lower than {ref} (rounds)" for b in builds[1:]]
    header += [f"{b} minus {ref}, median of rounds (us)" for b in builds[1:]]
    lines += ["", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row, label in ROWS.items():
        cells = [label] + [f"{statistics.median(run[row] for run in runs[b]):.2f}" for b in builds]
        for b in builds[1:]:
            lower = sum(o[row] < r[row] for o, r in zip(runs[b], runs[ref]))
            cells.append(f"{lower} of {rounds}")
        for b in builds[1:]:
            cells.append(f"{statistics.median(o[row] - r[row] for o, r in zip(runs[b], runs[ref])):+.2f}")
        lines.append("| " + " | ".join(cells) + " |")
    lines += [
        "",
        "Each round runs the builds one after the other, one process each, so the figures of a round "
        "share the machine's state of that minute (scripts/python_builds.sh alternates which build goes "
        "first, so that an order effect cancels); the medians within a round are over part (g)'s "
        f"{parameter(folder / f'{ref}-1.md', 'rounds (g)')} repetitions.",
    ]
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
