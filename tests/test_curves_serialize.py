"""to_dict / from_dict: every kind, every option, bit for bit through JSON."""

from __future__ import annotations

import json
import math
import pickle
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib.curves import (
    NURBS,
    Bezier,
    BezierSpline,
    BSpline,
    Cardinal,
    CatmullRom,
    CubicBezier,
    CubicHermite,
    Curve,
    HermiteSpline,
    KochanekBartels,
    LinearBezier,
    MonotoneCubic,
    NaturalCubic,
    ParametricCurve,
    QuadraticBezier,
    QuaternionSpline,
    RationalBezier,
    Spline,
    from_dict,
)
from tweenlib.curves.serialize import FORMAT_VERSION, KINDS, TANGENTS_KIND

small = st.floats(-100.0, 100.0, allow_subnormal=False)
pt2 = st.tuples(small, small)


def through_json(curve: Any) -> Any:
    return from_dict(json.loads(json.dumps(curve.to_dict())))


def params(curve: Any) -> np.ndarray:
    n = getattr(curve, "n_segments", 1)
    return np.concatenate([np.linspace(0.0, n, 57), [n * 0.123456789, n * 0.987654321]])


def assert_same(a: Any, b: Any) -> None:
    """Bit-identical points (and velocities where the kind has them) on both paths."""
    assert type(a) is type(b)
    t = params(a)
    np.testing.assert_array_equal(np.asarray(a(t)), np.asarray(b(t)))
    for x in t.tolist():
        assert a(x) == b(x)
        if hasattr(a, "velocity"):
            assert a.velocity(x) == b.velocity(x)
    assert a.to_dict() == b.to_dict()


EXAMPLES = [
    Bezier([(0, 0), (1, 2), (3, 3), (4, 0), (5, 5)]),
    LinearBezier((0, 1), (2, 3)),
    QuadraticBezier((0, 0), (1, 2), (2, 0)),
    CubicBezier((0.1, 0.2), (1, 2), (3, 3), (4, 0)),
    BezierSpline([(0, 0), (1, 1), (2, 0), (3, 1), (4, 4), (5, 0), (6, 1)], times=[0, 1.5, 4]),
    BezierSpline([(0, 0), (1, 1), (2, 0), (3, 1)], degree=2, closed=True),
    BezierSpline.from_segments(  # degree 5: beyond the flat constructor's 1..3
        [[(k**0.5, k % 3) for k in range(j, j + 6)] for j in (0, 5)], times=[1, 1.5, 4]
    ),
    BSpline(
        [(0, 0), (1, 2), (3, 3), (4, 0), (5, 1)], degree=2, knots=[0, 0, 0, 0.3, 0.7, 1, 1, 1.0]
    ),
    BSpline([(0, 0), (1, 2), (3, 3), (4, 0)], clamped=True),
    BSpline([(0, 0), (1, 2), (3, 3), (4, 0)]),
    BSpline([(0, 0), (1, 2), (3, 3), (4, 0)], closed=True, knots=[0.1, 0.3, 1, 2, 2.7]),
    CubicHermite((0, 0), (1, 0), (1, 1), (0, 1)),
    HermiteSpline([(0, 0), (1, 1), (3, 0)], [(1, 0), (0.3, 0.7), (0, 1)], times=[0, 0.3, 1.1]),
    HermiteSpline([(0, 0), (1, 1), (3, 0)], [(1, 0), (0.3, 0.7), (0, 1)], closed=True),
    CatmullRom([(0, 0), (1, 1), (2, 0), (3, 3)], alpha=0.5, ends="natural"),
    Cardinal([(0, 0), (1, 1), (2, 0)], tension=[0.1, -0.0, 0.3], closed=True),
    KochanekBartels(
        [(0, 0), (1, 1), (2, 0)],
        tension=0.2,
        continuity=[-1, 0.5, 0],
        bias=0.3,
        ends="clamped",
        end_velocities=((1, 0), (0, 1)),
        times=[0, 0.7, 3],
    ),
    NaturalCubic(
        [(0, 0), (1, 1), (2, 0)],
        times=[0, 0.5, 2],
        ends=("natural", "clamped"),
        end_velocities=(None, (1, 1)),
    ),
    NaturalCubic([(0, 0), (1, 1), (2, 0)], closed=True),
    MonotoneCubic([0, 1, 1, 3], times=[0, 0.1, 0.5, 2], method="pchip"),
    RationalBezier([(0, 0), (1, 1), (2, 0)], [1, 2, 1]),
    NURBS.circle((1, 2), 3.0),
    NURBS([(0, 0), (1, 2), (3, 3), (4, 0)], [1, 0.5, 2, 1], clamped=True),
    QuaternionSpline(
        [(1, 0, 0, 0), (0.9, 0.1, 0.2, 0.3), (-0.5, 0.5, 0.5, 0.5)],
        closed=True,
        method="catmull-rom",
        times=[0, 1, 3, 3.5],
        constant_speed=True,
    ),
    HermiteSpline.from_tangents(  # a corner: the from_tangents form
        [(0, 0), (1, 1), (3, 0)], [(1, 0), (0.3, 0.7), (0, 1)], [(1, 0), (0.7, 0.3), (0, 1)]
    ),
    HermiteSpline([(0, 0), (1, 1), (3, 0)], [(1, 0), (0.3, 0.7), (0, 1)]).split(0.3)[1],
    HermiteSpline([(0, 0), (1, 1), (3, 0)], [(1, 0), (0.3, 0.7), (0, 1)], times=[0, 1, 3])
    .split(1.7)[0]
    .reversed(),
]


