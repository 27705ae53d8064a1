"""lerp_color and the colour helpers: spaces, hue rules, alpha, kinds, oracles, bad input."""

from __future__ import annotations

import colorsys
import math
from typing import Any

import numpy as np
import pygame
import pytest
from coloraide import Color
from hypothesis import assume, given
from hypothesis import strategies as st

from tests.strategies import unit
from tweenlib.interpolate import (
    HUE_METHODS,
    SPACES,
    from_space,
    lerp_color,
    lerp_color_array,
    parse_color,
    to_hex,
    to_space,
)
from tweenlib.interpolate.color import emit_color, emit_colors
from tweenlib.interpolate.colormix import (
    blend_result,
    blend_result_rows,
    round_half_up_rows,
    wrap_degrees,
)
from tweenlib.interpolate.spaces import SPACES as _ALL_SPACES
from tweenlib.interpolate.spaces import (
    hsv_to_rgb,
    hsv_to_rgb_array,
    oklab_to_linear,
    oklab_to_linear_array,
)

channel = st.floats(min_value=0.0, max_value=255.0, allow_nan=False)
rgb_f = st.tuples(channel, channel, channel)
rgba_f = st.tuples(channel, channel, channel, channel)
byte = st.integers(min_value=0, max_value=255)
rgb_i = st.tuples(byte, byte, byte)
spaces = st.sampled_from(SPACES)
hues = st.sampled_from(HUE_METHODS)

#: coloraide's names for our spaces.
CA_SPACE = {
    "hsv": "hsv",
    "rgb": "srgb",
    "linear": "srgb-linear",
    "oklab": "oklab",
    "oklch": "oklch",
}


def _ca_mix(a: tuple[float, ...], b: tuple[float, ...], t: float, space: str, hue: str) -> Any:
    """coloraide's premultiplied mix of two RGBA (0-255) colours, clipped, back on 0-255.

    The end colours are handed to coloraide in the interpolation space with our coordinates,
    NaN included, so the test checks the mixing rules (missing components, hue fix-up,
    premultiplication) independently of where each library draws the grey threshold; the
    conversions themselves are checked against coloraide separately below.
    """
    ends = []
    for c in (a, b):
        coords = to_space(np.array(c[:3]), space)
        ends.append(Color(CA_SPACE[space], list(coords), c[3] / 255.0))
    mixed = ends[0].mix(ends[1], t, space=CA_SPACE[space], hue=hue, premultiplied=True)
    rgb = mixed.convert("srgb")
    out = [255.0 * min(1.0, max(0.0, x)) for x in rgb.coords(nans=False)]
    return np.array([*out, 255.0 * min(1.0, max(0.0, rgb.alpha()))])


def _premultiplied(c: Any) -> Any:
    """RGBA with the colour scaled by alpha: what is seen (a transparent colour is none)."""
    c = np.asarray(c, dtype=float)
    return np.array([*(c[:3] * c[3] / 255.0), c[3]])


# --- the headline behaviours ------------------------------------------------------------


def test_red_to_green_in_hsv_is_exactly_yellow_at_half() -> None:
    """The fix for the dull olive sRGB middle: HSV midpoint of red and green is (255, 255, 0)."""
    assert lerp_color((255, 0, 0), (0, 255, 0), 0.5) == (255, 255, 0)
    assert lerp_color((255.0, 0.0, 0.0), (0.0, 255.0, 0.0), 0.5) == (255.0, 255.0, 0.0)
    assert lerp_color((255, 0, 0), (0, 255, 0), 0.5, space="rgb") == (128, 128, 0)


