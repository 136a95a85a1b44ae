"""Where the shipped model's predicted corners lie on the walk channel, against the LTA*
waypoints: would gating the waypoint region by the walk (a detour of at most 16 or 48 steps,
walk byte >= 128 or >= 64) cut its extra corners? docs/decisions.md ("A lower learning rate
for the last epochs") quotes the table this prints.

    .venv/bin/python scripts/region_walk_probe.py      (after `cargo build --release -p cnrrt-cli`)

Maps: `cnrrt generate` at medium and hard density, seeds 91001-91010 (used nowhere else), one
query each (its scenario), margin as generated; Convex-Neural RRT* in the paper profile, seed 0.
Its region is the thresholded waypoint mask itself (the corner radius is 0 by default), so a
corner inside it is a predicted corner.
"""
import subprocess
from pathlib import Path
import json

import numpy as np
import cnrrt

out = Path("target/region-probe")
out.mkdir(parents=True, exist_ok=True)
model = cnrrt.Model()
print("| density | maps | predicted corners | of them walk byte < 128 / < 64 | LTA* waypoints | of them walk byte < 128 / < 64 | paper successes |")
print("|---|---|---|---|---|---|---|")
for density in ("medium", "hard"):
    predicted = gated_128 = gated_64 = waypoints = lost_128 = lost_64 = successes = 0
    seeds = range(91001, 91011)
    for seed in seeds:
        png, scen = out / f"{density}-{seed}.png", out / f"{density}-{seed}.json"
        subprocess.run(["target/release/cnrrt", "generate", "--density", density, "--seed", str(seed),
                        "--out", str(png), "--scenario", str(scen)], check=True, stdout=subprocess.DEVNULL)
        sc = json.loads(scen.read_text())[0]
        m = cnrrt.Map(str(png), sc["margin"])
        r = m.plan(sc["start"], sc["goal"], "convex-neural-rrt-star", 0, profile="paper", model=model)
        labels = m.lta_star(sc["start"], sc["goal"])
        walk = m.encode(sc["start"], sc["goal"], walk=True)[3] * 255  # the channel's bytes
        x, y = m.corners[:, 0], m.corners[:, 1]
        inside = r.region[y, x]
        corner_walk = walk[y, x]
        wp = labels.waypoints.astype(int)
        waypoint_walk = walk[wp[:, 1], wp[:, 0]] if len(wp) else np.zeros(0)
        predicted += int(inside.sum())
        gated_128 += int((inside & (corner_walk < 127.5)).sum())
        gated_64 += int((inside & (corner_walk < 63.5)).sum())
        waypoints += len(wp)
        lost_128 += int((waypoint_walk < 127.5).sum())
        lost_64 += int((waypoint_walk < 63.5).sum())
        successes += int(r.success)
    print(f"| {density} | {len(seeds)} | {predicted} | {gated_128} / {gated_64} | {waypoints} | {lost_128} / {lost_64} | {successes} |")
