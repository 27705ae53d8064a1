"""A grid of candidate pieces for closest-point queries on a 2-D curve (internal).

Used by :class:`tweenlib.curves._closest.ClosestIndex`, whose docstring states the bounds.
Cells cover the curve's box widened by half its size each way; each lists the pieces that
can hold the nearest point of any query in it. For the cell's centre ``x`` and half-diagonal
``s``, a query in the cell has ``lb_k(q) >= lb_k(x) − s`` (``lb_k`` the distance to piece
``k``'s centre less its radius) and an upper bound ``<= ub(x) + s`` (``ub`` the distance to
the nearest piece centre, a curve point): only pieces with ``lb_k(x) − s <= ub(x) + s`` can
pass the per-query prune. The lists are kept twice: as Python lists of the scalar path's
piece records, and as flat arrays (``starts``, ``pieces``: cell ``c`` lists
``pieces[starts[c]:starts[c + 1]]``) from which the batch path gathers its pairs.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

import numpy as np
import numpy.typing as npt

from tweenlib.typing import FloatArray

__all__ = ["GRID", "GRID_WORK", "PieceGrid"]

#: Cells a side at most, and the build work (cells × pieces).
GRID = 96
GRID_WORK = 4_000_000

IntArray = npt.NDArray[np.intp]


class PieceGrid:
    """The cells of one 2-D curve (module docstring), built once with numpy."""

    __slots__ = ("cells", "inv", "n", "pieces", "starts", "x0", "y0")

    def __init__(
        self,
        centres: FloatArray,
        radii: FloatArray,
        segments: tuple[FloatArray, FloatArray],
        per_segment: int,
        records: list[Any],
    ) -> None:
        """From the pieces' centres and radii, the segments' ``(centres, radii)`` (each
        segment holds ``per_segment`` consecutive pieces) and the scalar path's record of
        each piece."""
        C, R = centres, radii
        lo, hi = (C - R[:, None]).min(axis=0), (C + R[:, None]).max(axis=0)
        size = float((hi - lo).max()) or 1.0
        n = int(min(GRID, max(4, math.sqrt(GRID_WORK / C.shape[0]))))
        width = 2.0 * size / n
        origin = 0.5 * (lo + hi) - size
        ticks = origin[None, :] + width * (np.arange(n)[:, None] + 0.5)
        X = np.stack(np.meshgrid(ticks[:, 0], ticks[:, 1], indexing="ij"), axis=-1)
        X = X.reshape(-1, 2)
        half_diag = width * math.sqrt(0.5) * (1.0 + 1e-9)
        slack = 1e-9 * width

        def near(d: FloatArray, r: FloatArray, ub: FloatArray) -> Any:
            """Pieces or segments that can pass the prune for a query in the cell."""
            return d - r - half_diag <= (ub * (1.0 + 1e-9) + slack + half_diag)[:, None]

        # segments first (their circles), then the pieces of the segments near a cell
        S, RS = segments
        k = per_segment
        w = X[:, None, :] - S[None, :, :]
        dseg = np.sqrt(np.einsum("ckd,ckd->ck", w, w))
        ub = dseg.min(axis=1)  # segment centres are curve points: upper bounds
        per_seg = []
        for i, row in enumerate(near(dseg, RS, ub).T):
            cs = np.flatnonzero(row)
            w = X[cs, None, :] - C[None, i * k : (i + 1) * k, :]
            d = np.sqrt(np.einsum("ckd,ckd->ck", w, w))
            ub[cs] = np.minimum(ub[cs], d.min(axis=1))
            per_seg.append((cs, d))
        cell_of, piece_of = [], []
        for i, (cs, d) in enumerate(per_seg):
            c, j = np.nonzero(near(d, R[i * k : (i + 1) * k], ub[cs]))
            cell_of.append(cs[c])
            piece_of.append(j + i * k)
        cell_ids, piece_ids = np.concatenate(cell_of), np.concatenate(piece_of)
        order = np.argsort(cell_ids, kind="stable")
        starts = np.searchsorted(cell_ids[order], np.arange(n * n + 1))
        self.pieces: IntArray = np.ascontiguousarray(piece_ids[order], dtype=np.intp)
        self.starts: IntArray = starts.astype(np.intp)
        listed = [records[j] for j in self.pieces.tolist()]
        self.cells = [listed[i:j] for i, j in itertools.pairwise(starts.tolist())]
        self.x0, self.y0, self.inv, self.n = float(origin[0]), float(origin[1]), 1.0 / width, n

    def cell(self, q: tuple[float, ...]) -> list[Any] | None:
        """The records listed for ``q``'s cell, or None outside the grid (pure Python)."""
        i, j = (q[0] - self.x0) * self.inv, (q[1] - self.y0) * self.inv
        n = self.n
        if 0.0 <= i < n and 0.0 <= j < n:
            return self.cells[int(i) * n + int(j)]
        return None

    def inside(self, Q: FloatArray) -> Any:
        """Which rows of ``Q`` ``(m, 2)`` fall in a cell (the test of :meth:`cell`)."""
        i, j = (Q[:, 0] - self.x0) * self.inv, (Q[:, 1] - self.y0) * self.inv
        return (i >= 0.0) & (i < self.n) & (j >= 0.0) & (j < self.n)

    def pairs(self, Q: FloatArray) -> tuple[IntArray, IntArray]:
        """``(row, piece)`` for every piece listed in the cell of each row of ``Q`` (all
        :meth:`inside`), rows ascending: the cells of :meth:`cell`, gathered on arrays."""
        i = ((Q[:, 0] - self.x0) * self.inv).astype(np.intp)  # truncation: the floor here
        j = ((Q[:, 1] - self.y0) * self.inv).astype(np.intp)
        cell = i * self.n + j
        first = self.starts[cell]
        count = self.starts[cell + 1] - first
        rows = np.repeat(np.arange(Q.shape[0]), count)
        # position in `pieces`: the cell's first, plus the rank within the row's run
        shift = first - (np.cumsum(count) - count)
        pos = np.arange(rows.size) + np.repeat(shift, count)
        return rows, self.pieces[pos]
