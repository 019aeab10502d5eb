"""The parts behind Judge, used on their own, give Judge's verdicts (and catch the same errors)."""

from __future__ import annotations

import pytest
import sympy

from fbdcheck.expressions import parse_equation, parse_expression
from fbdcheck.load import InputInvalid, Scalar, parse_yaml, read_problem_file
from fbdcheck.mechanics import build_model, derive
from fbdcheck.mechanics.model import Parsed
from fbdcheck.scene import build_scene
from fbdcheck.verdicts import Judge
from fbdcheck.verdicts.answers import AnswerJudge
from fbdcheck.verdicts.equations import EquationJudge
from fbdcheck.verdicts.memo import StageMemo
from fbdcheck.verdicts.references import PreparedReference, at_state, clear_denominators
from fbdcheck.verdicts.search import MistakeSearch
from fbdcheck.verdicts.sufficiency import Sufficiency
from fbdcheck.verdicts.work import working_forces
from tests.support import PROBLEMS, problem_text

SHIPPED = ["rolling-disk-icr", "unbalanced-wheel", "block-rough-incline", "spinning-top"]


def mechanics(name: str):
    return derive(build_model(build_scene(read_problem_file(PROBLEMS / f"{name}.yaml"))))


def student(text: str, mech) -> Parsed:
    """A student's equation, parsed in the scene's namespace."""
    lhs, rhs = parse_equation(text, mech.model.namespace)
    return Parsed(Scalar(text, 1, 1), lhs, rhs)


def summary(v) -> tuple:
    return (v.verdict, v.proportional_to, v.involved, v.reason, v.kinematic, v.first_integral)


@pytest.mark.parametrize("name", SHIPPED)
def test_prepared_reference_and_equation_part_give_judges_verdicts(name):
    mech = mechanics(name)
    judge = Judge(mech)
    prepared = PreparedReference(mech)
    part = EquationJudge(prepared)
    assert prepared.reference == judge.reference and prepared.labels == judge.labels
    for i, parsed in enumerate(mech.model.equations, 1):
        alone, through = part.equation(i, parsed), judge.equation(i, parsed)
        assert summary(alone) == summary(through), parsed.text
        assert alone.correct, (parsed.text, alone.verdict, alone.reason)


def test_a_wrong_equation_is_wrong_through_the_parts_and_explained():
    mech = mechanics("rolling-disk-icr")
    prepared = PreparedReference(mech)
    wrong = student("m*x'' = m*g*sin(beta) + F", mech)  # the friction's sign flipped
    verdict = EquationJudge(prepared).equation(1, wrong)
    assert verdict.verdict == "wrong" and not verdict.correct
    assert summary(verdict) == summary(Judge(mech).equation(1, wrong))
    targets = list(range(len(prepared.reference)))
    found = MistakeSearch(prepared).explanations(verdict.row, targets)
    assert [(m.kind, m.subject) for m in found] == [
        (m.kind, m.subject) for m in Judge(mech).explanations(verdict.row, targets)
    ]
    assert any(m.kind == "sign" and m.subject == "friction" for m in found)


def test_eq8_about_the_icr_of_an_unbalanced_wheel_stays_wrong():
    mech = mechanics("unbalanced-wheel")
    prepared = PreparedReference(mech)
    part = EquationJudge(prepared)
    for i, parsed in enumerate(mech.model.equations, 1):
        assert part.equation(i, parsed).correct
    nonsense = student("N = 0", mech)
    assert part.equation(1, nonsense).verdict == "wrong"


def test_a_vacuous_and_an_unparsed_equation_through_the_parts():
    mech = mechanics("rolling-disk-icr")
    part = EquationJudge(PreparedReference(mech))
    assert part.equation(1, student("m = m", mech)).verdict == "vacuous"
    broken = Parsed(Scalar("m*x'' = ", 3, 5), error=None)
    broken.error = broken.source.error("expected an expression")
    assert part.equation(1, broken).verdict == "unparsed"


