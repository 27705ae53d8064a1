"""pygame glue: Rect/FRect interpolators, Color names, the writers, and end-to-end tweens and
followers on real pygame objects (Sprite.rect, Vector2, Color, FRect)."""

from __future__ import annotations

import os

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

import math
import subprocess
import sys
import textwrap
from typing import Any

import numpy as np
import pygame
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib.curves import CatmullRom, LinearBezier
from tweenlib.follow import PathFollower
from tweenlib.interpolate import interpolate, interpolator_for
from tweenlib.pygame_glue import lerp_pg_color, lerp_rect, round_half_up
from tweenlib.pygame_glue.interpolators import keep_type
from tweenlib.pygame_glue.rects import as_frect, as_rect, round_rect_attribute
from tweenlib.tween import Tweener

coord = st.floats(-1e5, 1e5)
knob = st.floats(-0.5, 1.5)
IS_CE = getattr(pygame, "IS_CE", False)  # pygame-ce, not classic pygame
needs_frect = pytest.mark.skipif(
    not hasattr(pygame, "FRect"), reason="FRect is pygame-ce only (classic pygame has none)"
)


def sprite_with_rect(rect: Any) -> pygame.sprite.Sprite:
    """A real Sprite holding ``rect``, in a group (a Sprite in no group is not alive())."""
    s = pygame.sprite.Sprite(pygame.sprite.Group())
    s.image = pygame.Surface((rect.w, rect.h))
    s.rect = rect
    return s


# --- lerp_rect ---------------------------------------------------------------------------


@given(st.tuples(coord, coord, coord, coord), st.tuples(coord, coord, coord, coord), knob)
def test_rect_lerp_rounds_each_component_half_up(a: Any, b: Any, t: float) -> None:
    """Rect: ⌊(1−t)·a + t·b + ½⌋ per component, a Rect back."""
    ra = pygame.Rect(*(round(v) for v in a))
    out = lerp_rect(ra, b, t)
    want = [math.floor((1 - t) * x + t * y + 0.5) for x, y in zip(ra, b, strict=True)]
    assert type(out) is pygame.Rect and list(out) == want


@needs_frect
@given(st.tuples(coord, coord, coord, coord), st.tuples(coord, coord, coord, coord), knob)
def test_frect_lerp_is_the_float_blend(a: Any, b: Any, t: float) -> None:
    """FRect: the float blend (to float32), an FRect back."""
    fa = pygame.FRect(*a)
    fout = lerp_rect(fa, pygame.FRect(*b), t)
    assert type(fout) is pygame.FRect
    assert list(fout) == pytest.approx(
        [(1 - t) * x + t * y for x, y in zip(fa, pygame.FRect(*b), strict=True)], abs=0.02
    )  # FRect stores float32


@given(st.tuples(coord, coord, coord, coord), st.tuples(coord, coord, coord, coord))
def test_rect_lerp_ends_exactly_on_its_ends(a: Any, b: Any) -> None:
    """t = 0 gives a, t = 1 gives b (for Rect, b's ints) exactly."""
    ra, rb = pygame.Rect(*(round(v) for v in a)), pygame.Rect(*(round(v) for v in b))
    assert lerp_rect(ra, rb, 0.0) == ra and lerp_rect(ra, rb, 1.0) == rb


@given(st.lists(knob, min_size=1, max_size=20))
def test_rect_batch_path_agrees_with_the_scalar_path(ts: list[float]) -> None:
    """An ndarray t gives rows (m, 4) equal to the scalar Rects."""
    ra, rb = pygame.Rect(-3, 7, 10, 20), pygame.Rect(250, -40, 33, 1)
    rows = lerp_rect(ra, rb, np.array(ts))
    assert rows.shape == (len(ts), 4)
    assert rows.tolist() == [list(lerp_rect(ra, rb, t)) for t in ts]


