"""Curves through measured points: least-squares B-splines and Schneider's Bezier fit.

**fit_bspline(points, degree=3, smoothing=0.0)** returns the clamped :class:`BSpline`
``C(u) = Σ N_{j,p}(u) c_j`` that minimises

    Σ_i |C(u_i) − p_i|²  +  smoothing · ∫_0^1 |C''(u)|² du

over its control points, where ``u_i`` are the chord-length parameters of the points
(``u_0 = 0``, ``u_i − u_{i−1} ∝ |p_i − p_{i−1}|``, ``u_{m−1} = 1``; Piegl & Tiller, *The
NURBS Book*, 2nd ed., eq. 9.5). The knots (the B-spline's ``knot_vector``, on [0, 1], ends
repeated ``degree + 1`` times) come from the parameters:

- ``smoothing == 0`` and ``n_ctrl`` the number of distinct points (the default): the
  averaged knots ``t_{j+p} = (u_j + … + u_{j+p−1}) / p`` (eq. 9.8): the spline interpolates
  every point;
- ``smoothing > 0`` by default: a knot at every interior parameter, the space in which the
  smoothing spline of Reinsch (1967) lives, so with ``interpolate_ends=False`` the cubic
  result is scipy's ``make_smoothing_spline(u, p, lam=smoothing)`` coordinate by coordinate
  (tested);
- a smaller ``n_ctrl``: the knots of eq. 9.69 (``d = m / (n − p)``, ``t_{p+j} = (1 − α)
  u_{i−1} + α u_i`` with ``i = ⌊j d⌋``, ``α = j d − i``), which put data in every span.

The penalty is integrated exactly: ``C''`` is a spline of degree ``p − 2`` whose control
points are second differences of the ``c_j`` (the derivative of a B-spline, eq. 3.8 of
Piegl & Tiller), and Gauss–Legendre with ``p − 1`` nodes per span integrates its square
exactly. ``interpolate_ends=True`` fixes ``c_0 = p_0`` and ``c_{n−1} = p_{m−1}`` (the clamped
spline then starts and ends on the first and last point) and solves for the rest.
Without smoothing the least-squares problem is determined when the parameters satisfy
the Schoenberg–Whitney condition for the knots (a distinct parameter inside each basis
function's support, in order), which both knot placements above ensure for distinct
parameters (``n_ctrl`` is capped at their number); the normal equations are then solved
directly (the B-spline basis is well conditioned: de Boor, *A Practical Guide to
Splines*, ch. XI).

**fit_bezier(points, max_error)** is Schneider's algorithm ("An algorithm for
automatically fitting digitized curves", *Graphics Gems*, 1990) for freehand strokes: fit
one cubic to the points by least squares for the lengths of its two end tangents (the
tangent directions fixed, estimated from the neighbouring points), with the points at
chord-length parameters; if some point is farther than ``max_error`` from the cubic at its
parameter, improve the parameters by a Newton step on ``(Q(u) − p)·Q'(u) = 0`` (up to
``NEWTON_ROUNDS`` times while the error is within ``4 × max_error``), else split at the
worst point with a shared tangent there and fit both halves. The pieces join with one
tangent direction and positive tangent lengths, so the result is G1. Every input point is
within ``max_error`` of its piece at its own parameter, so its distance to the curve is at
most ``max_error`` (a guarantee about the points, not the stroke between them). As in
Schneider's paper the end tangents are the directions of the first and last chord, so even
points sampled from one cubic come back as one cubic only to within that chord's angle.

>>> import math
>>> pts = [(math.cos(a), math.sin(a)) for a in [k * math.pi / 20 for k in range(21)]]
>>> s = fit_bezier(pts, 1e-2)                       # a half circle of radius 1
>>> s.n_segments, s(0.0), s(float(s.n_segments))
(3, (1.0, 0.0), (-1.0, 1.2246467991473532e-16))
"""

from __future__ import annotations

import numpy as np

from tweenlib._validate import non_negative, positive
from tweenlib.curves._deboor import basis_batch, check_degree
from tweenlib.curves._input import as_points
from tweenlib.curves.bezier import BezierSpline
from tweenlib.curves.bspline import BSpline
from tweenlib.typing import FloatArray, PointsLike

__all__ = ["NEWTON_ROUNDS", "fit_bezier", "fit_bspline"]

