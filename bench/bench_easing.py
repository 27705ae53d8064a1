"""Easing: our scalar and vectorised easings side by side with pytweening.

Scalar: ns per call over 64 knob values spread across (0, 1) (so every branch of the
piecewise easings is hit in proportion), ours against pytweening's function of the same shape,
plus the bare cost of calling a one-line Python function in the same loop as a floor.
Vectorised: one call on 1e5 float64 values against a pytweening list comprehension over the
same values as Python floats, and against a minimal hand-written numpy expression (no input
checks) as the floor.
CSS ``linear()``: a spring fitted by ``linear_from`` evaluated by ours against ``np.interp``
(what a user would reach for) and a hand-written ``bisect`` + lerp, one float and 1e5 values.
"""

from __future__ import annotations

import bisect
import math
import statistics
import time
from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np
import pytweening

from bench._harness import clock, ns, table, us
from tweenlib import easing
from tweenlib.easing import Easing
from tweenlib.motion import Spring
from tweenlib.typing import FloatArray

#: (ours, pytweening's): every easing pytweening has. The goal: ratio ≤ 1.0 for each, except
#: ``linear`` ≤ 1.3 (pytweening's is ``return n``: ours still checks the range).
_SHAPES = ("quad", "cubic", "quart", "quint", "sine", "expo", "circ", "back", "elastic", "bounce")
SCALAR_PAIRS = [("linear", "linear")] + [
    (f"{d}_{f}", "ease" + "".join(w.capitalize() for w in f"{d}_{f}".split("_")))
    for f in _SHAPES
    for d in ("in", "out", "in_out")
]
SCALAR_GOALS = {name: 1.3 if name == "linear" else 1.0 for name, _ in SCALAR_PAIRS}
N_BATCH = 100_000
# Spread over (0, 1), away from the exact ends (which take the validating slow path).
TS = [(k + 0.5) / 64 for k in range(64)]

_W = 2.0 * math.pi / 0.3


def _floor_in_out_cubic(t: np.ndarray[Any, Any]) -> Any:
    u = 2.0 - 2.0 * t
    return np.where(t < 0.5, 4.0 * t * t * t, 1.0 - 0.5 * u * u * u)


def _floor_out_bounce(t: np.ndarray[Any, Any]) -> Any:
    x = 2.75 * t
    conds = [x < 1.0, x < 2.0, x < 2.5]
    shift = np.select(conds, [0.0, 1.5, 2.25], 2.625)
    lift = np.select(conds, [0.0, 0.75, 0.9375], 0.984375)
    r = x - shift
    return r * r + lift


def _floor_out_elastic(t: np.ndarray[Any, Any]) -> Any:
    return np.exp2(-10.0 * t) * np.sin((t - 0.075) * _W) + 1.0


def _floor_in_out_sine(t: np.ndarray[Any, Any]) -> Any:
    return 0.5 - 0.5 * np.cos(np.pi * t)


BATCH = [
    ("in_out_cubic", "easeInOutCubic", _floor_in_out_cubic),
    ("out_bounce", "easeOutBounce", _floor_out_bounce),
    ("out_elastic", "easeOutElastic", _floor_out_elastic),
    ("in_out_sine", "easeInOutSine", _floor_in_out_sine),
]


def _scalar_loop(f: Callable[[float], float]) -> Callable[[], None]:
    def loop() -> None:
        for t in TS:
            f(t)

    return loop


def _identity(t: float) -> float:
    return t


def _batch_seconds(fn: Callable[[], object], number: int) -> float:
    """CPU seconds per call of ``number`` calls (the harness's clock: others' load not counted)."""
    start = clock()
    for _ in range(number):
        fn()
    return (clock() - start) / number


class Timing(NamedTuple):
    """Median seconds per call, and the median and quartiles of its per-round ratio to fns[0]."""

    seconds: float
    ratio: float
    low: float
    high: float


