"""Finding and killing what a :class:`~tweenlib.tween.Tweener` runs, by target and by tag,
and the ``"auto"`` overwrite policy that looks up the same index (internal: the Tweener
inherits them).

A target's nodes (the attribute tweens, follows and path followers writing to it, nested
ones included) come from the Tweener's weak index of targets (``_targets``); an item's tag
from its tag index (``_tags``). ``tweens_of``, ``kill`` and the tag lookups reach into the
child Tweeners (groups), depth first, and see only what still runs.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from typing import TYPE_CHECKING, Any

from tweenlib.tween._tags import check_tag
from tweenlib.tween.animation import Animation, Sink
from tweenlib.tween.attr import PropTween
from tweenlib.tween.props import split_path

if TYPE_CHECKING:
    from tweenlib.tween._tags import TagIndex
    from tweenlib.tween._targets import TargetIndex
    from tweenlib.typing import Driven

__all__ = ["TweenFinding"]


class TweenFinding:
    """The look-ups and kills of :class:`~tweenlib.tween.Tweener` (see the module
    docstring)."""

    if TYPE_CHECKING:  # (set in Tweener.__init__)
        _listed: dict[int, Any]
        _targets: TargetIndex
        _tags: TagIndex
        _batches: list[Driven]
        _driver: object | None

    def tweens_of(self, target: object = None, *, tag: str | None = None) -> list[Any]:
        """The running attribute tweens and follows of ``target`` (nested ones included),
        here and in child Tweeners; with ``tag``, only those in animations added with that
        tag. ``tag`` alone: the running animations, follows and groups added with it."""
        label = check_tag(tag)
        if target is None:
            if label is None:
                raise TypeError("tweens_of() needs a target, a tag= or both")
            return [item for item in self._tagged(label) if not getattr(item, "done", False)]
        return [node for tweener in self._family() for node in tweener._nodes(target, label)]

    def kill(
        self,
        target: object = None,
        props: str | Sequence[str] | None = None,
        *,
        tag: str | None = None,
    ) -> int:
        """Kill everything (no argument: here and in child Tweeners, which stay, emptied),
        the tweens of ``target``, the animations added with ``tag``, or only ``props`` (a
        str or several) of the tweens of ``target``, or of every target; returns how many
        tweens/follows were killed or trimmed.

        >>> from tweenlib.tween import Tweener
        >>> class Box: x, y = 0.0, 0.0
        >>> box, tweener = Box(), Tweener()
        >>> tw = tweener.to(box, {"x": 1.0, "y": 1.0}, 1.0)
        >>> tweener.kill(box, "y"), tw.props
        (1, ('x',))
        """
        label = check_tag(tag)
        paths = None
        if props is not None:
            names = [props] if isinstance(props, str) else list(props)
            for name in names:
                split_path(name)
            paths = set(names)
        if target is None and paths is None:
            if label is not None:
                tagged = self._tagged(label)
                for item in tagged:
                    item.kill()
                return len(tagged)
            items = list(self._listed.values())  # (pending additions are listed too)
            for item in items:
                item.kill()
            count = len(items)
            for batch in self._batches:
                killed = batch.kill()
                count += killed if isinstance(killed, int) else 1
            return count
        count = 0
        for tweener in self._family():
            for node in tweener._nodes(target, label):
                if paths is None:
                    node.kill()
                    count += 1
                elif paths & set(node.props):
                    if isinstance(node, PropTween):
                        node.drop_props(paths)
                    else:
                        node.kill()
                    count += 1
        return count

    def _nodes(self, target: object, tag: str | None) -> list[Any]:
        """The running nodes of ``target`` (None: of every target) indexed here, of the
        animations with ``tag`` (None: any)."""
        nodes = self._targets.nodes() if target is None else self._targets.of(target)
        live = [node for node in nodes if not node.killed and not node.done]
        if tag is None:
            return live
        return [node for node in live if self._tags.tag_of(_root_of(node)) == tag]

    def _family(self) -> Iterator[TweenFinding]:
        """This Tweener and every Tweener it drives, depth first."""
        yield self
        for child in self._groups():
            yield from child._family()

    def _auto_overwrite(self, tw: PropTween, sink: Sink, key: float) -> None:
        """``overwrite="auto"``: ``tw`` starts; older running tweens of its target stop
        driving the properties it drives (one left with none is killed, its kill callbacks
        at ``key``, the start)."""
        paths = set(tw.props)
        for other in self._targets.of(tw.target):
            if other is not tw and isinstance(other, PropTween):
                other.yield_props(paths, sink, key)

    def _tagged(self, tag: str) -> list[Any]:
        """The live animations, follows and groups with ``tag``, here and in the groups."""
        out = [item for item in self._tags.with_tag(tag) if self._holds(item)]
        for child in self._groups():
            out += child._tagged(tag)
        return out

    def _holds(self, item: Any) -> bool:
        """Whether ``item`` runs here (listed, or a group) and is not killed."""
        if isinstance(item, TweenFinding):  # a group (Tweener is the only TweenFinding)
            return item._driver is self
        listed: Any = self._listed.get(id(item))
        return listed is item and not listed.killed

    def _groups(self) -> list[TweenFinding]:
        return [batch for batch in self._batches if isinstance(batch, TweenFinding)]

    @staticmethod
    def _kill_root(node: Any) -> None:
        """Kill the animation this Tweener drives that ``node`` is (or is nested in)."""
        anim = _root_of(node)
        if not anim.killed:
            anim.kill()


def _root_of(node: Any) -> Any:
    """The animation ``node`` is nested in at the top (``node`` itself if not nested)."""
    while isinstance(node, Animation) and node.parent is not None:
        node = node.parent
    return node
