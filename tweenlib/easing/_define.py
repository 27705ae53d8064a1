"""One definition per built-in easing (internal): :class:`EasingDef` and :func:`define`.

A built-in easing is written once, as the Python source of its formula on a float ``t``
strictly inside (0, 1) (a few statements ending in ``return``). :func:`define` compiles that
one source into every form the library needs:

* the **public function**, with the source inlined behind the range test (so a call costs
  what a hand-written function costs: no inner call), its exact ends and everything else
  handed to :func:`~tweenlib.easing._core.other`;
* the **whole-array formula**: the same statements run on an ndarray, with numpy's ``sin``
  and ``sqrt`` for :mod:`math`'s and ``np.exp2(x)`` for ``2.0 ** x`` (:data:`ARRAY_NAMES`);
  ``pin=True`` puts the exact ends back where a formula only approaches them;
* the **unchecked kernel** of the batch engines: the array formula compiled to run in place
  (:mod:`tweenlib.easing._inplace`: the same operations into reused buffers, so the same
  bits, except ``sin``, taken there by :func:`~tweenlib.easing._series.sin_reduced`, within
  4e-16 of ``np.sin`` and several times faster: :data:`KERNEL_NAMES`), or
  :func:`~tweenlib.easing._core.from_batch` of the array formula where that does not apply,
  unless the definition brings a hand-written one (kept only where ``bench/`` shows the win).
  An in-place or hand-written kernel is also the public array path.

The families derive their variants from one body by Penner's identities, transforming the
source (:func:`reflect`, :func:`halves`, :func:`mirrored`): ``out(t) = 1 − in(1 − t)``,
``in_out`` = ``in(2t)/2`` then ``½ + out(2t − 1)/2``; the derived source is the one a person
would write, operation for operation, so each value keeps its bits.

The fast path recognises a float by its comparisons alone, inside ``try``: an array of two or
more elements, a string or ``None`` raises there and falls through to
:func:`~tweenlib.easing._core.other`. A 0-d or one-element array that passes is computed by
the same arithmetic (a ``np.float32`` in float32 precision) — except in the formulas that
call ``math`` (sine, circ, elastic): ``math.sin`` would turn a one-element array into a float
(an error from numpy 2.3, a mere warning before), so their fast path takes ``float`` alone.

Each definition is recorded once, in ``_core.DEFINITIONS`` (an ``EasingDef``: the function,
its array formula and kernel); ``BUILTINS``, ``kernel`` and ``is_builtin`` read that table.
"""

from __future__ import annotations

import ast
import math
from collections.abc import Mapping
from contextlib import suppress
from typing import Any

import numpy as np

from tweenlib.easing._core import (
    BUILTINS,
    DEFINITIONS,
    Batch,
    Easing,
    EasingDef,
    FloatArray,
    Kernel,
    Scalar,
    from_batch,
    other,
    pin_ends,
)
from tweenlib.easing._inplace import NotInPlaceError, inplace_kernel
from tweenlib.easing._series import sin_reduced

__all__ = [
    "ARRAY_NAMES",
    "array_formula",
    "define",
    "halves",
    "mirrored",
    "reflect",
    "scalar_formula",
]

#: A formula that opens with this squares ``t`` first, and its range test is ``tt < t``: for a
#: float that holds exactly when 0 < t < 1 (``t − t² = t(1 − t)`` exceeds half the spacing of
#: the floats below ``t`` there, and ``t² ≥ t`` elsewhere; NaN fails), in one comparison
#: instead of two, on a product the formula needs anyway.
SQUARE = "tt = t * t\n"

#: The functions a formula may call, bound for floats and for arrays.
SCALAR_NAMES: dict[str, object] = {"sin": math.sin, "sqrt": math.sqrt}
ARRAY_NAMES: dict[str, object] = {"sin": np.sin, "sqrt": np.sqrt, "exp2": np.exp2}
#: The same for the in-place kernels, whose sine is the reduced polynomial (within 4e-16 of
#: ``np.sin``, several times faster: :mod:`tweenlib.easing._series`).
KERNEL_NAMES: dict[str, object] = {**ARRAY_NAMES, "sin": sin_reduced}


