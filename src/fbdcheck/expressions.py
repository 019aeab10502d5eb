"""The expressions stage: a safe parser from student text to sympy, by a small grammar.

No ``eval``, ``sympify`` or ``parse_expr`` ever sees student text. A
hand-written tokenizer and recursive-descent parser accept exactly the syntax
of docs/design.md §3 and build sympy objects directly; everything else is a located
:class:`ExpressionError`. Numbers are exact as written (``0.1`` is 1/10).

>>> ns = Namespace(given={"m", "g"}, coordinates={"x"})
>>> parse_equation("m*x'' = -m*g", ns)
(m*x'', -g*m)
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction

import sympy

from .load import literal_error
from .names import normalize_name

MAX_LENGTH = 100_000  # characters: bounds the tokenizing; the cost is bounded by operations
MAX_OPERATIONS = 5000  # operators and function calls in one expression or equation
MAX_DEPTH = 40
MAX_EXPONENT = 64
MAX_EXPONENT_DENOMINATOR = 16
MAX_EXP_ARGUMENT = 10_000  # exp(c) of a constant c: |c| at most this (exp(exp(10)) is over)
MAX_RESULT_DIGITS = 1000
MAX_VALUE_DIGITS = 10_000  # any number of a parsed expression (products of literals, powers)

TIME = "t"


FUNCTIONS: dict[str, tuple[int, object]] = {
    "sin": (1, sympy.sin),
    "cos": (1, sympy.cos),
    "tan": (1, sympy.tan),
    "asin": (1, sympy.asin),
    "acos": (1, sympy.acos),
    "atan": (1, sympy.atan),
    "atan2": (2, sympy.atan2),
    "sqrt": (1, sympy.sqrt),
    "exp": (1, sympy.exp),
    "log": (1, sympy.log),
    "abs": (1, sympy.Abs),
}
CONSTANTS = {"pi": sympy.pi}
RESERVED = set(FUNCTIONS) | set(CONSTANTS)

_TOKEN = re.compile(
    r"""(?P<space>\s+)
      | (?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)
      | (?P<name>[^\W\d]\w*)
      | (?P<op>\*\*|[-+*/^(),='])
      | (?P<bad>.)
    """,
    re.VERBOSE | re.DOTALL,
)
DEGREES = frozenset({"deg", "degree", "degrees"})  # after a number: an angle in degrees
_COUNTED = frozenset({"+", "-", "*", "/", "^", "**", "=", "'"})  # against MAX_OPERATIONS
_FRIENDLY = {"−": "-", "·": "*", "×": "*", "’": "'", "′": "'", "″": "''"}


class ExpressionError(Exception):
    """A mistake in an expression, at ``offset`` (0-based) within its text."""

    def __init__(self, message: str, offset: int = 0):
        super().__init__(message)
        self.message = message
        self.offset = offset


ASSUMPTIONS: dict[str, dict[str, bool]] = {
    "given": {"positive": True},
    "unknown": {"real": True},
    "coordinate": {"real": True},
    "time": {"real": True},
}
"""The one table of symbol conventions: a given quantity is positive, everything else
real. The parser makes its symbols with it, and :mod:`fbdcheck.mechanics.symbols`
builds on it, so a symbol made anywhere is the very symbol of the student's text."""


@functools.cache
def coordinate_symbol(name: str, order: int = 0) -> sympy.Symbol:
    """The symbol for a coordinate or its time derivative: ``theta``, ``theta'``, ``theta''``."""
    return sympy.Symbol(name + "'" * order, **ASSUMPTIONS["coordinate"])


@functools.cache
def symbol_of_kind(name: str, kind: str) -> sympy.Symbol:
    """The symbol of a name of this kind (one of :data:`ASSUMPTIONS`), made once."""
    return sympy.Symbol(name, **ASSUMPTIONS[kind])


@dataclass
class Namespace:
    """The names an expression may use, by kind."""

    given: set[str] = field(default_factory=set)
    coordinates: set[str] = field(default_factory=set)
    unknowns: set[str] = field(default_factory=set)
    time: bool = True
    max_order: int = 2  # the highest time derivative allowed (0 where a position is given)
    terms: dict[tuple, tuple[sympy.Expr, int]] = field(
        default_factory=dict, compare=False, repr=False
    )  # (a term's text, the names it may use) -> its value and the nesting it took: each
    # term is read once (a chain's file repeats each joint's terms in every link below it)
    bounded: set[sympy.Basic] = field(default_factory=set, compare=False, repr=False)
    # the subexpressions whose numbers are known to be within MAX_VALUE_DIGITS (walked once)

    def symbol(self, name: str) -> sympy.Symbol | None:
        if name in self.given:
            return symbol_of_kind(name, "given")
        if name in self.coordinates:
            return coordinate_symbol(name)
        if name in self.unknowns:
            return symbol_of_kind(name, "unknown")
        if self.time and name == TIME:
            return symbol_of_kind(TIME, "time")
        return None

    def all_names(self) -> list[str]:
        names = sorted(self.given | self.coordinates | self.unknowns)
        return names + ([TIME] if self.time else []) + sorted(RESERVED)


@dataclass(slots=True)  # slots: a chain's file makes some ten thousand of them
class _Token:
    kind: str  # number, name, op, end
    text: str  # a name with its Greek letters spelt out
    offset: int
    written: str = ""  # a name as written (``sinβ``), for messages


def tokenize(text: str) -> list[_Token]:
    """The tokens of ``text`` (spaces dropped), ending with an ``end`` token; raises
    :class:`ExpressionError` at an unexpected character or past the size limits."""
    if len(text) > MAX_LENGTH:
        raise ExpressionError(f"expression is {len(text)} characters; the limit is {MAX_LENGTH}")
    text = friendly(text)
    tokens: list[_Token] = []
    append, token = tokens.append, _Token  # (looked up once: some ten thousand per file)
    operations = 0
    offset = 0  # every character is matched (``bad`` takes the rest), so the matches tile
    for space, number, name, op, bad in _TOKEN.findall(text):  # the text: offsets add up
        if space:
            offset += len(space)
        elif op:
            operations += op in _COUNTED
            append(token("op", op, offset, op))
            offset += len(op)
        elif name:
            spelt = normalize_name(name)
            if "__" in spelt:
                raise ExpressionError(f"name {spelt!r} is not allowed", offset)
            operations += spelt in FUNCTIONS
            append(token("name", spelt, offset, name))
            offset += len(name)
        elif number:
            append(token("number", number, offset, number))
            offset += len(number)
        else:
            raise ExpressionError(_unexpected(bad, tokens), offset)
    tokens.append(_Token("end", "", len(text)))
    if operations > MAX_OPERATIONS:
        raise ExpressionError(
            f"expression has {operations} operations; the limit is {MAX_OPERATIONS}"
        )
    return tokens


def friendly(text: str) -> str:
    """The text with the look-alike characters of typeset mathematics replaced (``−`` by
    ``-``, ``·`` by ``*``): the text the tokens' offsets count in."""
    for bad, good in _FRIENDLY.items():
        if bad in text:
            text = text.replace(bad, good)
    return text


_TERM_START_AFTER = frozenset({"(", ",", "="})  # an operator token after which a term starts
_OPERAND_END = frozenset({")", "'"})  # an op token ending an operand: a sign after it is binary
_TERM_END = frozenset({")", ",", "="})  # an op token that ends the term before it


def term_ends(tokens: list[_Token]) -> dict[int, int]:
    """Where each term (a product, ``-a*b^2/c``) of the token list ends: the index of the token
    after its last, by the index of its first. A term begins the text, follows ``(``, ``,``,
    ``=`` or a binary sign, and ends at the next of those, a ``)`` or the end at its depth
    (a sign after an operator is the term's own: ``a*-b``).

    >>> ends = term_ends(tokenize("a*(b - c) + d"))
    >>> ends[0], ends[3], ends[5], ends[8]
    (7, 4, 6, 9)
    """
    ends: dict[int, int] = {}
    open_at: list[int | None] = [None]  # per depth: the start of the term not yet ended
    before = None  # the previous token's kind, or None at the start
    before_op = ""  # the previous token's text if it is an operator
    after_sign = False
    for i, t in enumerate(tokens):
        kind = t.kind
        op = t.text if kind == "op" else ""
        binary = (op == "+" or op == "-") and (
            before == "name" or before == "number" or before_op in _OPERAND_END
        )
        if binary or kind == "end" or op in _TERM_END:
            start = open_at[-1]
            if start is not None:
                ends[start] = i
                open_at[-1] = None
            if op == ")":
                if len(open_at) == 1:
                    return ends  # unbalanced: the parser says so, and reads on without ends
                open_at.pop()
        elif open_at[-1] is None and (
            before is None or after_sign or before_op in _TERM_START_AFTER
        ):
            open_at[-1] = i
        if op == "(":
            open_at.append(None)
        before, before_op, after_sign = kind, op, binary
    return ends


def _unexpected(ch: str, tokens: list[_Token]) -> str:
    """The message for a character no token starts with, and what was probably meant."""
    hint = ""
    after = tokens[-1] if tokens else None
    if ch == "[" and after is not None and after.text in FUNCTIONS:
        hint = f"; write {after.text}(...): a function's argument goes in parentheses"
    elif ch == "[":
        hint = " (subscripts are not allowed; write x_1 or x1)"
    elif ch == '"' and after is not None and after.kind == "name":
        hint = f"; write {after.written}'' (two single quotes: the second derivative)"
    elif ch == ".":
        hint = " (attributes are not allowed)"
    elif ch == "°":
        angle = after.text if after is not None and after.kind in ("number", "name") else "x"
        hint = f"; angles are in radians: write {angle}*pi/180 for {angle}°"
    elif ch in _COMBINING and after is not None and after.kind == "name":
        primes = "'" * _COMBINING[ch]  # θ̈: a dotted letter, as written by hand
        hint = f"; write {after.text}{primes} (a time derivative is written with primes)"
    return f"unexpected character {ch!r}{hint}"


def parse_number(text: str, offset: int = 0) -> sympy.Rational:
    """Read a decimal or scientific literal exactly: ``0.1`` -> 1/10, ``1e-9`` -> 10**-9."""
    problem = literal_error(text)
    if problem is not None:
        raise ExpressionError(problem, offset)
    value = Fraction(text)
    return sympy.Rational(value.numerator, value.denominator)


class _Parser:
    def __init__(self, text: str, namespace: Namespace):
        self.text = friendly(text)  # what the tokens' offsets count in
        self.tokens = tokenize(self.text)
        self.ends = term_ends(self.tokens)
        self.i = 0
        self.tok = self.tokens[0]  # the current token: tokens[i]
        self.ns = namespace
        self.depth = 0
        self.peak = 0  # the deepest nesting reached
        self.reading = (  # everything but the text a term's value depends on
            frozenset(namespace.given),
            frozenset(namespace.coordinates),
            frozenset(namespace.unknowns),
            namespace.time,
            namespace.max_order,
        )

    def with_stars(self) -> str:
        """The text with '*' wherever two operands stand side by side: ``2 m g`` -> ``2*m*g``."""
        out: list[str] = []
        prev: _Token | None = None
        for t in self.tokens[:-1]:
            operand_end = prev is not None and (
                prev.kind in ("name", "number") or prev.text in (")", "'")
            )
            operand_start = t.kind in ("name", "number") or t.text == "("
            is_call = prev is not None and prev.kind == "name" and prev.text in FUNCTIONS
            if operand_end and operand_start and not is_call:
                out.append("*")
            out.append(t.text)
            prev = t
        return "".join(out).replace("=", " = ")

    def advance(self) -> _Token:
        t = self.tok
        self.i += 1
        self.tok = self.tokens[self.i]
        return t

    def expect(self, op: str) -> _Token:
        if self.tok.text != op or self.tok.kind != "op":
            found = self.tok.text or "end of expression"
            raise ExpressionError(f"expected {op!r} but found {found!r}", self.tok.offset)
        return self.advance()

    def nested(self):
        self.depth += 1
        self.peak = max(self.peak, self.depth)
        if self.depth > MAX_DEPTH:
            raise ExpressionError(f"expression nested deeper than {MAX_DEPTH}", self.tok.offset)

    # expr := term (('+'|'-') term)*
    def expr(self) -> sympy.Expr:
        self.nested()
        terms = [self.term()]  # summed once: adding one by one re-sorts the sum each time
        while self.tok.kind == "op" and self.tok.text in "+-":
            op = self.advance().text
            rhs = self.term()
            terms.append(rhs if op == "+" else -rhs)
        self.depth -= 1
        return sympy.Add(*terms) if len(terms) > 1 else terms[0]

    # term := unary (('*'|'/') unary)*
    def term(self) -> sympy.Expr:
        """A term, read once per text: a term written again (in the same names) is the value
        read before, if the nesting it took still fits here."""
        end = self.ends.get(self.i)
        if end is None:
            return self.product()
        key = (self.text[self.tok.offset : self.tokens[end].offset], self.reading)
        hit = self.ns.terms.get(key)
        if hit is not None and self.depth + hit[1] <= MAX_DEPTH:
            self.peak = max(self.peak, self.depth + hit[1])
            self.i, self.tok = end, self.tokens[end]
            return hit[0]
        outer, self.peak = self.peak, self.depth
        value = self.product()
        if self.i == end:
            self.ns.terms[key] = (value, self.peak - self.depth)
        self.peak = max(outer, self.peak)
        return value

    def product(self) -> sympy.Expr:
        factors = [self.unary()]  # multiplied once, like the terms of a sum
        while True:
            if self.tok.kind == "op" and self.tok.text in "*/":
                op = self.advance()
                if self.tok.kind == "op" and self.tok.text in "*/":
                    raise ExpressionError(f"unexpected {self.tok.text!r}", self.tok.offset)
                rhs = self.unary()
                if op.text == "/" and rhs == 0:
                    raise ExpressionError("division by zero", op.offset)
                factors.append(rhs if op.text == "*" else sympy.Pow(rhs, -1))
            elif (
                self.tok.kind == "name"
                and self.tok.text.lower() in DEGREES
                and self.ns.symbol(self.tok.text) is None  # no given of that name
            ):
                before = self.tokens[self.i - 1]
                angle = before.text if before.kind == "number" else "x"
                raise ExpressionError(
                    f"angles are in radians: write {angle}*pi/180 for {angle} degrees",
                    self.tok.offset,
                )
            elif self.tok.kind in ("name", "number") or self.tok.text == "(":
                raise ExpressionError(
                    f"missing operator before {self.tok.text!r}; no implicit multiplication "
                    f"(did you mean {self.with_stars()}?)",
                    self.tok.offset,
                )
            else:
                return sympy.Mul(*factors) if len(factors) > 1 else factors[0]

    # unary := ('-'|'+') unary | power
    def unary(self) -> sympy.Expr:
        if self.tok.kind == "op" and self.tok.text in "+-":
            op = self.advance().text
            self.nested()
            value = self.unary()
            self.depth -= 1
            return -value if op == "-" else value
        return self.power()

    # power := postfix (('^'|'**') unary)?      (right-associative; -x^2 is -(x^2))
    def power(self) -> sympy.Expr:
        base = self.postfix()
        if self.tok.kind == "op" and self.tok.text in ("^", "**"):
            op = self.advance()
            self.nested()
            exponent = self.unary()
            self.depth -= 1
            return _bounded_power(base, exponent, op.offset)
        return base

    # postfix := atom "'"*     (derivatives, coordinates only)
    def postfix(self) -> sympy.Expr:
        start = self.tok
        value = self.atom()
        order = 0
        while self.tok.kind == "op" and self.tok.text == "'":
            order += 1
            self.advance()
        if order == 0:
            return value
        name = start.text
        if start.kind != "name" or self.tokens[self.i - order - 1] is not start:
            raise ExpressionError("a prime (') may follow only a coordinate name", start.offset)
        if name not in self.ns.coordinates:
            raise ExpressionError(
                f"{name!r} is not a coordinate, so it has no time derivative",
                start.offset,
            )
        if order > 2:
            raise ExpressionError("only first (x') and second (x'') derivatives", start.offset)
        if order > self.ns.max_order:
            raise ExpressionError(
                f"a position, angle, mass or inertia depends on the coordinates only, not on "
                f"{name}{chr(39) * order}; rates belong in forces and equations",
                start.offset,
            )
        return coordinate_symbol(name, order)

    def atom(self) -> sympy.Expr:
        t = self.tok
        if t.kind == "number":
            self.advance()
            return parse_number(t.text, t.offset)
        if t.kind == "name":
            self.advance()
            if self.tok.kind == "op" and self.tok.text == "(":
                return self.call(t)
            if t.text in CONSTANTS:
                return CONSTANTS[t.text]
            if t.text in FUNCTIONS:
                raise ExpressionError(
                    f"function {t.text!r} needs an argument: {t.text}(...)", t.offset
                )
            symbol = self.ns.symbol(t.text)
            if symbol is None:
                raise ExpressionError(undeclared_message(t.written, self.ns), t.offset)
            return symbol
        if t.kind == "op" and t.text == "(":
            self.advance()
            value = self.expr()
            self.expect(")")
            return value
        if t.kind == "end":
            raise ExpressionError("expression ends too early", t.offset)
        raise ExpressionError(f"unexpected {t.text!r}", t.offset)

    def call(self, name: _Token) -> sympy.Expr:
        if name.text not in FUNCTIONS:
            if self.ns.symbol(name.text) is not None:
                raise ExpressionError(
                    f"{name.text!r} is not a function; write {name.text}*(...)", name.offset
                )
            raise ExpressionError(
                f"unknown function {name.text!r}; allowed: {', '.join(sorted(FUNCTIONS))}",
                name.offset,
            )
        arity, fn = FUNCTIONS[name.text]
        self.expect("(")
        self.nested()
        args = [self.expr()]
        while self.tok.kind == "op" and self.tok.text == ",":
            self.advance()
            args.append(self.expr())
        self.depth -= 1
        self.expect(")")
        if len(args) != arity:
            raise ExpressionError(
                f"{name.text}() takes {arity} argument{'s' if arity > 1 else ''}, got {len(args)}",
                name.offset,
            )
        if name.text == "log" and args[0].is_number and args[0].is_zero:
            raise ExpressionError("log(0) is undefined", name.offset)
        if name.text == "exp" and not args[0].free_symbols and not _small(args[0]):
            raise ExpressionError(
                f"exp() of a number beyond ±{MAX_EXP_ARGUMENT} is too large to work with",
                name.offset,
            )
        if fn is sympy.sin or fn is sympy.cos:
            return trig(fn, args[0])
        return fn(*args)  # type: ignore[operator]


def trig(fn: type[sympy.sin] | type[sympy.cos], x: sympy.Expr) -> sympy.Expr:
    """``fn(x)`` for sin or cos; at a bare symbol made at once, as sympy's evaluation leaves
    it (a search for multiples of π and of i that finds none there: some 0.2 ms for each
    first sine and cosine of a chain's file). Every sine and cosine of a coordinate the
    parser and the kinematics make is made so, and so found again in sympy's cache.

    >>> theta = coordinate_symbol("theta")
    >>> trig(sympy.sin, theta) == sympy.sin(theta), trig(sympy.cos, sympy.pi)
    (True, -1)
    """
    return fn(x, evaluate=False) if x.is_Symbol else fn(x)


def _small(number: sympy.Expr) -> bool:
    """Whether a constant is at most MAX_EXP_ARGUMENT in size (so exp of it has at most
    4,343 digits). Its parts are bounded already, so evaluating it is cheap."""
    try:
        size = abs(sympy.N(number, 15))
        return bool(size.is_finite and size <= MAX_EXP_ARGUMENT)
    except (TypeError, ValueError, OverflowError, ArithmeticError):
        return False


def _bounded_power(base: sympy.Expr, exponent: sympy.Expr, offset: int) -> sympy.Expr:
    if not exponent.is_Rational:
        raise ExpressionError(
            "exponents must be numbers (use exp() for exponentials, sqrt() for roots)", offset
        )
    p, q = int(exponent.p), int(exponent.q)
    if abs(p) > MAX_EXPONENT or q > MAX_EXPONENT_DENOMINATOR:
        raise ExpressionError(f"exponent is too large (the limit is {MAX_EXPONENT})", offset)
    coefficient = base if base.is_Rational else base.as_coeff_Mul()[0]
    if coefficient.is_Rational and coefficient != 0:
        if _digits(coefficient) * abs(p) / q > MAX_RESULT_DIGITS:
            raise ExpressionError("number too large: the power has over 1000 digits", offset)
    if base == 0 and p < 0:
        raise ExpressionError("division by zero", offset)
    return sympy.Pow(base, exponent)


def _digits(number: sympy.Rational) -> float:
    """Decimal digits of a rational's larger part, from its bit length (no str())."""
    return max(abs(int(number.p)).bit_length(), int(number.q).bit_length()) * math.log10(2)


def _bounded_numbers(value: sympy.Expr, bounded: set[sympy.Basic]) -> sympy.Expr:
    """``value``, unless a number in it has over MAX_VALUE_DIGITS digits (a product of
    many large literals or powers). ``bounded`` holds the subexpressions known to be within
    the limit (a namespace's: a term shared by many expressions is walked once)."""
    if first_node(value, _oversized, bounded) is not None:
        raise ExpressionError(f"number too large: a number here has over {MAX_VALUE_DIGITS} digits")
    return value


def _oversized(e: sympy.Basic) -> bool:
    return bool(e.is_Rational) and _digits(e) > MAX_VALUE_DIGITS


def first_node(
    expr: sympy.Basic, wanted: Callable[[sympy.Basic], bool], passed: set[sympy.Basic]
) -> sympy.Basic | None:
    """A subexpression of ``expr`` (itself included) that is ``wanted``, or None; each shared
    subexpression is looked at once, and none of ``passed`` (known not to hold one). If none
    is found, ``passed`` gains every subexpression of ``expr`` (so it holds only those of
    expressions found clean whole: one walked in vain is walked again).

    >>> x, y = sympy.symbols("x y")
    >>> passed = set()
    >>> first_node(x + 2 * y, lambda e: e == 2, passed), first_node(x + y, lambda e: e == 2, passed)
    (2, None)
    >>> sorted(map(str, passed))
    ['x', 'x + y', 'y']
    """
    seen = set() if expr in passed else {expr}
    stack = list(seen)
    while stack:
        e = stack.pop()
        if wanted(e):
            return e
        for a in e.args:
            if a not in seen and a not in passed:
                seen.add(a)
                stack.append(a)
    passed |= seen
    return None


_DOTS = (("_ddot", 2), ("ddot", 2), ("_dd", 2), ("dd", 2), ("_dot", 1), ("dot", 1), ("d", 1))
_COMBINING = {"\u0307": 1, "\u0308": 2}  # a dot and two dots above (ẋ, ẍ)


def derivative_meant(name: str, ns: Namespace) -> str | None:
    """``x''`` for ``xdd``, ``x_ddot``, ``ẍ`` (``θ̈``) when ``x`` is a coordinate: a time
    derivative is written with primes."""
    import unicodedata

    decomposed = unicodedata.normalize("NFD", name)
    if decomposed and decomposed[-1] in _COMBINING:
        base = normalize_name(unicodedata.normalize("NFC", decomposed[:-1]))
        if base in ns.coordinates:
            return base + "'" * _COMBINING[decomposed[-1]]
    for ending, order in _DOTS:
        base = name[: -len(ending)]
        if name.endswith(ending) and base in ns.coordinates:
            return base + "'" * order
    return None


def juxtaposed(name: str, ns: Namespace) -> str | None:
    """``m*g`` for ``mg`` when the name splits into declared names (no implicit product)."""
    known = set(ns.all_names())
    for i in range(1, len(name)):
        head, tail = name[:i], name[i:]
        if head in known:
            rest = tail if tail in known else juxtaposed(tail, ns)
            if rest is not None:
                return f"{head}*{rest}"
    return None


def glued_call(written: str, ns: Namespace) -> str | None:
    """``sin(β)`` for ``sinβ`` (or ``sinbeta``, ``cos2theta``): a function name glued to
    its argument, which is a declared name or a number times one."""
    name = normalize_name(written)
    for function in sorted(FUNCTIONS, key=len, reverse=True):
        rest = name[len(function) :]
        if not name.startswith(function) or not rest:
            continue
        digits = len(rest) - len(rest.lstrip("0123456789"))
        if ns.symbol(rest[digits:]) is not None:
            argument = written[len(function) :]  # as written: sinβ -> sin(β)
            if digits and digits < len(argument):
                argument = f"{argument[:digits]}*{argument[digits:]}"
            return f"{function}({argument})"
    return None


def undeclared_message(written: str, ns: Namespace) -> str:
    """Why a name is not known, and what was probably meant: ``x''`` for ``xdd``,
    ``m*g`` for ``mg``, ``sin(β)`` for ``sinβ``, or the closest declared name."""
    from difflib import get_close_matches

    name = normalize_name(written)
    call = glued_call(written, ns)
    if call is not None:
        return (
            f"undeclared name {written!r}; did you mean {call}? (a function's argument "
            "goes in parentheses)"
        )
    meant = derivative_meant(name, ns)
    if meant is not None:
        return (
            f"undeclared name {written!r}; did you mean {meant}? (a time derivative is written "
            "with primes: x' and x'')"
        )
    product = juxtaposed(name, ns) if len(name) <= 12 else None
    if product is not None and len(set(product.split("*"))) > 1:  # mm: a typo for m, likelier
        return f"undeclared name {written!r}; did you mean {product}? (no implicit multiplication)"
    close = get_close_matches(name, ns.all_names(), n=1, cutoff=0.6)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    return f"undeclared name {written!r}{hint} (declare it under given:, coordinates: or unknowns:)"


def parse_expression(text: str, namespace: Namespace) -> sympy.Expr:
    """Parse one expression; raise :class:`ExpressionError` with the offset of the mistake."""
    parser = _Parser(text, namespace)
    value = parser.expr()
    if parser.tok.kind != "end":
        t = parser.tok
        hint = " (use '=' only in equations)" if t.text == "=" else ""
        raise ExpressionError(f"unexpected {t.text!r}{hint}", t.offset)
    return _bounded_numbers(value, namespace.bounded)


def parse_equation(text: str, namespace: Namespace) -> tuple[sympy.Expr, sympy.Expr]:
    """Parse ``lhs = rhs``; raise :class:`ExpressionError` if it is not one equation."""
    parser = _Parser(text, namespace)
    if parser.tokens[0].kind == "end":
        raise ExpressionError("empty equation")
    lhs = parser.expr()
    t = parser.tok
    if t.kind != "op" or t.text != "=":
        if t.kind == "end":
            raise ExpressionError("an equation needs '=' (write lhs = rhs)", t.offset)
        raise ExpressionError(f"unexpected {t.text!r}", t.offset)
    parser.advance()
    if parser.tok.kind == "op" and parser.tok.text == "=":
        raise ExpressionError("use a single '=' in equations", parser.tok.offset)
    rhs = parser.expr()
    if parser.tok.kind != "end":
        t = parser.tok
        msg = _chained(text, parser.tokens) if t.text == "=" else f"unexpected {t.text!r}"
        raise ExpressionError(msg, t.offset)
    return _bounded_numbers(lhs, namespace.bounded), _bounded_numbers(rhs, namespace.bounded)


def _chained(text: str, tokens: list[_Token]) -> str:
    """What to write for a chain ``a = b = c``: one equation per item."""
    cuts = [t.offset for t in tokens if t.kind == "op" and t.text == "="]
    bounds = zip([-1, *cuts], [*cuts, len(text)], strict=True)
    parts = [text[a + 1 : b].strip() for a, b in bounds]
    items = ", ".join(f"- {a} = {b}" for a, b in zip(parts, parts[1:], strict=False))
    return (
        f"an equation has one '=' and this has {len(cuts)} (a chain a = b = c is "
        f"{len(cuts)} equations): write them as {len(cuts)} items, {items}"
    )


def has_decimal(text: str) -> bool:
    """True if the text contains a decimal or scientific literal (``9.81``, ``1e-3``)."""
    if not re.search(r"\d[.eE]|\.\d", text):  # no literal can be one: no need to tokenize
        return False
    return any(t.kind == "number" and not t.text.isdigit() for t in tokenize(text))


def symbols_in(
    expr: sympy.Basic, memo: dict[sympy.Basic, frozenset[sympy.Symbol]]
) -> frozenset[sympy.Symbol]:
    """``expr.free_symbols``, each subexpression's found once and kept in ``memo`` (sympy
    walks the whole tree on every call, and the equations of a file share their terms).

    >>> x, y = sympy.symbols("x y")
    >>> memo = {}
    >>> sorted(map(str, symbols_in(x * sympy.sin(y) + 1, memo))), sympy.sin(y) in memo
    (['x', 'y'], True)
    """
    stack = [expr]
    while stack:
        e = stack[-1]
        if e in memo:
            stack.pop()
        elif not (e.is_Add or e.is_Mul or e.is_Pow or isinstance(e, sympy.Function)):
            memo[e] = frozenset(e.free_symbols)  # an atom (or something that binds a symbol)
            stack.pop()
        else:
            missing = [a for a in e.args if a not in memo]
            if missing:
                stack += missing
            else:
                memo[e] = frozenset().union(*(memo[a] for a in e.args))
                stack.pop()
    return memo[expr]


def as_expr(value: sympy.Basic | int) -> sympy.Expr:
    """A sympy object or a Python integer as a sympy expression; text is refused.

    Internal code passes coefficients that may be plain ints; student text only
    ever reaches sympy through the parser above.
    """
    if isinstance(value, sympy.Basic):
        return value
    if isinstance(value, int):
        return sympy.Integer(value)
    raise TypeError(f"not an expression: {type(value).__name__}")
