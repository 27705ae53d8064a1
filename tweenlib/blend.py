"""Blending: the knob maths (``lerp``, ``inverse_lerp``, ``remap``, ``blend``).

``lerp(a, b, t) = (1 - t) * a + t * b`` — "s of A and t of B" with ``s = 1 - t``. Written in
this form (not ``a + t * (b - a)``) because it is exact at both ends: at ``t = 0`` it gives
``a`` and at ``t = 1`` it gives ``b`` to the last bit.

Values may be numbers, tuples or lists (component-wise, the same kind back), numpy arrays
(ordinary numpy broadcasting: to blend two points at ``m`` knob values use ``t[:, None]``),
or any object with ``+`` and scalar ``*`` such as ``pygame.Vector2``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, TypeVar, overload

import numpy as np
import numpy.typing as npt

from tweenlib._validate import finite_array, is_number, knob, real
from tweenlib.typing import FloatArray

V = TypeVar("V")

__all__ = ["blend", "clamp", "inverse_lerp", "lerp", "remap"]


def _check_scalar(name: str, v: float) -> None:
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {v!r}")


@overload
def lerp(a: float, b: float, t: float) -> float: ...
@overload
def lerp(a: V, b: V, t: Any) -> V: ...
def lerp(a: Any, b: Any, t: Any) -> Any:
    """Linear blend ``(1 - t) * a + t * b``; exact at ``t = 0`` and ``t = 1``, extrapolates.

    >>> lerp(0, 10, 0.25)
    2.5
    >>> lerp((0, 0), (10, 20), 0.5)
    (5.0, 10.0)
    >>> lerp(1.0, 3.0, 1.5)
    4.0
    """
    t = knob(t)
    if isinstance(t, np.ndarray):
        return _lerp_array(a, b, t)
    if is_number(a) and is_number(b):
        fa, fb = float(a), float(b)
        _check_scalar("a", fa)
        _check_scalar("b", fb)
        return (1.0 - t) * fa + t * fb
    if isinstance(a, (tuple, list)):
        return _lerp_sequence(a, b, t)
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return _lerp_array(a, b, t)
    if isinstance(a, str) or isinstance(b, str):
        raise TypeError(f"lerp cannot blend strings, got a={a!r}, b={b!r}")
    try:
        return (1.0 - t) * a + t * b
    except TypeError as exc:
        raise TypeError(
            f"lerp needs values with + and scalar *, got a={a!r} ({type(a).__name__}), "
            f"b={b!r} ({type(b).__name__})"
        ) from exc


def _lerp_sequence(a: Sequence[Any], b: Any, t: float) -> Any:
    if not isinstance(b, (tuple, list)) or len(a) != len(b):
        blen = len(b) if isinstance(b, (tuple, list)) else type(b).__name__
        raise ValueError(
            f"lerp needs a and b of one length, got len(a)={len(a)} and len(b)={blen}"
        )
    s = 1.0 - t
    out = []
    for i, (x, y) in enumerate(zip(a, b, strict=True)):
        if not (is_number(x) and is_number(y)):
            out.append(lerp(x, y, t))  # nested sequences blend component-wise too
            continue
        fx, fy = float(x), float(y)
        _check_scalar(f"a[{i}]", fx)
        _check_scalar(f"b[{i}]", fy)
        out.append(s * fx + t * fy)
    return tuple(out) if isinstance(a, tuple) else out


def _lerp_array(a: Any, b: Any, t: Any) -> Any:
    fa = finite_array("a", a)
    fb = finite_array("b", b)
    if fa.shape != fb.shape:
        try:
            np.broadcast_shapes(fa.shape, fb.shape)
        except ValueError:
            raise ValueError(
                f"lerp needs a and b of compatible shapes, got {fa.shape} and {fb.shape}"
            ) from None
    return (1.0 - t) * fa + t * fb


@overload
def inverse_lerp(a: float, b: float, v: float) -> float: ...
@overload
def inverse_lerp(a: npt.ArrayLike, b: npt.ArrayLike, v: npt.ArrayLike) -> FloatArray: ...
def inverse_lerp(a: Any, b: Any, v: Any) -> Any:
    """The knob ``t`` at which ``lerp(a, b, t) == v``: ``(v - a) / (b - a)``.

    Not clamped: values outside ``[a, b]`` give ``t`` outside ``[0, 1]``.

    >>> inverse_lerp(10, 20, 15)
    0.5
    >>> inverse_lerp(10, 20, 25)
    1.5
    """
    if is_number(a) and is_number(b) and is_number(v):
        fa, fb, fv = real("a", a), real("b", b), real("v", v)
        if fa == fb:
            raise ValueError(f"inverse_lerp needs a != b, got a={a!r}, b={b!r}")
        return (fv - fa) / (fb - fa)
    arr_a, arr_b, arr_v = finite_array("a", a), finite_array("b", b), finite_array("v", v)
    span = arr_b - arr_a
    if np.any(span == 0):
        raise ValueError(f"inverse_lerp needs a != b everywhere, got a={a!r}, b={b!r}")
    return (arr_v - arr_a) / span


@overload
def remap(v: float, in_a: float, in_b: float, out_a: float, out_b: float) -> float: ...
@overload
def remap(v: float, in_a: float, in_b: float, out_a: V, out_b: V) -> V: ...
@overload
def remap(
    v: npt.NDArray[Any],
    in_a: npt.ArrayLike,
    in_b: npt.ArrayLike,
    out_a: npt.ArrayLike,
    out_b: npt.ArrayLike,
) -> FloatArray: ...
def remap(v: Any, in_a: Any, in_b: Any, out_a: Any, out_b: Any) -> Any:
    """Map ``v`` from the range ``[in_a, in_b]`` onto ``[out_a, out_b]`` (not clamped).

    ``remap(v, ...) = lerp(out_a, out_b, inverse_lerp(in_a, in_b, v))``.

    >>> remap(5, 0, 10, 100, 200)
    150.0
    """
    return lerp(out_a, out_b, inverse_lerp(in_a, in_b, v))


def clamp(v: float, lo: float = 0.0, hi: float = 1.0) -> float:
    """``v`` limited to ``[lo, hi]``.

    >>> clamp(1.5)
    1.0
    """
    fv, flo, fhi = real("v", v), real("lo", lo), real("hi", hi)
    if flo > fhi:
        raise ValueError(f"clamp needs lo <= hi, got lo={lo!r}, hi={hi!r}")
    return flo if fv < flo else fhi if fv > fhi else fv


#: How far the weights of :func:`blend` may sum from 1.
WEIGHT_TOLERANCE = 1e-9


@overload
def blend(values: Sequence[float], weights: Sequence[float]) -> float: ...
@overload
def blend(values: Sequence[V], weights: Sequence[float]) -> V: ...
def blend(values: Sequence[Any], weights: Sequence[float]) -> Any:
    """Weighted blend ``Σ wᵢ·vᵢ`` of N values; the weights must sum to 1 (within 1e-9).

    ``lerp``'s ``s*A + t*B`` for any number of values. Values are numbers, equal-length
    tuples/lists (the kind of the first back), arrays, or objects with ``+`` and scalar ``*``.

    >>> blend([0.0, 10.0, 20.0], [0.25, 0.5, 0.25])
    10.0
    >>> blend([(0, 0), (4, 8)], [0.5, 0.5])
    (2.0, 4.0)
    """
    vals = list(values)
    ws = [real(f"weights[{i}]", w) for i, w in enumerate(weights)]
    if not vals:
        raise ValueError("blend needs at least one value, got values=[]")
    if len(ws) != len(vals):
        raise ValueError(
            f"blend needs one weight per value, got {len(vals)} values and {len(ws)} weights"
        )
    total = math.fsum(ws)
    if abs(total - 1.0) > WEIGHT_TOLERANCE:
        raise ValueError(f"blend weights must sum to 1, got weights={ws!r} summing to {total!r}")
    first = vals[0]
    if all(is_number(v) for v in vals):
        return math.fsum(
            w * real(f"values[{i}]", v) for i, (w, v) in enumerate(zip(ws, vals, strict=True))
        )
    if isinstance(first, (tuple, list)):
        n = len(first)
        for i, v in enumerate(vals):
            if not isinstance(v, (tuple, list)) or len(v) != n:
                got = len(v) if isinstance(v, (tuple, list)) else type(v).__name__
                raise ValueError(
                    f"blend needs values of one length, got len(values[0])={n} "
                    f"and len(values[{i}])={got}"
                )
        comps = [blend([v[k] for v in vals], ws) for k in range(n)]
        return tuple(comps) if isinstance(first, tuple) else comps
    if any(isinstance(v, np.ndarray) for v in vals):
        arrs = [finite_array(f"values[{i}]", v) for i, v in enumerate(vals)]
        shapes = {a.shape for a in arrs}
        if len(shapes) > 1:
            raise ValueError(f"blend needs values of one shape, got shapes {sorted(shapes)}")
        return np.tensordot(np.asarray(ws), np.stack(arrs), axes=1)
    acc = ws[0] * first
    for w, v in zip(ws[1:], vals[1:], strict=True):
        acc = acc + w * v
    return acc
