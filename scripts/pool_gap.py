"""The shipped model's paper-profile gap to the label on two held-out samples pooled, and two
models paired on one sample: reads the gap.json files that `cnrrt-bench gap` writes.

    python3 scripts/pool_gap.py docs/results/gap-wide/gap.json docs/results/octile-walk/gap.json \
        --model fixtures/models/guidance.onnx --model target/models/fifth-model/guidance.onnx \
        --against target/candidates/octile-32/guidance.onnx > docs/results/octile-walk/pooled.md

Each `--model` names the model's column in the file of the same position (the same network
may sit under different paths); `--against` names a model of the last file, compared with
that file's `--model` problem by problem, or `FILE:MODEL`, a model of another run of the same
sample (the same problems and seeds), paired by problem. The gap and its interval are computed as the
benchmark computes them: the mean over the problems of each problem's mean paired difference,
± the half-width of its 95 % interval with the problem as the unit (Student's t).
"""
import argparse
import json
import math
import statistics
import sys
from decimal import ROUND_HALF_UP, Decimal
from fractions import Fraction
from pathlib import Path


def t_975(df: int) -> float:
    """Student's t quantile at 0.975 (Cornish–Fisher expansion; within 1e-3 for df >= 30, and
    every set here has at least 100 problems)."""
    z = 1.959963984540054
    return z + (z**3 + z) / (4 * df) + (5 * z**5 + 16 * z**3 + 3 * z) / (96 * df**2)


def interval(values):
    """The mean of `values` (Fractions) in points, exactly, and the 95 % half-width."""
    n = len(values)
    mean = sum(values, Fraction(0)) / n * 100
    floats = [float(v) for v in values]
    half = t_975(n - 1) * statistics.stdev(floats) / math.sqrt(n) if n > 1 else float("nan")
    return mean, 100 * half


def points(x: Fraction) -> str:
    """A signed figure to one decimal, halves away from zero, from the exact mean (the
    benchmark rounds its floating-point mean, so an exact tie such as -4.55 may read -4.5 or
    -4.6 there); zero reads +0.0, as there."""
    d = (Decimal(x.numerator) / Decimal(x.denominator)).quantize(Decimal("0.1"), ROUND_HALF_UP)
    return "+0.0" if d == 0 else f"{d:+}"


def set_of(problem, name):
    """Whether a problem belongs to the table's row: its set, or for the city rows its city."""
    if name.startswith("city-crop ("):
        city = name[len("city-crop ("):-1]
        return problem["set"] == "city-crop" and f"/{city}/" in problem["problem"]
    return problem["set"] == name


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("files", nargs="+", type=Path)
    ap.add_argument("--model", action="append", required=True)
    ap.add_argument("--against", default=None)
    args = ap.parse_args()
    if len(args.model) != len(args.files):
        sys.exit(f"{len(args.files)} files and {len(args.model)} --model: give one per file")
    runs = []
    for path, model in zip(args.files, args.model):
        d = json.loads(path.read_text())
        if model not in d["models"]:
            sys.exit(f"{path}: no model {model}; it has {', '.join(d['models'])}")
        runs.append((path, d, d["models"].index(model)))
    last_path, last, last_k = runs[-1]
    against = None
    if args.against:
        # FILE:MODEL (another run of the same sample) or MODEL (a column of the last file).
        other_path, _, other_model = args.against.rpartition(":")
        other = json.loads(Path(other_path).read_text()) if other_path else last
        if other_model not in other["models"]:
            sys.exit(f"{other_path or last_path}: no model {other_model}")
        k = other["models"].index(other_model)
        by_name = {p["problem"]: p for p in other["problems"]}
        if set(by_name) != {p["problem"] for p in last["problems"]} or other["seeds"] != last["seeds"]:
            sys.exit(f"{other_path}: not a run of the same problems and seeds as {last_path}")
        against = (by_name, k)
    rows = [s["set"] for s in last["sets"]]
    samples = ", ".join(f"`{p}` (seeds {d['first_seed']}–{d['first_seed'] + d['maps_per_set'] - 1}, {d['seeds']} seeds a problem)" for p, d, _ in runs)
    print("# Held-out samples pooled\n" if len(runs) > 1 else "# One held-out sample, two runs paired\n")
    print(f"Regenerate: `python3 scripts/pool_gap.py {' '.join(str(f) for f in args.files)} "
          + " ".join(f"--model {m}" for m in args.model)
          + (f" --against {args.against}" if args.against else "") + "`\n")
    print(f"Convex-Neural RRT* under the paper profile, with the model's waypoint region against the LTA* label, on {samples}. "
          + ("The pooled gap is the mean over every problem of the samples; waypoint recall the share of all their LTA* waypoints the region covers."
             if len(runs) > 1 else "The gap is the mean over its problems; waypoint recall the share of its LTA* waypoints the region covers."))
    if against is not None:
        print(f"The last columns pair `{args.against}` with `{args.model[-1]}` on the problems and seeds of `{last_path}` alone: "
              "the mean over the problems of the difference of their successes, ± its 95 % interval.")
    print()
    head = "| set | problems | waypoint recall | paper gap (points) | ± (95 %) |"
    rule = "|---|---|---|---|---|"
    if against is not None:
        head += " the other model − this one (points) | ± (95 %) |"
        rule += "---|---|"
    print(head)
    print(rule)
    for name in rows:
        problems = [(p, k) for _, d, k in runs for p in d["problems"] if set_of(p, name)]
        if not problems:
            continue
        gaps = [Fraction(p["models"][k]["successes"] - p["label_successes"], p["seeds"]) for p, k in problems]
        covered = sum(p["models"][k]["covered"] for p, k in problems)
        waypoints = sum(p["waypoints"] for p, _ in problems)
        gap, half = interval(gaps)
        line = f"| {name} | {len(problems)} | {covered / waypoints:.3f} | {points(gap)} | {half:.1f} |"
        if against is not None:
            by_name, k = against
            diff = [Fraction(by_name[p["problem"]]["models"][k]["successes"] - p["models"][last_k]["successes"], p["seeds"])
                    for p in last["problems"] if set_of(p, name)]
            d, h = interval(diff)
            line += f" {points(d)} | {h:.1f} |"
        print(line)


if __name__ == "__main__":
    main()
