"""The two evaluation paths of the easing functions: the checks of ``t`` and the dispatch
(internal), with the easings built at run time that carry both paths (:class:`Made`).

Every easing has two paths (docs/architecture.md, "Two evaluation paths"):

* a **scalar fast path** in the public function: Python float arithmetic only, taken for
  ``t`` strictly inside (0, 1). Its range test doubles as the NaN/inf check (NaN fails every
  comparison), so validation costs one or two float comparisons;
* everything else (the exact ends, ints, numpy scalars, float dust, bad values and arrays)
  goes through :func:`other`, which validates ``t`` and either returns the exact end value,
  re-enters the fast path with a clean float, or runs the whole-array formula (or, for a
  built-in with a hand-written kernel, that kernel: :func:`on_array`).

The built-ins are each defined once, by the source of their formula, and compiled into these
forms by :mod:`tweenlib.easing._define`; :data:`DEFINITIONS` is their one registry
(:mod:`tweenlib.easing._builtins`), which :data:`BUILTINS`, :func:`kernel` and
:func:`is_builtin` read. Factory easings (:class:`Made`, :class:`Family`) carry their two
paths themselves.

Domain: ``t`` must lie in [0, 1]. A value within ``END_DUST`` (1e-9) outside is clamped (float
dust); anything further out, NaN or ±inf raises ``ValueError`` naming ``t``. Extrapolation
is refused for every family alike, because several formulas (circ, the CSS solver, steps)
have no meaning outside [0, 1].

This module also re-exports the machinery of its siblings, so the easing modules take it from
one place: the types and protocols (:mod:`tweenlib.easing._protocols`), the registry
(:mod:`tweenlib.easing._builtins`), blocked evaluation and the kernels
(:mod:`tweenlib.easing._kernels`) and Penner's compositions
(:mod:`tweenlib.easing._compositions`). They are the same objects: no call layer.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable
from typing import Any, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import END_DUST, short
from tweenlib.easing._builtins import BUILTINS, DEFINITIONS, EasingDef, definition, is_builtin
from tweenlib.easing._compositions import (
    in_out_batch,
    in_out_scalar,
    mirrored_in_out_batch,
    mirrored_out_in_batch,
    out_in_batch,
    pin_ends,
    reflect_batch,
    select,
)
from tweenlib.easing._kernels import BLOCK, blocked, from_batch, kernel, on_array, spans
from tweenlib.easing._protocols import ArrayFormula, Batch, Easing, FloatArray, Kernel, Scalar

__all__ = [
    "BLOCK",
    "BUILTINS",
    "DEFINITIONS",
    "ArrayFormula",
    "Batch",
    "Easing",
    "EasingDef",
    "Family",
    "FloatArray",
    "Kernel",
    "Made",
    "Scalar",
    "blocked",
    "definition",
    "from_batch",
    "in_out_batch",
    "in_out_scalar",
    "is_builtin",
    "kernel",
    "make_family",
    "mirrored_in_out_batch",
    "mirrored_out_in_batch",
    "on_array",
    "other",
    "out_in_batch",
    "pin_ends",
    "reflect_batch",
    "select",
    "spans",
    "unit_array",
    "unit_scalar",
    "validated",
]


def unit_scalar(t: Any) -> float:
    """``t`` as a float in [0, 1] (dust clamped), or raise naming ``t``.

    >>> unit_scalar(1 + 1e-12), unit_scalar(0)
    (1.0, 0.0)
    """
    numpy_scalar = isinstance(t, np.generic)
    if isinstance(t, bool) or not isinstance(t, numbers.Real):
        raise TypeError(
            f"t must be a real number in [0, 1] or an ndarray of them, got {short(t)} "
            f"({type(t).__name__})"
        )
    x = float(t)
    if 0.0 <= x <= 1.0:
        return x
    if -END_DUST <= x < 0.0:
        return 0.0
    if 1.0 < x <= 1.0 + END_DUST:
        return 1.0
    shown = x if numpy_scalar else t  # "nan", not "np.float64(nan)"
    if math.isnan(x) or math.isinf(x):
        raise ValueError(f"t must be finite, got {shown!r}")
    raise ValueError(f"t must be in [0, 1], got {shown!r}")


def unit_array(t: npt.NDArray[Any]) -> FloatArray:
    """``t`` as a float64 array with every value in [0, 1] (dust clamped), or raise.

    Two reductions (min, max) in the common case; NaN propagates through both.

    >>> unit_array(np.array([0, 1]))
    array([0., 1.])
    """
    if t.dtype.kind not in "iuf":
        raise TypeError(f"t must be a real array, got dtype {t.dtype} in {short(t)}")
    arr = t.astype(np.float64, copy=False)
    if arr.size == 0 or (arr.min() >= 0.0 and arr.max() <= 1.0):
        return arr
    finite = np.isfinite(arr)
    if not finite.all():
        raise ValueError(f"t must be finite, got {float(arr[~finite].flat[0])!r} in {short(t)}")
    far = (arr < -END_DUST) | (arr > 1.0 + END_DUST)
    if far.any():
        raise ValueError(f"t must be in [0, 1], got {float(arr[far].flat[0])!r} in {short(t)}")
    return np.clip(arr, 0.0, 1.0)


def other(
    t: Any, fast: Callable[[float], float], batch: Batch, direct: Kernel | None = None
) -> Any:
    """Everything the fast path of an easing with ``f(0) = 0``, ``f(1) = 1`` did not take.

    ``fast`` is the public easing itself: it is re-entered only with a float strictly
    inside (0, 1), which its fast path always takes, so there is no recursion loop. Arrays
    run ``direct`` (a hand-written kernel) if given, else ``batch`` (:func:`on_array`).
    """
    if isinstance(t, np.ndarray) and t.ndim > 0:
        return on_array(direct, batch, unit_array(t))
    x = unit_scalar(t.item() if isinstance(t, np.ndarray) else t)
    if x == 0.0:
        return 0.0  # also turns -0.0 into 0.0
    if x == 1.0:
        return 1.0
    return fast(x)


def validated(t: Any, fast: Scalar, batch: Batch) -> Any:
    """Like :func:`other`, for easings whose end values are not 0 and 1 (CSS ``steps``)."""
    if isinstance(t, np.ndarray) and t.ndim > 0:
        return blocked(batch, unit_array(t))
    return fast(unit_scalar(t.item() if isinstance(t, np.ndarray) else t))


class Made:
    """An easing built at run time by a factory: the same two paths, one call deeper.

    ``fast`` must be valid on the open interval (0, 1); ``batch`` on arrays in [0, 1],
    exact at both ends.
    """

    __slots__ = ("_fast", "_name", "array_formula")

    def __init__(self, name: str, fast: Scalar, batch: Batch) -> None:
        self._name, self._fast = name, fast
        self.array_formula = batch
        """The array formula on a float64 array already in [0, 1], unchecked
        (:class:`ArrayFormula`: what :func:`kernel` compiles)."""

    @overload
    def __call__(self, t: float, /) -> float: ...
    @overload
    def __call__(self, t: npt.NDArray[Any], /) -> FloatArray: ...
    def __call__(self, t: Any, /) -> Any:
        if type(t) is float and 0.0 < t < 1.0:
            return self._fast(t)
        return other(t, self, self.array_formula)

    def __repr__(self) -> str:
        return self._name


class Family(tuple[Easing, Easing, Easing, Easing]):
    """The four variants of one easing shape, as a factory returns them.

    ``in_`` (slow start), ``out`` (slow end), ``in_out`` (``in`` on the first half, ``out`` on
    the second) and ``out_in`` (the other way round). It unpacks like a 4-tuple.
    """

    __slots__ = ()

    def __new__(cls, in_: Easing, out: Easing, in_out: Easing, out_in: Easing) -> Family:
        return super().__new__(cls, (in_, out, in_out, out_in))

    @property
    def in_(self) -> Easing:
        return self[0]

    @property
    def out(self) -> Easing:
        return self[1]

    @property
    def in_out(self) -> Easing:
        return self[2]

    @property
    def out_in(self) -> Easing:
        return self[3]


def make_family(
    label: str,
    fast: tuple[Scalar, Scalar, Scalar, Scalar],
    batch: tuple[Batch, Batch, Batch, Batch],
) -> Family:
    """A :class:`Family` from ``(in, out, in_half, out_half)`` scalar and batch formulas.

    ``in_half``/``out_half`` are the shapes used on each half of ``in_out``/``out_in`` (Penner
    stretches back's overshoot and elastic's period there); pass ``in``/``out`` again if not.
    """
    s_in, s_out, s_in_half, s_out_half = fast
    b_in, b_out, b_in_half, b_out_half = batch
    return Family(
        Made(f"{label}.in_", s_in, b_in),
        Made(f"{label}.out", s_out, b_out),
        Made(
            f"{label}.in_out",
            in_out_scalar(s_in_half, s_out_half),
            lambda t: in_out_batch(b_in_half, b_out_half, t),
        ),
        Made(
            f"{label}.out_in",
            in_out_scalar(s_out_half, s_in_half),
            lambda t: out_in_batch(b_in_half, b_out_half, t),
        ),
    )
