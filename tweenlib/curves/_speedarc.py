"""Arc length of any segmented curve given only its speed (internal; rational curves).

The power-basis curves have :mod:`tweenlib.curves.arclength`, which fits polynomials to
``S(u)``; a curve whose speed ``|P'(u)|`` comes from a formula (a rational curve's
``|(N' − P w')/w|``) gets this simpler table instead. Length ``L = Σ_i ∫_0^1 |P_i'(u)| du``
by 10-point Gauss–Legendre on sub-intervals chosen adaptively: each segment starts as
``MIN_SPLIT`` equal pieces and a piece is halved until the whole-piece rule and the sum of
its two halves agree to ``REL_TOL · L`` (at most ``MAX_DEPTH`` halvings and ``MAX_PIECES``
pieces a segment, so rounding noise cannot make it run away). Then

- ``distance(i, u)`` = the running total before the piece holding ``u`` plus the 10-point
  rule on ``[a, u]`` (a sub-piece of an accepted piece, so as accurate);
- ``invert(s)``: the piece holding ``s`` by binary search in the running totals, then
  Newton on ``F(x) = distance(x) − s`` with ``F' = |P'(x)|``, each step kept inside the
  piece's bracket (a step that leaves it, or a zero speed, bisects instead), until
  ``|F| <= NEWTON_TOL · L``.

Scalar queries run in pure Python; batch queries run the same rule on whole arrays.
"""

from __future__ import annotations

import bisect
from collections.abc import Callable
from typing import Any

import numpy as np

from tweenlib.typing import FloatArray

__all__ = ["SpeedArc"]

_X, _W = np.polynomial.legendre.leggauss(10)
NODES, WEIGHTS = (_X + 1.0) / 2.0, _W / 2.0
_NODES_L, _WEIGHTS_L = NODES.tolist(), WEIGHTS.tolist()
REL_TOL = 1e-14
NEWTON_TOL = 1e-13
MIN_SPLIT = 8
MAX_DEPTH = 40
#: Most pieces per segment the subdivision may make.
MAX_PIECES = 4096
MAX_ITER = 60

#: ``speed_batch(segments, u) -> speeds`` and ``speed_scalar(segment, u) -> speed``.
SpeedBatch = Callable[[Any, FloatArray], FloatArray]
SpeedScalar = Callable[[int, float], float]


