"""Euler's equations about a fixed point O of the body written with I_C for I_O: the
parallel-axis part I_par·α + ω × (I_par·ω), I_par = m·(d²·1 − d·dᵀ), is missing.

The reference holds it in its transport term m·r_OC × a_C, written in N's components and
the angles' rates; the message names it in the student's own speeds (a top's
``l^2*m*(w1' - w2*w3)``, not eighty terms in ψ, θ, φ), the expected equation is theirs
with it added, and a rod on a turning shaft, whose transport term is wholly a Coriolis
part along one axis, is read first as the parallel-axis slip it is.
"""

from __future__ import annotations

import pytest

TOP = """\
title: Heavy symmetric top pinned at its tip O
given: {m: kg, g: m/s^2, l: m, I1: kg*m^2, I3: kg*m^2}
coordinates: {psi: rad, theta: rad, phi: rad}
frames:
  B: {parent: N, rotations: [[z, psi], [x, theta], [z, phi]]}
speeds:
  w1: psi'*sin(theta)*sin(phi) + theta'*cos(phi)
  w2: psi'*sin(theta)*cos(phi) - theta'*sin(phi)
  w3: psi'*cos(theta) + phi'
points:
  O: [0, 0, 0]
  C: {from: O, in: B, components: [0, 0, l]}
bodies:
  top: {mass: m, center: C, frame: B, inertia: [I1, I1, I3]}
gravity: [0, 0, -g]
forces:
  tip: {body: top, at: O, vector: [Ox, Oy, Oz]}
unknowns: [Ox, Oy, Oz]
moments: {top: O}
find: ["psi''", "theta''", "phi''"]
equations:
  - (I1 + m*l^2)*w1' + (I3 - I1 - m*l^2)*w2*w3 = m*g*l*sin(theta)*cos(phi)
  - (I1 + m*l^2)*w2' + (I1 + m*l^2 - I3)*w3*w1 = -m*g*l*sin(theta)*sin(phi)
  - I3*w3' = 0
"""

ROD = """\
title: Slender rod hinged at O to a vertical shaft turning at constant rate Omega
given: {m: kg, g: m/s^2, L: m, Omega: rad/s}
coordinates: {theta: rad}
frames:
  H: {parent: N, rotations: [[z, Omega*t]]}
  B: {parent: H, rotations: [[x, theta]]}
speeds:
  w1: theta'
  w2: Omega*sin(theta)
  w3: Omega*cos(theta)
points:
  O: [0, 0, 0]
  C: {from: O, in: B, components: [0, 0, -L/2]}
bodies:
  rod: {mass: m, center: C, frame: B, inertia: [m*L^2/12, m*L^2/12, 0]}
gravity: [0, 0, -g]
forces:
  hinge: {body: rod, at: O, vector: [Ox, Oy, Oz]}
couples:
  hingecouple: {body: rod, moment: {in: B, components: [0, M2, M3]}}
unknowns: [Ox, Oy, Oz, M2, M3]
moments: {rod: O}
find: ["theta''"]
equations:
  - m*L^2/3*w1' - m*L^2/3*w2*w3 = -m*g*L/2*sin(theta)
  - m*L^2/3*w2' + m*L^2/3*w3*w1 = M2
"""

TOP_SLIPS = [
    (
        "  - (I1 + m*l^2)*w1' + (I3 - I1 - m*l^2)*w2*w3 = m*g*l*sin(theta)*cos(phi)",
        "  - I1*w1' + (I3 - I1)*w2*w3 = m*g*l*sin(theta)*cos(phi)",
        ["w1'", "w2*w3"],
    ),
    (
        "  - (I1 + m*l^2)*w2' + (I1 + m*l^2 - I3)*w3*w1 = -m*g*l*sin(theta)*sin(phi)",
        "  - I1*w2' + (I1 - I3)*w3*w1 = -m*g*l*sin(theta)*sin(phi)",
        ["w2'", "w1*w3"],
    ),
]
ROD_SLIPS = [
    (
        "  - m*L^2/3*w1' - m*L^2/3*w2*w3 = -m*g*L/2*sin(theta)",
        "  - m*L^2/12*w1' - m*L^2/12*w2*w3 = -m*g*L/2*sin(theta)",
        ["w1'", "w2*w3"],
    ),
    (
        "  - m*L^2/3*w2' + m*L^2/3*w3*w1 = M2",
        "  - m*L^2/12*w2' + m*L^2/12*w3*w1 = M2",
        ["w2'", "w1*w3"],
    ),
]


@pytest.mark.parametrize("scene", [TOP, ROD])
def test_euler_about_the_fixed_point_with_its_inertia_there_is_right(check_yaml, scene):
    result = check_yaml(scene)
    assert {e.verdict for e in result.equations} <= {"matches", "correct"}
    assert result.status == "pass"


@pytest.mark.parametrize(
    ("scene", "right", "slipped", "speeds"),
    [(TOP, *slip) for slip in TOP_SLIPS] + [(ROD, *slip) for slip in ROD_SLIPS],
)
def test_i_c_for_i_o_is_named_in_the_students_speeds(check_yaml, scene, right, slipped, speeds):
    assert right in scene
    eq = next(e for e in check_yaml(scene.replace(right, slipped)).equations if e.text in slipped)
    assert eq.verdict == "wrong"
    first = eq.diagnosis[0]
    assert first.kind == "parallel_axis", [d.kind for d in eq.diagnosis]
    assert "I_C + m·(d²·1 − d·dᵀ)" in first.message
    assert "I_O·α + ω × (I_O·ω)" in first.message
    named = first.message.split("ω × (I_O·ω), ")[1].split(", is missing")[0]
    assert all(s in named for s in speeds), named
    assert not any(q in named for q in ("psi", "theta", "phi", "Omega")), named
    expected = eq.aim.expected
    assert all(s in expected for s in speeds) and "''" not in expected, expected


@pytest.mark.parametrize("scene", [TOP, ROD])
def test_other_slips_of_eulers_equations_are_not_this_one(check_yaml, scene):
    """The weight's moment with its sign flipped, or the inertia about O halved: no
    parallel-axis reading claims them."""
    first = scene.split("equations:\n")[1].splitlines()[0]
    flipped = (
        first.replace("= -m*g", "= m*g") if "= -m*g" in first else first.replace("= m*g", "= -m*g")
    )
    eq = check_yaml(scene.replace(first, flipped)).equations[0]
    assert eq.verdict == "wrong"
    assert eq.diagnosis[0].kind == "sign"
    halved = first.replace("w1' ", "w1'/2 ", 1)
    assert halved != first
    eq = check_yaml(scene.replace(first, halved)).equations[0]
    assert eq.verdict == "wrong"
    assert all(d.kind != "parallel_axis" for d in eq.diagnosis), [d.kind for d in eq.diagnosis]
