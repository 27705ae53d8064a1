"""Godot's transitions and eases: :func:`godot` and the ``"back_out"``-style names.

Godot 4's ``Tween`` takes a transition (``Tween.TRANS_*``) and an ease (``Tween.EASE_*``);
its curves are ``scene/animation/easing_equations.h``. The enum values, as Godot numbers them:

====  =====================  ====  ==================
 0    ``TRANS_LINEAR``        6    ``TRANS_ELASTIC``
 1    ``TRANS_SINE``          7    ``TRANS_CUBIC``
 2    ``TRANS_QUINT``         8    ``TRANS_CIRC``
 3    ``TRANS_QUART``         9    ``TRANS_BOUNCE``
 4    ``TRANS_QUAD``          10   ``TRANS_BACK``
 5    ``TRANS_EXPO``          11   ``TRANS_SPRING``
====  =====================  ====  ==================

and ``EASE_IN`` = 0, ``EASE_OUT`` = 1, ``EASE_IN_OUT`` = 2 (Godot's default), ``EASE_OUT_IN`` = 3.

Every transition is Penner's, so each pair is the tweenlib built-in of that shape, with
these differences, all taken from Godot's source:

* ``EASE_OUT_IN`` of back and elastic joins Godot's own ``out`` and ``in`` halves, which
  keep ``s = 1.70158`` and ``p = 0.3``; Penner's (and tweenlib's ``out_in_back``,
  ``out_in_elastic``) stretch them as for in-out (``1.525·s``, ``1.5·p``);
* ``TRANS_SPRING`` is Godot's own curve, ``out(t) = (sin(πt(0.2 + 2.5t³))·(1 − t)^2.2 + t)
  ·(1 + 1.2(1 − t))``, ``in(t) = 1 − out(1 − t)``;
* not reproduced: Godot's expo shifts Penner's by 0.1 % (``in − 0.001``, ``out·1.001``),
  so it starts at −2.3e-5 and overshoots to 1.00002 just before its end; Godot's back uses
  the single-precision ``1.70158f``. Both differ from tweenlib's by less than 1.1e-3.
"""

from __future__ import annotations

import math
import operator
from typing import Any

import numpy as np

from tweenlib._validate import suggest
from tweenlib.easing import css, polynomial, smooth, springy  # noqa: F401 (fill BUILTINS)
from tweenlib.easing._core import BUILTINS, Easing, FloatArray, Made
from tweenlib.easing._syntax import ascii_lower, strip_css
from tweenlib.easing.compose import halves, reflected

__all__ = ["EASES", "TRANSITIONS", "godot", "godot_name", "godot_names"]

#: Godot's ``Tween.TransitionType`` names, in enum order (``TRANS_LINEAR`` = 0 ...).
TRANSITIONS = (
    "linear",
    "sine",
    "quint",
    "quart",
    "quad",
    "expo",
    "elastic",
    "cubic",
    "circ",
    "bounce",
    "back",
    "spring",
)
#: Godot's ``Tween.EaseType`` names, in enum order (``EASE_IN`` = 0 ...).
EASES = ("in", "out", "in_out", "out_in")


def godot_names() -> list[str]:
    """The ``transition_ease`` names (``"back_out"``, ``"quad_in_out"``) and ``"linear"``.

    >>> "spring_out_in" in godot_names(), len(godot_names())
    (True, 45)
    """
    return sorted({"linear", *(f"{t}_{e}" for t in TRANSITIONS[1:] for e in EASES)})


def godot(trans: str | int, ease: str | int = "in_out") -> Easing:
    """The easing of Godot's ``Tween.set_trans(trans).set_ease(ease)``.

    ``trans`` and ``ease`` are Godot's enum names (``"TRANS_BACK"``, ``"back"``; ``"EASE_OUT"``,
    ``"out"``; ASCII case-insensitive) or their integer values; ``ease`` defaults to Godot's
    ``EASE_IN_OUT``. Differences from the built-ins are in the module docstring.

    >>> from tweenlib.easing import out_back
    >>> godot("TRANS_BACK", "EASE_OUT") is godot(10, 1) is out_back
    True
    >>> godot("spring", "out")(0.5) > 1.0
    True
    """
    t = _member("trans", trans, TRANSITIONS, "TRANS_")
    e = _member("ease", ease, EASES, "EASE_")
    return _PAIRS[(t, e)]


