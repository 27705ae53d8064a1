"""Curves as data: :func:`to_dict` / :func:`from_dict`, JSON-safe, versioned and exact.

``curve.to_dict()`` (every curve and spline kind has it) gives a plain dict of the kind's
name, the format version and the constructor arguments that rebuild it, with every array as
nested lists of Python floats::

    {"kind": "catmull_rom", "version": 1, "points": [[0.0, 0.0], ...], "alpha": 0.5,
     "closed": False, "ends": "zero", "end_velocities": None, "times": None}

``from_dict(d)`` checks the version and the kind and calls the kind's constructor with the
rest. The arguments come from each class's public ``constructor_args()`` (the values it
was built with, as it stored them after checking), so the rebuilt curve computes from the
same floats and evaluates bit for bit as the original; ``json.dumps`` writes a float by its
shortest ``repr``, which reads back to the same float, so a trip through JSON changes
nothing either. A piece taken from a spline (``segments``) or made by ``split`` keeps its
control points exactly but is rebuilt from them, so its evaluation agrees to rounding
(those are computed about an origin the control points do not record); a HermiteSpline's
halves are rebuilt from their own knots and velocities, bit for bit.

A ``HermiteSpline`` whose incoming and outgoing velocities differ at some point (made by
``HermiteSpline.from_tangents``, or a ``split`` or ``reversed`` whose velocities no longer
agree to the bit; ``velocities_agree`` says which) is not what its constructor takes: its
kind is ``"hermite_spline_tangents"``, with both velocity lists per unit of ``spline_t``
(``from_tangents_args()``), and ``from_dict`` calls ``HermiteSpline.from_tangents``::

    {"kind": "hermite_spline_tangents", "version": 2, "points": [[0.0, 0.0], ...],
     "outgoing": [[1.0, 0.0], ...], "incoming": [[1.0, 0.0], ...], "closed": False,
     "times": None}

**Versions.** ``"version"`` is the first format version that has the dict's form: 1 for
every form of the first format (every kind but ``"hermite_spline_tangents"``), 2 for
``"hermite_spline_tangents"``, added in version 2. :func:`from_dict` reads every version up
to :data:`FORMAT_VERSION`, so data written before keeps loading, and a tweenlib that reads
version 1 only still reads every dict whose form it knows (and names the version of the
others).

A ``ParametricCurve`` holds a Python function and is refused (``TypeError``); its fitted
pieces can be saved (``to_bezier()``).
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Mapping
from typing import Any, Protocol

import numpy as np

from tweenlib._validate import suggest
from tweenlib.curves.bezier import (
    Bezier,
    BezierSpline,
    CubicBezier,
    LinearBezier,
    QuadraticBezier,
)
from tweenlib.curves.bspline import BSpline
from tweenlib.curves.cardinal import Cardinal, CatmullRom, KochanekBartels
from tweenlib.curves.hermite import CubicHermite, HermiteSpline
from tweenlib.curves.monotone import MonotoneCubic
from tweenlib.curves.natural import NaturalCubic
from tweenlib.curves.nurbs import NURBS
from tweenlib.curves.parametric import ParametricCurve
from tweenlib.curves.quaternion import QuaternionSpline
from tweenlib.curves.rational import RationalBezier

__all__ = ["FORMAT_VERSION", "KINDS", "TANGENTS_KIND", "Rebuildable", "from_dict", "to_dict"]

#: The newest format version; :func:`from_dict` reads it and every one before it, and
#: :func:`to_dict` writes the first that has the curve's form (see the module docstring).
FORMAT_VERSION = 2

#: The kind of a HermiteSpline described by :meth:`HermiteSpline.from_tangents
#: <tweenlib.curves.hermite.HermiteSpline.from_tangents>` (added in format version 2).
TANGENTS_KIND = "hermite_spline_tangents"

#: The format version each kind was added in, where it is not 1.
_ADDED_IN = {TANGENTS_KIND: 2}


class Rebuildable(Protocol):
    """What :func:`to_dict` needs of a curve: the arguments that rebuild it exactly."""

    def constructor_args(self) -> dict[str, object]: ...


#: Kind name -> class. ``ParametricCurve`` is named so that it is refused by name.
#: ``HermiteSpline`` has two names, one a form: its constructor's and ``from_tangents``'s.
KINDS: dict[str, type] = {
    "bezier": Bezier,
    "linear_bezier": LinearBezier,
    "quadratic_bezier": QuadraticBezier,
    "cubic_bezier": CubicBezier,
    "bezier_spline": BezierSpline,
    "bspline": BSpline,
    "cubic_hermite": CubicHermite,
    "hermite_spline": HermiteSpline,
    TANGENTS_KIND: HermiteSpline,
    "catmull_rom": CatmullRom,
    "cardinal": Cardinal,
    "kochanek_bartels": KochanekBartels,
    "natural_cubic": NaturalCubic,
    "monotone_cubic": MonotoneCubic,
    "rational_bezier": RationalBezier,
    "nurbs": NURBS,
    "quaternion_spline": QuaternionSpline,
    "parametric": ParametricCurve,
}
_NAMES = {cls: name for name, cls in KINDS.items() if name != TANGENTS_KIND}


def _builder(kind: str, cls: type) -> Callable[..., Any]:
    """The constructor that takes the kind's arguments."""
    if kind == TANGENTS_KIND:
        return HermiteSpline.from_tangents
    return BezierSpline.from_segments if cls is BezierSpline else cls


