"""TweenBatch: row by row against Tween, split invariance, exact ends, reports, rows, errors."""

from __future__ import annotations

import itertools
import math
from typing import Any

import numpy as np
import pytest
import pytweening
from hypothesis import example, given
from hypothesis import strategies as st

from tweenlib import easing
from tweenlib.batch import TweenBatch
from tweenlib.batch._phase import locate, loop_origin, split, two_product
from tweenlib.interpolate import lerp_color
from tweenlib.tween import Tween

EASES = [*easing.names(), "steps(4, jump-start)", "cubic-bezier(.3, -.4, .6, 1.4)"]

# --- random rows ------------------------------------------------------------------------
coord = st.floats(-1000.0, 1000.0, allow_nan=False)
timing = st.one_of(st.just(0.0), st.floats(0.01, 2.0), st.integers(1, 16).map(lambda n: n / 8))
row = st.fixed_dictionaries(
    {
        "start": st.tuples(coord, coord),
        "end": st.tuples(coord, coord),
        "duration": timing,
        "ease": st.sampled_from(EASES),
        "delay": st.one_of(st.just(0.0), timing),
        "repeat": st.integers(-1, 4),
        "yoyo": st.booleans(),
    }
).filter(lambda r: not (r["repeat"] == -1 and r["duration"] == 0.0))
frames = st.lists(
    st.one_of(st.just(1 / 60), st.just(0.0), st.floats(0.0, 3.0), st.just(1 / 8)),
    min_size=1,
    max_size=25,
)


def _pair(rows: list[dict[str, Any]]) -> tuple[TweenBatch, list[int], list[Tween]]:
    batch = TweenBatch(width=2, capacity=4)
    ids, tweens = [], []
    for r in rows:
        kw = {k: r[k] for k in ("delay", "repeat", "yoyo")}
        ids.append(batch.add(r["start"], r["end"], r["duration"], r["ease"], **kw))
        tweens.append(Tween(r["start"], r["end"], r["duration"], r["ease"], **kw))
    return batch, ids, tweens


def _counted(rows: list[dict[str, Any]]) -> tuple[TweenBatch, list[int], list[Tween], Any]:
    """:func:`_pair` with each Tween counting its ``on_repeat`` and ``on_complete`` calls
    (``counts[j] = [repeats, completes]``, zeroed by the caller each frame)."""
    batch = TweenBatch(width=2, capacity=4)
    ids, tweens, counts = [], [], []
    for r in rows:
        kw = {k: r[k] for k in ("delay", "repeat", "yoyo")}
        ids.append(batch.add(r["start"], r["end"], r["duration"], r["ease"], **kw))
        n = [0, 0]

        def repeat(n: list[int] = n) -> None:
            n[0] += 1

        def complete(n: list[int] = n) -> None:
            n[1] += 1

        tweens.append(Tween(r["start"], r["end"], r["duration"], r["ease"], on_repeat=repeat,
                            on_complete=complete, **kw))  # fmt: skip
        counts.append(n)
    return batch, ids, tweens, counts


def _frames_agree(rows: list[dict[str, Any]], dts: list[float]) -> None:
    """After every update each row shows its Tween's value (1e-12) and done flag, and
    ``looped``/``loop_counts``/``finished`` name exactly the rows whose Tween fired
    ``on_repeat`` (that many times) and ``on_complete`` in that update."""
    batch, ids, tweens, counts = _counted(rows)
    for dt in dts:
        batch.update(dt)
        done = batch.done
        repeats, completes = {}, []
        for i, tw, n in zip(ids, tweens, counts, strict=True):
            n[:] = [0, 0]
            tw.update(dt)
            assert _close(batch.value_of(i), tw.value), (i, batch.time, batch.value_of(i), tw)
            assert done[batch.index_of(i)] == tw.done
            if n[0]:
                repeats[i] = n[0]
            if n[1]:
                completes.append(i)
        assert dict(zip(batch.looped.tolist(), batch.loop_counts.tolist(), strict=True)) == repeats
        assert batch.finished.tolist() == completes


def _close(a: Any, b: Any, tol: float = 1e-12) -> bool:
    scale = max(1.0, *(abs(x) for x in b))
    return all(abs(x - y) <= tol * scale for x, y in zip(a, b, strict=True))


def _row(duration: float, repeat: int, yoyo: bool = False) -> dict[str, Any]:
    return {"start": (1.0, 2.0), "end": (5.0, -3.0), "duration": duration, "ease": "linear",
            "delay": 0.0, "repeat": repeat, "yoyo": yoyo}  # fmt: skip


