"""A student trial's gap: a ballistic pendulum's bullet and rod written with their linear
momentum conserved, the pin's impulse left out, was only "does not follow ... looks aimed
at the bullet's equation". Over an impact, a body's impulse row edited into the bodies'
momentum without an outside impulse on another body is a kind of its own now
(``external_impulse``), repaired by adding the impulse back; where no outside impulse acts
the bodies' momentum is right, and nothing is edited."""

from __future__ import annotations

from tests.support import PROBLEMS, candidates

PENDULUM = (PROBLEMS / "ballistic-pendulum.yaml").read_text()
ROD_X = "  - Ox - Px = M*w*L/2                       # the rod\n"
CONSERVED = "mb*v0 = mb*w*d + M*w*L/2"


def test_the_bodies_momentum_with_the_pin_impulse_left_out(check_yaml):
    result = check_yaml(PENDULUM.replace(ROD_X, f"  - {CONSERVED}\n"))
    (e,) = [e for e in result.equations if e.verdict == "wrong"]
    assert e.diagnosis[0].kind == "external_impulse", [d.kind for d in e.diagnosis]
    message = e.diagnosis[0].message
    assert "impulse of pin on rod is left out of the bodies' momentum along x" in message
    assert "add its term -Ox (it has no moment about O" in message
    assert e.aim is not None and e.aim.expected == "mb*v0 = L*M*w/2 - Ox + d*mb*w"


def test_the_bodies_momentum_with_the_pin_impulse_in_is_right(check_yaml):
    """The negative: mb*v0 + Ox = ... (the impulse on the right side of the ledger) is the
    bullet's and the rod's equations added: a combination."""
    with_pin = "mb*v0 + Ox = mb*w*d + M*w*L/2"
    result = check_yaml(PENDULUM.replace(ROD_X, f"  - {with_pin}\n"))
    assert result.status == "pass", [(e.text, e.verdict) for e in result.equations]


def test_colliding_disks_have_no_outside_impulse_to_leave_out(check_yaml):
    """The other negative: two free disks' momentum is conserved (the shipped equation is
    right), and no edit of this kind is made where every impulse is between the bodies, nor
    without an impact."""
    made = candidates(PROBLEMS / "two-disks-colliding.yaml")
    assert not any(m.kind == "external_impulse" for m in made)
    cart = candidates(PROBLEMS / "cart-pendulum.yaml")  # no impact
    assert not any(m.kind == "external_impulse" for m in cart)
    pinned = candidates(PROBLEMS / "ballistic-pendulum.yaml")
    assert {m.subject for m in pinned if m.kind == "external_impulse"} == {"pin"}


def test_over_an_impact_the_parallel_axis_term_is_the_angular_momentums(check_yaml):
    """The rod's I_C in the system's angular momentum about the pin (a student trial's
    gap): found as the parallel-axis slip, worded in ω (the jump), not α; the equation
    expected is the student's, the bodies' sum, repaired (it showed the rod's own row)."""
    ic = PENDULUM.replace("(M*L^2/3 + mb*d^2)*w", "(M*L^2/12 + mb*d^2)*w", 1)
    (e,) = [e for e in check_yaml(ic).equations if e.verdict == "wrong"]
    assert e.diagnosis[0].kind == "parallel_axis"
    assert "the m·d²·ω term L^2*M*w/4 is missing" in e.diagnosis[0].message
    assert e.aim is not None and e.aim.expected == "d*mb*v0 = L^2*M*w/3 + d^2*mb*w"


PERCUSSION = """\
given: {mb: kg, M: kg, L: m, v0: m/s, e: 1}
points:
  O: [0, 0]
  C: [0, -L/2]
  B: [0, -2*L/3]
bodies:
  ball: {mass: mb, center: B}
  rod: {mass: M, center: C, inertia: M*L^2/12}
impact:
  before: {ball: {velocity: [v0, 0]}}
  after:
    ball: {velocity: [u, 0]}
    rod: {velocity: [w*L/2, 0], omega: w}
  restitution:
    - {between: [rod, ball], at: B, normal: [1, 0], e: e}
forces:
  contact: {between: [rod, ball], at: B, vector: [J, 0]}
  pin: {body: rod, at: O, vector: [Ox, Oy]}
unknowns: [u, w, J, Ox, Oy]
moments: {rod: O}
equations:
  - mb*(u - v0) = -J
  - J + Ox = M*w*L/2
  - Oy = 0
  - J*2*L/3 = M*L^2/3*w
  - 2*L/3*w - u = e*v0
"""


def test_struck_at_the_centre_of_percussion_the_pin_gives_no_impulse(check_yaml):
    """Found by review: struck at 2L/3 the pin's impulse is 0, so the bodies' momentum is
    conserved and leaving Ox out changes nothing — no slip, yet beside a real one (an extra
    J) it made a false pair. An edit that leaves its row in the reference's span is none."""
    right = check_yaml(PERCUSSION.replace("J + Ox = M*w*L/2", "mb*v0 = mb*u + M*w*L/2"))
    assert right.equations[1].verdict == "combination"
    slipped = PERCUSSION.replace("J + Ox = M*w*L/2", "mb*v0 + J = mb*u + M*w*L/2")
    (e,) = [e for e in check_yaml(slipped).equations if e.verdict == "wrong"]
    assert "external_impulse" not in [d.kind for d in e.diagnosis]


def test_its_partial_credit_goes_to_the_row_the_impulse_is_in(tmp_path):
    """Found by review: the slip was aimed at the bullet's row, which the student's other
    equation covers, so its quarter never counted; it is the rod's row now, the one the
    student's sum stands for and leaves uncovered."""
    from fbdcheck.grading import Grader, Options, Submission

    grader = Grader.load(PROBLEMS / "ballistic-pendulum.yaml", Options())
    path = tmp_path / "alice.yaml"
    path.write_text(PENDULUM.replace(ROD_X, f"  - {CONSERVED}\n"))
    parts = grader.grade_one(Submission("alice", str(path)))["parts"]
    assert parts["equation rod: impulse and momentum along x"] == 0.5  # a quarter of 2
    assert parts["equation bullet: impulse and momentum along x"] == 2
