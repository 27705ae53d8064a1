"""Long soak (marked slow; `.ci/run` runs it apart): 10⁵ animations of every kind churned in
one Tweener with targets dying, callbacks raising and frame times from 0 to 1e9.

What must hold throughout: every update returns, the only errors raised are the injected
ones, no NaN or infinity is ever written to a target, every tween still running shows the
value its own clock gives, finished animations fired ``on_complete`` exactly once and
killed ones at most once, and at the end nothing is left in the Tweener.
"""

from __future__ import annotations

import builtins
import faulthandler
import gc
import math
import random
import weakref
from typing import Any

import pytest

from tweenlib.curves import CatmullRom
from tweenlib.follow import PathFollower
from tweenlib.tween import Call, Parallel, PropTween, Sequence, Timeline, Tween, Tweener, Wait

pytestmark = pytest.mark.slow

TOTAL = 100_000
EASES = ["linear", "out_cubic", "in_out_sine", "out_bounce", "out_back", "steps(4)"]


class InjectedError(Exception):
    """The only error the soak's callbacks raise on purpose."""


class Target:
    """Counts every non-finite number written to it."""

    bad_writes = 0

    def __init__(self) -> None:
        self.x = self.y = self.z = self.w = self.angle = 0.0  # each kind its own attribute
        self.pos = self.corner = (0.0, 0.0)

    def __setattr__(self, name: str, value: Any) -> None:
        values = value if isinstance(value, tuple) else (value,)
        if any(isinstance(v, float) and not math.isfinite(v) for v in values):
            Target.bad_writes += 1
        object.__setattr__(self, name, value)


def _errors(exc: BaseException) -> list[BaseException]:
    group = getattr(builtins, "BaseExceptionGroup", None)
    if group is not None and isinstance(exc, group):
        return [e for sub in exc.exceptions for e in _errors(sub)]
    out = [exc]
    while out[-1].__context__ is not None:
        out.append(out[-1].__context__)
    return out


