"""Issue 15's missing mistake kinds: a support's acceleration ignored (``moving_support``),
kinetic friction against the centre's motion (``friction_direction``), a prescribed
rotation treated as still (``rotating_frame``) and a small-angle equation where the full
one is asked (``linearized``) — each found from the scene's physics (mechanics.misreadings),
on problems of their own in ``tests/feedback/problems/`` and on shipped ones."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy

from fbdcheck.check import check_file
from fbdcheck.feedback.wording import REGISTRY
from fbdcheck.load import read_problem_file
from fbdcheck.mechanics.misreadings import FINDERS, first_order
from fbdcheck.mechanics.symbols import coordinate_symbol
from fbdcheck.scene import build_scene
from tests.support import PROBLEMS, candidates
from tests.support.benchmarks import diagnoses

OWN = Path(__file__).parent / "problems"
NEW_KINDS = ("friction_direction", "moving_support", "rotating_frame", "linearized")

STILL_SHAFT = "m*L^2/3*theta'' = -m*g*L/2*sin(theta)"
SPUN_SHAFT = "m*L^2/3*theta'' = -m*g*L/2*sin(theta) + m*L^2/3*Omega^2*sin(theta)*cos(theta)"


def text_of(path: Path) -> str:
    return path.read_text()


def wrong_ones(check_yaml, text: str) -> list:
    result = check_yaml(text)
    assert result.status != "invalid", result.errors
    return [e for e in result.equations if e.verdict == "wrong"]


def diagnosed(check_yaml, path: Path, old: str, new: str) -> list[str]:
    """The kinds diagnosed for the one wrong equation of ``path`` with ``old`` made ``new``."""
    text = text_of(path)
    assert old in text, f"{old!r} not in {path.name}"
    wrong = wrong_ones(check_yaml, text.replace(old, new, 1))
    assert len(wrong) == 1, [(e.text, e.verdict) for e in wrong]
    return [d.kind for d in wrong[0].diagnosis]


def message_of(check_yaml, path: Path, old: str, new: str, kind: str) -> str:
    wrong = wrong_ones(check_yaml, text_of(path).replace(old, new, 1))
    return next(d.message for d in wrong[0].diagnosis if d.kind == kind)


# Each kind on its example ------------------------------------------------------------------


FIXED_WEDGE = (
    ("m*(X'' + s''*cos(beta)) = N*sin(beta)", "m*s'' = m*g*sin(beta)"),
    ("-m*s''*sin(beta) = N*cos(beta) - m*g", "N = m*g*cos(beta)"),
)


def test_a_block_on_a_wedge_free_to_slide_written_as_if_the_wedge_were_fixed(check_yaml):
    """The issue's example: the block's equations as on a fixed incline, along it and normal
    to it (``N = m*g*cos(beta)``); the wedge's own are right."""
    text = text_of(OWN / "wedge.yaml")
    for old, new in FIXED_WEDGE:
        text = text.replace(old, new, 1)
    wrong = wrong_ones(check_yaml, text)
    assert [e.text for e in wrong] == [new for _, new in FIXED_WEDGE]
    for e in wrong:
        assert e.diagnosis[0].kind == "moving_support", [d.kind for d in e.diagnosis]
        assert "wedge is taken as fixed" in e.diagnosis[0].message
        assert "[X'', 0]" in e.diagnosis[0].message


def test_the_wedge_x_equation_without_the_wedge_s_acceleration(check_yaml):
    kinds = diagnosed(
        check_yaml,
        OWN / "wedge.yaml",
        "m*(X'' + s''*cos(beta)) = N*sin(beta)",
        "m*s''*cos(beta) = N*sin(beta)",
    )
    assert kinds[0] == "moving_support", kinds


def test_a_disk_on_a_moving_plank_accelerating_as_if_the_plank_stood_still(variant):
    """x' = R*theta' + X': writing the disk's acceleration as R*theta'' leaves out the
    plank's (shipped problem, rolling contact between the two)."""
    result = variant("disk-on-moving-plank", "  - m*x'' = F", "  - m*R*theta'' = F")
    wrong = [e for e in result.equations if e.verdict == "wrong"]
    assert [d.kind for d in wrong[0].diagnosis][0] == "moving_support"


