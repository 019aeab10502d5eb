"""Grade a class: every submission against one key, in isolation, in parallel, reproducibly.

The key is derived once, in the parent; each submission is checked in a forked
child (grading.isolation) that inherits it. Records are plain JSON, sorted by
student, so the outputs are byte-identical across runs and across ``-j``.
Unchanged submissions are taken from the result store.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from .. import __version__
from ..check import Key, check_file, load_key
from ..feedback.mistakes import describe
from ..report.html import file_page
from ..report.jsondoc import file_document
from ..verdicts.judge import DEFAULT_TIME_LIMIT
from .isolation import Limits, run_isolated
from .rubric import Rubric, part_names, read_rubric, rubric_from, score
from .store import ResultStore, digest
from .submissions import Submission

Progress = Callable[[int, int], None]


@dataclass
class Options:
    mode: str = "exact"
    seed: str = "0"
    time_limit: float = DEFAULT_TIME_LIMIT  # per equation
    limits: Limits = field(default_factory=Limits)  # per submission
    jobs: int = 1
    html: bool = False  # make each student's HTML report too

    def digest(self) -> str:
        return digest(self.mode, self.seed, repr(self.time_limit), str(self.html))


def exact(x) -> float:  # noqa: ANN001
    """A score for the outputs: rounded, so the same fraction always prints the same."""
    return round(float(x), 6)


@dataclass
class Grader:
    """A key with its rubric, ready to grade any number of submissions."""

    key: Key
    key_bytes: bytes
    rubric: Rubric
    options: Options
    rubric_bytes: bytes | None = None  # a rubric file's bytes (None: from the key)

    @classmethod
    def load(cls, key_path: str | Path, options: Options, rubric_path: str | Path | None = None):
        key = load_key(key_path, options.time_limit, options.seed, options.mode)
        if rubric_path is not None:
            rubric = read_rubric(rubric_path)
        else:
            rubric = rubric_from(key.judge.mech.model.scene.rubric)
        rubric_bytes = Path(rubric_path).read_bytes() if rubric_path is not None else None
        grader = cls(key, Path(key_path).read_bytes(), rubric, options, rubric_bytes)
        grader.warm()
        return grader

    def warm(self) -> None:
        """Make and word the key's candidate mistakes once, before forking, so that every
        child inherits them instead of making them again."""
        reference = self.key.judge.mech.reference
        for i in range(len(reference)):
            for mistake, _, _ in self.key.judge.candidates(i):
                describe(mistake, reference[i])

    @property
    def columns(self) -> list[str]:
        return part_names(self.key)

    def store_key(self, data: bytes) -> str:
        return digest(
            data, self.key_bytes, self.rubric.digest(), __version__, self.options.digest()
        )

    def grade_one(self, submission: Submission, source: str | None = None) -> dict:
        """Check one submission against the key and score it (run in a child process).

        ``source`` is the file to read when it is a copy of ``submission.path`` (a
        cluster worker's); the record names the original either way.
        """
        o = self.options
        result = check_file(source or submission.path, o.time_limit, o.seed, o.mode, key=self.key)
        result.path = submission.path
        doc = file_document(result)
        if result.status == "invalid":
            errors = [f"line {e.line}, column {e.column}: {e.message}" for e in result.errors]
            return {"ungradable": "; ".join(errors), "format_errors": errors, "result": doc}
        s = score(result, self.key, self.rubric)
        html = {"html": file_page(result, heading=result.student or submission.student)}
        return {
            **(html if o.html else {}),
            "student": result.student,
            "score": exact(s.total),
            "max": exact(s.max),
            "parts": {p.name: exact(p.points) for p in s.parts},
            "part_max": {p.name: exact(p.max) for p in s.parts},
            "result": doc,
        }

    def record(self, submission: Submission, answer: dict) -> dict:
        """A gradebook record: the answer of a child (or the reason there is none)."""
        record = {
            "student": answer.get("student") or submission.student,
            "path": submission.path,
            "status": "ungradable" if "ungradable" in answer else "graded",
            "reason": answer.get("ungradable", ""),
            "score": answer.get("score", 0.0),
            "max": answer.get("max", exact(self.max_score())),
            "parts": answer.get("parts", {}),
            "part_max": answer.get("part_max", {}),
            "format_errors": answer.get("format_errors", []),
            "result": answer.get("result"),
            **({"html": answer["html"]} if "html" in answer else {}),
        }
        return record

    def max_score(self):  # noqa: ANN201
        r, model = self.rubric, self.key.judge.mech.model
        forces = len(model.forces) + len(model.couples)
        return (
            r.force * forces
            + r.dof
            + r.equation * len(self.key.judge.mech.reference)
            + r.answer * len(model.answers)
        )


def grade(
    grader: Grader,
    submissions: list[Submission],
    store: ResultStore | None = None,
    progress: Progress | None = None,
    fresh: bool = False,
) -> list[dict]:
    """Every submission's record, sorted by student; from the store where unchanged
    (``fresh``: everything checked again, and the store updated)."""
    records: dict[int, dict] = {}
    todo: list[tuple[int, Submission, str]] = []
    for i, s in enumerate(submissions):
        try:
            data = Path(s.path).read_bytes()
        except OSError as exc:
            records[i] = grader.record(s, {"ungradable": f"cannot read the file: {exc.strerror}"})
            continue
        key = grader.store_key(data)
        stored = store.get(key) if store is not None and not fresh else None
        if stored is not None:
            records[i] = grader.record(s, stored)
        else:
            todo.append((i, s, key))
    done = len(records)
    if progress:
        progress(done, len(submissions))
    work = lambda task: grader.grade_one(task[1])  # noqa: E731
    for (i, s, key), answer in run_isolated(todo, work, grader.options.jobs, grader.options.limits):
        records[i] = grader.record(s, answer)
        if store is not None and not answer.get("ungradable", "").startswith("the time limit"):
            store.put(key, answer)
        done += 1
        if progress:
            progress(done, len(submissions))
    return sorted(records.values(), key=lambda r: (r["student"], r["path"]))
