"""Continuity at the joins of a piecewise polynomial: parametric C^k and geometric G^k.

At a join from segment i (at u = 1) to segment j (at u = 0):

- C^k: the derivatives of order 0..k agree. "Agree" is relative to the rounding scale of
  each derivative, Σ_k |c_k| over its power coefficients (the larger of the two segments,
  at least ``TINY``: near the subnormal range rounding is absolute, not relative).
- G^1: the unit tangents agree; G^2: also the curvature vectors κN = (a − (a·T)T) / |v|².
  A join can be G1 without being C1 (same direction, different speed).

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

import numpy as np

from tweenlib.curves._poly import PiecewisePoly

__all__ = ["RTOL", "TINY", "geometric", "parametric"]

Point = tuple[float, ...]

#: Relative tolerance: derivatives this close count as equal.
RTOL = 1e-9
#: Magnitudes below this count as this much.
TINY = 1e-280


def parametric(poly: PiecewisePoly, joins: list[tuple[int, int]], rtol: float) -> list[int]:
    """C^k order (−1, 0, 1 or 2) at each join ``(i, j)``."""
    scale = [np.abs(poly.coefs[r]).sum(axis=1).max(axis=1) for r in range(3)]  # (n_seg,)
    out = []
    for i, j in joins:
        order = -1
        for r in range(3):
            left, right = poly.scalar(r, i, 1.0), poly.scalar(r, j, 0.0)
            size = max(float(scale[r][i]), float(scale[r][j]), TINY)
            if max(abs(x - y) for x, y in zip(left, right, strict=True)) > rtol * size:
                break
            order = r
        out.append(order)
    return out


def geometric(
    poly: PiecewisePoly, joins: list[tuple[int, int]], orders: list[int], rtol: float
) -> list[int]:
    """G^k order at each join, given the C^k ``orders`` (G^k is at least C^k)."""
    out = []
    for c, (i, j) in zip(orders, joins, strict=True):
        if c < 0:
            out.append(-1)
            continue
        order = 0
        tl, kl = _frame(poly.scalar(1, i, 1.0), poly.scalar(2, i, 1.0))
        tr, kr = _frame(poly.scalar(1, j, 0.0), poly.scalar(2, j, 0.0))
        if _close(tl, tr, rtol, 1.0):
            order = 1
            if _close(kl, kr, rtol, max(*map(abs, kl), *map(abs, kr))):
                order = 2
        out.append(max(order, c))
    return out


def _frame(v: Point, a: Point) -> tuple[Point, Point]:
    """Unit tangent T and curvature vector κN = (a − (a·T)T) / |v|² (zero at zero speed)."""
    speed = math.hypot(*v)
    if speed == 0.0:
        return (0.0,) * len(v), (0.0,) * len(v)
    T = tuple(x / speed for x in v)
    at = sum(x * y for x, y in zip(a, T, strict=True))
    return T, tuple((x - at * y) / speed**2 for x, y in zip(a, T, strict=True))


def _close(x: Point, y: Point, rtol: float, size: float) -> bool:
    return max(abs(p - q) for p, q in zip(x, y, strict=True)) <= rtol * max(size, TINY)
