"""Plain helpers of the tests (no fixtures): the repository root, the `cnrrt` binary, the
fixture scenarios, the bad-input tests' split map, and one helper that checks an error crossed
the boundary as the right exception, not as a panic.

Set CNRRT_ROOT to run the tests from outside the repository, and CNRRT_BIN to point at a
`cnrrt` binary other than target/release/cnrrt.
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, Type

import numpy as np
import pytest


def _find_root() -> Optional[Path]:
    if os.environ.get("CNRRT_ROOT"):
        return Path(os.environ["CNRRT_ROOT"]).resolve()
    for start in (Path(__file__).resolve(), Path.cwd().resolve()):
        for d in [start, *start.parents]:
            if (d / "fixtures" / "maps" / "scenarios.json").is_file() and (d / "Cargo.toml").is_file():
                return d
    return None


ROOT = _find_root()
SHIPPED_MODEL = ROOT / "fixtures" / "models" / "guidance.onnx" if ROOT else None


def _find_cli() -> Optional[Path]:
    candidates = []
    if os.environ.get("CNRRT_BIN"):
        candidates.append(Path(os.environ["CNRRT_BIN"]))
    if os.environ.get("CARGO_TARGET_DIR"):
        candidates.append(Path(os.environ["CARGO_TARGET_DIR"]) / "release" / "cnrrt")
    if ROOT:
        candidates.append(ROOT / "target" / "release" / "cnrrt")
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return c.resolve()
    return None


CLI = _find_cli()


def run_cli(cli: Path, args: Sequence[str], timeout: float = 300) -> subprocess.CompletedProcess:
    """Runs the binary from the repository root; fails the test on a non-zero exit."""
    out = subprocess.run(
        [str(cli), *args], cwd=ROOT, capture_output=True, text=True, timeout=timeout
    )
    assert out.returncode == 0, f"cnrrt {' '.join(args)} failed: {out.stderr}"
    return out


def cli_json(cli: Path, args: Sequence[str]) -> Dict[str, Any]:
    return json.loads(run_cli(cli, args).stdout)


def scenario(scenarios: List[Dict[str, Any]], name: str) -> Dict[str, Any]:
    return next(s for s in scenarios if s["map"] == name)


def split_map() -> np.ndarray:
    """40 x 20: a wall at column 20 and a 3 x 3 block at rows 2..5, columns 5..8 (the map of
    the library's and the binary's bad-input tests)."""
    grid = np.zeros((20, 40), dtype=bool)
    grid[:, 20] = True
    grid[2:5, 5:8] = True
    return grid


def band_mask() -> np.ndarray:
    """The split map's stand-in region: row 10."""
    mask = np.zeros((20, 40), dtype=bool)
    mask[10, :] = True
    return mask


def expect_error(kind: Type[BaseException], call: Callable[[], Any], *needles: str, exact: bool = True) -> BaseException:
    """Calls `call` and checks it raises `kind` (exactly that class unless `exact` is False),
    with every needle in its message (case-insensitive), and that no Rust panic crossed the
    boundary (a pyo3 PanicException is a BaseException, so it is caught here too)."""
    try:
        call()
    except (KeyboardInterrupt, SystemExit):
        raise
    except BaseException as e:  # noqa: BLE001 - a PanicException derives from BaseException
        name = type(e).__name__
        if name == "PanicException" or "panicked" in str(e):
            pytest.fail(f"a Rust panic crossed the boundary: {name}: {e}")
        if exact and type(e) is not kind:
            pytest.fail(f"expected {kind.__name__}, got {name}: {e}")
        if not isinstance(e, kind):
            pytest.fail(f"expected {kind.__name__}, got {name}: {e}")
        text = str(e).lower()
        for needle in needles:
            assert needle.lower() in text, f"{needle!r} not in the message {str(e)!r}"
        return e
    pytest.fail(f"expected {kind.__name__}; the call returned normally")
    raise AssertionError  # unreachable


def has_torch() -> bool:
    import importlib.util

    return importlib.util.find_spec("torch") is not None
