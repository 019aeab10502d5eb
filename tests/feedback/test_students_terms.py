"""Feedback in the student's own terms (issue 15, findings 1–2): the expected equation and
every term of a message along the direction the student projected on, in their coordinates,
with their sign convention and their numbers as written — and each repaired equation is
itself checked correct (a second derivation of what the message claims)."""

from __future__ import annotations

import re

import pytest

from fbdcheck.check import check_file
from tests.support import PROBLEMS as PROBLEMS_DIR
from tests.support import problem_text

INCLINE = """\
title: Block on a rough incline, resolved in horizontal and vertical axes
given: {m: kg, g: m/s^2, beta: rad}
coordinates: {s: m}
points:
  B: [s*cos(beta), -s*sin(beta)]
bodies:
  block: {mass: m, center: B}
forces:
  normal: {body: block, vector: [N*sin(beta), N*cos(beta)]}
  friction: {body: block, vector: [-F*cos(beta), F*sin(beta)]}
gravity: [0, -g]
unknowns: [N, F]
equations:
"""

ELASTIC = """\
title: Elastic pendulum, equations in polar axes
given: {m: kg, k: N/m, l0: m, g: m/s^2}
coordinates: {r: m, theta: rad}
points:
  O: [0, 0]
  B: [r*sin(theta), -r*cos(theta)]
bodies:
  bob: {mass: m, center: B}
springs:
  cord: {body: bob, at: B, anchor: O, stiffness: k, natural_length: l0, length: r}
gravity: [0, -g]
equations:
"""

SPOOL = """\
title: Spool pulled at an angle by a string from its hub, rolling without slipping
given: {m: kg, I: kg*m^2, R: m, r: m, P: N, g: m/s^2, phi: rad}
coordinates: {x: m, theta: rad}
points:
  C: [x, R]
  Q: [x, 0]
  A: [x, R - r]
bodies:
  spool: {mass: m, center: C, inertia: I, angle: -theta}
forces:
  pull: {body: spool, at: A, vector: [P*cos(phi), P*sin(phi)]}
  normal: {body: spool, at: Q, vector: [0, N]}
  friction: {body: spool, at: Q, vector: [-F, 0]}
gravity: [0, -g]
unknowns: [N, F]
constraints:
  - x = R*theta
equations:
"""


def checked(tmp_path, scene: str, *equations: str, name: str = "p.yaml"):
    path = tmp_path / name
    path.write_text(scene + "".join(f"  - {e}\n" for e in equations))
    return check_file(path)


def only(result, text: str):
    (found,) = [e for e in result.equations if e.text == text]
    return found


def expected_is_correct(tmp_path, scene: str, expected: str) -> bool:
    """The expected equation, as printed, parses back and is right for the same scene."""
    result = checked(tmp_path, scene, expected, name="again.yaml")
    return result.equations[0].verdict in ("matches", "combination")


def test_a_weight_magnitude_normal_to_an_incline_is_named_along_that_normal(tmp_path):
    result = checked(tmp_path, INCLINE, "N = m*g", "m*s'' = m*g*sin(beta) - F")
    wrong = only(result, "N = m*g")
    assert wrong.verdict == "wrong"
    assert [d.kind for d in wrong.diagnosis][0] == "mass_for_weight", wrong.message
    assert wrong.aim is not None and wrong.aim.quantity == "force"
    assert wrong.aim.along == "[sin(beta), cos(beta)]"
    assert wrong.aim.expected == "N = g*m*cos(beta)"  # not the inertial y equation
    assert "N*cos(beta)" not in wrong.message
    assert expected_is_correct(tmp_path, INCLINE, wrong.aim.expected)
    assert only(result, "m*s'' = m*g*sin(beta) - F").verdict in ("matches", "combination")


@pytest.mark.parametrize(
    ("equation", "kind", "term"),
    [
        ("m*s'' = m*g*sin(beta) + F", "sign", "-F"),
        ("m*s'' = m*g*sin(beta)", "missing_force", "-F"),
        ("-2*N = -2*m*g*sin(beta)", "component", "-2*g*m*cos(beta)"),  # their scale and sign
    ],
)
def test_slips_along_the_incline_are_worded_in_the_students_equation(
    tmp_path, equation, kind, term
):
    wrong = only(checked(tmp_path, INCLINE, equation), equation)
    first = wrong.diagnosis[0]
    assert (first.kind, first.term) == (kind, term), wrong.message
    assert wrong.aim is not None and "beta" in wrong.aim.along  # a direction of their own
    assert expected_is_correct(tmp_path, INCLINE, wrong.aim.expected)


