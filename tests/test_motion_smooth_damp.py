"""SmoothDamp: the exact critically damped follow, frame-rate independent, speed-limited."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from tweenlib.motion import SmoothDamp

#: 0 → 10, smooth_time 0.3, after 1 s: 10 − 10·(1 + ω)·e^{−ω} with ω = 20/3, evaluated with
#: 40-digit decimal arithmetic (decimal.Decimal.exp), and its velocity 10·ω²·e^{−ω}.
REF_VALUE = 9.902431408563948028544536
REF_VELOCITY = 0.5656150228176925881476168

splits = st.lists(st.floats(0.001, 1.0), min_size=1, max_size=10)
values = st.floats(-1e3, 1e3)


def run(sd: SmoothDamp, parts: list[float], target: Any) -> Any:
    for dt in parts:
        out = sd.update(dt, target)
    return out


def per_frame_clamp(
    x: float, g: float, smooth_time: float, top: float, dt: float, n: int
) -> float:
    """Unity's max-speed rule (clamp the target to max_speed·smooth_time every frame), with
    the exact exponential instead of its polynomial: what SmoothDamp tends to as dt → 0."""
    w, v = 2.0 / smooth_time, 0.0
    for _ in range(n):
        change = max(-top * smooth_time, min(top * smooth_time, x - g))
        goal = x - change
        c2 = v + w * change
        e = math.exp(-w * dt)
        x, v = goal + (change + c2 * dt) * e, (v - w * c2 * dt) * e
    return x


@pytest.mark.parametrize("n", [1, 2, 3, 7, 60, 144, 1000])
def test_reference_value_for_every_split(n: int) -> None:
    """0 → 10 with smooth_time 0.3 is at 9.902431408563948 after 1 s, however it is cut."""
    sd = SmoothDamp(0.0, smooth_time=0.3)
    assert run(sd, [1.0 / n] * n, 10.0) == pytest.approx(REF_VALUE, abs=1e-12)
    assert sd.velocity == pytest.approx(REF_VELOCITY, abs=1e-12)


@given(splits, values, values, values, st.floats(0.01, 5.0))
def test_frame_split_invariance(
    parts: list[float], x0: float, v0: float, g: float, smooth_time: float
) -> None:
    """Any split toward a fixed target matches one update of the whole span to 1e-12."""
    whole = SmoothDamp(x0, smooth_time, velocity=v0)
    pieces = SmoothDamp(x0, smooth_time, velocity=v0)
    whole.update(math.fsum(parts), g)
    run(pieces, parts, g)
    scale = max(1.0, abs(x0), abs(g), abs(v0))
    assert pieces.value == pytest.approx(whole.value, abs=1e-12 * scale)
    assert pieces.velocity == pytest.approx(whole.velocity, abs=1e-12 * scale / smooth_time)


@pytest.mark.parametrize("t", [0.1, 0.9, 4.0])
def test_matches_solve_ivp(t: float) -> None:
    """The closed form agrees with integrating x'' = −2ω x' − ω²(x − g) numerically."""
    w = 2.0 / 0.45
    sol = solve_ivp(
        lambda _t, y: [y[1], -2.0 * w * y[1] - w * w * (y[0] - 3.0)],
        (0.0, t),
        [-1.0, 6.0],
        method="DOP853",
        rtol=1e-13,
        atol=1e-13,
    )
    sd = SmoothDamp(-1.0, 0.45, velocity=6.0)
    assert sd.update(t, 3.0) == pytest.approx(sol.y[0, -1], abs=1e-10)
    assert sd.velocity == pytest.approx(sol.y[1, -1], abs=1e-9)


def test_unlike_the_polynomial_shortcut_it_does_not_drift_with_frame_rate() -> None:
    """The GPG4 polynomial e^{−x} ≈ 1/(1 + x + 0.48x² + 0.235x³) differs between 30 and 240
    fps; the exact form does not."""

    def polynomial(n: int) -> float:
        x, v, w, dt = 0.0, 0.0, 2.0 / 0.3, 1.0 / n
        for _ in range(n):
            k = w * dt
            e = 1.0 / (1.0 + k + 0.48 * k * k + 0.235 * k * k * k)
            change = x - 10.0
            temp = (v + w * change) * dt
            v, x = (v - w * temp) * e, 10.0 + (change + temp) * e
        return x

    assert abs(polynomial(30) - polynomial(240)) > 1e-6
    ours = [run(SmoothDamp(0.0, 0.3), [1.0 / n] * n, 10.0) for n in (30, 240)]
    assert ours[0] == pytest.approx(ours[1], abs=1e-13)


