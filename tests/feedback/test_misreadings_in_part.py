"""A misreading of the whole motion is named even where the student's other equations are
right (the held-out trial of issue 15, D5): a student can take the wedge as fixed, or the
angle as small, in one equation and not in another."""

from __future__ import annotations

from fbdcheck.check import check_file

WEDGE = """\
title: Block on a wedge free to slide on a smooth floor
given: {m: kg, M: kg, g: m/s^2, beta: rad}
coordinates: {X: m, s: m}
points:
  W: [X, 0]
  B: [X + s*cos(beta), -s*sin(beta)]
bodies:
  block: {mass: m, center: B}
  wedge: {mass: M, center: W}
gravity: [0, -g]
forces:
  normal: {between: [block, wedge], at: B, vector: [N*sin(beta), N*cos(beta)]}
  floor:  {body: wedge, at: W, vector: [0, Nf]}
unknowns: [N, Nf]
contacts:
  slope: {between: [block, wedge], at: B, kind: slider, normal: [sin(beta), cos(beta)]}
equations:
"""

PENDULUM = """\
title: Simple pendulum, the full equation asked for
given:
  m: kg
  L: m
  g: {unit: m/s^2, value: 9.81}
coordinates: {theta: rad}
points:
  O: [0, 0]
  C: [L*sin(theta), -L*cos(theta)]
bodies:
  bob: {mass: m, center: C}
gravity: [0, -g]
forces:
  rod: {body: bob, at: C, vector: [-T*sin(theta), T*cos(theta)]}
unknowns: [T]
equations:
"""


def judged(tmp_path, scene: str, *equations: str):
    path = tmp_path / "p.yaml"
    path.write_text(scene + "".join(f"  - {e}\n" for e in equations))
    return {e.text: e for e in check_file(path).equations}


def test_a_wedge_taken_as_fixed_in_one_equation_only(tmp_path):
    right = [
        "N - m*g*cos(beta) = m*X''*sin(beta)",
        "M*X'' = -N*sin(beta)",
        "Nf - M*g - N*cos(beta) = 0",
    ]
    found = judged(tmp_path, WEDGE, "m*s'' = m*g*sin(beta)", *right)
    assert all(found[r].verdict in ("matches", "combination") for r in right)
    wrong = found["m*s'' = m*g*sin(beta)"]
    assert wrong.diagnosis[0].kind == "moving_support", wrong.message


def test_a_small_angle_in_one_equation_only(tmp_path):
    found = judged(tmp_path, PENDULUM, "theta'' = -g/L*theta", "T - m*g*cos(theta) = m*L*theta'^2")
    assert found["T - m*g*cos(theta) = m*L*theta'^2"].verdict == "combination"
    wrong = found["theta'' = -g/L*theta"]
    assert wrong.diagnosis[0].kind == "linearized", wrong.message


def test_the_full_equation_is_not_called_linearized(tmp_path):
    found = judged(tmp_path, PENDULUM, "theta'' = -g/L*sin(theta)")
    assert found["theta'' = -g/L*sin(theta)"].verdict in ("matches", "combination")


BALL = """\
title: Bowling ball released with topspin, skidding on the lane
given: {m: kg, R: m, g: m/s^2, mu: 1, v0: m/s}
coordinates: {x: m, theta: rad}
points:
  C: [x, R]
  Q: [x, 0]
bodies:
  ball: {mass: m, center: C, inertia: 2/5*m*R^2, angle: -theta}
gravity: [0, -g]
forces:
  lane: {body: ball, at: Q, vector: [0, N]}
  skid: {body: ball, at: Q, friction: {mu: mu, normal: N, slip: [-1, 0]}}
unknowns: [N]
initial: {x: 0, "x'": v0, theta: 0, "theta'": 2*v0/R}
equations:
"""
MOMENT_SLIP = "mu*N*R = 2/5*m*R^2*theta''"  # the friction's moment with its sign slipped


def test_a_misreading_the_students_own_equation_of_that_force_refutes_comes_second(tmp_path):
    """Found by the held-out trial (p24_m3): friction drawn right in ΣF_x, its moment's sign
    slipped in ΣM_C. Reversed friction explains the moment exactly, but the student's own
    right ΣF_x shows they did not reverse it: the sign slip is the message, reversed friction
    only the alternative after it."""
    found = judged(tmp_path, BALL, "m*x'' = mu*N", "N = m*g", MOMENT_SLIP)
    assert found["m*x'' = mu*N"].verdict == "matches"
    kinds = [d.kind for d in found[MOMENT_SLIP].diagnosis if d.kind != "reference"]
    assert kinds == ["sign", "friction_direction"], found[MOMENT_SLIP].message
    assert found[MOMENT_SLIP].message.startswith("wrong: skid has the wrong sign in ΣM_C")


def test_a_misreading_the_students_equations_bear_out_or_leave_open_is_named(tmp_path):
    """The negatives: friction reversed in ΣF_x too (the student's reading throughout), or
    ΣF_x not written (nothing refutes it): reversed friction is named first."""
    both = judged(tmp_path, BALL, "m*x'' = -mu*N", "N = m*g", MOMENT_SLIP)
    assert both[MOMENT_SLIP].diagnosis[0].kind == "friction_direction"
    assert both["m*x'' = -mu*N"].diagnosis[0].kind == "friction_direction"
    alone = judged(tmp_path, BALL, "N = m*g", MOMENT_SLIP)
    assert alone[MOMENT_SLIP].diagnosis[0].kind == "friction_direction"