#: Reparameterisation rounds of Schneider's algorithm before a piece is split.
NEWTON_ROUNDS = 4
#: Tangent lengths past this many times the points' polyline length are not trusted: the
#: chord/3 heuristic instead (the piece's excursion is about 0.44 of its tangent lengths,
#: so a good fit never needs more).
MAX_TANGENT = 4.0


# --- parameters and knots -------------------------------------------------------------


def _chord_params(pts: FloatArray) -> FloatArray:
    """Chord-length parameters on [0, 1] (repeated points share a parameter)."""
    diff = pts[1:] - pts[:-1]
    big = float(np.abs(diff).max()) if diff.size else 0.0
    scale = big if big > 0.0 else 1.0  # scaled first: tiny steps must not underflow to 0
    steps = scale * np.sqrt(((diff / scale) ** 2).sum(axis=1))
    run = np.concatenate([[0.0], np.cumsum(steps)])
    if not run[-1] > 0.0:
        raise ValueError(f"points must not all coincide, got {len(pts)} copies of {pts[0]!r}")
    u: FloatArray = run / run[-1]  # x / x is exactly 1: repeated end points share u = 1
    return u


def _knots(u: FloatArray, n: int, p: int, smoothing: float) -> FloatArray:
    """The clamped knot vector on [0, 1] for ``n`` control points (see the module doc)."""
    m = len(u)  # distinct parameters
    if smoothing > 0.0 and n == m + p - 1:
        inner = u[1:-1]
    elif n == m:
        inner = np.array([u[j : j + p].mean() for j in range(1, n - p)])
    else:
        d = m / (n - p)
        j = np.arange(1, n - p)
        i = np.floor(j * d).astype(np.intp)
        alpha = j * d - i
        inner = (1.0 - alpha) * u[i - 1] + alpha * u[i]
    return np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])


# --- least squares --------------------------------------------------------------------


def _second_difference(kv: FloatArray, n: int, p: int) -> FloatArray:
    """The ``(n − 2, n)`` map from control points to those of ``C''`` (degree ``p − 2``)."""
    D = np.eye(n)
    for r in range(2):
        deg, k = p - r, kv[r : len(kv) - r]
        rows = n - r - 1
        step = np.zeros((rows, n - r))
        width = (k[deg + 1 : deg + 1 + rows] - k[1 : 1 + rows]) / deg
        step[np.arange(rows), np.arange(rows)] = -1.0 / width
        step[np.arange(rows), np.arange(rows) + 1] = 1.0 / width
        D = step @ D
    return D


def _penalty(kv: FloatArray, n: int, p: int) -> FloatArray:
    """``Ω`` with ``cᵀ Ω c = ∫_0^1 |C''|²`` for the control column ``c``, exactly."""
    nodes, weights = np.polynomial.legendre.leggauss(p - 1)
    breaks = np.unique(kv)
    lo, hi = breaks[:-1], breaks[1:]
    x = (0.5 * (lo + hi)[:, None] + 0.5 * (hi - lo)[:, None] * nodes[None, :]).ravel()
    w = (0.5 * (hi - lo)[:, None] * weights[None, :]).ravel()
    k2 = kv[2:-2]
    N = basis_batch(k2, n - 2, p - 2, n - 3, x)  # degree p − 2 basis at the nodes
    D = _second_difference(kv, n, p)
    ND = N @ D
    out: FloatArray = ND.T @ (w[:, None] * ND)
    return out


