"""A wrong equation is aimed by its dimension first (issue 15, finding 1): every term in
N·m is a moment equation, every term in N a force equation, whichever accelerations it
names (a constraint turns θ'' into y''/r and back)."""

from __future__ import annotations

import pytest

from fbdcheck.check import check_file
from tests.support import problem_text

YOYO = problem_text("yo-yo")
FORCES, MOMENTS = "yoyo: forces along y", "yoyo: moments about C"


def judged(tmp_path, old: str, new: str):
    path = tmp_path / "yo-yo.yaml"
    text = YOYO.replace(f"  - {old}\n", f"  - {new}\n")
    assert text != YOYO
    path.write_text(text)
    return check_file(path)


@pytest.mark.parametrize(
    ("old", "new", "target"),
    [
        # N·m, naming the centre's y'': a moment equation all the same
        ("1/2*m*r^2*theta'' = T*r", "m*r*y'' = T*r", MOMENTS),
        ("1/2*m*r^2*theta'' = T*r", "1/2*m*r*y'' = T*r + m*g*r", MOMENTS),
        # N, naming the spin θ'': a force equation
        ("m*y'' = m*g - T", "m*r*theta'' = m*g - 2*T", FORCES),
        ("m*y'' = m*g - T", "m*r*theta'' = m*g + T", FORCES),
    ],
)
def test_a_wrong_equation_is_aimed_at_the_reference_of_its_dimension(tmp_path, old, new, target):
    result = judged(tmp_path, old, new)
    (wrong,) = [e for e in result.equations if e.text == new]
    assert wrong.verdict == "wrong"
    assert wrong.target == target, wrong.message


def test_an_equation_of_mixed_dimensions_is_told_so_not_aimed(tmp_path):
    result = judged(tmp_path, "1/2*m*r^2*theta'' = T*r", "m*y'' = T*r")
    (wrong,) = [e for e in result.equations if e.text == "m*y'' = T*r"]
    assert wrong.verdict == "wrong" and "dimensions disagree" in wrong.message


def test_right_equations_keep_their_targets(tmp_path):
    result = judged(tmp_path, "1/2*m*r^2*theta'' = T*r", "1/2*m*r*y'' = T*r")  # via y' = rθ'
    assert [e.target for e in result.equations] == [FORCES, MOMENTS]
    assert all(e.verdict in ("matches", "combination") for e in result.equations)


def test_no_advice_about_a_term_the_student_did_not_write(tmp_path):
    """Issue 15, finding 3: "flip the sign of its term (T*r)" for an equation without T
    (the sign mistake matches it only combined with the force equation)."""
    result = judged(tmp_path, "1/2*m*r^2*theta'' = T*r", "1/2*m*r^2*theta'' = m*g*r")
    (wrong,) = [e for e in result.equations if e.line == 22]
    assert wrong.verdict == "wrong" and wrong.target == MOMENTS
    assert "T*r" not in wrong.message.split("which reads")[0]
    assert not any("string" in d.message for d in wrong.diagnosis)


def test_advice_about_a_term_the_student_wrote_stays(tmp_path):
    result = judged(tmp_path, "1/2*m*r^2*theta'' = T*r", "1/2*m*r^2*theta'' = -T*r")
    (wrong,) = [e for e in result.equations if e.line == 22]
    assert [d.kind for d in wrong.diagnosis][:1] == ["sign"]
    assert "flip the sign of its term (T*r)" in wrong.message


def test_the_quantity_of_every_wrong_equation_is_named(tmp_path):
    """The JSON ``quantity`` (issue 15, part 1): force, moment, energy or constraint."""
    cases = {
        "m*y'' = m*g + T": "force",
        "1/2*m*r^2*theta'' = -T*r": "moment",
        "y'' = 2*r*theta''": "constraint",
        "1/2*m*y'^2 = m*g*y": "energy",  # the spin's kinetic energy left out
    }
    path = tmp_path / "yo-yo.yaml"
    text = YOYO.replace("  - m*y'' = m*g - T\n", "".join(f"  - {e}\n" for e in cases))
    path.write_text(text)
    result = check_file(path)
    judged = {e.text: e for e in result.equations}
    for equation, quantity in cases.items():
        e = judged[equation]
        assert e.verdict == "wrong" and e.aim is not None, e.message
        assert e.aim.quantity == quantity, (equation, e.aim)
    assert judged["1/2*m*r^2*theta'' = T*r"].aim is None  # right: nothing aimed at