# Five plays of 0.010000000000000002 s end 1 ulp after three frames of 1/60 s (0.05): the
# time is within loop-end dust of the end, so the end shows, but the Tween is not done yet.
_ULP_SHORT = [_row(0.010000000000000002, 4), _row(math.nextafter(0.0125, 1.0), 3, yoyo=True)]


@given(st.lists(row, min_size=1, max_size=12), frames)
@example(_ULP_SHORT, [1 / 60] * 3 + [5e-324, 1 / 60])
@example([_row(0.125, 3), _row(0.125, 2, yoyo=True)], [0.125, 0.125, 0.0, 0.0625, 0.1875])
def test_rows_equal_tweens_frame_by_frame(rows: list[dict[str, Any]], dts: list[float]) -> None:
    """Every row shows its Tween's value and done flag after every update (1e-12), exact
    loop boundaries included (1/8 s frames land on them), and the reports name the rows
    whose Tween fired on_repeat and on_complete."""
    _frames_agree(rows, dts)


# --- exact loop boundaries (issue #11: a boundary shows the loop that ended there) -------
# Durations, delays and frames that are multiples of 2**-6 s: every sum is exact, so the
# clock lands on k × duration exactly, again and again.
dyadic = st.integers(1, 64).map(lambda n: n / 64)
boundary_row = st.fixed_dictionaries(
    {
        "start": st.tuples(coord, coord),
        "end": st.tuples(coord, coord),
        "duration": st.one_of(st.sampled_from([0.125, 0.25, 0.5, 1.0]), dyadic),
        "ease": st.sampled_from(EASES),
        "delay": st.one_of(st.just(0.0), dyadic),
        "repeat": st.integers(-1, 5),
        "yoyo": st.booleans(),
    }
)
boundary_frames = st.lists(
    st.one_of(st.sampled_from([0.0, 0.0625, 0.125, 0.25, 0.5, 1.0]), dyadic.map(lambda x: 2 * x)),
    min_size=1,
    max_size=30,
)


@given(st.lists(boundary_row, min_size=1, max_size=8), boundary_frames)
@example([_row(0.25, 3, yoyo=True), _row(0.5, -1)], [0.25, 0.25, 0.0, 0.25, 0.25, 0.5])
def test_rows_equal_tweens_on_exact_boundaries(
    rows: list[dict[str, Any]], dts: list[float]
) -> None:
    """Frames landing exactly on k × duration: values, done, looped/loop_counts (crossed
    when the next loop begins, as on_repeat) and finished equal the Tween's."""
    _frames_agree(rows, dts)


def test_a_repeating_row_reads_its_end_at_exactly_one_loop() -> None:
    """0 → 100 repeating reads 100 at exactly 1 loop (not 0), as Tween, GSAP, tween.js and
    DOTween; the loop is counted when the next one begins, with on_repeat."""
    batch = TweenBatch()
    row = batch.add(0.0, 100.0, 1.0, repeat=2)
    batch.update(1.0)
    assert batch.value_of(row) == (100.0,) and batch.looped.size == 0
    batch.update(0.0)
    assert batch.value_of(row) == (100.0,) and batch.looped.size == 0
    batch.update(0.25)
    assert batch.value_of(row) == (25.0,) and batch.looped.tolist() == [row]
    batch.update(0.75)  # t = 2: the end of loop 1
    assert batch.value_of(row) == (100.0,) and batch.looped.size == batch.finished.size == 0
    batch.update(1.0)  # t = 3: the end of the last loop
    assert batch.value_of(row) == (100.0,) and batch.loop_counts.tolist() == [1]
    assert batch.finished.tolist() == [row] and batch.done.tolist() == [True]