def fit_bspline(
    points: PointsLike,
    degree: int = 3,
    smoothing: float = 0.0,
    *,
    n_ctrl: int | None = None,
    interpolate_ends: bool = True,
) -> BSpline:
    """The clamped B-spline fitted to ``points`` by (penalised) least squares.

    ``smoothing`` weighs ``∫|C''|²`` against the squared distances (0: plain least
    squares, needs ``degree >= 2`` when positive); ``n_ctrl`` is the number of control
    points (default: as many as distinct points without smoothing, which interpolates
    them; ``degree − 1`` more with smoothing, which puts a knot at every parameter);
    ``interpolate_ends`` pins the ends to the first and last point. The knot parameter
    ``x`` of the result (:meth:`BSpline.de_boor`) is the chord-length parameter of the
    points on [0, 1]. See the module docstring for the formulas.

    >>> b = fit_bspline([(0, 0), (1, 2), (2, 3), (3, 2), (4, 0)], smoothing=0.0)
    >>> [round(v, 12) for v in b.de_boor(0.0)], len(b.control_points)
    ([0.0, 0.0], 5)
    """
    pts = as_points("points", points, 2)
    p = check_degree(degree)
    lam = non_negative("smoothing", smoothing)
    if not isinstance(interpolate_ends, (bool, np.bool_)):
        raise TypeError(f"interpolate_ends must be True or False, got {interpolate_ends!r}")
    if lam > 0.0 and p < 2:
        raise ValueError(f"smoothing > 0 needs degree >= 2 (it penalises C''), got degree={p}")
    u_all = _chord_params(pts)
    u = np.unique(u_all)
    m = len(u)
    most = m + p - 1 if lam > 0.0 else m
    if n_ctrl is None:
        n = most
    elif isinstance(n_ctrl, bool) or not isinstance(n_ctrl, (int, np.integer)):
        raise TypeError(f"n_ctrl must be an integer or None, got {n_ctrl!r}")
    else:
        n = int(n_ctrl)
    if n < p + 1 or n > most:
        raise ValueError(
            f"n_ctrl must be in [degree + 1, {most}] = [{p + 1}, {most}] for {m} distinct "
            f"points{' with smoothing' if lam > 0.0 else ''}, got {n_ctrl!r}"
        )
    kv = _knots(u, n, p, lam)
    B = basis_batch(kv, n, p, n - 1, u_all)
    A = B.T @ B
    if lam > 0.0:
        A = A + lam * _penalty(kv, n, p)
    rhs = B.T @ pts
    ctrl = np.empty((n, pts.shape[1]))
    free = np.arange(n)
    if interpolate_ends:
        ctrl[0], ctrl[-1] = pts[0], pts[-1]
        free = free[1:-1]
        rhs = rhs - A[:, :1] @ pts[:1] - A[:, -1:] @ pts[-1:]
    if free.size:
        ctrl[free] = np.linalg.solve(A[np.ix_(free, free)], rhs[free])
    return BSpline(ctrl, p, kv)


# --- Schneider's algorithm ------------------------------------------------------------


def _length(v: FloatArray) -> float:
    """``|v|``, scaled by its largest component first (tiny vectors do not underflow)."""
    big = float(np.abs(v).max())
    return big * float(np.sqrt(((v / big) ** 2).sum())) if big > 0.0 else 0.0


def _unit(v: FloatArray) -> FloatArray:
    """``v / |v|``, scaled by its largest component first (tiny vectors keep a direction)."""
    w = v / float(np.abs(v).max())
    out: FloatArray = w / float(np.sqrt(w @ w))
    return out