def define(
    name: str,
    doc: str,
    source: str,
    scope: dict[str, Any],
    *,
    halves_of: tuple[str, str] | None = None,
    checked: bool = False,
    array: Batch | None = None,
    kernel: Kernel | None = None,
    pin: bool = False,
) -> Easing:
    """Compile one easing from its source and register it (see the module docstring).

    ``source`` is the formula's body on a float ``t`` in (0, 1) (opening with :data:`SQUARE`
    when it squares ``t``: a cheaper range test); with ``halves_of`` it is
    ignored and the two bodies (below ½, from ½ on; from :func:`halves` or :func:`mirrored`)
    are used; ``checked`` says ``source`` is the whole fast path with its own range tests.
    ``array`` replaces the array formula compiled from ``source`` (a branching formula has
    no direct array form); ``kernel`` is a hand-written kernel. Without either, the formula is
    also compiled in place (module docstring).
    """
    if halves_of is not None:
        low, high = halves_of
        guarded = (
            "if t < 0.5:\n    if t > 0.0:\n"
            + _indent(low, 8)
            + "\nelif t < 1.0:\n"
            + _indent(high, 4)
        )
    elif checked:
        guarded = source
    elif source.startswith(SQUARE):
        guarded = SQUARE + "if tt < t:\n" + _indent(source[len(SQUARE) :], 4)
    else:
        guarded = "if t > 0.0 and t < 1.0:\n" + _indent(source, 4)
    texts = [source, *(halves_of or ())]
    if any(isinstance(node, ast.Name) and node.id in SCALAR_NAMES
           for text in texts for node in ast.walk(ast.parse(text))):  # fmt: skip
        # math's functions turn a one-element array into a float (numpy < 2.3 only warns):
        # such a formula's fast path takes floats alone, the rest goes the general way
        guarded = "if t.__class__ is float:\n" + _indent(guarded, 4)
    batch = array if array is not None else array_formula(source, scope, pin=pin)
    if kernel is None and array is None and halves_of is None and not checked:
        with suppress(NotInPlaceError):  # the public array path as well as the kernel
            kernel = inplace_kernel(
                _array_body(source), {**scope, **KERNEL_NAMES}, frozenset(KERNEL_NAMES), pin=pin
            )
    run = kernel if kernel is not None else from_batch(batch)
    # Compiled into the module's own namespace (so doctest and inspect see a function of that
    # module), with the formula's float constants written in as literals (_FastPath).
    text = (
        f"def {name}(t):\n    try:\n{_indent(guarded, 8)}\n"
        "    except (TypeError, ValueError):\n        pass\n"
        f"    return _other(t, {name}, _batch_{name}, _direct_{name})\n"
    )
    scope.update(SCALAR_NAMES, _other=other)
    scope[f"_batch_{name}"], scope[f"_direct_{name}"] = batch, kernel
    tree = _FastPath(scope).visit(ast.parse(text))
    exec(compile(ast.fix_missing_locations(tree), f"<easing {name}>", "exec"), scope)
    fn = scope[name]
    fn.__doc__ = doc
    eased: Easing = fn
    DEFINITIONS[name] = EasingDef(name, guarded, eased, batch, run, kernel is not None)
    BUILTINS[name] = eased
    return eased


def scalar_formula(source: str, constants: Mapping[str, Any]) -> Scalar:
    """``source`` as a plain function of a float in (0, 1) (no checks), for factories."""
    namespace: dict[str, Any] = {**SCALAR_NAMES, **constants}
    exec(compile("def fast(t):\n" + _indent(source, 4), "<easing>", "exec"), namespace)
    fast: Scalar = namespace["fast"]
    return fast


