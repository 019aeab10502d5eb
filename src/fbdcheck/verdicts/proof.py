"""The ``proof`` mode: a symbolic certificate for what the exact test found.

The exact test says *which* reference rows a correct equation combines; here
sympy solves for the multipliers on a set of pivot columns and shows that what
is left is zero. Success is a proof; running out of time or failing to
simplify leaves the verdict ``undecided``. A ``wrong`` verdict needs no extra
work: a non-zero minor at one exact point already proves the rank grew.

What is left is shown zero by algebra, not by a search of rewrites: each sine,
cosine and exponential is written through new symbols z = e^{i·b/L} (one per
monomial b of their arguments), and the expression becomes a rational function
whose numerator expands to 0. That is a proof — a polynomial that is zero in
independent symbols is zero for any values of them — and, for the trigonometric
polynomials of mechanics, it is decisive where ``trigsimp`` searches.
"""

from __future__ import annotations

import sympy

from .engine import Membership, RankTester, Row

TRIG = (sympy.sin, sympy.cos, sympy.tan, sympy.cot, sympy.sec, sympy.csc)


def simplifies_to_zero(expr: sympy.Expr) -> bool:
    """Expanded; else in exponential form (:func:`exponential_form`), expanded as a
    Laurent polynomial, then over a common denominator; only where that form does not
    exist, trigsimp and simplify."""
    expr = sympy.expand(expr)
    if expr == 0:
        return True
    form = exponential_form(expr)
    if form is not None:
        form = sympy.expand(form)
        return form == 0 or sympy.expand(sympy.numer(sympy.together(form))) == 0
    for step in (sympy.cancel, sympy.trigsimp, sympy.simplify):
        expr = step(expr)
        if expr == 0:
            return True
    return False


def exponential_form(expr: sympy.Expr) -> sympy.Expr | None:
    """``expr`` with every trigonometric function and exponential written through symbols
    z_b standing for e^{i·b/L_b} (e^{b/L_b} for exp), one per monomial b of the arguments,
    where L_b clears the denominators of b's rational coefficients: sin(θ/2 + φ) becomes
    (z_θ·z_φ² − 1/(z_θ·z_φ²))/(2i) with z_θ = e^{iθ/2}, z_φ = e^{iφ/2}. None where an
    argument is not such a sum (a function of a function, an irrational coefficient).

    >>> x = sympy.Symbol("x", real=True)
    >>> form = exponential_form(sympy.sin(2*x) - 2*sympy.sin(x)*sympy.cos(x))
    >>> sympy.expand(sympy.numer(sympy.together(form)))
    0
    """
    functions = expr.atoms(sympy.exp, *TRIG)
    parts: dict[sympy.Expr, tuple[bool, list[tuple[sympy.Rational, sympy.Expr]]]] = {}
    scale: dict[tuple[bool, sympy.Expr], int] = {}
    for f in functions:
        argument = f.args[0]
        if argument.has(sympy.exp, *TRIG):
            return None
        imaginary = not isinstance(f, sympy.exp)
        terms = []
        for term in sympy.Add.make_args(sympy.expand(argument)):
            coefficient, monomial = term.as_coeff_Mul()
            if not coefficient.is_Rational or (imaginary and monomial.has(sympy.pi)):
                return None  # sympy has already evaluated the multiples of π it can
            terms.append((coefficient, monomial))
            key = (imaginary, monomial)
            scale[key] = sympy.ilcm(scale.get(key, 1), coefficient.q)
        parts[f] = (imaginary, terms)
    z = {key: sympy.Dummy("z", nonzero=True) for key in scale}
    rule = {}
    for f, (imaginary, terms) in parts.items():
        e = sympy.Mul(*(z[imaginary, b] ** int(c * scale[imaginary, b]) for c, b in terms))
        rule[f] = e if not imaginary else _trig(f, e)
    return expr.xreplace(rule)


def _trig(f: sympy.Expr, e: sympy.Expr) -> sympy.Expr:
    """A trigonometric function of the angle whose exponential e^{i·angle} is ``e``."""
    cos, sin = (e + 1 / e) / 2, (e - 1 / e) / (2 * sympy.I)
    return {
        sympy.sin: sin,
        sympy.cos: cos,
        sympy.tan: sin / cos,
        sympy.cot: cos / sin,
        sympy.sec: 1 / cos,
        sympy.csc: 1 / sin,
    }[type(f)]


def pivot_columns(values: list[list], backend, width: int) -> list[int]:
    """Columns on which the rows (as evaluated at a point) are independent."""
    chosen: list[int] = []
    for col in range(width):
        trial = chosen + [col]
        if backend.rank([[row[c] for c in trial] for row in values], len(trial)) == len(trial):
            chosen = trial
        if len(chosen) == len(values):
            break
    return chosen


def certify(tester: RankTester, row: Row, found: Membership) -> bool:
    """Prove symbolically that ``row`` is a combination of the reference rows the rank test
    found, without dividing: with A the rows' entries on k pivot columns (det A ≠ 0, as its
    value at a sample point shows), the student's row s is λ·rows exactly when every
    (k+1)-minor [A a_j; s_A s_j] vanishes identically — det A · (s_j − s_A·A⁻¹·a_j).
    """
    if found.status == "zero":
        return all(simplifies_to_zero(c) for c in row.coefficients)
    indices = [found.proportional_to] if found.proportional_to is not None else found.involved
    if not indices:
        return False
    sample = tester.sample(0, 0)
    values = [sample.reference[i] for i in indices]
    pivots = pivot_columns(values, tester.backend, tester.width)
    if len(pivots) != len(indices) or sample.approximate:
        return False
    reference = [tester.reference[i].coefficients for i in indices]
    student = row.coefficients
    for j in range(tester.width):
        if j in pivots:
            continue
        minor = sympy.Matrix(
            [[r[p] for p in pivots] + [r[j]] for r in reference]
            + [[student[p] for p in pivots] + [student[j]]]
        )
        if not simplifies_to_zero(minor.det(method="berkowitz")):
            return False
    return True
