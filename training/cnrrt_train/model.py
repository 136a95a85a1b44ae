"""The guidance network: a small U-Net with two output channels.

Channel 0 is the waypoint-region mask (Convex-Neural RRT*), channel 1 the path-region mask
(Neural RRT*, Neural Informed RRT*). One network serves all three learned planners: one
inference per query, one training run, and the two tasks share what they must learn (where
the shortest path goes).

Sized for tract on one CPU core: a strided stem so the encoder starts below the map's
resolution, four downsamplings to the bottleneck (at 224x224 with a stride-2 stem, 7x7: a
receptive field larger than the map, so the network sees start, goal and the obstacles between
them), one convolution per decoder level, and ConvTranspose upsampling (tract runs bilinear
Resize slowly). Batch norm folds into the convolutions at export. The network is fully
convolutional: it runs on any side that is a multiple of 16 x stem stride.

Architectures (`ARCHITECTURES`, chosen with `train.py --arch`; measured in docs/model.md):
  unet      3x3 convolutions throughout (the first shipped model, base 12)
  unet-sep  depthwise-separable convolutions (3x3 depthwise, then 1x1) after the stem
"""

import torch
from torch import nn


def conv_bn(cin: int, cout: int, stride: int = 1) -> nn.Sequential:
    return nn.Sequential(
        nn.Conv2d(cin, cout, 3, stride=stride, padding=1, bias=False),
        nn.BatchNorm2d(cout),
        nn.ReLU(inplace=True),
    )


def separable_bn(cin: int, cout: int) -> nn.Sequential:
    """3x3 depthwise then 1x1 pointwise: about 9/cout + 1/9 of a full 3x3's multiply-adds."""
    return nn.Sequential(
        nn.Conv2d(cin, cin, 3, padding=1, groups=cin, bias=False),
        nn.BatchNorm2d(cin),
        nn.ReLU(inplace=True),
        nn.Conv2d(cin, cout, 1, bias=False),
        nn.BatchNorm2d(cout),
        nn.ReLU(inplace=True),
    )


ARCHITECTURES = ("unet", "unet-sep")


class UNet(nn.Module):
    """Input (N, C, H, W) in the dataset's encoding (C = 3, or 4 with the walk channel);
    output (N, 2, H, W) logits."""

    def __init__(
        self, base: int = 16, outputs: int = 2, arch: str = "unet", stem_stride: int = 2,
        levels: int | None = None, in_channels: int = 3, refine: int = 0,
    ):
        super().__init__()
        if arch not in ARCHITECTURES:
            raise ValueError(f"unknown architecture {arch!r}; expected one of {ARCHITECTURES}")
        if stem_stride not in (2, 4):
            raise ValueError(f"stem stride {stem_stride}: expected 2 or 4")
        block = conv_bn if arch == "unet" else separable_bn
        # Levels so that a 224 map reaches a 7x7 bottleneck: 5 after a stride-2 stem, 4 after
        # a stride-4 one.
        levels = levels or (5 if stem_stride == 2 else 4)
        self.arch, self.base, self.stem_stride, self.levels = arch, base, stem_stride, levels
        self.in_channels = in_channels
        c = [base * 2**i for i in range(levels)]
        if stem_stride == 2:
            self.stem = conv_bn(in_channels, c[0], stride=2)
        else:
            # A 4x4 patch per output cell, every map cell seen (a 3x3 kernel at stride 4 would
            # skip cells, and with them one-cell walls).
            self.stem = nn.Sequential(
                nn.Conv2d(in_channels, c[0], 4, stride=4, bias=False), nn.BatchNorm2d(c[0]), nn.ReLU(inplace=True)
            )
        self.enc = nn.ModuleList(
            [nn.Sequential(block(c[0], c[0]), block(c[0], c[0]))]
            + [nn.Sequential(block(c[i - 1], c[i]), block(c[i], c[i])) for i in range(1, levels)]
        )
        self.pool = nn.MaxPool2d(2)
        self.up = nn.ModuleList(
            [nn.ConvTranspose2d(c[i + 1], c[i], 2, stride=2) for i in range(levels - 1)]
        )
        self.dec = nn.ModuleList([block(2 * c[i], c[i]) for i in range(levels - 1)])
        self.head = nn.ConvTranspose2d(c[0], outputs, stem_stride, stride=stem_stride)
        # Optional full-resolution refinement: two 3x3 convolutions over the head's logits
        # and the input, added to the logits. The stride-4 head places a region in 4x4
        # blocks; this sees every cell. Its last convolution starts at zero, so a network
        # grown from a checkpoint computes exactly the checkpoint's output at first.
        self.refine_channels = refine
        if refine:
            self.refine = nn.Sequential(
                nn.Conv2d(outputs + in_channels, refine, 3, padding=1), nn.ReLU(inplace=True),
                nn.Conv2d(refine, outputs, 3, padding=1),
            )
            nn.init.zeros_(self.refine[2].weight)
            nn.init.zeros_(self.refine[2].bias)

    def describe(self) -> str:
        kind = "3x3 convolutions" if self.arch == "unet" else "depthwise-separable convolutions"
        return (
            f"U-Net ({self.arch}), {kind}, stride-{self.stem_stride} stem, {self.levels} levels, "
            f"base {self.base} channels, ConvTranspose upsampling"
            + (", input with the walk channel" if self.in_channels == 4 else "")
            + (", input with the walk and octile walk channels" if self.in_channels == 5 else "")
            + (f", a full-resolution refinement of {self.refine_channels} channels" if self.refine_channels else "")
        )

    def base_parameters(self) -> list:
        """The parameters of the network without the refinement, in registration order (the
        optimiser's first group, as a checkpoint without refinement has it)."""
        return [p for name, p in self.named_parameters() if not name.startswith("refine.")]

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        inputs = x
        x = self.stem(x)
        skips = []
        for i, block in enumerate(self.enc):
            if i > 0:
                x = self.pool(x)
            x = block(x)
            skips.append(x)
        x = skips.pop()
        for i in reversed(range(self.levels - 1)):
            x = self.up[i](x)
            x = self.dec[i](torch.cat([x, skips[i]], dim=1))
        logits = self.head(x)
        if self.refine_channels:
            logits = logits + self.refine(torch.cat([logits, inputs], dim=1))
        return logits


