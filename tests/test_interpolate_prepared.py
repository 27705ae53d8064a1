"""prepare(): the prepared-interpolator protocol. For every built-in type and colour space,
at(t) agrees with interpolate / lerp_color, the columns lerp back to at(t), the ends are the
values given; user types opt in; plain callables fall back; bad input is refused."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.helpers import numpy_calls
from tweenlib.interpolate import (
    HUE_METHODS,
    SPACES,
    BuildsRows,
    Components,
    Preparable,
    Prepared,
    interpolate,
    lerp_color,
    prepare,
    prepare_color,
    register_interpolator,
    to_hex,
)
from tweenlib.interpolate.prepared import COLOR_BLOCK

knob_t = st.floats(min_value=-0.5, max_value=1.5, allow_nan=False).filter(
    lambda t: t not in (0.0, 1.0)
)
num = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False)
small_int = st.integers(min_value=-1000, max_value=1000)
ich = st.integers(min_value=0, max_value=255)
fch = st.floats(min_value=0.0, max_value=255.0, allow_nan=False)


def lerp_row(x: Sequence[float], y: Sequence[float], t: float) -> list[float]:
    return [(1.0 - t) * p + t * q for p, q in zip(x, y, strict=True)]


def check_rows(p: Prepared, ts: Sequence[float], exact: bool = True) -> None:
    """rows_builder(block)[i] == from_columns(block[i]) for a block of blended rows (exact,
    or to 1e-12 where numpy's pow may differ from the C library's by an ulp)."""
    assert isinstance(p, BuildsRows)
    assert p.start_columns is not None and p.end_columns is not None
    block = np.array([lerp_row(p.start_columns, p.end_columns, t) for t in ts])
    got, want = p.rows_builder(block), [p.from_columns(row) for row in block.tolist()]
    assert [type(v) for v in got] == [type(v) for v in want]
    if exact:
        assert got == want
    else:
        for g, w in zip(got, want, strict=True):
            assert tuple(g) == pytest.approx(tuple(w), rel=1e-12, abs=1e-12)


def check_columns(p: Prepared, t: float) -> None:
    """from_columns(lerp of the columns) == at(t); the rows builder agrees."""
    assert p.start_columns is not None and p.end_columns is not None
    assert p.width == len(p.start_columns) == len(p.end_columns)
    check_rows(p, [t, 0.5, 0.0, 1.0])
    back, want = p.from_columns(lerp_row(p.start_columns, p.end_columns, t)), p.at(t)
    assert type(back) is type(want)
    if not isinstance(want, float):
        back, want = tuple(back), tuple(want)  # (pygame vectors are not sequences to approx)
    assert back == pytest.approx(want, rel=1e-12, abs=1e-12)


@given(a=num | small_int, b=num | small_int, t=knob_t)
def test_numbers_match_interpolate(a: float, b: float, t: float) -> None:
    p = prepare(a, b)
    assert p.at(t) == interpolate(a, b, t) and type(p.at(t)) is float
    assert p.at(0.0) is a and p.at(1.0) is b
    assert p.width == 1 and p.start_columns == (float(a),)
    check_columns(p, t)


@given(
    n=st.integers(min_value=1, max_value=5),
    data=st.data(),
    t=knob_t,
    kind=st.sampled_from([tuple, list]),
)
def test_sequences_match_interpolate(n: int, data: Any, t: float, kind: type) -> None:
    a = kind(data.draw(st.lists(num | small_int, min_size=n, max_size=n)))
    b = kind(data.draw(st.lists(num | small_int, min_size=n, max_size=n)))
    p = prepare(a, b)
    v = p.at(t)
    assert v == interpolate(a, b, t) and type(v) is kind  # bit-equal: one formula
    assert p.at(0.0) is a and p.at(1.0) is b
    check_columns(p, t)
    assert type(p.from_columns(np.array(p.end_columns))[0]) is float


def test_nested_sequence_and_array_have_no_columns() -> None:
    p = prepare(((0.0, 1.0), 2.0), ((2.0, 3.0), 4.0))
    assert p.at(0.5) == ((1.0, 2.0), 3.0) and p.width is None and p.start_columns is None
    with pytest.raises(TypeError, match="column"):
        p.from_columns([0.0])
    arr = prepare(np.array([0.0, 2.0]), np.array([2.0, 4.0]))
    assert arr.width is None and arr.at(0.5).tolist() == [1.0, 3.0]


@given(
    a=st.tuples(ich, ich, ich) | st.tuples(ich, ich, ich, ich) | st.tuples(fch, fch, fch),
    b=st.tuples(ich, ich, ich) | st.tuples(ich, ich, ich, ich),
    t=knob_t,
    space=st.sampled_from(SPACES),
    hue=st.sampled_from(HUE_METHODS),
)
def test_colours_match_lerp_color(
    a: tuple[float, ...], b: tuple[float, ...], t: float, space: str, hue: str
) -> None:
    p = prepare(a, b, space=space, hue=hue)
    want = lerp_color(a, b, t, space=space, hue=hue)
    assert p.at(t) == want  # bit-equal: the same blend_ends / blend_result
    assert p.at(0.0) is a and p.at(1.0) is b
    assert p.width == 4
    assert p.start_columns is not None and p.end_columns is not None
    back = p.from_columns(lerp_row(p.start_columns, p.end_columns, t))
    if isinstance(a[0], int):
        assert back == want  # ints after lerp_color's rounding
    else:
        assert back == pytest.approx(want, abs=1e-9)
    # many rows at once: the same ints (floats to an ulp of numpy's pow)
    check_rows(p, [t, 0.25, 0.5, 0.75], exact=isinstance(a[0], int) or space in ("hsv", "rgb"))


@given(
    a=st.tuples(ich, ich, ich, ich),
    b=st.tuples(ich, ich, ich, ich),
    t=knob_t,
    space=st.sampled_from(SPACES),
    short=st.booleans(),
)
def test_hex_strings_round_trip(
    a: tuple[int, ...], b: tuple[int, ...], t: float, space: str, short: bool
) -> None:
    ha, hb = to_hex(a, alpha=not short).upper(), to_hex(b, alpha=not short)
    p = prepare(ha, hb, space=space)
    v = p.at(t)
    assert v == lerp_color(ha, hb, t, space=space) and v == to_hex(v)
    assert len(v) == (7 if short else 9)
    assert p.at(0.0) is ha and p.at(1.0) is hb
    assert p.start_columns is not None and p.end_columns is not None
    assert p.from_columns(lerp_row(p.start_columns, p.end_columns, t)) == v
    check_rows(p, [t, 0.5, 0.1])


def test_hex_string_blends_as_colour_without_space() -> None:
    assert prepare("#ff0000", "#00ff00").at(0.5) == "#ffff00"  # hsv, the default


@pytest.mark.parametrize(
    ("a", "b", "hue", "path"),
    [
        ((255, 0, 0), (0, 0, 255), "shorter", -120.0),
        ((255, 0, 0), (0, 0, 255), "longer", 240.0),
        ((255, 0, 0), (0, 0, 255), "increasing", 240.0),
        ((0, 0, 255), (255, 0, 0), "increasing", 360.0),
        ((0, 0, 255), (255, 0, 0), "decreasing", 0.0),
    ],
)
def test_hue_end_is_unwrapped_for_a_plain_lerp(
    a: tuple[int, ...], b: tuple[int, ...], hue: str, path: float
) -> None:
    p = prepare(a, b, space="hsv", hue=hue)
    assert p.end_columns is not None and p.end_columns[0] == path


def test_alpha_is_premultiplied_in_the_columns() -> None:
    p = prepare((255, 0, 0, 51), (0, 0, 255, 255), space="rgb")
    assert p.start_columns == pytest.approx((0.2, 0.0, 0.0, 0.2))
    assert p.end_columns == (0.0, 0.0, 1.0, 1.0)


def test_scalar_at_makes_no_numpy_call() -> None:
    preps = [
        prepare(1.0, 2.0),
        prepare((1.0, 2.0), (3.0, 4.0)),
        prepare((255, 0, 0), (0, 0, 255), space="oklch"),
        prepare("#ff0000", "#0000ff"),
    ]
    assert numpy_calls(lambda: [p.at(0.3) for p in preps]) == []


class Temp:
    def __init__(self, kelvin: float) -> None:
        self.kelvin = kelvin


class TempBlend:
    def __call__(self, a: Temp, b: Temp, t: float) -> Temp:
        return Temp((1 - t) * a.kelvin + t * b.kelvin)

    def prepare(self, a: Temp, b: Temp) -> Prepared:
        return Components(a, b, (a.kelvin,), (b.kelvin,), lambda row: Temp(row[0]))


def test_user_type_opts_in() -> None:
    register_interpolator(Temp, TempBlend())
    assert isinstance(TempBlend(), Preparable)
    p = prepare(Temp(0.0), Temp(100.0))
    assert p.width == 1 and p.at(0.25).kelvin == 25.0
    assert p.from_columns([50.0]).kelvin == 50.0
    q = prepare(Temp(0.0), Temp(100.0), interpolator=TempBlend())
    assert q.end_columns == (100.0,)


def test_plain_callable_falls_back_to_at() -> None:
    calls: list[float] = []

    def steps(a: int, b: int, t: float) -> int:
        calls.append(t)
        return round((1 - t) * a + t * b)

    p = prepare(0, 10, interpolator=steps)
    assert p.width is None and p.start_columns is None and p.end_columns is None
    assert p.at(0.26) == 3 and p.at(0.0) == 0 and p.at(1.0) == 10
    assert calls == [0.5, 0.26]  # one trial blend at prepare, then one call per at inside


def test_bad_prepare_result_is_refused() -> None:
    class Bad:
        def __call__(self, a: Any, b: Any, t: float) -> Any:
            return a

        def prepare(self, a: Any, b: Any) -> Any:
            return object()

    with pytest.raises(TypeError, match="must return a Prepared"):
        prepare(1.0, 2.0, interpolator=Bad())


@pytest.mark.parametrize(
    ("kwargs", "exc", "match"),
    [
        ({"a": (0, 0, 0), "b": (1, 1, 1), "space": "okhsv"}, ValueError, r"space.*'oklab'"),
        ({"a": (0, 0, 0), "b": (1, 1, 1), "hue": "short"}, ValueError, r"hue.*'shorter'"),
        ({"a": (0, 0, 0), "b": (1, 1, 1), "space": 3}, TypeError, "space"),
        ({"a": 1.0, "b": (1, 2)}, TypeError, r"b must be a number"),
        ({"a": (1, 2), "b": (1, 2, 3)}, ValueError, "one length"),
        ({"a": (1.0, math.nan), "b": (1, 2)}, ValueError, r"a\[1\] must be finite"),
        ({"a": (0, 0, 0), "b": "#12", "space": "rgb"}, ValueError, "b must be a hex"),
        ({"a": (0, 0, 300), "b": (0, 0, 0), "space": "rgb"}, ValueError, r"a\[2\]"),
        ({"a": 1.0, "b": 2.0, "space": "rgb"}, TypeError, "a must be a pygame.Color"),
        ({"a": "red", "b": "#fff"}, ValueError, "a must be a hex"),
        ({"a": True, "b": False}, TypeError, "bool"),
        ({"a": 1.0, "b": 2.0, "interpolator": 3}, TypeError, "interpolator must be callable"),
        (
            {"a": 1.0, "b": 2.0, "interpolator": interpolate, "space": "rgb"},
            TypeError,
            "not both",
        ),
    ],
)
def test_bad_input_is_refused_naming_it(kwargs: dict[str, Any], exc: type, match: str) -> None:
    with pytest.raises(exc, match=match):
        prepare(**kwargs)


def test_prepare_color_checks_its_names() -> None:
    with pytest.raises(ValueError, match="space must be one of"):
        prepare_color((0, 0, 0), (1, 1, 1), "lab")


# --- pygame ------------------------------------------------------------------------------


@given(
    a=st.tuples(num, num) | st.tuples(num, num, num),
    data=st.data(),
    t=knob_t,
)
def test_pygame_vectors_match_interpolate(a: tuple[float, ...], data: Any, t: float) -> None:
    pygame = pytest.importorskip("pygame")
    b = data.draw(st.tuples(*([num] * len(a))))
    cls = pygame.Vector2 if len(a) == 2 else pygame.Vector3
    va, vb = cls(*a), cls(*b)
    p = prepare(va, vb)
    assert p.at(t) == interpolate(va, vb, t) and type(p.at(t)) is cls
    assert p.at(0.0) is va and p.at(1.0) is vb
    check_columns(p, t)


@given(
    a=st.tuples(ich, ich, ich, ich),
    b=st.tuples(ich, ich, ich, ich),
    t=knob_t,
)
def test_pygame_color_matches_its_interpolator(
    a: tuple[int, ...], b: tuple[int, ...], t: float
) -> None:
    pygame = pytest.importorskip("pygame")
    ca, cb = pygame.Color(*a), pygame.Color(*b)
    p = prepare(ca, cb)
    assert p.at(t) == interpolate(ca, cb, t) and type(p.at(t)) is pygame.Color
    assert p.at(0.0) is ca and p.at(1.0) is cb
    assert p.start_columns is not None and p.end_columns is not None
    assert p.from_columns(lerp_row(p.start_columns, p.end_columns, t)) == p.at(t)


def test_pygame_color_reads_a_colour_name() -> None:
    pygame = pytest.importorskip("pygame")
    p = prepare(pygame.Color("black"), "white")
    assert p.at(0.5) == pygame.Color(128, 128, 128) and p.at(1.0) == pygame.Color("white")


@pytest.mark.parametrize("space", ["hsv", "oklab"])
def test_colour_rows_past_one_block_are_each_rows_colour(space: str) -> None:
    """A colour rows builder converts long blocks a piece at a time: the same colours."""
    rng = np.random.default_rng(5)
    p = prepare((10, 200, 30), (250, 5, 90), space=space)
    assert isinstance(p, BuildsRows)
    assert p.start_columns is not None and p.end_columns is not None
    ts = rng.uniform(0.0, 1.0, COLOR_BLOCK + 77).tolist()
    block = np.array([lerp_row(p.start_columns, p.end_columns, t) for t in ts])
    got = p.rows_builder(np.ascontiguousarray(block.T).T)  # (as the Tweener hands them)
    assert got == [p.from_columns(row) for row in block.tolist()]
