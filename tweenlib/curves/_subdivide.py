"""Subdivision of pairs of Bezier pieces toward where they may meet (internal).

The first stage of :mod:`tweenlib.curves.intersect` (the maths and sources are in its
docstring): pieces are ``(N, degree + 1, 2)`` control-point arrays with ``(N, 2)``
parameter intervals; every step works on all pairs at once.

>>> import numpy as np
>>> left, right = halves(np.array([[[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]]))
>>> left[0].tolist(), right[0].tolist()
([[0.0, 0.0], [0.5, 1.0], [1.0, 1.0]], [[1.0, 1.0], [1.5, 1.0], [2.0, 0.0]])
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tweenlib.typing import FloatArray

__all__ = [
    "CLEAN",
    "COARSE",
    "FLAT_RTOL",
    "MAX_DEPTH",
    "MAX_PAIRS",
    "OverlapError",
    "Seed",
    "chord_crossing",
    "fat_lines_meet",
    "flat_masks",
    "halves",
    "one_crossing",
    "pair_up",
    "seeds",
    "split_at",
    "split_unless",
]

#: Subdivision stops when every control point is this close to its chord (× size), or,
#: for pieces whose tangent cones are apart (every edge of one turns the same way to every
#: edge of the other, |sin| > CLEAN), within COARSE × the chord's length.
FLAT_RTOL = 1e-7
COARSE = 0.02
CLEAN = 0.05
#: Halvings at most, and flat pairs beyond which the curves must overlap.
MAX_DEPTH = 60
MAX_PAIRS = 4096


def halves(P: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Both halves of every piece in ``P`` (N, k, 2) by de Casteljau at 1/2 (exact)."""
    k = P.shape[1]
    left, right = np.empty_like(P), np.empty_like(P)
    cur = P
    for r in range(k):
        left[:, r] = cur[:, 0]
        right[:, k - 1 - r] = cur[:, -1]
        cur = 0.5 * (cur[:, :-1] + cur[:, 1:])
    return left, right


def flat_masks(P: FloatArray, ftol: float) -> tuple[Any, Any]:
    """``(flat, nearly)`` masks: every control point within ``ftol`` of the chord, or
    within ``COARSE`` of the chord's own length (straight enough to seed a clean
    crossing)."""
    chord = P[:, -1] - P[:, 0]
    w = P[:, 1:-1] - P[:, :1]
    length = np.hypot(chord[:, 0], chord[:, 1])
    cross = np.abs(chord[:, None, 0] * w[..., 1] - chord[:, None, 1] * w[..., 0])
    safe = np.where(length > 0.0, length, 1.0)
    far = np.where(length[:, None] > 0.0, cross / safe[:, None], np.hypot(w[..., 0], w[..., 1]))
    dist = far.max(axis=1) if P.shape[1] > 2 else np.zeros(P.shape[0])
    return dist <= ftol, (dist <= COARSE * length) & (length > 0.0)


def one_crossing(A: FloatArray, B: FloatArray) -> Any:
    """Pairs that cross at most once: every control-polygon edge of A turns the same way,
    strictly, to every edge of B, so the tangent cones (the hodographs' hulls) are apart
    and A' × B' never vanishes (Sederberg & Meyers, "Loop detection in surface patch
    intersections", CAGD 5, 1988)."""
    ea, eb = np.diff(A, axis=1), np.diff(B, axis=1)
    cross = ea[:, :, None, 0] * eb[:, None, :, 1] - ea[:, :, None, 1] * eb[:, None, :, 0]
    na, nb = np.hypot(ea[..., 0], ea[..., 1]), np.hypot(eb[..., 0], eb[..., 1])
    floor = CLEAN * na[:, :, None] * nb[:, None, :]
    return np.all(cross > floor, axis=(1, 2)) | np.all(cross < -floor, axis=(1, 2))


#: A seed: ``(s, t)`` and the flat pair it came from (pieces and parameter intervals).
Seed = tuple[float, float, FloatArray, FloatArray, FloatArray, FloatArray]


