"""A step's own deadline, told apart from an outer one by ``with limit(...) as mine``, must be
bound before the ``try``: ``limit`` raises at once when an outer deadline has already passed,
before ``as`` binds, and the handler then read an unbound name (found by CI: the scene fuzzer's
seed 63 under load, an ``UnboundLocalError`` in the answers' mistake search)."""

from __future__ import annotations

import ast

import pytest

from fbdcheck.deadline import OutOfTime, limit, step_limit
from tests.architecture.test_layers import PACKAGE, SOURCES


def unbound_handlers(tree: ast.AST) -> list[tuple[int, str]]:
    """(line, name) of each ``except`` that reads a ``with ... as name`` of its ``try`` body
    where no assignment to that name comes before the ``try`` in the same function."""
    out = []
    for func in ast.walk(tree):
        if not isinstance(func, ast.FunctionDef | ast.AsyncFunctionDef):
            continue
        for node in ast.walk(func):
            if not isinstance(node, ast.Try):
                continue
            bound = {
                item.optional_vars.id
                for stmt in node.body
                if isinstance(stmt, ast.With)
                for item in stmt.items
                if isinstance(item.optional_vars, ast.Name)
            }
            before = {
                t.id
                for stmt in ast.walk(func)
                if isinstance(stmt, ast.Assign) and stmt.lineno < node.lineno
                for t in stmt.targets
                if isinstance(t, ast.Name)
            }
            for handler in node.handlers:
                read = {n.id for n in ast.walk(handler) if isinstance(n, ast.Name)}
                out += [(handler.lineno, name) for name in sorted((bound & read) - before)]
    return out


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_a_deadline_told_apart_in_a_handler_is_bound_before_its_try(path):
    found = unbound_handlers(ast.parse(path.read_text(encoding="utf-8")))
    assert not found, f"{path.relative_to(PACKAGE)}: bind before the try: {found}"


def test_the_check_finds_the_pattern_and_the_pattern_fails():
    bad = ast.parse(
        "def f():\n    try:\n        with g() as d:\n            pass\n"
        "    except E as exc:\n        if exc.deadline is not d:\n            raise\n"
    )
    assert unbound_handlers(bad) == [(5, "d")]
    with pytest.raises(OutOfTime), limit(1e-9, "outer"):  # passed: the inner raises at entry
        import time

        time.sleep(0.01)
        with step_limit(5, "inner") as inner:  # noqa: F841
            pass
