"""CSS syntax of easing strings (internal): whitespace, case, numbers and argument lists.

CSS Syntax Level 3 (W3C, https://www.w3.org/TR/css-syntax-3/) fixes what :func:`get` reads:

* whitespace is only space, tab, line feed, carriage return and form feed (§ 4.2), so
  ``str.strip()``, which also strips U+00A0 and U+3000, is not used;
* keywords and function names match ASCII case-insensitively (§ 2.1): only A–Z fold, so
  the Kelvin sign "K" (U+212A), which ``str.lower()`` folds to "k", does not make ``"bac\\u212a"``
  a ``back``;
* a number is ``[+-]? (digits | digits? "." digits) ([eE] [+-]? digits)?`` with ASCII
  digits only (§ 4.3.12): ``.5``, ``+1``, ``1e-1`` are numbers; ``1.``, ``1_0``, ``١``
  (ARABIC-INDIC DIGIT ONE), ``inf`` and ``nan`` are not, although ``float()`` accepts them;
  an integer is a number with neither a ``.`` nor an exponent (``+4`` yes, ``4.0`` no).
"""

from __future__ import annotations

import math
import re

__all__ = [
    "CSS_SPACE",
    "ascii_lower",
    "css_integer",
    "css_number",
    "function_call",
    "split_args",
    "strip_css",
]

#: The CSS whitespace characters (CSS Syntax 3, § 4.2).
CSS_SPACE = " \t\n\r\f"

_NUMBER = re.compile(r"[+-]?(?:[0-9]+|[0-9]*\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_INTEGER = re.compile(r"[+-]?[0-9]+")
#: ``name(body)`` with an identifier-like name (letters, digits, ``-``, ``_``, ``.``) and, as
#: in a CSS function token, no whitespace before the parenthesis.
_CALL = re.compile(r"([A-Za-z][A-Za-z0-9_.\-]*)\((.*)\)", re.S)
_UPPER = str.maketrans("ABCDEFGHIJKLMNOPQRSTUVWXYZ", "abcdefghijklmnopqrstuvwxyz")


def strip_css(text: str) -> str:
    """``text`` without leading and trailing CSS whitespace (and nothing else).

    >>> strip_css(" \\tease\\n"), strip_css("\\u00a0ease")
    ('ease', '\\xa0ease')
    """
    return text.strip(CSS_SPACE)


def ascii_lower(text: str) -> str:
    """``text`` with only A–Z lowered: CSS's ASCII case-insensitive matching.

    >>> ascii_lower("EASE-IN"), ascii_lower("BAC\\u212a") == "back"
    ('ease-in', False)
    """
    return text.translate(_UPPER)


def css_number(text: str, what: str, spec: str) -> float:
    """The CSS ``<number>`` ``text`` (already stripped) as a float, or raise naming ``what``.

    >>> css_number("1e-1", "x1", "cubic-bezier(...)"), css_number(".5", "x1", "...")
    (0.1, 0.5)
    """
    if not _NUMBER.fullmatch(text):
        raise ValueError(
            f"{what} must be a CSS number (ASCII digits, optional sign, '.', exponent), "
            f"got {text!r} in spec={spec!r}"
        )
    value = float(text)
    if not math.isfinite(value):  # "1e999" is a valid CSS number, but not a finite float
        raise ValueError(f"{what} must be finite, got {text!r} in spec={spec!r}")
    return value


def css_integer(text: str, what: str, spec: str) -> int:
    """The CSS ``<integer>`` ``text`` (no ``.``, no exponent) as an int, or raise.

    >>> css_integer("+4", "n", "steps(+4)")
    4
    """
    if not _INTEGER.fullmatch(text):
        raise ValueError(f"{what} must be a CSS integer, got {text!r} in spec={spec!r}")
    return int(text)


def function_call(text: str) -> tuple[str, str] | None:
    """``(name, body)`` if ``text`` is ``name(body)``, else None; the name keeps its case.

    >>> function_call("steps(4, end)"), function_call("ease")
    (('steps', '4, end'), None)
    """
    found = _CALL.fullmatch(text)
    return (found.group(1), found.group(2)) if found else None


def split_args(body: str) -> list[str]:
    """The comma-separated arguments of a function body, each stripped of CSS whitespace;
    an empty body gives no arguments.

    >>> split_args(" 0.25, 0.1 ,0.25,1 "), split_args("  ")
    (['0.25', '0.1', '0.25', '1'], [])
    """
    if not strip_css(body):
        return []
    return [strip_css(part) for part in body.split(",")]
