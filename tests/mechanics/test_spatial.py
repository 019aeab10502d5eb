"""3D: frames, inertia tensors, Euler's equations; cross-checked against KanesMethod."""

import pytest
import sympy
from sympy.physics import mechanics as me

from fbdcheck.expressions import coordinate_symbol
from fbdcheck.load import Scalar, read_problem_file
from fbdcheck.mechanics import build_model, derive
from fbdcheck.mechanics.model import Parsed
from fbdcheck.scene import build_scene
from fbdcheck.verdicts import Judge
from tests.support import PROBLEMS


def judge_of(name):
    return Judge(derive(build_model(build_scene(read_problem_file(PROBLEMS / f"{name}.yaml")))))


def to_fbdcheck(expr, q, names):
    """Kane's dynamicsymbols -> fbdcheck's q, q', q'' symbols."""
    t = me.dynamicsymbols._t
    swaps = {}
    for qi, name in zip(q, names, strict=True):
        swaps[qi.diff(t, 2)] = coordinate_symbol(name, 2)
        swaps[qi.diff(t)] = coordinate_symbol(name, 1)
    expr = expr.subs(swaps)
    return expr.subs({qi: coordinate_symbol(n) for qi, n in zip(q, names, strict=True)})


def kane_rigid_body(gravity: bool):
    """Kane's equations for a symmetric body on 3-1-3 angles: free (about C) or a top."""
    m, arm, g, a0, c3 = sympy.symbols("m l g A0 C3", positive=True)
    a = sympy.Symbol("A", positive=True)
    q = me.dynamicsymbols("psi theta phi")
    frame_n = me.ReferenceFrame("N")
    frame_b = frame_n.orientnew("B", "Body", q, "ZXZ")
    origin = me.Point("O")
    origin.set_vel(frame_n, 0)
    if gravity:
        centre = origin.locatenew("C", arm * frame_b.z)
        centre.v2pt_theory(origin, frame_n, frame_b)
        inertia = me.inertia(frame_b, a0 - m * arm**2, a0 - m * arm**2, c3)
        loads = [(centre, -m * g * frame_n.z)]
    else:
        centre = origin
        inertia = me.inertia(frame_b, a, a, c3)
        loads = []
    body = me.RigidBody("body", centre, frame_b, m, (inertia, centre))
    u = me.dynamicsymbols("u1:4")
    kd = [qi.diff() - ui for qi, ui in zip(q, u, strict=True)]
    kane = me.KanesMethod(frame_n, q_ind=q, u_ind=u, kd_eqs=kd)
    fr, frstar = kane.kanes_equations([body], loads)
    t = me.dynamicsymbols._t
    back = {ui.diff(t): qi.diff(t, 2) for ui, qi in zip(u, q, strict=True)}
    back |= {ui: qi.diff(t) for ui, qi in zip(u, q, strict=True)}
    return [to_fbdcheck((fr + frstar)[i].subs(back), q, ["psi", "theta", "phi"]) for i in range(3)]


@pytest.mark.parametrize(
    ("name", "gravity"), [("torque-free-axisymmetric", False), ("spinning-top", True)]
)
def test_kanes_equations_lie_in_the_newton_euler_span(name, gravity):
    judge = judge_of(name)
    for e in kane_rigid_body(gravity):
        verdict = judge.equation(1, Parsed(Scalar(1, 1, text="kane"), e, sympy.Integer(0)))
        assert verdict.correct, verdict.verdict
        perturbed = e + sympy.Symbol("m", positive=True) * coordinate_symbol("theta", 2) / 5
        wrong = judge.equation(1, Parsed(Scalar(1, 1, text="x"), perturbed, sympy.Integer(0)))
        assert wrong.verdict == "wrong"


