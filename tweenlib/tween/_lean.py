"""The Tweener's lean path for plain float attribute tweens (internal).

A row is ``(tween, ref, name, t_act, duration, a, b, ease, check_alive)``, one per attribute
of a tween (see ``PropTween.lean_rows``); the rows of one tween share its time and target,
so they fall together. Each frame, for every row: ``u = now − t_act``; while
``u < duration`` write ``(1 − e)·a + e·b`` with ``e = ease(u / duration)`` to
``ref().<name>``; otherwise (the end, a gone target) the row *falls* back to its tween.

Two evaluation paths (see docs/architecture.md):

- scalar: a Python loop over the rows (few rows; no numpy call);
- batch: from :data:`BATCH_MIN` rows up, rows with a built-in ease are grouped by ease
  into arrays, and ``u``, ``e`` and the blend are computed whole-array in the group's
  buffers (the ease's kernel: its array path's formula); only the ``setattr`` stays a loop,
  one C-level ``map``. Both compute ``u / duration`` and the blend with the same IEEE
  operations, so they agree to the easings' 1e-12.

The tail, the groups (their numbers in a column store, ``tweenlib.tween.columns``) and
how rows come and go are shared with the typed rows (``_rowset``).

A row whose write raises (a setter that refuses the value) or whose ease raises is taken
out and reported with its error as *broken*; the other rows are still written.
"""

from __future__ import annotations

import collections
import functools
import operator
import weakref
from collections.abc import Callable
from itertools import compress
from typing import Any

import numpy as np

from tweenlib.easing import is_builtin
from tweenlib.tween._rowset import Broken, Group, RowSet
from tweenlib.tween.columns import Column

__all__ = ["BATCH_MIN", "Broken", "LeanRows", "appended_targets", "batchable", "call", "consume",
           "kept_targets", "write_targets"]  # fmt: skip

#: Rows from which the batch path is used (measured: the two paths cost the same near 64
#: rows, the batch path 0.8x the scalar loop at 100 and 0.6x at 256).
BATCH_MIN = 64

Row = tuple[Any, ...]

#: A float group's own columns (the store adds ``t_act`` and ``dur``): the ends.
_COLUMNS = {"a": Column(np.float64), "b": Column(np.float64)}


#: Runs an iterator to its end in C (a zero-length deque keeps nothing).
consume: Callable[[Any], Any] = functools.partial(collections.deque, maxlen=0)

#: ``call(f)`` is ``f()``: ``map(call, refs)`` calls weak references in C (Python 3.11+;
#: on 3.10 the same through a method caller).
call: Callable[[Callable[[], Any]], Any] = getattr(
    operator, "call", operator.methodcaller("__call__")
)


def write_targets(refs: list[Callable[[], Any]], strong: bool) -> list[Any] | None:
    """What a group's C-level write loop writes to, fixed when the group is built: the
    objects themselves for targets held strongly (never collected), else weak proxies of
    them (a write through a proxy is one call, not a reference call and a write; a target
    gone since raises ``ReferenceError`` there and the group goes row by row, where its
    reference says it is gone); None if a target is gone already."""
    objs = [r() for r in refs]
    if strong:
        return objs
    if any(obj is None for obj in objs):
        return None
    return [weakref.proxy(obj) for obj in objs]


def appended_targets(
    targets: list[Any] | None, refs: list[Callable[[], Any]], strong: bool
) -> list[Any] | None:
    """A group's write targets after rows of ``refs`` were appended to it (None stays None:
    a target was gone, and the group writes row by row until its rows are compacted)."""
    if targets is None:
        return None
    more = write_targets(refs, strong)
    return None if more is None else targets + more


def kept_targets(
    targets: list[Any] | None, keep: list[bool], kept_refs: list[Callable[[], Any]], strong: bool
) -> list[Any] | None:
    """A group's write targets after its rows were compacted to ``keep`` (the references
    left: ``kept_refs``); where a target was gone, its row is out now, and the C-level
    write may come back."""
    if targets is not None:
        return list(compress(targets, keep))
    return write_targets(kept_refs, strong)


def batchable(ease: Callable[[float], float]) -> bool:
    """Built-in easings take arrays (their batch path); user callables may not."""
    return is_builtin(ease)


