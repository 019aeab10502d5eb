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


UNCOUPLED = """\
title: Two blocks, each on its own spring, the numbers given
given:
  m1: {unit: kg, value: 1}
  m2: {unit: kg, value: 1}
  k1: {unit: N/m, value: 100}
  k2: {unit: N/m, value: 1}
  l: m
coordinates: {x1: m, x2: m}
points: {O: [0, 0], B1: [x1, 0], B2: [x2, 1], O2: [0, 1]}
bodies:
  block1: {mass: m1, center: B1}
  block2: {mass: m2, center: B2}
springs:
  s1: {body: block1, at: B1, anchor: O, stiffness: k1, natural_length: l, length: x1}
  s2: {body: block2, at: B2, anchor: O2, stiffness: k2, natural_length: l, length: x2}
unknowns: []
linearize: {about: {x1: l, x2: l}}
equations:
  - m1*x1'' = -k1*(x1 - l)
  - m2*x2'' = -k2*(x2 - l)
answers:
"""


@pytest.mark.parametrize(
    ("answers", "verdicts"),
    [
        (["omega_1: 1", "omega_2: 10"], ["correct", "correct"]),  # lowest first, as given
        (["omega_1: 10", "omega_2: 1"], ["wrong", "wrong"]),
        (["omega_1: 1.0", "omega_2: 10.0"], ["correct", "correct"]),
        (["omega_1: sqrt(k2/m2)", "omega_2: sqrt(k1/m1)"], ["correct", "correct"]),
        (["omega_1: sqrt(k1/m1)", "omega_2: sqrt(k2/m2)"], ["wrong", "wrong"]),
    ],
)
def test_frequencies_are_numbered_from_the_lowest_at_the_given_values(tmp_path, answers, verdicts):
    """A review: the order was taken at primes (k1 = 5, k2 = 7 …), not at the given values,
    so the right 1 and 10 (k1 = 100, k2 = 1) were 'a natural frequency, but not this one'."""
    path = tmp_path / "p.yaml"
    path.write_text(UNCOUPLED + "".join(f"  {a}\n" for a in answers))
    assert [a.verdict for a in check_file(path).answers] == verdicts


def test_three_frequencies_in_numbers_and_decimals(tmp_path):
    from tests.mechanics.test_oscillation import THREE

    numbers = "given: {m: {unit: kg, value: 1}, k: {unit: N/m, value: 2}, l: m}"
    text = THREE.replace("given: {m: kg, k: N/m, l: m}", numbers).split("answers:")[0]
    path = tmp_path / "p.yaml"
    for answers, verdicts in [
        (["omega_1: sqrt(4 - 2*sqrt(2))", "omega_2: 2"], ["correct", "correct"]),
        (["omega_1: 1.0824", "omega_2: 2.0", "omega_3: 2.6131"], ["correct"] * 3),
        (["omega_1: 2", "omega_2: 1.0824"], ["wrong", "wrong"]),
        (["omega_1: 1.2"], ["wrong"]),
    ]:
        path.write_text(text + "answers:\n" + "".join(f"  {a}\n" for a in answers))
        found = check_file(path).answers
        assert [a.verdict for a in found] == verdicts, (answers, [a.message for a in found])


@pytest.mark.parametrize("answer", ["omega_n: 10 - k/10", "period: 2*pi/(k/20 - 20)"])
def test_a_frequency_negative_at_the_given_values_is_wrong(tmp_path, answer):
    path = tmp_path / "p.yaml"
    path.write_text(SPRING + f"  {answer}\n")
    (a,) = check_file(path).answers
    assert a.verdict == "wrong" and "is positive" in a.message
