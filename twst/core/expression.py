"""Evaluate an arithmetic expression that ``make derive`` wrote into
generated/model_info.json (a relation SymPy solved at build time, printed by
``str``), without SymPy: numbers, names bound in ``values``, + - * / ** and
parentheses; anything else is refused."""
from __future__ import annotations

import ast
import operator

_BINARY = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
           ast.Pow: operator.pow}
_UNARY = {ast.USub: operator.neg, ast.UAdd: operator.pos}


def evaluate(text: str, values: dict):
    """The value of ``text`` with its names taken from ``values`` (numbers or
    NumPy arrays, which broadcast)."""
    def ev(node):
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value,
                                                                                                      bool):
            return node.value
        if isinstance(node, ast.Name):
            if node.id not in values:
                raise KeyError(f"expression {text!r}: no value for {node.id}")
            return values[node.id]
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            return _BINARY[type(node.op)](ev(node.left), ev(node.right))
        if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
            return _UNARY[type(node.op)](ev(node.operand))
        raise ValueError(f"expression {text!r}: {ast.unparse(node)!r} is not arithmetic")
    return ev(ast.parse(text, mode="eval"))
