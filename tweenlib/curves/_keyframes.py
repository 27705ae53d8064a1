"""Keyframe times: a spline's own time axis, mapped onto ``spline_t`` (internal).

A spline through keys ``P[0..n]`` at strictly increasing times ``τ_0 < τ_1 < … < τ_n`` runs
segment ``i`` over ``[τ_i, τ_{i+1}]``; time ``τ`` maps to

    spline_t = i + (τ − τ_i) / h_i,   h_i = τ_{i+1} − τ_i,   τ_i <= τ <= τ_{i+1},

piecewise linearly, so ``τ = τ_i`` gives ``spline_t = i`` exactly: a key is passed exactly at
its time (the ``grid=`` of the ``splines`` package). A velocity per unit of ``spline_t`` is
``h_i`` times the velocity per unit of time (chain rule), which is how the kinds built on
times (:class:`~tweenlib.curves.natural.NaturalCubic`,
:class:`~tweenlib.curves.monotone.MonotoneCubic`,
:class:`~tweenlib.curves.parametric.ParametricCurve`) lower their slopes to Hermite
velocities. Closed splines give ``n + 1`` times for ``n`` keys (the last is the time back at
the first key) and wrap modulo the period ``τ_n − τ_0``; open ones refuse times beyond
``END_DUST`` of the span outside it.
"""

from __future__ import annotations

import bisect
import math
from typing import TYPE_CHECKING, Any, Protocol, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import END_DUST, finite_array, real
from tweenlib.curves._input import read_only
from tweenlib.curves._poly import IntArray
from tweenlib.typing import FloatArray

__all__ = ["KeyTimes", "Keyframed"]

#: Grid cells per segment for finding the segment of an array of times.
GRID = 4


