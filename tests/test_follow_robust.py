"""Tests for PathFollower under huge steps and extreme magnitudes: every update does work
bounded by the events it fires, and no NaN ever reaches a position."""

from __future__ import annotations

import math
import signal
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib.curves import CatmullRom, LinearBezier
from tweenlib.follow import PathFollower
from tweenlib.tween import MAX_REPEATS_PER_UPDATE

CAP = MAX_REPEATS_PER_UPDATE
LINE = LinearBezier((0.0, 0.0), (10.0, 0.0))  # length 10: distance d is the point (d, 0)
#: Closed, four knots per lap.
LOOP = CatmullRom([(0.0, 0.0), (40.0, 0.0), (40.0, 30.0), (0.0, 30.0)], closed=True)


@pytest.fixture(autouse=True)
def _safety_net() -> Iterator[None]:
    """A hang fails the test instead of stalling the run (a net only: nothing is timed)."""

    def hang(signum: int, frame: Any) -> None:
        raise TimeoutError("the update did not return")

    old = signal.signal(signal.SIGALRM, hang)
    signal.alarm(20)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


class Log:
    """Records callbacks in call order."""

    def __init__(self) -> None:
        self.calls: list[tuple[Any, ...]] = []

    def kw(self) -> dict[str, Any]:
        return {
            "on_point": lambda i: self.calls.append(("point", i)),
            "on_loop": lambda: self.calls.append(("loop",)),
        }

    def loops(self) -> int:
        return self.calls.count(("loop",))


def closed_form_x(t: float, leg_time: float, mode: str) -> float:
    """Where a follower of LINE started at 0 is at time ``t``, by exact remainders."""
    if mode == "loop":
        return 10.0 * (math.fmod(t, leg_time) / leg_time)
    r = math.fmod(t, 2.0 * leg_time)  # the parity of the leg from one exact remainder
    return 10.0 * (r / leg_time if r < leg_time else (2.0 * leg_time - r) / leg_time)


# -- huge steps --------------------------------------------------------------------------------


@pytest.mark.parametrize("mode", ["loop", "pingpong"])
@pytest.mark.parametrize("dt", [1e9, 1e300])
def test_a_huge_step_fires_the_first_cap_legs_and_returns(mode: str, dt: float):
    """update(1e9) and update(1e300) fire the events of the first MAX_REPEATS_PER_UPDATE legs,
    in the order one update of exactly that many legs and a bit fires them."""
    log, ref = Log(), Log()
    f = PathFollower(LOOP, duration=0.3, mode=mode, **log.kw())
    g = PathFollower(LOOP, duration=0.3, mode=mode, **ref.kw())
    f.update(dt)
    g.update(0.3 * (CAP + 0.5))
    assert log.loops() == CAP
    assert ref.loops() == CAP
    assert log.calls == ref.calls[: len(log.calls)]
    assert 0 < ref.calls.index(("loop",), 0) < len(log.calls)
    assert len(log.calls) <= CAP * (LOOP.n_segments + 1) + 1


@pytest.mark.parametrize("mode", ["loop", "pingpong"])
@pytest.mark.parametrize("dt", [1e9, 123456789.123, 1e300, 1e308])
@pytest.mark.parametrize("leg_time", [0.3, 2.5, 1.0 / 7.0])
def test_a_huge_step_lands_on_the_exact_phase_of_its_time(mode: str, dt: float, leg_time: float):
    """After a capped update the position is the closed form of the time (exact
    remainders by fmod), and the same as seeking there."""
    log = Log()
    f = PathFollower(LINE, duration=leg_time, mode=mode, **log.kw())
    f.update(dt)
    want = closed_form_x(dt, leg_time, mode)
    assert f.position[0] == pytest.approx(want, abs=1e-9)
    assert f.position[1] == 0.0
    s = PathFollower(LINE, duration=leg_time, mode=mode)
    s.seek(dt)
    assert s.position == f.position


def test_a_huge_step_at_a_speed_lands_like_the_closed_form():
    """The same with a speed: leg_time = length / speed."""
    f = PathFollower(LINE, speed=3.0, mode="loop", on_loop=lambda: None)
    f.update(1e9)
    lt = 10.0 / 3.0
    assert f.leg_time == lt
    assert f.position[0] == pytest.approx(closed_form_x(1e9, lt, "loop"), abs=1e-9)


