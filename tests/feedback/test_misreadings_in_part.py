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
