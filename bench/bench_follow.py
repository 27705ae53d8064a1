"""Path followers: 1,000 and 10,000 ``PathFollower``s on one 50-point spline, per frame.

Every follower runs in ``"loop"`` mode on one closed uniform Catmull-Rom spline through 50
points, each with its own start and speed, and each frame calls ``update(1/60)`` on all of
them. Measured side by side in the same run against what a user would write by hand:

- *hand loop*: a minimal pure-Python loop over lists of distances: ``s = (s + v·dt) % L``,
  a bisect into a precomputed arc-length table (32 chords per segment, linear in between),
  then the Hermite cubic by Horner from precomputed power coefficients. No checks, no
  callbacks, no exact ends, table-accurate only (~1e-4 of a segment), so it is a floor.
- *hand numpy*: the same loop on arrays (``np.interp`` + Horner), the batch floor.

Rows: the bare follower (``update`` only), the game's use (a target sprite written each
frame with ``rotate=True``, which also evaluates the tangent), the same followers in one
``Tweener`` (``tweener.update(dt)`` once a frame), and the batch path: one
``FollowerBatch`` (exact inversion, as PathFollower) holding all of them as arrays
(positions, then also the angles). Ours
does more per object (argument checks, Newton-exact arc length, knot and loop events, the
angle), so the goal is a small constant factor over the hand loop, not parity; the ratio
says how small.
"""

from __future__ import annotations

import bisect
import math
import random
import statistics
import time
from collections.abc import Callable

import numpy as np

from bench._harness import ns, per_call, table, us
from tweenlib.batch import FollowerBatch
from tweenlib.curves import CatmullRom
from tweenlib.follow import PathFollower
from tweenlib.tween import Tweener

DT = 1.0 / 60.0
COUNTS = (1_000, 10_000)
TABLE_STEPS = 32


def track_points() -> list[tuple[float, float]]:
    """50 points on a wobbly closed loop (fixed seed); bench_pygame_glue uses them too."""
    rng = random.Random(5)
    pts = []
    for i in range(50):
        a = 2.0 * math.pi * i / 50
        r = 250.0 + rng.uniform(-60.0, 60.0)
        pts.append((480.0 + r * math.cos(a), 300.0 + 0.8 * r * math.sin(a)))
    return pts


def _hermite_coefficients(pts: list[tuple[float, float]]) -> list[tuple[float, ...]]:
    """Per segment (ax, bx, cx, dx, ay, by, cy, dy) of the closed uniform Catmull-Rom."""
    n = len(pts)
    vel = [
        ((pts[(i + 1) % n][0] - pts[i - 1][0]) / 2, (pts[(i + 1) % n][1] - pts[i - 1][1]) / 2)
        for i in range(n)
    ]
    out = []
    for i in range(n):
        j = (i + 1) % n
        row: list[float] = []
        for k in range(2):
            a, d, u, v = pts[i][k], pts[j][k], vel[i][k], vel[j][k]
            row += [a, u, 3 * (d - a) - 2 * u - v, 2 * (a - d) + u + v]
        out.append(tuple(row))
    return out


def _arc_table(coefs: list[tuple[float, ...]]) -> tuple[list[float], list[float]]:
    """Cumulative chord lengths ``s`` at parameters ``t`` (TABLE_STEPS chords a segment)."""
    ss, ts = [0.0], [0.0]
    px, py = _horner(coefs[0], 0.0)
    for i, c in enumerate(coefs):
        for k in range(1, TABLE_STEPS + 1):
            u = k / TABLE_STEPS
            x, y = _horner(c, u)
            ss.append(ss[-1] + math.hypot(x - px, y - py))
            ts.append(i + u)
            px, py = x, y
    return ss, ts


def _horner(c: tuple[float, ...], u: float) -> tuple[float, float]:
    return (
        c[0] + u * (c[1] + u * (c[2] + u * c[3])),
        c[4] + u * (c[5] + u * (c[6] + u * c[7])),
    )


class _Sprite:
    """What a game passes as target: a position and an angle."""

    def __init__(self) -> None:
        self.pos = (0.0, 0.0)
        self.angle = 0.0


