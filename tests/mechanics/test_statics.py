"""Statics: scenes without coordinates, checked against independent routes — virtual work
for beams and a frame, a direct linear solve of the joint equations for trusses, the
moments summed here for a 3D boom — and their wrong variants rejected and diagnosed."""

from __future__ import annotations

import pytest
import sympy

from fbdcheck.check import check_file
from tests.support import PROBLEMS, answer_verdicts, check_text
from tests.support import problem_text as shipped

w0, w1, L, P, W = sympy.symbols("w0 w1 L P W", positive=True)
x = sympy.Symbol("x", real=True)


def verdicts(result) -> list[str]:
    return [e.verdict for e in result.equations]


def kinds(result, index: int) -> list[str]:
    return [d.kind for d in result.equations[index].diagnosis]


# -- beams: the reactions by virtual work ------------------------------------------------

BEAM = """
given: {{w0: N/m, w1: N/m, L: m}}
points: {{A: [0, 0], B: [L, 0]}}
bodies: {{beam: {{}}}}
forces:
  load: {{body: beam, distributed: {{from: A, to: B, per_length: [0, {q}]}}}}
  pin: {{body: beam, at: A, vector: [Ax, Ay]}}
  roller: {{body: beam, at: B, vector: [0, By]}}
unknowns: [Ax, Ay, By]
moments: {{beam: A}}
equations:
  - Ax = 0
  - Ay + By + ({total}) = 0
  - By*L + ({moment}) = 0
answers:
  By: {by}
  Ay: {ay}
"""

LOADS = ["-w0", "-w0*s/L", "-(w0 + (w1 - w0)*s/L)", "-w0*(s/L)^2", "-w0*s*(L - s)/L^2"]


def by_virtual_work(q: sympy.Expr) -> tuple[sympy.Expr, sympy.Expr]:
    """By and Ay of a simply supported beam: a virtual rotation about A (B rises L·δθ,
    the load at x rises x·δθ) gives By·L + ∫ q·x dx = 0; one about B gives Ay."""
    by = -sympy.integrate(q * x, (x, 0, L)) / L
    ay = -sympy.integrate(q * (L - x), (x, 0, L)) / L
    return sympy.simplify(by), sympy.simplify(ay)


@pytest.mark.parametrize("load", LOADS)
def test_a_beams_reactions_are_those_virtual_work_gives(tmp_path, load):
    q = sympy.sympify(load.replace("^", "**").replace("s", "x"), locals={"x": x, "L": L})
    by, ay = by_virtual_work(q)
    total = sympy.integrate(q, (x, 0, L))
    moment = sympy.integrate(q * x, (x, 0, L))

    def text(by_answer: sympy.Expr, moment_written: sympy.Expr) -> str:
        return BEAM.format(
            q=load, total=sympy.sstr(total), moment=sympy.sstr(moment_written),
            by=sympy.sstr(by_answer), ay=sympy.sstr(ay),
        )  # fmt: skip

    right = check_text(tmp_path, text(by, moment))
    assert right.status == "pass", [e.message for e in right.equations]
    assert answer_verdicts(right) == {"By": "correct", "Ay": "correct"}
    wrong = check_text(tmp_path, text(by * sympy.Rational(11, 10), moment))
    assert answer_verdicts(wrong)["By"] == "wrong"


def test_a_resultant_taken_at_the_middle_of_a_triangular_load_is_diagnosed(tmp_path):
    text = shipped("beam-linear-load").replace("w0*L/2*(2*L/3)", "w0*L/2*(L/2)")
    result = check_text(tmp_path, text)
    assert verdicts(result) == ["matches", "matches", "wrong"]
    assert kinds(result, 2)[0] == "resultant_point"
    assert (
        "centroid" in result.equations[2].message and "middle of AB" in result.equations[2].message
    )


def test_a_triangles_centroid_measured_from_the_wrong_end_is_diagnosed(tmp_path):
    text = shipped("beam-linear-load").replace("w0*L/2*(2*L/3)", "w0*L/2*(L/3)")
    result = check_text(tmp_path, text)
    assert kinds(result, 2)[0] == "resultant_point"
    assert "measured from B instead of A" in result.equations[2].message


def test_a_lever_arm_from_the_wrong_support_is_diagnosed(tmp_path):
    # moments about A, but the roller's arm measured from B (zero) and the load's from B
    text = shipped("beam-linear-load").replace("By*L = w0*L/2*(2*L/3)", "0 = w0*L/2*(L/3)")
    result = check_text(tmp_path, text)
    assert result.equations[2].verdict == "wrong"
    assert {"moment_point", "moment_arm", "missing_force"} & set(kinds(result, 2))


