"""One update of a :class:`~tweenlib.tween.Tweener`: its step, its rendering, and what it
tidies after (internal: the Tweener inherits it).

An update takes the step of this clock (``dt`` clamped to ``max_dt``, times
``time_scale``; nothing when paused), kills the animations of the targets collected since
the last one, then renders in this order: the lean rows (``_lean``, ``_typed_rows``), the
general-path animations in the order they were added (with the tweens that fell off the
lean rows merged in), the batches and the child Tweeners (groups). A group renders within
its parent's update (``_render_group``) on its own clock; its events join the parent's,
their keys mapped from the group's clock onto the parent's step, so the callbacks of the
whole tree fire once, in time order, after the rendering. Then each Tweener of the tree
tidies (``_tidy``): finished and killed animations leave, tweens that can go lean join
the rows, the animations added during the update are listed, killed batches are let go.

Failures are isolated: an animation that raises is killed (its callbacks still pending in
the update dropped) and the others finish the frame; the errors are raised at the end.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from tweenlib.tween._targets import COMPACT_MIN
from tweenlib.tween.animation import check_dt
from tweenlib.tween.attr import PropTween
from tweenlib.tween.clock import Clock, Event, fire, raise_all

if TYPE_CHECKING:
    from tweenlib.tween._lean import LeanRows
    from tweenlib.tween._targets import TargetIndex
    from tweenlib.tween._typed_rows import TypedRows
    from tweenlib.typing import Driven

__all__ = ["FrameUpdate"]


class FrameUpdate:
    """The update of :class:`~tweenlib.tween.Tweener` (see the module docstring)."""

    if TYPE_CHECKING:  # (set in Tweener.__init__)
        _max_dt: float | None
        _scale: float
        _clock: Clock
        _paused: bool
        _slow: list[Any]
        _rows: LeanRows
        _typed: TypedRows
        _listed: dict[int, Any]
        _orders: dict[int, int]
        _listed_peak: int
        _pending: list[Any]
        _updating: bool
        _targets: TargetIndex
        _batches: list[Driven]
        _driver: object | None
        _frame_order: list[Any]
        _unsorted: bool

        def _forget(self, anim: Any) -> None: ...
        @staticmethod
        def _kill_root(node: Any) -> None: ...

    def update(self, dt: float) -> None:
        """Advance everything by ``dt`` seconds (clamped to ``max_dt``, times ``time_scale``).

        ``dt`` must be finite and >= 0; ``dt == 0`` changes nothing. Animations whose
        target was collected since the last update are killed first (delayed ones too).
        Child Tweeners (groups) take the scaled step, apply their own ``max_dt``,
        ``time_scale`` and pause, and their callbacks fire with this update's, in time
        order.

        Failures are isolated: an animation that raises (a write its target refuses, a
        start value that is not finite, a ``follow`` goal that raises, a callback) is
        killed, its callbacks still pending in this update are dropped, and every other
        animation finishes the frame and fires its callbacks in time order. Then the error
        is raised from here with its own traceback; several errors of one update come as
        an ``ExceptionGroup`` (Python 3.11+), or on 3.10 as the first with the others
        chained as its ``__context__``. The next update runs normally.

        Calling ``update`` from one of its own callbacks raises ``RuntimeError`` (that
        callback fails; see above), and so does calling it on a group (its parent drives
        it). Callbacks may add, kill and control animations: additions run from the next
        update, kills take effect at once.
        """
        dt = check_dt(dt)
        if self._driver is not None:
            raise RuntimeError(f"this Tweener is a group driven by {self._driver!r}; update that")
        self._update(dt)

    def _update(self, dt: float) -> None:
        if self._updating:
            raise RuntimeError(
                "Tweener.update() called from inside its own update (from a callback?); "
                "callbacks may add, kill and control animations, not update the Tweener"
            )
        step = self._step_of(dt)
        if step is None:
            return
        before = self._clock.now
        now = self._clock.advance(step)
        sink: list[Event] = []
        errors: list[Exception] = []

        def failed(anim: Any, exc: Exception) -> None:
            errors.append(exc)
            self._kill_root(anim)

        self._updating = True
        order = self._slow
        frame = None
        try:
            order = self._run_rows(now, failed)
            self._render(order, sink, failed)
            if self._batches:
                frame = _Frame(sink, failed, errors)
                self._drive(step, (before, now), frame)
            if sink:
                fire(sink, failed)
        finally:  # (also on KeyboardInterrupt: nothing may be left unlisted)
            self._updating = False
            self._tidy(order)
            if frame is not None:
                frame.close()
        if errors:
            raise_all(errors, "animations raised in one Tweener update")

    def _step_of(self, dt: float) -> float | None:
        """This update's step on this clock (``dt`` clamped and scaled), or None when
        nothing moves; the dead targets' animations are killed first. Refuses a step that
        takes the clock past the largest float."""
        if self._max_dt is not None and dt > self._max_dt:
            dt = self._max_dt
        if self._targets.has_dead:
            self._drop_dead()
        if dt == 0.0 or self._paused or self._scale == 0.0:
            return None
        step = dt * self._scale
        if self._clock.now + step == math.inf:
            raise ValueError(
                f"dt={dt!r} (times time_scale {self._scale!r}) takes the Tweener's clock past "
                f"the largest float (it is at {self._clock.now!r}); nothing was changed"
            )
        return step

    def _run_rows(self, now: float, failed: Callable[[Any, Exception], None]) -> list[Any]:
        """Write the lean rows; return the general-path animations in the order added."""
        broken: list[tuple[PropTween, Exception]] = []
        fell = self._rows.run(now, broken)
        if self._typed:
            fell += self._typed.run(now, broken)
        for tw in fell:
            tw.on_rows = False  # (engine protocol: the Tweener marks its rows' tweens)
        for tw, exc in broken:
            failed(tw, exc)
        return self._in_order(fell)

    @staticmethod
    def _render(
        order: list[Any], sink: list[Event], failed: Callable[[Any, Exception], None]
    ) -> None:
        """Render the general-path animations to this clock's time; events go to ``sink``."""
        for anim in order:  # in the order added: equal-time events keep that order
            try:
                anim.sync(sink)  # (engine protocol: Runnable)
            except Exception as exc:  # isolated: the others finish the frame
                failed(anim, exc)

    def _drive(self, step: float, span: tuple[float, float], frame: _Frame) -> None:
        """Drive the batches and groups by ``step``; the groups' events go to
        ``frame.sink`` keyed on this clock, whose last step is ``span``."""
        for batch in self._batches:
            if isinstance(batch, FrameUpdate):  # a group (Tweener is the only FrameUpdate)
                batch._render_group(step, span, frame)
                continue
            try:
                batch.drive(step, self)
            except Exception as exc:
                frame.errors.append(exc)
                batch.kill()

    def _render_group(self, step: float, span: tuple[float, float], frame: _Frame) -> None:
        """As a group: advance by the parent's ``step``; the events join the parent's,
        their keys mapped from this clock onto the parent's ``span``."""
        try:
            own = self._step_of(step)
        except ValueError as exc:
            frame.errors.append(exc)
            return
        if own is None:
            return
        c0 = self._clock.now
        c1 = self._clock.advance(own)
        self._updating = True
        frame.opened.append(self)
        self._frame_order = self._slow
        mine: list[Event] = []
        here = _Frame(mine, frame.failed, frame.errors, frame.opened)
        self._frame_order = self._run_rows(c1, frame.failed)
        self._render(self._frame_order, mine, frame.failed)
        if self._batches:
            self._drive(own, (c0, c1), here)
        p0, p1 = span
        ratio = (p1 - p0) / (c1 - c0) if c1 > c0 else 0.0  # (a step lost in rounding)
        sink = frame.sink
        for key, _seq, anim, gen, fn in mine:
            sink.append((p0 + (key - c0) * ratio, len(sink), anim, gen, fn))

    def _close_group(self) -> None:
        """After the parent's update: as at the end of an update of its own."""
        self._updating = False
        order, self._frame_order = self._frame_order, []
        self._tidy(order)

    def _drop_dead(self) -> None:
        """Kill the animations of the targets collected since the last update (a nested
        one is left to its parent: it ends silently when its time comes)."""
        for node in self._targets.take_dead():
            root = id(node) in self._listed and self._listed[id(node)] is node
            if root and not node.killed:
                node.kill()
        if not self._updating and (self._paused or self._scale == 0.0):
            self._tidy(self._slow)  # a frame that does not run still lets them go

    def _in_order(self, fell: list[PropTween]) -> list[Any]:
        """The general-path animations, with the tweens that fell off the lean path merged
        in, sorted by the order they were added."""
        if not (self._unsorted or fell):
            return self._slow
        orders = self._orders

        def added(anim: Any) -> int:
            return orders[id(anim)]

        if self._unsorted:
            self._slow.sort(key=added)
            self._unsorted = False
        if not fell:
            return self._slow
        order = list(self._slow)
        for tw in fell:
            bisect.insort(order, tw, key=added)
        return order

    def _tidy(self, order: list[Any]) -> None:
        """After an update: forget finished/killed ones, move eligible tweens to the lean
        path, list the ones added during the update."""
        keep = []
        for anim in order:
            # (the one private read across classes left, of every listed item each frame:
            # the killed and done properties would be two calls; docs/architecture.md,
            # "Engine protocols")
            if anim._killed or anim._finished:
                self._forget(anim)
                continue
            fast = anim.lean_rows() if type(anim) is PropTween and anim.lean_ok else None
            if fast is not None:  # (engine protocol: PropTween's lean_ok, lean_rows, on_rows)
                typed, rows = fast
                anim.on_rows = True
                lean = self._typed if typed else self._rows
                for row in rows:
                    lean.add(row)
            else:
                keep.append(anim)
        if self._pending:
            for anim in self._pending:
                if anim.killed:
                    self._forget(anim)
                else:
                    keep.append(anim)
            self._pending = []
            self._unsorted = True
        self._slow = keep
        self._rows.settle()
        self._typed.settle()
        if self._batches and any(batch.killed for batch in self._batches):
            for batch in self._batches:
                if batch.killed:
                    batch.unbind(self)  # (a killed batch takes no more steps: let it go)
            self._batches = [batch for batch in self._batches if not batch.killed]
        if self._listed_peak >= COMPACT_MIN and len(self._listed) * 4 < self._listed_peak:
            self._listed = dict(self._listed)  # dicts keep their size after deletions
            self._orders = dict(self._orders)
            self._listed_peak = len(self._listed)


class _Frame:
    """One update of a tree of Tweeners: the events (keyed on the root's clock), what
    reports a failure, the errors, and the groups to close after the callbacks."""

    __slots__ = ("errors", "failed", "opened", "sink")

    def __init__(
        self,
        sink: list[Event],
        failed: Callable[[Any, Exception], None],
        errors: list[Exception],
        opened: list[FrameUpdate] | None = None,
    ) -> None:
        self.sink, self.failed, self.errors = sink, failed, errors
        self.opened: list[FrameUpdate] = [] if opened is None else opened

    def close(self) -> None:
        for group in self.opened:
            group._close_group()
