"""Trains cnrrt's guidance U-Net and exports it to ONNX for the Rust predictor (cnrrt-predict).

    .venv/bin/python training/train.py --data target/dataset --out fixtures/models

One command: reads the dataset `cnrrt dataset` wrote, trains with Adam (lr 1e-3, the paper's),
prints progress and validation metrics every epoch, calibrates the operating point on the
validation split, evaluates the test split, and writes
  <out>/guidance.onnx         the network with a sigmoid: (1, 3, H, W) -> (1, 2, H, W), H and W
                              dynamic (multiples of 16 x the stem stride; trained at 224)
  <out>/guidance.json         metrics, sample counts, timings, the command and the versions
  <out>/checkpoint.pt         weights, optimiser and random state after the last epoch
  <out>/parity/input.npy      one test input (uint8, 3 x 224 x 224)
  <out>/parity/output.npy     PyTorch's and onnxruntime's probabilities for it (float32)
The Rust parity test runs the ONNX file on the parity input and compares with output.npy.

Resuming: `--resume <out>/checkpoint.pt --epochs N` continues the same run (same architecture,
data order and history) up to N epochs in all, so a longer schedule runs in several parts.
`--max-minutes M` stops after the first epoch that ends past M minutes, checkpoint written.
A resumed part goes on at the checkpoint's learning rate unless `--lr` names another (Adam's
moments carry over either way), so a schedule that lowers the rate for its last epochs is a
last part with a smaller `--lr`.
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
from cnrrt_train.model import ARCHITECTURES, Exported, UNet, finer_stem_state, widen_input  # noqa: E402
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


def corner_cells(x):
    """(N, 1, H, W) bool: the convex corners of each input's planning grid (channel 1,
    occupied), by the rule of cnrrt-corners: a free cell with exactly one occupied cell among
    its 8 neighbours, cells outside the map counting as occupied. The rule is invariant under
    the 8 square symmetries, so it holds for augmented inputs too."""
    occ = x[:, 1:2]
    padded = F.pad(occ, (1, 1, 1, 1), value=1.0)
    around = F.conv2d(padded, torch.ones(1, 1, 3, 3, dtype=x.dtype)) - occ
    return (occ < 0.5) & (around.round() == 1)


def corner_loss(logits, target, x, pos_weight, graze_weight=0.0):
    """Class-balanced BCE of the waypoint channel at the convex corners only: the cells
    Convex-Neural RRT* reads the waypoint mask at (a corner is predicted when its cell is in
    the mask), so the network is taught exactly the decision the planner uses.
    `pos_weight` = sqrt(negatives / positives) among the training corners. With
    `graze_weight` g > 0, a negative corner inside the path label (within 3 cells of the
    path, away from every waypoint disc: a corner the path grazes without turning) weighs
    1 + g (docs/decisions.md, "A graze term")."""
    at = corner_cells(x)[:, 0]
    if not at.any():
        return logits.sum() * 0.0
    weight = None
    if graze_weight:
        grazed = (target[:, 0] < 0.5) & (target[:, 1] >= 0.5)
        weight = 1.0 + graze_weight * grazed[at].to(logits.dtype)
    return F.binary_cross_entropy_with_logits(
        logits[:, 0][at], target[:, 0][at], weight=weight, pos_weight=pos_weight
    )


@torch.no_grad()
def corner_share(data, idx, batch=64):
    """The share of convex corners inside the waypoint label over `idx` (for pos_weight)."""
    pos = total = 0
    for s in range(0, len(idx), batch):
        x, y = data.batch(idx[s : s + batch])
        at = corner_cells(x)[:, 0]
        pos += int((y[:, 0][at] >= 0.5).sum())
        total += int(at.sum())
    return pos / max(total, 1)


@torch.no_grad()
def evaluate(net, data, idx, batch=32, offset=None):
    """IoU of each mask (over the split's pixels) and recall of LTA* waypoints: the share of
    true waypoints whose cell the thresholded waypoint mask covers. `offset` (per channel) is
    added to the logits, as the exported model does."""
    offset = torch.zeros(2) if offset is None else offset
    net.eval()
    inter = np.zeros(2)
    union = np.zeros(2)
    hit = total = 0
    corners = predicted = predicted_true = 0
    for s in range(0, len(idx), batch):
        chunk = idx[s : s + batch]
        x, y = data.batch(chunk)
        logits = net(x.contiguous(memory_format=torch.channels_last)) + offset.view(1, -1, 1, 1)
        pred = (logits >= 0).numpy()
        y = y.numpy() >= 0.5
        at = corner_cells(x)[:, 0].numpy()
        corners += int(at.sum())
        predicted += int((pred[:, 0] & at).sum())
        predicted_true += int((pred[:, 0] & at & y[:, 0]).sum())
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
        # The corners Convex-Neural RRT* would call predicted: how many per sample, and the
        # share of them inside the label (its precision at the cells it reads).
        "predicted_corners_per_sample": predicted / max(len(idx), 1),
        "corner_precision": predicted_true / max(predicted, 1),
        "corners_per_sample": corners / max(len(idx), 1),
        "samples": int(len(idx)),
    }


@torch.no_grad()
def calibrate(net, data, idx, recall_target, batch=32):
    """The waypoint channel's logit offset at which `recall_target` of the split's LTA*
    waypoints are covered at threshold 0.5: minus the (1 - target) quantile of the logits at
    the waypoint cells. The path channel keeps offset 0 (it has no recall target)."""
    net.eval()
    at_waypoints = []
    for s in range(0, len(idx), batch):
        chunk = idx[s : s + batch]
        x, _ = data.batch(chunk)
        logits = net(x.contiguous(memory_format=torch.channels_last))[:, 0].numpy()
        for j, i in enumerate(chunk):
            for cx, cy in data.waypoints[i]:
                at_waypoints.append(logits[j, cy, cx])
    net.train()
    if not at_waypoints:
        return torch.zeros(2)
    # The waypoint with logit q is covered when q + offset >= 0.
    q = float(np.quantile(np.array(at_waypoints), 1.0 - recall_target))
    return torch.tensor([-q, 0.0])


def export(net, out: Path, data: Dataset, offset):
    out.mkdir(parents=True, exist_ok=True)
    model = Exported(net, offset).eval().float()
    x = torch.zeros(1, data.channels, data.height, data.width)
    path = out / "guidance.onnx"
    # Height and width are dynamic: the network is fully convolutional, and the Rust predictor
    # may run it at another resolution than 224 (docs/decisions.md, "Maps of any size").
    torch.onnx.export(
        model, x, str(path), opset_version=17, dynamo=False,
        input_names=["input"], output_names=["masks"],
        dynamic_axes={"input": {2: "height", 3: "width"}, "masks": {2: "height", 3: "width"}},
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


def of_kind(idx, data, kind, option, ap):
    """The training samples `idx` whose map is of `kind` (a family such as city-crop, or a
    density); an error naming `option` when there are none."""
    known = sorted({k for k in data.kind[idx] if k is not None})
    if kind not in known:
        ap.error(f"{option}: the dataset has no training maps of kind '{kind}'; it has {', '.join(known) or 'no recorded kinds'}")
    return idx[data.kind[idx] == kind]


def only_kind(data, kind, train_idx, val_idx, test_idx, ap):
    """The three splits cut to the maps of `kind` (--only). The dataset's splits go by map
    number, so a kind the generator's cycle never puts in one split (city crops, in a dataset
    of the three densities and that one family, have no validation maps) takes that split from
    its training maps instead: every ninth of its training maps, by map number, moves to it."""
    option = f"--only {kind}"
    train_idx = of_kind(train_idx, data, kind, option, ap)
    splits = {}
    for name, idx in (("validation", val_idx), ("test", test_idx)):
        if any(k == kind for k in data.kind[idx]):
            splits[name] = idx[data.kind[idx] == kind]
    for name in ("validation", "test"):
        if name not in splits:
            maps = np.unique(data.samples[train_idx, 0])
            moved = maps[8::9]
            if len(moved) == 0:
                ap.error(f"{option}: too few training maps of kind '{kind}' ({len(maps)}) to give a {name} split")
            taken = np.isin(data.samples[train_idx, 0], moved)
            splits[name], train_idx = train_idx[taken], train_idx[~taken]
            print(f"{option}: the dataset's {name} split has no maps of this kind; "
                  f"{len(moved)} of its {len(maps)} training maps (every ninth) form it", flush=True)
    return train_idx, splits["validation"], splits["test"]


def oversampled(train_idx, data, spec, ap):
    """`train_idx` with each sample of the map kind `spec` names (KIND=K) repeated K times, so
    an epoch draws it K times. The BCE's positive weights are then those of the drawn mix; the
    corner term's weight still comes from the first 2000 training samples, as without it. A
    checkpoint does not record it: a resumed part oversamples only when given it again."""
    kind, _, times = spec.partition("=")
    if not times.isdecimal() or int(times) < 1:
        ap.error(f"--oversample {spec}: expected KIND=K with K a whole number of at least 1, e.g. city-crop=3")
    chosen = of_kind(train_idx, data, kind, f"--oversample {spec}", ap)
    times = int(times)
    print(f"oversample: {len(chosen)} training samples of kind {kind}, each drawn {times}× an epoch", flush=True)
    return np.concatenate([train_idx] + [chosen] * (times - 1))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", type=Path, default=Path("target/dataset"))
    ap.add_argument("--out", type=Path, default=Path("fixtures/models"))
    ap.add_argument("--epochs", type=int, default=10)
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--base", type=int, default=16, help="channels of the first level")
    ap.add_argument("--arch", choices=ARCHITECTURES, default="unet", help="convolution blocks")
    ap.add_argument("--stem-stride", type=int, default=2, help="downsampling of the first convolution")
    # 0 by default: on the tuning collection, calibrating to a higher recall made the paper
    # profile's Convex-Neural RRT* fail more (docs/decisions.md, "The second guidance model").
    ap.add_argument("--recall-target", type=float, default=0.0,
                    help="shift the waypoint logits so this share of the validation split's LTA* waypoints is covered at 0.5 (0: no shift)")
    ap.add_argument("--corner-weight", type=float, default=0.0,
                    help="weight of a waypoint BCE term at the convex corners only (0: off, the loss of the first 12 epochs)")
    ap.add_argument("--graze-weight", type=float, default=0.0,
                    help="extra weight of the corner term's negatives inside the path label, the corners a path grazes (0: off; needs --corner-weight)")
    ap.add_argument("--resume", type=Path, default=None, help="checkpoint.pt to continue from")
    ap.add_argument("--walk-channel", action="store_true",
                    help="a fourth input channel, the walk channel of walks.npy (a 3-channel checkpoint is widened, its new weights at zero)")
    ap.add_argument("--octile-walk", action="store_true",
                    help="and a fifth, the octile walk channel of octile_walks.npy (implies --walk-channel; a narrower checkpoint is widened, its new weights at zero)")
    ap.add_argument("--refine", type=int, default=0,
                    help="a full-resolution refinement of this many channels after the head (added to a checkpoint without one at zero output)")
    ap.add_argument("--finer-stem", action="store_true",
                    help="continue a stride-4 checkpoint as the stride-2 network of half its base: its levels become levels 1-4, "
                    "the new full-resolution level, stem and head start fresh, Adam starts afresh at --lr or 1e-3, not the checkpoint's rate "
                    "(docs/decisions.md, \"A finer stem\")")
    ap.add_argument("--oversample", default=None, metavar="KIND=K",
                    help="draw each training sample of this map kind (a family such as city-crop, or a density) K times an epoch; "
                    "not kept in the checkpoint, so give it again to each resumed part "
                    "(docs/decisions.md, \"City crops drawn three times\")")
    ap.add_argument("--only", default=None, metavar="KIND",
                    help="train, calibrate and test on the maps of this kind only (a family such as city-crop, or a density); "
                    "not kept in the checkpoint (docs/decisions.md, \"The evaluation cities alone\")")
    ap.add_argument("--max-minutes", type=float, default=0, help="stop after the epoch that ends past this (0: no limit)")
    ap.add_argument("--lr", type=float, default=None,
                    help="Adam's learning rate (default: 1e-3, the paper's; a resumed part keeps its checkpoint's)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--limit", type=int, default=0, help="train on at most this many samples (0: all)")
    ap.add_argument("--steps", type=int, default=0, help="stop after this many steps (smoke test)")
    ap.add_argument("--threads", type=int, default=0, help="torch threads (0: all cores)")
    # bfloat16 autocast is 2-3x faster on CPUs with native bf16 (AVX512-BF16, AMX) but 7x
    # slower on this project's 2-core machine, so float32 is the default.
    ap.add_argument("--bf16", action="store_true", help="bfloat16 autocast (fast only with native bf16)")
    args = ap.parse_args()
    if args.graze_weight < 0 or (args.graze_weight and not args.corner_weight):
        ap.error("--graze-weight must be 0 or more, and needs --corner-weight (it weights the corner term's negatives)")
    if args.finer_stem and not args.resume:
        ap.error("--finer-stem needs --resume: it continues a stride-4 checkpoint at stride 2")
    if args.finer_stem and args.refine:
        ap.error("--finer-stem does not take --refine: the stride-2 network has no refinement")

    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    if args.threads:
        torch.set_num_threads(args.threads)
    resumed = None
    if args.resume:
        resumed = torch.load(args.resume, weights_only=False)
    # The checkpoint's channels, widened to 4 or 5 when asked (an older checkpoint has 3).
    asked = 5 if args.octile_walk else 4 if args.walk_channel else 3
    in_channels = max(resumed.get("in_channels", 3) if resumed else 3, asked)
    data = Dataset(args.data, channels=in_channels)
    train_idx, val_idx, test_idx = (data.indices(s) for s in ("train", "val", "test"))
    if args.only:
        train_idx, val_idx, test_idx = only_kind(data, args.only, train_idx, val_idx, test_idx, ap)
    if args.limit:
        train_idx = train_idx[: args.limit]
    train_samples = len(train_idx)  # before oversampling: the draws of an epoch are len(train_idx)
    if args.oversample:
        train_idx = oversampled(train_idx, data, args.oversample, ap)
    pos = data.targets[train_idx].mean(axis=(0, 2, 3), dtype=np.float64)
    pos_weight = torch.tensor(np.sqrt((1 - pos) / pos), dtype=torch.float32)
    print(
        f"dataset {args.data}: {train_samples} train / {len(val_idx)} val / {len(test_idx)} test samples "
        f"({len(train_idx)} draws an epoch); "
        f"positive share waypoint {pos[0]:.4f}, path {pos[1]:.4f}; pos_weight {pos_weight.tolist()}",
        flush=True,
    )

    corner_pos_weight = None
    if args.corner_weight:
        share = corner_share(data, train_idx[:2000])
        corner_pos_weight = torch.tensor(np.sqrt((1 - share) / max(share, 1e-6)), dtype=torch.float32)
        print(f"corner term: weight {args.corner_weight}, {share:.4f} of the corners are in the label, "
              f"pos_weight {float(corner_pos_weight):.2f}", flush=True)
    history, first_epoch, previous_seconds, parts = [], 1, 0.0, []
    if resumed is not None:
        # The architecture is the checkpoint's: a resumed run continues the same network.
        args.arch, args.base, args.stem_stride = resumed["arch"], resumed["base"], resumed["stem_stride"]
    if args.finer_stem:
        if args.stem_stride != 4 or args.base % 2 or resumed.get("refine", 0):
            raise SystemExit(f"--finer-stem: {args.resume} has stem stride {args.stem_stride}, base {args.base}, "
                             f"refinement {resumed.get('refine', 0)}; expected stride 4, an even base and no refinement "
                             "(a stride-2 checkpoint continues without --finer-stem)")
        finer_source = {"arch": args.arch, "base": args.base, "stem_stride": args.stem_stride}
        args.base, args.stem_stride = args.base // 2, 2
    # A checkpoint's refinement stays; --refine adds one to a checkpoint without.
    refine = resumed.get("refine", 0) if resumed else 0
    if args.refine and refine and args.refine != refine:
        raise SystemExit(f"--refine {args.refine}: the checkpoint has a refinement of {refine} channels")
    # Grown: a checkpoint without a refinement gets one (a fresh run builds it from the start).
    grown = bool(args.refine) and not refine and resumed is not None
    refine = refine or args.refine
    net = UNet(args.base, arch=args.arch, stem_stride=args.stem_stride, in_channels=in_channels,
               refine=refine).to(memory_format=torch.channels_last)
    lr = args.lr if args.lr is not None else 1e-3
    # The refinement is the optimiser's second group, so a checkpoint without one loads into
    # the first group unchanged and the group is added after.
    groups = [{"params": net.base_parameters()}]
    if refine and not grown:
        groups.append({"params": list(net.refine.parameters())})
    opt = torch.optim.Adam(groups, lr=lr)
    if args.finer_stem:
        # (The checkpoint's stem is left out, so a narrower input needs no widening.)
        state, fresh_prefixes = finer_stem_state(resumed["net"])
        missing, unexpected = net.load_state_dict(state, strict=False)
        assert not unexpected and all(k.startswith(tuple(fresh_prefixes)) for k in missing), (missing, unexpected)
        # Adam starts afresh: its state is indexed by parameter position, which the new level
        # shifts, and some of the checkpoint's parameters are dropped.
        print(f"finer stem: stride-2 network of base {args.base} from {args.resume}; fresh: {', '.join(fresh_prefixes)}", flush=True)
    elif resumed is not None:
        if resumed.get("in_channels", 3) < in_channels:
            widen_input(resumed["net"], resumed["optimizer"], in_channels)
            print(f"widened the checkpoint's input to {in_channels} channels (new weights at zero)", flush=True)
        missing, unexpected = net.load_state_dict(resumed["net"], strict=not grown)
        assert not unexpected and all(k.startswith("refine.") for k in missing), (missing, unexpected)
        opt.load_state_dict(resumed["optimizer"])
        if grown:
            opt.add_param_group({"params": list(net.refine.parameters()), "lr": opt.param_groups[0]["lr"]})
            print(f"added a full-resolution refinement of {refine} channels (output unchanged at first)", flush=True)
        # The optimiser's state carries the earlier part's rate: a part without --lr goes on
        # at it (the run a longer schedule would have made), one with --lr runs at that, so a
        # schedule can lower the rate for its last epochs (each part records its rate).
        if args.lr is not None:
            for group in opt.param_groups:
                group["lr"] = args.lr
    if resumed is not None:
        rng.bit_generator.state = resumed["rng"]
        torch.set_rng_state(resumed["torch_rng"])
        history, first_epoch = resumed["history"], resumed["epoch"] + 1
        previous_seconds = resumed["seconds"]
        parts = resumed.get("parts") or [
            {"command": "(not recorded by this checkpoint)", "first_epoch": 1,
             "last_epoch": resumed["epoch"], "seconds": resumed["seconds"]}
        ]
        print(f"resumed {args.resume} after epoch {resumed['epoch']}", flush=True)
    args.lr = opt.param_groups[0]["lr"]  # the rate this part runs at, as recorded
    params = sum(p.numel() for p in net.parameters())
    print(f"{net.describe()}: {params} parameters", flush=True)
    steps_per_epoch = (len(train_idx) + args.batch - 1) // args.batch
    started = time.time()
    step = 0
    args.out.mkdir(parents=True, exist_ok=True)
    this_part = {"command": " ".join(["training/train.py"] + sys.argv[1:]), "first_epoch": first_epoch,
                 "lr": args.lr}
    if args.finer_stem:
        # The epochs before this part trained another network: the one named here.
        this_part["finer_stem_from"] = finer_source
    for epoch in range(first_epoch, args.epochs + 1):
        order = rng.permutation(train_idx)
        t0, running = time.time(), 0.0
        for b in range(steps_per_epoch):
            x, y = data.batch(order[b * args.batch : (b + 1) * args.batch], rng)
            x = x.contiguous(memory_format=torch.channels_last)
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=args.bf16):
                logits = net(x)
            loss = balanced_loss(logits.float(), y, pos_weight)
            if args.corner_weight:
                loss = loss + args.corner_weight * corner_loss(logits.float(), y, x, corner_pos_weight, args.graze_weight)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            running += loss.item()
            step += 1
            if (b + 1) % 100 == 0 or b + 1 == steps_per_epoch:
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
            f"path {val['path_iou']:.3f}  waypoint recall {val['waypoint_recall']:.3f}  "
            f"predicted corners {val['predicted_corners_per_sample']:.1f}/{val['corners_per_sample']:.0f} "
            f"(precision {val['corner_precision']:.3f})  ({val['seconds']:.0f} s)",
            flush=True,
        )
        checkpoint = {
            "arch": args.arch, "base": args.base, "stem_stride": args.stem_stride,
            "in_channels": in_channels, "refine": refine, "net": net.state_dict(), "optimizer": opt.state_dict(),
            "rng": rng.bit_generator.state, "torch_rng": torch.get_rng_state(),
            "epoch": epoch, "history": history,
            "seconds": previous_seconds + time.time() - started,
            "parts": parts + [{**this_part, "last_epoch": epoch, "seconds": time.time() - started}],
        }
        torch.save(checkpoint, args.out / "checkpoint.pt")
        if args.steps and step >= args.steps:
            break
        if args.max_minutes and time.time() - started > 60 * args.max_minutes:
            print(f"stopping after epoch {epoch}: past {args.max_minutes} minutes", flush=True)
            break
    train_seconds = previous_seconds + time.time() - started
    offset = torch.zeros(2)
    if args.recall_target:
        offset = calibrate(net, data, val_idx, args.recall_target)
    calibrated_val = evaluate(net, data, val_idx, offset=offset)
    test = evaluate(net, data, test_idx, offset=offset)
    uncalibrated_test = evaluate(net, data, test_idx)
    print(
        f"operating point: waypoint logit offset {offset[0]:+.3f} (validation recall {calibrated_val['waypoint_recall']:.3f}); "
        f"test: IoU waypoint {test['waypoint_iou']:.3f} path {test['path_iou']:.3f} "
        f"waypoint recall {test['waypoint_recall']:.3f} (uncalibrated {uncalibrated_test['waypoint_recall']:.3f})",
        flush=True,
    )
    path, ort_diff = export(net, args.out, data, offset)
    card = {
        "model": path.name,
        "architecture": net.describe(),
        "arch": args.arch,
        "base": args.base,
        "stem_stride": args.stem_stride,
        "parameters": params,
        "outputs": {"0": "waypoint regions (Convex-Neural RRT*)", "1": "path regions (Neural RRT*, Neural Informed RRT*)"},
        "input": f"1x{in_channels}xHxW float32 (trained at 224x224): free, occupied, start/goal discs of radius 3"
        + (", the walk channel (walks.npy / 255)" if in_channels >= 4 else "")
        + (", the octile walk channel (octile_walks.npy / 255)" if in_channels == 5 else ""),
        "in_channels": in_channels,
        "refine": refine,
        "dataset": {
            "path": str(args.data),
            "maps": data.index["maps"],
            "samples": data.index["samples"],
            "train_samples": int(train_samples),
            # Each epoch's draws: the training samples, those of --oversample's kind K times.
            "train_draws": int(len(train_idx)),
            "oversample": args.oversample,
            # With --only, every split holds that kind's maps alone.
            "only": args.only,
            "val_samples": int(len(val_idx)),
            "test_samples": int(len(test_idx)),
            "first_seed": data.index["first_seed"],
            "families": data.index.get("families", []),
            # Older datasets did not record their city files.
            "cities": data.index.get("cities"),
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
            # This part's corner term (each part's command says its own).
            "corner_weight": args.corner_weight,
            "graze_weight": args.graze_weight,
            "corner_pos_weight": float(corner_pos_weight) if corner_pos_weight is not None else None,
            "resumed_from": str(args.resume) if args.resume else None,
            # A resumed call that trains no further epoch (an export at another operating
            # point) adds no part.
            "parts": parts + ([{**this_part, "last_epoch": len(history), "seconds": time.time() - started}]
                              if len(history) >= first_epoch else []),
        },
        "operating_point": {
            "recall_target": args.recall_target,
            "waypoint_logit_offset": float(offset[0]),
            "path_logit_offset": float(offset[1]),
            "validation": calibrated_val,
        },
        "history": history,
        "test": test,
        "test_uncalibrated": uncalibrated_test,
        "onnxruntime_max_abs_diff": ort_diff,
        "command": " ".join(["training/train.py"] + sys.argv[1:]),
        "versions": {"python": platform.python_version(), "torch": torch.__version__, "numpy": np.__version__},
    }
    (args.out / "guidance.json").write_text(json.dumps(card, indent=2) + "\n")
    print(f"wrote {path} ({path.stat().st_size / 1e6:.1f} MB) and {args.out / 'guidance.json'}", flush=True)


if __name__ == "__main__":
    main()
