"""FollowerBatch: row by row equal to PathFollower, frame-split invariant, exact ends, rows
added and removed between frames, the arc-length table against exact inversion, bad input."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.integrate import quad
from scipy.optimize import brentq

from tweenlib.batch._arc_lookup import ArcLookup
from tweenlib.batch.followers import COLUMNS, FollowerBatch
from tweenlib.curves import CatmullRom, CubicBezier, LinearBezier, QuadraticBezier
from tweenlib.follow import MODES, PathFollower

RNG_POINTS = np.cumsum(np.random.default_rng(3).normal(size=(12, 2)) * 40.0, axis=0)
#: Closed centripetal Catmull-Rom paths never stop: the tangent is analytic everywhere.
LOOP_A = CatmullRom(RNG_POINTS, alpha=0.5, closed=True)
LOOP_B = CatmullRom(RNG_POINTS[:5], alpha=0.5, closed=True)
#: An open one stops at both ends (|P'| = 0): PathFollower's chord fallback there.
OPEN = CatmullRom(RNG_POINTS[:7], alpha=0.5)
LINE = LinearBezier((0.0, 0.0), (8.0, 0.0))

# Dyadic frame times add up without rounding, so PathFollower's clock and the batch's agree
# to the last bit and the comparisons measure the maths, not the summation order.
dyadic_dts = st.lists(st.integers(1, 64).map(lambda k: k / 64.0), min_size=1, max_size=6)


def _wrap(a: float) -> float:
    return (a + 180.0) % 360.0 - 180.0


def _rows(seed: int, n: int, paths: list[Any], lateral: bool) -> list[dict[str, Any]]:
    """Random rows: mixed modes and paths, zero and negative speeds, both path ends."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        mode = MODES[i % 3]
        p = int(rng.integers(len(paths)))
        length = paths[p].length
        speed = float(rng.uniform(0.0 if mode == "once" else -150.0, 150.0))
        start = float(rng.uniform(0.0, length))
        if i % 5 == 0:
            speed = 0.0
        if i % 7 == 1:
            start = 0.0 if i % 2 else length
        out.append(
            {
                "speed": speed,
                "start": start,
                "mode": mode,
                "lateral_offset": float(rng.uniform(-15.0, 15.0)) if lateral else 0.0,
                "angle_offset": float(rng.uniform(-90.0, 90.0)),
                "path": p,
            }
        )
    return out


def _follower(paths: list[Any], row: dict[str, Any]) -> PathFollower:
    kw = {k: v for k, v in row.items() if k != "path"}
    return PathFollower(paths[row["path"]], rotate=True, **kw)


def _agree(batch: FollowerBatch, singles: list[PathFollower], atol: float = 1e-12) -> None:
    scale = max(p.length for p in batch.paths)
    for i, f in enumerate(singles):
        got = batch.positions[i]
        assert max(abs(got[0] - f.position[0]), abs(got[1] - f.position[1])) <= atol * scale
        assert abs(batch.distances[i] - f.distance) <= atol * scale
        assert abs(_wrap(batch.angles[i] - f.angle)) <= atol * 360.0
        assert bool(batch.done[i]) == f.done


def _snapshot(batch: FollowerBatch) -> tuple[Any, ...]:
    return (
        batch.ids.tolist(),
        batch.positions.tolist(),
        batch.angles.tolist(),
        batch.speeds.tolist(),
        batch.done.tolist(),
        batch.time,
        len(batch),
    )


# -- same values as PathFollower ---------------------------------------------------------------


@given(st.integers(0, 2**16), st.booleans(), dyadic_dts)
def test_rows_equal_path_followers(seed: int, lateral: bool, dts: list[float]):
    """Each row (mixed modes, speeds, offsets and two paths) equals its PathFollower."""
    paths = [LOOP_A, LOOP_B]
    rows = _rows(seed, 9, paths, lateral)
    batch = FollowerBatch(paths)
    for row in rows:
        batch.add(**row)
    singles = [_follower(paths, row) for row in rows]
    _agree(batch, singles)
    for dt in dts:
        batch.update(dt)
        for f in singles:
            f.update(dt)
        _agree(batch, singles)


