"""Geometry: tight bounding boxes, closest points, curvature and tangents (incl. zero speed)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from tweenlib.curves import (
    Bezier,
    BezierSpline,
    CatmullRom,
    CubicBezier,
    CubicHermite,
    HermiteSpline,
)
from tweenlib.curves.geometry import curvature_scalar, roots_unit

small = st.floats(min_value=-50.0, max_value=50.0, allow_nan=False)


@given(st.integers(1, 7), st.data())
def test_bbox_is_tight_and_contains_the_curve(degree: int, data: Any) -> None:
    """Every sampled point is inside the box, and the box is no larger than the samples."""
    pts = data.draw(st.lists(st.tuples(small, small), min_size=degree + 1, max_size=degree + 1))
    c = Bezier(pts)
    lo, hi = c.bbox()
    dense = c(np.linspace(0, 1, 4001))
    slack = 1e-9 * max(1.0, float(np.abs(np.asarray(pts)).max()))
    assert np.all(dense >= np.array(lo) - slack) and np.all(dense <= np.array(hi) + slack)
    # tight: the box edges are reached (dense sampling comes within a small margin)
    span = max(1.0, float(np.ptp(np.asarray(pts), axis=0).max()))
    np.testing.assert_allclose(dense.min(axis=0), lo, atol=1e-4 * span)
    np.testing.assert_allclose(dense.max(axis=0), hi, atol=1e-4 * span)


def test_bbox_closed_form_values() -> None:
    """Quadratic apex and a cubic's extremes from the exact derivative roots."""
    lo, hi = CubicBezier((0, 0), (0, 3), (3, 3), (3, 0)).bbox()
    assert lo == (0.0, 0.0) and hi == pytest.approx((3.0, 2.25), abs=1e-15)
    s = BezierSpline([(0, 0), (1, 2), (2, 0), (3, -2), (4, 0)], degree=2)
    lo, hi = s.bbox()
    assert lo == pytest.approx((0.0, -1.0), abs=1e-15) and hi == pytest.approx((4.0, 1.0))


def test_roots_unit_closed_forms_and_companion() -> None:
    """Linear, quadratic, cubic (closed form) and quintic (companion) roots in [0, 1]."""
    assert roots_unit([-0.5, 1.0]) == [0.5]
    assert roots_unit([0.06, -0.5, 1.0]) == pytest.approx([0.2, 0.3], abs=1e-15)
    cubic = np.polynomial.polynomial.polyfromroots([0.1, 0.5, 0.9])
    assert roots_unit(cubic.tolist()) == pytest.approx([0.1, 0.5, 0.9], abs=1e-14)
    one_real = np.polynomial.polynomial.polymul([0.25, 0, 1], [-0.7, 1])  # (u² + 1/4)(u − 0.7)
    assert roots_unit(one_real.tolist()) == pytest.approx([0.7], abs=1e-14)
    quintic = np.polynomial.polynomial.polyfromroots([0.05, 0.2, 0.45, 1.5, -2.0])
    assert roots_unit(quintic.tolist()) == pytest.approx([0.05, 0.2, 0.45], abs=1e-12)
    assert roots_unit([1.0, 0.0, 1.0]) == []


@given(st.lists(st.tuples(small, small), min_size=4, max_size=4), st.tuples(small, small))
def test_closest_beats_dense_sampling(pts: list[Any], q: Any) -> None:
    """The exact closest point is at least as close as any of 2001 samples."""
    c = CubicBezier(*pts)
    t = c.closest(q)
    assert 0.0 <= t <= 1.0
    d = math.dist(c(t), q)
    dense = np.linalg.norm(c(np.linspace(0, 1, 2001)) - np.asarray(q), axis=1).min()
    assert d <= dense + 1e-9 * max(1.0, float(np.abs(np.asarray(pts)).max()))


def test_spline_closest_returns_parameter_and_distance() -> None:
    """closest(point) -> (spline_t, distance) on a spline; on a knot it finds the knot."""
    s = HermiteSpline([(0, 0), (2, 0), (4, 1)], [(1, 0), (1, 0), (1, 1)])
    t, d = s.closest((2.0, 0.0))
    assert t == pytest.approx(1.0, abs=1e-9) and d == pytest.approx(0.0, abs=1e-12)
    t, d = s.closest((1.0, 5.0))
    assert d == pytest.approx(math.dist(s(t), (1.0, 5.0)), rel=1e-12)
    with pytest.raises(ValueError, match=r"point must have 2 coordinates, got 3"):
        s.closest((1, 2, 3))


