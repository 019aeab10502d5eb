"""Systems of bodies, internal forces, springs and dampers, energy: right and wrong."""

import pytest

from fbdcheck.load import InputInvalid, parse_yaml
from fbdcheck.mechanics import build_model
from fbdcheck.scene import build_scene
from tests.support import PROBLEMS, problem_text

WRONG_VARIANTS = [
    # a wrong constraint, written by the student as an equation
    ("atwood-massive-pulley", "  - Ox = 0\n", "  - Ox = 0\n  - y2'' = y1''\n", "constraints"),
    # the pulley treated as massless on one side of the moment equation
    ("atwood-massive-pulley", "r*T1 - r*T2 = M*r^2/2*theta''", "r*T1 - r*T2 = 0",
     "pulley: moments about O"),
    # the internal force with the wrong sign on one body
    ("cart-pendulum", "  - M*X'' = -Px", "  - M*X'' = Px", "cart: forces along x"),
    # rod 2 about the moving joint J without m*r_JC x a_J (EQ 8 where it fails)
    ("double-pendulum-rods",
     " + m*L^2/2*(cos(theta2 - theta1)*theta1'' + sin(theta2 - theta1)*theta1'^2)", "",
     "rod2: moments about J"),
    # spring force with the wrong sign; damper left out
    ("spring-mass-incline-damped", "- k*(x - l0) - c*x'", "+ k*(x - l0) - c*x'",
     "block: forces along x"),
    ("spring-mass-incline-damped", "- k*(x - l0) - c*x'", "- k*(x - l0)", "block: forces along x"),
    # the plank's friction reaction forgotten
    ("disk-on-moving-plank", "M*X'' = P - F", "M*X'' = P", "plank: forces along x"),
    # energy: the rotational kinetic energy left out
    ("rolling-cylinder-energy", " + 1/2*(m*R^2/2)*theta'^2", "", "energy"),
]  # fmt: skip


@pytest.mark.parametrize(("problem", "old", "new", "target"), WRONG_VARIANTS)
def test_wrong_variants_are_rejected_and_named(variant, problem, old, new, target):
    result = variant(problem, old, new)
    wrong = [e for e in result.equations if e.verdict == "wrong"]
    assert [e.target for e in wrong] == [target], [(e.text, e.message) for e in result.equations]
    assert result.status == "fail"


def test_internal_force_with_the_same_sign_on_both_bodies(variant):
    result = variant(
        "cart-pendulum",
        "  pin:   {between: [rod, cart], at: P, vector: [Px, Py]}",
        "  pin:   {body: rod, at: P, vector: [Px, Py]}\n"
        "  pin_on_cart: {body: cart, at: P, vector: [Px, Py]}",
    )
    assert result.status == "fail"
    (problem,) = result.problems
    assert "same sign on both bodies" in problem and "third law" in problem


def test_separately_drawn_bodies_that_agree_pass(variant):
    result = variant(
        "cart-pendulum",
        "  pin:   {between: [rod, cart], at: P, vector: [Px, Py]}",
        "  pin:   {body: rod, at: P, vector: [Px, Py]}\n"
        "  pin_on_cart: {body: cart, at: P, vector: [-Px, -Py]}",
    )
    assert result.status == "pass" and result.problems == []


def test_conservative_energy_with_friction_present_is_wrong_and_says_why(variant):
    result = variant(
        "disk-rolling-with-slip",
        "  - N = m*g\n",
        "  - N = m*g\n  - 1/2*m*x'^2 + 1/4*m*R^2*theta'^2 = 0\n",
    )
    e = result.equations[2]
    assert e.verdict == "wrong" and e.target == "energy"
    assert "friction does work" in e.message


def test_energy_constant_is_checked_at_the_initial_state(variant):
    result = variant(
        "rolling-cylinder-energy", "- m*g*sin(beta)*x = 0", "- m*g*sin(beta)*x = m*g*R"
    )
    assert result.equations[0].verdict == "wrong"
    assert "constant is not" in result.equations[0].message
    no_initial = variant("rolling-cylinder-energy", 'initial: {theta: 0, "theta\'": 0}\n', "")
    assert no_initial.equations[0].verdict == "combination"
    assert "not checked" in no_initial.equations[0].message


def test_a_momentum_first_integral_is_correct(check_yaml):
    text = problem_text("cart-pendulum").replace(
        "equations:\n", "equations:\n  - M*X' + m*(X' + L/2*cos(theta)*theta') = 0\n"
    )
    result = check_yaml(text)
    assert result.equations[0].verdict == "combination"
    assert "first integral" in result.equations[0].message


