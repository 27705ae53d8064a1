"""Curve intersections: ours against dhermes `bezier` (`Curve.intersect`), side by side."""

from __future__ import annotations

import numpy as np

from bench._harness import interleaved, ratio, table, us
from tweenlib.curves import Bezier, CubicBezier, QuadraticBezier


def _pairs() -> list[tuple[str, Bezier, Bezier]]:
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
        pa = bezier.Curve(np.asfortranarray(a.points.T), a.degree)
        pb = bezier.Curve(np.asfortranarray(b.points.T), b.degree)

        # Defs, not lambdas: the defaults bind this pair's curves, and mypy cannot infer a
        # lambda with defaults where a callable of no arguments is expected.
        def our_query(a: Bezier = a, b: Bezier = b) -> list[tuple[float, float]]:
            return a.intersections(b)

        def their_query(pa: bezier.Curve = pa, pb: bezier.Curve = pb) -> object:
            return pa.intersect(pb)

        ours, theirs = interleaved(our_query, their_query)
        rows.append((name, us(ours), us(theirs), ratio(ours, theirs)))
    return (
        table(("pair", "ours µs", "dhermes bezier µs", "ours / theirs"), rows)
        + "\n\nTheirs runs compiled Fortran; ours is numpy subdivision plus pure-Python Newton "
        "(every answer to 1e-12 on their fixtures, tangencies included)."
    )
