"""What the Tweener's two lean paths share: a scalar tail of rows and whole-array groups
(internal; the float rows in ``_lean``, the rows of other types in ``_typed_rows``).

Rows are added to the tail (a Python loop, no numpy call). Between frames :meth:`settle`
regroups: from ``batch_min`` rows the rows whose ease has an array path are grouped by a
key the kind of row gives (ease, alive-check, reference kind, and for typed rows the value
builder), and each group of at least ``batch_min`` rows runs whole-array; the rest stay in
the tail. Rows added later run in the tail until they are a quarter of the groups; rows
that fall are masked out, and the groups are rebuilt when a quarter of them is dead. A
row whose tween left the lean path for another reason (a control) is dropped at the next
run.
"""

from __future__ import annotations

import math
from collections.abc import Hashable
from typing import Any, Generic, TypeVar

import numpy as np

from tweenlib.easing import kernel
from tweenlib.typing import FloatArray

__all__ = ["Broken", "Group", "RowSet"]

#: Tweens whose row raised, with the error (the Tweener kills them and raises after the frame).
Broken = list[tuple[Any, Exception]]

RowT = TypeVar("RowT")


class Group(Generic[RowT]):
    """The rows of one group: which are live, the tweens they belong to, and their clock.

    The rows share one built-in ease; :meth:`eased` gives their eased knobs each frame in
    buffers the group keeps (no fresh arrays a frame): ``u = now − t_act``, ``u / dur``,
    then the ease's unchecked kernel (:func:`tweenlib.easing.kernel`, the very formula its
    array path runs). While the driver time is within :attr:`calm` no row can have ended
    and every ``u`` is >= 0, so the end test and the clip are skipped."""

    __slots__ = ("_eased", "_kernel", "_knob", "calm", "dur", "ease", "live", "nlive",
                 "t_act", "tweens")  # fmt: skip

    def __init__(self, tweens: list[Any], t_act: list[float], dur: list[float], ease: Any) -> None:
        self.tweens = tweens
        self.live: np.ndarray[Any, np.dtype[np.bool_]] = np.ones(len(tweens), dtype=bool)
        self.nlive = len(tweens)
        self.t_act = np.array(t_act, dtype=np.float64)
        self.dur = np.array(dur, dtype=np.float64)
        self.ease = ease
        self._kernel = kernel(ease)
        self._knob = np.empty(len(tweens))
        self._eased = np.empty(len(tweens))
        self.calm = self._calm()

    def _calm(self) -> tuple[float, float]:
        """The driver times ``[since, until)`` in which every live row has
        ``0 <= now − t_act < dur`` in floating point: from the latest start (no ``u < 0``)
        to the earliest end less a margin of 1e-9 of its magnitude, far more than the
        rounding of ``now − t_act`` and of the bound itself (empty when nothing is live)."""
        t, d = self.t_act[self.live], self.dur[self.live]
        if not t.size:
            return (math.inf, -math.inf)
        return (float(t.max()), float((t + d - 1e-9 * (d + np.abs(t))).min()))

    def run(self, now: float, fell: list[Any], broken: Broken) -> None:
        raise NotImplementedError

    def live_rows(self) -> list[RowT]:
        raise NotImplementedError

    def eased(self, now: float, fell: list[Any]) -> FloatArray:
        """The eased knob of every row at driver time ``now`` (a buffer reused each frame):
        ``ease(clip(u / duration, 0, 1))``; the rows whose play ended (``u >= duration``)
        are taken out and their tweens fall back."""
        knob = np.subtract(now, self.t_act, out=self._knob)
        since, until = self.calm
        if since <= now < until:
            np.divide(knob, self.dur, out=knob)  # (in [0, 1): nothing to clip)
        else:
            over = knob >= self.dur
            if over.any():
                for i in np.flatnonzero(over & self.live).tolist():
                    self.take_out(i, fell)
                self.calm = self._calm()
            np.divide(knob, self.dur, out=knob)
            np.clip(knob, 0.0, 1.0, out=knob)
        self._kernel(knob, self._eased)
        return self._eased

    def take_out(self, i: int, fell: list[Any] | None) -> None:
        """Mask row ``i`` out; its tween falls back to the general path if ``fell`` is given."""
        if self.live[i]:
            self.live[i] = False
            self.nlive -= 1
            if fell is not None:
                fell.append(self.tweens[i])

    def drop_left(self) -> None:
        """Mask out rows whose tween left the lean path for another reason (a control)."""
        for i, tw in enumerate(self.tweens):
            if self.live[i] and not tw._fast:
                self.live[i] = False
                self.nlive -= 1


