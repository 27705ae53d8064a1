"""Arc length: accuracy against scipy quad (smooth and cusp), inversion, ends, batch = scalar."""

from __future__ import annotations

import decimal
import itertools
import math
from typing import Any

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from scipy.integrate import quad

from tweenlib.curves import (
    BezierSpline,
    CubicBezier,
    CubicHermite,
    HermiteSpline,
    LinearBezier,
    QuadraticBezier,
    arclength,
)

small = st.floats(min_value=-50.0, max_value=50.0, allow_nan=False)
pt2 = st.tuples(small, small)


def quad_length(spline: Any, breaks: Any = ()) -> float:
    """Reference length: scipy quad per segment at tight tolerance, split at known cusps."""
    total = 0.0
    n = getattr(spline, "n_segments", 1)
    for i in range(n):
        pts = sorted({float(i), float(i + 1), *(b for b in breaks if i < b < i + 1)})
        for a, b in itertools.pairwise(pts):
            total += quad(
                lambda t: math.hypot(*spline.velocity(float(t))),
                a,
                b,
                epsabs=1e-15,
                epsrel=1e-13,
                limit=200,
            )[0]
    return total


def cusp_curve(t0: float) -> CubicHermite:
    """x' = t − t0, y' = (t − t0)·t: a true cusp (zero velocity) at t0."""

    def P(t: float) -> tuple[float, float]:
        return (t * t / 2 - t0 * t, t**3 / 3 - t0 * t * t / 2)

    def V(t: float) -> tuple[float, float]:
        return (t - t0, (t - t0) * t)

    return CubicHermite(P(0), V(0), P(1), V(1))


def test_line_length_is_exact() -> None:
    """A straight segment's length is its chord (to the last bit for small whole chords,
    which the follower tests rely on, whatever the numpy release)."""
    for k in (1.0, 3.0, 4.0, 8.0, 10.0):
        assert LinearBezier((0.0, 0.0), (k, 0.0)).length == k
        assert LinearBezier((0.0, 0.0), (3 * k, 4 * k)).length == 5 * k
    for k in (0.1, 123.456, 1000.0, 1e9):
        assert LinearBezier((0.0, 0.0), (3 * k, 4 * k)).length == pytest.approx(5 * k, rel=1e-15)


def _exact_gauss_legendre(n: int) -> tuple[list[float], list[float]]:
    """The n-point Gauss–Legendre rule on [0, 1], each node and weight rounded once: the
    roots of P_n by Newton's method on the three-term recurrence in 60-digit decimals."""
    ctx = decimal.Context(prec=60)

    def p_and_slope(x: decimal.Decimal) -> tuple[decimal.Decimal, decimal.Decimal]:
        p0, p1 = decimal.Decimal(1), x
        for k in range(2, n + 1):
            p0, p1 = p1, ctx.divide((2 * k - 1) * x * p1 - (k - 1) * p0, k)
        return p1, ctx.divide(n * (x * p1 - p0), x * x - 1)

    nodes, weights = [], []
    with decimal.localcontext(ctx):
        for i in range(n, 0, -1):  # cos decreases: the roots in increasing order
            x = decimal.Decimal(math.cos(math.pi * (i - 0.25) / (n + 0.5)))
            for _ in range(20):
                p, dp = p_and_slope(x)
                x -= p / dp
            _, dp = p_and_slope(x)
            nodes.append(float((x + 1) / 2))
            weights.append(float(1 / ((1 - x * x) * dp * dp)))
    return nodes, weights


@pytest.mark.parametrize(
    ("nodes", "weights"),
    [(arclength.NODES, arclength.WEIGHTS), (arclength.PIECE_NODES, arclength.PIECE_WEIGHTS)],
)
def test_gauss_rules_are_the_exact_rules_rounded(nodes: Any, weights: Any) -> None:
    """The quadrature rules are the exact Gauss–Legendre rules rounded once (leggauss is only
    within a few ulps, and its ulps change with the numpy release), and integrate
    polynomials up to degree 2n − 1 exactly."""
    exact_nodes, exact_weights = _exact_gauss_legendre(len(nodes))
    assert nodes.tolist() == exact_nodes and weights.tolist() == exact_weights
    x, w = np.polynomial.legendre.leggauss(len(nodes))
    np.testing.assert_allclose(nodes, (x + 1) / 2, rtol=0, atol=1e-15)
    np.testing.assert_allclose(weights, w / 2, rtol=0, atol=1e-15)
    for degree in range(2 * len(nodes)):
        assert math.fsum(weights * nodes**degree) == pytest.approx(1 / (degree + 1), rel=1e-14)


