"""The pieces of a curve for closest-point queries: bounds and certificates (internal).

The data both paths of :class:`tweenlib.curves._closest.ClosestIndex` read (whose docstring
states the method): each segment cut into ``PIECES`` pieces, each with a centre on the curve,
a radius, a capsule about its chord, a bound of its speed and the Bernstein coefficients
``α`` and ``π`` of the parts of ``g'`` that do not depend on the query; the segments'
circles; and the bounds both paths test (:func:`parabola_bound`, :func:`prune_level`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from tweenlib.curves._poly import PiecewisePoly, bezier_from_power
from tweenlib.typing import FloatArray

__all__ = [
    "MAX_DEPTH",
    "MAX_ITER",
    "NEWTON_TOL",
    "PIECES",
    "SNAP",
    "Pieces",
    "parabola_bound",
    "point_list",
    "prune_level",
]

#: Pieces a segment is cut into for the bounds (measured: 4 balances pruning and visits).
PIECES = 8
#: Halvings of a piece that is neither convex nor concave, at most.
MAX_DEPTH = 40
#: Newton steps at most (the bracket halves whenever a step leaves it).
MAX_ITER = 60
#: A Newton step this small (× max(1, |u|)) is below rounding.
NEWTON_TOL = 4e-16
#: A Newton result this close to an end (× the piece width) is compared with the end.
SNAP = 1e-6


class Pieces:
    """The pieces of one piecewise polynomial ``poly``, as arrays over the pieces (``K``
    of them, ``PIECES`` a segment in order): ``seg`` and ``start`` (the piece is
    ``[start, start + 1/PIECES]`` of segment ``seg``), ``centres`` ``(K, dim)``, ``radii``,
    ``caps`` (:func:`_capsules`), ``speed`` (``>= |dP/dw|``, ``w`` over the piece),
    ``alpha`` ``(K, 2 deg − 1)`` and ``pi`` ``(K, 2 deg − 1, dim)``; and the segments'
    circles ``seg_centres`` (``P(1/2)``) and ``seg_radii`` (to the farthest Bezier control
    point)."""

    __slots__ = (
        "alpha",
        "caps",
        "centres",
        "pi",
        "poly",
        "radii",
        "seg",
        "seg_centres",
        "seg_radii",
        "speed",
        "start",
    )

    def __init__(self, poly: PiecewisePoly) -> None:
        self.poly = poly
        n, deg = poly.n_seg, poly.deg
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
        self.radii: FloatArray = np.sqrt((ctrl**2).sum(axis=2)).max(axis=1)
        self.caps = _capsules(ctrl, self.radii)
        vel = rel[:, 1:] * np.arange(1, deg + 1)[None, :, None]  # dP/dw
        self.speed: FloatArray = np.sqrt((bezier_from_power(vel) ** 2).sum(axis=2)).max(axis=1)
        acc = vel[:, 1:] * np.arange(1, deg)[None, :, None]  # d²P/dw²
        top = 2 * deg - 2  # degree of g'
        alpha = _product(vel, vel) + _product(rel, acc) if deg > 1 else _product(vel, vel)
        self.alpha: FloatArray = bezier_from_power(_pad(alpha, top + 1))[:, :, 0]
        self.pi: FloatArray = bezier_from_power(_pad(acc, top + 1))
        self.centres: FloatArray = centres
        self.seg, self.start = seg, a
        seg_ids = np.arange(n)
        self.seg_centres: FloatArray = np.ascontiguousarray(
            poly.batch(0, seg_ids, np.full(n, 0.5), ends=False)
        )
        seg_ctrl = bezier_from_power(poly.coefs[0])
        self.seg_radii: FloatArray = np.sqrt(
            ((seg_ctrl - self.seg_centres[:, None]) ** 2).sum(axis=2)
        ).max(axis=1)


def parabola_bound(f: Any, g: Any, curv: Any, half: Any) -> Any:
    """A lower bound of ``f`` over ``[m − half, m + half]`` from ``f``, ``g = f'/2`` at the
    middle ``m`` and a lower bound ``curv`` of ``g' = f''/2`` there (Taylor with the
    remainder bounded: ``f(m + x) >= f + 2 g x + curv x²``); scalars or arrays."""
    x = -g / curv
    if isinstance(x, float):  # (comparisons: min/max calls cost more on the scalar path)
        x = -half if x < -half else half if x > half else x
    else:
        x = np.clip(x, -half, half)
    return f + x * (2.0 * g + curv * x)


def prune_level(best: Any, f: Any) -> Any:
    """A piece whose lower bound passes this is skipped: the best ``f`` found, with slack
    for the rounding of the bound (relative to the best and to the centre's ``f``)."""
    return best * (1.0 + 1e-9) + 1e-12 * f


def point_list(points: FloatArray) -> list[Any]:
    """Rows of ``points`` as complex numbers in 2-D, else as tuples (scalar distances)."""
    if points.shape[1] == 2:
        out: list[Any] = np.ascontiguousarray(points).view(np.complex128)[:, 0].tolist()
        return out
    return [tuple(p) for p in points.tolist()]


#: The least |chord|² whose reciprocal is finite.
_INV_SAFE = 1.0 / float(np.finfo(np.float64).max)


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
    # (0 where 1/|chord|² would overflow: then t = 0, fat is the reach from the start, and
    # the bound a ball's, still a bound)
    inv = np.divide(1.0, length2, out=np.zeros_like(length2), where=length2 > _INV_SAFE)
    w = ctrl - start[:, None]
    t = np.clip((w * chord[:, None]).sum(axis=2) * inv[:, None], 0.0, 1.0)
    off = w - t[:, :, None] * chord[:, None]
    fat = np.sqrt((off * off).sum(axis=2)).max(axis=1) * (1.0 + 1e-9) + 1e-12 * radius
    return start, chord, inv, fat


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
