"""Sequence, Parallel, Wait, Call and the + / & operators."""

from __future__ import annotations

import math
from typing import Any

import pytest

from tweenlib.tween import Call, Parallel, Sequence, Timeline, Tween, Tweener, Wait


def test_sequence_hands_leftover_to_the_next_step_in_the_same_frame() -> None:
    """One update crossing the end of step 1 moves step 2 by the rest."""
    a, b = Tween(0.0, 1.0, 1.0), Tween(0.0, 10.0, 1.0)
    seq = Sequence(a, b)
    assert seq.update(1.25) == 0.0
    assert a.value == 1.0 and b.value == 2.5
    assert seq.update(1.0) == 0.25 and seq.done and b.value == 10.0


def test_operators_build_sequences_and_parallels() -> None:
    """a + b is a Sequence, a & b a Parallel; durations add / take the max."""
    a, b, c = Tween(0, 1, 1.0), Tween(0, 1, 2.0), Tween(0, 1, 0.5)
    seq = a + b
    assert isinstance(seq, Sequence) and seq.total_duration == 3.0
    par = seq & c
    assert isinstance(par, Parallel) and par.total_duration == 3.0
    assert par.steps == (seq, c)


def test_wait_and_call_in_a_sequence() -> None:
    """Wait leaves a gap; Call fires when reached, once."""
    log: list[str] = []
    seq = Wait(0.5) + Call(lambda: log.append("go")) + Tween(0.0, 1.0, 1.0)
    seq.update(0.4)
    assert log == []
    seq.update(0.2)
    assert log == ["go"]
    seq.update(10.0)
    assert log == ["go"]


def test_parallel_runs_children_together() -> None:
    """Children of a Parallel all advance by the same time."""
    a, b = Tween(0.0, 1.0, 1.0), Tween(0.0, 1.0, 4.0, delay=1.0)
    par = Parallel(a, b)
    par.update(2.0)
    assert a.value == 1.0 and b.value == 0.25 and par.total_duration == 5.0


def test_composites_repeat_and_yoyo_as_a_whole() -> None:
    """A yoyo sequence plays its steps backwards on odd loops."""
    a, b = Tween(0.0, 1.0, 1.0), Tween(0.0, 1.0, 1.0)
    seq = Sequence(a, b, repeat=2, yoyo=True)
    assert seq.total_duration == 6.0
    seq.update(2.5)  # loop 1 mirrored: cycle time 1.5 -> b at 0.5, a at its end
    assert (a.value, b.value) == (1.0, 0.5)
    seq.update(1.0)  # cycle time 0.5 -> a at 0.5, b back at its start
    assert (a.value, b.value) == (0.5, 0.0)
    seq.update(1.75)  # loop 2 forward: cycle time 1.25
    assert (a.value, b.value) == (1.0, 0.25)
    seq.update(1.0)
    assert seq.done and (a.value, b.value) == (1.0, 1.0)


def test_plain_repeat_starts_children_afresh() -> None:
    """A repeating (non-yoyo) sequence fires its children's callbacks each loop."""
    log: list[str] = []
    a = Tween(
        0.0, 1.0, 0.5, on_start=lambda: log.append("a"), on_complete=lambda: log.append("a!")
    )
    seq = Sequence(a, Wait(0.5), repeat=2, delay=0.25)
    seq.update(0.5)
    seq.update(1.0)
    seq.update(2.0)
    assert log == ["a", "a!"] * 3 and seq.done


def test_nesting_anything_in_anything() -> None:
    """A timeline inside a parallel inside a sequence, with a delay on the middle one."""
    x, y, z = Tween(0.0, 1.0, 1.0), Tween(0.0, 1.0, 1.0), Tween(0.0, 1.0, 1.0)
    tl = Timeline().add(x).add(y, at="<+=0.5")
    par = Parallel(tl, delay=0.5)
    seq = par + z
    assert seq.total_duration == 0.5 + 1.5 + 1.0
    seq.update(1.75)
    assert (x.value, y.value, z.value) == (1.0, 0.75, 0.0)
    seq.update(1.0)
    assert (y.value, z.value) == (1.0, 0.75)


def test_reverse_a_sequence() -> None:
    """A reversed sequence plays its steps backwards, last step first."""
    a, b = Tween(0.0, 1.0, 1.0), Tween(0.0, 1.0, 1.0)
    seq = a + b
    seq.update(2.0)
    seq.reverse()
    seq.update(1.5)
    assert (a.value, b.value) == (0.5, 0.0)
    seq.update(1.0)
    assert seq.done and a.value == 0.0


