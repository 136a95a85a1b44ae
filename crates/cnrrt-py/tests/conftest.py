"""The fixtures of the Python package's tests (helpers are in `_support.py`, the independent
NumPy re-implementations of the conventions in `_independent.py`).

CI runs them from the repository root as `python -m pytest crates/cnrrt-py/tests`, with the
package installed in a virtual environment.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Dict, List

import pytest

import cnrrt
from _support import CLI, ROOT, SHIPPED_MODEL


@pytest.fixture(scope="session")
def root() -> Path:
    if ROOT is None:
        pytest.skip("the repository root (with fixtures/) was not found; set CNRRT_ROOT")
    return ROOT


@pytest.fixture(scope="session", autouse=True)
def _run_from_the_root():
    """Relative fixture paths and the model lookup's `fixtures/models/guidance.onnx` under
    the current directory work as they do for `cnrrt` run from the repository root."""
    if ROOT is None:
        yield
        return
    before = os.getcwd()
    os.chdir(ROOT)
    try:
        yield
    finally:
        os.chdir(before)


@pytest.fixture(scope="session")
def cli() -> Path:
    if CLI is None:
        pytest.skip(
            "the cnrrt binary is not built (looked at $CNRRT_BIN, $CARGO_TARGET_DIR/release/cnrrt "
            "and target/release/cnrrt): run `cargo build --release -p cnrrt-cli` first"
        )
    return CLI


@pytest.fixture(scope="session")
def scenarios(root: Path) -> List[Dict[str, Any]]:
    """fixtures/maps/scenarios.json, each with `path` added (relative to the root)."""
    items = json.loads((root / "fixtures" / "maps" / "scenarios.json").read_text())
    for s in items:
        s["path"] = f"fixtures/maps/{s['map']}"
    return items


@pytest.fixture(scope="session")
def shipped_model(root: Path) -> "cnrrt.Model":
    """The shipped guidance model, loaded once for the session."""
    if SHIPPED_MODEL is None or not SHIPPED_MODEL.is_file():
        pytest.skip(f"{SHIPPED_MODEL} is missing")
    return cnrrt.Model(str(SHIPPED_MODEL))
