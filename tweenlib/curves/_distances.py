"""Arc length and constant speed on every curve and spline: ``length``, the arc-length
table and the queries by distance along the curve (``distance_at``, ``t_at_distance``,
``point_at_distance``, ``sample``), and the unchecked scalar pieces a path follower runs on
(internal: :class:`DistanceQueries` is a base of the curves' shared class in
:mod:`tweenlib.curves.base`).

The maths is elsewhere: the length alone in :mod:`tweenlib.curves._length` (adaptive
Gauss–Kronrod), the table and its inversion in :mod:`tweenlib.curves.arclength`; these
methods check a distance (finite; wrapped by the length on a closed spline, snapped to the
ends within the dust of an open one, or refused), build the table on first use and keep it.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import END_DUST, finite_array, real, suggest
from tweenlib.curves._evaluation import Evaluation
from tweenlib.curves._length import curve_length
from tweenlib.curves._state import CurveState
from tweenlib.curves.arclength import ArcTable
from tweenlib.typing import FloatArray, ScalarEvaluator

__all__ = ["DistanceQueries"]

Point = tuple[float, ...]


class DistanceQueries(CurveState):
    """Length, arc-length table and distance queries (see the module docstring)."""

    __slots__ = ()

    if TYPE_CHECKING:  # (the shared class's evaluation, :mod:`tweenlib.curves._evaluation`)

        def _locate(self, t: Any) -> tuple[int, float]: ...
        def _locate_batch(self, t: Any) -> tuple[Any, FloatArray]: ...
        def _shape(self, t: FloatArray, out: FloatArray) -> FloatArray: ...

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
        if any(getattr(cls, name) is not method for name, method in _EVALUATORS):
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


#: The methods whose unchecked pieces :meth:`DistanceQueries.scalar_evaluator` hands out,
#: with the definitions those pieces are (a subclass overriding one gets None).
_EVALUATORS = (
    ("t_at_distance", DistanceQueries.t_at_distance),
    ("evaluate", Evaluation.evaluate),
    ("velocity", Evaluation.velocity),
)