class RowSet(Generic[RowT]):
    """A scalar tail and, from ``batch_min`` rows (inf: never), whole-array groups."""

    def __init__(self, batch_min: float) -> None:
        self.batch_min = batch_min
        self._tail: list[RowT] = []
        self._groups: list[Group[RowT]] = []
        self._left = False
        self._changed = False  # rows added, fallen, broken or left since the last settle
        self._kept = 0  # rows the last regroup left in the tail (no array path, few of a key)

    # what a kind of row provides ---------------------------------------------------------
    def _tween(self, row: RowT) -> Any:
        raise NotImplementedError

    def _key(self, row: RowT) -> Hashable | None:
        """The row's group key, or None to keep it in the tail (an ease without an array
        path)."""
        raise NotImplementedError

    def _group(self, rows: list[RowT], key: Any) -> Group[RowT]:
        raise NotImplementedError

    def _run_tail(self, now: float, fell: list[Any], broken: Broken) -> bool:
        """Run the tail; False if a row fell or broke (the tail is then filtered)."""
        raise NotImplementedError

    # shared -------------------------------------------------------------------------------
    def __len__(self) -> int:
        return len(self._tail) + sum(g.nlive for g in self._groups)

    def __bool__(self) -> bool:  # (per frame: cheaper than the count)
        return bool(self._tail or self._groups)

    @property
    def groups(self) -> int:
        """Number of groups on the batch path (0: every row runs in the scalar loop)."""
        return len(self._groups)

    def add(self, row: RowT) -> None:
        self._tail.append(row)
        self._changed = True

    def left(self) -> None:
        """A row's tween left the lean path (its ``_fast`` is now False)."""
        self._left = self._changed = True

    def run(self, now: float, broken: Broken) -> list[Any]:
        """Write every row's value at driver time ``now``; return the tweens that fell
        (and add those whose row raised to ``broken``)."""
        if self._left:
            self._tail = [r for r in self._tail if self._tween(r)._fast]
            for g in self._groups:
                g.drop_left()
            self._left = False
        fell: list[Any] = []
        was_broken = len(broken)
        for g in self._groups:
            if g.nlive:
                g.run(now, fell, broken)
        if fell or len(broken) > was_broken:
            self._changed = True
        if self._tail and not self._run_tail(now, fell, broken):
            self._changed = True
            gone = {id(tw) for tw in fell} | {id(tw) for tw, _exc in broken}
            self._tail = [r for r in self._tail if id(self._tween(r)) not in gone]
        if len(fell) > 1:  # the rows of a tween with several properties fall together
            fell = list({id(tw): tw for tw in fell}.values())
        return fell

    def settle(self) -> None:
        """Between frames: regroup when the tail or the dead rows grew large (nothing to
        do when no row was added, fell, broke or left since the last settle)."""
        if not self._changed:
            return
        self._changed = False
        live = sum(g.nlive for g in self._groups)
        size = sum(len(g.tweens) for g in self._groups)
        tail = len(self._tail)
        if live + tail < self.batch_min:
            if self._groups:  # few rows left: back to the scalar path
                self._tail = self._live_rows() + self._tail
                self._groups = []
            self._kept = 0
            return
        grown = tail - min(self._kept, tail)  # (rows added since, not those kept there)
        if grown * 4 > max(size, self.batch_min) or (size and (size - live) * 4 > size):
            by_key: dict[Hashable, list[RowT]] = {}
            scalar: list[RowT] = []
            for r in self._live_rows() + self._tail:
                key = self._key(r)
                if key is None:
                    scalar.append(r)
                else:
                    by_key.setdefault(key, []).append(r)
            groups = []
            for key, rows in by_key.items():
                if len(rows) < self.batch_min:  # too few to pay the group's numpy calls
                    scalar += rows
                else:
                    groups.append(self._group(rows, key))
            self._groups, self._tail, self._kept = groups, scalar, len(scalar)

    def _live_rows(self) -> list[RowT]:
        return [r for g in self._groups for r in g.live_rows()]
