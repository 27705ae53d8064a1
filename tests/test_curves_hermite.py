"""CubicHermite and HermiteSpline: basis, Bezier round trips, subclass hooks, scipy reference."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import CubicHermiteSpline

from tests.strategies import far_points, unit
from tweenlib.curves import CubicBezier, CubicHermite, HermiteSpline

small = st.floats(min_value=-100.0, max_value=100.0, allow_nan=False)
pt2 = st.tuples(small, small)


def rel(scale: Any) -> float:
    return 1e-12 * max(1.0, float(np.max(np.abs(np.asarray(scale)))))


@st.composite
def hermite_data(draw: Any, min_n: int = 2) -> tuple[list[Any], list[Any]]:
    n = draw(st.integers(min_n, 7))
    return draw(st.lists(pt2, min_size=n, max_size=n)), draw(st.lists(pt2, min_size=n, max_size=n))


@given(pt2, pt2, pt2, pt2)
def test_hermite_ends_and_velocities(a: Any, u: Any, d: Any, v: Any) -> None:
    """P(0) = A and P(1) = D exactly; P'(0) = U and P'(1) = V (not −V: the slide's slip)."""
    h = CubicHermite(a, u, d, v)
    assert h(0.0) == tuple(map(float, a)) and h(1.0) == tuple(map(float, d))
    np.testing.assert_allclose(h.velocity(0.0), u, atol=rel([a, u, d, v]))
    np.testing.assert_allclose(h.velocity(1.0), v, atol=rel([a, u, d, v]) * 10)


@given(pt2, pt2, pt2, pt2, unit)
def test_hermite_power_form_matches_basis(a: Any, u: Any, d: Any, v: Any, t: float) -> None:
    """The power-basis evaluation equals s²(1+2t)A + t²(1+2s)D + s²tU − st²V."""
    h = CubicHermite(a, u, d, v)
    np.testing.assert_allclose(h(t), h.basis(t), atol=rel([a, u, d, v]) * 10)


@given(pt2, pt2, pt2, pt2, unit)
def test_hermite_bezier_round_trip(a: Any, u: Any, d: Any, v: Any, t: float) -> None:
    """to_bezier then to_hermite gives the same A, U, D, V and the same curve."""
    h = CubicHermite(a, u, d, v)
    b = h.to_bezier()
    back = b.to_hermite()
    tol = rel([a, u, d, v]) * 10
    assert back.a == h.a and back.d == h.d
    np.testing.assert_allclose(back.u, h.u, atol=tol)
    np.testing.assert_allclose(back.v, h.v, atol=tol)
    np.testing.assert_allclose(b(t), h(t), atol=tol)


def test_hermite_bezier_round_trip_is_bit_exact_on_dyadic_values() -> None:
    """With values whose thirds are exact in binary the round trip is exact to the bit."""
    h = CubicHermite((0.0, 1.0), (3.0, -6.0), (2.0, 4.0), (1.5, 0.75))
    back = h.to_bezier().to_hermite()
    assert (back.a, back.u, back.d, back.v) == (h.a, h.u, h.d, h.v)
    bz = CubicBezier((0, 0), (1, 2), (3, 3), (4, 0))
    assert np.array_equal(bz.to_hermite().to_bezier().points, bz.points)


def test_hermite_split_halves() -> None:
    """left(w) = P(t w) and right(w) = P(t + (1 − t) w)."""
    h = CubicHermite((0, 0), (3, 1), (2, 2), (-1, 4))
    left, right = h.split(0.3)
    for w in (0.0, 0.25, 0.7, 1.0):
        np.testing.assert_allclose(left(w), h(0.3 * w), atol=1e-14)
        np.testing.assert_allclose(right(w), h(0.3 + 0.7 * w), atol=1e-14)


def test_hermite_rejects_mixed_dimensions_and_nan() -> None:
    """Bad input is named."""
    with pytest.raises(ValueError, match=r"d has 3 coordinates but a has 2"):
        CubicHermite((0, 0), (1, 0), (1, 1, 1), (0, 1))
    with pytest.raises(ValueError, match=r"u must be finite, got nan"):
        CubicHermite((0, 0), (math.nan, 0), (1, 1), (0, 1))


@given(hermite_data())
def test_spline_passes_through_points_exactly(data: Any) -> None:
    """spline(i) is points[i] to the bit, and the velocity there is velocities[i]."""
    pts, vel = data
    s = HermiteSpline(pts, vel)
    for i, p in enumerate(pts):
        assert s(float(i)) == tuple(map(float, p))
        np.testing.assert_allclose(s.velocity(float(i)), vel[i], atol=rel([pts, vel]) * 10)


@given(hermite_data())
def test_spline_is_c1_at_every_join(data: Any) -> None:
    """continuity() reports at least C1 at every join of a HermiteSpline."""
    pts, vel = data
    assert all(c >= 1 for c in HermiteSpline(pts, vel).continuity())


@given(hermite_data(), st.lists(st.floats(0.0, 1.0), min_size=1, max_size=20))
def test_spline_scalar_equals_batch(data: Any, fr: list[float]) -> None:
    """The pure-Python and the numpy path agree to 1e-12 for value and derivatives."""
    pts, vel = data
    s = HermiteSpline(pts, vel)
    t = np.array(fr) * s.n_segments
    for name in ("spline", "velocity", "acceleration", "tangent", "curvature"):
        batch = getattr(s, name)(t)
        scalar = np.array([getattr(s, name)(float(x)) for x in t])
        np.testing.assert_allclose(batch, scalar, rtol=1e-12, atol=rel([pts, vel]))


def test_matches_scipy_cubic_hermite_on_non_uniform_points() -> None:
    """Reference: scipy CubicHermiteSpline on x = 0..n-1 with the same dy/dx."""
    rng = np.random.default_rng(3)
    pts = np.cumsum(rng.normal(size=(9, 2)) * [3.0, 0.2], axis=0)
    vel = rng.normal(size=(9, 2)) * 2
    ours = HermiteSpline(pts, vel)
    ref = CubicHermiteSpline(np.arange(9.0), pts, vel)
    t = np.linspace(0, 8, 301)
    np.testing.assert_allclose(ours(t), ref(t), rtol=0, atol=1e-13)
    np.testing.assert_allclose(ours.velocity(t), ref(t, 1), atol=1e-12)
    np.testing.assert_allclose(ours.acceleration(t), ref(t, 2), atol=1e-11)


@given(far_points(10))
def test_far_from_the_origin_derivatives_keep_the_precision(far: Any) -> None:
    """At offsets up to 1e9, points and derivatives match scipy's CubicHermiteSpline on the
    shifted points to 1e-12 of the size (1e-6..1e6); velocities are not offset."""
    pts, vel = far.absolute[:5], far.shifted[5:]
    ours = HermiteSpline(pts, vel)
    ref = CubicHermiteSpline(np.arange(5.0), far.shifted[:5], vel)
    t = np.linspace(0.0, 4.0, 21)
    assert np.abs(ours(t) - far.offset - ref(t)).max() <= far.position_tol()
    assert np.abs(ours.velocity(t) - ref(t, 1)).max() <= 1e-11 * far.size
    assert np.abs(ours.acceleration(t) - ref(t, 2)).max() <= 1e-11 * far.size


def test_pinned_reference_value() -> None:
    """A value computed by hand from the basis (exact rationals), pinned to 14 digits."""
    s = HermiteSpline([(0, 0), (1, 2), (4, 3)], [(1, 1), (2, 0), (0, -1)])
    # segment 1 at t = 1/3: s²(1+2t)A + t²(1+2s)D + s²tU − st²V with A=(1,2), D=(4,3), U=(2,0),
    # V=(0,-1): x = 20/27 + 7/27·4 + 8/27 = 56/27, y = 40/27 + 21/27 + 2/27 = 63/27.
    x, y = s(1.0 + 1.0 / 3.0)
    assert x == pytest.approx(56 / 27, rel=1e-14)
    assert y == pytest.approx(63 / 27, rel=1e-14)


def test_closed_spline_wraps() -> None:
    """Closed: n segments, spline_t wraps modulo n, the last segment returns to points[0]."""
    pts = [(0, 0), (2, 0), (2, 2), (0, 2)]
    vel = [(1, -1), (1, 1), (-1, 1), (-1, -1)]
    s = HermiteSpline(pts, vel, closed=True)
    assert s.n_segments == 4 and s(4.0) == (0.0, 0.0)
    np.testing.assert_allclose(s(5.25), s(1.25), atol=1e-15)
    np.testing.assert_allclose(s(-0.75), s(3.25), atol=1e-15)
    assert all(c >= 1 for c in s.continuity()) and len(s.continuity()) == 4
    np.testing.assert_allclose(s(np.array([5.25, -0.75])), [s(1.25), s(3.25)], atol=1e-15)


def test_from_tangents_separate_velocities() -> None:
    """from_tangents: segment i leaves with outgoing[i] and arrives with incoming[i+1]."""
    pts = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
    out = np.array([[1.0, 0.0], [1.0, 2.0], [5.0, 5.0]])
    inc = np.array([[9.0, 9.0], [0.0, 1.0], [1.0, -1.0]])
    s = HermiteSpline.from_tangents(pts, out, inc)
    assert isinstance(s, HermiteSpline) and s.n_segments == 2
    np.testing.assert_allclose(s.velocity(0.0), out[0])
    np.testing.assert_allclose(s.velocity(0.999999999999), inc[1], atol=1e-9)
    np.testing.assert_allclose(s.velocity(1.0), out[1])
    np.testing.assert_allclose(s.velocity(2.0), inc[2], atol=1e-14)
    assert s.continuity() == [0]  # different velocities across the knot: C0 only
    seg = s.segments[1]
    assert isinstance(seg, CubicHermite) and seg.u == (1.0, 2.0) and seg.v == (1.0, -1.0)
    closed = HermiteSpline.from_tangents(pts, out, inc, closed=True)
    np.testing.assert_allclose(closed.velocity(2.999999999999), inc[0], atol=1e-9)


def test_from_tangents_names_a_bad_argument_and_gives_a_hermite_spline() -> None:
    """A velocity array of the wrong shape is named; a subclass's call gives a HermiteSpline
    (its own state would be missing); the two velocities need no constructor arguments."""
    pts = [(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)]
    with pytest.raises(ValueError, match=r"outgoing must have one 2-D vector per point"):
        HermiteSpline.from_tangents(pts, [(1.0, 0.0)] * 2, [(1.0, 0.0)] * 3)
    with pytest.raises(ValueError, match=r"incoming must have one 2-D vector per point"):
        HermiteSpline.from_tangents(pts, [(1.0, 0.0)] * 3, [(1.0, 0.0, 0.0)] * 3)
    s = _Doubled.from_tangents(pts, [(1.0, 0.0)] * 3, [(0.0, 1.0)] * 3)
    assert type(s) is HermiteSpline and s(2.0) == (2.0, 0.0)
    with pytest.raises(TypeError, match="separate outgoing and incoming"):
        s.constructor_args()


class _Doubled(HermiteSpline):
    """A subclass as the cardinal types use the hook: compute velocities, then _init_hermite."""

    __slots__ = ()

    def __init__(self, points: Any) -> None:
        pts = np.asarray(points, dtype=float)
        vel = np.gradient(pts, axis=0) * 2.0
        self._init_hermite(pts, vel, vel, False)


def test_hook_init_hermite_gives_the_whole_api_to_subclasses() -> None:
    """A subclass gets evaluation, arc length, closest, segments and sampling for free."""
    s = _Doubled([(0, 0), (1, 0), (2, 1), (3, 1)])
    assert s(2.0) == (2.0, 1.0) and s.n_segments == 3
    assert s.length > 3.0 and s.point_at_distance(s.length) == (3.0, 1.0)
    t, d = s.closest((2.0, 1.0))
    assert t == pytest.approx(2.0, abs=1e-9) and d == pytest.approx(0.0, abs=1e-9)
    assert s.sample(5, by="t").shape == (5, 2) and len(s.segments) == 3
    assert s.to_bezier()(1.5) == pytest.approx(s(1.5), abs=1e-14)


def test_spline_bad_input_is_named() -> None:
    """Too few points, wrong velocity count, NaN, out-of-range spline_t: ValueError."""
    with pytest.raises(ValueError, match=r"points needs at least 2 points, got 1"):
        HermiteSpline([(0, 0)], [(1, 0)])
    with pytest.raises(ValueError, match=r"velocities must have one 2-D vector per point"):
        HermiteSpline([(0, 0), (1, 1)], [(1, 0)])
    with pytest.raises(ValueError, match=r"points\[1\] must be finite, got inf"):
        HermiteSpline([(0, 0), (1, math.inf)], [(1, 0), (1, 0)])
    s = HermiteSpline([(0, 0), (1, 1)], [(1, 0), (1, 0)])
    with pytest.raises(ValueError, match=r"spline_t must be in \[0, 1\], got 1.5"):
        s(1.5)
    with pytest.raises(ValueError, match=r"spline_t must be in \[0, 1\], got -0.1"):
        s(np.array([0.5, -0.1]))
    with pytest.raises(ValueError, match=r"spline_t must be finite, got nan"):
        s(math.nan)
    assert s(1.0 + 1e-10) == (1.0, 1.0) and s(-1e-10) == (0.0, 0.0)  # dust is snapped


@given(hermite_data(), st.booleans())
def test_to_bezier_is_the_same_c1_spline(data: Any, closed: bool) -> None:
    """to_bezier() gives a BezierSpline with the same points and at least C1 joins."""
    pts, vel = data
    s = HermiteSpline(pts, vel, closed=closed)
    b = s.to_bezier()
    t = np.linspace(0, s.n_segments, 23)
    np.testing.assert_allclose(b(t), s(t), atol=rel([pts, vel]) * 10)
    np.testing.assert_array_equal(b.knots, s.knots)
    assert b.closed == closed and all(c >= 1 for c in b.continuity(rtol=1e-8))
