"""Scene 1, blending: the knob t, two values and their lerp, and red→green in five spaces.

``lerp(a, b, t) = (1 − t)·a + t·b`` for numbers and points; colours blended the same way but
inside a colour space. In plain sRGB the middle of red→green is a dull olive (128, 128, 0),
because sRGB values are gamma-encoded; linear light, HSV and OKLab each fix it their own way.

Run: ``python -m examples.blending``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pygame

from examples._draw import dot, label, line
from examples._scene import DIM, TEXT, Scene, run
from examples._widgets import DragPoints, Knob
from tweenlib import lerp
from tweenlib.interpolate import lerp_color, lerp_color_array

#: The colour pairs C cycles through.
PAIRS: tuple[tuple[tuple[int, int, int], tuple[int, int, int]], ...] = (
    ((255, 0, 0), (0, 255, 0)),
    ((0, 0, 255), (255, 255, 0)),
    ((255, 255, 255), (0, 0, 255)),
)

#: Blend spaces top to bottom, with what each row shows.
ROWS: tuple[tuple[str, str], ...] = (
    ("rgb", "sRGB: the swampy middle"),
    ("linear", "linear light: brighter olive"),
    ("hsv", "HSV: round the hue wheel"),
    ("oklab", "OKLab: even lightness, the fix"),
    ("oklch", "OKLCh: even, keeps chroma"),
)

STRIP_X, STRIP_W, CELLS = 120, 500, 100
ROW_Y, ROW_H = 236, 64
VALUES = (20.0, 180.0)


class Blending(Scene):
    """Drag the knob (or let it sweep), drag A and B; C changes the colour pair."""

    title = "1 blending: lerp(a, b, t) = (1 - t)·a + t·b"
    help = "drag t (Space: auto-sweep) · drag A, B · C: next colour pair · Esc: back"

    def __init__(self) -> None:
        super().__init__()
        self.knob = Knob((40, 60, 880, 12))
        self.ends = DragPoints([(560.0, 170.0), (900.0, 120.0)])
        self.pair = 0
        self.strips: dict[tuple[int, str], pygame.Surface] = {}

    def event(self, ev: pygame.event.Event) -> None:
        """Knob and points take the mouse; C cycles the colour pair."""
        if ev.type == pygame.KEYDOWN and ev.key == pygame.K_c:
            self.pair = (self.pair + 1) % len(PAIRS)
        if not self.knob.event(ev):
            self.ends.event(ev)

    def update(self, dt: float) -> None:
        """Advance the scene clock and the knob's sweep."""
        super().update(dt)
        self.knob.update(dt)

    def draw(self, surface: pygame.Surface) -> None:
        """Knob, the numbers, the points, then one colour row per space."""
        super().draw(surface)
        t = self.knob.value
        self.knob.draw(surface, self.small)
        self.draw_numbers(surface, t)
        self.draw_points(surface, t)
        a, b = PAIRS[self.pair]
        for i, (space, note) in enumerate(ROWS):
            self.draw_row(surface, ROW_Y + i * ROW_H, space, note, a, b, t)

    def draw_numbers(self, surface: pygame.Surface, t: float) -> None:
        """A number line 0..200 with ``a``, ``b`` and ``lerp(a, b, t)`` on it."""
        x0, x1, y = 40, 440, 150
        line(surface, (x0, y), (x1, y), DIM, 2)
        a, b = VALUES
        v = lerp(a, b, t)
        for value, name, color in ((a, "a", TEXT), (b, "b", TEXT), (v, "v", (240, 200, 90))):
            x = lerp(x0, x1, value / 200.0)
            dot(surface, (x, y), color, 6 if name == "v" else 4)
            label(surface, self.small, name, (x, y), color, (-3, 10))
        self.text(surface, f"v = lerp({a:g}, {b:g}, {t:.2f}) = {v:.2f}", (40, 110))

    def draw_points(self, surface: pygame.Surface, t: float) -> None:
        """Points A, B and P = lerp(A, B, t) on the segment between them."""
        A, B = self.ends.as_tuples()
        P = lerp(A, B, t)
        line(surface, A, B, DIM, 2)
        dot(surface, P, (240, 200, 90), 7)
        label(surface, self.small, "P = lerp(A, B, t)", P, (240, 200, 90), (10, 4))
        self.ends.draw(surface, self.small, ("A", "B"))

    def strip(self, space: str) -> pygame.Surface:
        """The gradient of the current pair in ``space`` (batch path), made once per pair."""
        key = (self.pair, space)
        if key not in self.strips:
            a, b = (np.array(c, dtype=float) for c in PAIRS[self.pair])
            cells = lerp_color_array(a, b, np.linspace(0.0, 1.0, CELLS), space=space)
            image = pygame.Surface((STRIP_W, 40))
            w = STRIP_W / CELLS
            for i, rgb in enumerate(np.rint(cells).astype(int).tolist()):
                x0, x1 = round(i * w), round((i + 1) * w)
                image.fill(rgb, (x0, 0, x1 - x0, 40))
            self.strips[key] = image
        return self.strips[key]

    def draw_row(
        self,
        surface: pygame.Surface,
        y: int,
        space: str,
        note: str,
        a: Sequence[int],
        b: Sequence[int],
        t: float,
    ) -> None:
        """A gradient strip (batch path), a marker at ``t`` and the swatch (scalar path)."""
        surface.blit(self.strip(space), (STRIP_X, y))
        mx = round(STRIP_X + t * STRIP_W)
        pygame.draw.line(surface, (255, 255, 255), (mx, y - 4), (mx, y + 44), 2)
        mid = lerp_color(tuple(a), tuple(b), t, space=space)
        surface.fill(mid, (STRIP_X + STRIP_W + 24, y, 56, 40))
        self.text(surface, space, (40, y + 12))
        self.text(surface, f"{tuple(mid)}", (STRIP_X + STRIP_W + 92, y + 2), small=True)
        self.text(surface, note, (STRIP_X + STRIP_W + 92, y + 22), small=True, color=DIM)


SCENE = Blending


def main(argv: Sequence[str] | None = None) -> int:
    """Run the blending scene (see ``--help`` for the shared options)."""
    return run(Blending, argv)


if __name__ == "__main__":
    raise SystemExit(main())
