"""Grade a class: every submission against one key, in isolation, in parallel, reproducibly.

The key is derived once, in the parent; each submission is checked in a forked
child (grading.isolation) that inherits it. Records are plain JSON, sorted by
student, so the outputs are byte-identical across runs and across ``-j``.
Unchanged submissions are taken from the result store.
"""

from __future__ import annotations

import functools
import time
from collections import Counter
from collections.abc import Callable, Iterable
from dataclasses import asdict, dataclass, field
from html import escape
from pathlib import Path
from typing import TYPE_CHECKING, SupportsFloat

from .. import __version__
from ..deadline import DEFAULT_BUDGET, DEFAULT_TIME_LIMIT
from ..feedback.levels import HINT, Levels
from ..feedback.wording import describe
from ..load import InputInvalid, OutOfTimeError, read_problem_file
from ..report.html import file_page
from ..report.jsondoc import file_document
from ..report.levels import at_level
from ..results import FileResult, KeyInvalid, ProblemKind
from ..scene import Scene, build_scene
from .images import Diagram, draw_diagram
from .isolation import Limits, run_isolated
from .layouts import claimed_name, folded
from .rubric import Rubric, part_names, read_rubric, rubric_from, score
from .spool import Records, RecordSpool
from .store import ResultStore, code_fingerprint, digest, storable
from .submissions import Submission, SubmissionRefused, read_submission

if TYPE_CHECKING:  # the derivation is imported where a submission is graded, not before
    from ..derivation import Key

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
    images: bool = False  # draw each graded submission's diagram (an answer's "svg")
    feedback: Levels | None = None  # --feedback: what students are shown (None: the key's)

    def digest(self) -> str:
        return digest(
            self.mode,
            self.seed,
            repr(self.time_limit),
            repr(self.budget),
            str(self.html),
            str(self.images),
            self.feedback.digest() if self.feedback is not None else "",
        )


def rounded(x: SupportsFloat) -> float:
    """A score for the outputs, to 6 decimals: the same fraction always prints the same."""
    return round(float(x), 6)


@dataclass(frozen=True)
class KeySummary:
    """What the gradebooks need of a derived key: its columns and its points. Stored
    (``ResultStore.put_summary``), so that a regrade served wholly from the store does not
    derive the key at all."""

    columns: list[str]
    max: float
    warnings: list[str] = field(default_factory=list)  # the key's own equations found wrong