def test_curvature_of_a_near_circle_and_its_sign() -> None:
    """κ = 1/r for a circle-like arc; positive counter-clockwise, negative clockwise."""
    k = 4 / 3 * math.tan(math.pi / 8)  # the standard quarter-circle Bezier handle
    ccw = CubicBezier((1, 0), (1, k), (k, 1), (0, 1))
    cw = CubicBezier((0, 1), (k, 1), (1, k), (1, 0))
    assert ccw.curvature(0.5) == pytest.approx(1.0, rel=1e-2)
    assert cw.curvature(0.5) == pytest.approx(-1.0, rel=1e-2)
    # closed form at t = 1/2: v = ¾(D + C − B − A), a = 3(A − B − C + D), all exact inputs
    A, B, C, D = (np.array(p) for p in ((1, 0), (1, k), (k, 1), (0, 1)))
    v, a = 0.75 * (D + C - B - A), 3 * (A - B - C + D)
    exact = (v[0] * a[1] - v[1] * a[0]) / math.hypot(*v) ** 3
    assert ccw.curvature(0.5) == pytest.approx(exact, rel=1e-14)
    assert ccw.curvature(0.0) == pytest.approx(
        curvature_scalar(ccw.velocity(0.0), ccw.acceleration(0.0))
    )


def test_curvature_nd_is_the_unsigned_2d_value() -> None:
    """Lifting a 2-D curve into 3-D keeps |κ| (Gram formula); 1-D curves have κ = 0."""
    pts = [(0, 0), (1, 3), (4, 2), (5, -1)]
    flat = CubicBezier(*pts)
    lifted = CubicBezier(*[(x, y, 0.0) for x, y in pts])
    tilted = CubicBezier(*[(x, y * 0.6, y * 0.8) for x, y in pts])  # rotated about the x axis
    for t in (0.0, 0.3, 0.8):
        assert lifted.curvature(t) == pytest.approx(abs(flat.curvature(t)), rel=1e-12)
        assert tilted.curvature(t) == pytest.approx(abs(flat.curvature(t)), rel=1e-12)
    assert Bezier([(0,), (3,), (1,)]).curvature(0.5) == 0.0


def test_tangent_is_unit_and_falls_back_at_zero_speed() -> None:
    """Unit tangents; at a stop the next derivative's direction (sign from the side)."""
    c = CubicBezier((0, 0), (1, 2), (3, 2), (4, 0))
    assert math.hypot(*c.tangent(0.3)) == pytest.approx(1.0, rel=1e-15)
    stop = CubicHermite((0, 0), (0, 0), (1, 1), (0, 0))  # zero velocity at both ends
    assert stop.tangent(0.0) == pytest.approx((math.sqrt(0.5), math.sqrt(0.5)))
    assert stop.tangent(1.0) == pytest.approx((math.sqrt(0.5), math.sqrt(0.5)))
    np.testing.assert_allclose(stop.tangent(np.array([0.0, 1.0])), [stop.tangent(0.0)] * 2)
    still = CubicHermite((1, 1), (0, 0), (1, 1), (0, 0))
    assert still.tangent(0.5) == (0.0, 0.0) and still.curvature(0.5) == 0.0


def test_tangent_keeps_its_direction_at_subnormal_speed() -> None:
    """A subnormal velocity still gives the right unit direction, scalar and batch alike."""
    c = Bezier([(1, 1), (1, 1), (0, 0)])
    r = math.sqrt(0.5)
    assert c.tangent(5e-324) == pytest.approx((-r, -r), rel=1e-15)
    np.testing.assert_allclose(c.tangent(np.array([5e-324])), [(-r, -r)], rtol=1e-15)


