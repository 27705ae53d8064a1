"""The Tweener's lean path for tweens of any value type with a column form (internal).

A typed row is one property of a running one-play tween whose ends were prepared once,
when it started (:func:`tweenlib.interpolate.prepare`): ``start`` and ``end`` columns
(``width`` floats each, in the space where the blend is a plain lerp: components of a
vector, channels of a colour in its blending space) and the ``Prepared`` that turns a row
of columns back into a value. Each frame, while ``u = now − t_act < duration``::

    e     = ease(u / duration)
    value = prepared.at(e)                                   scalar path (few rows)
    value = prepared.from_columns((1 − e)·start + e·end)     batch path (numpy per group)

then the property's own ``set`` (its writer, e.g. a ``Rect`` rounding, and a plain
``setattr`` or the dotted path). The two paths give the same values: ``at`` is that very
lerp over the same columns (the protocol's contract, tested for every built-in type).
Nothing is read from the target or validated per frame.

Rows are grouped for the batch path by ease, alive-check, kind of reference and the
value's builder (``Prepared.build`` where the value is built straight from its columns,
a ``Vector2`` or a tuple: one C-level ``map`` over the rows); any other ``Prepared``
converts its own row. A write that raises takes its row out as *broken* (the Tweener kills
the tween); a gone target's row falls back to its tween, as on the float lean path.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from typing import Any

import numpy as np

from tweenlib.interpolate import Prepared
from tweenlib.tween._lean import batchable, consume, deref
from tweenlib.tween._rowset import Broken, Group, RowSet

__all__ = ["TYPED_BATCH_MIN", "TypedRow", "TypedRows"]

#: Rows from which the batch path is used (each row's value costs more to build than a
#: float's, so numpy pays off from fewer rows than on the float lean path).
TYPED_BATCH_MIN = 32


class TypedRow:
    """One property of a tween on the typed lean path (see the module docstring).

    ``name`` is the attribute when ``set`` is a bare ``setattr`` of it (no writer, no
    dotted path), else None; ``set(obj, value)`` always does the whole write."""

    __slots__ = ("check", "dur", "ease", "name", "prep", "ref", "set", "t_act", "tween")

    def __init__(
        self,
        tween: Any,
        ref: Callable[[], Any],
        name: str | None,
        setter: Callable[[Any, Any], None],
        t_act: float,
        dur: float,
        prep: Prepared,
        ease: Callable[[float], float],
        check: bool,
    ) -> None:
        self.tween, self.ref, self.name, self.set = tween, ref, name, setter
        self.t_act, self.dur, self.prep, self.ease, self.check = t_act, dur, prep, ease, check


def _builder(prep: Prepared) -> Callable[[Any], Any] | None:
    build = getattr(prep, "build", None)
    return build if callable(build) else None


class _Group(Group[TypedRow]):
    """Typed rows sharing ease, alive-check, reference kind, width and builder."""

    __slots__ = ("build", "check", "dur", "ease", "end", "names", "objs", "rows", "start",
                 "t_act")  # fmt: skip

    def __init__(self, rows: list[TypedRow], strong: bool) -> None:
        super().__init__([r.tween for r in rows])
        self.rows = rows
        self.t_act = np.array([r.t_act for r in rows])
        self.dur = np.array([r.dur for r in rows])
        self.start = np.array([r.prep.start_columns for r in rows], dtype=np.float64)
        self.end = np.array([r.prep.end_columns for r in rows], dtype=np.float64)
        self.ease, self.check = rows[0].ease, rows[0].check
        self.build = _builder(rows[0].prep)
        plain = all(r.name is not None for r in rows)
        self.names: list[str] | None = [str(r.name) for r in rows] if plain else None
        self.objs = [r.ref() for r in rows] if strong else None  # (strong: never collected)

    def run(self, now: float, fell: list[Any], broken: Broken) -> None:
        ease: Any = self.ease  # (a built-in: it takes arrays too)
        e = np.asarray(ease(self.knobs(now, self.t_act, self.dur, fell)))[:, None]
        cols = ((1.0 - e) * self.start + e * self.end).tolist()
        if self.build is not None:
            values = list(map(self.build, cols))
        else:
            values = [r.prep.from_columns(c) for r, c in zip(self.rows, cols, strict=True)]
        if self.nlive == len(values) and self.names is not None and not self.check:
            try:  # the common case as one C-level loop: deref, setattr
                objs: Any = self.objs if self.objs is not None else map(deref, self._refs())
                consume(map(setattr, objs, self.names, values))
                return
            except Exception:
                pass  # a target is gone or a write raised: row by row
        self._write_rows(values, fell, broken)

    def _refs(self) -> list[Any]:
        return [r.ref for r in self.rows]  # (weak references: the strong ones keep objs)

    def _write_rows(self, values: list[Any], fell: list[Any], broken: Broken) -> None:
        rows, check = self.rows, self.check
        for i in np.flatnonzero(self.live).tolist():
            row = rows[i]
            obj = row.ref()
            if obj is None or (check and not obj.alive()):
                self.take_out(i, fell)
                continue
            try:
                row.set(obj, values[i])
            except Exception as exc:
                self.take_out(i, None)
                broken.append((row.tween, exc))

    def live_rows(self) -> list[TypedRow]:
        return [self.rows[i] for i in np.flatnonzero(self.live).tolist()]


class TypedRows(RowSet[TypedRow]):
    """All typed rows of one Tweener (see ``_rowset`` for the tail and the groups)."""

    def __init__(self, batch_min: float = TYPED_BATCH_MIN) -> None:
        super().__init__(batch_min)

    def _tween(self, row: TypedRow) -> Any:
        return row.tween

    def _key(self, row: TypedRow) -> tuple[Any, ...] | None:
        if not batchable(row.ease):
            return None
        strong = type(row.ref) is not weakref.ref
        return (id(row.ease), row.check, strong, row.prep.width, _builder(row.prep),
                type(row.prep))  # fmt: skip

    def _group(self, rows: list[TypedRow], key: tuple[Any, ...]) -> _Group:
        return _Group(rows, strong=key[2])

    def _run_tail(self, now: float, fell: list[Any], broken: Broken) -> bool:
        keep = True
        for row in self._tail:
            u = now - row.t_act
            if u < row.dur:
                obj = row.ref()
                if obj is not None and (not row.check or obj.alive()):
                    try:  # (the typed rows' per-row work dwarfs a try; free on 3.11+ anyway)
                        row.set(obj, row.prep.at(row.ease(u / row.dur)))
                    except Exception as exc:
                        broken.append((row.tween, exc))
                        keep = False
                    continue
            fell.append(row.tween)
            keep = False
        return keep
