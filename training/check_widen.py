"""Checks `widen_input` (train.py --walk-channel on a 3-channel checkpoint): the widened network
computes exactly what the checkpoint's did, whatever the new channel holds, and Adam resumes
on the widened weights. Needs only torch; exits non-zero on a mismatch.

    .venv/bin/python training/check_widen.py
"""

import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cnrrt_train.model import UNet, widen_input  # noqa: E402


def main():
    torch.manual_seed(0)
    narrow = UNet(8, stem_stride=4)
    opt = torch.optim.Adam(narrow.parameters(), lr=1e-3)
    # One step, so Adam has moments to widen.
    narrow(torch.rand(2, 3, 64, 64)).mean().backward()
    opt.step()
    state, opt_state = narrow.state_dict(), opt.state_dict()
    widen_input(state, opt_state, 4)
    wide = UNet(8, stem_stride=4, in_channels=4)
    wide.load_state_dict(state)
    wide_opt = torch.optim.Adam(wide.parameters(), lr=1e-3)
    wide_opt.load_state_dict(opt_state)
    narrow.eval(), wide.eval()
    x = torch.rand(3, 4, 64, 64)
    with torch.no_grad():
        diff = (wide(x) - narrow(x[:, :3])).abs().max().item()
    assert diff == 0.0, f"the widened network differs by {diff}"
    assert wide_opt.state_dict()["state"][0]["exp_avg"].shape[1] == 4
    # And it trains on: a step moves the new channel's weights.
    wide.train()
    wide(x).mean().backward()
    wide_opt.step()
    assert wide.stem[0].weight[:, 3].abs().sum() > 0
    print(f"widened 3 -> 4 channels: outputs equal (max diff {diff}), Adam resumes")


if __name__ == "__main__":
    main()
