"""Every HermiteSpline, however made, has a description that rebuilds it bit for bit: its
repr, constructor_args where its velocities agree, from_tangents_args always, to_dict."""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any, cast

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib.curves import HermiteSpline, from_dict
from tweenlib.curves.serialize import FORMAT_VERSION, TANGENTS_KIND

small = st.floats(-100.0, 100.0, allow_subnormal=False)


def bits(a: Any) -> bytes:
    return np.ascontiguousarray(a, dtype=np.float64).tobytes()


def assert_equal_splines(a: Any, b: Any) -> None:
    """The same HermiteSpline to the bit: what it is built from and what it computes."""
    assert type(a) is type(b) is HermiteSpline
    assert a.closed == b.closed and a.n_segments == b.n_segments
    for name in ("points", "outgoing", "incoming", "times", "coefficients", "knots"):
        assert bits(getattr(a, name)) == bits(getattr(b, name)), name
    t = np.linspace(0.0, a.n_segments, 23)
    assert bits(a(t)) == bits(b(t)) and bits(a.velocity(t)) == bits(b.velocity(t))
    assert a.at_time(float(a.times[-1]) * 0.7 + float(a.times[0]) * 0.3) == b.at_time(
        float(b.times[-1]) * 0.7 + float(b.times[0]) * 0.3
    )


def assert_described_exactly(s: Any) -> None:
    """repr, from_tangents_args, constructor_args and to_dict/from_dict through JSON all
    rebuild ``s``; the dict is the constructor's form exactly where the velocities agree."""
    assert_equal_splines(eval(repr(s), {"HermiteSpline": HermiteSpline}), s)
    assert_equal_splines(HermiteSpline.from_tangents(**s.from_tangents_args()), s)
    d = s.to_dict()
    assert_equal_splines(from_dict(json.loads(json.dumps(d))), s)
    if s.velocities_agree:
        assert d["kind"] == "hermite_spline" and d["version"] == 1
        assert repr(s).startswith("HermiteSpline([")
        assert_equal_splines(HermiteSpline(**s.constructor_args()), s)
    else:
        assert d["kind"] == TANGENTS_KIND and d["version"] == 2 <= FORMAT_VERSION
        assert repr(s).startswith("HermiteSpline.from_tangents(")
        with pytest.raises(TypeError, match="from_tangents_args"):
            s.constructor_args()


#: Coordinates far from underflow: halving them (a cut half-way) is exact.
tame = st.one_of(st.just(0.0), st.floats(1e-100, 100.0), st.floats(-100.0, -1e-100))


@st.composite
def hermite_splines(
    draw: Any, coord: st.SearchStrategy[float] = small, timed: bool = True
) -> tuple[HermiteSpline, bool]:
    """A random HermiteSpline, open or closed, with or without times, by the constructor or
    (with a corner at some points) by from_tangents; and whether it was made with one
    velocity per point."""
    n = draw(st.integers(2, 6))
    closed = draw(st.booleans())
    vec = st.tuples(coord, coord)
    pts = draw(st.lists(vec, min_size=n, max_size=n))
    out = draw(st.lists(vec, min_size=n, max_size=n))
    steps = draw(st.lists(st.floats(0.1, 5.0), min_size=n, max_size=n))
    keys = np.cumsum([draw(small), *steps])[: n + 1 if closed else n].tolist()
    times = keys if timed and draw(st.booleans()) else None
    if draw(st.booleans()):
        return HermiteSpline(pts, out, closed=closed, times=times), True
    corner = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    other = draw(st.lists(vec, min_size=n, max_size=n))
    inc = [o if c else v for v, o, c in zip(out, other, corner, strict=True)]
    return HermiteSpline.from_tangents(pts, out, inc, closed=closed, times=times), not any(corner)


def edited(draw: Any, s: HermiteSpline, cut: Callable[[int], st.SearchStrategy[float]]) -> Any:
    """``s`` split at ``draw(cut(n_segments))`` (either half kept) or reversed, up to three
    times. A cut whose keyframe time rounds onto a knot's is refused, naming it."""
    for _ in range(draw(st.integers(0, 3))):
        if draw(st.booleans()):
            s = s.reversed()  # type: ignore[assignment]
            continue
        t = draw(cut(s.n_segments))
        try:
            halves = s.split(t)
        except ValueError as e:
            i = int(t)
            time = s.times[i] + (t - i) * (s.times[i + 1] - s.times[i])
            assert "too close to a knot" in str(e) and time in (s.times[i], s.times[i + 1])
            continue
        s = halves[draw(st.integers(0, 1))]  # type: ignore[assignment]
    return s


def anywhere(n: int) -> st.SearchStrategy[float]:
    return st.floats(0.0, float(n), exclude_min=True, exclude_max=True)


def at_knots_and_half_way(n: int) -> st.SearchStrategy[float]:
    return st.integers(1, 2 * n - 1).map(lambda k: k / 2.0)


@given(hermite_splines(), st.data())
def test_every_hermite_spline_is_described_exactly(made: Any, data: Any) -> None:
    """Hypothesis: random points and velocities, corners or none, open or closed, times or
    none, split at random t (either half) and reversed, any number of times: every result
    rebuilds bit for bit from its repr, its from_tangents_args and its dict."""
    s = edited(data.draw, made[0], anywhere)
    assert_described_exactly(s)