def test_dt_zero_changes_nothing() -> None:
    """update(0, target) returns the value unchanged and keeps the velocity."""
    sd = SmoothDamp(2.5, 0.2, velocity=1.0)
    assert sd.update(0.0, 9.0) == 2.5 and sd.velocity == 1.0


@given(splits, values, values, st.floats(0.5, 50.0), st.floats(0.05, 2.0))
def test_max_speed_keeps_frame_split_invariance(
    parts: list[float], x0: float, g: float, top: float, smooth_time: float
) -> None:
    """With a speed limit, splits toward a fixed target still agree (far and near phases)."""
    whole = SmoothDamp(x0, smooth_time, max_speed=top)
    pieces = SmoothDamp(x0, smooth_time, max_speed=top)
    span = 4.0 * math.fsum(parts)
    whole.update(span, g)
    run(pieces, [4.0 * p for p in parts], g)
    scale = max(1.0, abs(x0), abs(g))
    assert pieces.value == pytest.approx(whole.value, abs=1e-12 * scale)
    assert pieces.velocity == pytest.approx(whole.velocity, abs=1e-11 * scale / smooth_time)


@given(
    splits,
    st.tuples(values, values),
    st.tuples(values, values),
    st.tuples(st.floats(-50, 50), st.floats(-50, 50)),
)
def test_max_speed_split_invariance_for_vectors(
    parts: list[float], x0: tuple[float, float], g: tuple[float, float], v0: tuple[float, float]
) -> None:
    """Vectors too, even with a velocity across the line to the target."""
    whole = SmoothDamp(x0, 0.3, max_speed=20.0, velocity=v0)
    pieces = SmoothDamp(x0, 0.3, max_speed=20.0, velocity=v0)
    whole.update(5.0 * math.fsum(parts), g)
    run(pieces, [5.0 * p for p in parts], g)
    scale = max(1.0, *map(abs, x0 + g + v0))
    assert pieces.value == pytest.approx(whole.value, abs=1e-12 * scale)


@pytest.mark.parametrize(("x0", "g", "top"), [(0.0, 100.0, 10.0), (50.0, -20.0, 33.0)])
def test_max_speed_is_the_limit_of_the_per_frame_clamp(x0: float, g: float, top: float) -> None:
    """Unity's clamp-every-frame rule converges, as dt → 0, to our exact two-phase motion."""
    for t in (1.0, 3.0, 12.0):
        ours = SmoothDamp(x0, 0.3, max_speed=top).update(t, g)
        n = int(t / 2e-4)
        coarse = per_frame_clamp(x0, g, 0.3, top, t / n, n)
        fine = per_frame_clamp(x0, g, 0.3, top, t / (2 * n), 2 * n)
        # the per-frame rule is first order in dt: Richardson's 2·fine − coarse cancels that
        assert ours == pytest.approx(2.0 * fine - coarse, abs=1e-4)
        assert abs(ours - fine) <= abs(ours - coarse) + 1e-9  # and it converges toward ours


#: 0 → 100, smooth_time 0.3, max_speed 10: the far phase x = 10t − 0.75(1 − e^{−40t/3}) ends
#: when x = 97 (t = 9.775, by 200 decimal bisections), then the critical solution; all in
#: 50-digit decimal arithmetic. (t, x, v).
PINNED_LIMITED = [
    (5.0, 49.25, 10.0),
    (10.0, 98.8285666592207434, 5.57825400371074572),
    (10.5, 99.9184105755507589, 0.464330057841209453),
]


@pytest.mark.parametrize(("t", "x", "v"), PINNED_LIMITED)
def test_max_speed_pinned_values(t: float, x: float, v: float) -> None:
    """The two-phase solution matches an independent high-precision evaluation."""
    sd = SmoothDamp(0.0, 0.3, max_speed=10.0)
    assert sd.update(t, 100.0) == pytest.approx(x, rel=1e-14)
    assert sd.velocity == pytest.approx(v, rel=1e-13)


