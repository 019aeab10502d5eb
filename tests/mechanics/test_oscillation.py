"""linearize: problems — the linearized equations, the natural frequencies, the period
and the damping ratio — checked against an independent derivation from the kinetic and
potential energies (M and K as their Hessians at the equilibrium), with wrong variants."""

from __future__ import annotations

import pytest
import sympy

from fbdcheck.check import check_file
from tests.support import PROBLEMS, answer_verdicts, check_text
from tests.support import problem_text as shipped

m, g, L, k, c, l0 = sympy.symbols("m g L k c l0", positive=True)


def frequencies_from_energies(t, v, q, qdot, equilibrium) -> list[sympy.Expr]:
    """ω² of M·q̈ + K·q = 0 with M = ∂²T/∂q̇², K = ∂²V/∂q² at the equilibrium."""
    at = dict(zip(q, equilibrium, strict=True)) | dict.fromkeys(qdot, 0)
    mass = sympy.hessian(t, qdot).subs(at)
    stiffness = sympy.hessian(v, q).subs(at)
    w2 = sympy.Symbol("w2")
    return sorted(
        sympy.solve((stiffness - w2 * mass).det(), w2), key=lambda r: r.subs({k: 1, m: 1})
    )


def test_the_compound_pendulums_frequency_is_the_energies():
    th, thd = sympy.symbols("theta thetad")
    t = sympy.Rational(1, 2) * (m * L**2 / 3) * thd**2
    v = -m * g * L / 2 * sympy.cos(th)
    (w2,) = frequencies_from_energies(t, v, [th], [thd], [0])
    result = check_file(PROBLEMS / "compound-pendulum-linearized.yaml")
    assert result.status == "pass"
    given = next(a.given for a in result.answers if a.quantity == "omega_n")
    assert sympy.simplify(sympy.sympify(given, locals={"g": g, "L": L}) ** 2 - w2) == 0


def test_the_two_dof_frequencies_are_the_energies(tmp_path):
    x1, x2, v1, v2, ll = sympy.symbols("x1 x2 v1 v2 l", positive=True)
    t = m * (v1**2 + v2**2) / 2
    v = k / 2 * ((x1 - ll) ** 2 + (x2 - x1 - ll) ** 2 + (3 * ll - x2 - ll) ** 2)
    found = frequencies_from_energies(t, v, [x1, x2], [v1, v2], [ll, 2 * ll])
    assert found == [k / m, 3 * k / m]
    result = check_file(PROBLEMS / "two-dof-oscillator.yaml")
    assert result.status == "pass" and set(answer_verdicts(result).values()) == {"correct"}
    swapped = shipped("two-dof-oscillator").replace("omega_2: sqrt(3*k/m)", "omega_2: sqrt(2*k/m)")
    assert answer_verdicts(check_text(tmp_path, swapped))["omega_2"] == "wrong"
    stiff = (
        shipped("two-dof-oscillator").replace("K_12: -k", "K_12: k").replace("M_11: m", "M_11: 2*m")
    )
    assert {
        q: v for q, v in answer_verdicts(check_text(tmp_path, stiff)).items() if q[0] in "MK"
    } == {
        "M_11": "wrong",
        "K_11": "correct",
        "K_12": "wrong",
    }
    beyond = check_text(tmp_path, swapped.replace("omega_1:", "omega_3:"))
    assert answer_verdicts(beyond)["omega_3"] == "undecided"
    twice = shipped("two-dof-oscillator").replace("omega_2: sqrt(3*k/m)", "omega_2: sqrt(k/m)")
    found = answer_verdicts(check_text(tmp_path, twice))
    # a natural frequency, but the lower one: they are numbered from the lowest
    assert (found["omega_1"], found["omega_2"]) == ("correct", "wrong")


