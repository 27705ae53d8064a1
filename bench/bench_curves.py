"""Curves: one point per call, 1e5 points in one batch, and constant-speed sampling.

Peers, measured side by side in the same run: ``splines.CatmullRom`` and
``splines.UnitSpeedAdapter`` (M. Geier's ``splines``), ``scipy.interpolate.CubicHermiteSpline``
a hand-written minimal pure-Python Hermite evaluation, and for constant speed hand-written
chord-table lookups (bisect or ``np.interp``, linear in t), and for the length of a fresh cubic
dhermes ``bezier`` (``Curve.length``, QUADPACK in Fortran). All on one 50-point 2-D
Catmull-Rom spline with natural ends (the same curve in ours and in ``splines``; scipy gets
the same points and velocities on x = 0..49, so its spline parameter equals our spline_t).
"""

from __future__ import annotations

import bisect
import math
import statistics
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt

from bench._harness import per_call, ratio, table, us

N_POINTS = 50
BATCH = 100_000
DISTANCES = 10_000
PEER_DISTANCES = 12  # splines.UnitSpeedAdapter costs ~0.1 s per point: time a few
HAND_STEPS = 32  # chords a segment in the hand-written lookup tables
HAND_FINE = 1024
T_ONE = 23.456
LENGTH_CURVES = 2000
CLOSEST_BATCH = 10_000


def _interleaved(
    fns: dict[str, Callable[[], object]], rounds: int = 7, **kw: Any
) -> dict[str, float]:
    """Median seconds per call of each fn, measured in alternating rounds.

    The machine is shared: load drifts over seconds, so timing ours and a peer back to back
    in every round (rather than all of one, then all of the other) keeps the ratio honest.
    """
    kw.setdefault("repeats", 3)
    samples: dict[str, list[float]] = {k: [] for k in fns}
    for _ in range(rounds):
        for name, fn in fns.items():
            samples[name].append(per_call(fn, **kw))
    return {k: statistics.median(v) for k, v in samples.items()}


def _points() -> Any:
    rng = np.random.default_rng(2024)
    return np.cumsum(rng.normal(size=(N_POINTS, 2)) * 10.0, axis=0)


def _ours(P: Any) -> Any:
    """Our natural-ends Catmull-Rom through the points."""
    from tweenlib.curves import CatmullRom

    return CatmullRom(P, ends="natural"), "CatmullRom"


def _natural_velocities(P: Any) -> Any:
    V = np.empty_like(P)
    V[1:-1] = (P[2:] - P[:-2]) / 2.0
    V[0] = (3.0 * (P[1] - P[0]) - V[1]) / 2.0
    V[-1] = (3.0 * (P[-1] - P[-2]) - V[-2]) / 2.0
    return V


def _minimal(P: Any, V: Any) -> Any:
    """The loop a user would write by hand: Hermite basis on Python floats."""
    pts = [tuple(p) for p in P.tolist()]
    vel = [tuple(v) for v in V.tolist()]

    def point(t: float) -> tuple[float, float]:
        i = min(int(t), len(pts) - 2)
        u = t - i
        s = 1.0 - u
        h00, h10, h01, h11 = s * s * (1 + 2 * u), s * s * u, u * u * (1 + 2 * s), -s * u * u
        (ax, ay), (ux, uy), (dx, dy), (vx, vy) = pts[i], vel[i], pts[i + 1], vel[i + 1]
        return (
            h00 * ax + h10 * ux + h01 * dx + h11 * vx,
            h00 * ay + h10 * uy + h01 * dy + h11 * vy,
        )

    return point


