"""Intersections: dhermes `bezier`'s fixtures and live results, closed forms, tangencies,
self-intersections, lines, segments, circles and refusals."""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

try:  # dhermes bezier, the live oracle, has no wheels for every Python (none for 3.13)
    import bezier
except ImportError:  # pragma: no cover - depends on the interpreter
    bezier = None
import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from tweenlib.curves import (
    BezierSpline,
    CatmullRom,
    CubicBezier,
    HermiteSpline,
    LinearBezier,
    QuadraticBezier,
    bezier_curve,
)
from tweenlib.curves._poly import bezier_from_power

needs_bezier = pytest.mark.skipif(bezier is None, reason="dhermes bezier is not installed")

small = st.floats(min_value=-10.0, max_value=10.0, allow_nan=False, allow_subnormal=False)
cubic_pts = st.lists(st.tuples(small, small), min_size=4, max_size=4)


def num(x: Any) -> float:
    """A fixture number: an int, a fraction string or a C99 hex float string."""
    if isinstance(x, str) and "0x" in x:
        return float.fromhex(x)
    return float(Fraction(x))


# Curves (x row, y row) and results from dhermes/bezier tests/functional/curves.json and
# curve_intersections.json (the ids are theirs; the coincident case 20 is the refusal
# test's).
CURVES = {
    1: ([0, "1/2", 1], [0, 1, 0]),
    2: (["9/8", "5/8", "1/8"], ["1/2", "-1/2", "1/2"]),
    3: ([0, "3/2", 3], [0, 3, 0]),
    4: ([3, "21/8", "-3/4"], ["3/2", "-29/32", "39/16"]),
    5: ([0, "1/2", 1], ["3/4", "-1/4", "3/4"]),
    6: ([0, "1/2", 1], [1, 0, 1]),
    7: ([0, "1/2", 1], ["17/64", "15/64", "17/64"]),
    8: ([0, 1], ["3/8", "3/8"]),
    9: (["1/2", "1/2"], [0, "3/4"]),
    10: ([0, "9/2", 9], [0, 9, 0]),
    11: ([0, 6], [8, 0]),
    13: ([0, "1/4", "1/2", "3/4", 1], [0, 2, -2, 2, 0]),
    14: ([0, "3/8", "3/4"], [0, "3/4", "3/8"]),
    15: (["1/4", "5/8", 1], ["5/8", "1/4", 1]),
    16: (["1/4", "5/8", 1], ["9/16", "3/16", "15/16"]),
    17: ([11, 7, 3], [8, 10, 4]),
    18: ([1, "3/2", 2], [0, -1, 0]),
    19: ([2, "3/2", 1], [0, 1, 0]),
    20: ([1, -1, 1], [0, "1/4", "1/2"]),
    21: (["-1/8", "1/2", "9/8"], ["-9/32", "41/32", "-9/32"]),
    22: (["25/16", "-25/16", "25/16"], ["-1/16", "1/4", "9/16"]),
    23: ([3, 8], ["9/2", "9/2"]),
    24: (["1/4", "3/4", "5/4"], ["3/8", "7/8", "-5/8"]),
    25: ([0, "1/4", "3/4", 1], ["1/2", 1, "3/2", "1/2"]),
    26: (["3/8", "17/8", "31/8", "45/8"], [7, 8, 0, 1]),
    27: (["1/8", "3/8", "5/8", "7/8"], ["1/4", "3/4", 0, "3/16"]),
    28: ([0, "-1/2", 1], [0, "3/2", 1]),
    29: ([-1, "1/2", 0], [1, "1/2", 2]),
    30: (["1/2", "-1/4"], ["1/2", "5/4"]),
    31: (["1/4", "49/4"], ["67/4", "3/4"]),
    38: (["1/2", "5/4", 2], ["1/8", "-1/4", "1/2"]),
    39: (["1/2", 1, "3/2"], ["-1/8", "1/8", "-1/8"]),
    40: (
        ["-0x1.1f2347525aff1p-2", "-0x1.3912a66009422p-2"],
        ["-0x1.b10f43da717d8p-3", "-0x1.263d62f131d03p-4"],
    ),
    42: ([0, "-1/2", "-1/4", "-3/32"], [2, 1, "3/4", "53/64"]),
    43: (["-3/32", "1/16", "1/8", "-3/4"], ["53/64", "29/32", "21/16", "13/8"]),
    44: ([0, "-1/4", "-5/16", "-75/256"], [2, "3/2", "19/16", "517/512"]),
    45: (["-75/256", "-35/128", "-11/64", "-3/32"], ["517/512", "213/256", "101/128", "53/64"]),
    46: (["-3/32", "-1/64", "5/128", "-9/256"], ["53/64", "111/128", "253/256", "583/512"]),
    47: (["-9/256", "-7/64", "-5/16", "-3/4"], ["583/512", "165/128", "47/32", "13/8"]),
    41: (
        ["-0x1.25a8a28e98475p-2", "-0x1.7daf3df0a049ep-2"],
        ["-0x1.692bd46818fe8p-3", "-0x1.1361ffff031f1p-2"],
    ),
}
H = {  # the long hex parameters of the fixtures
    "a": "0x1.b7537f52e7c79p-3",
    "b": "0x1.d22b202b460e2p-1",
    "c": "0x1.36fa590b4b85dp-3",
    "d": "0x1.b24169bd2d1e9p-1",
    "e": "0x1.3e7b70cac040dp-2",
    "f": "0x1.60c2479a9fdfap-1",
    "g": "0x1.8722191a02d61p-4",
    "h": "0x1.4f1bbcdcbfa54p-1",
    "i": "0x1.61c8864680b58p-2",
    "j": "0x1.cf1bbcdcbfa54p-1",
    "k": "0x1.6940d6d73455ap-3",
    "l": "0x1.3f4963e3cc843p-1",
    "m": "0x1.816d383866f7ap-2",
    "n": "0x1.a5afca4a32eaap-1",
}
# (id, curve1, curve2, kind, curve1 params, curve2 params)
FIXTURES = [
    (1, 1, 2, "standard", ["a", "b"], ["b", "a"]),
    (2, 3, 4, "standard", ["1/4", "7/8"], ["3/4", "1/4"]),
    (3, 1, 5, "standard", ["1/4", "3/4"], ["1/4", "3/4"]),
    (4, 1, 6, "tangent", ["1/2"], ["1/2"]),
    (5, 1, 7, "standard", ["c", "d"], ["c", "d"]),
    (6, 1, 8, "standard", ["1/4", "3/4"], ["1/4", "3/4"]),
    (7, 1, 9, "standard", ["1/2"], ["2/3"]),
    (8, 10, 11, "standard", ["1/3"], ["1/2"]),
    (9, 8, 9, "standard", ["1/2"], ["1/2"]),
    (10, 1, 13, "standard", [0, "e", "f", 1], [0, "e", "f", 1]),
    (11, 14, 15, "tangent", ["2/3"], ["1/3"]),
    (12, 14, 16, "standard", ["1/2", "5/6"], ["1/6", "1/2"]),
    (13, 10, 17, "standard", ["1/3"], [1]),
    (14, 1, 18, "tangent", [1], [0]),
    (15, 1, 19, "standard", [1], [1]),
    (16, 1, 20, "standard", ["g", "1/4", "h", 1], ["i", "3/4", "j", 0]),
    (17, 20, 21, "standard", [0, "i", "3/4", "j"], ["9/10", "k", "3/10", "l"]),
    (18, 21, 22, "standard", ["k", "3/10", "l", "9/10"], ["m", "7/10", "n", "1/10"]),
    (19, 10, 23, "tangent", ["1/2"], ["3/10"]),
    (21, 15, 25, "standard", ["0x1.b7b348cf939b9p-1"], ["0x1.bf3536665a0cdp-1"]),
    (
        22,
        11,
        26,
        "standard",
        ["0x1.d39ac3cd22113p-4", "1/2", "0x1.c58ca7865bbdep-1"],
        ["0x1.e3aae41e04b98p-5", "1/2", "0x1.e1c551be1fb46p-1"],
    ),
    (
        23,
        8,
        27,
        "standard",
        ["0x1.ae0b02accd842p-3", "0x1.cb0f15070e256p-2"],
        ["0x1.d01d5c7779605p-4", "0x1.b969715ebd872p-2"],
    ),
    (24, 28, 29, "tangent", ["1/2"], ["1/2"]),
    (25, 29, 30, "standard", ["1/2"], ["2/3"]),
    (26, 8, 23, "no-intersection", [], []),
    (27, 11, 31, "no-intersection", [], []),
    (31, 38, 39, "tangent", ["1/3"], ["1/2"]),
    (32, 40, 41, "no-intersection", [], []),
    # on one algebraic curve, but sharing no stretch within [0, 1]: isolated points
    (33, 42, 43, "end-to-end", ["0x1.04c1661157396p-2", 1], ["0x1.7d9f4cf754635p-1", 0]),
    (34, 44, 45, "end-to-end", [1], [0]),
    (35, 46, 47, "end-to-end", [1], [0]),
]


