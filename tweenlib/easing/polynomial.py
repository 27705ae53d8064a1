"""Polynomial easings: ``linear``, Penner's quad, cubic, quart and quint, and ``power(p)``.

Penner's polynomial family (R. Penner, *Programming Macromedia Flash MX*, 2002, ch. 7) with
``p(t) = tⁿ``:

* ``in(t) = p(t)``, ``out(t) = 1 − p(1 − t)``,
* ``in_out(t) = p(2t)/2`` below ½ and ``1 − p(2 − 2t)/2`` from ½ on,
* ``out_in(t) = (1 − p(1 − 2t))/2`` below ½ and ``(1 + p(2t − 1))/2`` from ½ on.

Each family is one definition: the source of ``in`` (:data:`MONOMIALS`), from which the other
three are derived by those identities (:mod:`tweenlib.easing._define`), except where a
family's ``out`` has a cheaper form of its own (:data:`OUT_SOURCES`). Powers are written as
products (``t * t * t``), which is both faster than ``**`` and exact at 0, ½ and 1; the array
formulas are the same polynomials on whole arrays, and the hand-written kernels
(``_k_*``, below) evaluate them in place, operation for operation.
"""

from __future__ import annotations

import numpy as np

from tweenlib._validate import positive
from tweenlib.easing._core import (
    Batch,
    Easing,
    Family,
    FloatArray,
    Kernel,
    make_family,
    mirrored_in_out_batch,
    mirrored_out_in_batch,
    reflect_batch,
)
from tweenlib.easing._define import define, mirrored, reflect

__all__ = [
    "in_cubic",
    "in_out_cubic",
    "in_out_quad",
    "in_out_quart",
    "in_out_quint",
    "in_quad",
    "in_quart",
    "in_quint",
    "linear",
    "out_cubic",
    "out_in_cubic",
    "out_in_quad",
    "out_in_quart",
    "out_in_quint",
    "out_quad",
    "out_quart",
    "out_quint",
    "power",
]


#: ``tⁿ`` as the source of each family's ``in`` (n = 2 … 5), the one definition of the family.
#: quart and quint square ``t`` first (``tt``), which also gives their fast path its
#: one-comparison range test (:data:`tweenlib.easing._define.SQUARE`). quad and cubic keep
#: ``t * t``: their in-out halves (``2.0 * t * t``) would round otherwise for subnormal ``t²``.
MONOMIALS = {
    "quad": (2, "return t * t"),
    "cubic": (3, "return t * t * t"),
    "quart": (4, "tt = t * t\nreturn tt * tt"),
    "quint": (5, "tt = t * t\nreturn t * tt * tt"),
}

#: A family's ``out`` in a form of its own, where it costs fewer operations than ``in``
#: reflected: Penner's own ``easeOutQuad``, ``−t(t − 2)``, written ``t(2 − t)``. It is
#: ``1 − (1 − t)²`` rearranged (two operations to three, so a faster call: bench/README.md)
#: and more accurate near 0, where ``1 − t`` drops the low bits of ``t`` (at ``t = 1e-10``
#: the reflection is off by 1e-6 of the value, this form by one rounding).
OUT_SOURCES = {"quad": "return t * (2.0 - t)"}

_POWER = {2: "²", 3: "³", 4: "⁴", 5: "⁵"}
_ADJECTIVE = {"quad": "Quadratic", "cubic": "Cubic", "quart": "Quartic", "quint": "Quintic"}
#: Each doc's example: (t, value) for in, out, in_out, out_in.
_EXAMPLES = {
    "quad": ("0.125", "0.375"),
    "cubic": ("0.0625", "0.4375"),
    "quart": ("0.03125", "0.46875"),
    "quint": ("0.015625", "0.484375"),
}


_OUT_FORM = {"quad": ", evaluated as ``t(2 − t)``"}


def _docs(family: str, n: int) -> tuple[str, str, str, str]:
    p, adj, (in_out_q, out_in_q) = _POWER[n], _ADJECTIVE[family], _EXAMPLES[family]
    half = 0.5**n
    form = _OUT_FORM.get(family, "")
    return (
        f"""{adj} ease-in: ``t{p}``.

    >>> in_{family}(0.5)
    {half!r}
    """,
        f"""{adj} ease-out: ``1 − (1 − t){p}`` (``in_{family}`` reflected{form}).

    >>> out_{family}(0.5)
    {1.0 - half!r}
    """,
        f"""{adj} ease-in-out: ``{2 ** (n - 1)}·t{p}`` below ½, ``1 − (2 − 2t){p}/2`` above.

    >>> in_out_{family}(0.25), in_out_{family}(0.5)
    ({in_out_q}, 0.5)
    """,
        f"""{adj} ease-out-in: ``(1 − (1 − 2t){p})/2`` below ½, ``(1 + (2t − 1){p})/2`` above.

    >>> out_in_{family}(0.25), out_in_{family}(0.5)
    ({out_in_q}, 0.5)
    """,
    )


def _monomial(n: int) -> Batch:
    """``t ↦ tⁿ`` on an array by repeated multiplication (a loop over n, not elements).

    For n = 4, 5 this rounds differently from the scalar source (which squares ``t·t``): the
    array path has always multiplied n times, as its kernels do, and keeps its bits.
    """

    def mono(t: FloatArray) -> FloatArray:
        out = t * t
        for _ in range(n - 2):
            out *= t
        return out

    return mono


