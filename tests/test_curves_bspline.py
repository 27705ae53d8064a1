"""B-splines: de Boor = Bezier pieces = scipy, partition of unity, clamping, closing, knots."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import BSpline as ScipyBSpline

from tests.strategies import far_points, unit
from tweenlib.curves._deboor import (
    basis_batch,
    bezier_controls,
    de_boor_scalar,
    insert_knot,
    nonempty_spans,
)
from tweenlib.curves.bezier import Bezier, BezierSpline
from tweenlib.curves.bspline import BSpline

degrees = st.integers(min_value=1, max_value=5)


@st.composite
def bsplines(draw: st.DrawFn, dim: int = 2) -> tuple[np.ndarray, np.ndarray, int]:
    """(control points, non-uniform knots with repeats, degree) with a non-empty domain."""
    p = draw(degrees)
    n = draw(st.integers(min_value=p + 1, max_value=p + 6))
    # knot steps: mostly positive and uneven, sometimes 0 (a repeated knot)
    step = st.one_of(st.floats(0.05, 3.0), st.sampled_from([0.0, 0.1, 1.0]))
    steps = draw(st.lists(step, min_size=n + p, max_size=n + p))
    run = 1
    for i, h in enumerate(steps):  # at most p equal knots: the curve stays connected
        run = run + 1 if h == 0.0 and run < p else 1
        steps[i] = h if run > 1 or h > 0.0 else 0.5
    steps[n - 1] += 1.0  # a non-empty last span, so the domain is never empty
    knots = draw(st.floats(-5, 5)) + np.concatenate([[0.0], np.cumsum(steps)])
    ctrl = np.array(
        draw(st.lists(st.tuples(*[st.floats(-100, 100)] * dim), min_size=n, max_size=n))
    )
    return ctrl, knots, p


def _domain_points(knots: np.ndarray, n: int, p: int, us: list[float]) -> np.ndarray:
    lo, hi = knots[p], knots[n]
    return np.clip(lo + np.array(us) * (hi - lo), lo, hi)


def _left_at_end(x: np.ndarray, hi: float) -> np.ndarray:
    """x with the right domain end moved one ulp inside.

    The curve at the end of its domain is the limit from inside; scipy evaluates the
    (possibly empty) last knot interval there instead, so it is asked just inside.
    """
    return np.where(x == hi, np.nextafter(hi, -np.inf), x)


@given(bsplines(), st.lists(unit, min_size=1, max_size=15))
def test_evaluation_equals_de_boor_equals_scipy(case: tuple, us: list) -> None:
    """Bezier-piece evaluation == de Boor == scipy.interpolate.BSpline to 1e-12, any knots."""
    ctrl, knots, p = case
    n = len(ctrl)
    b = BSpline(ctrl, p, knots)
    x = _domain_points(knots, n, p, us)
    ref = ScipyBSpline(knots, ctrl, p)(_left_at_end(x, knots[n]))
    scale = 1.0 + np.abs(ctrl).max()
    np.testing.assert_allclose(b.de_boor(x), ref, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(b(b.spline_param(x)), ref, rtol=0, atol=1e-12 * scale)
    for xi, row in zip(x.tolist(), ref, strict=True):
        np.testing.assert_allclose(b.de_boor(xi), row, rtol=0, atol=1e-12 * scale)
        np.testing.assert_allclose(b(b.spline_param(xi)), row, rtol=0, atol=1e-12 * scale)


@given(bsplines(dim=1), st.lists(unit, min_size=1, max_size=15))
def test_basis_is_a_partition_of_unity_and_matches_scipy(case: tuple, us: list) -> None:
    """N_{i,p}(x) >= 0, Σ_i N_{i,p}(x) = 1 on the domain, equal to scipy's design matrix."""
    ctrl, knots, p = case
    n = len(ctrl)
    b = BSpline(ctrl, p, knots)
    x = _domain_points(knots, n, p, us)
    B = b.basis(x)
    assert B.shape == (len(x), n) and (B >= -1e-15).all()
    np.testing.assert_allclose(B.sum(axis=1), 1.0, rtol=0, atol=1e-13)
    ref = ScipyBSpline.design_matrix(_left_at_end(x, knots[n]), knots, p).toarray()
    np.testing.assert_allclose(B, ref, rtol=0, atol=1e-11)  # slack for the ulp at the end
    for xi, row in zip(x.tolist(), B, strict=True):
        scalar = b.basis(xi)
        assert isinstance(scalar, tuple) and len(scalar) == n
        np.testing.assert_allclose(scalar, row, rtol=0, atol=1e-14)


