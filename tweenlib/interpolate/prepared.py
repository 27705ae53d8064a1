"""Prepared interpolators: both ends validated and converted once, then blended per frame.

``prepare(a, b)`` picks the interpolator for ``a`` (as :func:`interpolator_for` does), checks
and converts both ends once and returns a :class:`Prepared`:

* ``at(t)``: the value at eased knob ``t``, what ``interpolate(a, b, t)`` gives (colours:
  ``lerp_color(a, b, t, space, hue)``); ``at(0.0)`` is ``a`` and ``at(1.0)`` is ``b``, the
  values as given. ``t`` is not checked (the engine's eased knob is a finite float).
* ``width``, ``start_columns``, ``end_columns``: the ends as ``width`` float columns in which
  the blend is the plain lerp ``row[i] = (1 - t)·start_columns[i] + t·end_columns[i]``, or
  None when the value has no column form (then only ``at`` blends it);
* ``from_columns(row)``: a blended row back as a value: ``from_columns(lerp of the columns at
  t)`` equals ``at(t)``;
* optionally ``rows_builder`` (:class:`BuildsRows`): a function turning an ``(m, width)``
  array of blended rows into the ``m`` values ``from_columns`` gives, in one call (numpy
  over the rows: a colour's conversion back to sRGB, the rounding of its channels); the
  same function object for every prepared whose rows can share a call, so an engine can
  group them by it. Every built-in type has one; a user type without it takes
  ``from_columns`` row by row. A builder made by :func:`streaming` also gives its values
  one at a time (:func:`rows_stream`), which an engine writing each value as it comes
  uses (the built-in tuples and lists: no list of new tuples for the cyclic GC to visit).

Columns per type: a number is 1 column; a tuple, list or pygame vector one per component
(the same kind back; ints in give floats); a colour (``space=`` given, a hex string, or a
``pygame.Color``) is 4 columns ``(c0, c1, c2, alpha)`` from
:func:`~tweenlib.interpolate.colormix.blend_ends`: the coordinates of the space premultiplied
by alpha (0-1), except the hue (column 0 in ``"hsv"``, 2 in ``"oklch"``), which is not
premultiplied and is already unwrapped so that the lerp turns the chosen ``hue`` way (it may
leave [0, 360)). ``from_columns`` wraps the hue, divides by the blended alpha, converts to
sRGB, clips and rounds as :func:`lerp_color` does, and builds a colour of ``a``'s kind (a
hex string as :func:`to_hex` writes it). Arrays and plain ``fn(a, b, t)`` interpolators have
no columns.

An interpolator opts in by having a ``prepare(a, b)`` method that returns a
:class:`Prepared` (:class:`Preparable`); a plain function gets one whose ``at`` calls it.
:class:`Components` does the column work for any value made of floats:

>>> from tweenlib.interpolate import register_interpolator
>>> class Temp:
...     def __init__(self, kelvin): self.kelvin = kelvin
>>> class TempBlend:
...     def __call__(self, a, b, t): return Temp((1 - t) * a.kelvin + t * b.kelvin)
...     def prepare(self, a, b):
...         return Components(a, b, (a.kelvin,), (b.kelvin,), lambda row: Temp(row[0]))
>>> register_interpolator(Temp, TempBlend())
>>> p = prepare(Temp(1000.0), Temp(3000.0))
>>> p.at(0.25).kelvin, p.width, p.start_columns, p.from_columns([2000.0]).kelvin
(1500.0, 1, (1000.0,), 2000.0)
>>> q = prepare((0, 0, 255), "#ff0000", space="oklab")
>>> q.at(0.5), q.width
((140, 83, 162), 4)
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator, Sequence
from itertools import chain
from typing import Any, Generic, Protocol, TypeVar, overload, runtime_checkable

import numpy as np

from tweenlib._validate import choice, finite_array
from tweenlib.interpolate.color import emit_color, iter_colors, read_color
from tweenlib.interpolate.colormix import (
    HUE_METHODS,
    blend_ends,
    blend_result,
    blend_result_rows,
    round_half_up_rows,
)
from tweenlib.interpolate.registry import (
    interpolator_for,
    lerp_array,
    lerp_number,
    lerp_sequence,
)
from tweenlib.interpolate.spaces import SPACES
from tweenlib.typing import ColorLike, FloatArray

__all__ = [
    "BuildsRows",
    "Components",
    "Preparable",
    "Prepared",
    "RowsBuilder",
    "RowsStream",
    "components_rows",
    "is_numeric",
    "prepare",
    "prepare_color",
    "rows_stream",
    "streaming",
    "with_prepare",
]

_REALS = (int, float, np.integer, np.floating)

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


def _number_rows(block: FloatArray) -> list[Any]:
    """A number's rows builder: the floats of the one column."""
    out: list[Any] = block[:, 0].tolist()
    return out


