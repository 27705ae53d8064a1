"""Continuity at the joins of a piecewise polynomial: parametric C^k and geometric G^k.

At a join from segment i (at u = 1) to segment j (at u = 0):

- C^k: the derivatives of order 0..k agree within ``rtol × size_r``. The sizes come from
  the curve, not from the vectors compared: ``size_0`` is the larger of the two segments'
  Σ_k |c_k| (positions round relative to the coordinates), and ``size_r`` for r >= 1 the
  largest of Σ_k |c^(r)_k| over orders 1..r of both segments — the power coefficients are
  differences of the control points, so every derivative rounds relative to the segment's
  extent, and a straight stretch (true acceleration 0, computed one of rounding noise) is
  C2 instead of being judged by the noise itself. At least ``TINY``: near the subnormal
  range rounding is absolute, not relative.
- G^1: the unit tangents agree; G^2: also the curvature vectors κN = (a − (a·T)T) / |v|².
  A join can be G1 without being C1 (same direction, different speed), and C1 without
  being G1: where both velocities vanish (a cusp, a stop) the tangents are the limits of
  v/|v|, the direction of the first derivative D^k that does not vanish (towards the join,
  sign (−1)^(k−1), on the incoming side). A velocity within ``rtol × size_1`` of zero
  counts as zero there, as C1 counts it. The tolerances are propagated from the same
  sizes: a unit vector computed from D is uncertain by ``rtol × size / |D|``, the
  curvature vector by ``rtol × (size_2 + 2|a| size_1 / |v|) / |v|²``.
- At a join with zero speed the curvature is unbounded unless the side is straight there;
  G2 then needs both sides straight (every derivative along the tangent), whose curvature
  is 0.

Orders stop at 2; -1 means the segments do not even meet (only possible for hand-built
coefficient sets).

>>> import numpy as np
>>> from tweenlib.curves._poly import PiecewisePoly
>>> line = PiecewisePoly(np.array([[[0.0], [1.0]], [[1.0], [1.0]]]), np.array([[1.0], [2.0]]))
>>> parametric(line, [(0, 1)], RTOL)
[2]
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from tweenlib.curves._poly import PiecewisePoly
from tweenlib.typing import FloatArray

__all__ = ["RTOL", "TINY", "geometric", "parametric"]

Point = tuple[float, ...]

#: Relative tolerance: derivatives this close count as equal.
RTOL = 1e-9
#: Magnitudes below this count as this much.
TINY = 1e-280


def _sizes(poly: PiecewisePoly) -> list[FloatArray]:
    """``size_r`` per segment for r = 0..deg (see the module docstring), each ``(n_seg,)``."""
    sums = [np.abs(c).sum(axis=1).max(axis=1) for c in poly.coefs]
    out = [sums[0]]
    for r in range(1, len(sums)):
        out.append(np.maximum(out[-1], sums[r]) if r > 1 else sums[1])
    return out


def parametric(poly: PiecewisePoly, joins: list[tuple[int, int]], rtol: float) -> list[int]:
    """C^k order (−1, 0, 1 or 2) at each join ``(i, j)``."""
    sizes = _sizes(poly)
    out = []
    for i, j in joins:
        order = -1
        for r in range(3):
            left, right = poly.scalar(r, i, 1.0), poly.scalar(r, j, 0.0)
            size = _join_size(sizes, r, i, j)
            if max(abs(x - y) for x, y in zip(left, right, strict=True)) > rtol * size:
                break
            order = r
        out.append(order)
    return out


def _join_size(sizes: list[FloatArray], r: int, i: int, j: int) -> float:
    s = sizes[min(r, len(sizes) - 1)]
    return max(float(s[i]), float(s[j]), TINY)


class _Side(NamedTuple):
    """One side of a join: unit tangent, its uncertainty, and what G2 needs."""

    tangent: Point | None  # None: the side does not move at all
    spread: float  # uncertainty of the tangent (a unit vector's components)
    regular: bool  # the speed is not zero (within rtol × size_1)
    kappa: Point | None  # curvature vector κN, or 0 for a straight side; None: unbounded
    kappa_tol: float


def _side(poly: PiecewisePoly, sizes: list[FloatArray], seg: int, u: float, rtol: float) -> _Side:
    """The geometry of segment ``seg`` at its end ``u`` (1.0: incoming, 0.0: outgoing)."""
    derivs = [poly.scalar(k, seg, u) for k in range(1, poly.deg + 1)]
    scales = [rtol * max(float(sizes[k][seg]), TINY) for k in range(1, poly.deg + 1)]
    v, a = derivs[0], derivs[1] if len(derivs) > 1 else (0.0,) * poly.dim
    speed = math.hypot(*v)
    if speed > scales[0]:
        T = tuple(x / speed for x in v)
        at = sum(x * y for x, y in zip(a, T, strict=True))
        kappa = tuple((x - at * y) / speed**2 for x, y in zip(a, T, strict=True))
        size2 = scales[1] if len(scales) > 1 else scales[0]
        tol = (size2 + 2.0 * math.hypot(*a) * scales[0] / speed) / speed**2
        return _Side(T, scales[0] / speed, True, kappa, tol)
    for k, (d, noise) in enumerate(zip(derivs[1:], scales[1:], strict=True), start=2):
        norm = math.hypot(*d)
        if norm > noise:
            sign = -1.0 if (u == 1.0 and k % 2 == 0) else 1.0
            T = tuple(sign * x / norm for x in d)
            straight = all(_along(e, T, s) for e, s in zip(derivs, scales, strict=True))
            return _Side(T, noise / norm, False, (0.0,) * poly.dim if straight else None, 0.0)
    return _Side(None, 0.0, False, None, 0.0)


def _along(d: Point, T: Point, noise: float) -> bool:
    """Whether ``d`` is parallel to the unit vector ``T`` within ``noise``."""
    dt = sum(x * y for x, y in zip(d, T, strict=True))
    return max(abs(x - dt * y) for x, y in zip(d, T, strict=True)) <= noise


def geometric(
    poly: PiecewisePoly, joins: list[tuple[int, int]], orders: list[int], rtol: float
) -> list[int]:
    """G^k order at each join, given the C^k ``orders`` (at a regular join G^k >= C^k)."""
    sizes = _sizes(poly)
    out = []
    for c, (i, j) in zip(orders, joins, strict=True):
        if c < 0:
            out.append(-1)
            continue
        left, right = _side(poly, sizes, i, 1.0, rtol), _side(poly, sizes, j, 0.0, rtol)
        order = 0
        if left.tangent is not None and right.tangent is not None:
            spread = max(rtol, left.spread + right.spread)
            if _close(left.tangent, right.tangent, spread):
                order = 1
                kl, kr = left.kappa, right.kappa
                tol = max(left.kappa_tol + right.kappa_tol, TINY)
                if kl is not None and kr is not None and _close(kl, kr, tol):
                    order = 2
        if left.regular and right.regular:
            order = max(order, c)  # equal non-zero derivatives: the geometry agrees too
        out.append(order)
    return out


def _close(x: Point, y: Point, tol: float) -> bool:
    return max(abs(p - q) for p, q in zip(x, y, strict=True)) <= tol