def test_curvature_survives_tiny_speeds() -> None:
    """No underflow: v = 1e-110, a = 1e-110 (|v|³ = 1e-330 is below the float range)."""
    v, a = (1e-110, 0.0), (0.0, 1e-110)  # κ = |v × a| / |v|³ = 1e-220 / 1e-330 = 1e110
    assert curvature_scalar(v, a) == pytest.approx(1e110, rel=1e-14)
    from tweenlib.curves.geometry import curvature_batch

    assert curvature_batch(np.array([v]), np.array([a]))[0] == pytest.approx(1e110, rel=1e-14)
    assert curvature_scalar((0.0, 0.0), (1.0, 0.0)) == 0.0


def test_pruned_closest_equals_the_exhaustive_search() -> None:
    """The pruned, certified search agrees with all real roots of (P − q)·P' per segment."""
    from tweenlib.curves.geometry import closest_segments

    rng = np.random.default_rng(11)
    s = HermiteSpline(np.cumsum(rng.normal(size=(40, 2)), axis=0), rng.normal(size=(40, 2)))
    coef, ends = s.coefficients, s.knots[1:]  # (open) each segment ends on the next knot
    for q in rng.normal(size=(25, 2)) * 4:
        full = closest_segments(coef, ends, q)
        t, d = s.closest(q)
        assert d == pytest.approx(full[2], rel=1e-12, abs=1e-12)
        assert t == pytest.approx(full[0] + full[1], abs=1e-9)


def test_many_scalar_queries_agree_with_the_exhaustive_search() -> None:
    """A curve asked many times switches its scalar search to a grid of candidate pieces
    (after a few tens of queries): it still agrees with all real roots of (P − q)·P' per
    segment and with the batch path, for queries near, on and far from the curve; the batch
    path then takes its candidates from the grid too (from the segments outside it)."""
    from tweenlib.curves.geometry import closest_segments

    rng = np.random.default_rng(12)
    P = np.cumsum(rng.normal(size=(30, 2)) * 5.0, axis=0)
    s = CatmullRom(P)
    coef = s.coefficients
    ends = np.vstack([coef[1:, 0], s.knots[-1:]])  # each segment's end: the next start
    lo, hi = P.min(axis=0) - 60.0, P.max(axis=0) + 60.0
    Q = np.vstack([rng.uniform(lo, hi, size=(150, 2)), P[::3], s(np.linspace(0, 29, 40))])
    ts, ds = s.closest(Q)
    for q, tb, db in zip(Q, ts, ds, strict=True):
        t, d = s.closest(tuple(q))
        full = closest_segments(coef, ends, q)
        assert d == pytest.approx(full[2], rel=1e-12, abs=1e-12)
        assert abs(db - d) <= 1e-12 * s.length
        assert math.dist(s(float(tb)), s(t)) <= 1e-9 * s.length
    ts_grid, ds_grid = s.closest(Q)
    assert np.abs(ds_grid - ds).max() <= 1e-12 * s.length
    assert np.linalg.norm(s(ts_grid) - s(ts), axis=1).max() <= 1e-9 * s.length


@settings(max_examples=12, deadline=None)
@given(
    st.integers(0, 2**32 - 1),
    st.sampled_from([(0.0, 1.0), (1e6, 1e3), (-1e4, 1e-3), (3.0, 1e-6), (0.0, 1e-150)]),
)
def test_grid_cells_list_every_piece_that_can_be_nearest(seed: int, place: Any) -> None:
    """Once a curve has answered enough scalar queries to build its grid of candidate
    pieces (cells pruned by the farthest distance to a curve point), both paths still agree
    with all real roots of (P − q)·P' per segment, near, on and far from the curve, at
    offsets and sizes where the cells' rounding matters."""
    from tweenlib.curves import CatmullRom
    from tweenlib.curves.geometry import closest_segments

    offset, size = place
    rng = np.random.default_rng(seed)
    P = offset + size * np.cumsum(rng.normal(size=(12, 2)), axis=0)
    s = CatmullRom(P)
    coef = s.coefficients
    ends = np.vstack([coef[1:, 0], s.knots[-1:]])  # each segment's end: the next start
    lo, hi = P.min(axis=0), P.max(axis=0)
    span = hi - lo
    for q in rng.uniform(lo - span, hi + span, size=(70, 2)):  # builds the grid
        s.closest(tuple(q))
    on = s(rng.uniform(0.0, 11.0, size=10))
    Q = np.vstack([rng.uniform(lo - span, hi + span, size=(30, 2)), on, on + 1e-3 * span])
    ts, ds = s.closest(Q)
    tol = 1e-9 * s.length + 1e-15 * abs(offset)
    for q, tb, db in zip(Q, ts, ds, strict=True):
        t, d = s.closest(tuple(q))
        full = closest_segments(coef, ends, q)
        assert abs(d - full[2]) <= tol
        assert abs(db - d) <= 1e-12 * s.length + 4.0 * math.ulp(d)
        assert math.dist(s(float(tb)), s(t)) <= tol  # the same point


