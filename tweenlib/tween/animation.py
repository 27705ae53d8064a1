"""The time model every animation shares: local time, loops, callbacks and rendering.

An animation lives on its own *local time* ``t`` in ``[0, total]``::

    total = delay + plays × cycle + repeat × repeat_delay      plays = repeat + 1
                                                                (inf for repeat = -1)

Its state at ``t`` is a function of ``t`` alone, never of how ``t`` was reached. The loop
and the time into it come from one exact remainder (``_loops``: the layout, the repeat
delay, the loop modes ``"restart"``, ``"yoyo"`` and ``"incremental"``, and the dust rule),
so the phase after an hour of 1/60 s frames is the phase of the exact time. A loop
boundary belongs to the loop that ends there: a repeating 0 → 100 tween reads 100 at
exactly one loop (GSAP, tween.js, DOTween), and the next loop begins just after.

Moving from ``a`` to ``b`` (*rendering*) walks the loop boundaries between them in order,
so a huge step fires each crossed callback once, in time order. Callbacks are collected as
events keyed by the driver's clock and fired after the values of the update are applied,
sorted by time (see ``clock``); so one update of a span and any split of it produce the
same callback log. ``on_update`` is the exception by nature: it fires once per update that
moved the animation, so its count follows the number of updates.

Callback rules (forward play): ``on_start`` when the delay ends (``t`` reaches ``delay``),
``on_repeat`` when each repeat begins (after its ``repeat_delay``), ``on_update`` once per
update that moved the animation, ``on_complete`` when ``t`` reaches ``total``; a ``Call``
or zero-length tween when its time is reached. Backward play (``reverse()``, a backward
``seek`` or a mirrored loop of a yoyo parent) fires ``on_repeat``, ``on_update`` and each
``Call`` it takes back (unless made with ``backward=False``). A root animation playing
reversed fires ``on_reverse_complete`` (not ``on_complete``) when it reaches ``t = 0``, as
GSAP's ``onReverseComplete``. Killed (``kill()``, a Tweener's kill or overwrite, its target
gone), an animation fires ``on_interrupt`` if it had not reached its end (GSAP's
``onInterrupt``), then ``on_kill`` (DOTween's ``OnKill``); a kill during an update is an
event of that update at its time (an overwrite: when the overwriting tween starts), a kill
outside one fires at once. Callbacks take no arguments.

What "reached" and "crossed" mean, exactly, for a move from ``a`` to ``b``:

* Instants (``on_start`` at the delay, ``on_complete`` at the end, a ``Call`` or
  zero-length step at its time) are state: a forward move to ``b`` has done every instant
  up to and including ``b``; a backward move to ``b`` has taken back every instant from
  ``b`` on, ``b`` included (arriving backwards at a time is being just before it). So
  forwards over a ``Call``, back exactly onto it and forwards again calls it twice, and
  ``seek(0)`` after playing is as good as new. A zero-length tween shows its end value
  once reached and its start value once taken back.
* A loop boundary ``τ`` (where loop ``k >= 1`` begins) belongs to the loop that ends
  there, for values and callbacks alike: a forward move crosses it when ``a <= τ < b``, a
  backward one when ``b <= τ < a``; each crossing fires ``on_repeat`` once. Forwards
  exactly onto a boundary and back again crosses none.

Work per update: loops are walked one by one only while they record callbacks; two silent
loops in a row (one of each parity) mean the rest are silent, and the render jumps to the
end phase. A repeat-forever animation also stops walking after
:data:`MAX_REPEATS_PER_UPDATE` loops, or once its walk has recorded that many callbacks
(its own and its children's), and jumps to the exact phase of the end time: a stall of
hours returns promptly and stays exact. The cap applies to each repeat-forever animation
in each update; a finite repeat inside it fires all its loops within each walked loop of
the parent (they are that loop's work). Finite repeats fire every loop.

Lengths a float cannot hold are refused when built: ``repeat`` above 2**53, a total
duration that overflows; so is an update that takes a clock past the largest float.

The root of a tree of animations owns a clock (its own, or a :class:`Tweener`'s); nested
animations are driven by their parent and take their controls from it (``_controls``,
over the playback state ``_playstate``). The rendering is ``_render``, the argument checks
the driving calls share (``check_dt``, ``check_callback``, ``check_new_driver``) are
``_checks``; both are re-exported here.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from typing import Any, ClassVar

from tweenlib.tween._checks import Callback as Callback
from tweenlib.tween._checks import check_callback as check_callback
from tweenlib.tween._checks import check_dt as check_dt
from tweenlib.tween._checks import check_new_driver as check_new_driver
from tweenlib.tween._controls import Controls as Controls
from tweenlib.tween._controls import Sink
from tweenlib.tween._loops import LOOP_DUST, check_repeat
from tweenlib.tween._render import MAX_REPEATS_PER_UPDATE, Rendering
from tweenlib.tween.clock import Clock, Event, fire
from tweenlib.tween.engine import Driver
from tweenlib.typing import EaseLike

__all__ = ["LOOP_DUST", "MAX_REPEATS_PER_UPDATE", "Animation", "Sink", "check_repeat"]


class Animation(Rendering):
    """Base of every animation: the shared time model and the controls.

    Subclasses provide ``_span`` (render cycle-local time, composites) and ``_settle``
    (apply the value at a local time, leaves). ``attach``, ``sync``, ``render``, ``walk``
    and ``generation`` are its side of the engine protocols (:mod:`tweenlib.tween.engine`):
    a Tweener and a parent animation call them, games do not.

    >>> from tweenlib.tween import Wait
    >>> w = Wait(2.0)
    >>> leftover = w.update(0.5)  # the part of dt past the end: none while it runs
    >>> leftover, w.elapsed, w.progress, w.total_duration
    (0.0, 0.5, 0.25, 2.0)
    """

    #: Whether ``loop="incremental"`` means something here (value tweens add up their ends).
    _INCREMENTAL: ClassVar[bool] = False

    __slots__ = ("__weakref__", "_on_reverse_complete")

    def __init__(
        self,
        cycle: float,
        *,
        delay: float = 0.0,
        repeat: int = 0,
        repeat_delay: float = 0.0,
        yoyo: bool | None = None,
        loop: str | None = None,
        yoyo_ease: EaseLike | None = None,
        on_start: Callable[[], object] | None = None,
        on_update: Callable[[], object] | None = None,
        on_repeat: Callable[[], object] | None = None,
        on_complete: Callable[[], object] | None = None,
        on_reverse_complete: Callable[[], object] | None = None,
        on_kill: Callable[[], object] | None = None,
        on_interrupt: Callable[[], object] | None = None,
    ) -> None:
        self._set_loops(delay, repeat, repeat_delay, loop, yoyo, yoyo_ease)
        if self._looping == "incremental" and not self._INCREMENTAL:
            raise ValueError(
                f"loop='incremental' adds up the ends of a value tween each loop; a "
                f"{type(self).__name__} has no values of its own (give it to its tweens)"
            )
        self._on_start = check_callback("on_start", on_start)
        self._on_update = check_callback("on_update", on_update)
        self._on_repeat = check_callback("on_repeat", on_repeat)
        self._on_complete = check_callback("on_complete", on_complete)
        self._on_reverse_complete = check_callback("on_reverse_complete", on_reverse_complete)
        self._on_kill = check_callback("on_kill", on_kill)
        self._on_interrupt = check_callback("on_interrupt", on_interrupt)
        self._set_cycle(cycle)
        self._time = 0.0
        self._started = self._completed = self._finished = self._killed = False
        self.generation = 0
        """Bumped by kill, seek and restart: callbacks recorded before are dropped (engine
        protocol, :class:`~tweenlib.tween.engine.Recorded`: read by the event list)."""
        self._parent: Animation | None = None
        self._driver: Driver | None = None
        self._clock = Clock()
        self._t0 = self._base = 0.0
        self._scale = self._rate = 1.0
        self._k0, self._ks = 0.0, 1.0  # the event keys of the last render (see render)
        self._paused = self._reversed = False
        self._lag: tuple[float, float, float, float] | None = None  # (see time_scale)

    # ------------------------------------------------------------------ driving
    def update(self, dt: float) -> float:
        """Advance by ``dt`` seconds (scaled by ``time_scale``); return the time not used.

        The leftover is 0.0 while running and the part of ``dt`` past the end once the
        animation finishes (all of ``dt`` once done). ``dt`` must be finite and >= 0;
        ``dt == 0`` changes nothing.

        >>> from tweenlib.tween import Tween
        >>> tw = Tween(0.0, 10.0, 1.0)
        >>> leftover = tw.update(0.25)
        >>> tw.value, leftover
        (2.5, 0.0)
        >>> leftover = tw.update(1.0)  # it ends 0.75 s into this step
        >>> tw.value, tw.done, leftover
        (10.0, True, 0.25)
        """
        step = check_dt(dt)
        if self._parent is not None or self._driver is not None:
            owner = "its parent animation" if self._parent is not None else "its Tweener"
            raise RuntimeError(f"{type(self).__name__} is driven by {owner}; update that")
        if step == 0.0:
            return 0.0
        if self._finished or self._killed:
            return step
        if self._rate == 0.0:
            return 0.0
        if self._repeat == -1 and self._cycle == 0.0:
            self._check_runnable()  # raises: a forever timeline left empty
        self._check_room(dt, step)
        self._clock.advance(step)
        sink: list[Event] = []
        left = self.sync(sink)
        if sink:
            fire(sink)
        return left

    def _check_room(self, dt: Any, step: float) -> None:
        """Refuse a step that takes the clock, or an endless local time, past the largest
        float: there the time stops meaning anything (inf − inf is NaN)."""
        ahead = self._clock.now + step
        if ahead == math.inf or (
            self._total == math.inf and self._base + self._rate * (ahead - self._t0) == math.inf
        ):
            raise ValueError(
                f"dt={dt!r} takes the clock past the largest float (it is at {self._clock.now!r})"
            )

    def _check_runnable(self) -> None:
        """Refuse to run a repeat-forever animation whose cycle is (still) zero."""
        if self._repeat == -1 and self._cycle == 0.0:  # a Timeline emptied or never filled
            raise ValueError("repeat=-1 needs a cycle longer than 0, got a cycle of 0.0")

    def attach(self, driver: Driver, clock: Clock) -> None:
        """Be run by ``driver`` on ``clock`` from now on, the local time carrying on from
        where it is; refuses a repeat-forever animation with nothing to repeat (engine
        protocol: what ``Tweener.add`` calls; not for games)."""
        self._check_runnable()
        self._driver = driver
        self._clock = clock
        self._rebase()

    def sync(self, sink: Sink) -> float:
        """Render from the current time to the clock's time; return the leftover (engine
        protocol: what ``update`` and a Tweener call every frame; not for games)."""
        if self._finished or self._killed:
            return 0.0
        if self._lag is not None:  # a time_scale change in this update: the time before it
            t0, base, old, ahead = self._lag
            self._lag = None
            self.render(self._time, ahead, old > 0.0, sink, t0 - base / old, 1.0 / old)
            if self.killed:
                return 0.0
        if self._rate == 0.0:
            return 0.0
        rate = self._rate
        raw = self._base + rate * (self._clock.now - self._t0)
        total = self._total
        b = total if raw > total else (0.0 if raw < 0.0 else raw)
        fwd = rate > 0.0
        ks = 1.0 / rate  # event keys on the driver's clock: key = t0 + (t − base) / rate
        k0 = self._t0 - self._base * ks
        self.render(self._time, b, fwd, sink, k0, ks)
        if self.killed:  # (the property: mypy keeps _killed narrowed across the render)
            return 0.0  # its target went away during the render: it ended, not finished
        if fwd and b >= total:
            self._finished = True
            return (raw - total) / rate
        if not fwd and b <= 0.0:
            self._finished = True
            if sink is not None and self._on_reverse_complete is not None:
                sink.append((k0, len(sink), self, self.generation, self._on_reverse_complete))
            return raw / rate
        return 0.0

    def _now_time(self) -> float:
        """The current local time (subclasses with a fast path compute it lazily)."""
        return self._time

    # ------------------------------------------------------------------ hooks
    def _reset_state(self) -> None:
        """Back to the state of a fresh animation (time 0), without applying values."""
        self._time = 0.0
        self._started = self._completed = False

    def _forget_reads(self) -> None:
        """Forget the values read from targets (``invalidate``): attribute tweens."""

    def _children(self) -> Iterator[Animation]:
        return iter(())

    def walk(self) -> Iterator[Animation]:
        """This animation and every animation nested in it, depth first (what a Tweener
        indexes by target).

        >>> from tweenlib.tween import Tween, Wait
        >>> [type(a).__name__ for a in (Tween(0.0, 1.0, 1.0) + Wait(1.0)).walk()]
        ['Sequence', 'Tween', 'Wait']
        """
        yield self
        for child in self._children():
            yield from child.walk()

    # ------------------------------------------------------------------ controls
    def __add__(self, other: Animation) -> Animation:
        """``a + b``: a :class:`Sequence` playing ``a`` then ``b``."""
        from tweenlib.tween.compose import Sequence

        if not isinstance(other, Animation):
            return NotImplemented
        return Sequence(self, other)

    def __and__(self, other: Animation) -> Animation:
        """``a & b``: a :class:`Parallel` playing ``a`` and ``b`` together."""
        from tweenlib.tween.compose import Parallel

        if not isinstance(other, Animation):
            return NotImplemented
        return Parallel(self, other)
