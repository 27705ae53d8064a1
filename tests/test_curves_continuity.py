"""Continuity at joins: C^k and G^k on straight, degenerate and near-degenerate joins."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from tweenlib.curves import BezierSpline, BSpline, CatmullRom, CubicBezier


@pytest.mark.parametrize("offset", [0.0, 2.0**20, 2.0**30])
@pytest.mark.parametrize("scale", [2.0**-20, 1.0, 2.0**20])
def test_a_straight_b_spline_is_c2_and_g2(offset: float, scale: float) -> None:
    """A cubic B-spline on collinear points is C2 and G2 (curvature 0 on both sides), at
    every scale and far from the origin, even with uneven spacing of the points. (Powers of
    two: the points stay exactly collinear at the offset.)"""
    x = np.array([0.0, 1.0, 3.0, 3.5, 6.0, 7.0, 11.0]) * scale
    P = np.column_stack([x, 0.5 * x]) + offset
    b = BSpline(P)
    assert b.continuity() == [2, 2, 2]
    assert b.geometric_continuity() == [2, 2, 2]
    assert float(np.abs(b.curvature(np.linspace(0.0, 4.0, 9))).max()) <= 1e-9 / scale


def test_a_straight_spline_with_changing_speed_is_g2_not_c1() -> None:
    """Collinear Bezier segments at different speeds: C0 only, but G2 (a line is a line)."""
    s = BezierSpline([(0, 0), (1, 1), (2, 2), (3, 3), (5, 5), (8, 8), (9, 9)])
    assert s.continuity() == [0]
    assert s.geometric_continuity() == [2]


def test_a_cusp_at_a_join_is_c1_but_only_g0() -> None:
    """Both velocities zero at the join, leaving back the way it came: C1 (0 = 0) but the
    tangent flips, so G0; the old rule "G^k >= C^k" called it G1."""
    s = BezierSpline([(0, 0), (1, 0), (2, 0), (2, 0), (2, 0), (1, 1), (0, 2)])
    assert s.velocity(1.0) == (0.0, 0.0)
    assert s.continuity()[0] >= 1
    assert s.geometric_continuity() == [0]


def test_a_stop_at_a_join_keeps_g1_by_the_limit_tangents() -> None:
    """A handle folded onto its knot (velocity 0 on one side): the limit tangent there is
    along the curve, so a join that continues straight on is G1, and G2 when both sides
    are straight; a real corner stays G0."""
    straight = BezierSpline([(0, 0), (1, 0), (2, 0), (3, 0), (3, 0), (5, 0), (6, 0)])
    assert straight.continuity() == [0] and straight.geometric_continuity() == [2]
    bend = BezierSpline([(0, 0), (1, 1), (2, 0), (3, 0), (3, 0), (5, 0), (6, 1)])
    assert bend.geometric_continuity() == [1]
    corner = BezierSpline([(0, 0), (1, 1), (2, 0), (3, 0), (3, 0), (3, 2), (4, 3)])
    assert corner.geometric_continuity() == [0]


@pytest.mark.parametrize("tiny", [1e-14, 1e-11])
def test_a_near_degenerate_handle_counts_as_a_stop(tiny: float) -> None:
    """A handle shorter than rtol × size points nowhere in particular: the join is judged
    by the limit tangent, as for an exact stop (G1), not by the handle's noise direction."""
    s = BezierSpline([(0, 0), (1, 1), (2, 0), (3, 0), (3, -tiny), (5, 0), (6, 1)])
    assert s.geometric_continuity() == [1]


def test_a_long_handle_decides_the_tangent() -> None:
    """A perpendicular handle well above the tolerance is a real corner: G0."""
    s = BezierSpline([(0, 0), (1, 1), (2, 0), (3, 0), (3, -1e-3), (5, 0), (6, 1)])
    assert s.geometric_continuity() == [0]


@given(
    st.sampled_from([1e-6, 1e-3, 1.0, 1e3, 1e6]),
    st.sampled_from([0.0, 1e4, -1e7, 1e9]),
    st.integers(0, 2**31 - 1),
)
# 1e-6 at 1e9: the points round to a grid of 0.119 units of the shape (ulp(1e9) = 1.19e-7),
# here to small integers whose spline is exactly G2 at join 0 (equal normal accelerations),
# which P's is not.
@example(1e-6, 1e9, 405)
# and here two control points round to one point, and the knot between them is a cusp (G0)
@example(1e-6, 1e9, 6431)
def test_orders_do_not_depend_on_scale_or_position(scale: float, offset: float, seed: int) -> None:
    """Scaling a spline and moving it far out changes none of its C^k and G^k orders.

    The reference is the shape the moved points carry, brought back to unit size at the
    origin (``M − offset`` is exact or rounds by an ulp of the size, ``/ scale`` by an ulp):
    far out and small, rounding moves the points themselves by up to ``ulp(offset) / 2``,
    a whole 6 % of a 1e-6 shape at 1e9, so ``P``'s own orders are not in the points any more
    and no tolerance can recover them.
    """
    rng = np.random.default_rng(seed)
    P = rng.normal(size=(6, 2))
    P[3] = P[2] + 0.5 * (P[2] - P[1])  # a straight stretch: a C1/G1 join, not a corner
    M = P * scale + offset
    ref = CatmullRom((M - offset) / scale)
    moved = CatmullRom(M)
    assert moved.continuity() == ref.continuity()
    assert moved.geometric_continuity() == ref.geometric_continuity()
    if np.spacing(abs(offset)) <= 1e-12 * scale:  # the points carry P's shape to 1e-12
        assert ref.geometric_continuity() == CatmullRom(P).geometric_continuity()
    b_moved = BSpline(M)
    assert b_moved.continuity() == BSpline(P).continuity() == [2, 2]  # C2 at every knot
    # G2 where the speed is not zero; rounding may make two control points equal and the
    # knot between them a cusp (zero speed, the tangent reversing): the rounded shape's
    assert b_moved.geometric_continuity() == BSpline((M - offset) / scale).geometric_continuity()
    if np.spacing(abs(offset)) <= 1e-12 * scale:
        assert b_moved.geometric_continuity() == [2, 2]


def test_split_curves_are_c2_and_g2_at_their_join() -> None:
    """The two halves of one cubic meet C2 at an even split and G2 at an uneven one."""
    c = CubicBezier((0, 0), (1, 3), (4, 3), (5, 0))
    even = BezierSpline(list(c.split(0.5)))
    uneven = BezierSpline(list(c.split(0.3)))
    assert even.continuity() == [2] and even.geometric_continuity() == [2]
    assert uneven.continuity() == [0] and uneven.geometric_continuity() == [2]
