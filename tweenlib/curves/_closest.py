"""The closest point of a piecewise polynomial to query points (internal; used by ``closest``).

The point ``P(u)`` nearest to ``q`` minimises ``f(u) = |P(u) − q|²``; inside a segment it
is a root of ``g = f'/2 = (P − q)·P'``, where ``g' = |P'|² + (P − q)·P''`` > 0. Instead of
all real roots of the degree-(2n − 1) ``g`` (companion matrix: tens of microseconds), each
segment is cut into ``PIECES`` pieces, with data built once per curve (lazily, like the
arc table):

- a centre ``c = P(mid)`` on the curve and a radius ``r`` (the largest distance from ``c``
  to the piece's Bezier control points: the piece lies in their convex hull), so
  ``|q − c| − r`` bounds the piece's distance from below and ``|q − c|`` the curve's from
  above: only pieces whose lower bound does not pass the best upper bound are visited,
  nearest first, until the bounds pass the best point found;
- the Bernstein coefficients, on the piece, of the two parts of ``g'`` that do not depend
  on ``q``: ``α = |P'|² + (P − c)·P''`` and ``π = P''``, so that for a query
  ``g' = α − (q − c)·π`` has the Bernstein coefficients ``β_j = α_j − (q − c)·π_j``
  (a handful of products). All ``β_j > 0`` proves ``g' > 0`` on the piece: a Bernstein
  polynomial lies within the range of its coefficients (Farin, *Curves and Surfaces for
  CAGD*).

Where ``g' > 0`` the piece is convex in ``f``: its minimum is an end (``g(a) >= 0`` or
``g(b) <= 0``) or the one root of ``g`` between, found by Newton's method guarded by the
bisection bracket ``g(lo) < 0 < g(hi)`` (quadratic convergence; at a cusp ``g'`` is
``(P − q)·P'' != 0``, so the parameter there is exact to rounding, not to ``eps^(1/3)``).
Newton stops when its step, or the next step it predicts from the last two
(``|s_k|³ / s_(k−1)²``), is below rounding. Before it, ``f``, ``g`` and ``g'`` at the
piece's middle ``m`` give a curve point and, with ``g' >= min β`` (per unit of ``w``), the
Taylor bound ``f(m + x) >= f(m) + 2 g(m) x + min β · x²`` over the piece: a piece whose
bound passes the best point found is not solved.
All ``β_j < 0``: concave, the minimum is an end. Otherwise (``q`` near the piece's evolute)
``β`` is split in half by de Casteljau's algorithm, exactly, and each half tested again,
down to ``MAX_DEPTH`` halvings, where the ends and the centre stand for it.

The scalar path is pure Python with one generated evaluator of ``(f, g, g')``. In 2-D its
candidate pieces come from a grid over the curve's box (built with numpy once the curve
has answered ``GRID_AFTER`` scalar queries): each cell lists the pieces that can pass the
prune for a query anywhere in it. Outside the grid, before it, and in other dimensions
they come from the segments' circles (centre ``P(1/2)``, radius to the farthest control
point). Each piece also has a capsule: the hull of its control points lies within
``fat`` of the chord from the first to the last, so ``dist(q, chord) − fat`` is a second,
tighter lower bound, tested before a piece is visited. The batch path runs the same tests
and Newton steps on arrays of (query, piece) pairs, a block of queries at a time.
"""

from __future__ import annotations

import itertools
import math
from functools import lru_cache
from typing import Any

import numpy as np

from tweenlib.curves._closest_grid import PieceGrid
from tweenlib.curves._poly import PiecewisePoly, bezier_from_power
from tweenlib.typing import FloatArray

__all__ = ["MAX_DEPTH", "PIECES", "ClosestIndex"]

#: Pieces a segment is cut into for the bounds (measured: 4 balances pruning and visits).
PIECES = 8
#: Halvings of a piece that is neither convex nor concave, at most.
MAX_DEPTH = 40
#: Newton steps at most (the bracket halves whenever a step leaves it).
MAX_ITER = 60
#: Queries a block of the batch path (keeps the distance matrix in cache).
BLOCK = 4096
#: Scalar queries answered without the grid before it is built (it costs about a
#: thousand queries' time on a 50-point spline: a curve asked a few times never builds it).
GRID_AFTER = 64
#: Batch queries answered without the grid before it is built (it costs about the time of
#: a batch of ten thousand; with it a batch costs half).
GRID_AFTER_BATCH = 16_384
#: A Newton step this small (× max(1, |u|)) is below rounding.
NEWTON_TOL = 4e-16
#: A Newton result this close to an end (× the piece width) is compared with the end.
SNAP = 1e-6
#: Halvings the batch path makes on arrays before the scalar halving takes what is left.
VECTOR_HALVINGS = 8

#: A piece for the scalar prune: (centre, radius, index), the centre complex in 2-D.
PieceInfo = tuple[Any, float, int]
#: A generated evaluator: (flat coefficients, u, q) -> (f, g, g').
FgFn = Any


