"""The Tweener never breaks a frame: dead targets are let go, one failing animation or
callback never stops the others, re-entrant updates are refused, bad targets are refused
at the call."""

from __future__ import annotations

import builtins
import dataclasses
import gc
import math
import traceback
import tracemalloc
import weakref
from collections import namedtuple

import pytest

from tweenlib.curves import LinearBezier
from tweenlib.tween import Call, Sequence, Tweener, Wait
from tweenlib.tween._lean import BATCH_MIN


class Box:
    def __init__(self, x: float = 0.0) -> None:
        self.x = x
        self.y = 0.0
        self.pos = (0.0, 0.0)


class Touchy:
    """An object whose ``x`` setter raises once the value passes ``limit``."""

    def __init__(self, limit: float) -> None:
        self.limit = limit
        self._x = 0.0

    @property
    def x(self) -> float:
        return self._x

    @x.setter
    def x(self, value: float) -> None:
        if value > self.limit:
            raise_from_user_setter(value)
        self._x = value


def raise_from_user_setter(value: float) -> None:
    raise RuntimeError(f"setter refused {value}")


def error_list(exc: BaseException) -> list[BaseException]:
    """The errors one update raised: a group's members, or the chain on Python 3.10."""
    group = getattr(builtins, "BaseExceptionGroup", None)  # (Python 3.11+)
    if group is not None and isinstance(exc, group):
        return list(exc.exceptions)
    out = [exc]
    while out[-1].__context__ is not None:
        out.append(out[-1].__context__)
    return out


# ---------------------------------------------------------------------- dead targets
def test_a_dead_target_is_dropped_at_the_next_update_with_its_callbacks() -> None:
    """A delayed tween of a collected target leaves at the next update and frees its
    tween and callback closure, though its delay has not ended."""

    class Payload:
        def touch(self) -> None:
            pass

    box, payload, tweener = Box(), Payload(), Tweener()
    tw = tweener.to(box, {"x": 1.0}, 1.0, delay=10.0, on_complete=payload.touch)
    tw_ref, payload_ref = weakref.ref(tw), weakref.ref(payload)
    del tw, payload, box
    gc.collect()
    tweener.update(0.01)
    gc.collect()
    assert len(tweener) == 0
    assert tw_ref() is None and payload_ref() is None


@pytest.mark.parametrize("kind", ["to", "follow", "follow_path"])
def test_targets_that_die_leave_no_trace(kind: str) -> None:
    """After its target dies, nothing of an animation stays in the Tweener."""
    tweener, path = Tweener(), LinearBezier((0, 0), (100, 0))
    start = tweener.stats()
    box = Box()
    if kind == "to":
        tweener.to(box, {"x": 1.0}, 1.0)
    elif kind == "follow":
        tweener.follow(box, "x", 10.0, method="approach", half_life=0.5)
    else:
        tweener.follow_path(box, path, speed=10.0)
    tweener.update(0.1)
    del box
    gc.collect()
    tweener.update(0.1)
    assert tweener.stats() == start


