"""Reads the dataset `cnrrt dataset` writes (docs/dataset.md) and builds the input tensors.

The input encoding is rebuilt here from `maps.npy` and `samples.npy` and asserted equal to the
Rust encoding in `encoding_check.npy`, so training and the Rust predictor see the same tensors.
"""

import json
from pathlib import Path

import numpy as np
import torch

# Start/goal discs: cells whose centre is within this distance of start or goal (Rust:
# cnrrt_dataset::encoding::ENDPOINT_RADIUS).
ENDPOINT_RADIUS = 3.0


def random_symmetry(x: np.ndarray, y: np.ndarray, rng: np.random.Generator):
    """The input and target planes `(C, H, W)` in the same random one of the 8 square
    symmetries (a quarter-turn count, then a flip, drawn from `rng` in that order)."""
    k, flip = int(rng.integers(4)), bool(rng.integers(2))
    x, y = np.rot90(x, k, axes=(1, 2)), np.rot90(y, k, axes=(1, 2))
    if flip:
        x, y = x[:, :, ::-1], y[:, :, ::-1]
    return x, y


class Dataset:
    """`channels` is 3 (the plain encoding), 4 (and the walk channel of `walks.npy`, which
    the Rust writer computes: cnrrt_dataset::walk_channel) or 5 (and the octile walk channel
    of `octile_walks.npy`: cnrrt_dataset::octile_walk_channel)."""

    def __init__(self, root: Path, channels: int = 3):
        root = Path(root)
        if channels not in (3, 4, 5):
            raise ValueError(f"{channels} input channels: expected 3, 4 or 5")
        self.channels = channels
        self.walks = []
        for name in ("walks.npy", "octile_walks.npy")[: channels - 3]:
            walks = root / name
            if not walks.exists():
                raise FileNotFoundError(f"{walks}: {channels} input channels need a dataset written by a cnrrt that writes {name}")
            self.walks.append(np.load(walks, mmap_mode="r"))  # (samples, H, W) uint8
        self.index = json.loads((root / "index.json").read_text())
        self.maps = np.load(root / "maps.npy")  # (maps, H, W) uint8, 1 = occupied
        self.samples = np.load(root / "samples.npy")  # (samples, 5) int32
        h, w = self.maps.shape[1:]
        self.height, self.width = h, w
        unpack = lambda a: np.unpackbits(a, axis=-1, count=w)
        # (samples, 2, H, W) uint8: channel 0 waypoint regions, channel 1 path regions
        self.targets = np.stack(
            [unpack(np.load(root / "waypoints.npy")), unpack(np.load(root / "paths.npy"))],
            axis=1,
        )
        cells = np.load(root / "waypoint_cells.npy")  # (waypoints, 3): sample, x, y
        # Rows are grouped by sample in the file; a stable sort keeps that true for any file.
        cells = cells[np.argsort(cells[:, 0], kind="stable")]
        bounds = np.searchsorted(cells[:, 0], np.arange(len(self.samples) + 1))
        self.waypoints = [cells[bounds[i] : bounds[i + 1], 1:] for i in range(len(self.samples))]
        split_of_map = {m: name for name, ms in self.index["splits"].items() for m in ms}
        self.split = np.array([split_of_map[int(s[0])] for s in self.samples])
        # Each sample's map kind: its family, or for the generator's polygon maps its density
        # (an index without map_list, from before it was written, gives None).
        kinds = [m.get("family") or m.get("density") for m in self.index.get("map_list") or []]
        self.kind = np.array([kinds[int(s[0])] if kinds else None for s in self.samples], dtype=object)
        yy, xx = np.mgrid[0:h, 0:w]
        self._yy, self._xx = yy, xx
        check = np.load(root / "encoding_check.npy")
        for i in range(len(check)):
            ours = self.encode(i)[:3]
            assert np.array_equal(ours, check[i]), f"encoding of sample {i} differs from Rust's"

    def indices(self, split: str) -> np.ndarray:
        return np.nonzero(self.split == split)[0]

    def encode(self, i: int) -> np.ndarray:
        """(C, H, W) float32: free, occupied, start/goal discs, and with 4 channels the walk
        channel (its byte / 255, as cnrrt_dataset::encode_input_with_walk), with 5 the octile
        walk channel after it (cnrrt_dataset::encode_input_with_octile_walk)."""
        m, sx, sy, gx, gy = (int(v) for v in self.samples[i])
        occ = self.maps[m].astype(np.float32)
        ends = np.zeros_like(occ)
        for x, y in ((sx, sy), (gx, gy)):
            d2 = (self._xx - x) ** 2 + (self._yy - y) ** 2
            ends[d2 <= ENDPOINT_RADIUS**2] = 1.0
        planes = [1.0 - occ, occ, ends]
        for walks in self.walks:
            planes.append(walks[i].astype(np.float32) / np.float32(255))
        return np.stack(planes)

    def batch(self, idx, rng: np.random.Generator | None = None):
        """Inputs and targets for samples `idx`; with `rng`, a random one of the 8 square
        symmetries per sample (labels are equivariant, so this is exact augmentation)."""
        xs, ys = [], []
        for i in idx:
            x, y = self.encode(i), self.targets[i].astype(np.float32)
            if rng is not None:
                x, y = random_symmetry(x, y, rng)
            xs.append(np.ascontiguousarray(x))
            ys.append(np.ascontiguousarray(y))
        return torch.from_numpy(np.stack(xs)), torch.from_numpy(np.stack(ys))
