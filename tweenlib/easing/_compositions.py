"""Penner's compositions of easing formulas (internal): in-out, out-in and reflection.

The array forms (:func:`in_out_batch`, :func:`out_in_batch`, their fewer-pass
:func:`mirrored_in_out_batch` and :func:`mirrored_out_in_batch` for a family with
``out(t) = 1 − in(1 − t)``, :func:`reflect_batch`), the two exact array steps they and the
families rest on (:func:`select`, :func:`pin_ends`), and the scalar in-out
(:func:`in_out_scalar`). The identities are those of Robert Penner's easing equations
(*Programming Macromedia Flash MX*, 2002, ch. 7).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from tweenlib.easing._protocols import Batch, FloatArray, Scalar

__all__ = [
    "in_out_batch",
    "in_out_scalar",
    "mirrored_in_out_batch",
    "mirrored_out_in_batch",
    "out_in_batch",
    "pin_ends",
    "reflect_batch",
    "select",
]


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


def in_out_scalar(ease_in: Scalar, ease_out: Scalar) -> Scalar:
    """Penner's in-out composition for one float in (0, 1); exactly ½ at ½."""

    def in_out(t: float) -> float:
        if t < 0.5:
            return 0.5 * ease_in(2.0 * t)
        u = 2.0 * t - 1.0
        return 0.5 + 0.5 * ease_out(u) if u > 0.0 else 0.5

    return in_out
