"""Tweener: attribute tweens, overwrite policies, weak targets, callbacks that mutate it,
follows, and bad input."""

from __future__ import annotations

import gc
import math
from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib.interpolate import lerp_color
from tweenlib.tween import PropTween, Sequence, Tween, Tweener


class Box:
    """A plain target."""

    def __init__(self, x: float = 0.0, y: float = 0.0) -> None:
        self.x, self.y = x, y
        self.inner = Inner()


class Inner:
    def __init__(self) -> None:
        self.z = 0.0


class Slotted:
    """A target that cannot be weakly referenced."""

    __slots__ = ("x",)

    def __init__(self) -> None:
        self.x = 0.0


class FakeSprite:
    """Duck-typed like a pygame Sprite: alive() turns False after kill()."""

    def __init__(self) -> None:
        self.x = self.y = 0.0
        self._alive = True

    def alive(self) -> bool:
        return self._alive

    def kill(self) -> None:
        self._alive = False


def run(tweener: Tweener, seconds: float, dt: float = 1 / 60) -> None:
    for _ in range(round(seconds / dt)):
        tweener.update(dt)


# --- to / from_ / from_to ----------------------------------------------------------------
def test_to_reads_the_start_when_the_tween_starts() -> None:
    """The start value is read after the delay, not when the tween is made."""
    box, tw = Box(), Tweener()
    tw.to(box, {"x": 10.0}, 1.0, delay=0.5)
    tw.update(0.25)
    box.x = 6.0  # changed during the delay
    tw.update(0.75)  # 0.5 s into the tween
    assert box.x == pytest.approx(8.0)


def test_from_and_from_to() -> None:
    """from_ goes from the given values to the current ones; from_to from one to the other."""
    box, tw = Box(x=5.0), Tweener()
    tw.from_(box, {"x": 1.0}, 1.0)
    tw.update(0.5)
    assert box.x == 3.0
    tw.update(0.5)
    assert box.x == 5.0
    other = Box()
    tw.from_to(other, {"x": 2.0, "y": 0.0}, {"x": 4.0, "y": "+=10"}, 2.0)
    tw.update(1.0)
    assert (other.x, other.y) == (3.0, 5.0)


def test_dotted_paths_and_pygame_rect() -> None:
    """'inner.z' and 'rect.center' are written through the owner."""
    import pygame

    class Sprite:
        def __init__(self) -> None:
            self.rect = pygame.Rect(0, 0, 10, 10)
            self.pos = pygame.Vector2(0, 0)

    s, box, tw = Sprite(), Box(), Tweener()
    tw.to(s, {"rect.center": (100, 50), "pos.x": 8.0}, 1.0)
    tw.to(box, {"inner.z": 4.0}, 1.0)
    tw.update(0.5)
    assert s.rect.center == (52, 27) or s.rect.center == (53, 28)  # Rect rounds its ints
    assert s.pos.x == 4.0 and box.inner.z == 2.0
    tw.update(0.5)
    assert s.rect.center == (100, 50) and s.pos.x == 8.0


def test_relative_values() -> None:
    """'+=50', '-=10' and relative=True add to the value read at the start."""
    box, tw = Box(x=100.0, y=10.0), Tweener()
    tw.to(box, {"x": "+=50", "y": "-=10"}, 1.0)
    run(tw, 1.0)
    assert (box.x, box.y) == (150.0, 0.0)
    tw.to(box, {"x": 5.0}, 1.0, relative=True)
    run(tw, 1.0)
    assert box.x == 155.0


def test_tuple_and_colour_attributes() -> None:
    """Any interpolable attribute: tuples component-wise, colour strings with lerp_color."""

    class Thing:
        pos = (0.0, 0.0)
        colour = "#000000"

    t, tw = Thing(), Tweener()
    tw.to(t, {"pos": (10.0, 20.0)}, 1.0)
    tw.to(t, {"colour": "#ffffff"}, 1.0, interpolator=lerp_color)
    tw.update(0.5)
    assert t.pos == (5.0, 10.0) and t.colour == lerp_color("#000000", "#ffffff", 0.5)
    tw.update(0.5)
    assert t.pos == (10.0, 20.0) and t.colour == "#ffffff"


