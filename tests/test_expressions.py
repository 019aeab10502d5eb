import pytest
import sympy

from fbdcheck.expressions import (
    ExpressionError,
    Namespace,
    coordinate_symbol,
    has_decimal,
    parse_equation,
    parse_expression,
)

NS = Namespace(given={"m", "g", "R", "beta"}, coordinates={"x", "theta"}, unknowns={"N", "F"})
m, g, R, beta = (sympy.Symbol(s, positive=True) for s in ("m", "g", "R", "beta"))
N, F = sympy.Symbol("N", real=True), sympy.Symbol("F", real=True)


def parse(text):
    return parse_expression(text, NS)


def test_derivatives_powers_and_greek():
    x2, th2 = coordinate_symbol("x", 2), coordinate_symbol("theta", 2)
    assert parse("m*x''") == m * x2
    assert parse("3/2*m*R^2*θ''") == sympy.Rational(3, 2) * m * R**2 * th2
    assert parse("R**2") == parse("R^2") == R**2
    assert parse("sin(β)") == sympy.sin(beta)


def test_power_binds_tighter_than_unary_minus_and_is_right_associative():
    assert parse("-R^2") == -(R**2)
    assert parse("2^3^2") == 512


def test_numbers_are_exact_as_written():
    assert parse("0.1") == sympy.Rational(1, 10)
    assert parse("1e-9") == sympy.Rational(1, 10**9)
    assert parse("1.0e-9") == sympy.Rational(1, 10**9)
    assert parse("0.3333333333") != sympy.Rational(1, 3)
    assert has_decimal("9.81*m") and not has_decimal("2*m")


def test_equation_sides():
    lhs, rhs = parse_equation("m*g*cos(beta)/N = 1", NS)
    assert lhs == m * g * sympy.cos(beta) / N and rhs == 1


@pytest.mark.parametrize(
    ("text", "offset", "fragment"),
    [
        ("2 m g", 2, "did you mean 2*m*g?"),
        ("2 (R + 1)", 2, "no implicit multiplication"),
        ("m*g R sin(beta)", 4, "did you mean m*g*R*sin(beta)?"),
        ("__import__('os')", 0, "not allowed"),
        ("x.real", 1, "attributes"),
        ("lambda: 1", 6, "unexpected character ':'"),
        ("x[0]", 1, "subscripts"),
        ("9^9^9^9", 3, "too large"),
        ("m(x)", 0, "not a function"),
        ("foo(x)", 0, "unknown function"),
        ("g'", 0, "not a coordinate"),
        ("x'''", 0, "only first"),
        ("mm*x", 0, "did you mean 'm'"),
        ("1e99999", 0, "too large"),
        ("sin()", 4, "unexpected ')'"),
        ("atan2(x)", 0, "takes 2 arguments"),
        ("R^x", 1, "exponents must be numbers"),
        ("(m + g", 6, "expected ')'"),
        ("m/0", 1, "division by zero"),
        ("m +", 3, "ends too early"),
    ],
)
def test_rejects_with_located_message(text, offset, fragment):
    with pytest.raises(ExpressionError) as info:
        parse(text)
    assert fragment in info.value.message
    assert info.value.offset == offset


def test_equation_shape_errors():
    for text, fragment in [
        ("m*g", "needs '='"),
        ("a = b = c", "has 2 .*: write them as 2 items, - m = g, - g = R"),
        ("m == g", "single"),
        ("a = b = c = a", "has 3 .*: write them as 3 items, - m = g, - g = R, - R = m"),
    ]:
        with pytest.raises(ExpressionError, match=fragment):
            parse_equation(text.replace("a", "m").replace("b", "g").replace("c", "R"), NS)


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("(" * 100_001, "100001 characters; the limit is 100000"),
        ("x+" * 5001 + "x", "5001 operations; the limit is 5000"),
        ("sin(" * 5001 + "x" + ")" * 5001, "5001 operations; the limit is 5000"),
        ("(" * 60 + "x" + ")" * 60, "nested deeper"),
        ("2^64^64^64", "too large"),
    ],
)
def test_hostile_sizes_are_refused(text, fragment):
    with pytest.raises(ExpressionError, match=fragment):
        parse(text)


@pytest.mark.parametrize("piece", ["x'*", "x^2*", "x**2/", "sin(x)-", "-x+", "(x)*"])
def test_every_operator_and_call_counts_towards_the_limit_and_brackets_and_commas_do_not(piece):
    from fbdcheck.expressions import MAX_OPERATIONS, tokenize

    per_piece = {"x'*": 2, "x^2*": 2, "x**2/": 2, "sin(x)-": 2, "-x+": 2, "(x)*": 1}[piece]
    pieces = MAX_OPERATIONS // per_piece
    text = piece * pieces + "atan2(x, x)"  # a call of two arguments: one operation
    tokenize(text[: -len("atan2(x, x)")] + "x")  # exactly the limit: read
    with pytest.raises(ExpressionError, match=f"{MAX_OPERATIONS + 1} operations"):
        tokenize(text)


def test_large_literal_powers_are_bounded():
    with pytest.raises(ExpressionError, match="1000 digits"):
        parse("((10^60)^60)^60")
    assert parse("10^60") == 10**60


