"""Units and dimensions (issue 5, part 1): the unit grammar, term-by-term checks."""

import pytest

from fbdcheck.mechanics.dimensions import Dimension, UnitError, parse_unit
from tests.support import problem_text


@pytest.mark.parametrize(
    "text,expected",
    [
        ("kg", Dimension(1, 0, 0)),
        ("m/s^2", Dimension(0, 1, -2)),
        ("m/s**2", Dimension(0, 1, -2)),
        ("kg*m^2", Dimension(1, 2, 0)),
        ("N*s/m", Dimension(1, 0, -1)),
        ("N*m", Dimension(1, 2, -2)),
        ("J", Dimension(1, 2, -2)),
        ("rad/s", Dimension(0, 0, -1)),
        ("1", Dimension()),
        ("rad", Dimension()),
        ("kg/(m*s)", Dimension(1, -1, -1)),
        ("s^-1", Dimension(0, 0, -1)),
    ],
)
def test_units_parse_to_dimensions(text, expected):
    assert parse_unit(text) == expected


@pytest.mark.parametrize("text", ["metre", "kg*", "m^x", "(m", "m s", "", "__import__"])
def test_bad_units_are_refused(text):
    with pytest.raises(UnitError):
        parse_unit(text)


def test_dimensions_print_in_si_with_names():
    assert str(Dimension(1, 0, -2)) == "kg/s²"
    assert str(Dimension(1, 2, -2)) == "kg·m²/s² (N·m)"
    assert str(Dimension(1, 1, -2)) == "kg·m/s² (N)"
    assert str(Dimension()) == "dimensionless"


def test_an_unknown_unit_is_a_located_error(check_yaml):
    text = problem_text("rolling-disk-icr").replace("R: m,", "R: metre,")
    result = check_yaml(text)
    assert result.status == "invalid"
    (error,) = result.errors
    assert (error.line, "unknown unit 'metre'") == (4, error.message[:20])


def dimension_messages(result):
    return [d.message for e in result.equations for d in e.diagnosis if d.kind == "dimension"]


def test_the_issue_example_names_both_terms_and_dimensions(variant):
    result = variant(
        "rolling-disk-icr",
        "3/2*m*R^2*theta'' = m*g*R*sin(beta)",
        "m*theta'' = m*g*R*sin(beta)",
    )
    (message,) = dimension_messages(result)
    assert "m*theta'' is kg/s²" in message and "(N·m)" in message


def test_unknown_forces_are_newtons_from_the_force_vectors(variant):
    result = variant("rolling-disk-icr", "N = m*g*cos(beta)", "N = m*cos(beta)")
    (message,) = dimension_messages(result)
    assert message.startswith("dimensions disagree: N is kg·m/s² (N) but m*cos(beta) is kg")


def test_a_function_argument_must_be_dimensionless(variant):
    result = variant("rolling-disk-icr", "N = m*g*cos(beta)", "N = m*g*cos(R)")
    (message,) = dimension_messages(result)
    assert "the argument R of cos(R) is m" in message


def test_a_wrong_but_consistent_equation_has_no_dimension_diagnosis(variant):
    result = variant("rolling-disk-icr", "N = m*g*cos(beta)", "N = m*g*sin(beta)")
    assert dimension_messages(result) == []


def test_inconsistent_scene_units_are_reported(check_yaml):
    text = problem_text("rolling-disk-icr").replace("R: m,", "R: kg,")
    result = check_yaml(text)
    assert any(p.startswith("units: in the constraint 'x = R*theta'") for p in result.problems)
    assert result.status == "fail"


def test_symbols_without_units_are_not_guessed(check_yaml):
    text = problem_text("rolling-disk-icr").replace(
        "given: {m: kg, R: m, g: m/s^2, beta: rad}",
        "given: {m: {value: 3}, R: m, g: m/s^2, beta: rad}",
    )
    text = text.replace("3/2*m*R^2*theta''", "m*theta''")  # wrong, but no units to say so
    result = check_yaml(text)
    assert dimension_messages(result) == []
    assert [e.verdict for e in result.equations].count("wrong") == 1
