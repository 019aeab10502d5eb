"""A wrong answer is explained only by mistakes in the equations the student got wrong
(issue 15, finding 4): a slip in ΣF_y is not offered when the student's ΣF_y is correct,
alone or as part of a combination they wrote; with no equations the search is as before.
"""

from __future__ import annotations

from pathlib import Path

from fbdcheck.check import check_file
from fbdcheck.derivation import derive_file
from tests.support import problem_text

ROD = problem_text("rod-released-horizontal").replace("  Oy: m*g/4", "  Oy: -3*m*g/4")
FORCES_Y = "  - Oy - m*g = m*L/2*theta''\n"
WEIGHT_MISSING = "weight is missing from ΣF_y"


def diagnosis(tmp_path: Path, text: str) -> tuple[str, list[str]]:
    path = tmp_path / "rod.yaml"
    path.write_text(text)
    oy = next(a for a in check_file(path).answers if a.quantity == "Oy")
    return oy.verdict, [d.message for d in oy.diagnosis]


def equations_replaced(*lines: str) -> str:
    head, rest = ROD.split("equations:\n", 1)
    return head + "equations:\n" + "".join(lines) + "answers:\n" + rest.split("answers:\n", 1)[1]


def test_a_correct_force_equation_takes_its_slip_out_of_the_answers_diagnosis(tmp_path):
    assert FORCES_Y in ROD
    verdict, messages = diagnosis(tmp_path, ROD)
    assert verdict == "wrong" and not any(WEIGHT_MISSING in m for m in messages)


def test_with_no_equations_the_answers_mistakes_are_as_before(tmp_path):
    verdict, messages = diagnosis(tmp_path, equations_replaced())
    assert verdict == "wrong" and any(WEIGHT_MISSING in m for m in messages)


def test_a_wrong_force_equation_keeps_its_slip(tmp_path):
    wrong = ROD.replace(FORCES_Y, "  - Oy = m*L/2*theta''\n")  # the weight left out
    verdict, messages = diagnosis(tmp_path, wrong)
    assert verdict == "wrong" and any(WEIGHT_MISSING in m for m in messages)


def test_a_combination_of_correct_equations_accounts_for_the_force_equation(tmp_path):
    combined = equations_replaced(
        "  - Ox = 0\n",
        "  - Ox + Oy - m*g = m*L/2*theta''\n",  # ΣF_x + ΣF_y: with Ox = 0 it gives ΣF_y
        "  - -m*g*L/2 = m*L^2/3*theta''\n",
    )
    verdict, messages = diagnosis(tmp_path, combined)
    assert verdict == "wrong" and not any(WEIGHT_MISSING in m for m in messages)
    alone = equations_replaced("  - Ox + Oy - m*g = m*L/2*theta''\n")  # does not give ΣF_y
    assert any(WEIGHT_MISSING in m for m in diagnosis(tmp_path, alone)[1])


def test_the_judge_filters_by_the_verdicts_it_is_given(tmp_path):
    path = tmp_path / "rod.yaml"
    path.write_text(ROD)
    _, judge = derive_file(path, 5.0, "0", "exact", False)
    assert judge is not None
    verdicts = [judge.equation(i, p) for i, p in enumerate(judge.mech.model.equations, 1)]
    quantity, value = next((q, v) for q, v in judge.mech.model.answers if q.text == "Oy")
    everything = judge.answer(quantity, value)
    theirs = judge.answer(quantity, value, verdicts)
    assert everything.verdict == theirs.verdict == "wrong"
    assert [(m.kind, m.subject) for m in everything.mistakes] == [("missing_force", "weight")]
    assert not any(judge.mech.reference[m.row].label.endswith("along y") for m in theirs.mistakes)
