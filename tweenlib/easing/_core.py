"""Shared machinery of the easing functions (internal).

Every easing has two paths (docs/architecture.md, "Two evaluation paths"):

* a **scalar fast path** in the public function: Python float arithmetic only, taken for
  ``t`` strictly inside (0, 1). Its range test doubles as the NaN/inf check (NaN fails every
  comparison), so validation costs one or two float comparisons;
* everything else (the exact ends, ints, numpy scalars, float dust, bad values and arrays)
  goes through :func:`other`, which validates ``t`` and either returns the exact end value,
  re-enters the fast path with a clean float, or runs the whole-array formula (or, for a
  built-in with a hand-written kernel, that kernel: :func:`on_array`).

The built-ins are each defined once, by the source of their formula, and compiled into these
forms by :mod:`tweenlib.easing._define`; :data:`DEFINITIONS` is their one registry (the
public function, array formula and kernel of each), which :data:`BUILTINS` (every easing
with a name, CSS presets included), :func:`kernel` and :func:`is_builtin` read. Factory
easings (:class:`Made`) carry their two paths themselves.

Domain: ``t`` must lie in [0, 1]. A value within ``END_DUST`` (1e-9) outside is clamped (float
dust); anything further out, NaN or ±inf raises ``ValueError`` naming ``t``. Extrapolation
is refused for every family alike, because several formulas (circ, the CSS solver, steps)
have no meaning outside [0, 1].
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol, overload, runtime_checkable

import numpy as np
import numpy.typing as npt

from tweenlib._validate import END_DUST, short

FloatArray = npt.NDArray[np.float64]
Batch = Callable[[FloatArray], FloatArray]
Scalar = Callable[[float], float]
#: An unchecked batch kernel, for engines whose input is already checked: ``kernel(t, out)``
#: writes ``ease(t)`` into ``out``.
Kernel = Callable[[FloatArray, FloatArray], None]

#: The built-in easings by snake_case name: those of :data:`DEFINITIONS` and the CSS presets.
BUILTINS: dict[str, Easing] = {}


class Easing(Protocol):
    """An easing function: a float in [0, 1] gives a float; an array gives an array."""

    @overload
    def __call__(self, t: float, /) -> float: ...
    @overload
    def __call__(self, t: npt.NDArray[Any], /) -> FloatArray: ...


@runtime_checkable
class ArrayFormula(Protocol):
    """An easing object that offers its array formula to :func:`kernel`: the factory easings
    (:class:`Made`), CSS ``cubic-bezier``/``steps``, Flash's eases, ``linear()``."""

    def array_formula(self, t: FloatArray, /) -> FloatArray:
        """``ease(t)`` for a float64 array ``t`` already in [0, 1], without checks (the
        public call checks and clamps first)."""
        ...


@dataclass(frozen=True)
class EasingDef:
    """One built-in easing, as :func:`tweenlib.easing._define.define` compiled it."""

    name: str
    #: The source of the fast path (the formula behind its range test).
    source: str
    function: Easing
    array: Batch
    kernel: Kernel
    #: True when ``kernel`` is also the public array path (hand-written, or the formula
    #: compiled in place by :mod:`tweenlib.easing._inplace`).
    direct: bool


#: Every built-in compiled from one definition, by name: the one registry of the built-ins.
DEFINITIONS: dict[str, EasingDef] = {}


def definition(ease: object) -> EasingDef | None:
    """The definition of a compiled built-in, or None for any other object.

    >>> from tweenlib.easing import out_bounce
    >>> definition(out_bounce).direct, definition(print)
    (True, None)
    """
    found = DEFINITIONS.get(getattr(ease, "__name__", None) or "")
    return found if found is not None and found.function is ease else None


_builtin_ids: tuple[int, frozenset[int]] = (0, frozenset())


def is_builtin(ease: object) -> bool:
    """Whether ``ease`` is one of :data:`BUILTINS` (which all take arrays).

    An identity set derived from :data:`BUILTINS` (only ever added to) whenever it has grown,
    so the engines' per-row test is one set look-up.

    >>> from tweenlib.easing import ease_in, in_quad
    >>> is_builtin(in_quad), is_builtin(ease_in), is_builtin(lambda t: t)
    (True, True, False)
    """
    global _builtin_ids
    if _builtin_ids[0] != len(BUILTINS):
        _builtin_ids = (len(BUILTINS), frozenset(id(f) for f in BUILTINS.values()))
    return id(ease) in _builtin_ids[1]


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


