"""An equation with a rate put in from the energy holds on the motion from ``initial:``,
not for every state: a rod released from rest, its radial equation with
θ'² = 3·g·sin θ / L substituted (a new student's file, called wrong before: "it does not
follow from the free-body diagram"). It is correct there, and says so; the same equation
with a wrong rate, from another initial state, or with no initial state stays wrong."""

from __future__ import annotations

import pytest

from tests.support import problem_text

ROD = """\
title: Uniform rod pinned at one end, released from rest horizontal
given: {m: kg, L: m, g: m/s^2}
coordinates: {theta: rad}
points:
  O: [0, 0]
  C: [L/2*cos(theta), -L/2*sin(theta)]
bodies:
  rod: {mass: m, center: C, inertia: m*L^2/12, angle: -theta}
gravity: [0, -g]
forces:
  pin: {body: rod, at: O, vector: [Ox, Oy]}
unknowns: [Ox, Oy]
moments: {rod: O}
initial: {theta: 0, "theta'": 0}
equations:
  - m*L^2/3*theta'' = m*g*L/2*cos(theta)
  - Ox*cos(theta) - Oy*sin(theta) + m*g*sin(theta) = -m*L/2*theta'^2
  - -Ox*sin(theta) - Oy*cos(theta) + m*g*cos(theta) = m*L/2*theta''
  - Ox*cos(theta) - Oy*sin(theta) + m*g*sin(theta) = -3/2*m*g*sin(theta)
"""
RADIAL = "  - Ox*cos(theta) - Oy*sin(theta) + m*g*sin(theta) = -3/2*m*g*sin(theta)"
INITIAL = """initial: {theta: 0, "theta'": 0}\n"""


def test_the_radial_equation_with_the_energys_rate_is_correct_on_the_trajectory(check_yaml):
    """The general radial equation (θ'² in it) is a combination of the rows; with θ'² from
    T + V = 0 put in it holds on the motion from rest — derived a second way: the
    energy ½·(m·L²/3)·θ'² = m·g·(L/2)·sin θ gives m·(L/2)·θ'² = (3/2)·m·g·sin θ."""
    result = check_yaml(ROD)
    general, substituted = result.equations[1], result.equations[3]
    assert general.verdict == "combination"
    assert substituted.verdict == "combination"
    assert "on the trajectory from the initial state" in substituted.message
    assert "not for every state" in substituted.message
    assert result.status == "pass"


@pytest.mark.parametrize(
    ("old", "new"),
    [
        (RADIAL, RADIAL.replace("-3/2*m*g", "-2*m*g")),  # the energy's factor slipped
        (RADIAL, RADIAL.replace("-3/2*m*g*sin(theta)", "-3/2*m*g*cos(theta)")),
        (INITIAL, """initial: {theta: 0, "theta'": 1}\n"""),  # not released from rest
        (INITIAL, ""),  # no initial state: no trajectory to hold on
    ],
)
def test_a_wrong_rate_or_another_motion_leaves_it_wrong(check_yaml, old, new):
    assert old in ROD
    result = check_yaml(ROD.replace(old, new))
    radial = result.equations[3]
    assert radial.verdict == "wrong", radial.message
    assert "trajectory" not in radial.message
    assert [e.verdict for e in result.equations[:3]] == ["matches", "combination", "combination"]


def test_a_trajectory_equation_stands_for_nothing_in_what_the_equations_determine(check_yaml):
    """Alone with the moment equation, the substituted radial equation is correct, but its
    row (outside the span) does not determine Ox and Oy for every state."""
    text = ROD.replace(
        "  - Ox*cos(theta) - Oy*sin(theta) + m*g*sin(theta) = -m*L/2*theta'^2\n", ""
    ).replace("  - -Ox*sin(theta) - Oy*cos(theta) + m*g*cos(theta) = m*L/2*theta''\n", "")
    result = check_yaml(text)
    assert [e.verdict for e in result.equations] == ["matches", "combination"]
    assert {"Ox", "Oy"} <= set(map(str, result.undetermined))


def test_an_energy_equation_that_is_0_0_at_the_instant_is_vacuous_not_kinematics(check_yaml):
    """At θ = 0, θ' = 0 the energy equation ``m*L^2/6*θ'^2 = m*g*L/2*sin(θ)`` is 0 = 0: a
    new user's file was told "correct kinematics: it follows from the constraints" in a
    scene without constraints."""
    text = ROD.replace(INITIAL, """instant: {theta: 0, "theta'": 0}\n""").replace(
        RADIAL, "  - m*L^2/6*theta'^2 = m*g*L/2*sin(theta)"
    )
    energy = check_yaml(text).equations[3]
    assert energy.verdict == "vacuous"
    assert "at the given instant it reduces to 0 = 0" in energy.message
    assert "kinematics" not in energy.message
    instant = "instant: {theta: 0, \"theta'\": 0}\nequations:\n  - x' = R*theta'\n"
    disk = problem_text("rolling-disk-icr").replace("equations:\n", instant, 1)
    kinematic = check_yaml(disk).equations[0]
    assert kinematic.verdict == "matches" and "constraints" in kinematic.message