@given(
    st.lists(st.floats(1e-3, 0.1), min_size=1, max_size=40),
    st.sampled_from(["linear", "in_out_cubic", "out_back"]),
)
def test_lean_path_agrees_with_the_general_path(steps: list[float], ease: str) -> None:
    """The per-frame fast path writes what the general path writes (to 1e-12), for one
    attribute and for several; the end is exact on both."""
    fast, slow = Box(), Box()
    tw = Tweener()
    lean = tw.to(fast, {"x": 3.0, "y": -2}, 1.5, ease=ease)
    tw.to(slow, {"x": 3.0, "y": -2}, 1.5, ease=ease, on_update=lambda: None)  # general
    for dt in steps:
        tw.update(dt)
        assert abs(fast.x - slow.x) <= 1e-12 and abs(fast.y - slow.y) <= 1e-12
        assert tw.stats()["lean_rows"] == (0 if lean.done or lean.elapsed == 0.0 else 2)
    if lean.done:
        assert (fast.x, fast.y) == (slow.x, slow.y) == (3.0, -2)


# --- overwrite -------------------------------------------------------------------------
def test_overwrite_auto_takes_only_the_overlapping_properties_when_the_new_one_starts() -> None:
    """The old tween keeps x until the new one starts, then only loses x."""
    box, tw = Box(), Tweener()
    old = tw.to(box, {"x": 100.0, "y": 100.0}, 2.0)
    new = tw.to(box, {"x": -100.0}, 1.0, delay=0.5)
    tw.update(0.25)
    assert old.props == ("x", "y")
    tw.update(0.5)  # new has started
    assert old.props == ("y",) and new.props == ("x",)
    run(tw, 2.0)
    assert (box.x, box.y) == (-100.0, 100.0)


def test_overwrite_all_and_none() -> None:
    """'all' kills every older tween of the target at once; 'none' lets both write."""
    box, tw = Box(), Tweener()
    a = tw.to(box, {"y": 5.0}, 1.0)
    tw.to(box, {"x": 1.0}, 1.0, overwrite="all")
    assert a.killed and tw.tweens_of(box)[0].props == ("x",)
    other, tw2 = Box(), Tweener()
    first = tw2.to(other, {"x": 10.0}, 1.0)
    tw2.to(other, {"x": 20.0}, 1.0, overwrite="none")
    tw2.update(0.5)
    assert first.props == ("x",) and not first.killed


def test_tweens_of_and_kill() -> None:
    """tweens_of lists a target's tweens; kill(target, props) trims, kill(target) ends."""
    a, b, tw = Box(), Box(), Tweener()
    ta = tw.to(a, {"x": 1.0, "y": 1.0}, 1.0)
    tb = tw.to(b, {"x": 1.0}, 1.0)
    assert tw.tweens_of(a) == [ta] and len(tw) == 2
    assert tw.kill(a, "y") == 1 and ta.props == ("x",)
    assert tw.kill(a) == 1 and ta.killed
    tw.update(0.1)
    assert len(tw) == 1 and tw.tweens_of(a) == []
    assert tw.kill() == 1 and tb.killed
    tw.update(0.1)
    assert len(tw) == 0


def test_nested_attribute_tweens_are_found_and_overwritten() -> None:
    """Tweens inside a sequence added to the Tweener count for tweens_of and kill."""
    box, tw = Box(), Tweener()
    inner = PropTween(box, {"x": 5.0}, 1.0)
    tw.add(Sequence(inner))
    assert tw.tweens_of(box) == [inner]
    tw.kill(box)
    tw.update(0.5)
    assert box.x == 0.0