def test_smooth_length_matches_quad() -> None:
    """A smooth cubic spline: |error| <= 1e-9 × length (it is ~1e-15)."""
    rng = np.random.default_rng(7)
    pts = rng.normal(size=(12, 2)) * 10
    s = HermiteSpline(pts, rng.normal(size=(12, 2)) * 5)
    ref = quad_length(s)
    assert abs(s.length - ref) <= 1e-9 * ref
    assert abs(s.length - ref) <= 1e-13 * ref


@pytest.mark.parametrize("t0", [0.3, 0.5, 0.77])
def test_cusp_length_matches_quad(t0: float) -> None:
    """A cusp (speed 0 inside a segment, |v| has a kink): |error| <= 1e-9 × length."""
    c = cusp_curve(t0)
    assert c.velocity(t0) == pytest.approx((0.0, 0.0), abs=1e-15)
    ref = quad_length(c, breaks=[t0])
    assert abs(c.length - ref) <= 1e-9 * ref
    assert abs(c.length - ref) <= 1e-12 * ref


def test_bezier_cusp_matches_quad() -> None:
    """The classic crossed-handles Bezier cusp, off-centre."""
    c = CubicBezier((0, 0), (3, 2), (0, 2), (2, 0))
    ref = quad_length(c, breaks=[float(np.linspace(0, 1, 9)[k]) for k in range(1, 8)])
    assert abs(c.length - ref) <= 1e-9 * ref


def test_pinned_quadratic_length() -> None:
    """Closed form for the parabola (0,0)-(1,2)-(2,0): ∫|P'| with P' = (2, 4 − 8t)."""
    # ∫_0^1 sqrt(4 + (4 − 8t)²) dt = (1/8)·[u·sqrt(4+u²)/2 + 2·asinh(u/2)] from u = −4 to 4
    expected = (4 * math.sqrt(20) / 2 + 2 * math.asinh(2)) / 4
    assert QuadraticBezier((0, 0), (1, 2), (2, 0)).length == pytest.approx(expected, rel=1e-14)


@given(st.lists(pt2, min_size=4, max_size=4), st.lists(st.floats(0, 1), min_size=1, max_size=8))
def test_t_at_distance_inverts_distance_at(pts: list[Any], fr: list[float]) -> None:
    """distance_at(t_at_distance(s)) == s to 1e-12 × length, scalar and batch."""
    c = CubicBezier(*pts)
    L = c.length
    if L < 1e-6:
        return
    s = np.array(fr) * L
    t = c.t_at_distance(s)
    np.testing.assert_allclose(c.distance_at(t), s, atol=1e-12 * L)
    scalar = [c.t_at_distance(float(x)) for x in s]
    back = [c.distance_at(float(x)) for x in scalar]
    np.testing.assert_allclose(back, s, atol=1e-12 * L)
    np.testing.assert_allclose(
        c.point_at_distance(s),
        [c.point_at_distance(float(x)) for x in s],
        atol=1e-12 * max(1.0, L),
    )


def test_ends_are_exact() -> None:
    """point_at_distance(0) and (length) are the exact end points; t_at_distance(length) = n."""
    s = HermiteSpline([(0.1, 0.2), (1.3, 2.9), (3.7, 0.3)], [(1, 1), (0.5, -2), (1, 0)])
    assert s.point_at_distance(0.0) == (0.1, 0.2)
    assert s.point_at_distance(s.length) == (3.7, 0.3)
    assert s.t_at_distance(s.length) == 2.0 and s.t_at_distance(0) == 0.0
    assert s.distance_at(2.0) == s.length and s.distance_at(0.0) == 0.0
    out = s.point_at_distance(np.array([0.0, s.length]))
    assert tuple(out[0]) == (0.1, 0.2) and tuple(out[1]) == (3.7, 0.3)


def test_distance_at_knots_adds_segment_lengths() -> None:
    """distance_at(i) is the sum of the first i segment lengths."""
    s = BezierSpline([(0, 0), (1, 2), (2, 2), (3, 0), (4, -2), (6, 1), (7, 0)])
    a, b = (seg.length for seg in s.segments)
    assert s.distance_at(1.0) == pytest.approx(a, rel=1e-14)
    assert s.length == pytest.approx(a + b, rel=1e-14)


