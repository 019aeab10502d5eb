"""A Greek letter is the name it spells wherever it is written (docs/format.md): a
coordinate named in ``linearize: about:``, a frame in ``in:`` and ``frame:``, a point in
``from:``, ``about:``, ``at:`` and ``moments:`` — a new student's
``linearize: {about: {θ: 0}}`` was "'θ' is not a coordinate"."""

from __future__ import annotations

import pytest

from tests.support import problem_text


@pytest.mark.parametrize(
    ("problem", "edits"),
    [
        ("compound-pendulum-linearized", [("about: {theta: 0}", "about: {θ: 0}")]),
        (
            "spinning-top",
            [
                ("  B: {rotations:", "  Φ: {rotations:"),
                ("in: B,", "in: Φ,"),
                ("frame: B,", "frame: Φ,"),
            ],
        ),
        (
            "spinning-top",
            [
                ("  O: [0, 0, 0]", "  Ω: [0, 0, 0]"),
                ("from: O,", "from: Ω,"),
                ("about: O}", "about: Ω}"),
                ("at: O,", "at: Ω,"),
                ("moments: {top: O}", "moments: {top: Ω}"),
            ],
        ),
    ],
)
def test_a_greek_name_resolves_where_it_is_referred_to(check_yaml, problem, edits):
    text = problem_text(problem)
    for old, new in edits:
        assert old in text, old
        text = text.replace(old, new)
    result = check_yaml(text)
    assert result.errors == [], [e.message for e in result.errors]
    assert result.status == "pass"


def test_a_greek_name_that_is_no_coordinate_is_still_refused(check_yaml):
    text = problem_text("compound-pendulum-linearized").replace(
        "about: {theta: 0}", "about: {φ: 0}"
    )
    result = check_yaml(text)
    assert result.status == "invalid"
    assert any("'φ' is not a coordinate" in e.message for e in result.errors)  # as written
