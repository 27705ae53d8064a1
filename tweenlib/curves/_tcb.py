"""Kochanek–Bartels velocities on arrays: the pure layer of :mod:`tweenlib.curves.cardinal`.

Internal: arrays in, arrays out, inputs trusted (the classes validate them). The formulas,
their sources and the conventions (which velocity is incoming, the Barry–Goldman spacing,
the end conditions) are stated in :mod:`tweenlib.curves.cardinal`.
"""

from __future__ import annotations

import numpy as np

from tweenlib.typing import FloatArray

__all__ = ["ENDS", "kb_velocities", "spacing"]

#: The end conditions an open spline of the cardinal family accepts.
ENDS = ("zero", "natural", "reflect", "clamped")


def _padded_chords(P: FloatArray, closed: bool) -> FloatArray:
    """The chords ``Q[k+1] − Q[k]`` of ``P`` padded with one neighbour before and after
    (wrapped, or the reflected phantoms ``2P[0] − P[1]`` and ``2P[−1] − P[−2]``), shape
    ``(n + 1, dim)``. Taken from differences of the given points only: a phantom point far
    from the origin would carry its rounding ``|P|·eps`` into every velocity near the end.
    """
    d = np.diff(P, axis=0)
    if closed:
        wrap = (P[0] - P[-1])[None]
        return np.concatenate([wrap, d, wrap])
    return np.concatenate([d[:1], d, d[-1:]])


def _spans(P: FloatArray, closed: bool) -> FloatArray:
    """``S_i = Q[i+1] − Q[i−1]`` on the padded points, ``(n, dim)``: one subtraction of given
    points inside, twice the end chord at a reflected end."""
    if closed:
        return np.roll(P, -1, axis=0) - np.roll(P, 1, axis=0)
    S = np.empty_like(P)
    S[1:-1] = P[2:] - P[:-2]
    S[0] = 2.0 * (P[1] - P[0])
    S[-1] = 2.0 * (P[-1] - P[-2])
    return S


def spacing(P: FloatArray, alpha: float) -> FloatArray:
    """Knot spacings ``Δ_i = |P[i+1] − P[i]|^alpha`` between consecutive rows of ``P``.

    ``P`` has shape ``(n, dim)``; the result has shape ``(n − 1,)``. ``alpha = 0`` gives
    exact ones (uniform), also across repeated points.

    >>> spacing(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0]]), 0.5).tolist()
    [2.23606797749979, 1.0]
    """
    return _chord_spacing(np.diff(P, axis=0), alpha)


def _chord_spacing(chords: FloatArray, alpha: float) -> FloatArray:
    """``|chord|^alpha`` per row (exact ones for ``alpha = 0``)."""
    if alpha == 0.0:
        return np.ones(len(chords))
    length = np.sqrt(np.sum(chords**2, axis=1))
    return np.asarray(length**alpha, dtype=np.float64)