CHIMNEY_RADIAL = "  - Nr - m*g*cos(theta) = -m*L/2*theta'^2"


@pytest.mark.parametrize(
    ("inertia", "start"), [("m*L^2/12", "0"), ("m*L^2/3", "pi/6"), ("0", "pi/3")]
)
def test_generated_released_bodies_take_the_energys_rate_put_in_and_no_other(
    check_yaml, inertia, start
):
    """A generator of the case the trial found: a body pivoted at O released from rest at
    θ0, I_C = c·m·L², its radial equation with θ'² from the energy put in. The energy
    ½·(I_C + m·L²/4)·θ'² = m·g·(L/2)·(cos θ0 − cos θ) gives θ'² = g·(cos θ0 − cos θ) /
    (L·(c + 1/4)): the equation is correct on the trajectory; the same with the factor 2
    wrong, or from another initial angle, is wrong."""
    text = problem_text("falling-chimney")
    assert CHIMNEY_RADIAL in text and "inertia: m*L^2/12" in text
    text = text.replace("inertia: m*L^2/12", f"inertia: {inertia}")
    text = text.replace(
        """initial: {theta: 0, "theta'": 0}""", f"""initial: {{theta: {start}, "theta'": 0}}"""
    )
    c = {"m*L^2/12": "1/12", "m*L^2/3": "1/3", "0": "0"}[inertia]
    rate = f"g*(cos({start}) - cos(theta))/(L*({c} + 1/4))"
    text = "\n".join(line for line in text.splitlines() if "m*L^2/6*theta'^2" not in line)
    text = text.split("answers:")[0]  # the answers are the chimney's own: left out
    for factor, verdict in [("1", "combination"), ("2", "wrong")]:
        put_in = f"  - Nr - m*g*cos(theta) = -m*L/2*{factor}*{rate}"
        result = check_yaml(text.replace(CHIMNEY_RADIAL, put_in))
        radial = next(e for e in result.equations if "Nr" in e.text)
        assert radial.verdict == verdict, (inertia, start, factor, radial.message)
    other = "pi/4" if start != "pi/4" else "0"
    shifted = text.replace(CHIMNEY_RADIAL, f"  - Nr - m*g*cos(theta) = -m*L/2*{rate}")
    shifted = shifted.replace(f"theta: {start},", f"theta: {other},")
    radial = next(e for e in check_yaml(shifted).equations if "Nr" in e.text)
    assert radial.verdict == "wrong"


def test_a_rate_stated_at_the_instant_is_kinematics_not_vacuous(check_yaml):
    """The reviewer's case: ``x' = R*w0`` at ``instant: {theta: 0, theta': w0}`` was
    called vacuous ("reduces to 0 = 0"); each side is R·w0 there, not 0."""
    disk = problem_text("rolling-disk-icr").replace("beta: rad}", "beta: rad, w0: rad/s}")
    instant = "instant: {theta: 0, \"theta'\": w0}\nequations:\n  - x' = R*w0\n"
    eq = check_yaml(disk.replace("equations:\n", instant, 1)).equations[0]
    assert eq.verdict == "matches" and "constraints" in eq.message


@pytest.mark.parametrize(
    "written",
    [
        "  - (theta'^2 - 3*g*sin(theta)/L)*Ox = 0",
        "  - Oy*L*theta'^2 = 3*g*sin(theta)*Oy",
    ],
)
def test_an_equation_that_is_0_0_on_the_trajectory_is_vacuous_there(check_yaml, written):
    """The reviewer's cases: the energy integral times an unknown holds on the trajectory
    whatever the unknown is; it was "correct on the trajectory"."""
    eq = check_yaml(ROD.replace(RADIAL, written)).equations[3]
    assert eq.verdict == "vacuous"
    assert "on the trajectory from the initial state it reduces to 0 = 0" in eq.message


def test_the_given_values_numbers_may_stand_in_an_equation_on_the_trajectory(check_yaml):
    """The reviewer's rodv: ``-3/2*m*9.81*sin(theta)`` with g given as 9.81."""
    text = ROD.replace("g: m/s^2", "g: {unit: m/s^2, value: 9.81}")
    eq = check_yaml(text.replace(RADIAL, RADIAL.replace("m*g*sin(theta)", "m*9.81*sin(theta)", 1)))
    radial = eq.equations[3]
    assert radial.verdict == "combination", radial.message
    wrong = check_yaml(text.replace(RADIAL, RADIAL.replace("-3/2*m*g", "-3/2*m*9.8")))
    assert wrong.equations[3].verdict == "wrong"


def test_where_the_motion_cannot_tell_a_trajectory_equation_is_said_to_count_for_nothing(
    check_yaml, monkeypatch
):
    """The reviewer's alice (all ✓, FAIL, "an equation is missing", nothing said of why),
    where what it determines on the motion cannot be told (no exact point of the level set):
    the report says why it counts for nothing."""
    from fbdcheck.verdicts import trajectory

    monkeypatch.setattr(trajectory, "rows_on_the_motion", lambda *args: None)
    text = ROD.replace(GENERAL_RADIAL, "")
    result = check_yaml(text)
    assert [e.verdict for e in result.equations] == ["matches", "combination", "combination"]
    assert any("equation 3 holds only on the trajectory" in p for p in result.problems)


