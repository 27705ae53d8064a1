"""What :class:`~tweenlib.batch.TweenBatch` and :class:`~tweenlib.batch.FollowerBatch` share:
being driven, being killed, and the row-id model.

Driving
-------
A batch runs stand-alone, its owner calling ``update(dt)`` each frame, or *driven*: a driver
(a ``Tweener``) takes it with ``bind(driver)`` and then advances it with ``drive(dt,
driver)``, which does exactly what ``update(dt)`` does. One driver at a time, and one
binding per driver: ``bind`` raises ``ValueError`` if the batch is bound already, to another
driver ("already belongs to another Tweener") or to the same one ("already added"), and
leaves it as it was. While bound, ``update`` raises ``RuntimeError`` (two clocks would
advance one batch twice a frame) and ``drive`` is refused to anyone but the driver;
``unbind(driver)`` ends the binding (a no-op for another driver or an unbound batch).

>>> from tweenlib.batch import TweenBatch
>>> batch, tweener = TweenBatch(), object()  # (any object can stand in for the driver)
>>> row = batch.add(0.0, 10.0, 1.0)
>>> batch.bind(tweener)
>>> batch.drive(0.5, tweener)
>>> batch.value_of(row), batch.driver is tweener
((5.0,), True)
>>> batch.update(0.5)  # doctest: +ELLIPSIS
Traceback (most recent call last):
RuntimeError: this TweenBatch is driven by its Tweener (<object object at ...>); update that

``kill()`` stops a batch for good: from then on ``update`` and ``drive`` check ``dt``, report
nothing (``finished``, ``looped`` and ``loop_counts`` empty) and return; the values,
positions and ids stay readable, rows may still be removed, and adding rows raises
``RuntimeError``. A killed batch stays bound until its driver unbinds it (the driver owns
the binding and drops killed animations itself), and cannot be bound again.

Row ids
-------
The same model in both batches, so a game can keep one id per enemy across them:

- an id is an ``int64`` from the batch's own counter: 0 for the first row, then one more per
  row, in the order of the ``add`` / ``add_many`` calls (``add_many``'s in argument order);
  a refused call takes no id, and ids are never reused, so an id names its row for as long
  as it lives and nothing after. Two batches given the same sequence of adds hand out the
  same ids;
- ``ids`` lists the live ids in row order (the order of ``values`` / ``positions``); ids
  increase in the order rows were added, so ``np.sort(batch.ids)`` is insertion order (a
  :class:`FollowerBatch` keeps its rows in that order, a :class:`TweenBatch` buckets them by
  easing: use ``index_of``);
- ``index_of(ids)``: an int row for a scalar id (a Python or numpy integer, a 0-d array), a
  flat ``int64`` array of rows for anything else; an id that is not a live row raises
  ``ValueError`` (``id = 7 is not a row of this batch (never added, or removed)``, or
  ``ids[2] = 7 …`` naming its place), a non-integer ``TypeError``; ``id in batch`` is True
  for a live id and False for anything else;
- ``finished``, ``looped`` (ascending ``int64`` ids) and ``loop_counts`` (``int64``, one per
  id of ``looped``) report the last ``update`` / ``drive``: rows that reached their end in
  it, and rows whose next loop began in it, each at most once. Only the next update
  replaces them (``dt = 0`` or a killed batch: empty); adding or removing rows does not, so
  a row removed after the update is still named;
- **one loop rule** for both batches, the ``Tweener``'s (a ``Tween``'s ``on_repeat``,
  :mod:`tweenlib.tween._loops`): a *loop boundary* is where one loop ends and the next
  begins (a tween row's ``k × duration`` past its delay; a follower row's lap end in
  ``"loop"`` or turn in ``"pingpong"``), and a row is named in ``looped`` by the update in
  which its time passes the boundary, so that the next loop has begun. An update ending
  exactly on a boundary does not name the row; the next update that moves it on does (a
  ``dt = 0`` update, or a follower standing still at speed 0, does not move it on; a
  follower's seek is a jump and begins no loop). ``loop_counts`` is the number of loops
  begun in the update, so the same total time cut into different updates gives the same
  total count per id: the boundaries strictly inside the time the row has moved through
  (a row's own starting point is not one). Two rows of the same period added in the same
  order get the same id and are named in the same updates, one in each batch;
- what a row *shows* on a boundary is its batch's value model: a :class:`TweenBatch` row
  shows the end of the loop that ends there (the ``Tween``'s rule); a :class:`FollowerBatch`
  row shows ``PathFollower``'s point (a ``"loop"`` lap's start, a ``"pingpong"`` turn with
  the return heading), whose stops are passed on arrival. ``PathFollower.on_loop`` keeps
  that arrival rule: it is one of the follower's stop events (knots, markers, lap ends,
  turns), fired in travel order with them, so on an update ending exactly on a lap end or
  turn it fires one update before the batch names the row (at any other time they agree);
  a follower batch's ``markers_passed`` keeps the arrival rule too, as ``on_marker``;
- ``done``: per row, in row order; ``len(batch)``: the live rows (rows just added count,
  removed ones do not); ``capacity``: rows held before the storage doubles;
  ``id_index_size``: entries of the id → row index, bounded by about twice the most rows
  held at once, however many were ever added.

Both batches keep their rows in one kind of store (:class:`~tweenlib.tween.columns.
ColumnStore`: the id counter and lookups, growth, staging, removal and the clock), in the
layout that suits them (the lookups differ, the semantics do not): a :class:`FollowerBatch`'s
rows stay in insertion order, so its id column is increasing and is searched directly (no
index to maintain on a removal, which compacts the rows anyway); a :class:`TweenBatch` moves
rows between easing buckets, so it keeps a sorted id → row index
(kept by the store). The checks and messages are this module's.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tweenlib.batch import _inputs as check
from tweenlib.tween.animation import check_dt, check_new_driver
from tweenlib.tween.columns import IntArray
from tweenlib.typing import Driven

__all__ = ["Driven", "DrivenBatch"]

_INT64 = (-(2**63), 2**63)


class DrivenBatch:
    """The driving protocol and the id lookups of a batch (see the module docstring).

    A batch provides ``_advance(dt)`` (its update), ``_clear_reports()``, ``_sync()``
    (store pending rows) and ``_find(ids)`` (the row of each id, -1 if not live).
    """

    # (class defaults: a batch sets them only when they change)
    _driver: object | None = None
    _killed: bool = False

    # -- hooks ------------------------------------------------------------------------------
    def _advance(self, dt: float) -> None:
        raise NotImplementedError

    def _clear_reports(self) -> None:
        raise NotImplementedError

    def _sync(self) -> None:
        raise NotImplementedError

    def _find(self, ids: IntArray) -> IntArray:
        raise NotImplementedError

    # -- driving ----------------------------------------------------------------------------
    @property
    def driver(self) -> object | None:
        """The driver that advances this batch (a ``Tweener``), or None when stand-alone."""
        return self._driver

    @property
    def killed(self) -> bool:
        """True once :meth:`kill` was called: updates do nothing from then on."""
        return self._killed

    def bind(self, driver: object) -> None:
        """Be driven by ``driver`` from now on (its ``drive`` calls advance this batch).

        ``ValueError`` if the batch is bound already (to ``driver`` or to another) or
        killed, ``TypeError`` for ``driver=None``; the batch is left as it was.
        """
        name = type(self).__name__
        check_new_driver(
            self, self._driver, driver, f"remove it there before adding it to {driver!r}"
        )
        if self._killed:
            raise ValueError(f"this {name} is killed: it cannot be added to {driver!r}")
        self._driver = driver

    def unbind(self, driver: object) -> None:
        """Stop being driven by ``driver``; a no-op if ``driver`` is not the one bound."""
        if self._driver is driver:
            self._driver = None

    def drive(self, dt: Any, driver: object) -> None:
        """Advance by ``dt`` seconds exactly as :meth:`update` does, for the bound
        ``driver`` only (``RuntimeError`` for another caller, nothing changed)."""
        if driver is not self._driver or driver is None:
            name = type(self).__name__
            if self._driver is None:
                raise RuntimeError(f"this {name} is not bound to a driver; bind() it first")
            raise RuntimeError(f"this {name} is driven by {self._driver!r}, not {driver!r}")
        self._step(dt)

    def update(self, dt: float) -> None:
        """Advance every row by ``dt`` seconds (finite, >= 0); ``finished``, ``looped`` and
        ``loop_counts`` then report this update. ``RuntimeError`` while a driver is bound
        (it advances the batch: update that instead)."""
        if self._driver is not None:
            raise RuntimeError(
                f"this {type(self).__name__} is driven by its Tweener ({self._driver!r}); "
                "update that"
            )
        self._step(dt)

    def _step(self, dt: float) -> None:
        if self._killed:
            check_dt(dt)  # (a bad dt is refused all the same)
            self._clear_reports()
            return
        self._advance(dt)

    def kill(self) -> None:
        """Stop for good: later updates do nothing; values stay readable; no rows may be
        added. Idempotent."""
        self._killed = True

    def _refuse_if_killed(self, call: str) -> None:
        if self._killed:
            raise RuntimeError(f"{call}() on a killed {type(self).__name__}: it takes no rows")

    # -- ids --------------------------------------------------------------------------------
    def index_of(self, ids: Any) -> Any:
        """The row of each id (into ``values`` / ``positions`` …): an int for a scalar id,
        a flat int64 array for an array; ``ValueError`` for an id that is not a live row.

        >>> from tweenlib.batch import TweenBatch
        >>> batch = TweenBatch()
        >>> ids = batch.add_many([0.0, 1.0], [1.0, 2.0], 1.0)
        >>> batch.index_of(int(ids[1])), batch.index_of(ids).tolist()
        (1, [0, 1])
        """
        self._sync()
        if np.ndim(ids) == 0:
            return int(self._rows_of(ids)[0])
        return self._rows_of(ids)

    def __contains__(self, row_id: object) -> bool:
        if isinstance(row_id, bool) or not isinstance(row_id, (int, np.integer)):
            return False
        if not _INT64[0] <= int(row_id) < _INT64[1]:
            return False
        self._sync()
        return int(self._find(np.array([row_id], dtype=np.int64))[0]) >= 0

    def _rows_of(self, ids: Any, *, distinct: bool = False) -> IntArray:
        """Rows of ``ids`` (stored rows only: the caller syncs), or ``ValueError`` naming the
        first id that is not live; ``distinct``: refuse an id given twice (``remove``)."""
        scalar = np.ndim(ids) == 0
        name = "id" if scalar else "ids"
        arr = check.id_array(name, [ids] if scalar else ids)
        pos = self._find(arr)
        bad = pos < 0
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            where = name if scalar else f"{name}[{i}]"
            raise ValueError(
                f"{where} = {int(arr[i])} is not a row of this batch (never added, or removed)"
            )
        if distinct:
            check.distinct(name, arr)
        return pos
