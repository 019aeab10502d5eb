"""A first integral written in the declared generalized speeds: a new user's torque-free
body, ``I1*w1^2 + I2*w2^2 + I3*w3^2 = 2*E``, was always undecided ("its time derivative
follows from the constraints", in a scene without any), a wrong constant too: w1 was
differentiated as a constant. Its speeds are now the rates they stand for."""

from __future__ import annotations

import pytest

BODY = """\
title: Torque-free asymmetric body
given: {I1: kg*m^2, I2: kg*m^2, I3: kg*m^2, E: J}
coordinates: {ψ: rad, θ: rad, φ: rad}
frames:
  B: {rotations: [[z, ψ], [x, θ], [z, φ]]}
speeds:
  w1: ψ'*sin(θ)*sin(φ) + θ'*cos(φ)
  w2: ψ'*sin(θ)*cos(φ) - θ'*sin(φ)
  w3: ψ'*cos(θ) + φ'
points:
  C: [0, 0, 0]
bodies:
  body: {mass: 1, center: C, frame: B, inertia: [I1, I2, I3]}
INITIAL
equations:
  - I1*w1' = (I2 - I3)*w2*w3
  - I2*w2' = (I3 - I1)*w3*w1
  - I3*w3' = (I1 - I2)*w1*w2
  - INTEGRAL
"""
SPINNING = """initial: {ψ: 0, θ: pi/2, φ: 0, "ψ'": 0, "θ'": 0, "φ'": 1}"""  # w = (0, 0, 1)


def judged(check_yaml, integral: str, initial: str = SPINNING):
    text = BODY.replace("INITIAL", initial).replace("INTEGRAL", integral)
    return check_yaml(text).equations[3]


@pytest.mark.parametrize(
    "integral",
    [
        "I1*w1^2 + I2*w2^2 + I3*w3^2 = I3",  # 2T, from w = (0, 0, 1)
        "I1^2*w1^2 + I2^2*w2^2 + I3^2*w3^2 = I3^2",  # |H_C|², the other integral
    ],
)
def test_an_integral_in_the_speeds_is_a_first_integral_with_its_constant(check_yaml, integral):
    eq = judged(check_yaml, integral)
    assert eq.verdict == "combination", eq.message
    assert "its constant matches the initial state" in eq.message


@pytest.mark.parametrize(
    ("integral", "why"),
    [
        ("I1*w1^2 + I2*w2^2 + I3*w3^2 = 2*I3", "its rate is right but its constant is not"),
        ("I1^2*w1^2 + I2^2*w2^2 + I3^2*w3^2 = I3", "its rate is right but its constant is not"),
        ("I1*w1^2 + 2*I2*w2^2 + I3*w3^2 = I3", "as an energy equation"),  # a slipped inertia
    ],
)
def test_a_wrong_integral_in_the_speeds_is_wrong(check_yaml, integral, why):
    eq = judged(check_yaml, integral)
    assert eq.verdict == "wrong", eq.message
    assert why in eq.message and "constraints" not in eq.message


def test_without_an_initial_state_its_constant_is_not_checked(check_yaml):
    eq = judged(check_yaml, "I1*w1^2 + I2*w2^2 + I3*w3^2 = 2*E", initial="")
    assert eq.verdict == "combination"
    assert "its constant is not checked" in eq.message