def test_answers_through_the_parts():
    mech = mechanics("rolling-disk-icr")
    prepared = PreparedReference(mech)
    answers = AnswerJudge(prepared, lambda: MistakeSearch(prepared))
    judge = Judge(mech)
    for quantity, value in mech.model.answers:
        alone, through = answers.answer(quantity, value), judge.answer(quantity, value)
        assert alone.verdict == through.verdict == "correct"
    quantity, value = mech.model.answers[0]  # x'' = 2/3*g*sin(beta)
    given = parse_expression("g*sin(beta)", mech.model.namespace)
    wrong = Parsed(Scalar("g*sin(beta)", 1, 1), given)
    result = answers.answer(quantity, wrong)
    assert result.verdict == "wrong"
    assert sympy.simplify(result.expected - value.lhs) == 0


def test_sufficiency_and_work_through_the_parts():
    mech = mechanics("rolling-disk-icr")
    prepared = PreparedReference(mech)
    judge = Judge(mech)
    verdicts = [judge.equation(i, p) for i, p in enumerate(mech.model.equations, 1)]
    sufficiency = Sufficiency(prepared)
    assert sufficiency.undetermined(verdicts) == judge.undetermined(verdicts) == []
    free = sufficiency.undetermined(verdicts[:1])
    assert free and free == judge.undetermined(verdicts[:1])
    assert sufficiency.reference_undetermined() == []
    assert working_forces(prepared) == judge.working_forces() == []  # rolling: no work


def test_the_facade_delegates_and_shares_its_time_limit():
    judge = Judge(mechanics("rolling-disk-icr"), time_limit=2.0)
    assert judge.prepared.tester is judge.tester and judge.search.prepared is judge.prepared
    judge.time_limit = 0.5
    assert judge.equations.time_limit == judge.answers.time_limit == 0.5
    assert judge.sufficiency.time_limit == 0.5
    assert judge.mode == "exact" and judge.seed == "0"


def test_the_memo_for_later_stages_is_explicit():
    judge = Judge(mechanics("rolling-disk-icr"))
    assert isinstance(judge.memo, StageMemo) and judge.memo == {}
    made = []
    for _ in range(2):
        judge.memo.remember(("reference text", 0), lambda: made.append(1) or "text")
    assert made == [1] and judge.memo[("reference text", 0)] == "text"


def test_an_unknown_mode_and_a_fixed_instant_are_refused_by_the_references():
    mech = mechanics("rolling-disk-icr")
    with pytest.raises(ValueError, match="unknown mode 'guess'; expected one of fast, exact"):
        PreparedReference(mech, mode="guess")
    text = problem_text("rolling-disk-icr") + "instant: {x: 0}\n"
    fixed = derive(build_model(build_scene(parse_yaml(text))))
    with pytest.raises(InputInvalid, match="fixed by a constraint"):
        PreparedReference(fixed)


def test_preparing_clears_denominators_and_keeps_sines_of_rational_angles():
    n = sympy.Symbol("N", real=True)
    m = sympy.Symbol("m", positive=True)
    assert clear_denominators(m / n - 1, [n]) == (m - n, ["N ≠ 0"])
    q = sympy.Symbol("q", real=True)
    kept = at_state(sympy.sin(q), {q: sympy.pi / 5})
    assert kept.func is sympy.sin and kept.args[0] == sympy.pi / 5


def test_denominators_are_cleared_in_every_equation_that_shares_a_clean_term():
    """The subexpressions found free of unknowns in denominators are remembered across
    equations (a file's equations share their terms); an equation with an unknown in a
    denominator is cleared however much of it was seen before, and an equation found to
    have one leaves nothing remembered that would hide it."""
    n, x = sympy.Symbol("N", real=True), sympy.Symbol("x", real=True)
    m = sympy.Symbol("m", positive=True)
    shared = m * sympy.sin(x) ** 2 * (x + 1)  # a term, kept whole in the sums below
    clean: set[sympy.Basic] = set()
    assert clear_denominators(shared - m, [n], clean) == (shared - m, [])
    assert shared in clean
    for _ in range(2):
        assert clear_denominators(shared + m / n, [n], clean)[1] == ["N ≠ 0"]
    assert clear_denominators((shared + m / n) * x, [n], clean)[1] == ["N ≠ 0"]
    assert clear_denominators(shared * n - m / x, [n], clean)[1] == []  # 1/x: no unknown


def test_a_damped_springs_work_is_its_dampers():
    """The spring part of a damped spring is in V: what does work is its damper (the
    energy feedback said "spring mount does work")."""
    prepared = PreparedReference(mechanics("spring-mass-damper"))
    assert working_forces(prepared) == ["the damping of spring mount"]
