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


COUNTER_CLOCKWISE = [  # phi measured counter-clockwise: phi = -theta, and x = -R*phi rolls
    ("coordinates: {x: m, theta: rad}", "coordinates: {xc: m, phi: rad}"),
    ("  C: [x, R]", "  C: [xc, R]"),
    ("  P: [x, 0]", "  P: [xc, 0]"),
    ("angle: -theta}", "angle: phi}"),
    ("  - x = R*theta", "  - xc = -R*phi"),
    ("  - m*x'' = m*g*sin(beta) - F", "  - m*xc'' = m*g*sin(beta) - F"),
    ("3/2*m*R^2*theta'' = m*g*R*sin(beta)", "3/2*m*R^2*phi'' = -m*g*R*sin(beta)"),
    ("  x'': 2/3*g*sin(beta)", "  xc'': 2/3*g*sin(beta)"),
]


def test_an_angle_measured_the_other_way_is_the_keys_negated(tmp_path):
    """The reviewer's case: phi counter-clockwise (phi = -theta) was paired with theta
    itself, its right moment equation called wrong ("weight has the wrong sign") and its
    wrong one accepted. Now phi = -theta, and each is judged as it is."""
    result = checked_against_key(tmp_path, KEY, COUNTER_CLOCKWISE)
    assert result.key.unknowns["phi"] == "-theta" and result.key.unknowns["xc"] == "x"
    assert [e.verdict for e in result.equations] == ["matches"] * 3
    assert result.status == "pass"
    flipped = [
        *COUNTER_CLOCKWISE[:-2],
        ("3/2*m*R^2*theta'' = m*g*R*sin(beta)", "3/2*m*R^2*phi'' = m*g*R*sin(beta)"),
        COUNTER_CLOCKWISE[-1],
    ]
    wrong = checked_against_key(tmp_path, KEY, flipped)
    assert [e.verdict for e in wrong.equations] == ["matches", "matches", "wrong"]


def test_a_pairing_that_breaks_a_constraint_or_an_angle_is_no_renaming(tmp_path):
    """phi counter-clockwise but rolling as if clockwise (xc = R*phi): no pairing keeps
    the points, the angle and the constraint, so nothing is renamed."""
    edits = [
        e if e[0] != "  - x = R*theta" else ("  - x = R*theta", "  - xc = R*phi")
        for e in COUNTER_CLOCKWISE
    ]
    result = checked_against_key(tmp_path, KEY, edits)
    assert "phi" not in result.key.unknowns and "xc" not in result.key.unknowns


def test_a_relative_angle_is_not_renamed_as_an_absolute_one(tmp_path):
    """The reviewer's double pendulum in a and b = θ2 − θ1: b was taken for θ2 (rod 2's
    points then "at the wrong point", its right moment equation rejected)."""
    double = PROBLEMS / "double-pendulum-rods.yaml"
    edits = [
        ("coordinates: {theta1: rad, theta2: rad}", "coordinates: {a: rad, b: rad}"),
        ("  C1: [L/2*sin(theta1), -L/2*cos(theta1)]", "  C1: [L/2*sin(a), -L/2*cos(a)]"),
        ("  J:  [L*sin(theta1), -L*cos(theta1)]", "  J:  [L*sin(a), -L*cos(a)]"),
        (
            "  C2: [L*sin(theta1) + L/2*sin(theta2), -L*cos(theta1) - L/2*cos(theta2)]",
            "  C2: [L*sin(a) + L/2*sin(a + b), -L*cos(a) - L/2*cos(a + b)]",
        ),
        ("angle: theta1}", "angle: a}"),
        ("angle: theta2}", "angle: a + b}"),
    ]
    text = double.read_text()
    equations = text.index("equations:")
    kept = text[:equations] + "equations:\n  - Ox - X = m*L/2*(cos(a)*a'' - sin(a)*a'^2)\n"
    kept += "lint: {disable: [no-answers]}\n"
    for old, new in edits:
        assert old in kept, old
        kept = kept.replace(old, new)
    path = tmp_path / "relative.yaml"
    path.write_text(kept)
    from fbdcheck.check import check_file
    from fbdcheck.derivation import load_key

    result = check_file(path, key=load_key(double))
    assert "b" not in result.key.unknowns and "a" not in result.key.unknowns
    assert result.equations[0].verdict == "matches"
