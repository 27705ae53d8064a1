"""tweenlib.easing.gsap: GSAP's names, defaults and formulas against GSAP's own code."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib import easing
from tweenlib.easing import get, gsap
from tweenlib.easing.gsap import gsap_names

Curve = Callable[[float], float]

# --- GSAP 3.15.0 gsap-core.js, transcribed (the oracle) ----------------------------------
# _insertEase(names, easeIn, easeOut = p => 1 - easeIn(1 - p),
#             easeInOut = p => p < .5 ? easeIn(p * 2) / 2 : 1 - easeIn((1 - p) * 2) / 2)
# _easeInOutFromOut = easeOut => p => p < .5 ? (1 - easeOut(1 - p * 2)) / 2
#                                              : .5 + easeOut((p - .5) * 2) / 2


def from_in(ease_in: Curve) -> dict[str, Curve]:
    return {
        "in": ease_in,
        "out": lambda p: 1 - ease_in(1 - p),
        "inOut": lambda p: ease_in(p * 2) / 2 if p < 0.5 else 1 - ease_in((1 - p) * 2) / 2,
    }


def from_out(ease_out: Curve) -> dict[str, Curve]:
    return {
        "in": lambda p: 1 - ease_out(1 - p),
        "out": ease_out,
        "inOut": lambda p: (
            (1 - ease_out(1 - p * 2)) / 2 if p < 0.5 else 0.5 + ease_out((p - 0.5) * 2) / 2
        ),
    }


def gsap_power(power: int) -> dict[str, Curve]:
    return {
        "in": lambda p: p**power,
        "out": lambda p: 1 - (1 - p) ** power,
        "inOut": lambda p: (p * 2) ** power / 2 if p < 0.5 else 1 - ((1 - p) * 2) ** power / 2,
    }


def gsap_back(kind: str, overshoot: float = 1.70158) -> Curve:
    def ease_out(p: float) -> float:
        if not p:
            return 0.0
        p -= 1
        return p * p * ((overshoot + 1) * p + overshoot) + 1

    return from_out(ease_out)[kind]


def gsap_elastic(kind: str, amplitude: float = 1.0, period: float | None = None) -> Curve:
    p1 = amplitude if amplitude >= 1 else 1
    p2 = (period or (0.3 if kind != "inOut" else 0.45)) / (amplitude if amplitude < 1 else 1)
    p3 = p2 / (2 * math.pi) * (math.asin(1 / p1) or 0)
    w = 2 * math.pi / p2

    def ease_out(p: float) -> float:
        return 1.0 if p == 1 else p1 * 2 ** (-10 * p) * math.sin((p - p3) * w) + 1

    return from_out(ease_out)[kind]


def gsap_bounce_out(p: float) -> float:
    n, c = 7.5625, 2.75
    if p < 1 / c:
        return n * p * p
    if p < 2 / c:
        return n * (p - 1.5 / c) ** 2 + 0.75
    if p < 2.5 / c:
        p -= 2.25 / c
        return n * p * p + 0.9375
    return n * (p - 2.625 / c) ** 2 + 0.984375


def gsap_steps(steps: int) -> Curve:
    p1, p2, top = 1 / steps, steps + 1, 1 - 1e-8
    return lambda p: int(p2 * min(max(p, 0.0), top)) * p1


REFERENCE: dict[str, dict[str, Curve]] = {
    "none": from_in(lambda p: p),
    "linear": from_in(lambda p: p),
    **{f"power{i}": gsap_power(i + 1) for i in range(5)},
    "quad": gsap_power(2),
    "cubic": gsap_power(3),
    "quart": gsap_power(4),
    "quint": gsap_power(5),
    "strong": gsap_power(5),
    "sine": from_in(lambda p: 1.0 if p == 1 else -math.cos(p * math.pi / 2) + 1),
    "circ": from_in(lambda p: -(math.sqrt(1 - p * p) - 1)),
    "expo": from_in(lambda p: 2 ** (10 * (p - 1)) * p + p**6 * (1 - p)),
    "bounce": {
        "in": lambda p: 1 - gsap_bounce_out(1 - p),
        "out": gsap_bounce_out,
        "inOut": from_in(lambda p: 1 - gsap_bounce_out(1 - p))["inOut"],
    },
    "back": {kind: gsap_back(kind) for kind in ("in", "out", "inOut")},
    "elastic": {kind: gsap_elastic(kind) for kind in ("in", "out", "inOut")},
}
GRID = [k / 64 for k in range(65)] + [1e-9, 0.3, 0.5 - 1e-12, 0.5 + 1e-12, 0.77, 1 - 1e-9]
CASES = [(f, d) for f in REFERENCE for d in ("in", "out", "inOut")]


@pytest.mark.parametrize(("family", "direction"), CASES)
def test_every_family_and_direction_matches_gsaps_code(family: str, direction: str) -> None:
    """family.direction equals GSAP's formula at many t, on the float and array paths."""
    ours, theirs = gsap(f"{family}.{direction}"), REFERENCE[family][direction]
    expected = [theirs(t) for t in GRID]
    assert [ours(t) for t in GRID] == pytest.approx(expected, abs=1e-12)
    np.testing.assert_allclose(ours(np.array(GRID)), expected, rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    ("spec", "reference"),
    [
        ("back.out(1.7)", gsap_back("out", 1.7)),
        ("back.in(2.5)", gsap_back("in", 2.5)),
        ("back.inOut(1.7)", gsap_back("inOut", 1.7)),
        ("back(3)", gsap_back("out", 3.0)),
        ("back.inOut(0)", gsap_back("inOut", 0.0)),
        ("elastic.out(1, 0.3)", gsap_elastic("out", 1.0, 0.3)),
        ("elastic.inOut(1, 0.3)", gsap_elastic("inOut", 1.0, 0.3)),
        ("elastic.out(2, 0.5)", gsap_elastic("out", 2.0, 0.5)),
        ("elastic.in(2, 0.5)", gsap_elastic("in", 2.0, 0.5)),
        ("elastic.inOut(1.5)", gsap_elastic("inOut", 1.5)),
        ("elastic.out(0.5, 0.3)", gsap_elastic("out", 0.5, 0.3)),
        ("elastic(1.2, 0.4)", gsap_elastic("out", 1.2, 0.4)),
        ("elastic.in(0.8)", gsap_elastic("in", 0.8)),
    ],
)
def test_configured_eases_follow_gsaps_parameter_semantics(spec: str, reference: Curve) -> None:
    """back(overshoot) and elastic(amplitude, period) mean what GSAP's config() means."""
    ours = get(spec)
    assert [ours(t) for t in GRID] == pytest.approx([reference(t) for t in GRID], abs=1e-12)
    assert ours(0.0) == 0.0 and ours(1.0) == 1.0


