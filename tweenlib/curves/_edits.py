"""The editing doors of every curve and spline: ``split``, ``reversed``, ``sub`` and, on a
spline, ``join`` (internal: :class:`CurveEdits` is a base of ``Curve`` and
:class:`SplineEdits` of ``Spline``, in :mod:`tweenlib.curves.base`).

Each kind that can be cut or reversed overrides ``split`` and ``reversed`` in its own
module; the defaults here refuse. ``sub`` is ``split`` twice at the parameters of two arc
distances (the maths, which imports no curve class, is :mod:`tweenlib.curves.editing`);
``join`` is :func:`tweenlib.curves.joining.join`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, cast

from tweenlib.curves import editing

if TYPE_CHECKING:
    from tweenlib.curves.base import Curve, Spline
    from tweenlib.curves.bezier import BezierSpline

__all__ = ["CurveEdits", "SplineEdits"]


class CurveEdits:
    """``split``, ``reversed`` and ``sub`` of one segment (see the module docstring)."""

    __slots__ = ()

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
        piece: Curve = editing.sub_by_distance(cast("Curve", self), 1, d0, d1)
        return piece


class SplineEdits:
    """``split``, ``reversed``, ``sub`` and ``join`` of a spline (see the module docstring)."""

    __slots__ = ()

    if TYPE_CHECKING:  # (a slot of the shared class, set by its _init_poly)
        _n: int

    def _edit_form(self) -> Spline:
        """The spline ``split``, ``sub`` and ``join`` work on (a kind whose halves are not of
        its kind gives a BezierSpline)."""
        return cast("Spline", self)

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
        from tweenlib.curves.joining import join  # it imports base, which imports this module

        return join(cast("Spline", self), *others, continuity=continuity)
