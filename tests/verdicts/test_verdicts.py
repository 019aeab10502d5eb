"""Verdicts on real problems: correct rearrangements accepted, typical mistakes rejected."""

import pytest

from fbdcheck.check import check_file
from tests.support import PROBLEMS


def verdicts(result):
    return [e.verdict for e in result.equations]


@pytest.mark.parametrize("path", sorted(PROBLEMS.glob("*.yaml")), ids=lambda p: p.stem)
def test_shipped_problems_pass(path):
    result = check_file(path)
    assert result.status == "pass", [(e.text, e.message) for e in result.equations]
    assert result.undetermined == [] and all(a.verdict == "correct" for a in result.answers)


# (problem, correct text, mistaken text, the reference equation it should have matched)
WRONG_VARIANTS = [
    # sign errors
    (
        "rolling-disk-icr",
        "m*x'' = m*g*sin(beta) - F",
        "m*x'' = m*g*sin(beta) + F",
        "disk: forces along x",
    ),
    ("yo-yo", "1/2*m*r^2*theta'' = T*r", "1/2*m*r^2*theta'' = -T*r", "yoyo: moments about C"),
    ("ladder-icr", "NB = m*L/2*(-sin(theta)", "NB = m*L/2*(sin(theta)", "ladder: forces along x"),
    # I_C used about another point (parallel-axis term missing)
    ("rolling-hoop-contact", "2*m*R^2*theta''", "m*R^2*theta''", "hoop: moments about P"),
    ("rod-pinned", "= m*L^2/3*theta''", "= m*L^2/12*theta''", "rod: moments about O"),
    ("rolling-disk-icr", "3/2*m*R^2*theta''", "1/2*m*R^2*theta''", "disk: moments about ICR"),
    # missing centripetal term
    (
        "rod-pinned",
        "Ox = m*L/2*(cos(theta)*theta'' - sin(theta)*theta'^2)",
        "Ox = m*L/2*cos(theta)*theta''",
        "rod: forces along x",
    ),
    (
        "ladder-icr",
        "NA - m*g = m*L/2*(cos(theta)*theta'' - sin(theta)*theta'^2)",
        "NA - m*g = m*L/2*cos(theta)*theta''",
        "ladder: forces along y",
    ),
    # missing force
    ("yo-yo", "m*y'' = m*g - T", "m*y'' = m*g", "yoyo: forces along y"),
    (
        "block-rough-incline",
        "m*x'' = m*g*sin(beta) - mu*N",
        "m*x'' = m*g*sin(beta)",
        "block: forces along x",
    ),
    (
        "disk-rolling-with-slip",
        "1/2*m*R^2*theta'' = mu*N*R",
        "1/2*m*R^2*theta'' = 0",
        "disk: moments about C",
    ),
    # EQ 8 used where it fails: the unbalanced wheel misses m*R*e*sin(theta)*theta'^2
    ("unbalanced-wheel", " - m*R*e*sin(theta)*theta'^2\n", "\n", "wheel: moments about P"),
    # a couple left out
    ("driven-wheel", "= tau - F*R", "= -F*R", "wheel: moments about C"),
    # mass for weight
    ("rolling-disk-center", "N - m*g*cos(beta) = 0", "N - m*cos(beta) = 0", "disk: forces along y"),
    # the released rod's instant equation is not right in general
    (
        "rod-pinned",
        "Oy - m*g = m*L/2*(sin(theta)*theta'' + cos(theta)*theta'^2)",
        "Oy - m*g = m*L/2*theta''",
        "rod: forces along y",
    ),
]


@pytest.mark.parametrize(("problem", "old", "new", "target"), WRONG_VARIANTS)
def test_wrong_variants_are_rejected_and_named(variant, problem, old, new, target):
    result = variant(problem, old, new)
    wrong = [e for e in result.equations if e.verdict == "wrong"]
    assert len(wrong) == 1, [(e.text, e.verdict) for e in result.equations]
    assert wrong[0].target == target
    assert result.status == "fail" and result.exit_code == 1


