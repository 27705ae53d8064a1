"""Checking what is given to a :class:`~tweenlib.batch.FollowerBatch`: its paths, and its
rows before any is stored (internal).

The checks of one column are :mod:`tweenlib.batch._inputs`' (shared with ``TweenBatch``);
here are the ones that need the batch's paths: a row's path index, its start within that
path's length, a lateral offset only on 2-D paths, and the single-row form of them that
``add`` runs in plain Python (no numpy call) with ``add_many``'s messages.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from tweenlib.batch import _inputs as check
from tweenlib.batch._arc_lookup import ArcLookup
from tweenlib.batch._inputs import COLUMNS
from tweenlib.follow.core import check_path
from tweenlib.follow.phase import MODES
from tweenlib.typing import FloatArray

__all__ = ["ONCE", "Row", "check_one", "check_rows", "check_single", "lookup", "path_index"]

#: The mode code of "once" (an index into ``MODES``).
ONCE = MODES.index("once")

#: One row checked by ``add``: speed, start, lateral offset, angle offset, mode code, path.
Row = tuple[float, float, float, float, int, int]


def check_single(
    values: tuple[Any, Any, Any, Any, Any, Any], lengths: FloatArray, dim: int
) -> Row:
    """One row's checks with ``add_many``'s messages (row 0), on floats: ``values`` are
    ``(speed, start, mode, lateral_offset, angle_offset, path)``; ``lengths`` the paths'."""
    speed, start, mode, lateral, angle, path = values
    sp, st, lat, ang = (
        check.number(name, value)
        for name, value in zip(COLUMNS, (speed, start, lateral, angle), strict=True)
    )
    if not (isinstance(mode, str) and mode in MODES):
        check.mode_codes([mode], 1)  # raises with the message and the nearest name
    if isinstance(path, bool) or not isinstance(path, (int, np.integer)):
        raise TypeError(f"column 'path' must be integers (path indices), got {path!r}")
    p = int(path)
    if not 0 <= p < lengths.size:
        path_index([p], 1, lengths.size)  # raises naming the row and the paths
    code = MODES.index(mode)
    if sp < 0.0 and code == ONCE:
        raise ValueError(f"row 0, column 'speed': must be >= 0 in 'once' mode, got {sp!r}")
    length = float(lengths[p])
    if not 0.0 <= st <= length:
        raise ValueError(
            f"row 0, column 'start': must be in [0, length {length!r} of path {p}], got {st!r}"
        )
    if lat != 0.0 and dim != 2:
        raise ValueError(
            f"row 0, column 'lateral_offset': needs a 2-D path, got dim={dim} and {lat!r}"
        )
    return sp, st, lat, ang, code, p


def path_index(path: Any, m: int, n_paths: int) -> npt.NDArray[np.intp]:
    """``path`` (one index or one per row) as ``m`` indices into the batch's paths."""
    raw = np.asarray(path)
    if raw.dtype.kind not in "iu":
        raise TypeError(f"column 'path' must be integers (path indices), got {path!r}")
    if raw.ndim > 1:
        raise ValueError(f"column 'path' must be an index or 1-D, got shape {raw.shape}")
    wide = np.broadcast_to(raw, (m,))
    bad = (wide < 0) | (wide >= n_paths)  # (before a cast that could wrap)
    arr: npt.NDArray[np.intp] = np.where(bad, -1, wide).astype(np.intp)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(
            f"row {i}, column 'path': no path {int(wide[i])} (the batch has "
            f"{n_paths}: indices 0 to {n_paths - 1})"
        )
    return arr


def check_rows(
    num: dict[str, FloatArray],
    modes: npt.NDArray[np.int8],
    pidx: npt.NDArray[np.intp],
    lengths: FloatArray,
    dim: int,
) -> None:
    """The checks that need more than one column (all before anything is stored)."""
    neg = (num["speed"] < 0.0) & (modes == ONCE)
    if neg.any():
        i = int(np.argmax(neg))
        raise ValueError(
            f"row {i}, column 'speed': must be >= 0 in 'once' mode, got {float(num['speed'][i])!r}"
        )
    length = lengths[pidx]
    st = num["start"]
    bad = (st < 0.0) | (st > length)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(
            f"row {i}, column 'start': must be in [0, length {float(length[i])!r} of path "
            f"{int(pidx[i])}], got {float(st[i])!r}"
        )
    side = num["lateral_offset"] != 0.0
    if side.any() and dim != 2:
        i = int(np.argmax(side))
        raise ValueError(
            f"row {i}, column 'lateral_offset': needs a 2-D path, got dim={dim} "
            f"and {float(num['lateral_offset'][i])!r}"
        )


def lookup(i: int, path: Any, inversion: str, tol: float, n: int) -> ArcLookup:
    """Path ``i``'s distance → parameter lookup, its errors naming ``paths[i]`` (of ``n``)."""
    try:
        return ArcLookup(path, inversion, tol)
    except ValueError as exc:
        raise ValueError(f"paths[{i}]: {exc}" if n > 1 else str(exc)) from None


def check_one(i: int, path: Any, n: int) -> tuple[float, int, bool]:
    """Path ``i``'s ``(length, segments, closed)``, its errors naming ``paths[i]``."""
    try:
        return check_path(path)
    except (TypeError, ValueError) as exc:
        where = f"paths[{i}]: " if n > 1 else ""
        raise type(exc)(f"{where}{exc}") from None
