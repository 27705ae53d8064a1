"""The Tweener's lean path for tweens of any value type with a column form (internal).

A typed row is one property of a running one-play tween whose ends were prepared once,
when it started (:func:`tweenlib.interpolate.prepare`): ``start`` and ``end`` columns
(``width`` floats each, in the space where the blend is a plain lerp: components of a
vector, channels of a colour in its blending space) and the ``Prepared`` that turns a row
of columns back into a value. Each frame, while ``u = now − t_act < duration``::

    e      = ease(u / duration)
    value  = prepared.at(e)                                  scalar path (few rows)
    values = rows_builder((1 − e)·start + e·end)             batch path (numpy per group)

then the property's own write (``set``: its writer, e.g. a ``Rect`` rounding, and a plain
``setattr`` or the dotted path). The two paths give the same values: ``at`` is that very
lerp over the same columns, and a rows builder gives what ``from_columns`` gives for each
row (the protocol's contract, tested for every built-in type). Nothing is read from the
target or validated per frame.

Rows are grouped for the batch path by ease, alive-check, kind of reference, width, how
the values are made and how they are written, all chosen once per group:

- values: the prepared value's ``rows_builder`` (a colour's conversion back to sRGB and
  its rounding, whole-array), or for a writer of numbers with a whole-array form
  (:func:`~tweenlib.tween.props.with_rows`: a ``Rect`` attribute's rounding) that form
  over the columns;
- write: ``setattr`` of each row's attribute, or of the last part of one dotted path on
  its owner when the owner is the live object (``sprite.rect``: nothing to assign back),
  or else each row's own path write.

Rows whose value or writer has no whole-array form stay on the scalar path. A write that
raises takes its row out as *broken* (the Tweener kills the tween); a gone target's row
falls back to its tween, as on the float lean path.
"""

from __future__ import annotations

import operator
import weakref
from collections.abc import Callable, Hashable, Iterable
from itertools import compress, repeat
from typing import Any

import numpy as np

from tweenlib.interpolate import Prepared
from tweenlib.interpolate.prepared import is_numeric, rows_stream
from tweenlib.tween._lean import appended_targets, batchable, call, consume, kept_targets
from tweenlib.tween._rowset import Broken, Group, RowSet
from tweenlib.tween.columns import Column
from tweenlib.tween.props import RowsForm, writer_rows

__all__ = ["TYPED_BATCH_MIN", "TypedRow", "TypedRows"]

#: Rows from which the batch path is used (each row's value costs more to build than a
#: float's, so numpy pays off from fewer rows than on the float lean path: measured, the
#: two paths cost the same near 16 vectors, colours or rect centres).
TYPED_BATCH_MIN = 16


class TypedRow:
    """One property of a tween on the typed lean path (see the module docstring).

    ``parts`` is the property's path (``("pos",)``, ``("rect", "center")``), ``writer``
    the converter its values pass through (None: none, or one that hands back the very
    values blended), ``set(obj, value)`` the whole write (writer, then ``put``) and
    ``put(obj, value)`` the write of a value already converted."""

    __slots__ = ("check", "dur", "ease", "parts", "prep", "put", "ref", "set", "t_act", "tween",
                 "writer")  # fmt: skip

    def __init__(
        self,
        tween: Any,
        ref: Callable[[], Any],
        parts: tuple[str, ...],
        writer: Callable[[Any], Any] | None,
        setter: Callable[[Any, Any], None],
        put: Callable[[Any, Any], None],
        t_act: float,
        dur: float,
        prep: Prepared[Any],
        ease: Callable[[float], float],
        check: bool,
    ) -> None:
        self.tween, self.ref, self.parts, self.writer = tween, ref, parts, writer
        self.set, self.put = setter, put
        self.t_act, self.dur, self.prep, self.ease, self.check = t_act, dur, prep, ease, check


def _values_of(row: TypedRow) -> RowsForm | None:
    """How the row's group turns blended columns into the values written: the prepared
    value's rows builder (no writer), the writer's whole-array form (a writer of numbers
    over numeric columns), else None (the row stays on the scalar path)."""
    if row.writer is None:
        return getattr(row.prep, "rows_builder", None)
    rows = writer_rows(row.writer)
    return rows if rows is not None and is_numeric(row.prep) else None


def _live_owner(obj: Any, owner: Callable[[Any], Any]) -> bool:
    """Whether the owner on a dotted path is the live object (it is handed out as itself,
    not as a copy): then writing into it is the whole write, nothing to assign back."""
    try:
        return owner(obj) is owner(obj)
    except Exception:
        return False


