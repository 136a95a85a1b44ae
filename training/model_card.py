"""Renders docs/model.md from fixtures/models/guidance.json (written by train.py) and, when
present, the criterion medians of `cargo bench -p cnrrt-predict --bench predict`.

    .venv/bin/python training/model_card.py        # or plain python3: only the stdlib is used
"""

import json
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def median_ms(name):
    f = ROOT / "target/criterion" / name / "new/estimates.json"
    if not f.exists():
        return None
    return json.loads(f.read_text())["median"]["point_estimate"] / 1e6


def main():
    card = json.loads((ROOT / "fixtures/models/guidance.json").read_text())
    d, t, test = card["dataset"], card["training"], card["test"]
    size_mb = (ROOT / "fixtures/models" / card["model"]).stat().st_size / 1e6
    infer = median_ms("predict_224")
    load = median_ms("predictor_load/load_and_optimise")
    hist = "\n".join(
        f"| {h['epoch']} | {h['train_loss']:.4f} | {h['waypoint_iou']:.3f} | {h['path_iou']:.3f} | "
        f"{h['waypoint_recall']:.3f} | {h['seconds']:.0f} |"
        for h in card["history"]
    )
    speed = (
        f"- Inference on one 224×224 map, one core (tract 0.23, criterion median): "
        f"**{infer:.1f} ms**; loading and optimising the model: {load:.0f} ms.\n"
        if infer is not None and load is not None
        else "- Inference speed: run `cargo bench -p cnrrt-predict --bench predict`, then this script.\n"
    )
    text = f"""# Model card: `fixtures/models/{card['model']}`

Regenerate this card: `python3 training/model_card.py` (reads `fixtures/models/guidance.json`,
which the training command writes, and the criterion results of
`cargo bench -p cnrrt-predict --bench predict`).

## What it is
- {card['architecture']}; {card['parameters']:,} parameters; {size_mb:.1f} MB.
- Input: {card['input']} — the encoding of `cnrrt_dataset::encode_input`, built on the
  *planning* grid (inflated by the margin).
- Output: `1×2×224×224` probabilities (a sigmoid is part of the graph). Channel 0: waypoint
  regions, for Convex-Neural RRT*; channel 1: path regions, for Neural RRT* and Neural Informed
  RRT*. The planners threshold at 0.5. One network with two channels rather than the paper's two
  models: one inference serves all three planners and one training run fits the machine
  (docs/decisions.md).
- Trained from scratch. The paper's encoder is a frozen ImageNet ResNet50; pretrained weights
  cannot be downloaded here, and a ResNet50 would not meet the 30 ms CPU budget in tract.

## Data
- `cnrrt dataset --out target/dataset --maps {d['maps']} --pairs 10` (first seed {d['first_seed']}):
  {d['maps']} procedurally generated 224×224 maps (sparse, medium, hard in turn; convex and
  concave obstacles), up to 10 valid, reachable start–goal pairs each, {d['samples']} samples,
  generated in {d['generation_seconds']:.0f} s on 2 cores.
- Labels from the exact LTA* path: waypoint mask = discs of radius 6 around the intermediate
  waypoints; path mask = the path's supercover widened by 3 cells (docs/dataset.md).
- Splits by map (map i: validation when i % 10 = 8, test when i % 10 = 9):
  {d['train_samples']} training, {d['val_samples']} validation, {d['test_samples']} test samples.
  The 18 benchmark maps (seeds 101–306) are not in any split.

## Training
- Command: `.venv/bin/python {card['command']}` after
  `python3 -m venv .venv && .venv/bin/pip install -r training/requirements.txt`.
- Adam, learning rate {t['lr']} (the paper's), batch {t['batch']}, {t['epochs']} epochs, seed
  {t['seed']}, the 8 square symmetries as augmentation; loss = BCE with positive weights
  {', '.join(f'{w:.1f}' for w in t['pos_weight'])} (√(negatives/positives) per channel) + soft Dice.
- float32 on {t['threads']} CPU threads ({'bfloat16 autocast' if t['bf16_autocast'] else 'no bfloat16: it is 7× slower on this CPU'}):
  {t['seconds'] / 60:.1f} minutes. Versions: {', '.join(f'{k} {v}' for k, v in card['versions'].items())}.

| epoch | train loss | val IoU waypoint | val IoU path | val waypoint recall | seconds |
|---|---|---|---|---|---|
{hist}

## Test split ({test['samples']} samples, {test['waypoints']} LTA* waypoints)
- IoU of the waypoint mask: **{test['waypoint_iou']:.3f}**; of the path mask: **{test['path_iou']:.3f}**.
- Recall of LTA* waypoints (share whose cell the thresholded waypoint mask covers):
  **{test['waypoint_recall']:.3f}**.
- Parity: onnxruntime and PyTorch agree within 1e-4 at export; the Rust test
  `cnrrt-predict/tests/predict.rs` runs tract on `fixtures/models/parity/input.npy` and checks
  `output.npy` within 1e-4, and checks that the Python input equals the Rust encoding of the same
  regenerated sample.

## Departures from the paper's training
The paper (§3.6) trains its predictor on 4 000 maps × 10 pairs with a frozen ImageNet ResNet50
encoder; nothing pretrained can be downloaded here and training must fit two CPU cores, so:

| | the paper | this model |
|---|---|---|
| data | 4 000 maps, 40 000 samples | {d['maps']} maps, {d['samples']} samples ({d['train_samples']} for training) |
| epochs | 100 | {t['epochs']} |
| batch | 128 | {t['batch']} |
| optimiser | Adam, learning rate 10⁻³ | {t['optimizer']}, learning rate {t['lr']} |
| loss | cross-entropy with class-balancing weights | BCE with positive weights {', '.join(f'{w:.1f}' for w in t['pos_weight'])} (√(negatives/positives) per channel) + soft Dice |
| encoder | ResNet50 pretrained on ImageNet, frozen; only the decoder trained | a small U-Net trained from scratch (base 12 channels, {card['parameters']:,} parameters) |
| models | one U-Net per mask (224×224×1 output) | one U-Net with two output channels (waypoint and path regions) |
| threshold | not stated | 0.5 (the cnrrt choice, docs/decisions.md) |

## Speed
{speed}
## Known limits
- Trained on the generator's 224×224 maps with margin 2: obstacles of other shapes (real
  floor plans, cities) are out of distribution; the planners still check every edge exactly, so
  a poor prediction costs time or length, never validity.
- Larger maps are downscaled to 224 (a passage narrower than the scale factor may vanish in
  the model's view); smaller ones are padded with obstacles.
- IoU is modest by design of the labels: the waypoint discs are small and an LTA* path often has
  near-equal alternatives; recall matters more for Convex-Neural RRT*, whose hull must cover the
  optimal path (docs/results/neural-quality.md has the planning figures).
"""
    (ROOT / "docs/model.md").write_text(text)
    print("wrote docs/model.md")


if __name__ == "__main__":
    main()