def fixture_curve(key: int) -> Any:
    xs, ys = CURVES[key]
    return bezier_curve([(num(x), num(y)) for x, y in zip(xs, ys, strict=True)])


def param(x: Any) -> float:
    return num(H.get(x, x)) if isinstance(x, str) else float(x)


@pytest.mark.parametrize("case", FIXTURES, ids=lambda c: f"{c[0]}-{c[3]}")
def test_dhermes_bezier_fixtures_to_1e_12(case: Any) -> None:
    """Every fixture of dhermes bezier's curve intersections (tangencies too) to 1e-12."""
    _, k1, k2, _, p1, p2 = case
    got = fixture_curve(k1).intersections(fixture_curve(k2))
    want = sorted(zip(map(param, p1), map(param, p2), strict=True))
    assert len(got) == len(want), (got, want)
    for (s, t), (s0, t0) in zip(got, want, strict=True):
        assert abs(s - s0) <= 1e-12 and abs(t - t0) <= 1e-12
        assert type(s) is float and type(t) is float


def test_curves_sharing_a_stretch_are_refused() -> None:
    """Coincident curves (fixture 20: #1 on [1/4, 1] is #24 on [0, 3/4]) are refused."""
    with pytest.raises(ValueError, match="overlap along a stretch"):
        fixture_curve(1).intersections(fixture_curve(24))


