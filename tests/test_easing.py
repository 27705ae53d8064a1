"""tweenlib.easing: exact ends, both paths agree, pinned references, oracles and bad input."""

from __future__ import annotations

import math
from collections.abc import Callable
from fractions import Fraction
from typing import Any

import numpy as np
import pytest
import pytweening
from hypothesis import given
from hypothesis import strategies as st

from tests.helpers import remove_numpy
from tests.strategies import unit
from tweenlib import easing
from tweenlib.easing import get, names
from tweenlib.easing._core import BLOCK

NAMES = names()
PENNER = [n for n in NAMES if n.startswith(("in_", "out_"))]
HALVES = [n for n in PENNER if n.startswith(("in_out_", "out_in_"))]
FAMILIES = ["quad", "cubic", "quart", "quint", "sine", "expo", "circ", "back", "elastic", "bounce"]
#: Families whose out-version is the in-version reflected, ``out(t) = 1 − in(1 − t)``.
REFLECTIVE = FAMILIES
#: Points where float rounding in ``2t``, ``1 − t`` and friends is most likely to bite.
AWKWARD = [5e-324, 1e-300, 1e-17, 0.5 - 2**-54, 0.5, 0.5 + 2**-53, 1 - 2**-53, 1 - 1e-12]


def fn(name: str) -> Any:
    return getattr(easing, name)


# --- the contract: names, exact ends, types ---------------------------------------------


def test_every_family_has_four_variants_and_linear_and_css_presets() -> None:
    """The issue's names exist, and names() lists exactly them, sorted."""
    expected = {"linear", "ease", "ease_in", "ease_out", "ease_in_out"}
    expected |= {f"{v}_{f}" for f in FAMILIES for v in ("in", "out", "in_out", "out_in")}
    assert set(NAMES) == expected and sorted(NAMES) == NAMES
    assert all(callable(fn(n)) for n in NAMES)


@pytest.mark.parametrize("name", NAMES)
def test_ends_are_exact_on_both_paths(name: str) -> None:
    """f(0) == 0.0 and f(1) == 1.0 to the last bit, for floats, ints and arrays."""
    f = fn(name)
    assert f(0.0) == 0.0 and f(1.0) == 1.0
    assert f(0) == 0.0 and f(1) == 1.0
    assert f(-0.0) == 0.0
    out = f(np.array([0.0, 1.0]))
    assert out[0] == 0.0 and out[1] == 1.0


@pytest.mark.parametrize("name", HALVES)
def test_in_out_and_out_in_pass_exactly_through_the_middle(name: str) -> None:
    """in_out_X(0.5) == out_in_X(0.5) == 0.5 exactly, scalar and batch."""
    f = fn(name)
    assert f(0.5) == 0.5
    assert f(np.array([0.5]))[0] == 0.5


@pytest.mark.parametrize("name", NAMES)
def test_float_in_gives_python_float_out_and_array_gives_array(name: str) -> None:
    """A float (or int, numpy scalar, 0-d array) gives a float; an array an array of its shape."""
    f = fn(name)
    for t in (0.3, 1, np.float64(0.3), np.int64(0), np.array(0.3)):
        assert isinstance(f(t), float)
    assert type(f(0.3)) is float
    grid = np.linspace(0.0, 1.0, 12).reshape(3, 4)
    out = f(grid)
    assert isinstance(out, np.ndarray) and out.shape == (3, 4) and out.dtype == np.float64
    assert f(np.array([0.3])).shape == (1,)
    assert f(np.array([], dtype=float)).shape == (0,)
    np.testing.assert_array_equal(f(np.array([0, 1])), [0.0, 1.0])  # int arrays


@pytest.mark.parametrize("name", NAMES)
def test_other_numeric_scalars_give_the_same_value(name: str) -> None:
    """Fractions and numpy scalars of any precision give the float's value (to their precision)."""
    f = fn(name)
    want = f(0.375)
    assert float(f(Fraction(3, 8))) == pytest.approx(want, abs=1e-15)
    assert float(f(np.float64(0.375))) == want
    assert float(f(np.float32(0.375))) == pytest.approx(want, rel=1e-6, abs=1e-6)
    assert float(f(np.array([0.375]))[0]) == pytest.approx(want, abs=1e-15)


