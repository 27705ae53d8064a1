"""How a :class:`~tweenlib.follow.PathFollower` runs on the tween engine: its state, its
set-up, the phase model on floats and the per-frame paths (internal base class).

Most frames of a running follower are plain: moving forwards, inside its run, no control
since the last frame. ``update`` and the Tweener's ``sync`` take a lean path for them (the
engine's general path for everything else: the first frame, the end, controls, a gone
target): the same arithmetic as the general path, the same events in the same order, the
same writes, minus the engine's loop and start/end bookkeeping that cannot matter then; on
a tweenlib curve it calls the curve's unchecked scalar pieces
(:meth:`~tweenlib.curves.Curve.scalar_evaluator`). Tests compare it with the general path
bit for bit.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from tweenlib._validate import non_negative, positive, real
from tweenlib.follow.core import ZERO_SPEED, FollowPath, check_ease, unit_tangent
from tweenlib.follow.events import EventPlan
from tweenlib.follow.phase import FAR_LEGS, MAX_PHASE, far_leg
from tweenlib.tween.animation import Animation, Sink
from tweenlib.tween.clock import Event, fire
from tweenlib.tween.props import Writer, make_ref, set_path, watches_alive, writer_for
from tweenlib.tween.props import check_path as check_attr
from tweenlib.typing import ScalarEvaluator

__all__ = ["FollowerEngine", "Point"]

Point = tuple[float, ...]

# (module globals: one lookup fewer per frame than math.floor etc.)
_floor, _hypot, _atan2, _degrees = math.floor, math.hypot, math.atan2, math.degrees
_INF = math.inf
_FAR = FAR_LEGS


def _no_target() -> None:
    return None


class FollowerEngine(Animation):
    """The engine side of a path follower (see the module docstring); the public API is
    :class:`~tweenlib.follow.PathFollower`'s."""

    # Slots, as the engine's: ~40 attributes are past a dict's shared-key limit, and each
    # frame reads a few dozen of them.
    __slots__ = (
        "_alive",
        "_angle",
        "_angle_offset",
        "_attr",
        "_closed",
        "_dim",
        "_dir",
        "_distance",
        "_ease",
        "_eval",
        "_general",
        "_general_frames",
        "_has_target",
        "_lateral",
        "_lean",
        "_leg_time",
        "_length",
        "_look_on",
        "_mode",
        "_n",
        "_name",
        "_once",
        "_parts",
        "_path",
        "_phi",
        "_phi_base",
        "_phi_start",
        "_pingpong",
        "_plain",
        "_plan",
        "_position",
        "_quick",
        "_ref",
        "_rotate",
        "_sign",
        "_snap",
        "_speed",
        "_spline_t",
        "_still",
        "_t_base",
        "_writer",
    )

    # Set by PathFollower.__init__ (the rest by the set-up helpers below).
    _path: FollowPath
    _length: float
    _n: int
    _closed: bool
    _mode: str
    _once: bool
    _pingpong: bool
    _plan: EventPlan
    _eval: ScalarEvaluator | None
    _plain: bool  # a tweenlib path and no ease: _plain_frame applies
    _quick: bool  # ... and no events to look for
    _look_on: bool  # an angle or a lateral offset to compute each frame
    _lean: bool  # True while a frame may take the lean path (see sync)
    _general: bool  # frame_policy="general": never the lean path, the path's public calls
    _general_frames: int  # frames run on the engine's general path (PathFollower.general_frames)
    _phi: float
    _distance: float
    _spline_t: float

    # -- set-up helpers ---------------------------------------------------------------------
    def _init_timing(self, speed: Any, duration: float | None, ease: Any, start: Any) -> None:
        """Speed or duration, ease and start: the phase model's constants."""
        if (speed is None) == (duration is None):
            raise ValueError(
                f"give exactly one of speed or duration, got speed={speed!r}, "
                f"duration={duration!r}"
            )
        start_d = non_negative("start", start)
        if start_d > self._length:
            raise ValueError(f"start must be <= path length {self._length!r}, got {start!r}")
        if ease is not None and duration is None:
            raise ValueError(f"ease needs duration (a speed is constant), got ease={ease!r}")
        self._ease = check_ease(ease)
        self._speed: float | None = None
        self._sign, self._leg_time = 1.0, math.inf
        if duration is not None:
            self._leg_time = positive("duration", duration)
        else:
            self._speed, self._sign, self._leg_time = self._speed_state(speed)
        self._phi_start = self._phi_base = start_d / self._length
        self._t_base = 0.0

    def _init_look(self, rotate: Any, angle_offset: Any, lateral_offset: Any) -> None:
        self._dim = len(self._path.evaluate(0.0))
        self._angle_offset = real("angle_offset", angle_offset)
        self._lateral = real("lateral_offset", lateral_offset)
        if (self._lateral or rotate) and self._dim != 2:
            raise ValueError(
                f"rotate and lateral_offset need a 2-D path, got dim={self._dim} "
                f"(rotate={rotate!r}, lateral_offset={lateral_offset!r})"
            )
        self._rotate = bool(rotate)
        self._still = ZERO_SPEED * self._length  # below it the tangent is the chord

    def _init_target(self, target: object, attr: Any, snap: Any) -> None:
        if not isinstance(snap, bool):
            raise TypeError(f"snap must be a bool, got {snap!r}")
        self._snap = snap
        # _ref is always callable (the engine's convention: it indexes targets by _ref())
        self._ref: Callable[[], Any] = _no_target
        self._has_target = self._alive = False
        self._parts: tuple[str, ...] = ()
        self._name: str | None = None  # the attribute when attr is not a dotted path
        self._attr = attr
        self._writer: Writer | None = None
        if target is not None:
            self._parts, _ = check_attr(target, attr)
            self._name = self._parts[0] if len(self._parts) == 1 else None
            # e.g. round for a pygame Rect, keep a Vector2 a Vector2 (registered by the glue)
            self._writer = writer_for(target, self._parts)
            self._ref, self._alive = make_ref(target), watches_alive(target)
            self._has_target = True

    def _speed_state(self, value: Any) -> tuple[float, float, float]:
        """``(speed, sign, leg_time)`` for a new speed, validated (nothing is changed)."""
        v = real("speed", value)
        if v < 0.0 and self._once:
            raise ValueError(f"speed must be >= 0 in 'once' mode, got {value!r}")
        sign = self._sign if v == 0.0 else (1.0 if v > 0.0 else -1.0)  # 0 keeps the heading
        leg_time = self._length / abs(v) if v != 0.0 else math.inf
        if leg_time == 0.0:  # (an inf leg_time, from a subnormal speed, just stands still)
            raise ValueError(
                f"speed is too large for a path of length {self._length!r}, got {value!r}: "
                "a leg would last 0 s"
            )
        return v, sign, leg_time

    def _trip_time(self, t: float) -> float:
        """The cycle for the engine: local time of the end of "once", else endless."""
        if not self._once or self._leg_time == math.inf:
            return math.inf
        return t + (1.0 - self._phi_base) * self._leg_time

    # -- the phase model --------------------------------------------------------------------
    def _phase_at(self, t: float) -> float:
        """Phase at local time ``t``; "once" is exactly 1 from its end on."""
        if self._once and t >= self._total:
            return 1.0
        if self._leg_time == math.inf:
            return self._phi_base
        phi = self._phi_base + self._sign * ((t - self._t_base) / self._leg_time)
        if self._once:
            return min(phi, 1.0)
        if not -_FAR < phi < _FAR:  # (a leg of subnormal seconds overflows the quotient)
            return min(max(phi, -MAX_PHASE), MAX_PHASE)
        return phi

    def _time_of(self, phi: float) -> float:
        """Local time at which the phase is ``phi`` (inverse of _phase_at while it moves)."""
        return self._t_base + self._sign * (phi - self._phi_base) * self._leg_time

    def _spline_point(self, d: float) -> tuple[float, Any]:
        """``(spline_t, point)`` at distance ``d`` in [0, length]: through the path's unchecked
        scalar pieces (:meth:`~tweenlib.curves.Spline.scalar_evaluator`) when it has them."""
        ev = self._eval
        if ev is None:
            t = self._path.t_at_distance(d)
            return t, self._path.evaluate(t)
        segment_at, point, rows, _, _, n = ev  # (one unpacking: cheaper than 4 attributes)
        i, u = segment_at(d)
        t = i + u
        if 0.0 <= t < n:
            i = int(t)
            return t, point(rows[i], t - i)
        return t, self._path.evaluate(t)

    def _place(self, phi: float, t: float = 0.0) -> None:
        """Set the phase to ``phi`` (the phase at local time ``t``) and recompute distance,
        position and angle from it; a phase of FAR_LEGS or more takes its leg's parity and
        fraction from ``t`` by :func:`~tweenlib.follow.phase.far_leg`."""
        self._phi = phi
        if phi >= 1.0 and self._once:
            k, f = 0, 1.0
        elif not -_FAR < phi < _FAR:  # ("once" never: its phase is in [0, 1])
            odd, f = far_leg(self._phi_base, self._sign, t - self._t_base, self._leg_time)
            k = 1 if odd else 0
        else:
            k = _floor(phi)
            f = phi - k
        if self._ease is None:  # leg_distance inlined for the per-frame case
            if self._pingpong and k & 1:
                f = 1.0 - f
            d = f * self._length
        else:
            d = self._plan.leg_distance(k, f)
        self._distance = d
        t, p = self._spline_point(d)
        self._spline_t = t
        self._angle: float | None = None
        back = (self._pingpong and k & 1) != self._reversed  # reverse() plays time backwards
        self._dir = -self._sign if back else self._sign
        if self._lateral or self._rotate:
            p = self._look(t, d, p)
        self._position: Point = p if p.__class__ is tuple else tuple(p)

    def _look(self, t: float, d: float, p: Any) -> Any:
        """Set the angle at parameter ``t`` (distance ``d``); return ``p`` moved by the
        lateral offset."""
        ev = self._eval
        if ev is not None and 0.0 <= t < ev[5]:  # (ev[5]: n_segments, ev[3]: velocity)
            i = int(t)
            v = ev[3](ev[4][i], t - i)  # path.velocity(t), unchecked
        else:
            v = self._path.velocity(t)
        vx, vy = v  # (a 2-D path: rotate and lateral_offset check that)
        norm = _hypot(vx, vy)
        if norm > self._still:  # unit_tangent's analytic case, inlined
            tx = vx / norm
            ty = vy / norm
        else:
            tx, ty = unit_tangent(self._path, t, d, self._length, self._closed, v)
        dr = self._dir  # heading(dr·tx, dr·ty), inlined: −degrees(atan2(dy, dx)) + 0.0
        self._angle = -_degrees(_atan2(dr * ty, dr * tx)) + 0.0 + self._angle_offset
        lat = self._lateral
        return (p[0] + lat * ty, p[1] - lat * tx) if lat else p

    # -- engine hooks -----------------------------------------------------------------------
    def update(self, dt: float) -> float:
        """Advance by ``dt`` seconds; see :meth:`Animation.update
        <tweenlib.tween.Animation.update>` (the leftover time is returned).

        A running root follower takes the lean path of :meth:`sync` here, after the checks
        the general ``update`` would pass in that state (``_lean``: not done, not killed,
        playing forwards; ``dt`` a positive finite float; no parent, no Tweener).

        >>> from tweenlib.curves import LinearBezier
        >>> from tweenlib.follow import PathFollower
        >>> f = PathFollower(LinearBezier((0, 0), (10, 0)), speed=4.0)
        >>> leftovers = f.update(1.0), f.update(1.0)  # none: it has not arrived
        >>> f.position, leftovers
        ((8.0, 0.0), (0.0, 0.0))
        """
        if (
            self._lean
            and dt.__class__ is float
            and 0.0 < dt < _INF
            and self._parent is None
            and self._driver is None
        ):
            b = self._base + self._rate * (self._clock.advance(dt) - self._t0)
            if self._quick and self._time < b < self._total:  # sync's lean path, inlined
                obj = self._ref() if self._has_target else None
                if not (self._has_target and (obj is None or (self._alive and not obj.alive()))):
                    self._plain_frame(b)
                    if obj is not None:
                        self._write(obj)
                    return 0.0
            sink: list[Event] = []
            left = self.sync(sink)
            if sink:
                fire(sink)
            return left
        return super().update(dt)

    def sync(self, sink: Sink) -> float:
        """Render up to the clock's time; the lean path for the common frame, else the
        engine's general path.

        The common frame: a started follower moving forwards, no control since its last
        general frame (``_lean``), and the new local time ``b`` strictly between the current
        one and the end (no start, no end, no loop of the engine's to handle). Then the
        engine's ``_forward`` would only settle at ``b``, so the lean path does exactly that,
        with the same arithmetic (``b = base + rate·(now − t0)``, the event keys), the same
        events (:meth:`_record`) and the same writes, in the same order.
        """
        if self._lean:
            b = self._base + self._rate * (self._clock.now - self._t0)
            if self._time < b < self._total:
                obj = self._ref() if self._has_target else None
                if not (self._has_target and (obj is None or (self._alive and not obj.alive()))):
                    if self._quick:
                        self._plain_frame(b)
                    else:
                        self._advance(b, sink)
                    if obj is not None:
                        self._write(obj)
                    return 0.0
                # (its target is gone: the general path below kills the follower)
        self._general_frames += 1
        left = super().sync(sink)
        self._lean = (
            self._started
            and not (self._finished or self._killed or self._general)
            and self._rate > 0.0
        )
        return left

    def _advance(self, b: float, sink: Sink) -> None:
        """The lean frame to local time ``b`` (without the target's write)."""
        if self._plan.wanted and sink is not None:
            ks = 1.0 / self._rate  # the keys sync gives the events
            self._record(self._time, b, sink, self._t0 - self._base * ks, ks)
        if self._plain:
            self._plain_frame(b)
            return
        self._place(self._phase_at(b), b)
        self._time = b

    def _plain_frame(self, b: float) -> None:
        """The lean frame's placement at local time ``b`` for a tweenlib path and no ease:
        ``_place(_phase_at(b))`` inlined, with what a lean frame rules out taken out (it is
        not reversed, b < total), through the path's unchecked pieces; then time ``b``."""
        lt = self._leg_time
        phi = (
            self._phi_base
            if lt == _INF
            else self._phi_base + self._sign * ((b - self._t_base) / lt)
        )
        if (self._once and phi >= 1.0) or not -_FAR < phi < _FAR:
            self._place(self._phase_at(b), b)  # the very end of "once"; a far phase
            self._time = b
            return
        k = _floor(phi)
        f = phi - k
        back = self._pingpong and k & 1
        if back:
            f = 1.0 - f
        self._phi = phi
        self._distance = d = f * self._length
        t, p = self._spline_point(d)
        self._spline_t = t
        self._angle = None
        self._dir = -self._sign if back else self._sign
        if self._look_on:
            p = self._look(t, d, p)
        self._position = p  # (a tweenlib curve's point of a float is a tuple)
        self._time = b

    def _rebase(self) -> None:
        self._lean = False  # a control or a new clock: the next frame goes the general way
        super()._rebase()

    def _leave_fast(self) -> None:
        self._lean = False  # seek, restart, kill
        super()._leave_fast()

    def _target(self) -> Any:
        """The target, or None (without one; or it is gone, and the follower is killed)."""
        if not self._has_target:
            return None
        obj = self._ref()
        if obj is None or (self._alive and not obj.alive()):
            self.kill()  # quietly, as the engine's tweens do: no on_complete
            return None
        return obj

    def render(self, a: float, b: float, fwd: bool, sink: Sink, k0: float, ks: float) -> None:
        if not self._killed:
            self._target()  # a gone target kills before any event is recorded
        if self._killed:
            return
        if sink is not None and a != b and self._plan.wanted:
            self._record(a, b, sink, k0, ks)
        super().render(a, b, fwd, sink, k0, ks)

    def _record(self, a: float, b: float, sink: list[Event], k0: float, ks: float) -> None:
        """Append the events crossed moving local time from ``a`` to ``b`` to ``sink``,
        keyed ``k0 + ks·t`` on the driver's clock."""
        lo, hi = min(a, b), max(a, b)
        for phi, fn in self._plan.events(self._phase_at(a), self._phase_at(b)):
            t = min(max(self._time_of(phi), lo), hi)
            sink.append((k0 + ks * t, len(sink), self, self.generation, fn))

    def _settle(self, t: float, sink: Sink) -> None:
        self._place(self._phase_at(t), t)
        obj = self._target()
        if obj is not None:  # (not `if obj`: an empty pygame Rect is falsy)
            self._write(obj)

    def _write(self, obj: Any) -> None:
        """Write the position (whole pixels with ``snap``: ``⌊x + ½⌋``, as a ``Rect``
        rounds) and the angle with ``rotate`` to the target ``obj``."""
        value: Any = self._position
        if self._snap:
            value = tuple([_floor(c + 0.5) for c in value])
        writer = self._writer
        if writer is not None:
            value = writer(value)
        if self._name is not None:
            setattr(obj, self._name, value)  # what set_path does for a plain name
        else:
            set_path(obj, self._parts, value)
        if self._rotate:
            obj.angle = self._angle
