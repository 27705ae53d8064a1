"""ParametricCurve: closed forms (circle, line, Lissajous), the fit tolerance, bad input."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.integrate import quad

from tweenlib import PathFollower
from tweenlib.curves import ParametricCurve


def circle(r: float, cx: float = 0.0, cy: float = 0.0) -> Any:
    return lambda t: (cx + r * math.cos(t), cy + r * math.sin(t))


@pytest.mark.parametrize(("r", "cx", "cy"), [(1e-3, 0.0, 0.0), (1.0, -3.0, 2.0), (1e3, 1e3, -1e3)])
def test_circle_length_is_two_pi_r(r: float, cx: float, cy: float) -> None:
    """The full circle's arc length is 2πr within the fit's tolerance, at any scale."""
    c = ParametricCurve(circle(r, cx, cy), 0.0, 2 * math.pi)
    assert c.max_error <= c.tolerance
    assert abs(c.length - 2 * math.pi * r) <= 10 * c.tolerance


def test_circle_constant_speed_closest_and_bbox() -> None:
    """By distance the angle is s/r; closest is |q − c| − r away; bbox is the square of r."""
    r = 2.5
    c = ParametricCurve(circle(r, 1.0, -1.0), 0.0, 2 * math.pi)
    s = np.linspace(0.0, c.length, 17)
    expected = np.column_stack([1.0 + r * np.cos(s / r), -1.0 + r * np.sin(s / r)])
    np.testing.assert_allclose(c.point_at_distance(s), expected, atol=20 * c.tolerance)
    spline_t, dist = c.closest((4.0, 3.0))
    assert abs(dist - (math.hypot(3.0, 4.0) - r)) <= 2 * c.tolerance
    assert abs(c.time_at(spline_t) - math.atan2(4.0, 3.0)) <= 1e-7
    lo, hi = c.bbox()
    np.testing.assert_allclose(lo, (1.0 - r, -1.0 - r), atol=2 * c.tolerance)
    np.testing.assert_allclose(hi, (1.0 + r, -1.0 + r), atol=2 * c.tolerance)


def test_lissajous_length_matches_quadrature_of_the_exact_speed() -> None:
    """A 3:4 Lissajous figure's length equals ∫|P'| of the formula (scipy quad)."""
    fn = lambda t: (math.sin(3 * t), math.sin(4 * t))  # noqa: E731
    c = ParametricCurve(fn, 0.0, 2 * math.pi, tolerance=1e-6)
    exact, _ = quad(
        lambda t: math.hypot(3 * math.cos(3 * t), 4 * math.cos(4 * t)),
        0.0,
        2 * math.pi,
        limit=500,
        epsabs=1e-13,
    )
    assert abs(c.length - exact) <= 1e-6 * exact


def _wobble(t: float) -> tuple[float, float]:
    return (math.sin(3 * t) * math.exp(0.2 * t), t * t)


WOBBLE = ParametricCurve(_wobble, -1.0, 2.0)


@given(st.floats(0.0, 1.0))
def test_fit_stays_within_tolerance_between_check_points(frac: float) -> None:
    """at_time(t) is within a few tolerances of fn(t) anywhere, exactly fn at the knots."""
    t = -1.0 + 3.0 * frac
    assert math.dist(WOBBLE.at_time(t), _wobble(t)) <= 4 * WOBBLE.tolerance
    for k in WOBBLE.times[::7].tolist():
        assert WOBBLE.at_time(k) == _wobble(k)


def test_finite_differences_match_the_given_derivative() -> None:
    """Without derivative the knot slopes agree with the exact ones to 1e-9 (and the fitted
    velocity between knots, an O(h³) interpolant, to 1e-5)."""
    fn = lambda t: (math.cos(t) * 2, math.sin(2 * t))  # noqa: E731
    der = lambda t: (-2 * math.sin(t), 2 * math.cos(2 * t))  # noqa: E731
    approx = ParametricCurve(fn, 0.0, 3.0)
    knots = approx.times[:-1]  # the last segment owns the end time: check it on its own
    np.testing.assert_allclose(approx.velocity_at_time(knots), [der(x) for x in knots], atol=1e-9)
    np.testing.assert_allclose(approx.velocity_at_time(3.0), der(3.0), atol=1e-9)
    exact = ParametricCurve(fn, 0.0, 3.0, der)
    t = np.linspace(0.0, 3.0, 29)
    np.testing.assert_allclose(exact.velocity_at_time(t), [der(x) for x in t], atol=1e-5)


def test_fn_is_never_called_outside_its_range() -> None:
    """sqrt(t) on [0, 1]: the one-sided differences keep fn inside [t0, t1]."""
    seen: list[float] = []

    def fn(t: float) -> tuple[float, float]:
        seen.append(t)
        return (t, math.sqrt(t) if t > 0.0 else 0.0)

    ParametricCurve(fn, 0.0, 1.0, tolerance=1e-3)
    assert min(seen) >= 0.0 and max(seen) <= 1.0


def test_a_straight_line_needs_no_subdivision_and_is_exact() -> None:
    """A linear fn with its derivative fits with zero error in the initial pieces."""
    c = ParametricCurve(lambda t: (3 * t + 1, -t), 0.0, 2.0, derivative=lambda t: (3, -1))
    assert c.n_segments == 8 and c.max_error == 0.0
    assert c.length == pytest.approx(2 * math.sqrt(10.0), rel=1e-14)


def test_one_d_fn_returning_a_number() -> None:
    """fn may return a bare number (a 1-D curve)."""
    c = ParametricCurve(lambda t: t * t, 0.0, 1.0)
    assert c.dim == 1 and c.at_time(0.5) == pytest.approx((0.25,), abs=1e-12)


def test_path_follower_runs_on_a_parametric_curve() -> None:
    """Following works like on any spline: constant speed along the fitted circle."""
    c = ParametricCurve(circle(10.0), 0.0, 2 * math.pi)
    f = PathFollower(c, speed=10.0)
    f.update(math.pi / 2)
    np.testing.assert_allclose(f.position, (math.cos(math.pi / 2) * 10, 10.0), atol=1e-6)


def test_scalar_and_batch_paths_agree() -> None:
    """at_time and velocity_at_time on floats equal the array results to 1e-12."""
    c = ParametricCurve(circle(3.0), 0.0, 2 * math.pi)
    t = np.linspace(0.0, 2 * math.pi, 13)
    np.testing.assert_allclose(c.at_time(t), [c.at_time(float(x)) for x in t], atol=1e-12)
    np.testing.assert_allclose(
        c.velocity_at_time(t), [c.velocity_at_time(float(x)) for x in t], atol=1e-12
    )


@pytest.mark.parametrize(
    ("args", "kwargs", "error", "match"),
    [
        (("nope", 0.0, 1.0), {}, TypeError, r"fn must be callable, got 'nope'"),
        ((circle(1), 0.0, 1.0, 5), {}, TypeError, r"derivative must be callable or None"),
        ((circle(1), 1.0, 1.0), {}, ValueError, r"t1 must be greater than t0, got t0=1.0"),
        ((circle(1), 0.0, float("nan")), {}, ValueError, r"t1 must be finite"),
        ((circle(1), 0.0, 1.0), {"tolerance": -1.0}, ValueError, r"tolerance must be > 0"),
        ((circle(1), 0.0, 1.0), {"max_segments": 2}, ValueError, r"max_segments must be >= 8"),
        ((lambda t: (t, math.nan), 0.0, 1.0), {}, ValueError, r"fn\(0.0\) must be finite"),
        ((lambda t: "ab", 0.0, 1.0), {}, TypeError, r"fn\(0.0\) must return a point"),
        (
            (lambda t: (t,) * (1 + (t > 0.5)), 0.0, 1.0),
            {},
            ValueError,
            r"fn\(0.5\d*\) must return 1 coordinates",
        ),
        (
            (circle(1), 0.0, 1.0, lambda t: (1.0,)),
            {},
            ValueError,
            r"derivative\(0.0\) must return 2 coordinates",
        ),
        (
            (lambda t: (0.0 if t < 0.5 else 1.0,), 0.0, 1.0),
            {"max_segments": 64},
            ValueError,
            r"fn could not be fitted within tolerance=.* by max_segments=64 .*near t=0.49",
        ),
    ],
)
def test_bad_input_is_refused_with_the_argument_named(
    args: tuple[Any, ...], kwargs: dict[str, Any], error: type[Exception], match: str
) -> None:
    """Every bad argument (or bad value returned by fn) raises naming it."""
    with pytest.raises(error, match=match):
        ParametricCurve(*args, **kwargs)