def test_constant_speed_sampling() -> None:
    """sample(by="distance") gives equal arc steps; by="t" equal parameter steps."""
    c = CubicBezier((0, 0), (0, 5), (1, 5), (6, 0))
    pts = c.sample(9)
    steps = [c.distance_at(c.closest(tuple(p))) for p in pts]
    np.testing.assert_allclose(np.diff(steps), c.length / 8, rtol=1e-9)
    np.testing.assert_allclose(c.sample(5, by="t"), c(np.linspace(0, 1, 5)))
    with pytest.raises(ValueError, match=r"by must be 'distance' or 't', got 'dist'"):
        c.sample(4, by="dist")
    with pytest.raises(ValueError, match=r"n must be an integer >= 2, got 1"):
        c.sample(1)


def test_closed_spline_wraps_distance() -> None:
    """Closed splines take any distance modulo the length."""
    s = HermiteSpline([(0, 0), (2, 0), (1, 2)], [(1, -1), (0, 2), (-2, -1)], closed=True)
    L = s.length
    np.testing.assert_allclose(s.point_at_distance(L + 1.25), s.point_at_distance(1.25))
    np.testing.assert_allclose(s.point_at_distance(-0.5), s.point_at_distance(L - 0.5))
    np.testing.assert_allclose(
        s.point_at_distance(np.array([L + 1.25])), [s.point_at_distance(1.25)]
    )
    assert s.point_at_distance(L) == (0.0, 0.0)


def test_distances_out_of_range_are_named() -> None:
    """Open: s outside [0, length] beyond the dust raises; the dust is snapped."""
    c = LinearBezier((0, 0), (3, 4))
    with pytest.raises(ValueError, match=r"s must be in \[0, length=[0-9.]+\], got 5.1"):
        c.point_at_distance(5.1)
    with pytest.raises(ValueError, match=r"s must be in \[0, length=[0-9.]+\], got -1.0"):
        c.t_at_distance(np.array([1.0, -1.0]))
    with pytest.raises(ValueError, match=r"s must be finite, got nan"):
        c.point_at_distance(math.nan)
    assert c.point_at_distance(5.0 * (1 + 1e-12)) == (3.0, 4.0)
    assert c.point_at_distance(-1e-12) == (0.0, 0.0)


def test_table_is_cached_and_curve_immutable() -> None:
    """The arc table is built once (lazily, by the first distance query; not by length)
    and reused, and length stays what it was before the table."""
    c = CubicBezier((0, 0), (1, 1), (2, 1), (3, 0))
    assert not c.has_arc_table
    first = c.length
    assert not c.has_arc_table
    assert c.point_at_distance(first / 2)
    assert c.has_arc_table
    table = c.arc_table()
    assert c.length == first == table.length
    assert c.point_at_distance(first / 3) and c.arc_table() is table
    for column in (table.cumulative, table.length_polynomials):
        with pytest.raises(ValueError, match="read-only"):
            column[0] = 1.0


def test_arc_table_built_ahead_changes_no_answer() -> None:
    """``arc_table()`` in a loading screen builds the table the first query would have built:
    the same answers to the bit, scalar and batch, and no second table."""
    from tweenlib.curves import CatmullRom

    pts = np.cumsum(np.random.default_rng(4).normal(size=(12, 2)) * 10.0, axis=0)
    ahead, lazy = CatmullRom(pts), CatmullRom(pts)
    table = ahead.arc_table()
    assert ahead.has_arc_table and not lazy.has_arc_table
    s = np.random.default_rng(5).random(200) * lazy.length
    assert np.array_equal(ahead.t_at_distance(s), lazy.t_at_distance(s))
    assert [ahead.point_at_distance(float(x)) for x in s] == [
        lazy.point_at_distance(float(x)) for x in s
    ]
    assert ahead.arc_table() is table and lazy.arc_table().length == table.length


