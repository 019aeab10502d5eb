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
