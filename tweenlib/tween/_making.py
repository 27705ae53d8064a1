"""The Tweener's tween-making calls: ``to``, ``from_``, ``from_to`` (one target, or many as
a :class:`~tweenlib.tween.TweenGroup`, with ``stagger=``) and ``quick_to``, and the checks
of their options (internal: :class:`~tweenlib.tween.Tweener` inherits them).

They make the animation, apply the overwrite policy and hand it to the Tweener's public
``add`` (with its tag); they use nothing else of the Tweener but ``tweens_of``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, overload

from tweenlib._validate import non_negative, suggest
from tweenlib.tween._deps import resolve_ease
from tweenlib.tween._tags import check_tag
from tweenlib.tween.animation import Sink
from tweenlib.tween.attr import PropTween
from tweenlib.tween.options import (
    OPTIONS,
    OVERWRITE,
    QUICK_TO_OPTIONS,
    QuickToOptions,
    TweenOptions,
)
from tweenlib.tween.props import check_writable
from tweenlib.tween.quick import QuickTo
from tweenlib.tween.stagger import StaggerLike, TweenGroup, is_target_list, tween_group
from tweenlib.typing import EaseLike

if TYPE_CHECKING:  # typeshed knows typing_extensions; at run time it need not be installed
    from typing_extensions import Unpack

__all__ = ["TweenMaking"]


def check_options(
    call: str, options: dict[str, Any], names: tuple[str, ...] = OPTIONS
) -> tuple[str, str | None]:
    """Refuse option names not in ``names`` (with close matches); take out and return the
    overwrite policy and the tag."""
    for name in options:
        if name not in names:
            close = suggest(name, names, cutoff=0.6)
            hint = f"; did you mean {close}?" if close else f"; options: {list(names)}"
            raise TypeError(f"{call}() got an unknown option {name!r}{hint}")
    policy = options.pop("overwrite", "auto")
    if policy not in OVERWRITE:
        close = suggest(policy, OVERWRITE, cutoff=0.6)
        raise ValueError(f"overwrite must be one of {OVERWRITE}, got {policy!r} (close: {close})")
    return str(policy), check_tag(options.pop("tag", None))


#: The options of quick_to's tween: its own (the ease is a parameter) and to()'s.
_QUICK_NAMES = (*QUICK_TO_OPTIONS, "ease")


class TweenMaking:
    """The making calls of :class:`~tweenlib.tween.Tweener` (see the module docstring)."""

    __slots__ = ()

    if TYPE_CHECKING:

        def add(self, anim: Any, tag: str | None = None) -> Any: ...

        def tweens_of(self, target: object = None, *, tag: str | None = None) -> list[Any]: ...

    def _make(
        self,
        call: str,
        target: Any,
        props: Any,
        duration: float,
        mode: str,
        start_props: Any,
        stagger: StaggerLike | None,
        given: Mapping[str, object],
    ) -> PropTween | TweenGroup:
        options: dict[str, Any] = dict(given)
        policy, tag = check_options(call, options)
        anim: PropTween | TweenGroup
        if stagger is not None or is_target_list(target):
            anim = tween_group(
                target, props, duration, stagger=stagger, mode=mode, start_props=start_props,
                **options,
            )  # fmt: skip
            tweens = list(anim.tweens)
        else:
            anim = PropTween(
                target, props, duration, mode=mode, start_props=start_props, **options
            )
            tweens = [anim]
        if policy == "all":
            for tw in tweens:
                for other in self.tweens_of(tw.target):
                    other.kill()
        elif policy == "none":
            for tw in tweens:
                tw.overwrite_hook = _no_overwrite
        self.add(anim, tag=tag)
        return anim

    @overload
    def to(  # type: ignore[overload-overlap]
        self,
        target: list[Any] | tuple[Any, ...],
        props: dict[str, Any],
        duration: float,
        *,
        stagger: StaggerLike | None = None,
        **options: Unpack[TweenOptions],
    ) -> TweenGroup: ...
    @overload
    def to(
        self,
        target: object,
        props: dict[str, Any],
        duration: float,
        *,
        stagger: None = None,
        **options: Unpack[TweenOptions],
    ) -> PropTween: ...
    @overload
    def to(
        self,
        target: object,
        props: dict[str, Any],
        duration: float,
        *,
        stagger: StaggerLike,
        **options: Unpack[TweenOptions],
    ) -> TweenGroup: ...
    def to(
        self,
        target: Any,
        props: dict[str, Any],
        duration: float,
        *,
        stagger: StaggerLike | None = None,
        **options: Unpack[TweenOptions],
    ) -> PropTween | TweenGroup:
        """Tween ``target``'s attributes to ``props`` (start values read when it starts).

        Options: ``ease``, ``delay``, ``repeat``, ``yoyo``, ``interpolator``, ``relative``,
        ``dynamic`` (callable ends read each frame), ``overwrite``, ``tag`` and the ``on_*``
        callbacks. Values ``"+=x"``/``"-=x"`` are relative.

        Given a list or tuple of targets, or ``stagger=`` (seconds between starts, a
        :class:`~tweenlib.tween.Stagger` or a mapping of its keywords), it returns one
        :class:`~tweenlib.tween.TweenGroup` of a tween per target, played (paused,
        reversed, sought) as one animation; its ``delay``, ``repeat``, ``yoyo`` and
        callbacks are the group's. One target without ``stagger``: a
        :class:`~tweenlib.tween.PropTween`.

        >>> from tweenlib.tween import Tweener
        >>> class Dot: y = 0.0
        >>> dots, tweener = [Dot(), Dot(), Dot()], Tweener()
        >>> group = tweener.to(dots, {"y": 10.0}, 1.0, stagger=0.5)
        >>> tweener.update(1.0); [d.y for d in dots]
        [10.0, 5.0, 0.0]
        """
        return self._make("to", target, props, duration, "to", None, stagger, options)

    @overload
    def from_(  # type: ignore[overload-overlap]
        self,
        target: list[Any] | tuple[Any, ...],
        props: dict[str, Any],
        duration: float,
        *,
        stagger: StaggerLike | None = None,
        **options: Unpack[TweenOptions],
    ) -> TweenGroup: ...
    @overload
    def from_(
        self,
        target: object,
        props: dict[str, Any],
        duration: float,
        *,
        stagger: None = None,
        **options: Unpack[TweenOptions],
    ) -> PropTween: ...
    @overload
    def from_(
        self,
        target: object,
        props: dict[str, Any],
        duration: float,
        *,
        stagger: StaggerLike,
        **options: Unpack[TweenOptions],
    ) -> TweenGroup: ...
    def from_(
        self,
        target: Any,
        props: dict[str, Any],
        duration: float,
        *,
        stagger: StaggerLike | None = None,
        **options: Unpack[TweenOptions],
    ) -> PropTween | TweenGroup:
        """Tween ``target``'s attributes from ``props`` to the values they hold at the start
        (several targets and ``stagger=`` as in :meth:`to`)."""
        return self._make("from_", target, props, duration, "from", None, stagger, options)

    @overload
    def from_to(  # type: ignore[overload-overlap]
        self,
        target: list[Any] | tuple[Any, ...],
        start_props: dict[str, Any],
        end_props: dict[str, Any],
        duration: float,
        *,
        stagger: StaggerLike | None = None,
        **options: Unpack[TweenOptions],
    ) -> TweenGroup: ...
    @overload
    def from_to(
        self,
        target: object,
        start_props: dict[str, Any],
        end_props: dict[str, Any],
        duration: float,
        *,
        stagger: None = None,
        **options: Unpack[TweenOptions],
    ) -> PropTween: ...
    @overload
    def from_to(
        self,
        target: object,
        start_props: dict[str, Any],
        end_props: dict[str, Any],
        duration: float,
        *,
        stagger: StaggerLike,
        **options: Unpack[TweenOptions],
    ) -> TweenGroup: ...
    def from_to(
        self,
        target: Any,
        start_props: dict[str, Any],
        end_props: dict[str, Any],
        duration: float,
        *,
        stagger: StaggerLike | None = None,
        **options: Unpack[TweenOptions],
    ) -> PropTween | TweenGroup:
        """Tween ``target``'s attributes from ``start_props`` to ``end_props`` (several
        targets and ``stagger=`` as in :meth:`to`)."""
        return self._make(
            "from_to", target, end_props, duration, "from_to", start_props, stagger, options
        )

    def quick_to(
        self,
        target: object,
        path: str,
        duration: float,
        ease: EaseLike = "linear",
        **options: Unpack[QuickToOptions],
    ) -> QuickTo:
        """A function that sends ``target.<path>`` to each value it is called with, from
        the value it holds then, over ``duration`` with ``ease`` (GSAP's ``quickTo``; see
        :class:`~tweenlib.tween.QuickTo`). The other options are :meth:`to`'s.

        >>> from tweenlib.tween import Tweener
        >>> class Cursor: x = 0.0
        >>> cursor, tweener = Cursor(), Tweener()
        >>> x_to = tweener.quick_to(cursor, "x", 0.5)
        >>> tw = x_to(10.0); tweener.update(0.25); tw = x_to(-10.0); tweener.update(0.25)
        >>> cursor.x  # from 5 halfway to -10
        -2.5
        """
        if is_target_list(target):
            raise TypeError(f"quick_to() drives one target, got {target!r}")
        check_writable(target, path)
        non_negative("duration", duration)
        resolve_ease(ease)
        opts: dict[str, Any] = {**options, "ease": ease}
        check_options("quick_to", dict(opts), _QUICK_NAMES)  # (names, overwrite, tag)

        def make(obj: object, props: dict[str, Any]) -> PropTween:
            tw = self._make("quick_to", obj, props, duration, "to", None, None, opts)
            assert isinstance(tw, PropTween)
            return tw

        return QuickTo(target, path, duration, make)


def _no_overwrite(tw: PropTween, sink: Sink, key: float) -> None:
    """``overwrite="none"``: starting touches no other tween."""
