"""Checks that train.py's corner rule (`corner_cells`, used by `--corner-weight`) finds exactly
the convex corners the Rust library finds (cnrrt-corners, through the Python package):

    .venv/bin/python training/check_corners.py --data target/dataset [--samples 200]

For each sample the planning grid is the input's occupied channel; the Rust corners are those
of that grid with margin 0 (no further inflation). Exits non-zero on the first difference.
"""

import argparse
import sys
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
import cnrrt  # noqa: E402
from cnrrt_train.data import Dataset  # noqa: E402
from train import corner_cells  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", type=Path, default=Path("target/dataset"))
    ap.add_argument("--samples", type=int, default=200)
    args = ap.parse_args()
    data = Dataset(args.data)
    rng = np.random.default_rng(0)
    picked = rng.choice(len(data.samples), size=min(args.samples, len(data.samples)), replace=False)
    corners = 0
    for i in picked:
        x = torch.from_numpy(data.encode(int(i))[None])
        ours = corner_cells(x)[0, 0].numpy()
        grid = x[0, 1].numpy() > 0.5
        theirs = np.zeros_like(ours)
        xy = cnrrt.Map(grid, 0.0, preparation="light").corners
        theirs[xy[:, 1], xy[:, 0]] = True
        if not np.array_equal(ours, theirs):
            print(f"sample {i}: {int((ours != theirs).sum())} cells differ", file=sys.stderr)
            return 1
        corners += int(theirs.sum())
    print(f"{len(picked)} samples, {corners} corners: the training rule equals cnrrt-corners")
    return 0


if __name__ == "__main__":
    sys.exit(main())
