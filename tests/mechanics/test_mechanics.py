"""The reference derivation, checked against hand derivations and a Lagrangian one."""

import pytest
import sympy

from fbdcheck.expressions import coordinate_symbol
from fbdcheck.load import Scalar, read_problem_file
from fbdcheck.mechanics import build_model, derive
from fbdcheck.mechanics.model import Parsed
from fbdcheck.mechanics.newton_euler import body_kinematics, instantaneous_center
from fbdcheck.scene import build_scene
from fbdcheck.verdicts import Judge
from tests.support import PROBLEMS

# Each shipped problem's equations are derived by hand; each must match one
# reference equation, in this order.
HAND_DERIVED = {
    "rolling-disk-icr": ["disk: forces along x", "disk: forces along y", "disk: moments about ICR"],
    "rolling-disk-center": [
        "disk: forces along x",
        "disk: forces along y",
        "disk: moments about C",
        "constraints",
    ],
    "rolling-hoop-contact": [
        "hoop: forces along x",
        "hoop: forces along y",
        "hoop: moments about P",
    ],
    "block-rough-incline": ["block: forces along x", "block: forces along y"],
    "dumbbell": [
        "dumbbell: forces along x",
        "dumbbell: forces along y",
        "dumbbell: moments about C",
    ],
    "rod-pinned": ["rod: forces along x", "rod: forces along y", "rod: moments about O"],
    "rod-released-horizontal": [
        "rod: forces along x",
        "rod: forces along y",
        "rod: moments about O",
    ],
    "ladder-icr": ["ladder: forces along x", "ladder: forces along y", "ladder: moments about ICR"],
    # along and across the chimney: each a combination of the x and y force equations
    "falling-chimney": ["chimney: moments about O", "combination", "combination", "energy"],
    "yo-yo": ["yoyo: forces along y", "yoyo: moments about C"],
    "driven-wheel": ["wheel: forces along x", "wheel: forces along y", "wheel: moments about C"],
    "atwood-massive-pulley": [
        "block1: forces along y",
        "block2: forces along y",
        "pulley: moments about O",
        "pulley: forces along x",
        "pulley: forces along y",
    ],
    "double-pendulum-rods": [
        "rod1: forces along x",
        "rod1: forces along y",
        "rod1: moments about O",
        "rod2: forces along x",
        "rod2: forces along y",
        "rod2: moments about J",
    ],
    "disk-on-moving-plank": [
        "disk: forces along x",
        "disk: forces along y",
        "disk: moments about C",
        "plank: forces along x",
        "plank: forces along y",
    ],
    "spring-mass-incline-damped": ["block: forces along x", "block: forces along y"],
    "cart-pendulum": [
        "cart: forces along x",
        "cart: forces along y",
        "rod: forces along x",
        "rod: forces along y",
        "rod: moments about C",
    ],
    "rolling-cylinder-energy": ["energy", "cylinder: forces along y", "cylinder: forces along x"],
    "torque-free-axisymmetric": [
        f"body: moments about C, along the body's {a} axis" for a in "xyz"
    ],
    "spinning-top": [
        *(f"top: moments about O, along the body's {a} axis" for a in "xyz"),
        "top: forces along x",
        "top: forces along y",
        "top: forces along z",
    ],
    "bead-rotating-hoop": ["combination"] * 3,  # components along the turning hoop's axes
    "spinning-top-steady-precession": [
        "combination",  # about the line of nodes
        *(f"top: moments about O, along the body's {a} axis" for a in "xyz"),
        "top: forces along x",
        "top: forces along y",
        "top: forces along z",
    ],
    "coin-rolling-3d": [
        "coin: forces along x",
        "coin: forces along y",
        "coin: forces along z",
        "combination",  # lean-frame components: the coin's x and z axes spin with it
        "coin: moments about C, along the body's y axis",
        "combination",
    ],
    "disk-rolling-with-slip": [
        "disk: forces along x",
        "disk: forces along y",
        "disk: moments about C",
    ],
    "unbalanced-wheel": [
        "wheel: forces along x",
        "wheel: forces along y",
        "wheel: moments about P",
    ],
    # statics (issue 17), derived by hand in the problem files' comments
    "beam-linear-load": ["beam: forces along x", "beam: forces along y", "beam: moments about A"],
    "crate-tipping": ["crate: forces along x", "crate: forces along y", "crate: moments about K"],
    "crate-tip-or-slip": [  # the floor's point of application unknown (verdicts.locations)
        "crate: forces along x",
        "crate: forces along y",
        "crate: moments about C",
    ],
    "ladder-impending-slip": [
        "ladder: forces along x",
        "ladder: forces along y",
        "ladder: moments about A",
    ],
    "a-frame": [
        *(f"left: {part}" for part in ("forces along x", "forces along y", "moments about A")),
        *(f"right: {part}" for part in ("forces along x", "forces along y", "moments about C")),
    ],
    "truss-joints": [f"{j}: forces along {a}" for j in "ABCD" for a in "xy"],
    "truss-section": [
        *["combination"] * 5,  # the whole truss, then the section: sums of joints
        "A: forces along y",  # the section's moments about B: -4 × joint A's y equation
        "A: forces along x",
        "C: forces along y",
    ],
    # linearize: (issue 17), each equation to first order about the equilibrium
    "compound-pendulum-linearized": [
        "rod: moments about O",
        "rod: forces along x",
        "rod: forces along y",
    ],
    "spring-mass-damper": ["block: forces along x", "block: forces along y"],
    "two-dof-oscillator": ["block1: forces along x", "block2: forces along x"],
    # impact: (issue 17), impulse and momentum
    "rod-struck-at-end": [
        "rod: impulse and momentum along x",
        "rod: impulse and momentum along y",
        "rod: angular impulse and momentum about C",
    ],
    "ball-hits-step": [
        "ball: angular impulse and momentum about K",
        "ball: impulse and momentum along x",
        "ball: impulse and momentum along y",
    ],
    "ballistic-pendulum": [
        "combination",  # the system's angular momentum about O
        "bullet: impulse and momentum along x",
        "bullet: impulse and momentum along y",
        "rod: impulse and momentum along x",
        "rod: impulse and momentum along y",
    ],
    "two-disks-colliding": [
        "combination",  # the system's momentum
        "restitution at P",
        "disk2: impulse and momentum along x",
    ],
    "boom-3d": [
        *(f"boom: forces along {a}" for a in "xyz"),
        "boom: moments about O, along the body's y axis",
        "boom: moments about O, along the body's z axis",
    ],
}

