"""``fbdcheck grade``, the command-line side: options, the progress bar, the files."""

from __future__ import annotations

import os
import sys
from contextlib import nullcontext
from pathlib import Path

import click

from .feedback.levels import LEVELS, Levels
from .grading import (
    Grader,
    Limits,
    NoSubmissions,
    Options,
    ResultStore,
    Submission,
    find_submissions,
    layout_warnings,
    outputs,
)
from .grading.batch import Runner, graded, run_here
from .grading.gradebooks import GRADEBOOKS, Gradebook, UnknownGradebook, gradebook, json_lines
from .grading.layouts import FileChoice
from .grading.spool import Records
from .grading.store import default_store
from .load import InputInvalid
from .results import KeyInvalid


def run_grade(key: str, arguments: list[str], o: dict) -> int:
    """``fbdcheck grade KEY ARGUMENTS...`` with the options ``o`` (by parameter name):
    grade every submission and write the outputs; the exit status."""
    book = chosen_gradebook(o)
    path = store_path(o)
    with ResultStore(path) if Path(path).is_file() else nullcontext() as known:
        grader = load_grader(key, o, known)  # not derived if the store knows the key
    if grader is None:
        return 2
    for warning in grader.key_summary().warnings:  # graded by its diagram all the same
        click.echo(f"fbdcheck: warning: {warning}", err=True)
    named_by = "--file" if o.get("file") else "the rubric's file:"  # --file wins
    chosen = o.get("file") or grader.rubric.file
    choice = FileChoice(file=chosen, key_name=Path(key).name, named_by=named_by)
    try:
        submissions = find_submissions(
            arguments, {Path(key).resolve()}, choice, book.per_submission, one_document(book, o)
        )
    except NoSubmissions as exc:
        click.echo(f"fbdcheck: {exc}", err=True)
        return 2
    if not submissions:
        click.echo("fbdcheck: no submissions found (*.yaml, *.yml)", err=True)
        return 2
    if not one_document(book, o):  # -o results.json: one submission whatever it holds
        for warning in layout_warnings(arguments, {Path(key).resolve()}, book.per_submission):
            click.echo(f"fbdcheck: warning: {warning}", err=True)
    require_output(book, o["output"], len(submissions))  # before any grading
    with ResultStore(path) as store, grade_all(grader, submissions, o, store) as records:
        write_outputs(records, grader, o, len(submissions))
        graded = sum(r["status"] == "graded" for r in records.identities)
    click.echo(f"fbdcheck: {graded} of {len(records)} submissions graded", err=True)
    return 0


def feedback_options(o: dict) -> None:
    """``--feedback``: a level, or — as it was before levels — the folder of the feedback
    files when it names a path (``feedback/``, ``out/fb``, a folder that exists): then it
    is ``--feedback-dir``. Any other word is a usage error naming the levels."""
    from .scene import did_you_mean

    given = o.get("feedback")
    if given is None or given in LEVELS:
        return
    if o.get("feedback_dir") or not ("/" in given or os.sep in given or Path(given).is_dir()):
        raise click.UsageError(
            f"--feedback {given!r} is not one of {', '.join(LEVELS)}"
            + (
                did_you_mean(given.lower(), LEVELS)
                or " (the folder of feedback files is --feedback-dir DIR)"
            )
        )
    o["feedback_dir"], o["feedback"] = given, None


def load_grader(key: str, o: dict, store: ResultStore | None) -> Grader | None:
    """The key and the rubric, ready to grade; None (each error said) if either is unusable."""
    try:
        return Grader.load(key, grading_options(o), o["rubric_path"], store)
    except KeyInvalid as exc:
        for e in exc.result.errors:
            click.echo(f"fbdcheck: the key: {e.format(key)}", err=True)
    except InputInvalid as exc:  # the rubric: its file, or the key's rubric: section
        for e in exc.errors:
            click.echo(f"fbdcheck: the rubric: {e.format(o['rubric_path'] or key)}", err=True)
    except OSError as exc:
        click.echo(f"fbdcheck: {exc.filename}: {exc.strerror}", err=True)
    return None


def chosen_gradebook(o: dict) -> Gradebook:
    """The gradebook ``--format`` names; a usage error (exit 2) for a name not registered."""
    try:
        return gradebook(o["fmt"])
    except UnknownGradebook as exc:
        raise click.UsageError(str(exc)) from None


def one_document(book: Gradebook, o: dict) -> bool:
    """Whether ``-o`` names one LMS document (``results.json``): then a single folder given
    is one submission, whatever it holds (docs/grading.md, Submissions)."""
    output = o["output"]
    return (
        book.per_submission
        and bool(output)
        and Path(output).suffix.lower() == ".json"
        and (not Path(output).is_dir())
    )


def require_output(book: Gradebook, output: str | None, count: int) -> None:
    """A usage error (exit 2) for a per-submission gradebook of several submissions
    without ``-o FOLDER`` to hold their documents (nor one naming a file)."""
    if not book.per_submission or count <= 1:
        return
    if not output:
        raise click.UsageError(f"--format {book.name} with several submissions needs -o FOLDER")
    if Path(output).suffix.lower() == ".json" or Path(output).is_file():
        raise click.UsageError(
            f"--format {book.name}: -o {output} names a file, but there are {count} "
            "submissions: give a folder for their documents"
        )


