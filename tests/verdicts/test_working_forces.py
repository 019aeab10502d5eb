"""Which forces do work, for the energy feedback: a rope drawn as two forces (its tension
on the block and on the pulley's rim) does none when it does not slip — a new user's
Atwood machine was told "rope1_on_pulley, …, rope2_on_block do work here, so T + V is
not constant" of a scene whose T + V is constant."""

from __future__ import annotations

import pytest

ATWOOD = """\
title: Two masses over a uniform disk pulley pinned at its centre
given: {m1: kg, m2: kg, M: kg, R: m, g: m/s^2, c: N*m*s}
coordinates: {y1: m, y2: m, theta: rad}
points:
  O: [0, 0]
  A1: [-R, 0]
  A2: [R, 0]
  P1: [-R, y1]
  P2: [R, y2]
bodies:
  pulley: {mass: M, center: O, inertia: M*R^2/2, angle: theta}
  block1: {mass: m1, center: P1}
  block2: {mass: m2, center: P2}
forces:
  pin: {body: pulley, at: O, vector: [Ox, Oy]}
  rope1_on_pulley: {body: pulley, at: A1, vector: [0, -T1]}
  rope2_on_pulley: {body: pulley, at: A2, vector: [0, -T2]}
  rope1_on_block: {body: block1, vector: [0, T1]}
  rope2_on_block: {body: block2, vector: [0, T2]}
gravity: [0, -g]
unknowns: [Ox, Oy, T1, T2]
constraints:
  - y1 = -R*theta
  - y2 = R*theta
moments: {pulley: O}
initial: {theta: 0, "theta'": 0}
equations:
  - (m1 + m2 + M)*R^2*theta'^2/2 + (m2 - m1)*g*R*theta = 0
"""


def test_a_rope_drawn_as_two_forces_does_no_work(check_yaml):
    """The pulley's kinetic energy slipped (M for M/2): the message is about T and V."""
    message = check_yaml(ATWOOD).equations[0].message
    assert message.startswith("wrong: as an energy equation")
    assert "do no net non-conservative work" in message and "do work" not in message


@pytest.mark.parametrize(
    ("old", "new", "working"),
    [
        # the rope slips on the rim: block 1 moves twice as fast as the rim
        ("  - y1 = -R*theta", "  - y1 = -2*R*theta", "rope1_on_pulley, rope1_on_block do"),
        # a bearing's friction couple on the pulley: it alone does work
        (
            "moments:",
            "couples:\n  bearing: {body: pulley, moment: -c*theta'}\nmoments:",
            "couple bearing does",
        ),
    ],
)
def test_forces_whose_work_does_not_cancel_are_named(check_yaml, old, new, working):
    text = ATWOOD.replace(old, new)
    assert text != ATWOOD
    message = check_yaml(text).equations[0].message
    assert f"— {working} work here" in message, message
