"""What the Tweener's two lean paths share: a scalar tail of rows and whole-array groups
(internal; the float rows in ``_lean``, the rows of other types in ``_typed_rows``).

Rows are added to the tail (a Python loop, no numpy call) unless their key already has a
group. Between frames :meth:`RowSet.settle` regroups the tail once it grew by a quarter:
from ``batch_min`` rows the rows whose ease has an array path are grouped by a key the
kind of row gives (ease, alive-check, reference kind, and for typed rows the value
builder), and each key with at least ``batch_min`` rows becomes a group that runs
whole-array; the rest stay in the tail.

A group keeps its per-row numbers in a :class:`~tweenlib.tween.columns.ColumnStore` (the
one the batches use; ordered layout) and its per-row objects (tweens, references, names,
write targets) in lists aligned with the store's rows. A new row of a grouped key is
staged by the group's store and stored at its end at the next settle; rows that fall,
break or leave (a control) are masked out for the frames until they are an eighth of the
group, then removed by the store's compaction and the lists compacted by the same mask
(both keep the order the rows were added in, so with ``overwrite="none"`` the last tween
of a property still writes last; O(rows) a compaction, amortised O(1) a removal).
Meanwhile the other rows are still written by one C-level loop.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Mapping
from typing import Any, Generic, TypeVar

import numpy as np

from tweenlib.easing import kernel
from tweenlib.tween.columns import Column, ColumnStore, IntArray
from tweenlib.typing import FloatArray

__all__ = ["Broken", "Group", "RowSet"]

#: Tweens whose row raised, with the error (the Tweener kills them and raises after the frame).
Broken = list[tuple[Any, Exception]]

RowT = TypeVar("RowT")

#: An empty calm window: every frame takes the end test and the clip.
_NEVER_CALM = (math.inf, -math.inf)


class Group(Generic[RowT]):
    """The rows of one group key: their numbers in an ordered column store, the per-row
    objects in lists aligned with the store's rows, and their clock.

    The numbers (``t_act``, ``dur``, ``calm_end`` and the kind's columns) are the columns
    of an ordered store; the tweens (and the kind's references, names, writers) are lists
    in the store's row order. Rows come in between frames, staged by the store
    (:meth:`stage`, stored at the end by :meth:`settle`); a row that falls, breaks or
    leaves is masked out, and removed at a :meth:`settle` once they are an eighth of the
    rows (the store's compaction; the lists by the same mask).

    The rows share one built-in ease; :meth:`eased` gives their eased knobs each frame in
    buffers the group keeps (no fresh arrays a frame): ``u = now − t_act``, ``u / dur``,
    then the ease's unchecked kernel (:func:`tweenlib.easing.kernel`, the very formula its
    array path runs). While the driver time is within :attr:`calm` no row can have ended
    and every ``u`` is >= 0, so the end test and the clip are skipped."""

    __slots__ = ("_buffers", "_eased", "_gone", "_kernel", "_knob", "calm", "dur", "ease",
                 "live", "nlive", "store", "t_act", "tweens")  # fmt: skip

    def __init__(self, columns: Mapping[str, Column], rows: list[RowT], ease: Any) -> None:
        self.store = ColumnStore(
            {
                "t_act": Column(np.float64),
                "dur": Column(np.float64),
                "calm_end": Column(np.float64),
                **columns,
            },
            len(rows),
        )
        self.tweens: list[Any] = []
        self.ease = ease
        self._kernel = kernel(ease)
        self._gone: list[int] = []
        self._buffers = np.empty((2, 0))  # the knobs and the eased knobs, for the capacity
        self.calm = _NEVER_CALM
        self._store(rows, self.store.reserve(len(rows)))
        self._refresh()

    # -- what a kind of row provides --------------------------------------------------------
    def _values(self, rows: list[RowT]) -> dict[str, Any]:
        """The new rows' numbers, per column of the store (``t_act`` and ``dur`` too)."""
        raise NotImplementedError

    def _extend(self, rows: list[RowT]) -> None:
        """Extend the per-row lists (``tweens`` too) by the new rows."""
        raise NotImplementedError

    def _compress(self, keep: list[bool]) -> None:
        """Keep the per-row list entries where ``keep`` is true (``tweens`` too)."""
        raise NotImplementedError

    def run(self, now: float, fell: list[Any], broken: Broken) -> None:
        raise NotImplementedError

    def live_rows(self) -> list[RowT]:
        raise NotImplementedError

    # -- rows in and out --------------------------------------------------------------------
    def stage(self, row: RowT) -> None:
        """Keep a new row for the next :meth:`settle`."""
        self.store.stage((row,))

    def settle(self) -> None:
        """Between frames: store the staged rows; remove the rows that fell, broke or left
        once they are an eighth of the group (a compaction is a few numpy calls and a pass
        over the rows, whatever it removes: until then they stay masked out)."""
        gone = self._gone
        compact = bool(gone) and len(gone) * 8 >= self.store.n
        if compact:  # the store compacts its rows, keeping their order; the lists the same
            keep = np.ones(self.store.n, dtype=bool)
            keep[gone] = False
            self.store.remove(np.array(gone, dtype=np.int64))
            self._gone = []
            self._compress(keep.tolist())
        added = 0
        if self.store.staged:
            rows, ids = self.store.take_staged()
            added = len(rows)
            self._store([r[0] for r in rows], ids)
        if compact:
            self._refresh()
        elif added:
            self._refresh(added)

    def _store(self, rows: list[RowT], ids: IntArray) -> None:
        values = self._values(rows)
        t, d = values["t_act"], values["dur"]
        values["calm_end"] = t + d - 1e-9 * (d + np.abs(t))  # (see _calm)
        at = self.store.append(ids)  # (at the end, in the order added)
        blocks = self.store.blocks
        for name, column in values.items():
            blocks[name][..., at] = column  # (the row axis is last: no per-row dimensions)
        self._extend(rows)

    def _refresh(self, added: int | None = None) -> None:
        """Views of the rows' columns and buffers for them after the rows changed: all live
        (after a removal), or ``added`` rows more at the end."""
        store = self.store
        blocks, n, cap = store.blocks, store.n, store.capacity
        self.t_act: FloatArray = blocks["t_act"][:n]
        self.dur: FloatArray = blocks["dur"][:n]
        if self._buffers.shape[1] != cap:  # (the store grew: buffers for its capacity)
            self._buffers = np.empty((2, cap))
        self._knob, self._eased = self._buffers[0, :n], self._buffers[1, :n]
        self._views(blocks, n)
        if added is None:
            self.live: np.ndarray[Any, np.dtype[np.bool_]] = np.ones(n, dtype=bool)
            self.nlive = n
            self.calm = self._calm(slice(0, n))
            return
        self.live = np.concatenate([self.live, np.ones(added, dtype=bool)])
        self.nlive += added
        if self.calm is not _NEVER_CALM:  # (rows masked out: no calm until they are removed)
            since, until = self._calm(slice(n - added, n))
            self.calm = (max(self.calm[0], since), min(self.calm[1], until))

    def _views(self, blocks: dict[str, Any], n: int) -> None:
        """The kind's views of its columns' ``n`` rows and its buffers for them."""

    def _calm(self, rows: slice) -> tuple[float, float]:
        """The driver times ``[since, until)`` in which each of the (live) ``rows`` has
        ``0 <= now − t_act < dur`` in floating point: from the latest start (no ``u < 0``)
        to the earliest end less a margin of 1e-9 of its magnitude, far more than the
        rounding of ``now − t_act`` and of the bound itself (the ``calm_end`` column;
        empty when there are no rows)."""
        if rows.start == rows.stop:
            return _NEVER_CALM
        ends = self.store.blocks["calm_end"]
        return (float(self.t_act[rows].max()), float(ends[rows].min()))

    def eased(self, now: float, fell: list[Any]) -> FloatArray:
        """The eased knob of every row at driver time ``now`` (a buffer reused each frame):
        ``ease(clip(u / duration, 0, 1))``; the rows whose play ended (``u >= duration``)
        are taken out and their tweens fall back."""
        knob = np.subtract(now, self.t_act, out=self._knob)
        since, until = self.calm
        if since <= now < until:
            np.divide(knob, self.dur, out=knob)  # (in [0, 1): nothing to clip)
        else:
            over = knob >= self.dur
            if over.any():
                for i in np.flatnonzero(over & self.live).tolist():
                    self.take_out(i, fell)
                self.calm = _NEVER_CALM  # (until the rows are removed, at the settle)
            np.divide(knob, self.dur, out=knob)
            np.clip(knob, 0.0, 1.0, out=knob)
        self._kernel(knob, self._eased)
        return self._eased

    def take_out(self, i: int, fell: list[Any] | None) -> None:
        """Mask row ``i`` out; its tween falls back to the general path if ``fell`` is given."""
        if self.live[i]:
            self.live[i] = False
            self.nlive -= 1
            self._gone.append(i)
            if fell is not None:
                fell.append(self.tweens[i])

    def drop_left(self) -> None:
        """Mask out rows whose tween left the lean path for another reason (a control)."""
        for i, tw in enumerate(self.tweens):
            if self.live[i] and not tw.on_rows:
                self.take_out(i, None)


class RowSet(Generic[RowT]):
    """A scalar tail and, from ``batch_min`` rows (inf: never), whole-array groups."""

    def __init__(self, batch_min: float) -> None:
        self.batch_min = batch_min
        self._tail: list[RowT] = []
        self._groups: list[Group[RowT]] = []
        self._by_key: dict[Hashable, Group[RowT]] = {}
        self._left = False
        self._changed = False  # rows added, fallen, broken or left since the last settle
        self._kept = 0  # rows the last regroup left in the tail (no array path, few of a key)

    # what a kind of row provides ---------------------------------------------------------
    def _tween(self, row: RowT) -> Any:
        raise NotImplementedError

    def _key(self, row: RowT) -> Hashable | None:
        """The row's group key, or None to keep it in the tail (an ease without an array
        path)."""
        raise NotImplementedError

    def _group(self, rows: list[RowT], key: Any) -> Group[RowT]:
        raise NotImplementedError

    def _run_tail(self, now: float, fell: list[Any], broken: Broken) -> bool:
        """Run the tail; False if a row fell or broke (the tail is then filtered)."""
        raise NotImplementedError

    # shared -------------------------------------------------------------------------------
    def __len__(self) -> int:
        return len(self._tail) + sum(g.nlive + len(g.store.staged) for g in self._groups)

    def __bool__(self) -> bool:  # (per frame: cheaper than the count)
        return bool(self._tail or self._groups)

    @property
    def groups(self) -> int:
        """Number of groups on the batch path (0: every row runs in the scalar loop)."""
        return len(self._groups)

    def add(self, row: RowT) -> None:
        """A new row: staged by its key's group if there is one, else into the tail."""
        group = self._by_key.get(self._key(row)) if self._groups else None
        if group is not None:
            group.stage(row)
        else:
            self._tail.append(row)
        self._changed = True

    def left(self) -> None:
        """A row's tween left the lean path (its ``on_rows`` is now False)."""
        self._left = self._changed = True

    def run(self, now: float, broken: Broken) -> list[Any]:
        """Write every row's value at driver time ``now``; return the tweens that fell
        (and add those whose row raised to ``broken``)."""
        if self._left:
            self._tail = [r for r in self._tail if self._tween(r).on_rows]
            for g in self._groups:
                g.drop_left()
            self._left = False
        fell: list[Any] = []
        was_broken = len(broken)
        for g in self._groups:
            if g.nlive:
                g.run(now, fell, broken)
        if fell or len(broken) > was_broken:
            self._changed = True
        if self._tail and not self._run_tail(now, fell, broken):
            self._changed = True
            gone = {id(tw) for tw in fell} | {id(tw) for tw, _exc in broken}
            self._tail = [r for r in self._tail if id(self._tween(r)) not in gone]
        if len(fell) > 1:  # the rows of a tween with several properties fall together
            fell = list({id(tw): tw for tw in fell}.values())
        return fell

    def settle(self) -> None:
        """Between frames: the groups drop their gone rows and store their staged ones; the
        tail is regrouped when it grew by a quarter (nothing to do when no row was added,
        fell, broke or left since the last settle)."""
        if not self._changed:
            return
        self._changed = False
        if self._groups:
            for g in self._groups:
                g.settle()
            if not all(g.nlive for g in self._groups):
                self._by_key = {k: g for k, g in self._by_key.items() if g.nlive}
                self._groups = list(self._by_key.values())
        live = sum(g.nlive for g in self._groups)
        tail = len(self._tail)
        if live + tail < self.batch_min:
            if self._groups:  # few rows left: back to the scalar path
                self._tail = self._live_rows() + self._tail
                self._groups, self._by_key = [], {}
            self._kept = 0
            return
        grown = tail - min(self._kept, tail)  # (rows added since, not those kept there)
        if grown * 4 > max(self._kept, self.batch_min):
            by_key: dict[Hashable, list[RowT]] = {}
            scalar: list[RowT] = []
            for r in self._tail:
                key = self._key(r)
                if key is None:
                    scalar.append(r)
                else:
                    by_key.setdefault(key, []).append(r)
            for key, rows in by_key.items():
                group = self._by_key.get(key)
                if group is not None:  # (rows kept in the tail when their group was made)
                    for r in rows:
                        group.stage(r)
                    group.settle()
                elif len(rows) < self.batch_min:  # too few to pay the group's numpy calls
                    scalar += rows
                else:
                    self._by_key[key] = self._group(rows, key)
            self._groups = list(self._by_key.values())
            self._tail, self._kept = scalar, len(scalar)

    def _live_rows(self) -> list[RowT]:
        return [r for g in self._groups for r in g.live_rows()]