def grading_options(o: dict) -> Options:
    """The grading options from the command line's."""
    return Options(
        mode=o["mode"],
        seed=o["seed"],
        time_limit=o["time_limit"],
        # the budget ends before the hard kill, so a slow submission still gets its report
        budget=min(
            o["budget"], max(o["submission_time_limit"] - 5, o["submission_time_limit"] * 0.75)
        ),
        limits=Limits(o["submission_time_limit"], o["memory_limit"]),
        jobs=o["jobs"] or os.cpu_count() or 1,
        html=bool(o["html"]),
        images=o.get("fmt") in ("prairielearn", "gradescope"),  # their results show the diagram
        feedback=Levels.every(o["feedback"]) if o.get("feedback") else None,
    )


def grade_all(
    grader: Grader, submissions: list[Submission], o: dict, store: ResultStore
) -> Records:
    """Every submission's record (on disk: close them), from the store where unchanged, the
    rest graded on the cluster or here; with a progress bar."""
    runner: Runner = run_here
    if o["scheduler"]:
        from .grading.cluster import on_cluster

        runner = on_cluster(o["scheduler"])
    with progress_bar(len(submissions)) as advance:
        return graded(grader, submissions, store, advance, o["fresh"], runner)


def names_folder(output: str) -> bool:
    """Whether ``-o`` names a folder: one that exists, or a path ending in a separator."""
    return Path(output).is_dir() or output.endswith(("/", os.sep))


def store_path(o: dict) -> str:
    """The result store: ``--store``, else beside ``-o`` (in it, for a folder of results),
    else in the user's cache folder — never the working directory."""
    if o["store"]:
        return o["store"]
    output = o["output"]
    folder = bool(output) and GRADEBOOKS[o["fmt"]].per_submission and names_folder(output)
    return str(default_store(output, folder))


class progress_bar:
    """A rich progress bar on stderr when it is a terminal; ``advance(done, total)``."""

    def __init__(self, total: int):
        self.total = total

    def __enter__(self):
        if not sys.stderr.isatty():  # a log or a pipe gets no bar (rich left a blank line)
            self.progress = None
            return lambda done, total: None
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

        self.progress = Progress(
            "grading",
            BarColumn(),
            MofNCompleteColumn(),
            TimeElapsedColumn(),
            console=Console(stderr=True),
            transient=True,
        )
        self.progress.start()
        self.task = self.progress.add_task("grading", total=self.total)
        return lambda done, total: self.progress.update(self.task, completed=done)

    def __exit__(self, *exc) -> None:
        if self.progress is not None:
            self.progress.stop()


def write_outputs(records: Records, grader: Grader, o: dict, count: int) -> None:
    """Every output asked for: the gradebook, JSON lines, feedback, the summary, HTML; each
    written as its records are read, one at a time."""
    names = outputs.file_names(records.students)  # one file per student
    write_gradebook(records, grader, o, names, count)
    if o["jsonl"]:
        outputs.write_atomic(o["jsonl"], json_lines(records))
    if o.get("feedback_dir"):
        for r in records:
            path = Path(o["feedback_dir"]) / (names[r["student"]] + ".md")
            outputs.write_atomic(path, outputs.feedback_markdown(r))
    if o["summary"]:
        s = outputs.summary(records)
        text = outputs.dump(s) if o["summary"].endswith(".json") else outputs.summary_markdown(s)
        outputs.write_atomic(o["summary"], text)
    if o["html"]:
        write_html(records, Path(o["html"]), names)


def write_gradebook(
    records: Records, grader: Grader, o: dict, names: dict[str, str], count: int
) -> None:
    """The ``--format`` gradebook to ``-o`` (stdout without): one file, or with several
    submissions a folder of one document each for a per-submission gradebook."""
    book, output = GRADEBOOKS[o["fmt"]], o["output"]
    if book.per_submission and count > 1:
        require_output(book, output, count)  # run_grade has checked; for direct callers
        for name, text in book.documents(records, grader.columns, names):
            outputs.write_atomic(Path(output) / name, text)
        return
    chunks = book.chunks(records, grader.columns, assignment_name(grader, o))
    if output and book.per_submission and names_folder(output):  # /autograder/results
        outputs.write_atomic(Path(output) / "results.json", chunks)
    elif output:
        outputs.write_atomic(output, chunks)
    else:
        sys.stdout.writelines(chunks)


def assignment_name(grader: Grader, o: dict) -> str:
    """The assignment a titled gradebook's column is named after: ``--assignment``, else
    the key's title, else its file name."""
    return o.get("assignment") or " ".join(grader.title.split()) or Path(grader.key_path).stem


def write_html(records: Records, folder: Path, names: dict[str, str]) -> None:
    """Each student's page (``STUDENT.html``) and the class page (``index.html``)."""
    from .report.html import class_page

    links = {}
    for r in records:
        name = names[r["student"]] + ".html"
        links[r["student"]] = name
        outputs.write_atomic(folder / name, r.get("html") or outputs.ungradable_page(r))
    page = class_page(outputs.summary(records), records, links)
    outputs.write_atomic(folder / "index.html", page)
