"""A diagram with a force left out is the commonest wrong diagram; when what remains
cannot balance, its equations contradict each other and 0 = 1 lies in their span — so
every equation would be a "combination". Found by a new user (a cantilever drawn without
its wall couple passed with `Ay = 17*P`); this generator would have found it: every
shipped problem, each force that carries an unknown dropped in turn, and an equation of
the given quantities alone (true of no scene) must never be judged correct."""

from __future__ import annotations

import re

import pytest

from fbdcheck.check import check_file
from fbdcheck.load import read_problem_file
from tests.support import PROBLEMS

CORRECT = ("matches", "combination")


def dropped_variants(path) -> list[tuple[str, str]]:
    """(force, text) for each force line whose vector names an unknown, that line removed
    (its unknowns stay declared: the file's equations still use them)."""
    text = path.read_text()
    declared = read_problem_file(path).get("unknowns")
    names = [u.text for u in declared.items] if declared is not None else []
    out = []
    for line in text.splitlines(keepends=True):
        m = re.match(r"\s+(\w+):\s*\{body:.*vector: \[(.*)\]\}", line)
        if m and any(re.search(rf"\b{re.escape(u)}\b", m.group(2)) for u in names):
            out.append((m.group(1), text.replace(line, "")))
    return out


def nonsense(path) -> str:
    """An equation of the given quantities alone that no scene makes true."""
    given = read_problem_file(path).get("given")
    first = given.entries[0][0].text
    return f"  - {first} = 17*{first} + 3\n"


CASES = [
    (path.stem, force, text)
    for path in sorted(PROBLEMS.glob("*.yaml"))
    for force, text in dropped_variants(path)
]


@pytest.mark.parametrize(("problem", "force", "text"), CASES)
def test_a_diagram_with_a_force_left_out_never_accepts_nonsense(tmp_path, problem, force, text):
    path = tmp_path / f"{problem}.yaml"
    marker = "equations:\n"
    assert marker in text
    path.write_text(text.replace(marker, marker + nonsense(PROBLEMS / f"{problem}.yaml"), 1))
    result = check_file(path)
    assert result.status == "fail"
    first = result.equations[0]
    assert first.verdict not in CORRECT, (problem, force, first.verdict, first.message)
    if first.verdict == "undecided":  # only because the diagram contradicts itself, and said
        assert any("contradict each other" in p for p in result.problems), result.problems
    else:
        assert first.verdict == "wrong"


def test_the_generator_makes_cases_from_most_shipped_problems():
    assert len({problem for problem, _, _ in CASES}) >= 20
