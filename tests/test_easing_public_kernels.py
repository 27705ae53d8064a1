"""The public array path of the easings whose kernel is that path (``_core.on_array``)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.strategies import unit
from tweenlib import easing
from tweenlib.easing._core import BLOCK, BUILTINS, DEFINITIONS, blocked, kernel

EDGES = [0.0, 1.0, 0.5, 0.5 - 2**-54, 0.5 + 2**-53, 1 / 2.75, 2 / 2.75, 2.5 / 2.75, 5e-324]
UNIT = np.concatenate([EDGES, np.random.default_rng(5).random(3000)])

#: The array formula of each built-in whose public array path is its kernel.
FORMULAS = {name: d.array for name, d in DEFINITIONS.items() if d.direct}
#: The series sine instead of np.sin: the sine easings' own kernels and the in-place ones.
SERIES = {"in_sine", "out_sine", "in_out_sine", "in_elastic", "out_elastic"}


def test_the_direct_kernels_are_the_hand_written_and_in_place_ones() -> None:
    """Hand-written: polynomials (but out_quad), linear, sine in/out/in_out, bounce in/out;
    compiled in place from their source: out_quad, back, expo, circ and elastic in/out; not
    the wrappers."""
    want = {"linear", "in_sine", "out_sine", "in_out_sine", "in_bounce", "out_bounce"}
    want |= {f"{v}_{f}" for f in ("back", "expo", "circ", "elastic") for v in ("in", "out")}
    want |= {f"{v}_{f}" for f in ("quad", "cubic", "quart", "quint")
             for v in ("in", "out", "in_out", "out_in")}  # fmt: skip
    assert set(FORMULAS) == want
    assert all(kernel(BUILTINS[n]) is DEFINITIONS[n].kernel for n in want)


@pytest.mark.parametrize("name", sorted(set(FORMULAS) - SERIES))
def test_public_array_path_keeps_the_batch_formula_bits(name: str) -> None:
    """The kernel path returns what the batch formula returned, to the bit, also on 2-D,
    strided and multi-block input."""
    f, formula = BUILTINS[name], FORMULAS[name]
    assert np.array_equal(f(UNIT), formula(UNIT))
    big = np.random.default_rng(9).random((3, BLOCK + 7))
    assert np.array_equal(f(big), blocked(formula, big))
    assert np.array_equal(f(big[:, ::2]), formula(big[:, ::2]))
    assert np.array_equal(f(big.T), formula(big.T))


@pytest.mark.parametrize("name", sorted(SERIES))
def test_sine_public_path_within_4e16_of_np_sin_with_exact_ends(name: str) -> None:
    """The series sine: within 4e-16 of the np.sin formula and of math.sin per element."""
    f = BUILTINS[name]
    got = f(UNIT)
    assert np.abs(got - FORMULAS[name](UNIT)).max() <= 4e-16
    ends = f(np.array([0.0, 0.5, 1.0]))
    assert ends[0] == 0.0 and ends[2] == 1.0
    assert name != "in_out_sine" or ends[1] == 0.5
    if name == "in_out_sine":
        exact = [0.5 - 0.5 * math.cos(math.pi * v) for v in UNIT.tolist()]
        assert np.abs(got - exact).max() <= 5e-16


@given(st.lists(unit, min_size=1, max_size=40), st.sampled_from(sorted(FORMULAS)))
def test_public_array_path_on_any_unit_values(values: list[float], name: str) -> None:
    """Random values in [0, 1]: the kernel path and the scalar path agree to 1e-15."""
    got = BUILTINS[name](np.array(values))
    want = [BUILTINS[name](v) for v in values]
    assert np.allclose(got, want, rtol=0.0, atol=1e-15)


def test_dust_is_clamped_before_the_kernel_and_input_left_alone() -> None:
    """Dust outside [0, 1] becomes the exact end; the caller's array is not written."""
    t = np.array([-1e-12, 0.25, 1 + 1e-12])
    keep = t.copy()
    for name in FORMULAS:
        out = BUILTINS[name](t)
        assert out[0] == 0.0 and out[2] == 1.0 and out[1] == BUILTINS[name](0.25)
    assert np.array_equal(t, keep)


def test_bad_arrays_still_raise_before_any_kernel_runs() -> None:
    """NaN or far values anywhere in a multi-block array raise naming t and the value."""
    t = np.random.default_rng(1).random(BLOCK + 3)
    t[-1] = np.nan
    with pytest.raises(ValueError, match=r"t must be finite, got nan in array"):
        easing.out_bounce(t)
    t[-1] = -0.5
    with pytest.raises(ValueError, match=r"t must be in \[0, 1\], got -0.5 in array"):
        easing.in_out_cubic(t)
