"""``approach``: exponential smoothing toward a target, exact at any frame rate.

``x ← g + (x − g)·2^(−dt/h)``: each ``half_life`` ``h`` halves the remaining gap. Because
``2^(−a/h)·2^(−b/h) = 2^(−(a+b)/h)``, two steps of ``dt/2`` land where one step of ``dt``
does (to rounding), unlike the common ``x += (g − x)·k`` with a fixed ``k`` per frame. It is
the solution of ``x' = −(ln 2 / h)·(x − g)`` over ``dt``, so ``velocity`` is that slope.

Numbers, tuples/lists, ndarrays (broadcasting) and vector objects with ``+``, ``-``,
``* float`` (``pygame.Vector2``) take the formula directly. Other values (``pygame.Color``,
anything ``tweenlib.interpolate`` knows) go through ``interpolate(x, g, k)`` with
``k = 1 − 2^(−dt/h)``, and with ``space=`` a colour blends by ``lerp_color`` in that space.
The function hands a colour back in its own kind each call, so int channels round every
frame and can stop short by up to half a unit; the :class:`Approach` stepper holds float
channels and converges. ``approach_angle`` works along the shorter arc.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Sequence
from typing import Any, Generic, TypeVar, cast, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import finite_array, is_number, non_negative, positive, real
from tweenlib.interpolate import interpolate, lerp_color, parse_color, shortest_angle, to_hex
from tweenlib.interpolate.color import read_color
from tweenlib.motion import _values as vals
from tweenlib.typing import FloatArray

_LN2 = math.log(2.0)


def _keep(dt: Any, half_life: Any) -> tuple[float, float]:
    """``(dt, r)`` with ``r = 2^(−dt/h)``, the share of the gap that remains."""
    h = positive("half_life", half_life)
    step = vals.check_dt(dt)
    return step, 2.0 ** (-step / h)


# Numbers give floats, arrays float arrays, tuples and lists of numbers the same kind of
# floats; vector objects and colours (with ``space``) come back in their own kind.
@overload
def approach(
    current: float, target: float, dt: float, half_life: float, *, space: None = None
) -> float: ...
@overload
def approach(
    current: npt.NDArray[Any],
    target: npt.ArrayLike,
    dt: float,
    half_life: float,
    *,
    space: None = None,
) -> FloatArray: ...
@overload
def approach(
    current: tuple[float, ...],
    target: Sequence[float],
    dt: float,
    half_life: float,
    *,
    space: None = None,
) -> tuple[float, ...]: ...
@overload
def approach(
    current: list[float],
    target: Sequence[float],
    dt: float,
    half_life: float,
    *,
    space: None = None,
) -> list[float]: ...
@overload
def approach(
    current: Any,
    target: Any,
    dt: float,
    half_life: float,
    *,
    space: str | None = None,
    hue: str = "shorter",
) -> Any: ...
def approach(
    current: Any,
    target: Any,
    dt: float,
    half_life: float,
    *,
    space: str | None = None,
    hue: str = "shorter",
) -> Any:
    """``target + (current − target)·2^(−dt/half_life)``; ``dt == 0`` returns ``current``.

    ``space`` (``"hsv"``, ``"oklab"``, ...) blends colours in that space by ``lerp_color``.

    >>> approach(0.0, 10.0, dt=0.5, half_life=0.5)
    5.0
    >>> approach((0.0, 0.0), (8.0, 4.0), dt=1.0, half_life=0.5)
    (6.0, 3.0)
    """
    # The scalar path, inlined. 1e309 parses to inf as a constant (no global lookup); a NaN
    # or inf at either end makes current - target fail the range test.
    if (
        type(current) is float
        and type(target) is float
        and type(dt) is float
        and type(half_life) is float
        and 0.0 < dt < 1e309
        and 0.0 < half_life < 1e309
        and -1e309 < current - target < 1e309
        and space is None
    ):
        return target + (current - target) * 2.0 ** (-dt / half_life)
    step, r = _keep(dt, half_life)
    if space is not None:  # k = 1 − r without cancellation for small steps
        k = -math.expm1(-step * _LN2 / float(half_life))
        return current if step == 0.0 else lerp_color(current, target, k, space=space, hue=hue)
    return _approach(current, target, step, r)


def _approach(current: Any, target: Any, step: float, r: float) -> Any:
    if isinstance(current, np.ndarray) or isinstance(target, np.ndarray):
        x, g = finite_array("current", current), finite_array("target", target)
        if step == 0.0:
            return x.copy()
        with np.errstate(over="ignore", invalid="ignore"):
            out = g + (x - g) * r
        if not np.isfinite(out).all():  # x − g overflowed: the same formula on the halves
            out = 2.0 * (0.5 * g + (0.5 * x - 0.5 * g) * r)
        return out
    kind = _arith_kind(current)
    if kind is None:  # no arithmetic of its own: the registered interpolator blends it
        return current if step == 0.0 else interpolate(current, target, 1.0 - r)
    x = vals.check("current", current)
    g = vals.check("target", target, kind, x)
    out = x if step == 0.0 else _toward(kind, x, g, r)
    return vals.export(kind, out, isinstance(current, list))


def _toward(kind: str, x: Any, g: Any, r: float) -> Any:
    """``g + (x − g)·r``; where ``x − g`` overflows, twice that of the halves (exact
    scaling: the same bits), which lies between ``x`` and ``g`` and so is finite."""
    out = vals.shift(kind, g, r, vals.sub(kind, x, g))
    if vals.finite(kind, out):
        return out
    hx, hg = vals.halve(kind, x), vals.halve(kind, g)
    return vals.scale(kind, 2.0, vals.shift(kind, hg, r, vals.sub(kind, hx, hg)))


def _arith_kind(value: Any) -> str | None:
    """The value kind if ``value`` has the arithmetic the formula needs, else ``None``."""
    try:
        kind = vals.kind_of("current", value)
    except TypeError:
        return None
    if kind == vals.OBJ:
        try:
            value * 1.0 - value
        except TypeError:
            return None
    return kind


def approach_angle(
    current: Any, target: Any, dt: float, half_life: float, degrees: bool = False
) -> Any:
    """Approach along the shorter arc, toward ``e = current + shortest_angle(current, target)``.

    Radians by default (``degrees=True`` for pygame's unit). The result is not wrapped, so a
    stream of results is continuous; it tends to ``e``, the target plus whole turns.
    Numbers or arrays.

    >>> approach_angle(350.0, 10.0, dt=1.0, half_life=1.0, degrees=True)
    360.0
    """
    step, r = _keep(dt, half_life)
    if isinstance(current, np.ndarray) or isinstance(target, np.ndarray):
        xs = finite_array("current", current)
        ends = xs + shortest_angle(xs, finite_array("target", target), degrees=degrees)
        return xs.copy() if step == 0.0 else ends + (xs - ends) * r
    x, g = real("current", current), real("target", target)
    end = x + shortest_angle(x, g, degrees=degrees)
    return x if step == 0.0 else end + (x - end) * r


#: The kind of value the motion moves (a float, a tuple, an array, a vector).
V = TypeVar("V")


class Approach(Generic[V]):
    """The stateful ``Motion`` form of :func:`approach`: ``step(dt, target) -> value``.

    Colours (``pygame.Color``, hex strings, or any value with ``space=``) are held as float
    RGBA channels and handed back in the value's own kind, so a follow converges instead of
    stalling where an int channel would round back to where it was.

    >>> a = Approach(0.0, half_life=0.25)
    >>> a.step(0.5, 8.0)
    6.0
    >>> a.velocity  # (ln 2 / h)·(target − value)
    5.545177444479562
    """

    __slots__ = ("_g", "_h", "_hue", "_proto", "_space", "_targeted", "_x")

    def __init__(
        self,
        value: V,
        half_life: float,
        *,
        space: str | None = None,
        hue: str = "shorter",
        target: V | None = None,
    ) -> None:
        self._h = vals.time_scale("half_life", half_life, _LN2)  # a finite velocity rate
        self._hue, self._proto = hue, None  # _proto: the colour whose kind the output takes
        self._x: Any
        self._g: Any
        if space is None and _arith_kind(value) is None:
            space = "hsv" if _is_colour(value) else None
        self._space: str = space or ""
        if space is not None:  # colour: float channels inside, the value's kind outside
            colour: Any = value  # (any kind lerp_color reads; it checks)
            lerp_color(colour, colour, 0.0, space=space, hue=hue)  # checks space and hue
            self._proto, self._x = value, parse_color(colour)
        else:  # dt = 0 checks value and hands back a fresh copy of it
            self._x = approach(value, value, 0.0, self._h)
        self._g, self._targeted = self._x, False
        if target is not None:
            self.update(0.0, target)  # checks and takes it; the value stays

    @property
    def value(self) -> V:
        """The current value (a copy when the value is mutable: lists, arrays, vectors)."""
        if self._proto is not None:
            value: V = _colour_like(self._proto, self._x)
            return value
        x = self._x
        return cast("V", x if isinstance(x, (float, int, tuple, str)) else copy.copy(x))

    @property
    def target(self) -> V:
        """The target followed: from ``target=`` or the last step (the starting value before
        any)."""
        if self._proto is not None:
            value: V = _colour_like(self._proto, self._g)
            return value
        g = self._g
        return cast("V", g if isinstance(g, (float, int, tuple, str)) else copy.copy(g))

    @property
    def half_life(self) -> float:
        return self._h

    @property
    def velocity(self) -> V | tuple[float, ...] | None:
        """``(ln 2 / half_life)·(target − value)``, of the value's kind; colours: per RGBA
        channel, as a tuple of floats; ``None`` for a value with no subtraction (another
        interpolable type). A component past the float range reads as ±1.8e308."""
        rate, x, g = _LN2 / self._h, self._x, self._g
        if isinstance(x, np.ndarray) or isinstance(g, np.ndarray):
            with np.errstate(over="ignore"):
                return cast(
                    "V", vals.clamp(vals.ARR, rate * (np.asarray(g, dtype=np.float64) - x))
                )
        kind = vals.SEQ if self._proto is not None else _arith_kind(x)
        if kind is None:  # another interpolable type: nothing to subtract
            return None
        gap = vals.clamp(kind, vals.scale(kind, rate, vals.sub(kind, g, x)))
        value: V = vals.export(kind, gap, kind == vals.SEQ and isinstance(x, list))
        return value

    def snap(self, value: V) -> None:
        """Jump to ``value``; the target is kept (the velocity, ``(ln 2 / h)·(target −
        value)``, follows from the two: a first-order motion holds no velocity of its own).

        >>> a = Approach(0.0, half_life=0.5, target=8.0)
        >>> a.snap(6.0); a.update(0.5)  # half of the remaining gap of 2
        7.0
        """
        if self._proto is not None:
            self._x = read_color("value", value)[0]
            return
        x = self._x
        kind = _arith_kind(x)
        if kind is None:  # another interpolable type: it must be one of the same type
            if type(value) is not type(x):
                raise TypeError(
                    f"value must be a {type(x).__name__} like the motion's, got "
                    f"{type(value).__name__}"
                )
            self._x = copy.copy(value)
            return
        held = vals.check("value", value, kind, vals.check("value", x))
        self._x = vals.export(kind, held, isinstance(x, list))

    def update(self, dt: float, target: V | None = None) -> V:
        """Move toward ``target`` (the held target if ``None``: from ``target=`` or the last
        step) by ``approach`` over ``dt``; returns the new value."""
        if target is None:
            if not self._targeted:
                raise vals.no_target("Approach", ", or Approach(..., target=)")
            target = self._g
        if self._proto is None:
            x = approach(self._x, target, dt, self._h)
            if type(x) is float:  # floats are immutable: nothing to hold apart
                self._x, self._g, self._targeted = x, target, True
                return cast("V", x)
            self._x, self._g = x, copy.copy(target)  # held apart from the caller's object
            self._targeted = True
            return self.value
        step, _ = _keep(dt, self._h)
        g = target if target is self._g else read_color("target", target)[0]
        if step > 0.0:
            self._x = lerp_color(self._x, g, -math.expm1(-step * _LN2 / self._h),
                                 space=self._space, hue=self._hue)  # fmt: skip
        self._g, self._targeted = g, True
        return self.value

    step = update
    """The ``Motion`` step: ``update(dt, target)``."""

    def arrived(self, tolerance: float) -> bool:
        """Whether ``|target − value| <= tolerance`` (Euclidean; every row for arrays)."""
        tol = non_negative("tolerance", tolerance)
        if isinstance(self._x, np.ndarray) or isinstance(self._g, np.ndarray):
            gap = self._g - np.asarray(self._x, dtype=np.float64)
            return bool(np.all(np.sqrt(np.sum(gap * gap, axis=-1)) <= tol))
        xs = (self._x,) if is_number(self._x) else tuple(self._x)
        gs = (self._g,) if is_number(self._g) else tuple(self._g)
        return math.dist([float(c) for c in xs], [float(c) for c in gs]) <= tol


def _is_colour(value: Any) -> bool:
    try:
        parse_color(value)
    except (TypeError, ValueError):
        return False
    return True


def _colour_like(proto: Any, rgba: tuple[float, ...]) -> Any:
    """Float RGBA channels as a colour of ``proto``'s kind (ints rounded half up, as I/O)."""
    if isinstance(proto, str):
        return to_hex(rgba, alpha=len(to_hex(proto)) == 9)
    if isinstance(proto, (tuple, list)):
        out = rgba[: len(proto)]
        if all(isinstance(c, int) for c in proto):
            out = tuple(int(c + 0.5) for c in out)
        return list(out) if isinstance(proto, list) else tuple(out)
    return type(proto)(*(int(c + 0.5) for c in rgba))
