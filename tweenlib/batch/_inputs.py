"""Checking the arguments given to a batch, every row before any is stored (internal).

Each check names the argument, the row and the column of the first bad entry and shows the
value (``starts[3, 1] must be finite, got nan``), so a failed ``add_many`` points at the row
to fix; the batch is only touched once every check has passed.

Arrays are real numbers only (:func:`real_array`): numpy would turn bools into 0/1, drop an
imaginary part, read ``"1.5"`` as 1.5 and a datetime as its tick count, so those kinds
(and object arrays) are refused with a ``TypeError`` naming the argument. Ids are integers,
each at most once (:func:`distinct`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from tweenlib import easing
from tweenlib._validate import suggest
from tweenlib.easing import CubicBezier, Easing, Made, Steps, is_builtin
from tweenlib.follow.phase import MODES
from tweenlib.tween.columns import MAX_TIME
from tweenlib.typing import FloatArray

__all__ = [
    "COLUMNS",
    "MAX_DURATION",
    "MAX_TIME",
    "MIN_DURATION",
    "bools",
    "capacity_of",
    "check_finite",
    "choice_of",
    "columns",
    "distinct",
    "ease_of",
    "floats",
    "id_array",
    "mode_codes",
    "number",
    "per_id",
    "real_array",
    "repeats",
    "row_count",
    "rows",
    "size_of",
]

#: The shortest non-zero duration: the smallest normal float, so that ``1/duration`` (the
#: batch's per-frame multiplier) is finite; subnormal durations are refused.
MIN_DURATION = float(np.finfo(np.float64).tiny)

#: The longest duration, a quarter of the largest float; the furthest a batch clock goes is
#: half of it (``MAX_TIME``, the column store's): loop origins ``(k + 1)·duration`` stay finite.
MAX_DURATION = float(np.finfo(np.float64).max) / 4.0

#: numpy kinds that are real numbers: signed and unsigned integers, floats.
_REAL_KINDS = "iuf"
_KIND_NAMES = {"b": "bools", "c": "complex numbers", "M": "datetimes", "m": "timedeltas",
               "U": "strings", "S": "bytes", "O": "objects", "V": "records"}  # fmt: skip


def real_array(name: str, value: Any) -> FloatArray:
    """``value`` as a float64 array if it holds real numbers (ints, floats) only, else a
    ``TypeError`` naming ``name`` and the kind found. Ragged sequences raise ``ValueError``.

    >>> real_array("speed", [1, 2.5]).tolist()
    [1.0, 2.5]
    >>> real_array("speed", [1 + 2j])
    Traceback (most recent call last):
    ...
    TypeError: speed must be real numbers (ints or floats), got complex numbers [(1+2j)]
    """
    raw = _array(name, value)
    if raw.dtype.kind not in _REAL_KINDS:
        kind = _KIND_NAMES.get(raw.dtype.kind, str(raw.dtype))
        raise TypeError(f"{name} must be real numbers (ints or floats), got {kind} {short(value)}")
    out: FloatArray = raw.astype(np.float64)
    return out


def _array(name: str, value: Any) -> np.ndarray[Any, Any]:
    try:
        return np.asarray(value)
    except ValueError:  # ragged nesting
        raise ValueError(
            f"{name} must be a number or rows of equal length, got {short(value)}"
        ) from None


def id_array(name: str, value: Any) -> np.ndarray[Any, np.dtype[np.int64]]:
    """``value`` as a flat int64 array of row ids (integers only), or ``TypeError``."""
    arr = _array(name, value)
    if arr.size == 0:
        return np.zeros(0, dtype=np.int64)  # (an empty list is float64 to numpy)
    if arr.dtype.kind not in "iu" or (arr.dtype.kind == "u" and int(arr.max()) >= 2**63):
        raise TypeError(f"{name} must be integer row ids, got {short(value)}")
    return arr.astype(np.int64).reshape(-1)


def distinct(name: str, ids: np.ndarray[Any, np.dtype[np.int64]]) -> None:
    """Refuse an id given twice, naming the first repeat (``ids[2] = 0 is given twice``)."""
    if ids.size < 2:
        return
    _, first = np.unique(ids, return_index=True)
    if first.size != ids.size:
        dup = int(np.setdiff1d(np.arange(ids.size), first)[0])
        raise ValueError(f"{name}[{dup}] = {int(ids[dup])} is given twice")


def per_id(name: str, value: Any, m: int) -> FloatArray:
    """``value`` as ``m`` floats, one per id (one value broadcasts); the length checked."""
    arr = real_array(name, value)
    if arr.ndim == 0:
        return np.full(m, float(arr))
    if arr.ndim != 1 or arr.shape[0] != m:
        got = f"{arr.shape[0]}" if arr.ndim == 1 else f"shape {arr.shape}"
        raise ValueError(f"{name} must be one value or {m} values (one per id), got {got}")
    return arr


def _at(name: str, index: tuple[int, ...]) -> str:
    return f"{name}[{', '.join(str(i) for i in index)}]" if index else name


def size_of(name: str, value: Any, inner: int) -> int | None:
    """The row count ``value`` implies (None for one value that broadcasts)."""
    if isinstance(value, str):
        return None
    try:
        shape = np.shape(value)
    except ValueError:  # ragged rows: their count is still the length
        return len(value)
    if len(shape) <= inner:
        return None
    return int(shape[0])


def rows(
    name: str, value: Any, width: int, m: int, channels: bool, single: bool = False
) -> FloatArray:
    """``value`` as ``(m, width)`` floats: one row of ``width`` broadcasts; finite, and
    0-255 when ``channels`` (colour rows). ``single``: the value of one row (``add``), so a
    bad entry is named by its column alone."""
    try:
        np.asarray(value)
    except ValueError:
        _ragged(name, value, width)
    arr = real_array(name, value)
    if width == 1 and arr.ndim == 1 and arr.shape[0] == m and m != 1:
        arr = arr[:, None]  # a plain list of numbers for width-1 rows
    if arr.ndim == 0 and width == 1:
        arr = arr.reshape(1)
    if arr.ndim == 1:
        if arr.shape[0] != width:
            raise ValueError(
                f"{name} must have {width} values a row (width={width}), got {short(value)}"
            )
        arr = np.broadcast_to(arr, (m, width))
    elif arr.ndim != 2 or arr.shape[1] != width:
        raise ValueError(
            f"{name} must have shape ({m}, {width}) or ({width},) (width={width}), "
            f"got shape {arr.shape}"
        )
    if arr.shape[0] != m:
        raise ValueError(f"{name} has {arr.shape[0]} rows where {m} are expected")
    bad = ~np.isfinite(arr)
    if bad.any():
        i, j = (int(x) for x in np.argwhere(bad)[0])
        where = _at(name, (j,) if single else (i, j))
        raise ValueError(f"{where} must be finite, got {float(arr[i, j])!r}")
    if channels:
        bad = (arr < 0.0) | (arr > 255.0)
        if bad.any():
            i, j = (int(x) for x in np.argwhere(bad)[0])
            where = _at(name, (j,) if single else (i, j))
            raise ValueError(f"{where} must be a colour channel in 0-255, got {arr[i, j]!r}")
    return arr


def _ragged(name: str, value: Any, width: int) -> None:
    """Find the row of a ragged sequence that has the wrong length, and refuse it."""
    if isinstance(value, Sequence) and not isinstance(value, str):
        for i, row in enumerate(value):
            n = len(row) if isinstance(row, Sequence) and not isinstance(row, str) else None
            if n != width:
                raise ValueError(
                    f"{name}[{i}] must have {width} values (width={width}), got {short(row)}"
                )
    raise TypeError(f"{name} must be numbers, got {short(value)}")


def floats(name: str, value: Any, m: int, minimum: float = 0.0) -> FloatArray:
    """``value`` as ``m`` finite floats ``>= minimum`` (a scalar broadcasts)."""
    arr = _one_per_row(name, real_array(name, value), m, value)
    bad = ~np.isfinite(arr)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"{_row(name, value, i)} must be finite, got {float(arr[i])!r}")
    low = arr < minimum
    if low.any():
        i = int(np.flatnonzero(low)[0])
        raise ValueError(f"{_row(name, value, i)} must be >= {minimum:g}, got {float(arr[i])!r}")
    return arr


def repeats(name: str, value: Any, m: int) -> FloatArray:
    """``value`` as ``m`` integers ``>= -1`` (-1 repeats forever), as floats."""
    arr = _one_per_row(name, real_array(name, value), m, value)
    frac = ~np.isfinite(arr) | (arr != np.round(arr))
    if frac.any():
        i = int(np.flatnonzero(frac)[0])
        raise TypeError(f"{_row(name, value, i)} must be an integer, got {float(arr[i])!r}")
    low = arr < -1.0
    if low.any():
        i = int(np.flatnonzero(low)[0])
        raise ValueError(
            f"{_row(name, value, i)} must be >= -1 (-1 for forever), got {int(arr[i])}"
        )
    return arr


def bools(name: str, value: Any, m: int) -> FloatArray:
    """``value`` as ``m`` bools (a scalar broadcasts), as 0.0/1.0."""
    arr = np.asarray(value)
    if arr.dtype != np.bool_:
        raise TypeError(f"{name} must be bools, got {short(value)}")
    return _one_per_row(name, arr.astype(np.float64), m, value)


def _one_per_row(name: str, arr: FloatArray, m: int, value: Any) -> FloatArray:
    if arr.ndim == 0:
        return np.full(m, float(arr))
    if arr.ndim != 1 or arr.shape[0] != m:
        got = f"{arr.shape[0]}" if arr.ndim == 1 else f"shape {arr.shape}"
        raise ValueError(f"{name} must be one value or {m} values, got {got}")
    return arr


def _row(name: str, value: Any, i: int) -> str:
    return name if np.ndim(value) == 0 else f"{name}[{i}]"


def ease_of(name: str, spec: Any) -> Easing:
    """A built-in easing, a CSS ``cubic_bezier``/``steps`` or a factory easing, or raise.

    Arbitrary callables are refused: the batch runs each easing on a whole array, which
    only these are known to do (exactly at the ends, to 1e-12 of their scalar path).
    """
    if isinstance(spec, str):
        try:
            return easing.get(spec)
        except ValueError as exc:
            raise ValueError(f"{name}: {exc}") from None
    if is_builtin(spec) or isinstance(spec, (CubicBezier, Steps, Made)):
        found: Easing = spec
        return found
    raise TypeError(
        f"{name} must be a built-in easing name or easing, or a cubic_bezier/steps easing, "
        f"got {short(spec)} ({type(spec).__name__})"
    )


def short(value: Any, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


# -- FollowerBatch's columns: messages name the row and the column -------------------------
#: The numeric columns of a follower row, in the order a 2-D ``rows`` array gives them.
COLUMNS: tuple[str, ...] = ("speed", "start", "lateral_offset", "angle_offset")


def choice_of(name: str, value: Any, choices: tuple[str, ...]) -> str:
    """``value`` if it is one of ``choices``, else ``ValueError`` with the nearest."""
    if isinstance(value, str) and value in choices:
        return value
    near = suggest(value, choices, 2, cutoff=0.0)
    raise ValueError(f"{name} must be one of {choices}, got {value!r}; did you mean {near}?")


def capacity_of(value: Any) -> int:
    """An int >= 1 (not a bool, float or string), or ``ValueError`` naming ``capacity``."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise ValueError(f"capacity must be an int >= 1, got {value!r}")
    return int(value)


