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
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import END_DUST, finite_array, real, suggest
from tweenlib.curves import continuity as joins
from tweenlib.curves import editing, geometry
from tweenlib.curves._closest import ClosestIndex
from tweenlib.curves._input import as_point, read_only
from tweenlib.curves._length import curve_length
from tweenlib.curves._operations import CurveOperations
from tweenlib.curves._poly import PiecewisePoly
from tweenlib.curves.arclength import ArcTable
from tweenlib.curves.frames import FrameTable
from tweenlib.typing import FloatArray, ScalarEvaluator

if TYPE_CHECKING:
    from tweenlib.curves.bezier import BezierSpline

__all__ = ["Curve", "Spline"]

Point = tuple[float, ...]

#: The methods whose unchecked pieces :meth:`_Piecewise.scalar_evaluator` hands out.
_EVALUATORS = ("t_at_distance", "evaluate", "velocity")


class _Piecewise(CurveOperations):
    """Everything a Curve and a Spline share (internal base)."""

    __slots__ = (
        "_arc",
        "_closed",
        "_ends_t",
        "_f0",
        "_f1",
        "_f2",
        "_flat0",
        "_flat1",
        "_flat2",
        "_frames",
        "_len",
        "_n",
        "_nearest",
        "_poly",
    )
    _param = "t"

    def _init_poly(self, coef: FloatArray, ends: FloatArray, closed: bool = False) -> None:
        """Set up from power coefficients ``(n_seg, deg+1, dim)`` and exact ``ends``."""
        poly = PiecewisePoly(np.array(coef, dtype=np.float64), np.array(ends, dtype=np.float64))
        self._poly = poly
        self._n = poly.n_seg
        self._closed = bool(closed)
        # Local copies for the scalar path: every attribute hop costs ~20 ns.
        self._f0, self._f1, self._f2 = poly.fns[:3]
        self._flat0, self._flat1, self._flat2 = poly.flats[:3]
        self._ends_t = poly.end_tuples
        self._arc: ArcTable | None = None
        self._len: float | None = None  # lazy, like the table; the table keeps it
        self._nearest: ClosestIndex | None = None
        self._frames: dict[Any, FrameTable] | None = None  # by up: built on first use

    # -- pickling: the generated Horner functions cannot be pickled, so rebuild them -------
    #: What _init_poly sets (every slot of this class) and a Spline's segment cache.
    _DERIVED = frozenset((*__slots__, "_segments"))

    def __getstate__(self) -> dict[str, Any]:
        state = {"coef": self._poly.coefs[0], "ends": self._poly.ends, "closed": self._closed}
        for cls in type(self).__mro__:
            for name in getattr(cls, "__slots__", ()):
                if name not in self._DERIVED and hasattr(self, name):
                    state[name] = getattr(self, name)
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        state = dict(state)
        self._init_poly(state.pop("coef"), state.pop("ends"), state.pop("closed"))
        for name, value in state.items():
            object.__setattr__(self, name, value)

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

    def bbox(self) -> tuple[Point, Point]:
        """Tight axis-aligned box ``(lower, upper)`` from the derivative's real roots.

        >>> from tweenlib.curves import QuadraticBezier
        >>> QuadraticBezier((0, 0), (1, 2), (2, 0)).bbox()
        ((0.0, 0.0), (2.0, 1.0))
        """
        p = self._poly
        return geometry.bbox_segments(p.coefs[0], p.coefs[0][:, 0], p.ends)

    # -- arc length ------------------------------------------------------------------------
    def arc_table(self) -> ArcTable:
        """The arc-length table the distance queries (``distance_at``, ``t_at_distance``,
        ``point_at_distance``, ``sample``) run on (:class:`~tweenlib.curves.arclength.ArcTable`):
        built here if no query has built it yet, then kept. Call it in a loading screen to
        build it ahead instead of in the frame of the first distance query (about 7 ms for
        a 50-point Catmull-Rom spline); the answers are the same either way.

        >>> from tweenlib.curves import CatmullRom
        >>> track = CatmullRom([(0, 0), (100, 50), (200, 0), (300, 80)])
        >>> table = track.arc_table()
        >>> table.length == track.length and track.arc_table() is table
        True
        """
        if self._arc is None:
            self._arc = ArcTable(self._poly, self.length)  # lazy: built on first use, cached
        return self._arc

    @property
    def has_arc_table(self) -> bool:
        """Whether the arc-length table exists yet (a distance query or :meth:`arc_table`
        built it); ``length`` alone never builds it.

        >>> from tweenlib.curves import LinearBezier
        >>> line = LinearBezier((0, 0), (3, 4))
        >>> round(line.length, 12), line.has_arc_table
        (5.0, False)
        >>> line.point_at_distance(2.5), line.has_arc_table
        ((1.5, 2.0), True)
        """
        return self._arc is not None

    def scalar_evaluator(self) -> ScalarEvaluator | None:
        """The unchecked scalar pieces behind ``t_at_distance``, ``evaluate`` and
        ``velocity`` (:class:`~tweenlib.typing.ScalarEvaluator`), for a caller that
        evaluates one point a frame with arguments known good (path followers: ~0.7 µs a
        frame less than the checked calls). None for a subclass overriding one of those
        methods: its pieces would not be what the methods give.

        >>> from tweenlib.curves import LinearBezier
        >>> line = LinearBezier((0, 0), (4, 0))
        >>> ev = line.scalar_evaluator()
        >>> i, u = ev.segment_at_distance(1.0)
        >>> ev.point(ev.point_rows[i], u) == line.evaluate(line.t_at_distance(1.0))
        True
        """
        cls = type(self)
        if any(getattr(cls, m) is not getattr(_Piecewise, m) for m in _EVALUATORS):
            return None
        return ScalarEvaluator(
            self.arc_table().invert_scalar, self._f0, self._flat0, self._f1, self._flat1, self._n
        )

    @property
    def length(self) -> float:
        """Arc length (adaptive Gauss–Kronrod, see :mod:`tweenlib.curves.arclength`); needs
        no arc-length table, which only distance queries build.

        >>> from tweenlib.curves import LinearBezier
        >>> round(LinearBezier((0, 0), (3, 4)).length, 12)
        5.0
        """
        if self._len is None:
            self._len = curve_length(self._poly)
        return self._len

    @overload
    def distance_at(self, t: float) -> float: ...
    @overload
    def distance_at(self, t: npt.NDArray[Any]) -> FloatArray: ...
    def distance_at(self, t: Any) -> Any:
        """Arc length ``∫_0^t |P'|`` from the start to ``t`` (closed splines: within one lap).

        >>> from tweenlib.curves import LinearBezier
        >>> round(LinearBezier((0, 0), (3, 4)).distance_at(0.5), 12)
        2.5
        """
        table = self.arc_table()
        if isinstance(t, np.ndarray):
            idx, uu = self._locate_batch(t)
            return table.distance_batch(idx, uu).reshape(np.shape(t))
        i, u = self._locate(t)
        return table.distance_scalar(i, u)

    def _check_s(self, s: Any) -> float:
        if type(s) is not float:
            s = real("s", s)
        L = self.arc_table().length
        if 0.0 <= s <= L:
            return float(s)
        if not math.isfinite(s):
            raise ValueError(f"s must be finite, got {s!r}")
        if self._closed:
            return s % L if L > 0 else 0.0
        if -END_DUST * L <= s < 0.0:
            return 0.0
        if L < s <= L * (1.0 + END_DUST):
            return L
        raise ValueError(f"s must be in [0, length={L!r}], got {s!r}")

    def _check_s_batch(self, s: Any) -> FloatArray:
        if s.dtype.kind not in "fiu":
            raise TypeError(f"s must be a real-number array, got dtype {s.dtype}")
        arr = finite_array("s", s).ravel()
        L = self.arc_table().length
        if self._closed:
            if L == 0:
                return np.zeros_like(arr)
            out = np.mod(arr, L)
            out[arr == L] = L  # one whole lap ends at spline_t = n, as on the scalar path
            return out
        bad = (arr < -END_DUST * L) | (arr > L * (1.0 + END_DUST))
        if bad.any():
            raise ValueError(f"s must be in [0, length={L!r}], got {float(arr[bad][0])!r}")
        return np.clip(arr, 0.0, L)

    @overload
    def t_at_distance(self, s: float) -> float: ...
    @overload
    def t_at_distance(self, s: npt.NDArray[Any]) -> FloatArray: ...
    def t_at_distance(self, s: Any) -> Any:
        """The parameter at arc length ``s`` from the start (Newton guarded by bisection).

        >>> from tweenlib.curves import QuadraticBezier
        >>> c = QuadraticBezier((0, 0), (1, 2), (2, 0))
        >>> round(c.t_at_distance(c.length / 2), 12)   # symmetric: half way is t = 1/2
        0.5
        """
        arc = self._arc or self.arc_table()
        if type(s) is float and 0.0 <= s <= arc.length:  # the hot scalar case, checks inline
            i, u = arc.invert_scalar(s)
            return i + u
        if isinstance(s, np.ndarray):
            idx, uu = arc.invert_batch(self._check_s_batch(s))
            return (idx + uu).reshape(np.shape(s))
        i, u = arc.invert_scalar(self._check_s(s))
        return i + u

    @overload
    def point_at_distance(self, s: float) -> Point: ...
    @overload
    def point_at_distance(self, s: npt.NDArray[Any]) -> FloatArray: ...
    def point_at_distance(self, s: Any) -> Any:
        """The point at arc length ``s``; exact end points at ``s = 0`` and ``s = length``.

        >>> from tweenlib.curves import QuadraticBezier
        >>> c = QuadraticBezier((0, 0), (1, 2), (2, 0))
        >>> c.point_at_distance(c.length)
        (2.0, 0.0)
        """
        arc = self._arc or self.arc_table()
        if type(s) is float and 0.0 <= s <= arc.length:
            i, u = arc.invert_scalar(s)
        elif isinstance(s, np.ndarray):
            idx, uu = arc.invert_batch(self._check_s_batch(s))
            return self._shape(s, self._poly.batch(0, idx, uu))
        else:
            i, u = arc.invert_scalar(self._check_s(s))
        return self._ends_t[i] if u == 1.0 else self._f0(self._flat0[i], u)

    def sample(self, n: int, by: str = "distance") -> FloatArray:
        """``n >= 2`` points from start to end, evenly spaced in ``"distance"`` or ``"t"``.

        >>> from tweenlib.curves import LinearBezier
        >>> LinearBezier((0, 0), (4, 0)).sample(3, by="t").tolist()
        [[0.0, 0.0], [2.0, 0.0], [4.0, 0.0]]
        """
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
            raise ValueError(f"n must be an integer >= 2, got {n!r}")
        if by == "distance":
            s = np.linspace(0.0, self.length, int(n))
            out: FloatArray = self.point_at_distance(s)
            if self._closed:
                out[-1] = self._ends_t[-1]  # one whole lap: end where it started
            return out
        if by == "t":
            return self._sample_t(int(n))
        near = suggest(by, ("distance", "t"), 2, cutoff=0.0)
        raise ValueError(f"by must be 'distance' or 't', got {by!r}; did you mean {near}?")

    def _sample_t(self, n: int) -> FloatArray:
        t = np.linspace(0.0, float(self._n), n)
        idx = np.minimum(t.astype(np.intp), self._n - 1)
        return self._poly.batch(0, idx, t - idx)  # no wrap: t = n is the closing end point

    def prepare_closest(self) -> None:
        """Build what :meth:`closest` searches now, in a loading screen, instead of lazily:
        the pieces at the first query and their grid at the 64th, which for a 50-point
        spline is a pause of about 0.1 s in whatever frame asks it. Queries give the same
        answers either way.

        >>> from tweenlib.curves import CatmullRom
        >>> track = CatmullRom([(0, 0), (100, 50), (200, 0), (300, 80)])
        >>> track.prepare_closest()
        >>> track.closest((100, 60))[1] < 10.5
        True
        """
        if self._nearest is None:
            self._nearest = ClosestIndex(self._poly)
        self._nearest.build_grid()

    def _closest(self, point: Any) -> tuple[Any, Any, Any]:
        """``(segment, u, distance)``, each an array for an ``(m, dim)`` array of points."""
        if self._nearest is None:
            self._nearest = ClosestIndex(self._poly)  # lazy, like the arc table
        if isinstance(point, np.ndarray) and point.ndim == 2:
            dim = self._poly.dim
            if point.shape[1] != dim or point.dtype.kind not in "fiu":
                raise ValueError(
                    f"points must be an (m, {dim}) array of numbers, got shape {point.shape} "
                    f"and dtype {point.dtype}"
                )
            return self._nearest.batch(finite_array("points", point))
        return self._nearest.scalar(as_point("point", point, self._poly.dim))


