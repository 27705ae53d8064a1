"""The column store that keeps rows of numbers: the batches' rows and the Tweener's lean
groups'.

A :class:`ColumnStore` owns what :class:`~tweenlib.batch.TweenBatch` and
:class:`~tweenlib.batch.FollowerBatch` share about rows, so each batch only says what its
columns mean. It lives in the tween engine's layer (next to :mod:`tweenlib.tween.clock`)
so that the layers above import it through its public names (:class:`Column`,
:class:`ColumnStore`, :data:`IntArray`, :data:`MAX_TIME`), and the engine uses it too
(each lean group of a Tweener is an ordered store: its lists of per-row objects are
compacted with the same mask as the store's rows):

- **Columns.** Named arrays (:class:`Column`: a dtype, and the dimensions before and after
  the row axis), all with room for :attr:`~ColumnStore.capacity` rows. A block with
  dimensions *before* the row axis is column-major (one contiguous row of floats per field:
  a frame streams through them); one with dimensions *after* it is row-major (one row's
  numbers adjacent: a gather of scattered rows touches a cache line or two a row). Rows
  ``[0, n)`` are live. Capacity doubles when full (amortised growth; nothing is reallocated
  per frame). The ``"id"`` column is the store's own.
- **Ids.** A counter, never reused, so an id a user holds names its row for as long as the
  row lives and nothing after; :meth:`~ColumnStore.find` maps ids to rows (-1 if not live).
- **Staging.** Rows added one at a time between frames are kept as checked tuples, their
  ids taken at once (:meth:`~ColumnStore.stage`), and stored together by the batch at the
  next read or update (:meth:`~ColumnStore.take_staged`); rows stored since the batch last
  placed them are the suffix ``[pending, n)``.
- **Removal.** :meth:`~ColumnStore.remove` forgets the ids at once; the rows go then
  (ordered stores) or at the next :meth:`~ColumnStore.apply_removals` (grouped stores, so
  single removals between frames cost no row moves of their own).
- **Time.** The batch clock (:class:`~tweenlib.tween.clock.Clock`, Neumaier-compensated)
  and the check of a step against the clock's limit (:meth:`~ColumnStore.step_of`).

Two layouts, chosen when the store is made:

- *ordered* (``grouped=False``, FollowerBatch): rows stay in the order added; a removal
  compacts the survivors, keeping their order. The id column is then increasing and is its
  own index, searched by bisection (nothing to maintain on a removal, which moves the rows
  anyway); :attr:`~ColumnStore.id_index_size` is the capacity.
- *grouped* (``grouped=True``, TweenBatch's easing buckets): group ``g`` occupies the slice
  ``[lo[g], hi[g])`` and the groups follow one another, so a frame runs each group's work
  once on a slice, with no gather or scatter. Adding ``m`` rows shifts every later group
  right by the rows added before it; removing shifts them left. A group shifted by ``d``
  moves at most ``d`` rows (its first ``d`` rows to its far end, or all of it when it is
  shorter): O(groups × m) row moves, never O(n); the order of rows inside a group is not
  kept. Rows move, so ids are looked up in a sorted id → row index
  (:class:`~tweenlib.tween._id_index.IdIndex`) that holds the live ids only.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt

from tweenlib.tween._id_index import IdIndex, IntArray
from tweenlib.tween.animation import check_dt
from tweenlib.tween.clock import Clock

__all__ = ["MAX_TIME", "Column", "ColumnStore", "IntArray"]

#: The furthest a store's clock goes: half the largest float, so that loop origins
#: ``(k + 1)·duration`` of durations up to a quarter of it stay finite.
MAX_TIME = float(np.finfo(np.float64).max) / 2.0

_ALL = slice(None)


def _at(prefix: tuple[slice, ...], rows: Any) -> tuple[Any, ...]:
    """The index of ``rows`` in a block whose row axis comes after ``prefix``'s."""
    return (*prefix, rows)


class Column(NamedTuple):
    """One named block of a store: its dtype, and its dimensions before (column-major
    fields) and after (row-major per-row values) the row axis."""

    dtype: npt.DTypeLike
    before: tuple[int, ...] = ()
    after: tuple[int, ...] = ()


