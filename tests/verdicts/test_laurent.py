"""The polynomial certificates of proof mode: identities are proved, and nothing else is."""

from __future__ import annotations

import random

import pytest
import sympy

from fbdcheck.field import identically_zero
from fbdcheck.verdicts.laurent import is_zero, minors_vanish

x, y, t = sympy.symbols("x y t", real=True)
R, m, W = sympy.symbols("R m Omega", positive=True)
sin, cos, pi = sympy.sin, sympy.cos, sympy.pi


IDENTITIES = [
    sin(x + y) - sin(x) * cos(y) - cos(x) * sin(y),
    sin(2 * x) - 2 * sin(x) * cos(x),
    sin(x / 2) ** 2 - (1 - cos(x)) / 2,
    cos(x) ** 2 + sin(x) ** 2 - 1,
    cos(3 * x) - 4 * cos(x) ** 3 + 3 * cos(x),
    R * cos(W * t) / R - cos(W * t),
    (sin(x) * cos(W * t) * R - R * cos(x) * sin(W * t)) - R * sin(x - W * t),
    sympy.exp(2 * x) - sympy.exp(x) ** 2,
    sin(pi / 2, evaluate=False) - 1,
    cos(x + pi / 2, evaluate=False) + sin(x),
    sin(x + 3 * pi / 2, evaluate=False) + cos(x),
    m * (cos(x) ** 2 + sin(x) ** 2) / m - 1,
]
NOT_IDENTITIES = [
    cos(x) ** 2 - 1,
    sin(x) ** 2 - sin(x),
    cos(2 * x) - 2 * cos(x) ** 2,  # the −1 forgotten
    sin(x + y) - sin(x) * cos(y) + cos(x) * sin(y),  # a sign
    cos(x) ** 2 + sin(x) ** 2 - 1 + sympy.Rational(1, 10**30),  # a term 10⁻³⁰ the size
    x / R - x,
    sin(x + 1) - sin(x),
    sin(pi / 2, evaluate=False),
]


@pytest.mark.parametrize("expr", IDENTITIES, ids=str)
def test_identities_are_proved(expr):
    assert is_zero(expr)


@pytest.mark.parametrize("expr", NOT_IDENTITIES, ids=str)
def test_what_is_not_an_identity_is_not_proved(expr):
    assert not is_zero(expr)


def random_trig_polynomial(rng: random.Random) -> sympy.Expr:
    """A sum of products of sines and cosines of small combinations of two angles."""
    terms = []
    for _ in range(rng.randint(1, 4)):
        term = sympy.Rational(rng.randint(-3, 3), rng.randint(1, 3)) * rng.choice([1, R, m])
        for _ in range(rng.randint(1, 3)):
            angle = rng.randint(-2, 2) * x + rng.choice([0, 1, sympy.Rational(1, 2)]) * y
            term *= rng.choice([sin, cos])(angle)
        terms.append(term)
    return sympy.Add(*terms)


@pytest.mark.parametrize("seed", range(40))
def test_an_expression_and_its_expanded_form_agree_and_a_slip_is_seen(seed):
    """Derived two ways: sympy's expand_trig rewrites the expression with the addition
    formulas; the certificate proves the two equal, and not equal once one term moves."""
    rng = random.Random(seed)
    e = random_trig_polynomial(rng)
    other = sympy.expand(sympy.expand_trig(e))
    assert is_zero(e - other)
    slip = cos(x) * sin(y) * R  # not a multiple of anything above unless it cancels
    assert is_zero(e - other + slip) == (identically_zero(slip) is True)


@pytest.mark.parametrize("seed", range(40))
def test_the_certificate_agrees_with_the_fields_test(seed):
    rng = random.Random(1000 + seed)
    e = random_trig_polynomial(rng) - random_trig_polynomial(rng)
    assert is_zero(e) == identically_zero(e)


def test_minors_vanish_for_proportional_rows_and_not_otherwise():
    row = [m * cos(x), -R * sin(x), m * R]
    double = [2 * c for c in row]
    assert minors_vanish([[[row[0], row[j]], [double[0], double[j]]] for j in (1, 2)])
    bent = [row[0] * 2, row[1] * 2, row[2] * 3]
    assert not minors_vanish([[[row[0], row[j]], [bent[0], bent[j]]] for j in (1, 2)])


def random_entry(rng: random.Random) -> sympy.Expr:
    """A trigonometric polynomial with negative powers of the symbols too (1/R, 1/m²)."""
    return random_trig_polynomial(rng) * rng.choice([1, 1 / R, m / R**2, R / m])


@pytest.mark.parametrize("seed", range(30))
def test_a_determinant_vanishes_exactly_when_the_fields_test_says_so(seed):
    """Derived two ways: the certificate's determinant (rows netted and shifted to
    polynomials, expanded along the sparsest line) against sympy's own determinant tested
    in the field. Half the matrices are singular by construction — the last row a
    combination of the others with state-dependent multipliers, or a rescaled copy — and
    zero entries are sprinkled in."""
    rng = random.Random(2000 + seed)
    n = rng.randint(2, 4)
    rows = [
        [sympy.Integer(0) if rng.random() < 0.2 else random_entry(rng) for _ in range(n)]
        for _ in range(n - 1)
    ]
    if seed % 2 == 0:
        multipliers = [rng.choice([2, cos(x), R / m, sympy.Rational(-1, 3)]) for _ in rows]
        last = [
            sum((k * r[j] for k, r in zip(multipliers, rows, strict=True)), 0) for j in range(n)
        ]
        rows.append(last if seed % 4 == 0 else [sympy.Rational(3, 2) * e for e in rows[0]])
    else:
        rows.append([random_entry(rng) for _ in range(n)])
    expected = identically_zero(sympy.Matrix(rows).det(method="berkowitz"))
    assert minors_vanish([rows]) == expected
    if seed % 2 == 0:
        assert expected


def test_known_determinants_with_zeros_and_inverse_powers():
    """Fixed cases for the cofactor expansion's signs and the shift of each row: the 3×3
    and 4×4 determinants below are non-zero (computed by hand); two proportional columns
    make one zero, and one entry off spoils the proportion."""
    c, s = cos(x), sin(x)
    three = [[c, s / R, 0], [0, m, 1 / m], [R, 0, c]]  # c·m·c − s/R·(−R/m) = m·c² + s/m
    assert not minors_vanish([three])
    assert identically_zero(sympy.Matrix(three).det() - (m * c**2 + s / m))
    four = [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [c / R, 0, 0, 0]]  # a cycle: −c/R
    assert not minors_vanish([four])
    columns = [[c, 2 * c, s], [s / R, 2 * s / R, m], [R, 2 * R, 1]]  # column 2 = 2 · column 1
    assert minors_vanish([columns])
    columns[2][1] = 2 * R + 1 / m
    assert not minors_vanish([columns])


def test_a_singular_matrix_whose_zero_comes_from_the_signs_of_the_cofactors():
    """No zero entry, no proportional pair: only the cofactors' signs make these zero."""
    c, s = cos(x), sin(y)
    r1, r2, r3 = [c, s, R, 1 / m], [m, 1 / R, s, c], [1, c * s, m / R, R]
    both = [a + c * b for a, b in zip(r1, r2, strict=True)]
    assert minors_vanish([[r1[:3], r2[:3], both[:3]]])
    r4 = [a - b / R + s * d for a, b, d in zip(r1, r2, r3, strict=True)]
    assert minors_vanish([[r1, r2, r3, r4]])
    r4[2] += 1  # one entry off: no longer singular
    assert not minors_vanish([[r1, r2, r3, r4]])
