#!/usr/bin/env python3
"""Peak memory of one plan, measured by the operating system (GNU time's maximum resident set
size, from getrusage), written to docs/results/memory.md.

Usage: cargo build --release -p cnrrt-cli && python3 scripts/memory.py [--data DIR]

Each figure is a fresh `cnrrt plan` process: the binary, the map, its inflation, corners and
the planner's tree. The learned planners get their predicted region as a mask file (`--mask`),
so the model is excluded; one row per learned planner also runs the shipped model, for the
model's own share. The 224x224 map is fixtures/maps/hard/map1.png; the 1024x1024 map is
Berlin_0_1024 from the Moving AI street set (margin 0, the longest scenario).
"""
import argparse
import json
import os
import struct
import subprocess
import sys
import zlib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BIN = ROOT / "target/release/cnrrt"
PLANNERS = ["rrt-star", "informed-rrt-star", "neural-rrt-star", "neural-informed-rrt-star",
            "convex-neural-rrt-star", "lta-star"]
LEARNED = {"neural-rrt-star", "neural-informed-rrt-star", "convex-neural-rrt-star"}


def png_mask(width, height, on):
    """A greyscale PNG: 255 where on(row, col), else 0."""
    rows = b"".join(b"\x00" + bytes(255 if on(r, c) else 0 for c in range(width))
                    for r in range(height))

    def chunk(tag, data):
        return (struct.pack(">I", len(data)) + tag + data
                + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows, 6)) + chunk(b"IEND", b""))


def band(width, height, start, goal, half_width=4.0):
    """Cells within half_width of the start-goal segment: a crude predicted region."""
    (sx, sy), (gx, gy) = start, goal
    dx, dy = gx - sx, gy - sy
    n2 = dx * dx + dy * dy or 1.0

    def on(r, c):
        t = max(0.0, min(1.0, ((c - sx) * dx + (r - sy) * dy) / n2))
        px, py = sx + t * dx - c, sy + t * dy - r
        return px * px + py * py <= half_width * half_width
    return png_mask(width, height, on)


def peak_kib(args):
    """Maximum resident set size of one run, in KiB, and the run's JSON output."""
    out = subprocess.run(["/usr/bin/time", "-f", "%M", str(BIN), *args],
                         capture_output=True, text=True, check=False)
    if out.returncode != 0:
        sys.exit(f"{' '.join(args)}: {out.stderr.strip()}")
    lines = out.stderr.strip().splitlines()
    result = json.loads(out.stdout) if out.stdout.strip().startswith("{") else None
    return int(lines[-1]), result


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", default=str(ROOT / "fixtures/movingai"))
    ap.add_argument("--out", default=str(ROOT / "docs/results/memory.md"))
    a = ap.parse_args()
    work = ROOT / "target/memory"
    work.mkdir(parents=True, exist_ok=True)
    cases = [("224x224 (fixtures hard/map1, margin 2)", str(ROOT / "fixtures/maps/hard/map1.png"),
              224, 224, (82, 26), (206, 116), "2")]
    berlin = Path(a.data) / "Berlin_0_1024.map"
    if berlin.exists():
        scen = (Path(a.data) / "Berlin_0_1024.map.scen").read_text().splitlines()[1:]
        last = max(scen, key=lambda l: float(l.split("\t")[8])).split("\t")
        cases.append(("1024x1024 (Moving AI Berlin_0_1024, margin 0)", str(berlin), 1024, 1024,
                      (int(last[4]), int(last[5])), (int(last[6]), int(last[7])), "0"))
    rows = []
    for name, map_file, w, h, start, goal, margin in cases:
        mask = work / f"mask-{w}.png"
        mask.write_bytes(band(w, h, start, goal))
        base = ["--map", map_file, "--margin", margin]
        info, _ = peak_kib(["info", *base])
        rows.append((name, "`cnrrt info` (binary + map load, no plan)", info, None))
        for planner in PLANNERS:
            args = ["plan", *base, "--profile", "paper", "--start", f"{start[0]},{start[1]}",
                    "--goal", f"{goal[0]},{goal[1]}", "--planner", planner, "--json"]
            if planner in LEARNED:
                kib, res = peak_kib([*args, "--mask", str(mask)])
                rows.append((name, f"{planner} (mask given: model excluded)", kib, res))
            else:
                kib, res = peak_kib(args)
                rows.append((name, planner, kib, res))
        args = ["plan", *base, "--profile", "paper", "--start", f"{start[0]},{start[1]}", "--goal",
                f"{goal[0]},{goal[1]}", "--planner", "rrt-star", "--iterations", "20000", "--json"]
        kib, res = peak_kib(args)
        rows.append((name, "rrt-star, 20 000 iterations (a 20x larger tree)", kib, res))
        for planner in ["convex-neural-rrt-star"]:
            args = ["plan", *base, "--profile", "paper", "--start", f"{start[0]},{start[1]}",
                    "--goal", f"{goal[0]},{goal[1]}", "--planner", planner, "--json"]
            kib, res = peak_kib(args)
            rows.append((name, f"{planner} with the shipped model (model included)", kib, res))
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT,
                            capture_output=True, text=True).stdout.strip()
    md = ["# Peak memory of one plan", "",
          "Command: `cargo build --release -p cnrrt-cli && python3 scripts/memory.py`", "",
          f"Commit {commit}; release build; each row a fresh `cnrrt plan` process, paper settings "
          "(1 000 iterations, η = 5); peak = maximum resident set size from the operating system "
          "(`/usr/bin/time -f %M`, getrusage), so it includes the binary's own pages and the "
          "loaded map.", "",
          "| map | run | peak RSS | success | length |", "|---|---|---|---|---|"]
    for name, what, kib, res in rows:
        ok = "" if res is None else str(res["success"]).lower()
        length = "" if res is None or res["length"] is None else f"{res['length']:.1f}"
        md.append(f"| {name} | {what} | {kib / 1024:.1f} MiB | {ok} | {length} |")
    md.append("")
    Path(a.out).write_text("\n".join(md))
    print("\n".join(md))


if __name__ == "__main__":
    main()