def test_max_speed_caps_the_speed_and_still_arrives() -> None:
    """From rest the speed never exceeds max_speed; it reaches the far target."""
    sd = SmoothDamp((0.0, 0.0), 0.25, max_speed=8.0)
    speeds = []
    for _ in range(600):
        sd.update(1 / 60, (30.0, 40.0))
        speeds.append(math.hypot(*sd.velocity))
    assert max(speeds) <= 8.0 * (1 + 1e-12)
    assert max(speeds) > 7.99  # it does reach the cruising speed
    assert sd.arrived(1e-3)
    assert sd.value == pytest.approx((30.0, 40.0), abs=1e-3)


def test_moving_target_reaims_every_frame() -> None:
    """A target that changes re-applies the clamp from the current state."""
    sd = SmoothDamp(0.0, 0.2, max_speed=5.0)
    sd.update(0.5, 100.0)
    before = sd.velocity
    sd.update(0.5, -100.0)  # now heading the other way at up to 5
    assert before > 0 > sd.velocity >= -5.0


def test_kinds_match_floats_and_are_kept() -> None:
    """Tuples, lists, arrays and Vector2 follow component-wise and come back as they went in."""
    fx = run(SmoothDamp(1.0, 0.4), [0.1, 0.25], 4.0)
    fy = run(SmoothDamp(-2.0, 0.4), [0.1, 0.25], 8.0)
    t = run(SmoothDamp((1.0, -2.0), 0.4), [0.1, 0.25], (4.0, 8.0))
    li = run(SmoothDamp([1.0, -2.0], 0.4), [0.1, 0.25], [4.0, 8.0])
    arr = run(SmoothDamp(np.array([1.0, -2.0]), 0.4), [0.1, 0.25], np.array([4.0, 8.0]))
    assert isinstance(t, tuple) and isinstance(li, list) and isinstance(arr, np.ndarray)
    for out in (t, li, arr):
        assert list(out) == pytest.approx([fx, fy], abs=1e-14)
    pygame = pytest.importorskip("pygame")
    vec = run(SmoothDamp(pygame.Vector2(1, -2), 0.4), [0.1, 0.25], pygame.Vector2(4, 8))
    assert isinstance(vec, pygame.Vector2) and list(vec) == pytest.approx([fx, fy], abs=1e-12)


@given(
    st.lists(st.tuples(values, values, values, values), min_size=1, max_size=12),
    splits,
    st.sampled_from([math.inf, 15.0]),
)
def test_batch_rows_agree_with_single_objects(
    rows: list[tuple[float, float, float, float]], parts: list[float], top: float
) -> None:
    """An (n, 2) array steps each row as one tuple-valued SmoothDamp would (max_speed too)."""
    x0 = np.array([[r[0], r[1]] for r in rows])
    g = np.array([[r[2], r[3]] for r in rows])
    batch = SmoothDamp(x0, 0.3, max_speed=top)
    singles = [SmoothDamp((r[0], r[1]), 0.3, max_speed=top) for r in rows]
    for dt in parts:
        out = batch.update(3.0 * dt, g)
        xs = [s.update(3.0 * dt, (r[2], r[3])) for s, r in zip(singles, rows, strict=True)]
    scale = max(1.0, float(np.abs(np.concatenate([x0, g])).max()))
    np.testing.assert_allclose(out, np.array(xs), rtol=0, atol=1e-12 * scale)


