"""Checks scripts/street_maps.py: a seed gives the same map on every call and another seed
another map; a written map reads back, through the library's own reader, as the grid drawn;
the maps are street maps (neither empty nor solid, and over 90 % of the free cells, courtyards
counted, one street network); bad arguments are refused with a message. Needs numpy, scipy and
the cnrrt package (README); exits non-zero on a mismatch.

    .venv/bin/python scripts/check_street_maps.py
"""

import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy import ndimage

import cnrrt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from street_maps import draw_map, write_map  # noqa: E402


def main():
    a = draw_map(5, 256)
    assert np.array_equal(a, draw_map(5, 256)), "seed 5 gave two maps"
    assert not np.array_equal(a, draw_map(6, 256)), "seeds 5 and 6 gave one map"
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "streets.map")
        write_map(path, a)
        assert np.array_equal(cnrrt.load_map(path), a), "the written map reads back otherwise"
        script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "street_maps.py")
        for bad in (["--maps", "0"], ["--size", "100"]):
            run = subprocess.run([sys.executable, script, "--out", folder, "--seed", "1", *bad],
                                 capture_output=True, text=True)
            assert run.returncode != 0 and "expected at least" in run.stderr, (bad, run.stderr)
    for seed in range(20, 26):
        grid = draw_map(seed, 512)
        share = grid.mean()
        assert 0.1 < share < 0.5, f"seed {seed}: {share:.3f} of the cells occupied"
        labels, _ = ndimage.label(~grid)  # 4-connected free components
        sizes = np.bincount(labels.ravel())[1:]
        largest = sizes.max() / sizes.sum()
        assert largest > 0.9, f"seed {seed}: the largest free component holds {largest:.3f}"
    print("street_maps.py: all checks passed")


if __name__ == "__main__":
    main()
