"""CSS ``linear()``: piecewise-linear easings through points, :func:`linear_points`.

CSS Easing Functions Level 2 (W3C, https://www.w3.org/TR/css-easing-2/, § 2.1 "The linear
easing function") defines ``linear(<number> && <percentage>{0,2}, ...)``: each stop is an
output with none, one or two input positions. Its "create a linear easing function" steps
give the points:

1. at least two stops; ``largest`` starts at −∞;
2. a stop with positions gets ``input = max(position, largest)`` (positions never go back),
   and a second position adds a second point with the same output, also clamped; ``largest``
   follows;
3. a stop without one gets 0 if it is the first, ``max(1, largest)`` if it is the last;
4. every run of points still without an input is spread evenly between the nearest points
   before and after it that have one.

The output at input ``x`` (the spec's "calculate the output"): ``A`` is the last point with
``input ≤ x`` (the first if none), moved back one if it is the last, ``B`` the next; equal
inputs give ``B``'s output (so at a discontinuity the last point wins), otherwise
``A.output + (x − A.input)/(B.input − A.input)·(B.output − A.output)``. Before the first point
and after the last the first and last segments extrapolate: :meth:`PiecewiseLinear.at` takes
any finite ``x``; calling the easing takes ``t`` in [0, 1] like every easing (positions may
lie outside [0, 1], so even there the ends can extrapolate).
"""

from __future__ import annotations

import bisect
import math
import numbers
import re
from collections.abc import Iterable, Sequence
from typing import Any, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import real, short
from tweenlib.easing._core import FloatArray, validated
from tweenlib.easing._syntax import CSS_SPACE, css_number

__all__ = ["PiecewiseLinear", "linear_points", "parse_linear"]

#: One stop: an output, or an output and one or two input positions (fractions: 0.75 = 75%).
Stop = float | tuple[float] | tuple[float, float] | tuple[float, float, float]

_PERCENT = re.compile(r"(.*)%")
_SPACES = re.compile(f"[{re.escape(CSS_SPACE)}]+")


