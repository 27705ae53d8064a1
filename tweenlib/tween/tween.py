"""``Tween``: a value blended from ``start`` to ``end`` over ``duration`` seconds.

At local time ``t`` (see :mod:`tweenlib.tween.animation` for loops, yoyo and callbacks) the
value is ``interpolate(start, end, ease(p))`` with ``p`` the fraction of the current loop.
The ends are exact by construction, not by arithmetic: ``p = 0`` gives ``start`` itself and
``p = 1`` gives ``end`` itself (a finished tween never computes ``start + delta × 1``),
so a finished tween holds exactly ``end`` (a yoyo with an even number of plays, exactly
``start``). With ``loop="incremental"`` loop ``k`` blends ``start + k·(end − start)`` to
``end + k·(end − start)`` (in the value's columns: numbers, vectors, a colour's blending
space), so each loop continues from where the last ended (:func:`incremental_value`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import partial
from typing import TYPE_CHECKING, Any, Generic, TypeVar, overload

import numpy as np

from tweenlib._validate import choice, finite_array, non_negative
from tweenlib.interpolate import SPACES, Prepared, lerp_color, prepare
from tweenlib.tween._deps import interpolator_for, resolve_ease
from tweenlib.tween.animation import LOOP_DUST, Animation, Sink
from tweenlib.tween.clock import Event, fire
from tweenlib.typing import EaseLike, FloatArray

if TYPE_CHECKING:  # typeshed knows typing_extensions; at run time it need not be installed
    from typing_extensions import Unpack

    from tweenlib.tween.options import ValueOptions

__all__ = [
    "Tween",
    "check_incremental",
    "check_space",
    "incremental_value",
    "is_real",
    "prepare_ends",
]

#: The type of a tween's value: what ``start`` and ``end`` are (``float`` for numbers).
V = TypeVar("V")


def check_space(space: Any, interpolator: Any) -> None:
    """Refuse a ``space`` that is not a colour space (naming the closest), or one given
    together with an ``interpolator``."""
    if space is None:
        return
    choice("space", space, SPACES)
    if interpolator is not None:
        raise TypeError(
            f"give interpolator or space, not both: interpolator={interpolator!r}, space={space!r}"
        )


def prepare_ends(
    name: str, a: Any, b: Any, space: str | None, interpolator: Callable[..., Any] | None
) -> Prepared[Any]:
    """``prepare(a, b, space=..., interpolator=...)``, refusing NaN/inf numbers and values it
    cannot blend with an error naming ``name``."""
    for label, v in (("start", a), ("end", b)):
        if isinstance(v, float) and not math.isfinite(v):
            raise ValueError(f"{name} {label} value must be finite, got {v!r}")
    try:
        return prepare(a, b, space=space, interpolator=interpolator)
    except (TypeError, ValueError) as exc:
        raise type(exc)(f"{name} cannot blend {a!r} -> {b!r}: {exc}") from None


def check_incremental(name: str, prep: Prepared[Any]) -> None:
    """Refuse ``loop="incremental"`` for values without a column form (nothing to add up)."""
    if prep.width is None:
        raise ValueError(
            f"loop='incremental' adds the difference of the ends each loop: {name} has "
            "values without a column form (an array, or a plain interpolator function)"
        )


def incremental_value(prep: Prepared[Any], e: float, k: int) -> Any:
    """The value at eased knob ``e`` of loop ``k`` of an incremental loop: the blend of the
    columns, shifted by ``k × (end − start)``."""
    a, b = prep.start_columns, prep.end_columns
    assert a is not None and b is not None
    return prep.from_columns(
        [(1.0 - e) * x + e * y + k * (y - x) for x, y in zip(a, b, strict=True)]
    )


def batch_interpolator(
    start: Any, space: str | None, interpolator: Callable[..., Any] | None
) -> Callable[..., Any]:
    """The ``fn(a, b, t)`` for an ndarray of ``t`` (``value_at`` with an array): the given
    one, ``lerp_color`` in ``space`` for colours, else ``interpolator_for(start)``."""
    if interpolator is not None:
        return interpolator
    if space is not None or isinstance(start, str):
        return partial(lerp_color, space=space or "hsv")
    return interpolator_for(start)


def is_real(v: Any) -> bool:
    """Whether ``v`` is an int or a float (a bool is not): a number tween blends such ends
    as floats, and an attribute tween keeps their float columns.

    >>> is_real(2), is_real(2.5), is_real(True), is_real("2")
    (True, True, False, False)
    """
    return isinstance(v, (int, float)) and not isinstance(v, bool)


class Tween(Animation, Generic[V]):
    """A value tween: ``value = interpolate(start, end, ease(p))`` over ``duration`` seconds.

    ``ease`` is anything :func:`tweenlib.easing.get` accepts; the ends are prepared once,
    here, by :func:`tweenlib.interpolate.prepare` with ``interpolator`` (default: the one for
    ``type(start)``) or, with ``space`` (one of ``SPACES``) or hex-string ends, as colours
    (``lerp_color(start, end, e, space)``). ``repeat=-1`` repeats forever; ``yoyo`` plays odd
    loops backwards.

    >>> Tween((255, 0, 0), "#0000ff", 1.0, space="oklab").value_at(0.5)
    (140, 83, 162)

    >>> tw = Tween(0.0, 100.0, 2.0, delay=1.0)
    >>> leftover = tw.update(2.0)  # the part of dt past the end: none while it runs
    >>> tw.value, leftover
    (50.0, 0.0)
    >>> tw.value_at(3.0), tw.total_duration
    (100.0, 3.0)
    """

    _INCREMENTAL = True
    __slots__ = ("_ease", "_end", "_floats", "_interp", "_prep", "_quick", "_start", "_value")

    @overload
    def __init__(
        self: Tween[float],
        start: float,
        end: float,
        duration: float,
        ease: EaseLike = "linear",
        **options: Unpack[ValueOptions],
    ) -> None: ...
    @overload
    def __init__(
        self,
        start: V,
        end: V,
        duration: float,
        ease: EaseLike = "linear",
        **options: Unpack[ValueOptions],
    ) -> None: ...
    def __init__(
        self,
        start: Any,
        end: Any,
        duration: float,
        ease: EaseLike = "linear",
        *,
        interpolator: Callable[[Any, Any, float], Any] | None = None,
        space: str | None = None,
        **options: Any,
    ) -> None:
        cycle = non_negative("duration", duration)
        super().__init__(cycle, **options)
        self._ease = self._fwd_ease = resolve_ease(ease)
        if interpolator is not None and not callable(interpolator):
            raise TypeError(f"interpolator must be callable, got {interpolator!r}")
        check_space(space, interpolator)
        self._prep = prepare_ends("Tween", start, end, space, interpolator)
        if self._looping == "incremental":
            check_incremental("Tween", self._prep)
        self._interp = batch_interpolator(start, space, interpolator)
        self._start, self._end, self._value = start, end, start
        # Plain numbers with the default blend: (1 − e)·a + e·b inline, checked once here.
        self._floats = (
            (float(start), float(end))
            if interpolator is None and space is None and is_real(start) and is_real(end)
            else None
        )
        # The short path of update(): one play of numbers, nothing to call per frame.
        self._quick = (
            self._floats
            if self._repeat == 0 and self._on_update is None and self._cycle > 0.0
            else None
        )

    @property
    def start(self) -> V:
        """The value at time 0."""
        return self._start  # type: ignore[no-any-return]

    @property
    def end(self) -> V:
        """The value at the end of a forward play."""
        return self._end  # type: ignore[no-any-return]

    @property
    def value(self) -> V:
        """The value at the current local time."""
        return self._value  # type: ignore[no-any-return]

    @overload
    def value_at(self, time: float) -> V: ...
    @overload
    def value_at(self, time: FloatArray) -> FloatArray: ...
    def value_at(self, time: float | FloatArray) -> V | FloatArray:
        """The value at local time ``time`` (delay included); pure, changes nothing.

        A float gives the value (scalar path); an ndarray of ``m`` times gives an array of
        ``m`` values, shape ``(m,)`` for numbers or ``(m, dim)`` for vectors (batch path:
        whole-array numpy, needs an ease and interpolator that take arrays, as the built-in
        ones do). Both give the exact ``start``/``end`` at the ends.

        >>> Tween(0.0, 8.0, 1.0, repeat=1, yoyo=True).value_at(1.25)
        6.0
        >>> Tween(0.0, 8.0, 1.0, repeat=1, yoyo=True).value_at(np.array([0.0, 0.5, 1.25, 2.0]))
        array([0., 4., 6., 0.])
        """
        if isinstance(time, np.ndarray):
            return self._value_at_batch(time)  # type: ignore[no-any-return]
        t = non_negative("time", time)
        if t > self._total:
            raise ValueError(f"time must be <= total_duration {self._total!r}, got {time!r}")
        return self._value_at(t)  # type: ignore[no-any-return]

    def _value_at_batch(self, time: FloatArray) -> Any:
        t = finite_array("time", time)
        bad = (t < 0.0) | (t > self._total)
        if bad.any():
            raise ValueError(
                f"time must be in [0, total_duration {self._total!r}], got {t[bad].flat[0]!r}"
            )
        k, p, mirrored = self._cycle_points_batch(t)
        e = np.asarray(self._ease(p), dtype=np.float64)
        if self._back_ease is not None:
            back = np.asarray(self._back_ease(p), dtype=np.float64)  # type: ignore[arg-type]
            e = np.where(mirrored > 0.0, back, e)
        incremental = self._looping == "incremental"
        if self._floats is not None:
            a, b = self._floats
            out = np.where(p <= 0.0, a, np.where(p >= 1.0, b, (1.0 - e) * a + e * b))
            return out + k * (b - a) if incremental else out
        if incremental:  # (row by row: the scalar path's arithmetic, value by value)
            return np.array([self._value_at(float(x)) for x in t], dtype=np.float64)
        out = np.array(self._interp(self._start, self._end, e), dtype=np.float64)
        a, b = self._start, self._end
        if isinstance(a, str) or isinstance(b, str):  # hex colours: their rows on 0-255
            a, b = self._interp(a, b, np.array([0.0, 1.0]))
        out[p <= 0.0] = np.asarray(a, dtype=np.float64)
        out[p >= 1.0] = np.asarray(b, dtype=np.float64)
        return out

    def _value_at(self, t: float) -> Any:
        k, p, mirrored = self._cycle_point(t)
        e = self._eased(p, mirrored)
        if k and self._looping == "incremental":
            return incremental_value(self._prep, e, k)
        if p <= 0.0:
            return self._start
        if p >= 1.0:
            return self._end
        if self._floats is not None:
            a, b = self._floats
            return (1.0 - e) * a + e * b  # what interpolate gives for numbers, minus checks
        return self._prep.at(e)

    def _settle(self, t: float, sink: Sink) -> None:
        self._value = self._value_at(t)

    def update(self, dt: float) -> float:
        """Advance by ``dt`` seconds; see :meth:`Animation.update`.

        A running one-play number tween without ``on_update`` takes a short path here: the
        same arithmetic as the general one (``t = base + (now − t0)``,
        ``p = (t − delay) / duration``) without the loop bookkeeping it does not need.
        """
        if (
            self._quick
            and dt.__class__ is float
            and 0.0 < dt < math.inf
            and self._started
            and self._rate == 1.0
            and not (self._finished or self._killed)
            and self._parent is None
            and self._driver is None
            and self._clock.now + dt < math.inf
        ):
            t = self._base + (self._clock.advance(dt) - self._t0)
            u, c = t - self._delay, self._cycle
            if u < c - LOOP_DUST * c:  # still inside the one play (as _phase decides)
                e = self._ease(u / c)
                a, b = self._quick
                self._value = (1.0 - e) * a + e * b
                self._time = t
                return 0.0
            sink: list[Event] = []  # the end: the general path renders it (clock advanced)
            left = self.sync(sink)
            if sink:
                fire(sink)
            return left
        return super().update(dt)

    def __repr__(self) -> str:
        return (
            f"Tween({self._start!r}, {self._end!r}, {self._cycle!r}, "
            f"elapsed={self._time!r}, value={self._value!r})"
        )
