"""Array evaluation in blocks, and the unchecked kernels of the batch engines (internal).

An array formula makes several temporaries, so large arrays run in :func:`spans` of about
:data:`BLOCK` elements (:func:`blocked`); a hand-written or in-place kernel writes each block
straight into one output (:func:`on_array`, the public array path of those built-ins).
:func:`kernel` gives any easing with a batch formula as a :data:`Kernel` for engines whose
input is already checked: a built-in's from its definition
(:data:`~tweenlib.easing._builtins.DEFINITIONS`), any other easing's from its
:class:`~tweenlib.easing._protocols.ArrayFormula` (:func:`from_batch`).
"""

from __future__ import annotations

import numpy as np

from tweenlib._validate import short
from tweenlib.easing._builtins import definition
from tweenlib.easing._protocols import ArrayFormula, Batch, FloatArray, Kernel

__all__ = ["BLOCK", "blocked", "from_batch", "kernel", "on_array", "spans"]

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
    the formula are the checks of :func:`~tweenlib.easing._core.unit_array`; it gives the
    batch formula's bits (the series sines within 4e-16, see the kernels' notes below).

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