def _family(family: str) -> tuple[Easing, Easing, Easing, Easing]:
    """Compile the four variants of one polynomial family from its ``in`` source."""
    n, src = MONOMIALS[family]
    d_in, d_out, d_in_out, d_out_in = _docs(family, n)
    b_in = _monomial(n)
    scope = globals()
    own_out = OUT_SOURCES.get(family)
    return (
        define(f"in_{family}", d_in, src, scope, array=b_in, kernel=_k_in(n)),
        # its own out form compiles its array formula and in-place kernel from that source
        define(f"out_{family}", d_out, own_out, scope)
        if own_out is not None
        else define(
            f"out_{family}",
            d_out,
            reflect(src),
            scope,
            array=reflect_batch(b_in),
            kernel=_k_out(n),
        ),
        define(
            f"in_out_{family}",
            d_in_out,
            "",
            scope,
            halves_of=mirrored(src),
            array=lambda t: mirrored_in_out_batch(b_in, t),
            kernel=_k_in_out(n),
        ),
        define(
            f"out_in_{family}",
            d_out_in,
            "",
            scope,
            halves_of=mirrored(src, out_in=True),
            array=lambda t: mirrored_out_in_batch(b_in, t),
            kernel=_k_out_in(n),
        ),
    )


def power(p: float) -> Family:
    """Penner's polynomial family for any real exponent ``p > 0``: ``in(t) = tᵖ``.

    ``out(t) = 1 − (1 − t)ᵖ`` and the in-out/out-in halves as in the module docstring;
    ``power(3)`` is the cubic family, ``power(1)`` is linear. Returns a :class:`Family`
    (``.in_``, ``.out``, ``.in_out``, ``.out_in``).

    >>> power(2.5).in_(0.5)
    0.1767766953
    >>> power(3).in_out(0.25) == in_out_cubic(0.25)
    True
    """
    e = positive("p", p)

    def s_in(t: float) -> float:
        return float(t**e)

    def s_out(t: float) -> float:
        return 1.0 - float((1.0 - t) ** e)

    def b_in(t: FloatArray) -> FloatArray:
        return np.power(t, e)

    b_out = reflect_batch(b_in)
    return make_family(f"power({e!r})", (s_in, s_out, s_in, s_out), (b_in, b_out, b_in, b_out))


# --- hand-written kernels (internal; see tweenlib.easing._core.kernel) -------------------
# The array formulas, operation for operation, written into the caller's ``out``: measured
# 2-3x faster than from_batch on 10^4 elements (no temporaries), so kept by hand.


def _k_linear(t: FloatArray, out: FloatArray) -> None:
    np.copyto(out, t)


def _k_power_into(u: FloatArray, n: int, out: FloatArray) -> None:
    """``out = uⁿ`` as the ``in`` source multiplies it (``u`` is not ``out``)."""
    np.multiply(u, u, out=out)
    for _ in range(n - 2):
        out *= u


def _k_in(n: int) -> Kernel:
    def run(t: FloatArray, out: FloatArray) -> None:
        _k_power_into(t, n, out)

    return run


def _k_out(n: int) -> Kernel:
    def run(t: FloatArray, out: FloatArray) -> None:
        _k_power_into(np.subtract(1.0, t), n, out)
        np.subtract(1.0, out, out=out)

    return run


def _k_in_out(n: int) -> Kernel:
    """:func:`mirrored_in_out_batch`: ``½·in(m)`` below ½ and ``1 − ½·in(m)`` from ½ on, the
    sign folded into the halving (``fl(−½·x) = −fl(½·x)``, so the bits are the same)."""

    def run(t: FloatArray, out: FloatArray) -> None:
        u = np.multiply(t, 2.0)
        w = np.subtract(2.0, u)
        np.minimum(u, w, out=u)
        _k_power_into(u, n, out)
        high = np.greater_equal(t, 0.5, out=w)  # as 0.0/1.0: float loops, not bool casts
        out *= np.subtract(0.5, high, out=u)
        out += high

    return run


def _k_out_in(n: int) -> Kernel:
    """:func:`mirrored_out_in_batch`: ``½ ∓ ½·in(|2t − 1|)``, sign folded into the halving."""

    def run(t: FloatArray, out: FloatArray) -> None:
        m = np.multiply(t, 2.0)
        m -= 1.0
        np.abs(m, out=m)
        _k_power_into(m, n, out)
        out *= (t >= 0.5) - 0.5
        out += 0.5

    return run


linear = define(
    "linear",
    """The identity ``f(t) = t`` (CSS ``linear``); a float in gives a float out.

    >>> linear(0.25), linear(1)
    (0.25, 1.0)
    """,
    "return +t",  # a new object for a 0-d or one-element array (a float returns itself)
    globals(),
    array=lambda t: np.array(t, dtype=np.float64),  # fresh: callers may write into it
    kernel=_k_linear,
)
in_quad, out_quad, in_out_quad, out_in_quad = _family("quad")
in_cubic, out_cubic, in_out_cubic, out_in_cubic = _family("cubic")
in_quart, out_quart, in_out_quart, out_in_quart = _family("quart")
in_quint, out_quint, in_out_quint, out_in_quint = _family("quint")
