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

This module holds the Tweener's state and what adds to it (``add``, ``follow``,
``follow_path``); the class inherits the rest from one module per concept: the making
calls ``to``/``from_``/``from_to``/``quick_to`` (``_making``), the per-frame update and
rendering (``_frame``), finding and killing by target and tag with the overwrite policy
(``_finding``), and being driven as a group by another Tweener (``_driven_group``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from typing import Any, Literal, TypeVar, overload

from tweenlib._validate import non_negative, positive
from tweenlib.tween._driven_group import DrivenGroup
from tweenlib.tween._finding import TweenFinding
from tweenlib.tween._frame import FrameUpdate
from tweenlib.tween._lean import BATCH_MIN, LeanRows
from tweenlib.tween._making import TweenMaking
from tweenlib.tween._tags import TagIndex, check_tag
from tweenlib.tween._targets import TargetIndex
from tweenlib.tween._typed_rows import TYPED_BATCH_MIN, TypedRows
from tweenlib.tween.animation import Animation, check_callback
from tweenlib.tween.attr import PropTween
from tweenlib.tween.clock import Clock
from tweenlib.tween.engine import Runnable
from tweenlib.tween.following import FollowMotion, is_attr_goal
from tweenlib.tween.hooks import make_path_follower
from tweenlib.tween.options import OVERWRITE
from tweenlib.tween.props import check_path, check_writable
from tweenlib.typing import CurveLike, Driven

__all__ = ["OVERWRITE", "Tweener"]

AnimationT = TypeVar("AnimationT", bound=Animation)
DrivenT = TypeVar("DrivenT", bound=Driven)


class Tweener(TweenFinding, TweenMaking, FrameUpdate, DrivenGroup):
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
        self._listed: dict[int, Runnable] = {}
        self._orders: dict[int, int] = {}  # id -> when listed (ties in time go by it)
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
        animations = sum(1 for anim in self._listed.values() if not anim.killed)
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
        if anim.killed:
            raise ValueError(f"{anim!r} has been killed")
        anim.attach(self, self._clock)  # its local time carries on, on this clock
        self._list(anim)
        self._tags.set(anim, label)
        return anim

    def _add_batch(self, batch: DrivenT) -> DrivenT:
        if batch.killed:
            raise ValueError(f"{batch!r} has been killed")
        batch.bind(self)  # refuses a batch already driven (here or by another Tweener)
        self._batches.append(batch)
        return batch

    def _list(self, anim: Runnable) -> None:
        if id(anim) in self._listed:
            return
        self._listed[id(anim)] = anim
        self._listed_peak = max(self._listed_peak, len(self._listed))
        self._added += 1
        self._orders[id(anim)] = self._added  # ties at one instant: the order added
        self.register(anim)
        if self._updating:
            self._pending.append(anim)
        else:
            self._slow.append(anim)

    # ------------------------------------------------------------------ engine protocol
    # (tweenlib.tween.engine.Driver: what the animations run here call; not for games)
    def register(self, anim: object) -> None:
        """Index the attribute tweens and follows in ``anim`` by target (for tweens_of,
        kill and overwrite): what adding calls, and a Timeline running here given a child
        (engine protocol)."""
        nodes: Iterator[Any] = anim.walk() if isinstance(anim, Animation) else iter((anim,))
        for node in nodes:
            target = getattr(node, "target", None)
            if target is not None:
                self._targets.add(node, target)
                if isinstance(node, PropTween) and node.overwrite_hook is None:
                    node.overwrite_hook = self._auto_overwrite

    def left_fast(self, tween: Runnable) -> None:
        """``tween`` left the lean path (a control or a change): back to the general path
        (engine protocol)."""
        self._rows.left()
        self._typed.left()
        (self._pending if self._updating else self._slow).append(tween)
        self._unsorted = True

    def relist(self, anim: Runnable) -> None:
        """A control let a finished animation of this Tweener play again: list it again
        (engine protocol)."""
        if id(anim) not in self._listed and not anim.killed:
            self._list(anim)

    def _forget(self, anim: Runnable) -> None:
        self._listed.pop(id(anim), None)
        self._orders.pop(id(anim), None)
        if anim.killed:
            self._tags.discard(anim)  # (a finished one keeps its tag: it may play again)
        nodes: Iterator[Any] = anim.walk() if isinstance(anim, Animation) else iter((anim,))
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
        if is_attr_goal(goal):
            check_path(goal[0], goal[1])
        elif not callable(goal):
            make_motion(method, current, **params).step(0.0, goal)  # a trial: checks the goal
        fm = FollowMotion(
            target, path, goal, motion, self._clock, on_arrive=on_arrive, tolerance=tol
        )
        fm.attach(self, self._clock)
        self._list(fm)
        self._tags.set(fm, label)
        return fm

    def follow_path(
        self, target: object, path: CurveLike, *, tag: str | None = None, **options: Any
    ) -> Animation:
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

    def __repr__(self) -> str:
        return f"Tweener({len(self)} running, time={self._clock.now!r})"
