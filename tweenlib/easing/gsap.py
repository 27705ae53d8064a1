"""GSAP's ease names and their exact semantics: :func:`gsap`.

GSAP 3 (``gsap-core.js``, checked against release 3.15.0) names an ease ``family.direction``,
with ``direction`` one of ``in``, ``out``, ``inOut`` and ``.out`` the default (``"power2"``
is ``"power2.out"``); GSAP 2 spellings ``"Power2.easeOut"`` and ``"Linear.easeNone"`` still
work there and here. Parameters follow in parentheses. The families, as GSAP builds them:

* ``none`` / ``linear`` / ``power0``: ``t``; ``power1``..``power4`` (aliases ``quad``,
  ``cubic``, ``quart``, ``quint``; ``strong`` = ``power4``): ``in(t) = t^(n + 1)``;
* ``sine``, ``circ``, ``bounce``: Penner's (tweenlib's ``in_sine`` ... are the same curves);
* ``back.in(s)``/``back.out(s)`` (default ``s = 1.70158``): Penner's ``t²((s + 1)t − s)`` and
  its reflection; but ``back.inOut(s)`` joins those two halves with the **same** ``s``,
  where Penner (and tweenlib's ``in_out_back``) uses ``1.525·s``;
* ``elastic.out(a, p)``: ``a·2^(−10t)·sin((t − σ)·2π/p) + 1``, ``σ = p/(2π)·asin(1/a)``;
  ``elastic.in`` is its reflection ``1 − out(1 − t)`` (equal to Penner's in only for
  ``a = 1``) and ``elastic.inOut`` joins ``in`` and ``out`` halves. Defaults ``a = 1`` and
  ``p = 0.3``, but ``0.45`` for ``inOut``; an explicit ``p`` is used as given (no ×1.5
  stretch). ``a < 1`` is GSAP's "adjust the period": amplitude 1 and period ``p / a``;
* ``expo``: GSAP 3.14 and 3.15 (checked) blend it so that it lands exactly,
  ``in(t) = 2^(10(t − 1))·t + t⁶(1 − t)``; earlier 3.x releases used Penner's
  ``2^(10(t − 1))`` (tweenlib's ``in_expo``), which differs by up to 0.0079;
* ``steps(n)``: ``⌊(n + 1)·t⌋ / n`` capped at 1: n + 1 plateaus from 0 to 1, which is CSS
  ``steps(n + 1, jump-none)``. :func:`tweenlib.easing.get` reads the string ``"steps(5)"``
  as CSS (``steps(5, jump-end)``); ask :func:`gsap` for GSAP's.

Direction rules as GSAP's ``_insertEase``: ``out(t) = 1 − in(1 − t)`` and ``inOut`` is
``in(2t)/2`` then ``1 − in(2 − 2t)/2``. Where a GSAP ease is a tweenlib built-in (power,
sine, circ, bounce, back.in/out and elastic with the defaults) the built-in itself is
returned, with its fast kernels. GSAP's plugins (EasePack's ``rough``, ``slow``,
``expoScale``; ``CustomEase``) are not included.
"""

from __future__ import annotations

import functools
import re

import numpy as np

from tweenlib._validate import suggest
from tweenlib.easing import css, polynomial, smooth, springy  # noqa: F401 (fill BUILTINS)
from tweenlib.easing._core import BUILTINS, Easing, FloatArray, Made
from tweenlib.easing._syntax import (
    CSS_SPACE,
    ascii_lower,
    css_integer,
    css_number,
    split_args,
    strip_css,
)
from tweenlib.easing.compose import halves, reflected
from tweenlib.easing.css import steps
from tweenlib.easing.springy import AMPLITUDE, OVERSHOOT, PERIOD, back, elastic

__all__ = ["GSAP_FAMILIES", "gsap", "gsap_names"]

