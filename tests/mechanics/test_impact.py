"""impact: problems — impulse and momentum over an instant — against conservation laws
solved here independently (momentum, angular momentum about a point every impulse
passes through, the restitution law, kinetic energy when e = 1), with wrong variants."""

from __future__ import annotations

import pytest
import sympy

from fbdcheck.check import check_file
from tests.support import PROBLEMS, answer_verdicts, check_text
from tests.support import problem_text as shipped

m1, m2, v1, v2, e = sympy.symbols("m1 m2 v1 v2 e", positive=True)
mb, big_m, length, d, v0 = sympy.symbols("mb M L d v0", positive=True)


def with_answers(text: str, values: dict[str, sympy.Expr]) -> str:
    lines = "".join(f"  {k}: {sympy.sstr(v)}\n" for k, v in values.items())
    return text.split("answers:")[0] + "answers:\n" + lines


def test_two_disks_keep_their_momentum_and_the_restitution_law(tmp_path):
    u1, u2, j = sympy.symbols("u1 u2 J")
    (solution,) = sympy.linsolve(
        [m1 * u1 + m2 * u2 - m1 * v1 - m2 * v2, u2 - u1 - e * (v1 - v2), m2 * (u2 - v2) - j],
        [u1, u2, j],
    )
    values = dict(zip(["u1", "u2", "J"], solution, strict=True))
    result = check_text(tmp_path, with_answers(shipped("two-disks-colliding"), values))
    assert result.status == "pass" and set(answer_verdicts(result).values()) == {"correct"}
    elastic = {k: v.subs(e, 1) for k, v in values.items()}  # e = 1: kinetic energy kept
    before = m1 * v1**2 + m2 * v2**2
    after = m1 * elastic["u1"] ** 2 + m2 * elastic["u2"] ** 2
    assert sympy.simplify(before - after) == 0
    spoiled = {**values, "u1": values["u1"] + v1 / 10}
    assert (
        answer_verdicts(
            check_text(tmp_path, with_answers(shipped("two-disks-colliding"), spoiled))
        )["u1"]
        == "wrong"
    )


def test_a_restitution_with_the_wrong_sense_is_wrong(tmp_path):
    text = shipped("two-disks-colliding").replace(
        "- u2 - u1 = e*(v1 - v2)", "- u2 - u1 = e*(v2 - v1)"
    )
    result = check_text(tmp_path, text)
    assert result.equations[1].verdict == "wrong"


def test_the_ballistic_pendulum_keeps_its_angular_momentum_about_the_pin(tmp_path):
    w = sympy.Symbol("w")
    inertia_about_pin = big_m * length**2 / 12 + big_m * (length / 2) ** 2
    (value,) = sympy.solve(mb * v0 * d - (inertia_about_pin + mb * d**2) * w, w)
    result = check_text(tmp_path, with_answers(shipped("ballistic-pendulum"), {"w": value}))
    assert result.status == "pass"
    # linear momentum is not kept: the pin's impulse is Ox = M*w*L/2 + Px ≠ 0 in general,
    # and zero when the bullet strikes the centre of percussion, d = 2*L/3
    text = shipped("ballistic-pendulum").replace(
        "given: {mb: kg, M: kg, L: m, d: m, v0: m/s, g: m/s^2}",
        "given: {mb: kg, M: kg, L: m, v0: m/s, g: m/s^2}",
    )
    text = (
        text.replace("[0, -d]", "[0, -2*L/3]").replace("*d", "*2*L/3").replace("d^2", "(2*L/3)^2")
    )
    assert answer_verdicts(check_text(tmp_path, with_answers(text, {"Ox": 0})))["Ox"] == "correct"
    lumped = shipped("ballistic-pendulum").replace("(M*L^2/3 + mb*d^2)*w", "(M*L^2/12 + mb*d^2)*w")
    assert check_text(tmp_path, lumped).equations[0].verdict == "wrong"


def test_the_ball_on_the_step_keeps_its_angular_momentum_about_the_edge():
    m, r, v, beta, w = sympy.symbols("m R v0 beta w", positive=True)
    centre = sympy.Matrix([0, r])
    edge = sympy.Matrix([r * sympy.sin(beta), r - r * sympy.cos(beta)])
    arm = centre - edge

    def about_edge(velocity, omega):
        return sympy.Rational(2, 5) * m * r**2 * omega + m * (
            arm[0] * velocity[1] - arm[1] * velocity[0]
        )

    after = sympy.Matrix([-arm[1], arm[0]]) * sympy.Symbol("w")  # turning about the edge
    (value,) = sympy.solve(
        about_edge(after, sympy.Symbol("w")) - about_edge(sympy.Matrix([v, 0]), -v / r),
        sympy.Symbol("w"),
    )
    result = check_file(PROBLEMS / "ball-hits-step.yaml")
    assert result.status == "pass"
    stated = sympy.sympify(result.answers[0].given, locals={"v0": v, "R": r, "beta": beta})
    assert sympy.simplify(stated - value) == 0