def test_white_to_blue_stays_in_the_blues() -> None:
    """A white end has no hue and takes blue's, so the blend never sweeps through red."""
    ts = np.linspace(0.0, 1.0, 41)
    rows = lerp_color((255, 255, 255), (0, 0, 255), ts)
    # HSV: hue stays exactly 240°, only saturation rises: r == g, b == 255 throughout
    np.testing.assert_array_equal(rows[:, 0], rows[:, 1])
    np.testing.assert_array_equal(rows[:, 2], 255.0)
    # OKLCh: every step is mixed at blue's hue (264°); clipping the steps that leave the
    # sRGB gamut moves them a few degrees, nowhere near red (30°) or the other way round
    rows = lerp_color((255, 255, 255), (0, 0, 255), ts[1:], space="oklch")
    hues_seen = to_space(rows, "oklch")[:, 2]
    assert ((hues_seen > 255.0) & (hues_seen < 270.0)).all()


def test_black_takes_the_other_ends_hue_and_saturation() -> None:
    """In HSV, black→blue only raises the value: every step is a pure blue."""
    assert lerp_color((0.0, 0.0, 0.0), (0.0, 0.0, 255.0), 0.5) == (0.0, 0.0, 127.5)
    assert lerp_color((0, 0, 0), (255, 0, 0), 0.25) == (64, 0, 0)


def test_grey_to_grey_has_no_hue_to_travel() -> None:
    """Two achromatic ends blend as greys in the hue spaces."""
    for space in ("hsv", "oklch"):
        r, g, b = lerp_color((40.0, 40.0, 40.0), (200.0, 200.0, 200.0), 0.3, space=space)
        assert r == pytest.approx(g, abs=1e-9) and g == pytest.approx(b, abs=1e-9)


@pytest.mark.parametrize("space", SPACES)
def test_fading_to_transparent_does_not_darken(space: str) -> None:
    """Premultiplied alpha: fading red out towards transparent black keeps it red."""
    out = lerp_color((255.0, 0.0, 0.0, 255.0), (0.0, 0.0, 0.0, 0.0), 0.5, space=space)
    assert out[0] == pytest.approx(255.0, abs=1e-9)
    assert out[1] == pytest.approx(0.0, abs=1e-9) and out[2] == pytest.approx(0.0, abs=1e-9)
    assert out[3] == 127.5


def test_hue_methods_go_their_way_round() -> None:
    """Red (0°) to blue (240°): shorter via magenta, longer/increasing via green."""
    red, blue = (255.0, 0.0, 0.0), (0.0, 0.0, 255.0)
    assert lerp_color(red, blue, 0.5, hue="shorter") == (255.0, 0.0, 255.0)  # 300°
    assert lerp_color(red, blue, 0.5, hue="decreasing") == (255.0, 0.0, 255.0)
    assert lerp_color(red, blue, 0.5, hue="longer") == (0.0, 255.0, 0.0)  # 120°
    assert lerp_color(red, blue, 0.5, hue="increasing") == (0.0, 255.0, 0.0)
    # equal hues: CSS "longer" goes the whole way round (and lands back on the colour)
    assert lerp_color(red, red, 0.5, hue="longer") == (0.0, 255.0, 255.0)


def test_out_of_gamut_is_clipped_and_t_may_overshoot() -> None:
    """Overshooting t and OKLCh excursions stay inside 0-255."""
    for space in SPACES:
        for t in (-0.5, 1.7):
            out = lerp_color((200, 30, 90), (20, 180, 60), t, space=space)
            assert all(0 <= c <= 255 for c in out)


# --- kinds and channel counts -----------------------------------------------------------


def test_result_has_the_kind_of_a() -> None:
    """Int tuple, float tuple, list, hex string and pygame.Color each come back as such."""
    assert lerp_color((0, 0, 0), "#ffffff", 0.5, space="rgb") == (128, 128, 128)
    assert lerp_color((0.0, 0, 0), (255, 255, 255), 0.5, space="rgb") == (127.5,) * 3
    assert lerp_color([0, 0, 0], (255, 255, 255), 1.0) == [255, 255, 255]
    assert lerp_color("#000", (255, 255, 255), 0.5, space="rgb") == "#808080"
    c = lerp_color(pygame.Color(0, 0, 0), "#ffffff", 0.5, space="rgb")
    assert type(c) is pygame.Color and tuple(c) == (128, 128, 128, 255)