class ColumnStore:
    """Rows as named column blocks, with ids, growth, staging, removal and the clock (see
    the module docstring).

    >>> store = ColumnStore({"x": Column(np.float64)}, capacity=2, grouped=True)
    >>> store.add_group(), store.add_group()
    (0, 1)
    >>> store.insert({"x": np.array([1.0, 2.0, 3.0])}, store.reserve(3), np.array([0, 1, 0]))
    >>> store.n, store.lo, store.hi, store.capacity, store.blocks["x"][:3].tolist()
    (3, [0, 2], [2, 3], 4, [1.0, 3.0, 2.0])
    >>> store.remove(store.find(np.array([0]))); store.apply_removals()
    >>> store.blocks["x"][: store.n].tolist(), store.find(np.array([1, 2, 0])).tolist()
    ([3.0, 2.0], [1, 0, -1])
    """

    def __init__(
        self, columns: Mapping[str, Column], capacity: int, *, grouped: bool = False
    ) -> None:
        self._columns: dict[str, Column] = {"id": Column(np.int64), **columns}
        self._prefix = {name: (_ALL,) * len(col.before) for name, col in self._columns.items()}
        #: The column arrays, by name (the dict is kept; growth replaces its arrays).
        self.blocks: dict[str, Any] = {}
        self.n = 0
        self._allocate(max(int(capacity), 1))
        self.next_id = 0
        #: Rows ``[pending, n)`` were stored since the batch last placed its rows.
        self.pending = 0
        #: Rows added one at a time and not stored yet (their ids are taken).
        self.staged: list[tuple[Any, ...]] = []
        self._doomed: list[IntArray] = []
        self.clock = Clock()
        self.grouped = grouped
        self._index = IdIndex() if grouped else None
        self.lo: list[int] = []
        self.hi: list[int] = []

    # -- columns and growth -----------------------------------------------------------------
    @property
    def capacity(self) -> int:
        """Rows the store holds before it grows."""
        return int(self.blocks["id"].shape[0])

    @property
    def ids(self) -> IntArray:
        """The id column (all of its capacity: rows ``[0, n)`` are live)."""
        out: IntArray = self.blocks["id"]
        return out

    def _allocate(self, cap: int) -> None:
        """(Re)allocate every block for ``cap`` rows, keeping the first ``n``."""
        n = self.n
        for name, col in self._columns.items():
            arr = np.zeros((*col.before, cap, *col.after), dtype=col.dtype)
            old = self.blocks.get(name)
            if old is not None and n:
                at = _at(self._prefix[name], slice(0, n))
                arr[at] = old[at]
            self.blocks[name] = arr

    def grow(self, need: int) -> None:
        """Room for ``need`` rows: the capacity doubles until it fits."""
        cap = self.capacity
        if need <= cap:
            return
        while cap < need:
            cap *= 2
        self._allocate(cap)

    # -- ids --------------------------------------------------------------------------------
    def reserve(self, m: int) -> IntArray:
        """The next ``m`` ids (never reused); :meth:`insert` stores their rows."""
        ids = np.arange(self.next_id, self.next_id + m, dtype=np.int64)
        self.next_id += m
        return ids

    def stage(self, row: tuple[Any, ...]) -> int:
        """Keep one checked row to store later (:meth:`take_staged`); return its id."""
        self.staged.append(row)
        self.next_id += 1
        return self.next_id - 1

    def take_staged(self) -> tuple[list[tuple[Any, ...]], IntArray]:
        """The staged rows and their ids, in the order staged; none are kept. (Their ids
        are the last ones taken: :meth:`reserve` is only called with nothing staged.)"""
        rows, self.staged = self.staged, []
        return rows, np.arange(self.next_id - len(rows), self.next_id, dtype=np.int64)

    def find(self, ids: IntArray) -> IntArray:
        """The row of each id, -1 where it is not a live row."""
        if self._index is not None:
            return self._index.find(ids)
        have = self.blocks["id"][: self.n]
        slots = np.searchsorted(have, ids)
        found = slots < self.n
        found[found] = have[slots[found]] == ids[found]
        out: IntArray = np.where(found, slots, -1).astype(np.int64)
        return out

    def find_one(self, row_id: int) -> int:
        """The row of one id, -1 if it is not live (no array made in a grouped store)."""
        if self._index is not None:
            return self._index.find_one(row_id)
        return int(self.find(np.array([row_id], dtype=np.int64))[0])

    @property
    def id_index_size(self) -> int:
        """Entries of the id → row lookup: the sorted index's in a grouped store (about
        twice the live rows at most), the capacity in an ordered one (the id column)."""
        return self.capacity if self._index is None else self._index.size

    # -- adding -----------------------------------------------------------------------------
    def add_group(self) -> int:
        """Open an empty group at the end (grouped stores); return its index."""
        self.lo.append(self.n)
        self.hi.append(self.n)
        return len(self.lo) - 1

    def insert(self, values: Mapping[str, Any], ids: IntArray, groups: IntArray) -> None:
        """Grouped stores: store ``m`` rows, ``values[name]`` per block in the block's layout
        with ``m`` rows (every block but ``"id"``), their ``ids`` (from :meth:`reserve` or
        :meth:`take_staged`) and the group of each row."""
        self.grow(self.n + int(ids.size))
        dst, order = self._make_room(groups)
        self._write(dst, values, ids, order)
        self.n += int(ids.size)

    def append(self, ids: IntArray) -> slice:
        """Ordered stores: room for the rows of ``ids`` at the end, their ids written; the
        slice returned is theirs, for the batch to fill its columns."""
        m = int(ids.size)
        self.grow(self.n + m)
        at = slice(self.n, self.n + m)
        self.blocks["id"][at] = ids
        self.n += m
        return at

    def _write(
        self, dst: IntArray, values: Mapping[str, Any], ids: IntArray, order: IntArray
    ) -> None:
        blocks = self.blocks
        for name, prefix in self._prefix.items():
            src = ids if name == "id" else values[name]
            blocks[name][_at(prefix, dst)] = src[_at(prefix, order)]
        if self._index is not None:
            self._index.append(ids[order], dst)

    def _make_room(self, groups: IntArray) -> tuple[IntArray, IntArray]:
        """Shift the groups right to open room at the end of each for its new rows; the
        positions of the new rows and the order to take them in (by group, stably)."""
        count = np.bincount(groups, minlength=len(self.lo))
        shift = np.concatenate([[0], np.cumsum(count)[:-1]]).astype(np.int64)
        for g in range(len(self.lo) - 1, -1, -1):  # last group first: its target is free
            d = int(shift[g])
            if d == 0:
                break  # shifts only grow with g: the earlier groups stay
            lo, hi = self.lo[g], self.hi[g]
            if hi - lo <= d:
                self._move(lo, lo + d, hi - lo)
            else:
                self._move(lo, hi, d)  # the first d rows go to the far end
            self.lo[g], self.hi[g] = lo + d, hi + d
        order = np.argsort(groups, kind="stable")
        dst = np.empty(groups.size, dtype=np.int64)
        at = 0
        for g in np.flatnonzero(count).tolist():
            c = int(count[g])
            dst[at : at + c] = np.arange(self.hi[g], self.hi[g] + c)
            self.hi[g] += c
            at += c
        return dst, order

    # -- moving rows (grouped stores) -------------------------------------------------------
    def _move(self, src: int, dst: int, count: int) -> None:
        """Move rows ``[src, src+count)`` to ``[dst, dst+count)`` (ranges do not overlap)."""
        if count <= 0 or src == dst:
            return
        s, d = slice(src, src + count), slice(dst, dst + count)
        for name, prefix in self._prefix.items():
            arr = self.blocks[name]
            arr[_at(prefix, d)] = arr[_at(prefix, s)]
        if self._index is not None:
            self._index.set(self.blocks["id"][d], np.arange(dst, dst + count))

    def _move_rows(self, src: IntArray, dst: IntArray) -> None:
        """Move the rows at positions ``src`` to positions ``dst`` (fancy indices)."""
        if src.size == 0:
            return
        for name, prefix in self._prefix.items():
            arr = self.blocks[name]
            arr[_at(prefix, dst)] = arr[_at(prefix, src)]
        if self._index is not None:
            self._index.set(self.blocks["id"][dst], dst)

    # -- removing ---------------------------------------------------------------------------
    def remove(self, positions: IntArray) -> None:
        """Remove the rows at ``positions`` (unique, live): their ids are gone for every
        lookup at once; an ordered store compacts now (the survivors keep their order and
        the stored-since-placing rows stay the suffix), a grouped one at the next
        :meth:`apply_removals`."""
        if self._index is not None:
            self._index.drop(self.blocks["id"][positions])
            self._doomed.append(positions)
            return
        keep = np.ones(self.n, dtype=bool)
        keep[positions] = False
        left = int(keep.sum())
        for name, prefix in self._prefix.items():
            arr = self.blocks[name]
            live = arr[_at(prefix, slice(0, self.n))]
            arr[_at(prefix, slice(0, left))] = live[_at(prefix, keep)]
        self.pending = int(keep[: self.pending].sum())
        self.n = left

    def apply_removals(self) -> None:
        """Close the gaps of the rows removed since the last call (grouped stores): the
        survivors at a group's tail fill its holes, and the groups close up."""
        if not self._doomed:
            return
        positions = np.concatenate(self._doomed)
        self._doomed = []
        gone = np.zeros(self.n, dtype=bool)
        gone[positions] = True
        left = 0  # where the next group must start once the gaps are closed
        for g in range(len(self.lo)):
            lo, hi = self.lo[g], self.hi[g]
            r = int(np.count_nonzero(gone[lo:hi]))
            if r:  # survivors in the group's tail fill the holes in front of it
                tail = np.arange(hi - r, hi)
                front = np.flatnonzero(gone[lo : hi - r]) + lo
                self._move_rows(tail[~gone[hi - r : hi]], front)
                hi -= r
            d, size = lo - left, hi - lo
            if d > 0 and size > 0:
                if size <= d:
                    self._move(lo, left, size)
                else:
                    self._move(hi - d, left, d)  # the last d rows go to the front gap
            self.lo[g], self.hi[g] = left, left + size
            left += size
        self.n = left

    # -- time -------------------------------------------------------------------------------
    def step_of(self, dt: Any) -> float:
        """``dt`` checked (finite, >= 0) and within the clock's limit, as a float; the
        clock is not moved (``clock.advance`` does that)."""
        step = check_dt(dt)
        now = self.clock.now
        if now + step > MAX_TIME:
            raise ValueError(
                f"dt = {dt!r} would carry the batch clock past {MAX_TIME!r} s, half "
                f"the largest float (time is {now!r})"
            )
        return step