def _one_point(ours: Any, name: str, P: Any, V: Any) -> str:
    import splines
    from scipy.interpolate import CubicHermiteSpline

    theirs_cr = splines.CatmullRom(P, endconditions="natural")
    theirs_chs = CubicHermiteSpline(np.arange(float(N_POINTS)), P, V)
    minimal = _minimal(P, V)
    t = T_ONE
    times = _interleaved(
        {
            f"ours `{name}(P).spline(t)`": lambda: ours.spline(t),
            "ours, calling the object `s(t)`": lambda: ours(t),
            "ours `.velocity(t)`": lambda: ours.velocity(t),
            "hand-written Hermite (pure Python)": lambda: minimal(t),
            "`splines.CatmullRom.evaluate(t)`": lambda: theirs_cr.evaluate(t),
            "scipy `CubicHermiteSpline(x)(t)`": lambda: theirs_chs(t),
        },
        min_time=0.02,
    )
    agree = max(
        float(np.abs(np.array(ours(t)) - theirs_cr.evaluate(t)).max()),
        float(np.abs(np.array(ours(t)) - theirs_chs(t)).max()),
    )
    base = times[f"ours `{name}(P).spline(t)`"]
    rows = [[k, us(v), ratio(base, v)] for k, v in times.items()]
    ratio_cr = times["`splines.CatmullRom.evaluate(t)`"] / base
    ratio_chs = times["scipy `CubicHermiteSpline(x)(t)`"] / base
    goal = "met" if min(ratio_cr, ratio_chs) >= 10 else "NOT met"
    slot = times["ours, calling the object `s(t)`"] / base
    return (
        "### One point per call (one sprite), 50-point 2-D spline\n\n"
        + table(["call", "µs / call", "ours / this"], rows)
        + f"\n\nOurs is {ratio_cr:.0f}× faster than `splines` and {ratio_chs:.0f}× faster than "
        f"scipy (goal ≥ 10×: {goal}); the three agree to {agree:.1e}. Calling the object "
        f"costs {slot:.2f}× the method (CPython's ``__call__`` slot has no fast path for "
        "Python-level methods). Timed in alternating rounds, medians."
    )


def _batch_times(ours: Any, theirs: Any, t: Any) -> dict[str, float]:
    return _interleaved(
        {
            "ours": lambda: ours(t),
            "theirs": lambda: theirs(t),
            "ours_v": lambda: ours.velocity(t),
            "theirs_v": lambda: theirs(t, 1),
        },
        min_time=0.05,
    )


def _batch(ours: Any, P: Any, V: Any) -> str:
    from scipy.interpolate import CubicHermiteSpline

    theirs = CubicHermiteSpline(np.arange(float(N_POINTS)), P, V)
    t = np.random.default_rng(5).random(BATCH) * (N_POINTS - 1)
    cold = _batch_times(ours, theirs, t)
    # glibc serves blocks above its mmap threshold (128 KiB at start) with fresh pages that
    # fault on first touch; once a large block has been freed the threshold rises and numpy
    # temporaries are recycled. Ours makes ~4 MB of temporaries per 1e5 points, scipy almost
    # none, so the ratio depends on that state: measure both.
    big = np.ones(4_000_000)
    del big
    warm = _batch_times(ours, theirs, t)
    agree = float(np.abs(ours(t) - theirs(t)).max())
    rows = []
    for label, tm in (("fresh process", cold), ("after a 32 MB array was freed", warm)):
        rows += [
            [f"ours `spline(t)`, {label}", f"{tm['ours'] * 1e3:.3g}", "1"],
            [
                "scipy `CubicHermiteSpline(x)(t)`",
                f"{tm['theirs'] * 1e3:.3g}",
                ratio(tm["ours"], tm["theirs"]),
            ],
            ["ours `velocity(t)`", f"{tm['ours_v'] * 1e3:.3g}", "1"],
            ["scipy `(t, 1)`", f"{tm['theirs_v'] * 1e3:.3g}", ratio(tm["ours_v"], tm["theirs_v"])],
        ]
    r_cold, r_warm = cold["theirs"] / cold["ours"], warm["theirs"] / warm["ours"]
    goal = (
        "met"
        if min(r_cold, r_warm) >= 3
        else ("met only with a warm heap" if r_warm >= 3 else "NOT met")
    )
    return (
        f"### Batch: {BATCH:.0e} random parameters in one call\n\n"
        + table(["call", "ms / batch", "ours / this"], rows)
        + f"\n\nPoints: ours {r_cold:.1f}× faster than scipy in a fresh process and "
        f"{r_warm:.1f}× once the allocator recycles large blocks (goal ≥ 3×: {goal}); max "
        f"difference {agree:.1e}. Which state a game is in depends on what else it allocates.\n\n"
        + _fresh_batch()
    )