@given(st.integers(0, 2**16), dyadic_dts)
def test_open_path_rows_equal_path_followers(seed: int, dts: list[float]):
    """On an open path that stops at its ends, points agree to 1e-12 and the angles to
    1e-6° (at a stop both use the chord ±1e-8·length, which magnifies rounding 1e8×)."""
    rows = _rows(seed, 6, [OPEN], False)
    batch = FollowerBatch(OPEN)
    batch.add_many(
        [r["speed"] for r in rows],
        start=[r["start"] for r in rows],
        mode=[r["mode"] for r in rows],
        angle_offset=[r["angle_offset"] for r in rows],
    )
    singles = [_follower([OPEN], row) for row in rows]
    for dt in dts:
        batch.update(dt)
        for f in singles:
            f.update(dt)
    for i, f in enumerate(singles):
        assert np.abs(batch.positions[i] - f.position).max() <= 1e-12 * OPEN.length
        assert abs(_wrap(batch.angles[i] - f.angle)) <= 1e-6


def test_finished_and_looped_match_follower_callbacks():
    """finished / looped / loop_counts are the on_complete and on_loop calls of each row."""
    paths = [LOOP_A, LOOP_B]
    rows = _rows(11, 15, paths, True)
    batch = FollowerBatch(paths)
    ids = batch.add_many(
        [r["speed"] for r in rows],
        start=[r["start"] for r in rows],
        mode=[r["mode"] for r in rows],
        lateral_offset=[r["lateral_offset"] for r in rows],
        angle_offset=[r["angle_offset"] for r in rows],
        path=[r["path"] for r in rows],
    )
    calls: list[list[str]] = [[] for _ in rows]
    singles = []
    for i, row in enumerate(rows):
        singles.append(
            PathFollower(
                paths[row["path"]],
                speed=row["speed"],
                start=row["start"],
                mode=row["mode"],
                on_complete=lambda i=i: calls[i].append("complete"),
                on_loop=lambda i=i: calls[i].append("loop"),
            )
        )
    for dt in [0.5, 3.0, 0.25, 40.0, 0.0, 1.0]:
        for c in calls:
            c.clear()
        batch.update(dt)
        for f in singles:
            f.update(dt)
        fin = [int(ids[i]) for i, c in enumerate(calls) if "complete" in c]
        looped = {int(ids[i]): c.count("loop") for i, c in enumerate(calls) if "loop" in c}
        assert batch.finished.tolist() == fin
        assert dict(zip(batch.looped.tolist(), batch.loop_counts.tolist(), strict=True)) == looped


# -- time --------------------------------------------------------------------------------------


@given(st.integers(0, 2**16), st.lists(st.floats(0.0, 2.0), min_size=1, max_size=8))
def test_frame_split_invariance(seed: int, dts: list[float]):
    """Any split of a time span gives the values and events of one update of the span."""
    paths = [LOOP_A, OPEN]
    rows = _rows(seed, 8, paths, True)
    a, b = FollowerBatch(paths), FollowerBatch(paths)
    for row in rows:
        a.add(**row)
        b.add(**row)
    fin: list[int] = []
    laps = np.zeros(len(rows), dtype=np.int64)
    for dt in dts:
        a.update(dt)
        fin += a.finished.tolist()
        laps[a.looped] += a.loop_counts
    b.update(math.fsum(dts))
    assert np.abs(a.positions - b.positions).max() <= 1e-12 * OPEN.length
    assert np.array_equal(a.done, b.done) and sorted(fin) == b.finished.tolist()
    # net lap count: a row that goes back and forth over a lap end in frames crosses it
    # more often than one big step does, as PathFollower's on_loop does
    assert set(b.looped.tolist()) <= set(np.flatnonzero(laps).tolist())


