"""Catmull-Rom, Cardinal, Kochanek–Bartels: velocities, TCB conventions, ends."""

from __future__ import annotations

import math
import sys
from typing import Any

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from tests.strategies import far_points, points, unit
from tweenlib.curves.cardinal import kb_velocities, spacing

small = st.floats(min_value=-1.0, max_value=1.0, allow_nan=False)


def _zeros(n: int) -> np.ndarray:
    return np.zeros(n)


def _hermite(A: np.ndarray, D: np.ndarray, U: np.ndarray, V: np.ndarray, t: float) -> np.ndarray:
    """The standard cubic Hermite P(t) = s²(1+2t)A + t²(1+2s)D + s²t·U − s t²·V."""
    s = 1.0 - t
    return s * s * (1 + 2 * t) * A + t * t * (1 + 2 * s) * D + s * s * t * U - s * t * t * V


# --- the pure layer ------------------------------------------------------------------------


@given(points(2, min_size=3))
def test_uniform_velocity_is_half_the_neighbour_chord_to_the_bit(pts: list) -> None:
    """T = C = B = 0, alpha = 0: V[N] == (P[N+1] − P[N−1]) / 2 exactly at interior points."""
    P = np.array(pts)
    z = _zeros(len(P))
    out, inc = kb_velocities(P, z, z, z)
    expected = (P[2:] - P[:-2]) / 2
    assert (out[1:-1] == expected).all()
    assert (inc[1:-1] == expected).all()


@given(points(2, min_size=3), st.floats(min_value=0.0, max_value=1.0))
def test_cardinal_velocity_is_scaled_by_one_minus_tension(pts: list, tension: float) -> None:
    """V[N] == (1 − tension)(P[N+1] − P[N−1]) / 2 exactly; tension 1 gives zero.
    (Exact in the normal range: halving a subnormal chord rounds, so those are left out.)"""
    P = np.array(pts)
    chords = np.abs(P[2:] - P[:-2])
    assume(((chords == 0.0) | (chords >= 4 * sys.float_info.min)).all())
    z = _zeros(len(P))
    out, inc = kb_velocities(P, np.full(len(P), tension), z, z)
    expected = (1 - tension) * (P[2:] - P[:-2]) / 2
    assert (out[1:-1] == expected).all() and (inc[1:-1] == expected).all()
    out1, inc1 = kb_velocities(P, np.ones(len(P)), z, z, alpha=0.5, ends="natural")
    assert not out1[1:-1].any() and not inc1[1:-1].any()


def test_continuity_minus_one_gives_the_polyline() -> None:
    """C = −1 squares off corners: incoming along the chord before, outgoing along the next."""
    P = np.array([[-1.0, 0.0], [0.0, 0.0], [0.0, 1.0]])
    z = _zeros(3)
    out, inc = kb_velocities(P, z, np.full(3, -1.0), z)
    assert out[1].tolist() == [0.0, 1.0]  # d1 = P2 − P1
    assert inc[1].tolist() == [1.0, 0.0]  # d0 = P1 − P0


def test_continuity_plus_one_puffs_out() -> None:
    """C = +1 swaps them: the curve leaves along the chord it came in on (overshoot)."""
    P = np.array([[-1.0, 0.0], [0.0, 0.0], [0.0, 1.0]])
    z = _zeros(3)
    out, inc = kb_velocities(P, z, np.full(3, 1.0), z)
    assert out[1].tolist() == [1.0, 0.0]
    assert inc[1].tolist() == [0.0, 1.0]


def test_positive_bias_leans_toward_the_point_before() -> None:
    """B = +1: both velocities are the chord from the point before (Kochanek & Bartels' sign)."""
    P = np.array([[-1.0, 0.0], [0.0, 0.0], [0.0, 1.0]])
    z = _zeros(3)
    out, inc = kb_velocities(P, z, z, np.full(3, 1.0))
    assert out[1].tolist() == inc[1].tolist() == [1.0, 0.0]
    out, inc = kb_velocities(P, z, z, np.full(3, -1.0))
    assert out[1].tolist() == inc[1].tolist() == [0.0, 1.0]


