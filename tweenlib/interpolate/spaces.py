"""Colour-space conversions from sRGB on 0-1 (internal; the public API is ``color``).

Every conversion exists twice, side by side: a scalar function on three Python floats (pure
Python, no numpy call, for one colour per frame) and an ``*_array`` function on an array of
shape ``(..., 3)`` (whole-array numpy, for many colours). They agree to ~1e-15.

A hue (or an HSV saturation) that the colour does not have is returned as NaN, the "missing"
component of CSS Color 4 §4.4: greys, white and black have no hue, and black has no
saturation either. Converting back treats NaN as 0.

Sources of the formulas:

* sRGB transfer function: IEC 61966-2-1:1999 (the piecewise curve with 12.92 and 2.4),
  extended to negative values by symmetry as CSS Color 4 §10.2 does.
* HSV: A. R. Smith, "Color gamut transform pairs", SIGGRAPH 1978; the branch-free inverse
  ``f(n) = v - v·s·max(0, min(k, 4 - k, 1))`` with ``k = (n + h/60) mod 6``.
* OKLab: B. Ottosson, "A perceptual color space for image processing" (2020,
  https://bottosson.github.io/posts/oklab/): ``lms = M1 · rgb_linear``,
  ``Lab = M2 · cbrt(lms)``. The published 10-digit matrices map white to ``b ≈ 4e-8`` and
  ``L ≈ 1 - 7e-9``; here each row is corrected in its 9th-10th digit so that white is exactly
  ``L = 1, a = b = 0`` (the rows of M1 sum to 1, those of M2 to 1, 0, 0), as CSS Color 4's
  recomputed matrices also ensure. Greys then have no chroma, so dropping their undefined
  hue is lossless. The inverses are computed here from M1 and M2, so a round trip is exact
  to rounding.
* OKLCh: the polar form of OKLab, ``C = hypot(a, b)``, ``h = atan2(b, a)`` in degrees.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from tweenlib.typing import FloatArray

__all__ = [
    "HUE_INDEX",
    "SPACES",
    "from_space_array",
    "from_space_scalar",
    "to_space_array",
    "to_space_scalar",
]

#: The interpolation spaces, in the order the docs list them.
SPACES = ("hsv", "rgb", "linear", "oklab", "oklch")

#: Which coordinate of a space is a hue in degrees (spaces not listed have none).
HUE_INDEX = {"hsv": 0, "oklch": 2}

#: HSV saturation below which a colour counts as grey (no hue). 0-255 input never gets close:
#: its smallest non-zero saturation is 1/255.
HSV_ACHROMATIC = 1e-9

#: OKLCh chroma below which a colour counts as grey. Exact greys land near 1e-10 because the
#: published M1 rows sum to 1 only to 10 digits; the least saturated 0-255 colour is ~2e-3.
OKLCH_ACHROMATIC = 1e-6

Triple = tuple[float, float, float]
Matrix = tuple[Triple, Triple, Triple]

# Ottosson (2020): linear sRGB -> LMS (M1) and cube-rooted LMS -> OKLab (M2).
M1: Matrix = (
    (0.4122214708, 0.5363325363, 0.0514459929),
    (0.2119034982, 0.6806995451, 0.1073969566),
    (0.0883024619, 0.2817188376, 0.6299787005),
)
M2: Matrix = (
    (0.2104542553, 0.7936177850, -0.0040720468),
    (1.9779984951, -2.4285922050, 0.4505937099),
    (0.0259040371, 0.7827717662, -0.8086757660),
)


def _row_sums_to(row: Triple, total: float) -> Triple:
    """The row shifted (sum 0) or scaled (sum 1) by its tiny error so it sums to ``total``."""
    s = row[0] + row[1] + row[2]
    if total == 0.0:
        return (row[0] - s / 3.0, row[1] - s / 3.0, row[2] - s / 3.0)
    return (row[0] / s, row[1] / s, row[2] / s)


# White point fix (see the module docstring): white -> LMS (1, 1, 1) -> Lab (1, 0, 0).
M1 = (_row_sums_to(M1[0], 1.0), _row_sums_to(M1[1], 1.0), _row_sums_to(M1[2], 1.0))
M2 = (_row_sums_to(M2[0], 1.0), _row_sums_to(M2[1], 0.0), _row_sums_to(M2[2], 0.0))


def _inverse(m: Matrix) -> Matrix:
    """Inverse of a 3×3 matrix by cofactors (pure Python, so the scalar path can use it)."""
    (a, b, c), (d, e, f), (g, h, i) = m
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    return (
        ((e * i - f * h) / det, (c * h - b * i) / det, (b * f - c * e) / det),
        ((f * g - d * i) / det, (a * i - c * g) / det, (c * d - a * f) / det),
        ((d * h - e * g) / det, (b * g - a * h) / det, (a * e - b * d) / det),
    )


M1_INV = _inverse(M1)
M2_INV = _inverse(M2)
_M1, _M2 = np.array(M1), np.array(M2)
_M1_INV, _M2_INV = np.array(M1_INV), np.array(M2_INV)


def _mul(m: Matrix, x: float, y: float, z: float) -> Triple:
    return (
        m[0][0] * x + m[0][1] * y + m[0][2] * z,
        m[1][0] * x + m[1][1] * y + m[1][2] * z,
        m[2][0] * x + m[2][1] * y + m[2][2] * z,
    )


def _cbrt(x: float) -> float:
    # math.cbrt is Python 3.11+; the real cube root keeps the sign (out-of-gamut LMS < 0).
    return math.copysign(abs(x) ** (1.0 / 3.0), x)


# --- sRGB transfer (IEC 61966-2-1) ------------------------------------------------------


def decode(c: float) -> float:
    """sRGB-encoded channel (0-1) -> linear light: ``c/12.92`` or ``((c+0.055)/1.055)^2.4``."""
    a = abs(c)
    lin = a / 12.92 if a <= 0.04045 else ((a + 0.055) / 1.055) ** 2.4
    return math.copysign(lin, c)


def encode(c: float) -> float:
    """Linear light -> sRGB-encoded: ``12.92·c`` or ``1.055·c^(1/2.4) - 0.055``."""
    a = abs(c)
    enc = 12.92 * a if a <= 0.0031308 else 1.055 * a ** (1.0 / 2.4) - 0.055
    return math.copysign(enc, c)


def decode_array(c: FloatArray) -> FloatArray:
    """Array form of :func:`decode`."""
    a = np.abs(c)
    lin = np.where(a <= 0.04045, a / 12.92, ((a + 0.055) / 1.055) ** 2.4)
    return np.copysign(lin, c)


def encode_array(c: FloatArray) -> FloatArray:
    """Array form of :func:`encode` (in place on its temporaries: it runs every frame)."""
    a = np.abs(c)
    enc = np.power(a, 1.0 / 2.4)
    enc *= 1.055
    enc -= 0.055
    low = a <= 0.0031308
    if low.any():
        np.multiply(a, 12.92, out=enc, where=low)
    return np.copysign(enc, c, out=enc)


# --- HSV (Smith 1978) -------------------------------------------------------------------


def rgb_to_hsv(r: float, g: float, b: float) -> Triple:
    """sRGB (0-1) -> ``(h°, s, v)``; h is NaN for greys, h and s are NaN for black."""
    v = max(r, g, b)
    c = v - min(r, g, b)
    if v <= 0.0:
        return (math.nan, math.nan, 0.0)
    s = c / v
    if s < HSV_ACHROMATIC:
        return (math.nan, s, v)
    if v == r:
        h = ((g - b) / c) % 6.0
    elif v == g:
        h = (b - r) / c + 2.0
    else:
        h = (r - g) / c + 4.0
    return (60.0 * h, s, v)


def _ramp(k: float) -> float:
    """``max(0, min(k, 4 - k, 1))`` for ``k`` in [0, 6), without the builtin calls."""
    return k if k < 1.0 else 1.0 if k <= 3.0 else 4.0 - k if k < 4.0 else 0.0


def hsv_to_rgb(h: float, s: float, v: float) -> Triple:
    """``(h°, s, v)`` -> sRGB (0-1) by ``f(n) = v - v·s·max(0, min(k, 4-k, 1))``."""
    h = 0.0 if h != h else h / 60.0  # NaN hue: a grey, any hue gives the same colour
    vs = 0.0 if s != s else v * s
    return (
        v - vs * _ramp((5.0 + h) % 6.0),
        v - vs * _ramp((3.0 + h) % 6.0),
        v - vs * _ramp((1.0 + h) % 6.0),
    )


def rgb_to_hsv_array(rgb: FloatArray) -> FloatArray:
    """Array form of :func:`rgb_to_hsv` on ``(..., 3)``."""
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    v = np.maximum(np.maximum(r, g), b)  # ~8x faster than .max(axis=-1) on a short axis
    c = v - np.minimum(np.minimum(r, g), b)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(v > 0.0, c / v, np.nan)
        h = np.where(
            v == r,
            ((g - b) / c) % 6.0,
            np.where(v == g, (b - r) / c + 2.0, (r - g) / c + 4.0),
        )
    h = np.where(s < HSV_ACHROMATIC, np.nan, 60.0 * h)  # NaN s (black) compares False...
    h = np.where(np.isnan(s), np.nan, h)  # ...so black loses its hue here
    return np.stack([h, s, v], axis=-1)


def hsv_to_rgb_array(hsv: FloatArray) -> FloatArray:
    """Array form of :func:`hsv_to_rgb` on ``(..., 3)``: its operations, in place on one
    ``(3, ...)`` array of the three channels (``.T``: the channels are contiguous when
    ``hsv`` is a view of channel rows, as the Tweener's batch path gives it); the result
    is a ``(..., 3)`` view of that array."""
    c = hsv.T
    hue, sat, v = c[0], c[1], c[2]
    h = hue / 60.0
    vs = v * sat
    lo, hi = (float(h.min()), float(h.max())) if h.size else (0.0, 0.0)
    if lo != lo:  # a missing (NaN) hue, as in the scalar form: any hue, say 0 (inf stays)
        h = np.where(hue == hue, hue, 0.0) / 60.0
        lo, hi = float(h.min()), float(h.max())
    if vs.size and math.isnan(vs.sum()):  # (a reduction: NaN if any is) missing saturation
        vs = np.where(sat == sat, vs, 0.0)
    k = _SECTOR_SHIFTS.reshape((3,) + (1,) * h.ndim) + h
    if 1.0 + lo >= 0.0 and 5.0 + hi < 12.0:
        # every k in [0, 12) (the least and largest k, as the sums are monotonic): one turn
        # at most, and k − 6 is exact there, = k % 6.0 bit for bit (k − 0.0 is k)
        turn = np.greater_equal(k, 6.0, out=np.empty_like(k))  # 0.0 / 1.0
        turn *= 6.0
        k -= turn
    else:
        k %= 6.0
    ramp = np.subtract(4.0, k)  # max(0, min(k, 4 − k, 1)), the scalar _ramp
    np.minimum(k, ramp, out=ramp)
    np.minimum(ramp, 1.0, out=ramp)
    np.maximum(ramp, 0.0, out=ramp)
    ramp *= vs
    rgb: FloatArray = np.subtract(v, ramp, out=ramp).T  # v − v·s·ramp
    return rgb


#: ``n`` of the HSV-to-RGB formula ``f(n)``, for red, green and blue.
_SECTOR_SHIFTS = np.array([5.0, 3.0, 1.0])


# --- OKLab / OKLCh (Ottosson 2020) ------------------------------------------------------


def linear_to_oklab(r: float, g: float, b: float) -> Triple:
    """Linear sRGB -> OKLab ``(L, a, b)``: ``M2 · cbrt(M1 · rgb)``."""
    l, m, s = _mul(M1, r, g, b)
    return _mul(M2, _cbrt(l), _cbrt(m), _cbrt(s))


def oklab_to_linear(L: float, a: float, b: float) -> Triple:
    """OKLab -> linear sRGB: ``M1⁻¹ · (M2⁻¹ · Lab)³``."""
    l, m, s = _mul(M2_INV, L, a, b)
    return _mul(M1_INV, l * l * l, m * m * m, s * s * s)


def oklab_to_oklch(L: float, a: float, b: float) -> Triple:
    """OKLab -> ``(L, C, h°)``; h is NaN when ``C < OKLCH_ACHROMATIC``."""
    C = math.hypot(a, b)
    if C < OKLCH_ACHROMATIC:
        return (L, C, math.nan)
    return (L, C, math.degrees(math.atan2(b, a)) % 360.0)


def oklch_to_oklab(L: float, C: float, h: float) -> Triple:
    """``(L, C, h°)`` -> OKLab; a NaN hue means a grey (a = b = 0)."""
    if h != h:
        return (L, 0.0, 0.0)
    rad = math.radians(h)
    return (L, C * math.cos(rad), C * math.sin(rad))


def linear_to_oklab_array(rgb: FloatArray) -> FloatArray:
    """Array form of :func:`linear_to_oklab` on ``(..., 3)``."""
    lms: FloatArray = np.cbrt(rgb @ _M1.T)
    lab: FloatArray = lms @ _M2.T
    return lab


def oklab_to_linear_array(lab: FloatArray) -> FloatArray:
    """Array form of :func:`oklab_to_linear` on ``(..., 3)``: two matrix products, on the
    channels as rows when they are contiguous so (the Tweener's columns), else on the colours
    as rows (as a matrix product reads them fastest); a product may sum in another
    order than the scalar form, so a result may differ from it in the last bit (rounded
    colours are settled by :func:`~tweenlib.interpolate.colormix.round_half_up_rows`)."""
    c = lab.T
    if not c.flags.c_contiguous:  # colours as rows (a matrix product copies strided input)
        lms = lab @ _M2_INV.T
        cube = lms * lms  # (l·l)·l, as the scalar form
        cube *= lms
        out: FloatArray = cube @ _M1_INV.T
        return out
    lms = _M2_INV @ c.reshape(3, -1)
    cube = lms * lms
    cube *= lms
    rgb: FloatArray = (_M1_INV @ cube).reshape(c.shape).T
    return rgb


def oklab_to_oklch_array(lab: FloatArray) -> FloatArray:
    """Array form of :func:`oklab_to_oklch` on ``(..., 3)``."""
    C = np.hypot(lab[..., 1], lab[..., 2])
    h = np.degrees(np.arctan2(lab[..., 2], lab[..., 1])) % 360.0
    h = np.where(C < OKLCH_ACHROMATIC, np.nan, h)
    return np.stack([lab[..., 0], C, h], axis=-1)


def oklch_to_oklab_array(lch: FloatArray) -> FloatArray:
    """Array form of :func:`oklch_to_oklab` on ``(..., 3)``."""
    missing = np.isnan(lch[..., 2])
    rad = np.radians(np.nan_to_num(lch[..., 2], nan=0.0))
    C = np.where(missing, 0.0, lch[..., 1])
    return np.stack([lch[..., 0], C * np.cos(rad), C * np.sin(rad)], axis=-1)


# --- dispatch by space name -------------------------------------------------------------


def to_space_scalar(r: float, g: float, b: float, space: str) -> Triple:
    """sRGB (0-1) -> coordinates of ``space`` (one of :data:`SPACES`)."""
    if space == "hsv":
        return rgb_to_hsv(r, g, b)
    if space == "rgb":
        return (r, g, b)
    lin = (decode(r), decode(g), decode(b))
    if space == "linear":
        return lin
    lab = linear_to_oklab(*lin)
    return lab if space == "oklab" else oklab_to_oklch(*lab)


def from_space_scalar(x: float, y: float, z: float, space: str) -> Triple:
    """Coordinates of ``space`` -> sRGB (0-1), not clipped."""
    if space == "hsv":
        return hsv_to_rgb(x, y, z)
    if space == "rgb":
        return (x, y, z)
    if space == "oklch":
        x, y, z = oklch_to_oklab(x, y, z)
    if space in ("oklab", "oklch"):
        x, y, z = oklab_to_linear(x, y, z)
    return (encode(x), encode(y), encode(z))


_TO_ARRAY: dict[str, Callable[[FloatArray], FloatArray]] = {
    "hsv": rgb_to_hsv_array,
    "rgb": lambda rgb: rgb.copy(),
    "linear": decode_array,
    "oklab": lambda rgb: linear_to_oklab_array(decode_array(rgb)),
    "oklch": lambda rgb: oklab_to_oklch_array(linear_to_oklab_array(decode_array(rgb))),
}
_FROM_ARRAY: dict[str, Callable[[FloatArray], FloatArray]] = {
    "hsv": hsv_to_rgb_array,
    "rgb": lambda c: c.copy(),
    "linear": encode_array,
    "oklab": lambda c: encode_array(oklab_to_linear_array(c)),
    "oklch": lambda c: encode_array(oklab_to_linear_array(oklch_to_oklab_array(c))),
}


def to_space_array(rgb: FloatArray, space: str) -> FloatArray:
    """sRGB (0-1) ``(..., 3)`` -> coordinates of ``space``, same shape."""
    return _TO_ARRAY[space](rgb)


def from_space_array(coords: FloatArray, space: str) -> FloatArray:
    """Coordinates of ``space`` ``(..., 3)`` -> sRGB (0-1), not clipped."""
    return _FROM_ARRAY[space](coords)
