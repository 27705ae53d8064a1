"""``FollowMotion``: an attribute stepped toward a goal each frame by a ``tweenlib.motion``
stepper (what :meth:`Tweener.follow` returns).

Each update, with ``dt`` the frame time on the Tweener's clock times ``time_scale``::

    goal  = the goal value | other.<path> | goal()        (read every frame)
    value = motion.step(dt, goal)                           (exact, frame-rate independent)
    target.<path> = value

``on_arrive`` fires when ``motion.arrived(tolerance)`` becomes true, once per arrival (it
re-arms when the value leaves the tolerance again). A follow runs until killed, or until
its target (or the object its goal is read from) is gone. A goal read as NaN or infinite
raises ``ValueError`` on that frame before anything is written (in a Tweener: the follow
is killed and the error raised after the frame, see :class:`Tweener`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any, TypeGuard

from tweenlib._validate import is_finite_value, non_negative
from tweenlib.tween.clock import Clock
from tweenlib.tween.engine import Driver, Sink
from tweenlib.tween.props import (
    check_path,
    check_writable,
    get_path,
    has_alive,
    make_ref,
    set_path,
    watches_alive,
    writer_for,
)

if TYPE_CHECKING:  # (the engine loads tweenlib.motion only when a follow is made)
    from tweenlib.motion import Motion

__all__ = ["FollowMotion", "is_attr_goal"]


class FollowMotion:
    """Drive ``target.<path>`` toward a goal with a motion stepper (see the module doc).

    Made by :meth:`Tweener.follow`:

    >>> from tweenlib.tween import Tweener
    >>> class Ship: x = 0.0
    >>> ship, tweener = Ship(), Tweener()
    >>> f = tweener.follow(ship, "x", 5.0, method="move_toward", max_delta_per_second=2.0)
    >>> tweener.update(1.0); ship.x, f.done
    (2.0, False)
    """

    __slots__ = (
        "__weakref__",
        "_alive",
        "_arrived",
        "_clock",
        "_driver",
        "_finished",
        "_goal",
        "_goal_parts",
        "_goal_ref",
        "_killed",
        "_last",
        "_motion",
        "_name",
        "_on_arrive",
        "_parts",
        "_path",
        "_paused",
        "_read_goal",
        "_ref",
        "_scale",
        "_tolerance",
        "_writer",
        "generation",
    )

    def __init__(
        self,
        target: object,
        path: str,
        goal: Any,
        motion: Motion[Any],
        clock: Clock,
        *,
        on_arrive: Callable[[], Any] | None,
        tolerance: float,
    ) -> None:
        self._parts, _ = check_writable(target, path)
        self._path = path
        self._goal: Any = goal
        self._goal_ref: Callable[[], Any] | None = None
        self._goal_parts: tuple[str, ...] = ()
        if is_attr_goal(goal):
            self._goal_parts, _ = check_path(goal[0], goal[1])
            self._goal_ref = make_ref(goal[0])
        self._read_goal = self._goal_ref is not None or callable(goal)  # else a fixed value
        self._name = path if len(self._parts) == 1 else None  # a plain attribute: setattr
        self._motion = motion
        self._clock = clock
        self._last = clock.now
        self._on_arrive = on_arrive
        self._tolerance = tolerance
        self._ref = make_ref(target)
        self._writer = writer_for(target, self._parts)  # see props.register_writer
        self._alive = watches_alive(target)
        self._arrived = False
        self._killed = self._paused = False
        self._finished = False  # a follow has no end of its own (kept for the Tweener)
        self._scale = 1.0
        self.generation = 0
        """Bumped by kill: callbacks recorded before are dropped (engine protocol,
        :class:`~tweenlib.tween.engine.Recorded`: read by the event list)."""
        self._driver: Driver | None = None

    @property
    def motion(self) -> Motion[Any]:
        """The stepper (``value``, ``velocity``, ``arrived(tolerance)``)."""
        return self._motion

    @property
    def target(self) -> object | None:
        """The target object (None once collected)."""
        target: object | None = self._ref()
        return target

    @property
    def props(self) -> tuple[str, ...]:
        """The one path this follow drives."""
        return (self._path,)

    @property
    def done(self) -> bool:
        """True once killed or its target is gone (a follow has no end of its own)."""
        return self._killed

    @property
    def killed(self) -> bool:
        """True once killed or its target is gone."""
        return self._killed

    @property
    def time_scale(self) -> float:
        """Speed factor of this follow's time."""
        return self._scale

    @time_scale.setter
    def time_scale(self, value: float) -> None:
        self._scale = non_negative("time_scale", value)

    def pause(self) -> None:
        """Hold the value where it is (the goal is not read while paused)."""
        self._paused = True

    def resume(self) -> None:
        """Continue after :meth:`pause` (the paused time is skipped, not caught up)."""
        self._paused = False
        self._last = self._clock.now

    def kill(self) -> None:
        """Stop for good."""
        self._killed = True
        self.generation += 1

    # engine protocol (tweenlib.tween.engine.Runnable): what the Tweener calls; not for games
    def attach(self, driver: Driver, clock: Clock) -> None:
        """Be run by ``driver`` on ``clock`` from now on (what ``Tweener.follow`` calls)."""
        self._driver = driver
        if clock is not self._clock:
            self._clock, self._last = clock, clock.now

    def _goal_value(self) -> Any:
        if self._goal_ref is not None:
            other = self._goal_ref()
            if other is None or (has_alive(other) and not other.alive()):
                return None
            return get_path(other, self._goal_parts)
        return self._goal() if callable(self._goal) else self._goal

    def sync(self, sink: Sink) -> float:
        """Step toward the goal by the time since the last frame, write the value and
        record ``on_arrive`` in ``sink`` (engine protocol: what the Tweener calls every
        frame)."""
        now = self._clock.now
        dt = (now - self._last) * self._scale
        self._last = now
        if self._killed or self._paused or dt <= 0.0:
            return 0.0
        obj = self._ref()
        if obj is None or (self._alive and not obj.alive()):
            self.kill()  # the target is gone: end silently
            return 0.0
        goal = self._goal_value() if self._read_goal else self._goal
        if goal is None:
            self.kill()  # the goal's owner is gone
            return 0.0
        if (
            self._read_goal
            and not (goal.__class__ is float and goal - goal == 0.0)  # (finite float: fast)
            and not is_finite_value(goal)
        ):
            raise ValueError(f"follow of {self._path!r}: goal must be finite, got {goal!r}")
        value = self._motion.step(dt, goal)
        if self._writer is not None:
            value = self._writer(value)
        if self._name is not None:
            setattr(obj, self._name, value)
        else:
            set_path(obj, self._parts, value)
        if self._on_arrive is not None:  # (arrived() is only worth its cost when asked)
            near = bool(self._motion.arrived(self._tolerance))
            if near and not self._arrived and sink is not None:
                sink.append((now, len(sink), self, self.generation, self._on_arrive))
            self._arrived = near
        return 0.0

    def __repr__(self) -> str:
        return f"FollowMotion({type(self._ref()).__name__}, {self._path!r}, {self._motion!r})"


def is_attr_goal(goal: object) -> TypeGuard[tuple[object, str]]:
    """Whether ``goal`` is ``(other_object, "attr.path")``: a goal read from another
    object's attribute each frame (what :meth:`Tweener.follow
    <tweenlib.tween.Tweener.follow>` checks a goal by).

    >>> class Ship: x = 0.0
    >>> is_attr_goal((Ship(), "x")), is_attr_goal((1.0, "x")), is_attr_goal(5.0)
    (True, False, False)
    """
    return (
        isinstance(goal, tuple)
        and len(goal) == 2
        and isinstance(goal[1], str)
        and not isinstance(goal[0], (int, float, str))
    )