@pytest.mark.parametrize("inversion", ["exact", "table"])
def test_exact_ends(inversion: str):
    """'once' ends on the path's end point exactly; a whole pingpong returns exactly."""
    batch = FollowerBatch([OPEN, LINE], inversion=inversion)
    ids = batch.add_many([3.0, 7.0, 11.0], path=0)
    batch.update(1000.0)
    assert batch.done.all() and batch.finished.tolist() == ids.tolist()
    end = OPEN.evaluate(float(OPEN.n_segments))
    assert all(tuple(p) == end for p in batch.positions.tolist())
    batch.update(1.0)
    assert batch.finished.size == 0 and batch.done.all()
    pp = batch.add(4.0, mode="pingpong", path=1)  # leg 2 s on the 8-long line
    start = batch.positions[batch.index_of(pp)].tolist()
    batch.update(2.0)
    assert batch.positions[batch.index_of(pp)].tolist() == [8.0, 0.0]
    batch.update(2.0)
    assert batch.positions[batch.index_of(pp)].tolist() == start == [0.0, 0.0]


def test_done_needs_the_end_time_as_path_follower():
    """A 'once' row starting at the end finishes on its first update; one standing there at
    speed 0 never does (PathFollower's duration is infinite), until it is given a speed."""
    batch = FollowerBatch(LINE)
    ids = batch.add_many([2.0, 0.0], start=8.0)
    singles = [PathFollower(LINE, speed=v, start=8.0) for v in (2.0, 0.0)]
    batch.update(0.1)
    for f in singles:
        f.update(0.1)
    assert batch.done.tolist() == [f.done for f in singles] == [True, False]
    assert batch.finished.tolist() == [ids[0]]
    batch.set_speed([ids[1]], 1.0)
    singles[1].speed = 1.0
    batch.update(0.1)
    singles[1].update(0.1)
    assert batch.done.tolist() == [True, singles[1].done] == [True, True]
    assert batch.finished.tolist() == [ids[1]]


def test_zero_update_changes_nothing():
    """update(0) moves nothing and reports nothing, as Animation.update(0) does."""
    batch = FollowerBatch(LINE)
    batch.add(1.0, start=8.0)
    before = _snapshot(batch)
    batch.update(0.0)
    assert _snapshot(batch) == before and not batch.done.any()


def test_set_speed_rebases_like_path_follower():
    """set_speed takes effect from the current point (PathFollower.speed = v)."""
    paths = [LOOP_A]
    rows = _rows(5, 6, paths, True)
    batch = FollowerBatch(paths)
    ids = [batch.add(**row) for row in rows]
    singles = [_follower(paths, row) for row in rows]
    batch.update(0.75)
    for f in singles:
        f.update(0.75)
    batch.set_speed(ids[1:], 42.0)
    for f in singles[1:]:
        f.speed = 42.0
    batch.update(1.5)
    for f in singles:
        f.update(1.5)
    _agree(batch, singles)


# -- adding and removing ------------------------------------------------------------------------


def test_add_and_remove_between_frames():
    """Rows added later match followers made then; removing keeps the others' order."""
    paths = [LOOP_A, LOOP_B]
    rows = _rows(9, 40, paths, True)
    batch = FollowerBatch(paths, capacity=2)  # grows by doubling along the way
    singles: dict[int, PathFollower] = {}
    for k, row in enumerate(rows):
        singles[batch.add(**row)] = _follower(paths, row)
        if k % 4 == 3:
            batch.update(0.125)
            for f in singles.values():
                f.update(0.125)
        if k % 10 == 9:
            gone = batch.ids[::3].tolist()
            batch.remove(gone)
            for i in gone:
                del singles[i]
    assert batch.ids.tolist() == sorted(singles) and len(batch) == len(singles)
    batch.update(0.5)
    for f in singles.values():
        f.update(0.5)
    _agree(batch, list(singles.values()))
    assert all(i in batch for i in singles) and 0 not in batch
    assert batch.index_of(batch.ids[5]) == 5


