"""Linearization with unknown forces (``linearize:``): a force is its value at rest plus a
small change, so its product with a small angle is the value at rest times the angle.

A student trial's rod, its pin reaction drawn along and across the rod
(``[-Rn*sin(theta) + Rt*cos(theta), Rn*cos(theta) + Rt*sin(theta)]``), had its exact and its
small-angle force equations both called wrong: the linearized reference kept ``Rt*theta``
and ``Rn*theta``, of second and first order taken as one. The same for a cylinder rolling in
a bowl (normal force and friction along the turning normal and tangent), whose ω_n then
came out in theta. Derived two ways here: by the dual numbers, and by sympy's series in ε
with every coordinate, rate and force change scaled by ε."""

from __future__ import annotations

import pytest
import sympy

from fbdcheck.load import read_problem_file
from fbdcheck.mechanics import build_model, derive
from fbdcheck.mechanics.linearization import about, resting_forces
from fbdcheck.mechanics.symbols import coordinate_symbol
from fbdcheck.scene import build_scene

ROD = """\
given: {m: kg, L: m, g: m/s^2}
coordinates: {theta: rad}
points:
  O: [0, 0]
  C: [L/2*sin(theta), -L/2*cos(theta)]
bodies:
  rod: {mass: m, center: C, inertia: m*L^2/12, angle: theta}
gravity: [0, -g]
forces:
  pin: {body: rod, at: O, vector: [-Rn*sin(theta) + Rt*cos(theta), Rn*cos(theta) + Rt*sin(theta)]}
unknowns: [Rn, Rt]
moments: {rod: O}
linearize: {about: {theta: 0}}
equations:
  - m*L^2/3*theta'' = -m*g*L/2*sin(theta)
  - Rt - m*g*sin(theta) = m*L/2*theta''
  - Rn - m*g*cos(theta) = m*L/2*theta'^2
answers:
  omega_n: sqrt(3*g/(2*L))
"""
BOWL = """\
given: {m: kg, r: m, R: m, g: m/s^2}
coordinates: {phi: rad, theta: rad}
points:
  O: [0, 0]
  C: [(R - r)*sin(phi), -(R - r)*cos(phi)]
  P: [R*sin(phi), -R*cos(phi)]
bodies:
  cyl: {mass: m, center: C, inertia: m*r^2/2, angle: theta}
gravity: [0, -g]
forces:
  normal: {body: cyl, at: P, vector: [-N*sin(phi), N*cos(phi)]}
  friction: {body: cyl, at: P, vector: [F*cos(phi), F*sin(phi)]}
unknowns: [N, F]
constraints:
  - r*theta = -(R - r)*phi
linearize: {about: {phi: 0, theta: 0}}
equations:
  - m*(R - r)*phi'' = -m*g*sin(phi) + F
  - N - m*g*cos(phi) = m*(R - r)*phi'^2
  - 3/2*m*(R - r)*phi'' = -m*g*phi
answers:
  omega_n: sqrt(2*g/(3*(R - r)))
"""


def test_exact_and_small_angle_equations_with_turning_reactions_are_right(check_yaml):
    result = check_yaml(ROD)
    assert [e.verdict for e in result.equations] == ["matches"] * 3
    small = ROD.replace("Rt - m*g*sin(theta)", "Rt - m*g*theta")
    small = small.replace("Rn - m*g*cos(theta) = m*L/2*theta'^2", "Rn = m*g")
    assert check_yaml(small).status == "pass"
    assert check_yaml(BOWL).status == "pass"  # ω_n too


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("Rt - m*g*sin(theta)", "Rt + m*g*sin(theta)"),
        ("Rn - m*g*cos(theta) = m*L/2*theta'^2", "Rn = 0"),
        ("Rn - m*g*cos(theta) = m*L/2*theta'^2", "Rn = m*g*theta"),
        ("omega_n: sqrt(3*g/(2*L))", "omega_n: sqrt(g/L)"),
    ],
)
def test_their_slips_are_still_wrong(check_yaml, old, new):
    result = check_yaml(ROD.replace(old, new))
    verdicts = [e.verdict for e in result.equations] + [a.verdict for a in result.answers]
    assert "wrong" in verdicts, verdicts


