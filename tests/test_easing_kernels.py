"""The unchecked easing kernels (``tweenlib.easing._core.kernel``) against the public easings."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tweenlib import easing
from tweenlib.easing._core import BLOCK, BUILTINS, kernel

# Ends, the half, its neighbours, the arc joins of bounce, tiny and subnormal values.
EDGES = np.array(
    [0.0, 1.0, 0.5, np.nextafter(0.5, 0.0), np.nextafter(0.5, 1.0), 1 / 2.75, 2 / 2.75,
     2.5 / 2.75, 5e-324, 1e-300, 1e-8, np.nextafter(1.0, 0.0)]
)  # fmt: skip
UNIT = np.concatenate([EDGES, np.random.default_rng(11).random(2000)])

FACTORY = [
    easing.power(2.5).in_out,
    easing.back(2.0).out,
    easing.elastic(1.5, 0.4).in_,
    easing.cubic_bezier(0.1, -0.5, 0.9, 1.5),
    easing.steps(4, "jump-both"),
]


def _run(ease: object, t: np.ndarray) -> np.ndarray:
    out = np.full_like(t, np.nan)
    kernel(ease)(t, out)
    return out


#: Kernels with a formula of their own: the sine series instead of ``np.sin`` (smooth.py).
SERIES = {"in_sine", "out_sine", "in_out_sine"}


@pytest.mark.parametrize("name", sorted(set(BUILTINS) - SERIES))
def test_kernel_equals_public_batch_bit_for_bit(name: str) -> None:
    """Every other built-in's kernel writes exactly what its public batch path returns."""
    ease = BUILTINS[name]
    got, want = _run(ease, UNIT), ease(UNIT)
    assert np.array_equal(got, want), np.abs(got - want).max()


@pytest.mark.parametrize("name", sorted(SERIES))
def test_sine_kernels_within_4e16_with_exact_ends(name: str) -> None:
    """The series sine: within 4e-16 of the public path (``np.sin``) and of ``math.sin``
    element by element, exactly 0 and 1 at the ends and ½ at ½ for in_out."""
    ease = BUILTINS[name]
    got = _run(ease, UNIT)
    assert np.abs(got - ease(UNIT)).max() <= 4e-16
    assert np.abs(got - [ease(float(v)) for v in UNIT]).max() <= 4e-16
    ends = _run(ease, np.array([0.0, 0.5, 1.0]))
    assert ends[0] == 0.0 and ends[2] == 1.0
    assert name != "in_out_sine" or ends[1] == 0.5


def test_sine_series_is_odd_and_matches_math_sin_densely() -> None:
    """sin by the series on a dense grid of [−π/2, π/2] against math.sin, odd exactly; the
    halved form (sin(2u)/2 from u) likewise, exactly ±½ at ±π/4."""
    from tweenlib.easing._series import sin_into

    x = np.linspace(-math.pi / 2, math.pi / 2, 20001)
    out, mirrored = np.empty_like(x), np.empty_like(x)
    sin_into(x, out)
    sin_into(-x, mirrored)
    assert np.abs(out - [math.sin(v) for v in x]).max() <= 4e-16
    assert np.array_equal(mirrored, -out)
    assert out[0] == -1.0 and out[-1] == 1.0 and out[10000] == 0.0
    u = 0.5 * x  # exactly x halved
    sin_into(u, out, half=True)
    sin_into(-u, mirrored, half=True)
    assert np.abs(out - [0.5 * math.sin(v) for v in x]).max() <= 2e-16
    assert np.array_equal(mirrored, -out)
    assert out[0] == -0.5 and out[-1] == 0.5 and out[10000] == 0.0