def test_batch_of_scalars_agrees_with_floats() -> None:
    """Shape (n, 1) is n scalars: each row matches a float SmoothDamp, limit included."""
    x0 = np.linspace(-50, 50, 7)[:, None]
    batch = SmoothDamp(x0, 0.2, max_speed=30.0)
    singles = [SmoothDamp(float(x), 0.2, max_speed=30.0) for x in x0[:, 0]]
    for dt in (0.1, 0.35, 0.05, 1.2):
        out = batch.update(dt, np.full((7, 1), 12.0))
        xs = [s.update(dt, 12.0) for s in singles]
        np.testing.assert_allclose(out[:, 0], xs, rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    ("args", "kwargs", "match"),
    [
        ((0.0, 0.0), {}, r"smooth_time must be > 0, got 0.0"),
        ((0.0, -1.0), {}, r"smooth_time must be > 0, got -1.0"),
        ((0.0, 0.3), {"max_speed": 0.0}, r"max_speed must be > 0, got 0.0"),
        ((0.0, 0.3), {"max_speed": math.nan}, r"max_speed must be finite, got nan"),
        ((math.nan, 0.3), {}, r"value must be finite, got nan"),
        (((0.0, math.nan), 0.3), {}, r"value\[1\] must be finite, got nan"),
        (("x", 0.3), {}, r"value must be a number or a vector, got 'x'"),
        ((0.0, 0.3), {"velocity": (1.0,)}, r"velocity must be the same kind"),
    ],
)
def test_bad_construction_names_the_argument(
    args: tuple[Any, ...], kwargs: dict[str, Any], match: str
) -> None:
    """Each bad parameter raises naming itself and the value."""
    with pytest.raises((ValueError, TypeError), match=match):
        SmoothDamp(*args, **kwargs)


@pytest.mark.parametrize(
    ("dt", "target", "match"),
    [
        (-0.1, 1.0, r"dt must be >= 0, got -0.1"),
        (math.nan, 1.0, r"dt must be finite, got nan"),
        (math.inf, 1.0, r"dt must be finite, got inf"),
        (0.1, math.nan, r"target must be finite, got nan"),
        (0.1, (1.0, 2.0), r"target must be the same kind"),
    ],
)
def test_bad_update_leaves_it_as_it_was(dt: float, target: Any, match: str) -> None:
    """A refused update raises naming the argument and changes nothing."""
    sd = SmoothDamp(0.5, 0.3, max_speed=4.0, velocity=1.0)
    sd.update(0.1, 3.0)
    state = (sd.value, sd.velocity, sd.target)
    with pytest.raises((ValueError, TypeError), match=match):
        sd.update(dt, target)
    assert (sd.value, sd.velocity, sd.target) == state


def test_array_shape_mismatch_is_refused() -> None:
    """An array target that does not broadcast to the state names target and both shapes."""
    sd = SmoothDamp(np.zeros((3, 2)), 0.3)
    with pytest.raises(ValueError, match=r"target must have shape \(3, 2\).*got shape \(3,\)"):
        sd.update(0.1, np.zeros(3))
    assert sd.target.shape == (3, 2)


def test_one_point_target_for_every_row() -> None:
    """A (dim,) target (array or tuple) broadcasts: every row follows the same point."""
    a = SmoothDamp(np.zeros((4, 2)), 0.3)
    b = SmoothDamp(np.zeros((4, 2)), 0.3)
    np.testing.assert_array_equal(
        a.update(0.2, (3.0, 4.0)), b.update(0.2, np.full((4, 2), [3, 4]))
    )


def test_vector_objects_and_tuples_mix() -> None:
    """A Vector2 follows a tuple goal (rect.center) and a tuple follows a Vector2."""
    pygame = pytest.importorskip("pygame")
    v = SmoothDamp(pygame.Vector2(0, 0), 0.3).update(0.5, (30.0, 40.0))
    t = SmoothDamp((0.0, 0.0), 0.3).update(0.5, pygame.Vector2(30, 40))
    assert isinstance(v, pygame.Vector2) and isinstance(t, tuple)
    assert tuple(v) == pytest.approx(t, abs=1e-12)
    with pytest.raises(ValueError, match=r"target must have 2 components"):
        SmoothDamp(pygame.Vector2(0, 0), 0.3).update(0.5, (1.0, 2.0, 3.0))


# -- the state between updates: target held, velocity, kick, snap -------------------------------


def critical(w: float, y0: float, v0: float, t: float) -> tuple[float, float]:
    """The textbook critically damped solution about the target: y = (y0 + (v0 + ω y0) t) e^{−ωt}
    and its derivative v = (v0 − ω (v0 + ω y0) t) e^{−ωt}."""
    c2 = v0 + w * y0
    return (y0 + c2 * t) * math.exp(-w * t), (v0 - w * c2 * t) * math.exp(-w * t)