def test_values_at_given_times_match_the_closed_forms() -> None:
    """A few hand-computed values: back.out(1.7), power2, elastic, steps, back.inOut."""
    assert get("back.out(1.7)")(0.5) == pytest.approx(1 + 0.25 * (2.7 * -0.5 + 1.7), abs=1e-15)
    assert get("power2.out")(0.5) == 0.875 and get("power2.in")(0.5) == 0.125
    wave = math.sin((0.5 - 0.3 / 4) * 2 * math.pi / 0.3)  # σ = p/4 for a = 1
    assert get("elastic.out(1, 0.3)")(0.5) == pytest.approx(1 + 2**-5 * wave, abs=1e-15)
    # back.inOut keeps s: in(0.5)/2 = 0.25 * (2.7 * 0.5 - 1.7) / 2
    assert get("back.inOut(1.7)")(0.25) == pytest.approx(-0.04375, abs=1e-15)
    assert easing.in_out_back(0.25) != pytest.approx(-0.04375 * 1.70158 / 1.7, abs=1e-3)
    assert gsap("steps(5)")(0.5) == 0.6 and gsap("steps(5)")(5 / 6) == 1.0
    assert get("steps(5)")(0.5) == 0.4  # the same string in get() is CSS's steps(5)


def test_default_direction_is_out_and_builtins_are_returned_where_they_agree() -> None:
    """A bare family is .out; GSAP eases equal to a built-in are that built-in."""
    assert get("power2") is get("power2.out") is get("Power2.easeOut") is easing.out_cubic
    assert get("bounce") is easing.out_bounce and get("circ") is easing.out_circ
    assert get("sine.inOut") is easing.in_out_sine and get("expo.in") is gsap("expo.in")
    assert get("none") is get("power0") is get("Linear.easeNone") is easing.linear
    assert get("strong.in") is easing.in_quint and get("power4.inOut") is easing.in_out_quint
    assert get("back.out") is get("back.out(1.70158)") is easing.out_back
    assert get("elastic.in") is easing.in_elastic
    assert gsap("back.inOut") is not easing.in_out_back  # GSAP keeps s on the halves


