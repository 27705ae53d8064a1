"""tweenlib.easing.fit: linear_from fits curves and springs within the error it promises."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from tweenlib import easing
from tweenlib.easing import PiecewiseLinear, get, linear_from
from tweenlib.motion import Spring

DENSE = np.linspace(0.0, 1.0, 20001)


@pytest.mark.parametrize(
    ("name", "max_error"),
    [(n, e) for n in ("out_cubic", "in_out_sine", "out_back", "ease") for e in (1e-2, 1e-3, 1e-4)]
    + [("out_elastic", 1e-2), ("out_elastic", 1e-3)],
)
def test_a_curve_is_fitted_within_max_error_everywhere(name: str, max_error: float) -> None:
    """On a grid 40x finer than the fit's, |f − L| stays within max_error."""
    f = getattr(easing, name)
    fitted = linear_from(f, max_error=max_error)
    assert np.abs(fitted(DENSE) - f(DENSE)).max() <= max_error
    assert fitted(0.0) == f(0.0) and fitted(1.0) == f(1.0)


def test_fewer_points_for_a_looser_error_and_two_for_a_line() -> None:
    """The simplification keeps only what the error needs."""
    counts = [len(linear_from(easing.in_out_cubic, max_error=e).points) for e in (0.1, 0.01, 1e-3)]
    assert counts == sorted(counts) and counts[0] < counts[-1]
    assert linear_from(easing.linear).points == ((0.0, 0.0), (1.0, 1.0))
    assert linear_from(lambda t: 2 * t - t * t, max_error=0.05).points[0] == (0.0, 0.0)


def spring_at(k: float, c: float, tau: Any) -> Any:
    """The spring's exact value at each time, one fresh update per time (an oracle)."""
    return np.array([Spring(0.0, 1.0, k, c).update(float(x)) if x > 0 else 0.0 for x in tau])


@pytest.mark.parametrize(("k", "c"), [(170.0, 10.0), (100.0, 20.0), (300.0, 60.0), (40.0, 3.0)])
def test_a_spring_is_fitted_over_its_settling_time(k: float, c: float) -> None:
    """Under-, critically and over-damped springs: within max_error of the exact motion,
    ending at exactly 1 where the spring is at rest within max_error / 4."""
    spring = Spring(0.0, 1.0, stiffness=k, damping=c)
    fitted = linear_from(spring, max_error=1e-3)
    span = fitted.duration
    assert span is not None and span > 0.0
    t = np.linspace(0.0, 1.0, 4001)
    assert np.abs(fitted(t) - spring_at(k, c, t * span)).max() <= 1e-3
    assert fitted(1.0) == 1.0
    late, early = Spring(0.0, 1.0, k, c), Spring(0.0, 1.0, k, c)
    for _ in range(round(span * 240)):
        late.update(1 / 240)
    for _ in range(round(span * 240) - 1):
        early.update(1 / 240)
    assert late.at_rest(0.25e-3) and not early.at_rest(0.25e-3)


def test_the_spring_passed_in_is_not_stepped_and_its_state_is_the_start() -> None:
    """The fit runs on a copy, from the spring's current value, velocity and target."""
    spring = Spring(2.0, 6.0, stiffness=120.0, damping=8.0, velocity=-10.0)
    fitted = linear_from(spring, max_error=1e-3, duration=1.5)
    assert spring.value == 2.0 and spring.velocity == -10.0
    reference = Spring(2.0, 6.0, 120.0, 8.0, velocity=-10.0)
    assert fitted.duration == 1.5
    assert fitted(0.5) == pytest.approx((reference.update(0.75) - 2.0) / 4.0, abs=1e-3)
    assert fitted(0.0) == 0.0 and fitted(0.01) < 0.0  # it first moves away, as the spring does


def test_a_jump_larger_than_the_error_is_refused() -> None:
    """Penner's out_elastic jumps by 4.9e-4 to its exact end at 1: 1e-4 cannot be met."""
    assert 1.0 - easing.out_elastic(1.0 - 1e-12) == pytest.approx(-(2**-10) * 0.5, rel=1e-6)
    with pytest.raises(ValueError, match=r"could not meet max_error=0.0001"):
        linear_from(easing.out_elastic, max_error=1e-4)


def test_the_css_string_ships_the_same_curve() -> None:
    """css() parses back (through get) to the fitted points."""
    fitted = linear_from(Spring(0.0, 1.0, 170.0, 10.0), max_error=1e-3)
    again = get(fitted.css())
    assert isinstance(again, PiecewiseLinear)
    np.testing.assert_allclose(again.points, fitted.points, rtol=0, atol=1e-9)
    assert len(fitted.css()) < 60 * len(fitted.points)


class Undamped:
    """A motion that never comes to rest."""

    value, target = 0.0, 1.0

    def update(self, dt: float) -> float:
        return 0.5

    def at_rest(self, tolerance: float) -> bool:
        return False


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda: linear_from(easing.linear, 0.0), ValueError, r"max_error must be > 0, got 0.0"),
        (lambda: linear_from(easing.linear, 0.6), ValueError, r"max_error must be <= 0.5"),
        (lambda: linear_from(easing.linear, math.nan), ValueError, r"max_error must be finite"),
        (
            lambda: linear_from(easing.linear, samples=1),
            ValueError,
            r"samples must be an integer >= 2",
        ),
        (lambda: linear_from(3), TypeError, r"source must be a callable on \[0, 1\] or a motion"),
        (
            lambda: linear_from(lambda t: math.nan),
            ValueError,
            r"source\(t\) must be finite, got nan at t=0.0",
        ),
        (
            lambda: linear_from(lambda t: "x"),
            TypeError,
            r"source\(t\) must return a real number, got 'x'",
        ),
        (
            lambda: linear_from(easing.steps(3)),
            ValueError,
            r"could not meet max_error=0.001 with 131072 samples",
        ),
        (
            lambda: linear_from(easing.linear, duration=1.0),
            ValueError,
            r"duration is only for a motion",
        ),
        (
            lambda: linear_from(Spring(0.0, 1.0, 10.0, 0.0)),
            ValueError,
            r"does not come to rest within 3600 s",
        ),
        (lambda: linear_from(Undamped()), ValueError, r"does not come to rest"),
        (
            lambda: linear_from(Spring(1.0, 1.0, 10.0, 1.0)),
            ValueError,
            r"target must differ from its value, both are 1.0",
        ),
        (
            lambda: linear_from(Spring((0.0, 0.0), (1.0, 1.0), 10.0, 1.0)),
            TypeError,
            r"must move a float value",
        ),
        (
            lambda: linear_from(Spring(0.0, 1.0, 10.0, 1.0), duration=-1.0),
            ValueError,
            r"duration must be > 0",
        ),
    ],
)
def test_bad_arguments_are_refused(call: Any, error: type, message: str) -> None:
    """Each refusal names the argument and shows the value."""
    with pytest.raises(error, match=message):
        call()