def test_a_yoyo_row_reads_100_at_one_loop_and_0_at_two() -> None:
    """A 0 → 100 yoyo reads 100 at exactly 1 loop and 0 at exactly 2; ends exact to the bit,
    also for a cycle c with c·(1/c) < 1 and ends whose blend start + (end − start) misses."""
    batch = TweenBatch()
    yoyo = batch.add(0.0, 100.0, 1.0, "in_out_cubic", repeat=-1, yoyo=True)
    odd = batch.add(0.2, 0.9, 49.0, "out_back", repeat=-1)  # 49·(1/49) < 1; 0.2 + 0.7 ≠ 0.9
    assert 49.0 * (1.0 / 49.0) < 1.0 and 0.2 + (0.9 - 0.2) != 0.9
    batch.update(1.0)
    assert batch.value_of(yoyo) == (100.0,)
    batch.update(1.0)
    assert batch.value_of(yoyo) == (0.0,) and batch.loop_counts.tolist() == [1]
    batch.update(47.0)
    assert batch.value_of(odd) == (0.9,) and batch.value_of(yoyo) == (100.0,)
    batch.update(49.0)  # t = 98: the end of the odd row's loop 1, the yoyo's loop 97
    assert batch.value_of(odd) == (0.9,) and batch.value_of(yoyo) == (0.0,)


def test_loop_options_the_batch_lacks_are_refused() -> None:
    """repeat_delay, loop modes and yoyo_ease are Tween options a batch row does not have:
    add and add_many refuse them by name (never ignore them) and add nothing."""
    batch = TweenBatch()
    for option in ({"repeat_delay": 0.5}, {"loop": "incremental"}, {"yoyo_ease": "in_quad"}):
        name = next(iter(option))
        with pytest.raises(TypeError, match=f"unexpected keyword argument '{name}'"):
            batch.add(0.0, 1.0, 1.0, repeat=2, **option)
        plural = {f"{name}s": next(iter(option.values()))}
        with pytest.raises(TypeError, match=f"unexpected keyword argument '{name}s'"):
            batch.add_many([0.0], 1.0, 1.0, repeats=2, **plural)
    assert len(batch) == 0


def test_loop_end_dust_shows_the_end_and_begins_no_loop() -> None:
    """A time within loop-end dust below k loops shows the end of loop k − 1 (the Tween's
    rule); the loop is counted once time passes the boundary."""
    c = 0.1
    t = math.nextafter(3 * c, 0.0)  # 3·0.1 rounds above 0.3: this is within dust below it
    batch = TweenBatch()
    row = batch.add(0.0, 100.0, c, repeat=-1)
    tw = Tween(0.0, 100.0, c, repeat=-1)
    batch.update(t)
    tw.update(t)
    assert batch.value_of(row) == (tw.value,) == (100.0,)
    assert batch.loop_counts.tolist() == [2]
    batch.update(0.05)
    tw.update(0.05)
    assert batch.value_of(row)[0] == pytest.approx(tw.value, abs=1e-12)
    assert batch.loop_counts.tolist() == [1]


@given(st.lists(row, min_size=1, max_size=10), st.lists(st.integers(0, 40), max_size=8))
def test_frame_split_invariance(rows: list[dict[str, Any]], cuts: list[int]) -> None:
    """Any split of 5 s into updates gives the values, ends and loop counts of one update."""
    whole, ids, _ = _pair(rows)
    split, _, _ = _pair(rows)
    whole.update(5.0)
    marks = sorted({0, 40, *cuts})  # eighths of a second: the pieces sum exactly
    finished: list[int] = []
    loops: dict[int, int] = {}
    for a, b in itertools.pairwise(marks):
        split.update((b - a) / 8)
        finished += split.finished.tolist()
        for i, n in zip(split.looped.tolist(), split.loop_counts.tolist(), strict=True):
            loops[i] = loops.get(i, 0) + n
    for i in ids:
        assert _close(split.value_of(i), whole.value_of(i))
    assert sorted(finished) == whole.finished.tolist()
    assert loops == dict(zip(whole.looped.tolist(), whole.loop_counts.tolist(), strict=True))
    assert (split.done == whole.done).all()


@given(st.lists(row, min_size=1, max_size=10), frames)
def test_finished_rows_hold_their_exact_end(rows: list[dict[str, Any]], dts: list[float]) -> None:
    """A done row shows exactly end, or exactly start for a yoyo with an even play count."""
    batch, ids, _ = _pair(rows)
    for dt in [*dts, 1000.0]:
        batch.update(dt)
    for i, r in zip(ids, rows, strict=True):
        if r["repeat"] == -1:
            assert not batch.done[batch.index_of(i)]
            continue
        even_yoyo = r["yoyo"] and r["repeat"] % 2 == 1
        assert batch.value_of(i) == tuple(r["start"] if even_yoyo else r["end"])


