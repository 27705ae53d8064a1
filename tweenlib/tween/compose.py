"""Composition: ``Sequence``, ``Parallel``, ``Wait`` and ``Call`` (``a + b``, ``a & b``).

A composite places each child at an offset ``oᵢ`` inside its own loop; its cycle is
``max(oᵢ + totalᵢ)``. Rendering the composite over cycle-local time ``[s₀, s₁]`` renders each
child it touches over ``[s₀ − oᵢ, s₁ − oᵢ]`` clamped to the child's ``[0, totalᵢ]``, in start
order going forwards and in reverse order going backwards, so a sequence hands the time left
by one step to the next in the same frame. The composite's own ``delay``, ``repeat``,
``repeat_delay`` and ``yoyo`` apply to the whole: a yoyo loop renders its children
backwards, and each new forward loop of a plain repeat starts its children afresh.

``ease=`` eases the composite's playhead, as DOTween's ``Sequence.SetEase`` (and GSAP's
``tweenTo`` with an ease): the children see ``s = cycle × ease(r / cycle)`` at time ``r``
into the loop (``yoyo_ease`` on mirrored loops), exact at the ends and held in
``[0, cycle]`` by an ease that overshoots. The callbacks the children record at ``s`` are
put at the ``r`` where the eased playhead meets ``s`` (bisection, as ``PlayheadTween``
does), so any split of the time fires the same ones at the same times, for an ease that
is monotonic over each step.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator
from typing import TYPE_CHECKING, Any

from tweenlib._validate import non_negative
from tweenlib.easing import get
from tweenlib.tween._deps import resolve_ease
from tweenlib.tween._loops import reach
from tweenlib.tween.animation import Animation, Sink, check_callback
from tweenlib.tween.clock import Event
from tweenlib.typing import EaseLike

if TYPE_CHECKING:
    from typing_extensions import Unpack

    from tweenlib.tween.options import AnimationOptions

__all__ = ["Call", "Composite", "Parallel", "Sequence", "Wait"]


def adopt_check(
    owner: str, steps: Iterable[Any], existing: Iterable[Animation] = ()
) -> list[Animation]:
    """Validate would-be children: animations, free (no parent, no Tweener), not repeated."""
    kids: list[Animation] = []
    seen = {id(k) for k in existing}
    for i, step in enumerate(steps):
        if not isinstance(step, Animation):
            raise TypeError(f"{owner} step {i} must be an Animation, got {step!r}")
        if step.parent is not None or step.driver is not None:
            where = "another animation" if step.parent is not None else "a Tweener"
            raise ValueError(
                f"{owner} step {i} ({type(step).__name__}) already belongs to {where}"
            )
        if id(step) in seen:
            raise ValueError(f"{owner} step {i} ({type(step).__name__}) is given twice")
        seen.add(id(step))
        kids.append(step)
    return kids


class Composite(Animation):
    """Base of the animations made of child animations (internal layout and rendering).

    It drives its children through their engine protocol (:class:`~tweenlib.tween.engine.
    Nested`): ``set_parent`` when adopted, ``render`` per span; their lengths are read
    (``total_duration``) when the layout is made, and kept beside the offsets.
    """

    _COMPOSITE = True
    __slots__ = ("_kids", "_offsets", "_totals")

    def __init__(
        self,
        kids: list[Animation],
        offsets: list[float],
        ease: EaseLike | None = None,
        **options: Any,
    ) -> None:
        self._kids = kids
        self._offsets = offsets
        self._totals = [kid.total_duration for kid in kids]
        super().__init__(self._cycle_of(kids, offsets), **options)
        if ease is not None:
            fn = resolve_ease(ease)
            self._fwd_ease = None if fn is get("linear") else fn  # (linear: the plain playhead)
        for kid in kids:
            kid.set_parent(self)

    @staticmethod
    def _cycle_of(kids: list[Animation], offsets: list[float]) -> float:
        """The loop length, ``max(oᵢ + totalᵢ)``; refuses one that overflows."""
        cycle = max(
            (o + k.total_duration for o, k in zip(offsets, kids, strict=True)), default=0.0
        )
        if cycle == math.inf and all(k.total_duration < math.inf for k in kids):
            raise ValueError(
                f"the steps end past the largest float (offsets up to {max(offsets)!r})"
            )
        return cycle

    def _relayout(self) -> None:
        """Recompute offsets and cycle after a child changed length or was added; tell the
        parent."""
        self._offsets = self._layout(self._kids)
        self._totals = [kid.total_duration for kid in self._kids]
        self._set_cycle(self._cycle_of(self._kids, self._offsets))
        if self._parent is not None and isinstance(self._parent, Composite):
            self._parent._relayout()

    def _layout(self, kids: list[Animation]) -> list[float]:
        return self._offsets

    @property
    def steps(self) -> tuple[Animation, ...]:
        """The children, in start order."""
        return tuple(self._kids)

    def _children(self) -> Iterator[Animation]:
        return iter(self._kids)

    def _has_children(self) -> bool:
        return bool(self._kids)

    def _span(
        self, k: int, r_from: float, r_to: float, fwd: bool, sink: Sink, k0: float, ks: float
    ) -> None:
        start = self._loop_start(k)
        mirrored = self._yoyo and k % 2 == 1
        if self._fwd_ease is not None or (mirrored and self._back_ease is not None):
            self._eased_span(mirrored, r_from, r_to, fwd, sink, k0 + ks * start, ks)
        elif mirrored:  # a mirrored loop: cycle-local time runs c − r
            c = self._cycle
            self._render_kids(c - r_from, c - r_to, not fwd, sink, k0 + ks * (start + c), -ks)
        else:
            self._render_kids(r_from, r_to, fwd, sink, k0 + ks * start, ks)

    def _head(self, r: float, mirrored: bool) -> float:
        """The children's time at ``r`` into a loop of an eased composite."""
        c = self._cycle
        p = 1.0 if c == 0.0 or r >= c else max(r, 0.0) / c
        if mirrored:
            p = 1.0 - p
        return min(max(c * self._eased(p, mirrored), 0.0), c)

    def _eased_span(
        self, mirrored: bool, r_from: float, r_to: float, fwd: bool, sink: Sink, k0: float,
        ks: float,
    ) -> None:  # fmt: skip
        """Render the children along the eased playhead from ``r_from`` to ``r_to``; their
        callbacks go to ``sink`` at the ``r`` where the playhead meets them (``k0``, ``ks``
        map ``r`` of this loop onto the driver's clock)."""
        s_from, s_to = self._head(r_from, mirrored), self._head(r_to, mirrored)
        kids_fwd = s_to > s_from or (s_to == s_from and fwd != mirrored)
        sign = 1.0 if kids_fwd else -1.0
        if sink is None:
            self._render_kids(s_from, s_to, kids_fwd, None, 0.0, sign)
            return
        met: list[Event] = []
        self._render_kids(s_from, s_to, kids_fwd, met, 0.0, sign)

        def head(r: float) -> float:
            return self._head(r, mirrored)

        for key, _seq, node, gen, fn in sorted(met):  # (key = sign × the children's time)
            r = reach(head, key * sign, r_from, r_to, sign)
            sink.append((k0 + ks * r, len(sink), node, gen, fn))

    def _render_kids(
        self, s_from: float, s_to: float, fwd: bool, sink: Sink, k0: float, ks: float
    ) -> None:
        kids, offsets, totals = self._kids, self._offsets, self._totals
        order = range(len(kids)) if fwd else range(len(kids) - 1, -1, -1)
        lo, hi = (s_from, s_to) if fwd else (s_to, s_from)
        for i in order:
            o, total = offsets[i], totals[i]
            if o > hi or o + total < lo:
                continue  # not reached yet, or wholly behind this span (a killed child
                # renders nothing: its render returns at once)
            end = o + total  # where the child ends on this clock (rounded as the cycle is)
            # From there on the child is at its end: s − o can round just below its total
            # (0.5 − 0.30000000000000004 < 0.2), which would never let it complete.
            a = total if s_from >= end else min(max(s_from - o, 0.0), total)
            b = total if s_to >= end else min(max(s_to - o, 0.0), total)
            kids[i].render(a, b, fwd, sink, k0 + ks * o, ks)

    def _enter_loop(self, k: int, fwd: bool, jumped: bool) -> None:
        """Bring the children to the state loop ``k`` is entered in: a plain repeat jumps
        back to the loop's start (children shown at their start values, ready to start
        again), a reversed one to its end; a yoyo loop starts where the last one ended.
        The children are rendered there without callbacks."""
        if self._yoyo and not jumped:
            return
        at_end = ((k % 2 == 1) == fwd) if self._yoyo else not fwd
        if at_end:
            for kid, total in zip(self._kids, self._totals, strict=True):
                if not kid.killed:
                    kid.render(kid.elapsed, total, True, None, 0.0, 1.0)
        else:
            for kid in reversed(self._kids):
                if not kid.killed:
                    kid.render(kid.elapsed, 0.0, False, None, 0.0, -1.0)  # before its start


