"""Many path followers as arrays: :class:`FollowerBatch`, the batch path over followers.

Each row is one follower on one of the batch's paths, with its own ``speed`` (path units
per second), ``start`` distance, ``mode`` (``"once"``, ``"loop"`` or ``"pingpong"``),
``lateral_offset`` and ``angle_offset``. Rows are added and removed between frames (ids come
from a counter and are never reused; the id column, increasing, is the index, so it is as
big as the storage: bounded by the most rows held at once; storage grows by doubling, so
adding is amortised O(1)), and :meth:`~FollowerBatch.update` advances them all with
whole-array numpy: no Python loop over rows.

The model is :class:`~tweenlib.follow.PathFollower`'s (see :mod:`tweenlib.follow`). A row
added at clock time ``t₀`` with speed ``v`` on a path of length ``L`` has the phase

    φ(τ) = φ₀ + σ·(τ − t₀)/T        φ₀ = start/L,  σ = sign(v),  T = L/|v|  (∞ at v = 0)

counted in legs; leg ``k = ⌊φ⌋`` and ``f = φ − k`` give the distance ``d = L·f`` in "loop",
``L·(1 − f)`` on the odd (return) legs of "pingpong", and ``L·min(φ, 1)`` in "once" (exactly
``L``, and so the path's exact end point, from ``τ ≥ t₀ + (1 − φ₀)·T`` on). The clock ``τ``
is the Neumaier-compensated sum of the ``dt`` given to :meth:`update`, so any split of a time
span into frames gives the same values (to ~1e-15 relative) as one update of the span. The
point is the path's at parameter ``t(d)``, moved ``lateral_offset`` along the normal
``(ty, −tx)`` of the forward unit tangent (to the left of the path's direction on a y-down
screen); the angle, in degrees for ``pygame.transform.rotate``, is
``−degrees(atan2(dy, dx)) + angle_offset`` of the tangent in the direction of travel, with
PathFollower's chord fallback where the path's speed is dust.

``inversion`` picks how ``t(d)`` is found: ``"exact"`` uses the path's own ``t_at_distance``
(the values equal PathFollower's to ~1e-12), ``"table"`` a cubic Hermite table of ``t(s)``
built once per path and checked to ``tol`` × the path length in position (see
:mod:`tweenlib.batch._arc_lookup`), about 2× faster a frame; use it in games. Measured in
``bench/bench_batch_follow.py``: 10,000 followers on a 50-point centripetal Catmull-Rom take
~0.8 ms a frame with the table (error 2.5e-10 of the length), ~1.4 ms with the angles too.
Angles are computed on the first read after an update (``atan2`` is the slowest step), and
rows added between frames are placed on the next read or update. After each update,
``finished`` holds the ids of the "once" rows that reached their end in it, ``looped``
those whose next lap or leg began (as ``TweenBatch``'s: :mod:`tweenlib.batch._driven`'s
loop rule), and ``markers_passed`` every pass of a
marker (``markers={name: Marker}``, as ``PathFollower``'s, on every path of the batch), so a
game reacts without per-row callbacks.

An update costs the same whatever its ``dt``: the phase of a loop or pingpong row is taken
with ``fmod`` (exact), never by walking legs, and ``looped`` names a row at most once per
update, with ``loop_counts`` capped at :data:`~tweenlib.tween.MAX_REPEATS_PER_UPDATE` (as
the tween engine caps ``on_repeat``). Inputs are real numbers only (bools, complex,
datetimes, strings and objects raise ``TypeError``); the clock stops at half the largest
float (a ``dt`` past it raises), and ``tol`` of a table has a floor float64 can resolve
(:func:`~tweenlib.batch._arc_lookup.min_tol`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from tweenlib.batch import _inputs as check
from tweenlib.batch._follower_checks import ONCE, check_rows, check_single, path_index
from tweenlib.batch._follower_motion import PINGPONG, FollowerMotion, legs_of
from tweenlib.batch._inputs import COLUMNS
from tweenlib.batch._marker_passes import MarkerPasses
from tweenlib.follow.core import headings
from tweenlib.follow.phase import phase_at_fraction_rows, remaining_rows
from tweenlib.typing import FloatArray

__all__ = ["COLUMNS", "FollowerBatch"]

IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]

#: The columns that need the rows added since the last update placed before they are read.
_PLACED = frozenset({"pos", "ang", "dist", "t", "head"})


class FollowerBatch(FollowerMotion):
    """N followers on one path (or a few), advanced together as arrays.

    ``paths``: one path or a sequence of paths (any :class:`~tweenlib.follow.FollowPath`
    whose methods take arrays; all of one dimension). ``inversion``: ``"exact"`` or
    ``"table"`` (module docstring); ``tol``: the table's position error bound relative to
    each path's length. ``markers``: ``{name: Marker}`` (:class:`~tweenlib.follow.Marker`),
    reported in :attr:`markers_passed`. ``positions`` is ``(N, dim)``, ``angles`` ``(N,)``
    (2-D paths), both in row order (the order of ``ids``: rows keep their order when others
    are removed).
    Stand-alone, call :meth:`update` each frame; added to a ``Tweener``, it is driven instead
    (:class:`~tweenlib.batch.Driven`; ids and driving as :mod:`tweenlib.batch._driven`).

    >>> from tweenlib.curves import LinearBezier
    >>> batch = FollowerBatch(LinearBezier((0, 0), (8, 0)))
    >>> ids = batch.add_many([1.0, 4.0, -2.0], mode=["once", "once", "loop"], start=[0, 0, 4])
    >>> batch.update(1.0)
    >>> batch.positions[:, 0].tolist(), batch.angles.tolist()
    ([1.0, 4.0, 2.0], [0.0, 0.0, 180.0])
    >>> batch.update(2.0)
    >>> batch.positions[:, 0].tolist(), batch.finished.tolist(), batch.looped.tolist()
    ([3.0, 8.0, 6.0], [1], [2])
    """

    # -- adding and removing ----------------------------------------------------------------

    def add(
        self,
        speed: float,
        *,
        start: float = 0.0,
        mode: str = "once",
        lateral_offset: float = 0.0,
        angle_offset: float = 0.0,
        path: int = 0,
    ) -> int:
        """Add one follower; return its id (arguments as :meth:`add_many`'s, one value each).

        Checked in plain Python and staged (a few µs, no numpy call): staged rows are stored
        together, in order, by the next call that reads or changes the batch.
        """
        self._refuse_if_killed("add")
        given = (speed, start, mode, lateral_offset, angle_offset, path)
        return self._store.stage(check_single(given, self._lengths, self._dim))

    def add_many(
        self,
        speed: npt.ArrayLike,
        *,
        start: npt.ArrayLike = 0.0,
        mode: str | Sequence[str] = "once",
        lateral_offset: npt.ArrayLike = 0.0,
        angle_offset: npt.ArrayLike = 0.0,
        path: npt.ArrayLike = 0,
    ) -> IntArray:
        """Add ``m`` followers; return their ``(m,)`` ids.

        Each argument is one value for every row or an ``(m,)`` sequence: ``speed`` (path
        units per second, >= 0 in "once"; 0 stands still), ``start`` (distance in
        [0, length of the row's path]), ``mode`` (a name of :data:`~tweenlib.follow.MODES`),
        ``lateral_offset``, ``angle_offset`` (degrees), ``path`` (an index into the batch's
        paths). ``speed`` may instead be an ``(m, w)`` array of rows whose ``w`` (1 to 4)
        columns are the first ``w`` of :data:`COLUMNS`; they replace those keywords. A bad
        value raises ``ValueError`` naming its row and column, and nothing is added.
        """
        self._refuse_if_killed("add_many")
        self._apply_staged()  # ids stay in the order of the calls
        cols = check.columns(speed, start, lateral_offset, angle_offset)
        m = check.row_count({**cols, "mode": mode, "path": path})
        num = {name: np.broadcast_to(val, (m,)) for name, val in cols.items()}
        for name, val in num.items():
            check.check_finite(name, val)
        modes = check.mode_codes(mode, m)
        pidx = path_index(path, m, len(self._paths))
        check_rows(num, modes, pidx, self._lengths, self._dim)
        ids = self._store.reserve(m)
        self._write(num, modes, pidx, ids)  # placed on the next read or update (_flush)
        return ids

    def remove(self, ids: npt.ArrayLike) -> None:
        """Remove the rows with these ids (the others keep their order). An id that is not
        a row raises ``ValueError`` naming it, and nothing is removed."""
        self._apply_staged()
        self._store.remove(self._rows_of(ids, distinct=True))  # (compacted at once)

    def set_speed(self, ids: npt.ArrayLike, speed: npt.ArrayLike) -> None:
        """Change the speed of rows from now on (a number or one per id); each phase is
        rebased at the current point, as ``PathFollower.speed = v`` does."""
        self._apply_staged()
        slots = self._rows_of(ids, distinct=True)
        sp = check.per_id("speed", speed, slots.size)
        check.check_finite("speed", sp)
        c = self._cols
        neg = (sp < 0.0) & (c["mode"][slots] == ONCE)
        if neg.any():
            j = int(np.argmax(neg))
            raise ValueError(
                f"row {int(slots[j])}, column 'speed': must be >= 0 in 'once' mode, "
                f"got {float(sp[j])!r}"
            )
        phi, legs = c["phi"][slots], legs_of(c["mode"][slots])
        # rebased at the current phase, less whole periods (loop, pingpong): phases stay small
        reduced = np.where(legs > 0.0, phi - legs * np.floor(phi / np.maximum(legs, 1.0)), phi)
        c["phi0"][slots] = c["phi"][slots] = reduced
        c["t0"][slots] = self._clock.now
        self._set_timing(slots, sp)

    def seek_distance(self, ids: npt.ArrayLike, distance: npt.ArrayLike) -> None:
        """Move rows to ``distance`` along their paths (a number or one per id, in
        [0, length]) on their current leg, keeping speed and direction, as
        ``PathFollower.seek_distance``: the next update moves on from there, and nothing is
        reported for the jump (no ``finished``, ``looped`` or marker pass).
        """
        self._apply_staged()
        slots = self._rows_of(ids, distinct=True)
        d = check.per_id("distance", distance, slots.size)
        check.check_finite("distance", d)
        c = self._cols
        length = c["length"][slots]
        bad = (d < 0.0) | (d > length)
        if bad.any():
            j = int(np.argmax(bad))
            raise ValueError(
                f"distance of id {int(c['id'][slots[j]])} must be in [0, length "
                f"{float(length[j])!r}], got {float(d[j])!r}"
            )
        self._flush()  # (rows added since the last update get their place first)
        mode = c["mode"][slots]
        once, legs = mode == ONCE, legs_of(mode)
        frac = np.where(d == length, 1.0, d / length)
        phi = phase_at_fraction_rows(c["phi"][slots], frac, once, mode == PINGPONG)
        # rebased less whole periods (loop, pingpong), as set_speed: phases stay small
        phi = np.where(legs > 0.0, phi - legs * np.floor(phi / np.maximum(legs, 1.0)), phi)
        c["phi0"][slots] = c["phi"][slots] = phi
        c["t0"][slots] = self._clock.now
        self._set_timing(slots, c["speed"][slots])
        c["done"][slots] = once & (phi >= 1.0) & (c["leg"][slots] != np.inf)
        c["owed"][slots] = False  # (a jump begins no leg: nothing is reported for it)
        near = self._near
        self._place(slots)
        self._near = near  # (the kept phases of the other rows are as they were)

    def set_progress(self, ids: npt.ArrayLike, progress: npt.ArrayLike) -> None:
        """:meth:`seek_distance` to ``progress · length`` (a number or one per id, in
        [0, 1])."""
        self._apply_staged()
        slots = self._rows_of(ids, distinct=True)
        p = check.per_id("progress", progress, slots.size)
        check.check_finite("progress", p)
        if ((p < 0.0) | (p > 1.0)).any():
            j = int(np.argmax((p < 0.0) | (p > 1.0)))
            raise ValueError(f"progress must be in [0, 1], got {float(p[j])!r}")
        length = self._cols["length"][slots]
        self.seek_distance(ids, np.where(p == 1.0, length, p * length))

    # -- state ------------------------------------------------------------------------------

    def __len__(self) -> int:
        return self._store.n + len(self._store.staged)

    @property
    def count(self) -> int:
        """Number of rows."""
        return len(self)

    @property
    def capacity(self) -> int:
        """Rows the batch holds before it grows (it doubles)."""
        self._apply_staged()
        return self._store.capacity

    @property
    def id_index_size(self) -> int:
        """Entries of the id index: the ids are a column of the rows, increasing, searched
        by bisection, so it is the capacity (bounded by the most rows held at once)."""
        self._apply_staged()
        return self._store.id_index_size

    def _view(self, name: str) -> Any:
        """A read-only view of the live rows of one column (placed first if it needs it)."""
        if name in _PLACED:
            self._flush()
        else:
            self._apply_staged()
        out = self._cols[name][: self._store.n]
        out.flags.writeable = False  # a view: read it, do not write it
        return out

    @property
    def ids(self) -> IntArray:
        """``(N,)`` row ids, increasing, in row order."""
        out: IntArray = self._view("id")
        return out

    @property
    def positions(self) -> FloatArray:
        """``(N, dim)`` points (beside the path with ``lateral_offset``), a read-only view."""
        out: FloatArray = self._view("pos")
        return out

    @property
    def angles(self) -> FloatArray:
        """``(N,)`` headings in degrees (``PathFollower.angle`` of each row; 2-D paths)."""
        if self._dim != 2:
            raise ValueError(f"angles need a 2-D path, got dim={self._dim}")
        self._flush()
        if not self._ang_ok:  # computed on the first read after an update (atan2 is slow)
            if not self._tan_ok:
                self._all_tangents()
            c, n = self._cols, self._store.n
            h = c["head"][:n]
            c["ang"][:n] = headings(h * c["tx"][:n], h * c["ty"][:n]) + c["aoff"][:n]
            self._ang_ok = True
        out: FloatArray = self._view("ang")
        return out

    @property
    def distances(self) -> FloatArray:
        """``(N,)`` arc lengths from each row's path start, in [0, length]."""
        out: FloatArray = self._view("dist")
        return out

    @property
    def progress(self) -> FloatArray:
        """``(N,)`` ``distances / length``: 0 at each row's path start, 1 at its end (set
        with :meth:`set_progress`)."""
        self._flush()
        n = self._store.n
        out: FloatArray = self._cols["dist"][:n] / self._cols["length"][:n]
        return out

    @property
    def remaining(self) -> FloatArray:
        """``(N,)`` path units to the end of each row's current leg in its direction of
        travel (``PathFollower.remaining``)."""
        self._flush()
        c, n = self._cols, self._store.n
        return remaining_rows(c["dist"][:n], c["length"][:n], c["head"][:n])

    @property
    def spline_t(self) -> FloatArray:
        """``(N,)`` each row's path parameter (``t_at_distance`` of its distance, or the
        table's with ``inversion="table"``)."""
        out: FloatArray = self._view("t")
        return out

    @property
    def marker_names(self) -> tuple[str, ...]:
        """The markers' names, in the order given (``markers_passed.markers`` indexes it)."""
        return tuple(self._marker_names.tolist())

    @property
    def markers_passed(self) -> MarkerPasses:
        """The marker passes of the last update (``ids``, ``markers``, ``names``, ``times``
        arrays), ordered by time, then id, then marker: each pass of a marker in either
        direction is reported once, for any frame split (``PathFollower.on_marker``'s
        rules)."""
        return self._passes

    @property
    def speeds(self) -> FloatArray:
        """``(N,)`` speeds (change them with :meth:`set_speed`)."""
        out: FloatArray = self._view("speed")
        return out

    @property
    def done(self) -> BoolArray:
        """``(N,)`` bool: "once" rows whose end time an update reached (``PathFollower.done``:
        a row at speed 0 is never done, even standing on the end)."""
        out: BoolArray = self._view("done")
        return out

    @property
    def finished(self) -> IntArray:
        """Ids of the rows that reached their end in the last update."""
        return self._finished

    @property
    def looped(self) -> IntArray:
        """Ids of the rows whose next lap or leg began in the last update: the update that
        moves a row past a lap end or a pingpong turn (one ending exactly on it does not
        name the row, the next that moves it on does: the batches' one loop rule,
        :mod:`tweenlib.batch._driven`, where ``PathFollower.on_loop`` fires on arrival)."""
        return self._looped

    @property
    def loop_counts(self) -> IntArray:
        """How many laps or legs each row of ``looped`` began in the last update."""
        return self._loop_counts

    @property
    def path_index(self) -> npt.NDArray[np.intp]:
        """``(N,)`` the path of each row (an index into ``paths``)."""
        out: npt.NDArray[np.intp] = self._view("path")
        return out

    @property
    def paths(self) -> tuple[Any, ...]:
        """The paths (a row's ``path`` column indexes this)."""
        return self._paths

    @property
    def time(self) -> float:
        """Seconds advanced since the batch was made (the sum of every ``dt``)."""
        return self._clock.now

    @property
    def inversion(self) -> str:
        """``"exact"`` or ``"table"``."""
        return self._inversion

    @property
    def table_error(self) -> tuple[float, ...]:
        """Per path, the largest mid-cell position error of its table found while building
        it, relative to the path's length (0.0 with ``inversion="exact"``)."""
        return tuple(lk.error for lk in self._lookups)

    @property
    def table_cells(self) -> tuple[int, ...]:
        """Per path, the number of cells of its arc-length table (0 with ``"exact"``)."""
        return tuple(lk.cells for lk in self._lookups)

    def __repr__(self) -> str:
        return (
            f"FollowerBatch({len(self)} rows, {len(self._paths)} path(s), "
            f"inversion={self._inversion!r})"
        )
