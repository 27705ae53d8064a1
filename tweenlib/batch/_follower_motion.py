"""The motion of a :class:`~tweenlib.batch.FollowerBatch`'s rows: their store, their
timing, where the clock puts them, and what they passed on the way (internal).

:class:`FollowerMotion` holds the batch's paths and its rows in an ordered
:class:`~tweenlib.tween.columns.ColumnStore` (one column a number: the inputs, the timing and
the placed state; rows in the order added), and does the work of a frame: the phase of
every row at the clock (``φ₀ + σ·(τ − t₀)/T``, with an exact remainder far from the
origin), its distance, parameter and point (tangents when a lateral offset needs them,
angles on demand), and the reports of the update (``finished``, ``looped`` and
``loop_counts``, the marker passes). Rows added since the last update (the store's
``[pending, n)`` suffix) are placed on the next read. The public calls and reads are
:class:`~tweenlib.batch.FollowerBatch`'s.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import cast

import numpy as np
import numpy.typing as npt

from tweenlib._validate import positive
from tweenlib.batch import _inputs as check
from tweenlib.batch._arc_lookup import INVERSIONS
from tweenlib.batch._driven import DrivenBatch
from tweenlib.batch._follower_checks import ONCE, check_one, lookup
from tweenlib.batch._marker_passes import NO_PASSES, marker_passes
from tweenlib.follow.core import ZERO_SPEED, unit_tangents
from tweenlib.follow.markers import Marker, MarkerSet, check_markers
from tweenlib.follow.phase import FAR_LEGS, MODES, legs_passed_rows, split_legs
from tweenlib.tween.animation import MAX_REPEATS_PER_UPDATE
from tweenlib.tween.columns import Column, ColumnStore
from tweenlib.typing import CurveLike, FloatArray

__all__ = ["PINGPONG", "FollowerMotion", "legs_of"]

IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]
Rows = slice | npt.NDArray[np.intp]

#: The mode code of "pingpong" (an index into ``MODES``).
PINGPONG = MODES.index("pingpong")
_LEGS_OF_MODE = np.array([{"once": 0.0, "loop": 1.0, "pingpong": 2.0}[m] for m in MODES])
_FLOATS = (
    *("speed", "sign", "leg", "phi0", "t0", "end_t", "length", "lat", "aoff"),  # the inputs
    *("phi", "dist", "t", "head", "tx", "ty", "ang"),  # the state: phase, distance, ...
)
_EMPTY = np.zeros(0, dtype=np.int64)


def _columns(dim: int) -> dict[str, Column]:
    """The store's columns (besides ``"id"``): floats, the path index, the mode code, the
    done flag, the leg end owed to ``looped`` (:meth:`FollowerMotion._report`) and the
    ``(dim,)`` point of each row."""
    cols = {name: Column(np.float64) for name in _FLOATS}
    cols.update(path=Column(np.intp), mode=Column(np.int8), done=Column(np.bool_),
                owed=Column(np.bool_), pos=Column(np.float64, after=(dim,)))  # fmt: skip
    return cols


def legs_of(mode: npt.NDArray[np.int8]) -> FloatArray:
    """Legs a period: 1 in "loop", 2 in "pingpong" (there and back), 0 in "once"."""
    out: FloatArray = _LEGS_OF_MODE.take(mode)  # (take: np.choose costs ~10x more here)
    return out


class FollowerMotion(DrivenBatch):
    """The paths, the rows and their per-frame work (see the module docstring); the public
    batch is :class:`~tweenlib.batch.FollowerBatch`."""

    def __init__(
        self,
        paths: CurveLike | Sequence[CurveLike],
        *,
        inversion: str = "exact",
        tol: float = 1e-9,
        capacity: int = 64,
        markers: Mapping[str, Marker] | None = None,
    ) -> None:
        # One path is told from a sequence of paths by its length (as CurveLike has).
        plist: list[CurveLike] = (
            [cast("CurveLike", paths)] if hasattr(paths, "length") else list(paths)
        )
        if not plist:
            raise ValueError(f"paths must hold at least one path, got {paths!r}")
        infos = [check_one(i, p, len(plist)) for i, p in enumerate(plist)]
        self._inversion = check.choice_of("inversion", inversion, INVERSIONS)
        tol = positive("tol", tol)
        dims = [
            len(np.asarray(p.evaluate(np.zeros(1)), dtype=np.float64).reshape(-1)) for p in plist
        ]
        if len(set(dims)) > 1:
            raise ValueError(f"paths must all have one dimension, got dims {dims}")
        self._paths = tuple(plist)
        self._lookups = tuple(lookup(i, p, self._inversion, tol, len(plist))
                              for i, p in enumerate(plist))  # fmt: skip
        self._lengths = np.array([info[0] for info in infos])
        self._closed = tuple(info[2] for info in infos)
        self._dim = dims[0]
        self._init_markers(markers, infos)
        self._ends: list[tuple[FloatArray, FloatArray]] = []
        if self._dim == 2:
            for path, inverse, (length, _n, closed) in zip(
                plist, self._lookups, infos, strict=True
            ):
                d = np.array([0.0, length])
                self._ends.append(unit_tangents(path, inverse(d), d, length, closed))
        self._store = ColumnStore(_columns(self._dim), check.capacity_of(capacity))
        self._cols = self._store.blocks  # (the same dict for the batch's life)
        self._clock = self._store.clock  # τ, Neumaier-compensated
        self._finished: IntArray = _EMPTY
        self._looped: IntArray = _EMPTY
        self._loop_counts: IntArray = _EMPTY
        self._passes = NO_PASSES
        self._since = 0.0  # the clock at the start of the last update
        self._tan_ok = self._ang_ok = True  # (no rows yet)
        self._near = True  # the phases kept are not reduced to a period (see _place)
        self._owing = False  # some row may owe a leg end to looped (see _report)

    def _init_markers(
        self, markers: Mapping[str, Marker] | None, infos: list[tuple[float, int, bool]]
    ) -> None:
        """Each marker's distance fraction on each path: ``(paths, markers)``."""
        given = check_markers(markers)
        sets = []
        for i, (length, _n, closed) in enumerate(infos):
            try:
                sets.append(MarkerSet(given, length, closed))
            except ValueError as exc:
                raise ValueError(f"paths[{i}]: {exc}" if len(infos) > 1 else str(exc)) from None
        self._marker_names = np.array(list(given), dtype=str)
        self._marker_fractions = np.array(
            [ms.fractions(info[0]) for ms, info in zip(sets, infos, strict=True)]
        ).reshape(len(infos), len(given))
        self._closed_paths = np.array([info[2] for info in infos])

    # -- storing rows -----------------------------------------------------------------------

    def _apply_staged(self) -> None:
        """Store the rows staged by :meth:`add` (checked already), in one go."""
        if not self._store.staged:
            return
        rows, ids = self._store.take_staged()
        sp, st, lat, ang, modes, paths = (np.array(col) for col in zip(*rows, strict=True))
        num = {"speed": sp, "start": st, "lateral_offset": lat, "angle_offset": ang}
        self._write(num, modes.astype(np.int8), paths.astype(np.intp), ids)

    def _write(
        self,
        num: dict[str, FloatArray],
        modes: npt.NDArray[np.int8],
        pidx: npt.NDArray[np.intp],
        ids: IntArray,
    ) -> None:
        """Store checked rows with ``ids`` at the end (the store grows by doubling)."""
        rows = self._store.append(ids)
        c = self._cols
        c["path"][rows], c["mode"][rows], c["done"][rows] = pidx, modes, False
        c["owed"][rows] = False
        c["length"][rows] = self._lengths[pidx]
        c["lat"][rows], c["aoff"][rows] = num["lateral_offset"], num["angle_offset"]
        c["phi0"][rows] = c["phi"][rows] = num["start"] / c["length"][rows]
        c["t0"][rows] = self._clock.now
        c["sign"][rows] = 1.0
        self._set_timing(rows, num["speed"])

    def _set_timing(self, rows: Rows, speed: FloatArray) -> None:
        """Speed, sign (0 keeps the heading), leg time and the "once" end time of rows
        whose ``phi0`` and ``t0`` are set."""
        c = self._cols
        c["speed"][rows] = speed
        c["sign"][rows] = np.where(speed > 0.0, 1.0, np.where(speed < 0.0, -1.0, c["sign"][rows]))
        with np.errstate(divide="ignore"):
            leg = np.where(speed != 0.0, c["length"][rows] / np.abs(speed), np.inf)
        c["leg"][rows] = leg
        timed = (c["mode"][rows] == ONCE) & (leg != np.inf)
        with np.errstate(invalid="ignore"):  # (1 − φ₀)·∞ where not timed: replaced by ∞
            end = c["t0"][rows] + (1.0 - c["phi0"][rows]) * leg
        c["end_t"][rows] = np.where(timed, end, np.inf)

    def _sync(self) -> None:
        self._apply_staged()

    def _find(self, ids: IntArray) -> IntArray:
        """Rows of ``ids``, -1 where not live (the ordered store's id column, increasing in
        row order, searched by bisection)."""
        return self._store.find(ids)

    def _clear_reports(self) -> None:
        self._finished = self._looped = self._loop_counts = _EMPTY
        self._passes = NO_PASSES

    def _advance(self, dt: float) -> None:
        """``update(dt)``: advance every row by ``dt`` seconds (>= 0); ``dt == 0`` changes
        nothing.

        Afterwards ``finished`` and ``looped`` hold the ids of rows that reached their end
        ("once") or passed a lap end or turn ("loop", "pingpong") in this update.
        """
        step = self._store.step_of(dt)
        before = self._clock.now
        self._apply_staged()  # before the clock moves: staged rows start now
        self._clear_reports()
        if step == 0.0:
            return
        self._clock.advance(step)  # τ: the exact Σ dt rounded once, whatever the split
        self._since = before
        self._place(slice(0, self._store.n), since=before)
        self._store.pending = self._store.n

    def _flush(self) -> None:
        """Place the rows added since the last update (their phase is their start's)."""
        self._apply_staged()
        if self._store.pending < self._store.n:
            self._place(slice(self._store.pending, self._store.n))
            self._store.pending = self._store.n

    def _place(self, rows: Rows, *, since: float | None = None) -> None:
        """Phases at the clock, then distances and points of ``rows`` (angles on demand);
        ``since``: the clock of the last update, when this is one (events are found).

        Loop and pingpong rows repeat every period of 1 or 2 legs, so the time into the
        current period is ``fmod(τ − t₀, period)``, exact however long the clock has run
        (no ``(τ − t₀)/T`` of a huge count rounded away), and the phase kept is
        ``φ₀ + σ·fmod(…)/T``, within a period or two of 0."""
        c = self._cols
        now = self._clock.now
        mode = c["mode"][rows]
        once = mode == ONCE
        legs, leg = legs_of(mode), c["leg"][rows]
        elapsed = now - c["t0"][rows]
        with np.errstate(over="ignore", invalid="ignore"):
            legs_in = elapsed / leg
            near = bool((np.abs(legs_in) < FAR_LEGS).all())
            if near:  # the common case: no remainder needed (as a PathFollower's rule:
                span_legs = legs_in  # exact below 2**20 legs)
            else:  # 2·leg = inf: fmod(x, inf) = x, still exact
                period = np.where(once, 1.0, legs) * leg
                span_legs = np.where(once, elapsed, np.fmod(elapsed, period)) / leg
        phi = c["phi0"][rows] + c["sign"][rows] * span_legs
        ended = now >= c["end_t"][rows]  # "once" rows past their end time (never at speed 0)
        phi = np.where(ended, 1.0, np.where(once, np.minimum(phi, 1.0), phi))
        f, back = split_legs(phi, mode == PINGPONG)  # back: odd legs of a pingpong
        f = np.where(once, phi, f)
        d = f * c["length"][rows]
        if since is not None:
            self._events(rows, phi, once, ended, (now - since) / leg, near and self._near)
        self._near = near
        c["phi"][rows], c["dist"][rows] = phi, d
        c["head"][rows] = np.where(back, -c["sign"][rows], c["sign"][rows])
        if len(self._paths) == 1:
            tangents = self._place_on(0, rows)
        else:
            base = np.arange(rows.start, rows.stop) if isinstance(rows, slice) else rows
            pidx = c["path"][rows]
            tangents = True
            for p in range(len(self._paths)):
                sel = base[pidx == p]
                if sel.size:
                    tangents &= self._place_on(p, sel)
        self._tan_ok = tangents and (since is not None or self._tan_ok)
        self._ang_ok = False

    def _place_on(self, p: int, rows: Rows) -> bool:
        """Parameters and points of ``rows`` (all on path ``p``); True if the tangents were
        computed too (they are when a row has a lateral offset, which needs them)."""
        c, path = self._cols, self._paths[p]
        d = c["dist"][rows]
        if d.size == 0:
            return True
        t = self._lookups[p](d)
        c["t"][rows] = t
        pts = np.asarray(path.evaluate(t), dtype=np.float64).reshape(d.size, self._dim)
        lat = c["lat"][rows]
        side = self._dim == 2 and bool(lat.any())
        if side:
            tx, ty = self._tangents(p, t, d)
            c["tx"][rows], c["ty"][rows] = tx, ty
            pts[:, 0] += lat * ty
            pts[:, 1] -= lat * tx
        c["pos"][rows] = pts
        return side

    def _all_tangents(self) -> None:
        """Tangents of every row from its stored parameter and distance."""
        c, n = self._cols, self._store.n
        for p in range(len(self._paths)):
            rows: Rows = (
                slice(0, n) if len(self._paths) == 1 else np.flatnonzero(c["path"][:n] == p)
            )
            c["tx"][rows], c["ty"][rows] = self._tangents(p, c["t"][rows], c["dist"][rows])
        self._tan_ok = True

    def _tangents(self, p: int, t: FloatArray, d: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Forward unit tangents, as :func:`~tweenlib.follow.core.unit_tangents` (v/|v|, the
        chord where |v| is dust), but a stop at the path's start or end comes from a cache:
        a row parked there would cost two exact inversions a frame."""
        path, length, closed = self._paths[p], float(self._lengths[p]), self._closed[p]
        if d.size == 0:
            return np.zeros(0), np.zeros(0)
        v = np.asarray(path.velocity(t), dtype=np.float64).reshape(d.size, -1)
        vx, vy = v[:, 0], v[:, 1]
        norm = np.sqrt(vx * vx + vy * vy)  # (np.hypot is 4× slower here; no overflow in play)
        small = norm <= ZERO_SPEED * length
        if not small.any():
            return vx / norm, vy / norm
        tx, ty = vx / np.where(small, 1.0, norm), vy / np.where(small, 1.0, norm)
        idx = np.flatnonzero(small)
        ds = d[idx]
        (x0, x1), (y0, y1) = self._ends[p]
        tx[idx] = np.where(ds == 0.0, x0, x1)
        ty[idx] = np.where(ds == 0.0, y0, y1)
        inner = idx[(ds != 0.0) & (ds != length)]
        if inner.size:  # a stop inside the path: the chord, as PathFollower
            tx[inner], ty[inner] = unit_tangents(path, t[inner], d[inner], length, closed)
        return tx, ty

    def _events(
        self,
        rows: Rows,
        phi: FloatArray,
        once: BoolArray,
        ended: BoolArray,
        moved: FloatArray,
        plain: bool,
    ) -> None:
        """Ids that finished (reached their end time in "once": a row standing still at
        the end is not done, as a PathFollower at speed 0 never completes) or passed a leg
        end, from the kept phase ``old`` (at the last update) to ``phi``.

        ``phi`` is reduced to a period (see :meth:`_place`), so the legs crossed are counted
        on the unreduced phase ``phi + j·period``, ``j`` the whole periods between it and
        ``old + σ·moved`` (``moved``: the legs this update covers). Counts telescope from
        update to update, so a leg end is counted once whatever the rounding near it.
        ``plain``: neither phase was reduced (the common case): the legs crossed are the
        difference of their floors."""
        c = self._cols
        old = c["phi"][rows]
        fin = ended & ~c["done"][rows]
        c["done"][rows] |= fin
        if plain:
            laps = np.where(once, 0.0, legs_passed_rows(old, phi))
            self._report(rows, fin, laps, phi, moved)
            self._find_passes(rows, old, phi, c["sign"][rows] * moved)
            return
        legs = np.maximum(legs_of(c["mode"][rows]), 1.0)
        with np.errstate(over="ignore", invalid="ignore"):  # huge moves: counted as many
            ahead = old + c["sign"][rows] * moved
            whole = np.rint((ahead - phi) / legs) * legs
            up = (np.floor(phi) + whole) - np.floor(old)
            down = np.ceil(old) - (np.ceil(phi) + whole)
            laps = np.where(once, 0.0, np.where(ahead > old, up, down))
            vast = ~(np.abs(moved) < 2.0**50)  # j past exact integers: "very many" legs
            laps = np.where(vast & ~once & (moved != 0.0), np.inf, laps)
            unreduced = np.where(once, phi, phi + whole)
            unreduced = np.where(np.isfinite(unreduced), unreduced, ahead)
        self._report(rows, fin, laps, phi, moved)
        self._find_passes(rows, old, unreduced, ahead - old)

    def _report(
        self, rows: Rows, fin: BoolArray, laps: FloatArray, phi: FloatArray, moved: FloatArray
    ) -> None:
        """``finished``, ``looped`` and ``loop_counts`` of this update from ``laps``, the
        leg ends the rows arrived at (:func:`~tweenlib.follow.phase.legs_passed_rows`: on
        arrival, as ``PathFollower.on_loop``; a fresh array, changed here), reported by the
        batches' rule (:mod:`tweenlib.batch._driven`: when the next leg begins): a leg end
        landed on exactly (``phi`` whole) is owed, in the ``owed`` column, to the next
        update that moves the row on (``moved``: the legs this update's step covers).

        Only the rows that arrived somewhere, and those owing (none, most frames), are
        looked at: a frame with neither costs one comparison and one scan of the rows."""
        c = self._cols
        hit = np.flatnonzero(laps > 0.0)
        landed = hit[phi[hit] == np.floor(phi[hit])]
        if landed.size:
            laps[landed] -= 1.0
        if self._owing or landed.size:
            owed = c["owed"][rows]
            if self._owing:
                pay = owed & (moved > 0.0)
                laps += pay
                owed &= ~pay
            owed[landed] = True
            c["owed"][rows] = owed
            self._owing = bool(owed.any())
            hit = np.flatnonzero(laps > 0.0)
        ids = c["id"][rows]
        self._finished, self._looped = ids[fin], ids[hit]
        self._loop_counts = np.minimum(laps[hit], MAX_REPEATS_PER_UPDATE).astype(np.int64)

    def _find_passes(self, rows: Rows, a: FloatArray, b: FloatArray, rate: FloatArray) -> None:
        """The markers rows passed moving their phase from ``a`` to ``b`` (unreduced) in
        this update; ``rate``: the phase change the clock's step makes."""
        if not self._marker_names.size:
            return
        c = self._cols
        mode, pidx = c["mode"][rows], c["path"][rows]
        self._passes = marker_passes(
            c["id"][rows],
            a,
            b,
            rate,
            self._marker_fractions[pidx],
            (mode == ONCE, mode == PINGPONG, self._closed_paths[pidx]),
            self._marker_names,
            (self._since, self._clock.now),
        )