class Sequence(Composite):
    """Children one after another: step ``i`` starts when step ``i − 1`` ends.

    ``a + b`` is ``Sequence(a, b)``. A step that repeats forever must be the last.

    >>> from tweenlib.tween import Tween
    >>> a, b = Tween(0.0, 1.0, 1.0), Tween(10.0, 20.0, 1.0)
    >>> seq = a + b
    >>> leftover = seq.update(1.5)  # the part of dt past the end: none while it runs
    >>> a.value, b.value, leftover
    (1.0, 15.0, 0.0)
    """

    __slots__ = ()

    def __init__(
        self,
        *steps: Animation,
        ease: EaseLike | None = None,
        **options: Unpack[AnimationOptions],
    ) -> None:
        kids = adopt_check("Sequence", steps)
        super().__init__(kids, self._layout(kids), ease, **options)

    def _layout(self, kids: list[Animation]) -> list[float]:
        offsets, at = [], 0.0
        for i, kid in enumerate(kids):
            if i and kids[i - 1].total_duration == math.inf:
                raise ValueError(
                    f"Sequence step {i - 1} repeats forever, so step {i} would never start"
                )
            offsets.append(at)
            at += kid.total_duration
        return offsets


class Parallel(Composite):
    """Children all starting together; it lasts as long as the longest.

    ``a & b`` is ``Parallel(a, b)``.

    >>> from tweenlib.tween import Tween
    >>> a, b = Tween(0.0, 1.0, 1.0), Tween(0.0, 1.0, 2.0)
    >>> par = a & b
    >>> leftover = par.update(1.0)  # the part of dt past the end: none while it runs
    >>> (a.value, b.value), par.total_duration, leftover
    ((1.0, 0.5), 2.0, 0.0)
    """

    __slots__ = ()

    def __init__(
        self,
        *steps: Animation,
        ease: EaseLike | None = None,
        **options: Unpack[AnimationOptions],
    ) -> None:
        kids = adopt_check("Parallel", steps)
        super().__init__(kids, [0.0] * len(kids), ease, **options)

    def _layout(self, kids: list[Animation]) -> list[float]:
        return [0.0] * len(kids)