def test_width_one_rows_equal_float_tweens() -> None:
    """Plain numbers (width 1) match float Tweens, a flat list of starts giving the rows."""
    specs = [("out_elastic", 0.0, 0), ("in_out_back", 0.2, 2), ("out_bounce", 0.0, -1)]
    starts, ends = [1.0, -2.0, 3.0], [4.0, 5.0, -6.0]
    eases, delays, repeats = (list(col) for col in zip(*specs, strict=True))
    batch = TweenBatch()
    ids = batch.add_many(starts, ends, 0.75, eases, delays=delays, repeats=repeats, yoyos=True)
    tweens = [
        Tween(a, b, 0.75, e, delay=d, repeat=r, yoyo=True)
        for (e, d, r), a, b in zip(specs, starts, ends, strict=True)
    ]
    for dt in (0.1, 0.3, 0.05, 0.9, 1 / 60, 2.0):
        batch.update(dt)
        for i, tw in zip(ids.tolist(), tweens, strict=True):
            tw.update(dt)
            assert _close(batch.value_of(i), (tw.value,))


# --- reference values -------------------------------------------------------------------
def test_reference_values_against_pytweening() -> None:
    """Penner eases of pytweening (an independent implementation) give the same rows."""
    pairs = [
        ("in_out_cubic", pytweening.easeInOutCubic),
        ("out_bounce", pytweening.easeOutBounce),
        ("in_sine", pytweening.easeInSine),
        ("out_back", pytweening.easeOutBack),
    ]
    batch = TweenBatch(width=1)
    for name, _ in pairs:
        batch.add(-3.0, 7.0, 2.0, name, delay=0.5)
    batch.update(0.5 + 2.0 * 0.3)  # p = 0.3 for every row
    got = batch.values[:, 0]
    for (_, fn), (i, v) in zip(pairs, enumerate(got.tolist()), strict=True):
        assert v == pytest.approx(-3.0 + 10.0 * fn(0.3), abs=1e-12), i


def test_pinned_values() -> None:
    """Closed forms: yoyo mirror and repeat phase (values computed by hand)."""
    batch = TweenBatch(width=2)
    a = batch.add((0.0, 0.0), (8.0, -4.0), 1.0, "in_quad", repeat=3, yoyo=True)
    b = batch.add(2.0 * np.ones(2), (3.0, 5.0), 0.5, "out_cubic", delay=0.25, repeat=-1)
    batch.update(1.375)  # a: loop 1 mirrored, p = 0.625; b: u = 1.125, loop 2, p = 0.25
    assert batch.value_of(a) == pytest.approx((3.125, -1.5625), abs=1e-14)
    e = 1.0 - 0.75**3  # out_cubic(0.25) = 0.578125
    assert batch.value_of(b) == pytest.approx((2.0 + e, 2.0 + 3.0 * e), abs=1e-14)
    assert batch.value_of(b)[0] == pytest.approx(2.578125, abs=1e-14)


def test_colour_rows_match_lerp_color_tweens() -> None:
    """RGBA rows blend as lerp_color does, in each space, row by row against Tween."""
    for space in ("hsv", "oklab", "rgb"):
        batch = TweenBatch(width=4, space=space)
        pairs = [((255.0, 0.0, 0.0, 255.0), (0.0, 0.0, 255.0, 128.0)),
                 ((255.0, 255.0, 255.0, 255.0), (0.0, 160.0, 80.0, 255.0))]  # fmt: skip

        def mix(a: Any, b: Any, t: float, space: str = space) -> Any:
            return lerp_color(a, b, t, space)

        tweens = [Tween(a, b, 1.0, "in_out_sine", interpolator=mix) for a, b in pairs]
        ids = [batch.add(a, b, 1.0, "in_out_sine") for a, b in pairs]
        for dt in (0.2, 0.35, 0.6):
            batch.update(dt)
            for i, tw in zip(ids, tweens, strict=True):
                tw.update(dt)
                assert _close(batch.value_of(i), tw.value), (space, i)
        assert batch.value_of(ids[0]) == pairs[0][1]  # done: the exact end colour


def test_colour_rows_against_coloraide() -> None:
    """OKLab rows agree with coloraide's mix (an independent CSS Color 4 implementation; its
    OKLab matrices differ from ours in the last digits, hence 1e-5 of a channel)."""
    from coloraide import Color

    batch = TweenBatch(width=4, space="oklab")
    i = batch.add((255, 0, 0, 255), (0, 0, 255, 255), 1.0)
    j = batch.add((255, 255, 255, 255), (0, 128, 0, 255), 1.0, "in_quad")
    batch.update(0.5)
    for row, a, b, t in ((i, [1, 0, 0], [0, 0, 1], 0.5), (j, [1, 1, 1], [0, 128 / 255, 0], 0.25)):
        mixed = Color("srgb", a).mix(Color("srgb", b), t, space="oklab", out_space="srgb")
        expect = [255.0 * x for x in mixed.coords()] + [255.0]
        assert batch.value_of(row) == pytest.approx(expect, abs=1e-5)


