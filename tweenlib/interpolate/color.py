"""Colour interpolation: :func:`lerp_color` and the helpers around it.

A colour is a ``pygame.Color``, an ``(r, g, b)`` or ``(r, g, b, a)`` tuple or list with 0-255
channels (ints or floats), or a hex string ``"#rgb"``, ``"#rgba"``, ``"#rrggbb"``,
``"#rrggbbaa"``. pygame is never imported here: a ``pygame.Color`` is recognised only if the
caller has imported pygame already (it must have, to hold one).

Interpolation spaces (``space=``): ``"hsv"`` (default; keeps red→green bright: yellow in the
middle, not the swampy brown of plain RGB), ``"rgb"`` (plain sRGB, what ``pygame.Color.lerp``
does), ``"linear"`` (linear-light sRGB, IEC 61966-2-1), ``"oklab"`` and ``"oklch"``
(Ottosson 2020, perceptually even). The mixing rules (missing hues, hue methods, premultiplied
alpha) are those of CSS Color 4 §12; see :mod:`tweenlib.interpolate.colormix`.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from typing import Any, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import choice, knob
from tweenlib.interpolate.colormix import HUE_METHODS, Rgba, mix_array, mix_scalar
from tweenlib.interpolate.spaces import SPACES, from_space_array, to_space_array
from tweenlib.typing import ColorLike, FloatArray

__all__ = [
    "HUE_METHODS",
    "SPACES",
    "emit_color",
    "from_space",
    "lerp_color",
    "lerp_color_array",
    "parse_color",
    "read_color",
    "to_hex",
    "to_space",
]

_HEX = frozenset("0123456789abcdefABCDEF")
_SPACE_SET, _HUE_SET = frozenset(SPACES), frozenset(HUE_METHODS)
_PLAIN = frozenset((int, float))


def _pygame_color_type() -> Any:
    """``pygame.Color`` if the program has imported pygame, else None (never imports it)."""
    pg = sys.modules.get("pygame")
    return getattr(pg, "Color", None) if pg is not None else None


def _read_hex(name: str, text: str) -> tuple[Rgba, bool]:
    digits = text[1:]
    if not text.startswith("#") or len(digits) not in (3, 4, 6, 8) or not _HEX.issuperset(digits):
        raise ValueError(
            f"{name} must be a hex colour '#rgb', '#rgba', '#rrggbb' or '#rrggbbaa', got {text!r}"
        )
    if len(digits) <= 4:
        digits = "".join(c + c for c in digits)
    ch = [float(int(digits[i : i + 2], 16)) for i in range(0, len(digits), 2)]
    return (ch[0], ch[1], ch[2], ch[3] if len(ch) == 4 else 255.0), len(ch) == 4


def _read_channels(name: str, value: tuple[Any, ...] | list[Any]) -> tuple[Rgba, bool, bool]:
    n = len(value)
    if n == 3:
        (r, g, b), al = value, 255
    elif n == 4:
        r, g, b, al = value
    else:
        raise ValueError(f"{name} must have 3 or 4 channels (r, g, b[, a]), got {n}: {value!r}")
    # Fast path for plain ints and floats in range (one frame's common case); anything else,
    # NaN included, fails a test here and gets the channel-by-channel checks below.
    tr, tg, tb, ta = type(r), type(g), type(b), type(al)
    if (
        tr in _PLAIN
        and tg in _PLAIN
        and tb in _PLAIN
        and ta in _PLAIN
        and 0 <= r <= 255
        and 0 <= g <= 255
        and 0 <= b <= 255
        and 0 <= al <= 255
    ):
        ints = tr is int and tg is int and tb is int and ta is int
        return (float(r), float(g), float(b), float(al)), n == 4, ints
    ints = True
    for i, c in enumerate(value):
        if isinstance(c, bool) or not isinstance(c, (int, float, np.integer, np.floating)):
            raise TypeError(f"{name}[{i}] must be a number in 0-255, got {c!r}")
        ints = ints and isinstance(c, (int, np.integer))
        if not 0.0 <= float(c) <= 255.0:  # NaN fails this too
            raise ValueError(f"{name}[{i}] must be a colour channel in 0-255, got {c!r}")
    return (float(r), float(g), float(b), float(al)), n == 4, ints


def read_color(name: str, value: Any) -> tuple[Rgba, bool, Any]:
    """Parse one colour: RGBA on 0-255 (alpha 255 if none), whether it had alpha, its kind;
    refuse anything else with an error naming ``name``.

    The kind says how to build a result like it (:func:`emit_color`): ``"hex"``,
    ``(tuple|list, is_int)``, or the ``pygame.Color`` class itself.

    >>> read_color("a", "#ff8000")
    ((255.0, 128.0, 0.0, 255.0), False, 'hex')
    """
    if isinstance(value, str):
        rgba, has_alpha = _read_hex(name, value)
        return rgba, has_alpha, "hex"
    if isinstance(value, (tuple, list)):
        rgba, has_alpha, ints = _read_channels(name, value)
        # a tuple subclass (a namedtuple, say) comes back as a plain tuple: its constructor
        # need not take an iterable
        return rgba, has_alpha, (tuple if isinstance(value, tuple) else list, ints)
    color_type = _pygame_color_type()
    if color_type is not None and isinstance(value, color_type):
        return (float(value.r), float(value.g), float(value.b), float(value.a)), True, type(value)
    raise TypeError(
        f"{name} must be a pygame.Color, an (r, g, b[, a]) tuple with 0-255 channels or a "
        f"'#rrggbb[aa]' string, got {value!r} ({type(value).__name__})"
    )


def emit_color(kind: Any, rgba: Rgba, n: int) -> Any:
    """Build a colour of ``kind`` (from :func:`read_color`) with ``n`` channels from RGBA on
    0-255 (already in range); ints (and hex digits) are rounded half up.

    >>> emit_color("hex", (255.0, 127.5, 0.0, 255.0), 3)
    '#ff8000'
    """
    r, g, b, al = rgba
    if type(kind) is tuple:
        container, ints = kind
        if ints:  # round half up (channels are >= 0)
            r, g, b, al = int(r + 0.5), int(g + 0.5), int(b + 0.5), int(al + 0.5)
        return container((r, g, b, al) if n == 4 else (r, g, b))
    ir, ig, ib, ia = int(r + 0.5), int(g + 0.5), int(b + 0.5), int(al + 0.5)
    if kind == "hex":
        text = f"#{ir:02x}{ig:02x}{ib:02x}"
        return text + f"{ia:02x}" if n == 4 else text
    return kind(ir, ig, ib, ia)  # pygame.Color (or a subclass)


def emit_colors(kind: Any, rgba: FloatArray, whole: FloatArray, n: int) -> list[Any]:
    """:func:`emit_color` of every row: ``rgba`` of shape ``(m, 4)`` on 0-255 (in range) and
    ``whole``, the same rows rounded half up (``floor(c + 0.5)``, see
    :func:`~tweenlib.interpolate.colormix.round_half_up_rows`), which the int kinds use.

    >>> rgba = np.array([[255.0, 127.5, 0.0, 255.0]])
    >>> emit_colors("hex", rgba, np.floor(rgba + 0.5), 3)
    ['#ff8000']
    """
    return list(iter_colors(kind, rgba, whole, n))


def iter_colors(kind: Any, rgba: FloatArray, whole: FloatArray, n: int) -> Iterator[Any]:
    """:func:`emit_colors` one colour at a time, each made as it is consumed (the array
    work is done at the call): an engine writing each value as it comes keeps few new
    objects alive at once (a list of 10,000 new tuples costs collections of the cyclic GC).
    """
    if type(kind) is tuple:
        container, ints = kind
        channels = (whole.astype(np.int64) if ints else rgba)[:, :n].T.tolist()
        values = zip(*channels, strict=True)
        return values if container is tuple else map(container, values)
    # the channels packed as one int (0xRRGGBBAA, or 0xRRGGBB): a dot product of whole
    # numbers below 2**32, exact in any order of summation
    packed = (whole @ (_PACK_RGBA if n == 4 or kind != "hex" else _PACK_RGB)).astype(np.int64)
    if kind == "hex":  # (the packed int printed as hex digits: one format a colour)
        return map((_HEX8 if n == 4 else _HEX6).format, packed.tolist())
    # pygame.Color reads one 0xRRGGBBAA int faster than four channels
    return map(kind, packed.tolist())


_HEX8, _HEX6 = "#{:08x}", "#{:06x}"
_PACK_RGBA = np.array([2.0**24, 2.0**16, 2.0**8, 1.0])
_PACK_RGB = np.array([2.0**16, 2.0**8, 1.0, 0.0])


def parse_color(color: ColorLike) -> tuple[float, float, float, float]:
    """Any accepted colour as ``(r, g, b, a)`` floats on 0-255 (alpha 255 when it has none).

    >>> parse_color("#ff8000")
    (255.0, 128.0, 0.0, 255.0)
    >>> parse_color((10, 20, 30, 40))
    (10.0, 20.0, 30.0, 40.0)
    """
    return read_color("color", color)[0]


def to_hex(color: ColorLike, alpha: bool | None = None) -> str:
    """A colour as ``"#rrggbb"`` (or ``"#rrggbbaa"``: when ``alpha`` is True, or when it is
    None and the colour has an alpha channel), channels rounded half up.

    >>> to_hex((255, 128, 0))
    '#ff8000'
    >>> to_hex("#F80", alpha=True)
    '#ff8800ff'
    """
    rgba, has_alpha, _ = read_color("color", color)
    return str(emit_color("hex", rgba, 4 if (has_alpha if alpha is None else alpha) else 3))


# The result has the kind of ``a`` (see the docstring); a pygame.Color, which this module
# cannot name without importing pygame, falls to the last overload.
@overload
def lerp_color(
    a: str, b: ColorLike, t: float, space: str = "hsv", hue: str = "shorter"
) -> str: ...
@overload
def lerp_color(
    a: tuple[int, ...], b: ColorLike, t: float, space: str = "hsv", hue: str = "shorter"
) -> tuple[int, ...]: ...
@overload
def lerp_color(
    a: tuple[float, ...], b: ColorLike, t: float, space: str = "hsv", hue: str = "shorter"
) -> tuple[float, ...]: ...
@overload
def lerp_color(
    a: list[int], b: ColorLike, t: float, space: str = "hsv", hue: str = "shorter"
) -> list[int]: ...
@overload
def lerp_color(
    a: list[float], b: ColorLike, t: float, space: str = "hsv", hue: str = "shorter"
) -> list[float]: ...
@overload
def lerp_color(
    a: npt.NDArray[Any], b: ColorLike, t: Any, space: str = "hsv", hue: str = "shorter"
) -> FloatArray: ...
@overload
def lerp_color(
    a: ColorLike, b: ColorLike, t: npt.NDArray[Any], space: str = "hsv", hue: str = "shorter"
) -> FloatArray: ...
@overload
def lerp_color(
    a: ColorLike, b: ColorLike, t: float, space: str = "hsv", hue: str = "shorter"
) -> Any: ...
def lerp_color(
    a: ColorLike, b: ColorLike, t: Any, space: str = "hsv", hue: str = "shorter"
) -> Any:
    """Blend colour ``a`` towards ``b`` by ``t`` in ``space``, CSS Color 4 style.

    ``result = from_space((1 - t)·to_space(a) + t·to_space(b))``, with the hue taken round the
    circle by ``hue`` (``"shorter"``, ``"longer"``, ``"increasing"``, ``"decreasing"``; used
    in ``"hsv"`` and ``"oklch"``), non-hue components premultiplied by alpha, and the result
    clipped to 0-255. A grey, white or black end has no hue and takes the other end's (black
    also takes its saturation), so white→blue stays blue. ``t`` may leave [0, 1] (overshooting
    easings); the clip keeps the colour valid. ``"longer"`` between equal hues goes the whole
    way round, as CSS specifies.

    The result has the kind of ``a``: a ``pygame.Color`` gives a ``pygame.Color``, an int
    tuple an int tuple (rounded half up), a float tuple a float tuple, a list a list, a hex
    string a lowercase ``"#rrggbb"`` string (a tuple subclass gives a plain tuple). It has 4
    channels when ``a`` or ``b`` has an alpha channel (a ``pygame.Color`` always has one),
    else 3, so a tween's values keep one shape throughout. ``t = 0`` gives
    ``a`` and ``t = 1`` gives ``b`` exactly (in that kind).

    Batch path: if ``t`` or ``a`` or ``b`` is an ndarray, colours are rows ``(..., 3|4)`` on
    0-255, ``t`` broadcasts against the rows, and the result is a float array
    ``(..., 3|4)``, not rounded (see :func:`lerp_color_array`).

    >>> lerp_color((255, 0, 0), (0, 255, 0), 0.5)
    (255, 255, 0)
    >>> lerp_color("#ff0000", "#00ff00", 0.5, space="rgb")
    '#808000'
    >>> lerp_color((255, 255, 255), (0, 0, 255), 0.5)
    (128, 128, 255)
    """
    t = knob(t)
    if type(space) is not str or space not in _SPACE_SET:
        choice("space", space, SPACES)
    if type(hue) is not str or hue not in _HUE_SET:
        choice("hue", hue, HUE_METHODS)
    if isinstance(t, np.ndarray) or isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        A, B = _as_rows("a", a), _as_rows("b", b)
        return lerp_color_array(A, B, t, space, hue)
    ca, alpha_a, kind = read_color("a", a)
    cb, alpha_b, _ = read_color("b", b)
    n = 4 if alpha_a or alpha_b else 3
    return emit_color(kind, mix_scalar(ca, cb, t, space, hue), n)


def _as_rows(name: str, value: Any) -> FloatArray:
    """A colour or an array of colours as a float array ``(..., 3|4)`` on 0-255."""
    if isinstance(value, np.ndarray):
        return _rgba_array(name, value)
    rgba, has_alpha, _ = read_color(name, value)
    return np.array(rgba if has_alpha else rgba[:3])


def _rgba_array(name: str, value: Any) -> FloatArray:
    """Check an array of colours: last axis 3 or 4, finite, channels in 0-255."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be an array of 0-255 channels, got {value!r}") from exc
    if arr.ndim == 0 or arr.shape[-1] not in (3, 4):
        raise ValueError(
            f"{name} must have shape (..., 3) or (..., 4) (rows of r, g, b[, a]), "
            f"got shape {arr.shape}"
        )
    bad = ~((arr >= 0.0) & (arr <= 255.0))  # NaN is bad too
    if bad.any():
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        raise ValueError(
            f"{name} must hold colour channels in 0-255, got {float(arr[idx])!r} at index {idx}"
        )
    return arr