def _churn(kind: str, tweener: Tweener, targets: int, per_frame: int = 500) -> None:
    path = LinearBezier((0, 0), (100, 0))
    for _ in range(targets // per_frame):
        boxes = [Box() for _ in range(per_frame)]
        for box in boxes:
            payload = [0.0]  # what a callback closure typically holds (not the target)
            if kind == "to":
                tweener.to(box, {"x": 1.0}, 5.0, on_complete=lambda p=payload: p.append(1.0))
            elif kind == "follow":
                tweener.follow(box, "x", 10.0, method="smooth_damp", smooth_time=0.2)
            else:
                tweener.follow_path(box, path, speed=10.0, on_complete=payload.clear)
        tweener.update(1 / 60)
        del boxes, box
        gc.collect()
    tweener.update(1 / 60)


def _growth(kind: str, targets: int) -> int:
    """Bytes still allocated after ``targets`` were created, tweened and dropped."""
    tweener = Tweener()
    _churn(kind, tweener, 1_000)  # warm-up: first-use caches, dict sizes
    gc.collect()
    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        _churn(kind, tweener, targets)
        gc.collect()
        grown = tracemalloc.get_traced_memory()[0] - before
    finally:
        tracemalloc.stop()
    assert len(tweener) == 0 and tweener.stats() == Tweener().stats()
    return grown


@pytest.mark.parametrize("kind", ["to", "follow", "follow_path"])
def test_dead_targets_leave_no_memory_behind(kind: str) -> None:
    """2,000 targets created, tweened and dropped: well under 1 MB left (quick check; the
    ~0.1 MB measured here is the same after 100,000: steady-state tables, not targets)."""
    grown = _growth(kind, 2_000)
    assert grown <= 250_000, f"{kind}: grew {grown} bytes"


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["to", "follow", "follow_path"])
def test_100k_dead_targets_grow_memory_by_under_1mb(kind: str) -> None:
    """100,000 targets created, tweened and dropped: ≤ 1 MB left after gc.collect()."""
    grown = _growth(kind, 100_000)
    assert grown <= 1_000_000, f"{kind}: grew {grown} bytes"


def test_all_at_once_then_dropped_frees_the_index() -> None:
    """Many targets dropped in one go: the Tweener's tables shrink back (a dict alone
    keeps its size after deletions: ~0.3 MB for these 5,000 entries)."""
    tweener = Tweener()
    tweener.update(0.1)
    gc.collect()
    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        boxes = [Box() for _ in range(5_000)]
        for box in boxes:
            tweener.to(box, {"x": 1.0}, 5.0)
        tweener.update(0.1)
        del boxes, box
        gc.collect()
        tweener.update(0.1)
        gc.collect()
        grown = tracemalloc.get_traced_memory()[0] - before
    finally:
        tracemalloc.stop()
    assert tweener.stats() == Tweener().stats()
    assert grown <= 50_000, f"grew {grown} bytes"


def test_a_new_object_at_a_dead_targets_address_is_not_confused_with_it() -> None:
    """tweens_of a new object never lists the tweens of a dead one, even at the same id."""
    tweener = Tweener()
    for _ in range(200):
        box = Box()
        tweener.to(box, {"x": 1.0}, 5.0)
        del box
        fresh = Box()
        assert tweener.tweens_of(fresh) == []
        tw = tweener.to(fresh, {"y": 1.0}, 5.0)
        assert tweener.tweens_of(fresh) == [tw]
        del fresh, tw
    tweener.update(0.1)
    gc.collect()
    tweener.update(0.1)
    assert len(tweener) == 0