# --- controls --------------------------------------------------------------------------
def test_time_scale_pause_resume() -> None:
    """Tweener time_scale scales every dt; pause freezes all; a tween's own controls work."""
    box, tw = Box(), Tweener(time_scale=2.0)
    t = tw.to(box, {"x": 1.0}, 1.0)
    tw.update(0.25)
    assert box.x == 0.5
    tw.pause()
    tw.update(1.0)
    assert box.x == 0.5 and tw.paused
    tw.resume()
    tw.time_scale = 1.0
    t.pause()
    tw.update(0.25)
    assert box.x == 0.5
    t.resume()
    t.time_scale = 0.5
    tw.update(0.5)
    assert box.x == pytest.approx(0.75)
    t.seek(0.25)
    assert box.x == 0.25
    tw.update(0.25)
    assert box.x == pytest.approx(0.375)


def test_a_finished_tween_reversed_plays_again() -> None:
    """reverse() or restart() on a finished tween puts it back into the Tweener."""
    box, tw = Box(), Tweener()
    t = tw.to(box, {"x": 1.0}, 1.0)
    run(tw, 1.5)
    assert t.done and len(tw) == 0
    t.reverse()
    assert len(tw) == 1
    tw.update(0.5)
    assert box.x == 0.5
    tw.update(1.0)
    assert box.x == 0.0 and t.done
    t.restart()
    tw.update(0.25)
    assert box.x == 0.25


# --- weak targets ------------------------------------------------------------------------
def test_collected_target_ends_its_tweens_silently() -> None:
    """A garbage-collected target: its tweens end, no error, no callback."""
    log: list[str] = []
    box, tw = Box(), Tweener()
    tw.to(box, {"x": 1.0}, 1.0, on_complete=lambda: log.append("c"))
    tw.to(box, {"y": 1.0}, 1.0, delay=0.5, on_update=lambda: log.append("u"))
    tw.update(0.1)
    del box
    gc.collect()
    tw.update(0.1)
    tw.update(1.0)
    assert len(tw) == 0 and log == []


def test_dead_sprite_ends_its_tweens() -> None:
    """A Sprite-like target whose alive() is False stops being written."""
    s, tw = FakeSprite(), Tweener()
    tw.to(s, {"x": 1.0}, 1.0)
    tw.update(0.5)
    s.kill()
    tw.update(0.25)
    assert s.x == 0.5 and len(tw) == 0


def test_non_weakrefable_target_is_held_strongly() -> None:
    """A __slots__ object without __weakref__ still works."""
    s, tw = Slotted(), Tweener()
    tw.to(s, {"x": 2.0}, 1.0)
    tw.update(0.5)
    assert s.x == 1.0


# --- callbacks mutating the tweener ------------------------------------------------------
def test_callbacks_may_add_kill_and_restart() -> None:
    """Additions start next update; killed ones fire nothing more; restart works."""
    log: list[str] = []
    a, b, c, tw = Box(), Box(), Box(), Tweener()
    tb = tw.to(b, {"x": 1.0}, 1.0, on_complete=lambda: log.append("b done"))
    added: list[PropTween] = []

    def on_a_done() -> None:
        log.append("a done")
        tb.kill()
        added.append(tw.to(c, {"x": 1.0}, 1.0))

    tw.to(a, {"x": 1.0}, 0.5, on_complete=on_a_done)
    tw.update(1.0)  # a and b both finish in this update; a's callback (t=0.5) kills b
    assert log == ["a done"]
    assert c.x == 0.0  # the added tween starts on the next update
    tw.update(0.5)
    assert c.x == 0.5
    count = []
    made: list[Any] = []

    def again() -> None:
        count.append(1)
        if len(count) < 3:
            made[0].restart()

    made.append(tw.to(a, {"y": 1.0}, 0.25, on_complete=again))
    run(tw, 2.0)
    assert len(count) == 3


