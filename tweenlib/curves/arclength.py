"""Arc length of a piecewise polynomial and its inverse: the table behind every curve's
distance queries (a curve builds it on the first one; :meth:`Curve.arc_table()
<tweenlib.curves.Curve.arc_table>` hands it out).

Length ``L = Σ_i ∫_0^1 |P_i'(u)| du``. Each segment's integral is computed by 10-point
Gauss–Legendre quadrature on sub-intervals chosen adaptively: an interval [a, b] is split in
half until the whole-interval rule and the sum of the two half rules agree to ``1e-14 · L``,
so the intervals pile up where the speed varies fast (near cusps, where |P'| has a kink) and
stay few where it is smooth. The accepted intervals, their lengths and running totals form a
table built once per curve (the curves are immutable, so the table is cached by them).

On each interval the arc length from its start is then a degree-7 polynomial ``S_j(x)`` of
the interval fraction x (:mod:`tweenlib.curves._arcfit`), checked against the quadrature to
``1e-14 · L``; intervals that miss are halved until none does. Distances and their inverse
run on these polynomials only, so a query costs a few Horner lines instead of quadratures:

- ``distance_at``: the interval of ``u`` by binary search, then ``cum_j + S_j(x)``.
- ``t_at_distance``: the interval of ``s`` by binary search in the running totals (the
  batch path looks in a uniform grid over [0, L] first, see :meth:`ArcTable.interval_of`), a first
  guess ``x₀`` from a monotone cubic through the interval's ends with slopes
  ``dx/dy = span / S_j'`` (Fritsch & Carlson, *SIAM J. Numer. Anal.* 17, 1980: end slopes in
  [0, 3] keep it monotone), then Newton on ``S_j(x) = s − cum_j`` (derivative
  ``S_j' ≈ h·|P'|``) guarded by a bisection bracket: a step that leaves the bracket, or a
  derivative <= 0 (a cusp), becomes a bisection. It stops when ``|S_j(x) − r| <= 1e-14 · L``
  or after a step δ whose predicted residual ``max|S_j''|·δ²/2`` is below that; the guess is
  close enough that one step usually ends it.

The length alone (``curve.length`` before any distance query) does not need the table: it
comes from :func:`tweenlib.curves._length.curve_length`. A table built afterwards is scaled
to that same length (by a factor within its tolerance of 1), so ``length`` never changes.

Scalar queries are pure Python on per-interval tuples (no numpy on the way); batch queries
run the same floating-point operations in the same order on whole arrays, so both give the
same bits. The ends are exact: ``s = 0`` gives ``(0, 0.0)`` and ``s = L`` gives
``(n − 1, 1.0)``, even past zero-length segments.
"""

from __future__ import annotations

import bisect
import math
from typing import Any

import numpy as np
import numpy.typing as npt

from tweenlib.curves import _arcfit
from tweenlib.curves._input import read_only
from tweenlib.curves._poly import PiecewisePoly
from tweenlib.typing import FloatArray

__all__ = ["ArcTable"]

IntArray = npt.NDArray[np.intp]


def _gauss(nodes: tuple[float, ...], weights: tuple[float, ...]) -> tuple[FloatArray, FloatArray]:
    """A Gauss–Legendre rule on [0, 1]: ``∫_0^1 f ≈ Σ w_k f(u_k)``, exact for degree < 2n.

    The nodes and weights below are the exact ones rounded once to the nearest double
    (the roots of the Legendre polynomial P_n by Newton's method on its three-term
    recurrence in 60-digit decimals, ``u = (x + 1)/2``, ``w = 1 / ((1 − x²) P_n'(x)²)``;
    Abramowitz & Stegun 25.4.29). ``numpy.polynomial.legendre.leggauss`` gives them only to
    several ulps, and different ulps in different numpy releases, which would make every
    arc length depend on the installed numpy.
    """
    return np.array(nodes), np.array(weights)


