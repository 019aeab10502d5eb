"""Numerical extremes: the exact mode stays right where float64 does not."""

import pytest

from tests.support import PROBLEMS

WIDE_RANGE = """\
title: A speck pushed hard — parameters from 1e-30 to 1e30 in one equation
given:
  m: {unit: kg, value: 1e-30}
  P: {unit: N, value: 1e30}
  c: {unit: N*s/m, value: 1.0e-12}
coordinates: {x: m}
points: {C: [x, 0]}
bodies: {speck: {mass: m, center: C}}
forces:
  push: {body: speck, vector: [P - c*x', 0]}
equations:
  - m*x'' = P - c*x'
"""

CANCELLATION = """\
title: Two masses M and m glued together — cancellation
given:
  M: {unit: kg, value: 1e12}
  m: {unit: kg, value: 1e-12}
  F: {unit: N, value: 1}
coordinates: {x: m}
points: {C: [x, 0]}
bodies: {pair: {mass: M + m, center: C}}
forces:
  push: {body: pair, vector: [F, 0]}
equations:
  - (M + m)*x'' = F
"""


@pytest.mark.parametrize("mode", ["fast", "exact", "proof"])
def test_wide_range_of_parameters_is_accepted(check_yaml, mode):
    assert [e.verdict for e in check_yaml(WIDE_RANGE, mode=mode).equations] == ["matches"]


def test_tiny_wrong_term_is_caught_exactly_but_not_by_float(check_yaml):
    text = WIDE_RANGE.replace("  - m*x'' = P - c*x'", "  - m*x'' = P*(1 + 1e-11) - c*x'")
    assert check_yaml(text, mode="exact").equations[0].verdict == "wrong"
    assert check_yaml(text, mode="fast").equations[0].verdict == "matches"  # float's blind spot


def test_cancellation_exact_accepts_float_rejects(check_yaml):
    # (M + m)^2 - M^2 - M*m = m*(M + m): right, but 1e24 - 1e24 in float64 loses m entirely
    text = CANCELLATION.replace("(M + m)*x'' = F", "(M + m)^2*x'' - M^2*x'' - M*m*x'' = m*F")
    assert check_yaml(text, mode="exact").equations[0].verdict == "matches"
    assert check_yaml(text, mode="fast").equations[0].verdict != "matches"


def test_rounded_third_is_reported_as_rounding(variant):
    result = variant("rolling-disk-icr", "3/2*m*R^2*theta''", "1.5*m*R^2*theta''")
    assert result.equations[2].verdict == "matches"  # 1.5 is exactly 3/2
    result = variant("rolling-disk-icr", "x'': 2/3*g*sin(beta)", "x'': 0.6666666667*g*sin(beta)")
    assert result.answers[0].verdict == "wrong"
    result = variant("yo-yo", "1/2*m*r^2*theta'' = T*r", "0.3333333333*m*r^2*theta'' = 2/3*T*r")
    e = result.equations[1]
    assert e.verdict == "wrong"
    assert "rounding?" in e.message and "1/3 for 0.3333333333" in e.message
    assert e.diagnosis[0].kind == "rounding"


def test_a_rounded_decimal_is_named_as_written_on_either_side(variant):
    """On the right-hand side 0.3333333333 becomes −0.3333333333 in lhs − rhs; the message
    names it as the student wrote it (a stop once said "-1/3 for -0.3333333333")."""
    result = variant("yo-yo", "1/2*m*r^2*theta'' = T*r", "2/3*T*r = 0.3333333333*m*r^2*theta''")
    e = result.equations[1]
    assert e.verdict == "wrong" and "1/3 for 0.3333333333" in e.message, e.message
    assert "-1/3" not in e.message and "-0.3333333333" not in e.message
    result = variant("yo-yo", "1/2*m*r^2*theta'' = T*r", "-0.3333333333*m*r^2*theta'' = -2/3*T*r")
    assert "-1/3 for -0.3333333333" in result.equations[1].message  # written negative


def test_a_genuinely_wrong_decimal_is_not_called_rounding(variant):
    result = variant("yo-yo", "1/2*m*r^2*theta'' = T*r", "0.3*m*r^2*theta'' = 2/3*T*r")
    assert result.equations[1].verdict == "wrong" and "rounding" not in result.equations[1].message


SMALL_ANGLE = (PROBLEMS / "rod-pinned.yaml").read_text() + "instant: {theta: 1e-20}\n"


def test_tiny_angle_instant_is_exact(check_yaml):
    result = check_yaml(SMALL_ANGLE)
    assert [e.verdict for e in result.equations] == ["matches"] * 3
    # the small-angle approximation sin(theta) ~ theta is not exact, even at 1e-20
    approx = check_yaml(SMALL_ANGLE.replace("-m*g*L/2*sin(theta)", "-m*g*L/2*theta"))
    assert approx.equations[2].verdict == "wrong"
    fast = check_yaml(SMALL_ANGLE.replace("-m*g*L/2*sin(theta)", "-m*g*L/2*theta"), mode="fast")
    assert fast.equations[2].verdict == "matches"  # float's blind spot


