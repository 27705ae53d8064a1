"""The colour-mixing core of CSS Color 4 §12 (internal; use :func:`lerp_color`).

Both paths take RGBA on 0-255 (alpha 255 when a colour has none) and follow the same steps:

1. convert RGB to the interpolation space (:mod:`tweenlib.interpolate.spaces`);
2. carry missing components forward (§12.2): a component one end lacks (the hue of a grey,
   the saturation of black, NaN from the conversion) takes the other end's value;
3. fix up the hues (§12.4) so they travel the chosen way round the circle;
4. premultiply every non-hue component by alpha (§12.3), interpolate linearly
   ``(1 - t)·x + t·y``, and divide by the interpolated alpha (unless it is 0);
5. convert back to sRGB and clip to the gamut, 0-255.

``t = 0`` and ``t = 1`` return the end colours themselves, so the ends are exact.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from tweenlib.interpolate.spaces import (
    HUE_INDEX,
    from_space_array,
    from_space_scalar,
    to_space_array,
    to_space_scalar,
)
from tweenlib.typing import FloatArray

__all__ = [
    "HUE_METHODS",
    "Columns",
    "blend_ends",
    "blend_result",
    "blend_result_rows",
    "fix_hue",
    "fix_hue_array",
    "mix_array",
    "mix_scalar",
    "wrap_degrees",
]

#: CSS Color 4 hue interpolation methods.
HUE_METHODS = ("shorter", "longer", "increasing", "decreasing")

Rgba = tuple[float, float, float, float]


def fix_hue(h1: float, h2: float, method: str) -> tuple[float, float]:
    """Hues in degrees, adjusted per CSS Color 4 §12.4 so that ``lerp(h1, h2, t)`` turns the
    chosen way. Both are first reduced to [0, 360); only ``h2`` moves by ±360.

    >>> fix_hue(350.0, 10.0, "shorter")
    (350.0, 370.0)
    >>> fix_hue(10.0, 350.0, "increasing")
    (10.0, 350.0)
    """
    h1, h2 = h1 % 360.0, h2 % 360.0
    d = h2 - h1
    if method == "shorter":
        h2 += -360.0 if d > 180.0 else 360.0 if d < -180.0 else 0.0
    elif method == "longer":
        h2 += -360.0 if 0.0 < d < 180.0 else 360.0 if -180.0 < d <= 0.0 else 0.0
    elif method == "increasing":
        h2 += 360.0 if d < 0.0 else 0.0
    else:  # decreasing
        h2 -= 360.0 if d > 0.0 else 0.0
    return h1, h2


def fix_hue_array(h1: FloatArray, h2: FloatArray, method: str) -> tuple[FloatArray, FloatArray]:
    """Array form of :func:`fix_hue`."""
    h1, h2 = h1 % 360.0, h2 % 360.0
    d = h2 - h1
    if method == "shorter":
        shift = np.where(d > 180.0, -360.0, np.where(d < -180.0, 360.0, 0.0))
    elif method == "longer":
        pos, neg = (d > 0.0) & (d < 180.0), (d > -180.0) & (d <= 0.0)
        shift = np.where(pos, -360.0, np.where(neg, 360.0, 0.0))
    elif method == "increasing":
        shift = np.where(d < 0.0, 360.0, 0.0)
    else:
        shift = np.where(d > 0.0, -360.0, 0.0)
    return h1, h2 + shift


def _carry(x: float, y: float) -> tuple[float, float]:
    """§12.2: a missing (NaN) component takes the other end's value; both missing give 0."""
    if x != x:
        x = 0.0 if y != y else y
    elif y != y:
        y = x
    return x, y


def _clip255(c: float) -> float:
    """A 0-1 channel clipped to the gamut and scaled to 0-255."""
    return 0.0 if c <= 0.0 else 255.0 if c >= 1.0 else 255.0 * c


#: A colour in its blending columns: three space coordinates and alpha on 0-1 (see
#: :func:`blend_ends`).
Columns = tuple[float, float, float, float]


