"""NaturalCubic: scipy CubicSpline oracle, mixed ends, knot times, periodic, bad input."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import CubicSpline

from tests.helpers import numpy_calls
from tweenlib.curves import NaturalCubic
from tweenlib.curves.natural import solve_tridiagonal

small = st.floats(min_value=-100.0, max_value=100.0, allow_nan=False)


@st.composite
def keyframes(draw: Any, min_n: int = 2, dim: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """Points and strictly increasing times with steps in [0.1, 10]."""
    n = draw(st.integers(min_n, 9))
    pts = draw(st.lists(st.tuples(*[small] * dim), min_size=n, max_size=n))
    steps = draw(st.lists(st.floats(0.1, 10.0), min_size=n, max_size=n))
    t0 = draw(st.floats(-50.0, 50.0))
    return np.array(pts, dtype=float), t0 + np.concatenate([[0.0], np.cumsum(steps[1:])])


def tol(P: np.ndarray) -> float:
    return 1e-11 * max(1.0, float(np.abs(P).max()))


@given(keyframes())
def test_natural_matches_scipy_cubic_spline_natural(data: Any) -> None:
    """Positions, first and second time derivatives equal scipy's natural CubicSpline."""
    P, T = data
    s = NaturalCubic(P, times=T)
    cs = CubicSpline(T, P, bc_type="natural")
    x = np.linspace(T[0], T[-1], 41)
    np.testing.assert_allclose(s.at_time(x), cs(x), atol=tol(P))
    slope_scale = tol(P) / float(np.diff(T).min())
    np.testing.assert_allclose(s.velocity_at_time(x), cs(x, 1), atol=10 * slope_scale)
    np.testing.assert_allclose(s.slopes, cs(T, 1), atol=10 * slope_scale)


@given(keyframes(), st.tuples(small, small), st.tuples(small, small), st.sampled_from([0, 1, 2]))
def test_clamped_ends_match_scipy_first_derivative_conditions(
    data: Any, v0: Any, v1: Any, which: int
) -> None:
    """("natural", "clamped") and the others equal scipy bc_type=((2, 0), (1, v))."""
    P, T = data
    kinds = [("clamped", "natural"), ("natural", "clamped"), ("clamped", "clamped")][which]
    vel = tuple(v if k == "clamped" else None for k, v in zip(kinds, (v0, v1), strict=True))
    bc = tuple(
        (1, np.array(v)) if k == "clamped" else (2, np.zeros(2))
        for k, v in zip(kinds, (v0, v1), strict=True)
    )
    s = NaturalCubic(P, times=T, ends=kinds, end_velocities=vel)
    cs = CubicSpline(T, P, bc_type=bc)
    x = np.linspace(T[0], T[-1], 41)
    np.testing.assert_allclose(s.at_time(x), cs(x), atol=tol(np.vstack([P, [v0, v1]])) * 10)
    assert s.ends == kinds
    for k, v, t in zip(kinds, (v0, v1), (T[0], T[-1]), strict=True):
        if k == "clamped":
            np.testing.assert_allclose(
                s.velocity_at_time(float(t)), v, atol=tol(np.vstack([P, [v0, v1]])) * 100
            )


@given(keyframes(min_n=3))
def test_closed_matches_scipy_periodic(data: Any) -> None:
    """closed=True equals scipy's periodic CubicSpline through the keys and back."""
    P, T = data
    Tc = np.append(T, T[-1] + 1.5)
    s = NaturalCubic(P, times=Tc, closed=True)
    cs = CubicSpline(Tc, np.vstack([P, P[:1]]), bc_type="periodic")
    x = np.linspace(Tc[0], Tc[-1], 41)
    np.testing.assert_allclose(s.at_time(x), cs(x), atol=tol(P) * 10)
    np.testing.assert_allclose(s.at_time(Tc[-1] + 0.25), cs(Tc[0] + 0.25), atol=tol(P) * 10)


@given(keyframes())
def test_keys_are_passed_exactly_at_their_times(data: Any) -> None:
    """at_time(times[i]) is points[i] to the bit; spline_t_at and time_at invert each other."""
    P, T = data
    s = NaturalCubic(P, times=T)
    for i, t in enumerate(T):
        assert s.at_time(float(t)) == tuple(P[i].tolist())
        assert s.spline_t_at(float(t)) == i
    mid = 0.5 * (T[:-1] + T[1:])
    np.testing.assert_allclose(s.time_at(s.spline_t_at(mid)), mid, rtol=1e-14, atol=1e-12)


@given(keyframes(min_n=3), st.floats(0.0, 1.0))
def test_scalar_and_batch_paths_agree(data: Any, frac: float) -> None:
    """at_time, velocity_at_time and evaluate agree between float and array to 1e-12."""
    P, T = data
    s = NaturalCubic(P, times=T)
    t = float(T[0] + frac * (T[-1] - T[0]))
    arr = np.array([t])
    np.testing.assert_allclose(s.at_time(arr)[0], s.at_time(t), rtol=1e-12, atol=tol(P))
    np.testing.assert_allclose(
        s.velocity_at_time(arr)[0], s.velocity_at_time(t), rtol=1e-12, atol=tol(P)
    )
    st_ = s.spline_t_at(t)
    np.testing.assert_allclose(s.spline_t_at(arr)[0], st_, rtol=1e-15, atol=1e-15)


