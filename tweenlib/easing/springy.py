"""Penner's overshooting easings: back, elastic and bounce, and the ``back``/``elastic`` factories.

Formulas from R. Penner, *Programming Macromedia Flash MX* (2002), ch. 7 (his
``easeInBack``, ``easeOutElastic``, ``easeOutBounce`` ...), with the same default constants:

* back, overshoot ``s`` (1.70158, a 10 % overshoot): ``in(t) = t²((s + 1)t − s)``, as Penner
  writes it (four operations: a faster call than ``t²(t + s(t − 1))``, bench/README.md), its
  array forms pinned to ``in(1) = 1``, which ``fl(s + 1) − s`` misses by an ulp for Penner's
  ``s``; ``out(t) = 1 + u²(u + s·t)`` with ``u = t − 1`` (= ``1 − in(1 − t)``, exact at both
  ends). The in-out/out-in halves use ``s·1.525`` as Penner's easeInOutBack;
* elastic, amplitude ``a ≥ 1`` and period ``p``:
  ``in(t) = −a·2^(10(t − 1))·sin((t − 1 − σ)·2π/p)``,
  ``out(t) = a·2^(−10t)·sin((t − σ)·2π/p) + 1`` with ``σ = p/(2π)·asin(1/a)``; the ends are
  Penner's special cases ``f(0) = 0``, ``f(1) = 1``. The halves use ``1.5·p`` (Penner's
  easeInOutElastic default ``p = 0.3·1.5``);
* bounce: ``out`` is four parabola arcs ``7.5625·(t − cᵢ)² + dᵢ`` with Penner's 7.5625 = 2.75²,
  evaluated as ``(2.75t − 2.75cᵢ)² + dᵢ``: every constant is then a short binary fraction
  (1.5, 2.25, 2.625; 0.75, 0.9375, 0.984375) and ``out(1) = 0.125² + 0.984375 = 1`` exactly.
  ``in(t) = 1 − out(1 − t)``.

Each family is one definition (:mod:`tweenlib.easing._define`): back's and elastic's
``in``/``out`` sources (``BACK_SOURCES``, ``ELASTIC_SOURCES``) with their constants as names,
which the built-ins, their halves and the factories all compile; bounce's arcs table
``ARCS``, from which the scalar chain, its reflections and the array envelope are written.
"""

from __future__ import annotations

import math

import numpy as np

from tweenlib._validate import non_negative, positive, real
from tweenlib.easing._core import (
    Batch,
    Easing,
    Family,
    FloatArray,
    in_out_batch,
    make_family,
    out_in_batch,
    reflect_batch,
)
from tweenlib.easing._define import array_formula, define, halves, reflect, scalar_formula

__all__ = [
    "back",
    "elastic",
    "in_back",
    "in_bounce",
    "in_elastic",
    "in_out_back",
    "in_out_bounce",
    "in_out_elastic",
    "out_back",
    "out_bounce",
    "out_elastic",
    "out_in_back",
    "out_in_bounce",
    "out_in_elastic",
]


def _compose(
    name: str, src_in: str, src_out: str, docs: tuple[str, str], b_in: Batch, b_out: Batch
) -> tuple[Easing, Easing]:
    """``in_out_X`` and ``out_in_X``: Penner's halves of the two sources and array formulas."""
    scope = globals()
    return (
        define(f"in_out_{name}", docs[0], "", scope, halves_of=halves(src_in, src_out, scope),
               array=lambda t: in_out_batch(b_in, b_out, t)),
        define(f"out_in_{name}", docs[1], "", scope, halves_of=halves(src_out, src_in, scope),
               array=lambda t: out_in_batch(b_in, b_out, t)),
    )  # fmt: skip


def _factory_family(label: str, sources: tuple[str, str], full: dict[str, float],
                    half: dict[str, float], pin: bool = False) -> Family:  # fmt: skip
    """A factory's :class:`Family` compiled from the same sources as the built-ins."""
    src_in, src_out = sources
    fast = tuple(scalar_formula(s, c) for c in (full, half) for s in (src_in, src_out))
    batch = tuple(array_formula(s, c, pin=pin) for c in (full, half) for s in (src_in, src_out))
    return make_family(label, (fast[0], fast[1], fast[2], fast[3]),
                       (batch[0], batch[1], batch[2], batch[3]))  # fmt: skip


# --- back -------------------------------------------------------------------------------

#: Penner's default overshoot (10 %) and the factor his in-out version scales it by.
OVERSHOOT = 1.70158
HALF_OVERSHOOT_FACTOR = 1.525
S, S2 = OVERSHOOT, OVERSHOOT * HALF_OVERSHOOT_FACTOR

