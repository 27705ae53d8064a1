"""Moving pictures of the scenes: each scene run headless and saved as an animated image.

``python -m examples --record DIR`` uses this. Frames are drawn off screen at a fixed
``dt``, shrunk to half size (480×300) and written with Pillow, which is only needed here
(the ``docs`` extra), never by tweenlib or the interactive gallery. GIF by default (every
browser and README renderer shows it), or animated WebP (true colour, lossy).

A GIF gets one 255-colour palette for the whole recording, taken from its first, middle and
last frames, and no dithering: quantising each frame on its own is ten times slower, and
dither noise defeats the compression of the unchanged parts between frames (Pillow stores
only the box that changed, and merges identical consecutive frames into a longer one).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

import pygame

from examples._scene import SIZE, Scene

if TYPE_CHECKING:
    from PIL.Image import Image

#: Size of the recorded frames: half the window, enough to read the labels.
RECORD_SIZE = (SIZE[0] // 2, SIZE[1] // 2)
#: ``(frames, dt)`` of a recording: four seconds at 15 frames a second, played back in real time.
RECORD_FRAMES, RECORD_DT = 60, 1 / 15
FORMATS = ("gif", "webp")


def frames_of(
    scene: Scene, frames: int, dt: float, size: tuple[int, int] = RECORD_SIZE
) -> Iterator[pygame.Surface]:
    """Draw ``scene`` after each of ``frames`` updates of ``dt`` seconds, shrunk to ``size``."""
    canvas = pygame.Surface(SIZE)
    for _ in range(frames):
        scene.update(dt)
        scene.draw(canvas)
        yield pygame.transform.smoothscale(canvas, size)


def to_pillow(surface: pygame.Surface) -> Image:
    """A pygame surface as an RGB Pillow image."""
    from PIL import Image

    return Image.frombytes("RGB", surface.get_size(), pygame.image.tobytes(surface, "RGB"))


def record(
    scene: Scene, path: Path, frames: int, dt: float, size: tuple[int, int] = RECORD_SIZE
) -> Path:
    """Write ``frames`` frames of ``scene`` (``dt`` apart, ``size`` pixels) to ``path``
    (``.gif`` or ``.webp``).

    The playback rate is real time: each frame is shown ``dt`` seconds (GIF rounds to 10 ms).
    """
    kind = path.suffix.lstrip(".").lower()
    if kind not in FORMATS:
        raise ValueError(f"path must end in .gif or .webp, got {str(path)!r}")
    if frames < 1:
        raise ValueError(f"frames must be >= 1, got {frames}")
    if len(size) != 2 or not all(isinstance(n, int) and n >= 1 for n in size):
        raise ValueError(f"size must be two positive ints (width, height), got {size!r}")
    images = [to_pillow(s) for s in frames_of(scene, frames, dt, size)]
    path.parent.mkdir(parents=True, exist_ok=True)
    duration = max(20, round(dt * 1000))
    if kind == "gif":
        from PIL.Image import Dither

        palette = palette_of(images)
        paletted = [im.quantize(palette=palette, dither=Dither.NONE) for im in images]
        paletted[0].save(
            path, save_all=True, append_images=paletted[1:], duration=duration, loop=0
        )
    else:
        images[0].save(
            path,
            save_all=True,
            append_images=images[1:],
            duration=duration,
            loop=0,
            quality=70,
            method=0,
        )
    return path


def palette_of(images: list[Image]) -> Image:
    """One 255-colour palette image for all of ``images`` (from the first, middle and last)."""
    from PIL import Image

    picks = [images[0], images[len(images) // 2], images[-1]]
    width, height = picks[0].size
    sheet = Image.new("RGB", (width, height * len(picks)))
    for k, im in enumerate(picks):
        sheet.paste(im, (0, height * k))
    return sheet.quantize(colors=255, method=Image.Quantize.FASTOCTREE)
