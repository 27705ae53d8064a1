"""The package keeps the shape ``docs/architecture.md`` describes: imports point down.

The layer table of that document lists the layers from the bottom up (knob maths first,
the pygame glue last); a module may import its own layer, the layers listed before it and
the shared modules (``tweenlib._validate``, ``tweenlib.typing``), never a layer listed after
it. Imports only for type
checking count too: they are dependencies all the same.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "tweenlib"
SHARED = {"_validate", "typing"}


def _layers() -> list[str]:
    """The layer packages in the order of the document's table (``tweenlib/<name>``)."""
    text = (ROOT / "docs" / "architecture.md").read_text()
    return re.findall(r"^\| [^|]+ \| `tweenlib/([a-z_]+)(?:/|\.py)` \|", text, re.MULTILINE)


LAYERS = _layers()
RANK = {name: i for i, name in enumerate(LAYERS)}


def _layer_of(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if parts[0] == "tweenlib" and len(parts) > 1 else None


def _imported(tree: ast.AST) -> list[tuple[int, str]]:
    """Every absolute module name ``tree`` imports, with its line."""
    found: list[tuple[int, str]] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.extend((node.lineno, alias.name) for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.append((node.lineno, node.module))
    return found


def test_the_table_lists_the_layers_in_order() -> None:
    assert LAYERS[:3] == ["blend", "easing", "interpolate"]
    assert LAYERS[-1] == "pygame_glue"
    assert RANK["tween"] < RANK["follow"] < RANK["batch"]  # follow sits on the engine
    for name in LAYERS:  # each row names a real package or module
        assert (PACKAGE / name).is_dir() or (PACKAGE / f"{name}.py").is_file(), name


def test_every_package_is_a_layer_of_the_table() -> None:
    packages = {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").is_file()}
    assert packages <= set(LAYERS), sorted(packages - set(LAYERS))


@pytest.mark.parametrize("layer", LAYERS)
def test_imports_point_down(layer: str) -> None:
    here = PACKAGE / layer
    files = sorted(here.rglob("*.py")) if here.is_dir() else [PACKAGE / f"{layer}.py"]
    upward = []
    for file in files:
        for line, module in _imported(ast.parse(file.read_text())):
            other = _layer_of(module)
            if other in RANK and RANK[other] > RANK[layer]:
                upward.append(f"{file.relative_to(ROOT)}:{line} imports {module}")
    assert not upward, upward


def test_shared_modules_import_no_layer() -> None:
    for name in sorted(SHARED):
        tree = ast.parse((PACKAGE / f"{name}.py").read_text())
        used = [m for _, m in _imported(tree) if _layer_of(m) in RANK]
        assert not used, (name, used)
