"""NURBS: geomdl oracle on random curves, exact circles and arcs, knot view, bad input."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from geomdl import NURBS as GEOMDL_NURBS
from hypothesis import given, settings
from hypothesis import strategies as st

from tweenlib.curves import NURBS

coord = st.floats(min_value=-100.0, max_value=100.0, allow_nan=False)
weight = st.floats(min_value=0.1, max_value=10.0)


@st.composite
def nurbs_data(draw: Any) -> tuple[np.ndarray, np.ndarray, int, np.ndarray]:
    """Points, weights, degree and a clamped knot vector on [0, 1] with random interior knots."""
    p = draw(st.integers(1, 4))
    n = draw(st.integers(p + 1, p + 6))
    pts = np.array(draw(st.lists(st.tuples(coord, coord, coord), min_size=n, max_size=n)))
    w = np.array(draw(st.lists(weight, min_size=n, max_size=n)))
    inner = sorted(draw(st.lists(st.floats(0.05, 0.95), min_size=n - p - 1, max_size=n - p - 1)))
    inner = np.round(inner, 2)  # repeated interior knots happen (up to the degree)
    _, counts = np.unique(inner, return_counts=True)
    if counts.size and counts.max() > p:
        inner = np.linspace(0.1, 0.9, n - p - 1)
    return pts, w, p, np.concatenate([[0.0] * (p + 1), inner, [1.0] * (p + 1)])


@settings(max_examples=40, deadline=None)
@given(nurbs_data(), st.floats(0.0, 1.0))
def test_points_and_derivatives_match_geomdl(data: Any, x: float) -> None:
    """C(x), C'(x) and C''(x) by knot parameter equal geomdl's (3-D, degrees 1 to 4)."""
    P, w, p, kv = data
    c = NURBS(P, w, p, kv)
    g = GEOMDL_NURBS.Curve()
    g.degree = p
    g.ctrlptsw = np.column_stack([P * w[:, None], w]).tolist()
    g.knotvector = kv.tolist()
    ref = g.derivatives(x, 2)
    s = c.spline_param(x)
    i = min(int(s), c.n_segments - 1)
    width = c.knot_param(float(i + 1)) - c.knot_param(float(i))
    size = max(1.0, float(np.abs(P).max())) * float(w.max() / w.min()) ** 2
    np.testing.assert_allclose(c(s), ref[0], atol=1e-11 * size)
    np.testing.assert_allclose(np.array(c.velocity(s)) / width, ref[1], atol=1e-9 * size / width)
    np.testing.assert_allclose(
        np.array(c.acceleration(s)) / width**2, ref[2], atol=1e-7 * size / width**2
    )


@pytest.mark.parametrize(
    ("center", "r"), [((0.0, 0.0), 1.0), ((3.0, -2.0), 1e-3), ((1e4, 5e3), 250.0)]
)
def test_circle_is_exact(center: tuple[float, float], r: float) -> None:
    """Every point at distance r; length 2πr; curvature 1/r; bbox the square; closest exact."""
    c = NURBS.circle(center, r)
    s = np.linspace(0.0, 4.0, 401)
    pts = c(s)
    # 1e-12 of the radius: the power basis holds absolute coordinates (|center|·ε each)
    np.testing.assert_allclose(np.hypot(*(pts - center).T), r, rtol=1e-12)
    assert c.length == pytest.approx(2 * math.pi * r, rel=1e-13)
    np.testing.assert_allclose(c.curvature(s), 1.0 / r, rtol=1e-12)
    lo, hi = c.bbox()
    np.testing.assert_allclose(lo, np.array(center) - r, rtol=1e-15, atol=1e-15 * r)
    np.testing.assert_allclose(hi, np.array(center) + r, rtol=1e-15, atol=1e-15 * r)
    q = (center[0] + 3 * r, center[1] + 4 * r)
    spline_t, dist = c.closest(q)
    assert dist == pytest.approx(4 * r, rel=1e-12)
    np.testing.assert_allclose(c(spline_t), (center[0] + 0.6 * r, center[1] + 0.8 * r), rtol=1e-12)
    assert c(0.0) == (center[0] + r, center[1]) and c(4.0) == c(0.0)


@settings(max_examples=30, deadline=None)
@given(
    st.floats(-7.0, 7.0),
    st.floats(-2 * math.pi, 2 * math.pi).filter(lambda d: abs(d) > 1e-3),
    st.floats(0.1, 100.0),
)
def test_arc_is_exact(start: float, sweep: float, r: float) -> None:
    """Ends at the two angles, every point at distance r, length r·|sweep|, right direction."""
    a = NURBS.arc((1.0, 2.0), r, start, start + sweep)
    end = start + sweep
    np.testing.assert_allclose(
        a(0.0), (1 + r * math.cos(start), 2 + r * math.sin(start)), atol=1e-13 * r
    )
    np.testing.assert_allclose(
        a(float(a.n_segments)), (1 + r * math.cos(end), 2 + r * math.sin(end)), atol=1e-13 * r
    )
    s = np.linspace(0.0, a.n_segments, 101)
    np.testing.assert_allclose(np.hypot(*(a(s) - (1.0, 2.0)).T), r, rtol=1e-14)
    assert a.length == pytest.approx(r * abs(sweep), rel=1e-12)
    assert a.n_segments == max(1, math.ceil(abs(sweep) / (math.pi / 2) - 1e-12))
    v = np.array(a.velocity(0.0))  # counter-clockwise for a positive sweep
    radial = np.array(a(0.0)) - (1.0, 2.0)
    assert math.copysign(1.0, radial[0] * v[1] - radial[1] * v[0]) == math.copysign(1.0, sweep)
    mid = a.point_at_distance(a.length / 2)  # constant speed: half way is the middle angle
    np.testing.assert_allclose(
        mid,
        (1 + r * math.cos(start + sweep / 2), 2 + r * math.sin(start + sweep / 2)),
        atol=1e-10 * r,
    )


def test_knot_view_round_trips() -> None:
    """spline_param and knot_param invert each other; domain and knot_vector as given."""
    kv = [0, 0, 0, 0.3, 0.3, 0.7, 1, 1, 1]
    c = NURBS([(0, 0), (1, 2), (2, 1), (3, 3), (4, 0), (5, 1)], [1, 2, 0.5, 1, 3, 1], 2, kv)
    assert c.domain == (0.0, 1.0) and c.knot_vector.tolist() == kv
    x = np.linspace(0.0, 1.0, 11)
    np.testing.assert_allclose(c.knot_param(c.spline_param(x)), x, atol=1e-15)
    assert c.n_segments == 3
    assert c(0.0) == (0.0, 0.0) and c(3.0) == (5.0, 1.0)


def test_scalar_and_batch_paths_agree() -> None:
    """Floats and arrays agree to 1e-12 on a random NURBS (points, derivatives, distances)."""
    rng = np.random.default_rng(11)
    c = NURBS(rng.normal(size=(8, 2)), rng.uniform(0.2, 4, 8), 3, clamped=True)
    t = np.linspace(0.0, c.n_segments, 23)
    for name in ("evaluate", "velocity", "acceleration", "tangent", "curvature", "distance_at"):
        got = getattr(c, name)(t)
        np.testing.assert_allclose(
            got, [getattr(c, name)(float(x)) for x in t], rtol=1e-12, atol=1e-12
        )
    s = np.linspace(0.0, c.length, 17)
    np.testing.assert_allclose(
        c.t_at_distance(s), [c.t_at_distance(float(x)) for x in s], atol=1e-12
    )


def test_bad_input_is_refused_with_the_argument_named() -> None:
    """Weights, degree, knots, radius and sweep are checked and named."""
    pts = [(0, 0), (1, 1), (2, 0), (3, 1)]
    with pytest.raises(ValueError, match=r"weights must be > 0, got weights\[2\] = 0.0"):
        NURBS(pts, [1, 1, 0, 1])
    with pytest.raises(ValueError, match=r"weights needs one value per control point: 4, got 3"):
        NURBS(pts, [1, 1, 1])
    with pytest.raises(ValueError, match=r"control_points"):
        NURBS(pts, [1, 1, 1, 1], degree=5)
    with pytest.raises(ValueError, match=r"knots"):
        NURBS(pts, [1, 1, 1, 1], 2, knots=[0, 0, 0, 1, 0.5, 1, 1])
    with pytest.raises(ValueError, match=r"r must be > 0, got -1"):
        NURBS.circle((0, 0), -1)
    with pytest.raises(ValueError, match=r"center must have 2 coordinates, got 3"):
        NURBS.circle((0, 0, 0), 1)
    with pytest.raises(ValueError, match=r"end_angle − start_angle must be non-zero"):
        NURBS.arc((0, 0), 1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match=r"at most one full turn"):
        NURBS.arc((0, 0), 1.0, 0.0, 7.0)
    with pytest.raises(ValueError, match=r"start_angle must be finite"):
        NURBS.arc((0, 0), 1.0, math.nan, 1.0)
    with pytest.raises(ValueError, match=r"spline_t must be in \[0, 4\], got 4.5"):
        NURBS.circle((0, 0), 1.0)(4.5)
