"""``Tweener``: the once-a-frame driver holding tweens, timelines and follows.

One compensated clock (see ``clock``) advances by ``dt × time_scale`` per update (``dt``
clamped to ``max_dt`` if set); every animation maps it to its local time, so an hour of
frames stays exact and adding or pausing one animation does not disturb the others.

Per update: render every running animation to the new time, then fire the callbacks of
the update in time order. Animations added during an update (by a callback) start on the
next update; killed ones fire nothing more and stop counting in ``len()`` at once.
Finished and killed animations leave the Tweener after the update (a control that lets
one play again puts it back). ``update`` called from one of its own callbacks is refused.

Failures are isolated (see :meth:`Tweener.update`): the animation that raised is killed,
every other one finishes the frame and fires its callbacks, then the error is raised.
Targets are indexed weakly (``_targets``): an animation whose target was collected is
killed at the next update, delay or not, and nothing of it stays behind.

Overwrite policy of attribute tweens (``overwrite=``): ``"auto"`` (default) — when a tween
starts, older running tweens of the same target stop driving the properties it drives (as
GSAP's ``overwrite: "auto"``); ``"all"`` — creating it kills every other tween of that
target; ``"none"`` — they all keep writing, the last one each frame wins.

Groups and tags: a Tweener added to a Tweener is a group with its own clock (its own
``pause``, ``time_scale``, ``max_dt`` and ``kill``: "gameplay" and "UI" clocks under one
root); the root drives it with its step, and the callbacks of the whole tree fire in one
time order. An animation, follow or group added with ``tag=`` is found by ``pause(tag=)``,
``resume(tag=)``, ``kill(tag=)`` and ``tweens_of(tag=)``; those, ``tweens_of(target)`` and
``kill(target, props)`` reach into child Tweeners too.

Lean path: a running tween of plain float attributes (no repeat, no ``on_update``, normal
speed) is driven from rows ``(tween, ref, name, t_act, duration, a, b, ease, alive)``, one
per attribute: per frame one subtraction, one division, one ease call, one blend and one
``setattr`` per row — or, from
``_lean.BATCH_MIN`` rows up, the same arithmetic whole-array with numpy and only the
``setattr`` per row. It hands back to the tween for its end (exact ``end`` assigned,
``on_complete``) and whenever the tween is controlled or changed.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable, Iterator, Sequence
from typing import Any, Literal, TypeVar, overload

from tweenlib._validate import non_negative, positive
from tweenlib.tween._lean import BATCH_MIN, LeanRows
from tweenlib.tween._making import TweenMaking
from tweenlib.tween._tags import TagIndex, check_tag
from tweenlib.tween._targets import COMPACT_MIN, TargetIndex
from tweenlib.tween._typed_rows import TYPED_BATCH_MIN, TypedRows
from tweenlib.tween.animation import Animation, Sink, check_callback, check_dt
from tweenlib.tween.attr import PropTween
from tweenlib.tween.clock import Clock, Event, fire, raise_all
from tweenlib.tween.following import FollowMotion, _is_attr_goal
from tweenlib.tween.hooks import make_path_follower
from tweenlib.tween.options import OVERWRITE
from tweenlib.tween.props import check_path, check_writable, split_path
from tweenlib.typing import CurveLike, Driven

__all__ = ["OVERWRITE", "Tweener"]

AnimationT = TypeVar("AnimationT", bound=Animation)
DrivenT = TypeVar("DrivenT", bound=Driven)


class Tweener(TweenMaking):
    """Holds running animations and follows; call :meth:`update` once a frame.

    >>> class Ship: x, y = 0.0, 0.0
    >>> ship, tweener = Ship(), Tweener()
    >>> tw = tweener.to(ship, {"x": 100.0, "y": "+=50"}, 2.0)
    >>> tweener.update(1.0); (ship.x, ship.y), len(tweener)
    ((50.0, 25.0), 1)
    >>> tweener.update(5.0); (ship.x, ship.y), tw.done, len(tweener)
    ((100.0, 50.0), True, 0)
    """

    def __init__(
        self,
        *,
        max_dt: float | None = None,
        time_scale: float = 1.0,
        vectorize_from: int | Literal["auto"] | None = "auto",
    ) -> None:
        """``max_dt`` clamps each ``dt``; ``time_scale`` multiplies it. ``vectorize_from``:
        the number of lean rows of one kind from which they are computed whole-array with
        numpy rather than in a Python loop (None: never); ``"auto"`` takes where numpy wins
        on this kind of machine, per kind (64 float rows, 16 rows of other types)."""
        self._max_dt = None if max_dt is None else positive("max_dt", max_dt)
        self._scale = non_negative("time_scale", time_scale)
        if (
            vectorize_from is not None
            and vectorize_from != "auto"
            and (isinstance(vectorize_from, bool) or not isinstance(vectorize_from, int))
        ):
            raise TypeError(
                f"vectorize_from must be an int, 'auto' or None, got {vectorize_from!r}"
            )
        if isinstance(vectorize_from, int) and vectorize_from < 1:
            raise ValueError(f"vectorize_from must be >= 1 or None, got {vectorize_from!r}")
        self._clock = Clock()
        self._paused = False
        self._slow: list[Any] = []  # listed animations/follows off the lean path, in order
        given = math.inf if vectorize_from is None else vectorize_from
        floats, typed = (BATCH_MIN, TYPED_BATCH_MIN) if given == "auto" else (given, given)
        self._rows = LeanRows(float(floats))  # float rows (see _lean)
        self._typed = TypedRows(float(typed))  # rows of other types (see _typed_rows)
        self._listed: dict[int, Any] = {}
        self._listed_peak = 0  # (see _tidy: the table is copied down after mass removal)
        self._pending: list[Any] = []  # added during an update: listed after it
        self._updating = False
        self._targets = TargetIndex()
        self._batches: list[Driven] = []  # driven each update with the scaled step
        self._tags = TagIndex()
        self._driver: object | None = None  # what drives this one (a parent Tweener)
        self._frame_order: list[Any] = []  # as a group: its animations in this update
        self._added = 0
        self._unsorted = False  # _slow is kept in the order added; set when that may break

    # ------------------------------------------------------------------ state
    def __len__(self) -> int:
        """Number of animations and follows still running (killed ones never count)."""
        animations = sum(1 for anim in self._listed.values() if not anim._killed)
        return animations + sum(
            len(batch) if isinstance(batch, Tweener) else 1
            for batch in self._batches
            if not batch.killed
        )

    def stats(self) -> dict[str, int]:
        """What this Tweener holds, for tests, benchmarks and debugging overlays:
        ``animations`` listed (killed ones until the next update included), ``lean_rows``
        (per-property rows of the lean float path), ``lean_groups`` (of those rows, the
        groups computed whole-array), ``targets`` indexed, ``pending`` (added during the
        update under way), ``batches`` driven.

        >>> sorted(Tweener().stats().items())  # doctest: +NORMALIZE_WHITESPACE
        [('animations', 0), ('batches', 0), ('lean_groups', 0), ('lean_rows', 0),
         ('pending', 0), ('targets', 0)]
        """
        return {
            "animations": len(self._listed),
            "lean_rows": len(self._rows) + len(self._typed),
            "lean_groups": self._rows.groups + self._typed.groups,
            "targets": len(self._targets),
            "pending": len(self._pending),
            "batches": len(self._batches),
        }

    @property
    def time_scale(self) -> float:
        """Speed factor applied to every ``dt``."""
        return self._scale

    @time_scale.setter
    def time_scale(self, value: float) -> None:
        self._scale = non_negative("time_scale", value)

    @property
    def max_dt(self) -> float | None:
        """The clamp applied to each ``dt`` (None: no clamp)."""
        return self._max_dt

    @property
    def paused(self) -> bool:
        """True while paused."""
        return self._paused

    @property
    def time(self) -> float:
        """Seconds of (scaled) time this Tweener has run."""
        return self._clock.now

    def pause(self, tag: str | None = None) -> None:
        """Freeze every animation and follow (this Tweener's clock and its groups'); with
        ``tag``, pause only the animations, follows and groups added with that tag (here
        and in child Tweeners)."""
        label = check_tag(tag)
        if label is None:
            self._paused = True
            return
        for item in self._tagged(label):
            item.pause()

    def resume(self, tag: str | None = None) -> None:
        """Continue after :meth:`pause`; with ``tag``, resume the ones with that tag."""
        label = check_tag(tag)
        if label is None:
            self._paused = False
            return
        for item in self._tagged(label):
            item.resume()

    # ------------------------------------------------------------------ groups
    @property
    def driver(self) -> object | None:
        """The Tweener this one was added to as a group (None: it runs on its own)."""
        return self._driver

    @property
    def killed(self) -> bool:
        """Always False: a Tweener is never spent; :meth:`kill` empties it (the
        :class:`~tweenlib.typing.Driven` protocol's flag, by which a parent lets go)."""
        return False

    def bind(self, driver: object) -> None:
        """Be driven by ``driver`` (what ``driver.add(self)`` calls): from then on
        :meth:`update` is refused, ``driver`` advances this one. ``ValueError`` for itself,
        a second driver, or a Tweener this one drives (a cycle); nothing changes then."""
        if driver is None:
            raise TypeError("driver must be the Tweener that drives this one, got None")
        if driver is self:
            raise ValueError(f"a Tweener cannot be added to itself ({self!r})")
        if self._driver is driver:
            raise ValueError(f"this Tweener is already added to {driver!r}")
        if self._driver is not None:
            raise ValueError(
                f"this Tweener already belongs to another Tweener ({self._driver!r}); "
                f"a group has one parent"
            )
        node: object | None = driver
        while isinstance(node, Tweener):
            if node is self:
                raise ValueError(
                    f"{driver!r} is driven by this Tweener: adding this one to it makes a cycle"
                )
            node = node._driver
        self._driver = driver

    def unbind(self, driver: object) -> None:
        """Stop being driven by ``driver`` (a no-op for another one)."""
        if self._driver is driver:
            self._driver = None

    def drive(self, dt: float, driver: object) -> None:
        """Advance by ``dt`` as :meth:`update` does, for the bound ``driver`` only (a parent
        Tweener drives its groups within its own update instead, so that the callbacks of
        the whole tree fire in one time order)."""
        if driver is None or driver is not self._driver:
            raise RuntimeError(f"this Tweener is driven by {self._driver!r}, not {driver!r}")
        self._update(check_dt(dt))

    # ------------------------------------------------------------------ frame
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
            tw._fast = False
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
                anim._sync(sink)
            except Exception as exc:  # isolated: the others finish the frame
                failed(anim, exc)

    def _drive(self, step: float, span: tuple[float, float], frame: _Frame) -> None:
        """Drive the batches and groups by ``step``; the groups' events go to
        ``frame.sink`` keyed on this clock, whose last step is ``span``."""
        for batch in self._batches:
            if isinstance(batch, Tweener):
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

    def _tagged(self, tag: str) -> list[Any]:
        """The live animations, follows and groups with ``tag``, here and in the groups."""
        out = [item for item in self._tags.with_tag(tag) if self._holds(item)]
        for child in self._groups():
            out += child._tagged(tag)
        return out

    def _holds(self, item: Any) -> bool:
        """Whether ``item`` runs here (listed, or a group) and is not killed."""
        if isinstance(item, Tweener):
            return item._driver is self
        listed: Any = self._listed.get(id(item))
        return listed is item and not listed._killed

    def _groups(self) -> list[Tweener]:
        return [batch for batch in self._batches if isinstance(batch, Tweener)]

    @staticmethod
    def _kill_root(node: Any) -> None:
        """Kill the animation this Tweener drives that ``node`` is (or is nested in)."""
        anim = _root_of(node)
        if not anim._killed:
            anim.kill()

    def _drop_dead(self) -> None:
        """Kill the animations of the targets collected since the last update (a nested
        one is left to its parent: it ends silently when its time comes)."""
        for node in self._targets.take_dead():
            root = id(node) in self._listed and self._listed[id(node)] is node
            if root and not node._killed:
                node.kill()
        if not self._updating and (self._paused or self._scale == 0.0):
            self._tidy(self._slow)  # a frame that does not run still lets them go

    def _in_order(self, fell: list[PropTween]) -> list[Any]:
        """The general-path animations, with the tweens that fell off the lean path merged
        in, sorted by the order they were added."""
        if self._unsorted:
            self._slow.sort(key=_added)
            self._unsorted = False
        if not fell:
            return self._slow
        order = list(self._slow)
        for tw in fell:
            bisect.insort(order, tw, key=_added)
        return order

    def _tidy(self, order: list[Any]) -> None:
        """After an update: forget finished/killed ones, move eligible tweens to the lean
        path, list the ones added during the update."""
        keep = []
        for anim in order:
            if anim._killed or anim._finished:
                self._forget(anim)
                continue
            fast = anim._fast_rows() if type(anim) is PropTween and anim._lean_ok else None
            if fast is not None:
                typed, rows = fast
                anim._fast = True
                lean = self._typed if typed else self._rows
                for row in rows:
                    lean.add(row)
            else:
                keep.append(anim)
        if self._pending:
            for anim in self._pending:
                if anim._killed:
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
            self._listed_peak = len(self._listed)

    # ------------------------------------------------------------------ adding
    @overload
    def add(self, anim: AnimationT, tag: str | None = None) -> AnimationT: ...
    @overload
    def add(self, anim: DrivenT, tag: str | None = None) -> DrivenT: ...
    def add(self, anim: AnimationT | DrivenT, tag: str | None = None) -> AnimationT | DrivenT:
        """Run ``anim`` (any tween, sequence, timeline..., a ``TweenBatch`` /
        ``FollowerBatch``, or another ``Tweener`` as a group) from the next update;
        returns it. ``tag`` files it for ``pause(tag=)``, ``resume(tag=)``, ``kill(tag=)``
        and ``tweens_of(tag=)``.

        A batch or group is driven with this Tweener's step (``max_dt``, ``time_scale``
        and ``pause`` reach it) and killed by ``kill()`` (a group is emptied and stays);
        while here it refuses its own ``update`` and a second Tweener. A group keeps its
        own ``pause``, ``time_scale``, ``max_dt`` and ``kill``; adding a Tweener to
        itself or to one it drives is refused.

        >>> class Box: x = 0.0
        >>> box, root = Box(), Tweener()
        >>> ui = root.add(Tweener(time_scale=2.0), tag="ui")
        >>> tw = ui.to(box, {"x": 10.0}, 1.0)
        >>> root.update(0.25); box.x  # the group runs twice as fast
        5.0
        """
        label = check_tag(tag)
        if not isinstance(anim, Animation):
            if isinstance(anim, Driven):
                if label is not None and not callable(getattr(anim, "pause", None)):
                    raise TypeError(
                        f"tag={tag!r}: tags are for animations, follows and Tweeners; "
                        f"a {type(anim).__name__} has no pause()"
                    )
                self._add_batch(anim)
                self._tags.set(anim, label)
                return anim
            raise TypeError(
                "anim must be an Animation or a batch (TweenBatch, FollowerBatch) or a "
                f"Tweener, got {anim!r}"
            )
        if anim.parent is not None:
            raise ValueError(f"{anim!r} is nested in {type(anim.parent).__name__}; add that")
        if anim.driver is not None and anim.driver is not self:
            raise ValueError(f"{anim!r} already belongs to another Tweener")
        if anim._killed:
            raise ValueError(f"{anim!r} has been killed")
        anim._check_runnable()
        anim._driver = self
        anim._clock = self._clock
        anim._rebase()  # its local time carries on from where it is, on this clock
        self._list(anim)
        self._tags.set(anim, label)
        return anim

    def _add_batch(self, batch: DrivenT) -> DrivenT:
        if batch.killed:
            raise ValueError(f"{batch!r} has been killed")
        batch.bind(self)  # refuses a batch already driven (here or by another Tweener)
        self._batches.append(batch)
        return batch

    def _list(self, anim: Any) -> None:
        if id(anim) in self._listed:
            return
        self._listed[id(anim)] = anim
        self._listed_peak = max(self._listed_peak, len(self._listed))
        self._added += 1
        anim._order = self._added  # ties between animations at one instant: order added
        self._register(anim)
        if self._updating:
            self._pending.append(anim)
        else:
            self._slow.append(anim)

    def _register(self, anim: Any) -> None:
        """Index the attribute tweens and follows in ``anim`` by target (for tweens_of,
        kill and overwrite); also called by a Timeline given a child while it runs here."""
        nodes: Iterator[Any] = anim._walk() if isinstance(anim, Animation) else iter((anim,))
        for node in nodes:
            target = getattr(node, "target", None)
            if target is not None:
                self._targets.add(node, target)
                if isinstance(node, PropTween) and node._hook is None:
                    node._hook = self._auto_overwrite

    def _left_fast(self, tw: PropTween) -> None:
        """A tween left the lean path (a control or a change): back to the general path."""
        self._rows.left()
        self._typed.left()
        (self._pending if self._updating else self._slow).append(tw)
        self._unsorted = True

    def _relist(self, anim: Animation) -> None:
        """Called by a control that lets a finished animation of this Tweener play again."""
        if id(anim) not in self._listed and not anim._killed:
            self._list(anim)

    def _forget(self, anim: Any) -> None:
        self._listed.pop(id(anim), None)
        if anim._killed:
            self._tags.discard(anim)  # (a finished one keeps its tag: it may play again)
        nodes: Iterator[Any] = anim._walk() if isinstance(anim, Animation) else iter((anim,))
        for node in nodes:
            self._targets.remove(node)

    def follow(
        self,
        target: object,
        path: str,
        goal: object,
        method: str = "smooth_damp",
        *,
        on_arrive: Callable[[], object] | None = None,
        tolerance: float = 1e-3,
        tag: str | None = None,
        **params: Any,
    ) -> FollowMotion:
        """Move ``target.<path>`` toward ``goal`` each frame with a step-toward motion.

        ``goal``: a value, ``(other_object, "attr.path")``, or a callable read each frame.
        ``method``: ``"approach"`` (``half_life=``), ``"move_toward"``
        (``max_delta_per_second=``), ``"smooth_damp"`` (``smooth_time=``) or ``"spring"``
        (``stiffness=``/``damping=`` or ``half_life=``); see ``tweenlib.motion.make_motion``.
        ``on_arrive`` fires when within ``tolerance`` (see :class:`FollowMotion`). ``tag``
        as in :meth:`add`.

        >>> class Cam: x = 0.0
        >>> cam, tweener = Cam(), Tweener()
        >>> f = tweener.follow(cam, "x", 10.0, method="approach", half_life=0.5)
        >>> tweener.update(1.0); cam.x  # two half-lives: 3/4 of the way
        7.5
        """
        from tweenlib.motion import make_motion

        _, current = check_writable(target, path)
        label = check_tag(tag)
        tol = non_negative("tolerance", tolerance)
        check_callback("on_arrive", on_arrive)
        motion = make_motion(method, current, **params)
        if _is_attr_goal(goal):
            check_path(goal[0], goal[1])
        elif not callable(goal):
            make_motion(method, current, **params).step(0.0, goal)  # a trial: checks the goal
        fm = FollowMotion(
            target, path, goal, motion, self._clock, on_arrive=on_arrive, tolerance=tol
        )
        fm._driver = self
        self._list(fm)
        self._tags.set(fm, label)
        return fm

    def follow_path(
        self, target: object, path: CurveLike, *, tag: str | None = None, **options: Any
    ) -> Any:
        """Move ``target`` along ``path`` by arc length: a :class:`tweenlib.follow.PathFollower`
        (``speed=`` or ``duration=``, ``mode=``, ``rotate=``, ...) added to this Tweener
        (``tag`` as in :meth:`add`).

        >>> from tweenlib.curves import LinearBezier
        >>> class Ship: pos = (0.0, 0.0)
        >>> ship, tweener = Ship(), Tweener()
        >>> f = tweener.follow_path(ship, LinearBezier((0, 0), (100, 0)), speed=50.0)
        >>> tweener.update(1.0); [round(c, 9) for c in ship.pos]
        [50.0, 0.0]
        """
        # (follow sits above tween: it registers its PathFollower, see tween.hooks)
        label = check_tag(tag)
        return self.add(make_path_follower(path, target, **options), tag=label)

    # ------------------------------------------------------------------ finding, killing
    def tweens_of(self, target: object = None, *, tag: str | None = None) -> list[Any]:
        """The running attribute tweens and follows of ``target`` (nested ones included),
        here and in child Tweeners; with ``tag``, only those in animations added with that
        tag. ``tag`` alone: the running animations, follows and groups added with it."""
        label = check_tag(tag)
        if target is None:
            if label is None:
                raise TypeError("tweens_of() needs a target, a tag= or both")
            return [item for item in self._tagged(label) if not getattr(item, "done", False)]
        return [node for tweener in self._family() for node in tweener._nodes(target, label)]

    def kill(
        self,
        target: object = None,
        props: str | Sequence[str] | None = None,
        *,
        tag: str | None = None,
    ) -> int:
        """Kill everything (no argument: here and in child Tweeners, which stay, emptied),
        the tweens of ``target``, the animations added with ``tag``, or only ``props`` (a
        str or several) of the tweens of ``target``, or of every target; returns how many
        tweens/follows were killed or trimmed.

        >>> class Box: x, y = 0.0, 0.0
        >>> box, tweener = Box(), Tweener()
        >>> tw = tweener.to(box, {"x": 1.0, "y": 1.0}, 1.0)
        >>> tweener.kill(box, "y"), tw.props
        (1, ('x',))
        """
        label = check_tag(tag)
        paths = None
        if props is not None:
            names = [props] if isinstance(props, str) else list(props)
            for name in names:
                split_path(name)
            paths = set(names)
        if target is None and paths is None:
            if label is not None:
                tagged = self._tagged(label)
                for item in tagged:
                    item.kill()
                return len(tagged)
            items = list(self._listed.values())  # (pending additions are listed too)
            for item in items:
                item.kill()
            count = len(items)
            for batch in self._batches:
                killed = batch.kill()
                count += killed if isinstance(killed, int) else 1
            return count
        count = 0
        for tweener in self._family():
            for node in tweener._nodes(target, label):
                if paths is None:
                    node.kill()
                    count += 1
                elif paths & set(node.props):
                    if isinstance(node, PropTween):
                        node._drop_props(paths)
                    else:
                        node.kill()
                    count += 1
        return count

    def _nodes(self, target: object, tag: str | None) -> list[Any]:
        """The running nodes of ``target`` (None: of every target) indexed here, of the
        animations with ``tag`` (None: any)."""
        nodes = self._targets.nodes() if target is None else self._targets.of(target)
        live = [node for node in nodes if not node._killed and not node.done]
        if tag is None:
            return live
        return [node for node in live if self._tags.tag_of(_root_of(node)) == tag]

    def _family(self) -> Iterator[Tweener]:
        """This Tweener and every Tweener it drives, depth first."""
        yield self
        for child in self._groups():
            yield from child._family()

    def _auto_overwrite(self, tw: PropTween, sink: Sink, key: float) -> None:
        """``overwrite="auto"``: ``tw`` starts; older running tweens of its target stop
        driving the properties it drives (one left with none is killed, its kill callbacks
        at ``key``, the start)."""
        paths = set(tw.props)
        for other in self._targets.of(tw.target):
            if (
                other is tw
                or not isinstance(other, PropTween)
                or other._killed
                or not other._started
                or other._completed
            ):
                continue
            other._drop_props(paths, sink, key)

    def __repr__(self) -> str:
        return f"Tweener({len(self)} running, time={self._clock.now!r})"


class _Frame:
    """One update of a tree of Tweeners: the events (keyed on the root's clock), what
    reports a failure, the errors, and the groups to close after the callbacks."""

    __slots__ = ("errors", "failed", "opened", "sink")

    def __init__(
        self,
        sink: list[Event],
        failed: Callable[[Any, Exception], None],
        errors: list[Exception],
        opened: list[Tweener] | None = None,
    ) -> None:
        self.sink, self.failed, self.errors = sink, failed, errors
        self.opened: list[Tweener] = [] if opened is None else opened

    def close(self) -> None:
        for group in self.opened:
            group._close_group()


def _root_of(node: Any) -> Any:
    """The animation ``node`` is nested in at the top (``node`` itself if not nested)."""
    while isinstance(node, Animation) and node.parent is not None:
        node = node.parent
    return node


def _added(anim: Any) -> int:
    return anim._order  # type: ignore[no-any-return]
