"""The summary of scripts/python_builds.sh (compare_builds.py) reads part (g)'s tables back
and reports each build's figure, which is lower and by how much, as the tables say: a
one-round smoke run of part (g) with the shipped model (no time is asserted)."""
import io
import math
import sys
from contextlib import redirect_stdout

from _support import ROOT

if ROOT is not None:
    sys.path.insert(0, str(ROOT / "crates" / "cnrrt-py" / "benches"))
import bench_overhead  # noqa: E402
import compare_builds  # noqa: E402


def _run(tmp_path, name: str) -> dict:
    text = bench_overhead.floor_part(ROOT, rounds=1)
    (tmp_path / f"{name}-1.md").write_text(f"| extension | {name}.so |\n\n{text}\n")
    return compare_builds.part_g(tmp_path / f"{name}-1.md")


def test_the_build_summary_reads_back_every_row_of_part_g(tmp_path, monkeypatch, shipped_model):
    monkeypatch.chdir(ROOT)  # part (g) opens the fixtures and finds the model from the root
    a, b = _run(tmp_path, "release"), _run(tmp_path, "wheel")
    assert set(a) == set(compare_builds.ROWS) == set(b)
    assert all(math.isfinite(v) for v in [*a.values(), *b.values()])
    out = io.StringIO()
    monkeypatch.setattr(sys, "argv", ["compare_builds.py", str(tmp_path), "1", "release", "wheel"])
    with redirect_stdout(out):
        assert compare_builds.main() == 0
    table = {line.split("|")[1].strip(): [c.strip() for c in line.split("|")[2:-1]]
             for line in out.getvalue().splitlines() if line.startswith("| ") and line.count("|") == 6}
    assert "| release | release.so |" in out.getvalue() and "| wheel | wheel.so |" in out.getvalue()
    for row, label in compare_builds.ROWS.items():
        # One round: each median is that round's figure; "lower" and the difference follow.
        cells = table[label]
        assert float(cells[0]) == a[row] and float(cells[1]) == b[row]
        assert cells[2] == f"{int(b[row] < a[row])} of 1"
        assert abs(float(cells[3]) - (b[row] - a[row])) < 0.006
