"""B-spline maths on lists and arrays: the pure layer of :mod:`tweenlib.curves.bspline`.

The formulas (the Cox–de Boor basis of de Boor 1972 and Cox 1972 on the valid domain
``[t_p, t_n]``; each non-empty knot span as one Bezier piece whose control points are the
blossom values of Ramshaw 1987, as Boehm's insertion of Boehm 1980 produces) are stated once,
in the docstring of :mod:`tweenlib.curves.bspline`.

The functions here are internal: plain lists / arrays in and out; the checks at the end
validate what the class receives.
"""

from __future__ import annotations

import bisect
from functools import lru_cache
from typing import Any

import numpy as np
import numpy.typing as npt

from tweenlib._validate import END_DUST, finite_array
from tweenlib.typing import FloatArray

#: Integer index arrays (span numbers).
IntArray = npt.NDArray[np.intp]

__all__ = [
    "DeBoor",
    "basis_batch",
    "basis_scalar",
    "bezier_controls",
    "bezier_pieces",
    "check_degree",
    "check_domain_batch",
    "check_domain_scalar",
    "check_knots",
    "clamped_knots",
    "de_boor_scalar",
    "insert_knot",
    "nonempty_spans",
    "periodic_knots",
    "uniform_knots",
]


def uniform_knots(n: int, p: int) -> FloatArray:
    """``0, 1, ..., n + p``: the uniform (unclamped) knot vector; domain ``[p, n]``.

    >>> uniform_knots(4, 2).tolist()
    [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
    """
    return np.arange(n + p + 1, dtype=np.float64)


def clamped_knots(n: int, p: int) -> FloatArray:
    """Uniform interior knots with each end repeated ``p + 1`` times; domain ``[0, n − p]``.

    With the ends of full multiplicity the curve starts on ``P[0]`` and ends on ``P[n−1]``.

    >>> clamped_knots(5, 2).tolist()
    [0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0]
    """
    inner = np.arange(1, n - p, dtype=np.float64)
    return np.concatenate([np.zeros(p + 1), inner, np.full(p + 1, float(n - p))])


def nonempty_spans(knots: FloatArray, n: int, p: int) -> IntArray:
    """Indices ``j`` in ``[p, n)`` with ``t_j < t_{j+1}``: the pieces of the curve.

    >>> nonempty_spans(np.array([0.0, 0, 0, 1, 1, 2, 2, 2]), 5, 2).tolist()
    [2, 4]
    """
    j = np.arange(p, n, dtype=np.intp)
    return j[knots[j] < knots[j + 1]]


def _span_scalar(knots: list[float], p: int, last: int, x: float) -> int:
    """The span ``j`` with ``t_j <= x < t_{j+1}``; the last non-empty span at the right end."""
    j = bisect.bisect_right(knots, x) - 1
    return last if j > last else max(j, p)


def check_domain_scalar(knots: list[float], p: int, n: int, x: float) -> float:
    lo, hi = knots[p], knots[n]
    if x < lo - END_DUST or x > hi + END_DUST or x != x:
        raise ValueError(f"x must be in the knot domain [{lo!r}, {hi!r}], got {x!r}")
    return lo if x < lo else hi if x > hi else x


def de_boor_scalar(
    knots: list[float], ctrl: list[list[float]], p: int, last: int, x: float
) -> tuple[float, ...]:
    """``C(x)`` by de Boor's recursion (:class:`DeBoor`, built for this one call).

    ``d_i ← d_{i−1} + α (d_i − d_{i−1})`` with ``α = (x − t_{j−p+i}) / (t_{j+i+1−r} − t_{j−p+i})``
    for ``r = 1..p`` and ``i = p..r`` on the ``p + 1`` control points of span ``j``.

    >>> de_boor_scalar([0.0, 0.0, 1.0, 1.0], [[0.0], [2.0]], 1, 1, 0.25)
    (0.5,)
    """
    return DeBoor(np.asarray(knots, dtype=np.float64), np.asarray(ctrl), p, last).scalar(x)


