"""Rational curves: :class:`RationalCurve` (their shared API) and :class:`RationalBezier`.

A rational Bezier curve of degree n with control points ``P_j`` and weights ``w_j > 0`` is

    C(t) = Σ_j B_{j,n}(t) w_j P_j / Σ_j B_{j,n}(t) w_j        (Farin, *Curves and Surfaces
                                                             for CAGD*, ch. "Conics")

— the projection of the polynomial Bezier curve with homogeneous control points
``(w_j P_j, w_j)``. Rational curves do not lower to the library's power-basis points (a
circle is no polynomial), but their homogeneous numerator ``N(t)`` and denominator ``w(t)``
do: each segment is stored as the power coefficients of ``(N, w)`` (:mod:`._poly`, one
coordinate more than the curve), and everything follows by the quotient rule:

    P = N / w,   P' = (N' − w' P) / w,   P'' = (N'' − 2 w' P' − w'' P) / w.

Weights must be positive, so ``w > 0`` on the whole curve. Geometry stays exact because the
conditions are polynomial once multiplied by powers of ``w``: a coordinate's extremes are at
the real roots of ``N_d' w − N_d w'`` (degree ``2n − 2``), the closest point to q at those of
``(N − q w) · (N' w − N w')`` (degree ``3n − 2``), both by :func:`.geometry.roots_unit`.
Arc length and its inverse integrate the speed ``|P'|`` (:mod:`._speedarc`).

Parameters follow the polynomial curves (:mod:`.base`): a ``RationalBezier`` takes ``t`` in
[0, 1], a NURBS ``spline_t`` in [0, n_segments]; a float gives tuples through pure Python,
an ndarray gives rows through numpy.

>>> quarter = RationalBezier([(1, 0), (1, 1), (0, 1)], [1, 2 ** -0.5, 1])  # a unit arc
>>> [round(x, 15) for x in quarter(0.5)], round(quarter.length, 12)
([0.707106781186548, 0.707106781186548], 1.570796326795)
"""

from __future__ import annotations

import math
from typing import Any, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import END_DUST, finite_array, real, suggest
from tweenlib.curves import editing, geometry
from tweenlib.curves._input import as_point, as_points, read_only
from tweenlib.curves._poly import PiecewisePoly, power_from_bezier
from tweenlib.curves._speedarc import SpeedArc
from tweenlib.curves._subdivide import split_at
from tweenlib.typing import FloatArray, PointsLike

__all__ = ["RationalBezier", "RationalCurve", "check_weights"]

#: Below this a squared speed has lost digits to underflow (2**-900: the speed itself is
#: below 2**-450), so the batch speed is taken as a hypot, as the scalar one always is.
_SQUARE_FLOOR = 2.0**-900

Point = tuple[float, ...]


def check_weights(weights: Any, n: int) -> FloatArray:
    """``weights`` as ``(n,)`` finite floats > 0, or raise naming the bad one.

    >>> check_weights([1, 0.5], 2).tolist()
    [1.0, 0.5]
    """
    if isinstance(weights, (str, bytes)) or np.ndim(weights) != 1:
        raise ValueError(f"weights must be a 1-D sequence of {n} numbers, got {weights!r}")
    w: FloatArray = finite_array("weights", weights).copy()
    if w.size != n:
        raise ValueError(f"weights needs one value per control point: {n}, got {w.size}")
    if (w <= 0.0).any():
        i = int(np.flatnonzero(w <= 0.0)[0])
        raise ValueError(f"weights must be > 0, got weights[{i}] = {float(w[i])!r}")
    return w


