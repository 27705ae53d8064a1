"""Easings built from other easings: the reflection and the two-halves composition.

Other ecosystems build their variants from one curve in ways Penner's formulas do not
always match (GSAP derives ``in`` and ``inOut`` from ``out``; Godot's ``EASE_OUT_IN`` keeps
the unstretched back and elastic). These two constructions express them on any easing
that has a float and an array path (a built-in, a factory easing, a CSS easing):

* ``reflected(f)(t) = 1 − f(1 − t)``;
* ``halves(f, g)(t) = f(2t)/2`` below ½ and ``½ + g(2t − 1)/2`` from ½ on (exactly ½ at ½).

Both are :class:`~tweenlib.easing._core.Made` easings: the same checks, exact ends, and a
batch form that calls the parts' own array paths.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tweenlib.easing._core import Easing, FloatArray, Made, in_out_batch

__all__ = ["halves", "reflected"]


def reflected(ease: Easing, name: str | None = None) -> Made:
    """``t ↦ 1 − ease(1 − t)``: the out-version of an in-easing, and back.

    >>> from tweenlib.easing import in_quad, out_quad
    >>> reflected(in_quad)(0.25) == out_quad(0.25)
    True
    """
    _check_easing("ease", ease)

    def fast(t: float) -> float:
        return 1.0 - float(ease(1.0 - t))

    def batch(t: FloatArray) -> FloatArray:
        out: FloatArray = 1.0 - ease(np.subtract(1.0, t))
        return out

    return Made(name or f"reflected({ease!r})", fast, batch)


def halves(first: Easing, second: Easing, name: str | None = None) -> Made:
    """``first(2t)/2`` below ½ and ``½ + second(2t − 1)/2`` from ½ on.

    ``halves(in_X, out_X)`` is Penner's in-out and ``halves(out_X, in_X)`` his out-in.

    >>> from tweenlib.easing import in_cubic, in_out_cubic, out_cubic
    >>> halves(in_cubic, out_cubic)(0.25) == in_out_cubic(0.25)
    True
    """
    _check_easing("first", first)
    _check_easing("second", second)

    def fast(t: float) -> float:
        if t < 0.5:
            return 0.5 * float(first(2.0 * t))
        u = 2.0 * t - 1.0
        return 0.5 + 0.5 * float(second(u)) if u > 0.0 else 0.5

    def batch(t: FloatArray) -> FloatArray:
        return in_out_batch(first, second, t)

    return Made(name or f"halves({first!r}, {second!r})", fast, batch)


def _check_easing(name: str, ease: Any) -> None:
    if not callable(ease):
        raise TypeError(f"{name} must be an easing (a callable), got {ease!r}")
