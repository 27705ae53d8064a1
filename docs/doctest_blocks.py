"""A griffe extension: tweenlib's plain-text docstrings rendered as Markdown for the site.

The docstrings are written for ``help()`` and doctest, in reST habits: ``>>>`` examples,
``:class:`Name``` roles and ``::`` literal blocks. Markdown would read a ``>>>`` line as a
nested quotation, so each doctest run (from its first ``>>>`` to the next blank line)
becomes a fenced ``pycon`` block, a role becomes a code span of its name (``~`` keeps the
last dotted part, as Sphinx does), and ``::`` before an indented block becomes ``:``.
mkdocs.yml loads it (mkdocstrings ``extensions:``); the docstrings themselves are unchanged.
"""

from __future__ import annotations

import re
from typing import Any

import griffe

ROLE = re.compile(r":(?:mod|class|func|meth|attr|data|obj|exc|const):`(~?)([^`]+)`")


def role_to_code(match: re.Match[str]) -> str:
    """``:class:`~a.b.C``` -> ```C```; ``:mod:`a.b``` -> ```a.b```."""
    tilde, target = match.groups()
    name = target.rsplit(".", 1)[-1] if tilde else target.lstrip(".")
    return f"`{name}`"


def fence_doctests(text: str) -> str:
    """Wrap each run of doctest lines (``>>>`` to the next blank line) in a pycon fence."""
    out: list[str] = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.lstrip().startswith(">>>"):
            indent = line[: len(line) - len(line.lstrip())]
            block = []
            while i < len(lines) and lines[i].strip():
                block.append(lines[i][len(indent) :] if lines[i].startswith(indent) else lines[i])
                i += 1
            if out and out[-1].strip():
                out.append("")
            out += [f"{indent}```pycon", *(indent + b for b in block), f"{indent}```", ""]
            continue
        out.append(line)
        i += 1
    return "\n".join(out)


def markdown_of(text: str) -> str:
    """A tweenlib docstring as Markdown (see the module docstring)."""
    text = ROLE.sub(role_to_code, text)
    text = re.sub(r"^(\s*)::\s*$", "", text, flags=re.M)  # a line that is only "::"
    text = re.sub(r"(\S)::\s*$", r"\1:", text, flags=re.M)
    return fence_doctests(text)


class DoctestBlocks(griffe.Extension):
    """Rewrite every object's docstring with :func:`markdown_of` as griffe loads it."""

    def on_instance(self, *, obj: griffe.Object, **kwargs: Any) -> None:
        """Called once per module, class, function and attribute."""
        if obj.docstring is not None:
            obj.docstring.value = markdown_of(obj.docstring.value)
