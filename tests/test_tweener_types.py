"""Every value type on the Tweener's lean path: vectors, tuples, rects, colours (any space),
hex strings and slotted targets write exactly what the general path writes."""

from __future__ import annotations

import math
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tweenlib.tween import Tweener

pygame = pytest.importorskip("pygame")

EASES = ["linear", "in_out_cubic", "out_back", "out_bounce", "in_out_sine"]


class Body:
    def __init__(self) -> None:
        self.x = 2.0


class Thing:
    def __init__(self) -> None:
        self.x = 1.0
        self.pos = pygame.Vector2(3.0, -4.0)
        self.pos3 = pygame.Vector3(1.0, 2.0, 3.0)
        self.size = (10.0, 20.0, 30.0)
        self.rect = pygame.Rect(5, 6, 10, 10)
        self.frect = pygame.FRect(5.5, 6.0, 10.0, 10.0) if hasattr(pygame, "FRect") else None
        self.color = pygame.Color(200, 30, 90)
        self.tint = (10, 200, 30)
        self.ftint = (10.5, 200.0, 30.25)
        self.ltint = [10, 200, 30, 128]
        self.hex = "#102030"
        self.hex8 = "#10203040"
        self.body = Body()
        self._box = pygame.Rect(0, 0, 8, 8)

    @property
    def box(self) -> Any:
        """A rect handed out as a copy (its owner must be assigned back)."""
        return pygame.Rect(self._box)

    @box.setter
    def box(self, value: Any) -> None:
        self._box = pygame.Rect(value)


class Slotted:
    __slots__ = ("pos", "x")

    def __init__(self) -> None:
        self.x = 1.0
        self.pos = (0.0, 0.0)