def test_single_adds_are_staged_in_order():
    """add() stages its row: ids follow the calls, mixed with add_many, and a staged row
    starts at the time it was added."""
    batch = FollowerBatch(LINE)
    batch.add(1.0)
    batch.update(1.0)
    a = batch.add(1.0)
    many = batch.add_many([2.0, 3.0])
    b = batch.add(4.0, start=1.0)
    assert len(batch) == 5 and b in batch and 9 not in batch
    batch.update(0.5)
    assert [a, *many.tolist(), b] == batch.ids.tolist()[1:] == [1, 2, 3, 4]
    assert batch.positions[:, 0].tolist() == [1.5, 0.5, 1.0, 1.5, 3.0]
    with pytest.raises(ValueError, match=r"row 0, column 'start': must be in \[0, length 8"):
        batch.add(1.0, start=9.0)
    with pytest.raises(TypeError, match=r"column 'speed' must be real numbers .*got '1'"):
        batch.add("1")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"row 0, column 'mode': .* did you mean 'pingpong'"):
        batch.add(1.0, mode="pingpnog")
    with pytest.raises(ValueError, match=r"row 0, column 'path': no path 1"):
        batch.add(1.0, path=1)
    assert len(batch) == 5


def test_rows_array_and_keywords():
    """A 2-D rows array gives the first columns; keywords give the rest."""
    batch = FollowerBatch(LINE)
    ids = batch.add_many(np.array([[1.0, 2.0], [2.0, 4.0]]), lateral_offset=1.0)
    batch.update(1.0)
    assert COLUMNS[:2] == ("speed", "start")
    assert batch.positions.tolist() == [[3.0, -1.0], [6.0, -1.0]]
    assert batch.ids.tolist() == ids.tolist() == [0, 1]


# -- the arc-length table -----------------------------------------------------------------------


def _oracle_point(curve: Any, s: float) -> tuple[float, float]:
    """The point at arc length s by scipy: quad for s(t), brentq for its inverse."""

    def speed(t: float) -> float:
        return float(math.hypot(*curve.velocity(t)))

    def arc(t: float) -> float:
        return float(quad(speed, 0.0, t, epsabs=1e-13, epsrel=1e-13, limit=200)[0])

    t = brentq(lambda t: arc(t) - s, 0.0, 1.0, xtol=1e-15, rtol=1e-15)
    return curve.evaluate(float(t))  # type: ignore[no-any-return]


@pytest.mark.parametrize("inversion", ["exact", "table"])
def test_points_against_scipy_oracle(inversion: str):
    """Points at distances match scipy's quad + brentq inversion (table: within tol)."""
    curve = CubicBezier((0.0, 0.0), (30.0, 90.0), (70.0, -40.0), (100.0, 10.0))
    length = curve.length
    starts = [0.1 * length, 0.37 * length, 0.5 * length, 0.93 * length]
    batch = FollowerBatch(curve, inversion=inversion, tol=1e-10)
    batch.add_many(0.0, start=starts)
    want = np.array([_oracle_point(curve, s) for s in starts])
    tol = 1e-12 if inversion == "exact" else 1e-10
    assert np.abs(batch.positions - want).max() <= tol * length


def test_pinned_reference_point():
    """A quarter of the way along the parabola y = x² (x in [0, 1]): pinned to 14 digits.

    Arc length of y = x² from 0 to x is (2x·√(1+4x²) + asinh(2x))/4; the length is
    (2√5 + asinh 2)/4 = 1.4789428575445974, and x at a quarter of it, by bisection of that
    formula in 50-digit ``decimal`` arithmetic, is 0.344212299670198942 (y = x²).
    """
    curve = QuadraticBezier((0.0, 0.0), (0.5, 0.0), (1.0, 1.0))
    assert abs(curve.length - 1.4789428575445974) <= 1e-14
    for inversion in ("exact", "table"):
        batch = FollowerBatch(curve, inversion=inversion, tol=1e-12)
        batch.add(0.0, start=curve.length / 4.0)
        x, y = batch.positions[0].tolist()
        assert abs(x - 0.344212299670198942) <= 2e-14 and abs(y - x * x) <= 1e-14


