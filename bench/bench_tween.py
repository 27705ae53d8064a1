"""The Update(dt) engine: 10,000 attribute tweens and 10,000 follows per frame.

Each row is measured side by side in the same run:

- ``Tweener.update`` driving 10,000 ``to(obj, {"x": b}, duration, ease="in_out_cubic")``
  tweens (float attribute) against the minimal loop a user would write with pytweening: per
  tween ``elapsed += dt``, clamp, ``easeInOutCubic``, ``setattr`` — once over small slotted
  records, once over parallel lists (the leanest form). The goal is ours ≤ 1.0× while
  keeping every guarantee (exact compensated clock, exact ends, callbacks, overwrite, weak
  targets).
- The same 10,000 tweens on the scalar lean path (the batch path switched off: one Python
  loop, no numpy), with an ``on_update`` callback on each (off the lean path, and 10,000
  callbacks a frame), and as 10,000 standalone ``Tween.update(dt)`` calls.
- ``Tweener.follow`` with ``method="smooth_damp"`` on 10,000 objects against a loop calling
  ``tweenlib.motion.SmoothDamp.update`` and ``setattr`` by hand.

Durations are long enough that nothing finishes while it is timed (steady state).
"""

from __future__ import annotations

import random

import pytweening

from bench._harness import interleaved, ns, ratio, table
from tweenlib.motion import SmoothDamp
from tweenlib.tween import Tween, Tweener

N = 10_000
DT = 1.0 / 60.0
DURATION = 1e5  # seconds: no tween ends during the measurement


class Obj:
    """A sprite-like target with a float attribute."""

    def __init__(self, x: float) -> None:
        self.x = x


class _Rec:
    """The per-tween record of the hand-written loop."""

    __slots__ = ("change", "duration", "elapsed", "obj", "start")

    def __init__(self, obj: Obj, start: float, end: float, duration: float) -> None:
        self.obj, self.start, self.change = obj, start, end - start
        self.duration, self.elapsed = duration, 0.0


def _targets(seed: int) -> tuple[list[Obj], list[float]]:
    rng = random.Random(seed)
    objs = [Obj(rng.uniform(-500.0, 500.0)) for _ in range(N)]
    return objs, [rng.uniform(-500.0, 500.0) for _ in range(N)]


def _tween_rows() -> list[list[object]]:
    objs, ends = _targets(1)
    tweener = Tweener()
    for o, b in zip(objs, ends, strict=True):
        tweener.to(o, {"x": b}, DURATION, ease="in_out_cubic")
    tweener.update(DT)  # first frame: the tweens start (read x) and take the lean path
    assert tweener.stats()["lean_groups"]  # the batch lean path

    def ours() -> None:
        tweener.update(DT)

    pobjs, pends = _targets(1)
    recs = [_Rec(o, o.x, b, DURATION) for o, b in zip(pobjs, pends, strict=True)]
    ease = pytweening.easeInOutCubic

    def peer_records() -> None:
        for r in recs:
            r.elapsed += DT
            if r.elapsed > r.duration:
                r.elapsed = r.duration
            r.obj.x = r.start + r.change * ease(r.elapsed / r.duration)

    lobjs, lends = _targets(1)
    starts = [o.x for o in lobjs]
    changes = [b - a for a, b in zip(starts, lends, strict=True)]
    elapsed = [0.0] * N
    durs = [DURATION] * N

    def peer_lists() -> None:
        for i in range(N):
            e = elapsed[i] + DT
            if e > durs[i]:
                e = durs[i]
            elapsed[i] = e
            lobjs[i].x = starts[i] + changes[i] * ease(e / durs[i])

    sobjs, sends = _targets(1)
    scalar = Tweener(vectorize_from=None)  # keep this one on the scalar lean path
    for o, b in zip(sobjs, sends, strict=True):
        scalar.to(o, {"x": b}, DURATION, ease="in_out_cubic")
    scalar.update(DT)
    assert not scalar.stats()["lean_groups"]

    def ours_scalar() -> None:
        scalar.update(DT)

    gobjs, gends = _targets(1)
    general = Tweener()
    for o, b in zip(gobjs, gends, strict=True):
        general.to(o, {"x": b}, DURATION, ease="in_out_cubic", on_update=_noop)
    general.update(DT)

    def ours_general() -> None:
        general.update(DT)

    values = [Tween(a, b, DURATION, "in_out_cubic") for a, b in zip(starts, lends, strict=True)]

    def ours_values() -> None:
        for tw in values:
            tw.update(DT)

    t_ours, t_rec, t_list, t_scalar, t_gen, t_val = interleaved(
        ours, peer_records, peer_lists, ours_scalar, ours_general, ours_values
    )
    peer = "pytweening loop"
    return [
        ["Tweener.update, 10,000 attribute tweens", ns(t_ours / N), f"{peer}, records",
         ns(t_rec / N), ratio(t_ours, t_rec)],
        ["Tweener.update, 10,000 attribute tweens", ns(t_ours / N), f"{peer}, parallel lists",
         ns(t_list / N), ratio(t_ours, t_list)],
        ["the same, lean path kept scalar (no numpy)", ns(t_scalar / N), f"{peer}, records",
         ns(t_rec / N), ratio(t_scalar, t_rec)],
        ["the same with on_update (10,000 callbacks a frame)", ns(t_gen / N),
         f"{peer}, records",
         ns(t_rec / N), ratio(t_gen, t_rec)],
        ["10,000 standalone Tween.update(dt)", ns(t_val / N), f"{peer}, records",
         ns(t_rec / N), ratio(t_val, t_rec)],
    ]  # fmt: skip


