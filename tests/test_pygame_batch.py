"""pygame batch glue: write-back of (N, 2) arrays into rects, the rotation cache, and the
fblits / blits draw paths drawing the same pixels as one blit per sprite."""

from __future__ import annotations

import math

import numpy as np
import pygame
import pytest

from tweenlib.pygame_glue.batch import RotationCache, draw_batch, write_centers

HAS_FRECT = hasattr(pygame, "FRect")
needs_frect = pytest.mark.skipif(not HAS_FRECT, reason="FRect is pygame-ce only")


class Dummy(pygame.sprite.Sprite):
    def __init__(self) -> None:
        super().__init__()
        self.image = pygame.Surface((4, 6))
        self.rect = self.image.get_rect()


def _arrow(size: tuple[int, int] = (14, 8)) -> pygame.Surface:
    """An asymmetric image with alpha, so rotations and overlaps are visible."""
    img = pygame.Surface(size, pygame.SRCALPHA)
    img.fill((0, 0, 0, 0))
    pygame.draw.polygon(
        img, (250, 180, 40, 255), [(0, 0), (size[0] - 1, size[1] // 2), (0, size[1] - 1)]
    )
    img.fill((40, 200, 250, 128), pygame.Rect(0, 0, 3, 3))
    return img


# -- write-back --------------------------------------------------------------------------------


def test_rects_get_rounded_half_up_centres():
    """Integer rects: ⌊x + ½⌋ on both axes, negatives included."""
    pos = np.array([[12.5, 7.49], [-0.5, -1.5], [3.499999, 2.5000001], [-2.6, 100.0]])
    rects = [pygame.Rect(0, 0, 10, 10) for _ in pos]
    write_centers(rects, pos)
    assert [r.center for r in rects] == [(13, 7), (0, -1), (3, 3), (-3, 100)]
    assert all(r.size == (10, 10) for r in rects)


@needs_frect
def test_frects_get_the_floats_and_mixed_lists_work():
    """FRects get the floats (to float32: an FRect stores x, w in float32 and computes the
    centre from them); a mixed list writes each its own kind."""
    pos = np.array([[12.25, -7.125], [0.1, 0.2]])
    frects = [pygame.FRect(0, 0, 3, 5) for _ in pos]
    write_centers(frects, pos)
    got = np.array([tuple(r.center) for r in frects])
    assert got[0].tolist() == [12.25, -7.125] and np.abs(got - pos).max() <= 1e-6
    mixed = [pygame.Rect(0, 0, 4, 4), pygame.FRect(0, 0, 4, 4)]
    write_centers(mixed, pos)
    assert mixed[0].center == (12, -7) and np.abs(np.array(mixed[1].center) - pos[1]).max() <= 1e-6


def test_sprites_by_attribute_and_other_anchors():
    """attr="rect" writes each sprite's rect; anchor picks the rect point written."""
    sprites = [Dummy() for _ in range(3)]
    pos = np.array([[10.0, 20.0], [1.4, 1.6], [-5.0, 0.0]])
    write_centers(sprites, pos, attr="rect")
    assert [s.rect.center for s in sprites] == [(10, 20), (1, 2), (-5, 0)]
    write_centers(sprites, pos, attr="rect", anchor="topleft")
    assert [s.rect.topleft for s in sprites] == [(10, 20), (1, 2), (-5, 0)]


def test_bad_positions_write_nothing():
    """Bad shapes, NaN rows, length mismatches and anchors raise before any write."""
    rects = [pygame.Rect(1, 1, 2, 2) for _ in range(3)]
    before = [tuple(r) for r in rects]
    with pytest.raises(ValueError, match=r"positions row 2 must be finite, got \(nan, 1\.0\)"):
        write_centers(rects, [[0.0, 0.0], [1.0, 1.0], [math.nan, 1.0]])
    with pytest.raises(ValueError, match=r"shape \(N, 2\), got \(3, 3\)"):
        write_centers(rects, np.zeros((3, 3)))
    with pytest.raises(ValueError, match=r"positions has 2 rows for 3 targets"):
        write_centers(rects, np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"anchor must be one of .* did you mean \['center'"):
        write_centers(rects, np.zeros((3, 2)), anchor="centre")
    with pytest.raises(ValueError, match=r"positions row 1 is out of an integer Rect's range"):
        write_centers(rects, [[0.0, 0.0], [3e9, 0.0], [0.0, 0.0]])
    with pytest.raises(TypeError, match=r"positions must be an \(N, 2\) array of numbers"):
        write_centers(rects, [["a", "b"]] * 3)
    assert [tuple(r) for r in rects] == before
    with pytest.raises(TypeError, match=r"targets must be Rect or FRect, got str at \[1\]"):
        write_centers([pygame.Rect(0, 0, 1, 1), "x"], np.zeros((2, 2)))
    with pytest.raises(AttributeError, match=r"targets\[1\] \(int\) has no attribute 'rect'"):
        write_centers([Dummy(), 3], np.zeros((2, 2)), attr="rect")


# -- rotation cache ----------------------------------------------------------------------------


def test_rotation_cache_buckets_and_images():
    """Bucket k holds rotate(image, k·step); angles go to the nearest bucket, mod 360."""
    img = _arrow()
    cache = RotationCache(img, buckets=72)
    assert cache.step == 5.0 and len(cache.images) == 72 and cache.images[0] is img
    for k in (1, 17, 36, 71):
        want = pygame.transform.rotate(img, 5.0 * k)
        got = cache.images[k]
        assert got.get_size() == want.get_size()
        assert pygame.image.tobytes(got, "RGBA") == pygame.image.tobytes(want, "RGBA")
        assert cache.half[k].tolist() == [want.get_width() / 2, want.get_height() / 2]
    angles = np.array([0.0, 2.49, 2.5, 7.4, -2.6, 357.6, 720.0, -180.0])
    assert cache.index(angles).tolist() == [0, 0, 1, 1, 71, 0, 0, 36]
    smooth = RotationCache(img, buckets=8, smooth=True)
    want = pygame.transform.rotozoom(img, 45.0, 1.0)
    assert pygame.image.tobytes(smooth.images[1], "RGBA") == pygame.image.tobytes(want, "RGBA")
    with pytest.raises(ValueError, match=r"buckets must be an integer >= 1, got 0"):
        RotationCache(img, buckets=0)
    with pytest.raises(TypeError, match=r"image must be a pygame.Surface, got str"):
        RotationCache("ship.png")  # type: ignore[arg-type]


# -- drawing -----------------------------------------------------------------------------------


def _one_by_one(surface: pygame.Surface, images: list[pygame.Surface], pos: np.ndarray) -> None:
    """The reference: one blit per sprite, top-left ⌊centre − size/2 + ½⌋ in Python."""
    for img, (x, y) in zip(images, pos.tolist(), strict=True):
        w, h = img.get_size()
        surface.blit(img, (math.floor(x - w / 2 + 0.5), math.floor(y - h / 2 + 0.5)))


def _blank() -> pygame.Surface:
    s = pygame.Surface((160, 120), pygame.SRCALPHA)
    s.fill((10, 20, 30, 255))
    return s


def _pixels(s: pygame.Surface) -> bytes:
    return pygame.image.tobytes(s, "RGBA")


@pytest.mark.parametrize("use_fblits", [True, False])
def test_draw_equals_one_blit_per_sprite(use_fblits: bool):
    """fblits and the blits fallback draw what one blit per sprite draws, overlaps and all."""
    if use_fblits and not hasattr(pygame.Surface, "fblits"):
        pytest.skip("fblits is pygame-ce only")
    rng = np.random.default_rng(4)
    pos = rng.uniform(-10.0, 170.0, (300, 2))
    img = _arrow()
    a, b = _blank(), _blank()
    assert draw_batch(a, img, pos, use_fblits=use_fblits) == 300
    _one_by_one(b, [img] * 300, pos)
    assert _pixels(a) == _pixels(b)
    angles = rng.uniform(-720.0, 720.0, 300)
    cache = RotationCache(img, buckets=36)
    a, b = _blank(), _blank()
    draw_batch(a, cache, pos, angles, use_fblits=use_fblits)
    _one_by_one(b, [cache.images[k] for k in cache.index(angles).tolist()], pos)
    assert _pixels(a) == _pixels(b)


def test_fblits_and_blits_agree_with_flags():
    """Both paths pass special_flags through (additive blending here)."""
    if not hasattr(pygame.Surface, "fblits"):
        pytest.skip("fblits is pygame-ce only")
    pos = np.array([[20.0, 20.0], [24.0, 22.0], [140.5, 99.5]])
    cache = RotationCache(_arrow(), buckets=8)
    angles = np.array([0.0, 44.0, 200.0])
    a, b = _blank(), _blank()
    draw_batch(a, cache, pos, angles, special_flags=pygame.BLEND_RGB_ADD, use_fblits=True)
    draw_batch(b, cache, pos, angles, special_flags=pygame.BLEND_RGB_ADD, use_fblits=False)
    assert _pixels(a) == _pixels(b) != _pixels(_blank())


def test_premultiplied_cache_draws_with_the_premultiplied_blend():
    """A premultiplied cache holds premul_alpha() copies and blits them premultiplied, on
    both paths (fblits where pygame has it), within one colour level of straight alpha
    blending."""
    if not hasattr(pygame.Surface, "premul_alpha"):
        pytest.skip("Surface.premul_alpha needs pygame-ce or pygame >= 2.1.4")
    img = _arrow()
    cache = RotationCache(img, buckets=8, premultiplied=True)
    plain = RotationCache(img, buckets=8)
    want = pygame.transform.rotate(img, 45.0).premul_alpha()
    assert cache.premultiplied and _pixels(cache.images[1]) == _pixels(want)
    pos = np.array([[20.0, 20.0], [26.0, 21.0], [90.0, 60.0]])
    angles = np.array([0.0, 45.0, 180.0])
    a, b, c = _blank(), _blank(), _blank()
    draw_batch(a, cache, pos, angles, use_fblits=False)
    if hasattr(pygame.Surface, "fblits"):  # pygame-ce only: there both paths draw the same
        draw_batch(b, cache, pos, angles, use_fblits=True)
        assert _pixels(a) == _pixels(b)
    draw_batch(c, plain, pos, angles)
    diff = np.abs(
        np.frombuffer(_pixels(a), np.uint8).astype(int) - np.frombuffer(_pixels(c), np.uint8)
    )
    assert diff.max() <= 1 and _pixels(a) != _pixels(_blank())


def test_draw_bad_input():
    """Angles need a cache and one per row; positions are checked; nothing is drawn."""
    screen = _blank()
    before = _pixels(screen)
    img = _arrow()
    with pytest.raises(TypeError, match=r"angles need a RotationCache"):
        draw_batch(screen, img, np.zeros((2, 2)), np.zeros(2))
    with pytest.raises(ValueError, match=r"angles must have shape \(2,\) like the positions"):
        draw_batch(screen, RotationCache(img, 4), np.zeros((2, 2)), np.zeros(3))
    with pytest.raises(ValueError, match=r"angles row 1 must be finite, got inf"):
        draw_batch(screen, RotationCache(img, 4), np.zeros((2, 2)), [0.0, math.inf])
    with pytest.raises(ValueError, match=r"positions row 0 must be finite"):
        draw_batch(screen, img, [[math.nan, 0.0]])
    with pytest.raises(ValueError, match=r"positions must have shape \(N, 2\)"):
        draw_batch(screen, img, np.zeros(4))
    with pytest.raises(TypeError, match=r"image must be a Surface or RotationCache, got str"):
        draw_batch(screen, "coin", np.zeros((1, 2)))  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"surface must be a pygame.Surface, got list"):
        draw_batch([], img, np.zeros((1, 2)))  # type: ignore[arg-type]
    assert _pixels(screen) == before
    assert draw_batch(screen, img, np.zeros((0, 2))) == 0 and _pixels(screen) == before


# -- the swarm scene ---------------------------------------------------------------------------


def test_swarm_scene_runs_headless_and_animates(tmp_path):
    """python -m examples.swarm --count 200 runs headless, draws and moves the sprites."""
    from examples import swarm

    shots = []
    for frames in (2, 6):
        path = tmp_path / f"swarm{frames}.png"
        argv = ["--count", "200", "--headless", "--frames", str(frames), "--dt", "0.05"]
        assert swarm.main([*argv, "--screenshot", str(path)]) == 0
        shots.append(_pixels(pygame.image.load(str(path))))
    assert shots[0] != shots[1]


def test_swarm_rows_and_keys():
    """The scene holds count sprites split over the batches; + and - add and remove 1,000."""
    from examples import swarm
    from examples._scene import open_display

    screen = open_display(True)
    try:
        scene = swarm.scene_with(200)()
        assert len(scene.followers) + len(scene.tweens) == 200
        assert scene.followers.path_index.tolist().count(0) == 90  # 45% ships on the track
        key = pygame.event.Event(pygame.KEYDOWN, key=pygame.K_PLUS)
        scene.event(key)
        assert len(scene.followers) == 140 + swarm.STEP
        scene.update(0.1)
        scene.draw(screen)
        scene.event(pygame.event.Event(pygame.KEYDOWN, key=pygame.K_MINUS))
        assert len(scene.followers) == 140
        assert "200 sprites" in scene.timing() and "update" in scene.timing()
    finally:
        pygame.display.quit()
    with pytest.raises(SystemExit):
        swarm.main(["--count", "0", "--headless"])