def test_table_against_exact_inversion_on_a_50_point_catmull_rom():
    """The benchmark's path: a 50-point open centripetal Catmull-Rom (it stops at both
    ends, t(s) ~ √s there): the table's points are within tol·length of the exact ones."""
    pts = np.cumsum(np.random.default_rng(0).normal(size=(50, 2)) * 50.0, axis=0)
    path = CatmullRom(pts, alpha=0.5)
    table = ArcLookup(path, "table", 1e-9)
    s = np.random.default_rng(1).uniform(0.0, path.length, 20_000)
    s[:3] = [0.0, path.length, path.length * (1.0 - 1e-12)]
    got = np.asarray(path.evaluate(table(s)))
    want = np.asarray(path.point_at_distance(s))
    assert np.hypot(*(got - want).T).max() <= 1e-9 * path.length
    assert table(s[:2]).tolist() == [0.0, float(path.n_segments)]
    assert 0.0 < table.error <= 0.25e-9


def test_table_rows_track_exact_rows():
    """A batch with the table follows a batch with exact inversion to about tol·length."""
    paths = [LOOP_A, OPEN]
    rows = _rows(2, 30, paths, False)
    a, b = FollowerBatch(paths), FollowerBatch(paths, inversion="table", tol=1e-9)
    for row in rows:
        a.add(**row)
        b.add(**row)
    for dt in (0.3, 1.7, 0.01, 5.0):
        a.update(dt)
        b.update(dt)
        assert np.abs(a.positions - b.positions).max() <= 2e-9 * OPEN.length
    assert b.table_error[0] > 0.0 and a.table_error == (0.0, 0.0)


# -- bad input ---------------------------------------------------------------------------------


def test_bad_rows_leave_the_batch_unchanged():
    """Each bad column raises naming the row and the column, and nothing changes."""
    batch = FollowerBatch([LINE, LOOP_A])
    batch.add_many([1.0, 2.0], mode="loop")
    batch.update(0.5)
    before = _snapshot(batch)
    cases: list[tuple[dict[str, Any], str]] = [
        ({"speed": [1.0, math.nan]}, r"row 1, column 'speed': must be finite, got nan"),
        ({"speed": [1.0, 1.0], "start": [0.0, math.inf]}, r"row 1, column 'start': must be fin"),
        (
            {"speed": [1.0] * 3, "lateral_offset": [0.0, 0.0, math.nan]},
            r"row 2, column 'lateral_offset'",
        ),
        ({"speed": [1.0, -2.0]}, r"row 1, column 'speed': must be >= 0 in 'once' mode, got -2"),
        ({"speed": [1.0, 2.0], "start": [9.0, 1.0]}, r"row 0, column 'start': must be in \[0,"),
        (
            {"speed": [1.0, 2.0], "mode": ["loop", "lop"]},
            r"row 1, column 'mode': must be one of .* got 'lop'; did you mean 'loop'",
        ),
        ({"speed": [1.0, 2.0], "path": [0, 2]}, r"row 1, column 'path': no path 2"),
        ({"speed": [1.0, 2.0, 3.0], "start": [0.0, 1.0]}, r"one length \(rows\), got speed 3"),
        ({"speed": np.ones((2, 5))}, r"rows must have 1 to 4 columns .* got width 5"),
        ({"speed": np.ones((2, 2, 2))}, r"column 'speed' must be a number or 1-D"),
    ]
    for kwargs, message in cases:
        speed = kwargs.pop("speed")
        with pytest.raises(ValueError, match=message):
            batch.add_many(speed, **kwargs)
        assert _snapshot(batch) == before
    with pytest.raises(TypeError, match=r"column 'path' must be integers"):
        batch.add_many([1.0], path=[0.5])
    with pytest.raises(TypeError, match=r"column 'start' must be real numbers"):
        batch.add_many([1.0], start=["x"])
    assert _snapshot(batch) == before


