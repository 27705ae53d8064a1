"""Batches are animations: ``tweener.add(batch)`` drives a TweenBatch or FollowerBatch with
the Tweener's clock, so pause, time_scale, max_dt and kill reach it."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from tweenlib.batch import FollowerBatch, TweenBatch
from tweenlib.curves import LinearBezier
from tweenlib.tween import Tweener


def tween_batch() -> TweenBatch:
    batch = TweenBatch(width=2)
    batch.add_many(np.zeros((3, 2)), np.full((3, 2), 100.0), [1.0, 2.0, 4.0], repeats=[0, 1, -1])
    return batch


def follower_batch() -> FollowerBatch:
    batch = FollowerBatch(LinearBezier((0, 0), (100, 0)))
    batch.add_many(np.array([10.0, 50.0, 120.0]), mode=["once", "loop", "pingpong"])
    return batch


def state(batch: Any) -> Any:
    return batch.values.copy() if isinstance(batch, TweenBatch) else batch.positions.copy()


MAKERS: list[Callable[[], Any]] = [tween_batch, follower_batch]


@pytest.mark.parametrize("make", MAKERS, ids=["TweenBatch", "FollowerBatch"])
class TestBatchInATweener:
    def test_driven_like_its_own_update(self, make: Callable[[], Any]) -> None:
        """The same steps through a Tweener give the same state as bare updates."""
        alone, driven, tweener = make(), make(), Tweener()
        assert tweener.add(driven) is driven
        for dt in [0.1, 0.25, 1.0, 3.0]:
            alone.update(dt)
            tweener.update(dt)
            np.testing.assert_array_equal(state(driven), state(alone))
            np.testing.assert_array_equal(driven.looped, alone.looped)
            np.testing.assert_array_equal(driven.finished, alone.finished)

    def test_pause_time_scale_and_max_dt_reach_it(self, make: Callable[[], Any]) -> None:
        """The Tweener's controls apply to the step the batch is given."""
        alone, driven = make(), make()
        tweener = Tweener(max_dt=0.2, time_scale=0.5)
        tweener.add(driven)
        tweener.update(1.0)  # clamped to 0.2, scaled to 0.1
        alone.update(0.1)
        np.testing.assert_array_equal(state(driven), state(alone))
        tweener.pause()
        tweener.update(0.1)
        np.testing.assert_array_equal(state(driven), state(alone))
        tweener.resume()
        tweener.time_scale = 2.0
        tweener.update(0.1)
        alone.update(0.2)
        np.testing.assert_array_equal(state(driven), state(alone))

    def test_kill_and_len(self, make: Callable[[], Any]) -> None:
        """kill() stops the batch for good; it counts in len() until then."""
        batch, tweener = make(), Tweener()
        tweener.add(batch)
        assert len(tweener) == 1 and tweener.stats()["batches"] == 1
        tweener.update(0.1)
        before = state(batch)
        assert tweener.kill() == 1
        assert batch.killed and len(tweener) == 0
        tweener.update(0.5)
        np.testing.assert_array_equal(state(batch), before)
        assert tweener.stats()["batches"] == 0

    def test_a_driven_batch_refuses_its_own_update_and_a_second_tweener(
        self, make: Callable[[], Any]
    ) -> None:
        """Added twice, or to two Tweeners: refused, nothing changed."""
        batch, tweener, other = make(), Tweener(), Tweener()
        tweener.add(batch)
        with pytest.raises(RuntimeError, match=r"Tweener"):
            batch.update(0.1)
        with pytest.raises(ValueError, match=r"already"):
            tweener.add(batch)
        with pytest.raises(ValueError, match=r"another Tweener"):
            other.add(batch)
        assert len(tweener) == 1 and len(other) == 0

    def test_a_killed_batch_cannot_be_added(self, make: Callable[[], Any]) -> None:
        batch = make()
        batch.kill()
        with pytest.raises(ValueError, match=r"killed"):
            Tweener().add(batch)


def test_anything_else_is_refused_with_what_is_accepted() -> None:
    with pytest.raises(TypeError, match=r"an Animation or a batch"):
        Tweener().add(object())  # type: ignore[call-overload]