# --- completion reports -----------------------------------------------------------------
def test_reports_loops_and_finishes() -> None:
    """looped/loop_counts count the boundaries crossed; finished lists the rows that ended."""
    batch = TweenBatch()
    a = batch.add(0.0, 1.0, 1.0, repeat=2)
    b = batch.add(0.0, 1.0, 0.5, repeat=-1)
    c = batch.add(0.0, 1.0, 0.0, delay=1.0, repeat=3)  # four instant plays at t = 1
    batch.update(0.75)
    assert batch.looped.tolist() == [b] and batch.loop_counts.tolist() == [1]
    batch.update(1.5)  # t = 2.25
    assert batch.looped.tolist() == [a, b, c]
    assert batch.loop_counts.tolist() == [2, 3, 3]
    assert batch.finished.tolist() == [c]
    batch.update(10.0)
    assert batch.finished.tolist() == [a]
    assert batch.loop_counts.tolist() == [20]  # b only: 25 loops begun by t = 12.25
    batch.update(0.0)
    assert batch.finished.size == batch.looped.size == 0


def test_empty_calls_and_steps_ends() -> None:
    """Empty adds and removes change nothing; a steps ease jumping at 0 still starts at start."""
    batch = TweenBatch(width=2)
    assert batch.add_many(np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0)).size == 0
    batch.remove([])
    i = batch.add((0, 0), (1, 1), 1.0, "steps(4, jump-start)", delay=0.5)
    batch.update(0.25)
    assert batch.value_of(i) == (0.0, 0.0)  # p = 0: start, not steps(0) = 0.25
    batch.update(0.35)
    assert batch.value_of(i) == (0.25, 0.25)
    batch.update(1.0)
    assert batch.value_of(i) == (1.0, 1.0) and batch.finished.tolist() == [i]
    assert repr(batch) == "TweenBatch(width=2, rows=1, time=1.6)"


def test_many_loops_stay_exact() -> None:
    """Loop counts past 2**26 (the exact split product) and ends after millions of loops
    agree with Tween: the phase is that of the exact time, the end is detected."""
    batch = TweenBatch(width=2)
    rows = [((0.0, 0.0), (3.0, -1.0), 1e-6, "out_quad", -1, True),
            ((1.0, 2.0), (5.0, 7.0), 1e-3, "in_out_cubic", 5_000_000, True),
            ((1.0, 2.0), (5.0, 7.0), 1e-3, "out_back", 4_999_999, True)]  # fmt: skip
    ids = [batch.add(a, b, c, e, repeat=n, yoyo=y) for a, b, c, e, n, y in rows]
    tweens = [Tween(a, b, c, e, repeat=n, yoyo=y) for a, b, c, e, n, y in rows]
    for dt in (100.0 + 1 / 3, 4899.6, 0.0003, 0.1):
        batch.update(dt)
        for i, tw in zip(ids, tweens, strict=True):
            tw.update(dt)
            assert _close(batch.value_of(i), tw.value), (i, batch.value_of(i), tw.value)
        assert batch.done.tolist() == [tw.done for tw in tweens]
    assert batch.value_of(ids[1]) == (5.0, 7.0) and batch.value_of(ids[2]) == (1.0, 2.0)


def test_zero_duration_rows_end_at_their_delay() -> None:
    """A zero-duration row shows start during its delay and end from then on, like Tween."""
    batch = TweenBatch()
    i = batch.add(1.0, 2.0, 0.0, delay=0.5)
    batch.update(0.25)
    assert batch.value_of(i) == (1.0,) and not batch.done[0]
    batch.update(0.25)
    assert batch.value_of(i) == (2.0,) and batch.done[0]


# --- rows: add, remove, growth ----------------------------------------------------------
def _check_layout(batch: TweenBatch, live: dict[int, Tween]) -> None:
    """Rows of one easing are adjacent, and each row's easing is the one it was added
    with (its tween's end value names it)."""
    eases = batch.eases
    runs = [e for i, e in enumerate(eases) if i == 0 or eases[i - 1] is not e]
    assert len(runs) == len(set(runs)) <= batch.groups
    for row_id, row in zip(batch.ids.tolist(), range(len(eases)), strict=True):
        assert eases[row] is easing.get(easing.names()[int(live[row_id].end)])
    assert (batch.index_of(batch.ids) == np.arange(len(batch))).all()


