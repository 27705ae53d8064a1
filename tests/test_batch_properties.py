"""Random sequences of operations on both batches, driven through a ``Tweener``, against a
reference computed row by row from closed forms (no batch code):

- rows added (``add``, ``add_many``) and removed between frames, seeks (``FollowerBatch``),
  pause / resume and ``time_scale`` of the Tweener, its ``max_dt``, and ``kill``;
- (a) every row's value equals its closed form to 1e-12: for a tween row the ease of its
  loop fraction at ``clock − added − delay`` (the ``Tween`` time model: a boundary shows the
  loop that ends there, a yoyo's odd loops mirrored, the end held once done); for a
  follower row on a straight line, ``L·f`` of its phase ``φ₀ + σ·(clock − t₀)/T``;
- (b) ids count up from 0 and are never reused, ``ids`` / ``index_of`` / ``finished`` /
  ``looped`` / ``loop_counts`` agree with the reference (loops by the batches' one rule:
  the boundaries strictly inside the time a row has moved through);
- (c) the same run on a stand-alone batch, each driven step cut in two, ends with the same
  values, the same finished ids and the same loop counts per id.

Frame times, scales, durations and speeds are dyadic, so every clock sum is exact and the
comparisons measure the batch maths, not the summation order."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib import easing
from tweenlib.batch import FollowerBatch, TweenBatch
from tweenlib.curves import LinearBezier
from tweenlib.tween import Tweener

L = 8.0
LINE = LinearBezier((0.0, 0.0), (L, 0.0))
EASES = ["linear", "in_quad", "out_cubic", "in_out_sine", "out_back"]

# coarse steps land on loop boundaries often; fine ones fall between them
coarse = st.integers(0, 6).map(lambda k: k / 4.0)
frame = st.tuples(
    st.just("frame"), st.one_of(coarse, coarse, st.integers(0, 48).map(lambda k: k / 32.0))
)
control = st.sampled_from([("pause",), ("resume",), ("scale", 0.5), ("scale", 2.0),
                           ("scale", 1.0), ("scale", 0.0)])  # fmt: skip
tween_row = st.tuples(
    st.sampled_from([-4.0, 0.0, 1.5, 100.0]),  # start
    st.sampled_from([0.0, 2.0, -50.0, 1e3]),  # end
    st.sampled_from([0.25, 0.5, 0.75, 1.0]),  # duration
    st.sampled_from(EASES),
    st.sampled_from([0.0, 0.0, 0.125, 0.5]),  # delay
    st.sampled_from([0, 1, 2, -1]),  # repeat
    st.booleans(),  # yoyo
)
follower_row = st.tuples(
    st.sampled_from([0.0, 2.0, 4.0, 8.0, -4.0, -8.0]),  # speed: legs of 4, 2 and 1 s
    st.sampled_from([0.0, 2.0, 4.5, L]),  # start
    st.sampled_from(["once", "loop", "pingpong"]),
)


def _ops(row: st.SearchStrategy[Any], seek: bool) -> st.SearchStrategy[list[Any]]:
    remove = st.tuples(st.just("remove"), st.integers(0, 99))
    one = [
        frame,
        frame,
        control,
        st.tuples(st.just("add"), row),
        st.tuples(st.just("add_many"), st.lists(row, min_size=1, max_size=3)),
        remove,
        remove,
        st.tuples(st.just("kill")),
    ]
    if seek:
        one.append(st.tuples(st.just("seek"), st.integers(0, 99), st.sampled_from([0.0, 2.0, L])))
    return st.lists(st.one_of(*one), min_size=1, max_size=14)


# -- the references ---------------------------------------------------------------------------
@dataclass
class TweenRef:
    start: float
    end: float
    c: float
    ease: str
    delay: float
    repeat: int
    yoyo: bool
    added: float

    def _u(self, now: float) -> float:
        return now - self.added - self.delay

    def value(self, now: float) -> float:
        u, c = self._u(now), self.c
        total = math.inf if self.repeat == -1 else (self.repeat + 1) * c
        if u <= 0.0:
            k, p = 0, 0.0
        elif u >= total:
            k, p = self.repeat, 1.0
        else:
            r = math.fmod(u, c)
            k = round((u - r) / c)
            if r == 0.0:  # a boundary shows the end of the loop that ends there
                k, r = k - 1, c
            p = r / c
        if self.yoyo and k % 2 == 1:
            p = 1.0 - p
        e = 0.0 if p == 0.0 else 1.0 if p == 1.0 else float(easing.get(self.ease)(p))
        return self.start + e * (self.end - self.start)

    def done(self, now: float) -> bool:
        return self.repeat != -1 and self._u(now) >= (self.repeat + 1) * self.c

    def begun(self, now: float) -> int:
        """Loops begun: boundaries ``j·c`` (``j >= 1``) strictly before ``u``."""
        u = self._u(now)
        if u <= 0.0:
            return 0
        r = math.fmod(u, self.c)
        j = round((u - r) / self.c) - (1 if r == 0.0 else 0)
        return j if self.repeat == -1 else min(j, self.repeat)


@dataclass
class FollowerRef:
    speed: float
    mode: str
    phi0: float
    t0: float
    laps_before: int = 0  # loops begun before the last rebase (a seek)
    was_done: bool = False  # done by a seek
    updated: bool = False  # an update ran since the row was added (done needs one)

    def phi(self, now: float) -> float:
        sign = 1.0 if self.speed > 0 else -1.0 if self.speed < 0 else 0.0
        phi = self.phi0 + sign * (now - self.t0) * abs(self.speed) / L
        return min(phi, 1.0) if self.mode == "once" else phi

    def distance(self, now: float) -> float:
        phi = self.phi(now)
        if self.mode == "once":
            return L * phi
        k = math.floor(phi)
        f = phi - k
        return L * (1.0 - f if self.mode == "pingpong" and k % 2 else f)

    def done(self, now: float) -> bool:
        """A "once" row whose end time an update reached (never at speed 0)."""
        if self.mode != "once" or self.speed == 0.0 or not self.updated:
            return self.was_done
        return self.was_done or self.phi(now) >= 1.0

    def begun(self, now: float) -> int:
        """Leg ends strictly between the start phase and the phase now (plus those begun
        before the last seek)."""
        if self.mode == "once":
            return 0
        lo, hi = sorted((self.phi0, self.phi(now)))
        return self.laps_before + max(0, math.ceil(hi) - math.floor(lo) - 1)

    def seek(self, now: float, d: float) -> None:
        """``seek_distance``: the phase on the current leg at fraction ``d / L``."""
        frac, phi = d / L, self.phi(now)
        self.laps_before = self.begun(now)
        if self.mode == "once":
            new = frac
        else:
            k = math.floor(phi)
            if phi == k and phi > 0.0 and frac == 1.0:  # at a leg end: that leg's end
                k -= 1
            new = k + (1.0 - frac if self.mode == "pingpong" and k % 2 else frac)
        self.phi0, self.t0 = new, now
        self.was_done = self.mode == "once" and new >= 1.0 and self.speed != 0.0


@dataclass
class Model:
    """The reference state: the live rows by id (in the order added), the clock, reports."""

    rows: dict[int, Any] = field(default_factory=dict)
    next_id: int = 0
    now: float = 0.0
    killed: bool = False
    finished: list[int] = field(default_factory=list)
    looped: dict[int, int] = field(default_factory=dict)
    #: What the batch reported over the whole run: finished ids, loop counts per id.
    all_finished: list[int] = field(default_factory=list)
    all_loops: dict[int, int] = field(default_factory=dict)


# -- running a sequence -----------------------------------------------------------------------
def _add(batch: Any, rows: list[Any], many: bool) -> Any:
    if isinstance(batch, TweenBatch):
        if not many:
            s, e, c, ease, d, r, y = rows[0]
            return batch.add(s, e, c, ease, delay=d, repeat=r, yoyo=y)
        cols = list(zip(*rows, strict=True))
        return batch.add_many(list(cols[0]), list(cols[1]), list(cols[2]), list(cols[3]),
                              delays=list(cols[4]), repeats=list(cols[5]),
                              yoyos=np.array(cols[6], dtype=bool))  # fmt: skip
    if not many:
        v, s, mode = rows[0]
        return batch.add(v, start=s, mode=mode)
    cols = list(zip(*rows, strict=True))
    return batch.add_many(list(cols[0]), start=list(cols[1]), mode=list(cols[2]))


def _reference(row: Any, now: float) -> Any:
    if len(row) == 7:
        return TweenRef(*row, added=now)
    speed, start, mode = row
    return FollowerRef(speed, mode, start / L, now)


def _valid(row: Any) -> bool:
    return len(row) == 7 or not (row[2] == "once" and row[0] < 0.0)


def _step(model: Model, batch: Any, step: float) -> None:
    """The model's side of one update of the batch by ``step``; the batch's reports of it
    are added to the run's totals."""
    before, model.now = model.now, model.now + step
    was = {i: r.done(before) for i, r in model.rows.items()}
    for r in model.rows.values():
        r.updated = True
    model.finished = sorted(i for i, r in model.rows.items() if r.done(model.now) and not was[i])
    model.looped = {i: r.begun(model.now) - r.begun(before) for i, r in model.rows.items()}
    model.looped = {i: n for i, n in model.looped.items() if n > 0}
    model.all_finished += batch.finished.tolist()
    for i, n in zip(batch.looped.tolist(), batch.loop_counts.tolist(), strict=True):
        model.all_loops[i] = model.all_loops.get(i, 0) + n