class PiecewiseLinear:
    """A CSS ``linear()`` easing: straight segments through ``points`` (``(input, output)``).

    Make one with :func:`linear_points`, ``easing.get("linear(...)")`` or
    :func:`tweenlib.easing.linear_from`. ``duration`` is the time in seconds the curve spans
    when it was made from a motion (a spring), else None.
    """

    __slots__ = ("_duration", "_interp", "_n", "_points", "_xa", "_xs", "_ya", "_ys")

    def __init__(
        self, points: Iterable[tuple[float, float]], duration: float | None = None
    ) -> None:
        self._points = tuple((float(x), float(y)) for x, y in points)
        self._xs = [x for x, _ in self._points]
        self._ys = [y for _, y in self._points]
        self._xa, self._ya = np.array(self._xs), np.array(self._ys)
        self._n = len(self._points)
        self._duration = duration
        # np.interp is one C loop and the same lerp (rounded in another order, within 1e-15)
        # where no input repeats or nearly so (its slope (yb − ya)/(xb − xa) must not
        # overflow) and the points cover [0, 1], so nothing extrapolates.
        gaps = np.diff(self._xa)
        self._interp = bool(gaps.min() > 1e-9 and self._xs[0] <= 0.0 <= 1.0 <= self._xs[-1])

    @property
    def points(self) -> tuple[tuple[float, float], ...]:
        """The ``(input, output)`` points, inputs non-decreasing."""
        return self._points

    @property
    def duration(self) -> float | None:
        """Seconds the curve spans when made from a motion by ``linear_from``, else None."""
        return self._duration

    @overload
    def __call__(self, t: float, /) -> float: ...
    @overload
    def __call__(self, t: npt.NDArray[Any], /) -> FloatArray: ...
    def __call__(self, t: Any, /) -> Any:
        if type(t) is float and 0.0 <= t <= 1.0:
            return self._fast(t)
        return validated(t, self._fast, self.array_formula)

    @overload
    def at(self, x: float) -> float: ...
    @overload
    def at(self, x: npt.NDArray[Any]) -> FloatArray: ...
    def at(self, x: Any) -> Any:
        """The spec's output at any finite input ``x`` (a float or an array), extrapolating
        the first and last segments outside the points.

        >>> linear_points([0.0, 1.0]).at(1.5)
        1.5
        """
        if isinstance(x, np.ndarray):
            if x.dtype.kind not in "iuf" or not np.isfinite(x).all():
                raise ValueError(f"x must be a finite real array, got {short(x)}")
            return self._spec_batch(x.astype(np.float64, copy=False))
        if isinstance(x, bool) or not isinstance(x, numbers.Real):
            raise TypeError(f"x must be a real number or an ndarray, got {short(x)}")
        return self._fast(real("x", x))

    def _fast(self, x: float) -> float:
        xs, ys = self._xs, self._ys
        i = bisect.bisect_right(xs, x) - 1
        if i < 0:
            i = 0
        elif i > self._n - 2:
            i = self._n - 2
        xa, xb = xs[i], xs[i + 1]
        if xa == xb or x == xb:
            return ys[i + 1]
        ya = ys[i]
        return ya + (x - xa) / (xb - xa) * (ys[i + 1] - ya)

    def array_formula(self, t: FloatArray, /) -> FloatArray:
        """The output at each ``t`` of a float64 array already in [0, 1], without checks
        (the public array path after its check, and, as
        :class:`~tweenlib.easing._core.ArrayFormula`, what ``kernel`` compiles)."""
        if self._interp:
            out: FloatArray = np.interp(t, self._xa, self._ya)
            return out
        return self._spec_batch(t)

    def _spec_batch(self, x: FloatArray) -> FloatArray:
        """The spec's steps on a whole array, for any finite ``x``."""
        xs, ys = self._xa, self._ya
        i = np.clip(np.searchsorted(xs, x, side="right") - 1, 0, self._n - 2)
        xa, xb, ya, yb = xs[i], xs[i + 1], ys[i], ys[i + 1]
        span = xb - xa
        flat = span == 0.0
        with np.errstate(divide="ignore", invalid="ignore"):
            out: FloatArray = ya + (x - xa) / np.where(flat, 1.0, span) * (yb - ya)
        return np.where(flat | (x == xb), yb, out)

    def css(self) -> str:
        """The CSS ``linear()`` string: positions as percentages, left out where CSS would
        give the same input (0 first, 1 last, evenly spread runs).

        >>> linear_points([0.0, (0.25, 0.75), 1.0]).css()
        'linear(0, 0.25 75%, 1)'
        """
        xs, n = self._xs, self._n
        implied = [False] * n
        implied[0] = xs[0] == 0.0
        implied[-1] = xs[-1] == 1.0 and xs[-2] <= 1.0
        for i in range(1, n - 1):
            middle = 0.5 * (xs[i - 1] + xs[i + 1])
            implied[i] = abs(xs[i] - middle) <= 1e-12 * max(1.0, abs(middle))
        parts = []
        for (x, y), quiet in zip(self.points, implied, strict=True):
            parts.append(css_float(y) if quiet else f"{css_float(y)} {css_float(100.0 * x)}%")
        return f"linear({', '.join(parts)})"

    def __repr__(self) -> str:
        return f"linear_points({[(y, x) for x, y in self.points]!r})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, PiecewiseLinear) and other.points == self.points

    def __hash__(self) -> int:
        return hash(("linear", self.points))


def css_float(value: float) -> str:
    """``value`` as a short CSS number: ``1`` for 1.0, 12 significant digits at most.

    >>> css_float(1.0), css_float(12.340000000000002), css_float(-0.0), css_float(1e-7)
    ('1', '12.34', '0', '1e-07')
    """
    text = format(value, ".12g")
    if text in ("-0", "0"):
        return "0"
    return text


