"""Checks `oversampled` (train.py --oversample KIND=K): every training sample of the named map
kind is drawn exactly K times and every other sample once, and a malformed or unknown KIND=K is
refused with a message naming the kinds the dataset has. Needs only numpy and torch (train.py
imports it); exits non-zero on a mismatch.

    .venv/bin/python training/check_oversample.py
"""

import argparse
import sys
from collections import Counter
from pathlib import Path
from types import SimpleNamespace

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from train import oversampled  # noqa: E402


class Refused(Exception):
    pass


class Parser(argparse.ArgumentParser):
    def error(self, message):
        raise Refused(message)


def main():
    # Ten samples of the kinds the dataset records per map; samples 8 and 9 are not training ones.
    kinds = ["sparse", "city-crop", "maze", "city-crop", "sparse", "city-crop", "maze", "rooms", "city-crop", "maze"]
    data = SimpleNamespace(kind=np.array(kinds, dtype=object))
    train_idx = np.arange(8)
    drawn = Counter(oversampled(train_idx, data, "city-crop=3", Parser()).tolist())
    want = {i: 3 if kinds[i] == "city-crop" else 1 for i in train_idx}
    assert drawn == want, (drawn, want)
    assert Counter(oversampled(train_idx, data, "maze=1", Parser()).tolist()) == {i: 1 for i in train_idx}
    for spec, says in [("city-crop", "expected KIND=K"), ("city-crop=0", "expected KIND=K"),
                       ("city-crop=x", "expected KIND=K"), ("forest=2", "city-crop, maze, rooms, sparse")]:
        try:
            oversampled(train_idx, data, spec, Parser())
        except Refused as refusal:
            assert says in str(refusal), (spec, str(refusal))
        else:
            raise AssertionError(f"--oversample {spec} was not refused")
    print("oversample: each kind drawn as asked; malformed and unknown kinds refused")


if __name__ == "__main__":
    main()