@given(bsplines())
def test_bezier_pieces_equal_boehm_insertion(case: tuple) -> None:
    """to_bezier() (blossoms) equals inserting every span end to multiplicity p (Boehm)."""
    ctrl, knots, p = case
    n = len(ctrl)
    spans = nonempty_spans(knots, n, p)
    ours = np.stack([c.points for c in BSpline(ctrl, p, knots).to_bezier()])
    kv, P = knots, ctrl
    for x in np.unique(knots[spans[0] : spans[-1] + 2]):
        for _ in range(p - int((kv == x).sum())):
            kv, P = insert_knot(kv, P, p, float(x))
    # after insertion every piece's p + 1 points are consecutive, starting at (its span − p)
    starts = [int(np.searchsorted(kv, knots[j], side="right")) - 1 - p for j in spans]
    boehm = np.stack([P[s : s + p + 1] for s in starts])
    scale = 1.0 + np.abs(ctrl).max()
    np.testing.assert_allclose(ours, boehm, rtol=0, atol=1e-12 * scale)
    assert all(
        isinstance(c, Bezier) and c.degree == p for c in BSpline(ctrl, p, knots).to_bezier()
    )


@given(bsplines(), unit)
def test_knot_insertion_keeps_the_curve(case: tuple, u: float) -> None:
    """insert_knot gives one more control point and the same curve (checked with scipy)."""
    ctrl, knots, p = case
    n = len(ctrl)
    x = float(_domain_points(knots, n, p, [u])[0])
    kv, P = insert_knot(knots, ctrl, p, x)
    assert len(P) == n + 1 and len(kv) == len(knots) + 1
    xs = _left_at_end(_domain_points(knots, n, p, list(np.linspace(0, 1, 23))), knots[n])
    scale = 1.0 + np.abs(ctrl).max()
    np.testing.assert_allclose(
        ScipyBSpline(kv, P, p)(xs), ScipyBSpline(knots, ctrl, p)(xs), rtol=0, atol=1e-11 * scale
    )


def test_insert_knot_method_returns_the_same_curve() -> None:
    """BSpline.insert_knot(x, times) keeps every point, including de Boor at x."""
    b = BSpline([(0, 0), (1, 3), (4, 4), (6, 1), (7, 5)], clamped=True)
    c = b.insert_knot(0.7, times=2)
    assert len(c.control_points) == 7
    x = np.linspace(0, 2, 41)
    np.testing.assert_allclose(c.de_boor(x), b.de_boor(x), rtol=0, atol=1e-13)
    with pytest.raises(ValueError, match=r"times must be an integer >= 1, got 0"):
        b.insert_knot(0.5, times=0)
    with pytest.raises(ValueError, match=r"x must be in the knot domain \[0.0, 2.0\], got 3.0"):
        b.insert_knot(3.0)
    with pytest.raises(ValueError, match=r"times=3 would repeat knot 1.0 .* can take 2 more"):
        c.insert_knot(1.0, times=3)
    with pytest.raises(ValueError, match=r"insert_knot works on open B-splines"):
        BSpline([(0, 0), (4, 0), (4, 4)], 2, closed=True).insert_knot(2.5)


@given(
    st.lists(st.tuples(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3)), min_size=2, max_size=9),
    degrees,
)
def test_clamped_splines_start_and_end_on_the_end_points(pts: list, p: int) -> None:
    """clamped=True: spline(0) is P[0] and spline(n) is P[n−1], to the last bit."""
    p = min(p, len(pts) - 1)
    b = BSpline(pts, p, clamped=True)
    assert b(0.0) == pts[0]
    assert b(float(b.n_segments)) == pts[-1]
    assert b.n_segments == len(pts) - p


def test_uniform_cubic_closed_forms() -> None:
    """Uniform cubic: (P0 + 4P1 + P2)/6 at a knot and (P0 + 23P1 + 23P2 + P3)/48 mid-span."""
    P = np.array([(0.0, 0.0), (1.0, 3.0), (4.0, 4.0), (6.0, 1.0), (7.0, 5.0)])
    b = BSpline(P)
    assert b.n_segments == 2 and b.domain == (3.0, 5.0)
    np.testing.assert_allclose(b(0.0), (P[0] + 4 * P[1] + P[2]) / 6, rtol=1e-15)
    np.testing.assert_allclose(b(1.0), (P[1] + 4 * P[2] + P[3]) / 6, rtol=1e-15)
    np.testing.assert_allclose(b(0.5), (P[0] + 23 * P[1] + 23 * P[2] + P[3]) / 48, rtol=1e-15)
    np.testing.assert_allclose(b(1.5), (P[1] + 23 * P[2] + 23 * P[3] + P[4]) / 48, rtol=1e-15)