def test_a_billiard_ball_with_topspin_with_friction_against_its_motion(check_yaml):
    """The contact point slips backwards while the ball moves forwards: friction pushes it
    forwards. Against the centre's motion it is friction_direction, with the concept in the
    message — named after the plain sign slip where the student's other right equation has
    friction the right way (the file's moment equation; the held-out trial, p24_m3), first
    where nothing refutes it (ΣF_x alone)."""
    ball = OWN / "billiard-topspin.yaml"
    kinds = diagnosed(check_yaml, ball, "m*x'' = mu*N", "m*x'' = -mu*N")
    assert kinds[:2] == ["sign", "friction_direction"], kinds
    alone = text_of(ball).replace("m*x'' = mu*N", "m*x'' = -mu*N", 1)
    alone = alone.replace("  - 2/5*m*R^2*theta'' = -mu*N*R\n", "", 1)
    (wrong,) = wrong_ones(check_yaml, alone)
    assert [d.kind for d in wrong.diagnosis][:2] == ["friction_direction", "sign"]
    message = message_of(check_yaml, ball, "m*x'' = mu*N", "m*x'' = -mu*N", "friction_direction")
    assert (
        "kinetic friction opposes the slip of the contact point, not the motion of the centre"
        in (message)
    )
    moment = diagnosed(
        check_yaml, ball, "2/5*m*R^2*theta'' = -mu*N*R", "2/5*m*R^2*theta'' = mu*N*R"
    )
    assert moment[:2] == ["sign", "friction_direction"], moment


def test_a_governor_arm_written_as_if_the_shaft_stood_still(check_yaml):
    kinds = diagnosed(check_yaml, OWN / "governor-arm.yaml", SPUN_SHAFT, STILL_SHAFT)
    assert kinds[0] == "rotating_frame", kinds
    message = message_of(
        check_yaml, OWN / "governor-arm.yaml", SPUN_SHAFT, STILL_SHAFT, "rotating_frame"
    )
    assert "prescribed rate Omega" in message and "centrifugal and Coriolis" in message


STILL_HOOP = (
    (
        "m*R*theta'' = m*Omega^2*R*sin(theta)*cos(theta) - m*g*sin(theta)",
        "m*R*theta'' = -m*g*sin(theta)",
    ),
    (
        "N1 - m*g*cos(theta) = m*(R*theta'^2 + Omega^2*R*sin(theta)^2)",
        "N1 - m*g*cos(theta) = m*R*theta'^2",
    ),
    ("N2 = 2*m*Omega*R*cos(theta)*theta'", "N2 = 0"),
)


@pytest.fixture(scope="module")
def still_hoop(tmp_path_factory):
    """The bead's three equations written as if the hoop stood still: the kinds of each."""
    text = text_of(PROBLEMS / "bead-rotating-hoop.yaml")
    for old, new in STILL_HOOP:
        text = text.replace(old, new, 1)
    path = tmp_path_factory.mktemp("bead") / "still-hoop.yaml"
    path.write_text(text)
    result = check_file(path)
    return {e.text: [d.kind for d in e.diagnosis] for e in result.equations}


def test_a_bead_on_a_spun_hoop_without_the_centrifugal_part_is_rotating_frame(still_hoop):
    """Towards the hoop's centre the bead's equation has θ'² (its own circle) and Ω² (the
    hoop's turning): dropping only the Ω² part is treating the hoop as still, not a missing
    centripetal part (which would drop θ'² too)."""
    kinds = still_hoop["N1 - m*g*cos(theta) = m*R*theta'^2"]
    assert kinds[0] == "rotating_frame" and "missing_centripetal" not in kinds, kinds


def test_where_only_one_part_is_missing_its_kind_comes_before_rotating_frame(still_hoop):
    """The precedence docs/feedback.md states: the kind that names the one missing part
    first, the cause (the hoop treated as still) after it."""
    for text, part in (("N2 = 0", "missing_coriolis"), (STILL_HOOP[0][1], "missing_centripetal")):
        kinds = still_hoop[text]
        assert kinds.index(part) < kinds.index("rotating_frame"), kinds


