"""Batch followers and the swarm: 10,000 followers a frame, and 10,000 sprites updated and drawn.

**FollowerBatch goal.** 10,000 followers on a 50-point open centripetal Catmull-Rom
(``CatmullRom(points, alpha=0.5)``; it stops at both ends, where ``t(s)`` goes like ``√s``),
half ``"loop"`` and half ``"pingpong"``, speeds ±40–200 px/s, one ``update(1/60)`` a frame:
≤ 2 ms a frame with a position error ≤ 1e-6 of the path length against the exact arc-length
inversion (``path.point_at_distance`` on the same distances). Side by side, in the same run
(rounds interleaved, the median of each contender's per-round medians):

- ours with the arc-length table (``inversion="table"``, tol 1e-9), positions only; then
  also the angles; then with lateral offsets (which need the tangents) and angles;
- ours with exact inversion (``inversion="exact"``: Newton on the quadrature each frame);
- a *hand numpy* loop: ``d = (d + v·dt) mod L`` and ``np.interp`` on a chord table of the
  path (64 chords a segment): what a user writes by hand, with its own position error;
- 10,000 ``PathFollower`` objects updated in a Python loop;
- numpy's streaming floor: one ``d += v·dt`` over the 10,000 rows (two ufunc calls);
- the table batch inside a ``Tweener`` (``tweener.add(batch)``; its ``update(dt)`` drives it)
  (the :class:`~tweenlib.typing.Driven` protocol), against bare ``update``.

**Swarm goal.** ``examples.swarm`` headless with 10,000 sprites (FollowerBatch + TweenBatch,
drawn with ``draw_batch``): ≥ 60 frames a second, with the share of update vs draw. Frames
are timed one by one after a warm-up; the table gives medians. A draw table compares the
ways to put 10,000 coins on the screen: one ``fblits`` (straight or premultiplied alpha),
one ``blits``, a ``blit`` loop, 10,000 ``Sprite``s in a ``Group`` (rects written by
``write_centers``, then ``Group.draw``); and a write-back table: ``write_centers`` into 10,000
``Rect``/``FRect`` against a hand loop.
"""

from __future__ import annotations

import os
import statistics
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from bench._harness import per_call, ratio, table, us
from bench.bench_batch import in_tweener
from tweenlib.batch.followers import FollowerBatch
from tweenlib.curves import CatmullRom
from tweenlib.follow import PathFollower

N = 10_000
DT = 1.0 / 60.0
ROUNDS = 3
TOL = 1e-9
CHORDS = 64  # per segment, for the hand numpy table


def _path() -> CatmullRom:
    """A 50-point open centripetal Catmull-Rom: a random walk (fixed seed), ~3,100 px long."""
    pts = np.cumsum(np.random.default_rng(0).normal(size=(50, 2)) * 50.0, axis=0)
    return CatmullRom(pts, alpha=0.5)


def _rows(path: CatmullRom) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(1)
    speed = rng.uniform(40.0, 200.0, N) * rng.choice([-1.0, 1.0], N)
    modes = np.where(np.arange(N) % 2 == 0, "loop", "pingpong")
    return {
        "speed": speed,
        "start": rng.uniform(0.0, path.length, N),
        "mode": modes,
        "lateral": rng.uniform(-10.0, 10.0, N),
    }


def _batch(
    path: CatmullRom, rows: dict[str, np.ndarray], inversion: str, lateral: bool
) -> FollowerBatch:
    batch = FollowerBatch(path, inversion=inversion, tol=TOL, capacity=N)
    batch.add_many(
        rows["speed"],
        start=rows["start"],
        mode=list(rows["mode"]),
        lateral_offset=rows["lateral"] if lateral else 0.0,
    )
    return batch