#: Large arrays are evaluated in blocks of this many elements (a loop over blocks, never over
#: elements). A formula makes several temporaries; at 1e5 elements each is a fresh 800 kB
#: that malloc maps from (and returns to) the OS, and the page faults cost more than the
#: arithmetic. 256 kB temporaries are recycled by the allocator and stay in cache: measured
#: 1.5-2x faster on 1e5 elements than whole-array evaluation (4096-element blocks lose again
#: to the per-call overhead of numpy).
BLOCK = 32768


def spans(n: int) -> list[slice]:
    """``n`` elements cut into the nearest whole number of equal blocks of about
    :data:`BLOCK` (at most 1.5 of it): 10⁵ is three blocks of 33334, not three full ones and
    a 1696-element tail, which cost a fourth round of numpy calls (measured 8-11 % of
    in_out_sine's and out_bounce's array path on 10⁵ values).

    >>> [(s.start, s.stop) for s in spans(100_000)], len(spans(40_000)), spans(0)
    ([(0, 33334), (33334, 66668), (66668, 100000)], 1, [slice(0, 0, None)])
    """
    parts = max(1, (n + BLOCK // 2) // BLOCK)
    step = max(1, -(-n // parts))
    return [slice(start, min(start + step, n)) for start in range(0, n, step)] or [slice(0, 0)]


def blocked(batch: Batch, t: FloatArray) -> FloatArray:
    """``batch(t)``, evaluated in :func:`spans` of about :data:`BLOCK` elements."""
    cuts = spans(t.size)
    if len(cuts) == 1:
        return batch(t)
    flat = t.reshape(-1)
    out = np.empty_like(flat)
    for cut in cuts:
        out[cut] = batch(flat[cut])
    return out.reshape(t.shape)


def on_array(run: Kernel | None, batch: Batch, t: FloatArray) -> FloatArray:
    """The public array result on a checked ``t``: the hand-written kernel ``run`` if given,
    else the ``batch`` formula (:func:`blocked`).

    The kernel writes each block straight into one fresh output, so the only passes besides
    the formula are the checks of :func:`unit_array`; it gives the batch formula's bits (the
    series sines within 4e-16, see the kernels' notes below).

    >>> from tweenlib.easing import out_bounce
    >>> on_array(kernel(out_bounce), lambda t: t, np.array([[0.5, 1.0]])).tolist()
    [[0.765625, 1.0]]
    """
    if run is None:
        return blocked(batch, t)
    flat = t.reshape(-1)  # a view when contiguous; strided input is copied once
    out = np.empty(flat.size)
    for cut in spans(flat.size):  # blocks keep the kernel's temporaries in cache
        run(flat[cut], out[cut])
    return out.reshape(t.shape)


def in_out_batch(ease_in: Batch, ease_out: Batch, t: FloatArray) -> FloatArray:
    """Penner's in-out composition on an array: ``in(2t)/2`` below ½, ``½ + out(2t−1)/2`` above.

    Each half is evaluated on clipped arguments so the unused half never leaves [0, 1].
    """
    u = 2.0 * t
    low = 0.5 * ease_in(np.minimum(u, 1.0))
    u -= 1.0
    np.maximum(u, 0.0, out=u)
    high = 0.5 + 0.5 * ease_out(u)
    return select(t >= 0.5, low, high)


def select(mask: npt.NDArray[np.bool_], low: FloatArray, high: FloatArray) -> FloatArray:
    """``high`` where ``mask`` else ``low``, exactly, overwriting ``low`` and ``high``.

    Arithmetic with a 0/1 weight ``h``: ``low − low·h + high·h`` is ``low`` or ``high`` to the
    bit (both finite). Measured 5-10× faster than ``np.where`` on a random mask, whose
    per-element branch the CPU cannot predict.
    """
    h = mask.astype(np.float64)
    low -= low * h
    high *= h
    low += high
    return low


def mirrored_in_out_batch(ease_in: Batch, t: FloatArray) -> FloatArray:
    """:func:`in_out_batch` for a family with ``out(t) = 1 − in(1 − t)``, in fewer passes.

    With ``m = min(2t, 2 − 2t)`` and ``v = in(m)/2`` the value is ``v`` below ½ and ``1 − v``
    from ½ on, written ``h + (1 − 2h)·v`` with ``h`` = 0 or 1 (exact, no branch).
    """
    u = 2.0 * t
    np.minimum(u, 2.0 - u, out=u)
    v = 0.5 * ease_in(u)
    high = t >= 0.5
    v *= 1.0 - 2.0 * high
    v += high
    return v


def mirrored_out_in_batch(ease_in: Batch, t: FloatArray) -> FloatArray:
    """:func:`out_in_batch` for a mirrored family: ``½ ∓ in(|2t − 1|)/2`` below/above ½."""
    m = 2.0 * t
    m -= 1.0
    np.abs(m, out=m)
    v = 0.5 * ease_in(m)
    v *= 2.0 * (t >= 0.5) - 1.0
    v += 0.5
    return v


def out_in_batch(ease_in: Batch, ease_out: Batch, t: FloatArray) -> FloatArray:
    """The mirror composition: ``out(2t)/2`` below ½, ``½ + in(2t−1)/2`` above."""
    return in_out_batch(ease_out, ease_in, t)


def reflect_batch(ease: Batch) -> Batch:
    """``t ↦ 1 − ease(1 − t)``: the out-version of an in-easing (and back)."""

    def reflected(t: FloatArray) -> FloatArray:
        return 1.0 - ease(1.0 - t)

    return reflected


def pin_ends(t: FloatArray, out: FloatArray) -> FloatArray:
    """Put the exact end values 0 and 1 where ``t`` is 0 or 1 (formulas that only approach)."""
    np.copyto(out, t, where=(t == 0.0) | (t == 1.0))
    return out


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


def in_out_scalar(ease_in: Scalar, ease_out: Scalar) -> Scalar:
    """Penner's in-out composition for one float in (0, 1); exactly ½ at ½."""

    def in_out(t: float) -> float:
        if t < 0.5:
            return 0.5 * ease_in(2.0 * t)
        u = 2.0 * t - 1.0
        return 0.5 + 0.5 * ease_out(u) if u > 0.0 else 0.5

    return in_out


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


def validated(t: Any, fast: Scalar, batch: Batch) -> Any:
    """Like :func:`other`, for easings whose end values are not 0 and 1 (CSS ``steps``)."""
    if isinstance(t, np.ndarray) and t.ndim > 0:
        return blocked(batch, unit_array(t))
    return fast(unit_scalar(t.item() if isinstance(t, np.ndarray) else t))


# --- unchecked kernels (internal) --------------------------------------------------------
# A batch engine calls one easing per frame on a slice it has already made a float64 array
# in [0, 1] (its own clipped loop fraction): the checks of the public path (two reductions,
# a dust clip) and its fresh output cost more than a cheap formula on 10^4 elements. A kernel
# skips them and writes into the caller's buffer. It computes what the array formula
# computes, bit for bit, except the series sines (the sine easings' kernels in smooth.py and
# the sine of the in-place kernels, elastic's: _series.py, within 4e-16 of np.sin, exact
# ends); tests/test_easing_kernels.py checks all. A hand-written kernel is
# also the public array path, after the checks (on_array).


def from_batch(batch: Batch) -> Kernel:
    """A kernel running the batch formula ``batch`` into ``out``, a :func:`spans` block at a
    time.

    >>> out = np.empty(3)
    >>> from_batch(lambda t: t * t)(np.array([0.0, 0.5, 1.0]), out)
    >>> out.tolist()
    [0.0, 0.25, 1.0]
    """

    def run(t: FloatArray, out: FloatArray) -> None:
        for cut in spans(t.size):
            out[cut] = batch(t[cut])

    return run


def kernel(ease: object) -> Kernel:
    """The unchecked kernel of a built-in, a factory easing or a CSS easing, for engines whose
    input is already checked.

    ``kernel(ease)(t, out)`` sets ``out = ease(t)`` for a 1-d float64 ``t`` already in [0, 1]
    (no check: anything else gives garbage, not an error) and an ``out`` of the same shape
    that does not overlap ``t``. Easings with no batch formula raise ``TypeError``.

    >>> from tweenlib.easing import in_out_cubic
    >>> t, out = np.array([0.0, 0.25, 1.0]), np.empty(3)
    >>> kernel(in_out_cubic)(t, out)
    >>> out.tolist()
    [0.0, 0.0625, 1.0]
    """
    found = definition(ease)
    if found is not None:
        return found.kernel
    if not isinstance(ease, ArrayFormula):  # (Made, CubicBezier, Steps, Flash, linear())
        raise TypeError(f"ease has no batch kernel, got {short(ease)}")
    made = from_batch(ease.array_formula)
    return made
