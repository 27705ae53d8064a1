"""The site's pages: every ```python block runs as written, and every page is in the nav."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
BLOCK = re.compile(r"^```python\n(.*?)^```", re.S | re.M)
PAGES = sorted(p for p in DOCS.rglob("*.md") if "reference" not in p.parts)


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(DOCS)))
def test_page_snippets_run(page: Path) -> None:
    """Each page's ```python blocks execute top to bottom in one namespace (asserts included)."""
    namespace: dict[str, object] = {"__name__": f"docs_{page.stem}"}
    for i, code in enumerate(BLOCK.findall(page.read_text(encoding="utf-8"))):
        exec(compile(code, f"{page.relative_to(ROOT)} block {i}", "exec"), namespace)


def test_every_page_is_in_the_nav() -> None:
    """mkdocs.yml's nav names every Markdown page under docs/ (strict mode warns otherwise)."""
    nav = (ROOT / "mkdocs.yml").read_text(encoding="utf-8")
    missing = [
        str(p.relative_to(DOCS)) for p in DOCS.rglob("*.md") if str(p.relative_to(DOCS)) not in nav
    ]
    assert not missing, f"pages missing from the nav: {missing}"


def test_the_reference_covers_every_public_module() -> None:
    """docs/reference has a ::: directive for each public tweenlib module."""
    text = "".join(p.read_text(encoding="utf-8") for p in (DOCS / "reference").glob("*.md"))
    modules = ["tweenlib", "tweenlib.blend"] + [
        f"tweenlib.{m}"
        for m in (
            "easing",
            "interpolate",
            "curves",
            "paths",
            "tween",
            "motion",
            "batch",
            "follow",
            "pygame_glue",
            "typing",
        )
    ]
    assert [m for m in modules if f"::: {m}\n" not in text] == []


def test_the_reference_lists_inherited_members() -> None:
    """Every class entry lists the members it inherits: the animations' pause, seek, kill,
    ... come from the private mixins `_controls.Controls` and `_loops.Loops`, the curves'
    evaluation from `_Piecewise`, which have no entries of their own. The mkdocstrings
    option is on for the whole site and no reference page turns it off."""
    import inspect

    import tweenlib.curves
    import tweenlib.tween

    config = (ROOT / "mkdocs.yml").read_text(encoding="utf-8")
    assert re.search(r"^ {12}inherited_members: true$", config, re.M)
    pages = "".join(p.read_text(encoding="utf-8") for p in (DOCS / "reference").glob("*.md"))
    assert "inherited_members: false" not in pages
    # what the option is for: these members are defined on private bases only
    for cls, name in ((tweenlib.tween.Tween, "pause"), (tweenlib.curves.CatmullRom, "length")):
        owner = next(k for k in inspect.getmro(cls) if name in vars(k))
        assert owner.__name__.startswith("_") or ("._" in owner.__module__), (cls, owner)
