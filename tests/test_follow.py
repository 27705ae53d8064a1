"""Tests for tweenlib.follow: path followers by arc length, speed or duration."""

from __future__ import annotations

import gc
import itertools
import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.optimize import brentq

from tests.helpers import numpy_calls
from tweenlib.follow import MODES, FollowPath, PathFollower, follow_path

# -- independent test paths with closed-form arc length --------------------------------------


class Polyline:
    """Straight segments through ``pts``: arc length is exact (sum of segment lengths)."""

    def __init__(self, pts: list[tuple[float, float]], closed: bool = False) -> None:
        P = np.array(pts, dtype=float)
        if closed:
            P = np.vstack([P, P[:1]])
        self.P, self.closed, self.n_segments = P, closed, len(P) - 1
        self.seg = np.hypot(*np.diff(P, axis=0).T)
        self.cum = np.concatenate([[0.0], np.cumsum(self.seg)])
        self.length = float(self.cum[-1])

    def _loc(self, t: Any) -> tuple[Any, Any]:
        t = np.asarray(t, dtype=float)
        if self.closed:
            t = np.mod(t, self.n_segments)
        i = np.minimum(t.astype(int), self.n_segments - 1)
        return i, t - i

    def evaluate(self, t: Any) -> Any:
        i, u = self._loc(t)
        p = (1.0 - u)[..., None] * self.P[i] + u[..., None] * self.P[i + 1]
        return p if isinstance(t, np.ndarray) else tuple(float(x) for x in p)

    def velocity(self, t: Any) -> Any:
        i, _ = self._loc(t)
        v = self.P[i + 1] - self.P[i]
        return v if isinstance(t, np.ndarray) else tuple(float(x) for x in v)

    def distance_at(self, t: float) -> float:
        i, u = self._loc(t)
        return float(self.cum[i] + u * self.seg[i])

    def t_at_distance(self, s: Any) -> Any:
        s_arr = np.asarray(s, dtype=float)
        s_arr = np.mod(s_arr, self.length) if self.closed else s_arr
        i = np.clip(np.searchsorted(self.cum, s_arr, side="right") - 1, 0, self.n_segments - 1)
        t = i + (s_arr - self.cum[i]) / self.seg[i]
        t = np.where(s_arr >= self.length, float(self.n_segments), t)  # exact end
        return t if isinstance(s, np.ndarray) else float(t)


class Circle:
    """Closed circle of radius R about c, n segments, counter-clockwise in maths axes."""

    closed = True

    def __init__(self, R: float = 50.0, c: tuple[float, float] = (10.0, -5.0), n: int = 4):
        self.R, self.c, self.n_segments = R, c, n
        self.length = 2.0 * math.pi * R

    def _theta(self, t: Any) -> Any:
        return 2.0 * np.pi * np.mod(t, self.n_segments) / self.n_segments

    def evaluate(self, t: Any) -> Any:
        th = self._theta(t)
        p = np.stack([self.c[0] + self.R * np.cos(th), self.c[1] + self.R * np.sin(th)], -1)
        return p if isinstance(t, np.ndarray) else tuple(float(x) for x in p)

    def velocity(self, t: Any) -> Any:
        th, w = self._theta(t), 2.0 * np.pi * self.R / self.n_segments
        v = np.stack([-w * np.sin(th), w * np.cos(th)], -1)
        return v if isinstance(t, np.ndarray) else tuple(float(x) for x in v)

    def distance_at(self, t: float) -> float:
        return float(self._theta(t) * self.R)

    def t_at_distance(self, s: Any) -> Any:
        t = np.mod(s, self.length) / self.length * self.n_segments
        return t if isinstance(s, np.ndarray) else float(t)


def _parabola_s(x: float) -> float:
    """Arc length of y = x² from 0 to x (closed form)."""
    return x * math.sqrt(1.0 + 4.0 * x * x) / 2.0 + math.asinh(2.0 * x) / 4.0


class SlowParabola:
    """y = x² through x = t³, t = u − 1 for u in [0, 2]: the speed is 0 at u = 1 (a
    zero-length handle) while the direction (+x) is continuous there."""

    closed = False
    n_segments = 2
    length = 2.0 * _parabola_s(1.0)

    def evaluate(self, u: float) -> tuple[float, float]:
        x = (u - 1.0) ** 3
        return (x, x * x)

    def velocity(self, u: float) -> tuple[float, float]:
        t = u - 1.0
        return (3.0 * t * t, 6.0 * t**5)

    def distance_at(self, u: float) -> float:
        return _parabola_s((u - 1.0) ** 3) + _parabola_s(1.0)

    def t_at_distance(self, s: float) -> float:
        if s <= 0.0:
            return 0.0
        if s >= self.length:
            return 2.0
        x = brentq(lambda x: _parabola_s(x) + _parabola_s(1.0) - s, -1.0, 1.0, xtol=1e-15)
        return 1.0 + math.copysign(abs(x) ** (1.0 / 3.0), x)


class Cusp:
    """Semicubical parabola (t², t³), t = u − 1: the direction flips at the cusp u = 1."""

    closed = False
    n_segments = 2

    @staticmethod
    def _s(t: float) -> float:
        return math.copysign(((4.0 + 9.0 * t * t) ** 1.5 - 8.0) / 27.0, t)

    length = 2.0 * ((13.0**1.5 - 8.0) / 27.0)

    def evaluate(self, u: float) -> tuple[float, float]:
        t = u - 1.0
        return (t * t, t**3)

    def velocity(self, u: float) -> tuple[float, float]:
        t = u - 1.0
        return (2.0 * t, 3.0 * t * t)

    def distance_at(self, u: float) -> float:
        return self._s(u - 1.0) + self.length / 2.0

    def t_at_distance(self, s: float) -> float:
        r = s - self.length / 2.0
        t2 = ((27.0 * abs(r) + 8.0) ** (2.0 / 3.0) - 4.0) / 9.0
        return 1.0 + math.copysign(math.sqrt(max(t2, 0.0)), r)


OPEN = Polyline([(0.0, 0.0), (30.0, 0.0), (30.0, 40.0), (-10.0, 40.0)])  # length 110
CLOSED = Polyline([(0.0, 0.0), (30.0, 0.0), (30.0, 40.0), (0.0, 40.0)], closed=True)  # 140
CIRCLE = Circle()
PATHS = {"open": OPEN, "closed": CLOSED, "circle": CIRCLE}


def smoothstep(t: float) -> float:
    return t * t * (3.0 - 2.0 * t)


class Log:
    """Records every callback as a tuple, in call order."""

    def __init__(self) -> None:
        self.calls: list[tuple[Any, ...]] = []
        self.follower: Any = None

    def watch(self, f: PathFollower) -> PathFollower:
        self.follower = f
        return f

    def kw(self) -> dict[str, Any]:
        return {
            "on_point": lambda i: self.calls.append(("point", i)),
            "on_loop": lambda: self.calls.append(("loop",)),
            "on_complete": lambda: self.calls.append(("complete",)),
        }


def _close(p: tuple[float, ...], q: tuple[float, ...], tol: float = 1e-12) -> bool:
    scale = 1.0 + max(abs(x) for x in (*p, *q))
    return all(abs(a - b) <= tol * scale for a, b in zip(p, q, strict=True))


# -- frame-split invariance --------------------------------------------------------------------

