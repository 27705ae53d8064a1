"""The operations every curve and spline offers through a module of their own: data form
(:mod:`~tweenlib.curves.serialize`), intersections (:mod:`~tweenlib.curves.intersect`,
:mod:`~tweenlib.curves.intersect_lines`), offsets (:mod:`~tweenlib.curves.offset`) and
rotation-minimizing frames (:mod:`~tweenlib.curves.frames`).

:class:`CurveOperations` is a base of the curves' shared class (``curves/base.py``): each
method is a thin door that checks what applies to this curve and hands it to its module,
so the shared class's own modules keep evaluation (``_evaluation``), arc length
(``_distances``), the geometric queries (``_queries``) and the editing doors (``_edits``),
and each operation its own maths.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Protocol, cast

from tweenlib.curves import frames as rmf
from tweenlib.curves import intersect, intersect_lines
from tweenlib.curves._shape import Path
from tweenlib.curves.frames import FrameTable
from tweenlib.typing import PointLike

if TYPE_CHECKING:
    from tweenlib.curves.base import Curve, Spline
    from tweenlib.curves.bezier import BezierSpline

__all__ = ["CurveOperations", "Operand"]


class Operand(Path, Protocol):
    """What the doors read of the curve they belong to: its public shape (:class:`Path`),
    whether it is closed, its frame tables and its closest-point query."""

    _closed: bool
    _frames: dict[Any, FrameTable] | None

    def _closest(self, point: Any) -> tuple[Any, Any, Any]: ...


class CurveOperations:
    """The doors to the operations with modules of their own (see the module docstring)."""

    __slots__ = ()
    _frames: dict[Any, FrameTable] | None  # (a slot of the shared class)

    # -- data form: a thin door to curves/serialize.py ---------------------------------------
    def to_dict(self: Operand) -> dict[str, object]:
        """A JSON-safe, versioned description that :func:`tweenlib.curves.from_dict` turns
        back into the same curve (:mod:`tweenlib.curves.serialize`).

        >>> from tweenlib.curves import CatmullRom, from_dict
        >>> c = CatmullRom([(0, 0), (1, 1), (2, 0)], alpha=0.5)
        >>> from_dict(c.to_dict())(0.7) == c(0.7)
        True
        """
        from tweenlib.curves import serialize  # serialize imports every curve kind

        return serialize.to_dict(self)

    # -- intersections, offsets, frames: thin doors to their own modules -------------------
    def intersections(self: Operand, other: Curve | Spline) -> list[tuple[float, float]]:
        """Sorted ``(t_self, t_other)`` where this 2-D curve crosses or touches ``other``
        (:mod:`tweenlib.curves.intersect`; tangencies included).

        >>> from tweenlib.curves import QuadraticBezier
        >>> QuadraticBezier((0, 0), (1, 2), (2, 0)).intersections(
        ...     QuadraticBezier((0, 1), (1, -1), (2, 1)))
        [(0.1464466094067262, 0.1464466094067262), (0.8535533905932737, 0.8535533905932737)]
        """
        from tweenlib.curves.base import Curve, Spline  # (base imports this module)

        if not isinstance(other, (Curve, Spline)):
            raise TypeError(f"other must be a Curve or Spline, got {other!r}")
        intersect.check_planar("the curve", self)
        intersect.check_planar("other", other)
        return intersect.curve_curve(self, self._closed, other, other._closed)

    def self_intersections(self: Operand) -> list[tuple[float, float]]:
        """Sorted ``(t1, t2)``, ``t1 < t2``, where this 2-D curve crosses or touches itself.

        >>> from tweenlib.curves import CubicBezier
        >>> [(round(a, 12), round(b, 12)) for a, b in
        ...  CubicBezier((0, 0), (2, 2), (-1, 2), (1, 0)).self_intersections()]
        [(0.112701665379, 0.887298334621)]
        """
        intersect.check_planar("the curve", self)
        return intersect.self_crossings(self, self._closed)

    def intersect_line(self: Operand, p: Any, direction: Any) -> list[tuple[float, float]]:
        """Sorted ``(t, s)``: this 2-D curve meets the line ``p + s·direction`` at ``t``.

        >>> from tweenlib.curves import QuadraticBezier
        >>> QuadraticBezier((-1, 1), (0, -1), (1, 1)).intersect_line((0, 0), (1, 0))
        [(0.5, 0.0)]
        """
        intersect.check_planar("the curve", self)
        return intersect_lines.curve_line(self, self._closed, p, direction)

    def intersect_segment(self: Operand, a: Any, b: Any) -> list[tuple[float, float]]:
        """Sorted ``(t, s)``: this 2-D curve meets the segment ``a + s·(b − a)``, s in [0, 1].

        >>> from tweenlib.curves import LinearBezier
        >>> LinearBezier((0, 0), (4, 0)).intersect_segment((1, -1), (1, 1))
        [(0.25, 0.5)]
        """
        intersect.check_planar("the curve", self)
        return intersect_lines.curve_line(self, self._closed, a, b, segment=True)

    def intersect_circle(self: Operand, center: PointLike, r: float) -> list[tuple[float, float]]:
        """Sorted ``(t, angle)``: this 2-D curve meets the circle at ``t``, at ``angle``
        (radians, ``atan2``) round ``center``.

        >>> from tweenlib.curves import LinearBezier
        >>> LinearBezier((-2, 0), (2, 0)).intersect_circle((0, 0), 1)
        [(0.25, 3.141592653589793), (0.75, 0.0)]
        """
        intersect.check_planar("the curve", self)
        return intersect_lines.curve_circle(self, self._closed, center, r)

    def offset(self: Operand, d: float, tolerance: float | None = None) -> BezierSpline:
        """A cubic Bezier spline at distance ``|d|`` from this 2-D curve, on the side of
        ``PathFollower``'s ``lateral_offset`` (:mod:`tweenlib.curves.offset`: fitted to
        ``tolerance``, loops of bends tighter than ``|d|`` trimmed, corners rounded).

        >>> from tweenlib.curves import LinearBezier
        >>> lane = LinearBezier((0, 0), (4, 0)).offset(-1.0)
        >>> lane(0.0), lane(float(lane.n_segments))
        ((0.0, 1.0), (4.0, 1.0))
        """
        from tweenlib.curves.base import Spline
        from tweenlib.curves.offset import offset_curve  # it builds on the kinds above base

        segs = self.segments if isinstance(self, Spline) else (cast("Curve", self),)
        return offset_curve(
            segs, self._closed, self.dim, lambda q: self._closest(q)[2], d, tolerance
        )

    def frames(self: Operand, t: Any, up: Any = None) -> tuple[Any, Any, Any]:
        """Rotation-minimizing ``(tangent, normal, binormal)`` at ``t`` on a 3-D curve
        (:mod:`tweenlib.curves.frames`: double reflection); tuples for a float, three
        ``t.shape + (3,)`` arrays for an array. The start normal is ``up`` projected
        normal to the start tangent (default: the axis least aligned with it).

        >>> from tweenlib.curves import QuadraticBezier
        >>> T, N, B = QuadraticBezier((0, 0, 0), (1, 0, 0), (1, 1, 0)).frames(1.0, up=(0, 0, 1))
        >>> [round(x, 12) + 0.0 for x in T + N + B]
        [0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0]
        """
        tables = self._frames
        if tables is None:
            tables = {}
            self._frames = tables
        return rmf.frames_at(self, self._closed, t, up, tables)