def _props(kind: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """(props, options) of one tween of ``kind``."""
    return {
        "vector2": ({"pos": (100.0, 50.0)}, {}),
        "tuple": ({"size": (1.0, 2.0, 3.5)}, {}),
        "rect.center": ({"rect.center": (90.0, 41.0)}, {}),
        "rect.x": ({"rect.x": 77.0}, {}),
        "Color": ({"color": (20, 240, 10)}, {}),
        "tint oklab": ({"tint": (250, 10, 200)}, {"space": "oklab"}),
        "tint oklch": ({"tint": (0, 10, 250)}, {"space": "oklch"}),
        "hex": ({"hex": "#ff8000"}, {}),
        "hex8": ({"hex8": "#ff800080"}, {"space": "oklch"}),
        "vector3": ({"pos3": (9.0, -1.0, 0.5)}, {}),
        "float tint": ({"ftint": (0.0, 20.5, 255.0)}, {"space": "linear"}),
        "list tint": ({"ltint": [250, 0, 10, 0]}, {"space": "oklab"}),
        "body.x": ({"body.x": -7.5}, {}),
        "box.center": ({"box.center": (40.0, 33.0)}, {}),
        "frect.center": ({"frect.center": (40.25, 33.0)}, {}),
        "mixed": ({"x": 5.0, "pos": (1.0, 1.0), "color": (0, 0, 255)}, {}),
        "slotted": ({"x": -3.0, "pos": (8.0, 9.0)}, {}),
    }[kind]


KINDS = ["vector2", "tuple", "rect.center", "rect.x", "Color", "tint oklab", "tint oklch",
         "hex", "hex8", "vector3", "float tint", "list tint", "body.x", "box.center", "mixed",
         "slotted"] + (["frect.center"] if hasattr(pygame, "FRect") else [])  # fmt: skip


def _state(obj: Any, props: dict[str, Any]) -> list[Any]:
    out = []
    for path in props:
        value: Any = obj
        for part in path.split("."):
            value = getattr(value, part)
        out.append(tuple(value) if not isinstance(value, (str, float, int)) else value)
    return out


def _close(a: Any, b: Any) -> bool:
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(_close(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, float):
        return math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12)
    return bool(a == b)


@settings(max_examples=40, deadline=None)
@given(
    st.lists(
        st.tuples(st.sampled_from(KINDS), st.sampled_from(EASES), st.floats(0.05, 2.0),
                  st.sampled_from([0.0, 0.0, 0.3])),
        min_size=1, max_size=12,
    ),
    st.lists(
        st.one_of(
            st.tuples(st.just("update"), st.floats(0.0, 0.4)),
            st.tuples(st.sampled_from(["pause", "resume", "reverse", "kill"]), st.integers(0, 11)),
            st.tuples(st.just("scale"), st.floats(0.25, 3.0)),
            st.tuples(st.just("seek"), st.floats(0.0, 1.0)),
        ),
        max_size=25,
    ),
    st.sampled_from([1, 4, "auto", None]),
)  # fmt: skip
def test_lean_typed_rows_write_what_the_general_path_writes(
    specs: list[tuple[str, str, float, float]], ops: list[Any], vectorize: Any
) -> None:
    """Twins: one of each pair on the lean path, the other held on the general path by an
    on_update callback; any mix of updates and controls gives the same values (1e-12;
    colours and rects exactly)."""
    tweener = Tweener(vectorize_from=vectorize)
    pairs = []
    for kind, ease, duration, delay in specs:
        props, options = _props(kind)
        fast, slow = (Slotted(), Slotted()) if kind == "slotted" else (Thing(), Thing())
        a = tweener.to(fast, props, duration, ease=ease, delay=delay, **options)
        b = tweener.to(slow, props, duration, ease=ease, delay=delay, on_update=lambda: None,
                       **options)  # fmt: skip
        pairs.append((fast, slow, a, b, props))
    for op, arg in ops:
        if op == "update":
            tweener.update(arg)
        elif op == "scale":
            for _, _, a, b, _ in pairs:
                a.time_scale = b.time_scale = arg
        elif op == "seek":
            for _, _, a, b, _ in pairs:
                if not (a.killed or b.killed):
                    a.seek(arg * a.total_duration)
                    b.seek(arg * b.total_duration)
        else:
            _, _, a, b, _ = pairs[arg % len(pairs)]
            if not (a.killed or b.killed):
                getattr(a, op)()
                getattr(b, op)()
        for fast, slow, _, _, props in pairs:
            got, want = _state(fast, props), _state(slow, props)
            assert _close(got, want), (props, got, want)
    tweener.update(10.0)
    for fast, slow, a, b, props in pairs:
        if a.done and b.done:  # exact ends on both paths
            assert _state(fast, props) == _state(slow, props)
        else:  # (a pair left paused mid-way)
            assert _close(_state(fast, props), _state(slow, props))


@pytest.mark.parametrize("kind", KINDS)
def test_each_type_runs_on_the_lean_path(kind: str) -> None:
    """A plain running tween of every type leaves the general path after its first frame."""
    props, options = _props(kind)
    tweener = Tweener(vectorize_from=2)
    things = [Slotted() if kind == "slotted" else Thing() for _ in range(3)]
    for thing in things:
        tweener.to(thing, props, 1.0, **options)
    tweener.update(0.1)
    tweener.update(0.1)
    assert tweener.stats()["lean_rows"] == 3 * len(props)
    assert tweener.stats()["lean_groups"] >= 1


def test_hex_strings_tween_and_stay_hex_strings() -> None:
    thing, tweener = Thing(), Tweener()
    tweener.to(thing, {"hex": "#ff8000"}, 1.0, space="rgb")
    tweener.update(0.5)
    assert isinstance(thing.hex, str) and thing.hex.startswith("#") and len(thing.hex) == 7
    tweener.update(0.5)
    assert thing.hex == "#ff8000"


def test_with_rows_and_writer_rows() -> None:
    """A writer's whole-array form is attached, found, and refused when not callable."""
    import numpy as np

    from tweenlib.tween.props import with_rows, writer_rows

    def double(v: float) -> float:
        return 2 * v

    assert writer_rows(double) is None and writer_rows(None) is None
    with_rows(double, lambda block: (2 * block[:, 0]).tolist())
    form = writer_rows(double)
    assert form is not None and form(np.array([[1.5]])) == [3.0]
    with pytest.raises(TypeError, match="rows must be callable"):
        with_rows(double, 3)  # type: ignore[arg-type]


def test_a_rows_builder_that_raises_breaks_only_its_row() -> None:
    """A user type's one-call builder raising (one bad row) leaves the other rows written:
    the group falls back to row by row, the bad tween is killed and its error raised."""
    from tweenlib.interpolate import Components, register_interpolator

    class Gauge:
        def __init__(self, level: float) -> None:
            self.level = level

    def build(row: list[float]) -> Gauge:
        if row[0] > 50.0:
            raise ValueError(f"gauge overflow: {row[0]}")
        return Gauge(row[0])

    class GaugeBlend:
        def __call__(self, a: Gauge, b: Gauge, t: float) -> Gauge:
            return build([(1 - t) * a.level + t * b.level])

        def prepare(self, a: Gauge, b: Gauge) -> Components:
            return Components(a, b, (a.level,), (b.level,), build)

    register_interpolator(Gauge, GaugeBlend())

    class Meter:
        def __init__(self) -> None:
            self.gauge = Gauge(0.0)

    meters = [Meter() for _ in range(6)]
    tweener = Tweener(vectorize_from=2)
    tweens = [
        tweener.to(m, {"gauge": Gauge(100.0 if i == 0 else 10.0)}, 1.0, ease="linear")
        for i, m in enumerate(meters)
    ]
    tweener.update(0.1)
    tweener.update(0.1)  # (now grouped)
    with pytest.raises(ValueError, match="gauge overflow"):
        tweener.update(0.5)
    assert tweens[0].killed and not any(t.killed for t in tweens[1:])
    assert [m.gauge.level for m in meters[1:]] == pytest.approx([7.0] * 5)


@pytest.mark.parametrize("delay", [0.0, 3 / 64])
def test_grouped_rows_end_on_the_frame_the_general_path_ends(delay: float) -> None:
    """Rows in whole-array groups whose play ends exactly on a frame (u == duration, binary
    fractions) or just before it hand back to their tweens on that frame: same values and
    the same frame of completion as the general path (floats, vectors and colours)."""
    tweener = Tweener(vectorize_from=1)
    pairs = []
    for i in range(48):
        duration = (i % 8 + 1) / 64 + (1e-12 if i % 3 == 0 else 0.0)
        props = {"x": 10.0 + i, "pos": (float(i), 2.0 * i), "color": (i, 255 - i, 9)}
        fast, slow = Thing(), Thing()
        a = tweener.to(fast, props, duration, ease="in_out_cubic", delay=delay)
        b = tweener.to(slow, props, duration, ease="in_out_cubic", delay=delay,
                       on_update=lambda: None)  # fmt: skip
        pairs.append((fast, slow, a, b, props))
    grouped = 0
    for _ in range(16):
        tweener.update(1 / 64)
        grouped += tweener.stats()["lean_groups"]
        for fast, slow, a, b, props in pairs:
            assert a.done == b.done
            assert _close(_state(fast, props), _state(slow, props))
            if a.done:
                assert _state(fast, props) == _state(slow, props)
    assert grouped  # (the rows did run whole-array)


def test_grouped_rows_hold_their_targets_weakly() -> None:
    """Targets of whole-array groups die when the game drops them (the groups keep no
    strong reference); the rows of the others are still written, and the dead ones'
    tweens leave."""
    import gc
    import weakref

    tweener = Tweener(vectorize_from=1)
    things = [Thing() for _ in range(40)]
    for i, thing in enumerate(things):
        tweener.to(
            thing, {"x": 50.0 + i, "pos": (i, i), "color": (0, 0, 255)}, 1.0, ease="in_out_cubic"
        )  # (half way at 0.5)
    tweener.update(0.25)
    assert tweener.stats()["lean_groups"] >= 3
    gone = [weakref.ref(t) for t in things[::2]]
    kept = things[1::2]
    del things, thing
    gc.collect()
    assert all(ref() is None for ref in gone)
    tweener.update(0.25)
    assert len(tweener) == len(kept)
    for i, thing in enumerate(kept):
        assert thing.x == pytest.approx(1.0 + (50.0 + 2 * i + 1 - 1.0) * 0.5)
    tweener.update(1.0)
    assert all(thing.pos == pygame.Vector2(2 * i + 1, 2 * i + 1) for i, thing in enumerate(kept))


@pytest.mark.parametrize("props", [{"tint": (250, 10, 200)}, {"size": (1.0, 2.0, 3.5)}])
def test_a_streamed_write_that_raises_breaks_only_its_row(props: dict[str, Any]) -> None:
    """Tuples are written from a stream as they are made: a target refusing its write in
    the middle of a group leaves every other row written, and only its tween is killed."""

    class Picky(Thing):
        def __setattr__(self, name: str, value: Any) -> None:
            if name in props and getattr(self, "armed", False):
                raise RuntimeError(f"{name} refused")
            super().__setattr__(name, value)

    things: list[Thing] = [Thing() for _ in range(20)]
    things[7] = picky = Picky()
    tweener = Tweener(vectorize_from=1)
    options = {"space": "oklab"} if "tint" in props else {}
    tweens = [tweener.to(t, props, 1.0, ease="linear", **options) for t in things]
    twins = [Thing() for _ in things]
    for twin in twins:  # the general path's values, for comparison
        tweener.to(twin, props, 1.0, ease="linear", on_update=lambda: None, **options)
    tweener.update(0.25)
    assert tweener.stats()["lean_groups"]
    picky.armed = True  # type: ignore[attr-defined]
    with pytest.raises(RuntimeError, match="refused"):
        tweener.update(0.25)
    assert tweens[7].killed and not any(t.killed for i, t in enumerate(tweens) if i != 7)
    for i, (thing, twin) in enumerate(zip(things, twins, strict=True)):
        if i != 7:
            assert _state(thing, props) == _state(twin, props)


def test_only_keys_with_enough_rows_are_grouped() -> None:
    """A group pays its numpy calls whatever its size: keys (here, easings) with fewer rows
    than vectorize_from stay on the scalar path, the others are grouped; same values."""
    tweener = Tweener(vectorize_from=8)
    pairs = []
    for ease, count in [("linear", 3), ("out_back", 5), ("in_out_sine", 2), ("out_bounce", 9)]:
        for i in range(count):
            fast, slow = Thing(), Thing()
            props = {"x": 5.0 + i, "pos": (i, -i)}
            tweener.to(fast, props, 1.0, ease=ease)
            tweener.to(slow, props, 1.0, ease=ease, on_update=lambda: None)
            pairs.append((fast, slow, props))
    for _ in range(3):
        tweener.update(0.2)
        assert tweener.stats()["lean_groups"] == 2  # out_bounce: its floats and its vectors
        for fast, slow, props in pairs:
            assert _close(_state(fast, props), _state(slow, props))