@pytest.mark.parametrize("name", NAMES)
def test_awkward_floats_take_the_fast_path_without_trouble(name: str) -> None:
    """Tiny t, t next to ½ and next to 1 evaluate (no recursion) and agree with the batch."""
    f = fn(name)
    scalar = [f(t) for t in AWKWARD]
    np.testing.assert_allclose(f(np.array(AWKWARD)), scalar, rtol=0, atol=1e-12)


def test_scalar_path_makes_no_numpy_call(monkeypatch: pytest.MonkeyPatch) -> None:
    """With numpy removed from the easing modules, every built-in still evaluates a float."""
    made = [*easing.power(2.5), *easing.back(2.0), *easing.elastic(1.5, 0.4)]
    made += [easing.steps(3), easing.cubic_bezier(0, 1, 1, 0)]
    modules = ("polynomial", "smooth", "springy", "css")
    remove_numpy(monkeypatch, [f"tweenlib.easing.{m}" for m in modules])
    for f in [fn(name) for name in NAMES] + made:
        for t in (0.1, 0.5, 0.9):
            assert type(f(t)) is float


# --- the two paths agree ----------------------------------------------------------------


@given(ts=st.lists(unit, min_size=1, max_size=16))
def test_scalar_and_batch_paths_agree(ts: list[float]) -> None:
    """The pure-Python path and the numpy path agree to 1e-12 anywhere on [0, 1]."""
    for name in NAMES:
        f = fn(name)
        batch = f(np.array(ts))
        for t, b in zip(ts, batch, strict=True):
            s = f(t)
            assert type(s) is float
            assert abs(s - b) <= 1e-12, (name, t, s, b)