def test_an_equation_in_newtons_is_explained_by_force_equations_only(tmp_path):
    """A moment equation's edit divided by a length is no explanation of an equation in N
    (the diagnoses benchmark's three mismatches before this was so)."""
    from tests.support import problem_text

    text = problem_text("rod-pinned")
    old = "  - Ox = m*L/2*(cos(theta)*theta'' - sin(theta)*theta'^2)\n"
    path = tmp_path / "rod.yaml"
    path.write_text(text.replace(old, "  - L*m*theta''*cos(theta) = 0\n"))
    (wrong,) = [e for e in check_file(path).equations if e.verdict == "wrong"]
    assert wrong.aim is not None and wrong.aim.quantity == "force", wrong.message
    assert {d.kind for d in wrong.diagnosis} <= {
        "missing_force",
        "missing_centripetal",
        "reference",
    }


def test_a_missing_force_is_added_on_the_forces_side(tmp_path):
    from tests.support import problem_text

    text = problem_text("rod-pinned")
    old = "  - -m*g*L/2*sin(theta) = m*L^2/3*theta''\n"
    path = tmp_path / "rod.yaml"
    path.write_text(text.replace(old, "  - m*L^2/3*theta'' = 0\n"))
    (wrong,) = [e for e in check_file(path).equations if e.verdict == "wrong"]
    assert wrong.diagnosis[0].kind == "missing_force"
    assert wrong.aim.expected == "L^2*m*theta''/3 = -L*g*m*sin(theta)/2"
    assert wrong.diagnosis[0].term == "-L*g*m*sin(theta)/2"  # as it reads on that side


SHELF = """title: A shelf pinned to a wall at A, propped at D, a weight at its end B
given: {W: N, b: m, d: m}
points: {A: [0, 0], D: [d, 0], B: [b, 0]}
bodies: {shelf: {}}
forces:
  hinge: {body: shelf, at: A, vector: [Ax, Ay]}
  prop: {body: shelf, at: D, vector: [0, Dy]}
  weight: {body: shelf, at: B, vector: [0, -W]}
unknowns: [Ax, Ay, Dy]
moments: {shelf: A}
equations:
  - Ax = 0
  - Ay + Dy = W
  - MOMENT
"""


@pytest.mark.parametrize(
    ("moment", "first", "other"),
    [  # both readings are exact; first the one the student's equation is times a number
        ("Dy*b = W*b", "the moment of prop about A is taken as if it acted at B", "weight"),
        ("2*Dy*b = 2*W*b", "the moment of prop about A is taken as if it acted at B", "weight"),
        ("Dy*d = W*d", "the moment of weight about A is taken as if it acted at D", "prop"),
    ],
)
def test_of_two_exact_readings_the_one_at_a_numeric_scale_comes_first(
    tmp_path, moment, first, other
):
    path = tmp_path / "shelf.yaml"
    path.write_text(SHELF.replace("MOMENT", moment))
    wrong = check_file(path).equations[2]
    assert wrong.verdict == "wrong"
    assert wrong.message.startswith(f"wrong: {first}"), wrong.message
    assert any(f"the moment of {other} about A" in d.message for d in wrong.diagnosis[1:])


TWO_PARTICLES = """title: two particles, one falling freely, one held by a rope
given: {m1: kg, m2: kg, g: m/s^2, L: m}
coordinates: {y1: m}
points: {C1: [0, y1], C2: [L, 0]}
bodies: {b1: {mass: m1, center: C1}, b2: {mass: m2, center: C2}}
forces:
  rope: {body: b2, at: C2, vector: [0, T]}
gravity: [0, -g]
unknowns: [T]
equations:
  - m1*y1'' = -m1*g + T
  - T = m2*g
"""


def test_a_repair_keeps_a_factor_the_student_wrote_on_both_sides(check_yaml):
    """The rope's T written on the falling particle: taken out, the repair is
    ``m1*y1'' = -g*m1`` — m1 is the student's (their equation is the diagram's in its own
    scale), not a factor the repair brought in (a review found ``y1'' = -g``)."""
    first = check_yaml(TWO_PARTICLES).equations[0]
    assert first.verdict == "wrong"
    assert first.aim.expected == "m1*y1'' = -g*m1"