def test_four_channels_when_either_end_has_alpha() -> None:
    """The shape of a tween's values never changes mid-way."""
    assert lerp_color((255, 0, 0), (255, 0, 0, 0), 0.0) == (255, 0, 0, 255)
    assert lerp_color((255, 0, 0), (255, 0, 0, 0), 0.5) == (255, 0, 0, 128)
    assert lerp_color("#ff0000", "#ff000000", 1.0) == "#ff000000"
    assert lerp_color((1, 2, 3, 4), (5, 6, 7), 1.0) == (5, 6, 7, 255)


@given(rgb_i, rgb_i, spaces, hues)
def test_int_ends_are_exact(a: tuple[int, ...], b: tuple[int, ...], space: str, hue: str) -> None:
    """t = 0 gives a and t = 1 gives b, channel for channel."""
    assert lerp_color(a, b, 0.0, space, hue) == a
    assert lerp_color(a, b, 1.0, space, hue) == b
    assert lerp_color(to_hex(a), to_hex(b), 1.0, space, hue) == to_hex(b)


@given(rgba_f, rgba_f, spaces, hues)
def test_float_ends_are_exact(
    a: tuple[float, ...], b: tuple[float, ...], space: str, hue: str
) -> None:
    """Float tuples come back bit for bit at the ends."""
    assert lerp_color(a, b, 0.0, space, hue) == a
    assert lerp_color(a, b, 1.0, space, hue) == b


def test_parse_and_hex_helpers() -> None:
    """Short and long hex forms, any case; to_hex rounds and keeps alpha when asked."""
    assert parse_color("#F80") == (255.0, 136.0, 0.0, 255.0)
    assert parse_color("#ff880080") == (255.0, 136.0, 0.0, 128.0)
    assert parse_color("#f808") == (255.0, 136.0, 0.0, 136.0)
    assert parse_color(pygame.Color(1, 2, 3, 4)) == (1.0, 2.0, 3.0, 4.0)
    assert to_hex((254.5, 0.49, 16)) == "#ff0010"
    assert to_hex((1, 2, 3, 4)) == "#01020304"
    assert to_hex((1, 2, 3, 4), alpha=False) == "#010203"


# --- oracles ----------------------------------------------------------------------------


@given(rgba_f, rgba_f, unit, spaces, hues)
def test_matches_coloraide(
    a: tuple[float, ...], b: tuple[float, ...], t: float, space: str, hue: str
) -> None:
    """Premultiplied mixing in every space and hue method agrees with coloraide (1e-6 of 1)."""
    if hue == "longer" and space in ("hsv", "oklch"):
        # equal hues make "longer" a full turn whose direction hangs on the last bit of the
        # hue difference; the libraries' rounding may pick opposite ways, so skip those
        i = 0 if space == "hsv" else 2
        ha, hb = to_space(np.array(a[:3]), space)[i], to_space(np.array(b[:3]), space)[i]
        assume(not abs((ha - hb + 180.0) % 360.0 - 180.0) < 1e-6)
    ours = np.array(lerp_color(a, b, t, space, hue))
    ref = _ca_mix(a, b, t, space, hue)
    np.testing.assert_allclose(_premultiplied(ours), _premultiplied(ref), atol=255e-6)
    if ref[3] > 1.0:  # visible enough that the unpremultiplied colour is meaningful
        np.testing.assert_allclose(ours, ref, atol=255e-6 * 255.0 / ref[3])


