"""``Rect`` and ``FRect`` values: interpolation, and conversions for writing them.

pygame stores ``Rect`` coordinates as ints. pygame-ce *truncates* a float assigned to one
(``rect.x = 3.99`` gives 3, ``-3.99`` gives -3), so a tween written through it stops a pixel
short and jitters by a pixel around zero; classic pygame 2.6 rounds halves away from zero
(2.5 gives 3, -2.5 gives -3), an uneven step at zero. Here every float bound for a ``Rect``
is rounded half up, ``⌊x + ½⌋``, instead, on both: an even pattern of steps, and an end
value that lands exactly. ``FRect`` (pygame-ce only) keeps floats.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from typing import Any, TypeVar, overload

import numpy as np
import numpy.typing as npt
import pygame

from tweenlib._validate import knob, real
from tweenlib.interpolate.prepared import streaming
from tweenlib.typing import FloatArray

__all__ = [
    "FRect",
    "as_frect",
    "as_rect",
    "lerp_rect",
    "round_half_up",
    "round_rect_attribute",
    "round_rect_rows",
]

Rect = pygame.Rect
#: ``pygame.FRect`` on pygame-ce, None on classic pygame (which has no float rect).
FRect: type | None = getattr(pygame, "FRect", None)
_RECTS: tuple[type, ...] = (Rect,) if FRect is None else (Rect, FRect)
#: A ``Rect`` or an ``FRect``: ``lerp_rect`` gives the type of its first argument back (a
#: string bound: classic pygame has no FRect at run time).
RectT = TypeVar("RectT", bound="pygame.Rect | pygame.FRect")
_floor = math.floor
_isfinite = math.isfinite


def round_half_up(x: float) -> int:
    """``⌊x + ½⌋``: the nearest int, halves upwards (even steps for a moving value).

    >>> round_half_up(2.5), round_half_up(-2.5), round_half_up(-3.99)
    (3, -2, -4)
    """
    return _floor(x + 0.5)


def _components(name: str, value: Any) -> tuple[float, float, float, float]:
    """``(x, y, w, h)`` of a Rect, an FRect or a sequence of 4 numbers, as finite floats."""
    if isinstance(value, _RECTS):
        r: Any = value
        return float(r.x), float(r.y), float(r.w), float(r.h)
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__"):
        raise TypeError(
            f"{name} must be a Rect, FRect or (x, y, w, h), got {value!r} ({type(value).__name__})"
        )
    if len(value) != 4:
        raise ValueError(
            f"{name} must have 4 components (x, y, w, h), got {len(value)}: {value!r}"
        )
    c = [real(f"{name}[{i}]", v) for i, v in enumerate(value)]
    return c[0], c[1], c[2], c[3]


@overload
def lerp_rect(a: RectT, b: RectT | Sequence[float], t: float) -> RectT: ...
@overload
def lerp_rect(
    a: RectT, b: RectT | Sequence[float], t: npt.NDArray[np.floating[Any]]
) -> FloatArray: ...
def lerp_rect(a: Any, b: Any, t: Any) -> Any:
    """``(1 − t)·a + t·b`` per component ``(x, y, w, h)``, ``type(a)`` back.

    A ``Rect`` gets its components rounded half up (:func:`round_half_up`), an ``FRect`` keeps
    floats. ``b`` may be a Rect, FRect or ``(x, y, w, h)``; ``t`` may leave [0, 1]. An ndarray
    ``t`` gives an array ``t.shape + (4,)`` (rounded for a ``Rect``, as the scalar path).

    >>> r = lerp_rect(pygame.Rect(0, 0, 10, 10), pygame.Rect(10, 5, 20, 10), 0.25)
    >>> type(r).__name__, tuple(r)
    ('Rect', (3, 1, 13, 10))
    """
    t = knob(t)
    ax, ay, aw, ah = _components("a", a)
    bx, by, bw, bh = _components("b", b)
    exact = isinstance(a, Rect)  # ints: a Rect or a subclass of it
    if isinstance(t, np.ndarray):
        tt = t[..., None]
        out = (1.0 - tt) * np.array([ax, ay, aw, ah]) + tt * np.array([bx, by, bw, bh])
        return np.floor(out + 0.5) if exact else out
    s = 1.0 - t
    vals = (s * ax + t * bx, s * ay + t * by, s * aw + t * bw, s * ah + t * bh)
    if exact:
        return type(a)(*(_floor(v + 0.5) for v in vals))
    return type(a)(*vals)


def round_rect_attribute(value: object) -> object:
    """A value about to be assigned to an attribute *of* a ``Rect`` (``x``, ``center``, ...):
    numbers rounded half up, pairs per component; anything else is passed on to pygame.

    >>> round_rect_attribute(3.5), round_rect_attribute((399.7, -0.5)), round_rect_attribute(7)
    (4, (400, 0), 7)
    """
    if type(value) is float:
        if not _isfinite(value):
            raise ValueError(f"a Rect attribute needs a finite value, got {value!r}")
        return _floor(value + 0.5)
    if isinstance(value, (tuple, list, pygame.Vector2)) and len(value) == 2:
        x, y = value
        return (_round_any(x, value), _round_any(y, value))
    return value


def _round_rect_stream(block: FloatArray) -> Iterator[Any] | None:
    """:func:`round_rect_attribute` of many values at once, as the Tweener's batch path
    writes them (streamed; ``round_rect_rows`` is the list): an ``(m, 1)`` block gives
    ints, ``(m, 2)`` int pairs; None for any other width or a value too large or not finite
    (row by row, the scalar form says why).

    >>> round_rect_rows(np.array([[399.7, -0.5], [2.5, 1.0]]))
    [(400, 0), (3, 1)]
    """
    if block.shape[1] > 2 or not (np.abs(block) < _ROWS_LIMIT).all():
        return None
    whole = np.floor(block + 0.5).astype(np.int64)  # (round half up, as math.floor does)
    if block.shape[1] == 1:
        ints: list[int] = whole[:, 0].tolist()
        return iter(ints)
    return zip(*whole.T.tolist(), strict=True)


#: The one-call form of :func:`_round_rect_stream` (a list, or None), carrying the stream.
round_rect_rows: Callable[[FloatArray], list[Any] | None] = streaming(_round_rect_stream)


#: Values beyond pygame's coordinates (and NaN, which compares False) go row by row.
_ROWS_LIMIT = 2.0**62


def _round_any(c: Any, whole: Any) -> Any:
    if type(c) is int:
        return c
    if isinstance(c, (float, np.floating)):
        if not _isfinite(c):
            raise ValueError(f"a Rect attribute needs finite values, got {whole!r}")
        return _floor(c + 0.5)
    return c  # not a number: pygame raises its own TypeError


def as_rect(value: object) -> object:
    """A value about to be assigned to an attribute holding a ``Rect``: a ``Rect`` (an FRect
    or ``(x, y, w, h)`` rounded half up); anything else is passed on.

    >>> r = as_rect((0.5, 1.49, 10, 10.5))
    >>> type(r).__name__, tuple(r)
    ('Rect', (1, 1, 10, 11))
    """
    if isinstance(value, Rect):
        return value
    try:
        comps = _components("value", value)
    except (TypeError, ValueError):
        return value  # not rect-like: let the attribute accept or refuse it
    return Rect(*(_floor(c + 0.5) for c in comps))


def as_frect(value: object) -> object:
    """A value about to be assigned to an attribute holding an ``FRect``: an ``FRect``."""
    if FRect is None or isinstance(value, FRect):
        return value
    try:
        return FRect(*_components("value", value))
    except (TypeError, ValueError):
        return value