def check_domain_batch(knots: FloatArray, p: int, n: int, x: FloatArray) -> FloatArray:
    lo, hi = float(knots[p]), float(knots[n])
    bad = ~((x >= lo - END_DUST) & (x <= hi + END_DUST))
    if bad.any():
        raise ValueError(
            f"x must be in the knot domain [{lo!r}, {hi!r}], got {float(x[bad].flat[0])!r} in x"
        )
    return np.clip(x, lo, hi)


def _span_batch(knots: FloatArray, p: int, last: int, x: FloatArray) -> IntArray:
    j = np.searchsorted(knots, x, side="right") - 1
    return np.asarray(np.clip(j, p, last), dtype=np.intp)


class DeBoor:
    """De Boor's recursion on one knot vector and control polygon, prepared once.

    Per span ``j`` the weights' knots are fixed: ``α = (x − lo)·inv`` with
    ``lo = t_{j−p+i}`` and ``inv = 1 / (t_{j+i+1−r} − lo)`` for each step ``(r, i)``, so
    they are stored per span, as flat tuples of Python floats with the span's control
    points; one generated function per degree and dimension runs the recursion unrolled
    (a loop costs several times more). Arrays of parameters are not evaluated here: the
    spline's pieces are the same polynomials and cost a fraction of the recursion's
    passes (:meth:`tweenlib.curves.bspline.BSpline.de_boor`).
    """

    __slots__ = (
        "_ctrl",
        "_fn",
        "_knots",
        "_kv",
        "_last",
        "_n",
        "_p",
        "_rows",
        "_spans",
    )

    def __init__(self, knots: FloatArray, ctrl: FloatArray, p: int, last: int) -> None:
        self._kv, self._knots, self._p, self._last = knots, knots.tolist(), p, last
        self._ctrl = np.ascontiguousarray(ctrl, dtype=np.float64)
        steps = [(r, i) for r in range(1, p + 1) for i in range(p, r - 1, -1)]
        j = np.arange(len(knots))[:, None]
        lo_idx = np.clip(j - p + np.array([i for _, i in steps])[None, :], 0, len(knots) - 1)
        hi_idx = np.clip(j + np.array([i + 1 - r for r, i in steps])[None, :], 0, len(knots) - 1)
        lo, hi = knots[lo_idx], knots[hi_idx]
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = np.where(hi > lo, 1.0 / (hi - lo), 0.0)  # spans outside [p, last] unused
        n, dim = self._ctrl.shape
        self._n = n
        lo_l, inv_l = lo.tolist(), inv.tolist()  # Python floats: no numpy on the scalar path
        self._spans = [
            tuple(v for pair in zip(lo_l[k], inv_l[k], strict=True) for v in pair)
            for k in range(len(knots))
        ]
        self._rows = [
            tuple(self._ctrl[k - p : k + 1].ravel().tolist()) if p <= k < n else ()
            for k in range(len(knots))
        ]
        self._fn = _de_boor_fn(p, dim)

    def __reduce__(self) -> tuple[Any, ...]:
        """Pickled by its inputs (the generated function is rebuilt)."""
        return (DeBoor, (self._kv, self._ctrl, self._p, self._last))

    def scalar(self, x: float) -> tuple[float, ...]:
        """``C(x)`` (pure Python, no numpy call)."""
        x = check_domain_scalar(self._knots, self._p, self._n, x)
        j = _span_scalar(self._knots, self._p, self._last, x)
        out: tuple[float, ...] = self._fn(x, self._spans[j], self._rows[j])
        return out


@lru_cache(maxsize=32)
def _de_boor_fn(p: int, dim: int) -> Any:
    """The recursion unrolled for degree ``p`` in ``dim`` coordinates:
    ``(x, (lo, inv, ...), flat control rows) -> point``."""
    lines = ["def _de_boor(x, t, c):"]
    w = 0
    for r in range(1, p + 1):
        for _ in range(p, r - 1, -1):
            lines.append(f"    a{w} = (x - t[{2 * w}]) * t[{2 * w + 1}]")
            w += 1
    outs = []
    for k in range(dim):
        for i in range(p + 1):
            lines.append(f"    d{i} = c[{i * dim + k}]")
        w = 0
        for r in range(1, p + 1):
            for i in range(p, r - 1, -1):
                lines.append(f"    d{i} = d{i - 1} + a{w} * (d{i} - d{i - 1})")
                w += 1
        lines.append(f"    o{k} = d{p}")
        outs.append(f"o{k}")
    lines.append(f"    return ({', '.join(outs)},)")
    namespace: dict[str, Any] = {}
    exec("\n".join(lines) + "\n", namespace)  # trusted source: built above from integers
    return namespace["_de_boor"]