# ---------------------------------------------------------------------- isolation
@pytest.mark.parametrize("count", [3, BATCH_MIN + 20])
def test_a_failing_tween_does_not_stop_the_others(count: int) -> None:
    """One tween's write raises: the others are written, their callbacks fire, the
    failing one is killed, the error reaches the caller, the next update is normal."""
    tweener, fired = Tweener(), []
    boxes = [Box() for _ in range(count)]
    touchy = Touchy(limit=0.6)
    tweens = []
    for i, box in enumerate(boxes[: count // 2]):
        tweens.append(tweener.to(box, {"x": 1.0}, 1.0, on_complete=lambda i=i: fired.append(i)))
    bad = tweener.to(touchy, {"x": 1.0}, 1.0)
    for i, box in enumerate(boxes[count // 2 :], start=count // 2):
        tweens.append(tweener.to(box, {"x": 1.0}, 1.0, on_complete=lambda i=i: fired.append(i)))
    tweener.update(0.25)  # onto the lean path (and its batch path for the large count)
    tweener.update(0.25)
    with pytest.raises(RuntimeError, match="setter refused") as info:
        tweener.update(0.25)
    assert all(box.x == 0.75 for box in boxes)
    assert bad.killed and touchy.x == 0.5
    names = [frame.name for frame in traceback.extract_tb(info.value.__traceback__)]
    assert "raise_from_user_setter" in names  # the user's frame is in the traceback
    tweener.update(0.5)
    assert all(box.x == 1.0 for box in boxes)
    assert sorted(fired) == list(range(count)) and touchy.x == 0.5
    assert len(tweener) == 0


def test_a_raising_follow_goal_does_not_stop_the_others() -> None:
    """A follow whose goal callable raises is killed; the frame goes on."""
    tweener, box, other = Tweener(), Box(), Box()

    def goal() -> float:
        raise KeyError("no goal")

    follow = tweener.follow(box, "x", goal, method="approach", half_life=0.5)
    tweener.to(other, {"x": 1.0}, 1.0)
    with pytest.raises(KeyError, match="no goal"):
        tweener.update(0.5)
    assert follow.killed and other.x == 0.5
    tweener.update(0.5)
    assert other.x == 1.0


def test_several_errors_in_one_update_are_all_raised() -> None:
    """Two failures: an ExceptionGroup on 3.11+, the first with the other chained on 3.10."""
    tweener = Tweener()
    a, b = Touchy(limit=0.1), Touchy(limit=0.1)
    box = Box()
    tweener.to(a, {"x": 1.0}, 1.0)
    tweener.to(box, {"x": 1.0}, 1.0)
    tweener.to(b, {"x": 1.0}, 1.0)
    with pytest.raises(Exception) as info:  # (its type depends on the version)
        tweener.update(0.5)
    errors = error_list(info.value)
    assert [type(e) for e in errors] == [RuntimeError, RuntimeError]
    assert box.x == 0.5


def test_a_raising_callback_does_not_drop_the_others() -> None:
    """The callbacks after a raising one still fire, in time order."""
    tweener, log = Tweener(), []

    def boom() -> None:
        log.append("boom")
        raise ValueError("boom")

    keep = [Box(), Box(), Box()]
    tweener.to(keep[2], {"x": 1.0}, 0.2, on_complete=lambda: log.append("a"))
    tweener.to(keep[0], {"x": 1.0}, 0.3, on_complete=boom)
    tweener.to(keep[1], {"x": 1.0}, 0.4, on_complete=lambda: log.append("c"))
    tweener.add(Sequence(Wait(0.1), Call(lambda: log.append("w")), Wait(0.4)))
    with pytest.raises(ValueError, match="boom"):
        tweener.update(1.0)
    assert log == ["w", "a", "boom", "c"]
    tweener.update(1.0)
    assert log == ["w", "a", "boom", "c"]


def test_a_raising_callback_of_a_lone_animation_does_not_drop_the_others() -> None:
    """Animation.update (no Tweener) fires every callback, then raises."""
    log = []

    def boom() -> None:
        raise ValueError("boom")

    seq = Sequence(Call(lambda: log.append(1)), Call(boom), Call(lambda: log.append(3)))
    with pytest.raises(ValueError, match="boom"):
        seq.update(1.0)
    assert log == [1, 3] and seq.done


def test_a_failing_animation_has_its_pending_callbacks_dropped() -> None:
    """The callbacks the failing animation recorded in that update do not fire."""
    tweener, log = Tweener(), []
    touchy = Touchy(limit=0.5)
    tweener.to(touchy, {"x": 1.0}, 1.0, on_start=lambda: log.append("start"))
    with pytest.raises(RuntimeError):
        tweener.update(0.75)
    assert log == []


# ---------------------------------------------------------------------- re-entrancy
def test_update_from_its_own_callback_is_refused() -> None:
    """Re-entrant update raises a clear RuntimeError; the outer update finishes."""
    tweener, box = Tweener(), Box()
    keep = Box()
    tweener.to(keep, {"x": 1.0}, 0.1, on_complete=lambda: tweener.update(0.1))
    tweener.to(box, {"x": 1.0}, 1.0)
    with pytest.raises(RuntimeError, match=r"update\(\) called from inside"):
        tweener.update(0.5)
    assert box.x == 0.5
    tweener.update(0.25)
    assert box.x == 0.75


def test_adding_and_killing_from_callbacks() -> None:
    """Added in a callback: runs from the next update. Killed: fires nothing more."""
    tweener, log = Tweener(), []
    late, victim = Box(), Box()
    added: list[object] = []

    def add() -> None:
        added.append(tweener.to(late, {"x": 1.0}, 1.0))
        log.append("add")

    keep = [Box(), Box()]
    doomed = tweener.to(victim, {"x": 1.0}, 0.5, on_complete=lambda: log.append("victim"))
    tweener.to(keep[0], {"x": 1.0}, 0.25, on_complete=add)
    tweener.to(keep[1], {"x": 1.0}, 0.3, on_complete=doomed.kill)
    tweener.update(1.0)
    assert log == ["add"] and late.x == 0.0 and doomed.killed
    assert len(tweener) == 1
    tweener.update(0.5)
    assert late.x == 0.5


def test_len_and_tweens_of_never_count_killed_animations() -> None:
    """kill() shows at once in len() and tweens_of()."""
    tweener, box = Tweener(), Box()
    a = tweener.to(box, {"x": 1.0}, 1.0)
    tweener.to(box, {"y": 1.0}, 1.0)
    other = Box()
    tweener.follow(other, "x", 1.0, method="approach", half_life=0.5)
    assert len(tweener) == 3
    a.kill()
    assert len(tweener) == 2 and len(tweener.tweens_of(box)) == 1
    tweener.update(0.1)
    assert len(tweener) == 2


# ---------------------------------------------------------------------- checked at creation
class ReadOnly:
    @property
    def x(self) -> float:
        return 1.0


@dataclasses.dataclass(frozen=True)
class Frozen:
    x: float = 0.0


class Slotted:
    __slots__ = ("y",)
    x = 0.0  # a class attribute the instance cannot shadow


Pair = namedtuple("Pair", "x y")


@pytest.mark.parametrize(
    "target", [ReadOnly(), Frozen(), Slotted(), Pair(0.0, 0.0)], ids=lambda t: type(t).__name__
)
@pytest.mark.parametrize("call", ["to", "follow"])
def test_a_property_that_cannot_be_written_is_refused_at_the_call(
    target: object, call: str
) -> None:
    """to()/follow() on a read-only attribute raise at the call, naming it."""
    tweener = Tweener()
    with pytest.raises(ValueError, match=r"'x'.*cannot be written"):
        if call == "to":
            tweener.to(target, {"x": 2.0}, 1.0)
        else:
            tweener.follow(target, "x", 2.0, method="approach", half_life=0.5)
    assert len(tweener) == 0


def test_the_checks_a_tween_start_keeps_give_the_same_verdicts_again() -> None:
    """Split paths and per-class writability verdicts are kept between tween starts: the
    second and third starts refuse and accept exactly what the first did, a bad path too."""
    tweener, box = Tweener(), Touchy(limit=10.0)
    for _ in range(3):
        with pytest.raises(ValueError, match=r"'x'.*cannot be written"):
            tweener.to(ReadOnly(), {"x": 2.0}, 1.0)
        with pytest.raises(ValueError, match=r"'x'.*cannot be written"):
            tweener.to(Frozen(), {"x": 2.0}, 1.0)
        with pytest.raises(ValueError, match="dotted identifiers"):
            tweener.to(box, {"x.": 2.0}, 1.0)
        with pytest.raises(TypeError, match="must be a str"):
            tweener.to(box, {1: 2.0}, 1.0)
        tweener.to(box, {"x": 1.0}, 1.0)
    assert len(tweener) == 3


def test_a_writable_property_and_slot_are_accepted() -> None:
    """Writable properties, slots and plain attributes pass the check untouched."""

    class Slots:
        __slots__ = ("__weakref__", "x")

        def __init__(self) -> None:
            self.x = 0.0

    tweener, s, t = Tweener(), Slots(), Touchy(limit=10.0)
    tweener.to(s, {"x": 1.0}, 1.0)
    tweener.to(t, {"x": 1.0}, 1.0)
    assert t.x == 0.0  # the check writes nothing through a user's property
    tweener.update(1.0)
    assert s.x == 1.0 and t.x == 1.0


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_a_start_value_that_turned_non_finite_is_refused_when_it_starts(bad: float) -> None:
    """The start value read at the start must be finite; the tween does not run."""
    tweener, box, other = Tweener(), Box(), Box()
    tw = tweener.to(box, {"x": 1.0}, 1.0, delay=0.5)
    tweener.to(other, {"x": 1.0}, 1.0)
    box.x = bad
    with pytest.raises(ValueError, match=r"property 'x' start value must be finite"):
        tweener.update(0.75)
    assert tw.killed and other.x == 0.75
    assert box.x is bad or (math.isnan(box.x) and math.isnan(bad))
    tweener.update(0.25)
    assert other.x == 1.0


def test_a_relative_end_that_overflows_is_refused() -> None:
    """1e308 "+=1e308" would end at inf: refused at the call, or at the start if the
    value read then makes it overflow, with the path named."""
    tweener, box = Tweener(), Box(1e308)
    with pytest.raises(ValueError, match=r"property 'x' end value must be finite"):
        tweener.to(box, {"x": "+=1e308"}, 1.0)
    box.x = 1.0
    tweener.to(box, {"x": "+=1e308"}, 1.0, delay=0.25)
    box.x = 1e308
    with pytest.raises(ValueError, match=r"property 'x' end value must be finite"):
        tweener.update(0.5)
    assert box.x == 1e308 and len(tweener) == 0


def test_a_non_finite_tuple_start_is_refused() -> None:
    """Vectors are checked component by component."""
    tweener, box = Tweener(), Box()
    tweener.to(box, {"pos": (1.0, 1.0)}, 1.0, delay=0.1)
    box.pos = (0.0, math.nan)
    with pytest.raises(ValueError, match=r"property 'pos' start value must be finite"):
        tweener.update(0.5)
    assert box.pos[0] == 0.0


def test_a_follow_that_would_write_nan_is_killed() -> None:
    """A goal that turns NaN never reaches the target."""
    tweener, box = Tweener(), Box()
    goal = [5.0]
    tweener.follow(box, "x", lambda: goal[0], method="approach", half_life=0.5)
    tweener.update(0.5)
    written = box.x
    goal[0] = math.nan
    with pytest.raises(ValueError, match=r"goal"):
        tweener.update(0.5)
    assert box.x == written


def test_a_scalar_end_for_a_vector_attribute_is_refused() -> None:
    """to(obj, {"vec": 5.0}) on a Vector2 attribute is refused like Tween(Vector2, 5.0)."""
    pygame = pytest.importorskip("pygame")

    class Ship:
        def __init__(self) -> None:
            self.vec = pygame.Vector2(1.0, 2.0)

    ship = Ship()
    with pytest.raises(TypeError, match=r"'vec'"):
        Tweener().to(ship, {"vec": 5.0}, 1.0)
    with pytest.raises(TypeError, match=r"'x'"):
        Tweener().to(Box(), {"x": (1.0, 2.0)}, 1.0)


def test_a_step_past_the_largest_float_is_refused() -> None:
    """The clock never reaches inf (inf - inf would be NaN): refused, nothing changed."""
    tweener, box = Tweener(time_scale=10.0), Box()
    tweener.to(box, {"x": 1.0}, 1.0, repeat=-1, yoyo=True)
    tweener.update(0.05)
    with pytest.raises(ValueError, match=r"dt=1e\+308 \(times time_scale 10.0\) takes"):
        tweener.update(1e308)
    assert tweener.time == 0.5 and box.x == 0.5
    tweener.update(1e300)
    assert math.isfinite(box.x)
