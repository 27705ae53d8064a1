"""What the layers above the engine plug into it, so that imports keep pointing down.

``Tweener.follow_path`` makes a path follower, which lives in :mod:`tweenlib.follow`, a
layer above :mod:`tweenlib.tween`: the engine never imports it. Instead
:mod:`tweenlib.follow` registers its factory here when it is imported (``import tweenlib``,
or any ``tweenlib.*`` import, loads it: the package imports every layer), and
``follow_path`` calls what was registered.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from tweenlib.tween.animation import Animation

__all__ = ["make_path_follower", "register_path_follower"]

#: ``factory(path, target=..., **options)`` -> an Animation, as registered.
PathFollowerFactory = Callable[..., Animation]

_path_follower: list[PathFollowerFactory] = []


def register_path_follower(factory: PathFollowerFactory) -> None:
    """Make ``factory`` the maker of ``Tweener.follow_path``'s followers (replacing any
    earlier one); :mod:`tweenlib.follow` registers ``PathFollower``."""
    if not callable(factory):
        raise TypeError(f"factory must be callable, got {factory!r}")
    _path_follower[:] = [factory]


def make_path_follower(path: Any, target: object, **options: Any) -> Animation:
    """A path follower of ``target`` along ``path`` from the registered factory."""
    if not _path_follower:
        raise RuntimeError("no path follower is registered: import tweenlib.follow first")
    return _path_follower[0](path, target=target, **options)
