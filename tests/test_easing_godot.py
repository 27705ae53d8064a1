"""tweenlib.easing.godot: Godot's TRANS_*/EASE_* pairs against Godot's easing equations."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest

from tests.helpers import bounce_out
from tweenlib import easing
from tweenlib.easing import get, godot
from tweenlib.easing.godot import EASES, TRANSITIONS, godot_names

Curve = Callable[[float], float]
F32_S = 1.7015800476074219  # Godot's 1.70158f
F32_P = 0.30000001192092896  # Godot's 0.3f

# --- scene/animation/easing_equations.h with b = 0, c = 1, d = 1, transcribed (the oracle) ---


def halves_of(first: Curve, second: Curve) -> Curve:
    return lambda t: first(2 * t) / 2 if t < 0.5 else 0.5 + second(2 * t - 1) / 2


def elastic_in(t: float, p: float = F32_P) -> float:
    if t in (0, 1):
        return t
    t -= 1
    return -(2 ** (10 * t) * math.sin((t - p / 4) * 2 * math.pi / p))


def elastic_out(t: float, p: float = F32_P) -> float:
    if t in (0, 1):
        return t
    return 2 ** (-10 * t) * math.sin((t - p / 4) * 2 * math.pi / p) + 1


def back_in(t: float, s: float = F32_S) -> float:
    return t * t * ((s + 1) * t - s)


def back_out(t: float, s: float = F32_S) -> float:
    t -= 1
    return t * t * ((s + 1) * t + s) + 1


def spring_out(t: float) -> float:
    s = 1.0 - t
    return (math.sin(t * math.pi * (0.2 + 2.5 * t**3)) * s**2.2 + t) * (1.0 + 1.2 * s)


def family(ease_in: Curve, ease_out: Curve, in_out: Curve | None = None) -> dict[str, Curve]:
    return {
        "in": ease_in,
        "out": ease_out,
        "in_out": in_out or halves_of(ease_in, ease_out),
        "out_in": halves_of(ease_out, ease_in),
    }


def power(n: int) -> dict[str, Curve]:
    return family(lambda t: t**n, lambda t: (t - 1) ** n * (-1) ** (n + 1) + 1)


GODOT: dict[str, dict[str, Curve]] = {
    "linear": family(lambda t: t, lambda t: t),
    "sine": family(
        lambda t: -math.cos(t * math.pi / 2) + 1,
        lambda t: math.sin(t * math.pi / 2),
        lambda t: -(math.cos(math.pi * t) - 1) / 2,
    ),
    "quint": power(5),
    "quart": power(4),
    "quad": power(2),
    "cubic": power(3),
    "expo": family(
        lambda t: 0.0 if t == 0 else 2 ** (10 * (t - 1)) - 0.001,
        lambda t: 1.0 if t == 1 else 1.001 * (1 - 2 ** (-10 * t)),
        lambda t: (
            0.0
            if t == 0
            else 1.0
            if t == 1
            else (2 ** (10 * (2 * t - 1)) / 2 - 0.0005)
            if t < 0.5
            else (1.0005 * (2 - 2 ** (-10 * (2 * t - 1))) / 2)
        ),
    ),
    "elastic": family(
        elastic_in,
        elastic_out,
        lambda t: (
            elastic_in(2 * t, F32_P * 1.5) / 2
            if t < 0.5
            else 0.5 + elastic_out(2 * t - 1, F32_P * 1.5) / 2
        ),
    ),
    "circ": family(lambda t: 1 - math.sqrt(1 - t * t), lambda t: math.sqrt(1 - (t - 1) ** 2)),
    "bounce": family(lambda t: 1 - bounce_out(1 - t), bounce_out),
    "back": family(
        back_in,
        back_out,
        halves_of(lambda t: back_in(t, F32_S * 1.525), lambda t: back_out(t, F32_S * 1.525)),
    ),
    "spring": family(lambda t: 1 - spring_out(1 - t), spring_out),
}
GRID = [k / 50 for k in range(1, 50)] + [1e-6, 0.5 - 1e-9, 0.5 + 1e-9, 1 - 1e-6]
PAIRS = [(t, e) for t in TRANSITIONS for e in EASES]


@pytest.mark.parametrize(("trans", "ease"), PAIRS)
def test_every_pair_matches_godots_equations(trans: str, ease: str) -> None:
    """Each TRANS_*/EASE_* pair is Godot's curve: to 1e-6 (Godot's float constants
    1.70158f and 0.3f), expo within Godot's 0.1 % shift (1.1e-3)."""
    ours, theirs = godot(trans, ease), GODOT[trans][ease]
    tolerance = 1.1e-3 if trans == "expo" else 1e-6
    assert [ours(t) for t in GRID] == pytest.approx([theirs(t) for t in GRID], abs=tolerance)
    assert ours(0.0) == 0.0 and ours(1.0) == 1.0
    np.testing.assert_allclose(ours(np.array(GRID)), [ours(t) for t in GRID], atol=1e-12)