def array_formula(source: str, constants: Mapping[str, Any], *, pin: bool = False) -> Batch:
    """``source`` run on a float64 array in [0, 1]: ``2.0 ** x`` becomes ``np.exp2(x)``.

    >>> f = array_formula("u = 1.0 - t\\nreturn 2.0 ** u", {})
    >>> f(np.array([0.0, 1.0])).tolist()
    [2.0, 1.0]
    """
    namespace: dict[str, Any] = {**constants, **ARRAY_NAMES}  # numpy's sin over math's
    text = "def batch(t):\n" + _indent(_array_body(source), 4)
    exec(compile(text, "<easing>", "exec"), namespace)
    formula: Batch = namespace["batch"]
    if not pin:
        return formula

    def pinned(t: FloatArray) -> FloatArray:
        return pin_ends(t, formula(t))

    return pinned


def _array_body(source: str) -> str:
    """``source`` with ``2.0 ** x`` written ``exp2(x)``, the array formula's body."""
    return ast.unparse(ast.fix_missing_locations(_Exp2().visit(ast.parse(source))))


# --- Penner's identities, on the source -----------------------------------------------


def reflect(source: str) -> str:
    """The source of ``1 − f(1 − t)`` from that of ``f`` (out from in, and back).

    >>> print(reflect("return t * t"))
    r = 1.0 - t
    return 1.0 - r * r
    """
    return _substituted(source, "r", "1.0 - t", "1.0 - ({})")


def halves(ease_in: str, ease_out: str, constants: Mapping[str, Any]) -> tuple[str, str]:
    """Penner's in-out composition: ``in(2t)/2`` below ½, ``½ + out(2t − 1)/2`` from ½ on.

    (Pass them the other way round for out-in.) When ``out(0)`` is not exactly 0 (elastic)
    the upper half returns exactly ½ at ½.
    """
    low = _substituted(ease_in, "h", "2.0 * t", "0.5 * ({})")
    high = _substituted(ease_out, "h", "2.0 * t - 1.0", "0.5 + 0.5 * ({})")
    if scalar_formula(ease_out, constants)(0.0) != 0.0:
        # (``0.5 + h`` is ½ there, and keeps a one-element array an array)
        high = _substituted(
            ease_out, "h", "2.0 * t - 1.0", "0.5 + 0.5 * ({}) if h > 0.0 else 0.5 + h"
        )
    return low, high


def mirrored(ease_in: str, *, out_in: bool = False) -> tuple[str, str]:
    """The halves of a family with ``out(t) = 1 − in(1 − t)``, as reflections of ``in``.

    ``in_out``: ``in(2t)/2`` below ½ and ``1 − in(2 − 2t)/2`` from ½ on; ``out_in``:
    ``½ − in(1 − 2t)/2`` and ``½ + in(2t − 1)/2``. ``in`` is left unstretched, so its
    constant (``2ⁿ⁻¹`` for ``tⁿ``) is the first factor, as Penner writes it.
    """
    if out_in:
        return (
            _substituted(ease_in, "h", "1.0 - 2.0 * t", "0.5 - 0.5 * {}"),
            _substituted(ease_in, "h", "2.0 * t - 1.0", "0.5 + 0.5 * {}"),
        )
    return (
        _scaled_in(ease_in),
        _substituted(ease_in, "h", "2.0 - 2.0 * t", "1.0 - 0.5 * {}"),
    )


def _scaled_in(source: str) -> str:
    """``in(2t)/2`` for a monomial ``tⁿ`` written as a product: ``2ⁿ⁻¹ · t · … ``."""
    tree = ast.parse(source)
    ret = tree.body[-1]
    assert isinstance(ret, ast.Return) and ret.value is not None
    degree = _degree(ret.value, tree)
    ret.value = _times_first(ret.value, ast.Constant(float(2 ** (degree - 1))))
    return ast.unparse(ast.fix_missing_locations(tree))