def test_a_missing_coriolis_term_is_given_along_e_theta_not_as_an_x_or_y_projection(tmp_path):
    written = "m*r*theta'' = -m*g*sin(theta)"
    wrong = only(checked(tmp_path, ELASTIC, written), written)
    first = wrong.diagnosis[0]
    assert first.kind == "missing_coriolis"
    assert first.term == "2*m*r'*theta'"  # no sin(theta) to look for
    assert "sin(theta)^2" not in wrong.aim.expected
    assert "2*m*r'*theta'" in wrong.aim.expected and "theta''" in wrong.aim.expected
    assert expected_is_correct(tmp_path, ELASTIC, wrong.aim.expected)


def test_a_missing_centripetal_term_is_given_along_e_r(tmp_path):
    written = "m*r'' = m*g*cos(theta) - k*(r - l0)"
    wrong = only(checked(tmp_path, ELASTIC, written), written)
    assert (wrong.diagnosis[0].kind, wrong.diagnosis[0].term) == (
        "missing_centripetal",
        "m*r*theta'^2",
    )
    assert wrong.aim.expected.startswith("m*r'' = ")  # their r'', on their left
    assert expected_is_correct(tmp_path, ELASTIC, wrong.aim.expected)


def test_right_polar_equations_get_no_diagnosis(tmp_path):
    right = [
        "m*(r'' - r*theta'^2) = m*g*cos(theta) - k*(r - l0)",
        "m*(r*theta'' + 2*r'*theta') = -m*g*sin(theta)",
    ]
    result = checked(tmp_path, ELASTIC, *right)
    assert [e.verdict for e in result.equations] == ["combination", "combination"]
    assert all(not e.diagnosis and e.aim is None for e in result.equations)


def test_expected_keeps_the_students_coordinate_and_sides(tmp_path):
    """Not ``-F + g*m*sin(beta) = R*m*theta''`` for a student who wrote ``m*x''``."""
    text = problem_text("rolling-disk-icr")
    written = "m*x'' = m*g*sin(beta) + F"
    scene = text.replace("  - m*x'' = m*g*sin(beta) - F\n", f"  - {written}\n")
    path = tmp_path / "disk.yaml"
    path.write_text(scene)
    wrong = only(check_file(path), written)
    assert wrong.aim.expected == "m*x'' = -F + g*m*sin(beta)"
    assert wrong.diagnosis[-1].kind == "reference"
    assert wrong.diagnosis[-1].message == wrong.aim.expected


def test_numbers_are_shown_as_written(tmp_path):
    text = problem_text("rolling-disk-icr").replace("m*g*", "m*9.81*")
    text = text.replace("  - m*x'' = m*9.81*sin(beta) - F\n", "  - m*x'' = m*9.81*sin(beta) + F\n")
    text = text.replace("  - N = m*9.81*cos(beta)\n", "  - N = m*9.81\n")
    path = tmp_path / "disk.yaml"
    path.write_text(text)
    result = check_file(path)
    said = " ".join(e.message + " ".join(d.message for d in e.diagnosis) for e in result.equations)
    assert "9.81" in said
    assert "981" not in said.replace("9.81", "")


def test_a_moment_equation_of_a_spool_is_aimed_at_moments(tmp_path):
    """Finding 1: a wrong moment equation (every term N·m) is not "aimed at forces along x"."""
    right = ["m*x'' = P*cos(phi) - F", "N + P*sin(phi) = m*g", "I*theta'' = F*R - P*r*cos(phi)"]
    wrong_one = "I*theta'' = F*R + P*r*cos(phi)"
    result = checked(tmp_path, SPOOL, *right[:2], wrong_one)
    assert [e.verdict for e in result.equations][:2] == ["matches", "matches"]
    wrong = only(result, wrong_one)
    assert wrong.verdict == "wrong"
    assert wrong.aim.quantity == "moment" and wrong.target == "spool: moments about C"
    assert wrong.diagnosis[0].kind == "sign" and wrong.diagnosis[0].subject == "pull"
    assert expected_is_correct(tmp_path, SPOOL, wrong.aim.expected)
    correct = checked(tmp_path, SPOOL, *right, name="right.yaml")
    assert [e.verdict for e in correct.equations] == ["matches"] * 3