DOF = {  # coordinates, constraints, dof, unknowns
    "rolling-disk-icr": (2, 1, 1, 4),
    "block-rough-incline": (1, 0, 1, 2),
    "dumbbell": (3, 0, 3, 3),
    "rod-pinned": (1, 0, 1, 3),
    "falling-chimney": (1, 0, 1, 3),
    # multi-body, hand-counted: coordinates, independent constraints, DOF, q'' + forces
    "atwood-massive-pulley": (3, 2, 1, 7),
    "double-pendulum-rods": (2, 0, 2, 6),
    "disk-on-moving-plank": (3, 1, 2, 6),
    "spring-mass-incline-damped": (1, 0, 1, 2),
    "cart-pendulum": (2, 0, 2, 5),
    "rolling-cylinder-energy": (2, 1, 1, 4),
    "coin-rolling-3d": (5, 2, 3, 8),  # two non-holonomic rolling constraints
    "yo-yo": (2, 1, 1, 3),
    "disk-rolling-with-slip": (2, 0, 2, 3),
}


def mechanics(name):
    return derive(build_model(build_scene(read_problem_file(PROBLEMS / f"{name}.yaml"))))


def test_every_problem_has_a_hand_derivation():
    assert sorted(HAND_DERIVED) == sorted(p.stem for p in PROBLEMS.glob("*.yaml"))


@pytest.mark.parametrize("name", sorted(HAND_DERIVED))
def test_hand_derived_equations_match_the_reference(name):
    mech = mechanics(name)
    judge = Judge(mech)
    labels = judge.labels
    for parsed, expected in zip(mech.model.equations, HAND_DERIVED[name], strict=True):
        v = judge.equation(1, parsed)
        if expected == "energy":  # a first integral: right through its time derivative
            assert (v.verdict, v.first_integral) == ("combination", True), parsed.text
            continue
        if expected == "combination":
            assert v.verdict == "combination", (parsed.text, v.verdict)
            continue
        assert v.verdict == "matches", (parsed.text, v.verdict)
        got = "constraints" if v.kinematic else labels[v.proportional_to]
        assert got == expected


@pytest.mark.parametrize(("name", "counts"), sorted(DOF.items()))
def test_degrees_of_freedom(name, counts):
    d = mechanics(name).dof
    assert (d.coordinates, d.constraints, d.dof, len(d.unknowns)) == counts
    assert d.squares_away


def test_constraint_elimination_reaches_acceleration_level():
    red = mechanics("rolling-disk-icr").reduction
    R, theta = sympy.Symbol("R", positive=True), coordinate_symbol("theta")
    assert red.substitutions[coordinate_symbol("x")] == R * theta
    assert red.substitutions[coordinate_symbol("x", 2)] == R * coordinate_symbol("theta", 2)


