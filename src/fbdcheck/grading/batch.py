"""Grade a class: every submission against one key, in isolation, in parallel, reproducibly.

The key is derived once, in the parent; each submission is checked in a forked
child (grading.isolation) that inherits it. Records are plain JSON, sorted by
student, so the outputs are byte-identical across runs and across ``-j``.
Unchanged submissions are taken from the result store.
"""

from __future__ import annotations

import functools
from collections import Counter
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from html import escape
from pathlib import Path
from typing import SupportsFloat

from .. import __version__
from ..check import check_file
from ..derivation import DEFAULT_BUDGET, Key, load_key
from ..feedback.wording import describe
from ..load import OutOfTimeError
from ..report.html import file_page
from ..report.jsondoc import file_document
from ..results import ProblemKind
from ..verdicts.judge import DEFAULT_TIME_LIMIT
from .isolation import Limits, run_isolated
from .rubric import Rubric, part_names, read_rubric, rubric_from, score
from .store import ResultStore, code_fingerprint, digest, storable
from .submissions import Submission, SubmissionRefused, read_submission

Progress = Callable[[int, int], None]
# what a child writes for the student and the path; record() puts the submission's own
# in their place, so a stored answer (the same bytes as another student's) names the right one
HEADING = "fbdcheck-student-heading"
PATH = "fbdcheck-submission-path"


@dataclass
class Options:
    mode: str = "exact"
    seed: str = "0"
    time_limit: float = DEFAULT_TIME_LIMIT  # per equation
    budget: float = DEFAULT_BUDGET  # per submission, inside the child (a report, not a kill)
    limits: Limits = field(default_factory=Limits)  # per submission
    jobs: int = 1
    html: bool = False  # make each student's HTML report too

    def digest(self) -> str:
        return digest(
            self.mode, self.seed, repr(self.time_limit), repr(self.budget), str(self.html)
        )


def rounded(x: SupportsFloat) -> float:
    """A score for the outputs, to 6 decimals: the same fraction always prints the same."""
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
        key = load_key(key_path, options.time_limit, options.seed, options.mode, options.budget)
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

    def store_key(self, submission: Submission, data: bytes) -> str:
        """The store's key of one submission: who and where it is, its bytes, and everything
        its grade depends on (key, rubric, options, the code)."""
        return digest(
            submission.path,
            submission.student,
            data,
            self.key_bytes,
            self.rubric.digest(),
            __version__,
            code_fingerprint(),
            self.options.digest(),
        )

    def grade_one(self, submission: Submission, source: str | None = None) -> dict:
        """Check one submission against the key and score it (run in a child process).

        ``source`` is the file to read when it is a copy of ``submission.path`` (a
        cluster worker's); the record names the original either way.
        """
        o = self.options
        path = source or submission.path
        result = check_file(path, o.time_limit, o.seed, o.mode, key=self.key, budget=o.budget)
        result.path = PATH
        doc = file_document(result)
        errors = [f"line {e.line}, column {e.column}: {e.message}" for e in result.errors]
        if result.model is None:  # not readable as a scene: nothing to give credit for
            answer = {"ungradable": "; ".join(errors), "result": doc}
            if not any(isinstance(e, OutOfTimeError) for e in result.errors):
                answer["format_errors"] = errors  # what the file says: stored (not a limit)
            return answer
        if result.key is None:  # the budget ran out before the diagrams were compared
            reason = "; ".join(result.problems) or "the diagram was not compared with the key"
            return {"ungradable": reason, "result": doc}
        s = score(result, self.key, self.rubric)
        html = {"html": file_page(result, heading=HEADING)}
        cut_short = any(p.kind is ProblemKind.INCOMPLETE for p in result.problems)
        undecided = any(e.verdict == "undecided" for e in result.equations) or any(
            a.verdict == "undecided" for a in result.answers
        )
        return {
            "complete": not (cut_short or undecided),  # only complete results are stored
            **(html if o.html else {}),
            "student": result.student,
            "errors": errors,  # the parts that earned nothing because they could not be read
            "score": rounded(s.total),
            "max": rounded(s.max),
            "parts": {p.name: rounded(p.points) for p in s.parts},
            "part_max": {p.name: rounded(p.max) for p in s.parts},
            "result": doc,
        }

    def record(self, submission: Submission, answer: dict) -> dict:
        """A gradebook record: the answer of a child (or the reason there is none)."""
        record = {
            "student": answer.get("student") or submission.student,
            "path": submission.path,
            "status": "ungradable" if "ungradable" in answer else "graded",
            "reason": answer.get("ungradable") or "; ".join(answer.get("errors", [])),
            "note": "",  # how the student was named, where the file's own claim was not taken
            "score": answer.get("score", 0.0),
            "max": answer.get("max", rounded(self.max_score())),
            "parts": answer.get("parts", {}),
            "part_max": answer.get("part_max", {}),
            "format_errors": answer.get("format_errors", []),
            "result": answer.get("result"),
        }
        if record["result"] is not None:
            record["result"] = {**record["result"], "path": submission.path}
        if "html" in answer:
            heading = f"<h1>{escape(record['student'])}</h1>"
            html = answer["html"].replace(f"<h1>{HEADING}</h1>", heading, 1)
            record["html"] = html.replace(PATH, escape(submission.path))
        return record

    def max_score(self):
        r, model = self.rubric, self.key.judge.mech.model
        forces = len(model.forces) + len(model.couples)
        return (
            r.force * forces
            + r.dof
            + r.equation * len(self.key.judge.mech.reference)
            + r.answer * len(model.answers)
        )


