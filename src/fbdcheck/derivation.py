"""One file read, its scene built and its reference equations derived: a
:class:`~fbdcheck.verdicts.Judge` ready to judge equations (or the located errors).

>>> result, judge = derive_file("problems/yo-yo.yaml", 5.0, "0", "exact")
>>> (result.title, judge is not None)
('Yo-yo falling as its string unwinds from a fixed ceiling', True)
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .deadline import DEFAULT_BUDGET, OutOfTime, limit, step_limit
from .load import InputInvalid, OutOfTimeError, SourceError, read_problem_file
from .mechanics import build_model, derive
from .results import FileResult, KeyInvalid
from .scene import build_scene
from .verdicts import Judge
from .verdicts.judge import DEFAULT_TIME_LIMIT

DERIVATION_TIME_FACTOR = 4  # the scene's derivation may take this many per-equation limits


def derive_file(
    path: str | Path, time_limit: float, seed: str, mode: str, partial: bool = False
) -> tuple[FileResult, Judge | None]:
    """Read, build and derive one file: its result so far and its judge (None if invalid).

    With ``partial`` (grading against a key), a force or couple that has errors is left out
    of the scene and its errors are the result's: the rest is judged as usual.
    """
    result = FileResult(str(path))
    try:
        scene = build_scene(read_problem_file(path), partial)
        result.title = scene.title
        result.student = scene.student.text if scene.student is not None else ""
        with step_limit(DERIVATION_TIME_FACTOR * time_limit, "deriving the reference"):
            model = build_model(scene, partial)
            mech = derive(model, partial)
            result.errors = list(model.dropped)
            judge = Judge(mech, seed=seed, time_limit=time_limit, mode=mode)
    except InputInvalid as exc:
        result.status, result.errors = "invalid", exc.errors
        return result, None
    except OutOfTime as exc:
        result.status, result.errors = "invalid", too_large(exc)
        return result, None
    return result, judge


def too_large(reason: BaseException) -> list[SourceError]:
    """The error of a file whose reading or derivation ran out of time."""
    return [OutOfTimeError(1, 1, f"{reason}; the scene is too large to check")]


@dataclass
class Key:
    """An instructor's key, derived once: the true scene a submission is graded against."""

    path: str
    judge: Judge


def load_key(
    path: str | Path,
    time_limit: float = DEFAULT_TIME_LIMIT,
    seed: str = "0",
    mode: str = "exact",
    budget: float | None = DEFAULT_BUDGET,
) -> Key:
    """Derive a key once (raises :class:`KeyInvalid`), to grade any number of submissions."""
    try:
        with limit(budget, "checking the key"):
            result, judge = derive_file(path, time_limit, seed, mode)
    except OutOfTime as exc:  # a repeated alarm after derive_file gave up: the key is too large
        result, judge = FileResult(str(path), status="invalid", errors=too_large(exc)), None
    if judge is None:
        raise KeyInvalid(result)
    model = judge.mech.model  # a key's own equations and answers must read, every one
    parsed = [*model.equations, *(p for pair in model.answers for p in pair)]
    if errors := [p.error for p in parsed if p.error is not None]:
        raise KeyInvalid(FileResult(str(path), status="invalid", errors=errors))
    return Key(str(path), judge)
