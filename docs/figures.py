"""The site's figures, drawn by the library itself: ``python -m docs.figures [DIR]``.

Every plot is computed by tweenlib (the easings, curves, colour blends, tweens and steppers
the pages describe) and drawn with pygame surfaces on SDL's dummy driver, saved as PNG; no
plotting library, no display. Each figure is drawn at twice its size and smoothed down,
which antialiases the lines. The build (``python -m docs.build``) writes them to
``docs/figures/`` (git-ignored: they are remade on every build, never edited by hand).
"""

from __future__ import annotations

import math
import os
import sys
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

import numpy as np
import pygame

from tweenlib import Tween, easing, lerp
from tweenlib.curves import (
    BezierSpline,
    BSpline,
    Cardinal,
    CatmullRom,
    CubicBezier,
    CubicHermite,
    KochanekBartels,
)
from tweenlib.interpolate import SPACES, lerp_color
from tweenlib.motion import SmoothDamp, Spring, approach, move_toward

OUT = Path(__file__).resolve().parent / "figures"
SCALE = 2  # drawn at twice the size, smoothed down: antialiased lines
BACKGROUND = (18, 20, 28)
INK = (225, 228, 235)
DIM = (110, 116, 130)
GRID = (44, 48, 62)
PALETTE = [(240, 200, 90), (110, 180, 250), (240, 110, 120), (140, 220, 140), (200, 150, 250)]

Point = tuple[float, float]


class Figure:
    """A canvas in figure pixels (drawn at ``SCALE``), with text and panels."""

    def __init__(self, width: int, height: int) -> None:
        self.size = (width, height)
        self.surface = pygame.Surface((width * SCALE, height * SCALE))
        self.surface.fill(BACKGROUND)
        self.fonts = {s: pygame.font.Font(None, s * SCALE) for s in (16, 20, 24)}

    def text(self, text: str, pos: Point, *, size: int = 20, color=INK, center=False) -> None:
        """One line of text; ``pos`` is its top-left (or centre) in figure pixels."""
        image = self.fonts[size].render(text, True, color)
        at = (pos[0] * SCALE, pos[1] * SCALE)
        rect = image.get_rect(center=at) if center else image.get_rect(topleft=at)
        self.surface.blit(image, rect)

    def save(self, path: Path) -> Path:
        """Smooth down to the figure size and write a PNG."""
        path.parent.mkdir(parents=True, exist_ok=True)
        pygame.image.save(pygame.transform.smoothscale(self.surface, self.size), str(path))
        return path


class Panel:
    """A rectangle of a figure mapping data coordinates (x right, y up) onto pixels."""

    def __init__(
        self,
        fig: Figure,
        rect: tuple[int, int, int, int],
        xs: tuple[float, float],
        ys: tuple[float, float],
        *,
        square: bool = False,
    ) -> None:
        self.fig, self.rect = fig, pygame.Rect(rect)
        (x0, x1), (y0, y1) = xs, ys
        if square:  # equal units on both axes, centred: curves keep their shape
            sx, sy = self.rect.width / (x1 - x0), self.rect.height / (y1 - y0)
            s = min(sx, sy)
            cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
            x0, x1 = cx - self.rect.width / s / 2, cx + self.rect.width / s / 2
            y0, y1 = cy - self.rect.height / s / 2, cy + self.rect.height / s / 2
        self.xs, self.ys = (x0, x1), (y0, y1)

    def px(self, p: Sequence[float]) -> tuple[float, float]:
        """Data point -> canvas pixel (at SCALE)."""
        (x0, x1), (y0, y1) = self.xs, self.ys
        x = self.rect.left + (p[0] - x0) / (x1 - x0) * self.rect.width
        y = self.rect.bottom - (p[1] - y0) / (y1 - y0) * self.rect.height
        return (x * SCALE, y * SCALE)

    def frame(self, title: str | None = None) -> None:
        """The panel's border and title above it."""
        r = self.rect
        pygame.draw.rect(
            self.fig.surface, GRID, (r.x * SCALE, r.y * SCALE, r.w * SCALE, r.h * SCALE), SCALE
        )
        if title:
            self.fig.text(title, (r.left, r.top - 18), size=16, color=INK)

    def hline(self, y: float, color=GRID) -> None:
        """A horizontal guide at data height ``y``."""
        self.line([(self.xs[0], y), (self.xs[1], y)], color, 1)

    def line(self, points: Iterable[Sequence[float]], color=INK, width: int = 2) -> None:
        """A polyline through data points."""
        pts = [self.px(p) for p in points]
        if len(pts) >= 2:
            pygame.draw.lines(self.fig.surface, color, False, pts, width * SCALE)

    def dots(self, points: Iterable[Sequence[float]], color=INK, radius: float = 3) -> None:
        """Filled dots at data points."""
        for p in points:
            pygame.draw.circle(self.fig.surface, color, self.px(p), radius * SCALE)

    def rings(self, points: Iterable[Sequence[float]], color=DIM, radius: float = 4) -> None:
        """Open circles at data points (control points)."""
        for p in points:
            pygame.draw.circle(self.fig.surface, color, self.px(p), radius * SCALE, SCALE)

    def label(self, text: str, p: Sequence[float], color=INK, dx: int = 6, dy: int = -18) -> None:
        """Text next to a data point."""
        x, y = self.px(p)
        self.fig.text(text, (x / SCALE + dx, y / SCALE + dy), size=16, color=color)

    def curve(self, curve: Callable[[np.ndarray], np.ndarray], lo: float, hi: float, color=INK):
        """A curve evaluated on an array of its parameter (tweenlib's array path)."""
        self.line(curve(np.linspace(lo, hi, 400)).tolist(), color)