#: GSAP's lowercase family names and the tweenlib shape each is (``None``: GSAP's own).
GSAP_FAMILIES: dict[str, str | None] = {
    "none": "linear",
    "linear": "linear",
    "power0": "linear",
    "power1": "quad",
    "power2": "cubic",
    "power3": "quart",
    "power4": "quint",
    "quad": "quad",
    "cubic": "cubic",
    "quart": "quart",
    "quint": "quint",
    "strong": "quint",
    "sine": "sine",
    "circ": "circ",
    "bounce": "bounce",
    "back": None,
    "elastic": None,
    "expo": None,
}
#: GSAP's directions and tweenlib's prefix for each.
DIRECTIONS = {"in": "in", "out": "out", "inOut": "in_out"}
_LEGACY = {"easeIn": "in", "easeOut": "out", "easeInOut": "inOut", "easeNone": "out"}
_NAME = re.compile(r"([A-Za-z][A-Za-z0-9]*)(?:\.([A-Za-z]+))?")
#: The period of ``elastic.inOut`` when none is given (GSAP's ``type ? .3 : .45``).
IN_OUT_PERIOD = 0.45


def gsap_names() -> list[str]:
    """Every GSAP spelling :func:`gsap` accepts without parameters, sorted.

    >>> "power2.inOut" in gsap_names() and "Power2.easeOut" in gsap_names()
    True
    """
    found = set()
    for family in GSAP_FAMILIES:
        found.add(family)
        found.update(f"{family}.{d}" for d in DIRECTIONS)
        if family != "none":
            title = family.capitalize()
            found.update(f"{title}.{legacy}" for legacy in ("easeIn", "easeOut", "easeInOut"))
    found.add("Linear.easeNone")
    return sorted(found)


def gsap(name: str) -> Easing:
    """The easing GSAP means by ``name`` (forms and formulas in the module docstring).

    >>> gsap("power2.out") is gsap("power2") is gsap("Power2.easeOut")
    True
    >>> round(gsap("back.inOut(1.7)")(0.25), 12)  # in(0.5)/2 with s = 1.7, not 1.525·1.7
    -0.04375
    >>> gsap("steps(4)")(0.5)  # ⌊5·0.5⌋ / 4
    0.5
    """
    if not isinstance(name, str):
        raise TypeError(f"name must be a GSAP ease name string, got {name!r}")
    return _parse(name)


@functools.lru_cache(maxsize=256)
def _parse(spec: str) -> Easing:
    text = strip_css(spec)
    head, args = text, None
    if text.endswith(")") and "(" in text:
        cut = text.index("(")
        head, args = text[:cut], split_args(text[cut + 1 : -1])
    if head == "steps":
        return _steps(spec, args)
    found = _NAME.fullmatch(head) if not any(c in head for c in CSS_SPACE) else None
    if not found:
        raise ValueError(unknown_gsap(spec))
    family, direction = found.group(1), found.group(2) or "out"
    if family[0].isupper():  # GSAP 2 style: Power2.easeOut, Linear.easeNone
        if found.group(2) not in _LEGACY or ascii_lower(family) not in GSAP_FAMILIES:
            raise ValueError(unknown_gsap(spec))
        family, direction = ascii_lower(family), _LEGACY[direction]
        if family == "none":
            raise ValueError(unknown_gsap(spec))
    if family not in GSAP_FAMILIES or direction not in DIRECTIONS:
        raise ValueError(unknown_gsap(spec))
    numbers = [css_number(a, f"parameter {i + 1}", spec) for i, a in enumerate(args or [])]
    return _family(spec, family, direction, numbers)


def _family(spec: str, family: str, direction: str, numbers: list[float]) -> Easing:
    shape = GSAP_FAMILIES[family]
    if shape is not None:
        if numbers:
            raise ValueError(f"GSAP's {family} takes no parameters, got spec={spec!r}")
        if shape == "linear":
            return BUILTINS["linear"]
        return BUILTINS[f"{DIRECTIONS[direction]}_{shape}"]
    if family == "back":
        return _back(spec, direction, numbers)
    if family == "elastic":
        return _elastic(spec, direction, numbers)
    if numbers:
        raise ValueError(f"GSAP's expo takes no parameters, got spec={spec!r}")
    return _EXPO[direction]


