"""Issue 19: each slip a newcomer makes, written into a real file and checked from the
command line, is reported at its line and column with what to write instead (the
table in docs/format.md, "Common slips"). Each slip is one edit of a correct file; the
unedited file passes, so the message is the slip's."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from fbdcheck.cli import main
from fbdcheck.grading.plaintext import Text, document_text
from tests.support import problem_text

CORRECT = problem_text("block-rough-incline")

SLIPS = [
    # (what, the text replaced, its replacement, where the error is: that text, then the
    #  part of it the column points at, and what the message says)
    (
        "a tab to indent",
        "  block: {mass: m",
        "\tblock: {mass: m",
        "\tblock",
        "\t",
        "a tab character at column 1: YAML indents with spaces, not tabs",
    ),
    (
        "a value in given:",
        "g: m/s^2,",
        "g: 9.81,",
        "9.81",
        "9.81",
        "write g: {unit: m/s^2, value: 9.81}",
    ),
    (
        "dots for a derivative",
        "m*x'' = m*g",
        "m*xdd = m*g",
        "xdd",
        "xdd",
        "did you mean x''?",
    ),
    ("_ddot", "m*x'' = m*g", "m*x_ddot = m*g", "x_ddot", "x_ddot", "did you mean x''?"),
    ("a Unicode dot", "m*x'' = m*g", "m*\u1e8d = m*g", "\u1e8d", "\u1e8d", "did you mean x''?"),
    ("names run together", "N = m*g*cos", "N = mg*cos", "mg*cos", "mg", "did you mean m*g?"),
    (
        "Greek glued to a function",
        "N = m*g*cos(beta)",
        "N = m*g*cos\u03b2",
        "cos\u03b2",
        "cos\u03b2",
        "undeclared name 'cos\u03b2'; did you mean cos(\u03b2)?",
    ),
    (
        "a name glued to a function",
        "N = m*g*cos(beta)",
        "N = m*g*cosbeta",
        "cosbeta",
        "cosbeta",
        "did you mean cos(beta)? (a function's argument goes in parentheses)",
    ),
    (
        "a misspelt top-level key",
        "forces:",
        "forcess:",
        "forcess:",
        "forcess",
        "unknown key 'forcess' in the problem; did you mean 'forces'?",
    ),
    (
        "a force on a body that does not exist",
        "normal:   {body: block",
        "normal:   {body: blok",
        "blok",
        "blok",
        "body 'blok' is not a declared body; did you mean 'block'?",
    ),
    (
        "two '=' in an equation",
        "N = m*g*cos(beta)",
        "N = m*g*cos(beta) = m*g*cos(beta)",
        ") = m",
        "=",
        "write them as 2 items, - N = m*g*cos(beta), - m*g*cos(beta) = m*g*cos(beta)",
    ),
    (
        "a Greek name declared twice",
        "beta: rad,",
        "beta: rad, \u03b2: rad,",
        "\u03b2: rad",
        "\u03b2",
        "'\u03b2' and 'beta' are the same name, beta",
    ),
    ("x\" for x''", "m*x'' = m*g", 'm*x" = m*g', '"', '"', "write x'' (two single quotes"),
    (
        "brackets for a function's argument",
        "N = m*g*cos(beta)",
        "N = m*g*cos[beta]",
        "[",
        "[",
        "write cos(...): a function's argument goes in parentheses",
    ),
    (
        "a colon for =",
        "  - N = m*g*cos(beta)",
        "  - N: m*g*cos(beta)",
        "N: m",
        "N",
        "write - N = m*g*cos(beta) (a colon after a name",
    ),
    (
        "on: for body:",
        "normal:   {body: block",
        "normal:   {on: block",
        "on:",
        "on",
        "unknown key 'on' in force 'normal'; did you mean 'body'?",
    ),
    (
        "a misspelt key, reported once",
        "vector: [0, N]",
        "vectr: [0, N]",
        "vectr",
        "vectr",
        "unknown key 'vectr' in force 'normal'; did you mean 'vector'?",
    ),
    (
        "a body without mass:",
        "block: {mass: m, center: C}",
        "block: {center: C}",
        "block: {center",
        "block",
        "body 'block' has no mass: write block: {mass: m, center: C, ...}",
    ),
]


def check(tmp_path, text: str):
    path = tmp_path / "hw.yaml"
    path.write_text(text, encoding="utf-8")
    return CliRunner().invoke(main, ["check", str(path), "--width", "200"])


def test_the_unedited_file_passes(tmp_path):
    assert check(tmp_path, CORRECT).exit_code == 0


@pytest.mark.parametrize(
    ("old", "new", "around", "at", "said"), [s[1:] for s in SLIPS], ids=[s[0] for s in SLIPS]
)
def test_a_slip_is_located_and_says_what_to_write(tmp_path, old, new, around, at, said):
    assert CORRECT.count(old) >= 1
    text = CORRECT.replace(old, new, 1)
    result = check(tmp_path, text)
    assert result.exit_code != 0
    start = text.index(new) + new.index(around) + around.index(at)
    line = text.count("\n", 0, start) + 1
    column = start - (text.rfind("\n", 0, start) + 1) + 1
    located = [ln for ln in result.output.splitlines() if f"hw.yaml:{line}:{column}: " in ln]
    assert located, result.output
    assert said in located[0]
    # once, not again at everything that names it (an equation's row may repeat it), and
    # nothing else located: the one slip is the one error
    assert sum(said in ln for ln in result.output.splitlines() if "hw.yaml:" in ln) == 1
    assert len([ln for ln in result.output.splitlines() if "hw.yaml:" in ln]) == 1, result.output


def test_a_greek_letter_declares_the_same_name_as_its_spelling(tmp_path):
    """`given: {β: rad}` and `sin(β)`, or `sin(beta)`: one name, and the file passes."""
    text = CORRECT.replace("beta: rad", "\u03b2: rad").replace("sin(beta)", "sin(\u03b2)", 1)
    assert check(tmp_path, text).exit_code == 0
    assert check(tmp_path, CORRECT.replace("beta: rad", "\u03b2: rad")).exit_code == 0


def test_a_file_with_no_equations_is_not_a_pass(tmp_path):
    text = CORRECT.split("equations:")[0] + "equations:\n"
    result = check(tmp_path, text)
    assert result.exit_code == 1
    assert "no equations yet: write your 2 independent equations of motion" in result.output
    # answers alone are work to check: no complaint about equations
    alone = CORRECT.split("equations:")[0] + "answers:\n  x'': g*(sin(beta) - mu*cos(beta))\n"
    assert "no equations yet" not in check(tmp_path, alone).output


def test_a_weight_drawn_twice_is_named_not_blamed_on_a_correct_equation(tmp_path):
    """Issue 19 (a new student's trial): a weight: force and gravity: both, and the correct
    N = m*g*cos(beta) was told 'weight of block is missing … add its term g*m'."""
    gravity = "gravity: [g*sin(beta), -g*cos(beta)]\nunknowns: [N]"
    twice = CORRECT.replace("unknowns: [N]", gravity)
    result = check(tmp_path, twice)
    assert result.exit_code == 1
    assert "the weight of block is drawn twice: as the force 'weight' and by gravity:" in (
        result.output
    )
    once = twice.replace("  weight:   {body: block, vector: [m*g*sin(beta), -m*g*cos(beta)]}\n", "")
    assert check(tmp_path, once).exit_code == 0  # gravity: alone gives the one weight


def test_greek_point_and_body_names_are_the_names_they_spell(tmp_path):
    """Greek letters are spelt out in declarations, so references must be too (Π at: Π)."""
    text = CORRECT.replace("  C: [x, 0]", "  \u03a0: [x, 0]").replace("center: C", "center: \u03a0")
    text = text.replace("block", "\u03b4")  # a body named δ, forces on body: δ
    assert check(tmp_path, text).exit_code == 0
    path = tmp_path / "hw.yaml"
    result = CliRunner().invoke(
        main, ["draw", str(path), "-o", str(tmp_path / "f.svg"), "--at", "x=2"]
    )
    assert result.exit_code == 0, result.output


@pytest.mark.parametrize(
    ("new", "says"),
    [
        ("N = m*g*cos(beta", "equation 2 cannot be read yet; fix it, or an equation is missing"),
        ("N = m*g*sin(beta)", "equation 2 is not right yet; fix it, or an equation is missing"),
        ("0 = 0", "equation 2 is not right yet; fix it, or an equation is missing"),
    ],
)
def test_what_is_left_undetermined_points_at_the_equation_that_is_not_right(tmp_path, new, says):
    """A trial by a new student: an equation that could not be parsed, then "an equation is
    missing" — it was there. Every report says which of the student's is not right yet; with
    nothing written for it, that one is missing (the text, markdown, html and Gradescope's)."""
    text = CORRECT.replace("N = m*g*cos(beta)", new, 1)
    result = check(tmp_path, text)
    assert f"undetermined: {says}." in result.output
    for fmt in ("markdown", "html"):
        other = CliRunner().invoke(main, ["check", str(tmp_path / "hw.yaml"), "--format", fmt])
        assert says in other.output, fmt
    doc = json.loads(
        CliRunner().invoke(main, ["check", str(tmp_path / "hw.yaml"), "--format", "json"]).output
    )["files"][0]
    gradescope = Text()
    document_text(doc, gradescope)
    assert says in " ".join(gradescope.text().split())
    dropped = CORRECT.replace("  - N = m*g*cos(beta)\n", "", 1)
    assert dropped != CORRECT
    assert "undetermined: an equation is missing." in check(tmp_path, dropped).output


def test_a_state_as_an_answer_is_undecided_not_wrong_with_itself_expected(tmp_path):
    """A trial: `x': 2` read "wrong; expected x'" — the equations of motion say nothing of a
    rate or a position at an instant; docs/format.md says such an answer is undecided."""
    text = CORRECT.replace("answers:\n", "answers:\n  x': 2\n  x: 1\n", 1)
    result = check(tmp_path, text)
    assert "x' = 2: undecided (the equations of the scene do not determine x')" in result.output
    assert "x = 1: undecided" in result.output and "expected x" not in result.output
    assert result.exit_code == 1  # undecided is not a pass
