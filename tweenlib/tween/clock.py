"""A compensated clock and the event list that orders callbacks, shared by the engine, the
batches and the followers.

The clock sums frame times with Neumaier's compensated summation (Neumaier 1974, "Rundungs-
fehleranalyse einiger Verfahren zur Summation endlicher Summen"): the running total ``hi``
plus the rounding error ``lo`` carried beside it, so ``now = hi + lo`` is the sum of every
``dt`` rounded once, not once per frame. Summing 1/60 216,000 times drifts ~1e-10 s in plain
float arithmetic and stays within one rounding of the exact sum here.

Callbacks are not called while an update renders; they are appended to an event list as
``(key, seq, animation, generation, fn)`` where ``key`` is the moment on the driver's clock,
then fired sorted by ``(key, seq)``: time order, and emission order for equal times (a
Tweener folds the order its animations were added into ``seq``, so equal times across
animations go by that order).

A callback that raises never keeps the others from firing: :func:`fire` calls every
pending callback and then raises what was raised (see :func:`raise_all`), or hands each
error to the driver as it happens (a Tweener kills the animation that raised).
"""

from __future__ import annotations

import itertools
import sys
from collections.abc import Callable, Sequence
from typing import Any, TypeAlias

#: One pending callback: (driver time, emission index, animation (anything with a
#: ``generation`` counter: :class:`tweenlib.tween.engine.Recorded`), its generation when
#: recorded, fn).
Event: TypeAlias = tuple[float, int, Any, int, Callable[[], Any]]


class Clock:
    """Compensated running sum of time steps: ``now = Σ dt`` rounded once.

    >>> c = Clock()
    >>> for _ in range(10):
    ...     _ = c.advance(0.1)
    >>> c.now
    1.0
    """

    __slots__ = ("_hi", "_lo", "now")

    def __init__(self) -> None:
        self._hi = 0.0
        self._lo = 0.0
        self.now = 0.0

    def advance(self, dt: float) -> float:
        """Add ``dt`` (already validated) and return the new ``now``."""
        hi = self._hi
        s = hi + dt
        # Neumaier's two-sum: the part of the smaller addend lost to rounding
        if abs(hi) >= abs(dt):
            self._lo += (hi - s) + dt
        else:
            self._lo += (dt - s) + hi
        self._hi = s
        self.now = s + self._lo
        return self.now


def fire(events: list[Event], on_error: Callable[[Any, Exception], None] | None = None) -> None:
    """Call the pending callbacks in time order, skipping those whose animation has been
    killed, restarted or sought since the event was recorded (its generation moved on).

    A callback that raises does not stop the others. With ``on_error``, each error is
    passed to ``on_error(animation, error)`` as it happens; without, the errors are raised
    together once every callback has fired (:func:`raise_all`).
    """
    if len(events) > 1:
        events.sort()  # by (key, seq): seq is unique, so the animations are never compared
    errors: list[Exception] = []
    for _key, _seq, anim, gen, fn in events:
        if anim.generation == gen:
            try:
                fn()
            except Exception as exc:  # (not BaseException: Ctrl-C and exit still stop at once)
                if on_error is None:
                    errors.append(exc)
                else:
                    on_error(anim, exc)
    if errors:
        raise_all(errors, "callbacks raised in one update")


def raise_all(errors: Sequence[Exception], what: str) -> None:
    """Raise ``errors`` (at least one): a single error as it is, with its own traceback;
    several as an ``ExceptionGroup`` named ``what`` on Python 3.11+, and on 3.10 the first
    with the others chained behind it as its ``__context__`` (the traceback printout shows
    them all)."""
    if len(errors) == 1:
        raise errors[0]
    if sys.version_info >= (3, 11):
        raise ExceptionGroup(f"{len(errors)} {what}", list(errors))  # noqa: F821 (3.11+)
    seen = {id(e) for e in errors}
    for first, nxt in itertools.pairwise(errors):
        tail: BaseException = first
        while tail.__context__ is not None and id(tail.__context__) not in seen:
            tail = tail.__context__  # keep the error's own context; hang the next one after it
        if tail.__context__ is None:
            tail.__context__ = nxt
    raise errors[0]
