"""A student trial's gap: kinetic friction written μ·m·g for μ·N on an incline was only
"does not follow ... looks aimed at ΣF_x". The weight put for the normal force in a force
made of it is a kind of its own now (``weight_for_normal``), found where the normal force is
not the weight — and nowhere else."""

from __future__ import annotations

from tests.support import PROBLEMS, candidates

INCLINE = (PROBLEMS / "block-rough-incline.yaml").read_text()
ALONG = "m*x'' = m*g*sin(beta) - mu*N"

LEVEL_FLOOR = """\
given: {m: kg, g: m/s^2, mu: 1, P: N}
coordinates: {x: m}
points:
  C: [x, 0]
bodies:
  block: {mass: m, center: C}
forces:
  weight:   {body: block, vector: [0, -m*g]}
  normal:   {body: block, vector: [0, N]}
  friction: {body: block, vector: [-mu*N, 0]}
  push:     {body: block, vector: [P, 0]}
unknowns: [N]
equations:
  - m*x'' = P - mu*N
  - N = m*g
"""


def wrong(result):
    return [e for e in result.equations if e.verdict == "wrong"]


def test_friction_with_the_weight_for_the_normal_force_on_an_incline(check_yaml):
    result = check_yaml(INCLINE.replace(ALONG, "m*x'' = m*g*sin(beta) - mu*m*g"))
    (e,) = wrong(result)
    assert [d.kind for d in e.diagnosis][:1] == ["weight_for_normal"]
    message = e.diagnosis[0].message
    assert message.startswith("the weight of block is put for the normal force N in friction")
    assert "it is -N*mu, not -g*m*mu" in message


def test_where_the_normal_force_is_the_weight_mu_m_g_is_right(check_yaml):
    """The negative: on a level floor with a horizontal push N = m·g follows, so μ·m·g is
    a right combination, not a mistake."""
    result = check_yaml(LEVEL_FLOOR.replace("P - mu*N", "P - mu*m*g"))
    assert [e.verdict for e in result.equations] == ["combination", "matches"]


def test_a_pushed_down_block_with_mu_m_g_is_the_weight_for_the_normal(check_yaml):
    """A push with a vertical part: N = m·g + P·sin(α) now, so μ·m·g is the slip again."""
    pushed = LEVEL_FLOOR.replace("[P, 0]", "[P*cos(alpha), -P*sin(alpha)]")
    pushed = pushed.replace("mu: 1, P: N}", "mu: 1, P: N, alpha: rad}")
    pushed = pushed.replace("m*x'' = P - mu*N", "m*x'' = P*cos(alpha) - mu*N")
    pushed = pushed.replace("N = m*g\n", "N = m*g + P*sin(alpha)\n")
    assert [e.verdict for e in check_yaml(pushed).equations] == ["matches", "matches"]
    (e,) = wrong(check_yaml(pushed.replace("P*cos(alpha) - mu*N", "P*cos(alpha) - mu*m*g")))
    assert e.diagnosis[0].kind == "weight_for_normal"


def test_only_a_force_made_of_another_forces_unknown_is_edited():
    """No such edit of the normal force itself, nor of a static friction F of its own."""
    made = candidates(PROBLEMS / "block-rough-incline.yaml")
    assert {m.subject for m in made if m.kind == "weight_for_normal"} == {"friction"}
    static = candidates(PROBLEMS / "rolling-disk-icr.yaml")
    assert not any(m.kind == "weight_for_normal" for m in static)


def test_the_normal_equation_written_n_equals_m_g_is_still_the_magnitude_slip(check_yaml):
    (e,) = wrong(check_yaml(INCLINE.replace("N = m*g*cos(beta)", "N = m*g")))
    assert e.diagnosis[0].kind == "mass_for_weight"


def test_where_the_normal_force_is_the_weight_a_real_slip_is_named_alone(check_yaml):
    """Found by review: on the level floor (N = m·g follows) the edit μ·m·g for μ·N changes
    nothing, yet paired with the push's sign slip it was named "the weight is used for the
    normal force N, which is not the weight here". An edit that leaves its row in the
    reference's span is no slip."""
    for slip, kind in (("-P - mu*m*g", "sign"), ("- mu*m*g", "missing_force")):
        (e,) = wrong(check_yaml(LEVEL_FLOOR.replace("P - mu*N", slip)))
        assert [d.kind for d in e.diagnosis if d.kind != "reference"] == [kind]
