"""Value kinds the motions accept, and the few linear operations they need (internal).

Every motion is linear in its state, so it needs only ``g + a·y + b·v``, differences, dot
products and lengths. Each is written once per kind of value:

- ``NUM``: ``int``/``float``/numpy scalar, held as a Python ``float`` (the scalar path: no
  numpy call on the way).
- ``SEQ``: a ``tuple`` or ``list`` of reals, held as a tuple of floats and handed back as the
  kind it came in as.
- ``ARR``: an ``ndarray``, held as float64 (the batch path: whole-array numpy). Points are
  rows: lengths are taken along the last axis, so ``n`` scalars are shape
  ``(n, 1)`` and a 1-D array is one vector. A 0-d array counts as a number.
- ``OBJ``: any other iterable of reals with ``+``, ``-`` and ``* float`` (``pygame.Vector2``),
  kept as is; its own operators do the work, so the type survives.

Coefficients multiply objects as ``obj * float(a)``: ``numpy.float64 * Vector2`` would turn
the vector into an ndarray.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

import numpy as np

from tweenlib._validate import finite_array, is_number, non_negative, positive, real, short

NUM, SEQ, ARR, OBJ = "num", "seq", "arr", "obj"

_INF = math.inf


def check_dt(dt: Any) -> float:
    """``dt`` as a float >= 0, or raise naming ``dt`` (negative, NaN and inf are refused)."""
    if type(dt) is float and 0.0 <= dt < _INF:  # the common case: no further checks
        return dt
    return non_negative("dt", dt)


def kind_of(name: str, value: Any) -> str:
    """The kind of ``value`` (``NUM``, ``SEQ``, ``ARR`` or ``OBJ``); TypeError if it has none."""
    if is_number(value) or (isinstance(value, np.ndarray) and value.ndim == 0):
        return NUM  # a 0-d array is a number (it comes back as a float)
    if isinstance(value, (tuple, list)):
        return SEQ
    if isinstance(value, np.ndarray):
        return ARR
    if isinstance(value, (str, bytes, bool)) or value is None:
        raise TypeError(f"{name} must be a number or a vector, got {value!r}")
    if not isinstance(value, Iterable):
        raise TypeError(
            f"{name} must be a number, tuple, list, ndarray or an iterable vector type with "
            f"+, - and * float, got {short(value)} ({type(value).__name__})"
        )
    return OBJ


def check(name: str, value: Any, kind: str | None = None, like: Any = None) -> Any:
    """``value`` validated (finite) and held in its kind's form; with ``kind``, it must fit.

    ``like`` is a held value of ``kind`` (a motion's state). A value fits it when it has its
    kind and size, and also: an array takes any numbers that broadcast to its shape (one
    point for every row), a tuple/list takes a vector object, and a vector object takes a
    tuple/list of its length (built with ``type(like)(*components)``).
    """
    k = kind_of(name, value)
    if kind is not None and (k != kind or kind == ARR):
        return _fit(name, value, k, kind, like)
    if k == NUM:
        return real(name, value.item() if isinstance(value, np.ndarray) else value)
    if k == SEQ:
        held = tuple(real(f"{name}[{i}]", c) for i, c in enumerate(value))
        if like is not None and len(held) != len(like):
            raise ValueError(f"{name} must have {len(like)} components, got {short(value)}")
        return held
    if k == ARR:
        return np.array(finite_array(name, value), dtype=np.float64)  # a copy: no aliasing
    return _check_object(name, value, like)


def _fit(name: str, value: Any, k: str, kind: str, like: Any) -> Any:
    """``value`` of kind ``k`` held as ``kind`` like ``like``, or raise naming ``name``."""
    if kind == ARR and like is not None:
        arr = finite_array(name, list(value) if k == OBJ else value)
        if arr.shape == like.shape:
            return np.array(arr)  # a copy: no aliasing
        try:
            return np.broadcast_to(arr, like.shape).copy()
        except ValueError:
            raise ValueError(
                f"{name} must have shape {like.shape} (or broadcast to it), got shape {arr.shape}"
            ) from None
    if kind == SEQ and k == OBJ:
        return check(name, tuple(value), SEQ, like)
    if kind == OBJ and k == SEQ and like is not None:
        held = check(name, value, SEQ, tuple(like))
        try:
            return type(like)(*held)
        except TypeError as exc:
            raise TypeError(f"{name}: cannot build a {type(like).__name__} from {held}") from exc
    raise TypeError(
        f"{name} must be the same kind of value as the motion's ({kind}), got "
        f"{short(value)} ({type(value).__name__})"
    )


def _check_object(name: str, value: Any, like: Any) -> Any:
    if like is not None and type(value) is not type(like):
        raise TypeError(f"{name} must be a {type(like).__name__}, got {type(value).__name__}")
    for i, c in enumerate(value):
        real(f"{name}[{i}]", c)
    try:
        probe = value * 1.0 - value + value
    except TypeError as exc:
        raise TypeError(
            f"{name} needs +, - and * float, got {short(value)} ({type(value).__name__})"
        ) from exc
    return probe  # a fresh object equal to value, so later in-place edits do not leak in


def export(kind: str, held: Any, as_list: bool) -> Any:
    """A held value in the form handed to the caller (a fresh object every time)."""
    if kind == NUM:
        return held
    if kind == SEQ:
        return list(held) if as_list else held
    if kind == ARR:
        return held.copy()
    return held * 1.0


def zero(kind: str, like: Any) -> Any:
    """The zero of ``like``'s kind and shape."""
    if kind == NUM:
        return 0.0
    if kind == SEQ:
        return (0.0,) * len(like)
    if kind == ARR:
        return np.zeros_like(like)
    return like * 0.0


def sub(kind: str, a: Any, b: Any) -> Any:
    """``a - b``."""
    if kind == SEQ:
        return tuple(p - q for p, q in zip(a, b, strict=True))
    return a - b


def comb(kind: str, a: Any, x: Any, b: Any, y: Any) -> Any:
    """``a·x + b·y`` for coefficients ``a``, ``b`` (floats; per-row arrays for ``ARR``)."""
    if kind in (NUM, ARR):
        return a * x + b * y
    if kind == SEQ:
        return tuple(a * p + b * q for p, q in zip(x, y, strict=True))
    return x * float(a) + y * float(b)


def scale(kind: str, a: Any, x: Any) -> Any:
    """``a·x``."""
    if kind == SEQ:
        return tuple(a * p for p in x)
    if kind == OBJ:
        return x * float(a)
    return a * x


def shift(kind: str, g: Any, a: Any, y: Any) -> Any:
    """``g + a·y``."""
    if kind == SEQ:
        return tuple(c + a * p for c, p in zip(g, y, strict=True))
    if kind == OBJ:
        return g + y * float(a)
    return g + a * y


def affine(kind: str, g: Any, a: Any, x: Any, b: Any, y: Any) -> Any:
    """``g + a·x + b·y``."""
    if kind in (NUM, ARR):
        return g + a * x + b * y
    if kind == SEQ:
        return tuple(c + a * p + b * q for c, p, q in zip(g, x, y, strict=True))
    return g + x * float(a) + y * float(b)


def dot(kind: str, a: Any, b: Any) -> Any:
    """``a·b`` (per row, shape ``(..., 1)``, for arrays)."""
    if kind == NUM:
        return a * b
    if kind == ARR:
        return np.sum(a * b, axis=-1, keepdims=True)
    return math.fsum(p * q for p, q in zip(a, b, strict=True))


def norm(kind: str, a: Any) -> Any:
    """Euclidean length of ``a`` as a whole (per row, shape ``(..., 1)``, for arrays)."""
    if kind == NUM:
        return abs(a)
    if kind == ARR:
        return np.sqrt(np.sum(a * a, axis=-1, keepdims=True))
    return math.hypot(*(float(c) for c in a))


def same(kind: str, a: Any, b: Any) -> Any:
    """Whether ``a`` equals ``b`` (per row, shape ``(..., 1)``, for arrays)."""
    if kind == ARR:
        return np.all(a == b, axis=-1, keepdims=True)
    if kind == OBJ:
        return all(p == q for p, q in zip(a, b, strict=True))
    return a == b


#: The largest finite float.
MAX = 1.7976931348623157e308


def time_scale(name: str, value: Any, numerator: float) -> float:
    """``value`` > 0 such that the rate ``numerator / value`` is a finite float (a time
    scale below that has no float rate: its exact formulas lose their meaning)."""
    x = positive(name, value)
    if numerator / x == _INF:
        raise ValueError(
            f"{name} must be at least {numerator / MAX!r} ({numerator} / {name} must be a "
            f"finite rate), got {value!r}"
        )
    return x


def finite(kind: str, value: Any) -> bool:
    """Whether every component of a held value is finite."""
    if kind == NUM:
        return bool(-_INF < value < _INF)
    if kind == ARR:
        return bool(np.isfinite(value).all())
    return all(-_INF < float(c) < _INF for c in value)


def refuse_overflow(dt: float, target: Any) -> ValueError:
    """The error of a step whose exact result lies past the float range."""
    return ValueError(
        f"the step of dt={dt!r} toward target={short(target)} would carry the value or its "
        f"velocity past the float range (±{MAX!r}); nothing was changed"
    )


def halve(kind: str, value: Any) -> Any:
    """``value / 2``, exact (the motions are linear: half the state steps to half the result)."""
    return scale(kind, 0.5, value)


def clamp(kind: str, value: Any) -> Any:
    """``value`` with each component clamped to ±MAX (a rate past the float range)."""
    if kind == NUM:
        return min(max(value, -MAX), MAX)
    if kind == ARR:
        out: Any = np.clip(value, -MAX, MAX)
        return out
    if kind == SEQ:
        return tuple(min(max(c, -MAX), MAX) for c in value)
    return type(value)(*(min(max(float(c), -MAX), MAX) for c in value))


def toward(kind: str, x: Any, g: Any) -> tuple[Any, float]:
    """``(u, n)``: the unit vector from ``x`` to ``g`` and the distance (inf past the float
    range), for one vector whose difference or length overflows: taken from the halves
    ``g/2 − x/2`` (always finite) scaled by their largest component, the textbook way to
    take a norm without overflow."""
    half = [0.5 * float(q) - 0.5 * float(p) for p, q in zip(x, g, strict=True)]
    top = max(abs(c) for c in half)
    if top == 0.0:
        return zero(kind, x), 0.0
    u = [c / top for c in half]
    n = math.hypot(*u)  # in [1, √dim]
    unit: Any = tuple(c / n for c in u)
    return (type(x)(*unit) if kind == OBJ else unit), 2.0 * top * n


def per_second(kind: str, dx: Any, dt: float) -> Any:
    """``dx / dt`` per component, clamped to ±MAX: a mean velocity past the float range
    (an overflowed ``dx``, a subnormal ``dt``) reads as the largest float."""
    if kind == NUM:
        return min(max(dx / dt, -MAX), MAX)
    if kind == ARR:
        with np.errstate(over="ignore"):
            out: Any = np.clip(dx / dt, -MAX, MAX)
        return out
    comps = tuple(min(max(float(c) / dt, -MAX), MAX) for c in dx)
    return comps if kind == SEQ else type(dx)(*comps)


def flow_step(
    kind: str, flow: tuple[float, float, float, float], x: Any, v: Any, g: Any
) -> tuple[Any, Any]:
    """A damped oscillator's linear flow ``(a11, a12, a21, a22)`` applied to the state:
    ``x' = g + a11·(x − g) + a12·v``, ``v' = a21·(x − g) + a22·v`` (SmoothDamp's and
    Spring's step, see ``_damped``). Where ``x − g`` or a product overflows, twice the step
    of the halved state: the flow is linear, so the scaling is exact (the same bits)."""
    a11, a12, a21, a22 = flow
    y = sub(kind, x, g)
    x1, v1 = affine(kind, g, a11, y, a12, v), comb(kind, a21, y, a22, v)
    if finite(kind, x1) and finite(kind, v1):
        return x1, v1
    hx, hv, hg = halve(kind, x), halve(kind, v), halve(kind, g)
    y = sub(kind, hx, hg)
    x1, v1 = affine(kind, hg, a11, y, a12, hv), comb(kind, a21, y, a22, hv)
    return scale(kind, 2.0, x1), scale(kind, 2.0, v1)


def kicked(kind: str, velocity: Any, impulse: Any, like: Any) -> Any:
    """``velocity + impulse`` with ``impulse`` checked like a velocity of ``like``'s kind
    and shape (an array takes one impulse for every row); a sum past the float range is
    refused, naming ``impulse``."""
    dv = check("impulse", impulse, kind, like)
    if kind == ARR:
        with np.errstate(over="ignore", invalid="ignore"):  # checked just below
            out = velocity + dv
    else:  # no numpy on the scalar path
        out = comb(kind, 1.0, velocity, 1.0, dv)  # 1·v + 1·dv: exactly v + dv
    if not finite(kind, out):
        raise ValueError(
            f"kick(impulse={short(impulse)}) would carry the velocity past the float range "
            f"(±{MAX!r}); nothing was changed"
        )
    return out


def no_target(owner: str, ways: str) -> TypeError:
    """The error of ``update(dt)`` on a motion that was never given a target."""
    return TypeError(
        f"update(dt) needs a target: this {owner} was never given one (pass update(dt, "
        f"target){ways}), got target=None"
    )
