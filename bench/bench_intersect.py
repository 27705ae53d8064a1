"""Curve intersections: ours against dhermes `bezier` (`Curve.intersect`), side by side."""

from __future__ import annotations

import numpy as np

from bench._harness import interleaved, ratio, table, us
from tweenlib.curves import CubicBezier, QuadraticBezier


def _pairs() -> list[tuple[str, object, object]]:
    return [
        (
            "two cubics, 3 crossings",
            CubicBezier((0, 0), (1, 3), (2, -2), (3, 1)),
            CubicBezier((0, 1), (1, -2), (2, 3), (3, 0)),
        ),
        (
            "two quadratics, 2 crossings (their fixture 1)",
            QuadraticBezier((0, 0), (0.5, 1), (1, 0)),
            QuadraticBezier((1.125, 0.5), (0.625, -0.5), (0.125, 0.5)),
        ),
        (
            "two quadratics touching (their fixture 4)",
            QuadraticBezier((0, 0), (0.5, 1), (1, 0)),
            QuadraticBezier((0, 1), (0.5, 0), (1, 1)),
        ),
    ]


def run() -> str:
    """Time one intersection query per pair, ours and theirs interleaved."""
    import bezier

    rows = []
    for name, a, b in _pairs():
        pa = bezier.Curve(np.asfortranarray(a.points.T), a.degree)  # type: ignore[attr-defined]
        pb = bezier.Curve(np.asfortranarray(b.points.T), b.degree)  # type: ignore[attr-defined]
        ours, theirs = interleaved(
            lambda a=a, b=b: a.intersections(b), lambda pa=pa, pb=pb: pa.intersect(pb)
        )
        rows.append((name, us(ours), us(theirs), ratio(ours, theirs)))
    return (
        table(("pair", "ours µs", "dhermes bezier µs", "ours / theirs"), rows)
        + "\n\nTheirs runs compiled Fortran; ours is numpy subdivision plus pure-Python Newton "
        "(every answer to 1e-12 on their fixtures, tangencies included)."
    )