def test_pinned_nonuniform_values() -> None:
    """Degree 3 on non-uniform knots with a double knot; values from scipy, 14 digits."""
    P = [(0, 0), (1, 3), (4, 4), (6, 1), (7, 5), (9, 2)]
    kv = [0, 0.5, 1, 1.5, 3, 3, 4.25, 5, 6, 7]
    b = BSpline(P, 3, kv)
    np.testing.assert_allclose(
        b.de_boor(2.0), (2.0737373737373739, 2.9282828282828284), rtol=1e-14
    )
    np.testing.assert_allclose(
        b.de_boor(3.6), (6.2494545454545456, 2.3840581818181814), rtol=1e-14
    )


def test_continuity_follows_the_knot_multiplicity() -> None:
    """Uniform cubic joins are C2, quadratic C1, linear C0; a double knot drops one order."""
    P = [(0, 0), (1, 3), (4, 4), (6, 1), (7, 5), (9, 2), (10, 0)]
    assert BSpline(P).continuity() == [2, 2, 2]
    assert BSpline(P, degree=2).continuity() == [1] * 4
    assert BSpline(P, degree=1).continuity() == [0] * 5
    assert BSpline(P, closed=True).continuity() == [2] * 7
    kv = [0, 1, 2, 3, 4, 4, 5, 6, 7, 8, 9]  # spans of width 1, so spline_t = x − 3 piecewise
    assert BSpline(P, 3, kv).continuity() == [1, 2]  # pieces [3, 4], [4, 5], [5, 6]
    kv = [0, 1, 2, 3, 4, 4, 4, 5, 6, 7, 8]
    assert BSpline(P, 3, kv).continuity() == [0]  # pieces [3, 4], [4, 5]


def test_closed_splines_wrap() -> None:
    """closed=True: n pieces, periodic in spline_t and in x, folded basis sums to 1."""
    P = [(0, 0), (4, 0), (4, 4), (0, 4)]
    b = BSpline(P, closed=True)
    assert b.n_segments == 4 and b(4.0) == b(0.0)
    np.testing.assert_allclose(b(0.0), (2 / 3, 2 / 3), rtol=1e-15)
    np.testing.assert_allclose(b(5.25), b(1.25), rtol=1e-13)
    lo, hi = b.domain
    np.testing.assert_allclose(b.de_boor(hi + 0.5), b.de_boor(lo + 0.5), rtol=1e-13)
    B = b.basis(np.linspace(lo, hi, 17))
    assert B.shape == (17, 4)
    np.testing.assert_allclose(B.sum(axis=1), 1.0, rtol=1e-14)
    assert sum(b.basis(lo + 0.25)) == pytest.approx(1.0, abs=1e-15)
    assert b.control_points.shape == (4, 2)


@given(bsplines(), st.lists(unit, min_size=1, max_size=10))
def test_knot_param_and_spline_param_are_inverse(case: tuple, us: list) -> None:
    """spline_param(knot_param(s)) == s (scalar and batch agree)."""
    ctrl, knots, p = case
    b = BSpline(ctrl, p, knots)
    s = np.array(us) * b.n_segments
    x = b.knot_param(s)
    np.testing.assert_allclose(b.spline_param(x), s, rtol=0, atol=1e-9)
    for si, xi in zip(s.tolist(), x.tolist(), strict=True):
        assert b.knot_param(si) == pytest.approx(xi, abs=1e-12)
        back = b.spline_param(xi)
        assert type(back) is float and back == pytest.approx(si, abs=1e-9)


def test_points_of_any_dimension() -> None:
    """1-D numbers and 3-D rows work; the pure layer agrees with the class."""
    one = BSpline([0, 1, 4, 9, 16], degree=2, clamped=True)
    assert one(0.0) == (0.0,) and one(3.0) == (16.0,)
    pts = np.arange(18.0).reshape(6, 3) ** 1.5
    three = BSpline(pts)
    kv = three.knot_vector
    x = np.linspace(3, 6, 7)
    rows = [de_boor_scalar(kv.tolist(), pts.tolist(), 3, 5, xi) for xi in x.tolist()]
    np.testing.assert_allclose(three.de_boor(x), rows, rtol=1e-12)
    assert basis_batch(kv, 6, 3, 5, x).shape == (7, 6)
    assert bezier_controls(kv, pts, 3, nonempty_spans(kv, 6, 3)).shape == (3, 4, 3)


