"""The state every curve and spline keeps: its piecewise polynomial
(:class:`~tweenlib.curves._poly.PiecewisePoly`), the local copies of it the scalar path
reads, and the caches built on first use; set up by ``_init_poly`` and pickled without the
generated Horner functions (internal: :class:`CurveState` is the one slotted base of the
curves' shared class in :mod:`tweenlib.curves.base`, whose docstring says what a subclass
passes to ``_init_poly``).

Every member module of the shared class (evaluation, distances, geometric queries) derives
from this class and adds no slot of its own, so they combine with one instance layout and
no curve gains a ``__dict__``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from tweenlib.curves._poly import PiecewisePoly
from tweenlib.typing import FloatArray

if TYPE_CHECKING:
    from tweenlib.curves._closest import ClosestIndex
    from tweenlib.curves._poly import ScalarEval
    from tweenlib.curves.arclength import ArcTable
    from tweenlib.curves.frames import FrameTable

__all__ = ["CurveState"]

Point = tuple[float, ...]


class CurveState:
    """The representation and its caches (see the module docstring)."""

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
    _poly: PiecewisePoly
    _n: int  # number of segments
    _closed: bool
    _f0: ScalarEval  # the Horner functions of the point and its first two derivatives
    _f1: ScalarEval
    _f2: ScalarEval
    _flat0: tuple[Point, ...]  # their coefficients, one row a segment
    _flat1: tuple[Point, ...]
    _flat2: tuple[Point, ...]
    _ends_t: tuple[Point, ...]  # the exact end point of each segment
    _arc: ArcTable | None
    _len: float | None
    _nearest: ClosestIndex | None
    _frames: dict[Any, FrameTable] | None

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
        self._arc = None
        self._len = None  # lazy, like the table; the table keeps it
        self._nearest = None
        self._frames = None  # by up: built on first use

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