def _run(make: Any, ops: list[Any], max_dt: float | None, driven: bool) -> tuple[Any, Model]:
    """Run ``ops`` on a batch (in a Tweener, or stand-alone with every step cut in two) and
    on the model, checking (a) and (b) after every operation; return both."""
    batch, model = make(), Model()
    tweener = Tweener(max_dt=max_dt)
    paused, scale = False, 1.0
    if driven:
        tweener.add(batch)
    for op in ops:
        kind = op[0]
        if kind == "frame":
            dt = op[1] if max_dt is None else min(op[1], max_dt)
            step = 0.0 if paused else dt * scale
            if driven:
                tweener.update(op[1])
                if step > 0.0 and not model.killed:
                    _step(model, batch, step)
            elif step > 0.0 and not model.killed:
                for _ in range(2):  # (c): the step cut in two
                    batch.update(step / 2.0)
                    _step(model, batch, step / 2.0)
        elif kind == "pause":
            paused = True
            tweener.pause()
        elif kind == "resume":
            paused = False
            tweener.resume()
        elif kind == "scale":
            scale = op[1]
            tweener.time_scale = scale
        elif kind in ("add", "add_many"):
            rows = [op[1]] if kind == "add" else op[1]
            if model.killed:
                with pytest.raises(RuntimeError, match="killed"):
                    _add(batch, rows, kind == "add_many")
                continue
            if not all(_valid(r) for r in rows):
                with pytest.raises(ValueError):
                    _add(batch, rows, kind == "add_many")
                continue
            got = _add(batch, rows, kind == "add_many")
            ids = [got] if kind == "add" else got.tolist()
            assert ids == list(range(model.next_id, model.next_id + len(rows)))  # (b)
            for i, row in zip(ids, rows, strict=True):
                model.rows[i] = _reference(row, model.now)
            model.next_id += len(rows)
            continue  # (read after the next operation: rows stored, not placed, meanwhile)
        elif kind == "remove" and model.rows:
            gone = list(model.rows)[op[1] % len(model.rows)]
            batch.remove(gone)
            del model.rows[gone]
            assert gone not in batch
        elif kind == "seek" and model.rows:
            row_id = list(model.rows)[op[1] % len(model.rows)]
            batch.seek_distance(row_id, op[2])
            model.rows[row_id].seek(model.now, op[2])
        elif kind == "kill":
            if driven:
                tweener.kill()
            else:
                batch.kill()
            model.killed = True
        _check(batch, model)
    return batch, model


