"""``PlayheadTween``: a tween of another animation's playhead (GSAP's ``tweenTo``).

``Timeline.tween_to(position)`` and ``Timeline.tween_from_to(a, b)`` make one. At its local
time it puts the timeline's playhead at ``h = a + (b − a) × ease(p)`` (``p`` the fraction
of its loop, mirrored on yoyo loops; exactly ``a`` and ``b`` at the ends), so the timeline
plays, forwards or backwards, at the speed and with the ease of the tween; the timeline
itself stays paused. It is an animation like any other: delay, repeat, yoyo, callbacks,
reverse, seek; and it nests.

The timeline's callbacks the playhead passes fire in the update that passes them, in the
order met, keyed at the moment the playhead tween reaches them (the time found by
bisection on its eased playhead within the step), so they interleave with other
animations' callbacks by time and any split of the tween's time fires the same ones. An
ease that overshoots (``out_back``) takes the playhead past ``b`` and back within the
steps that go there; callbacks are found on the way from the playhead's place at one
update to its place at the next.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from tweenlib._validate import non_negative
from tweenlib.tween._deps import resolve_ease
from tweenlib.tween._loops import reach
from tweenlib.tween.animation import Animation, Sink
from tweenlib.tween.clock import Event
from tweenlib.typing import EaseLike

if TYPE_CHECKING:
    from typing_extensions import Unpack

    from tweenlib.tween.options import AnimationOptions

__all__ = ["PlayheadTween"]


class PlayheadTween(Animation):
    """Tween the playhead of the root animation ``anim`` from local time ``start`` (None:
    where it is when this tween starts) to ``end`` over ``duration`` seconds.

    Usually made by :meth:`Timeline.tween_to <tweenlib.tween.Timeline.tween_to>` or
    :meth:`Timeline.tween_from_to <tweenlib.tween.Timeline.tween_from_to>`.

    >>> from tweenlib.tween import Timeline, Tween
    >>> a = Tween(0.0, 10.0, 2.0)
    >>> tl = Timeline().add(a)
    >>> head = PlayheadTween(tl, 0.0, 2.0, 1.0)  # the 2 s timeline in 1 s
    >>> _ = head.update(0.5); a.value, tl.elapsed
    (5.0, 1.0)
    """

    _COMPOSITE = True  # (its loops are walked: the timeline's callbacks are its work)
    __slots__ = ("_anim", "_end", "_given_start", "_start")

    def __init__(
        self,
        anim: Animation,
        start: float | None,
        end: float,
        duration: float,
        ease: EaseLike = "linear",
        **options: Unpack[AnimationOptions],
    ) -> None:
        if not isinstance(anim, Animation):
            raise TypeError(f"anim must be an Animation, got {anim!r}")
        anim.check_root("a playhead tween")
        self._anim = anim  # (moved through its engine protocol: check_time, scrub, render)
        self._start = None if start is None else anim.check_time("start", start)
        self._given_start = self._start
        self._end = anim.check_time("end", end)
        head_ease: Callable[[float], float] = resolve_ease(ease)
        super().__init__(non_negative("duration", duration), **options)
        self._fwd_ease = head_ease

    @property
    def target(self) -> Animation:
        """The animation whose playhead this tweens."""
        return self._anim

    @property
    def start(self) -> float | None:
        """The playhead's start (None until a ``tween_to`` starts and reads it)."""
        return self._start

    @property
    def end(self) -> float:
        """The playhead's end."""
        return self._end

    def _forget_reads(self) -> None:
        self._start = self._given_start  # (tween_to: read the playhead again at the start)

    def _begin(self, sink: Sink) -> None:
        if self._start is None:  # tween_to: from wherever the playhead is when it starts
            self._start = self._anim.elapsed
        else:  # tween_from_to: the playhead jumps to its start (nothing fires)
            self._anim.scrub(self._start, None)

    def _head(self, r: float, mirrored: bool) -> float:
        """The playhead at time ``r`` into a loop: exact at the ends."""
        c = self._cycle
        p = 1.0 if c == 0.0 else min(max(r / c, 0.0), 1.0)
        if mirrored:
            p = 1.0 - p
        a = self._anim.elapsed if self._start is None else self._start
        if p <= 0.0:
            return a
        if p >= 1.0:
            return self._end
        h = a + (self._end - a) * self._eased(p, mirrored)
        return min(max(h, 0.0), self._anim.total_duration)

    def _has_children(self) -> bool:
        return True  # (loops are walked while the timeline's callbacks fire)

    def _span(
        self, k: int, r_from: float, r_to: float, fwd: bool, sink: Sink, k0: float, ks: float
    ) -> None:
        anim = self._anim
        if anim.killed:
            return
        mirrored = self._yoyo and k % 2 == 1
        h_to = self._head(r_to, mirrored)
        if sink is None:
            anim.scrub(h_to, None)
            return
        met: list[Event] = []
        h_from = anim.scrub(h_to, met)
        if not met:
            return
        sign = 1.0 if h_to >= h_from else -1.0
        start = self._loop_start(k)
        for key, _seq, node, gen, fn in sorted(met):
            r = self._when(key * sign, r_from, r_to, mirrored, sign)
            sink.append((k0 + ks * (start + r), len(sink), node, gen, fn))

    def _when(self, tau: float, r_from: float, r_to: float, mirrored: bool, sign: float) -> float:
        """The time into the loop, between ``r_from`` and ``r_to``, at which the playhead
        meets ``tau`` (moving in direction ``sign``)."""

        def head(r: float) -> float:
            return self._head(r, mirrored)

        return reach(head, tau, r_from, r_to, sign)

    def _enter_loop(self, k: int, fwd: bool, jumped: bool) -> None:
        """A plain repeat jumps the playhead back to the loop's start value (its end
        going backwards); a yoyo loop carries on from where the last one ended."""
        if self._yoyo and not jumped:
            return
        at_end = ((k % 2 == 1) == fwd) if self._yoyo else not fwd
        self._anim.scrub(self._end if at_end else self._head(0.0, False), None)

    def __repr__(self) -> str:
        return (
            f"PlayheadTween({type(self._anim).__name__}, {self._start!r} -> {self._end!r}, "
            f"{self._cycle!r}, elapsed={self._time!r})"
        )