# (problem, correct text, an equivalent text, expected verdict)
CORRECT_VARIANTS = [
    ("rolling-disk-icr", "N = m*g*cos(beta)", "m*g*cos(beta)/N = 1", "matches"),
    ("rolling-disk-icr", "N = m*g*cos(beta)", "2*N - 2*m*g*cos(beta) = 0", "matches"),
    ("rolling-disk-icr", "m*x'' = m*g*sin(beta) - F", "x'' = g*sin(beta) - F/m", "matches"),
    ("rolling-disk-icr", "m*x'' = m*g*sin(beta) - F", "m*R*theta'' + F = m*g*sin(beta)", "matches"),
    # moments about C when the declared point is the ICR: correct, a combination
    (
        "rolling-disk-icr",
        "3/2*m*R^2*theta'' = m*g*R*sin(beta)",
        "1/2*m*R^2*theta'' = F*R",
        "combination",
    ),
    # the sum of two equations
    ("yo-yo", "m*y'' = m*g - T", "m*y'' + 1/2*m*r*theta'' = m*g", "combination"),
    # Greek letters and ** spelling
    (
        "rod-pinned",
        "-m*g*L/2*sin(theta) = m*L^2/3*theta''",
        "-m*g*L/2*sin(θ) = m*L**2/3*θ''",
        "matches",
    ),
    # sin(theta + pi/2) is cos(theta)
    (
        "rod-pinned",
        "Ox = m*L/2*(cos(theta)*theta''",
        "Ox = m*L/2*(sin(theta + pi/2)*theta''",
        "matches",
    ),
    # a couple adds the same moment about every point: moments about P
    ("driven-wheel", "1/2*m*R^2*theta'' = tau - F*R", "3/2*m*R^2*theta'' = tau", "combination"),
    # the ICR equation about the contact point for a uniform disk (EQ 8 holds there)
    (
        "rolling-disk-center",
        "1/2*m*R^2*theta'' = F*R",
        "3/2*m*R^2*theta'' = m*g*R*sin(beta)",
        "combination",
    ),
]


@pytest.mark.parametrize(("problem", "old", "new", "verdict"), CORRECT_VARIANTS)
def test_correct_rearrangements_are_accepted(variant, problem, old, new, verdict):
    result = variant(problem, old, new)
    changed = next(e for e in result.equations if e.text.startswith(new.split("=")[0].strip()))
    assert changed.verdict == verdict, changed.message
    assert result.status == "pass"


def test_rational_rearrangement_states_its_assumption(variant):
    result = variant("rolling-disk-icr", "N = m*g*cos(beta)", "m*g*cos(beta)/N = 1")
    assert "assumes N ≠ 0" in result.equations[1].message


def test_combination_names_the_equations_it_combines(variant):
    result = variant(
        "rolling-disk-icr", "3/2*m*R^2*theta'' = m*g*R*sin(beta)", "1/2*m*R^2*theta'' = F*R"
    )
    message = result.equations[2].message
    assert "disk: forces along x" in message and "disk: moments about ICR" in message


def test_missing_equation_names_the_free_unknowns(variant):
    result = variant("rolling-disk-icr", "  - N = m*g*cos(beta)\n", "")
    assert result.undetermined == ["N"] and result.status == "fail"


def test_vacuous_and_kinematic_equations(variant):
    result = variant(
        "rolling-disk-icr",
        "  - N = m*g*cos(beta)\n",
        "  - N = m*g*cos(beta)\n  - m*g = m*g\n  - x' = R*theta'\n  - x = -R*theta\n",
    )
    assert verdicts(result)[1:5] == ["matches", "vacuous", "matches", "wrong"]
    assert result.equations[3].target == "constraints"


def test_position_form_of_a_velocity_constraint_is_undecided_not_wrong(variant):
    result = variant("yo-yo", "  - m*y'' = m*g - T\n", "  - m*y'' = m*g - T\n  - y = r*theta\n")
    assert result.equations[1].verdict == "undecided"
    assert "constant of integration" in result.equations[1].message


def test_nonlinear_and_opaque_equations_are_undecided_never_wrong(variant):
    result = variant(
        "rolling-disk-icr",
        "  - N = m*g*cos(beta)\n",
        "  - N = m*g*cos(beta)\n  - N^2 = (m*g*cos(beta))^2\n  - abs(N) = m*g*cos(beta)\n",
    )
    assert verdicts(result)[2:4] == ["undecided", "undecided"]
    assert "not linear" in result.equations[2].message


def test_numbers_for_given_values(check_yaml):
    text = (
        (PROBLEMS / "block-rough-incline.yaml")
        .read_text()
        .replace("g: m/s^2", "g: {unit: m/s^2, value: 9.81}")
        .replace("N = m*g*cos(beta)", "N = 9.81*m*cos(beta)")
    )
    result = check_yaml(text)
    assert result.equations[1].verdict == "matches"
    assert "given values" in result.equations[1].message
    wrong = check_yaml(text.replace("9.81*m", "9.8*m"))
    assert wrong.equations[1].verdict == "wrong"


