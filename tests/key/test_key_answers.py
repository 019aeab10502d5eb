"""Against a key, an answer's mistakes are only in the equations the student got wrong by
the key's physics too (the held-out trial of issue 15, D7): a correct ΣF_y rules out
"weight missing from ΣF_y" as the reason for a wrong N."""

from __future__ import annotations

from fbdcheck.check import check_file
from fbdcheck.derivation import load_key
from tests.support import PROBLEMS, problem_text


def graded(tmp_path, equations: list[str]):
    key = load_key(PROBLEMS / "rolling-disk-icr.yaml")
    text = problem_text("rolling-disk-icr").replace("F", "Ff")
    head, _, _ = text.partition("equations:\n")
    body = head + "equations:\n" + "".join(f"  - {e}\n" for e in equations)
    path = tmp_path / "student.yaml"
    path.write_text(body + "answers:\n  N: m*g\n")
    result = check_file(path, key=key)
    (answer,) = result.answers
    assert answer.verdict == "wrong"
    return result, answer


def test_a_correct_equation_rules_its_slips_out_of_an_answers_diagnosis(tmp_path):
    result, answer = graded(tmp_path, ["N = m*g*cos(beta)"])
    assert result.equations[0].verdict == "matches"
    assert not any("ΣF_y" in d.message for d in answer.diagnosis), answer.diagnosis


def test_without_that_equation_the_slip_is_still_offered(tmp_path):
    _, answer = graded(tmp_path, ["m*x'' = m*g*sin(beta) - Ff"])
    assert any("ΣF_y" in d.message for d in answer.diagnosis), answer.diagnosis
