"""tweenlib.easing.piecewise: CSS linear(), the spec's point rules, output and syntax."""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib import easing
from tweenlib.batch import TweenBatch
from tweenlib.easing import PiecewiseLinear, get, linear_points


@pytest.mark.parametrize(
    ("css", "points"),
    [
        # CSS Easing 2's own examples (§ 2.1): evenly spread, one position, two positions.
        ("linear(0, 0.25, 1)", [(0, 0), (0.5, 0.25), (1, 1)]),
        ("linear(0, 0.25 75%, 1)", [(0, 0), (0.75, 0.25), (1, 1)]),
        ("linear(0, 0.5 25% 75%, 1)", [(0, 0), (0.25, 0.5), (0.75, 0.5), (1, 1)]),
        (
            "linear(0, 0.7, 0.87, 0.98, 1)",
            [(0, 0), (0.25, 0.7), (0.5, 0.87), (0.75, 0.98), (1, 1)],
        ),
        # a run spread between its known neighbours, not over [0, 1]
        (
            "linear(0, 0.1 20%, 0.3, 0.4, 0.5 80%, 1)",
            [(0, 0), (0.2, 0.1), (0.4, 0.3), (0.6, 0.4), (0.8, 0.5), (1, 1)],
        ),
        # positions never go back: 40% after 60% becomes 60%, the second position too
        ("linear(0, 0.5 60%, 0.7 40%, 1)", [(0, 0), (0.6, 0.5), (0.6, 0.7), (1, 1)]),
        ("linear(0, 0.5 60% 30%, 1)", [(0, 0), (0.6, 0.5), (0.6, 0.5), (1, 1)]),
        # the last stop gets max(1, largest); the first one with a position keeps it
        ("linear(0, 1 120%, 0.8)", [(0, 0), (1.2, 1), (1.2, 0.8)]),
        ("linear(0.2 -50%, 1)", [(-0.5, 0.2), (1, 1)]),
        # percentages may come first
        ("linear(0, 25% 75% 0.5, 1)", [(0, 0), (0.25, 0.5), (0.75, 0.5), (1, 1)]),
    ],
)
def test_the_spec_rules_give_these_points(css: str, points: list[tuple[float, float]]) -> None:
    """Positions missing, clamped, doubled, spread evenly, as CSS Easing 2 creates them."""
    found = get(css)
    assert isinstance(found, PiecewiseLinear)
    np.testing.assert_allclose(found.points, points, rtol=0, atol=1e-15)


def test_output_between_points_and_at_discontinuities() -> None:
    """Straight segments; at equal inputs the last point wins; equal inputs at the end."""
    f = get("linear(0, 0.25 75%, 1)")
    assert f(0.375) == 0.125 and f(0.75) == 0.25 and f(0.875) == 0.625 and f(1.0) == 1.0
    jump = linear_points([0.0, (0.5, 0.5), (1.0, 0.5), 1.0])  # (0.5, 0.5) then (0.5, 1)
    assert jump(0.5) == 1.0 and jump(0.5 - 1e-12) == pytest.approx(0.5)
    assert jump(np.array([0.25, 0.5, 0.75])).tolist() == [0.25, 1.0, 1.0]
    back = get("linear(0, 1 100%, 0.5)")  # (1, 1) and (1, 0.5): the spec returns B's output
    assert back(1.0) == 0.5 and back(np.array([1.0]))[0] == 0.5


def test_the_first_and_last_segments_extrapolate() -> None:
    """Outside the points (even inside [0, 1]) the end segments continue; at() takes any x."""
    f = get("linear(0 20%, 1 80%)")
    assert f(0.1) == pytest.approx(-1 / 6) and f(0.9) == pytest.approx(7 / 6)
    assert f(0.0) == pytest.approx(-1 / 3) and f(1.0) == pytest.approx(4 / 3)
    assert f.at(-1.0) == pytest.approx(-2.0) and f.at(2.0) == pytest.approx(3.0)  # type: ignore[attr-defined]
    np.testing.assert_allclose(f.at(np.array([-1.0, 0.5, 2.0])), [-2.0, 0.5, 3.0])  # type: ignore[attr-defined]
    with pytest.raises(ValueError, match=r"t must be in \[0, 1\], got 1.5"):
        f(1.5)
    with pytest.raises(ValueError, match=r"x must be finite, got nan"):
        f.at(float("nan"))  # type: ignore[attr-defined]
    with pytest.raises(ValueError, match=r"x must be a finite real array"):
        f.at(np.array([0.0, np.inf]))  # type: ignore[attr-defined]
    with pytest.raises(TypeError, match=r"x must be a real number or an ndarray, got '1'"):
        f.at("1")  # type: ignore[attr-defined]


STOPS = st.lists(
    st.one_of(
        st.floats(-2, 2, allow_nan=False),
        st.tuples(st.floats(-2, 2, allow_nan=False), st.floats(-0.5, 1.5, allow_nan=False)),
        st.tuples(
            st.floats(-2, 2, allow_nan=False),
            st.floats(-0.5, 1.5, allow_nan=False),
            st.floats(-0.5, 1.5, allow_nan=False),
        ),
    ),
    min_size=2,
    max_size=8,
)