def test_reduced_sine_matches_math_sin_on_any_argument() -> None:
    """sin_reduced (Cody–Waite reduction by π, then the series) within 4e-16 of math.sin on a
    dense grid of [−64, 64] and on elastic's own arguments, odd exactly, in place as well."""
    from tweenlib.easing._series import sin_reduced
    from tweenlib.easing.springy import SIG, W

    x = np.concatenate([np.linspace(-64.0, 64.0, 200_001), (UNIT - SIG) * W])
    got = sin_reduced(x)
    assert np.abs(got - [math.sin(v) for v in x.tolist()]).max() <= 4e-16
    assert np.array_equal(sin_reduced(-x), -got)
    same = x.copy()
    assert sin_reduced(same, out=same) is same and np.array_equal(same, got)


def test_reduced_sine_falls_back_to_np_sin_out_of_its_range() -> None:
    """Beyond |k| < 2²⁰ (k·P1 no longer exact), ±inf or NaN: np.sin's values, whole call."""
    from tweenlib.easing._series import sin_reduced

    x = np.array([0.5, 4e6, -1e300, np.inf, np.nan])
    with np.errstate(invalid="ignore"):
        got, want = sin_reduced(x), np.sin(x)
    assert np.array_equal(got, want, equal_nan=True)
    assert sin_reduced(np.array([])).shape == (0,)


@pytest.mark.parametrize("ease", FACTORY, ids=repr)
def test_factory_and_css_kernels_equal_public(ease: object) -> None:
    """Factory easings, cubic_bezier and steps get a kernel from their batch formula."""
    assert np.array_equal(_run(ease, UNIT), ease(UNIT))  # type: ignore[operator]


def _has_kernel(ease: object) -> bool:
    """Whether :func:`kernel` gives ``ease`` one (it refuses an easing with no batch formula)."""
    try:
        kernel(ease)
    except TypeError:
        return False
    return True


def test_every_builtin_function_has_a_registered_kernel() -> None:
    """Each built-in function has a definition, or (the CSS presets) a batch formula of its
    own that ``kernel`` runs; an easing with neither is refused."""
    missing = [n for n, f in BUILTINS.items() if not _has_kernel(f)]  # (a definition has one)
    assert missing == []
    assert not _has_kernel(lambda t: t)


@given(st.lists(st.floats(0.0, 1.0), min_size=1, max_size=40), st.sampled_from(sorted(BUILTINS)))
def test_kernel_on_any_unit_values(values: list[float], name: str) -> None:
    """Random values in [0, 1]: kernel and public scalar path agree to 1e-12."""
    t = np.array(values)
    got = _run(BUILTINS[name], t)
    want = [BUILTINS[name](v) for v in values]
    assert np.allclose(got, want, rtol=0.0, atol=1e-12)


def test_kernel_on_a_large_slice_runs_in_blocks() -> None:
    """Longer than one block, and on a strided slice of a bigger buffer."""
    t = np.random.default_rng(3).random(2 * BLOCK + 17)
    out = np.zeros(3 * t.size)
    kernel(easing.in_out_expo)(t, out[::3])
    assert np.array_equal(out[::3], easing.in_out_expo(t))
    assert not out[1::3].any()


def test_kernel_leaves_its_input_alone() -> None:
    """A kernel only writes ``out``."""
    for ease in BUILTINS.values():
        t = UNIT.copy()
        _run(ease, t)
        assert np.array_equal(t, UNIT)


def test_kernel_of_a_plain_callable_is_refused() -> None:
    """An arbitrary callable has no batch formula to trust: TypeError naming it."""
    with pytest.raises(TypeError, match=r"ease has no batch kernel, got <function .*<lambda>"):
        kernel(lambda t: t)


@pytest.mark.parametrize(
    "body",
    ["return t if t > 0.5 else 1.0 - t", "u = t\nreturn u * u", "return t ** 3", "return 2.0"],
)
def test_in_place_compiler_refuses_what_it_cannot_translate(body: str) -> None:
    """A branch, a second name for t (a write would reach the input), another power, no t."""
    from tweenlib.easing._inplace import NotInPlaceError, inplace_kernel

    with pytest.raises(NotInPlaceError):
        inplace_kernel(body, {}, frozenset())