def test_velocity_constraint_keeps_the_position_free():
    red = mechanics("yo-yo").reduction
    assert coordinate_symbol("y") not in red.substitutions
    assert red.free_positions == ["y", "theta"]
    assert [str(a) for a in red.free_accelerations] == ["theta''"]


@pytest.mark.parametrize(
    ("name", "body", "point"),
    [
        ("rolling-disk-icr", "disk", "P"),
        ("unbalanced-wheel", "wheel", "P"),
        ("yo-yo", "yoyo", "P"),
        ("rod-pinned", "rod", "O"),
    ],
)
def test_icr_is_the_point_at_rest(name, body, point):
    mech = mechanics(name)
    icr = instantaneous_center(body_kinematics(mech.model, mech.reduction, body))
    expected = [mech.reduction.reduce(c) for c in mech.model.points[point]]
    assert [sympy.simplify(a - b) for a, b in zip(icr, expected, strict=True)] == [0, 0]


def test_ladder_icr_is_where_the_normals_meet():
    mech = mechanics("ladder-icr")
    icr = instantaneous_center(body_kinematics(mech.model, mech.reduction, "ladder"))
    L, theta = sympy.Symbol("L", positive=True), coordinate_symbol("theta")
    assert sympy.simplify(icr[0] - L * sympy.cos(theta)) == 0
    assert sympy.simplify(icr[1] - L * sympy.sin(theta)) == 0


def test_translating_body_has_no_icr():
    mech = mechanics("block-rough-incline")
    assert mech.model.bodies["block"].angle is None


# ---- a second, independent derivation: Lagrange's equations from T and virtual work ----


def material_velocity(mech, body, point):
    """Velocity of the body's material point at ``point``: v_C + ω × (r_P − r_C)."""
    model, red = mech.model, mech.reduction
    b = model.bodies[body]
    c = [red.reduce(e) for e in model.points[b.center]]
    p = [red.reduce(e) for e in model.points[point]]
    v = [red.derivative(e) for e in c]
    if b.angle is None:
        return v
    w = red.derivative(b.angle)
    return [v[0] - w * (p[1] - c[1]), v[1] + w * (p[0] - c[0])]


def lagrange_equations(mech):
    """d/dt ∂T/∂q' − ∂T/∂q = Q_q for each free coordinate, from energy, not momentum."""
    model, red = mech.model, mech.reduction
    t_total = sympy.Integer(0)
    for body in model.bodies.values():
        v = [red.derivative(c) for c in model.points[body.center]]
        t_total += body.mass * (v[0] ** 2 + v[1] ** 2) / 2
        if body.inertia is not None:
            t_total += body.inertia * red.derivative(body.angle) ** 2 / 2
    equations = []
    for q in red.free_positions:
        rate = coordinate_symbol(q, 1)
        if rate in red.substitutions:
            continue
        generalized = sympy.Integer(0)
        for f in model.forces:
            v = material_velocity(mech, f.body, f.at)
            generalized += f.vector[0] * sympy.diff(v[0], rate) + f.vector[1] * sympy.diff(
                v[1], rate
            )
        for c in model.couples:
            generalized += c.moment * sympy.diff(red.derivative(model.bodies[c.body].angle), rate)
        momentum = sympy.diff(t_total, rate)
        equations.append(
            red.derivative(momentum) - sympy.diff(t_total, coordinate_symbol(q)) - generalized
        )
    return equations


LAGRANGIAN = [
    "driven-wheel",
    "atwood-massive-pulley",
    "double-pendulum-rods",
    "spring-mass-incline-damped",
    "cart-pendulum",
    "rolling-cylinder-energy",
    "rolling-disk-icr",
    "rolling-disk-center",
    "rod-pinned",
    "ladder-icr",
    "unbalanced-wheel",
    "dumbbell",
    "block-rough-incline",
    "disk-rolling-with-slip",
]


def as_parsed(expr):
    return Parsed(Scalar(1, 1, text=str(expr)), expr, sympy.Integer(0))


@pytest.mark.parametrize("name", LAGRANGIAN)
def test_lagrange_equations_lie_in_the_newton_euler_span(name):
    mech = mechanics(name)
    judge = Judge(mech)
    equations = lagrange_equations(mech)
    assert equations
    for e in equations:
        assert judge.equation(1, as_parsed(e)).correct


@pytest.mark.parametrize("name", LAGRANGIAN)
def test_a_perturbed_lagrange_equation_is_wrong(name):
    mech = mechanics(name)
    judge = Judge(mech)
    g = sympy.Symbol("m", positive=True)
    for e in lagrange_equations(mech):
        accel = [a for a in mech.reduction.free_accelerations if a in e.free_symbols]
        wrong = e + g * (accel[0] if accel else 1) / 7
        assert judge.equation(1, as_parsed(wrong)).verdict == "wrong"
