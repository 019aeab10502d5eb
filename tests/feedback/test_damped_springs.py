"""A damped spring's force has two parts, k·(ℓ − ℓ0) and c·ℓ': a slip in one of them (its
sign, the damping left out) is named for that part, and the repaired equation keeps the
student's grouping where the fix only merges with a term they wrote."""

from __future__ import annotations

import pytest

from tests.support import PROBLEMS, candidates, problem_text

RIGHT = "  - m*x'' + c*x' + k*(x - l0) = 0"


@pytest.mark.parametrize(
    ("written", "kind", "said", "expected"),
    [
        (
            "  - m*x'' - c*x' + k*(x - l0) = 0",
            "sign",
            "the damping of spring mount has the wrong sign",
            "c*x' + k*(-l0 + x) + m*x'' = 0",
        ),
        (
            "  - m*x'' + c*x' - k*(x - l0) = 0",
            "sign",
            "the elastic force of spring mount has the wrong sign",
            None,
        ),
        (
            "  - m*x'' + k*(x - l0) = 0",
            "missing_force",
            "the damping of spring mount is missing",
            None,
        ),
    ],
)
def test_a_slip_in_one_part_of_a_damped_spring_is_named_for_it(
    check_yaml, written, kind, said, expected
):
    text = problem_text("spring-mass-damper")
    assert RIGHT in text
    result = check_yaml(text.replace(RIGHT, written))
    eq = result.equations[0]
    assert eq.verdict == "wrong"
    assert eq.diagnosis[0].kind == kind
    assert said in eq.diagnosis[0].message
    if expected is not None:
        assert eq.aim is not None and eq.aim.expected == expected


def test_the_whole_spring_force_reversed_is_still_one_sign_slip(check_yaml):
    text = problem_text("spring-mass-damper")
    result = check_yaml(text.replace(RIGHT, "  - m*x'' - c*x' - k*(x - l0) = 0"))
    first = result.equations[0].diagnosis[0]
    assert first.kind == "sign" and first.message.startswith("spring mount has the wrong sign")


def subjects(name: str) -> set[str]:
    return {m.subject for m in candidates(PROBLEMS / f"{name}.yaml")}


def test_an_undamped_spring_has_no_parts_to_slip_in():
    assert "the damping of spring mount" in subjects("spring-mass-damper")
    assert not any(
        s.startswith(("the damping of", "the elastic force of"))
        for s in subjects("two-dof-oscillator")
    )


def test_a_spring_driven_in_time_is_not_split_by_its_rates(tmp_path):
    """Found by a review: with the anchor driven at v0, ℓ' = x' - v0 has a part without a
    rate, which the split by rates called elastic."""
    text = problem_text("spring-mass-damper")
    text = text.replace("given: {m: kg,", "given: {v0: m/s, m: kg,").replace(
        "  O: [0, 0]", "  O: [v0*t, 0]"
    )
    text = text.replace(
        "natural_length: l0, damping: c, length: x}",
        "natural_length: l0, damping: c, length: x - v0*t}",
    )
    path = tmp_path / "driven.yaml"
    path.write_text(text.replace("linearize: {about: {x: l0}}\n", ""))
    found = {m.subject for m in candidates(path)}
    assert "spring mount" in found
    assert not any(s.startswith(("the damping of", "the elastic force of")) for s in found)