def basis_scalar(knots: list[float], n: int, p: int, last: int, x: float) -> tuple[float, ...]:
    """All ``n`` values ``N_{i,p}(x)``, pure Python; only ``p + 1`` of them are non-zero.

    Built up degree by degree on span ``j`` (the triangular Cox–de Boor scheme): with
    ``left_r = x − t_{j+1−r}`` and ``right_r = t_{j+r} − x``, each ``N_{j−r+k, r}`` is
    ``right·N/(right+left)`` passed up plus ``left·N/(right+left)`` passed down.

    >>> basis_scalar([0.0, 1, 2, 3, 4, 5, 6], 4, 2, 3, 2.5)
    (0.125, 0.75, 0.125, 0.0)
    """
    x = check_domain_scalar(knots, p, n, x)
    j = _span_scalar(knots, p, last, x)
    N = [1.0]
    for r in range(1, p + 1):
        nxt = [0.0] * (r + 1)
        for k in range(r):  # N[k] is N_{j−r+1+k, r−1}
            left = x - knots[j + 1 + k - r]
            right = knots[j + 1 + k] - x
            w = N[k] / (right + left)
            nxt[k] += right * w
            nxt[k + 1] = left * w
        N = nxt
    out = [0.0] * n
    out[j - p : j + 1] = N
    return tuple(out)


def basis_batch(knots: FloatArray, n: int, p: int, last: int, x: FloatArray) -> FloatArray:
    """The basis matrix ``(m, n)`` with ``B[k, i] = N_{i,p}(x[k])``, whole-array numpy.

    >>> basis_batch(np.arange(7.0), 4, 2, 3, np.array([2.5])).tolist()
    [[0.125, 0.75, 0.125, 0.0]]
    """
    x = check_domain_batch(knots, p, n, x)
    j = _span_batch(knots, p, last, x)
    m = len(x)
    N = np.ones((m, 1))
    for r in range(1, p + 1):
        k = np.arange(r)
        left = x[:, None] - knots[j[:, None] + 1 + k - r]
        right = knots[j[:, None] + 1 + k] - x[:, None]
        w = N / (right + left)
        nxt = np.zeros((m, r + 1))
        nxt[:, :r] += right * w
        nxt[:, 1:] += left * w
        N = nxt
    out = np.zeros((m, n))
    out[np.arange(m)[:, None], j[:, None] - p + np.arange(p + 1)] = N
    return out


def bezier_controls(knots: FloatArray, ctrl: FloatArray, p: int, spans: IntArray) -> FloatArray:
    """Bezier control points ``(n_spans, p + 1, dim)`` of the pieces on ``spans``.

    ``b_k`` of span ``j`` is the blossom at ``(t_{j+1} × k, t_j × (p − k))``: de Boor's
    recursion with the argument of level ``r`` set to ``t_{j+1}`` for ``r <= k`` and
    ``t_j`` after (the blossom is symmetric, so the order is free).

    >>> bezier_controls(np.arange(7.0), np.array([[0.0], [6.0], [0.0], [6.0]]), 2,
    ...                 np.array([2])).tolist()
    [[[3.0], [6.0], [3.0]]]
    """
    return _blossoms(knots, _span_points(ctrl, p, spans), p, spans)


