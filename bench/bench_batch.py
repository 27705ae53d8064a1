"""The batch engine: ``TweenBatch.update`` on 100,000 rows of 2-D values, against its peers.

Measured side by side in the same run (steady state: ``repeat=-1`` rows with random delays
and yoyo, so every row moves every frame and loops now and then):

- ``TweenBatch.update``, 100,000 2-D rows, with the easings mixed three ways: all
  ``linear`` (the engine's own cost: phase, ends, blend), eight Penner easings in equal
  shares, and the same eight plus the CSS cubic-bezier presets (``ease``, ``ease_in_out``);
- numpy's streaming floor on the same arrays: ``a + (b − a)·t`` for the two columns with
  ``b − a`` precomputed and ``out=`` buffers (what any whole-array lerp must at least pay;
  no time model, no ease, no exact ends);
- the object ``Tweener`` on 10,000 sprites with the same eight easings: one float attribute
  each (its batch lean path, its fastest) and ``x``/``y`` together (two attributes: the
  general path), scaled per tween; 10,000 standalone ``Tween.update(dt)`` on tuples; and the
  minimal pytweening loop over records a user would write, per 2-D value;
- churn: 100 rows removed and 100 added between frames of the 100,000 (row moves only);
- driven: the Penner batch added to a ``Tweener`` (``tweener.add(batch)``), which drives it
  (the public :class:`~tweenlib.batch.Driven` protocol a ``Tweener`` uses) against the same
  batch's bare ``update(dt)``: the cost of being driven.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from typing import Any

import numpy as np
import pytweening

from bench._harness import interleaved, ns, per_call, ratio, table, us
from tweenlib import easing
from tweenlib.batch import Driven, TweenBatch
from tweenlib.easing import Easing, Kernel, kernel
from tweenlib.tween import Tween, Tweener
from tweenlib.typing import FloatArray

N = 100_000
N_OBJ = 10_000
DT = 1.0 / 60.0
PENNER = ["linear", "out_quad", "in_out_quad", "out_cubic", "in_out_cubic", "out_back",
          "out_bounce", "in_out_sine"]  # fmt: skip
CSS = [*PENNER, "ease", "ease_in_out"]


def _batch(eases: list[str], n: int = N, seed: int = 0) -> TweenBatch:
    rng = np.random.default_rng(seed)
    batch = TweenBatch(width=2, capacity=n)
    batch.add_many(
        rng.uniform(-500.0, 500.0, (n, 2)),
        rng.uniform(-500.0, 500.0, (n, 2)),
        rng.uniform(0.5, 3.0, n),
        [eases[i % len(eases)] for i in range(n)],
        delays=rng.uniform(0.0, 0.5, n),
        repeats=-1,
        yoyos=rng.random(n) < 0.5,
    )
    for _ in range(40):  # past the delays: every row moving
        batch.update(DT)
    return batch


def in_tweener(*batches: Driven) -> Tweener:
    """A ``Tweener`` driving ``batches`` (its ``update(dt)`` drives each with the step)."""
    tweener = Tweener()
    for batch in batches:
        tweener.add(batch)
    return tweener


class Sprite:
    """A sprite-like target with float attributes."""

    def __init__(self, x: float, y: float) -> None:
        self.x, self.y = x, y


class _Rec:
    """The per-tween record of the hand-written loop (2-D)."""

    __slots__ = ("duration", "dx", "dy", "ease", "elapsed", "obj", "x0", "y0")

    def __init__(self, obj: Sprite, end: tuple[float, float], duration: float, ease: Any) -> None:
        self.obj, self.x0, self.y0 = obj, obj.x, obj.y
        self.dx, self.dy = end[0] - obj.x, end[1] - obj.y
        self.duration, self.elapsed, self.ease = duration, 0.0, ease


def _objects(seed: int) -> tuple[list[Sprite], list[tuple[float, float]], list[str]]:
    rng = random.Random(seed)
    sprites = [Sprite(rng.uniform(-500, 500), rng.uniform(-500, 500)) for _ in range(N_OBJ)]
    ends = [(rng.uniform(-500, 500), rng.uniform(-500, 500)) for _ in range(N_OBJ)]
    return sprites, ends, [PENNER[i % len(PENNER)] for i in range(N_OBJ)]


def _object_peers() -> list[Callable[[], object]]:
    """Tweener (one float attribute, lean path), Tweener (x and y), Tween tuples, pytweening.

    The sprites are kept alive by the closures (a Tweener holds its targets weakly).
    """
    one = Tweener()
    keep_one, ends, eases = _objects(1)
    for s, e, ez in zip(keep_one, ends, eases, strict=True):
        one.to(s, {"x": e[0]}, 1e5, ease=ez)
    two = Tweener()
    keep_two, ends, eases = _objects(1)
    for s, e, ez in zip(keep_two, ends, eases, strict=True):
        two.to(s, {"x": e[0], "y": e[1]}, 1e5, ease=ez)
    sprites, ends, eases = _objects(1)
    tweens = [Tween((s.x, s.y), e, 1e5, ez) for s, e, ez in zip(sprites, ends, eases, strict=True)]
    sprites, ends, _ = _objects(1)
    penner = [pytweening.linear, pytweening.easeOutQuad, pytweening.easeInOutQuad,
              pytweening.easeOutCubic, pytweening.easeInOutCubic, pytweening.easeOutBack,
              pytweening.easeOutBounce, pytweening.easeInOutSine]  # fmt: skip
    pairs = enumerate(zip(sprites, ends, strict=True))
    recs = [_Rec(s, e, 1e5, penner[i % 8]) for i, (s, e) in pairs]
    for drv in (one, two):
        drv.update(DT)  # first frame: start values read, lean path chosen

    def tweens_update() -> None:
        for tw in tweens:
            tw.update(DT)

    def records() -> None:
        for r in recs:
            r.elapsed += DT
            if r.elapsed > r.duration:
                r.elapsed = r.duration
            k = r.ease(r.elapsed / r.duration)
            r.obj.x = r.x0 + r.dx * k
            r.obj.y = r.y0 + r.dy * k

    def drive_one() -> None:
        one.update(DT)
        assert keep_one  # (the targets stay alive as long as this closure)

    def drive_two() -> None:
        two.update(DT)
        assert keep_two

    return [drive_one, drive_two, tweens_update, records]


def _floor(batch: TweenBatch) -> Callable[[], object]:
    """numpy's streaming floor: ``a + (b − a)·t`` per column, ``out=`` buffers."""
    a = batch.columns.copy()
    d = np.random.default_rng(2).uniform(-500.0, 500.0, a.shape)
    t = np.random.default_rng(3).random(N)
    out = np.empty((2, N))

    def floor() -> None:
        for j in range(2):
            np.multiply(d[j], t, out=out[j])
            np.add(a[j], out[j], out=out[j])

    return floor


