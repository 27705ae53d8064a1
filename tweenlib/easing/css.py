"""CSS timing functions: ``cubic_bezier``, ``steps`` and the presets ``ease``, ``ease_in`` ...

Semantics of CSS Easing Functions Level 1 (W3C, https://www.w3.org/TR/css-easing-1/):

* ``cubic_bezier(x1, y1, x2, y2)`` is the Bézier curve from (0, 0) to (1, 1) with control
  points (x1, y1), (x2, y2); ``x1``, ``x2`` must lie in [0, 1] so ``x(u)`` is monotone. For a
  ``t`` it solves ``x(u) = t`` and returns ``y(u)``. Solver: Newton's method started from a
  linear interpolation of ``x`` tabulated at u = 0, 0.1, ..., 1 (the start browsers use),
  at most 8 steps, stopping at ``|x(u) − t| ≤ 1e-14`` or after a step below 1e-8; it falls
  back to 54 bisection steps on [0, 1] when the slope ``x'(u)`` drops below 1e-3 or a step
  leaves [0, 1]. The output error is below 1e-9 for control values up to ±100 (the issue
  asks 1e-7).
* ``steps(n, position)``: ``step = ⌊t·n⌋``, plus one for jump-start/jump-both, capped at
  ``jumps`` = n (start, end), n + 1 (both) or n − 1 (none); the value is ``step / jumps``.
  So ``f(0)`` is ``1/n`` for jump-start and ``1/(n + 1)`` for jump-both; ``f(1) = 1`` always.

The batch paths run the very same iterations on whole arrays (converged elements are frozen),
so they agree with the scalar paths to the last bit.
"""

from __future__ import annotations

import bisect
import operator
from typing import Any, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import real, suggest
from tweenlib.easing._core import BUILTINS, FloatArray, other, pin_ends, validated

__all__ = [
    "CubicBezier",
    "Steps",
    "cubic_bezier",
    "ease",
    "ease_in",
    "ease_in_out",
    "ease_out",
    "steps",
]

_NEWTON_STEPS, _BISECT_STEPS = 8, 54
_TOL, _MIN_SLOPE = 1e-14, 1e-3
#: A Newton step this small ends the solve: the error after it is about
#: (x''/2x')·step² ≤ 18000·1e-16 (|x''| ≤ 36 and x' ≥ 1e-3 for x1, x2 in [0, 1]).
_DONE_STEP = 1e-8
#: x(u) is tabulated at u = 0, 0.1, ..., 1; interpolating the table gives Newton a start
#: within about 1e-3 of the root, so it needs two or three steps instead of five or six.
_SAMPLES = 10


