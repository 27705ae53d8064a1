"""``Spring``: a damped spring stepped by its exact closed-form solution.

The value ``x`` obeys ``m·x'' = −k·(x − g) − c·x'`` (stiffness ``k``, damping ``c``, mass
``m``, target ``g``). Each ``update(dt)`` applies the exact flow of that ODE over ``dt``
(see ``tweenlib.motion._damped``): under-damped (``ζ < 1``, rings), critically damped
(``ζ = 1``) and over-damped (``ζ > 1``), with ``ζ = c / (2·√(k·m))``. Because the step is
the exact solution, any split of a span into updates gives the value of one update of the
whole span (to rounding), at any frame rate.

``Spring.critical(value, target, half_life)`` builds the critically damped spring that,
from rest, covers half the gap in ``half_life``: from rest ``y(t) = y0·(1 + ωt)·e^{−ωt}``,
so ``(1 + ωh)·e^{−ωh} = 1/2``, whose root is ``ωh = −1 − W₋₁(−1/(2e))`` (Lambert W, lower
branch) ``= 1.6783469900166608…`` (solved once by Newton's method to full double precision;
the tests check it against ``scipy.special.lambertw``).

Between updates the state can be set: ``velocity = v``, ``kick(impulse)`` (``v ← v +
impulse``: recoil, screen shake about a rest position) and ``snap(value)`` (``x ← value,
v ← 0``; the target is kept). Each is a new initial condition of the same exact solution,
e.g. critically damped ``y(t) = (y0 + (v0 + ω·y0)·t)·e^{−ωt}`` for ``y = x − g``.
"""

from __future__ import annotations

import math
from typing import Any, Generic, TypeVar

import numpy as np

from tweenlib._validate import non_negative, positive
from tweenlib.motion import _values as vals
from tweenlib.motion._damped import Coefficients, flow

#: The root of ``(1 + x)·e^{−x} = 1/2``: ``ω·half_life`` of a critically damped spring.
CRITICAL_HALF_LIFE_OMEGA = 1.6783469900166608

_INF = math.inf


#: The kind of value the motion moves (a float, a tuple, an array, a vector).
V = TypeVar("V")
W = TypeVar("W")