def screen(
    grader: Grader, submissions: list[Submission]
) -> tuple[dict[int, dict], dict[int, bytes]]:
    """Read what may be read: the records of the submissions refused (a link leading
    outside, a FIFO, a file over the size limit, one that cannot be read), by index, and
    the bytes of the others. No file is read past the limit."""
    refused: dict[int, dict] = {}
    data: dict[int, bytes] = {}
    for i, s in enumerate(submissions):
        try:
            if s.refused:
                raise SubmissionRefused(s.refused)
            data[i] = read_submission(s.path)
        except SubmissionRefused as exc:
            refused[i] = grader.record(s, {"ungradable": str(exc)})
    return refused, data


def grade(
    grader: Grader,
    submissions: list[Submission],
    store: ResultStore | None = None,
    progress: Progress | None = None,
    fresh: bool = False,
) -> list[dict]:
    """Every submission's record, sorted by student; from the store where unchanged
    (``fresh``: everything checked again, and the store updated)."""
    records, contents = screen(grader, submissions)
    todo: list[tuple[int, Submission, str]] = []
    for i, data in contents.items():
        s = submissions[i]
        key = grader.store_key(s, data)
        stored = store.get(key) if store is not None and not fresh else None
        if stored is not None:
            records[i] = grader.record(s, stored)
        else:
            todo.append((i, s, key))
    done = len(records)
    if progress:
        progress(done, len(submissions))
    work = functools.partial(_grade_task, grader)  # picklable, for spawned workers
    for (i, s, key), answer in run_isolated(todo, work, grader.options.jobs, grader.options.limits):
        records[i] = grader.record(s, answer)
        if store is not None and storable(answer):
            store.put(key, answer)
        done += 1
        if progress:
            progress(done, len(submissions))
    return assign_identities([records[i] for i in range(len(submissions))], submissions)


def assign_identities(records: list[dict], submissions: list[Submission]) -> list[dict]:
    """The records with one identity each, sorted by student (``records[i]`` is
    ``submissions[i]``'s).

    The layout (folder or file name) names each submission. A ``student:`` field in the
    file renames it, unless the layout gives that name to another submission or another
    file claims it too: then the row keeps its layout name and its ``note`` says so.
    Submissions the layout names alike (a glob's ``hw3``) are told apart by their LMS ids
    where those differ, else by their paths. Each record gets what the layout knows of its
    submission (:func:`layout_fields`).
    """
    records = [layout_fields(r, s) for r, s in zip(records, submissions, strict=True)]
    layout = Counter(s.student for s in submissions)
    claims = Counter(
        r["student"] for r, s in zip(records, submissions, strict=True) if r["student"] != s.student
    )
    named: list[dict] = []
    for r, s in zip(records, submissions, strict=True):
        claim = r["student"]
        if claim == s.student:
            named.append(r)
        elif layout[claim] or claims[claim] > 1:
            whose = "the layout gives it to another submission"
            if not layout[claim]:
                whose = "another submission claims it too"
            note = f"the file's student: {claim!r} is not used ({whose})"
            named.append(_renamed(r, s.student, note))
        else:
            note = f"named by the file's student: field (the layout gives {s.student!r})"
            named.append({**r, "note": _joined(r, note)})
    # names the layout gives several submissions (a glob's hw3): each with its path
    count = Counter(r["student"] for r in named)
    ids = Counter((r["student"], r.get("id", "")) for r in named)
    used = {name for name, n in count.items() if n == 1}
    for i in sorted(range(len(named)), key=lambda i: named[i]["path"]):
        r = named[i]
        if count[r["student"]] > 1:
            own = r.get("id") if ids[r["student"], r.get("id", "")] == 1 else None
            label = own or r["path"]  # two Canvas users of one login: smithjohn (12345)
            name, k = f"{r['student']} ({label})", 1
            while name in used:  # only a name made up to clash, or one path given twice
                k += 1
                name = f"{r['student']} ({label}) #{k}"
            used.add(name)
            named[i] = _renamed(
                r, name, f"{count[r['student']]} submissions are named {r['student']!r}"
            )
    return sorted(named, key=lambda r: (r["student"], r["path"]))


def layout_fields(record: dict, submission: Submission) -> dict:
    """The record with what the layout knows of its submission: how its file or name was
    chosen (its ``note``), the LMS's ``id`` of the student (``id_kind`` ``canvas``: the
    Canvas user id; ``gradescope``: the SIDs, joined by ``, `` for a group) and the
    ``submitters`` Gradescope's metadata names."""
    extra: dict = {}
    if submission.note:
        extra["note"] = _joined(record, submission.note)
    sids = [p.sid for p in submission.submitters if p.sid]
    if submission.canvas_id:
        extra.update(id=submission.canvas_id, id_kind="canvas")
    elif sids:
        extra.update(id=", ".join(sids), id_kind="gradescope")
    if submission.submitters:
        extra["submitters"] = [asdict(p) for p in submission.submitters]
    return {**record, **extra} if extra else record


def _renamed(record: dict, student: str, note: str) -> dict:
    """The record under another name, with the note why (its page's heading too)."""
    renamed = {**record, "student": student, "note": _joined(record, note)}
    if "html" in record:
        old, new = escape(record["student"]), escape(student)
        renamed["html"] = record["html"].replace(f"<h1>{old}</h1>", f"<h1>{new}</h1>", 1)
    return renamed


def _joined(record: dict, note: str) -> str:
    return "; ".join(filter(None, [record.get("note", ""), note]))


def _grade_task(grader: Grader, task: tuple) -> dict:
    """One ``(index, submission, store key)`` task of :func:`grade`, in a worker."""
    return grader.grade_one(task[1])
