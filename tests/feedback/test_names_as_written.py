"""Names in feedback as the student wrote them: ``θ''`` where they wrote θ, not the
``theta''`` it is spelt as inside (feedback.written.written_name) — in the expected equation,
the degrees-of-freedom table and what is left undetermined."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from tests import test_deadline as deadline_tests
from tests.support import PROBLEMS

PENDULUM = """\
title: pendulum
given: {m: kg, L: m, g: m/s^2}
coordinates: {Q: rad}
points:
  O: [0, 0]
  C: [L/2*sin(Q), -L/2*cos(Q)]
bodies:
  rod: {mass: m, center: C, inertia: m*L^2/12, angle: Q}
forces:
  pin: {body: rod, at: O, vector: [Ox, Oy]}
gravity: [0, -g]
unknowns: [Ox, Oy]
moments: {rod: O}
equations:
  - m*L^2/3*Q'' = -m*g*L*sin(Q)
"""


@pytest.mark.parametrize(("written", "spelt"), [("θ", "theta"), ("φ", "phi"), ("β", "beta")])
def test_a_greek_coordinate_is_shown_as_written(check_yaml, written, spelt):
    result = check_yaml(PENDULUM.replace("Q", written))
    eq = result.equations[0]
    assert eq.verdict == "wrong"
    assert f"{written}''" in eq.aim.expected and f"sin({written})" in eq.aim.expected
    assert spelt not in eq.aim.expected and spelt not in eq.message
    assert f"{written}''" in result.dof.unknowns and f"{spelt}''" not in result.dof.unknowns
    assert f"{written}''" in result.undetermined


def test_a_name_written_spelt_out_is_shown_spelt_out(check_yaml):
    """The negative case: ``theta`` stays ``theta``, and the scene's own counts are unchanged
    by a Greek file checked before (they are not rewritten in place)."""
    greek = check_yaml(PENDULUM.replace("Q", "θ"), name="greek.yaml")
    plain = check_yaml(PENDULUM.replace("Q", "theta"), name="plain.yaml")
    assert "theta''" in plain.equations[0].aim.expected
    assert "θ" not in plain.equations[0].aim.expected + plain.equations[0].message
    assert plain.dof.unknowns == ["theta''", "Ox", "Oy"]
    assert greek.dof.unknowns == ["θ''", "Ox", "Oy"]


def test_the_text_report_shows_the_names_as_written(tmp_path):
    path = tmp_path / "greek.yaml"
    path.write_text(PENDULUM.replace("Q", "θ"), encoding="utf-8")
    run = subprocess.run(
        [sys.executable, "-m", "fbdcheck", str(path)],
        capture_output=True,
        text=True,
        encoding="utf-8",
        env={**os.environ, "COLUMNS": "200", "PYTHONIOENCODING": "utf-8"},
    )
    assert run.returncode == 1, run.stderr
    assert "theta" not in run.stdout
    assert "θ'', Ox, Oy" in run.stdout


def test_a_name_declared_in_greek_is_shown_so_wherever_else_it_is_spelt_out(check_yaml):
    """Found by review: ``coordinates: {θ: rad}`` with ``theta`` in every expression was
    shown ``theta``; the declaration's own spelling counts (the scene keeps it)."""
    text = PENDULUM.replace("Q", "theta").replace("{theta: rad}", "{θ: rad}")
    result = check_yaml(text)
    assert "θ''" in result.dof.unknowns
    assert "θ''" in result.equations[0].aim.expected


def test_a_greek_letter_in_the_title_names_nothing(check_yaml):
    result = check_yaml(PENDULUM.replace("Q", "theta").replace("title: pendulum", "title: θ"))
    assert result.dof.unknowns == ["theta''", "Ox", "Oy"]


SLOW = deadline_tests.SLOW.replace("x", "ξ").replace("= (a+b+c+d)^60\n", "= a + b\n")


def test_out_of_time_the_names_are_as_written_throughout(tmp_path):
    """Found by review: when the file's budget ran out, the counts kept ``xi''`` while the
    feedback already said ``ξ''``."""
    from fbdcheck.check import check_file

    path = tmp_path / "slow.yaml"
    path.write_text(SLOW, encoding="utf-8")
    result = check_file(path, budget=2)
    assert result.dof is not None
    assert "ξ''" in result.dof.unknowns and "xi''" not in result.dof.unknowns
    assert all("xi" not in (e.message or "") for e in result.equations)


