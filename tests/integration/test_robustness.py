"""Ordinary input that used to crash or mislead: surds, exact instants, curved contacts,
prescribed rotations, scenes written in numbers. Each case asserts the verdicts, right and
wrong, not only that nothing crashed."""

from __future__ import annotations

import io

import pytest

from fbdcheck.field import FieldPoint
from fbdcheck.verdicts.judge import CORRECT


def judged(result) -> list[str]:
    """Each equation as "ok" (matches or combination) or its verdict."""
    return ["ok" if e.verdict in CORRECT else e.verdict for e in result.equations]


PUSHED = """\
title: a block pushed by a surd
given: {m: kg, P: N}
coordinates: {x: m}
points: {C: [x, 0]}
bodies: {b: {mass: m, center: C}}
forces:
  push: {body: b, at: C, vector: [PUSH, 0]}
equations:
  - m*x'' = PUSH
  - m*x'' = 2*PUSH
"""


@pytest.mark.parametrize("surd", ["sqrt(3)*P", "sqrt(5)*P", "3^(1/2)*P", "sqrt(12)*P", "P/sqrt(7)"])
def test_surds_are_exact_field_values(check_yaml, surd):
    result = check_yaml(PUSHED.replace("PUSH", surd))
    assert judged(result) == ["ok", "wrong"]


def test_surds_agree_with_their_trigonometric_values():
    import sympy

    point = FieldPoint(seed=3)
    for expr in (sympy.sqrt(3) / 2 - sympy.sin(sympy.pi / 3), sympy.sqrt(12) - 2 * sympy.sqrt(3)):
        value = point.value(expr)
        assert value == 0 and type(value) is int


PENDULUM_AT = """\
title: a pendulum at an exact instant
given: {m: kg, l: m, g: m/s^2}
coordinates: {theta: rad}
points:
  O: [0, 0]
  C: [l*sin(theta), -l*cos(theta)]
bodies: {bob: {mass: m, center: C}}
forces:
  weight: {body: bob, at: C, vector: [0, -m*g]}
  rod: {body: bob, at: C, vector: [-T*sin(theta), T*cos(theta)]}
unknowns: [T]
instant: {theta: ANGLE, theta': 0}
equations:
  - m*l*theta'' = -m*g*sin(theta)
  - T = m*g*cos(theta)
  - T = m*g
"""


@pytest.mark.parametrize("angle", ["pi/6", "pi/3", "2*pi/3", "pi/12", "pi/5", "pi/10"])
def test_exact_instants_with_surds(check_yaml, angle):
    result = check_yaml(PENDULUM_AT.replace("ANGLE", angle))
    assert judged(result) == ["ok", "ok", "wrong"]
    assert not any("singular" in p for p in result.problems)


SPHERE_IN_BOWL = """\
title: sphere rolling inside a fixed cylinder (a curved surface)
given: {m: kg, r: m, R: m, g: m/s^2}
coordinates: {phi: rad, theta: rad}
points:
  C: [(R - r)*sin(phi), -(R - r)*cos(phi)]
  P: [R*sin(phi), -R*cos(phi)]
bodies:
  sphere: {mass: m, center: C, inertia: 2/5*m*r^2, angle: theta}
forces:
  weight: {body: sphere, at: C, vector: [0, -m*g]}
  normal: {body: sphere, at: P, vector: [-N*sin(phi), N*cos(phi)]}
  friction: {body: sphere, at: P, vector: [F*cos(phi), F*sin(phi)]}
unknowns: [N, F]
contacts:
  bowl: {body: sphere, at: P, kind: rolling}
constraints:
  - (R - r)*phi' = -r*theta'
equations:
  - m*(R - r)*phi'' = F - m*g*sin(phi)
  - N - m*g*cos(phi) = m*(R - r)*phi'^2
  - 2/5*m*r^2*theta'' = F*r
  - 2/5*m*r^2*theta'' = -F*r
"""


def test_rolling_on_a_curved_surface(check_yaml):
    result = check_yaml(SPHERE_IN_BOWL)
    assert judged(result) == ["ok", "ok", "ok", "wrong"]
    assert result.problems == []  # the student's constraint is the contact's, not a contradiction
    assert result.undetermined == []


def test_curved_contact_without_student_constraint(check_yaml):
    text = SPHERE_IN_BOWL.replace("constraints:\n  - (R - r)*phi' = -r*theta'\n", "")
    result = check_yaml(text)
    assert judged(result) == ["ok", "ok", "ok", "wrong"]


