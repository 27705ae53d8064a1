"""The Tweener's lean path for plain float attribute tweens (internal).

A row is ``(tween, ref, name, t_act, duration, a, b, ease, check_alive)``, one per attribute
of a tween (see ``PropTween._fast_rows``); the rows of one tween share its time and target,
so they fall together. Each frame, for every row: ``u = now − t_act``; while
``u < duration`` write ``(1 − e)·a + e·b`` with ``e = ease(u / duration)`` to
``ref().<name>``; otherwise (the end, a gone target) the row *falls* back to its tween.

Two evaluation paths (see docs/architecture.md):

- scalar: a Python loop over the rows (few rows; no numpy call);
- batch: from :data:`BATCH_MIN` rows up, rows with a built-in ease are grouped by ease
  into arrays, and ``u``, ``e`` and the blend are computed whole-array (the easings' own
  batch path); only the ``setattr`` stays a Python loop. Both compute ``u / duration`` and
  the blend with the same IEEE operations, so they agree to the easings' 1e-12.

Rows added after a batch was built run on the scalar path until they are a quarter of the
batch; rows that fall are masked out; the batch is rebuilt when a quarter is dead.

A row whose write raises (a setter that refuses the value) or whose ease raises is taken
out and reported with its error as *broken*; the other rows are still written.
"""

from __future__ import annotations

import collections
import functools
import weakref
from collections.abc import Callable
from typing import Any

import numpy as np

from tweenlib.easing import get, names

__all__ = ["BATCH_MIN", "Broken", "LeanRows", "batchable", "consume", "deref"]

#: Rows from which the batch path is used.
BATCH_MIN = 256

Row = tuple[Any, ...]

#: Tweens whose row raised, with the error (the Tweener kills them and raises after the frame).
Broken = list[tuple[Any, Exception]]


#: Calls a weak reference (the groups of weakly held targets; see ``_Group``).
deref = weakref.ref.__call__

#: Runs an iterator to its end in C (a zero-length deque keeps nothing).
consume: Callable[[Any], Any] = functools.partial(collections.deque, maxlen=0)


def builtin_eases() -> set[int]:
    return {id(get(n)) for n in names()}


BUILTIN_IDS: set[int] | None = None


def batchable(ease: Callable[[float], float]) -> bool:
    """Built-in easings take arrays (their batch path); user callables may not."""
    global BUILTIN_IDS
    if BUILTIN_IDS is None:
        BUILTIN_IDS = builtin_eases()
    return id(ease) in BUILTIN_IDS


class _Group:
    """Rows sharing one ease, one alive-check flag and one kind of reference, as arrays.

    Targets that cannot be weakly referenced (``__slots__`` without ``__weakref__``) are held
    strongly by their tween anyway; their group keeps the objects themselves, so the
    per-frame write is the same one C-level ``setattr`` loop as for weak references."""

    __slots__ = ("a", "b", "check", "dur", "ease", "live", "names", "nlive", "objs", "refs",
                 "t_act", "tweens")  # fmt: skip

    def __init__(self, rows: list[Row], strong: bool) -> None:
        self.tweens = [r[0] for r in rows]
        self.refs = [r[1] for r in rows]
        self.objs = [r[1]() for r in rows] if strong else None  # (strong: never collected)
        self.names = [r[2] for r in rows]
        self.t_act = np.array([r[3] for r in rows])
        self.dur = np.array([r[4] for r in rows])
        self.a = np.array([r[5] for r in rows])
        self.b = np.array([r[6] for r in rows])
        self.ease = rows[0][7]
        self.check = rows[0][8]
        self.live = np.ones(len(rows), dtype=bool)
        self.nlive = len(rows)

    def run(self, now: float, fell: list[Any], broken: Broken) -> None:
        u = now - self.t_act
        over = u >= self.dur
        if over.any():
            for i in np.flatnonzero(over & self.live).tolist():
                self._take_out(i, fell)
        e = self.ease(np.clip(u / self.dur, 0.0, 1.0))
        vals = ((1.0 - e) * self.a + e * self.b).tolist()
        if self.nlive == len(vals) and not self.check:
            try:  # the common case as one C-level loop: deref, setattr
                objs = self.objs if self.objs is not None else map(deref, self.refs)
                consume(map(setattr, objs, self.names, vals))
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
                self._take_out(i, fell)
                continue
            try:
                setattr(obj, names_[i], vals[i])
            except Exception as exc:
                self._take_out(i, None)
                broken.append((self.tweens[i], exc))

    def _take_out(self, i: int, fell: list[Any] | None) -> None:
        """Mask row ``i`` out; its tween falls back to the general path if ``fell`` is given."""
        if self.live[i]:
            self.live[i] = False
            self.nlive -= 1
            if fell is not None:
                fell.append(self.tweens[i])

    def drop_left(self) -> None:
        """Mask out rows whose tween left the lean path for another reason (a control)."""
        for i, tw in enumerate(self.tweens):
            if self.live[i] and not tw._fast:
                self.live[i] = False
                self.nlive -= 1