@dataclass
class Grader:
    """A key with its rubric, ready to grade any number of submissions. The key is derived
    when a submission needs it (:attr:`key`): not at all for a regrade whose records are
    all stored."""

    key_path: str
    key_bytes: bytes
    rubric: Rubric
    options: Options
    rubric_bytes: bytes | None = None  # a rubric file's bytes (None: from the key)
    title: str = ""  # the key's title
    summary: KeySummary | None = None
    derived: Key | None = None
    levels: Levels = HINT  # what students are shown: --feedback, else the key's, else hint

    @classmethod
    def load(
        cls,
        key_path: str | Path,
        options: Options,
        rubric_path: str | Path | None = None,
        store: ResultStore | None = None,
    ) -> Grader:
        """Read the key and the rubric (:class:`KeyInvalid`, ``InputInvalid``), and derive
        the key unless ``store`` has its summary from an earlier run of this very code (a
        regrade served wholly from the store then never derives it)."""
        scene = _key_scene(key_path)
        rubric = read_rubric(rubric_path) if rubric_path is not None else rubric_from(scene.rubric)
        rubric_bytes = Path(rubric_path).read_bytes() if rubric_path is not None else None
        key_bytes = Path(key_path).read_bytes()
        grader = cls(str(key_path), key_bytes, rubric, options, rubric_bytes, scene.title)
        grader.levels = feedback_levels(options, scene)
        grader.summary = store.summary(grader.key_digest()) if store is not None else None
        grader.key_summary()  # derives the key unless the store knew it; graded() stores it
        return grader

    @property
    def key(self) -> Key:
        """The derived key (derived on first use, its candidate mistakes made then too)."""
        if self.derived is None:
            from ..derivation import load_key

            o = self.options
            self.derived = load_key(self.key_path, o.time_limit, o.seed, o.mode, o.budget)
            self.warm()
        return self.derived

    def key_digest(self) -> str:
        """Everything the key's summary depends on: its bytes, the rubric, the code."""
        return digest("key", self.key_bytes, self.rubric.digest(), code_fingerprint())

    def summarize(self) -> KeySummary:
        """The key's columns and points, from the derived key."""
        r, model, reference = self.rubric, self.key.judge.mech.model, self.key.judge.mech.reference
        forces = len(model.forces) + len(model.couples)
        most = (
            r.force * forces + r.dof + r.equation * len(reference) + r.answer * len(model.answers)
        )
        warnings = key_warnings(self.key_path, self.options)
        return KeySummary(part_names(self.key), rounded(most), warnings)

    def warm(self) -> None:
        """Make and word the key's candidate mistakes once, before forking, so that every
        child inherits them instead of making them again."""
        reference = self.key.judge.mech.reference
        for i in range(len(reference)):
            for mistake, _, _ in self.key.judge.candidates(i):
                describe(mistake, reference[i])

    def key_summary(self) -> KeySummary:
        """The key's columns and points: stored, or made once from the derived key."""
        if self.summary is None:
            self.summary = self.summarize()
        return self.summary

    @property
    def columns(self) -> list[str]:
        return self.key_summary().columns

    def max_score(self) -> float:
        return self.key_summary().max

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
            self.levels.digest(),  # the outputs show this level: another is another record
        )

    def grade_one(self, submission: Submission, source: str | None = None) -> dict:
        """Check one submission against the key and score it (run in a child process).

        ``source`` is the file to read when it is a copy of ``submission.path`` (a
        cluster worker's); the record names the original either way.
        """
        from ..check import check_file

        o, started = self.options, time.monotonic()
        path = source or submission.path
        result = check_file(path, o.time_limit, o.seed, o.mode, key=self.key, budget=o.budget)
        result.path = PATH
        shown = at_level(result, self.levels)  # what the student sees; scored on the whole
        doc = file_document(shown)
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
        left = o.limits.seconds - (time.monotonic() - started)  # before the hard limit
        marks = shown.key.marks if shown.key is not None else []  # at the student's level
        picture = draw_diagram(result.model, left, marks) if o.images else Diagram()
        cut_short = any(p.kind is ProblemKind.INCOMPLETE for p in result.problems)
        undecided = any(e.verdict == "undecided" for e in result.equations) or any(
            a.verdict == "undecided" for a in result.answers
        )
        return {
            # only complete results are stored (a picture left out for time is not)
            "complete": not (cut_short or undecided or picture.late),
            **({"html": file_page(shown, picture.svg, HEADING)} if o.html else {}),
            "kinds": sorted(diagnosis_kinds(result)),  # for the class summary, at any level
            **picture.fields(),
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
            "max": answer.get("max", self.max_score()),
            "parts": answer.get("parts", {}),
            "part_max": answer.get("part_max", {}),
            "format_errors": answer.get("format_errors", []),
            "result": answer.get("result"),
        }
        if "kinds" in answer:
            record["kinds"] = answer["kinds"]
        if record["result"] is not None:
            record["result"] = {**record["result"], "path": submission.path}
        if "svg" in answer:  # the diagram (Options.images)
            record["svg"] = answer["svg"]
        if "html" in answer:
            heading = f"<h1>{escape(record['student'])}</h1>"
            html = answer["html"].replace(f"<h1>{HEADING}</h1>", heading, 1)
            record["html"] = html.replace(PATH, escape(submission.path))
        return record


Task = tuple[int, Submission, str]
"""A submission to grade: its index, itself, its key in the store."""
Runner = Callable[["Grader", list[Task]], Iterable[tuple[Task, dict]]]
"""Grades tasks, yielding ``(task, answer)`` as each is done: :func:`run_here`, or the
cluster's (``cluster.on_cluster``)."""