PLATFORM = """\
title: a block in a radial slot of a platform turning at a prescribed rate
given: {m: kg}
coordinates: {r: m}
frames:
  H: {angle: RATE*t}
points:
  C: {in: H, components: [r, 0]}
bodies: {b: {mass: m, center: C}}
forces:
  side: {body: b, at: C, vector: {in: H, components: [0, S]}}
unknowns: [S]
equations:
  - m*r'' = m*RATE^2*r
  - S = 2*m*RATE*r'
  - S = m*RATE*r'
"""


@pytest.mark.parametrize("rate", ["3", "1/2"])
def test_prescribed_rotation_written_as_a_number(check_yaml, rate):
    result = check_yaml(PLATFORM.replace("RATE", rate))
    assert judged(result) == ["ok", "ok", "wrong"]
    assert result.problems == []


NUMBERS = """\
title: a block, in numbers only
coordinates: {x: m}
points: {C: [x, 0]}
bodies: {b: {mass: 2, center: C}}
forces:
  push: {body: b, at: C, vector: [10, 0]}
  weight: {body: b, at: C, vector: [0, -19.62]}
  normal: {body: b, at: C, vector: [0, N]}
unknowns: [N]
equations:
  - 2*x'' = 10
  - N = 19.62
answers:
  x'': 5
"""


def test_scene_in_numbers_has_no_unit_warnings(check_yaml):
    result = check_yaml(NUMBERS)
    assert result.status == "pass", result.problems
    wrong = check_yaml(NUMBERS.replace("2*x'' = 10", "2*x'' = 12").replace("x'': 5", "x'': 6"))
    assert wrong.equations[0].verdict == "wrong" and wrong.answers[0].verdict == "wrong"


def test_symbols_with_wrong_units_are_still_reported(check_yaml):
    text = PUSHED.replace("PUSH", "P").replace("{m: kg, P: N}", "{m: kg, P: m}")
    assert any("units" in p for p in check_yaml(text).problems)


SPRUNG = """\
title: a block on three springs with natural lengths
given: {m: kg, k: N/m, L0: m, a: m, g: m/s^2}
coordinates: {x: m, y: m}
points:
  A: [a, 0]
  B: [-a, 0]
  D: [0, a]
  C: [x, y]
bodies: {b: {mass: m, center: C}}
springs:
  s1: {body: b, at: C, anchor: A, stiffness: k, natural_length: L0}
  s2: {body: b, at: C, anchor: B, stiffness: k, natural_length: L0}
  s3: {body: b, at: C, anchor: D, stiffness: k, natural_length: L0}
forces:
  weight: {body: b, at: C, vector: [0, -m*g]}
equations:
  - "m*x'' = -k*(1 - L0/sqrt((x - a)^2 + y^2))*(x - a) - k*(1 - L0/sqrt((x + a)^2 + y^2))*(x + a)\
     - k*(1 - sqrt(2)*L0/sqrt(2*(x^2 + (y - a)^2)))*x"
  - m*x'' = -k*(1 - L0/sqrt((x - a)^2 + y^2))*(x - a) - k*(1 - L0/sqrt((x + a)^2 + y^2))*(x + a)
"""


@pytest.mark.parametrize("seed", [str(s) for s in range(12)])
def test_square_roots_of_sums_do_not_depend_on_the_seed(tmp_path, seed):
    from fbdcheck.check import check_file

    path = tmp_path / "sprung.yaml"
    path.write_text(SPRUNG)
    result = check_file(path, seed=seed)
    # the right equation is accepted at every seed; the one missing a spring is never accepted
    # (undecided: a wrong verdict on a square root's branch is not trusted)
    assert judged(result) == ["ok", "undecided"]
    assert not any("enough independent equations" in p for p in result.problems)


def test_numbers_past_pythons_digit_limit_are_reported(check_yaml):
    from fbdcheck.report import render

    product = "*".join(["1e300"] * 16)  # 4,800 digits: over Python's 4,300-digit default
    text = PUSHED.replace("PUSH", "P").replace("m*x'' = 2*P", f"m*x'' = {product}*P")
    result = check_yaml(text)
    assert judged(result) == ["ok", "wrong"]
    for fmt, shown in (("json", "1e300*1e300"), ("markdown", "1e300*1e300"), ("html", "<math")):
        out = io.StringIO()
        render(fmt, [result], out)
        assert shown in out.getvalue(), fmt


@pytest.mark.parametrize(
    "old, new",
    [
        ("points: {C: [x, 0]}", "points: {C: [x', 0]}"),  # found by the scene fuzzer
        ("mass: m, center: C}", "mass: m + x'', center: C}"),
    ],
)
def test_rates_in_geometry_are_located_errors(check_yaml, old, new):
    result = check_yaml(PUSHED.replace("PUSH", "P").replace(old, new))
    assert result.status == "invalid"
    assert "rates belong in forces and equations" in result.errors[0].message