def blend_ends(a: Rgba, b: Rgba, space: str, hue: str) -> tuple[Columns, Columns]:
    """Steps 1-3 and the premultiplication of step 4 for two RGBA colours (0-255): both ends
    as columns ``(c0, c1, c2, alpha)`` in which the blend is a plain ``(1 - t)·x + t·y``.

    ``c0..c2`` are the coordinates of ``space`` (:data:`~tweenlib.interpolate.spaces.SPACES`)
    times the end's alpha, except a hue column (``HUE_INDEX``), which is not premultiplied and
    is unwrapped by :func:`fix_hue` so that the lerp turns the ``hue`` way (it may leave
    [0, 360)); alpha is on 0-1. Missing components are carried from the other end (§12.2).

    >>> blend_ends((255.0, 0, 0, 255.0), (0, 0, 255.0, 127.5), "hsv", "shorter")
    ((0.0, 1.0, 1.0, 1.0), (-120.0, 0.5, 0.5, 0.5))
    """
    x = to_space_scalar(a[0] / 255.0, a[1] / 255.0, a[2] / 255.0, space)
    y = to_space_scalar(b[0] / 255.0, b[1] / 255.0, b[2] / 255.0, space)
    aa, ab = a[3] / 255.0, b[3] / 255.0
    hi = HUE_INDEX.get(space, -1)
    if hi < 0:  # rgb, linear, oklab: no hue, nothing missing
        return (
            (x[0] * aa, x[1] * aa, x[2] * aa, aa),
            (y[0] * ab, y[1] * ab, y[2] * ab, ab),
        )
    xs, ys = [], []
    for i in range(3):
        xi, yi = x[i], y[i]
        if xi != xi or yi != yi:  # NaN: a missing component (see _carry)
            xi, yi = _carry(xi, yi)
        if i == hi:
            xi, yi = fix_hue(xi, yi, hue)
            xs.append(xi)
            ys.append(yi)
        else:
            xs.append(xi * aa)
            ys.append(yi * ab)
    return (xs[0], xs[1], xs[2], aa), (ys[0], ys[1], ys[2], ab)


def blend_result(row: Sequence[float], space: str) -> Rgba:
    """Steps 4-5 for a blended row of :func:`blend_ends` columns: the hue wrapped into
    [0, 360), the other coordinates divided by the blended alpha (unless it is 0), converted
    to sRGB and clipped: RGBA on 0-255.

    >>> blend_result((-60.0, 0.75, 0.75, 0.75), "hsv")
    (255.0, 0.0, 255.0, 191.25)
    """
    alpha = row[3]
    div = alpha if alpha != 0.0 else 1.0
    hi = HUE_INDEX.get(space, -1)
    o0 = row[0] % 360.0 if hi == 0 else row[0] / div
    o1 = row[1] / div
    o2 = row[2] % 360.0 if hi == 2 else row[2] / div
    r, g, bb = from_space_scalar(o0, o1, o2, space)
    return (_clip255(r), _clip255(g), _clip255(bb), _clip255(alpha))


def blend_result_rows(rows: FloatArray, space: str) -> FloatArray:
    """:func:`blend_result` of every row of ``rows`` (shape ``(..., 4)``): the same IEEE
    operations in the same order, whole-array, so every result is the scalar one bit for
    bit, except that numpy's ``pow`` (the sRGB encoding of ``linear``, ``oklab`` and
    ``oklch``) may differ from the C library's by an ulp (see :func:`round_half_up_rows`
    for results rounded to whole channels).

    >>> blend_result_rows(np.array([[-60.0, 0.75, 0.75, 0.75]]), "hsv").tolist()
    [[255.0, 0.0, 255.0, 191.25]]
    """
    cols = rows.T  # (4, ...): each channel one (contiguous, for channel rows) array
    alpha = cols[3]
    div = alpha + (alpha == 0.0)  # alpha, or 1.0 where it is ±0 (x + 0.0 is x otherwise)
    coords = np.empty((3, *alpha.shape))
    hi = HUE_INDEX.get(space, -1)
    with np.errstate(over="ignore"):  # (a subnormal alpha: inf, as the scalar division)
        if hi < 0:
            np.divide(cols[:3], div, out=coords)
        else:  # (a hue is not premultiplied: wrapped, not divided)
            wrap_degrees(cols[hi], coords[hi])
            rest = slice(1, 3) if hi == 0 else slice(0, 2)
            np.divide(cols[rest], div, out=coords[rest])
    rgb = from_space_array(coords.T, space).T
    out = np.empty((4, *alpha.shape))
    np.maximum(rgb, 0.0, out=out[:3])
    np.maximum(alpha, 0.0, out=out[3])
    np.minimum(out, 1.0, out=out)  # clipped to [0, 1] (NaN stays NaN, as np.clip)
    out *= 255.0
    result: FloatArray = out.T
    return result


