"""The module's surface: constants, exceptions, and the type stubs against the runtime (every
name, every parameter, kind and default), and that the wheel carries the stubs."""

from __future__ import annotations

import ast
import inspect
import re
from pathlib import Path
from typing import Dict, Optional

import pytest

import cnrrt

STUB_NAMES = {
    "__version__", "PLANNERS", "PROFILES", "DEFAULT_MARGIN",
    "CnrrtError", "MapError", "PlanError", "ModelError",
    "Map", "Model", "PlanResult", "Labels",
    "load_map", "prepare", "plan", "lta_star", "encode", "find_model",
}  # fmt: skip


def test_constants():
    assert isinstance(cnrrt.__version__, str) and re.match(r"^\d+\.\d+\.\d+", cnrrt.__version__)
    assert cnrrt.PLANNERS == (
        "rrt-star",
        "informed-rrt-star",
        "neural-rrt-star",
        "neural-informed-rrt-star",
        "convex-neural-rrt-star",
        "lta-star",
    )
    assert cnrrt.PROFILES == ("paper", "practical")
    assert cnrrt.DEFAULT_MARGIN == 2.0


def test_exceptions_form_one_hierarchy_under_value_error():
    assert issubclass(cnrrt.CnrrtError, ValueError)
    assert issubclass(cnrrt.MapError, cnrrt.CnrrtError)
    assert issubclass(cnrrt.PlanError, cnrrt.CnrrtError)
    assert issubclass(cnrrt.ModelError, cnrrt.PlanError)
    assert not issubclass(cnrrt.MapError, cnrrt.PlanError)
    for e in (cnrrt.CnrrtError, cnrrt.MapError, cnrrt.PlanError, cnrrt.ModelError):
        assert e.__module__ == "cnrrt"
        assert e.__doc__


def test_every_public_name_is_exported_and_documented():
    public = {n for n in dir(cnrrt) if not n.startswith("_")} | {"__version__"}
    assert STUB_NAMES <= public | {"__version__"}, STUB_NAMES - public
    for name in STUB_NAMES - {"__version__", "PLANNERS", "PROFILES", "DEFAULT_MARGIN"}:
        assert getattr(cnrrt, name).__doc__, f"{name} has no docstring"
    for cls in (cnrrt.Map, cnrrt.Model, cnrrt.PlanResult, cnrrt.Labels):
        assert cls.__module__ == "cnrrt"


# ---------------------------------------------------------------------------------------------
# The stubs


def _stub_path() -> Optional[Path]:
    """The stub the wheel installed (`cnrrt/__init__.pyi`), else the source tree's."""
    init = Path(getattr(cnrrt, "__file__", "") or "")
    if init.name == "__init__.py" and (init.parent / "__init__.pyi").is_file():
        return init.parent / "__init__.pyi"
    beside = Path(__file__).resolve().parent.parent / "cnrrt.pyi"
    return beside if beside.is_file() else None


def _stub() -> ast.Module:
    path = _stub_path()
    if path is None:
        pytest.skip("no cnrrt.pyi found (installed or in the source tree)")
    return ast.parse(path.read_text())


def test_the_installed_package_carries_the_stub_and_py_typed():
    init = Path(getattr(cnrrt, "__file__", "") or "")
    if init.name != "__init__.py":
        pytest.skip(f"cnrrt is not an installed package here ({init}); nothing to check")
    assert (init.parent / "__init__.pyi").is_file(), "maturin did not package cnrrt.pyi"
    assert (init.parent / "py.typed").is_file(), "maturin did not add py.typed"


def _top_level(tree: ast.Module) -> Dict[str, ast.AST]:
    names: Dict[str, ast.AST] = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names[node.name] = node
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names[node.target.id] = node
        elif isinstance(node, ast.Assign):
            for t in node.targets:
                if isinstance(t, ast.Name):
                    names[t.id] = node
    return names


def test_the_stub_names_exactly_what_the_module_exports():
    stub = {n for n in _top_level(_stub()) if not n.startswith("_") or n == "__version__"}
    assert stub == STUB_NAMES, stub ^ STUB_NAMES
    exported = set(getattr(cnrrt, "__all__", [])) or {n for n in dir(cnrrt) if not n.startswith("_")}
    exported.discard("cnrrt")  # the extension module itself, in maturin's package
    assert exported - {"__version__"} <= STUB_NAMES, exported - STUB_NAMES


