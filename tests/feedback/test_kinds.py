"""The registry of diagnosis kinds (issue 13): the one list of kinds, the source of
docs/feedback.md, of the rubric's validation and of its default partial credit."""

from __future__ import annotations

import ast
from fractions import Fraction

import pytest

from fbdcheck.feedback.docs import feedback_markdown, main
from fbdcheck.feedback.kinds import finding, is_extra
from fbdcheck.feedback.wording import REGISTRY, describe
from fbdcheck.grading.rubric import DEFAULT_PARTIAL, Rubric, read_rubric
from fbdcheck.key.diagram import DIAGRAM_KINDS
from fbdcheck.load import InputInvalid
from fbdcheck.mechanics.mistakes import candidate_mistakes
from tests.support import PROBLEMS, ROOT

DOC = ROOT / "docs" / "feedback.md"
EQUATION_KINDS = [k.name for k in REGISTRY.values() if k.equation]
DIAGRAM_ONLY = [k.name for k in REGISTRY.values() if not k.equation]


def test_docs_feedback_md_is_made_from_the_registry():
    """``python -m fbdcheck.feedback.docs`` has been run since the registry last changed."""
    text = DOC.read_text()
    assert feedback_markdown(text) == text


def test_the_generator_rewrites_a_stale_file(tmp_path):
    stale = DOC.read_text().replace("### `sign`", "### `sine`")
    path = tmp_path / "feedback.md"
    path.write_text(stale)
    assert main([str(path)]) == 0
    assert path.read_text() == DOC.read_text()


def test_a_file_without_the_markers_is_refused():
    with pytest.raises(ValueError, match="begin kinds"):
        feedback_markdown("# Feedback\n")


@pytest.mark.parametrize("kind", list(REGISTRY))
def test_every_registered_kind_is_documented(kind):
    text = DOC.read_text()
    entry = REGISTRY[kind]
    assert entry.equation or entry.diagram, "a kind is an equation's, the diagram's or both"
    if entry.equation:
        assert entry.doc, "its docstring is its section of docs/feedback.md"
        section = text.split(f"\n### `{kind}`\n", 1)[1].split("\n### ", 1)[0]
        assert entry.doc.splitlines()[0] in section
        assert f"*Default partial credit: {entry.partial}.*" in section
    if entry.diagram:
        assert f"| `{kind}` | {entry.diagram} |" in text


def rubric_with(tmp_path, partial: str) -> Rubric:
    path = tmp_path / "rubric.yaml"
    path.write_text(f"equation: 2\npartial:\n  {partial}\n")
    return read_rubric(path)


@pytest.mark.parametrize("kind", EQUATION_KINDS)
def test_every_equation_kind_is_accepted_by_a_rubric(tmp_path, kind):
    assert rubric_with(tmp_path, f"{kind}: 0.3").partial[kind] == Fraction(3, 10)


@pytest.mark.parametrize("kind", ["sine", "Sign", "", "wrong"])
def test_an_unknown_kind_in_a_rubric_is_an_error(tmp_path, kind):
    with pytest.raises(InputInvalid) as caught:
        rubric_with(tmp_path, f"'{kind}': 0.5")
    assert [e.message for e in caught.value.errors] == [f"unknown diagnosis kind {kind!r}"]
    assert caught.value.errors[0].line == 3


@pytest.mark.parametrize("kind", DIAGRAM_ONLY)
def test_a_kind_only_of_the_diagram_gets_no_partial_credit(tmp_path, kind):
    """Partial credit is for a wrong equation: a finding of the diagram comparison is not
    an equation's diagnosis, so a rubric cannot name it (as before the registry)."""
    with pytest.raises(InputInvalid, match=f"unknown diagnosis kind '{kind}'"):
        rubric_with(tmp_path, f"{kind}: 0.5")


def test_default_partial_credit_comes_from_the_registry_and_is_what_it_was():
    half, quarter = Fraction(1, 2), Fraction(1, 4)
    assert DEFAULT_PARTIAL == {
        **dict.fromkeys(
            ["sign", "component", "moment_arm", "mass_for_weight", "parallel_axis"], half
        ),
        "resultant_point": half,  # issue 17: a distributed load's resultant misplaced
        "non_impulsive": half,  # issue 17: a weight kept in an impulse equation
        "friction_not_impending": half,  # issue 17: F = mu*N where slip is not impending
        **dict.fromkeys(["missing_centripetal", "missing_coriolis", "missing_gyroscopic"], half),
        "rounding": Fraction(3, 4),
        "missing_force": quarter,
        "extra_force": quarter,
        # issue 15's misreadings of the motion
        **dict.fromkeys(["friction_direction", "linearized", "wrong_equilibrium"], half),
        **dict.fromkeys(["moving_support", "rotating_frame"], quarter),
        "moment_of_inertia": half,  # a textbook I_C recalled for another body's
        "restitution": half,  # the restitution relation's sign, or e left out or misplaced
        "weight_for_normal": half,  # friction mu*m*g for mu*N where N is not the weight
        "external_impulse": quarter,  # momentum "conserved" with a pin's impulse acting
    }
    assert Rubric().partial == {k.name: k.partial for k in REGISTRY.values() if k.partial}