def test_every_printed_expected_equation_of_a_shipped_problem_parses_back_correct(tmp_path):
    """For each shipped problem's first equation made wrong by dropping a term, the expected
    equation printed (a repair or the reference) is itself right for the problem."""
    tried = 0
    for name in (
        "rolling-disk-icr", "yo-yo", "cart-pendulum", "unbalanced-wheel",
        "spring-mass-incline-damped", "block-rough-incline", "driven-wheel",
    ):  # fmt: skip
        text = problem_text(name)
        first = re.search(r"equations:\n  - (.*)\n", text)
        assert first is not None
        equation = first.group(1)
        lhs, rhs = equation.split("=")
        terms = re.split(r"(?<=[^*/^(])\s*(?=[-+])", rhs.strip())
        if len(terms) < 2:
            continue
        dropped = f"{lhs.strip()} = {' '.join(terms[:-1]).strip()}"
        scene = text.replace(f"  - {equation}\n", f"  - {dropped}\n")
        path = tmp_path / f"{name}.yaml"
        path.write_text(scene)
        wrong = only(check_file(path), dropped)
        if wrong.verdict != "wrong":
            continue
        body = re.sub(r"equations:\n(  - .*\n)+", "equations:\n", scene)
        body = re.sub(r"answers:\n(  .*\n)+", "", body)
        assert expected_is_correct(tmp_path, body, wrong.aim.expected), (name, wrong.aim)
        tried += 1
    assert tried >= 3


def test_against_a_key_the_feedback_is_in_the_students_unknowns(tmp_path):
    """Judged by the key's physics, a student who calls friction ``Ff`` (the key: ``F``)
    reads ``Ff`` in the message, the expected equation and what is left undetermined;
    only the renaming itself states the key's name."""
    from fbdcheck.derivation import load_key

    key = load_key(PROBLEMS_DIR / "rolling-disk-icr.yaml")
    text = problem_text("rolling-disk-icr").replace("F", "Ff")
    text = text.replace("  - m*x'' = m*g*sin(beta) - Ff\n", "  - m*x'' = m*g*sin(beta) + Ff\n")
    text = text.replace("  - N = m*g*cos(beta)\n", "")
    path = tmp_path / "student.yaml"
    path.write_text(text)
    result = check_file(path, key=key)
    wrong = only(result, "m*x'' = m*g*sin(beta) + Ff")
    assert wrong.verdict == "wrong" and wrong.diagnosis[0].kind == "sign"
    said = [wrong.message, wrong.aim.expected, *result.undetermined]
    assert all(re.search(r"\bFf\b", s) for s in said[:2]), said
    assert not any(re.search(r"\bF\b", s) for s in said), said
    assert wrong.aim.expected == "m*x'' = -Ff + g*m*sin(beta)"
    assert result.key is not None and result.key.unknowns["Ff"] == "F"


ROD_981 = """\
title: Rod pinned at one end, with g written as its value
given:
  m: kg
  L: m
  g: {unit: m/s^2, value: 9.81}
coordinates: {theta: rad}
points:
  O: [0, 0]
  C: [L/2*sin(theta), -L/2*cos(theta)]
bodies:
  rod: {mass: m, center: C, inertia: m*L^2/12, angle: theta}
gravity: [0, -g]
forces:
  pin: {body: rod, at: O, vector: [Ox, Oy]}
unknowns: [Ox, Oy]
moments: {rod: O}
equations:
"""


def test_numbers_standing_for_given_values_are_no_dimension_slip(tmp_path):
    """``9.81`` for g (given as 9.81) is not "kg·m where N·m belongs" (the held-out trial,
    D2), and the equation is still aimed at the moment equation its other terms make it."""
    right, wrong_one = (
        "m*L^2/3*theta'' = -9.81*m*L/2*sin(theta)",
        "m*L^2/3*theta'' = 9.81*m*L/2*sin(theta)",
    )
    result = checked(tmp_path, ROD_981, right, wrong_one)
    assert only(result, right).verdict == "matches"
    wrong = only(result, wrong_one)
    assert wrong.verdict == "wrong"
    assert "dimension" not in [d.kind for d in wrong.diagnosis]
    assert wrong.aim is not None and wrong.aim.quantity == "moment", wrong.message
    # without a value for g the number is a plain number, and the dimensions do disagree
    plain = ROD_981.replace("g: {unit: m/s^2, value: 9.81}", "g: m/s^2")
    unvalued = only(checked(tmp_path, plain, wrong_one, name="plain.yaml"), wrong_one)
    assert "dimension" in [d.kind for d in unvalued.diagnosis]


