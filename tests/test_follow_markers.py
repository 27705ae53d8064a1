"""Markers, seeking by distance, pixel snapping and the follow package's structure.

The marker oracle is independent of the phase model: a follower at constant speed ``v``
from ``start`` has the unfolded travel ``u(t) = start + v·t``; its distance is ``min(u, L)``
("once"), ``u mod L`` ("loop") or the triangle wave of period ``2L`` ("pingpong"), so a
marker at ``m`` is passed where ``u`` crosses ``m + jL`` ("loop"), ``m + 2jL`` or
``2L − m + 2jL`` ("pingpong"), ``m`` ("once"), never at the start.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tweenlib.batch import FollowerBatch
from tweenlib.curves import CatmullRom, LinearBezier
from tweenlib.follow import MODES, Marker, PathFollower
from tweenlib.tween import Tweener

L = 16.0
LINE = LinearBezier((0.0, 0.0), (L, 0.0))
TRACK = CatmullRom([(0, 0), (40, 10), (80, -20), (120, 30)])
LOOP = CatmullRom([(0, 0), (40, 0), (40, 40), (0, 40)], closed=True)


def oracle(mode: str, start: float, v: float, span: float, marks: dict[str, float]) -> list[Any]:
    """``(time, name)`` of every marker pass in ``span`` seconds (module docstring)."""
    out = []
    u0, u1 = start, start + v * span
    lo, hi = min(u0, u1), max(u0, u1)
    for name, m in marks.items():
        if mode == "once":
            crossings = [m] if u0 < m <= u1 else []
        else:
            period = L if mode == "loop" else 2.0 * L
            offs = {m % period} if mode == "loop" else {m, (2.0 * L - m) % period}
            crossings = [
                o + j * period
                for o in offs
                for j in range(math.floor((lo - o) / period) - 1, math.ceil((hi - o) / period) + 2)
            ]
            crossings = [c for c in crossings if (u0 < c <= u1) or (u1 <= c < u0)]
        out += [((c - u0) / v, name) for c in crossings]
    return sorted(out)


marks_st = st.dictionaries(
    st.sampled_from(["a", "b", "c", "d"]), st.integers(0, 16).map(lambda k: k / 16.0), max_size=4
)
dyadic = st.lists(st.integers(0, 256).map(lambda k: k / 64.0), min_size=1, max_size=10)


@settings(max_examples=60, deadline=None)
@given(
    st.sampled_from(MODES),
    st.sampled_from([1.0, 4.0, 8.0, -4.0, 32.0]),
    st.integers(0, 16).map(lambda k: k / 16.0 * L),
    marks_st,
    dyadic,
)
def test_markers_fire_once_per_pass_for_every_split(
    mode: str, v: float, start: float, marks: dict[str, float], dts: list[float]
) -> None:
    """Object and batch: the oracle's passes (names in time order, times exact: dyadic
    inputs), the same for every split of the span into frames."""
    if mode == "once" and v < 0.0:
        v = -v
    want = oracle(mode, start, v, sum(dts), {n: f * L for n, f in marks.items()})
    for split in (dts, [sum(dts)]):
        names: list[str] = []
        f = PathFollower(
            LINE,
            speed=v,
            mode=mode,
            start=start,
            markers={n: Marker(fraction=x) for n, x in marks.items()},
            on_marker=names.append,
        )
        batch = FollowerBatch(LINE, markers={n: Marker(fraction=x) for n, x in marks.items()})
        batch.add(v, mode=mode, start=start)
        got_batch: list[Any] = []
        for dt in split:
            f.update(dt)
            batch.update(dt)
            mp = batch.markers_passed
            got_batch += list(zip(mp.times.tolist(), mp.names.tolist(), strict=True))
        assert sorted(names) == sorted(n for _, n in want)
        timed = sorted((round(t, 9), n) for t, n in got_batch)
        assert timed == [(round(t, 9), n) for t, n in want]
        assert [t for t, _ in got_batch] == sorted(t for t, _ in got_batch)  # time order


@settings(max_examples=40, deadline=None)
@given(
    st.sampled_from(MODES),
    st.floats(3.0, 400.0),
    st.floats(0.0, 1.0),
    st.lists(st.integers(0, 999), min_size=1, max_size=4, unique=True).map(
        lambda ks: [k / 1000.0 for k in ks]  # distinct places: no two passes at one time
    ),
    st.lists(st.floats(0.0, 0.5), min_size=1, max_size=12),
)
def test_object_and_batch_report_the_same_passes(
    mode: str, v: float, start: float, fracs: list[float], dts: list[float]
) -> None:
    """Generic floats on a curved closed path: the batch reports the object's passes, in
    the object's order."""
    markers = {f"m{i}": Marker(fraction=x) for i, x in enumerate(fracs)}
    for path in (TRACK, LOOP):
        log: list[Any] = []
        f = PathFollower(
            path,
            speed=v,
            mode=mode,
            start=start * path.length,
            markers=markers,
            on_marker=lambda n, log=log: log.append(n),
        )
        batch = FollowerBatch(path, markers=markers)
        batch.add(v, mode=mode, start=start * path.length)
        got: list[str] = []
        for dt in dts:
            f.update(dt)
            batch.update(dt)
            got += batch.markers_passed.names.tolist()
        assert got == log