def test_out_in_of_back_and_elastic_keep_godots_unstretched_halves() -> None:
    """Godot's EASE_OUT_IN uses s = 1.70158 and p = 0.3, unlike Penner's out_in."""
    assert godot("back", "out_in")(0.25) == pytest.approx(easing.out_back(0.5) / 2, abs=1e-15)
    assert godot("back", "out_in")(0.25) != pytest.approx(easing.out_in_back(0.25), abs=1e-3)
    assert godot("elastic", "out_in")(0.8) == pytest.approx(
        0.5 + easing.in_elastic(0.6) / 2, abs=1e-15
    )


def test_names_integers_and_the_default_ease_are_godots() -> None:
    """Enum names (with or without prefixes, any ASCII case), enum values, EASE_IN_OUT default."""
    assert godot("TRANS_BACK", "EASE_OUT") is godot(10, 1) is godot("back", "out")
    assert godot("Tween.TRANS_QUAD", "Tween.EASE_IN") is easing.in_quad
    assert godot("trans_sine", "ease_in_out") is godot("SINE") is easing.in_out_sine
    assert godot(np.int64(9), 3) is easing.out_in_bounce
    assert get(("back", "out")) is get("back_out") is easing.out_back
    assert get(("spring", "in_out")) is get("spring_in_out")
    assert get("quad_out_in") is easing.out_in_quad and get("linear") is easing.linear
    assert len(godot_names()) == 45 and all(get(n) is not None for n in godot_names())


def test_spring_values_at_given_times() -> None:
    """TRANS_SPRING out at t: Godot's closed form; it overshoots then settles on 1."""
    for t in (0.1, 0.25, 0.5, 0.9):
        assert godot("spring", "out")(t) == pytest.approx(spring_out(t), abs=1e-15)
    assert godot("spring", "out")(0.5) > 1.0


@pytest.mark.parametrize(
    ("args", "error", "message"),
    [
        (("bak", "out"), ValueError, r"trans must be one of TRANS_LINEAR.*got 'bak'; closest: "),
        (("back", "outin"), ValueError, r"ease must be one of .*got 'outin'; closest: EASE_OUT"),
        ((12, 0), ValueError, r"trans must be a Godot TRANS_\* value 0..11, got 12"),
        (("back", -1), ValueError, r"ease must be a Godot EASE_\* value 0..3, got -1"),
        ((True, 0), TypeError, r"trans must be a Godot TRANS_\* name or integer, got True"),
        (("back", 1.0), TypeError, r"ease must be a Godot EASE_\* name or integer, got 1.0"),
        (("BAC\u212a", "out"), ValueError, r"trans must be one of"),
    ],
)
def test_bad_pairs_are_refused_with_the_closest_names(
    args: tuple[object, object], error: type, message: str
) -> None:
    """An unknown or out-of-range member is named, with Godot's closest spellings."""
    with pytest.raises(error, match=message):
        godot(*args)  # type: ignore[arg-type]


def test_a_tuple_spec_must_be_a_pair() -> None:
    """get() reads a tuple only as a (trans, ease) pair."""
    with pytest.raises(ValueError, match=r"a tuple spec must be a Godot \(trans, ease\) pair"):
        get(("back",))
