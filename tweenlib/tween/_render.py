"""Rendering: moving an animation's local time from ``a`` to ``b``, boundary by boundary
(internal: :class:`~tweenlib.tween.Animation` inherits it). The rules it keeps, which
instants a move has reached or taken back, which loop boundaries it crosses and when a
walk of loops may jump to the end phase, are the time model of
:mod:`tweenlib.tween.animation`; the subclasses fill in the hooks (``_span`` for
composites, ``_settle`` for leaves).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, ClassVar

from tweenlib.tween._checks import Callback
from tweenlib.tween._controls import Controls, Sink
from tweenlib.tween.clock import Event

__all__ = ["MAX_REPEATS_PER_UPDATE", "Rendering"]

#: on_repeat callbacks a repeat-forever animation fires at most in one update.
MAX_REPEATS_PER_UPDATE = 1_000


def _after_ties(sink: list[Event], n: int, key: float) -> None:
    """Move the events from ``sink[n]`` on keyed exactly at a crossed boundary's ``key`` to
    just after it: they happen as the playhead *leaves* the boundary (the boundary shows
    the loop that ends there), so they follow every event of arriving there, of any
    animation, as they do when an update ends exactly on the boundary and the next one
    leaves it. (Keys grow along the direction of play.)"""
    after = math.nextafter(key, math.inf)
    for i in range(n, len(sink)):
        event = sink[i]
        if event[0] == key:
            sink[i] = (after, *event[1:])


class Rendering(Controls):
    """The rendering every animation shares (see the module docstring)."""

    #: Composites render children per loop (a class constant: cheaper than a call).
    _COMPOSITE: ClassVar[bool] = False

    __slots__ = (
        "_k0",
        "_ks",
        "_on_complete",
        "_on_repeat",
        "_on_start",
        "_on_update",
    )

    if TYPE_CHECKING:  # (set in Animation.__init__)
        _k0: float
        _ks: float
        _on_start: Callback
        _on_update: Callback
        _on_repeat: Callback
        _on_complete: Callback

    def render(self, a: float, b: float, fwd: bool, sink: Sink, k0: float, ks: float) -> None:
        """Move local time from ``a`` to ``b`` (both in [0, total]), applying values and
        recording the callbacks crossed in ``sink`` keyed ``k0 + ks × t``; ``fwd`` tells
        the direction when ``a == b`` (engine protocol: what a parent calls on its children
        and ``sync`` on its own animation; not for games)."""
        if self._killed:
            return
        self._k0, self._ks = k0, ks  # (the keys of this render, for a kill during it)
        if fwd:
            self._forward(a, b, sink, k0, ks)
        else:
            self._backward(a, b, sink, k0, ks)
        self._time = b if b > 0.0 else 0.0

    def _emit(self, fn: Callback, t: float, sink: Sink, k0: float, ks: float) -> None:
        if fn is not None and sink is not None:
            sink.append((k0 + ks * t, len(sink), self, self.generation, fn))

    def _forward(self, a: float, b: float, sink: Sink, k0: float, ks: float) -> None:
        d = self._delay
        if b < d:
            return  # still in the delay: nothing shows yet
        starting = not self._started
        if starting:
            self._started = True
            self._begin(sink)
            if self._killed:
                return  # its target is gone: it ends silently
            self._emit(self._on_start, d, sink, k0, ks)
        completing = b >= self._total and not self._completed
        if not (self._on_repeat is not None or self._COMPOSITE):
            pass  # a leaf without on_repeat has nothing to do per loop: its value is b's
        elif self._cycle == 0.0:
            if completing:  # every play is instantaneous
                self._loops(0, 0.0, self._last, 0.0, True, sink, k0, ks)
        else:
            ka, ra = self._phase(a - d if a > d else 0.0)
            kb, rb = self._phase(b - d)
            self._loops(ka, ra, kb, rb, True, sink, k0, ks)
        if a != b or completing:
            self._settle(b, sink)
            if self._killed:
                return
            if self._on_update is not None and sink is not None:
                sink.append((k0 + ks * b, len(sink), self, self.generation, self._on_update))
        elif starting:
            self._settle(b, sink)  # started right at its time: show the start value now
        if completing:
            self._completed = True
            self._emit(self._on_complete, self._total, sink, k0, ks)

    def _backward(self, a: float, b: float, sink: Sink, k0: float, ks: float) -> None:
        # Arriving backwards at b is being just before what happens at b (module docstring):
        # on_complete at b == total and on_start at b == delay are taken back.
        d = self._delay
        self._completed = False
        if a > d or (a == d and self._started):  # there is something to take back
            if not (self._on_repeat is not None or self._COMPOSITE):
                pass
            elif self._cycle == 0.0:
                self._loops(self._last, 0.0, 0, 0.0, False, sink, k0, ks)
            else:
                ka, ra = self._phase(min(a - d, self._active))
                kb, rb = self._phase(b - d) if b > d else (0, 0.0)
                self._loops(ka, ra, kb, rb, False, sink, k0, ks)
            if a != b or self._active == 0.0:
                # At its own time a zero-length animation shows its end once reached and,
                # taken back, its start: the value of the instant before.
                self._settle(b if self._active > 0.0 else math.nextafter(d, -math.inf), sink)
                if self._killed:
                    return
                self._emit(self._on_update, b, sink, k0, ks)
        if b <= d:
            self._started = False  # playing forward again will start it again

    def _loops(
        self, ka: int, ra: float, kb: int, rb: float, fwd: bool, sink: Sink, k0: float, ks: float
    ) -> None:
        """Render from loop ``ka`` at ``ra`` to loop ``kb`` at ``rb``, boundary by boundary."""
        if ka == kb:
            self._span(ka, ra, rb, fwd, sink, k0, ks)
            return
        n0 = len(sink) if sink is not None else 0
        c = self._cycle
        edge_out, edge_in, step = (c, 0.0, 1) if fwd else (0.0, c, -1)
        self._span(ka, ra, edge_out, fwd, sink, k0, ks)
        k = ka
        if sink is not None and (self._on_repeat is not None or self._has_children()):
            # Loop by loop while loops record callbacks: two silent loops in a row (one of
            # each parity for a yoyo) mean every later one is silent too. A repeat-forever
            # animation also stops at the cap (module docstring).
            cap = MAX_REPEATS_PER_UPDATE if self._repeat == -1 else math.inf
            walked = quiet = 0
            while k != kb and quiet < 2 and walked < cap and len(sink) - n0 < cap:
                n = len(sink)
                tau = self._loop_start(k + 1 if fwd else k)
                self._emit(self._on_repeat, tau, sink, k0, ks)
                k += step
                self._enter_loop(k, fwd, False)
                self._span(k, edge_in, rb if k == kb else edge_out, fwd, sink, k0, ks)
                _after_ties(sink, n if fwd else n + (self._on_repeat is not None), k0 + ks * tau)
                walked += 1
                quiet = quiet + 1 if len(sink) == n else 0
        if k != kb:  # nothing more to fire on the way: jump to the end phase
            n = len(sink) if sink is not None else 0
            self._enter_loop(kb, fwd, True)
            self._span(kb, edge_in, rb, fwd, sink, k0, ks)
            if sink is not None:
                _after_ties(sink, n, k0 + ks * self._loop_start(kb if fwd else kb + 1))

    # hooks ------------------------------------------------------------------
    def _begin(self, sink: Sink) -> None:
        """Called once when the delay ends (attribute tweens read their start values); a
        kill it causes (an overwrite) is recorded in ``sink`` at the start's key."""

    def _span(
        self, k: int, r_from: float, r_to: float, fwd: bool, sink: Sink, k0: float, ks: float
    ) -> None:
        """Render loop ``k`` from ``r_from`` to ``r_to`` (composites render children)."""

    def _settle(self, t: float, sink: Sink) -> None:
        """Apply the value at local time ``t`` (leaves)."""

    def _has_children(self) -> bool:
        return False

    def _enter_loop(self, k: int, fwd: bool, jumped: bool) -> None:
        """Put the children in the state loop ``k`` starts from (composites)."""
