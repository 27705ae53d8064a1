"""MonotoneCubic: no overshoot, monotone where the keys are, scipy pchip oracle, closed forms."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import PchipInterpolator

from tests.helpers import numpy_calls
from tweenlib.curves import MonotoneCubic
from tweenlib.curves.monotone import METHODS

value = st.floats(min_value=-100.0, max_value=100.0, allow_nan=False)
methods = st.sampled_from(METHODS)


@st.composite
def keyframes(draw: Any, min_n: int = 2, dim: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Values (some repeated, to make flat stretches) and strictly increasing times."""
    n = draw(st.integers(min_n, 10))
    pool = draw(st.lists(value, min_size=1, max_size=4))
    rows = draw(
        st.lists(st.tuples(*[st.sampled_from(pool) | value] * dim), min_size=n, max_size=n)
    )
    steps = draw(st.lists(st.floats(0.1, 10.0), min_size=n - 1, max_size=n - 1))
    return np.array(rows, dtype=float), np.concatenate([[0.0], np.cumsum(steps)])


def dense(m: MonotoneCubic, T: np.ndarray, per: int = 40) -> tuple[np.ndarray, np.ndarray]:
    """Times and values sampled densely on every interval (ends included)."""
    u = np.linspace(0.0, 1.0, per)
    x = (T[:-1, None] + u[None, :] * np.diff(T)[:, None]).ravel()
    return x, m.at_time(x)


@given(keyframes(), methods)
def test_no_overshoot_between_keys(data: Any, method: str) -> None:
    """Between two keys the curve stays within their range (every method, every coordinate)."""
    P, T = data
    m = MonotoneCubic(P, times=T, method=method)
    x, y = dense(m, T)
    seg = np.minimum(np.searchsorted(T, x, side="right") - 1, len(T) - 2)
    lo = np.minimum(P[seg], P[seg + 1])
    hi = np.maximum(P[seg], P[seg + 1])
    slack = 1e-12 * max(1.0, float(np.abs(P).max()))
    assert (y >= lo - slack).all() and (y <= hi + slack).all()


@given(st.lists(st.floats(0.0, 50.0), min_size=2, max_size=10), methods)
def test_monotone_keys_give_a_monotone_curve(steps: list[float], method: str) -> None:
    """Non-decreasing keys give a non-decreasing curve (zero steps make flat stretches)."""
    P = np.cumsum(steps)[:, None]
    T = np.arange(float(len(P))) ** 1.5
    m = MonotoneCubic(P, times=T, method=method)
    _, y = dense(m, T)
    assert (np.diff(y[:, 0]) >= -1e-12 * max(1.0, float(P.max()))).all()


@given(keyframes(), methods)
def test_extremes_and_flat_keys_get_zero_slope(data: Any, method: str) -> None:
    """A key that is a local extremum of its neighbours, or next to a repeat, has slope 0."""
    P, T = data
    m = MonotoneCubic(P, times=T, method=method)
    d = np.diff(P[:, 0])
    for i in range(1, len(P) - 1):
        if np.sign(d[i - 1]) * np.sign(d[i]) <= 0.0:  # (a product of tiny steps underflows)
            assert m.slopes[i, 0] == 0.0


@given(keyframes(min_n=2, dim=2))
def test_pchip_equals_scipy_pchip_interpolator(data: Any) -> None:
    """method="pchip" is scipy's PchipInterpolator (values and first derivative)."""
    P, T = data
    m = MonotoneCubic(P, times=T, method="pchip")
    ref = PchipInterpolator(T, P)
    x = np.linspace(T[0], T[-1], 57)
    scale = max(1.0, float(np.abs(P).max()))
    np.testing.assert_allclose(m.at_time(x), ref(x), atol=1e-12 * scale)
    np.testing.assert_allclose(m.slopes, ref(T, 1), atol=1e-11 * scale / np.diff(T).min())


@given(keyframes(min_n=3, dim=2), methods)
def test_reversing_the_keys_mirrors_the_curve(data: Any, method: str) -> None:
    """Keys reversed in time give the same curve run backwards (no order dependence)."""
    P, T = data
    m = MonotoneCubic(P, times=T, method=method)
    r = MonotoneCubic(P[::-1], times=(T[-1] - T)[::-1], method=method)
    x = np.linspace(T[0], T[-1], 31)
    scale = max(1.0, float(np.abs(P).max()))
    np.testing.assert_allclose(r.at_time(T[-1] - x), m.at_time(x), atol=1e-11 * scale)