@pytest.mark.parametrize("alpha", [0.0, 0.5, 1.0])
@pytest.mark.parametrize("closed", [False, True])
def test_matches_the_splines_package(alpha: float, closed: bool) -> None:
    """Same curve as ``splines.KochanekBartels`` on its non-uniform grid (natural / closed)."""
    splines = pytest.importorskip("splines")
    rng = np.random.default_rng(7)
    P = rng.normal(size=(7, 2))
    n = len(P)
    T, C, B = (rng.uniform(-0.9, 0.9, n) for _ in range(3))
    ends = "natural"
    out, inc = kb_velocities(P, T, C, B, alpha=alpha, closed=closed, ends=ends)
    tcb = np.stack([T, C, B], axis=1)
    kw = {"alpha": alpha or None}
    if closed:
        theirs = splines.KochanekBartels(P, tcb=tcb, endconditions="closed", **kw)
    else:
        theirs = splines.KochanekBartels(P, tcb=tcb[1:-1], endconditions="natural", **kw)
    grid = np.asarray(theirs.grid)
    for i in range(n if closed else n - 1):
        j = (i + 1) % n
        for t in (0.0, 0.2, 0.5, 0.8, 1.0):
            ours = _hermite(P[i], P[j], out[i], inc[j], t)
            ref = theirs.evaluate(grid[i] + t * (grid[i + 1] - grid[i]))
            np.testing.assert_allclose(ours, ref, rtol=0, atol=1e-12)


def _barry_goldman(P4: np.ndarray, u: np.ndarray, x: float) -> np.ndarray:
    """The Barry–Goldman pyramid (1988) on P[i−1..i+2] with knots u[0..3], x in [u1, u2]."""

    def lerp(a: np.ndarray, b: np.ndarray, ua: float, ub: float) -> np.ndarray:
        return ((ub - x) * a + (x - ua) * b) / (ub - ua)

    A = [lerp(P4[k], P4[k + 1], u[k], u[k + 1]) for k in range(3)]
    B = [lerp(A[k], A[k + 1], u[k], u[k + 2]) for k in range(2)]
    return lerp(B[0], B[1], u[1], u[2])


@given(
    st.lists(st.tuples(st.floats(-100, 100), st.floats(-100, 100)), min_size=4, max_size=8),
    st.sampled_from([0.5, 1.0, 0.25]),
)
def test_nonuniform_segments_are_barry_goldman_curves(pts: list, alpha: float) -> None:
    """Interior segments equal the Barry–Goldman pyramid on knots spaced |ΔP|^alpha."""
    P = np.array(pts)
    chords = np.linalg.norm(np.diff(P, axis=0), axis=1)
    if chords.min() < 1e-3:
        return  # near-repeated points: covered by the degenerate-spacing test
    z = _zeros(len(P))
    out, inc = kb_velocities(P, z, z, z, alpha=alpha)
    u = np.concatenate([[0.0], np.cumsum(chords**alpha)])
    scale = 1.0 + np.abs(P).max()
    for i in range(1, len(P) - 2):
        for t in (0.1, 0.5, 0.9):
            x = u[i] + t * (u[i + 1] - u[i])
            ref = _barry_goldman(P[i - 1 : i + 3], u[i - 1 : i + 3], x)
            ours = _hermite(P[i], P[i + 1], out[i], inc[i + 1], t)
            np.testing.assert_allclose(ours, ref, rtol=0, atol=1e-10 * scale)


def test_spacing_is_exactly_one_when_uniform() -> None:
    """alpha = 0 spaces every segment by exactly 1, even across a repeated point."""
    P = np.array([[0.0, 0.0], [0.0, 0.0], [3.0, 4.0]])
    assert spacing(P, 0.0).tolist() == [1.0, 1.0]
    assert spacing(P, 1.0).tolist() == [0.0, 5.0]


@pytest.mark.parametrize("alpha", [0.5, 1.0])
def test_repeated_points_give_no_nan(alpha: float) -> None:
    """A repeated point (zero spacing) gives finite velocities; its segment stands still."""
    P = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [1.0, 0.0], [2.0, 1.0], [2.0, 1.0]])
    z = _zeros(len(P))
    for closed in (False, True):
        out, inc = kb_velocities(P, z, z, z, alpha=alpha, closed=closed, ends="zero")
        assert np.isfinite(out).all() and np.isfinite(inc).all()
        assert not out[1].any() and not inc[2].any()  # segment 1 is the point (1, 0)