def run_here(grader: Grader, todo: list[Task]) -> Iterable[tuple[Task, dict]]:
    """Each task in a forked worker of this machine (``-j`` of them), the key derived (and
    its candidate mistakes made) before they fork."""
    if not todo:
        return []
    grader.key  # noqa: B018 -- derived here, once, for every worker to inherit
    work = functools.partial(_grade_task, grader)  # picklable, for spawned workers
    return run_isolated(todo, work, grader.options.jobs, grader.options.limits)


def graded(
    grader: Grader,
    submissions: list[Submission],
    store: ResultStore | None = None,
    progress: Progress | None = None,
    fresh: bool = False,
    runner: Runner = run_here,
) -> Records:
    """Every submission's record, sorted by student, kept on disk (:class:`Records`; close
    it, or use it in ``with``); from the store where unchanged (``fresh``: everything
    checked again, and the store updated).

    A submission refused (a link leading outside, a FIFO, a file over the size limit, one
    that cannot be read) is an ungradable record; no file is read past the limit.
    """
    spool = RecordSpool()
    try:
        return _graded(grader, submissions, spool, store, progress, fresh, runner)
    except BaseException:
        spool.close()
        raise


def _graded(
    grader: Grader,
    submissions: list[Submission],
    spool: RecordSpool,
    store: ResultStore | None,
    progress: Progress | None,
    fresh: bool,
    runner: Runner,
) -> Records:
    """:func:`graded`, its records put in ``spool``."""
    todo = []
    for i, s in enumerate(submissions):
        try:
            if s.refused:
                raise SubmissionRefused(s.refused)
            key = grader.store_key(s, read_submission(s.path))
        except SubmissionRefused as exc:
            spool.put(i, grader.record(s, {"ungradable": str(exc)}))
            continue
        stored = store.get(key) if store is not None and not fresh else None
        if stored is not None:
            spool.put(i, grader.record(s, stored))
        else:
            todo.append((i, s, key))
    if progress:
        progress(len(spool), len(submissions))
    for (i, s, key), answer in runner(grader, todo):
        spool.put(i, grader.record(s, answer))
        if store is not None and storable(answer):
            store.put(key, answer)
        if progress:
            progress(len(spool), len(submissions))
    if store is not None and grader.derived is not None and grader.summary is not None:
        store.put_summary(grader.key_digest(), grader.summary)  # a regrade need not derive
    identities = [spool.identity(i) for i in range(len(submissions))]
    return spool.records(assign_identities(identities, submissions), _with_identity)


def grade(
    grader: Grader,
    submissions: list[Submission],
    store: ResultStore | None = None,
    progress: Progress | None = None,
    fresh: bool = False,
    runner: Runner = run_here,
) -> list[dict]:
    """:func:`graded`, in memory: a list of every record."""
    with graded(grader, submissions, store, progress, fresh, runner) as records:
        return list(records)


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
    for r, s in zip(records, submissions, strict=True):  # a claim as a name reads: no
        if r["student"] != s.student:  # controls, one-spaced (a layout's name is as it is)
            r["student"] = claimed_name(r["student"]) or s.student
    layout = Counter(folded(s.student) for s in submissions)
    claims = Counter(
        folded(r["student"])
        for r, s in zip(records, submissions, strict=True)
        if r["student"] != s.student
    )
    named: list[dict] = []
    for r, s in zip(records, submissions, strict=True):
        claim = r["student"]
        if claim == s.student:
            named.append(r)
        elif s.named_by_lms:  # the LMS says who submitted it: the file cannot say otherwise
            note = f"the file's student: {claim!r} is not used (the LMS names it {s.student!r})"
            named.append(_renamed(r, s.student, note))
        elif layout[folded(claim)] or claims[folded(claim)] > 1:
            # the same words whoever else has the name: a note tells no one who submitted
            note = (
                f"the file's student: {claim!r} is not used (a name the layout or another "
                f"file gives, in any case or spacing); the layout names it {s.student!r}"
            )
            named.append(_renamed(r, s.student, note))
        else:
            note = f"named by the file's student: field (the layout gives {s.student!r})"
            named.append({**r, "note": _joined(r, note)})
    # names the layout gives several submissions (a glob's hw3), or that read alike (José
    # in two Unicode forms, "smith john" and "smithjohn"): each with its LMS id or path
    count = Counter(folded(r["student"]) for r in named)
    ids = Counter((folded(r["student"]), r.get("id", "")) for r in named)
    used = {r["student"] for r in named if count[folded(r["student"])] == 1}
    for i in sorted(range(len(named)), key=lambda i: named[i]["path"]):
        r = named[i]
        alike = count[folded(r["student"])]
        if alike > 1:
            own = r.get("id") if ids[folded(r["student"]), r.get("id", "")] == 1 else None
            label = own or r["path"]  # two Canvas users of one login: smithjohn (12345)
            name, k = f"{r['student']} ({label})", 1
            while name in used:  # only a name made up to clash, or one path given twice
                k += 1
                name = f"{r['student']} ({label}) #{k}"
            used.add(name)
            named[i] = _renamed(r, name, f"{alike} submissions are named {r['student']!r} or alike")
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