class CubicBezier:
    """A CSS ``cubic-bezier(x1, y1, x2, y2)`` easing; make one with :func:`cubic_bezier`."""

    __slots__ = ("_ax", "_ay", "_bx", "_by", "_cx", "_cy", "_table", "_xs", "points")

    def __init__(self, x1: float, y1: float, x2: float, y2: float) -> None:
        self.points = (x1, y1, x2, y2)
        # Power-basis coefficients: x(u) = ((ax·u + bx)·u + cx)·u, the same for y.
        self._cx = 3.0 * x1
        self._bx = 3.0 * (x2 - x1) - self._cx
        self._ax = 1.0 - self._cx - self._bx
        self._cy = 3.0 * y1
        self._by = 3.0 * (y2 - y1) - self._cy
        self._ay = 1.0 - self._cy - self._by
        ax, bx, cx = self._ax, self._bx, self._cx
        self._xs = [((ax * u + bx) * u + cx) * u for u in (k / _SAMPLES for k in range(11))]
        self._table = np.array(self._xs)

    @overload
    def __call__(self, t: float, /) -> float: ...
    @overload
    def __call__(self, t: npt.NDArray[Any], /) -> FloatArray: ...
    def __call__(self, t: Any, /) -> Any:
        if type(t) is float and 0.0 < t < 1.0:
            u = self._solve(t)
            return ((self._ay * u + self._by) * u + self._cy) * u
        return other(t, self, self.array_formula)

    def _solve(self, t: float) -> float:
        """The ``u`` in [0, 1] with ``x(u) = t``: Newton, then bisection if Newton stalls."""
        ax, bx, cx, xs = self._ax, self._bx, self._cx, self._xs
        k = bisect.bisect_right(xs, t) - 1  # xs[k] <= t < xs[k + 1]
        if k >= _SAMPLES:  # x(1) may round to just below 1
            k = _SAMPLES - 1
        lo = xs[k]
        span = xs[k + 1] - lo
        u = (k + (t - lo) / span) / _SAMPLES if span > 0.0 else k / _SAMPLES
        for _ in range(_NEWTON_STEPS):
            e = ((ax * u + bx) * u + cx) * u - t
            if -_TOL <= e <= _TOL:
                return u
            slope = (3.0 * ax * u + 2.0 * bx) * u + cx
            if slope < _MIN_SLOPE:
                break
            step = e / slope
            nxt = u - step
            if not 0.0 <= nxt <= 1.0:
                break
            u = nxt
            if -_DONE_STEP < step < _DONE_STEP:
                return u  # Newton squares the error: what is left is below 1e-12
        lo, hi = 0.0, 1.0
        for _ in range(_BISECT_STEPS):
            mid = 0.5 * (lo + hi)
            if ((ax * mid + bx) * mid + cx) * mid < t:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)

    def array_formula(self, t: FloatArray, /) -> FloatArray:
        """The curve's ``y`` at each ``x = t`` of a float64 array already in [0, 1], without
        checks (:class:`~tweenlib.easing._core.ArrayFormula`: what ``kernel`` compiles)."""
        u = self._solve_batch(t)
        return pin_ends(t, ((self._ay * u + self._by) * u + self._cy) * u)

    def _solve_batch(self, t: FloatArray) -> FloatArray:
        """:meth:`_solve` on a whole array: the same steps, each element frozen when done."""
        ax, bx, cx, xs = self._ax, self._bx, self._cx, self._table
        k = np.minimum(np.searchsorted(xs, t, side="right") - 1, _SAMPLES - 1)
        lo = xs[k]
        span = xs[k + 1] - lo
        with np.errstate(divide="ignore", invalid="ignore"):
            frac = (t - lo) / span
        u: FloatArray = (k + np.where(span > 0.0, frac, 0.0)) / _SAMPLES
        going = np.ones(t.shape, dtype=bool)  # still in Newton
        fallback = np.zeros(t.shape, dtype=bool)  # Newton gave up: bisect
        for _ in range(_NEWTON_STEPS):
            e = ((ax * u + bx) * u + cx) * u - t
            going &= np.abs(e) > _TOL
            slope = (3.0 * ax * u + 2.0 * bx) * u + cx
            flat = going & (slope < _MIN_SLOPE)
            with np.errstate(divide="ignore", invalid="ignore"):
                step = e / slope
            nxt = u - step
            left = going & ~flat & ~((nxt >= 0.0) & (nxt <= 1.0))
            fallback |= flat | left
            going &= ~(flat | left)
            u = np.where(going, nxt, u)
            going &= np.abs(step) >= _DONE_STEP
            if not going.any():
                break
        fallback |= going
        if fallback.any():
            tb = t[fallback]
            lo, hi = np.zeros_like(tb), np.ones_like(tb)
            for _ in range(_BISECT_STEPS):
                mid = 0.5 * (lo + hi)
                below = ((ax * mid + bx) * mid + cx) * mid < tb
                lo = np.where(below, mid, lo)
                hi = np.where(below, hi, mid)
            u[fallback] = 0.5 * (lo + hi)
        return u

    def __repr__(self) -> str:
        return "cubic_bezier({!r}, {!r}, {!r}, {!r})".format(*self.points)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, CubicBezier) and other.points == self.points

    def __hash__(self) -> int:
        return hash(("cubic_bezier", self.points))


def cubic_bezier(x1: float, y1: float, x2: float, y2: float) -> CubicBezier:
    """The CSS easing ``cubic-bezier(x1, y1, x2, y2)``: ``y(u)`` where ``x(u) = t``.

    ``x(u) = 3(1 − u)²u·x1 + 3(1 − u)u²·x2 + u³`` and likewise ``y``. ``x1``, ``x2`` must be in
    [0, 1]; ``y1``, ``y2`` may be any finite value (outside [0, 1] the curve overshoots).

    >>> f = cubic_bezier(0.42, 0.0, 0.58, 1.0)
    >>> f(0.5), f(0.0), f(1.0)
    (0.5, 0.0, 1.0)
    """
    xs = real("x1", x1), real("x2", x2)
    for name, value, raw in (("x1", xs[0], x1), ("x2", xs[1], x2)):
        if not 0.0 <= value <= 1.0:
            raise ValueError(f"{name} must be in [0, 1] (CSS cubic-bezier), got {raw!r}")
    return CubicBezier(xs[0], real("y1", y1), xs[1], real("y2", y2))