def test_elastic_in_is_the_reflection_not_penners_in_for_amplitudes_above_one() -> None:
    """GSAP derives elastic.in from out, which differs from Penner's in when a > 1."""
    ours, penner = gsap("elastic.in(2, 0.3)"), easing.elastic(2.0, 0.3).in_
    assert ours(0.75) == pytest.approx(1 - easing.elastic(2.0, 0.3).out(0.25), abs=1e-15)
    assert abs(ours(0.75) - penner(0.75)) > 0.1


def test_amplitude_below_one_stretches_the_period_as_gsap_does() -> None:
    """elastic.out(0.5, 0.3) is amplitude 1 with period 0.6."""
    assert [gsap("elastic.out(0.5, 0.3)")(t) for t in GRID] == pytest.approx(
        [easing.elastic(1.0, 0.6).out(t) for t in GRID], abs=1e-15
    )


def test_expo_is_gsaps_blend_and_differs_from_penners() -> None:
    """GSAP 3.15's expo lands exactly; Penner's in_expo differs by up to about 0.0078."""
    t = np.linspace(0.0, 1.0, 20001)
    gap = np.abs(gsap("expo.in")(t) - easing.in_expo(t)).max()
    assert 0.0077 < gap < 0.0079


@pytest.mark.parametrize("name", gsap_names())
def test_every_name_has_exact_ends_and_agreeing_paths(name: str) -> None:
    """Every GSAP spelling: f(0) = 0, f(1) = 1 (½ at ½ for inOut), scalar = array."""
    f = get(name)
    assert f(0.0) == 0.0 and f(1.0) == 1.0
    if "inOut" in name or "InOut" in name:
        assert f(0.5) == 0.5
    grid = np.linspace(0.0, 1.0, 33)
    np.testing.assert_allclose(f(grid), [f(float(t)) for t in grid], rtol=0, atol=1e-12)


@given(st.floats(1e-6, 1.0))
def test_out_is_in_reflected_for_every_family(t: float) -> None:
    """GSAP's rule out(t) = 1 − in(1 − t) holds for every family (t from 1e-6: below, 1 − t
    rounds too coarsely for circ's infinite slope at 0)."""
    for family in REFERENCE:
        ours_in, ours_out = gsap(f"{family}.in"), gsap(f"{family}.out")
        assert ours_out(t) == pytest.approx(1.0 - ours_in(1.0 - t), abs=1e-12)


@pytest.mark.parametrize(
    ("spec", "error", "message"),
    [
        ("power2.inout", ValueError, r"unknown GSAP ease 'power2.inout'; closest: power2.inOut"),
        ("back.out(1, 2)", ValueError, r"back takes one parameter \(overshoot\), got 2"),
        ("elastic.out(1, 2, 3)", ValueError, r"elastic takes two parameters"),
        ("power2.out(3)", ValueError, r"GSAP's power2 takes no parameters"),
        ("expo.out(3)", ValueError, r"GSAP's expo takes no parameters"),
        ("elastic.out(0)", ValueError, r"amplitude must be > 0, got 0.0"),
        ("elastic.out(1, -1)", ValueError, r"period must be > 0, got -1.0"),
        ("back.out(-1)", ValueError, r"overshoot must be >= 0, got -1.0"),
        ("back.out(1_0)", ValueError, r"parameter 1 must be a CSS number.*got '1_0'"),
        ("back.out(inf)", ValueError, r"parameter 1 must be a CSS number.*got 'inf'"),
        ("Power2", ValueError, r"unknown GSAP ease 'Power2'"),
        ("Power2.out", ValueError, r"unknown GSAP ease 'Power2.out'"),
        ("steps(0)", ValueError, r"n must be >= 1 for GSAP's steps, got 0"),
        ("steps(2, true)", ValueError, r"GSAP's steps takes one integer"),
        ("steps(2.5)", ValueError, r"n must be a CSS integer, got '2.5'"),
        ("power 2.out", ValueError, r"unknown GSAP ease"),
    ],
)
def test_bad_gsap_names_and_parameters_are_refused(spec: str, error: type, message: str) -> None:
    """Each mistake is named, with the closest GSAP spellings for an unknown one."""
    with pytest.raises(error, match=message):
        gsap(spec)


def test_gsap_refuses_a_non_string() -> None:
    """gsap() names its argument when given something that is not a string."""
    with pytest.raises(TypeError, match=r"name must be a GSAP ease name string, got 3"):
        gsap(3)  # type: ignore[arg-type]