def test_a_curve_that_never_moves() -> None:
    """Zero length: every distance maps to the start; no NaN anywhere."""
    s = HermiteSpline([(1, 1), (1, 1), (1, 1)], [(0, 0)] * 3)
    assert s.length == 0.0 and s.t_at_distance(0.0) == 0.0
    assert s.point_at_distance(0.0) == (1.0, 1.0)
    np.testing.assert_array_equal(s.t_at_distance(np.zeros(3)), np.zeros(3))
    assert s.sample(3).tolist() == [[1.0, 1.0]] * 3
    with pytest.raises(ValueError, match=r"s must be in \[0, length=0.0\], got 1.0"):
        s.point_at_distance(1.0)


# -- the fast inversion: pinned values, oracles, scalar = batch ------------------------------


def _parabola_distance(t: float) -> float:
    """Closed form ∫_0^t |P'| for P' = (2, 4 − 8t): (F(4) − F(4 − 8t)) / 8."""

    def F(w: float) -> float:
        return w * math.sqrt(4 + w * w) / 2 + 2 * math.asinh(w / 2)

    return (F(4.0) - F(4.0 - 8.0 * t)) / 8.0


@pytest.mark.parametrize(("t", "s"), [(0.3, 1.0396508240359308), (0.75, 2.052839644892757)])
def test_pinned_parabola_inversion(t: float, s: float) -> None:
    """Pinned closed-form distances (also scipy quad to 2e-16) invert to their t to 1e-13."""
    c = QuadraticBezier((0, 0), (1, 2), (2, 0))
    assert _parabola_distance(t) == pytest.approx(s, rel=1e-15)
    assert c.t_at_distance(s) == pytest.approx(t, abs=1e-13)
    assert float(c.t_at_distance(np.array([s]))[0]) == pytest.approx(t, abs=1e-13)
    assert c.distance_at(t) == pytest.approx(s, rel=1e-14)


@pytest.mark.parametrize(
    ("t", "s"),
    [(0.1, 0.025037446022159182), (0.3, 0.04533453326752751), (0.6, 0.09572783608397634)],
)
def test_pinned_cusp_inversion(t: float, s: float) -> None:
    """At and around a cusp (speed |t − 0.3|·√(1 + t²), closed form) the inverse holds."""
    c = cusp_curve(0.3)
    got = c.t_at_distance(s)
    # at the cusp s − s(0.3) ~ (t − 0.3)²: a 1e-14 distance is a 1e-7 parameter, 1e-15 away
    assert got == pytest.approx(t, abs=1e-7 if t == 0.3 else 1e-12)
    assert math.dist(c(got), c(t)) <= 1e-13 * c.length
    assert c.distance_at(got) == pytest.approx(s, abs=1e-14 * c.length)
    assert c.distance_at(t) == pytest.approx(s, abs=1e-14 * c.length)


def test_inversion_matches_quad_with_repeated_points() -> None:
    """The arc length (scipy quad) up to the returned t is s, to 1e-12 × length."""
    from tweenlib.curves import CatmullRom

    rng = np.random.default_rng(3)
    pts = np.cumsum(rng.normal(size=(9, 2)) * 5, axis=0)
    pts[4] = pts[3]  # a repeated point: a stop inside the spline
    s_cr = CatmullRom(pts, alpha=0.5)
    L = s_cr.length
    for x in (0.07 * L, 0.41 * L, 0.5 * L, 0.93 * L):
        t = s_cr.t_at_distance(x)
        k = int(t)
        ref = (
            s_cr.distance_at(float(k))
            + quad(
                lambda u: math.hypot(*s_cr.velocity(float(u))),
                k,
                t,
                epsabs=1e-13,
                epsrel=1e-13,
                limit=200,
            )[0]
        )
        assert abs(ref - x) <= 1e-12 * L


def _spline_from(kind: str, pts: list[Any], vel_scale: float) -> Any:
    """A spline of the named kind through ``pts`` (cusps come from reversed velocities)."""
    from tweenlib.curves import CatmullRom

    P = np.array(pts, dtype=float)
    closed = kind.endswith("closed")
    if kind.startswith("catmull"):
        return CatmullRom(P, alpha=float(kind.split("-")[1]), closed=closed)
    V = np.zeros_like(P)
    V[1:-1] = (P[2:] - P[:-2]) * vel_scale  # vel_scale < 0: handles cross, cusps appear
    return HermiteSpline(P, V, closed=closed)


kinds = st.sampled_from(
    [
        "catmull-0.0",
        "catmull-0.5",
        "catmull-1.0",
        "catmull-0.5-closed",
        "hermite",
        "hermite-closed",
    ]
)
grid_pt = st.tuples(st.integers(-20, 20), st.integers(-20, 20)).map(
    lambda p: (float(p[0]), float(p[1]))
)