def _sequence_rows(container: type) -> RowsBuilder:
    """Tuples or lists of the columns' floats (``components_rows(container)``'s values,
    streamed: zipped from the columns' lists)."""

    def stream(block: FloatArray) -> Iterator[Any]:
        rows = zip(*block.T.tolist(), strict=True)
        return rows if container is tuple else map(container, rows)

    built: RowsBuilder = streaming(stream)
    return built


def is_numeric(prepared: Prepared[Any]) -> bool:
    """Whether ``prepared``'s values are its columns as plain numbers: a number, or a tuple
    or list of numbers (a writer that converts numbers, e.g. rounding, may then convert the
    columns directly).

    >>> is_numeric(prepare(1.0, 2.0)), is_numeric(prepare((0, 0), (1, 2)))
    (True, True)
    >>> is_numeric(prepare("#000", "#fff"))
    False
    """
    return getattr(prepared, "rows_builder", None) in _NUMERIC_ROWS


class _Number:
    """A number: one column, ``(1 - t)·a + t·b`` as a float (what ``lerp_number`` gives)."""

    __slots__ = ("_a", "_b", "_fa", "_fb", "end_columns", "start_columns", "width")
    rows_builder: RowsBuilder = staticmethod(_number_rows)

    def __init__(self, a: Any, b: Any) -> None:
        lerp_number(a, b, 0.5)  # its checks and messages: b a number, both finite
        self._a, self._b, self._fa, self._fb = a, b, float(a), float(b)
        self.width: int | None = 1
        self.start_columns: tuple[float, ...] | None = (self._fa,)
        self.end_columns: tuple[float, ...] | None = (self._fb,)

    def at(self, t: float) -> Any:
        if t == 0.0:
            return self._a
        if t == 1.0:
            return self._b
        return (1.0 - t) * self._fa + t * self._fb

    def from_columns(self, row: Sequence[float]) -> Any:
        return float(row[0])


class _Call:
    """Any ``fn(a, b, t)``: ``at`` calls it; no columns. A trial blend checks the ends."""

    __slots__ = ("_a", "_b", "_fn", "end_columns", "start_columns", "width")

    def __init__(self, fn: Callable[[Any, Any, float], Any], a: Any, b: Any) -> None:
        fn(a, b, 0.5)  # catches mismatched kinds now, not at the first frame
        self._fn, self._a, self._b = fn, a, b
        self.width: int | None = None
        self.start_columns: tuple[float, ...] | None = None
        self.end_columns: tuple[float, ...] | None = None

    def at(self, t: float) -> Any:
        if t == 0.0:
            return self._a
        if t == 1.0:
            return self._b
        return self._fn(self._a, self._b, t)

    def from_columns(self, row: Sequence[float]) -> Any:
        raise TypeError(f"{self._fn!r} has no column form (width is None); use at(t)")


class _Color:
    """Two colours in their blending columns (:func:`blend_ends`); see :func:`prepare_color`."""

    __slots__ = ("_a", "_b", "_kind", "_n", "_space", "end_columns", "rows_builder",
                 "start_columns", "width")  # fmt: skip

    def __init__(self, a: Any, b: Any, space: str, hue: str) -> None:
        ca, alpha_a, self._kind = read_color("a", a)
        cb, alpha_b, _ = read_color("b", b)
        self._a, self._b, self._space = a, b, space
        self._n = 4 if alpha_a or alpha_b else 3  # as lerp_color: one shape throughout
        self.rows_builder: RowsBuilder = _color_rows(self._kind, space, self._n)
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
def _color_rows(kind: Any, space: str, n: int) -> RowsBuilder:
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


#: Rows a colour rows builder converts in one pass (see :func:`_color_rows`).
COLOR_BLOCK = 4096


class _Array:
    """Arrays of one shape: ``(1 - t)·a + t·b`` on the checked float arrays; no columns."""

    __slots__ = ("_a", "_b", "_fa", "_fb", "end_columns", "start_columns", "width")

    def __init__(self, a: Any, b: Any) -> None:
        lerp_array(a, b, 0.5)  # its checks: finite, one shape
        self._a, self._b = a, b
        self._fa, self._fb = finite_array("a", a), finite_array("b", b)
        self.width: int | None = None
        self.start_columns: tuple[float, ...] | None = None
        self.end_columns: tuple[float, ...] | None = None

    def at(self, t: float) -> Any:
        if t == 0.0:
            return self._a
        if t == 1.0:
            return self._b
        return (1.0 - t) * self._fa + t * self._fb

    def from_columns(self, row: Sequence[float]) -> Any:
        raise TypeError("an array tween has no column form (width is None); use at(t)")