def test_seek_a_sequence_backwards_restores_values() -> None:
    """Seeking back undoes the later steps."""
    a, b = Tween(0.0, 1.0, 1.0), Tween(5.0, 6.0, 1.0)
    seq = a + b
    seq.seek(2.0)
    assert (a.value, b.value) == (1.0, 6.0)
    seq.seek(0.5)
    assert (a.value, b.value) == (0.5, 5.0)


def test_kill_a_nested_step_leaves_the_rest_running() -> None:
    """A killed child fires nothing more; its siblings carry on."""
    log: list[str] = []
    a = Tween(0.0, 1.0, 1.0, on_complete=lambda: log.append("a"))
    b = Tween(0.0, 1.0, 1.0, on_complete=lambda: log.append("b"))
    seq = a + b
    seq.update(0.5)
    a.kill()
    seq.update(2.0)
    assert log == ["b"] and a.value == 0.5


def test_sequence_of_forever_step_must_end_with_it() -> None:
    """A forever-repeating step can only be the last one."""
    endless = Tween(0, 1, 1.0, repeat=-1)
    seq = Sequence(Tween(0, 1, 1.0), endless)
    assert seq.total_duration == math.inf
    with pytest.raises(ValueError, match="step 0 repeats forever, so step 1 would never start"):
        Sequence(Tween(0, 1, 1.0, repeat=-1), Tween(0, 1, 1.0))
    with pytest.raises(ValueError, match="repeat must be 0 for an endless cycle"):
        Parallel(Tween(0, 1, 1.0, repeat=-1), repeat=2)


def test_bad_steps_are_refused_and_nothing_is_adopted() -> None:
    """Non-animations, steps used twice, and steps owned elsewhere raise; no change."""
    a = Tween(0, 1, 1)
    with pytest.raises(TypeError, match=r"Sequence step 1 must be an Animation, got 3"):
        Sequence(a, 3)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"Parallel step 1 .* is given twice"):
        Parallel(a, a)
    assert a.update(0.5) == 0.0  # still free: no parent was set
    b = Tween(0, 1, 1)
    Sequence(b)
    with pytest.raises(
        ValueError, match=r"Sequence step 0 .* already belongs to another animation"
    ):
        Sequence(b)
    c = Tween(0, 1, 1)
    Tweener().add(c)
    with pytest.raises(ValueError, match="already belongs to a Tweener"):
        Parallel(c)
    with pytest.raises(ValueError, match=r"seconds must be >= 0, got -1"):
        Wait(-1)
    with pytest.raises(TypeError, match="fn must be callable"):
        Call(None)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="fn must be callable or None, got 5"):
        Call(5)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="repeat must be >= -1"):
        Sequence(Tween(0, 1, 1), repeat=-3)


# --- zero-length children and backward renders (issue 9, item 4) ---------------------------
def _yoyo_call_count(steps: list[float], backward: bool = True) -> int:
    log: list[int] = []
    inner = Sequence(Call(lambda: log.append(1), backward=backward), Wait(1.0))
    seq = Sequence(Wait(0.5), inner, repeat=2, yoyo=True)
    for dt in steps:
        seq.update(dt)
    return len(log)


def test_a_call_at_a_yoyo_turn_fires_on_each_pass_whatever_the_frames() -> None:
    """Loops 0 and 2 pass the Call forwards and the mirrored loop 1 backwards: three calls
    (two with backward=False), in one update or in 600 frames of 1/60 (a frame of the
    mirrored loop lands exactly on the Call's time)."""
    assert _yoyo_call_count([10.0]) == _yoyo_call_count([1 / 60] * 600) == 3
    once, frames = [10.0], [1 / 60] * 600
    assert _yoyo_call_count(once, False) == _yoyo_call_count(frames, False) == 2


def test_seeking_back_onto_a_zero_length_tween_shows_its_start_value() -> None:
    """Arriving backwards at a zero-length step's time is being before it."""
    snap = Tween(0.0, 1.0, 0.0)
    seq = Sequence(snap, Wait(1.0))
    seq.seek(0.5)
    assert snap.value == 1.0
    seq.seek(0.25)
    seq.seek(0.0)
    assert snap.value == 0.0


def test_a_call_reached_again_after_a_backward_seek_onto_it_fires_again() -> None:
    """Forward over a Call, back exactly onto it (taken back: called, unless
    backward=False), forward again: it fires again."""
    for backward, back in ((True, ["c", "c"]), (False, ["c"])):
        log: list[str] = []
        call = Call(lambda log=log: log.append("c"), backward=backward)  # type: ignore[misc]
        seq = Sequence(Wait(0.5), call, Wait(0.5))
        seq.seek(0.75, fire_callbacks=True)
        seq.seek(0.5, fire_callbacks=True)
        assert log == back
        seq.seek(0.75, fire_callbacks=True)
        assert log == [*back, "c"]


