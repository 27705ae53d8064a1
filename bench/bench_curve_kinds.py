"""The new curve kinds against the peer a user would pick, side by side in one run.

``NaturalCubic`` against scipy ``CubicSpline(bc_type="natural")``, ``MonotoneCubic``
(method ``"pchip"``) against scipy ``PchipInterpolator``, ``NURBS`` against geomdl's
``NURBS.Curve``, ``QuaternionSpline`` against scipy ``RotationSpline``: construction, one
point at a float (one sprite) and many points in one call, all by the keyframe time (or the
knot parameter), plus the accuracy each agrees to. Ratios are ours / theirs (below 1: we
are faster).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from bench._harness import interleaved, ratio, table, us

N_KEYS = 50
BATCH = 100_000


def _keys() -> tuple[Any, Any]:
    rng = np.random.default_rng(7)
    times = np.concatenate([[0.0], np.cumsum(rng.uniform(0.2, 2.0, N_KEYS - 1))])
    return times, np.cumsum(rng.normal(size=(N_KEYS, 2)) * 10.0, axis=0)


def _rows(name: str, ours: Any, theirs: Any, x1: float, xs: Any) -> list[list[str]]:
    """Build, one point and a batch, each ours and theirs interleaved."""
    build_o, build_t = interleaved(ours[0], theirs[0])
    o, t = ours[0](), theirs[0]()
    one_o, one_t = interleaved(lambda: ours[1](o, x1), lambda: theirs[1](t, x1))
    many_o, many_t = interleaved(lambda: ours[1](o, xs), lambda: theirs[1](t, xs), rounds=2)
    return [
        [f"{name}: build ({N_KEYS} keys)", us(build_o), us(build_t), ratio(build_o, build_t)],
        [f"{name}: one point at a float", us(one_o), us(one_t), ratio(one_o, one_t)],
        [f"{name}: {len(xs):.0e} points, one call", us(many_o), us(many_t), ratio(many_o, many_t)],
    ]


def _scipy_kinds() -> str:
    from scipy.interpolate import CubicSpline, PchipInterpolator

    from tweenlib.curves import MonotoneCubic, NaturalCubic

    T, P = _keys()
    rng = np.random.default_rng(3)
    xs = rng.uniform(T[0], T[-1], BATCH)
    x1 = float(xs[0])
    at = lambda c, x: c.at_time(x)  # noqa: E731
    call = lambda c, x: c(x)  # noqa: E731
    rows = _rows(
        "NaturalCubic",
        (lambda: NaturalCubic(P, times=T), at),
        (lambda: CubicSpline(T, P, bc_type="natural"), call),
        x1,
        xs,
    )
    rows += _rows(
        "MonotoneCubic pchip",
        (lambda: MonotoneCubic(P, times=T, method="pchip"), at),
        (lambda: PchipInterpolator(T, P), call),
        x1,
        xs,
    )
    err_n = float(
        np.abs(
            NaturalCubic(P, times=T).at_time(xs) - CubicSpline(T, P, bc_type="natural")(xs)
        ).max()
    )
    err_m = float(
        np.abs(
            MonotoneCubic(P, times=T, method="pchip").at_time(xs) - PchipInterpolator(T, P)(xs)
        ).max()
    )
    head = ["kind (2-D, non-uniform times)", "ours µs", "scipy µs", "ratio"]
    return (
        f"{table(head, rows)}\n\nSame points to {err_n:.1e} (natural) and {err_m:.1e} "
        "(pchip), max abs difference over the batch. One point is a float in, a tuple out "
        "(pure Python); scipy returns an array."
    )


def _nurbs() -> str:
    from geomdl import NURBS as GEOMDL_NURBS

    from tweenlib.curves import NURBS

    rng = np.random.default_rng(9)
    P = np.cumsum(rng.normal(size=(N_KEYS, 2)) * 10.0, axis=0)
    w = rng.uniform(0.3, 3.0, N_KEYS)

    def theirs() -> Any:
        g = GEOMDL_NURBS.Curve()
        g.degree = 3
        g.ctrlptsw = np.column_stack([P * w[:, None], w]).tolist()
        g.knotvector = np.concatenate(
            [[0.0] * 3, np.linspace(0.0, 1.0, N_KEYS - 2), [1.0] * 3]
        ).tolist()
        return g

    kv = theirs().knotvector

    def ours() -> NURBS:
        return NURBS(P, w, 3, kv)

    c, g = ours(), theirs()
    xs = rng.uniform(0.0, 1.0, 10_000)
    ss = c.spline_param(xs)
    s1, x1 = float(ss[0]), float(xs[0])
    build_o, build_t = interleaved(ours, theirs)
    one_o, one_t = interleaved(lambda: c(s1), lambda: g.evaluate_single(x1))
    many_o, many_t = interleaved(lambda: c(ss), lambda: g.evaluate_list(xs.tolist()), rounds=1)
    err = float(np.abs(c(ss) - np.array(g.evaluate_list(xs.tolist()))).max())
    circle = NURBS.circle((3.0, -1.0), 2.0)
    length_o = interleaved(lambda: NURBS.circle((3.0, -1.0), 2.0).length, rounds=1)[0]
    rows = [
        ["build (50 control points, cubic)", us(build_o), us(build_t), ratio(build_o, build_t)],
        ["one point at a float", us(one_o), us(one_t), ratio(one_o, one_t)],
        [f"{len(xs):.0e} points, one call", us(many_o), us(many_t), ratio(many_o, many_t)],
    ]
    head = ["NURBS", "ours µs", "geomdl µs", "ratio"]
    return (
        f"{table(head, rows)}\n\nSame points to {err:.1e} (max abs difference). "
        f"`NURBS.circle(c, 2).length` (build and arc table) takes {us(length_o)} µs and is "
        f"2π·2 to {abs(circle.length - 4 * math.pi) / (4 * math.pi):.1e} relative."
    )


def _quaternions() -> str:
    from scipy.spatial.transform import Rotation, RotationSpline

    from tweenlib.curves import QuaternionSpline

    T, _ = _keys()
    keys = Rotation.random(N_KEYS, random_state=4)
    wxyz = np.roll(keys.as_quat(), 1, axis=1)
    rng = np.random.default_rng(5)
    xs = rng.uniform(T[0], T[-1], 10_000)
    rows = []
    for method in ("squad", "catmull-rom"):
        rows += _rows(
            f"QuaternionSpline {method}",
            (
                lambda m=method: QuaternionSpline(wxyz, times=T, method=m),
                lambda c, x: c.at_time(x),
            ),
            (lambda: RotationSpline(T, keys), lambda c, x: c(x)),
            float(xs[0]),
            xs,
        )
    head = ["keyed orientations", "ours µs", "scipy RotationSpline µs", "ratio"]
    return (
        f"{table(head, rows)}\n\nDifferent curves through the same keys (RotationSpline is "
        "C2 in rotation vectors): the ratio is the cost of one orientation, not agreement."
    )


def run() -> str:
    """The tables as Markdown."""
    return "\n\n".join(
        [
            "NaturalCubic and MonotoneCubic against scipy (same curves):",
            _scipy_kinds(),
            "NURBS against geomdl (same curve, cubic, clamped):",
            _nurbs(),
            "QuaternionSpline against scipy `RotationSpline` (50 keys, uneven times):",
            _quaternions(),
        ]
    )
