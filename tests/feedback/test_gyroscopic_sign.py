"""The gyroscopic term a sign slip names has the value the term has: a new student's disk
mounted at a tilt β on a spinning shaft was told the term "is m*phi'^2*r^2*sin(2*beta)/4"
for the sign slip and "/8" for the same term left out — the sign slip's change (twice the
term) was scaled as if it were the term itself."""

from __future__ import annotations

import pytest

SHAFT = """\
title: Vertical shaft spinning in two bearings carries a disk mounted at a tilt beta
given: {m: kg, r: m, a: m, g: m/s^2, beta: rad}
coordinates: {phi: rad}
frames:
  H: {rotations: [[z, phi]]}
  D: {parent: H, rotations: [[x, beta]]}
points:
  O: [0, 0, 0]
  A: [0, 0, -a]
  B: [0, 0, a]
bodies:
  rotor: {mass: m, center: O, frame: D, inertia: [m*r^2/4, m*r^2/4, m*r^2/2]}
forces:
  lower: {body: rotor, at: A, vector: {in: H, components: [Ax, Ay, 0]}}
  upper: {body: rotor, at: B, vector: {in: H, components: [Bx, By, Bz]}}
gravity: [0, 0, -g]
unknowns: [Ax, Ay, Bx, By, Bz]
moments: {rotor: O}
equations:
  - EQUATION
"""
# by hand: ω in D is (0, φ'·sin β, φ'·cos β), so along D's x axis
# ω × (I·ω) = ω_y·ω_z·(I_z − I_y) = φ'²·sin β·cos β·(m·r²/2 − m·r²/4) = m·r²·φ'²·sin(2β)/8
TERM = "m*phi'^2*r^2*sin(2*beta)/8"


@pytest.mark.parametrize(
    ("equation", "slip"),
    [
        ("a*(Ay - By) = -m*r^2/4*sin(beta)*cos(beta)*phi'^2", "has the wrong sign in"),
        ("a*(Ay - By) = 0", "is missing from"),
    ],
)
def test_the_term_named_is_the_terms_value(check_yaml, equation, slip):
    eq = check_yaml(SHAFT.replace("EQUATION", equation)).equations[0]
    assert eq.verdict == "wrong"
    assert f"the gyroscopic term ω × (I_C·ω) {slip}" in eq.message
    assert f"along this axis it is {TERM} " in eq.message, eq.message


def test_the_right_equation_is_right(check_yaml):
    eq = check_yaml(SHAFT.replace("EQUATION", "a*(Ay - By) = m*r^2/4*sin(beta)*cos(beta)*phi'^2"))
    assert eq.equations[0].verdict == "matches"