class RationalCurve:
    """The shared API of the rational kinds (internal base; see the module docstring).

    Subclasses call ``self._init_rational(hcoef, starts, ends)`` with the homogeneous power
    coefficients ``(n_seg, deg + 1, dim + 1)`` (last coordinate the weight) and the exact
    start and end points ``(n_seg, dim)`` of each segment.
    """

    __slots__ = ("_arc", "_dim", "_ends", "_f", "_flat", "_n", "_poly", "_starts")
    _param = "t"

    def _init_rational(self, hcoef: FloatArray, starts: FloatArray, ends: FloatArray) -> None:
        self._poly = PiecewisePoly(np.array(hcoef, dtype=np.float64), hcoef[:, -1].copy())
        self._n, self._dim = self._poly.n_seg, self._poly.dim - 1
        self._f, self._flat = self._poly.fns[:3], self._poly.flats[:3]
        self._starts = tuple(tuple(r) for r in starts.tolist())
        self._ends = tuple(tuple(r) for r in ends.tolist())
        self._arc: SpeedArc | None = None

    def to_dict(self) -> dict[str, object]:
        """A JSON-safe, versioned description (:func:`tweenlib.curves.serialize.to_dict`)."""
        from tweenlib.curves import serialize  # serialize imports the rational kinds

        return serialize.to_dict(self)

    # -- parameters ------------------------------------------------------------------------
    def _locate(self, t: Any) -> tuple[int, float]:
        x = t if type(t) is float else real(self._param, t)
        n = self._n
        if 0.0 <= x < n:
            i = int(x)
            return i, x - i
        if not math.isfinite(x):
            raise ValueError(f"{self._param} must be finite, got {t!r}")
        if -END_DUST <= x < 0.0:
            return 0, 0.0
        if n <= x <= n + END_DUST:
            return n - 1, 1.0
        raise ValueError(f"{self._param} must be in [0, {n}], got {t!r}")

    def _locate_batch(self, t: Any) -> tuple[Any, FloatArray]:
        if t.dtype.kind not in "fiu":
            raise TypeError(f"{self._param} must be a real-number array, got dtype {t.dtype}")
        x = finite_array(self._param, t).ravel()
        n = self._n
        bad = (x < -END_DUST) | (x > n + END_DUST)
        if bad.any():
            raise ValueError(f"{self._param} must be in [0, {n}], got {float(x[bad][0])!r}")
        x = np.clip(x, 0.0, float(n))
        idx = np.minimum(x.astype(np.intp), n - 1)
        return idx, x - idx

    # -- the quotient rule -------------------------------------------------------------------
    def _scalar(self, order: int, i: int, u: float) -> tuple[Point, ...]:
        """``(P, P', P'')[: order + 1]`` of segment ``i`` at ``u`` (pure Python)."""
        H = self._f[0](self._flat[0][i], u)
        w = H[-1]
        p = self._ends[i] if u == 1.0 else self._starts[i] if u == 0.0 else None
        pt = p if p is not None else tuple(x / w for x in H[:-1])
        if order == 0:
            return (pt,)
        H1 = self._f[1](self._flat[1][i], u)
        w1 = H1[-1]
        v = tuple((n1 - w1 * x) / w for n1, x in zip(H1, pt, strict=False))
        if order == 1:
            return pt, v
        H2 = self._f[2](self._flat[2][i], u)
        w2 = H2[-1]
        a = tuple((n2 - 2.0 * w1 * dv - w2 * x) / w for n2, dv, x in zip(H2, v, pt, strict=False))
        return pt, v, a

    def _batch(self, order: int, idx: Any, u: FloatArray) -> list[FloatArray]:
        """Rows of ``P, P', P''`` up to ``order`` (each ``(m, dim)``), whole-array numpy."""
        H = self._poly.batch(0, idx, u, ends=False)
        w = H[:, -1:]
        pt = H[:, :-1] / w
        for k, exact in ((1.0, self._ends), (0.0, self._starts)):
            hit = u == k
            if hit.any():
                pt[hit] = np.asarray(exact)[idx[hit]]
        out = [pt]
        if order >= 1:
            H1 = self._poly.batch(1, idx, u)
            out.append((H1[:, :-1] - H1[:, -1:] * pt) / w)
        if order >= 2:
            H2 = self._poly.batch(2, idx, u)
            out.append((H2[:, :-1] - 2.0 * H1[:, -1:] * out[1] - H2[:, -1:] * pt) / w)
        return out

    def _at(self, order: int, t: Any) -> Any:
        if isinstance(t, np.ndarray):
            idx, uu = self._locate_batch(t)
            return self._batch(order, idx, uu)[order].reshape(*np.shape(t), self._dim)
        i, u = self._locate(t)
        return self._scalar(order, i, u)[order]

    @overload
    def evaluate(self, t: float) -> tuple[float, ...]: ...
    @overload
    def evaluate(self, t: npt.NDArray[Any]) -> FloatArray: ...
    def evaluate(self, t: Any) -> Any:
        """The point at ``t``: a tuple for a float, ``(..., dim)`` rows for an array."""
        return self._at(0, t)

    __call__ = evaluate
    point = evaluate
    """The same as :meth:`evaluate` (and calling the object): the point at ``t``."""

    @overload
    def velocity(self, t: float) -> tuple[float, ...]: ...
    @overload
    def velocity(self, t: npt.NDArray[Any]) -> FloatArray: ...
    def velocity(self, t: Any) -> Any:
        """dP/dt at ``t``: ``(N' − w' P) / w``."""
        return self._at(1, t)

    @overload
    def acceleration(self, t: float) -> tuple[float, ...]: ...
    @overload
    def acceleration(self, t: npt.NDArray[Any]) -> FloatArray: ...
    def acceleration(self, t: Any) -> Any:
        """d²P/dt² at ``t``: ``(N'' − 2 w' P' − w'' P) / w``."""
        return self._at(2, t)

    @overload
    def tangent(self, t: float) -> tuple[float, ...]: ...
    @overload
    def tangent(self, t: npt.NDArray[Any]) -> FloatArray: ...
    def tangent(self, t: Any) -> Any:
        """Unit direction of motion ``v/|v|`` (the acceleration's direction at a stop)."""
        if isinstance(t, np.ndarray):
            idx, uu = self._locate_batch(t)
            _, vv, aa = self._batch(2, idx, uu)
            n = np.linalg.norm(vv, axis=1)
            use = np.where((n > 1e-150)[:, None], vv, aa)
            size = np.linalg.norm(use, axis=1)
            out = use / np.where(size > 0.0, size, 1.0)[:, None]
            return out.reshape(*np.shape(t), self._dim)
        i, u = self._locate(t)
        _, v, a = self._scalar(2, i, u)
        for d in (v, a):
            size = math.hypot(*d)
            if size > 1e-150:
                return tuple(x / size for x in d)
        return (0.0,) * self._dim

    @overload
    def curvature(self, t: float) -> float: ...
    @overload
    def curvature(self, t: npt.NDArray[Any]) -> FloatArray: ...
    def curvature(self, t: Any) -> Any:
        """Curvature (signed in 2-D, unsigned in N-D; see :mod:`.geometry`)."""
        if isinstance(t, np.ndarray):
            idx, uu = self._locate_batch(t)
            _, vv, aa = self._batch(2, idx, uu)
            return geometry.curvature_batch(vv, aa).reshape(np.shape(t))
        i, u = self._locate(t)
        _, v, a = self._scalar(2, i, u)
        return geometry.curvature_scalar(v, a)

    # -- shape facts -----------------------------------------------------------------------
    @property
    def dim(self) -> int:
        """Number of coordinates of a point."""
        return self._dim

    @property
    def degree(self) -> int:
        """Degree of the numerator and denominator polynomials."""
        return self._poly.deg

    @property
    def homogeneous_coefficients(self) -> FloatArray:
        """Read-only power coefficients of ``(N, w)`` per segment ``(n_seg, deg+1, dim+1)``."""
        return self._poly.coefs[0]

    def _quotient_derivative(self, i: int, d: int) -> FloatArray:
        """Coefficients of ``N_d' w − N_d w'`` on segment ``i`` (the numerator of x_d')."""
        c = self._poly.coefs[0][i]
        Nd, w = c[:, d], c[:, -1]
        k = np.arange(1.0, c.shape[0])
        out: FloatArray = np.convolve(Nd[1:] * k, w) - np.convolve(Nd, w[1:] * k)
        return out

    def bbox(self) -> tuple[Point, Point]:
        """Tight axis-aligned box ``(lower, upper)``: ends and roots of ``N_d' w − N_d w'``."""
        lo = [min(r) for r in zip(*self._starts, *self._ends, strict=True)]
        hi = [max(r) for r in zip(*self._starts, *self._ends, strict=True)]
        for i in range(self._n):
            for d in range(self._dim):
                for r in geometry.roots_unit(self._quotient_derivative(i, d).tolist()):
                    x = self._scalar(0, i, r)[0][d]
                    lo[d], hi[d] = min(lo[d], x), max(hi[d], x)
        return tuple(lo), tuple(hi)

    def _closest(self, point: Any) -> tuple[int, float, float]:
        q = as_point("point", point, self._dim)
        best = (0, 0.0, math.inf)
        for i in range(self._n):
            c = self._poly.coefs[0][i]
            w = c[:, -1]
            g = sum(  # Σ_d (N_d − q_d w)(N_d' w − N_d w'), all of degree 3·deg − 2
                np.convolve(c[:, d] - q[d] * w, self._quotient_derivative(i, d))
                for d in range(self._dim)
            )
            for u in [0.0, *geometry.roots_unit(np.atleast_1d(g).tolist()), 1.0]:
                dist = math.dist(self._scalar(0, i, u)[0], q)
                if dist < best[2]:
                    best = (i, u, dist)
        return best

    # -- arc length ------------------------------------------------------------------------
    def _speed_batch(self, idx: Any, u: FloatArray) -> FloatArray:
        v = self._batch(1, idx, u)[1]
        squares = np.einsum("md,md->m", v, v)
        if squares.size and squares.min() < _SQUARE_FLOOR:  # squares underflow: as the
            hyp: FloatArray = np.hypot.reduce(v, axis=1)  # scalar path, without squaring
            return hyp
        out: FloatArray = np.sqrt(squares)
        return out

    def _speed_scalar(self, i: int, u: float) -> float:
        return math.hypot(*self._scalar(1, i, u)[1])

    def _table(self) -> SpeedArc:
        if self._arc is None:
            self._arc = SpeedArc(self._speed_batch, self._speed_scalar, self._n)
        return self._arc

    @property
    def length(self) -> float:
        """Arc length ``∫|P'|`` (adaptive Gauss–Legendre, :mod:`._speedarc`)."""
        return self._table().length

    @overload
    def distance_at(self, t: float) -> float: ...
    @overload
    def distance_at(self, t: npt.NDArray[Any]) -> FloatArray: ...
    def distance_at(self, t: Any) -> Any:
        """Arc length from the start to ``t``."""
        arc = self._table()
        if isinstance(t, np.ndarray):
            idx, uu = self._locate_batch(t)
            return arc.distance_batch(self._speed_batch, idx, uu).reshape(np.shape(t))
        return arc.distance(*self._locate(t))

    def _check_s(self, s: Any) -> Any:
        L = self._table().length
        if isinstance(s, np.ndarray):
            arr = finite_array("s", s).ravel()
            bad = (arr < -END_DUST * L) | (arr > L * (1.0 + END_DUST))
            if bad.any():
                raise ValueError(f"s must be in [0, length={L!r}], got {float(arr[bad][0])!r}")
            return np.clip(arr, 0.0, L)
        x = real("s", s)
        if not -END_DUST * L <= x <= L * (1.0 + END_DUST):
            raise ValueError(f"s must be in [0, length={L!r}], got {s!r}")
        return min(max(x, 0.0), L)

    @overload
    def t_at_distance(self, s: float) -> float: ...
    @overload
    def t_at_distance(self, s: npt.NDArray[Any]) -> FloatArray: ...
    def t_at_distance(self, s: Any) -> Any:
        """The parameter at arc length ``s`` (Newton on the quadrature, bisection-guarded)."""
        arc, x = self._table(), self._check_s(s)
        if isinstance(s, np.ndarray):
            idx, uu = arc.invert_batch(self._speed_batch, x)
            return (idx + uu).reshape(np.shape(s))
        i, u = arc.invert(x)
        return i + u

    @overload
    def point_at_distance(self, s: float) -> tuple[float, ...]: ...
    @overload
    def point_at_distance(self, s: npt.NDArray[Any]) -> FloatArray: ...
    def point_at_distance(self, s: Any) -> Any:
        """The point at arc length ``s``; exact end points at 0 and ``length``."""
        arc, x = self._table(), self._check_s(s)
        if isinstance(s, np.ndarray):
            idx, uu = arc.invert_batch(self._speed_batch, x)
            return self._batch(0, idx, uu)[0].reshape(*np.shape(s), self._dim)
        i, u = arc.invert(x)
        return self._scalar(0, i, u)[0]

    def sub(self, d0: float, d1: float) -> RationalCurve:
        """The part between arc distances ``0 <= d0 < d1 <= length``, of the same kind
        (``split`` twice, :mod:`tweenlib.curves.editing`)."""
        piece: RationalCurve = editing.sub_by_distance(self, self._n, d0, d1)
        return piece

    def split(self, t: Any) -> tuple[RationalCurve, RationalCurve]:
        """``(left, right)`` at ``t`` (overridden by each rational kind)."""
        raise TypeError(f"{type(self).__name__} cannot be split")

    def sample(self, n: int, by: str = "distance") -> FloatArray:
        """``n >= 2`` points from start to end, evenly spaced in ``"distance"`` or ``"t"``."""
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
            raise ValueError(f"n must be an integer >= 2, got {n!r}")
        if by == "distance":
            out: FloatArray = self.point_at_distance(np.linspace(0.0, self.length, int(n)))
            return out
        if by == "t":
            grid: FloatArray = self.evaluate(np.linspace(0.0, float(self._n), int(n)))
            return grid
        near = suggest(by, ("distance", "t"), 2, cutoff=0.0)
        raise ValueError(f"by must be 'distance' or 't', got {by!r}; did you mean {near}?")