@given(
    kinds,
    st.lists(grid_pt, min_size=3, max_size=7),
    st.lists(st.integers(0, 6), max_size=3),
    st.floats(-2.0, 2.0),
    st.lists(st.floats(0, 1), min_size=1, max_size=10),
)
def test_scalar_equals_batch_on_random_splines(
    kind: str, pts: list[Any], dup: list[int], vel_scale: float, fr: list[float]
) -> None:
    """t_at_distance: scalar = batch to 1e-12 (cusps, repeated points), and both invert."""
    for k in sorted(dup, reverse=True):  # repeat some points in place
        if k < len(pts):
            pts.insert(k, pts[k])
    sp = _spline_from(kind, pts, vel_scale)
    L = sp.length
    if not L > 1e-6:
        return
    s = np.array([*fr, 0.0, 1.0]) * L
    batch = sp.t_at_distance(s)
    scalar = [sp.t_at_distance(float(x)) for x in s]
    np.testing.assert_allclose(batch, scalar, rtol=0, atol=1e-12)
    assert scalar[-2] == 0.0 and scalar[-1] == float(sp.n_segments)
    lap = s < L if sp.closed else slice(None)  # closed: distance_at(n) starts a new lap, 0
    np.testing.assert_allclose(sp.distance_at(batch[lap]), s[lap], rtol=0, atol=1e-12 * L)
    np.testing.assert_allclose(
        sp.point_at_distance(s), [sp.point_at_distance(float(x)) for x in s], atol=1e-12 * L
    )


def test_interval_grid_equals_binary_search() -> None:
    """The grid lookups find the same interval as a binary search, crowded or not, so the
    scalar and batch inversions agree bit for bit."""
    for c in (cusp_curve(0.5), CubicBezier((0, 0), (3, 2), (0, 2), (2, 0))):
        table = c.arc_table()
        L, cum = table.length, table.cumulative
        s = np.concatenate([np.random.default_rng(0).random(2000) * L, cum, [L]])
        want = np.minimum(np.searchsorted(cum, s, side="right") - 1, cum.size - 2)
        np.testing.assert_array_equal(table.interval_of(s), want)
        idx, u = table.invert_batch(s)
        assert [table.invert_scalar(float(x)) for x in s] == list(
            zip(idx.tolist(), u.tolist(), strict=True)
        )


def test_interval_polynomials_match_the_quadrature() -> None:
    """Every interval's length polynomial reaches its quadrature length at x = 1."""
    c = cusp_curve(0.77)
    table = c.arc_table()
    poly = table.length_polynomials
    assert poly.shape[0] == table.cumulative.size - 1 and not poly[:, 0].any()  # S_j(0) = 0
    ends = np.array([sum(row) for row in poly.tolist()])
    np.testing.assert_allclose(ends, np.diff(table.cumulative), rtol=0, atol=1e-14 * table.length)


@pytest.mark.parametrize("k", [1e-300, 1e-170, 1e170, 1e300])
def test_lengths_scale_with_the_curve(k: float) -> None:
    """A curve scaled by k has k times the length and the same t at the same fraction,
    even where Σx'² would over- or underflow."""
    from tweenlib.curves import CatmullRom

    pts = np.array([(0.0, 0.0), (1.0, 2.0), (3.0, 1.0), (4.0, 0.0)])
    unit, scaled = CatmullRom(pts), CatmullRom(pts * k)
    assert scaled.length == pytest.approx(k * unit.length, rel=1e-14)
    fr = np.linspace(0.0, 1.0, 9)
    np.testing.assert_allclose(
        scaled.t_at_distance(fr * scaled.length), unit.t_at_distance(fr * unit.length), atol=1e-13
    )
    assert scaled.t_at_distance(0.5 * scaled.length) == pytest.approx(
        unit.t_at_distance(0.5 * unit.length), abs=1e-13
    )


def test_kronrod_rule_is_exact_to_degree_31() -> None:
    """The 21-point Kronrod nodes and weights integrate u**k on [0, 1] exactly for k <= 31,
    and the nodes are symmetric about 1/2 (a typo in a constant would break either)."""
    from tweenlib.curves._length import kronrod_unit as _kronrod_unit

    x, w = _kronrod_unit()
    for k in range(32):
        assert float(w @ x**k) == pytest.approx(1.0 / (k + 1), rel=1e-14, abs=1e-15)
    assert sorted((x - 0.5).round(15).tolist()) == sorted((0.5 - x).round(15).tolist())