def _stub_signature(fn: ast.FunctionDef):
    """[(name, kind, default or inspect._empty)] of a stub function, `self` dropped."""
    a = fn.args
    out = []
    positional = a.posonlyargs + a.args
    defaults = [inspect.Parameter.empty] * (len(positional) - len(a.defaults)) + [
        ast.literal_eval(d) for d in a.defaults
    ]
    for arg, default in zip(positional, defaults):
        out.append((arg.arg, inspect.Parameter.POSITIONAL_OR_KEYWORD, default))
    for arg, default in zip(a.kwonlyargs, a.kw_defaults):
        value = inspect.Parameter.empty if default is None else ast.literal_eval(default)
        out.append((arg.arg, inspect.Parameter.KEYWORD_ONLY, value))
    return [p for p in out if p[0] not in ("self", "cls")]


def _runtime_signature(obj):
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return None
    kinds = {p.kind for p in sig.parameters.values()}
    if kinds & {inspect.Parameter.VAR_POSITIONAL, inspect.Parameter.VAR_KEYWORD}:
        return None  # no text signature: inspect fell back to a generic (*args, **kwargs)
    return [
        (p.name, p.kind, p.default)
        for p in sig.parameters.values()
        if p.name not in ("self", "cls", "$self")
    ]


def _compare(where: str, stub, runtime):
    assert [(n, k) for n, k, _ in stub] == [(n, k) for n, k, _ in runtime], f"{where}: {stub} vs {runtime}"
    for (name, _, s), (_, _, r) in zip(stub, runtime):
        # PyO3 writes a default that is not a literal (e.g. cnrrt::grid::DEFAULT_MARGIN) as `...`.
        if r is Ellipsis:
            if name == "margin":
                assert s == cnrrt.DEFAULT_MARGIN, f"{where}: margin default {s}"
            continue
        assert s == r, f"{where}: {name} defaults to {r!r}, the stub says {s!r}"


def test_stub_signatures_match_the_runtime():
    names = _top_level(_stub())
    checked = 0
    for name, node in names.items():
        if isinstance(node, ast.FunctionDef):
            runtime = _runtime_signature(getattr(cnrrt, name))
            if runtime is not None:
                _compare(name, _stub_signature(node), runtime)
                checked += 1
        elif isinstance(node, ast.ClassDef) and not name.endswith("Error"):
            cls = getattr(cnrrt, name)
            for item in node.body:
                if not isinstance(item, ast.FunctionDef) or item.name.startswith("__") and item.name != "__init__":
                    continue
                is_property = any(isinstance(d, ast.Name) and d.id == "property" for d in item.decorator_list)
                if item.name == "__init__":
                    runtime = _runtime_signature(cls)
                    where = f"{name}()"
                elif is_property:
                    assert isinstance(inspect.getattr_static(cls, item.name), property) or hasattr(
                        cls, item.name
                    ), f"{name}.{item.name} is missing"
                    continue
                else:
                    assert hasattr(cls, item.name), f"{name}.{item.name} is missing"
                    runtime = _runtime_signature(getattr(cls, item.name))
                    where = f"{name}.{item.name}"
                if runtime is not None:
                    _compare(where, _stub_signature(item), runtime)
                    checked += 1
    assert checked >= 6, f"only {checked} signatures could be read at run time"


def test_every_runtime_attribute_of_the_classes_is_in_the_stub():
    names = _top_level(_stub())
    for name in ("Map", "Model", "PlanResult", "Labels"):
        node = names[name]
        stubbed = {i.name for i in node.body if isinstance(i, ast.FunctionDef)}
        runtime = {n for n in dir(getattr(cnrrt, name)) if not n.startswith("_")}
        assert runtime <= stubbed, f"{name}: {runtime - stubbed} not in the stub"


def test_reprs_say_what_they_hold(root):
    m = cnrrt.Map("fixtures/maps/sparse/map1.png", 2.0)
    assert re.fullmatch(r"Map\(width=224, height=224, margin=2(\.0)?, corners=\d+\)", repr(m))
    r = m.plan((179, 96), (6, 136), "lta-star")
    assert repr(r).startswith('PlanResult(planner="lta-star", success=True')
    assert repr(m.lta_star((179, 96), (6, 136))).startswith("Labels(success=True")