def legend(fig: Figure, items: Sequence[tuple[str, tuple[int, int, int]]], pos: Point) -> None:
    """Coloured labels in a row from ``pos``."""
    x, y = pos
    for text, color in items:
        pygame.draw.rect(fig.surface, color, (x * SCALE, (y + 4) * SCALE, 14 * SCALE, 8 * SCALE))
        fig.text(text, (x + 20, y), size=16)
        x += 30 + fig.fonts[16].size(text)[0] / SCALE


def easings_grid(out: Path) -> Path:
    """Every easing of ``easing.names()``: the curve on [0, 1], the unit box dimmed."""
    names = easing.names()
    cols, cell_w, cell_h = 7, 150, 130
    rows = math.ceil(len(names) / cols)
    fig = Figure(cols * cell_w + 20, rows * cell_h + 20)
    t = np.linspace(0.0, 1.0, 300)
    for i, name in enumerate(names):
        x, y = 20 + (i % cols) * cell_w, 30 + (i // cols) * cell_h
        panel = Panel(fig, (x, y + 15, cell_w - 30, cell_h - 55), (0, 1), (-0.35, 1.35))
        panel.line([(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)], GRID, 1)
        panel.line(np.column_stack([t, easing.get(name)(t)]).tolist(), PALETTE[i % 5])
        fig.text(name, (x, y), size=16)
    return fig.save(out / "easings.png")


def de_casteljau(out: Path) -> Path:
    """A cubic Bezier as lerps of lerps at t = 0.4 (the lerps are tweenlib's ``lerp``)."""
    fig = Figure(620, 380)
    panel = Panel(fig, (20, 30, 580, 330), (-0.05, 1.05), (-0.05, 0.85), square=True)
    A, B, C, D = (0.0, 0.0), (0.2, 0.75), (0.8, 0.8), (1.0, 0.1)
    curve, t = CubicBezier(A, B, C, D), 0.4
    panel.line([A, B, C, D], DIM, 1)
    E, F, G = lerp(A, B, t), lerp(B, C, t), lerp(C, D, t)
    Q, R = lerp(E, F, t), lerp(F, G, t)
    P = lerp(Q, R, t)
    panel.curve(curve, 0.0, 1.0, INK)
    panel.line([E, F, G], PALETTE[1], 1)
    panel.line([Q, R], PALETTE[2], 1)
    panel.rings([A, B, C, D])
    panel.dots([E, F, G], PALETTE[1], 4)
    panel.dots([Q, R], PALETTE[2], 4)
    panel.dots([curve(t)], PALETTE[0], 6)
    for name, p in zip("ABCDEFGQR", (A, B, C, D, E, F, G, Q, R), strict=True):
        panel.label(name, p, DIM if name in "ABCD" else INK)
    panel.label("P = lerp(Q, R, t)", P, PALETTE[0], dx=10, dy=4)
    fig.text("t = 0.4: three lerps, then two, then one", (20, 6), size=20)
    return fig.save(out / "de-casteljau.png")


def hermite_basis(out: Path) -> Path:
    """The four Hermite weights, read off 1-D CubicHermite segments with one unit input."""
    fig = Figure(620, 330)
    panel = Panel(fig, (50, 40, 540, 250), (0, 1), (-0.25, 1.05))
    panel.hline(0.0, DIM)
    t = np.linspace(0.0, 1.0, 300)
    names = ("s²(1+2t): weight of A", "s²t: of U", "t²(1+2s): of D", "−st²: of V")
    items = []
    for k, name in enumerate(names):
        unit = [(0.0,)] * 4
        unit[k] = (1.0,)
        weight = CubicHermite(*unit)(t)[:, 0]
        panel.line(np.column_stack([t, weight]).tolist(), PALETTE[k])
        items.append((name, PALETTE[k]))
    legend(fig, items[:2], (50, 300))
    legend(fig, items[2:], (340, 300))
    fig.text("cubic Hermite basis (s = 1 − t); the weight of V is negative", (20, 8))
    return fig.save(out / "hermite-basis.png")


def hermite_to_bezier(out: Path) -> Path:
    """A Hermite segment (ends, velocities) and the same curve's Bezier control points."""
    fig = Figure(620, 360)
    panel = Panel(fig, (20, 40, 580, 300), (-0.1, 1.3), (-0.2, 0.9), square=True)
    A, U, D, V = (0.0, 0.0), (1.2, 1.8), (1.2, 0.3), (1.5, -0.9)
    segment = CubicHermite(A, U, D, V)
    bezier = segment.to_bezier()
    B, C = bezier.points[1].tolist(), bezier.points[2].tolist()
    panel.curve(segment, 0.0, 1.0, INK)
    panel.line([A, (A[0] + U[0] / 3, A[1] + U[1] / 3)], PALETTE[1], 3)
    panel.line([D, (D[0] - V[0] / 3, D[1] - V[1] / 3)], PALETTE[1], 3)
    panel.line([A, B, C, D], DIM, 1)
    panel.rings([B, C], PALETTE[0], 6)
    panel.dots([A, D], INK, 4)
    panel.label("A", A)
    panel.label("D", D)
    panel.label("B = A + U/3", B, PALETTE[0])
    panel.label("C = D − V/3", C, PALETTE[0], dy=6)
    fig.text("CubicHermite(A, U, D, V).to_bezier(): handles U/3 and −V/3 (blue)", (20, 8))
    return fig.save(out / "hermite-bezier.png")


#: Keys with one short chord between long ones, where the choice of alpha shows.
UNEVEN = [(0.0, 0.0), (1.0, 1.7), (1.3, 1.6), (3.6, 1.7), (3.0, 0.0), (4.6, 0.3)]
KEYS = [(0.0, 0.0), (1.0, 1.6), (1.4, 0.1), (3.0, 0.0), (3.2, 1.5), (4.6, 1.2)]


def cardinal_family(out: Path) -> Path:
    """Catmull-Rom by alpha, Cardinal by tension, through the same keys."""
    fig = Figure(900, 330)
    left = Panel(fig, (20, 50, 420, 230), (-0.3, 4.9), (-0.5, 2.1), square=True)
    right = Panel(fig, (460, 50, 420, 230), (-0.3, 4.9), (-0.5, 2.1), square=True)
    for k, alpha in enumerate((0.0, 0.5, 1.0)):
        left.curve(CatmullRom(UNEVEN, alpha=alpha), 0.0, len(UNEVEN) - 1, PALETTE[k])
    for k, tension in enumerate((-0.5, 0.0, 0.5, 0.9)):
        right.curve(Cardinal(KEYS, tension=tension), 0.0, len(KEYS) - 1, PALETTE[k])
    left.rings(UNEVEN, INK)
    right.rings(KEYS, INK)
    left.frame("CatmullRom(keys, alpha=...)")
    right.frame("Cardinal(keys, tension=...)")
    legend(fig, [(f"alpha {a}", PALETTE[k]) for k, a in enumerate((0, 0.5, 1))], (20, 295))
    items = [(f"tension {t}", PALETTE[k]) for k, t in enumerate((-0.5, 0, 0.5, 0.9))]
    legend(fig, items, (460, 295))
    fig.text(
        "uniform (0), centripetal (0.5), chordal (1); tension shortens every tangent", (20, 6)
    )
    return fig.save(out / "cardinal.png")


def kochanek_bartels(out: Path) -> Path:
    """Tension, continuity and bias of Kochanek–Bartels, each at −0.7, 0 and +0.7."""
    fig = Figure(900, 300)
    keys = KEYS[:5]
    for col, knob in enumerate(("tension", "continuity", "bias")):
        panel = Panel(fig, (20 + col * 295, 50, 275, 190), (-0.3, 3.5), (-0.5, 2.1), square=True)
        for k, value in enumerate((-0.7, 0.0, 0.7)):
            spline = KochanekBartels(keys, **{knob: value})
            panel.curve(spline, 0.0, len(keys) - 1, PALETTE[k])
        panel.rings(keys, INK)
        panel.frame(f"KochanekBartels(keys, {knob}=...)")
    legend(fig, [(f"{v:+}", PALETTE[k]) for k, v in enumerate((-0.7, 0.0, 0.7))], (20, 262))
    fig.text("one knob at a time; 0 everywhere is Catmull-Rom", (20, 6))
    return fig.save(out / "kochanek-bartels.png")


def bsplines(out: Path) -> Path:
    """B-splines of degree 1-3 on one control polygon, beside Catmull-Rom through it."""
    fig = Figure(620, 330)
    panel = Panel(fig, (20, 40, 580, 240), (-0.3, 4.9), (-0.3, 1.9), square=True)
    panel.line(KEYS, GRID, 1)
    for k, degree in enumerate((1, 2, 3)):
        spline = BSpline(KEYS, degree=degree, clamped=True)
        lo, hi = spline.domain
        panel.curve(spline, lo, hi, PALETTE[k])
    panel.curve(CatmullRom(KEYS), 0.0, len(KEYS) - 1, PALETTE[3])
    panel.rings(KEYS, INK)
    items = [("degree 1", PALETTE[0]), ("degree 2", PALETTE[1]), ("degree 3", PALETTE[2])]
    legend(fig, [*items, ("Catmull-Rom", PALETTE[3])], (20, 295))
    fig.text("clamped B-splines approach the points; Catmull-Rom passes through", (20, 8))
    return fig.save(out / "bspline.png")


def continuity(out: Path) -> Path:
    """Two Bezier segments joined three ways, each labelled with the orders tweenlib measures."""
    fig = Figure(900, 290)
    first = CubicBezier((0.0, 0.0), (0.3, 1.0), (0.8, 1.0), (1.0, 0.5))
    cases = {
        "corner": ((1.4, 0.9), (1.8, 0.0)),
        "same direction, other speed": ((1.1, 0.25), (1.8, 0.0)),
        "mirrored handle": ((1.2, 0.0), (1.8, 0.0)),
    }
    for col, (name, (c1, c2)) in enumerate(cases.items()):
        second = CubicBezier((1.0, 0.5), c1, (1.6, 0.6), c2)
        spline = BezierSpline.from_curves([first, second])
        C, G = spline.continuity()[0], spline.geometric_continuity()[0]
        panel = Panel(fig, (20 + col * 295, 50, 275, 190), (-0.1, 1.9), (-0.1, 1.1), square=True)
        panel.line([*first.points.tolist()], GRID, 1)
        panel.line([*second.points.tolist()], GRID, 1)
        panel.curve(spline, 0.0, 2.0, PALETTE[col])
        panel.rings([*first.points.tolist(), c1, c2], DIM)
        panel.frame(f"{name}: C{C}, G{G}")
    fig.text("spline.continuity() and spline.geometric_continuity() at the join", (20, 6))
    fig.text("(same direction is G1; same velocity is C1)", (20, 262), size=16, color=DIM)
    return fig.save(out / "continuity.png")


def arc_length(out: Path) -> Path:
    """Twenty samples evenly in spline_t beside twenty evenly in distance."""
    fig = Figure(900, 280)
    spline = CatmullRom(KEYS, alpha=0.5)
    for col, by in enumerate(("t", "distance")):
        panel = Panel(fig, (20 + col * 445, 40, 425, 200), (-0.3, 4.9), (-0.3, 1.9), square=True)
        panel.curve(spline, 0.0, len(KEYS) - 1, GRID)
        panel.dots(spline.sample(25, by=by).tolist(), PALETTE[col], 4)
        panel.frame(f'spline.sample(25, by="{by}")')
    fig.text("equal steps of t bunch up where the keys do; equal distances do not", (20, 6))
    return fig.save(out / "arc-length.png")


def colour_ramps(out: Path) -> Path:
    """Blends between colour pairs in every space of ``SPACES`` (tweenlib's ``lerp_color``)."""
    pairs = [
        ((255, 0, 0), (0, 255, 0)),
        ((0, 0, 255), (255, 255, 0)),
        ((255, 255, 255), (0, 0, 0)),
    ]
    width, row_h = 260, 34
    fig = Figure(130 + len(pairs) * (width + 20), 40 + len(SPACES) * (row_h + 10))
    for row, space in enumerate(SPACES):
        y = 40 + row * (row_h + 10)
        fig.text(space, (20, y + 8))
        for col, (a, b) in enumerate(pairs):
            x = 110 + col * (width + 20)
            for i in range(width):
                colour = lerp_color(a, b, i / (width - 1), space=space)
                rect = ((x + i) * SCALE, y * SCALE, SCALE, row_h * SCALE)
                pygame.draw.rect(fig.surface, colour, rect)
    fig.text("lerp_color(a, b, t, space=...) for t from 0 to 1", (20, 8))
    return fig.save(out / "colour-ramps.png")


def time_model(out: Path) -> Path:
    """A yoyo tween updated at 60, 13 and 3 frames a second: every frame lands on one curve."""
    fig = Figure(620, 330)
    panel = Panel(fig, (50, 40, 540, 230), (0, 3.0), (-0.1, 1.2))
    reference = Tween(0.0, 1.0, 1.0, "out_bounce", repeat=2, yoyo=True)
    times = np.linspace(0.0, 3.0, 600)
    panel.line([(t, reference.value_at(t)) for t in times], GRID, 2)
    for k, fps in enumerate((60, 13, 3)):
        tween = Tween(0.0, 1.0, 1.0, "out_bounce", repeat=2, yoyo=True)
        clock, points = 0.0, []
        while clock < 3.0:
            dt = 1.0 / fps
            tween.update(dt)
            clock += dt
            points.append((min(clock, 3.0), tween.value))
        panel.dots(points, PALETTE[k], 2.5 + k)
    legend(fig, [(f"{fps} fps", PALETTE[k]) for k, fps in enumerate((60, 13, 3))], (50, 295))
    fig.text("Tween(0, 1, 1, 'out_bounce', repeat=2, yoyo=True): update(dt) at any rate", (20, 8))
    return fig.save(out / "time-model.png")


def step_toward(out: Path) -> Path:
    """Four steppers chasing a goal that jumps from 1 to 0.3 at t = 1.2 s, at 60 fps."""
    fig = Figure(620, 330)
    panel = Panel(fig, (50, 40, 540, 230), (0, 2.5), (-0.1, 1.3))
    dt, steps = 1 / 60, 150
    goal = [1.0 if i * dt < 1.2 else 0.3 for i in range(steps)]
    panel.line([(i * dt, g) for i, g in enumerate(goal)], GRID, 2)
    damp, spring = SmoothDamp(0.0, smooth_time=0.25), Spring(0.0, 1.0, 120.0, 8.0)
    x_approach = x_move = 0.0
    lines: list[list[tuple[float, float]]] = [[(0.0, 0.0)] for _ in range(4)]
    for i, g in enumerate(goal):
        x_approach = approach(x_approach, g, dt, half_life=0.15)
        x_move = move_toward(x_move, g, 1.5 * dt)
        values = (x_approach, x_move, damp.update(dt, g), spring.update(dt, g))
        for line, value in zip(lines, values, strict=True):
            line.append(((i + 1) * dt, value))
    names = ("approach", "move_toward", "SmoothDamp", "Spring (under-damped)")
    for k, line in enumerate(lines):
        panel.line(line, PALETTE[k])
    legend(fig, [(n, PALETTE[k]) for k, n in enumerate(names)], (50, 295))
    fig.text("step toward a goal that moves (grey): no duration, no restart", (20, 8))
    return fig.save(out / "step-toward.png")


FIGURES: tuple[Callable[[Path], Path], ...] = (
    easings_grid,
    de_casteljau,
    hermite_basis,
    hermite_to_bezier,
    cardinal_family,
    kochanek_bartels,
    bsplines,
    continuity,
    arc_length,
    colour_ramps,
    time_model,
    step_toward,
)


def main(argv: Sequence[str] | None = None) -> int:
    """Write every figure to ``argv[0]`` (default ``docs/figures``) and print the paths."""
    args = list(sys.argv[1:] if argv is None else argv)
    out = Path(args[0]) if args else OUT
    pygame.font.init()
    for draw in FIGURES:
        print(f"  {draw(out)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