@given(st.floats(-10, 10), st.floats(-10, 10), st.integers(2, 8), methods)
def test_linear_keys_are_reproduced_exactly(a: float, b: float, n: int, method: str) -> None:
    """Keys on a straight line give that line (slope b everywhere) for every method."""
    T = np.linspace(0.0, 3.0, n) ** 2
    m = MonotoneCubic(a + b * T, times=T, method=method)
    x = np.linspace(0.0, 9.0, 23)
    np.testing.assert_allclose(
        m.at_time(x)[:, 0], a + b * x, atol=1e-12 * (1 + abs(a) + 9 * abs(b))
    )
    np.testing.assert_allclose(m.slopes[:, 0], b, atol=1e-12 * (1 + abs(b)))


def test_fritsch_carlson_closed_form() -> None:
    """Hand-worked slopes: secants (1, 9, 1) with the circle scaling on the steep interval.

    Start 1, 5, 5, 1; the middle interval has α = β = 5/9, inside; the first has
    α = 1, β = 5 (r² = 26 > 9): τ = 3/√26 scales key 1 to 15/√26 and key 0 to 3/√26."""
    m = MonotoneCubic([0.0, 1.0, 10.0, 11.0], method="fritsch-carlson")
    tau = 3.0 / np.sqrt(26.0)
    np.testing.assert_allclose(m.slopes[:, 0], [tau, 5 * tau, 5 * tau, tau], rtol=1e-15)


def test_steffen_closed_form() -> None:
    """Hand-worked Steffen slopes on keys 0, 1, 3, 3.5 at unit times.

    Secants 1, 2, 0.5. Inside: min(1, 2, |1.5|/2) · 2 = 1.5 and min(2, 0.5, 1.25/2) · 2 = 1.
    Start: p0 = 1·1.5 − 2·0.5 = 0.5; end: p = 0.5·1.5 − 2·0.5 = −0.25, opposite sign: 0."""
    m = MonotoneCubic([0.0, 1.0, 3.0, 3.5], method="steffen")
    np.testing.assert_allclose(m.slopes[:, 0], [0.5, 1.5, 1.0, 0.0], rtol=1e-15)


def test_steffen_slopes_never_exceed_twice_the_secants() -> None:
    """|m_i| <= 2 min(|δ_{i−1}|, |δ_i|): Steffen's bound that keeps the curve in range."""
    rng = np.random.default_rng(5)
    y = np.cumsum(rng.uniform(0, 3, 30))
    m = MonotoneCubic(y, times=np.cumsum(rng.uniform(0.1, 2, 30)), method="steffen")
    d = np.abs(np.diff(y) / np.diff(m.times))
    assert (np.abs(m.slopes[1:-1, 0]) <= 2 * np.minimum(d[:-1], d[1:]) + 1e-12).all()


@given(keyframes(min_n=2), methods, st.floats(0.0, 1.0))
def test_scalar_and_batch_paths_agree(data: Any, method: str, frac: float) -> None:
    """at_time on a float and on an array agree to 1e-12."""
    P, T = data
    m = MonotoneCubic(P, times=T, method=method)
    t = float(T[-1] * frac)
    scale = 1e-12 * max(1.0, float(np.abs(P).max()))
    np.testing.assert_allclose(m.at_time(np.array([t]))[0], m.at_time(t), atol=scale)
    np.testing.assert_allclose(
        m.velocity_at_time(np.array([t]))[0], m.velocity_at_time(t), atol=scale * 100
    )


def test_scalar_path_makes_no_numpy_call() -> None:
    """at_time on a float stays in pure Python."""
    m = MonotoneCubic([0.0, 1.0, 1.0, 3.0], times=[0, 1, 2, 4])
    assert numpy_calls(lambda: m.at_time(2.5)) == []


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"values": [1.0]}, ValueError, r"values needs at least 2 points, got 1"),
        ({"values": [0.0, float("inf")]}, ValueError, r"values\[1\] must be finite, got inf"),
        ({"values": [(0, 1), (1,)]}, ValueError, r"values mixes dimensions"),
        ({"method": "fritsch"}, ValueError, r"method must be one of .*fritsch-carlson"),
        ({"method": 3}, TypeError, r"method must be a string"),
        ({"times": [0.0, 0.0, 1.0]}, ValueError, r"times must be strictly increasing"),
        ({"times": [0.0, 1.0]}, ValueError, r"times needs 3 values, got 2"),
    ],
)
def test_bad_input_is_refused_with_the_argument_named(
    kwargs: dict[str, Any], error: type[Exception], match: str
) -> None:
    """Every bad argument raises naming itself."""
    args = {"values": [0.0, 1.0, 3.0], **kwargs}
    with pytest.raises(error, match=match):
        MonotoneCubic(**args)
