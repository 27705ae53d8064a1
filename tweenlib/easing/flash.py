"""DOTween's ``Flash`` eases: :func:`flash` (``Flash``, ``InFlash``, ``OutFlash``, ``InOutFlash``).

DOTween (Demigiant, ``DOTween/Core/Easing/Flash.cs``, reached from ``EaseManager.Evaluate``)
reads its ``overshootOrAmplitude`` as a count ``n`` of flashes and its ``period`` ``p`` as how
they fade. With ``k = ⌈n·t⌉`` (the flash ``t`` is in) and ``s`` the position within it
(``n·t − (k − 1)``, measured in flashes so that whole counts land exactly on 0 and 1), rising
0 → 1 in odd flashes and falling 1 → 0 in even ones, the flash's shape is ``g(s)``: ``s``
(``Flash``), ``s²`` (``InFlash``), ``s(2 − s)`` (``OutFlash``) or the quadratic in-out of ``s``
(``InOutFlash``). Then

* ``p > 0``: ``g·(1 − p·k/n) + δ·k/n``, fading towards the end, where ``δ`` is the fraction
  of ``n`` (``n − ⌊n⌋``, or ``1 −`` that when ``⌊n⌋`` is odd);
* ``p < 0``: ``g·(1 − |p|·(1 − k/n))``, growing towards the end;
* ``p = 0``: ``g`` (DOTween's default);

capped at 1. An even count ends where it started (``f(1) = 0``): the flash returns.
"""

from __future__ import annotations

import math
from typing import Any, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import positive, real
from tweenlib.easing._core import FloatArray, validated

__all__ = ["FLASH_SHAPES", "Flash", "flash"]

#: DOTween's name of each flash shape.
FLASH_SHAPES = ("Flash", "InFlash", "OutFlash", "InOutFlash")


def _shape(kind: int, s: Any) -> Any:
    """The shape ``g(s)`` of one flash, for a float or an array ``s`` in [0, 1]."""
    if kind == 0:
        return s
    if kind == 1:
        return s * s
    if kind == 2:
        return s * (2.0 - s)
    u = 2.0 * s  # the quadratic in-out: u²/2, then 1 − (2 − u)²/2
    w = 2.0 - u
    low = 0.5 * u * u
    high = 1.0 - 0.5 * w * w
    if isinstance(u, np.ndarray):
        return np.where(u < 1.0, low, high)
    return low if u < 1.0 else high


class Flash:
    """One of DOTween's flash eases (formula in the module docstring)."""

    __slots__ = ("_decimals", "_kind", "count", "period", "shape")

    def __init__(self, shape: str, count: float, period: float) -> None:
        self.shape, self.count, self.period = shape, count, period
        self._kind = FLASH_SHAPES.index(shape)
        whole = math.trunc(count)
        frac = count - whole
        self._decimals = 1.0 - frac if whole % 2 == 1 else frac

    def _fast(self, t: float) -> float:
        n, p = self.count, self.period
        x = t * n  # in flashes: flash k spans (k - 1, k]
        k = math.ceil(x)
        rise = x - (k - 1)
        s = rise if k % 2 == 1 else 1.0 - rise
        g = _shape(self._kind, s)
        if p > 0.0:
            g = g + (g * (n - k) / n - g) * p + self._decimals * k / n
        elif p < 0.0:
            g = g + (g * k / n - g) * -p
        return float(min(g, 1.0))

    def array_formula(self, t: FloatArray, /) -> FloatArray:
        """The ease at each ``t`` of a float64 array already in [0, 1], without checks
        (:class:`~tweenlib.easing._core.ArrayFormula`: what ``kernel`` compiles)."""
        n, p = self.count, self.period
        x = t * n
        k = np.ceil(x)
        rise = x - (k - 1.0)
        s = np.where(np.mod(k, 2.0) == 1.0, rise, 1.0 - rise)
        g = _shape(self._kind, s)
        if p > 0.0:
            g = g + (g * (n - k) / n - g) * p + self._decimals * k / n
        elif p < 0.0:
            g = g + (g * k / n - g) * -p
        out: FloatArray = np.minimum(g, 1.0)
        return out

    @overload
    def __call__(self, t: float, /) -> float: ...
    @overload
    def __call__(self, t: npt.NDArray[Any], /) -> FloatArray: ...
    def __call__(self, t: Any, /) -> Any:
        return validated(t, self._fast, self.array_formula)

    def __repr__(self) -> str:
        return f"flash({self.shape!r}, {self.count!r}, {self.period!r})"


def flash(shape: str = "Flash", count: float = 1.70158, period: float = 0.0) -> Flash:
    """DOTween's ``SetEase(Ease.<shape>, count, period)``: ``count`` flashes, fading by ``period``.

    ``count`` is DOTween's ``overshootOrAmplitude`` (its default 1.70158 is kept; DOTween's
    editor suggests 16), ``period`` in [-1, 1] as in the module docstring.

    >>> f = flash("Flash", 4)
    >>> f(0.125), f(0.25), f(0.375), f(1.0)
    (0.5, 1.0, 0.5, 0.0)
    >>> flash("Flash", 4, 1.0)(0.25)
    0.75
    """
    if shape not in FLASH_SHAPES:
        raise ValueError(f"shape must be one of {', '.join(FLASH_SHAPES)}, got {shape!r}")
    return Flash(shape, positive("count", count), real("period", period))
