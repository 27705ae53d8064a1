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

Rounding: ``P(u) − q`` is evaluated as ``(c₀ − q) + u·(c₁ + u·(…))``, the constant
term (the segment's first point) differenced with the query before the rest of the Horner
sum is added. A query near a curve far from the origin keeps the digits of its distance:
the sum rounds at the size of the curve's local terms, not at the offset's (evaluating
``P(u)`` first rounds it to the offset's ulp, so a change of ``u`` far below rounding could
move the distance by that ulp, and the two paths could disagree by it).

The scalar path is pure Python with generated, unrolled evaluators of ``(f, g, g')``, of
``f`` alone (Newton's last point: whether a step converges is known before its point is
evaluated) and of the ``β_j``. In 2-D its candidate pieces come from a grid over the
curve's box (built with numpy once the curve has answered ``GRID_AFTER`` scalar queries):
each cell lists the pieces that can hold the nearest point of a query anywhere in it,
nearest lower bound over the cell first, so a query walks the list without sorting it.
Outside the grid, before it, and in other dimensions they come from the segments' circles
(centre ``P(1/2)``, radius to the farthest control point), sorted for each query. Each
piece also has a capsule: the hull of its control points lies within ``fat`` of the chord
from the first to the last, so ``dist(q, chord) − fat`` is a second, tighter lower bound,
tested before a piece is visited. The batch path (:mod:`tweenlib.curves._closest_batch`)
runs the same tests and Newton steps on arrays of (query, piece) pairs, a block of queries
at a time, taking its candidates from the same grid once the curve has answered
``GRID_AFTER_BATCH`` batch queries. The pieces' data and the bounds both paths test are in
:mod:`tweenlib.curves._closest_pieces`, the grid in :mod:`tweenlib.curves._closest_grid`.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from functools import lru_cache
from typing import Any

import numpy as np

from tweenlib.curves._closest_batch import closest_batch
from tweenlib.curves._closest_grid import PieceGrid
from tweenlib.curves._closest_pieces import (
    MAX_DEPTH,
    MAX_ITER,
    NEWTON_TOL,
    PIECES,
    SNAP,
    Pieces,
    parabola_bound,
    point_list,
    prune_level,
)
from tweenlib.curves._poly import PiecewisePoly
from tweenlib.typing import FloatArray

__all__ = ["ClosestIndex", "fg_fn"]

#: Scalar queries answered without the grid before it is built (it costs about four
#: thousand grid-less queries' time on a 50-point spline, ~80 ms, and halves a query's
#: cost after: a curve asked a few times never builds it).
GRID_AFTER = 64
#: Batch queries answered without the grid before it is built (it costs about the time of
#: a batch of ten thousand; with it a batch costs half).
GRID_AFTER_BATCH = 16_384

#: A piece for the scalar prune: (centre, radius, index), the centre complex in 2-D.
PieceInfo = tuple[Any, float, int]
#: The width of a piece in its segment's parameter.
_WIDTH = 1.0 / PIECES
#: ``g'`` per unit of the piece's ``w`` to per unit of the segment's ``u``.
_CURV = float(PIECES * PIECES)
#: A generated evaluator: (flat coefficients, u, q) -> (f, g, g').
FgFn = Any
#: A generated evaluator: (flat coefficients, u, q) -> f.
FFn = Any
#: A generated evaluator: (piece row, e_0, ..., e_(dim−1)) -> the β_j.
BetaFn = Any


@lru_cache(maxsize=32)
def fg_fn(deg: int, dim: int) -> FgFn:
    """``(f, g, g')`` at ``u`` for one segment's flat power coefficients (the order
    :func:`~tweenlib.curves._poly.horner_fn` reads) and a point ``q``, pure Python.

    Horner with derivatives, unrolled: P, P' and P''/2 in one pass per coordinate (the
    steps of :func:`~tweenlib.curves._closest_batch._fg_rows`, whose values it gives).

    >>> fg_fn(3, 1)((1.0, -2.0, 0.5, 3.0), 0.5, (0.0,))  # P = 1 − 2u + u²/2 + 3u³
    (0.25, 0.375, 5.5625)

    >>> fg_fn(1, 1)((0.0, 2.0), 0.25, (1.0,))   # P = 2u, q = 1: f = 0.25, g = −1, g' = 4
    (0.25, -1.0, 4.0)
    """
    k1 = deg + 1
    lines = ["def _fg(c, u, q):"]
    f_terms, g_terms, gp_terms = [], [], []
    for d in range(dim):
        p, v, a = f"p{d}", f"v{d}", f"a{d}"
        top = d * k1 + deg
        near = f"(c[{d * k1}] - q[{d}])"  # c₀ − q first (module docstring, "Rounding")
        if deg == 0:
            lines += [f"    e{d} = {near}", f"    {v} = 0.0", f"    {a} = 0.0"]
        else:  # the first step by hand: its derivative terms are 0 (as in _fg_rows)
            lines.append(f"    {v} = c[{top}]")
            tail = near if deg == 1 else f"c[{top - 1}]"
            lines.append(f"    {'e' + str(d) if deg == 1 else p} = {v} * u + {tail}")
        a_zero = True  # (then the next step's a = 0 * u + v is v)
        for k in range(deg - 2, -1, -1):
            lines.append(f"    {a} = {v}" if a_zero else f"    {a} = {a} * u + {v}")
            a_zero = False
            lines.append(f"    {v} = {v} * u + {p}")
            if k:
                lines.append(f"    {p} = {p} * u + c[{d * k1 + k}]")
            else:
                lines.append(f"    e{d} = {p} * u + {near}")
        if a_zero and deg > 0:
            lines.append(f"    {a} = 0.0")
        f_terms.append(f"e{d} * e{d}")
        g_terms.append(f"e{d} * {v}")
        gp_terms.append(f"{v} * {v} + 2.0 * e{d} * {a}")
    lines.append(
        f"    return ({' + '.join(f_terms)}, {' + '.join(g_terms)}, {' + '.join(gp_terms)})"
    )
    namespace: dict[str, Any] = {}
    exec("\n".join(lines) + "\n", namespace)  # trusted source: built above from integers
    return namespace["_fg"]


@lru_cache(maxsize=32)
def f_fn(deg: int, dim: int) -> FFn:
    """``f = |P(u) − q|²`` alone, pure Python: the ``f`` of :func:`fg_fn` bit for bit (the
    same Horner steps for ``P``) at a third of its work, for a point where ``g`` and
    ``g'`` are not needed (Newton's last, an end).

    >>> f_fn(3, 1)((1.0, -2.0, 0.5, 3.0), 0.5, (0.0,))  # fg_fn's example: the same f
    0.25
    >>> import random
    >>> rng = random.Random(7)
    >>> def case(deg, dim):
    ...     c = tuple(rng.uniform(-1e3, 1e3) for _ in range((deg + 1) * dim))
    ...     return c, rng.random(), tuple(rng.uniform(-1e3, 1e3) for _ in range(dim))
    >>> all(f_fn(deg, dim)(*x) == fg_fn(deg, dim)(*x)[0]
    ...     for deg in range(6) for dim in (1, 2, 3) for x in [case(deg, dim) for _ in range(50)])
    True
    """
    k1 = deg + 1
    lines = ["def _f(c, u, q):"]
    for d in range(dim):
        top = d * k1 + deg
        near = f"(c[{d * k1}] - q[{d}])"  # c₀ − q first, as in fg_fn
        if deg == 0:
            lines.append(f"    e{d} = {near}")
            continue
        lines.append(f"    p{d} = c[{top}]")
        lines += [f"    p{d} = p{d} * u + c[{d * k1 + k}]" for k in range(deg - 1, 0, -1)]
        lines.append(f"    e{d} = p{d} * u + {near}")
    lines.append(f"    return {' + '.join(f'e{d} * e{d}' for d in range(dim))}")
    namespace: dict[str, Any] = {}
    exec("\n".join(lines) + "\n", namespace)  # trusted source: built above from integers
    return namespace["_f"]


@lru_cache(maxsize=32)
def beta_fn(terms: int, dim: int) -> BetaFn:
    """The Bernstein coefficients ``β_j = α_j − e·π_j`` of ``g'`` on a piece, for a query
    at ``e = q − c`` from its centre, from the piece's row ``(α_0, π_0, α_1, π_1, ...)``
    (each ``π_j`` its ``dim`` coordinates), pure Python and unrolled (a comprehension
    costs twice this on the scalar path).

    >>> beta_fn(2, 2)((1.0, 0.5, 0.0, 2.0, 1.0, 1.0), 2.0, -1.0)  # 1 − 2·0.5, 2 − 2 + 1
    (0.0, 1.0)
    """
    width = dim + 1
    args = ", ".join(f"e{d}" for d in range(dim))
    terms_src = [
        f"r[{j * width}]" + "".join(f" - e{d} * r[{j * width + 1 + d}]" for d in range(dim))
        for j in range(terms)
    ]
    source = f"def _beta(r, {args}):\n    return ({', '.join(terms_src)},)\n"
    namespace: dict[str, Any] = {}
    exec(source, namespace)  # trusted source: built above from integers
    return namespace["_beta"]


class ClosestIndex:
    """The pieces of one piecewise polynomial (:class:`~._closest_pieces.Pieces`), their
    scalar-path copies as Python numbers, and the grid once built."""

    __slots__ = (
        "_asked",
        "_asked_batch",
        "_beta",
        "_chords",
        "_complex",
        "_f",
        "_fg",
        "_flat",
        "_grid",
        "_p",
        "_piece_info",
        "_rows",
        "_seg_pts",
        "_seg_r",
    )

    def __init__(self, poly: PiecewisePoly) -> None:
        p = self._p = Pieces(poly)
        dim = poly.dim
        self._complex = dim == 2
        start, chord, inv, fat = p.caps
        self._chords = (
            list(
                zip(
                    point_list(p.centres + start),
                    point_list(chord),
                    inv.tolist(),
                    fat.tolist(),
                    strict=True,
                )
            )
            if dim == 2
            else None
        )
        # the scalar path's copies: complex numbers in 2-D (one abs a distance), else tuples
        self._piece_info: list[PieceInfo] = list(
            zip(point_list(p.centres), p.radii.tolist(), range(p.centres.shape[0]), strict=True)
        )
        self._seg_pts = point_list(p.seg_centres)
        self._seg_r = p.seg_radii.tolist()
        self._asked = 0  # scalar queries before the grid is built
        self._grid: PieceGrid | None = None
        self._asked_batch = 0  # batch queries before the grid is built
        self._fg = fg_fn(poly.deg, dim)
        self._f = f_fn(poly.deg, dim)
        self._beta = beta_fn(p.alpha.shape[1], dim)
        self._flat = poly.flats[0]
        self._rows = list(
            zip(
                p.seg.tolist(),
                p.start.tolist(),
                p.centres.tolist(),
                # (α_j, π_j) a term, the row beta_fn reads
                list(
                    map(
                        tuple,
                        np.concatenate([p.alpha[:, :, None], p.pi], axis=2)
                        .reshape(p.alpha.shape[0], -1)
                        .tolist(),
                    )
                ),
                p.speed.tolist(),
                strict=True,
            )
        )

    # -- scalar ----------------------------------------------------------------------------
    def scalar(self, q: tuple[float, ...]) -> tuple[int, float, float]:
        """``(segment, u, distance)`` of the point nearest to ``q``; ties: earliest.

        Pure Python: the pieces listed for ``q``'s grid cell (2-D) or those of the segments
        near it, nearest lower bound first, until the bounds pass the best point found."""
        plane = self._complex
        # (lower bound, piece) nearest first: the loop below stops at the first bound past
        # the best point. A grid cell lists them so, bounded over the whole cell; else they
        # are the query's own, sorted here.
        cands = self._cell(q) if plane else None
        if plane:  # 2-D: centres as x + iy, distances by one abs
            x, y = q[0], q[1]
            z = complex(x, y)
            if cands is None:
                cands = sorted([(abs(z - c) - r, k) for c, r, k in self._near_segments(q)])
        else:
            cands = sorted([(math.dist(q, c) - r, k) for c, r, k in self._near_segments(q)])
        best = (math.inf, 0, 0.0)  # (f, segment, u)
        level = math.inf  # best[0] with the prune's slack
        chords, rows, piece, beta_of = self._chords, self._rows, self._piece, self._beta
        for low, k in cands:
            if low > 0.0 and low * low > level:
                break
            seg, a, c, terms, speed = rows[k]
            if plane:
                if level < math.inf:  # the capsule about the chord: the query's own bound
                    start, chord, inv, fat = chords[k]  # type: ignore[index]
                    w = z - start
                    t = (w.real * chord.real + w.imag * chord.imag) * inv
                    t = 0.0 if t < 0.0 else 1.0 if t > 1.0 else t  # (min/max calls cost more)
                    gap = abs(w - t * chord) - fat
                    if gap > 0.0 and gap * gap > level:
                        continue
                beta = beta_of(terms, x - c[0], y - c[1])
            else:
                beta = beta_of(terms, *[u - v for u, v in zip(q, c, strict=True)])
            best = piece(q, seg, a, _WIDTH, beta, speed, 0, best)
            level = best[0] * (1.0 + 1e-12)
        f, seg, u = best
        if 1e-280 < f < 1e280 and u != 1.0:  # from f where it neither underflows nor overflows
            return seg, u, math.sqrt(f)
        return seg, u, math.dist(self._p.poly.scalar(0, seg, u), q)  # (an end point: exact)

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

    def _cell(self, q: tuple[float, ...]) -> list[tuple[float, int]] | None:
        """``(lower bound, piece)`` listed for ``q``'s cell of the grid
        (:mod:`._closest_grid`, built at the ``GRID_AFTER``-th scalar query), nearest
        first, or None outside it (or before)."""
        if self._grid is None:  # built once the curve has been asked often enough
            self._asked += 1
            if self._asked < GRID_AFTER:
                return None
            self._grid = self._build_grid()
        return self._grid.cell(q)

    def build_grid(self) -> None:
        """Build the grid of candidate pieces now, rather than at the ``GRID_AFTER``-th
        scalar query (where the build, tens of milliseconds, would fall in some frame)."""
        if self._grid is None:
            self._grid = self._build_grid()

    def _build_grid(self) -> PieceGrid:
        p = self._p
        return PieceGrid(p.centres, p.radii, p.caps)

    def _piece(
        self,
        q: tuple[float, ...],
        seg: int,
        a: float,
        h: float,
        beta: Sequence[float],
        speed: float,
        depth: int,
        best: tuple[float, int, float],
    ) -> tuple[float, int, float]:
        """The best of ``best`` and the minimum over ``[a, a + h]`` of segment ``seg``:
        ``beta`` holds the Bernstein coefficients of ``g'`` there and ``speed`` bounds
        ``|dP/dw|`` in the units of the width (module docstring)."""
        fg, fv, flat = self._fg, self._f, self._flat[seg]
        b = a + h
        low = min(beta)
        if low > 0.0:  # convex: the centre, then Newton unless the parabola bound is past
            um = a + 0.5 * h
            f, g, gp = fg(flat, um, q)
            least = best[0]
            if f <= least:  # (_better inline where it is not a tie: the hot path)
                best = (f, seg, um) if f < least else _better(best, (f, seg, um))
                least = f  # (then the bound, at most f, cannot pass: not tested)
            elif parabola_bound(f, g, low * _CURV, 0.5 * h) > prune_level(least, f):
                return best
            f, u = _convex((fg, fv), flat, q, a, b, um, f, g, gp)
            if f <= least:
                best = (f, seg, u) if f < least else _better(best, (f, seg, u))
            return best
        if max(beta) < 0.0:  # concave: an end
            best = _better(best, (fv(flat, a, q), seg, a))
            return _better(best, (fv(flat, b, q), seg, b))
        # Near the evolute: halve, keeping the centre as a candidate and skipping a half
        # whose points are all farther than the best one (|P − P(mid)| <= speed / 2).
        mid = a + 0.5 * h
        fm = fv(flat, mid, q)
        best = _better(best, (fm, seg, mid))
        if depth == 0:  # the ends too: where g' vanishes at an end (a stop) halving
            for end in (a, b):  # approaches it only to 2^-depth
                best = _better(best, (fv(flat, end, q), seg, end))
        reach = 0.5 * speed
        if depth >= MAX_DEPTH or reach <= 1e-13 * math.sqrt(fm):
            return best
        left, right = _halves(beta)
        for start, half in ((a, left), (mid, right)):
            centre = fv(flat, start + 0.25 * h, q)
            gap = math.sqrt(centre) - 0.25 * speed
            if gap <= 0.0 or gap * gap <= best[0]:
                best = self._piece(q, seg, start, 0.5 * h, half, 0.5 * speed, depth + 1, best)
        return best

    # -- batch -----------------------------------------------------------------------------
    def batch(self, Q: FloatArray) -> tuple[Any, FloatArray, FloatArray]:
        """``(segments, u, distances)`` for query rows ``Q`` ``(m, dim)``
        (:mod:`tweenlib.curves._closest_batch`, with the grid once the curve has been
        asked ``GRID_AFTER_BATCH`` batch queries)."""
        if self._grid is None and self._complex:
            self._asked_batch += Q.shape[0]
            if self._asked_batch >= GRID_AFTER_BATCH:
                self._grid = self._build_grid()
        return closest_batch(self._p, Q, self._grid, self.solve_piece)

    def solve_piece(
        self,
        q: tuple[float, ...],
        seg: int,
        a: float,
        h: float,
        beta: Sequence[float],
        speed: float,
    ) -> tuple[float, int, float]:
        """``(f, segment, u)`` minimising ``f`` over ``[a, a + h]`` of segment ``seg`` alone,
        by the scalar path's halving (what the batch path leaves it)."""
        return self._piece(q, seg, a, h, beta, speed, 0, (math.inf, 0, 0.0))


def _convex(
    evaluators: tuple[FgFn, FFn],
    flat: tuple[float, ...],
    q: tuple[float, ...],
    a: float,
    b: float,
    u: float,
    f: float,
    g: float,
    gp: float,
) -> tuple[float, float]:
    """``(f, u)`` minimising ``f`` on ``[a, b]`` where ``g' > 0``: Newton from the
    middle on the bracket [a, b]; an end is evaluated only when a step would leave
    through it (``g`` increases, so ``g(a) >= 0`` or ``g(b) <= 0`` puts the minimum
    there), and a step that leaves the bracket ``g(lo) < 0 < g(hi)`` bisects;
    ``(u, f, g, g')`` are at the middle; ``evaluators`` = ``(fg, fv)`` evaluate them, or
    ``f`` alone, on ``flat`` (one segment's coefficients). Whether a step converges is
    known from it before its point is evaluated, so the last point costs ``f`` alone."""
    fg, fv = evaluators
    lo, hi = a, b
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
                        return fe, end
                    lo, hi = (end, hi) if end == a else (lo, end)
            nxt = 0.5 * (lo + hi)  # bisect when Newton leaves the bracket
        if nxt == u:
            break
        step = nxt - u
        u = nxt
        # :func:`_converged_rows` inline (u is in [0, 1], so its tolerance is constant)
        size = abs(step)
        if size <= NEWTON_TOL or (prev != 0.0 and size * size * size <= NEWTON_TOL * prev * prev):
            f = fv(flat, u, q)
            break
        f, g, gp = fg(flat, u, q)
        prev = step if newton else 0.0
    # At a stop (zero speed) g has a multiple root and rounds to 0 early: an end that
    # close is compared directly (one end at most: SNAP < 1/2).
    near = SNAP * (b - a)
    end = a if u - a <= near else b if b - u <= near else -1.0
    if end >= 0.0:
        fe = fv(flat, end, q)
        if fe <= f:
            return fe, end
    return f, u


def _halves(beta: Sequence[float]) -> tuple[list[float], list[float]]:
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