def test_linearized_about_a_greek_coordinate(check_yaml):
    text = PENDULUM.replace("Q", "θ") + "linearize: {about: {θ: 0}}\n"
    result = check_yaml(text)
    assert result.dof.linearized_about.startswith("θ = 0"), result.dof.linearized_about


def test_the_keys_renaming_names_the_students_coordinate_as_written(tmp_path):
    from fbdcheck.check import check_file
    from fbdcheck.derivation import load_key

    key = tmp_path / "key.yaml"
    key.write_text(PENDULUM.replace("Q", "theta").replace("-m*g*L*sin", "-m*g*L/2*sin"))
    student = tmp_path / "student.yaml"
    student.write_text(PENDULUM.replace("Q", "φ"), encoding="utf-8")
    result = check_file(student, key=load_key(key))
    assert result.key is not None
    assert result.key.unknowns["φ"] == "theta" and "phi" not in result.key.unknowns


def test_a_linearization_slip_names_the_coordinate_as_written(check_yaml):
    """The wrong-equilibrium message wrote ``theta = pi`` beside an expected ``θ''``."""
    text = (
        PENDULUM.replace("Q", "θ").replace(
            "- m*L^2/3*θ'' = -m*g*L*sin(θ)", "- m*L^2/3*θ'' = m*g*L/2*θ"
        )
        + "linearize: {about: {θ: 0}}\n"
    )
    eq = check_yaml(text).equations[0]
    assert eq.verdict == "wrong"
    kinds = {d.kind: d.message for d in eq.diagnosis}
    assert "wrong_equilibrium" in kinds, kinds
    assert "about θ = 0" in kinds["wrong_equilibrium"] and "theta" not in kinds["wrong_equilibrium"]


@pytest.mark.parametrize(("written", "right", "wrong"), [("ω_n", "sqrt(3*g/(2*L))", "sqrt(g/L)")])
def test_an_oscillation_answer_named_in_greek_is_the_one_spelt_out(
    check_yaml, written, right, wrong
):
    """Found by review (older than the names as written): ``ω_n:`` was "undeclared", where
    ``omega_n:`` is the natural frequency of a linearize: problem."""
    text = (PROBLEMS / "compound-pendulum-linearized.yaml").read_text()
    assert "  omega_n: sqrt(3*g/(2*L))" in text
    for value, verdict in ((right, "correct"), (wrong, "wrong")):
        answer = check_yaml(text.replace("  omega_n: sqrt(3*g/(2*L))", f"  {written}: {value}"))
        found = {a.quantity: a.verdict for a in answer.answers}
        assert found[written] == verdict, found


def test_a_generalized_force_named_in_greek_is_lagranges(check_yaml):
    from tests.mechanics.test_lagrange import derived, filled
    from tests.mechanics.test_lagrange import written as text_of

    d = derived()
    text = filled(t=text_of(d["T"]), v=text_of(d["V"]), q=text_of(d["Q_nc"]))
    greek = text.replace("  Q_theta:", "  Q_θ:")
    found = {a.quantity: a.verdict for a in check_yaml(greek).answers}
    assert found["Q_θ"] == "correct", found
    wrong = greek.replace(f"  Q_θ: {text_of(d['Q_nc'])}", f"  Q_θ: {text_of(-d['Q_nc'])}")
    assert {a.quantity: a.verdict for a in check_yaml(wrong).answers}["Q_θ"] == "wrong"


GREEK_ROD = """\
title: rod
given: {m: kg, L: m, g: m/s^2}
coordinates: {θ: rad}
points:
  POINT: [0, 0]
  C: [L/2*sin(θ), -L/2*cos(θ)]
bodies:
  BODY: {mass: m, center: C, inertia: m*L^2/12, angle: θ}
forces:
  pin: {body: BODY, at: POINT, vector: [Ox, Oy]}
gravity: [0, -g]
unknowns: [Ox, Oy]
moments: {BODY: POINT}
equations:
  - Ox = m*L/2*(cos(θ)*θ'' - sin(θ)*θ'^2)
  - Oy = m*L/2*(sin(θ)*θ'' + cos(θ)*θ'^2)
  - -m*g*L/2*sin(θ) = m*L^2/12*θ''
"""


