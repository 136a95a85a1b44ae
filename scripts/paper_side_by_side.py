"""The paper's Tables 1-3 next to ours, per difficulty (docs/results/paper-side-by-side.md).

Reads docs/results/paper-reported.csv (the paper's per-map means, transcribed from its
Tables 1-3; see the header of the output) and docs/results/paper-tables.csv (ours, written by
`cargo run --release -p cnrrt-bench -- paper`). The paper's maps are not public, so the
comparison is by difficulty: the mean over its six maps of each per-map mean, against our
per-difficulty summary of the six fixture maps of that difficulty.

Run: python3 scripts/paper_side_by_side.py
"""
import csv
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "docs/results"
PLANNERS = [
    "rrt-star",
    "neural-rrt-star",
    "neural-informed-rrt-star",
    "convex-neural-rrt-star",
    "lta-star",
]
DIFFICULTIES = [("sparse", "Table 1, Easy"), ("medium", "Table 2, Medium"), ("hard", "Table 3, Hard")]


def paper_means():
    rows = list(csv.DictReader((RESULTS / "paper-reported.csv").open()))
    out = {}
    for d, _ in DIFFICULTIES:
        for p in PLANNERS:
            mine = [r for r in rows if r["difficulty"] == d and r["planner"] == p]
            mean = lambda k: sum(float(r[k]) for r in mine) / len(mine)
            out[d, p] = {
                "maps": len(mine),
                "length": mean("length_mean"),
                "time_ms": 1e3 * mean("time_s_mean"),
                "smoothness": mean("smoothness_mean"),
                "success": mean("success_percent"),
            }
    return out


def our_means():
    rows = list(csv.DictReader((RESULTS / "paper-tables.csv").open()))
    out = {}
    for r in rows:
        if r["scope"] in {d for d, _ in DIFFICULTIES}:
            num = lambda k: float(r[k]) if r[k] else None
            out[r["scope"], r["planner"]] = {
                "length": num("length_mean"),
                "time_ms": 1e3 * num("time_s_mean"),
                "planning_ms": 1e3 * num("planning_s_mean"),
                "smoothness": num("smoothness_mean"),
                "success": 100.0 * float(r["success_rate"]),
            }
    return out


def show(v, digits):
    return "–" if v is None else f"{v:.{digits}f}"


def main():
    paper, ours = paper_means(), our_means()
    md = [
        "# The paper's Tables 1–3 next to ours, by difficulty",
        "",
        "Regenerate: `python3 scripts/paper_side_by_side.py` (after "
        "`cargo run --release -p cnrrt-bench -- paper`).",
        "",
        "The paper's numbers are its per-map means (Tables 1–3 of *Convex-Neural RRT\\**, "
        "transcribed into `paper-reported.csv`), averaged over its six maps per difficulty; ours "
        "are `paper-tables.csv`'s per-difficulty means over the six fixture maps of that "
        "difficulty, 10 seeds each, the paper's configuration. The maps differ (the paper's are "
        "not public), so only the pattern is comparable. The paper's times are in seconds of "
        "Python and exclude inference; ours are milliseconds of Rust, given both whole (model "
        "inference included) and as planning alone, which is the like-for-like figure. Lengths "
        "are in cells here and metres in the paper (one cell a metre). Length and smoothness are "
        "over successful runs.",
        "",
        "The paper's own numbering is inconsistent: its text calls \"Hard Map 1\" the map whose "
        "RRT* path is 235.97 against 182.12, which its Table 3 lists as map 2, and its \"Hard Map "
        "3\" with 90 % success is the table's map 4 (the text's map *k* is the table's map *k* + 1).",
        "",
    ]
    for d, title in DIFFICULTIES:
        md += [
            f"## {d} ({title})",
            "",
            "| planner | length: paper | length: ours | time: paper (s, no inference) | time: ours, planning (ms) | time: ours, whole (ms) | smoothness: paper | smoothness: ours | success: paper | success: ours |",
            "|---|---|---|---|---|---|---|---|---|---|",
        ]
        for p in PLANNERS:
            a, b = paper[d, p], ours.get((d, p), {})
            md.append(
                f"| {p} | {a['length']:.1f} | {show(b.get('length'), 1)} | {a['time_ms'] / 1e3:.3f} | "
                f"{show(b.get('planning_ms'), 2)} | {show(b.get('time_ms'), 2)} | {a['smoothness']:.2f} | "
                f"{show(b.get('smoothness'), 2)} | {a['success']:.1f}% | {show(b.get('success'), 1)}% |"
            )
        md.append("")
    md += ["## Relative figures (what the maps' sizes cancel out of)", ""]
    md += [
        "| difficulty | CN-RRT* length / RRT*: paper | ours | CN-RRT* length / NI-RRT*: paper | ours | RRT* time / CN-RRT* planning time: paper | ours |",
        "|---|---|---|---|---|---|---|",
    ]
    for d, _ in DIFFICULTIES:
        pr = lambda p, k: paper[d, p][k]
        ou = lambda p, k: ours.get((d, p), {}).get(k)
        ratio = lambda a, b: None if a is None or b is None or b == 0 else a / b
        md.append(
            f"| {d} | {show(ratio(pr('convex-neural-rrt-star', 'length'), pr('rrt-star', 'length')), 3)} | "
            f"{show(ratio(ou('convex-neural-rrt-star', 'length'), ou('rrt-star', 'length')), 3)} | "
            f"{show(ratio(pr('convex-neural-rrt-star', 'length'), pr('neural-informed-rrt-star', 'length')), 3)} | "
            f"{show(ratio(ou('convex-neural-rrt-star', 'length'), ou('neural-informed-rrt-star', 'length')), 3)} | "
            f"{show(ratio(pr('rrt-star', 'time_ms'), pr('convex-neural-rrt-star', 'time_ms')), 1)}× | "
            f"{show(ratio(ou('rrt-star', 'time_ms'), ou('convex-neural-rrt-star', 'planning_ms')), 1)}× |"
        )
    (RESULTS / "paper-side-by-side.md").write_text("\n".join(md) + "\n")
    print("wrote docs/results/paper-side-by-side.md")


if __name__ == "__main__":
    main()
