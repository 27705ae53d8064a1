"""B-splines: knot vectors, de Boor evaluation, the basis, Boehm insertion, Bezier form.

A B-spline of degree ``p`` with control points ``P[0..n−1]`` and a non-decreasing knot
vector ``t[0..n+p]`` is ``C(x) = Σ N_{i,p}(x) P[i]`` on the valid domain ``[t_p, t_n]``,
with the Cox–de Boor basis (de Boor 1972, Cox 1972)::

    N_{i,0}(x) = 1 if t_i <= x < t_{i+1} else 0
    N_{i,r}(x) = (x − t_i)/(t_{i+r} − t_i) N_{i,r−1}(x)
               + (t_{i+r+1} − x)/(t_{i+r+1} − t_{i+1}) N_{i+1,r−1}(x)     (0/0 read as 0)

At any ``x`` the curve is a weighted average of the ``p + 1`` control points nearest to it
(local support: ``N_{i,p}`` is zero outside ``[t_i, t_{i+p+1})``); the weights sum to 1.

Every non-empty knot span ``[t_j, t_{j+1})`` of the domain is one polynomial piece, which
is one Bezier curve of degree ``p``; its control points are the blossom values
``b_k = blossom(t_j × (p−k), t_{j+1} × k)`` (Ramshaw 1987), which is what inserting ``t_j``
and ``t_{j+1}`` to multiplicity ``p`` by Boehm's algorithm (Boehm 1980) produces.

The maths runs in the pure layer :mod:`tweenlib.curves._deboor` (lists / arrays in and out).
"""

from __future__ import annotations

from typing import Any, cast

import numpy as np
import numpy.typing as npt

from tweenlib._validate import finite_array, real, short
from tweenlib.curves import editing
from tweenlib.curves._deboor import (
    DeBoor,
    IntArray,
    basis_batch,
    basis_scalar,
    bezier_pieces,
    check_degree,
    check_domain_batch,
    check_domain_scalar,
    check_knots,
    clamped_knots,
    insert_knot,
    nonempty_spans,
    periodic_knots,
    uniform_knots,
)
from tweenlib.curves._input import as_points, read_only
from tweenlib.curves._keyframes import KeyTimes
from tweenlib.curves.bezier import Bezier, BezierSpline
from tweenlib.typing import FloatArray, PointsLike

__all__ = ["BSpline"]


# --- the public class ----------------------------------------------------------------------


