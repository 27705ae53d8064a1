"""lerp, inverse_lerp, remap, blend: exact ends, kinds preserved, bad input named."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.strategies import coord, unit
from tweenlib import blend, clamp, inverse_lerp, lerp, remap


@given(coord, coord)
def test_lerp_is_exact_at_both_ends(a: float, b: float) -> None:
    """t = 0 gives a and t = 1 gives b to the last bit."""
    assert lerp(a, b, 0.0) == a
    assert lerp(a, b, 1.0) == b


@given(coord, coord, unit)
def test_lerp_stays_between_the_ends(a: float, b: float, t: float) -> None:
    """On [0, 1] the blend never leaves [min, max] (beyond rounding)."""
    v = lerp(a, b, t)
    lo, hi = min(a, b), max(a, b)
    slack = 1e-12 * max(1.0, abs(a), abs(b))
    assert lo - slack <= v <= hi + slack


def test_lerp_extrapolates() -> None:
    """Outside [0, 1] the line continues."""
    assert lerp(0.0, 10.0, -0.5) == -5.0
    assert lerp(0.0, 10.0, 2.0) == 20.0


def test_lerp_ints_give_float() -> None:
    """Integer ends give a float result."""
    r = lerp(0, 4, 1)
    assert r == 4.0 and isinstance(r, float)


def test_lerp_tuples_and_lists_keep_their_kind() -> None:
    """Sequences blend component-wise and come back as the same kind."""
    assert lerp((0, 0, 0), (2, 4, 6), 0.5) == (1.0, 2.0, 3.0)
    out = lerp([0, 10], [10, 20], 0.1)
    assert isinstance(out, list)
    assert out == pytest.approx([1.0, 11.0])


def test_lerp_arrays_broadcast_with_array_t() -> None:
    """Arrays broadcast; an array t over two points gives one row per t."""
    a, b = np.array([0.0, 0.0]), np.array([10.0, 20.0])
    t = np.array([0.0, 0.5, 1.0])
    out = lerp(a, b, t[:, None])
    assert out.shape == (3, 2)
    np.testing.assert_array_equal(out[0], a)
    np.testing.assert_array_equal(out[2], b)
    np.testing.assert_allclose(out[1], [5.0, 10.0])
    np.testing.assert_allclose(lerp(0.0, 10.0, t), [0.0, 5.0, 10.0])


def test_lerp_objects_with_operators() -> None:
    """Any type with + and scalar * works (complex numbers here)."""
    assert lerp(complex(0, 0), complex(2, 4), 0.5) == complex(1, 2)


def test_lerp_pygame_vector_keeps_its_type() -> None:
    """pygame.Vector2 blends through its own operators."""
    pygame = pytest.importorskip("pygame")
    v = lerp(pygame.Vector2(0, 0), pygame.Vector2(10, 20), 0.5)
    assert isinstance(v, pygame.Vector2) and v == pygame.Vector2(5, 10)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_lerp_rejects_non_finite(bad: float) -> None:
    """NaN or inf in t or a value names the argument."""
    with pytest.raises(ValueError, match=r"t must be finite"):
        lerp(0.0, 1.0, bad)
    with pytest.raises(ValueError, match=r"a must be finite"):
        lerp(bad, 1.0, 0.5)
    with pytest.raises(ValueError, match=r"b\[1\] must be finite"):
        lerp((0.0, 0.0), (1.0, bad), 0.5)
    with pytest.raises(ValueError, match=r"t must be finite"):
        lerp(0.0, 1.0, np.array([0.0, bad]))


def test_lerp_rejects_mismatched_lengths_and_bad_types() -> None:
    """Different lengths name both; strings and junk are TypeErrors."""
    with pytest.raises(ValueError, match=r"len\(a\)=2 and len\(b\)=3"):
        lerp((0, 0), (1, 1, 1), 0.5)
    with pytest.raises(TypeError, match="t must be a real number"):
        lerp(0.0, 1.0, "half")
    with pytest.raises(TypeError, match="cannot blend strings"):
        lerp("a", "b", 0.5)
    with pytest.raises(TypeError, match="needs values with"):
        lerp(object(), object(), 0.5)


@given(coord, coord, unit)
def test_inverse_lerp_undoes_lerp(a: float, b: float, t: float) -> None:
    """inverse_lerp(a, b, lerp(a, b, t)) recovers t."""
    if abs(b - a) < 1e-3:
        return
    assert inverse_lerp(a, b, lerp(a, b, t)) == pytest.approx(t, abs=1e-9)


def test_inverse_lerp_and_remap() -> None:
    """Closed-form values, arrays, and the a == b error."""
    assert inverse_lerp(2.0, 4.0, 3.0) == 0.5
    np.testing.assert_allclose(inverse_lerp(0.0, 10.0, np.array([0.0, 5.0])), [0.0, 0.5])
    assert remap(0.5, 0.0, 1.0, -10.0, 10.0) == 0.0
    assert remap(2.0, 0.0, 1.0, 0.0, 10.0) == 20.0
    with pytest.raises(ValueError, match=r"a != b.*a=1.0, b=1.0"):
        inverse_lerp(1.0, 1.0, 1.0)


def test_clamp() -> None:
    """clamp limits to the range and rejects an inverted one."""
    assert clamp(-1.0) == 0.0 and clamp(0.3) == 0.3 and clamp(7, 0, 5) == 5.0
    with pytest.raises(ValueError, match="lo <= hi"):
        clamp(0.0, 1.0, 0.0)


@given(st.lists(coord, min_size=1, max_size=8), st.data())
def test_blend_with_one_full_weight_is_exact(values: list[float], data: st.DataObject) -> None:
    """A weight vector that picks one value returns that value exactly."""
    k = data.draw(st.integers(0, len(values) - 1))
    weights = [1.0 if i == k else 0.0 for i in range(len(values))]
    assert blend(values, weights) == values[k]


def test_blend_values_and_kinds() -> None:
    """A 35 % / 65 % blend of numbers, tuples, arrays and vectors."""
    assert blend([0.0, 100.0], [0.35, 0.65]) == pytest.approx(65.0)
    assert blend([(0, 0), (10, 10), (20, 0)], [0.25, 0.5, 0.25]) == (10.0, 5.0)
    out = blend([np.zeros(2), np.ones(2)], [0.5, 0.5])
    np.testing.assert_allclose(out, [0.5, 0.5])
    assert blend([complex(0, 0), complex(4, 4)], [0.75, 0.25]) == complex(1, 1)


def test_blend_rejects_bad_weights() -> None:
    """Weights must match the values in number, be finite and sum to 1."""
    with pytest.raises(ValueError, match=r"summing to 0\.9"):
        blend([1.0, 2.0], [0.4, 0.5])
    with pytest.raises(ValueError, match="2 values and 3 weights"):
        blend([1.0, 2.0], [0.5, 0.25, 0.25])
    with pytest.raises(ValueError, match=r"weights\[1\] must be finite"):
        blend([1.0, 2.0], [1.0, math.nan])
    with pytest.raises(ValueError, match="at least one value"):
        blend([], [])
    with pytest.raises(ValueError, match=r"len\(values\[1\]\)=3"):
        blend([(0, 0), (1, 1, 1)], [0.5, 0.5])