class Curve(_Piecewise):
    """One polynomial segment with local ``t`` in [0, 1] (Bezier, CubicHermite, ...).

    ``curve(t)``, ``point(t)``, ``evaluate(t)`` and calling the object are the same.
    """

    __slots__ = ()
    curve = _Piecewise.evaluate

    def closest(self, point: Any) -> Any:
        """The ``t`` of the curve point nearest to ``point`` (a root of (P − q)·P' = 0 or an
        end; :mod:`tweenlib.curves._closest`); an ``(m, dim)`` array of points gives the
        ``(m,)`` array of their ``t``.

        >>> from tweenlib.curves import LinearBezier
        >>> LinearBezier((0, 0), (4, 0)).closest((1, 5))
        0.25
        """
        return self._closest(point)[1]

    # -- editing (:mod:`tweenlib.curves.editing`) --------------------------------------------
    def split(self, t: Any) -> tuple[Curve, Curve]:
        """``(left, right)`` halves at ``t``; the curve kinds that can be cut override this."""
        raise TypeError(f"{type(self).__name__} cannot be split")

    def reversed(self) -> Curve:
        """The same curve run backwards, ``rev(t) = self(1 − t)`` (overridden by each kind)."""
        raise TypeError(f"{type(self).__name__} cannot be reversed")

    def sub(self, d0: float, d1: float) -> Curve:
        """The part between arc distances ``0 <= d0 < d1 <= length``, of the same kind.

        >>> from tweenlib.curves import LinearBezier
        >>> LinearBezier((0, 0), (4, 0)).sub(1, 3).points.tolist()
        [[1.0, 0.0], [3.0, 0.0]]
        """
        piece: Curve = editing.sub_by_distance(self, 1, d0, d1)
        return piece