_FRESH = """
import json, statistics, time
import numpy as np
from scipy.interpolate import CubicHermiteSpline
from tweenlib.curves import CatmullRom
rng = np.random.default_rng(2024)
P = np.cumsum(rng.normal(size=(50, 2)) * 10.0, axis=0)
ours = CatmullRom(P, ends="natural")
theirs = CubicHermiteSpline(np.arange(50.0), P, np.asarray(ours.velocity(np.arange(50.0))))
t = np.random.default_rng(5).random(100_000) * 49
o, s = [], []
for _ in range(15):
    a = time.perf_counter(); ours(t); b = time.perf_counter(); theirs(t); c = time.perf_counter()
    o.append(b - a); s.append(c - b)
print(json.dumps([statistics.median(o), statistics.median(s)]))
"""


def _fresh_batch() -> str:
    """1e5 points against scipy in new processes (nothing allocated before: the state a
    game starts in), the median of 15 calls each, over 3 processes."""
    import json
    import subprocess
    import sys

    runs = [
        json.loads(
            subprocess.run(
                [sys.executable, "-c", _FRESH], capture_output=True, text=True, check=True
            ).stdout
        )
        for _ in range(3)
    ]
    o = statistics.median(r[0] for r in runs)
    t = statistics.median(r[1] for r in runs)
    goal = "met" if t / o >= 3 else "NOT met"
    return (
        f"In fresh processes (3 of them, 15 calls each, medians): ours {o * 1e3:.3g} ms, scipy "
        f"{t * 1e3:.3g} ms: {t / o:.1f}× faster (goal ≥ 3×: {goal}). The batch path locates "
        "and evaluates blocks of 8192 parameters in three reused 64 KB buffers, below the "
        "allocator's mmap threshold, so only the result's pages are new."
    )


def _ref_distance(velocity: Any, t: float) -> float:
    """Arc length from 0 to t by scipy quad per unit interval, tight tolerance (the oracle)."""
    from scipy.integrate import quad

    total, k = 0.0, 0
    while k < t:
        b = min(float(k + 1), t)
        total += quad(
            lambda x: math.hypot(*velocity(x)), k, b, epsabs=1e-13, epsrel=1e-13, limit=200
        )[0]
        k += 1
    return total


def _hand_table(P: Any, V: Any, steps: int) -> tuple[list[float], list[float]]:
    """The table a user builds by hand: cumulative chord lengths at ``steps`` equal
    parameter steps a segment (``ss``), and the parameters there (``ts``)."""
    point = _minimal(P, V)
    ss, ts = [0.0], [0.0]
    prev = point(0.0)
    for k in range(1, (len(P) - 1) * steps + 1):
        t = k / steps
        cur = point(t)
        ss.append(ss[-1] + math.dist(prev, cur))
        ts.append(t)
        prev = cur
    return ss, ts


def _hand_scalar(P: Any, V: Any, steps: int) -> Callable[[float], float]:
    """Minimal hand-written lookup: bisect the chord table, interpolate t linearly."""
    ss, ts = _hand_table(P, V, steps)
    scale = ss[-1]
    last = len(ss) - 2

    def t_at(s: float) -> float:
        s *= scale  # the caller's s is a fraction of our length, see _constant_speed
        k = min(bisect.bisect_right(ss, s) - 1, last)
        return ts[k] + (s - ss[k]) / (ss[k + 1] - ss[k]) * (ts[k + 1] - ts[k])

    return t_at


def _hand_batch(P: Any, V: Any, steps: int) -> Callable[[Any], Any]:
    """The same lookup on arrays: ``np.interp`` into the chord table."""
    ss, ts = _hand_table(P, V, steps)
    ss_a, ts_a = np.array(ss), np.array(ts)
    scale = ss[-1]

    def t_at(s: Any) -> Any:
        return np.interp(s * scale, ss_a, ts_a)

    return t_at


def _quad_error(velocity: Any, ts: Any, s: Any) -> float:
    """max |quad arc length from 0 to t − s| over the pairs (the oracle)."""
    return max(
        abs(_ref_distance(velocity, float(t)) - float(x)) for t, x in zip(ts, s, strict=True)
    )