@pytest.mark.parametrize("name", NAMES)
def test_large_and_strided_arrays_are_evaluated_blockwise_like_small_ones(name: str) -> None:
    """Arrays longer than a block, 2-D and non-contiguous, give what the scalar path gives."""
    f = fn(name)
    t = np.random.default_rng(7).random((3, BLOCK // 2 + 5))
    t[0, :3] = [0.0, 0.5, 1.0]
    want = np.array([[f(float(x)) for x in row] for row in t])
    np.testing.assert_allclose(f(t), want, rtol=0, atol=1e-12)
    np.testing.assert_allclose(f(t.T), want.T, rtol=0, atol=1e-12)
    np.testing.assert_allclose(f(t[:, ::3]), want[:, ::3], rtol=0, atol=1e-12)


def test_batch_path_leaves_its_input_alone() -> None:
    """Evaluating an array returns a new array and does not write into t."""
    t = np.linspace(0.0, 1.0, 9)
    keep = t.copy()
    for name in NAMES:
        out = fn(name)(t)
        assert out is not t
    np.testing.assert_array_equal(t, keep)


# --- shape properties -------------------------------------------------------------------


@given(t=unit)
def test_out_is_in_reflected(t: float) -> None:
    """out_X(t) = 1 − in_X(1 − t), and in_out/out_in are point-symmetric about (½, ½)."""
    for family in REFLECTIVE:
        check_reflection(family, t)


def check_reflection(family: str, t: float) -> None:
    f_in, f_out = fn(f"in_{family}"), fn(f"out_{family}")
    # √ near circ's vertical tangents turns the rounding of 1 − t (1e-16) into ~1e-8.
    tol = 3e-8 if family == "circ" else 1e-12
    assert f_out(t) == pytest.approx(1.0 - f_in(1.0 - t), abs=tol)
    if family in ("expo", "elastic") and (t == 0.0) != (1.0 - t == 1.0):
        return  # 1 − t rounded to 1: Penner's special-cased ends are not mirrored there
    for kind in ("in_out", "out_in"):
        g = fn(f"{kind}_{family}")
        assert g(t) + g(1.0 - t) == pytest.approx(1.0, abs=tol)


@given(t=st.floats(0.0, 0.5, exclude_max=True))
def test_halves_are_the_scaled_in_and_out(t: float) -> None:
    """in_out(t) = in(2t)/2 on the first half for the families without a stretched shape."""
    for family in FAMILIES:
        if family in ("back", "elastic"):  # Penner stretches these: see the factory tests
            continue
        assert fn(f"in_out_{family}")(t) == pytest.approx(0.5 * fn(f"in_{family}")(2 * t))
        assert fn(f"out_in_{family}")(t) == pytest.approx(0.5 * fn(f"out_{family}")(2 * t))


#: Penner's expo and elastic special-case their ends, where the formulas miss by 2⁻¹⁰ or less.
GAPPED = [n for n in NAMES if "expo" in n or "elastic" in n]


@given(a=unit, b=unit)
def test_continuous(a: float, b: float) -> None:
    """|f(a) − f(b)| ≤ 25·|a − b| + 2·√|a − b| (circ has vertical tangents), plus Penner's gap."""
    h = abs(a - b)
    for name in NAMES:
        f = fn(name)
        gap = 2.0**-10 if name in GAPPED else 0.0
        assert abs(f(a) - f(b)) <= 25.0 * h + 2.0 * math.sqrt(h) + gap + 1e-12, name


MONOTONE = [n for n in NAMES if not any(k in n for k in ("back", "elastic", "bounce"))]


@given(a=unit, b=unit)
def test_monotone_families_never_go_back(a: float, b: float) -> None:
    """The non-overshooting easings are non-decreasing and stay in [0, 1]."""
    lo, hi = min(a, b), max(a, b)
    for name in MONOTONE:
        f = fn(name)
        assert f(lo) <= f(hi) + 1e-15, name
        assert -1e-15 <= f(lo) <= 1.0 + 1e-15, name


def test_out_quad_is_one_rounding_from_exact_even_near_zero() -> None:
    """out_quad is Penner's t(2 − t): within 2.3e-16 of the exact value, relatively, where the
    reflection 1 − (1 − t)² would lose the low bits of t (1e-6 of the value at t = 1e-10);
    never above 1, on both paths."""
    rng = np.random.default_rng(5)
    ts = [*(rng.random(300) ** 8).tolist(), 1e-10, 1e-300, 5e-324, 1 - 2**-53, 1 - 3 * 2**-53]
    for t in ts:
        exact = Fraction(t) * (2 - Fraction(t))
        assert abs(Fraction(easing.out_quad(t)) - exact) <= exact * Fraction(2.3e-16), t
    near_one = 1.0 - np.arange(1, 2000) * 2.0**-53
    assert easing.out_quad(near_one).max() <= 1.0
    assert max(easing.out_quad(float(t)) for t in near_one) <= 1.0


@pytest.mark.parametrize("name", [f"{v}_bounce" for v in ("in", "out", "in_out", "out_in")])
def test_bounce_array_path_gives_the_scalar_bits(name: str) -> None:
    """The branch-free array form (each arc read from the exponent of 3 − 2.75t) computes
    what the scalar chain computes, to the bit, also on both sides of every join."""
    f = fn(name)
    joins = np.array([0.0, 1 / 2.75, 2 / 2.75, 2.5 / 2.75, 0.5, 1.0, 5e-324, 1e-300])
    near = np.concatenate([joins, np.nextafter(joins, 0.0), np.nextafter(joins, 1.0)])
    t = np.concatenate([near, np.random.default_rng(8).random(3000)])
    assert np.array_equal(f(t), [f(v) for v in t.tolist()])


def test_bounce_lands_on_one_at_each_arc_join() -> None:
    """Penner's arcs touch 1 at t = 1/2.75, 2/2.75, 2.5/2.75 from both sides, and end on 1."""
    for k in (1.0, 2.0, 2.5):
        t = k / 2.75
        for side in (t - 1e-12, t, t + 1e-12):
            assert easing.out_bounce(side) == pytest.approx(1.0, abs=1e-10)
    assert easing.out_bounce(1.0 - 2**-53) == pytest.approx(1.0, abs=1e-15)


# --- pinned reference values ------------------------------------------------------------

# Computed once with 60-digit Decimal arithmetic from the textbook forms (easings.net's
# formulas with c1 = 1.70158, c2 = c1·1.525, c4 = 2π/3, c5 = 2π/4.5; Penner's bounce with
# 7.5625 and n −= 1.5/2.75 ...; the CSS curves by 200 bisection steps on the Bernstein form),
# not with this library's rewritten forms; tests/test_easing_reference.py recomputes them.
REFERENCE = [
    ("in_out_cubic", 0.3, 0.108),
    ("in_out_cubic", 0.7, 0.892),
    ("out_bounce", 0.2, 0.3025),
    ("out_bounce", 0.5, 0.765625),
    ("out_bounce", 0.8, 0.94),
    ("out_bounce", 0.95, 0.98453125),
    ("out_in_bounce", 0.3, 0.38625),
    ("in_bounce", 0.3, 0.069375),
    ("out_elastic", 0.3, 0.875),
    ("out_elastic", 0.05, 0.6464466094067263),
    ("in_elastic", 0.7, 0.125),
    ("in_out_elastic", 0.3, 0.023938888847468063),
    ("in_out_elastic", 0.8, 1.00390625),
    ("in_out_back", 0.3, -0.078833484),
    ("in_out_back", 0.8, 1.092555656),
    ("out_back", 0.3, 0.90713226),
    ("in_back", 0.3, -0.08019954),
    ("in_out_sine", 0.3, 0.20610737385376343),
    ("in_sine", 0.3, 0.10899347581163214),
    ("in_expo", 0.3, 0.0078125),
    ("in_out_expo", 0.3, 0.03125),
    ("in_out_expo", 0.7, 0.96875),
    ("in_circ", 0.3, 0.04606079858305435),
    ("in_out_circ", 0.7, 0.9),
    ("out_in_circ", 0.3, 0.458257569495584),
    ("in_out_quint", 0.3, 0.03888),
    ("out_quart", 0.7, 0.9919),
    ("ease", 0.25, 0.40851059135539586),
    ("ease_in", 0.7, 0.5548140325286629),
    ("ease_out", 0.2, 0.30836606668068683),
    ("ease_in_out", 0.3, 0.18739590670531256),
    ("ease_in", 0.999, 0.9982859943663716),
]


@pytest.mark.parametrize(("name", "t", "want"), REFERENCE)
def test_reference_values_to_14_digits(name: str, t: float, want: float) -> None:
    """Independently computed values, on both paths."""
    f = fn(name)
    assert f(t) == pytest.approx(want, rel=1e-14, abs=1e-15)
    assert f(np.array([t]))[0] == pytest.approx(want, rel=1e-14, abs=1e-15)


# --- pytweening as a second implementation ----------------------------------------------

PYTWEENING = {
    "in_quad": "easeInQuad",
    "out_quad": "easeOutQuad",
    "in_out_quad": "easeInOutQuad",
    "in_cubic": "easeInCubic",
    "out_cubic": "easeOutCubic",
    "in_out_cubic": "easeInOutCubic",
    "in_quart": "easeInQuart",
    "in_out_quart": "easeInOutQuart",
    "in_quint": "easeInQuint",
    "in_out_quint": "easeInOutQuint",
    "in_sine": "easeInSine",
    "out_sine": "easeOutSine",
    "in_out_sine": "easeInOutSine",
    "in_expo": "easeInExpo",
    "out_expo": "easeOutExpo",
    "in_out_expo": "easeInOutExpo",
    "in_circ": "easeInCirc",
    "out_circ": "easeOutCirc",
    "in_out_circ": "easeInOutCirc",
    "in_back": "easeInBack",
    "out_back": "easeOutBack",
    "in_out_back": "easeInOutBack",
    "out_elastic": "easeOutElastic",
    "in_elastic": "easeInElastic",
}


@pytest.mark.parametrize(("ours", "theirs"), sorted(PYTWEENING.items()))
def test_matches_pytweening_inside_the_interval(ours: str, theirs: str) -> None:
    """Same formulas, written independently: agree to 1e-12 on (0, 1)."""
    ts = np.linspace(0.0, 1.0, 101)[1:-1]
    mine = fn(ours)(ts)
    other = [getattr(pytweening, theirs)(float(t)) for t in ts]
    np.testing.assert_allclose(mine, other, rtol=0, atol=1e-12)


def test_bounce_matches_pytweening_except_its_last_arc() -> None:
    """pytweening's last bounce arc uses 2.65/2.75 (Penner: 2.625) and ends at 0.994375."""
    ts = np.linspace(0.0, 2.5 / 2.75, 200, endpoint=False)
    mine = easing.out_bounce(ts)
    np.testing.assert_allclose(mine, [pytweening.easeOutBounce(float(t)) for t in ts], atol=1e-12)
    assert pytweening.easeOutBounce(1.0) == pytest.approx(0.994375)
    assert easing.out_bounce(1.0) == 1.0


# --- factories --------------------------------------------------------------------------


@pytest.mark.parametrize(("p", "family"), [(2, "quad"), (3, "cubic"), (4, "quart"), (5, "quint")])
@given(t=unit)
def test_power_reproduces_the_named_polynomials(p: int, family: str, t: float) -> None:
    """power(n) (computed with **) equals the hand-multiplied built-ins."""
    fam = easing.power(p)
    for kind, f in zip(("in", "out", "in_out", "out_in"), fam, strict=True):
        assert f(t) == pytest.approx(fn(f"{kind}_{family}")(t), abs=1e-12)


def test_power_one_is_linear_and_fractional_powers_work() -> None:
    """power(1) is the identity; power(2.5).in_ is t**2.5 on both paths."""
    assert easing.power(1).in_out(0.3) == pytest.approx(0.3, abs=1e-15)
    # 0.3**2.5 from 60-digit Decimal: 0.04929503017546495
    assert easing.power(2.5).in_(0.3) == pytest.approx(0.04929503017546495, rel=1e-14)
    out = easing.power(2.5).in_(np.array([0.0, 0.3, 1.0]))
    np.testing.assert_allclose(out, [0.0, 0.04929503017546495, 1.0], rtol=1e-14)


@given(t=unit)
def test_default_factories_reproduce_the_built_ins(t: float) -> None:
    """back() and elastic() give the built-in back and elastic families bit for bit."""
    for made, family in ((easing.back(), "back"), (easing.elastic(), "elastic")):
        for kind, f in zip(("in", "out", "in_out", "out_in"), made, strict=True):
            assert f(t) == fn(f"{kind}_{family}")(t)


@given(t=unit, s=st.floats(0.0, 5.0), a=st.floats(1.0, 4.0), p=st.floats(0.05, 2.0))
def test_factory_families_have_exact_ends_and_agreeing_paths(
    t: float, s: float, a: float, p: float
) -> None:
    """Any overshoot, amplitude and period: exact ends and middles, paths agree."""
    for fam in (easing.back(s), easing.elastic(a, p), easing.power(p)):
        for f in fam:
            assert f(0.0) == 0.0 and f(1.0) == 1.0
            np.testing.assert_array_equal(f(np.array([0.0, 1.0])), [0.0, 1.0])
            assert abs(f(t) - f(np.array([t]))[0]) <= 1e-12
        assert fam.in_out(0.5) == 0.5 == fam.out_in(0.5)


def test_back_zero_is_cubic_and_family_unpacks() -> None:
    """Overshoot 0 gives the cubic; a Family unpacks and names its parts."""
    in_, out, in_out, out_in = easing.back(0.0)
    assert in_(0.5) == 0.125 and out(0.5) == 0.875
    assert repr(in_out) == "back(0.0).in_out" and out_in(0.5) == 0.5
    fam = easing.power(2)
    assert fam.in_ is fam[0] and fam.out_in is fam[3]


def test_elastic_amplitude_above_one_still_starts_at_zero_continuously() -> None:
    """With a > 1 the phase shift asin(1/a) keeps out(0+) → 0 (Penner's σ)."""
    out = easing.elastic(2.5, 0.4).out
    assert out(1e-12) == pytest.approx(0.0, abs=1e-9)
    assert easing.elastic(2.5, 0.4).in_(1 - 1e-12) == pytest.approx(1.0, abs=1e-9)


# --- CSS cubic-bezier and steps ---------------------------------------------------------


def bezier_oracle(x1: float, y1: float, x2: float, y2: float, t: float) -> float:
    """Solve x(u) = t with scipy's brentq on the Bernstein form, then y(u)."""
    from scipy.optimize import brentq

    def bern(a: float, b: float, u: float) -> float:
        return 3 * (1 - u) ** 2 * u * a + 3 * (1 - u) * u * u * b + u**3

    u = brentq(lambda u: bern(x1, x2, u) - t, 0.0, 1.0, xtol=1e-15)
    return bern(y1, y2, u)


CURVES = [
    (0.25, 0.1, 0.25, 1.0),
    (0.42, 0.0, 1.0, 1.0),
    (0.0, 0.0, 0.58, 1.0),
    (0.0, 0.0, 1.0, 1.0),
    (1.0, 0.0, 0.0, 1.0),  # flat slope in the middle: bisection territory
    (0.0, 1.0, 1.0, 0.0),
    (0.68, -0.55, 0.27, 1.55),  # easeInOutBack-like overshoot
    (0.5, -40.0, 0.5, 40.0),
]


@pytest.mark.parametrize("points", CURVES)
def test_cubic_bezier_matches_brentq(points: tuple[float, float, float, float]) -> None:
    """|error| ≤ 1e-9 against scipy's brentq (issue: 1e-7), on both paths."""
    f = easing.cubic_bezier(*points)
    ts = np.concatenate([np.linspace(0.0, 1.0, 41)[1:-1], [1e-9, 0.5, 1 - 1e-9]])
    want = np.array([bezier_oracle(*points, float(t)) for t in ts])
    np.testing.assert_allclose([f(float(t)) for t in ts], want, rtol=0, atol=1e-9)
    np.testing.assert_allclose(f(ts), want, rtol=0, atol=1e-9)


@given(
    x1=unit,
    y1=st.floats(-2.0, 3.0),
    x2=unit,
    y2=st.floats(-2.0, 3.0),
    ts=st.lists(unit, min_size=1, max_size=8),
)
def test_cubic_bezier_paths_agree_bit_for_bit(
    x1: float, y1: float, x2: float, y2: float, ts: list[float]
) -> None:
    """The batch solver runs the scalar solver's steps, so the results are identical."""
    f = easing.cubic_bezier(x1, y1, x2, y2)
    np.testing.assert_array_equal(f(np.array(ts)), [f(t) for t in ts])
    assert f(0.0) == 0.0 and f(1.0) == 1.0


@given(x1=unit, x2=unit, t=unit)
def test_cubic_bezier_on_the_diagonal_is_the_identity(x1: float, x2: float, t: float) -> None:
    """Control points on y = x give y(u) = x(u), so f(t) = t."""
    assert easing.cubic_bezier(x1, x1, x2, x2)(t) == pytest.approx(t, abs=1e-12)


def test_css_presets_are_the_css_curves() -> None:
    """ease, ease-in, ease-out, ease-in-out carry the CSS control points."""
    assert easing.ease.points == (0.25, 0.1, 0.25, 1.0)
    assert easing.ease_in.points == (0.42, 0.0, 1.0, 1.0)
    assert easing.ease_out.points == (0.0, 0.0, 0.58, 1.0)
    assert easing.ease_in_out.points == (0.42, 0.0, 0.58, 1.0)
    assert easing.ease_in_out(0.5) == pytest.approx(0.5, abs=1e-15)
    assert repr(easing.ease) == "cubic_bezier(0.25, 0.1, 0.25, 1.0)"


STEP_TABLE = [
    # (n, position, t, value) from CSS Easing 1 § 3.1's algorithm worked by hand
    (4, "jump-end", 0.0, 0.0),
    (4, "jump-end", 0.24, 0.0),
    (4, "jump-end", 0.25, 0.25),
    (4, "jump-end", 0.99, 0.75),
    (4, "jump-end", 1.0, 1.0),
    (4, "jump-start", 0.0, 0.25),
    (4, "jump-start", 0.5, 0.75),
    (4, "jump-start", 0.76, 1.0),
    (4, "jump-start", 1.0, 1.0),
    (4, "jump-none", 0.0, 0.0),
    (4, "jump-none", 0.3, 1 / 3),
    (4, "jump-none", 0.8, 1.0),
    (4, "jump-both", 0.0, 0.2),
    (4, "jump-both", 0.5, 0.6),
    (4, "jump-both", 0.99, 0.8),
    (4, "jump-both", 1.0, 1.0),
    (1, "start", 0.0, 1.0),
    (1, "end", 0.99, 0.0),
    (2, "jump-none", 0.49, 0.0),
    (2, "jump-none", 0.5, 1.0),
]


@pytest.mark.parametrize(("n", "position", "t", "want"), STEP_TABLE)
def test_steps_follow_the_css_algorithm(n: int, position: str, t: float, want: float) -> None:
    """Values straight from the CSS definition, scalar and batch."""
    f = easing.steps(n, position)
    assert f(t) == want
    assert f(np.array([t]))[0] == want


@given(n=st.integers(1, 50), pos=st.sampled_from(["jump-start", "jump-end", "jump-both"]))
def test_steps_paths_agree_exactly(n: int, pos: str) -> None:
    """Scalar and batch steps give identical values on a fine grid, ending on 1."""
    f = easing.steps(n, pos)
    ts = np.linspace(0.0, 1.0, 257)
    np.testing.assert_array_equal(f(ts), [f(float(t)) for t in ts])
    assert f(1.0) == 1.0


# --- get() ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("spec", "name"),
    [
        ("in_out_cubic", "in_out_cubic"),
        ("in-out-cubic", "in_out_cubic"),
        ("easeInOutCubic", "in_out_cubic"),
        ("easeOutBounce", "out_bounce"),
        ("EaseInQuad", "in_quad"),
        ("easeOutInElastic", "out_in_elastic"),
        ("linear", "linear"),
        ("easeLinear", "linear"),
        ("ease", "ease"),
        ("ease-in-out", "ease_in_out"),
        ("  ease-out ", "ease_out"),
    ],
)
def test_get_resolves_names(spec: str, name: str) -> None:
    """snake_case, dashed, Penner camelCase and CSS keywords resolve to the built-in."""
    assert get(spec) is fn(name)


def test_get_parses_css_functions_and_caches_them() -> None:
    """cubic-bezier(...) and steps(...) strings build the CSS easing, once per string."""
    f = get("cubic-bezier(.25,.1,.25,1)")
    assert f == easing.ease and get("cubic-bezier(.25,.1,.25,1)") is f
    assert get("cubic-bezier(0.42, 0, 0.58, 1)")(0.5) == pytest.approx(0.5, abs=1e-15)
    assert get("steps(4, jump-start)") == easing.steps(4, "jump-start")
    assert get("steps(3)") == easing.steps(3, "jump-end")
    assert get("step-start") == easing.steps(1, "jump-start")
    assert get("step-end")(0.999) == 0.0


def test_get_passes_callables_through_and_rejects_others() -> None:
    """A callable comes back as is; anything else that is not a string is a TypeError."""

    def mine(t: float) -> float:
        return t

    assert get(mine) is mine and get(easing.back(2.0).out) is not None
    with pytest.raises(TypeError, match=r"spec must be an easing name.*got 3 \(int\)"):
        get(3)


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("easeInOutCubik", r"unknown easing 'easeInOutCubik'; closest: easeInOutCubic"),
        ("in_out_cubik", r"closest: in_out_cubic"),
        ("bounse_out", r"unknown easing 'bounse_out'; closest: bounce_out"),
        ("cubic-bezier(1, 2, 3)", r"cubic-bezier needs 4 numbers, got 3"),
        (
            "cubic-bezier(a, 0, 1, 1)",
            r"x1 must be a CSS number .*got 'a' in spec='cubic-bezier\(a",
        ),
        ("cubic-bezier(1.5, 0, 0.5, 1)", r"x1 must be in \[0, 1\] \(CSS cubic-bezier\), got 1.5"),
        ("steps(0)", r"n must be >= 1 for position 'jump-end', got 0"),
        ("steps(2.5)", r"n must be a CSS integer, got '2.5' in spec='steps\(2.5\)'"),
        ("steps(4, 2)", r"position must be one of .*got '2'"),
        ("steps()", r"steps needs an integer and an optional position"),
        ("steps(4, jump-middle)", r"position must be one of .*got 'jump-middle'; did you mean"),
    ],
)
def test_get_rejects_bad_specs_with_the_closest_names(spec: str, message: str) -> None:
    """Unknown names list their nearest valid names; malformed CSS says what is wrong."""
    with pytest.raises(ValueError, match=message):
        get(spec)


