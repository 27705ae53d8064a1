"""The controls every animation shares: pause, play, reverse, seek, restart, invalidate,
kill, and the settable ``progress``, ``reversed`` and ``time_scale`` (internal:
:class:`~tweenlib.tween.Animation` inherits them; the playback state they change is
``_playstate``, the time model they act on is described in :mod:`tweenlib.tween.animation`).

A control on a root animation moves its playhead at once (``seek``, ``restart``) or changes
the mapping from its clock to its local time from now on (``pause``, ``reverse``,
``time_scale``); it first ends any fast path of a driver (``_leave_fast``) and re-bases the
mapping at the current local time. Controls fire no callbacks, except ``seek`` with
``fire_callbacks`` and ``kill`` (``on_interrupt`` when killed before its end, then
``on_kill``).
"""

from __future__ import annotations

import math
from typing import Any

from tweenlib._validate import non_negative, real
from tweenlib.tween._playstate import PlayState
from tweenlib.tween.clock import Event, fire, raise_all
from tweenlib.tween.engine import Sink

__all__ = ["Controls", "Sink"]


class Controls(PlayState):
    """The controls (see the module docstring)."""

    __slots__ = ()

    @property
    def progress(self) -> float:
        """``(elapsed − delay) / (total − delay)`` in [0, 1]: of the whole, repeats in; for
        endless ones, of the current loop. Setting it seeks there (no callbacks fire, as
        :meth:`seek` without ``fire_callbacks``).

        >>> from tweenlib.tween import Tween
        >>> tw = Tween(0.0, 10.0, 1.0, delay=1.0, repeat=1)
        >>> tw.progress = 0.75
        >>> tw.elapsed, tw.value
        (2.5, 5.0)
        """
        t = self._now_time() - self._delay
        if t <= 0.0:
            return 0.0
        if self._active == math.inf:
            _k, r = self._phase(t)
            return r / self._cycle if self._cycle != math.inf else 0.0
        return 1.0 if self._active == 0.0 else min(t / self._active, 1.0)

    @progress.setter
    def progress(self, value: float) -> None:
        p = real("progress", value)
        if not 0.0 <= p <= 1.0:
            raise ValueError(f"progress must be in [0, 1], got {value!r}")
        self.check_root("progress")
        if self._active < math.inf:
            t = self._delay + p * self._active
        elif self._cycle < math.inf:  # repeat=-1: within the current loop
            t = self._loop_start(self.loop) + p * self._cycle
        else:
            raise ValueError(
                f"progress of an endless {type(self).__name__} (one loop that never ends) "
                "cannot be set; seek a time"
            )
        self.seek(min(t, self._total))

    @property
    def reversed(self) -> bool:
        """True while playing backwards (after :meth:`reverse`); setting it turns the
        direction of play without pausing or unpausing (``a.reversed = not a.reversed``
        toggles, as GSAP's ``reversed(!reversed())``)."""
        return self._reversed

    @reversed.setter
    def reversed(self, value: bool) -> None:
        if not isinstance(value, bool):
            raise TypeError(f"reversed must be a bool, got {value!r}")
        self.check_root("reversed")
        if value != self._reversed:
            self._set_direction(value)

    @property
    def time_scale(self) -> float:
        """Speed factor of this animation's clock (1.0 normal, 2.0 twice as fast).

        An attribute like any other: ``tweener.to(timeline, {"time_scale": 0.5}, 1.0)``
        slows a timeline down smoothly. A change made during an update, before this
        animation has moved in it (a tween of ``time_scale`` runs first), applies from the
        clock's time: the part of the step before it plays at the old speed."""
        return self._scale

    @time_scale.setter
    def time_scale(self, value: float) -> None:
        self.check_root("time_scale")
        scale = non_negative("time_scale", value)
        self._leave_fast()
        lag = self._lag
        if lag is None and not (self._finished or self._killed) and self._rate != 0.0:
            # The clock may be ahead of the last render (an update under way): the time
            # up to it belongs to the old rate; sync renders it with the old rate's keys.
            raw = self._base + self._rate * (self._clock.now - self._t0)
            ahead = min(max(raw, 0.0), self._total)
            if ahead != self._time:
                lag = (self._t0, self._base, self._rate, ahead)
        self._rebase()
        if lag is not None:
            self._base, self._lag = lag[3], lag
        self._scale = scale
        self._set_rate()

    # ------------------------------------------------------------------ controls
    def pause(self) -> None:
        """Stop the clock of this animation (values stay where they are)."""
        self.check_root("pause()")
        self._rebase()
        self._paused = True
        self._set_rate()

    def resume(self) -> None:
        """Continue after :meth:`pause`."""
        self.check_root("resume()")
        self._rebase()
        self._paused = False
        self._set_rate()

    def play(self, from_: Any = None) -> None:
        """Play forwards and unpaused, from ``from_`` if given (a local time; a timeline
        also takes a label), from where it is if not. Jumping to ``from_`` fires nothing.

        >>> from tweenlib.tween import Tween
        >>> tw = Tween(0.0, 10.0, 1.0)
        >>> tw.reverse(from_=0.5); tw.play(); _ = tw.update(0.25)
        >>> tw.value, tw.reversed
        (7.5, False)
        """
        self.check_root("play()")
        if from_ is not None:
            self.seek(self.check_time("from_", from_))
        self._paused = False
        self._set_direction(False)

    def reverse(self, from_: Any = None) -> None:
        """Play backwards and unpaused (GSAP's ``reverse()``, DOTween's ``PlayBackwards``),
        from ``from_`` if given (as :meth:`play`); calling it again keeps playing backwards
        (toggle with ``reversed = not reversed``). Reaching time 0 finishes it and fires
        ``on_reverse_complete``.

        >>> from tweenlib.tween import Tween
        >>> seen = []
        >>> tw = Tween(0.0, 10.0, 1.0, on_reverse_complete=lambda: seen.append("back"))
        >>> tw.reverse(from_=1.0); tw.reverse(); _ = tw.update(0.25)
        >>> tw.value, tw.reversed
        (7.5, True)
        >>> _ = tw.update(1.0); seen, tw.done
        (['back'], True)
        """
        self.check_root("reverse()")
        if from_ is not None:
            self.seek(self.check_time("from_", from_))
        self._paused = False
        self._set_direction(True)

    def _set_direction(self, backward: bool) -> None:
        self._rebase()
        self._reversed = backward
        self._set_rate()
        t = self._time
        self._finished = (t <= 0.0) if backward else (t >= self._total)
        if not self._finished:
            self._revive()

    def seek(self, time: Any, fire_callbacks: bool = False) -> None:
        """Jump to local time ``time`` (forwards or backwards) and apply its values.

        With ``fire_callbacks`` the callbacks between the old and the new time fire, in
        order, as if played; without, none fire. Pause and direction are kept.

        >>> from tweenlib.tween import Tween
        >>> tw = Tween(0.0, 10.0, 1.0)
        >>> tw.seek(0.75); tw.value
        7.5
        >>> tw.seek(0.25); tw.value
        2.5
        """
        self.check_root("seek()")
        t = self.check_time("time", time)
        if not isinstance(fire_callbacks, bool):
            raise TypeError(f"fire_callbacks must be a bool, got {fire_callbacks!r}")
        self._leave_fast()
        self._bump()
        sink: list[Event] | None = [] if fire_callbacks else None
        self.scrub(t, sink)
        if sink:
            fire(sink)

    def scrub(self, t: float, sink: Sink) -> float:
        """Move the playhead of this root animation to local time ``t`` at once (a seek's
        work; a playhead tween's each update), recording the callbacks passed in ``sink``
        keyed by local time (negated going backwards, so they sort in the order met);
        return the local time it moved from. Engine protocol: ``t`` is not checked (a
        game calls :meth:`seek`)."""
        self._leave_fast()
        a = self._time
        fwd = t >= a
        self.render(a, t, fwd, sink, 0.0, 1.0 if fwd else -1.0)
        self._finished = (t <= 0.0) if self._reversed else (t >= self._total)
        self._rebase()
        if not self._finished:
            self._revive()
        return a

    def restart(self, include_delay: bool = False, refresh: bool = False) -> None:
        """Back to the start (values restored), playing forwards, unpaused; no callbacks.

        As GSAP's ``restart()``, the delay is skipped unless ``include_delay`` (then the
        local time goes back to 0 and the delay is waited again); either way ``on_start``
        fires when it starts again. ``refresh=True`` first calls :meth:`invalidate`: the
        attribute tweens leave their targets as they are now and read their start values
        again when they start.

        >>> from tweenlib.tween import Tween
        >>> tw = Tween(0.0, 10.0, 1.0, delay=0.5)
        >>> _ = tw.update(1.5); tw.restart(); tw.elapsed, tw.value
        (0.5, 0.0)
        >>> tw.restart(include_delay=True); tw.elapsed
        0.0
        """
        self.check_root("restart()")
        for name, flag in (("include_delay", include_delay), ("refresh", refresh)):
            if not isinstance(flag, bool):
                raise TypeError(f"{name} must be a bool, got {flag!r}")
        if self._killed:
            raise RuntimeError(f"restart() on a killed {type(self).__name__}")
        self._leave_fast()
        self._bump()
        if refresh:
            self.invalidate()
        self.render(self._time, 0.0, False, None, 0.0, -1.0)
        self._reset_tree()
        if not include_delay:
            self._time = self._delay  # just before on_start, as arriving back at it
        self._paused = self._reversed = self._finished = False
        self._set_rate()
        self._rebase()
        self._revive()

    def invalidate(self) -> None:
        """Forget the start values read from targets, here and in every nested animation
        (GSAP's ``invalidate()``): each attribute tween reads them again when it next
        renders past its start, so a restart plays from where the targets are then. The
        playhead does not move and nothing is written now.

        >>> from tweenlib.tween import PropTween
        >>> class Box: x = 0.0
        >>> box = Box()
        >>> tw = PropTween(box, {"x": 100.0}, 1.0)
        >>> _ = tw.update(1.0); box.x = 50.0
        >>> tw.invalidate(); tw.restart(); _ = tw.update(0.5); box.x  # from 50, not from 0
        75.0
        """
        self._leave_fast()
        for anim in self.walk():
            anim._forget_reads()

    def _reset_tree(self) -> None:
        for anim in self.walk():
            anim._reset_state()

    def kill(self) -> None:
        """Stop for good: no more values, no more callbacks (pending ones are dropped).

        The first kill fires ``on_interrupt`` if the animation had not reached its end
        (GSAP's ``onInterrupt``), then ``on_kill``, at once.

        >>> from tweenlib.tween import Tween
        >>> seen = []
        >>> tw = Tween(0.0, 1.0, 1.0, on_kill=lambda: seen.append("kill"),
        ...            on_interrupt=lambda: seen.append("interrupt"))
        >>> _ = tw.update(0.5); tw.kill(); tw.kill(); seen
        ['interrupt', 'kill']
        """
        self._kill_in(None, 0.0)

    def _kill_in(self, sink: Sink, key: float) -> None:
        """Kill; its ``on_interrupt`` / ``on_kill`` go to ``sink`` at ``key`` during an
        update (a kill the update causes), or fire now without one."""
        self._leave_fast()
        first = not self._killed
        interrupted = self._now_time() < self._total
        self._killed = True
        self._bump()
        if not first:
            return
        fns = [fn for fn in (self._on_interrupt if interrupted else None, self._on_kill) if fn]
        if sink is not None:
            for fn in fns:
                sink.append((key, len(sink), self, self.generation, fn))
            return
        errors: list[Exception] = []
        for fn in fns:
            try:
                fn()
            except Exception as exc:  # (both fire, as in an update; then the error)
                errors.append(exc)
        if errors:
            raise_all(errors, "kill callbacks raised")