def _constant_speed(ours_cls: Any, P: Any) -> str:
    import splines

    start = time.perf_counter()
    ours = ours_cls(P)
    length = ours.length  # builds the arc-length table
    build_ours = time.perf_counter() - start
    start = time.perf_counter()
    adapter = splines.UnitSpeedAdapter(splines.CatmullRom(P, endconditions="natural"))
    build_theirs = time.perf_counter() - start
    V = np.asarray(ours.velocity(np.arange(float(N_POINTS))))

    s = np.random.default_rng(9).random(DISTANCES) * length
    few = s[:PEER_DISTANCES]
    one = float(s[0])
    hand_one, hand_many = _hand_scalar(P, V, HAND_STEPS), _hand_batch(P, V, HAND_STEPS)
    fine_many = _hand_batch(P, V, HAND_FINE)
    frac, frac_one = s / length, one / length  # the hand tables have their own (chord) length
    times = _interleaved(
        {
            "t_batch": lambda: ours.t_at_distance(s),
            "p_batch": lambda: ours.point_at_distance(s),
            "hand_batch": lambda: hand_many(frac),
            "fine_batch": lambda: fine_many(frac),
            "t_one": lambda: ours.t_at_distance(one),
            "p_one": lambda: ours.point_at_distance(one),
            "hand_one": lambda: hand_one(frac_one),
            "eval_one": lambda: ours.spline(T_ONE),
        },
        rounds=5,
        min_time=0.02,
    )
    start = time.perf_counter()
    theirs_points = [adapter.evaluate(float(x)) for x in few]
    per_theirs = (time.perf_counter() - start) / PEER_DISTANCES

    # Accuracy: the true arc length (quad) up to the parameter each one returned, vs s. The
    # adapter returns points only (its parameter is private): theirs is the parameter of
    # each point on our curve, the same curve (its closest point, at distance ~1e-15).
    theirs_t, off = ours.closest(np.array(theirs_points))
    assert float(np.max(off)) <= 1e-9 * length  # on our curve: the two curves are one
    err = {
        "ours": _quad_error(ours.velocity, ours.t_at_distance(few), few),
        "theirs": _quad_error(ours.velocity, theirs_t, few),
        "hand": _quad_error(ours.velocity, [hand_one(float(x) / length) for x in few], few),
        "fine": _quad_error(ours.velocity, fine_many(few / length), few),
    }
    rel = {k: f"{v / length:.1e}" for k, v in err.items()}
    per = {k: v / DISTANCES for k, v in times.items() if k.endswith("batch")}
    base, base_one = per["p_batch"], times["p_one"]
    rows = [
        ["ours: build (construct + arc table)", f"{build_ours * 1e3:.3g} ms", "", ""],
        [
            "`splines.UnitSpeedAdapter`: build",
            f"{build_theirs * 1e3:.3g} ms",
            "",
            ratio(build_ours, build_theirs),
        ],
        [f"ours `point_at_distance(s)`, {DISTANCES:.0e} at once", us(base), rel["ours"], "1"],
        [f"ours `t_at_distance(s)`, {DISTANCES:.0e} at once", us(per["t_batch"]), rel["ours"], ""],
        [
            f"hand numpy: `np.interp` in a {HAND_STEPS}-chords-a-segment table (t only)",
            us(per["hand_batch"]),
            rel["hand"],
            ratio(per["t_batch"], per["hand_batch"]),
        ],
        [
            f"hand numpy, {HAND_FINE} chords a segment (t only)",
            us(per["fine_batch"]),
            rel["fine"],
            ratio(per["t_batch"], per["fine_batch"]),
        ],
        [
            "`splines.UnitSpeedAdapter.evaluate(s)`",
            us(per_theirs),
            rel["theirs"],
            ratio(base, per_theirs),
        ],
        ["ours `point_at_distance(float)`, one per call", us(base_one), rel["ours"], "1"],
        ["ours `t_at_distance(float)`, one per call", us(times["t_one"]), rel["ours"], ""],
        [
            f"hand loop: bisect + linear t in the {HAND_STEPS}-chord table (t only)",
            us(times["hand_one"]),
            rel["hand"],
            ratio(times["t_one"], times["hand_one"]),
        ],
        [
            "ours `spline(t)` (for scale: one evaluation)",
            us(times["eval_one"]),
            "",
            ratio(base_one, times["eval_one"]),
        ],
    ]
    speedup = per_theirs / base
    goal = "met" if speedup >= 1000 and err["ours"] <= err["theirs"] else "NOT met"
    return (
        "### Constant speed: points at arc-length distances\n\n"
        + table(["what", "µs per point (or build)", "max error / length", "ours / this"], rows)
        + f"\n\nPer point, ours is {speedup:.3g}× faster than `splines.UnitSpeedAdapter` "
        f"(goal ≥ 1000× at equal or better accuracy: {goal}). Error: |quad arc length to the "
        f"returned parameter − s| over {PEER_DISTANCES} distances, relative to the length "
        f"{length:.1f} (the peer returns points: its parameter is that of its point on our "
        "curve, the same curve). "
        f"The peer was timed on {PEER_DISTANCES} points (it costs ~0.1 s each). "
        "Ours inverts the arc length exactly (Newton on per-interval length polynomials, "
        "checked to 1e-14 of the length); the hand-written lookups are floors that return only "
        "a parameter, accurate to the chord table (the ratio for them is against ours "
        "`t_at_distance`)."
    )


