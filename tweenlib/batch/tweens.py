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
easing: rows are bucketed by easing (a grouped :mod:`tweenlib.tween.columns` store) and the loop
phase is two subtractions (:mod:`tweenlib.batch._phase`), the exact ``fmod`` running only
for rows that reached a loop end this frame. The ease call is the easing's unchecked kernel
(:func:`tweenlib.easing._core.kernel`: ``p`` is clipped to [0, 1] already, so the public
range checks are skipped) writing into a scratch buffer that is blended at once. That
work, the store's layout and the update's reports are :mod:`tweenlib.batch._tween_motion`'s;
the argument checks are :mod:`tweenlib.batch._tween_checks`'.

Limits, each refused at the call with the argument named: inputs are real numbers only
(bools, complex, datetimes, strings and objects raise ``TypeError``); a duration is 0 or
between the smallest normal float (``1/duration`` finite) and a quarter of the largest; the
clock stops at half the largest float (a ``dt`` past it raises). Ids come from a counter and
are never reused; the id index holds live ids only (:mod:`tweenlib.tween.columns`), so it
stays within about twice the live rows however many were ever added (:attr:`~TweenBatch.
id_index_size`). An update costs the same whatever its ``dt``: the loop is found with
``fmod``, never walked, ``looped`` names a row at most once per update and a ``repeat=-1``
row's loop count is capped at :data:`~tweenlib.tween.MAX_REPEATS_PER_UPDATE`, as the
engine caps ``on_repeat``. Rows whose ends or ``end − start`` pass
:data:`~tweenlib.batch._tween_motion.WIDE` (2⁻²⁰ of the largest float) blend as
``(1 − e)·start + e·end`` (``end − start`` may overflow) and saturate at ± the largest
float, so ``values`` never holds inf or NaN.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from tweenlib.batch._tween_checks import check_layout, check_many, check_single
from tweenlib.batch._tween_motion import PH, VALUE, TweenMotion
from tweenlib.easing import Easing
from tweenlib.tween.columns import IntArray
from tweenlib.typing import EaseLike, FloatArray

__all__ = ["TweenBatch"]


class TweenBatch(TweenMotion):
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
        check_layout(width, capacity, space, hue)
        super().__init__(width, capacity, space, hue)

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
        view = self._rows.cols[self._block(VALUE), : self._rows.n]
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

    def value_of(self, row_id: int) -> tuple[float, ...]:
        """The current value of one row as a tuple of ``width`` floats."""
        if np.ndim(row_id) != 0:
            raise TypeError(f"row_id must be one id, got {row_id!r}")
        self._sync()
        i = int(self._rows_of(row_id)[0])
        return tuple(self._rows.cols[self._block(VALUE), i].tolist())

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

        Checked in plain Python and staged (a few µs, no numpy call for numbers, tuples and
        lists): staged rows are stored together by the next call that reads or changes the
        batch.
        """
        self._refuse_if_killed("add")
        given = (start, end, duration, ease, delay, repeat, yoyo)
        return self._rows.stage(check_single(given, self._width, self._space is not None))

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
        given = (starts, ends, durations, eases, delays, repeats, yoyos)
        return self._insert(check_many(given, self._width, self._space is not None))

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

    def __repr__(self) -> str:
        space = "" if self._space is None else f", space={self._space!r}"
        return (
            f"TweenBatch(width={self._width}{space}, rows={self._rows.n}, "
            f"time={self._clock.now!r})"
        )