class Spline(_Piecewise):
    """A chain of polynomial segments with ``spline_t`` in [0, n_segments].

    ``spline(t)``, ``point(t)``, ``evaluate(t)`` and calling the object are the same.
    Subclasses call ``self._init_poly(coef, ends, closed)`` (see the module docstring) and
    may override ``_make_segment(i)`` to give their own segment type.
    """

    __slots__ = ("_segments",)
    _param = "spline_t"
    spline = _Piecewise.evaluate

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

    # -- editing (:mod:`tweenlib.curves.editing`) --------------------------------------------
    def _edit_form(self) -> Spline:
        """The spline ``split``, ``sub`` and ``join`` work on (a kind whose halves are not of
        its kind gives a BezierSpline)."""
        return self

    def split(self, spline_t: Any) -> tuple[Spline, Spline]:
        """``(left, right)`` open splines cut at ``0 < spline_t < n_segments``, of this kind
        where it allows (each kind's own method says); see :mod:`tweenlib.curves.editing`."""
        raise TypeError(f"{type(self).__name__} cannot be split")

    def reversed(self) -> Spline:
        """The same points run backwards, ``rev(s) = self(n_segments − s)``."""
        raise TypeError(f"{type(self).__name__} cannot be reversed")

    def sub(self, d0: float, d1: float) -> Spline:
        """The part between arc distances ``0 <= d0 < d1 <= length`` (``split`` twice, so of
        the kind ``split`` gives; ``sub(0, length)`` is the whole, closed if this is).

        >>> from tweenlib.curves import BezierSpline
        >>> BezierSpline([(0, 0), (1, 0), (2, 0), (3, 0)], 1).sub(0.5, 2).points.tolist()
        [[0.5, 0.0], [1.0, 0.0], [2.0, 0.0]]
        """
        piece: Spline = editing.sub_by_distance(self._edit_form(), self._n, d0, d1)
        return piece

    def join(self, *others: Spline, continuity: str = "C0") -> BezierSpline:
        """This spline then ``others`` as one BezierSpline, each start made to meet the end
        before it with ``continuity`` ``"C0"``, ``"G1"``, ``"C1"`` or ``"C2"`` (this spline
        stays; :func:`tweenlib.curves.joining.join`).

        >>> from tweenlib.curves import BezierSpline
        >>> a = BezierSpline([(0, 0), (1, 1), (2, 1), (3, 0)])
        >>> a.join(BezierSpline([(3, 0), (3, -1), (5, -1), (6, 0)]), continuity="C1").continuity()
        [1]
        """
        from tweenlib.curves.joining import join  # it imports this module

        return join(self, *others, continuity=continuity)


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
