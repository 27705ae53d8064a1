"""``move_toward``: a step of at most ``max_delta`` straight toward a target.

``d = target − current``; if ``|d| <= max_delta`` the result is ``target`` exactly, else
``current + d·(max_delta / |d|)``. ``|d|`` is the Euclidean length of the whole vector (not
per component), so a diagonal move is as fast as a straight one, and a step never passes
the target. ndarrays are rows of points (each row moves on its own).
"""

from __future__ import annotations

import math
import sys
from collections.abc import Sequence
from typing import Any, Generic, TypeVar, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import finite_array, non_negative, real
from tweenlib.interpolate import shortest_angle
from tweenlib.motion import _values as vals
from tweenlib.typing import FloatArray


# Numbers give floats, arrays float arrays, tuples and lists of numbers the same kind of
# floats; vector objects (pygame.Vector2) come back in their own kind.
@overload
def move_toward(current: float, target: float, max_delta: float) -> float: ...
@overload
def move_toward(
    current: npt.NDArray[Any], target: npt.ArrayLike, max_delta: float
) -> FloatArray: ...
@overload
def move_toward(
    current: tuple[float, ...], target: Sequence[float], max_delta: float
) -> tuple[float, ...]: ...
@overload
def move_toward(
    current: list[float], target: Sequence[float], max_delta: float
) -> list[float]: ...
@overload
def move_toward(current: Any, target: Any, max_delta: float) -> Any: ...
def move_toward(current: Any, target: Any, max_delta: float) -> Any:
    """``target`` if within ``max_delta`` of ``current``, else ``max_delta`` along the way.

    >>> move_toward(0.0, 10.0, 3.0)
    3.0
    >>> move_toward((0.0, 0.0), (3.0, 4.0), 2.5)  # length 5: half way
    (1.5, 2.0)
    >>> move_toward((0.0, 0.0), (3.0, 4.0), 7.0)
    (3.0, 4.0)
    """
    if (
        type(current) is float
        and type(target) is float
        and type(max_delta) is float
        and 0.0 <= max_delta < 1e309  # 1e309 parses to inf: a constant
        and -1e309 < target - current < 1e309  # NaN or inf at either end fails this
    ):  # the scalar path, inlined
        d = target - current
        return target if abs(d) <= max_delta else current + math.copysign(max_delta, d)
    m = non_negative("max_delta", max_delta)
    if isinstance(current, np.ndarray) or isinstance(target, np.ndarray):
        return _move_rows(current, target, m)
    kind = vals.kind_of("current", current)
    x = vals.check("current", current)
    g = vals.check("target", target, kind, x)
    d = vals.sub(kind, g, x)
    n = vals.norm(kind, d)
    if kind == vals.NUM:  # (an overflowed d still has its sign)
        out = g if n <= m else x + math.copysign(m, d)
    elif n == math.inf:  # d or its length overflowed: step along the unit vector
        u, n = vals.toward(kind, x, g)
        out = g if n <= m else vals.shift(kind, x, m, u)
    else:
        out = g if n <= m else vals.shift(kind, x, m / n, d)
    return vals.export(kind, out, isinstance(current, list))


def _move_rows(current: Any, target: Any, m: float) -> Any:
    """The batch path: rows of points (the last axis is the vector), broadcasting."""
    x, g = np.atleast_1d(finite_array("current", current), finite_array("target", target))
    try:
        x, g = np.broadcast_arrays(x, g)
    except ValueError:
        raise ValueError(
            f"current and target must broadcast, got shapes {x.shape} and {g.shape}"
        ) from None
    with np.errstate(over="ignore", invalid="ignore"):  # rows past the float range: below
        d = g - x
        n = np.sqrt(np.sum(d * d, axis=-1, keepdims=True))
        out = np.where(n <= m, g, x + d * (m / np.where(n > 0.0, n, 1.0)))
    far = np.isinf(n[..., 0])
    if far.any():  # d or d·d overflowed: the halves, scaled by their largest component
        half = 0.5 * g[far] - 0.5 * x[far]
        top = np.max(np.abs(half), axis=-1, keepdims=True)
        u = half / top
        norm = np.sqrt(np.sum(u * u, axis=-1, keepdims=True))
        with np.errstate(over="ignore"):
            reach = 2.0 * top * norm  # may be inf: then it is out of reach
        out[far] = np.where(reach <= m, g[far], x[far] + (u / norm) * m)
    return out