def widen_input(net_state: dict, optimizer_state: dict, channels: int) -> None:
    """Grows a checkpoint's first convolution (`stem.0`, the network's first parameter) to
    `channels` inputs in place, the new ones at weight zero, so the widened network computes
    exactly what the checkpoint's did until training moves them. Adam's moments for that
    weight grow the same way (zeros: no history yet)."""
    key = "stem.0.weight"
    w = net_state[key]
    extra = channels - w.shape[1]
    if extra <= 0:
        return
    grow = lambda t: torch.cat([t, t.new_zeros(t.shape[0], extra, *t.shape[2:])], dim=1)
    net_state[key] = grow(w)
    first = optimizer_state["state"].get(0)
    if first is not None:
        for k in ("exp_avg", "exp_avg_sq"):
            assert first[k].shape == w.shape, "the optimiser's first parameter is not the stem"
            first[k] = grow(first[k])


class Exported(nn.Module):
    """What ships: probabilities, not logits, so every consumer thresholds at 0.5.

    `offset` (one per channel) is added to the logits before the sigmoid: the operating point
    calibrated on the validation split (train.py), so that the planners' fixed 0.5 threshold
    meets the waypoint-recall target.
    """

    def __init__(self, net: nn.Module, offset: torch.Tensor | None = None):
        super().__init__()
        self.net = net
        self.register_buffer("offset", torch.zeros(2) if offset is None else offset.float())

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.sigmoid(self.net(x) + self.offset.view(1, -1, 1, 1))


def finer_stem_state(coarse: dict) -> tuple[dict, list[str]]:
    """A stride-4 checkpoint's weights placed in the stride-2 network of half its base
    (`train.py --finer-stem`): the stride-2 network's levels 1-4 have the stride-4 network's
    levels 0-3 exactly (same channels, same resolution), so they start from them, and only
    the new full-resolution level, the stem, the first convolution of level 1 (it reads
    base/2 channels, not base) and the head start fresh. Returns the mapped state and the
    name prefixes of the stride-2 network's parameters it leaves fresh."""
    shifted = {}
    for key, value in coarse.items():
        part, rest = key.split(".", 1) if "." in key else (key, "")
        if part in ("enc", "up", "dec"):
            level, tail = rest.split(".", 1)
            level = int(level)
            # Level 0's first convolution read the stride-4 stem's base channels; the stride-2
            # network's level 1 reads the new level's base/2.
            if part == "enc" and level == 0 and tail.startswith("0."):
                continue
            shifted[f"{part}.{level + 1}.{tail}"] = value
    fresh_prefixes = ["stem.", "enc.0.", "enc.1.0.", "up.0.", "dec.0.", "head."]
    return shifted, fresh_prefixes