@given(
    st.lists(
        st.tuples(st.booleans(), st.lists(st.sampled_from(easing.names()[:12]), max_size=9)),
        max_size=8,
    ),
    st.randoms(use_true_random=False),
)
def test_add_remove_keeps_rows_bucketed(ops: list[tuple[bool, list[str]]], rnd: Any) -> None:
    """Random adds and removes keep each easing's rows contiguous and every id findable;
    values stay those of the tweens that remain."""
    batch = TweenBatch(width=1, capacity=1)
    live: dict[int, Tween] = {}
    for adding, names in ops:
        if adding or not live:
            code = [easing.names().index(n) for n in names]  # the end value names the ease
            if rnd.random() < 0.5:  # one call for all, or one add() each (staged)
                ids = batch.add_many(np.zeros(len(names)), code, 1.0, names) if names else []
            else:
                ids = [batch.add(0.0, c, 1.0, n) for n, c in zip(names, code, strict=True)]
            for i, n, c in zip(list(ids), names, code, strict=True):
                live[int(i)] = Tween(0.0, float(c), 1.0, n)
        else:
            gone = rnd.sample(sorted(live), rnd.randint(1, len(live)))
            if rnd.random() < 0.5:
                batch.remove(np.array(gone))
            else:
                for i in gone:
                    batch.remove(i)  # (deferred: applied in one go at the next read)
            for i in gone:
                del live[i]
        _check_layout(batch, live)
        batch.update(0.125)
        for i, tw in live.items():
            tw.update(0.125)
            assert _close(batch.value_of(i), (tw.value,))
    assert sorted(batch.ids.tolist()) == sorted(live)


def test_rows_added_later_start_their_own_clock() -> None:
    """A row added at batch time T plays as a Tween started at T; ids are stable."""
    batch = TweenBatch(width=2)
    first = batch.add((0.0, 0.0), (4.0, 4.0), 2.0, "out_quad")
    batch.update(0.5)
    second = batch.add((1.0, 1.0), (2.0, 3.0), 1.0, "in_out_cubic", delay=0.25)
    tw = Tween((1.0, 1.0), (2.0, 3.0), 1.0, "in_out_cubic", delay=0.25)
    batch.remove(first)
    third = batch.add((5.0, 5.0), (6.0, 6.0), 1.0)
    for _ in range(5):
        batch.update(0.125)
        tw.update(0.125)
        assert _close(batch.value_of(second), tw.value)
    assert (first, second, third) == (0, 1, 2) and first not in batch and len(batch) == 2
    assert batch.value_of(third) == (5.625, 5.625)


def test_single_adds_and_removes_apply_in_order() -> None:
    """add() and remove() between frames: ids in call order, lookups right at once."""
    batch = TweenBatch(width=2)
    a = batch.add((0.0, 0.0), (2.0, 2.0), 1.0)
    b = batch.add((1.0, 1.0), (3.0, 3.0), 1.0, "in_quad")
    batch.remove(a)
    assert a not in batch and b in batch and len(batch) == 1
    c = batch.add((5.0, 5.0), (6.0, 6.0), 1.0)
    with pytest.raises(ValueError, match=r"id = 0 is not a row of this batch"):
        batch.remove(a)
    d = batch.add_many([(9.0, 9.0)], (8.0, 8.0), 1.0)[0]
    batch.remove(c)
    batch.update(0.5)
    assert (a, b, c, d) == (0, 1, 2, 3) and sorted(batch.ids.tolist()) == [1, 3]
    assert batch.value_of(b) == (1.5, 1.5) and batch.value_of(int(d)) == (8.5, 8.5)


def test_capacity_grows_by_doubling() -> None:
    """Adding past the capacity doubles it; the rows keep their values and ids."""
    batch = TweenBatch(width=2, capacity=2)
    ids = batch.add_many(np.zeros((3, 2)), np.ones((3, 2)), 1.0)
    assert batch.capacity == 4
    batch.update(0.5)
    more = batch.add_many(np.zeros((100, 2)), 2.0 * np.ones(2), 1.0, "in_quad")
    assert batch.capacity == 128 and len(batch) == 103
    batch.update(0.5)
    assert batch.value_of(int(ids[0])) == (1.0, 1.0)
    assert batch.value_of(int(more[99])) == (0.5, 0.5)