class KeyTimes:
    """Validated knot times and the time ↔ ``spline_t`` maps (scalar and batch).

    >>> k = KeyTimes("times", [0.0, 1.0, 3.0], 3)
    >>> k.spline_t(2.0), k.time(1.5), k.widths.tolist()
    (1.5, 2.0, [1.0, 2.0])
    """

    __slots__ = (
        "_arr",
        "_first",
        "_h",
        "_hlist",
        "_hops",
        "_list",
        "_n",
        "_next",
        "_scale",
        "closed",
    )

    def __init__(self, name: str, times: Any, count: int, closed: bool = False) -> None:
        if isinstance(times, (str, bytes)) or np.ndim(times) != 1:
            raise ValueError(f"{name} must be a 1-D sequence of {count} numbers, got {times!r}")
        arr = finite_array(name, times).copy()
        if arr.size != count:
            why = " (closed: one more than the keys, the time back at the first)" if closed else ""
            raise ValueError(f"{name} needs {count} values{why}, got {arr.size}")
        steps = np.diff(arr)
        if (steps <= 0.0).any():
            i = int(np.flatnonzero(steps <= 0.0)[0])
            raise ValueError(
                f"{name} must be strictly increasing, got {name}[{i}] = {float(arr[i])!r} "
                f"and {name}[{i + 1}] = {float(arr[i + 1])!r}"
            )
        self._arr, self._h = read_only(arr), read_only(steps)
        self._list: list[float] = arr.tolist()
        self._hlist: list[float] = steps.tolist()
        self._n = count - 1
        self.closed = bool(closed)
        # the grid of locate_in_range: GRID cells a segment; next[i] = times[i + 1], +inf last
        lo, hi = self._list[0], self._list[-1]
        self._scale = GRID * self._n / (hi - lo)
        if not math.isfinite(self._scale):  # a subnormal span: one cell, stepped through
            self._scale = 0.0
        # Each inner time's cell by the very float operations the query runs: they are
        # monotone in x, so a time in a lower cell than x's is <= x and one in a higher cell
        # is > x. A cell's start segment counts the times in the cells below it; those in
        # its own (at most _hops) are stepped over one at a time.
        inner = ((arr[1:-1] - lo) * self._scale).astype(np.intp)
        top = int((hi - lo) * self._scale)  # the cell of hi, the highest
        self._first = np.searchsorted(inner, np.arange(top + 1), side="left").astype(np.intp)
        self._next = np.append(arr[1:-1], np.inf)
        self._hops = int(np.bincount(inner).max()) if inner.size else 0

    @classmethod
    def uniform(cls, count: int, closed: bool = False) -> KeyTimes:
        """Times ``0, 1, …, count − 1``: time and ``spline_t`` coincide."""
        return cls("times", np.arange(float(count)), count, closed)

    @property
    def values(self) -> FloatArray:
        """Read-only knot times ``(n + 1,)``."""
        return self._arr

    @property
    def is_uniform(self) -> bool:
        """Whether the times are exactly ``0, 1, …, n`` (those of :meth:`uniform`)."""
        return repr(self._list) == repr([float(i) for i in range(self._n + 1)])  # -0.0 is not 0

    @property
    def widths(self) -> FloatArray:
        """Read-only segment durations ``h_i`` ``(n,)``."""
        return self._h

    def width(self, i: int) -> float:
        """Duration of segment ``i`` (pure Python)."""
        return self._hlist[i]

    def velocity_scales(self) -> tuple[FloatArray, FloatArray]:
        """``(after, before)`` ``(keys,)``: the widths of the segment leaving and the one
        arriving at each key, the chain-rule factors from a velocity per unit of time to the
        outgoing and incoming velocities per unit of ``spline_t``. An open spline's ends
        have one segment, which stands in for the missing one.

        >>> [a.tolist() for a in KeyTimes("times", [0.0, 1.0, 3.0], 3).velocity_scales()]
        [[1.0, 2.0, 2.0], [1.0, 1.0, 2.0]]
        """
        h = self._h
        if self.closed:
            return h, np.roll(h, 1)
        return np.append(h, h[-1]), np.insert(h, 0, h[0])

    def common_velocities(self, outgoing: FloatArray, incoming: FloatArray) -> FloatArray | None:
        """The velocities per unit of time ``v`` ``(keys, dim)`` whose scaling by
        :meth:`velocity_scales` gives ``outgoing`` and ``incoming`` to the bit, or None if
        no ``v`` does at some key (where the spline's velocity changes, or rounding keeps
        one side from scaling back): what a constructor taking one velocity a key needs to
        rebuild them.

        >>> k = KeyTimes("times", [0.0, 0.5, 2.0], 3)  # widths 0.5 and 1.5
        >>> out, inc = np.array([[1.0], [3.0], [3.0]]), np.array([[1.0], [1.0], [3.0]])
        >>> k.common_velocities(out, inc).tolist(), k.common_velocities(out, out) is None
        ([[2.0], [2.0], [2.0]], True)
        """
        after, before = (w[:, None] for w in self.velocity_scales())
        # From either side; each key needs one that scales back to both (-0.0 is not 0.0).
        from_out, from_in = outgoing / after, incoming / before
        fits_out, fits_in = (
            _same_bits(v * after, outgoing) & _same_bits(v * before, incoming)
            for v in (from_out, from_in)
        )
        if not (fits_out | fits_in).all():
            return None
        common: FloatArray = np.where(fits_out[:, None], from_out, from_in)
        return common

    def _check(self, time: float) -> float:
        lo, hi = self._list[0], self._list[-1]
        if lo <= time <= hi:
            return time
        if not math.isfinite(time):
            raise ValueError(f"time must be finite, got {time!r}")
        span = hi - lo
        if self.closed:
            return lo + (time - lo) % span
        if lo - END_DUST * span <= time < lo:
            return lo
        if hi < time <= hi + END_DUST * span:
            return hi
        raise ValueError(f"time must be in [{lo!r}, {hi!r}], got {time!r}")

    def locate(self, time: Any) -> tuple[int, float]:
        """``(segment, local_u)`` of a time (pure Python); the last segment owns ``τ_n``."""
        x = self._check(real("time", time))
        i = min(max(bisect.bisect_right(self._list, x) - 1, 0), self._n - 1)
        return i, (x - self._list[i]) / self._hlist[i]

    def spline_t(self, time: Any) -> Any:
        """``spline_t`` of a time: float in, float out; array in, array out."""
        if isinstance(time, np.ndarray):
            idx, us = self.locate_batch(time)
            return (idx + us).reshape(np.shape(time))
        i, u = self.locate(time)
        return i + u

    def locate_batch(self, time: Any) -> tuple[Any, FloatArray]:
        """``(segments, local_u)`` arrays of an array of times (flattened)."""
        x = finite_array("time", time).ravel()
        lo, hi = self._list[0], self._list[-1]
        span = hi - lo
        if x.size and not (float(x.min()) >= lo and float(x.max()) <= hi):
            if self.closed:
                x = lo + np.mod(x - lo, span)
            else:
                bad = (x < lo - END_DUST * span) | (x > hi + END_DUST * span)
                if bad.any():
                    raise ValueError(f"time must be in [{lo!r}, {hi!r}], got {float(x[bad][0])!r}")
                x = np.clip(x, lo, hi)
        return self.locate_in_range(x)

    def locate_in_range(self, x: FloatArray) -> tuple[IntArray, FloatArray]:
        """``(segments, local_u)`` of a flat array of times already in ``[τ_0, τ_n]`` (no
        check): :meth:`locate_into` new arrays."""
        idx, u = np.empty(x.shape, dtype=np.intp), np.empty(x.shape)
        self.locate_into(x, idx, u)
        return idx, u

    def locate_into(self, x: FloatArray, idx: IntArray, u: FloatArray) -> None:
        """:meth:`locate_in_range` into ``idx`` and ``u`` (a
        :data:`~tweenlib.curves._poly.Locate`): a uniform grid over the span names the
        segment at each cell's start, then at most ``_hops`` steps forward (measured: 3×
        faster than ``searchsorted`` for 1e5 times, which branches unpredictably on random
        ones)."""
        cell = ((x - self._list[0]) * self._scale).astype(np.intp)
        self._first.take(cell, out=idx, mode="clip")
        nxt = self._next
        for _ in range(self._hops):
            step = x >= nxt.take(idx)
            if not step.any():
                break
            idx += step
        self._arr.take(idx, out=u)
        np.subtract(x, u, out=u)
        u /= self._h.take(idx)

    def time(self, spline_t: Any) -> Any:
        """The time of a ``spline_t`` (inverse map; the range is checked by the spline)."""
        if isinstance(spline_t, np.ndarray):
            sa = np.asarray(spline_t, dtype=np.float64)
            idx = np.clip(sa.astype(np.intp), 0, self._n - 1)
            out: FloatArray = self._arr[idx] + (sa - idx) * self._h[idx]
            return out
        s = float(spline_t)
        i = min(max(int(s), 0), self._n - 1)
        u = s - i
        return self._list[i + 1] if u == 1.0 else self._list[i] + u * self._hlist[i]


