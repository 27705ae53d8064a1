"""The driving protocol and the row-id model, the same on both batches.

Every test runs on a :class:`TweenBatch` and a :class:`FollowerBatch` alike (the ``kind``
fixture): the semantics are shared, so are the tests.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tweenlib.batch import Driven, FollowerBatch, TweenBatch
from tweenlib.curves import LinearBezier

LINE = LinearBezier((0.0, 0.0), (8.0, 0.0))
Batch = TweenBatch | FollowerBatch


class Kind:
    """How to make a batch and add rows to it, per batch type (durations and speeds are
    chosen so row ``i`` of ``add_rows(batch, m)`` ends at ``1 + i`` seconds)."""

    def __init__(
        self,
        name: str,
        make: Callable[[], Batch],
        add_one: Callable[[Any], int],
        add_rows: Callable[[Any, int], np.ndarray],
        state: Callable[[Any], list[Any]],
    ) -> None:
        self.name, self.make, self.add_one, self.add_rows, self.state = (
            name,
            make,
            add_one,
            add_rows,
            state,
        )

    def __repr__(self) -> str:
        return self.name


def _tween_state(b: TweenBatch) -> list[Any]:
    return [b.values.tolist(), b.ids.tolist(), b.done.tolist(), b.time, len(b)]


def _follow_state(b: FollowerBatch) -> list[Any]:
    return [b.positions.tolist(), b.ids.tolist(), b.done.tolist(), b.time, len(b)]


KINDS = [
    Kind(
        "TweenBatch",
        lambda: TweenBatch(),
        lambda b: b.add(0.0, 8.0, 1.0),
        lambda b, m: b.add_many(np.zeros(m), 8.0, 1.0 + np.arange(m)),
        _tween_state,
    ),
    Kind(
        "FollowerBatch",
        lambda: FollowerBatch(LINE),
        lambda b: b.add(8.0),
        lambda b, m: b.add_many(8.0 / (1.0 + np.arange(m))),
        _follow_state,
    ),
]


@pytest.fixture(params=KINDS, ids=repr)
def kind(request: pytest.FixtureRequest) -> Kind:
    k: Kind = request.param
    return k


class Driver:
    """A stand-in for a Tweener: it binds batches and drives them (public protocol only)."""

    def __init__(self) -> None:
        self.batches: list[Driven] = []

    def add(self, batch: Driven) -> None:
        batch.bind(self)
        self.batches.append(batch)

    def update(self, dt: float) -> None:
        for b in self.batches:
            b.drive(dt, self)


class TestDriving:
    def test_a_batch_is_driven(self, kind: Kind) -> None:
        assert isinstance(kind.make(), Driven)

    def test_unbound_at_first(self, kind: Kind) -> None:
        b = kind.make()
        assert b.driver is None and not b.killed

    def test_bind_drive_equals_update(self, kind: Kind) -> None:
        alone, driven = kind.make(), kind.make()
        kind.add_rows(alone, 4)
        kind.add_rows(driven, 4)
        d = Driver()
        d.add(driven)
        assert driven.driver is d
        for dt in (0.25, 0.0, 0.5, 1.5, 3.0):
            alone.update(dt)
            d.update(dt)
            assert kind.state(alone) == kind.state(driven)
            assert alone.finished.tolist() == driven.finished.tolist()
            assert alone.looped.tolist() == driven.looped.tolist()

    def test_bind_twice_to_the_same_refused(self, kind: Kind) -> None:
        b, d = kind.make(), Driver()
        b.bind(d)
        with pytest.raises(ValueError, match="already added"):
            b.bind(d)
        assert b.driver is d

    def test_bind_to_another_refused(self, kind: Kind) -> None:
        b, d, other = kind.make(), Driver(), Driver()
        kind.add_rows(b, 2)
        b.bind(d)
        before = kind.state(b)
        with pytest.raises(ValueError, match="already belongs to another Tweener"):
            b.bind(other)
        assert b.driver is d and kind.state(b) == before
        with pytest.raises(RuntimeError, match="driven by"):
            b.drive(0.5, other)
        assert kind.state(b) == before

    def test_bind_none_refused(self, kind: Kind) -> None:
        b = kind.make()
        with pytest.raises(TypeError, match=r"driver must be .* got None"):
            b.bind(None)
        assert b.driver is None

    def test_update_while_bound_refused(self, kind: Kind) -> None:
        b, d = kind.make(), Driver()
        kind.add_rows(b, 2)
        b.update(0.25)
        finished = b.finished.tolist()
        b.bind(d)
        before = kind.state(b)
        with pytest.raises(RuntimeError, match=r"driven by its Tweener .*update that"):
            b.update(0.5)
        assert kind.state(b) == before and b.finished.tolist() == finished

    def test_drive_unbound_refused(self, kind: Kind) -> None:
        b = kind.make()
        kind.add_rows(b, 2)
        before = kind.state(b)
        with pytest.raises(RuntimeError, match="not bound"):
            b.drive(0.5, Driver())
        with pytest.raises(RuntimeError, match="not bound"):
            b.drive(0.5, None)
        assert kind.state(b) == before

    def test_unbind(self, kind: Kind) -> None:
        b, d, other = kind.make(), Driver(), Driver()
        b.unbind(d)  # unbound: a no-op
        b.bind(d)
        b.unbind(other)  # another driver: a no-op
        assert b.driver is d
        b.unbind(d)
        assert b.driver is None
        b.update(0.5)  # stand-alone again
        b.bind(other)  # and free to go elsewhere
        assert b.driver is other

    def test_drive_checks_dt(self, kind: Kind) -> None:
        b, d = kind.make(), Driver()
        kind.add_rows(b, 2)
        b.bind(d)
        before = kind.state(b)
        with pytest.raises(ValueError, match=r"dt must be >= 0, got -1"):
            b.drive(-1.0, d)
        with pytest.raises(TypeError, match="dt must be a real number"):
            b.drive("x", d)
        assert kind.state(b) == before


class TestKill:
    def test_kill_stops_for_good(self, kind: Kind) -> None:
        b = kind.make()
        kind.add_rows(b, 3)
        b.update(1.0)
        assert b.finished.tolist() == [0]
        b.kill()
        assert b.killed
        before = kind.state(b)
        b.update(5.0)
        assert kind.state(b) == before  # still readable, unchanged
        assert b.finished.tolist() == b.looped.tolist() == b.loop_counts.tolist() == []
        b.kill()  # idempotent
        assert b.killed

    def test_killed_drive_does_nothing(self, kind: Kind) -> None:
        b, d = kind.make(), Driver()
        kind.add_rows(b, 3)
        d.add(b)
        b.kill()
        before = kind.state(b)
        d.update(5.0)
        assert kind.state(b) == before and b.driver is d  # the driver unbinds it
        b.unbind(d)
        assert b.driver is None

    def test_killed_still_checks_dt(self, kind: Kind) -> None:
        b = kind.make()
        b.kill()
        with pytest.raises(ValueError, match="dt must be finite"):
            b.update(float("nan"))

    def test_killed_refuses_rows(self, kind: Kind) -> None:
        b = kind.make()
        ids = kind.add_rows(b, 2)
        b.kill()
        before = kind.state(b)
        with pytest.raises(RuntimeError, match=r"add\(\) on a killed"):
            kind.add_one(b)
        with pytest.raises(RuntimeError, match=r"add_many\(\) on a killed"):
            kind.add_rows(b, 2)
        assert kind.state(b) == before
        b.remove(ids[0])  # removing is still allowed
        assert len(b) == 1

    def test_killed_cannot_be_bound(self, kind: Kind) -> None:
        b = kind.make()
        b.kill()
        with pytest.raises(ValueError, match="killed"):
            b.bind(Driver())
        assert b.driver is None


class TestIds:
    def test_ids_count_up_and_are_never_reused(self, kind: Kind) -> None:
        b = kind.make()
        first = kind.add_rows(b, 3)
        assert first.dtype == np.int64 and first.tolist() == [0, 1, 2]
        assert kind.add_one(b) == 3
        b.remove(first)
        assert kind.add_one(b) == 4
        assert sorted(b.ids.tolist()) == [3, 4] and b.ids.dtype == np.int64
        assert len(b) == 2

    def test_refused_add_takes_no_id(self, kind: Kind) -> None:
        b = kind.make()
        kind.add_one(b)
        with pytest.raises(ValueError, match="finite"):
            if isinstance(b, FollowerBatch):
                b.add_many([float("nan")])
            else:
                b.add_many([float("nan")], 1.0, 1.0)
        assert kind.add_one(b) == 1

    def test_index_of_shapes(self, kind: Kind) -> None:
        b = kind.make()
        ids = kind.add_rows(b, 4)
        for scalar in (int(ids[2]), ids[2], np.asarray(ids[2])):
            row = b.index_of(scalar)
            assert type(row) is int and int(b.ids[row]) == 2
        rows = b.index_of(ids)
        assert rows.dtype == np.int64 and rows.shape == (4,)
        assert b.ids[rows].tolist() == ids.tolist()
        assert b.index_of([]).tolist() == [] and b.index_of([]).dtype == np.int64
        assert b.index_of([[1, 2]]).shape == (2,)  # flat, whatever the shape given

    def test_index_of_errors(self, kind: Kind) -> None:
        b = kind.make()
        ids = kind.add_rows(b, 3)
        b.remove(ids[1])
        msg = "is not a row of this batch (never added, or removed)"
        with pytest.raises(ValueError, match=r"^id = 1 " + re.escape(msg)):
            b.index_of(1)
        with pytest.raises(ValueError, match=r"^ids\[1\] = 7 " + re.escape(msg)):
            b.index_of([0, 7])
        with pytest.raises(TypeError, match="ids must be integer row ids"):
            b.index_of([0.5])
        with pytest.raises(TypeError, match="id must be integer row ids"):
            b.index_of(True)

    def test_remove_errors_change_nothing(self, kind: Kind) -> None:
        b = kind.make()
        ids = kind.add_rows(b, 3)
        before = kind.state(b)
        with pytest.raises(ValueError, match=r"^id = 9 is not a row"):
            b.remove(9)
        with pytest.raises(ValueError, match=r"^ids\[1\] = 9 is not a row"):
            b.remove([0, 9])
        with pytest.raises(ValueError, match=r"ids\[2\] = 0 is given twice"):
            b.remove([0, 1, 0])
        assert kind.state(b) == before
        assert all(int(i) in b for i in ids)

    def test_contains(self, kind: Kind) -> None:
        b = kind.make()
        ids = kind.add_rows(b, 2)
        b.remove(ids[0])
        assert 1 in b and np.int64(1) in b
        for other in (0, 2, -1, 2**70, True, 1.0, "1", None):
            assert other not in b

    def test_reports_survive_removal_until_the_next_update(self, kind: Kind) -> None:
        b = kind.make()
        ids = kind.add_rows(b, 3)
        b.update(2.0)
        assert b.finished.tolist() == [0, 1] and b.finished.dtype == np.int64
        b.remove(ids[:2])
        kind.add_one(b)
        assert b.finished.tolist() == [0, 1]  # what happened in that update
        b.update(0.0)
        assert b.finished.tolist() == []
        assert b.looped.dtype == b.loop_counts.dtype == np.int64

    def test_capacity_and_id_index_stay_bounded(self, kind: Kind) -> None:
        b = kind.make()
        for _ in range(50):
            ids = kind.add_rows(b, 20)
            b.remove(ids)
        assert len(b) == 0
        assert b.capacity <= 64 and b.id_index_size <= 64


# (one operation: add m rows, add one row, or remove the rows at these positions of ids)
_OPS = st.lists(
    st.one_of(
        st.tuples(st.just("many"), st.integers(0, 5)),
        st.tuples(st.just("one"), st.just(1)),
        st.tuples(st.just("remove"), st.integers(0, 2**16)),
        st.tuples(st.just("update"), st.sampled_from([0.0, 0.5, 1.25])),
    ),
    max_size=25,
)


@settings(max_examples=60, deadline=None)
@given(_OPS)
def test_one_id_per_object_across_both_batches(ops: list[tuple[str, Any]]) -> None:
    """The same adds and removals on both batches hand out the same ids, live sets and
    lookups: a game can keep one id per enemy for its tween row and its follower row."""
    pair = [k.make() for k in KINDS]
    for op, arg in ops:
        got = []
        for k, b in zip(KINDS, pair, strict=True):
            if op == "many":
                got.append(k.add_rows(b, arg).tolist())
            elif op == "one":
                got.append([k.add_one(b)])
            elif op == "remove" and len(b):
                live = np.sort(b.ids)
                b.remove(live[arg % live.size :: 3])
            elif op == "update":
                b.update(arg)
        assert got == [] or got[0] == got[1]
        live = [np.sort(b.ids).tolist() for b in pair]
        assert live[0] == live[1] and len(pair[0]) == len(pair[1])
        if live[0]:
            for b in pair:
                assert b.ids[b.index_of(live[0])].tolist() == live[0]
