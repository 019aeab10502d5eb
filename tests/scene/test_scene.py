import pytest

from fbdcheck.load import InputInvalid, parse_yaml
from fbdcheck.mechanics import build_model
from fbdcheck.scene import build_scene

GOOD = """\
given: {m: kg, g: m/s^2}
coordinates: {x: m, y: m}
points:
  C: [x, y]
  P: [x, 0]
bodies:
  b: {mass: m, center: C}
forces:
  w: {body: b, at: C, vector: [0, -m*g]}
"""


def errors(text: str) -> list[str]:
    with pytest.raises(InputInvalid) as info:
        build_model(build_scene(parse_yaml(text)))
    return [f"{e.line}:{e.column}: {e.message}" for e in info.value.errors]


def test_good_scene_builds():
    scene = build_scene(parse_yaml(GOOD))
    assert list(scene.bodies) == ["b"] and scene.bodies["b"].is_particle
    assert scene.forces[0].at.text == "C"


def test_misspelt_point_gets_did_you_mean():
    text = GOOD.replace("at: C", "at: Pp")
    (msg,) = errors(text)
    column = text.splitlines()[8].index("Pp") + 1
    assert msg.startswith(f"9:{column}:") and "did you mean 'P'" in msg


def test_every_problem_is_reported_at_once():
    text = (
        GOOD.replace("at: C", "at: Pp")
        .replace("center: C", "centre: C")
        .replace("[0, -m*g]", "[0, -m*g, 0]")
    )
    msgs = errors(text)
    assert any("did you mean 'P'" in m for m in msgs)
    assert any("unknown key 'centre'" in m and "did you mean 'center'" in m for m in msgs)
    assert not any("has no center" in m for m in msgs)  # the slip once: centre read as center
    assert any("3 components" in m for m in msgs)


def test_norway_problem_words_stay_text():
    msgs = errors(GOOD.replace("w: {body: b,", "w: {on: b,"))
    assert any("unknown key 'on'" in m and "did you mean 'body'" in m for m in msgs)
    assert not any("needs body: B" in m for m in msgs)  # on: read as body:, reported once
    msgs = errors(GOOD.replace("body: b,", "body: no,"))
    assert any("'no' is not a declared body" in m and "boolean" in m for m in msgs)


def test_undeclared_symbol_in_expression_is_located():
    text = GOOD.replace("[0, -m*g]", "[0, -m*gg]")
    (msg,) = errors(text)
    column = text.splitlines()[8].index("gg") + 1
    assert (
        msg.startswith(f"9:{column}:")
        and "undeclared name 'gg'" in msg
        and "did you mean 'g'" in msg
    )


def test_bodies_and_moments_are_validated():
    assert any("no bodies" in m for m in errors("given: {m: kg}\n"))
    msgs = errors(GOOD + "moments: {b: C}\n")
    assert any("is a particle" in m for m in msgs)
    rigid = GOOD.replace("{mass: m, center: C}", "{mass: m, center: C, inertia: m}")
    assert any("needs angle" in m for m in errors(rigid))


def test_names_declared_twice_or_reserved():
    assert any("declared twice" in m for m in errors(GOOD.replace("{x: m, y: m}", "{x: m, m: m}")))
    assert any("reserved" in m for m in errors(GOOD.replace("g: m/s^2", "sin: m/s^2")))


def test_constraints_must_relate_coordinates():
    assert any("relate coordinates" in m for m in errors(GOOD + "constraints: [m = g]\n"))
    assert any("position or velocity" in m for m in errors(GOOD + "constraints: [\"x'' = 0\"]\n"))


def test_dimension_is_two_or_three_and_vectors_follow_it():
    assert any("must be 2 or 3" in m for m in errors("dimension: 4\n" + GOOD))
    assert any("a 3D vector has 3" in m for m in errors("dimension: 3\n" + GOOD))
    assert build_scene(parse_yaml(GOOD)).dimension == 2
    spatial = GOOD.replace("C: [x, y]", "C: [x, y, 0]").replace("P: [x, 0]", "P: [x, 0, 0]")
    spatial = spatial.replace("[0, -m*g]", "[0, -m*g, 0]")
    assert build_scene(parse_yaml(spatial)).dimension == 3  # inferred from the points


def test_a_value_in_given_says_how_to_write_it():
    """Issue 19: `g: 9.81` gave `unknown unit '9.81'`."""
    with pytest.raises(InputInvalid) as caught:
        build_scene(
            parse_yaml(
                "given: {g: 9.81, m: kg}\npoints: {C: [0, 0]}\n"
                "bodies: {b: {mass: m, center: C}}\ncoordinates: {x: m}\n"
            )
        )
    (error,) = caught.value.errors
    assert (error.line, error.column) == (1, 12)
    assert "g: {unit: m/s^2, value: 9.81}" in error.message
    build_scene(
        parse_yaml(
            "given: {k: 1, m: kg}\npoints: {C: [0, 0]}\n"
            "bodies: {b: {mass: m, center: C}}\ncoordinates: {x: m}\n"
        )
    )


def test_a_body_with_an_error_is_reported_once_not_at_every_force_that_names_it():
    """Issue 19: a body missing mass: was then 'not a declared body' at each force."""
    text = (
        "coordinates: {x: m}\ngiven: {m: kg}\npoints: {C: [x, 0]}\nbodies:\n  b: {center: C}\n"
        "forces:\n  f: {body: b, vector: [1, 0]}\n  g: {body: b, vector: [0, 1]}\n"
        "moments: {b: C}\n"
    )
    with pytest.raises(InputInvalid) as caught:
        build_scene(parse_yaml(text))
    ((line, message),) = [(e.line, e.message) for e in caught.value.errors]
    assert line == 5 and message.startswith("body 'b' has no mass: write b: {mass: m, center: C")
    with pytest.raises(InputInvalid) as other:
        build_scene(parse_yaml(text.replace("{body: b,", "{body: c,", 1)))
    assert any("'c' is not a declared body" in e.message for e in other.value.errors)


def test_an_equation_read_as_a_list_in_the_list_says_why_and_what_to_write():
    """A student trial: ``- - w0*L = P`` (a minus and a space after the dash) is a list in
    the list for YAML; the message said only "must be a single value, not a sequence"."""
    text = GOOD + "equations:\n  - - m*x'' = 0\n"
    (message,) = errors(text)
    assert message.startswith("11:5: an equation must be a single value")
    assert "not a list: YAML reads a minus and a space after the dash" in message
    assert "(- -a*b = c)" in message and '(- "- a*b = c")' in message
