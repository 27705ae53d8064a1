"""The shared API of every curve (:class:`Curve`, one segment) and spline (:class:`Spline`).

Every curve type lowers itself to one representation — per-segment power-basis polynomial
coefficients, see :mod:`tweenlib.curves._poly` — and inherits all evaluation, derivatives,
geometry and arc length from here. A subclass only computes coefficients and calls the
protected initialiser::

    self._init_poly(coef, ends, closed)

with ``coef`` of shape ``(n_seg, degree + 1, dim)`` (``P_i(u) = Σ_k coef[i, k] u**k``) and
``ends`` of shape ``(n_seg, dim)``, the exact end point of each segment (returned at
``u == 1`` because the power sum is not exact there; ``coef[i, 0]`` is the exact start).
Higher-level hooks: :meth:`HermiteSpline._init_hermite <tweenlib.curves.hermite.HermiteSpline>`
and :meth:`BezierSpline._init_segments <tweenlib.curves.bezier.BezierSpline>`.

Parameters: a Curve takes ``t`` in [0, 1]; a Spline of n segments takes
``spline_t`` in [0, n], segment ``i = floor(spline_t)`` (the last one at ``spline_t == n``),
``local_t = spline_t − i``. Open splines raise ``ValueError`` beyond 1e-9 outside and snap
the dust; closed splines wrap modulo n. Every method takes a float (scalar path: pure Python,
tuples out) or an ndarray (batch path: shape ``t.shape + (dim,)`` out, whole-array numpy;
for a 1-D ``t`` the rows are a transposed view of a ``(dim, m)`` block, i.e. Fortran-ordered,
because building each coordinate contiguously is what makes the batch path fast).

Where the shared members live, one concept a module, each a base of the shared class
``_Piecewise``: the state and ``_init_poly`` in :mod:`~tweenlib.curves._state`; parameters,
evaluation and derivatives in :mod:`~tweenlib.curves._evaluation`; length and the queries by
arc distance in :mod:`~tweenlib.curves._distances`; bounding box and closest point in
:mod:`~tweenlib.curves._queries`; the doors to the operations that have modules of their
own in :mod:`~tweenlib.curves._operations`; ``split``, ``reversed``, ``sub`` and ``join``
in :mod:`~tweenlib.curves._edits`. This module puts them together and holds what differs
between a Curve and a Spline.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tweenlib._validate import real
from tweenlib.curves import continuity as joins
from tweenlib.curves._distances import DistanceQueries
from tweenlib.curves._edits import CurveEdits, SplineEdits
from tweenlib.curves._evaluation import Evaluation
from tweenlib.curves._input import read_only
from tweenlib.curves._operations import CurveOperations
from tweenlib.curves._queries import GeometricQueries
from tweenlib.typing import FloatArray

__all__ = ["Curve", "Spline"]

#: A point of the scalar path (what the shared methods return for a float; importable here).
Point = tuple[float, ...]


class _Piecewise(Evaluation, DistanceQueries, GeometricQueries, CurveOperations):
    """Everything a Curve and a Spline share (internal base)."""

    __slots__ = ()  # (the state is :class:`~tweenlib.curves._state.CurveState`'s)

    # -- shape facts -----------------------------------------------------------------------
    @property
    def dim(self) -> int:
        """Number of coordinates of a point."""
        return self._poly.dim

    @property
    def degree(self) -> int:
        """Polynomial degree of the segments."""
        return self._poly.deg

    @property
    def coefficients(self) -> FloatArray:
        """Read-only power coefficients ``(n_seg, degree + 1, dim)``, lowest power first."""
        return self._poly.coefs[0]


class Curve(_Piecewise, CurveEdits):
    """One polynomial segment with local ``t`` in [0, 1] (Bezier, CubicHermite, ...).

    ``curve(t)``, ``point(t)``, ``evaluate(t)`` and calling the object are the same.
    """

    __slots__ = ()
    curve = _Piecewise.evaluate
    """The same as :meth:`evaluate`: the point at local ``t`` in [0, 1]."""

    def closest(self, point: Any) -> Any:
        """The ``t`` of the curve point nearest to ``point`` (a root of (P − q)·P' = 0 or an
        end; :mod:`tweenlib.curves._closest`); an ``(m, dim)`` array of points gives the
        ``(m,)`` array of their ``t``.

        >>> from tweenlib.curves import LinearBezier
        >>> LinearBezier((0, 0), (4, 0)).closest((1, 5))
        0.25
        """
        return self._closest(point)[1]


class Spline(_Piecewise, SplineEdits):
    """A chain of polynomial segments with ``spline_t`` in [0, n_segments].

    ``spline(t)``, ``point(t)``, ``evaluate(t)`` and calling the object are the same.
    Subclasses call ``self._init_poly(coef, ends, closed)`` (see the module docstring) and
    may override ``_make_segment(i)`` to give their own segment type.
    """

    __slots__ = ("_segments",)
    _param = "spline_t"
    spline = _Piecewise.evaluate
    """The same as :meth:`evaluate`: the point at ``spline_t`` in [0, n_segments]."""

    def _init_poly(self, coef: FloatArray, ends: FloatArray, closed: bool = False) -> None:
        if not isinstance(closed, (bool, np.bool_)):
            raise TypeError(f"closed must be True or False, got {closed!r}")
        super()._init_poly(coef, ends, closed)
        self._segments: tuple[Curve, ...] | None = None

    @property
    def closed(self) -> bool:
        """Whether the spline wraps ``spline_t`` modulo ``n_segments``."""
        return self._closed

    @property
    def n_segments(self) -> int:
        """Number of segments (the range of ``spline_t`` is [0, n_segments])."""
        return self._n

    def locate(self, spline_t: Any) -> Any:
        """``(segment_index, local_t)`` of ``spline_t``; arrays give ``(indices, locals)``.

        >>> from tweenlib.curves import HermiteSpline
        >>> s = HermiteSpline([(0, 0), (1, 0), (2, 0)], [(1, 0)] * 3)
        >>> s.locate(1.25), s.locate(2.0)
        ((1, 0.25), (1, 1.0))
        """
        if isinstance(spline_t, np.ndarray):
            idx, u = self._locate_batch(spline_t)
            return idx.reshape(np.shape(spline_t)), u.reshape(np.shape(spline_t))
        return self._locate(spline_t)

    @property
    def knots(self) -> FloatArray:
        """Read-only join points ``(n_knots, dim)``: n + 1 for open, n for closed splines."""
        p = self._poly
        starts = p.coefs[0][:, 0]
        return read_only(starts.copy() if self._closed else np.vstack([starts, p.ends[-1:]]))

    @property
    def segments(self) -> tuple[Curve, ...]:
        """The per-segment curves (built once)."""
        if self._segments is None:
            self._segments = tuple(self._make_segment(i) for i in range(self._n))
        return self._segments

    def _make_segment(self, i: int) -> Curve:
        """Segment ``i`` as a Bezier curve of the spline's degree (subclasses may override)."""
        from tweenlib.curves._poly import bezier_from_power

        ctrl = bezier_from_power(self._poly.coefs[0][i : i + 1])[0]
        ctrl[0], ctrl[-1] = self._poly.coefs[0][i, 0], self._poly.ends[i]  # exact ends
        return self._bezier_segment(ctrl, i)

    def _bezier_segment(self, ctrl: FloatArray, i: int) -> Curve:
        """A Bezier curve on control points ``ctrl`` that evaluates by segment ``i``'s own
        polynomial: control points far from the origin are rounded to their ulps, and
        differences of rounded points would lose the precision of the derivatives."""
        from tweenlib.curves.bezier import bezier_curve

        seg = bezier_curve(ctrl)
        seg._init_poly(self._poly.coefs[0][i : i + 1], self._poly.ends[i : i + 1])
        return seg

    def _joins(self) -> list[tuple[int, int]]:
        n = self._n
        pairs = [(i, i + 1) for i in range(n - 1)]
        return [*pairs, (n - 1, 0)] if self._closed else pairs

    def continuity(self, rtol: float = joins.RTOL) -> list[int]:
        """Parametric order C^k (0, 1 or 2) reached at each join; -1 if the join has a gap.

        Join j is between segment j and the next (closed splines include the wrap join).
        Derivative r of both sides must agree within ``rtol × size``, a size of the two
        segments (the scale their rounding is relative to, see
        :mod:`tweenlib.curves.continuity`), never of the vectors compared.
        C0: the segments meet; C1: velocities agree too; C2: accelerations too.

        >>> from tweenlib.curves import HermiteSpline
        >>> HermiteSpline([(0, 0), (1, 0), (2, 1)], [(1, 0), (1, 0), (0, 1)]).continuity()
        [1]
        """
        return joins.parametric(self._poly, self._joins(), real("rtol", rtol))

    def geometric_continuity(self, rtol: float = joins.RTOL) -> list[int]:
        """Geometric order G^k (0, 1 or 2) at each join: unit tangent, then curvature vector.

        A join can be G1 without being C1 (same direction, different speed), and C1
        without being G1 (both velocities zero at a cusp): where the speed is zero the
        tangents are their limits, as in :meth:`tangent`.
        """
        rtol = real("rtol", rtol)
        return joins.geometric(self._poly, self._joins(), self.continuity(rtol), rtol)

    def closest(self, point: Any) -> tuple[Any, Any]:
        """``(spline_t, distance)`` of the spline point nearest to ``point``; an ``(m, dim)``
        array of points gives two ``(m,)`` arrays.

        >>> from tweenlib.curves import HermiteSpline
        >>> HermiteSpline([(0, 0), (1, 0), (2, 0)], [(1, 0)] * 3).closest((1.5, 2))
        (1.5, 2.0)
        """
        i, u, d = self._closest(point)
        return i + u, d