WRONG_VARIANTS = [
    # the gyroscopic term ω × (I·ω) left out of Euler's equation
    ("torque-free-axisymmetric", "A*w1' + (C3 - A)*w2*w3 = 0", "A*w1' = 0"),
    ("spinning-top", "A0*w2' + (A0 - C3)*w3*w1 =", "A0*w2' ="),
    # I_C used about the tip: the parallel-axis term m*l^2 missing
    ("spinning-top", "A0*w1' + (C3 - A0)*w2*w3", "(A0 - m*l^2)*w1' + (C3 - A0 + m*l^2)*w2*w3"),
    # the coin: Ω_L × (I·ω) left out of the lean-frame Euler equation about the coin's axis
    (
        "coin-rolling-3d",
        " + m*R^2/2*theta'*(psi'*sin(theta) + phi') - m*R^2/4*psi'*theta'*sin(theta) = 0",
        " = 0",
    ),
    # the coin: the contact force's moment arm taken from the centre's height, not R
    (
        "coin-rolling-3d",
        "= -R*(cos(psi)*Fx + sin(psi)*Fy)",
        "= -R*cos(theta)*(cos(psi)*Fx + sin(psi)*Fy)",
    ),
    # steady precession without the A0*psi'^2*cos(theta) term
    (
        "spinning-top-steady-precession",
        "(m*g*l + A0*psi'^2*cos(theta) - C3*psi'*(psi'*cos(theta) + phi'))\n",
        "(m*g*l - C3*psi'*(psi'*cos(theta) + phi'))\n",
    ),
    # the Coriolis force on the bead forgotten
    ("bead-rotating-hoop", "N2 = 2*m*Omega*R*cos(theta)*theta'", "N2 = 0"),
    # the centrifugal term forgotten
    ("bead-rotating-hoop", "m*Omega^2*R*sin(theta)*cos(theta) - m*g*sin(theta)", "-m*g*sin(theta)"),
]


@pytest.mark.parametrize(("problem", "old", "new"), WRONG_VARIANTS)
def test_wrong_variants_are_rejected(variant, problem, old, new):
    result = variant(problem, old, new)
    assert [e.verdict for e in result.equations].count("wrong") == 1
    assert result.status == "fail"


def test_euler_equations_match_the_body_axis_components():
    result = judge_of("torque-free-axisymmetric")
    labels = result.labels
    verdicts = [result.equation(i, p) for i, p in enumerate(result.mech.model.equations, 1)]
    assert [labels[v.proportional_to] for v in verdicts] == [
        f"body: moments about C, along the body's {axis} axis" for axis in "xyz"
    ]


def test_three_dimensional_dof():
    d = judge_of("spinning-top").mech.dof
    assert (d.coordinates, d.constraints, d.dof, len(d.unknowns)) == (3, 0, 3, 6)
    assert d.squares_away


def test_frames_and_vectors_are_validated(check_yaml):
    base = (PROBLEMS / "spinning-top.yaml").read_text()
    bad = check_yaml(base.replace("[[z, psi], [x, theta], [z, phi]]", "[[w, psi]]"))
    assert bad.status == "invalid" and "x, y or z" in bad.errors[0].message
    bad = check_yaml(base.replace("{from: O, in: B,", "{from: O, in: Q,"))
    assert "not a declared frame" in bad.errors[0].message
    bad = check_yaml(base.replace("frame: B, inertia", "inertia"))
    assert "needs frame:" in bad.errors[0].message
    bad = check_yaml(base.replace("moments: {top: O}", "moments: {top: ICR}"))
    assert "planar idea" in bad.errors[0].message


def test_an_identically_zero_contact_component_is_not_a_constraint():
    d = judge_of("coin-rolling-3d").mech.dof
    assert (d.constraints, d.dof) == (2, 3) and d.squares_away


AXIS_ANGLE = """\
title: A rotor turning about a fixed skew axis (an axis-angle frame)
given: {m: kg, A: kg*m^2, C3: kg*m^2, tau: N*m}
coordinates: {phi: rad}
frames:
  K: {axis: [1, 1, 0], angle: phi}
points:
  G: [0, 0, 0]
bodies:
  rotor: {mass: m, center: G, frame: K, inertia: [A, A, C3]}
couples:
  drive: {body: rotor, moment: [tau, tau, 0]}
equations:
  - A*phi'' = sqrt(2)*tau
"""


def test_axis_angle_frames(check_yaml):
    # the axis (1, 1, 0)/sqrt(2) lies in the symmetric plane: inertia A about it
    assert check_yaml(AXIS_ANGLE).status == "pass"
    assert check_yaml(AXIS_ANGLE.replace("A*phi''", "C3*phi''")).equations[0].verdict == "wrong"
    bad = check_yaml(AXIS_ANGLE.replace("axis: [1, 1, 0]", "axis: [0, 0, 0]"))
    assert bad.status == "invalid" and "non-zero direction" in bad.errors[0].message


def test_a_speed_written_with_accelerations_is_refused(check_yaml):
    base = (PROBLEMS / "torque-free-axisymmetric.yaml").read_text()
    bad = check_yaml(base.replace("w3: psi'*cos(theta) + phi'", "w3: psi''*cos(theta) + phi'"))
    assert bad.status == "invalid" and "not x''" in bad.errors[0].message
