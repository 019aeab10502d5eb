"""The codebase keeps its shape: the pipeline imports one way (docs/design.md §6), the core
never imports click or rich, and no function or class grows past what one reads at once.

A module may import its own stage and earlier ones only. Imports inside functions count
too (they are how the CLI stays quick), and so do ``TYPE_CHECKING`` imports.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from tests.support import ROOT

PACKAGE = ROOT / "src" / "fbdcheck"

STAGES = [
    # infrastructure any stage may use
    ("fbdcheck", "fbdcheck.deadline", "fbdcheck.watchdog", "fbdcheck.markup", "fbdcheck.names"),
    ("fbdcheck.load",),
    ("fbdcheck.scene", "fbdcheck.schema", "fbdcheck.starters"),
    ("fbdcheck.expressions", "fbdcheck.field"),
    ("fbdcheck.mechanics",),
    ("fbdcheck.verdicts",),
    ("fbdcheck.feedback",),
    ("fbdcheck.results", "fbdcheck.derivation"),
    ("fbdcheck.key",),
    ("fbdcheck.check",),
    ("fbdcheck.drawing",),
    ("fbdcheck.report", "fbdcheck.lint"),
    ("fbdcheck.grading",),
    ("fbdcheck.config", "fbdcheck.cli", "fbdcheck.cli_grade", "fbdcheck.__main__"),
]
"""The pipeline in order: load → scene → expressions → mechanics → verdicts → feedback →
results/derivation → key → check → drawing → report/lint → grading → cli."""

INTERFACE = ("click", "rich")
INTERFACE_STAGES = (
    "fbdcheck.report",
    "fbdcheck.lint",
    "fbdcheck.grading",
    "fbdcheck.cli",
    "fbdcheck.cli_grade",
)
"""Only the reporters (rich text), the linter's text format, the grader's progress and the
command line talk to a terminal."""

MAX_FUNCTION_LINES = 60
MAX_CLASS_LINES = 300


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def stage_of(module: str) -> int:
    """The index of the stage ``module`` belongs to (the longest matching prefix)."""
    best, length = None, -1
    for index, prefixes in enumerate(STAGES):
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and len(prefix) > length:
                best, length = index, len(prefix)
    assert best is not None, f"{module} is in no stage: add it to STAGES"
    return best


def imports(path: Path) -> list[tuple[int, str]]:
    """Every module ``path`` imports (absolute names), with the line it does so."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    here = module_name(path).split(".")
    package = here if path.name == "__init__.py" else here[:-1]
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = package[: len(package) - node.level + 1] if node.level else []
            name = ".".join([*base, *([node.module] if node.module else [])])
            if node.module is None:  # from . import x: each x is a module or a name
                out += [(node.lineno, f"{name}.{alias.name}") for alias in node.names]
            else:
                out.append((node.lineno, name))
    return out


SOURCES = sorted(PACKAGE.rglob("*.py"))


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_a_module_imports_only_its_own_and_earlier_stages(path):
    mine = stage_of(module_name(path))
    later = [
        f"line {line}: {name}"
        for line, name in imports(path)
        if name.startswith("fbdcheck") and stage_of(_known(name)) > mine
    ]
    assert not later, f"{module_name(path)} imports later stages: {later}"


def _known(name: str) -> str:
    """The module an imported name lives in (``fbdcheck.key.compare.OWN_WRONG`` → its
    module), for names imported with ``from . import name``."""
    while name.count(".") and not (
        (PACKAGE.parent / Path(*name.split("."))).with_suffix(".py").exists()
        or (PACKAGE.parent / Path(*name.split("."))).is_dir()
    ):
        name = name.rsplit(".", 1)[0]
    return name


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_the_core_never_talks_to_a_terminal(path):
    module = module_name(path)
    if any(module == s or module.startswith(s + ".") for s in INTERFACE_STAGES):
        return
    used = [name for _, name in imports(path) if name.split(".")[0] in INTERFACE]
    assert not used, f"{module} imports {used}"


def test_the_stage_table_catches_a_backward_import(tmp_path):
    assert stage_of("fbdcheck.mechanics.model") < stage_of("fbdcheck.verdicts.judge")
    assert stage_of("fbdcheck.schema") == stage_of("fbdcheck.scene.objects")
    assert stage_of("fbdcheck.key.compare") > stage_of("fbdcheck.results")
    with pytest.raises(AssertionError, match="in no stage"):
        stage_of("fbdcheck_other.thing")


def sizes(path: Path) -> list[tuple[str, int, str]]:
    """(kind, lines, name) of every function and class in ``path``."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            out.append(("function", node.end_lineno - node.lineno + 1, node.name))
        elif isinstance(node, ast.ClassDef):
            out.append(("class", node.end_lineno - node.lineno + 1, node.name))
    return out


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_functions_and_classes_stay_readable(path):
    limits = {"function": MAX_FUNCTION_LINES, "class": MAX_CLASS_LINES}
    too_long = [
        f"{kind} {name}: {lines} lines" for kind, lines, name in sizes(path) if lines > limits[kind]
    ]
    assert not too_long, f"{path.relative_to(PACKAGE)}: split {too_long}"