def test_spline_api_works_on_the_pieces() -> None:
    """Derivatives, length and arc-length lookups come from the Bezier pieces."""
    b = BSpline([(0, 0), (1, 3), (4, 4), (6, 1), (7, 5)], clamped=True)
    assert isinstance(b, BezierSpline)
    assert b.point_at_distance(0.0) == (0.0, 0.0)
    assert b.point_at_distance(b.length) == (7.0, 5.0)
    ref = ScipyBSpline(b.knot_vector, np.array(b.control_points), 3)
    x = np.linspace(0, 2, 9)  # clamped uniform knots: spans of width 1, x = spline_t
    np.testing.assert_allclose(b.velocity(x), ref(x, 1), rtol=0, atol=1e-12)
    np.testing.assert_allclose(b.acceleration(x), ref(x, 2), rtol=0, atol=1e-12)


def test_bad_knots_are_named() -> None:
    """Wrong length, decreasing or empty-domain knot vectors raise naming knots."""
    P = [(0, 0), (1, 3), (4, 4), (6, 1), (7, 5)]
    with pytest.raises(ValueError, match=r"knots must have .* 5 \+ 3 \+ 1 = 9 values, got 8"):
        BSpline(P, 3, list(range(8)))
    with pytest.raises(ValueError, match=r"knots must be non-decreasing, got knots\[4\] = 1.0"):
        BSpline(P, 3, [0, 1, 2, 3, 1, 5, 6, 7, 8])
    with pytest.raises(ValueError, match=r"knots give an empty domain"):
        BSpline(P, 3, [0, 0, 0, 2, 2, 2, 2, 2, 2])
    with pytest.raises(ValueError, match=r"an interior value at most 3 times .* got 4.0 4 times"):
        BSpline(P + P[:3], 3, [0, 1, 2, 3, 4, 4, 4, 4, 5, 6, 7, 8])
    with pytest.raises(ValueError, match=r"repeat a value at most 4 times .* got 0.0 5 times"):
        BSpline(P, 3, [0, 0, 0, 0, 0, 5, 6, 7, 8])
    with pytest.raises(ValueError, match=r"knots must be finite, got .*nan"):
        BSpline(P, 1, [0, 1, 2, 3, float("nan"), 5, 6])
    with pytest.raises(ValueError, match=r"clamped=True makes its own open knots; got knots="):
        BSpline(P, 3, list(range(9)), clamped=True)
    with pytest.raises(ValueError, match=r"clamped=True makes its own .* got closed=True"):
        BSpline(P, 3, closed=True, clamped=True)
    with pytest.raises(ValueError, match=r"closed BSpline must have n_control_points \+ 1 = 6"):
        BSpline(P, 3, list(range(9)), closed=True)
    with pytest.raises(ValueError, match=r"knots give an empty period \[2.0, 2.0\]"):
        BSpline(P, 3, [2] * 6, closed=True)
    with pytest.raises(ValueError, match=r"an interior value at most 2 times .* got 1.0 3 times"):
        BSpline(P, 2, [0, 1, 1, 1, 2, 3], closed=True)


def test_bad_degree_and_points_are_named() -> None:
    """Degree < 1 or not an int, too few or bad control points, x off the domain."""
    P = [(0, 0), (1, 3), (4, 4)]
    with pytest.raises(ValueError, match=r"degree must be an integer >= 1, got 0"):
        BSpline(P, 0)
    with pytest.raises(TypeError, match=r"degree must be an integer >= 1, got 2.5"):
        BSpline(P, 2.5)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"degree must be an integer >= 1, got True"):
        BSpline(P, True)
    with pytest.raises(
        ValueError, match=r"BSpline of degree 3 needs at least 4 control_points, got 3"
    ):
        BSpline(P)
    with pytest.raises(ValueError, match=r"closed BSpline needs at least 3 control_points, got 2"):
        BSpline(P[:2], 1, closed=True)
    with pytest.raises(ValueError, match=r"control_points\[1\] must be finite"):
        BSpline([(0, 0), (1, float("inf")), (2, 2)], 2)
    with pytest.raises(ValueError, match=r"control_points mixes dimensions"):
        BSpline([(0, 0), (1, 1, 1), (2, 2)], 2)
    b = BSpline(P, 2)
    with pytest.raises(ValueError, match=r"x must be in the knot domain \[2.0, 3.0\], got 3.5"):
        b.de_boor(3.5)
    with pytest.raises(ValueError, match=r"x must be in the knot domain .* got 1.0 in x"):
        b.basis(np.array([2.5, 1.0]))
    with pytest.raises(TypeError, match=r"BSpline.from_segments is not available"):
        BSpline.from_segments(np.zeros((1, 3, 2)))


