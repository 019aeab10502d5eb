"""Answers written with the given values (the held-out trial of issue 15, D1): an answer is
right for the problem as given when it equals the reference at the given values, as an
equation is — even while other symbols have none."""

from __future__ import annotations

import pytest

from fbdcheck.check import check_file

SCENE = """\
title: Block on a smooth incline, g given as a number
given:
  m: kg
  g: {unit: m/s^2, value: 9.81}
  beta: rad
coordinates: {s: m}
points:
  B: [s*cos(beta), -s*sin(beta)]
bodies:
  block: {mass: m, center: B}
gravity: [0, -g]
forces:
  normal: {body: block, vector: [N*sin(beta), N*cos(beta)]}
unknowns: [N]
equations:
  - s'' = g*sin(beta)
  - N = m*g*cos(beta)
answers:
"""


@pytest.mark.parametrize(
    ("answer", "verdict"),
    [
        ("s'': 9.81*sin(beta)", "correct"),  # exactly the reference at g = 9.81
        ("N: 9.81*m*cos(beta)", "correct"),
        ("N: 981/100*m*cos(beta)", "correct"),
        ("s'': 9.805*sin(beta)", "wrong"),  # beta has no value: the decimals are exact
        ("s'': 9.81*cos(beta)", "wrong"),
        ("s'': 9.5*sin(beta)", "wrong"),  # 3 % off
        ("N: 9.81*cos(beta)", "wrong"),  # m left out
    ],
)
def test_an_answer_in_the_given_values(tmp_path, answer, verdict):
    path = tmp_path / "p.yaml"
    path.write_text(SCENE + f"  {answer}\n")
    (a,) = check_file(path).answers
    assert a.verdict == verdict, (answer, a.message, a.expected)


PENDULUM = """\
title: Bob on a string, released from rest with the string horizontal
given:
  m: {unit: kg, value: 1/2}
  g: {unit: m/s^2, value: 9.81}
  L: m
coordinates: {theta: rad}
points:
  O: [0, 0]
  P: [L*sin(theta), -L*cos(theta)]
bodies:
  bob: {mass: m, center: P}
gravity: [0, -g]
forces:
  string: {body: bob, vector: [-T*sin(theta), T*cos(theta)]}
unknowns: [T]
initial: {theta: pi/2, "theta'": 0}
equations:
  - m*L*theta'' = -m*g*sin(theta)
answers:
"""


@pytest.mark.parametrize(
    ("answer", "verdict"),
    [
        ("T: 3*m*g*cos(theta)", "correct"),  # on the trajectory, in symbols
        ("T: 14.715*cos(theta)", "correct"),  # 3·m·g at m = 1/2, g = 9.81: the same numbers
        ("T: 1.5*g*cos(theta)", "correct"),
        ("T: 3*m*9.81*cos(theta)", "correct"),
        ("T: 14.7*cos(theta)", "wrong"),
        ("T: 14.715*sin(theta)", "wrong"),
        ("T: 3*g*cos(theta)", "wrong"),  # m left out
    ],
)
def test_an_answer_on_the_trajectory_in_the_given_values(tmp_path, answer, verdict):
    """A trial by a new student: T = 14.715·cos θ, exactly 3·m·g·cos θ at the given values
    and right on the motion from rest, was called wrong — each was known alone, not both."""
    path = tmp_path / "p.yaml"
    path.write_text(PENDULUM + f"  {answer}\n")
    (a,) = check_file(path).answers
    assert a.verdict == verdict, (answer, a.message, a.expected)
    if verdict == "correct":
        assert "on the trajectory" in a.message


SPRING = """\
title: A block hanging on a spring, its numbers given
given:
  m: {unit: kg, value: 2}
  k: {unit: N/m, value: 200}
  g: {unit: m/s^2, value: 9.81}
  l0: m
coordinates: {y: m}
points: {O: [0, 0], B: [0, -y]}
bodies: {block: {mass: m, center: B}}
gravity: [0, -g]
springs: {s: {body: block, at: B, anchor: O, stiffness: k, natural_length: l0, length: y}}
linearize: {about: {y: l0 + m*g/k}}
equations: ["m*y'' = m*g - k*(y - l0)"]
answers:
"""


@pytest.mark.parametrize(
    ("answer", "verdict"),
    [
        ("omega_n: sqrt(k/m)", "correct"),
        ("omega_n: 10", "correct"),  # sqrt(200/2)
        ("omega_n: 10.0", "correct"),
        ("omega_n: sqrt(200/m)", "correct"),
        ("period: pi/5", "correct"),
        ("period: 0.6283", "correct"),  # 2π/10 = 0.62832, within the 1e-3 tolerance
        ("omega_n: 9", "wrong"),
        ("omega_n: 10.5", "wrong"),  # 5 % off
        ("period: 0.7", "wrong"),
        ("period: 2*pi/5", "wrong"),
    ],
)
def test_a_natural_frequency_or_period_in_the_given_values(tmp_path, answer, verdict):
    """The same trial: omega_n = 10 for k = 200, m = 2 was wrong, "expected sqrt(k)/sqrt(m)";
    a frequency is right at the given values, and a decimal one within the tolerance."""
    path = tmp_path / "p.yaml"
    path.write_text(SPRING + f"  {answer}\n")
    (a,) = check_file(path).answers
    assert a.verdict == verdict, (answer, a.message, a.expected)
