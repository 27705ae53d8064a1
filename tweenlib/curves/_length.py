"""The length of a piecewise polynomial without an arc-length table (internal).

``L = Σ_i ∫_0^1 |P_i'(u)| du`` on intervals chosen before any speed is computed.

In one or two dimensions the speed is the modulus of one complex polynomial,
``|P'(u)| = |w(u)|`` with ``w = x' + i y'``, so ``|P'|² = w(u)·w̄(u)`` vanishes, and the
speed is singular, exactly at the roots ``z`` of ``w`` and their conjugates. Elsewhere it
is analytic, and an ``n``-point Gauss–Legendre rule on an interval converges like
``ρ^-2n``, ρ the largest Bernstein ellipse about the interval that avoids the
singularities (Trefethen, *Approximation Theory and Approximation Practice*, ch. 19). Each
segment is cut at ``a`` and ``a ± FIRST·d·GROWTH^k`` (k >= 0) for every root, where ``a``
is the root's real part clipped to [0, 1] and ``d`` its distance to ``a``: a geometric mesh
graded toward near-cusps and loops. With the 64-point rule (``MESH_NODES``), ``FIRST = 8``
and ``GROWTH = 16`` the error stays at rounding: measured on 700 random and near-cusp
cubics against scipy's ``quad`` on a four times finer mesh, 2e-15 at most (with 21 points
instead, the same mesh gave 2e-7, and needed ``FIRST = 2``, ``GROWTH = 4``, twice the
intervals, for 6e-16). A random cubic gets about three intervals, a gentle one one. A root
on the axis (a true cusp, where ``|w| = |u − a|·|g(u)|`` is analytic on either side) needs
only the cut at ``a``; grading stops at ``2^-40``, where the intervals hold no length worth
counting. Every interval ``[a, a + h]`` becomes one row of Taylor coefficients of ``h·w``
at ``a`` (pure Python, :func:`taylor_rows_fn`), so the rule on all of them is one matrix
product with the weighted node powers, a modulus and a sum: four numpy calls in all.

Other dimensions (3-D paths) have no such factorisation: there each interval's 21-point
Gauss–Kronrod rule (QUADPACK's QK21 nodes and weights: Piessens, de Doncker-Kapenga,
Überhuber & Kahaner, *QUADPACK*, 1983; exact for polynomials of degree 31) is compared with
the sum of the rule on its halves and halved while they differ by more than
``LENGTH_RTOL · L`` (the table's acceptance, with this rule).
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Callable
from functools import lru_cache
from typing import Any

import numpy as np
import numpy.typing as npt

from tweenlib.curves._poly import PiecewisePoly
from tweenlib.typing import FloatArray

IntArray = npt.NDArray[np.intp]

__all__ = ["LENGTH_RTOL", "curve_length", "singularity_mesh"]

#: Accepted disagreement of an interval's rule and its halves' (3-D and above), × length.
LENGTH_RTOL = 1e-14
#: Narrowest interval of the mesh graded toward a root, and of the halving elsewhere.
MIN_WIDTH = 2.0**-40
#: Nodes of the Gauss–Legendre rule on each interval of the mesh (1-D and 2-D).
MESH_NODES = 64
#: Widths of the mesh graded toward a root: the first FIRST × its distance, each next
#: GROWTH × the previous (measured, see the module docstring).
FIRST = 8.0
GROWTH = 16.0
#: Halvings of the 3-D path at most.
MAX_DEPTH = 50

# The 21-point Kronrod rule on [-1, 1] (QUADPACK QK21, to 33 digits; the tests check its
# exactness up to degree 31): the positive nodes, the centre last.
_XK21 = (
    0.995657163025808080735527280689003,
    0.973906528517171720077964012084452,
    0.930157491355708226001207180059508,
    0.865063366688984510732096688423493,
    0.780817726586416897063717578345042,
    0.679409568299024406234327365114874,
    0.562757134668604683339000099272694,
    0.433395394129247190799265943165784,
    0.294392862701460198131126603103866,
    0.148874338981631210884826001129720,
    0.0,
)
_WK21 = (
    0.011694638867371874278064396062192,
    0.032558162307964727478818972459390,
    0.054755896574351996031381300244580,
    0.075039674810919952767043140916190,
    0.093125454583697605535065465083366,
    0.109387158802297641899210590325805,
    0.123491976262065851077958109831074,
    0.134709217311473325928054001771707,
    0.142775938577060080797094273138717,
    0.147739104901338491374841515972068,
    0.149445554002916905664936468389821,
)


def kronrod_unit() -> tuple[FloatArray, FloatArray]:
    """The 21 Kronrod nodes mapped to [0, 1] and their weights (which sum to 1).

    >>> x, w = kronrod_unit()
    >>> round(float(w @ x**31), 15) == round(1 / 32, 15)
    True
    """
    x = np.array(_XK21)
    w = np.array(_WK21)
    nodes = np.concatenate([0.5 - 0.5 * x[:-1], [0.5], 0.5 + 0.5 * x[:-1][::-1]])
    weights = np.concatenate([w[:-1], [w[-1]], w[:-1][::-1]]) / 2.0
    return nodes, weights


_NODES, _WEIGHTS = kronrod_unit()


@lru_cache(maxsize=4)
def gauss_legendre_unit(n: int) -> tuple[FloatArray, FloatArray]:
    """The ``n``-point Gauss–Legendre nodes on [0, 1] and their weights (summing to 1),
    exact for polynomials of degree ``2n − 1``: the roots of the Legendre polynomial
    ``P_n`` by Newton's method from ``cos(π(i − 1/4)/(n + 1/2))``, ``P_n`` and its slope by
    the three-term recurrence, weights ``2/((1 − x²) P_n'(x)²)`` (Abramowitz & Stegun
    25.4.29). In Python floats, so the same on every numpy.

    >>> x, w = gauss_legendre_unit(3)
    >>> [round(v, 15) for v in x.tolist()]
    [0.112701665379258, 0.5, 0.887298334620742]
    >>> [round(v * 18, 14) for v in w.tolist()]   # 5/18, 8/18, 5/18
    [5.0, 8.0, 5.0]
    """

    def legendre(x: float) -> tuple[float, float]:
        p0, p1 = 1.0, x
        for k in range(2, n + 1):
            p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
        return p1, n * (x * p1 - p0) / (x * x - 1.0)

    nodes, weights = [], []
    for i in range(n, 0, -1):  # cos decreases: the roots in increasing order
        x = math.cos(math.pi * (i - 0.25) / (n + 0.5))
        for _ in range(100):
            p, dp = legendre(x)
            step = p / dp
            x -= step
            if abs(step) <= 1e-17:
                break
        _, dp = legendre(x)
        nodes.append(0.5 * (x + 1.0))
        weights.append(1.0 / ((1.0 - x * x) * dp * dp))
    return np.array(nodes), np.array(weights)


@lru_cache(maxsize=16)
def _weighted_powers(k1: int) -> npt.NDArray[np.complex128]:
    """``x_i**k · w_i`` at the nodes for k < k1, ``(k1, MESH_NODES)``, complex: a row ``r``
    of Taylor coefficients times this is the weighted speed ``w_i |Σ_k r_k x_i^k|`` once
    made absolute (the weights are positive, so they pass inside the modulus). Complex
    because a complex-by-real product converts the real matrix on every call (measured:
    twice the time of the product itself)."""
    nodes, weights = gauss_legendre_unit(MESH_NODES)
    real = (nodes[None, :] ** np.arange(k1)[:, None]) * weights[None, :]
    out = real.astype(np.complex128)
    out.setflags(write=False)
    return out


#: Ones to sum the weighted speeds of up to 16 intervals with one dot product, which costs
#: half of ``ndarray.sum`` on arrays this small (more intervals: ``sum``).
_ONES = np.ones((16, MESH_NODES))
_ONES.setflags(write=False)
_ONES_ROWS = tuple(_ONES[:n] for n in range(len(_ONES) + 1))  # (slicing costs a call)


#: A generated function: (complex velocity coefficients, mesh) -> one row per interval.
TaylorRowsFn = Callable[[tuple[complex, ...], list[float]], list[tuple[complex, ...]]]


@lru_cache(maxsize=16)
def taylor_rows_fn(k1: int) -> TaylorRowsFn:
    """For a complex polynomial ``w`` of ``k1`` coefficients (lowest power first) and cuts
    ``mesh``, the rows ``(h·t_0, h²·t_1, ...)`` per interval ``[a, a + h]``, ``t_k`` the
    Taylor coefficients of ``w`` at ``a``: then ``w(a + h x)·h = Σ_k row_k x^k`` on the unit
    interval, and the rule of ``|w|`` on every interval is one matrix product.

    The Taylor coefficients come by repeated synthetic division (Horner's scheme), unrolled
    into a generated function as :func:`~tweenlib.curves._poly.horner_fn` is: the scalar
    arithmetic of a handful of intervals costs less than numpy calls on them.

    >>> taylor_rows_fn(3)((1 + 0j, 2 + 0j, 3 + 0j), [0.0, 0.5, 1.0])  # w = 1 + 2u + 3u²
    [((0.5+0j), (0.5+0j), (0.375+0j)), ((1.375+0j), (1.25+0j), (0.375+0j))]
    """
    n = k1 - 1
    lines = [
        "def _rows(w, mesh):",
        f"    {', '.join(f'w{k}' for k in range(k1))}{',' if k1 == 1 else ''} = w",
        "    out = []",
        "    append = out.append",
        "    for a, b in zip(mesh, mesh[1:]):",
        "        h1 = b - a",
    ]
    lines += [f"        h{k + 1} = h{k} * h1" for k in range(1, k1)]  # real powers of h
    lines += [f"        t{k} = w{k}" for k in range(k1)]
    if n:
        lines.append("        if a:  # (at a = 0 the Taylor coefficients are w's own)")
    for i in range(n):  # pass i leaves t_i final (the i-th Taylor coefficient)
        lines += [f"            t{k} = t{k} + a * t{k + 1}" for k in range(n - 1, i - 1, -1)]
    scaled = [f"t{k} * h{k + 1}" for k in range(k1)]
    lines.append(f"        append(({', '.join(scaled)},))")
    lines.append("    return out")
    namespace: dict[str, Any] = {}
    exec("\n".join(lines) + "\n", namespace)  # trusted source: built above from integers
    fn: TaylorRowsFn = namespace["_rows"]
    return fn


def curve_length(poly: PiecewisePoly) -> float:
    """``Σ_i ∫_0^1 |P_i'(u)| du`` (see the module docstring).

    Straight segments (degree 1) have a constant speed: their length is ``|c_1|`` exactly.

    >>> line = PiecewisePoly(np.array([[[0.0, 0.0], [3.0, 4.0]]]), np.array([[3.0, 4.0]]))
    >>> curve_length(line)
    5.0
    >>> arch = PiecewisePoly(np.array([[[0.0], [2.0], [-2.0]]]), np.array([[0.0]]))
    >>> round(curve_length(arch), 15)   # out to 0.5 and back: a cusp at u = 1/2
    1.0
    """
    if poly.deg <= 1:
        return math.fsum(math.hypot(*v) for v in poly.flats[1])
    if poly.dim > 2:
        return _halving_length(poly)
    k1 = poly.deg  # coefficients of the velocity
    make_rows = taylor_rows_fn(k1)
    velocity = _complex_fn(k1, poly.dim)  # w = x' + i y' of a segment
    flats = poly.flats[1]
    if len(flats) == 1:  # one curve: its roots decide at once
        w = velocity(flats[0])
        rows = make_rows(w, singularity_mesh(_roots(w)))
    else:
        rows = []
        for flat in flats:
            w = velocity(flat)
            if _no_root_near(w):  # cheaper than the roots
                rows += make_rows(w, [0.0, 1.0])
            else:
                rows += make_rows(w, singularity_mesh(_roots(w)))
    # every interval's rule in one product (the weights inside, module docstring)
    speeds = np.abs(np.array(rows).dot(_weighted_powers(k1)))
    n = len(rows)
    length = float(np.vdot(speeds, _ONES_ROWS[n]) if n < len(_ONES_ROWS) else speeds.sum())
    return length if TINY < length < HUGE else _rescaled(poly, length)


#: Lengths outside (TINY, HUGE) are measured again on the curve scaled by a power of two.
TINY, HUGE = 2.0**-900, 2.0**900


def _rescaled(poly: PiecewisePoly, length: float) -> float:
    """:func:`curve_length` of ``poly`` scaled by a power of two (exactly) into the middle
    of the range, scaled back: far from 1 the rule's products under- or overflow (a cubic
    5e-324 long measured 0). ``length``, as measured, for a point or a non-finite curve."""
    big = float(np.abs(poly.coefs[1]).max())
    if big == 0.0 or not math.isfinite(big):
        return length
    shift = -math.frexp(big)[1]
    if shift == 0:  # (already in the middle: what was measured stands)
        return length
    scaled = PiecewisePoly(np.ldexp(poly.coefs[0], shift), np.ldexp(poly.ends, shift))
    return math.ldexp(curve_length(scaled), -shift)


@lru_cache(maxsize=16)
def _complex_fn(k1: int, dim: int) -> Callable[[tuple[float, ...]], tuple[complex, ...]]:
    """A generated ``flat velocity coefficients -> (w_0, ..., w_{k1-1})``, ``w_k = x'_k +
    i y'_k`` (lowest power first; ``y' = 0`` in 1-D), for ``dim`` 1 or 2 (measured: 40 %
    less than slicing and mapping ``complex`` on one segment)."""
    parts = [
        f"complex(f[{k}], f[{k1 + k}])" if dim == 2 else f"complex(f[{k}])" for k in range(k1)
    ]
    namespace: dict[str, Any] = {}
    exec(f"def _w(f):\n    return ({', '.join(parts)},)\n", namespace)  # trusted: integers only
    fn: Callable[[tuple[float, ...]], tuple[complex, ...]] = namespace["_w"]
    return fn


def _no_root_near(w: tuple[complex, ...]) -> bool:
    """True when ``Σ w_k u^k`` has no root within 1 of u = 1/2, hence none within 1/2 of
    [0, 1] (the mesh is then the one interval): by Rouché's theorem, when the Taylor
    coefficients ``a_k`` at 1/2 satisfy ``|a_0| > Σ_{k>=1} |a_k|``. A cheap test (no root
    is computed); :func:`singularity_mesh` decides the cases it cannot."""
    a = list(w)
    taylor = []
    for _ in range(len(a)):  # repeated synthetic division by (u − 1/2)
        acc = 0.0j
        for k in range(len(a) - 1, -1, -1):
            acc = acc * 0.5 + a[k]
            a[k] = acc
        taylor.append(a.pop(0))
    return abs(taylor[0]) > sum(abs(c) for c in taylor[1:])


def _roots(w: tuple[complex, ...] | list[complex]) -> list[complex]:
    """The roots of ``Σ w_k u^k`` (lowest power first): closed form up to degree 2."""
    scale = max(map(abs, w))
    if scale == 0.0:
        return []
    if not 1e-100 < scale < 1e100:  # the same roots; their squares neither over- nor underflow
        w, scale = [c / scale for c in w], 1.0
    while len(w) > 1 and abs(w[-1]) <= 1e-14 * scale:  # negligible leading terms
        w = w[:-1]
    if len(w) <= 1:
        return []
    if len(w) == 2:
        return [-w[0] / w[1]]
    if len(w) == 3:
        c, b, a = w
        root = cmath.sqrt(b * b - 4.0 * a * c)
        # the sign that adds b and the root without cancellation (Numerical Recipes § 5.6)
        q = -0.5 * (b + root if (b.conjugate() * root).real >= 0.0 else b - root)
        return [q / a, c / q] if q != 0.0 else [0.0j, 0.0j]
    return [complex(z) for z in np.roots(np.array(w[::-1]))]


def singularity_mesh(roots: list[complex]) -> list[float]:
    """Sorted cuts of [0, 1] (0 and 1 included) graded toward each root (module docstring).

    >>> singularity_mesh([complex(0.5, 0.5)])            # far enough: one interval
    [0.0, 1.0]
    >>> singularity_mesh([complex(0.5, 0.0625)])         # a cut at the real part
    [0.0, 0.5, 1.0]
    >>> singularity_mesh([complex(0.5, 0.01)])
    [0.0, 0.42, 0.5, 0.58, 1.0]
    """
    cuts = None
    for z in roots:
        if z - z != 0.0:  # an infinite or NaN part (a finite z gives exactly 0)
            continue
        r = z.real
        a = 0.0 if r < 0.0 else 1.0 if r > 1.0 else r  # the real part clipped to [0, 1]
        step = FIRST * abs(z - a)
        if step >= 1.0:
            continue
        if cuts is None:
            cuts = {0.0, 1.0}
        cuts.add(a)
        step = max(step, MIN_WIDTH) if step > 0.0 else 1.0  # on the axis: a cut at a suffices
        while step < 1.0:
            if a + step < 1.0:
                cuts.add(a + step)
            if a - step > 0.0:
                cuts.add(a - step)
            step *= GROWTH
    return [0.0, 1.0] if cuts is None else sorted(cuts)


def _halving_length(poly: PiecewisePoly) -> float:
    """The length by halving where the rule and its halves disagree (any dimension)."""
    seg = np.arange(poly.n_seg)
    a, b = np.zeros(poly.n_seg), np.ones(poly.n_seg)
    whole = _rule(poly, seg, a, b)
    done: list[float] = []
    tol = 0.0
    for depth in range(MAX_DEPTH):
        m = 0.5 * (a + b)
        left, right = _rule(poly, seg, a, m), _rule(poly, seg, m, b)
        halves = left + right
        if depth == 0:
            tol = LENGTH_RTOL * float(halves.sum())
        ok = (np.abs(whole - halves) <= tol) | (depth == MAX_DEPTH - 1) | (b - a <= MIN_WIDTH)
        done += halves[ok].tolist()
        if ok.all():
            break
        keep = ~ok
        seg = np.concatenate([seg[keep], seg[keep]])
        a, b = np.concatenate([a[keep], m[keep]]), np.concatenate([m[keep], b[keep]])
        whole = np.concatenate([left[keep], right[keep]])
    return math.fsum(done)


def _rule(poly: PiecewisePoly, seg: IntArray, a: FloatArray, b: FloatArray) -> FloatArray:
    """The Kronrod rule of ``|P_seg'|`` on each interval ``[a, b]``."""
    h = b - a
    u = (a[:, None] + h[:, None] * _NODES[None, :]).ravel()
    v = poly.batch(1, np.repeat(seg, _NODES.size), u).reshape(seg.size, _NODES.size, -1)
    speed = np.hypot.reduce(v, axis=-1) if v.shape[2] > 1 else np.abs(v[..., 0])
    out: FloatArray = speed @ _WEIGHTS * h
    return out
