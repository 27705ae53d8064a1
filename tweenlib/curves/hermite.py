"""Cubic Hermite curves and splines: ends and velocities in, smooth C1 curves out.

One segment from A (velocity U) to D (velocity V), s = 1 − t, uses the cubic Hermite basis

    P(t) = s²(1 + 2t)·A + t²(1 + 2s)·D + s²t·U − st²·V

(mind the last sign: with ``+ st²·V`` the velocity at D would be −V). In the power basis:
P = A + U t + (3(D − A) − 2U − V) t² + (2(A − D) + U + V) t³. It equals the cubic Bezier
with B = A + U/3 and C = D − V/3 (:meth:`CubicHermite.to_bezier`).

Splines, and the hook the Catmull-Rom / Cardinal / Kochanek–Bartels types build on::

    HermiteSpline(points, velocities, *, closed=False, times=None)   # outgoing == incoming
    HermiteSpline.from_tangents(points, outgoing, incoming, *, closed=False, times=None)
    self._init_hermite(points, outgoing, incoming, closed)  # from a subclass __init__

``points``, ``outgoing``, ``incoming``: (n, dim) arrays (or sequences). Segment i runs from
points[i] leaving with velocity outgoing[i] to points[(i + 1) % n] arriving with velocity
incoming[(i + 1) % n]; velocities are dP/d(spline_t), one spline_t unit per segment. Open
splines have n − 1 segments (incoming[0] and outgoing[n − 1] unused), closed ones n.

Every HermiteSpline, however made (``split``, ``reversed``, ``from_tangents``), has a
description that rebuilds it bit for bit, which its ``repr`` and ``to_dict()`` give: the
constructor's where each point has one velocity (:attr:`HermiteSpline.velocities_agree`),
otherwise ``from_tangents``'s.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from tweenlib._validate import real
from tweenlib.curves import editing
from tweenlib.curves._input import as_named_points, as_points, read_only
from tweenlib.curves._keyframes import Keyframed, KeyTimes
from tweenlib.curves.base import Curve, Spline
from tweenlib.curves.bezier import BezierSpline, CubicBezier
from tweenlib.typing import FloatArray, PointLike, PointsLike

__all__ = ["CubicHermite", "HermiteSpline", "hermite_coefficients"]


def hermite_coefficients(A: FloatArray, U: FloatArray, D: FloatArray, V: FloatArray) -> FloatArray:
    """Power coefficients ``(n_seg, 4, dim)`` of Hermite segments given as (n_seg, dim) rows.

    >>> hermite_coefficients(*(np.array([[x]]) for x in (0.0, 1.0, 1.0, 1.0)))[0, :, 0].tolist()
    [0.0, 1.0, 0.0, 0.0]
    """
    c2 = 3.0 * (D - A) - 2.0 * U - V
    c3 = 2.0 * (A - D) + U + V
    return np.stack([A, U, c2, c3], axis=1)


class CubicHermite(Curve):
    """Cubic from ``a`` (velocity ``u``) to ``d`` (velocity ``v``); see the module formula.

    >>> h = CubicHermite((0, 0), (3, 0), (3, 3), (0, 3))
    >>> h(0.0), h(1.0), h.velocity(1.0)
    ((0.0, 0.0), (3.0, 3.0), (0.0, 3.0))
    """

    __slots__ = ("_auDv",)

    def __init__(self, a: PointLike, u: PointLike, d: PointLike, v: PointLike) -> None:
        P = as_named_points([("a", a), ("u", u), ("d", d), ("v", v)])
        self._set(P)

    def _set(self, P: FloatArray) -> None:
        self._auDv = read_only(P)
        A, U, D, V = (row[None] for row in P)
        self._init_poly(hermite_coefficients(A, U, D, V), D)

    @property
    def a(self) -> tuple[float, ...]:
        """Start point A."""
        return tuple(self._auDv[0].tolist())

    @property
    def u(self) -> tuple[float, ...]:
        """Start velocity U (dP/dt at t = 0)."""
        return tuple(self._auDv[1].tolist())

    @property
    def d(self) -> tuple[float, ...]:
        """End point D."""
        return tuple(self._auDv[2].tolist())

    @property
    def v(self) -> tuple[float, ...]:
        """End velocity V (dP/dt at t = 1)."""
        return tuple(self._auDv[3].tolist())

    def __repr__(self) -> str:
        return f"CubicHermite({self.a!r}, {self.u!r}, {self.d!r}, {self.v!r})"

    def constructor_args(self) -> dict[str, object]:
        """``{"a", "u", "d", "v"}``: ``CubicHermite(**args)`` rebuilds it exactly."""
        return dict(zip("audv", self._auDv, strict=True))

    def basis(self, t: float) -> tuple[float, ...]:
        """The point by the Hermite basis itself (an independent check of the evaluation)."""
        x = real("t", t)
        s = 1.0 - x
        w = (s * s * (1 + 2 * x), s * s * x, x * x * (1 + 2 * s), -s * x * x)
        rows = self._auDv.tolist()
        return tuple(
            sum(wk * r[k] for wk, r in zip(w, rows, strict=True)) for k in range(self.dim)
        )

    def to_bezier(self) -> CubicBezier:
        """The same curve as a CubicBezier: B = A + U/3, C = D − V/3.

        >>> CubicHermite((0, 0), (3, 0), (3, 1), (3, 0)).to_bezier().points.tolist()
        [[0.0, 0.0], [1.0, 0.0], [2.0, 1.0], [3.0, 1.0]]
        """
        A, U, D, V = self._auDv
        return CubicBezier(A, A + U / 3.0, D - V / 3.0, D)

    def split(self, t: Any) -> tuple[CubicHermite, CubicHermite]:
        """``(left, right)`` at ``t``: left(w) = P(t·w), right(w) = P(t + (1 − t)·w).

        The chain rule scales the velocities: left has U·t and P'(t)·t, right P'(t)·(1 − t)
        and V·(1 − t).
        """
        x = real("t", t)
        if not 0.0 <= x <= 1.0:
            raise ValueError(f"t must be in [0, 1], got {t!r}")
        A, U, D, V = self._auDv
        M, W = np.array(self.curve(x)), np.array(self.velocity(x))
        left, right = CubicHermite.__new__(CubicHermite), CubicHermite.__new__(CubicHermite)
        left._set(np.array([A, U * x, M, W * x]))
        right._set(np.array([M, W * (1.0 - x), D, V * (1.0 - x)]))
        return left, right

    def reversed(self) -> CubicHermite:
        """The same curve run backwards, ``rev(t) = self(1 − t)``: from D with −V to A with −U.

        >>> CubicHermite((0, 0), (3, 0), (3, 3), (0, 3)).reversed().u
        (-0.0, -3.0)
        """
        A, U, D, V = self._auDv
        rev = CubicHermite.__new__(CubicHermite)
        rev._set(np.array([D, -V, A, -U]))
        return rev


class HermiteSpline(Keyframed, Spline):
    """A chain of cubic Hermite segments through ``points`` with given ``velocities``.

    ``velocities[i]`` is dP/d(spline_t) at ``points[i]`` (one spline_t unit per segment), so
    the spline is C1 at every knot. With ``times`` (strictly increasing, one per point;
    closed: one more, back at the first) the velocities are dP/d(time) instead, as scipy's
    ``CubicHermiteSpline(times, points, velocities)``, and ``at_time(τ)`` passes each point
    at its time (:mod:`tweenlib.curves._keyframes`). See the module docstring for the
    subclass hooks.

    >>> s = HermiteSpline([(0, 0), (1, 1), (2, 0)], [(1, 0), (1, 0), (0, -1)])
    >>> s(1.0), s.velocity(1.0), s.continuity()
    ((1.0, 1.0), (1.0, 0.0), [1])
    """

    __slots__ = ("_given_velocities", "_in", "_keys", "_out", "_pts")

    def __init__(
        self,
        points: PointsLike,
        velocities: PointsLike,
        *,
        closed: bool = False,
        times: npt.ArrayLike | None = None,
    ) -> None:
        vel = as_points("velocities", velocities)
        if times is None:
            self._init_hermite(points, vel, vel, closed)
            self._given_velocities = self._out
            return
        n = len(as_points("points", points, 2))
        keys = KeyTimes("times", times, n + 1 if closed else n, bool(closed))
        if vel.shape[0] != n:
            raise ValueError(f"velocities must have one vector per point: {n}, got {vel.shape[0]}")
        after, before = keys.velocity_scales()  # chain rule: per unit of spline_t = h × per time
        self._init_hermite(points, vel * after[:, None], vel * before[:, None], closed, keys)
        self._given_velocities = read_only(vel)  # per unit of time: the scaled ones are not

    @staticmethod
    def from_tangents(
        points: PointsLike,
        outgoing: PointsLike,
        incoming: PointsLike,
        *,
        closed: bool = False,
        times: npt.ArrayLike | None = None,
    ) -> HermiteSpline:
        """A HermiteSpline whose velocity may change at a knot (an animation editor's
        "broken" tangents): segment ``i`` leaves ``points[i]`` with ``outgoing[i]`` and
        arrives at the next point with its ``incoming``, each ``(n, dim)`` like ``points``
        (open: ``incoming[0]`` and ``outgoing[-1]`` unused, kept as given). The spline is C0
        where the two differ, C1 where they agree. Always a HermiteSpline, also called on a
        subclass.

        The velocities are per unit of ``spline_t``, as the :attr:`outgoing` and
        :attr:`incoming` properties give them, also with ``times`` (as in the constructor:
        one per point, closed one more), which then only set the keyframe times
        (``at_time``); so ``from_tangents(**s.from_tangents_args())`` rebuilds any
        HermiteSpline ``s``. (The constructor's ``velocities`` are per unit of time when it
        is given times, scaled by the widths of the segments either side.)

        >>> s = HermiteSpline.from_tangents(
        ...     [(0, 0), (1, 1), (2, 0)], outgoing=[(1, 0), (0, -1), (0, 0)],
        ...     incoming=[(0, 0), (0, 1), (1, 0)])
        >>> s.segments[0].v, s.segments[1].u, s.continuity()  # in at (1, 1), then out
        ((0.0, 1.0), (0.0, -1.0), [0])
        """
        obj = HermiteSpline.__new__(HermiteSpline)
        keys = None
        if times is not None:
            n = len(as_points("points", points, 2))
            keys = KeyTimes("times", times, n + 1 if closed else n, bool(closed))
        obj._init_hermite(points, outgoing, incoming, closed, keys)
        return obj

    def _init_hermite(
        self,
        points: PointsLike,
        outgoing: PointsLike,
        incoming: PointsLike,
        closed: bool,
        keys: KeyTimes | None = None,
    ) -> None:
        """Protected initialiser; the argument contract is in the module docstring.

        ``keys``: the knot times (default ``0, 1, …``: time is ``spline_t``)."""
        same = outgoing is incoming  # the public form: name the argument "velocities"
        pts = as_points("points", points, 2)
        out = as_points("outgoing", outgoing)
        inc = as_points("incoming", incoming)
        for name, arr in (("velocities" if same else "outgoing", out), ("incoming", inc)):
            if arr.shape != pts.shape:
                raise ValueError(
                    f"{name} must have one {pts.shape[1]}-D vector per point, shape "
                    f"{pts.shape}, got {arr.shape}"
                )
        n = pts.shape[0]
        seg = np.arange(n if closed else n - 1)
        nxt = (seg + 1) % n
        coef = hermite_coefficients(pts[seg], out[seg], pts[nxt], inc[nxt])
        self._pts, self._out, self._in = read_only(pts), read_only(out), read_only(inc)
        self._init_poly(coef, pts[nxt], closed)
        self._keys = keys if keys is not None else KeyTimes.uniform(seg.size + 1, bool(closed))

    @property
    def points(self) -> FloatArray:
        """Read-only points the spline passes through ``(n, dim)``."""
        return self._pts

    @property
    def velocities(self) -> FloatArray:
        """Read-only outgoing velocities ``(n, dim)`` per unit of ``spline_t``: the
        :attr:`outgoing` ones (equal to the incoming ones without times)."""
        return self._out

    @property
    def outgoing(self) -> FloatArray:
        """Read-only velocity leaving each point ``(n, dim)``."""
        return self._out

    @property
    def incoming(self) -> FloatArray:
        """Read-only velocity arriving at each point ``(n, dim)``."""
        return self._in

    @property
    def velocities_agree(self) -> bool:
        """Whether each point has one velocity, its incoming and outgoing ones the same
        (per unit of time when the spline has times) to the bit, so that the constructor
        rebuilds it (:meth:`constructor_args`); where they differ, :meth:`from_tangents`
        does (:meth:`from_tangents_args`).

        >>> s = HermiteSpline([(0, 0), (1, 1), (3, 0)], [(1, 0), (1, 1), (1, 0)])
        >>> left, right = s.split(1.5)
        >>> s.velocities_agree, left.velocities_agree, right.velocities_agree
        (True, True, True)
        >>> HermiteSpline.from_tangents(s.points, s.outgoing, -s.incoming).velocities_agree
        False
        """
        return self._constructor_velocities() is not None

    def _constructor_velocities(self) -> FloatArray | None:
        """The ``velocities`` that make the constructor rebuild this spline bit for bit
        (with its times, if not uniform), or None if there are none."""
        given: FloatArray | None = getattr(self, "_given_velocities", None)
        return self._keys.common_velocities(self._out, self._in) if given is None else given

    def _make_segment(self, i: int) -> CubicHermite:
        j = (i + 1) % self._pts.shape[0]
        seg = CubicHermite.__new__(CubicHermite)
        seg._set(np.array([self._pts[i], self._out[i], self._pts[j], self._in[j]]))
        return seg

    def _edit_form(self) -> Spline:
        """What ``split``, ``sub`` and ``reversed`` cut: a HermiteSpline itself; a kind built
        on it (the cardinal family, NaturalCubic, MonotoneCubic, ParametricCurve) as a
        BezierSpline, since its halves are no longer of its kind."""
        return self if type(self) is HermiteSpline else BezierSpline.from_spline(self)

    def split(self, spline_t: Any) -> tuple[Spline, Spline]:
        """``(left, right)`` at ``0 < spline_t < n_segments``: HermiteSplines for a
        HermiteSpline (the cut knot ``P(t)`` with ``P'(t)``, the cut segment's velocities
        scaled by the chain rule; :mod:`tweenlib.curves.editing`), BezierSplines for the
        kinds built on it. Both open; keyframe times are cut at the time of ``spline_t``.

        >>> s = HermiteSpline([(0, 0), (1, 1), (2, 0)], [(1, 0), (1, 0), (1, 0)])
        >>> left, right = s.split(0.5)
        >>> left.points.tolist(), right.velocities[0].tolist()
        ([[0.0, 0.0], [0.5, 0.5]], [0.5, 0.75])
        """
        form = self._edit_form()
        if form is not self:
            return form.split(spline_t)
        i, u = editing.cut_at(self._n, spline_t)
        knots = np.arange(self._n + 1) % self._pts.shape[0]  # closed: the first again at the end
        M, W = (np.array(self._poly.scalar(r, i, u)) for r in (0, 1))
        left, right = editing.hermite_halves(
            self._pts[knots], self._out[knots], self._in[knots], i, u, M, W
        )
        lt, rt = editing.split_times(self._keys.values, i, u)
        return _keyed(*left, False, lt), _keyed(*right, False, rt)

    def reversed(self) -> Spline:
        """The same points run backwards, ``rev(s) = self(n_segments − s)``: points reversed,
        each velocity negated with incoming and outgoing swapped, times reflected (a closed
        spline keeps its start). A kind built on HermiteSpline that has no reversed form of
        its own gives a BezierSpline.

        >>> HermiteSpline([(0, 0), (2, 0)], [(1, 0), (1, 0)]).reversed().velocities.tolist()
        [[-1.0, -0.0], [-1.0, -0.0]]
        """
        form = self._edit_form()
        if form is not self:
            return form.reversed()
        order = editing.reversed_order(self._pts.shape[0], self._closed)
        times = editing.reversed_times(self._keys.values)
        return _keyed(self._pts[order], -self._in[order], -self._out[order], self._closed, times)

    def constructor_args(self) -> dict[str, object]:
        """Keyword arguments that rebuild this spline exactly: ``type(self)(**args)``.

        A spline whose incoming and outgoing velocities differ somewhere
        (:attr:`velocities_agree` is False) has none: ``TypeError``; it is rebuilt by
        ``HermiteSpline.from_tangents(**s.from_tangents_args())``.

        >>> HermiteSpline([(0, 0), (1, 0)], [(1, 0), (1, 0)]).constructor_args()["closed"]
        False
        """
        vel = self._constructor_velocities()
        if vel is None:
            raise TypeError(
                f"this {type(self).__name__} has separate outgoing and incoming velocities, "
                "which its constructor does not take: HermiteSpline.from_tangents("
                "**spline.from_tangents_args()) rebuilds it"
            )
        times = None if self._keys.is_uniform else self._keys.values
        return {"points": self._pts, "velocities": vel, "closed": self._closed, "times": times}

    def from_tangents_args(self) -> dict[str, object]:
        """Keyword arguments with which :meth:`from_tangents` rebuilds this spline exactly
        (any HermiteSpline, whether its velocities agree or not; of a subclass, the same
        curve as a HermiteSpline): ``points``, ``outgoing``, ``incoming``, ``closed``,
        ``times`` (None when they are ``0, 1, …``).

        >>> s = HermiteSpline([(0, 0), (1, 1), (3, 0)], [(1, 0), (1, 1), (1, 0)]).reversed()
        >>> HermiteSpline.from_tangents(**s.from_tangents_args())(0.5) == s(0.5)
        True
        """
        times = None if self._keys.is_uniform else self._keys.values
        return {
            "points": self._pts,
            "outgoing": self._out,
            "incoming": self._in,
            "closed": self._closed,
            "times": times,
        }

    def to_bezier(self) -> BezierSpline:
        """The same spline as a cubic BezierSpline (B = A + U/3, C = D − V/3 per segment)."""
        segs = [self._make_segment(i).to_bezier() for i in range(self._n)]
        return BezierSpline.from_curves(segs, closed=self._closed)

    def __repr__(self) -> str:
        """The call that rebuilds it (``eval`` gives an equal spline): the constructor where
        the velocities agree, :meth:`from_tangents` where they do not."""
        pts = self._pts.tolist()
        times = "" if self._keys.is_uniform else f", times={self._keys.values.tolist()!r}"
        vel = self._constructor_velocities()
        if vel is not None:
            return (
                f"{type(self).__name__}({pts!r}, {vel.tolist()!r}, closed={self._closed}{times})"
            )
        return (
            f"HermiteSpline.from_tangents({pts!r}, outgoing={self._out.tolist()!r}, "
            f"incoming={self._in.tolist()!r}, closed={self._closed}{times})"
        )


def _keyed(
    pts: FloatArray, out: FloatArray, inc: FloatArray, closed: bool, times: FloatArray
) -> HermiteSpline:
    """A HermiteSpline from checked knots, velocities per ``spline_t`` and keyframe times."""
    obj = HermiteSpline.__new__(HermiteSpline)
    keys = KeyTimes("times", times, len(times), closed)
    obj._init_hermite(pts, out, inc, closed, keys)
    return obj
