"""A student's axes turned from the key's (x along the incline for the key's horizontal x):
a new instructor's correct tilted diagram had each of its four forces missing and extra,
3 of 13; against a tilted key the key's own copy in horizontal axes scored 5, and a correct
one with its coordinate measured down the slope 0. The turn is found from a known force of
the same length in both, kept only where every moving point then is the key's."""

from __future__ import annotations

import pytest

from fbdcheck.check import check_file
from fbdcheck.derivation import load_key

LEVEL = """\
given: {m: kg, g: m/s^2, beta: rad, alpha: rad, mu: 1, P: N}
coordinates: {x: m}
points:
  C: [x*cos(beta), x*sin(beta)]
bodies:
  block: {mass: m, center: C}
forces:
  weight:   {body: block, vector: [0, -m*g]}
  normal:   {body: block, vector: [-N*sin(beta), N*cos(beta)]}
  friction: {body: block, vector: [-mu*N*cos(beta), -mu*N*sin(beta)]}
  rope:     {body: block, vector: [P*cos(alpha+beta), P*sin(alpha+beta)]}
unknowns: [N]
equations:
  - m*x'' = P*cos(alpha) - m*g*sin(beta) - mu*N
  - N + P*sin(alpha) = m*g*cos(beta)
"""
TILTED = """\
given: {m: kg, g: m/s^2, beta: rad, alpha: rad, mu: 1, P: N}
coordinates: {x: m}
points:
  C: [x, 0]
bodies:
  block: {mass: m, center: C}
forces:
  W: {body: block, vector: [-m*g*sin(beta), -m*g*cos(beta)]}
  N: {body: block, vector: [0, N]}
  f: {body: block, vector: [-mu*N, 0]}
  T: {body: block, vector: [P*cos(alpha), P*sin(alpha)]}
unknowns: [N]
equations:
  - m*x'' = P*cos(alpha) - m*g*sin(beta) - mu*N
  - N = m*g*cos(beta) - P*sin(alpha)
"""
DOWN_THE_SLOPE = (
    LEVEL.replace("coordinates: {x: m}", "coordinates: {s: m}")
    .replace("C: [x*cos(beta), x*sin(beta)]", "C: [-s*cos(beta), -s*sin(beta)]")
    .replace("m*x'' =", "-m*s'' =")
)


def against(tmp_path, key_text: str, text: str):
    key, path = tmp_path / "key.yaml", tmp_path / "submission.yaml"
    key.write_text(key_text)
    path.write_text(text)
    return check_file(path, key=load_key(key))


@pytest.mark.parametrize(
    ("key", "student"),
    [(LEVEL, TILTED), (TILTED, LEVEL), (TILTED, DOWN_THE_SLOPE), (LEVEL, DOWN_THE_SLOPE)],
    ids=["tilted-for-level", "level-for-tilted", "down-the-slope-for-tilted", "renamed-only"],
)
def test_a_correct_diagram_on_turned_axes_matches_the_key(tmp_path, key, student):
    result = against(tmp_path, key, student)
    assert result.key.diagram == [], [d.message for d in result.key.diagram]
    assert all(e.verdict in ("matches", "combination") for e in result.equations)
    assert result.status == "pass"


def test_on_turned_axes_a_reversed_force_is_found_as_on_the_keys(tmp_path):
    """The negative case, derived two ways: friction drawn up the slope on tilted axes is
    found as the same slip on the key's own axes is (not four forces missing, four extra)."""
    tilted = against(tmp_path, LEVEL, TILTED.replace("[-mu*N, 0]", "[mu*N, 0]"))
    up = "[mu*N*cos(beta), mu*N*sin(beta)]"
    level = against(tmp_path, LEVEL, LEVEL.replace("[-mu*N*cos(beta), -mu*N*sin(beta)]", up))
    assert [d.kind for d in tilted.key.diagram] == [d.kind for d in level.key.diagram]
    assert [d.kind for d in level.key.diagram] == ["different_forces"]


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("[-m*g*sin(beta), -m*g*cos(beta)]", "[-m*g*sin(alpha), -m*g*cos(alpha)]"),  # tilted by α
        ("C: [x, 0]", "C: [x, x]"),  # a point no turn puts where the key's is
    ],
)
def test_no_turn_is_taken_that_does_not_fit(tmp_path, old, new):
    result = against(tmp_path, LEVEL, TILTED.replace(old, new))
    assert result.key.diagram, "a diagram that does not fit the key, turned or not"
    assert result.status == "fail"


PUCK = """\
given: {m: kg, g: m/s^2, P: N}
coordinates: {x: m, y: m}
points:
  C: [x, y]
bodies:
  puck: {mass: m, center: C}
forces:
  weight: {body: puck, vector: [0, -m*g]}
  push: {body: puck, vector: [PUSH, 0]}
equations:
  - m*x'' = PUSH
  - m*y'' = -m*g
"""
# u up and v to the left: the key's x is -v, its y is u
TURNED_PUCK = """\
given: {m: kg, g: m/s^2, P: N}
coordinates: {u: m, v: m}
points:
  C: [u, v]
bodies:
  puck: {mass: m, center: C}
forces:
  weight: {body: puck, vector: [-m*g, 0]}
  push: {body: puck, vector: [0, -P]}
equations:
  - m*u'' = -m*g
  - m*v'' = -P
"""


def test_a_renaming_that_fits_without_a_turn_is_not_turned(tmp_path):
    """Found by review: a push of m·g beside the weight fits a turn of 90° (X→-y, Y→x) as
    well as the plain renaming X→x, Y→y, and the two dropped each other: the correct puck
    with its coordinates named X, Y scored 1 of 7. The known forces decide."""
    key = PUCK.replace("PUSH", "m*g")
    student = key.replace("{x: m, y: m}", "{X: m, Y: m}").replace("[x, y]", "[X, Y]")
    student = student.replace("x''", "X''").replace("y''", "Y''")
    result = against(tmp_path, key, student)
    assert result.key.diagram == [] and result.status == "pass"


def test_a_turn_of_two_coordinates_moving_every_way_is_found_by_the_forces(tmp_path):
    """Found by review: with two free coordinates any renaming puts the point on the key's,
    so the plain one "fitted" a diagram on axes turned by 90°; its forces fit the turn."""
    result = against(tmp_path, PUCK.replace("PUSH", "P"), TURNED_PUCK)
    assert result.key.diagram == [], [d.message for d in result.key.diagram]
    wrong = TURNED_PUCK.replace("[0, -P]", "[0, P]")  # the push reversed: named as such,
    kinds = [d.kind for d in against(tmp_path, PUCK.replace("PUSH", "P"), wrong).key.diagram]
    assert kinds == ["wrong_direction"]  # the weight (gravity is down in both) sets the turn
