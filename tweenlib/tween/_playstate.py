"""The playback state every animation keeps, and the engine's side of it: the clock
mapping (``_t0``, ``_base``, ``_rate``), the flags the controls set, the read-only
properties that report them (``elapsed``, ``loop``, ``done``, ``paused``, ...), and the
members a driver or a parent calls (``check_root``, ``check_time``, ``set_parent``; a
composite's ``_grew``) (internal: :class:`~tweenlib.tween.Animation` inherits it through
:class:`~tweenlib.tween._controls.Controls`, the controls that change this state).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING, Any

from tweenlib._validate import non_negative
from tweenlib.tween._loops import Loops
from tweenlib.tween.clock import Clock
from tweenlib.tween.engine import Driver, Sink

if TYPE_CHECKING:
    from tweenlib.tween.animation import Animation

__all__ = ["PlayState"]


class PlayState(Loops):
    """Playback state and the engine's side of it (see the module docstring)."""

    __slots__ = (
        "_base",
        "_clock",
        "_completed",
        "_driver",
        "_finished",
        "_killed",
        "_lag",
        "_on_interrupt",
        "_on_kill",
        "_parent",
        "_paused",
        "_rate",
        "_reversed",
        "_scale",
        "_started",
        "_t0",
        "_time",
        "generation",
    )

    if TYPE_CHECKING:  # (set in Animation.__init__; the rendering lives in Animation)
        _time: float
        _started: bool
        _completed: bool
        _finished: bool
        _killed: bool
        generation: int
        _driver: Driver | None
        _clock: Clock
        _t0: float
        _base: float
        _scale: float
        _rate: float
        _paused: bool
        _reversed: bool
        _parent: Animation | None
        _lag: tuple[float, float, float, float] | None
        _on_kill: Callable[[], Any] | None
        _on_interrupt: Callable[[], Any] | None

        def render(
            self, a: float, b: float, fwd: bool, sink: Sink, k0: float, ks: float
        ) -> None: ...
        def walk(self) -> Iterator[Animation]: ...
        def sync(self, sink: Sink) -> float: ...
        def attach(self, driver: Driver, clock: Clock) -> None: ...
        def _now_time(self) -> float: ...
        def _forget_reads(self) -> None: ...

    @property
    def elapsed(self) -> float:
        """Local time in seconds, delay included, in ``[0, total_duration]``."""
        return self._now_time()

    @property
    def loop(self) -> int:
        """Index of the current loop (0 for the first play)."""
        return self._phase(max(self._now_time() - self._delay, 0.0))[0]

    @property
    def done(self) -> bool:
        """True once the animation has played to its end in its direction of play."""
        return self._finished

    @property
    def killed(self) -> bool:
        """True once :meth:`kill` has been called (or its target died)."""
        return self._killed

    @property
    def parent(self) -> Animation | None:
        """The composite this animation was added to (a ``Sequence``, ``Parallel``,
        ``Timeline`` or group), None for a root animation: only a root is updated, seeked
        or reversed on its own."""
        return self._parent

    @property
    def driver(self) -> object | None:
        """The ``Tweener`` that runs this root animation, None when none does (a
        stand-alone animation, or one nested in a composite: its root's driver runs it)."""
        driver: object | None = self._driver  # (object: the Tweener's module sits above this)
        return driver

    @property
    def paused(self) -> bool:
        """True while paused."""
        return self._paused

    # ------------------------------------------------------------------ engine side
    def check_root(self, what: str) -> None:
        """``RuntimeError`` naming ``what`` if this animation is nested in another: only a
        root is controlled on its own (engine protocol: a playhead tween checks the
        animation it is given; not for games)."""
        if self._parent is not None:
            raise RuntimeError(
                f"{what} on a {type(self).__name__} nested in a {type(self._parent).__name__}: "
                "its parent drives it; control the parent"
            )

    def _rebase(self) -> None:
        """Restart the clock mapping from the current local time (before a control)."""
        self._base = self._now_time()
        self._t0 = self._clock.now
        self._lag = None

    def _set_rate(self) -> None:
        self._rate = 0.0 if self._paused else (-self._scale if self._reversed else self._scale)

    def _revive(self) -> None:
        """After a control that lets a finished animation move again, re-list it."""
        if self._driver is not None:
            self._driver.relist(self)

    def set_parent(self, parent: Animation) -> None:
        """Be a child of ``parent`` from now on: it drives this animation and takes the
        controls (engine protocol: what a composite calls on each animation it adopts, once
        it has checked it is free; not for games)."""
        self._parent = parent

    def _grew(self, child: Animation) -> None:
        """This composite was given ``child`` and it and its parents may end later now:
        those that had completed have not; a finished root plays on from where it stopped
        (not from where its clock is), and its driver indexes the new child."""
        node: PlayState = self
        while True:
            if node._time < node._total:
                node._completed = False
            if node._parent is None:
                break
            node = node._parent
        if node._finished and not node._reversed and node._time < node._total:
            node._rebase()
            node._finished = False
            node._revive()
        if node._driver is not None:  # running in a Tweener: it should know the new tweens
            node._driver.register(child)

    def check_time(self, name: str, value: Any) -> float:
        """``value`` as a local time in ``[0, total_duration]``, or an error naming ``name``
        (a timeline also takes labels). Engine protocol: what ``seek``, ``play`` and a
        playhead tween check their times with; not for games."""
        t = non_negative(name, value)
        if t > self._total:
            raise ValueError(f"{name} must be <= total_duration {self._total!r}, got {value!r}")
        return t

    def _bump(self) -> None:
        """Invalidate callbacks already recorded for this animation and its children."""
        for anim in self.walk():
            anim.generation += 1

    def _leave_fast(self) -> None:
        """Hook for animations with a driver fast path (they resync their state)."""