@given(hermite_splines(tame, timed=False), st.data())
def test_halves_and_reversals_of_a_smooth_spline_keep_one_velocity_a_point(
    made: Any, data: Any
) -> None:
    """Where cutting and reversing are exact in binary (cuts at knots and half-way through a
    segment, times 0, 1, …), a spline made with one velocity a point keeps it: its halves
    and its reversal are described by the constructor. With times 0, 1, … the velocities
    agree exactly when the two lists hold the same floats."""
    s, smooth = made
    s = edited(data.draw, s, at_knots_and_half_way)
    if bits(s.times) == bits(np.arange(float(s.times.size))):
        assert s.velocities_agree == (bits(s.outgoing) == bits(s.incoming))
    if smooth:
        assert s.velocities_agree
    assert_described_exactly(s)


def test_a_corner_is_described_by_from_tangents_and_its_smooth_half_by_the_constructor() -> None:
    pts = [(0.0, 0.0), (1.0, 1.0), (2.0, 0.0), (3.0, 2.0)]
    out = [(1.0, 0.0), (1.0, -1.0), (1.0, 0.0), (0.0, 1.0)]
    inc = [(1.0, 0.0), (1.0, 1.0), (1.0, 0.0), (0.0, 1.0)]  # a corner at point 1 only
    s = HermiteSpline.from_tangents(pts, out, inc)
    assert not s.velocities_agree and s.to_dict()["kind"] == TANGENTS_KIND
    before, after = (cast(HermiteSpline, half) for half in s.split(1.5))
    assert not before.velocities_agree and after.velocities_agree  # the corner is in `before`
    assert after.to_dict()["kind"] == "hermite_spline"
    assert after.constructor_args()["times"].tolist() == [1.5, 2.0, 3.0]  # type: ignore[attr-defined]
    for piece in (s, before, after, s.reversed(), before.reversed()):
        assert_described_exactly(piece)
    # P(1.5) = (A + D)/2 + (U − V)/8 and P'(1.5) = U + 2·c2/2 + 3·c3/4 by hand, with
    # A, U, D, V = (1, 1), (1, −1), (2, 0), (1, 0): c2 = (0, −1), c3 = (0, 1); per unit of
    # time over the half segment (width 0.5) the velocity is P'(1.5) itself.
    assert repr(after) == (
        "HermiteSpline([[1.5, 0.375], [2.0, 0.0], [3.0, 2.0]], [[1.0, -1.25], [1.0, 0.0], "
        "[0.0, 1.0]], closed=False, times=[1.5, 2.0, 3.0])"
    )


def test_from_tangents_times_only_set_the_time_axis() -> None:
    """With times, from_tangents takes velocities per unit of spline_t (as the outgoing and
    incoming properties give them): the constructor's per-time velocities scaled by the
    widths either side give the very same spline."""
    pts, vel, times = [(0, 0), (1, 2), (3, 1)], [(1.0, 0.3), (0.7, -1.1), (2.0, 0.0)], [0, 0.3, 2]
    s = HermiteSpline(pts, vel, times=times)
    h = np.diff(times)
    after = np.array(vel) * np.append(h, h[-1])[:, None]
    before = np.array(vel) * np.insert(h, 0, h[0])[:, None]
    t = HermiteSpline.from_tangents(pts, after, before, times=times)
    assert bits(t.coefficients) == bits(s.coefficients) and t.velocities_agree
    assert t.at_time(0.3) == (1.0, 2.0) and t.to_dict() == s.to_dict()
    with pytest.raises(ValueError, match="times needs 3 values"):
        HermiteSpline.from_tangents(pts, after, before, times=[0, 1])
    with pytest.raises(ValueError, match="times needs 4 values"):
        HermiteSpline.from_tangents(pts, after, before, times=[0, 1, 2], closed=True)


def test_versions_old_data_loads_and_new_forms_are_named() -> None:
    """Version 1 dicts (every form the first format had) still load; the tangents form is
    version 2 and refused under version 1; versions outside 1..FORMAT_VERSION are refused."""
    old = {
        "kind": "hermite_spline",
        "version": 1,
        "points": [[0.0, 0.0], [1.0, 1.0]],
        "velocities": [[1.0, 0.0], [0.0, 1.0]],
        "closed": False,
        "times": None,
    }
    assert from_dict(old).to_dict() == old
    corner = HermiteSpline.from_tangents([(0, 0), (1, 1), (2, 0)], [(1, 0)] * 3, [(0, 1)] * 3)
    d = corner.to_dict()
    with pytest.raises(
        ValueError, match=r"'hermite_spline_tangents' was added in format version 2"
    ):
        from_dict({**d, "version": 1})
    for bad in (0, FORMAT_VERSION + 1, True, "2", None):
        with pytest.raises(ValueError, match=r"data\['version'\] must be an integer from 1"):
            from_dict({**d, "version": bad})
    with pytest.raises(ValueError, match=r"data\['velocities'\] is not an argument.*outgoing"):
        from_dict({**d, "velocities": d["outgoing"]})