class HandNumpy:
    """The hand-written baseline: loop mode, chord table, np.interp (no exact ends, no angles)."""

    def __init__(self, path: CatmullRom, rows: dict[str, np.ndarray]) -> None:
        t = np.linspace(0.0, path.n_segments, CHORDS * path.n_segments + 1)
        pts = path.evaluate(t)
        self.s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
        self.x, self.y = pts[:, 0].copy(), pts[:, 1].copy()
        self.length = float(self.s[-1])
        self.d = rows["start"] * (self.length / path.length)
        self.v = rows["speed"]
        self.pos = np.empty((N, 2))

    def update(self) -> None:
        self.d += self.v * DT
        np.mod(self.d, self.length, out=self.d)
        self.pos[:, 0] = np.interp(self.d, self.s, self.x)
        self.pos[:, 1] = np.interp(self.d, self.s, self.y)


def _floor() -> Callable[[], None]:
    d, v, tmp = np.zeros(N), np.ones(N), np.empty(N)

    def step() -> None:
        np.multiply(v, DT, out=tmp)
        np.add(d, tmp, out=d)

    return step


def _interleaved(contenders: dict[str, Callable[[], object]]) -> dict[str, float]:
    """Median over ROUNDS of each contender's per_call median, the rounds interleaved."""
    samples: dict[str, list[float]] = {name: [] for name in contenders}
    for _ in range(ROUNDS):
        for name, fn in contenders.items():
            samples[name].append(per_call(fn, repeats=5, min_time=0.03))
    return {name: statistics.median(v) for name, v in samples.items()}


def _follow_section() -> str:
    path = _path()
    rows = _rows(path)
    build = time.perf_counter()
    table_pos = _batch(path, rows, "table", lateral=False)
    build = time.perf_counter() - build
    table_ang = _batch(path, rows, "table", lateral=False)
    table_lat = _batch(path, rows, "table", lateral=True)
    exact = _batch(path, rows, "exact", lateral=False)
    driver = in_tweener(_batch(path, rows, "table", lateral=False))
    hand = HandNumpy(path, rows)
    objects = [
        PathFollower(path, speed=float(v), start=float(s), mode=str(m))
        for v, s, m in zip(rows["speed"], rows["start"], rows["mode"], strict=True)
    ]

    def objects_update() -> None:
        for f in objects:
            f.update(DT)

    def with_angles(b: FollowerBatch) -> Callable[[], object]:
        def step() -> object:
            b.update(DT)
            return b.angles

        return step

    t = _interleaved(
        {
            "table": lambda: table_pos.update(DT),
            "table+angles": with_angles(table_ang),
            "table+lateral+angles": with_angles(table_lat),
            "driven": lambda: driver.update(DT),
            "exact": lambda: exact.update(DT),
            "hand numpy": hand.update,
            "objects": objects_update,
            "floor": _floor(),
        }
    )
    cpu = time.process_time()
    for _ in range(200):
        table_pos.update(DT)
    cpu = (time.process_time() - cpu) / 200
    # accuracy: the table batch against the exact inversion on the same distances
    want = np.asarray(path.point_at_distance(np.array(table_pos.distances)))
    err = float(np.hypot(*(table_pos.positions - want).T).max()) / path.length
    dense = np.random.default_rng(2).uniform(0.0, path.length, 200_000)
    still = FollowerBatch(path, inversion="table", tol=TOL, capacity=dense.size)
    still.add_many(0.0, start=dense)  # the same table on 200,000 more distances
    dense_err = float(np.hypot(*(still.positions - path.point_at_distance(dense)).T).max())
    hand_want = np.asarray(path.point_at_distance(hand.d * (path.length / hand.length)))
    hand_err = float(np.hypot(*(hand.pos - hand_want).T).max()) / path.length
    ours = t["table"]
    labels = [
        ("**FollowerBatch, table** (positions)", "table", f"{err:.1e}"),
        ("FollowerBatch, table, inside a Tweener: tweener.update(dt)", "driven", "same"),
        ("FollowerBatch, table + angles", "table+angles", "same"),
        ("FollowerBatch, table + lateral offsets + angles", "table+lateral+angles", "same"),
        ("FollowerBatch, exact inversion", "exact", "~1e-14"),
        ("hand numpy (np.interp, 64 chords/segment)", "hand numpy", f"{hand_err:.1e}"),
        ("10,000 PathFollower objects", "objects", "~1e-14"),
        ("numpy floor (d += v·dt)", "floor", "–"),
    ]
    body = table(
        ["10,000 followers, per frame", "µs", "ns / row", "ours (table) ÷ this", "error / L"],
        [[name, us(t[k]), f"{t[k] / N * 1e9:.3g}", ratio(ours, t[k]), e] for name, k, e in labels],
    )
    goal_time = "met" if ours <= 2e-3 else "**not met**"
    goal_err = "met" if err <= 1e-6 and dense_err / path.length <= 1e-6 else "**not met**"
    return (
        f"{body}\n\n"
        f"Goal ≤ 2 ms a frame: {us(ours)} µs by the wall clock — {goal_time} ({us(cpu)} µs "
        f"of CPU time a frame; load average {_load()} on {os.cpu_count()} cores). Goal error "
        f"≤ 1e-6 of the length: "
        f"{err:.1e} on the batch's distances, {dense_err / path.length:.1e} on 200,000 more "
        f"uniform distances — {goal_err}. The table: {table_pos.table_cells[0]:,} cells "
        f"(adaptive, tol {TOL:g}), built once in {build * 1e3:.0f} ms; the path is "
        f"{path.length:.0f} px long. "
        f"Ours is {t['objects'] / ours:.0f}× cheaper per follower than the objects and takes "
        f"{ours / t['hand numpy']:.2g}× the hand loop's time; the hand loop has "
        f"{hand_err / max(err, 1e-300):.2g}× our error and no angles, pingpong or exact ends."
    )


