"""In-place kernels compiled from an easing's array formula (internal): :func:`inplace_kernel`.

The array formula of a definition (:func:`tweenlib.easing._define.array_formula`) is Python
arithmetic on ndarrays: every operation makes a fresh temporary. The kernel compiled here runs
the same operations, in the same order and on the same operands, as numpy calls that write
into buffers they reuse: an operation whose operand is a temporary no one reads again writes
over it (``np.sin(b, out=b)``) and the last one writes straight into the caller's ``out``.
Each element therefore sees the same ufuncs on the same values: the bits are the formula's
(tests/test_easing_kernels.py), except where the caller binds a name to another function
(:mod:`tweenlib.easing._define` binds ``sin`` to the reduced series sine). Measured 1.1-1.3x
faster than the formula on 10⁵ values (out_elastic 1.3x with ``np.sin``, in_expo, in_back
1.15x, out_circ 1.1x), both evaluated in :func:`~tweenlib.easing._core.spans` of about
:data:`~tweenlib.easing._core.BLOCK` elements.

Sub-expressions without ``t`` (``-A``, ``2.0 * PI``) stay Python arithmetic, as in the formula.
A formula this does not know (a comparison, a power other than ``2.0 ** x``) is refused with
:class:`NotInPlaceError`, and the definition keeps the formula's own kernel.
"""

from __future__ import annotations

import ast
from collections.abc import Mapping
from typing import Any

import numpy as np

from tweenlib.easing._core import FloatArray, Kernel, pin_ends, spans

__all__ = ["NotInPlaceError", "inplace_kernel"]

_UFUNCS = {
    ast.Add: "np.add",
    ast.Sub: "np.subtract",
    ast.Mult: "np.multiply",
    ast.Div: "np.divide",
}
_UNARY = {ast.USub: "np.negative", ast.UAdd: "np.positive"}


class NotInPlaceError(ValueError):
    """The formula uses an operation the in-place compiler does not translate."""


def inplace_kernel(
    body: str, namespace: Mapping[str, Any], functions: frozenset[str], *, pin: bool = False
) -> Kernel:
    """The kernel ``run(t, out)`` of the array formula ``body`` (statements on ``t`` ending in
    ``return``; ``functions`` are the names it may call elementwise, bound in ``namespace``);
    ``pin`` puts the exact ends back afterwards as the pinned formula does.

    >>> run = inplace_kernel("u = t - 1.0\\nreturn u * u + t", {}, frozenset())
    >>> out = np.empty(3)
    >>> run(np.array([0.0, 0.5, 1.0]), out)
    >>> out.tolist()
    [1.0, 0.75, 1.0]
    """
    lines = _Emitter(ast.parse(body), functions).lines
    text = "def block(t, out):\n" + "\n".join("    " + line for line in lines) + "\n"
    scope: dict[str, Any] = {**namespace, "np": np}
    exec(compile(text, "<easing kernel>", "exec"), scope)
    block = scope["block"]

    def run(t: FloatArray, out: FloatArray) -> None:
        for cut in spans(t.size):  # blocks keep the buffers in cache
            part = out[cut]
            block(t[cut], part)
            if pin:
                pin_ends(t[cut], part)

    return run


class _Emitter:
    """Three-address code for one formula: each line one numpy call (or Python scalar line)."""

    def __init__(self, tree: ast.Module, functions: frozenset[str]) -> None:
        self.functions = functions
        self.lines: list[str] = []
        self.arrays: set[str] = {"t"}  # names bound to arrays
        self.reads = {  # how many more times each local is read
            n.id: 0 for n in ast.walk(tree) if isinstance(n, ast.Name)
        }
        for n in ast.walk(tree):
            if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load):
                self.reads[n.id] += 1
        self.temps = 0
        *statements, last = tree.body
        for stmt in statements:
            if not (isinstance(stmt, ast.Assign) and len(stmt.targets) == 1
                    and isinstance(stmt.targets[0], ast.Name)):  # fmt: skip
                raise NotInPlaceError(f"not an assignment to one name: {ast.unparse(stmt)}")
            name = stmt.targets[0].id
            if name in self.arrays or name.startswith("_b") or name == "out":
                raise NotInPlaceError(f"{name} is assigned twice or shadows a buffer")
            if self._is_array(stmt.value):
                code, free = self._value(stmt.value, None)
                if not free:  # a second name for t or a live array: a write would reach it
                    raise NotInPlaceError(f"{name} aliases {code}")
                self.lines.append(f"{name} = {code}")
                self.arrays.add(name)
            else:
                self.lines.append(f"{name} = {ast.unparse(stmt.value)}")
        if not isinstance(last, ast.Return) or last.value is None:
            raise NotInPlaceError("the formula must end in return")
        if not self._is_array(last.value):
            raise NotInPlaceError("the formula does not depend on t")
        code, _ = self._value(last.value, "out")
        if code != "out":
            self.lines.append(f"np.copyto(out, {code})")

    def _is_array(self, node: ast.expr) -> bool:
        return any(isinstance(n, ast.Name) and n.id in self.arrays for n in ast.walk(node))

    def _value(self, node: ast.expr, dest: str | None) -> tuple[str, bool]:
        """(code naming the array of ``node``, whether it is a buffer no one reads again),
        written into ``dest`` when given."""
        if isinstance(node, ast.Name):
            self.reads[node.id] -= 1
            free = node.id != "t" and self.reads[node.id] == 0
            return node.id, free
        if isinstance(node, ast.BinOp) and type(node.op) in _UFUNCS:
            operands = [self._operand(node.left), self._operand(node.right)]
            return self._call(_UFUNCS[type(node.op)], operands, dest)
        if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
            return self._call(_UNARY[type(node.op)], [self._operand(node.operand)], dest)
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and node.func.id in self.functions and len(node.args) == 1
                and not node.keywords):  # fmt: skip
            return self._call(node.func.id, [self._operand(node.args[0])], dest)
        raise NotInPlaceError(f"cannot compile {ast.unparse(node)} in place")

    def _operand(self, node: ast.expr) -> tuple[str, bool]:
        if self._is_array(node):
            return self._value(node, None)
        return f"({ast.unparse(node)})", False

    def _call(
        self, ufunc: str, operands: list[tuple[str, bool]], dest: str | None
    ) -> tuple[str, bool]:
        args = ", ".join(code for code, _ in operands)
        target = dest or next((code for code, free in operands if free), None)
        if target is None:
            target = f"_b{self.temps}"
            self.temps += 1
            self.lines.append(f"{target} = {ufunc}({args})")
        else:
            self.lines.append(f"{ufunc}({args}, out={target})")
        return target, True