class SpeedArc:
    """Adaptive Gauss–Legendre table of ``∫|P'|`` over ``n_seg`` unit segments.

    >>> line = SpeedArc(lambda i, u: np.full(u.shape, 5.0), lambda i, u: 5.0, 2)
    >>> line.length, line.distance(1, 0.5), line.invert(7.5)
    (10.0, 7.5, (1, 0.5))
    """

    __slots__ = (
        "_a",
        "_a_list",
        "_cum",
        "_cum_list",
        "_first",
        "_h",
        "_rows",
        "_seg",
        "_speed",
        "length",
    )

    def __init__(self, speed_batch: SpeedBatch, speed_scalar: SpeedScalar, n_seg: int) -> None:
        self._speed = speed_scalar
        self._build(speed_batch, n_seg)

    @staticmethod
    def _rule(speed: SpeedBatch, seg: Any, a: FloatArray, b: FloatArray) -> FloatArray:
        h = b - a
        u = (a[:, None] + h[:, None] * NODES[None, :]).ravel()
        s = speed(np.repeat(seg, NODES.size), u).reshape(-1, NODES.size)
        out: FloatArray = (s @ WEIGHTS) * h
        return out

    def _build(self, speed: SpeedBatch, n: int) -> None:
        seg = np.repeat(np.arange(n), MIN_SPLIT)
        a = np.tile(np.arange(MIN_SPLIT) / MIN_SPLIT, n)
        b = np.tile(np.arange(1, MIN_SPLIT + 1) / MIN_SPLIT, n)
        whole = self._rule(speed, seg, a, b)
        tol = REL_TOL * float(whole.sum())
        parts: list[tuple[Any, ...]] = []
        budget = MAX_PIECES * n
        for depth in range(MAX_DEPTH):
            if seg.size == 0:
                break
            m = 0.5 * (a + b)
            left, right = self._rule(speed, seg, a, m), self._rule(speed, seg, m, b)
            # rounding noise can keep a few pieces from ever agreeing: the depth and the
            # number of pieces are capped (then they are kept as they are)
            last = depth == MAX_DEPTH - 1 or 2 * seg.size > budget
            ok = (np.abs(whole - (left + right)) <= tol) | last
            budget -= 2 * int(ok.sum())
            parts += [(seg[ok], a[ok], left[ok]), (seg[ok], m[ok], right[ok])]
            keep = ~ok
            seg = np.concatenate([seg[keep], seg[keep]])
            a, b = np.concatenate([a[keep], m[keep]]), np.concatenate([m[keep], b[keep]])
            whole = np.concatenate([left[keep], right[keep]])
        seg, a, lens = (np.concatenate([p[k] for p in parts]) for k in range(3))
        order = np.lexsort((a, seg))
        seg, a, lens = seg[order], a[order], lens[order]
        b = np.append(a[1:], 1.0)
        b[np.append(seg[1:] != seg[:-1], True)] = 1.0  # each segment's last piece ends at 1
        cum = np.concatenate([[0.0], np.cumsum(lens)])
        self.length = float(cum[-1])
        self._seg, self._a, self._h, self._cum = seg, a, b - a, cum
        self._first: list[int] = np.searchsorted(seg, np.arange(n + 1)).tolist()
        self._cum_list: list[float] = cum.tolist()
        self._a_list: list[float] = a.tolist()
        self._rows: list[tuple[int, float, float]] = list(
            zip(seg.tolist(), a.tolist(), (b - a).tolist(), strict=True)
        )

    # -- scalar ------------------------------------------------------------------------
    def _partial(self, i: int, a: float, u: float) -> float:
        h = u - a
        if h == 0.0:
            return 0.0
        speed = self._speed
        return h * sum(w * speed(i, a + h * x) for x, w in zip(_NODES_L, _WEIGHTS_L, strict=True))

    def distance(self, i: int, u: float) -> float:
        """Arc length from the start to segment ``i`` at local ``u`` (pure Python)."""
        if u == 1.0 and i == len(self._first) - 2:
            return self.length
        lo = self._first[i]
        j = max(bisect.bisect_right(self._a_list, u, lo, self._first[i + 1]) - 1, lo)
        return self._cum_list[j] + self._partial(i, self._rows[j][1], u)

    def invert(self, s: float) -> tuple[int, float]:
        """``(segment, u)`` at arc length ``s`` in ``[0, length]`` (pure Python)."""
        if s <= 0.0:  # first: a curve of zero length stays at its start
            return 0, 0.0
        if s >= self.length:
            return len(self._first) - 2, 1.0
        cum = self._cum_list
        j = min(bisect.bisect_right(cum, s) - 1, len(self._rows) - 1)
        i, a, h = self._rows[j]
        r = s - cum[j]
        span = cum[j + 1] - cum[j]
        lo, hi = a, a + h
        x = a + h * (r / span if span > 0.0 else 0.0)
        tol = NEWTON_TOL * self.length
        for _ in range(MAX_ITER):
            f = self._partial(i, a, x) - r
            if abs(f) <= tol:
                break
            if f > 0.0:
                hi = x
            else:
                lo = x
            d = self._speed(i, x)
            nxt = x - f / d if d > 0.0 else lo - 1.0
            x = nxt if lo < nxt < hi else 0.5 * (lo + hi)
            if hi - lo <= 1e-16:
                break
        return i, x

    # -- batch -------------------------------------------------------------------------
    def _partial_batch(
        self, speed: SpeedBatch, i: Any, a: FloatArray, u: FloatArray
    ) -> FloatArray:
        return self._rule(speed, i, a, u)

    def distance_batch(self, speed: SpeedBatch, idx: Any, u: FloatArray) -> FloatArray:
        """:meth:`distance` for arrays of segments and local parameters."""
        key = self._seg + self._a
        first = np.asarray(self._first)
        j = np.clip(
            np.searchsorted(key, idx + u, side="right") - 1, first[idx], first[idx + 1] - 1
        )
        out: FloatArray = self._cum[j] + self._partial_batch(speed, idx, self._a[j], u)
        out[(u == 1.0) & (idx == len(self._first) - 2)] = self.length
        return out

    def invert_batch(self, speed: SpeedBatch, s: FloatArray) -> tuple[Any, FloatArray]:
        """:meth:`invert` for an array of distances in ``[0, length]``."""
        j = np.clip(np.searchsorted(self._cum, s, side="right") - 1, 0, self._seg.size - 1)
        i, a, h = self._seg[j], self._a[j], self._h[j]
        r = s - self._cum[j]
        span = self._cum[j + 1] - self._cum[j]
        lo, hi = a.copy(), a + h
        x = a + h * np.divide(r, span, out=np.zeros_like(r), where=span > 0.0)
        tol = NEWTON_TOL * self.length
        todo = np.ones(s.shape, dtype=bool)
        for _ in range(MAX_ITER):
            rows = np.flatnonzero(todo)
            if rows.size == 0:
                break
            f = self._partial_batch(speed, i[rows], a[rows], x[rows]) - r[rows]
            done = np.abs(f) <= tol
            hi[rows] = np.where(f > 0.0, x[rows], hi[rows])
            lo[rows] = np.where(f > 0.0, lo[rows], x[rows])
            d = speed(i[rows], x[rows])
            with np.errstate(divide="ignore", invalid="ignore"):
                nxt = x[rows] - f / d
            inside = (d > 0.0) & (lo[rows] < nxt) & (nxt < hi[rows])
            step = np.where(inside, nxt, 0.5 * (lo[rows] + hi[rows]))
            x[rows] = np.where(done, x[rows], step)
            todo[rows] = ~done & (hi[rows] - lo[rows] > 1e-16)
        end = (s >= self.length) & (s > 0.0)
        start = s <= 0.0
        i = i.copy()
        i[end], x[end] = len(self._first) - 2, 1.0
        i[start], x[start] = 0, 0.0
        return i, x