def key_warnings(key_path: str, options: Options) -> list[str]:
    """What is wrong in a key by its own diagram: its equations and answers checked as a
    student's are (an instructor's slip grades every student by the diagram regardless,
    but should be told). Checked apart from the derived key, whose judge is pickled for
    spawned workers as it is."""
    from ..check import check_file

    o = options
    result = check_file(key_path, o.time_limit, o.seed, o.mode, budget=o.budget)
    out = [
        f"the key's equation {e.index} (line {e.line}) is {e.verdict} by its own diagram: {e.text}"
        for e in result.equations
        if e.verdict in ("wrong", "vacuous")
    ]
    out += [
        f"the key's answer {a.quantity} (line {a.line}) is wrong by its own diagram: {a.given}"
        for a in result.answers
        if a.verdict == "wrong"
    ]
    return out


def _renamed(record: dict, student: str, note: str) -> dict:
    """The record under another name, with the note why."""
    return {**record, "student": student, "note": _joined(record, note)}


def _with_identity(record: dict, identity: dict) -> dict:
    """A spooled record with the identity :func:`assign_identities` gave it (its page's
    heading too, if it was renamed)."""
    named = record | identity
    if "html" in record and identity["student"] != record["student"]:
        old, new = escape(record["student"]), escape(identity["student"])
        named["html"] = record["html"].replace(f"<h1>{old}</h1>", f"<h1>{new}</h1>", 1)
    return named


def _joined(record: dict, note: str) -> str:
    return "; ".join(filter(None, [record.get("note", ""), note]))


def feedback_levels(options: Options, key: Scene) -> Levels:
    """What students are shown: ``--feedback`` (every part), else the key's ``feedback:``
    (a part it does not name: hint), else hint."""
    if options.feedback is not None:
        return options.feedback
    if key.feedback is not None:
        return Levels.read(key.feedback, default=HINT.equations)
    return HINT


def diagnosis_kinds(result: FileResult) -> set[str]:
    """The kinds of every diagnosis in a result (its equations, its answers, its diagram
    against the key), but the expected equation."""
    kinds = {d.kind for e in result.equations for d in e.diagnosis}
    kinds |= {d.kind for a in result.answers for d in a.diagnosis}
    kinds |= {d.kind for d in result.key.diagram} if result.key is not None else set()
    return kinds - {"reference"}


def _key_scene(path: str | Path) -> Scene:
    """The key's scene (its title and rubric), read without deriving anything."""
    try:
        return build_scene(read_problem_file(path))
    except InputInvalid as exc:
        raise KeyInvalid(FileResult(str(path), status="invalid", errors=exc.errors)) from None


def _grade_task(grader: Grader, task: tuple) -> dict:
    """One ``(index, submission, store key)`` task of :func:`grade`, in a worker."""
    return grader.grade_one(task[1])