@needs_frect
@given(st.lists(knob, min_size=1, max_size=20))
def test_frect_batch_path_is_the_float_blend(ts: list[float]) -> None:
    """An ndarray t gives FRect rows (m, 4): the float blend, unrounded."""
    fa, fb = pygame.FRect(0.25, 1, 2, 3), pygame.FRect(9, 8.5, 7, 6)
    frows = lerp_rect(fa, fb, np.array(ts))
    want = np.array([[(1 - t) * x + t * y for x, y in zip(fa, fb, strict=True)] for t in ts])
    assert np.allclose(frows, want, rtol=0, atol=1e-12)


def test_rect_types_dispatch_through_interpolate() -> None:
    """interpolate() finds the Rect interpolator; b may be an (x, y, w, h) tuple."""
    assert interpolator_for(pygame.Rect(0, 0, 1, 1)) is lerp_rect
    assert interpolate(pygame.Rect(0, 0, 10, 10), (10, 10, 0, 0), 0.45) == pygame.Rect(5, 5, 6, 6)


@needs_frect
def test_frect_dispatches_through_interpolate() -> None:
    """interpolate() finds the FRect interpolator; b may be a Rect."""
    assert interpolator_for(pygame.FRect(0, 0, 1, 1)) is lerp_rect
    out = interpolate(pygame.FRect(0, 0, 10, 10), pygame.Rect(10, 10, 0, 0), 0.45)
    assert type(out) is pygame.FRect and list(out) == pytest.approx([4.5, 4.5, 5.5, 5.5])


def test_a_rect_subclass_is_rounded_and_kept() -> None:
    """A game's Rect subclass gets its own type back, rounded like a Rect."""

    class Hitbox(pygame.Rect):
        pass

    out = interpolate(Hitbox(0, 0, 10, 10), (9, -9, 0, 0), 0.5)
    assert type(out) is Hitbox and list(out) == [5, -4, 5, 5]
    sprite = sprite_with_rect(Hitbox(0, 0, 10, 10))
    tw = Tweener()
    tw.to(sprite, {"rect": Hitbox(9, -9, 0, 0)}, 1.0)
    tw.update(0.5)
    assert type(sprite.rect) is Hitbox and list(sprite.rect) == [5, -4, 5, 5]


def test_round_half_up_reference_values() -> None:
    """Halves go up on both sides of zero (even steps), unlike int() or round()."""
    values = [-2.5, -1.5, -0.5, 0.49999, 0.5, 1.5, 2.5, -3.99, 3.99]
    assert [round_half_up(v) for v in values] == [-2, -1, 0, 0, 1, 2, 3, -4, 4]


@pytest.mark.parametrize(
    ("b", "exc", "match"),
    [
        ((1, 2, 3), ValueError, r"b must have 4 components \(x, y, w, h\), got 3: \(1, 2, 3\)"),
        ("rect", TypeError, r"b must be a Rect, FRect or \(x, y, w, h\), got 'rect'"),
        (5, TypeError, r"b must be a Rect, FRect or \(x, y, w, h\), got 5"),
        ((0, 0, float("nan"), 0), ValueError, r"b\[2\] must be finite, got nan"),
    ],
)
def test_rect_lerp_names_a_bad_end(b: Any, exc: type[Exception], match: str) -> None:
    """A bad b raises naming it (and the component) with the value."""
    with pytest.raises(exc, match=match):
        lerp_rect(pygame.Rect(0, 0, 1, 1), b, 0.5)


def test_rect_lerp_names_a_bad_t() -> None:
    """A non-finite t is refused by name."""
    with pytest.raises(ValueError, match=r"t must be finite, got inf"):
        lerp_rect(pygame.Rect(0, 0, 1, 1), pygame.Rect(1, 1, 1, 1), float("inf"))


# --- colours -----------------------------------------------------------------------------


