"""Scene 5, path following: ships on a closed track by arc length, and raw spline_t vs distance.

:class:`~tweenlib.follow.PathFollower` moves a target along any curve at constant speed in
path units per second: it turns the distance travelled ``s = speed·t`` into the curve
parameter with the arc-length table (``t_at_distance``) and writes ``pos`` and ``angle``
(degrees for ``pygame.transform.rotate``, from the tangent) to the target. The ships are
:class:`~tweenlib.pygame_glue.RotatingSprite` targets, turned from their original image
every frame, so they never blur or drift.

- the road is ``draw_curve(..., width=28)``: a ribbon stroke, with a dashed centre line
  (``dash=(14, 10)``, by arc length);
- the lead ship laps the closed centripetal Catmull-Rom track saved in
  ``assets/track_path.json`` (written by ``to_dict()``, read back exactly by ``from_dict``;
  the path editor scene saves the same format) (``mode="loop"``), flashing each knot as
  it passes (``on_point``);
- a convoy follows at fixed distances behind in two lanes (``lateral_offset`` ±18 px);
- a tinted ship goes back and forth (``mode="pingpong"``), counting turns (``on_loop``);
- on the open wave (``assets/wave.json``, knots bunched and spread) the coin moves by raw
  ``spline_t = n·τ/period`` and the marker by distance over the same period: the coin crawls
  where the knots bunch and races where they spread (speed in raw ``spline_t`` is not
  uniform). Ticks above the wave (raw ``spline_t``) and below it (distance) mark where each
  runner is at equal steps of time.

Run: ``python -m examples.following``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pygame

from examples._assets import load_curve, load_image, load_path
from examples._draw import dot, label
from examples._scene import DIM, Scene, run
from tweenlib.curves import CatmullRom
from tweenlib.follow import PathFollower
from tweenlib.pygame_glue import RotatingSprite, draw_curve
from tweenlib.tween import Tweener

SPEED = 150.0  # px/s of the lead ship and the convoy
CONVOY = ((-40.0, 18.0), (-80.0, -18.0), (-120.0, 18.0), (-160.0, -18.0))  # (gap, lane)
WAVE_PERIOD = 5.0  # seconds per pass for both wave runners
STROBES = 31  # ticks at equal time steps along the wave, for each runner
TRACK = (60, 66, 84)
KNOT = (120, 126, 140)
FLASH = (240, 200, 90)


class Mover:
    """A bare follower target: ``pos`` (and ``angle``, written when ``rotate=True``)."""

    def __init__(self) -> None:
        self.pos: tuple[float, float] = (0.0, 0.0)
        self.angle = 0.0


def tinted(image: pygame.Surface, color: tuple[int, int, int]) -> pygame.Surface:
    """A copy of ``image`` multiplied by ``color`` (alpha kept)."""
    out = image.copy()
    out.fill((*color, 255), special_flags=pygame.BLEND_RGBA_MULT)
    return out


class Following(Scene):
    """Ships on the track, the convoy, the pingpong ship, and the wave comparison."""

    title = "5 following: constant speed by arc length"
    help = "Up/Down: speed · Space: pause · R: reverse the pingpong ship · Esc: back"

    def __init__(self) -> None:
        super().__init__()
        self.track = load_curve("track_path.json")  # a saved CatmullRom (from_dict)
        wave_points, _ = load_path("wave.json")
        self.wave = CatmullRom(wave_points, alpha=0.0)
        self.ship = load_image("ship.png")
        self.ships = {
            "lead": self.ship,
            "convoy": tinted(self.ship, (160, 255, 170)),
            "pingpong": tinted(self.ship, (255, 150, 200)),
        }
        n, L = self.wave.n_segments, self.wave.length
        strobe = np.linspace(0.0, 1.0, STROBES)
        self.raw_ticks = self.wave(n * strobe).tolist()  # equal steps of spline_t
        self.even_ticks = self.wave.point_at_distance(L * strobe).tolist()  # of distance
        self.coin = load_image("coin.png")
        self.marker = load_image("marker.png")
        self.tweener = Tweener()
        self.flash: dict[int, float] = {}
        self.turns = self.laps = 0
        self.movers: list[tuple[str, RotatingSprite, PathFollower]] = []
        self.sprites: pygame.sprite.Group[Any] = pygame.sprite.Group()
        self.add_ships()
        self.by_distance = Mover()
        self.tweener.follow_path(self.by_distance, self.wave, duration=WAVE_PERIOD, mode="loop")

    def add_ships(self) -> None:
        """The lead ship, the convoy behind it in two lanes, and the pingpong ship."""
        L = self.track.length
        self.follow("lead", 0.0, 0.0, "loop", on_point=self.passed, on_loop=self.lapped)
        for gap, lane in CONVOY:
            self.follow("convoy", gap % L, lane, "loop")
        self.follow("pingpong", 0.3 * L, 0.0, "pingpong", on_loop=self.turned, speed=110.0)

    def follow(
        self, kind: str, start: float, lane: float, mode: str, speed: float = SPEED, **cb: Any
    ) -> None:
        """Run one ship along the track in the tweener: ``tweener.add(PathFollower(...))``,
        the long form of ``Tweener.follow_path`` that keeps the follower's type."""
        mover = RotatingSprite(self.ships[kind], self.track(0.0), 0.0, self.sprites)
        follower = self.tweener.add(
            PathFollower(
                self.track,
                target=mover,
                speed=speed,
                mode=mode,
                start=start,
                rotate=True,
                lateral_offset=lane,
                **cb,
            )
        )
        self.movers.append((kind, mover, follower))

    def passed(self, index: int) -> None:
        """on_point: the lead ship reached knot ``index``; it glows for a moment."""
        self.flash[index] = self.time

    def lapped(self) -> None:
        """on_loop of the lead ship: one more lap."""
        self.laps += 1

    def turned(self) -> None:
        """on_loop: the pingpong ship turned round."""
        self.turns += 1

    def event(self, ev: pygame.event.Event) -> None:
        """Speed keys, pause, reverse."""
        if ev.type != pygame.KEYDOWN:
            return
        if ev.key in (pygame.K_UP, pygame.K_DOWN):
            factor = 1.25 if ev.key == pygame.K_UP else 0.8
            for kind, _, follower in self.movers:
                if kind != "pingpong" and follower.speed is not None:
                    follower.speed = max(20.0, min(600.0, follower.speed * factor))
        elif ev.key == pygame.K_SPACE:
            if self.tweener.paused:
                self.tweener.resume()
            else:
                self.tweener.pause()
        elif ev.key == pygame.K_r:
            for kind, _, follower in self.movers:
                if kind == "pingpong":
                    follower.reversed = not follower.reversed

    def update(self, dt: float) -> None:
        """Advance the scene clock (unless paused) and every follower."""
        if not self.tweener.paused:
            super().update(dt)
        self.tweener.update(dt)

    def raw_t_point(self) -> tuple[float, float]:
        """The coin: the wave at ``spline_t = n·(τ / period mod 1)``, no arc length."""
        n = self.wave.n_segments
        x, y = self.wave(n * ((self.time / WAVE_PERIOD) % 1.0))
        return x, y

    def draw(self, surface: pygame.Surface) -> None:
        """Track and knots, the wave, the ships, and the readouts."""
        super().draw(surface)
        draw_curve(surface, self.track, TRACK, 28, points=False)  # the road: a ribbon stroke
        draw_curve(surface, self.track, (90, 98, 120), 1, points=False, dash=(14.0, 10.0))
        for i, p in enumerate(self.track.knots.tolist()):
            glow = self.time - self.flash.get(i, -9.0) < 0.4
            dot(surface, p, FLASH if glow else KNOT, 6 if glow else 3)
        self.draw_wave(surface)
        self.sprites.draw(surface)  # each RotatingSprite turned from its original image
        lead = self.movers[0][2]
        text = f"speed {lead.speed:.0f} px/s · lap {self.laps} · pingpong turns {self.turns}"
        self.text(surface, text, (12, 40), small=True, color=DIM)

    def draw_wave(self, surface: pygame.Surface) -> None:
        """The open wave with its knots, the raw-t coin and the by-distance marker."""
        draw_curve(surface, self.wave, (70, 110, 150), 2, points=False)
        for p in self.wave.knots.tolist():
            dot(surface, p, KNOT, 3)
        for p in self.raw_ticks:  # where the raw-t coin is at equal time steps
            dot(surface, (p[0], p[1] - 10), (255, 215, 70), 2)
        for p in self.even_ticks:  # and the by-distance marker
            dot(surface, (p[0], p[1] + 10), (255, 120, 120), 2)
        coin = self.raw_t_point()
        surface.blit(self.coin, self.coin.get_rect(center=coin))
        label(surface, self.small, "raw spline_t", coin, (255, 215, 70), (10, -22))
        at = self.by_distance.pos
        surface.blit(self.marker, self.marker.get_rect(center=at))
        label(surface, self.small, "by distance", at, (255, 120, 120), (10, 8))


SCENE = Following


def main(argv: Sequence[str] | None = None) -> int:
    """Run the path-following scene (see ``--help`` for the shared options)."""
    return run(Following, argv)


if __name__ == "__main__":
    raise SystemExit(main())
