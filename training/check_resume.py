"""Checks that a resumed training run is the uninterrupted run: trains a small network for two
epochs in one go and for one epoch then one resumed epoch, and compares the weights.

    .venv/bin/python training/check_resume.py --data target/dataset-small

(`cargo run --release -p cnrrt-cli -- dataset --out target/dataset-small --maps 20 --pairs 4`
makes such a dataset in a second.) Exits non-zero when the weights differ.
"""

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import torch


def train(data: Path, out: Path, epochs: int, resume: Path | None = None):
    cmd = [
        sys.executable, str(Path(__file__).resolve().parent / "train.py"),
        "--data", str(data), "--out", str(out), "--arch", "unet", "--base", "8",
        "--stem-stride", "4", "--epochs", str(epochs), "--limit", "48", "--threads", "1",
    ]
    if resume:
        cmd += ["--resume", str(resume)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", type=Path, default=Path("target/dataset-small"))
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        train(args.data, tmp / "straight", 2)
        train(args.data, tmp / "parts", 1)
        train(args.data, tmp / "parts", 2, resume=tmp / "parts" / "checkpoint.pt")
        a = torch.load(tmp / "straight" / "checkpoint.pt", weights_only=False)
        b = torch.load(tmp / "parts" / "checkpoint.pt", weights_only=False)
        differing = [k for k in a["net"] if not torch.equal(a["net"][k], b["net"][k])]
        same_history = [h["train_loss"] for h in a["history"]] == [h["train_loss"] for h in b["history"]]
    if differing or not same_history:
        print(f"resumed run differs: {len(differing)} tensors, history equal: {same_history}")
        sys.exit(1)
    print(f"resumed run equals the uninterrupted one: {len(a['net'])} tensors identical, "
          f"losses {[round(h['train_loss'], 6) for h in a['history']]}")


if __name__ == "__main__":
    main()