def test_rates_in_an_angle_and_a_frame_are_located_errors(check_yaml):
    text = PLATFORM.replace("RATE*t", "r'")
    assert "rates belong" in check_yaml(text).errors[0].message


def test_a_rate_in_forces_is_still_fine(check_yaml):
    result = check_yaml(PUSHED.replace("PUSH", "P - m*x'"))  # a drag force
    assert judged(result) == ["ok", "wrong"]


def test_exponential_towers_of_numbers_are_located_errors(check_yaml):
    text = PUSHED.replace("PUSH", "P*exp(exp(exp(exp(10))))")  # found by the scene fuzzer
    result = check_yaml(text)
    assert result.status == "invalid"
    assert "exp() of a number beyond" in result.errors[0].message
    assert judged(check_yaml(PUSHED.replace("PUSH", "P*exp(exp(2))"))) == ["ok", "wrong"]


def test_a_key_undefined_at_every_float_point_is_said_once(tmp_path):
    from fbdcheck.check import check_file
    from fbdcheck.derivation import load_key

    key = tmp_path / "key.yaml"  # found by the scene fuzzer: 1e300 squared overflows float64
    key.write_text(
        "coordinates: {x: m}\npoints: {C: [x, 0]}\nbodies:\n  block: {mass: 1, center: C}\n"
        "forces:\n  push: {body: block, vector: [x'^2, N]}\nunknowns: [N]\n"
        'instant: {"x\'": 1e300}\n'
    )
    submission = tmp_path / "sub.yaml"
    submission.write_text('coordinates: {x: m}\nbodies: {}\nunknowns: [N]\nequations: ["N = 0"]\n')
    result = check_file(submission, mode="fast", key=load_key(key, mode="fast"))
    assert result.status == "fail"
    assert any("no sample point" in p for p in result.problems)


def test_a_huge_number_in_a_rubric_file_is_located(tmp_path):
    from fbdcheck.grading.rubric import read_rubric
    from fbdcheck.load import InputInvalid

    rubric = tmp_path / "rubric.yaml"
    rubric.write_text("equation: 1e5000\n")
    with pytest.raises(InputInvalid) as caught:
        read_rubric(rubric)
    assert caught.value.errors[0].line == 1
    rubric.write_text("equation: 1e2\n")
    assert read_rubric(rubric).equation == 100


def test_draw_at_reads_values_exactly_and_refuses_non_finite_ones(tmp_path):
    from click.testing import CliRunner

    from fbdcheck.cli import main
    from tests.support import PROBLEMS

    svg = tmp_path / "fbd.svg"
    pendulum = str(PROBLEMS / "rod-pinned.yaml")
    refused = CliRunner().invoke(main, ["draw", pendulum, "-o", str(svg), "--at", "theta=nan"])
    assert refused.exit_code == 2 and "--at theta=nan is not a finite number" in refused.output
    huge = CliRunner().invoke(main, ["draw", pendulum, "-o", str(svg), "--at", "theta=1e400"])
    assert huge.exit_code == 0, huge.output
    assert "nan" not in svg.read_text()


def test_the_ungradable_page_drops_control_characters():
    import xml.etree.ElementTree as ET

    from fbdcheck.grading.outputs import ungradable_page

    page = ungradable_page({"student": "eve\x1b[31m<b>", "reason": "bad\x01 file"})
    assert "\x1b" not in page and "\x01" not in page and "<b>" not in page
    body = page[page.index("<body") : page.index("</body>") + 7]
    ET.fromstring(body)  # well-formed


SPRING_IN_NUMBERS = """\
title: spring in numbers
given: {m: kg, l0: m}
coordinates: {x: m}
points: {O: [0, 0], B: [x, 0]}
bodies:
  block: {mass: m, center: B}
springs:
  s: {body: block, at: B, anchor: O, stiffness: 100, natural_length: l0, length: x}
equations:
  - m*x'' = -100*(x - l0)
"""


def test_numbers_in_every_place_take_its_dimension(check_yaml):
    assert check_yaml(SPRING_IN_NUMBERS).status == "pass"
    inertia = SPHERE_IN_BOWL.replace("inertia: 2/5*m*r^2", "inertia: 0.5").replace(
        "2/5*m*r^2*theta''", "0.5*theta''"
    )
    assert not any("units" in p for p in check_yaml(inertia).problems)