def test_the_energy_equation_counts_toward_sufficiency(variant):
    result = variant("rolling-cylinder-energy", "  - m*x'' = m*g*sin(beta) - F\n", "")
    assert result.undetermined == ["F"]  # x'' is fixed by the energy equation's rate


def scene_errors(text):
    with pytest.raises(InputInvalid) as info:
        build_model(build_scene(parse_yaml(text)))
    return [e.message for e in info.value.errors]


def test_between_and_spring_validation():
    base = problem_text("cart-pendulum")
    assert any("exactly 2 bodies" in m for m in scene_errors(base.replace("[rod, cart]", "[rod]")))
    assert any(
        "same body twice" in m for m in scene_errors(base.replace("[rod, cart]", "[rod, rod]"))
    )
    assert any(
        "needs at:" in m
        for m in scene_errors(base.replace(", at: P, vector: [Px", ", vector: [Px"))
    )
    assert any(
        "not both" in m
        for m in scene_errors(
            base.replace("{between: [rod, cart],", "{body: rod, between: [rod, cart],")
        )
    )
    spring = problem_text("spring-mass-incline-damped")
    assert any(
        "not the distance" in m for m in scene_errors(spring.replace("length: x}", "length: 2*x}"))
    )
    assert any("anchor" in m for m in scene_errors(spring.replace(" anchor: O,", "")))
    assert any(
        "stiffness:, damping:" in m
        for m in scene_errors(spring.replace("stiffness: k, natural_length: l0, damping: c, ", ""))
    )


def test_spring_without_a_stated_length_is_never_wrong(check_yaml):
    text = problem_text("spring-mass-incline-damped").replace(", length: x}", "}")
    result = check_yaml(text)
    # k*(x - l0) assumes x > 0, while the distance is |x|: honest, not wrong
    assert [e.verdict for e in result.equations] == ["undecided", "matches"]
    assert "floating-point check" in result.equations[0].message


def test_all_new_problems_pass_and_the_count_is_right():
    from fbdcheck.check import check_file

    names = [
        "atwood-massive-pulley",
        "double-pendulum-rods",
        "disk-on-moving-plank",
        "spring-mass-incline-damped",
        "cart-pendulum",
        "rolling-cylinder-energy",
    ]
    for name in names:
        assert check_file(PROBLEMS / f"{name}.yaml").status == "pass", name


def test_a_constraint_that_contradicts_the_contact_is_flagged(variant):
    result = variant("yo-yo", "  - y' = r*theta'", "  - y = -r*theta")
    assert result.status == "fail"
    (problem,) = result.problems
    assert "y = -r*theta does not follow from the contact 'string'" in problem
    # the equations are still judged against the contact's physics, and are right
    assert [e.verdict for e in result.equations] == ["matches", "matches"]


def test_the_position_form_of_the_contact_constraint_is_accepted(variant):
    result = variant("yo-yo", "  - y' = r*theta'", "  - y = r*theta")
    assert result.status == "pass" and result.problems == []


def test_a_contact_alone_supplies_the_constraint(variant):
    result = variant("yo-yo", "constraints:\n  - y' = r*theta'", "constraints: []")
    assert result.status == "pass" and result.dof.constraints == 1


def test_slider_and_pin_contacts(check_yaml):
    text = problem_text("block-rough-incline").replace(
        "coordinates: {x: m}", "coordinates: {x: m, y: m}"
    ).replace("  C: [x, 0]", "  C: [x, y]") + (
        "contacts:\n  slope: {body: block, at: C, kind: slider, normal: [0, 1]}\n"
    )
    result = check_yaml(text)
    assert result.status == "pass" and result.dof.constraints == 1
    pinned = (
        problem_text("rod-pinned")
        .replace("coordinates: {theta: rad}", "coordinates: {theta: rad, xo: m}")
        .replace("  O: [0, 0]", "  O: [xo, 0]")
        .replace(
            "  C: [L/2*sin(theta), -L/2*cos(theta)]", "  C: [xo + L/2*sin(theta), -L/2*cos(theta)]"
        )
        + "contacts:\n  hinge: {body: rod, at: O, kind: pin}\n"
    )
    result = check_yaml(pinned)
    assert result.status == "pass" and result.dof.dof == 1


def test_contact_validation():
    base = problem_text("yo-yo")
    assert any(
        "kind must be one of" in m
        for m in scene_errors(base.replace("kind: rolling", "kind: roll"))
    )
    assert any(
        "not a declared point" in m
        for m in scene_errors(base.replace("at: P, kind", "at: Q, kind"))
    )