def test_near_right_angle_instant_is_exact(check_yaml):
    text = (PROBLEMS / "rod-pinned.yaml").read_text() + "instant: {theta: pi/2 - 1e-10}\n"
    assert [e.verdict for e in check_yaml(text).equations] == ["matches"] * 3
    dropped = text.replace("cos(theta)*theta'' - sin(theta)*theta'^2", "- sin(theta)*theta'^2")
    assert check_yaml(dropped).equations[0].verdict == "wrong"


CRANK = """\
title: Block driven by a light crank — singular at theta = pi/2
given: {m: kg, L: m, g: m/s^2, P: N}
coordinates: {theta: rad}
points: {B: [L*sin(theta), 0]}
bodies: {block: {mass: m, center: B}}
forces:
  push:   {body: block, vector: [P, 0]}
  ground: {body: block, vector: [0, N]}
gravity: [0, -g]
unknowns: [N]
equations:
  - P = m*L*(cos(theta)*theta'' - sin(theta)*theta'^2)
  - N = m*g
"""


def test_near_singular_configuration_is_reported(check_yaml):
    assert check_yaml(CRANK).status == "pass"
    at_dead_centre = check_yaml(CRANK + "instant: {theta: pi/2}\n")
    assert at_dead_centre.status == "fail"
    assert "lose rank" in at_dead_centre.problems[0] and "theta''" in at_dead_centre.problems[0]


def test_instant_is_checked_there_and_generically(variant):
    at_instant = variant("rod-released-horizontal", "  - Ox = 0", "  - Ox = 0")
    assert "not in general" in at_instant.equations[0].message


SHELF_VALUES = """title: A shelf under a triangular load, in numbers
given:
  w0: {unit: N/m, value: 600}
  L: {unit: m, value: 2}
points: {A: [0, 0], B: [L, 0]}
bodies: {shelf: {}}
forces:
  load: {body: shelf, distributed: {from: A, to: B, per_length: [0, -w0*s/L]}}
  pin: {body: shelf, at: A, vector: [Ax, Ay]}
  roller: {body: shelf, at: B, vector: [0, By]}
unknowns: [Ax, Ay, By]
moments: {shelf: A}
equations:
  - Ax = 0
  - Ay + By = 600
  - MOMENT
"""


@pytest.mark.parametrize(
    ("moment", "note"),
    [  # w0*L^2/3 = 800 = 2*By: right for the given values once the decimals are exact
        ("2*By = 600*1.3333333333", "matches if you meant 800 for 799.99999998"),
        ("2*By = 799.99999998", "matches if you meant 800 for 799.99999998"),
    ],
)
def test_a_rounded_decimal_right_only_for_the_given_values_is_reported_as_rounding(
    check_yaml, moment, note
):
    e = check_yaml(SHELF_VALUES.replace("MOMENT", moment)).equations[2]
    assert e.verdict == "wrong" and note in e.message, e.message
    assert e.diagnosis[0].kind == "rounding"
    # a real slip stays a plain wrong: no fraction nearby makes it right
    slip = check_yaml(SHELF_VALUES.replace("MOMENT", "2*By = 600*1.4")).equations[2]
    assert slip.verdict == "wrong" and "rounding?" not in slip.message


CRATE_VALUES = """title: A crate on a 30 degree ramp, in numbers
given:
  m: {unit: kg, value: 2}
  g: {unit: m/s^2, value: 9.81}
  beta: {unit: rad, value: pi/6}
coordinates: {s: m}
points: {C: [s*cos(beta), s*sin(beta)]}
bodies: {crate: {mass: m, center: C}}
gravity: [0, -g]
forces:
  ramp: {body: crate, vector: [-N*sin(beta), N*cos(beta)]}
unknowns: [N]
equations:
  - m*s'' = -m*g*sin(beta)
  - NORMAL
"""


@pytest.mark.parametrize(
    ("normal", "tolerance", "noted"),
    [
        ("N = 2*9.81*0.866", "", True),  # cos 30° rounded: 3e-5 off at the given values
        ("N = 16.99", "", True),
        ("N = 2*9.81*0.5", "", False),  # sin for cos: a slip, not a rounding
        ("N = 2*9.81*0.86", "", False),  # 0.7 % off: beyond the default 1e-3
        ("N = 2*9.81*0.86", "tolerance: 1e-2\n", True),  # within a stated 1e-2
    ],
)
def test_a_decimal_equation_within_the_tolerance_at_the_given_values_is_noted_as_rounding(
    check_yaml, normal, tolerance, noted
):
    """Numbers are exact as written — the verdict stays wrong — but a rounded cos 30° is
    told as a rounding, not read as a slip along a direction of its own (the second
    trial's slide-incline: 'N is used where its component belongs: along [-424773*…]')."""
    e = check_yaml(tolerance + CRATE_VALUES.replace("NORMAL", normal)).equations[1]
    assert e.verdict == "wrong"
    assert ("rounding?" in e.message) == noted, e.message
    if noted:
        assert "at the given values it is off by" in e.message
        assert e.diagnosis[0].kind == "rounding"
