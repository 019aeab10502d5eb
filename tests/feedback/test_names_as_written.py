"""Names in feedback as the student wrote them: ``θ''`` where they wrote θ, not the
``theta''`` it is spelt as inside (feedback.written.written_name) — in the expected equation,
the degrees-of-freedom table and what is left undetermined."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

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