def test_color_ends_may_be_named() -> None:
    """A Color blends towards a colour name, a hex string or an int as pygame reads them."""
    black = pygame.Color("black")
    assert lerp_pg_color(black, "red", 1.0) == pygame.Color(255, 0, 0)
    assert lerp_pg_color(black, 0x00FF00FF, 1.0) == pygame.Color(0, 255, 0)
    assert lerp_pg_color(black, "#0000ff", 1.0) == pygame.Color(0, 0, 255)
    with pytest.raises(ValueError, match=r"b must be a pygame colour, got 'nocolour'"):
        lerp_pg_color(black, "nocolour", 0.5)


# --- writers -----------------------------------------------------------------------------


def test_rect_attribute_values_round_half_up() -> None:
    """Numbers and pairs for Rect attributes are rounded; ints and others pass unchanged."""
    assert round_rect_attribute(3.5) == 4 and round_rect_attribute(-3.99) == -4
    assert round_rect_attribute((0.5, np.float64(-1.5))) == (1, -1)
    assert round_rect_attribute(pygame.Vector2(2.4, 2.6)) == (2, 3)
    assert round_rect_attribute(7) == 7 and round_rect_attribute("x") == "x"
    with pytest.raises(ValueError, match=r"a Rect attribute needs a finite value, got nan"):
        round_rect_attribute(float("nan"))
    with pytest.raises(
        ValueError, match=r"a Rect attribute needs finite values, got \(1\.0, inf\)"
    ):
        round_rect_attribute((1.0, float("inf")))


def test_values_for_rect_and_vector_attributes_keep_the_type() -> None:
    """as_rect / keep_type convert what their type accepts, pass on the rest."""
    assert as_rect((0.5, 1.49, 10, 10.5)) == pygame.Rect(1, 1, 10, 11)
    assert as_rect("nope") == "nope"
    assert keep_type(pygame.Vector2)((3, 4)) == pygame.Vector2(3, 4)
    assert type(keep_type(pygame.Color)("red")) is pygame.Color
    assert keep_type(pygame.Vector2)("bad") == "bad"


@needs_frect
def test_values_for_frect_attributes_become_frects() -> None:
    """as_frect makes an FRect of an (x, y, w, h); as_rect makes a Rect of an FRect."""
    assert type(as_rect(pygame.FRect(1.5, 2, 3, 4))) is pygame.Rect
    frect = as_frect((1.5, 2, 3, 4))
    assert type(frect) is pygame.FRect and list(frect) == [1.5, 2.0, 3.0, 4.0]
    assert as_frect("nope") == "nope"


@pytest.mark.parametrize(
    ("value", "ce", "classic"),
    [(3.99, 3, 4), (-3.99, -3, -4), (2.5, 2, 3), (-2.5, -2, -3), (0.5, 0, 1), (1.49, 1, 1)],
)
def test_pygame_alone_does_not_round_half_up(value: float, ce: int, classic: int) -> None:
    """Why the writers exist: a float set on a Rect attribute is truncated toward zero by
    pygame-ce and rounded half away from zero by classic pygame 2.6, not ⌊x + ½⌋."""
    r = pygame.Rect(0, 0, 10, 10)
    r.x = value  # type: ignore[assignment]
    assert r.x == (ce if IS_CE else classic)
    assert round_rect_attribute(value) == math.floor(value + 0.5)


# --- end to end: tweens --------------------------------------------------------------------


def test_a_sprite_rect_tween_rounds_every_frame_and_ends_on_its_end() -> None:
    """Tweener().to(sprite, {"rect.center": (400, 300)}, 1): each frame's centre is the float
    blend rounded half up (ints), and the last frame is exactly (400, 300)."""
    sprite = sprite_with_rect(pygame.Rect(0, 0, 20, 10))
    start = sprite.rect.center
    tw = Tweener()
    tw.to(sprite, {"rect.center": (400, 300)}, 1.0)
    for k in range(1, 31):
        tw.update(1 / 30)
        t = min(k / 30, 1.0)
        want = tuple(
            math.floor((1 - t) * a + t * b + 0.5) for a, b in zip(start, (400, 300), strict=True)
        )
        got = sprite.rect.center
        assert got == want or (k == 30 and got == (400, 300)), (k, got, want)
    assert sprite.rect.center == (400, 300) and sprite.rect.size == (20, 10)
    assert type(sprite.rect) is pygame.Rect


