"""``SmoothDamp``: follow a target along the exact critically damped solution.

With ``ω = 2 / smooth_time`` and ``y = x − g`` the motion is ``y'' + 2ω·y' + ω²·y = 0``,
solved exactly over each step (for a fixed target ``g``)::

    x(t) = g + (c1 + c2·t)·e^{−ωt},   c1 = x0 − g,   c2 = v0 + ω·c1
    v(t) = (v0 − ω·c2·t)·e^{−ωt}

Common engines (Unity's ``Mathf.SmoothDamp``, after *Game Programming Gems 4* §1.10)
replace ``e^{−ωt}`` by the polynomial ``1 / (1 + x + 0.48x² + 0.235x³)`` and step it frame
by frame, so their result drifts with the frame rate. Here any split of a span into updates
toward a fixed target gives the value of one update of the whole span, to rounding.

``max_speed`` keeps that property. Unity clamps the target to at most
``D = max_speed·smooth_time`` from the value, every frame, which in the limit of small
frames means: while the target is farther than ``D``, the value chases a point ``D`` ahead
of itself, ``x'' = −2ω·x' + ω²·D·u`` (``u`` the unit direction to the target), whose
terminal speed is ``ω·D / 2 = max_speed``. We solve that limit exactly, in two phases:

- **far** (entered when a new target is farther than ``D``): ``u`` is fixed at that moment
  and ``x(t) = x0 + V·t + (v0 − V)·(1 − e^{−2ωt}) / 2ω`` with ``V = max_speed·u``, until the
  distance along ``u``, ``s(t) = (g − x(t))·u``, falls to ``D``; that time is the root of a
  convex-or-concave function on the step and is found by bisection to full precision.
- **near**: the critically damped solution above, toward the real target.

For vectors a velocity across ``u`` simply decays (as ``e^{−2ωt}``) during the far phase;
the near phase then closes any offset it left. The phase and ``u`` are part of the state
and change only when the target changes (any update whose target differs from the last one
re-aims), so for a fixed target every split agrees; a target that moves every frame
behaves like Unity's per-frame clamp.

The state can also be set between updates: ``velocity = v`` (any finite value of the
value's kind), ``kick(impulse)`` (``v ← v + impulse``: recoil, a shove, screen shake) and
``snap(value)`` (``x ← value, v ← 0``; the target is kept). Each is an exact new initial
condition of the same solution, so the splits still agree from there on. ``update(dt)``
without a target keeps following the one the motion holds (from ``target=`` when built,
:meth:`SmoothDamp.retarget` or the last update); a jump by ``snap`` re-aims the far phase,
as a new target does.
"""

from __future__ import annotations

import math
from typing import Any, Generic, TypeVar

import numpy as np

from tweenlib._validate import non_negative, positive
from tweenlib.motion import _values as vals
from tweenlib.motion._damped import critical_flow, critical_flow_array

_INF = math.inf
#: Bisection halvings for the end of the far phase: the step shrinks by 2⁻⁶⁴, below rounding.
_HALVINGS = 64


#: The kind of value the motion moves (a float, a tuple, an array, a vector).
V = TypeVar("V")


