"""The Tweener per value type: 100, 1,000 and 10,000 tweens a frame against a hand loop.

Each row times ``Tweener.update(1/60)`` driving ``n`` running tweens of one value type, and
beside it, in the same interleaved rounds, the minimal loop a user would write with
pytweening doing the same writes per tween: ``elapsed += dt``, clamp, ease, blend, assign:

- float ``x`` (also on objects with ``__slots__`` and no ``__weakref__``):
  ``o.x = a + (b − a)·ease(p)``;
- ``pygame.Vector2`` ``pos``: ``o.pos = a.lerp(b, e)``;
- ``rect.center`` of a ``pygame.Rect``: ``o.rect.center = (round(x), round(y))``;
- ``pygame.Color`` ``color`` (the Tweener blends in HSV, its default space) and a colour
  tuple blended in OKLab (``space="oklab"``): ``o.color = a.lerp(b, e)``, pygame's C lerp in
  RGB — the cheapest colour blend there is, not the same colours.

Durations are long enough that nothing finishes while it is timed (steady state).
"""

from __future__ import annotations

import os
import random
from collections.abc import Callable
from typing import Any

import pytweening

from bench._harness import interleaved, ns, ratio, table
from tweenlib.tween import Tweener, TweenOptions

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
import pygame

DT = 1.0 / 60.0
DURATION = 1e5  # seconds: no tween ends during the measurement
COUNTS = (100, 1_000, 10_000)
EASE = pytweening.easeInOutCubic


class Sprite:
    """A target with every attribute a type row tweens."""

    def __init__(self, rng: random.Random) -> None:
        self.x = rng.uniform(-500.0, 500.0)
        self.pos = pygame.Vector2(rng.uniform(0, 800), rng.uniform(0, 600))
        self.rect = pygame.Rect(int(rng.uniform(0, 800)), int(rng.uniform(0, 600)), 16, 16)
        self.color = pygame.Color(rng.randrange(256), rng.randrange(256), rng.randrange(256))
        self.tint = (rng.randrange(256), rng.randrange(256), rng.randrange(256))


class Slotted:
    __slots__ = ("x",)

    def __init__(self, rng: random.Random) -> None:
        self.x = rng.uniform(-500.0, 500.0)


def _end(kind: str, rng: random.Random) -> Any:
    if kind in ("float", "slotted"):
        return rng.uniform(-500.0, 500.0)
    if kind == "vector2":
        return pygame.Vector2(rng.uniform(0, 800), rng.uniform(0, 600))
    if kind == "rect.center":
        return (rng.uniform(0, 800), rng.uniform(0, 600))
    return (rng.randrange(256), rng.randrange(256), rng.randrange(256))


PATHS = {
    "float": "x",
    "slotted": "x",
    "vector2": "pos",
    "rect.center": "rect.center",
    "Color": "color",
    "tuple, oklab": "tint",
}


def _ours(kind: str, n: int) -> Callable[[], None]:
    rng = random.Random(n)
    tweener = Tweener()
    options: TweenOptions = {"ease": "in_out_cubic"}
    if kind == "tuple, oklab":
        options["space"] = "oklab"
    objs = [Slotted(rng) if kind == "slotted" else Sprite(rng) for _ in range(n)]
    for obj in objs:  # (the list keeps them alive: the Tweener holds targets weakly)
        tweener.to(obj, {PATHS[kind]: _end(kind, rng)}, DURATION, **options)
    tweener.update(DT)  # the tweens start: their start values are read
    assert len(tweener) == n

    def run() -> None:
        tweener.update(DT)
        assert objs

    return run


class _Rec:
    __slots__ = ("a", "b", "delta", "elapsed", "obj")

    def __init__(self, obj: Any, a: Any, b: Any) -> None:
        self.obj, self.a, self.b, self.elapsed = obj, a, b, 0.0
        self.delta = b - a if isinstance(a, float) else None


def _hand(kind: str, n: int) -> Callable[[], None]:
    rng = random.Random(n)
    recs = []
    for _ in range(n):
        obj = Slotted(rng) if kind == "slotted" else Sprite(rng)
        end = _end(kind, rng)
        if kind in ("float", "slotted"):
            recs.append(_Rec(obj, obj.x, end))
            continue
        assert isinstance(obj, Sprite)  # only the float rows tween a Slotted
        if kind == "vector2":
            recs.append(_Rec(obj, pygame.Vector2(obj.pos), end))
        elif kind == "rect.center":
            recs.append(_Rec(obj, pygame.Vector2(obj.rect.center), pygame.Vector2(end)))
        else:
            recs.append(_Rec(obj, pygame.Color(obj.color), pygame.Color(end)))

    def floats() -> None:
        for r in recs:
            r.elapsed += DT
            if r.elapsed > DURATION:
                r.elapsed = DURATION
            r.obj.x = r.a + r.delta * EASE(r.elapsed / DURATION)

    def vectors() -> None:
        for r in recs:
            r.elapsed += DT
            if r.elapsed > DURATION:
                r.elapsed = DURATION
            r.obj.pos = r.a.lerp(r.b, EASE(r.elapsed / DURATION))

    def centers() -> None:
        for r in recs:
            r.elapsed += DT
            if r.elapsed > DURATION:
                r.elapsed = DURATION
            x, y = r.a.lerp(r.b, EASE(r.elapsed / DURATION))
            r.obj.rect.center = (round(x), round(y))

    def colors() -> None:
        for r in recs:
            r.elapsed += DT
            if r.elapsed > DURATION:
                r.elapsed = DURATION
            r.obj.color = r.a.lerp(r.b, EASE(r.elapsed / DURATION))

    if kind in ("float", "slotted"):
        return floats
    return {"vector2": vectors, "rect.center": centers}.get(kind, colors)


def run() -> str:
    """The table as Markdown (per-tween times in ns, ratio ours / hand loop)."""
    pygame.init()
    header = ["value type", "tweens", "Tweener ns / tween", "hand loop ns / tween", "ratio"]
    rows = []
    for kind in PATHS:
        for n in COUNTS:
            t_ours, t_hand = interleaved(_ours(kind, n), _hand(kind, n))
            rows.append([kind, f"{n:,}", ns(t_ours / n), ns(t_hand / n), ratio(t_ours, t_hand)])
    return (
        "Per frame, dt = 1/60 s, ease in_out_cubic; the least of 3 interleaved rounds of "
        "medians of 5 repeats.\n\n"
        + table(header, rows)
        + "\n\nGoal (issue 10): every type ≤ 1.0 at 100 tweens and ≤ 0.5 at 1,000 and "
        "10,000; float ≤ 0.5 from 100."
    )


if __name__ == "__main__":
    print(run())