def test_a_rect_tween_with_float_ends_lands_on_the_rounded_end() -> None:
    """Float ends round half up (pygame alone would truncate 399.7 to 399 and stop short)."""
    sprite = sprite_with_rect(pygame.Rect(0, 0, 4, 4))
    tw = Tweener()
    tw.to(sprite, {"rect.x": 399.7, "rect.y": -20.5}, 0.5)
    tw.update(0.25)
    assert sprite.rect.topleft == (200, -10)  # 199.85 -> 200, -10.25 -> -10
    tw.update(0.25)
    assert sprite.rect.topleft == (400, -20)


def test_a_whole_rect_tweens_as_a_rect() -> None:
    """The path "rect" blends Rect to Rect (ints) and a tuple end is written as a Rect."""
    sprite = sprite_with_rect(pygame.Rect(0, 0, 10, 10))
    tw = Tweener()
    tw.to(sprite, {"rect": (100, 50, 30, 20)}, 1.0)
    tw.update(0.25)
    assert type(sprite.rect) is pygame.Rect and sprite.rect == pygame.Rect(25, 13, 15, 13)
    tw.update(0.75)
    assert type(sprite.rect) is pygame.Rect and sprite.rect == pygame.Rect(100, 50, 30, 20)


def test_a_rect_target_is_written_rounded_too() -> None:
    """A Rect tweened directly (float from_to on "x", the engine's lean case) rounds."""
    rect = pygame.Rect(0, 0, 5, 5)
    tw = Tweener()
    tw.from_to(rect, {"x": 0.0}, {"x": 9.0}, 1.0)
    tw.update(0.5)
    assert rect.x == 5  # 4.5 rounds up; pygame-ce would truncate to 4


@needs_frect
def test_frect_attributes_keep_floats() -> None:
    """An FRect attribute takes the float blend: nothing rounds it."""
    obj = type("Box", (), {})()
    obj.frect = pygame.FRect(0.0, 0.0, 10.0, 10.0)
    tw = Tweener()
    tw.to(obj, {"frect.center": (10.0, 20.0)}, 1.0)
    tw.update(0.25)
    assert obj.frect.center == (6.25, 8.75)  # from (5, 5): not rounded
    assert type(obj.frect) is pygame.FRect


@needs_frect
def test_a_whole_frect_tweens_as_an_frect() -> None:
    """The path "frect" blends FRect to FRect in floats; a tuple end is written as an FRect."""
    obj = type("Box", (), {})()
    obj.frect = pygame.FRect(0.0, 0.0, 10.0, 10.0)
    tw = Tweener()
    tw.to(obj, {"frect": (1.0, 2.0, 30.0, 20.0)}, 1.0)
    tw.update(0.5)
    assert type(obj.frect) is pygame.FRect and list(obj.frect) == [0.5, 1.0, 20.0, 15.0]
    tw.update(0.5)
    assert type(obj.frect) is pygame.FRect and list(obj.frect) == [1.0, 2.0, 30.0, 20.0]


def test_a_from_tween_blends_like_the_attribute_it_writes() -> None:
    """from_(obj, {"color": "red"}) on a Color attribute blends as Colors do (HSV), writing
    Colors, exactly as to() with the same ends does."""
    obj = type("Lamp", (), {})()
    obj.color = pygame.Color("blue")
    tw = Tweener()
    tw.from_(obj, {"color": "red"}, 1.0)
    tw.update(0.5)
    assert type(obj.color) is pygame.Color and obj.color == pygame.Color(255, 0, 255)
    tw.update(0.5)
    assert type(obj.color) is pygame.Color and obj.color == pygame.Color("blue")


