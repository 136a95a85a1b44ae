"""Step 3 of the heatmap trial (scripts/heatmap_trial.sh): runs the heatmap network of
CHECKPOINT on the queries of QUERIES and adds each query's waypoint heatmap (the sigmoid of
channel 0) and its peaks (cells equal to the maximum of their 3 x 3 neighbourhood) to them.
Runs in the training environment:

    /work/trainenv/bin/python scripts/heatmap_trial/heatmaps.py QUERIES CHECKPOINT OUT
"""
import pickle
import sys
from pathlib import Path

import torch
import torch.nn.functional as F

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "training"))
from cnrrt_train.model import UNet  # noqa: E402


def main():
    queries_file, checkpoint_file, out = sys.argv[1:4]
    checkpoint = torch.load(checkpoint_file, weights_only=False)
    net = UNet(checkpoint["base"], arch=checkpoint["arch"], stem_stride=checkpoint["stem_stride"],
               in_channels=checkpoint["in_channels"])
    net.load_state_dict(checkpoint["net"])
    net.eval()
    with open(queries_file, "rb") as f:
        queries = pickle.load(f)
    with torch.no_grad():
        for query in queries:
            heat = torch.sigmoid(net(torch.from_numpy(query["input"])[None])[0, 0])
            query["heat"] = heat.numpy()
            query["peak"] = (heat == F.max_pool2d(heat[None, None], 3, 1, 1)[0, 0]).numpy()
    with open(out, "wb") as f:
        pickle.dump(queries, f)


if __name__ == "__main__":
    main()
