"""The sine of the easings' kernels (internal): :func:`sin_into`, a polynomial on
``[−π/2, π/2]``, and :func:`sin_reduced`, any argument reduced to that interval first.

``np.sin`` on float64 costs about 10 ns an element on the project's machine (numpy calls the
C library once per element there), more than the rest of a sine easing's kernel together.
A polynomial is a few multiply/add passes instead. Its coefficients are derived here, once:

1. the Taylor series of ``sin`` to ``x³¹`` (remainder below 1e-33 on ``|x| ≤ L = fl(π)/2``),
   in exact rational arithmetic;
2. **Chebyshev economization** (C. Lanczos, *Applied Analysis*, 1956, ch. VII; Hart et al.,
   *Computer Approximations*, 1968, § 3.5): the top term ``c·xⁿ`` is replaced by the
   lower-degree part of ``c·(xⁿ − Lⁿ·Tₙ(x/L)/2ⁿ⁻¹)``, which changes the polynomial by at
   most ``|c|·Lⁿ/2ⁿ⁻¹`` on ``[−L, L]``, down to degree 17 (nine odd terms; the terms dropped
   change it by under 1e-19 in all, against 2e-16 for a Taylor series of the same degree);
3. the coefficients rounded to floats, the ``x³`` one then moved by the fewest ulps that make
   the evaluated polynomial exactly ±1 at ±L (and ±½ in the halved form), so the easings
   keep their exact ends and ½ at ½.

Evaluated as ``x + x·y·Q(y)`` with ``y = x²`` (Horner in ``y``), the form libm's own
polynomials use: the last addition rounds once, so the result is within 2.3e-16 of
``math.sin`` on ``[−L, L]`` (tests/test_easing_kernels.py checks 4e-16 on a dense grid) and
odd exactly. Nine terms are 21 passes for ``in_out_sine`` against 26 for the Taylor series to
``x²¹`` that it replaces (bench/README.md, easing).

:func:`sin_reduced` takes the sine of a larger argument (elastic's ``(t − σ)·2π/p`` spans
``[−π/2, 6.5π)``) by Cody and Waite's additive reduction (W. J. Cody, W. Waite, *Software
Manual for the Elementary Functions*, 1980, ch. 8): ``k = rint(x/π)``, ``r = x − k·π`` with
``π`` split as ``P1 + P2``, ``P1`` of 33 significant bits so that ``k·P1`` is exact and
``x − k·P1`` too (Sterbenz) for ``|k| < 2²⁰``, then ``sin x = (−1)ᵏ·sin r``, the sign put on
``r`` (the polynomial is odd exactly). ``P2 = fl(π − P1)`` leaves ``|k|·3e-26`` of ``π``
unaccounted, so ``r`` is within one rounding (``ulp(r)/2 ≤ 1.2e-16``) of ``x − kπ``, and the
sine within 3.5e-16 of ``math.sin`` (the tests check 4e-16 on a dense grid of ``[−64, 64]``).
Thirteen passes before the polynomial (two of them the range check's reductions), against
about 17 ns an element for ``np.sin`` on such arguments.
"""

from __future__ import annotations

import math
from decimal import Decimal
from fractions import Fraction

import numpy as np

from tweenlib.easing._core import FloatArray

__all__ = ["HALF_PI", "sin_into", "sin_reduced"]

HALF_PI = 0.5 * math.pi
_TAYLOR_TERMS = 16  # to x^31
_TERMS = 9  # to x^17


def _chebyshev(n: int) -> list[int]:
    """The power-basis coefficients of the Chebyshev polynomial ``Tₙ`` (index = power)."""
    low, high = [1], [0, 1]
    for _ in range(n - 1):
        nxt = [0] + [2 * c for c in high]
        for i, c in enumerate(low):
            nxt[i] -= c
        low, high = high, nxt
    return high if n else low


def _economized() -> list[float]:
    """``c₀ … c₈`` of ``sin x ≈ Σ cₖ·x²ᵏ⁺¹`` on ``[−L, L]`` (steps 1 and 2 of the docstring)."""
    span = Fraction(HALF_PI)
    poly = {
        2 * k + 1: Fraction((-1) ** k, math.factorial(2 * k + 1)) for k in range(_TAYLOR_TERMS)
    }
    for n in range(2 * _TAYLOR_TERMS - 1, 2 * _TERMS, -2):
        top = poly.pop(n)
        for k, ck in enumerate(_chebyshev(n)[:n]):
            if ck:
                poly[k] -= top * span ** (n - k) * ck / 2 ** (n - 1)
    return [float(poly[2 * k + 1]) for k in range(_TERMS)]


def _scaled(coefficients: list[float], scale: float) -> tuple[float, ...]:
    """``Q`` for ``u = scale·x``: ``scale·sin(x) = u + u·v·Q'(v)`` with ``v = u²``, so
    ``Q'(v) = Q(v/scale²)/scale²`` (exact for ``scale`` = ½: powers of 4)."""
    inverse = 1.0 / (scale * scale)
    return tuple(c * inverse ** (k + 1) for k, c in enumerate(coefficients[1:]))