@given(values, values, values, values, st.floats(0.001, 3.0), st.floats(0.05, 2.0))
def test_kick_starts_the_critical_solution_with_that_velocity(
    x0: float, g: float, v0: float, dv: float, t: float, smooth_time: float
) -> None:
    """After kick(dv) the value is g + (y0 + (v + ω y0) t) e^{−ωt} with v = v0 + dv."""
    sd = SmoothDamp(x0, smooth_time, velocity=v0, target=g)
    sd.kick(dv)
    assert sd.velocity == v0 + dv
    y, v = critical(2.0 / smooth_time, x0 - g, v0 + dv, t)
    scale = max(1.0, abs(x0), abs(g), abs(v0), abs(dv))
    assert sd.update(t) == pytest.approx(g + y, abs=1e-12 * scale)
    assert sd.velocity == pytest.approx(v, abs=1e-12 * scale / smooth_time)


@given(values, values, values, st.floats(0.001, 3.0))
def test_snap_restarts_from_rest_where_it_was_put(
    x1: float, g: float, v0: float, t: float
) -> None:
    """snap(x1) mid-flight: zero velocity there, then (y1 + ω y1 t) e^{−ωt} about the target."""
    sd = SmoothDamp(0.0, 0.4, velocity=v0)
    sd.update(0.3, g)
    sd.snap(x1)
    assert (sd.value, sd.velocity, sd.target) == (x1, 0.0, g)
    y, v = critical(5.0, x1 - g, 0.0, t)
    scale = max(1.0, abs(x1), abs(g))
    assert sd.update(t) == pytest.approx(g + y, abs=1e-12 * scale)
    assert sd.velocity == pytest.approx(v, abs=1e-11 * scale)


def test_set_velocity_is_the_constructor_velocity() -> None:
    """velocity = v then updates gives the same bits as SmoothDamp(..., velocity=v)."""
    a = SmoothDamp((1.0, 2.0), 0.3, max_speed=6.0, velocity=(4.0, -3.0))
    b = SmoothDamp((1.0, 2.0), 0.3, max_speed=6.0)
    b.velocity = [4.0, -3.0]
    assert b.velocity == (4.0, -3.0)
    assert run(a, [0.1, 0.7, 0.05], (9.0, 9.0)) == run(b, [0.1, 0.7, 0.05], (9.0, 9.0))


@given(splits, values, values, st.floats(-50.0, 50.0), values, st.floats(0.5, 50.0))
def test_splits_agree_after_snap_and_kick(
    parts: list[float], x0: float, g: float, dv: float, x1: float, top: float
) -> None:
    """snap and kick are new initial conditions: splits after them still agree (max_speed too)."""
    whole = SmoothDamp(x0, 0.3, max_speed=top, target=g)
    pieces = SmoothDamp(x0, 0.3, max_speed=top, target=g)
    for sd in (whole, pieces):
        sd.update(0.2)
        sd.snap(x1)
        sd.kick(dv)
    whole.update(4.0 * math.fsum(parts))
    for dt in parts:
        pieces.update(4.0 * dt)
    scale = max(1.0, abs(x0), abs(g), abs(x1), abs(dv))
    assert pieces.value == pytest.approx(whole.value, abs=1e-12 * scale)
    assert pieces.velocity == pytest.approx(whole.velocity, abs=1e-11 * scale)


@pytest.mark.parametrize("top", [math.inf, 7.0])
def test_held_target_is_the_target_given_every_way(top: float) -> None:
    """update(dt) follows the target from target=, retarget, update(0, g) or the last update,
    the same bits as update(dt, g)."""
    ref = SmoothDamp(0.0, 0.3, max_speed=top)
    expected = [ref.update(0.25, 40.0), ref.update(0.5, 40.0)]
    built = SmoothDamp(0.0, 0.3, max_speed=top, target=40.0)
    retargeted = SmoothDamp(0.0, 0.3, max_speed=top)
    retargeted.retarget(40.0)
    zero_step = SmoothDamp(0.0, 0.3, max_speed=top)
    assert zero_step.update(0.0, 40.0) == 0.0 and zero_step.target == 40.0
    for sd in (built, retargeted, zero_step):
        assert [sd.update(0.25), sd.update(0.5)] == expected
    last = SmoothDamp(0.0, 0.3, max_speed=top)
    assert [last.update(0.25, 40.0), last.update(0.5)] == expected


