"""The centripetal part of one rate of two left out of a body's equations: a spherical
pendulum's radial equation without the azimuth's part (tests/feedback/problems/
conical-swing.yaml). It was read as "right only near chi = 0", and an answer that lacked it
listed the same misreading once per equation."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

from fbdcheck.check import check_file
from fbdcheck.load import read_problem_file
from fbdcheck.mechanics import build_model, derive
from fbdcheck.mechanics.mistakes import body_wide
from fbdcheck.mechanics.symbols import coordinate_symbol
from fbdcheck.report.text import render_text
from fbdcheck.scene import build_scene

SWING = Path(__file__).parent / "problems" / "conical-swing.yaml"
RADIAL = "S - M*g*cos(psi) = M*R*(psi'^2 + sin(psi)^2*chi'^2)"
TENSION = "S: M*g*cos(psi) + M*R*(psi'^2 + sin(psi)^2*chi'^2)"


@pytest.fixture
def swing(tmp_path):
    def run(*changes: str):
        text = SWING.read_text()
        for old, new in zip(changes[::2], changes[1::2], strict=True):
            assert old in text
            text = text.replace(old, new)
        path = tmp_path / "swing.yaml"
        path.write_text(text)
        return check_file(path)

    return run


def test_the_radial_equation_without_the_azimuths_part_is_named_so(swing):
    result = swing(RADIAL, "S - M*g*cos(psi) = M*R*psi'^2")
    first = result.equations[0]
    assert first.verdict == "wrong"
    assert first.diagnosis[0].kind == "missing_centripetal"
    assert "the centripetal part of the acceleration, in chi'^2, is missing" in first.message
    assert "right only near" not in first.message  # the small angle is another reading only
    expected = [d.message for d in first.diagnosis if d.kind == "reference"]
    assert expected and "chi'^2*sin(psi)^2" in expected[0]  # the student's equation repaired
    assert [e.verdict for e in result.equations[1:]] == ["combination", "combination"]
    stream = io.StringIO()
    render_text([result], stream, width=200)
    text = stream.getvalue()
    assert "or perhaps: the equation is right only near chi = 0" in text
    assert "also:" not in text


@pytest.mark.parametrize(
    "wrong",
    [
        "S - M*g*cos(psi) = M*R*sin(psi)^2*chi'^2",  # the other rate's part left out
        "S - M*g*cos(psi) = 0",  # both
    ],
)
def test_leaving_out_another_part_is_not_said_to_be_the_azimuths(swing, wrong):
    first = swing(RADIAL, wrong).equations[0]
    assert first.verdict == "wrong"
    assert "in chi'^2" not in first.message


def test_the_radial_equation_with_both_parts_stays_correct(swing):
    result = swing(
        "psi'^2 + sin(psi)^2*chi'^2)\n  - M*R*(psi''", "sin(psi)^2*chi'^2 + psi'^2)\n  - M*R*(psi''"
    )
    assert [e.verdict for e in result.equations] == ["combination"] * 3
    assert result.status == "pass"


def test_an_answer_without_the_azimuths_part_lists_each_reading_once(swing):
    # the radial equation without it too: an answer's slip is looked for where the student's
    # own equations went wrong
    result = swing(TENSION, "S: M*g*cos(psi) + M*R*psi'^2", RADIAL, "S - M*g*cos(psi) = M*R*psi'^2")
    (answer,) = result.answers
    assert answer.verdict == "wrong"
    messages = [d.message for d in answer.diagnosis]
    assert len(messages) == len(set(messages)) >= 1
    centripetal = [m for m in messages if "in chi'^2" in m]
    assert len(centripetal) == 1
    # solved from all the equations: no one equation's term is named as the missing part
    assert "is missing from the equations of rider (a point" in centripetal[0]


def test_a_body_with_two_rates_gets_the_centripetal_part_of_each_alone():
    model = build_model(build_scene(read_problem_file(SWING)))
    mech = derive(model)
    rates = {coordinate_symbol(q, 1) for q in model.coordinates}
    found = [
        m
        for row in range(len(mech.reference))
        for m in body_wide(model, mech.reference, row, rates)
    ]
    details = {m.detail for m in found if m.kind == "missing_centripetal"}
    assert details == {"", "chi'", "psi'"}
    for m in found:  # each edit of one rate leaves out only that rate's square
        if m.detail and m.correct is not None:
            other = ({"chi'", "psi'"} - {m.detail}).pop()
            assert f"{m.detail}**2" in str(m.correct) and f"{other}**2" not in str(m.correct)
