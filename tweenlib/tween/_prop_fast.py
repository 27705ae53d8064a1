"""An attribute tween's short per-frame paths: which frames may take them and what they
take (internal: :class:`~tweenlib.tween.PropTween` inherits :class:`FastPaths`).

A running one-play root tween at normal speed needs none of the loop bookkeeping of the
general path. Updated on its own, or by a :class:`~tweenlib.tween.Tweener` off its rows,
such a frame takes ``sync``'s short path (the general path's arithmetic, any properties,
``on_update`` allowed). Driven by a Tweener, such a tween without ``on_update`` hands its
properties to the Tweener as rows (``lean_rows``): float rows (:mod:`tweenlib.tween._lean`)
for plain float attributes, typed rows (:mod:`tweenlib.tween._typed_rows`) for any
properties whose prepared ends have columns. While it is on those rows (``on_rows``) its
local time is the clock's (``_now_time``); it leaves them (``_leave_fast``) before any
control or change, and tells its Tweener (``left_fast``), so both paths give the same
values. The end of the play, a gone target, and everything else go the general way.

``lean_ok``, ``lean_rows`` and ``on_rows`` are the tween's side of the engine protocol with
its Tweener (:mod:`tweenlib.tween.engine`): the Tweener reads ``lean_ok`` each frame
before asking for rows, and marks the tweens it drives from rows in ``on_rows``; games
neither read nor set them.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from tweenlib.tween._prop_ends import Prop, PropEnds
from tweenlib.tween._typed_rows import TypedRow
from tweenlib.tween.animation import LOOP_DUST, Sink

__all__ = ["FastPaths", "converting_writer"]


def converting_writer(prop: Prop) -> Callable[[Any], Any] | None:
    """``prop``'s writer, or None when it has none or hands back the very values the tween
    blends (``keep_type(Vector2)`` given a Vector2): then writing is ``prop.put`` alone."""
    if prop.writer is None:
        return None
    assert prop.prep is not None
    probe = prop.prep.at(0.5)
    return None if prop.writer(probe) is probe else prop.writer


class FastPaths(PropEnds):
    """The short paths of a running one-play tween (see the module docstring)."""

    __slots__ = ("_ease", "lean_ok", "on_rows")

    if TYPE_CHECKING:  # (set in PropTween.__init__)
        _ease: Callable[[float], float]
        on_rows: bool  # (engine protocol: see PropTween.__init__)
        lean_ok: bool

    def sync(self, sink: Sink) -> float:
        """A short path for a running one-play tween at normal speed (any properties,
        ``on_update`` allowed): the general path's arithmetic without its loop bookkeeping;
        everything else (the start, the end, controls) goes the general way."""
        if (
            self._repeat == 0
            and self._started
            and self._rate == 1.0
            and not (self._finished or self._killed or self._completed)
            and self._parent is None
            and self._lag is None  # (a time_scale change this update: the general path)
            and self._props
            and self._props[0].prep is not None  # (invalidated: read on the general path)
        ):
            t = self._base + (self._clock.now - self._t0)
            u, c = t - self._delay, self._cycle
            if 0.0 < u < c - LOOP_DUST * c and t != self._time:  # inside the one play
                obj = self._target(sink, self._t0 - self._base + t)
                if obj is None:
                    return 0.0  # gone: killed
                self._write(obj, self._ease(u / c))
                self._time = t
                if self._on_update is not None and sink is not None:
                    key = self._t0 - self._base + t  # the driver's time, as sync keys it
                    sink.append((key, len(sink), self, self.generation, self._on_update))
                return 0.0
        return super().sync(sink)

    def lean_rows(self) -> tuple[bool, list[Any]] | None:
        """The Tweener's per-frame rows (one per property) if this tween can take a lean
        path, as ``(typed, rows)``; else None (engine protocol: what the Tweener asks after
        a frame of the tweens it runs the general way).

        A running, non-repeating tween at normal speed without ``on_update`` qualifies.
        Plain float attributes (``x``, not ``rect.x``) take the float rows: while
        ``u = now − t_act < duration`` each writes ``(1 − e)·a + e·b`` with
        ``e = ease(u / duration)``, the same arithmetic as ``interpolate`` on floats.
        Any other properties whose prepared ends have columns (vectors, tuples, colours,
        dotted paths, writers) take the typed rows (``_typed_rows``): ``prep.at(e)`` and
        the property's own write. Everything else (the end, a gone target) goes back to
        the tween.
        """
        if (
            not self.lean_ok
            or self._parent is not None
            or not self._started
            or self._completed
            or self._killed
            or self._finished
            or self._rate != 1.0
            or not self._props
        ):
            return None
        t_act = self._t0 - self._base + self._delay  # driver time at which the loop began
        ease = self._ease
        if all(p.name is not None and p.writer is None and p.floats for p in self._props):
            return False, [
                (self, self._ref, p.name, t_act, self._cycle, *p.floats, ease, self._alive)
                for p in self._props
                if p.floats is not None
            ]  # fmt: skip
        typed = []
        for prop in self._props:
            if prop.prep is None or prop.prep.width is None:
                return None  # no column form: the general path
            typed.append(
                TypedRow(self, self._ref, prop.parts, converting_writer(prop), prop.set,
                         prop.put, t_act, self._cycle, prop.prep, ease, self._alive)
            )  # fmt: skip
        return True, typed

    def _now_time(self) -> float:
        if not self.on_rows:
            return self._time
        raw = self._base + (self._clock.now - self._t0)
        return min(max(raw, 0.0), self._total)

    def _leave_fast(self) -> None:
        if self.on_rows:
            self._time = self._now_time()
            self.on_rows = False
            if self._driver is not None:
                self._driver.left_fast(self)

    def _rebase(self) -> None:
        self._leave_fast()
        super()._rebase()
