"""Editing curves: the maths of ``split``, ``sub``, ``reversed`` and ``join`` (arrays in, out).

The methods live on the classes (``spline.split(t)``, ``spline.reversed()``, ...); this
module holds the formulas they share, on plain arrays, with no curve class imported.

**Cutting.** A spline of ``n`` segments cut at ``spline_t = i + u`` (``0 < spline_t < n``)
gives two open splines: ``left`` runs segments ``0..i−1`` unchanged and the part ``[0, u]``
of segment ``i`` stretched to a whole unit; ``right`` the part ``[u, 1]`` of segment ``i``,
then segments ``i+1..n−1``. So ``left(s) = P(s)`` for ``s <= i``, ``left(i + w) =
P(i + u·w)``, ``right(w) = P(i + u + (1 − u)·w)`` and ``right(1 + s) = P(i + 1 + s)``. At a
knot (``u = 0``) the halves are the segments before and after it, unchanged. A closed
spline is cut open at ``spline_t = 0`` as well: its halves cover ``[0, t]`` and ``[t, n]``.

In the power basis (:mod:`tweenlib.curves._poly`) a cut is a change of parameter, not of
basis: the left part of ``P(u) = Σ c_k u^k`` has ``c_k u^k``; the right part the Taylor
coefficients at ``u``, ``d_k = Σ_{j>=k} C(j, k) c_j u^(j−k)``, times ``(1 − u)^k``. The
Taylor coefficients come from repeated synthetic division (Horner's scheme; Knuth, *The
Art of Computer Programming*, vol. 2, § 4.6.4), whose first pass is the evaluation of
``P(u)`` itself, so the halves meet at the very point ``spline(t)`` returns. Only ``d_0``
is absolute: every other coefficient is a sum of the differences the representation
keeps, so a cut far from the origin keeps the derivatives' precision.

Hermite data follow by the chain rule: the part of segment ``i`` keeps its end points and
its velocities scaled by its width (``u`` on the left, ``1 − u`` on the right); the new
knot is ``M = P(t)`` with velocity ``P'(t)`` scaled the same way. Keyframe times cut at the
time of ``t`` (linear in the segment, :mod:`tweenlib.curves._keyframes`), so ``at_time`` of
a half is ``at_time`` of the whole.

**B-splines** are cut by inserting the knot ``x`` of ``t`` until it has multiplicity ``p``
(Boehm 1980; Piegl & Tiller, *The NURBS Book*, § 5.2): the curve then passes through one
control point ``Q_{k−1}`` at ``x``, the left spline takes ``Q_0..Q_{k−1}`` with knots
``t_0..t_{k+p−1}, x`` and the right ``Q_{k−1}..`` with ``x, t_k..`` (:func:`split_knots`).

**Reversing.** ``reversed()`` traverses the same points backwards: ``P_rev(s) = P(n − s)``.
Bezier control points are read backwards; Hermite points too, each velocity negated, the
incoming one becoming the outgoing one; B-spline control points backwards with the knots
reflected ``t'_k = t_0 + t_last − t_{last−k}``; keyframe times likewise. A closed spline
keeps its start: its points are read ``P_0, P_{n−1}, …, P_1`` (:func:`reversed_order`). In
the Kochanek–Bartels formulas (:mod:`tweenlib.curves.cardinal`) swapping the two chords
and negating them maps the outgoing velocity to minus the incoming one exactly when the
tension and continuity are kept and the bias is negated.

**Joining** ``a`` then ``b`` as Bezier control points ``A_0..A_n`` (a's last segment) and
``B_0..B_n`` (b's first, one degree): a stays; b's first point moves onto a's end, ``B_0 =
A_n``, carrying its handle ``B_1`` along (C0, as a drawing program moves an anchor; nothing
moves when they already meet); then ``B_1 = B_0 + |B_1 − B_0|·T`` with ``T`` a's unit end
tangent (G1: b keeps its handle length), or ``B_1 = B_0 + A_n − A_{n−1}`` (C1: equal
velocities, ``n (A_n − A_{n−1}) = n (B_1 − B_0)``), and for C2 also
``B_2 = A_{n−2} − 4 A_{n−1} + 4 A_n`` (equal second differences; Farin, *Curves and
Surfaces for CAGD*, the chapter on composite Bezier curves). Only handles move, never b's
other knots, so b's later joins keep their continuity.
"""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np

from tweenlib._validate import END_DUST, choice, real
from tweenlib.typing import FloatArray