def _degree(node: ast.expr, tree: ast.Module) -> int:
    """The degree in ``t`` of a product of ``t`` and locals bound to products of ``t``."""
    if isinstance(node, ast.Name):
        if node.id == "t":
            return 1
        for stmt in tree.body:
            if isinstance(stmt, ast.Assign) and ast.unparse(stmt.targets[0]) == node.id:
                return _degree(stmt.value, tree)
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Mult):
        return _degree(node.left, tree) + _degree(node.right, tree)
    raise ValueError(f"not a monomial in t: {ast.unparse(node)}")


def _times_first(node: ast.expr, factor: ast.expr) -> ast.expr:
    """``factor * a * b …`` from ``a * b …`` (the product's leftmost factor)."""
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Mult):
        node.left = _times_first(node.left, factor)
        return node
    return ast.BinOp(factor, ast.Mult(), node)


def _substituted(source: str, var: str, value: str, wrap: str) -> str:
    """``var = value`` then ``source`` with ``t`` read as ``var``, each return wrapped."""
    tree = ast.parse(source)
    used = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
    if var in used:
        raise ValueError(f"{var!r} is already a name in {source!r}")
    _Rename(var, wrap).visit(tree)
    body = ast.unparse(ast.fix_missing_locations(tree))
    return f"{var} = {value}\n{body}"


class _Rename(ast.NodeTransformer):
    def __init__(self, var: str, wrap: str) -> None:
        self.var, self.wrap = var, wrap

    def visit_Name(self, node: ast.Name) -> ast.Name:
        return ast.Name(self.var, node.ctx) if node.id == "t" else node

    def visit_Return(self, node: ast.Return) -> ast.Return:
        self.generic_visit(node)
        assert node.value is not None
        wrapped = ast.parse(self.wrap.format(ast.unparse(node.value)), mode="eval").body
        return ast.Return(wrapped)


class _Exp2(ast.NodeTransformer):
    """``2.0 ** x`` → ``exp2(x)``: numpy's base-2 exponential, as the array formulas use."""

    def visit_BinOp(self, node: ast.BinOp) -> ast.expr:
        self.generic_visit(node)
        base = node.left
        if isinstance(node.op, ast.Pow) and isinstance(base, ast.Constant) and base.value == 2.0:
            return ast.Call(ast.Name("exp2", ast.Load()), [node.right], [])
        return node


class _FastPath(ast.NodeTransformer):
    """The generated function's hot path in the fewest bytecodes (CPython 3.11 measured).

    * Each name the formula reads that the module binds to a float (``S``, ``PI``, ``W`` …)
      becomes that float as a literal: a ``LOAD_CONST`` instead of a dictionary look-up, and
      the same value to the bit (the names the formula assigns itself are left alone);
    * the ``try`` is given the line of its first statement: CPython then drops the ``NOP``
      it emits for a ``try`` on a line of its own (the one instruction of a ``try`` in 3.11,
      about 2 % of a cheap easing's call).
    """

    def __init__(self, scope: Mapping[str, Any]) -> None:
        self.scope = scope
        self.assigned: set[str] = set()

    def visit_FunctionDef(self, node: ast.FunctionDef) -> ast.FunctionDef:
        names = [n for n in ast.walk(node) if isinstance(n, ast.Name)]
        stored = {n.id for n in names if isinstance(n.ctx, ast.Store)}
        self.assigned = stored | {a.arg for a in node.args.args}
        self.generic_visit(node)
        return node

    def visit_Try(self, node: ast.Try) -> ast.Try:
        self.generic_visit(node)
        node.lineno = node.body[0].lineno
        return node

    def visit_Name(self, node: ast.Name) -> ast.expr:
        value = self.scope.get(node.id)
        if type(value) is float and node.id not in self.assigned:
            return ast.copy_location(ast.Constant(value), node)
        return node


def _indent(source: str, n: int) -> str:
    pad = " " * n
    return "\n".join(pad + line if line else line for line in source.splitlines())