@given(rgb_f)
def test_conversions_match_coloraide(c: tuple[float, float, float]) -> None:
    """to_space agrees with coloraide's conversions (OKLab to ~1e-7: its matrices are
    rederived from XYZ, ours are Ottosson's published ones)."""
    src = Color("srgb", [x / 255.0 for x in c])
    for space, tol in (("linear", 1e-12), ("oklab", 1e-7), ("hsv", 1e-9)):
        ref = np.array(src.convert(CA_SPACE[space]).coords(nans=False))
        ours = np.nan_to_num(to_space(np.array(c), space), nan=0.0)
        if space == "hsv" and not math.isnan(to_space(np.array(c), "hsv")[0]):
            ours[0], ref[0] = ours[0] % 360.0, ref[0] % 360.0
            if abs(ours[0] - ref[0]) > 180.0:  # the same hue either side of 0°/360°
                ref[0] += 360.0 if ours[0] > ref[0] else -360.0
        if space == "hsv" and max(c) == 0.0:
            ref[1] = 0.0  # our black has no saturation (NaN -> 0); coloraide says 0
        np.testing.assert_allclose(ours, ref, atol=tol * (360.0 if space == "hsv" else 1.0))


@given(rgb_f)
def test_hsv_matches_colorsys(c: tuple[float, float, float]) -> None:
    """HSV agrees with the standard library's colorsys where the hue is defined."""
    h, s, v = to_space(np.array(c), "hsv")
    rh, rs, rv = colorsys.rgb_to_hsv(*(x / 255.0 for x in c))
    assert v == pytest.approx(rv, abs=1e-15)
    if not math.isnan(h):
        assert s == pytest.approx(rs, abs=1e-12)
        d = (h - 360.0 * rh) % 360.0
        assert min(d, 360.0 - d) < 1e-9


def test_pinned_reference_values() -> None:
    """Values computed independently with 40-digit decimal arithmetic (Ottosson's matrices
    with the same white-point row correction, the IEC sRGB curve) or in closed form."""
    lab = to_space(np.array([[255.0, 0, 0], [255.0, 128, 0], [0, 0, 255.0]]), "oklab")
    np.testing.assert_allclose(
        lab,
        [
            [0.62795536471203, 0.22486306101771, 0.12584627634380],
            [0.73189484749885, 0.11185884043475, 0.14835911562229],
            [0.45201372133601, -0.03245698420724, -0.31152816885866],
        ],
        atol=1e-14,
    )
    mid = lerp_color((0.0, 0.0, 0.0), (255.0, 255.0, 255.0), 0.5, space="linear")
    assert mid == pytest.approx((187.51603067837462,) * 3, abs=1e-12)
    # HSV red -> blue, shorter way, a quarter along: hue 330°, rgb (1, 0, 0.5)
    assert lerp_color((255.0, 0.0, 0.0), (0.0, 0.0, 255.0), 0.25) == (255.0, 0.0, 127.5)


@given(rgba_f, spaces)
def test_to_space_round_trips(c: tuple[float, ...], space: str) -> None:
    """from_space(to_space(c)) returns c (alpha passes through)."""
    back = from_space(to_space(np.array(c), space), space)
    np.testing.assert_allclose(back, c, atol=1e-9)


# --- batch path -------------------------------------------------------------------------


@given(st.lists(st.tuples(rgba_f, rgba_f, unit), min_size=1, max_size=8), spaces, hues)
def test_batch_agrees_with_scalar(
    rows: list[tuple[tuple[float, ...], tuple[float, ...], float]], space: str, hue: str
) -> None:
    """lerp_color_array on (n, 4) rows equals the scalar path row by row (1e-12 of 1)."""
    A = np.array([r[0] for r in rows])
    B = np.array([r[1] for r in rows])
    T = np.array([r[2] for r in rows])
    out = lerp_color_array(A, B, T, space, hue)
    ref = np.array([lerp_color(a, b, t, space, hue) for a, b, t in rows])
    np.testing.assert_allclose(out, ref, atol=255e-12)


def test_array_t_gives_rows_for_one_pair() -> None:
    """One pair of colours and m knob values give (m, channels) floats, not rounded."""
    out = lerp_color((255, 0, 0), "#00ff00", np.array([0.0, 0.5, 1.0]))
    assert out.shape == (3, 3) and out.dtype == np.float64
    np.testing.assert_array_equal(out, [[255, 0, 0], [255, 255, 0], [0, 255, 0]])
    four = lerp_color(pygame.Color("red"), (0, 255, 0), np.array([0.25, 0.75]), space="rgb")
    assert four.shape == (2, 4)


