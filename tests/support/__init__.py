"""What the tests share: where the repository's files are, and the shipped problems.

The benchmark scripts the tests reuse are loaded by :mod:`tests.support.benchmarks`;
generated scenes come from :mod:`tests.support.scene_generator`.
"""

from __future__ import annotations

import os
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PROBLEMS = ROOT / "problems"

PROFILE = os.environ.get("HYPOTHESIS_PROFILE", "dev")
"""``dev`` (the default: quick) or ``ci`` (everything, as .ci/run runs it)."""


def problem_text(name: str) -> str:
    return (PROBLEMS / f"{name}.yaml").read_text()


def check_text(folder: Path, text: str, name: str = "problem.yaml"):
    """``text`` written to ``folder/name`` and checked (a FileResult)."""
    from fbdcheck.check import check_file

    path = folder / name
    path.write_text(text)
    return check_file(path)


def checked_against_key(folder: Path, key: Path, replacements: list[tuple[str, str]]):
    """A student's file — ``key``'s text with each ``(old, new)`` replaced (each must be
    there) — written to ``folder`` and checked against ``key`` (a FileResult)."""
    from fbdcheck.check import check_file
    from fbdcheck.derivation import load_key

    text = key.read_text()
    for old, new in replacements:
        assert old in text, old
        text = text.replace(old, new)
    path = folder / "submission.yaml"
    path.write_text(text)
    return check_file(path, key=load_key(key))


def answer_verdicts(result) -> dict[str, str]:
    """Each answer's verdict, by its quantity."""
    return {a.quantity: a.verdict for a in result.answers}


def thorough() -> bool:
    """Whether this run is the full one (``HYPOTHESIS_PROFILE=ci``)."""
    return PROFILE == "ci"


def sampled(items: list, every: int) -> list:
    """All of ``items`` in the full run; every ``every``-th (from the first) otherwise."""
    return list(items) if thorough() else list(items)[::every]


def candidates(path: Path) -> list:
    """Every candidate mistake (mechanics.mistakes) of every reference equation of a file."""
    from fbdcheck.load import read_problem_file
    from fbdcheck.mechanics import build_model, derive
    from fbdcheck.mechanics.mistakes import candidate_mistakes
    from fbdcheck.scene import build_scene

    mech = derive(build_model(build_scene(read_problem_file(path))))
    return [
        m
        for row in range(len(mech.reference))
        for m in candidate_mistakes(mech.model, mech.reduction, mech.reference, row)
    ]
