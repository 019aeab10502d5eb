"""Answers for Lagrange's equations — T, V and the generalized forces — against a
derivation here from the positions (v = dr/dt, V = −Σ F·r for constant forces, Q by
virtual work), with wrong variants."""

from __future__ import annotations

import pytest
import sympy

from fbdcheck.check import check_file

ROD = """
given: {m: kg, g: m/s^2, L: m, c: N*m*s}
coordinates: {theta: rad}
points:
  O: [0, 0]
  C: [L/2*sin(theta), -L/2*cos(theta)]
bodies:
  rod: {mass: m, center: C, inertia: m*L^2/12, angle: theta}
gravity: [0, -g]
forces:
  pin: {body: rod, at: O, vector: [Ox, Oy]}
couples:
  drag: {body: rod, moment: -c*theta'}
unknowns: [Ox, Oy]
answers:
  T: @t@
  V: @v@
  Q_theta: @q@
"""

m, g, L, c, th, thd = sympy.symbols("m g L c theta thetad")


def derived() -> dict[str, sympy.Expr]:
    """T from v = dr/dt of the centre and ω = θ'; V = m·g·y_C; Q of the drag by virtual work
    (δW = M·δθ); the weight's Q is −∂V/∂θ."""
    t = sympy.Symbol("t")
    angle = sympy.Function("q")(t)
    centre = sympy.Matrix([L / 2 * sympy.sin(angle), -L / 2 * sympy.cos(angle)])
    v = centre.diff(t)
    kinetic = m * (v.T * v)[0] / 2 + (m * L**2 / 12) * angle.diff(t) ** 2 / 2
    swap = {angle.diff(t): thd, angle: th}
    kinetic = sympy.simplify(kinetic.subs(swap))
    potential = m * g * centre[1].subs(angle, th)
    return {
        "T": kinetic,
        "V": potential,
        "Q_nc": -c * thd,
        "Q_all": -c * thd - sympy.diff(potential, th),
    }


def written(expr: sympy.Expr) -> str:
    return sympy.sstr(expr).replace("thetad", "theta'").replace("**", "^")


def filled(**values: str) -> str:
    text = ROD
    for key, value in values.items():
        text = text.replace(f"@{key}@", value)
    return text


def answers(tmp_path, **values: str) -> dict[str, str]:
    path = tmp_path / "rod.yaml"
    path.write_text(filled(**values))
    return {a.quantity: a.verdict for a in check_file(path).answers}


def test_t_v_and_q_are_the_derived_ones_v_up_to_a_constant_q_with_or_without_the_weight(
    tmp_path,
):
    d = derived()
    for q in ("Q_nc", "Q_all"):
        found = answers(tmp_path, t=written(d["T"]), v=written(d["V"] + 5), q=written(d[q]))
        assert found == {"T": "correct", "V": "correct", "Q_theta": "correct"}, q


@pytest.mark.parametrize(
    ("part", "slip"),
    [
        ("t", "m*L^2/24*theta'^2"),  # I_C alone: the centre's motion forgotten
        ("v", "m*g*L/2*cos(theta)"),  # the sign of the height
        ("v", "-m*g*L*cos(theta) + theta'"),  # a rate in V
        ("q", "c*theta'"),  # the drag's sense
    ],
)
def test_a_slip_in_t_v_or_q_is_wrong(tmp_path, part, slip):
    d = derived()
    values = {"t": written(d["T"]), "v": written(d["V"]), "q": written(d["Q_nc"]), part: slip}
    name = {"t": "T", "v": "V", "q": "Q_theta"}[part]
    assert answers(tmp_path, **values)[name] == "wrong"


def test_a_declared_t_is_the_scenes_own_name(tmp_path):
    """T is a tension in many problems: declared, it is that unknown, not the energy."""
    energy = written(derived()["T"])
    text = filled(t=energy, v="0", q="0").replace("unknowns: [Ox, Oy]", "unknowns: [Ox, Oy, T]")
    path = tmp_path / "tension.yaml"
    path.write_text(text.split("  V:")[0])
    assert answers(tmp_path, t=energy, v="0", q="0")["T"] == "correct"  # the energy
    assert check_file(path).answers[0].verdict != "correct"  # the unknown T, undetermined
