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
from tweenlib.tween._lean import Broken, batchable, consume, deref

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


class _Group:
    """Typed rows sharing ease, alive-check, reference kind, width and builder."""

    __slots__ = ("build", "check", "dur", "ease", "end", "live", "names", "nlive", "objs",
                 "rows", "start", "t_act")  # fmt: skip

    def __init__(self, rows: list[TypedRow], strong: bool) -> None:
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
        self.live = np.ones(len(rows), dtype=bool)
        self.nlive = len(rows)

    def run(self, now: float, fell: list[Any], broken: Broken) -> None:
        u = now - self.t_act
        over = u >= self.dur
        if over.any():
            for i in np.flatnonzero(over & self.live).tolist():
                self._take_out(i, fell)
        e = np.asarray(self.ease(np.clip(u / self.dur, 0.0, 1.0)))[:, None]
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
                self._take_out(i, fell)
                continue
            try:
                row.set(obj, values[i])
            except Exception as exc:
                self._take_out(i, None)
                broken.append((row.tween, exc))

    def _take_out(self, i: int, fell: list[Any] | None) -> None:
        if self.live[i]:
            self.live[i] = False
            self.nlive -= 1
            if fell is not None:
                fell.append(self.rows[i].tween)

    def drop_left(self) -> None:
        for i, row in enumerate(self.rows):
            if self.live[i] and not row.tween._fast:
                self.live[i] = False
                self.nlive -= 1

    def live_rows(self) -> list[TypedRow]:
        return [self.rows[i] for i in np.flatnonzero(self.live).tolist()]


class TypedRows:
    """All typed rows of one Tweener: a scalar tail and, from ``batch_min`` rows, groups."""

    def __init__(self, batch_min: float = TYPED_BATCH_MIN) -> None:
        self.batch_min = batch_min
        self._tail: list[TypedRow] = []
        self._groups: list[_Group] = []
        self._left = False

    def __len__(self) -> int:
        return len(self._tail) + sum(g.nlive for g in self._groups)

    @property
    def groups(self) -> int:
        """Number of groups on the batch path."""
        return len(self._groups)

    def add(self, row: TypedRow) -> None:
        self._tail.append(row)

    def left(self) -> None:
        """A row's tween left the lean path (its ``_fast`` is now False)."""
        self._left = True

    def run(self, now: float, broken: Broken) -> list[Any]:
        """Write every row's value at driver time ``now``; return the tweens that fell
        (and add those whose write raised to ``broken``)."""
        if self._left:
            self._tail = [r for r in self._tail if r.tween._fast]
            for g in self._groups:
                g.drop_left()
            self._left = False
        fell: list[Any] = []
        for g in self._groups:
            if g.nlive:
                g.run(now, fell, broken)
        if self._tail:
            self._run_tail(now, fell, broken)
        return fell

    def _run_tail(self, now: float, fell: list[Any], broken: Broken) -> None:
        keep = True
        for row in self._tail:
            u = now - row.t_act
            if u < row.dur:
                obj = row.ref()
                if obj is not None and (not row.check or obj.alive()):
                    try:
                        row.set(obj, row.prep.at(row.ease(u / row.dur)))
                    except Exception as exc:
                        broken.append((row.tween, exc))
                        keep = False
                    continue
            fell.append(row.tween)
            keep = False
        if not keep:
            gone = {id(tw) for tw in fell} | {id(tw) for tw, _exc in broken}
            self._tail = [r for r in self._tail if id(r.tween) not in gone]

    def settle(self) -> None:
        """Between frames: (re)build the groups when the tail or the dead rows grew large."""
        live = sum(g.nlive for g in self._groups)
        size = sum(len(g.rows) for g in self._groups)
        tail = len(self._tail)
        if live + tail < self.batch_min:
            if self._groups:
                self._tail = self._live_rows() + self._tail
                self._groups = []
            return
        if tail * 4 > max(size, self.batch_min) or (size and (size - live) * 4 > size):
            by_key: dict[tuple[Any, ...], list[TypedRow]] = {}
            scalar: list[TypedRow] = []
            for r in self._live_rows() + self._tail:
                if not batchable(r.ease):
                    scalar.append(r)
                    continue
                strong = type(r.ref) is not weakref.ref
                build = _builder(r.prep)
                key = (id(r.ease), r.check, strong, r.prep.width, build, type(r.prep))
                by_key.setdefault(key, []).append(r)
            self._groups = [_Group(rows, key[2]) for key, rows in by_key.items()]
            self._tail = scalar

    def _live_rows(self) -> list[TypedRow]:
        return [r for g in self._groups for r in g.live_rows()]
