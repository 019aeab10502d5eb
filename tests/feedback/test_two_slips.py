"""Two slips in one equation (issue 15, finding 6): both named, each with its own term in
the student's equation, and the expected equation repaired from both."""

from __future__ import annotations

import pytest

from fbdcheck.check import check_file
from tests.support import problem_text

DISK = problem_text("rolling-disk-icr")
FORCE, MOMENT = "m*x'' = m*g*sin(beta) - F", "3/2*m*R^2*theta'' = m*g*R*sin(beta)"


def judged(tmp_path, old: str, new: str):
    text = DISK.replace(f"  - {old}\n", f"  - {new}\n")
    assert text != DISK
    path = tmp_path / "disk.yaml"
    path.write_text(text)
    (found,) = [e for e in check_file(path).equations if e.text == new]
    return found


def again(tmp_path, equation: str) -> str:
    """The verdict on ``equation`` in place of the force equation (it parses back)."""
    return judged(tmp_path, FORCE, equation).verdict


@pytest.mark.parametrize(
    ("old", "new", "kinds", "terms", "expected"),
    [
        (  # I_C about the contact point, and the weight's moment with the wrong sign
            MOMENT,
            "1/2*m*R^2*theta'' = -m*g*R*sin(beta)",
            ["sign", "parallel_axis"],
            ["R*g*m*sin(beta)", "R^2*m*theta''"],
            "3*R^2*m*theta''/2 = R*g*m*sin(beta)",
        ),
        (  # sin for cos in the weight, and friction's sign
            FORCE,
            "m*x'' = m*g*cos(beta) + F",
            ["component", "sign"],
            ["g*m*sin(beta)", "-F"],
            "m*x'' = -F + g*m*sin(beta)",
        ),
        (  # the same, scaled and with the sides swapped: terms in the student's scale
            FORCE,
            "-2*m*g*cos(beta) - 2*F = -2*m*x''",
            ["component", "sign"],
            ["-2*g*m*sin(beta)", "2*F"],
            "2*F - 2*g*m*sin(beta) = -2*m*x''",
        ),
    ],
)
def test_two_slips_are_both_named(tmp_path, old, new, kinds, terms, expected):
    wrong = judged(tmp_path, old, new)
    assert wrong.verdict == "wrong"
    slips = [d for d in wrong.diagnosis if d.kind not in ("reference", "dimension")]
    assert [d.kind for d in slips[:2]] == kinds, wrong.message
    assert [d.term for d in slips[:2]] == terms
    assert wrong.message.count("; and ") == 1
    assert wrong.aim is not None and wrong.aim.expected == expected
    assert again(tmp_path, expected) in ("matches", "combination")


def test_one_slip_is_not_reported_as_two(tmp_path):
    wrong = judged(tmp_path, FORCE, "m*x'' = m*g*sin(beta) + F")
    assert [d.kind for d in wrong.diagnosis] == ["sign", "reference"]
    assert "; and " not in wrong.message


def test_three_slips_are_not_explained_by_two(tmp_path):
    """A pair must *be* the equation: three slips get no pair (the reference is shown)."""
    wrong = judged(tmp_path, FORCE, "m*x'' = m*cos(beta) + 2*F")
    assert wrong.verdict == "wrong"
    assert "; and " not in wrong.message


def test_a_right_equation_gets_no_pair(tmp_path):
    right = judged(tmp_path, FORCE, "m*R*theta'' = m*g*sin(beta) - F")
    assert right.verdict in ("matches", "combination") and right.diagnosis == []