def test_bad_ids_speeds_and_dt():
    """Unknown ids, a negative 'once' speed and a bad dt raise and change nothing."""
    batch = FollowerBatch(LINE)
    ids = batch.add_many([1.0, 2.0, 3.0])
    batch.remove([ids[1]])
    before = _snapshot(batch)
    with pytest.raises(ValueError, match=r"ids\[1\] = 1 is not a row of this batch"):
        batch.remove([0, 1])
    with pytest.raises(ValueError, match=r"ids\[0\] = 7 is not a row"):
        batch.set_speed([7], 1.0)
    with pytest.raises(ValueError, match=r"row 1, column 'speed': must be >= 0 in 'once'"):
        batch.set_speed([0, 2], [1.0, -1.0])
    with pytest.raises(ValueError, match=r"row 0, column 'speed': must be finite"):
        batch.set_speed([0], math.nan)
    with pytest.raises(TypeError, match=r"ids must be integer row ids"):
        batch.remove([0.0])
    with pytest.raises(ValueError, match=r"^id = 9 is not a row"):
        batch.index_of(9)
    with pytest.raises(ValueError, match=r"dt must be >= 0, got -1"):
        batch.update(-1.0)
    assert _snapshot(batch) == before


def test_bad_construction():
    """Paths, inversion and tol are checked, naming them."""
    with pytest.raises(ValueError, match=r"inversion must be one of .* did you mean \['table'"):
        FollowerBatch(LINE, inversion="tabel")
    with pytest.raises(ValueError, match=r"tol must be > 0, got 0"):
        FollowerBatch(LINE, tol=0.0)
    with pytest.raises(ValueError, match=r"at least one path"):
        FollowerBatch([])
    with pytest.raises(TypeError, match=r"paths\[1\]: path must be a curve or spline"):
        FollowerBatch([LINE, object()])
    line3 = LinearBezier((0.0, 0.0, 0.0), (1.0, 2.0, 2.0))
    with pytest.raises(ValueError, match=r"one dimension, got dims \[2, 3\]"):
        FollowerBatch([LINE, line3])
    batch3 = FollowerBatch(line3)
    with pytest.raises(ValueError, match=r"row 0, column 'lateral_offset': needs a 2-D path"):
        batch3.add(1.0, lateral_offset=1.0)
    batch3.add(1.5)
    batch3.update(1.0)
    assert np.allclose(batch3.positions, [[0.5, 1.0, 1.0]], rtol=0.0, atol=1e-15)
    with pytest.raises(ValueError, match=r"angles need a 2-D path, got dim=3"):
        _ = batch3.angles


@given(
    st.integers(0, 2**16),
    st.integers(4, 12),
    st.sampled_from([0.5, 1.0]),
    st.booleans(),
)
def test_table_property_on_random_splines(seed: int, n: int, alpha: float, closed: bool):
    """For random centripetal / chordal Catmull-Roms: points within tol·length of the exact
    inversion, t(s) non-decreasing, and the exact end parameters at 0 and the length."""
    rng = np.random.default_rng(seed)
    pts = rng.uniform(0.0, 500.0, (n, 2))
    path = CatmullRom(pts, alpha=alpha, closed=closed)
    table = ArcLookup(path, "table", 1e-8)
    s = np.sort(rng.uniform(0.0, path.length, 400))
    t = table(s)
    err = np.hypot(*(np.asarray(path.evaluate(t)) - path.point_at_distance(s)).T)
    assert err.max() <= 1e-8 * path.length
    assert (np.diff(t) >= 0.0).all()
    assert table(np.array([0.0, path.length])).tolist() == [0.0, float(path.n_segments)]


def test_table_on_curves_that_stop():
    """A cubic Bezier with zero-length handles stops at both ends (|P'| = 0, t ~ √s there):
    the cells near the stops are halved until the error is within tol."""
    curve = CubicBezier((0.0, 0.0), (0.0, 0.0), (100.0, 50.0), (100.0, 50.0))
    assert curve.velocity(0.0) == (0.0, 0.0)
    table = ArcLookup(curve, "table", 1e-10)
    s = np.concatenate([np.geomspace(1e-12, 1.0, 200), np.linspace(0.0, curve.length, 2000)])
    s = np.concatenate([s, curve.length - s[:200]])
    err = np.hypot(*(np.asarray(curve.evaluate(table(s))) - curve.point_at_distance(s)).T)
    assert err.max() <= 1e-10 * curve.length