def test_order_of_events_at_one_moment() -> None:
    """on_point, on_marker, on_loop, then (open loop) what the jump lands on; on_complete
    last."""
    log: list[Any] = []
    kw: dict[str, Any] = {
        "on_point": lambda i: log.append(("point", i)),
        "on_marker": lambda n: log.append(("marker", n)),
        "on_loop": lambda: log.append("loop"),
        "on_complete": lambda: log.append("complete"),
        "markers": {"end": Marker(fraction=1.0), "start": Marker(distance=0.0)},
    }
    f = PathFollower(LINE, speed=L, mode="loop", **kw)
    f.update(1.0)
    assert log == [("point", 1), ("marker", "end"), "loop", ("point", 0), ("marker", "start")]
    log.clear()
    f = PathFollower(LINE, speed=L, mode="once", **kw)
    f.update(2.0)
    assert log == [("point", 1), ("marker", "end"), "complete"]


def test_markers_with_an_ease_fire_when_the_eased_distance_passes() -> None:
    """A duration follower with smoothstep passes the marker at smoothstep(0.25) of the
    length at 0.25 s: in the frame from 0.2 s to 0.3 s, once, and once for one update."""
    for dts in ([0.1] * 10, [1.0]):
        seen: list[float] = []
        holder: list[PathFollower] = []
        f = PathFollower(
            LINE,
            duration=1.0,
            ease=lambda x: x * x * (3.0 - 2.0 * x),
            markers={"q": Marker(fraction=0.15625)},  # smoothstep(0.25) = 0.15625
            on_marker=lambda n, seen=seen, holder=holder: seen.append(holder[0].elapsed),
        )
        holder.append(f)
        for dt in dts:
            f.update(dt)
        assert len(seen) == 1
        assert seen[0] == pytest.approx(0.3 if len(dts) > 1 else 1.0)


def test_marker_checks() -> None:
    with pytest.raises(ValueError, match="exactly one"):
        Marker()
    with pytest.raises(ValueError, match="fraction must be in"):
        Marker(fraction=1.5)
    with pytest.raises(ValueError, match="distance must be finite"):
        Marker(distance=-1.0)
    with pytest.raises(TypeError, match=r"Marker\(fraction=0.8\) or Marker\(distance=0.8\)"):
        PathFollower(LINE, speed=1.0, markers={"x": 0.8})  # type: ignore[dict-item]
    with pytest.raises(ValueError, match=r"markers\['far'\].*past the end"):
        PathFollower(LINE, speed=1.0, markers={"far": Marker(distance=99.0)})
    with pytest.raises(ValueError, match=r"paths\[1\]: markers\['far'\]"):
        FollowerBatch(
            [TRACK, LINE], markers={"far": Marker(distance=20.0)}
        )  # TRACK is long enough, LINE is not
    f = PathFollower(LINE, speed=1.0, markers={"a": Marker(fraction=0.5)})
    assert f.markers == {"a": 8.0}