def test_a_distributed_load_and_its_resultant_drawn_as_a_force_give_the_same_equations(
    tmp_path,
):
    spread = check_text(tmp_path, shipped("beam-linear-load"), "spread.yaml")
    lumped_text = (
        shipped("beam-linear-load")
        .replace("  B: [L, 0]\n", "  B: [L, 0]\n  R: [2*L/3, 0]\n")
        .replace(
            "load: {body: beam, distributed: {from: A, to: B, per_length: [0, -w0*s/L]}}",
            "load: {body: beam, at: R, vector: [0, -w0*L/2]}",
        )
    )
    lumped = check_text(tmp_path, lumped_text, "lumped.yaml")
    assert spread.status == lumped.status == "pass"
    assert [e.target for e in spread.equations] == [e.target for e in lumped.equations]


# -- a frame: virtual work ---------------------------------------------------------------


def test_the_a_frames_crossbar_tension_is_what_virtual_work_gives():
    """Cut the crossbar: the legs spread (one degree of freedom, the left leg's angle φ,
    B on the floor). The load does −P·δy_C, the bar's tension −T·δℓ_DE (it pulls its ends
    together); nothing else works. So T = −P·(dy_C/dφ)/(dℓ/dφ) at the drawn state."""
    phi = sympy.Symbol("phi")
    a = sympy.Matrix([0, 0])
    leg = sympy.sqrt(20)  # |AC| = |BC| = √(2² + 4²)
    c = a + leg * sympy.Matrix([sympy.cos(phi), sympy.sin(phi)])
    b = sympy.Matrix([2 * c[0], 0])  # the right leg mirrors the left (|BC| = |AC|)
    d, e = (a + c) / 2, (b + c) / 2
    length = sympy.sqrt(((e - d).T * (e - d))[0])
    drawn = {phi: sympy.atan2(4, 2)}
    t = -P * sympy.diff(c[1], phi) / sympy.diff(length, phi)
    t = sympy.nsimplify(sympy.simplify(t.subs(drawn)))
    by = P * 2 / 4  # a rigid rotation about A: By·x_B = P·x_C
    result = check_file(PROBLEMS / "a-frame.yaml")
    assert result.status == "pass"
    stated = {a.quantity: sympy.sympify(a.given, locals={"P": P}) for a in result.answers}
    assert sympy.simplify(stated["T"] - t) == 0 and sympy.simplify(stated["By"] - by) == 0


# -- trusses: a direct linear solve of the joints ----------------------------------------

TRUSS_POINTS = {"A": (0, 0), "B": (4, 0), "C": (8, 0), "D": (4, 3)}
TRUSS_MEMBERS = {"AB": "AB", "BC": "BC", "AD": "AD", "CD": "CD", "BD": "BD"}


def joint_solution(loads: dict[str, tuple]) -> dict[str, sympy.Expr]:
    """Each joint: Σ F_m·(unit vector from the joint along m) + loads + supports = 0."""
    force = {m: sympy.Symbol(f"F_{m}") for m in TRUSS_MEMBERS}
    ax, ay, cy = sympy.symbols("Ax Ay Cy")
    support = {"A": (ax, ay), "C": (0, cy)}
    equations = []
    for joint, (px, py) in TRUSS_POINTS.items():
        sx, sy = support.get(joint, (0, 0))
        lx, ly = loads.get(joint, (0, 0))
        fx, fy = sx + lx, sy + ly
        for m, ends in TRUSS_MEMBERS.items():
            if joint in ends:
                other = TRUSS_POINTS[ends.replace(joint, "")]
                dx, dy = other[0] - px, other[1] - py
                size = sympy.sqrt(dx**2 + dy**2)
                fx, fy = fx + force[m] * dx / size, fy + force[m] * dy / size
        equations += [fx, fy]
    unknowns = [ax, ay, cy, *force.values()]
    (solution,) = sympy.linsolve(equations, unknowns)
    return {str(u): v for u, v in zip(unknowns, solution, strict=True)}


