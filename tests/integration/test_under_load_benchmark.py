"""benchmarks/under_load.py's wrong files: each equation's right side negated, nothing else."""

from __future__ import annotations

from tests.support import PROBLEMS
from tests.support.benchmarks import benchmark

under_load = benchmark("under_load")


def test_negated_changes_only_the_equations():
    text = (PROBLEMS / "rod-pinned.yaml").read_text()
    out = under_load.negated(text)
    changed = [(a, b) for a, b in zip(text.splitlines(), out.splitlines(), strict=True) if a != b]
    assert changed
    for before, after in changed:
        lhs, rhs = before.split(" = ", 1)
        assert after == f"{lhs} = -({rhs})"


def test_a_negated_problem_has_wrong_equations(check_yaml):
    text = under_load.negated((PROBLEMS / "rod-pinned.yaml").read_text())
    verdicts = [e.verdict for e in check_yaml(text).equations]
    assert "wrong" in verdicts and "correct" not in verdicts
