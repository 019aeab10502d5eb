"""An angle measured from another line than the key's: φ below the horizontal for the key's θ
from the downward vertical (φ = π/2 − θ), or the polar angle from +x (φ = θ − π/2). A student
trial's correct pendulum so measured had its weight "at the wrong point" and every equation
not judged against the key; a renamed angle is now tried with an offset of ±π/2 or π where
no plain renaming fits, the body's angle then differing from the key's by a constant."""

from __future__ import annotations

import pytest

from fbdcheck.check import check_file
from fbdcheck.derivation import load_key
from tests.support import PROBLEMS

BELOW_HORIZONTAL = """\
given: {m: kg, L: m, g: m/s^2}
coordinates: {phi: rad}
points:
  O: [0, 0]
  C: [L/2*cos(phi), -L/2*sin(phi)]
bodies:
  rod: {mass: m, center: C, inertia: m*L^2/12, angle: -phi}
forces:
  pin: {body: rod, at: O, vector: [Ox, Oy]}
gravity: [0, -g]
unknowns: [Ox, Oy]
moments: {rod: O}
equations:
  - Ox = m*L/2*(-sin(phi)*phi'' - cos(phi)*phi'^2)
  - Oy - m*g = m*L/2*(-cos(phi)*phi'' + sin(phi)*phi'^2)
  - m*g*L/2*cos(phi) = m*L^2/3*phi''
"""
POLAR = """\
given: {m: kg, L: m, g: m/s^2}
coordinates: {phi: rad}
points:
  O: [0, 0]
  C: [L/2*cos(phi), L/2*sin(phi)]
bodies:
  rod: {mass: m, center: C, inertia: m*L^2/12, angle: phi}
forces:
  pin: {body: rod, at: O, vector: [Ox, Oy]}
gravity: [0, -g]
unknowns: [Ox, Oy]
moments: {rod: O}
equations:
  - Ox = m*L/2*(-sin(phi)*phi'' - cos(phi)*phi'^2)
  - Oy - m*g = m*L/2*(cos(phi)*phi'' - sin(phi)*phi'^2)
  - -m*g*L/2*cos(phi) = m*L^2/3*phi''
"""


def against_rod(tmp_path, text: str):
    path = tmp_path / "submission.yaml"
    path.write_text(text)
    return check_file(path, key=load_key(PROBLEMS / "rod-pinned.yaml"))


@pytest.mark.parametrize(
    ("text", "reading"),
    [(BELOW_HORIZONTAL, "-theta + pi/2"), (POLAR, "theta - pi/2")],
    ids=["below-the-horizontal", "polar"],
)
def test_an_angle_from_another_line_is_the_keys_with_an_offset(tmp_path, text, reading):
    result = against_rod(tmp_path, text)
    assert result.key.diagram == [], [d.message for d in result.key.diagram]
    assert result.key.unknowns.get("phi") == reading
    assert [e.verdict for e in result.equations] == ["matches"] * 3
    assert result.status == "pass"


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("C: [L/2*cos(phi), -L/2*sin(phi)]", "C: [L*cos(phi), -L*sin(phi)]"),  # not the centre
        ("angle: -phi", "angle: phi"),  # the body turning the other way
    ],
    ids=["another-point", "the-other-sense"],
)
def test_no_offset_is_taken_that_does_not_fit(tmp_path, old, new):
    """The negatives: a point no offset puts at the key's, and a body whose angle turns
    against the coordinate's reading, are no renaming: compared as written."""
    result = against_rod(tmp_path, BELOW_HORIZONTAL.replace(old, new))
    assert "phi" not in result.key.unknowns
    assert result.status == "fail"
