"""``looped`` and ``loop_counts`` mean the same in both batches (the rule in
``tweenlib.batch._driven``'s row-id section): a row is named by the update in which its
next loop begins, as a ``Tween``'s ``on_repeat`` fires; an update ending exactly on a loop
boundary does not name it, the next update that moves it on does, and the counts add up to
the same total per id however the time is cut into updates."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from tweenlib.batch import FollowerBatch, TweenBatch
from tweenlib.curves import LinearBezier
from tweenlib.tween import Tween

LINE = LinearBezier((0.0, 0.0), (8.0, 0.0))  # length 8: at speed 4 a leg takes 2 s

# Dyadic frame times add up without rounding, so landing exactly on a boundary is exact.
dyadic = st.integers(0, 24).map(lambda k: k / 8.0)


def _reports(batch: TweenBatch | FollowerBatch) -> dict[int, int]:
    return dict(zip(batch.looped.tolist(), batch.loop_counts.tolist(), strict=True))


# -- an update landing exactly on the boundary --------------------------------------------
def test_tween_row_landing_on_a_boundary_is_named_when_the_next_loop_begins() -> None:
    batch = TweenBatch()
    row = batch.add(0.0, 100.0, 2.0, repeat=-1)
    fired: list[int] = []
    tween = Tween(0.0, 100.0, 2.0, repeat=-1, on_repeat=lambda: fired.append(1))
    batch.update(2.0)
    tween.update(2.0)
    assert batch.value_of(row) == (100.0,)  # the end of the loop that ends there
    assert _reports(batch) == {} and fired == []
    batch.update(0.5)
    tween.update(0.5)
    assert batch.value_of(row) == (25.0,)
    assert _reports(batch) == {row: 1} and fired == [1]


def test_follower_row_landing_on_a_lap_end_is_named_when_the_next_lap_begins() -> None:
    batch = FollowerBatch(LINE)
    ids = batch.add_many([4.0, 4.0, -4.0], mode=["loop", "pingpong", "loop"], start=[0, 0, 8])
    batch.update(2.0)  # each row exactly on a lap end or turn
    assert _reports(batch) == {}
    assert batch.positions[:, 0].tolist() == [0.0, 8.0, 0.0]  # PathFollower's points there
    batch.update(0.0)  # a step of 0 moves nothing on
    assert _reports(batch) == {}
    batch.update(0.5)
    assert _reports(batch) == {int(i): 1 for i in ids}
    assert batch.positions[:, 0].tolist() == [2.0, 6.0, 6.0]
    batch.update(0.5)
    assert _reports(batch) == {}


def test_a_follower_standing_on_a_lap_end_is_named_when_it_moves_on() -> None:
    batch = FollowerBatch(LINE)
    row = batch.add(4.0, mode="loop")
    batch.update(2.0)
    batch.set_speed(row, 0.0)
    batch.update(1.0)  # still on the lap end: its next lap has not begun
    assert _reports(batch) == {}
    batch.set_speed(row, 4.0)
    batch.update(0.25)
    assert _reports(batch) == {row: 1}


def test_a_jump_reports_nothing_and_drops_the_lap_not_begun() -> None:
    batch = FollowerBatch(LINE)
    row = batch.add(4.0, mode="loop")
    batch.update(2.0)
    batch.seek_distance(row, 4.0)  # (a seek reports nothing, as PathFollower's)
    batch.update(0.25)
    assert _reports(batch) == {}


def test_both_batches_name_the_same_ids_in_the_same_updates() -> None:
    """A tween of period 2 and a follower of lap time 2, added in the same order, get the
    same id and are named in the same updates, boundaries landed on exactly included."""
    tweens, followers = TweenBatch(), FollowerBatch(LINE)
    for delay in (0.0, 0.5):
        tweens.add(0.0, 1.0, 2.0, delay=delay, repeat=-1)
    followers.add_many([4.0, 4.0], mode=["loop", "pingpong"])
    tweens.add(0.0, 1.0, 2.0, repeat=-1, yoyo=True)
    followers.add(4.0, mode="pingpong", start=0.0)
    for dt in [1.0, 1.0, 0.5, 0.5, 2.0, 0.25, 1.75, 4.0, 0.0, 3.0]:
        tweens.update(dt)
        followers.update(dt)
        expected = {0: None, 2: None}  # (row 1 is delayed: its boundaries differ)
        got_t, got_f = _reports(tweens), _reports(followers)
        assert {i: got_t.get(i) for i in expected} == {i: got_f.get(i) for i in expected}


# -- the same total time split differently ------------------------------------------------
def _tween_loops_begun(elapsed: float, delay: float, duration: float, repeat: int) -> int:
    """Closed form: the boundaries ``j·duration`` (``j >= 1``) strictly before ``elapsed −
    delay`` (a loop begins just past its boundary), at most ``repeat`` of them."""
    u = elapsed - delay
    begun = max(0, math.ceil(u / duration) - 1) if u > 0.0 else 0
    return begun if repeat == -1 else min(begun, repeat)


def _follower_laps_begun(phi0: float, phi: float) -> int:
    """Closed form: the leg ends (integers) strictly between the start phase and the phase
    now; one landed on exactly has not begun its next leg yet."""
    lo, hi = min(phi0, phi), max(phi0, phi)
    return max(0, math.ceil(hi) - math.floor(lo) - 1)


@given(st.lists(dyadic, min_size=1, max_size=10))
def test_the_same_time_split_differently_gives_the_same_loops(dts: list[float]) -> None:
    total = math.fsum(dts)
    tween_rows = [(0.0, 2.0, -1), (0.5, 1.0, -1), (0.25, 0.5, 3), (0.0, 0.75, 2)]
    follower_rows = [(4.0, 0.0, "loop"), (4.0, 8.0, "loop"), (-4.0, 2.0, "loop"),
                     (4.0, 0.0, "pingpong"), (-2.0, 8.0, "pingpong")]  # fmt: skip
    whole_t, split_t = TweenBatch(), TweenBatch()
    whole_f, split_f = FollowerBatch(LINE), FollowerBatch(LINE)
    for b in (whole_t, split_t):
        for delay, duration, repeat in tween_rows:
            b.add(0.0, 1.0, duration, delay=delay, repeat=repeat)
    for b in (whole_f, split_f):
        for speed, start, mode in follower_rows:
            b.add(speed, start=start, mode=mode)
    counts_t = np.zeros(len(tween_rows), dtype=np.int64)
    counts_f = np.zeros(len(follower_rows), dtype=np.int64)
    for dt in dts:
        split_t.update(dt)
        split_f.update(dt)
        counts_t[split_t.looped] += split_t.loop_counts
        counts_f[split_f.looped] += split_f.loop_counts
        assert split_t.looped.tolist() == sorted(set(split_t.looped.tolist()))
    whole_t.update(total)
    whole_f.update(total)
    once_t = np.zeros_like(counts_t)
    once_f = np.zeros_like(counts_f)
    once_t[whole_t.looped] = whole_t.loop_counts
    once_f[whole_f.looped] = whole_f.loop_counts
    assert (
        counts_t.tolist()
        == once_t.tolist()
        == [_tween_loops_begun(total, d, c, r) for d, c, r in tween_rows]
    )
    assert (
        counts_f.tolist()
        == once_f.tolist()
        == [
            _follower_laps_begun(start / 8.0, start / 8.0 + speed / 8.0 * total)
            for speed, start, _ in follower_rows
        ]
    )
