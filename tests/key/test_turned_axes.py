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


def equation_points(result, key_text: str, tmp_path) -> dict[str, str]:
    """The points of each of the key's equations, as the default rubric gives them."""
    from fbdcheck.grading.rubric import Rubric, score

    key = tmp_path / "key.yaml"
    key.write_text(key_text)
    parts = score(result, load_key(key), Rubric()).parts
    return {p.name.removeprefix("equation "): str(p.points) for p in parts if "equation" in p.name}


WRONG_NORMAL = ("N = m*g*cos(beta) - P*sin(alpha)", "N = m*g*cos(beta) + P*sin(alpha)")
X, Y = "block: forces along x", "block: forces along y"


def test_on_turned_axes_one_wrong_equation_costs_what_it_costs_on_the_keys(tmp_path):
    """Found at stop 32: on incline axes, with the normal equation wrong, the right equation
    along the slope is ΣF_x and ΣF_y combined, so it covered neither of the level key's: 1 of
    4 equation points where the tilted key gave 3. Each direction of the right equations
    beyond the key's rows they cover earns a row, the wrong equation's target taken last."""
    student = TILTED.replace(*WRONG_NORMAL)
    level = against(tmp_path, LEVEL, student)
    assert level.key.covered == [False, False]  # the key's rows, one by one: neither
    assert level.key.credited == [True, False]  # by rank: one, not the one aimed at
    assert equation_points(level, LEVEL, tmp_path) == {X: "2", Y: "1"}  # 1: a sign, half
    tilted = against(tmp_path, TILTED, student)  # the same file on the key's own axes
    assert equation_points(tilted, TILTED, tmp_path) == {X: "2", Y: "1"}


ALONG = "m*x'' = P*cos(alpha) - m*g*sin(beta) - mu*N"  # TILTED's right equation along the slope


@pytest.mark.parametrize(
    ("old", "new"),
    [
        (ALONG, ALONG.replace("P*cos", "-P*cos")),  # both wrong
        (WRONG_NORMAL[1], ALONG),  # the one along the slope twice, the normal one left out
    ],
    ids=["both-wrong", "one-right-twice"],
)
def test_credit_by_rank_is_never_more_than_the_right_equations_hold(tmp_path, old, new):
    """The negative cases: two wrong equations earn no row (their partial credit only), and
    the right equation along the slope earns one row of the two, even written twice."""
    student = TILTED.replace(*WRONG_NORMAL).replace(old, new)
    result = against(tmp_path, LEVEL, student)
    right = sum(e.verdict in ("matches", "combination") for e in result.equations)
    assert result.key.credited.count(True) == min(right, 1), result.key.credited


CRATE = """\
given: {m: kg, b: m, h: m, H: m, g: m/s^2}
points:
  G: [0, h/2]
  Q: [-b/2, H]
  K: [b/2, 0]
bodies:
  crate: {mass: m, center: G}
gravity: [0, -g]
forces:
  push: {body: crate, at: Q, vector: [P, 0]}
  normal: {body: crate, at: K, vector: [0, N]}
  friction: {body: crate, at: K, vector: [-F, 0]}
unknowns: [P, N, F]
moments: {crate: K}
equations:
  - P = F
  - N = m*g
  - P*H = m*g*b/2
"""


def test_moments_about_another_point_earn_the_keys_moment_row(tmp_path):
    """The same class on a rigid body: moments about the centre for the key's about the
    corner, ΣF_y wrong. ΣM_G is ΣM_K with ΣF_x and ΣF_y, so it covered no row of the key's
    and earned nothing (3 of 6); now the moment row (ΣF_y, aimed at, keeps its half)."""
    student = CRATE.replace("moments: {crate: K}", "moments: {crate: G}")
    student = student.replace("  - N = m*g\n", "  - N = -m*g\n")  # a sign slip
    student = student.replace("P*H = m*g*b/2", "N*b/2 = P*(H - h/2) + F*h/2")
    result = against(tmp_path, CRATE, student)
    assert result.key.covered == [True, False, False]
    x, y, moment = (f"crate: {e}" for e in ("forces along x", "forces along y", "moments about K"))
    assert equation_points(result, CRATE, tmp_path) == {x: "2", y: "1", moment: "2"}


def test_a_right_equation_in_the_given_values_counts_with_them(tmp_path):
    """Found by review: an equation right only for the given values (9.81 for g) kept its
    row without them, outside the span. A correct file scored 7 of 9, and the same equation
    written once with g and once with 9.81 earned two rows; counted with the values put in,
    the correct file has full marks and the pair earns one row."""
    key = TILTED.replace("g: m/s^2", "g: {unit: m/s^2, value: 9.81}")
    in_numbers = TILTED.replace("N = m*g*cos(beta)", "N = m*9.81*cos(beta)")
    result = against(tmp_path, key, in_numbers.replace("g: m/s^2", "g: {unit: m/s^2, value: 9.81}"))
    assert result.status == "pass"
    assert equation_points(result, key, tmp_path) == {X: "2", Y: "2"}
    twice = key.replace(f"  - {ALONG}\n", "  - N = m*9.81*cos(beta) - P*sin(alpha)\n")
    result = against(tmp_path, key, twice)
    assert equation_points(result, key, tmp_path) == {X: "0", Y: "2"}


def test_a_zero_row_of_the_key_does_not_block_the_credit(tmp_path):
    """Found by review: the key's block as a rigid body that does not turn has 0 = 0 for its
    moments about C, covered by anything; counted as a direction taken, it left no room for
    the turned student's right equation (0 for ΣF_x, where the particle key gives 2)."""
    rigid = ("given: {m: kg,", "given: {I: kg*m^2, m: kg,")
    body = ("block: {mass: m, center: C}", "block: {mass: m, center: C, inertia: I, angle: 0}")
    moments = ("unknowns: [N]", "moments: {block: C}\nunknowns: [N]")
    key = LEVEL.replace(*rigid).replace(*body).replace(*moments)
    student = TILTED.replace(*WRONG_NORMAL).replace(*rigid).replace(*body).replace(*moments)
    points = equation_points(against(tmp_path, key, student), key, tmp_path)
    assert points == {X: "2", Y: "1", "block: moments about C": "2"}


def test_the_credit_shows_in_a_column_of_the_equations_kind(tmp_path):
    """Found by review: ΣM about the centre alone, for the key's ΣM about the corner, earned
    one row by rank and showed it as the key's ΣF_x (the first in the key's order). The
    key's rows of a dimension a right combination has are taken first: the moment column."""
    student = CRATE.replace("moments: {crate: K}", "moments: {crate: G}")
    student = student.replace("  - P = F\n  - N = m*g\n", "")
    student = student.replace("P*H = m*g*b/2", "N*b/2 = P*(H - h/2) + F*h/2")
    points = equation_points(against(tmp_path, CRATE, student), CRATE, tmp_path)
    x, y, moment = (f"crate: {e}" for e in ("forces along x", "forces along y", "moments about K"))
    assert points == {x: "0", y: "0", moment: "2"}
