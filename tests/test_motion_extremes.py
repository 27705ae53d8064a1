"""Tests for tweenlib.motion at extreme magnitudes: values up to ±1e308, time scales down to
the smallest positive float, steps up to 1e308. Every call works (a finite result) or
refuses clearly at the call; no NaN or inf ever comes back."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib.motion import (
    Approach,
    MoveToward,
    SmoothDamp,
    Spring,
    approach,
    approach_angle,
    make_motion,
    move_toward,
    move_toward_angle,
)

MAX = 1.7976931348623157e308
#: Any finite float, subnormals included.
huge = st.floats(-MAX, MAX)
#: A step: 0 up to the largest float.
steps = st.floats(0.0, MAX)
#: A time scale or rate: the smallest positive float up to the largest.
scales = st.floats(5e-324, MAX)
#: Values stepped a few times: the same numbers, or a point of two of them.
values = st.one_of(huge, st.tuples(huge, huge))


def step_or_refuse(motion: Any, step: Any) -> None:
    """Run ``step()``; a refusal must say the result is past the float range and change
    nothing."""
    before = (motion.value, motion.velocity)
    try:
        step()
    except ValueError as exc:
        assert "past the float range" in str(exc) or "overflows the float range" in str(exc)
        assert (motion.value, motion.velocity) == before


def finite(value: Any) -> bool:
    """Whether every component of ``value`` is a finite float."""
    return bool(np.isfinite(np.asarray(value, dtype=np.float64)).all())


# -- approach ----------------------------------------------------------------------------------


@given(huge, huge, steps, scales)
def test_approach_of_floats_is_finite_and_between_the_ends(
    x: float, g: float, dt: float, h: float
):
    """The result lies between current and target (to rounding), for any magnitudes."""
    y = approach(x, g, dt, h)
    assert math.isfinite(y)
    dust = 2.0**-52 * max(abs(x), abs(g))
    assert min(x, g) - dust <= y <= max(x, g) + dust


@given(st.tuples(huge, huge), st.tuples(huge, huge), steps, scales)
def test_approach_of_points_and_arrays_is_finite(x: Any, g: Any, dt: float, h: float):
    """Tuples and arrays take the same formula: finite at any magnitude."""
    assert finite(approach(x, g, dt, h))
    assert finite(approach(np.array([x]), np.array([g]), dt, h))


@given(huge, huge, steps, scales)
def test_approach_angle_is_finite(x: float, g: float, dt: float, h: float):
    """Along the shorter arc, for any angles (radians and degrees)."""
    assert math.isfinite(approach_angle(x, g, dt, h))
    assert math.isfinite(approach_angle(x, g, dt, h, degrees=True))


@given(values, st.lists(st.tuples(steps, huge, huge), min_size=1, max_size=4), scales)
def test_approach_stepper_value_and_velocity_stay_finite(v0: Any, frames: Any, h: float):
    """The Approach stepper: value and velocity finite after every step; a half-life
    whose rate ln 2 / half_life overflows is refused naming it."""
    if math.log(2.0) / h == math.inf:
        with pytest.raises(ValueError, match="half_life must be at least"):
            Approach(v0, half_life=h)
        return
    a = Approach(v0, half_life=h)
    for dt, gx, gy in frames:
        a.step(dt, gx if isinstance(v0, float) else (gx, gy))
        assert finite(a.value)
        assert finite(a.velocity)


def test_approach_still_halves_per_half_life_at_the_largest_gap():
    """The gap 1e308 − (−1e308) overflows as a difference; each half-life still halves it."""
    assert approach(-1e308, 1e308, 1.0, 1.0) == 0.0
    assert approach(-1e308, 1e308, 2.0, 1.0) == 5e307


# -- move_toward -------------------------------------------------------------------------------


@given(huge, huge, st.floats(0.0, MAX))
def test_move_toward_of_floats_is_finite_and_never_passes(x: float, g: float, m: float):
    """Finite, toward the target, and exactly the target when within reach."""
    y = move_toward(x, g, m)
    assert math.isfinite(y)
    assert min(x, g) <= y <= max(x, g)
    if g - x == g - x and abs(g - x) <= m:  # (the gap as a float, when it does not overflow)
        assert y == g


def test_move_toward_near_the_largest_floats():
    """The gap between ±1e308 overflows as a difference; the step does not."""
    assert move_toward(-1e308, 1e308, 1e308) == 0.0
    assert move_toward(-1e308, 1e308, MAX) == -1e308 + MAX  # 2e308 away: a full step
    assert move_toward(1e308, -1e308, 5e307) == 5e307
    x, y = move_toward((-1e308, -1e308), (1e308, 1e308), 1e308)
    assert x == y == pytest.approx(-1e308 + 1e308 / math.sqrt(2.0), rel=1e-15)
    rows = move_toward(np.array([[-5e307, -5e307]]), np.array([[5e307, 5e307]]), MAX)
    assert rows.tolist() == [[5e307, 5e307]]  # d·d overflows, the distance does not


@given(st.tuples(huge, huge), st.tuples(huge, huge), st.floats(0.0, MAX))
def test_move_toward_of_points_is_finite_and_arrives_when_within_reach(x: Any, g: Any, m: float):
    """Points (tuples and array rows): finite; the target itself when within reach."""
    y = move_toward(x, g, m)
    assert finite(y)
    rows = move_toward(np.array([x]), np.array([g]), m)
    assert finite(rows)
    gap = math.dist(x, g)
    if not math.isfinite(gap):  # (halved, the gap between huge points does not overflow;
        gap = math.dist(np.array(x) / 2, np.array(g) / 2) * 2  # a subnormal one would vanish)
    if gap <= m / 2:  # within reach, surely
        assert y == g


@given(huge, huge, st.floats(0.0, MAX))
def test_move_toward_angle_is_finite(x: float, g: float, m: float):
    """Along the shorter arc, for any angles."""
    assert math.isfinite(move_toward_angle(x, g, m))
    assert math.isfinite(move_toward_angle(x, g, m, degrees=True))


@given(values, st.lists(st.tuples(steps, huge, huge), min_size=1, max_size=4), scales)
def test_move_toward_stepper_value_and_velocity_stay_finite(v0: Any, frames: Any, rate: float):
    """MoveToward: value and the mean velocity of the step finite after every step."""
    mt = MoveToward(v0, max_delta_per_second=rate)
    for dt, gx, gy in frames:
        mt.step(dt, gx if isinstance(v0, float) else (gx, gy))
        assert finite(mt.value)
        assert finite(mt.velocity)


# -- SmoothDamp --------------------------------------------------------------------------------


@given(
    values,
    scales,
    st.one_of(st.just(math.inf), scales),
    st.lists(st.tuples(steps, huge, huge), min_size=1, max_size=4),
)
def test_smooth_damp_value_and_velocity_stay_finite(
    v0: Any, smooth_time: float, max_speed: float, frames: Any
):
    """Any smooth_time and max_speed, any step and target: finite value and velocity, or
    a clear refusal that changes nothing (a smooth_time without a float rate 2 / smooth_time,
    a step whose exact result lies past the float range)."""
    if 2.0 / smooth_time == math.inf:
        with pytest.raises(ValueError, match="smooth_time must be at least"):
            SmoothDamp(v0, smooth_time=smooth_time, max_speed=max_speed)
        return
    sd = SmoothDamp(v0, smooth_time=smooth_time, max_speed=max_speed)
    for dt, gx, gy in frames:
        before = (sd.value, sd.velocity, sd.target)
        try:
            sd.update(dt, gx if isinstance(v0, float) else (gx, gy))
        except ValueError as exc:
            assert "past the float range" in str(exc)
            assert (sd.value, sd.velocity, sd.target) == before
        assert finite(sd.value)
        assert finite(sd.velocity)


def test_smooth_damp_with_a_tiny_smooth_time_arrives_at_rest():
    """smooth_time = 1e-200: one frame is ~1e198 time scales, so it is at the target, still."""
    sd = SmoothDamp(0.0, smooth_time=1e-200)
    assert sd.update(1.0 / 60.0, 10.0) == 10.0
    assert sd.velocity == 0.0
    sd = SmoothDamp((0.0, 0.0), smooth_time=1e-300, max_speed=1e308)
    assert sd.update(1.0, (3.0, 4.0)) == (3.0, 4.0)
    assert sd.velocity == (0.0, 0.0)
    with pytest.raises(ValueError, match=r"smooth_time must be at least .*got 5e-324"):
        SmoothDamp(0.0, smooth_time=5e-324)


def test_smooth_damp_keeps_its_reference_value():
    """The exactness property: 0 → 10, smooth_time 0.3, 1 s, whatever the split."""
    one = SmoothDamp(0.0, smooth_time=0.3)
    assert one.update(1.0, 10.0) == 9.902431408563948


# -- Spring ------------------------------------------------------------------------------------


@given(
    values,
    huge,
    scales,
    st.one_of(st.just(0.0), scales),
    scales,
    st.lists(steps, min_size=1, max_size=4),
)
def test_spring_value_and_velocity_stay_finite(
    v0: Any, g: float, k: float, c: float, m: float, dts: list[float]
):
    """Any stiffness, damping and mass (subnormal to 1e308), any step: finite."""
    target = g if isinstance(v0, float) else (g, -g)
    try:
        s = Spring(v0, target, stiffness=k, damping=c, mass=m)
    except ValueError as exc:  # a refusal names what it refuses
        assert any(name in str(exc) for name in ("stiffness", "damping", "mass"))
        return
    for dt in dts:
        step_or_refuse(s, lambda dt=dt: s.update(dt))
        assert finite(s.value)
        assert finite(s.velocity)


@given(values, huge, scales, st.lists(steps, min_size=1, max_size=4))
def test_critical_spring_value_and_velocity_stay_finite(
    v0: Any, g: float, h: float, dts: list[float]
):
    """Spring.critical for any half_life: finite, or a clear refusal naming half_life."""
    target = g if isinstance(v0, float) else (g, -g)
    try:
        s = Spring.critical(v0, target, half_life=h)
    except ValueError as exc:
        assert "half_life" in str(exc)
        return
    for dt in dts:
        step_or_refuse(s, lambda dt=dt: s.step(dt, target))
        assert finite(s.value)
        assert finite(s.velocity)


# -- make_motion -------------------------------------------------------------------------------

METHOD_PARAMS = st.one_of(
    st.tuples(st.just("approach"), st.fixed_dictionaries({"half_life": scales})),
    st.tuples(st.just("move_toward"), st.fixed_dictionaries({"max_delta_per_second": scales})),
    st.tuples(
        st.just("smooth_damp"),
        st.fixed_dictionaries({"smooth_time": scales}, optional={"max_speed": scales}),
    ),
    st.tuples(
        st.just("spring"),
        st.one_of(
            st.fixed_dictionaries({"half_life": scales}),
            st.fixed_dictionaries({"stiffness": scales, "damping": scales}),
        ),
    ),
)


@given(METHOD_PARAMS, huge, st.lists(st.tuples(steps, huge), min_size=1, max_size=4))
def test_every_motion_stays_finite(method: Any, v0: float, frames: Any):
    """Every stepper make_motion builds: finite value and velocity, or a clear refusal."""
    name, params = method
    try:
        motion = make_motion(name, v0, **params)
    except ValueError as exc:
        assert any(p in str(exc) for p in params)
        return
    for dt, g in frames:
        step_or_refuse(motion, lambda dt=dt, g=g: motion.step(dt, g))
        assert finite(motion.value)
        assert finite(motion.velocity)
        assert isinstance(motion.arrived(1.0), bool)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -1.0])
def test_bad_steps_are_still_refused(bad: float):
    """The extremes are about finite input: NaN, inf and negative dt still raise."""
    with pytest.raises(ValueError, match="dt"):
        SmoothDamp(0.0, smooth_time=1.0).update(bad, 1.0)