def test_kinds_is_the_registry_and_the_diagram_kinds_are_registered():
    assert set(DIAGRAM_KINDS) == {k.name for k in REGISTRY.values() if k.diagram}
    assert {k for k in REGISTRY if is_extra(k)} == {"extra_force", "extra_couple"}
    assert not is_extra("nonsense")
    assert finding("sign", "text", "F").kind == "sign"
    with pytest.raises(KeyError):
        finding("nonsense", "text")


MAKERS = {"Diagnosis", "finding", "report", "edit", "misread", "Mistake", "Kind"}


def literal_kinds(node: ast.expr) -> list[str]:
    """The kinds a first argument can be: a string, or either string of a conditional."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return [node.value]
    if isinstance(node, ast.IfExp):
        return literal_kinds(node.body) + literal_kinds(node.orelse)
    if isinstance(node, ast.Tuple):
        return [kind for e in node.elts for kind in literal_kinds(e)]
    return []


def kinds_made_at(node: ast.AST, named: bool = False) -> list[str]:
    """The literal kinds a call makes, or (``named``) a ``kind = ...`` or ``for kind in ...``
    names."""
    if isinstance(node, ast.Call) and node.args:
        name = getattr(node.func, "id", getattr(node.func, "attr", ""))
        return literal_kinds(node.args[0]) if name in MAKERS else []
    if isinstance(node, ast.Assign) and len(node.targets) == 1:
        target, value = node.targets[0], node.value
    elif isinstance(node, ast.For):
        target, value = node.target, node.iter
    else:
        return []
    names = ("kind", "missing") if named else ()
    return literal_kinds(value) if getattr(target, "id", "") in names else []


def test_every_kind_made_anywhere_in_src_is_registered():
    """Each literal kind given to Diagnosis, finding, report, edit, misread or Mistake, or
    named ``kind`` (``missing``) before it is in mechanics/mistakes.py."""
    made: dict[str, str] = {}
    for path in (ROOT / "src" / "fbdcheck").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            for kind in kinds_made_at(node, named=path.name == "mistakes.py"):
                made[kind] = f"{path.name}:{node.lineno}"
    assert {"sign", "icr_misuse", "missing_coriolis", "diagram", "extra_couple"} <= set(made)
    assert not {k: at for k, at in made.items() if k not in REGISTRY}


@pytest.mark.parametrize(
    "problem",
    ["unbalanced-wheel", "bead-rotating-hoop", "torque-free-axisymmetric", "driven-wheel"],
)
def test_every_kind_the_mechanics_makes_has_words(problem):
    from fbdcheck.load import read_problem_file
    from fbdcheck.mechanics import build_model, derive
    from fbdcheck.scene import build_scene

    mech = derive(build_model(build_scene(read_problem_file(PROBLEMS / f"{problem}.yaml"))))
    for row, eq in enumerate(mech.reference):
        for m in candidate_mistakes(mech.model, mech.reduction, mech.reference, row):
            assert REGISTRY[m.kind].words is not None, m.kind
            d = describe(m, eq)
            assert d.kind == m.kind and not d.message.startswith(f"{m.kind} in ")


@pytest.mark.parametrize(
    "problem",
    ["unbalanced-wheel", "bead-rotating-hoop", "spinning-top", "disk-on-moving-plank"],
)
def test_a_mistake_of_several_equations_reads_whole_without_its_term(problem):
    """An answer names a mistake that edits several equations without the term of the one it
    was made from (feedback.explanations.explain_answer): its words must still read, with no
    empty place where the term was ("missing from the equations of bead:  (the 2·ω …")."""
    from dataclasses import replace

    from fbdcheck.load import read_problem_file
    from fbdcheck.mechanics import build_model, derive
    from fbdcheck.scene import build_scene

    mech = derive(build_model(build_scene(read_problem_file(PROBLEMS / f"{problem}.yaml"))))
    seen = set()
    for row, eq in enumerate(mech.reference):
        for m in candidate_mistakes(mech.model, mech.reduction, mech.reference, row):
            if not m.also:
                continue
            seen.add(m.kind)
            message = describe(replace(m, correct=None), eq).message
            assert "  " not in message and ": (" not in message and ":;" not in message, message
            assert not message.rstrip().endswith((":", "is", "of")), message
    assert seen  # each scene has a mistake of several equations
