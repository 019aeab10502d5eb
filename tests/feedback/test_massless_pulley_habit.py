"""``T1 = T2`` over a pulley with mass: the moment equation about its axle without its
inertia side, divided by the radius — an equation in N explained by a moment equation's
slip, where no force equation's slip explains it (a new student's file: it was "it looks
aimed at pulley: forces along y", an equation the student had written right)."""

from __future__ import annotations

PULLEY = """\
title: Block on a smooth incline tied over a massive pulley to a hanging block
given: {m1: kg, m2: kg, M: kg, r: m, g: m/s^2, beta: rad, D: m}
coordinates: {s: m, y: m, theta: rad}
points:
  O: [0, 0]
  A: [-r*sin(beta), r*cos(beta)]
  B: [r, 0]
  C1: [-(D - s)*cos(beta), -(D - s)*sin(beta)]
  C2: [r, -y]
bodies:
  block1: {mass: m1, center: C1}
  block2: {mass: m2, center: C2}
  pulley: {mass: M, center: O, inertia: M*r^2/2, angle: -theta}
gravity: [0, -g]
forces:
  t1_block: {body: block1, at: C1, vector: [T1*cos(beta), T1*sin(beta)]}
  t1_pulley: {body: pulley, at: A, vector: [-T1*cos(beta), -T1*sin(beta)]}
  t2_block: {body: block2, at: C2, vector: [0, T2]}
  t2_pulley: {body: pulley, at: B, vector: [0, -T2]}
  slope: {body: block1, at: C1, vector: [-N*sin(beta), N*cos(beta)]}
  axle: {body: pulley, at: O, vector: [Ox, Oy]}
unknowns: [T1, T2, N, Ox, Oy]
constraints:
  - y = s
  - s = r*theta
moments: {pulley: O}
equations:
  - m1*s'' = T1 - m1*g*sin(beta)
  - m2*y'' = m2*g - T2
  - M*r^2/2*theta'' = r*T2 - r*T1
  - Oy = M*g + T1*sin(beta) + T2
"""
MOMENT = "  - M*r^2/2*theta'' = r*T2 - r*T1"


def test_the_pulley_is_right_as_written(check_yaml):
    result = check_yaml(PULLEY)
    assert all(e.verdict in ("matches", "combination") for e in result.equations)


def test_equal_tensions_are_the_moment_equation_without_its_inertia(check_yaml):
    eq = check_yaml(PULLEY.replace(MOMENT, "  - T1 = T2")).equations[2]
    assert eq.verdict == "wrong"
    first = eq.diagnosis[0]
    assert first.kind == "missing_inertia", [d.kind for d in eq.diagnosis]
    assert "ΣM_O on pulley" in first.message and "forces along y" not in eq.message


def test_a_force_equations_slip_is_still_read_in_its_own_dimension(check_yaml):
    """The axle's vertical sum with T2 left out: a force equation's slip, not a moment's."""
    old = "  - Oy = M*g + T1*sin(beta) + T2"
    eq = check_yaml(PULLEY.replace(old, "  - Oy = M*g + T1*sin(beta)")).equations[3]
    assert eq.verdict == "wrong"
    assert eq.diagnosis[0].kind == "missing_force"
    assert "ΣF_y on pulley" in eq.diagnosis[0].message


def test_equal_tensions_with_another_slip_are_not_claimed(check_yaml):
    """``T1 = 2*T2`` is no moment equation without its inertia: nothing of another
    dimension explains it exactly, so no moment slip is named."""
    eq = check_yaml(PULLEY.replace(MOMENT, "  - T1 = 2*T2")).equations[2]
    assert eq.verdict == "wrong"
    assert all(d.kind != "missing_inertia" for d in eq.diagnosis)