def move_toward_angle(current: Any, target: Any, max_delta: float, degrees: bool = False) -> Any:
    """:func:`move_toward` along the shorter arc (radians, or ``degrees=True``).

    Within reach the result is ``target`` itself; otherwise ``current ± max_delta``, not
    wrapped. Numbers or arrays.

    >>> move_toward_angle(350.0, 10.0, 5.0, degrees=True)
    355.0
    >>> move_toward_angle(350.0, 10.0, 30.0, degrees=True)
    10.0
    """
    m = non_negative("max_delta", max_delta)
    if isinstance(current, np.ndarray) or isinstance(target, np.ndarray):
        x, g = vals.check("current", current), vals.check("target", target)
        d = shortest_angle(x, g, degrees=degrees)
        return np.where(np.abs(d) <= m, g, x + np.copysign(m, d))
    x, g = real("current", current), real("target", target)
    d = shortest_angle(x, g, degrees=degrees)
    return g if abs(d) <= m else x + math.copysign(m, d)


#: The kind of value the motion moves (a float, a tuple, an array, a vector).
V = TypeVar("V")


class MoveToward(Generic[V]):
    """The stateful ``Motion`` form of :func:`move_toward`, at ``max_delta_per_second``.

    >>> m = MoveToward((0.0, 0.0), max_delta_per_second=10.0)
    >>> m.step(0.25, (30.0, 40.0))
    (1.5, 2.0)
    >>> m.velocity
    (6.0, 8.0)
    """

    __slots__ = ("_as_list", "_g", "_kind", "_rate", "_targeted", "_v", "_x")

    def __init__(self, value: V, max_delta_per_second: float, *, target: V | None = None) -> None:
        self._rate = non_negative("max_delta_per_second", max_delta_per_second)
        kind = vals.kind_of("value", value)
        x = vals.check("value", value)
        self._g = x if target is None else vals.check("target", target, kind, x)
        self._kind, self._x, self._targeted = kind, x, target is not None
        self._v = vals.zero(kind, x)
        self._as_list = isinstance(value, list)

    @property
    def value(self) -> V:
        value: V = vals.export(self._kind, self._x, self._as_list)
        return value

    @property
    def target(self) -> V:
        """The target followed: from ``target=`` or the last step (the starting value before
        any)."""
        value: V = vals.export(self._kind, self._g, self._as_list)
        return value

    @property
    def velocity(self) -> V:
        """The mean velocity of the last step, ``Δvalue / dt`` (zero before any, or dt = 0);
        a component past the float range reads as ±1.8e308."""
        value: V = vals.export(self._kind, self._v, self._as_list)
        return value

    def snap(self, value: V) -> None:
        """Jump to ``value`` (the velocity of the last step reads zero); the target is kept.

        >>> m = MoveToward(0.0, max_delta_per_second=2.0, target=10.0)
        >>> m.snap(9.5); (m.update(1.0), m.velocity)
        (10.0, 0.5)
        """
        kind = self._kind
        x = vals.check("value", value, kind, self._x)
        self._x, self._v = x, vals.zero(kind, x)

    def update(self, dt: float, target: V | None = None) -> V:
        """Move at most ``max_delta_per_second·dt`` toward ``target`` (the held target if
        ``None``: from ``target=`` or the last step); returns the new value."""
        if target is None:
            if not self._targeted:
                raise vals.no_target("MoveToward", ", or MoveToward(..., target=)")
            target = self._g  # the held form: checking it again gives it back
        if (
            self._kind == vals.NUM
            and type(dt) is float
            and type(target) is float
            and 0.0 < dt < 1e309
            and -1e309 < target < 1e309
        ):  # the scalar path, inlined (rate·dt overflowing to inf just means "arrive")
            x0, d = self._x, target - self._x
            reach = self._rate * dt
            x = target if abs(d) <= reach else x0 + math.copysign(reach, d)
            v = (x - x0) / dt
            if not -1e309 < v < 1e309:  # past the float range: the largest float
                v = math.copysign(vals.MAX, v)
            self._x, self._g, self._v, self._targeted = x, target, v, True
            return x
        dt = vals.check_dt(dt)
        kind = self._kind
        g = vals.check("target", target, kind, self._x)
        reach = min(self._rate * dt, sys.float_info.max)  # a huge rate·dt may overflow to inf
        x = vals.check("value", move_toward(self._x, g, reach), kind, self._x)
        dx = vals.sub(kind, x, self._x)
        self._v = vals.per_second(kind, dx, dt) if dt > 0.0 else vals.zero(kind, x)
        self._x, self._g, self._targeted = x, g, True
        value: V = vals.export(kind, x, self._as_list)
        return value

    step = update
    """The ``Motion`` step: ``update(dt, target)``."""

    def arrived(self, tolerance: float) -> bool:
        """Whether ``|target − value| <= tolerance`` (Euclidean; every row for arrays)."""
        tol = non_negative("tolerance", tolerance)
        gap = vals.norm(self._kind, vals.sub(self._kind, self._g, self._x))
        return bool(np.all(gap <= tol))