def _check(batch: Any, model: Model) -> None:
    live = list(model.rows)
    assert sorted(batch.ids.tolist()) == live and len(batch) == len(live)  # (b)
    if isinstance(batch, FollowerBatch) or len(batch) < 2:
        assert batch.ids.tolist() == live  # rows in the order added (a TweenBatch buckets)
    if live:
        at = batch.index_of(np.array(live))
        assert at.tolist() == [batch.index_of(i) for i in live]
        assert (batch.ids[at] == np.array(live)).all()
        if isinstance(batch, TweenBatch):
            got = batch.values[at, 0]
            want = [r.value(model.now) for r in model.rows.values()]
            scale = [max(1.0, abs(r.start), abs(r.end)) for r in model.rows.values()]
        else:
            got = batch.distances[at]
            want = [r.distance(model.now) for r in model.rows.values()]
            scale = [L] * len(live)
            assert batch.positions[at, 1].tolist() == [0.0] * len(live)
            assert np.abs(batch.positions[at, 0] - got).max() <= 1e-12 * L
        assert np.abs(got - np.array(want)).max() <= 1e-12 * max(scale)  # (a)
        assert batch.done[at].tolist() == [r.done(model.now) for r in model.rows.values()]
    if not model.killed:
        assert batch.finished.tolist() == model.finished  # (b)
        # (a row removed after the update is still named, until the next update)
        reported = dict(zip(batch.looped.tolist(), batch.loop_counts.tolist(), strict=True))
        assert reported == model.looped


