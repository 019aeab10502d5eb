"""Mistakes that edit several equations at once (a velocity or gyroscopic term left out of
all of a body's equations): where they may be made from, how an answer names them, and how
the reports list a diagnosis that is not the first (a review of the one-rate change)."""

from __future__ import annotations

import io
import json

from fbdcheck.check import check_file
from fbdcheck.grading.plaintext import Text, document_text
from fbdcheck.report.jsondoc import file_document
from fbdcheck.report.markdown import render_markdown
from tests.support import problem_text

EULER = (  # the spinning top's Euler equations, then without their gyroscopic terms
    "  - A0*w1' + (C3 - A0)*w2*w3 = m*g*l*sin(theta)*cos(phi)\n"
    "  - A0*w2' + (A0 - C3)*w3*w1 = -m*g*l*sin(theta)*sin(phi)\n",
    "  - A0*w1' = m*g*l*sin(theta)*cos(phi)\n  - A0*w2' = -m*g*l*sin(theta)*sin(phi)\n",
)
# Rx solved from the top's equations without the gyroscopic terms (sympy, by the reviewer)
RX = (
    "l*m*(-A0*phi'*psi'*cos(psi - 2*theta)/4 + A0*phi'*psi'*cos(psi + 2*theta)/4 + "
    "A0*phi'*theta'*cos(psi) - A0*psi'^2*cos(psi - theta)/2 + A0*psi'^2*cos(psi + theta)/2 + "
    "A0*psi'*theta'*cos(psi - theta)/2 + A0*psi'*theta'*cos(psi + theta)/2 - "
    "A0*theta'^2*cos(psi - theta)/2 + A0*theta'^2*cos(psi + theta)/2 + "
    "g*l*m*cos(psi - 2*theta)/4 - g*l*m*cos(psi + 2*theta)/4 + "
    "l^2*m*phi'*psi'*cos(psi - 2*theta)/4 - l^2*m*phi'*psi'*cos(psi + 2*theta)/4 - "
    "l^2*m*phi'*theta'*cos(psi) + l^2*m*psi'^2*cos(psi - 3*theta)/8 + "
    "l^2*m*psi'^2*cos(psi - theta)/8 - l^2*m*psi'^2*cos(psi + theta)/8 - "
    "l^2*m*psi'^2*cos(psi + 3*theta)/8 - l^2*m*psi'*theta'*cos(psi - theta)/2 - "
    "l^2*m*psi'*theta'*cos(psi + theta)/2)/A0"
)
RX_EQUATION = "  - Rx = m*l*((cos(psi)*psi''"
NO_ANSWERS = "lint: {disable: [no-answers]}"


def checked(tmp_path, text: str):
    path = tmp_path / "p.yaml"
    path.write_text(text)
    return check_file(path)


def test_an_answer_from_euler_equations_without_their_gyroscopic_terms_is_named_so(tmp_path):
    """The force equations are right: the slip is in the moment equations, and the answer
    says so — though the edit may have been made from a force equation it leaves as it is."""
    text = problem_text("spinning-top").replace(*EULER)
    text = text.replace(NO_ANSWERS, f"answers:\n  Rx: {RX}")
    (answer,) = checked(tmp_path, text).answers
    assert answer.verdict == "wrong"
    kinds = [d.kind for d in answer.diagnosis]
    assert kinds.count("missing_gyroscopic") == 1, [d.message for d in answer.diagnosis]
    (said,) = [d.message for d in answer.diagnosis if d.kind == "missing_gyroscopic"]
    assert "missing from the equations of top (Euler's" in said  # whole, with no empty term


def test_a_force_equation_is_not_blamed_on_an_edit_of_the_moment_equations(tmp_path):
    """Rx solved from the wrong Euler equations is wrong, but no slip of the force equation:
    an edit elsewhere changes the solution, which explains nothing about this equation."""
    text = problem_text("spinning-top").replace(*EULER)
    at = text.index(RX_EQUATION)
    end = text.index("\n", at)
    text = text[:at] + f"  - Rx = {RX}" + text[end:]
    rx = next(e for e in checked(tmp_path, text).equations if e.text.startswith("Rx ="))
    assert rx.verdict == "wrong"
    assert "gyroscopic" not in rx.message and rx.target == "top: forces along x"


def test_a_second_slip_of_a_pair_is_in_the_message_not_another_reading(tmp_path):
    text = problem_text("rolling-disk-icr").replace(
        "3/2*m*R^2*theta'' = m*g*R*sin(beta)", "1/2*m*R^2*theta'' = -m*g*R*sin(beta)"
    )
    result = checked(tmp_path, text)
    wrong = next(e for e in result.equations if e.verdict == "wrong")
    assert [d.kind for d in wrong.diagnosis][:2] == ["sign", "parallel_axis"]
    assert "; and the moment of inertia about ICR" in wrong.message
    stream = io.StringIO()
    render_markdown([result], stream)
    markdown = stream.getvalue()
    document = json.loads(json.dumps(file_document(result)))
    gradescope = Text()
    document_text(document, gradescope)
    plain = gradescope.text()
    for report in (markdown, plain):
        assert "or perhaps" not in report and "expected" in report


def test_a_moment_equation_about_another_point_may_aim_at_an_edit_of_the_force_rows(tmp_path):
    """ΣM_A of the ladder without the ω² part of a_C combines the force equations: the
    body-wide centripetal edit explains it (a review of the same-kind rule)."""
    text = problem_text("ladder-icr").replace(
        "  - m*g*L/2*cos(theta) = -m*L^2/3*theta''",
        "  - -L*sin(theta)*NB + m*g*L/2*cos(theta) = "
        "m*L^2/4*(sin(theta)^2 - cos(theta)^2)*theta'' - m*L^2/12*theta''",
    )
    wrong = next(e for e in checked(tmp_path, text).equations if e.verdict == "wrong")
    assert wrong.diagnosis[0].kind == "missing_centripetal", wrong.message


def test_an_equation_divided_by_the_mass_keeps_its_slip(tmp_path):
    """An exact reading at a symbol's scale (÷m) stays the diagnosis: not replaced by a slip
    along a direction [1, tan(beta)] of the student's own (a review of a withdrawn change)."""
    right = "  - m*x'' = m*g*sin(beta) - k*(x - l0) - c*x'"
    for slip, kind in [
        ("  - x'' = -k*(x - l0)/m - c*x'/m", "missing_force"),
        ("  - x'' = g*cos(beta) - k*(x - l0)/m - c*x'/m", "component"),
        ("  - x'' = g - k*(x - l0)/m - c*x'/m", "mass_for_weight"),
    ]:
        text = problem_text("spring-mass-incline-damped").replace(right, slip)
        wrong = checked(tmp_path, text).equations[0]
        assert wrong.diagnosis[0].kind == kind and "along [" not in wrong.message, wrong.message
