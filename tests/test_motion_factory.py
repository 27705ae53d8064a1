"""make_motion and the Motion protocol: one stepping interface for the tween engine."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib.motion import (
    METHODS,
    Approach,
    Inertial,
    Motion,
    MoveToward,
    SmoothDamp,
    Spring,
    approach,
    make_motion,
)

PARAMS: dict[str, dict[str, Any]] = {
    "approach": {"half_life": 0.2},
    "move_toward": {"max_delta_per_second": 3.0},
    "smooth_damp": {"smooth_time": 0.3, "max_speed": 50.0},
    "spring": {"stiffness": 90.0, "damping": 12.0, "mass": 1.0},
}


@pytest.mark.parametrize("method", METHODS)
def test_every_method_follows_the_protocol(method: str) -> None:
    """Each stepper is a Motion: step, value, velocity, arrived; it converges to the target."""
    m = make_motion(method, (0.0, 0.0), **PARAMS[method])
    assert isinstance(m, Motion)
    assert m.value == (0.0, 0.0) and m.velocity == (0.0, 0.0)
    for _ in range(600):
        out = m.step(1 / 60, (3.0, 4.0))
    assert out == m.value and m.arrived(1e-3)
    assert m.value == pytest.approx((3.0, 4.0), abs=1e-3)


def test_methods_build_the_documented_classes() -> None:
    """The factory maps names to the classes and passes the parameters through."""
    assert type(make_motion("approach", 0.0, half_life=1.0)) is Approach
    assert type(make_motion("move_toward", 0.0, max_delta_per_second=1.0)) is MoveToward
    sd = make_motion("smooth_damp", 0.0, smooth_time=0.3)
    assert type(sd) is SmoothDamp and sd.step(1.0, 10.0) == SmoothDamp(0.0, 0.3).update(1.0, 10.0)
    sp = make_motion("spring", 0.0, stiffness=90.0, damping=12.0)
    assert type(sp) is Spring and sp.step(0.5, 1.0) == Spring(0.0, 1.0, 90.0, 12.0).update(0.5)
    crit = make_motion("spring", 0.0, half_life=0.25)
    assert crit.step(0.25, 10.0) == pytest.approx(5.0, abs=1e-12)
    ap = make_motion("approach", 2.0, half_life=0.5)
    assert ap.step(0.3, 7.0) == approach(2.0, 7.0, 0.3, 0.5)


@pytest.mark.parametrize(
    ("method", "params", "match"),
    [
        ("smoth_damp", {}, r"unknown method 'smoth_damp'; did you mean 'smooth_damp'\?"),
        ("teleport", {}, r"unknown method 'teleport'; choose from \['approach'"),
        ("approach", {"halflife": 1.0}, r"unknown parameter 'halflife'.*'half_life'\?"),
        ("spring", {"stifness": 1.0}, r"unknown parameter 'stifness'.*'stiffness'\?"),
        ("smooth_damp", {}, r"method 'smooth_damp' needs parameter\(s\) \['smooth_time'\]"),
        ("spring", {"stiffness": 1.0}, r"method 'spring' needs parameter\(s\) \['damping'\]"),
        ("spring", {"half_life": 1.0, "mass": 2.0}, r"half_life or stiffness/damping/mass"),
        ("approach", {"half_life": -1.0}, r"half_life must be > 0, got -1.0"),
        ("smooth_damp", {"smooth_time": math.nan}, r"smooth_time must be finite, got nan"),
        ("spring", {"stiffness": 1.0, "damping": -1.0}, r"damping must be >= 0, got -1.0"),
    ],
)
def test_bad_methods_and_parameters_are_named(
    method: str, params: dict[str, Any], match: str
) -> None:
    """Unknown or missing names raise ValueError with the closest valid names."""
    with pytest.raises(ValueError, match=match):
        make_motion(method, 0.0, **params)


def test_method_must_be_a_string() -> None:
    """A non-string method is a TypeError naming method."""
    with pytest.raises(TypeError, match=r"method must be a string"):
        make_motion(3, 0.0, half_life=1.0)  # type: ignore[arg-type]


@pytest.mark.parametrize("method", METHODS)
def test_bad_dt_is_refused_by_every_method(method: str) -> None:
    """dt negative, NaN or infinite raises naming dt; the motion is unchanged."""
    m = make_motion(method, 1.0, **PARAMS[method])
    m.step(0.1, 2.0)
    state = (m.value, m.velocity)
    for dt, match in ((-0.1, "dt must be >= 0"), (math.nan, "dt must be finite")):
        with pytest.raises(ValueError, match=match):
            m.step(dt, 2.0)
    with pytest.raises(ValueError, match="dt must be finite, got inf"):
        m.step(math.inf, 2.0)
    assert (m.value, m.velocity) == state


@pytest.mark.parametrize("method", METHODS)
@given(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3), st.floats(0.001, 0.5))
def test_dt_zero_changes_nothing(method: str, x0: float, g: float, first: float) -> None:
    """step(0, target) returns the value bit for bit, for every method (scalar and batch)."""
    m = make_motion(method, x0, **PARAMS[method])
    m.step(first, g)
    before = m.value
    assert m.step(0.0, g) == before and m.value == before
    rows = make_motion(method, np.array([[x0], [g]]), **PARAMS[method])
    rows.step(first, np.array([[g], [x0]]))
    kept = rows.value
    np.testing.assert_array_equal(rows.step(0.0, np.array([[g], [x0]])), kept)


@pytest.mark.parametrize("method", METHODS)
def test_a_huge_dt_lands_on_the_target(method: str) -> None:
    """dt = 1e300 (a stall, a resumed game) gives the target, finite velocity, no NaN."""
    m = make_motion(method, -1e6, **PARAMS[method])
    m.step(1 / 60, 1e6)
    out = m.step(1e300, 5.0)
    assert out == pytest.approx(5.0, abs=1e-9) and math.isfinite(m.velocity)


@pytest.mark.parametrize("method", METHODS)
def test_every_method_has_one_update_signature(method: str) -> None:
    """update(dt, target) is step(dt, target); update(dt) then goes on toward that target."""
    a = make_motion(method, (0.0, 0.0), **PARAMS[method])
    b = make_motion(method, (0.0, 0.0), **PARAMS[method])
    assert a.update(0.1, (3.0, 4.0)) == b.step(0.1, (3.0, 4.0))
    assert a.update(0.2) == b.step(0.2, (3.0, 4.0))
    assert (a.value, a.velocity) == (b.value, b.velocity)


@pytest.mark.parametrize("method", METHODS)
def test_every_method_snaps(method: str) -> None:
    """snap(value) puts the value there and keeps the target; nothing moves it at dt = 0."""
    m = make_motion(method, 0.0, **PARAMS[method])
    m.step(0.3, 5.0)
    m.snap(-2.0)
    assert m.value == -2.0 and m.step(0.0, 5.0) == -2.0
    if method in ("smooth_damp", "spring", "move_toward"):  # velocity is state: zeroed
        assert m.velocity == 0.0


def test_spring_half_life_takes_a_velocity() -> None:
    """method="spring" with half_life= builds Spring.critical, velocity= included."""
    m = make_motion("spring", 1.0, half_life=0.25, velocity=3.0)
    ref = Spring.critical(1.0, 1.0, half_life=0.25, velocity=3.0)
    assert (m.step(0.2, 1.0), m.velocity) == (ref.update(0.2), ref.velocity)


@pytest.mark.parametrize(
    ("method", "params", "match"),
    [
        ("spring", {}, r"needs parameter\(s\) \['stiffness', 'damping'\], got \[\]; method "
         r"'spring' takes stiffness=, damping= \[mass=, velocity=\], or half_life= \[velocity="
         r"\] \(critically damped, as Spring.critical\); the other methods: approach\("
         r"half_life= \[space=, hue=\]\), move_toward\(max_delta_per_second=\), smooth_damp\("
         r"smooth_time= \[max_speed=, velocity=\]\)"),
        ("spring", {"half_life": 0.2, "stiffness": 9.0}, r"not both; got half_life=0.2 and "
         r"\['stiffness'\]; method 'spring' takes stiffness=, damping= .* or half_life="),
        ("smooth_damp", {"half_life": 0.2}, r"unknown parameter 'half_life' for method "
         r"'smooth_damp' \(a parameter of 'approach' and 'spring'\); method 'smooth_damp' "
         r"takes smooth_time= \[max_speed=, velocity=\]; the other methods: approach"),
        ("move_toward", {"speed": 2.0}, r"unknown parameter 'speed' for method 'move_toward'; "
         r"method 'move_toward' takes max_delta_per_second=; the other methods: approach\("),
        ("teleport", {}, r"choose from \[.*\]: approach\(half_life= \[space=, hue=\]\), "
         r"move_toward\(max_delta_per_second=\), smooth_damp\(.*\), spring\(stiffness="),
    ],
)  # fmt: skip
def test_parameter_errors_say_what_each_method_takes(
    method: str, params: dict[str, Any], match: str
) -> None:
    """A missing, clashing or unknown parameter lists the parameters of every method."""
    with pytest.raises(ValueError, match=match):
        make_motion(method, 0.0, **params)


def test_the_inertial_ones_are_the_second_order_motions() -> None:
    """SmoothDamp and Spring hold a velocity (settable, kick); Approach and MoveToward do not."""
    inertial = {m for m in METHODS if isinstance(make_motion(m, 0.0, **PARAMS[m]), Inertial)}
    assert inertial == {"smooth_damp", "spring"}
