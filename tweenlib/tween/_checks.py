"""The argument checks the engine's driving calls share: a step ``dt``, a callback, and
``bind(driver)`` on a driven thing (internal: :mod:`tweenlib.tween.animation` re-exports
them; ``check_repeat`` lives with the loop layout in ``_loops``)."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from tweenlib._validate import real

__all__ = ["Callback", "check_callback", "check_dt", "check_new_driver"]

Callback = Callable[[], Any] | None


def check_dt(dt: float) -> float:
    """``dt`` as a float >= 0 and finite, or ``ValueError``/``TypeError`` naming ``dt``."""
    if dt.__class__ is float and 0.0 <= dt < math.inf:
        return float(dt)
    x = real("dt", dt)
    if x < 0.0:
        raise ValueError(f"dt must be >= 0, got {dt!r}")
    return x


def check_new_driver(owner: object, current: object, driver: object, hint: str) -> None:
    """The checks of ``owner.bind(driver)`` that every driven thing makes (a batch, a
    group Tweener): ``TypeError`` for None, ``ValueError`` if ``owner`` is driven already
    (``current``, by ``driver`` or another; ``hint`` says what to do then)."""
    name = type(owner).__name__
    if driver is None:
        raise TypeError(f"driver must be the object that drives this {name}, got None")
    if current is driver:
        raise ValueError(f"this {name} is already added to {driver!r}")
    if current is not None:
        raise ValueError(f"this {name} already belongs to another Tweener ({current!r}); {hint}")


def check_callback(name: str, fn: Any) -> Callback:
    """``fn`` if it is callable or None, else ``TypeError`` naming ``name``."""
    if fn is not None and not callable(fn):
        raise TypeError(f"{name} must be callable or None, got {fn!r}")
    return fn  # type: ignore[no-any-return]
