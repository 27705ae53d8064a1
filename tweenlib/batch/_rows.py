"""Row storage of a batch: columns as arrays, rows bucketed by group (internal).

Per-row numbers a frame reads (values included) live in one column-major float matrix
``cols`` of shape ``(n_fields, cap)``: each field is a contiguous row, so a frame streams
through them. Numbers read only for the few rows that reach a loop end live row-major in
``consts``, ``(cap, n_consts)``: one row's are adjacent, so gathering them for scattered rows
touches a cache line or two a row, not one per field. The row ids are in ``ids``.

Rows ``[0, n)`` are live. They are kept *bucketed*: group ``g`` (one easing) occupies the
slice ``[lo[g], hi[g])`` and the groups follow one another, so a frame runs each easing once
on a slice, with no gather or scatter.

Adding ``m`` rows shifts every later group right by the rows added before it; removing
shifts them left. A group shifted by ``d`` moves at most ``d`` rows (its first ``d`` rows to
its far end, or all of it when it is shorter): O(groups × m) row moves, never O(n), and the
order of rows inside a group is not kept (nothing depends on it). Capacity doubles when
full (amortised growth; nothing is reallocated per frame).

Ids come from a counter and are never reused, so an id a user holds names its row for as
long as the row lives and nothing after. The id → row index (:class:`IdIndex`) holds the
live ids only, sorted: ids are issued in increasing order, so new ones are appended; a
removed id is marked dead and the dead are compacted away once they outnumber the live
(amortised O(1) a removal). Its size stays within about twice the live rows, however many
rows were ever added.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tweenlib.typing import FloatArray

__all__ = ["IdIndex", "Rows"]

IntArray = np.ndarray[Any, np.dtype[np.int64]]


class IdIndex:
    """Sorted live ids and their row positions, looked up by binary search.

    >>> index = IdIndex()
    >>> index.append(np.array([3, 5, 9]), np.array([0, 1, 2]))
    >>> index.drop(np.array([5]))
    >>> index.find(np.array([9, 5, 4])).tolist()
    [2, -1, -1]
    """

    def __init__(self) -> None:
        self._keys: IntArray = np.zeros(8, dtype=np.int64)
        self._where: IntArray = np.full(8, -1, dtype=np.int64)
        self._used = 0  # entries in use, live or dead
        self._dead = 0

    @property
    def size(self) -> int:
        """Entries allocated (live ids, dead ones not yet compacted, and free room)."""
        return int(self._keys.size)

    def _slots(self, ids: IntArray) -> tuple[IntArray, np.ndarray[Any, np.dtype[np.bool_]]]:
        keys = self._keys[: self._used]
        j = np.searchsorted(keys, ids)
        hit = j < self._used
        hit[hit] = keys[j[hit]] == ids[hit]
        return j, hit

    def find(self, ids: IntArray) -> IntArray:
        """The row of each id, -1 for an id that is not live."""
        j, hit = self._slots(ids)
        out = np.full(ids.shape, -1, dtype=np.int64)
        out[hit] = self._where[j[hit]]
        return out

    def find_one(self, row_id: int) -> int:
        """The row of one id, -1 if it is not live (no array made)."""
        j = int(np.searchsorted(self._keys[: self._used], row_id))
        if j < self._used and int(self._keys[j]) == row_id:
            return int(self._where[j])
        return -1

    def set(self, ids: IntArray, rows: IntArray) -> None:
        """Point live ``ids`` at new rows (after a move)."""
        j, hit = self._slots(ids)
        self._where[j[hit]] = rows[hit]

    def append(self, ids: IntArray, rows: IntArray) -> None:
        """Add new ids (each larger than every id held: the counter only grows)."""
        order = np.argsort(ids)
        m = int(ids.size)
        if self._used + m > self._keys.size:
            self._compact(self._used + m)
        at = slice(self._used, self._used + m)
        self._keys[at], self._where[at] = ids[order], rows[order]
        self._used += m

    def drop(self, ids: IntArray) -> None:
        """Forget live ``ids``; compact once the dead outnumber the live."""
        j, hit = self._slots(ids)
        gone = j[hit][self._where[j[hit]] >= 0]
        self._where[gone] = -1
        self._dead += int(gone.size)
        if self._dead > self._used - self._dead:
            self._compact(self._used)

    def _compact(self, need: int) -> None:
        """Keep the live entries only, in room for ``need`` entries less the dead (at
        least double what stays, so appends are amortised O(1))."""
        live = self._where[: self._used] >= 0
        keys, where = self._keys[: self._used][live], self._where[: self._used][live]
        cap = max(8, 2 * (need - self._dead))
        self._keys = np.zeros(cap, dtype=np.int64)
        self._where = np.full(cap, -1, dtype=np.int64)
        self._used = int(keys.size)
        self._keys[: self._used], self._where[: self._used] = keys, where
        self._dead = 0


class Rows:
    """Bucketed row storage (see the module docstring).

    >>> rows = Rows(n_fields=1, n_consts=1, capacity=2)
    >>> rows.add_group(), rows.add_group()
    (0, 1)
    >>> rows.insert(np.array([0, 1, 0]), np.array([[1.0, 2.0, 3.0]]), np.zeros((3, 1)),
    ...             rows.reserve(3))
    >>> rows.n, rows.lo, rows.hi, sorted(rows.ids[:2].tolist())
    (3, [0, 2], [2, 3], [0, 2])
    """

    def __init__(self, n_fields: int, n_consts: int, capacity: int) -> None:
        cap = max(int(capacity), 1)
        self.cols: FloatArray = np.zeros((n_fields, cap))
        self.consts: FloatArray = np.zeros((cap, n_consts))
        self.ids: IntArray = np.zeros(cap, dtype=np.int64)
        self.index = IdIndex()  # id -> row, live ids only
        self.next_id = 0
        self.n = 0
        self.lo: list[int] = []
        self.hi: list[int] = []

    @property
    def capacity(self) -> int:
        return int(self.cols.shape[1])

    def add_group(self) -> int:
        """Open an empty group at the end; return its index."""
        self.lo.append(self.n)
        self.hi.append(self.n)
        return len(self.lo) - 1

    def _reserve(self, need: int) -> None:
        cap = self.capacity
        if need <= cap:
            return
        while cap < need:
            cap *= 2
        cols = np.zeros((self.cols.shape[0], cap))
        cols[:, : self.n] = self.cols[:, : self.n]
        consts = np.zeros((cap, self.consts.shape[1]))
        consts[: self.n] = self.consts[: self.n]
        ids = np.zeros(cap, dtype=np.int64)
        ids[: self.n] = self.ids[: self.n]
        self.cols, self.consts, self.ids = cols, consts, ids

    def _move(self, src: int, dst: int, count: int) -> None:
        """Move rows ``[src, src+count)`` to ``[dst, dst+count)`` (ranges do not overlap)."""
        if count <= 0 or src == dst:
            return
        s, d = slice(src, src + count), slice(dst, dst + count)
        self.cols[:, d] = self.cols[:, s]
        self.consts[d] = self.consts[s]
        self.ids[d] = self.ids[s]
        self.index.set(self.ids[d], np.arange(dst, dst + count))

    def _move_rows(self, src: IntArray, dst: IntArray) -> None:
        """Move the rows at positions ``src`` to positions ``dst`` (fancy indices)."""
        if src.size == 0:
            return
        self.cols[:, dst] = self.cols[:, src]
        self.consts[dst] = self.consts[src]
        self.ids[dst] = self.ids[src]
        self.index.set(self.ids[dst], dst)

    def reserve(self, m: int) -> IntArray:
        """The next ``m`` row ids (ids are never reused); :meth:`insert` stores their rows."""
        ids = np.arange(self.next_id, self.next_id + m, dtype=np.int64)
        self.next_id += m
        return ids

    def insert(
        self, groups: IntArray, cols: FloatArray, consts: FloatArray, ids: IntArray
    ) -> None:
        """Append rows: group index, field columns ``(n_fields, m)``, constants
        ``(m, n_consts)`` and their ids (from :meth:`reserve`)."""
        m = int(groups.size)
        self._reserve(self.n + m)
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
        dst = np.empty(m, dtype=np.int64)
        at = 0
        for g in np.flatnonzero(count).tolist():
            c = int(count[g])
            dst[at : at + c] = np.arange(self.hi[g], self.hi[g] + c)
            self.hi[g] += c
            at += c
        self.cols[:, dst] = cols[:, order]
        self.consts[dst] = consts[order]
        self.ids[dst] = ids[order]
        self.index.append(ids[order], dst)
        self.n += m

    def delete(self, positions: IntArray) -> None:
        """Remove the rows at ``positions`` (unique; their ids may be dropped already)."""
        gone = np.zeros(self.n, dtype=bool)
        gone[positions] = True
        self.index.drop(self.ids[positions])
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
