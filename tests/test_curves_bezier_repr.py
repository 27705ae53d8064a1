"""Every BezierSpline, however made, has a repr that rebuilds it: the same control points,
keyframe times and closedness to the bit; the same coefficients to the bit when it was made
from control points, to the documented rounding when split, reversed or converted. to_dict
through JSON rebuilds it the same way."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from tweenlib.curves import BezierSpline, CatmullRom, from_dict

EPS = 2.0**-52
small = st.floats(-100.0, 100.0, allow_subnormal=False)


def bits(a: Any) -> bytes:
    return np.ascontiguousarray(a, dtype=np.float64).tobytes()


def assert_rebuilt(b: Any, s: BezierSpline, exact: bool, scale: float) -> None:
    """``b`` is ``s`` again: control points, knots, times and closedness to the bit; the
    coefficients to the bit (``exact``) or within the repr docstring's bound, ``scale`` the
    largest control-point coordinate of ``s`` and of the splines it was cut from."""
    assert type(b) is BezierSpline
    assert b.closed == s.closed and b.n_segments == s.n_segments and b.degree == s.degree
    for name in ("control_points", "knots", "times"):
        assert bits(getattr(b, name)) == bits(getattr(s, name)), name
    if exact:
        assert bits(b.coefficients) == bits(s.coefficients)
    else:
        bound = 4.0 ** (s.degree + 1) * EPS * scale
        err = float(np.abs(b.coefficients - s.coefficients).max())
        assert err <= bound, (err, bound)
    t = np.linspace(0.0, s.n_segments, 9)
    assert np.allclose(b(t), s(t), rtol=0.0, atol=1e-9 * (1.0 + np.abs(s.control_points).max()))


def assert_described(s: BezierSpline, exact: bool, scale: float = 0.0) -> None:
    scale = max(scale, float(np.abs(s.control_points).max()))
    assert_rebuilt(eval(repr(s), {"BezierSpline": BezierSpline}), s, exact, scale)
    d = s.to_dict()
    assert d["kind"] == "bezier_spline" and d["version"] == 1
    assert_rebuilt(from_dict(json.loads(json.dumps(d))), s, exact, scale)


@st.composite
def bezier_splines(draw: Any) -> BezierSpline:
    """A random BezierSpline of degree 1..5 (the flat constructor for 1..3, from_segments
    beyond), open or closed, with or without times, possibly far from the origin."""
    degree = draw(st.integers(1, 5))
    n_seg = draw(st.integers(1, 4))
    closed = draw(st.booleans()) and degree * n_seg >= 2
    offset = draw(st.sampled_from([0.0, 1e3, 1e6]))
    count = degree * n_seg + (0 if closed else 1)
    pts = np.array(draw(st.lists(st.tuples(small, small), min_size=count, max_size=count)))
    pts = pts + offset
    steps = draw(st.lists(st.floats(0.1, 5.0), min_size=n_seg, max_size=n_seg))
    times = np.cumsum([draw(small), *steps]).tolist() if draw(st.booleans()) else None
    if degree <= 3 and draw(st.booleans()):
        return BezierSpline(pts, degree, closed=closed, times=times)
    ring = np.vstack([pts, pts[:1]]) if closed else pts
    ctrl = np.stack([ring[degree * i : degree * i + degree + 1] for i in range(n_seg)])
    return BezierSpline.from_segments(ctrl, closed=closed, times=times)


def edited(draw: Any, s: BezierSpline) -> tuple[BezierSpline, bool, float]:
    """``s`` split (either half) or reversed up to three times; whether it is still made
    from its control points alone (no edit); the largest control-point coordinate of every
    spline on the way."""
    steps = draw(st.integers(0, 3))
    scale = float(np.abs(s.control_points).max())
    for _ in range(steps):
        scale = max(scale, float(np.abs(s.control_points).max()))
        if draw(st.booleans()) or s.n_segments * 1.0 <= 0.02:
            s = s.reversed()
            continue
        cut = draw(st.floats(0.01, s.n_segments - 0.01))
        try:
            halves = s.split(cut)
        except ValueError as exc:  # a cut whose time rounds onto a knot's is refused
            assert "spline_t" in str(exc)
            continue
        s = halves[draw(st.integers(0, 1))]
    return s, steps == 0, scale


@given(st.data())
def test_random_bezier_splines_and_their_edits_rebuild_from_repr(data: st.DataObject) -> None:
    s, exact, scale = edited(data.draw, data.draw(bezier_splines()))
    assert_described(s, exact, scale)


@given(st.data())
def test_halves_of_timed_catmull_rom_keep_their_times(data: st.DataObject) -> None:
    n = data.draw(st.integers(3, 6))
    closed = data.draw(st.booleans())
    pts = data.draw(st.lists(st.tuples(small, small), min_size=n, max_size=n, unique=True))
    steps = data.draw(st.lists(st.floats(0.1, 5.0), min_size=n, max_size=n))
    times = np.cumsum([data.draw(small), *steps])[: n + 1 if closed else n]
    c = CatmullRom(pts, alpha=0.0, closed=closed, times=times)
    cut = data.draw(st.floats(0.05, c.n_segments - 0.05))
    scale = float(np.abs(BezierSpline.from_spline(c).control_points).max())
    for half in c.split(cut):
        assert isinstance(half, BezierSpline)
        assert_described(half, False, scale)
        assert_described(half.reversed(), False, scale)
    # the times a half's repr now carries are the spline's own, cut at the time of ``cut``
    left, right = c.split(cut)
    assert left.times[0] == times[0] and right.times[-1] == times[-1]
    assert left.times[-1] == right.times[0] == c.time_at(cut)


def test_the_repr_names_the_times_and_leaves_out_uniform_ones() -> None:
    s = BezierSpline([(0, 0), (1, 1), (2, 0), (3, -1), (4, 0)], 2, times=[0, 0.5, 2])
    assert repr(s).endswith("closed=False, times=[0.0, 0.5, 2.0])")
    plain = BezierSpline([(0, 0), (1, 1), (2, 0), (1, -1)], 2, closed=True)
    assert repr(plain).endswith("closed=True)")
    assert_described(s, exact=True)
    assert_described(plain, exact=True)