def test_a_small_angle_pendulum_equation_is_right_only_near_zero(variant):
    result = variant(
        "rod-pinned",
        "-m*g*L/2*sin(theta) = m*L^2/3*theta''",
        "-m*g*L/2*theta = m*L^2/3*theta''",
    )
    wrong = [e for e in result.equations if e.verdict == "wrong"]
    first = wrong[0].diagnosis[0]
    assert first.kind == "linearized"
    assert first.message == (
        "the equation is right only near theta = 0 (sin theta ≈ theta): the problem asks for "
        "the full equation"
    )


def test_a_double_pendulum_linearized_in_both_angles(variant):
    full = (
        "-m*g*L/2*sin(theta2) = m*L^2/3*theta2'' + m*L^2/2*(cos(theta2 - theta1)*theta1'' "
        "+ sin(theta2 - theta1)*theta1'^2)"
    )
    small = "-m*g*L/2*theta2 = m*L^2/3*theta2'' + m*L^2/2*theta1''"
    result = variant("double-pendulum-rods", full, small)
    wrong = [e for e in result.equations if e.verdict == "wrong"]
    assert wrong[0].diagnosis[0].kind == "linearized"
    assert "theta1 = theta2 = 0" in wrong[0].diagnosis[0].message


def test_the_cart_pendulum_linearized_in_its_angle_only():
    """X is in no sine: only theta is linearized — no sine or cosine of it and no θ'² left,
    X'' kept."""
    small = [m for m in candidates(PROBLEMS / "cart-pendulum.yaml") if m.kind == "linearized"]
    assert small and {m.subject for m in small} == {"theta"}
    theta, rate = coordinate_symbol("theta"), coordinate_symbol("theta", 1)
    for m in small:
        assert not [f for f in m.residual.atoms(sympy.sin, sympy.cos) if theta in f.free_symbols]
        assert rate not in m.residual.free_symbols
    assert any(coordinate_symbol("X", 2) in m.residual.free_symbols for m in small)


# Negative cases ------------------------------------------------------------------------------


@pytest.mark.parametrize("path", sorted(OWN.glob("*.yaml")), ids=lambda p: p.stem)
def test_the_correct_equations_of_the_new_problems_get_no_diagnosis(check_yaml, path):
    result = check_yaml(text_of(path))
    assert result.status != "invalid", result.errors
    assert all(e.verdict in ("matches", "combination") for e in result.equations)
    assert not [d for e in result.equations for d in e.diagnosis]


def test_a_reversed_friction_where_the_centre_moves_with_the_slip_is_a_plain_sign(check_yaml):
    """Launched sliding without spin, the centre moves the way the contact point slips:
    friction against the centre's motion is right, and reversing it is a sign slip only."""
    kinds = diagnosed(check_yaml, OWN / "sliding-disk-state.yaml", "m*x'' = -mu*N", "m*x'' = mu*N")
    assert "sign" in kinds and "friction_direction" not in kinds, kinds


def test_without_a_stated_motion_a_reversed_friction_is_a_plain_sign(variant):
    """disk-rolling-with-slip states the slip but not how the centre moves."""
    result = variant("disk-rolling-with-slip", "m*x'' = -mu*N", "m*x'' = mu*N")
    wrong = [e for e in result.equations if e.verdict == "wrong"]
    kinds = [d.kind for d in wrong[0].diagnosis]
    assert "sign" in kinds and "friction_direction" not in kinds, kinds


def test_another_force_s_sign_slip_on_the_topspin_ball_is_not_friction_direction(check_yaml):
    kinds = diagnosed(check_yaml, OWN / "billiard-topspin.yaml", "N = m*g", "N = -m*g")
    assert kinds[0] == "sign" and "friction_direction" not in kinds, kinds


SHIPPED = sorted(PROBLEMS.glob("*.yaml"))


@pytest.mark.parametrize("path", [*SHIPPED, OWN / "fixed-incline.yaml"], ids=lambda p: p.stem)
def test_a_problem_without_a_moving_support_never_gets_moving_support(path):
    scene = build_scene(read_problem_file(path))
    moving = any(c.other is not None and c.kind.text != "string" for c in scene.contacts)
    made = {m.kind for m in candidates(path)}
    assert ("moving_support" in made) == moving, path.stem


