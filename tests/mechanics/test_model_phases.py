"""The model builder's phases, the vector helpers, the symbol conventions and equation kinds."""

from __future__ import annotations

import json

import pytest
import sympy

from fbdcheck.expressions import Namespace, parse_expression
from fbdcheck.load import InputInvalid, parse_yaml, read_problem_file
from fbdcheck.mechanics import build_model, derive
from fbdcheck.mechanics.model import _ModelBuilder
from fbdcheck.mechanics.newton_euler import EquationKind
from fbdcheck.mechanics.symbols import (
    TIME_SYMBOL,
    Role,
    coordinate_symbol,
    given_symbol,
    symbol,
    unknown_symbol,
)
from fbdcheck.mechanics.vectors import (
    cross,
    cross3,
    dot,
    negated,
    rotation,
    scaled,
    spin,
    squared_length,
    sub,
    unit,
)
from fbdcheck.scene import INERTIAL, build_scene
from tests.support import PROBLEMS, problem_text

PROBLEM_NAMES = sorted(p.stem for p in PROBLEMS.glob("*.yaml"))


def scene_of(name: str):
    return build_scene(read_problem_file(PROBLEMS / f"{name}.yaml"))


def test_each_phase_leaves_the_model_in_its_stated_state():
    builder = _ModelBuilder(scene_of("rolling-disk-icr"))
    builder._check_names()
    builder._initialize_given_values()
    builder._initialize_frames()
    assert list(builder.frames) == [INERTIAL] and builder.frames[INERTIAL] == sympy.eye(2)
    assert builder.points == {} and builder.bodies == {}
    builder._initialize_points()
    x, R = coordinate_symbol("x"), given_symbol("R")
    assert builder.points == {"C": (x, R), "P": (x, 0)}
    builder._initialize_bodies()
    assert list(builder.bodies) == ["disk"] and builder.forces == []
    assert builder.bodies["disk"].inertia == given_symbol("m") * R**2 / 2
    builder._initialize_forces()
    assert [f.name for f in builder.forces] == ["weight", "normal", "friction"]
    builder._initialize_couples()
    builder._initialize_constraints()
    assert [node.text for node, _ in builder.constraints] == ["x = R*theta"]
    assert builder.constraints[0][1] == x - R * coordinate_symbol("theta")
    for phase in (
        builder._initialize_states,
        builder._initialize_tolerance,
        builder._check_centres,
        builder._initialize_speeds,
        builder._initialize_string_lengths,
        builder._initialize_contact_normals,
        builder._raise_errors,
    ):
        phase()
    assert builder.errors == [] and builder.tolerance == sympy.Rational(1, 1000)
    model = builder._model()
    assert [e.text for e in model.equations] == [
        "m*x'' = m*g*sin(beta) - F",
        "N = m*g*cos(beta)",
        "3/2*m*R^2*theta'' = m*g*R*sin(beta)",
    ]


@pytest.mark.parametrize("name", PROBLEM_NAMES)
def test_build_runs_the_phases_in_order(name):
    scene = scene_of(name)
    built = _ModelBuilder(scene).build()
    model = build_model(scene)
    assert built.points == model.points and built.frames == model.frames
    assert [(f.name, f.body, f.at, f.vector, f.kind) for f in built.forces] == [
        (f.name, f.body, f.at, f.vector, f.kind) for f in model.forces
    ]


def test_a_spring_pulls_both_ends_and_gravity_weighs_every_body():
    model = build_model(scene_of("spring-mass-incline-damped"))
    kinds = [f.kind for f in model.forces]
    assert "spring" in kinds and kinds.count("weight") == len(model.bodies)


def test_phase_errors_are_raised_together_in_source_order():
    text = problem_text("rolling-disk-icr").replace("x = R*theta", "x'' = R*theta''")
    text = text.replace("C: [x, R]", "C: [x, R +]")
    with pytest.raises(InputInvalid) as caught:
        build_model(build_scene(parse_yaml(text)))
    lines = [e.line for e in caught.value.errors]
    assert lines == sorted(lines) and len(lines) == 2


def test_a_reserved_name_is_an_error_of_the_first_phase():
    text = problem_text("rolling-disk-icr").replace("{m: kg,", "{m: kg, pi: 1,")
    builder = _ModelBuilder(build_scene(parse_yaml(text)))
    builder._check_names()
    assert [e.message for e in builder.errors] == ["'pi' is reserved (a function, pi or time t)"]
    with pytest.raises(InputInvalid):
        builder.build()


def test_vector_helpers():
    a, b = sympy.symbols("a b")
    u, v = (a, b), (b, 2 * a)
    assert sub(u, v) == (a - b, b - 2 * a) and negated(u) == (-a, -b)
    assert scaled(3, u) == (3 * a, 3 * b) and dot(u, v) == 3 * a * b
    assert squared_length(u) == a**2 + b**2
    assert cross(u, v) == cross3((*u, 0), (*v, 0))[2]
    w = sympy.Symbol("w")
    assert spin(w, u) == cross3((0, 0, w), (*u, 0))[:2]
    assert unit("y") == sympy.Matrix([0, 1, 0])
    turn = rotation((1, 1, 1), sympy.Symbol("q"), 3)
    assert sympy.simplify(turn.T * turn) == sympy.eye(3)
    assert rotation("z", sympy.pi / 2, 2) == sympy.Matrix([[0, -1], [1, 0]])


def test_symbols_are_the_parsers_symbols():
    ns = Namespace(given={"m"}, coordinates={"theta"}, unknowns={"N"})
    assert parse_expression("m", ns) == given_symbol("m") == symbol("m", Role.GIVEN)
    assert given_symbol("m").is_positive and not sympy.Symbol("m").is_positive
    assert parse_expression("N", ns) == unknown_symbol("N") and unknown_symbol("N").is_real
    assert parse_expression("theta''", ns) == coordinate_symbol("theta", 2)
    assert parse_expression("t", ns) == TIME_SYMBOL
    with pytest.raises(ValueError, match="only a coordinate has rates"):
        symbol("m", Role.GIVEN, 1)


def test_model_symbols_follow_the_conventions():
    model = build_model(scene_of("rolling-disk-icr"))
    assert all(s.is_positive for s in model.given.values())
    assert all(s.is_real and s.is_positive is None for s in model.unknowns)


def test_equation_kinds_equal_their_old_strings():
    assert EquationKind.force("x") == "force x" and EquationKind.moment() == "moment"
    assert EquationKind.moment("z") == "moment z"
    assert {"force y": 1}[EquationKind.FORCE_Y] == 1 and f"{EquationKind.MOMENT_X}" == "moment x"
    assert json.dumps([EquationKind.FORCE_Z]) == '["force z"]' and str(EquationKind.MOMENT) == (
        "moment"
    )
    assert EquationKind.FORCE_Y.is_force and EquationKind.FORCE_Y.axis == "y"
    assert EquationKind.MOMENT.is_moment and EquationKind.MOMENT.axis is None
    assert EquationKind.MOMENT_Y.axis_index == 1 and not EquationKind.MOMENT_Y.is_force
    with pytest.raises(ValueError):
        EquationKind("force w")


@pytest.mark.parametrize("name", ["rolling-disk-icr", "spinning-top"])
def test_reference_equations_carry_kinds(name):
    mech = derive(build_model(scene_of(name)))
    for eq in mech.reference:
        assert isinstance(eq.kind, EquationKind)
        assert eq.is_force == eq.kind.startswith("force")
        assert eq.axis == (None if eq.kind == "moment" else eq.kind[-1])
        assert eq.label.startswith(f"{eq.body}: {'forces' if eq.is_force else 'moments'}")
