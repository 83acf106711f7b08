"""From the paper's printed LaTeX to SymPy: a documented normalisation and a
small recursive-descent parser for exactly the subset the paper uses.

Why not ``sympy.parsing.latex.parse_latex``: its ANTLR backend silently drops
what it does not understand (``\\dot{x}`` becomes ``dot*x``), and its Lark
backend knows no ``\\dot``/``\\ddot`` and reads ``k_1(x_1 - x_2)`` ambiguously as
a function call or a product.  This grammar has one reading for every input
or it raises :class:`LatexError`; there is no partial parse.

Normalisation, in order (``normalise``):
  1. ``\\begin{aligned}``/``\\end{aligned}`` are dropped;
  2. outside matrix environments, alignment ``&`` and line breaks ``\\\\`` are
     dropped (they are layout, and the paper's line breaks fall mid-term);
  3. ``\\left`` and ``\\right`` size hints are dropped;
  4. ``\\text{...}`` (a unit such as "rad/s") is removed and returned;
  5. ``\\quad (N)`` and ``\\tag{N}`` mark equation numbers and split a display.

Reading rules (``parse``):
  * a letter or Greek command is one symbol; decorations ``\\dot{}``/``\\ddot{}``
    and a subscript ``_1`` or ``_{xx}`` belong to it.  Symbols are looked up in a
    table supplied by the caller: an unknown symbol is an error;
  * juxtaposition is multiplication, also before a parenthesis: no symbol is
    a function.  Only ``\\sin``, ``\\cos``, ``\\cos^{-1}``, ``\\sqrt`` and ``\\frac`` are;
  * a function takes a parenthesised argument, or else the product of the
    atoms that follow it (``\\sin wt`` is sin(w t));
  * ``( )``, ``[ ]``, ``\\{ \\}`` and ``{ }`` all group;
  * decimal numbers are exact rationals (3.6 is 18/5);
  * ``a = b = c`` is a chain: every side is returned.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

import sympy as sp


class LatexError(ValueError):
    """The LaTeX could not be read unambiguously and completely."""


# ---------------------------------------------------------------- normalisation

_NUMBER_MARK = re.compile(r"\\quad\s*\((\d+)\)|\\tag\{(\d+)\}")
_MATRIX_ENV = re.compile(r"\\begin\{([bp]matrix)\}.*?\\end\{\1\}", re.S)
_TEXT = re.compile(r"\\text\{([^{}]*)\}")


def split_numbered(display: str) -> list:
    """Split one display block into ``(number, latex)`` at its number marks.
    Text after the last mark must be layout only."""
    parts, start = [], 0
    for m in _NUMBER_MARK.finditer(display):
        parts.append((m.group(1) or m.group(2), display[start:m.start()]))
        start = m.end()
    if not parts:
        raise LatexError("display has no equation number")
    tail = display[start:]
    if re.sub(r"\\end\{aligned\}|\\\\|&|\s", "", tail):
        raise LatexError(f"text after the last equation number: {tail.strip()[:40]!r}")
    return parts


def normalise(latex: str) -> tuple:
    """Apply normalisation steps 1-4; return ``(latex, units)``."""
    s = re.sub(r"\\(begin|end)\{aligned\}", " ", latex)
    # step 2 outside matrices only: protect matrix bodies first
    kept = []

    def protect(m):
        kept.append(m.group(0))
        return f" \x00{len(kept) - 1}\x00 "

    s = _MATRIX_ENV.sub(protect, s)
    s = s.replace("\\\\", " ").replace("&", " ")
    s = re.sub("\x00(\\d+)\x00", lambda m: kept[int(m.group(1))], s)
    s = re.sub(r"\\left(?![a-zA-Z])|\\right(?![a-zA-Z])", " ", s)
    units = _TEXT.findall(s)
    s = _TEXT.sub(" ", s)
    return re.sub(r"\s+", " ", s).strip(), [u.strip() for u in units]


# ---------------------------------------------------------------- tokens

_TOKEN = re.compile(r"""
    (?P<ws>\s+)
  | (?P<begin>\\begin\{[bp]matrix\})
  | (?P<end>\\end\{[bp]matrix\})
  | (?P<rowsep>\\\\)
  | (?P<brace>\\[{}])
  | (?P<cmd>\\[a-zA-Z]+)
  | (?P<num>\d+(?:\.\d+)?)
  | (?P<letter>[a-zA-Z])
  | (?P<op>[-+=()\[\]{}^_/&])