#: ``in`` and ``out`` of back with overshoot ``S`` (``u = t − 1``); ``S + 1.0`` is folded into
#: one constant when the fast path is compiled.
BACK_SOURCES = (
    "tt = t * t\nreturn tt * ((S + 1.0) * t - S)",
    "u = t - 1.0\nreturn 1.0 + u * u * (u + S * t)",
)
_BACK_HALVES = (BACK_SOURCES[0].replace("S", "S2"), BACK_SOURCES[1].replace("S", "S2"))


in_back = define(
    "in_back",
    """Back ease-in: ``t²((s + 1)t − s)`` with ``s = 1.70158``; dips to about −0.1 first.

    >>> in_back(0.5)
    -0.0876975
    """,
    BACK_SOURCES[0],
    globals(),
    pin=True,
)
out_back = define(
    "out_back",
    """Back ease-out: ``1 + u²((s + 1)u + s)``, ``u = t − 1``, ``s = 1.70158``; overshoots 1.

    >>> out_back(0.5)
    1.0876975
    """,
    BACK_SOURCES[1],
    globals(),
)
in_out_back, out_in_back = _compose(
    "back",
    *_BACK_HALVES,
    (
        """Back ease-in-out: ``in_back(2t)/2`` below ½, ``½ + out_back(2t − 1)/2`` above, s·1.525.

    >>> in_out_back(0.25), in_out_back(0.5)
    (-0.09968184375, 0.5)
    """,
        """Back ease-out-in: ``out_back(2t)/2`` below ½, ``½ + in_back(2t − 1)/2`` above, s·1.525.

    >>> out_in_back(0.25), out_in_back(0.5)
    (0.59968184375, 0.5)
    """,
    ),
    array_formula(_BACK_HALVES[0], globals(), pin=True),
    array_formula(_BACK_HALVES[1], globals(), pin=True),
)


def back(overshoot: float = OVERSHOOT) -> Family:
    """Penner's back family for any ``overshoot ≥ 0`` (0 gives the cubic family).

    ``in(t) = t²((s + 1)t − s)``, ``out(t) = 1 − in(1 − t)``; ``in_out``/``out_in`` use
    ``s·1.525`` on their halves, so ``back()`` reproduces the four built-ins.

    >>> back(2.0).in_(0.5)
    -0.125
    >>> back().out(0.5) == out_back(0.5)
    True
    """
    s = non_negative("overshoot", overshoot)
    return _factory_family(
        f"back({s!r})", BACK_SOURCES, {"S": s}, {"S": s * HALF_OVERSHOOT_FACTOR}, pin=True
    )


# --- elastic ----------------------------------------------------------------------------

#: Penner's defaults: amplitude 1, period 0.3, and the in-out period stretch 1.5.
AMPLITUDE, PERIOD, HALF_PERIOD_FACTOR = 1.0, 0.3, 1.5


def _elastic_constants(a: float, p: float) -> dict[str, float]:
    """``A``, the phase shift ``SIG = p/(2π)·asin(1/a)`` and the angular frequency ``W = 2π/p``."""
    return {"A": a, "SIG": p / (2.0 * math.pi) * math.asin(1.0 / a), "W": 2.0 * math.pi / p}


#: ``in`` and ``out`` of elastic with amplitude ``A``, phase ``SIG`` and frequency ``W``.
ELASTIC_SOURCES = (
    "u = t - 1.0\nreturn -A * 2.0 ** (10.0 * u) * sin((u - SIG) * W)",
    "return A * 2.0 ** (-10.0 * t) * sin((t - SIG) * W) + 1.0",
)
_ELASTIC = _elastic_constants(AMPLITUDE, PERIOD)
_ELASTIC_HALF = _elastic_constants(AMPLITUDE, PERIOD * HALF_PERIOD_FACTOR)
A, SIG, W = _ELASTIC["A"], _ELASTIC["SIG"], _ELASTIC["W"]
SIG2, W2 = _ELASTIC_HALF["SIG"], _ELASTIC_HALF["W"]
_ELASTIC_HALVES = (
    ELASTIC_SOURCES[0].replace("SIG", "SIG2").replace("W", "W2"),
    ELASTIC_SOURCES[1].replace("SIG", "SIG2").replace("W", "W2"),
)

