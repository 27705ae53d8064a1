"""QuaternionSpline: scipy Slerp / RotationSpline oracles, keys, C1, shortest arc, constant
angular speed."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

from tests.helpers import numpy_calls
from tweenlib.curves import QuaternionSpline
from tweenlib.curves._quat import chord_angle
from tweenlib.curves.quaternion import METHODS

methods = st.sampled_from(METHODS)


def wxyz(r: Rotation) -> np.ndarray:
    """scipy's scalar-last quaternions as (w, x, y, z)."""
    return np.roll(r.as_quat(), 1, axis=-1)


def xyzw(q: Any) -> np.ndarray:
    return np.roll(np.asarray(q), -1, axis=-1)


def same_rotation(a: Any, b: Any, atol: float) -> None:
    """q and −q are one rotation: |a·b| = 1."""
    dots = np.abs(np.sum(np.atleast_2d(a) * np.atleast_2d(b), axis=-1))
    np.testing.assert_allclose(dots, 1.0, atol=atol)


@st.composite
def key_sets(draw: Any, min_n: int = 2) -> np.ndarray:
    n = draw(st.integers(min_n, 6))
    seed = draw(st.integers(0, 2**31 - 1))
    return wxyz(Rotation.random(n, random_state=seed))


@given(key_sets(min_n=2), methods)
def test_keys_are_passed_exactly(keys: np.ndarray, method: str) -> None:
    """spline_t = i gives key i (hemisphere-aligned) to the bit; the rotation is the key's."""
    q = QuaternionSpline(keys, method=method)
    for i in range(len(keys)):
        assert q(float(i)) == tuple(q.keys[i].tolist())
    same_rotation(q.keys, keys, 1e-15)


@given(key_sets(min_n=2), methods, st.floats(0.0, 1.0))
def test_unit_and_scalar_batch_agree(keys: np.ndarray, method: str, frac: float) -> None:
    """Every output is a unit quaternion; float and array paths agree to 1e-12."""
    q = QuaternionSpline(keys, method=method)
    s = frac * q.n_segments
    one = np.array(q(s))
    assert abs(np.linalg.norm(one) - 1.0) <= 1e-15
    np.testing.assert_allclose(q(np.array([s]))[0], one, atol=1e-12)


def test_two_keys_equal_scipy_slerp() -> None:
    """With two keys both methods are the slerp of scipy's Slerp."""
    keys = Rotation.random(2, random_state=7)
    ref = Slerp([0.0, 1.0], keys)
    s = np.linspace(0.0, 1.0, 11)
    for method in METHODS:
        q = QuaternionSpline(wxyz(keys), method=method)
        same_rotation(q(s), wxyz(ref(s)), 1e-13)


@pytest.mark.parametrize("method", METHODS)
def test_even_turns_about_one_axis_are_a_uniform_rotation(method: str) -> None:
    """Keys 0, a, 2a, ... about one axis give angle a·spline_t exactly, as RotationSpline."""
    axis = np.array([1.0, 2.0, 2.0]) / 3.0
    angles = 0.7 * np.arange(5)
    keys = Rotation.from_rotvec(angles[:, None] * axis)
    q = QuaternionSpline(wxyz(keys), method=method)
    s = np.linspace(0.0, 4.0, 41)
    expected = Rotation.from_rotvec((0.7 * s)[:, None] * axis)
    same_rotation(q(s), wxyz(expected), 1e-12)
    same_rotation(q(s), wxyz(RotationSpline(np.arange(5.0), keys)(s)), 1e-12)
    assert q.angle == pytest.approx(0.7 * 4, rel=1e-9)


def _angular_velocity(q: QuaternionSpline, s: float, side: float, h: float = 1e-6) -> np.ndarray:
    a, b = (q(s), q(s + side * h)) if side > 0 else (q(s - h), q(s))
    return (Rotation.from_quat(xyzw(b)) * Rotation.from_quat(xyzw(a)).inv()).as_rotvec() / h