class _Group(Group[Row]):
    """Rows sharing one ease, one alive-check flag and one kind of reference: their
    numbers (``t_act``, ``dur``, ends ``a``, ``b``) in the group's column store, their
    tweens, references, names and write targets in lists in the store's row order.

    Targets that cannot be weakly referenced (``__slots__`` without ``__weakref__``) are held
    strongly by their tween anyway; their group keeps the objects themselves, so the
    per-frame write is the same one C-level ``setattr`` loop as for weak references."""

    __slots__ = ("_high", "_low", "_work", "a", "b", "check", "names", "refs", "strong",
                 "targets")  # fmt: skip

    def __init__(self, rows: list[Row], strong: bool) -> None:
        self.refs: list[Callable[[], Any]] = []
        self.names: list[str] = []
        self.targets: list[Any] | None = []
        self.strong = strong
        self.check = rows[0][8]
        self._work = np.empty((2, 0))  # the blend's buffers, for the store's capacity
        super().__init__(_COLUMNS, rows, rows[0][7])

    def _values(self, rows: list[Row]) -> dict[str, Any]:
        return {name: np.array([r[k] for r in rows], dtype=np.float64)
                for name, k in (("t_act", 3), ("dur", 4), ("a", 5), ("b", 6))}  # fmt: skip

    def _extend(self, rows: list[Row]) -> None:
        self.tweens += [r[0] for r in rows]
        refs = [r[1] for r in rows]
        self.refs += refs
        self.names += [r[2] for r in rows]
        self.targets = appended_targets(self.targets, refs, self.strong)

    def _compress(self, keep: list[bool]) -> None:
        self.tweens = list(compress(self.tweens, keep))
        self.refs = list(compress(self.refs, keep))
        self.names = list(compress(self.names, keep))
        self.targets = kept_targets(self.targets, keep, self.refs, self.strong)

    def _views(self, blocks: dict[str, Any], n: int) -> None:
        self.a, self.b = blocks["a"][:n], blocks["b"][:n]
        cap = self.store.capacity
        if self._work.shape[1] != cap:  # (the store grew: buffers for its capacity)
            self._work = np.empty((2, cap))
        self._low, self._high = self._work[0, :n], self._work[1, :n]

    def run(self, now: float, fell: list[Any], broken: Broken) -> None:
        e = self.eased(now, fell)
        low = np.subtract(1.0, e, out=self._low)  # (1 − e)·a + e·b, as the scalar path
        low *= self.a
        vals = np.add(low, np.multiply(e, self.b, out=self._high), out=low).tolist()
        if not self.check:
            try:  # the common case: one C-level setattr loop
                objs = self.targets if self.targets is not None else map(call, self.refs)
                if self.nlive == len(vals):
                    consume(map(setattr, objs, self.names, vals))
                else:  # rows fell this frame: the others still in one C-level loop
                    live = self.live.tolist()
                    consume(map(setattr, compress(objs, live), compress(self.names, live),
                                compress(vals, live)))  # fmt: skip
                return
            except Exception:
                pass  # a target is gone (None has no attribute) or a write raised: row by row
        self._write_rows(vals, fell, broken)

    def _write_rows(self, vals: list[float], fell: list[Any], broken: Broken) -> None:
        """Row by row: a gone target falls back to its tween, a raising write is broken.
        (Rows the C-level loop wrote before it stopped are written again: same value.)"""
        refs, names_, check = self.refs, self.names, self.check
        for i in np.flatnonzero(self.live).tolist():
            obj = refs[i]()
            if obj is None or (check and not obj.alive()):
                self.take_out(i, fell)
                continue
            try:
                setattr(obj, names_[i], vals[i])
            except Exception as exc:
                self.take_out(i, None)
                broken.append((self.tweens[i], exc))

    def live_rows(self) -> list[Row]:
        return [
            (self.tweens[i], self.refs[i], self.names[i], float(self.t_act[i]),
             float(self.dur[i]), float(self.a[i]), float(self.b[i]), self.ease, self.check)
            for i in np.flatnonzero(self.live).tolist()
        ]  # fmt: skip


class LeanRows(RowSet[Row]):
    """All float rows of one Tweener (see ``_rowset`` for the tail and the groups)."""

    def __init__(self, batch_min: float = BATCH_MIN) -> None:
        super().__init__(batch_min)

    def _tween(self, row: Row) -> Any:
        return row[0]

    def _key(self, row: Row) -> tuple[int, bool, bool] | None:
        if not batchable(row[7]):
            return None
        return (id(row[7]), bool(row[8]), type(row[1]) is not weakref.ref)

    def _group(self, rows: list[Row], key: tuple[int, bool, bool]) -> _Group:
        return _Group(rows, strong=key[2])

    def _run_tail(self, now: float, fell: list[Any], broken: Broken) -> bool:
        try:
            return self._tail_loop(now, fell)
        except Exception:  # an ease or a write raised: again row by row, isolating it
            del fell[:]
            return self._tail_loop_careful(now, fell, broken)

    def _tail_loop(self, now: float, fell: list[Any]) -> bool:
        """The scalar path; False if a row fell. (No try inside: the loop is the hot path.)"""
        keep = True
        for tw, ref, name, t_act, dur, a, b, ease, check_alive in self._tail:
            u = now - t_act
            if u < dur:
                obj = ref()
                if obj is not None and (not check_alive or obj.alive()):
                    e = ease(u / dur)
                    setattr(obj, name, (1.0 - e) * a + e * b)
                    continue
            fell.append(tw)
            keep = False
        return keep

    def _tail_loop_careful(self, now: float, fell: list[Any], broken: Broken) -> bool:
        """:meth:`_tail_loop` with each row's ease and write isolated (rows written before
        the error are written again: the same values)."""
        keep = True
        for tw, ref, name, t_act, dur, a, b, ease, check_alive in self._tail:
            u = now - t_act
            if u < dur:
                obj = ref()
                if obj is not None and (not check_alive or obj.alive()):
                    try:
                        e = ease(u / dur)
                        setattr(obj, name, (1.0 - e) * a + e * b)
                    except Exception as exc:
                        broken.append((tw, exc))
                        keep = False
                    continue
            fell.append(tw)
            keep = False
        return keep
