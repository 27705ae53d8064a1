"""Checking what is given to a :class:`~tweenlib.batch.TweenBatch`: its layout, and its rows
before any is stored (internal).

The checks of one argument are :mod:`tweenlib.batch._inputs`' (shared with
``FollowerBatch``); here are the ones that need the batch's width and colour space (a
value's numbers, a colour's channels in 0-255), the duration's limits (``1/duration``
finite, loop origins finite), the rule that ``repeat=-1`` needs a duration, and the single-row
form of them that ``add`` runs in plain Python (no numpy call for numbers, tuples and
lists) with ``add_many``'s messages.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from tweenlib._validate import choice, non_negative
from tweenlib.batch import _inputs as check
from tweenlib.easing import Easing
from tweenlib.interpolate import HUE_METHODS, SPACES
from tweenlib.tween.animation import check_repeat
from tweenlib.typing import FloatArray

__all__ = ["Checked", "Row", "check_layout", "check_many", "check_single", "check_value"]

#: One row checked by ``add``: start, end, duration, ease, delay, repeats (-1: forever) and
#: yoyo (1.0 or 0.0), as the batch stages it.
Row = tuple[tuple[float, ...], tuple[float, ...], float, Easing, float, float, float]

#: Rows checked by ``add_many``: ``(m, width)`` starts and ends, ``(m,)`` durations, the
#: ``m`` easings, ``(m,)`` delays, repeats and yoyos.
Checked = tuple[FloatArray, FloatArray, FloatArray, list[Easing], FloatArray, FloatArray,
                FloatArray]  # fmt: skip

_NAMES = ("starts", "ends", "durations", "eases", "delays", "repeats", "yoyos")


def check_layout(width: Any, capacity: Any, space: Any, hue: Any) -> None:
    """The arguments of ``TweenBatch(width, capacity, space, hue)``."""
    if isinstance(width, bool) or not isinstance(width, int) or width < 1:
        raise ValueError(f"width must be an int >= 1, got {width!r}")
    if isinstance(capacity, bool) or not isinstance(capacity, int) or capacity < 1:
        raise ValueError(f"capacity must be an int >= 1, got {capacity!r}")
    if space is not None:
        choice("space", space, SPACES)
        if width not in (3, 4):
            raise ValueError(f"width must be 3 or 4 for colour rows (space={space!r}), "
                             f"got {width}")  # fmt: skip
    choice("hue", hue, HUE_METHODS)


def _duration(value: float, name: str = "duration") -> float:
    """0, or from the smallest normal float (``1/duration`` is finite) to a quarter of the
    largest (loop origins ``(k + 1)·duration`` stay finite up to the clock's limit)."""
    if 0.0 < value < check.MIN_DURATION:
        raise ValueError(
            f"{name} must be 0 or >= {check.MIN_DURATION!r} (the smallest normal float; "
            f"1/{name} must be finite), got {value!r}"
        )
    if value > check.MAX_DURATION:
        raise ValueError(
            f"{name} must be <= {check.MAX_DURATION!r} (a quarter of the largest float), "
            f"got {value!r}"
        )
    return value


def check_value(name: str, value: Any, width: int, colour: bool) -> tuple[float, ...]:
    """One value as ``width`` floats, checked in plain Python for numbers, tuples and lists
    of floats and ints (no numpy call); other kinds go through the array check.

    >>> check_value("start", (1, 2.5), 2, False)
    (1.0, 2.5)
    >>> check_value("end", (0, 0, 300), 3, True)
    Traceback (most recent call last):
    ...
    ValueError: end[2] must be a colour channel in 0-255, got 300.0
    """
    vals = (value,) if width == 1 and type(value) in (float, int) else value
    if type(vals) not in (tuple, list) or len(vals) != width:
        return tuple(check.rows(name, value, width, 1, colour, True)[0].tolist())
    out = []
    for j, v in enumerate(vals):
        if type(v) not in (float, int):
            return tuple(check.rows(name, value, width, 1, colour, True)[0].tolist())
        x = float(v)
        if not math.isfinite(x):
            raise ValueError(f"{name}[{j}] must be finite, got {x!r}")
        if colour and not 0.0 <= x <= 255.0:
            raise ValueError(f"{name}[{j}] must be a colour channel in 0-255, got {x!r}")
        out.append(x)
    return tuple(out)


def check_single(given: tuple[Any, Any, Any, Any, Any, Any, Any], width: int, colour: bool) -> Row:
    """``add``'s checks: ``given`` is ``(start, end, duration, ease, delay, repeat, yoyo)``."""
    start, end, duration, ease, delay, repeat, yoyo = given
    row = (
        check_value("start", start, width, colour),
        check_value("end", end, width, colour),
        _duration(non_negative("duration", duration)),
        check.ease_of("ease", ease),
        non_negative("delay", delay),
        float(check_repeat(repeat)),
    )
    if not isinstance(yoyo, (bool, np.bool_)):
        raise TypeError(f"yoyo must be a bool, got {yoyo!r}")
    if row[5] == -1.0 and row[2] == 0.0:
        raise ValueError(
            "repeat = -1 needs duration > 0 (it would loop forever in no time), got 0.0"
        )
    return (*row, float(yoyo))


def _count(width: int, starts: Any, ends: Any, *per_row: Any) -> int:
    """The number of rows the arguments of ``add_many`` agree on."""
    inner = 1 if width > 1 else (1 if np.ndim(starts) == 2 else 0)
    sizes = [check.size_of("starts", starts, inner), check.size_of("ends", ends, inner)]
    sizes += [None if v is None else check.size_of(n, v, 0) for n, v in
              zip(_NAMES[2:], per_row, strict=True)]  # fmt: skip
    given = {n: s for n, s in zip(_NAMES, sizes, strict=True) if s is not None}
    if len(set(given.values())) > 1:
        shown = ", ".join(f"{s} {n}" for n, s in given.items())
        raise ValueError(f"add_many needs one row count, got {shown}")
    return next(iter(given.values()), 1)


def check_many(
    given: tuple[Any, Any, Any, Any, Any, Any, Any], width: int, colour: bool
) -> Checked:
    """``add_many``'s checks, every row before any is stored: ``given`` is ``(starts, ends,
    durations, eases, delays, repeats, yoyos)``; ``eases`` one spec for all rows, or a list,
    tuple or array of one per row."""
    starts, ends, durations, eases, delays, repeats, yoyos = given
    specs = eases if isinstance(eases, (list, tuple, np.ndarray)) else None
    m = _count(width, starts, ends, durations, specs, delays, repeats, yoyos)
    if specs is not None:
        resolved = [check.ease_of(f"eases[{i}]", s) for i, s in enumerate(specs)]
    else:
        resolved = [check.ease_of("eases", eases)] * m
    checked = (
        check.rows("starts", starts, width, m, colour),
        check.rows("ends", ends, width, m, colour),
        check.floats("durations", durations, m),
        resolved,
        check.floats("delays", delays, m),
        check.repeats("repeats", repeats, m),
        check.bools("yoyos", yoyos, m),
    )
    durs = checked[2]
    short = ((durs > 0.0) & (durs < check.MIN_DURATION)) | (durs > check.MAX_DURATION)
    if short.any():
        i = int(np.flatnonzero(short)[0])
        _duration(float(durs[i]), f"durations[{i}]")
    never = (checked[5] == -1.0) & (durs == 0.0)
    if never.any():
        i = int(np.flatnonzero(never)[0])
        raise ValueError(
            f"repeats[{i}] = -1 needs durations[{i}] > 0 (it would loop forever in no "
            "time), got 0.0"
        )
    return checked
