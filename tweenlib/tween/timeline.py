"""``Timeline``: children placed at explicit times, with labels and GSAP's position parameter.

``add(anim, at=...)`` places ``anim`` (its time 0) at a position in the timeline's loop, in
GSAP's grammar (see ``_position`` for the whole table):

============== ==========================================================
``at``         position
============== ==========================================================
``None``       the end of the timeline (its latest child end; 0 at first)
``1.5``        absolute seconds
``"+=0.2"``    the timeline's end + 0.2 (``"-=0.1"``: 0.1 before it)
``"<"``        the start of the child added last (``"<0.3"``, ``"<-0.1"`` offset from it)
``">"``        the end of the child added last (``">0.3"``, ``">-0.1"``)
``"intro"``    the label ``intro`` (``"intro+=0.5"``, ``"intro-=0.5"`` offset from it)
``"-=25%"``    25% of the child being added before the end (``"<50%"``: halfway into
               the child added last)
============== ==========================================================

A position that works out below 0, a label that does not exist (the closest are
suggested) and a string outside the grammar raise ``ValueError``; the timeline is left as
it was. ``to``, ``from_``, ``from_to``, ``set`` and ``call`` make the child and add it in
one call; every one of them returns the timeline, so calls chain. ``seek``, ``play``,
``reverse`` and ``tween_to`` take labels as well as times.
"""

from __future__ import annotations

import bisect
from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING, Any

from tweenlib._validate import suggest
from tweenlib.tween._loops import reach
from tweenlib.tween._position import Layout, Position, check_label_name, resolve
from tweenlib.tween.animation import Animation
from tweenlib.tween.attr import PropTween
from tweenlib.tween.compose import Call, Composite, adopt_check
from tweenlib.tween.options import PROP_OPTIONS
from tweenlib.tween.playhead import PlayheadTween
from tweenlib.tween.stagger import StaggerLike, TweenGroup, is_target_list, tween_group
from tweenlib.typing import EaseLike

if TYPE_CHECKING:  # typeshed knows typing_extensions; at run time it need not be installed
    from typing_extensions import Unpack

    from tweenlib.tween.options import AnimationOptions, PropTweenOptions

__all__ = ["Timeline"]