def _fresh_length() -> str:
    """``.length`` of freshly built cubic Beziers (no arc table) against dhermes ``bezier``."""
    import bezier
    from scipy.integrate import quad

    from tweenlib.curves import CubicBezier

    rng = np.random.default_rng(11)
    ctrl = rng.uniform(-50.0, 50.0, size=(LENGTH_CURVES, 4, 2))
    theirs = [bezier.Curve(np.asfortranarray(c.T), degree=3) for c in ctrl]

    def ours_fresh() -> float:
        curves = [CubicBezier(*c) for c in ctrl]  # built outside the timed loop
        start = time.perf_counter()
        for c in curves:
            _ = c.length
        return (time.perf_counter() - start) / LENGTH_CURVES

    def theirs_call() -> float:
        start = time.perf_counter()
        for c in theirs:
            _ = c.length
        return (time.perf_counter() - start) / LENGTH_CURVES

    samples: dict[str, list[float]] = {"ours": [], "theirs": []}
    for _ in range(15):  # alternating rounds: the machine is shared
        samples["ours"].append(ours_fresh())
        samples["theirs"].append(theirs_call())
    o, t = (statistics.median(samples[k]) for k in ("ours", "theirs"))
    build_o = per_call(lambda: CubicBezier(*ctrl[0]).length)
    build_t = per_call(lambda: bezier.Curve(np.asfortranarray(ctrl[0].T), degree=3).length)

    def ref(c: npt.NDArray[np.float64]) -> float:
        d = 3.0 * np.diff(c, axis=0)

        def speed(u: float) -> float:
            return math.hypot(*(d[0] * (1 - u) ** 2 + 2 * d[1] * u * (1 - u) + d[2] * u * u))

        return float(quad(speed, 0.0, 1.0, epsabs=0.0, epsrel=1e-13, limit=500)[0])

    refs = [ref(c) for c in ctrl[:200]]
    err_o = max(abs(CubicBezier(*c).length - r) / r for c, r in zip(ctrl, refs, strict=False))
    err_t = max(abs(b.length - r) / r for b, r in zip(theirs, refs, strict=False))
    rows = [
        ["ours `CubicBezier(...).length`, first call (no table)", us(o), f"{err_o:.1e}", "1"],
        ["dhermes `bezier.Curve.length`", us(t), f"{err_t:.1e}", ratio(o, t)],
        ["ours: build + length", us(build_o), "", "1"],
        ["`bezier`: build + length", us(build_t), "", ratio(build_o, build_t)],
    ]
    goal = "met" if o <= t and err_o <= 1e-12 else "NOT met"
    return (
        f"### Length of a fresh cubic Bezier ({LENGTH_CURVES} random 2-D curves)\n\n"
        + table(["call", "µs / curve", "max error / length", "ours / this"], rows)
        + f"\n\nOurs answers in {o / t:.2f}× the time of `bezier` (goal ≤ 1.0× at ≤ 1e-12 "
        f"relative error: {goal}); error against scipy `quad` (rtol 1e-13) over 200 curves. "
        "Ours is 64-point Gauss–Legendre on a mesh graded toward the complex roots of "
        "x' + iy' (one interval for a gentle curve, about three for these random ones, many "
        "with near-cusps and loops), every interval one row of Taylor coefficients so that "
        "the rule is one matrix product: four numpy calls, the arc table left unbuilt; "
        "`bezier` runs QUADPACK's adaptive QAGSE in Fortran. Our curves cost most in their "
        "construction, which the first two rows leave out."
    )


