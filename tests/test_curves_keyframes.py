"""Keyframe times (times=, at_time) on the Hermite family: splines grid= and scipy oracles."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
import splines
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import CubicHermiteSpline

from tests.helpers import numpy_calls
from tweenlib.curves import (
    BezierSpline,
    Cardinal,
    CatmullRom,
    HermiteSpline,
    KochanekBartels,
)
from tweenlib.curves._keyframes import KeyTimes

small = st.floats(min_value=-100.0, max_value=100.0, allow_nan=False)
tcb_value = st.floats(min_value=-1.0, max_value=1.0)


@st.composite
def keyframes(draw: Any, min_n: int = 2, extra: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Points and ``n + extra`` strictly increasing times with steps in [0.1, 10]."""
    n = draw(st.integers(min_n, 8))
    pts = draw(st.lists(st.tuples(small, small), min_size=n, max_size=n))
    steps = draw(st.lists(st.floats(0.1, 10.0), min_size=n - 1 + extra, max_size=n - 1 + extra))
    t0 = draw(st.floats(-50.0, 50.0))
    return np.array(pts), t0 + np.concatenate([[0.0], np.cumsum(steps)])


def tol(P: np.ndarray) -> float:
    return 1e-11 * max(1.0, float(np.abs(P).max()))


@given(keyframes(), tcb_value, tcb_value, tcb_value)
def test_kochanek_bartels_times_match_splines_grid(
    data: Any, t: float, c: float, b: float
) -> None:
    """times= equals the splines package's grid= (natural ends), values and velocities."""
    P, T = data
    ours = KochanekBartels(P, t, c, b, ends="natural", times=T)
    theirs = splines.KochanekBartels(P, tcb=(t, c, b), grid=T.tolist(), endconditions="natural")
    x = np.linspace(T[0], T[-1], 37)
    np.testing.assert_allclose(ours.at_time(x), theirs.evaluate(x), atol=tol(P) * 10)
    np.testing.assert_allclose(
        ours.velocity_at_time(x), theirs.evaluate(x, 1), atol=tol(P) * 100 / np.diff(T).min()
    )


@given(keyframes(min_n=3, extra=1))
def test_closed_catmull_rom_times_match_splines_grid(data: Any) -> None:
    """Closed: n + 1 times (back at the first point), as splines' closed grid."""
    P, T = data
    ours = CatmullRom(P, times=T, closed=True)
    theirs = splines.CatmullRom(P, grid=T.tolist(), endconditions="closed")
    x = np.linspace(T[0], T[-1], 37)
    np.testing.assert_allclose(ours.at_time(x), theirs.evaluate(x), atol=tol(P) * 10)


@given(keyframes(min_n=3), st.tuples(small, small), st.tuples(small, small))
def test_clamped_end_velocities_are_per_unit_of_time(data: Any, v0: Any, v1: Any) -> None:
    """With times, clamped end velocities are dP/dτ, as splines' endconditions=(v0, v1)
    (three points or more: with two, splines ignores end conditions)."""
    P, T = data
    ours = Cardinal(P, ends="clamped", end_velocities=(v0, v1), times=T)
    theirs = splines.CatmullRom(P, grid=T.tolist(), endconditions=[v0, v1])
    x = np.linspace(T[0], T[-1], 37)
    np.testing.assert_allclose(
        ours.at_time(x), theirs.evaluate(x), atol=tol(np.vstack([P, [v0, v1]])) * 100
    )
    np.testing.assert_allclose(
        ours.velocity_at_time(float(T[0])), v0, atol=1e-9 * (1 + np.abs(v0).max())
    )


@given(keyframes())
def test_hermite_times_match_scipy_cubic_hermite_spline(data: Any) -> None:
    """HermiteSpline(points, velocities, times=) is scipy's CubicHermiteSpline."""
    P, T = data
    V = P[::-1] * 0.5
    ours = HermiteSpline(P, V, times=T)
    ref = CubicHermiteSpline(T, P, V)
    x = np.linspace(T[0], T[-1], 37)
    np.testing.assert_allclose(ours.at_time(x), ref(x), atol=tol(P) * 10)
    np.testing.assert_allclose(
        ours.velocity_at_time(x), ref(x, 1), atol=tol(P) * 100 / np.diff(T).min()
    )


@given(keyframes())
def test_every_kind_passes_its_keys_at_their_times(data: Any) -> None:
    """at_time(times[i]) is point i to the bit, for each kind that takes times."""
    P, T = data
    kinds = [
        CatmullRom(P, times=T),
        Cardinal(P, tension=0.3, times=T),
        KochanekBartels(P, 0.1, 0.2, 0.3, times=T),
        HermiteSpline(P, np.zeros_like(P), times=T),
    ]
    for s in kinds:
        for i, t in enumerate(T.tolist()):
            assert s.at_time(t) == tuple(P[i].tolist())


