"""Checks `finer_stem_state` (train.py --finer-stem): the stride-2 network's levels 1-4 get the
stride-4 network's levels 0-3, so from the second convolution of that level down to the
bottleneck and back up to the last shared decoder level the two networks compute exactly
the same thing; every other parameter of the stride-2 network is one the function names as
fresh. Needs only torch; exits non-zero on a mismatch.

    .venv/bin/python training/check_finer_stem.py
"""

import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cnrrt_train.model import UNet, finer_stem_state  # noqa: E402


def middle(net: UNet, first: int, h: torch.Tensor) -> torch.Tensor:
    """The network from the second convolution of encoder level `first` to the output of
    decoder level `first`, on features `h` of that level."""
    x = net.enc[first][1](h)
    skips = [x]
    for i in range(first + 1, net.levels):
        x = net.enc[i](net.pool(x))
        skips.append(x)
    x = skips.pop()
    for i in reversed(range(first, net.levels - 1)):
        x = net.up[i](x)
        x = net.dec[i](torch.cat([x, skips[i - first]], dim=1))
    return x


def main():
    torch.manual_seed(0)
    # The shipped shapes: stride 4, base 16, the walk channel.
    coarse = UNet(16, stem_stride=4, in_channels=4)
    # Batch norm away from its defaults, so a misplaced one shows.
    for m in coarse.modules():
        if isinstance(m, torch.nn.BatchNorm2d):
            m.running_mean.uniform_(-1, 1)
            m.running_var.uniform_(0.5, 2)
            m.weight.data.uniform_(0.5, 1.5)
            m.bias.data.uniform_(-0.5, 0.5)
    state, fresh = finer_stem_state(coarse.state_dict())
    fine = UNet(8, stem_stride=2, in_channels=4)
    missing, unexpected = fine.load_state_dict(state, strict=False)
    assert not unexpected, f"keys the stride-2 network lacks: {unexpected}"
    assert missing and all(k.startswith(tuple(fresh)) for k in missing), f"left out, not named fresh: {missing}"
    # (A missing batch counter is filled in by batch norm itself, so it is not reported.)
    named = {k for k in fine.state_dict() if k.startswith(tuple(fresh)) and not k.endswith("num_batches_tracked")}
    assert set(missing) == named, f"named fresh but mapped: {named - set(missing)}"
    coarse.eval(), fine.eval()
    h = torch.rand(2, 16, 32, 32)
    with torch.no_grad():
        diff = (middle(coarse, 0, h) - middle(fine, 1, h)).abs().max().item()
    assert diff == 0.0, f"the shared levels differ by {diff}"
    print(f"finer stem: {len(state)} tensors mapped, {len(missing)} fresh; shared levels equal (max diff {diff})")


if __name__ == "__main__":
    main()