def _roots(p: np.polynomial.Polynomial) -> Any:
    """``p``'s roots, leading coefficients below 1e-100 of the largest dropped first: they
    only add roots beyond 1e25, and numpy's companion matrix divides by the leading one
    (a 1e-306 one overflows it to inf)."""
    return p.trim(1e-100 * float(np.abs(p.coef).max())).roots()


@given(st.lists(pt2, min_size=4, max_size=4), st.floats(0.0, 1.0))
@example([(4.0, 0.0), (0.0, 0.0), (0.0, 1.6284510148514366e-154), (4.0, 0.0)], 0.0)
def test_fresh_cubic_length_matches_quad(pts: list[Any], squeeze: float) -> None:
    """A fresh cubic's length (no table) is within 1e-12 of scipy's quad, near-cusps too
    (the inner points pulled together by ``squeeze``); the table keeps that length."""
    P = np.array(pts, dtype=float)
    mid = 0.5 * (P[1] + P[2])
    P[1], P[2] = mid + (1.0 - squeeze) * (P[1] - mid), mid + (1.0 - squeeze) * (P[2] - mid)
    c = CubicBezier(*P)
    d = np.diff(P, axis=0) * 3.0  # speed² = |d0 (1−u)² + 2 d1 u(1−u) + d2 u²|²: quad is told
    # where it nearly vanishes (cusps, near-cusps), where its own adaptivity falls short
    vel = [
        np.polynomial.Polynomial(
            [d[0, k], 2 * (d[1, k] - d[0, k]), d[0, k] - 2 * d[1, k] + d[2, k]]
        )
        for k in range(2)
    ]
    speed2 = vel[0] ** 2 + vel[1] ** 2
    near = [r.real for r in _roots(speed2) if abs(r.imag) < 0.05]
    near += [r.real for v in vel for r in _roots(v) if abs(r.imag) < 1e-9]  # one axis still
    # breakpoints graded toward each place the speed nearly vanishes: quad's own adaptivity
    # misses 1e-12 at a fold where the other axis barely moves
    kinks = [x + dx for x in near for dx in (0.0, -1e-7, 1e-7, -1e-5, 1e-5, -1e-3, 1e-3)]
    ref = quad_length(c, [k for k in kinks if 0.0 < k < 1.0])
    got = c.length
    assert abs(got - ref) <= 1e-12 * ref + 1e-300
    assert not c.has_arc_table
    assert c.point_at_distance(got) == tuple(P[-1]) and c.length == got


@pytest.mark.parametrize("dim", [1, 3])
def test_length_in_other_dimensions_matches_quad(dim: int) -> None:
    """1-D and 3-D splines (the non-complex speed path) match quad to 1e-12."""
    rng = np.random.default_rng(dim)
    s = HermiteSpline(rng.normal(size=(5, dim)), rng.normal(size=(5, dim)))
    assert s.length == pytest.approx(quad_length(s), rel=1e-12)


@pytest.mark.parametrize(
    ("scale", "rel"), [(2.0**-1000, 1e-14), (2.0**-1060, 2.0**-30), (2.0**1000, 1e-14)]
)
def test_a_fresh_length_far_from_one_is_the_scaled_length(scale: float, rel: float) -> None:
    """A cubic scaled by a power of two has its length scaled by it, even where the rule's
    products would under- or overflow (a curve 1e-320 long measured 0 before); the point at
    that length is the end point (``rel``: the precision left in subnormal coordinates)."""
    pts = [(0.0, 0.0), (1.0, 2.0), (3.0, 1.0), (4.0, 4.0)]
    unit = CubicBezier(*pts).length
    c = CubicBezier(*[(x * scale, y * scale) for x, y in pts])
    assert c.length == pytest.approx(unit * scale, rel=rel)
    assert c.point_at_distance(c.length) == c(1.0)
    tiny = CubicBezier((0.0, 0.0), (0.0, 0.0), (0.0, 0.0), (0.0, 5e-324))
    assert tiny.length == 5e-324 and tiny.point_at_distance(tiny.length) == (0.0, 5e-324)