def bezier_pieces(
    knots: FloatArray, ctrl: FloatArray, p: int, spans: IntArray
) -> tuple[FloatArray, FloatArray]:
    """``(absolute, relative)``: :func:`bezier_controls`, and the same blossoms of each
    span's de Boor points less the span's first one.

    The blossom is an affine combination (its weights sum to 1), so it commutes with the
    shift; blossoming the exact differences ``P[i] − P[j−p]`` keeps the rounding relative to
    the span's control polygon instead of to its distance from the origin, which is what
    the derivatives need. The absolute points stay exact where a blossom is a control point
    (the ends of a clamped spline).

    >>> far = np.array([[1e9], [1e9 + 6], [1e9], [1e9 + 6]])
    >>> bezier_pieces(np.arange(7.0), far, 2, np.array([2]))[1].tolist()
    [[[3.0], [6.0], [3.0]]]
    """
    local = _span_points(ctrl, p, spans)
    rel = local - local[:, :1]
    return _blossoms(knots, local, p, spans), _blossoms(knots, rel, p, spans)


def _span_points(ctrl: FloatArray, p: int, spans: IntArray) -> FloatArray:
    """The ``p + 1`` de Boor points of each span, ``(n_spans, p + 1, dim)``."""
    out: FloatArray = ctrl[spans[:, None] - p + np.arange(p + 1)]
    return out


def _blossoms(knots: FloatArray, local: FloatArray, p: int, spans: IntArray) -> FloatArray:
    """The blossom values of :func:`bezier_controls` from each span's points ``local``."""
    js = spans[:, None, None]  # (s, 1, 1)
    kk = np.arange(p + 1)[None, :, None]  # (1, k, 1)
    rr = np.arange(1, p + 1)[None, None, :]  # (1, 1, r)
    args = np.where(rr <= kk, knots[js + 1], knots[js])  # (s, k, r)
    d = np.broadcast_to(
        local[:, None], (len(spans), p + 1, p + 1, local.shape[2])
    ).copy()  # (s, k, i, dim)
    for r in range(1, p + 1):
        i = np.arange(r, p + 1)
        lo = knots[spans[:, None] - p + i][:, None, :]  # (s, 1, i)
        hi = knots[spans[:, None] + i + 1 - r][:, None, :]
        a = ((args[:, :, r - 1 : r] - lo) / (hi - lo))[..., None]  # (s, k, i, 1)
        d[:, :, r:] = (1.0 - a) * d[:, :, r - 1 : p] + a * d[:, :, r:]
    return np.asarray(d[:, :, p], dtype=np.float64)


def insert_knot(
    knots: FloatArray, ctrl: FloatArray, p: int, x: float
) -> tuple[FloatArray, FloatArray]:
    """Boehm's insertion of one knot ``x`` (``t_p <= x <= t_n``): the same curve, one more point.

    With ``j`` the span of ``x``: ``Q_i = (1 − a_i) P_{i−1} + a_i P_i`` for
    ``j − p + 1 <= i <= j`` with ``a_i = (x − t_i) / (t_{i+p} − t_i)``; ``P`` is kept below
    that range and shifted by one above it.

    >>> k, c = insert_knot(np.array([0.0, 0, 1, 1]), np.array([[0.0], [2.0]]), 1, 0.5)
    >>> k.tolist(), c.tolist()
    ([0.0, 0.0, 0.5, 1.0, 1.0], [[0.0], [1.0], [2.0]])
    """
    n = len(ctrl)
    last = int(nonempty_spans(knots, n, p)[-1])
    j = int(np.clip(np.searchsorted(knots, x, side="right") - 1, p, last))
    i = np.arange(j - p + 1, j + 1)
    a = ((x - knots[i]) / (knots[i + p] - knots[i]))[:, None]
    mid = (1.0 - a) * ctrl[i - 1] + a * ctrl[i]
    new_ctrl = np.concatenate([ctrl[: j - p + 1], mid, ctrl[j:]])
    new_knots = np.concatenate([knots[: j + 1], [x], knots[j + 1 :]])
    return new_knots, new_ctrl


# --- validation (internal) -----------------------------------------------------------------


