"""Build the documentation site: ``python -m docs.build`` from the repository root.

One command, three steps, no network:

1. the figures, drawn by tweenlib itself (``docs/figures.py``) into ``docs/figures/``;
2. the gallery's moving pictures, ``python -m examples --record docs/gallery`` (one GIF per
   scene, headless);
3. ``mkdocs build --strict`` into ``site/`` (open ``site/index.html``): any warning, broken
   link or missing page fails the build.

``docs/figures/``, ``docs/gallery/`` and ``site/`` are generated and git-ignored.
``--no-record`` reuses the GIFs already in ``docs/gallery/`` (quicker while writing pages).
Needs the ``docs`` and ``pygame`` extras: ``pip install -e ".[docs,pygame]"``.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GALLERY = ROOT / "docs" / "gallery"


def run(step: str, command: list[str], env: dict[str, str]) -> None:
    """Run one step from the repository root; a failure stops the build with its status."""
    start = time.perf_counter()
    print(f"== {step}", flush=True)
    done = subprocess.run(command, cwd=ROOT, env=env, check=False)
    if done.returncode != 0:
        raise SystemExit(f"docs build: {step} failed (exit status {done.returncode})")
    print(f"   {step}: {time.perf_counter() - start:.1f} s", flush=True)


def main(argv: Sequence[str] | None = None) -> int:
    """Figures, recordings, then the strict mkdocs build."""
    parser = argparse.ArgumentParser(description="build the tweenlib documentation site")
    parser.add_argument("--no-record", action="store_true", help="keep docs/gallery as it is")
    args = parser.parse_args(argv)
    env = dict(os.environ, SDL_VIDEODRIVER="dummy", SDL_AUDIODRIVER="dummy")
    env.update(PYGAME_HIDE_SUPPORT_PROMPT="1", NO_MKDOCS_2_WARNING="1")
    # This checkout's tweenlib and examples, whatever else is installed.
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    run("figures", [sys.executable, "-m", "docs.figures"], env)
    if not args.no_record:
        run("gallery", [sys.executable, "-m", "examples", "--record", str(GALLERY)], env)
    run("mkdocs", [sys.executable, "-m", "mkdocs", "build", "--strict"], env)
    print(f"site: {ROOT / 'site' / 'index.html'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