""", re.X)

GREEK = {r"\alpha", r"\beta", r"\gamma", r"\epsilon", r"\varepsilon", r"\eta", r"\theta",
         r"\mu", r"\xi", r"\tau", r"\phi", r"\varphi", r"\omega", r"\psi"}
FUNCTIONS = {r"\sin": sp.sin, r"\cos": sp.cos}
INVERSE = {r"\sin": sp.asin, r"\cos": sp.acos}


@dataclass(frozen=True)
class Token:
    kind: str
    text: str
    pos: int


def tokenize(s: str) -> list:
    out, i = [], 0
    while i < len(s):
        m = _TOKEN.match(s, i)
        if not m:
            raise LatexError(f"unexpected character {s[i]!r} at {i}")
        if m.lastgroup != "ws":
            out.append(Token(m.lastgroup, m.group(0), i))
        i = m.end()
    return out


# ---------------------------------------------------------------- parser

_OPENERS = {"(": ")", "[": "]", "{": "}", r"\{": r"\}"}


class _Parser:
    def __init__(self, tokens, symbols, where):
        self.toks, self.i, self.symbols, self.where = tokens, 0, symbols, where

    # -- helpers
    def peek(self, k=0):
        j = self.i + k
        return self.toks[j] if j < len(self.toks) else None

    def take(self, text=None):
        t = self.peek()
        if t is None:
            raise LatexError(f"{self.where}: unexpected end, expected {text or 'more input'}")
        if text is not None and t.text != text:
            raise LatexError(f"{self.where}: expected {text!r} at {t.pos}, found {t.text!r}")
        self.i += 1
        return t

    def at(self, *texts):
        t = self.peek()
        return t is not None and t.text in texts

    def starts_atom(self):
        t = self.peek()
        if t is None:
            return False
        if t.kind in ("num", "letter", "begin"):
            return True
        if t.kind == "brace":
            return t.text == r"\{"
        if t.kind == "cmd":
            return t.text not in (r"\cdot",)
        return t.text in ("(", "[", "{")

    # -- grammar
    def chain(self):
        sides = [self.sum()]
        while self.at("="):
            self.take("=")
            sides.append(self.sum())
        if self.peek() is not None:
            t = self.peek()
            raise LatexError(f"{self.where}: unparsed input from {t.text!r} at {t.pos}")
        return sides

    def sum(self):
        sign = 1
        if self.at("+", "-"):
            sign = -1 if self.take().text == "-" else 1
        total = sign * self.product()
        while self.at("+", "-"):
            op = self.take().text
            term = self.product()
            total = total + term if op == "+" else total - term
        return total

    def product(self):
        value = self.power()
        while True:
            if self.at(r"\cdot"):
                self.take()
                value = value * self.power()
            elif self.at("/"):
                self.take()
                value = value / self.power()
            elif self.starts_atom():
                value = value * self.power()
            else:
                return value

    def power(self):
        base = self.atom()
        if self.at("^"):
            self.take("^")
            base = base ** self.exponent()
        return base

    def exponent(self):
        if self.at("{"):
            self.take("{")
            e = self.sum()
            self.take("}")
            return e
        t = self.take()
        if t.kind == "num" and len(t.text) == 1:
            return sp.Integer(t.text)
        if t.kind == "letter":
            return self.lookup(t.text)
        raise LatexError(f"{self.where}: bad exponent {t.text!r} at {t.pos}")

    def group(self):
        open_ = self.take().text
        inner = self.sum()
        self.take(_OPENERS[open_])
        return inner

    def braced(self):
        self.take("{")
        inner = self.sum()
        self.take("}")
        return inner

    def atom(self):
        t = self.peek()
        if t is None:
            raise LatexError(f"{self.where}: unexpected end of equation")
        if t.kind == "num":
            self.take()
            return sp.Rational(t.text)
        if t.text in _OPENERS:
            return self.group()
        if t.kind == "begin":
            return self.matrix()
        if t.kind == "cmd":
            if t.text == r"\frac":
                self.take()
                num = self.braced()
                return num / self.braced()
            if t.text == r"\sqrt":
                self.take()
                return sp.sqrt(self.braced())
            if t.text == r"\pi":
                self.take()
                return sp.pi
            if t.text in FUNCTIONS:
                return self.function()
            if t.text in (r"\dot", r"\ddot") or t.text in GREEK:
                return self.symbol()
            raise LatexError(f"{self.where}: unsupported command {t.text!r} at {t.pos}")
        if t.kind == "letter":
            return self.symbol()
        raise LatexError(f"{self.where}: unexpected {t.text!r} at {t.pos}")

    def function(self):
        name = self.take().text
        f = FUNCTIONS[name]
        if self.at("^"):
            self.take("^")
            self.take("{")
            self.take("-")
            one = self.take()
            self.take("}")
            if one.text != "1":
                raise LatexError(f"{self.where}: only ^{{-1}} is read on {name}")
            f = INVERSE[name]
        if self.at("("):
            return f(self.group())
        if not self.starts_atom():
            raise LatexError(f"{self.where}: {name} without an argument")
        arg = self.power()
        while self.starts_atom() and not (self.peek().kind == "cmd" and self.peek().text in FUNCTIONS):
            arg = arg * self.power()
        return f(arg)

    def symbol(self):
        t = self.take()
        deco = ""
        if t.text in (r"\dot", r"\ddot"):
            deco = t.text
            self.take("{")
            base = self.take()
            self.take("}")
        else:
            base = t
        if base.kind not in ("letter",) and base.text not in GREEK:
            raise LatexError(f"{self.where}: {base.text!r} at {base.pos} is not a symbol")
        name = base.text
        if deco:
            name = f"{deco}{{{name}}}"
        if self.at("_"):
            self.take("_")
            if self.at("{"):
                self.take("{")
                sub = ""
                while not self.at("}"):
                    sub += self.take().text
                self.take("}")
                name += "_{" + sub + "}"
            else:
                name += "_" + self.take().text
        return self.lookup(name)

    def lookup(self, name):
        if name not in self.symbols:
            raise LatexError(f"{self.where}: unknown symbol {name!r}")
        return self.symbols[name]

    def matrix(self):
        env = self.take().text
        rows, row = [], []
        while True:
            row.append(self.sum())
            if self.at("&"):
                self.take()
            elif self.at("\\\\"):
                self.take()
                rows.append(row)
                row = []
            elif self.peek() is not None and self.peek().kind == "end":
                end = self.take().text
                if end.replace("end", "begin") != env:
                    raise LatexError(f"{self.where}: {env} closed by {end}")
                rows.append(row)
                break
            else:
                t = self.peek()
                raise LatexError(f"{self.where}: unexpected {t.text if t else 'end'!r} in matrix")
        if len({len(r) for r in rows}) != 1:
            raise LatexError(f"{self.where}: ragged matrix")
        return sp.Matrix(rows)


def parse(latex: str, symbols: dict, where: str = "equation") -> list:
    """Parse normalised LaTeX into the list of sides of its (chain) equation."""
    return _Parser(tokenize(latex), symbols, where).chain()


def check_balanced(latex: str, where: str) -> None:
    """Fail early, with a clear message, on unbalanced brackets."""
    depth = []
    for t in tokenize(latex):
        if t.text in _OPENERS:
            depth.append(t)
        elif t.text in _OPENERS.values():
            if not depth or _OPENERS[depth[-1].text] != t.text:
                raise LatexError(f"{where}: unmatched {t.text!r} at {t.pos}")
            depth.pop()
    if depth:
        raise LatexError(f"{where}: unclosed {depth[-1].text!r} at {depth[-1].pos}")
