"""Interpolators for pygame values: ``Vector2``/``Vector3`` per component, ``Color`` in HSV,
``Rect``/``FRect`` per component (:mod:`.rects`).

Registered with :mod:`tweenlib.interpolate` on import (see :mod:`tweenlib.pygame_glue`).
"""

from __future__ import annotations

import math
import operator
from collections.abc import Callable, Sequence
from itertools import repeat
from typing import Any, TypeAlias, TypeVar, cast, overload

import numpy as np
import numpy.typing as npt
import pygame

from tweenlib._validate import knob
from tweenlib.interpolate.color import lerp_color
from tweenlib.interpolate.prepared import (
    Components,
    Prepared,
    RowsBuilder,
    prepare_color,
    with_prepare,
)
from tweenlib.interpolate.registry import register_default
from tweenlib.pygame_glue.rects import FRect, Rect, lerp_rect
from tweenlib.typing import ColorLike, FloatArray

__all__ = [
    "as_color",
    "keep_type",
    "lerp_pg_color",
    "lerp_vector",
    "prepare_pg_color",
    "prepare_vector",
]

Vector2 = pygame.math.Vector2
_VECTORS = (Vector2, pygame.math.Vector3)
_isfinite = math.isfinite

#: A pygame vector: ``lerp_vector`` gives the type of its first argument back.
VectorT = TypeVar("VectorT", pygame.Vector2, pygame.Vector3)
#: What ``pygame.Color`` reads: a Color, a name (``"red"``), ``"#rrggbb"``, a packed int or
#: a sequence of 3 or 4 channels.
ColorValue: TypeAlias = "pygame.Color | str | int | Sequence[int]"


@overload
def lerp_vector(a: VectorT, b: VectorT | Sequence[float], t: float) -> VectorT: ...
@overload
def lerp_vector(
    a: pygame.Vector2 | pygame.Vector3, b: object, t: npt.NDArray[np.floating[Any]]
) -> FloatArray: ...
def lerp_vector(a: Any, b: Any, t: Any) -> Any:
    """``(1 - t)·a + t·b`` per component for ``pygame.Vector2``/``Vector3``; ``type(a)`` back.

    Unlike ``Vector2.lerp`` it accepts ``t`` outside [0, 1] (overshooting easings). ``b`` may
    be a vector or a sequence of the same dimension. An ndarray ``t`` of shape ``(m,)`` gives an
    ``(m, dim)`` array.

    >>> v = lerp_vector(pygame.Vector2(0, 0), pygame.Vector2(10, 20), 0.25)
    >>> type(v).__name__, tuple(v)
    ('Vector2', (2.5, 5.0))
    """
    if type(t) is float and type(b) is type(a) and type(a) is Vector2:  # the per-frame case
        ax, ay = a
        bx, by = b
        if _isfinite(ax) and _isfinite(ay) and _isfinite(bx) and _isfinite(by) and _isfinite(t):
            s = 1.0 - t
            return Vector2(s * ax + t * bx, s * ay + t * by)
    t = knob(t)
    if not isinstance(b, (*_VECTORS, tuple, list)):
        raise TypeError(f"b must be a vector like a={a!r}, got {b!r} ({type(b).__name__})")
    if len(b) != len(a):
        raise ValueError(
            f"a and b must have one dimension, got len(a)={len(a)} and len(b)={len(b)}: "
            f"a={a!r}, b={b!r}"
        )
    for name, v in (("a", a), ("b", b)):
        for i, c in enumerate(v):
            if not math.isfinite(c):
                raise ValueError(f"{name}[{i}] must be finite, got {c!r} in {v!r}")
    if isinstance(t, np.ndarray):
        tt = t[..., None]
        return (1.0 - tt) * np.array(a, dtype=np.float64) + tt * np.array(b, dtype=np.float64)
    s = 1.0 - t
    return type(a)(*(s * x + t * y for x, y in zip(a, b, strict=True)))


@overload
def lerp_pg_color(a: pygame.Color, b: ColorValue, t: float) -> pygame.Color: ...
@overload
def lerp_pg_color(
    a: pygame.Color, b: ColorValue, t: npt.NDArray[np.floating[Any]]
) -> FloatArray: ...
def lerp_pg_color(a: Any, b: Any, t: Any) -> Any:
    """``pygame.Color`` blend with the defaults of :func:`lerp_color` (HSV, shorter hue).

    ``b`` may also be anything ``pygame.Color`` reads: a colour name (``"red"``), a hex
    string or a ``0xRRGGBBAA`` int, besides the tuples :func:`lerp_color` takes.

    >>> c = lerp_pg_color(pygame.Color(255, 0, 0), pygame.Color(0, 255, 0), 0.5)
    >>> type(c).__name__, tuple(c)
    ('Color', (255, 255, 0, 255))
    >>> tuple(lerp_pg_color(pygame.Color("black"), "white", 1.0))
    (255, 255, 255, 255)
    """
    if isinstance(b, (str, int)) and not isinstance(b, bool):
        b = as_color("b", b)
    return lerp_color(a, b, t)


