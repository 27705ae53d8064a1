"""Unit-quaternion algebra for :mod:`tweenlib.curves.quaternion` (internal, pure).

Quaternions are ``(w, x, y, z)`` tuples (scalar first) or ``(m, 4)`` rows. Hamilton product,
conjugate, ``log``/``exp`` of unit quaternions (``log(cos θ + v sin θ) = θ v``), the great
arc between two quaternions with their signs as given (Shoemake's slerp formula without the
short-way flip), and rotation angles: the chord form ``4 asin(|a − b|/2)`` (short way) and
its Richardson extrapolation along a short arc through a midpoint.

>>> mul((0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0))   # i j = k
(0.0, 0.0, 0.0, 1.0)
"""

from __future__ import annotations

import math

import numpy as np

from tweenlib.interpolate.rotation import DOT_NLERP
from tweenlib.typing import FloatArray

__all__ = [
    "arc",
    "arc_rows",
    "chord_angle",
    "chord_angle_scalar",
    "conj",
    "dot",
    "exp",
    "log",
    "mul",
    "neg",
    "richardson",
    "richardson_scalar",
]

Quat = tuple[float, float, float, float]


def mul(a: Quat, b: Quat) -> Quat:
    """Hamilton product ``a b``."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def dot(a: Quat, b: Quat) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]


def neg(q: Quat) -> Quat:
    return (-q[0], -q[1], -q[2], -q[3])


def conj(q: Quat) -> Quat:
    return (q[0], -q[1], -q[2], -q[3])


def log(q: Quat) -> tuple[float, float, float]:
    """``θ v`` for the unit ``q = cos θ + v sin θ`` (θ in [0, π])."""
    s = math.sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    if s == 0.0:
        return (0.0, 0.0, 0.0)
    k = math.atan2(s, q[0]) / s
    return (k * q[1], k * q[2], k * q[3])


def exp(v: tuple[float, float, float]) -> Quat:
    th = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    if th == 0.0:
        return (1.0, 0.0, 0.0, 0.0)
    k = math.sin(th) / th
    return (math.cos(th), k * v[0], k * v[1], k * v[2])


def arc(p: Quat, q: Quat, t: float) -> Quat:
    """The great arc from ``p`` to ``q`` as given (no short-way flip), at ``t``.

    Inside the pyramid the short-way flip of :func:`slerp` would jump where two blended
    points cross 90° apart on S³; the keys are hemisphere-aligned already."""
    d = max(-1.0, min(1.0, dot(p, q)))
    if d > DOT_NLERP:  # nearly equal: the lerp, normalised (as slerp does)
        w0, w1 = 1.0 - t, t
    else:
        th = math.acos(d)
        sn = math.sin(th)
        w0, w1 = math.sin((1.0 - t) * th) / sn, math.sin(t * th) / sn
    v = (
        w0 * p[0] + w1 * q[0],
        w0 * p[1] + w1 * q[1],
        w0 * p[2] + w1 * q[2],
        w0 * p[3] + w1 * q[3],
    )
    n = math.sqrt(dot(v, v))
    return (v[0] / n, v[1] / n, v[2] / n, v[3] / n)


def arc_rows(p: FloatArray, q: FloatArray, t: FloatArray) -> FloatArray:
    """:func:`arc` on rows ``(m, 4)`` with ``t`` ``(m,)``, the same operations."""
    d = np.clip(np.einsum("md,md->m", p, q), -1.0, 1.0)
    near = d > DOT_NLERP
    th = np.arccos(d)
    sn = np.where(near, 1.0, np.sin(th))
    w0 = np.where(near, 1.0 - t, np.sin((1.0 - t) * th) / sn)
    w1 = np.where(near, t, np.sin(t * th) / sn)
    v = w0[:, None] * p + w1[:, None] * q
    out: FloatArray = v / np.sqrt(np.einsum("md,md->m", v, v))[:, None]
    return out


def chord_angle(a: FloatArray, b: FloatArray) -> FloatArray:
    """Rotation angle between rows of unit quaternions: ``4 asin(|a ∓ b|/2)`` (short way)."""
    sign = np.where(np.einsum("nd,nd->n", a, b) < 0.0, -1.0, 1.0)
    d = a - sign[:, None] * b
    out: FloatArray = 4.0 * np.arcsin(np.minimum(np.sqrt(np.einsum("nd,nd->n", d, d)) / 2, 1.0))
    return out


def chord_angle_scalar(a: Quat, b: Quat) -> float:
    sign = -1.0 if dot(a, b) < 0.0 else 1.0
    d = math.sqrt(sum((x - sign * y) ** 2 for x, y in zip(a, b, strict=True)))
    return 4.0 * math.asin(min(d / 2.0, 1.0))


def richardson(a: FloatArray, m: FloatArray, b: FloatArray) -> FloatArray:
    """Angle along a short arc a → m → b (m half way): ``(4 (A_am + A_mb) − A_ab) / 3``."""
    out: FloatArray = (4.0 * (chord_angle(a, m) + chord_angle(m, b)) - chord_angle(a, b)) / 3
    return out


def richardson_scalar(a: Quat, m: Quat, b: Quat) -> float:
    return (
        4.0 * (chord_angle_scalar(a, m) + chord_angle_scalar(m, b)) - chord_angle_scalar(a, b)
    ) / 3
