"""Spring: exact closed-form steps in all three regimes, checked against solve_ivp."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
from scipy.special import lambertw

from tweenlib.motion import CRITICAL_HALF_LIFE_OMEGA, Spring

#: (stiffness, damping, mass) for ζ < 1, ζ = 1, ζ > 1 and a heavily over-damped spring.
REGIMES = {
    "under": (120.0, 4.0, 1.5),
    "critical": (100.0, 20.0, 1.0),
    "over": (40.0, 30.0, 2.0),
    "heavy": (1.0, 400.0, 1.0),
}

splits = st.lists(st.floats(0.001, 1.0), min_size=1, max_size=10)
values = st.floats(-1e3, 1e3)


def oracle(k: float, c: float, m: float, x0: float, v0: float, g: float, t: float) -> Any:
    """scipy's DOP853 at tight tolerances: an independent integration of m·x'' = −k(x−g) − c·x'."""

    def rhs(_t: float, y: Any) -> list[float]:
        return [y[1], (-k * (y[0] - g) - c * y[1]) / m]

    sol = solve_ivp(rhs, (0.0, t), [x0, v0], method="DOP853", rtol=1e-13, atol=1e-13)
    return sol.y[:, -1]


def test_critical_constant_solves_the_half_life_equation() -> None:
    """ωh is the root of (1 + x)e^{−x} = 1/2: brentq and Lambert W agree to the last bits."""
    root = brentq(lambda x: (1.0 + x) * math.exp(-x) - 0.5, 1.0, 3.0, xtol=1e-16, rtol=1e-15)
    w = -1.0 - lambertw(-0.5 / math.e, k=-1).real
    assert pytest.approx(root, rel=1e-15, abs=0.0) == CRITICAL_HALF_LIFE_OMEGA
    assert pytest.approx(w, rel=1e-15, abs=0.0) == CRITICAL_HALF_LIFE_OMEGA


@given(st.floats(0.01, 10.0), values, values)
def test_critical_spring_covers_half_the_gap_in_half_life(h: float, x0: float, g: float) -> None:
    """From rest, Spring.critical is half way after half_life, and ζ = 1."""
    s = Spring.critical(x0, g, half_life=h)
    assert s.damping_ratio == pytest.approx(1.0, rel=1e-15)
    assert s.update(h) == pytest.approx(0.5 * (x0 + g), abs=1e-12 * max(1.0, abs(x0), abs(g)))


@pytest.mark.parametrize("regime", sorted(REGIMES))
@pytest.mark.parametrize("t", [0.05, 0.7, 3.0])
def test_matches_solve_ivp(regime: str, t: float) -> None:
    """Value and velocity agree with a tight numerical integration."""
    k, c, m = REGIMES[regime]
    s = Spring(2.0, -3.0, k, c, m, velocity=7.0)
    s.update(t)
    x, v = oracle(k, c, m, 2.0, 7.0, -3.0, t)
    assert s.value == pytest.approx(x, abs=1e-9)
    assert s.velocity == pytest.approx(v, abs=1e-8)


def test_regimes_are_what_the_parameters_say() -> None:
    """ζ < 1, = 1, > 1 for the three sample springs; under-damped overshoots, others do not."""
    zetas = {name: Spring(0.0, 1.0, *p).damping_ratio for name, p in REGIMES.items()}
    assert zetas["under"] < 1.0 < zetas["over"] and zetas["critical"] == 1.0
    under = Spring(0.0, 1.0, *REGIMES["under"])
    assert max(under.update(0.02) for _ in range(200)) > 1.0
    for name in ("critical", "over", "heavy"):
        s = Spring(0.0, 1.0, *REGIMES[name])
        assert max(s.update(0.02) for _ in range(200)) <= 1.0


@pytest.mark.parametrize("regime", sorted(REGIMES))
@given(splits, values, values, values)
def test_frame_split_invariance(
    regime: str, parts: list[float], x0: float, v0: float, g: float
) -> None:
    """Any split of a span into updates lands where one update of the whole span does."""
    k, c, m = REGIMES[regime]
    whole = Spring(x0, g, k, c, m, velocity=v0)
    pieces = Spring(x0, g, k, c, m, velocity=v0)
    whole.update(math.fsum(parts))
    for dt in parts:
        pieces.update(dt)
    scale = max(1.0, abs(x0), abs(g), abs(v0))
    assert pieces.value == pytest.approx(whole.value, abs=1e-12 * scale)
    assert pieces.velocity == pytest.approx(whole.velocity, abs=1e-11 * scale * math.sqrt(k))


@given(st.floats(-1e-9, 1e-9), st.floats(0.01, 2.0))
def test_near_critical_is_continuous(eps: float, t: float) -> None:
    """ζ = 1 ± tiny moves the answer by O(tiny): no cancellation as the regimes meet.

    A textbook over-damped form ``(A e^{r1 t} + B e^{r2 t})`` has ``A, B ~ α / 2β`` and would
    be off by ~1e-11 at ``ζ − 1 = 1e-12``; the tolerance here is ``|ζ − 1| + 1e-14``.
    """
    k = 100.0
    c = 20.0 * (1.0 + eps)
    near = Spring(1.0, 0.0, k, c, velocity=-3.0)
    crit = Spring(1.0, 0.0, k, 20.0, velocity=-3.0)
    near.update(t)
    crit.update(t)
    assert near.value == pytest.approx(crit.value, abs=abs(eps) + 1e-14)
    assert near.velocity == pytest.approx(crit.velocity, abs=20.0 * abs(eps) + 1e-13)


def test_heavily_over_damped_velocity_keeps_its_digits() -> None:
    """ζ = 200: v matches the eigen-form closed form (the slow decay computed without loss)."""
    k, c = REGIMES["heavy"][:2]
    s = Spring(1.0, 0.0, k, c, velocity=0.0)
    s.update(50.0)
    a = c / 2.0
    b = math.sqrt(a * a - k)
    slow, fast = k / (a + b), a + b
    # y = A e^{−slow t} + B e^{−fast t}, A + B = 1, −slow A − fast B = 0
    A, B = fast / (fast - slow), -slow / (fast - slow)
    v = -slow * A * math.exp(-slow * 50.0) - fast * B * math.exp(-fast * 50.0)
    assert s.velocity == pytest.approx(v, rel=1e-12)


#: (stiffness, damping, mass, x0, v0, target, t) -> (x, v), from the textbook solutions
#: (e^{−αt}(y0 cos ωd·t + …), (y0 + c2·t)e^{−αt}, A e^{r1·t} + B e^{r2·t}) evaluated in
#: 50-digit decimal arithmetic (decimal exp/sqrt, Taylor-series sin/cos), rounded to 15.
PINNED = [
    ((120.0, 4.0, 1.5, 2.0, 7.0, -3.0, 0.7), (-1.09805653444739313, 4.41580226846742925)),
    ((100.0, 20.0, 1.0, 2.0, 7.0, -3.0, 0.7), (-2.95905649974660221, -0.357457730497370489)),
    ((40.0, 30.0, 2.0, 2.0, 7.0, -3.0, 0.7), (-0.800251518178327101, -3.25275747309826256)),
    ((50.0, 2.0, 1.0, 0.0, 0.0, 1.0, 2.0), (0.962342611693536725, 0.957600907565980056)),
]


@pytest.mark.parametrize(("args", "expected"), PINNED)
def test_pinned_reference_values(args: tuple[float, ...], expected: tuple[float, float]) -> None:
    """Under-, critically and over-damped values match 50-digit references to ~14 digits."""
    k, c, m, x0, v0, g, t = args
    s = Spring(x0, g, k, c, m, velocity=v0)
    assert s.update(t) == pytest.approx(expected[0], rel=1e-14, abs=1e-15)
    assert s.velocity == pytest.approx(expected[1], rel=1e-14, abs=1e-15)


def test_retarget_keeps_velocity_and_value() -> None:
    """retarget changes only where the spring pulls."""
    s = Spring(0.0, 10.0, 80.0, 6.0)
    s.update(0.1)
    x, v = s.value, s.velocity
    s.retarget(-5.0)
    assert (s.value, s.velocity, s.target) == (x, v, -5.0)
    assert s.update(0.1) < x + v * 0.1  # now pulled the other way


def test_step_is_retarget_then_update() -> None:
    """The Motion step equals retarget followed by update."""
    a, b = Spring(0.0, 1.0, 30.0, 3.0), Spring(0.0, 1.0, 30.0, 3.0)
    b.retarget(4.0)
    assert a.step(0.3, 4.0) == b.update(0.3)


def test_at_rest() -> None:
    """at_rest needs both a small gap and a small speed."""
    s = Spring.critical(0.0, 1.0, half_life=0.1)
    assert not s.at_rest(1e-3)
    s.update(10.0)
    assert s.at_rest(1e-9) and s.arrived(1e-9)
    ringing = Spring(1.0, 1.0, 100.0, 0.0, velocity=5.0)  # on the target, moving fast
    assert not ringing.at_rest(0.1)


def test_dt_zero_changes_nothing() -> None:
    """update(0) leaves value and velocity exactly."""
    s = Spring(0.25, 1.0, 30.0, 3.0, velocity=2.0)
    assert s.update(0.0) == 0.25 and s.velocity == 2.0


def test_vector_kinds_match_floats() -> None:
    """Tuples, lists, arrays and Vector2 step component-wise and keep their kind."""
    p = (60.0, 5.0, 1.0)
    fx, fy = Spring(1.0, 4.0, *p), Spring(-2.0, 8.0, *p)
    x, y = fx.update(0.37), fy.update(0.37)
    t = Spring((1.0, -2.0), (4.0, 8.0), *p).update(0.37)
    li = Spring([1.0, -2.0], [4.0, 8.0], *p).update(0.37)
    assert isinstance(t, tuple) and isinstance(li, list)
    assert t == pytest.approx((x, y), abs=1e-15) and li == pytest.approx([x, y], abs=1e-15)
    arr = Spring(np.array([[1.0, -2.0]]), np.array([[4.0, 8.0]]), *p).update(0.37)
    np.testing.assert_allclose(arr, [[x, y]], rtol=0, atol=1e-12)
    pygame = pytest.importorskip("pygame")
    vec = Spring(pygame.Vector2(1, -2), pygame.Vector2(4, 8), *p).update(0.37)
    assert isinstance(vec, pygame.Vector2)
    assert (vec.x, vec.y) == pytest.approx((x, y), abs=1e-12)


@given(st.lists(st.tuples(values, values, values), min_size=1, max_size=20), splits)
def test_batch_agrees_with_scalar(
    rows: list[tuple[float, float, float]], parts: list[float]
) -> None:
    """An (n, 1) array spring steps each row as its own float spring would, to 1e-12."""
    p = REGIMES["under"]
    x0, v0, g = (np.array([[r[i]] for r in rows]) for i in range(3))
    batch = Spring(x0, g, *p, velocity=v0)
    singles = [Spring(a, c, *p, velocity=b) for a, b, c in rows]
    for dt in parts:
        out = batch.update(dt)
        xs = [s.update(dt) for s in singles]
    scale = max(1.0, float(np.abs(np.stack([x0, v0, g])).max()))
    np.testing.assert_allclose(out[:, 0], xs, rtol=0, atol=1e-12 * scale)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"stiffness": 0.0}, r"stiffness must be > 0, got 0.0"),
        ({"stiffness": -1.0}, r"stiffness must be > 0, got -1.0"),
        ({"mass": 0.0}, r"mass must be > 0, got 0.0"),
        ({"damping": -0.5}, r"damping must be >= 0, got -0.5"),
        ({"damping": math.nan}, r"damping must be finite, got nan"),
        ({"value": math.nan}, r"value must be finite, got nan"),
        ({"target": (1.0, 2.0)}, r"target must be the same kind"),
        ({"value": (0.0, math.inf), "target": (1.0, 1.0)}, r"value\[1\] must be finite, got inf"),
    ],
)
def test_bad_construction_names_the_argument(kwargs: dict[str, Any], match: str) -> None:
    """Bad parameters raise ValueError/TypeError naming the argument and value."""
    args: dict[str, Any] = {"value": 0.0, "target": 1.0, "stiffness": 10.0, "damping": 1.0}
    args.update(kwargs)
    with pytest.raises((ValueError, TypeError), match=match):
        Spring(**args)


def test_critical_rejects_bad_half_life() -> None:
    """half_life <= 0 names half_life."""
    with pytest.raises(ValueError, match=r"half_life must be > 0, got 0"):
        Spring.critical(0.0, 1.0, half_life=0)


@pytest.mark.parametrize(
    ("dt", "match"),
    [
        (-0.1, r"dt must be >= 0, got -0.1"),
        (math.nan, "dt must be finite, got nan"),
        (math.inf, "dt must be finite, got inf"),
        ("0.1", "dt must be a real number"),
    ],
)
def test_bad_dt_leaves_the_spring_as_it_was(dt: Any, match: str) -> None:
    """A refused update or step changes nothing."""
    s = Spring(0.5, 1.0, 30.0, 3.0, velocity=1.0)
    with pytest.raises((ValueError, TypeError), match=match):
        s.update(dt)
    with pytest.raises((ValueError, TypeError), match=match):
        s.step(dt, 9.0)
    assert (s.value, s.velocity, s.target) == (0.5, 1.0, 1.0)


def test_bad_target_leaves_the_spring_as_it_was() -> None:
    """A refused retarget or step changes nothing."""
    s = Spring((0.0, 0.0), (1.0, 1.0), 30.0, 3.0)
    with pytest.raises(ValueError, match=r"new_target\[0\] must be finite, got nan"):
        s.retarget((math.nan, 0.0))
    with pytest.raises(ValueError, match=r"target must have 2 components"):
        s.step(0.1, (1.0, 2.0, 3.0))
    assert s.target == (1.0, 1.0) and s.value == (0.0, 0.0)


# -- the state between updates: velocity, kick, snap, the target in update -----------------------


def textbook(k: float, c: float, m: float, y0: float, v0: float, t: float) -> tuple[float, float]:
    """y(t), y'(t) of m·y'' + c·y' + k·y = 0 from y0, v0, in the textbook forms: under-damped
    e^{−αt}(y0 cos ωd·t + (v0 + α y0)/ωd · sin ωd·t), critical (y0 + (v0 + α y0) t) e^{−αt},
    over-damped A e^{r1·t} + B e^{r2·t} with r = −α ± β, A + B = y0, r1·A + r2·B = v0."""
    a, w0_sq = c / (2.0 * m), k / m
    disc = a * a - w0_sq
    e = math.exp(-a * t)
    if disc < 0.0:
        wd = math.sqrt(-disc)
        cs, sn = math.cos(wd * t), math.sin(wd * t)
        return (
            e * (y0 * cs + (v0 + a * y0) / wd * sn),
            e * (v0 * cs - (a * v0 + w0_sq * y0) / wd * sn),
        )
    if disc == 0.0:
        c2 = v0 + a * y0
        return (y0 + c2 * t) * e, (v0 - a * c2 * t) * e
    b = math.sqrt(disc)
    r1, r2 = -a + b, -a - b
    big_a = (v0 - r2 * y0) / (r1 - r2)
    big_b = y0 - big_a
    e1, e2 = math.exp(r1 * t), math.exp(r2 * t)
    return big_a * e1 + big_b * e2, big_a * r1 * e1 + big_b * r2 * e2


@pytest.mark.parametrize("regime", ["under", "critical", "over"])
@given(values, values, values, st.floats(-1e3, 1e3), st.floats(0.001, 2.0))
def test_kick_starts_the_damped_solution_with_that_velocity(
    regime: str, x0: float, g: float, v0: float, dv: float, t: float
) -> None:
    """After kick(dv) the spring follows the textbook solution from v0 + dv about the target."""
    k, c, m = REGIMES[regime]
    s = Spring(x0, g, k, c, m, velocity=v0)
    s.kick(dv)
    assert s.velocity == v0 + dv
    y, v = textbook(k, c, m, x0 - g, v0 + dv, t)
    scale = max(1.0, abs(x0), abs(g), abs(v0), abs(dv))
    assert s.update(t) == pytest.approx(g + y, abs=1e-12 * scale)
    assert s.velocity == pytest.approx(v, abs=1e-11 * scale * math.sqrt(k))


@given(values, values, st.floats(0.001, 2.0))
def test_screen_shake_kick_from_rest_on_the_target(dv: float, rest: float, t: float) -> None:
    """A critical spring at rest on its target, kicked by dv: x(t) = g + dv·t·e^{−ωt}."""
    s = Spring.critical(rest, rest, half_life=0.1)
    w = CRITICAL_HALF_LIFE_OMEGA / 0.1
    s.kick(dv)
    assert s.update(t) == pytest.approx(
        rest + dv * t * math.exp(-w * t), abs=1e-12 * max(1.0, abs(dv), abs(rest))
    )


@pytest.mark.parametrize("regime", ["under", "critical", "over"])
@given(values, values, st.floats(0.001, 2.0))
def test_snap_restarts_from_rest_where_it_was_put(
    regime: str, x1: float, g: float, t: float
) -> None:
    """snap(x1) mid-flight: zero velocity, then the textbook solution from (x1 − g, 0)."""
    k, c, m = REGIMES[regime]
    s = Spring(0.0, g, k, c, m, velocity=30.0)
    s.update(0.2)
    s.snap(x1)
    assert (s.value, s.velocity, s.target) == (x1, 0.0, g)
    y, v = textbook(k, c, m, x1 - g, 0.0, t)
    scale = max(1.0, abs(x1), abs(g))
    assert s.update(t) == pytest.approx(g + y, abs=1e-12 * scale)
    assert s.velocity == pytest.approx(v, abs=1e-11 * scale * math.sqrt(k))


@pytest.mark.parametrize("regime", sorted(REGIMES))
@given(splits, values, values, values, st.floats(-1e3, 1e3))
def test_splits_agree_after_snap_and_kick(
    regime: str, parts: list[float], x0: float, g: float, x1: float, dv: float
) -> None:
    """snap and kick are new initial conditions: any split after them agrees with one update."""
    k, c, m = REGIMES[regime]
    whole, pieces = Spring(x0, g, k, c, m), Spring(x0, g, k, c, m)
    for s in (whole, pieces):
        s.update(0.1)
        s.snap(x1)
        s.kick(dv)
    whole.update(math.fsum(parts))
    for dt in parts:
        pieces.update(dt)
    scale = max(1.0, abs(x0), abs(g), abs(x1), abs(dv))
    assert pieces.value == pytest.approx(whole.value, abs=1e-12 * scale)
    assert pieces.velocity == pytest.approx(whole.velocity, abs=1e-11 * scale * math.sqrt(k))


def test_set_velocity_is_the_constructor_velocity() -> None:
    """velocity = v then updates gives the same bits as Spring(..., velocity=v)."""
    a = Spring((1.0, 2.0), (0.0, 0.0), *REGIMES["under"], velocity=(4.0, -3.0))
    b = Spring((1.0, 2.0), (0.0, 0.0), *REGIMES["under"])
    b.velocity = (4.0, -3.0)
    assert [a.update(dt) for dt in (0.1, 0.3)] == [b.update(dt) for dt in (0.1, 0.3)]


def test_update_with_a_target_is_retarget_then_update() -> None:
    """update(dt, g) pulls toward g from then on; update(dt) keeps pulling there."""
    a, b = Spring(0.0, 1.0, 30.0, 3.0), Spring(0.0, 1.0, 30.0, 3.0)
    b.retarget(4.0)
    assert a.update(0.3, 4.0) == b.update(0.3) and a.target == 4.0
    assert a.update(0.2) == b.update(0.2)
    rows = Spring(np.zeros((2, 1)), np.ones((2, 1)), 30.0, 3.0)
    aimed = Spring(np.zeros((2, 1)), np.full((2, 1), 4.0), 30.0, 3.0)
    np.testing.assert_array_equal(rows.update(0.3, 4.0), aimed.update(0.3))  # one for all rows
    np.testing.assert_array_equal(rows.update(0.2), aimed.update(0.2))


def test_kick_and_set_velocity_on_rows_and_vectors() -> None:
    """Arrays take one impulse per row or one for all rows; a Vector2 takes a tuple."""
    s = Spring(np.zeros((3, 2)), np.zeros((3, 2)), *REGIMES["critical"])
    s.kick((1.0, 2.0))
    s.kick(np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]))
    np.testing.assert_array_equal(s.velocity, [[1.0, 2.0], [2.0, 2.0], [1.0, 3.0]])
    y, _ = textbook(*REGIMES["critical"], 0.0, 2.0, 0.4)
    assert s.update(0.4)[1, 0] == pytest.approx(y, abs=1e-14)
    s.velocity = np.ones((3, 2))
    np.testing.assert_array_equal(s.velocity, np.ones((3, 2)))
    with pytest.raises(ValueError, match=r"velocity must have shape \(3, 2\).*got shape \(2, 2\)"):
        s.velocity = np.ones((2, 2))
    pygame = pytest.importorskip("pygame")
    vec = Spring(pygame.Vector2(0, 0), (1.0, 1.0), 30.0, 3.0)
    vec.kick((3.0, 4.0))
    assert isinstance(vec.velocity, pygame.Vector2) and tuple(vec.velocity) == (3.0, 4.0)


@pytest.mark.parametrize(
    ("change", "error", "match"),
    [
        (lambda s: setattr(s, "velocity", math.nan), ValueError, r"velocity must be finite"),
        (lambda s: setattr(s, "velocity", (1.0,)), TypeError, r"velocity must be the same kind"),
        (lambda s: setattr(s, "velocity", None), TypeError, r"velocity must be a number or a"),
        (lambda s: s.kick([1.0]), TypeError, r"impulse must be the same kind"),
        (lambda s: s.kick(-1.0e308), ValueError,
         r"kick\(impulse=-1e\+308\) would carry the velocity past the float range"),
        (lambda s: s.snap(math.inf), ValueError, r"value must be finite, got inf"),
        (lambda s: s.update(0.1, math.nan), ValueError, r"target must be finite, got nan"),
        (lambda s: s.update(4.7, 1.7e308), ValueError,
         r"step of dt=4.7 toward target=1.7e\+308 would carry the value"),
    ],
)  # fmt: skip
def test_bad_state_changes_are_refused_and_change_nothing(
    change: Any, error: type[Exception], match: str
) -> None:
    """velocity =, kick, snap and update(dt, target) refuse bad input by name; nothing changes."""
    s = Spring(1.7e308, 0.0, 1.0, 0.0, velocity=-1e308)
    state = (s.value, s.velocity, s.target)
    with pytest.raises(error, match=match):
        change(s)
    assert (s.value, s.velocity, s.target) == state
