"""Answers on the trajectory from ``initial:``: right where the first integrals keep their
initial values (issue 15, finding 7) — never accepted elsewhere, never lost where they hold
for every state.
"""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest
import sympy

import fbdcheck.verdicts.trajectory as trajectory
from fbdcheck.check import check_file
from fbdcheck.derivation import derive_file
from fbdcheck.mechanics.symbols import coordinate_symbol
from fbdcheck.report import render
from fbdcheck.verdicts.trajectory import ON_TRAJECTORY
from tests.support import PROBLEMS

HERE = Path(__file__).parent / "problems"
CHIMNEY = (HERE / "falling-chimney.yaml").read_text()
NR = "  Nr: m*g*(5*cos(theta) - 3)/2"
ENERGY = "  - m*L^2/6*theta'^2 + m*g*L/2*cos(theta) = m*g*L/2\n"
REST = 'initial: {theta: 0, "theta\'": 0}'


def checked(tmp_path: Path, text: str, name: str = "problem.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return check_file(path)


def answer(result, quantity: str):
    return next(a for a in result.answers if a.quantity == quantity)


def variant(old: str, new: str, text: str = CHIMNEY) -> str:
    assert old in text, old
    return text.replace(old, new, 1)


def test_the_chimney_reaction_from_the_energy_is_correct_on_the_trajectory(tmp_path):
    result = checked(tmp_path, CHIMNEY)
    assert result.status == "pass"
    nr = answer(result, "Nr")
    assert nr.verdict == "correct" and nr.message == ON_TRAJECTORY
    for quantity in ("theta''", "Nt"):  # they hold for every state: simply correct
        assert answer(result, quantity).verdict == "correct"
        assert answer(result, quantity).message == ""
    out = io.StringIO()
    render("json", [result], out)
    document = json.loads(out.getvalue())["files"][0]["answers"]
    nr_json = next(a for a in document if a["quantity"] == "Nr")
    assert nr_json["verdict"] == "correct" and nr_json["message"] == ON_TRAJECTORY
    text = io.StringIO()
    render("text", [result], text)
    assert ON_TRAJECTORY in " ".join(text.getvalue().split())


def test_an_answer_wrong_on_the_trajectory_is_wrong(tmp_path):
    result = checked(tmp_path, variant(NR, "  Nr: m*g*(5*cos(theta) - 2)/2"))
    nr = answer(result, "Nr")
    assert nr.verdict == "wrong" and "neither" in nr.message and nr.message != ON_TRAJECTORY
    assert nr.expected is not None and "nan" not in nr.expected
    assert result.status == "fail"


@pytest.mark.parametrize(
    "line, verdict",
    [
        ("  Nr: m*g*(2.5*cos(theta) - 1.5)", "correct"),  # decimals, exactly the right one
        ("  theta'^2: 3.0*g/L*(1 - cos(theta))", "correct"),
        ("  Nr: m*g*(2.5*cos(theta) - 1.0)", "wrong"),
    ],
)
def test_a_decimal_answer_is_judged_on_the_trajectory_too(tmp_path, line, verdict):
    """A decimal answer is tried on the trajectory after its tolerance (not before, like an
    exact one, and not never: a stop once marked the first two wrong)."""
    quantity = line.split(":")[0].strip()
    got = answer(checked(tmp_path, variant(NR, line)), quantity)
    assert got.verdict == verdict
    if verdict == "correct":
        assert got.message == ON_TRAJECTORY
    else:
        assert "neither" in got.message and got.expected is not None


def test_an_answer_undecided_on_the_trajectory_still_shows_its_expected_value(
    tmp_path, monkeypatch
):
    import fbdcheck.verdicts.answers as answers

    undecided = type("Found", (), {"status": "undecided", "reason": "no time", "exact": False})
    monkeypatch.setattr(answers, "on_trajectory", lambda *args: undecided)
    nr = answer(checked(tmp_path, variant(NR, "  Nr: m*g*(5*cos(theta) - 2)/2")), "Nr")
    assert nr.verdict == "undecided" and "no time" in nr.message
    assert nr.expected is not None and "cos" in nr.expected


def test_without_initial_the_trajectory_answer_does_not_hold_for_every_state(tmp_path):
    result = checked(tmp_path, variant(REST + "\n", "", variant(ENERGY, "")))
    nr = answer(result, "Nr")
    assert nr.verdict == "wrong" and nr.message == ""


def test_another_initial_rate_is_another_trajectory(tmp_path):
    moving = variant(REST, 'initial: {theta: 0, "theta\'": w0}')
    moving = variant(
        "given: {m: kg, L: m, g: m/s^2}", "given: {m: kg, L: m, g: m/s^2, w0: 1/s}", moving
    )
    moving = variant(ENERGY, "", moving)
    assert answer(checked(tmp_path, moving), "Nr").verdict == "wrong"
    # θ'² = w0² + 3g/L·(1 − cos θ) on this one
    right = variant(NR, "  Nr: m*g*(5*cos(theta) - 3)/2 - m*L*w0^2/2", moving)
    nr = answer(checked(tmp_path, right), "Nr")
    assert nr.verdict == "correct" and nr.message == ON_TRAJECTORY


def test_another_initial_angle_is_another_trajectory(tmp_path):
    tilted = variant(ENERGY, "", variant(REST, 'initial: {theta: pi/3, "theta\'": 0}'))
    assert answer(checked(tmp_path, tilted), "Nr").verdict == "wrong"
    right = variant(NR, "  Nr: m*g*(5*cos(theta) - 3/2)/2", tilted)  # 3·cos(π/3) = 3/2
    assert answer(checked(tmp_path, right), "Nr").message == ON_TRAJECTORY


def test_a_damped_chimney_has_no_energy_integral(tmp_path):
    damped = variant("given: {m: kg, L: m, g: m/s^2}", "given: {m: kg, L: m, g: m/s^2, c: N*m*s}")
    damped = variant(
        "gravity: [0, -g]\n",
        "gravity: [0, -g]\ncouples:\n  damper: {body: chimney, moment: c*theta'}\n",
        variant(ENERGY, "", damped),
    )
    nr = answer(checked(tmp_path, damped), "Nr")
    assert nr.verdict == "wrong" and "damper" in nr.message and "not conserved" in nr.message


def test_the_students_energy_equation_alone_is_a_first_integral(tmp_path, monkeypatch):
    monkeypatch.setattr(trajectory, "energy_integrals", lambda model, red: [])
    nr = answer(checked(tmp_path, CHIMNEY), "Nr")
    assert nr.verdict == "correct" and nr.message == ON_TRAJECTORY
    alone = answer(checked(tmp_path, variant(ENERGY, "")), "Nr")
    assert alone.verdict == "wrong" and "no first integral" in alone.message
    wrong_constant = variant(ENERGY, "  - m*L^2/6*theta'^2 + m*g*L/2*cos(theta) = m*g*L\n")
    assert answer(checked(tmp_path, wrong_constant), "Nr").verdict == "wrong"


def test_the_governor_arm_follows_its_jacobi_integral(tmp_path):
    text = (HERE / "governor-arm.yaml").read_text()
    text = variant("Omega: rad/s}", "Omega: rad/s, theta0: rad}", text)
    text = variant("equations:", 'initial: {theta: theta0, "theta\'": 0}\nequations:', text)
    # θ'² = Ω²(sin²θ − sin²θ0) + 3g/L·(cos θ − cos θ0) from the Jacobi integral
    oz = "  Oz: m*(L*Omega^2*sin(theta)^2 + L*theta'^2 + 2*g*cos(theta))/2"
    on_it = (
        "  Oz: m*(L*Omega^2*(2*sin(theta)^2 - sin(theta0)^2) + g*(5*cos(theta) - 3*cos(theta0)))/2"
    )
    result = checked(tmp_path, variant(oz, on_it, text))
    assert answer(result, "Oz").verdict == "correct"
    assert answer(result, "Oz").message == ON_TRAJECTORY
    assert answer(result, "theta''").message == ""  # for every state
    off = on_it.replace("2*sin(theta)^2", "sin(theta)^2")  # the centrifugal part left out
    assert answer(checked(tmp_path, variant(oz, off, text)), "Oz").verdict == "wrong"


CART = (PROBLEMS / "cart-pendulum.yaml").read_text()
MOMENTUM = "  - (M + m)*X' + m*L/2*cos(theta)*theta' = 0\n"


def cart_pendulum(tmp_path: Path, momentum: bool) -> str:
    """The cart-pendulum released from rest at theta0, with Px on the trajectory written
    from the energy and the momentum (θ'² a function of θ alone)."""
    text = CART.replace("g: m/s^2}", "g: m/s^2, theta0: rad}")
    text = text.replace(
        "equations:\n",
        'initial: {X: 0, theta: theta0, "X\'": 0, "theta\'": 0}\nequations:\n'
        + (MOMENTUM if momentum else ""),
    )
    result, judge = derive_file(_written(tmp_path, text), 5.0, "0", "exact", False)
    assert judge is not None
    symbols = {s.name: s for s in judge.mech.model.given.values()}
    px = next(u for u in judge.unknowns if u.name == "Px")
    reference = judge.expected(px)
    names = {str(s): s for s in reference.free_symbols}
    M, m, L, g, t0 = (symbols[k] for k in ("M", "m", "L", "g", "theta0"))
    theta, rate, cart = names["theta"], names["theta'"], sympy.Symbol("v")
    x_rate = -m * L / 2 * sympy.cos(theta) * rate / (M + m)
    kinetic = (M + m) * cart**2 / 2 + m * L / 2 * sympy.cos(theta) * cart * rate
    kinetic += m * L**2 / 6 * rate**2
    energy = (kinetic - m * g * L / 2 * (sympy.cos(theta) - sympy.cos(t0))).subs(cart, x_rate)
    squared = sympy.solve(energy, rate**2)[0]
    on_it = sympy.simplify(reference.subs(names.get("X'", cart), x_rate).subs(rate**2, squared))
    assert rate not in on_it.free_symbols
    return text.replace("lint: {disable: [no-answers]}", "answers:\n  Px: " + sympy.sstr(on_it))


def _written(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "cart.yaml"
    path.write_text(text)
    return path


def test_two_integrals_decide_the_cart_pendulum(tmp_path):
    result = check_file(_written(tmp_path, cart_pendulum(tmp_path, momentum=True)))
    assert answer(result, "Px").verdict == "correct"
    assert answer(result, "Px").message == ON_TRAJECTORY


def test_the_scenes_own_momentum_decides_the_cart_without_the_students(tmp_path):
    """No horizontal force acts on the cart and its rod: the momentum along the track is
    one of the scene's integrals, found by the rank test, so the answer is right on the
    trajectory without the student's momentum equation (it was "not decided")."""
    result = check_file(_written(tmp_path, cart_pendulum(tmp_path, momentum=False)))
    px = answer(result, "Px")
    assert px.verdict == "correct" and px.message == ON_TRAJECTORY


def test_the_energy_alone_does_not_decide_two_degrees_of_freedom(tmp_path):
    """The track tilted (gravity along it too): the momentum is no integral, the energy
    alone leaves more than one dimension of states, and the level answer is not decided."""
    text = cart_pendulum(tmp_path, momentum=False)
    assert "gravity: [0, -g]" in text
    result = check_file(_written(tmp_path, text.replace("gravity: [0, -g]", "gravity: [g/10, -g]")))
    px = answer(result, "Px")
    assert px.verdict == "wrong" and "not decided" in px.message


@pytest.mark.parametrize("mode", ["fast", "proof"])
def test_the_trajectory_test_is_exact_in_every_mode(tmp_path, mode):
    path = tmp_path / "chimney.yaml"
    path.write_text(CHIMNEY)
    nr = answer(check_file(path, mode=mode), "Nr")
    assert nr.verdict == "correct" and nr.message == ON_TRAJECTORY


def test_an_initial_state_missing_a_rate_fixes_no_integral(tmp_path):
    partial = variant(ENERGY, "", variant(REST, "initial: {theta: 0}"))
    nr = answer(checked(tmp_path, partial), "Nr")
    assert nr.verdict == "wrong" and "no first integral" in nr.message


def test_at_an_instant_the_trajectory_fixes_the_rate_there(tmp_path):
    horizontal = variant(REST, REST + "\ninstant: {theta: pi/2}", variant(ENERGY, ""))
    horizontal = variant(NR, "  Nr: -3*m*g/2", horizontal)  # θ'² = 3g/L when horizontal
    horizontal = variant("  Nt: -m*g*sin(theta)/4", "  Nt: -m*g/4", horizontal)
    horizontal = variant("  theta'': 3*g/(2*L)*sin(theta)", "  theta'': 3*g/(2*L)", horizontal)
    result = checked(tmp_path, horizontal)
    assert answer(result, "Nr").verdict == "correct"
    assert answer(result, "Nr").message == ON_TRAJECTORY
    assert answer(result, "Nt").verdict == "correct" and answer(result, "Nt").message == ""
    off = answer(checked(tmp_path, variant("  Nr: -3*m*g/2", "  Nr: -m*g", horizontal)), "Nr")
    assert off.verdict == "wrong"


def test_an_instant_that_fixes_every_rate_is_judged_there_alone(tmp_path):
    # at rest and horizontal: not on the trajectory from rest upright, so nothing follows
    # from it — the answer with that trajectory's θ'² is simply wrong there
    still = variant(REST, REST + '\ninstant: {theta: pi/2, "theta\'": 0}', variant(ENERGY, ""))
    still = variant(NR, "  Nr: -3*m*g/2", still)
    nr = answer(checked(tmp_path, still), "Nr")
    assert nr.verdict == "wrong" and nr.message == ""


def test_a_spring_stores_energy_and_a_damper_takes_it(tmp_path):
    damped = (PROBLEMS / "spring-mass-incline-damped.yaml").read_text()
    damped += 'initial: {x: l0, "x\'": 0}\n'
    undamped = damped.replace(", damping: c", "").replace(" - c*x'/m", "").replace(" - c*x'", "")
    for text, found in ((undamped, ["the energy T + V"]), (damped, [])):
        path = tmp_path / "spring.yaml"
        path.write_text(text)
        _, judge = derive_file(path, 5.0, "0", "exact", False)
        assert judge is not None
        assert [i.label for i in trajectory.known_integrals(judge.prepared)] == found
    path.write_text(undamped)
    assert check_file(path).status == "pass"


def test_a_momentum_integral_alone_is_solved_for_its_rate(tmp_path, monkeypatch):
    monkeypatch.setattr(trajectory, "energy_integrals", lambda model, red: [])
    text = cart_pendulum(tmp_path, momentum=True)
    _, judge = derive_file(_written(tmp_path, text), 5.0, "0", "exact", False)
    assert judge is not None
    symbols = {s.name: s for s in judge.mech.model.given.values()}
    M, m, L = (symbols[k] for k in ("M", "m", "L"))
    reference = judge.expected(next(u for u in judge.unknowns if u.name == "Px"))
    theta, rate, x_rate = (
        coordinate_symbol(q, k) for q, k in (("theta", 0), ("theta", 1), ("X", 1))
    )
    momentum = (M + m) * x_rate + m * L / 2 * sympy.cos(theta) * rate  # zero on the motion
    head = text.split("answers:\n", 1)[0]
    for extra, verdict in ((momentum, "correct"), (momentum - m * x_rate, "wrong")):
        line = "answers:\n  Px: " + sympy.sstr(reference + m * rate * extra) + "\n"
        px = answer(check_file(_written(tmp_path, head + line)), "Px")
        assert px.verdict == verdict
        assert (px.message == ON_TRAJECTORY) == (verdict == "correct")