# --- follow ------------------------------------------------------------------------------
def test_follow_smooth_damp_reference_for_any_split() -> None:
    """SmoothDamp 0 -> 10, smooth_time 0.3: 9.902431... after 1 s, whatever the frames."""
    for steps in ([1.0], [0.5, 0.5], [1 / 60] * 60, [0.1, 0.35, 0.05, 0.5]):
        box, tw = Box(), Tweener()
        tw.follow(box, "x", 10.0, method="smooth_damp", smooth_time=0.3)
        for dt in steps:
            tw.update(dt)
        # (1 + ωt)e^(−ωt) with ω = 2/0.3, t = 1, closed form
        w = 2 / 0.3
        assert box.x == pytest.approx(10 * (1 - (1 + w) * math.exp(-w)), abs=1e-12)
        assert box.x == pytest.approx(9.902431, abs=1e-6)


def test_follow_goal_kinds_and_on_arrive() -> None:
    """Goals: a value, (object, "path") read each frame, a callable; on_arrive once."""
    leader, box, tw = Box(x=4.0), Box(), Tweener()
    arrived: list[str] = []
    tw.follow(box, "x", (leader, "x"), method="approach", half_life=0.1,
              on_arrive=lambda: arrived.append("x"), tolerance=1e-3)  # fmt: skip
    tw.follow(box, "y", lambda: leader.x * 2, method="move_toward", max_delta_per_second=4.0)
    run(tw, 1.0)
    assert box.x == pytest.approx(4.0, abs=1e-2) and box.y == pytest.approx(4.0)
    run(tw, 1.5)
    assert arrived == ["x"] and box.y == 8.0
    leader.x = 0.0
    run(tw, 2.0)
    assert arrived == ["x", "x"] and box.y == 0.0


def test_follow_spring_pause_time_scale_and_death() -> None:
    """A spring follow pauses, time-scales and dies with its target like tweens do."""
    box, tw = Box(), Tweener()
    f = tw.follow(box, "x", 1.0, method="spring", stiffness=100.0, damping=20.0)
    tw.update(0.1)
    x = box.x
    assert 0.0 < x < 1.0
    f.pause()
    tw.update(0.1)
    assert box.x == x
    f.resume()
    f.time_scale = 0.0
    tw.update(0.1)
    assert box.x == x
    assert tw.tweens_of(box) == [f]
    f.time_scale = 1.0
    del box
    gc.collect()
    tw.update(0.1)
    assert len(tw) == 0