def linear_points(stops: Sequence[Stop] | npt.NDArray[np.float64]) -> PiecewiseLinear:
    """The CSS ``linear()`` easing of ``stops`` (at least two).

    Each stop is an output number, or a tuple ``(output, position)`` or ``(output, start,
    end)`` with positions as fractions of the duration (``0.75`` is CSS ``75%``); a 1-d array
    gives outputs only. Missing positions follow the spec's rules (module docstring).

    >>> f = linear_points([0.0, (0.25, 0.75), 1.0])  # CSS linear(0, 0.25 75%, 1)
    >>> f.points
    ((0.0, 0.0), (0.75, 0.25), (1.0, 1.0))
    >>> f(0.375), f(0.875)
    (0.125, 0.625)
    """
    if isinstance(stops, np.ndarray) and stops.ndim == 1:
        stops = stops.tolist()  # outputs only, evenly spread
    if isinstance(stops, (str, bytes)) or not isinstance(stops, Sequence):
        raise TypeError(f"stops must be a sequence of stops, got {short(stops)}")
    parsed: list[tuple[float, list[float]]] = []
    for i, stop in enumerate(stops):
        if isinstance(stop, (tuple, list)):
            if not 1 <= len(stop) <= 3:
                raise ValueError(
                    f"stops[{i}] must be an output and at most two positions, got {stop!r}"
                )
            output = real(f"stops[{i}] output", stop[0])
            where = [real(f"stops[{i}] position", p) for p in stop[1:]]
        else:
            output, where = real(f"stops[{i}]", stop), []
        parsed.append((output, where))
    return _create(parsed, f"stops={short(stops)}")


def _create(stops: list[tuple[float, list[float]]], shown: str) -> PiecewiseLinear:
    """The spec's "create a linear easing function" steps (module docstring)."""
    if len(stops) < 2:
        raise ValueError(f"linear() needs at least two stops, got {len(stops)} in {shown}")
    inputs: list[float | None] = []
    outputs: list[float] = []
    largest = -math.inf
    last = len(stops) - 1
    for i, (output, where) in enumerate(stops):
        if where:
            for position in where:
                largest = max(position, largest)
                inputs.append(largest)
                outputs.append(output)
            continue
        outputs.append(output)
        if i == 0:
            largest = 0.0
            inputs.append(0.0)
        elif i == last:
            inputs.append(max(1.0, largest))
        else:
            inputs.append(None)
    filled = _spread(inputs)
    return PiecewiseLinear(zip(filled, outputs, strict=True))


def _spread(inputs: list[float | None]) -> list[float]:
    """Each run of ``None`` spread evenly between its known neighbours (both exist: the first
    and last points always get an input)."""
    out: list[float] = []
    start = 0  # index of the last known input
    for i, x in enumerate(inputs):
        if x is None:
            continue
        gap = i - start
        if gap > 1:
            x0 = out[start]
            for k in range(1, gap):
                out.append(x0 + (x - x0) * k / gap)
        out.append(x)
        start = i
    return out


def parse_linear(body: str, spec: str) -> PiecewiseLinear:
    """The easing of a CSS ``linear(body)``; ``spec`` is the whole string for messages.

    >>> parse_linear("0, 0.5 25% 75%, 1", "linear(0, 0.5 25% 75%, 1)").points
    ((0.0, 0.0), (0.25, 0.5), (0.75, 0.5), (1.0, 1.0))
    """
    stops: list[tuple[float, list[float]]] = []
    for k, item in enumerate(body.split(",")):
        tokens = [tok for tok in _SPACES.split(item.strip(CSS_SPACE)) if tok]
        what = f"stop {k + 1}"
        number_at = [j for j, tok in enumerate(tokens) if not tok.endswith("%")]
        # <number> && <percentage>{0,2}: one number, before or after one or two percentages.
        if len(number_at) != 1 or len(tokens) > 3 or number_at[0] not in (0, len(tokens) - 1):
            raise ValueError(
                f"{what} of linear() must be a number with at most two percentages before "
                f"or after it, got {item.strip(CSS_SPACE)!r} in spec={spec!r}"
            )
        output = css_number(tokens[number_at[0]], f"{what} output", spec)
        where = []
        for tok in tokens[: number_at[0]] + tokens[number_at[0] + 1 :]:
            found = _PERCENT.fullmatch(tok)
            text = found.group(1) if found else tok
            where.append(css_number(text, f"{what} percentage", spec) / 100.0)
        stops.append((output, where))
    return _create(stops, f"spec={spec!r}")
