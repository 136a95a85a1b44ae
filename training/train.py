"""Trains cnrrt's guidance U-Net and exports it to ONNX for the Rust predictor (cnrrt-predict).

    .venv/bin/python training/train.py --data target/dataset --out fixtures/models

One command: reads the dataset `cnrrt dataset` wrote, trains with Adam (lr 1e-3, the paper's),
prints progress and validation metrics every epoch, evaluates the test split, and writes
  <out>/guidance.onnx         the network with a sigmoid: (1, 3, 224, 224) -> (1, 2, 224, 224)
  <out>/guidance.json         metrics, sample counts, timings, the command and the versions
  <out>/parity/input.npy      one test input (uint8, 3 x 224 x 224)
  <out>/parity/output.npy     PyTorch's and onnxruntime's probabilities for it (float32)
The Rust parity test runs the ONNX file on the parity input and compares with output.npy.
"""

import argparse
import json
import platform
import sys
import time
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cnrrt_train.data import Dataset  # noqa: E402
from cnrrt_train.model import Exported, UNet  # noqa: E402
from parity import write_parity  # noqa: E402

CHANNELS = ("waypoint", "path")


def balanced_loss(logits, target, pos_weight):
    """Class-balanced BCE (positives weighted by pos_weight per channel) plus soft Dice.

    The waypoint mask covers about 1% of the map: unweighted BCE learns to predict nothing.
    pos_weight is sqrt(negatives / positives) of the training labels, which with Dice keeps
    the recall high without flooding the map (full balancing over-predicts).
    """
    bce = F.binary_cross_entropy_with_logits(
        logits, target, pos_weight=pos_weight.view(1, -1, 1, 1)
    )
    p = torch.sigmoid(logits)
    inter = (p * target).sum(dim=(2, 3))
    dice = 1 - (2 * inter + 1) / (p.sum(dim=(2, 3)) + target.sum(dim=(2, 3)) + 1)
    return bce + dice.mean()


@torch.no_grad()
def evaluate(net, data, idx, batch=32):
    """IoU of each mask (over the split's pixels) and recall of LTA* waypoints: the share of
    true waypoints whose cell the thresholded waypoint mask covers."""
    net.eval()
    inter = np.zeros(2)
    union = np.zeros(2)
    hit = total = 0
    for s in range(0, len(idx), batch):
        chunk = idx[s : s + batch]
        x, y = data.batch(chunk)
        pred = (torch.sigmoid(net(x.contiguous(memory_format=torch.channels_last))) >= 0.5).numpy()
        y = y.numpy() >= 0.5
        inter += (pred & y).sum(axis=(0, 2, 3))
        union += (pred | y).sum(axis=(0, 2, 3))
        for j, i in enumerate(chunk):
            for cx, cy in data.waypoints[i]:
                hit += bool(pred[j, 0, cy, cx])
                total += 1
    net.train()
    iou = inter / np.maximum(union, 1)
    return {
        "waypoint_iou": float(iou[0]),
        "path_iou": float(iou[1]),
        "waypoint_recall": hit / max(total, 1),
        "waypoints": total,
        "samples": int(len(idx)),
    }


