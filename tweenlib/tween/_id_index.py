"""The id → row index of a column store whose rows move (internal to `columns`).

Ids come from a counter and are never reused. The index holds the live ids only, sorted:
ids are issued in increasing order, so new ones are appended; a removed id is marked dead and
the dead are compacted away once they outnumber the live (amortised O(1) a removal). Its
size stays within about twice the live rows, however many rows were ever added.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["IdIndex", "IntArray"]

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
