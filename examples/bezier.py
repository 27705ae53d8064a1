"""Scene 3, Bezier construction: linear, quadratic and cubic built from lerps (de Casteljau).

With ``s = 1 − t`` and one knob ``t`` for every lerp at once:

- linear: ``P = sA + tB``;
- quadratic: ``E = sA + tB``, ``F = sB + tC``, ``P = sE + tF`` (= ``s²A + 2stB + t²C``);
- cubic: ``E, F, G`` on ``AB, BC, CD``, ``Q = sE + tF``, ``R = sF + tG``, ``P = sQ + tR``.

The construction is drawn with :func:`tweenlib.lerp`; the curve and its dot ``P`` come from
:mod:`tweenlib.curves`, so the two meeting is a visual check. The quadratic can also be
dragged by its halfway point ``H``: ``B = 2H − M`` with ``M = (A + C)/2``
(:meth:`QuadraticBezier.through`).

Run: ``python -m examples.bezier``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from itertools import pairwise

import numpy as np
import pygame

from examples._draw import dot, label, line
from examples._scene import DIM, Scene, run
from examples._widgets import DragPoints, Knob
from tweenlib import lerp
from tweenlib.curves import Bezier, CubicBezier, LinearBezier, QuadraticBezier
from tweenlib.pygame_glue import draw_curve

Point = tuple[float, float]
#: A Bezier class of fixed degree: it takes its control points as separate arguments.
BezierKind = Callable[..., Bezier]
HULL = (80, 86, 104)
CURVE_DIM = (60, 90, 130)
TRACE = (110, 190, 255)
FIRST = (120, 220, 140)  # E, F, G
SECOND = (90, 210, 230)  # Q, R
P_COLOR = (240, 200, 90)
H_COLOR = (255, 120, 200)


def lerps(points: Sequence[Point], t: float) -> list[Point]:
    """One level of de Casteljau: the lerp of each neighbouring pair at ``t``."""
    return [lerp(a, b, t) for a, b in pairwise(points)]


class BezierScene(Scene):
    """Three panels; the knob drives every lerp; all control points (and H) drag."""

    title = "3 bezier: curves built from lerps (one t for all)"
    help = "drag t (Space: auto-sweep) · drag A B C D · drag H: quadratic through H · Esc: back"

    def __init__(self) -> None:
        super().__init__()
        self.knob = Knob((40, 60, 880, 12))
        self.linear = DragPoints([(50.0, 470.0), (260.0, 190.0)])
        self.quad = DragPoints([(340.0, 480.0), (450.0, 150.0), (610.0, 460.0)])
        self.cubic = DragPoints([(670.0, 480.0), (680.0, 170.0), (900.0, 160.0), (920.0, 470.0)])
        hx, hy = QuadraticBezier(*self.quad.as_tuples())(0.5)
        self.halfway = DragPoints([(hx, hy)])
        self.curves: dict[tuple[BezierKind, tuple[Point, ...]], Bezier] = {}

    def event(self, ev: pygame.event.Event) -> None:
        """The knob first, then H, then the control points."""
        if self.knob.event(ev):
            return
        if self.halfway.event(ev) or self.halfway.held is not None:
            self.reshape_through_h()
            return
        if self.quad.event(ev):
            self.halfway.points[0] = list(QuadraticBezier(*self.quad.as_tuples())(0.5))
        self.linear.event(ev)
        self.cubic.event(ev)

    def reshape_through_h(self) -> None:
        """Move the quadratic's guide point B so the curve passes through H at t = 0.5."""
        a, _, c = self.quad.as_tuples()
        curve = QuadraticBezier.through(a, self.halfway.as_tuples()[0], c)
        self.quad.points[1] = [float(v) for v in curve.points[1]]

    def update(self, dt: float) -> None:
        """Advance the clock and the knob's sweep."""
        super().update(dt)
        self.knob.update(dt)

    def draw(self, surface: pygame.Surface) -> None:
        """The knob and the three constructions."""
        super().draw(surface)
        t = self.knob.value
        self.knob.draw(surface, self.small)
        panels: tuple[tuple[BezierKind, DragPoints], ...] = (
            (LinearBezier, self.linear),
            (QuadraticBezier, self.quad),
            (CubicBezier, self.cubic),
        )
        for kind, pts in panels:
            self.construct(surface, self.curve(kind, pts), pts, t)
        self.draw_halfway(surface)

    def curve(self, kind: BezierKind, pts: DragPoints) -> Bezier:
        """The curve through ``pts``, rebuilt only after a drag (its arc table is reused)."""
        key = (kind, tuple(pts.as_tuples()))
        if key not in self.curves:
            self.curves = {k: c for k, c in self.curves.items() if k[0] is not kind}
            self.curves[key] = kind(*pts.as_tuples())
        return self.curves[key]

    def construct(self, surface: pygame.Surface, curve: Bezier, pts: DragPoints, t: float) -> None:
        """Hull, curve (dim) and its trace up to ``t``, each lerp level, and P."""
        ctrl = pts.as_tuples()
        for a, b in pairwise(ctrl):
            line(surface, a, b, HULL, 1)
        draw_curve(surface, curve, CURVE_DIM, 2, points=False)
        if t > 0.0:
            trace = curve(np.linspace(0.0, t, 64)).tolist()
            pygame.draw.lines(surface, TRACE, False, trace, 3)
        names = iter(("EFG"[: len(ctrl) - 1], "QR"))
        level = lerps(ctrl, t)
        while len(level) > 1:
            color = FIRST if len(level) == len(ctrl) - 1 else SECOND
            for a, b in pairwise(level):
                line(surface, a, b, color, 2)
            for name, p in zip(next(names), level, strict=True):
                dot(surface, p, color, 5)
                label(surface, self.small, name, p, color)
            level = lerps(level, t)
        P = curve(t)
        dot(surface, P, P_COLOR, 7)
        label(surface, self.small, "P", P, P_COLOR, (9, 2))
        pts.draw(surface, self.small, "ABCD")
        kind = type(curve).__name__.replace("Bezier", "")
        self.text(surface, kind.lower(), (ctrl[0][0], 96), color=DIM)

    def draw_halfway(self, surface: pygame.Surface) -> None:
        """H on the quadratic, M between A and C, and the guide line M → H → B."""
        a, b, c = self.quad.as_tuples()
        m = lerp(a, c, 0.5)
        h = self.halfway.as_tuples()[0]
        line(surface, m, b, H_COLOR, 1)
        dot(surface, m, H_COLOR, 3)
        label(surface, self.small, "M", m, H_COLOR, (6, 2))
        self.halfway.draw(surface, self.small, ("H: B = 2H - M",))
        dot(surface, h, H_COLOR, 3)


SCENE = BezierScene


def main(argv: Sequence[str] | None = None) -> int:
    """Run the Bezier construction scene (see ``--help`` for the shared options)."""
    return run(BezierScene, argv)


if __name__ == "__main__":
    raise SystemExit(main())
