"""Intersections of 2-D curves and splines: with each other, with themselves, with lines,
segments and circles. Called through the curve methods (``intersections``,
``self_intersections``, ``intersect_line``, ``intersect_segment``, ``intersect_circle``).

Parameters are global: ``t`` in [0, 1] for a Curve, ``spline_t`` in [0, n] for a Spline.

**Curve–curve** (Sederberg & Nishita, "Curve intersection using Bézier clipping", CAD 22,
1990, use the same two facts: a Bezier piece lies in the convex hull of its control points,
and de Casteljau cut.halves a piece exactly):

1. each segment becomes Bezier control points; pairs of pieces whose control boxes overlap
   and whose "fat lines" (the band round a piece's chord that holds its control points)
   meet are halved, all at once as arrays, until both pieces of a pair are flat: every
   control point within ``FLAT_RTOL × size`` of its chord, or, where the pieces' tangent
   cones are apart (then they cross at most once), within ``COARSE ×`` the chord's length;
2. the chords of each flat pair give a seed (their crossing, or the midpoints where they
   are parallel);
3. Newton on ``F(s, t) = A(s) − B(t) = 0`` (Jacobian ``[A'(s), −B'(t)]``) polishes a
   crossing to rounding level. At a tangency that Jacobian is singular and Newton on F
   only reaches √eps in the parameters, so where the tangents are (nearly) parallel, or F
   fails, Newton runs on the touching system

       g1 = (A(s) − B(t)) · B'(t) = 0      (A(s)'s foot point on B is B(t))
       g2 = A'(s) × B'(t) = 0               (the tangents are parallel)

   whose Jacobian ``[[A'·B', (A − B)·B'' − |B'|²], [A''×B', A'×B'']]`` is regular at a
   tangency of curves with different curvatures, so it converges quadratically; the
   point counts as a touch when ``|A − B| <= TOUCH_RTOL × size`` there (plus the
   rounding of the coordinates, 64 eps × their magnitude: the same slack every test of
   "these points meet" gets);
4. solutions closer than ``SAME_T`` in both parameters are one.

Two planar polynomial curves of degrees m and n that share no stretch meet at most m·n
times (Bézout); more solutions than that for a pair of segments, or a pile of flat pairs,
means the curves run along each other, which is refused (ValueError), not enumerated.

**Self-intersections**: each segment is cut at the interior extremes of x and y (roots of
the derivative of each coordinate), so every piece is monotone in both and cannot cross
itself; then the pieces are intersected pairwise as above, dropping the trivial solutions
``s = t`` where neighbouring pieces meet.

**Line, segment, circle**: per segment the polynomial ``f(u) = d̂ × (P(u) − p)`` (the
signed distance to the line through p along d̂) or ``g(u) = |P(u) − c|² − r²``; its roots
on [0, 1] are crossings, and the roots of its derivative where ``|f|`` is within the touch
tolerance are tangencies (a double root, which a root finder may report twice or not at
all, is found as a simple root of the derivative). The line parameter is
``s = (P − p)·d / |d|²`` (the point is ``p + s·d``; a segment keeps ``s`` in [0, 1]); the
circle parameter is the angle ``atan2(y − c_y, x − c_x)`` in (−π, π].

>>> from tweenlib.curves import LinearBezier
>>> LinearBezier((0, 0), (2, 2)).intersections(LinearBezier((0, 2), (2, 0)))
[(0.5, 0.5)]
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from tweenlib.curves import _subdivide as cut
from tweenlib.curves._poly import bezier_from_power
from tweenlib.curves.geometry import roots_unit
from tweenlib.curves.intersect_lines import SAME_T, Path, Point, curve_line, tolerance
from tweenlib.typing import FloatArray

__all__ = ["REFINE", "TRIVIAL_T", "check_planar", "curve_curve", "self_crossings"]

#: A self-intersection needs its two parameters at least TRIVIAL_T apart (closer ones are
#: where neighbouring pieces meet).
TRIVIAL_T = 1e-6
#: Flatness factor of each re-subdivision of a seed that did not polish.
REFINE = 1e-3
NEWTON_STEPS = 40


def check_planar(name: str, path: Path) -> None:
    """Raise unless ``path`` is 2-D (space curves generically never meet: not offered)."""
    if path.dim != 2:
        raise ValueError(f"{name} must be a 2-D curve for intersections, got a {path.dim}-D one")


class _Track:
    """One path as the solver sees it: Bezier pieces, parameter range, wrapping, size."""

    def __init__(self, path: Path, closed: bool) -> None:
        coef = np.array(path.coefficients, dtype=np.float64)
        n = coef.shape[0]
        ctrl = bezier_from_power(coef)
        ctrl[:, 0] = coef[:, 0]  # exact ends, as the curve returns them
        for i in range(n):
            ctrl[i, -1] = path.evaluate(float(i + 1))
        self.path, self.n, self.closed, self.ctrl = path, n, closed, ctrl
        self.deg = coef.shape[1] - 1
        flat = ctrl.reshape(-1, 2)
        self.size = max(float(np.ptp(flat, axis=0).max()), 1e-300)
        #: a gap this small is a meeting: the touch tolerance and the rounding of points
        self.tol = tolerance(self.size, float(np.abs(flat).max()))

    def clamp(self, t: float) -> float:
        """``t`` wrapped (closed) or clipped to [0, n] (open)."""
        if self.closed:
            return float(t % self.n)
        return min(max(t, 0.0), float(self.n))

    def near(self, t: float, interval: FloatArray) -> bool:
        """Whether ``t`` is within one interval width of ``interval`` (a seed's piece)."""
        lo, hi = interval.tolist()
        w = max(hi - lo, 1e-9)
        shifts = (-self.n, 0, self.n) if self.closed else (0,)
        return any(lo - w <= t + k <= hi + w for k in shifts)

    def gap(self, s: float, t: float) -> float:
        """Parameter distance, the short way round for closed paths."""
        d = abs(s - t)
        return min(d, self.n - d) if self.closed else d


# -- Newton polishing ----------------------------------------------------------------------


def _cross(a: Point, b: Point) -> float:
    return a[0] * b[1] - a[1] * b[0]


def _dot(a: Point, b: Point) -> float:
    return a[0] * b[0] + a[1] * b[1]


def _newton_crossing(a: _Track, b: _Track, s: float, t: float) -> tuple[float, float] | None:
    """Newton on A(s) − B(t) = 0 from (s, t), steps halved while they do not reduce
    |A − B| (a cubic in s overshoots from far seeds); None if it does not converge."""
    A, B = a.path, b.path
    pa, pb = A.evaluate(s), B.evaluate(t)
    fx, fy = pa[0] - pb[0], pa[1] - pb[1]
    for _ in range(NEWTON_STEPS):
        if fx == 0.0 and fy == 0.0:
            return s, t
        va, vb = A.velocity(s), B.velocity(t)
        det = vb[0] * va[1] - va[0] * vb[1]
        if det == 0.0:  # a stop (zero speed) or parallel tangents: keep a meeting point
            break
        ds = (fx * vb[1] - vb[0] * fy) / det
        dt = (va[1] * fx - va[0] * fy) / det
        size2 = fx * fx + fy * fy
        for _ in range(30):
            s2, t2 = a.clamp(s + ds), b.clamp(t + dt)
            pa, pb = A.evaluate(s2), B.evaluate(t2)
            gx, gy = pa[0] - pb[0], pa[1] - pb[1]
            if gx * gx + gy * gy <= size2:
                break
            ds, dt = 0.5 * ds, 0.5 * dt
        else:
            return None
        moved = max(abs(s2 - s), abs(t2 - t))
        s, t, fx, fy = s2, t2, gx, gy
        if moved <= 4e-16 * max(1.0, abs(s), abs(t)):
            break
    return (s, t) if math.hypot(fx, fy) <= max(a.tol, b.tol) else None


def _newton_touch(a: _Track, b: _Track, s: float, t: float) -> tuple[float, float] | None:
    """Newton on the touching system (g1, g2) of the module docstring; None if it fails."""
    A, B = a.path, b.path
    last = math.inf
    for _ in range(NEWTON_STEPS):
        pa, pb = A.evaluate(s), B.evaluate(t)
        va, vb = A.velocity(s), B.velocity(t)
        aa, ab = A.acceleration(s), B.acceleration(t)
        f = (pa[0] - pb[0], pa[1] - pb[1])
        g1, g2 = _dot(f, vb), _cross(va, vb)
        j11, j12 = _dot(va, vb), _dot(f, ab) - _dot(vb, vb)
        j21, j22 = _cross(aa, vb), _cross(va, ab)
        det = j11 * j22 - j12 * j21
        if det == 0.0 or not math.isfinite(det):
            return None
        ds = (g1 * j22 - j12 * g2) / det
        dt = (j11 * g2 - j21 * g1) / det
        s, t = a.clamp(s - ds), b.clamp(t - dt)
        step = max(abs(ds), abs(dt))
        if step <= 4e-16 * max(1.0, abs(s), abs(t)) or 1e-9 > step >= last:
            return s, t  # converged, or down to the rounding noise of g (steps stop shrinking)
        last = step
    return None


def _polish(a: _Track, b: _Track, s: float, t: float) -> tuple[float, float] | None:
    """The crossing or touching point near the seed (s, t), or None.

    The touching system only refines: it may slide to another point where the tangents
    are parallel (on one curve, every point is one), so a crossing Newton found stands
    unless the touch is within 1e-6 of it.
    """
    hit = _newton_crossing(a, b, s, t)
    if hit is not None:
        va, vb = a.path.velocity(hit[0]), b.path.velocity(hit[1])
        norm = math.hypot(*va) * math.hypot(*vb)
        if norm > 0.0 and abs(_cross(va, vb)) > 1e-3 * norm:
            return hit  # a clean crossing: F's Jacobian is well conditioned
    touch = _newton_touch(a, b, *(hit or (s, t)))
    if touch is None or math.dist(a.path.evaluate(touch[0]), b.path.evaluate(touch[1])) > max(
        a.tol, b.tol
    ):
        return hit
    if hit is not None and (a.gap(touch[0], hit[0]) > 1e-6 or b.gap(touch[1], hit[1]) > 1e-6):
        return hit
    return touch


# -- the public entry points -----------------------------------------------------------------


def _boxes(ctrl: FloatArray) -> tuple[FloatArray, FloatArray]:
    return ctrl.min(axis=1), ctrl.max(axis=1)


def _solve(
    a: _Track,
    b: _Track,
    A: FloatArray,
    ia: FloatArray,
    B: FloatArray,
    ib: FloatArray,
    trivial: Callable[[float, float], bool] | None = None,
) -> list[tuple[float, float]]:
    """Pieces A (intervals ia) against pieces B (ib), all pairs: seeds, polished.

    A seed whose polishing fails, lands on a ``trivial`` solution or far from its pair
    (Newton may slide to another branch of a curve folding back on itself) has its pair
    subdivided again with a ``REFINE`` times finer flatness (at most twice): a loop or a
    pair of crossings smaller than the flatness shares one coarse seed.
    """
    size, slack = max(a.size, b.size), max(a.tol, b.tol)
    (alo, ahi), (blo, bhi) = _boxes(A), _boxes(B)
    near = np.all(
        (alo[:, None] <= bhi[None] + slack) & (blo[None] <= ahi[:, None] + slack), axis=2
    )
    pa, pb = np.nonzero(near)
    out: list[tuple[float, float]] = []
    try:
        work = [
            (seed, 0)
            for seed in cut.seeds(A[pa], B[pb], ia[pa], ib[pb], cut.FLAT_RTOL * size, slack)
        ]
        while work:
            (s, t, pA, pB, iA, iB), depth = work.pop()
            hit = _polish(a, b, s, t)
            if (
                hit is not None
                and not (trivial and trivial(*hit))
                and (a.near(hit[0], iA) and b.near(hit[1], iB))
            ):
                out.append(hit)
            elif depth < 2:
                ftol = cut.FLAT_RTOL * size * REFINE ** (depth + 1)
                finer = cut.seeds(pA[None], pB[None], iA[None], iB[None], ftol, slack)
                work += [(seed, depth + 1) for seed in finer]
    except cut.OverlapError:
        raise ValueError(_OVERLAP) from None
    return out


_OVERLAP = "the curves overlap along a stretch: their intersections are not isolated points"


def _unique(hits: list[tuple[float, float]], a: _Track, b: _Track) -> list[tuple[float, float]]:
    hits.sort()
    out: list[tuple[float, float]] = []
    for s, t in hits:
        if any(a.gap(s, p) <= SAME_T and b.gap(t, q) <= SAME_T for p, q in out):
            continue
        out.append((s, t))
    if a.closed:  # the start and the closing end are one point: report 0, never n
        out = [(0.0 if s == a.n else s, t) for s, t in out]
    if b.closed:
        out = [(s, 0.0 if t == b.n else t) for s, t in out]
    return sorted(out)


def _intervals(n: int) -> FloatArray:
    i = np.arange(n, dtype=np.float64)
    return np.column_stack([i, i + 1.0])


def _end_hits(a: _Track, b: _Track) -> list[tuple[float, float]]:
    """Ends of one open path lying on the other (within the touch tolerance).

    Newton cannot settle there when the paths continue each other smoothly (one algebraic
    curve, split in two): both Jacobians are singular. Candidates instead: where the other
    path crosses the normal line through the end point, kept when they are the end point.
    """
    tol = max(a.tol, b.tol)
    out = []
    for one, other, flip in ((a, b, False), (b, a, True)):
        if one.closed:
            continue
        for end in (0.0, float(one.n)):
            e = one.path.evaluate(end)
            tx, ty = _tangent(one.path, end)
            for t, _ in curve_line(other.path, other.closed, e, (-ty, tx)):
                if math.dist(other.path.evaluate(t), e) <= tol:
                    out.append((t, end) if flip else (end, t))
    return out


def curve_curve(
    a_path: Path, a_closed: bool, b_path: Path, b_closed: bool
) -> list[tuple[float, float]]:
    """Sorted ``(t_a, t_b)`` pairs where two 2-D paths cross or touch."""
    a, b = _Track(a_path, a_closed), _Track(b_path, b_closed)
    found = _solve(a, b, a.ctrl, _intervals(a.n), b.ctrl, _intervals(b.n))
    hits = _unique(_end_hits(a, b) + found, a, b)
    if len(hits) > a.n * b.n * a.deg * b.deg:  # more than Bézout allows: a shared stretch
        raise ValueError(_OVERLAP)
    return hits


def _monotone_pieces(track: _Track) -> tuple[FloatArray, FloatArray]:
    """Pieces monotone in x and y (cut at interior extremes) and their intervals."""
    pieces, spans = [], []
    coef = np.array(track.path.coefficients)
    k = np.arange(1, coef.shape[1], dtype=np.float64)
    for i in range(track.n):
        cuts = sorted(
            {u for d in range(2) for u in roots_unit((coef[i, 1:, d] * k).tolist())} - {0.0, 1.0}
        )
        rest, lo = track.ctrl[i], 0.0
        for u in [*cuts, 1.0]:
            if u < 1.0:
                w = (u - lo) / (1.0 - lo)
                left, rest = cut.split_at(rest, w)
                pieces.append(left)
            else:
                pieces.append(rest)
            spans.append((i + lo, i + u))
            lo = u
    return np.array(pieces), np.array(spans, dtype=np.float64)


def self_crossings(path: Path, closed: bool) -> list[tuple[float, float]]:
    """Sorted ``(t1, t2)``, ``t1 < t2``, where a 2-D path crosses or touches itself."""
    a = _Track(path, closed)
    P, iv = _monotone_pieces(a)
    m = P.shape[0]
    hits: list[tuple[float, float]] = []

    def same(s: float, t: float) -> bool:
        """Where neighbouring pieces meet: close parameters, or a stretch between them too
        small to be a loop (round a cusp, points apart in t are one point in space)."""
        if a.gap(s, t) <= TRIVIAL_T:
            return True
        lo, hi = min(s, t), max(s, t)
        mid = 0.5 * (lo + hi) if not closed or hi - lo <= 0.5 * a.n else 0.5 * (hi + lo + a.n)
        return math.dist(path.evaluate(s), path.evaluate(a.clamp(mid))) <= cut.FLAT_RTOL * a.size

    for p in range(m - 1):  # piece p against every later piece
        for s, t in _solve(a, a, P[p : p + 1], iv[p : p + 1], P[p + 1 :], iv[p + 1 :], same):
            hits.append((min(s, t), max(s, t)))
    if not closed:
        hits += _ends_on_path(a, same)
    out = _unique(hits, a, a)
    return sorted((min(s, t), max(s, t)) for s, t in out)


def _ends_on_path(a: _Track, same: Callable[[float, float], bool]) -> list[tuple[float, float]]:
    """An open path's end lying on the path elsewhere (Newton stalls on the boundary).

    Candidates: where the path crosses the normal line through the end point; those
    within the tolerance of the end point, away from the end itself, are meetings.
    """
    out = []
    for end in (0.0, float(a.n)):
        e = a.path.evaluate(end)
        tx, ty = _tangent(a.path, end)
        for t, _ in curve_line(a.path, False, e, (-ty, tx)):
            if not same(end, t) and math.dist(a.path.evaluate(t), e) <= a.tol:
                out.append((min(end, t), max(end, t)))
    return out


def _tangent(path: Path, t: float) -> Point:
    v: Point = path.tangent(t)
    return v if any(v) else (1.0, 0.0)