@lru_cache(maxsize=32)
def fg_fn(deg: int, dim: int) -> FgFn:
    """``(f, g, g')`` at ``u`` for one segment's flat power coefficients (the order
    :func:`~tweenlib.curves._poly.horner_fn` reads) and a point ``q``, pure Python.

    Horner with derivatives, unrolled: P, P' and P''/2 in one pass per coordinate.

    >>> fg_fn(1, 1)((0.0, 2.0), 0.25, (1.0,))   # P = 2u, q = 1: f = 0.25, g = −1, g' = 4
    (0.25, -1.0, 4.0)
    """
    k1 = deg + 1
    lines = ["def _fg(c, u, q):"]
    f_terms, g_terms, gp_terms = [], [], []
    for d in range(dim):
        p, v, a = f"p{d}", f"v{d}", f"a{d}"
        lines.append(f"    {p} = c[{d * k1 + deg}]")
        lines.append(f"    {v} = 0.0")
        lines.append(f"    {a} = 0.0")
        for k in range(deg - 1, -1, -1):
            lines.append(f"    {a} = {a} * u + {v}")
            lines.append(f"    {v} = {v} * u + {p}")
            lines.append(f"    {p} = {p} * u + c[{d * k1 + k}]")
        lines.append(f"    e{d} = {p} - q[{d}]")
        f_terms.append(f"e{d} * e{d}")
        g_terms.append(f"e{d} * {v}")
        gp_terms.append(f"{v} * {v} + 2.0 * e{d} * {a}")
    lines.append(
        f"    return ({' + '.join(f_terms)}, {' + '.join(g_terms)}, {' + '.join(gp_terms)})"
    )
    namespace: dict[str, Any] = {}
    exec("\n".join(lines) + "\n", namespace)  # trusted source: built above from integers
    return namespace["_fg"]