@pytest.mark.parametrize("loaded", ["B", "D"])
def test_every_member_force_is_the_joints_solution_and_zero_force_members_are_found(
    tmp_path, loaded
):
    loads = {loaded: (0, -P)}
    solution = joint_solution(loads)
    text = shipped("truss-joints").replace("load: {body: B,", f"load: {{body: {loaded},")
    text = text.split("equations:")[0]
    answers = "".join(f"  {k}: {sympy.sstr(v)}\n" for k, v in solution.items())
    result = check_text(tmp_path, text + "answers:\n" + answers)
    assert set(answer_verdicts(result).values()) == {"correct"}, result.answers
    zero = sorted(m for m in TRUSS_MEMBERS if solution[f"F_{m}"] == 0)
    assert result.dof is not None and sorted(result.dof.zero_force) == zero
    assert (loaded == "D") == (zero == ["BD"])
    off = {k: v + P for k, v in solution.items() if v == 0}
    spoiled = "".join(f"  {k}: {sympy.sstr(v)}\n" for k, v in off.items())
    assert set(answer_verdicts(check_text(tmp_path, text + "answers:\n" + spoiled)).values()) == {
        "wrong"
    }


def test_the_method_of_sections_gives_combinations_of_the_joints_and_slips_are_caught(tmp_path):
    result = check_file(PROBLEMS / "truss-section.yaml")
    assert result.status == "pass"
    assert {e.verdict for e in result.equations[3:6]} <= {"combination", "matches"}
    text = shipped("truss-section").replace("- -4*Ay - 12/5*F_AD = 0", "- -4*Ay + 12/5*F_AD = 0")
    assert check_text(tmp_path, text).equations[5].verdict == "wrong"


def test_a_member_force_with_the_wrong_sense_at_one_joint_is_diagnosed(tmp_path):
    text = shipped("truss-joints").replace("- F_BC - F_AB = 0", "- F_BC + F_AB = 0")
    result = check_text(tmp_path, text)
    assert result.equations[2].verdict == "wrong"
    assert result.equations[2].diagnosis[0].kind == "sign"
    assert "member AB" in result.equations[2].message


def test_joints_are_particles_and_the_truss_is_determinate():
    result = check_file(PROBLEMS / "truss-joints.yaml")
    assert result.dof is not None and result.dof.statics
    assert result.dof.newton_euler == 8 and result.dof.indeterminate == []


# -- statically indeterminate -------------------------------------------------------------

TWO_PINS = """
given: {P: N, L: m, a: m}
points: {A: [0, 0], B: [L, 0], D: [a, 0]}
bodies: {beam: {}}
forces:
  load: {body: beam, at: D, vector: [0, -P]}
  pinA: {body: beam, at: A, vector: [Ax, Ay]}
  pinB: {body: beam, at: B, vector: [Bx, By]}
unknowns: [Ax, Ay, Bx, By]
moments: {beam: A}
equations:
  - Ax + Bx = 0
  - Ay + By = P
  - By*L = P*a
"""


def test_an_indeterminate_beam_is_reported_as_such_not_as_a_mistake(tmp_path):
    result = check_text(tmp_path, TWO_PINS)
    assert result.status == "pass" and result.problems == []
    assert result.dof is not None and result.dof.indeterminate == ["Ax", "Bx"]
    assert result.dof.equations_needed == 3 and not result.dof.squares_away
    missing = check_text(tmp_path, TWO_PINS.replace("  - Ax + Bx = 0\n", ""))
    assert missing.status == "fail" and result.undetermined == []
    assert [p.kind.value for p in missing.problems] == ["missing"]
    assert "beam: forces along x" in missing.problems[0]


def test_an_indeterminate_truss_is_reported_as_such(tmp_path):
    """A second roller at B makes the five-member truss indeterminate to the first degree."""
    text = shipped("truss-joints").replace(
        "  roller: {body: C, vector: [0, Cy]}\n",
        "  roller: {body: C, vector: [0, Cy]}\n  prop: {body: B, vector: [0, By]}\n",
    )
    text = text.replace("unknowns: [Ax,", "unknowns: [By, Ax,").replace(
        "  - F_BD = P\n", "  - F_BD + By = P\n"
    )
    text = text.split("answers:")[0]
    result = check_text(tmp_path, text)
    assert result.dof is not None and result.dof.indeterminate
    assert result.status == "pass", (result.problems, result.undetermined)


# -- 3D: the boom -----------------------------------------------------------------------