class LeanRows:
    """All lean rows of one Tweener: a scalar tail and, from BATCH_MIN rows, batch groups."""

    def __init__(self, batch_min: float = BATCH_MIN) -> None:
        self.batch_min = batch_min  # rows from which to batch (inf: never)
        self._tail: list[Row] = []  # scalar path
        self._groups: list[_Group] = []  # batch path
        self._left = False  # some tween left the lean path outside run()

    def __len__(self) -> int:
        return len(self._tail) + sum(g.nlive for g in self._groups)

    @property
    def groups(self) -> int:
        """Number of groups on the batch path (0: every row runs in the scalar loop)."""
        return len(self._groups)

    def add(self, row: Row) -> None:
        self._tail.append(row)

    def left(self) -> None:
        """A row's tween left the lean path (its ``_fast`` is now False)."""
        self._left = True

    def run(self, now: float, broken: Broken) -> list[Any]:
        """Write every row's value at driver time ``now``; return the tweens that fell
        (and add those whose row raised to ``broken``)."""
        if self._left:
            self._tail = [r for r in self._tail if r[0]._fast]
            for g in self._groups:
                g.drop_left()
            self._left = False
        fell: list[Any] = []
        for g in self._groups:
            if g.nlive:
                g.run(now, fell, broken)
        if self._tail:
            self._run_tail(now, fell, broken)
        if len(fell) > 1:  # the rows of a tween with several attributes fall together
            fell = list({id(tw): tw for tw in fell}.values())
        return fell

    def _run_tail(self, now: float, fell: list[Any], broken: Broken) -> None:
        try:
            keep = self._tail_loop(now, fell)
        except Exception:  # an ease or a write raised: again row by row, isolating it
            del fell[:]
            keep = self._tail_loop_careful(now, fell, broken)
        if not keep:
            gone = {id(tw) for tw in fell} | {id(tw) for tw, _exc in broken}
            self._tail = [r for r in self._tail if id(r[0]) not in gone]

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

    def settle(self) -> None:
        """Between frames: rebuild the batch when the tail or the dead rows grew large."""
        live = sum(g.nlive for g in self._groups)
        size = sum(len(g.tweens) for g in self._groups)
        tail = len(self._tail)
        if live + tail < self.batch_min:
            if self._groups:  # few rows left: back to the scalar path
                self._tail = self._live_rows() + self._tail
                self._groups = []
            return
        if tail * 4 > max(size, self.batch_min) or (size and (size - live) * 4 > size):
            rows = self._live_rows() + self._tail
            by_ease: dict[tuple[int, bool, bool], list[Row]] = {}
            scalar: list[Row] = []
            for r in rows:
                if batchable(r[7]):
                    strong = type(r[1]) is not weakref.ref
                    by_ease.setdefault((id(r[7]), bool(r[8]), strong), []).append(r)
                else:
                    scalar.append(r)
            self._groups = [_Group(g, key[2]) for key, g in by_ease.items()]
            self._tail = scalar

    def _live_rows(self) -> list[Row]:
        out = []
        for g in self._groups:
            for i in np.flatnonzero(g.live).tolist():
                tw = g.tweens[i]
                out.append((tw, g.refs[i], g.names[i], float(g.t_act[i]), float(g.dur[i]),
                            float(g.a[i]), float(g.b[i]), g.ease, g.check))  # fmt: skip
        return out