def _coefficients(
    tension: FloatArray, continuity: FloatArray, bias: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    """Per-point TCB factors: ``(1−T)`` and the four ``(1±B)(1±C)`` products."""
    k = 1.0 - tension
    a_out = (1.0 + bias) * (1.0 + continuity)
    b_out = (1.0 - bias) * (1.0 - continuity)
    a_in = (1.0 + bias) * (1.0 - continuity)
    b_in = (1.0 - bias) * (1.0 + continuity)
    return k, a_out, b_out, a_in, b_in


def _uniform(
    C: FloatArray, S: FloatArray, k: FloatArray, a: FloatArray, b: FloatArray
) -> FloatArray:
    """``k·(a·d0 + b·d1)/2`` for every point, from the padded chords ``C`` and spans ``S``.

    Written as ``k·(((a+b)/2)·S + ((a−b)/2)·(d0 − d1))/2`` with ``S = P[i+1] − P[i−1]``:
    the same number in exact arithmetic, and at ``a = b = 1`` it is Catmull-Rom's ``S/2`` to
    the last bit (so T = C = B = 0 is Catmull-Rom exactly, and T alone is Cardinal).
    """
    d0, d1 = C[:-1], C[1:]
    mean, half_gap = (a + b) * 0.5, (a - b) * 0.5
    return k[:, None] * (0.5 * (mean[:, None] * S + half_gap[:, None] * (d0 - d1)))


def _safe_slopes(chords: FloatArray, D: FloatArray) -> FloatArray:
    """``chords`` divided by their spacings ``D``; a zero spacing gives a zero slope."""
    out = np.zeros_like(chords)
    np.divide(chords, D[:, None], out=out, where=D[:, None] > 0.0)
    return out


def _nonuniform(
    C: FloatArray, D: FloatArray, k: FloatArray, coeffs: tuple[FloatArray, ...]
) -> tuple[FloatArray, FloatArray]:
    """Outgoing and incoming local velocities of every point from the padded chords ``C``
    and their spacings ``D`` (Barry–Goldman)."""
    a_out, b_out, a_in, b_in = coeffs
    slopes = _safe_slopes(C, D)
    D0, D1, s0, s1 = D[:-1], D[1:], slopes[:-1], slopes[1:]
    total = D0 + D1
    w0 = np.full_like(total, 0.5)
    w1 = np.full_like(total, 0.5)
    np.divide(D1, total, out=w0, where=total > 0.0)
    np.divide(D0, total, out=w1, where=total > 0.0)
    m_out = k[:, None] * ((a_out * w0)[:, None] * s0 + (b_out * w1)[:, None] * s1)
    m_in = k[:, None] * ((a_in * w0)[:, None] * s0 + (b_in * w1)[:, None] * s1)
    return m_out * D1[:, None], m_in * D0[:, None]


def kb_velocities(
    P: FloatArray,
    tension: FloatArray,
    continuity: FloatArray,
    bias: FloatArray,
    *,
    alpha: float = 0.0,
    closed: bool = False,
    ends: str = "zero",
    end_velocities: tuple[FloatArray, FloatArray] | None = None,
    spacings: FloatArray | None = None,
) -> tuple[FloatArray, FloatArray]:
    """Kochanek–Bartels ``(outgoing, incoming)`` velocities in local segment units.

    ``P`` is ``(n, dim)``; ``tension``, ``continuity``, ``bias`` are ``(n,)``. Both results
    are ``(n, dim)``: ``outgoing[i]`` leaves ``P[i]`` at the start of segment ``i``,
    ``incoming[i]`` arrives at ``P[i]`` at the end of segment ``i − 1``; formulas in
    :mod:`tweenlib.curves.cardinal`. Open splines: ``incoming[0] = outgoing[0]`` and
    ``outgoing[n−1] = incoming[n−1]`` (no segment uses them). Inputs are trusted (the
    classes validate them). ``spacings`` (the ``n − 1`` durations of the segments, ``n``
    closed; from keyframe times) replace ``|chord|^alpha`` as the knot spacings.

    >>> P = np.array([[0.0], [1.0], [4.0]])
    >>> z = np.zeros(3)
    >>> out, inc = kb_velocities(P, z, z, z)
    >>> out.ravel().tolist(), inc.ravel().tolist()
    ([0.0, 2.0, 0.0], [0.0, 2.0, 0.0])
    """
    k, a_out, b_out, a_in, b_in = _coefficients(tension, continuity, bias)
    C = _padded_chords(P, closed)
    coeffs = (a_out, b_out, a_in, b_in)
    if spacings is not None:  # the wrap (closed) or the phantoms' spacing beside them (open)
        ends_pad = [spacings[-1:], spacings] if closed else [spacings[:1], spacings, spacings[-1:]]
        out, inc = _nonuniform(C, np.concatenate(ends_pad), k, coeffs)
    elif alpha == 0.0:
        S = _spans(P, closed)
        out, inc = _uniform(C, S, k, a_out, b_out), _uniform(C, S, k, a_in, b_in)
    else:
        out, inc = _nonuniform(C, _chord_spacing(C, alpha), k, coeffs)
    if not closed:
        _apply_ends(P, out, inc, ends, end_velocities)
    return out, inc


def _apply_ends(
    P: FloatArray,
    out: FloatArray,
    inc: FloatArray,
    ends: str,
    end_velocities: tuple[FloatArray, FloatArray] | None,
) -> None:
    """Overwrite the first outgoing and last incoming velocity by the end condition."""
    if ends == "zero":
        out[0] = 0.0
        inc[-1] = 0.0
    elif ends == "natural":
        first, last = P[1] - P[0], P[-1] - P[-2]
        if len(P) == 2:  # both ends free: P'' = 0 at both ends is the straight chord
            out[0], inc[-1] = first, last
        else:
            out[0] = (3.0 * first - inc[1]) * 0.5
            inc[-1] = (3.0 * last - out[-2]) * 0.5
    elif ends == "clamped":
        assert end_velocities is not None
        out[0], inc[-1] = end_velocities
    inc[0], out[-1] = out[0], inc[-1]  # "reflect" keeps the phantom-point formula