@settings(max_examples=25)
@given(key_sets(min_n=3), methods)
def test_angular_velocity_is_continuous_at_the_keys(keys: np.ndarray, method: str) -> None:
    """C1: the angular velocity just before and just after every interior key agree."""
    q = QuaternionSpline(keys, method=method)
    for i in range(1, len(keys) - 1):
        before, after = _angular_velocity(q, float(i), -1), _angular_velocity(q, float(i), 1)
        np.testing.assert_allclose(before, after, atol=1e-3 * (1.0 + np.abs(after).max()))


def test_catmull_rom_with_uneven_times_is_c1_in_time() -> None:
    """With times, the Barry–Goldman pyramid keeps the angular velocity per second smooth."""
    keys = wxyz(Rotation.random(5, random_state=2))
    times = [0.0, 1.0, 3.0, 3.5, 5.0]
    q = QuaternionSpline(keys, times=times, method="catmull-rom")
    h = 1e-6
    for t in times[1:-1]:

        def w(a: float, b: float) -> np.ndarray:
            r = (
                Rotation.from_quat(xyzw(q.at_time(b)))
                * Rotation.from_quat(xyzw(q.at_time(a))).inv()
            )
            return r.as_rotvec() / h

        np.testing.assert_allclose(w(t - h, t), w(t, t + h), atol=1e-3)
        same_rotation(q.at_time(t), q.keys[times.index(t)], 1e-15)


@given(key_sets(min_n=3), st.lists(st.booleans(), min_size=6, max_size=6), methods)
def test_flipping_key_signs_changes_nothing(
    keys: np.ndarray, flips: list[bool], method: str
) -> None:
    """q and −q are one rotation: flipped keys give the same rotations (shortest arc)."""
    sign = np.where(np.array(flips[: len(keys)]), -1.0, 1.0)
    a = QuaternionSpline(keys, method=method)
    b = QuaternionSpline(keys * sign[:, None], method=method)
    s = np.linspace(0.0, a.n_segments, 17)
    same_rotation(a(s), b(s), 1e-12)


def test_smooth_motion_is_followed_like_scipy_rotation_spline() -> None:
    """Keys sampled from a smooth motion: both methods stay as close to it as scipy's
    RotationSpline does (within a small factor)."""
    t = np.linspace(0.0, 2.0, 9)
    truth = lambda x: Rotation.from_euler("zyx", np.column_stack([x, np.sin(x), 0.3 * x * x]))  # noqa: E731
    fine = np.linspace(0.0, 2.0, 201)
    ref_err = (RotationSpline(t, truth(t))(fine) * truth(fine).inv()).magnitude().max()
    for method in METHODS:
        q = QuaternionSpline(wxyz(truth(t)), times=t, method=method)
        err = (Rotation.from_quat(xyzw(q.at_time(fine))) * truth(fine).inv()).magnitude().max()
        assert err <= 20 * ref_err + 1e-9


@given(key_sets(min_n=2), methods, st.floats(0.0, 1.0))
@settings(max_examples=8, deadline=None)
def test_at_angle_has_turned_through_that_angle(keys: np.ndarray, method: str, f: float) -> None:
    """The rotation at_angle(a) has swept a (a dense chord sum, to 1e-8 of the total);
    at_angle(angle) is the last key; float and array agree."""
    q = QuaternionSpline(keys, method=method)
    a = f * q.angle
    s = q.spline_t_at_angle(a)
    P = q(np.linspace(0.0, s, 50001))
    assert abs(chord_angle(P[:-1], P[1:]).sum() - a) <= 1e-8 * q.angle
    assert q.at_angle(q.angle) == tuple(q.keys[-1].tolist())
    np.testing.assert_allclose(q.at_angle(np.array([a]))[0], q.at_angle(a), atol=1e-12)


