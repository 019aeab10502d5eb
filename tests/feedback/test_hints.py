"""Hints point the right way (the held-out trial of issue 15, D10): a hint names the kind
and its concept, and its direction agrees with the full message."""

from __future__ import annotations

from fbdcheck.check import check_file

BALL = """\
title: Solid ball rolling down an incline, moments about its centre
given: {m: kg, R: m, g: m/s^2, beta: rad}
coordinates: {x: m, theta: rad}
points:
  C: [x, R]
  P: [x, 0]
bodies:
  ball: {mass: m, center: C, inertia: 2/5*m*R^2, angle: -theta}
forces:
  weight:   {body: ball, at: C, vector: [m*g*sin(beta), -m*g*cos(beta)]}
  normal:   {body: ball, at: P, vector: [0, N]}
  friction: {body: ball, at: P, vector: [-F, 0]}
unknowns: [N, F]
constraints:
  - x = R*theta
moments: {ball: C}
equations:
  - m*x'' = m*g*sin(beta) - F
"""


def wrong(tmp_path, equation: str):
    path = tmp_path / "ball.yaml"
    path.write_text(BALL + f"  - {equation}\n")
    (found,) = [e for e in check_file(path).equations if e.text == equation]
    assert found.verdict == "wrong"
    return found


def test_i_about_the_contact_point_used_about_the_centre_is_hinted_as_such(tmp_path):
    e = wrong(tmp_path, "7/5*m*R^2*theta'' = F*R")
    first = e.diagnosis[0]
    assert first.kind == "parallel_axis" and "remove" in first.message
    assert "about P is used where the one about the centre of mass belongs" in first.hint
    assert "is not I_C" not in first.hint  # that would say: add m·d²
    assert all("(P)" not in d.hint for d in e.diagnosis)  # moments stay about C
    hints = {d.kind: d.hint for d in e.diagnosis}
    assert "(C, as declared)" in hints["wrong_point"]  # the point to take moments about


def test_i_c_about_the_contact_point_is_hinted_as_missing_m_d2(tmp_path):
    text = BALL.replace("moments: {ball: C}", "moments: {ball: P}")
    path = tmp_path / "ballP.yaml"
    path.write_text(text + "  - 2/5*m*R^2*theta'' = m*g*R*sin(beta)\n")
    (e,) = [x for x in check_file(path).equations if x.verdict == "wrong"]
    first = e.diagnosis[0]
    assert first.kind == "parallel_axis"
    assert first.hint.startswith("the moment of inertia about P is not I_C")
