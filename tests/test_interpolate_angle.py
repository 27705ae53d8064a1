"""shortest_angle and lerp_angle: the short arc, the half-turn tie, exact ends, both paths."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.strategies import unit
from tweenlib.interpolate import lerp_angle, shortest_angle

angle_deg = st.floats(min_value=-1e4, max_value=1e4, allow_nan=False)
angle_rad = st.floats(min_value=-100.0, max_value=100.0, allow_nan=False)


def _wrapped_gap(x: float, y: float, turn: float) -> float:
    """Distance between two angles on the circle."""
    d = (x - y) % turn
    return min(d, turn - d)


@given(angle_deg, angle_deg)
def test_shortest_angle_is_in_the_half_open_half_turn(a: float, b: float) -> None:
    """The delta lies in (-180, 180] and lands on b modulo a turn."""
    d = shortest_angle(a, b, degrees=True)
    assert -180.0 < d <= 180.0
    assert _wrapped_gap(a + d, b, 360.0) < 1e-9


@given(angle_rad, angle_rad)
def test_radians_and_degrees_agree(a: float, b: float) -> None:
    """The same delta in either unit."""
    d = shortest_angle(a, b)
    assert -math.pi < d <= math.pi
    assert math.degrees(d) == pytest.approx(
        shortest_angle(math.degrees(a), math.degrees(b), degrees=True), abs=1e-8
    )


def test_half_turn_goes_the_positive_way() -> None:
    """Exactly half a turn apart, the tie is broken towards +half, whichever end is larger."""
    assert shortest_angle(0.0, 180.0, degrees=True) == 180.0
    assert shortest_angle(0.0, -180.0, degrees=True) == 180.0
    assert shortest_angle(90.0, 270.0, degrees=True) == 180.0
    assert shortest_angle(270.0, 90.0, degrees=True) == 180.0
    assert shortest_angle(0.0, math.pi) == math.pi
    assert shortest_angle(0.0, -math.pi) == math.pi
    assert lerp_angle(0.0, -180.0, 0.5, degrees=True) == 90.0
    assert lerp_angle(10.0, 190.0, 0.5, degrees=True) == 100.0


def test_wraps_across_zero() -> None:
    """350° to 10° goes up through 360°, 10° to 350° down through 0°."""
    assert lerp_angle(350.0, 10.0, 0.5, degrees=True) == 360.0
    assert lerp_angle(10.0, 350.0, 0.5, degrees=True) == 0.0
    assert lerp_angle(0.0, 3 * math.pi / 2, 0.5) == pytest.approx(-math.pi / 4, abs=1e-15)


@given(angle_deg, angle_deg)
def test_ends_are_exact(a: float, b: float) -> None:
    """t = 0 gives a; t = 1 gives b exactly within half a turn, else b plus whole turns."""
    assert lerp_angle(a, b, 0.0, degrees=True) == a
    end = lerp_angle(a, b, 1.0, degrees=True)
    if -180.0 < b - a <= 180.0:
        assert end == b
    else:
        assert _wrapped_gap(end, b, 360.0) < 1e-9


@given(angle_deg, angle_deg, unit)
def test_moves_along_the_short_arc_at_constant_rate(a: float, b: float, t: float) -> None:
    """The angle covered is t times the short arc, with its sign."""
    d = shortest_angle(a, b, degrees=True)
    v = lerp_angle(a, b, t, degrees=True)
    assert v - a == pytest.approx(t * d, abs=1e-9)


@given(st.lists(st.tuples(angle_deg, angle_deg, unit), min_size=1, max_size=10))
def test_batch_agrees_with_scalar(rows: list[tuple[float, float, float]]) -> None:
    """Arrays in, arrays out; equal to the scalar path element by element."""
    a, b, t = (np.array(col) for col in zip(*rows, strict=True))
    out = lerp_angle(a, b, t, degrees=True)
    ref = [lerp_angle(x, y, s, degrees=True) for x, y, s in rows]
    np.testing.assert_allclose(out, ref, rtol=0, atol=1e-12 * 1e4)
    d = shortest_angle(a, b, degrees=True)
    np.testing.assert_array_equal(d, [shortest_angle(x, y, degrees=True) for x, y, _ in rows])


def test_pinned_values() -> None:
    """Closed forms: a third of the way from 300° to 60° (120° up) is 340°."""
    assert lerp_angle(300.0, 60.0, 1 / 3, degrees=True) == pytest.approx(340.0, abs=1e-13)
    # -90° to 180°: the short way is 90° down, a quarter of it lands on -112.5°
    assert lerp_angle(-math.pi / 2, math.pi, 0.25) == pytest.approx(-5 * math.pi / 8, abs=1e-15)


def test_bad_input_is_named() -> None:
    """NaN/inf angles or t, and a non-bool degrees flag, are refused."""
    with pytest.raises(ValueError, match=r"a must be finite, got nan"):
        lerp_angle(float("nan"), 0.0, 0.5)
    with pytest.raises(ValueError, match=r"b must be finite, got inf"):
        shortest_angle(0.0, float("inf"))
    with pytest.raises(ValueError, match=r"t must be finite, got nan"):
        lerp_angle(0.0, 1.0, float("nan"))
    with pytest.raises(TypeError, match=r"degrees must be True or False, got 'yes'"):
        lerp_angle(0.0, 1.0, 0.5, degrees="yes")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"a must be a real number, got '0'"):
        shortest_angle("0", 1.0)
    with pytest.raises(ValueError, match=r"b must be finite"):
        lerp_angle(np.zeros(2), np.array([0.0, np.inf]), 0.5)


@given(
    st.floats(-1.7976931348623157e308, 1.7976931348623157e308),
    st.floats(-1.7976931348623157e308, 1.7976931348623157e308),
    st.booleans(),
)
def test_angles_near_the_float_limit_give_a_finite_short_turn(
    a: float, b: float, degrees: bool
) -> None:
    """|a|, |b| up to 1e308 (where b - a overflows): the turn is finite and in range, the
    same from the scalar and the array path."""
    half = 180.0 if degrees else math.pi
    d = shortest_angle(a, b, degrees=degrees)
    assert math.isfinite(d) and -half <= d <= half
    arr = shortest_angle(np.array([a]), np.array([b]), degrees=degrees)
    assert arr[0] == d
    assert math.isfinite(lerp_angle(a, b, 0.5, degrees=degrees))


def test_opposite_huge_angles() -> None:
    """1e308 and -1e308 degrees: whole turns apart or not, the short turn is exact."""
    a, b = -1e308, 1e308
    expected = math.fmod(b, 360.0) - math.fmod(a, 360.0)
    expected = (expected + 180.0) % 360.0 - 180.0 or 0.0
    assert shortest_angle(a, b, degrees=True) == pytest.approx(expected, abs=1e-9)
