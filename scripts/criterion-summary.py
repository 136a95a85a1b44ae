#!/usr/bin/env python3
"""Medians of criterion benchmarks, and their median and 95th percentile across a group.

Usage: scripts/criterion-summary.py GROUP [GROUP ...]
Reads target/criterion/<GROUP>/**/new/estimates.json (written by `cargo bench`).
"""
import json
import pathlib
import sys


def percentile(sorted_values, q):
    """Linear interpolation between closest ranks (numpy's default)."""
    k = (len(sorted_values) - 1) * q
    lo, hi = int(k), min(int(k) + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (sorted_values[hi] - sorted_values[lo]) * (k - lo)


for group in sys.argv[1:]:
    root = pathlib.Path("target/criterion") / group
    rows = []
    for f in sorted(root.rglob("new/estimates.json")):
        name = str(f.parent.parent.relative_to(root))
        rows.append((name, json.loads(f.read_text())["median"]["point_estimate"] / 1e6))
    if not rows:
        print(f"{group}: no results; run cargo bench first")
        continue
    for name, ms in rows:
        print(f"{group}/{name}: median {ms:.3f} ms")
    values = sorted(ms for _, ms in rows)
    print(f"{group}: {len(values)} benchmarks, median of medians {percentile(values, 0.5):.3f} ms, "
          f"95th percentile {percentile(values, 0.95):.3f} ms")