def side_by_side(
    fns: list[Callable[[], object]], *, rounds: int = 15, min_time: float = 0.02
) -> list[Timing]:
    """Interleaved timing of ``fns``, each against ``fns[0]``.

    The machine is shared, so its speed drifts within a run: each round times every function
    once, back to back, in a rotating order, and the ratio is taken within the round. Medians
    over the rounds are then robust to a slow round.
    """
    numbers = []
    for fn in fns:  # size each batch to take about min_time
        number = 1
        while _batch_seconds(fn, number) * number < min_time:
            number *= 2
        numbers.append(number)
    samples: list[list[float]] = [[] for _ in fns]
    for r in range(rounds):
        order = list(range(len(fns)))
        order = order[r % len(fns) :] + order[: r % len(fns)]
        for i in order:
            samples[i].append(_batch_seconds(fns[i], numbers[i]))
    ratios = [[a / b for a, b in zip(s, samples[0], strict=True)] for s in samples]
    out = []
    for s, q in zip(samples, ratios, strict=True):
        low, mid, high = statistics.quantiles(q, n=4, method="inclusive")
        out.append(Timing(statistics.median(s), mid, low, high))
    return out


def _bounce_comparisons(checked: bool) -> float:
    """Comparisons per call of Penner's bounce chain on :data:`TS`: pytweening's (none for the
    range) or ours (``t > 0`` on the first arc, ``t < 1`` on the last)."""
    joins = (1.0 / 2.75, 2.0 / 2.75, 2.5 / 2.75)
    total = 0
    for t in TS:
        arc = sum(t >= j for j in joins)  # 0 … 3
        total += min(arc + 1, 3) if not checked else arc + 1 + (arc == 0)
    return total / len(TS)


def _scalar_rows() -> tuple[list[list[str]], dict[str, float]]:
    rows, ratios = [], {}
    for ours, theirs in SCALAR_PAIRS:
        theirs_t, ours_t, floor_t = side_by_side(
            [
                _scalar_loop(getattr(pytweening, theirs)),
                _scalar_loop(getattr(easing, ours)),
                _scalar_loop(_identity),
            ]
        )
        ratios[ours] = ours_t.ratio
        goal = f" (goal ≤ {SCALAR_GOALS[ours]:g})"
        rows.append(
            [
                f"`{ours}`",
                f"`{theirs}`",
                ns(ours_t.seconds / len(TS)),
                ns(theirs_t.seconds / len(TS)),
                f"**{ours_t.ratio:.2f}**{goal}",
                f"{ours_t.low:.2f}–{ours_t.high:.2f}",
                ns(floor_t.seconds / len(TS)),
            ]
        )
    return rows, ratios


#: ns per element of each pytweening loop in the last :func:`_batch_rows` (for the notes).
pytweening_ns: dict[str, float] = {}


def _batch_rows() -> tuple[list[list[str]], dict[str, float]]:
    rng = np.random.default_rng(2)
    t = rng.random(N_BATCH)
    t_list = t.tolist()
    rows, speedups = [], {}
    pytweening_ns.clear()
    for ours, theirs, floor_fn in BATCH:
        f: Easing = getattr(easing, ours)
        g: Callable[[float], float] = getattr(pytweening, theirs)
        np.testing.assert_allclose(f(t), floor_fn(t), atol=1e-12)  # same maths, or no table

        # Defs, not lambdas: the defaults bind this row's functions, and mypy cannot infer a
        # lambda with defaults where a callable of no arguments is expected.
        def their_loop(g: Callable[[float], float] = g) -> list[float]:
            return [g(x) for x in t_list]

        def our_call(f: Easing = f) -> FloatArray:
            return f(t)

        def floor_call(h: Callable[[FloatArray], object] = floor_fn) -> object:
            return h(t)

        (b, _, _, _), (a, q, _, _), (c, qc, _, _) = side_by_side(
            [their_loop, our_call, floor_call], rounds=5
        )
        speedups[ours] = 1.0 / q
        pytweening_ns[ours] = b / N_BATCH * 1e9
        rows.append(
            [
                f"`{ours}`",
                us(a),
                f"{a / N_BATCH * 1e9:.3g}",
                f"{b / N_BATCH * 1e9:.3g}",
                f"{1.0 / q:.0f}× (goal ≥ 30×)",
                f"{c / N_BATCH * 1e9:.3g}",
                f"{q / qc:.2f}",
            ]
        )
    return rows, speedups


