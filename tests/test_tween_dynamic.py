"""Dynamic ends (issue 11, "Many targets at once"): ``quick_to`` (GSAP's quickTo: each call
sends the property from where it is to the new value over the whole duration, reusing one
tween) and ``dynamic=True`` (a callable end read every frame)."""

from __future__ import annotations

import math
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tweenlib import easing
from tweenlib.tween import PropTween, QuickTo, Tweener


class Ship:
    def __init__(self) -> None:
        self.x, self.y = 0.0, 0.0
        self.pos = (0.0, 0.0)


# ---------------------------------------------------------------------------- quick_to
def test_each_call_runs_from_the_value_now_over_the_whole_duration() -> None:
    tweener, ship = Tweener(), Ship()
    x_to = tweener.quick_to(ship, "x", 1.0, "out_cubic")
    assert isinstance(x_to, QuickTo) and x_to.tween is None and x_to.path == "x"
    tw = x_to(100.0)
    tweener.update(0.25)
    first = 100.0 * easing.out_cubic(0.25)
    assert ship.x == pytest.approx(first, abs=1e-12)
    assert x_to(-50.0) is tw and ship.x == pytest.approx(first, abs=1e-12)  # no jump
    tweener.update(0.5)
    e = easing.out_cubic(0.5)
    assert ship.x == pytest.approx((1 - e) * first + e * -50.0, abs=1e-12)
    tweener.update(0.5)  # the whole second after the call: at the end, exactly
    assert ship.x == -50.0 and tw.done
    assert len(tweener) == 0 and x_to(10.0) is tw and len(tweener) == 1  # played again
    tweener.update(1.0)
    assert ship.x == 10.0


def test_a_killed_tween_is_replaced_by_a_new_one() -> None:
    tweener, ship = Tweener(), Ship()
    x_to = tweener.quick_to(ship, "x", 1.0)
    tw = x_to(10.0)
    tweener.update(0.5)
    tweener.to(ship, {"x": 0.0}, 1.0)  # overwrites x when it starts
    tweener.update(0.1)
    assert tw.killed
    new = x_to(20.0)
    assert new is not tw and x_to.tween is new
    tweener.update(1.0)
    assert ship.x == 20.0


def test_quick_to_options_and_tags() -> None:
    tweener, ship = Tweener(), Ship()
    done: list[int] = []
    pos_to = tweener.quick_to(ship, "pos", 1.0, on_complete=lambda: done.append(1), tag="cursor")
    pos_to((10.0, 20.0))
    tweener.update(0.5)
    assert ship.pos == (5.0, 10.0) and tweener.tweens_of(tag="cursor") == [pos_to.tween]
    tweener.update(0.5)
    assert done == [1]


@settings(max_examples=40, deadline=None)
@given(st.lists(st.lists(st.floats(0.0, 0.3), min_size=1, max_size=4), min_size=1, max_size=6))
def test_calls_between_any_splits_of_the_frames(frames: list[list[float]]) -> None:
    """A call each frame (a mouse follow), each frame split in any updates: the same values
    as one update per frame."""
    ships, tweeners, fns = [], [], []
    for _ in range(2):
        ship, tweener = Ship(), Tweener()
        ships.append(ship)
        tweeners.append(tweener)
        fns.append(tweener.quick_to(ship, "x", 0.5, "out_quad"))
    for k, parts in enumerate(frames):
        goal = 10.0 * math.sin(k)
        for fn in fns:
            fn(goal)
        for dt in parts:
            tweeners[0].update(dt)
        # the frame as one update (two compensated sums can differ by an ulp: never < 0)
        tweeners[1].update(max(0.0, tweeners[0].time - tweeners[1].time))
        assert ships[0].x == pytest.approx(ships[1].x, abs=1e-9)


@pytest.mark.parametrize(
    ("call", "error", "match"),
    [
        (lambda tw, s: tw.quick_to([s], "x", 1.0), TypeError, r"drives one target"),
        (lambda tw, s: tw.quick_to(s, "nope", 1.0), ValueError, r"no attribute 'nope'"),
        (lambda tw, s: tw.quick_to(s, "x", -1.0), ValueError, r"duration must be >= 0"),
        (lambda tw, s: tw.quick_to(s, "x", 1.0, "no_such"), ValueError, r"ease"),
        (
            lambda tw, s: tw.quick_to(s, "x", 1.0, relative=True),
            TypeError,
            r"unknown option 'relative'",
        ),
        (lambda tw, s: tw.quick_to(s, "x", 1.0, tag=2), TypeError, r"tag must be a str"),
        (lambda tw, s: tw.quick_to(s, "x", 1.0)("far"), TypeError, r"cannot blend"),
    ],
)
def test_bad_quick_to_calls_are_refused(call: Any, error: type, match: str) -> None:
    tweener, ship = Tweener(), Ship()
    with pytest.raises(error, match=match):
        call(tweener, ship)
    assert len(tweener) == 0 and ship.x == 0.0


