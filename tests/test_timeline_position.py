"""Timeline's position parameter in GSAP's grammar, and the children made in one call
(issue 11, "Timelines and playback": position parameter, to/from_/from_to/set/call,
start_of and iteration)."""

from __future__ import annotations

from typing import Any

import pytest

from tweenlib.tween import Call, PropTween, Timeline, Tween, Tweener


def T(duration: float, **kw: Any) -> Tween[float]:
    return Tween(0.0, 1.0, duration, **kw)


def starts(tl: Timeline) -> list[float]:
    return [start for start, _ in tl]


class Box:
    def __init__(self) -> None:
        self.x = 0.0
        self.y = 0.0


# --- measured from the end of the timeline, as GSAP ------------------------------------
def test_default_and_relative_positions_are_measured_from_the_timeline_end() -> None:
    """GSAP: None, "+=" and "-=" count from the timeline's end (its latest child end), not
    from the end of the child added last: a short child added at 0 after a long one does
    not pull the next one back."""
    long, short = T(2.0), T(0.5)
    tl = Timeline().add(long).add(short, at=0.0)
    tl.add(a := T(1.0))  # the end is 2.0 (the long child), not 0.5
    tl.add(b := T(1.0), at=0.0).add(c := T(1.0), at="+=0.5").add(d := T(1.0), at=0.25)
    tl.add(e := T(1.0), at="-=0.5")
    assert [tl.start_of(x) for x in (a, b, c, d, e)] == [2.0, 0.0, 3.5, 0.25, 4.0]
    assert tl.total_duration == 5.0


def test_label_default_is_the_timeline_end() -> None:
    tl = Timeline().add(T(2.0)).add(T(0.5), at=0.0).label("after")
    assert tl.labels == {"after": 2.0}


@pytest.mark.parametrize(
    ("at", "expected"),
    [
        ("<", 1.0),  # the start of the child added last (a 2 s child at 1.0)
        (">", 3.0),  # its end
        ("<0.5", 1.5),
        ("<-0.5", 0.5),
        ("<+=0.5", 1.5),
        ("<-=0.5", 0.5),
        (">-0.2", 2.8),
        (">0.2", 3.2),
        (">+=0.2", 3.2),
        (">-=0.2", 2.8),
        ("<50%", 2.0),  # 50% into the child added last (2 s)
        (">-25%", 2.5),  # 25% of the child added last before its end
        ("<+=50%", 1.5),  # with "=": 50% of the child being added (1 s)
        ("-=25%", 3.75),  # the end (4.0) less 25% of the child being added
        ("+=50%", 4.5),
        ("intro+=0.3", 0.8),
        ("intro-=0.3", 0.2),
        ("intro+=10%", 0.6),  # 10% of the child being added
        ("intro", 0.5),
        ("1.5", 1.5),  # a number as a string: seconds (GSAP)
        (1.5, 1.5),
        (0, 0.0),
        (" < 0.5 ", 1.5),
    ],
)
def test_every_form_of_the_grammar(at: Any, expected: float) -> None:
    """Each position form of GSAP's grammar, on a timeline whose end (4.0) is not the end
    of the child added last (3.0)."""
    tl = Timeline().add(T(4.0)).label("intro", at=0.5).add(T(2.0), at=1.0)
    child = T(1.0)
    tl.add(child, at=at)
    assert tl.start_of(child) == pytest.approx(expected, abs=1e-15)


def test_percentages_count_a_childs_total_duration() -> None:
    """A percentage is of the total duration (delay and repeats in), as GSAP's."""
    tl = Timeline().add(T(1.0, delay=1.0, repeat=1))  # total 3.0
    tl.add(child := T(1.0, repeat=3), at="<50%")  # 1.5 into the first
    tl.add(late := T(1.0), at="-=25%")  # the end (1.5 + 4.0) less 0.25
    assert (tl.start_of(child), tl.start_of(late)) == (1.5, 5.25)


def test_before_any_child_the_pointers_are_at_zero() -> None:
    tl = Timeline()
    tl.add(a := T(1.0), at="<0.5")
    assert tl.start_of(a) == 0.5
    assert Timeline().add(b := T(1.0), at=">").start_of(b) == 0.0


def test_a_timeline_with_an_endless_child_measures_from_its_first_play() -> None:
    """An endless timeline has no end: GSAP measures from the end of the first play of the
    child added last, and so do the defaults and "+=" here."""
    spin = T(1.0, repeat=-1, delay=0.5)
    tl = Timeline().add(spin, at=1.0).add(after := T(1.0)).add(more := T(1.0), at=">")
    assert (tl.start_of(after), tl.start_of(more)) == (2.5, 3.5)


def test_labels_and_calls_chain_and_read_back() -> None:
    """add, label, to, call... return the timeline; iteration gives (start, child) in start
    order and start_of one child's start."""
    box = Box()
    fn = lambda: None  # noqa: E731
    tl = (
        Timeline()
        .to(box, {"x": 10.0}, 1.0)
        .label("mid")
        .from_(box, {"y": 5.0}, 0.5, at="mid-=0.5")
        .call(fn, at="<")
        .set(box, {"x": 3.0}, at=2.0)
    )
    kinds = [(start, type(child).__name__) for start, child in tl]
    assert kinds == [(0.0, "PropTween"), (0.5, "PropTween"), (0.5, "Call"), (2.0, "PropTween")]
    first = next(iter(tl))[1]
    assert tl.start_of(first) == 0.0 and tl.labels == {"mid": 1.0}
    with pytest.raises(ValueError, match="is not in this timeline"):
        tl.start_of(T(1.0))