def test_frames_after_a_huge_step_stay_prompt_and_fire_only_what_they_cross():
    """At a phase beyond 2^53 legs the frames that follow still return: a frame too short
    to move the float time fires nothing."""
    log = Log()
    f = PathFollower(LOOP, duration=0.3, mode="loop", **log.kw())
    f.update(1e300)
    log.calls.clear()
    for _ in range(5):
        f.update(1.0 / 60.0)
    assert log.calls == []
    assert all(math.isfinite(c) for c in f.position)
    assert f.loop > 2**53


@pytest.mark.parametrize("mode", ["loop", "pingpong"])
def test_a_huge_backward_step_is_capped_too(mode: str):
    """Playing backwards (a negative speed) over a huge span fires at most the cap."""
    log = Log()
    f = PathFollower(LOOP, speed=-50.0, mode=mode, **log.kw())
    f.update(1e12)
    assert log.loops() == CAP
    assert all(math.isfinite(c) for c in f.position)


def test_seek_with_callbacks_is_capped_too():
    """seek(time, fire_callbacks=True) over a huge span fires at most the cap of legs."""
    log = Log()
    f = PathFollower(LOOP, duration=0.3, mode="loop", **log.kw())
    f.seek(1e15, fire_callbacks=True)
    assert log.loops() == CAP


def test_a_once_follower_fires_every_point_of_its_one_leg():
    """'once' has one leg: a huge step fires each knot once, then completes."""
    calls: list[Any] = []
    f = PathFollower(
        LOOP, speed=1.0, on_point=calls.append, on_complete=lambda: calls.append("done")
    )
    f.update(1e300)
    assert calls == [1, 2, 3, 0, "done"]
    assert f.done


def test_a_huge_step_walks_at_most_the_cap_of_legs_on_the_path():
    """The work is bounded by the events: the path is asked for a bounded number of
    distances, not one per leg."""
    calls = [0]

    class Counting(LinearBezier):
        def distance_at(self, t: Any) -> Any:
            calls[0] += 1
            return super().distance_at(t)

        def t_at_distance(self, s: Any) -> Any:
            calls[0] += 1
            return super().t_at_distance(s)

    path = Counting((0.0, 0.0), (10.0, 0.0))
    f = PathFollower(path, duration=1e-6, mode="pingpong", on_point=lambda i: None)
    before = calls[0]
    f.update(1e9)
    assert calls[0] - before <= 4


# -- extremes ----------------------------------------------------------------------------------

times = st.floats(0.0, 1.7976931348623157e308)
legs = st.floats(5e-324, 1.7976931348623157e308)
speeds = st.floats(-1.7976931348623157e308, 1.7976931348623157e308).filter(lambda v: v != 0.0)


@given(legs, times, st.sampled_from(["once", "loop", "pingpong"]))
def test_any_duration_and_step_give_a_finite_position(duration: float, dt: float, mode: str):
    """Durations down to the smallest positive float and steps up to 1e308: finite."""
    log = Log()
    f = PathFollower(LOOP, duration=duration, mode=mode, rotate=True, **log.kw())
    f.update(dt)
    assert all(math.isfinite(c) for c in f.position)
    assert math.isfinite(f.angle)
    assert 0.0 <= f.distance <= LOOP.length
    assert log.loops() <= CAP
    ahead = f.positions_after(np.array([0.0, 1.0, 1e308]))
    assert np.isfinite(ahead).all()


@given(speeds, times, st.sampled_from(["loop", "pingpong"]))
def test_any_speed_and_step_give_a_finite_position(speed: float, dt: float, mode: str):
    """Speeds up to ±1e308 and steps up to 1e308: finite, or a clear refusal at the call."""
    try:
        f = PathFollower(LINE, speed=speed, mode=mode, on_loop=lambda: None)
    except ValueError as exc:
        assert "speed" in str(exc)
        return
    f.update(dt)
    f.update(dt)
    assert all(math.isfinite(c) for c in f.position)
    assert 0.0 <= f.distance <= LINE.length
    assert np.isfinite(f.positions_after(np.array([0.0, 1e308]))).all()


def test_a_speed_whose_leg_would_last_no_time_is_refused():
    """A leg of 0 s (length / speed underflows) is refused naming the speed."""
    tiny = LinearBezier((0.0, 0.0), (1e-17, 0.0))
    with pytest.raises(ValueError, match=r"speed is too large.*1e\+308"):
        PathFollower(tiny, speed=1e308, mode="loop")
    f = PathFollower(tiny, speed=1.0, mode="loop")
    with pytest.raises(ValueError, match=r"speed is too large.*1e\+308"):
        f.speed = 1e308
    assert f.speed == 1.0
