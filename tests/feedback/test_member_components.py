"""A member's direction cosines exchanged: ``Ay + 3/5*F_AC = 0`` at a joint where the
3-4-5 member AC pulls 4/5·F_AC along y (a new student's truss: it was "it does not
follow from the free-body diagram", the slip unnamed)."""

from __future__ import annotations

TRUSS = """\
title: Three-member roof truss by the method of joints
given: {P: N}
points:
  A: [0, 0]
  B: [6, 0]
  C: [3, 4]
bodies: {A: {}, B: {}, C: {}}
members:
  AB: {between: [A, B], force: F_AB}
  AC: {between: [A, C], force: F_AC}
  BC: {between: [B, C], force: F_BC}
forces:
  load: {body: C, vector: [0, -P]}
  pin: {body: A, vector: [Ax, Ay]}
  roller: {body: B, vector: [0, By]}
unknowns: [Ax, Ay, By, F_AB, F_AC, F_BC]
equations:
  - Ax + F_AB + 3/5*F_AC = 0
  - Ay + 4/5*F_AC = 0
  - -F_AB - 3/5*F_BC = 0
  - By + 4/5*F_BC = 0
  - -3/5*F_AC + 3/5*F_BC = 0
  - -4/5*F_AC - 4/5*F_BC - P = 0
"""


def test_the_truss_is_right_as_written(check_yaml):
    assert check_yaml(TRUSS).status == "pass"


def test_exchanged_cosines_of_a_member_are_named(check_yaml):
    eq = check_yaml(TRUSS.replace("  - Ay + 4/5*F_AC = 0", "  - Ay + 3/5*F_AC = 0")).equations[1]
    assert eq.verdict == "wrong"
    first = eq.diagnosis[0]
    assert first.kind == "component", [d.kind for d in eq.diagnosis]
    assert "components of member AC are exchanged" in first.message
    assert "4*F_AC/5, not 3*F_AC/5" in first.message


def test_a_wrong_number_that_is_no_other_component_is_not_this_slip(check_yaml):
    eq = check_yaml(TRUSS.replace("  - Ay + 4/5*F_AC = 0", "  - Ay + 2/5*F_AC = 0")).equations[1]
    assert eq.verdict == "wrong"
    assert all("exchanged" not in d.message for d in eq.diagnosis)


def test_a_member_at_45_degrees_has_no_components_to_exchange(check_yaml):
    square = TRUSS.replace("  C: [3, 4]", "  C: [3, 3]")
    square = square.replace("3/5", "1/sqrt(2)").replace("4/5", "1/sqrt(2)")
    assert check_yaml(square).status == "pass"
    eq = check_yaml(square.replace("  - By + 1/sqrt(2)*F_BC = 0", "  - By - 1/sqrt(2)*F_BC = 0"))
    assert all("exchanged" not in d.message for e in eq.equations for d in e.diagnosis)
