"""What gating the shipped model's waypoint region by a walk channel would cut on city crops:
predicted corners, and covered LTA* waypoints lost, below each walk byte, for the 4-connected
and the octile walk. docs/decisions.md ("Gating the region by the octile walk") quotes what
it prints; the gates of `cnrrt-bench gap --octile-gate` were chosen from it.

    .venv/bin/python scripts/octile_gate_probe.py > docs/results/octile-walk/gate-probe.md
                                                        (about 30 s)

The queries of scripts/city_queries.py from seed 97501 (used nowhere else); the region of
Convex-Neural RRT* in the paper profile, seed 0.
"""
import numpy as np
import cnrrt

from city_queries import city_crop_queries

GATES = (255, 200, 128, 64)


def main():
    model = cnrrt.Model()
    predicted = in_label = waypoints = covered = 0
    cut = {(walk, gate): [0, 0] for walk in ("4-connected", "octile") for gate in GATES}
    queries = 40
    for m, s, g, labels in city_crop_queries(97501, queries):
        region = m.plan(s, g, "convex-neural-rrt-star", 0, profile="paper", model=model).region
        x = m.encode(s, g, octile=True)
        walks = {"4-connected": np.rint(x[3] * 255), "octile": np.rint(x[4] * 255)}
        cx, cy = m.corners[:, 0], m.corners[:, 1]
        inside = region[cy, cx]
        wp = np.rint(labels.waypoints).astype(int)
        covered_wp = region[wp[:, 1], wp[:, 0]]
        covered += int(covered_wp.sum())
        predicted += int(inside.sum())
        in_label += int(labels.waypoint_mask[cy, cx].astype(bool).sum())
        waypoints += len(wp)
        for (walk, gate), counts in cut.items():
            counts[0] += int((inside & (walks[walk][cy, cx] < gate)).sum())
            counts[1] += int((covered_wp & (walks[walk][wp[:, 1], wp[:, 0]] < gate)).sum())
    print("# Gating the waypoint region by a walk channel, on city crops\n")
    print("Regenerate: `.venv/bin/python scripts/octile_gate_probe.py` (the script's docstring says what it measures).\n")
    print(f"{queries} queries on 224 x 224 crops of Boston_0_256 and Paris_0_256 (numpy seed 97501): {predicted} corners in the shipped model's region, "
          f"{in_label} in the label's, {waypoints} LTA* waypoints of which the region covers {covered}. A gate clears the region where the walk's byte is below it; "
          "it cuts the predicted corners there and loses the covered waypoints there.\n")
    print("| walk | gate (byte below) | predicted corners cut | covered waypoints lost |")
    print("|---|---|---|---|")
    for (walk, gate), (c, lost) in cut.items():
        print(f"| {walk} | {gate} | {c} | {lost} |")


if __name__ == "__main__":
    main()
