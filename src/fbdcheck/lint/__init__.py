"""``fbdcheck lint``: every key in a problem set well posed and verified against itself.

>>> "invalid" in REGISTRY and not REGISTRY["invalid"].can_disable
True
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from pathlib import Path

from ..check import check_file
from ..deadline import OutOfTime, limit
from ..derivation import DEFAULT_BUDGET
from ..load import InputInvalid, NoFiles, find_files, read_problem_file
from ..watchdog import each_within
from .checks import REGISTRY, Context, FileFindings, Finding

CHECK_SHARE = 0.8  # of a file's budget, for check_file; the lint checks have the rest


def lint_file(
    path: str | Path,
    disable: frozenset[str] = frozenset(),
    mode: str = "exact",
    time_limit: float = 5.0,
    seed: str = "0",
    budget: float = DEFAULT_BUDGET,
) -> FileFindings:
    """Run every check not disabled (here, or by the file's ``lint: disable:``) on one key,
    all within ``budget`` seconds."""
    try:
        with limit(budget, "linting the file"):
            return _lint(path, disable, mode, time_limit, seed, budget)
    except OutOfTime as exc:
        return _stopped(path, exc)


def _stopped(path: str | Path, reason: BaseException) -> FileFindings:
    out = FileFindings(str(path), checks=["invalid"])
    out.findings.append(Finding("invalid", "error", 1, 1, f"{reason}; too large to lint"))
    return out


def lint_files(
    paths: Iterable[str | Path],
    disable: frozenset[str] = frozenset(),
    mode: str = "exact",
    time_limit: float = 5.0,
    seed: str = "0",
    budget: float = DEFAULT_BUDGET,
) -> Iterator[FileFindings]:
    """:func:`lint_file` for each path, each within its budget by construction."""
    options = {"disable": disable, "mode": mode, "time_limit": time_limit, "seed": seed}
    return each_within(lint_file, paths, budget, _stopped, **options)


def _lint(
    path: str | Path,
    disable: frozenset[str],
    mode: str,
    time_limit: float,
    seed: str,
    budget: float,
) -> FileFindings:
    # the check gets most of the budget, so that its report is kept for the lint checks
    check_budget = CHECK_SHARE * budget
    result = check_file(path, time_limit=time_limit, seed=seed, mode=mode, budget=check_budget)
    try:  # a pipe or a device: check_file has refused it, and reading it would block
        text = Path(path).read_text(encoding="utf-8") if Path(path).is_file() else ""
    except (OSError, UnicodeDecodeError):
        text = ""
    scene = result.model.scene if result.model is not None else None
    tree = None
    if scene is not None:  # the located tree, for checks that look at the text's names
        try:
            tree = read_problem_file(path)
        except InputInvalid:
            pass
    ctx = Context(str(path), text, result, tree, scene)
    silenced = set(disable) | ({s.text for s in scene.lint_disable} if scene else set())
    out = FileFindings(str(path))
    for check in REGISTRY.values():
        if check.id in silenced and check.can_disable:
            continue
        if result.errors and check.id != "invalid":
            out.skipped.append(check.id)  # an invalid file: only its errors, located
            continue
        out.checks.append(check.id)
        for line, column, message in check.run(ctx):
            out.findings.append(Finding(check.id, check.level, line, column, message))
    out.findings.sort(key=lambda f: (f.line, f.column, f.check))
    return out


def exit_code(files: list[FileFindings], strict: bool = False) -> int:
    """2 if a file cannot be checked, 1 if a check found an error (or, ``strict``, a
    warning), else 0 (docs/design.md §5)."""
    if any(f.check == "invalid" for ff in files for f in ff.findings):
        return 2
    failing = ("error", "warning") if strict else ("error",)
    return int(any(f.level in failing for ff in files for f in ff.findings))


__all__ = [
    "REGISTRY",
    "FileFindings",
    "Finding",
    "NoFiles",
    "exit_code",
    "find_files",
    "lint_file",
    "lint_files",
]