#: The 10-point rule of the table, and the 5-point rule of the fits' short pieces.
_G10 = _gauss(
    (0.01304673574141414, 0.06746831665550775, 0.1602952158504878, 0.2833023029353764,
     0.4255628305091844, 0.5744371694908156, 0.7166976970646236, 0.8397047841495122,
     0.9325316833444922, 0.9869532642585859),
    (0.03333567215434407, 0.0747256745752903, 0.10954318125799102, 0.13463335965499817,
     0.14776211235737644, 0.14776211235737644, 0.13463335965499817, 0.10954318125799102,
     0.0747256745752903, 0.03333567215434407),
)  # fmt: skip
_G5 = _gauss(
    (0.046910077030668004, 0.23076534494715845, 0.5, 0.7692346550528415, 0.953089922969332),
    (0.11846344252809454, 0.23931433524968324, 0.28444444444444444, 0.23931433524968324,
     0.11846344252809454),
)  # fmt: skip
NODES, WEIGHTS = _G10
PIECE_NODES, PIECE_WEIGHTS = _G5

#: Interval tolerance relative to the length (quadrature and polynomial fits), the
#: subdivision depth cap (2**-50 wide), and the equal pieces every segment starts from.
REL_TOL = 1e-14
MAX_DEPTH = 50
MIN_SPLIT = 16
#: Narrowest interval the polynomial fits halve (the quadrature alone may go narrower).
MIN_WIDTH = 2.0**-40
#: Newton stops when the residual is below this times the length, or after a step whose
#: predicted residual is (see the module docstring); MAX_ITER bounds the bisections.
NEWTON_TOL = 1e-14
MAX_ITER = 60
#: Grid cells an interval for finding the interval of a distance in the batch path.
GRID = 2
#: Largest end slope of the initial-guess cubic (Fritsch–Carlson: <= 3 keeps it monotone).
MAX_SLOPE = 3.0

_D = _arcfit.DEGREE
_POW = np.arange(1, _D + 1, dtype=np.float64)
#: Fractions of an interval cut into the pieces of _partial: 0, CHECKS[0], NODES[1], ….
_PIECES = np.concatenate([[0.0], np.column_stack([_arcfit.CHECKS, _arcfit.NODES[1:]]).ravel()])


def _power_of_two_scale(big: float) -> float:
    """A power of two bringing a largest magnitude ``big`` near 1 when it is extreme (beyond
    1e±100, where squares over- or underflow), else 1: scaling by it is exact."""
    if big > 0.0 and not 1e-100 < big < 1e100:
        return 2.0 ** max(-1000, min(1000, -round(math.log2(big))))
    return 1.0