class ClosestIndex:
    """Pieces, centres, radii and the ``g'`` certificates of one piecewise polynomial."""

    __slots__ = (
        "_alpha",
        "_asked",
        "_asked_batch",
        "_caps",
        "_centres",
        "_chords",
        "_complex",
        "_fg",
        "_flat",
        "_grid",
        "_mid",
        "_pi",
        "_piece_info",
        "_pieces",
        "_poly",
        "_r",
        "_rows",
        "_seg_pts",
        "_seg_r",
        "_segs",
        "_speed",
    )

    def __init__(self, poly: PiecewisePoly) -> None:
        self._poly = poly
        n, deg, dim = poly.n_seg, poly.deg, poly.dim
        seg = np.repeat(np.arange(n), PIECES)
        a = np.tile(np.arange(PIECES) / PIECES, n)
        h = 1.0 / PIECES
        mid = a + 0.5 * h
        # The piece's own power form in w in [0, 1] about its centre: P(a + h w) − c.
        centres = np.ascontiguousarray(poly.batch(0, seg, mid, ends=False))
        local = np.stack(
            [
                poly.batch(k, seg, mid, ends=False) * ((0.5 * h) ** k / math.factorial(k))
                for k in range(deg + 1)
            ],
            axis=1,
        )  # Taylor at the centre in v = 2w − 1 ∈ [−1, 1]
        local[:, 0] = 0.0
        rel = _shift_to_unit(local)  # power form in w of P − c
        ctrl = bezier_from_power(rel)  # the piece's control points about its centre
        self._r = np.sqrt((ctrl**2).sum(axis=2)).max(axis=1)
        self._caps = _capsules(ctrl, self._r)
        vel = rel[:, 1:] * np.arange(1, deg + 1)[None, :, None]  # dP/dw
        speed = np.sqrt((bezier_from_power(vel) ** 2).sum(axis=2)).max(axis=1)  # >= |dP/dw|
        acc = vel[:, 1:] * np.arange(1, deg)[None, :, None]  # d²P/dw²
        top = 2 * deg - 2  # degree of g'
        alpha = _product(vel, vel) + _product(rel, acc) if deg > 1 else _product(vel, vel)
        self._alpha = bezier_from_power(_pad(alpha, top + 1))[:, :, 0]  # (K, top + 1)
        self._pi = bezier_from_power(_pad(acc, top + 1))  # (K, top + 1, dim)
        self._centres = centres
        self._complex = dim == 2
        start, chord, inv, fat = self._caps
        self._chords = (
            list(
                zip(
                    _point_list(centres + start),
                    _point_list(chord),
                    inv.tolist(),
                    fat.tolist(),
                    strict=True,
                )
            )
            if dim == 2
            else None
        )
        self._mid = (
            centres,
            poly.batch(1, seg, mid, ends=False),
        )
        self._pieces = (seg, a)
        self._speed = speed
        # Segment circles for the first cut of the batch path: centre P(1/2), radius to
        # the farthest Bezier control point.
        seg_ids = np.arange(n)
        seg_centres = np.ascontiguousarray(poly.batch(0, seg_ids, np.full(n, 0.5), ends=False))
        seg_ctrl = bezier_from_power(poly.coefs[0])
        self._segs = (
            seg_centres,
            np.sqrt(((seg_ctrl - seg_centres[:, None]) ** 2).sum(axis=2)).max(axis=1),
        )
        # the scalar path's copies: complex numbers in 2-D (one abs a distance), else tuples
        self._piece_info: list[PieceInfo] = list(
            zip(_point_list(centres), self._r.tolist(), range(centres.shape[0]), strict=True)
        )
        self._seg_pts = _point_list(self._segs[0])
        self._seg_r = self._segs[1].tolist()
        self._asked = 0  # scalar queries before the grid is built
        self._grid: PieceGrid | None = None
        self._asked_batch = 0  # batch queries before the grid is built
        self._fg = fg_fn(deg, dim)
        self._flat = poly.flats[0]
        self._rows = list(
            zip(
                seg.tolist(),
                a.tolist(),
                centres.tolist(),
                self._alpha.tolist(),
                [tuple(map(tuple, pk)) for pk in self._pi.transpose(0, 2, 1).tolist()],
                speed.tolist(),
                strict=True,
            )
        )

    # -- scalar ----------------------------------------------------------------------------
    def scalar(self, q: tuple[float, ...]) -> tuple[int, float, float]:
        """``(segment, u, distance)`` of the point nearest to ``q``; ties: earliest.

        Pure Python: the pieces listed for ``q``'s grid cell (2-D) or those of the segments
        near it, nearest lower bound first, until the bounds pass the best point found."""
        near = self._cell(q) if self._complex else None
        if near is None:
            near = self._near_segments(q)
        # (the loop below stops at the first lower bound past the best point: no filter)
        if self._complex:  # 2-D: centres as x + iy, distances by one abs
            z = complex(q[0], q[1])
            cands = sorted([(abs(z - c) - r, k) for c, r, k in near])
        else:
            cands = sorted([(math.dist(q, c) - r, k) for c, r, k in near])
        best = (math.inf, 0, 0.0)  # (f, segment, u)
        h = 1.0 / PIECES
        chords = self._chords
        t = 0.5
        for low, k in cands:
            if low > 0.0 and low * low > best[0] * (1.0 + 1e-12):
                break
            if chords is not None:  # the capsule about the chord, a tighter lower bound
                start, chord, inv, fat = chords[k]
                w = z - start
                t = (w.real * chord.real + w.imag * chord.imag) * inv
                t = 0.0 if t < 0.0 else 1.0 if t > 1.0 else t  # (min/max calls cost more)
                gap = abs(w - t * chord) - fat
                if gap > 0.0 and gap * gap > best[0] * (1.0 + 1e-12):
                    continue
            seg, a, c, alpha, pi, speed = self._rows[k]
            if chords is not None:  # 2-D
                e0, e1 = q[0] - c[0], q[1] - c[1]
                px, py = pi
                beta = [al - e0 * x - e1 * y for al, x, y in zip(alpha, px, py, strict=True)]
            else:
                e = [x - y for x, y in zip(q, c, strict=True)]
                beta = [
                    al - sum(x * y for x, y in zip(e, p, strict=True))
                    for al, p in zip(alpha, zip(*pi, strict=True), strict=True)
                ]
            best = self._piece(q, seg, a, h, beta, speed, 0, best, t)
        _, seg, u = best
        return seg, u, math.dist(self._poly.scalar(0, seg, u), q)  # no underflow of f

    def _near_segments(self, q: tuple[float, ...]) -> list[PieceInfo]:
        """The pieces of every segment whose circle comes within the nearest segment
        centre (a segment's centre is a curve point: an upper bound)."""
        pts, radii = self._seg_pts, self._seg_r
        if self._complex:  # 2-D: centres as x + iy, distances by one abs
            z = complex(q[0], q[1])
            dseg = [abs(z - c) for c in pts]
        else:
            dseg = [math.dist(q, c) for c in pts]
        lim = min(dseg) * (1.0 + 1e-12)
        info = self._piece_info
        return [
            info[k]
            for i, d, r in zip(range(len(dseg)), dseg, radii, strict=True)
            if d - r <= lim
            for k in range(i * PIECES, i * PIECES + PIECES)
        ]

    def _cell(self, q: tuple[float, ...]) -> list[PieceInfo] | None:
        """The pieces listed for ``q``'s cell of the grid (:mod:`._closest_grid`, built at
        the ``GRID_AFTER``-th scalar query), or None outside it (or before)."""
        if self._grid is None:  # built once the curve has been asked often enough
            self._asked += 1
            if self._asked < GRID_AFTER:
                return None
            self._grid = self._build_grid()
        return self._grid.cell(q)

    def _build_grid(self) -> PieceGrid:
        return PieceGrid(self._centres, self._r, self._segs, PIECES, self._piece_info)

    def _piece(
        self,
        q: tuple[float, ...],
        seg: int,
        a: float,
        h: float,
        beta: list[float],
        speed: float,
        depth: int,
        best: tuple[float, int, float],
        guess: float = 0.5,
    ) -> tuple[float, int, float]:
        """The best of ``best`` and the minimum over ``[a, a + h]`` of segment ``seg``:
        ``beta`` holds the Bernstein coefficients of ``g'`` there and ``speed`` bounds
        ``|dP/dw|`` in the units of the width (module docstring). A convex piece starts
        from ``a + guess · h`` (the query's projection on the chord, when known: nearer the
        root than the middle, one Newton step fewer)."""
        fg, flat = self._fg, self._flat[seg]
        b = a + h
        low = min(beta)
        if low > 0.0:  # convex: the guess, then Newton unless the parabola bound is past
            um = a + guess * h
            f, g, gp = fg(flat, um, q)
            if f <= best[0]:  # (_better inline where it is not a tie: the hot path)
                best = (f, seg, um) if f < best[0] else _better(best, (f, seg, um))
            bound = _parabola_bound(f, g, low * PIECES * PIECES, guess * h, (1.0 - guess) * h)
            if bound > _prune_level(best[0], f):
                return best
            new = self._convex(q, seg, a, b, (um, f, g, gp))
            if new[0] <= best[0]:
                best = new if new[0] < best[0] else _better(best, new)
            return best
        if max(beta) < 0.0:  # concave: an end
            best = _better(best, (fg(flat, a, q)[0], seg, a))
            return _better(best, (fg(flat, b, q)[0], seg, b))
        # Near the evolute: halve, keeping the centre as a candidate and skipping a half
        # whose points are all farther than the best one (|P − P(mid)| <= speed / 2).
        mid = a + 0.5 * h
        fm = fg(flat, mid, q)[0]
        best = _better(best, (fm, seg, mid))
        if depth == 0:  # the ends too: where g' vanishes at an end (a stop) halving
            for end in (a, b):  # approaches it only to 2^-depth
                best = _better(best, (fg(flat, end, q)[0], seg, end))
        reach = 0.5 * speed
        if depth >= MAX_DEPTH or reach <= 1e-13 * math.sqrt(fm):
            return best
        left, right = _halves(beta)
        for start, half in ((a, left), (mid, right)):
            centre = fg(flat, start + 0.25 * h, q)[0]
            gap = math.sqrt(centre) - 0.25 * speed
            if gap <= 0.0 or gap * gap <= best[0]:
                best = self._piece(q, seg, start, 0.5 * h, half, 0.5 * speed, depth + 1, best)
        return best

    def _convex(
        self,
        q: tuple[float, ...],
        seg: int,
        a: float,
        b: float,
        start: tuple[float, float, float, float],
    ) -> tuple[float, int, float]:
        """``(f, seg, u)`` minimising ``f`` on ``[a, b]`` where ``g' > 0``: Newton from the
        middle on the bracket [a, b]; an end is evaluated only when a step would leave
        through it (``g`` increases, so ``g(a) >= 0`` or ``g(b) <= 0`` puts the minimum
        there), and a step that leaves the bracket ``g(lo) < 0 < g(hi)`` bisects;
        ``start`` is ``(u, f, g, g')`` at the middle."""
        fg, flat = self._fg, self._flat[seg]
        lo, hi = a, b
        u, f, g, gp = start
        prev = 0.0  # the last step if it was Newton's, else 0
        for _ in range(MAX_ITER):
            if g > 0.0:
                hi = u
            elif g < 0.0:
                lo = u
            else:
                break
            nxt = u - g / gp
            newton = lo < nxt < hi  # then inside [a, b] too
            if not newton:
                if nxt <= a or nxt >= b:
                    end = a if nxt <= a else b
                    if end in (lo, hi):  # the end is still a bracket end: test it
                        fe, ge, _ = fg(flat, end, q)
                        if (ge >= 0.0) if end == a else (ge <= 0.0):
                            return fe, seg, end
                        lo, hi = (end, hi) if end == a else (lo, end)
                nxt = 0.5 * (lo + hi)  # bisect when Newton leaves the bracket
            if nxt == u:
                break
            step = nxt - u
            u = nxt
            f, g, gp = fg(flat, u, q)
            # :func:`_converged_rows` inline (u is in [0, 1], so its tolerance is constant)
            size = abs(step)
            if size <= NEWTON_TOL or (prev != 0.0 and size**3 <= NEWTON_TOL * prev * prev):
                break
            prev = step if newton else 0.0
        # At a stop (zero speed) g has a multiple root and rounds to 0 early: an end that
        # close is compared directly (one end at most: SNAP < 1/2).
        near = SNAP * (b - a)
        end = a if u - a <= near else b if b - u <= near else -1.0
        if end >= 0.0:
            fe = fg(flat, end, q)[0]
            if fe <= f:
                return fe, seg, end
        return f, seg, u

    # -- batch -----------------------------------------------------------------------------
    def batch(self, Q: FloatArray) -> tuple[Any, FloatArray, FloatArray]:
        """``(segments, u, distances)`` for query rows ``Q`` ``(m, dim)``."""
        m = Q.shape[0]
        seg_out = np.zeros(m, dtype=np.intp)
        u_out, d_out = np.zeros(m), np.zeros(m)
        for start in range(0, m, BLOCK):
            s, u, d = self._block(Q[start : start + BLOCK])
            seg_out[start : start + BLOCK], u_out[start : start + BLOCK] = s, u
            d_out[start : start + BLOCK] = d
        return seg_out, u_out, d_out

    def _pairs(self, Q: FloatArray) -> tuple[Any, Any]:
        """``(query, piece)`` candidate pairs, one run of pairs a query: from the grid's
        cells (2-D, once built) or from the segments near each query."""
        m = Q.shape[0]
        if self._grid is None and self._complex:
            self._asked_batch += m
            if self._asked_batch >= GRID_AFTER_BATCH:
                self._grid = self._build_grid()
        if self._grid is None:
            return self._segment_pairs(Q, np.arange(m))
        inside = self._grid.inside(Q)
        if inside.all():
            return self._grid.pairs(Q)
        rows_in, rows_out = np.flatnonzero(inside), np.flatnonzero(~inside)
        qi, pk = self._grid.pairs(Q[rows_in])
        qo, po = self._segment_pairs(Q, rows_out)
        return np.concatenate([rows_in[qi], qo]), np.concatenate([pk, po])

    def _segment_pairs(self, Q: FloatArray, rows: Any) -> tuple[Any, Any]:
        """The pieces of the segments whose circles come within the nearest segment
        centre (a curve point: an upper bound) of each of ``Q[rows]``."""
        S, RS = self._segs
        origin = S.mean(axis=0)  # centred: the squared-distance expansion cancels less
        Qc, Sc = Q.take(rows, axis=0) - origin, S - origin
        d2 = (Qc * Qc).sum(axis=1)[:, None] + (Sc * Sc).sum(axis=1)[None, :] - 2.0 * (Qc @ Sc.T)
        d = np.sqrt(np.maximum(d2, 0.0))
        # the expansion rounds by up to ~sqrt(eps)·size near d = 0: prune with slack
        slack = 1e-6 * (float(np.abs(Sc).max()) + float(RS.max()) + 1e-300)
        qi, si = np.nonzero(d - RS[None, :] <= (d.min(axis=1) + slack)[:, None])
        pk = (si[:, None] * PIECES + np.arange(PIECES)[None, :]).ravel()
        return rows[np.repeat(qi, PIECES)], pk

    def _block(self, Q: FloatArray) -> tuple[Any, FloatArray, FloatArray]:
        poly, C, R = self._poly, self._centres, self._r
        # 1. Candidate pieces, pruned by their circles with exact differences.
        qi, pk = self._pairs(Q)
        q = Q.take(qi, axis=0)
        e = q - C.take(pk, axis=0)
        dist = np.sqrt(np.einsum("pd,pd->p", e, e))
        new_query = np.r_[True, qi[1:] != qi[:-1]]  # one run a query
        ub = np.minimum.reduceat(dist, np.flatnonzero(new_query))[np.cumsum(new_query) - 1]
        keep = np.flatnonzero(dist - R[pk] <= ub * (1.0 + 1e-12))
        qi, pk, q, e, ub = qi[keep], pk[keep], q.take(keep, axis=0), e.take(keep, axis=0), ub[keep]
        start, chord, inv, fat = (x.take(pk, axis=0) for x in self._caps)  # the capsules
        w = e - start
        t = np.clip(np.einsum("pd,pd->p", w, chord) * inv, 0.0, 1.0)
        w -= t[:, None] * chord
        keep = np.flatnonzero(np.sqrt(np.einsum("pd,pd->p", w, w)) - fat <= ub * (1.0 + 1e-12))
        qi, pk, q, e = qi[keep], pk[keep], q.take(keep, axis=0), e.take(keep, axis=0)
        seg_all, a_all = self._pieces
        seg, a = seg_all[pk], a_all[pk]
        h = np.full(seg.size, 1.0 / PIECES)
        beta = self._alpha.take(pk, axis=0) - np.einsum("pjd,pd->pj", self._pi.take(pk, axis=0), e)
        coef_all = poly.coefs[0]
        speeds = self._speed  # |dP/dw| bound of each piece, w over the whole piece
        best = np.full(Q.shape[0], np.inf)  # per query, the least f found so far
        found: list[tuple[Any, ...]] = []  # (query, segment, u, f) of solved rows
        for depth in range(VECTOR_HALVINGS + 1):  # the scalar path's halving, on arrays
            low = _columns(np.minimum, beta)
            convex, concave = low > 0.0, _columns(np.maximum, beta) < 0.0
            coef = coef_all.take(seg, axis=0)  # (rows, k1, dim)
            ends = np.flatnonzero(concave)
            if ends.size:
                fa = _fg_rows(coef.take(ends, axis=0), a[ends], q.take(ends, axis=0))[0]
                fb = _fg_rows(coef.take(ends, axis=0), a[ends] + h[ends], q.take(ends, axis=0))[0]
                # (a tie goes as in _better: to b only where it is the segment's end u = 1)
                take_a = (fa < fb) | ((fa == fb) & (a[ends] + h[ends] != 1.0))
                uu = np.where(take_a, a[ends], a[ends] + h[ends])
                found.append((qi[ends], seg[ends], uu, np.where(take_a, fa, fb)))
            rows = np.flatnonzero(convex)
            if rows.size:  # the centre, then Newton where the parabola bound allows
                um = a[rows] + 0.5 * h[rows]
                fm, gm, gpm = _fg_rows(coef.take(rows, axis=0), um, q.take(rows, axis=0))
                found.append((qi[rows], seg[rows], um, fm))
                np.minimum.at(best, qi[rows], fm)
                curv = low.take(rows) * (PIECES * PIECES)
                bound = _parabola_bound(fm, gm, curv, 0.5 * h[rows], 0.5 * h[rows])
                go = np.flatnonzero(~(bound > _prune_level(best[qi[rows]], fm)))
                rows = rows[go]
                uu, ff = _convex_rows(
                    coef.take(rows, axis=0),
                    a[rows],
                    a[rows] + h[rows],
                    q.take(rows, axis=0),
                    (um[go], fm[go], gm[go], gpm[go]),
                )
                found.append((qi[rows], seg[rows], uu, ff))
            more = np.flatnonzero(~(convex | concave))
            if not more.size:
                break
            mid = a[more] + 0.5 * h[more]  # keep the centre as a candidate, then halve
            fm = _fg_rows(coef.take(more, axis=0), mid, q.take(more, axis=0))[0]
            found.append((qi[more], seg[more], mid, fm))
            if depth == 0:  # and the ends, as the scalar path does
                for end in (a[more], a[more] + h[more]):
                    found.append(
                        (
                            qi[more],
                            seg[more],
                            end,
                            _fg_rows(coef.take(more, axis=0), end, q.take(more, axis=0))[0],
                        )
                    )
            for r in found[-5:]:
                np.minimum.at(best, r[0], r[3])
            left, right = _halves_rows(beta.take(more, axis=0))
            qi, seg, pk = _twice(qi, more), _twice(seg, more), _twice(pk, more)
            q = _twice(q, more)
            a = np.concatenate([a[more], mid])
            h = np.concatenate([h[more], h[more]]) * 0.5
            beta = np.concatenate([left, right])
            # a half whose points are all farther than its query's best point is skipped:
            # |P − P(centre)| <= speed · h / 2 about the half's centre (the scalar prune)
            fc = _fg_rows(coef_all.take(seg, axis=0), a + 0.5 * h, q)[0]
            gap = np.sqrt(fc) - (0.5 * PIECES) * speeds[pk] * h
            near = np.flatnonzero((gap <= 0.0) | (gap * gap <= best[qi]))
            qi, seg, q, pk, a, h, beta = (
                x.take(near, axis=0) for x in (qi, seg, q, pk, a, h, beta)
            )
            if not qi.size:
                break
        else:  # still neither convex nor concave: the scalar halving takes them
            for k in range(qi.size):
                speed = float(speeds[pk[k]]) * float(h[k]) * PIECES  # |dP/dw| bound
                solved = self._piece(
                    tuple(q[k].tolist()),
                    int(seg[k]),
                    float(a[k]),
                    float(h[k]),
                    beta[k].tolist(),
                    speed,
                    0,
                    (math.inf, 0, 0.0),
                )
                found.append(
                    (
                        qi[k : k + 1],
                        np.array([solved[1]]),
                        np.array([solved[2]]),
                        np.array([solved[0]]),
                    )
                )
        cols: list[Any] = [np.concatenate([r[i] for r in found]) for i in range(4)]
        qi, seg, u, f = cols
        # per query, the pair of least f (ties as _better: an end, then the earliest); the
        # sort only where a query has several (measured: sorting all costs a fifth)
        least = np.full(Q.shape[0], np.inf)
        np.minimum.at(least, qi, f)
        hit = np.flatnonzero(f == least[qi])
        qi, seg, u = qi[hit], seg[hit], u[hit]
        if qi.size > Q.shape[0]:  # ties
            order = np.lexsort((u, seg, (u != 0.0) & (u != 1.0), qi))
            first = np.ones(order.size, dtype=bool)
            first[1:] = qi[order][1:] != qi[order][:-1]
            pick = order[first]
            qi, seg, u = qi[pick], seg[pick], u[pick]
        seg_q, u_q = np.empty(Q.shape[0], dtype=seg.dtype), np.empty(Q.shape[0])
        seg_q[qi], u_q[qi] = seg, u
        seg, u = seg_q, u_q
        diff = self._poly.batch(0, seg, u) - Q
        return seg, u, _columns(np.hypot, diff) if Q.shape[1] > 1 else np.abs(diff[:, 0])