class Timeline(Composite):
    """Animations at chosen times; nests, repeats and yoyos like any animation.

    >>> from tweenlib.tween import Tween
    >>> a, b = Tween(0.0, 1.0, 1.0), Tween(0.0, 1.0, 1.0)
    >>> tl = Timeline().add(a).label("mid", at=0.5).add(b, at="mid+=0.25")
    >>> leftover = tl.update(1.0)  # the part of dt past the end: none while it runs
    >>> b.value, tl.total_duration, leftover
    (0.25, 1.75, 0.0)
    >>> [(start, type(child).__name__) for start, child in tl]
    [(0.0, 'Tween'), (0.75, 'Tween')]
    """

    __slots__ = ("_labels", "_recent", "_recent_start")

    def __init__(
        self, *, ease: EaseLike | None = None, **options: Unpack[AnimationOptions]
    ) -> None:
        super().__init__([], [], ease, **options)
        self._labels: dict[str, float] = {}
        self._recent: Animation | None = None  # the child added last ("<" and ">")
        self._recent_start = 0.0

    # ------------------------------------------------------------------ layout
    @property
    def labels(self) -> dict[str, float]:
        """Label name -> time (a copy)."""
        return dict(self._labels)

    def __iter__(self) -> Iterator[tuple[float, Animation]]:
        """``(start, child)`` pairs in start order: the layout, for a program to read."""
        return iter(list(zip(self._offsets, self._kids, strict=True)))

    def start_of(self, child: Animation) -> float:
        """The time in this timeline's loop at which ``child`` starts."""
        for start, kid in zip(self._offsets, self._kids, strict=True):
            if kid is child:
                return start
        raise ValueError(f"child {child!r} is not in this timeline")

    def _layout_now(self) -> Layout:
        """What positions are measured from (see ``_position``)."""
        recent, start = self._recent, self._recent_start
        end = self._cycle
        if recent is None:
            recent_end = recent_total = 0.0
        else:
            recent_total = recent.total_duration
            recent_end = start + recent_total
            if recent_end == float("inf"):  # GSAP: an endless child's first play
                recent_end = start + recent.delay + recent.duration
        if end == float("inf") and recent is not None:
            end = start + recent.delay + recent.duration  # (GSAP's clip of an endless end)
        return Layout(end, start, recent_end, recent_total, self._labels)

    def add(self, anim: Animation, at: Position | None = None) -> Timeline:
        """Place ``anim`` at position ``at`` (see the module docstring); returns ``self``."""
        (kid,) = adopt_check("Timeline", [anim], self._kids)
        start = resolve(at, self._layout_now(), kid.total_duration)
        i = bisect.bisect_right(self._offsets, start)
        offsets = [*self._offsets[:i], start, *self._offsets[i:]]
        cycle = self._cycle_of([*self._kids, kid], [*self._offsets, start])
        if self._repeat == -1 and cycle == 0.0:
            pass  # checked when it runs: an empty-so-far forever timeline is still being built
        elif cycle == float("inf") and self._repeat != 0:
            raise ValueError(
                f"Timeline with repeat={self._repeat} cannot hold an endless {anim!r}"
            )
        else:
            self._lengths(cycle)  # (refuses a total that overflows, before any change)
        self._kids.insert(i, kid)
        self._offsets = offsets
        kid.set_parent(self)
        self._recent, self._recent_start = kid, start
        self._relayout()
        self._grew(kid)
        return self

    def label(self, name: str, at: Position | None = None) -> Timeline:
        """Name a time (default: the timeline's end) for ``add(..., at=name)``, ``seek``,
        ``tween_to``...; returns ``self``."""
        name = check_label_name(name)
        self._labels[name] = resolve(at, self._layout_now(), None)
        return self

    # ------------------------------------------------------------------ children in one call
    def _prop_tween(
        self, call: str, target: object, props: Any, duration: Any, mode: str, start: Any,
        options: dict[str, Any], stagger: StaggerLike | None = None,
    ) -> PropTween | TweenGroup:  # fmt: skip
        for name in options:
            if name == "overwrite":
                raise TypeError(
                    f"{call}() takes no overwrite: a timeline's tweens overwrite as the "
                    'Tweener running the timeline does ("auto")'
                )
            if name not in PROP_OPTIONS:
                close = suggest(name, PROP_OPTIONS, cutoff=0.6)
                hint = f"; did you mean {close}?" if close else f"; options: {list(PROP_OPTIONS)}"
                raise TypeError(f"{call}() got an unknown option {name!r}{hint}")
        if stagger is not None or is_target_list(target):  # several targets: one group
            return tween_group(
                target, props, duration, stagger=stagger, mode=mode, start_props=start, **options
            )
        return PropTween(target, props, duration, mode=mode, start_props=start, **options)

    def to(
        self,
        target: object,
        props: dict[str, Any],
        duration: float,
        at: Position | None = None,
        *,
        stagger: StaggerLike | None = None,
        **options: Unpack[PropTweenOptions],
    ) -> Timeline:
        """Add a tween of ``target``'s attributes to ``props`` at ``at`` (GSAP's
        ``tl.to``); the options are :class:`~tweenlib.tween.PropTween`'s. Several targets
        (a list or tuple) or ``stagger=`` add one :class:`~tweenlib.tween.TweenGroup`, as
        ``Tweener.to`` makes. Returns ``self``.

        >>> class Box: x = 0.0
        >>> box = Box()
        >>> tl = Timeline().to(box, {"x": 10.0}, 1.0).to(box, {"x": 0.0}, 1.0, at="-=0.5")
        >>> [start for start, _ in tl], tl.total_duration
        ([0.0, 0.5], 1.5)
        """
        tween = self._prop_tween("to", target, props, duration, "to", None, dict(options), stagger)
        return self.add(tween, at)

    def from_(
        self,
        target: object,
        props: dict[str, Any],
        duration: float,
        at: Position | None = None,
        *,
        stagger: StaggerLike | None = None,
        **options: Unpack[PropTweenOptions],
    ) -> Timeline:
        """Add a tween of ``target``'s attributes from ``props`` to the values they hold
        when it starts, at ``at`` (several targets or ``stagger=`` as in :meth:`to`);
        returns ``self``."""
        opts = dict(options)
        tween = self._prop_tween("from_", target, props, duration, "from", None, opts, stagger)
        return self.add(tween, at)

    def from_to(
        self,
        target: object,
        start_props: dict[str, Any],
        end_props: dict[str, Any],
        duration: float,
        at: Position | None = None,
        *,
        stagger: StaggerLike | None = None,
        **options: Unpack[PropTweenOptions],
    ) -> Timeline:
        """Add a tween of ``target``'s attributes from ``start_props`` to ``end_props`` at
        ``at`` (several targets or ``stagger=`` as in :meth:`to`); returns ``self``."""
        tween = self._prop_tween(
            "from_to", target, end_props, duration, "from_to", start_props, dict(options), stagger
        )
        return self.add(tween, at)

    def set(
        self, target: object, props: dict[str, Any], at: Position | None = None, **options: Any
    ) -> Timeline:
        """Set ``target``'s attributes to ``props`` at ``at`` (a zero-length tween: the
        values once the playhead reaches its time, the ones before when taken back);
        returns ``self``."""
        return self.add(self._prop_tween("set", target, props, 0.0, "to", None, options), at)

    def call(
        self, fn: Callable[[], object], at: Position | None = None, *, backward: bool = True
    ) -> Timeline:
        """Call ``fn()`` when the playhead passes ``at`` (both ways unless
        ``backward=False``: see :class:`~tweenlib.tween.Call`); returns ``self``."""
        return self.add(Call(fn, backward=backward), at)

    # ------------------------------------------------------------------ playback
    def check_time(self, name: str, value: Any) -> float:
        """A number is a local time (as ``elapsed``: the delay included); a string is a
        position (a label, ``"intro+=0.5"``...) in the first loop, after the delay."""
        if not isinstance(value, str):
            return super().check_time(name, value)
        t = self._delay + self._local_of(resolve(value, self._layout_now(), None))
        if t > self._total:
            raise ValueError(
                f"{name}={value!r} resolves to {t!r}, past total_duration {self._total!r}"
            )
        return t

    def _local_of(self, s: float) -> float:
        """The time into the first loop at which the (eased) playhead shows the children's
        time ``s``: ``s`` itself without an ease, else found by bisection (the ease taken
        as monotonic)."""
        c = self._cycle
        if self._fwd_ease is None or s <= 0.0 or s >= c:
            return s
        return reach(lambda r: self._head(r, False), s, 0.0, c, 1.0)

    def tween_to(
        self,
        position: Position,
        duration: float | None = None,
        ease: EaseLike = "linear",
        **options: Unpack[AnimationOptions],
    ) -> PlayheadTween:
        """Pause this timeline and return a tween of its playhead from where it is (when
        the tween starts) to ``position`` (a label or a time), GSAP's ``tweenTo``.

        ``duration`` defaults to the distance in timeline seconds over ``time_scale``.
        While this timeline runs in a Tweener the tween is added to it; else update the
        tween yourself. The timeline's callbacks fire as the playhead passes them.

        >>> from tweenlib.tween import Tween, Tweener
        >>> a = Tween(0.0, 10.0, 2.0)
        >>> tl, tweener = Timeline().add(a).label("half", at=1.0), Tweener()
        >>> _ = tweener.add(tl)
        >>> head = tl.tween_to("half", 0.5, "out_quad")
        >>> tweener.update(0.5); a.value, tl.paused, head.done
        (5.0, True, True)
        """
        self.check_root("tween_to()")
        end = self.check_time("position", position)
        length = self._head_duration(duration, abs(end - self._now_time()))
        return self._head_tween(None, end, length, ease, dict(options))

    def tween_from_to(
        self,
        from_position: Position,
        to_position: Position,
        duration: float | None = None,
        ease: EaseLike = "linear",
        **options: Unpack[AnimationOptions],
    ) -> PlayheadTween:
        """As :meth:`tween_to`, with the playhead jumping to ``from_position`` when the
        tween starts (GSAP's ``tweenFromTo``)."""
        self.check_root("tween_from_to()")
        start = self.check_time("from_position", from_position)
        end = self.check_time("to_position", to_position)
        length = self._head_duration(duration, abs(end - start))
        return self._head_tween(start, end, length, ease, dict(options))

    def _head_duration(self, duration: Any, distance: float) -> float:
        if duration is not None:
            return duration  # type: ignore[no-any-return]  # (checked by the tween)
        if self._scale == 0.0:
            raise ValueError(
                "duration: the timeline's time_scale is 0, so it has no natural duration; "
                "give duration="
            )
        return distance / self._scale

    def _head_tween(
        self, start: float | None, end: float, duration: float, ease: EaseLike, options: Any
    ) -> PlayheadTween:
        head = PlayheadTween(self, start, end, duration, ease, **options)
        self.pause()
        if self._driver is not None:
            self._driver.add(head)
        return head

    # ------------------------------------------------------------------ internals
    def _layout(self, kids: list[Animation]) -> list[float]:
        return self._offsets

    def _set_cycle(self, cycle: float) -> None:
        if self._repeat == -1 and cycle == 0.0:
            # An empty forever timeline is allowed while it is built; update() refuses it.
            self._cycle, self._plays, self._last = 0.0, float("inf"), 0
            self._period = self._rd
            self._active = self._total = float("inf")
            return
        super()._set_cycle(cycle)