@given(STOPS, st.lists(st.floats(0, 1), min_size=1, max_size=20))
def test_float_and_array_paths_agree(stops: list[Any], ts: list[float]) -> None:
    """For any stops and times the scalar and array outputs are the same."""
    f = linear_points(stops)
    np.testing.assert_allclose(f(np.array(ts)), [f(t) for t in ts], rtol=0, atol=1e-12)


@given(STOPS, st.lists(st.floats(0, 1), min_size=1, max_size=20))
def test_the_fast_array_path_gives_the_specs_steps(stops: list[Any], ts: list[float]) -> None:
    """Calling on an array (np.interp where no input repeats and [0, 1] is covered) gives
    what at(), which always runs the spec's steps, gives."""
    f = linear_points([-0.1, *stops, 1.1])  # first input 0, last >= 1: [0, 1] covered
    t = np.array(ts)
    np.testing.assert_allclose(f(t), f.at(t), rtol=0, atol=1e-12)


@given(STOPS)
def test_inputs_never_decrease_and_css_round_trips(stops: list[Any]) -> None:
    """The created points are non-decreasing in input; css() parses back to the same points."""
    f = linear_points(stops)
    xs = [x for x, _ in f.points]
    assert all(a <= b for a, b in itertools.pairwise(xs))
    again = get(f.css())
    assert isinstance(again, PiecewiseLinear)
    np.testing.assert_allclose(again.points, f.points, rtol=0, atol=1e-9)


def test_css_leaves_out_positions_css_would_imply() -> None:
    """0 first, 1 last and evenly spread runs are not written."""
    assert linear_points([0.0, 0.25, 1.0]).css() == "linear(0, 0.25, 1)"
    assert linear_points([0.0, (0.5, 0.25, 0.75), 1.0]).css() == "linear(0, 0.5 25%, 0.5 75%, 1)"
    assert linear_points([(0.0, 0.1), (1.0, 0.9)]).css() == "linear(0 10%, 1 90%)"


def test_python_stops_match_the_css_string() -> None:
    """linear_points takes fractions where CSS takes percentages."""
    assert linear_points([0, (0.5, 0.25, 0.75), 1]) == get("linear(0, 0.5 25% 75%, 1)")
    assert get("LINEAR(0, 1)") == linear_points([0, 1]) == linear_points(np.array([0.0, 1.0]))
    assert get("linear") is easing.linear  # the keyword stays the built-in


def test_a_linear_easing_runs_in_a_tween_batch() -> None:
    """A batch reads linear() by name and evaluates it on its rows."""
    batch = TweenBatch()
    batch.add_many(np.zeros(2), np.full(2, 8.0), 1.0, eases="linear(0, 0.25 75%, 1)")
    batch.update(0.375)
    np.testing.assert_allclose(batch.values.ravel(), [1.0, 1.0])  # 8 · f(0.375) = 8 · 0.125


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("linear(1)", r"linear\(\) needs at least two stops, got 1"),
        ("linear()", r"stop 1 of linear\(\) must be a number"),
        ("linear(0,, 1)", r"stop 2 of linear\(\) must be a number"),
        ("linear(0 1, 1)", r"stop 1 of linear\(\) must be a number with at most two percentages"),
        ("linear(0, 0.5 25% 75% 90%, 1)", r"stop 2 .* at most two percentages"),
        ("linear(0, 25% 0.5 75%, 1)", r"stop 2 .* before or after it, got '25% 0.5 75%'"),
        ("linear(0, 0.5 25 %, 1)", r"stop 2 of linear\(\) must be a number"),
        ("linear(1_0, 1)", r"stop 1 output must be a CSS number.*got '1_0'"),
        ("linear(0, 0.5 \u0661%, 1)", r"stop 2 percentage must be a CSS number.*got '\u0661'"),
        ("linear(0, nan, 1)", r"stop 2 output must be a CSS number.*got 'nan'"),
        ("linear(0, 1e999, 1)", r"stop 2 output must be finite, got '1e999'"),
    ],
)
def test_bad_css_strings_are_refused(spec: str, message: str) -> None:
    """Malformed stops name the stop and show what was read."""
    with pytest.raises(ValueError, match=message):
        get(spec)


@pytest.mark.parametrize(
    ("stops", "error", "message"),
    [
        ([0.5], ValueError, r"linear\(\) needs at least two stops, got 1"),
        ([0.0, (1.0, 0.2, 0.3, 0.4)], ValueError, r"stops\[1\] must be an output and at most two"),
        ([0.0, float("nan")], ValueError, r"stops\[1\] must be finite, got nan"),
        ([0.0, (1.0, float("inf"))], ValueError, r"stops\[1\] position must be finite, got inf"),
        ([0.0, "1"], TypeError, r"stops\[1\] must be a real number, got '1'"),
        ("0, 1", TypeError, r"stops must be a sequence of stops, got '0, 1'"),
    ],
)
def test_bad_python_stops_are_refused(stops: Any, error: type, message: str) -> None:
    """linear_points names the stop and the value it could not take."""
    with pytest.raises(error, match=message):
        linear_points(stops)