def test_reset_to_checks_its_input() -> None:
    ship = Ship()
    tw = PropTween(ship, {"x": 1.0, "y": 1.0}, 1.0)
    tw.update(0.5)
    with pytest.raises(ValueError, match=r"'z' is not a path of this tween \('x', 'y'\)"):
        tw.reset_to({"z": 1.0})
    with pytest.raises(TypeError, match="non-empty dict"):
        tw.reset_to({})
    with pytest.raises(TypeError, match="cannot blend"):
        tw.reset_to({"x": 1.0, "y": "far"})
    assert (tw.elapsed, ship.x, tw.value_at(1.0)) == (0.5, 0.5, {"x": 1.0, "y": 1.0})
    tw.reset_to({"y": "+=10"})  # y from 0.5 to 10.5, x from 0.5 to its end 1.0
    tw.update(0.5)
    assert (ship.x, ship.y) == (0.75, 5.5)
    with pytest.raises(ValueError, match="made with to"):
        PropTween(ship, {"x": 1.0}, 1.0, mode="from").reset_to({"x": 2.0})
    tw.kill()
    with pytest.raises(RuntimeError, match="killed"):
        tw.reset_to({"x": 2.0})


# ---------------------------------------------------------------------------- dynamic
def test_a_dynamic_end_is_read_every_frame() -> None:
    tweener, ship, target = Tweener(), Ship(), Ship()
    tweener.to(ship, {"x": lambda: target.x}, 1.0, ease="in_quad", dynamic=True)
    tweener.update(0.25)  # the target has not moved: chase 0 -> 0
    target.x = 100.0
    tweener.update(0.25)
    assert ship.x == pytest.approx(100.0 * easing.in_quad(0.5), abs=1e-12)
    target.x = 40.0
    tweener.update(0.25)
    assert ship.x == pytest.approx(40.0 * easing.in_quad(0.75), abs=1e-12)
    target.x = 60.0
    tweener.update(1.0)
    assert ship.x == 60.0  # exactly where the target is when the tween ends
    assert tweener.stats()["lean_rows"] == 0


def test_dynamic_ends_of_any_type_and_from_to() -> None:
    tweener, ship, target = Tweener(), Ship(), Ship()
    tweener.from_to(ship, {"pos": (10.0, 10.0)}, {"pos": lambda: target.pos}, 1.0, dynamic=True)
    target.pos = (30.0, -10.0)
    tweener.update(0.5)
    assert ship.pos == (20.0, 0.0)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(0.0, 0.4), min_size=1, max_size=8))
def test_a_dynamic_end_of_time_is_split_invariant(steps: list[float]) -> None:
    """An end that is a function of the clock, read once a frame: any split gives the
    blend toward the end read in its last frame, and a tween ends on the end read in the
    frame that finished it (a frame landing on its end exactly finishes it there)."""
    tweener, ship = Tweener(), Ship()
    tweener.to(ship, {"x": lambda: 10.0 * tweener.time}, 2.0, dynamic=True)
    finished_at = None
    for dt in steps:
        tweener.update(dt)
        if finished_at is None and tweener.time >= 2.0:
            finished_at = tweener.time
    t = tweener.time if finished_at is None else finished_at
    p = min(t / 2.0, 1.0)
    assert ship.x == pytest.approx(p * 10.0 * t, abs=1e-9)


def test_a_dynamic_end_is_not_read_after_its_tween_finished() -> None:
    """The frame that lands on the end exactly is the last read: later frames leave it."""
    for steps, last in (([2.0, 0.25], 20.0), ([1.0, 1.25], 22.5)):
        tweener, ship = Tweener(), Ship()
        tweener.to(ship, {"x": lambda tw=tweener: 10.0 * tw.time}, 2.0, dynamic=True)
        for dt in steps:
            tweener.update(dt)
        assert ship.x == last


def test_a_dynamic_end_that_is_not_finite_fails_that_tween_only() -> None:
    tweener, ship, other = Tweener(), Ship(), Ship()
    bad = [0.0]
    tw = tweener.to(ship, {"x": lambda: bad[0]}, 1.0, dynamic=True)
    ok = tweener.to(other, {"x": 1.0}, 1.0)
    tweener.update(0.25)
    bad[0] = math.nan
    with pytest.raises(ValueError, match=r"property 'x' end value must be finite each frame"):
        tweener.update(0.25)
    assert tw.killed and not ok.killed and ship.x == 0.0


@pytest.mark.parametrize(
    ("call", "error", "match"),
    [
        (
            lambda tw, s: tw.to(s, {"x": 1.0}, 1.0, dynamic=True),
            TypeError,
            r"end must be a callable",
        ),
        (
            lambda tw, s: tw.from_(s, {"x": lambda: 1.0}, 1.0, dynamic=True),
            ValueError,
            r"from_\(\) takes its end",
        ),
        (
            lambda tw, s: tw.to(s, {"x": lambda: "far"}, 1.0, dynamic=True),
            TypeError,
            r"cannot blend",
        ),
        (
            lambda tw, s: tw.to(s, {"x": lambda: 1.0}, 1.0, dynamic=1),
            TypeError,
            r"dynamic must be a bool",
        ),
    ],
)
def test_bad_dynamic_tweens_are_refused(call: Any, error: type, match: str) -> None:
    tweener, ship = Tweener(), Ship()
    with pytest.raises(error, match=match):
        call(tweener, ship)
    assert len(tweener) == 0