def test_update_without_any_target_is_refused() -> None:
    """A SmoothDamp never given a target refuses update(dt), naming target; nothing changes."""
    sd = SmoothDamp(2.0, 0.3, velocity=1.0)
    with pytest.raises(TypeError, match=r"update\(dt\) needs a target: this SmoothDamp was never"):
        sd.update(0.1)
    assert (sd.value, sd.velocity, sd.target) == (2.0, 1.0, 2.0)
    sd.snap(3.0)  # a jump is not a target
    with pytest.raises(TypeError, match=r"got target=None"):
        sd.update(0.1)


def test_snap_far_from_the_target_keeps_the_speed_limit() -> None:
    """A jump re-aims max_speed's far phase: from rest the speed stays below max_speed."""
    sd = SmoothDamp(0.0, 0.3, max_speed=5.0, target=0.0)
    sd.update(1.0)
    sd.snap(100.0)
    speeds = []
    for _ in range(1500):  # 100 at 5 per second: 20 s, then the near phase
        sd.update(1 / 60)
        speeds.append(abs(sd.velocity))
    assert 4.99 < max(speeds) <= 5.0 * (1 + 1e-12)
    assert sd.value == pytest.approx(0.0, abs=1e-3)


def test_kick_rows_and_vectors() -> None:
    """Arrays take one impulse per row or one for all rows; a Vector2 takes a tuple."""
    sd = SmoothDamp(np.zeros((3, 2)), 0.3, target=np.zeros((3, 2)))
    sd.kick((1.0, 2.0))
    sd.kick(np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]))
    np.testing.assert_array_equal(sd.velocity, [[1.0, 2.0], [2.0, 2.0], [1.0, 3.0]])
    y, _ = critical(2.0 / 0.3, 0.0, 2.0, 0.4)
    assert sd.update(0.4)[1, 0] == pytest.approx(y, abs=1e-14)
    pygame = pytest.importorskip("pygame")
    vec = SmoothDamp(pygame.Vector2(0, 0), 0.3)
    vec.kick((3.0, 4.0))
    assert isinstance(vec.velocity, pygame.Vector2) and tuple(vec.velocity) == (3.0, 4.0)


@pytest.mark.parametrize(
    ("change", "error", "match"),
    [
        (lambda sd: setattr(sd, "velocity", (1.0, math.nan)), ValueError,
         r"velocity\[1\] must be finite, got nan"),
        (lambda sd: setattr(sd, "velocity", (1.0,)), ValueError,
         r"velocity must have 2 components, got \(1.0,\)"),
        (lambda sd: setattr(sd, "velocity", 3.0), TypeError, r"velocity must be the same kind"),
        (lambda sd: sd.kick("up"), TypeError, r"impulse must be a number or a vector, got 'up'"),
        (lambda sd: sd.kick((math.inf, 0.0)), ValueError, r"impulse\[0\] must be finite, got inf"),
        (lambda sd: sd.kick((1.7e308, 0.0)), ValueError,
         r"kick\(impulse=\(1.7e\+308, 0.0\)\) would carry the velocity past the float range"),
        (lambda sd: sd.snap((0.0, math.nan)), ValueError, r"value\[1\] must be finite, got nan"),
        (lambda sd: sd.snap((-1.7e308, 0.0)), ValueError,
         r"value: the distance between value and target lies past the float range"),
        (lambda sd: sd.retarget((1.0, 2.0, 3.0)), ValueError, r"new_target must have 2 comp"),
        (lambda sd: sd.retarget((-1.7e308, 0.0)), ValueError, r"new_target: the distance"),
    ],
)  # fmt: skip
def test_bad_state_changes_are_refused_and_change_nothing(
    change: Any, error: type[Exception], match: str
) -> None:
    """velocity =, kick, snap and retarget refuse bad input naming it, and change nothing."""
    sd = SmoothDamp((1e308, 0.0), 0.3, max_speed=2.0, velocity=(1e308, 1.0), target=(1.7e308, 0.0))
    state = (sd.value, sd.velocity, sd.target)
    with pytest.raises(error, match=match):
        change(sd)
    assert (sd.value, sd.velocity, sd.target) == state
    sd.update(0.01)
    ref = SmoothDamp((1e308, 0.0), 0.3, max_speed=2.0, velocity=(1e308, 1.0))
    assert sd.value == ref.update(0.01, (1.7e308, 0.0))
