"""Exports candidate architectures with random weights, for timing only (inference time does
not depend on the weights):

    .venv/bin/python training/export_untrained.py --out target/untrained

writes <out>/<arch>-<base>-s<stem stride>.onnx for each candidate of ARCHITECTURE_GRID;
scripts/candidate_timings.sh then times each with the criterion benchmark of cnrrt-predict.
"""

import argparse
import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cnrrt_train.model import Exported, UNet  # noqa: E402

# (architecture, base channels, stem stride): the first shipped model's shape, narrower
# variants, depthwise-separable ones and the lower internal resolution of a stride-4 stem.
ARCHITECTURE_GRID = [
    ("unet", 12, 2), ("unet", 8, 2), ("unet", 6, 2),
    ("unet-sep", 12, 2), ("unet-sep", 16, 2),
    ("unet", 8, 4), ("unet", 16, 4), ("unet", 24, 4), ("unet", 32, 4),
]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", type=Path, default=Path("target/untrained"))
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(0)
    for arch, base, stride in ARCHITECTURE_GRID:
        net = UNet(base, arch=arch, stem_stride=stride).eval()
        path = args.out / f"{arch}-{base}-s{stride}.onnx"
        torch.onnx.export(
            Exported(net).eval(), torch.zeros(1, 3, 224, 224), str(path), opset_version=17,
            dynamo=False, input_names=["input"], output_names=["masks"],
        )
        params = sum(p.numel() for p in net.parameters())
        print(f"{path}: {params} parameters", flush=True)


if __name__ == "__main__":
    main()