def test_the_booms_cable_tensions_are_those_its_moments_give():
    tb, tc, ox, oy, oz = sympy.symbols("TB TC Ox Oy Oz")
    tip = sympy.Matrix([6, 0, 0])
    pull = [sympy.Matrix(v) / 7 for v in ([-6, 3, 2], [-6, -3, 2])]
    force = tb * pull[0] + tc * pull[1] + sympy.Matrix([0, 0, -W])
    equations = [*(force + sympy.Matrix([ox, oy, oz])), *tip.cross(force)]
    (solution,) = sympy.linsolve(equations, [tb, tc, ox, oy, oz])
    result = check_file(PROBLEMS / "boom-3d.yaml")
    assert result.status == "pass" and result.dof is not None and result.dof.newton_euler == 5
    stated = {a.quantity: sympy.sympify(a.given, locals={"W": W}) for a in result.answers}
    assert stated["TB"] == solution[0] and stated["Oz"] == solution[4]


# -- the scene: bodies in equilibrium ---------------------------------------------------

RING = """
given: {W: N}
points: {O: [0, 0]}
bodies: {ring: {}}
forces:
  left: {body: ring, at: O, vector: [-3/5*T1, 4/5*T1]}
  right: {body: ring, at: O, vector: [4/5*T2, 3/5*T2]}
  weight: {body: ring, at: O, vector: [0, -W]}
unknowns: [T1, T2]
equations:
  - 4/5*T2 = 3/5*T1
  - 4/5*T1 + 3/5*T2 = W
answers:
  T1: 4/5*W
"""


def test_a_body_whose_forces_meet_at_one_point_is_a_particle(tmp_path):
    result = check_text(tmp_path, RING)
    assert result.status == "pass" and result.dof is not None and result.dof.newton_euler == 2
    explicit = check_text(tmp_path, RING.replace("ring: {}", "ring: {particle: true}"))
    assert explicit.status == "pass"


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("ring: {}", "ring: {mass: m}"), "has a mass but no center:"),
        (("ring: {}", "ring: {particle: maybe}"), "particle: is true or false"),
        (
            ("weight: {body: ring, at: O, vector: [0, -W]}", "weight: {body: ring, "
             "distributed: {from: O, to: O, per_length: [0, -W]}}"),
            "from: and to: differ",
        ),
    ],
)  # fmt: skip
def test_a_statics_body_or_load_that_cannot_be_read_is_located(tmp_path, change, message):
    result = check_text(tmp_path, RING.replace(*change))
    assert result.status == "invalid"
    assert any(message in e.message for e in result.errors), result.errors


@pytest.mark.parametrize(
    ("per_length", "message"),
    [
        ("[0, -w0*sin(s)]", "polynomials in s"),
        ("[-w0*s/L, -w0]", "one direction"),
        ("[0, -w0*(1 - 2*s/L)]", "resultant is zero"),
    ],
)
def test_a_distributed_load_fbdcheck_cannot_integrate_says_why(tmp_path, per_length, message):
    text = shipped("beam-linear-load").replace("[0, -w0*s/L]", per_length)
    result = check_text(tmp_path, text)
    assert result.status == "invalid"
    assert any(message in e.message for e in result.errors), result.errors


def test_a_particle_flag_with_an_inertia_in_dynamics_is_an_error(tmp_path):
    text = shipped("rod-pinned").replace("inertia:", "particle: true, inertia:", 1)
    result = check_text(tmp_path, text)
    assert result.status == "invalid"
    assert any("so it is not a particle" in e.message for e in result.errors)


# -- a diagram that cannot be in equilibrium ---------------------------------------------

ROLLERS = """
given: {P: N, Q: N, L: m}
points: {A: [0, 0], B: [L, 0], D: [L/2, 0]}
bodies: {beam: {}}
forces:
  load: {body: beam, at: D, vector: [Q, -P]}
  left: {body: beam, at: A, vector: [0, Ay]}
  right: {body: beam, at: B, vector: [0, By]}
unknowns: [Ay, By]
moments: {beam: A}
equations:
  - Q = 0
  - Ay + By = P
  - By*L = P*L/2
answers:
  By: P/2
"""


def test_a_diagram_whose_equations_contradict_each_other_judges_nothing(tmp_path):
    """Found by a new user: a beam on two rollers under a sideways load (or a cantilever
    drawn without its wall couple) has more independent equations than unknowns, so 0 = 1
    is in their span and every equation used to be 'correct' — PASS."""
    result = check_text(tmp_path, ROLLERS.replace("  - Q = 0\n", "  - Q = 0\n  - Ay = 17*P\n"))
    assert result.status == "fail"
    # the diagram's own equations with an unknown still match; Q = 0 (no unknown: any two
    # such are proportional) and Ay = 17*P would be "combinations" of a contradiction
    verdicts = [e.verdict for e in result.equations]
    assert verdicts == ["undecided", "undecided", "matches", "matches"]
    assert {a.verdict for a in result.answers} == {"undecided"}
    assert any("cannot be in equilibrium" in p for p in result.problems)
    balanced = check_text(
        tmp_path, ROLLERS.replace("[Q, -P]", "[0, -P]").replace("  - Q = 0\n", "")
    )
    assert balanced.status == "pass"