class Wait(Animation):
    """Nothing for ``seconds`` (a gap in a sequence).

    >>> from tweenlib.tween import Tween
    >>> (Wait(0.5) + Tween(0.0, 1.0, 1.0)).total_duration
    1.5
    """

    __slots__ = ()

    def __init__(self, seconds: Any) -> None:
        super().__init__(non_negative("seconds", seconds))

    def __repr__(self) -> str:
        return f"Wait({self._cycle!r})"


class Call(Animation):
    """Call ``fn()`` when the playhead passes it, in either direction: forwards when its
    time is reached, backwards when it is taken back (``backward=False``: forwards only).
    Zero duration.

    >>> from tweenlib.tween import Tween
    >>> seen = []
    >>> seq = Tween(0.0, 1.0, 1.0) + Call(lambda: seen.append("hi"))
    >>> leftover = seq.update(0.5)
    >>> seen
    []
    >>> leftover = seq.update(0.5)
    >>> seen
    ['hi']
    >>> seq.reverse(); leftover = seq.update(0.5)  # back over it: called again
    >>> seen
    ['hi', 'hi']
    """

    __slots__ = ("_both_ways", "_fn")

    def __init__(self, fn: Callable[[], Any], *, backward: bool = True) -> None:
        if fn is None:
            raise TypeError("fn must be callable, got None")
        if not isinstance(backward, bool):
            raise TypeError(f"backward must be a bool, got {backward!r}")
        self._fn = check_callback("fn", fn)
        self._both_ways = backward
        super().__init__(0.0)

    @property
    def backward(self) -> bool:
        """Whether playing back over it calls ``fn`` too."""
        return self._both_ways

    def _forward(self, a: float, b: float, sink: Sink, k0: float, ks: float) -> None:
        calling = b >= self._total and not self._completed
        super()._forward(a, b, sink, k0, ks)
        if calling:
            self._emit(self._fn, self._total, sink, k0, ks)

    def _backward(self, a: float, b: float, sink: Sink, k0: float, ks: float) -> None:
        # Done (reached forwards) and now taken back: the playhead passed it backwards.
        calling = self._both_ways and self._completed
        super()._backward(a, b, sink, k0, ks)
        if calling:
            self._emit(self._fn, self._total, sink, k0, ks)

    def __repr__(self) -> str:
        return f"Call({self._fn!r})"
