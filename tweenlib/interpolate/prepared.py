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

from collections.abc import Callable, Iterator, Sequence
from typing import Any, TypeVar, overload

import numpy as np

from tweenlib._validate import finite_array
from tweenlib.interpolate.prepared_color import COLOR_BLOCK, PreparedColor, prepare_color
from tweenlib.interpolate.protocol import (
    BuildsRows,
    Components,
    Preparable,
    Prepared,
    RowsBuilder,
    RowsStream,
    components_rows,
    rows_stream,
    streaming,
)
from tweenlib.interpolate.registry import (
    interpolator_for,
    lerp_array,
    lerp_number,
    lerp_sequence,
)
from tweenlib.typing import FloatArray

# (the protocol and the colours have modules of their own; their names are here too, the
# one place a user imports the prepared interpolators from)
__all__ = [
    "COLOR_BLOCK",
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

#: The type of a start value.
V = TypeVar("V")

_REALS = (int, float, np.integer, np.floating)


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


def _by_interpolator(fn: Any, a: Any, b: Any) -> Prepared[Any]:
    prep = getattr(fn, "prepare", None)
    if callable(prep):
        out: Prepared[Any] = prep(a, b)
        # (the library's own kinds need no protocol check, which costs ~15 µs on 3.11)
        if type(out) not in _OWN_KINDS and not isinstance(out, Prepared):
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

#: The prepared kinds this library makes: they are Prepared by construction.
_OWN_KINDS = frozenset((_Number, _Call, _Array, Components, PreparedColor))

with_prepare(lerp_number, _Number)
with_prepare(lerp_sequence, _prepare_sequence)
with_prepare(lerp_array, _Array)