def _swarm_section() -> str:
    os.environ["SDL_VIDEODRIVER"] = "dummy"
    import pygame

    from examples._scene import open_display
    from examples.swarm import scene_with
    from tweenlib.pygame_glue.batch import draw_batch, write_centers

    screen = open_display(True)
    try:
        scene = scene_with(10_000)()
        for _ in range(30):  # warm-up: caches, first allocations
            scene.update(DT)
            scene.draw(screen)
        ups, draws, flips, cpus = [], [], [], []
        for _ in range(300):
            cpu = time.process_time()
            a = time.perf_counter()
            scene.update(DT)
            b = time.perf_counter()
            scene.draw(screen)
            c = time.perf_counter()
            pygame.display.flip()
            d = time.perf_counter()
            cpus.append(time.process_time() - cpu)
            ups.append(b - a)
            draws.append(c - b)
            flips.append(d - c)
        up, dr, fl = (statistics.median(x) for x in (ups, draws, flips))
        frame = statistics.median([x + y + z for x, y, z in zip(ups, draws, flips, strict=True)])
        coin = scene.coin  # (premultiplied on pygame-ce; blending mode aside, the same pixels)
        pos = np.random.default_rng(3).uniform(0.0, 900.0, (10_000, 2))
        half = np.array(coin.get_size()) / 2.0
        dests = np.floor(pos - half + 0.5).astype(np.intp).tolist()

        def loop() -> None:
            blit = screen.blit
            for d in dests:
                blit(coin, d)

        premul = pygame.BLEND_PREMULTIPLIED
        group: Any = pygame.sprite.Group()
        sprites = []
        for _ in range(10_000):
            sprite = pygame.sprite.Sprite(group)
            sprite.image, sprite.rect = coin, coin.get_rect()
            sprites.append(sprite)

        def group_draw() -> None:  # the usual pygame way: rects written, then Group.draw
            write_centers(sprites, pos, attr="rect")
            group.draw(screen)

        draw_t = _interleaved(
            {
                "premul": lambda: draw_batch(screen, coin, pos, special_flags=premul),
                "fblits": lambda: draw_batch(screen, coin, pos),
                "blits": lambda: draw_batch(screen, coin, pos, use_fblits=False),
                "loop": loop,
                "group": group_draw,
            }
        )
        rects = [pygame.Rect(0, 0, 10, 10) for _ in range(10_000)]
        frects = (
            [pygame.FRect(0, 0, 10, 10) for _ in range(10_000)]
            if hasattr(pygame, "FRect")
            else rects
        )

        def hand_write() -> None:
            for r, (x, y) in zip(rects, pos.tolist(), strict=True):
                r.center = (round(x), round(y))

        write_t = _interleaved(
            {
                "rects": lambda: write_centers(rects, pos),
                "frects": lambda: write_centers(frects, pos),
                "hand": hand_write,
            }
        )
    finally:
        pygame.display.quit()
    fps = 1.0 / frame
    cpu_fps = 1.0 / statistics.median(cpus)
    totals = sorted(x + y + z for x, y, z in zip(ups, draws, flips, strict=True))
    quiet_fps = 1.0 / totals[len(totals) // 10]  # the 10th percentile: frames least disturbed
    goal = "met" if fps >= 60.0 else "**not met**"
    frames = table(
        ["swarm, 10,000 sprites, per frame (median of 300)", "ms", "share"],
        [
            [
                "update (FollowerBatch 7,000 rows + TweenBatch 3,000 rows + angles)",
                f"{up * 1e3:.2f}",
                f"{100 * up / frame:.0f}%",
            ],
            [
                "draw (3 draw_batch calls, roads, HUD)",
                f"{dr * 1e3:.2f}",
                f"{100 * dr / frame:.0f}%",
            ],
            ["display.flip (dummy driver)", f"{fl * 1e3:.2f}", f"{100 * fl / frame:.0f}%"],
            [f"**frame** ({fps:.0f} fps)", f"{frame * 1e3:.2f}", "100%"],
        ],
    )
    f = draw_t["fblits"]
    draws_md = table(
        ["draw 10,000 coins (10×10 px)", "ms", "fblits ÷ this"],
        [
            ["draw_batch, one fblits (pygame-ce)", f"{f * 1e3:.2f}", "1"],
            [
                "draw_batch, one fblits, premultiplied (the swarm's way)",
                f"{draw_t['premul'] * 1e3:.2f}",
                ratio(f, draw_t["premul"]),
            ],
            [
                "draw_batch, blits fallback",
                f"{draw_t['blits'] * 1e3:.2f}",
                ratio(f, draw_t["blits"]),
            ],
            [
                "a blit() per sprite (precomputed destinations)",
                f"{draw_t['loop'] * 1e3:.2f}",
                ratio(f, draw_t["loop"]),
            ],
            [
                "10,000 Sprites: write_centers(attr='rect') + Group.draw",
                f"{draw_t['group'] * 1e3:.2f}",
                ratio(f, draw_t["group"]),
            ],
        ],
    )
    w = write_t["rects"]
    writes_md = table(
        ["write 10,000 positions into rects", "ms", "write_centers (Rect) ÷ this"],
        [
            ["write_centers, Rect (rounded half up)", f"{w * 1e3:.2f}", "1"],
            [
                "write_centers, FRect (floats)",
                f"{write_t['frects'] * 1e3:.2f}",
                ratio(w, write_t["frects"]),
            ],
            [
                "a hand loop: r.center = (round(x), round(y))",
                f"{write_t['hand'] * 1e3:.2f}",
                ratio(w, write_t["hand"]),
            ],
        ],
    )
    return (
        f"{frames}\n\nGoal ≥ 60 fps: {fps:.0f} fps by the median wall-clock frame — {goal}; "
        f"{quiet_fps:.0f} fps by the 10th-percentile frame, {cpu_fps:.0f} fps by this "
        f"process's median CPU time a frame (the machine is shared: load average {_load()} "
        f"on {os.cpu_count()} cores while measuring).\n\n{draws_md}\n\n"
        f"{writes_md}"
    )


def _load() -> str:
    try:
        return f"{os.getloadavg()[0]:.1f}"
    except OSError:
        return "?"


def run() -> str:
    """Both tables as Markdown (FollowerBatch goal, then the swarm goal)."""
    return f"{_follow_section()}\n\n{_swarm_section()}"


if __name__ == "__main__":
    print(run())
