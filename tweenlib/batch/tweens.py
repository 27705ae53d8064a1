"""``TweenBatch``: N tweens stored as arrays and advanced by one whole-array update.

Row ``i`` is the tween ``Tween(start_i, end_i, duration_i, ease_i, delay=…, repeat=…,
yoyo=…)`` of the object engine, with the same time model (:mod:`tweenlib.tween.animation`):
at local time ``t`` and ``u = t − delay``, loop ``k`` and remainder ``r = fmod(u, c)``, where a
loop boundary shows the end of the loop that just ended (a 0 → 100 row repeating reads 100
at exactly one loop, a yoyo 100 at one loop and 0 at two, as ``Tween``, GSAP, tween.js and
DOTween; loop-end dust shows the end too), ``p = r/c`` (``1 − r/c`` on the odd loops of a
yoyo), ``p = 0`` in the delay and the end fraction once done, and

    value = start + e·(end − start),    e = ease(p)

exact at the ends: ``p = 0`` shows ``start`` and a finished row, or one shown at a loop's
end, holds ``end`` (``start`` for a yoyo ending mirrored) to the last bit (the ease is
pinned to 0 and 1 there, a done row's step is set to 0, and a row at a loop's end is set
to its end). Colour rows (``space`` set) blend through
:func:`tweenlib.interpolate.lerp_color_array` instead, as ``lerp_color`` does.

The batch has one compensated clock (Neumaier summation, as a ``Tween``'s own); a row added
when it reads ``T`` has local time ``now − T``. A row added at ``T = 0`` and a ``Tween`` fed
the same ``dt`` agree to 1e-12: the loop remainders are bit for bit the engine's, ``p`` is
within an ulp (a multiply by ``1/c``, cheaper than the divide), the ease is the vectorised
form of the same function, and the blend is ``start + e·step`` rather than
``(1 − e)·start + e·end`` (within an ulp).

Per frame the cost is a handful of whole-array passes plus one ease call per distinct
easing: rows are bucketed by easing (a grouped :mod:`tweenlib.batch._store`) and the loop
phase is two subtractions (:mod:`tweenlib.batch._phase`), the exact ``fmod`` running only
for rows that reached a loop end this frame. The ease call is the easing's unchecked kernel
(:func:`tweenlib.easing._core.kernel`: ``p`` is clipped to [0, 1] already, so the public
range checks are skipped) writing into a scratch buffer that is blended at once.

Limits, each refused at the call with the argument named: inputs are real numbers only
(bools, complex, datetimes, strings and objects raise ``TypeError``); a duration is 0 or
between the smallest normal float (``1/duration`` finite) and a quarter of the largest; the
clock stops at half the largest float (a ``dt`` past it raises). Ids come from a counter and
are never reused; the id index holds live ids only (:mod:`tweenlib.batch._id_index`), so it
stays within about twice the live rows however many were ever added (:attr:`~TweenBatch.
id_index_size`). An update costs the same whatever its ``dt``: the loop is found with
``fmod``, never walked, ``looped`` names a row at most once per update and a ``repeat=-1``
row's loop count is capped at :data:`~tweenlib.tween.MAX_REPEATS_PER_UPDATE`, as the
engine caps ``on_repeat``. Rows whose ends or ``end − start`` pass ``WIDE`` (2⁻²⁰ of the
largest float) blend as ``(1 − e)·start + e·end`` (``end − start`` may overflow) and
saturate at ± the largest float, so ``values`` never holds inf or NaN.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from tweenlib._validate import choice, non_negative
from tweenlib.batch import _inputs as check
from tweenlib.batch._driven import DrivenBatch
from tweenlib.batch._phase import LOOP_DUST, end_margin, locate, loop_origin, loop_threshold, split
from tweenlib.batch._store import Column, ColumnStore, IntArray
from tweenlib.easing import Easing, Steps, kernel, linear
from tweenlib.interpolate import HUE_METHODS, SPACES, lerp_color_array
from tweenlib.tween.animation import MAX_REPEATS_PER_UPDATE, check_repeat
from tweenlib.typing import EaseLike, FloatArray

__all__ = ["TweenBatch"]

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
_VALUE, _START, _STEP, _END = range(4)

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
        #: slice and the column matrix stay the same (see ``TweenBatch._ease_blend``).
        self.views: tuple[tuple[int, int], FloatArray, FloatArray, FloatArray, FloatArray] | None
        self.views = None
        ends = np.asarray(ease(np.array([0.0, 1.0])))
        self.pin = isinstance(ease, Steps) or not (ends[0] == 0.0 and ends[1] == 1.0)


def _duration(value: float, name: str = "duration") -> float:
    """0, or from the smallest normal float (``1/duration`` is finite) to a quarter of the
    largest (loop origins ``(k + 1)·duration`` stay finite up to the clock's limit)."""
    if 0.0 < value < check.MIN_DURATION:
        raise ValueError(
            f"{name} must be 0 or >= {check.MIN_DURATION!r} (the smallest normal float; "
            f"1/{name} must be finite), got {value!r}"
        )
    if value > check.MAX_DURATION:
        raise ValueError(
            f"{name} must be <= {check.MAX_DURATION!r} (a quarter of the largest float), "
            f"got {value!r}"
        )
    return value


class TweenBatch(DrivenBatch):
    """N tweens of values ``width`` numbers wide, as arrays; see the module docstring.

    ``space=None`` blends plain numbers (scalars, positions, any width); a colour space name
    (one of :data:`tweenlib.interpolate.SPACES`: ``"hsv"``, ``"rgb"``, ``"linear"``,
    ``"oklab"``, ``"oklch"``) makes rows RGBA (``width`` 4, or 3 without alpha) on 0-255,
    blended as :func:`~tweenlib.interpolate.lerp_color` does with ``hue`` for the hue
    channel. ``capacity`` is the initial room; it doubles when full.

    Rows are stored bucketed by easing, so ``values[i]`` is the row whose id is ``ids[i]``;
    the order changes on :meth:`add`/:meth:`remove`, ids never do (use :meth:`index_of`).
    Single :meth:`add` and :meth:`remove` calls are checked at once but applied together at
    the next update or read (a few µs each, not a row shuffle each); :meth:`add_many` and
    array removals work on many rows in one go.

    Stand-alone, call :meth:`update` each frame; added to a ``Tweener``, it is driven
    instead (:class:`~tweenlib.batch.Driven`: ``bind``, ``drive``, ``unbind``, ``kill``;
    ids and the driving rules are :mod:`tweenlib.batch._driven`'s, shared with
    :class:`~tweenlib.batch.FollowerBatch`).

    >>> batch = TweenBatch(width=2)
    >>> a = batch.add((0.0, 0.0), (100.0, 50.0), 2.0)
    >>> b = batch.add((0.0, 0.0), (10.0, 10.0), 1.0, "in_quad", delay=0.5)
    >>> batch.update(1.0)
    >>> batch.value_of(a), batch.value_of(b)
    ((50.0, 25.0), (2.5, 2.5))
    >>> batch.update(1.0)
    >>> batch.finished.tolist(), batch.done.tolist()
    ([0, 1], [True, True])
    """

    def __init__(
        self, width: int = 1, capacity: int = 64, space: str | None = None, hue: str = "shorter"
    ) -> None:
        if isinstance(width, bool) or not isinstance(width, int) or width < 1:
            raise ValueError(f"width must be an int >= 1, got {width!r}")
        if isinstance(capacity, bool) or not isinstance(capacity, int) or capacity < 1:
            raise ValueError(f"capacity must be an int >= 1, got {capacity!r}")
        if space is not None:
            choice("space", space, SPACES)
            if width not in (3, 4):
                raise ValueError(f"width must be 3 or 4 for colour rows (space={space!r}), "
                                 f"got {width}")  # fmt: skip
        choice("hue", hue, HUE_METHODS)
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

    # ------------------------------------------------------------------ state
    @property
    def width(self) -> int:
        """Numbers per value (1 for scalars, 2 for positions, 3 or 4 for colours)."""
        return self._width

    @property
    def space(self) -> str | None:
        """The colour space of colour rows, or None for plain numbers."""
        return self._space

    @property
    def capacity(self) -> int:
        """Rows the batch holds before it grows (it doubles)."""
        self._sync()
        return self._rows.capacity

    @property
    def time(self) -> float:
        """The batch clock: the compensated sum of every ``dt`` so far."""
        return self._clock.now

    @property
    def id_index_size(self) -> int:
        """Entries of the id → row index: within about twice the live rows, however many
        rows were ever added (ids are never reused; removed ones are compacted away)."""
        self._sync()
        return self._rows.id_index_size

    def __len__(self) -> int:
        self._sync()
        return self._rows.n

    @property
    def values(self) -> FloatArray:
        """The current values, ``(N, width)``, row ``i`` for id ``ids[i]``: a read-only view
        (no copy) of the :attr:`columns` block, so write-back reads one array. Being a view,
        it changes with the next update (and is stale after add/remove): copy it to keep it.
        """
        view: FloatArray = self.columns.T
        return view

    @property
    def columns(self) -> FloatArray:
        """The current values as ``(width, N)``, each value column C-contiguous (read-only
        view: the batch computes the columns one after the other, in place)."""
        self._sync()
        view = self._rows.cols[self._block(_VALUE), : self._rows.n]
        view.flags.writeable = False
        return view

    @property
    def ids(self) -> IntArray:
        """The id of each row of :attr:`values` (read-only view)."""
        self._sync()
        view = self._rows.ids[: self._rows.n]
        view.flags.writeable = False
        return view

    @property
    def eases(self) -> tuple[Easing, ...]:
        """The easing of each row, in row order (the order of :attr:`values`). Rows of one
        easing are adjacent: the batch keeps them bucketed so that a frame runs each easing
        once, on a slice.

        >>> batch = TweenBatch()
        >>> for ease in ("out_quad", "linear", "out_quad"):
        ...     row = batch.add(0.0, 1.0, 1.0, ease)
        >>> [e.__name__ for e in batch.eases], batch.groups
        (['out_quad', 'out_quad', 'linear'], 2)
        """
        self._sync()
        store = self._rows
        out: list[Easing] = []
        for group, lo, hi in zip(self._groups, store.lo, store.hi, strict=True):
            out.extend([group.ease] * (hi - lo))
        return tuple(out)

    @property
    def groups(self) -> int:
        """How many row groups the batch keeps: one per easing it was given (and per
        overflow-safe form, for rows of values near the float limit). A group emptied by
        removals stays, empty, for rows of its easing added later; a refused call adds none."""
        self._sync()
        return len(self._groups)

    @property
    def done(self) -> np.ndarray[Any, np.dtype[np.bool_]]:
        """Per row: has it played to its end (never, for ``repeat=-1``)."""
        self._sync()
        return np.asarray(self._rows.cols[PH, : self._rows.n] == np.inf)

    @property
    def finished(self) -> IntArray:
        """Ids of the rows that reached their end during the last update, ascending."""
        return self._reported()[0]

    @property
    def looped(self) -> IntArray:
        """Ids of the rows that crossed loop boundaries in the last update, ascending: each
        row at most once, however many loops a long ``dt`` crossed (see :attr:`loop_counts`).

        A boundary is crossed when the next loop begins, as ``on_repeat`` fires: an update
        ending exactly on it shows the loop that ended there, and the update that leaves it
        reports the row (the batches' one loop rule, :mod:`tweenlib.batch._driven`)."""
        return self._reported()[1]

    @property
    def loop_counts(self) -> IntArray:
        """How many loop boundaries each row of :attr:`looped` crossed (``on_repeat`` count):
        for ``repeat=-1`` rows at most :data:`~tweenlib.tween.MAX_REPEATS_PER_UPDATE`, as
        the engine fires ``on_repeat`` (a huge ``dt`` jumps to the exact phase, and no
        update walks loops one by one); finite repeats are counted in full."""
        return self._reported()[2]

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

    def value_of(self, row_id: int) -> tuple[float, ...]:
        """The current value of one row as a tuple of ``width`` floats."""
        if np.ndim(row_id) != 0:
            raise TypeError(f"row_id must be one id, got {row_id!r}")
        self._sync()
        i = int(self._rows_of(row_id)[0])
        return tuple(self._rows.cols[self._block(_VALUE), i].tolist())

    def _find(self, ids: IntArray) -> IntArray:
        return self._rows.find(ids)

    # ------------------------------------------------------------------ rows
    def add(
        self,
        start: float | Sequence[float] | npt.NDArray[np.floating[Any]],
        end: float | Sequence[float] | npt.NDArray[np.floating[Any]],
        duration: float,
        ease: EaseLike = "linear",
        *,
        delay: float = 0.0,
        repeat: int = 0,
        yoyo: bool = False,
    ) -> int:
        """Add one tween; return its row id. Arguments as ``Tween``'s (``ease``: a built-in
        name or easing, ``cubic_bezier``/``steps``, or a factory easing such as ``back(2)``).
        """
        self._refuse_if_killed("add")
        row = (
            self._row("start", start),
            self._row("end", end),
            _duration(non_negative("duration", duration)),
            check.ease_of("ease", ease),
            non_negative("delay", delay),
            float(check_repeat(repeat)),
        )
        if not isinstance(yoyo, (bool, np.bool_)):
            raise TypeError(f"yoyo must be a bool, got {yoyo!r}")
        if row[5] == -1.0 and row[2] == 0.0:
            raise ValueError(
                "repeat = -1 needs duration > 0 (it would loop forever in no time), got 0.0"
            )
        return self._rows.stage((*row, float(yoyo)))

    def _row(self, name: str, value: Any) -> tuple[float, ...]:
        """One value as ``width`` floats, checked in plain Python for numbers, tuples and
        lists of floats and ints (no numpy call); other kinds go through the array check."""
        w, colour = self._width, self._space is not None
        vals = (value,) if w == 1 and type(value) in (float, int) else value
        if type(vals) not in (tuple, list) or len(vals) != w:
            return tuple(check.rows(name, value, w, 1, colour, True)[0].tolist())
        out = []
        for j, v in enumerate(vals):
            if type(v) not in (float, int):
                return tuple(check.rows(name, value, w, 1, colour, True)[0].tolist())
            x = float(v)
            if not math.isfinite(x):
                raise ValueError(f"{name}[{j}] must be finite, got {x!r}")
            if colour and not 0.0 <= x <= 255.0:
                raise ValueError(f"{name}[{j}] must be a colour channel in 0-255, got {x!r}")
            out.append(x)
        return tuple(out)

    def _sync(self) -> None:
        """Apply the removals and store the rows staged since the last frame, in one go
        each (single ``add``/``remove`` calls cost no row moves of their own)."""
        store = self._rows
        store.apply_removals()
        if store.staged:
            staged, ids = store.take_staged()
            starts, ends, durs, eases, delays, reps, yoyos = zip(*staged, strict=True)
            self._store(np.array(starts), np.array(ends), np.array(durs), list(eases),
                        np.array(delays), np.array(reps), np.array(yoyos), ids)  # fmt: skip

    def add_many(
        self,
        starts: npt.ArrayLike,
        ends: npt.ArrayLike,
        durations: npt.ArrayLike,
        eases: EaseLike | Sequence[EaseLike] = "linear",
        *,
        delays: npt.ArrayLike = 0.0,
        repeats: npt.ArrayLike = 0,
        yoyos: npt.ArrayLike = False,
    ) -> IntArray:
        """Add ``m`` tweens at once; return their ids in order. ``starts``/``ends`` are
        ``(m, width)`` (one row broadcasts; width-1 rows may be a flat list), the others one
        value for all or one per row (``eases`` a list of specs).

        Every row is checked before any is added: a bad entry raises ``ValueError`` or
        ``TypeError`` naming its row and column (``starts[3, 1] must be finite, got nan``)
        and the batch is left unchanged.

        >>> batch = TweenBatch(width=2)
        >>> batch.add_many([(0, 0), (1, 1)], (10, 10), [1.0, 2.0], ["linear", "in_quad"]).tolist()
        [0, 1]
        """
        self._refuse_if_killed("add_many")
        specs = eases if isinstance(eases, (list, tuple, np.ndarray)) else None
        m = self._count(starts, ends, durations, specs, delays, repeats, yoyos)
        w, ch = self._width, self._space is not None
        if specs is not None:
            resolved = [check.ease_of(f"eases[{i}]", s) for i, s in enumerate(specs)]
        else:
            resolved = [check.ease_of("eases", eases)] * m
        checked = (
            check.rows("starts", starts, w, m, ch),
            check.rows("ends", ends, w, m, ch),
            check.floats("durations", durations, m),
            resolved,
            check.floats("delays", delays, m),
            check.repeats("repeats", repeats, m),
            check.bools("yoyos", yoyos, m),
        )
        short = (checked[2] > 0.0) & (checked[2] < check.MIN_DURATION)
        short |= checked[2] > check.MAX_DURATION
        if short.any():
            i = int(np.flatnonzero(short)[0])
            _duration(float(checked[2][i]), f"durations[{i}]")
        never = (checked[5] == -1.0) & (checked[2] == 0.0)
        if never.any():
            i = int(np.flatnonzero(never)[0])
            raise ValueError(
                f"repeats[{i}] = -1 needs durations[{i}] > 0 (it would loop forever in no "
                "time), got 0.0"
            )
        self._sync()
        ids = self._rows.reserve(m)
        self._store(*checked, ids)
        return ids

    def _count(self, starts: Any, ends: Any, *per_row: Any) -> int:
        """The number of rows the arguments of :meth:`add_many` agree on."""
        names = ("starts", "ends", "durations", "eases", "delays", "repeats", "yoyos")
        inner = 1 if self._width > 1 else (1 if np.ndim(starts) == 2 else 0)
        sizes = [check.size_of("starts", starts, inner), check.size_of("ends", ends, inner)]
        sizes += [None if v is None else check.size_of(n, v, 0) for n, v in
                  zip(names[2:], per_row, strict=True)]  # fmt: skip
        given = {n: s for n, s in zip(names, sizes, strict=True) if s is not None}
        if len(set(given.values())) > 1:
            shown = ", ".join(f"{s} {n}" for n, s in given.items())
            raise ValueError(f"add_many needs one row count, got {shown}")
        return next(iter(given.values()), 1)

    def _store(
        self,
        starts: FloatArray,
        ends: FloatArray,
        durs: FloatArray,
        eases: list[Easing],
        delays: FloatArray,
        reps: FloatArray,
        yoyos: FloatArray,
        ids: IntArray,
    ) -> None:
        """Store checked rows: their per-frame fields and re-location constants."""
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
        cols[self._block(_VALUE)] = starts.T  # the value before the first update
        cols[self._block(_START)] = starts.T
        with np.errstate(over="ignore"):  # inf only in wide rows, which blend from START/END
            cols[self._block(_STEP)] = ends.T if self._space is not None else (ends - starts).T
        cols[self._block(_END)] = ends.T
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

    def remove(self, ids: int | npt.ArrayLike) -> None:
        """Remove rows by id (an int or an array of ids); unknown or repeated ids raise
        ``ValueError`` and nothing is removed."""
        store = self._rows
        if store.staged:
            self._sync()  # (staged rows have no position yet)
        if type(ids) is int and (at := store.find_one(ids)) >= 0:
            store.remove(np.array([at], dtype=np.int64))  # one row: no numpy checks
            return
        # gone for every lookup from now on; the rows themselves go at the next _sync
        store.remove(self._rows_of(ids, distinct=True))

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
            cols[self._block(_VALUE), self._ends] = cols[self._block(_END), self._ends]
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
        start, step, end = self._block(_START), self._block(_STEP), self._block(_END)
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
        values, starts = cols[self._block(_VALUE)], cols[self._block(_START)]
        steps = cols[self._block(_STEP)]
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
        start, end = cols[self._block(_START), at], cols[self._block(_END), at]
        with np.errstate(over="ignore", invalid="ignore"):
            out = start * (1.0 - e) + end * e
            bad = ~np.isfinite(out)
            if bad.any():
                half = 0.5 * start + e * (0.5 * end - 0.5 * start)
                np.copyto(out, np.clip(2.0 * half, -_MAX, _MAX), where=bad)
        cols[self._block(_VALUE), at] = out

    def __repr__(self) -> str:
        space = "" if self._space is None else f", space={self._space!r}"
        return (
            f"TweenBatch(width={self._width}{space}, rows={self._rows.n}, "
            f"time={self._clock.now!r})"
        )