def test_friction_at_its_maximum_where_slip_is_not_impending_is_named(tmp_path):
    block = """
given: {m: kg, g: m/s^2, mu: 1, beta: rad}
points: {C: [0, 0]}
bodies: {block: {mass: m, center: C}}
gravity: [g*sin(beta), -g*cos(beta)]
forces:
  normal: {body: block, vector: [0, N]}
  rub: {body: block, friction: {mu: mu, normal: N, slip: [1, 0]}}
unknowns: [N]
equations:
  - N = m*g*cos(beta)
"""
    result = check_text(tmp_path, block.replace("  - N = m*g*cos(beta)", "  - N = 5*m*g"))
    assert result.status == "fail" and result.equations[0].verdict == "undecided"
    assert any("is rub really at its maximum" in p for p in result.problems)


def test_find_asks_for_some_unknowns_only(tmp_path):
    text = shipped("truss-section").split("  # joints A and C")[0]
    text = text.split("answers:")[0] + "answers:\n  F_BC: 2/3*P\n"
    assert check_text(tmp_path, text).undetermined  # F_AB, F_CD are not determined
    asked = text.replace("equations:", "find: [Ax, Ay, Cy, F_BC, F_AD, F_BD]\nequations:", 1)
    result = check_text(tmp_path, asked)
    assert result.status == "pass" and result.undetermined == []
    short = asked.replace("  - -4*Ay - 12/5*F_AD = 0             # moments about B\n", "")
    short = short.replace("  - Ay + 3/5*F_AD + F_BD = P\n", "")
    assert sorted(check_text(tmp_path, short).undetermined) == ["F_AD", "F_BC", "F_BD"]
    bad = check_text(tmp_path, asked.replace("find: [Ax,", "find: [Bx,"))
    assert bad.status == "invalid" and "is not a declared unknown" in bad.errors[0].message


def test_find_may_ask_for_the_motion_only_an_eliminated_coordinates_acceleration_too(tmp_path):
    """``find: [theta'']``: the accelerations must be determined, not the reactions (the
    floor's N and F here); ``x''``, eliminated by x = R*theta, stands for theta''."""
    text = shipped("rolling-disk-center").split("answers:")[0]
    no_normal = text.replace("  - N - m*g*cos(beta) = 0\n", "")
    assert check_text(tmp_path, no_normal).undetermined == ["N"]
    for asked in ("theta''", "x''"):
        motion = no_normal.replace("equations:", f"find: [{asked}]\nequations:", 1)
        result = check_text(tmp_path, motion)
        assert result.status == "pass" and result.undetermined == [], asked
        moment = motion.replace("  - 1/2*m*R^2*theta'' = F*R\n", "")  # no longer determined
        assert check_text(tmp_path, moment).undetermined == ["theta''"], asked
    bad = check_text(tmp_path, text.replace("equations:", "find: [y'']\nequations:", 1))
    assert bad.status == "invalid" and "or a coordinate's acceleration" in bad.errors[0].message
    greek = no_normal.replace("theta", "θ").replace("equations:", "find: [θ'']\nequations:", 1)
    assert check_text(tmp_path, greek).status == "pass"  # θ'' is theta''


# -- tipping or slipping: the floor's point of application unknown ------------------------


def test_the_floors_point_of_application_is_solved_and_tipping_follows(tmp_path):
    """Derived here: ΣF_x: F = P, ΣF_y: N = m·g, ΣM_G: N·xN = (h/2)·F + (H − h/2)·P, so
    xN = H·P/(m·g) — and the crate tips when xN = b/2, at the push of crate-tipping."""
    m, g, b, h, tall, push, xn = sympy.symbols("m g b h H P xN", positive=True)
    (solution,) = sympy.solve(
        [xn * m * g - (h / 2 * push + (tall - h / 2) * push)], [xn], dict=True
    )
    result = check_file(PROBLEMS / "crate-tip-or-slip.yaml")
    assert result.status == "pass"
    stated = sympy.sympify(result.answers[0].given, locals={"H": tall, "P": push, "m": m, "g": g})
    assert sympy.simplify(stated - solution[xn]) == 0
    tipping = sympy.solve(solution[xn] - b / 2, push)[0]
    shipped_tip = check_file(PROBLEMS / "crate-tipping.yaml").answers[0].given
    names = {"H": tall, "b": b, "m": m, "g": g}
    assert sympy.simplify(tipping - sympy.sympify(shipped_tip, locals=names)) == 0


