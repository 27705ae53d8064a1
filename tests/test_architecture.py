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


# ---------------------------------------------------------------- no private reach
def _module_name(file: Path) -> str:
    parts = file.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _is_module(dotted: str) -> bool:
    """Whether ``dotted`` (``tweenlib....``) names a module or package of the library."""
    path = ROOT.joinpath(*dotted.split("."))
    return path.with_suffix(".py").is_file() or (path / "__init__.py").is_file()


def _absolute(node: ast.ImportFrom, here: str, is_package: bool) -> str:
    """The module ``node`` imports from, made absolute (``from . import x`` too)."""
    if node.level == 0:
        return node.module or ""
    base = here.split(".") if is_package else here.split(".")[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join([*base, node.module] if node.module else base)


def _private_reach(text: str, here: str, is_package: bool = False) -> list[str]:
    """Where the source ``text`` of module ``here`` takes an underscore-prefixed name from
    another tweenlib module: an import of it (``from tweenlib.tween.following import
    _is_attr_goal``) or an attribute of a module it imported (``_values._is_number``). A
    package-private module itself may be imported (``from tweenlib.batch import
    _inputs``), and so may its public names (``from tweenlib.tween._lean import
    BATCH_MIN``)."""
    tree = ast.parse(text)
    found: list[str] = []
    modules: set[str] = set()  # the local names bound to tweenlib modules
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("tweenlib.") and alias.asname:
                    modules.add(alias.asname)
        elif isinstance(node, ast.ImportFrom):
            source = _absolute(node, here, is_package)
            if source.split(".")[0] != "tweenlib" or source == here:
                continue
            for alias in node.names:
                if _is_module(f"{source}.{alias.name}"):
                    modules.add(alias.asname or alias.name)
                elif alias.name.startswith("_") and not alias.name.startswith("__"):
                    found.append(f"{node.lineno}: imports {alias.name} from {source}")
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id in modules
            and node.attr.startswith("_")
            and not node.attr.startswith("__")
        ):
            found.append(f"{node.lineno}: reads {node.value.id}.{node.attr}")
    return found


def test_no_module_takes_another_modules_private_names() -> None:
    """docs/architecture.md, "Engine protocols": no module imports or reads another
    module's underscore-prefixed names; it asks for a public name or protocol instead."""
    found = [
        f"{file.relative_to(ROOT)}:{hit}"
        for file in sorted(PACKAGE.rglob("*.py"))
        for hit in _private_reach(file.read_text(), _module_name(file), file.name == "__init__.py")
    ]
    assert not found, found


def test_the_private_reach_check_sees_what_it_refuses() -> None:
    """The check above on a module written to break the rule and to keep it (so it does not
    pass by seeing nothing)."""
    probe = (
        "from tweenlib.tween.following import FollowMotion, _is_attr_goal\n"
        "from tweenlib.tween._lean import BATCH_MIN\n"
        "from tweenlib.batch import _inputs\n"
        "from tweenlib.motion import _values as vals\n"
        "import tweenlib.tween._rowset as rowset\n"
        "from . import _frame, _nothing_here\n"
        "from ._loops import reach, _private\n"
        "vals._is_number(1); vals.check_dt(0.1); _inputs.__name__; rowset._hidden\n"
        "_frame._Frame; self._fine; other._not_a_module\n"
    )
    assert sorted(_private_reach(probe, "tweenlib.tween.probe")) == [
        "1: imports _is_attr_goal from tweenlib.tween.following",
        "6: imports _nothing_here from tweenlib.tween",
        "7: imports _private from tweenlib.tween._loops",
        "8: reads rowset._hidden",
        "8: reads vals._is_number",
        "9: reads _frame._Frame",
    ]


def _members(protocol: type) -> set[str]:
    """The names a protocol class declares (its methods, properties and attributes)."""
    names: set[str] = set()
    for klass in protocol.__mro__:
        if klass.__module__ != "tweenlib.tween.engine":
            continue
        names |= set(vars(klass).get("__annotations__", {}))
        names |= {n for n, v in vars(klass).items() if callable(v) or isinstance(v, property)}
    return {n for n in names if not n.startswith("__")}


def test_the_engine_protocols_are_public_and_kept() -> None:
    """Every member of the engine protocols is a public name, and the classes on each side
    have it (mypy checks the signatures where the Tweener and the animations meet)."""
    from tweenlib.follow import PathFollower
    from tweenlib.tween import Animation, FollowMotion, PropTween, Timeline, Tweener, engine

    sides = {
        engine.Driver: [Tweener],
        engine.Runnable: [Animation, PropTween, Timeline, PathFollower, FollowMotion],
        engine.Recorded: [Animation, FollowMotion],
        engine.Nested: [Animation, PropTween, Timeline, PathFollower],
    }
    for protocol, classes in sides.items():
        names = _members(protocol)
        assert names and all(not n.startswith("_") for n in names), (protocol, names)
        for cls in classes:
            slots = {s for k in cls.__mro__ for s in getattr(k, "__slots__", ())}
            missing = [n for n in names if not hasattr(cls, n) and n not in slots]
            assert not missing, (protocol.__name__, cls.__name__, missing)