def test_closest_batch_on_a_curve_whose_squares_underflow() -> None:
    """A curve ~1e-160 long (its squared sizes subnormal, its capsules' widths rounded
    away) still gives every query of a batch a piece, as the scalar path does."""
    c = CubicBezier((0.0, 0.0), (0.0, 1e-161), (0.0, 2e-161), (0.0, 3.5e-161))
    Q = np.array([(0.0, 0.0), (0.0, 3.5e-161), (1e-161, 1e-161), (0.0, 1.0)])
    with np.errstate(all="ignore"):
        ts = c.closest(Q)
    assert ts[1] == 1.0  # (from (0, 1) every point is at 1.0 to rounding: a tie)
    scale = 1e-100  # subnormal squares: the search rounds absolutely (as above)
    for q, tb in zip(Q, ts, strict=True):
        assert math.dist(c(float(tb)), c(c.closest(tuple(q)))) <= 1e-9 * scale


def test_bbox_survives_extreme_coefficient_ranges() -> None:
    """Tiny and zero coordinates mixed with unit ones do not break the cubic formula."""
    c = Bezier([(4.626837623663364e-168, 0.0), (0, 0), (0, 0), (0, 0), (1, 0)])
    lo, hi = c.bbox()  # x = s⁴·x0 + t⁴ has its minimum x0·(1 − O(x0^(1/3))) near t = 0
    assert lo[0] == pytest.approx(4.626837623663364e-168, rel=1e-12) and lo[1] == 0.0
    assert hi == (1.0, 0.0)
    assert roots_unit([0.0, 0.0, 0.0, 1.0]) == [0.0]  # a triple root at 0


def _brute_force(spline: Any, q: Any, per_segment: int = 4000) -> float:
    """Distance from ``q`` to ``spline`` by dense sampling, then a bounded scalar
    minimisation (scipy) around the best sample (the oracle)."""
    from scipy.optimize import minimize_scalar

    n = getattr(spline, "n_segments", 1)
    t = np.linspace(0.0, float(n), n * per_segment + 1)
    d = np.linalg.norm(spline(t) - np.asarray(q), axis=1)
    k = int(np.argmin(d))

    def f2(x: float) -> float:  # the squared distance: smooth at 0, where Brent converges
        return math.dist(spline(min(max(float(x), 0.0), float(n))), q) ** 2

    # Brent with a tolerance far below bounded's (that one stops at sqrt(eps)·|t|)
    step = t[1] - t[0]
    try:
        res = minimize_scalar(
            f2,
            bracket=(t[k] - step, t[k], t[k] + step),
            method="brent",
            tol=1e-15,
            options={"maxiter": 200},
        )
    except ValueError:  # no bracket (a flat stretch): the samples are the oracle there
        return float(d[k])
    return min(float(d[k]), math.sqrt(float(res.fun)))


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.tuples(small, small), min_size=3, max_size=9),
    st.lists(st.tuples(st.floats(-150, 150), st.floats(-150, 150)), min_size=1, max_size=4),
    st.sampled_from(["catmull", "bspline", "bezier"]),
)
# A curve that is one point: the distance is |q| to the last ulp, and the oracle's rounding
# (numpy's norm, 0.66 ulp off here) differs from ours (math.dist, 0.34 ulp) by one ulp.
@example([(0.0, 0.0)] * 3, [(108.0, 69.49053442720333)], "catmull")
# A curve 1e-38 long seen from 1 away: every point ties at f = 1.0, and the batch path took
# a concave piece's start on a tie where the scalar path takes the segment end u = 1.
@example([(0.0, 0.0), (1.1754943508222875e-38, 0.0), (0.0, 0.0), (0.0, 0.0)], [(1.0, 0.0)],
         "bspline")  # fmt: skip