def _linear_rows() -> tuple[list[list[str]], str]:
    start = time.perf_counter()
    fitted = easing.linear_from(Spring(0.0, 1.0, stiffness=170.0, damping=10.0), max_error=1e-3)
    fit_ms = (time.perf_counter() - start) * 1e3
    xs, ys = [x for x, _ in fitted.points], [y for _, y in fitted.points]
    xa, ya = np.array(xs), np.array(ys)

    def by_hand(t: float) -> float:
        i = min(max(bisect.bisect_right(xs, t) - 1, 0), len(xs) - 2)
        return ys[i] + (t - xs[i]) / (xs[i + 1] - xs[i]) * (ys[i + 1] - ys[i])

    def interp(t: float) -> float:
        return float(np.interp(t, xa, ya))

    t = np.random.default_rng(4).random(N_BATCH)
    np.testing.assert_allclose(fitted(t), np.interp(t, xa, ya), atol=1e-12)  # same maths
    ours, theirs, hand = side_by_side(
        [_scalar_loop(fitted), _scalar_loop(interp), _scalar_loop(by_hand)]
    )
    many, many_interp = side_by_side([lambda: fitted(t), lambda: np.interp(t, xa, ya)], rounds=5)
    rows = [
        [
            "one float",
            ns(ours.seconds / len(TS)),
            "`np.interp` on a float",
            ns(theirs.seconds / len(TS)),
            f"**{1.0 / theirs.ratio:.2f}**",
        ],
        [
            "one float",
            ns(ours.seconds / len(TS)),
            "`bisect` + lerp by hand",
            ns(hand.seconds / len(TS)),
            f"{1.0 / hand.ratio:.2f}",
        ],
        [
            f"{N_BATCH:,} values",
            f"{many.seconds / N_BATCH * 1e9:.3g}",
            "`np.interp`",
            f"{many_interp.seconds / N_BATCH * 1e9:.3g}",
            f"**{1.0 / many_interp.ratio:.2f}**",
        ],
    ]
    note = (
        f"The spring (k = 170, c = 10) became {len(xs)} points within 0.001, spanning"
        f" {fitted.duration:.3f} s, in {fit_ms:.0f} ms. Ours checks `t` and follows the"
        " spec (equal inputs, extrapolation); `np.interp` clamps and checks nothing."
    )
    return rows, note


