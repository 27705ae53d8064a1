"""What an attribute tween refuses when it is made or reset (internal).

:class:`~tweenlib.tween.PropTween` checks its arguments at the call that gives them: its
options (``mode``, ``immediate_render``, ``relative``, ``interpolator`` or ``space``,
``snap``, ``dynamic``), the shape of its ``props`` (and of ``start_props`` for
``"from_to"``), a number given for an attribute that holds a vector, a ``dynamic=True`` end
that is not callable, and the paths and values that ``reset_to`` is given. These checks
need no tween: the ones that need a trial blend of the ends are the record's
(:mod:`tweenlib.tween._prop_ends`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from tweenlib._validate import choice
from tweenlib.tween.props import get_path, parse_relative
from tweenlib.tween.tween import check_space, is_real

if TYPE_CHECKING:
    from tweenlib.tween._prop_ends import Prop

__all__ = [
    "MODES",
    "check_dynamic_end",
    "check_kind",
    "check_options",
    "check_props_dict",
    "check_start_props",
    "is_real",
    "staged_resets",
]

#: The ways a PropTween takes its values.
MODES = ("to", "from", "from_to")


def check_options(
    mode: Any,
    immediate_render: Any,
    relative: Any,
    interpolator: Any,
    space: Any,
    snap: Any,
    dynamic: Any,
) -> None:
    """The options of ``PropTween(...)`` other than the timing ones, in the order they are
    checked (the first refused raises)."""
    choice("mode", mode, MODES)
    if immediate_render is not None and not isinstance(immediate_render, bool):
        raise TypeError(f"immediate_render must be a bool or None, got {immediate_render!r}")
    if not isinstance(relative, bool):
        raise TypeError(f"relative must be a bool, got {relative!r}")
    if interpolator is not None and not callable(interpolator):
        raise TypeError(f"interpolator must be callable, got {interpolator!r}")
    check_space(space, interpolator)
    if not isinstance(snap, bool):
        raise TypeError(f"snap must be a bool, got {snap!r}")
    if not isinstance(dynamic, bool):
        raise TypeError(f"dynamic must be a bool, got {dynamic!r}")
    if dynamic and mode == "from":
        raise ValueError(
            "dynamic=True re-reads a callable end each frame; from_() takes its end from "
            "the target (use from_to with a callable end)"
        )


def check_props_dict(props: Any) -> None:
    """Refuse ``props`` unless it is a non-empty dict (of path -> value)."""
    if not isinstance(props, dict) or not props:
        raise TypeError(f"props must be a non-empty dict of path -> value, got {props!r}")


def check_start_props(props: dict[str, Any], start_props: Any) -> None:
    """``"from_to"``: refuse ``start_props`` unless it is a dict of the same paths."""
    if not isinstance(start_props, dict) or set(start_props) != set(props):
        got = sorted(start_props) if isinstance(start_props, dict) else start_props
        raise ValueError(
            f"start_props must name the same paths as end_props {sorted(props)}, got {got!r}"
        )


def check_dynamic_end(path: str, value: Any) -> None:
    """``dynamic=True``: refuse an end that is not a callable (it is read each frame)."""
    if not callable(value):
        raise TypeError(
            f"property {path!r}: with dynamic=True the end must be a callable read "
            f"each frame, got {value!r}"
        )


def check_kind(path: str, current: Any, given: Any) -> None:
    """Refuse a number given for an attribute holding a vector (a writer would spread it)."""
    if is_real(given) and not is_real(current) and hasattr(current, "__len__"):
        raise TypeError(
            f"property {path!r} holds a {type(current).__name__} ({current!r}); "
            f"a number ({given!r}) cannot be its value (give one of the same kind)"
        )


def staged_resets(
    props: dict[str, Any], by_path: dict[str, Prop], target: object, dynamic: bool
) -> list[tuple[Prop, bool, Any]]:
    """``reset_to(props)``'s new ends, checked before any is kept: ``(record, relative,
    value)`` for each path of ``props``, each a path of the tween (``by_path``, in the
    tween's order), a callable with ``dynamic``, and of the kind ``target`` holds there."""
    staged = []
    for path, value in props.items():
        if path not in by_path:
            raise ValueError(f"reset_to(): {path!r} is not a path of this tween {tuple(by_path)}")
        if dynamic and not callable(value):
            raise TypeError(f"property {path!r}: dynamic=True needs a callable end, got {value!r}")
        rel, val = parse_relative(value)
        if not rel and not dynamic:
            check_kind(path, get_path(target, by_path[path].parts), val)
        staged.append((by_path[path], rel, val))
    return staged
