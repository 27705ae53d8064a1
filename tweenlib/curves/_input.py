"""Point and parameter checks for the curves package (internal).

Points arrive as sequences, ``(n, dim)`` arrays or vector objects such as ``pygame.Vector2``
(converted with ``tuple(p)``; pygame is never imported). Every check names the argument and
shows the offending value (docs/architecture.md, "Checks").
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

import numpy as np

from tweenlib._validate import short
from tweenlib.typing import FloatArray

__all__ = ["as_named_points", "as_point", "as_points", "check_dim", "read_only"]


def read_only(arr: FloatArray) -> FloatArray:
    """``arr`` marked read-only (curves are immutable; their arrays must not change)."""
    arr.setflags(write=False)
    return arr


def _coords(name: str, p: Any) -> tuple[float, ...]:
    """One point as a tuple of finite floats."""
    if type(p) is tuple or type(p) is list:  # the common case, without the ABC check
        pass
    elif isinstance(p, (str, bytes)) or not isinstance(p, Iterable):
        if isinstance(p, (int, float, np.integer, np.floating)) and not isinstance(p, bool):
            p = (p,)  # a bare number is a 1-D point
        else:
            raise TypeError(f"{name} must be a point (a sequence of numbers), got {short(p)}")
    try:
        xs = tuple(map(float, p))
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must hold numbers, got {short(p)}") from exc
    if not xs:
        raise ValueError(f"{name} must have at least one coordinate, got {short(p)}")
    for x in xs:
        if not math.isfinite(x):
            raise ValueError(f"{name} must be finite, got {x!r} in {short(p)}")
    return xs


def as_points(name: str, value: Any, min_count: int = 1) -> FloatArray:
    """``value`` as a fresh ``(n, dim)`` float64 array of finite points, n >= ``min_count``.

    >>> as_points("points", [(0, 1), (2, 3)]).tolist()
    [[0.0, 1.0], [2.0, 3.0]]
    """
    if isinstance(value, np.ndarray) and value.ndim == 2 and value.dtype.kind in "fiu":
        arr = np.array(value, dtype=np.float64)  # fast path; copy so the caller cannot mutate
        if not np.isfinite(arr).all():
            r, c = np.argwhere(~np.isfinite(arr))[0]
            raise ValueError(f"{name}[{r}] must be finite, got {arr[r, c]!r} in {arr[r]!r}")
    else:
        if isinstance(value, (str, bytes)) or not isinstance(value, Iterable):
            raise TypeError(f"{name} must be a sequence of points, got {short(value)}")
        rows = [_coords(f"{name}[{i}]", p) for i, p in enumerate(value)]
        if rows:
            check_dim(name, rows)
        arr = np.array(rows, dtype=np.float64).reshape(len(rows), -1 if rows else 1)
    if arr.shape[0] < min_count:
        raise ValueError(
            f"{name} needs at least {min_count} points, got {arr.shape[0]}: {short(value)}"
        )
    if arr.shape[1] < 1:
        raise ValueError(f"{name} must have at least one coordinate per point, got {arr.shape}")
    return arr


def check_dim(name: str, rows: list[tuple[float, ...]]) -> None:
    """Raise unless every row has the dimension of the first."""
    dim = len(rows[0])
    for i, r in enumerate(rows):
        if len(r) != dim:
            raise ValueError(
                f"{name} mixes dimensions: {name}[0] has {dim} coordinates "
                f"but {name}[{i}] = {r!r} has {len(r)}"
            )


def as_point(name: str, value: Any, dim: int) -> tuple[float, ...]:
    """One finite point of dimension ``dim`` as a tuple of floats.

    >>> as_point("point", (1, 2), 2)
    (1.0, 2.0)
    """
    xs = _coords(name, value)
    if len(xs) != dim:
        raise ValueError(f"{name} must have {dim} coordinates, got {len(xs)}: {short(value)}")
    return xs


def as_named_points(pairs: list[tuple[str, Any]]) -> FloatArray:
    """Points given as separate named arguments (``a``, ``b``, ...) as one ``(n, dim)`` array.

    >>> as_named_points([("a", (0, 0)), ("b", (1, 2))]).tolist()
    [[0.0, 0.0], [1.0, 2.0]]
    """
    rows = [_coords(name, p) for name, p in pairs]
    first, dim = pairs[0][0], len(rows[0])
    for (name, _), r in zip(pairs, rows, strict=True):
        if len(r) != dim:
            raise ValueError(
                f"{name} has {len(r)} coordinates but {first} has {dim}: {name}={r!r}"
            )
    return np.array(rows, dtype=np.float64)