class SmoothDamp(Generic[V]):
    """A value following a target like a critically damped spring of time scale ``smooth_time``.

    Values are floats, tuples/lists, ndarrays (component-wise; rows for ``max_speed``) or
    vector objects such as ``pygame.Vector2``; the value's kind is kept.

    >>> sd = SmoothDamp(0.0, smooth_time=0.3)
    >>> round(sd.update(1.0, 10.0), 12)
    9.902431408564
    >>> sd = SmoothDamp(0.0, smooth_time=0.3)
    >>> for _ in range(60):
    ...     x = sd.update(1 / 60, 10.0)
    >>> round(x, 12)
    9.902431408564
    """

    __slots__ = (
        "_as_list",
        "_dir",
        "_far",
        "_g",
        "_kind",
        "_limit",
        "_max_speed",
        "_omega",
        "_scalar",
        "_smooth_time",
        "_targeted",
        "_v",
        "_x",
    )

    def __init__(
        self,
        value: V,
        smooth_time: float,
        max_speed: float = _INF,
        *,
        velocity: V | None = None,
        target: V | None = None,
    ) -> None:
        st = vals.time_scale("smooth_time", smooth_time, 2.0)  # ω = 2 / smooth_time finite
        top = _INF if max_speed == _INF else positive("max_speed", max_speed)
        kind = vals.kind_of("value", value)
        x = vals.check("value", value)
        v = vals.zero(kind, x) if velocity is None else vals.check("velocity", velocity, kind, x)
        g = x if target is None else vals.check("target", target, kind, x)
        self._kind, self._as_list = kind, isinstance(value, list)
        self._scalar = kind == vals.NUM  # the inlined float path in update
        self._x, self._v, self._g = x, v, x  # at rest on its own target until given one
        self._targeted = False
        self._smooth_time, self._omega = st, 2.0 / st
        self._max_speed, self._limit = top, top * st
        if kind == vals.ARR:
            self._far: Any = np.zeros((*x.shape[:-1], 1), dtype=bool)
            self._dir: Any = np.zeros_like(x)
        else:
            self._far, self._dir = False, None
        if target is not None:
            self._take(g, "target")

    @property
    def value(self) -> V:
        """The current value (a fresh object of the value's kind)."""
        value: V = vals.export(self._kind, self._x, self._as_list)
        return value

    @property
    def velocity(self) -> V:
        """The current velocity ``dx/dt`` (same kind as the value); settable to any finite
        value of that kind and shape (an array takes one velocity for every row)."""
        value: V = vals.export(self._kind, self._v, self._as_list)
        return value

    @velocity.setter
    def velocity(self, velocity: V) -> None:
        self._v = vals.check("velocity", velocity, self._kind, self._x)

    @property
    def target(self) -> V:
        """The target followed: from ``target=``, :meth:`retarget` or the last update (the
        starting value before any)."""
        value: V = vals.export(self._kind, self._g, self._as_list)
        return value

    @property
    def smooth_time(self) -> float:
        return self._smooth_time

    @property
    def max_speed(self) -> float:
        return self._max_speed

    def retarget(self, new_target: V) -> None:
        """Follow ``new_target`` from now on; value and velocity are kept (the far phase of
        a ``max_speed`` is aimed now, from the current value, as an update's new target is).
        """
        self._take(vals.check("new_target", new_target, self._kind, self._x), "new_target")

    def kick(self, impulse: V) -> None:
        """Add ``impulse`` to the velocity (``v ← v + impulse``): a shove, recoil, screen shake.

        >>> sd = SmoothDamp(0.0, smooth_time=0.5, target=0.0)
        >>> sd.kick(4.0)  # from rest on the target: x(t) = 4·t·e^{−4t} (ω = 4)
        >>> round(sd.update(0.25), 12) == round(4 * 0.25 * 2.718281828459045**-1, 12)
        True
        """
        self._v = vals.kicked(self._kind, self._v, impulse, self._x)

    def snap(self, value: V) -> None:
        """Jump to ``value`` at rest (``x ← value, v ← 0``); the target is kept.

        >>> sd = SmoothDamp(0.0, smooth_time=0.3, target=10.0)
        >>> sd.update(0.2) != 0.0 and sd.velocity != 0.0
        True
        >>> sd.snap(10.0); (sd.value, sd.velocity, sd.update(1.0))
        (10.0, 0.0, 10.0)
        """
        kind = self._kind
        x = vals.check("value", value, kind, self._x)
        far, u = self._aimed(self._g, x, "value", every=True)  # as for a new target
        self._x, self._v, self._far, self._dir = x, vals.zero(kind, x), far, u

    def _take(self, g: Any, name: str) -> None:
        """Follow the held target ``g`` (aiming the far phase if it changed)."""
        far, u = self._aimed(g, self._x, name)
        self._g, self._far, self._dir, self._targeted = g, far, u, True

    def _aimed(self, g: Any, x: Any, name: str, every: bool = False) -> tuple[Any, Any]:
        """``_aim`` for a call that changes no value now (``retarget``, ``snap``, ``dt = 0``):
        a direction that overflowed is refused here, naming ``name``, not at a later update."""
        if self._limit == _INF:
            return self._far, self._dir
        far, u = self._aim(g, x, self._far, self._dir, every)
        if u is not None and not vals.finite(self._kind, u):
            raise ValueError(
                f"{name}: the distance between value and target lies past the float range "
                f"(±{vals.MAX!r}), so max_speed has no direction to aim along; nothing was "
                "changed"
            )
        return far, u

    def update(self, dt: float, target: V | None = None) -> V:
        """Advance ``dt`` seconds toward ``target`` (the held target if ``None``) and return
        the new value.

        ``dt == 0`` changes the value and velocity in nothing (the target is taken).
        """
        if target is None:
            if not self._targeted:
                raise vals.no_target(
                    "SmoothDamp", ", retarget(target), or SmoothDamp(..., target=)"
                )
            target = self._g  # the held form: checking it again gives it back
        if (
            type(dt) is float
            and type(target) is float
            and self._scalar
            and self._far is False
            and 0.0 < dt < 1e309  # 1e309 parses to inf: a constant, not a global lookup
            and -1e309 < target < 1e309
            and (self._limit == 1e309 or target == self._g)
        ):  # the scalar path, inlined: one exp and a few multiplies
            w, y, v = self._omega, self._x - target, self._v
            c2 = v + w * y
            e = math.exp(-w * dt)
            es = dt * e  # t·e^{−ωt} as one factor: no inf·0 for a huge dt
            x = target + y * e + c2 * es
            v = v * e - w * c2 * es
            if -1e309 < x + v < 1e309:  # (an overflowed product: the general path below)
                self._x, self._v, self._g, self._targeted = x, v, target, True
                value: V = x
                return value
        value = self._update(vals.check_dt(dt), target)
        return value

    step = update
    """The ``Motion`` step: ``update(dt, target)``."""

    def _update(self, dt: float, target: Any) -> Any:
        kind = self._kind
        g = vals.check("target", target, kind, self._x)
        if dt == 0.0:  # exactly nothing: g + (x − g) need not round back to x
            self._take(g, "target")
            return vals.export(kind, self._x, self._as_list)
        far, u = self._far, self._dir
        if self._limit < _INF:
            far, u = self._aim(g, self._x, far, u)
        advance = self._advance_rows if kind == vals.ARR else self._advance_one
        with np.errstate(over="ignore", invalid="ignore"):  # checked just below
            x, v, far = advance(dt, g, far, u)
        if not (vals.finite(kind, x) and vals.finite(kind, v)):
            raise vals.refuse_overflow(dt, target)
        self._x, self._v, self._g, self._far, self._dir = x, v, g, far, u
        self._targeted = True
        return vals.export(kind, x, self._as_list)

    def _aim(self, g: Any, x: Any, far: Any, u: Any, every: bool = False) -> tuple[Any, Any]:
        """Re-enter the far phase from ``x`` where the target changed (everywhere with
        ``every``: the value jumped) and lies farther than ``D``."""
        kind = self._kind
        if kind != vals.ARR:  # one vector: plain Python, no numpy on the scalar path
            if not every and vals.same(kind, g, self._g):
                return far, u
            d = vals.sub(kind, g, x)
            dist = vals.norm(kind, d)
            return (True, vals.scale(kind, 1.0 / dist, d)) if dist > self._limit else (False, None)
        changed = np.ones_like(far) if every else ~vals.same(kind, g, self._g)
        if not changed.any():
            return far, u
        d = g - x
        dist = vals.norm(kind, d)
        unit = d / np.where(dist > 0.0, dist, 1.0)
        return np.where(changed, dist > self._limit, far), np.where(changed, unit, u)

    def _advance_one(self, dt: float, g: Any, far: bool, u: Any) -> tuple[Any, Any, bool]:
        kind, x, v, w = self._kind, self._x, self._v, self._omega
        rest = dt
        if far:
            a, top = 2.0 * w, self._max_speed
            excess = vals.dot(kind, vals.sub(kind, g, x), u) - self._limit
            along = vals.dot(kind, v, u)
            far = _gap(excess, along, top, a, dt) > 0.0
            t_far = dt if far else _far_time(excess, along, top, a, dt)
            x, v = self._far_flow(x, v, u, t_far)
            rest = dt - t_far
        if not far:
            x, v = vals.flow_step(kind, critical_flow(w, rest), x, v, g)
        return x, v, far

    def _far_flow(self, x: Any, v: Any, u: Any, t: Any) -> tuple[Any, Any]:
        """The far phase over ``t``: chase at terminal velocity ``V = max_speed·u``."""
        kind, a = self._kind, 2.0 * self._omega
        q = -np.expm1(-a * t) if kind == vals.ARR else -math.expm1(-a * t)  # 1 − e^{−at}
        m = q / a
        big_v = vals.scale(kind, self._max_speed, u)
        return vals.affine(kind, x, t - m, big_v, m, v), vals.comb(kind, q, big_v, 1.0 - q, v)

    def _advance_rows(self, dt: float, g: Any, far: Any, u: Any) -> tuple[Any, Any, Any]:
        """The batch path: every row at once, far rows by masks (no loop over rows)."""
        x, v, w = self._x, self._v, self._omega
        if not far.any():
            a11, a12, a21, a22 = critical_flow(w, dt)
            y = x - g
            return g + a11 * y + a12 * v, a21 * y + a22 * v, far
        a, top = 2.0 * w, self._max_speed
        excess = np.sum((g - x) * u, axis=-1, keepdims=True) - self._limit
        along = np.sum(v * u, axis=-1, keepdims=True)
        stay = far & (_gap(excess, along, top, a, dt) > 0.0)
        t_far = np.where(stay, dt, 0.0)
        cross = far & ~stay
        if cross.any():
            t_far[cross] = _far_time_array(excess[cross], along[cross], top, a, dt)
        x, v = self._far_flow(x, v, u, t_far)
        a11, a12, a21, a22 = critical_flow_array(w, dt - t_far)
        y = x - g
        near_x, near_v = g + a11 * y + a12 * v, a21 * y + a22 * v
        return np.where(stay, x, near_x), np.where(stay, v, near_v), stay

    def arrived(self, tolerance: float) -> bool:
        """Whether ``|value − target| <= tolerance`` and ``|velocity| <= tolerance`` (all rows)."""
        tol = non_negative("tolerance", tolerance)
        kind = self._kind
        gap = vals.norm(kind, vals.sub(kind, self._x, self._g))
        speed = vals.norm(kind, self._v)
        if kind == vals.ARR:
            return bool((gap <= tol).all() and (speed <= tol).all())
        return bool(gap <= tol and speed <= tol)

    def __repr__(self) -> str:
        return (
            f"SmoothDamp(value={self.value!r}, smooth_time={self._smooth_time!r}, "
            f"max_speed={self._max_speed!r}, velocity={self.velocity!r})"
        )