def clean_hits(a: Any, b: Any, hits: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """The hits where the curves cross at a clear angle (|sin| > 0.01)."""
    out = []
    for s, t in hits:
        va, vb = np.array(a.velocity(s)), np.array(b.velocity(t))
        norm = np.linalg.norm(va) * np.linalg.norm(vb)
        if norm > 0 and abs(va[0] * vb[1] - va[1] * vb[0]) > 0.01 * norm:
            out.append((s, t))
    return out


def spread(pts: Any) -> bool:
    """Control points pairwise apart by 1% of the size (no stops, folds or points)."""
    arr = np.array(pts)
    size = float(np.ptp(arr, axis=0).max())
    apart = np.linalg.norm(arr[:, None] - arr[None], axis=2)[np.triu_indices(len(pts), 1)]
    lean = float(np.ptp(arr, axis=0).min())  # not along one axis-parallel line either
    return size > 1e-3 and bool(apart.min() > 1e-2 * size) and lean > 1e-2 * size


@needs_bezier
@settings(max_examples=40, deadline=None)
@given(cubic_pts, cubic_pts)
def test_random_cubics_agree_with_dhermes_bezier(p: Any, q: Any) -> None:
    """Random cubic pairs: every clean crossing of either library is found by the other
    (away from the ends, where theirs may miss a meeting of end points that ours finds)."""
    a, b = CubicBezier(*p), CubicBezier(*q)
    size = max(np.ptp(np.array(p + q), axis=0).max(), 1e-9)
    assume(spread(p) and spread(q))
    try:
        ours = a.intersections(b)
        theirs_arr = bezier.Curve(np.asfortranarray(np.array(p).T), 3).intersect(
            bezier.Curve(np.asfortranarray(np.array(q).T), 3)
        )
    except (ValueError, NotImplementedError):  # near-coincident: either may refuse
        assume(False)
        return
    theirs = [tuple(x) for x in theirs_arr.T.tolist()]
    for s, t in ours:  # every answer of ours is a meeting point
        assert math.dist(a(s), b(t)) <= 1e-10 * size
    for s, t in clean_hits(a, b, theirs):
        assert any(abs(s - s2) <= 1e-9 and abs(t - t2) <= 1e-9 for s2, t2 in ours)
    inner = [(s, t) for s, t in ours if 1e-6 < s < 1 - 1e-6 and 1e-6 < t < 1 - 1e-6]
    for s, t in clean_hits(a, b, inner):  # (ends meeting ends: theirs may drop some)
        assert any(abs(s - s2) <= 1e-9 and abs(t - t2) <= 1e-9 for s2, t2 in theirs)


@settings(max_examples=25, deadline=None)
@given(cubic_pts, st.floats(0.1, 0.9))
def test_a_curve_touches_its_mirror_image_at_the_mirror_point(p: Any, t0: float) -> None:
    """Mirrored across its tangent line at t0, a cubic touches itself there: found to 1e-12."""
    a = CubicBezier(*p)
    k = a.curvature(t0)
    size = float(np.ptp(np.array(p), axis=0).max())
    assume(size > 1e-2 and abs(k) * size > 0.05 and np.linalg.norm(a.velocity(t0)) > 0.05 * size)
    o, d = np.array(a(t0)), np.array(a.tangent(t0))
    rel = np.array(p) - o
    mirrored = o + 2.0 * np.outer(rel @ d, d) - rel
    b = CubicBezier(*mirrored)
    hits = a.intersections(b)
    assert any(abs(s - t0) <= 1e-12 and abs(t - t0) <= 1e-12 for s, t in hits), hits


def test_parabolas_touching_at_their_vertex() -> None:
    """y = x² and y = −x² + 0 touch at the origin: t = 1/2 on both, exactly to 1e-12."""
    up = QuadraticBezier((-1, 1), (0, -1), (1, 1))
    down = QuadraticBezier((-2, -4), (0, 4), (2, -4))
    assert up.intersections(down) == [(0.5, 0.5)]


@settings(max_examples=20)
@given(st.floats(-1e6, 1e6), st.floats(-1e6, 1e6))
def test_intersections_move_with_the_curves(dx: float, dy: float) -> None:
    """Translating both curves leaves the parameters where they were (to 1e-9)."""
    p = [(0.0, 0.0), (1.0, 3.0), (2.0, -2.0), (3.0, 1.0)]
    q = [(0.0, 1.0), (1.0, -2.0), (2.0, 3.0), (3.0, 0.0)]
    base = CubicBezier(*p).intersections(CubicBezier(*q))
    moved = CubicBezier(*((x + dx, y + dy) for x, y in p)).intersections(
        CubicBezier(*((x + dx, y + dy) for x, y in q))
    )
    assert len(base) == len(moved) == 3
    np.testing.assert_allclose(moved, base, atol=1e-9)


def test_swapping_the_curves_swaps_the_parameters() -> None:
    """b.intersections(a) is a.intersections(b) with each pair swapped."""
    a = CubicBezier((0, 0), (1, 3), (2, -2), (3, 1))
    b = QuadraticBezier((0, 1), (1.5, -3), (3, 1))
    assert sorted((t, s) for s, t in b.intersections(a)) == sorted(a.intersections(b))


@needs_bezier
def test_spline_spline_intersections_in_spline_t() -> None:
    """Two splines: spline_t on both, every hit a meeting point, matching segment by segment."""
    a = CatmullRom([(0, 0), (2, 3), (4, -1), (6, 2), (8, 0)])
    b = HermiteSpline([(0, 2), (4, -2), (8, 2)], [(4, -2), (4, 0), (4, 2)])
    hits = a.intersections(b)
    want = []
    for i, sa in enumerate(a.segments):
        for j, sb in enumerate(b.segments):
            ca, cb = sa.to_bezier().points, sb.to_bezier().points
            r = bezier.Curve(np.asfortranarray(ca.T), 3).intersect(
                bezier.Curve(np.asfortranarray(cb.T), 3)
            )
            want += [(i + s, j + t) for s, t in r.T.tolist()]
    want = sorted(set((round(s, 9), round(t, 9)) for s, t in want))
    assert len(hits) == len(want) == 2
    np.testing.assert_allclose(hits, want, atol=1e-9)
    for s, t in hits:
        assert math.dist(a(s), b(t)) <= 1e-12 * 8


def nodal_cubic() -> CubicBezier:
    """(τ² − 1, τ³ − τ) for τ = 4u − 2: it crosses itself at τ = ±1, i.e. u = 1/4, 3/4."""
    x = np.polynomial.polynomial.polypow([-2.0, 4.0], 2)
    x[0] -= 1.0
    tau = np.array([-2.0, 4.0, 0.0, 0.0])
    y = np.polynomial.polynomial.polypow([-2.0, 4.0], 3) - tau
    coef = np.zeros((1, 4, 2))
    coef[0, :3, 0], coef[0, :, 1] = x, y
    return CubicBezier(*bezier_from_power(coef)[0])


def test_nodal_cubic_crosses_itself_at_a_quarter_and_three_quarters() -> None:
    """The closed form of the nodal cubic: one self-crossing at (1/4, 3/4) to 1e-12."""
    [(s, t)] = nodal_cubic().self_intersections()
    assert abs(s - 0.25) <= 1e-12 and abs(t - 0.75) <= 1e-12


def polyline_crossings(pts: Any) -> list[tuple[int, int]]:
    """Crossings ``(i, j)`` of pieces i < j − 1 of a dense polyline with itself, brute force."""
    n, found = len(pts) - 1, []
    for i in range(n):
        p, r = pts[i], pts[i + 1] - pts[i]
        q, s = pts[i + 2 : -1], pts[i + 3 :] - pts[i + 2 : -1]
        den = r[0] * s[:, 1] - r[1] * s[:, 0]
        w = q - p
        with np.errstate(divide="ignore", invalid="ignore"):
            a = (w[:, 0] * s[:, 1] - w[:, 1] * s[:, 0]) / den
            b = (w[:, 0] * r[1] - w[:, 1] * r[0]) / den
        skew = np.abs(den) > 1e-9 * np.hypot(*r) * np.hypot(s[:, 0], s[:, 1])  # not collinear
        hit = skew & (a >= 0) & (a < 1) & (b >= 0) & (b < 1)
        found += [(i, i + 2 + int(j)) for j in np.flatnonzero(hit)]
    return found


def test_a_figure_eight_spline_crosses_itself_once_per_brute_force() -> None:
    """A closed figure-eight Catmull-Rom: as many crossings as a dense polyline shows."""
    s = CatmullRom([(0, 0), (2, 2), (4, 0), (2, -2), (0, 0.3), (-2, 2), (-4, 0), (-2, -2)],
                   closed=True)  # fmt: skip
    hits = s.self_intersections()
    pts = s.sample(4001, by="t")
    assert len(hits) == len(polyline_crossings(pts)) >= 1
    for t1, t2 in hits:
        assert t1 < t2 and math.dist(s(t1), s(t2)) <= 1e-12 * 8


@settings(max_examples=15, deadline=None)
@given(st.lists(st.tuples(small, small), min_size=4, max_size=5, unique=True))
def test_self_intersections_match_a_dense_polyline(pts: Any) -> None:
    """Random open Catmull-Roms: each self-crossing found is a meeting point, and each
    crossing of a dense polyline (1,500 pieces a segment) has one found next to it."""
    s = CatmullRom(pts)
    size = float(np.ptp(np.array(pts), axis=0).max())
    assume(size > 1.0)
    try:
        hits = s.self_intersections()
    except ValueError:  # a spline folding back along itself
        assume(False)
        return
    for t1, t2 in hits:
        assert t1 < t2 and math.dist(s(t1), s(t2)) <= 1e-10 * size
    m = 1500 * s.n_segments
    h = s.n_segments / m
    for i, j in polyline_crossings(s.sample(m + 1, by="t")):
        assert any(abs(t1 - i * h) <= 2 * h and abs(t2 - j * h) <= 2 * h for t1, t2 in hits)


def test_a_cusp_is_not_a_self_intersection() -> None:
    """A cubic with a cusp (zero speed) does not cross itself: nothing reported."""
    assert CubicBezier((0, 0), (1, 1), (0, 1), (1, 0)).self_intersections() == []


def test_line_through_a_parabola_closed_form() -> None:
    """y = x² (t ↦ x = 2t − 1) meets y = 1/4 at x = ±1/2: t = 1/4, 3/4; s along the line."""
    c = QuadraticBezier((-1, 1), (0, -1), (1, 1))
    assert c.intersect_line((0, 0.25), (2, 0)) == [(0.25, -0.25), (0.75, 0.25)]
    assert c.intersect_line((0, 0), (1, 0)) == [(0.5, 0.0)]  # tangent at the vertex
    assert c.intersect_line((0, -0.1), (1, 0)) == []


@settings(max_examples=40, deadline=None)
@given(cubic_pts, st.tuples(small, small), st.floats(0.0, math.pi))
def test_line_hits_lie_on_the_line_and_count_sign_changes(p: Any, q: Any, ang: float) -> None:
    """Random cubic and line: each hit is on both; as many hits as sign changes of f."""
    c = CubicBezier(*p)
    d = (math.cos(ang), math.sin(ang))
    rel = np.array(p) - np.array(q)
    assume(np.abs(d[0] * rel[:, 1] - d[1] * rel[:, 0]).max() > 1e-6)  # not along the line
    hits = c.intersect_line(q, d)
    size = max(float(np.ptp(np.array(p), axis=0).max()), 1.0)
    for t, s in hits:  # (a curve lying along the line is refused: the last test)
        assert math.dist(c(t), (q[0] + s * d[0], q[1] + s * d[1])) <= 1e-11 * size * 10
    u = np.linspace(0, 1, 20001)
    rel = c(u) - np.array(q)
    f = d[0] * rel[:, 1] - d[1] * rel[:, 0]
    assume(np.abs(f).min() > 1e-4 * size)  # no tangency nor end on the line
    assert len(hits) == int(np.sum(np.sign(f[1:]) != np.sign(f[:-1])))


def test_segment_keeps_s_in_the_unit_interval() -> None:
    """A segment only reports crossings between its ends; s is the fraction along it."""
    c = QuadraticBezier((-1, 1), (0, -1), (1, 1))
    assert c.intersect_segment((0, 0.25), (1, 0.25)) == [(0.75, 0.5)]
    assert c.intersect_segment((2, 0.25), (3, 0.25)) == []


def test_circle_closed_forms() -> None:
    """A chord of the unit circle, and a line tangent to it at its midpoint."""
    chord = LinearBezier((-2, 0.6), (2, 0.6))
    [(t1, a1), (t2, a2)] = chord.intersect_circle((0, 0), 1.0)
    assert abs(t1 - 0.3) <= 1e-12 and abs(t2 - 0.7) <= 1e-12
    assert abs(a1 - (math.pi - math.asin(0.6))) <= 1e-12 and abs(a2 - math.asin(0.6)) <= 1e-12
    tangent = LinearBezier((1e6 - 3, 1e6 + 1), (1e6 + 3, 1e6 + 1))
    [(t, a)] = tangent.intersect_circle((1e6, 1e6), 1.0)
    assert abs(t - 0.5) <= 1e-12 and abs(a - math.pi / 2) <= 1e-9


@settings(max_examples=40, deadline=None)
@given(cubic_pts, st.tuples(small, small), st.floats(0.5, 8.0))
def test_circle_hits_are_at_radius_r(p: Any, c: Any, r: float) -> None:
    """Each circle hit is r from the centre, at the angle reported."""
    curve = CubicBezier(*p)
    for t, ang in curve.intersect_circle(c, r):
        x, y = curve(t)
        assert abs(math.hypot(x - c[0], y - c[1]) - r) <= 1e-10 * max(r, 10.0)
        assert abs(math.atan2(y - c[1], x - c[0]) - ang) <= 1e-12


def test_closed_splines_report_the_start_as_zero() -> None:
    """A closed spline's start and closing end are one point: reported once, at 0."""
    sq = BezierSpline([(0, 0), (2, 0), (2, 2), (0, 2)], degree=1, closed=True)
    np.testing.assert_allclose(sq.intersect_line((0, 0), (1, 1)), [(0, 0), (2, 2)], atol=1e-15)


def test_bad_input_is_refused_with_the_argument_named() -> None:
    """3-D curves, non-curves, a zero direction, r <= 0, a line along the curve: refused."""
    space = CubicBezier((0, 0, 0), (1, 1, 0), (2, 0, 1), (3, 1, 1))
    flat = CubicBezier((0, 0), (1, 1), (2, 0), (3, 1))
    with pytest.raises(ValueError, match=r"the curve must be a 2-D curve.*3-D"):
        space.self_intersections()
    with pytest.raises(ValueError, match="other must be a 2-D curve"):
        flat.intersections(space)
    with pytest.raises(TypeError, match="other must be a Curve or Spline"):
        flat.intersections([(0, 0), (1, 1)])  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="direction must not be zero"):
        flat.intersect_line((0, 0), (0, 0))
    with pytest.raises(ValueError, match="b must differ from a"):
        flat.intersect_segment((1, 1), (1, 1))
    with pytest.raises(ValueError, match="r must be > 0"):
        flat.intersect_circle((0, 0), 0.0)
    with pytest.raises(ValueError, match="center must have 2 coordinates"):
        flat.intersect_circle((0, 0, 0), 1.0)
    with pytest.raises(ValueError, match="lies along the line"):
        LinearBezier((0, 0), (1, 1)).intersect_line((2, 2), (1, 1))