def _member(name: str, value: Any, options: tuple[str, ...], prefix: str) -> str:
    if isinstance(value, (int, np.integer)) and not isinstance(value, bool):
        index = operator.index(value)
        if 0 <= index < len(options):
            return options[index]
        raise ValueError(
            f"{name} must be a Godot {prefix}* value 0..{len(options) - 1}, got {value!r}"
        )
    if not isinstance(value, str):
        raise TypeError(
            f"{name} must be a Godot {prefix}* name or integer, got {value!r} "
            f"({type(value).__name__})"
        )
    key = ascii_lower(strip_css(value))
    for lead in ("tween.", ascii_lower(prefix)):
        if key.startswith(lead):
            key = key[len(lead) :]
    if key in options:
        return key
    spelled = [f"{prefix}{o.upper()}" for o in options]
    near = suggest(value.upper(), spelled, 3) or suggest(key, options, 3)
    hint = f"; closest: {', '.join(near)}" if near else ""
    raise ValueError(f"{name} must be one of {', '.join(spelled)}, got {value!r}{hint}")


# --- Godot's spring transition ------------------------------------------------------------


def _spring_out_fast(t: float) -> float:
    s = 1.0 - t
    wave = math.sin(t * math.pi * (0.2 + 2.5 * t * t * t))
    g: float = s**2.2
    return (wave * g + t) * (1.0 + 1.2 * s)


def _spring_out_batch(t: FloatArray) -> FloatArray:
    s = 1.0 - t
    wave = np.sin(t * np.pi * (0.2 + 2.5 * t * t * t))
    out: FloatArray = (wave * np.power(s, 2.2) + t) * (1.0 + 1.2 * s)
    return out


_SPRING_OUT = Made("godot('spring', 'out')", _spring_out_fast, _spring_out_batch)
_SPRING_IN = reflected(_SPRING_OUT, "godot('spring', 'in')")


def _pairs() -> dict[tuple[str, str], Easing]:
    pairs: dict[tuple[str, str], Easing] = {}
    for trans in TRANSITIONS:
        for ease in EASES:
            if trans == "linear":
                pairs[(trans, ease)] = BUILTINS["linear"]
            elif trans != "spring":
                pairs[(trans, ease)] = BUILTINS[f"{ease}_{trans}"]
    for trans in ("back", "elastic"):  # Godot's out_in keeps the unstretched halves
        pairs[(trans, "out_in")] = halves(
            BUILTINS[f"out_{trans}"], BUILTINS[f"in_{trans}"], f"godot({trans!r}, 'out_in')"
        )
    pairs[("spring", "in")] = _SPRING_IN
    pairs[("spring", "out")] = _SPRING_OUT
    pairs[("spring", "in_out")] = halves(_SPRING_IN, _SPRING_OUT, "godot('spring', 'in_out')")
    pairs[("spring", "out_in")] = halves(_SPRING_OUT, _SPRING_IN, "godot('spring', 'out_in')")
    return pairs


_PAIRS = _pairs()


def godot_name(name: str) -> Easing | None:
    """The easing a ``transition_ease`` name means (``"back_out"``), or None if it is not one.

    >>> from tweenlib.easing import in_out_quad
    >>> godot_name("quad_in_out") is in_out_quad, godot_name("in_out_quad")
    (True, None)
    """
    if name == "linear":
        return BUILTINS["linear"]
    trans, _, ease = name.partition("_")
    if trans in TRANSITIONS and ease in EASES:
        return _PAIRS[(trans, ease)]
    return None