__all__ = [
    "CONTINUITIES",
    "Cuttable",
    "check_distances",
    "check_index",
    "cut_at",
    "hermite_halves",
    "inserted_times",
    "join_handles",
    "left_param",
    "removed_times",
    "reversed_order",
    "reversed_times",
    "split_knots",
    "split_power",
    "split_segments",
    "split_times",
    "sub_by_distance",
]

#: The join continuities :func:`join_handles` makes.
CONTINUITIES = ("C0", "G1", "C1", "C2")


def cut_at(n: int, spline_t: Any, name: str = "spline_t") -> tuple[int, float]:
    """``(i, u)`` of a cut strictly inside ``(0, n)``: segment ``i``, local ``u`` in [0, 1).

    >>> cut_at(3, 1.25)
    (1, 0.25)
    """
    x = real(name, spline_t)
    if not 0.0 < x < n:
        raise ValueError(f"{name} must be strictly inside (0, {n}) to cut there, got {spline_t!r}")
    i = int(x)
    return i, x - i


def split_power(coef: FloatArray, u: float) -> tuple[FloatArray, FloatArray]:
    """Power coefficients ``(deg + 1, dim)`` of one segment's parts ``[0, u]`` and ``[u, 1]``.

    >>> left, right = split_power(np.array([[0.0], [0.0], [1.0]]), 0.5)   # u²
    >>> left.ravel().tolist(), right.ravel().tolist()
    ([0.0, 0.0, 0.25], [0.25, 0.5, 0.25])
    """
    deg = coef.shape[0] - 1
    powers = u ** np.arange(deg + 1.0)
    left = coef * powers[:, None]
    taylor = coef.copy()
    for k in range(deg):  # synthetic division by (x − u), deg times: the Taylor coefficients
        for j in range(deg - 1, k - 1, -1):
            taylor[j] = taylor[j + 1] * u + taylor[j]
    right = taylor * ((1.0 - u) ** np.arange(deg + 1.0))[:, None]
    return left, right


def split_segments(
    coef: FloatArray, ends: FloatArray, i: int, u: float
) -> tuple[tuple[FloatArray, FloatArray], tuple[FloatArray, FloatArray]]:
    """``((coef, ends), (coef, ends))`` of the halves of a piecewise polynomial cut at ``(i, u)``.

    ``coef`` is ``(n_seg, deg + 1, dim)`` and ``ends`` ``(n_seg, dim)`` (the exact end of each
    segment); a closed spline's last segment is its wrap, so the cut opens it at 0.
    """
    if u == 0.0:
        return (coef[:i], ends[:i]), (coef[i:], ends[i:])
    lc, rc = split_power(coef[i], u)
    left = (np.concatenate([coef[:i], lc[None]]), np.concatenate([ends[:i], rc[None, 0]]))
    right = (np.concatenate([rc[None], coef[i + 1 :]]), ends[i:])
    return left, right


def split_times(times: FloatArray, i: int, u: float) -> tuple[FloatArray, FloatArray]:
    """Keyframe times ``(n + 1,)`` of the halves cut at ``(i, u)``: the cut at ``τ_i + u h_i``.

    >>> [a.tolist() for a in split_times(np.array([0.0, 1.0, 3.0]), 1, 0.5)]
    [[0.0, 1.0, 2.0], [2.0, 3.0]]
    """
    if u == 0.0:
        return times[: i + 1], times[i:]
    cut = times[i] + u * (times[i + 1] - times[i])
    if not times[i] < cut < times[i + 1]:  # u within rounding of 0 or 1: no time between
        raise ValueError(
            f"spline_t {i + u!r} is too close to a knot to cut: its time {float(cut)!r} "
            f"rounds onto the knot times ({float(times[i])!r}, {float(times[i + 1])!r})"
        )
    return np.append(times[: i + 1], cut), np.insert(times[i + 1 :], 0, cut)


