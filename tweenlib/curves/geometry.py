"""Geometry of polynomial segments: tight bounding boxes, closest points, curvature.

Pure functions on power-basis coefficients (see :mod:`tweenlib.curves._poly`); the curve and
spline classes call them. Formulas:

- bounding box: a coordinate's extremes on [0, 1] are at the ends or at real roots of its
  derivative; roots in closed form up to degree 3 (quadratic formula in the cancellation-free
  form of *Numerical Recipes* § 5.6, the trigonometric/Cardano cubic), companion-matrix
  eigenvalues (``numpy.roots``) above, each root polished by Newton steps;
- closest point to q: the minimum of |P(u) − q|² is at an end or at a real root of
  g(u) = (P(u) − q) · P'(u), a polynomial of degree 2·deg − 1;
- curvature: 2-D signed κ = (x'y'' − y'x'') / |v|³ (positive turning counter-clockwise in
  maths axes); N-D unsigned κ = √(|v|²|a|² − (v·a)²) / |v|³ (the Gram form of |v × a|/|v|³);
  1-D κ = 0. Where the speed is 0 the curvature is undefined and 0.0 is returned.
  Velocity and acceleration are each scaled by their largest component first, so tiny
  speeds give large curvatures instead of 0/0.

>>> roots_unit([-0.25, 0.0, 1.0])   # u² − 1/4 on [0, 1]
[0.5]
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from tweenlib.typing import FloatArray

__all__ = [
    "bbox_segments",
    "closest_segments",
    "curvature_batch",
    "curvature_scalar",
    "hull_boxes",
    "roots_unit",
]

#: Roots found this far outside [0, 1] are still kept (then clipped): rounding dust.
_ROOT_DUST = 1e-12


def _polyval(c: Sequence[float], x: float) -> float:
    acc = 0.0
    for ck in reversed(c):
        acc = acc * x + ck
    return acc


def _polish(c: Sequence[float], x: float) -> float:
    """Two Newton steps on the polynomial (lowest power first); keeps x if they diverge."""
    dc = [k * c[k] for k in range(1, len(c))]
    for _ in range(2):
        d = _polyval(dc, x)
        if d == 0.0:
            break
        step = _polyval(c, x) / d
        if not math.isfinite(step) or abs(step) > 1e-3:
            break
        x -= step
    return x


def _real_roots(c: list[float]) -> list[float]:
    """All real roots of Σ c[k] x**k (lowest power first)."""
    scale = max((abs(v) for v in c), default=0.0)
    while len(c) > 1 and abs(c[-1]) <= 1e-14 * scale:  # drop negligible leading terms
        c = c[:-1]
    deg = len(c) - 1
    if deg <= 0:
        return []
    if deg == 1:
        return [-c[0] / c[1]]
    try:
        if deg == 2:
            return _checked(_quadratic(c[2], c[1], c[0]))
        if deg == 3:
            return _checked(_cubic(c[3], c[2], c[1], c[0]))
    except (OverflowError, ValueError, ZeroDivisionError):
        pass  # extreme coefficient ranges: let the companion matrix handle them
    r = np.roots(c[::-1])
    tol = 1e-8 * max(1.0, float(np.max(np.abs(r)))) if r.size else 0.0
    return [float(x.real) for x in r if abs(x.imag) <= tol]


def _checked(roots: list[float]) -> list[float]:
    if not all(math.isfinite(r) for r in roots):
        raise ValueError("non-finite root")
    return roots


def _quadratic(a: float, b: float, c: float) -> list[float]:
    disc = b * b - 4.0 * a * c
    if disc < 0.0:
        return []
    q = -0.5 * (b + math.copysign(math.sqrt(disc), b))  # no cancellation (NR § 5.6)
    if q == 0.0:
        return [0.0]
    return [q / a, c / q]


def _cubic(a: float, b: float, c: float, d: float) -> list[float]:
    """Real roots of a x³ + b x² + c x + d by the depressed cubic (trig or Cardano)."""
    b, c, d = b / a, c / a, d / a
    p = c - b * b / 3.0
    q = 2.0 * b**3 / 27.0 - b * c / 3.0 + d
    shift = -b / 3.0
    disc = (q / 2.0) ** 2 + (p / 3.0) ** 3
    if disc > 0.0 or p >= 0.0:  # one real root (Cardano); p >= 0 also when disc underflows
        s = math.sqrt(max(disc, 0.0))
        return [
            math.copysign(abs(-q / 2.0 + s) ** (1 / 3), -q / 2.0 + s)
            + math.copysign(abs(-q / 2.0 - s) ** (1 / 3), -q / 2.0 - s)
            + shift
        ]
    m = 2.0 * math.sqrt(-p / 3.0)  # three real roots (Viète's trigonometric form)
    arg = max(-1.0, min(1.0, 3.0 * q / (p * m)))
    theta = math.acos(arg) / 3.0
    return [m * math.cos(theta - 2.0 * math.pi * k / 3.0) + shift for k in range(3)]


def roots_unit(c: Sequence[float]) -> list[float]:
    """Sorted real roots in [0, 1] of Σ c[k] u**k (lowest power first), Newton-polished.

    A double root (the polynomial touches 0 without changing sign) may come out once or,
    when rounding pushes the discriminant the other way, not at all; callers here only need
    sign changes (extremes) or compare the candidates they get.

    >>> roots_unit([0.0, -1.0, 1.0])   # u (u − 1)
    [0.0, 1.0]
    """
    cs = [float(v) for v in c]
    out = []
    for r in _real_roots(cs):
        if math.isfinite(r) and -_ROOT_DUST <= r <= 1.0 + _ROOT_DUST:
            out.append(min(1.0, max(0.0, _polish(cs, r))))
    return sorted(out)


def bbox_segments(
    coef: FloatArray, starts: FloatArray, ends: FloatArray
) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Tight ``(lower, upper)`` corners over segments ``coef`` (n_seg, deg+1, dim).

    ``starts``/``ends`` are the exact end points (n_seg, dim), so a box touching an end point
    has that coordinate exactly.
    """
    lo = np.minimum(starts.min(axis=0), ends.min(axis=0))
    hi = np.maximum(starts.max(axis=0), ends.max(axis=0))
    k = np.arange(1, coef.shape[1], dtype=np.float64)
    for i in range(coef.shape[0]):
        for d in range(coef.shape[2]):
            c = coef[i, :, d].tolist()
            for r in roots_unit((coef[i, 1:, d] * k).tolist()):
                v = _polyval(c, r)
                lo[d] = min(lo[d], v)
                hi[d] = max(hi[d], v)
    return tuple(lo.tolist()), tuple(hi.tolist())