configs = st.fixed_dictionaries(
    {
        "path": st.sampled_from(sorted(PATHS)),
        "mode": st.sampled_from(MODES),
        "by_speed": st.booleans(),
        "value": st.floats(0.5, 200.0),
        "backwards": st.booleans(),
        "start": st.floats(0.0, 1.0),
        "eased": st.sampled_from([None, smoothstep, "out_elastic", "in_out_back"]),
        "lateral": st.sampled_from([0.0, 3.5]),
    }
)
#: Dyadic frame times: their sums are exact, so one update of the sum is the same time span.
dyadic_dts = st.lists(st.integers(0, 256).map(lambda k: k / 64.0), min_size=1, max_size=12)


def make(cfg: dict[str, Any], log: Log | None = None) -> PathFollower:
    path = PATHS[cfg["path"]]
    kw: dict[str, Any] = dict(log.kw() if log else {})
    if cfg["by_speed"]:
        back = cfg["backwards"] and cfg["mode"] != "once"
        kw["speed"] = -cfg["value"] if back else cfg["value"]
    else:
        kw["duration"] = cfg["value"] / 4.0
        kw["ease"] = cfg["eased"]
    f = PathFollower(
        path,
        mode=cfg["mode"],
        start=cfg["start"] * path.length,
        lateral_offset=cfg["lateral"],
        rotate=True,
        **kw,
    )
    return log.watch(f) if log else f


@given(configs, dyadic_dts)
def test_frame_split_gives_same_positions_and_callbacks(cfg: dict[str, Any], dts: list[float]):
    """Any split of a span into updates matches one update of the span (values and logs)."""
    log_a, log_b = Log(), Log()
    a, b = make(cfg, log_a), make(cfg, log_b)
    left_a = sum(a.update(dt) for dt in dts)
    left_b = b.update(sum(dts))
    assert log_a.calls == log_b.calls
    assert _close(a.position, b.position)
    assert abs(a.distance - b.distance) <= 1e-12 * (1.0 + b.path.length)
    assert math.isclose(a.angle, b.angle, abs_tol=1e-9) or abs(abs(a.angle - b.angle) - 360) < 1e-9
    assert abs(left_a - left_b) <= 1e-9
    assert a.done == b.done


@given(configs, st.lists(st.floats(0.0, 3.0), min_size=1, max_size=8))
def test_frame_split_with_any_floats_gives_same_positions(cfg: dict[str, Any], dts: list[float]):
    """Non-dyadic frame times: positions agree to 1e-12 of the path size."""
    a, b = make(cfg), make(cfg)
    for dt in dts:
        a.update(dt)
    b.update(math.fsum(dts))
    assert _close(a.position, b.position, 1e-11)


# -- ends and exactness ------------------------------------------------------------------------


@pytest.mark.parametrize("name", sorted(PATHS))
@pytest.mark.parametrize("by_speed", [True, False])
def test_once_ends_exactly_on_the_path_end(name: str, by_speed: bool):
    """'once' finishes on the path's end point exactly, with the right leftover."""
    path = PATHS[name]
    kw = {"speed": 7.0} if by_speed else {"duration": 3.0, "ease": smoothstep}
    f = PathFollower(path, **kw)
    total = path.length / 7.0 if by_speed else 3.0
    assert f.update(total * 0.75) == 0.0
    leftover = f.update(total * 0.25 + 0.5)
    assert f.position == path.evaluate(float(path.n_segments))
    assert f.done and f.progress == 1.0 and f.distance == path.length
    assert math.isclose(leftover, 0.5, abs_tol=1e-12)
    assert f.update(0.25) == 0.25  # done: nothing consumed


@pytest.mark.parametrize("name", sorted(PATHS))
@pytest.mark.parametrize("kw", [{"speed": 13.0}, {"speed": -13.0}, {"duration": 1.7}])
def test_full_pingpong_returns_exactly_to_start(name: str, kw: dict[str, float]):
    """After two legs (out and back) a pingpong follower is at its start exactly."""
    path = PATHS[name]
    f = PathFollower(path, mode="pingpong", **kw)
    start = f.position
    assert start == path.evaluate(0.0)
    f.update(f.leg_time)
    assert f.position == path.evaluate(float(path.n_segments))
    f.update(f.leg_time)
    assert f.position == start
    g = PathFollower(path, mode="pingpong", **kw)
    g.update(2.0 * g.leg_time)
    assert g.position == start


def test_started_at_the_end_completes_on_the_first_update():
    """A follower started at the end of 'once' completes on its first update (dt == 0
    changes nothing, as everywhere in the engine), handing back the whole dt."""
    log = Log()
    f = log.watch(PathFollower(OPEN, speed=1.0, start=OPEN.length, **log.kw()))
    assert f.update(0.0) == 0.0 and not f.done and log.calls == []
    assert f.update(0.5) == 0.5 and f.done
    assert log.calls == [("complete",)]
    f.update(1.0)
    assert log.calls == [("complete",)] and f.position == OPEN.evaluate(3.0)


# -- on_point and on_loop ----------------------------------------------------------------------


def test_on_point_order_pingpong_open_path():
    """Pingpong on an open 4-point path fires 1 2 3, turn, 2 1 0, turn."""
    log = Log()
    f = log.watch(PathFollower(OPEN, speed=10.0, mode="pingpong", **log.kw()))
    f.update(2.0 * f.leg_time)
    p = [("point", i) for i in (1, 2, 3)]
    q = [("point", i) for i in (2, 1, 0)]
    assert log.calls == [*p, ("loop",), *q, ("loop",)]


def test_on_point_order_loop_open_path_jumps_back():
    """Loop on an open path: arriving at the end fires n, the lap, then 0 it jumps onto."""
    log = Log()
    f = log.watch(PathFollower(OPEN, speed=10.0, mode="loop", **log.kw()))
    f.update(2.0 * f.leg_time + 1e-9)
    lap = [("point", i) for i in (1, 2, 3)]
    assert log.calls == [*lap, ("loop",), ("point", 0), *lap, ("loop",), ("point", 0)]


def test_on_point_closed_path_wrap_point_is_zero_and_backwards():
    """A closed path reports the wrap point as 0; a negative speed visits points downward."""
    log = Log()
    f = log.watch(PathFollower(CLOSED, speed=10.0, mode="loop", **log.kw()))
    f.update(f.leg_time * 1.4)
    assert log.calls == [("point", i) for i in (1, 2, 3, 0)] + [("loop",), ("point", 1)]
    log2 = Log()
    g = log2.watch(PathFollower(CLOSED, speed=-10.0, mode="loop", **log2.kw()))
    g.update(g.leg_time)
    assert log2.calls == [("point", i) for i in (3, 2, 1, 0)] + [("loop",)]


def test_huge_dt_fires_every_crossing_once_in_order():
    """One update of 500 laps fires 500·n points and 500 loops, interleaved in time order."""
    log = Log()
    f = log.watch(PathFollower(CLOSED, duration=0.01, mode="loop", **log.kw()))
    f.update(5.0 + 0.001)
    lap = [("point", i) for i in (1, 2, 3, 0)]
    want = [c for k in range(1, 501) for c in (*lap, ("loop",))]
    assert log.calls == want


def test_once_fires_last_point_then_complete():
    """'once' fires each point and then on_complete, once, even overshooting a lot."""
    log = Log()
    f = log.watch(PathFollower(OPEN, speed=5.0, **log.kw()))
    assert math.isclose(f.update(1e6), 1e6 - OPEN.length / 5.0)
    assert log.calls == [("point", 1), ("point", 2), ("point", 3), ("complete",)]