def test_constant_speed_at_time() -> None:
    """constant_speed=True: at_time sweeps the angle uniformly over the times."""
    keys = wxyz(Rotation.from_rotvec([[0, 0, 0], [0, 0, 0.2], [0, 0, 1.5]]))
    q = QuaternionSpline(keys, times=[0.0, 1.0, 2.0], constant_speed=True)
    t = np.linspace(0.0, 2.0, 9)
    steps = chord_angle(q.at_time(t)[:-1], q.at_time(t)[1:])
    np.testing.assert_allclose(steps, q.angle / 8, rtol=1e-6)
    np.testing.assert_allclose(q.at_time(0.5), q.at_time(np.array([0.5]))[0], atol=1e-12)


def test_closed_loops_back_to_the_first_key() -> None:
    """closed=True: n segments, spline_t = n is the first key's rotation, and it wraps."""
    keys = wxyz(Rotation.random(4, random_state=9))
    for method in METHODS:
        q = QuaternionSpline(keys, closed=True, method=method)
        assert q.n_segments == 4
        same_rotation(q(4.0), keys[0], 1e-15)
        np.testing.assert_allclose(q(5.25), q(1.25), atol=1e-15)
        before, after = _angular_velocity(q, 4.0, -1), _angular_velocity(q, 0.0, 1)
        np.testing.assert_allclose(before, after, atol=1e-3 * (1 + np.abs(after).max()))


def test_scalar_path_makes_no_numpy_call() -> None:
    """Evaluating at a float stays in pure Python."""
    keys = wxyz(Rotation.random(4, random_state=1))
    for method in METHODS:
        q = QuaternionSpline(keys, method=method)
        assert numpy_calls(lambda q=q: (q(0.3), q(2.9))) == []


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"keys": [(1, 0, 0, 0)]}, ValueError, r"keys needs at least 2 quaternions, got 1"),
        ({"keys": [(1, 0, 0), (1, 0, 0)]}, ValueError, r"keys must have shape \(n, 4\)"),
        ({"keys": [(1, 0, 0, 0), (0, 0, 0, 0)]}, ValueError, r"keys\[1\] must have non-zero"),
        ({"keys": [(1, 0, 0, 0), (math.nan, 0, 0, 1)]}, ValueError, r"keys must be finite"),
        ({"keys": "wxyz"}, TypeError, r"keys must be a sequence of \(w, x, y, z\)"),
        ({"method": "slurp"}, ValueError, r"method must be one of \['squad', 'catmull-rom'\]"),
        ({"times": [0.0, 0.0]}, ValueError, r"times must be strictly increasing"),
        ({"times": [0.0, 1.0, 2.0]}, ValueError, r"times needs 2 values, got 3"),
        ({"closed": "yes"}, TypeError, r"closed must be True or False"),
        ({"constant_speed": 1}, TypeError, r"constant_speed must be True or False"),
    ],
)
def test_bad_input_is_refused_with_the_argument_named(
    kwargs: dict[str, Any], error: type[Exception], match: str
) -> None:
    """Every bad argument raises naming itself."""
    args = {"keys": [(1, 0, 0, 0), (0, 0, 0, 1)], **kwargs}
    with pytest.raises(error, match=match):
        QuaternionSpline(**args)


def test_bad_queries_are_refused() -> None:
    """spline_t, time and angle out of range are named."""
    q = QuaternionSpline([(1, 0, 0, 0), (0, 0, 0, 1)], times=[0.0, 2.0])
    with pytest.raises(ValueError, match=r"spline_t must be in \[0, 1\], got 1.5"):
        q(1.5)
    with pytest.raises(ValueError, match=r"spline_t must be in \[0, 1\], got -2.0"):
        q(np.array([0.5, -2.0]))
    with pytest.raises(ValueError, match=r"time must be in \[0.0, 2.0\], got 3.0"):
        q.at_time(3.0)
    with pytest.raises(ValueError, match=r"angle must be in \[0, "):
        q.at_angle(4.0)