def test_a_weight_kept_in_an_impulse_equation_is_diagnosed(tmp_path):
    text = shipped("rod-struck-at-end").replace(
        "given: {m: kg, L: m, J: N*s}", "given: {m: kg, L: m, J: N*s, g: m/s^2}\ngravity: [0, -g]"
    )
    assert check_text(tmp_path, text).status == "pass"  # the weight is left out of the reference
    kept = check_text(tmp_path, text.replace("- m*vy = 0", "- m*vy = -m*g"))
    assert kept.equations[1].verdict == "wrong"
    assert kept.equations[1].diagnosis[0].kind == "non_impulsive"
    # the weight is taken out where it stands, not cancelled on the other side
    left = check_text(tmp_path, text.replace("- m*vy = 0", "- m*vy + m*g = 0")).equations[1]
    assert left.diagnosis[0].kind == "non_impulsive"
    assert left.aim is not None and left.aim.expected == "m*vy = 0"


def test_the_rods_blow_gives_the_textbook_velocities(tmp_path):
    result = check_file(PROBLEMS / "rod-struck-at-end.yaml")
    assert result.status == "pass" and result.dof is not None and result.dof.impact
    labels = [e.target for e in result.equations]
    assert labels[0] == "rod: impulse and momentum along x"
    assert labels[2] == "rod: angular impulse and momentum about C"
    wrong = check_text(
        tmp_path, shipped("rod-struck-at-end").replace("w: -6*J/(m*L)", "w: -12*J/(m*L)")
    )
    assert answer_verdicts(wrong)["w"] == "wrong"


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("points:", "coordinates: {x: m}\npoints:"), "no coordinates"),
        (("after: {rod: {velocity: [vx, vy], omega: w}}", "after: {}"), "needs 'rod'"),
        (("\nimpact:\n", "\nimpact:\n  during: {}\n"), "during"),
    ],
)
def test_an_impact_that_cannot_be_read_is_located(tmp_path, change, message):
    result = check_text(tmp_path, shipped("rod-struck-at-end").replace(*change, 1))
    assert result.status == "invalid"
    assert any(message in err.message for err in result.errors), result.errors


def test_a_particle_has_no_angular_velocity(tmp_path):
    text = shipped("two-disks-colliding").replace(
        "disk1: {velocity: [u1, 0]}", "disk1: {velocity: [u1, 0], omega: 0}"
    )
    result = check_text(tmp_path, text)
    assert result.status == "invalid" and "has no omega" in result.errors[0].message


def test_a_weight_drawn_as_a_force_is_left_out_and_said_so(tmp_path):
    """Found by a new user: a weight under forces: was taken for an impulse, so
    `Oy - m*g = 0` matched and the right `Oy = 0` was wrong."""
    text = shipped("rod-struck-at-end").replace(
        "given: {m: kg, L: m, J: N*s}", "given: {m: kg, L: m, J: N*s, g: m/s^2}"
    )
    drawn = text.replace(
        "  blow: {body: rod, at: A, vector: [J, 0]}\n",
        "  blow: {body: rod, at: A, vector: [J, 0]}\n  weight: {body: rod, vector: [0, -m*g]}\n",
    )
    result = check_text(tmp_path, drawn)
    assert [e.verdict for e in result.equations] == ["matches"] * 3
    assert any("weight is a force, not an impulse" in p for p in result.problems)
    kept = check_text(tmp_path, drawn.replace("- m*vy = 0", "- m*vy = -m*g"))
    assert kept.equations[1].verdict == "wrong"
    assert kept.equations[1].diagnosis[0].kind == "non_impulsive"
    unitless = drawn.replace(
        "given: {m: kg, L: m, J: N*s, g: m/s^2}", "given: {m: 1, L: 1, J: 1, g: 1}"
    )
    assert "not an impulse" in " ".join(check_text(tmp_path, unitless).problems)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("normal: [1, 0], e: e", "normal: [0, 0], e: e"), "is not zero"),
        (("normal: [1, 0], e: e", "normal: [1, 0], e: 2"), "between 0 and 1"),
        (("normal: [1, 0], e: e", "normal: [1, 0], e: 3/2"), "between 0 and 1, not 3/2"),
        (("normal: [1, 0], e: e", "normal: [1, 0], e: -1/2"), "between 0 and 1, not -1/2"),
        (("normal: [1, 0], e: e", "normal: [1, 0], e: sqrt(2)"), "not sqrt(2)"),
        (("e: 1, R: m}", "e: {unit: 1, value: 3}, R: m}"), "not e (= 3)"),
        (("at: P, normal: [1, 0], e: e", "at: P, normal: [1, 0]"), "needs e:"),
    ],
)
def test_a_restitution_that_cannot_be_right_is_located(tmp_path, change, message):
    text = shipped("two-disks-colliding")
    assert change[0] in text
    result = check_text(tmp_path, text.replace(*change))
    assert result.status == "invalid"
    assert any(message in err.message for err in result.errors), result.errors


@pytest.mark.parametrize("e", ["1/2", "0", "1", "sqrt(2)/2", "{unit: 1, value: 3/4}"])
def test_a_restitution_within_the_range_is_kept(tmp_path, e):
    text = shipped("two-disks-colliding")
    if e.startswith("{"):  # a given with a value
        text = text.replace("e: 1, R: m}", f"e: {e}, R: m}}")
    else:
        text = text.replace("normal: [1, 0], e: e", f"normal: [1, 0], e: {e}")
    assert check_text(tmp_path, text).status != "invalid"
