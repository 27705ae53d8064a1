"""Per-type interpolators: numbers, sequences, vectors, colours, angles and rotations.

``interpolate(a, b, t)`` picks the function for ``type(a)`` from a registry
(:mod:`~tweenlib.interpolate.registry`); a tween resolves it once with
``interpolator_for(start_value)``, or prepares both ends once with :func:`prepare`
(:mod:`~tweenlib.interpolate.prepared`: ``at(t)`` and flat float columns). The specialised
blends are public too: :func:`lerp_color` (HSV, sRGB, linear-light, OKLab, OKLCh; CSS
Color 4 rules), :func:`lerp_angle` / :func:`shortest_angle`, and :func:`slerp` /
:func:`nlerp` for unit quaternions.

This package never imports pygame; :mod:`tweenlib.pygame_glue` registers the pygame types
when the program has imported pygame.

>>> from tweenlib.interpolate import interpolate, lerp_color
>>> interpolate((0.0, 0.0), (4.0, 8.0), 0.5)
(2.0, 4.0)
>>> lerp_color("#ff0000", "#0000ff", 0.5)
'#ff00ff'
"""

from __future__ import annotations

from tweenlib.interpolate.angle import lerp_angle, shortest_angle
from tweenlib.interpolate.color import (
    HUE_METHODS,
    SPACES,
    from_space,
    lerp_color,
    lerp_color_array,
    parse_color,
    to_hex,
    to_space,
)
from tweenlib.interpolate.prepared import (
    BuildsRows,
    Components,
    Preparable,
    Prepared,
    RowsBuilder,
    prepare,
    prepare_color,
    with_prepare,
)
from tweenlib.interpolate.registry import (
    interpolate,
    interpolator_for,
    register_interpolator,
    registered_types,
    unregister_interpolator,
)
from tweenlib.interpolate.rotation import nlerp, slerp
from tweenlib.typing import Interpolator

__all__ = [
    "HUE_METHODS",
    "SPACES",
    "BuildsRows",
    "Components",
    "Interpolator",
    "Preparable",
    "Prepared",
    "RowsBuilder",
    "from_space",
    "interpolate",
    "interpolator_for",
    "lerp_angle",
    "lerp_color",
    "lerp_color_array",
    "nlerp",
    "parse_color",
    "prepare",
    "prepare_color",
    "register_interpolator",
    "registered_types",
    "shortest_angle",
    "slerp",
    "to_hex",
    "to_space",
    "unregister_interpolator",
    "with_prepare",
]