def _gap(excess: Any, along: Any, top: float, a: float, t: float) -> Any:
    """``s(t) − D`` in the far phase: how much farther than ``D`` the target is after ``t``."""
    m = -math.expm1(-a * t) / a
    return excess - (t - m) * top - m * along


def _far_time(excess: float, along: float, top: float, a: float, dt: float) -> float:
    """When, within a step of ``dt`` in which it ends (``_gap(dt) <= 0``), the far phase ends."""
    if excess <= 0.0:
        return 0.0
    lo, hi = 0.0, dt  # _gap(lo) > 0 >= _gap(hi); one crossing (s is convex or concave)
    for _ in range(_HALVINGS):
        mid = 0.5 * (lo + hi)
        if _gap(excess, along, top, a, mid) > 0.0:
            lo = mid
        else:
            hi = mid
    return hi


def _far_time_array(excess: Any, along: Any, top: float, a: float, dt: float) -> Any:
    """``_far_time`` for rows that all cross within this step (``_gap(dt) <= 0``)."""
    lo, hi = np.zeros_like(excess), np.full_like(excess, dt)
    for _ in range(_HALVINGS):
        mid = 0.5 * (lo + hi)
        m = -np.expm1(-a * mid) / a
        ahead = excess - (mid - m) * top - m * along > 0.0
        lo, hi = np.where(ahead, mid, lo), np.where(ahead, hi, mid)
    return np.where(excess <= 0.0, 0.0, hi)