def test_start_on_a_knot_does_not_fire_it():
    """The start position is not 'passed'; arriving at the next knot fires it."""
    log = Log()
    f = log.watch(PathFollower(OPEN, speed=1.0, start=30.0, mode="loop", **log.kw()))
    f.update(1.0)
    assert log.calls == []
    f.update(39.0)
    assert log.calls == [("point", 2)]


# -- constant speed, angle, lateral offset -----------------------------------------------------


@given(st.floats(1.0, 300.0), st.floats(0.001, 0.1))
def test_constant_speed_by_arc_length_on_a_circle(speed: float, dt: float):
    """Equal frames move equal arc (measured by the angle turned on the circle)."""
    f = PathFollower(CIRCLE, speed=speed, mode="loop")
    c, R = CIRCLE.c, CIRCLE.R
    prev = math.atan2(f.position[1] - c[1], f.position[0] - c[0])
    for _ in range(10):
        f.update(dt)
        th = math.atan2(f.position[1] - c[1], f.position[0] - c[0])
        arc = ((th - prev) % (2.0 * math.pi)) * R
        assert abs(arc - speed * dt) <= 1e-9 * CIRCLE.length
        prev = th


def test_constant_speed_across_polyline_corners():
    """Distance along the path grows by speed·dt across corners (exact arc length)."""
    f = PathFollower(OPEN, speed=7.0)
    for k in range(1, 15):
        f.update(1.0)
        assert math.isclose(f.distance, 7.0 * k, abs_tol=1e-9)


def _wrap(a: float) -> float:
    return (a + 180.0) % 360.0 - 180.0


@given(st.floats(0.0, 1.0), st.floats(-90.0, 90.0))
def test_angle_matches_analytic_circle_tangent(frac: float, offset: float):
    """angle = −degrees(atan2(dy, dx)) of the tangent (−sin θ, cos θ), plus the offset."""
    f = PathFollower(CIRCLE, speed=10.0, mode="loop", angle_offset=offset)
    f.update(frac * f.leg_time)
    th = 2.0 * math.pi * frac
    want = -math.degrees(math.atan2(math.cos(th), -math.sin(th))) + offset
    assert abs(_wrap(f.angle - want)) <= 1e-9


def test_pingpong_going_back_faces_the_way_it_travels():
    """On the return leg the angle turns by 180 degrees."""
    out = PathFollower(OPEN, speed=10.0, mode="pingpong")
    out.update(0.2 * out.leg_time)
    back = PathFollower(OPEN, speed=10.0, mode="pingpong")
    back.update(1.8 * back.leg_time)
    assert math.isclose(out.distance, back.distance)
    assert out.angle == 0.0  # first segment runs +x
    assert abs(_wrap(back.angle - 180.0)) <= 1e-12


def test_screen_angles_follow_pygame_rotate_convention():
    """Up the screen (−y) is +90 degrees, down the screen (+y) is −90."""
    f = PathFollower(OPEN, speed=1.0)
    f.update(35.0)  # on the segment from (30, 0) to (30, 40): +y, down the screen
    assert f.angle == -90.0
    g = PathFollower(OPEN, speed=-1.0, mode="loop", start=35.0)
    assert g.angle == 90.0


def test_zero_speed_point_uses_the_chord_and_does_not_flip():
    """Where the path's speed is 0 (u = 1 on y = x² traced by x = t³) the angle is the
    chord's (+x) and the angles on either side approach it smoothly."""
    path = SlowParabola()
    mid = path.length / 2.0
    angles = []
    for d in (mid - 1e-3, mid - 1e-6, mid, mid + 1e-6, mid + 1e-3):
        f = PathFollower(path, speed=1.0, start=d)
        angles.append(f.angle)
    assert path.velocity(path.t_at_distance(mid)) == (0.0, 0.0)
    assert all(abs(a) < 0.2 for a in angles)  # ~ −2x·180/π near x ≈ 0.001
    assert abs(angles[2]) <= 1e-4
    b = PathFollower(path, speed=-1.0, mode="loop", start=mid)
    assert abs(_wrap(b.angle - 180.0)) <= 1e-4


def test_true_cusp_angle_is_finite_and_between_the_two_directions():
    """At the cusp of (t², t³) the heading is the chord's (vertical), never NaN."""
    path = Cusp()
    f = PathFollower(path, speed=1.0, start=path.length / 2.0, lateral_offset=2.0)
    assert abs(abs(f.angle) - 90.0) <= 1e-3
    assert all(math.isfinite(x) for x in f.position)


@given(st.floats(0.0, 1.0), st.floats(-20.0, 20.0))
def test_lateral_offset_keeps_distance_from_the_path(frac: float, offset: float):
    """On a circle the lane is a concentric circle: positive offsets lie outside (the left
    of the motion, which is clockwise on a y-down screen)."""
    f = PathFollower(CIRCLE, speed=10.0, mode="pingpong", lateral_offset=offset)
    f.update(frac * 2.0 * f.leg_time)
    r = math.dist(f.position, CIRCLE.c)
    assert abs(r - (CIRCLE.R + offset)) <= 1e-9


def test_lateral_offset_side_on_a_straight_segment():
    """Moving +x on screen, a positive offset is to the left: up the screen (−y)."""
    f = PathFollower(OPEN, speed=1.0, lateral_offset=2.0)
    f.update(10.0)
    assert f.position == (10.0, -2.0)


# -- speed changes, controls, targets ----------------------------------------------------------


def test_speed_change_mid_run_continues_from_where_it_is():
    """Changing speed rebases: distance is the sum of speed·time pieces."""
    f = PathFollower(CLOSED, speed=4.0, mode="loop")
    f.update(5.0)
    f.speed = 10.0
    f.update(3.0)
    assert math.isclose(f.distance, 50.0, abs_tol=1e-9)
    f.speed = -2.0
    f.update(30.0)
    assert math.isclose(f.distance, (50.0 - 60.0) % CLOSED.length, abs_tol=1e-9)
    f.speed = 0.0
    f.update(100.0)
    assert math.isclose(f.distance, 130.0, abs_tol=1e-9) and f.leg_time == math.inf


@given(st.floats(0.1, 40.0), dyadic_dts, dyadic_dts)
def test_frame_split_holds_after_a_speed_change(v: float, before: list[float], after: list[float]):
    """Two followers given the same change at the same time stay equal for any later split."""
    log_a, log_b = Log(), Log()
    a = log_a.watch(PathFollower(OPEN, speed=3.0, mode="pingpong", **log_a.kw()))
    b = log_b.watch(PathFollower(OPEN, speed=3.0, mode="pingpong", **log_b.kw()))
    for dt in before:
        a.update(dt)
    b.update(sum(before))
    a.speed = b.speed = v
    for dt in after:
        a.update(dt)
    b.update(sum(after))
    assert log_a.calls == log_b.calls
    assert _close(a.position, b.position)


def test_pause_time_scale_and_kill():
    """pause/resume stop time, time_scale multiplies it, kill ends without on_complete."""
    log = Log()
    f = log.watch(PathFollower(OPEN, speed=1.0, **log.kw()))
    f.pause()
    assert f.update(5.0) == 0.0 and f.distance == 0.0 and f.paused
    f.resume()
    f.time_scale = 2.0
    f.update(5.0)
    assert f.distance == 10.0
    f.kill()
    assert f.killed and f.update(1.0) == 1.0 and f.distance == 10.0
    assert log.calls == []


class Sprite:
    def __init__(self) -> None:
        self.pos: Any = None
        self.angle: Any = None
        self.groups = 1

    def alive(self) -> bool:
        return self.groups > 0


