"""Diagnoses of wrong equations and answers (issue 5): each kind comes back, correct
equations never get one, and an equation that is no single mistake is not forced into one."""

import json

import pytest

from fbdcheck.feedback import explain
from fbdcheck.feedback.wording import KINDS
from tests.support import PROBLEMS, sampled, thorough
from tests.support.benchmarks import CASES, diagnoses, load_judge, parsed, scene_sources

cases = diagnoses.cases

SHIPPED = sorted(PROBLEMS.glob("*.yaml"))


@pytest.fixture(scope="module")
def generated():
    """Every generated mistake of every shipped problem (every other one in the quick run),
    checked (benchmarks/diagnoses.py)."""
    return {path: list(cases(path)) for path in sampled(SHIPPED, 2)}


@pytest.mark.parametrize("path", sampled(SHIPPED, 2), ids=lambda p: p.stem)
def test_every_generated_mistake_is_diagnosed_with_its_kind(generated, path):
    """Each candidate mistake of each reference equation, written as a student would (scaled,
    rearranged), comes back with its kind among the diagnoses."""
    made = generated[path]
    assert made, "no mistakes could be made for this problem"
    missed = [(kind, text, kinds) for _, (kind,), text, kinds, *_ in made if kind not in kinds]
    assert not missed
    kinds = {kind for _, (kind,), *_ in made}
    assert kinds <= set(KINDS)
    if path.stem != "torque-free-axisymmetric":  # no forces there: nothing to leave out
        assert {"sign", "missing_force"} <= kinds


@pytest.mark.skipif(not thorough(), reason="needs every problem: the full run (ci profile)")
def test_the_generated_table_covers_every_equation_kind(generated):
    made = {kind for group in generated.values() for _, (kind,), *_ in group}
    expected = set(KINDS) - {"dimension", "rounding", "energy", "diagram", "reference"}
    expected -= {"friction_not_impending"}  # no edit of a reference equation: an extra one
    # a motion stated against the slip: no shipped problem has one (tests/feedback/problems/
    # billiard-topspin.yaml does, tests/feedback/test_new_kinds.py)
    expected -= {"friction_direction"}
    assert expected <= made, expected - made


# (problem, text in the file, a student's mistaken version, the kind that must come back)
HAND_WRITTEN = [
    ("rolling-disk-icr", "m*x'' = m*g*sin(beta) - F", "m*x'' = m*g*sin(beta) + F", "sign"),
    ("rolling-disk-icr", "N = m*g*cos(beta)", "N = m*cos(beta)", "mass_for_weight"),
    ("rolling-disk-icr", "N = m*g*cos(beta)", "N = m*g", "mass_for_weight"),
    (
        "rolling-disk-icr",
        "3/2*m*R^2*theta'' = m*g*R*sin(beta)",
        "1/2*m*R^2*theta'' = m*g*R*sin(beta)",
        "parallel_axis",
    ),
    ("rolling-disk-icr", "m*x'' = m*g*sin(beta) - F", "m*x'' = m*g*sin(beta)", "missing_force"),
    ("rolling-disk-icr", "m*x'' = m*g*sin(beta) - F", "m*x'' = m*g*cos(beta) - F", "component"),
    (
        "block-rough-incline",
        "m*x'' = m*g*sin(beta) - mu*N",
        "m*x'' = m*g*sin(beta) - mu*m*g",
        "weight_for_normal",
    ),
    (
        "ballistic-pendulum",
        "Ox - Px = M*w*L/2",
        "mb*v0 = mb*w*d + M*w*L/2",
        "external_impulse",
    ),
    (
        "unbalanced-wheel",
        "(J + m*(R^2 + e^2 + 2*R*e*cos(theta)))*theta'' - m*R*e*sin(theta)*theta'^2",
        "(J + m*(R^2 + e^2 + 2*R*e*cos(theta)))*theta''",
        "icr_misuse",
    ),
    (
        "unbalanced-wheel",
        "F = m*(R*theta'' + e*cos(theta)*theta'' - e*sin(theta)*theta'^2)",
        "F = m*(R*theta'' + e*cos(theta)*theta'')",
        "missing_centripetal",
    ),
    (
        "rod-pinned",
        "-m*g*L/2*sin(theta) = m*L^2/3*theta''",
        "-m*g*L/2*sin(theta) = m*L^2/12*theta''",
        "parallel_axis",
    ),
    (
        "rod-pinned",
        "-m*g*L/2*sin(theta) = m*L^2/3*theta''",
        "-m*g*L/2*cos(theta) = m*L^2/3*theta''",
        "moment_arm",
    ),
    (
        "double-pendulum-rods",
        "-m*g*L/2*sin(theta2) = m*L^2/3*theta2'' + m*L^2/2*(cos(theta2 - theta1)*theta1'' "
        "+ sin(theta2 - theta1)*theta1'^2)",
        "-m*g*L/2*sin(theta2) = m*L^2/3*theta2''",
        "missing_transport_term",
    ),
    ("bead-rotating-hoop", "N2 = 2*m*Omega*R*cos(theta)*theta'", "N2 = 0", "missing_coriolis"),
    (
        "torque-free-axisymmetric",
        "A*w1' + (C3 - A)*w2*w3 = 0",
        "A*w1' = 0",
        "missing_gyroscopic",
    ),
    ("atwood-massive-pulley", "m1*y1'' = m1*g - T1", "m1*y1'' = m1*g - T1 + T2", "extra_force"),
    (
        "atwood-massive-pulley",
        "r*T1 - r*T2 = M*r^2/2*theta''",
        "r*T1 - r*T2 = 0",
        "missing_inertia",
    ),
    ("driven-wheel", "1/2*m*R^2*theta'' = tau - F*R", "1/2*m*R^2*theta'' = -F*R", "missing_couple"),
    (
        "rolling-disk-center",
        "1/2*m*R^2*theta'' = F*R",
        "1/2*m*R^2*theta'' = -F*R",
        "sign",
    ),
]