@pytest.mark.parametrize(
    ("old", "new", "index"),
    [
        ("  - N*xN = h/2*F + (H - h/2)*P", "  - N*xN = (H - h/2)*P", 2),  # friction's moment
        ("  - N*xN = h/2*F + (H - h/2)*P", "  - N*xN = h/2*F + H*P", 2),  # the push's arm
        ("  xN: H*P/(m*g)", "  xN: H*P/(2*m*g)", None),
    ],
)
def test_a_slip_with_an_unknown_point_of_application_is_wrong(tmp_path, old, new, index):
    result = check_text(tmp_path, shipped("crate-tip-or-slip").replace(old, new))
    if index is None:
        assert result.answers[0].verdict == "wrong" and result.answers[0].expected == "H*P/(g*m)"
    else:
        assert result.equations[index].verdict == "wrong" and result.equations[index].diagnosis


def test_an_unknown_position_that_multiplies_two_unknowns_is_not_forced(tmp_path):
    """xN times N and times F (a tilted floor reaction): no single product to stand for."""
    text = shipped("crate-tip-or-slip").replace("vector: [-F, 0]}", "vector: [-F, F]}")
    text = text.split("equations:")[0] + "equations:\n  - F = P\n"
    result = check_text(tmp_path, text)
    assert result.status != "pass"
    assert all(e.verdict != "wrong" or e.diagnosis for e in result.equations)


RESTING = """
title: Block resting on an incline (tan(beta) < mu, slip NOT impending); find friction
given: {m: kg, g: m/s^2, beta: rad, mu: 1}
points:
  C: [0, 0]
bodies:
  block: {mass: m, center: C}
gravity: [0, -g]
forces:
  normal: {body: block, at: C, vector: [-N*sin(beta), N*cos(beta)]}
  rub:    {body: block, at: C, vector: [F*cos(beta), F*sin(beta)]}
unknowns: [F, N]
equations:
  - F - m*g*sin(beta) = 0
  - N - m*g*cos(beta) = 0
answers:
  F: m*g*sin(beta)
  N: m*g*cos(beta)
"""


def test_friction_written_at_its_maximum_where_slip_is_not_impending_is_diagnosed(tmp_path):
    """Found by a new user: `F = mu*N` for a block resting below its slip angle was only
    'weight missing from ΣF along ...'."""
    assert check_text(tmp_path, RESTING).status == "pass"
    at_maximum = RESTING.replace("  - F - m*g*sin(beta) = 0", "  - F = mu*N")
    result = check_text(tmp_path, at_maximum)
    assert result.equations[0].verdict == "wrong"
    assert result.equations[0].diagnosis[0].kind == "friction_not_impending"
    assert "F is at most N*mu" in result.equations[0].message
    other = check_text(tmp_path, RESTING.replace("  - F - m*g*sin(beta) = 0", "  - F = 2*N"))
    assert other.equations[0].diagnosis[0].kind != "friction_not_impending"


def test_a_drawn_resultant_at_the_centroid_matches_the_keys_distributed_load(tmp_path):
    from fbdcheck.derivation import load_key

    lumped = (
        shipped("beam-linear-load")
        .replace("  B: [L, 0]\n", "  B: [L, 0]\n  R: [2*L/3, 0]\n")
        .replace(
            "load: {body: beam, distributed: {from: A, to: B, per_length: [0, -w0*s/L]}}",
            "load: {body: beam, at: R, vector: [0, -w0*L/2]}",
        )
    )
    path = tmp_path / "lumped.yaml"
    path.write_text(lumped)
    result = check_file(path, key=load_key(PROBLEMS / "beam-linear-load.yaml"))
    assert result.key is not None and result.key.diagram == [] and result.status == "pass"
    path.write_text(lumped.replace("R: [2*L/3, 0]", "R: [L/2, 0]"))
    moved = check_file(path, key=load_key(PROBLEMS / "beam-linear-load.yaml"))
    assert moved.key is not None and moved.key.diagram  # at the middle: not the key's load