@pytest.mark.parametrize("weight", ["-m*g*L", "-m*g*L/2"])
def test_a_symbol_with_the_wrong_units_is_reported_whatever_its_coefficient(check_yaml, weight):
    text = PENDULUM_AT.replace("ANGLE", "pi/6").replace("[0, -m*g]", f"[0, {weight}]")
    text = text.replace("given: {m: kg, l: m, g: m/s^2}", "given: {m: kg, l: m, g: m/s^2, L: m}")
    assert any("units" in p for p in check_yaml(text).problems)


SLIDING_AT_REST = """\
title: friction whose slip direction is undefined at the instant
given: {m: kg, g: m/s^2, mu: 1}
coordinates: {x: m}
points: {B: [x, 0]}
bodies:
  block: {mass: m, center: B}
forces:
  weight: {body: block, vector: [0, -m*g]}
  normal: {body: block, vector: [0, N]}
  rub: {body: block, friction: {mu: mu, normal: N, slip: [x', 0]}}
unknowns: [N]
instant: {"x'": 0}
equations:
  - N = m*g
  - m*x'' = -mu*N
"""


def test_a_reference_undefined_at_the_instant_leaves_equations_undecided(check_yaml):
    result = check_yaml(SLIDING_AT_REST)  # found in review: the row was dropped, so "wrong"
    assert judged(result) == ["undecided", "undecided"]
    assert any("no sample point" in p for p in result.problems)


def test_a_zero_slip_direction_is_a_located_error(check_yaml):
    text = SLIDING_AT_REST.replace("slip: [x', 0]", "slip: [0, 0]")
    result = check_yaml(text)
    assert result.status == "invalid"
    assert "zero vector" in result.errors[0].message


def test_what_is_undefined_everywhere_is_not_proven_zero():
    import sympy

    from fbdcheck.verdicts.engine import RankTester

    x = sympy.Symbol("x", real=True)
    tester = RankTester([x], [sympy.Symbol("U")])
    assert not tester.is_zero(1 / (sympy.sin(x) ** 2 + sympy.cos(x) ** 2 - 1))
    assert tester.is_zero(sympy.sin(x) ** 2 + sympy.cos(x) ** 2 - 1)


NOT_ALGEBRAIC = """\
coordinates: {theta: rad}
points:
  C: [(sqrt(12))/2*cos(theta), (sqrt(12))/2*sin(theta)]
bodies:
  ladder: {mass: (sqrt(12)), center: C, inertia: (sqrt(12))*(sqrt(12))^2/12, angle: pi - theta}
forces:
  floor: {body: ladder, vector: [0, NA]}
  wall: {body: ladder, vector: [NB, 0]}
unknowns: [NA, NB]
answers: {theta'': 9.81/3}
instant: {theta: acos(1/3), theta': 1e300}
"""


def test_sympy_failing_to_solve_is_no_expected_value(check_yaml):
    result = check_yaml(NOT_ALGEBRAIC)  # the 20,000-file fuzz run: NotAlgebraic in linsolve
    assert result.status == "fail"
    assert result.answers[0].verdict in ("wrong", "undecided")


def slow_key(links: int = 24) -> str:
    """A long chain of pinned rods: a correct key whose derivation takes a good fraction of a
    second (the fuzz run's slow key, a huge factor in a centre, is quick since the zero
    tests are made in the field)."""
    points = [
        f"  J{i}: [{' + '.join(f'L*sin(q{k})' for k in range(1, i)) or '0'}, 0]"
        for i in range(1, links + 1)
    ]
    lines = [
        "title: a long chain",
        "given: {m: kg, L: m, g: m/s^2}",
        "coordinates: {" + ", ".join(f"q{i}: rad" for i in range(1, links + 1)) + "}",
        "points:",
        *points,
        "bodies:",
        *(
            f"  b{i}: {{mass: m, center: J{i}, inertia: m*L^2, angle: q{i}}}"
            for i in range(1, links + 1)
        ),
        "forces:",
        *(f"  f{i}: {{body: b{i}, vector: [X{i}, Y{i}]}}" for i in range(1, links + 1)),
        "gravity: [0, -g]",
        "unknowns: [" + ", ".join(f"X{i}, Y{i}" for i in range(1, links + 1)) + "]",
    ]
    return "\n".join(lines) + "\n"


def test_a_key_past_its_budget_is_an_invalid_key(tmp_path):
    from fbdcheck.derivation import KeyInvalid, load_key

    key = tmp_path / "key.yaml"  # the 20,000-file fuzz run: OutOfTime escaped load_key
    key.write_text(slow_key(48))  # 24 links came within 0.02 s once the chain got faster
    with pytest.raises(KeyInvalid) as caught:
        load_key(key, time_limit=0.01, budget=0.02)
    assert "took longer than" in caught.value.result.errors[0].message
