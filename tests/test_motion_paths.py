"""The scalar path makes no numpy call: floats in, plain floats out, pure-Python arithmetic."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from tests.helpers import remove_numpy
from tweenlib.motion import (
    SmoothDamp,
    Spring,
    approach,
    approach_angle,
    make_motion,
    move_toward,
    move_toward_angle,
)

#: The modules that import numpy (spring.py does not import it at all).
MODULES = [
    "tweenlib._validate",
    "tweenlib.motion._values",
    "tweenlib.motion._damped",
    "tweenlib.motion.approach",
    "tweenlib.motion.move_toward",
    "tweenlib.motion.smooth_damp",
]


@pytest.fixture
def no_numpy(monkeypatch: pytest.MonkeyPatch) -> None:
    """numpy's functions removed from MODULES; its type names (for isinstance) stay."""
    remove_numpy(monkeypatch, MODULES, types=True)


def _smooth_damp_limited() -> Any:
    sd = SmoothDamp(0.0, 0.3, max_speed=5.0)
    for _ in range(40):  # through the far phase, its end, and the near phase
        sd.update(0.05, 10.0)
    return sd.update(0.05, -3.0), sd.arrived(0.1)


def _springs() -> Any:
    out = [Spring(0.0, 1.0, 50.0, c).update(0.3) for c in (2.0, 2 * 50**0.5, 40.0)]
    s = Spring.critical((0.0, 1.0), (2.0, 3.0), 0.2)
    return out, s.step(0.1, (1.0, 1.0)), s.at_rest(0.1)


def _state_changes() -> Any:
    sd = SmoothDamp(0.0, 0.3, max_speed=5.0, target=10.0)
    sd.kick(2.0)
    sd.velocity = 1.0
    sd.snap(-20.0)
    sd.retarget(12.0)
    s = Spring.critical((0.0, 1.0), (2.0, 3.0), 0.2)
    s.kick((1.0, 1.0))
    s.velocity = (0.5, 0.5)
    s.snap((1.0, 1.0))
    a = make_motion("approach", 0.0, half_life=0.2)
    a.step(0.1, 1.0)
    a.snap(0.5)
    m = make_motion("move_toward", 0.0, max_delta_per_second=2.0)
    m.step(0.1, 1.0)
    m.snap(0.5)
    return sd.update(0.1), s.update(0.1), s.update(0.1, (0.0, 0.0)), a.update(0.1), m.update(0.1)


CASES: dict[str, Callable[[], Any]] = {
    "held targets, kick, snap, velocity =": _state_changes,
    "approach": lambda: approach(0.0, 10.0, 0.1, 0.5),
    "approach int": lambda: approach(0, 10, 0.1, 0.5),
    "approach tuple": lambda: approach((0.0, 1.0), (2.0, 3.0), 0.1, 0.5),
    "approach_angle": lambda: approach_angle(350.0, 10.0, 0.1, 0.5, degrees=True),
    "move_toward": lambda: (move_toward(0.0, 10.0, 1.0), move_toward((0, 0), (3, 4), 1.0)),
    "move_toward_angle": lambda: move_toward_angle(350.0, 10.0, 1.0, degrees=True),
    "smooth_damp": lambda: SmoothDamp(0.0, 0.3).update(0.1, 10.0),
    "smooth_damp limited": _smooth_damp_limited,
    "springs": _springs,
    "factory steppers": lambda: [
        make_motion(m, 0.0, **p).step(0.1, 1.0)
        for m, p in [
            ("approach", {"half_life": 0.2}),
            ("move_toward", {"max_delta_per_second": 2.0}),
            ("smooth_damp", {"smooth_time": 0.2, "max_speed": 1.0}),
            ("spring", {"half_life": 0.2}),
        ]
    ],
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_scalar_path_makes_no_numpy_call(case: str, no_numpy: None) -> None:
    """Each scalar call runs with numpy's functions removed from the motion modules."""
    result = CASES[case]()
    assert not isinstance(result, np.ndarray)


def test_scalar_results_are_plain_floats() -> None:
    """Floats come back as Python floats, not numpy scalars."""
    assert type(approach(0.0, 1.0, 0.1, 0.5)) is float
    assert type(SmoothDamp(0.0, 0.3, max_speed=1.0).update(0.1, 5.0)) is float
    assert type(Spring(0.0, 1.0, 10.0, 1.0).update(0.1)) is float
    assert type(move_toward(0, 10, 1)) is float