def prepare_vector(a: VectorT, b: VectorT | Sequence[float]) -> Prepared[VectorT]:
    """:func:`lerp_vector` prepared (:mod:`tweenlib.interpolate.prepared`): one column per
    component, ``type(a)`` back; ``at(t)`` is bit for bit what ``lerp_vector`` gives.

    >>> p = prepare_vector(pygame.Vector2(0, 0), (10, 20))
    >>> tuple(p.at(0.25)), p.end_columns, tuple(p.from_columns([1.0, 2.0]))  # Vector2s
    ((2.5, 5.0), (10.0, 20.0), (1.0, 2.0))
    """
    lerp_vector(a, b, 0.5)  # its checks and messages
    cls = type(a)
    end = b if isinstance(b, cls) else cls(b)  # a sequence end: the vector it stands for
    rows = _VECTOR_ROWS.get(cls)  # (a subclass: its own constructor, row by row)
    return Components(a, end, tuple(a), tuple(end), cls, rows)  # (cls takes a list of floats)


def _vector_rows(cls: type) -> RowsBuilder:
    """Vectors of ``cls`` from rows: ``-0 + row``, pygame's addition of a sequence, which
    builds a vector several times faster than its constructor; adding −0.0 gives every
    component back bit for bit (−0.0 included). The rows are zipped from the columns'
    lists, one C-level pipeline (``zip`` hands the same tuple back while the sum does not
    keep it, and ``operator.add`` skips the bound method of a ``map(v.__add__, ...)``)."""
    negative_zero = cls(*([-0.0] * len(cls())))

    def rows(block: FloatArray) -> list[Any]:
        return list(map(operator.add, repeat(negative_zero), zip(*block.T.tolist(), strict=True)))

    return rows


_VECTOR_ROWS = {cls: _vector_rows(cls) for cls in _VECTORS}


def prepare_pg_color(a: pygame.Color, b: ColorValue) -> Prepared[pygame.Color]:
    """:func:`lerp_pg_color` prepared: HSV, shorter hue (:func:`prepare_color`); a colour
    name, hex string or int ``b`` is read by ``pygame.Color`` first (``at(1.0)`` is that Color).

    >>> tuple(prepare_pg_color(pygame.Color(255, 0, 0), "lime").at(0.5))  # a Color
    (255, 255, 0, 255)
    """
    end = as_color("b", b) if isinstance(b, (str, int)) and not isinstance(b, bool) else b
    return prepare_color(a, cast("ColorLike", end))


def as_color(name: str, value: object) -> pygame.Color:
    """``pygame.Color(value)``, or the error naming ``name`` and showing the value."""
    try:
        color = pygame.Color(cast("ColorValue", value))  # (pygame checks what it is)
    except (TypeError, ValueError) as exc:
        raise type(exc)(f"{name} must be a pygame colour, got {value!r}: {exc}") from None
    return color


def keep_type(cls: type) -> Callable[[Any], Any]:
    """A writer for attributes holding a ``cls`` value: anything else ``cls`` accepts is
    converted (a tuple end becomes a ``Vector2``, ``"red"`` a ``Color``), so the attribute
    keeps its type; a value ``cls`` refuses is passed on for the attribute to refuse.

    >>> v = keep_type(pygame.Vector2)((3, 4))
    >>> type(v).__name__, tuple(v)
    ('Vector2', (3.0, 4.0))
    """

    def write(value: Any) -> Any:
        if isinstance(value, cls):  # (a subclass value stays as it is)
            return value
        try:
            return cls(value)
        except (TypeError, ValueError):
            return value

    return write


with_prepare(lerp_vector, prepare_vector)
with_prepare(lerp_pg_color, prepare_pg_color)
register_default(pygame.math.Vector2, lerp_vector)
register_default(pygame.math.Vector3, lerp_vector)
register_default(pygame.Color, lerp_pg_color)
register_default(Rect, lerp_rect)
if FRect is not None:  # classic pygame has no FRect
    register_default(FRect, lerp_rect)