BEAM_2000 = """\
title: Simply supported 4 m beam, 2000 N at 1.5 m from A
given:
  L: {unit: m, value: 4}
  a: {unit: m, value: 1.5}
  P: {unit: N, value: 2000}
points:
  A: [0, 0]
  B: [L, 0]
  D: [a, 0]
bodies:
  beam: {}
forces:
  pin: {body: beam, at: A, vector: [Ax, Ay]}
  roller: {body: beam, at: B, vector: [0, By]}
  load: {body: beam, at: D, vector: [0, -P]}
unknowns: [Ax, Ay, By]
moments: {beam: A}
equations:
"""


def test_a_whole_number_standing_for_a_given_value_is_no_dimension_slip(tmp_path):
    """A new student's beam: ``Ay + By = 3000`` (the load's 2000 N mistyped) was told
    "dimensions disagree: 3000 is dimensionless", while ``Ay + By = 2000`` was right; a
    whole number may stand for P as a decimal may. Without values it is a plain number."""
    wrong_one = "Ay + By = 3000"
    result = checked(tmp_path, BEAM_2000, "Ay + By = 2000", wrong_one)
    assert result.equations[0].verdict == "matches"
    wrong = only(result, wrong_one)
    assert wrong.verdict == "wrong" and "dimension" not in [d.kind for d in wrong.diagnosis]
    named = only(
        checked(tmp_path, BEAM_2000, "Ay + By = P + 5", name="named.yaml"), "Ay + By = P + 5"
    )
    assert "dimension" in [d.kind for d in named.diagnosis]  # P named: 5 is a plain number
    plain = BEAM_2000.replace("{unit: m, value: 4}", "m").replace("{unit: m, value: 1.5}", "m")
    plain = plain.replace("{unit: N, value: 2000}", "N")
    unvalued = only(checked(tmp_path, plain, wrong_one, name="plain.yaml"), wrong_one)
    assert "dimension" in [d.kind for d in unvalued.diagnosis]


KINETIC = """\
title: Block sliding down a rough incline, kinetic friction mu*N, inertial axes
given: {m: kg, g: m/s^2, beta: rad, mu: 1}
coordinates: {s: m}
points:
  B: [s*cos(beta), -s*sin(beta)]
bodies:
  block: {mass: m, center: B}
gravity: [0, -g]
forces:
  normal: {body: block, vector: [N*sin(beta), N*cos(beta)]}
  rub: {body: block, vector: [-mu*N*cos(beta), mu*N*sin(beta)]}
unknowns: [N]
equations:
"""


@pytest.mark.parametrize(
    ("equation", "kind"),
    [("m*s'' = m*g*sin(beta) + mu*N", "sign"), ("m*s'' = m*g*sin(beta)", "missing_force")],
)
def test_a_slip_in_the_one_coefficient_that_fixes_the_direction_is_found(tmp_path, equation, kind):
    """With friction mu*N the unknowns are N and s'' only: the direction along the incline is
    fixed by s'' and the state-only rest when the slip is in N's coefficient (the held-out
    trial, D4)."""
    result = checked(tmp_path, KINETIC, "N = m*g*cos(beta)", equation)
    wrong = only(result, equation)
    assert [d.kind for d in wrong.diagnosis] == [kind, "reference"], wrong.message
    assert wrong.aim.along == "[cos(beta), -sin(beta)]"
    assert wrong.aim.expected == "m*s'' = -N*mu + g*m*sin(beta)"
    assert expected_is_correct(tmp_path, KINETIC, wrong.aim.expected)


TILTED_SLIP = KINETIC.replace(
    "  rub: {body: block, vector: [-mu*N*cos(beta), mu*N*sin(beta)]}",
    "  rub: {body: block, friction: {mu: mu, normal: N, slip: [cos(beta), -sin(beta)]}}",
)