def _capsules(
    ctrl: FloatArray, radius: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """``(start, chord, 1/|chord|², fat)`` of each piece from its control points about
    its centre ``(K, k, dim)``: the piece lies in their hull, so within ``fat`` (the
    farthest control point's distance from the chord) of the chord from its first to its
    last control point, and ``dist(q, chord) − fat`` bounds its distance from below."""
    start = ctrl[:, 0]
    chord = ctrl[:, -1] - start
    length2 = (chord * chord).sum(axis=1)
    inv = np.divide(1.0, length2, out=np.zeros_like(length2), where=length2 > 0.0)
    w = ctrl - start[:, None]
    t = np.clip((w * chord[:, None]).sum(axis=2) * inv[:, None], 0.0, 1.0)
    off = w - t[:, :, None] * chord[:, None]
    fat = np.sqrt((off * off).sum(axis=2)).max(axis=1) * (1.0 + 1e-9) + 1e-12 * radius
    return start, chord, inv, fat


def _point_list(points: FloatArray) -> list[Any]:
    """Rows of ``points`` as complex numbers in 2-D, else as tuples (scalar distances)."""
    if points.shape[1] == 2:
        out: list[Any] = np.ascontiguousarray(points).view(np.complex128)[:, 0].tolist()
        return out
    return [tuple(p) for p in points.tolist()]


def _columns(reduce: np.ufunc, x: FloatArray) -> FloatArray:
    """``reduce`` (``np.minimum``, ``np.maximum``, ``np.hypot``) over each row of ``x``
    ``(m, k)``, one column at a time (measured: a tenth of the time of numpy's reduction
    along a short last axis)."""
    out: FloatArray = x[:, 0].copy()
    for j in range(1, x.shape[1]):
        reduce(out, x[:, j], out=out)
    return out


def _twice(x: Any, rows: Any) -> Any:
    """``x[rows]`` twice over (the two halves of each row)."""
    half = x.take(rows, axis=0)
    return np.concatenate([half, half])


def _halves_rows(beta: FloatArray) -> tuple[FloatArray, FloatArray]:
    """:func:`_halves` on rows of Bernstein coefficients ``(m, k)``."""
    left, right = [beta[:, 0]], [beta[:, -1]]
    row = beta
    while row.shape[1] > 1:
        row = 0.5 * (row[:, :-1] + row[:, 1:])
        left.append(row[:, 0])
        right.append(row[:, -1])
    return np.stack(left, axis=1), np.stack(right[::-1], axis=1)


def _shift_to_unit(taylor: FloatArray) -> FloatArray:
    """Power coefficients in ``w`` of a polynomial given in ``v = 2w − 1`` (rows (K, k, dim))."""
    k = taylor.shape[1]
    M = np.zeros((k, k))  # (2w − 1)^j = Σ_i C(j, i) 2^i (−1)^(j−i) w^i
    for j in range(k):
        for i in range(j + 1):
            M[i, j] = math.comb(j, i) * 2.0**i * (-1.0) ** (j - i)
    out: FloatArray = np.einsum("ij,kjd->kid", M, taylor)
    return out


def _product(x: FloatArray, y: FloatArray) -> FloatArray:
    """``Σ_d x_d(w) y_d(w)`` as power coefficients ``(K, n + m − 1, 1)``."""
    out = np.zeros((x.shape[0], x.shape[1] + y.shape[1] - 1, 1))
    for i in range(x.shape[1]):
        for j in range(y.shape[1]):
            out[:, i + j, 0] += (x[:, i] * y[:, j]).sum(axis=1)
    return out


def _pad(c: FloatArray, k: int) -> FloatArray:
    """Power coefficients padded with zero rows to ``k`` (the same polynomial)."""
    out = np.zeros((c.shape[0], k, c.shape[2]))
    out[:, : c.shape[1]] = c
    return out


def _converged_rows(step: FloatArray, prev: FloatArray, u: FloatArray) -> Any:
    """Newton has converged: the step, or the next one it predicts (quadratic
    convergence: ``|step|³ / prev²`` from the last two Newton steps; ``prev = 0`` when
    the last was not one), is below rounding at ``u`` (the scalar path has it inline)."""
    tol = NEWTON_TOL * np.maximum(1.0, np.abs(u))
    return (np.abs(step) <= tol) | ((prev != 0.0) & (np.abs(step) ** 3 <= tol * prev * prev))


def _parabola_bound(f: Any, g: Any, curv: Any, before: Any, after: Any) -> Any:
    """A lower bound of ``f`` over ``[m − before, m + after]`` from ``f``, ``g = f'/2`` at
    ``m`` and a lower bound ``curv`` of ``g' = f''/2`` there (Taylor with the remainder
    bounded: ``f(m + x) >= f + 2 g x + curv x²``); scalars or arrays."""
    x = -g / curv
    x = min(max(x, -before), after) if isinstance(x, float) else np.clip(x, -before, after)
    return f + x * (2.0 * g + curv * x)


def _prune_level(best: Any, f: Any) -> Any:
    """A piece whose lower bound passes this is skipped: the best ``f`` found, with slack
    for the rounding of the bound (relative to the best and to the centre's ``f``)."""
    return best * (1.0 + 1e-9) + 1e-12 * f


def _halves(beta: list[float]) -> tuple[list[float], list[float]]:
    """Bernstein coefficients of the two halves (de Casteljau at 1/2)."""
    left, right = [beta[0]], [beta[-1]]
    row = beta
    while len(row) > 1:
        row = [0.5 * (x + y) for x, y in itertools.pairwise(row)]
        left.append(row[0])
        right.append(row[-1])
    return left, right[::-1]


def _better(
    best: tuple[float, int, float], new: tuple[float, int, float]
) -> tuple[float, int, float]:
    """The smaller ``f``; on a tie a segment end (an exact knot rather than a parameter
    whose point rounds onto it, as beside a stop), then the earlier ``(segment, u)``."""
    if new[0] != best[0]:
        return new if new[0] < best[0] else best
    key_new = (new[2] not in (0.0, 1.0), new[1], new[2])
    key_best = (best[2] not in (0.0, 1.0), best[1], best[2])
    return new if key_new < key_best else best


def _fg_rows(coef: FloatArray, u: FloatArray, q: FloatArray) -> tuple[FloatArray, ...]:
    """:func:`fg_fn` on rows: ``coef`` ``(m, k1, dim)``, ``u`` ``(m,)``, ``q`` ``(m, dim)``.

    The same Horner steps, with the first (whose derivative terms are still zero) done
    by hand: a quarter fewer passes over the rows."""
    deg = coef.shape[1] - 1
    f = np.zeros(u.shape)
    g = np.zeros(u.shape)
    gp = np.zeros(u.shape)
    for d in range(coef.shape[2]):
        v = coef[:, deg, d]  # after the first step: P' so far, P'' / 2 zero
        p = v * u + coef[:, deg - 1, d]
        acc: Any = 0.0
        for k in range(deg - 2, -1, -1):
            acc = acc * u + v
            v = v * u + p
            p = p * u + coef[:, k, d]
        e = p - q[:, d]
        f += e * e
        g += e * v
        gp += v * v + 2.0 * e * acc
    return f, g, gp


def _convex_rows(
    coef: FloatArray,
    a: FloatArray,
    b: FloatArray,
    q: FloatArray,
    start: tuple[FloatArray, FloatArray, FloatArray, FloatArray],
) -> tuple[FloatArray, FloatArray]:
    """:meth:`ClosestIndex._convex` on rows from ``start`` = ``(u, f, g, g')`` at their
    middles: the end on the side ``g`` points to is tested (the minimum is there when
    ``g`` does not change sign on that half), then Newton on the shrinking set of rows
    that have not converged."""
    u, f, g, gp = (np.array(x, dtype=float) for x in start)
    left = g > 0.0
    end = np.where(left, a, b)
    fe, ge, _ = _fg_rows(coef, end, q)
    at_end = (g != 0.0) & np.where(left, ge >= 0.0, ge <= 0.0)
    u[at_end], f[at_end] = end[at_end], fe[at_end]
    pos = np.flatnonzero(~at_end & (g != 0.0))
    lo, hi = np.where(left, a, u)[pos], np.where(left, u, b)[pos]
    x, g, gp = u[pos], g[pos], gp[pos]
    ca, qa = coef.take(pos, axis=0), q.take(pos, axis=0)
    prev = np.zeros(pos.size)
    for _ in range(MAX_ITER):
        if not pos.size:
            break
        hi = np.where(g > 0.0, x, hi)
        lo = np.where(g < 0.0, x, lo)
        with np.errstate(divide="ignore", invalid="ignore"):
            nxt = x - g / gp
        newton = (lo < nxt) & (nxt < hi)
        nxt = np.where(newton, nxt, 0.5 * (lo + hi))
        live = np.flatnonzero((g != 0.0) & (nxt != x))
        step = (nxt - x)[live]
        pos, x, lo, hi, ca, qa = (
            pos[live],
            nxt[live],
            lo[live],
            hi[live],
            ca.take(live, axis=0),
            qa.take(live, axis=0),
        )
        fx, g, gp = _fg_rows(ca, x, qa)
        u[pos], f[pos] = x, fx
        going = np.flatnonzero(~_converged_rows(step, prev[live], x))
        prev = np.where(newton[live], step, 0.0)[going]
        pos, x, lo, hi, ca, qa = (
            pos[going],
            x[going],
            lo[going],
            hi[going],
            ca.take(going, axis=0),
            qa.take(going, axis=0),
        )
        g, gp = g[going], gp[going]
    for end in (a, b):  # as in ClosestIndex._convex: a stop at an end
        close = np.flatnonzero(np.abs(u - end) <= SNAP * (b - a))
        if close.size:
            fe = _fg_rows(coef.take(close, axis=0), end[close], q.take(close, axis=0))[0]
            take = fe <= f[close]
            u[close[take]], f[close[take]] = end[close[take]], fe[take]
    return u, f
