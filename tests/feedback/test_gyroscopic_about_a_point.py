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