def check_degree(degree: Any) -> int:
    """``degree`` as an int >= 1, or raise naming it.

    >>> check_degree(3)
    3
    """
    if isinstance(degree, bool) or not isinstance(degree, (int, np.integer)):
        raise TypeError(f"degree must be an integer >= 1, got {degree!r}")
    if degree < 1:
        raise ValueError(f"degree must be an integer >= 1, got {degree!r}")
    return int(degree)


def check_knots(knots: Any, n: int, p: int) -> FloatArray:
    """A finite non-decreasing knot vector of length ``n + p + 1`` with a non-empty domain.

    Interior values may repeat up to ``p`` times (the curve is then C^(p − multiplicity)
    there; ``p + 1`` would disconnect it, which a :class:`Spline` cannot represent), the
    others up to ``p + 1`` times (more makes a basis function vanish identically).

    >>> check_knots([0, 0, 1, 2, 2], 3, 1).tolist()
    [0.0, 0.0, 1.0, 2.0, 2.0]
    """
    kv = finite_array("knots", knots)
    if kv.ndim != 1 or len(kv) != n + p + 1:
        got = f"{len(kv)} values" if kv.ndim == 1 else f"shape {kv.shape}"
        raise ValueError(
            f"knots must have n_control_points + degree + 1 = {n} + {p} + 1 = {n + p + 1} "
            f"values, got {got}"
        )
    _non_decreasing(kv)
    lo, hi = float(kv[p]), float(kv[n])
    if not lo < hi:
        raise ValueError(f"knots give an empty domain [knots[{p}], knots[{n}]] = [{lo!r}, {hi!r}]")
    _multiplicities(kv, p, (kv > lo) & (kv < hi))
    return kv


def periodic_knots(knots: Any, n: int, p: int) -> FloatArray:
    """The knot vector of a closed spline from one period of breakpoints ``u_0..u_n``.

    Extended periodically, ``t_k = u_{(k−p) mod n} + T·⌊(k−p)/n⌋`` for ``k = 0..n+2p`` with
    period ``T = u_n − u_0``, so the domain ``[t_p, t_{n+p}]`` is ``[u_0, u_n]``. Every
    breakpoint is an interior knot of a closed curve: at most ``p`` repeats.

    >>> periodic_knots([0, 1, 3], 2, 1).tolist()
    [-2.0, 0.0, 1.0, 3.0, 4.0]
    """
    u = finite_array("knots", knots)
    if u.ndim != 1 or len(u) != n + 1:
        got = f"{len(u)} values" if u.ndim == 1 else f"shape {u.shape}"
        raise ValueError(
            f"knots of a closed BSpline must have n_control_points + 1 = {n + 1} values "
            f"(one period of breakpoints), got {got}"
        )
    _non_decreasing(u)
    period = float(u[-1] - u[0])
    if not period > 0.0:
        raise ValueError(f"knots give an empty period [{float(u[0])!r}, {float(u[-1])!r}]")
    k = np.arange(n + 2 * p + 1) - p
    kv = np.asarray(u[k % n] + period * (k // n), dtype=np.float64)
    _multiplicities(kv, p, (kv >= kv[p]) & (kv <= kv[n + p]))
    return kv


def _non_decreasing(kv: FloatArray) -> None:
    drops = np.flatnonzero(np.diff(kv) < 0)
    if len(drops):
        i = int(drops[0]) + 1
        raise ValueError(
            f"knots must be non-decreasing, got knots[{i}] = {float(kv[i])!r} < "
            f"knots[{i - 1}] = {float(kv[i - 1])!r}"
        )


def _multiplicities(kv: FloatArray, p: int, interior: Any) -> None:
    """Raise if an interior knot repeats more than ``p`` times or any more than ``p + 1``."""
    for mask, limit, where in ((interior, p, "an interior value"), (None, p + 1, "a value")):
        values, counts = np.unique(kv if mask is None else kv[mask], return_counts=True)
        if len(counts) and counts.max() > limit:  # p + 1 inside: a gap; p + 2: a zero N
            k = int(np.argmax(counts))
            raise ValueError(
                f"knots may repeat {where} at most {limit} times (degree {p}), "
                f"got {float(values[k])!r} {int(counts[k])} times"
            )