@pytest.mark.parametrize(
    ("old", "new", "verdict"),
    [
        ("omega_n: sqrt(3*g/(2*L))", "omega_n: sqrt(6*g/L)", "wrong"),  # I_C for I_O
        ("omega_n: sqrt(3*g/(2*L))", "omega_n: -sqrt(3*g/(2*L))", "wrong"),
        ("omega_n: sqrt(3*g/(2*L))", "omega_n: sqrt(3/2)*sqrt(g)/sqrt(L)", "correct"),
        ("period: 2*pi*sqrt(2*L/(3*g))", "period: 2*pi*sqrt(L/g)", "wrong"),
        ("period: 2*pi*sqrt(2*L/(3*g))", "period: pi*sqrt(8*L/(3*g))", "correct"),
    ],
)
def test_a_frequency_or_period_is_checked_exactly(tmp_path, old, new, verdict):
    text = shipped("compound-pendulum-linearized").replace(old, new)
    quantity = new.split(":")[0]
    assert answer_verdicts(check_text(tmp_path, text))[quantity] == verdict


def test_the_damping_ratio_and_its_wrong_forms(tmp_path):
    result = check_file(PROBLEMS / "spring-mass-damper.yaml")
    assert result.status == "pass"
    for wrong in ("c/(2*m)", "c/sqrt(k*m)", "2*c/sqrt(k*m)"):
        text = shipped("spring-mass-damper").replace("zeta: c/(2*sqrt(k*m))", f"zeta: {wrong}")
        assert answer_verdicts(check_text(tmp_path, text))["zeta"] == "wrong", wrong


def test_full_and_linearized_equations_are_right_and_the_other_equilibrium_is_diagnosed(
    tmp_path,
):
    text = shipped("compound-pendulum-linearized")
    full = text.replace("= -m*g*L/2*theta ", "= -m*g*L/2*sin(theta) ")
    assert check_text(tmp_path, full).status == "pass"
    flipped = check_text(tmp_path, text.replace("= -m*g*L/2*theta ", "= m*g*L/2*theta "))
    first = flipped.equations[0]
    assert first.verdict == "wrong" and first.diagnosis[0].kind == "wrong_equilibrium"
    assert "linearized about theta = pi" in first.message


def test_a_small_angle_equation_outside_a_linearize_problem_is_still_diagnosed(tmp_path):
    text = shipped("compound-pendulum-linearized").replace("linearize: {about: {theta: 0}}\n", "")
    text = text.split("answers:")[0]
    first = check_text(tmp_path, text).equations[0]
    assert first.verdict == "wrong" and first.diagnosis[0].kind == "linearized"


def test_an_unstable_equilibrium_has_no_frequency_and_a_non_equilibrium_is_named(tmp_path):
    text = shipped("compound-pendulum-linearized")
    inverted = text.replace("about: {theta: 0}", "about: {theta: pi}").split("equations:")[0]
    result = check_text(tmp_path, inverted + "answers:\n  omega_n: sqrt(3*g/(2*L))\n")
    assert result.answers[0].verdict == "undecided" and "not stable" in result.answers[0].message
    tilted = text.replace("about: {theta: 0}", "about: {theta: pi/4}").split("equations:")[0]
    result = check_text(tmp_path, tilted + "answers:\n  omega_n: sqrt(3*g/(2*L))\n")
    assert result.answers[0].verdict == "undecided"
    assert "not an equilibrium" in result.answers[0].message


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("about: {theta: 0}", "about: {phi: 0}"), "is not a coordinate"),
        (("linearize: {about: {theta: 0}}", "linearize: {near: {theta: 0}}"), "near"),
    ],
)
def test_a_linearize_that_cannot_be_read_is_located(tmp_path, change, message):
    result = check_text(tmp_path, shipped("compound-pendulum-linearized").replace(*change))
    assert result.status == "invalid"
    assert any(message in e.message for e in result.errors)


def test_several_frequencies_are_not_one_omega_n(tmp_path):
    text = shipped("two-dof-oscillator").replace("omega_1: sqrt(k/m)", "omega_n: sqrt(k/m)")
    result = check_text(tmp_path, text)
    assert answer_verdicts(result)["omega_n"] == "undecided"
    assert "one degree of freedom" in result.answers[0].message


