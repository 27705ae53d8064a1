"""How tweens and followers write pygame values back: the types the attributes hold.

Registered with :func:`tweenlib.tween.props.register_writer` on import (the engine resolves
a writer once per animation and applies it to every value it writes):

- an attribute *of* a ``Rect`` (``"rect.x"``, ``"rect.center"``): numbers rounded half up
  (:func:`~tweenlib.pygame_glue.rects.round_rect_attribute`), where pygame-ce would
  truncate and classic pygame round halves away from zero;
- an attribute *holding* a ``Rect``, ``FRect``, ``Vector2``, ``Vector3`` or ``Color``: the
  value written keeps that type (a tuple end becomes a ``Vector2``, ``"red"`` a ``Color``).

>>> from tweenlib.tween.props import writer_for
>>> sprite = pygame.sprite.Sprite()
>>> sprite.rect = pygame.Rect(0, 0, 4, 4)
>>> writer_for(sprite, "rect.center")((2.5, -0.5))
(3, 0)
>>> r = writer_for(sprite, "rect")((1.5, 2, 3, 4))
>>> type(r).__name__, tuple(r)
('Rect', (2, 2, 3, 4))
"""

from __future__ import annotations

import pygame

from tweenlib.pygame_glue.interpolators import keep_type
from tweenlib.pygame_glue.rects import (
    FRect,
    Rect,
    as_frect,
    as_rect,
    round_rect_attribute,
    round_rect_rows,
)
from tweenlib.tween.props import register_writer, with_rows

__all__: list[str] = []

register_writer(Rect, holds=as_rect, owns=with_rows(round_rect_attribute, round_rect_rows))
if FRect is not None:  # classic pygame has no FRect; its floats need no rounding
    register_writer(FRect, holds=as_frect)
for _cls in (pygame.math.Vector2, pygame.math.Vector3, pygame.Color):
    register_writer(_cls, holds=keep_type(_cls))