def test_a_tilted_slip_direction_of_length_one_is_decided(tmp_path):
    """``slip: [cos(beta), -sin(beta)]`` has length 1, not √(cos² + sin²) — which the exact
    test could not decide (the held-out trial, D3: every equation undecided)."""
    assert TILTED_SLIP != KINETIC
    result = checked(tmp_path, TILTED_SLIP, "m*s'' = m*g*sin(beta) - mu*N", "N = m*g")
    assert only(result, "m*s'' = m*g*sin(beta) - mu*N").verdict in ("matches", "combination")
    wrong = only(result, "N = m*g")
    assert wrong.verdict == "wrong" and wrong.diagnosis[0].kind == "mass_for_weight"


@pytest.mark.parametrize(
    "equation",
    [
        "m*x'' - c*x' + k*(x - l0) = 0",  # the damper's sign slipped
        "m*x'' + c*x' - k*(x - l0) = 0",  # the spring's (found by the second trial)
    ],
)
def test_a_direction_holds_lengths_and_angles_only(tmp_path, equation):
    """A sign slip in one part of a spring-damper is no slip along a direction
    [1, -2*k*(x - l0)/(g*m)] whose weight component cancels it: the factors of a direction
    are a direction's cosines, not masses, stiffnesses or g."""
    text = problem_text("spring-mass-damper").replace("m*x'' + c*x' + k*(x - l0) = 0", equation)
    path = tmp_path / "spring.yaml"
    path.write_text(text)
    wrong = check_file(path).equations[0]
    assert wrong.verdict == "wrong"
    assert "along [" not in wrong.message, wrong.message
    assert wrong.target == "block: forces along x" and wrong.aim is not None
    assert wrong.aim.along == "x"


COLLAR = """title: A collar sliding on a smooth arm turning at a constant rate w (from above)
given: {m: kg, w: rad/s}
coordinates: {s: m}
frames:
  arm: {angle: w*t}
points:
  P: {in: arm, components: [s, 0]}
bodies:
  collar: {mass: m, center: P}
forces:
  push: {body: collar, vector: {in: arm, components: [0, Q]}}
unknowns: [Q]
equations:
  - m*(s'' - s*w^2) = 0
  - ACROSS
"""


@pytest.mark.parametrize(
    ("across", "verdict"),
    [("Q = 2*m*w*s'", "combination"), ("Q = 0", "wrong"), ("Q = m*w*s'", "wrong")],
)
def test_across_a_turning_arm_the_coriolis_term_decides_the_verdict(tmp_path, across, verdict):
    """Only the verdicts: ``Q = 0`` is read as the x equation without its inertia side
    (exact, times sin(w*t)); naming the Coriolis term along the arm's normal instead was
    tried and withdrawn — it replaced right readings at a symbol's scale (÷m) too."""
    path = tmp_path / "collar.yaml"
    path.write_text(COLLAR.replace("ACROSS", across))
    second = check_file(path).equations[1]
    assert second.verdict == verdict, second.message


BRACKET = """\
title: Beam pinned at A, held by a strut's pin at B (its middle), loaded at its end C
given: {P: N, L: m}
points:
  A: [0, 0]
  B: [L/2, 0]
  C: [L, 0]
bodies:
  beam: {}
forces:
  pinA: {body: beam, at: A, vector: [Ax, Ay]}
  load: {body: beam, at: C, vector: [0, -P]}
  pinB: {body: beam, at: B, vector: [0, By]}
unknowns: [Ax, Ay, By]
moments: {beam: A}
equations:
  - Ax = 0
  - Ay + By - P = 0
"""


def test_an_alternative_reading_quotes_the_terms_as_the_student_wrote_them(tmp_path):
    """Found by the held-out trial (p11_m4): ``By*L/2 - P*L/2 = 0`` is the load's arm
    halved, or pinB's doubled. The second reading said "By*L/2, not By*L" — the
    reference's scale, against what was written; it now says "By*L/4, not By*L/2", and
    the equation so repaired is right (checked by a second file)."""
    path = tmp_path / "bracket.yaml"
    path.write_text(BRACKET + "  - By*L/2 - P*L/2 = 0\n")
    (wrong,) = [e for e in check_file(path).equations if e.verdict == "wrong"]
    first, other = [d for d in wrong.diagnosis if d.kind != "reference"][:2]
    assert "-L*P, not -L*P/2" in first.message  # as written: -P*L/2
    assert "By*L/4, not By*L/2" in other.message, other.message
    assert not re.search(r"not By\*L(?!/)", other.message)  # not the reference's By*L
    path.write_text(BRACKET + "  - By*L/4 - P*L/2 = 0\n")  # the second reading's repair
    assert [e.verdict for e in check_file(path).equations][-1] in ("matches", "combination")