def test_writes_position_and_angle_to_the_target():
    """Each update writes target.pos (a tuple) and target.angle with rotate=True."""
    s = Sprite()
    f = PathFollower(OPEN, speed=1.0, target=s, rotate=True)
    assert s.pos is None  # nothing written before the first update
    f.update(35.0)
    assert s.pos == (30.0, 5.0) and s.angle == -90.0


def test_dotted_attr_writes_through():
    """attr='rect.center' sets target.rect.center."""

    class Holder:
        def __init__(self) -> None:
            self.rect = Sprite()

    h = Holder()
    f = PathFollower(OPEN, speed=1.0, target=h, attr="rect.pos")
    f.update(2.0)
    assert h.rect.pos == (2.0, 0.0)


def test_dies_with_its_target():
    """A collected target or a sprite no longer alive() ends the follower quietly."""
    log = Log()
    s = Sprite()
    f = log.watch(PathFollower(OPEN, speed=1.0, target=s, **log.kw()))
    del s
    gc.collect()
    f.update(1.0)  # finds the target gone: killed quietly, as the engine's tweens are
    assert f.killed and f.update(1.0) == 1.0 and log.calls == []
    t = Sprite()
    g = PathFollower(OPEN, speed=1.0, target=t)
    g.update(1.0)
    t.groups = 0
    g.update(1.0)
    assert g.killed and t.pos == (1.0, 0.0)


def test_follow_path_adds_to_the_tweener():
    """follow_path makes a follower for the target and hands it to tweener.add."""

    class Tweener:
        def __init__(self) -> None:
            self.added: list[Any] = []

        def add(self, anim: Any) -> Any:
            self.added.append(anim)
            return anim

    tw, s = Tweener(), Sprite()
    f = follow_path(tw, s, OPEN, speed=2.0, mode="loop")
    assert tw.added == [f] and f.mode == "loop"
    f.update(1.0)
    assert s.pos == (2.0, 0.0)


def test_paths_conform_to_the_protocol():
    """The test paths satisfy FollowPath (runtime-checkable)."""
    assert all(isinstance(p, FollowPath) for p in (*PATHS.values(), SlowParabola(), Cusp()))


# -- batch path --------------------------------------------------------------------------------


@given(configs, st.lists(st.floats(0.0, 5.0), min_size=1, max_size=6))
def test_batch_positions_match_scalar_updates(cfg: dict[str, Any], dts: list[float]):
    """positions_after(array) equals copies updated by each dt, to 1e-12."""
    f = make(cfg)
    f.update(0.37)
    batch = f.positions_after(np.array(dts))
    assert batch.shape == (len(dts), 2)
    for dt, row in zip(dts, batch, strict=True):
        g = make(cfg)
        g.update(0.37)
        g.update(dt)
        assert _close(tuple(row), g.position, 1e-11)


def test_batch_path_handles_zero_speed_points():
    """The chord fallback applies on the batch path too (no NaN at a zero-speed knot)."""
    f = PathFollower(Polyline([(0.0, 0.0), (10.0, 0.0)]), speed=1.0, lateral_offset=1.0)
    out = f.positions_after(np.array([0.0, 5.0, 20.0]))
    assert np.array_equal(out, [[0.0, -1.0], [5.0, -1.0], [10.0, -1.0]])


# -- bad input ---------------------------------------------------------------------------------


def test_zero_length_path_is_rejected():
    """A path of zero length cannot be followed."""
    with pytest.raises(ValueError, match=r"length > 0, got length=0\.0"):
        PathFollower(Polyline([(1.0, 1.0), (1.0, 1.0)]), speed=1.0)


def test_path_without_the_protocol_is_rejected():
    """A non-path names the members it lacks."""
    with pytest.raises(TypeError, match="list lacks length, evaluate"):
        PathFollower([(0, 0), (1, 1)], speed=1.0)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({}, r"exactly one of speed or duration, got speed=None, duration=None"),
        ({"speed": 1.0, "duration": 2.0}, r"exactly one .* speed=1\.0, duration=2\.0"),
        ({"speed": -1.0}, r"speed must be >= 0 in 'once' mode, got -1\.0"),
        ({"duration": 0.0}, r"duration must be > 0, got 0\.0"),
        ({"duration": -2.0}, r"duration must be > 0, got -2\.0"),
        ({"speed": math.nan}, r"speed must be finite, got nan"),
        ({"speed": math.inf, "mode": "loop"}, r"speed must be finite, got inf"),
        ({"duration": math.inf}, r"duration must be finite, got inf"),
        (
            {"speed": 1.0, "mode": "ping-pong"},
            r"mode must be one of .* got 'ping-pong'; did "
            r"you mean \['pingpong'",
        ),
        ({"speed": 1.0, "mode": "loops"}, r"did you mean \['loop'"),
        ({"speed": 1.0, "start": -1.0}, r"start must be >= 0, got -1\.0"),
        ({"speed": 1.0, "start": 111.0}, r"start must be <= path length 110\.0, got 111\.0"),
        ({"speed": 1.0, "start": math.nan}, r"start must be finite, got nan"),
        ({"speed": 1.0, "angle_offset": math.inf}, r"angle_offset must be finite, got inf"),
        ({"speed": 1.0, "lateral_offset": math.nan}, r"lateral_offset must be finite"),
        ({"speed": 1.0, "ease": smoothstep}, r"ease needs duration"),
        ({"duration": 1.0, "ease": 3}, r"ease must be a callable or an easing name, got 3"),
        ({"duration": 1.0, "ease": lambda t: t + 1}, r"ease must map 0\.0 to 0\.0, got"),
        ({"speed": 1.0, "on_point": 5}, r"on_point must be callable or None, got 5"),
        ({"speed": "fast"}, r"speed must be a real number, got 'fast'"),
    ],
)
def test_bad_arguments_raise_naming_them(kw: dict[str, Any], match: str):
    """Each bad argument raises at construction with its name and value."""
    err = TypeError if "real number" in match or "callable" in match else ValueError
    with pytest.raises(err, match=match):
        PathFollower(OPEN, **kw)


def test_bad_attr_suggests_close_names():
    """A dotted attr whose hop does not exist names it and the close matches."""

    class Holder:
        rect = Sprite()

    with pytest.raises(
        ValueError,
        match=r"Holder object has no attribute 'rec' for property 'rec.pos'; did you mean \['r",
    ):
        PathFollower(OPEN, speed=1.0, target=Holder(), attr="rec.pos")
    with pytest.raises(ValueError, match=r"property path must be dotted identifiers"):
        PathFollower(OPEN, speed=1.0, target=Holder(), attr="rect..pos")


@pytest.mark.parametrize(
    ("dt", "err", "match"),
    [
        (-0.1, ValueError, r"dt must be >= 0, got -0\.1"),
        (math.nan, ValueError, r"dt must be finite, got nan"),
        (math.inf, ValueError, r"dt must be finite, got inf"),
        ("1", TypeError, r"dt must be a real number, got '1'"),
    ],
)
def test_bad_dt_raises_and_changes_nothing(dt: Any, err: type[Exception], match: str):
    """A bad dt raises naming it and leaves the follower where it was."""
    f = PathFollower(OPEN, speed=1.0)
    f.update(3.0)
    with pytest.raises(err, match=match):
        f.update(dt)
    assert f.distance == 3.0


