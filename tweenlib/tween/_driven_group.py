"""A :class:`~tweenlib.tween.Tweener` driven as a group by another (internal: the Tweener
inherits it): its side of the :class:`~tweenlib.typing.Driven` protocol.

``root.add(ui)`` calls ``ui.bind(root)``: from then on ``ui`` refuses its own ``update``
and ``root`` advances it within its own update (``_frame``: ``_render_group``), so the
callbacks of the whole tree fire in one time order. A group has one parent and no cycle;
it is never spent (``killed`` is always False: ``kill()`` empties it and it stays bound).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from tweenlib.tween.animation import check_dt, check_new_driver

__all__ = ["DrivenGroup"]


class DrivenGroup:
    """A Tweener's side of being driven by another (see the module docstring)."""

    if TYPE_CHECKING:  # (set in Tweener.__init__; the frame lives in _frame)
        _driver: object | None

        def _update(self, dt: float) -> None: ...

    @property
    def driver(self) -> object | None:
        """The Tweener this one was added to as a group (None: it runs on its own)."""
        return self._driver

    @property
    def killed(self) -> bool:
        """Always False: a Tweener is never spent; :meth:`kill` empties it (the
        :class:`~tweenlib.typing.Driven` protocol's flag, by which a parent lets go)."""
        return False

    def bind(self, driver: object) -> None:
        """Be driven by ``driver`` (what ``driver.add(self)`` calls): from then on
        :meth:`update` is refused, ``driver`` advances this one. ``ValueError`` for itself,
        a second driver, or a Tweener this one drives (a cycle); nothing changes then."""
        if driver is self:
            raise ValueError(f"a Tweener cannot be added to itself ({self!r})")
        check_new_driver(self, self._driver, driver, "a group has one parent")
        node: object | None = driver
        while isinstance(node, DrivenGroup):  # (Tweener is the only DrivenGroup)
            if node is self:
                raise ValueError(
                    f"{driver!r} is driven by this Tweener: adding this one to it makes a cycle"
                )
            node = node._driver
        self._driver = driver

    def unbind(self, driver: object) -> None:
        """Stop being driven by ``driver`` (a no-op for another one)."""
        if self._driver is driver:
            self._driver = None

    def drive(self, dt: float, driver: object) -> None:
        """Advance by ``dt`` as :meth:`update` does, for the bound ``driver`` only (a parent
        Tweener drives its groups within its own update instead, so that the callbacks of
        the whole tree fire in one time order)."""
        if driver is None or driver is not self._driver:
            raise RuntimeError(f"this Tweener is driven by {self._driver!r}, not {driver!r}")
        self._update(check_dt(dt))
