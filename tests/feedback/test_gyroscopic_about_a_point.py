"""Euler's equations about a fixed point without their gyroscopic term: the top's
``A0*w1' = m*g*l*…`` about its tip, I_O = A0 (``missing_gyroscopic``, about the point).

The reference is Newton–Euler about the tip: I_C·α + ω × (I_C·ω) + m·r_OC × a_C. Leaving
out ω × (I_O·ω) takes out the gyroscopic term and the part of the transport term that
the parallel-axis theorem adds, so the plain "ω × (I_C·ω) is missing" did not explain it.
"""

from __future__ import annotations

import pytest

from tests.support import problem_text

EULER = [
    "  - A0*w1' + (C3 - A0)*w2*w3 = m*g*l*sin(theta)*cos(phi)",
    "  - A0*w2' + (A0 - C3)*w3*w1 = -m*g*l*sin(theta)*sin(phi)",
]


@pytest.mark.parametrize(
    ("row", "written", "term"),
    [
        (0, "  - A0*w1' = m*g*l*sin(theta)*cos(phi)", "-w2*w3*(A0 - C3)"),
        (1, "  - A0*w2' = -m*g*l*sin(theta)*sin(phi)", "w1*w3*(A0 - C3)"),
    ],
)
def test_the_gyroscopic_term_about_the_tip_is_named_in_the_students_speeds(
    check_yaml, row, written, term
):
    text = problem_text("spinning-top")
    assert EULER[row] in text
    eq = check_yaml(text.replace(EULER[row], written)).equations[row]
    assert eq.verdict == "wrong"
    first = eq.diagnosis[0]
    assert first.kind == "missing_gyroscopic"
    assert "ω × (I_O·ω) is missing" in first.message
    # in the student's speeds, on the side of their equation the repair puts it: the same
    # whatever the machine's load (the steps are limited by their CPU time)
    assert f"along this axis it is {term} " in first.message
    assert "about the fixed point O" in first.message


def test_the_whole_top_is_right_and_other_slips_are_not_this_one(check_yaml):
    text = problem_text("spinning-top")
    assert check_yaml(text).status == "pass"
    flipped = EULER[0].replace("= m*g*l", "= -m*g*l")  # the weight's moment, sign slipped
    eq = check_yaml(text.replace(EULER[0], flipped)).equations[0]
    assert eq.verdict == "wrong"
    assert eq.diagnosis[0].kind == "sign"
    halved = EULER[0].replace("(C3 - A0)*w2*w3", "(C3 - A0)*w2*w3/2")  # half of it: no
    eq = check_yaml(text.replace(EULER[0], halved)).equations[0]
    assert eq.verdict == "wrong"
    assert all(d.kind != "missing_gyroscopic" for d in eq.diagnosis)


def test_the_expected_equation_about_the_tip_reads_without_the_pythagorean_clutter(check_yaml):
    """The reference about the tip, in body axes, holds ``l²·m·ψ'²·(sin²ψ + cos²ψ − 1)…``
    terms too long for trigsimp in its time: written with sin² + cos² = 1 it is 8 terms,
    not 16, and still the reference (it is re-derived, not edited)."""
    text = problem_text("spinning-top")
    eq = check_yaml(text.replace(EULER[0], "  - A0*w1' = m*g*l*sin(theta)*cos(phi)")).equations[0]
    assert "sin(psi)" not in eq.aim.expected and "cos(psi)" not in eq.aim.expected
    assert eq.aim.expected.count("*") < 80, eq.aim.expected


@pytest.mark.parametrize("seed", range(30))
def test_writing_sine_squares_as_one_minus_cosine_squares_is_exact(seed):
    import random

    import sympy

    from fbdcheck.feedback.explanations import fewer_squares
    from fbdcheck.field import identically_zero

    rng = random.Random(seed)
    x, y, a = sympy.symbols("x y a")
    pieces = [sympy.sin(x), sympy.cos(x), sympy.sin(y), sympy.cos(y), a, sympy.Integer(2)]
    expr = sum(
        rng.choice([-1, 1, 3]) * sympy.Mul(*(rng.choice(pieces) ** rng.randint(1, 4) for _ in "ab"))
        for _ in range(rng.randint(1, 6))
    )
    tidied = fewer_squares(expr)
    assert identically_zero(tidied - expr)
    assert len(sympy.Add.make_args(tidied)) <= len(sympy.Add.make_args(sympy.expand(expr)))


@pytest.mark.parametrize(
    ("problem", "right", "flipped", "about"),
    [
        (
            "spinning-top",
            EULER[1],
            "  - A0*w2' + (C3 - A0)*w3*w1 = -m*g*l*sin(theta)*sin(phi)",
            "O",
        ),
        (
            "torque-free-axisymmetric",
            "  - A*w1' + (C3 - A)*w2*w3 = 0",
            "  - A*w1' + (A - C3)*w2*w3 = 0",
            "C",
        ),
    ],
)
def test_the_gyroscopic_term_with_the_wrong_sign_is_named(
    check_yaml, problem, right, flipped, about
):
    text = problem_text(problem)
    assert right in text
    eq = next(e for e in check_yaml(text.replace(right, flipped)).equations if e.verdict == "wrong")
    first = eq.diagnosis[0]
    assert first.kind == "missing_gyroscopic"
    assert f"ω × (I_{about}·ω) has the wrong sign in" in first.message, first.message