def test_a_color_attribute_tweens_in_hsv_and_ends_exactly() -> None:
    """Tweener().to(obj, {"color": pygame.Color("red")}): Color all the way, red at the end."""
    obj = type("Lamp", (), {})()
    obj.color = pygame.Color("blue")
    tw = Tweener()
    tw.to(obj, {"color": pygame.Color("red")}, 1.0)
    tw.update(0.5)
    assert type(obj.color) is pygame.Color and obj.color == pygame.Color(255, 0, 255)
    tw.update(0.5)
    assert type(obj.color) is pygame.Color and obj.color == pygame.Color("red")


def test_named_and_tuple_ends_keep_the_attribute_type() -> None:
    """A "red" end stays a Color and a tuple end for a Vector2 stays a Vector2 at the end."""
    obj = type("Thing", (), {})()
    obj.color, obj.pos = pygame.Color("blue"), pygame.Vector2(0, 0)
    tw = Tweener()
    tw.to(obj, {"color": "red", "pos": (400, 300)}, 1.0)
    tw.update(1.0)
    assert type(obj.color) is pygame.Color and obj.color == pygame.Color("red")
    assert type(obj.pos) is pygame.Vector2 and obj.pos == pygame.Vector2(400, 300)


def test_vector_attributes_tween_as_vectors() -> None:
    """Vector2 and Vector3 attributes blend per component and stay vectors mid-way."""
    obj = type("Thing", (), {})()
    obj.pos, obj.p3 = pygame.Vector2(0, 0), pygame.Vector3(0, 0, 0)
    tw = Tweener()
    tw.to(obj, {"pos": pygame.Vector2(10, 20), "p3": pygame.Vector3(2, 4, 6)}, 1.0)
    tw.update(0.5)
    assert type(obj.pos) is pygame.Vector2 and obj.pos == pygame.Vector2(5, 10)
    assert type(obj.p3) is pygame.Vector3 and obj.p3 == pygame.Vector3(1, 2, 3)


# --- end to end: followers -----------------------------------------------------------------


def test_a_follower_moves_a_sprite_rect_by_rounded_centres() -> None:
    """PathFollower(target=sprite, attr="rect.center"): each frame the rect centre is the
    follower's position rounded half up; at the end exactly the path's end."""
    path = CatmullRom([(10, 10), (200, 40), (120, 180), (300, 250)])
    sprite = sprite_with_rect(pygame.Rect(0, 0, 8, 8))
    f = PathFollower(path, speed=123.0, target=sprite, attr="rect.center")
    while not f.done:
        f.update(1 / 60)
        x, y = f.position
        assert sprite.rect.center == (math.floor(x + 0.5), math.floor(y + 0.5))
    assert sprite.rect.center == (300, 250)


def test_a_follower_keeps_a_vector2_attribute_a_vector2() -> None:
    """attr="pos" holding a Vector2 stays a Vector2 (the follower's tuple is converted)."""
    obj = type("Ship", (), {})()
    obj.pos = pygame.Vector2(0, 0)
    f = PathFollower(LinearBezier((0, 0), (100, 0)), speed=50.0, target=obj, attr="pos")
    f.update(1.0)
    assert type(obj.pos) is pygame.Vector2 and obj.pos == pygame.Vector2(50, 0)


def test_a_sprite_in_no_group_yet_is_still_animated() -> None:
    """A Sprite not (yet) in any group has not died: tweens and followers still move it."""
    tweened, followed = pygame.sprite.Sprite(), pygame.sprite.Sprite()
    tweened.rect, followed.rect = pygame.Rect(0, 0, 10, 10), pygame.Rect(0, 0, 10, 10)
    tw = Tweener()
    tw.to(tweened, {"rect.x": 9.0}, 1.0)
    tw.update(0.5)
    path = LinearBezier((0, 0), (10, 0))
    PathFollower(path, speed=5.0, target=followed, attr="rect.topleft").update(1.0)
    assert tweened.rect.x == 5 and followed.rect.topleft == (5, 0)


