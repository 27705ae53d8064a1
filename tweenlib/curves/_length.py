"""The length of a piecewise polynomial without an arc-length table (internal).

``L = Σ_i ∫_0^1 |P_i'(u)| du``, by the 21-point Gauss–Kronrod rule (QUADPACK's QK21 nodes
and weights: Piessens, de Doncker-Kapenga, Überhuber & Kahaner, *QUADPACK*, 1983; exact for
polynomials of degree 31) on intervals chosen before any speed is computed.

In one or two dimensions the speed is the modulus of one complex polynomial,
``|P'(u)| = |w(u)|`` with ``w = x' + i y'``, so ``|P'|² = w(u)·w̄(u)`` vanishes, and the
speed is singular, exactly at the roots ``z`` of ``w`` and their conjugates. Elsewhere it
is analytic, and a rule of degree 31 on an interval whose singularities are at least half
a width away from it converges like ``ρ^-32`` with ρ >= 2.4 (Trefethen, *Approximation
Theory and Approximation Practice*, ch. 19: the error decays with the largest Bernstein
ellipse that avoids the singularities), below 1e-12 of the interval's integral and in
practice at rounding (measured on random cubics against scipy's ``quad``: 7e-16; a width
of three times the distance already gave 8e-15, four 3e-12). So each segment is cut at
``a`` and ``a ± 2d·2^k`` (k >= 0) for every root, where ``a`` is the root's real part
clipped to [0, 1] and ``d`` its distance to ``a``: a geometric mesh graded toward near-cusps
and loops, every interval no wider than twice its distance to the root (about eight
intervals for a random cubic, one for a gentle one). A root on the axis (a
true cusp, where ``|w| = |u − a|·|g(u)|`` is analytic on either side) needs only the cut at
``a``; grading stops at ``2^-40``, where the intervals hold no length worth counting. A
smooth cubic is one interval: three numpy calls.

Other dimensions (3-D paths) have no such factorisation: there each interval is compared
with the sum of the rule on its halves and halved while they differ by more than
``LENGTH_RTOL · L`` (the table's acceptance, with this rule).
"""

from __future__ import annotations

import cmath
import itertools
import math
from functools import lru_cache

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


@lru_cache(maxsize=16)
def _unit_powers(deg: int) -> FloatArray:
    """``u**k`` at the nodes for k = 0..deg, ``(21, deg + 1)``."""
    out: FloatArray = _NODES[:, None] ** np.arange(deg + 1)[None, :]
    out.setflags(write=False)
    return out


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
    vel = poly.coefs[1]
    k1, dim = vel.shape[1], vel.shape[2]
    if vel.shape[0] == 1 and k1 == 3 and dim == 2:  # a fresh 2-D cubic: the hot case
        x0, x1, x2, y0, y1, y2 = poly.flats[1][0]
        # _no_root_near, unrolled: Taylor coefficients of x' + iy' at u = 1/2
        near = math.hypot(x1 + x2, y1 + y2) + math.hypot(x2, y2)
        if math.hypot(x0 + 0.5 * x1 + 0.25 * x2, y0 + 0.5 * y1 + 0.25 * y2) > near:
            at_nodes = np.dot(_unit_powers(2), vel[0]).view(np.complex128)
            return float(np.dot(_WEIGHTS, np.abs(at_nodes)[:, 0]))
    ws = _complex_velocities(poly)
    meshes = [[0.0, 1.0] if _no_root_near(w) else singularity_mesh(_roots(w)) for w in ws]
    if len(meshes) == 1 and len(meshes[0]) == 2 and dim == 2:  # one smooth 2-D piece
        # Measured: a numpy call costs more than the arithmetic of 21 nodes, so this is
        # three calls; a row (x, y) viewed as the complex x + iy has abs for its length.
        at_nodes = np.dot(_unit_powers(k1 - 1), vel[0]).view(np.complex128)
        return float(np.dot(_WEIGHTS, np.abs(at_nodes)[:, 0]))
    starts, widths, seg = [], [], []
    for i, mesh in enumerate(meshes):
        starts += mesh[:-1]
        widths += [b - a for a, b in itertools.pairwise(mesh)]
        seg += [i] * (len(mesh) - 1)
    a, h = np.array(starts), np.array(widths)
    u = a[:, None] + h[:, None] * _NODES[None, :]  # (intervals, 21)
    coef = np.array(ws, dtype=np.complex128)[np.array(seg)]  # (intervals, k1)
    acc = coef[:, -1:] * np.ones_like(u)
    for k in range(k1 - 2, -1, -1):  # Horner in the complex velocity
        acc *= u
        acc += coef[:, k : k + 1]
    return math.fsum((np.abs(acc) @ _WEIGHTS * h).tolist())


def _complex_velocities(poly: PiecewisePoly) -> list[tuple[complex, ...]]:
    """``w_k = x'_k + i y'_k`` per segment (lowest power first; ``y' = 0`` in 1-D)."""
    k1 = poly.deg  # the velocity has degree deg − 1: deg coefficients a coordinate
    out = []
    for flat in poly.flats[1]:
        ys = flat[k1 : 2 * k1] if poly.dim == 2 else (0.0,) * k1
        out.append(tuple(complex(x, y) for x, y in zip(flat[:k1], ys, strict=True)))
    return out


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


def _roots(w: tuple[complex, ...]) -> list[complex]:
    """The roots of ``Σ w_k u^k`` (lowest power first): closed form up to degree 2."""
    scale = max(abs(c) for c in w)
    if scale == 0.0:
        return []
    w = tuple(c / scale for c in w)  # the same roots; squares neither over- nor underflow
    while len(w) > 1 and abs(w[-1]) <= 1e-14:  # negligible leading terms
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
    >>> singularity_mesh([complex(0.5, 0.0625)])
    [0.0, 0.25, 0.375, 0.5, 0.625, 0.75, 1.0]
    """
    cuts = {0.0, 1.0}
    for z in roots:
        if not (math.isfinite(z.real) and math.isfinite(z.imag)):
            continue
        a = min(1.0, max(0.0, z.real))
        step = 2.0 * abs(z - a)  # widths up to twice the distance: measured, see above
        if step >= 1.0:
            continue
        cuts.add(a)
        step = max(step, MIN_WIDTH) if step > 0.0 else 1.0  # on the axis: a cut at a suffices
        while step < 1.0:
            if a + step < 1.0:
                cuts.add(a + step)
            if a - step > 0.0:
                cuts.add(a - step)
            step *= 2.0
    return sorted(cuts)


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
