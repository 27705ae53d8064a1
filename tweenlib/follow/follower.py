"""The :class:`PathFollower` class: one follower, the scalar path (the model is in
:mod:`tweenlib.follow`, the engine side in :mod:`tweenlib.follow._engine`)."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Literal

import numpy as np

from tweenlib._validate import choice, finite_array, real
from tweenlib.follow._engine import FollowerEngine, Point
from tweenlib.follow.core import (
    FollowPath,
    check_callback,
    check_mode,
    check_path,
    ease_batch,
    heading,
    knot_distances,
    scalar_evaluator,
    unit_tangent,
    unit_tangents,
)
from tweenlib.follow.events import EventPlan
from tweenlib.follow.markers import Marker, MarkerSet, check_markers
from tweenlib.follow.phase import (
    FAR_LEGS,
    MAX_PHASE,
    far_legs,
    leg_fractions,
    legs_passed,
    phase_at_fraction,
    remaining,
)
from tweenlib.typing import EaseLike, FloatArray

__all__ = ["FRAME_POLICIES", "PathFollower", "follow_path"]

#: The per-frame path policies of ``PathFollower(frame_policy=...)``.
FRAME_POLICIES = ("auto", "general")


class PathFollower(FollowerEngine):
    """Moves along ``path`` by arc length, at ``speed`` or over ``duration``.

    Arguments (all keyword except ``path``):

    - ``speed``: path units per second (signed; < 0 only in ``"loop"``/``"pingpong"``; may
      be changed while it runs), or ``duration``: seconds per leg, with an optional ``ease``
      (a callable on [0, 1] or a name :func:`tweenlib.easing.get` accepts; distance =
      length·ease(time / duration), held at the path's ends by an overshooting ease).
      Exactly one of the two.
    - ``mode``: ``"once"`` (stops at the end: ``position`` is the path's end point exactly),
      ``"loop"`` (an open path jumps back to its start; a closed one runs on) or
      ``"pingpong"`` (there and back: after ``2·leg_time`` it is at its start exactly).
    - ``start``: a distance in path units, 0 <= start <= length. With ``speed`` the follower
      begins there. With ``duration`` it begins ``start / length`` of the way through the
      first leg's *time*: at distance ``length·ease(start / length)``, which is ``start``
      when there is no ease.
    - ``target``, ``attr``: each frame writes ``position`` (a tuple) to ``target.<attr>``
      (an existing attribute; a dotted path such as ``"rect.center"`` works) and, with
      ``rotate=True``, ``angle`` to ``target.angle``. The target is held weakly; the
      follower is killed quietly once the target is gone or its ``alive()`` returns False.
    - ``angle_offset``: degrees added to ``angle``. ``lateral_offset``: the follower runs
      this far beside the path (2-D paths), along the normal ``(ty, −tx)`` of the path's
      forward unit tangent ``(tx, ty)``: positive is to the *left* of the path's direction
      as seen on a y-down screen (the right in y-up maths axes); the lane stays on the same
      side of the path in both pingpong directions. The speed is the path's, not the lane's.
    - ``on_complete()`` at the end of ``"once"``; ``on_loop()`` at each lap or pingpong turn;
      ``on_point(index)`` on arriving at each interpolated point (parameter 0, 1, ..., n; on
      a closed path the wrap point is 0), in time order, once per pass, even within one
      huge ``dt`` (up to ``MAX_REPEATS_PER_UPDATE`` legs per update in "loop" and
      "pingpong": the module docstring); not for the point it starts on. On an open path
      in ``"loop"`` the jump back fires ``on_point(n)``, ``on_loop()``, ``on_point(0)``.
      Callbacks run after the frame's values are applied (the engine's rule). An ease that
      goes back and forth (elastic) fires a knot on each pass, provided it is monotone on
      each 1/64 of a leg.
    - ``markers``: ``{name: Marker(distance=...) | Marker(fraction=...)}``
      (:class:`~tweenlib.follow.Marker`); ``on_marker(name)`` fires each time the follower
      passes one, in either direction, once per pass, for any frame split (the knots'
      rules: on arrival, not the place it starts on, the same cap). Order at one moment:
      ``on_point``, ``on_marker``, ``on_loop``, then ``on_complete``
      (:mod:`tweenlib.follow.events`). Seeks (``seek``, ``seek_distance``, setting
      ``distance`` or ``progress``) fire nothing, as a timeline seek by default.
    - ``snap``: write whole pixels (each coordinate ``⌊x + ½⌋``, rounding half up as a
      pygame ``Rect`` attribute is written) for crisp pixel-art sprites; ``position``
      stays exact.
    - ``frame_policy``: ``"auto"`` (a running follower's plain frames take the lean per-frame
      path, through a tweenlib curve's unchecked scalar pieces: :attr:`frame_path`) or
      ``"general"`` (every frame through the engine's general path, and the path called
      through its public methods only). Both give the same values, events and writes to the
      bit; ``"general"`` is for checking that, or for a path whose public methods must be
      the ones called.

    ``angle`` (degrees, the ``pygame.transform.rotate`` convention for a sprite drawn facing
    +x) is ``−degrees(atan2(dy, dx)) + angle_offset`` of the analytic tangent in the
    direction of travel; where the path's speed is dust (a cusp, a zero-length handle) it is
    the chord between the points ``CHORD·length`` before and after, so it does not flip.

    >>> class Line:  # any object with these members is a path: here x = 10·t, y = 0
    ...     length = 10.0
    ...     def evaluate(self, t): return (10.0 * t, 0.0)
    ...     def velocity(self, t): return (10.0, 0.0)
    ...     def distance_at(self, t): return 10.0 * t
    ...     def t_at_distance(self, s): return s / 10.0
    >>> f = PathFollower(Line(), speed=4.0)
    >>> leftover = f.update(2.0)  # the part of dt past the end: none while it runs
    >>> f.position, f.done, leftover
    ((8.0, 0.0), False, 0.0)
    >>> leftover = f.update(1.0)  # it arrives after 0.5 s of this step
    >>> f.position, f.done, leftover
    ((10.0, 0.0), True, 0.5)
    """

    __slots__ = ()

    def __init__(
        self,
        path: FollowPath,
        *,
        speed: float | None = None,
        duration: float | None = None,
        mode: str = "once",
        ease: EaseLike | None = None,
        start: float = 0.0,
        target: object = None,
        attr: str = "pos",
        rotate: bool = False,
        angle_offset: float = 0.0,
        lateral_offset: float = 0.0,
        snap: bool = False,
        frame_policy: Literal["auto", "general"] = "auto",
        markers: dict[str, Marker] | None = None,
        on_complete: Callable[[], Any] | None = None,
        on_loop: Callable[[], Any] | None = None,
        on_point: Callable[[int], Any] | None = None,
        on_marker: Callable[[str], Any] | None = None,
    ) -> None:
        # Each step checks its arguments before it stores them, in argument order.
        length, n, closed = check_path(path)
        self._path, self._length, self._n, self._closed = path, length, n, closed
        self._mode = check_mode(mode)
        self._once, self._pingpong = self._mode == "once", self._mode == "pingpong"
        self._init_timing(speed, duration, ease, start)
        self._init_look(rotate, angle_offset, lateral_offset)
        self._init_target(target, attr, snap)
        marker_set = MarkerSet(check_markers(markers), length, closed)
        check_callback("on_complete", on_complete)
        self._plan = EventPlan(
            mode=self._mode,
            length=length,
            n=n,
            closed=closed,
            knots=knot_distances(path, n, length),
            markers=marker_set,
            ease=self._ease,
            on_point=check_callback("on_point", on_point),
            on_loop=check_callback("on_loop", on_loop),
            on_marker=check_callback("on_marker", on_marker),
        )
        self._general = choice("frame_policy", frame_policy, FRAME_POLICIES) == "general"
        # the path's unchecked scalar pieces, or None (the public calls)
        self._eval = None if self._general else scalar_evaluator(path)
        self._plain = self._eval is not None and self._ease is None  # _plain_frame applies
        self._quick = self._plain and not self._plan.wanted  # ... and no events to look for
        self._look_on = self._lateral != 0.0 or self._rotate
        super().__init__(self._trip_time(0.0), on_complete=on_complete)
        self._lean = False  # see sync: True while a frame may take the lean path
        self._general_frames = 0
        self._place(self._phi_start)

    # -- controls ---------------------------------------------------------------------------
    def restart(self, include_delay: bool = False, refresh: bool = False) -> None:
        """Back to the start (``start``, at the current speed), playing forwards; no callbacks
        (a follower has no delay and reads nothing from its target: the flags are
        :meth:`Animation.restart <tweenlib.tween.Animation.restart>`'s)."""
        self.check_root("restart()")
        self._phi_base, self._t_base = self._phi_start, 0.0
        self._set_cycle(self._trip_time(0.0))
        super().restart(include_delay, refresh)

    @property
    def speed(self) -> float | None:
        """Path units per second (signed), or None for a follower made with ``duration``.

        Setting it takes effect from the current position: the phase is rebased, so
        frame-split invariance holds between changes (root followers only).
        """
        return self._speed

    @speed.setter
    def speed(self, value: float) -> None:
        if self._speed is None:
            raise ValueError(
                f"speed cannot be set on a follower made with duration={self._leg_time!r}, "
                f"got speed={value!r}"
            )
        self.check_root("setting speed")
        state = self._speed_state(value)  # validates first: a failed call changes nothing
        self._phi_base, self._t_base = self._phi, self._time
        self._speed, self._sign, self._leg_time = state
        if self._once:
            self._set_cycle(self._trip_time(self._time))

    def seek_distance(self, distance: float) -> None:
        """Jump to ``distance`` along the path (0 <= distance <= length) on the current leg
        (a pingpong's way back stays the way back), keeping the speed, the direction and
        the local time; the target is written. No callback fires (as :meth:`seek`
        without ``fire_callbacks``, GSAP's default) and pending ones are dropped. A
        finished ``"once"`` follower sought before its end runs again.

        >>> from tweenlib.curves import LinearBezier
        >>> f = PathFollower(LinearBezier((0, 0), (10, 0)), speed=1.0)
        >>> f.seek_distance(7.5); f.position, f.remaining
        ((7.5, 0.0), 2.5)
        """
        self.check_root("seek_distance()")
        d = real("distance", distance)
        if not 0.0 <= d <= self._length:
            raise ValueError(f"distance must be in [0, length {self._length!r}], got {distance!r}")
        fraction = self._plan.fraction_at(d)
        phi = phase_at_fraction(self._phi, fraction, self._once, self._pingpong)
        self._leave_fast()
        self._bump()  # events recorded before the seek are dropped
        self._phi_base, self._t_base = phi, self._time
        if self._once:
            self._set_cycle(self._trip_time(self._time))
            self._completed = phi >= 1.0 and self._completed
        self._place(phi, self._time)
        self._finished = (self._time <= 0.0) if self._reversed else (self._time >= self._total)
        self._rebase()
        obj = self._target()
        if obj is not None:
            self._write(obj)
        if not self._finished:
            self._revive()

    # -- state ------------------------------------------------------------------------------
    @property
    def path(self) -> FollowPath:
        """The path followed."""
        return self._path

    @property
    def mode(self) -> str:
        """``"once"``, ``"loop"`` or ``"pingpong"``."""
        return self._mode

    @property
    def target(self) -> Any:
        """The target (None without one or once it is gone)."""
        return self._ref()

    @property
    def props(self) -> tuple[str, ...]:
        """The attribute paths written: ``attr`` (and ``"angle"`` with ``rotate``)."""
        if not self._has_target:
            return ()
        return (self._attr, "angle") if self._rotate else (self._attr,)

    @property
    def frame_path(self) -> Literal["lean", "general"]:
        """The per-frame path the next plain frame (running forwards, inside the run, its
        target alive) takes: ``"lean"`` once a general frame has left the follower started,
        playing forwards and not done; ``"general"`` before the first frame, after a control
        (``pause``, ``reverse``, a seek, a speed or time-scale change: until the next frame,
        which goes the general way), once done or killed, and always with
        ``frame_policy="general"``. Other frames (the end, a gone target) take the general path.

        >>> from tweenlib.curves import LinearBezier
        >>> f = PathFollower(LinearBezier((0, 0), (10, 0)), speed=4.0)
        >>> f.frame_path
        'general'
        >>> leftover = f.update(0.5)
        >>> f.frame_path
        'lean'
        >>> f.pause()
        >>> f.frame_path
        'general'
        >>> g = PathFollower(LinearBezier((0, 0), (10, 0)), speed=4.0, frame_policy="general")
        >>> leftover = g.update(0.5)
        >>> g.frame_path
        'general'
        """
        return "lean" if self._lean else "general"

    @property
    def general_frames(self) -> int:
        """How many frames of its own ``update`` or its Tweener's have run on the engine's
        general path (the others took the lean one, see :attr:`frame_path`): a profiling
        aid. A running follower adds one for its first frame, one after each control, one
        at its end; a count that grows every frame means something (a speed or time-scale
        set each frame, ``frame_policy="general"``) keeps it off the lean path. Frames a
        parent animation renders are the parent's and not counted.

        >>> from tweenlib.curves import LinearBezier
        >>> f = PathFollower(LinearBezier((0, 0), (10, 0)), speed=4.0)
        >>> leftovers = [f.update(0.25) for _ in range(4)]
        >>> f.general_frames  # the first frame only
        1
        >>> f.pause(); f.resume()
        >>> leftover = f.update(0.25)
        >>> f.general_frames
        2
        """
        return self._general_frames

    @property
    def leg_time(self) -> float:
        """Seconds per leg (a lap, or one way of a pingpong): length / |speed| or duration
        (inf while the speed is 0)."""
        return self._leg_time

    @property
    def loop(self) -> int:
        """Leg ends passed since the start (laps in "loop", turns in "pingpong"), net of
        any travel back: the integers between the start phase and the current one."""
        return 0 if self._once else legs_passed(self._phi_start, self._phi)

    @property
    def distance(self) -> float:
        """Arc length from the path's start to the follower's point on it, in [0, length];
        setting it is :meth:`seek_distance`."""
        return self._distance

    @distance.setter
    def distance(self, value: float) -> None:
        self.seek_distance(value)

    @property
    def progress(self) -> float:
        """``distance / length``: 0 at the path's start, 1 at its end; setting it seeks
        to ``progress · length`` (:meth:`seek_distance`)."""
        return self._distance / self._length

    @progress.setter
    def progress(self, value: float) -> None:
        p = real("progress", value)
        if not 0.0 <= p <= 1.0:
            raise ValueError(f"progress must be in [0, 1], got {value!r}")
        self.seek_distance(self._length if p == 1.0 else p * self._length)

    @property
    def remaining(self) -> float:
        """Path units to the end of the current leg in the direction of travel (the path's
        end in "once", the lap's end in "loop", the next turn in "pingpong")."""
        return remaining(self._distance, self._length, self._dir)

    @property
    def spline_t(self) -> float:
        """The path parameter at the follower's point (``path.t_at_distance(distance)``)."""
        return self._spline_t

    @property
    def markers(self) -> dict[str, float]:
        """Each marker's distance on the path, in the order given."""
        ms = self._plan.markers
        return dict(zip(ms.names, ms.distances, strict=True))

    @property
    def position(self) -> Point:
        """The current point (beside the path with ``lateral_offset``), a tuple."""
        return self._position

    @property
    def angle(self) -> float:
        """Heading in degrees for ``pygame.transform.rotate`` (see the class docstring)."""
        if self._angle is None:
            if self._dim != 2:
                raise ValueError(f"angle needs a 2-D path, got dim={self._dim}")
            t = self._path.t_at_distance(self._distance)
            tx, ty = unit_tangent(self._path, t, self._distance, self._length, self._closed)
            self._angle = heading(self._dir * tx, self._dir * ty) + self._angle_offset
        return self._angle

    def __repr__(self) -> str:
        how = (
            f"speed={self._speed!r}" if self._speed is not None else f"duration={self._leg_time!r}"
        )
        return f"PathFollower({type(self._path).__name__}, {how}, mode={self._mode!r})"

    # -- batch path -------------------------------------------------------------------------
    def positions_after(self, dts: Any) -> FloatArray:
        """Positions ``dts`` seconds from now (at the current rate: ``time_scale``, pause,
        reverse), shape ``dts.shape + (dim,)``, without changing anything or firing callbacks.

        The batch path: whole-array numpy through the path's batch methods, equal to copies
        updated by each ``dt`` to ~1e-12. Use it to draw where a follower is going. An ease
        that only takes floats is called once per element (``numpy.frompyfunc``).
        """
        dt = finite_array("dts", dts)
        if (dt < 0.0).any():
            raise ValueError(f"dts must be >= 0, got {float(dt[dt < 0.0].flat[0])!r}")
        rate = 0.0 if self._killed or self._finished else self._rate
        with np.errstate(over="ignore"):  # a time past the largest float is clipped to it
            t = np.clip(self._time + dt * rate, 0.0, min(self._total, MAX_PHASE))
            if self._leg_time == math.inf:
                phi = np.full_like(t, self._phi_base)
            else:
                phi = self._phi_base + self._sign * ((t - self._t_base) / self._leg_time)
            phi = np.clip(phi, -MAX_PHASE, MAX_PHASE)
        f = leg_fractions(phi, t >= self._total, self._mode)
        far = ~(np.abs(phi) < FAR_LEGS)
        if not self._once and far.any():  # as _place: the leg from an exact remainder
            odd, g = far_legs(self._phi_base, self._sign, t[far] - self._t_base, self._leg_time)
            f[far] = np.where(odd, 1.0 - g, g) if self._pingpong else g
        if self._ease is not None:
            f = ease_batch(self._ease, f)
        L = self._length
        d = np.clip(f * L, 0.0, L).ravel()
        t_path = self._path.t_at_distance(d)
        p = np.array(self._path.evaluate(t_path), dtype=np.float64).reshape(d.size, self._dim)
        if self._lateral:
            tx, ty = unit_tangents(self._path, t_path, d, L, self._closed)
            p[:, 0] += self._lateral * ty
            p[:, 1] -= self._lateral * tx
        out: FloatArray = p.reshape((*dt.shape, self._dim))
        return out


def follow_path(tweener: Any, target: object, path: FollowPath, **options: Any) -> PathFollower:
    """Make a :class:`PathFollower` for ``target`` and run it in ``tweener``: the body of
    ``Tweener.follow_path(target, path, **options)`` (same as
    ``tweener.add(PathFollower(path, target=target, **options))``).
    """
    follower = PathFollower(path, target=target, **options)
    tweener.add(follower)
    return follower
