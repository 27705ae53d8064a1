"""interpolate / register_interpolator / interpolator_for: dispatch, built-ins, pygame glue."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from collections.abc import Callable

import numpy as np
import pygame
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.helpers import numpy_calls
from tests.strategies import coord, unit
from tweenlib.interpolate import (
    Interpolator,
    interpolate,
    interpolator_for,
    lerp_angle,
    lerp_color,
    nlerp,
    register_interpolator,
    registered_types,
    registry,
    shortest_angle,
    slerp,
    unregister_interpolator,
)


def _run(code: str) -> subprocess.CompletedProcess[str]:
    """Run ``code`` in a fresh interpreter (module state such as sys.modules starts clean)."""
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, check=False
    )


# --- numbers, sequences, arrays ---------------------------------------------------------


@given(coord, coord)
def test_numbers_are_exact_at_both_ends(a: float, b: float) -> None:
    """t = 0 gives a and t = 1 gives b to the last bit."""
    assert interpolate(a, b, 0.0) == a
    assert interpolate(a, b, 1.0) == b


def test_ints_and_numpy_numbers_give_floats() -> None:
    """Integer and numpy scalar ends blend to a Python float."""
    for a, b in [(0, 4), (np.int64(0), np.int64(4)), (np.float32(0), np.float32(4))]:
        r = interpolate(a, b, 0.25)
        assert r == 1.0 and isinstance(r, float)


@given(st.lists(st.tuples(coord, coord), min_size=1, max_size=6), unit)
def test_tuples_blend_component_wise(pairs: list[tuple[float, float]], t: float) -> None:
    """A tuple blends each component with the number rule and stays a tuple."""
    a = tuple(p[0] for p in pairs)
    b = tuple(p[1] for p in pairs)
    out = interpolate(a, b, t)
    assert isinstance(out, tuple)
    assert out == tuple((1.0 - t) * x + t * y for x, y in pairs)


def test_lists_stay_lists_and_nest() -> None:
    """Lists come back as lists; nested tuples blend recursively."""
    out = interpolate([0, (0, 10)], [4, (2, 20)], 0.5)
    assert out == [2.0, (1.0, 15.0)]
    assert isinstance(out, list)


def test_arrays_blend_and_t_arrays_broadcast_per_row() -> None:
    """Arrays blend element-wise; an array t gives one t per row of (N, dim) values."""
    a, b = np.zeros((3, 2)), np.ones((3, 2)) * 10.0
    np.testing.assert_array_equal(interpolate(a, b, 0.5), np.full((3, 2), 5.0))
    out = interpolate(a, b, np.array([0.0, 0.5, 1.0]))
    np.testing.assert_array_equal(out[:, 0], [0.0, 5.0, 10.0])
    # one point, m knob values: (m, dim), as for tuples
    pts = interpolate(np.array([0.0, 0.0]), np.array([2.0, 4.0]), np.array([0.0, 0.5, 1.0]))
    assert pts.shape == (3, 2)
    tup = interpolate((0.0, 0.0), (2.0, 4.0), np.array([0.0, 0.5, 1.0]))
    np.testing.assert_array_equal(pts, tup)


@given(coord, coord, unit)
def test_scalar_and_batch_paths_agree(a: float, b: float, t: float) -> None:
    """A float t and the same t in an array give the same value (1e-12)."""
    arr = interpolate(a, b, np.array([t]))
    assert arr[0] == pytest.approx(interpolate(a, b, t), abs=1e-12, rel=1e-12)


def test_extrapolates_outside_unit_interval() -> None:
    """Overshooting easings give t outside [0, 1]; the line continues."""
    assert interpolate(0.0, 10.0, 1.5) == 15.0
    assert interpolate((0.0,), (10.0,), -0.5) == (-5.0,)


# --- dispatch ---------------------------------------------------------------------------


def test_interpolator_for_returns_the_registered_function() -> None:
    """The tween engine resolves the function once and calls it per frame."""
    fn = interpolator_for(1.0)
    assert fn is registry.lerp_number
    assert isinstance(fn, Interpolator)
    assert fn(0.0, 2.0, 0.5) == 1.0
    assert interpolator_for((1, 2)) is registry.lerp_sequence


def test_subclasses_use_the_nearest_registered_base() -> None:
    """Lookup walks the MRO: a tuple subclass uses the tuple rule until it gets its own,
    and again once that is unregistered."""

    class Point(tuple[float, float]):
        pass

    before = registered_types()
    assert interpolator_for(Point((0.0, 1.0))) is registry.lerp_sequence

    def halfway(a: Point, b: Point, t: float) -> str:
        return "mine"

    register_interpolator(Point, halfway)
    try:
        assert interpolate(Point((0.0, 1.0)), Point((1.0, 2.0)), 0.5) == "mine"
        assert registered_types() == [*before, Point]
    finally:
        unregister_interpolator(Point)
    assert registered_types() == before
    assert interpolate(Point((0.0, 1.0)), Point((1.0, 2.0)), 0.5) == (0.5, 1.5)


def test_register_replaces_an_existing_interpolator() -> None:
    """Registering for a type that has one replaces it (in its place in the order)."""
    before, original = registered_types(), interpolator_for(0.0)
    register_interpolator(float, lambda a, b, t: -1.0)
    try:
        assert interpolate(0.0, 1.0, 0.5) == -1.0 and registered_types() == before
    finally:
        register_interpolator(float, original)
    assert interpolate(0.0, 1.0, 0.5) == 0.5


def test_unregister_restores_a_built_in_refusal_and_names_a_bad_argument() -> None:
    """Unregistering bool refuses it again (it would pass as an int otherwise); a type with
    no interpolator of its own, or a non-type, is named and changes nothing."""
    register_interpolator(bool, lambda a, b, t: b if t >= 0.5 else a)
    try:
        assert interpolate(False, True, 0.75) is True
    finally:
        unregister_interpolator(bool)
    assert bool not in registered_types()
    with pytest.raises(TypeError, match=r"no interpolator for bool.*not a quantity to blend"):
        interpolate(True, False, 0.5)  # (a miss: the pygame glue registers its types now)

    class Meters(float):
        pass

    before = registered_types()

    with pytest.raises(ValueError, match=r"type_ has no interpolator registered.*Meters"):
        unregister_interpolator(Meters)
    with pytest.raises(TypeError, match=r"type_ must be a class, got 'float'"):
        unregister_interpolator("float")  # type: ignore[arg-type]
    assert registered_types() == before and interpolate(Meters(1.0), 3.0, 0.5) == 2.0


def test_register_rejects_non_types_and_non_callables() -> None:
    """Bad arguments to register_interpolator are named."""
    with pytest.raises(TypeError, match=r"type_ must be a class, got 3"):
        register_interpolator(3, lambda a, b, t: a)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"fn must be callable.*got 'x'"):
        register_interpolator(float, "x")  # type: ignore[arg-type]


def test_unknown_type_says_what_is_registered() -> None:
    """A type with no interpolator raises TypeError naming it and the known types."""

    class Blob:
        pass

    with pytest.raises(TypeError, match=r"no interpolator for .*Blob.*registered: .*float"):
        interpolate(Blob(), Blob(), 0.5)


def test_bools_and_strings_are_refused_with_a_reason() -> None:
    """bool would otherwise pass as int; strings point at lerp_color."""
    with pytest.raises(TypeError, match=r"no interpolator for bool"):
        interpolate(True, False, 0.5)
    with pytest.raises(TypeError, match=r"for hex colours use lerp_color"):
        interpolate("#ff0000", "#00ff00", 0.5)


# --- bad input --------------------------------------------------------------------------


@pytest.mark.parametrize("t", [float("nan"), float("inf"), -float("inf")])
def test_non_finite_t_is_refused(t: float) -> None:
    """A NaN or infinite knob names t and shows the value."""
    with pytest.raises(ValueError, match=r"t must be finite, got (nan|inf|-inf)"):
        interpolate(0.0, 1.0, t)
    with pytest.raises(ValueError, match=r"t must be finite"):
        interpolate((0.0,), (1.0,), t)


def test_non_finite_values_are_refused() -> None:
    """A NaN or infinite value is named with its position."""
    with pytest.raises(ValueError, match=r"a must be finite, got nan"):
        interpolate(float("nan"), 1.0, 0.5)
    with pytest.raises(ValueError, match=r"b\[1\] must be finite, got inf"):
        interpolate((0.0, 0.0), (1.0, float("inf")), 0.5)
    with pytest.raises(ValueError, match=r"a must be finite, got .*nan.* in array"):
        interpolate(np.array([np.nan]), np.array([1.0]), 0.5)


def test_mismatched_lengths_name_both() -> None:
    """Tuples of different lengths and arrays of different shapes are refused."""
    with pytest.raises(ValueError, match=r"len\(a\)=2 and len\(b\)=3"):
        interpolate((0, 0), (1, 1, 1), 0.5)
    with pytest.raises(ValueError, match=r"a.shape=\(2,\) and b.shape=\(3,\)"):
        interpolate(np.zeros(2), np.zeros(3), 0.5)


def test_mixed_kinds_are_refused() -> None:
    """A number cannot blend with a tuple, nor a tuple with a number."""
    with pytest.raises(TypeError, match=r"b must be a number like a=0.0, got \(1, 2\)"):
        interpolate(0.0, (1, 2), 0.5)
    with pytest.raises(TypeError, match=r"b must be a tuple or list like a=\(0, 0\), got 1"):
        interpolate((0, 0), 1, 0.5)


# --- pygame -----------------------------------------------------------------------------


def test_vectors_come_back_as_the_same_type() -> None:
    """Vector2 and Vector3 blend per component, exact ends, and allow overshoot."""
    a, b = pygame.Vector2(0, 0), pygame.Vector2(10, 20)
    out = interpolate(a, b, 0.25)
    assert type(out) is pygame.Vector2 and out == pygame.Vector2(2.5, 5)
    assert interpolate(a, b, 1.0) == b
    assert interpolate(a, b, 1.5) == pygame.Vector2(15, 30)  # Vector2.lerp refuses this
    v3 = interpolate(pygame.Vector3(0, 0, 0), pygame.Vector3(2, 4, 6), 0.5)
    assert type(v3) is pygame.Vector3 and v3 == pygame.Vector3(1, 2, 3)


def test_vector_batch_path_gives_rows() -> None:
    """An array t gives an (m, dim) array equal to the scalar results."""
    a, b = pygame.Vector2(1, 2), pygame.Vector2(3, 8)
    ts = np.array([0.0, 0.3, 1.0])
    out = interpolate(a, b, ts)
    assert out.shape == (3, 2)
    for row, t in zip(out, ts, strict=True):
        np.testing.assert_allclose(row, tuple(interpolate(a, b, float(t))), atol=1e-12)


def test_vector_bad_input() -> None:
    """Mixed dimensions, a non-vector b and NaN components are named."""
    with pytest.raises(ValueError, match=r"len\(a\)=2 and len\(b\)=3"):
        interpolate(pygame.Vector2(0, 0), pygame.Vector3(1, 1, 1), 0.5)
    with pytest.raises(TypeError, match=r"b must be a vector like a="):
        interpolate(pygame.Vector2(0, 0), 3.0, 0.5)
    with pytest.raises(ValueError, match=r"b\[0\] must be finite, got nan"):
        interpolate(pygame.Vector2(0, 0), pygame.Vector2(float("nan"), 0), 0.5)


def test_pygame_color_blends_in_hsv() -> None:
    """pygame.Color goes through lerp_color (HSV) and comes back as pygame.Color."""
    out = interpolate(pygame.Color(255, 0, 0), pygame.Color(0, 255, 0), 0.5)
    assert type(out) is pygame.Color
    assert tuple(out) == (255, 255, 0, 255)


def test_import_works_without_pygame() -> None:
    """With pygame blocked, tweenlib.interpolate imports and blends; glue never loads."""
    proc = _run(
        """
        import sys
        sys.modules["pygame"] = None  # makes `import pygame` raise ImportError
        import tweenlib, tweenlib.interpolate as ti
        assert ti.interpolate((0, 0), (2, 2), 0.5) == (1.0, 1.0)
        assert ti.lerp_color((255, 0, 0), (0, 255, 0), 0.5) == (255, 255, 0)
        try:
            ti.interpolate(object(), object(), 0.5)
        except TypeError:
            pass
        assert "tweenlib.pygame_glue" not in sys.modules
        print("ok")
        """
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "ok"


def test_importing_interpolate_does_not_import_pygame() -> None:
    """Even where pygame is installed, importing tweenlib.interpolate leaves it unloaded."""
    proc = _run(
        """
        import sys
        import tweenlib.interpolate
        print("pygame" in sys.modules)
        """
    )
    assert proc.stdout.strip() == "False", proc.stderr


def test_glue_loads_lazily_and_keeps_user_registrations() -> None:
    """The first pygame value loads the glue, which does not override the user's choice."""
    proc = _run(
        """
        import os, sys
        os.environ["PYGAME_HIDE_SUPPORT_PROMPT"] = "1"
        import pygame
        from tweenlib.interpolate import interpolate, register_interpolator
        register_interpolator(pygame.Vector2, lambda a, b, t: "mine")
        assert "tweenlib.pygame_glue" not in sys.modules
        c = interpolate(pygame.Color(0, 0, 0), pygame.Color(255, 255, 255), 1.0)
        assert "tweenlib.pygame_glue" in sys.modules and tuple(c) == (255, 255, 255, 255)
        print(interpolate(pygame.Vector2(), pygame.Vector2(), 0.5))
        """
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "mine"


# --- the scalar path stays out of numpy -------------------------------------------------


@pytest.mark.parametrize(
    "call",
    [
        lambda: interpolate(1.0, 2.0, 0.3),
        lambda: interpolate(1, 2, 0.3),
        lambda: interpolate((1.0, 2), [3, 4.0], 0.3),
        lambda: interpolate(pygame.Vector2(1, 2), pygame.Vector2(3, 4), 0.3),
        lambda: lerp_color((200, 30, 90), "#10a0c080", 0.3, space="oklch", hue="longer"),
        lambda: lerp_color(pygame.Color(1, 2, 3), (4.0, 5.0, 6.0), 0.3, space="linear"),
        lambda: lerp_angle(10.0, 300.0, 0.3, degrees=True),
        lambda: shortest_angle(1.0, -3.0),
        lambda: slerp((1.0, 0.0, 0.0, 0.0), (0.5, 0.5, 0.5, 0.5), 0.3),
        lambda: nlerp((1, 0, 0, 0), [0.0, 0.0, 0.0, 2.0], 0.3),
    ],
)
def test_scalar_paths_make_no_numpy_call(call: Callable[[], object]) -> None:
    """A float t and plain values never enter numpy, and come out as plain Python values."""
    call()  # warm-up: first calls may import or cache
    assert numpy_calls(call) == []
    out = call()
    parts = out if isinstance(out, (tuple, list)) else [out]
    assert all(type(p) in (float, int, str) for p in parts) or type(out) in (
        pygame.Vector2,
        pygame.Color,
        str,
    )