# --- bad input --------------------------------------------------------------------------

BAD_T = [
    (math.nan, ValueError, r"t must be finite, got nan"),
    (math.inf, ValueError, r"t must be finite, got inf"),
    (-math.inf, ValueError, r"t must be finite, got -inf"),
    (1.5, ValueError, r"t must be in \[0, 1\], got 1.5"),
    (-0.25, ValueError, r"t must be in \[0, 1\], got -0.25"),
    (2, ValueError, r"t must be in \[0, 1\], got 2"),
    ("0.5", TypeError, r"t must be a real number in \[0, 1\] or an ndarray of them, got '0.5'"),
    (None, TypeError, r"t must be a real number .* got None \(NoneType\)"),
    (True, TypeError, r"got True \(bool\)"),
    ([0.5], TypeError, r"got \[0.5\] \(list\)"),
    (0.5j, TypeError, r"got 0.5j \(complex\)"),
]


@pytest.mark.parametrize(("t", "error", "message"), BAD_T)
def test_bad_scalar_t_is_refused_naming_t(t: Any, error: type, message: str) -> None:
    """NaN, ±inf, out-of-range and non-numbers raise at the call, naming t and its value."""
    for name in NAMES:
        with pytest.raises(error, match=message):
            fn(name)(t)


def test_bad_numpy_scalars_show_a_plain_value() -> None:
    """A numpy NaN or out-of-range scalar is shown as a plain float in the message."""
    for name in NAMES:
        with pytest.raises(ValueError, match=r"t must be finite, got nan$"):
            fn(name)(np.float64("nan"))
        with pytest.raises(ValueError, match=r"t must be in \[0, 1\], got 3.0$"):
            fn(name)(np.array(3.0))