def test_the_dual_numbers_agree_with_a_series_in_epsilon(tmp_path):
    """Each full reference row of the bowl, to first order two ways: the dual numbers with
    the forces at rest (N0 = m·g, F0 = 0), and the ε¹ term of sympy's series with
    φ, θ and their rates ε times as large and each force its value at rest plus ε times its
    change."""
    path = tmp_path / "bowl.yaml"
    path.write_text(BOWL.replace("linearize: {about: {phi: 0, theta: 0}}\n", ""))
    full = derive(build_model(build_scene(read_problem_file(path))))
    model = full.model
    zero = {"phi": sympy.Integer(0), "theta": sympy.Integer(0)}
    n, f = model.unknowns
    rest = resting_forces(full.reference, full.reduction.free_positions, zero, [n, f])
    assert rest == {n: model.given["m"] * model.given["g"], f: 0}
    eps = sympy.Symbol("epsilon")
    scaled = {
        coordinate_symbol(q, k): eps * coordinate_symbol(q, k)
        for q in ("phi", "theta")
        for k in range(3)
    }
    scaled |= {u: v + eps * (u - v) for u, v in rest.items()}
    changed = 0
    for eq in full.reference:
        series = sympy.series(eq.residual.xreplace(scaled), eps, 0, 2).removeO().subs(eps, 1)
        dual = about(zero, eq.residual, rest)
        assert dual is not None and sympy.simplify(series - dual) == 0, eq.label
        changed += sympy.simplify(dual - about(zero, eq.residual)) != 0
    assert changed >= 2  # both force rows: the forces at rest are what is tested


TURNED_PIN = """\
given: {m: kg, L: m, g: m/s^2, k: N/m}
coordinates: {theta: rad}
points:
  O: [0, 0]
  C: [L/2*sin(theta), -L/2*cos(theta)]
bodies:
  rod: {mass: m, center: C, inertia: m*L^2/12, angle: theta}
gravity: [0, -g]
forces:
  pin: {body: rod, at: O, vector: [-A*sin(TURN) + B*cos(TURN), A*cos(TURN) + B*sin(TURN)]}
  spring: {body: rod, at: C, vector: [-k*L/2*sin(theta), 0]}
unknowns: [A, B]
moments: {rod: O}
"""


@pytest.mark.parametrize("turn", ["theta", "theta + pi/4", "2*theta", "pi/3 - theta", "0"])
@pytest.mark.parametrize("along", ["theta", "0", "theta/2"])
def test_the_full_equations_along_turning_axes_are_right_linearized(
    tmp_path, check_yaml, turn, along
):
    """The generator that would have found it: a pendulum (with a spring) whose pin reaction
    is drawn along axes turned by ``turn``; its full ΣF resolved along axes turned by
    ``along`` (the rod's, for theta: what a student resolving along the rod writes) and its
    ΣM_O, as the student's equations of the same problem with ``linearize:`` — each right."""
    from fbdcheck.feedback.wording import show

    scene = TURNED_PIN.replace("TURN", f"({turn})")
    path = tmp_path / "full.yaml"
    path.write_text(scene + "equations: []\n")
    mech = derive(build_model(build_scene(read_problem_file(path))))
    fx, fy, moment = (show(eq.residual) for eq in mech.reference)
    c, s = f"cos({along})", f"sin({along})"
    rows = [f"{c}*({fx}) + {s}*({fy}) = 0", f"-{s}*({fx}) + {c}*({fy}) = 0", f"{moment} = 0"]
    text = scene + "linearize: {about: {theta: 0}}\nequations:\n"
    result = check_yaml(text + "".join(f"  - {r}\n" for r in rows))
    verdicts = [(e.text, e.verdict, e.message) for e in result.equations]
    assert all(v in ("matches", "combination") for _, v, _ in verdicts), verdicts
