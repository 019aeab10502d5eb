"""Consistent advice (issue 15, finding 3): a diagnosis never contradicts the equation it is
about ("add its term -N" to an equation with N, "flip the sign of T*r" in one without T) nor
the student's correct equations (a slip they demonstrably did not make)."""

from __future__ import annotations

import re

import pytest

from fbdcheck.check import check_file
from fbdcheck.feedback import explain
from tests.support import PROBLEMS, problem_text
from tests.support.benchmarks import diagnoses

ADDS = {"missing_force", "missing_couple"}  # "add its term …": the term is not there
EDITS = {"sign", "extra_force"}  # "flip the sign of its term", "remove its term": it is there


def names(text: str) -> set[str]:
    return set(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", text))


@pytest.mark.parametrize("name", ["rolling-disk-icr", "atwood-massive-pulley", "cart-pendulum"])
def test_no_advice_contradicts_the_equation_it_is_about(name):
    """Every generated single and two-slip equation of these problems (benchmarks/
    diagnoses.py): a term to add holds an unknown force the equation lacks, a term to
    change one it has."""
    judge = diagnoses.judge_for(PROBLEMS / f"{name}.yaml")
    unknowns = {str(u) for u in judge.mech.model.unknowns}
    made = [*diagnoses.single_slips(judge), *diagnoses.two_slips(judge, 12)]
    checked = 0
    for _, residual, _ in made:
        text = diagnoses.student_text(residual)
        verdict = judge.equation(1, diagnoses.parsed(judge, text))
        if verdict.verdict != "wrong":
            continue
        written = names(text) & unknowns
        for d in explain(verdict, judge).diagnosis:
            forces = names(d.term) & unknowns
            if not forces:
                continue
            checked += 1
            if d.kind in ADDS:
                assert not forces <= written, (text, d.message)
            if d.kind in EDITS:
                assert forces & written, (text, d.message)
    assert checked > 5


def disk(tmp_path, *equations: str):
    text = re.sub(
        r"equations:\n(  - .*\n)+",
        "equations:\n" + "".join(f"  - {e}\n" for e in equations),
        problem_text("rolling-disk-icr"),
    )
    path = tmp_path / "disk.yaml"
    path.write_text(re.sub(r"answers:\n(  .*\n)+", "", text))
    return check_file(path).equations


def test_a_slip_the_students_correct_equations_rule_out_is_not_named(tmp_path):
    """``m*g*sin(beta) - F = 2*m*R*theta''`` lies in the span of the reference with friction's
    sign flipped in ΣF_x — but not if the student's own ΣF_x is right."""
    wrong = "m*g*sin(beta) - F = 2*m*R*theta''"
    (alone,) = disk(tmp_path, wrong)
    assert alone.verdict == "wrong" and alone.diagnosis[0].kind == "sign"
    right = ["m*x'' = m*g*sin(beta) - F", "3/2*m*R^2*theta'' = m*g*R*sin(beta)"]
    for order in ([wrong, *right], [*right, wrong]):  # later correct equations count too
        judged = {e.text: e for e in disk(tmp_path, *order)}
        assert [judged[r].verdict for r in right] == ["matches", "matches"]
        assert [d.kind for d in judged[wrong].diagnosis] == ["reference"], judged[wrong].message


def test_a_slip_consistent_with_the_correct_equations_is_still_named(tmp_path):
    """The student's right ΣF_y says nothing against a sign slip in ΣF_x."""
    eqs = {e.text: e for e in disk(tmp_path, "m*x'' = m*g*sin(beta) + F", "N = m*g*cos(beta)")}
    assert eqs["N = m*g*cos(beta)"].verdict == "matches"
    assert eqs["m*x'' = m*g*sin(beta) + F"].diagnosis[0].kind == "sign"
