"""``PropTween``: a tween that writes attributes of a target object.

Each property ``path`` blends from its start to its end value with the tween's ease,
``value = interpolate(start, end, ease(p))``, exact at the ends as in :class:`Tween`; the ends
are prepared once when the tween starts (:func:`tweenlib.interpolate.prepare`), as colours
in ``space`` when it is given (tuples and hex strings) or when they are hex strings. Which
values are given and which are read from the target depends on the mode:

- ``"to"``: the end is given; the start is read when the tween *starts* (after its delay);
- ``"from"``: the start is given; the end is the value read when it starts;
- ``"from_to"``: both given.

``immediate_render`` (default: on for ``"from"`` and ``"from_to"``, GSAP's default for
from-tweens) reads the values and writes the start values when the tween is *made*, so a
delayed or staggered entrance shows its first frame at once instead of popping when it
starts; ``immediate_render=False`` reads them when it starts. :meth:`~PropTween.invalidate`
forgets the values read: they are read again when the tween next starts.

A relative value (``"+=50"``, ``"-=10"``, or any value with ``relative=True``) is added to
the value read (``"to"``/``"from"``) or to the given start (``"from_to"``).

Checks: a property that cannot be written is refused when the tween is made, and so is a
number given for a vector attribute (``{"pos": 5.0}`` for a ``Vector2``; ``"+=5"`` offsets
every component and is fine). The values read when the tween starts must be finite: a
start (or a relative end) that is NaN or infinite raises ``ValueError`` naming the
property then, and the tween does not run.

With ``dynamic=True`` each end value given is a callable, read every frame the tween
writes: ``value = interpolate(start, end(), ease(p))`` (a tween chasing a moving target,
arriving exactly at where it is when the tween ends). :meth:`PropTween.reset_to` starts a
tween again from the values its target holds to new ends (what ``Tweener.quick_to`` calls).

When the target is gone (collected, or ``alive()`` is False) the tween is killed: no more
values, and its ``on_interrupt`` / ``on_kill`` fire.
:class:`Tweener` drives plain float tweens through a lean per-frame path; the tween leaves
that path (``_leave_fast``) before any control or change, so both give the same values.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from tweenlib._validate import non_negative
from tweenlib.tween._deps import resolve_ease
from tweenlib.tween._prop_checks import (
    MODES,
    check_options,
    check_props_dict,
    staged_resets,
)
from tweenlib.tween._prop_fast import FastPaths
from tweenlib.tween.animation import Sink
from tweenlib.tween.props import get_path, make_ref, watches_alive, writer_for
from tweenlib.tween.tween import incremental_value
from tweenlib.typing import EaseLike

if TYPE_CHECKING:
    from typing_extensions import Unpack

    from tweenlib.tween.options import AnimationOptions

__all__ = ["MODES", "OverwriteHook", "PropTween"]

#: What a Tweener calls when one of its attribute tweens starts: ``hook(tween, sink, key)``
#: (its overwrite policy; see :attr:`PropTween.overwrite_hook`).
OverwriteHook = Callable[["PropTween", Sink, float], None]


class PropTween(FastPaths):
    """Tween attributes of ``target``: ``props`` maps dotted paths to values.

    Usually made by :meth:`Tweener.to`, :meth:`Tweener.from_` or :meth:`Tweener.from_to`.

    >>> class Ship: x = 0.0
    >>> ship = Ship()
    >>> tw = PropTween(ship, {"x": "+=100"}, 2.0)
    >>> leftover = tw.update(0.5)  # the part of dt past the end: none while it runs
    >>> ship.x, leftover
    (25.0, 0.0)
    """

    _INCREMENTAL = True
    __slots__ = ("_hook", "_type_name")

    def __init__(
        self,
        target: object,
        props: dict[str, Any],
        duration: float,
        ease: EaseLike = "linear",
        *,
        mode: str = "to",
        start_props: dict[str, Any] | None = None,
        relative: bool = False,
        interpolator: Callable[[Any, Any, float], Any] | None = None,
        space: str | None = None,
        dynamic: bool = False,
        snap: bool = False,
        immediate_render: bool | None = None,
        **options: Unpack[AnimationOptions],
    ) -> None:
        cycle = non_negative("duration", duration)
        super().__init__(cycle, **options)
        check_options(mode, immediate_render, relative, interpolator, space, snap, dynamic)
        self._snap = snap
        self._dynamic = dynamic
        self._ease = self._fwd_ease = resolve_ease(ease)
        self._interp_opt = interpolator
        self._space = space
        self._mode = mode
        self._props = self._check_props(target, props, start_props, relative)
        self._ref = make_ref(target)
        self._alive = watches_alive(target)
        self._type_name = type(target).__name__
        self._hook: OverwriteHook | None = None
        self.on_rows = False
        """True while a Tweener drives this tween from its lean rows (engine protocol: set
        by the Tweener, cleared by the tween when it leaves them)."""
        self.lean_ok = (
            self._repeat == 0 and self._on_update is None and self._cycle > 0.0 and not dynamic
        )
        """What never changes of the lean-path conditions, checked once (engine protocol:
        the Tweener reads it each frame before it asks for :meth:`lean_rows`)."""
        if mode != "to" if immediate_render is None else immediate_render:
            self._render_start(target)

    def _render_start(self, target: Any) -> None:
        """``immediate_render``: read the values now and write the start values."""
        for prop in self._props:
            current = get_path(target, prop.parts)
            self._set_ends(prop, *self._ends(prop, current), "when the tween is made")
        for prop in self._props:
            prop.set(target, prop.start)

    # ------------------------------------------------------------------ state
    @property
    def target(self) -> Any:
        """The target object (None once it has been collected)."""
        return self._ref()

    @property
    def props(self) -> tuple[str, ...]:
        """The property paths this tween still drives."""
        return tuple(p.path for p in self._props)

    def value_at(self, time: Any) -> dict[str, Any]:
        """``{path: value}`` at local time ``time``; pure (before the start, the values the
        target holds now stand in for the start values still to be read)."""
        t = non_negative("time", time)
        if t > self._total:
            raise ValueError(f"time must be <= total_duration {self._total!r}, got {time!r}")
        k, p, mirrored = self._cycle_point(t)
        e = self._eased(p, mirrored)
        incremental = k and self._looping == "incremental"
        obj = self._ref()
        out = {}
        for prop in self._props:
            if prop.prep is not None and not self._dynamic:
                a, b, prep = prop.start, prop.end, prop.prep
            elif prop.prep is not None:
                a, b = prop.start, self._ends(prop, prop.start)[1]  # (dynamic: the end now)
                prep = self._prepare(prop, a, b)
            else:
                a, b = self._ends(prop, get_path(obj, prop.parts))
                prep = self._prepare(prop, a, b)
            if incremental:
                out[prop.path] = incremental_value(prep, e, k)
            else:
                out[prop.path] = a if p <= 0.0 else b if p >= 1.0 else prep.at(e)
        return out

    # ------------------------------------------------------------------ rendering
    def _begin(self, sink: Sink) -> None:
        key = self._k0 + self._ks * self._delay  # (the start's key, on the driver's clock)
        obj = self._target(sink, key)
        if obj is None:
            return
        for prop in self._props:
            if prop.prep is None:  # read once: restart and seek keep the values read
                self._set_writer(prop, writer_for(obj, prop.parts))
                self._set_ends(prop, *self._ends(prop, get_path(obj, prop.parts)))
        if self._hook is not None:
            self._hook(self, sink, key)

    def _settle(self, t: float, sink: Sink) -> None:
        obj = self._target(sink, self._k0 + self._ks * t)
        if obj is None:
            return
        if self._props and self._props[0].prep is None:
            if t <= self._delay:
                return  # invalidated and taken back before its start: nothing read to show
            self._begin(sink)  # invalidated while playing: read the values now
            if self._killed:
                return
        k, p, mirrored = self._cycle_point(t)
        if k and self._looping == "incremental":
            self._write(obj, self._eased(p, mirrored), k)
        elif p <= 0.0:
            for prop in self._props:
                prop.set(obj, prop.start)
        elif p >= 1.0:
            if self._dynamic:
                self._read_ends()
            for prop in self._props:
                prop.set(obj, prop.end)
        else:
            self._write(obj, self._eased(p, mirrored))

    def reset_to(self, props: dict[str, Any]) -> None:
        """Play again from the values the target holds now: the paths in ``props`` to their
        new ends (a value, ``"+=x"`` from the value now, or with ``dynamic=True`` a
        callable), the others to the ends they had. The tween restarts (time 0 now, its
        whole duration ahead, unpaused, forwards; ``on_start`` fires again when it
        starts) without a jump, since each start is the value shown. GSAP's ``resetTo``;
        what :meth:`Tweener.quick_to <tweenlib.tween.Tweener.quick_to>` calls.

        >>> class Ship: x = 0.0
        >>> ship = Ship()
        >>> tw = PropTween(ship, {"x": 100.0}, 1.0)
        >>> leftover = tw.update(0.5)
        >>> tw.reset_to({"x": 0.0}); leftover = tw.update(0.5)  # from 50 back toward 0
        >>> ship.x, tw.done
        (25.0, False)
        """
        self.check_root("reset_to()")
        if self._killed:
            raise RuntimeError(f"reset_to() on a killed {type(self).__name__}")
        if self._mode != "to":
            raise ValueError(
                f"reset_to() needs a tween made with to(), this one is {self._mode!r}"
            )
        check_props_dict(props)
        by_path = {prop.path: prop for prop in self._props}
        obj = self._ref()
        if obj is None:
            raise RuntimeError("reset_to(): the target is gone")
        staged = staged_resets(props, by_path, obj, self._dynamic)
        self._leave_fast()
        saved = [(p.given, p.rel, p.start, p.end, p.prep, p.floats) for p in self._props]
        try:
            given = {id(prop): (rel, val) for prop, rel, val in staged}
            for prop in self._props:
                prop.rel, prop.given = given.get(id(prop), (prop.rel, prop.given))
                if prop.prep is None:
                    self._set_writer(prop, writer_for(obj, prop.parts))
                current = get_path(obj, prop.parts)
                fresh = id(prop) in given or prop.prep is None  # (else: the end it had)
                end = self._ends(prop, current)[1] if fresh else prop.end
                self._set_ends(prop, current, end, "at reset_to()")
        except Exception:
            for prop, (g, r, a, b, prep, floats) in zip(self._props, saved, strict=True):
                prop.given, prop.rel, prop.start, prop.end, prop.prep, prop.floats = (
                    g,
                    r,
                    a,
                    b,
                    prep,
                    floats,
                )
            raise
        self.restart(include_delay=True)

    # ------------------------------------------------------------------ engine protocol
    # (what the Tweener running this tween calls; not for games)
    @property
    def overwrite_hook(self) -> OverwriteHook | None:
        """What the Tweener running this tween calls when it starts, ``hook(tween, sink,
        key)``: its overwrite policy (engine protocol: set by the Tweener; None until one
        runs it)."""
        return self._hook

    @overwrite_hook.setter
    def overwrite_hook(self, hook: OverwriteHook | None) -> None:
        if hook is not None and not callable(hook):
            raise TypeError(f"overwrite_hook must be callable or None, got {hook!r}")
        self._hook = hook

    def drop_props(self, paths: set[str], sink: Sink = None, key: float = 0.0) -> None:
        """Stop driving ``paths``; none left: kill (its kill callbacks to ``sink`` at ``key``
        during an update, else at once). Engine protocol: what ``Tweener.kill(target,
        props)`` and the overwrite call."""
        keep = [p for p in self._props if p.path not in paths]
        if len(keep) == len(self._props):
            return
        self._leave_fast()
        self._props = keep
        if not keep:
            self._kill_in(sink, key)

    def yield_props(self, paths: set[str], sink: Sink, key: float) -> None:
        """``overwrite="auto"``: a newer tween of the target starts driving ``paths`` (its
        start at ``key``); if this one is running (started, not completed, not killed) it
        stops driving them, as :meth:`drop_props` (engine protocol: what the Tweener's
        overwrite calls)."""
        if not self._killed and self._started and not self._completed:
            self.drop_props(paths, sink, key)

    def __repr__(self) -> str:
        return (
            f"PropTween({self._type_name}, {list(self.props)}, {self._cycle!r}, "
            f"mode={self._mode!r}, elapsed={self._now_time()!r})"
        )