def _prepare_sequence(a: Any, b: Any) -> Prepared[Any]:
    lerp_sequence(a, b, 0.5)  # its checks and messages (kinds, lengths, finite components)
    if all(isinstance(c, _REALS) for c in a) and all(isinstance(c, _REALS) for c in b):
        # a tuple subclass (a namedtuple) comes back as a plain tuple, as lerp_sequence does
        build: Callable[[list[float]], Any] = tuple if isinstance(a, tuple) else list
        return Components(a, b, a, b, build, _SEQUENCE_ROWS[build])
    return _Call(lerp_sequence, a, b)  # nested values: each component its own interpolator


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
    return _Color(a, b, space, hue)


def _by_interpolator(fn: Any, a: Any, b: Any) -> Prepared[Any]:
    prep = getattr(fn, "prepare", None)
    if callable(prep):
        out = prep(a, b)
        if not isinstance(out, Prepared):
            raise TypeError(
                f"interpolator {fn!r}: prepare(a, b) must return a Prepared (at, from_columns, "
                f"width, start_columns, end_columns), got {out!r}"
            )
        return out
    if not callable(fn):
        raise TypeError(
            f"interpolator must be callable as fn(a, b, t) or have prepare(a, b), got {fn!r}"
        )
    return _Call(fn, a, b)


@overload
def prepare(
    a: float,
    b: float,
    *,
    space: None = None,
    hue: None = None,
    interpolator: None = None,
) -> Prepared[float]: ...
@overload
def prepare(
    a: V,
    b: object,
    *,
    space: str | None = None,
    hue: str | None = None,
    interpolator: Callable[[Any, Any, float], Any] | Preparable | None = None,
) -> Prepared[V]: ...
def prepare(
    a: Any,
    b: Any,
    *,
    space: str | None = None,
    hue: str | None = None,
    interpolator: Callable[[Any, Any, float], Any] | Preparable | None = None,
) -> Prepared[Any]:
    """Validate and convert ``a`` and ``b`` once; blend them with the result's ``at(t)``.

    With ``space`` or ``hue`` (or a hex string ``a``) the ends blend as colours,
    ``lerp_color(a, b, t, space or "hsv", hue or "shorter")``; with ``interpolator`` by
    that (its ``prepare`` if it has one, else calls of it); otherwise by
    ``interpolator_for(a)``. Errors name the argument (``a``, ``b``, ``space``...).

    >>> p = prepare(0, 10)
    >>> p.at(0.25), p.at(0.0), p.start_columns, p.end_columns
    (2.5, 0, (0.0,), (10.0,))
    >>> prepare("#000", "#fff").at(0.5)
    '#808080'
    """
    if interpolator is not None:
        if space is not None or hue is not None:
            raise TypeError(
                f"give interpolator or space/hue, not both: interpolator={interpolator!r}, "
                f"space={space!r}, hue={hue!r}"
            )
        return _by_interpolator(interpolator, a, b)
    if space is not None or hue is not None or isinstance(a, str):
        return prepare_color(a, b, "hsv" if space is None else space, hue or "shorter")
    return _by_interpolator(interpolator_for(a), a, b)


def with_prepare(
    fn: Callable[[Any, Any, Any], Any], prep: Callable[[Any, Any], Prepared[Any]]
) -> Callable[[Any, Any, Any], Any]:
    """Give the plain interpolator ``fn`` a ``prepare`` (so :func:`prepare` uses ``prep``);
    returns ``fn``. For function interpolators; a class can define the method itself."""
    if not callable(fn) or not callable(prep):
        raise TypeError(f"fn and prep must be callable, got fn={fn!r}, prep={prep!r}")
    setattr(fn, "prepare", prep)  # noqa: B010 (a function's attribute: mypy needs setattr)
    return fn


#: The rows builders of tuples and lists of numbers (one each, so their rows group), and
#: those whose values are the columns as numbers.
_SEQUENCE_ROWS: dict[Any, RowsBuilder] = {tuple: _sequence_rows(tuple), list: _sequence_rows(list)}
_NUMERIC_ROWS = frozenset((_number_rows, *_SEQUENCE_ROWS.values()))

with_prepare(lerp_number, _Number)
with_prepare(lerp_sequence, _prepare_sequence)
with_prepare(lerp_array, _Array)