def test_batch_rows_broadcast() -> None:
    """(n, 3) starts against one end colour and a scalar t."""
    A = np.array([[255.0, 0, 0], [0, 0, 255.0]])
    out = lerp_color_array(A, np.array([0.0, 255.0, 0.0]), 0.5)
    np.testing.assert_allclose(out, [[255, 255, 0], [0, 255, 255]])


# --- bad input --------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("a", "pattern"),
    [
        ((256, 0, 0), r"a\[0\] must be a colour channel in 0-255, got 256"),
        ((0, -1, 0), r"a\[1\] must be a colour channel in 0-255, got -1"),
        ((0, 0, float("nan")), r"a\[2\] must be a colour channel in 0-255, got nan"),
        ((0, 0), r"a must have 3 or 4 channels \(r, g, b\[, a\]\), got 2"),
        ("#12345", r"a must be a hex colour .*got '#12345'"),
        ("ff0000", r"a must be a hex colour .*got 'ff0000'"),
        ("#gg0000", r"a must be a hex colour .*got '#gg0000'"),
    ],
)
def test_bad_colours_raise_value_error(a: Any, pattern: str) -> None:
    """Each malformed colour names the argument and shows the value."""
    with pytest.raises(ValueError, match=pattern):
        lerp_color(a, (0, 0, 0), 0.5)


def test_bad_colour_types_raise_type_error() -> None:
    """Non-colours and non-number channels are TypeErrors naming the argument."""
    with pytest.raises(TypeError, match=r"b must be a pygame.Color, an \(r, g, b\[, a\]\)"):
        lerp_color((0, 0, 0), 42, 0.5)
    with pytest.raises(TypeError, match=r"a\[0\] must be a number in 0-255, got True"):
        lerp_color((True, 0, 0), (0, 0, 0), 0.5)


def test_unknown_names_suggest_the_closest() -> None:
    """Misspelt space and hue names list the close valid ones."""
    with pytest.raises(
        ValueError, match=r"space must be one of .*got 'oklabb'; did you mean 'oklab'"
    ):
        lerp_color((0, 0, 0), (1, 1, 1), 0.5, space="oklabb")
    with pytest.raises(
        ValueError, match=r"hue must be one of .*got 'short'; did you mean 'shorter'"
    ):
        lerp_color((0, 0, 0), (1, 1, 1), 0.5, hue="short")
    with pytest.raises(TypeError, match=r"space must be a string"):
        lerp_color((0, 0, 0), (1, 1, 1), 0.5, space=None)  # type: ignore[arg-type]


@pytest.mark.parametrize("t", [float("nan"), float("inf")])
def test_non_finite_t_is_refused(t: float) -> None:
    """A NaN or infinite t names t."""
    with pytest.raises(ValueError, match=r"t must be finite, got (nan|inf)"):
        lerp_color((0, 0, 0), (1, 1, 1), t)


def test_bad_arrays_are_named() -> None:
    """Arrays of colours need (..., 3|4) shape and 0-255 channels."""
    with pytest.raises(
        ValueError, match=r"a must have shape \(\.\.\., 3\) or \(\.\.\., 4\).*\(2, 5\)"
    ):
        lerp_color_array(np.zeros((2, 5)), np.zeros((2, 3)), 0.5)
    with pytest.raises(
        ValueError, match=r"b must hold colour channels in 0-255, got 300.0 at index \(1, 2\)"
    ):
        lerp_color_array(np.zeros((2, 3)), np.array([[0, 0, 0], [0, 0, 300.0]]), 0.5)
    with pytest.raises(ValueError, match=r"t must be finite"):
        lerp_color_array(np.zeros(3), np.zeros(3), np.array([0.5, np.nan]))


