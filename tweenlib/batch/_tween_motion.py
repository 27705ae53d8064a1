"""The rows of a :class:`~tweenlib.batch.TweenBatch` and the work of a frame: their store,
the loop phase, the ease and the blend, and the update's reports (internal).

:class:`TweenMotion` keeps the rows in a grouped :class:`~tweenlib.tween.columns.ColumnStore`
(one group per easing, and per overflow-safe form: :data:`WIDE`), in two blocks: the
per-frame fields, column-major (one contiguous row of floats per field: a frame streams
through them), and the re-location constants, row-major (a gather of the few rows that
reached a loop end touches a cache line or two a row). A frame is :meth:`~TweenMotion.
_advance`: the phase of every row by two subtractions from its loop origin
(:mod:`tweenlib.batch._phase`), the exact loop and end state re-located only for rows past
their threshold, then one ease call a group by the easing's unchecked kernel into a scratch
buffer blended at once, the wide rows in a form that cannot overflow, and the ends pinned
exact. The reports (``finished``, ``looped``, ``loop_counts``) are sorted by id when first
read. Rows staged by ``add`` are stored here at the next read or update. The public calls
and reads are :class:`~tweenlib.batch.TweenBatch`'s; its argument checks are
:mod:`tweenlib.batch._tween_checks`'.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tweenlib.batch._driven import DrivenBatch
from tweenlib.batch._phase import LOOP_DUST, end_margin, locate, loop_origin, loop_threshold, split
from tweenlib.batch._tween_checks import Checked
from tweenlib.easing import Easing, Steps, kernel, linear
from tweenlib.interpolate import lerp_color_array
from tweenlib.tween.animation import MAX_REPEATS_PER_UPDATE
from tweenlib.tween.columns import Column, ColumnStore, IntArray
from tweenlib.typing import FloatArray

__all__ = ["END", "PH", "START", "STEP", "VALUE", "WIDE", "TweenMotion"]

# Field rows of the column matrix, read per frame (one float per tween each): O (origin:
# time added + delay), PH + PL (the exact time j·c the phase is measured from: j = k, or
# k + 1 on a mirrored loop), INV (1/c; −1/c mirrored; 1 for a zero cycle; ∓1 once done),
# THR (re-locate above this remainder).
O, PH, PL, INV, THR = range(5)
_FIELDS = 5
# Row-major constants, read on re-location only: C, SAFE (c or 1), DUST (LOOP_DUST·c), ACT
# (plays·c), LAST (final loop), YO (yoyo), THR0 (loop_threshold), ACTM (end_margin), CHI +
# CLO (split c); and K, the current loop.
C, SAFE, DUST, ACT, LAST, YO, THR0, ACTM, CHI, CLO, K = range(11)
_CONSTS = 11
# Then ``width`` fields each: VALUE, START (read per frame), STEP (read per frame: end −
# start for numbers, 0 once done; the end colour for colour rows) and END (kept for the end).
VALUE, START, STEP, END = range(4)

_NO_IDS: IntArray = np.zeros(0, dtype=np.int64)
#: Loop counts are exact up to here (finite repeats past 2**53 are not exact floats anyway).
_COUNT_CAP = 2.0**62
_EXACT_K = 2.0**53
_K_STORED = 2.0**1000
_MAX = float(np.finfo(np.float64).max)
#: Rows with an end, or end − start, beyond this magnitude are *wide*: blended in a form
#: that cannot overflow (``_Group.wide``). Below it, ``start + e·step`` stays finite for any
#: ease with |e| < 2**20.
WIDE = _MAX / 2.0**20


class _Rows(ColumnStore):
    """The batch's grouped store: ``cols``, the per-frame fields (column-major, ``(fields,
    capacity)``), and ``consts``, the re-location constants (row-major, ``(capacity,
    _CONSTS)``)."""

    def __init__(self, n_fields: int, capacity: int) -> None:
        blocks = {"cols": Column(np.float64, before=(n_fields,)),
                  "consts": Column(np.float64, after=(_CONSTS,))}  # fmt: skip
        super().__init__(blocks, capacity, grouped=True)

    @property
    def cols(self) -> FloatArray:
        out: FloatArray = self.blocks["cols"]
        return out

    @property
    def consts(self) -> FloatArray:
        out: FloatArray = self.blocks["consts"]
        return out


class _Group:
    """One easing's slice of rows: its unchecked kernel (the batch's ``p`` is in [0, 1]
    already); ``pin`` when the ease misses its exact ends (steps)."""

    __slots__ = ("ease", "is_linear", "kernel", "pin", "views", "wide")

    def __init__(self, ease: Easing, wide: bool) -> None:
        self.ease, self.wide = ease, wide
        self.is_linear = ease is linear
        self.kernel = kernel(ease)
        #: ``((lo, hi), cols, value, step, start)``: the group's blend views, kept while its
        #: slice and the column matrix stay the same (see ``TweenMotion._ease_blend``).
        self.views: tuple[tuple[int, int], FloatArray, FloatArray, FloatArray, FloatArray] | None
        self.views = None
        ends = np.asarray(ease(np.array([0.0, 1.0])))
        self.pin = isinstance(ease, Steps) or not (ends[0] == 0.0 and ends[1] == 1.0)


class TweenMotion(DrivenBatch):
    """The rows and their per-frame work (see the module docstring); the public batch is
    :class:`~tweenlib.batch.TweenBatch`, which checks the arguments first."""

    def __init__(self, width: int, capacity: int, space: str | None, hue: str) -> None:
        """A batch of ``width``-wide values (colours in ``space``, hue by ``hue``), with
        room for ``capacity`` rows: the arguments as checked by ``TweenBatch``."""
        self._width, self._space, self._hue = width, space, hue
        self._rows = _Rows(_FIELDS + 4 * width, capacity)
        self._groups: list[_Group] = []
        self._group_of: dict[Any, int] = {}
        self._clock = self._rows.clock  # (the store's: one object for the batch's life)
        # ids, loops crossed, done, forever (of the rows re-located in the last update)
        self._report: tuple[IntArray, FloatArray, Any, Any] | None = None
        self._reports: tuple[IntArray, IntArray, IntArray] = (_NO_IDS, _NO_IDS, _NO_IDS)
        self._ends: IntArray | None = None  # positions shown at a loop's end (_pin_ends)
        self._buffers(self._rows.capacity)

    def _buffers(self, cap: int) -> None:
        """Work arrays for one frame, sized to the capacity (no allocation per frame)."""
        self._work = np.empty(cap)  # r, then p (in place)
        self._ease_out = np.empty(cap)  # e, written by the easing kernels
        self._flag = np.empty(cap, dtype=bool)

    def _block(self, which: int) -> slice:
        """The ``width`` field rows of VALUE, START, STEP or END."""
        at = _FIELDS + which * self._width
        return slice(at, at + self._width)

    def _reported(self) -> tuple[IntArray, IntArray, IntArray]:
        """The reports of the last update, sorted by id when first asked for (a frame whose
        reports nobody reads does not pay for them)."""
        if self._report is not None:
            ids, crossed, done, forever = self._report
            order = np.argsort(ids)
            ids, crossed, done, forever = ids[order], crossed[order], done[order], forever[order]
            moved = crossed > 0.0
            counts = np.minimum(crossed[moved], _COUNT_CAP)  # (a float past 2**63 → int)
            np.minimum(counts, MAX_REPEATS_PER_UPDATE, out=counts, where=forever[moved])
            self._reports = (ids[done], ids[moved], counts.astype(np.int64))
            self._report = None
        return self._reports

    def _find(self, ids: IntArray) -> IntArray:
        return self._rows.find(ids)

    def _sync(self) -> None:
        """Apply the removals and store the rows staged since the last frame, in one go
        each (single ``add``/``remove`` calls cost no row moves of their own)."""
        store = self._rows
        store.apply_removals()
        if store.staged:
            staged, ids = store.take_staged()
            starts, ends, durs, eases, delays, reps, yoyos = zip(*staged, strict=True)
            self._store((np.array(starts), np.array(ends), np.array(durs), list(eases),
                         np.array(delays), np.array(reps), np.array(yoyos)), ids)  # fmt: skip

    def _insert(self, rows: Checked) -> IntArray:
        """Store rows checked by ``add_many`` after the staged ones; return their ids."""
        self._sync()
        ids = self._rows.reserve(rows[2].size)
        self._store(rows, ids)
        return ids

    def _store(self, rows: Checked, ids: IntArray) -> None:
        """Store checked rows: their per-frame fields and re-location constants."""
        starts, ends, durs, eases, delays, reps, yoyos = rows
        m = durs.size
        cols = np.zeros((_FIELDS + 4 * self._width, m))
        k = np.zeros((_CONSTS, m))  # (transposed below: one row of constants per tween)
        forever = reps == -1.0
        k[C] = durs
        k[SAFE] = np.where(durs > 0.0, durs, 1.0)
        k[DUST] = LOOP_DUST * durs
        k[ACT] = np.where(forever, np.inf, (reps + 1.0) * durs)  # as Animation._active
        k[LAST] = np.where(forever, np.inf, np.maximum(reps, 0.0))
        k[YO] = yoyos
        k[THR0] = loop_threshold(durs)
        k[ACTM] = end_margin(k[ACT])
        k[CHI], k[CLO] = split(durs)
        cols[O] = self._clock.now + delays
        cols[INV] = 1.0 / k[SAFE]
        cols[THR] = np.where(k[LAST] == 0.0, np.minimum(k[THR0], k[ACTM]), k[THR0])
        cols[self._block(VALUE)] = starts.T  # the value before the first update
        cols[self._block(START)] = starts.T
        with np.errstate(over="ignore"):  # inf only in wide rows, which blend from START/END
            cols[self._block(STEP)] = ends.T if self._space is not None else (ends - starts).T
        cols[self._block(END)] = ends.T
        if self._space is None:
            with np.errstate(over="ignore"):  # end − start may overflow: such rows are wide
                span = np.maximum(np.abs(starts), np.abs(ends)).max(axis=1, initial=0.0)
                span = np.maximum(span, np.abs(ends - starts).max(axis=1, initial=0.0))
            wide = (span > WIDE).tolist()
        else:
            wide = [False] * m
        groups = np.array([self._group(e, w) for e, w in zip(eases, wide, strict=True)],
                          dtype=np.int64)  # fmt: skip
        self._rows.insert({"cols": cols, "consts": np.ascontiguousarray(k.T)}, ids, groups)
        if self._rows.capacity > self._flag.size:
            self._buffers(self._rows.capacity)

    def _group(self, ease: Easing, wide: bool) -> int:
        g = self._group_of.get((ease, wide))
        if g is None:
            g = self._rows.add_group()
            self._groups.append(_Group(ease, wide))
            self._group_of[(ease, wide)] = g
        return g

    # ------------------------------------------------------------------ driving
    def _advance(self, dt: float) -> None:
        """``update(dt)``: advance every row by ``dt`` seconds (finite, >= 0) and recompute
        :attr:`values`; :attr:`finished`, :attr:`looped` and :attr:`loop_counts` report this
        update."""
        step = self._rows.step_of(dt)
        self._sync()
        self._clear_reports()
        if step == 0.0:
            return  # as Tween.update(0): nothing moves
        now = self._clock.advance(step)
        n = self._rows.n
        if n == 0:
            return
        p = self._phase(now, n)
        self._ease_blend(p, n)
        if self._ends is not None:
            self._pin_ends()

    def _clear_reports(self) -> None:
        self._report, self._reports = None, (_NO_IDS, _NO_IDS, _NO_IDS)
        self._ends = None

    def _pin_ends(self) -> None:
        """Rows shown at the end of a loop that is not their last (exactly on a boundary,
        or within loop-end dust below it) hold ``end`` to the bit, as a ``Tween`` does at
        ``p = 1``: the blend ``start + 1·(end − start)`` is only within an ulp of it. Few
        rows (those re-located this update), so one gather and scatter; colour rows blend
        their exact ends themselves."""
        if self._space is None and self._ends is not None and self._ends.size:
            cols = self._rows.cols
            cols[self._block(VALUE), self._ends] = cols[self._block(END), self._ends]
        self._ends = None

    def _phase(self, now: float, n: int) -> FloatArray:
        """Loop fractions ``p`` of every row at ``now``, mirrored for yoyo, in [0, 1]."""
        cols = self._rows.cols
        r = np.subtract(now, cols[O, :n], out=self._work[:n])  # u = t − delay
        r -= cols[PH, :n]
        r -= cols[PL, :n]  # = fmod(u, c) exactly (see _phase); on a mirrored loop, that − c
        flag = np.greater(r, cols[THR, :n], out=self._flag[:n])
        if flag.any():
            self._relocate(now, np.flatnonzero(flag), r)
        r *= cols[INV, :n]  # r/c, or (c − r)/c mirrored (within an ulp); ±inf once done
        return np.clip(r, 0.0, 1.0, out=r)  # the delay (r < 0) and done rows

    def _relocate(self, now: float, idx: IntArray, r: FloatArray) -> None:
        """Exact loop and end state of the rows ``idx`` that passed their threshold.

        Few rows a frame, so its cost is the number of numpy calls: the fields are gathered
        and scattered in one call each, and done rows are handled only when there are some.
        """
        cols = self._rows.cols
        f = np.take(self._rows.consts, idx, axis=0).T  # a cache line or two a row (np.take:
        # ~4x faster than fancy indexing for a row gather here)
        u = now - cols[O, idx]  # the u of _phase, bit for bit
        k, rem, done = locate(u, f[C], f[SAFE], f[DUST], f[ACT], f[LAST])
        np.copyto(k, f[LAST], where=done)  # done: the final loop (k may have run past it)
        crossed = k - f[K]
        vast = ~(k < _EXACT_K)  # past 2**53 loops, k is a rounded count (or inf)
        if vast.any():
            np.maximum(crossed, 1.0, out=crossed, where=vast)  # any move there is a loop
            np.minimum(k, _K_STORED, out=k)  # (inf past the float range; k·c stays finite)
        self._rows.consts[idx, K] = k
        mirror = np.fmod(k, 2.0)  # 1.0 on odd loops (none past 2**53: floats there are even) …
        mirror *= f[YO]  # … of a yoyo: measured back from the loop's end
        ph, pl = loop_origin(k + mirror, f[C], f[CHI], f[CLO])
        if vast.any():  # k·c is not u − r there: measure from u − r as the sum u + (−r)
            ph[vast], pl[vast] = u[vast], -rem[vast]
        inv = (1.0 - 2.0 * mirror) / f[SAFE]  # 1/c or −1/c (1 for a zero cycle)
        back = mirror * f[C]
        thr = f[THR0] - back
        ends = rem >= f[C]  # a loop's end shows (a boundary, or dust below the end) …
        ends &= mirror == 0.0  # … forwards: the end value, exact (see _pin_ends)
        rem -= back  # (c − r, exact or within an ulp: the mirrored remainder)
        final = k >= f[LAST]
        if final.any():  # in the final loop the end may come before the loop end
            np.copyto(thr, np.minimum(thr, (f[ACTM] - ph) - pl), where=final)
        if done.any():
            self._settle(idx[done], mirror[done] > 0.0)
            ph[done], pl[done], thr[done] = np.inf, 0.0, np.inf  # r = −inf from now on
            inv[done] = 2.0 * mirror[done] - 1.0  # −inf · ∓1: p = 1, or 0 mirrored
            rem[done] = -np.inf
        cols[PH, idx], cols[PL, idx], cols[INV, idx], cols[THR, idx] = ph, pl, inv, thr
        if ends.any():
            ends &= ~done  # (done rows are settled: their start is the end, their step 0)
            rem[ends] = np.inf  # p = 1 exactly (c·(1/c) may be an ulp short of it)
            self._ends = idx[ends]
        r[idx] = rem
        self._report = (self._rows.ids[idx], crossed, done, f[LAST] == np.inf)

    def _settle(self, rows: IntArray, at_start: np.ndarray[Any, np.dtype[np.bool_]]) -> None:
        """Done rows hold their exact final value: ``start + e·0`` with start set to the end
        (or kept, for a yoyo ending mirrored)."""
        if self._space is not None:
            return  # the colour blend gives the exact ends at e = 0 and e = 1 itself
        cols = self._rows.cols
        start, step, end = self._block(START), self._block(STEP), self._block(END)
        ends = rows[~at_start]
        cols[start, ends] = cols[end, ends]
        cols[step, rows] = 0.0

    def _ease_group(self, g: int, pg: FloatArray, eg: FloatArray) -> None:
        """``eg = ease(pg)`` for group ``g`` by its unchecked kernel (``p`` is clipped to
        [0, 1] already), pinned to exactly 0 and 1 at the ends where the ease is not."""
        group = self._groups[g]
        group.kernel(pg, eg)
        if group.pin:
            np.copyto(eg, 0.0, where=pg <= 0.0)
            np.copyto(eg, 1.0, where=pg >= 1.0)

    def _ease_blend(self, p: FloatArray, n: int) -> None:
        """``value = start + e·(end − start)``, ``e = ease(p)``, group by group, in place.

        Each group's ``e`` goes into the head of one scratch buffer and is blended at once,
        so it is still in cache (a full-size ``e`` array would be written out and read back
        from memory); linear groups blend from ``p`` itself. Colour rows blend all at once
        through :func:`~tweenlib.interpolate.lerp_color_array` instead, as ``lerp_color``.

        Not ``(1 − e)·start + e·end``: one pass fewer a column, and the ends stay exact all
        the same: ``e = 0`` gives ``start + 0``, a done row has its start set to the end
        and its step to 0, and a row shown at a loop's end is set to its end afterwards
        (:meth:`_pin_ends`).
        """
        rows, cols, scratch = self._rows, self._rows.cols, self._ease_out
        values, starts = cols[self._block(VALUE)], cols[self._block(START)]
        steps = cols[self._block(STEP)]
        if self._space is not None:
            e = scratch[:n]
            for g in range(len(self._groups)):
                lo, hi = rows.lo[g], rows.hi[g]
                self._ease_group(g, p[lo:hi], e[lo:hi])
            blend = lerp_color_array(starts[:, :n].T, steps[:, :n].T, e, self._space, self._hue)
            values[:, :n] = blend.T
            return
        for g, group in enumerate(self._groups):
            lo, hi = rows.lo[g], rows.hi[g]
            if lo == hi:
                continue
            views = group.views
            if views is None or views[0] != (lo, hi) or views[1] is not cols:
                # (making these views costs ~3 µs a group a frame; they change on add/remove)
                at = slice(lo, hi)
                views = (lo, hi), cols, values[:, at], steps[:, at], starts[:, at]
                group.views = views
            eg = pg = p[lo:hi]
            if not group.is_linear:
                eg = scratch[: hi - lo]
                self._ease_group(g, pg, eg)
            if group.wide:
                self._blend_wide(lo, hi, eg)
                continue
            out = views[2]
            np.multiply(views[3], eg, out=out)
            out += views[4]

    def _blend_wide(self, lo: int, hi: int, e: FloatArray) -> None:
        """Wide rows (``|end − start|`` may pass the largest float): ``(1 − e)·start +
        e·end``, exact at e = 0 and 1 and finite for e in [0, 1]; where an overshooting
        ease still overflows, ``2·(start/2 + e·(end/2 − start/2))`` (no ∞ − ∞), saturated
        at ±max float: a value past the float range shows as the largest float."""
        cols, at = self._rows.cols, slice(lo, hi)
        start, end = cols[self._block(START), at], cols[self._block(END), at]
        with np.errstate(over="ignore", invalid="ignore"):
            out = start * (1.0 - e) + end * e
            bad = ~np.isfinite(out)
            if bad.any():
                half = 0.5 * start + e * (0.5 * end - 0.5 * start)
                np.copyto(out, np.clip(2.0 * half, -_MAX, _MAX), where=bad)
        cols[self._block(VALUE), at] = out
