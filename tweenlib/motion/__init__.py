"""Step-toward motion: one exact step from where a value is toward where it is going.

The factory the tween engine calls (``Tweener.follow(..., method=...)``)::

    make_motion(method: str, value: Any, **params: Any) -> Motion
        "approach"     half_life=  [space=, hue=]
        "move_toward"  max_delta_per_second=
        "smooth_damp"  smooth_time=  [max_speed=, velocity=]
        "spring"       stiffness=, damping=  [mass=, velocity=]   or   half_life=  [velocity=]

Every stepper it returns follows the ``Motion`` protocol, one signature for all:

- ``update(dt, target=None) -> value``: advance ``dt >= 0`` seconds toward ``target`` (the
  target may change every frame); ``None`` keeps the target the stepper holds (given when
  it was built, by ``retarget`` or by an earlier update) and raises ``TypeError`` if it
  never had one; negative, NaN or infinite ``dt`` raises ``ValueError``. ``step(dt,
  target)`` is the same method;
- ``value``, ``velocity`` (the same kind as the value);
- ``snap(value)``: jump to ``value``, the target kept (a second-order stepper stops there);
- ``arrived(tolerance) -> bool``: within ``tolerance`` of the target (``SmoothDamp`` and
  ``Spring`` also need a speed below ``tolerance``, so a ringing spring has not arrived).

``SmoothDamp`` and ``Spring`` hold a velocity of their own (the ``Inertial`` protocol): it is
settable (``velocity = v``) and ``kick(impulse)`` adds to it (recoil, screen shake).

A call that raises leaves the stepper as it was. Unknown methods and unknown or missing
parameters raise ``ValueError`` naming them (with the closest valid names).

The functions and classes, each exact at any frame rate (any split of a span into steps
gives the value of one step of the whole span, to rounding):

- :func:`approach` / :func:`approach_angle` / :class:`Approach`: exponential smoothing
  ``x ← g + (x − g)·2^(−dt/half_life)``;
- :func:`move_toward` / :func:`move_toward_angle` / :class:`MoveToward`: a step of bounded
  Euclidean length, never past the target;
- :class:`SmoothDamp`: the exact critically damped follow with ``ω = 2 / smooth_time``
  (optionally speed-limited);
- :class:`Spring`: the exact damped spring, under-, critically or over-damped.

Values are floats, tuples/lists, ndarrays (rows of points: the batch path) or vector
objects such as ``pygame.Vector2``; each comes back as the kind it went in as (a fresh
object: the caller's value is never aliased). A target may also be a tuple for a vector
object (``rect.center`` for a ``Vector2`` position) and vice versa, and one point for every
row of an array. ``Approach`` also takes colours (``pygame.Color``, ``"#rrggbb"``, or any
value with ``space=``), held as float channels. Floats take an inlined scalar path with no
numpy call; arrays take whole-array numpy; the two agree to 1e-12 (tested).
"""

from __future__ import annotations

from tweenlib.motion.approach import Approach, approach, approach_angle
from tweenlib.motion.factory import METHODS, Inertial, Motion, make_motion
from tweenlib.motion.move_toward import MoveToward, move_toward, move_toward_angle
from tweenlib.motion.smooth_damp import SmoothDamp
from tweenlib.motion.spring import CRITICAL_HALF_LIFE_OMEGA, Spring

__all__ = [
    "CRITICAL_HALF_LIFE_OMEGA",
    "METHODS",
    "Approach",
    "Inertial",
    "Motion",
    "MoveToward",
    "SmoothDamp",
    "Spring",
    "approach",
    "approach_angle",
    "make_motion",
    "move_toward",
    "move_toward_angle",
]