@pytest.mark.parametrize("name", NAMES)
def test_bad_array_t_is_refused_naming_the_value(name: str) -> None:
    """An array holding NaN, inf or an out-of-range value raises, showing the bad value."""
    f = fn(name)
    with pytest.raises(ValueError, match=r"t must be finite, got nan in array\("):
        f(np.array([0.2, np.nan, 0.4]))
    with pytest.raises(ValueError, match=r"t must be finite, got nan in array"):
        f(np.array([np.nan]))
    with pytest.raises(ValueError, match=r"t must be in \[0, 1\], got 1.25 in array"):
        f(np.array([0.2, 1.25]))
    with pytest.raises(TypeError, match=r"t must be a real array, got dtype complex128"):
        f(np.array([0.5j, 0.25j]))


@pytest.mark.parametrize("name", NAMES)
def test_float_dust_at_the_ends_is_clamped(name: str) -> None:
    """Within 1e-9 outside [0, 1], t counts as the end (DESIGN: float dust)."""
    f = fn(name)
    assert f(1.0 + 1e-12) == f(1.0)
    assert f(-1e-12) == f(0.0)
    np.testing.assert_array_equal(f(np.array([-1e-12, 1 + 1e-12])), [f(0.0), f(1.0)])


FACTORY_ERRORS: list[tuple[Callable[[], object], type, str]] = [
    (lambda: easing.power(0), ValueError, r"p must be > 0, got 0"),
    (lambda: easing.power(math.nan), ValueError, r"p must be finite, got nan"),
    (lambda: easing.power("2"), TypeError, r"p must be a real number, got '2'"),
    (lambda: easing.back(-1.0), ValueError, r"overshoot must be >= 0, got -1.0"),
    (lambda: easing.back(math.inf), ValueError, r"overshoot must be finite, got inf"),
    (lambda: easing.elastic(0.5), ValueError, r"amplitude must be >= 1, got 0.5"),
    (lambda: easing.elastic(1.0, 0.0), ValueError, r"period must be > 0, got 0.0"),
    (lambda: easing.elastic(1.0, -0.3), ValueError, r"period must be > 0, got -0.3"),
    (lambda: easing.cubic_bezier(-0.1, 0, 1, 1), ValueError, r"x1 must be in \[0, 1\]"),
    (lambda: easing.cubic_bezier(0, 0, 1.01, 1), ValueError, r"x2 must be in \[0, 1\].*1.01"),
    (lambda: easing.cubic_bezier(0, math.nan, 1, 1), ValueError, r"y1 must be finite, got nan"),
    (lambda: easing.cubic_bezier(0, 0, 1, None), TypeError, r"y2 must be a real number"),
    (lambda: easing.steps(0), ValueError, r"n must be >= 1 for position 'jump-end', got 0"),
    (lambda: easing.steps(1, "jump-none"), ValueError, r"n must be >= 2 for position 'jump-n"),
    (lambda: easing.steps(2.0), TypeError, r"n must be an integer >= 1, got 2.0 \(float\)"),
    (lambda: easing.steps(True), TypeError, r"n must be an integer >= 1, got True"),
    (lambda: easing.steps(3, "jump-ends"), ValueError, r"did you mean 'jump-end'"),
    (lambda: easing.steps(3, None), TypeError, r"position must be a CSS step position"),  # type: ignore[arg-type]
]


@pytest.mark.parametrize(("make", "error", "message"), FACTORY_ERRORS)
def test_factories_refuse_bad_parameters(
    make: Callable[[], object], error: type, message: str
) -> None:
    """Each factory names the bad argument and shows its value."""
    with pytest.raises(error, match=message):
        make()
