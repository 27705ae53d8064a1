"""Piecewise power-basis polynomials: the one representation every curve lowers to (internal).

This is the pure layer under :mod:`tweenlib.curves.base` (like ``bezier.hazmat``): no
validation, no public promises. A piecewise polynomial of ``n_seg`` segments, each of degree
``deg`` in ``dim`` coordinates, is an array ``coef`` of shape ``(n_seg, deg + 1, dim)`` with

    P_i(u) = Σ_k coef[i, k] · u**k,   u in [0, 1]   (power basis, lowest power first).

Two evaluation paths share it (docs/architecture.md, "Two evaluation paths"): the scalar
path reads per-segment flat tuples ``flat[d * (deg + 1) + k] = coef[i, k, d]`` with a
generated Horner function, pure Python; the batch path runs the same Horner steps on whole
arrays, so both give the same bits.

Bezier control points convert by the Bernstein expansion
``coef_k = C(n, k) Σ_{j<=k} (-1)**(k-j) C(k, j) P_j = C(n, k) Δ^k P_0`` (Farin, *Curves and
Surfaces for CAGD*, the chapter on Bezier curves), computed as forward differences so that
only ``coef_0`` holds absolute coordinates (precision far from the origin), and back by its
inverse ``P_j = Σ_{k<=j} C(j, k) / C(n, k) coef_k``.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from math import comb
from typing import Any

import numpy as np
import numpy.typing as npt

from tweenlib.typing import FloatArray

__all__ = [
    "IntArray",
    "Locate",
    "PiecewisePoly",
    "bezier_from_power",
    "derivative",
    "horner_fn",
    "power_from_bezier",
]

#: Parameters a block of :meth:`PiecewisePoly.batch_at` (its buffers stay in L1/L2 cache).
BLOCK = 8192

#: Segment index arrays.
IntArray = npt.NDArray[np.intp]

#: Fills a block's segment indices and local parameters: ``locate(t, segments_out, u_out)``.
Locate = Callable[[FloatArray, IntArray, FloatArray], None]

#: A generated scalar evaluator: flat coefficient tuple and local u -> point tuple.
ScalarEval = Callable[[tuple[float, ...], float], tuple[float, ...]]


@lru_cache(maxsize=64)
def horner_fn(deg: int, dim: int) -> ScalarEval:
    """A pure-Python Horner evaluator for degree ``deg`` in ``dim`` coordinates.

    Generated once per shape because an unrolled expression in local variables is several
    times faster than nested loops, and the scalar path must cost well under a microsecond.

    >>> horner_fn(2, 1)((1.0, 2.0, 3.0), 2.0)   # 1 + 2u + 3u², u = 2
    (17.0,)
    """
    k1 = deg + 1
    parts = []
    for d in range(dim):
        base = d * k1
        expr = f"c[{base + deg}]"
        for k in range(deg - 1, -1, -1):
            expr = f"({expr} * u + c[{base + k}])"
        parts.append(expr)
    src = f"def _horner(c, u):\n    return ({', '.join(parts)},)\n"
    namespace: dict[str, Any] = {}
    exec(src, namespace)  # trusted source: built above from integers only
    fn: ScalarEval = namespace["_horner"]
    return fn


def power_from_bezier(ctrl: FloatArray, rel: FloatArray | None = None) -> FloatArray:
    """Power coefficients ``(n_seg, deg+1, dim)`` of Bezier control points of the same shape.

    Built from forward differences, ``coef_k = C(n, k) Δ^k P_0`` (k >= 1), so each carries
    rounding relative to the segment's size, not to its distance from the origin: the
    weighted sum of absolute points would cancel ``|P|·eps`` into every derivative.
    ``rel``, when given, holds the same points each less a per-segment origin, computed
    without rounding the origin in (as a lowering far from the origin can): the differences
    are then taken from it, and only ``coef_0 = ctrl[:, 0]`` is absolute.

    >>> power_from_bezier(np.array([[[0.0], [1.0], [3.0]]]))[0, :, 0].tolist()
    [0.0, 2.0, 1.0]
    """
    n = ctrl.shape[1] - 1
    coef = np.empty(ctrl.shape, dtype=np.float64)
    coef[:, 0] = ctrl[:, 0]  # the exact start point
    diff = ctrl if rel is None else rel
    for k in range(1, n + 1):
        diff = diff[:, 1:] - diff[:, :-1]  # Δ^k P_j: differences before any product
        coef[:, k] = comb(n, k) * diff[:, 0]
    return coef


def bezier_from_power(coef: FloatArray) -> FloatArray:
    """Bezier control points ``(n_seg, deg+1, dim)`` of power coefficients (the inverse map).

    >>> bezier_from_power(np.array([[[0.0], [2.0], [1.0]]]))[0, :, 0].tolist()
    [0.0, 1.0, 3.0]
    """
    n = coef.shape[1] - 1
    W = np.zeros((n + 1, n + 1))
    for j in range(n + 1):
        for k in range(j + 1):
            W[j, k] = comb(j, k) / comb(n, k)
    out: FloatArray = np.einsum("jk,skd->sjd", W, coef)
    return out


def derivative(coef: FloatArray) -> FloatArray:
    """Coefficients of d/du: ``k · coef[:, k]`` shifted down; a constant gives one zero row.

    >>> derivative(np.array([[[1.0], [2.0], [3.0]]]))[0, :, 0].tolist()
    [2.0, 6.0]
    """
    deg = coef.shape[1] - 1
    if deg == 0:
        return np.zeros_like(coef)
    k = np.arange(1, deg + 1, dtype=np.float64)
    out: FloatArray = coef[:, 1:] * k[None, :, None]
    return out


def _flat(coef: FloatArray) -> tuple[tuple[float, ...], ...]:
    """Per-segment flat tuples in the order :func:`horner_fn` reads them."""
    return tuple(tuple(seg.T.ravel().tolist()) for seg in coef)


class PiecewisePoly:
    """Value and derivatives of a piecewise polynomial, scalar and batch (internal).

    ``coefs[r]`` holds the coefficients of the r-th derivative for r = 0..deg (all orders are
    kept so the scalar path never calls numpy, even for tangent fall-backs). ``ends[i]`` is
    the exact end point of segment i, returned at u == 1 instead of the Horner sum, which is
    not exact there.
    """

    __slots__ = ("coefs", "cols", "deg", "dim", "end_tuples", "ends", "flats", "fns", "n_seg")

    def __init__(self, coef: FloatArray, ends: FloatArray) -> None:
        self.n_seg: int = int(coef.shape[0])
        self.dim: int = int(coef.shape[2])
        self.deg: int = int(coef.shape[1]) - 1
        coefs = [coef]
        for _ in range(max(self.deg, 2)):
            coefs.append(derivative(coefs[-1]))
        for c in coefs:
            c.setflags(write=False)
        self.coefs = tuple(coefs)
        # Batch path: one contiguous (n_seg,) column per coordinate and power, because
        # ``column.take(idx)`` is several times faster than fancy-indexing a 3-D array.
        self.cols: tuple[tuple[tuple[FloatArray, ...], ...], ...] = tuple(
            tuple(
                tuple(np.ascontiguousarray(c[:, k, d]) for k in range(c.shape[1]))
                for d in range(self.dim)
            )
            for c in coefs
        )
        self.flats: tuple[tuple[tuple[float, ...], ...], ...] = tuple(_flat(c) for c in coefs)
        self.fns: tuple[ScalarEval, ...] = tuple(
            horner_fn(c.shape[1] - 1, self.dim) for c in coefs
        )
        self.ends = ends
        ends.setflags(write=False)
        self.end_tuples: tuple[tuple[float, ...], ...] = tuple(
            tuple(float(x) for x in e) for e in ends.tolist()
        )

    def scalar(self, order: int, i: int, u: float) -> tuple[float, ...]:
        """The ``order``-th derivative of segment ``i`` at ``u`` (pure Python)."""
        if order == 0 and u == 1.0:
            return self.end_tuples[i]
        if order >= len(self.fns):
            return (0.0,) * self.dim
        return self.fns[order](self.flats[order][i], u)

    def batch_at(self, order: int, t: FloatArray, may_end: bool) -> FloatArray:
        """:meth:`batch_located` at spline parameters ``t`` (flat float64, already in
        ``[0, n_seg]``): segment ``⌊t⌋``, the last one for ``t == n_seg``. ``may_end`` is
        False when no ``t`` is ``n_seg`` (the exact-end-point snap is then skipped).
        """
        last = self.n_seg - 1

        def by_spline_t(tb: FloatArray, ib: IntArray, ub: FloatArray) -> None:
            np.copyto(ib, tb, casting="unsafe")  # truncation: the floor for t >= 0
            if may_end:
                np.minimum(ib, last, out=ib)
            np.subtract(tb, ib, out=ub)

        at_end = t >= self.n_seg if may_end and order == 0 else None
        return self.batch_located(order, t, by_spline_t, at_end)

    def batch_located(
        self, order: int, t: FloatArray, locate: Locate, at_end: Any = None
    ) -> FloatArray:
        """:meth:`batch` at parameters ``t`` of any kind, located block by block by
        ``locate(t_block, segments_out, u_out)``: shape ``(m, dim)``, a transposed
        ``(dim, m)`` block. ``at_end``, if given, marks the parameters at the end of the
        last segment, which get its exact end point.

        Measured (fresh process, 1e5 points): whole-array locating and Horner make ~4 MB of
        temporaries a call, each above the allocator's mmap threshold, so every call pays
        their page faults; blocks of ``BLOCK`` parameters reuse small buffers that stay in
        cache, and only the result is large.
        """
        m = t.shape[0]
        if order >= len(self.coefs):
            return np.zeros((m, self.dim))
        block = np.empty((self.dim, m))
        step = max(1, min(BLOCK, m))
        idx = np.empty(step, dtype=np.intp)
        u = np.empty(step)
        tmp = np.empty(step)
        cols = self.cols[order]
        for start in range(0, m, step):
            stop = min(start + step, m)
            k = stop - start
            ib, ub, tm = idx[:k], u[:k], tmp[:k]
            locate(t[start:stop], ib, ub)
            for d, cd in enumerate(cols):  # the Horner steps of :meth:`batch`, in place
                acc = block[d, start:stop]
                cd[-1].take(ib, out=acc, mode="wrap")
                for ck in cd[-2::-1]:
                    acc *= ub
                    acc += ck.take(ib, out=tm, mode="wrap")
        out: FloatArray = block.T
        if at_end is not None and at_end.any():
            out[at_end] = self.ends[-1]
        return out

    def batch(self, order: int, idx: Any, u: FloatArray, ends: bool = True) -> FloatArray:
        """The ``order``-th derivative at arrays ``idx`` (segment) and ``u``, shape (m, dim).

        ``ends=False`` promises that no u is 1.0, skipping the exact-end-point snap.
        """
        if order >= len(self.coefs):
            return np.zeros((u.shape[0], self.dim))
        # Measured choices (1e5 points, 2-D cubic: 2.3x faster than the obvious code): build
        # each coordinate in place in a contiguous row of a (dim, m) block and return its
        # transpose, because writing a strided column costs more than the Horner steps;
        # ``take(mode="wrap")`` skips the bounds check (idx is always in range) and writes
        # into one reused scratch buffer instead of allocating a temporary per coefficient.
        m = u.shape[0]
        block = np.empty((self.dim, m))
        tmp = np.empty(m)
        for d, cd in enumerate(self.cols[order]):
            acc = block[d]
            cd[-1].take(idx, out=acc, mode="wrap")
            for ck in cd[-2::-1]:  # the same steps as the scalar Horner, in place
                acc *= u
                acc += ck.take(idx, out=tmp, mode="wrap")
        out: FloatArray = block.T
        if order == 0 and ends:
            hit = u == 1.0
            if hit.any():
                out[hit] = self.ends[idx[hit]]
        return out
