"""Per-type interpolation: ``interpolate(a, b, t)`` dispatches on ``type(a)`` through a registry.

Built in: numbers (float result), tuples and lists (component-wise, the same kind back),
numpy arrays, and, once the program has imported pygame, ``pygame.Vector2``, ``Vector3`` and
``Color`` (registered by :mod:`tweenlib.pygame_glue`, imported lazily on the first miss so that
this module never imports pygame itself).

Lookup walks ``type(a).__mro__``, so a subclass uses its nearest registered base. A tween
resolves the function once with :func:`interpolator_for` and calls it every frame.

Batch path: ``t`` may be an ndarray. Values then keep their components on the last axis and
``t`` broadcasts against the rest: numbers give ``t.shape``, a tuple or vector of ``n``
components gives ``t.shape + (n,)``, an array of shape ``(N, n)`` with ``t`` of shape ``(N,)``
gives ``(N, n)`` (one ``t`` per row).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any, TypeVar, overload

import numpy as np
import numpy.typing as npt

from tweenlib._glue import load_pygame_glue
from tweenlib._validate import finite_array, knob, number
from tweenlib.blend import lerp
from tweenlib.typing import FloatArray, Interpolator

T = TypeVar("T")
#: A tuple or list: ``lerp_sequence`` gives the kind of ``a`` back.
SequenceT = TypeVar("SequenceT", tuple[Any, ...], list[Any])

__all__ = [
    "interpolate",
    "interpolator_for",
    "register_interpolator",
    "registered_types",
    "unregister_interpolator",
]

_REGISTRY: dict[type, Interpolator[Any]] = {}
#: The types refused out of the box, with why (registering one lifts its refusal).
_BUILT_IN_REFUSALS: dict[type, str] = {
    bool: "bool is not a quantity to blend",
    str: "strings do not blend; for hex colours use lerp_color",
    bytes: "bytes do not blend",
}
_REFUSED: dict[type, str] = dict(_BUILT_IN_REFUSALS)
#: type -> interpolator, filled by lookups so that ``interpolate`` skips the MRO walk.
_RESOLVED: dict[type, Interpolator[Any]] = {}
_isfinite = math.isfinite


def register_interpolator(type_: type, fn: Callable[[Any, Any, Any], Any]) -> None:
    """Use ``fn(a, b, t)`` to interpolate values whose type is, or derives from, ``type_``.

    Replaces any interpolator already registered for exactly ``type_``.

    >>> class Level(int): ...
    >>> register_interpolator(Level, lambda a, b, t: Level(round((1 - t) * a + t * b)))
    >>> interpolate(Level(1), Level(4), 0.75)
    3
    """
    if not isinstance(type_, type):
        raise TypeError(f"type_ must be a class, got {type_!r} ({type(type_).__name__})")
    if not callable(fn):
        raise TypeError(f"fn must be callable as fn(a, b, t), got {fn!r}")
    _REGISTRY[type_] = fn
    _REFUSED.pop(type_, None)
    _RESOLVED.clear()  # a new entry may change what any subclass resolves to


def unregister_interpolator(type_: type) -> None:
    """Remove the interpolator registered for exactly ``type_`` (a plug-in unloaded, a
    test's own type): values of ``type_`` then use their nearest registered base, and a
    type refused out of the box (``bool``, ``str``, ``bytes``) is refused again.

    >>> class Level(int): ...
    >>> register_interpolator(Level, lambda a, b, t: Level(round((1 - t) * a + t * b)))
    >>> unregister_interpolator(Level)
    >>> interpolate(Level(1), Level(4), 0.75)  # as an int again
    3.25
    """
    if not isinstance(type_, type):
        raise TypeError(f"type_ must be a class, got {type_!r} ({type(type_).__name__})")
    if type_ not in _REGISTRY:
        raise ValueError(
            f"type_ has no interpolator registered for it, got {type_.__qualname__}; "
            "registered_types() lists those that have"
        )
    del _REGISTRY[type_]
    if type_ in _BUILT_IN_REFUSALS:
        _REFUSED[type_] = _BUILT_IN_REFUSALS[type_]
    _RESOLVED.clear()  # what a subclass resolved to may have been this entry


def register_default(type_: type, fn: Callable[[Any, Any, Any], Any]) -> None:
    """Register ``fn`` for ``type_`` unless the user registered one first (for the glue)."""
    if type_ not in _REGISTRY:
        register_interpolator(type_, fn)


def registered_types() -> list[type]:
    """The types that have an interpolator, in registration order."""
    return list(_REGISTRY)


def _lookup(cls: type) -> Interpolator[Any] | None:
    for base in cls.__mro__:
        if base in _REFUSED:
            return None
        fn = _REGISTRY.get(base)
        if fn is not None:
            return fn
    return None


def interpolator_for(value: Any) -> Interpolator[Any]:
    """The interpolator for ``type(value)``: call it as ``fn(a, b, t)``.

    >>> interpolator_for(1.5)(0.0, 10.0, 0.25)
    2.5
    """
    cls = type(value)
    fn = _RESOLVED.get(cls)
    if fn is not None:
        return fn
    fn = _lookup(cls)
    if fn is None and load_pygame_glue():
        fn = _lookup(cls)
    if fn is None:
        why = next((r for base, r in _REFUSED.items() if base in cls.__mro__), None)
        known = ", ".join(sorted(t.__qualname__ for t in _REGISTRY))
        raise TypeError(
            f"no interpolator for {cls.__qualname__} (value {value!r})"
            + (f": {why}" if why else "")
            + f"; registered: {known}; add one with register_interpolator"
        )
    _RESOLVED[cls] = fn
    return fn


@overload
def interpolate(a: float, b: float, t: float) -> float: ...
@overload
def interpolate(a: Any, b: Any, t: npt.NDArray[Any]) -> Any: ...
@overload
def interpolate(a: T, b: Any, t: float) -> T: ...
def interpolate(a: Any, b: Any, t: Any) -> Any:
    """Blend ``a`` towards ``b`` by ``t`` with the interpolator for ``type(a)``.

    Numbers: ``(1 - t)·a + t·b`` as a float, exact at both ends; sequences and arrays:
    the same per component. ``t`` may leave [0, 1] (overshooting easings extrapolate).

    >>> interpolate(0, 10, 0.5)
    5.0
    >>> interpolate((0, 0), (10, 20), 0.25)
    (2.5, 5.0)
    """
    fn = _RESOLVED.get(type(a)) or interpolator_for(a)
    return fn(a, b, t)


# --- the built-in interpolators ---------------------------------------------------------


@overload
def lerp_number(a: float, b: float, t: float) -> float: ...
@overload
def lerp_number(a: float, b: float, t: FloatArray) -> FloatArray: ...
def lerp_number(a: Any, b: Any, t: Any) -> Any:
    """Numbers: ``(1 - t)·a + t·b`` as a float (:func:`tweenlib.blend.lerp`).

    >>> lerp_number(2, 4, 0.5)
    3.0
    """
    plain = type(t) is float and type(a) is float and type(b) is float  # the per-frame case
    if plain and _isfinite(a) and _isfinite(b) and _isfinite(t):
        return (1.0 - t) * a + t * b
    if isinstance(b, bool) or not isinstance(b, (int, float, np.integer, np.floating)):
        raise TypeError(f"b must be a number like a={a!r}, got {b!r} ({type(b).__name__})")
    return lerp(a, b, knob(t))


@overload
def lerp_sequence(a: SequenceT, b: Sequence[Any], t: float) -> SequenceT: ...
@overload
def lerp_sequence(a: Sequence[Any], b: Sequence[Any], t: FloatArray) -> FloatArray: ...
def lerp_sequence(a: Any, b: Any, t: Any) -> Any:
    """Tuples and lists, component-wise; the kind of ``a`` back. Non-number components
    (nested tuples, colours, ...) go through :func:`interpolate`.

    >>> lerp_sequence([0, 0], (2, 4), 0.5)
    [1.0, 2.0]
    """
    t = knob(t)
    if not isinstance(b, (tuple, list)):
        raise TypeError(f"b must be a tuple or list like a={a!r}, got {b!r}")
    if len(a) != len(b):
        raise ValueError(
            f"a and b must have one length, got len(a)={len(a)} and len(b)={len(b)}: "
            f"a={a!r}, b={b!r}"
        )
    if isinstance(t, np.ndarray):
        return lerp_array(finite_array("a", a), finite_array("b", b), t)
    s = 1.0 - t
    out = []
    for i, (x, y) in enumerate(zip(a, b, strict=True)):
        if type(x) is float and type(y) is float and _isfinite(x) and _isfinite(y):
            out.append(s * x + t * y)
        elif isinstance(x, (float, int)) and not isinstance(x, bool):
            fx, fy = float(x), number(f"b[{i}]", y)
            if not _isfinite(fx):
                raise ValueError(f"a[{i}] must be finite, got {x!r}")
            out.append(s * fx + t * fy)
        else:
            out.append(interpolate(x, y, t))
    return tuple(out) if isinstance(a, tuple) else out


def lerp_array(a: npt.ArrayLike, b: npt.ArrayLike, t: float | FloatArray) -> FloatArray:
    """Arrays of one shape: ``(1 - t)·a + t·b``; an array ``t`` gets a trailing axis so that
    it broadcasts against the rows (the last axis holds the components).

    >>> lerp_array(np.array([0.0, 2.0]), np.array([2.0, 4.0]), 0.5)
    array([1., 3.])
    """
    t = knob(t)
    fa, fb = finite_array("a", a), finite_array("b", b)
    if fa.shape != fb.shape:
        raise ValueError(
            f"a and b must have one shape, got a.shape={fa.shape} and b.shape={fb.shape}"
        )
    if isinstance(t, np.ndarray) and fa.ndim > 0:
        t = t[..., None]
    return (1.0 - t) * fa + t * fb


for _type in (int, float, np.integer, np.floating):
    register_interpolator(_type, lerp_number)
register_interpolator(tuple, lerp_sequence)
register_interpolator(list, lerp_sequence)
register_interpolator(np.ndarray, lerp_array)