def lerp_color_array(
    a: Any, b: Any, t: Any, space: str = "hsv", hue: str = "shorter"
) -> FloatArray:
    """Batch :func:`lerp_color` on float arrays: rows ``(..., 3|4)`` on 0-255 in and out.

    ``a`` and ``b`` are arrays of colours (a single row broadcasts), ``t`` a scalar or an
    array broadcasting against their leading axes: ``a`` of shape ``(n, 4)`` with ``t`` of
    shape ``(n,)`` gives ``(n, 4)``; one colour ``(4,)`` with ``t`` of shape ``(m,)`` gives
    ``(m, 4)``. The result has 4 columns when either input does. Whole-array numpy; agrees
    with the scalar path to 1e-12 (before its rounding).

    >>> import numpy as np
    >>> lerp_color_array(np.array([255.0, 0, 0]), np.array([0.0, 255, 0]), np.array([0, 0.5]))
    array([[255.,   0.,   0.],
           [255., 255.,   0.]])
    """
    tt = knob(t)
    choice("space", space, SPACES)
    choice("hue", hue, HUE_METHODS)
    A, B = _rgba_array("a", a), _rgba_array("b", b)
    n = max(A.shape[-1], B.shape[-1])
    A, B = _with_alpha(A), _with_alpha(B)
    lead = np.broadcast_shapes(A.shape[:-1], B.shape[:-1], np.shape(tt))
    A = np.broadcast_to(A, (*lead, 4))
    B = np.broadcast_to(B, (*lead, 4))
    T = np.broadcast_to(np.asarray(tt, dtype=np.float64), lead)
    return mix_array(A, B, T, space, hue)[..., :n]