def _back(spec: str, direction: str, numbers: list[float]) -> Easing:
    if len(numbers) > 1:
        raise ValueError(f"back takes one parameter (overshoot), got {len(numbers)} in {spec!r}")
    s = numbers[0] if numbers else OVERSHOOT
    if s == OVERSHOOT and direction != "inOut":
        return BUILTINS[f"{DIRECTIONS[direction]}_back"]
    shape = back(s)  # refuses a negative or non-finite overshoot, naming it
    if direction == "in":
        return shape.in_
    if direction == "out":
        return shape.out
    return halves(shape.in_, shape.out, f"gsap('back.inOut({s!r})')")


def _elastic(spec: str, direction: str, numbers: list[float]) -> Easing:
    if len(numbers) > 2:
        raise ValueError(
            f"elastic takes two parameters (amplitude, period), got {len(numbers)} in {spec!r}"
        )
    a = numbers[0] if numbers else AMPLITUDE
    default_period = IN_OUT_PERIOD if direction == "inOut" else PERIOD
    p = numbers[1] if len(numbers) > 1 else default_period
    if a <= 0.0:
        raise ValueError(f"amplitude must be > 0, got {a!r} in spec={spec!r}")
    if p <= 0.0:
        raise ValueError(f"period must be > 0, got {p!r} in spec={spec!r}")
    if a < 1.0:  # GSAP: "if amplitude is < 1, we simply adjust the period"
        a, p = 1.0, p / a
    if a == AMPLITUDE and p == PERIOD and direction != "inOut":
        return BUILTINS[f"{DIRECTIONS[direction]}_elastic"]
    out = elastic(a, p).out
    # For a = 1 Penner's in is exactly the reflection (σω = π/2); keep its direct form.
    ease_in = elastic(a, p).in_ if a == 1.0 else reflected(out, f"gsap elastic.in({a!r}, {p!r})")
    if direction == "in":
        return ease_in
    if direction == "out":
        return out
    return halves(ease_in, out, f"gsap('elastic.inOut({a!r}, {p!r})')")


def _steps(spec: str, args: list[str] | None) -> Easing:
    if not args or len(args) != 1:
        raise ValueError(f"GSAP's steps takes one integer (the count), got spec={spec!r}")
    n = css_integer(args[0], "n", spec)
    if n < 1:
        raise ValueError(f"n must be >= 1 for GSAP's steps, got {n} in spec={spec!r}")
    return steps(n + 1, "jump-none")


# --- GSAP's blended expo ----------------------------------------------------------------


def _expo_in_fast(t: float) -> float:
    g: float = 2.0 ** (10.0 * (t - 1.0))
    t2 = t * t
    return g * t + t2 * t2 * t2 * (1.0 - t)


def _expo_in_batch(t: FloatArray) -> FloatArray:
    t2 = t * t
    out: FloatArray = np.exp2(10.0 * (t - 1.0)) * t + t2 * t2 * t2 * (1.0 - t)
    return out


_EXPO_IN = Made("gsap('expo.in')", _expo_in_fast, _expo_in_batch)
_EXPO_OUT = reflected(_EXPO_IN, "gsap('expo.out')")
_EXPO: dict[str, Easing] = {
    "in": _EXPO_IN,
    "out": _EXPO_OUT,
    "inOut": halves(_EXPO_IN, _EXPO_OUT, "gsap('expo.inOut')"),
}


def unknown_gsap(spec: str) -> str:
    """The message for a name GSAP does not know, with the closest GSAP spellings."""
    text = strip_css(spec)
    options = [*gsap_names(), "back.out(1.7)", "elastic.out(1, 0.3)", "steps(5)"]
    near = suggest(text, options, 4) or suggest(text, options, 3, cutoff=0.3)
    hint = f"; closest: {', '.join(near)}" if near else ""
    return f"unknown GSAP ease {spec!r}{hint}"
