"""The geometric queries of every curve and spline: its tight bounding box and its closest
point to a query point (internal: :class:`GeometricQueries` is a base of the curves' shared
class in :mod:`tweenlib.curves.base`; ``Curve.closest`` and ``Spline.closest`` there give
the answer in their own parameter).

The maths is elsewhere: the box from the derivative's real roots in
:mod:`tweenlib.curves.geometry`, the closest point in :mod:`tweenlib.curves._closest`
(its index of pruned pieces, built on the first query and kept, like the arc table).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tweenlib._validate import finite_array
from tweenlib.curves import geometry
from tweenlib.curves._closest import ClosestIndex
from tweenlib.curves._input import as_point
from tweenlib.curves._state import CurveState

__all__ = ["GeometricQueries"]

Point = tuple[float, ...]


class GeometricQueries(CurveState):
    """Bounding box and closest point (see the module docstring)."""

    __slots__ = ()

    def bbox(self) -> tuple[Point, Point]:
        """Tight axis-aligned box ``(lower, upper)`` from the derivative's real roots.

        >>> from tweenlib.curves import QuadraticBezier
        >>> QuadraticBezier((0, 0), (1, 2), (2, 0)).bbox()
        ((0.0, 0.0), (2.0, 1.0))
        """
        p = self._poly
        return geometry.bbox_segments(p.coefs[0], p.coefs[0][:, 0], p.ends)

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