def test_repr_rebuilds_the_spline() -> None:
    """repr shows control points, degree and knots (or closed) and evaluates back."""
    for b in (
        BSpline([0, 1, 4, 9, 16], 2, clamped=True),
        BSpline([(0, 0), (4, 0), (4, 4)], 2, closed=True),
    ):
        again = eval(repr(b), {"BSpline": BSpline})
        assert (again.coefficients == b.coefficients).all()


@given(
    st.lists(st.tuples(st.floats(-100, 100), st.floats(-100, 100)), min_size=6, max_size=10),
    degrees,
    st.booleans(),
)
def test_uniform_joins_reach_degree_minus_one(pts: list, p: int, closed: bool) -> None:
    """Uniform knots: every join is C^(p−1) (reported up to 2), closed ones too."""
    b = BSpline(pts, p, closed=closed)
    assert b.n_segments == (len(pts) if closed else len(pts) - p)
    assert all(order >= min(p - 1, 2) for order in b.continuity())


@given(
    st.lists(st.tuples(st.floats(-100, 100), st.floats(-100, 100)), min_size=3, max_size=8),
    st.integers(1, 4),
    st.lists(st.floats(0.1, 3.0), min_size=8, max_size=8),
    st.lists(unit, min_size=1, max_size=8),
)
def test_closed_nonuniform_is_the_periodic_spline(
    pts: list, p: int, steps: list, us: list
) -> None:
    """A closed spline on breakpoints u equals the open spline on three unrolled periods."""
    n = len(pts)
    u = np.concatenate([[0.0], np.cumsum(steps[:n])])
    T = u[-1]
    b = BSpline(pts, p, u, closed=True)
    assert b.domain == (0.0, T) and b.n_segments == n
    # unrolled: the infinite periodic knots τ_m = u_(m mod n) + T⌊m/n⌋ over five periods,
    # with control point P[(m + p − shift) mod n] on N_m (the closed spline's wrap shift)
    shift = (p - 1) // 2
    ms = np.arange(-2 * n, 3 * n + p + 1)
    knots = u[ms % n] + T * (ms // n)
    ctrl = [pts[(m + p - shift) % n] for m in ms[: len(ms) - p - 1]]
    open_ = ScipyBSpline(knots, np.array(ctrl), p)
    x = np.array(us) * T
    scale = 1.0 + np.abs(np.array(pts)).max()
    np.testing.assert_allclose(b.de_boor(x), open_(x), rtol=0, atol=1e-11 * scale)
    np.testing.assert_allclose(b.de_boor(x + T), b.de_boor(x), rtol=0, atol=1e-11 * scale)
    np.testing.assert_allclose(b(b.spline_param(x)), open_(x), rtol=0, atol=1e-11 * scale)
    assert eval(repr(b), {"BSpline": BSpline}).knot_vector.tolist() == b.knot_vector.tolist()


@given(st.integers(1, 4).flatmap(lambda p: st.tuples(st.just(p), far_points(p + 4))))
def test_far_from_the_origin_the_pieces_keep_the_precision(case: Any) -> None:
    """At offsets up to 1e9, positions and derivatives per spline_t match scipy's BSpline
    on the shifted control points to 1e-12 of the size (1e-6..1e6), open and clamped."""
    p, far = case
    for clamped in (False, True):
        b = BSpline(far.absolute, p, clamped=clamped)
        theirs = ScipyBSpline(b.knot_vector, far.shifted, p)
        st_ = np.linspace(0.0, b.n_segments, 17)
        x = b.knot_param(st_)
        idx, _ = b.locate(st_)
        start = idx.astype(np.float64)
        width = (b.knot_param(start + 1.0) - b.knot_param(start))[:, None]
        assert np.abs(b(st_) - far.offset - theirs(x)).max() <= far.position_tol()
        for r in range(1, min(p, 2) + 1):
            ours = b.velocity(st_) if r == 1 else b.acceleration(st_)
            want = theirs.derivative(r)(x) * width**r
            assert np.abs(ours - want).max() <= 1e-12 * far.size * 8.0**r
        seg = b.segments[0]  # a piece keeps the spline's polynomial
        assert np.abs(seg.velocity(0.5) - np.asarray(b.velocity(0.5))).max() == 0.0