def _bezier_at(ctrl: FloatArray, u: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``Q(u)``, ``Q'(u)``, ``Q''(u)`` of one cubic at the parameters ``u`` (rows)."""
    s = 1.0 - u[:, None]
    t = u[:, None]
    b0, b1, b2, b3 = ctrl
    q = s**3 * b0 + 3 * s * s * t * b1 + 3 * s * t * t * b2 + t**3 * b3
    d1 = 3 * (s * s * (b1 - b0) + 2 * s * t * (b2 - b1) + t * t * (b3 - b2))
    d2 = 6 * (s * (b2 - 2 * b1 + b0) + t * (b3 - 2 * b2 + b1))
    return q, d1, d2


def _tangent_lengths(d: FloatArray, u: FloatArray, t1: FloatArray, t2: FloatArray) -> FloatArray:
    """The cubic from ``d[0]`` along ``t1`` to ``d[-1]`` along ``t2`` nearest ``d`` at ``u``.

    Least squares for the lengths ``α1, α2`` (Schneider's 2 × 2 normal equations); where
    they are not positive, or the system is singular, the chord/3 heuristic. So too where
    one passes ``MAX_TANGENT`` times the points' polyline length: a near-singular system
    (points doubling back along a tangent) can give lengths of 1e17 for points 5 apart,
    whose control points the spline's power basis cannot hold to the tolerance.
    """
    s = 1.0 - u[:, None]
    t = u[:, None]
    a1 = 3 * s * s * t * t1  # the columns multiplying α1 and α2
    a2 = 3 * s * t * t * t2
    rest = d - (s**3 + 3 * s * s * t) * d[0] - (3 * s * t * t + t**3) * d[-1]
    c11, c12, c22 = float((a1 * a1).sum()), float((a1 * a2).sum()), float((a2 * a2).sum())
    x1, x2 = float((a1 * rest).sum()), float((a2 * rest).sum())
    det = c11 * c22 - c12 * c12
    path = float(sum(map(_length, d[1:] - d[:-1])))
    chord = _length(d[-1] - d[0]) or path  # (a loop: the chord is 0)
    alpha1 = alpha2 = -1.0
    if abs(det) > 1e-12 * max(c11 * c22, 1e-300):
        alpha1, alpha2 = (x1 * c22 - c12 * x2) / det, (c11 * x2 - c12 * x1) / det
    low, high = 1e-6 * chord, MAX_TANGENT * path
    if not (low < alpha1 < high and low < alpha2 < high):
        alpha1 = alpha2 = chord / 3.0
    return np.array([d[0], d[0] + alpha1 * t1, d[-1] + alpha2 * t2, d[-1]])


def _newton(ctrl: FloatArray, d: FloatArray, u: FloatArray) -> FloatArray:
    """One Newton step on ``f(u) = (Q(u) − d)·Q'(u)`` for every point, kept in [0, 1]."""
    q, d1, d2 = _bezier_at(ctrl, u)
    diff = q - d
    f = (diff * d1).sum(axis=1)
    df = (d1 * d1).sum(axis=1) + (diff * d2).sum(axis=1)
    step = np.divide(f, df, out=np.zeros_like(f), where=df != 0.0)
    out: FloatArray = np.clip(u - step, 0.0, 1.0)
    return out


def _worst(ctrl: FloatArray, d: FloatArray, u: FloatArray) -> tuple[float, int]:
    q = _bezier_at(ctrl, u)[0]
    dist = np.sqrt(((q - d) ** 2).sum(axis=1))
    i = int(np.argmax(dist[1:-1])) + 1 if len(d) > 2 else 1
    return float(dist.max()), i


def _fit_piece(
    d: FloatArray, t1: FloatArray, t2: FloatArray, tol: float
) -> tuple[FloatArray, int] | FloatArray:
    """One cubic within ``tol`` of every point of ``d``, or ``(best, split index)``."""
    if len(d) == 2:
        return _tangent_lengths(d, np.array([0.0, 1.0]), t1, t2)  # chord/3 on both ends
    u = _chord_params(d)
    ctrl = _tangent_lengths(d, u, t1, t2)
    err, split = _worst(ctrl, d, u)
    if err <= tol:
        return ctrl
    if err <= 4.0 * tol:
        for _ in range(NEWTON_ROUNDS):
            u = _newton(ctrl, d, u)
            ctrl = _tangent_lengths(d, u, t1, t2)
            err, split = _worst(ctrl, d, u)
            if err <= tol:
                return ctrl
    return ctrl, split


def fit_bezier(points: PointsLike, max_error: float) -> BezierSpline:
    """A G1 cubic :class:`BezierSpline` within ``max_error`` of every point of a stroke.

    ``points``: the stroke in order (``(m, dim)``, at least 2 distinct; repeated
    consecutive points are dropped); ``max_error``: the largest distance allowed from a
    point to the curve. Schneider's algorithm (see the module docstring).

    >>> s = fit_bezier([(0, 0), (1, 1), (2, 0), (3, -1), (4, 0)], 0.01)
    >>> s.geometric_continuity() == [1] * (s.n_segments - 1)
    True
    """
    raw = as_points("points", points, 2)
    tol = positive("max_error", max_error)
    keep = np.concatenate([[True], (raw[1:] != raw[:-1]).any(axis=1)])
    d = raw[keep]
    if len(d) < 2:
        raise ValueError(f"points must hold at least 2 distinct points, got {len(raw)} copies")
    pieces: list[FloatArray] = []
    todo = [(0, len(d) - 1, _unit(d[1] - d[0]), _unit(d[-2] - d[-1]))]
    while todo:  # depth first, left half first: the pieces come out in order
        first, last, t1, t2 = todo.pop()
        got = _fit_piece(d[first : last + 1], t1, t2, tol)
        if isinstance(got, np.ndarray):
            pieces.append(got)
            continue
        split = first + got[1]
        centre = d[split - 1] - d[split + 1]
        if not (centre != 0.0).any():  # the stroke doubles back onto itself here
            centre = d[split - 1] - d[split]
        tc = _unit(centre)
        todo.append((split, last, -tc, t2))
        todo.append((first, split, t1, tc))
    return BezierSpline.from_segments(np.stack(pieces))
