"""Checks that a resumed training run is the uninterrupted run: trains a small network for two
epochs in one go and for one epoch then one resumed epoch, and compares the weights. Also
checks that a resumed part runs at its own `--lr` (Adam's state carries the earlier rate):
the part records it, the optimiser holds it, and its weights differ from the default rate's;
and that a further part without `--lr` goes on at that rate.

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


def train(data: Path, out: Path, epochs: int, resume: Path | None = None, extra: tuple = ()):
    cmd = [
        sys.executable, str(Path(__file__).resolve().parent / "train.py"),
        "--data", str(data), "--out", str(out), "--arch", "unet", "--base", "8",
        "--stem-stride", "4", "--epochs", str(epochs), "--limit", "48", "--threads", "1",
    ]
    if resume:
        cmd += ["--resume", str(resume)]
    cmd += list(extra)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", type=Path, default=Path("target/dataset-small"))
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        train(args.data, tmp / "straight", 2)
        train(args.data, tmp / "parts", 1)
        first = tmp / "first-epoch.pt"
        first.write_bytes((tmp / "parts" / "checkpoint.pt").read_bytes())
        train(args.data, tmp / "parts", 2, resume=first)
        train(args.data, tmp / "lower", 2, resume=first, extra=("--lr", "3e-4"))
        lower = torch.load(tmp / "lower" / "checkpoint.pt", weights_only=False)
        # A further part without --lr goes on at the rate it resumes from.
        train(args.data, tmp / "lower", 3, resume=tmp / "lower" / "checkpoint.pt")
        kept = torch.load(tmp / "lower" / "checkpoint.pt", weights_only=False)
        kept_rates = [g["lr"] for g in kept["optimizer"]["param_groups"]]
        a = torch.load(tmp / "straight" / "checkpoint.pt", weights_only=False)
        b = torch.load(tmp / "parts" / "checkpoint.pt", weights_only=False)
        differing = [k for k in a["net"] if not torch.equal(a["net"][k], b["net"][k])]
        same_history = [h["train_loss"] for h in a["history"]] == [h["train_loss"] for h in b["history"]]
        rates = [g["lr"] for g in lower["optimizer"]["param_groups"]]
        recorded = lower["parts"][-1].get("lr")
        moved_otherwise = any(not torch.equal(lower["net"][k], b["net"][k]) for k in b["net"])
    if differing or not same_history:
        print(f"resumed run differs: {len(differing)} tensors, history equal: {same_history}")
        sys.exit(1)
    if kept_rates != [3e-4] * len(kept_rates) or kept["parts"][-1].get("lr") != 3e-4:
        print(f"a part without --lr after one at 3e-4 ran at {kept_rates}")
        sys.exit(1)
    if rates != [3e-4] * len(rates) or recorded != 3e-4 or not moved_otherwise:
        print(f"--lr on a resumed part: optimiser rates {rates}, recorded {recorded}, "
              f"weights differ from the default rate's: {moved_otherwise}")
        sys.exit(1)
    print(f"a resumed part at --lr 3e-4 runs at it: optimiser {rates[0]:g}, recorded {recorded:g}")
    print(f"resumed run equals the uninterrupted one: {len(a['net'])} tensors identical, "
          f"losses {[round(h['train_loss'], 6) for h in a['history']]}")


if __name__ == "__main__":
    main()
