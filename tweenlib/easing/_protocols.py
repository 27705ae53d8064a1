"""The types of the easing machinery and its two protocols (internal).

:class:`Easing` is what every easing is (a float gives a float, an array an array);
:class:`ArrayFormula` is how an easing built at run time offers its array formula to
:func:`~tweenlib.easing._kernels.kernel`. The aliases name the forms an easing is compiled
into (docs/architecture.md, "Two evaluation paths"): the scalar formula, the array formula
(:data:`Batch`) and the unchecked kernel of the batch engines (:data:`Kernel`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol, overload, runtime_checkable

import numpy as np
import numpy.typing as npt

__all__ = ["ArrayFormula", "Batch", "Easing", "FloatArray", "Kernel", "Scalar"]

FloatArray = npt.NDArray[np.float64]
Batch = Callable[[FloatArray], FloatArray]
Scalar = Callable[[float], float]
#: An unchecked batch kernel, for engines whose input is already checked: ``kernel(t, out)``
#: writes ``ease(t)`` into ``out``.
Kernel = Callable[[FloatArray, FloatArray], None]


class Easing(Protocol):
    """An easing function: a float in [0, 1] gives a float; an array gives an array."""

    @overload
    def __call__(self, t: float, /) -> float: ...
    @overload
    def __call__(self, t: npt.NDArray[Any], /) -> FloatArray: ...


@runtime_checkable
class ArrayFormula(Protocol):
    """An easing object that offers its array formula to
    :func:`~tweenlib.easing._kernels.kernel`: the factory easings
    (:class:`~tweenlib.easing._core.Made`), CSS ``cubic-bezier``/``steps``, Flash's eases,
    ``linear()``."""

    def array_formula(self, t: FloatArray, /) -> FloatArray:
        """``ease(t)`` for a float64 array ``t`` already in [0, 1], without checks (the
        public call checks and clamps first)."""
        ...