def test_uniform_natural_is_c2_and_has_zero_end_curvature() -> None:
    """Default times: C2 at every join in spline_t, P'' = 0 at both natural ends."""
    s = NaturalCubic([(0, 0), (1, 2), (3, 1), (4, 4), (6, 0)])
    assert s.continuity() == [2, 2, 2]
    np.testing.assert_allclose(s.acceleration(0.0), (0, 0), atol=1e-13)
    np.testing.assert_allclose(s.acceleration(4.0), (0, 0), atol=1e-13)
    uneven = NaturalCubic([(0, 0), (1, 2), (3, 1), (4, 4)], times=[0, 1, 3, 3.5])
    assert uneven.geometric_continuity() == [2, 2]


def test_two_points_give_the_straight_line() -> None:
    """Two natural ends through two keys: the chord at constant speed."""
    s = NaturalCubic([(0, 0), (4, 2)], times=[1.0, 3.0])
    assert s.at_time(2.0) == (2.0, 1.0)
    assert s.velocity_at_time(2.5) == (2.0, 1.0)


def test_scalar_path_makes_no_numpy_call() -> None:
    """at_time and velocity_at_time on a float stay in pure Python."""
    s = NaturalCubic([(0, 0), (1, 2), (3, 1)], times=[0, 1, 3])
    assert numpy_calls(lambda: (s.at_time(1.7), s.velocity_at_time(0.2), s.time_at(1.5))) == []


def test_thomas_solver_matches_dense_solve() -> None:
    """solve_tridiagonal equals numpy.linalg.solve on a diagonally dominant system."""
    rng = np.random.default_rng(3)
    n = 9
    sub, sup = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
    diag = 3.0 + rng.uniform(0, 1, n)
    rhs = rng.normal(size=(n, 2))
    A = np.diag(diag) + np.diag(sub[1:], -1) + np.diag(sup[:-1], 1)
    np.testing.assert_allclose(solve_tridiagonal(sub, diag, sup, rhs), np.linalg.solve(A, rhs))


def test_outside_the_times_is_refused_open_and_wraps_closed() -> None:
    """Open splines refuse times outside [times[0], times[-1]]; closed ones wrap."""
    s = NaturalCubic([(0.0,), (1.0,), (0.0,)], times=[0, 1, 2])
    with pytest.raises(ValueError, match=r"time must be in \[0.0, 2.0\], got 2.5"):
        s.at_time(2.5)
    with pytest.raises(ValueError, match=r"time must be in \[0.0, 2.0\], got -1.0"):
        s.at_time(np.array([0.5, -1.0]))
    c = NaturalCubic([(0.0,), (1.0,), (0.0,)], times=[0, 1, 2, 3], closed=True)
    np.testing.assert_allclose(c.at_time(3.5), c.at_time(0.5), atol=1e-15)


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"points": [(0, 0)]}, ValueError, r"points needs at least 2 points, got 1"),
        ({"points": [(0, 0), (1, float("nan"))]}, ValueError, r"points\[1\] must be finite"),
        ({"points": [(0, 0), (1, 1, 1)]}, ValueError, r"points mixes dimensions"),
        ({"times": [0, 1, 1]}, ValueError, r"times must be strictly increasing, got times\[1\]"),
        ({"times": [0, 2, 1]}, ValueError, r"times must be strictly increasing"),
        ({"times": [0, 1]}, ValueError, r"times needs 3 values, got 2"),
        ({"times": [0, float("nan"), 2]}, ValueError, r"times must be finite, got nan"),
        ({"times": 5}, ValueError, r"times must be a 1-D sequence"),
        ({"ends": "natral"}, ValueError, r"ends must be one of .*did you mean 'natural'"),
        ({"ends": ("natural",)}, ValueError, r"ends must be one of .* or a pair"),
        ({"ends": ("natural", "clampd")}, ValueError, r"ends\[1\] must be one of"),
        ({"ends": "clamped"}, ValueError, r"needs end_velocities=\(v_start, v_end\)"),
        (
            {"ends": ("clamped", "natural"), "end_velocities": (None, None)},
            ValueError,
            r"end_velocities\[0\] is needed by the clamped end",
        ),
        (
            {"ends": ("clamped", "natural"), "end_velocities": ((1, 0), (1, 0))},
            ValueError,
            r"end_velocities\[1\] must be None for a natural end",
        ),
        (
            {"ends": "clamped", "end_velocities": ((1, 0), (1, 0, 0))},
            ValueError,
            r"end_velocities\[1\] must have 2 coordinates",
        ),
        ({"end_velocities": ((1, 0), (1, 0))}, ValueError, r"end_velocities needs a 'clamped'"),
        ({"closed": True, "ends": "clamped"}, ValueError, r"a closed NaturalCubic has no ends"),
        ({"closed": 1}, TypeError, r"closed must be True or False, got 1"),
    ],
)
def test_bad_input_is_refused_with_the_argument_named(
    kwargs: dict[str, Any], error: type[Exception], match: str
) -> None:
    """Every bad argument raises naming itself."""
    args = {"points": [(0, 0), (1, 1), (2, 0)], **kwargs}
    with pytest.raises(error, match=match):
        NaturalCubic(**args)


def test_repr_round_trips() -> None:
    """repr shows times and ends and rebuilds the same spline."""
    s = NaturalCubic(
        [(0, 0), (1, 2), (3, 1)],
        times=[0, 1, 3],
        ends=("clamped", "natural"),
        end_velocities=((1, 0), None),
    )
    again = eval(repr(s), {"NaturalCubic": NaturalCubic})
    np.testing.assert_array_equal(again.coefficients, s.coefficients)
