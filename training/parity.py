"""Writes the parity pair the Rust predictor is tested against (fixtures/models/parity/).

    .venv/bin/python training/parity.py --model fixtures/models/guidance.onnx --data target/dataset

input.npy   uint8 (3, 224, 224): the encoding of the first test sample, built in Python
output.npy  float32 (2, 224, 224): onnxruntime's probabilities for it
wide_input.npy, wide_output.npy
            the same input padded with obstacles to 3 x 256 x 288 and onnxruntime's output:
            the Rust predictor runs frames of other sizes than 224 (FramePolicy::Native)
sample.json the sample's map (density, generator seed, margin) and start/goal, so the Rust
            test regenerates the map, encodes it and checks the encoding matches input.npy
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cnrrt_train.data import Dataset  # noqa: E402


def write_parity(model: Path, data: Dataset, out: Path, reference=None):
    import onnxruntime as ort

    out.mkdir(parents=True, exist_ok=True)
    i = int(data.indices("test")[0])
    x = data.encode(i)[None]
    got = ort.InferenceSession(str(model)).run(None, {"input": x})[0].astype(np.float32)
    if reference is not None:
        diff = float(np.abs(got - reference(x)).max())
        assert diff <= 1e-4, f"onnxruntime differs from PyTorch by {diff}"
    m, sx, sy, gx, gy = (int(v) for v in data.samples[i])
    entry = data.index["map_list"][m]
    # uint8: channels 0-2 are 0 or 1; the walk channels (3, and 4 the octile one) are stored
    # as their bytes.
    as_bytes = lambda a: np.concatenate([a[:3], np.rint(a[3:] * 255)]).astype(np.uint8)
    np.save(out / "input.npy", as_bytes(x[0]))
    np.save(out / "output.npy", got[0])
    # A frame of another size: obstacles beyond the map (channel 1 = occupied), as the Rust
    # frame pads. Height 256, width 288, so a swapped axis would show.
    wide = np.zeros((1, x.shape[1], 256, 288), dtype=np.float32)
    wide[:, 1] = 1.0
    wide[:, :, :224, :224] = x
    wide_got = ort.InferenceSession(str(model)).run(None, {"input": wide})[0].astype(np.float32)
    np.save(out / "wide_input.npy", as_bytes(wide[0]))
    np.save(out / "wide_output.npy", wide_got[0])
    sample = {
        "density": entry["density"],
        "seed": entry["seed"],
        "margin": data.index["margin"],
        "start": [sx, sy],
        "goal": [gx, gy],
    }
    (out / "sample.json").write_text(json.dumps(sample, indent=2) + "\n")
    return sample


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--model", type=Path, default=Path("fixtures/models/guidance.onnx"))
    ap.add_argument("--data", type=Path, default=Path("target/dataset"))
    args = ap.parse_args()
    sample = write_parity(args.model, Dataset(args.data), args.model.parent / "parity")
    print(f"wrote {args.model.parent / 'parity'} for {sample}")


if __name__ == "__main__":
    main()
