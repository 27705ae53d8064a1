"""Attribute targets: dotted paths, relative values ("+=50") and weakly held targets.

A path such as ``"rect.center"`` is read as ``target.rect.center`` and written by setting
``center`` on ``target.rect`` and then assigning ``target.rect`` back, so owners that hand
out copies (value types) are written through as well; an owner that refuses the write-back
(a read-only property returning a live object) is left alone.

Writers adapt a value to the attribute it is written to (registered per type with
:func:`register_writer`, e.g. by ``tweenlib.pygame_glue``): ``holds`` for an attribute whose
current value is of that type (keep a ``Vector2`` a ``Vector2`` when the end is a tuple),
``owns`` for an attribute *of* an object of that type (round what goes into a ``Rect``).
A writer of numbers may also have a whole-array form (:func:`with_rows`), which the
Tweener's batch path uses to convert many rows in one call.

Targets are held by weak reference when their type allows it, strongly otherwise. A target
that has been garbage-collected, or that has an ``alive()`` method returning False (a
pygame ``Sprite`` after ``kill()``; duck-typed, pygame is not imported), is *gone*.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import re
import types
import weakref
from collections.abc import Callable
from typing import Any

import numpy as np

from tweenlib._glue import load_pygame_glue
from tweenlib._validate import suggest
from tweenlib.typing import FloatArray

__all__ = [
    "add_offset",
    "check_writable",
    "get_path",
    "make_ref",
    "parse_relative",
    "register_writer",
    "set_path",
    "snapping",
    "split_path",
    "with_rows",
    "writer_for",
    "writer_rows",
]

_RELATIVE = re.compile(r"^\s*([+-])=\s*(\S.*)$")


#: Paths split before (a game names a few paths many times: a tween start looks its up).
_SPLIT: dict[str, tuple[str, ...]] = {}
#: Paths kept in ``_SPLIT`` at most (it is emptied when full: paths made at run time).
_SPLIT_MAX = 4096


def split_path(path: Any) -> tuple[str, ...]:
    """``"a.b.c"`` -> ``("a", "b", "c")``; each part must be an identifier.

    >>> split_path("rect.center")
    ('rect', 'center')
    """
    parts = _SPLIT.get(path) if type(path) is str else None
    if parts is not None:
        return parts
    if not isinstance(path, str):
        raise TypeError(f"property path must be a str, got {path!r}")
    parts = tuple(path.split("."))
    if not all(p.isidentifier() for p in parts):
        raise ValueError(
            f"property path must be dotted identifiers like 'rect.center', got {path!r}"
        )
    if len(_SPLIT) >= _SPLIT_MAX:
        _SPLIT.clear()
    _SPLIT[path] = parts
    return parts


def get_path(obj: Any, parts: tuple[str, ...]) -> Any:
    """``obj.<parts[0]>.<parts[1]>...``"""
    for part in parts:
        obj = getattr(obj, part)
    return obj


def check_path(target: object, path: str) -> tuple[tuple[str, ...], Any]:
    """Split ``path`` and read it on ``target``; ``ValueError`` naming the missing attribute
    (with close matches) and the type that lacks it."""
    parts = split_path(path)
    obj = target
    for i, part in enumerate(parts):
        try:
            obj = getattr(obj, part)
        except AttributeError:
            names = [n for n in dir(obj) if not n.startswith("_")]
            close = suggest(part, names, cutoff=0.6)
            where = f" (in {'.'.join(parts[:i])!r})" if i else ""
            hint = f"; did you mean {close}?" if close else ""
            raise ValueError(
                f"{type(obj).__name__} object has no attribute {part!r}{where} "
                f"for property {path!r}{hint}"
            ) from None
    return parts, obj


def check_writable(target: object, path: str) -> tuple[tuple[str, ...], Any]:
    """:func:`check_path`, and ``ValueError`` naming the attribute if it cannot be written
    (a property without a setter, a frozen dataclass, a namedtuple field, a class attribute
    of a slotted object), so a tween of it is refused when it is made, not on a frame."""
    parts, current = check_path(target, path)
    owner = get_path(target, parts[:-1])
    if not _writable(owner, parts[-1]):
        raise ValueError(
            f"{type(owner).__name__} attribute {parts[-1]!r} cannot be written "
            f"(read-only) for property {path!r}"
        )
    return parts, current


_MISSING = object()


#: ``_writable`` verdicts that follow from the class alone, by (class, attribute name):
#: weakly keyed, so a class made at run time is not kept alive by having been tweened.
_CLASS_VERDICTS: weakref.WeakKeyDictionary[type, dict[str, bool]] = weakref.WeakKeyDictionary()


def _writable(owner: Any, name: str) -> bool:
    """Whether ``owner.<name> = value`` can succeed, found without calling user code: a
    property by its setter; a slot or C attribute (a data descriptor) by writing back the
    value it holds (no user code runs); otherwise by the instance having a ``__dict__``.
    Every verdict but the write-back's depends on the class alone and is kept per class
    (a tween start asks it for every property)."""
    cls: Any = type(owner)
    try:
        return _CLASS_VERDICTS[cls][name]
    except (KeyError, TypeError):  # (TypeError: a class that cannot be weakly referenced)
        pass
    attr: Any = next((k.__dict__[name] for k in cls.__mro__ if name in k.__dict__), _MISSING)
    setter = getattr(type(attr), "__set__", None)
    if setter is not None and not isinstance(attr, property):
        if isinstance(setter, types.FunctionType):
            return True  # a descriptor written in Python: its own rules, not called here
        try:
            attr.__set__(owner, attr.__get__(owner, cls))  # a slot or C field: no user code
        except (AttributeError, TypeError):
            return False
        return True
    verdict = _class_verdict(cls, attr, owner)
    with contextlib.suppress(TypeError):  # (a class that cannot be weakly referenced)
        _CLASS_VERDICTS.setdefault(cls, {})[name] = verdict
    return verdict


def _class_verdict(cls: Any, attr: Any, owner: Any) -> bool:
    """:func:`_writable` for an attribute that is a property or not a descriptor."""
    if isinstance(attr, property):
        return attr.fset is not None
    params = getattr(cls, "__dataclass_params__", None)
    if dataclasses.is_dataclass(cls) and params is not None and params.frozen:
        return False
    if cls.__setattr__ is not object.__setattr__:
        return True  # a class of its own rules: trust it (its errors surface on a frame)
    return hasattr(owner, "__dict__")


def set_path(obj: Any, parts: tuple[str, ...], value: Any) -> None:
    """Set ``obj.<parts...> = value`` and write the owners back up the path."""
    if len(parts) == 1:
        setattr(obj, parts[0], value)
        return
    chain = [obj]
    for part in parts[:-1]:
        chain.append(getattr(chain[-1], part))
    setattr(chain[-1], parts[-1], value)
    for i in range(len(parts) - 2, -1, -1):  # owners that were copies need assigning back
        try:
            setattr(chain[i], parts[i], chain[i + 1])
        except (AttributeError, TypeError):
            break  # a read-only owner: it handed out the live object


def parse_relative(value: Any) -> tuple[bool, Any]:
    """``"+=50"`` -> ``(True, 50.0)``, ``"-=10"`` -> ``(True, -10.0)``, else ``(False, value)``.

    >>> parse_relative("+=50"), parse_relative(3)
    ((True, 50.0), (False, 3))
    """
    if not isinstance(value, str):
        return False, value
    m = _RELATIVE.match(value)
    if m is None:
        return False, value  # a colour string such as "#ff0000" is an ordinary value
    try:
        amount = float(m.group(2))
    except ValueError:
        raise ValueError(
            f"relative value must be '+=number' or '-=number', got {value!r}"
        ) from None
    if amount != amount or amount in (float("inf"), float("-inf")):
        raise ValueError(f"relative value must be finite, got {value!r}")
    return True, -amount if m.group(1) == "-" else amount


def add_offset(start: Any, offset: Any) -> Any:
    """``start + offset``: numbers as floats, tuples/lists component-wise (a number offset
    applies to every component), anything else with ``+``.

    >>> add_offset((1, 2), 10), add_offset(5, -2.5)
    ((11.0, 12.0), 2.5)
    """
    if isinstance(start, (tuple, list)):
        offs = offset if isinstance(offset, (tuple, list)) else [offset] * len(start)
        if len(offs) != len(start):
            raise ValueError(f"relative offset {offset!r} does not match the value {start!r}")
        out = [add_offset(a, o) for a, o in zip(start, offs, strict=True)]
        return tuple(out) if isinstance(start, tuple) else out
    if isinstance(start, (int, float, np.integer, np.floating)) and not isinstance(start, bool):
        return float(start) + float(offset)
    try:
        return start + offset
    except TypeError as exc:
        raise TypeError(f"cannot add the relative offset {offset!r} to {start!r}: {exc}") from None


def make_ref(target: object) -> Callable[[], Any]:
    """A callable returning ``target`` (or None once collected): a weak reference when the
    type allows it, else a strong one."""
    try:
        return weakref.ref(target)
    except TypeError:
        return lambda: target


def has_alive(target: object) -> bool:
    """True if ``target`` has a callable ``alive`` (the pygame ``Sprite`` duck type)."""
    return callable(getattr(target, "alive", None))


def watches_alive(target: object) -> bool:
    """Whether an animation of ``target`` should end when ``target.alive()`` turns False.

    Only for a target alive when the animation is made: a pygame ``Sprite`` in no group yet
    reports ``alive() == False`` and must still be animated.
    """
    alive = getattr(target, "alive", None)
    return callable(alive) and bool(alive())


Writer = Callable[[Any], Any]

#: type -> converter for values written to an attribute currently holding that type.
_HOLDS: dict[type, Writer] = {}
#: type -> converter for values written to an attribute of an object of that type.
_OWNS: dict[type, Writer] = {}


def register_writer(cls: type, *, holds: Writer | None = None, owns: Writer | None = None) -> None:
    """Adapt values written by tweens and follows for ``cls``.

    ``holds(value)``: applied when the attribute being written currently holds a ``cls``;
    ``owns(value)``: applied when the attribute belongs to a ``cls`` object (the last owner
    on the path, or the target itself). Both return the value to assign. Registering a type
    again replaces its writers.

    >>> class Meters(float): pass
    >>> register_writer(Meters, holds=Meters)
    >>> class Box: pass
    >>> box = Box(); box.d = Meters(1.0)
    >>> type(writer_for(box, "d")(2.5)).__name__
    'Meters'
    """
    if not isinstance(cls, type):
        raise TypeError(f"cls must be a type, got {cls!r}")
    for name, fn in (("holds", holds), ("owns", owns)):
        if fn is not None and not callable(fn):
            raise TypeError(f"{name} must be callable or None, got {fn!r}")
    if holds is None and owns is None:
        raise ValueError(f"register_writer({cls.__name__}) needs holds= or owns=")
    for table, fn in ((_HOLDS, holds), (_OWNS, owns)):
        if fn is not None:
            table[cls] = fn
        else:
            table.pop(cls, None)


#: A writer's whole-array form: ``rows(block)`` for an ``(m, width)`` float block is
#: ``[writer(v) for v in values]`` where ``values`` are the block's rows as numbers (a float
#: for one column, a tuple for more), or None when it cannot say (a non-finite value, a
#: width it does not know): the caller then converts row by row, where the writer's own
#: errors name what is wrong.
RowsForm = Callable[[FloatArray], "list[Any] | None"]


def with_rows(writer: Writer, rows: RowsForm) -> Writer:
    """Give ``writer`` its whole-array form ``rows`` (see :data:`RowsForm`); returns it.

    >>> def halve(v): return v / 2
    >>> halve = with_rows(halve, lambda block: (block[:, 0] / 2).tolist())
    >>> writer_rows(halve)(np.array([[3.0], [5.0]]))
    [1.5, 2.5]
    """
    if not callable(writer) or not callable(rows):
        raise TypeError(f"writer and rows must be callable, got {writer!r} and {rows!r}")
    setattr(writer, "rows", rows)  # noqa: B010 (a function's attribute: mypy needs setattr)
    return writer


def writer_rows(writer: Writer | None) -> RowsForm | None:
    """The whole-array form of ``writer`` (:func:`with_rows`), or None if it has none."""
    rows = getattr(writer, "rows", None)
    return rows if callable(rows) else None


def _snap_value(value: Any) -> Any:
    """A number, or each number of a sequence, as the int ``⌊x + ½⌋`` (half up)."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return math.floor(value + 0.5)
    return tuple([math.floor(c + 0.5) for c in value])