class Spring(Generic[V]):
    """A damped spring pulling ``value`` toward ``target``; ``update(dt)`` steps it exactly.

    Values are floats, tuples/lists, ndarrays (component-wise) or vector objects such as
    ``pygame.Vector2``; ``value`` and ``velocity`` come back as the same kind.

    >>> s = Spring.critical(0.0, 10.0, half_life=0.25)
    >>> round(s.update(0.25), 12)
    5.0
    >>> s = Spring(0.0, 1.0, stiffness=100.0, damping=20.0)  # ζ = 1
    >>> s.damping_ratio
    1.0
    """

    __slots__ = ("_as_list", "_c", "_coef", "_g", "_k", "_kind", "_last", "_m", "_v", "_x")

    def __init__(
        self,
        value: V,
        target: V,
        stiffness: float,
        damping: float,
        mass: float = 1.0,
        *,
        velocity: V | None = None,
    ) -> None:
        k = positive("stiffness", stiffness)
        c = non_negative("damping", damping)
        m = positive("mass", mass)
        kind = vals.kind_of("value", value)
        x = vals.check("value", value)
        g = vals.check("target", target, kind, x)
        v = vals.zero(kind, x) if velocity is None else vals.check("velocity", velocity, kind, x)
        self._kind, self._as_list = kind, isinstance(value, list)
        self._x, self._v, self._g = x, v, g
        self._k, self._c, self._m = k, c, m
        alpha = c / (2.0 * m)
        # β² from the discriminant c² − 4km: exactly 0 for a critical spring built from ω.
        den = 4.0 * m * m
        beta_sq = (c * c - 4.0 * k * m) / den if den > 0.0 else _INF
        if not -_INF < beta_sq < _INF:  # c², km or m² overflowed (or underflowed to 0)
            w0 = math.sqrt(k / m)
            beta_sq = (alpha - w0) * (alpha + w0)
        if not (alpha < _INF and k / m < _INF and -_INF < beta_sq < _INF):
            raise ValueError(
                "stiffness, damping and mass must give finite rates c / 2m, k / m and "
                f"α² − k / m, got stiffness={stiffness!r}, damping={damping!r}, mass={mass!r}"
            )
        self._coef = (alpha, k / m, beta_sq)
        self._last: tuple[float, Coefficients] = (0.0, (1.0, 0.0, 0.0, 1.0))

    @classmethod
    def critical(
        cls, value: W, target: W, half_life: float, *, velocity: W | None = None
    ) -> Spring[W]:
        """A critically damped unit-mass spring closing half the gap from rest in ``half_life``.

        ``ω = CRITICAL_HALF_LIFE_OMEGA / half_life``, ``k = ω²``, ``c = 2ω``.
        """
        omega = CRITICAL_HALF_LIFE_OMEGA / positive("half_life", half_life)
        if not 0.0 < omega * omega < _INF:  # k = ω² must be a positive float
            raise ValueError(
                "half_life must give a stiffness (1.678 / half_life)² that is a positive "
                f"finite float (about 1.3e-154 <= half_life <= 7.5e161), got {half_life!r}"
            )
        build: Any = cls  # (a subclass builds itself; its value type is W, not V)
        spring: Spring[W] = build(
            value, target, omega * omega, 2.0 * omega, 1.0, velocity=velocity
        )
        return spring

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
        """The value the spring pulls toward."""
        value: V = vals.export(self._kind, self._g, self._as_list)
        return value

    @property
    def stiffness(self) -> float:
        return self._k

    @property
    def damping(self) -> float:
        return self._c

    @property
    def mass(self) -> float:
        return self._m

    @property
    def damping_ratio(self) -> float:
        """``ζ = c / (2·√(k·m))``: < 1 rings, 1 is critical, > 1 creeps."""
        return self._c / (2.0 * math.sqrt(self._k * self._m))

    def retarget(self, new_target: V) -> None:
        """Pull toward ``new_target`` from now on; value and velocity are kept."""
        self._g = vals.check("new_target", new_target, self._kind, self._x)

    def kick(self, impulse: V) -> None:
        """Add ``impulse`` to the velocity (``v ← v + impulse``): recoil, a hit, screen shake.

        >>> shake = Spring(0.0, 0.0, stiffness=400.0, damping=40.0)  # ω = 20, critical
        >>> shake.kick(10.0)  # y(t) = 10·t·e^{−20t}
        >>> round(shake.update(0.05), 12) == round(0.5 * 2.718281828459045**-1, 12)
        True
        """
        self._v = vals.kicked(self._kind, self._v, impulse, self._x)

    def snap(self, value: V) -> None:
        """Jump to ``value`` at rest (``x ← value, v ← 0``); the target is kept.

        >>> s = Spring.critical(0.0, 10.0, half_life=0.25)
        >>> s.update(0.1) > 0.0 and s.velocity > 0.0
        True
        >>> s.snap(0.0); round(s.update(0.25), 12)  # from rest again: half way
        5.0
        """
        kind = self._kind
        x = vals.check("value", value, kind, self._x)
        self._x, self._v = x, vals.zero(kind, x)

    def update(self, dt: float, target: V | None = None) -> V:
        """Pull toward ``target`` (kept for later; the current target if ``None``), advance
        ``dt`` seconds along the exact solution and return the value.

        ``dt == 0`` changes the value and velocity in nothing (a target is taken).
        """
        if self._kind == vals.NUM and type(dt) is float and 0.0 < dt < 1e309:
            if target is None:  # the scalar path, inlined
                g = self._g
            elif type(target) is float and -1e309 < target < 1e309:  # type: ignore[operator]
                g = target
            else:
                g = None  # not a finite float: the general path checks it
            if g is not None:
                a11, a12, a21, a22 = self._flow(dt)
                y, v = self._x - g, self._v
                x = g + a11 * y + a12 * v
                v = a21 * y + a22 * v
                if -1e309 < x + v < 1e309:  # (an overflowed product: the general path below)
                    self._x, self._v, self._g = x, v, g
                    value: V = x
                    return value
        dt = vals.check_dt(dt)
        kind = self._kind
        g = self._g if target is None else vals.check("target", target, kind, self._x)
        if dt == 0.0:  # exactly nothing: g + (x − g) need not round back to x
            self._g = g
            value = vals.export(kind, self._x, self._as_list)
            return value
        with np.errstate(over="ignore", invalid="ignore"):  # checked just below
            x, v = vals.flow_step(kind, self._flow(dt), self._x, self._v, g)
        if not (vals.finite(kind, x) and vals.finite(kind, v)):
            raise vals.refuse_overflow(dt, vals.export(kind, g, self._as_list))
        self._x, self._v, self._g = x, v, g
        value = vals.export(kind, x, self._as_list)
        return value

    step = update
    """The ``Motion`` step: ``update(dt, target)``."""

    def _flow(self, dt: float) -> Coefficients:
        """The flow over ``dt``, kept for the next call: games mostly repeat one frame time."""
        if dt != self._last[0]:
            self._last = (dt, flow(*self._coef, dt))
        return self._last[1]

    def at_rest(self, tolerance: float) -> bool:
        """Whether ``|value − target| <= tolerance`` and ``|velocity| <= tolerance``.

        Lengths are Euclidean over the whole vector; for arrays every row must be at rest.
        """
        tol = non_negative("tolerance", tolerance)
        kind = self._kind
        gap = vals.norm(kind, vals.sub(kind, self._x, self._g))
        speed = vals.norm(kind, self._v)
        return (
            bool((gap <= tol).all() and (speed <= tol).all())
            if kind == vals.ARR
            else (gap <= tol and speed <= tol)
        )

    arrived = at_rest
    """The same as :meth:`at_rest`."""

    def __repr__(self) -> str:
        return (
            f"Spring(value={self.value!r}, target={self.target!r}, stiffness={self._k!r}, "
            f"damping={self._c!r}, mass={self._m!r}, velocity={self.velocity!r})"
        )
