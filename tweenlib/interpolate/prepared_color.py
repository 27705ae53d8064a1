"""Colours prepared: both ends read and converted once into their blending space's columns
(:func:`~tweenlib.interpolate.colormix.blend_ends`), then blended per frame and converted back
to sRGB row by row (:meth:`PreparedColor.at`) or many rows at once (:func:`color_rows`). The
column layout is described in :mod:`tweenlib.interpolate.prepared`.
"""

from __future__ import annotations

import functools
from collections.abc import Iterator, Sequence
from itertools import chain
from typing import Any, TypeVar

from tweenlib._validate import choice
from tweenlib.interpolate.color import emit_color, iter_colors, read_color
from tweenlib.interpolate.colormix import (
    HUE_METHODS,
    blend_ends,
    blend_result,
    blend_result_rows,
    round_half_up_rows,
)
from tweenlib.interpolate.protocol import Prepared, RowsBuilder, streaming
from tweenlib.interpolate.spaces import SPACES
from tweenlib.typing import ColorLike, FloatArray

__all__ = ["COLOR_BLOCK", "PreparedColor", "color_rows", "prepare_color"]

#: The type of a start value.
V = TypeVar("V")


class PreparedColor:
    """Two colours in their blending columns (:func:`blend_ends`); see :func:`prepare_color`."""

    __slots__ = ("_a", "_b", "_kind", "_n", "_space", "end_columns", "rows_builder",
                 "start_columns", "width")  # fmt: skip

    def __init__(self, a: Any, b: Any, space: str, hue: str) -> None:
        ca, alpha_a, self._kind = read_color("a", a)
        cb, alpha_b, _ = read_color("b", b)
        self._a, self._b, self._space = a, b, space
        self._n = 4 if alpha_a or alpha_b else 3  # as lerp_color: one shape throughout
        self.rows_builder: RowsBuilder = color_rows(self._kind, space, self._n)
        x, y = blend_ends(ca, cb, space, hue)
        self.width: int | None = 4
        self.start_columns: tuple[float, ...] | None = x
        self.end_columns: tuple[float, ...] | None = y

    def at(self, t: float) -> Any:
        if t == 0.0:
            return self._a
        if t == 1.0:
            return self._b
        x, y, s = self.start_columns, self.end_columns, 1.0 - t
        assert x is not None and y is not None
        row = (s * x[0] + t * y[0], s * x[1] + t * y[1], s * x[2] + t * y[2], s * x[3] + t * y[3])
        return emit_color(self._kind, blend_result(row, self._space), self._n)

    def from_columns(self, row: Sequence[float]) -> Any:
        r = (float(row[0]), float(row[1]), float(row[2]), float(row[3]))
        return emit_color(self._kind, blend_result(r, self._space), self._n)


@functools.cache
def color_rows(kind: Any, space: str, n: int) -> RowsBuilder:
    """Colours of one kind, space and channel count, many rows at once: the whole-array
    twins of ``blend_result`` and ``emit_color`` (the same channels, rounded alike),
    tuples and lists streamed (:func:`streaming`), run :data:`COLOR_BLOCK` rows at a time
    (the conversion makes a dozen temporaries; blocks keep them in cache, measured 2x
    faster for OKLab at 10,000 rows)."""

    def convert(block: FloatArray) -> Iterator[Any]:
        rgba = blend_result_rows(block, space)
        return iter_colors(kind, rgba, round_half_up_rows(block, rgba, space), n)

    def stream(block: FloatArray) -> Iterator[Any]:
        if len(block) <= COLOR_BLOCK:
            return convert(block)
        starts = range(0, len(block), COLOR_BLOCK)
        return chain.from_iterable(convert(block[i : i + COLOR_BLOCK]) for i in starts)

    if type(kind) is tuple:  # tuples and lists: streamed (the cyclic GC tracks them)
        built: RowsBuilder = streaming(stream)
        return built

    def rows(block: FloatArray) -> list[Any]:  # (measured: untracked colours and strings
        return list(stream(block))  # are written faster from a list)

    return rows


#: Rows a colour rows builder converts in one pass (see :func:`color_rows`).
COLOR_BLOCK = 4096


def prepare_color(a: V, b: ColorLike, space: str = "hsv", hue: str = "shorter") -> Prepared[V]:
    """Prepare a :func:`lerp_color` blend: 4 columns ``(c0, c1, c2, alpha)`` (see the module
    docstring); ``at(t)`` equals ``lerp_color(a, b, t, space, hue)`` bit for bit inside
    (0, 1), and gives ``a`` / ``b`` themselves at 0 and 1.

    >>> p = prepare_color("#ff0000", "#0000ff")
    >>> p.at(0.5), p.start_columns, p.end_columns
    ('#ff00ff', (0.0, 1.0, 1.0, 1.0), (-120.0, 1.0, 1.0, 1.0))
    """
    choice("space", space, SPACES)
    choice("hue", hue, HUE_METHODS)
    return PreparedColor(a, b, space, hue)
