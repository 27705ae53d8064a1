"""RationalBezier and the RationalCurve API: geomdl oracle, exact arcs, paths agree, bad input."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from geomdl import NURBS as GEOMDL_NURBS
from hypothesis import example, given, settings
from hypothesis import strategies as st

from tests.helpers import numpy_calls
from tests.strategies import unit
from tweenlib.curves import CubicBezier, RationalBezier

coord = st.floats(min_value=-100.0, max_value=100.0, allow_nan=False)
weight = st.floats(min_value=0.05, max_value=20.0)


@st.composite
def rational(draw: Any, dim: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """Control points (degree 1 to 5) and positive weights."""
    n = draw(st.integers(2, 6))
    pts = draw(st.lists(st.tuples(*[coord] * dim), min_size=n, max_size=n))
    return np.array(pts), np.array(draw(st.lists(weight, min_size=n, max_size=n)))


def geomdl_curve(P: np.ndarray, w: np.ndarray, knots: list[float], degree: int) -> Any:
    g = GEOMDL_NURBS.Curve()
    g.degree = degree
    g.ctrlptsw = np.column_stack([P * w[:, None], w]).tolist()
    g.knotvector = knots
    return g


def scale(P: np.ndarray, w: np.ndarray) -> float:
    """A size for tolerances: rational derivatives grow with the weight ratio."""
    return max(1.0, float(np.abs(P).max())) * float(w.max() / w.min()) ** 2


@given(rational(), unit)
def test_points_and_derivatives_match_geomdl(data: Any, t: float) -> None:
    """Point, first and second derivative equal geomdl's NURBS with Bezier knots."""
    P, w = data
    p = len(P) - 1
    c = RationalBezier(P, w)
    ref = geomdl_curve(P, w, [0.0] * (p + 1) + [1.0] * (p + 1), p).derivatives(t, 2)
    tol = 1e-11 * scale(P, w)
    np.testing.assert_allclose(c(t), ref[0], atol=tol)
    np.testing.assert_allclose(c.velocity(t), ref[1], atol=10 * tol)
    np.testing.assert_allclose(c.acceleration(t), ref[2], atol=100 * tol)


@given(rational(), st.floats(0.1, 10.0), unit)
def test_scaling_every_weight_leaves_the_curve_unchanged(data: Any, k: float, t: float) -> None:
    """C(t) depends only on weight ratios."""
    P, w = data
    a, b = RationalBezier(P, w), RationalBezier(P, w * k)
    np.testing.assert_allclose(a(t), b(t), atol=1e-12 * scale(P, w))


def test_equal_weights_give_the_polynomial_bezier() -> None:
    """All weights 1: the CubicBezier itself (points, length, bbox, closest)."""
    pts = [(0, 0), (1, 3), (4, 3), (5, 0)]
    r, b = RationalBezier(pts, [1, 1, 1, 1]), CubicBezier(*pts)
    t = np.linspace(0, 1, 9)
    np.testing.assert_allclose(r(t), b(t), atol=1e-14)
    assert r.length == pytest.approx(b.length, rel=1e-13)
    np.testing.assert_allclose(r.bbox(), b.bbox(), atol=1e-14)
    assert r.closest((2.0, 5.0)) == pytest.approx(b.closest((2.0, 5.0)), abs=1e-12)


@pytest.mark.parametrize("theta", [0.1, 1.0, math.pi / 2, 2.5])
def test_quadratic_with_cosine_weight_is_an_exact_arc(theta: float) -> None:
    """Control triangle on angle θ with middle weight cos(θ/2): radius 1, length θ, κ = 1."""
    mid = 1.0 / math.cos(theta / 2)
    pts = [
        (1, 0),
        (mid * math.cos(theta / 2), mid * math.sin(theta / 2)),
        (math.cos(theta), math.sin(theta)),
    ]
    c = RationalBezier(pts, [1, math.cos(theta / 2), 1])
    t = np.linspace(0, 1, 33)
    np.testing.assert_allclose(np.hypot(*c(t).T), 1.0, rtol=1e-15, atol=2e-16)
    assert c.length == pytest.approx(theta, rel=1e-13)
    np.testing.assert_allclose(c.curvature(t), 1.0, rtol=1e-12)
    s = np.linspace(0, theta, 7)  # constant speed: the angle is the distance
    np.testing.assert_allclose(
        c.point_at_distance(s), np.column_stack([np.cos(s), np.sin(s)]), atol=1e-12
    )


@settings(max_examples=30, deadline=None)
@given(rational(), unit)
# a curve 1e-298 long: its squared speeds underflow (the batch path took them as 0)
@example((np.array([[0.0, 0.0], [0.0, 1.07971372e-298]]), np.array([1.0, 1.0])), 0.71875)
def test_scalar_and_batch_paths_agree(data: Any, t: float) -> None:
    """Every query gives the same answer on a float and on an array, to 1e-12."""
    P, w = data
    c = RationalBezier(P, w)
    arr = np.array([t])
    tol = 1e-12 * scale(P, w)
    for name in ("evaluate", "velocity", "acceleration", "tangent"):
        np.testing.assert_allclose(getattr(c, name)(arr)[0], getattr(c, name)(t), atol=tol * 100)
    L = c.length
    np.testing.assert_allclose(c.distance_at(arr)[0], c.distance_at(t), rtol=1e-12, atol=1e-12 * L)
    s = t * L
    if 1e-9 * scale(P, w) < L:  # (on a curve that is a point, every t is at every distance)
        np.testing.assert_allclose(
            c.t_at_distance(np.array([s]))[0], c.t_at_distance(s), atol=1e-9
        )
    np.testing.assert_allclose(
        c.point_at_distance(np.array([s]))[0], c.point_at_distance(s), atol=1e-9 * max(L, 1.0)
    )


