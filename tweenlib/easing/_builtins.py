"""The one registry of the built-in easings (internal).

:data:`DEFINITIONS` holds each built-in compiled from one definition by
:mod:`tweenlib.easing._define` (an :class:`EasingDef`: the public function, its array formula
and kernel); :data:`BUILTINS` every easing with a name (those and the CSS presets). What reads
them: :func:`definition`, :func:`is_builtin` and :func:`~tweenlib.easing._kernels.kernel`.
"""

from __future__ import annotations

from dataclasses import dataclass

from tweenlib.easing._protocols import Batch, Easing, Kernel

__all__ = ["BUILTINS", "DEFINITIONS", "EasingDef", "definition", "is_builtin"]

#: The built-in easings by snake_case name: those of :data:`DEFINITIONS` and the CSS presets.
BUILTINS: dict[str, Easing] = {}


@dataclass(frozen=True)
class EasingDef:
    """One built-in easing, as :func:`tweenlib.easing._define.define` compiled it."""

    name: str
    #: The source of the fast path (the formula behind its range test).
    source: str
    function: Easing
    array: Batch
    kernel: Kernel
    #: True when ``kernel`` is also the public array path (hand-written, or the formula
    #: compiled in place by :mod:`tweenlib.easing._inplace`).
    direct: bool


#: Every built-in compiled from one definition, by name: the one registry of the built-ins.
DEFINITIONS: dict[str, EasingDef] = {}


def definition(ease: object) -> EasingDef | None:
    """The definition of a compiled built-in, or None for any other object.

    >>> from tweenlib.easing import out_bounce
    >>> definition(out_bounce).direct, definition(print)
    (True, None)
    """
    found = DEFINITIONS.get(getattr(ease, "__name__", None) or "")
    return found if found is not None and found.function is ease else None


_builtin_ids: tuple[int, frozenset[int]] = (0, frozenset())


def is_builtin(ease: object) -> bool:
    """Whether ``ease`` is one of :data:`BUILTINS` (which all take arrays).

    An identity set derived from :data:`BUILTINS` (only ever added to) whenever it has grown,
    so the engines' per-row test is one set look-up.

    >>> from tweenlib.easing import ease_in, in_quad
    >>> is_builtin(in_quad), is_builtin(ease_in), is_builtin(lambda t: t)
    (True, True, False)
    """
    global _builtin_ids
    if _builtin_ids[0] != len(BUILTINS):
        _builtin_ids = (len(BUILTINS), frozenset(id(f) for f in BUILTINS.values()))
    return id(ease) in _builtin_ids[1]