class ArcTable:
    """Adaptive quadrature table of one piecewise polynomial (see the module docstring).

    >>> import numpy as np
    >>> line = PiecewisePoly(np.array([[[0.0, 0.0], [3.0, 4.0]]]), np.array([[3.0, 4.0]]))
    >>> table = ArcTable(line)
    >>> table.length, table.invert_scalar(2.5)
    (5.0, (0, 0.5))

    A curve builds its table on the first distance query (or
    :meth:`Curve.arc_table() <tweenlib.curves.Curve.arc_table>`) and keeps it; read-only
    accessors show what it holds: :attr:`cumulative` (the running lengths at the interval
    ends), :attr:`length_polynomials` (the arc length within each interval) and
    :meth:`interval_of` (the interval of a distance).
    """

    __slots__ = (
        "_a",
        "_a_list",
        "_block",
        "_cum",
        "_cum_list",
        "_cum_next",
        "_end",
        "_first",
        "_g_first",
        "_g_list",
        "_g_scale",
        "_h",
        "_isp",
        "_key",
        "_last",
        "_next_list",
        "_poly",
        "_rows",
        "_seg",
        "_thr",
        "_tol",
        "length",
    )

    def __init__(self, poly: PiecewisePoly, length: float | None = None) -> None:
        # Speeds are √Σx'², which over- or underflows beyond |x'| ~ 1e±154: measure a curve
        # of extreme size on a copy scaled by a power of two (exact), then scale back.
        scale = _power_of_two_scale(float(np.abs(poly.coefs[1]).max(initial=0.0)))
        self._poly = (
            poly if scale == 1.0 else PiecewisePoly(poly.coefs[0] * scale, poly.ends * scale)
        )
        seg, a, b, lens = self._subdivide(poly.n_seg)
        seg, a, b, lens, coef = self._fit(seg, a, b, lens, REL_TOL * float(lens.sum()))
        # One length per curve: ``length`` (from :func:`curve_length`, when the curve already
        # gave it) and the table's own sum agree to the quadratures' tolerances; scaling
        # the table by their ratio keeps ``curve.length`` what it was.
        total = float(lens.sum()) / scale
        given = length is not None and total > 0.0
        factor = length / total if given and length is not None else 1.0
        self._store(
            seg,
            a,
            b,
            lens * (factor / scale),
            coef * (factor / scale),
            poly.n_seg,
            length if given else None,
        )

    # -- reading the table -----------------------------------------------------------------
    @property
    def cumulative(self) -> FloatArray:
        """Read-only running arc lengths at the interval ends, ``(n_intervals + 1,)``: 0
        first, :attr:`length` last; interval ``j`` holds the distances from
        ``cumulative[j]`` to ``cumulative[j + 1]``.

        >>> line = PiecewisePoly(np.array([[[0.0, 0.0], [3.0, 4.0]]]), np.array([[3.0, 4.0]]))
        >>> cum = ArcTable(line).cumulative
        >>> float(cum[0]), float(cum[-1]), bool((np.diff(cum) > 0).all())
        (0.0, 5.0, True)
        """
        return self._cum

    @property
    def length_polynomials(self) -> FloatArray:
        """Read-only power coefficients ``(n_intervals, degree + 1)``, lowest power first, of
        each interval's arc length from its start: ``S_j(x) = Σ_k c[j, k]·x**k`` at the
        fraction ``x`` in [0, 1] of the interval, ``c[j, 0] = 0``, and ``S_j(1)`` the
        interval's length ``cumulative[j + 1] − cumulative[j]`` to ``1e-14 · length`` (the
        degree is ``tweenlib.curves._arcfit.DEGREE``, 7).

        >>> line = PiecewisePoly(np.array([[[0.0, 0.0], [3.0, 4.0]]]), np.array([[3.0, 4.0]]))
        >>> table = ArcTable(line)
        >>> ends = table.length_polynomials.sum(axis=1)  # S_j(1)
        >>> bool(np.allclose(ends, np.diff(table.cumulative), rtol=0, atol=1e-14 * 5.0))
        True
        """
        c = self._block[3 : 3 + _D].T
        return read_only(np.column_stack([np.zeros(c.shape[0]), c]))

    # -- building --------------------------------------------------------------------------
    def _subdivide(self, n: int) -> tuple[Any, FloatArray, FloatArray, FloatArray]:
        """Adaptive Gauss–Legendre intervals ``(seg, a, b, length)``, in no particular order."""
        # Start from MIN_SPLIT equal pieces per segment: short intervals also make the
        # polynomial fits and the inversion's first guess close.
        seg = np.repeat(np.arange(n), MIN_SPLIT)
        a = np.tile(np.arange(MIN_SPLIT) / MIN_SPLIT, n)
        b = np.tile(np.arange(1, MIN_SPLIT + 1) / MIN_SPLIT, n)
        whole = self._gl_batch(seg, a, b)
        tol = REL_TOL * float(whole.sum())
        out: list[tuple[Any, ...]] = []
        for depth in range(MAX_DEPTH):
            if seg.size == 0:
                break
            m = 0.5 * (a + b)
            left, right = self._gl_batch(seg, a, m), self._gl_batch(seg, m, b)
            ok = np.abs(whole - (left + right)) <= tol
            if depth == MAX_DEPTH - 1:
                ok[:] = True
            out.append((seg[ok], a[ok], m[ok], left[ok]))
            out.append((seg[ok], m[ok], b[ok], right[ok]))
            keep = ~ok
            seg = np.concatenate([seg[keep], seg[keep]])
            a, b = np.concatenate([a[keep], m[keep]]), np.concatenate([m[keep], b[keep]])
            whole = np.concatenate([left[keep], right[keep]])
        cat = [np.concatenate([p[k] for p in out]) for k in range(4)]
        return cat[0], cat[1], cat[2], cat[3]

    def _fit(
        self, seg: Any, a: FloatArray, b: FloatArray, lens: FloatArray, tol: float
    ) -> tuple[Any, FloatArray, FloatArray, FloatArray, FloatArray]:
        """Fit S_j on every interval; halve the ones whose fit misses ``tol`` (a kink at a
        cusp, or a fast-varying speed) and refit, until none does."""
        parts: list[tuple[Any, ...]] = []
        for depth in range(MAX_DEPTH):
            h = b - a
            part = self._partial(seg, a, h)  # S at NODES[1:], CHECKS interleaved
            values = np.column_stack([np.zeros(seg.size), part[:, 1:-1:2], lens])
            coef = _arcfit.fit(values)
            got = np.polynomial.polynomial.polyval(_arcfit.CHECKS, coef.T)
            err = np.abs(got - part[:, 0::2]).max(axis=1)
            np.maximum(err, np.abs(part[:, -1] - lens), out=err)  # the pieces sum to the whole
            # a fit that still misses at 2**-40 of a segment is rounding, not shape: keep it
            ok = (err <= tol) | (h <= MIN_WIDTH) | (depth == MAX_DEPTH - 1)
            parts.append((seg[ok], a[ok], b[ok], lens[ok], coef[ok]))
            if ok.all():
                break
            bad = ~ok
            m = 0.5 * (a[bad] + b[bad])
            seg = np.concatenate([seg[bad], seg[bad]])
            a, b = np.concatenate([a[bad], m]), np.concatenate([m, b[bad]])
            lens = self._gl_batch(seg, a, b)
        cat = [np.concatenate([p[k] for p in parts]) for k in range(5)]
        return cat[0], cat[1], cat[2], cat[3], cat[4]

    def _partial(self, seg: Any, a: FloatArray, h: FloatArray) -> FloatArray:
        """``S`` at CHECKS[0], NODES[1], CHECKS[1], …, NODES[D] for every interval, shape
        ``(m, 2D)``: running sums of a 5-point Gauss–Legendre rule on the 2D pieces between
        those fractions (a piece is ~1/14 of an interval the 10-point rule already integrates
        to the tolerance; the total is checked against that rule by the caller)."""
        cuts = _PIECES[None, :] * h[:, None] + a[:, None]  # (m, 2D + 1) piece ends
        lo, hi = cuts[:, :-1].ravel(), cuts[:, 1:].ravel()
        pieces = self._gl_batch(np.repeat(seg, 2 * _D), lo, hi, _G5)
        out: FloatArray = np.cumsum(pieces.reshape(-1, 2 * _D), axis=1)
        return out

    def _store(
        self,
        seg: Any,
        a: FloatArray,
        b: FloatArray,
        lens: FloatArray,
        coef: FloatArray,
        n: int,
        length: float | None = None,
    ) -> None:
        order = np.lexsort((a, seg))
        seg, a, b, lens, coef = seg[order], a[order], b[order], lens[order], coef[order]
        cum = np.concatenate([[0.0], np.cumsum(lens)])
        if length is not None:
            cum[-1] = length  # the total is the curve's length exactly (rounding of the sums)
        self.length = float(cum[-1])
        self._tol = NEWTON_TOL * self.length
        self._end = (n - 1, 1.0) if self.length > 0.0 else (0, 0.0)
        self._last = n - 1
        c = coef[:, 1:]  # c_1 .. c_D (c_0 = 0)
        d = c * _POW  # S' = Σ k c_k x^(k-1)
        span = np.diff(cum)
        # 1/span overflows for a subnormal span (a sliver at a cusp): guess x = 0 there
        isp = np.divide(1.0, span, out=np.zeros_like(span), where=span > 1e-300)
        g = self._guess(span, d[:, 0], d.sum(axis=1))
        q = _arcfit.second_bound(coef)
        thr = np.divide(self._tol, q, out=np.full_like(q, np.inf), where=q > 0)
        h = b - a
        # Batch path: one contiguous (n_int,) column per quantity, gathered with take.
        self._cum, self._isp, self._thr, self._h, self._a = cum, isp, thr, h, a
        self._seg = seg
        self._key = seg + a  # sorted: finds the interval of (segment, u) in one search
        self._block = np.ascontiguousarray(np.vstack([g.T, c.T]))  # S' rows are k·c_k
        self._store_grid()
        for arr in (cum, isp, thr, h, a, seg, self._key, self._block, self._cum_next):
            arr.setflags(write=False)
        # Scalar path: one tuple per interval (a single unpack), plain Python numbers.
        head = np.column_stack([cum[:-1], isp, g, thr]).T.tolist()
        tail = np.column_stack([a, h, c, d]).T.tolist()
        self._rows: list[tuple[Any, ...]] = list(zip(*head, seg.tolist(), *tail, strict=True))
        self._cum_list: list[float] = cum.tolist()
        self._a_list: list[float] = a.tolist()
        self._first: list[int] = np.searchsorted(seg, np.arange(n + 1)).tolist()

    def _store_grid(self) -> None:
        """The grid of :meth:`interval_of`: GRID cells an interval over [0, L], each naming
        the interval holding its start; ``cum_next[j] = cum[j+1]``, +inf for the last
        interval so that no query steps past it."""
        cum, n_int = self._cum, self._isp.size
        self._cum_next = np.append(cum[1:-1], np.inf)
        cells = GRID * n_int
        self._g_scale = cells / self.length if self.length > 0.0 else 0.0
        # Each cell names the interval a hundredth of a cell before its start, so a query
        # whose s·scale rounds up into the cell still starts at or before its interval.
        starts = np.maximum(np.arange(cells + 1) - 0.01, 0.0) / max(self._g_scale, 1e-300)
        first = np.searchsorted(cum, starts, side="right") - 1
        self._g_first = np.clip(first, 0, n_int - 1).astype(np.intp)
        self._g_list: list[int] = self._g_first.tolist()
        self._next_list: list[float] = self._cum_next.tolist()

    @staticmethod
    def _guess(span: FloatArray, d0: FloatArray, d1: FloatArray) -> FloatArray:
        """Power coefficients ``(n_int, 3)`` of the monotone guess cubic x(y) on the unit square.

        dx/dy at an end is span / S'(end), clipped to [0, 3] (zero speed gives 3); the cubic
        with values 0, 1 and those slopes is ``m0·y + (3 − 2m0 − m1)·y² + (m0 + m1 − 2)·y³``.
        """
        slopes = []
        for sp in (d0, d1):
            m = np.divide(span, sp, out=np.full_like(sp, MAX_SLOPE), where=sp > 0)
            slopes.append(np.minimum(m, MAX_SLOPE))
        m0, m1 = slopes
        return np.column_stack([m0, 3.0 - 2.0 * m0 - m1, m0 + m1 - 2.0])

    # -- quadrature ------------------------------------------------------------------------
    def _gl_batch(
        self, seg: Any, a: FloatArray, b: FloatArray, rule: tuple[FloatArray, FloatArray] = _G10
    ) -> FloatArray:
        """∫_a^b |P_seg'(u)| du for arrays of intervals (b < a gives the negative)."""
        nodes, weights = rule
        h = b - a
        u = (a[:, None] + h[:, None] * nodes[None, :]).ravel()
        v = self._poly.batch(1, np.repeat(seg, nodes.size), u)
        speed = np.sqrt(np.einsum("md,md->m", v, v)).reshape(-1, nodes.size)
        out: FloatArray = (speed @ weights) * h
        return out

    # -- distance of a parameter -----------------------------------------------------------
    def distance_scalar(self, i: int, u: float) -> float:
        """Arc length from the start to segment ``i`` at local ``u`` (pure Python)."""
        if u == 1.0 and i == self._last:
            return self.length
        j = bisect.bisect_right(self._a_list, u, self._first[i], self._first[i + 1]) - 1
        row = self._rows[j]  # (s0, ..., a, h, c_1 .. c_7, d_1 .. d_7), see _store_rows
        x = (u - row[7]) / row[8]
        c1, c2, c3, c4, c5, c6, c7 = row[9:16]
        out: float = (
            row[0] + ((((((c7 * x + c6) * x + c5) * x + c4) * x + c3) * x + c2) * x + c1) * x
        )
        return out

    def distance_batch(self, idx: Any, u: FloatArray) -> FloatArray:
        """:meth:`distance_scalar` for arrays of segments and local parameters."""
        first = np.asarray(self._first)
        j = np.searchsorted(self._key, idx + u, side="right") - 1
        j = np.clip(j, first[idx], first[idx + 1] - 1)  # keys may round across segments
        x = (u - self._a.take(j)) / self._h.take(j)
        out = self._horner_s(self._block[3 : 3 + _D].take(j, axis=1), x)
        out += self._cum.take(j)
        out[(u == 1.0) & (idx == self._last)] = self.length
        return out

    @staticmethod
    def _horner_s(c: FloatArray, x: FloatArray) -> FloatArray:
        """``S(x) = (((c_D x + c_{D−1}) x + …) x + c_1) x`` over rows ``c`` ``(D, m)``, in
        place; the same operations in the same order as the scalar lines."""
        f: FloatArray = c[-1] * x
        for ck in c[-2::-1]:
            f += ck
            f *= x
        return f

    # -- parameter of a distance -----------------------------------------------------------
    def invert_scalar(self, s: float) -> tuple[int, float]:
        """``(segment, u)`` at arc length ``s`` in [0, length] (pure Python)."""
        if not 0.0 < s < self.length:  # the ends exactly, even past zero-length segments
            return self._end if s >= self.length else (0, 0.0)
        # The interval: the grid cell's first, stepped forward (a bisect costs 2-3× this).
        j = self._g_list[int(s * self._g_scale)]
        cn = self._next_list
        if s >= cn[j]:
            j += 1
            if s >= cn[j]:  # intervals crowd here (a stop or cusp): search
                j = bisect.bisect_right(self._cum_list, s) - 1
        row = self._rows[j]
        # One flat unpack of the interval's row: a starred or sliced unpack costs 4×.
        # fmt: off
        (s0, isp, g1, g2, g3, thr, i, a, h,
         c1, c2, c3, c4, c5, c6, c7, d1, d2, d3, d4, d5, d6, d7) = row
        # fmt: on
        r = s - s0
        y = r * isp
        x = ((g3 * y + g2) * y + g1) * y
        # The first Newton round, unrolled (it is usually the last; a loop costs ~10%), on
        # the bracket [0, 1]; Horner unrolled for degree _arcfit.DEGREE (a loop costs 3×).
        f = ((((((c7 * x + c6) * x + c5) * x + c4) * x + c3) * x + c2) * x + c1) * x - r
        if -self._tol <= f <= self._tol:
            return i, a + x * h
        sp = (((((d7 * x + d6) * x + d5) * x + d4) * x + d3) * x + d2) * x + d1
        nxt = x - f / sp if sp > 0.0 else -1.0
        # Inside [0, 1] is inside the updated bracket: f > 0 steps left of x, f < 0 right.
        newton = 0.0 <= nxt <= 1.0
        if newton and (nxt - x) * (nxt - x) <= thr:
            return i, a + nxt * h
        lo, hi = (0.0, x) if f > 0.0 else (x, 1.0)
        x = nxt if newton else 0.5 * (lo + hi)  # bisect when Newton leaves the bracket
        return i, a + self._refine(row, r, x, lo, hi) * h

    def _refine(self, row: tuple[Any, ...], r: float, x: float, lo: float, hi: float) -> float:
        """Later Newton rounds of :meth:`invert_scalar` on bracket [lo, hi] (rare: ~10%)."""
        # fmt: off
        (_, _, _, _, _, thr, _, _, _,
         c1, c2, c3, c4, c5, c6, c7, d1, d2, d3, d4, d5, d6, d7) = row
        # fmt: on
        tol = self._tol
        for _ in range(MAX_ITER - 1):
            f = ((((((c7 * x + c6) * x + c5) * x + c4) * x + c3) * x + c2) * x + c1) * x - r
            if -tol <= f <= tol:
                break
            if f > 0.0:
                hi = x
            else:
                lo = x
            sp = (((((d7 * x + d6) * x + d5) * x + d4) * x + d3) * x + d2) * x + d1
            nxt = x - f / sp if sp > 0.0 else -1.0
            if lo <= nxt <= hi:  # closed: a step below one ulp is a step, not an exit
                step, x = nxt - x, nxt
                if step * step <= thr:
                    break
            else:
                x = 0.5 * (lo + hi)  # bisect when Newton leaves the bracket
        return x

    def invert_batch(self, s: FloatArray) -> tuple[Any, FloatArray]:
        """:meth:`invert_scalar` for an array of distances; no loop over the elements."""
        if self.length == 0.0 or s.size == 0:
            return np.zeros(s.shape, dtype=np.intp), np.zeros(s.shape)
        j = self.interval_of(s)
        blk = self._block.take(j, axis=1)  # guess and S coefficients: (3 + D, m)
        r = s - self._cum.take(j)
        y = r * self._isp.take(j)
        x = blk[2] * y
        x += blk[1]
        x *= y
        x += blk[0]
        x *= y
        x = self._newton(x, r, blk[3:], self._thr.take(j))
        u = self._a.take(j)
        u += x * self._h.take(j)
        idx = self._seg.take(j)
        end = s >= self.length
        u[end], idx[end] = 1.0, self._last
        if self._cum_list[1] == 0.0:  # a zero-length start: s = 0 is t = 0, as in the scalar
            start = s <= 0.0
            u[start], idx[start] = 0.0, 0
        return idx, u

    def interval_of(self, s: FloatArray) -> IntArray:
        """The interval of each distance in ``s`` (a float array in [0, length], unchecked
        like :meth:`invert_batch`): the last ``j`` with ``cumulative[j] <= s`` (the last
        interval for ``s = length``), the same as a binary search in :attr:`cumulative`.

        A binary search costs ~80 ns a random query; instead a uniform grid of GRID cells an
        interval names the interval holding each grid cell's start, a query steps once past
        an interval end, and the few left (where intervals crowd) take the binary search.

        >>> line = PiecewisePoly(np.array([[[0.0, 0.0], [3.0, 4.0]]]), np.array([[3.0, 4.0]]))
        >>> table = ArcTable(line)
        >>> table.cumulative.size - 1  # on a line: 32 equal intervals, 5/32 long
        32
        >>> table.interval_of(np.array([0.0, 0.5, 5.0])).tolist()
        [0, 3, 31]
        """
        g = (s * self._g_scale).astype(np.intp)
        np.minimum(g, self._g_first.size - 1, out=g)
        j: IntArray = self._g_first.take(g)
        j += s >= self._cum_next.take(j)
        miss = np.flatnonzero((s >= self._cum_next.take(j)) | (s < self._cum.take(j)))
        if miss.size:
            j[miss] = np.searchsorted(self._cum, s[miss], side="right") - 1
            np.minimum(j, self._isp.size - 1, out=j)
        return j

    def _newton(self, x: FloatArray, r: FloatArray, cd: FloatArray, thr: FloatArray) -> FloatArray:
        """Guarded Newton on rows (see :meth:`invert_scalar`), each row stopping as there.

        ``cd`` holds the S coefficient rows ``(D, m)``. The first round runs on all
        rows and usually ends them; later rounds run on the rows still going only, so every
        row sees the scalar path's operations in its order.
        """
        f, sp, nxt = self._step(x, r, cd)
        small = np.abs(f) <= self._tol
        # The first bracket is [0, 1]: after its update a Newton step stays inside exactly
        # when it lands in [0, 1] (f > 0 steps left of x, f < 0 right of it), so no bracket
        # arrays are needed for the rows that stop here.
        newton = (sp > 0.0) & (nxt >= 0.0) & (nxt <= 1.0)
        step = nxt - x
        done = small | (newton & (step * step <= thr))
        out = np.where(small, x, nxt)
        if done.all():
            return out
        act = np.flatnonzero(~done)
        xo = x[act]
        up = f[act] > 0.0
        lo, hi = np.where(up, 0.0, xo), np.where(up, xo, 1.0)
        xa = np.where(newton[act], nxt[act], 0.5 * (lo + hi))  # bisect when Newton leaves
        out[act] = xa
        return self._later_rounds(out, act, lo, hi, r[act], cd[:, act], thr[act])

    def _later_rounds(
        self, out: FloatArray, act: Any, lo: FloatArray, hi: FloatArray, ra: Any, ca: Any, ta: Any
    ) -> FloatArray:
        """Newton rounds after the first on the rows ``act`` still going, with their
        brackets; like :meth:`_refine` on the scalar path (rare: ~10% of the rows)."""
        xa = out[act]
        for _ in range(MAX_ITER - 1):
            f, sp, nxt = self._step(xa, ra, ca)
            going = np.abs(f) > self._tol
            up = f > 0.0
            hi, lo = np.where(up, xa, hi), np.where(up, lo, xa)
            newton = (sp > 0.0) & (lo <= nxt) & (nxt <= hi)
            step = nxt - xa
            xa = np.where(going, np.where(newton, nxt, 0.5 * (lo + hi)), xa)
            going &= ~(newton & (step * step <= ta))
            out[act] = xa
            if not going.any():
                break
            act, xa, ra, ca, ta = act[going], xa[going], ra[going], ca[:, going], ta[going]
            lo, hi = lo[going], hi[going]
        return out

    @staticmethod
    def _step(x: FloatArray, r: FloatArray, cd: FloatArray) -> tuple[FloatArray, ...]:
        """``f = S(x) − r``, ``S'(x)`` and the Newton point ``x − f/S'`` (inf where S' = 0).

        S' is Horner on ``d_k = k·c_k``, formed here (the same products the scalar rows
        store): gathering seven more rows a query costs more than seven multiplications.
        """
        f = ArcTable._horner_s(cd, x)
        f -= r
        sp = cd[_D - 1] * _POW[_D - 1]
        sp *= x
        for k in range(_D - 2, 0, -1):  # d_{D-1} .. d_2
            sp += cd[k] * _POW[k]
            sp *= x
        sp += cd[0]  # d_1 = c_1
        with np.errstate(divide="ignore", invalid="ignore"):
            nxt = x - f / sp
        return f, sp, nxt
