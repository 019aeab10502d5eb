"""A uniform load's resultant put at the beam's free end: named as the resultant at the
wrong point first (a new student's cantilever, ``MA = w*L^2 + P*L``), before the lever
arm of a force taken at another point (the same edit); and the lever arm's hint names the
moment point, not the point the force was taken at ("its moment about B …" for moments
about A)."""

from __future__ import annotations

CANTILEVER = """\
title: Cantilever beam built in at A, uniform load w over its length and a tip load P
given: {w: N/m, P: N, L: m}
points:
  A: [0, 0]
  B: [L, 0]
bodies:
  beam: {}
forces:
  snow: {body: beam, distributed: {from: A, to: B, per_length: [0, -w]}}
  tip: {body: beam, at: B, vector: [0, -P]}
  wall: {body: beam, at: A, vector: [Ax, Ay]}
couples:
  wall_moment: {body: beam, moment: MA}
unknowns: [Ax, Ay, MA]
moments: {beam: A}
equations:
  - Ax = 0
  - Ay = w*L + P
  - MA = w*L^2/2 + P*L
"""
MOMENT = "  - MA = w*L^2/2 + P*L"


def test_the_cantilever_is_right_as_written(check_yaml):
    assert check_yaml(CANTILEVER).status == "pass"


def test_the_resultant_at_the_free_end_is_named_first(check_yaml):
    eq = check_yaml(CANTILEVER.replace(MOMENT, "  - MA = w*L^2 + P*L")).equations[2]
    assert eq.verdict == "wrong"
    kinds = [d.kind for d in eq.diagnosis]
    assert kinds[:2] == ["resultant_point", "moment_arm"], kinds
    assert "not at B" in eq.diagnosis[0].message
    assert "its moment about A" in eq.diagnosis[1].hint  # the moment point, not B
    assert "about B" not in eq.diagnosis[1].hint


def test_a_point_force_taken_at_another_point_is_still_a_lever_arm(check_yaml):
    """The tip load taken at A (no moment): no distributed load is involved, so the lever
    arm reading stands first."""
    eq = check_yaml(CANTILEVER.replace(MOMENT, "  - MA = w*L^2/2")).equations[2]
    assert eq.verdict == "wrong"
    assert eq.diagnosis[0].kind in ("moment_arm", "missing_force"), eq.diagnosis
    assert all(d.kind != "resultant_point" for d in eq.diagnosis)