def test_to_and_from_space_check_their_arguments() -> None:
    """Unknown spaces, wrong shapes and infinite coordinates are named."""
    with pytest.raises(ValueError, match=r"space must be one of .*got 'hsl'; did you mean 'hsv'"):
        to_space(np.zeros(3), "hsl")
    with pytest.raises(ValueError, match=r"coords must have shape \(\.\.\., 3\) or"):
        from_space(np.zeros(2), "rgb")
    with pytest.raises(ValueError, match=r"coords must be finite or NaN, got inf"):
        from_space(np.array([np.inf, 0.0, 0.0]), "oklab")
    # NaN hue is fine: a grey
    np.testing.assert_allclose(from_space(np.array([np.nan, 0.0, 0.5]), "hsv"), [127.5] * 3)


def test_numpy_integer_channels_count_as_ints() -> None:
    """Channels read from a surface array (np.uint8) blend like ints and come back as ints."""
    red = (np.uint8(255), np.uint8(0), np.uint8(0))
    out = lerp_color(red, (0, 255, 0), 0.5)
    assert out == (255, 255, 0) and all(type(c) is int for c in out)


# --- many colours at once: the whole-array twins of blend_result and emit_color ----------


_coord = st.floats(min_value=-400.0, max_value=400.0, allow_nan=False)
_alpha = st.floats(min_value=0.0, max_value=1.0, allow_nan=False)


def _blend_rows(space: str, raw: list[tuple[float, float, float, float]]) -> np.ndarray:
    """Rows of blended columns scaled into the ranges ``space`` meets (lightness 0-1 and
    small a/b for OKLab; 0-1 channels for RGB), premultiplied like blend_ends."""
    rows = np.array(raw, dtype=np.float64)
    if space in ("oklab", "oklch"):
        rows[:, 0] = np.abs(rows[:, 0]) / 400.0
        rows[:, 1] /= 1000.0
        if space == "oklab":
            rows[:, 2] /= 1000.0
    elif space in ("rgb", "linear"):
        rows[:, :3] = rows[:, :3] / 300.0
    elif space == "hsv":
        rows[:, 1:3] = np.abs(rows[:, 1:3]) / 380.0
    hue = {"hsv": 0, "oklch": 2}.get(space)
    for i in range(3):
        if i != hue:
            rows[:, i] *= rows[:, 3]
    return rows


@given(
    raw=st.lists(st.tuples(_coord, _coord, _coord, _alpha), min_size=1, max_size=20),
    space=st.sampled_from(_ALL_SPACES),
)
def test_blend_result_rows_is_blend_result_of_each_row(
    raw: list[tuple[float, float, float, float]], space: str
) -> None:
    """Bit for bit in HSV and RGB; within an ulp of numpy's pow elsewhere; and rounded to
    whole channels always exactly the scalar's rounding."""
    rows = _blend_rows(space, raw)
    got = blend_result_rows(rows, space)
    want = np.array([blend_result(r, space) for r in rows.tolist()])
    if space in ("hsv", "rgb"):
        assert np.array_equal(got, want)
    else:
        assert np.allclose(got, want, rtol=0.0, atol=1e-12)
    assert np.array_equal(round_half_up_rows(rows, got, space), np.floor(want + 0.5))


def test_round_half_up_rows_settles_a_channel_at_a_rounding_boundary() -> None:
    """A channel landing on k + 0.5 (where an ulp of pow could round it either way) is
    rounded as the scalar blend rounds it."""
    target = 127.5 / 255.0  # sRGB channel whose 0-255 value is exactly 127.5 (scalar)
    lin = ((target + 0.055) / 1.055) ** 2.4
    rows = np.array([[lin, lin, lin, 1.0]])
    blended = blend_result_rows(rows, "linear")
    want = np.floor(np.array(blend_result(rows[0].tolist(), "linear")) + 0.5)
    assert np.array_equal(round_half_up_rows(rows, blended, "linear")[0], want)