@pytest.mark.parametrize("problem,old,new,kind", HAND_WRITTEN, ids=lambda x: str(x)[:40])
def test_hand_written_mistakes_get_their_kind(variant, problem, old, new, kind):
    result = variant(problem, old, new)
    wrong = [e for e in result.equations if e.verdict == "wrong"]
    assert len(wrong) == 1, [(e.text, e.verdict) for e in result.equations]
    kinds = [d.kind for d in wrong[0].diagnosis]
    assert kind in kinds, (kinds, wrong[0].message)
    assert wrong[0].message.startswith("wrong: ")


def test_icr_misuse_says_why_and_when(variant):
    result = variant(
        "unbalanced-wheel",
        "(J + m*(R^2 + e^2 + 2*R*e*cos(theta)))*theta'' - m*R*e*sin(theta)*theta'^2",
        "(J + m*(R^2 + e^2 + 2*R*e*cos(theta)))*theta''",
    )
    message = next(
        d.message for e in result.equations for d in e.diagnosis if d.kind == "icr_misuse"
    )
    assert "ΣM_ICR = I_ICR·α holds only when that term vanishes" in message
    assert "not along the line to the centre of mass" in message
    assert "theta'" in message and "sin(theta)" in message  # the missing m*R*e*sin(theta)*theta'^2


def test_messages_use_the_students_symbols_and_name_the_concept(variant):
    result = variant(
        "double-pendulum-rods",
        "m*L^2/3*theta2'' + m*L^2/2*(cos(theta2 - theta1)*theta1'' "
        "+ sin(theta2 - theta1)*theta1'^2)",
        "m*L^2/3*theta2''",
    )
    (wrong,) = [e for e in result.equations if e.verdict == "wrong"]
    text = " ".join(d.message for d in wrong.diagnosis)
    assert "holds only about the centre of mass or a valid instantaneous centre" in text
    # the concept, named and written out (not a section of one course's notes)
    assert "ΣM_Q = I_C·α + m·r_QC × a_C, which holds about every point Q" in text
    assert "moments about any point" in text and "theta1''" in text


def test_a_wrong_equation_that_is_no_single_mistake_gets_no_invented_one(variant):
    result = variant("rolling-disk-icr", "m*x'' = m*g*sin(beta) - F", "m*x'' = 7*F")
    (wrong,) = [e for e in result.equations if e.verdict == "wrong"]
    assert [d.kind for d in wrong.diagnosis] == ["reference"]
    assert "looks aimed at" in wrong.message


def test_an_edit_elsewhere_that_merely_zeroes_a_term_explains_nothing(variant):
    """Dropping the weight from the moment equation makes theta'' = 0, which would 'satisfy'
    a force equation with a wrong theta'' term: not an explanation of that force equation."""
    result = variant(
        "ladder-icr",
        "NB = m*L/2*(-sin(theta)*theta''",
        "NB = m*L/2*(sin(theta)*theta''",
    )
    (wrong,) = [e for e in result.equations if e.verdict == "wrong"]
    assert wrong.target == "ladder: forces along x"
    assert "missing_force" not in [d.kind for d in wrong.diagnosis]


def test_correct_equations_never_receive_a_diagnosis():
    """Every correct case of the labelled corpus (816 equations over 29 scenes)."""
    sources = scene_sources()
    by_scene: dict[str, list] = {}
    for case in json.loads(CASES.read_text()):
        if case["truth"] == "correct":
            by_scene.setdefault(case["scene"], []).append(case)
    checked = 0
    for scene, group in by_scene.items():
        judge = load_judge(sources[scene])
        for case in group:
            verdict = judge.equation(1, parsed(judge, case["equation"]))
            if verdict.correct:
                assert explain(verdict, judge).diagnosis == [], case
                checked += 1
    assert checked > 700


def test_shipped_problems_have_no_diagnoses_and_consistent_units():
    from fbdcheck.check import check_file

    for path in SHIPPED:
        result = check_file(path)
        assert all(not e.diagnosis for e in result.equations), path
        assert not any(p.startswith("units:") for p in result.problems), path


def test_a_wrong_answer_is_diagnosed(check_yaml):
    # the friction's sign flipped in the student's ΣF_x too: an answer is explained only by
    # mistakes in the equations the student got wrong (tests/verdicts/test_answer_mistakes.py)
    text = (PROBLEMS / "rolling-disk-icr.yaml").read_text()
    text = text.replace("F: m*g*sin(beta)/3", "F: -m*g*sin(beta)/3")
    result = check_yaml(text.replace("m*x'' = m*g*sin(beta) - F", "m*x'' = m*g*sin(beta) + F"))
    (answer,) = [a for a in result.answers if a.verdict == "wrong"]
    kinds = [d.kind for d in answer.diagnosis]
    assert "sign" in kinds
    assert all(d.message.startswith("this is what you get if") for d in answer.diagnosis)


def test_a_right_answer_has_no_diagnosis_and_an_unexplained_one_none(variant):
    result = variant("rolling-disk-icr", "F: m*g*sin(beta)/3", "F: 5*m*g")
    (answer,) = [a for a in result.answers if a.verdict == "wrong"]
    assert answer.diagnosis == []
    assert all(a.diagnosis == [] for a in result.answers if a.verdict == "correct")