def _same_bits(a: FloatArray, b: FloatArray) -> npt.NDArray[np.bool_]:
    """Per row of two ``(n, dim)`` float arrays: whether they hold the very same floats."""
    bits_a = np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)
    bits_b = np.ascontiguousarray(b, dtype=np.float64).view(np.uint64)
    same: npt.NDArray[np.bool_] = (bits_a == bits_b).all(axis=1)
    return same


class _Keyed(Protocol):
    """What the mixin reads of the spline it is mixed into."""

    _keys: KeyTimes

    def evaluate(self, t: Any, /) -> Any: ...
    def velocity(self, t: Any, /) -> Any: ...
    def locate(self, spline_t: Any, /) -> Any: ...


class Keyframed:
    """Mixin: ``times``, ``at_time``, ``velocity_at_time``, ``spline_t_at``, ``time_at``.

    The class mixing it in stores a :class:`KeyTimes` in its ``_keys`` slot.
    """

    __slots__ = ()

    if TYPE_CHECKING:
        _keys: KeyTimes

    @property
    def times(self) -> FloatArray:
        """Read-only knot times ``(n_segments + 1,)``: key ``i`` is passed at ``times[i]``."""
        return self._keys.values

    def spline_t_at(self, time: Any) -> Any:
        """The ``spline_t`` at ``time`` (piecewise linear between the knot times)."""
        return self._keys.spline_t(time)

    def time_at(self: _Keyed, spline_t: Any) -> Any:
        """The time at ``spline_t`` (the inverse of :meth:`spline_t_at`)."""
        idx, u = self.locate(spline_t)  # the spline's own range check and wrap
        return self._keys.time(idx + u)

    @overload
    def at_time(self, time: float) -> tuple[float, ...]: ...
    @overload
    def at_time(self, time: npt.NDArray[Any]) -> FloatArray: ...
    def at_time(self: _Keyed, time: Any) -> Any:
        """The point at ``time``: ``evaluate(spline_t_at(time))``; a key at its own time."""
        return self.evaluate(self._keys.spline_t(time))

    @overload
    def velocity_at_time(self, time: float) -> tuple[float, ...]: ...
    @overload
    def velocity_at_time(self, time: npt.NDArray[Any]) -> FloatArray: ...
    def velocity_at_time(self: _Keyed, time: Any) -> Any:
        """dP/d(time) at ``time``: ``velocity(spline_t) / h_i`` (chain rule)."""
        if isinstance(time, np.ndarray):
            idx, us = self._keys.locate_batch(time)
            v: FloatArray = self.velocity(idx + us) / self._keys.widths[idx][:, None]
            return v.reshape(*np.shape(time), v.shape[-1])
        i, u = self._keys.locate(time)
        h = self._keys.width(i)
        return tuple(x / h for x in self.velocity(i + u))