def _json_safe(name: str, value: Any) -> Any:
    """``value`` with arrays and tuples as lists and numpy scalars as Python ones."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (list, tuple)):
        return [_json_safe(name, v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value)
    if value is None or isinstance(value, str):
        return value
    raise TypeError(f"argument {name!r} has no JSON form: {value!r}")  # a new kind's bug


def to_dict(curve: Any) -> dict[str, Any]:
    """The JSON-safe, versioned dict of ``curve`` (see the module docstring).

    >>> from tweenlib.curves import CubicBezier
    >>> to_dict(CubicBezier((0, 0), (0, 1), (1, 1), (1, 0)))["kind"]
    'cubic_bezier'
    """
    name = _NAMES.get(type(curve))
    if name is None:
        raise TypeError(
            f"curve must be one of the tweenlib curve kinds "
            f"({', '.join(c.__name__ for c in KINDS.values())}), got {type(curve).__name__}"
        )
    if type(curve) is HermiteSpline and not curve.velocities_agree:
        name, args = TANGENTS_KIND, curve.from_tangents_args()
    else:
        args = curve.constructor_args()  # ParametricCurve raises here, saying why
    out: dict[str, Any] = {"kind": name, "version": _ADDED_IN.get(name, 1)}
    for key, value in args.items():
        out[key] = _json_safe(key, value)
    return out


def from_dict(data: Mapping[str, Any]) -> Any:
    """The curve described by ``data`` (a dict from :func:`to_dict`, e.g. read from JSON).

    Refuses (``ValueError``) a missing or unknown ``version`` (any from 1 to
    :data:`FORMAT_VERSION` is read), an unknown ``kind`` (with the closest names) or one
    newer than the version, and arguments the kind does not take; the kind's own
    constructor checks the values.

    >>> from tweenlib.curves import CatmullRom
    >>> c = CatmullRom([(0, 0), (1, 1), (2, 0)], closed=True)
    >>> from_dict(to_dict(c)).closed
    True
    """
    if not isinstance(data, Mapping):
        raise TypeError(f"data must be a dict from to_dict(), got {type(data).__name__}")
    version = data.get("version")
    if (
        isinstance(version, bool)
        or not isinstance(version, (int, np.integer))
        or not 1 <= version <= FORMAT_VERSION
    ):
        raise ValueError(
            f"data['version'] must be an integer from 1 to {FORMAT_VERSION} (the versions "
            f"this tweenlib reads), got {version!r}"
        )
    kind = data.get("kind")
    if not isinstance(kind, str) or kind not in KINDS:
        near = suggest(kind, KINDS)
        hint = f"; did you mean {' or '.join(map(repr, near))}?" if near else ""
        raise ValueError(f"data['kind'] must be one of {sorted(KINDS)}, got {kind!r}{hint}")
    cls = KINDS[kind]
    if version < _ADDED_IN.get(kind, 1):
        raise ValueError(
            f"data['kind'] {kind!r} was added in format version {_ADDED_IN[kind]}, but "
            f"data['version'] is {version!r}"
        )
    if cls is ParametricCurve:
        raise TypeError("a ParametricCurve holds a Python function and has no data form")
    args = {k: v for k, v in data.items() if k not in ("kind", "version")}
    build = _builder(kind, cls)
    accepted = [p for p in inspect.signature(build).parameters if p not in ("self", "cls")]
    for key in args:
        if key not in accepted:
            near = suggest(key, accepted)
            hint = f"; did you mean {' or '.join(map(repr, near))}?" if near else ""
            raise ValueError(
                f"data[{key!r}] is not an argument of kind {kind!r} (it takes {accepted}){hint}"
            )
    return build(**args)