@pytest.mark.parametrize("curve", EXAMPLES, ids=lambda c: type(c).__name__)
def test_every_kind_round_trips_bit_for_bit_through_json(curve: Any) -> None:
    d = curve.to_dict()
    assert d["version"] == (2 if d["kind"] == TANGENTS_KIND else 1) <= FORMAT_VERSION
    assert KINDS[d["kind"]] is type(curve)
    assert json.loads(json.dumps(d)) == d  # plain lists, floats, strings, bools, None
    back = through_json(curve)
    assert_same(curve, back)
    if isinstance(curve, QuaternionSpline):
        assert back.at_time(2.2) == curve.at_time(2.2)


def test_every_kind_is_covered() -> None:
    assert {type(c) for c in EXAMPLES} | {ParametricCurve} == set(KINDS.values())


def test_options_survive_by_name() -> None:
    k = through_json(EXAMPLES[16])
    assert k.tension == (0.2,) * 3 and k.continuity_values == (-1.0, 0.5, 0.0)
    assert k.ends == "clamped" and k.times.tolist() == [0.0, 0.7, 3.0]
    c = through_json(EXAMPLES[15])
    assert [math.copysign(1, v) for v in c.tension] == [1, -1, 1]  # -0.0 kept
    assert through_json(EXAMPLES[10]).to_dict()["knots"] == [0.1, 0.3, 1.0, 2.0, 2.7]
    assert through_json(EXAMPLES[8]).to_dict()["clamped"] is True


def test_pickled_curves_keep_their_arguments() -> None:
    for c in EXAMPLES:
        if not isinstance(c, (Curve, Spline)):
            continue  # the rational kinds and QuaternionSpline do not pickle
        assert pickle.loads(pickle.dumps(c)).to_dict() == c.to_dict()


def test_parametric_is_refused_with_the_reason() -> None:
    c = ParametricCurve(lambda t: (t, t * t), 0.0, 1.0)
    with pytest.raises(TypeError, match="Python function"):
        c.to_dict()
    assert_same(c.to_bezier(), through_json(c.to_bezier()))
    with pytest.raises(TypeError, match="Python function"):
        from_dict({"kind": "parametric", "version": 1})


def test_bad_data_is_refused_naming_the_value() -> None:
    good = CatmullRom([(0, 0), (1, 1)]).to_dict()
    assert from_dict({**good, "version": 2}).to_dict() == good  # a later reader reads it
    with pytest.raises(ValueError, match=r"version.*got 3"):
        from_dict({**good, "version": FORMAT_VERSION + 1})
    with pytest.raises(ValueError, match=r"version.*got None"):
        from_dict({k: v for k, v in good.items() if k != "version"})
    with pytest.raises(ValueError, match=r"got 'catmul_rom'; did you mean 'catmull_rom'"):
        from_dict({**good, "kind": "catmul_rom"})
    with pytest.raises(ValueError, match=r"data\['tensoin'\].*did you mean"):
        from_dict({**good, "tensoin": 0.5})
    with pytest.raises(TypeError, match="dict"):
        from_dict([1, 2])  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="alpha"):
        from_dict({**good, "alpha": 2.0})  # the constructor's own check


def test_user_subclasses_have_no_kind() -> None:
    class Mine(CatmullRom):
        __slots__ = ()

    with pytest.raises(TypeError, match="Mine"):
        Mine([(0, 0), (1, 1)]).to_dict()


tcb = st.one_of(small.map(lambda x: x / 100.0), st.just(0.0))


@st.composite
def random_curves(draw: Any) -> Any:
    """A random kind with random options."""
    n = draw(st.integers(4, 7))
    pts = draw(st.lists(pt2, min_size=n, max_size=n, unique=True))
    closed = draw(st.booleans())
    steps = draw(st.lists(st.floats(0.1, 5.0), min_size=n, max_size=n))
    times = np.cumsum([0.0, *steps]).tolist()
    kind = draw(st.sampled_from(["cardinal", "kb", "natural", "bspline", "bezier", "hermite"]))
    if kind in ("cardinal", "kb"):
        alpha = draw(st.sampled_from([0.0, 0.5, 1.0]))
        ends = "zero" if closed else draw(st.sampled_from(["zero", "natural", "reflect"]))
        use_times = alpha == 0.0 and draw(st.booleans())
        kw: dict[str, Any] = {
            "alpha": alpha,
            "closed": closed,
            "ends": ends,
            "times": (times if closed else times[:n]) if use_times else None,
        }
        if kind == "cardinal":
            return Cardinal(pts, tension=draw(tcb), **kw)
        per = st.lists(tcb, min_size=n, max_size=n)
        return KochanekBartels(pts, tension=draw(tcb), continuity=draw(per), bias=draw(per), **kw)
    if kind == "natural":
        return NaturalCubic(pts, times=times if closed else times[:n], closed=closed)
    if kind == "bspline":
        degree = draw(st.integers(1, 3))
        return BSpline(
            pts, degree=degree, closed=closed, clamped=not closed and draw(st.booleans())
        )
    if kind == "hermite":
        vel = draw(st.lists(pt2, min_size=n, max_size=n))
        return HermiteSpline(pts, vel, closed=closed, times=times if closed else times[:n])
    return BezierSpline(pts[: 3 * ((n - 1) // 3) + 1], degree=3, times=None)


@given(random_curves())
def test_random_kinds_and_options_round_trip_exactly(curve: Any) -> None:
    assert_same(curve, through_json(curve))
