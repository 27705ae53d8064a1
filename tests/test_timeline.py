"""Timeline: placement by absolute time, position strings and labels."""

from __future__ import annotations

from typing import Any

import pytest

from tweenlib.tween import Call, Timeline, Tween, Tweener


def _starts(tl: Timeline) -> list[float]:
    return [start for start, _ in tl]


def test_positions() -> None:
    """None, numbers, "+=", "-=", "<", "<+=", ">" and labels place children as documented."""
    a, b, c, d, e, f = (Tween(0, 1, 1.0) for _ in range(6))
    tl = Timeline()
    tl.add(a)  # 0: the previous end of nothing
    tl.add(b, at="+=0.5")  # 1.5
    tl.add(c, at="-=0.25")  # 2.25
    tl.add(d, at="<")  # 2.25
    tl.label("late", at=4.0)
    tl.add(e, at="late-=0.5")  # 3.5
    tl.add(f, at="<+=0.125")  # 3.625
    assert sorted(_starts(tl)) == [0.0, 1.5, 2.25, 2.25, 3.5, 3.625]
    assert tl.total_duration == 4.625
    assert tl.labels == {"late": 4.0}


def test_absolute_and_previous_end() -> None:
    """A number is absolute; ">" is the previous end; "late+=x" offsets a label."""
    a, b, c = Tween(0, 1, 2.0), Tween(0, 1, 1.0), Tween(0, 1, 1.0)
    tl = Timeline().add(a, at=1.0).add(b, at=">").label("x").add(c, at="x+=1")
    assert sorted(_starts(tl)) == [1.0, 3.0, 5.0]


def test_timeline_plays_children_at_their_times() -> None:
    """Overlapping children each follow their own time; callbacks in time order."""
    log: list[str] = []
    a = Tween(0.0, 1.0, 1.0, on_complete=lambda: log.append("a"))
    b = Tween(0.0, 1.0, 1.0, on_start=lambda: log.append("b"))
    tl = Timeline().add(a).add(b, at=0.5).add(Call(lambda: log.append("c")), at=0.25)
    tl.update(2.0)  # one big update: still c (0.25), b (0.5), a (1.0)
    assert log == ["c", "b", "a"]
    assert a.value == 1.0 and b.value == 1.0


def test_timeline_repeat_yoyo_and_nesting() -> None:
    """A timeline repeats and yoyos as a whole, and nests in another."""
    a = Tween(0.0, 1.0, 1.0)
    inner = Timeline(repeat=1, yoyo=True).add(a, at=0.5)
    outer = Timeline().add(inner, at=1.0)
    assert inner.total_duration == 3.0 and outer.total_duration == 4.0
    outer.update(2.0)  # inner at 1.0: a at 0.5
    assert a.value == 0.5
    outer.update(1.25)  # inner at 2.25: mirrored loop, cycle time 1.5 − 0.75 -> a at 0.25
    assert a.value == pytest.approx(0.25)
    outer.update(1.0)
    assert outer.done and a.value == 0.0


def test_adding_to_a_running_timeline() -> None:
    """A child added while it runs extends the timeline."""
    tl = Timeline().add(Tween(0, 1, 1.0))
    tw = Tweener()
    tw.add(tl)
    tw.update(0.5)
    late = Tween(0.0, 1.0, 1.0)
    tl.add(late, at=1.0)
    tw.update(1.0)
    assert late.value == 0.5 and tl.total_duration == 2.0


def test_attribute_tweens_added_to_a_running_timeline_are_known_to_the_tweener() -> None:
    """tweens_of and kill see a PropTween added to a timeline the Tweener already runs."""
    from tweenlib.tween import PropTween

    class Box:
        x = 0.0

    box, tw = Box(), Tweener()
    tl = Timeline().add(Tween(0, 1, 1.0))
    tw.add(tl)
    inner = PropTween(box, {"x": 4.0}, 1.0)
    tl.add(inner, at=0.0)
    assert tw.tweens_of(box) == [inner]
    tw.kill(box)
    tw.update(0.5)
    assert box.x == 0.0


