"""Checks the full-resolution refinement (train.py --refine on a checkpoint without one): the
grown network computes exactly what the checkpoint's did, Adam resumes on the checkpoint's
group and trains the refinement as a second group, and a step moves the refinement. Needs
only torch; exits non-zero on a mismatch.

    python training/check_refine.py   # a Python with training/requirements.lock installed
"""

import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cnrrt_train.model import UNet  # noqa: E402


def main():
    torch.manual_seed(0)
    plain = UNet(8, stem_stride=4, in_channels=4)
    opt = torch.optim.Adam(plain.parameters(), lr=1e-3)
    # One step, so Adam has moments to carry over.
    plain(torch.rand(2, 4, 64, 64)).mean().backward()
    opt.step()
    state, opt_state = plain.state_dict(), opt.state_dict()

    grown = UNet(8, stem_stride=4, in_channels=4, refine=8)
    missing, unexpected = grown.load_state_dict(state, strict=False)
    assert not unexpected and missing and all(k.startswith("refine.") for k in missing), (missing, unexpected)
    grown_opt = torch.optim.Adam([{"params": grown.base_parameters()}], lr=1e-3)
    grown_opt.load_state_dict(opt_state)
    grown_opt.add_param_group({"params": list(grown.refine.parameters()), "lr": 1e-3})
    plain.eval(), grown.eval()
    x = torch.rand(3, 4, 64, 64)
    with torch.no_grad():
        diff = (grown(x) - plain(x)).abs().max().item()
    assert diff == 0.0, f"the grown network differs by {diff}"
    # The first group's moments are the checkpoint's, parameter for parameter.
    for a, b in zip(opt_state["state"].values(), grown_opt.state_dict()["state"].values()):
        assert torch.equal(a["exp_avg"], b["exp_avg"])
    # Two steps train on: the first moves the zero-started last convolution, the second the
    # refinement's first convolution too (its gradient is zero while the last one is).
    grown.train()
    first = grown.refine[0].weight.detach().clone()
    for _ in range(2):
        grown_opt.zero_grad()
        (grown(x) - 1).pow(2).mean().backward()
        grown_opt.step()
    assert grown.refine[2].weight.abs().sum() > 0
    assert not torch.equal(grown.refine[0].weight, first)
    print(f"grew a refinement of 8 channels: outputs equal (max diff {diff}), Adam resumes, the refinement trains")


if __name__ == "__main__":
    main()