def _evaluate(
    u: FloatArray, q: tuple[float, ...], out: FloatArray, square: FloatArray | None = None
) -> None:
    """``out = u + u·v·Q(v)``, ``v = u²``, by Horner (``u`` is not ``out``; ``v`` is written
    into ``square`` when given, a buffer of ``u``'s shape that is neither)."""
    v = np.multiply(u, u, out=square)
    np.multiply(v, q[-1], out=out)
    out += q[-2]
    for c in q[-3::-1]:
        out *= v
        out += c
    out *= v
    out *= u
    out += u


def _pinned() -> tuple[tuple[float, ...], tuple[float, ...]]:
    """``Q`` for ``sin`` and for ``sin/2`` of a halved argument (step 3 of the docstring)."""
    base = _economized()
    ends = np.array([-HALF_PI, HALF_PI])
    for steps in (0, 1, -1, 2, -2, 3, -3):
        coefficients = list(base)
        for _ in range(abs(steps)):
            coefficients[1] = math.nextafter(coefficients[1], math.copysign(math.inf, steps))
        full, half = _scaled(coefficients, 1.0), _scaled(coefficients, 0.5)
        got_full, got_half = np.empty(2), np.empty(2)
        _evaluate(ends, full, got_full)
        _evaluate(0.5 * ends, half, got_half)
        if got_full.tolist() == [-1.0, 1.0] and got_half.tolist() == [-0.5, 0.5]:
            return full, half
    raise RuntimeError("no sine series with exact ends")  # pragma: no cover (checked at import)


_FULL, _HALF = _pinned()


def sin_into(u: FloatArray, out: FloatArray, *, half: bool = False) -> None:
    """``out = sin(u)`` for ``|u| ≤ π/2``, or with ``half``: ``out = sin(2u)/2`` for
    ``|u| ≤ π/4`` (``u`` is not ``out``).

    The halved form takes the argument already halved and returns the sine halved, as
    ``in_out_sine`` needs it, for one pass less (the ½ is folded into the coefficients).

    >>> out = np.empty(3)
    >>> sin_into(np.array([-HALF_PI, 0.0, HALF_PI]), out)
    >>> out.tolist()
    [-1.0, 0.0, 1.0]
    """
    _evaluate(u, _HALF if half else _FULL, out)


#: π to 50 decimals: more than the 33 + 53 bits of the split below need.
_PI_50 = Fraction(Decimal("3.14159265358979323846264338327950288419716939937510"))
_P1_BITS = 33
#: ``P1``: π to 33 significant bits (a multiple of 2⁻³¹, π being in [2, 4)); ``P2``: the rest.
_P1 = math.ldexp(round(_PI_50 * 2 ** (_P1_BITS - 2)), 2 - _P1_BITS)
_P2 = float(_PI_50 - Fraction(_P1))
_INV_PI = float(1 / _PI_50)
#: ``fl(q + 1.5·2⁵²)`` for ``|q| < 2⁵¹`` holds ``rint(q)`` in its low mantissa bits.
_ROUNDER = 1.5 * 2.0**52
#: The largest ``|k|`` for which ``k·P1`` is exact (a 33-bit times a 20-bit integer).
_K_LIMIT = 2.0**20


def sin_reduced(x: FloatArray, out: FloatArray | None = None) -> FloatArray:
    """``sin(x)`` for a float64 array, within 4e-16 of ``math.sin`` for ``|x| < 2²⁰·π``
    (module docstring); ``out`` may be ``x``. Larger or non-finite values anywhere in ``x``
    fall back to ``np.sin`` for the whole call.

    >>> sin_reduced(np.array([0.0, -HALF_PI, 20.0])).tolist() == [0.0, -1.0, math.sin(20.0)]
    True
    """
    if out is None:
        out = np.empty_like(x)
    # Two temporaries in all (q, r) and out: a third live block of a kernel's size made the
    # allocator hand memory back to the system and fault it in again on every call.
    q = np.multiply(x, _INV_PI)
    q += _ROUNDER  # rint(x/π) in the low bits
    low, high = (q.min() - _ROUNDER, q.max() - _ROUNDER) if q.size else (0.0, 0.0)
    if not (low > -_K_LIMIT and high < _K_LIMIT):  # also NaN, from ±inf or NaN in x
        return np.sin(x, out=out)
    r = np.subtract(q, _ROUNDER)  # k
    r *= -_P1
    r += x  # x − k·P1, exact (module docstring); x is not read again, so out may be x
    np.subtract(q, _ROUNDER, out=out)
    out *= _P2
    r -= out
    # (−1)ᵏ: the lowest mantissa bit of q is k's parity; moved to the sign bit of r
    parity = q.view(np.int64)
    parity &= 1
    parity <<= 63
    np.bitwise_xor(r.view(np.int64), parity, out=r.view(np.int64))
    _evaluate(r, _FULL, out, square=q)
    return out