def test_batch_reports_many_rows_ordered_by_time_then_id() -> None:
    batch = FollowerBatch(LOOP, markers={"a": Marker(fraction=0.25), "b": Marker(fraction=0.5)})
    rng = np.random.default_rng(3)
    ids = batch.add_many(rng.uniform(-200, 200, 2000), mode="loop", start=0.0)
    batch.update(0.7)
    mp = batch.markers_passed
    assert mp.ids.size > 1000 and set(mp.ids.tolist()) <= set(ids.tolist())
    key = list(zip(mp.times.tolist(), mp.ids.tolist(), mp.markers.tolist(), strict=True))
    assert key == sorted(key)
    assert mp.names.tolist() == [batch.marker_names[i] for i in mp.markers.tolist()]
    assert batch.time == 0.7 and ((mp.times > 0.0) & (mp.times <= 0.7)).all()


# -- progress, distance, seek_distance, remaining, spline_t -------------------------------
def test_state_of_a_follower_and_its_batch_twin() -> None:
    for mode, v in (("once", 30.0), ("loop", -45.0), ("pingpong", 70.0)):
        f = PathFollower(TRACK, speed=v, mode=mode, start=10.0)
        batch = FollowerBatch(TRACK)
        i = batch.add(v, mode=mode, start=10.0)
        for dt in (0.5, 1.25, 3.0):
            f.update(dt)
            batch.update(dt)
            assert f.spline_t == TRACK.t_at_distance(f.distance)
            assert batch.spline_t[0] == pytest.approx(f.spline_t, abs=1e-12)
            assert batch.progress[0] == pytest.approx(f.progress, abs=1e-12)
            assert batch.remaining[0] == pytest.approx(f.remaining, abs=1e-9)
        f.seek_distance(33.0)
        batch.seek_distance(i, 33.0)
        assert f.distance == pytest.approx(33.0, abs=1e-12)
        assert batch.distances[0] == pytest.approx(33.0, abs=1e-12)
        f.update(0.25)
        batch.update(0.25)
        assert batch.positions[0].tolist() == pytest.approx(list(f.position), abs=1e-9)
        f.progress = 0.5
        batch.set_progress(i, 0.5)
        assert f.distance == pytest.approx(TRACK.length / 2) == batch.distances[0]


def test_remaining_points_to_the_end_of_the_leg() -> None:
    f = PathFollower(LINE, speed=4.0, mode="pingpong")
    f.update(1.0)
    assert (f.distance, f.remaining) == (4.0, 12.0)
    f.update(5.0)  # out (4 s) and 2 s back: at 8 heading to 0
    assert (f.distance, f.remaining) == (8.0, 8.0)


def test_seek_distance_fires_nothing_and_revives_a_finished_follower() -> None:
    log: list[Any] = []
    f = PathFollower(
        LINE,
        speed=4.0,
        markers={"m": Marker(fraction=0.5)},
        on_marker=log.append,
        on_complete=lambda: log.append("done"),
    )
    f.update(10.0)
    assert f.done and log == ["m", "done"]
    f.distance = 2.0  # back before the marker: nothing fires, it runs again
    assert not f.done and f.position == (2.0, 0.0) and log == ["m", "done"]
    f.update(10.0)
    assert log == ["m", "done", "m", "done"]
    with pytest.raises(ValueError, match=r"distance must be in \[0, length 16.0\], got 17"):
        f.seek_distance(17)
    with pytest.raises(ValueError, match="progress must be in"):
        f.progress = -0.1
    batch = FollowerBatch(LINE, markers={"m": Marker(fraction=0.5)})
    i = batch.add(4.0)
    batch.update(1.0)
    batch.seek_distance(i, 12.0)  # jumps over the marker: no pass reported
    batch.update(0.25)
    assert batch.markers_passed.ids.size == 0 and batch.distances[0] == 13.0
    with pytest.raises(ValueError, match="distance of id 0 must be in"):
        batch.seek_distance(i, -1.0)