def test_a_fixed_incline_s_mistakes_never_name_a_moving_support(check_yaml):
    kinds = diagnosed(
        check_yaml,
        OWN / "fixed-incline.yaml",
        "m*s''*cos(beta) = N*sin(beta)",
        "m*s''*cos(beta) = -N*sin(beta)",
    )
    assert "moving_support" not in kinds and "sign" in kinds, kinds


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_a_problem_without_a_prescribed_rotation_never_gets_rotating_frame(path):
    made = {m.kind for m in candidates(path)}
    assert ("rotating_frame" in made) == (path.stem == "bead-rotating-hoop"), path.stem


def test_a_shaft_at_a_fixed_angle_gives_no_rotating_frame(tmp_path):
    """The governor with the shaft held at an angle instead of spun: no prescribed rate."""
    path = tmp_path / "fixed-shaft.yaml"
    path.write_text(text_of(OWN / "governor-arm.yaml").replace("[[z, Omega*t]]", "[[z, pi/6]]"))
    assert "rotating_frame" not in {m.kind for m in candidates(path)}


def test_a_rotation_written_into_a_point_instead_of_a_frame_gives_no_rotating_frame(tmp_path):
    """Time written into a point (a prescribed motion of any kind) is not a frame's turning:
    freezing it would freeze more than a rotation, so no candidate is made."""
    text = text_of(PROBLEMS / "bead-rotating-hoop.yaml").replace(
        "P: {in: H, components: [R*sin(theta), 0, -R*cos(theta)]}",
        "P: [R*sin(theta)*cos(Omega*t), R*sin(theta)*sin(Omega*t), -R*cos(theta)]",
    )
    path = tmp_path / "bead.yaml"
    path.write_text(text)
    assert "rotating_frame" not in {m.kind for m in candidates(path)}


def test_a_half_linearized_equation_is_not_called_linearized(variant):
    """Only one sine replaced: no consistent small-angle equation, so not this kind."""
    result = variant(
        "double-pendulum-rods",
        "+ sin(theta2 - theta1)*theta1'^2)",
        "+ (theta2 - theta1)*theta1'^2)",
    )
    wrong = [e for e in result.equations if e.verdict == "wrong"]
    assert "linearized" not in [d.kind for d in wrong[0].diagnosis]


# The generated mistakes, the registry, the arithmetic -----------------------------------------


@pytest.mark.parametrize("path", sorted(OWN.glob("*.yaml")), ids=lambda p: p.stem)
def test_every_generated_mistake_of_the_new_kinds_comes_back(path):
    """benchmarks/diagnoses.py on these problems: each candidate of a new kind, written as a
    student would, comes back with its kind."""
    made = [case for case in diagnoses.cases(path) if set(case[1]) & set(NEW_KINDS)]
    missed = [(kinds, text, found) for _, kinds, text, found, *_ in made if kinds[0] not in found]
    assert not missed


def test_each_new_kind_is_made_by_a_problem_of_its_own():
    made = {m.kind for path in OWN.glob("*.yaml") for m in candidates(path)}
    assert set(NEW_KINDS) <= made


@pytest.mark.parametrize("kind", NEW_KINDS)
def test_each_new_kind_is_registered_with_words_hint_credit_and_docs(kind):
    entry = REGISTRY[kind]
    assert entry.words is not None and entry.doc and entry.partial > 0
    for term in ("Omega", "N*mu", "X''", "sin(", "theta"):
        assert term not in entry.hint, (kind, entry.hint)
    assert set(FINDERS) == {*NEW_KINDS, "wrong_equilibrium"}  # and issue 17's linearize:


def test_first_order_is_sin_q_to_q_cos_q_to_1_and_small_products_dropped():
    q, q1, q2 = (coordinate_symbol("q", k) for k in range(3))
    g, length = sympy.symbols("g L", positive=True)
    expr = length * q2 + g * sympy.sin(q) + length * q1**2 * sympy.cos(q) + q * q2
    assert sympy.expand(first_order(expr, ["q"]) - (length * q2 + g * q)) == 0
    shifted = sympy.sin(q - g)  # sin(q − g) ≈ −sin g + q·cos g
    assert sympy.expand(first_order(shifted, ["q"]) - (-sympy.sin(g) + q * sympy.cos(g))) == 0
    assert first_order(1 / q, ["q"]) is None
