"""The prepared-interpolator protocol: what an interpolator hands an engine when both ends
are converted once (:class:`Prepared`), how many rows are built in one call
(:class:`BuildsRows`, :func:`streaming`), how an interpolator opts in (:class:`Preparable`),
and :class:`Components`, the column work for any value made of floats. The semantics are
:mod:`tweenlib.interpolate.prepared`'s docstring; :func:`~tweenlib.interpolate.prepare` picks
and builds the prepared value.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator, Sequence
from typing import Any, Generic, Protocol, TypeVar, runtime_checkable

from tweenlib.typing import FloatArray

__all__ = [
    "BuildsRows",
    "Components",
    "Preparable",
    "Prepared",
    "RowsBuilder",
    "RowsStream",
    "components_rows",
    "rows_stream",
    "streaming",
]

#: The type of the values a :class:`Prepared` gives (that of the start value).
ValueT_co = TypeVar("ValueT_co", covariant=True)
#: The type of a start value.
V = TypeVar("V")


@runtime_checkable
class Prepared(Protocol[ValueT_co]):
    """Two ends ready to blend (see the module docstring for the exact semantics);
    ``Prepared[float]`` gives floats, ``Prepared[Vector2]`` vectors."""

    #: Number of float columns, or None when the value has no column form.
    width: int | None
    #: The start as ``width`` floats in the space where the blend is a plain lerp, or None.
    start_columns: tuple[float, ...] | None
    #: The end likewise.
    end_columns: tuple[float, ...] | None

    def at(self, t: float) -> ValueT_co:
        """The value at eased knob ``t``; exactly the start at 0.0 and the end at 1.0."""
        ...

    def from_columns(self, row: Sequence[float]) -> ValueT_co:
        """A blended row of ``width`` columns as a value of the start's type."""
        ...


#: Values of many blended rows at once: ``(m, width)`` float array in, ``m`` values out.
RowsBuilder = Callable[[FloatArray], list[Any]]

#: The same values one at a time, each made as it is consumed (the array work done at the
#: call), or None where the one-call form gives None (a writer's form refusing a block).
RowsStream = Callable[[FloatArray], "Iterator[Any] | None"]


def streaming(stream: RowsStream) -> Callable[[FloatArray], Any]:
    """The one-call form ``list(stream(block))`` (None stays None), carrying ``stream`` for
    :func:`rows_stream`. An engine that writes each value as the stream makes it keeps few
    new objects alive at a time: a list of 10,000 new tuples costs the cyclic garbage
    collector's collections, measured about 40% of such a frame.

    >>> import numpy as np
    >>> rows = streaming(lambda block: iter(block[:, 0].tolist()))
    >>> rows(np.array([[1.0], [2.0]])), list(rows_stream(rows)(np.array([[3.0]])))
    ([1.0, 2.0], [3.0])
    """

    def rows(block: FloatArray) -> Any:
        values = stream(block)
        return None if values is None else list(values)

    rows.stream = stream  # type: ignore[attr-defined]
    return rows


def rows_stream(rows: Callable[[FloatArray], Any]) -> RowsStream | None:
    """The streaming form of a rows builder or a writer's whole-array form made by
    :func:`streaming`, or None (then only the one-call form)."""
    stream = getattr(rows, "stream", None)
    return stream if callable(stream) else None


@runtime_checkable
class BuildsRows(Protocol):
    """A :class:`Prepared` that builds the values of many rows in one call (the batch path)."""

    #: ``rows_builder(block)[i] == from_columns(block[i])`` for an ``(m, width)`` block.
    rows_builder: RowsBuilder


@runtime_checkable
class Preparable(Protocol):
    """An interpolator that can prepare two ends (the fast path): ``prepare(a, b)``."""

    def prepare(self, a: Any, b: Any, /) -> Prepared[Any]: ...


class Components(Generic[V]):
    """A value made of floats: ``at(t)`` is ``build([(1 - t)·x + t·y, ...])`` over the
    columns, ``from_columns(row)`` is ``build(row)``; ``at(0.0)``/``at(1.0)`` give ``a``/``b``.

    ``build`` takes a list of floats. The columns must be finite (the caller checks them).
    ``rows_builder`` (optional) builds many rows at once (:class:`BuildsRows`); it must give
    what ``build`` gives.

    >>> p = Components((0, 0), (2, 4), (0.0, 0.0), (2.0, 4.0), tuple)
    >>> p.at(0.5), p.at(0.0), p.from_columns([1.0, 1.0])
    ((1.0, 2.0), (0, 0), (1.0, 1.0))
    """

    __slots__ = ("_a", "_b", "_build", "_pairs", "end_columns", "rows_builder", "start_columns",
                 "width")  # fmt: skip

    def __init__(
        self,
        a: V,
        b: V,
        start_columns: Sequence[float],
        end_columns: Sequence[float],
        build: Callable[[list[float]], V],
        rows_builder: RowsBuilder | None = None,
    ) -> None:
        self._a, self._b, self._build = a, b, build
        #: ``build`` of every row (:func:`components_rows`) unless a faster one is given
        self.rows_builder: RowsBuilder = rows_builder or components_rows(build)
        self.start_columns: tuple[float, ...] | None = tuple(map(float, start_columns))
        self.end_columns: tuple[float, ...] | None = tuple(map(float, end_columns))
        if len(self.start_columns) != len(self.end_columns):
            raise ValueError(
                f"start_columns and end_columns must have one length, got "
                f"{len(self.start_columns)} and {len(self.end_columns)}"
            )
        self.width: int | None = len(self.start_columns)
        self._pairs = tuple(zip(self.start_columns, self.end_columns, strict=True))

    def at(self, t: float) -> V:
        if t == 0.0:
            return self._a
        if t == 1.0:
            return self._b
        s = 1.0 - t
        return self._build([s * x + t * y for x, y in self._pairs])

    def from_columns(self, row: Sequence[float]) -> V:
        return self._build([float(c) for c in row])

    @property
    def build(self) -> Callable[[list[float]], V]:
        """The value's builder from a list of column floats (the same for every
        ``Components`` of one type: a batch builds many values with one ``map``)."""
        return self._build


@functools.lru_cache(maxsize=1024)
def components_rows(build: Callable[[list[float]], Any]) -> RowsBuilder:
    """The rows builder of :class:`Components` with ``build``: ``build`` of each row as a
    list of floats (one function a ``build``, so rows of one type group together; the cache
    is bounded, since a ``prepare`` may make a new ``build`` every call)."""

    def rows(block: FloatArray) -> list[Any]:
        return list(map(build, block.tolist()))

    return rows