# --- import hygiene ------------------------------------------------------------------------


def test_writers_load_with_the_first_pygame_target() -> None:
    """A program that never imports tweenlib.pygame_glue still gets rounded Rect writes."""
    proc = _run(
        """
        import os, sys
        os.environ["PYGAME_HIDE_SUPPORT_PROMPT"] = "1"
        import pygame
        from tweenlib.tween import Tweener
        sprite = pygame.sprite.Sprite(pygame.sprite.Group())
        sprite.rect = pygame.Rect(0, 0, 10, 10)
        tw = Tweener()
        tw.to(sprite, {"rect.x": 9.0}, 1.0)
        tw.update(0.5)
        print(sprite.rect.x, "tweenlib.pygame_glue" in sys.modules)
        """
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["5", "True"]  # 4.5 rounds up (pygame alone: 4)


def _run(code: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def test_the_engine_works_without_pygame() -> None:
    """With pygame blocked, tweens and followers run (no writers); the glue refuses to load."""
    proc = _run(
        """
        import sys
        sys.modules["pygame"] = None
        import tweenlib, tweenlib.tween, tweenlib.follow
        from tweenlib.curves import LinearBezier
        class Box: x = 0.0; pos = (0.0, 0.0)
        box, tw = Box(), tweenlib.tween.Tweener()
        tw.to(box, {"x": 10.0}, 1.0)
        f = tweenlib.follow.PathFollower(
            LinearBezier((0, 0), (4, 0)), speed=2.0, target=box, attr="pos"
        )
        tw.update(0.5)
        f.update(0.5)
        assert box.x == 5.0 and box.pos == (1.0, 0.0)
        try:
            import tweenlib.pygame_glue
        except ImportError:
            pass
        else:
            raise AssertionError("the glue imported without pygame")
        print("ok")
        """
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "ok"


@pytest.mark.parametrize("cls", [pygame.Vector2, pygame.Vector3])
def test_vector_rows_builder_gives_from_columns_bit_for_bit(cls: type) -> None:
    """Many vectors at once (the batch path) equal from_columns row by row, −0.0 kept."""
    from tweenlib.interpolate import prepare

    dim = len(cls())
    p = prepare(cls(*range(dim)), cls(*([5.0] * dim)))
    block = np.array([[-0.0] * dim, [1.5] * dim, [1e300] * dim, [-2.25] * dim])
    got, want = p.rows_builder(block), [p.from_columns(r) for r in block.tolist()]
    assert [type(v) for v in got] == [cls] * 4
    assert [tuple(v) for v in got] == [tuple(v) for v in want]
    assert math.copysign(1.0, got[0][0]) == -1.0


def test_round_rect_rows_is_round_rect_attribute_of_each_row() -> None:
    """The Rect writer's whole-array form rounds half up as the scalar one; it declines
    (None) what the scalar form would refuse or cannot be a pair."""
    from tweenlib.pygame_glue.rects import round_rect_rows
    from tweenlib.tween.props import writer_for, writer_rows

    pairs = np.array([[399.7, -0.5], [2.5, 1.0], [-3.5, 1e9]])
    assert round_rect_rows(pairs) == [round_rect_attribute(tuple(r)) for r in pairs.tolist()]
    ones = np.array([[3.5], [-0.5], [7.0]])
    assert round_rect_rows(ones) == [round_rect_attribute(r[0]) for r in ones.tolist()]
    for bad in ([[math.inf, 0.0]], [[math.nan]], [[1e300, 0.0]], [[1.0, 2.0, 3.0]]):
        assert round_rect_rows(np.array(bad)) is None
    sprite = pygame.sprite.Sprite()
    sprite.rect = pygame.Rect(0, 0, 4, 4)
    assert writer_rows(writer_for(sprite, "rect.center")) is round_rect_rows