def _wrapped(n: int, p: int) -> IntArray:
    """Indices of the ``n + p`` wrapped control points of a closed spline.

    Shifted back by ``(p − 1) // 2`` so the first piece starts at ``P[0]``'s knot point for
    odd degrees (cubic: ``(P[n−1] + 4 P[0] + P[1]) / 6``) and between ``P[0]`` and ``P[1]``
    for even ones.
    """
    return np.asarray((np.arange(n + p) - (p - 1) // 2) % n, dtype=np.intp)


def _same_floats(a: list[float], b: list[float]) -> bool:
    """The same floats bit for bit (``-0.0`` is not ``0.0`` here)."""
    return repr(a) == repr(b)


class BSpline(BezierSpline):
    """A B-spline ``C(x) = Σ N_{i,p}(x) P[i]`` lowered to its Bezier pieces.

    ``control_points`` is ``(n, dim)`` (sequences, arrays or vectors); ``degree`` ``p >= 1``.
    Knots (length ``n + p + 1``, non-decreasing): ``None`` gives the uniform ``0..n+p``
    (the curve stays near, not on, the end points) or, with ``clamped=True``, ends repeated
    ``p + 1`` times so it starts on ``P[0]`` and ends on ``P[n−1]``. ``closed=True`` makes
    it periodic by wrapping ``p`` control points round; its ``knots`` are then one period
    of ``n + 1`` breakpoints ``u_0..u_n`` (default ``0..n``), see :func:`periodic_knots`.

    ``spline_t`` runs over ``[0, n_segments]``, one unit per non-empty knot span of the
    domain ``[t_p, t_n]`` (span ``[t_j, t_{j+1}]`` maps linearly onto one unit), so the
    whole spline API (derivatives per unit of ``spline_t``, continuity, arc length,
    closest) works on the pieces; :meth:`de_boor` and :meth:`basis` take the knot
    parameter ``x`` itself, and :meth:`knot_param` / :meth:`spline_param` convert. With
    non-uniform knots the derivatives per ``spline_t`` jump at joins by the span-length
    ratio, so ``continuity()`` reports what ``spline_t`` sees. As on every spline, ``knots``
    are the join points; the B-spline's knot vector is :attr:`knot_vector`.

    >>> b = BSpline([(0, 0), (0, 6), (6, 6), (6, 0)], clamped=True)
    >>> b(0.0), b(0.5), b(1.0)
    ((0.0, 0.0), (3.0, 4.5), (6.0, 0.0))
    >>> BSpline([(0, 0), (0, 6), (6, 6), (6, 0), (9, 9)]).continuity()
    [2]
    """

    __slots__ = (
        "_breakpoints",
        "_cp",
        "_cp_list",
        "_db",
        "_kv",
        "_kv_list",
        "_last",
        "_p",
        "_pieces",
        "_span_list",
        "_spans",
        "_user",
    )

    def __init__(
        self,
        control_points: PointsLike,
        degree: int = 3,
        knots: npt.ArrayLike | None = None,
        closed: bool = False,
        *,
        clamped: bool = False,
    ) -> None:
        p = check_degree(degree)
        closed, clamped = bool(closed), bool(clamped)
        P = as_points("control_points", control_points)
        n = len(P)
        need = 3 if closed else p + 1
        if n < need:
            kind = "closed BSpline" if closed else f"BSpline of degree {p}"
            raise ValueError(f"a {kind} needs at least {need} control_points, got {n}")
        if clamped and (closed or knots is not None):
            what = "closed=True" if closed else f"knots={short(knots)}"
            raise ValueError(f"clamped=True makes its own open knots; got {what} as well")
        user = read_only(P)
        breakpoints = None
        if closed:  # wrap round, shifted so that spline_t = 0 sits at (or next to) P[0]
            P = P[_wrapped(n, p)]
            breakpoints = np.arange(n + 1.0) if knots is None else finite_array("knots", knots)
            kv = periodic_knots(breakpoints, n, p)
        elif knots is not None:
            kv = check_knots(knots, n, p)
        else:
            kv = clamped_knots(n, p) if clamped else uniform_knots(n, p)
        self._set_up(P, kv, p, closed, user, breakpoints=breakpoints)

    def _set_up(
        self,
        P: FloatArray,
        kv: FloatArray,
        p: int,
        closed: bool,
        user: FloatArray,
        shifted: tuple[FloatArray, FloatArray] | None = None,
        breakpoints: FloatArray | None = None,
    ) -> None:
        """Lower checked control points ``P`` and knots ``kv``; ``shifted``, if given, is
        ``(origin, P − origin)`` with exact differences (a cut far from the origin), from
        which the pieces are blossomed so that their derivatives keep their precision;
        ``breakpoints`` are a closed spline's knots as given (what rebuilds it)."""
        spans = nonempty_spans(kv, len(P), p)
        if shifted is None:
            absolute, rel = bezier_pieces(kv, P, p, spans)
        else:
            absolute, rel = bezier_pieces(kv, shifted[1], p, spans)
            absolute += shifted[0]
        self._init_segments(absolute, closed, rel)
        spans.setflags(write=False)
        self._cp, self._kv, self._spans = read_only(P), read_only(kv), spans
        self._cp_list, self._kv_list, self._span_list = P.tolist(), kv.tolist(), spans.tolist()
        self._p, self._user, self._last = p, user, int(spans[-1])
        self._breakpoints = None if breakpoints is None else read_only(np.array(breakpoints))
        self._db = DeBoor(self._kv, self._cp, p, self._last)
        # the pieces' knot intervals: knot parameter <-> spline_t, as keyframe times are
        self._pieces = KeyTimes("knots", np.append(kv[spans], kv[self._last + 1]), len(spans) + 1)

    @classmethod
    def from_segments(
        cls, ctrl: npt.ArrayLike, *, closed: bool = False, times: npt.ArrayLike | None = None
    ) -> BezierSpline:
        """Not for B-splines (their pieces come from knots); use ``BezierSpline.from_segments``."""
        raise TypeError(
            "BSpline.from_segments is not available: a BSpline is built from control_points "
            "and knots; use BezierSpline.from_segments for per-segment control points"
        )

    def __repr__(self) -> str:
        if self._closed:
            n, p = len(self._user), self._p
            u = self._kv_list[p : n + p + 1]
            knots = "" if u == list(range(n + 1)) else f", knots={u!r}"
            return f"BSpline({self._user.tolist()!r}, degree={p}{knots}, closed=True)"
        return (
            f"BSpline({self.control_points.tolist()!r}, degree={self._p}, knots={self._kv_list!r})"
        )

    def constructor_args(self) -> dict[str, object]:
        """Keyword arguments that rebuild this spline exactly: ``BSpline(**args)``.

        >>> BSpline([(0, 0), (0, 6), (6, 6), (6, 0)], clamped=True).constructor_args()["clamped"]
        True
        """
        n, p = len(self._user), self._p
        args: dict[str, object] = {"control_points": self._user, "degree": p}
        knots: object = None
        clamped = False
        if self._closed:
            assert self._breakpoints is not None
            uniform = _same_floats(self._breakpoints.tolist(), np.arange(n + 1.0).tolist())
            knots = None if uniform else self._breakpoints
        elif _same_floats(self._kv_list, clamped_knots(n, p).tolist()):
            clamped = True
        elif not _same_floats(self._kv_list, uniform_knots(n, p).tolist()):
            knots = self._kv
        args.update(knots=knots, closed=self._closed, clamped=clamped)
        return args

    # -- the knot view -------------------------------------------------------------------
    @property
    def control_points(self) -> FloatArray:
        """Read-only de Boor control points ``(n, dim)`` as given (without the closed wrap).

        (On :class:`BezierSpline` this name means the per-segment Bezier points; for a
        B-spline those are :meth:`to_bezier`, and the control points are its own.)
        """
        return self._user

    @property
    def knot_vector(self) -> FloatArray:
        """Read-only knot vector ``t`` (for closed splines, that of the wrapped points)."""
        return self._kv

    @property
    def domain(self) -> tuple[float, float]:
        """The valid knot-parameter range ``(t_p, t_n)``."""
        return self._kv_list[self._p], self._kv_list[len(self._cp_list)]

    def _wrap(self, x: Any) -> Any:
        lo, hi = self.domain
        return lo + (x - lo) % (hi - lo) if self._closed else x

    def de_boor(self, x: Any) -> Any:
        """``C(x)`` at knot parameter ``x`` (float or ``(m,)`` array).

        A float runs de Boor's recursion itself (pure Python); an array is evaluated on
        the pieces, the same polynomials blossomed once at construction, located by knot
        (measured: 1e5 points several times faster than the recursion on arrays, which
        costs ``p (p + 1) / 2`` steps of several passes each). Both agree to 1e-12.

        >>> BSpline([(0, 0), (0, 6), (6, 6), (6, 0)], clamped=True).de_boor(0.5)
        (3.0, 4.5)
        """
        if isinstance(x, np.ndarray):
            xs = self._checked_knot_params(x)
            at_end = xs >= self._kv_list[len(self._cp_list)]
            return self._shape(
                x, self._poly.batch_located(0, xs, self._pieces.locate_into, at_end)
            )
        return self._db.scalar(self._wrap(real("x", x)))

    def _checked_knot_params(self, x: FloatArray) -> FloatArray:
        """A flat array of knot parameters, wrapped (closed) or clipped into the domain."""
        xs = self._wrap(finite_array("x", x).ravel())
        return check_domain_batch(self._kv, self._p, len(self._cp_list), xs)

    def basis(self, x: Any) -> Any:
        """The weights ``N_{i,p}(x)`` of every control point: ``(n,)`` tuple or ``(m, n)``.

        They are non-negative and sum to 1 on the domain (partition of unity); a closed
        spline folds the wrapped copies back onto the point they repeat.

        >>> BSpline([0, 1, 2, 3, 4], degree=2).basis(3.5)
        (0.0, 0.125, 0.75, 0.125, 0.0)
        """
        n_ext, n = len(self._cp_list), len(self._user)
        if isinstance(x, np.ndarray):
            xs = self._wrap(finite_array("x", x).ravel())
            B = basis_batch(self._kv, n_ext, self._p, self._last, xs)
            if self._closed:
                B = B @ (_wrapped(n, self._p)[:, None] == np.arange(n)[None, :])
            return B.reshape(*np.shape(x), n)
        xf = self._wrap(real("x", x))
        b = basis_scalar(self._kv_list, n_ext, self._p, self._last, xf)
        if not self._closed:
            return b
        folded = [0.0] * n
        for i, w in enumerate(b):
            folded[(i - (self._p - 1) // 2) % n] += w
        return tuple(folded)

    def knot_param(self, spline_t: Any) -> Any:
        """The knot parameter ``x`` of ``spline_t``: ``t_j + local_t · (t_{j+1} − t_j)``."""
        idx, u = self.locate(spline_t)  # the spline's own range check and wrap
        return self._pieces.time(idx + u)

    def spline_param(self, x: Any) -> Any:
        """The ``spline_t`` of knot parameter ``x`` (the inverse of :meth:`knot_param`)."""
        if isinstance(x, np.ndarray):
            idx, u = self._pieces.locate_in_range(self._checked_knot_params(x))
            return (idx + u).reshape(np.shape(x))
        kv = self._kv_list
        xf = check_domain_scalar(kv, self._p, len(self._cp_list), self._wrap(real("x", x)))
        return self._pieces.spline_t(xf)

    def to_bezier(self) -> list[Bezier]:
        """The pieces as Bezier curves of the same degree (one per non-empty knot span).

        >>> [c.points.tolist() for c in BSpline([0, 6, 0, 6], degree=2).to_bezier()]
        [[[3.0], [6.0], [3.0]], [[3.0], [0.0], [3.0]]]
        """
        return cast(list[Bezier], list(self.segments))  # BezierSpline makes Bezier pieces

    def insert_knot(self, x: float, times: int = 1) -> BSpline:
        """The same curve with knot ``x`` inserted ``times`` times (Boehm); open splines only.

        >>> b = BSpline([(0, 0), (1, 2), (3, 2), (4, 0)], clamped=True)
        >>> c = b.insert_knot(0.5)
        >>> len(c.control_points), c(1.0) == b(0.5)
        (5, True)
        """
        if self._closed:
            raise ValueError("insert_knot works on open B-splines, got a closed one")
        xf = check_domain_scalar(self._kv_list, self._p, len(self._user), real("x", x))
        if isinstance(times, bool) or not isinstance(times, (int, np.integer)) or times < 1:
            raise ValueError(f"times must be an integer >= 1, got {times!r}")
        lo, hi = self.domain
        room = (self._p if lo < xf < hi else self._p + 1) - self._kv_list.count(xf)
        if times > room:
            raise ValueError(
                f"times={times!r} would repeat knot {xf!r} more than the degree allows "
                f"(it can take {max(room, 0)} more)"
            )
        kv, P = self._kv, self._cp
        for _ in range(int(times)):
            kv, P = insert_knot(kv, P, self._p, xf)
        return BSpline(P, self._p, kv)

    def split(self, spline_t: Any) -> tuple[BSpline, BSpline]:
        """``(left, right)`` open B-splines cut at ``0 < spline_t < n_segments``: the knot
        ``x = knot_param(spline_t)`` inserted to multiplicity ``degree`` (Boehm), so both
        halves are B-splines of this degree (clamped at the cut); a closed spline is cut open
        at 0 too (:mod:`tweenlib.curves.editing`).

        >>> left, right = BSpline([(0, 0), (1, 2), (3, 2), (4, 0)], clamped=True).split(0.5)
        >>> left.knot_vector.tolist(), right(0.0) == left(1.0)
        ([0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 0.5], True)
        """
        i, u = editing.cut_at(self._n, spline_t)
        j = self._span_list[i]
        lo, hi = self._kv_list[j], self._kv_list[j + 1]
        x = lo + u * (hi - lo)
        # Boehm on the points less one of them: exact differences (Sterbenz), so the halves'
        # derivatives keep their precision far from the origin (a closed spline's wrapped
        # points, taken as an open spline, are the same curve)
        origin = self._cp[0]
        kv, Q = self._kv, self._cp - origin
        for _ in range(self._p - self._kv_list.count(x)):
            kv, Q = insert_knot(kv, Q, self._p, x)
        halves = editing.split_knots(kv, Q, self._p, x)
        return self._shifted(origin, *halves[0]), self._shifted(origin, *halves[1])

    def _shifted(self, origin: FloatArray, knots: FloatArray, shifted: FloatArray) -> BSpline:
        """An open B-spline of this degree on control points ``origin + shifted``."""
        obj = BSpline.__new__(BSpline)
        check_knots(knots, len(shifted), self._p)
        P = shifted + origin
        obj._set_up(P, knots, self._p, False, read_only(P.copy()), (origin, shifted))
        return obj

    def reversed(self) -> BSpline:
        """The same points run backwards, ``rev(s) = self(n_segments − s)``: control points
        reversed, knots reflected (a closed spline keeps its start and stays closed).

        >>> BSpline([(0, 0), (1, 2), (3, 2), (4, 0)], clamped=True).reversed()(0.0)
        (4.0, 0.0)
        """
        p = self._p
        if not self._closed:
            return BSpline(self._user[::-1], p, editing.reversed_times(self._kv))
        n = len(self._user)
        # the wrap starts (p − 1) // 2 points back (see _wrapped): an even degree starts
        # between P[0] and P[1], so backwards the list starts at P[1]
        order = ((p - 1) % 2 - np.arange(n)) % n
        breaks = editing.reversed_times(self._kv[p : n + p + 1])
        return BSpline(self._user[order], p, breaks, closed=True)
