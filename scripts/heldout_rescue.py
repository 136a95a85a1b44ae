#!/usr/bin/env python3
"""Convex-Neural RRT*'s rescue on held-out maps (generator seeds 5001-5010 per density, never
used for training (dataset seeds 10000+) or for choosing the rescue settings (the fixtures,
seeds 101-306)), 10 planner seeds each, shortcutting on. Writes
docs/results/tuned/heldout-rescue.md.

Usage: cargo build --release -p cnrrt-cli && python3 scripts/heldout_rescue.py
"""
import json
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BIN = str(ROOT / "target/release/cnrrt")
WORK = ROOT / "target/heldout"
SETS = {
    "no rescue (paper)": [],
    "uniform rescue after 100, share 0.5": ["--rescue-after", "100"],
    "path-region rescue after 50, share 0.5": ["--rescue-after", "50", "--rescue-region", "path-region"],
}


def run(args):
    out = subprocess.run([BIN, *args], capture_output=True, text=True, check=True)
    return json.loads(out.stdout) if out.stdout.strip().startswith("{") else None


def main():
    WORK.mkdir(parents=True, exist_ok=True)
    rows = []
    for density in ["sparse", "medium", "hard"]:
        problems = []
        for seed in range(5001, 5011):
            png, js = WORK / f"{density}{seed}.png", WORK / f"{density}{seed}.json"
            run(["generate", "--density", density, "--seed", str(seed), "--out", str(png),
                 "--scenario", str(js)])
            e = json.loads(js.read_text())[0]
            base = ["plan", "--map", str(png), "--start", "%g,%g" % tuple(e["start"]),
                    "--goal", "%g,%g" % tuple(e["goal"]), "--margin", str(e["margin"]), "--json",
                    # The paper profile with the rescue switched: the CLI's default is practical.
                    "--profile", "paper"]
            problems.append((base, run(base + ["--planner", "lta-star"])["length"]))
        for name, flags in SETS.items():
            ok, n, excess = 0, 0, []
            for base, optimum in problems:
                for seed in range(10):
                    v = run(base + ["--planner", "convex-neural-rrt-star", "--seed", str(seed),
                                    "--shortcut", *flags])
                    n += 1
                    if v["success"]:
                        ok += 1
                        excess.append(v["length"] / optimum - 1)
            mean = 100 * sum(excess) / max(1, len(excess))
            rows.append(f"| {density} | {name} | {ok}/{n} | {mean:+.2f} % |")
            print(rows[-1], flush=True)
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT,
                            capture_output=True, text=True).stdout.strip()
    md = ["# Convex-Neural RRT*'s rescue on held-out maps", "",
          "Command: `cargo build --release -p cnrrt-cli && python3 scripts/heldout_rescue.py`", "",
          f"Commit {commit}. 10 generated maps per density (generator seeds 5001–5010, margin 2, "
          "the generator's start and goal), 10 planner seeds each, the shipped model, paper "
          "parameters plus shortcutting. These maps were used neither for training nor for "
          "choosing the rescue settings (chosen on the fixture maps, docs/decisions.md).", "",
          "| density | rescue | success | length over LTA* (successful runs) |",
          "|---|---|---|---|", *rows, ""]
    (ROOT / "docs/results/tuned/heldout-rescue.md").write_text("\n".join(md))


if __name__ == "__main__":
    main()