def hermite_halves(
    pts: FloatArray,
    out: FloatArray,
    inc: FloatArray,
    i: int,
    u: float,
    point: FloatArray,
    velocity: FloatArray,
) -> tuple[tuple[FloatArray, FloatArray, FloatArray], tuple[FloatArray, FloatArray, FloatArray]]:
    """``(points, outgoing, incoming)`` of both halves of a Hermite spline cut at ``(i, u)``.

    ``pts``, ``out``, ``inc`` hold the ``n + 1`` knots of the ``n`` segments (a closed
    spline's first knot repeated at the end); ``point``, ``velocity`` are ``P(t)``, ``P'(t)``.
    Each half is open, so it has one velocity at each end: the entry no segment uses there
    (incoming at the start, outgoing at the end) repeats it, as in a spline the constructor
    builds, so a half whose velocities agree everywhere has equal lists.
    """
    if u == 0.0:
        left = [np.array(a[: i + 1]) for a in (pts, out, inc)]
        right = [np.array(a[i:]) for a in (pts, out, inc)]
    else:
        lo, hi = velocity * u, velocity * (1.0 - u)
        left = [
            np.concatenate([pts[: i + 1], [point]]),
            np.concatenate([out[:i], [out[i] * u, lo]]),
            np.concatenate([inc[: i + 1], [lo]]),
        ]
        right = [
            np.concatenate([[point], pts[i + 1 :]]),
            np.concatenate([[hi], out[i + 1 :]]),
            np.concatenate([[hi, inc[i + 1] * (1.0 - u)], inc[i + 2 :]]),
        ]
    for _, half_out, half_in in (left, right):
        half_in[0], half_out[-1] = half_out[0], half_in[-1]
    return (left[0], left[1], left[2]), (right[0], right[1], right[2])


def split_knots(
    knots: FloatArray, ctrl: FloatArray, p: int, x: float
) -> tuple[tuple[FloatArray, FloatArray], tuple[FloatArray, FloatArray]]:
    """``((knots, ctrl), (knots, ctrl))`` of a B-spline whose knot ``x`` (strictly inside the
    domain) has been inserted to multiplicity ``p`` (the insertion is the caller's).

    >>> (lk, lc), (rk, rc) = split_knots(np.array([0.0, 0, .5, 1, 1]), np.array([[0.0], [1], [2]]),
    ...                                  1, 0.5)
    >>> lk.tolist(), lc.ravel().tolist(), rk.tolist(), rc.ravel().tolist()
    ([0.0, 0.0, 0.5, 0.5], [0.0, 1.0], [0.5, 0.5, 1.0, 1.0], [1.0, 2.0])
    """
    k = int(np.searchsorted(knots, x, side="left"))  # the first copy of x
    left = (np.append(knots[: k + p], x), ctrl[:k])
    right = (np.insert(knots[k:], 0, x), ctrl[k - 1 :])
    return left, right


def reversed_order(n: int, closed: bool) -> Any:
    """Indices of ``n`` knots read backwards: open ``n−1..0``; closed ``0, n−1, …, 1``.

    >>> reversed_order(4, False).tolist(), reversed_order(4, True).tolist()
    ([3, 2, 1, 0], [0, 3, 2, 1])
    """
    return (-np.arange(n)) % n if closed else np.arange(n)[::-1].copy()


def reversed_times(times: FloatArray) -> FloatArray:
    """Times reflected in their span: ``τ'_k = τ_0 + τ_n − τ_{n−k}`` (``τ'_0 = τ_0`` exactly).

    >>> reversed_times(np.array([0.0, 1.0, 3.0])).tolist()
    [0.0, 2.0, 3.0]
    """
    out: FloatArray = (times[0] + times[-1]) - times[::-1]
    out[0], out[-1] = times[0], times[-1]
    return out


def check_index(index: Any, lo: int, hi: int) -> int:
    """``index`` as an int in ``[lo, hi]`` (no bools, no negative counting from the end).

    >>> check_index(2, 0, 3)
    2
    """
    if isinstance(index, bool) or not isinstance(index, (int, np.integer)):
        raise TypeError(f"index must be an integer, got {index!r}")
    if not lo <= index <= hi:
        raise ValueError(f"index must be in [{lo}, {hi}], got {index!r}")
    return int(index)


def inserted_times(times: FloatArray, index: int, time: Any, closed: bool) -> FloatArray:
    """Keyframe times with ``time`` given to a key inserted before key ``index``; it must lie
    strictly between its neighbours' times. A closed spline's times end with the time back
    at the first key; a key inserted at 0 becomes the first, so the loop's last time moves
    to ``time + period``.

    >>> inserted_times(np.array([0.0, 1.0, 3.0]), 2, 2.0, False).tolist()
    [0.0, 1.0, 2.0, 3.0]
    """
    x = real("time", time)
    if closed and index == 0:
        period = float(times[-1] - times[0])
        lo, hi, out = float(times[-2]) - period, float(times[0]), None
        if lo < x < hi:
            out = np.concatenate([[x], times[:-1], [x + period]])
    else:
        lo = float(times[index - 1]) if index > 0 else -np.inf
        hi = float(times[index]) if index < len(times) else np.inf
        out = np.insert(times, index, x) if lo < x < hi else None
    if out is None:
        raise ValueError(f"time must be strictly between {lo!r} and {hi!r} there, got {time!r}")
    return out


