"""approach, approach_angle and the Approach stepper: exact at any frame rate."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib.motion import (
    Approach,
    approach,
    approach_angle,
)

values = st.floats(-1e3, 1e3)
steps = st.floats(0.0, 2.0)
half_lives = st.floats(0.01, 5.0)


@given(values, values, steps, steps, half_lives)
def test_approach_two_steps_equal_one(x: float, g: float, a: float, b: float, h: float) -> None:
    """Steps of a and b land where one step of a + b does (frame-rate independence)."""
    two = approach(approach(x, g, a, h), g, b, h)
    one = approach(x, g, a + b, h)
    assert two == pytest.approx(one, abs=1e-12 * max(1.0, abs(x), abs(g)))


@given(values, values, st.floats(0.001, 2.0), half_lives)
def test_approach_is_the_closed_form(x: float, g: float, dt: float, h: float) -> None:
    """x ← g + (x − g)·2^(−dt/h), and it stays between x and g."""
    out = approach(x, g, dt, h)
    assert out == pytest.approx(g + (x - g) * 0.5 ** (dt / h), abs=1e-12 * max(1, abs(x), abs(g)))
    assert min(x, g) <= out <= max(x, g)


def test_approach_reference_values() -> None:
    """One half-life halves the gap; pinned values from the formula by hand."""
    assert approach(0.0, 10.0, 0.5, 0.5) == 5.0
    assert approach(0.0, 10.0, 1.0, 0.5) == 7.5
    assert approach(-4.0, 4.0, 0.1, 0.3) == pytest.approx(4.0 - 8.0 * 2 ** (-1 / 3), abs=1e-14)
    # 2^(−1/3) = 0.79370052598409973737585... (cube root of 1/2)
    assert approach(0.0, 1.0, 1.0, 3.0) == pytest.approx(1 - 0.7937005259840997, abs=1e-15)


def test_approach_dt_zero_returns_current() -> None:
    """dt == 0 gives current back exactly, whatever the target."""
    assert approach(0.1, 1e300, 0.0, 1.0) == 0.1
    assert approach((0.1, 0.2), (5.0, 5.0), 0.0, 1.0) == (0.1, 0.2)


def test_approach_huge_dt_reaches_the_target_exactly() -> None:
    """2^(−dt/h) underflows to 0 and the formula gives g exactly."""
    assert approach(3.0, 7.25, 1e6, 0.1) == 7.25


def test_approach_kinds() -> None:
    """Tuples, lists and arrays (broadcasting) step component-wise; the kind is kept."""
    x, y = approach(1.0, 5.0, 0.2, 0.4), approach(-2.0, 2.0, 0.2, 0.4)
    assert approach((1.0, -2.0), (5.0, 2.0), 0.2, 0.4) == (x, y)
    out = approach([1.0, -2.0], [5.0, 2.0], 0.2, 0.4)
    assert isinstance(out, list) and out == [x, y]
    arr = approach(np.array([[1.0, -2.0], [1.0, -2.0]]), np.array([5.0, 2.0]), 0.2, 0.4)
    np.testing.assert_allclose(arr, [[x, y], [x, y]], rtol=0, atol=1e-15)


@given(st.lists(st.tuples(values, values), min_size=1, max_size=30), steps, half_lives)
def test_approach_batch_agrees_with_scalar(
    rows: list[tuple[float, float]], dt: float, h: float
) -> None:
    """The array path gives each element what the float path gives it, to 1e-12."""
    x, g = np.array([r[0] for r in rows]), np.array([r[1] for r in rows])
    expected = [approach(a, b, dt, h) for a, b in rows]
    np.testing.assert_allclose(approach(x, g, dt, h), expected, rtol=0, atol=1e-12 * 1e3)


def test_approach_vector_and_colour_objects() -> None:
    """Vector2 uses its operators (type kept); pygame.Color goes through interpolate/lerp_color."""
    pygame = pytest.importorskip("pygame")
    v = approach(pygame.Vector2(0, 0), pygame.Vector2(8, 4), 0.5, 0.5)
    assert isinstance(v, pygame.Vector2) and v == pygame.Vector2(4, 2)
    c = approach(pygame.Color(255, 0, 0), pygame.Color(0, 0, 255), 1e6, 0.1)
    assert isinstance(c, pygame.Color) and tuple(c) == (0, 0, 255, 255)
    mid = approach((255, 0, 0), (0, 0, 255), 0.5, 0.5, space="hsv")  # hue round the short way
    assert mid == (255, 0, 255)
    assert approach((255, 0, 0), (0, 0, 255), 0.5, 0.5, space="rgb") == (128, 0, 128)


@given(values, values, steps, steps, half_lives)
def test_approach_angle_is_split_invariant_and_short(
    x: float, g: float, a: float, b: float, h: float
) -> None:
    """Along the shorter arc: never more than half a turn of travel; splits agree."""
    two = approach_angle(approach_angle(x, g, a, h), g, b, h)
    one = approach_angle(x, g, a + b, h)
    assert two == pytest.approx(one, abs=1e-9)
    assert abs(one - x) <= math.pi + 1e-9


def test_approach_angle_goes_the_short_way_round() -> None:
    """350° → 10° passes through 360°, not down through 180°; radians by default."""
    assert approach_angle(350.0, 10.0, 1.0, 1.0, degrees=True) == 360.0
    assert approach_angle(0.1, -0.1 + math.tau, 1.0, 1.0) == pytest.approx(0.0, abs=1e-15)
    arr = approach_angle(np.array([350.0, 10.0]), np.array([10.0, 350.0]), 1.0, 1.0, degrees=True)
    np.testing.assert_allclose(arr, [360.0, 0.0])


def test_approach_stepper() -> None:
    """Approach.step is approach; velocity is (ln 2 / h)·(g − x); arrived measures the gap."""
    a = Approach((0.0, 0.0), half_life=0.5)
    assert a.step(0.5, (4.0, 8.0)) == (2.0, 4.0)
    assert a.velocity == pytest.approx((4 * math.log(2), 8 * math.log(2)), abs=1e-15)
    assert not a.arrived(1.0)
    a.step(100.0, (4.0, 8.0))
    assert a.value == (4.0, 8.0) and a.arrived(0.0)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: approach(0.0, 1.0, 0.1, 0.0), r"half_life must be > 0, got 0.0"),
        (lambda: approach(0.0, 1.0, 0.1, -2), r"half_life must be > 0, got -2"),
        (lambda: approach(0.0, 1.0, -0.1, 1.0), r"dt must be >= 0, got -0.1"),
        (lambda: approach(0.0, 1.0, math.nan, 1.0), r"dt must be finite, got nan"),
        (lambda: approach(math.nan, 1.0, 0.1, 1.0), r"current must be finite, got nan"),
        (lambda: approach(0.0, math.inf, 0.1, 1.0), r"target must be finite, got inf"),
        (lambda: approach((0.0, 1.0), (1.0,), 0.1, 1.0), r"target must have 2 components"),
        (lambda: approach(0.0, (1.0,), 0.1, 1.0), r"target must be the same kind"),
        (lambda: approach_angle(0.0, math.nan, 0.1, 1.0), r"target must be finite, got nan"),
        (lambda: Approach(0.0, half_life=0.0), r"half_life must be > 0, got 0.0"),
    ],
)
def test_bad_input_names_the_argument(call: Any, match: str) -> None:
    """Bad input raises at the call, naming the argument and showing the value."""
    with pytest.raises((ValueError, TypeError), match=match):
        call()


def test_failed_steps_leave_the_stepper_as_it_was() -> None:
    """A refused step changes neither value, velocity nor target."""
    a = Approach((1.0, 2.0), half_life=1.0)
    a.step(0.1, (2.0, 2.0))
    state = (a.value, a.velocity, a.target)
    with pytest.raises(ValueError, match="dt must be >= 0"):
        a.step(-1.0, (3.0, 3.0))
    with pytest.raises(ValueError, match=r"target\[1\] must be finite"):
        a.step(0.1, (3.0, math.nan))
    with pytest.raises(ValueError, match="half_life"):
        Approach(1.0, half_life=math.inf)
    assert (a.value, a.velocity, a.target) == state


def test_approach_stepper_colours_converge_and_keep_their_kind() -> None:
    """Colours are held as float channels: a follow arrives instead of stalling on rounding."""
    pygame = pytest.importorskip("pygame")
    c = Approach(pygame.Color(255, 0, 0), half_life=0.25)
    for _ in range(400):
        out = c.step(1 / 60, pygame.Color(0, 0, 255))
    assert isinstance(out, pygame.Color) and tuple(out) == (0, 0, 255, 255)
    assert c.arrived(1e-3)
    # the pure function on int channels rounds every frame and can stop short for good
    stuck = (255, 0, 0)
    for _ in range(400):
        stuck = approach(stuck, (0, 0, 255), 1 / 60, 1.0, space="rgb")
    assert stuck != (0, 0, 255)
    h = Approach("#ff0000", half_life=0.25, space="oklab")
    assert isinstance(h.step(0.1, "#0000ff"), str) and h.step(100.0, "#0000ff") == "#0000ff"


@given(st.lists(st.floats(0.001, 0.5), min_size=1, max_size=8))
def test_approach_stepper_float_colour_is_split_invariant_in_rgb(parts: list[float]) -> None:
    """In a linear space (plain sRGB) float colours split like numbers do."""
    whole = Approach((200.0, 10.0, 30.0), half_life=0.3, space="rgb")
    pieces = Approach((200.0, 10.0, 30.0), half_life=0.3, space="rgb")
    whole.step(math.fsum(parts), (0.0, 250.0, 90.0))
    for dt in parts:
        pieces.step(dt, (0.0, 250.0, 90.0))
    assert pieces.value == pytest.approx(whole.value, abs=1e-9)


@given(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3), st.floats(-1e3, 1e3), st.floats(0.0, 2.0))
def test_update_without_a_target_follows_the_held_one(
    x0: float, g: float, x1: float, t: float
) -> None:
    """update(dt) uses target= or the last step's target; after snap(x1) the gap from x1
    halves every half-life: g + (x1 − g)·2^(−t/h)."""
    built = Approach(x0, half_life=0.4, target=g)
    stepped = Approach(x0, half_life=0.4)
    assert built.update(0.3) == stepped.update(0.3, g) and built.target == g
    for a in (built, stepped):
        a.snap(x1)
        assert (a.value, a.target) == (x1, g)
        assert a.update(t) == pytest.approx(g + (x1 - g) * 2.0 ** (-t / 0.4), abs=1e-12 * 1e3)
    assert built.value == stepped.value


def test_update_without_any_target_is_refused() -> None:
    """An Approach never given a target refuses update(dt), naming target; nothing changes."""
    a = Approach((1.0, 2.0), half_life=0.5)
    with pytest.raises(TypeError, match=r"this Approach was never given one .*got target=None"):
        a.update(0.1)
    assert (a.value, a.target) == ((1.0, 2.0), (1.0, 2.0))


@pytest.mark.parametrize(
    ("value", "bad", "error", "match"),
    [
        ((0.0, 0.0), (1.0, math.nan), ValueError, r"value\[1\] must be finite, got nan"),
        ((0.0, 0.0), (1.0,), ValueError, r"value must have 2 components"),
        ([0.0, 0.0], 3.0, TypeError, r"value must be the same kind"),
        (np.zeros((2, 2)), np.zeros(3), ValueError, r"value must have shape \(2, 2\)"),
        (5.0, "5", TypeError, r"value must be a number or a vector, got '5'"),
        ("#000000", 5, TypeError, r"value must be a pygame.Color, an \(r, g, b\[, a\]\) tuple"),
    ],
)
def test_bad_snap_is_refused_and_changes_nothing(
    value: Any, bad: Any, error: type[Exception], match: str
) -> None:
    """snap refuses a value not like the motion's, naming value; nothing changes."""
    a = Approach(value, half_life=0.5)
    before = a.value
    with pytest.raises(error, match=match):
        a.snap(bad)
    np.testing.assert_array_equal(a.value, before)


def test_snap_keeps_the_value_kind_and_colours() -> None:
    """A list stays a list, an array an array; a colour snaps by any colour notation."""
    li = Approach([0.0, 0.0], half_life=0.5, target=[4.0, 4.0])
    li.snap((2.0, 2.0))
    assert li.value == [2.0, 2.0] and li.update(0.5) == [3.0, 3.0]
    rows = Approach(np.zeros((3, 1)), half_life=0.5)
    rows.snap(2.0)  # one value for every row
    np.testing.assert_array_equal(rows.value, np.full((3, 1), 2.0))
    hexes = Approach("#000000", half_life=0.25, space="rgb", target="#ffffff")
    hexes.snap("#ff0000")
    assert hexes.value == "#ff0000" and hexes.update(100.0) == "#ffffff"