def _same_end(make: Any, ops: list[Any], max_dt: float | None) -> None:
    """(a) and (b) driven by a Tweener and stand-alone with every step cut in two, then (c):
    both runs end alike."""
    driven, one = _run(make, ops, max_dt, driven=True)
    alone, two = _run(make, ops, max_dt, driven=False)
    assert driven.ids.tolist() == alone.ids.tolist()
    assert sorted(one.all_finished) == sorted(two.all_finished)
    assert one.all_loops == two.all_loops
    if len(driven):
        ids = np.sort(driven.ids)
        a, b = driven.index_of(ids), alone.index_of(ids)
        if isinstance(driven, TweenBatch):
            assert np.abs(driven.values[a] - alone.values[b]).max() <= 1e-12 * 1e3
        else:
            assert np.abs(driven.positions[a] - alone.positions[b]).max() <= 1e-12 * L


@given(_ops(tween_row, seek=False), st.sampled_from([None, 0.25, 0.5]))
def test_tween_batch_against_closed_forms(ops: list[Any], max_dt: float | None) -> None:
    _same_end(TweenBatch, ops, max_dt)


@given(_ops(follower_row, seek=True), st.sampled_from([None, 0.25, 0.5]))
def test_follower_batch_against_closed_forms(ops: list[Any], max_dt: float | None) -> None:
    _same_end(lambda: FollowerBatch(LINE), ops, max_dt)


def test_rows_added_then_an_earlier_row_removed_before_a_read_are_placed() -> None:
    """The rows stored since the last placing stay the store's suffix through a removal
    (the path a random run reaches only now and then)."""
    _same_end(lambda: FollowerBatch(LINE), [("add", (2.0, 4.5, "loop")), ("frame", 0.5),
              ("add_many", [(4.0, 2.0, "once"), (-4.0, 8.0, "pingpong")]), ("remove", 0),
              ("frame", 0.25)], None)  # fmt: skip
