"""Hypothesis strategies shared by the test modules."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from hypothesis import strategies as st

from tweenlib.tween import Animation, Call, Parallel, Sequence, Timeline, Tween, Wait

#: A knob value on the closed unit interval.
unit = st.floats(min_value=0.0, max_value=1.0, allow_nan=False)

#: Moderate finite floats: large enough to be interesting, small enough that sums stay exact-ish.
#: No subnormals: no game coordinate is one, and halving one loses bits, so exact identities
#: such as ``(1 - c)·(P[N+1] − P[N−1]) / 2`` computed in two orders stop holding there.
coord = st.floats(
    min_value=-1e6, max_value=1e6, allow_nan=False, allow_infinity=False, allow_subnormal=False
)


def points(
    dim: int, min_size: int = 2, max_size: int = 12
) -> st.SearchStrategy[list[tuple[float, ...]]]:
    """Lists of ``dim``-dimensional points."""
    return st.lists(st.tuples(*[coord] * dim), min_size=min_size, max_size=max_size)


@dataclass(frozen=True)
class FarPoints:
    """Points placed far from the origin: ``absolute`` (what a curve is built from, rounded
    to its ulps there), ``shifted = absolute − offset`` (exact: Sterbenz), ``size`` (the
    spread the points were drawn at) and ``offset``. An oracle evaluated on ``shifted``
    works near the origin, so its derivatives carry rounding relative to ``size`` only."""

    absolute: Any
    shifted: Any
    size: float
    offset: float

    def position_tol(self, rtol: float = 1e-12) -> float:
        """Allowed position error: ``rtol × size`` plus the ulps of the absolute coordinates."""
        return rtol * self.size + 4.0 * float(np.spacing(abs(self.offset) + 2.0 * self.size))


@st.composite
def far_points(draw: Any, n: int, dim: int = 2) -> FarPoints:
    """``n`` points of spread 1e-6..1e6 at an offset of 0 or 1e7..1e9 (either sign)."""
    size = 10.0 ** draw(st.floats(-6.0, 6.0))
    offset = draw(
        st.one_of(st.just(0.0), st.sampled_from([1e9, -1e9]), st.floats(1e7, 1e9))
    ) * draw(st.sampled_from([1.0, -1.0]))
    shape = st.tuples(*[st.floats(-1.0, 1.0, allow_subnormal=False)] * dim)
    rel = np.array(draw(st.lists(shape, min_size=n, max_size=n)), dtype=np.float64) * size
    absolute = rel + offset
    return FarPoints(absolute, absolute - offset, size, offset)  # |rel| <= |offset| / 2


#: A callback log: ``(event, name)`` in firing order.
Log = list[tuple[str, str]]


def build_tree(spec: Any, log: Log, leaves: list[Tween] | None = None) -> Animation:
    """A fresh animation for a random tree ``spec`` whose callbacks append ``(event, name)``
    to ``log`` (names ``#0``, ``#1``... in build order); its value tweens go to ``leaves``.

    Leaves: ``("tween", duration, delay, repeat, yoyo)``, ``("snap", delay)`` (a zero-length
    tween), ``("wait", seconds)``, ``("call",)``. Nodes: ``(kind, children, delay, repeat,
    yoyo, ats)`` with kind ``"seq"``, ``"par"`` or ``"tl"`` (a timeline placing its even
    children at ``ats`` and the others 0.125 s after the previous start)."""
    names: list[str] = []

    def make(spec: Any) -> Animation:
        name = f"#{len(names)}"
        names.append(name)

        def cb(event: str) -> Any:
            return lambda: log.append((event, name))

        kinds = {"on_start": cb("start"), "on_repeat": cb("repeat"), "on_complete": cb("complete")}
        kind = spec[0]
        if kind == "tween":
            _, dur, delay, rep, yoyo = spec
            tw = Tween(0.0, 1.0, dur, "in_out_cubic", delay=delay, repeat=rep, yoyo=yoyo, **kinds)
            if leaves is not None:
                leaves.append(tw)
            return tw
        if kind == "snap":
            return Tween(0.0, 1.0, 0.0, delay=spec[1], **kinds)
        if kind == "wait":
            return Wait(spec[1])
        if kind == "call":
            return Call(cb("call"))
        kind, kids_spec, delay, rep, yoyo, ats = spec
        kids = [make(k) for k in kids_spec]
        if kind == "seq":
            return Sequence(*kids, delay=delay, repeat=rep, yoyo=yoyo, **kinds)
        if kind == "par":
            return Parallel(*kids, delay=delay, repeat=rep, yoyo=yoyo, **kinds)
        tl = Timeline(delay=delay, repeat=rep, yoyo=yoyo, **kinds)
        for i, kid in enumerate(kids):
            tl.add(kid, at=ats[i] if i % 2 == 0 else "<+=0.125")
        return tl

    return make(spec)