in_elastic = define(
    "in_elastic",
    """Elastic ease-in: ``−2^(10(t − 1))·sin((t − 1 − p/4)·2π/p)``, ``p = 0.3``; exact ends.

    >>> in_elastic(0.5)
    -0.015625
    """,
    ELASTIC_SOURCES[0],
    globals(),
    pin=True,
)
out_elastic = define(
    "out_elastic",
    """Elastic ease-out: ``2^(−10t)·sin((t − p/4)·2π/p) + 1``, ``p = 0.3``; exact ends.

    >>> out_elastic(0.5)
    1.015625
    """,
    ELASTIC_SOURCES[1],
    globals(),
    pin=True,
)
in_out_elastic, out_in_elastic = _compose(
    "elastic",
    *_ELASTIC_HALVES,
    (
        """Elastic ease-in-out: ``in(2t)/2`` below ½, ``½ + out(2t − 1)/2`` above, ``p = 0.45``.

    >>> in_out_elastic(0.5)
    0.5
    """,
        """Elastic ease-out-in: ``out(2t)/2`` below ½, ``½ + in(2t − 1)/2`` above, ``p = 0.45``.

    >>> out_in_elastic(0.5)
    0.5
    """,
    ),
    array_formula(_ELASTIC_HALVES[0], globals(), pin=True),
    array_formula(_ELASTIC_HALVES[1], globals(), pin=True),
)


def elastic(amplitude: float = AMPLITUDE, period: float = PERIOD) -> Family:
    """Penner's elastic family for ``amplitude ≥ 1`` and ``period > 0``.

    Formulas in the module docstring; ``in_out``/``out_in`` stretch the period by 1.5 as
    Penner's easeInOutElastic does, so ``elastic()`` reproduces the four built-ins. An
    amplitude below 1 cannot start at 0 (Penner silently used 1 instead), so it is refused.

    >>> elastic(2.0, 0.5).out(0.25)
    1.1767766953
    >>> elastic().out(0.5) == out_elastic(0.5)
    True
    """
    a, p = real("amplitude", amplitude), positive("period", period)
    if a < 1.0:
        raise ValueError(f"amplitude must be >= 1, got {amplitude!r}")
    full, half = _elastic_constants(a, p), _elastic_constants(a, p * HALF_PERIOD_FACTOR)
    return _factory_family(f"elastic({a!r}, {p!r})", ELASTIC_SOURCES, full, half, pin=True)


# --- bounce -----------------------------------------------------------------------------

#: Arcs 2-4 of the out-bounce in x = 2.75·t: (x − shift)² + lift (arc 1 is x²), each from
#: its join with the one before (x = 1, 2, 2.5): the one definition of bounce.
ARCS = ((1.0, 1.5, 0.75), (2.0, 2.25, 0.9375), (2.5, 2.625, 0.984375))
#: Penner's arcs halve: arc i (arc 1 included, as shift 0 and lift 0) has half-width
#: ``h = 2⁻ⁱ⁺¹``, spans ``[3 − 4h, 3 − 2h)`` in x, peaks at ``shift = 3 − 3h`` and lifts by
#: ``1 − h²`` (so it touches 1 at both ends; arc 1's left end, −1, is outside [0, 1]). The
#: array form reads ``h`` from the exponent of ``3 − x`` (:func:`_bounce_into`), which is why
#: this law is checked here, on the table.
_FIRST_ARC = (-1.0, 0.0, 0.0)
if any(
    (join, shift, lift) != (3.0 - 4.0 * h, 3.0 - 3.0 * h, 1.0 - h * h)
    for h, (join, shift, lift) in zip((1.0, 0.5, 0.25, 0.125), (_FIRST_ARC, *ARCS), strict=True)
):  # pragma: no cover (a guard on the constants above)
    raise AssertionError("bounce's arcs no longer halve: _bounce_into needs another form")

#: The exponent bits of a float64: ``bits & mask`` is the largest power of two ``≤ |v|``.
_EXPONENT = np.int64(0x7FF0000000000000)


def _bounce_into(u: FloatArray, out: FloatArray) -> None:
    """``out = out_bounce(u)`` on an array in [0, 1], with no branch: each element's arc read
    from the exponent of ``w = 3 − x`` (``u`` is not ``out``).

    With ``x = 2.75·u``, arc i holds ``w`` in ``(2h, 4h]`` (the ARCS law above), so the power
    of two ``E ≤ w`` is ``2h`` (at a join, where the arcs meet at exactly 1, ``E`` picks the
    arc before the one the scalar chain picks: the same 1). ``shift = 3 − 1.5E`` and
    ``lift = 1 − E²/4`` are then exact, and ``(x − shift)² + lift`` is the scalar path's
    ``t * t + lift`` after ``t = 2.75 * t − shift``, operation for operation: the same bits.
    ``w`` rounds only on arc 1 (``x < 1``), never out of ``[2, 3]``. Eleven passes, against
    fourteen for the lower envelope of the four parabolas that this replaces.
    """
    x = np.multiply(u, 2.75)
    e = np.subtract(3.0, x)
    np.bitwise_and(e.view(np.int64), _EXPONENT, out=e.view(np.int64))  # E
    np.multiply(e, e, out=out)
    out *= -0.25
    out += 1.0  # lift = 1 − E²/4
    e *= -1.5
    e += 3.0  # shift = 3 − 1.5E
    x -= e
    x *= x
    out += x


