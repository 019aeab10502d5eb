"""A moment taken as the arm's length times the whole force, |r|·|F|: a boom held by a
3-4-5 cable, ``4*T = 2*m*g + 4*P`` for 4·(3/5·T) (a new student's file: it was "does not
follow from the free-body diagram")."""

from __future__ import annotations

import pytest

BOOM = """\
title: Wall bracket, a boom pinned at A and held by a cable from B to C
given: {m: kg, g: m/s^2, P: N}
points:
  A: [0, 0]
  B: [4, 0]
  G: [2, 0]
  C: [0, 3]
bodies:
  boom: {mass: m, center: G}
gravity: [0, -g]
forces:
  cable: {body: boom, at: B, vector: [-4/5*T, 3/5*T]}
  load: {body: boom, at: B, vector: [0, -P]}
  pin: {body: boom, at: A, vector: [Ax, Ay]}
unknowns: [Ax, Ay, T]
moments: {boom: A}
equations:
  - Ax - 4/5*T = 0
  - Ay + 3/5*T = m*g + P
  - 12/5*T = 2*m*g + 4*P
"""
MOMENT = "  - 12/5*T = 2*m*g + 4*P"


def test_the_boom_is_right_as_written(check_yaml):
    assert check_yaml(BOOM).status == "pass"


@pytest.mark.parametrize("written", ["  - 4*T = 2*m*g + 4*P", "  - -4*T = -2*m*g - 4*P"])
def test_the_whole_force_times_the_arm_is_named(check_yaml, written):
    eq = check_yaml(BOOM.replace(MOMENT, written)).equations[2]
    assert eq.verdict == "wrong"
    first = eq.diagnosis[0]
    assert first.kind == "moment_arm" and "not |r|·|F|" in first.message, eq.diagnosis
    assert first.message.endswith(("12*T/5, not 4*T", "-12*T/5, not -4*T")), first.message


def test_a_force_at_right_angles_to_its_arm_has_no_such_slip(check_yaml):
    """The load at B is at right angles to AB: |r|·|F| is its moment, so a slip of its
    term is read otherwise (its sign here), never as this one."""
    eq = check_yaml(BOOM.replace(MOMENT, "  - 12/5*T = 2*m*g - 4*P")).equations[2]
    assert eq.verdict == "wrong"
    assert eq.diagnosis[0].kind == "sign"
    assert all("|r|·|F|" not in d.message for d in eq.diagnosis)