def test_reflect_ends_use_the_mirrored_phantom() -> None:
    """ends='reflect', uniform: V[0] = (P1 − (2P0 − P1))/2 = P1 − P0, likewise at the end."""
    P = np.array([[0.0, 0.0], [2.0, 1.0], [3.0, 5.0]])
    z = _zeros(3)
    out, inc = kb_velocities(P, z, z, z, ends="reflect")
    np.testing.assert_allclose(out[0], P[1] - P[0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(inc[2], P[2] - P[1], rtol=0, atol=1e-15)


@given(points(1, min_size=2, max_size=8), st.sampled_from([0.0, 0.5, 1.0]))
def test_natural_ends_have_zero_second_derivative(pts: list, alpha: float) -> None:
    """ends='natural': P''(0) = 6(D−A) − 4U − 2V is 0 on the first and last segment."""
    P = np.array(pts)
    z = _zeros(len(P))
    out, inc = kb_velocities(P, z, z, z, alpha=alpha, ends="natural")
    scale = 1.0 + np.abs(P).max()
    start = 6 * (P[1] - P[0]) - 4 * out[0] - 2 * inc[1]
    end = -6 * (P[-1] - P[-2]) + 2 * out[-2] + 4 * inc[-1]
    assert math.isclose(float(start[0]), 0.0, abs_tol=1e-9 * scale)
    assert math.isclose(float(end[0]), 0.0, abs_tol=1e-9 * scale)


# --- the classes ---------------------------------------------------------------------------

from tweenlib.curves.cardinal import Cardinal, CatmullRom, KochanekBartels  # noqa: E402

alphas = st.sampled_from([0.0, 0.5, 1.0])
open_ends = st.sampled_from(["zero", "natural", "reflect"])
REF = [(0, 0), (1, 3), (4, 4), (6, 1), (7, 5)]


@given(points(2, min_size=2), alphas, open_ends)
def test_open_splines_pass_through_every_point_exactly(pts: list, alpha: float, ends: str) -> None:
    """spline(i) is P[i] to the last bit, for every point, alpha and end condition."""
    c = CatmullRom(pts, alpha=alpha, ends=ends)
    assert c.n_segments == len(pts) - 1
    for i, p in enumerate(pts):
        assert c(float(i)) == tuple(map(float, p))


@given(points(2, min_size=3), alphas)
def test_closed_splines_pass_through_every_point_and_wrap(pts: list, alpha: float) -> None:
    """Closed: n segments, spline(i) is P[i], spline(n) is P[0], spline_t wraps modulo n."""
    k = KochanekBartels(pts, tension=0.2, bias=-0.3, alpha=alpha, closed=True)
    n = len(pts)
    assert k.n_segments == n
    for i, p in enumerate(pts):
        assert k(float(i)) == tuple(map(float, p))
    assert k(float(n)) == tuple(map(float, pts[0]))
    np.testing.assert_allclose(k(n + 0.25), k(0.25), rtol=1e-12, atol=1e-6)


@given(points(2, min_size=3))
def test_interior_velocity_is_the_catmull_rom_formula(pts: list) -> None:
    """velocity(N) = (P[N+1] − P[N−1]) / 2 at every interior point (uniform)."""
    c = CatmullRom(pts)
    P = np.array(pts)
    scale = 1.0 + np.abs(P).max()
    for i in range(1, len(pts) - 1):
        expected = (P[i + 1] - P[i - 1]) / 2
        assert (c.outgoing[i] == expected).all() and (c.incoming[i] == expected).all()
        np.testing.assert_allclose(c.velocity(float(i)), expected, rtol=0, atol=1e-12 * scale)


@given(points(2, min_size=2), alphas, st.sampled_from(["zero", "natural", "reflect", "closed"]))
def test_kochanek_bartels_zero_is_catmull_rom_exactly(pts: list, alpha: float, ends: str) -> None:
    """T = C = B = 0 (and Cardinal tension 0) give Catmull-Rom bit for bit."""
    closed = ends == "closed"
    if closed and len(pts) < 3:
        return
    kw = {"alpha": alpha, "closed": closed, "ends": "zero" if closed else ends}
    cr = CatmullRom(pts, **kw)  # type: ignore[arg-type]
    for other in (KochanekBartels(pts, 0, 0, 0, **kw), Cardinal(pts, 0.0, **kw)):  # type: ignore[arg-type]
        assert (other.outgoing == cr.outgoing).all() and (other.incoming == cr.incoming).all()
        assert (other.coefficients == cr.coefficients).all()


@given(points(2, min_size=2), alphas)
def test_cardinal_tension_one_stops_at_every_point(pts: list, alpha: float) -> None:
    """tension = 1: zero velocity at every point."""
    c = Cardinal(pts, tension=1.0, alpha=alpha)
    for i in range(len(pts)):
        assert not any(c.velocity(float(i)))


@given(points(2, min_size=2, max_size=8), alphas)
def test_natural_ends_have_zero_acceleration(pts: list, alpha: float) -> None:
    """ends='natural': the second derivative is 0 at spline_t = 0 and n."""
    c = CatmullRom(pts, alpha=alpha, ends="natural")
    scale = 1.0 + np.abs(np.array(pts)).max()
    np.testing.assert_allclose(c.acceleration(0.0), 0.0, atol=1e-9 * scale)
    np.testing.assert_allclose(c.acceleration(float(c.n_segments)), 0.0, atol=1e-9 * scale)


def test_clamped_ends_take_the_given_velocities() -> None:
    """ends='clamped': velocity(0) and velocity(n) are the given end velocities."""
    c = Cardinal(REF, tension=0.3, ends="clamped", end_velocities=((2, -1), (0.5, 4)))
    assert c.velocity(0.0) == (2.0, -1.0)
    np.testing.assert_allclose(c.velocity(4.0), (0.5, 4.0), rtol=1e-14)


def test_zero_ends_stop_and_reflect_ends_do_not() -> None:
    """ends='zero' starts at rest; 'reflect' leaves along the first chord."""
    assert CatmullRom(REF).velocity(0.0) == (0.0, 0.0)
    assert CatmullRom(REF, ends="reflect").velocity(0.0) == (1.0, 3.0)


@pytest.mark.parametrize("alpha", [0.0, 0.5, 1.0])
def test_matches_scipy_cubic_hermite_with_our_velocities(alpha: float) -> None:
    """Positions and derivatives equal scipy's CubicHermiteSpline on x = 0..n−1."""
    from scipy.interpolate import CubicHermiteSpline

    rng = np.random.default_rng(3)
    P = np.cumsum(rng.normal(size=(9, 2)) * [3.0, 1.0], axis=0)
    c = KochanekBartels(P, tension=0.1, bias=0.2, alpha=alpha, ends="natural")
    t = rng.uniform(0, 8, 200)
    for i in range(8):  # one scipy piece per segment: its own end velocities
        ref = CubicHermiteSpline([i, i + 1], P[i : i + 2], [c.outgoing[i], c.incoming[i + 1]])
        m = (t >= i) & (t <= i + 1)
        for order, ours in enumerate((c(t[m]), c.velocity(t[m]), c.acceleration(t[m]))):
            np.testing.assert_allclose(ours, ref(t[m], order), rtol=0, atol=1e-12 * 30)
    if alpha == 0.0:  # uniform: one velocity per point, so one scipy spline for the whole
        whole = CubicHermiteSpline(np.arange(9), P, c.outgoing)
        np.testing.assert_allclose(c(t), whole(t), rtol=0, atol=1e-12 * 30)


def test_pinned_uniform_values() -> None:
    """Uniform Catmull-Rom values computed exactly with fractions (zero ends)."""
    c = CatmullRom(REF)
    np.testing.assert_allclose(c(1 / 3), (0.1111111111111111, 0.62962962962962965), rtol=1e-14)
    np.testing.assert_allclose(c(7 / 3), (4.7777777777777777, 3.0370370370370372), rtol=1e-14)
    np.testing.assert_allclose(c(3.7), (6.8784999999999998, 4.1675000000000004), rtol=1e-14)


def test_pinned_centripetal_values() -> None:
    """Centripetal values from the Barry–Goldman pyramid in 40-digit decimals."""
    c = CatmullRom(REF, alpha=0.5)
    np.testing.assert_allclose(c(1 + 1 / 3), (1.8922231875988416, 3.6179500040753325), rtol=1e-13)
    np.testing.assert_allclose(c(2.7), (5.5147929813295065, 1.5535139060728418), rtol=1e-13)


@given(points(2, min_size=2, max_size=8), alphas, st.lists(unit, max_size=20))
def test_scalar_path_equals_batch_path(pts: list, alpha: float, us: list) -> None:
    """Float in -> tuple out and array in -> rows out agree to 1e-12 (value, derivatives)."""
    closed = len(pts) > 2
    k = KochanekBartels(pts, tension=0.1, continuity=-0.2, bias=0.3, alpha=alpha, closed=closed)
    n = k.n_segments
    ts = [u * (n + 2.0) - 1.0 for u in us] if closed else [u * n for u in us]  # closed wraps
    arr = np.array(ts)
    scale = 1.0 + np.abs(np.array(pts)).max()
    for name in ("spline", "velocity", "acceleration"):
        fn = getattr(k, name)
        batch = fn(arr)
        assert batch.shape == (len(ts), 2)
        for t, row in zip(ts, batch, strict=True):
            scalar = fn(t)
            assert isinstance(scalar, tuple) and all(type(x) is float for x in scalar)
            np.testing.assert_allclose(scalar, row, rtol=0, atol=1e-12 * scale)


def test_continuity_orders_per_join() -> None:
    """Uniform joins are C1; TCB continuity != 0 makes them C0; centripetal ones stay G1."""
    assert CatmullRom(REF).continuity() == [1, 1, 1]
    assert CatmullRom(REF, closed=True).continuity() == [1, 1, 1, 1, 1]
    assert Cardinal(REF, tension=0.7).continuity() == [1, 1, 1]
    assert KochanekBartels(REF, continuity=0.5).continuity() == [0, 0, 0]
    assert KochanekBartels(REF, continuity=[0, 0, 0.5, 0, 0]).continuity() == [1, 0, 1]
    assert KochanekBartels(REF, tension=0.2, bias=0.9).continuity() == [1, 1, 1]
    # Non-uniform: outgoing and incoming differ by the spacing ratio, so the joins are G1
    # but only C0 in spline_t, except where both chords are equally long (the first join).
    centripetal = CatmullRom(REF, alpha=0.5)
    assert centripetal.continuity() == [1, 0, 0]
    assert centripetal.geometric_continuity() == [1, 1, 1]


@pytest.mark.parametrize("alpha", [0.5, 1.0])
def test_repeated_points_stay_finite_everywhere(alpha: float) -> None:
    """Repeated consecutive points: no NaN in values, derivatives or length."""
    pts = [(0, 0), (1, 1), (1, 1), (2, 0), (2, 0), (2, 0), (3, 1)]
    for c in (
        CatmullRom(pts, alpha=alpha, ends="natural"),
        KochanekBartels(pts, bias=0.5, alpha=alpha),
    ):
        t = np.linspace(0, c.n_segments, 301)
        for fn in (c.spline, c.velocity, c.acceleration):
            assert np.isfinite(fn(t)).all()
        assert np.isfinite(c.length)
        assert c(1.5) == (1.0, 1.0)  # the degenerate segment stands still


def test_points_of_any_dimension_and_kind() -> None:
    """1-D numbers, (n, 3) arrays, 5-D tuples and pygame Vector2s are all accepted."""
    one = CatmullRom([0, 1, 4, 9])
    assert one(1.0) == (1.0,) and one.dim == 1
    three = CatmullRom(np.arange(12.0).reshape(4, 3), alpha=0.5)
    assert three(2.0) == (6.0, 7.0, 8.0)
    five = Cardinal([tuple(range(i, i + 5)) for i in range(3)], tension=0.5)
    assert five.dim == 5
    pygame = pytest.importorskip("pygame")
    vec = CatmullRom([pygame.Vector2(0, 0), pygame.Vector2(3, 4), pygame.Vector2(6, 0)])
    assert vec(1.0) == (3.0, 4.0)


def test_bad_points_are_named() -> None:
    """Too few points, NaN coordinates and mixed dimensions raise ValueError naming points."""
    with pytest.raises(ValueError, match=r"CatmullRom needs at least 2 points, got 1"):
        CatmullRom([(0, 0)])
    with pytest.raises(ValueError, match=r"KochanekBartels needs at least 3 points, got 2"):
        KochanekBartels([(0, 0), (1, 1)], closed=True)
    with pytest.raises(ValueError, match=r"points\[1\] must be finite, got nan"):
        Cardinal([(0, 0), (1, float("nan")), (2, 2)])
    with pytest.raises(ValueError, match=r"points\[1\] must be finite, got .*inf"):
        CatmullRom(np.array([[0.0, 0.0], [np.inf, 1.0]]))
    with pytest.raises(ValueError, match=r"points mixes dimensions.*points\[2\]"):
        CatmullRom([(0, 0), (1, 1), (2, 2, 2)])


def test_bad_options_are_named() -> None:
    """Unknown ends (with close matches), clamped without velocities, bad alpha."""
    with pytest.raises(
        ValueError, match=r"ends must be one of .* got 'natual'; did you mean 'natural'"
    ):
        CatmullRom(REF, ends="natual")
    with pytest.raises(ValueError, match=r"ends='clamped' needs end_velocities"):
        CatmullRom(REF, ends="clamped")
    with pytest.raises(ValueError, match=r"end_velocities needs ends='clamped', got ends='zero'"):
        CatmullRom(REF, end_velocities=((0, 0), (0, 0)))
    with pytest.raises(ValueError, match=r"end_velocities\[1\] must have 2 coordinates"):
        CatmullRom(REF, ends="clamped", end_velocities=((0, 0), (0, 0, 1)))
    with pytest.raises(ValueError, match=r"end_velocities must be a pair"):
        CatmullRom(REF, ends="clamped", end_velocities=(0, 0, 0))
    with pytest.raises(ValueError, match=r"ends applies to open splines only"):
        CatmullRom(REF, closed=True, ends="natural")
    with pytest.raises(ValueError, match=r"alpha must be in \[0, 1\].*got 1.5"):
        CatmullRom(REF, alpha=1.5)
    with pytest.raises(TypeError, match=r"alpha must be a real number, got 'x'"):
        CatmullRom(REF, alpha="x")  # type: ignore[arg-type]


def test_bad_tcb_values_are_named() -> None:
    """TCB values of the wrong length or non-finite name the argument and both lengths."""
    with pytest.raises(
        ValueError, match=r"tension needs a scalar or one value per point: 5 points, got 3 values"
    ):
        KochanekBartels(REF, tension=[0, 0.1, 0.2])
    with pytest.raises(ValueError, match=r"continuity needs .* 5 points, got 6 values"):
        KochanekBartels(REF, continuity=[0] * 6)
    with pytest.raises(ValueError, match=r"bias must be finite, got nan"):
        KochanekBartels(REF, bias=float("nan"))
    with pytest.raises(ValueError, match=r"bias must be finite, got .*inf"):
        KochanekBartels(REF, bias=[0, 0, np.inf, 0, 0])
    with pytest.raises(ValueError, match=r"tension needs .* 5 points, got shape \(5, 1\)"):
        Cardinal(REF, tension=np.zeros((5, 1)))


def test_attributes_and_repr() -> None:
    """Options read back; repr rebuilds an equal spline."""
    k = KochanekBartels(REF, tension=[0, 0.5, 0, 0, 0], bias=0.25, alpha=0.5, ends="reflect")
    assert k.tension == (0.0, 0.5, 0.0, 0.0, 0.0) and k.bias == (0.25,) * 5
    assert k.continuity_values == (0.0,) * 5 and k.alpha == 0.5 and k.ends == "reflect"
    ns = {"KochanekBartels": KochanekBartels, "CatmullRom": CatmullRom, "Cardinal": Cardinal}
    for s in (
        k,
        CatmullRom(REF, ends="clamped", end_velocities=((1, 0), (0, 1))),
        Cardinal(REF, 0.5, closed=True),
    ):
        again = eval(repr(s), ns)
        assert (again.coefficients == s.coefficients).all()


@given(points(2, min_size=3, max_size=9), st.floats(0.0, 1.0), st.booleans())
def test_uniform_cardinal_joins_are_at_least_c1(pts: list, tension: float, closed: bool) -> None:
    """Uniform Cardinal / Catmull-Rom: one velocity per point, so every join is C1."""
    c = Cardinal(pts, tension=tension, closed=closed)
    assert min(c.continuity()) >= 1


def _polyline_crosses_itself(pts: np.ndarray) -> bool:
    """Whether two non-adjacent edges of a polyline properly cross (2-D)."""
    a, b = pts[:-1], pts[1:]
    r = b - a
    for i in range(len(r)):
        q, s = a[i + 2 :], r[i + 2 :]
        den = r[i, 0] * s[:, 1] - r[i, 1] * s[:, 0]
        d = q - a[i]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (d[:, 0] * s[:, 1] - d[:, 1] * s[:, 0]) / den
            u = (d[:, 0] * r[i, 1] - d[:, 1] * r[i, 0]) / den
        if ((t > 0) & (t < 1) & (u > 0) & (u < 1)).any():
            return True
    return False


def test_centripetal_removes_the_uniform_cusp_and_loop() -> None:
    """Close middle points: uniform gets a cusp or a self-loop in the middle segment,
    centripetal (alpha = 0.5) neither (Yuksel, Schaefer & Keyser 2011)."""
    t = np.linspace(1.0, 2.0, 801)
    cusp = [(0, 0), (1, 4), (1.2, 4), (2.2, 0)]
    speed = np.linalg.norm(CatmullRom(cusp).velocity(t), axis=1)
    assert speed.min() < 1e-9  # the uniform curve stops and turns back: a cusp
    assert np.linalg.norm(CatmullRom(cusp, alpha=0.5).velocity(t), axis=1).min() > 0.1
    loop = [(0, 0), (1, 4), (1.2, 4), (3.2, 0)]
    assert _polyline_crosses_itself(CatmullRom(loop)(t))
    assert not _polyline_crosses_itself(CatmullRom(loop, alpha=0.5)(t))


@given(far_points(6), st.sampled_from([0.0, 0.5]), st.booleans())
def test_far_from_the_origin_velocities_keep_the_precision(
    far: Any, alpha: float, closed: bool
) -> None:
    """At offsets up to 1e9, a TCB spline's points and velocities match ``splines`` on the
    shifted points to 1e-12 of the size (1e-6..1e6), natural and closed."""
    splines = pytest.importorskip("splines")
    chords = np.linalg.norm(np.diff(far.shifted, axis=0, append=far.shifted[:1]), axis=1)
    assume(chords.min() >= 1e-2 * far.size)  # the spacing divides by chords
    tcb = (0.3, -0.2, 0.1)
    ends = {} if closed else {"ends": "natural"}
    ours = KochanekBartels(far.absolute, *tcb, alpha=alpha, closed=closed, **ends)
    theirs = splines.KochanekBartels(
        far.shifted,
        tcb=tcb,
        alpha=alpha or None,
        endconditions="closed" if closed else "natural",
    )
    grid = np.asarray(theirs.grid)
    for i in range(ours.n_segments):
        width = grid[i + 1] - grid[i]
        for u in (0.0, 0.3, 0.9):
            x = grid[i] + u * width
            pos = np.asarray(ours(i + u)) - far.offset
            assert np.abs(pos - theirs.evaluate(x)).max() <= far.position_tol(1e-11)
            vel = np.asarray(ours.velocity(i + u))
            assert np.abs(vel - theirs.evaluate(x, 1) * width).max() <= 1e-11 * far.size


@given(far_points(5), st.sampled_from(["zero", "reflect", "natural"]))
def test_far_from_the_origin_end_conditions_keep_the_precision(far: Any, ends: str) -> None:
    """The end velocities (reflected phantoms included) far out match their closed forms on
    the shifted points: scipy's CubicHermiteSpline through them agrees to 1e-12 of the size."""
    from scipy.interpolate import CubicHermiteSpline

    Q = far.shifted
    V = np.empty_like(Q)
    V[1:-1] = (Q[2:] - Q[:-2]) / 2.0
    first, last = Q[1] - Q[0], Q[-1] - Q[-2]
    V[0], V[-1] = {
        "zero": (0.0 * first, 0.0 * last),
        "reflect": (first, last),
        "natural": ((3.0 * first - V[1]) / 2.0, (3.0 * last - V[-2]) / 2.0),
    }[ends]
    theirs = CubicHermiteSpline(np.arange(5.0), Q, V)
    ours = CatmullRom(far.absolute, ends=ends)
    t = np.linspace(0.0, 4.0, 17)
    assert np.abs(ours(t) - far.offset - theirs(t)).max() <= far.position_tol()
    for r in (1, 2):
        got = ours.velocity(t) if r == 1 else ours.acceleration(t)
        assert np.abs(got - theirs(t, r)).max() <= 1e-12 * far.size * 8.0**r