def test_bad_speed_change_changes_nothing():
    """A rejected speed setter leaves speed and position unchanged."""
    f = PathFollower(OPEN, speed=2.0)
    f.update(1.0)
    with pytest.raises(ValueError, match=r"speed must be >= 0 in 'once' mode, got -3"):
        f.speed = -3
    with pytest.raises(ValueError, match=r"speed must be finite, got nan"):
        f.speed = math.nan
    f.update(1.0)
    assert f.speed == 2.0 and f.distance == 4.0
    g = PathFollower(OPEN, duration=2.0)
    with pytest.raises(ValueError, match=r"speed cannot be set on a follower made with duration"):
        g.speed = 1.0


def test_rotate_needs_a_2d_path():
    """rotate and lateral_offset are 2-D ideas; a 3-D path says so."""
    path3 = Polyline([(0.0, 0.0), (1.0, 1.0)])
    path3.P = np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]])
    with pytest.raises(ValueError, match=r"need a 2-D path, got dim=3"):
        PathFollower(path3, speed=1.0, rotate=True)


def test_bad_time_scale_and_batch_input():
    """time_scale and positions_after check their input."""
    f = PathFollower(OPEN, speed=1.0)
    with pytest.raises(ValueError, match=r"time_scale must be >= 0, got -1"):
        f.time_scale = -1
    with pytest.raises(ValueError, match=r"dts must be >= 0, got -1\.0"):
        f.positions_after(np.array([1.0, -1.0]))


# -- tweenlib splines, against scipy ------------------------------------------------------------

TRACK = [(0.0, 0.0), (120.0, 10.0), (150.0, 90.0), (60.0, 140.0), (-20.0, 80.0)]


def _spline(closed: bool = True) -> Any:
    from tweenlib.curves import CatmullRom

    return CatmullRom(TRACK, closed=closed)


def _arc(path: Any, t0: float, t1: float) -> float:
    """Arc length between two parameters by scipy's adaptive quadrature of |velocity|."""
    from scipy.integrate import quad

    def speed(t: float) -> float:
        return math.hypot(*path.velocity(t))

    cuts = [t0, *range(math.floor(t0) + 1, math.ceil(t1)), t1]  # split at knots: smooth pieces
    return sum(
        quad(speed, a, b, epsabs=1e-13, epsrel=1e-13)[0] for a, b in itertools.pairwise(cuts)
    )


def test_spline_reference_values():
    """Pinned values: closed uniform Catmull-Rom through TRACK, by an independent Hermite
    evaluation with scipy quad/brentq arc length (length 512.8234495124824)."""
    f = PathFollower(_spline(), speed=37.5, mode="loop", rotate=True)
    assert math.isclose(f.path.length, 512.8234495124824, rel_tol=1e-13)
    f.update(4.0)  # distance 150
    assert math.isclose(f.position[0], 138.86192989999134, rel_tol=1e-12)
    assert math.isclose(f.position[1], 28.98021104128748, rel_tol=1e-12)
    assert math.isclose(f.angle, -56.62339125747902, rel_tol=1e-12)
    f.update(183.25 / 37.5)  # distance 333.25
    assert math.isclose(f.position[0], 47.87072143061671, rel_tol=1e-11)
    assert math.isclose(f.position[1], 137.60181409661223, rel_tol=1e-11)
    assert math.isclose(f.angle, 162.40653736568632, rel_tol=1e-11)


def test_spline_constant_speed_measured_by_scipy_arc_length():
    """Successive positions at equal dt are speed·dt apart along the curve (scipy quad)."""
    path = _spline()
    f = PathFollower(path, speed=90.0, mode="loop")
    dt = 0.05
    t_prev = path.t_at_distance(f.distance)
    for _ in range(40):
        f.update(dt)
        t = path.t_at_distance(f.distance)
        assert _close(path.evaluate(t), f.position)
        step = _arc(path, t_prev, t) if t >= t_prev else _arc(path, t_prev, 5.0) + _arc(path, 0, t)
        assert abs(step - 90.0 * dt) <= 1e-9 * path.length
        t_prev = t


def test_spline_angle_matches_finite_differences_of_positions():
    """The analytic heading equals the direction of the follower's own motion."""
    path = _spline()
    for d in np.linspace(1.0, path.length - 1.0, 23):
        f = PathFollower(path, speed=1.0, start=float(d), rotate=True)
        a, b = (
            PathFollower(path, speed=1.0, start=d - 1e-5),
            PathFollower(path, speed=1.0, start=d + 1e-5),
        )
        dx, dy = b.position[0] - a.position[0], b.position[1] - a.position[1]
        assert abs(_wrap(f.angle + math.degrees(math.atan2(dy, dx)))) <= 1e-5


@given(st.floats(0.0, 1.0), st.sampled_from([-6.0, -1.5, 2.0, 6.0]))
def test_spline_lateral_offset_distance_is_the_offset(frac: float, offset: float):
    """The nearest point of the path to a laned follower is |offset| away (scipy minimise)."""
    from scipy.optimize import minimize_scalar

    path = _spline()
    f = PathFollower(path, speed=1.0, mode="loop", start=frac * path.length, lateral_offset=offset)
    t0 = path.t_at_distance(f.distance)
    q = f.position

    def gap(t: float) -> float:
        p = path.evaluate(t % 5.0)
        return math.dist(p, q)

    res = minimize_scalar(
        gap, bounds=(t0 - 0.2, t0 + 0.2), method="bounded", options={"xatol": 1e-12}
    )
    assert abs(res.fun - abs(offset)) <= 1e-7


def test_open_spline_once_ends_on_its_last_point_exactly():
    """'once' on an open spline ends on the last interpolated point, bit for bit."""
    path = _spline(closed=False)
    f = PathFollower(path, duration=2.0, ease="in_out_cubic")
    f.update(1.0)
    assert f.position != TRACK[-1]
    f.update(1.0)
    assert f.position == TRACK[-1] and f.done


def test_spline_on_point_fires_in_the_frame_that_reaches_the_knot():
    """With small frames, on_point(i) fires in the update whose distance span holds knot i."""
    path = _spline()
    knots = [path.distance_at(float(i)) for i in range(5)] + [path.length]
    hits: list[tuple[int, float, float]] = []
    fired: list[int] = []
    f = PathFollower(path, speed=100.0, mode="loop", on_point=fired.append)
    for _ in range(120):  # 1200 units: two laps of 512.8 and 174.4 more
        lo = f.distance
        f.update(0.1)
        hi = f.distance if f.distance > lo else f.distance + path.length
        hits += [(i, lo, hi) for i in fired]
        fired.clear()
    assert [i for i, _, _ in hits] == [1, 2, 3, 4, 0] * 2 + [1]
    for i, lo, hi in hits:
        d = knots[i] if i else path.length
        assert lo < d <= hi or lo < d + path.length <= hi


def test_ease_by_name_matches_the_easing_function():
    """ease='in_out_cubic' is tweenlib.easing.get('in_out_cubic')."""
    from tweenlib import easing

    a = PathFollower(OPEN, duration=2.0, ease="in_out_cubic")
    b = PathFollower(OPEN, duration=2.0, ease=easing.get("in_out_cubic"))
    a.update(0.6)
    b.update(0.6)
    assert a.position == b.position
    assert math.isclose(a.distance, OPEN.length * easing.get("in_out_cubic")(0.3))
    with pytest.raises(ValueError, match=r"unknown easing 'in_out_cubik'; closest: in_out_cubic"):
        PathFollower(OPEN, duration=2.0, ease="in_out_cubik")