def _with_alpha(arr: FloatArray) -> FloatArray:
    if arr.shape[-1] == 4:
        return arr
    return np.concatenate([arr, np.full((*arr.shape[:-1], 1), 255.0)], axis=-1)


def to_space(rgba: Any, space: str) -> FloatArray:
    """Colours ``(..., 3|4)`` on 0-255 -> coordinates in ``space``, same shape.

    Columns: hsv ``(h°, s, v)``, rgb ``(r, g, b)`` on 0-1, linear ``(r, g, b)`` linear light,
    oklab ``(L, a, b)``, oklch ``(L, C, h°)``; a fourth (alpha) column is passed through
    unchanged. Hues a colour lacks (greys) are NaN, as is the saturation of black.

    >>> to_space(np.array([[255.0, 0.0, 0.0]]), "hsv")
    array([[0., 1., 1.]])
    """
    choice("space", space, SPACES)
    arr = _rgba_array("rgba", rgba)
    out: FloatArray = arr.copy()
    out[..., :3] = to_space_array(arr[..., :3] / 255.0, space)
    return out


def from_space(coords: Any, space: str) -> FloatArray:
    """Inverse of :func:`to_space`: coordinates ``(..., 3|4)`` -> colours on 0-255, clipped.

    NaN hues and saturations count as 0 (a grey). A fourth column is passed through.

    >>> from_space(np.array([60.0, 1.0, 1.0]), "hsv")
    array([255., 255.,   0.])
    """
    choice("space", space, SPACES)
    arr = np.array(coords, dtype=np.float64)
    if arr.ndim == 0 or arr.shape[-1] not in (3, 4):
        raise ValueError(f"coords must have shape (..., 3) or (..., 4), got shape {arr.shape}")
    if np.isinf(arr).any():  # NaN is allowed: it marks a missing hue or saturation
        raise ValueError(f"coords must be finite or NaN, got {float(arr[np.isinf(arr)][0])!r}")
    arr[..., :3] = 255.0 * np.clip(from_space_array(arr[..., :3], space), 0.0, 1.0)
    return arr