class Soak:
    def __init__(self, seed: int, total: int = TOTAL) -> None:
        self.rng = random.Random(seed)
        self.total = total
        self.tweener = Tweener()
        self.targets: list[Target] = []
        self.completed: dict[int, int] = {}
        self.watched: list[weakref.ref[Any]] = []
        self.plain: list[weakref.ref[PropTween]] = []  # the tweens of "x", checked by value
        self.made = 0
        self.frames = 0
        self.endless: list[tuple[int, weakref.ref[Any]]] = []  # (frame made, repeat=-1 ones)
        self.track = CatmullRom(
            [(0, 0), (100, 40), (200, 0), (300, 60), (150, 200)], alpha=0.5, closed=True
        )

    def callback(self, key: int) -> Any:
        raising = self.rng.random() < 0.02
        completed = self.completed

        def fn() -> None:
            completed[key] = completed.get(key, 0) + 1
            if raising:
                raise InjectedError(key)

        return fn

    def target(self) -> Target:
        if not self.targets or self.rng.random() < 0.3:
            self.targets.append(Target())
        return self.rng.choice(self.targets)

    def make(self) -> None:
        rng, key = self.rng, self.made
        self.made += 1
        kind = rng.choices(range(6), weights=[30, 15, 15, 15, 15, 2])[0]
        done = self.callback(key)
        opts: dict[str, Any] = {"ease": rng.choice(EASES), "on_complete": done}
        if rng.random() < 0.3:
            opts["delay"] = rng.choice([0.0, 0.1, 2.0])
        if kind == 0:
            if rng.random() < 0.2:
                opts["repeat"] = rng.choice([1, 3, -1])
                opts["yoyo"] = rng.random() < 0.5
            anim: Any = self.tweener.to(
                self.target(), {"x": rng.uniform(-1e3, 1e3)}, rng.uniform(0.0, 2.0), **opts
            )
            self.plain.append(weakref.ref(anim))
        elif kind == 1:
            goal = rng.choice([5.0, (self.target(), "y")])
            anim = self.tweener.follow(
                self.target(), "z", goal, method="smooth_damp", smooth_time=0.2
            )
        elif kind == 2:
            mode = rng.choice(["once", "loop", "pingpong"])
            anim = self.tweener.add(
                PathFollower(
                    self.track,
                    speed=rng.uniform(10.0, 500.0),
                    mode=mode,
                    target=self.target(),
                    rotate=True,
                    on_loop=self.callback(-key - 1),
                    on_complete=done,
                )
            )
        elif kind == 3:
            t = self.target()
            anim = self.tweener.add(
                Sequence(
                    PropTween(t, {"y": 1.0}, 0.3),
                    Call(self.callback(-key - 1)),
                    Wait(rng.choice([0.0, 0.2])),
                    Parallel(PropTween(t, {"w": 2.0}, 0.0), Tween(0.0, 1.0, 0.5)),
                    repeat=rng.choice([0, 0, 0, 2, 2, -1]),
                    yoyo=rng.random() < 0.5,
                    on_complete=done,
                )
            )
        elif kind == 4:
            tl = Timeline(on_complete=done)
            tl.add(PropTween(self.target(), {"corner": (1.0, 2.0)}, 0.4))
            tl.add(Call(self.callback(-key - 1)), at=0.1)
            tl.add(Tween(0.0, 1.0, 0.0), at="+=0.1")
            anim = self.tweener.add(tl)
        else:
            anim = self.tweener.add(
                Tween(0.0, rng.uniform(-1.0, 1.0) * 1e308, rng.choice([5e-324, 1e-300, 0.5, 0.5]),
                      repeat=-1, yoyo=True, on_repeat=self.callback(-key - 1))
            )  # fmt: skip
        self.watched.append(weakref.ref(anim))
        if math.isinf(getattr(anim, "total_duration", 0.0)):
            self.endless.append((self.frames, weakref.ref(anim)))

    def frame(self) -> None:
        rng = self.rng
        for _ in range(rng.randrange(0, 400)):
            if self.made < self.total:
                self.make()
        for _ in range(rng.randrange(0, 1 + len(self.targets) // 3)):
            self.targets.pop(rng.randrange(len(self.targets)))
        for ref in rng.sample(self.watched[-2000:], min(100, len(self.watched))):
            anim = ref()  # the game kills some of what runs (enemies die, menus close)
            if anim is not None:
                anim.kill()
        while self.endless and self.endless[0][0] < self.frames - 10:
            anim = self.endless.pop(0)[1]()  # endless ones live ten frames at most
            if anim is not None:
                anim.kill()
        self.frames += 1
        dt = rng.choices([0.0, 1 / 60, 1 / 30, rng.uniform(0, 0.5), 1e9], [2, 10, 3, 3, 1])[0]
        try:
            self.tweener.update(dt)
        except Exception as exc:
            stray = [e for e in _errors(exc) if not isinstance(e, InjectedError)]
            assert not stray, f"unexpected errors: {stray!r}"
        self.check_values()

    def check_values(self) -> None:
        """Every running tween of "x" that still drives it shows the value its own clock
        gives (the newest tween of a target takes "x" over when it starts)."""
        for ref in self.rng.sample(self.plain, min(50, len(self.plain))):
            anim = ref()
            if anim is None or anim.done or anim.killed or anim.target is None:
                continue
            if anim.props and anim.elapsed > anim.delay:
                # A clock at 1e9 s resolves ~1e-7 s; the lean and general paths round their
                # time differences apart there, so the value is checked over that window.
                slack = 8.0 * math.ulp(self.tweener.time)
                t, end = anim.elapsed, anim.total_duration
                window = [
                    anim.value_at(min(max(t + d, 0.0), end))["x"] for d in (-slack, 0, slack)
                ]
                got, tol = anim.target.x, 1e-9 * max(1.0, *map(abs, window))
                assert min(window) - tol <= got <= max(window) + tol, (anim, got, window)


@pytest.mark.parametrize(("seed", "total"), [(1, TOTAL), (2, TOTAL // 10)])
def test_soak_churn_keeps_every_frame_whole(seed: int, total: int) -> None:
    """10⁵ animations churned (and a second, shorter run): no stuck frame, no stray error,
    no NaN, no leak."""
    # a stuck frame must not hang CI; generous, since a shared machine may run it slowly
    faulthandler.dump_traceback_later(900, exit=True)
    try:
        Target.bad_writes = 0
        soak = Soak(seed, total)
        frames = 0
        while soak.made < total or frames < 10:
            soak.frame()
            frames += 1
        assert Target.bad_writes == 0
        assert all(n == 1 for key, n in soak.completed.items() if key >= 0)  # on_complete
        soak.targets.clear()
        soak.tweener.kill()
        soak.tweener.update(0.0)
        soak.tweener.update(1 / 60)
        gc.collect()
        assert len(soak.tweener) == 0
        assert soak.tweener.stats() == Tweener().stats()
        alive = sum(ref() is not None for ref in soak.watched)
        assert alive == 0, f"{alive} animations still referenced"
    finally:
        faulthandler.cancel_dump_traceback_later()