def wrap_degrees(x: FloatArray, out: FloatArray) -> None:
    """``out = x % 360.0`` (numpy's and Python's floored remainder, bit for bit) in fewer
    element operations: ``fmod`` is exact, and the floored remainder is it plus 360 where
    it is below 0 (the sum rounded alike); ``r + 0.0`` gives a zero remainder its +0.0.

    >>> out = np.empty(4); wrap_degrees(np.array([-90.0, 370.0, -0.0, -720.0]), out)
    >>> out.tolist()
    [270.0, 10.0, 0.0, 0.0]
    """
    np.fmod(x, 360.0, out=out)
    out += 360.0 * (out < 0.0)


def round_half_up_rows(rows: FloatArray, blended: FloatArray, space: str) -> FloatArray:
    """``floor(c + 0.5)`` of ``blended = blend_result_rows(rows, space)``, equal to rounding
    the scalar :func:`blend_result` of each row: a row with a channel within 1e-9 of a
    rounding boundary (where an ulp of ``pow`` could tip it) is blended again by the
    scalar function. Returns floats holding whole numbers, shape ``(m, 4)``."""
    shifted = blended + 0.5
    if space not in ("linear", "oklab", "oklch"):
        return np.floor(shifted, out=shifted)
    whole = np.floor(shifted)
    frac = np.subtract(shifted, whole, out=shifted)  # in [0, 1); near 0 or 1: a boundary
    frac -= 0.5
    near = np.abs(frac, out=frac) > 0.5 - 1e-9
    if near.any():
        for i in np.flatnonzero(near.any(axis=-1)).tolist():
            whole[i] = np.floor(np.array(blend_result(rows[i].tolist(), space)) + 0.5)
    return whole


def mix_scalar(a: Rgba, b: Rgba, t: float, space: str, hue: str) -> Rgba:
    """Blend two RGBA colours (0-255) at ``t`` in ``space``: pure Python, clipped RGBA out;
    ``blend_result((1 - t)·x + t·y)`` with ``x, y = blend_ends(a, b)``."""
    if t == 0.0:
        return a
    if t == 1.0:
        return b
    x, y = blend_ends(a, b, space, hue)
    s = 1.0 - t
    return blend_result(
        (s * x[0] + t * y[0], s * x[1] + t * y[1], s * x[2] + t * y[2], s * x[3] + t * y[3]),
        space,
    )


def mix_array(a: FloatArray, b: FloatArray, t: FloatArray, space: str, hue: str) -> FloatArray:
    """Array form of :func:`mix_scalar`: ``a``, ``b`` of shape ``(..., 4)`` and ``t`` of shape
    ``(...)``, already broadcast to one another; returns ``(..., 4)``."""
    hi = HUE_INDEX.get(space, -1)
    x = to_space_array(a[..., :3] / 255.0, space)
    y = to_space_array(b[..., :3] / 255.0, space)
    x, y = np.where(np.isnan(x), y, x), np.where(np.isnan(y), x, y)
    x, y = np.nan_to_num(x, nan=0.0), np.nan_to_num(y, nan=0.0)
    aa, ab = a[..., 3:] / 255.0, b[..., 3:] / 255.0
    tt = t[..., None]
    alpha = (1.0 - tt) * aa + tt * ab
    premul = np.ones(3, dtype=bool)
    if hi >= 0:
        premul[hi] = False
        x[..., hi], y[..., hi] = fix_hue_array(x[..., hi], y[..., hi], hue)
    wa, wb = np.where(premul, aa, 1.0), np.where(premul, ab, 1.0)
    out = (1.0 - tt) * (x * wa) + tt * (y * wb)  # (the order of blend_ends, then the lerp)
    res = blend_result_rows(np.concatenate([out, alpha], axis=-1), space)
    return np.where(tt == 0.0, a, np.where(tt == 1.0, b, res))
