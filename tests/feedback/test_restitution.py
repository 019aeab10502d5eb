"""The restitution relation's slips (``restitution``): the velocities before the impact with
the wrong sign, e left out, e on the velocities after it — each named for the restitution
at the contact; and nothing of the kind where an impact states no restitution."""

from __future__ import annotations

import pytest

from tests.support import PROBLEMS, candidates, problem_text

RIGHT = "  - u2 - u1 = e*(v1 - v2)"


@pytest.mark.parametrize(
    ("written", "said"),
    [
        ("  - u2 - u1 = e*(v2 - v1)", "the velocities before the impact have the wrong sign"),
        ("  - u1 - u2 = e*(v1 - v2)", "the velocities before the impact have the wrong sign"),
        ("  - u2 - u1 = v1 - v2", "the coefficient of restitution e is missing"),
        ("  - e*(u2 - u1) = v1 - v2", "e multiplies the velocities after the impact"),
        ("  - u2 - u1 = e*(v1 + v2)", "the velocity of disk2 before the impact has the wrong"),
        ("  - u2 - u1 = -e*(v1 + v2)", "the velocity of disk1 before the impact has the wrong"),
    ],
)
def test_a_slip_in_the_restitution_relation_is_named(check_yaml, written, said):
    text = problem_text("two-disks-colliding")
    assert RIGHT in text
    eq = check_yaml(text.replace(RIGHT, written)).equations[1]
    assert eq.verdict == "wrong"
    assert eq.diagnosis[0].kind == "restitution"
    assert said in eq.diagnosis[0].message
    assert "the restitution at P" in eq.diagnosis[0].message


def test_the_right_relation_and_a_momentum_slip_are_not_restitution_slips(check_yaml):
    text = problem_text("two-disks-colliding")
    assert check_yaml(text).status == "pass"
    momentum = "  - m1*u1 + m2*u2 = m1*v1 + m2*v2"
    eq = check_yaml(text.replace(momentum, "  - m1*u1 - m2*u2 = m1*v1 + m2*v2")).equations[0]
    assert eq.verdict == "wrong"
    assert all(d.kind != "restitution" for d in eq.diagnosis)


def kinds(name: str) -> set[str]:
    return {m.kind for m in candidates(PROBLEMS / f"{name}.yaml")}


def test_only_an_impact_with_a_restitution_has_these_slips():
    assert "restitution" in kinds("two-disks-colliding")
    for name in ("ball-hits-step", "ballistic-pendulum", "yo-yo"):  # no restitution: stated
        assert "restitution" not in kinds(name), name


def test_with_e_one_only_signs_can_slip(tmp_path):
    text = problem_text("two-disks-colliding").replace("e: e}", "e: 1}")
    assert "e: 1}" in text
    path = tmp_path / "elastic.yaml"
    path.write_text(text)
    found = {m.detail for m in candidates(path) if m.kind == "restitution"}
    assert found == {"sign", "sign of disk1", "sign of disk2"}


def test_the_restitution_relation_reads_after_on_the_left(check_yaml):
    """It was shown as `0 = -e*(v1 - v2) - u1 + u2` (every term on the inertia side)."""
    text = problem_text("two-disks-colliding").replace(RIGHT, "  - u2 - u1 = e*(v1 - 2*v2)")
    eq = check_yaml(text).equations[1]
    assert eq.verdict == "wrong"
    assert "which reads -u1 + u2 = e*(v1 - v2)" in eq.message


def test_e_on_the_velocities_after_is_repaired_without_the_factor_it_added(check_yaml):
    """Repaired in the student's scale, ``e*(u2 - u1) = v1 - v2`` read
    ``-e*u1 + e*u2 = e^2*v1 - e^2*v2``: true, but e is what moved. A factor the student
    wrote on both sides stays theirs."""
    text = problem_text("two-disks-colliding")
    eq = check_yaml(text.replace(RIGHT, "  - e*(u2 - u1) = v1 - v2")).equations[1]
    assert eq.aim.expected == "-u1 + u2 = e*v1 - e*v2"
    scaled = check_yaml(text.replace(RIGHT, "  - e*(u2 - u1) = e^2*(v2 - v1)")).equations[1]
    assert scaled.diagnosis[0].kind == "restitution"  # the sign, in their scale e
    assert scaled.aim.expected == "-e*u1 + e*u2 = e^2*v1 - e^2*v2"


@pytest.mark.parametrize(
    ("right", "written", "said"),
    [
        ("  - m2*(u2 - v2) = J", "  - m2*(u2 + v2) = J", "the momentum of disk2 before the impact"),
    ],
)
def test_a_momentum_before_the_impact_with_the_wrong_sign_is_named(
    check_yaml, right, written, said
):
    """Over an impact the sums are of impulses and momenta: named so, not ΣF."""
    text = problem_text("two-disks-colliding")
    assert right in text
    eq = next(e for e in check_yaml(text.replace(right, written)).equations if e.verdict == "wrong")
    first = eq.diagnosis[0]
    assert first.kind == "sign"
    assert f"{said} has the wrong sign in the impulse and momentum along x on disk2" in (
        first.message
    ), first.message
    assert "(m2*v2)" in first.message  # the term as the student wrote it, not twice it
