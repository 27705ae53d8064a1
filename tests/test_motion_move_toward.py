"""move_toward, move_toward_angle and the MoveToward stepper: bounded steps, never past."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib.motion import MoveToward, move_toward, move_toward_angle

values = st.floats(-1e3, 1e3)


@given(values, values, st.floats(0.0, 100.0))
def test_move_toward_never_overshoots(x: float, g: float, m: float) -> None:
    """The step is min(max_delta, |g − x|) long, toward g; within reach it is g exactly."""
    out = move_toward(x, g, m)
    if abs(g - x) <= m:
        assert out == g
    else:
        assert abs(out - x) == pytest.approx(m, rel=1e-12, abs=1e-12)
        assert (out - x) * (g - x) >= 0 and abs(g - out) <= abs(g - x)


@given(st.tuples(values, values), st.tuples(values, values), st.floats(0.0, 100.0))
def test_move_toward_clamps_the_vector_length(
    x: tuple[float, float], g: tuple[float, float], m: float
) -> None:
    """Vectors move as a whole: the step has Euclidean length min(m, distance)."""
    out = move_toward(x, g, m)
    dist = math.dist(x, g)
    if dist <= m:
        assert out == g
    else:
        assert math.dist(x, out) == pytest.approx(m, rel=1e-9, abs=1e-9)
        assert math.dist(out, g) == pytest.approx(dist - m, rel=1e-9, abs=1e-9)


def test_move_toward_is_not_per_component() -> None:
    """A diagonal step is as long as a straight one (not √2 longer)."""
    out = move_toward((0.0, 0.0), (10.0, 10.0), 1.0)
    assert math.hypot(*out) == pytest.approx(1.0, abs=1e-15)
    assert out[0] == pytest.approx(math.sqrt(0.5), abs=1e-15)


def test_move_toward_arrays_are_rows() -> None:
    """Each row of an (n, dim) array moves on its own; rows in reach land exactly."""
    x = np.array([[0.0, 0.0], [0.0, 0.0], [5.0, 5.0]])
    g = np.array([[3.0, 4.0], [0.3, 0.4], [5.0, 5.0]])
    out = move_toward(x, g, 1.0)
    np.testing.assert_allclose(out, [[0.6, 0.8], [0.3, 0.4], [5.0, 5.0]], atol=1e-15)
    np.testing.assert_array_equal(out[1:], g[1:])


@given(st.lists(st.tuples(values, values, values, values), min_size=1, max_size=20))
def test_move_toward_batch_agrees_with_tuples(rows: list[tuple[float, ...]]) -> None:
    """Array rows match the tuple path to 1e-12."""
    x, g = np.array([r[:2] for r in rows]), np.array([r[2:] for r in rows])
    expected = [move_toward(r[:2], r[2:], 7.5) for r in rows]
    np.testing.assert_allclose(move_toward(x, g, 7.5), expected, rtol=0, atol=1e-12 * 1e3)


def test_move_toward_vector2_keeps_its_type() -> None:
    """pygame.Vector2 in, pygame.Vector2 out."""
    pygame = pytest.importorskip("pygame")
    out = move_toward(pygame.Vector2(0, 0), pygame.Vector2(30, 40), 5.0)
    assert isinstance(out, pygame.Vector2) and out == pygame.Vector2(3, 4)


def test_move_toward_angle() -> None:
    """The short way round, at most max_delta, target exactly when in reach."""
    assert move_toward_angle(350.0, 10.0, 5.0, degrees=True) == 355.0
    assert move_toward_angle(350.0, 10.0, 20.0, degrees=True) == 10.0
    assert move_toward_angle(0.0, 3.0, 1.0) == 1.0
    assert move_toward_angle(0.0, 4.0, 1.0) == -1.0  # 4 rad is the long way: go backwards
    out = move_toward_angle(np.array([350.0, 0.0]), np.array([10.0, 90.0]), 30.0, degrees=True)
    np.testing.assert_array_equal(out, [10.0, 30.0])


def test_move_toward_stepper() -> None:
    """MoveToward moves max_delta_per_second·dt; velocity is the last step's mean."""
    m = MoveToward(0.0, max_delta_per_second=4.0)
    assert m.step(0.5, 10.0) == 2.0 and m.velocity == 4.0
    assert m.step(10.0, 10.0) == 10.0 and m.velocity == pytest.approx(0.8)
    assert m.arrived(0.0)
    assert m.step(0.0, -3.0) == 10.0 and m.velocity == 0.0