class RationalBezier(RationalCurve):
    """One rational Bezier curve: ``points`` ``(n + 1, dim)`` and positive ``weights``.

    ``t`` in [0, 1]; all weights equal give the ordinary Bezier curve. A quadratic with
    weights ``(1, cos(θ/2), 1)`` on an isosceles control triangle is an exact circular arc
    of angle θ (Farin, ch. "Conics").

    >>> c = RationalBezier([(0, 0), (1, 2), (2, 0)], [1, 1, 1])
    >>> c(0.5), c.closest((1, 5))
    ((1.0, 1.0), 0.5)
    """

    __slots__ = ("_pts", "_w")

    def __init__(self, points: PointsLike, weights: npt.ArrayLike) -> None:
        pts = as_points("points", points, 2)
        w = check_weights(weights, pts.shape[0])
        homog = np.column_stack([pts * w[:, None], w])
        self._init_rational(power_from_bezier(homog[None]), pts[:1], pts[-1:])
        self._pts, self._w = read_only(pts), read_only(w)

    @property
    def points(self) -> FloatArray:
        """Read-only control points ``(n + 1, dim)``."""
        return self._pts

    @property
    def weights(self) -> FloatArray:
        """Read-only weights ``(n + 1,)``."""
        return self._w

    def closest(self, point: Any) -> float:
        """The ``t`` of the curve point nearest to ``point`` (roots of a polynomial)."""
        return self._closest(point)[1]

    def split(self, t: Any) -> tuple[RationalBezier, RationalBezier]:
        """``(left, right)`` at ``t`` in [0, 1]: de Casteljau on the homogeneous points
        ``(w P, w)``, projected back, so both halves are rational Beziers on the same curve
        (``left(u) = self(t·u)``, ``right(u) = self(t + (1 − t)·u)``; weights stay > 0).

        >>> left, right = RationalBezier([(1, 0), (1, 1), (0, 1)], [1, 2 ** -0.5, 1]).split(0.5)
        >>> [round(x, 15) for x in left(1.0)] == [round(x, 15) for x in right(0.0)]
        True
        """
        x = real("t", t)
        if not 0.0 <= x <= 1.0:
            raise ValueError(f"t must be in [0, 1], got {t!r}")
        homog = np.column_stack([self._pts * self._w[:, None], self._w])
        halves = [RationalBezier(h[:, :-1] / h[:, -1:], h[:, -1]) for h in split_at(homog, x)]
        return halves[0], halves[1]

    def reversed(self) -> RationalBezier:
        """The same curve run backwards (points and weights reversed): ``rev(t) = self(1 − t)``."""
        return RationalBezier(self._pts[::-1], self._w[::-1])

    def constructor_args(self) -> dict[str, object]:
        """``{"points", "weights"}``: ``RationalBezier(**args)`` rebuilds it exactly."""
        return {"points": self._pts, "weights": self._w}

    def __repr__(self) -> str:
        return f"RationalBezier({self._pts.tolist()!r}, {self._w.tolist()!r})"
