"""Timing and reporting shared by every benchmark module.

Timings are medians of repeats of the CPU time this process spends (``time.process_time``):
on a shared machine the wall clock also counts the slices other programs get, which made
single-threaded timings swing by 2-3x under load; each table compares ours against peers
measured in the same run, so the ratios mean more than the absolute numbers.
"""

from __future__ import annotations

import os
import platform
import re
import statistics
import time
from collections.abc import Callable, Sequence
from pathlib import Path

README = Path(__file__).with_name("README.md")


#: The clock of every timing: CPU seconds of this process (see the module docstring).
clock = time.process_time


def per_call(fn: Callable[[], object], *, repeats: int = 7, min_time: float = 0.05) -> float:
    """Median CPU seconds per call of ``fn`` over ``repeats`` batches of auto-sized length."""
    number = 1
    while True:  # grow the batch until one batch takes at least min_time
        start = clock()
        for _ in range(number):
            fn()
        if clock() - start >= min_time:
            break
        number *= 2
    samples = []
    for _ in range(repeats):
        start = clock()
        for _ in range(number):
            fn()
        samples.append((clock() - start) / number)
    return statistics.median(samples)


def interleaved(*fns: Callable[[], object], rounds: int = 3) -> list[float]:
    """Seconds per call of each ``fn``: the least, over ``rounds`` interleaved rounds, of
    the median of 5 repeats (the machine is shared: interleaving exposes every fn to the
    same load, so their ratios hold)."""
    best = [float("inf")] * len(fns)
    for _ in range(rounds):
        for i, fn in enumerate(fns):
            best[i] = min(best[i], per_call(fn, repeats=5))
    return best


def ns(seconds: float) -> str:
    """A duration in nanoseconds, three significant figures."""
    return f"{seconds * 1e9:.3g}"


def us(seconds: float) -> str:
    """A duration in microseconds, three significant figures."""
    return f"{seconds * 1e6:.3g}"


def ratio(ours: float, theirs: float) -> str:
    """ours / theirs, two decimals (below 1 means we are faster)."""
    return f"{ours / theirs:.3g}"


def table(header: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    """A Markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def machine() -> str:
    """One line naming the machine and the versions that matter for the numbers."""
    import numpy

    parts = [
        f"Python {platform.python_version()}",
        f"numpy {numpy.__version__}",
        f"{platform.machine()} {_cpu_model()} ({os.cpu_count()} cores)",
        f"load average {os.getloadavg()[0]:.1f}",
    ]
    for mod in ("pytweening", "splines", "scipy", "pygame"):
        try:
            m = __import__(mod)
            parts.append(f"{mod} {getattr(m, '__version__', getattr(m, 'version', '?'))}")
        except ImportError:
            parts.append(f"{mod} not installed")
    return ", ".join(str(p) for p in parts)


def _cpu_model() -> str:
    """The processor's model name (Linux), or what platform reports."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def write_section(name: str, body: str) -> None:
    """Replace the text between ``<!-- bench:NAME -->`` and ``<!-- /bench:NAME -->``.

    A section that is not in the README yet is appended at the end.
    """
    text = README.read_text() if README.exists() else "# Benchmarks\n"
    block = f"<!-- bench:{name} -->\n{body.strip()}\n<!-- /bench:{name} -->"
    pattern = re.compile(
        rf"<!-- bench:{re.escape(name)} -->.*?<!-- /bench:{re.escape(name)} -->", re.S
    )
    text = (
        pattern.sub(lambda _m: block, text)
        if pattern.search(text)
        else text.rstrip() + "\n\n" + block + "\n"
    )
    README.write_text(text)