def test_zero_length_bezier_handles_take_the_chord_direction():
    """A Bezier spline with a handle on its knot (P1 = P0) heads toward the next control
    point there, and is continuous with the headings next to it."""
    from tweenlib.curves import BezierSpline

    ctrl = [
        (0.0, 0.0),
        (0.0, 0.0),
        (40.0, 30.0),
        (80.0, 30.0),
        (80.0, 30.0),
        (120.0, 30.0),
        (160.0, 0.0),
    ]
    path = BezierSpline(ctrl)
    assert path.velocity(0.0) == (0.0, 0.0) and path.velocity(1.0) == (0.0, 0.0)
    limit = -math.degrees(math.atan2(30.0, 40.0))  # the direction P0 -> P2
    at = [PathFollower(path, speed=1.0, start=d, rotate=True).angle for d in (0.0, 1e-6, 1e-4)]
    assert abs(at[0] - limit) <= 1e-2  # the curvature is infinite there: angles move fast
    assert limit < at[0] < at[1] < at[2]  # ... but monotonically, without a flip
    mid = path.distance_at(1.0)
    near = [
        PathFollower(path, speed=1.0, start=mid + e, rotate=True).angle for e in (-1e-4, 0.0, 1e-4)
    ]
    assert max(near) - min(near) <= 0.05 and abs(near[1]) <= 1e-3  # flat (+x) at the join


def test_three_dimensional_spline_is_followed():
    """Any dimension works for position (rotation is 2-D only)."""
    from tweenlib.curves import CatmullRom

    path = CatmullRom([(0, 0, 0), (1, 2, 3), (4, 4, 4)])
    f = PathFollower(path, speed=1.0)
    f.update(1e3)
    assert f.position == (4.0, 4.0, 4.0)
    assert f.positions_after(np.array([0.0])).shape == (1, 3)


# -- the engine: Tweener, composition, controls, scalar path -----------------------------------


def test_tweener_add_and_follow_path_drive_the_target():
    """tweener.add(PathFollower(...)) and follow_path both run on the Tweener's clock; a
    finished 'once' follower leaves the Tweener after firing on_complete."""
    from tweenlib.tween import Tweener

    tw, s, done = Tweener(), Sprite(), []
    f = follow_path(tw, s, OPEN, speed=10.0, rotate=True, on_complete=lambda: done.append(1))
    other = Sprite()
    g = tw.add(PathFollower(CLOSED, speed=5.0, mode="loop", target=other))
    assert len(tw) == 2
    tw.update(3.5)
    assert s.pos == (30.0, 5.0) and s.angle == -90.0
    tw.time_scale = 2.0
    tw.update(4.0)  # 80 more units: past the end (110) at 10/s
    assert s.pos == OPEN.evaluate(3.0) and f.done and done == [1]
    assert len(tw) == 1 and g.distance == 5.0 * 11.5
    with pytest.raises(RuntimeError, match="driven by its Tweener"):
        g.update(0.1)


def test_callbacks_interleave_in_time_with_other_animations():
    """Knots and a tween's on_complete in one Tweener update fire in time order."""
    from tweenlib.tween import Tween, Tweener

    log: list[str] = []
    tw = Tweener()
    tw.add(PathFollower(OPEN, speed=30.0, on_point=lambda i: log.append(f"point {i}")))
    tw.add(Tween(0.0, 1.0, 2.0, on_complete=lambda: log.append("tween done")))
    tw.update(10.0)  # knots at 1 s, 70/30 s, 110/30 s; the tween ends at 2 s
    assert log == ["point 1", "tween done", "point 2", "point 3"]


@given(dyadic_dts)
def test_frame_split_through_a_tweener(dts: list[float]):
    """Split invariance holds when the Tweener's clock drives the follower."""
    from tweenlib.tween import Tweener

    logs: list[list[int]] = [[], []]
    tws = [Tweener(), Tweener()]
    fs = [
        t.add(PathFollower(CLOSED, speed=37.0, mode="pingpong", on_point=log.append))
        for t, log in zip(tws, logs, strict=True)
    ]
    for dt in dts:
        tws[0].update(dt)
    tws[1].update(sum(dts))
    assert logs[0] == logs[1] and _close(fs[0].position, fs[1].position)


def test_in_a_sequence_a_once_follower_is_a_step():
    """A 'once' follower has a finite duration, so it can be a step of a Sequence."""
    from tweenlib.tween import Tween

    f = PathFollower(OPEN, duration=2.0)
    after = Tween(0.0, 1.0, 1.0)
    seq = f + after
    assert seq.total_duration == 3.0
    seq.update(1.0)
    assert f.distance == OPEN.length / 2.0 and after.value == 0.0
    seq.update(1.5)
    assert f.position == OPEN.evaluate(3.0) and after.value == 0.5
    with pytest.raises(RuntimeError, match="nested in a Sequence"):
        f.restart()


def test_seek_reverse_restart():
    """seek jumps (callbacks optional), reverse plays back, restart returns to the start."""
    log = Log()
    f = log.watch(PathFollower(OPEN, speed=10.0, mode="loop", start=5.0, **log.kw()))
    f.seek(4.0)
    assert f.distance == 45.0 and log.calls == []
    f.seek(2.0, fire_callbacks=True)  # back over knot 1 at 30
    assert math.isclose(f.distance, 25.0) and log.calls == [("point", 1)]
    f.reverse()
    f.update(1.0)
    assert math.isclose(f.distance, 15.0) and abs(_wrap(f.angle - 180.0)) < 1e-12
    f.play()
    f.speed = 20.0
    f.update(1.0)
    assert math.isclose(f.distance, 35.0)
    f.restart()
    assert f.distance == 5.0 and f.elapsed == 0.0 and f.speed == 20.0
    f.update(1.0)
    assert math.isclose(f.distance, 25.0)


def test_loop_counts_legs():
    """loop counts laps (or pingpong turns) from the start, in either direction."""
    f = PathFollower(CLOSED, speed=10.0, mode="loop", start=70.0)
    f.update(2.3 * f.leg_time)
    assert f.loop == 2
    g = PathFollower(CLOSED, speed=-10.0, mode="pingpong", start=70.0)
    g.update(1.5 * g.leg_time)
    assert g.loop == 2 and math.isclose(f.progress, 0.8) and g.progress == 1.0


def test_scalar_path_makes_no_numpy_call():
    """update() on a tweenlib spline is pure Python: plain floats and tuples throughout."""
    s = Sprite()
    f = PathFollower(
        _spline(), speed=40.0, mode="pingpong", target=s, rotate=True, on_point=[].append
    )
    f.update(0.01)
    assert numpy_calls(lambda: [f.update(0.37) for _ in range(30)]) == []
    assert type(s.pos) is tuple and all(type(x) is float for x in (*s.pos, s.angle))


def test_start_with_duration_is_a_fraction_of_the_first_legs_time():
    """With duration, start = s begins s/length of the way through the leg's time: at
    length·ease(s/length), which is s without an ease."""
    from tweenlib import easing

    plain = PathFollower(OPEN, duration=4.0, start=55.0)
    eased = PathFollower(OPEN, duration=4.0, start=55.0, ease="in_quad")
    assert plain.distance == 55.0 and eased.distance == OPEN.length * 0.25
    eased.update(1.0)  # half + a quarter of the leg's time
    assert math.isclose(eased.distance, OPEN.length * easing.get("in_quad")(0.75))
    assert eased.total_duration == 2.0


