"""fit_bspline against scipy's least-squares and smoothing splines; fit_bezier (Schneider)
keeps every point within max_error and joins with G1; bad input refused by name."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.interpolate import make_lsq_spline, make_smoothing_spline

from tweenlib.curves import BezierSpline, BSpline, fit_bezier, fit_bspline


def noisy_wave(m: int = 40, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    x = np.linspace(0.0, 3.0, m)
    return np.column_stack([x, np.sin(2 * x) + 0.05 * rng.standard_normal(m)])


def chord(pts: np.ndarray) -> np.ndarray:
    u = np.concatenate([[0.0], np.cumsum(np.sqrt((np.diff(pts, axis=0) ** 2).sum(axis=1)))])
    return u / u[-1]


X = np.linspace(0.0, 1.0, 201)


@pytest.mark.parametrize("lam", [1e-6, 1e-4, 1e-2])
def test_smoothing_is_scipys_smoothing_spline(lam: float) -> None:
    """Knots at every parameter, free ends: Reinsch's spline, as scipy builds it."""
    pts = noisy_wave()
    b = fit_bspline(pts, 3, smoothing=lam, interpolate_ends=False)
    u = chord(pts)
    ref = np.column_stack([make_smoothing_spline(u, pts[:, k], lam=lam)(X) for k in range(2)])
    np.testing.assert_allclose(b.de_boor(X), ref, atol=1e-11)


@pytest.mark.parametrize(("degree", "n_ctrl"), [(1, 6), (2, 9), (3, 10), (5, 14)])
def test_least_squares_is_scipys_lsq_spline(degree: int, n_ctrl: int) -> None:
    pts = noisy_wave()
    b = fit_bspline(pts, degree, n_ctrl=n_ctrl, interpolate_ends=False)
    assert isinstance(b, BSpline) and len(b.control_points) == n_ctrl
    kv = b.knot_vector
    u = chord(pts)
    ref = np.column_stack([make_lsq_spline(u, pts[:, k], kv, degree)(X) for k in range(2)])
    np.testing.assert_allclose(b.de_boor(X), ref, atol=1e-12)


def test_pinned_ends_are_the_limit_of_heavy_end_weights() -> None:
    """interpolate_ends: exact ends, and the rest as least squares with huge end weights."""
    pts = noisy_wave()
    b = fit_bspline(pts, 3, n_ctrl=8)
    assert b.de_boor(0.0) == tuple(pts[0]) and b.de_boor(1.0) == tuple(pts[-1])
    u, w = chord(pts), np.ones(len(pts))
    w[[0, -1]] = 1e7
    ref = np.column_stack(
        [make_lsq_spline(u, pts[:, k], b.knot_vector, 3, w=w)(X) for k in range(2)]
    )
    np.testing.assert_allclose(b.de_boor(X), ref, atol=1e-9)


def test_smoothing_with_pinned_ends_starts_and_ends_on_the_points() -> None:
    pts = noisy_wave()
    b = fit_bspline(pts, 3, smoothing=1e-3)
    assert b(0.0) == tuple(pts[0]) and b(float(b.n_segments)) == tuple(pts[-1])


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5])
def test_default_interpolates_every_point(degree: int) -> None:
    pts = noisy_wave(25)
    b = fit_bspline(pts, degree)
    np.testing.assert_allclose(b.de_boor(chord(pts)), pts, atol=1e-12)


def test_huge_smoothing_tends_to_the_regression_line() -> None:
    """∫|C''|² forces a straight line: the least-squares line of the points against u."""
    pts = noisy_wave()
    u = chord(pts)
    line = np.column_stack([np.polyval(np.polyfit(u, pts[:, k], 1), X) for k in range(2)])
    gaps = [
        np.abs(fit_bspline(pts, 3, lam, interpolate_ends=False).de_boor(X) - line).max()
        for lam in (1e1, 1e2, 1e3)
    ]
    assert gaps[0] > gaps[1] > gaps[2] and gaps[2] < 1e-4


def test_repeated_points_and_3d() -> None:
    """A stroke that pauses (repeated points) in 3-D fits like the same stroke once."""
    t = np.linspace(0.0, 2.0, 30)
    pts = np.column_stack([np.cos(t), np.sin(t), t])
    doubled = np.repeat(pts, 2, axis=0)
    b = fit_bspline(doubled, 3, smoothing=0.0)
    np.testing.assert_allclose(b.de_boor(chord(pts)), pts, atol=1e-12)


# --- fit_bezier -------------------------------------------------------------------------


def spiral_stroke(m: int = 300, noise: float = 0.01) -> np.ndarray:
    rng = np.random.default_rng(7)
    t = np.linspace(0.0, 4 * np.pi, m)
    return np.column_stack([t * np.cos(t), t * np.sin(t)]) + noise * rng.standard_normal((m, 2))


@pytest.mark.parametrize("max_error", [0.5, 0.05, 0.002])
def test_every_point_is_within_max_error_and_joins_are_g1(max_error: float) -> None:
    pts = spiral_stroke()
    s = fit_bezier(pts, max_error)
    assert isinstance(s, BezierSpline) and s.degree == 3
    _, dist = s.closest(pts)
    assert dist.max() <= max_error
    assert s.geometric_continuity() == [1] * (s.n_segments - 1) or s.n_segments == 1
    assert s(0.0) == tuple(pts[0]) and s(float(s.n_segments)) == tuple(pts[-1])


def test_smaller_error_needs_more_pieces() -> None:
    pts = spiral_stroke(noise=0.0)
    counts = [fit_bezier(pts, e).n_segments for e in (1.0, 0.1, 0.01)]
    assert counts == sorted(counts) and counts[0] < counts[-1]


