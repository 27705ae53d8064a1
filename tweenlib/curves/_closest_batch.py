"""Closest points of many queries at once, on arrays (internal; the batch path).

The method of :mod:`tweenlib.curves._closest` (its docstring states it) on arrays of
(query, piece) pairs, a block of queries at a time: candidate pieces from the grid's cells
(:mod:`tweenlib.curves._closest_grid`) or from the segments near each query, pruned by
circle and capsule, then the convex, concave and halving cases with Newton's steps on the
rows still going. Pieces still neither convex nor concave after ``VECTOR_HALVINGS``
halvings go to the scalar halving (the ``fallback`` the index passes in).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from tweenlib.curves._closest_grid import IntArray, PieceGrid
from tweenlib.curves._closest_pieces import (
    MAX_ITER,
    NEWTON_TOL,
    PIECES,
    SNAP,
    Pieces,
    parabola_bound,
    prune_level,
)
from tweenlib.typing import FloatArray

__all__ = ["BLOCK", "VECTOR_HALVINGS", "Fallback", "closest_batch"]

#: Queries a block (measured: 4096 costs two thirds of 1024 a query, 10000 more again).
BLOCK = 4096
#: Halvings made on arrays before the scalar halving takes what is left.
VECTOR_HALVINGS = 8

#: The scalar halving of one piece: ``(q, segment, a, h, beta, speed) -> (f, segment, u)``.
Fallback = Callable[
    [tuple[float, ...], int, float, float, list[float], float], tuple[float, int, float]
]


def closest_batch(
    pieces: Pieces, Q: FloatArray, grid: PieceGrid | None, fallback: Fallback
) -> tuple[Any, FloatArray, FloatArray]:
    """``(segments, u, distances)`` for query rows ``Q`` ``(m, dim)``; candidates from
    ``grid`` where it covers a query (2-D), else from the segments."""
    m = Q.shape[0]
    seg_out = np.zeros(m, dtype=np.intp)
    u_out, d_out = np.zeros(m), np.zeros(m)
    for start in range(0, m, BLOCK):
        s, u, d = _block(pieces, Q[start : start + BLOCK], grid, fallback)
        seg_out[start : start + BLOCK], u_out[start : start + BLOCK] = s, u
        d_out[start : start + BLOCK] = d
    return seg_out, u_out, d_out


def _pairs(pieces: Pieces, Q: FloatArray, grid: PieceGrid | None) -> tuple[Any, Any]:
    """``(query, piece)`` candidate pairs, one run of pairs a query: from the grid's
    cells where it covers a query, else from the segments near it."""
    if grid is None:
        return _segment_pairs(pieces, Q, np.arange(Q.shape[0]))
    inside = grid.inside(Q)
    if inside.all():
        return grid.pairs(Q)
    rows_in, rows_out = np.flatnonzero(inside), np.flatnonzero(~inside)
    qi, pk = grid.pairs(Q.take(rows_in, axis=0))
    qo, po = _segment_pairs(pieces, Q, rows_out)
    return np.concatenate([rows_in[qi], qo]), np.concatenate([pk, po])


def _segment_pairs(pieces: Pieces, Q: FloatArray, rows: Any) -> tuple[Any, Any]:
    """The pieces of the segments whose circles come within the nearest segment centre
    (a curve point: an upper bound) of each of ``Q[rows]``."""
    S, RS = pieces.seg_centres, pieces.seg_radii
    origin = S.mean(axis=0)  # centred: the squared-distance expansion cancels less
    Qc, Sc = Q.take(rows, axis=0) - origin, S - origin
    d2 = (Qc * Qc).sum(axis=1)[:, None] + (Sc * Sc).sum(axis=1)[None, :] - 2.0 * (Qc @ Sc.T)
    d = np.sqrt(np.maximum(d2, 0.0))
    # the expansion rounds by up to ~sqrt(eps)·size near d = 0: prune with slack
    slack = 1e-6 * (float(np.abs(Sc).max()) + float(RS.max()) + 1e-300)
    qi, si = np.nonzero(d - RS[None, :] <= (d.min(axis=1) + slack)[:, None])
    pk = (si[:, None] * PIECES + np.arange(PIECES)[None, :]).ravel()
    return rows[np.repeat(qi, PIECES)], pk


def _block(
    pieces: Pieces, Q: FloatArray, grid: PieceGrid | None, fallback: Fallback
) -> tuple[Any, FloatArray, FloatArray]:
    poly, C, R = pieces.poly, pieces.centres, pieces.radii
    # 1. Candidate pieces, pruned by their circles with exact differences.
    qi, pk = _pairs(pieces, Q, grid)
    q = Q.take(qi, axis=0)
    e = q - C.take(pk, axis=0)
    dist = np.sqrt(np.einsum("pd,pd->p", e, e))
    new_query = np.r_[True, qi[1:] != qi[:-1]]  # one run a query
    ub = np.minimum.reduceat(dist, np.flatnonzero(new_query))[np.cumsum(new_query) - 1]
    keep = np.flatnonzero(dist - R[pk] <= ub * (1.0 + 1e-12))
    qi, pk, q, e, ub = qi[keep], pk[keep], q.take(keep, axis=0), e.take(keep, axis=0), ub[keep]
    start, chord, inv, fat = (x.take(pk, axis=0) for x in pieces.caps)  # the capsules
    w = e - start
    t = np.clip(np.einsum("pd,pd->p", w, chord) * inv, 0.0, 1.0)
    w -= t[:, None] * chord
    # (and always the piece whose centre gave the upper bound, as the scalar path always
    # visits its first: on a curve ~1e-160 long the squares underflow and `fat` with them)
    keep = np.flatnonzero(
        (np.sqrt(np.einsum("pd,pd->p", w, w)) - fat <= ub * (1.0 + 1e-12)) | (dist[keep] == ub)
    )
    qi, pk, q, e = qi[keep], pk[keep], q.take(keep, axis=0), e.take(keep, axis=0)
    seg_all, a_all = pieces.seg, pieces.start
    seg, a = seg_all[pk], a_all[pk]
    h = np.full(seg.size, 1.0 / PIECES)
    beta = pieces.alpha.take(pk, axis=0) - np.einsum("pjd,pd->pj", pieces.pi.take(pk, axis=0), e)
    coef_all = poly.coefs[0]
    speeds = pieces.speed  # |dP/dw| bound of each piece, w over the whole piece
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
            bound = parabola_bound(fm, gm, curv, 0.5 * h[rows])
            go = np.flatnonzero(~(bound > prune_level(best[qi[rows]], fm)))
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
        qi, seg, q, pk, a, h, beta = (x.take(near, axis=0) for x in (qi, seg, q, pk, a, h, beta))
        if not qi.size:
            break
    else:  # still neither convex nor concave: the scalar halving takes them
        for k in range(qi.size):
            speed = float(speeds[pk[k]]) * float(h[k]) * PIECES  # |dP/dw| bound
            solved = fallback(
                tuple(q[k].tolist()),
                int(seg[k]),
                float(a[k]),
                float(h[k]),
                beta[k].tolist(),
                speed,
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
    diff = _offsets_rows(poly.coefs[0].take(seg, axis=0), u, Q)
    at_end = u == 1.0  # (the exact end point, as the scalar path)
    if at_end.any():
        diff[at_end] = poly.ends[seg[at_end]] - Q[at_end]
    return seg, u, _columns(np.hypot, diff) if Q.shape[1] > 1 else np.abs(diff[:, 0])


def _offsets_rows(coef: FloatArray, u: FloatArray, q: FloatArray) -> FloatArray:
    """``P(u) − q`` on rows (``coef`` ``(m, k1, dim)``), ``c₀ − q`` first: the ``e`` of
    :func:`_fg_rows`, by the same Horner steps (``(m, dim)``)."""
    out = coef[:, 0, :] - q
    if coef.shape[1] > 1:
        p = coef[:, -1, :].copy()
        for k in range(coef.shape[1] - 2, 0, -1):
            p *= u[:, None]
            p += coef[:, k, :]
        p *= u[:, None]
        out += p
    return out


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


def _converged_rows(step: FloatArray, prev: FloatArray, u: FloatArray) -> Any:
    """Newton has converged: the step, or the next one it predicts (quadratic
    convergence: ``|step|³ / prev²`` from the last two Newton steps; ``prev = 0`` when
    the last was not one), is below rounding at ``u`` (the scalar path has it inline)."""
    tol = NEWTON_TOL * np.maximum(1.0, np.abs(u))
    return (np.abs(step) <= tol) | ((prev != 0.0) & (np.abs(step) ** 3 <= tol * prev * prev))


def _rows_of(
    keep: IntArray,
    pos: IntArray,
    x: FloatArray,
    lo: FloatArray,
    hi: FloatArray,
    coef: FloatArray,
    q: FloatArray,
) -> tuple[Any, ...]:
    """The Newton state of the rows ``keep`` only (``take`` for the 2-D blocks: several
    times cheaper than fancy indexing of ``(m, k)`` rows here)."""
    return pos[keep], x[keep], lo[keep], hi[keep], coef.take(keep, axis=0), q.take(keep, axis=0)


def _fg_rows(coef: FloatArray, u: FloatArray, q: FloatArray) -> tuple[FloatArray, ...]:
    """:func:`~tweenlib.curves._closest.fg_fn` on rows: ``coef`` ``(m, k1, dim)``, ``u``
    ``(m,)``, ``q`` ``(m, dim)``.

    The same Horner steps, with the first (whose derivative terms are still zero) done
    by hand: a quarter fewer passes over the rows."""
    deg = coef.shape[1] - 1
    f = np.zeros(u.shape)
    g = np.zeros(u.shape)
    gp = np.zeros(u.shape)
    for d in range(coef.shape[2]):
        near = coef[:, 0, d] - q[:, d]  # c₀ − q first, as fg_fn
        acc: Any = 0.0
        if deg == 0:
            e, v = near, np.zeros(u.shape)
        else:
            v = coef[:, deg, d]  # after the first step: P' so far, P'' / 2 zero
            p = v * u + (near if deg == 1 else coef[:, deg - 1, d])
            for k in range(deg - 2, -1, -1):
                acc = acc * u + v
                v = v * u + p
                p = p * u + (coef[:, k, d] if k else near)
            e = p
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
    """The scalar path's Newton (``_closest._convex``) on rows from ``start`` =
    ``(u, f, g, g')`` at their middles: the end on the side ``g`` points to is tested (the
    minimum is there when ``g`` does not change sign on that half), then Newton on the
    shrinking set of rows that have not converged."""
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
        pos, x, lo, hi, ca, qa = _rows_of(live, pos, nxt, lo, hi, ca, qa)
        fx, g, gp = _fg_rows(ca, x, qa)
        u[pos], f[pos] = x, fx
        going = np.flatnonzero(~_converged_rows(step, prev[live], x))
        prev = np.where(newton[live], step, 0.0)[going]
        pos, x, lo, hi, ca, qa = _rows_of(going, pos, x, lo, hi, ca, qa)
        g, gp = g[going], gp[going]
    for end in (a, b):  # as in the scalar path's _convex: a stop at an end
        close = np.flatnonzero(np.abs(u - end) <= SNAP * (b - a))
        if close.size:
            fe = _fg_rows(coef.take(close, axis=0), end[close], q.take(close, axis=0))[0]
            take = fe <= f[close]
            u[close[take]], f[close[take]] = end[close[take]], fe[take]
    return u, f