def test_bezier_spline_times_reach_each_knot_at_its_time() -> None:
    """BezierSpline(times=): knots at their times, each segment's parameter linear in time."""
    s = BezierSpline([(0, 0), (1, 1), (2, 0), (3, -1), (4, 0)], degree=2, times=[0.0, 1.0, 4.0])
    assert s.at_time(1.0) == (2.0, 0.0) and s.at_time(4.0) == (4.0, 0.0)
    assert s.at_time(2.5) == s(1.5)
    np.testing.assert_allclose(s.velocity_at_time(2.5), np.array(s.velocity(1.5)) / 3.0)


def test_default_times_are_the_knot_indices() -> None:
    """Without times, time is spline_t (0, 1, ..., n)."""
    s = CatmullRom([(0, 0), (1, 2), (3, 1), (4, 0)])
    assert s.times.tolist() == [0.0, 1.0, 2.0, 3.0]
    assert s.at_time(1.25) == s(1.25)


@given(
    st.lists(st.floats(1e-6, 100.0), min_size=1, max_size=30),
    st.lists(st.floats(0.0, 1.0), min_size=1, max_size=50),
    st.sampled_from([0.0, -3.7, 1e6]),
)
def test_time_lookup_matches_a_binary_search(
    steps: list[float], fracs: list[float], t0: float
) -> None:
    """The grid lookup finds the same segment as searchsorted, for uneven times and knots,
    at every knot and one ulp either side of it (where a cell's start rounds)."""
    T = t0 + np.concatenate([[0.0], np.cumsum(steps)])
    keys = KeyTimes("times", T, T.size)
    near = np.clip(
        np.concatenate([np.nextafter(T, -np.inf), np.nextafter(T, np.inf)]), T[0], T[-1]
    )
    x = np.concatenate([T, near, T[0] + np.array(fracs) * (T[-1] - T[0])])
    idx, u = keys.locate_batch(x)
    ref = np.clip(np.searchsorted(T, x, side="right") - 1, 0, T.size - 2)
    assert (idx == ref).all()
    assert ((u >= 0.0) & (u <= 1.0)).all()
    for xi, i, ui in zip(x.tolist(), idx.tolist(), u.tolist(), strict=True):
        assert keys.locate(xi) == (i, ui)


def test_time_lookup_over_a_subnormal_span() -> None:
    """Times 5e-324 apart (the grid's scale overflows) still find their segments."""
    keys = KeyTimes("times", [0.0, 5e-324, 1e-323], 3)
    idx, u = keys.locate_batch(np.array([0.0, 5e-324, 1e-323]))
    assert idx.tolist() == [0, 1, 1] and u.tolist() == [0.0, 0.0, 1.0]


def test_scalar_path_makes_no_numpy_call() -> None:
    """at_time at a float stays in pure Python."""
    s = CatmullRom([(0, 0), (1, 2), (3, 1)], times=[0.0, 0.5, 2.0])
    assert numpy_calls(lambda: (s.at_time(1.2), s.velocity_at_time(0.3))) == []


@pytest.mark.parametrize(
    ("make", "error", "match"),
    [
        (
            lambda: CatmullRom([(0, 0), (1, 1), (2, 0)], alpha=0.5, times=[0, 1, 2]),
            ValueError,
            r"times and alpha both set the knot spacing: give one, got alpha=0.5",
        ),
        (
            lambda: CatmullRom([(0, 0), (1, 1), (2, 0)], times=[0, 1]),
            ValueError,
            r"times needs 3 values, got 2",
        ),
        (
            lambda: CatmullRom([(0, 0), (1, 1), (2, 0)], closed=True, times=[0, 1, 2]),
            ValueError,
            r"times needs 4 values \(closed: one more",
        ),
        (
            lambda: KochanekBartels([(0, 0), (1, 1), (2, 0)], times=[0, 2, 2]),
            ValueError,
            r"times must be strictly increasing, got times\[1\] = 2.0 and times\[2\] = 2.0",
        ),
        (
            lambda: HermiteSpline([(0, 0), (1, 1)], [(1, 0)], times=[0, 1]),
            ValueError,
            r"velocities must have one vector per point: 2, got 1",
        ),
        (
            lambda: BezierSpline([(0, 0), (1, 1), (2, 0)], degree=2, times=[0, float("nan")]),
            ValueError,
            r"times must be finite, got nan",
        ),
        (
            lambda: CatmullRom([(0, 0), (1, 1)], times=[0, 1]).at_time(1.5),
            ValueError,
            r"time must be in \[0.0, 1.0\], got 1.5",
        ),
    ],
)
def test_bad_times_are_refused_with_the_argument_named(make: Any, error: Any, match: str) -> None:
    """Bad times, or a time outside them, raise naming the argument."""
    with pytest.raises(error, match=match):
        make()
