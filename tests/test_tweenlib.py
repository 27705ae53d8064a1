"""The package's top level: its public names, what dir() shows, and its one version."""

from __future__ import annotations

import importlib.metadata
import re
import sys
from pathlib import Path

import pytest

import tweenlib

if sys.version_info >= (3, 11):
    import tomllib
else:  # pytest brings tomli on 3.10
    import tomli as tomllib

ROOT = Path(__file__).resolve().parent.parent


def test_dir_lists_only_the_public_api() -> None:
    """dir(tweenlib) is __all__, sorted: no `annotations` or other names the imports bind."""
    assert dir(tweenlib) == sorted(tweenlib.__all__)
    assert "annotations" not in dir(tweenlib)
    assert len(set(tweenlib.__all__)) == len(tweenlib.__all__)


def test_every_public_name_exists() -> None:
    """Each name in __all__ is an attribute of the package (`from tweenlib import *` works)."""
    missing = [name for name in tweenlib.__all__ if not hasattr(tweenlib, name)]
    assert missing == []


def test_version_has_one_source() -> None:
    """pyproject.toml reads the version from tweenlib.__version__, and the installed
    metadata agrees; it is a plain release number (PEP 440)."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert "version" not in project["project"]
    assert project["project"]["dynamic"] == ["version"]
    dynamic = project["tool"]["setuptools"]["dynamic"]["version"]
    assert dynamic == {"attr": "tweenlib.__version__"}
    assert re.fullmatch(r"\d+\.\d+\.\d+((a|b|rc)\d+)?(\.dev\d+)?", tweenlib.__version__)
    try:
        installed = importlib.metadata.version("tweenlib")
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("tweenlib is imported from a source tree that is not installed")
    assert installed == tweenlib.__version__