def hull_boxes(coef: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Per-segment boxes ``(lo, hi)``, each (n_seg, dim), of the Bezier control points.

    A Bezier segment lies in the convex hull of its control points, so these boxes bound
    the segments (cheaply, not tightly): the pruning test of :func:`closest_segments`.
    """
    from tweenlib.curves._poly import bezier_from_power

    ctrl = bezier_from_power(coef)
    return ctrl.min(axis=1), ctrl.max(axis=1)


def closest_segments(
    coef: FloatArray,
    ends: FloatArray,
    q: Sequence[float],
    boxes: tuple[FloatArray, FloatArray] | None = None,
) -> tuple[int, float, float]:
    """``(segment, u, distance)`` of the point of the segments nearest to ``q``, by every
    real root (the exhaustive reference; ``closest`` uses :mod:`tweenlib.curves._closest`).

    Candidates per segment: u = 0, u = 1 and the real roots in [0, 1] of
    g(u) = (P(u) − q) · P'(u); ties go to the earliest segment and smallest u. With
    ``boxes`` (see :func:`hull_boxes`), segments are visited nearest box first and skipped
    once their box is farther than the best point found (the answer is unchanged).
    """
    qa = np.asarray(q, dtype=np.float64)
    n = coef.shape[0]
    order: Any = range(n)
    bound = np.zeros(n)
    if boxes is not None and n > 1:
        gap = np.maximum(boxes[0] - qa, 0.0) + np.maximum(qa - boxes[1], 0.0)
        bound = np.sqrt(np.einsum("sd,sd->s", gap, gap)) * (1.0 - 1e-12)  # rounding slack
        order = np.argsort(bound, kind="stable").tolist()
    best = (0, 0.0, math.inf)
    k = np.arange(1, coef.shape[1], dtype=np.float64)
    for i in order:
        if bound[i] > best[2]:
            break
        rel = coef[i].copy()
        rel[0] -= qa
        der = rel[1:] * k[:, None]
        g = sum(np.convolve(rel[:, d], der[:, d]) for d in range(coef.shape[2]))
        for u in [0.0, *roots_unit(np.atleast_1d(g).tolist()), 1.0]:
            p = ends[i] if u == 1.0 else coef[i, 0] if u == 0.0 else _eval(coef[i], u)
            dist = math.dist(p.tolist(), list(q))
            if dist < best[2] or (dist == best[2] and (i, u) < best[:2]):
                best = (i, u, dist)
    return best


def _eval(c: FloatArray, u: float) -> FloatArray:
    out: FloatArray = c[-1].copy()
    for row in c[-2::-1]:
        out = out * u + row
    return out


def curvature_scalar(v: Sequence[float], a: Sequence[float]) -> float:
    """Curvature from velocity ``v`` and acceleration ``a`` (signed in 2-D; see module doc).

    Computed as κ(v/b_v, a/b_a) · b_a / b_v² with b = the largest component of each, so
    tiny or huge vectors neither underflow nor turn into inf/inf (κ itself may overflow).

    >>> curvature_scalar((2.0, 0.0), (0.0, 4.0))   # circle of radius 1 at speed 2
    1.0
    """
    dim = len(v)
    bv, ba = max(abs(x) for x in v), max(abs(x) for x in a)
    if dim == 1 or bv == 0.0 or ba == 0.0:  # a line, a straight stretch, or zero speed
        return 0.0
    v = [x / bv for x in v]
    a = [x / ba for x in a]
    vv = math.fsum(x * x for x in v)
    if dim == 2:
        num = v[0] * a[1] - v[1] * a[0]
    else:
        aa = math.fsum(x * x for x in a)
        va = math.fsum(x * y for x, y in zip(v, a, strict=True))
        num = math.sqrt(max(0.0, vv * aa - va * va))
    k = num / (vv * math.sqrt(vv))
    return 0.0 if k == 0.0 else k * (ba / bv) / bv


def curvature_batch(v: FloatArray, a: FloatArray) -> FloatArray:
    """:func:`curvature_scalar` for rows of ``v`` and ``a`` (m, dim) -> (m,)."""
    m, dim = v.shape
    if dim == 1:
        return np.zeros(m)
    bv, ba = np.max(np.abs(v), axis=1), np.max(np.abs(a), axis=1)
    zero = (bv == 0.0) | (ba == 0.0)
    bv, ba = np.where(zero, 1.0, bv), np.where(zero, 1.0, ba)
    v, a = v / bv[:, None], a / ba[:, None]
    vv = np.einsum("md,md->m", v, v)
    if dim == 2:
        num = v[:, 0] * a[:, 1] - v[:, 1] * a[:, 0]
    else:
        aa = np.einsum("md,md->m", a, a)
        va = np.einsum("md,md->m", v, a)
        num = np.sqrt(np.maximum(0.0, vv * aa - va * va))
    k = num / np.where(zero, 1.0, vv * np.sqrt(vv))
    with np.errstate(over="ignore", invalid="ignore"):  # huge κ is inf; 0·inf is masked below
        scaled = k * (ba / bv) / bv
    out: FloatArray = np.where(zero | (k == 0.0), 0.0, scaled)
    return out
