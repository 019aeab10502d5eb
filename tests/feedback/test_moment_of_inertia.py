"""A moment of inertia recalled as another textbook value (``moment_of_inertia``): a
disk's m·R²/2 written as m·R², a rod's m·L²/12 as m·L²/3 inside the parallel-axis sum —
named, with both values; and what it must not take over: the parallel-axis slips, a sign,
a body whose inertia is a given symbol."""

from __future__ import annotations

import pytest

from tests.support import PROBLEMS, candidates, problem_text

YOYO = "  - 1/2*m*r^2*theta'' = T*r"
ROD = "  - -m*g*L/2*sin(theta) = m*L^2/3*theta''"


def wrong(check_yaml, name: str, old: str, new: str):
    text = problem_text(name)
    assert old in text
    result = check_yaml(text.replace(old, new, 1))
    found = [e for e in result.equations if e.verdict != "matches"]
    assert [e.verdict for e in found] == ["wrong"], [(e.text, e.verdict) for e in found]
    return found[0]


def test_a_disk_given_a_hoops_moment_of_inertia_is_named_with_both(check_yaml):
    eq = wrong(check_yaml, "yo-yo", YOYO, "  - m*r^2*theta'' = T*r")
    assert eq.diagnosis[0].kind == "moment_of_inertia"
    message = eq.diagnosis[0].message
    assert "moment of inertia of yoyo about its centre of mass is m*r^2/2" in message
    assert "not m*r^2:" in message
    assert eq.aim is not None and "m*r^2*theta''/2" in eq.aim.expected


def test_a_wrong_centre_value_inside_the_parallel_axis_sum_is_named(check_yaml):
    # I_O = I_C + m(L/2)^2 with I_C recalled as m*L^2/3: 7*m*L^2/12
    eq = wrong(check_yaml, "rod-pinned", ROD, "  - -m*g*L/2*sin(theta) = 7*m*L^2/12*theta''")
    assert eq.diagnosis[0].kind == "moment_of_inertia"
    assert "centre of mass is L^2*m/12" in eq.diagnosis[0].message
    assert "not L^2*m/3:" in eq.diagnosis[0].message


@pytest.mark.parametrize(
    ("name", "old", "new", "kind"),
    [
        # I_C about the pin: the parallel-axis theorem forgotten, not a value misremembered
        ("rod-pinned", ROD, "  - -m*g*L/2*sin(theta) = m*L^2/12*theta''", "parallel_axis"),
        ("yo-yo", YOYO, "  - -1/2*m*r^2*theta'' = T*r", "sign"),
    ],
)
def test_other_slips_keep_their_own_kind(check_yaml, name, old, new, kind):
    eq = wrong(check_yaml, name, old, new)
    assert eq.diagnosis[0].kind == kind
    assert all(d.kind != "moment_of_inertia" for d in eq.diagnosis)


@pytest.mark.parametrize(
    ("name", "old", "new"),
    [  # the diagram's inertia as written, the applied side halved (found by a review)
        ("yo-yo", YOYO, "  - 1/2*m*r^2*theta'' = T*r/2"),
        (
            "rolling-disk-icr",
            "  - 3/2*m*R^2*theta'' = m*g*R*sin(beta)",
            "  - 3/2*m*R^2*theta'' = m*g*R*sin(beta)/2",
        ),
        (
            "atwood-massive-pulley",
            "  - r*T1 - r*T2 = M*r^2/2*theta''",
            "  - r*T1/2 - r*T2/2 = M*r^2/2*theta''",
        ),
    ],
)
def test_an_inertia_written_as_the_diagram_has_it_is_not_called_wrong(check_yaml, name, old, new):
    eq = wrong(check_yaml, name, old, new)
    assert all(d.kind != "moment_of_inertia" for d in eq.diagnosis), eq.diagnosis


def test_over_an_impact_the_term_is_the_jump_in_omega(check_yaml):
    eq = wrong(
        check_yaml,
        "rod-struck-at-end",
        "  - m*L^2/12*w = -J*L/2",
        "  - m*L^2/4*w = -J*L/2",  # (m*L^2/3 would be the end's: a parallel-axis slip)
    )
    assert eq.diagnosis[0].kind == "moment_of_inertia"
    assert "the I_C·Δω term" in eq.diagnosis[0].message


def test_a_correct_moment_equation_gets_no_diagnosis(check_yaml):
    result = check_yaml(problem_text("yo-yo"))
    assert result.status == "pass"
    assert all(not e.diagnosis for e in result.equations)


def kinds_of(text: str, tmp_path) -> set[str]:
    path = tmp_path / "p.yaml"
    path.write_text(text)
    return {m.kind for m in candidates(path)}


def test_only_an_inertia_written_as_a_formula_has_values_to_misremember(tmp_path):
    assert "moment_of_inertia" in kinds_of(problem_text("yo-yo"), tmp_path)
    given = problem_text("yo-yo").replace("given: {m: kg,", "given: {I: kg*m^2, m: kg,")
    given = given.replace("inertia: m*r^2/2", "inertia: I")
    assert "moment_of_inertia" not in kinds_of(given, tmp_path)
    particle = (PROBLEMS / "block-rough-incline.yaml").read_text()  # no rigid body
    assert "moment_of_inertia" not in kinds_of(particle, tmp_path)