def test_kinetic_friction_opposes_the_stated_slip(variant):
    reversed_slip = variant("disk-rolling-with-slip", "slip: [1, 0]", "slip: [-1, 0]")
    assert [e.verdict for e in reversed_slip.equations].count("wrong") == 2  # x and moment
    both = variant("disk-rolling-with-slip", "friction: {mu:", "vector: [0, 0], friction: {mu:")
    assert both.status == "invalid" and "give one" in both.errors[0].message
    missing = variant("disk-rolling-with-slip", "{mu: mu, normal: N, slip: [1, 0]}", "{mu: mu}")
    assert missing.status == "invalid"
    assert any("needs mu:, normal:" in e.message for e in missing.errors)


def test_string_over_a_pulley_is_a_kinematic_fact(variant):
    wrong = variant("atwood-massive-pulley", "  - y2 = -y1 ", "  - y2 = y1  ")
    assert wrong.status == "fail"
    assert any("y2 = y1 does not follow from the contact 'rope'" in p for p in wrong.problems)
    # the no-slip constraint on the pulley is about theta, which the string does not tie: kept
    assert not any("r*theta" in p for p in wrong.problems)
    alone = variant(
        "atwood-massive-pulley",
        "  - y2 = -y1           # inextensible string (checked against the contact)\n",
        "",
    )
    assert alone.status == "pass" and alone.dof.dof == 1
    bad_length = variant("atwood-massive-pulley", "lengths: [y1, y2]", "lengths: [y1, 2*y2]")
    assert bad_length.status == "invalid" and "not the distance" in bad_length.errors[0].message


def test_planar_frames_points_and_forces_in_a_turning_frame(check_yaml):
    text = problem_text("rod-pinned").replace(
        "points:\n  O: [0, 0]\n  C: [L/2*sin(theta), -L/2*cos(theta)]",
        "frames:\n  R: {angle: theta}\npoints:\n  O: [0, 0]\n"
        "  C: {from: O, in: R, components: [0, -L/2]}",
    )
    assert check_yaml(text).status == "pass"  # the same rod, its centre given in its own frame
    along = text.replace("vector: [Ox, Oy]", "vector: {in: R, components: [Pt, Pn]}").replace(
        "unknowns: [Ox, Oy]", "unknowns: [Pt, Pn]"
    )
    along = along[: along.index("equations:")] + (
        "equations:\n"
        "  - Pt - m*g*sin(theta) = m*L/2*theta''\n"
        "  - Pn - m*g*cos(theta) = m*L/2*theta'^2\n"
        "  - -m*g*L/2*sin(theta) = m*L^2/3*theta''\n"
    )
    result = check_yaml(along)
    assert result.status == "pass"  # tangential and centripetal, in the rod's frame
    dropped = check_yaml(along.replace("m*L/2*theta'^2", "0"))
    assert [e.verdict for e in dropped.equations] == ["combination", "wrong", "matches"]


def test_contacts_between_two_bodies(variant, check_yaml):
    # rolling on a moving plank: the two contact points move together
    wrong = variant("disk-on-moving-plank", "  - x' - R*theta' = X'", "  - x' + R*theta' = X'")
    assert any("does not follow from the contact 'grip'" in p for p in wrong.problems)
    alone = variant(
        "disk-on-moving-plank",
        "  - x' - R*theta' = X'     # what the contact gives (checked against it)\n",
        "",
    )
    assert alone.status == "pass" and alone.dof.dof == 2
    # a pin shared by two bodies: the rod's top end E (its own coordinate xr) moves with the cart
    shared = (
        problem_text("cart-pendulum")
        .replace("coordinates: {X: m, theta: rad}", "coordinates: {X: m, theta: rad, xr: m}")
        .replace(
            "  C: [X + L/2*sin(theta), -L/2*cos(theta)]",
            "  E: [xr, 0]\n  C: [xr + L/2*sin(theta), -L/2*cos(theta)]",
        )
        .replace("between: [rod, cart], at: P,", "between: [rod, cart], at: E,")
        .replace(
            "moments: {rod: C}",
            "moments: {rod: C}\ncontacts:\n  hinge: {between: [rod, cart], at: E, kind: pin}",
        )
    )
    result = check_yaml(shared)
    assert (result.dof.coordinates, result.dof.constraints, result.dof.dof) == (3, 1, 2)
    assert result.status == "pass", [(e.text, e.message) for e in result.equations]
