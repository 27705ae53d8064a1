"""Argument checks shared by every module (internal).

Each check raises at the call that received the bad value, with a message that names the
argument and shows the value (see docs/architecture.md, "Checks"):
``ValueError: t must be finite, got nan``.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable
from typing import Any

import numpy as np

#: Float dust tolerated past a parameter end before it counts as out of range.
END_DUST = 1e-9


def real(name: str, value: Any) -> float:
    """Return ``value`` as a finite float, or raise naming ``name``.

    >>> real("t", 0.5)
    0.5
    """
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a real number, got {value!r} ({type(value).__name__})")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return x


def is_number(v: Any) -> bool:
    """Whether ``v`` is a real number: an int, a float or a numpy scalar of either (a bool
    is not).

    >>> is_number(2), is_number(np.float32(0.5)), is_number(True), is_number((1.0,))
    (True, True, False, False)
    """
    return isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool)


def is_finite_value(value: Any) -> bool:
    """False if ``value`` is a NaN or infinite number, or a vector (tuple, list, array,
    ``Vector2``...) holding one; True for anything else (a colour name, an object).

    >>> is_finite_value(1.5), is_finite_value((0.0, float("nan"))), is_finite_value("red")
    (True, False, True)
    """
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, (int, str, bytes)):
        return True
    if isinstance(value, (np.ndarray, np.generic)):
        return value.dtype.kind not in "fc" or bool(np.isfinite(value).all())
    if hasattr(value, "__len__") and hasattr(value, "__getitem__"):
        try:
            items = list(value)
        except TypeError:
            return True
        return all(is_finite_value(v) for v in items)
    return True


def positive(name: str, value: Any) -> float:
    """Return ``value`` as a finite float > 0, or raise naming ``name``."""
    x = real(name, value)
    if x <= 0.0:
        raise ValueError(f"{name} must be > 0, got {value!r}")
    return x


def non_negative(name: str, value: Any) -> float:
    """Return ``value`` as a finite float >= 0, or raise naming ``name``."""
    x = real(name, value)
    if x < 0.0:
        raise ValueError(f"{name} must be >= 0, got {value!r}")
    return x


def finite_array(name: str, value: Any) -> np.ndarray[Any, np.dtype[np.float64]]:
    """Return ``value`` as a float64 array with no NaN or inf, or raise naming ``name``."""
    if np.iscomplexobj(value):
        raise TypeError(f"{name} must be real, got complex {short(value)}")
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be numeric, got {value!r}") from exc
    if not np.isfinite(arr).all():
        bad = float(arr[~np.isfinite(arr)].flat[0])
        raise ValueError(f"{name} must be finite, got {bad!r} in {short(value)}")
    return arr


def suggest(value: object, options: Iterable[str], n: int = 3, cutoff: float = 0.5) -> list[str]:
    """The valid names nearest to ``value``, best first: at most ``n`` whose difflib ratio
    (``2·matches / total length``, :class:`difflib.SequenceMatcher`) is >= ``cutoff``.

    The one place names are matched, for messages that keep their own wording;
    :func:`choice` covers the common case. ``cutoff=0.0`` always offers a name.

    >>> suggest("lop", ("once", "loop", "pingpong"))
    ['loop']
    >>> suggest("xyz", ("once", "loop")), suggest("xyz", ("once", "loop"), 1, 0.0)
    ([], ['once'])
    """
    return difflib.get_close_matches(str(value), list(options), n, cutoff)


def choice(name: str, value: Any, options: Iterable[str]) -> str:
    """Return ``value`` if it is one of ``options``, else raise naming ``name``, the valid
    names and the closest ones (:func:`suggest`); ``TypeError`` for a non-string.

    >>> choice("space", "hsv", ("hsv", "rgb"))
    'hsv'
    >>> choice("space", "hvs", ("hsv", "rgb"))
    Traceback (most recent call last):
    ...
    ValueError: space must be one of ['hsv', 'rgb'], got 'hvs'; did you mean 'hsv'?
    """
    names = list(options)
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a string, one of {names}, got {value!r}")
    if value in names:
        return value
    near = suggest(value, names)
    hint = f"; did you mean {' or '.join(map(repr, near))}?" if near else ""
    raise ValueError(f"{name} must be one of {names}, got {value!r}{hint}")


def short(value: Any, limit: int = 80) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def knob(t: Any, name: str = "t") -> Any:
    """Validate a blend knob: a finite real (returned as a float) or an array of them (a
    float array). The float test comes first so the scalar path makes no numpy call."""
    if type(t) is float:
        if not math.isfinite(t):
            raise ValueError(f"{name} must be finite, got {t!r}")
        return t
    if isinstance(t, np.ndarray):
        return finite_array(name, t)
    return real(name, t)


def number(name: str, value: Any) -> float:
    """A finite real component, as a float (fast path for float)."""
    if type(value) is float:
        if not math.isfinite(value):
            raise ValueError(f"{name} must be finite, got {value!r}")
        return value
    return real(name, value)