THREE = """
title: Three masses, four springs
given: {m: kg, k: N/m, l: m}
coordinates: {x1: m, x2: m, x3: m}
points:
  O: [0, 0]
  W: [4*l, 0]
  B1: [x1, 0]
  B2: [x2, 0]
  B3: [x3, 0]
bodies:
  b1: {mass: m, center: B1}
  b2: {mass: m, center: B2}
  b3: {mass: m, center: B3}
springs:
  s1: {body: b1, at: B1, anchor: O, stiffness: k, natural_length: l, length: x1}
  s2: {between: [b1, b2], at: [B1, B2], stiffness: k, natural_length: l, length: x2 - x1}
  s3: {between: [b2, b3], at: [B2, B3], stiffness: k, natural_length: l, length: x3 - x2}
  s4: {body: b3, at: B3, anchor: W, stiffness: k, natural_length: l, length: 4*l - x3}
unknowns: []
linearize: {about: {x1: l, x2: 2*l, x3: 3*l}}
equations:
  - m*x1'' = -k*(x1 - l) + k*(x2 - x1 - l)
  - m*x2'' = -k*(x2 - x1 - l) + k*(x3 - x2 - l)
  - m*x3'' = -k*(x3 - x2 - l) + k*(4*l - x3 - l)
answers:
  omega_1: sqrt((2 - sqrt(2))*k/m)
  omega_2: sqrt(2*k/m)
  omega_3: sqrt((2 + sqrt(2))*k/m)
"""


def test_three_frequencies_are_roots_and_numbered_from_the_lowest(tmp_path):
    """(2 ∓ √2)·k/m and 2·k/m: checked exactly as roots, their order at a generic sample."""
    assert set(answer_verdicts(check_text(tmp_path, THREE)).values()) == {"correct"}
    first = "  omega_1: sqrt((2 - sqrt(2))*k/m)"
    found = answer_verdicts(check_text(tmp_path, THREE.replace(first, "  omega_1: sqrt(2*k/m)")))
    assert found == {"omega_1": "wrong", "omega_2": "correct", "omega_3": "correct"}
    off = answer_verdicts(check_text(tmp_path, THREE.replace(first, "  omega_1: sqrt(k/m)")))
    assert off["omega_1"] == "wrong"


HANGING = """
title: A block hanging from a spring
given: {m: kg, k: N/m, l0: m, g: m/s^2}
coordinates: {y: m}
points:
  O: [0, 0]
  B: [0, -y]
bodies:
  block: {mass: m, center: B}
springs:
  s: {body: block, at: B, anchor: O, stiffness: k, natural_length: l0, length: y}
gravity: [0, -g]
unknowns: []
linearize: {}
equations:
  - m*y'' = m*g - k*(y - l0)
answers:
  omega_n: sqrt(k/m)
"""


def test_an_equilibrium_not_stated_is_found_and_named(tmp_path):
    """y = 0 is no equilibrium of a block on a spring: the one found is l0 + m*g/k."""
    result = check_text(tmp_path, HANGING)
    assert result.status == "pass" and result.dof is not None
    assert "found from the equations" in result.dof.linearized_about
    names = {"m": m, "g": g, "k": k, "l0": l0}
    value = result.dof.linearized_about.split(" (an equilibrium")[0].split("= ", 1)[1]
    stated = sympy.sympify(value, locals=names)
    assert sympy.simplify(stated - (l0 + m * g / k)) == 0
    wrong = check_text(tmp_path, HANGING.replace("omega_n: sqrt(k/m)", "omega_n: sqrt(g/l0)"))
    assert wrong.answers[0].verdict == "wrong"