def test_a_product_of_large_literals_is_refused_every_time_it_is_read():
    """The subexpressions found within the bound are remembered per namespace (a term shared
    by many equations is walked once): an expression refused is not among them, so reading it
    again, or within another, is refused again."""
    ns = Namespace(given={"m"})
    big = "*".join(["9" * 399] * 30)  # each literal within its limit, their product not
    assert parse_expression("m + 1", ns) == ns.symbol("m") + 1
    for text in [f"m + m*{big}", f"m + m*{big}", f"sin(m + m*{big}) + m"]:
        with pytest.raises(ExpressionError, match="a number here has over 10000 digits"):
            parse_expression(text, ns)
    with pytest.raises(ExpressionError, match="a number here has over"):
        parse_equation(f"m + 1 = m*{big}", ns)


def test_internal_conversion_refuses_text():
    from fbdcheck.expressions import as_expr

    assert as_expr(3) == sympy.Integer(3) and as_expr(m) is m
    with pytest.raises(TypeError):
        as_expr("__import__('os')")


@pytest.mark.parametrize(
    ("text", "said"),
    [
        ("m*xdd", "did you mean x''?"),
        ("m*x_ddot", "did you mean x''?"),
        ("m*theta_dot", "did you mean theta'?"),
        ("m*\u1e8d", "did you mean x''?"),  # ẍ, one character
        ("m*\u03b8\u0308", "write theta''"),  # θ and a combining diaeresis
        ("mg", "did you mean m*g?"),
        ("mgR", "did you mean m*g*R?"),
        ("q", "declare it under given:"),  # nothing to suggest
    ],
)
def test_a_common_slip_in_a_name_says_what_to_write(text, said):
    """Issue 19: xdd, theta_ddot, ẍ, θ̈ never suggested x''; mg suggested 'm'."""
    ns = Namespace(given={"m", "g", "R"}, coordinates={"x", "theta"})
    with pytest.raises(ExpressionError) as caught:
        parse_expression(text, ns)
    assert said in str(caught.value)


@pytest.mark.parametrize("seed", range(20))
def test_the_symbols_found_once_per_subexpression_are_sympys(seed):
    """symbols_in, with one memo for many expressions sharing terms, against free_symbols."""
    import random

    from fbdcheck.expressions import symbols_in

    rng = random.Random(seed)
    a, b, c, t = sympy.symbols("a b c t")
    pool: list[sympy.Expr] = [a, b, c, t, sympy.Integer(2), sympy.pi, sympy.Rational(1, 3)]
    for _ in range(30):
        x, y = rng.choice(pool), rng.choice(pool)
        made = rng.choice(
            [x + y, x * y, x**2, sympy.sin(x), sympy.atan2(x, y), sympy.sqrt(x), sympy.Abs(x - y)]
        )
        pool.append(made)
    memo: dict = {}
    for e in rng.sample(pool, len(pool)):
        assert symbols_in(e, memo) == e.free_symbols


@pytest.mark.parametrize(
    ("text", "says"),
    [
        ("m*g*cos(30 deg)", "angles are in radians: write 30*pi/180 for 30 degrees"),
        ("m*g*cos(45 degrees)", "angles are in radians: write 45*pi/180 for 45 degrees"),
        ("sin(30°)", "unexpected character '°'; angles are in radians: write 30*pi/180 for 30°"),
    ],
)
def test_an_angle_in_degrees_is_told_to_be_radians(text, says):
    """A new user's ``cos(30 deg)`` was told "did you mean m*g*cos(30*deg)?", which then
    said "undeclared name 'deg'"; ``sin(30°)`` only "unexpected character '°'"."""
    ns = Namespace(given={"m", "g"})
    with pytest.raises(ExpressionError) as caught:
        parse_expression(text, ns)
    assert caught.value.message == says
    declared = Namespace(given={"m", "g", "deg"})  # a given named deg: a plain missing '*'
    with pytest.raises(ExpressionError) as caught:
        parse_expression("m*g*cos(30 deg)", declared)
    assert "did you mean m*g*cos(30*deg)?" in caught.value.message


def test_a_power_in_a_unit_without_its_caret_says_how_to_write_it():
    from fbdcheck.mechanics.dimensions import UnitError, parse_unit

    with pytest.raises(UnitError, match=r"a power is written with \^: s\^2"):
        parse_unit("m/s2")
    assert parse_unit("m/s^2") == parse_unit("m*s^-2")


@pytest.mark.parametrize(
    "text",
    ["sin(theta)", "cos(beta)", "sin(N)", "cos(t)", "sin(-theta)", "cos(theta + pi)",
     "sin(0)", "cos(pi)", "sin(2*pi)", "cos(-x)", "sin(x)*cos(x)"],
)  # fmt: skip
def test_a_sine_or_cosine_is_sympys_own_whether_made_at_once_or_evaluated(text):
    """sin and cos of a bare symbol are made without sympy's evaluation (nothing to find
    there): the very expression sympy's evaluation gives; other arguments are evaluated."""
    ours = parse(text)
    t = sympy.Symbol("t", real=True)
    names = {"theta": coordinate_symbol("theta"), "x": coordinate_symbol("x"), "N": N, "t": t}
    theirs = sympy.sympify(text, locals={**names, "beta": beta, "pi": sympy.pi})  # trusted
    assert sympy.srepr(ours) == sympy.srepr(theirs)
    assert ours == theirs and hash(ours) == hash(theirs)