def test_a_cart_pendulums_equation_with_both_rates_put_in_is_correct_on_its_motion(check_yaml):
    """The reviewer's cart: released at θ = π/2, the rod's ΣF_x with θ'² from the energy
    and X' from the momentum along the track (derived a second way, by hand: with
    (M + m)·X' + m·(L/2)·cos θ·θ' = 0, T + V = 0 gives θ'² = 12·g·(M + m)·cos θ /
    (L·(4·M + 3·m·sin²θ + m))) is correct on the trajectory, with or without the
    student's own momentum equation; the fixed pivot's θ'² = 3·g·cos θ / L is wrong."""
    text = problem_text("cart-pendulum")
    assert "initial:" not in text
    head = text[: text.index("equations:")]
    put_in = (
        "  - Px = m*(X'' + L/2*(cos(theta)*theta'' - "
        "sin(theta)*12*g*(M + m)*cos(theta)/(L*(4*M + 3*m*sin(theta)^2 + m))))\n"
    )
    fixed_pivot = "  - Px = m*(X'' + L/2*(cos(theta)*theta'' - sin(theta)*3*g*cos(theta)/L))\n"
    momentum = "  - X' = -m*L*cos(theta)*theta'/(2*(M+m))\n"
    start = """initial: {X: 0, theta: pi/2, "X'": 0, "theta'": 0}\n"""
    for extra in ("", momentum):
        scene = head + start + "equations:\n" + put_in + fixed_pivot + extra
        verdicts = [e.verdict for e in check_yaml(scene).equations]
        assert verdicts[:2] == ["combination", "wrong"], (extra, verdicts)


GENERAL_RADIAL = "  - Ox*cos(theta) - Oy*sin(theta) + m*g*sin(theta) = -m*L/2*theta'^2\n"
TWICE = "  - 2*Ox*cos(theta) - 2*Oy*sin(theta) + 2*m*g*sin(theta) = -3*m*g*sin(theta)\n"


def test_on_the_motion_the_energys_rate_put_in_determines_the_reactions(check_yaml):
    """The textbook's way (a new user's trial, then a grade of 5 of 9): moments about O, the
    tangential equation and the radial one with θ'² from the energy. For every state the
    radial row stands for nothing, but on the motion from rest the three determine θ'', Ox
    and Oy — at the points of the level set, both roots, two slots — and the file passes."""
    result = check_yaml(ROD.replace(GENERAL_RADIAL, ""))
    assert [e.verdict for e in result.equations] == ["matches", "combination", "combination"]
    assert result.undetermined == [] and result.status == "pass"
    assert not any("only on the trajectory" in p for p in result.problems)


@pytest.mark.parametrize(
    ("old", "new"),
    [
        (RADIAL + "\n", RADIAL + "\n" + TWICE),  # the radial equation again: no new row
        ("  - -Ox*sin(theta) - Oy*cos(theta) + m*g*cos(theta) = m*L/2*theta''\n", TWICE),
        (RADIAL, RADIAL.replace("-3/2*m*g", "-2*m*g")),  # wrong: it counts for nothing
    ],
)
def test_on_the_motion_what_is_not_independent_or_not_right_determines_nothing(
    check_yaml, old, new
):
    """The negative cases: the substituted radial equation twice (in place of the
    tangential one) leaves one reaction free on the motion too; a wrong one counts for
    nothing; and with the tangential equation gone, neither reaction is determined."""
    text = ROD.replace(GENERAL_RADIAL, "")
    assert old in text
    text = text.replace(old, new)
    if new.startswith(RADIAL):  # the tangential equation left out as well
        text = text.replace(
            "  - -Ox*sin(theta) - Oy*cos(theta) + m*g*cos(theta) = m*L/2*theta''\n", ""
        )
    result = check_yaml(text)
    assert {"Ox", "Oy"} & set(map(str, result.undetermined)), result.equations
    assert result.status == "fail"


def test_an_equation_right_on_the_motion_only_with_the_values_counts_for_nothing_there(
    check_yaml,
):
    """Found by review: g given as 9.81, the substituted radial equation and g times it (one
    g written 9.81) were taken as two rows on the motion and the file passed without the
    tangential equation; the second is right there only at g = 9.81."""
    text = ROD.replace("g: m/s^2", "g: {unit: m/s^2, value: 9.81}").replace(GENERAL_RADIAL, "")
    text = text.replace(
        "  - -Ox*sin(theta) - Oy*cos(theta) + m*g*cos(theta) = m*L/2*theta''\n",
        "  - g*Ox*cos(theta) - 9.81*Oy*sin(theta) + m*g^2*sin(theta) = -3/2*m*g^2*sin(theta)\n",
    )
    result = check_yaml(text)
    assert {"Ox", "Oy"} & set(map(str, result.undetermined))
    assert result.status == "fail"
