"""tweenlib.easing.compose: reflected and halves reproduce Penner's compositions."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given

from tests.strategies import unit
from tweenlib import easing
from tweenlib.easing import halves, reflected

SHAPES = ["quad", "cubic", "quart", "quint", "sine", "expo", "circ", "bounce"]


@pytest.mark.parametrize("shape", SHAPES)
def test_reflecting_in_gives_out_and_halves_give_in_out_and_out_in(shape: str) -> None:
    """reflected(in_X) = out_X; halves(in_X, out_X) = in_out_X; halves(out_X, in_X) = out_in_X."""
    f_in, f_out = getattr(easing, f"in_{shape}"), getattr(easing, f"out_{shape}")
    t = np.linspace(0.0, 1.0, 257)
    np.testing.assert_allclose(reflected(f_in)(t), f_out(t), rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        halves(f_in, f_out)(t), getattr(easing, f"in_out_{shape}")(t), atol=1e-12
    )
    np.testing.assert_allclose(
        halves(f_out, f_in)(t), getattr(easing, f"out_in_{shape}")(t), atol=1e-12
    )


@given(unit)
def test_scalar_and_array_paths_agree_and_the_middle_is_exact(t: float) -> None:
    """Both constructions give the same float as their array path; halves(·)(½) is ½."""
    made = [reflected(easing.in_back), halves(easing.in_elastic, easing.out_bounce)]
    for f in made:
        assert f(t) == pytest.approx(float(f(np.array([t]))[0]), abs=1e-12)
    assert made[1](0.5) == 0.5 and made[1](0.0) == 0.0 and made[1](1.0) == 1.0


def test_names_show_the_parts_and_bad_parts_are_refused() -> None:
    """The repr names the parts; a non-callable part is a TypeError naming it."""
    assert repr(halves(easing.in_quad, easing.out_quad)).startswith("halves(<function in_quad")
    assert repr(reflected(easing.in_quad, "mine")) == "mine"
    with pytest.raises(TypeError, match=r"second must be an easing \(a callable\), got 3"):
        halves(easing.in_quad, 3)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"ease must be an easing \(a callable\), got None"):
        reflected(None)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"t must be in \[0, 1\], got 2.0"):
        reflected(easing.in_quad)(2.0)
