"""The rows of many equations at one point share their subexpressions' jets
(field.shared_jets): against each row evaluated alone, on random equations built from a
common pool of parts (some in the unknowns, some the field can only approximate, some
undefined at a point)."""

from __future__ import annotations

import random

import pytest
import sympy

from fbdcheck import field
from fbdcheck.field import FieldPoint, NotAffine, Resample, affine_row, shared_jets
from fbdcheck.verdicts import engine
from fbdcheck.verdicts.engine import ModularBackend, RankTester, Row

a, b, c = sympy.symbols("a b c", positive=True)
X, Y, Z = sympy.symbols("X Y Z", real=True)
UNKNOWNS = [X, Y, Z]


def parts(rng: random.Random) -> list[sympy.Expr]:
    """A pool of subexpressions for equations to share."""
    pool = [a * X, sympy.sin(b) * Y, a * b, X * Y, sympy.cos(a + b) * (Z + a)]
    pool += [sympy.Abs(a - b) * X, sympy.asin(a / 9) * Y, Z / (a - a**2 / a + b)]
    for _ in range(6):
        x, y = rng.sample(pool, 2)
        pool.append(rng.choice([x + y, x * y, x - 2 * y, (x + c) ** 2]))
    return pool


def equations(rng: random.Random, pool: list[sympy.Expr]) -> list[sympy.Expr]:
    return [sympy.Add(*rng.sample(pool, rng.randint(1, 4))) for _ in range(12)]


def alone(seed: str, expr: sympy.Expr, index: dict) -> tuple | str:
    """The row evaluated by itself at a fresh point of the same seed."""
    point = FieldPoint(seed)
    try:
        values, _ = affine_row(point, expr, index)
    except NotAffine:
        row = Row(expr, UNKNOWNS)
        values = [point.value(c) for c in row.coefficients]
    except Resample as exc:
        return type(exc).__name__
    return values, point.approximate


@pytest.mark.parametrize("seed", range(25))
def test_shared_jets_give_each_row_its_own_values(seed):
    rng = random.Random(seed)
    pool = parts(rng)
    index = {u: j for j, u in enumerate(UNKNOWNS)}
    point, backend = FieldPoint(f"shared/{seed}"), ModularBackend()
    for expr in equations(rng, pool):
        point.approximate = False  # as RankTester._row does before each row
        try:
            values, linear = backend.row(point, Row(expr, UNKNOWNS), index)
            got: tuple | str = (values, point.approximate)
        except Resample as exc:
            got = type(exc).__name__
        assert got == alone(f"shared/{seed}", expr, index), expr


def test_a_point_shares_only_with_the_unknowns_it_was_used_with():
    point = FieldPoint("other")
    first = {X: 0, Y: 1}
    assert shared_jets(point, first) is shared_jets(point, first)
    assert shared_jets(point, {X: 1, Y: 0}) is not point.jets  # other unknowns: a fresh memo
    field.stop_sharing(point)
    assert shared_jets(point, first) is not point.jets


def memberships(pool_seed: int) -> list[tuple]:
    rng = random.Random(pool_seed)
    pool = parts(rng)
    exact = [p for p in pool if not p.has(sympy.Abs, sympy.asin)]  # the reference: exact
    tester = RankTester(equations(rng, exact)[:5], UNKNOWNS, seed=str(pool_seed))
    return [
        (m.status, m.proportional_to, m.involved, m.approximate)
        for m in (tester.membership(tester.row(e)) for e in equations(rng, pool))
    ]


@pytest.mark.parametrize("pool_seed", range(10))
def test_verdicts_with_shared_jets_are_those_without(pool_seed, monkeypatch):
    shared = memberships(pool_seed)
    monkeypatch.setattr(engine, "shared_jets", lambda point, index: {})
    assert shared == memberships(pool_seed)


def affine(rng: random.Random, depth: int = 3) -> sympy.Expr:
    """A random expression linear in the unknowns: sums holding one unknown in several
    terms, products of a constant and a sum, nested."""
    if depth == 0:
        return rng.choice([a, b, c, 3, sympy.sin(a), *UNKNOWNS])
    kind = rng.choice(["sum", "sum", "product", "leaf"])
    if kind == "leaf":
        return affine(rng, 0)
    if kind == "sum":
        return sympy.Add(*(affine(rng, depth - 1) for _ in range(rng.randint(2, 5))))
    constant = rng.choice([a, 2 * b, sympy.cos(c), a + b])
    return sympy.Mul(constant, affine(rng, depth - 1), evaluate=rng.random() < 0.5)


@pytest.mark.parametrize("seed", range(40))
def test_affine_rows_are_the_rows_by_substitution(seed):
    """The one-pass row (a sum's shifts accumulated term by term) is e|U=e_j − e|U=0 and
    e|U=0, evaluated; a wrong coefficient of any unknown in any term would show."""
    rng = random.Random(seed)
    expr = affine(rng)
    index = {u: j for j, u in enumerate(UNKNOWNS)}
    point = FieldPoint(f"substitution/{seed}")
    values, degree = affine_row(point, expr, index)
    by_substitution = [point.value(k) for k in Row(expr, UNKNOWNS).coefficients]
    assert values == by_substitution
    assert degree <= 1
