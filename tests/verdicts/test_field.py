import pytest
import sympy

from fbdcheck.field import PRIME, FieldPoint, Resample, integer_square_root

x, y = sympy.symbols("x y", real=True)
g, L = sympy.symbols("g L", positive=True)
pi = sympy.pi


def unevaluated(f, arg):
    return f(arg, evaluate=False)


IDENTITIES = [
    sympy.sin(x) ** 2 + sympy.cos(x) ** 2 - 1,
    sympy.sin(2 * x) - 2 * sympy.sin(x) * sympy.cos(x),
    sympy.cos(x - y) - (sympy.cos(x) * sympy.cos(y) + sympy.sin(x) * sympy.sin(y)),
    unevaluated(sympy.sin, x + pi / 2) - sympy.cos(x),
    unevaluated(sympy.sin, x + pi / 3) - (sympy.sin(x) / 2 + sympy.sqrt(3) / 2 * sympy.cos(x)),
    unevaluated(sympy.cos, pi / 5) - (1 + sympy.sqrt(5)) / 4,
    unevaluated(sympy.cos, pi / 12) - (sympy.sqrt(6) + sympy.sqrt(2)) / 4,
    unevaluated(sympy.cos, pi / 4) - sympy.sqrt(2) / 2,
    sympy.tan(x) * sympy.cos(x) - sympy.sin(x),
    4 * sympy.cos(x / 3) ** 3 - 3 * sympy.cos(x / 3) - sympy.cos(x),
    sympy.exp(x + y) - sympy.exp(x) * sympy.exp(y),
    sympy.sqrt(g / L) ** 2 - g / L,
    sympy.sqrt(g) * sympy.sqrt(L) - sympy.sqrt(g * L),
]

NON_IDENTITIES = [
    sympy.sin(x) - sympy.cos(x),
    sympy.sin(2 * x) - 2 * sympy.sin(x),
    sympy.sin(x) - x,  # a variable and its sine are independent
    unevaluated(sympy.sin, x + pi / 3) - sympy.sin(x),
    sympy.exp(x) - 1 - x,
]


@pytest.mark.parametrize("expr", IDENTITIES, ids=str)
def test_identities_vanish_exactly(expr):
    for seed in range(3):
        assert FieldPoint(seed).value(expr) == 0


@pytest.mark.parametrize("expr", NON_IDENTITIES, ids=str)
def test_non_identities_do_not_vanish(expr):
    assert all(FieldPoint(seed).value(expr) != 0 for seed in range(3))


def test_values_are_seeded_and_reproducible():
    assert FieldPoint("a").value(x + y) == FieldPoint("a").value(x + y)
    assert FieldPoint("a").value(x) != FieldPoint("b").value(x)


def test_division_by_zero_asks_for_a_new_point():
    with pytest.raises(Resample):
        FieldPoint(0).value(1 / (sympy.sin(x) ** 2 + sympy.cos(x) ** 2 - 1))


def test_integer_square_roots_square_back():
    for n in (2, 3, 5, 6, 7, 12, 31, 41, 4 * 41):
        r = integer_square_root(n)
        assert r * r % PRIME == n


def test_opaque_functions_mark_the_point_approximate():
    point = FieldPoint(0)
    point.value(sympy.sin(x))
    assert not point.approximate
    point.value(sympy.Abs(x))
    assert point.approximate


def test_non_residue_constant_roots_are_opaque_not_errors():
    point = FieldPoint(0)
    assert point.value(sympy.sqrt(37) ** 2 - 37) == 0  # sympy squares it away first
    point.value(sympy.sqrt(37) * x)
    assert point.approximate


def test_numeric_arguments_are_exact_even_when_tiny():
    r = sympy.Rational(1, 10**20)
    point = FieldPoint(0)
    assert point.value(sympy.sin(2 * r) - 2 * sympy.sin(r) * sympy.cos(r)) == 0
    assert point.value(sympy.cos(3 * r) - (4 * sympy.cos(r) ** 3 - 3 * sympy.cos(r))) == 0
    assert point.value(sympy.sin(r) - r) != 0
    assert not point.approximate


def test_near_right_angle_instant_is_exact():
    eps = sympy.Rational(1, 10**10)
    expr = sympy.sin(sympy.pi / 2 - eps) - sympy.cos(eps)  # sympy already rewrites the sine
    assert FieldPoint(0).value(expr) == 0
    x_ = sympy.Symbol("x")
    assert FieldPoint(0).value(sympy.cos(x_ + eps) ** 2 + sympy.sin(x_ + eps) ** 2 - 1) == 0