# -- snapping -----------------------------------------------------------------------------
class Sprite:
    pos: Any = (0.0, 0.0)
    angle = 0.0


def test_snap_writes_whole_pixels_rounding_half_up() -> None:
    s = Sprite()
    path = LinearBezier((0.0, -3.0), (10.0, 2.0))
    f = PathFollower(path, duration=1.0, target=s, snap=True)
    for t, want in ((0.25, (3, -2)), (0.25, (5, 0)), (0.2, (7, 1))):  # halves go up
        f.update(t)
        assert s.pos == want and all(type(c) is int for c in s.pos)
    assert f.position != s.pos  # the follower's own position stays exact
    with pytest.raises(TypeError, match="snap must be a bool"):
        PathFollower(path, speed=1.0, snap=1)  # type: ignore[arg-type]


# -- structure ----------------------------------------------------------------------------
def test_follow_path_uses_the_registered_follower() -> None:
    s = Sprite()
    tw = Tweener()
    f = tw.follow_path(s, LINE, speed=8.0)
    tw.update(1.0)
    assert isinstance(f, PathFollower) and s.pos == (8.0, 0.0)


def test_write_centers_snaps_frect_rows() -> None:
    """The batch write-back: ``snap=True`` rounds FRect rows half up too (Rect rows always
    are)."""
    pygame = pytest.importorskip("pygame")
    if getattr(pygame, "FRect", None) is None:
        pytest.skip("classic pygame has no FRect")
    from tweenlib.pygame_glue.batch import write_centers

    rects = [pygame.FRect(0, 0, 10, 10), pygame.FRect(0, 0, 10, 10)]
    write_centers(rects, np.array([[12.5, 7.49], [-2.5, 0.25]]), snap=True)
    assert [tuple(r.center) for r in rects] == [(13.0, 7.0), (-2.0, 0.0)]
    write_centers(rects, np.array([[12.5, 7.49], [-2.5, 0.25]]))
    assert tuple(rects[1].center) == (-2.5, 0.25)


class Box:
    def __init__(self) -> None:
        self.x = 0.0
        self.pos = (0.0, 0.0)


@pytest.mark.parametrize("count", [1, 40])  # the scalar path and the Tweener's rows
def test_tweener_to_snaps_what_it_writes(count: int) -> None:
    """``snap=True`` writes ints ⌊x + ½⌋ on every path of the Tweener; the end lands on the
    snapped end, and the values are the unsnapped tween's rounded."""
    tw = Tweener()
    boxes, plain = [Box() for _ in range(count)], [Box() for _ in range(count)]
    for b, p in zip(boxes, plain, strict=True):
        tw.to(b, {"x": 10.5, "pos": (3.0, -7.0)}, 1.0, snap=True)
        tw.to(p, {"x": 10.5, "pos": (3.0, -7.0)}, 1.0)
    for _ in range(7):
        tw.update(0.125)
        for b, p in zip(boxes, plain, strict=True):
            assert b.x == math.floor(p.x + 0.5) and type(b.x) is int
            assert b.pos == tuple(math.floor(c + 0.5) for c in p.pos)
    tw.update(1.0)
    assert boxes[0].x == 11 and boxes[0].pos == (3, -7)
    with pytest.raises(TypeError, match="snap must be a bool"):
        tw.to(Box(), {"x": 1.0}, 1.0, snap="yes")  # type: ignore[typeddict-item]
