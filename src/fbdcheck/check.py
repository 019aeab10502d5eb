"""Run the pipeline on one file and collect a result that knows nothing of rendering.

``check_file("problems/rolling-disk-icr.yaml").status`` is ``"pass"``; the
reporters in :mod:`fbdcheck.report` turn results into text or JSON.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from .feedback import Diagnosis, explain, explain_answer, show
from .load import InputInvalid, SourceError, read_problem_file
from .mechanics import DegreesOfFreedom, Mechanics, build_model, derive
from .mechanics.interactions import third_law_mismatches
from .scene import build_scene
from .verdicts import CheckTimeout, Judge
from .verdicts import time_limit as verdict_time_limit
from .verdicts.judge import DEFAULT_TIME_LIMIT

DERIVATION_TIME_FACTOR = 4  # the scene's derivation may take this many per-equation limits


@dataclass
class EquationResult:
    index: int
    line: int
    text: str
    verdict: str
    target: str | None
    message: str
    diagnosis: list[Diagnosis] = field(default_factory=list)


@dataclass
class AnswerResult:
    quantity: str
    verdict: str
    expected: str | None
    given: str
    line: int
    message: str = ""
    diagnosis: list[Diagnosis] = field(default_factory=list)


@dataclass
class FileResult:
    path: str
    title: str = ""
    status: str = "pass"  # "pass", "fail", "invalid"
    errors: list[SourceError] = field(default_factory=list)
    dof: DegreesOfFreedom | None = None
    equations: list[EquationResult] = field(default_factory=list)
    answers: list[AnswerResult] = field(default_factory=list)
    undetermined: list[str] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)  # scene-level findings

    @property
    def exit_code(self) -> int:
        return {"pass": 0, "fail": 1, "invalid": 2}[self.status]


def check_file(
    path: str | Path, time_limit: float = DEFAULT_TIME_LIMIT, seed: str = "0", mode: str = "exact"
) -> FileResult:
    """Load, derive and judge one problem file."""
    result = FileResult(str(path))
    try:
        scene = build_scene(read_problem_file(path))
        result.title = scene.title
        with verdict_time_limit(DERIVATION_TIME_FACTOR * time_limit):
            model = build_model(scene)
            mech = derive(model)
            judge = Judge(mech, seed=seed, time_limit=time_limit, mode=mode)
    except InputInvalid as exc:
        result.status, result.errors = "invalid", exc.errors
        return result
    except CheckTimeout:
        limit = DERIVATION_TIME_FACTOR * time_limit
        message = f"deriving the reference took longer than {limit:g} s; the scene is too large"
        result.status, result.errors = "invalid", [SourceError(1, 1, message)]
        return result
    result.dof = mech.dof
    verdicts = [judge.equation(i, p) for i, p in enumerate(model.equations, start=1)]
    for v in verdicts:
        fb = explain(v, judge)
        result.equations.append(
            EquationResult(
                v.index,
                v.parsed.source.line,
                v.parsed.text,
                v.verdict,
                fb.target,
                fb.message,
                fb.diagnosis,
            )
        )
        if v.parsed.error is not None:
            result.errors.append(v.parsed.error)
    result.problems += unit_problems(mech)
    result.problems += third_law_mismatches(model)
    result.problems += [c.message for c in mech.contradictions]
    not_fixed = judge.reference_undetermined()
    if not_fixed and model.instant and not judge.reference_undetermined(instant=False):
        names = ", ".join(map(str, not_fixed))
        result.problems.append(
            f"at the given instant the equations lose rank: {names} cannot be determined "
            "there (a singular configuration), although they can in general"
        )
    elif not_fixed:
        names = ", ".join(map(str, not_fixed))
        result.problems.append(
            f"the diagram does not square away: the Newton–Euler equations of this scene "
            f"({mech.dof.newton_euler}) and its constraints leave {names} undetermined"
        )
    if model.equations:
        result.undetermined = [str(u) for u in judge.undetermined(verdicts)]
    for quantity, value in model.answers:
        a = judge.answer(quantity, value)
        result.answers.append(
            AnswerResult(
                quantity.text,
                a.verdict,
                show(a.expected) if a.expected is not None else None,
                value.text,
                value.source.line,
                a.reason,
                explain_answer(a, judge),
            )
        )
        if a.verdict == "unparsed":
            result.errors.append(quantity.error or value.error)  # type: ignore[arg-type]
    result.status = status_of(result)
    return result


def unit_problems(mech: Mechanics) -> list[str]:
    """Reference equations (and constraints) whose terms disagree in dimension: the units in
    given: or coordinates: are inconsistent with the scene."""
    out = []
    checks = [(r.label, r.lhs, r.rhs) for r in mech.reference]
    checks += [(f"the constraint {node.text!r}", e, 0) for node, e in mech.model.constraints]
    for label, lhs, rhs in checks:
        mismatch = mech.dimensions.equation(lhs, rhs)
        if mismatch is not None:
            out.append(f"units: in {label}, {mismatch}; check the units in given: and coordinates:")
    return out


def status_of(result: FileResult) -> str:
    if result.errors:
        return "invalid"
    mistakes = (
        any(e.verdict in ("wrong", "undecided") for e in result.equations)
        or any(a.verdict != "correct" for a in result.answers)
        or result.undetermined
        or result.problems
    )
    return "fail" if mistakes else "pass"