def test_values_is_a_read_only_view_of_contiguous_columns() -> None:
    """values is an (N, width) view of C-contiguous value columns, and refuses writes."""
    batch = TweenBatch(width=2)
    eases = ["linear", "in_quad"] * 2 + ["out_quad"]
    batch.add_many(np.zeros((5, 2)), np.ones((5, 2)), 1.0, eases)
    batch.update(0.5)
    v, cols = batch.values, batch.columns
    assert v.shape == (5, 2) and cols.shape == (2, 5) and batch.ids.shape == (5,)
    assert cols[0].flags.c_contiguous and np.shares_memory(v, cols) and (v == cols.T).all()
    with pytest.raises(ValueError, match="read-only"):
        v[0, 0] = 3.0


# --- the exact phase helpers ------------------------------------------------------------
@given(st.floats(0.0, 1e6), st.floats(1e-3, 10.0))
def test_loop_origin_is_exact(u: float, c: float) -> None:
    """(u − hi) − lo with hi + lo = k·c (Dekker) is fmod(u, c) to the bit; where a loop's
    end shows (r = c: exactly on a boundary, the loop that ends there, or loop-end dust)
    it is c on the boundary and fmod's remainder in the dust."""
    one = np.array([c])
    k, r, _ = locate(np.array([u]), one, one, 1e-9 * one, np.array([np.inf]), np.array([np.inf]))
    hi, lo = loop_origin(k, one, *split(one))
    assert (hi[0], lo[0]) == tuple(float(x[0]) for x in two_product(k, one))
    rem = math.fmod(u, c)
    if r[0] < c:
        assert (u - hi[0]) - lo[0] == rem == r[0]
    elif rem == 0.0:  # on a boundary: the end of loop k, which ends at (k + 1)·c = u
        assert r[0] == c and (u - hi[0]) - lo[0] == c and k[0] == (u - c) / c
    else:  # loop-end dust: the end of the loop k it is in
        assert r[0] == c and rem >= c - 1e-9 * c and (u - hi[0]) - lo[0] == rem


# --- bad input --------------------------------------------------------------------------
def test_bad_rows_name_row_and_column() -> None:
    """Wrong widths, NaN and bad channels name the row and the column; nothing is added."""
    batch = TweenBatch(width=2)
    batch.add((0, 0), (1, 1), 1.0)
    bad = np.zeros((5, 2))
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match=r"starts\[3, 1\] must be finite, got nan"):
        batch.add_many(bad, np.ones((5, 2)), 1.0)
    with pytest.raises(ValueError, match=r"ends must have shape \(2, 2\) or \(2,\).*\(2, 3\)"):
        batch.add_many(np.zeros((2, 2)), np.zeros((2, 3)), 1.0)
    with pytest.raises(ValueError, match=r"starts\[1\] must have 2 values .*\(1, 2, 3\)"):
        batch.add_many([(0, 0), (1, 2, 3)], (1, 1), 1.0)
    with pytest.raises(ValueError, match=r"start must have 2 values a row .*\(1.0, 2.0, 3.0\)"):
        batch.add((1.0, 2.0, 3.0), (0, 0), 1.0)
    with pytest.raises(ValueError, match=r"end\[0\] must be finite, got inf"):
        batch.add((0, 0), (math.inf, 0), 1.0)
    with pytest.raises(
        TypeError, match=r"start must be real numbers \(ints or floats\), got bools"
    ):
        batch.add((True, False), (0, 0), 1.0)
    with pytest.raises(ValueError, match=r"start\[1\] must be finite, got nan"):
        batch.add(np.array([0.0, np.nan]), (0, 0), 1.0)  # (the array path of one row)
    colours = TweenBatch(width=4, space="oklab")
    with pytest.raises(ValueError, match=r"ends\[1, 2\] must be a colour channel in 0-255"):
        colours.add_many(np.zeros((2, 4)), [(0, 0, 0, 0), (0, 0, 300, 0)], 1.0)
    assert len(batch) == 1 and len(colours) == 0
    i = batch.add(np.array([1.0, 2.0]), [3, np.float32(4.0)], 1.0)  # any numbers are fine
    batch.update(0.5)
    assert batch.value_of(i) == (2.0, 3.0)