def _b_out_bounce(t: FloatArray) -> FloatArray:
    """The four arcs on an array (:func:`_bounce_into`)."""
    out = np.empty_like(t)
    _bounce_into(t, out)
    return out


def _first_reaching(x: float) -> float:
    """The least float ``t`` with ``fl(2.75·t) ≥ x``: ``t < it`` exactly when ``2.75·t < x``."""
    t = x / 2.75
    while 2.75 * t >= x:
        t = math.nextafter(t, 0.0)
    while 2.75 * t < x:
        t = math.nextafter(t, 1.0)
    return t


def _bounce_chain(*, checked: bool) -> str:
    """Penner's chain of arcs, compared on ``t`` itself (the joins found by
    :func:`_first_reaching`, so each branch is the one ``x = 2.75·t`` picks).

    ``checked`` folds the range test in: ``t > 0`` on the first arc, ``t < 1`` on the last
    (NaN fails every test), which costs less than a separate test. An arc rebinds ``t`` to
    its ``x`` or ``x − shift`` rather than naming a new local: measured fewer CPython 3.11
    instructions per call (a frame slot fewer), and ``t`` is not read again on that branch.
    """
    arcs = [f"if t < {_first_reaching(1.0)!r}:"]
    arcs += ["    if t > 0.0:", "        t = 2.75 * t", "        return t * t"] if checked else [
        "    t = 2.75 * t", "    return t * t"]  # fmt: skip
    for i, (_join, shift, lift) in enumerate(ARCS):
        last = i == len(ARCS) - 1
        if last and not checked:
            arcs += ["else:"]
        else:
            upper = ARCS[i + 1][0] if not last else None
            test = f"t < {_first_reaching(upper)!r}" if upper is not None else "t < 1.0"
            arcs += [f"elif {test}:"]
        arcs += [f"    t = 2.75 * t - {shift!r}", f"    return t * t + {lift!r}"]
    return "\n".join(arcs)


#: The out-bounce on [0, 1] (the last arc also takes t = 1), for the reflections.
BOUNCE_SOURCE = _bounce_chain(checked=False)
_IN_BOUNCE_SOURCE = reflect(BOUNCE_SOURCE)
_b_in_bounce = reflect_batch(_b_out_bounce)


def _k_in_bounce(t: FloatArray, out: FloatArray) -> None:
    _bounce_into(np.subtract(1.0, t), out)
    np.subtract(1.0, out, out=out)


out_bounce = define(
    "out_bounce",
    """Bounce ease-out: Penner's four arcs ``7.5625(t − cᵢ)² + dᵢ``; exactly 1 at 1.

    >>> out_bounce(0.5), out_bounce(1.0)
    (0.765625, 1.0)
    """,
    _bounce_chain(checked=True),
    globals(),
    checked=True,
    array=_b_out_bounce,
    kernel=_bounce_into,
)
in_bounce = define(
    "in_bounce",
    """Bounce ease-in: ``1 − out_bounce(1 − t)``.

    >>> in_bounce(0.5)
    0.234375
    """,
    _IN_BOUNCE_SOURCE,
    globals(),
    array=_b_in_bounce,
    kernel=_k_in_bounce,
)
in_out_bounce, out_in_bounce = _compose(
    "bounce",
    _IN_BOUNCE_SOURCE,
    BOUNCE_SOURCE,
    (
        """Bounce ease-in-out: ``(1 − out_bounce(1 − 2t))/2``, then ``(1 + out_bounce(2t − 1))/2``.

    >>> in_out_bounce(0.25), in_out_bounce(0.5)
    (0.1171875, 0.5)
    """,
        """Bounce ease-out-in: ``out_bounce(2t)/2`` below ½, ``½ + in_bounce(2t − 1)/2`` above.

    >>> out_in_bounce(0.25), out_in_bounce(0.5)
    (0.3828125, 0.5)
    """,
    ),
    _b_in_bounce,
    _b_out_bounce,
)
