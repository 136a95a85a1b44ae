"""Step 2 of the heatmap trial (scripts/heatmap_trial.sh), exploratory: the fifth model
fine-tuned with a keypoint heatmap as its waypoint target, so that its peaks might mark the route's
turns rather than the route (docs/decisions.md, "A keypoint heatmap for the waypoint channel").

The waypoint target is a Gaussian of standard deviation SIGMA cells round each LTA* waypoint
(1 at the waypoint's cell), with CenterNet's penalty-reduced focal loss; the path channel keeps
train.py's loss. Starts from fixtures/models/checkpoint.pt with a fresh Adam at 3e-4, batch 16,
the 8 square symmetries as augmentation, seed 0; writes the checkpoint after every epoch. Runs
in the training environment (about 12 minutes an epoch on 2 cores):

    /work/trainenv/bin/python scripts/heatmap_trial/train_heatmap.py SIGMA EPOCHS OUT
"""
import sys
import time
from pathlib import Path

import numpy as np
import torch

TRAINING = Path(__file__).resolve().parents[2] / "training"
sys.path.insert(0, str(TRAINING))
from cnrrt_train.data import Dataset, random_symmetry  # noqa: E402
from cnrrt_train.model import UNet  # noqa: E402
from train import balanced_loss  # noqa: E402

BATCH = 16


def heatmap(data, i, sigma):
    """The waypoint target of sample `i`: the largest Gaussian of its waypoints, 1 at each."""
    target = np.zeros((data.height, data.width), np.float32)
    for x, y in data.waypoints[i]:
        d2 = (data._xx - x) ** 2 + (data._yy - y) ** 2
        target = np.maximum(target, np.exp(-d2 / (2 * sigma**2)).astype(np.float32))
        target[y, x] = 1.0
    return target


def batch(data, idx, sigma, rng):
    """Inputs and targets (channel 0 the heatmap, channel 1 the path mask), each sample in a
    random one of the 8 square symmetries, as `Dataset.batch` draws them."""
    inputs, targets = [], []
    for i in idx:
        x, y = data.encode(i), data.targets[i].astype(np.float32)
        y[0] = heatmap(data, i, sigma)
        x, y = random_symmetry(x, y, rng)
        inputs.append(np.ascontiguousarray(x))
        targets.append(np.ascontiguousarray(y))
    return torch.from_numpy(np.stack(inputs)), torch.from_numpy(np.stack(targets))


def focal_loss(logits, target):
    """CenterNet's penalty-reduced focal loss (alpha 2, beta 4), per waypoint."""
    p = torch.sigmoid(logits).clamp(1e-6, 1 - 1e-6)
    peak = target >= 1.0
    positive = -((1 - p) ** 2 * torch.log(p))[peak].sum()
    negative = -((1 - target) ** 4 * p**2 * torch.log(1 - p))[~peak].sum()
    return (positive + negative) / peak.sum().clamp(min=1)


def main():
    sigma, epochs, out = float(sys.argv[1]), int(sys.argv[2]), Path(sys.argv[3])
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    torch.set_num_threads(2)
    shipped = torch.load("fixtures/models/checkpoint.pt", weights_only=False)
    data = Dataset("target/dataset", channels=shipped["in_channels"])
    train_idx = data.indices("train")
    net = UNet(shipped["base"], arch=shipped["arch"], stem_stride=shipped["stem_stride"],
               in_channels=shipped["in_channels"]).to(memory_format=torch.channels_last)
    net.load_state_dict(shipped["net"])
    positives = data.targets[train_idx].mean(axis=(0, 2, 3), dtype=np.float64)
    pos_weight = torch.tensor(np.sqrt((1 - positives) / positives), dtype=torch.float32)
    optimizer = torch.optim.Adam(net.parameters(), lr=3e-4)
    for epoch in range(1, epochs + 1):
        order = rng.permutation(train_idx)
        started, running, steps = time.time(), 0.0, len(order) // BATCH
        for step in range(steps):
            x, y = batch(data, order[step * BATCH:(step + 1) * BATCH], sigma, rng)
            logits = net(x.contiguous(memory_format=torch.channels_last)).float()
            loss = focal_loss(logits[:, 0], y[:, 0]) + balanced_loss(logits[:, 1:2], y[:, 1:2], pos_weight[1:2])
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
            running += loss.item()
            if (step + 1) % 200 == 0:
                print(f"epoch {epoch} step {step + 1}/{steps} loss {running / (step + 1):.4f} "
                      f"{time.time() - started:.0f} s", flush=True)
        torch.save({"net": net.state_dict(), "base": shipped["base"], "arch": shipped["arch"],
                    "stem_stride": shipped["stem_stride"], "in_channels": shipped["in_channels"], "epoch": epoch,
                    "sigma": sigma}, out)
        print(f"epoch {epoch} done in {time.time() - started:.0f} s", flush=True)


if __name__ == "__main__":
    main()