def _noop() -> None:
    pass


#: Churn: each frame this many tweens start (durations 0.5–1.5 s), on objects taken in
#: turn from a pool three times the steady count, so a target's last tween is over.
CHURN_STARTS = N // 60
CHURN_POOL = 3 * N


def _churn_rows() -> list[list[object]]:
    """About N tweens running, CHURN_STARTS starting and as many ending every frame: the
    Tweener (its rows join and leave the lean groups) against the hand loop that drops
    finished records and appends new ones. Each timed frame includes starting the new
    tweens, on both sides."""
    rng = random.Random(3)
    plan = [(rng.uniform(-500.0, 500.0), rng.uniform(0.5, 1.5)) for _ in range(CHURN_POOL)]
    objs = [Obj(0.0) for _ in range(CHURN_POOL)]
    tweener = Tweener()
    ours_next = [0]

    def ours() -> None:
        tweener.update(DT)
        k = ours_next[0]
        for j in range(k, k + CHURN_STARTS):
            end, duration = plan[j % CHURN_POOL]
            tweener.to(objs[j % CHURN_POOL], {"x": end}, duration, ease="in_out_cubic")
        ours_next[0] = k + CHURN_STARTS

    hobjs = [Obj(0.0) for _ in range(CHURN_POOL)]
    recs: list[_Rec] = []
    hand_next = [0]
    ease = pytweening.easeInOutCubic

    def by_hand() -> None:
        alive = []
        for r in recs:
            r.elapsed += DT
            if r.elapsed >= r.duration:
                r.obj.x = r.start + r.change  # its end; the record is dropped
                continue
            r.obj.x = r.start + r.change * ease(r.elapsed / r.duration)
            alive.append(r)
        k = hand_next[0]
        for j in range(k, k + CHURN_STARTS):
            end, duration = plan[j % CHURN_POOL]
            o = hobjs[j % CHURN_POOL]
            alive.append(_Rec(o, o.x, end, duration))
        recs[:] = alive
        hand_next[0] = k + CHURN_STARTS

    for _ in range(120):  # to the steady mix of ages (longest tween 1.5 s = 90 frames)
        ours()
        by_hand()
    live = len(tweener)
    t_ours, t_hand = interleaved(ours, by_hand)
    return [
        [f"Tweener under churn: ~{live:,} running, {CHURN_STARTS} start and end a frame",
         ns(t_ours / live), "pytweening loop of records, the same churn", ns(t_hand / live),
         ratio(t_ours, t_hand)],
    ]  # fmt: skip


def _follow_rows() -> list[list[object]]:
    objs, goals = _targets(2)
    tweener = Tweener()
    for o, g in zip(objs, goals, strict=True):
        tweener.follow(o, "x", g, method="smooth_damp", smooth_time=0.3)
    tweener.update(DT)

    def ours() -> None:
        tweener.update(DT)

    hobjs, hgoals = _targets(2)
    dampers = [(o, SmoothDamp(o.x, 0.3), g) for o, g in zip(hobjs, hgoals, strict=True)]

    def by_hand() -> None:
        for o, sd, g in dampers:
            o.x = sd.update(DT, g)

    t_ours, t_hand = interleaved(ours, by_hand)
    return [
        ["Tweener.update, 10,000 smooth_damp follows", ns(t_ours / N),
         "SmoothDamp.update + setattr loop", ns(t_hand / N), ratio(t_ours, t_hand)],
    ]  # fmt: skip


def run() -> str:
    """The table as Markdown (per-object times in ns, ratio ours / theirs)."""
    header = ["ours", "ns / object", "peer", "ns / object", "ratio"]
    rows = _tween_rows() + _churn_rows() + _follow_rows()
    return (
        f"Per frame, {N:,} objects, dt = 1/60 s; the least of 3 interleaved rounds of "
        "medians of 5 repeats.\n\n"
        + table(header, rows)
        + "\n\nGoal: the first two rows ≤ 1.0 while keeping the guarantees (exact compensated "
        "clock, exact ends, callbacks, overwrite, weak targets; the peers keep none). From "
        "64 float tweens of one easing the Tweener takes the batch lean path (numpy for time, "
        "ease and blend; a C-level setattr loop); below that, the scalar lean path (pure "
        "Python, the third row). Under churn, each frame includes starting the new tweens "
        "(`tweener.to` on one side, a new record on the other), per running tween. Tweens "
        "with on_update (fourth row: it includes calling 10,000 callbacks), "
        "repeats, dotted paths or non-float values take the general path."
    )


if __name__ == "__main__":
    print(run())
