"""Renders docs/model.md from fixtures/models/guidance.json (written by train.py), the tables of
docs/results/guidance.md (written by `cargo run --release -p cnrrt-bench -- guidance`) and, when
present, the criterion medians of `cargo bench -p cnrrt-predict --bench predict`.

    python3 training/model_card.py        # only the standard library is used
"""

import json
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def median_ms(name):
    f = ROOT / "target/criterion" / name / "new/estimates.json"
    if not f.exists():
        return None
    return json.loads(f.read_text())["median"]["point_estimate"] / 1e6


def section(md: str, heading_start: str) -> str:
    """The text of the section of `md` whose heading starts with `heading_start` (up to the
    next heading), or the text before the first `## ` heading when `heading_start` is empty."""
    lines = md.splitlines()
    if not heading_start:
        body = []
        for line in lines[1:]:
            if line.startswith("## "):
                break
            body.append(line)
        return "\n".join(body).strip()
    out, inside = [], False
    for line in lines:
        if line.startswith("## "):
            if inside:
                break
            inside = line[3:].startswith(heading_start)
            continue
        if inside:
            out.append(line)
    return "\n".join(out).strip()


def main():
    card = json.loads((ROOT / "fixtures/models/guidance.json").read_text())
    d, t, test = card["dataset"], card["training"], card["test"]
    op = card.get("operating_point", {})
    size_mb = (ROOT / "fixtures/models" / card["model"]).stat().st_size / 1e6
    infer = median_ms("predict_224")
    load = median_ms("predictor_load/load_and_optimise")
    guidance_md = ROOT / "docs/results/guidance.md"
    guidance = guidance_md.read_text() if guidance_md.exists() else ""
    # The three sets of lowest recall in the benchmark's per-set table (set | recall | ...).
    per_set = []
    for line in section(guidance, "`fixtures/models/guidance.onnx` per set").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) > 2:
            try:
                per_set.append((float(cells[1]), cells[0]))
            except ValueError:
                pass
    lowest_sets = (
        ", ".join(f"{name} ({recall:.2f})" for recall, name in sorted(per_set)[:3])
        if per_set
        else "the sets of docs/results/guidance.md"
    )
    hist = "\n".join(
        f"| {h['epoch']} | {h['train_loss']:.4f} | {h['waypoint_iou']:.3f} | {h['path_iou']:.3f} | "
        f"{h['waypoint_recall']:.3f} | {h['seconds']:.0f} |"
        for h in card["history"]
    )
    # The first part of this run was a candidate run of scripts/train_candidates.sh, whose
    # checkpoint predates the record of commands.
    for part in t.get("parts") or []:
        if part["command"] == "(not recorded by this checkpoint)":
            part["command"] = "(the 2-epoch candidate run of scripts/train_candidates.sh; its checkpoint predates the record of commands)"
    parts = t.get("parts") or [{"command": card["command"], "first_epoch": 1, "last_epoch": t["epochs"],
                                "seconds": t["seconds"], "lr": t["lr"]}]
    parts_text = "\n".join(
        f"  {i + 1}. epochs {p['first_epoch']}–{p['last_epoch']}, {p['seconds'] / 60:.1f} min, "
        f"learning rate {p.get('lr', 1e-3):g}: `{p['command']}`"
        for i, p in enumerate(parts)
    )
    # The rate of each run of parts, in their order; parts before the rate was recorded ran
    # at the default, 10⁻³ (the paper's).
    spans = []
    for p in parts:
        rate = p.get("lr", 1e-3)
        if spans and spans[-1][0] == rate:
            spans[-1][2] = p["last_epoch"]
        else:
            spans.append([rate, p["first_epoch"], p["last_epoch"]])
    rates = [rate for rate, _, _ in spans]

    def rate_name(rate):
        return f"{rate:g}" + (" (the paper's)" if rate == 1e-3 else "")

    rate_text = (
        f"learning rate {rate_name(rates[0])}" if len(spans) == 1
        else "learning rate " + ", then ".join(f"{rate_name(r)} for epochs {a}–{b}" for r, a, b in spans)
    )
    corner_term = (
        f"; the last part adds the corner term at weight {t['corner_weight']:g} (a class-balanced "
        f"BCE of the waypoint channel at the convex corners, positive weight "
        f"{t['corner_pos_weight']:.2f}; `train.py --corner-weight`)"
        if t.get("corner_weight")
        else ""
    )
    # Continuing keeps the last part's loss.
    corner_flag = f" --corner-weight {t['corner_weight']:g}" if t.get("corner_weight") else ""
    families = ", ".join(d.get("families") or []) or "none"
    # The city files of the crops; datasets written before index.json named them cropped
    # Berlin_0_1024 alone (docs/dataset.md).
    city_files = d.get("cities") or ["Berlin_0_1024.map"]
    crops = ", ".join(f"`{c}`" for c in city_files)
    threshold_text = (
        f"0.5 after a waypoint logit shift of {op['waypoint_logit_offset']:+.3f} (validation recall "
        f"{100 * op['recall_target']:.0f} %)"
        if op.get("recall_target")
        else "0.5 on the network's probabilities (a calibrated logit shift was measured, not shipped)"
    )
    if op.get("recall_target"):
        operating_point = (
            f"the waypoint logits are shifted by **{op['waypoint_logit_offset']:+.3f}** inside the "
            f"exported graph, chosen on the validation split so that threshold 0.5 covers "
            f"{100 * op['recall_target']:.0f} % of its LTA* waypoints (`train.py --recall-target`); "
            "the path channel is not shifted."
        )
    else:
        # The shifted export of scripts/train_candidates.sh, when it has run here.
        shifted_file = ROOT / "target/candidates/v5-recall-0.95/guidance.json"
        shifted = ""
        if shifted_file.exists():
            sop = json.loads(shifted_file.read_text())["operating_point"]
            shifted = (f" ({sop['validation']['waypoint_recall']:.2f} on the validation split at "
                       f"{sop['waypoint_logit_offset']:+.2f})")
        negative = shifted_file.exists() and sop["waypoint_logit_offset"] < 0
        operating_point = (
            "the network's own probabilities at threshold 0.5 (no logit shift, `train.py "
            f"--recall-target 0`). "
            + (
                f"It already covers more than 95 % of the validation split's waypoints: the "
                f"export calibrated to 0.95{shifted} lowers the threshold's reach, and is a row "
                "of the candidate table. Shifting for higher recall cost the earlier networks "
                "paper-profile success on the tuning collection (docs/decisions.md, \"City crops "
                "at three scales\")."
                if negative
                else f"Shifting the waypoint logits buys recall{shifted} but costs the paper "
                "profile's Convex-Neural RRT* success; the choice was made on the tuning "
                "collection (docs/decisions.md, \"City crops at three scales\"; the shifted model "
                "is a row of the candidate table)."
            )
        )
    speed = (
        f"- Inference on one 224×224 map, one core (tract 0.23, criterion median of "
        f"`cargo bench -p cnrrt-predict --bench predict`): **{infer:.2f} ms**; loading, optimising "
        f"and the warm-up run: {load:.1f} ms.\n"
        if infer is not None and load is not None
        else "- Inference speed: run `cargo bench -p cnrrt-predict --bench predict`, then this script.\n"
    )
    walk = card.get("in_channels", 3) == 4
    walk_flag = " --walk-channel" if walk else ""
    walk_median = median_ms("walk_channel_224")
    walk_ms = f"{walk_median:.2f} ms, criterion `walk_channel_224`" if walk_median else "see `walk_channel_224`"
    encoding = "`cnrrt_dataset::encode_input_with_walk`" if walk else "`cnrrt_dataset::encode_input`"
    walk_note = (
        " The walk channel says how little a 4-connected walk from the start to the goal must\n"
        "  detour to pass through each cell (docs/dataset.md): the global route through a maze, which a\n"
        f"  network of this size cannot see across, comes from two breadth-first searches ({walk_ms}\n"
        "  at 224², inside the inference time). The planners are unchanged: the paper profile's algorithm\n"
        "  and parameters are the paper's, and only the network reads more than the paper's did\n"
        "  (docs/decisions.md, \"The walk channel\")."
        if walk
        else ""
    )
    text = f"""# Model card: `fixtures/models/{card['model']}`

Regenerate this card: `python3 training/model_card.py` (reads `fixtures/models/guidance.json`,
which the training command writes, `docs/results/guidance.md`, which
`cargo run --release -p cnrrt-bench -- guidance --models …` writes, and the criterion results of
`cargo bench -p cnrrt-predict --bench predict`).

## What it is
- {card['architecture']}; {card['parameters']:,} parameters; {size_mb:.1f} MB.
- Input: {card['input']} — the encoding of {encoding}, built on the
  *planning* grid (inflated by the margin).{walk_note} Height and width are free in the file: the network
  is fully convolutional, so the predictor can run it on frames other than 224 × 224
  (`cnrrt_predict::FramePolicy`, below).
- Output: `1×2×H×W` probabilities (a sigmoid is part of the graph). Channel 0: waypoint
  regions, for Convex-Neural RRT*; channel 1: path regions, for Neural RRT* and Neural Informed
  RRT*. The planners threshold at 0.5. One network with two channels rather than the paper's two
  models: one inference serves all three planners and one training run fits the machine
  (docs/decisions.md).
- Operating point: {operating_point}
- Trained from scratch. The paper's encoder is a frozen ImageNet ResNet50; pretrained weights
  cannot be downloaded here, and a ResNet50 would not meet the CPU budget in tract.

## Data
- `cnrrt dataset` with families {families} (docs/dataset.md has the command; first seed
  {d['first_seed']}): {d['maps']} maps of 224×224 — the generator's sparse, medium and hard
  polygon maps, and the families thin walls, mazes (1–3-cell walls), curved obstacles, rooms
  joined by doors, and 224 × 224 crops of {crops} in turn, at each map's own scale, in 8
  orientations — up to 10 valid, reachable start–goal pairs each, {d['samples']} samples,
  generated in {d['generation_seconds']:.0f} s on 2 cores.
- Cities: Berlin is trained on; Boston and Paris are held out (they are the city-crop
  evaluation family, `fixtures/families/city-crop`). The evaluation families use seeds 1–20,
  the dataset seeds {d['first_seed']} upwards.
- Labels from the exact LTA* path: waypoint mask = discs of radius 6 around the intermediate
  waypoints; path mask = the path's supercover widened by 3 cells (docs/dataset.md).
- Splits by map (map i: validation when i % 10 = 8, test when i % 10 = 9):
  {d['train_samples']} training, {d['val_samples']} validation, {d['test_samples']} test samples.
  The 18 benchmark maps (seeds 101–306) are not in any split.

## Training
- Installed with `python3 -m venv .venv && .venv/bin/pip install -r training/requirements.txt`
  (pinned versions; `training/requirements.lock` has the full list).
- One command trains, calibrates, exports and writes the record this card reads; this model was
  trained in {len(parts)} part(s), each resuming the checkpoint the previous one wrote:
{parts_text}
  Each part's command names the dataset folder it read at the time; docs/dataset.md gives
  the command that wrote each dataset (the parts before the three-scale city crops read its
  earlier command's data).
- To continue training: `.venv/bin/python training/train.py --data target/dataset --out
  fixtures/models --resume fixtures/models/checkpoint.pt --epochs N{corner_flag}{walk_flag}` (N = the total epochs
  wanted; it goes on at the last part's learning rate, {rates[-1]:g}, unless `--lr` names
  another). The committed `fixtures/models/checkpoint.pt` holds the weights, Adam's state, the
  random state and the history, so the continued run is the run a longer schedule would have
  made; `--max-minutes M` ends a part after the first epoch past M minutes.
- Adam, {rate_text}, batch {t['batch']}, {t['epochs']} epochs in all, seed
  {t['seed']}, the 8 square symmetries as augmentation; loss = BCE with positive weights
  {', '.join(f'{w:.1f}' for w in t['pos_weight'])} (√(negatives/positives) per channel) + soft Dice{corner_term}.
- float32 on {t['threads']} CPU threads ({'bfloat16 autocast' if t['bf16_autocast'] else 'no bfloat16: it is 7× slower on this CPU'}):
  {t['seconds'] / 60:.1f} minutes of training in all. Versions: {', '.join(f'{k} {v}' for k, v in card['versions'].items())}.

| epoch | train loss | val IoU waypoint | val IoU path | val waypoint recall (offset 0) | seconds |
|---|---|---|---|---|---|
{hist}

## Test split ({test['samples']} samples, {test['waypoints']} LTA* waypoints)
- Recall of LTA* waypoints (share whose cell the thresholded waypoint mask covers), at the
  shipped operating point: **{test['waypoint_recall']:.3f}** (without the offset:
  {card.get('test_uncalibrated', test)['waypoint_recall']:.3f}).
- IoU of the waypoint mask: **{test['waypoint_iou']:.3f}**; of the path mask: **{test['path_iou']:.3f}**.
- Parity: onnxruntime and PyTorch agree within 1e-4 at export; the Rust tests in
  `cnrrt-predict/tests/predict.rs` run tract on `fixtures/models/parity/input.npy` (224 × 224)
  and `wide_input.npy` (256 × 288) and check onnxruntime's outputs within 1e-4, and check that
  the Python input equals the Rust encoding of the same regenerated sample.

## Candidate architectures
From `docs/results/guidance.md` (`scripts/train_candidates.sh` makes every model and runs it).
`v2-2-epochs` and `unet-8-s4-2-epochs` were trained for the same 2 epochs on the dataset of
the shipped network's first 12 epochs (city crops of Berlin_0_1024 alone); the shipped model
is `v2-2-epochs` trained on to 12 epochs there and 4 more on this card's dataset with the
corner term (its history above); `v3-recall-0.95` is the shipped network with the waypoint
logits shifted to cover 95 % of the validation split's waypoints; `second-model` is the
model this one replaces (the same network after its 12 epochs, docs/decisions.md "City
crops at three scales") and `first-model` the one before it (the stride-2, base-12 U-Net
trained on 6 344 polygon-map samples). The time of architectures not trained
(random weights: the time does not depend on them) is in docs/decisions.md
(`scripts/candidate_timings.sh`).

{section(guidance, '') if guidance else '(run the guidance benchmark)'}

## Maps larger than 224
{section(guidance, 'Maps larger than 224') if guidance else '(run the guidance benchmark)'}

## Departures from the paper's training
The paper (§3.6) trains its predictor on 4 000 maps × 10 pairs with a frozen ImageNet ResNet50
encoder; nothing pretrained can be downloaded here and training must fit two CPU cores, so:

| | the paper | this model |
|---|---|---|
| data | 4 000 maps, 40 000 samples | {d['maps']} maps, {d['samples']} samples ({d['train_samples']} for training), polygon maps and five other families |
| epochs | 100 | {t['epochs']} |
| batch | 128 | {t['batch']} |
| optimiser | Adam, learning rate 10⁻³ | {t['optimizer']}, learning rate {', then '.join(f'{r:g}' for r in rates)} |
| loss | cross-entropy with class-balancing weights | BCE with positive weights {', '.join(f'{w:.1f}' for w in t['pos_weight'])} (√(negatives/positives) per channel) + soft Dice |
| encoder | ResNet50 pretrained on ImageNet, frozen; only the decoder trained | a small U-Net trained from scratch ({card['architecture']}, {card['parameters']:,} parameters) |
| models | one U-Net per mask (224×224×1 output) | one U-Net with two output channels (waypoint and path regions) |
| threshold | not stated | {threshold_text} |

## Speed
{speed}- In the harness (docs/results/guidance.md): the first row of the candidate table.

## Known limits
- The planners check every edge exactly, so a poor prediction costs time or length, never
  validity.
- At threshold 0.5 the model misses some LTA* waypoints, most on {lowest_sets}
  (docs/results/guidance.md has recall per set). Under the paper
  profile, Convex-Neural RRT* then fails more often than with the label as its mask. The
  practical profile does not depend on it: 100 % with this model, the others and the label.
- At native resolution the network's view is its receptive field, not the whole map: on a
  1024 × 1024 map start and goal can be farther apart than the network sees (the frame-policy
  table measures what this costs).
- IoU is modest by design of the labels: the waypoint discs are small and an LTA* path often has
  near-equal alternatives; recall matters more for Convex-Neural RRT*, whose hull must cover the
  optimal path.
"""
    (ROOT / "docs/model.md").write_text(text)
    print("wrote docs/model.md")


if __name__ == "__main__":
    main()