# --- bad input ---------------------------------------------------------------------------
BAD_CALLS: list[tuple[Any, type, str]] = [
    (lambda tw, b: tw.to(b, {"x": 1}, 1, eas="linear"), TypeError, r"option 'eas'.*\['ease'\]"),
    (lambda tw, b: tw.to(b, {"x": 1}, 1, on_complet=print), TypeError, r"\['on_complete'"),
    (lambda tw, b: tw.to(b, {"x": 1}, -1), ValueError, r"duration must be >= 0, got -1"),
    (lambda tw, b: tw.to(b, {"x": 1}, 1, repeat=-2), ValueError, r"repeat must be >= -1"),
    (lambda tw, b: tw.to(b, {"x": math.nan}, 1), ValueError, r"'x' end value must be finite"),
    (lambda tw, b: tw.to(b, {"w": 1}, 1), ValueError, r"Box object has no attribute 'w'"),
    (lambda tw, b: tw.to(b, {"inner.q": 1}, 1), ValueError, r"Inner .* 'q' \(in 'inner'\)"),
    (lambda tw, b: tw.to(b, {"x y": 1}, 1), ValueError, r"dotted identifiers"),
    (lambda tw, b: tw.to(b, {"x": (1, 2)}, 1), TypeError, r"property 'x' cannot blend"),
    (lambda tw, b: tw.to(b, {"x": "+=abc"}, 1), ValueError, r"relative value must be"),
    (lambda tw, b: tw.to(b, {"x": 1}, 1, ease="bounce_outt"), ValueError, r"unknown easing"),
    (lambda tw, b: tw.to(b, {"x": 1}, 1, overwrite="some"), ValueError, r"overwrite must be"),
    (lambda tw, b: tw.to(b, {}, 1), TypeError, r"props must be a non-empty dict"),
    (lambda tw, b: tw.from_to(b, {"y": 0}, {"x": 1}, 1), ValueError, r"start_props must name"),
    (lambda tw, b: tw.follow(b, "x", 1, method="approach", half_life=0), ValueError, "half_life"),
    (lambda tw, b: tw.follow(b, "x", 1, method="smooth_dam", smooth_time=1), ValueError, "smoo"),
    (lambda tw, b: tw.follow(b, "x", 1, method="approach", half_lif=1), ValueError, "half_life"),
    (lambda tw, b: tw.follow(b, "nope", 1, smooth_time=1), ValueError, r"no attribute 'nope'"),
    (lambda tw, b: tw.follow(b, "x", math.nan, smooth_time=1), ValueError, r"finite|nan"),
    (lambda tw, b: tw.follow(b, "x", 1, smooth_time=1, tolerance=-1), ValueError, "tolerance"),
    (lambda tw, b: tw.add(5), TypeError, r"anim must be an Animation or a batch .*, got 5"),
    (lambda tw, b: tw.kill(tag=5), TypeError, r"tag must be a str, got 5"),
    (lambda tw, b: tw.to([b, b], {"x": 1}, 1), ValueError, r"targets\[1\] is targets\[0\]"),
    (lambda tw, b: tw.to(b, {"x": 1}, 1, stagger=-0.1), ValueError, r"each must be >= 0"),
    (lambda tw, b: tw.to(b, {"x": 1}, 1, tag=""), ValueError, r"tag must be a non-empty"),
    (lambda tw, b: tw.add(tw), ValueError, r"cannot be added to itself"),
]


@pytest.mark.parametrize(("call", "error", "match"), BAD_CALLS)
def test_bad_input_raises_at_the_call_and_changes_nothing(
    call: Any, error: type, match: str
) -> None:
    """Each bad call raises naming the culprit; the Tweener and the target are untouched."""
    box, tw = Box(x=3.0), Tweener()
    tw.to(box, {"y": 1.0}, 1.0)
    with pytest.raises(error, match=match):
        call(tw, box)
    assert len(tw) == 1 and box.x == 3.0 and box.y == 0.0


def test_bad_tweener_settings() -> None:
    """max_dt and time_scale are checked."""
    with pytest.raises(ValueError, match=r"max_dt must be > 0, got 0"):
        Tweener(max_dt=0)
    with pytest.raises(ValueError, match=r"time_scale must be >= 0, got -1"):
        Tweener(time_scale=-1)
    tw = Tweener()
    with pytest.raises(ValueError, match=r"time_scale must be finite"):
        tw.time_scale = math.inf
    assert tw.time_scale == 1.0


def test_adding_owned_animations_is_refused() -> None:
    """Nested or killed animations cannot be added; another Tweener's neither."""
    a = Tween(0, 1, 1)
    Sequence(a)
    with pytest.raises(ValueError, match="nested in Sequence"):
        Tweener().add(a)
    b = Tween(0, 1, 1)
    Tweener().add(b)
    with pytest.raises(ValueError, match="another Tweener"):
        Tweener().add(b)
    c = Tween(0, 1, 1)
    c.kill()
    with pytest.raises(ValueError, match="has been killed"):
        Tweener().add(c)
    with pytest.raises(RuntimeError, match="driven by its Tweener"):
        b.update(0.1)


class SlottedBox:
    """A target without ``__dict__`` or ``__weakref__`` (held strongly by its tweens)."""

    __slots__ = ("x", "y")

    def __init__(self) -> None:
        self.x = self.y = 0.0