# --- to / from_ / from_to / set / call: values at given times --------------------------
def test_to_from_and_from_to_values_at_given_times() -> None:
    box = Box()
    box.x, box.y = 2.0, 7.0
    tl = (
        Timeline()
        .to(box, {"x": 10.0}, 1.0)  # 0..1: 2 -> 10
        .from_(box, {"y": 3.0}, 1.0, at=0.5)  # 0.5..1.5: 3 -> 7 (the value it held)
        # 1.5..2: 0 -> -4; read when it starts (immediate_render would write x = 0 now,
        # and the first tween would start from it)
        .from_to(box, {"x": 0.0}, {"x": -4.0}, 0.5, ease="linear", immediate_render=False)
    )
    tl.update(0.75)
    assert (box.x, box.y) == (8.0, 4.0)
    tl.update(0.75)
    assert (box.x, box.y) == (0.0, 7.0)  # the from_to starts at 1.5: its start value
    tl.update(0.25)
    assert box.x == -2.0
    tl.update(1.0)
    assert (box.x, box.y, tl.done) == (-4.0, 7.0, True)


def test_set_is_zero_length_and_applies_at_its_time_both_ways() -> None:
    """set shows its values once the playhead reaches its time and the ones before once
    taken back."""
    box = Box()
    tl = Timeline().set(box, {"x": 5.0}, at=1.0).to(box, {"y": 1.0}, 2.0, at=0.0)
    tl.update(0.5)
    assert box.x == 0.0
    tl.update(0.5)
    assert box.x == 5.0
    tl.seek(0.5)
    assert box.x == 0.0


def test_call_fires_at_its_time_both_ways_and_forward_only_on_request() -> None:
    log: list[str] = []
    tl = (
        Timeline()
        .add(T(2.0))
        .call(lambda: log.append("both"), at=0.5)
        .call(lambda: log.append("fwd"), at=1.0, backward=False)
    )
    tl.update(1.5)
    assert log == ["both", "fwd"]
    tl.reverse()
    tl.update(1.5)
    assert log == ["both", "fwd", "both"]


def test_the_one_call_forms_check_their_options() -> None:
    box, tl = Box(), Timeline()
    with pytest.raises(TypeError, match=r"to\(\) got an unknown option 'eas'; did you mean"):
        tl.to(box, {"x": 1.0}, 1.0, eas="out_quad")  # type: ignore[call-arg]
    with pytest.raises(TypeError, match=r"from_\(\) takes no overwrite"):
        tl.from_(box, {"x": 1.0}, 1.0, overwrite="all")  # type: ignore[call-arg]
    with pytest.raises(ValueError, match="duration must be >= 0"):
        tl.to(box, {"x": 1.0}, -1.0)
    with pytest.raises(ValueError, match="no label 'nope'"):
        tl.to(box, {"x": 1.0}, 1.0, at="nope")
    assert list(tl) == []


def test_a_timelines_tweens_run_in_a_tweener_with_auto_overwrite() -> None:
    """A Timeline.to tween starting later takes x from an older running tween."""
    box, tweener = Box(), Tweener()
    old = tweener.to(box, {"x": 100.0}, 10.0)
    tweener.add(Timeline().to(box, {"x": -1.0}, 1.0, at=0.5))
    tweener.update(0.75)
    assert "x" not in old.props
    tweener.update(1.0)
    assert box.x == -1.0


# --- bad input ---------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("at", "match"),
    [
        ("intr", r"at='intr': no label 'intr'; did you mean \['intro'\]"),
        ("intro+=x", r"at='intro\+=x': the offset 'x' is not a number; a position is"),
        ("<abc", r"at='<abc': 'abc' after '<' is not an offset; a position is seconds"),
        (">+-1", r"'\+-1' after '>' is not an offset"),
        ("+=1_0", r"the offset '1_0' is not a number"),  # no Python-only number syntax
        ("+=inf", r"the offset 'inf' is not a number"),
        ("<1e400", r"'1e400' is past the largest float"),
        ("-=10", r"at='-=10' resolves to -9.0, before the timeline's start"),
        ("", r"at='': no label ''"),
    ],
)
def test_bad_position_strings_show_the_grammar_or_the_closest_labels(at: str, match: str) -> None:
    tl = Timeline().add(T(1.0)).label("intro", at=0.5)
    child = T(1.0)
    with pytest.raises(ValueError, match=match):
        tl.add(child, at=at)
    assert len(tl.steps) == 1 and child.parent is None


def test_a_label_has_no_child_to_take_a_percentage_of() -> None:
    tl = Timeline().add(T(1.0))
    with pytest.raises(ValueError, match="a percentage after '\\+=' / '-=' is of the child"):
        tl.label("x", at="+=10%")
    tl.label("y", at="<50%")  # of the child added last: fine
    assert tl.labels == {"y": 0.5}
    for name in ("1.5", "<a", "a=b", " "):
        with pytest.raises(ValueError, match="label name must be"):
            tl.label(name)


def test_an_unknown_label_never_appends() -> None:
    """A typo is an error (GSAP would add the label at the end)."""
    tl = Timeline().add(T(1.0)).label("menu", at=0.2)
    with pytest.raises(ValueError, match=r"did you mean \['menu'\]"):
        tl.add(T(1.0), at="mneu+=0.1")
    assert tl.labels == {"menu": 0.2} and len(tl.steps) == 1


def test_to_in_a_running_timeline_is_known_to_the_tweener() -> None:
    box, tweener = Box(), Tweener()
    tl = tweener.add(Timeline().add(T(1.0)))
    tweener.update(0.5)
    tl.to(box, {"x": 4.0}, 1.0, at=0.5)
    assert [type(t) for t in tweener.tweens_of(box)] == [PropTween]
    tweener.update(0.5)
    assert box.x == 2.0
    assert isinstance(Timeline().call(print).steps[0], Call)