def _closest(ours: Any, P: Any) -> str:
    """``closest(point)`` on the 50-point spline: one query, and a batch of 1e4."""
    from tweenlib.curves.geometry import closest_segments, hull_boxes

    rng = np.random.default_rng(13)
    lo, hi = P.min(axis=0) - 20.0, P.max(axis=0) + 20.0
    Q = rng.uniform(lo, hi, size=(CLOSEST_BATCH, 2))
    singles = [tuple(map(float, q)) for q in Q[:200]]
    coef = ours.coefficients
    ends = np.vstack([coef[1:, 0], ours.knots[-1:]])  # each segment's end: the next start
    ours.closest(singles[0])  # builds the pieces (lazily, once per curve)

    def one_each() -> None:
        for q in singles:
            ours.closest(q)

    boxes = hull_boxes(coef)

    def roots_each() -> None:  # the previous method: real roots of the degree-5 equation
        for q in singles[:20]:  # on every segment whose control-point box is near enough
            closest_segments(coef, ends, q, boxes)

    times = _interleaved(
        {"one": one_each, "batch": lambda: ours.closest(Q), "roots": roots_each},
        rounds=5,
        min_time=0.05,
    )
    one, batch = times["one"] / len(singles), times["batch"] / CLOSEST_BATCH
    roots = times["roots"] / 20
    # accuracy: a dense brute force (2e4 samples a segment, then a bounded refinement)
    t = np.linspace(0.0, float(ours.n_segments), ours.n_segments * 20_000 + 1)
    pts = ours(t)
    err = 0.0
    for q in singles[:40]:
        d_ours = ours.closest(q)[1]
        d_brute = float(np.sqrt(((pts - np.asarray(q)) ** 2).sum(axis=1)).min())
        err = max(err, d_ours - d_brute)
    rows = [
        ["ours `closest(point)`, one query", us(one), "1"],
        [f"ours `closest(points)`, a batch of {CLOSEST_BATCH:.0e}, per query", us(batch), ""],
        [
            "previous method: box-pruned segments, all real roots (`np.roots`)",
            us(roots),
            ratio(one, roots),
        ],
    ]
    goal_one = "met" if one <= 10e-6 else "NOT met"
    goal_batch = "met" if batch <= 2e-6 else "NOT met"
    return (
        "### Closest point on the 50-point spline\n\n"
        + table(["call", "µs", "ours / this"], rows)
        + f"\n\nGoal ≤ 10 µs a query: {goal_one}; ≤ 2 µs a query in a batch of 1e4: "
        f"{goal_batch}. "
        f"Ours is never farther than a dense brute force (2e4 samples a segment) by more than "
        f"{err:.1e} (negative: closer) over 40 queries, random in the box around the curve "
        "plus 20. Pieces pruned by centre and radius, then by a capsule about their chord, "
        "and skipped when a parabola bound from their middle passes the best point; "
        "convexity certified by the Bernstein coefficients of g' and Newton on (P − q)·P' "
        "guarded by a bracket. The scalar path takes its candidate pieces from a grid of "
        "per-cell lists (192 cells a side: 48, each cut twice by 2, a cell keeping only the "
        "pieces whose circle or capsule comes within its farthest distance to a curve "
        "point; ~7 a query), built (about 80 ms here) once a curve has answered 64 scalar "
        "queries; before that, from the segments' circles. The batch path gathers its "
        "(query, piece) pairs from the same grid once the curve has answered 16384 batch "
        "queries (here it is built by then) and runs the scalar path's tests and Newton "
        "steps on arrays, 4096 queries a block."
    )


def run() -> str:
    """All the tables as Markdown."""
    P = _points()
    ours, name = _ours(P)
    V = np.asarray(ours.velocity(np.arange(float(N_POINTS))))  # the same velocities for scipy
    cls = type(ours)

    def build(points: Any) -> Any:
        return (
            cls(points, ends="natural")
            if name == "CatmullRom"
            else cls(points, _natural_velocities(points))
        )

    return "\n\n".join(
        [
            _one_point(ours, name, P, V),
            _batch(ours, P, V),
            _constant_speed(build, P),
            _fresh_length(),
            _closest(ours, P),
        ]
    )


if __name__ == "__main__":
    print(run())
