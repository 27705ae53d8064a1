"""Test helpers shared by the test modules: checks that a scalar path stays out of numpy."""

from __future__ import annotations

import importlib
import os
import sys
from collections.abc import Callable, Iterable
from types import FrameType
from typing import Any

import numpy as np
import pytest


def numpy_calls(fn: Callable[[], object]) -> list[str]:
    """Names of the numpy functions (Python-level, or C functions of numpy) ``fn`` calls.

    Watched with :func:`sys.setprofile`, so a call from any module counts.
    """
    seen: list[str] = []

    def profile(frame: FrameType, event: str, arg: object) -> None:
        if event == "call" and f"{os.sep}numpy{os.sep}" in frame.f_code.co_filename:
            seen.append(frame.f_code.co_name)
        elif event == "c_call" and str(getattr(arg, "__module__", "")).startswith("numpy"):
            seen.append(str(getattr(arg, "__name__", arg)))

    sys.setprofile(profile)
    try:
        fn()
    finally:
        sys.setprofile(None)
    return seen


class NoNumpy:
    """Stands in for ``np`` in a module under test: any use fails the test, except type
    names (for ``isinstance``) when ``types`` is true."""

    def __init__(self, types: bool = False) -> None:
        self._types = types

    def __getattr__(self, name: str) -> Any:
        if self._types and isinstance(getattr(np, name, None), type):
            return getattr(np, name)
        raise AssertionError(f"the scalar path touched numpy ({name})")


def remove_numpy(
    monkeypatch: pytest.MonkeyPatch, modules: Iterable[str], *, types: bool = False
) -> None:
    """Replace ``np`` in each of ``modules`` by a :class:`NoNumpy` (undone after the test)."""
    for name in modules:
        monkeypatch.setattr(importlib.import_module(name), "np", NoNumpy(types))


def bounce_out(t: float) -> float:
    """Penner's bounce-out, written from his formula (the oracle DOTween's and Godot's
    bounce tests share: both ship this very curve)."""
    if t < 1 / 2.75:
        return 7.5625 * t * t
    if t < 2 / 2.75:
        t -= 1.5 / 2.75
        return 7.5625 * t * t + 0.75
    if t < 2.5 / 2.75:
        t -= 2.25 / 2.75
        return 7.5625 * t * t + 0.9375
    t -= 2.625 / 2.75
    return 7.5625 * t * t + 0.984375