def seeds(
    A: FloatArray, B: FloatArray, ia: FloatArray, ib: FloatArray, ftol: float, slack: float
) -> list[Seed]:
    """Parameter pairs near which pieces ``A[k]`` (at ``ia[k]``) and ``B[k]`` may meet.

    ``ia``/``ib`` are (N, 2) parameter intervals. Overlapping boxes are halved until both
    pieces are flat (within ``ftol``), then the chords give the seed.
    """
    seeds: list[Seed] = []
    for _ in range(MAX_DEPTH):
        if A.shape[0] == 0:
            break
        keep = np.all(
            (A.min(axis=1) <= B.max(axis=1) + slack) & (B.min(axis=1) <= A.max(axis=1) + slack),
            axis=1,
        )
        keep[keep] = fat_lines_meet(A[keep], B[keep], slack)
        A, B, ia, ib = A[keep], B[keep], ia[keep], ib[keep]
        if A.shape[0] > MAX_PAIRS:
            raise OverlapError
        (fa, ca), (fb, cb) = flat_masks(A, ftol), flat_masks(B, ftol)
        done = (fa & fb) | (ca & cb & one_crossing(A, B))
        for k in np.flatnonzero(done):
            s, t = chord_crossing(A[k], B[k])
            lo_a, hi_a, lo_b, hi_b = ia[k].tolist() + ib[k].tolist()
            seeds.append(
                (lo_a + s * (hi_a - lo_a), lo_b + t * (hi_b - lo_b), A[k], B[k], ia[k], ib[k])
            )
        todo = ~done
        A, B, ia, ib, fa, fb = A[todo], B[todo], ia[todo], ib[todo], fa[todo], fb[todo]
        A, ia = split_unless(A, ia, fa)
        B, ib = split_unless(B, ib, fb)
        # every half of A against every half of B (a flat piece stays whole: one "half")
        A, B, ia, ib = pair_up(A, ia, B, ib, fa, fb)
    return seeds


def fat_lines_meet(A: FloatArray, B: FloatArray, slack: float) -> Any:
    """False where the pieces are certainly apart: each piece lies in the band between
    the lines parallel to its chord through its farthest control points on either side
    (a "fat line", Sederberg & Nishita 1990); a pair whose other piece's control points all
    lie beyond one edge of the band cannot meet."""
    return _outside(A, B, slack) & _outside(B, A, slack)


def _outside(P: FloatArray, Q: FloatArray, slack: float) -> Any:
    chord = P[:, -1] - P[:, 0]
    normal = np.column_stack([-chord[:, 1], chord[:, 0]])
    length = np.hypot(normal[:, 0], normal[:, 1])
    normal /= np.where(length > 0.0, length, 1.0)[:, None]
    dp = np.einsum("nkd,nd->nk", P - P[:, :1], normal)
    dq = np.einsum("nkd,nd->nk", Q - P[:, :1], normal)
    apart = (dq.max(axis=1) < dp.min(axis=1) - slack) | (dq.min(axis=1) > dp.max(axis=1) + slack)
    return ~(apart & (length > 0.0))


def split_unless(P: FloatArray, iv: FloatArray, flat: Any) -> tuple[FloatArray, FloatArray]:
    """Halves of the pieces that are not flat; flat pieces kept (as both "halves")."""
    left, right = halves(P)
    left[flat], right[flat] = P[flat], P[flat]
    mid = 0.5 * (iv[:, 0] + iv[:, 1])
    ivl = np.column_stack([iv[:, 0], np.where(flat, iv[:, 1], mid)])
    ivr = np.column_stack([np.where(flat, iv[:, 0], mid), iv[:, 1]])
    return np.stack([left, right]), np.stack([ivl, ivr])


def pair_up(
    A: FloatArray, ia: FloatArray, B: FloatArray, ib: FloatArray, fa: Any, fb: Any
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """The four (or two, or one) child pairs of each pair, without duplicate flat halves."""
    outs: list[tuple[FloatArray, FloatArray, FloatArray, FloatArray]] = []
    for x in (0, 1):
        for y in (0, 1):
            use = np.ones(fa.shape[0], dtype=bool)
            if x == 1:
                use &= ~fa
            if y == 1:
                use &= ~fb
            outs.append((A[x][use], B[y][use], ia[x][use], ib[y][use]))
    return tuple(np.concatenate([o[j] for o in outs]) for j in range(4))  # type: ignore[return-value]


def chord_crossing(P: FloatArray, Q: FloatArray) -> tuple[float, float]:
    """Where the chords of two flat pieces cross, clipped to [0, 1]; midpoints if parallel."""
    a0, a1, b0, b1 = P[0], P[-1], Q[0], Q[-1]
    da, db, w = a1 - a0, b1 - b0, b0 - a0
    det = float(da[0] * (-db[1]) + db[0] * da[1])
    if abs(det) <= 1e-12 * float(np.hypot(*da) * np.hypot(*db)) or det == 0.0:
        return 0.5, 0.5
    s = float(w[0] * (-db[1]) + db[0] * w[1]) / det
    t = float(da[0] * w[1] - da[1] * w[0]) / det
    return min(max(s, 0.0), 1.0), min(max(t, 0.0), 1.0)


class OverlapError(Exception):
    """The curves run along each other: their intersections are not isolated points."""


def split_at(P: FloatArray, w: float) -> tuple[FloatArray, FloatArray]:
    """De Casteljau split of one piece at local ``w``."""
    layers = [P]
    while layers[-1].shape[0] > 1:
        q = layers[-1]
        layers.append((1.0 - w) * q[:-1] + w * q[1:])
    return np.array([q[0] for q in layers]), np.array([q[-1] for q in reversed(layers)])