def test_slotted_targets_take_the_batch_lean_path() -> None:
    """Objects that cannot be weakly referenced run whole-array like any other."""
    tw = Tweener(vectorize_from=4)
    boxes = [SlottedBox() for _ in range(8)]
    for i, box in enumerate(boxes):
        tw.to(box, {"x": float(i)}, 1.0)
    tw.update(0.25)
    tw.update(0.25)
    assert tw.stats()["lean_groups"] == 1
    assert [box.x for box in boxes] == [0.5 * i for i in range(8)]


@given(
    st.lists(
        st.tuples(
            st.floats(0.05, 1.0), st.sampled_from(["linear", "in_out_cubic", "out_elastic"])
        ),
        min_size=8,
        max_size=40,
    ),
    st.lists(st.floats(1e-3, 0.05), min_size=1, max_size=40),
)
def test_batch_lean_path_agrees_with_the_general_path(
    specs: list[tuple[float, str]], steps: list[float]
) -> None:
    """From ``vectorize_from`` rows the lean path runs whole-array; it still writes what the
    general path writes, ends exactly, and lets go of killed and dead targets."""
    tw = Tweener(vectorize_from=4)
    pairs = []
    for i, (dur, ease) in enumerate(specs):
        kind = FakeSprite if i % 3 == 0 else SlottedBox if i % 3 == 1 else Box
        fast, slow = kind(), kind()
        props = {"x": 2.0 + i} if i % 2 else {"x": 2.0 + i, "y": -1.0 - i}
        same = ease if i % 5 else (lambda t: t * t)  # the twin gets the very same easing
        a = tw.to(fast, props, dur, ease=same)
        tw.to(slow, props, dur, ease=same, on_update=lambda: None)
        pairs.append((fast, slow, a))
    for k, dt in enumerate(steps):
        if k == 3:
            pairs[1][2].kill()  # a control: it leaves the lean path; its twin is killed too
            tw.kill(pairs[1][1])
            pairs[0][0].kill()  # a sprite that died: both stop writing it
            pairs[0][1].kill()
        tw.update(dt)
        for fast, slow, _ in pairs:
            assert abs(fast.x - slow.x) <= 1e-12 and abs(fast.y - slow.y) <= 1e-12
    for fast, slow, a in pairs:
        if a.done:
            assert fast.x == slow.x == a.value_at(a.total_duration)["x"]


@pytest.mark.parametrize("kind", [Box, FakeSprite])
def test_batch_lean_path_lets_go_of_gone_targets(kind: type) -> None:
    """300 tweens (batch path): collected boxes / dead sprites end; the rest are exact."""
    targets = [kind() for _ in range(300)]
    tw = Tweener(vectorize_from=300)
    for i, t in enumerate(targets):
        tw.to(t, {"x": float(i)}, 1.0, ease="in_out_cubic")
    tw.update(0.1)
    tw.update(0.1)
    assert tw.stats()["lean_groups"] == 1
    for i in range(0, 300, 30):
        if kind is FakeSprite:
            targets[i].kill()
        else:
            targets[i] = None  # type: ignore[call-overload]
    gc.collect()
    tw.update(0.3)
    assert len(tw) == 290
    from tweenlib.easing import in_out_cubic

    for i, t in enumerate(targets):
        if t is not None and (kind is Box or t.alive()):
            assert t.x == pytest.approx(i * in_out_cubic(0.5), abs=1e-12)
    tw.update(1.0)
    assert len(tw) == 0
    assert all(t.x == float(i) for i, t in enumerate(targets) if t is not None and i % 30)