@pytest.mark.parametrize(
    ("at", "error", "match"),
    [
        ("intr", ValueError, r"at='intr': no label 'intr'; did you mean \['intro'\]"),
        ("nope+=1", ValueError, r"no label 'nope'"),
        ("-=5", ValueError, r"at='-=5' resolves to -4.0, before the timeline's start"),
        ("+=abc", ValueError, r"at='\+=abc': the offset 'abc' is not a number"),
        (-1.0, ValueError, r"at must be >= 0, got -1.0"),
        (float("nan"), ValueError, r"at must be finite"),
        ([1], TypeError, r"at must be a real number"),
    ],
)
def test_bad_positions(at: Any, error: type, match: str) -> None:
    """Unknown labels (with close matches), negative results and junk raise; no change."""
    tl = Timeline().add(Tween(0, 1, 1.0)).label("intro", at=0.5)
    child = Tween(0, 1, 1.0)
    with pytest.raises(error, match=match):
        tl.add(child, at=at)
    assert len(tl.steps) == 1 and child.parent is None


def test_bad_labels_and_children() -> None:
    """Label names must be plain words; a child can be added once."""
    tl = Timeline()
    for name in ("", "<x", "a+=1", 3):
        with pytest.raises(ValueError, match="label name must be"):
            tl.label(name)  # type: ignore[arg-type]
    a = Tween(0, 1, 1.0)
    tl.add(a)
    with pytest.raises(ValueError, match="already belongs to another animation"):
        tl.add(a)
    with pytest.raises(TypeError, match="must be an Animation"):
        tl.add("tween")  # type: ignore[arg-type]
    forever = Timeline(repeat=2)
    with pytest.raises(ValueError, match="cannot hold an endless"):
        forever.add(Tween(0, 1, 1.0, repeat=-1))
    assert forever.steps == ()


def test_timeline_controls() -> None:
    """pause, seek (both ways, with callbacks), reverse, time_scale and restart on a timeline."""
    log: list[str] = []
    a = Tween(0.0, 1.0, 1.0, on_complete=lambda: log.append("a"))
    b = Tween(0.0, 1.0, 1.0, on_start=lambda: log.append("b"))
    tl = (
        Timeline(
            on_complete=lambda: log.append("tl"), on_reverse_complete=lambda: log.append("tl<")
        )
        .add(a)
        .add(b, at="-=0.5")
    )
    tl.time_scale = 2.0
    tl.update(0.25)
    assert a.value == 0.5
    tl.pause()
    tl.update(1.0)
    assert a.value == 0.5
    tl.resume()
    tl.seek(1.25, fire_callbacks=True)
    assert log == ["b", "a"] and b.value == 0.75
    tl.seek(0.25)
    assert (a.value, b.value) == (0.25, 0.0)
    tl.reverse()
    assert tl.update(0.25) == pytest.approx(0.125)
    assert tl.done and a.value == 0.0 and log[-1] == "tl<" and "tl" not in log
    tl.restart()
    tl.update(1.0)
    assert (a.value, b.value) == (1.0, 1.0) and tl.done and log.count("tl") == 1


# --- extending a finished timeline (issue 9, item 5) ---------------------------------------
def test_adding_to_a_finished_timeline_plays_the_new_child() -> None:
    """A finished timeline given a later child is running again and plays it."""
    tl = Timeline().add(Tween(0.0, 1.0, 1.0))
    tl.update(2.0)
    assert tl.done
    late = Tween(0.0, 1.0, 1.0)
    tl.add(late)
    assert not tl.done and tl.elapsed == 1.0 and tl.total_duration == 2.0
    tl.update(0.5)
    assert late.value == 0.5
    tl.update(1.0)
    assert tl.done and late.value == 1.0


def test_a_call_at_the_end_that_adds_a_child_keeps_the_timeline_in_its_tweener() -> None:
    """The last Call adds a child: the Tweener keeps the timeline and the child plays."""
    tweener, tl = Tweener(), Timeline()
    late = Tween(0.0, 1.0, 1.0)
    tl.add(Tween(0.0, 1.0, 0.5)).add(Call(lambda: tl.add(late)))
    tweener.add(tl)
    tweener.update(0.5)  # reaches the Call: the timeline ends and is extended in one frame
    assert len(tweener) == 1 and not tl.done
    tweener.update(0.25)
    assert late.value == 0.25
    tweener.update(1.0)
    assert late.value == 1.0 and tl.done and len(tweener) == 0


def test_adding_to_a_timeline_that_ran_backwards_to_its_start_changes_nothing_done() -> None:
    """A reversed timeline at time 0 is done; a child added later does not revive it."""
    tl = Timeline().add(Tween(0.0, 1.0, 1.0))
    tl.update(0.5)
    tl.reverse()
    tl.update(1.0)
    assert tl.done
    tl.add(Tween(0.0, 1.0, 1.0))
    assert tl.done