def test_bad_timing_names_the_row() -> None:
    """Negative or NaN durations and delays, bad repeats and yoyos name their row."""
    batch = TweenBatch()
    with pytest.raises(ValueError, match=r"durations\[2\] must be >= 0, got -1.0"):
        batch.add_many([0.0] * 3, 1.0, [1.0, 2.0, -1.0])
    with pytest.raises(ValueError, match=r"delays\[1\] must be finite, got nan"):
        batch.add_many([0.0] * 3, 1.0, 1.0, delays=[0.0, math.nan, 0.0])
    with pytest.raises(ValueError, match=r"repeats\[0\] must be >= -1 \(-1 for forever\), got -2"):
        batch.add_many([0.0] * 2, 1.0, 1.0, repeats=[-2, 0])
    with pytest.raises(TypeError, match=r"repeats\[1\] must be an integer, got 1.5"):
        batch.add_many([0.0] * 2, 1.0, 1.0, repeats=[0, 1.5])
    with pytest.raises(ValueError, match=r"repeats\[1\] = -1 needs durations\[1\] > 0"):
        batch.add_many([0.0] * 2, 1.0, [1.0, 0.0], repeats=-1)
    with pytest.raises(ValueError, match=r"repeat = -1 needs duration > 0"):
        batch.add(0.0, 1.0, 0.0, repeat=-1)
    with pytest.raises(ValueError, match=r"duration must be >= 0, got -0.5"):
        batch.add(0.0, 1.0, -0.5)
    with pytest.raises(TypeError, match=r"yoyos must be bools, got \[1, 0\]"):
        batch.add_many([0.0] * 2, 1.0, 1.0, yoyos=[1, 0])
    with pytest.raises(TypeError, match=r"yoyo must be a bool, got 1"):
        batch.add(0.0, 1.0, 1.0, yoyo=1)
    with pytest.raises(
        ValueError, match=r"add_many needs one row count, got 3 starts, 2 durations"
    ):
        batch.add_many([0.0] * 3, 1.0, [1.0, 2.0])
    assert len(batch) == 0


def test_bad_eases_name_the_row_and_the_closest_names() -> None:
    """Unknown easing names say which row and suggest the nearest built-ins."""
    batch = TweenBatch()
    with pytest.raises(ValueError, match=r"eases\[1\]: unknown easing 'out_bounse'.*out_bounce"):
        batch.add_many([0.0] * 2, 1.0, 1.0, ["linear", "out_bounse"])
    with pytest.raises(ValueError, match=r"ease: unknown easing 'inoutcubic'"):
        batch.add(0.0, 1.0, 1.0, "inoutcubic")
    with pytest.raises(TypeError, match=r"ease must be a built-in easing name.*got <function"):
        batch.add(0.0, 1.0, 1.0, lambda t: t)
    assert len(batch) == 0 and batch.groups == 0


def test_bad_ids_and_dt() -> None:
    """Ids not in the batch and repeated ids raise and remove nothing; dt is checked."""
    batch = TweenBatch()
    ids = batch.add_many([0.0] * 3, 1.0, 1.0)
    batch.remove(int(ids[1]))
    with pytest.raises(ValueError, match=r"ids\[1\] = 1 is not a row of this batch"):
        batch.remove([0, 1])
    with pytest.raises(ValueError, match=r"id = 7 is not a row of this batch"):
        batch.value_of(7)
    with pytest.raises(ValueError, match=r"ids\[2\] = 0 is given twice"):
        batch.remove([0, 2, 0])
    with pytest.raises(TypeError, match=r"ids must be integer row ids"):
        batch.index_of([0.5])
    with pytest.raises(ValueError, match=r"dt must be >= 0, got -0.1"):
        batch.update(-0.1)
    with pytest.raises(ValueError, match=r"dt must be finite, got nan"):
        batch.update(math.nan)
    assert batch.ids.tolist() == [0, 2]


def test_bad_construction() -> None:
    """width, capacity, space and hue are checked, with the closest space names."""
    with pytest.raises(ValueError, match=r"width must be an int >= 1, got 0"):
        TweenBatch(width=0)
    with pytest.raises(ValueError, match=r"space must be one of .*'oklab'.*did you mean 'oklab'"):
        TweenBatch(width=4, space="oklb")
    with pytest.raises(ValueError, match=r"width must be 3 or 4 for colour rows"):
        TweenBatch(width=2, space="hsv")
    with pytest.raises(ValueError, match=r"capacity must be an int >= 1, got -3"):
        TweenBatch(capacity=-3)