def test_reversing_to_the_start_and_playing_again_calls_a_leading_call_again() -> None:
    """A Call at time 0 is called on every forward play from the start."""
    log: list[str] = []
    seq = Call(lambda: log.append("c")) + Tween(0.0, 1.0, 1.0)
    seq.update(0.5)
    seq.reverse()
    seq.update(1.0)
    assert seq.done
    seq.reverse()
    seq.update(0.25)
    assert log == ["c", "c"]


# --- bounded work per update (issue 9, item 6) ----------------------------------------------
def _counted(log: list[str], name: str) -> Any:
    return lambda: log.append(name)


@pytest.mark.parametrize("dt", [1e9, 1e300])
def test_forever_composites_cap_the_callbacks_of_one_update(dt: float) -> None:
    """A forever sequence with a Call per loop records at most MAX_REPEATS_PER_UPDATE
    callbacks in one huge update, then lands on the exact phase."""
    from tweenlib.tween import MAX_REPEATS_PER_UPDATE

    log: list[str] = []
    a = Tween(0.0, 1.0, 0.5)
    seq = Sequence(Call(_counted(log, "c")), a, Wait(0.5), repeat=-1, on_repeat=_counted(log, "r"))
    seq.update(dt)
    assert 0 < len(log) <= MAX_REPEATS_PER_UPDATE + 2
    r = math.fmod(dt, 1.0)  # (0.0 for these: exactly on a boundary, the end of a loop)
    assert a.value == a.value_at(min(r if r > 0.0 else 1.0, 0.5))


def test_a_huge_finite_inner_repeat_inside_a_forever_parent_is_bounded_per_update() -> None:
    """Inner 10**5 loops with on_repeat in a forever parent: one huge update records about
    the callbacks of one parent loop (not 10**5 × MAX_REPEATS_PER_UPDATE)."""
    log: list[str] = []
    inner = Tween(0.0, 1.0, 2**-17, repeat=10**5 - 1, on_repeat=_counted(log, "r"))
    par = Parallel(inner, Wait(2.0), repeat=-1)
    par.update(1e9 + 1.5)
    assert 10**5 - 1 <= len(log) <= 3 * 10**5
    assert inner.value == 1.0  # 1.5 s into the parent's loop: the inner has finished


def test_finite_repeats_without_callbacks_do_not_walk_each_loop() -> None:
    """A billion silent loops in one update: the work is the callbacks (none), not dt."""
    a = Tween(0.0, 1.0, 1.0)
    seq = Sequence(a, repeat=10**9, yoyo=True)
    seq.update(1e9 - 0.25)  # loop 999_999_999 is mirrored (odd): 0.75 into it
    assert a.value == 0.25


def test_a_forever_child_cannot_sit_inside_a_repeating_parent() -> None:
    """A forever child makes its parent endless, so the parent cannot also repeat."""
    with pytest.raises(ValueError, match="repeat must be 0 for an endless cycle"):
        Sequence(Wait(1.0), Tween(0, 1, 1.0, repeat=-1), repeat=-1)


@pytest.mark.parametrize("frames", [1, 7, 100])
def test_a_step_whose_offset_rounds_still_completes(frames: int) -> None:
    """0.2 + 0.1 lays the last step at 0.30000000000000004, so the sequence's end minus its
    offset rounds below its duration: it must still reach its end and fire on_complete."""
    log: list[str] = []
    last = Tween(1.0, 0.0, 0.2, on_complete=lambda: log.append("last"))
    seq = Sequence(
        Tween(0.0, 1.0, 0.2, on_complete=lambda: log.append("first")),
        Wait(0.1),
        last,
        on_complete=lambda: log.append("seq"),
    )
    for _ in range(frames):
        seq.update(0.6 / frames)
    assert log == ["first", "last", "seq"]
    assert last.value == 0.0 and seq.done


def test_parent_and_driver_name_who_runs_an_animation() -> None:
    """``parent``: the composite a step was added to; ``driver``: the Tweener running a
    root. A nested step has no driver of its own (its root's runs it)."""
    inner, last = Tween(0.0, 1.0, 1.0), Tween(0.0, 1.0, 1.0)
    par = Parallel(inner)
    seq = Sequence(par, last)
    assert (inner.parent, par.parent, last.parent, seq.parent) == (par, seq, seq, None)
    tweener = Tweener()
    assert seq.driver is None
    tweener.add(seq)
    assert seq.driver is tweener and inner.driver is None and par.driver is None
    with pytest.raises(ValueError, match="is nested in Parallel; add that"):
        tweener.add(inner)
    with pytest.raises(AttributeError):
        inner.parent = None  # type: ignore[misc]  # read-only: composites set it