def _churn(batch: TweenBatch, single: bool) -> Callable[[], object]:
    """Remove 100 random rows and add 100 (mixed easings) between two updates: in one call
    each, or by 100 ``remove(id)`` and 100 ``add(...)`` calls as a game would."""
    rng = np.random.default_rng(4)
    starts, ends = rng.uniform(-5, 5, (100, 2)), rng.uniform(-5, 5, (100, 2))
    eases = [PENNER[i % 8] for i in range(100)]
    rows = zip(starts.tolist(), ends.tolist(), eases, strict=True)
    pairs = [(tuple(a), tuple(b), e) for a, b, e in rows]

    def churn() -> None:
        gone = np.unique(batch.ids[rng.integers(0, len(batch), 100)])
        if single:
            for i in gone.tolist():
                batch.remove(i)
            for a, b, e in pairs:
                batch.add(a, b, 1.0, e, repeat=-1)
        else:
            batch.remove(gone)
            batch.add_many(starts, ends, 1.0, eases, repeats=-1)
        batch.update(DT)

    return churn


def _ease_rows() -> list[list[str]]:
    """Each easing's cost per element on one group's slice (12,500 of 100,000): the public
    whole-array call, and the unchecked kernel the batch runs instead (into a buffer)."""
    p = np.random.default_rng(6).random(N // len(PENNER))
    out = np.empty_like(p)
    rows = []
    for name in CSS:
        fn = easing.get(name)
        run = kernel(fn)
        label = f"`{name}`" + (" (the batch skips it)" if name == "linear" else "")

        # Defs, not lambdas: the defaults bind this easing, and mypy cannot infer a lambda
        # with defaults where a callable of no arguments is expected.
        def public_call(fn: Easing = fn) -> FloatArray:
            return fn(p)

        def kernel_call(run: Kernel = run) -> None:
            run(p, out)

        public = per_call(public_call, repeats=5) / p.size
        unchecked = per_call(kernel_call, repeats=5) / p.size
        rows.append([label, ns(public), ns(unchecked)])
    one = per_call(lambda: np.multiply(p, p, out=out), repeats=5) / p.size
    rows.append(["numpy `p * p` (one pass)", ns(one), ns(one)])
    return rows


def run() -> str:
    """The tables as Markdown (ns per row or per tween, ratios ours / theirs)."""
    linear, penner, css = _batch(["linear"]), _batch(PENNER), _batch(CSS)
    churned, singles = _batch(PENNER, seed=5), _batch(PENNER, seed=7)
    driver = in_tweener(_batch(PENNER))  # the same rows as ``penner``
    one, two, tweens, recs = _object_peers()
    times = interleaved(
        lambda: linear.update(DT), lambda: penner.update(DT), lambda: css.update(DT),
        _floor(penner), one, two, tweens, recs, _churn(churned, False), _churn(singles, True),
        lambda: churned.update(DT), lambda: driver.update(DT),
    )  # fmt: skip
    (t_lin, t_pen, t_css, t_floor, t_one, t_two, t_tw, t_rec, t_churn, t_single, t_plain,
     t_driven) = times  # fmt: skip
    per = [t / N for t in (t_lin, t_pen, t_css, t_floor)]
    obj = [t / N_OBJ for t in (t_one, t_two, t_tw, t_rec)]
    rows = [
        ["TweenBatch.update, all linear", ns(per[0]), ratio(per[0], per[3]),
         ratio(obj[1], per[0])],
        ["TweenBatch.update, 8 Penner easings", ns(per[1]), ratio(per[1], per[3]),
         ratio(obj[1], per[1])],
        ["TweenBatch.update, 8 Penner + 2 cubic-bezier", ns(per[2]), ratio(per[2], per[3]),
         ratio(obj[1], per[2])],
        ["the same, inside a Tweener: tweener.update(dt)", ns(t_driven / N),
         ratio(t_driven / N, per[3]), ratio(obj[1], t_driven / N)],
        ["numpy floor: a + (b − a)·t, 2 columns", ns(per[3]), "1", ratio(obj[1], per[3])],
    ]  # fmt: skip
    peers = [
        ["Tweener.update, x and y attributes (a 2-D tween)", ns(obj[1]), ratio(obj[1], per[1])],
        ["Tweener.update, 1 float attribute (lean path)", ns(obj[0]), ratio(obj[0], per[1])],
        ["Tween.update(dt), tuple values", ns(obj[2]), ratio(obj[2], per[1])],
        ["pytweening loop over records, x and y", ns(obj[3]), ratio(obj[3], per[1])],
    ]
    met = {True: "met", False: "missed"}
    return (
        f"Per frame, dt = 1/60 s, {N:,} rows of 2-D values (`repeat=-1`, random delays, half "
        f"yoyo); the object peers on {N_OBJ:,} sprites with the 8 Penner easings (linear, "
        "out_quad, in_out_quad, out_cubic, in_out_cubic, out_back, out_bounce, in_out_sine), "
        "per tween. The least of 3 interleaved rounds of medians of 5 repeats.\n\n"
        + table(["batch", "ns / row", "÷ numpy floor", "Tweener (x, y) ÷ this"], rows)
        + "\n\n"
        + table(["object peer", "ns / tween", "÷ TweenBatch, 8 Penner"], peers)
        + "\n\nWhere a batch frame goes: each easing per element of its group (rows are "
        "bucketed by easing, one call per easing per frame). The batch runs the unchecked "
        "kernel (no range checks, output into its own buffer; internal), not the public "
        "call:\n\n"
        + table(["easing", "public call, ns / element", "kernel, ns / element"], _ease_rows())
        + "\n\nChurn: removing ~100 random rows and adding 100 between frames, then updating: "
        f"{us(t_churn)} µs a frame with one `remove(ids)` and one `add_many`, {us(t_single)} µs "
        f"with ~100 `remove(id)` and 100 `add(...)` calls, against {us(t_plain)} µs for the "
        "update alone.\n\n"
        f"Inside a Tweener: the Penner batch added to a `Tweener` and advanced by its "
        f"`update(dt)` takes {us(t_driven)} µs a frame against {us(t_pen)} µs for its "
        f"bare `update(dt)` ({t_driven / t_pen:.3g}×).\n\n"
        f"Goals (8 Penner easings row): ≤ 15 ns per row — {ns(per[1])} ns, "
        f"{met[per[1] <= 15e-9]}; ≥ 25× cheaper per tween than the object Tweener — "
        f"{obj[1] / per[1]:.3g}× against its 2-D tween (x and y), {met[obj[1] >= 25 * per[1]]}; "
        f"{obj[0] / per[1]:.3g}× against its fastest path (one float attribute), "
        f"{met[obj[0] >= 25 * per[1]]}. The all-linear row is the engine's own cost (time "
        "model, exact ends, blend); the rest of the Penner row is the easings."
    )


if __name__ == "__main__":
    print(run())