@pytest.mark.parametrize(
    ("given", "why"),
    [
        ("sqrt(6*g/L)", "about the centre of mass was used"),  # I_C = m*L^2/12 for I_O
        ("sqrt(2*g/L)", "own moments of inertia I_C were left out"),  # a point mass at L/2
        ("sqrt(g/(2*L))", ""),  # no slip of the inertia gives this
    ],
)
def test_a_frequency_with_the_wrong_inertia_is_diagnosed(tmp_path, given, why):
    text = shipped("compound-pendulum-linearized").replace("sqrt(3*g/(2*L))", given, 1)
    answer = next(a for a in check_text(tmp_path, text).answers if a.quantity == "omega_n")
    assert answer.verdict == "wrong"
    assert (why in answer.message) if why else "this is what you get" not in answer.message


@pytest.mark.parametrize(
    ("answers", "verdicts"),
    [
        ("  omega_n: sqrt(k/m)\n  zeta: c/(2*sqrt(k*m))\n", ["correct", "correct"]),
        ("  omega_n: sqrt(k/m) + Omega\n  zeta: c/sqrt(k*m)\n", ["wrong", "wrong"]),
    ],
)
def test_a_driven_oscillators_frequency_is_its_free_oscillations(tmp_path, answers, verdicts):
    """A new student's spring-mass-damper driven by F0*cos(Omega*t): omega_n, zeta and the
    period were undecided ("the state linearized about is not an equilibrium: x'' = …
    F0*cos(Omega*t) … there"). A forcing of time alone changes no coefficient of the
    motion, so they are the free oscillation's: derived by hand, ω_n² = k/m, 2ζω_n = c/m."""
    text = shipped("spring-mass-damper").split("answers:")[0]
    text = text.replace("c: N*s/m,", "c: N*s/m, F0: N, Omega: rad/s,")
    text = text.replace(
        "  floor: {body: block, vector: [0, N]}\n",
        "  floor: {body: block, vector: [0, N]}\n"
        "  drive: {body: block, vector: [F0*cos(Omega*t), 0]}\n",
    )
    text = text.replace("= 0\n  - N = m*g", "= F0*cos(Omega*t)\n  - N = m*g")
    result = check_text(tmp_path, text + "answers:\n" + answers)
    assert result.equations[0].verdict == "matches"
    assert [a.verdict for a in result.answers] == verdicts, [a.message for a in result.answers]


def test_a_constant_push_still_leaves_no_equilibrium_where_it_is_asked(tmp_path):
    """The negative case: a constant force P keeps the spring stretched away from l0, so the
    state asked for is no equilibrium, however it is written."""
    text = shipped("spring-mass-damper").split("answers:")[0].split("equations:")[0]
    text = text.replace("c: N*s/m,", "c: N*s/m, P: N,").replace(
        "  floor: {body: block, vector: [0, N]}\n",
        "  floor: {body: block, vector: [0, N]}\n  push: {body: block, vector: [P, 0]}\n",
    )
    result = check_text(tmp_path, text + "answers:\n  omega_n: sqrt(k/m)\n")
    assert result.answers[0].verdict == "undecided"
    assert "not an equilibrium" in result.answers[0].message


def test_no_small_angle_reading_of_an_angle_the_instant_puts_away_from_zero(tmp_path):
    """A new student's gyroscope at θ = π/2 was offered "right only near psi = theta = phi =
    0": sin θ ≈ θ says nothing of a problem asked at θ = π/3. An instant that leaves θ free
    (θ' = 0 only) keeps the reading."""
    text = shipped("compound-pendulum-linearized").replace("linearize: {about: {theta: 0}}\n", "")
    text = text.split("answers:")[0]
    for instant, offered in (('theta: pi/3, "theta\'": 0', False), ('"theta\'": 0', True)):
        there = text.replace("equations:", f"instant: {{{instant}}}\nequations:")
        first = check_text(tmp_path, there).equations[0]
        assert first.verdict == "wrong"
        assert ("linearized" in [d.kind for d in first.diagnosis]) is offered, first.message
