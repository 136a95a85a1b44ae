"""The city-crop queries the octile probes draw (scripts/walk_band_probe.py,
scripts/octile_gate_probe.py): 224 x 224 crops of Boston_0_256 and Paris_0_256 in turn (the
held-out cities; other cities when named) at offsets from numpy's generator seeded `seed`,
margin 2, one query each between two random free cells at least 100 apart that LTA* joins
with at least one waypoint.
"""
import math

import numpy as np
import cnrrt

CITIES = ("Boston", "Paris")  # the queries alternate them, in this order


def city_map_path(name: str) -> str:
    """The map file of `name`: a Moving AI city with a `{name}_0_256.map` in
    fixtures/movingai, or any `.map` file given by its path (scripts/street_maps.py's)."""
    return name if name.endswith(".map") else f"fixtures/movingai/{name}_0_256.map"


def city_crop_queries(seed: int, count: int, names=CITIES):
    """Yields `count` tuples (prepared map, start, goal, LTA* labels), the crops taken from
    `names` (see `city_map_path`) in turn."""
    rng = np.random.default_rng(seed)
    cities = [cnrrt.load_map(city_map_path(c)) for c in names]
    done = 0
    while done < count:
        city = cities[done % len(cities)]
        r0, c0 = rng.integers(0, city.shape[0] - 224 + 1, 2)
        m = cnrrt.Map(city[r0:r0 + 224, c0:c0 + 224], 2.0)
        query = draw_query(m, rng, 100)
        if query is None:
            continue
        done += 1
        yield (m, *query)


def draw_query(m, rng, min_distance: float):
    """(start, goal, LTA* labels) between two random free cells of the prepared map `m` at
    least `min_distance` apart that LTA* joins with at least one waypoint, or None when the
    one pair drawn from `rng` is not such a pair."""
    ys, xs = np.nonzero(~m.planning)
    i, j = rng.integers(0, len(xs), 2)
    s, g = (int(xs[i]), int(ys[i])), (int(xs[j]), int(ys[j]))
    if math.dist(s, g) < min_distance:
        return None
    labels = m.lta_star(s, g)
    if not labels.success or len(labels.waypoints) == 0:
        return None
    return s, g, labels