#: CSS step positions, with the CSS aliases start = jump-start and end = jump-end.
POSITIONS = {
    "jump-start": "jump-start",
    "jump-end": "jump-end",
    "jump-none": "jump-none",
    "jump-both": "jump-both",
    "start": "jump-start",
    "end": "jump-end",
}


class Steps:
    """A CSS ``steps(n, position)`` easing; make one with :func:`steps`."""

    __slots__ = ("_jumps", "_lift", "n", "position")

    def __init__(self, n: int, position: str) -> None:
        self.n, self.position = n, position
        self._lift = 1 if position in ("jump-start", "jump-both") else 0
        self._jumps = n + {"jump-both": 1, "jump-none": -1}.get(position, 0)

    @overload
    def __call__(self, t: float, /) -> float: ...
    @overload
    def __call__(self, t: npt.NDArray[Any], /) -> FloatArray: ...
    def __call__(self, t: Any, /) -> Any:
        if type(t) is float and 0.0 <= t <= 1.0:
            return self._fast(t)
        return validated(t, self._fast, self.array_formula)

    def _fast(self, t: float) -> float:
        step = int(t * self.n) + self._lift  # int() is floor for t >= 0
        return (step if step < self._jumps else self._jumps) / self._jumps

    def array_formula(self, t: FloatArray, /) -> FloatArray:
        """The step at each ``t`` of a float64 array already in [0, 1], without checks
        (:class:`~tweenlib.easing._core.ArrayFormula`: what ``kernel`` compiles)."""
        step = np.floor(t * self.n) + self._lift
        out: FloatArray = np.minimum(step, self._jumps) / self._jumps
        return out

    def __repr__(self) -> str:
        return f"steps({self.n}, {self.position!r})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Steps) and (other.n, other.position) == (self.n, self.position)

    def __hash__(self) -> int:
        return hash(("steps", self.n, self.position))


def steps(n: int, position: str = "jump-end") -> Steps:
    """The CSS easing ``steps(n, position)``: ``n`` equal jumps (formula in the module doc).

    ``position`` is ``"jump-start"``, ``"jump-end"`` (default), ``"jump-none"`` (needs n ≥ 2),
    ``"jump-both"``, or the CSS aliases ``"start"``/``"end"``.

    >>> s = steps(4)
    >>> s(0.0), s(0.3), s(1.0)
    (0.0, 0.25, 1.0)
    >>> steps(4, "jump-start")(0.0)
    0.25
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise TypeError(f"n must be an integer >= 1, got {n!r} ({type(n).__name__})")
    count = operator.index(n)
    if not isinstance(position, str):
        raise TypeError(f"position must be a CSS step position string, got {position!r}")
    key = position.strip().lower()
    if key not in POSITIONS:
        near = suggest(key, POSITIONS, cutoff=0.4)
        hint = f"; did you mean {', '.join(map(repr, near))}?" if near else ""
        raise ValueError(f"position must be one of {', '.join(POSITIONS)}, got {position!r}{hint}")
    pos = POSITIONS[key]
    least = 2 if pos == "jump-none" else 1
    if count < least:
        raise ValueError(f"n must be >= {least} for position {pos!r}, got {n!r}")
    return Steps(count, pos)


#: The CSS keyword curves (CSS Easing Functions Level 1, § 2.2).
ease = cubic_bezier(0.25, 0.1, 0.25, 1.0)
ease_in = cubic_bezier(0.42, 0.0, 1.0, 1.0)
ease_out = cubic_bezier(0.0, 0.0, 0.58, 1.0)
ease_in_out = cubic_bezier(0.42, 0.0, 0.58, 1.0)
BUILTINS.update(ease=ease, ease_in=ease_in, ease_out=ease_out, ease_in_out=ease_in_out)