def test_a_slip_in_moments_about_another_declared_point_is_named_there(tmp_path):
    """Found by the held-out trial (p11_frame_m5): moments about B where the scene declares
    A, the load's sign slipped. Before, it read as ΣF_y without pinB, times L/2 — right
    as algebra, no help to a student who took moments about B. Now the slip is found in
    ΣM_B (the beam's moment row with its force rows, B from their factors). The student's
    right ΣM_A rules out the load missing from it (a slip they did not make)."""
    path = tmp_path / "bracket.yaml"
    path.write_text(BRACKET + "  - By*L/2 - P*L = 0\n  - -Ay*L/2 + P*L/2 = 0\n")
    (wrong,) = [e for e in check_file(path).equations if e.verdict == "wrong"]
    kinds = [d.kind for d in wrong.diagnosis if d.kind != "reference"]
    assert kinds[0] == "sign" and "load" in wrong.message, wrong.message
    assert "ΣM_B on beam" in wrong.message and "pinB" not in wrong.message
    assert wrong.aim is not None and wrong.aim.point == "B"
    repaired = wrong.diagnosis[-1].message  # the expected equation, checked correct
    path.write_text(BRACKET + f"  - By*L/2 - P*L = 0\n  - {repaired}\n")
    assert [e.verdict for e in check_file(path).equations][-1] in ("matches", "combination")


def test_moments_about_a_point_not_in_the_scene_get_no_such_diagnosis(tmp_path):
    """The negatives: the right ΣM_B is right (no diagnosis), and moments about (L/4, 0),
    no declared point, are not said to be about one."""
    path = tmp_path / "bracket.yaml"
    path.write_text(BRACKET + "  - -Ay*L/2 - P*L/2 = 0\n")
    assert [e.verdict for e in check_file(path).equations][-1] in ("matches", "combination")
    slipped = "-Ay*L/4 + By*L/4 + 3*P*L/4 = 0"  # about (L/4, 0), the load's sign slipped
    path.write_text(BRACKET + f"  - By*L/2 - P*L = 0\n  - {slipped}\n")
    (wrong,) = [e for e in check_file(path).equations if e.verdict == "wrong"]
    assert "ΣM_" not in wrong.message or "ΣM_A" in wrong.message, wrong.message


DISK_ICR = """\
title: Disk rolling down an incline, moments declared about the ICR
given: {m: kg, R: m, g: m/s^2, beta: rad}
coordinates: {x: m, theta: rad}
points:
  C: [x, R]
  P: [x, 0]
  T: [x, 2*R]
bodies:
  disk: {mass: m, center: C, inertia: m*R^2/2, angle: -theta}
forces:
  weight:   {body: disk, at: C, vector: [m*g*sin(beta), -m*g*cos(beta)]}
  normal:   {body: disk, at: P, vector: [0, N]}
  friction: {body: disk, at: P, vector: [-F, 0]}
unknowns: [N, F]
constraints:
  - x = R*theta
moments: {disk: ICR}
equations:
  - m*x'' = m*g*sin(beta) - F
  - N = m*g*cos(beta)
"""


@pytest.mark.parametrize("k", ["1", "2", "-1/2"])
def test_moments_about_another_point_are_read_at_the_students_scale(tmp_path, k):
    """Found by the review of stop 34: moments about C (declared: the ICR) with the hoop's
    I_C were read at the student's scale as ΣM_C with friction "as if it acted at T: 2*F*R,
    not F*R" — a lever arm made at scale 1 beside terms at the student's. ΣM_C is now read
    at scale 1 and its slips scaled back: the inertia recalled wrong, at any scale."""
    path = tmp_path / "disk.yaml"
    right = "  - F*R = m*R^2/2*theta''\n"  # ΣM_C, right: the slip below is in I_C alone
    path.write_text(DISK_ICR + right + f"  - {k}*F*R = {k}*m*R^2*theta''\n")
    (wrong,) = [e for e in check_file(path).equations if e.verdict == "wrong"]
    assert wrong.diagnosis[0].kind == "moment_of_inertia", wrong.message
    assert "as if it acted" not in wrong.message