@settings(max_examples=30, deadline=None)
@given(rational(), unit)
def test_t_at_distance_inverts_distance_at(data: Any, frac: float) -> None:
    """distance_at(t_at_distance(s)) = s to 1e-12 of the length (or of the coordinates'
    size, for a curve that is a point: its length is then rounding noise of that size)."""
    P, w = data
    c = RationalBezier(P, w)
    s = frac * c.length
    scale = max(c.length, float(np.abs(P).max()), 1e-300)
    assert abs(c.distance_at(c.t_at_distance(s)) - s) <= 1e-12 * scale


@settings(max_examples=30, deadline=None)
@given(rational(), st.tuples(coord, coord))
def test_closest_and_bbox_match_dense_sampling(data: Any, q: Any) -> None:
    """closest is no farther than any of 4001 samples; the bbox holds them and is touched."""
    P, w = data
    c = RationalBezier(P, w)
    pts = c(np.linspace(0.0, 1.0, 4001))
    t = c.closest(q)
    best = float(np.hypot(*(pts - q).T).min())
    assert math.dist(c(t), q) <= best + 1e-9 * scale(P, w)
    lo, hi = c.bbox()
    slack = 1e-9 * scale(P, w)
    assert (pts >= np.array(lo) - slack).all() and (pts <= np.array(hi) + slack).all()
    np.testing.assert_allclose(pts.min(axis=0), lo, atol=1e-3 * scale(P, w))


def test_scalar_path_makes_no_numpy_call() -> None:
    """evaluate, velocity and tangent on a float stay in pure Python."""
    c = RationalBezier([(0, 0), (1, 2), (2, 0)], [1, 3, 1])
    assert numpy_calls(lambda: (c(0.3), c.velocity(0.3), c.tangent(0.7), c(1.0))) == []


def test_ends_are_exact() -> None:
    """t = 0 and t = 1 give the first and last control point to the bit."""
    c = RationalBezier([(0.1, 0.2), (1, 2), (2.3, 0.7)], [0.3, 3, 0.7])
    assert c(0.0) == (0.1, 0.2) and c(1.0) == (2.3, 0.7)
    assert c.point_at_distance(c.length) == (2.3, 0.7)


@pytest.mark.parametrize(
    ("args", "error", "match"),
    [
        (([(0, 0)], [1]), ValueError, r"points needs at least 2 points, got 1"),
        (([(0, 0), (1, 1)], [1, 0]), ValueError, r"weights must be > 0, got weights\[1\] = 0.0"),
        (([(0, 0), (1, 1)], [1, -2]), ValueError, r"weights must be > 0, got weights\[1\] = -2"),
        (([(0, 0), (1, 1)], [1, math.nan]), ValueError, r"weights must be finite, got nan"),
        (([(0, 0), (1, 1)], [1]), ValueError, r"weights needs one value per control point: 2"),
        (([(0, 0), (1, 1)], 1.0), ValueError, r"weights must be a 1-D sequence of 2 numbers"),
        (([(0, 0), (1, math.inf)], [1, 1]), ValueError, r"points\[1\] must be finite"),
        (([(0, 0), (1, 1, 1)], [1, 1]), ValueError, r"points mixes dimensions"),
    ],
)
def test_bad_construction_is_refused_with_the_argument_named(
    args: tuple[Any, ...], error: type[Exception], match: str
) -> None:
    """Every bad argument raises naming itself."""
    with pytest.raises(error, match=match):
        RationalBezier(*args)


def test_bad_queries_are_refused_with_the_argument_named() -> None:
    """Out-of-range t and s, NaN, wrong point dimension, bad sample arguments."""
    c = RationalBezier([(0, 0), (1, 2), (2, 0)], [1, 2, 1])
    with pytest.raises(ValueError, match=r"t must be in \[0, 1\], got 1.5"):
        c(1.5)
    with pytest.raises(ValueError, match=r"t must be in \[0, 1\], got -0.5"):
        c.velocity(np.array([0.2, -0.5]))
    with pytest.raises(ValueError, match=r"t must be finite, got nan"):
        c(math.nan)
    with pytest.raises(TypeError, match=r"t must be a real number"):
        c("0.5")
    with pytest.raises(ValueError, match=r"s must be in \[0, length="):
        c.point_at_distance(c.length * 2)
    with pytest.raises(ValueError, match=r"point must have 2 coordinates, got 3"):
        c.closest((1, 2, 3))
    with pytest.raises(ValueError, match=r"n must be an integer >= 2, got 1"):
        c.sample(1)
    with pytest.raises(ValueError, match=r"by must be 'distance' or 't', got 'tt'"):
        c.sample(4, by="tt")
    np.testing.assert_allclose(c.sample(3, by="t"), [c(0.0), c(0.5), c(1.0)])
