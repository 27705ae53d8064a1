"""A CSS ``linear()`` point list for any curve on [0, 1] or a spring: :func:`linear_from`.

What CSS authors do to ship a spring (CSS has no spring timing function): sample the motion,
keep the fewest points whose straight segments stay within an error, and write them as
``linear(...)`` with the motion's settling time as the duration.

Method: the curve is sampled on a uniform grid of ``N`` intervals and simplified by
Ramer–Douglas–Peucker (U. Ramer 1972; D. Douglas and T. Peucker 1973) with the **vertical**
deviation ``|f(t) − segment(t)|`` (the output error at the same time, which is what an easing
is judged by, rather than RDP's usual perpendicular distance) and tolerance ``0.9``, ``0.7``
or ``0.5·max_error``, the loosest whose result passes a check against the curve at the
midpoints of the grid as well; while even ``0.5`` fails, ``N`` doubles (up to 2¹⁶). Points
are rounded to the fewest decimals that still pass both checks, so
:meth:`~tweenlib.easing.PiecewiseLinear.css` is short. The guarantee is
``|f(t) − L(t)| ≤ max_error`` at the ``2N + 1`` checked times.

A motion (``tweenlib.motion.Spring`` or anything with ``value``, ``target``, ``update(dt)``
and ``at_rest(tolerance)``) is copied (``copy.copy``; the one passed in is not stepped) and
run from its current state: the curve is ``(x(τ) − x₀)/(target − x₀)`` over ``τ`` in
``[0, duration]``; ``duration`` defaults to a time on a 1/240 s grid (at most an hour) at
which it is at rest within ``max_error/4`` of the gap and one step earlier was not (found by
doubling, then bisection, each trial one ``update`` of the whole time, which a ``Spring``
takes exactly), and the curve ends at exactly 1 there.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable
from typing import Any, Protocol, runtime_checkable

import numpy as np

from tweenlib._validate import positive
from tweenlib.easing._core import FloatArray
from tweenlib.easing.piecewise import PiecewiseLinear

__all__ = ["SteppedMotion", "linear_from"]

_MAX_INTERVALS = 1 << 16
#: RDP tolerances tried, as shares of max_error, loosest first: the loosest that passes the
#: check (at the grid's midpoints too, and after rounding) keeps the fewest points.
_SHARES = (0.9, 0.7, 0.5)
_SETTLE_STEP = 1.0 / 240.0
_SETTLE_LIMIT = 3600.0


@runtime_checkable
class SteppedMotion(Protocol):
    """A motion stepped in time toward a target (``tweenlib.motion.Spring`` is one)."""

    @property
    def value(self) -> Any: ...
    @property
    def target(self) -> Any: ...
    def update(self, dt: float) -> Any: ...
    def at_rest(self, tolerance: float) -> bool: ...


def linear_from(
    source: Callable[[float], float] | SteppedMotion,
    max_error: float = 1e-3,
    *,
    duration: float | None = None,
    samples: int = 256,
) -> PiecewiseLinear:
    """A :class:`~tweenlib.easing.PiecewiseLinear` within ``max_error`` of ``source``.

    ``source`` is a callable on [0, 1] (called with floats) or a motion such as a
    ``Spring`` (method and guarantee in the module docstring); ``samples`` is the first
    grid's number of intervals. For a motion the result's ``duration`` is the seconds it
    spans: ship it as ``transition: x <duration>s <css()>``.

    >>> from tweenlib.easing import out_cubic
    >>> f = linear_from(out_cubic, max_error=0.01)
    >>> len(f.points) < 20 and abs(f(0.3) - out_cubic(0.3)) <= 0.01
    True
    """
    tol = positive("max_error", max_error)
    if tol > 0.5:
        raise ValueError(
            f"max_error must be <= 0.5 (a fraction of the whole change), got {max_error!r}"
        )
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 2:
        raise ValueError(f"samples must be an integer >= 2, got {samples!r}")
    if callable(source):
        curve, span = _callable_curve(source), None
        if duration is not None:
            raise ValueError(f"duration is only for a motion source, got duration={duration!r}")
    elif isinstance(source, SteppedMotion):
        curve, span = _motion_curve(source, tol, duration)
    else:
        raise TypeError(
            "source must be a callable on [0, 1] or a motion with value, target, update(dt) "
            f"and at_rest(tolerance) (a Spring), got {source!r} ({type(source).__name__})"
        )
    n = samples
    while True:
        fine = curve(2 * n)  # the fit uses the even samples, the check all of them
        x_fine = np.linspace(0.0, 1.0, 2 * n + 1)
        points = _fit(x_fine[::2], fine[::2], x_fine, fine, tol)
        if points is not None:
            return PiecewiseLinear(points, span)
        if 2 * n > _MAX_INTERVALS:
            raise ValueError(
                f"could not meet max_error={max_error!r} with {2 * n} samples: the source "
                "jumps or wiggles faster than that (a discontinuous curve cannot be fitted)"
            )
        n *= 2


def _fit(
    x: FloatArray, y: FloatArray, x_check: FloatArray, y_check: FloatArray, tol: float
) -> list[tuple[float, float]] | None:
    """The RDP points of the loosest tolerance that passes the check, rounded as far as the
    check allows; None if even ``tol / 2`` fails (the grid is too coarse)."""
    for share in _SHARES:
        keep = _simplify(x, y, share * tol)
        kx, ky = x[keep], y[keep]
        if _error(kx, ky, x_check, y_check) > tol:
            continue
        digits = max(1, math.ceil(math.log10(4.0 / tol)))
        for d in range(digits, 18):
            rx, ry = np.round(kx, d + 2), np.round(ky, d)
            if np.all(np.diff(rx) > 0.0) and _error(rx, ry, x_check, y_check) <= tol:
                return list(zip(rx.tolist(), ry.tolist(), strict=True))
        if share == _SHARES[-1]:
            return list(zip(kx.tolist(), ky.tolist(), strict=True))
    return None


def _simplify(x: FloatArray, y: FloatArray, tol: float) -> list[int]:
    """Ramer–Douglas–Peucker on vertical deviation: indices kept, sorted."""
    keep = [0, x.size - 1]
    stack = [(0, x.size - 1)]
    while stack:
        i, j = stack.pop()
        if j - i < 2:
            continue
        inner = slice(i + 1, j)
        chord = y[i] + (x[inner] - x[i]) * ((y[j] - y[i]) / (x[j] - x[i]))
        dev = np.abs(y[inner] - chord)
        k = int(np.argmax(dev))
        if dev[k] > tol:
            m = i + 1 + k
            keep.append(m)
            stack.append((i, m))
            stack.append((m, j))
    return sorted(keep)


def _error(px: FloatArray, py: FloatArray, x: FloatArray, y: FloatArray) -> float:
    return float(np.max(np.abs(np.interp(x, px, py) - y)))


def _callable_curve(fn: Callable[[float], float]) -> Callable[[int], FloatArray]:
    def curve(n: int) -> FloatArray:
        out = np.empty(n + 1)
        for k in range(n + 1):
            t = k / n
            value = fn(t)
            if isinstance(value, bool) or not isinstance(value, (int, float, np.number)):
                raise TypeError(f"source(t) must return a real number, got {value!r} at t={t!r}")
            v = float(value)
            if not math.isfinite(v):
                raise ValueError(f"source(t) must be finite, got {value!r} at t={t!r}")
            out[k] = v
        return out

    return curve


def _motion_curve(
    motion: SteppedMotion, tol: float, duration: float | None
) -> tuple[Callable[[int], FloatArray], float]:
    x0, goal = motion.value, motion.target
    if not (isinstance(x0, float) and isinstance(goal, float)):
        raise TypeError(
            f"source must move a float value toward a float target, got value={x0!r}, "
            f"target={goal!r}"
        )
    gap = goal - x0
    if gap == 0.0:
        raise ValueError(f"source's target must differ from its value, both are {x0!r}")
    span = _settle_time(motion, 0.25 * tol * abs(gap)) if duration is None else None
    if span is None:
        span = positive("duration", duration)

    def curve(n: int) -> FloatArray:
        runner = copy.copy(motion)
        dt = span / n
        out = np.empty(n + 1)
        out[0] = 0.0
        for k in range(1, n + 1):
            out[k] = (runner.update(dt) - x0) / gap
        if duration is None:
            out[-1] = 1.0  # settled within max_error / 4: the curve ends on the target
        return out

    return curve, span


def _settle_time(motion: SteppedMotion, tolerance: float) -> float:
    """A time on the 1/240 s grid at which the motion is at rest and one step earlier it was
    not: doubling from one step, then bisection (one ``update`` of each trial time)."""

    def resting(steps: int) -> bool:
        runner = copy.copy(motion)
        if steps:
            runner.update(steps * _SETTLE_STEP)
        return bool(runner.at_rest(tolerance))

    if resting(0):
        raise ValueError("source is already at rest: there is no motion to fit")
    busy, rest = 0, 1
    while not resting(rest):
        busy, rest = rest, 2 * rest
        if rest * _SETTLE_STEP > _SETTLE_LIMIT:
            raise ValueError(
                f"source does not come to rest within {_SETTLE_LIMIT:g} s (undamped?); "
                "pass duration= to fit a fixed span"
            )
    while rest - busy > 1:
        middle = (busy + rest) // 2
        if resting(middle):
            rest = middle
        else:
            busy = middle
    return rest * _SETTLE_STEP
