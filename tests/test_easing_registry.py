"""tweenlib.easing.registry: get() across ecosystems, CSS case, whitespace and number syntax."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import numpy_calls
from tweenlib import easing
from tweenlib.easing import get
from tweenlib.easing.dotween import dotween_names
from tweenlib.easing.godot import godot_names
from tweenlib.easing.gsap import gsap_names


@pytest.mark.parametrize(
    ("spec", "name"),
    [
        # GSAP
        ("power2.out", "out_cubic"),
        ("power1.inOut", "in_out_quad"),
        ("power0", "linear"),
        ("none", "linear"),
        ("expo.in", None),
        ("sine.inOut", "in_out_sine"),
        ("circ", "out_circ"),
        ("bounce", "out_bounce"),
        ("Back.easeIn", "in_back"),
        # DOTween
        ("OutBack", "out_back"),
        ("InOutQuad", "in_out_quad"),
        ("Linear", "linear"),
        ("InBounce", "in_bounce"),
        # Godot
        ("back_out", "out_back"),
        ("quint_out_in", "out_in_quint"),
        ("circ-in-out", "in_out_circ"),
        # Penner, tweenlib, CSS
        ("easeOutQuart", "out_quart"),
        ("out_in_expo", "out_in_expo"),
        ("EASE-IN-OUT", "ease_in_out"),
        ("Ease", "ease"),
        ("LINEAR", "linear"),
        ("\t ease-out\n", "ease_out"),
    ],
)
def test_every_ecosystems_names_resolve(spec: str, name: str | None) -> None:
    """Each spelling gives the easing it means there (the built-in where they agree)."""
    found = get(spec)
    if name is not None:
        assert found is getattr(easing, name)
    else:
        assert found is easing.gsap(spec)


def test_css_functions_and_keywords_are_ascii_case_insensitive() -> None:
    """Function names, step positions and keywords fold A–Z only."""
    assert get("CUBIC-BEZIER(0.42, 0, 0.58, 1)") == easing.ease_in_out
    assert get("Steps(4, JUMP-START)") == easing.steps(4, "jump-start")
    assert get("STEP-END") == easing.steps(1, "jump-end")
    assert get("Linear(0, 0.25 75%, 1)") == get("linear(0, 0.25 75%, 1)")


@pytest.mark.parametrize(
    "spec",
    [
        "EASE-\u0130N",  # LATIN CAPITAL LETTER I WITH DOT ABOVE
        "bac\u212a",  # KELVIN SIGN: str.lower() makes it "back"
        "bac\u212a_out",
        "\uff45\uff41\uff53\uff45",  # fullwidth "ease"
        "\u00a0ease",  # NO-BREAK SPACE is not CSS whitespace
        "ease\u3000",
        "ease-in-out\u200b",
    ],
)
def test_non_ascii_lookalikes_are_not_names(spec: str) -> None:
    """Only ASCII letters fold and only CSS whitespace is stripped."""
    assert "bac\u212a".lower() == "back"  # what a Unicode lower() would have accepted
    with pytest.raises(ValueError, match=r"unknown easing"):
        get(spec)


@pytest.mark.parametrize(
    ("spec", "expected"),
    [
        ("cubic-bezier(1e-1, 0, 1E-1, 1)", (0.1, 0.0, 0.1, 1.0)),
        ("cubic-bezier(+.5, -0, .25, +1e0)", (0.5, 0.0, 0.25, 1.0)),
        ("cubic-bezier(0.1,0.2,0.3,0.4)", (0.1, 0.2, 0.3, 0.4)),
        ("cubic-bezier( 0.1 ,\t0.2 ,\n0.3 , 0.4 )", (0.1, 0.2, 0.3, 0.4)),
    ],
)
def test_css_numbers_are_read_as_css_reads_them(spec: str, expected: tuple[float, ...]) -> None:
    """Exponents, a leading + or ., signed zero and CSS whitespace are all CSS numbers."""
    found = get(spec)
    assert isinstance(found, easing.CubicBezier) and found.points == expected


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("cubic-bezier(1_0, 0, 1, 1)", r"x1 must be a CSS number .*got '1_0'"),
        ("cubic-bezier(0, \u0661, 1, 1)", r"y1 must be a CSS number .*got '\u0661'"),
        ("cubic-bezier(0, 0, 1, inf)", r"y2 must be a CSS number .*got 'inf'"),
        ("cubic-bezier(0, nan, 1, 1)", r"y1 must be a CSS number .*got 'nan'"),
        ("cubic-bezier(1., 0, 1, 1)", r"x1 must be a CSS number .*got '1.'"),
        ("cubic-bezier(0, 0, 1, 1e999)", r"y2 must be finite, got '1e999'"),
        ("cubic-bezier(0, 0x1, 1, 1)", r"y1 must be a CSS number .*got '0x1'"),
        ("cubic-bezier(0, 0, 1,\u00a01)", r"y2 must be a CSS number .*got '\\xa01'"),
        ("steps(1e1)", r"n must be a CSS integer, got '1e1'"),
        ("steps(4.0)", r"n must be a CSS integer, got '4.0'"),
        ("steps(\u0664)", r"n must be a CSS integer, got '\u0664'"),
        ("steps(4, \u00a0end)", r"position must be one of .*got '\\xa0end'"),
        ("steps(-1)", r"n must be >= 1 for position 'jump-end', got -1"),
        ("steps (4)", r"unknown easing 'steps \(4\)'; closest: steps\(\.\.\.\)"),
        ("back.out (1.7)", r"unknown GSAP ease 'back.out \(1.7\)'; closest: back.out\(1.7\)"),
    ],
)
def test_what_css_does_not_call_a_number_is_refused(spec: str, message: str) -> None:
    """No underscores, non-ASCII digits, inf/nan, trailing dots or hex; integers for steps."""
    with pytest.raises(ValueError, match=message):
        get(spec)


def test_steps_accepts_a_signed_integer() -> None:
    """+4 is a CSS integer."""
    assert get("steps(+4, end)") == easing.steps(4)


@pytest.mark.parametrize(
    ("spec", "first"),
    [
        ("power2.inout", "power2.inOut"),
        ("elastik.out", "elastic.out"),
        ("OutBak", "OutBack"),
        ("InOutQaud", "InOutQuad"),
        ("bak_out", "back_out"),
        ("quad_inout", "quad_in_out"),
        ("easeOutBounse", "easeOutBounce"),
        ("in_out_cubik", "in_out_cubic"),
        ("ease-inn-out", "ease-in-out"),
    ],
)
def test_suggestions_prefer_the_unknown_names_own_style(spec: str, first: str) -> None:
    """A GSAP-looking typo gets GSAP names first, a DOTween one DOTween names, and so on."""
    with pytest.raises(
        ValueError, match=rf"unknown (GSAP ease|easing) '{spec}'; closest: "
    ) as info:
        get(spec)
    closest = str(info.value).split("closest: ")[1].split(" (")[0].split(", ")
    assert closest[0] == first


def test_one_string_has_one_meaning() -> None:
    """steps(5) is CSS's in get(); GSAP's steps(5) is CSS steps(6, jump-none)."""
    assert get("steps(5)") == easing.steps(5, "jump-end")
    assert easing.gsap("steps(5)") == easing.steps(6, "jump-none")
    t = np.linspace(0.0, 1.0, 7)
    assert easing.gsap("steps(5)")(t).tolist() == pytest.approx([0, 0.2, 0.4, 0.6, 0.8, 1, 1])


def test_non_strings_are_refused_naming_the_forms() -> None:
    """An int is neither a name, a pair nor a callable."""
    with pytest.raises(TypeError, match=r"spec must be an easing name, .*Godot \(trans, ease\)"):
        get(3)


def test_the_scalar_path_of_every_ecosystems_easing_makes_no_numpy_call() -> None:
    """GSAP, DOTween, Godot and linear() easings evaluate a float in pure Python."""
    made = [get(n) for n in (*gsap_names(), *dotween_names(), *godot_names())]
    made += [get("back.inOut(1.2)"), get("elastic.in(2, 0.4)"), easing.dotween("OutBack", 2.5)]
    made += [get("linear(0, 0.5 25% 75%, 1)"), easing.linear_from(easing.out_cubic, 0.01)]

    def evaluate() -> None:
        for f in made:
            for t in (0.1, 0.5, 0.9):
                assert type(f(t)) is float

    assert numpy_calls(evaluate) == []