class _Group(Group[TypedRow]):
    """Typed rows sharing ease, alive-check, reference kind, width, values and write.

    The write is chosen once for the group: ``setattr`` of each row's name (plain
    attributes), ``setattr`` of the last part on the live owner (one dotted path), or each
    row's own ``put`` (owners that hand out copies)."""

    __slots__ = ("_high", "check", "end", "last", "names", "owner", "refs", "rows", "start",
                 "stream", "strong", "targets", "values")  # fmt: skip

    def __init__(self, rows: list[TypedRow], key: tuple[Any, ...]) -> None:
        self.rows: list[TypedRow] = []
        self.refs: list[Callable[[], Any]] = []
        self.targets: list[Any] | None = []
        self.strong = bool(key[2])
        self.check = rows[0].check
        self.values: RowsForm = key[4]
        self.stream = rows_stream(self.values)
        write = key[5]
        self.names: list[str] | None = [] if write == "name" else None
        self.owner: Callable[[Any], Any] | None = None
        self.last = ""
        if isinstance(write, tuple):  # ("owner", parts): one dotted path, live owners
            parts = write[1]
            self.owner, self.last = operator.attrgetter(".".join(parts[:-1])), parts[-1]
        # columns as rows of the blocks, (width, m): each column is contiguous, so the
        # blend broadcasts the knobs along it and a rows builder's per-column work (and
        # its ``tolist``) runs on contiguous memory; the builder gets the (m, width) view
        width = (len(rows[0].prep.start_columns or ()),)  # (grouped rows have columns)
        columns = {
            "start": Column(np.float64, before=width),
            "end": Column(np.float64, before=width),
        }
        super().__init__(columns, rows, rows[0].ease)

    def _values(self, rows: list[TypedRow]) -> dict[str, Any]:
        return {
            "t_act": np.array([r.t_act for r in rows], dtype=np.float64),
            "dur": np.array([r.dur for r in rows], dtype=np.float64),
            "start": np.array([r.prep.start_columns for r in rows], dtype=np.float64).T,
            "end": np.array([r.prep.end_columns for r in rows], dtype=np.float64).T,
        }

    def _extend(self, rows: list[TypedRow]) -> None:
        self.rows += rows
        self.tweens += [r.tween for r in rows]
        refs = [r.ref for r in rows]
        self.refs += refs
        if self.names is not None:
            self.names += [r.parts[0] for r in rows]
        self.targets = appended_targets(self.targets, refs, self.strong)

    def _compress(self, keep: list[bool]) -> None:
        self.rows = list(compress(self.rows, keep))
        self.tweens = list(compress(self.tweens, keep))
        self.refs = list(compress(self.refs, keep))
        if self.names is not None:
            self.names = list(compress(self.names, keep))
        self.targets = kept_targets(self.targets, keep, self.refs, self.strong)

    def _views(self, blocks: dict[str, Any], n: int) -> None:
        self.start, self.end = blocks["start"][:, :n], blocks["end"][:, :n]
        self._high = np.empty_like(self.end)

    def run(self, now: float, fell: list[Any], broken: Broken) -> None:
        e = self.eased(now, fell)
        low = self.start * np.subtract(1.0, e)  # (1 − e)·start + e·end, as ``at``; a fresh
        low += np.multiply(self.end, e, out=self._high)  # array: the values may keep it
        block = low.T
        if self.stream is not None and not self.check:
            try:  # the common case: each value written as it is made (see ``streaming``)
                if self._write_all(self.stream(block)):
                    return
            except Exception:
                pass  # a target is gone or a write raised: below, row by row
        try:
            values = self.values(block)
        except Exception:  # (a user's rows builder) row by row, to isolate the row that raises
            values = None
        if values is None:  # not converted in one call: row by row
            self._set_rows(block.tolist(), fell, broken)
            return
        if self.stream is None and not self.check:
            try:
                if self._write_all(values):
                    return
            except Exception:
                pass  # a target is gone or a write raised: row by row
        self._write_rows(values, fell, broken)

    def _write_all(self, values: Iterable[Any] | None) -> bool:
        """Every live row's value written by one C-level (owner,) ``setattr`` loop; False if the
        group has no such write or the values are not made in one call."""
        if values is None:
            return False
        objs: Iterable[Any] = self.targets if self.targets is not None else map(call, self.refs)
        names: Iterable[str] | None = self.names
        if self.nlive < len(self.tweens):  # rows fell this frame: the others in one loop
            live = self.live.tolist()
            objs, values = compress(objs, live), compress(values, live)
            names = None if names is None else compress(names, live)
        if names is not None:
            consume(map(setattr, objs, names, values))
            return True
        if self.owner is not None:
            consume(map(setattr, map(self.owner, objs), repeat(self.last), values))
            return True
        return False

    def _each_live(self, fell: list[Any]) -> list[tuple[int, TypedRow, Any]]:
        """The live rows with their targets; gone targets fall back to their tweens."""
        out = []
        for i in np.flatnonzero(self.live).tolist():
            row = self.rows[i]
            obj = row.ref()
            if obj is None or (self.check and not obj.alive()):
                self.take_out(i, fell)
            else:
                out.append((i, row, obj))
        return out

    def _write_rows(self, values: list[Any], fell: list[Any], broken: Broken) -> None:
        """Converted values, row by row (a row whose write raises is broken)."""
        for i, row, obj in self._each_live(fell):
            try:
                row.put(obj, values[i])
            except Exception as exc:
                self.take_out(i, None)
                broken.append((row.tween, exc))

    def _set_rows(self, cols: list[list[float]], fell: list[Any], broken: Broken) -> None:
        """Blended columns, row by row through each row's value and writer."""
        for i, row, obj in self._each_live(fell):
            try:
                row.set(obj, row.prep.from_columns(cols[i]))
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
        values = _values_of(row)
        if values is None or not batchable(row.ease):
            return None
        strong = type(row.ref) is not weakref.ref
        write: Hashable = "name"
        if len(row.parts) > 1:
            obj = row.ref()
            owner = operator.attrgetter(".".join(row.parts[:-1]))
            live = obj is not None and _live_owner(obj, owner)
            write = ("owner", row.parts) if live else "put"
        return (id(row.ease), row.check, strong, row.prep.width, values, write)

    def _group(self, rows: list[TypedRow], key: tuple[Any, ...]) -> _Group:
        return _Group(rows, key)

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
