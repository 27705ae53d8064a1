"""Evaluation of every curve and spline: where a parameter falls and the point there with
its derivatives, unit tangent and curvature (internal: :class:`Evaluation` is a base of the
curves' shared class in :mod:`tweenlib.curves.base`, whose docstring gives the parameter
conventions these methods keep).

A parameter is located as ``(segment, local u)``: checked, wrapped on a closed spline,
snapped to the ends within the dust of an open one, or refused. A float takes the scalar
path (pure Python over the generated Horner functions of :mod:`tweenlib.curves._poly`,
tuples out); an ndarray the batch path (whole-array numpy, ``t.shape + (dim,)`` out). The
in-range float case of ``evaluate`` and the derivatives is written inline in the method:
it is the per-sprite hot path, so it makes no further Python call.
"""

from __future__ import annotations

import math
from typing import Any, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import END_DUST, finite_array, real
from tweenlib.curves import geometry
from tweenlib.curves._state import CurveState
from tweenlib.typing import FloatArray

__all__ = ["Evaluation"]

Point = tuple[float, ...]


class Evaluation(CurveState):
    """Parameters, points, derivatives, tangent and curvature (see the module docstring)."""

    __slots__ = ()
    _param = "t"  # the parameter's name in messages (a Spline's is "spline_t")

    # -- parameters ------------------------------------------------------------------------
    def _locate(self, t: Any) -> tuple[int, float]:
        if type(t) is not float:
            if isinstance(t, np.ndarray):
                raise TypeError(f"{self._param} array must go through the batch path")
            t = real(self._param, t)
        n = self._n
        if 0.0 <= t < n:
            i = int(t)
            return i, t - i
        return self._locate_edge(t)

    def _locate_edge(self, t: float) -> tuple[int, float]:
        n = self._n
        if not math.isfinite(t):
            raise ValueError(f"{self._param} must be finite, got {t!r}")
        if self._closed:
            t %= n
            i = int(t)
            return (0, 0.0) if i >= n else (i, t - i)  # t % n may round up to n
        if -END_DUST <= t < 0.0:
            return 0, 0.0
        if n <= t <= n + END_DUST:
            return n - 1, 1.0
        raise ValueError(f"{self._param} must be in [0, {n}], got {t!r}")

    def _locate_batch(self, t: Any) -> tuple[Any, FloatArray]:
        idx, u, _ = self._locate_batch_ends(t)
        return idx, u

    def _locate_batch_ends(self, t: Any) -> tuple[Any, FloatArray, bool]:
        """``(idx, u, may_end)``; ``may_end`` is False when no u can be 1.0 (the end snap
        of the value path can then be skipped: one pass fewer over the data)."""
        t, may_end = self._params_batch(t)
        n = self._n
        idx = t.astype(np.intp)
        if may_end:
            np.minimum(idx, n - 1, out=idx)
        return idx, t - idx, may_end

    def _params_batch(self, t: Any) -> tuple[FloatArray, bool]:
        """Checked, wrapped or clipped flat parameters in [0, n], and whether any is n."""
        if t.dtype.kind not in "fiu":  # bool, complex, strings, objects
            raise TypeError(f"{self._param} must be a real-number array, got dtype {t.dtype}")
        t = np.asarray(t, dtype=np.float64).ravel()
        n = self._n
        if t.size == 0:
            return t, False
        lo, hi = float(t.min()), float(t.max())  # NaN propagates: one check covers it
        if not (lo >= 0.0 and (hi < n if self._closed else hi <= n)):  # closed: n wraps to 0
            t = self._wrap_or_clip(t)
            hi = float(t.max())
        return t, hi >= n

    def _wrap_or_clip(self, t: FloatArray) -> FloatArray:
        """The slow part of _locate_batch: non-finite values, wrapping, dust, errors."""
        t = finite_array(self._param, t)
        n = self._n
        if self._closed:
            t = np.mod(t, n)
            t[t >= n] = 0.0  # t % n may round up to n
            return t
        bad = (t < -END_DUST) | (t > n + END_DUST)
        if bad.any():
            raise ValueError(f"{self._param} must be in [0, {n}], got {float(t[bad][0])!r}")
        return np.clip(t, 0.0, float(n))

    def _shape(self, t: FloatArray, out: FloatArray) -> FloatArray:
        """Rows for a parameter array of any shape: ``t.shape + (dim,)``."""
        res: FloatArray = out.reshape(*np.shape(t), out.shape[-1])
        return res

    def _batch(self, order: int, t: Any) -> FloatArray:
        flat, may_end = self._params_batch(t)
        return self._shape(t, self._poly.batch_at(order, flat, may_end))

    # -- evaluation ------------------------------------------------------------------------
    @overload
    def evaluate(self, t: float) -> Point: ...
    @overload
    def evaluate(self, t: npt.NDArray[Any]) -> FloatArray: ...
    def evaluate(self, t: Any) -> Any:
        """The point at ``t``: a tuple for a float, ``(..., dim)`` array for an array."""
        if type(t) is float and 0.0 <= t < self._n:  # the hot path, inlined: one sprite
            i = int(t)
            return self._f0(self._flat0[i], t - i)
        return self._slow(0, t)

    __call__ = evaluate
    point = evaluate
    """The same as :meth:`evaluate` (and calling the object): the point at the parameter."""

    @overload
    def velocity(self, t: float) -> Point: ...
    @overload
    def velocity(self, t: npt.NDArray[Any]) -> FloatArray: ...
    def velocity(self, t: Any) -> Any:
        """dP/dt at ``t`` (per unit of ``t``: for splines, per unit of ``spline_t``).

        >>> from tweenlib.curves import QuadraticBezier
        >>> QuadraticBezier((0, 0), (1, 2), (2, 0)).velocity(0.0)   # 2(B − A)
        (2.0, 4.0)
        """
        if type(t) is float and 0.0 <= t < self._n:
            i = int(t)
            return self._f1(self._flat1[i], t - i)
        return self._slow(1, t)

    @overload
    def acceleration(self, t: float) -> Point: ...
    @overload
    def acceleration(self, t: npt.NDArray[Any]) -> FloatArray: ...
    def acceleration(self, t: Any) -> Any:
        """d²P/dt² at ``t``.

        >>> from tweenlib.curves import QuadraticBezier
        >>> QuadraticBezier((0, 0), (1, 2), (2, 0)).acceleration(0.3)   # 2(A − 2B + C)
        (0.0, -8.0)
        """
        if type(t) is float and 0.0 <= t < self._n:
            i = int(t)
            return self._f2(self._flat2[i], t - i)
        return self._slow(2, t)

    def _slow(self, order: int, t: Any) -> Any:
        """Arrays, non-float numbers, ends, wrapping and errors (off the hot path)."""
        if isinstance(t, np.ndarray):
            return self._batch(order, t)
        i, u = self._locate(t)
        return self._poly.scalar(order, i, u)

    @overload
    def tangent(self, t: float) -> Point: ...
    @overload
    def tangent(self, t: npt.NDArray[Any]) -> FloatArray: ...
    def tangent(self, t: Any) -> Any:
        """Unit direction of motion at ``t``: v/|v|.

        Where the speed is exactly 0 (a cusp, a stop), the direction of the first non-zero
        higher derivative D^k is used: it is the limit of v/|v| just after ``t`` (just before
        it, sign (−1)^(k−1), at the very end of an open curve). A curve that does not move at
        all there gives the zero vector.

        >>> from tweenlib.curves import CubicHermite
        >>> CubicHermite((0, 0), (0, 0), (0, 2), (0, 0)).tangent(0.0)   # a stop: uses P''
        (0.0, 1.0)
        """
        if isinstance(t, np.ndarray):
            return self._tangent_batch(t)
        i, u = self._locate(t)
        v = self._f1(self._flat1[i], u)
        speed = math.hypot(*v)
        if speed > 1e-150:
            return tuple(x / speed for x in v)
        for k in range(1, self._poly.deg + 1):
            d = _unit(v if k == 1 else self._poly.scalar(k, i, u))
            if d is not None:
                sign = -1.0 if (u == 1.0 and k % 2 == 0) else 1.0
                return tuple(sign * x for x in d)
        return (0.0,) * self._poly.dim

    def _tangent_batch(self, t: Any) -> FloatArray:
        idx, u = self._locate_batch(t)
        out, todo = _unit_rows(self._poly.batch(1, idx, u))
        for k in range(2, self._poly.deg + 1):
            if not todo.any():
                break
            rows = np.flatnonzero(todo)
            d, still = _unit_rows(self._poly.batch(k, idx[rows], u[rows]))
            sign = np.where((u[rows] == 1.0) & (k % 2 == 0), -1.0, 1.0)
            out[rows] = d * sign[:, None]
            todo[rows] = still
        return self._shape(t, out)

    @overload
    def curvature(self, t: float) -> float: ...
    @overload
    def curvature(self, t: npt.NDArray[Any]) -> FloatArray: ...
    def curvature(self, t: Any) -> Any:
        """Curvature at ``t``: signed in 2-D, unsigned in N-D, 0 in 1-D and at zero speed.

        2-D: κ = (x'y'' − y'x'') / |v|³; N-D: κ = √(|v|²|a|² − (v·a)²) / |v|³ (Gram form).

        >>> from tweenlib.curves import QuadraticBezier
        >>> QuadraticBezier((-1, 1), (0, -1), (1, 1)).curvature(0.5)   # y = x² at the apex
        2.0
        """
        if isinstance(t, np.ndarray):
            idx, uu = self._locate_batch(t)
            k = geometry.curvature_batch(
                self._poly.batch(1, idx, uu), self._poly.batch(2, idx, uu)
            )
            return k.reshape(np.shape(t))
        i, u = self._locate(t)
        return geometry.curvature_scalar(self._f1(self._flat1[i], u), self._f2(self._flat2[i], u))


def _unit(v: Point) -> Point | None:
    """``v`` scaled to unit length, or None for the zero vector.

    Divides by the largest component first (as :func:`_unit_rows` does), so a subnormal
    vector keeps its direction instead of rounding it away.
    """
    big = max(abs(x) for x in v)
    if big == 0.0:
        return None
    w = tuple(x / big for x in v)
    size = math.hypot(*w)
    return tuple(x / size for x in w)


def _unit_rows(v: FloatArray) -> tuple[FloatArray, Any]:
    """Rows scaled to unit length (zero rows stay zero) and the mask of zero rows.

    Divides by the largest component first, like ``math.hypot``, so tiny vectors do not
    underflow to zero length and the batch path agrees with the scalar one.
    """
    big = np.max(np.abs(v), axis=1)
    zero = big == 0.0
    w = v / np.where(zero, 1.0, big)[:, None]
    norm = np.sqrt(np.einsum("md,md->m", w, w))
    out: FloatArray = w / np.where(zero, 1.0, norm)[:, None]
    return out, zero
