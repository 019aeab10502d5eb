"""The parser reads each term once per namespace (expressions.Namespace.terms): a term
written again is the value read before. Tested against parsing with nothing remembered,
on generated expressions, and where a remembered term must not be used."""

import dataclasses
import random

import pytest

from fbdcheck import expressions
from fbdcheck.expressions import (
    MAX_DEPTH,
    ExpressionError,
    Namespace,
    parse_equation,
    parse_expression,
    term_ends,
    tokenize,
)

NAMES = ["a", "b", "x", "theta", "N"]
NAMESPACE = dict(given={"a", "b"}, coordinates={"x", "theta"}, unknowns={"N"})


def expression(rng: random.Random, depth: int = 0) -> str:
    """A random expression in the grammar: sums, products, signs, powers, calls, primes."""
    pick = rng.randrange(9 if depth < 4 else 3)
    if pick == 0:
        return rng.choice(NAMES)
    if pick == 1:
        return rng.choice(["2", "0.5", "3", "1e-3"])
    if pick == 2:
        return rng.choice(["x'", "theta''", "x''"])
    sub = [expression(rng, depth + 1) for _ in range(rng.randrange(2, 4))]
    if pick == 3:
        return " + ".join(sub)
    if pick == 4:
        return " - ".join(sub)
    if pick == 5:
        return "*".join(sub)
    if pick == 6:
        return f"({sub[0]})/({sub[1]} + 7)"
    if pick == 7:
        return f"{rng.choice(['sin', 'cos'])}({sub[0]})*-{sub[1]}"
    return f"-({sub[0]})^2 + ({sub[1]})"


def without_memo(text: str, monkeypatch: pytest.MonkeyPatch, equation: bool = False):
    """The parse with no term remembered (every term read from its tokens)."""
    with monkeypatch.context() as m:
        m.setattr(expressions, "term_ends", lambda tokens: {})
        ns = Namespace(**NAMESPACE)
        return parse_equation(text, ns) if equation else parse_expression(text, ns)


def test_remembered_terms_give_the_same_values_as_reading_them(monkeypatch):
    rng = random.Random(7)
    shared = Namespace(**NAMESPACE)  # one memo for all: later texts reuse earlier terms
    texts = [expression(rng) for _ in range(400)]
    texts += [f"{a} + {b}" for a, b in zip(texts, texts[1:], strict=False)]  # repeats
    for text in texts:
        assert parse_expression(text, shared) == without_memo(text, monkeypatch), text
    assert len(shared.terms) > 100
    equation = f"{texts[3]} = {texts[5]} - {texts[3]}"
    assert parse_equation(equation, shared) == without_memo(equation, monkeypatch, True)


def test_term_ends_mark_each_term_of_a_sum_and_of_every_bracket():
    tokens = tokenize("-a*(b - -c)^2 + sin(x, 3) = N")
    texts = [t.text for t in tokens]
    ends = term_ends(tokens)
    spans = {" ".join(texts[i:j]) for i, j in ends.items()}
    assert spans == {"- a * ( b - - c ) ^ 2", "b", "- c", "sin ( x , 3 )", "x", "3", "N"}
    after = tokenize("x' - (a)/b + a")  # a sign after a prime or a bracket is binary
    assert {" ".join(t.text for t in after[i:j]) for i, j in term_ends(after).items()} == {
        "x '",
        "( a ) / b",
        "a",
    }
    assert term_ends(tokenize("a*(b + c")) == {3: 4, 5: 6}  # the open product a*(... has none
    assert term_ends(tokenize("a) + b")) == {0: 1}  # unbalanced: nothing past it


def test_a_term_is_remembered_with_the_names_it_was_read_in():
    ns = Namespace(given={"a"}, coordinates={"x"})
    assert parse_expression("a*x' + 1", ns) is not None
    positions = dataclasses.replace(ns, max_order=0)  # shares the memo, refuses rates
    assert positions.terms is ns.terms
    with pytest.raises(ExpressionError, match="depends on the coordinates only"):
        parse_expression("a*x' + 1", positions)
    other = Namespace(given={"x"}, coordinates={"a"})  # the same text, other kinds of names
    other.terms.update(ns.terms)
    value = parse_expression("a*x' + 1", Namespace(given={"a"}, coordinates={"x"}))
    with pytest.raises(ExpressionError, match="not a coordinate"):
        parse_expression("a*x' + 1", other)
    assert value == without_memo("a*x' + 1", pytest.MonkeyPatch())


def test_a_remembered_term_still_counts_its_nesting():
    ns = Namespace(given={"a"})
    inner = "(" * 10 + "a" + ")" * 10
    assert parse_expression(inner, ns) is not None  # remembered at depth 1
    deep = "(" * (MAX_DEPTH - 10) + inner + ")" * (MAX_DEPTH - 10)
    with pytest.raises(ExpressionError, match="nested deeper"):
        parse_expression(deep, ns)
    fits = "(" * (MAX_DEPTH - 12) + inner + ")" * (MAX_DEPTH - 12)
    assert parse_expression(fits, ns) == sympy_a()


def sympy_a():
    return parse_expression("a", Namespace(given={"a"}))
