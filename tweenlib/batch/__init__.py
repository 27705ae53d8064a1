"""Batch engine: many tweens as arrays, advanced by whole-array updates.

- :class:`TweenBatch` — N tweens (start, end, duration, ease, delay, repeat, yoyo per row),
  values of any fixed width (numbers, positions, RGBA colours), one ``update(dt)`` per frame;
  the same values as the object engine's :class:`~tweenlib.tween.Tween` to 1e-12;
- :class:`FollowerBatch` — N path followers (distance, speed, mode, lateral offset per row),
  positions and angles as arrays, as :class:`~tweenlib.follow.PathFollower` gives them.

Both run stand-alone (``update(dt)`` each frame) or driven by a ``Tweener`` through the
:class:`Driven` protocol (``bind``, ``drive``, ``unbind``, ``kill``), and both name rows by
the same id model (ids from a counter, never reused; ``index_of``, ``finished``,
``looped``): see :mod:`tweenlib.batch._driven`.

>>> from tweenlib.batch import TweenBatch
>>> batch = TweenBatch(width=2)
>>> ids = batch.add_many([(0, 0), (0, 0)], [(10, 20), (4, 4)], [1.0, 2.0], ["linear", "in_quad"])
>>> batch.update(0.5)
>>> batch.values.tolist()
[[5.0, 10.0], [0.25, 0.25]]
"""

from __future__ import annotations

from tweenlib.batch._driven import Driven
from tweenlib.batch.followers import FollowerBatch
from tweenlib.batch.tweens import TweenBatch

__all__ = ["Driven", "FollowerBatch", "TweenBatch"]