def test_move_toward_broadcasts_one_goal_over_rows() -> None:
    """A single point target moves every row toward it; shapes that do not fit are named."""
    out = move_toward(np.zeros((3, 2)), (3.0, 4.0), 1.0)
    np.testing.assert_allclose(out, [[0.6, 0.8]] * 3, atol=1e-15)
    with pytest.raises(ValueError, match=r"must broadcast, got shapes \(3, 2\) and \(3,\)"):
        move_toward(np.zeros((3, 2)), np.zeros(3), 1.0)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: move_toward(0.0, 1.0, -1.0), r"max_delta must be >= 0, got -1.0"),
        (lambda: move_toward((0, 0), (1, math.nan), 1.0), r"target\[1\] must be finite, got nan"),
        (lambda: move_toward_angle(0.0, 1.0, math.nan), r"max_delta must be finite, got nan"),
        (lambda: MoveToward(0.0, -1.0), r"max_delta_per_second must be >= 0, got -1.0"),
    ],
)
def test_bad_input_names_the_argument(call: Any, match: str) -> None:
    """Bad input raises at the call, naming the argument and showing the value."""
    with pytest.raises((ValueError, TypeError), match=match):
        call()


def test_failed_steps_leave_the_stepper_as_it_was() -> None:
    """A refused step changes neither value nor velocity."""
    m = MoveToward((1.0, 1.0), max_delta_per_second=1.0)
    m.step(0.1, (2.0, 1.0))
    state = (m.value, m.velocity, m.target)
    with pytest.raises(ValueError, match="dt must be >= 0"):
        m.step(-1.0, (3.0, 1.0))
    with pytest.raises(ValueError, match=r"target\[0\] must be finite"):
        m.step(0.1, (math.nan, 1.0))
    assert (m.value, m.velocity, m.target) == state


def test_update_without_a_target_follows_the_held_one() -> None:
    """update(dt) goes on toward target= or the last step's target; snap keeps the target."""
    m = MoveToward((0.0, 0.0), max_delta_per_second=5.0, target=(30.0, 40.0))
    assert m.update(1.0) == (3.0, 4.0) and m.target == (30.0, 40.0)
    m.snap((30.0, 36.0))
    assert (m.value, m.velocity) == ((30.0, 36.0), (0.0, 0.0))
    assert m.update(1.0) == (30.0, 40.0) and m.velocity == (0.0, 4.0)
    s = MoveToward(0.0, max_delta_per_second=2.0)
    assert s.update(1.0, -10.0) == -2.0 and s.update(1.0) == -4.0


def test_update_without_any_target_is_refused() -> None:
    """A MoveToward never given a target refuses update(dt), naming target; nothing changes."""
    m = MoveToward(1.0, max_delta_per_second=1.0)
    with pytest.raises(TypeError, match=r"this MoveToward was never given one .*target=None"):
        m.update(0.1)
    assert (m.value, m.velocity, m.target) == (1.0, 0.0, 1.0)


@pytest.mark.parametrize(
    ("bad", "error", "match"),
    [
        ((1.0, math.inf), ValueError, r"value\[1\] must be finite, got inf"),
        (1.0, TypeError, r"value must be the same kind"),
    ],
)
def test_bad_snap_is_refused_and_changes_nothing(
    bad: Any, error: type[Exception], match: str
) -> None:
    """snap refuses a value not like the motion's, naming value; nothing changes."""
    m = MoveToward((0.0, 0.0), max_delta_per_second=1.0)
    m.update(0.5, (1.0, 0.0))
    state = (m.value, m.velocity, m.target)
    with pytest.raises(error, match=match):
        m.snap(bad)
    assert (m.value, m.velocity, m.target) == state
