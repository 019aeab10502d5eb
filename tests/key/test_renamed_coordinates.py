"""A student's coordinates named otherwise than the key's (``xc, phi`` for ``x, theta``):
paired with the key's by where they put the points, so the diagram, the equations and the
answers are judged in the key's terms. An instructor's trial: renaming the coordinates
alone scored 5 of 14 (every point "at the wrong point", each equation out of the key's
reach, the answer x'' 0 points) while every line of the report showed ✓."""

from __future__ import annotations

import pytest

from tests.support import PROBLEMS, checked_against_key

KEY = PROBLEMS / "rolling-disk-icr.yaml"
RENAMED = [
    ("coordinates: {x: m, theta: rad}", "coordinates: {xc: m, phi: rad}"),
    ("  C: [x, R]", "  C: [xc, R]"),
    ("  P: [x, 0]", "  P: [xc, 0]"),
    ("angle: -theta}", "angle: -phi}"),
    ("  - x = R*theta", "  - xc = R*phi"),
    ("  - m*x'' = m*g*sin(beta) - F", "  - m*xc'' = m*g*sin(beta) - F"),
    ("3/2*m*R^2*theta''", "3/2*m*R^2*phi''"),
    ("  x'': 2/3*g*sin(beta)", "  xc'': 2/3*g*sin(beta)"),
]


def renamed(tmp_path, more=()):
    return checked_against_key(tmp_path, KEY, [*RENAMED, *more])


def test_renamed_coordinates_are_the_keys_and_everything_is_judged_by_it(tmp_path):
    result = renamed(tmp_path)
    assert result.key.diagram == []
    assert result.key.unknowns == {"xc": "x", "phi": "theta", "N": "N", "F": "F"}
    assert [e.verdict for e in result.equations] == ["matches"] * 3
    assert all("not judged against the key" not in e.message for e in result.equations)
    assert [a.verdict for a in result.answers] == ["correct", "correct"]
    assert result.status == "pass"


@pytest.mark.parametrize(
    ("edit", "finding"),
    [
        (("normal:   {body: disk, at: P", "normal:   {body: disk, at: C"), "wrong_point"),
        (("  friction: {body: disk, at: P, vector: [-F, 0]}\n", ""), "missing_force"),
    ],
)
def test_a_wrong_diagram_in_renamed_coordinates_is_still_found(tmp_path, edit, finding):
    text = KEY.read_text()
    assert edit[0] in text
    result = renamed(tmp_path, [edit])
    assert any(d.kind.startswith(finding) for d in result.key.diagram), result.key.diagram


def test_a_wrong_equation_in_renamed_coordinates_is_wrong_against_the_key(tmp_path):
    result = renamed(tmp_path, [("  - N = m*g*cos(beta)", "  - N = m*g*sin(beta)")])
    verdicts = [e.verdict for e in result.equations]
    assert verdicts == ["matches", "wrong", "matches"]
    assert result.status == "fail"


def test_a_coordinate_that_is_not_the_keys_is_not_renamed_onto_it(tmp_path):
    """x measured up the slope (C at [-s, R]) is not the key's x: no pairing places the
    points, so the diagram says where they differ instead of renaming s to x."""
    result = renamed(
        tmp_path,
        [("  C: [xc, R]", "  C: [-xc, R]"), ("  P: [xc, 0]", "  P: [-xc, 0]")],
    )
    assert "xc" not in result.key.unknowns
    messages = [d.message for d in result.key.diagram]
    assert (
        "weight on disk acts at the wrong point: it is applied at C = [x, R] in the key, "
        "at C = [-xc, R] in your diagram" in messages
    ), messages