def test_decimal_answers_within_tolerance(check_yaml):
    base = (
        (PROBLEMS / "yo-yo.yaml").read_text().replace("g: m/s^2", "g: {unit: m/s^2, value: 9.81}")
    )
    assert check_yaml(base.replace("y'': 2/3*g", "y'': 6.54")).answers[0].verdict == "correct"
    assert check_yaml(base.replace("y'': 2/3*g", "y'': 6.6")).answers[0].verdict == "wrong"
    assert check_yaml(base.replace("y'': 2/3*g", "y'': 0.6667*g")).answers[0].verdict == "correct"
    assert check_yaml(base.replace("y'': 2/3*g", "y'': 0.66*g")).answers[0].verdict == "wrong"
    symbolic = (PROBLEMS / "yo-yo.yaml").read_text()  # no given values: compared exactly
    assert check_yaml(symbolic.replace("y'': 2/3*g", "y'': 0.6667*g")).answers[0].verdict == "wrong"


def test_wrong_answer_shows_the_expected_one(variant):
    result = variant("rolling-disk-icr", "F: m*g*sin(beta)/3", "F: m*g*sin(beta)/2")
    answer = result.answers[1]
    assert answer.verdict == "wrong" and answer.expected == "g*m*sin(beta)/3"


def test_instant_equations_are_checked_at_the_instant(variant):
    result = variant("rod-released-horizontal", "  - Ox = 0", "  - Ox = m*g")
    assert verdicts(result)[0] == "wrong"


def test_unparsed_equation_makes_the_file_invalid_but_checks_the_rest(variant):
    result = variant("rolling-disk-icr", "N = m*g*cos(beta)", "N = m g cos(beta)")
    assert verdicts(result) == ["matches", "unparsed", "matches"]
    assert result.status == "invalid" and result.errors[0].line == 21


def test_icr_of_a_body_that_does_not_rotate(check_yaml):
    text = (PROBLEMS / "block-rough-incline.yaml").read_text().replace(
        "block: {mass: m, center: C}", "block: {mass: m, center: C, inertia: m, angle: 0}"
    ) + "moments: {block: ICR}\n"
    result = check_yaml(text)
    assert result.status == "invalid" and "does not rotate" in result.errors[0].message


def test_undetermined_scene_is_reported(check_yaml):
    text = (
        (PROBLEMS / "block-rough-incline.yaml")
        .read_text()
        .replace("unknowns: [N]", "unknowns: [N, Q]")
        .replace("vector: [0, N]}", "vector: [0, N]}\n  extra: {body: block, vector: [0, Q]}")
    )
    result = check_yaml(text)
    assert result.problems and "does not have enough independent equations" in result.problems[0]


def test_results_are_deterministic():
    path = PROBLEMS / "unbalanced-wheel.yaml"
    first, second = check_file(path), check_file(path, seed="another")
    assert first == check_file(path)
    assert verdicts(first) == verdicts(second)


def test_instant_only_equations_say_so(variant):
    result = check_file(PROBLEMS / "rod-released-horizontal.yaml")
    assert verdicts(result) == ["matches"] * 3
    assert all("at the given instant, not in general" in e.message for e in result.equations)
    general = variant(
        "rod-released-horizontal",
        "  - Ox = 0",
        "  - Ox = m*L/2*(cos(theta)*theta'' - sin(theta)*theta'^2)",
    )
    assert general.equations[0].verdict == "matches"
    assert "instant" not in general.equations[0].message


def test_instant_must_fix_free_coordinates(variant):
    result = variant(
        "rolling-disk-icr", "moments: {disk: ICR}", "moments: {disk: ICR}\ninstant: {x: 0}"
    )
    assert result.status == "invalid" and "fixed by a constraint" in result.errors[0].message


CARTESIAN_PENDULUM = """\
title: Pendulum bob in Cartesian coordinates
given: {m: kg, L: m, g: m/s^2}
coordinates: {x: m, y: m}
points:
  B: [x, y]
bodies:
  bob: {mass: m, center: B}
forces:
  string: {body: bob, vector: [-T*x/L, -T*y/L]}
gravity: [0, -g]
unknowns: [T]
constraints:
  - x^2 + y^2 = L^2
equations:
  - m*x'' = -T*x/L
  - m*y'' = -T*y/L - m*g
"""


def test_unsolvable_constraint_is_kept_implicitly_and_never_gives_false_wrong(check_yaml):
    result = check_yaml(CARTESIAN_PENDULUM)
    assert result.dof.constraints == 1 and result.dof.dof == 1
    assert verdicts(result) == ["matches", "matches"] and result.status == "pass"
    mistaken = check_yaml(CARTESIAN_PENDULUM.replace("m*x'' = -T*x/L", "m*x'' = T*x/L"))
    assert verdicts(mistaken)[0] == "undecided"
    assert "could not be solved" in mistaken.equations[0].message