def run() -> str:
    """Time everything, return the Markdown section for bench/README.md."""
    scalar, ratios = _scalar_rows()
    batch, speedups = _batch_rows()
    missed = [n for n, goal in SCALAR_GOALS.items() if ratios[n] > goal]
    met_batch = [n for n, s in speedups.items() if s >= 30.0]
    linear_rows, linear_note = _linear_rows()
    t = np.random.default_rng(3).random(N_BATCH)
    elastic_arg = (t - 0.075) * _W  # out_elastic's sine argument: [-pi/2, 6.5 pi)
    sin_unit, sin_elastic = (
        timing.seconds / N_BATCH * 1e9
        for timing in side_by_side([lambda: np.sin(t), lambda: np.sin(elastic_arg)], rounds=5)
    )
    same_bits = bool(np.array_equal(np.sin(elastic_arg), [math.sin(x) for x in elastic_arg]))
    elastic_budget = pytweening_ns["out_elastic"] / 30.0
    parts = [
        "### Scalar: one float per call (ns per call, ours / pytweening)",
        "",
        table(
            [
                "ours",
                "pytweening",
                "ours ns",
                "pytweening ns",
                "ratio (median)",
                "ratio quartiles",
                "call floor ns",
            ],
            scalar,
        ),
        "",
        "Scalar goal (ratio ≤ 1.0 for every easing, ≤ 1.3 for `linear`): "
        + ("**met**" if not missed else f"**missed** for {', '.join(missed)}")
        + f" (worst {max(ratios.values()):.2f}). Ours also checks the range and NaN/inf of"
        " every `t`; pytweening checks nothing. That test is two float comparisons, four"
        " bytecodes of CPython 3.11 (`0.0 < t < 1.0` chained is more; `type(t) is float` or"
        " `t.__class__ is float` cost more than both comparisons), or one where the formula"
        " squares `t` first (`t·t < t` holds exactly for 0 < t < 1: in_quart, in_quint,"
        " in_back); the fast path is otherwise the formula alone (its constants as literals,"
        " no call). `out_quad` is Penner's own `t·(2 − t)`, two operations to pytweening's"
        " three. Where pytweening's formula is as short as ours the test is the difference:"
        " `linear` is `return n` (ours: the two comparisons and `+t`, so a 0-d array comes"
        " back a float; counted once with valgrind's cachegrind: 203 more machine instructions per"
        " call than pytweening's, 40 of them the `+t`), and `easeOutBounce` has the same arcs, in"
        f" as many operations, but {_bounce_comparisons(False):.2f} comparisons per call on these"
        f" points to our {_bounce_comparisons(True):.2f}: a negative `t` falls in the first"
        " arc's test and a `t ≥ 1` in the last one's, so ours adds `t > 0` and `t < 1` there."
        " The sine, circ and elastic fast paths also test `t.__class__ is float` (`math`"
        " would turn a one-element array into a float on numpy < 2.3).",
        "",
        "Each ratio is taken within one of 15 interleaved rounds (ours, pytweening and the floor"
        " timed back to back); the median and quartiles over the rounds show how much the shared"
        " machine drifted. The call floor is the same loop calling `def f(t): return t`.",
        "",
        f"### Vectorised: {N_BATCH:,} values in one call",
        "",
        table(
            [
                "easing",
                "ours µs/call",
                "ours ns/elem",
                "pytweening loop ns/elem",
                "speed-up",
                "bare numpy ns/elem",
                "ours / bare",
            ],
            batch,
        ),
        "",
        "Vectorised goal (≥ 30× faster per element than a pytweening loop): "
        + ("**met**" if len(met_batch) == len(speedups) else "**missed**")
        + f" (met for {', '.join(met_batch) or 'none'})."
        + " 'Bare numpy' is the same formula with no input checks and no exact-end handling."
        + f" `np.sin` alone costs {sin_unit:.3g} ns per element on [0, 1) and"
        f" {sin_elastic:.3g} ns on out_elastic's argument (larger arguments take a longer"
        " reduction); it "
        + ("gives `math.sin`'s bits" if same_bits else "differs from `math.sin`")
        + " here, so numpy calls the C library per element (no vectorised float64 sine)."
        f" 30× on out_elastic means {elastic_budget:.3g} ns per element in all, less than its"
        " `np.sin` alone, so the array paths do not call it: in_sine, out_sine and"
        " in_out_sine take a polynomial sine (within 2.3e-16 of `math.sin`, exact ends), and"
        " in_elastic and out_elastic the same polynomial after a Cody–Waite reduction by π"
        " (within 4e-16 of `math.sin`: `tweenlib/easing/_series.py`). out_bounce reads each"
        " element's arc from the exponent of `3 − 2.75t` (no branch, the scalar path's bits).",
        "",
        "Not the same numbers: pytweening's `easeOutBounce` uses 2.65/2.75 in its last arc"
        " (Penner: 2.625/2.75) and ends at 0.994375 instead of 1; its `easeInOutElastic` uses"
        " period 0.5 where Penner's default is 0.45 (the work per call is the same).",
        "",
        "### CSS `linear()`: a spring fitted by `linear_from`",
        "",
        table(["input", "ours ns", "peer", "peer ns", "ours / peer"], linear_rows),
        "",
        linear_note,
    ]
    return "\n".join(parts)


if __name__ == "__main__":
    print(run())