def test_overshooting_ease_is_held_at_the_ends():
    """in_back dips below 0 early on: the follower waits at the start instead."""
    f = PathFollower(OPEN, duration=1.0, ease="in_back", rotate=True)
    f.update(0.1)
    assert f.distance == 0.0 and f.position == OPEN.evaluate(0.0)
    assert f.positions_after(np.array([0.0, 0.9]))[0].tolist() == [0.0, 0.0]


def test_batch_path_when_paused_killed_or_finished_stays_put():
    """positions_after follows the follower's rate: frozen when paused, killed or done."""
    f = PathFollower(OPEN, speed=10.0)
    f.update(2.0)
    here = [list(f.position)] * 2
    f.pause()
    assert f.positions_after(np.array([0.5, 3.0])).tolist() == here
    f.resume()
    f.time_scale = 2.0
    assert np.allclose(f.positions_after(np.array([0.5])), [[30.0, 0.0]], rtol=0, atol=1e-12)
    f.update(100.0)
    assert f.positions_after(np.array([1.0]))[0].tolist() == list(OPEN.evaluate(3.0))


def test_follower_without_target_and_repr():
    """A follower needs no target; its props are empty and repr names the set-up."""
    f = PathFollower(CIRCLE, duration=2.0, mode="pingpong")
    assert f.target is None and f.props == () and f.mode == "pingpong"
    assert repr(f) == "PathFollower(Circle, duration=2.0, mode='pingpong')"
    s = Sprite()
    g = PathFollower(CIRCLE, speed=1.0, target=s, rotate=True)
    assert g.target is s and g.props == ("pos", "angle")


def test_elastic_ease_fires_a_knot_on_every_pass():
    """out_elastic swings back and forth across the last knots: one on_point per pass, in
    the order a dense independent sampling of the eased distance finds, for any split."""
    from tweenlib import easing

    path = Polyline([(0.0, 0.0), (100.0, 0.0), (110.0, 0.0)])
    ease = easing.get("out_elastic")
    d = [min(max(ease(x), 0.0), 1.0) * 110.0 for x in np.linspace(0.0, 1.0, 100_001)]
    want: list[int] = []
    for lo, hi in itertools.pairwise(d):  # arrival rule: (lo, hi] going up, [hi, lo) down
        want += [i for i, k in ((1, 100.0), (2, 110.0)) if lo < k <= hi]
        want += [i for i, k in ((2, 110.0), (1, 100.0)) if hi <= k < lo]
    assert want.count(1) >= 3 and want[-1] == 2
    logs: list[list[int]] = [[], []]
    for log, dts in zip(logs, ([1.0], [0.013] * 80), strict=True):
        f = PathFollower(path, duration=1.0, ease=ease, on_point=log.append)
        for dt in dts:
            f.update(dt)
    assert logs[0] == logs[1] == want


def test_pygame_rect_and_sprite_targets():
    """A zero-size (falsy) Rect is still written; a Sprite's rect.center through the dotted
    path; a killed Sprite (alive() False) ends the follower."""
    pygame = pytest.importorskip("pygame")
    rect = pygame.Rect(0, 0, 0, 0)
    assert not rect
    f = PathFollower(OPEN, speed=4.0, target=rect, attr="center")
    f.update(2.0)
    assert rect.center == (8, 0)
    sprite = pygame.sprite.Sprite(group := pygame.sprite.Group())
    sprite.rect = getattr(pygame, "FRect", pygame.Rect)(0, 0, 10, 10)  # FRect: pygame-ce only
    g = PathFollower(OPEN, speed=4.0, target=sprite, attr="rect.center")
    g.update(2.5)
    assert sprite.rect.center == (10.0, 0.0)
    sprite.kill()
    g.update(1.0)
    assert g.killed and sprite.rect.center == (10.0, 0.0) and len(group) == 0


def test_a_single_bezier_curve_is_a_path():
    """A Curve (no n_segments, not closed) has two interpolated points: 0 and 1."""
    from tweenlib.curves import CubicBezier

    curve = CubicBezier((0, 0), (40, -60), (80, 60), (120, 0))
    points: list[int] = []
    f = PathFollower(curve, speed=50.0, rotate=True, on_point=points.append)
    f.update(f.leg_time * 0.5)
    assert abs(_wrap(f.angle - -math.degrees(math.atan2(*curve.velocity(0.5)[::-1])))) < 1e-9
    f.update(f.leg_time)
    assert f.position == (120.0, 0.0) and points == [1] and f.done


def test_tweener_follow_path_adds_a_follower_that_kill_and_tweens_of_find() -> None:
    """Tweener.follow_path creates the follower; tweens_of and kill(target) see it."""
    from tweenlib.curves import LinearBezier
    from tweenlib.tween import Tweener

    class Ship:
        pos = (0.0, 0.0)

    ship, tweener = Ship(), Tweener()
    follower = tweener.follow_path(ship, LinearBezier((0, 0), (100, 0)), speed=50.0)
    assert isinstance(follower, PathFollower)
    tweener.update(1.0)
    assert ship.pos == pytest.approx((50.0, 0.0), abs=1e-9)
    assert tweener.tweens_of(ship) == [follower]
    tweener.kill(ship)
    where = ship.pos
    tweener.update(1.0)
    assert ship.pos == where and follower.killed


# -- the lean per-frame path --------------------------------------------------------------------


def _tweenlib_paths() -> dict[str, Any]:
    from tweenlib.curves import BSpline, CatmullRom, CubicBezier

    return {
        "closed": CatmullRom(TRACK, closed=True),
        "open": CatmullRom(TRACK),
        "bspline": BSpline(TRACK),
        # a zero-length handle: speed 0 at both ends, so the angle takes the chord there
        "stop": CubicBezier((0.0, 0.0), (0.0, 0.0), (80.0, 60.0), (120.0, 0.0)),
        "polyline": CLOSED,  # not a tweenlib curve: the lean path calls its public methods
    }


LEAN_PATHS = _tweenlib_paths()

lean_configs = st.fixed_dictionaries(
    {
        "path": st.sampled_from(sorted(LEAN_PATHS)),
        "mode": st.sampled_from(MODES),
        "by_speed": st.booleans(),
        "value": st.floats(0.5, 200.0),
        "backwards": st.booleans(),
        "start": st.floats(0.0, 1.0),
        "eased": st.sampled_from([None, "in_out_back"]),
        "lateral": st.sampled_from([0.0, 3.5]),
        "rotate": st.booleans(),
        "target": st.sampled_from([None, "pos", "rect.pos"]),
        "callbacks": st.booleans(),
    }
)
#: Frames (a dyadic or any dt) and, between them, the controls a game uses.
lean_ops = st.lists(
    st.one_of(
        st.integers(0, 128).map(lambda k: ("dt", k / 64.0)),
        st.floats(0.0, 2.0).map(lambda x: ("dt", x)),
        st.sampled_from([("pause",), ("resume",), ("reverse",), ("die",)]),
        st.floats(0.0, 150.0).map(lambda v: ("speed", v)),
        st.floats(0.0, 1.0).map(lambda x: ("seek", x)),
        st.floats(0.0, 3.0).map(lambda x: ("scale", x)),
    ),
    min_size=1,
    max_size=25,
)


class _Holder:
    def __init__(self) -> None:
        self.rect = Sprite()