def test_points_of_one_cubic_give_that_cubic() -> None:
    """Sampled from one cubic, the stroke is fitted by one piece close to it (the end
    tangents are the first chords', so not exactly it)."""
    ctrl = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    t = np.linspace(0.0, 1.0, 50)[:, None]
    pts = (1 - t) ** 3 * ctrl[0] + 3 * (1 - t) ** 2 * t * ctrl[1]
    pts = pts + 3 * (1 - t) * t * t * ctrl[2] + t**3 * ctrl[3]
    s = fit_bezier(pts, 0.05)
    assert s.n_segments == 1
    np.testing.assert_allclose(s.control_points[0], ctrl, atol=0.05)


def test_a_stroke_doubling_back_and_pausing() -> None:
    """Repeated points (the mouse resting) and a reversal are fitted within the error."""
    there = np.column_stack([np.linspace(0, 10, 30), np.zeros(30)])
    pts = np.vstack([there, there[-1:], there[-1:], there[::-1][1:] + np.array([0.0, 1e-3])])
    s = fit_bezier(pts, 0.01)
    _, dist = s.closest(pts)
    assert dist.max() <= 0.01


@settings(max_examples=40, deadline=None)
@given(
    st.lists(
        st.tuples(st.floats(-100, 100), st.floats(-100, 100)), min_size=2, max_size=40
    ).filter(lambda p: len(set(p)) >= 2),
    st.floats(1e-3, 10.0),
)
@example([(0.0, 0.0), (-2.0, 0.0), (0.0, 0.0), (0.0, -2.22e-16), (5.0, 1.0)], 1.0)
@example([(0.0, 0.0), (0.0, 2.245436360732899e-159)], 1.0)  # 1/|chord|² overflowed
def test_any_stroke_is_within_max_error(points: list[tuple[float, float]], tol: float) -> None:
    """Every point within ``max_error`` of the spline, also where the points double back
    along a tangent (there the least squares gave tangent lengths of 2e17 for points 5
    apart, and the spline's power basis lost the end of the stroke)."""
    s = fit_bezier(points, tol)
    _, dist = s.closest(np.array(points))
    assert dist.max() <= tol * (1 + 1e-9)


def test_3d_stroke() -> None:
    t = np.linspace(0.0, 6.0, 120)
    pts = np.column_stack([np.cos(t), np.sin(t), 0.2 * t])
    s = fit_bezier(pts, 1e-3)
    assert s.dim == 3
    assert s.closest(pts)[1].max() <= 1e-3


# --- bad input --------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"points": [(0, 0), (1, math.nan), (2, 0)]}, r"points\[1\] must be finite"),
        ({"points": [(0, 0)]}, "points needs at least 2 points"),
        ({"points": [(0, 0), (1, 1, 1)]}, "points mixes dimensions"),
        ({"points": [(1, 1)] * 5}, "points must not all coincide"),
        ({"degree": 0}, "degree must be an integer >= 1"),
        ({"smoothing": -1.0}, "smoothing must be >= 0"),
        ({"smoothing": math.inf}, "smoothing must be finite"),
        ({"smoothing": 1.0, "degree": 1}, "smoothing > 0 needs degree >= 2"),
        ({"n_ctrl": 3}, r"n_ctrl must be in \[degree \+ 1, 5\] = \[4, 5\]"),
        ({"n_ctrl": 6}, r"n_ctrl must be in"),
        ({"n_ctrl": 8, "smoothing": 1.0}, r"\[4, 7\] for 5 distinct points with smoothing"),
        ({"points": [(0, 0), (1, 1), (2, 0)]}, r"n_ctrl must be in \[degree \+ 1, 3\]"),
    ],
)
def test_fit_bspline_refuses_bad_input(kwargs: dict[str, object], match: str) -> None:
    args: dict[str, object] = {"points": [(0, 0), (1, 2), (2, 3), (3, 2), (4, 0)]}
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        fit_bspline(**args)  # type: ignore[arg-type]


def test_fit_bspline_refuses_wrong_types() -> None:
    pts = [(0, 0), (1, 2), (2, 3), (3, 2), (4, 0)]
    with pytest.raises(TypeError, match="n_ctrl must be an integer"):
        fit_bspline(pts, n_ctrl=4.0)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="interpolate_ends must be True or False"):
        fit_bspline(pts, interpolate_ends="yes")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="smoothing must be a real number"):
        fit_bspline(pts, smoothing="a lot")  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("points", "max_error", "match"),
    [
        ([(0, 0), (1, 1)], 0.0, "max_error must be > 0"),
        ([(0, 0), (1, 1)], math.nan, "max_error must be finite"),
        ([(0, 0), (math.inf, 1)], 0.1, r"points\[1\] must be finite"),
        ([(0, 0)], 0.1, "points needs at least 2 points"),
        ([(2, 2), (2, 2), (2, 2)], 0.1, "points must hold at least 2 distinct points"),
    ],
)
def test_fit_bezier_refuses_bad_input(points: object, max_error: float, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        fit_bezier(points, max_error)


def test_a_closed_stroke_and_a_tiny_one() -> None:
    """A loop (first point = last) and a stroke of subnormal size keep the guarantee."""
    t = np.linspace(0.0, 2 * np.pi, 60)
    loop = np.column_stack([np.cos(t), np.sin(t)])
    assert fit_bezier(loop, 1e-3).closest(loop)[1].max() <= 1e-3
    tiny = np.array([(0.0, 0.0), (3e-310, 1e-310), (5e-310, 4e-310)])
    s = fit_bezier(tiny, 1e-300)
    assert np.isfinite(s.control_points).all() and s(0.0) == (0.0, 0.0)
