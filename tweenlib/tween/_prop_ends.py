"""An attribute tween's properties: one record per property, its ends and the blend between
them (internal: :class:`~tweenlib.tween.PropTween` inherits :class:`PropEnds`).

A :class:`Prop` keeps what one property path of a tween needs every frame: how it is written
(``setattr`` of a plain attribute, or the path write of a dotted one, through the
attribute's writer), the value given for it, and the ends once the tween has them. The ends
come from the mode (module docstring of :mod:`tweenlib.tween.attr`): given values pass
through the attribute's writer first, so they take its type; a relative value is added to
the value read or to the given start; the two are checked finite and prepared once
(:func:`tweenlib.tween.tween.prepare_ends`), and numbers with the default blend also keep
their two floats, which the scalar paths blend as ``interpolate`` does. The records are
made, and every value checked by a trial blend, when the tween is made, so that what cannot
blend is refused at that call.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from tweenlib._validate import is_finite_value
from tweenlib.interpolate import Prepared
from tweenlib.tween._prop_checks import (
    check_dynamic_end,
    check_kind,
    check_props_dict,
    check_start_props,
    is_real,
)
from tweenlib.tween.animation import Animation, Sink
from tweenlib.tween.props import (
    add_offset,
    check_writable,
    parse_relative,
    set_path,
    snapping,
    writer_for,
)
from tweenlib.tween.tween import check_incremental, incremental_value, prepare_ends

__all__ = ["Prop", "PropEnds"]


class Prop:
    """One property of a PropTween: its path and its start/end (given or read)."""

    __slots__ = (
        "end",
        "fit",
        "floats",
        "given",
        "given_start",
        "name",
        "parts",
        "path",
        "prep",
        "rel",
        "start",
        "writer",
    )

    def __init__(self, path: str, parts: tuple[str, ...], given: Any, rel: bool) -> None:
        self.path, self.parts, self.given, self.rel = path, parts, given, rel
        self.name = parts[0] if len(parts) == 1 else None  # a plain attribute: setattr
        self.given_start: Any = None
        self.start: Any = None
        self.end: Any = None
        self.prep: Prepared[Any] | None = None  # the ends prepared when the tween starts
        self.floats: tuple[float, float] | None = None  # numbers with the default blend
        self.writer: Callable[[Any], Any] | None = None  # see props.register_writer
        self.fit: Callable[[Any], Any] | None = None  # the writer before any snapping

    def set(self, obj: Any, value: Any) -> None:
        """Write ``value`` to ``obj``'s property through the writer (``put`` inlined: this
        runs for every property every frame on the scalar paths)."""
        if self.writer is not None:
            value = self.writer(value)
        if self.name is not None:
            setattr(obj, self.name, value)
        else:
            set_path(obj, self.parts, value)

    def put(self, obj: Any, value: Any) -> None:
        """Write an already converted ``value`` (the writer applied, or none needed)."""
        if self.name is not None:
            setattr(obj, self.name, value)
        else:
            set_path(obj, self.parts, value)


class PropEnds(Animation):
    """The target, its property records and their ends (see the module docstring)."""

    __slots__ = (
        "_alive",
        "_dynamic",
        "_interp_opt",
        "_mode",
        "_props",
        "_ref",
        "_snap",
        "_space",
    )

    if TYPE_CHECKING:  # (set in PropTween.__init__, after its checks)
        _alive: bool
        _dynamic: bool
        _interp_opt: Callable[[Any, Any, float], Any] | None
        _mode: str
        _props: list[Prop]
        _ref: Callable[[], Any]
        _snap: bool
        _space: str | None

    def _check_props(
        self, target: object, props: Any, start_props: Any, relative: bool
    ) -> list[Prop]:
        """Validate every path and value now (a trial blend), so errors come at the call."""
        check_props_dict(props)
        if self._mode == "from_to":
            check_start_props(props, start_props)
        out = []
        for path, value in props.items():
            parts, current = check_writable(target, path)
            if self._dynamic:
                check_dynamic_end(path, value)
            rel, val = parse_relative(value)
            prop = Prop(path, parts, val, rel or relative)
            if not prop.rel and not self._dynamic:
                check_kind(path, current, val)
            if self._mode == "from_to":
                assert start_props is not None
                prop.given_start = start_props[path]
                check_kind(path, current, prop.given_start)
            self._set_writer(prop, writer_for(target, parts))
            a, b = self._ends(prop, current)
            prep = self._prepare(prop, a, b)  # a trial: refuses what cannot blend, now
            if self._looping == "incremental":
                check_incremental(f"property {path!r}", prep)
            out.append(prop)
        return out

    def _set_writer(self, prop: Prop, fit: Callable[[Any], Any] | None) -> None:
        """The attribute's writer ``fit`` (for given values too), and what writes apply:
        ``fit``, or whole pixels first with ``snap`` (:func:`~tweenlib.tween.props.snapping`)."""
        prop.fit = fit
        prop.writer = snapping(fit) if self._snap else fit

    def _ends(self, prop: Prop, current: Any) -> tuple[Any, Any]:
        """(start, end) of ``prop`` given the value ``current`` read from the target.

        Given values pass through the attribute's writer first, so they take its type
        (``"red"`` for a ``pygame.Color`` attribute becomes a Color and blends like one).
        """
        fit = prop.fit
        raw = prop.given() if self._dynamic else prop.given
        given = raw if fit is None or prop.rel else fit(raw)
        if self._mode == "to":
            return current, add_offset(current, given) if prop.rel else given
        if self._mode == "from":
            return add_offset(current, given) if prop.rel else given, current
        start = prop.given_start if fit is None else fit(prop.given_start)
        return start, add_offset(start, given) if prop.rel else given

    def _prepare(self, prop: Prop, a: Any, b: Any) -> Prepared[Any]:
        return prepare_ends(f"property {prop.path!r}", a, b, self._space, self._interp_opt)

    def _target(self, sink: Sink = None, key: float = 0.0) -> Any:
        """The target, or None if it is gone (the tween is killed: its kill callbacks go
        to ``sink`` at ``key``)."""
        obj = self._ref()
        if obj is None or (self._alive and not obj.alive()):
            self._kill_in(sink, key)
            return None
        return obj

    def _forget_reads(self) -> None:
        self._leave_fast()
        for prop in self._props:
            prop.prep = prop.floats = None

    def _set_ends(
        self, prop: Prop, start: Any, end: Any, when: str = "when the tween starts"
    ) -> None:
        """Check (finite), prepare and keep ``prop``'s ends."""
        for label, v in (("start", start), ("end", end)):
            if not is_finite_value(v):
                source = (
                    "given by its callable"
                    if label == "end" and self._dynamic
                    else "read from the target"
                )
                raise ValueError(
                    f"property {prop.path!r} {label} value must be finite {when}, got {v!r} "
                    f"({source})"
                )
        prep = self._prepare(prop, start, end)
        if self._looping == "incremental":
            check_incremental(f"property {prop.path!r}", prep)
        prop.start, prop.end, prop.prep = start, end, prep
        plain = self._interp_opt is None and self._space is None
        prop.floats = (
            (float(start), float(end)) if plain and is_real(start) and is_real(end) else None
        )

    def _read_ends(self) -> None:
        """``dynamic=True``: read every end from its callable (the blend of this frame)."""
        for prop in self._props:
            if prop.prep is not None:
                self._set_ends(prop, prop.start, self._ends(prop, prop.start)[1], "each frame")

    def _write(self, obj: Any, e: float, k: int = 0) -> None:
        """Write every property blended at eased knob ``e`` (0 < p < 1, or loop ``k`` of
        an incremental loop)."""
        if self._dynamic:
            self._read_ends()
        for prop in self._props:
            f = prop.floats
            if k:
                assert prop.prep is not None
                prop.set(obj, incremental_value(prop.prep, e, k))
            elif f is not None:  # what interpolate gives for numbers, minus the checks
                prop.set(obj, (1.0 - e) * f[0] + e * f[1])
            else:
                assert prop.prep is not None
                prop.set(obj, prop.prep.at(e))