def snapping(writer: Writer | None) -> Writer:
    """A writer that writes whole pixels: each number rounded half up, ``⌊x + ½⌋`` (as a
    pygame ``Rect`` attribute is written), then ``writer`` (the attribute's own, or None);
    with a whole-array form (:func:`with_rows`).

    >>> snapping(None)((2.5, -0.5, 1.49))
    (3, 0, 1)
    """
    inner = writer
    inner_rows = writer_rows(inner)

    def snap(value: Any) -> Any:
        v = _snap_value(value)
        return v if inner is None else inner(v)

    def rows(block: FloatArray) -> list[Any] | None:
        if not np.isfinite(block).all():
            return None
        whole = np.floor(block + 0.5)
        if inner_rows is not None:
            return inner_rows(whole)
        ints = whole.astype(np.int64).tolist()
        values = [r[0] for r in ints] if block.shape[1] == 1 else [tuple(r) for r in ints]
        return values if inner is None else [inner(v) for v in values]

    return with_rows(snap, rows)


def _lookup(table: dict[type, Writer], cls: type) -> Writer | None:
    if not table:
        return None
    for base in cls.__mro__:
        fn = table.get(base)
        if fn is not None:
            return fn
    return None


def writer_for(target: object, path: str | tuple[str, ...]) -> Writer | None:
    """The converter for values written to ``target.<path>`` (None: write them as they are),
    from the writers registered for the attribute's current value and for its owner.

    >>> class Box: x = 1.0
    >>> writer_for(Box(), "x") is None
    True
    """
    load_pygame_glue()  # pygame targets get their writers even if the glue was never imported
    parts = split_path(path) if isinstance(path, str) else path
    owner = get_path(target, parts[:-1])
    holds = _lookup(_HOLDS, type(getattr(owner, parts[-1])))
    owns = _lookup(_OWNS, type(owner))
    if holds is None or owns is None:
        return holds or owns
    return lambda value: owns(holds(value))
