"""A grid of candidate pieces for closest-point queries on a 2-D curve (internal).

Used by :class:`tweenlib.curves._closest.ClosestIndex`, whose docstring states the bounds.
Cells cover the curve's box widened by half its size each way; each lists the pieces that
can hold the nearest point of any query in it (a distance-field pruning): with the cell as
a box, ``U`` = the least over curve points ``p`` (the pieces' centres and ends) of the
farthest distance from the cell to ``p`` bounds every query's distance to the curve from
above, and a piece whose circle (centre, radius) is farther than ``U`` from the whole cell
cannot hold it. The pass over every cell and piece is made on a coarse grid of at most
``GRID`` cells a side; each cell is then cut into ``REFINE × REFINE`` cells that test only
its pieces (``LEVELS`` times over, while a level tests at most ``REFINE_WORK`` pairs), with
``U`` from those pieces' points and a second lower bound from their capsules. Half-sides
and the comparison carry slack for the rounding of the cell centres and of the cell a
query is sent to. The lists are kept twice: as Python lists of ``(lower bound, piece)``
for the scalar path (the bound over the whole cell, nearest first), and as flat arrays
(``starts``, ``pieces``: cell ``c`` lists ``pieces[starts[c]:starts[c + 1]]``, in the same
order) from which the batch path gathers its pairs.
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
GRID = 48
GRID_WORK = 4_000_000
#: Cell × piece pairs tested at once in the build (bounds its temporaries).
CHUNK = 1 << 17
#: Each coarse cell is cut into REFINE × REFINE cells that test only its pieces, LEVELS
#: times over (measured: 48 cells a side, then twice by 2, builds in a third of the time
#: of once by 4, with the same lists).
REFINE = 2
LEVELS = 2
#: Fine (cell, piece) pairs a refinement tests at most (else the grid stays coarser).
REFINE_WORK = 600_000
EPS = float(np.finfo(float).eps)

IntArray = npt.NDArray[np.intp]


class PieceGrid:
    """The cells of one 2-D curve (module docstring), built once with numpy."""

    __slots__ = ("cells", "inv", "n", "pieces", "starts", "x0", "y0")

    def __init__(
        self,
        centres: FloatArray,
        radii: FloatArray,
        caps: tuple[FloatArray, FloatArray, FloatArray, FloatArray],
    ) -> None:
        """From the pieces' centres and radii, their capsules ``caps`` (``(start, chord,
        1/|chord|², fat)``, :class:`~._closest_pieces.Pieces`; centres and first points are
        the curve points of the upper bounds)."""
        ends = centres + caps[0]
        samples = np.concatenate([centres, ends])
        C, R = centres, radii
        lo, hi = (C - R[:, None]).min(axis=0), (C + R[:, None]).max(axis=0)
        size = float((hi - lo).max()) or 1.0
        n = int(min(GRID, max(4, math.sqrt(GRID_WORK / C.shape[0]))))
        width = 2.0 * size / n
        origin = 0.5 * (lo + hi) - size
        ticks = origin[None, :] + width * (np.arange(n)[:, None] + 0.5)
        X = np.stack(np.meshgrid(ticks[:, 0], ticks[:, 1], indexing="ij"), axis=-1)
        X = X.reshape(-1, 2)
        # half the cell's side, widened for the rounding of the centres and of the cell
        # a query is sent to (relative to the coordinates' size)
        scale = float(np.abs(origin).max()) + 2.0 * size
        half = 0.5 * width * (1.0 + 1e-9) + 8.0 * EPS * scale
        slack = 1e-9 * width + 8.0 * EPS * scale
        cell_of, piece_of, low_of = [], [], []
        step = max(1, CHUNK // max(C.shape[0], samples.shape[0]))
        for first in range(0, X.shape[0], step):
            Xc = X[first : first + step]
            # the farthest point of the cell from each sample: an upper bound of the
            # distance to the curve for every query in the cell
            ux = np.abs(Xc[:, None, 0] - samples[None, :, 0]) + half
            uy = np.abs(Xc[:, None, 1] - samples[None, :, 1]) + half
            ub = np.sqrt(ux * ux + uy * uy).min(axis=1)
            # the nearest point of the cell to each piece's circle: a lower bound
            lx = np.maximum(np.abs(Xc[:, None, 0] - C[None, :, 0]) - half, 0.0)
            ly = np.maximum(np.abs(Xc[:, None, 1] - C[None, :, 1]) - half, 0.0)
            lb = np.sqrt(lx * lx + ly * ly) - R[None, :]
            c, k = np.nonzero(lb <= (ub * (1.0 + 1e-9) + slack)[:, None])
            cell_of.append(c + first)
            piece_of.append(k)
            low_of.append(lb[c, k])
        cell_ids, piece_ids = np.concatenate(cell_of), np.concatenate(piece_of)
        lows = np.concatenate(low_of)
        # (np.nonzero gives cells ascending, each cell's pieces ascending)
        for _ in range(LEVELS):
            if cell_ids.size * REFINE * REFINE > REFINE_WORK:  # bounded: about 0.1 s
                break
            n, width, cell_ids, piece_ids, lows = _refine(
                (n, width, origin, cell_ids, piece_ids), (C, R, ends), caps, (EPS * scale, REFINE)
            )
        # each cell's pieces nearest lower bound first: the scalar path walks them in this
        # order and stops at the first bound past its best point (no sort a query)
        order = np.lexsort((lows, cell_ids))
        cell_ids, piece_ids, lows = cell_ids[order], piece_ids[order], lows[order]
        starts = np.searchsorted(cell_ids, np.arange(n * n + 1))
        self.pieces: IntArray = np.ascontiguousarray(piece_ids, dtype=np.intp)
        self.starts: IntArray = starts.astype(np.intp)
        listed = list(zip(lows.tolist(), self.pieces.tolist(), strict=True))
        self.cells = [listed[i:j] for i, j in itertools.pairwise(starts.tolist())]
        self.x0, self.y0, self.inv, self.n = float(origin[0]), float(origin[1]), 1.0 / width, n

    def cell(self, q: tuple[float, ...]) -> list[Any] | None:
        """``(lower bound, piece)`` listed for ``q``'s cell, nearest first, or None outside
        the grid (pure Python)."""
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


def _refine(
    grid: tuple[int, float, FloatArray, IntArray, IntArray],
    pieces: tuple[FloatArray, FloatArray, FloatArray],
    caps: tuple[FloatArray, FloatArray, FloatArray, FloatArray],
    rounding: tuple[float, int],
) -> tuple[int, float, IntArray, IntArray, FloatArray]:
    """Each cell of ``grid`` = ``(n, width, origin, cell_ids, piece_ids)`` cut into
    ``r × r`` cells (``rounding`` = ``(eps × the coordinates' size, r)``), each testing
    only its parent's pieces (``(centres, radii, ends)``): the same bounds as the coarse
    pass, the upper one from the parent's pieces' centres and ends, and a second lower one
    from the pieces' capsules ``caps`` (the distance from the cell's centre to the chord,
    less the capsule's ``fat`` and the half-diagonal). Returns the fine grid's
    ``(n, width, cell_ids, piece_ids, lows)``, cells ascending, each cell's pieces
    ascending, ``lows`` each pair's lower bound of the piece's distance from the cell.
    The pairs are taken ``CHUNK / r²`` at a time, whole parent cells (a fine cell's pieces
    are all its parent's), which bounds the temporaries."""
    n, width, origin, cell_ids, piece_ids = grid
    eps, r = rounding
    fine, fw = n * r, width / r
    bounds = (fine, fw, origin, 0.5 * fw * (1.0 + 1e-9) + 8.0 * eps, 1e-9 * fw + 8.0 * eps)
    cuts = np.searchsorted(cell_ids, cell_ids[:: max(1, CHUNK // (r * r))])
    cuts = np.unique(np.r_[cuts, cell_ids.size])
    C, R, E = pieces
    start, chord, inv, fat = caps
    table = np.column_stack([C, E, R, C + start, chord, inv, fat])
    out = [
        _refine_pairs(bounds, table, n, r, cell_ids[i:j], piece_ids[i:j])
        for i, j in itertools.pairwise(cuts.tolist())
    ]
    fid = np.concatenate([o[0] for o in out])
    pk = np.concatenate([o[1] for o in out])
    low = np.concatenate([o[2] for o in out])
    order = np.argsort(fid, kind="stable")  # (each fine cell's pairs are in one chunk)
    return fine, fw, fid[order], pk[order], low[order]


def _refine_pairs(
    bounds: tuple[int, float, FloatArray, float, float],
    table: FloatArray,
    n: int,
    r: int,
    cell_ids: IntArray,
    piece_ids: IntArray,
) -> tuple[IntArray, IntArray, FloatArray]:
    """The fine ``(cell, piece)`` pairs kept from the parent pairs given (whole parent
    cells): :func:`_refine`'s tests, ``bounds`` = ``(fine n, fine width, origin, half
    side, slack)``, ``table`` a row a piece: centre, end, radius, capsule start, chord,
    1/|chord|², fat (one gather a pair); with each kept pair's lower bound."""
    fine, fw, origin, half, slack = bounds
    ci, cj = np.divmod(cell_ids, n)
    di, dj = np.divmod(np.arange(r * r), r)
    fi = (ci[:, None] * r + di[None, :]).ravel()
    fj = (cj[:, None] * r + dj[None, :]).ravel()
    pk = np.repeat(piece_ids, r * r)
    # (a fine cell's pairs come from one parent, its pieces ascending: stable)
    order = np.argsort(fi * fine + fj, kind="stable")
    fi, fj, pk = fi[order], fj[order], pk[order]
    fid = fi * fine + fj
    x = origin[0] + fw * (fi + 0.5)
    y = origin[1] + fw * (fj + 0.5)
    cx, cy, ex, ey, rad, sx, sy, chx, chy, inv, fat = table.take(pk, axis=0).T
    ub = np.full(fid.size, np.inf)
    for px, py in ((cx, cy), (ex, ey)):  # the farthest point of the cell from each sample
        ux, uy = np.abs(x - px) + half, np.abs(y - py) + half
        np.minimum(ub, np.sqrt(ux * ux + uy * uy), out=ub)
    first = np.flatnonzero(np.r_[True, fid[1:] != fid[:-1]])
    ub_cell = np.minimum.reduceat(ub, first)
    ub = np.repeat(ub_cell, np.diff(np.r_[first, fid.size]))
    lx = np.maximum(np.abs(x - cx) - half, 0.0)
    ly = np.maximum(np.abs(y - cy) - half, 0.0)
    low = np.sqrt(lx * lx + ly * ly) - rad
    # and the capsule: within ``fat`` of the chord, a query within the half-diagonal of x
    wx, wy = x - sx, y - sy
    t = np.clip((wx * chx + wy * chy) * inv, 0.0, 1.0)
    wx -= t * chx
    wy -= t * chy
    np.maximum(low, np.sqrt(wx * wx + wy * wy) - fat - half * math.sqrt(2.0), out=low)
    keep = low <= ub * (1.0 + 1e-9) + slack
    return fid[keep], pk[keep], low[keep]
