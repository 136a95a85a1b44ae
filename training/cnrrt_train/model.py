"""The guidance network: a small U-Net with two output channels.

Channel 0 is the waypoint-region mask (Convex-Neural RRT*), channel 1 the path-region mask
(Neural RRT*, Neural Informed RRT*). One network serves all three learned planners: one
inference per query, one training run, and the two tasks share what they must learn (where
the shortest path goes).

Sized for tract on one CPU core (issue: <= 30 ms per 224x224 map): a stride-2 stem so the
encoder starts at 112x112, four downsamplings to a 7x7 bottleneck (receptive field larger
than the map, so the network can see start, goal and the obstacles between them), one 3x3
convolution per decoder level, and ConvTranspose upsampling (tract runs bilinear Resize
slowly). Batch norm folds into the convolutions at export.
"""

import torch
from torch import nn


def conv_bn(cin: int, cout: int, stride: int = 1) -> nn.Sequential:
    return nn.Sequential(
        nn.Conv2d(cin, cout, 3, stride=stride, padding=1, bias=False),
        nn.BatchNorm2d(cout),
        nn.ReLU(inplace=True),
    )


class UNet(nn.Module):
    """Input (N, 3, 224, 224) in the dataset's encoding; output (N, 2, 224, 224) logits."""

    def __init__(self, base: int = 16, outputs: int = 2):
        super().__init__()
        c = [base, base * 2, base * 4, base * 8, base * 16]
        self.stem = conv_bn(3, c[0], stride=2)  # 112
        self.enc = nn.ModuleList(
            [nn.Sequential(conv_bn(c[0], c[0]), conv_bn(c[0], c[0]))]
            + [
                nn.Sequential(conv_bn(c[i - 1], c[i]), conv_bn(c[i], c[i]))
                for i in range(1, 5)
            ]
        )  # 112, 56, 28, 14, 7
        self.pool = nn.MaxPool2d(2)
        self.up = nn.ModuleList(
            [nn.ConvTranspose2d(c[i + 1], c[i], 2, stride=2) for i in range(4)]
        )
        self.dec = nn.ModuleList([conv_bn(2 * c[i], c[i]) for i in range(4)])
        self.head = nn.ConvTranspose2d(c[0], outputs, 2, stride=2)  # 224

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x = self.stem(x)
        skips = []
        for i, block in enumerate(self.enc):
            if i > 0:
                x = self.pool(x)
            x = block(x)
            skips.append(x)
        x = skips.pop()
        for i in reversed(range(4)):
            x = self.up[i](x)
            x = self.dec[i](torch.cat([x, skips[i]], dim=1))
        return self.head(x)


class Exported(nn.Module):
    """What ships: probabilities, not logits, so every consumer thresholds at 0.5."""

    def __init__(self, net: nn.Module):
        super().__init__()
        self.net = net

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.sigmoid(self.net(x))