def _greek_rod(body: str, point: str) -> str:
    return GREEK_ROD.replace("BODY", body).replace("POINT", point)


def test_bodies_and_points_declared_in_greek_are_named_so_in_every_sentence(check_yaml):
    """Found at stop 31: the labels mechanics builds (``weight of rho``, ``ΣM_Omega on
    rho``) spelt the student's ρ and Ω out, in the text and in the JSON's body and point."""
    result = check_yaml(_greek_rod("ρ", "Ω"))
    right, weight, inertia = result.equations
    assert right.verdict == "matches" and right.target == "ρ: forces along x"
    assert weight.message == "wrong: weight of ρ is missing from ΣF_y on ρ: add its term -g*m"
    assert "ΣM_Ω on ρ" in inertia.message and "about Ω" in inertia.message
    assert (weight.aim.body, inertia.aim.body, inertia.aim.point) == ("ρ", "ρ", "Ω")
    assert all(d.hint.count("ρ") for d in weight.diagnosis if d.kind == "missing_force")
    seen = " ".join(
        [e.target or "" for e in result.equations]
        + [e.message for e in result.equations]
        + [d.message + d.hint for e in result.equations for d in e.diagnosis]
    )
    assert "rho" not in seen and "Omega" not in seen


def test_bodies_and_points_named_in_ascii_stay_so(check_yaml):
    result = check_yaml(_greek_rod("rho", "Omega"))
    assert "ΣF_y on rho" in result.equations[1].message
    assert "ΣM_Omega on rho" in result.equations[2].message
    assert "ρ" not in result.equations[2].message + result.equations[1].message


def test_a_name_inside_another_is_not_that_name(check_yaml):
    """A force ``pin_rho`` on the body ρ keeps its name: only whole names are ρ's."""
    text = _greek_rod("ρ", "Ω").replace("  pin:", "  pin_rho:").replace("- Ox = m*L", "- 0 = m*L")
    message = check_yaml(text).equations[0].message
    assert message == "wrong: pin_rho is missing from ΣF_x on ρ: add its term Ox"


def test_a_mistyped_greek_name_is_quoted_as_written(check_yaml):
    result = check_yaml(_greek_rod("ρ", "Ω").replace("at: Ω,", "at: Ωx,"))
    assert [e.message for e in result.errors] == [
        "at 'Ωx' is not a declared point; did you mean 'Ω'?"
    ]
    result = check_yaml(_greek_rod("ρ", "Ω").replace("moments: {ρ:", "moments: {ρx:"))
    assert [e.message for e in result.errors] == [
        "moments for 'ρx' is not a declared body; did you mean 'ρ'?"
    ]


def test_the_picture_labels_points_as_declared(tmp_path):
    import xml.etree.ElementTree as ET

    from fbdcheck.derivation import derive_file
    from fbdcheck.drawing import draw_svg

    texts = {}
    for point in ("Ω", "Omega"):
        path = tmp_path / f"{point}.yaml"
        path.write_text(_greek_rod("ρ", point), encoding="utf-8")
        _, judge = derive_file(path, 5.0, "0", "exact")
        assert judge is not None
        root = ET.fromstring(draw_svg(judge.mech.model))
        texts[point] = {
            "".join(e.itertext()) for e in root.iter("{http://www.w3.org/2000/svg}text")
        }
    assert "Ω" in texts["Ω"] and "Omega" not in texts["Ω"]
    assert "Omega" in texts["Omega"]


def test_a_key_the_format_spells_is_not_rewritten_into_greek(check_yaml):
    """Found by review: with a given declared ``μ``, the scene reader's "friction needs mu:"
    read "friction needs μ:" (the key must be spelt mu). Only the names an error quotes are
    the student's."""
    text = _greek_rod("ρ", "Ω").replace("given: {m: kg,", "given: {μ: 1, m: kg,")
    text = text.replace("  pin:", "  rub: {body: ρ, at: Ω, friction: {μ: μ}}\n  pin:")
    messages = [e.message for e in check_yaml(text).errors]
    assert any("needs mu:" in m for m in messages), messages
    assert any("unknown key 'μ'" in m and "one of: mu," in m for m in messages), messages