def _rows(n: int, path: CatmullRom, coefs: list[tuple[float, ...]]) -> list[list[object]]:
    rng = random.Random(n)
    L = path.length
    starts = [rng.uniform(0.0, L) for _ in range(n)]
    speeds = [rng.uniform(40.0, 160.0) for _ in range(n)]

    bare = [
        PathFollower(path, speed=v, mode="loop", start=s)
        for s, v in zip(starts, speeds, strict=True)
    ]
    sprites = [_Sprite() for _ in range(n)]
    full = [
        PathFollower(path, speed=v, mode="loop", start=s, target=t, rotate=True)
        for s, v, t in zip(starts, speeds, sprites, strict=True)
    ]

    tweener = Tweener()
    driven = [_Sprite() for _ in range(n)]
    for s, v, t in zip(starts, speeds, driven, strict=True):
        tweener.add(PathFollower(path, speed=v, mode="loop", start=s, target=t, rotate=True))

    def step_tweener() -> None:
        tweener.update(DT)

    group = FollowerBatch(path, inversion="exact", capacity=n)
    group.add_many(speeds, start=starts, mode="loop")

    def step_group() -> None:
        group.update(DT)

    def step_group_angles() -> None:
        group.update(DT)
        _ = group.angles

    def step_bare() -> None:
        for f in bare:
            f.update(DT)

    def step_full() -> None:
        for f in full:
            f.update(DT)

    ss, ts = _arc_table(coefs)
    hand_L = ss[-1]
    hand_s = [s * hand_L / L for s in starts]
    out_x, out_y = [0.0] * n, [0.0] * n
    last = len(ss) - 2

    def step_hand() -> None:
        for i in range(n):
            s = (hand_s[i] + speeds[i] * DT) % hand_L
            hand_s[i] = s
            k = min(bisect.bisect_right(ss, s) - 1, last)
            t = ts[k] + (s - ss[k]) / (ss[k + 1] - ss[k]) * (ts[k + 1] - ts[k])
            j = int(t)
            out_x[i], out_y[i] = _horner(coefs[j], t - j)

    ss_a, ts_a = np.array(ss), np.array(ts)
    coef_a = np.array(coefs)
    s_a, v_a = np.array(hand_s), np.array(speeds)
    m = len(coefs)

    def step_numpy() -> None:
        np.mod(s_a + v_a * DT, hand_L, out=s_a)
        t = np.interp(s_a, ss_a, ts_a)
        j = np.minimum(t.astype(np.intp), m - 1)
        u = t - j
        c = coef_a[j]
        _ = c[:, 0] + u * (c[:, 1] + u * (c[:, 2] + u * c[:, 3]))
        _ = c[:, 4] + u * (c[:, 5] + u * (c[:, 6] + u * c[:, 7]))

    ours = {
        "PathFollower.update": step_bare,
        "... + target + rotate": step_full,
        "... driven by one Tweener": step_tweener,
        "FollowerBatch.update (batch, exact)": step_group,
        "... + angles": step_group_angles,
    }
    times = _rounds({**ours, "hand": step_hand, "numpy": step_numpy})
    rows: list[list[object]] = []
    for name in ours:
        mine = times[name]
        rows.append([
            f"{n:,}", name, us(_median(mine) / n), us(_median(times["hand"]) / n),
            _median_ratio(mine, times["hand"]), ns(_median(times["numpy"]) / n),
            _median_ratio(mine, times["numpy"]),
        ])  # fmt: skip
    return rows


ROUNDS = 7
MIN_TIME = 0.05


def _rounds(fns: dict[str, Callable[[], None]]) -> dict[str, list[float]]:
    """Seconds per call of each ``fn``, one sample per round with every fn measured back to
    back in each round: the machine is shared, so ratios are taken within a round."""
    numbers = {}
    for name, fn in fns.items():  # calls per sample: enough to last MIN_TIME
        start = time.perf_counter()
        fn()
        numbers[name] = max(1, int(MIN_TIME / max(time.perf_counter() - start, 1e-9)))
    out: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(ROUNDS):
        for name, fn in fns.items():
            k = numbers[name]
            start = time.perf_counter()
            for _ in range(k):
                fn()
            out[name].append((time.perf_counter() - start) / k)
    return out


def _median(xs: list[float]) -> float:
    return statistics.median(xs)


def _median_ratio(ours: list[float], theirs: list[float]) -> str:
    """Median over rounds of ours / theirs, with the spread (min-max) of the rounds."""
    rs = sorted(a / b for a, b in zip(ours, theirs, strict=True))
    return f"{statistics.median(rs):.3g} ({rs[0]:.3g}-{rs[-1]:.3g})"


def _path_costs(path: CatmullRom) -> list[list[str]]:
    """Where a follower's time goes: the path calls one update makes, timed alone."""
    d, t = 0.37 * path.length, path.t_at_distance(0.37 * path.length)
    ds = np.linspace(0.0, path.length, 10_000)
    ts = path.t_at_distance(ds)
    rows = []
    for name, one, many in [
        ("t_at_distance", lambda: path.t_at_distance(d), lambda: path.t_at_distance(ds)),
        ("evaluate", lambda: path.evaluate(t), lambda: path.evaluate(ts)),
        ("velocity", lambda: path.velocity(t), lambda: path.velocity(ts)),
    ]:
        rows.append([f"path.{name}", us(per_call(one)), ns(per_call(many) / ds.size)])
    return rows


def run() -> str:
    """Markdown: ns per follower per frame, ours against the hand loops."""
    pts = track_points()
    path = CatmullRom(pts, closed=True)
    coefs = _hermite_coefficients(pts)
    rows = [row for n in COUNTS for row in _rows(n, path, coefs)]
    header = [
        "followers",
        "ours",
        "ours µs/follower",
        "hand loop µs",
        "ours / hand loop (min-max)",
        "hand numpy ns",
        "ours / hand numpy (min-max)",
    ]
    note = (
        "One closed Catmull-Rom through 50 points (length "
        f"{path.length:.1f}), loop mode, each follower its own start and speed, "
        "`update(1/60)` on every follower once a frame; per follower, medians of 7 rounds, each "
        "round timing every variant back to back, the ratios taken within a round. "
        "The hand loops are floors (no checks, events, exact ends or angle; table-accurate "
        "arc length)."
    )
    costs = (
        "Where the time goes: one `PathFollower.update` does the work of `t_at_distance` and "
        "`evaluate` once (and `velocity` with `rotate=True`), through the curve's unchecked "
        "scalar pieces on a running frame (the same bits, without the calls' checks); each "
        "public call timed alone on the same spline, scalar (one call) and batch (per "
        "element of 10,000):"
    )
    return "\n\n".join(
        [
            note,
            table(header, rows),
            costs,
            table(["call", "scalar µs", "batch ns/element"], _path_costs(path)),
        ]
    )