def _make_pair(cfg: dict[str, Any]) -> tuple[list[Any], list[Any]]:
    """The same follower twice, ``(follower, log, target)``: lean, and always general
    (``frame_policy="general"``: the engine's general path, the path's public calls)."""
    out = []
    for policy in ("auto", "general"):
        log = Log()
        kw: dict[str, Any] = dict(log.kw()) if cfg["callbacks"] else {}
        if cfg["by_speed"]:
            back = cfg["backwards"] and cfg["mode"] != "once"
            kw["speed"] = -cfg["value"] if back else cfg["value"]
        else:
            kw["duration"] = cfg["value"] / 4.0
            kw["ease"] = cfg["eased"]
        target: Any = None
        if cfg["target"] is not None:
            target = Sprite() if cfg["target"] == "pos" else _Holder()
            kw.update(target=target, attr=cfg["target"])
        path = LEAN_PATHS[cfg["path"]]
        f = PathFollower(
            path,
            mode=cfg["mode"],
            start=cfg["start"] * path.length,
            lateral_offset=cfg["lateral"],
            rotate=cfg["rotate"],
            frame_policy=policy,
            **kw,
        )
        out.append([f, log, target])
    return out[0], out[1]


def _apply(op: tuple[Any, ...], f: PathFollower, target: Any) -> Any:
    """Run one op; returns update's leftover (or the op name for a control)."""
    name = op[0]
    if name == "dt":
        return f.update(op[1])
    if name == "pause":
        f.pause()
    elif name == "resume":
        f.resume()
    elif name == "reverse":
        f.reverse()
    elif name == "die" and target is not None:
        (target if isinstance(target, Sprite) else target.rect).groups = 0
    elif name == "speed" and f.speed is not None:
        f.speed = op[1] if f.mode == "once" or op[1] < 75.0 else 75.0 - op[1]
    elif name == "seek" and not f.killed:
        f.seek(op[1] * min(f.total_duration, 10.0), fire_callbacks=True)
    elif name == "scale":
        f.time_scale = op[1]
    return name


def _state(f: PathFollower, log: Log, target: Any) -> tuple[Any, ...]:
    angle = f.angle  # (every LEAN_PATHS path is 2-D)
    written = None
    if target is not None:
        s = target if isinstance(target, Sprite) else target.rect
        written = (s.pos, s.angle)
    return (f.position, f.distance, f.progress, angle, f.loop, f.done, f.killed, written,
            list(log.calls))  # fmt: skip


@given(lean_configs, lean_ops)
def test_lean_path_equals_the_general_path_to_the_bit(cfg: dict[str, Any], ops: list[Any]):
    """Frames on the lean path give exactly (==) the general path's positions, angles,
    writes, leftovers and callback logs, through pauses, reversals, seeks, speed and time
    scale changes and a target dying."""
    (f, log_f, tf), (g, log_g, tg) = _make_pair(cfg)
    for op in ops:
        assert _apply(op, f, tf) == _apply(op, g, tg)
        assert _state(f, log_f, tf) == _state(g, log_g, tg)


@given(lean_configs, st.lists(st.integers(0, 128).map(lambda k: k / 64.0), max_size=20))
def test_lean_path_in_a_tweener_equals_the_general_path(cfg: dict[str, Any], dts: list[float]):
    """Driven by a Tweener (its sync), the lean frames equal the general ones."""
    from tweenlib.tween import Tweener

    (f, log_f, tf), (g, log_g, tg) = _make_pair(cfg)
    tw_f, tw_g = Tweener(), Tweener()
    tw_f.add(f)
    tw_g.add(g)
    for dt in dts:
        tw_f.update(dt)
        tw_g.update(dt)
        assert _state(f, log_f, tf) == _state(g, log_g, tg)
        assert len(tw_f) == len(tw_g)


def test_running_frames_take_the_lean_path():
    """After its first frame a running follower skips the engine's general path (its
    ``general_frames`` count stays); a control sends the next frame the general way, and
    the end goes through it. Driven by a Tweener, the same."""
    from tweenlib.tween import Tweener

    s = Sprite()
    f = PathFollower(LEAN_PATHS["open"], speed=50.0, target=s, rotate=True)
    assert f.general_frames == 0
    for _ in range(5):
        f.update(0.125)
    assert f.general_frames == 1 and s.pos == f.position and f.frame_path == "lean"
    f.pause()
    assert f.frame_path == "general"
    f.resume()
    f.update(0.125)
    f.update(0.125)
    assert f.general_frames == 2
    f.update(100.0)  # past the end: the general path completes it, exactly at the end
    assert f.general_frames == 3 and f.done and f.position == LEAN_PATHS["open"].evaluate(4.0)
    tw, sprite = Tweener(), Sprite()
    driven = tw.add(PathFollower(LEAN_PATHS["open"], speed=50.0, target=sprite))
    for _ in range(5):
        tw.update(0.125)
    assert driven.general_frames == 1 and driven.frame_path == "lean"
    assert sprite.pos == driven.position
    assert driven.position == pytest.approx(LEAN_PATHS["open"].point_at_distance(31.25), abs=1e-9)


def test_frame_policy_general_keeps_frames_on_the_general_path(monkeypatch: pytest.MonkeyPatch):
    """``frame_policy="general"``: every frame through the engine's general path, and the
    path called through its public methods (no scalar evaluator); a bad policy is refused."""
    from tweenlib.curves import LinearBezier

    path = LinearBezier((0.0, 0.0), (4.0, 0.0))
    f = PathFollower(path, speed=1.0, frame_policy="general")
    lean = PathFollower(path, speed=1.0)
    calls = []
    public = LinearBezier.t_at_distance

    def t_at_distance(self: Any, s: Any) -> Any:
        calls.append(s)
        return public(self, s)

    monkeypatch.setattr(LinearBezier, "t_at_distance", t_at_distance)
    for _ in range(5):
        f.update(0.125)
        assert f.frame_path == "general"
    assert f.general_frames == 5 and len(calls) == 5
    for _ in range(5):
        lean.update(0.125)
    assert lean.general_frames == 1 and len(calls) == 5  # (its scalar pieces, taken at the start)
    assert f.position == lean.position == (0.625, 0.0)
    with pytest.raises(ValueError, match="frame_policy must be one of"):
        PathFollower(path, speed=1.0, frame_policy="lean")  # type: ignore[arg-type]


def test_scalar_evaluator_equals_the_public_calls():
    """The unchecked pieces give the bits of t_at_distance, evaluate and velocity, at the
    ends too; other paths and subclasses overriding a method get None."""
    from tweenlib.curves import CatmullRom
    from tweenlib.follow.core import scalar_evaluator
    from tweenlib.typing import ScalarEvaluable

    for path in LEAN_PATHS.values():
        if path is CLOSED:
            continue
        assert isinstance(path, ScalarEvaluable)
        ev = path.scalar_evaluator()
        assert ev is not None and scalar_evaluator(path) == ev
        L = path.length
        for s in [0.0, L, *np.random.default_rng(7).uniform(0.0, L, 300).tolist()]:
            i, u = ev.segment_at_distance(s)
            t = i + u
            assert t == path.t_at_distance(s)
            if 0.0 <= t < ev.n_segments:
                j = int(t)
                assert ev.point(ev.point_rows[j], t - j) == path.evaluate(t)
                assert ev.velocity(ev.velocity_rows[j], t - j) == path.velocity(t)

    class Shifted(CatmullRom):
        def evaluate(self, t: Any) -> Any:
            x, y = super().evaluate(t)
            return (x + 1.0, y)

    assert scalar_evaluator(OPEN) is None and Shifted(TRACK).scalar_evaluator() is None
    f = PathFollower(Shifted(TRACK), speed=10.0)
    f.update(1.0)
    assert f.position == Shifted(TRACK).evaluate(Shifted(TRACK).t_at_distance(f.distance))
