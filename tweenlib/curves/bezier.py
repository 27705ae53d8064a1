"""Bezier curves of any degree and Bezier splines (chains of them).

A Bezier curve of degree n with control points P_0..P_n is a blend of blends: de Casteljau's
recursion ``P_j^(r) = (1 − t) P_j^(r−1) + t P_{j+1}^(r−1)`` ends in the point ``P_0^(n)``.
Expanded, it is the Bernstein form

    P(t) = Σ_k C(n, k) (1 − t)^(n−k) t^k P_k.

Both are available (:meth:`Bezier.de_casteljau`, :meth:`Bezier.bernstein`); ordinary
evaluation goes through the shared power-basis path of :mod:`tweenlib.curves.base`, and all
three agree (tested). The curve starts at P_0 and ends at P_n exactly.

Splines (:class:`BezierSpline`), the constructors ``BSpline`` builds on::

    BezierSpline(points, degree=3, *, closed=False)   # flat list, shared knot points:
        # open: len(points) == degree * n_seg + 1; closed: degree * n_seg (wraps to points[0])
    BezierSpline(curves)                              # a list of Bezier curves, one degree
    BezierSpline.from_segments(ctrl, *, closed=False, times=None)
                                                      # ctrl: (n_seg, degree + 1, dim), any
                                                      # degree >= 1; segment i+1 must start
                                                      # where i ends (within 1e-9 × extent)
    BezierSpline.from_curves(curves, *, closed=False)
    BezierSpline.from_spline(spline)                  # any Spline, as Bezier segments
    self._init_segments(ctrl, closed)                 # the same, from a subclass __init__
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Sequence
from math import comb
from typing import Any

import numpy as np
import numpy.typing as npt

from tweenlib._validate import finite_array, real
from tweenlib.curves import editing
from tweenlib.curves._input import as_named_points, as_points, read_only
from tweenlib.curves._keyframes import Keyframed, KeyTimes
from tweenlib.curves._poly import bezier_from_power, power_from_bezier
from tweenlib.curves.base import Curve, Spline
from tweenlib.typing import FloatArray, PointLike, PointsLike

__all__ = [
    "Bezier",
    "BezierSpline",
    "CubicBezier",
    "LinearBezier",
    "QuadraticBezier",
    "bezier_control_points",
    "bezier_curve",
]

#: Gap allowed between consecutive segments of a spline, relative to its extent.
JOIN_RTOL = 1e-9


def _unit_t(t: Any) -> float:
    x = real("t", t)
    if not 0.0 <= x <= 1.0:
        raise ValueError(f"t must be in [0, 1], got {t!r}")
    return x


def _unit_array(t: Any) -> FloatArray:
    arr = finite_array("t", t).ravel()
    bad = (arr < 0.0) | (arr > 1.0)
    if bad.any():
        raise ValueError(f"t must be in [0, 1], got {float(arr[bad][0])!r}")
    return arr


class Bezier(Curve):
    """Bezier curve of any degree n >= 1 from n + 1 control points (rows, any dimension).

    >>> c = Bezier([(0, 0), (1, 2), (3, 2), (4, 0)])
    >>> c(0.5)
    (2.0, 1.5)
    >>> c.de_casteljau(0.5) == c.bernstein(0.5) == c(0.5)
    True
    """

    __slots__ = ("_pts",)

    def __init__(self, points: Sequence[PointLike] | FloatArray) -> None:
        self._set_points(as_points("points", points, 2))

    def _set_points(self, pts: FloatArray, rel: FloatArray | None = None) -> None:
        self._pts = read_only(pts)
        self._init_poly(power_from_bezier(pts[None], None if rel is None else rel[None]), pts[-1:])

    @classmethod
    def _from_points(cls, pts: FloatArray, rel: FloatArray | None = None) -> Bezier:
        """A curve of this class from checked control points (skips the named signature).

        ``rel``: the same points less an origin, unrounded (see ``power_from_bezier``), for
        a curve derived from another far from the origin (split, elevate).
        """
        obj = cls.__new__(cls)
        Bezier._set_points(obj, np.array(pts, dtype=np.float64), rel)
        return obj

    @property
    def points(self) -> FloatArray:
        """Read-only control points ``(degree + 1, dim)``."""
        return self._pts

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self._pts.tolist()!r})"

    def constructor_args(self) -> dict[str, object]:
        """Keyword arguments that rebuild this curve exactly: ``type(self)(**args)``
        (:mod:`tweenlib.curves.serialize`).

        >>> Bezier([(0, 0), (1, 2), (2, 0)]).constructor_args()["points"].tolist()
        [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]
        """
        return {"points": self._pts}

    def de_casteljau(self, t: Any) -> Any:
        """The point by repeated lerps (blends of blends); float -> tuple, array -> rows."""
        if isinstance(t, np.ndarray):
            tt = _unit_array(t)[:, None, None]
            layer = np.broadcast_to(self._pts, (tt.shape[0], *self._pts.shape))
            while layer.shape[1] > 1:
                layer = (1.0 - tt) * layer[:, :-1] + tt * layer[:, 1:]
            return layer[:, 0].reshape(*np.shape(t), self.dim)
        x = _unit_t(t)
        s = 1.0 - x
        pts = [tuple(p) for p in self._pts.tolist()]
        while len(pts) > 1:
            pts = [
                tuple(s * a + x * b for a, b in zip(p, q, strict=True))
                for p, q in itertools.pairwise(pts)
            ]
        return pts[0]

    def bernstein(self, t: Any) -> Any:
        """The point by the Bernstein sum Σ C(n,k) (1−t)^(n−k) t^k P_k."""
        n = self.degree
        if isinstance(t, np.ndarray):
            tt = _unit_array(t)[:, None]
            k = np.arange(n + 1)
            basis = np.array([comb(n, j) for j in k]) * (1.0 - tt) ** (n - k) * tt**k
            return (basis @ self._pts).reshape(*np.shape(t), self.dim)
        x = _unit_t(t)
        s = 1.0 - x
        w = [comb(n, k) * s ** (n - k) * x**k for k in range(n + 1)]
        return tuple(
            sum(wk * p[d] for wk, p in zip(w, self._pts.tolist(), strict=True))
            for d in range(self.dim)
        )

    def split(self, t: Any) -> tuple[Bezier, Bezier]:
        """``(left, right)`` halves at ``t`` (de Casteljau's triangle), same class as self.

        left(u) = self(t·u) and right(u) = self(t + (1 − t)·u).
        """
        x = _unit_t(t)
        halves = []
        for pts in (self._pts, self._pts - self._pts[0]):  # absolute, and about P_0
            layers = [pts]
            while layers[-1].shape[0] > 1:
                p = layers[-1]
                layers.append((1.0 - x) * p[:-1] + x * p[1:])
            halves.append(
                (np.array([p[0] for p in layers]), np.array([p[-1] for p in reversed(layers)]))
            )
        (left, right), (rel_left, rel_right) = halves
        cls = type(self)
        return cls._from_points(left, rel_left), cls._from_points(right, rel_right)

    def elevate(self) -> Bezier:
        """The same curve with one degree more: Q_j = j/(n+1) P_{j−1} + (1 − j/(n+1)) P_j."""
        P, n = self._pts, self.degree
        j = (np.arange(1, n + 1) / (n + 1))[:, None]
        inner = P[1:] + j * (P[:-1] - P[1:])
        rel = P - P[0]  # the same about P_0: keeps the derivatives' precision far out
        rel_inner = rel[1:] + j * (rel[:-1] - rel[1:])
        pts = np.vstack([P[:1], inner, P[-1:]])
        cls = _BY_DEGREE.get(n + 1, Bezier)
        return cls._from_points(pts, np.vstack([rel[:1], rel_inner, rel[-1:]]))

    def reversed(self) -> Bezier:
        """The same curve run backwards (control points reversed): ``rev(t) = self(1 − t)``.

        >>> CubicBezier((0, 0), (1, 2), (3, 2), (4, 0)).reversed().points[0].tolist()
        [4.0, 0.0]
        """
        return type(self)._from_points(self._pts[::-1])


class LinearBezier(Bezier):
    """``P = (1 − t) A + t B``: a weighted average of A and B (one lerp).

    >>> LinearBezier((0, 0), (4, 8))(0.75)
    (3.0, 6.0)
    """

    __slots__ = ()

    def __init__(self, a: PointLike, b: PointLike) -> None:
        self._set_points(as_named_points([("a", a), ("b", b)]))

    def constructor_args(self) -> dict[str, object]:
        """``{"a": ..., "b": ...}``: ``LinearBezier(**args)`` rebuilds it exactly."""
        return dict(zip("ab", self._pts, strict=True))


class QuadraticBezier(Bezier):
    """``P = s²A + 2stB + t²C`` (s = 1 − t): a blend of the linear Beziers AB and BC.

    >>> QuadraticBezier((0, 0), (1, 2), (2, 0))(0.5)
    (1.0, 1.0)
    """

    __slots__ = ()

    def __init__(self, a: PointLike, b: PointLike, c: PointLike) -> None:
        self._set_points(as_named_points([("a", a), ("b", b), ("c", c)]))

    def constructor_args(self) -> dict[str, object]:
        """``{"a": ..., "b": ..., "c": ...}``: ``QuadraticBezier(**args)`` rebuilds it."""
        return dict(zip("abc", self._pts, strict=True))

    @classmethod
    def through(cls, a: PointLike, h: PointLike, c: PointLike) -> QuadraticBezier:
        """The quadratic through ``h`` at t = 0.5: guide point B = 2H − M, M = (A + C)/2.

        >>> QuadraticBezier.through((0, 0), (1, 1), (2, 0)).points[1].tolist()
        [1.0, 2.0]
        """
        P = as_named_points([("a", a), ("h", h), ("c", c)])
        B = 2.0 * P[1] - 0.5 * (P[0] + P[2])
        out = cls._from_points(np.array([P[0], B, P[2]]))
        assert isinstance(out, QuadraticBezier)
        return out


class CubicBezier(Bezier):
    """``P = s³A + 3s²tB + 3st²C + t³D`` (s = 1 − t).

    >>> CubicBezier((0, 0), (0, 1), (1, 1), (1, 0))(0.5)
    (0.5, 0.75)
    """

    __slots__ = ()

    def __init__(self, a: PointLike, b: PointLike, c: PointLike, d: PointLike) -> None:
        self._set_points(as_named_points([("a", a), ("b", b), ("c", c), ("d", d)]))

    def constructor_args(self) -> dict[str, object]:
        """``{"a": ..., "d": ...}``: ``CubicBezier(**args)`` rebuilds it exactly."""
        return dict(zip("abcd", self._pts, strict=True))

    def to_hermite(self) -> Any:
        """The same curve as a CubicHermite: U = 3(B − A), V = 3(D − C).

        >>> CubicBezier((0, 0), (1, 0), (2, 1), (3, 1)).to_hermite().u
        (3.0, 0.0)
        """
        from tweenlib.curves.hermite import CubicHermite  # hermite imports this module

        A, B, C, D = self._pts
        return CubicHermite(A, 3.0 * (B - A), D, 3.0 * (D - C))


_BY_DEGREE: dict[int, type[Bezier]] = {1: LinearBezier, 2: QuadraticBezier, 3: CubicBezier}


def bezier_curve(points: PointsLike) -> Bezier:
    """The most specific Bezier class for ``points`` (LinearBezier ... CubicBezier, Bezier).

    >>> type(bezier_curve([(0, 0), (1, 1), (2, 0)])).__name__
    'QuadraticBezier'
    """
    pts = as_points("points", points, 2)
    return _BY_DEGREE.get(pts.shape[0] - 1, Bezier)._from_points(pts)


def bezier_control_points(path: Curve | Spline) -> FloatArray:
    """The Bezier control points ``(n_segments, degree + 1, dim)`` of each segment of any
    polynomial curve or spline: its power coefficients converted (the inverse of the
    Bernstein expansion), each segment's ends exactly its start and end points. A curve is
    one segment.

    >>> from tweenlib.curves import CatmullRom
    >>> bezier_control_points(CatmullRom([(0, 0), (1, 1), (2, 0)]))[0].round(3).tolist()
    [[0.0, 0.0], [0.0, 0.0], [0.667, 1.0], [1.0, 1.0]]
    """
    if not isinstance(path, (Curve, Spline)):
        raise TypeError(f"path must be a Curve or Spline, got {path!r} ({type(path).__name__})")
    return _power_controls(path.coefficients, _segment_ends(path))[0]


def _segment_ends(path: Curve | Spline) -> FloatArray:
    """``(n_segments, dim)``: where each segment ends (exactly: the next knot, or the end)."""
    if isinstance(path, Spline):
        knots = path.knots
        return knots[1:] if not path.closed else np.roll(knots, -1, axis=0)
    return np.array([path.evaluate(1.0)], dtype=np.float64)


class BezierSpline(Keyframed, Spline):
    """A chain of Bezier segments of one degree sharing their knot points.

    ``BezierSpline(points, degree=3, closed=False)`` takes a flat list of control points
    (degree 1, 2 or 3): segment i uses ``points[degree*i : degree*i + degree + 1]``. A list of
    Bezier curves may be passed instead (their degree is used). See the module docstring for
    :meth:`from_segments` and the subclass hook :meth:`_init_segments`. ``times`` (one per
    knot point, strictly increasing) gives the knots keyframe times: ``at_time(τ)``
    reaches knot ``i`` at ``times[i]``, moving through each segment's parameter linearly.

    >>> s = BezierSpline([(0, 0), (1, 1), (2, 0), (3, -1), (4, 0)], degree=2)
    >>> s.n_segments, s(1.0), s.continuity()
    (2, (2.0, 0.0), [1])
    """

    __slots__ = ("_ctrl", "_keys")

    def __init__(
        self,
        points: PointsLike | Sequence[Bezier],
        degree: int | None = None,
        *,
        closed: bool = False,
        times: npt.ArrayLike | None = None,
    ) -> None:
        given: object = points  # (checked whatever a caller passes)
        if isinstance(given, (str, bytes)) or not isinstance(given, (np.ndarray, Iterable)):
            raise TypeError(
                f"points must be a sequence of points or of Bezier curves, got {points!r}"
            )
        seq: list[Any] | None = (
            list(given) if not isinstance(given, np.ndarray) else None  # iterators: once
        )
        if seq and any(isinstance(c, Bezier) for c in seq):
            if degree is not None and degree != seq[0].degree:
                raise ValueError(
                    f"degree={degree!r} does not match the curves' degree {seq[0].degree}"
                )
            self._init_segments(_stack_curves("points", seq), closed)
        else:
            flat: Any = points if seq is None else seq
            self._init_segments(
                _flat_to_segments(flat, 3 if degree is None else degree, closed), closed
            )
        if times is not None:
            self._keys = KeyTimes("times", times, self._n + 1, bool(closed))

    @classmethod
    def from_segments(
        cls, ctrl: npt.ArrayLike, *, closed: bool = False, times: npt.ArrayLike | None = None
    ) -> BezierSpline:
        """A spline from per-segment control points ``ctrl`` of shape (n_seg, degree+1, dim)
        (any degree >= 1), with knot ``times`` as in the constructor."""
        obj = cls.__new__(cls)
        BezierSpline._init_segments(obj, ctrl, closed)
        if times is not None:
            obj._keys = KeyTimes("times", times, obj._n + 1, bool(closed))
        return obj

    @classmethod
    def from_curves(cls, curves: Sequence[Bezier], *, closed: bool = False) -> BezierSpline:
        """A spline from Bezier curves of one degree, each starting where the last ends."""
        return cls.from_segments(_stack_curves("curves", list(curves)), closed=closed)

    def _init_segments(
        self, ctrl: npt.ArrayLike, closed: bool = False, rel: FloatArray | None = None
    ) -> None:
        """Protected initialiser: check joins, snap their float dust, lower to polynomials.

        ``rel`` (trusted, from a lowering such as the B-spline's): the same points each less
        a per-segment origin, without the origin's rounding; the polynomials' derivatives
        are then built from its differences (see ``power_from_bezier``).
        """
        arr = (
            np.array(ctrl, dtype=np.float64)
            if not isinstance(ctrl, np.ndarray)
            else (ctrl.astype(np.float64, copy=True))
        )
        if arr.ndim != 3 or arr.shape[0] < 1 or arr.shape[1] < 2 or arr.shape[2] < 1:
            raise ValueError(
                f"ctrl must have shape (n_seg >= 1, degree + 1 >= 2, dim >= 1), got {arr.shape}"
            )
        if not np.isfinite(arr).all():
            i = int(np.argwhere(~np.isfinite(arr))[0, 0])
            raise ValueError(f"ctrl[{i}] must be finite, got {arr[i].tolist()!r}")
        _check_joins(arr, bool(closed))
        self._ctrl = read_only(arr)
        self._init_poly(power_from_bezier(arr, rel), arr[:, -1], closed)
        self._keys = KeyTimes.uniform(arr.shape[0] + 1, bool(closed))

    @property
    def control_points(self) -> FloatArray:
        """Read-only per-segment control points ``(n_seg, degree + 1, dim)``."""
        return self._ctrl

    @property
    def points(self) -> FloatArray:
        """The flat control-point list (shared knots once; closed: without the repeat)."""
        c = self._ctrl
        flat = np.vstack([c[:, :-1].reshape(-1, self.dim), c[-1:, -1]])
        return read_only(flat[:-1] if self._closed else flat)

    def _make_segment(self, i: int) -> Curve:
        return self._bezier_segment(self._ctrl[i], i)

    def constructor_args(self) -> dict[str, object]:
        """Keyword arguments that rebuild this spline exactly:
        ``BezierSpline.from_segments(**args)`` (``ctrl``, ``closed``, ``times``).

        >>> BezierSpline([(0, 0), (1, 1), (2, 0)], degree=2).constructor_args()["closed"]
        False
        """
        times = None if self._keys.is_uniform else self._keys.values
        return {"ctrl": self._ctrl, "closed": self._closed, "times": times}

    def __repr__(self) -> str:
        """The call that rebuilds it: ``from_segments`` with the control points, closedness
        and keyframe times (left out when they are ``0, 1, …``), each float by its shortest
        ``repr``, so ``eval`` gives the same control points, times and closedness to the bit.

        The coefficients are then bit for bit those of a spline made from its control points
        (the constructor, :meth:`from_segments`, :meth:`from_curves`). A spline made by
        :meth:`split`, :meth:`reversed` or :meth:`from_spline` computed its coefficients from
        differences taken before the segment's start was added in, which its control points
        do not record; the rebuilt one's agree to rounding: within ``4**(degree + 1) · eps ·
        M`` (eps = 2**-52, M the largest control-point coordinate of the spline and of those
        it was cut from, whose rounding its coefficients carry; tested up to degree 5), as
        :func:`~tweenlib.curves.serialize.from_dict` gives them.

        >>> s = BezierSpline([(0, 0), (1, 1), (2, 0), (3, -1), (4, 0)], 2, times=[0, 0.5, 2])
        >>> r = repr(s.split(1.5)[1])
        >>> r[r.index("closed") :]
        'closed=False, times=[1.25, 2.0])'
        >>> eval(r).times.tolist()
        [1.25, 2.0]
        """
        times = "" if self._keys.is_uniform else f", times={self._keys.values.tolist()!r}"
        return (
            f"{type(self).__name__}.from_segments({self._ctrl.tolist()!r}, "
            f"closed={self._closed}{times})"
        )

    @classmethod
    def from_spline(cls, spline: Spline) -> BezierSpline:
        """Any spline as a BezierSpline of its degree: the same segments, ``spline_t`` and
        keyframe times (what ``split``, ``sub`` and ``join`` give for kinds that cannot stay
        themselves).

        >>> from tweenlib.curves import CatmullRom
        >>> BezierSpline.from_spline(CatmullRom([(0, 0), (1, 1), (2, 0)])).points.round(3).tolist()
        [[0.0, 0.0], [0.0, 0.0], [0.667, 1.0], [1.0, 1.0], [1.333, 1.0], [2.0, 0.0], [2.0, 0.0]]
        """
        if not isinstance(spline, Spline):
            raise TypeError(f"spline must be a Spline, got {spline!r}")
        times = spline.times if isinstance(spline, Keyframed) else None
        ctrl, rel = _power_controls(spline.coefficients, _segment_ends(spline))
        return _spline(ctrl, rel, spline.closed, times)

    def split(self, spline_t: Any) -> tuple[BezierSpline, BezierSpline]:
        """``(left, right)`` open BezierSplines cut at ``0 < spline_t < n_segments`` (the
        segment there cut in the power basis; parameters and times as in
        :mod:`tweenlib.curves.editing`). A closed spline is cut open at 0 too.

        >>> left, right = BezierSpline([(0, 0), (1, 1), (2, 0), (3, -1), (4, 0)], 2).split(1.5)
        >>> left.n_segments, right.n_segments, left(2.0) == right(0.0)
        (2, 1, True)
        """
        i, u = editing.cut_at(self._n, spline_t)
        (lc, le), (rc, re) = editing.split_segments(self._poly.coefs[0], self._poly.ends, i, u)
        lt, rt = editing.split_times(self._keys.values, i, u)
        (lp, lr), (rp, rr) = _power_controls(lc, le), _power_controls(rc, re)
        cut = int(u != 0.0)
        lp[:i], rp[cut:] = self._ctrl[:i], self._ctrl[i + cut :]  # untouched: bit for bit
        return _spline(lp, lr, False, lt), _spline(rp, rr, False, rt)

    def reversed(self) -> BezierSpline:
        """The same points run backwards: ``rev(s) = self(n_segments − s)``, times reflected;
        a closed spline keeps its start point.

        >>> BezierSpline([(0, 0), (1, 1), (2, 0)], 2).reversed().points.tolist()
        [[2.0, 0.0], [1.0, 1.0], [0.0, 0.0]]
        """
        rel = _power_controls(self._poly.coefs[0], self._poly.ends)[1][::-1, ::-1]
        times = editing.reversed_times(self._keys.values)
        return _spline(self._ctrl[::-1, ::-1], rel, self._closed, times)


def _power_controls(coef: FloatArray, ends: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``(ctrl, rel)``: Bezier control points of power coefficients with the exact ends, and
    the same less each segment's start, taken from the coefficients (which keep them
    precise far from the origin: only ``coef_0`` is absolute)."""
    rel_coef = coef.copy()
    rel_coef[:, 0] = 0.0
    rel = bezier_from_power(rel_coef)
    ctrl = rel + coef[:, :1]
    ctrl[:, 0], ctrl[:, -1] = coef[:, 0], ends
    return ctrl, rel


def _spline(ctrl: FloatArray, rel: FloatArray, closed: bool, times: Any) -> BezierSpline:
    """A BezierSpline from checked pieces (``rel`` as in ``_init_segments``) and times."""
    obj = BezierSpline.__new__(BezierSpline)
    obj._init_segments(ctrl, closed, rel)
    if times is not None:
        obj._keys = KeyTimes("times", times, obj._n + 1, closed)
    return obj


def _stack_curves(name: str, curves: list[Any]) -> FloatArray:
    if not curves:
        raise ValueError(f"{name} needs at least one Bezier curve, got []")
    deg = None
    for i, c in enumerate(curves):
        if not isinstance(c, Bezier):
            raise TypeError(f"{name}[{i}] must be a Bezier curve, got {c!r}")
        deg = c.degree if deg is None else deg
        if c.degree != deg:
            raise ValueError(f"{name}[{i}] has degree {c.degree} but {name}[0] has {deg}")
        if c.dim != curves[0].dim:
            raise ValueError(f"{name}[{i}] has dim {c.dim} but {name}[0] has {curves[0].dim}")
    return np.stack([c.points for c in curves])


def _flat_to_segments(points: Any, degree: Any, closed: bool) -> FloatArray:
    if isinstance(degree, bool) or degree not in (1, 2, 3):
        raise ValueError(f"degree must be 1, 2 or 3 for a flat point list, got {degree!r}")
    pts = as_points("points", points, 2)
    n = pts.shape[0]
    if closed:
        if n % degree or n < 2:
            raise ValueError(
                f"a closed degree-{degree} BezierSpline needs a multiple of {degree} points "
                f"(>= 2), got {n}"
            )
        pts = np.vstack([pts, pts[:1]])
    elif (n - 1) % degree or n < degree + 1:
        raise ValueError(
            f"a degree-{degree} BezierSpline needs {degree}·n_segments + 1 points "
            f"({', '.join(str(degree * k + 1) for k in (1, 2, 3))}, ...), got {n}"
        )
    n_seg = (pts.shape[0] - 1) // degree
    return np.stack([pts[degree * i : degree * i + degree + 1] for i in range(n_seg)])


def _check_joins(arr: FloatArray, closed: bool) -> None:
    """Raise if a segment does not start where the last ends; snap the dust if it does."""
    flat = arr.reshape(-1, arr.shape[2])
    # relative to the spread and to the size of the coordinates: rounding in a lowering
    # (B-spline -> Bezier) leaves ulps of the coordinates even where all points coincide
    scale = max(float(np.ptp(flat, axis=0).max()), float(np.abs(flat).max()), 1e-300)
    tol = JOIN_RTOL * scale
    pairs = [(i, i + 1) for i in range(arr.shape[0] - 1)]
    if closed:
        pairs.append((arr.shape[0] - 1, 0))
    for i, j in pairs:
        gap = float(np.abs(arr[i, -1] - arr[j, 0]).max())
        if gap > tol:
            raise ValueError(
                f"segment {j} must start where segment {i} ends: {arr[j, 0].tolist()!r} != "
                f"{arr[i, -1].tolist()!r} (closed={closed})"
            )
        arr[i, -1] = arr[j, 0]  # shared knot, bit for bit (start points stay as given)
