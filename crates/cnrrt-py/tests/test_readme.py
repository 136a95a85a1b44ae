"""The README's Python example runs as written and draws the path it planned."""
import re

import pytest

from _support import ROOT


def _readme_example() -> str:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text[text.index("## From Python"):]
    match = re.search(r"```python\n(.*?)```", section, re.S)
    assert match, "the README's Python section has no python block"
    return match.group(1)


def test_the_readme_example_plans_and_plots(tmp_path, monkeypatch):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    # The example names fixtures relative to the repository root and saves plan.png in the
    # current folder: run it in a scratch folder that sees the fixtures.
    (tmp_path / "fixtures").symlink_to(ROOT / "fixtures")
    monkeypatch.chdir(tmp_path)
    scope: dict = {}
    exec(compile(_readme_example(), "README.md", "exec"), scope)
    r, m = scope["r"], scope["m"]
    assert r.success and r.planner == "convex-neural-rrt-star"
    assert tuple(r.path[0]) == (82.0, 26.0) and tuple(r.path[-1]) == (206.0, 116.0)
    assert m.planning.shape == (224, 224)
    png = tmp_path / "plan.png"
    assert png.is_file() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
