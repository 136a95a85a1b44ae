"""Checks `only_kind` (train.py --only KIND): each split keeps the samples of the named map kind
and no other; a split the dataset gives no maps of that kind is made of every ninth of the
kind's training maps, which leave the training split, so no map is in two splits and every
sample of the kind is in one; an unknown kind is refused with a message naming the kinds the
dataset has. Needs only numpy and torch (train.py imports it); exits non-zero on a mismatch.

    .venv/bin/python training/check_only.py
"""

import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from check_oversample import Parser, Refused  # noqa: E402
from train import only_kind  # noqa: E402


def dataset(kinds_of_maps, per_map=3):
    """Samples `per_map` a map, in map order, with the kinds their maps have."""
    maps = np.repeat(np.arange(len(kinds_of_maps)), per_map)
    samples = np.zeros((len(maps), 5), np.int32)
    samples[:, 0] = maps
    return SimpleNamespace(samples=samples, kind=np.array([kinds_of_maps[m] for m in maps], dtype=object))


def splits_of(data):
    """The dataset's three splits by map number, as cnrrt dataset makes them: of each ten
    maps, eight train, then one validation, one test."""
    split_of = np.array(["train"] * 8 + ["val", "test"])[data.samples[:, 0] % 10]
    return [np.nonzero(split_of == s)[0] for s in ("train", "val", "test")]


def refused(data, kind, says):
    """Whether only_kind refuses `kind` with a message containing `says`."""
    try:
        only_kind(data, kind, *splits_of(data), Parser())
    except Refused as refusal:
        assert says in str(refusal), str(refusal)
        return True
    return False


def main():
    # 100 maps cycling four kinds; by map number, 8 of each 10 train, then one val, one test
    # (as cnrrt dataset splits), so city crops (every fourth map from map 3) have test maps
    # but no validation maps.
    kinds = [("sparse", "medium", "hard", "city-crop")[m % 4] for m in range(100)]
    data = dataset(kinds)
    idx = dict(zip(("train", "val", "test"), splits_of(data)))
    train, val, test = only_kind(data, "city-crop", idx["train"], idx["val"], idx["test"], Parser())
    for split in (train, val, test):
        assert len(split) and all(data.kind[i] == "city-crop" for i in split), split
    maps = [set(data.samples[s, 0].tolist()) for s in (train, val, test)]
    assert not (maps[0] & maps[1] or maps[0] & maps[2] or maps[1] & maps[2]), maps
    every = np.nonzero(data.kind == "city-crop")[0]
    assert sorted(np.concatenate([train, val, test]).tolist()) == every.tolist()
    city_train_maps = sorted(set(data.samples[idx["train"], 0].tolist()) & set(np.nonzero(np.array(kinds) == "city-crop")[0].tolist()))
    assert sorted(maps[1]) == city_train_maps[8::9], (maps[1], city_train_maps)
    assert maps[2] == {m for m in range(100) if m % 10 == 9 and kinds[m] == "city-crop"}, maps[2]
    # Sparse maps (every fourth from 0) have validation maps, which stay, and no test maps, so
    # the test split is every ninth of their training maps.
    train, val, test = only_kind(data, "sparse", idx["train"], idx["val"], idx["test"], Parser())
    assert set(val.tolist()) == {i for i in idx["val"] if data.kind[i] == "sparse"}
    sparse_train_maps = sorted(m for m in range(100) if kinds[m] == "sparse" and m % 10 < 8)
    assert sorted(set(data.samples[test, 0].tolist())) == sparse_train_maps[8::9]
    assert not set(data.samples[train, 0].tolist()) & set(data.samples[test, 0].tolist())
    # Too few training maps to spare a ninth is refused, naming the count.
    assert refused(dataset(kinds[:20]), "city-crop", "too few training maps of kind 'city-crop'"), \
        "a kind with too few training maps was not refused"
    assert refused(data, "forest", "city-crop, hard, medium, sparse"), "--only forest was not refused"
    print("only: every split holds the kind alone, a missing split comes from every ninth training map; "
          "unknown kinds refused")


if __name__ == "__main__":
    main()