def columns(speed: Any, start: Any, lateral: Any, angle: Any) -> dict[str, FloatArray]:
    """The numeric columns as float arrays (0-d or 1-d), rows of ``speed`` unpacked."""
    given = {"speed": speed, "start": start, "lateral_offset": lateral, "angle_offset": angle}
    out = {name: real_array(f"column {name!r}", val) for name, val in given.items()}
    rows = out["speed"]
    if rows.ndim == 2:
        width = rows.shape[1]
        if not 1 <= width <= len(COLUMNS):
            raise ValueError(
                f"rows must have 1 to {len(COLUMNS)} columns {COLUMNS}, got width {width}"
            )
        for j in range(width):
            out[COLUMNS[j]] = rows[:, j]
    for name, arr in out.items():
        if arr.ndim > 1:
            raise ValueError(f"column {name!r} must be a number or 1-D, got shape {arr.shape}")
    return out


def row_count(cols: dict[str, Any]) -> int:
    """The number of rows: the common length of the 1-D columns (1 if all are scalars)."""
    lengths = {}
    for name, val in cols.items():
        if isinstance(val, str):
            continue
        shape = np.shape(_array(f"column {name!r}", val))
        if shape:
            lengths[name] = shape[0]
    if len(set(lengths.values())) > 1:
        text = ", ".join(f"{k} {v}" for k, v in lengths.items())
        raise ValueError(f"columns must have one length (rows), got {text}")
    return next(iter(lengths.values()), 1)