@pytest.mark.parametrize(
    "kind", ["hex", (tuple, True), (tuple, False), (list, True), (list, False), pygame.Color]
)
@pytest.mark.parametrize("n", [3, 4])
def test_emit_colors_is_emit_color_of_each_row(kind: Any, n: int) -> None:
    rng = np.random.default_rng(7)
    rgba = rng.uniform(0.0, 255.0, (50, 4))
    rgba[0] = (0.5, 254.5, 127.5, 255.0)  # halves round up
    got = emit_colors(kind, rgba, np.floor(rgba + 0.5), n)
    want = [emit_color(kind, tuple(r), n) for r in rgba.tolist()]
    assert got == want and [type(g) for g in got] == [type(w) for w in want]


def test_blend_result_rows_reads_channel_rows_alike() -> None:
    """The Tweener hands its rows as a view of channel rows (``(4, m)`` transposed): the
    same values as row-major rows, bit for bit, in every space."""
    rng = np.random.default_rng(11)
    raw = [tuple(r) for r in rng.uniform(-400.0, 400.0, (64, 4)).tolist()]
    for space in _ALL_SPACES:
        rows = _blend_rows(space, raw)  # (alpha: any sign is fine here, as the scalar)
        channel_rows = np.ascontiguousarray(rows.T).T
        got = blend_result_rows(channel_rows, space)
        assert np.array_equal(got, blend_result_rows(rows, space), equal_nan=True)


_degrees = st.floats(allow_nan=True, allow_infinity=True) | st.floats(-720.0, 720.0)


@given(st.lists(_degrees, min_size=1, max_size=30))
def test_wrap_degrees_is_the_floored_remainder(xs: list[float]) -> None:
    """``x % 360.0`` bit for bit, the sign of a zero included (NaN for NaN and infinities)."""
    out = np.empty(len(xs))
    with np.errstate(invalid="ignore"):
        wrap_degrees(np.array(xs), out)
    for x, got in zip(xs, out.tolist(), strict=True):
        want = x % 360.0 if math.isfinite(x) else math.nan
        if math.isnan(want):
            assert math.isnan(got)
        else:
            assert got == want and math.copysign(1.0, got) == math.copysign(1.0, want)


_hsv_hue = st.floats(-800.0, 800.0) | st.sampled_from([math.nan, 0.0, 360.0, -60.0, 359.5])
_hsv_unit = st.floats(0.0, 1.0) | st.just(math.nan)


@given(st.lists(st.tuples(_hsv_hue, _hsv_unit, st.floats(0.0, 1.0)), min_size=1, max_size=30))
def test_hsv_to_rgb_array_is_the_scalar_bit_for_bit(rows: list[tuple[float, ...]]) -> None:
    """Every branch of the array inverse (missing hue or saturation, hues past one turn)
    gives the scalar ``hsv_to_rgb`` of each row, in both memory layouts."""
    hsv = np.array(rows, dtype=np.float64)
    want = np.array([hsv_to_rgb(*r) for r in rows])
    assert np.array_equal(hsv_to_rgb_array(hsv), want)
    assert np.array_equal(hsv_to_rgb_array(np.ascontiguousarray(hsv.T).T), want)


def test_oklab_to_linear_array_in_either_layout_is_the_scalar_to_rounding() -> None:
    """Colours as rows or channels as rows (the Tweener's), any leading shape."""
    rng = np.random.default_rng(3)
    lab = np.column_stack([rng.uniform(0, 1, 200), rng.uniform(-0.4, 0.4, (200, 2))])
    want = np.array([oklab_to_linear(*row) for row in lab.tolist()])
    for arr in (lab, np.ascontiguousarray(lab.T).T, lab.reshape(10, 20, 3), lab[0]):
        got = oklab_to_linear_array(arr)
        assert got.shape == arr.shape
        expected = want[: got.size // 3]
        np.testing.assert_allclose(got.reshape(-1, 3), expected, rtol=1e-14, atol=1e-15)