def removed_times(times: FloatArray, index: int, closed: bool) -> FloatArray:
    """Keyframe times without key ``index``; closed, removing key 0 makes key 1 the first and
    moves the loop's last time to ``times[1] + period``.

    >>> removed_times(np.array([0.0, 1.0, 3.0, 4.0]), 0, True).tolist()
    [1.0, 3.0, 5.0]
    """
    if closed and index == 0:
        return np.append(times[1:-1], times[1] + (times[-1] - times[0]))
    return np.delete(times, index)


class Cuttable(Protocol):
    """What :func:`sub_by_distance` needs of a curve: arc length and a ``split``."""

    @property
    def length(self) -> float: ...

    def t_at_distance(self, s: Any) -> Any: ...

    def split(self, t: Any) -> tuple[Any, Any]: ...


def check_distances(d0: Any, d1: Any, length: float) -> tuple[float, float]:
    """``(d0, d1)`` as floats with ``0 <= d0 < d1 <= length`` (end dust snapped), or raise.

    >>> check_distances(0, 2, 2.0)
    (0.0, 2.0)
    """
    a, b = real("d0", d0), real("d1", d1)
    slack = END_DUST * length
    if not -slack <= a < length:
        raise ValueError(f"d0 must be in [0, length={length!r}), got {d0!r}")
    if not 0.0 < b <= length + slack:
        raise ValueError(f"d1 must be in (0, length={length!r}], got {d1!r}")
    if not a < b:
        raise ValueError(f"d0 must be less than d1, got d0={d0!r}, d1={d1!r}")
    return max(a, 0.0), min(b, length)


def left_param(t0: float, t1: float) -> float:
    """Where ``t0 < t1`` lies on the left half of a cut at ``t1`` (see the module docstring).

    >>> left_param(0.5, 2.5), left_param(2.25, 2.5)
    (0.5, 2.5)
    """
    i = int(t1)
    u = t1 - i
    return t0 if t0 <= i or u == 0.0 else i + (t0 - i) / u


def sub_by_distance(curve: Cuttable, n: int, d0: Any, d1: Any) -> Any:
    """The part of ``curve`` (``n`` segments) between arc distances ``d0 < d1``.

    Cut at ``t_at_distance(d1)``, then the left half at ``t_at_distance(d0)`` carried onto
    it; a distance at an end needs no cut there (``sub(0, length)`` is ``curve`` itself).
    """
    a, b = check_distances(d0, d1, curve.length)
    t0, t1 = float(curve.t_at_distance(a)), float(curve.t_at_distance(b))
    piece = curve.split(t1)[0] if t1 < n else curve
    if t0 > 0.0:
        piece = piece.split(left_param(t0, t1) if t1 < n else t0)[1]
    return piece


def join_handles(
    a_end: FloatArray, b_start: FloatArray, tangent: FloatArray, continuity: str
) -> FloatArray:
    """b's first segment ``B_0..B_n`` moved to join a's last ``A_0..A_n`` (same degree ``n``)
    with ``continuity`` (see the module docstring); ``tangent`` is a's unit end tangent.

    >>> a, b = np.array([[0.0], [1.0], [2.0]]), np.array([[5.0], [5.5], [7.0]])
    >>> join_handles(a, b, np.array([1.0]), "C0").ravel().tolist()
    [2.0, 2.5, 7.0]
    >>> join_handles(a, b, np.array([1.0]), "C1").ravel().tolist()
    [2.0, 3.0, 7.0]
    """
    choice("continuity", continuity, CONTINUITIES)
    need = {"C0": 1, "G1": 2, "C1": 2, "C2": 3}[continuity]
    deg = a_end.shape[0] - 1
    if deg < need:
        raise ValueError(f"continuity={continuity!r} needs degree >= {need}, got {deg}")
    B = b_start.copy()
    if deg >= 2:  # C0: the first handle moves with its anchor (B_1 is no knot then)
        B[1] += a_end[-1] - b_start[0]
    B[0] = a_end[-1]
    if continuity == "G1":
        reach = float(np.linalg.norm(b_start[1] - b_start[0]))  # before the move's rounding
        if reach == 0.0:  # b starts still: give it a's velocity (C1), which is G1 too
            reach = float(np.linalg.norm(a_end[-1] - a_end[-2]))
        B[1] = B[0] + reach * tangent
    elif continuity in ("C1", "C2"):
        B[1] = B[0] + (a_end[-1] - a_end[-2])
        if continuity == "C2":
            B[2] = a_end[-3] - 4.0 * a_end[-2] + 4.0 * a_end[-1]
    out: FloatArray = B
    return out