def number(name: str, value: Any) -> float:
    """A single row's number, with add_many's messages."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"column {name!r} must be real numbers (ints or floats), got {value!r}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"row 0, column {name!r}: must be finite, got {x!r}")
    return x


def check_finite(name: str, arr: FloatArray) -> None:
    """Refuse NaN and inf, naming the row and the column."""
    bad = ~np.isfinite(arr)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"row {i}, column {name!r}: must be finite, got {float(arr[i])!r}")


def mode_codes(mode: Any, m: int) -> np.ndarray[Any, np.dtype[np.int8]]:
    """``mode`` (one name or one per row) as indices into ``MODES``."""
    if isinstance(mode, str):
        names: list[Any] = [mode]
        inverse = np.zeros(m, dtype=np.intp)
    else:
        raw = _array("column 'mode'", mode)
        if raw.ndim != 1:
            raise ValueError(f"column 'mode' must be a name or 1-D, got shape {raw.shape}")
        # (numpy turns ["loop", 1] into strings: the entries given are checked, not raw's)
        for i, name in enumerate(raw.tolist() if isinstance(mode, np.ndarray) else mode):
            if not isinstance(name, str):
                raise TypeError(f"row {i}, column 'mode': must be a mode name, got {name!r}")
        uniq, inverse = np.unique(raw.astype(str), return_inverse=True)
        names = uniq.tolist()
    codes = np.empty(len(names), dtype=np.int8)
    for j, name in enumerate(names):  # over the distinct names, not the rows
        if name not in MODES:
            i = int(np.argmax(inverse == j))
            near = suggest(name, MODES, 1, cutoff=0.0)
            raise ValueError(
                f"row {i}, column 'mode': must be one of {MODES}, got {name!r}; "
                f"did you mean {near[0]!r}?"
            )
        codes[j] = MODES.index(name)
    out: np.ndarray[Any, np.dtype[np.int8]] = codes[inverse]
    return out