def test_registered_writers_adapt_values_on_every_path() -> None:
    """register_writer: ``owns`` rounds what goes into a Grid's attributes, ``holds`` keeps a
    Tag value a Tag; both on the general path, the (skipped) lean path and follows."""
    from tweenlib.tween.props import register_writer, writer_for

    class Grid:
        def __init__(self) -> None:
            self.x = 0.0

    class Tag(tuple):  # type: ignore[type-arg]
        pass

    register_writer(Grid, owns=lambda v: math.floor(v + 0.5) if isinstance(v, float) else v)
    register_writer(Tag, holds=Tag)
    grid, tw = Grid(), Tweener()
    tw.to(grid, {"x": 9.0}, 1.0)  # a plain float tween: would be lean, the writer forbids
    tw.update(0.5)
    assert grid.x == 5 and type(grid.x) is int
    tw.update(0.25)
    assert grid.x == 7  # 6.75 rounds to 7
    holder = Box()
    holder.tag = Tag((0.0, 0.0))  # type: ignore[attr-defined]
    assert writer_for(holder, "tag") is Tag and writer_for(holder, "x") is None
    tw.to(holder, {"tag": (4.0, 2.0)}, 1.0)
    tw.update(0.5)
    assert type(holder.tag) is Tag and holder.tag == (2.0, 1.0)  # type: ignore[attr-defined]
    g2 = Grid()
    tw.follow(g2, "x", 10.0, method="move_toward", max_delta_per_second=3.3)
    tw.update(1.0)
    assert g2.x == 3
    with pytest.raises(ValueError, match=r"needs holds= or owns="):
        register_writer(Grid)
    with pytest.raises(TypeError, match=r"holds must be callable or None, got 3"):
        register_writer(Grid, holds=3)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"cls must be a type"):
        register_writer("Grid", owns=round)  # type: ignore[arg-type]


def test_a_raising_callback_leaves_the_tweener_consistent() -> None:
    """The error propagates; the tweens stay listed and run on at the next update."""
    box, other, tw = Box(), Box(), Tweener()

    def boom() -> None:
        raise RuntimeError("boom")

    tw.to(box, {"x": 1.0}, 0.5, on_complete=boom)
    tw.to(other, {"x": 1.0}, 2.0)
    tw.update(0.25)
    with pytest.raises(RuntimeError, match="boom"):
        tw.update(0.5)
    assert len(tw) == 1 and box.x == 1.0
    tw.update(0.25)
    assert other.x == 0.5


def test_to_with_space_blends_the_attribute_as_a_colour() -> None:
    class Lamp:
        def __init__(self) -> None:
            self.tint = (255, 0, 0)
            self.hexed = "#ff0000"

    lamp, tw = Lamp(), Tweener()
    tw.to(lamp, {"tint": (0, 0, 255), "hexed": "#0000ff"}, 1.0, space="oklab")
    tw.update(0.25)
    assert lamp.tint == lerp_color((255, 0, 0), (0, 0, 255), 0.25, space="oklab")
    assert lamp.hexed == lerp_color("#ff0000", "#0000ff", 0.25, space="oklab")
    assert isinstance(lamp.hexed, str)
    tw.update(1.0)
    assert lamp.tint == (0, 0, 255) and lamp.hexed == "#0000ff"
    with pytest.raises(ValueError, match="space must be one of"):
        tw.to(lamp, {"tint": (0, 0, 0)}, 1.0, space="lab")


def test_batch_lean_rows_keep_their_order_as_rows_come_and_go() -> None:
    """``overwrite="none"``: the later of two tweens of one property writes last, on the
    batch lean path too, while other rows end and are removed around them."""
    tw = Tweener(vectorize_from=16)
    shared = [Box() for _ in range(40)]
    later = []
    for i, box in enumerate(shared):
        tw.to(box, {"x": 1.0 + i}, 3.0, overwrite="none")
        later.append(tw.to(box, {"x": -1.0 - i}, 2.0, overwrite="none"))
    fillers = [Box() for _ in range(200)]
    for i, box in enumerate(fillers):  # rows that end one after another: removals
        tw.to(box, {"x": 5.0}, 0.05 + 0.01 * i)
    for step in range(1, 120):
        tw.update(1 / 60)
        if step % 7 == 0:
            tw.to(Box(), {"x": 1.0}, 0.2)  # and rows that come in
        assert tw.stats()["lean_groups"] >= 1
        for box, b in zip(shared, later, strict=True):
            assert box.x == pytest.approx(b.value_at(step / 60)["x"], abs=1e-9)