def export(net, out: Path, data: Dataset, test_idx):
    out.mkdir(parents=True, exist_ok=True)
    model = Exported(net).eval().float()
    x = torch.zeros(1, 3, data.height, data.width)
    path = out / "guidance.onnx"
    torch.onnx.export(
        model, x, str(path), opset_version=17, dynamo=False,
        input_names=["input"], output_names=["masks"],
    )
    # The parity pair (training/parity.py): one test input and onnxruntime's output for it,
    # checked here against PyTorch.
    def reference(x):
        with torch.no_grad():
            return model(torch.from_numpy(x)).numpy()

    max_diff = None
    try:
        write_parity(path, data, out / "parity", reference)
        max_diff = "<= 1e-4"
    except ImportError:
        pass
    return path, max_diff


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", type=Path, default=Path("target/dataset"))
    ap.add_argument("--out", type=Path, default=Path("fixtures/models"))
    ap.add_argument("--epochs", type=int, default=10)
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--base", type=int, default=16, help="channels of the first level")
    ap.add_argument("--lr", type=float, default=1e-3)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--limit", type=int, default=0, help="train on at most this many samples (0: all)")
    ap.add_argument("--steps", type=int, default=0, help="stop after this many steps (smoke test)")
    ap.add_argument("--threads", type=int, default=0, help="torch threads (0: all cores)")
    # bfloat16 autocast is 2-3x faster on CPUs with native bf16 (AVX512-BF16, AMX) but 7x
    # slower on this project's 2-core machine, so float32 is the default.
    ap.add_argument("--bf16", action="store_true", help="bfloat16 autocast (fast only with native bf16)")
    args = ap.parse_args()

    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    if args.threads:
        torch.set_num_threads(args.threads)
    data = Dataset(args.data)
    train_idx, val_idx, test_idx = (data.indices(s) for s in ("train", "val", "test"))
    if args.limit:
        train_idx = train_idx[: args.limit]
    pos = data.targets[train_idx].mean(axis=(0, 2, 3), dtype=np.float64)
    pos_weight = torch.tensor(np.sqrt((1 - pos) / pos), dtype=torch.float32)
    print(
        f"dataset {args.data}: {len(train_idx)} train / {len(val_idx)} val / {len(test_idx)} test samples; "
        f"positive share waypoint {pos[0]:.4f}, path {pos[1]:.4f}; pos_weight {pos_weight.tolist()}",
        flush=True,
    )

    net = UNet(args.base).to(memory_format=torch.channels_last)
    params = sum(p.numel() for p in net.parameters())
    print(f"U-Net base {args.base}: {params} parameters", flush=True)
    opt = torch.optim.Adam(net.parameters(), lr=args.lr)
    steps_per_epoch = (len(train_idx) + args.batch - 1) // args.batch
    started = time.time()
    history = []
    step = 0
    for epoch in range(1, args.epochs + 1):
        order = rng.permutation(train_idx)
        t0, running = time.time(), 0.0
        for b in range(steps_per_epoch):
            x, y = data.batch(order[b * args.batch : (b + 1) * args.batch], rng)
            x = x.contiguous(memory_format=torch.channels_last)
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=args.bf16):
                logits = net(x)
            loss = balanced_loss(logits.float(), y, pos_weight)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            running += loss.item()
            step += 1
            if (b + 1) % 50 == 0 or b + 1 == steps_per_epoch:
                rate = (time.time() - t0) / (b + 1)
                print(
                    f"  epoch {epoch} step {b + 1}/{steps_per_epoch} loss {running / (b + 1):.4f} "
                    f"({rate:.2f} s/step)",
                    flush=True,
                )
            if args.steps and step >= args.steps:
                break
        val = evaluate(net, data, val_idx)
        val["epoch"], val["train_loss"] = epoch, running / max(b + 1, 1)
        val["seconds"] = time.time() - t0
        history.append(val)
        print(
            f"epoch {epoch}: loss {val['train_loss']:.4f}  val IoU waypoint {val['waypoint_iou']:.3f} "
            f"path {val['path_iou']:.3f}  waypoint recall {val['waypoint_recall']:.3f}  ({val['seconds']:.0f} s)",
            flush=True,
        )
        if args.steps and step >= args.steps:
            break
    train_seconds = time.time() - started
    test = evaluate(net, data, test_idx)
    print(
        f"test: IoU waypoint {test['waypoint_iou']:.3f} path {test['path_iou']:.3f} "
        f"waypoint recall {test['waypoint_recall']:.3f}",
        flush=True,
    )
    path, ort_diff = export(net, args.out, data, test_idx)
    card = {
        "model": path.name,
        "architecture": f"U-Net, stride-2 stem, 5 levels, base {args.base} channels, ConvTranspose upsampling",
        "parameters": params,
        "outputs": {"0": "waypoint regions (Convex-Neural RRT*)", "1": "path regions (Neural RRT*, Neural Informed RRT*)"},
        "input": "1x3x224x224 float32: free, occupied, start/goal discs of radius 3",
        "dataset": {
            "path": str(args.data),
            "maps": data.index["maps"],
            "samples": data.index["samples"],
            "train_samples": int(len(train_idx)),
            "val_samples": int(len(val_idx)),
            "test_samples": int(len(test_idx)),
            "first_seed": data.index["first_seed"],
            "generation_seconds": data.index["generation_seconds"],
        },
        "training": {
            "epochs": len(history),
            "batch": args.batch,
            "lr": args.lr,
            "optimizer": "Adam",
            "seed": args.seed,
            "bf16_autocast": args.bf16,
            "threads": torch.get_num_threads(),
            "seconds": train_seconds,
            "pos_weight": pos_weight.tolist(),
        },
        "history": history,
        "test": test,
        "onnxruntime_max_abs_diff": ort_diff,
        "command": " ".join(["training/train.py"] + sys.argv[1:]),
        "versions": {"python": platform.python_version(), "torch": torch.__version__, "numpy": np.__version__},
    }
    (args.out / "guidance.json").write_text(json.dumps(card, indent=2) + "\n")
    print(f"wrote {path} ({path.stat().st_size / 1e6:.1f} MB) and {args.out / 'guidance.json'}", flush=True)


if __name__ == "__main__":
    main()