def test_closest_matches_a_dense_brute_force_search(
    pts: list[Any], qs: list[Any], kind: str
) -> None:
    """Scalar and batch closest agree with a dense brute-force search to 1e-9 of the length,
    on Catmull-Rom, B-spline and Bezier splines, and with each other."""
    from tweenlib.curves import BezierSpline, BSpline, CatmullRom

    if kind == "catmull":
        s = CatmullRom(pts)
    elif kind == "bspline":
        s = BSpline(pts, degree=min(3, len(pts) - 1), clamped=True)
    else:
        s = BezierSpline(pts[: 1 + 2 * ((len(pts) - 1) // 2)], degree=2)
    scale = max(s.length, 1e-100)  # subnormal coordinates round absolutely
    ts, ds = s.closest(np.array(qs, dtype=float))
    for q, tb, db in zip(qs, ts, ds, strict=True):
        t, d = s.closest(q)
        # a computed distance rounds relative to itself, whatever the curve's length (a
        # curve that is one point has length 0): a few of its ulps on top of the search's
        rounding = 4.0 * math.ulp(d)
        assert d == pytest.approx(math.dist(s(t), q), rel=1e-12, abs=1e-12 * scale)
        # never farther than the brute force (an upper bound; ours is a curve point too)
        assert d <= _brute_force(s, q) + 1e-9 * scale + rounding
        assert abs(db - d) <= 1e-12 * scale + rounding
        # the same point (a segment that stays at one point has no preferred t on it)
        assert math.dist(s(float(tb)), s(t)) <= 1e-9 * scale


@pytest.mark.parametrize("beyond", [0.5, 2.0, 30.0])
def test_closest_finds_a_cusp_to_the_last_digits(beyond: float) -> None:
    """At a cusp (P' = 0 at t = 1/2, pointing down) a query beyond its tip finds t = 1/2 to
    1e-12, not to eps^(1/3); the batch path too."""
    c = CubicBezier((0, 0), (1, 1), (0, 1), (1, 0))  # a cusp at t = 1/2, tip at (0.5, 0.75)
    assert c.velocity(0.5) == pytest.approx((0.0, 0.0), abs=1e-15)
    q = (0.5, 0.75 + beyond)
    assert abs(c.closest(q) - 0.5) <= 1e-12
    assert abs(float(c.closest(np.array([q]))[0]) - 0.5) <= 1e-12


def test_closest_batch_checks_its_points() -> None:
    """An (m, dim) array gives (m,) results; a wrong shape or a NaN is refused by name."""
    from tweenlib.curves import CatmullRom

    s = CatmullRom([(0, 0), (1, 1), (2, 0), (3, 1)])
    t, d = s.closest(np.array([[0.0, 0.0], [3.0, 1.0]]))
    assert t.tolist() == pytest.approx([0.0, 3.0], abs=1e-12) and d.tolist() == [0.0, 0.0]
    with pytest.raises(
        ValueError, match=r"points must be an \(m, 2\) array of numbers, got shape \(2, 3\)"
    ):
        s.closest(np.zeros((2, 3)))
    with pytest.raises(ValueError, match=r"points.*finite"):
        s.closest(np.array([[0.0, np.nan]]))


def test_prepare_closest_builds_ahead_and_changes_no_answer() -> None:
    """A spline prepared in advance answers every query as one that builds lazily (its
    grid at the 64th query): the same parameters and distances, bit for bit."""
    rng = np.random.default_rng(7)
    pts = np.cumsum(rng.normal(size=(50, 2)) * 40.0, axis=0)
    ahead, lazy = CatmullRom(pts), CatmullRom(pts)
    ahead.prepare_closest()
    ahead.prepare_closest()  # (a second call keeps what the first built)
    queries = pts.min(axis=0) + rng.random((100, 2)) * np.ptp(pts, axis=0)
    for q in queries.tolist():
        assert ahead.closest(q) == lazy.closest(q)
    got, want = ahead.closest(queries), lazy.closest(queries)
    assert np.array_equal(got[0], want[0]) and np.array_equal(got[1], want[1])
