"""The engine protocols: what a :class:`~tweenlib.tween.Tweener`, the animations and
follows it runs, and the composites they nest in ask of each other.

Every class of the engine keeps its underscored state to itself (its own mixins and bases
read it on ``self``). What one object asks of an object of another class goes through the
public members named here, on both sides:

- :class:`Driver`: what a Tweener offers the root animations it runs;
- :class:`Runnable`: what a Tweener asks of each animation or follow it lists;
- :class:`Nested`: what a composite asks of its children, and a playhead tween of the
  animation whose playhead it moves;
- :class:`Recorded`: what the event list (:func:`tweenlib.tween.clock.fire`) reads of the
  animation an event names.

These members are *engine protocol*: called by a Tweener or a parent animation, not by
games (a game controls animations with ``play``, ``pause``, ``seek``, ``kill`` ...). They
are plain methods and attributes of the classes that implement them, with no call between:
the Tweener uses them every frame.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING, Protocol, TypeVar

from tweenlib.tween.clock import Clock, Event

if TYPE_CHECKING:
    from tweenlib.tween.animation import Animation

__all__ = ["Driver", "Nested", "Recorded", "Runnable", "Sink"]

#: Where a render records the callbacks it crosses (None: record nothing, as a seek).
Sink = list[Event] | None

AnimationT = TypeVar("AnimationT", bound="Animation")


class Driver(Protocol):
    """What a Tweener offers the root animations it runs (engine protocol)."""

    def add(self, anim: AnimationT, tag: str | None = None) -> AnimationT:
        """Run ``anim`` too (a timeline's ``tween_to`` adds its playhead tween)."""
        ...

    def register(self, anim: Animation) -> None:
        """Index the attribute tweens and follows in ``anim`` by target: a timeline running
        here that is given a child tells its driver."""
        ...

    def relist(self, anim: Runnable) -> None:
        """A control let a finished animation play again: run it again."""
        ...

    def left_fast(self, tween: Runnable) -> None:
        """``tween`` (an attribute tween) left the lean rows (a control or a change): run it
        the general way."""
        ...


class Recorded(Protocol):
    """What an event names: the event list fires an event only while the generation it was
    recorded with is still the animation's (engine protocol)."""

    generation: int
    """Bumped by kill, seek and restart: the callbacks recorded before are dropped."""


class Runnable(Recorded, Protocol):
    """What a Tweener asks of each animation or follow it lists (engine protocol)."""

    @property
    def killed(self) -> bool: ...

    @property
    def done(self) -> bool: ...

    def attach(self, driver: Driver, clock: Clock) -> None:
        """Be run by ``driver`` on ``clock`` (what ``Tweener.add`` calls; refuses what
        cannot run)."""
        ...

    def sync(self, sink: Sink) -> float:
        """Render up to the clock's time, recording the callbacks crossed in ``sink``;
        return the time past the end (what the Tweener calls every frame)."""
        ...


class Nested(Protocol):
    """What a composite asks of its children, and a playhead tween of its animation
    (engine protocol)."""

    @property
    def total_duration(self) -> float: ...

    @property
    def elapsed(self) -> float: ...

    def set_parent(self, parent: Animation) -> None:
        """Be a child of ``parent`` from now on (driven by it, controlled through it)."""
        ...

    def render(self, a: float, b: float, fwd: bool, sink: Sink, k0: float, ks: float) -> None:
        """Move local time from ``a`` to ``b`` (both in ``[0, total_duration]``), applying
        values and recording the callbacks crossed in ``sink`` keyed ``k0 + ks × t``;
        ``fwd`` tells the direction when ``a == b``."""
        ...

    def scrub(self, t: float, sink: Sink) -> float:
        """Move the playhead of this root animation to ``t`` at once (a seek's work);
        return the local time it moved from."""
        ...

    def walk(self) -> Iterator[Animation]:
        """This animation and every animation nested in it."""
        ...

    def check_root(self, what: str) -> None:
        """``RuntimeError`` naming ``what`` if this animation is nested in another."""
        ...

    def check_time(self, name: str, value: object) -> float:
        """``value`` as a local time of this animation (a timeline takes labels too), or an
        error naming ``name``."""
        ...
