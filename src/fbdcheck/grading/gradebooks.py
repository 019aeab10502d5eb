"""The gradebook formats of ``fbdcheck grade --format``, one :class:`Gradebook` each,
registered by name in :data:`GRADEBOOKS`.

A gradebook is a class file (the CSV, JSON lines) or one document per submission
(the LMS ``results.json``: with several submissions ``-o`` is a folder of them).
Every renderer is a function of the sorted records alone, so the same inputs give
byte-identical files. Adding a format is one more :class:`Gradebook` in
:data:`GRADEBOOKS` (and its renderer, here).
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass

from ..report.markdown import escape_text
from .images import LABEL, data_url, image_entry
from .outputs import cell, dump, feedback_markdown, number, part_max
from .plaintext import feedback_text, one_line, score_line, wrapped

Render = Callable[..., Iterable[str]]
"""``(records, rubric columns) -> the text of one file, in pieces`` (a class's gradebook is
written as it is made, one row at a time); a ``titled`` gradebook's takes the
assignment's name too."""
CANVAS_COLUMNS = ["Student", "ID", "SIS User ID", "SIS Login ID", "Section"]
"""The student columns Canvas's gradebook import reads, in its order."""
POINTS_POSSIBLE = "Points Possible"


class UnknownGradebook(ValueError):
    """A format name no gradebook is registered under."""


@dataclass(frozen=True)
class Gradebook:
    """One ``--format``: its name, a one-line help and how it is rendered."""

    name: str
    help: str
    render: Render  # a per-submission gradebook is given one record at a time
    per_submission: bool = False  # one document per submission (an LMS results.json)
    extension: str = ".json"  # of each submission's document in the -o folder
    titled: bool = False  # a column is named after the assignment (--assignment)

    def chunks(self, records: Iterable[dict], columns: list[str], assignment: str) -> Iterable[str]:
        """The gradebook of ``records``, in pieces; ``assignment`` names a titled one's
        column."""
        if self.titled:
            return self.render(records, columns, assignment)
        return self.render(records, columns)

    def text(
        self, records: Iterable[dict], columns: list[str], assignment: str = "fbdcheck"
    ) -> str:
        """The whole gradebook of ``records``."""
        return "".join(self.chunks(records, columns, assignment))

    def documents(
        self, records: Iterable[dict], columns: list[str], names: dict[str, str]
    ) -> Iterator[tuple[str, str]]:
        """``(file name, text)`` of each submission's document, named by ``names``
        (:func:`outputs.file_names`), one at a time."""
        for r in records:
            yield names[r["student"]] + self.extension, "".join(self.render([r], columns))


def csv_line(cells: list[str]) -> str:
    """One CSV row, as :mod:`csv` writes it."""
    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerow(cells)
    return out.getvalue()


def gradebook_csv(records: Iterable[dict], columns: list[str]) -> Iterator[str]:
    """One row per student: id, score, max, one column per rubric part, status, reason,
    note (how the student was named when the file's own ``student:`` was not taken)."""
    yield csv_line(
        [cell(c) for c in ["student", "score", "max", *columns, "status", "reason", "note"]]
    )
    for r in records:
        parts = [number(r["parts"][c]) if c in r["parts"] else "" for c in columns]
        texts = [cell(r[k]) for k in ("status", "reason")] + [cell(r.get("note", ""))]
        yield csv_line([cell(r["student"]), number(r["score"]), number(r["max"]), *parts, *texts])


def canvas_gradebook(
    records: Iterable[dict], columns: list[str], assignment: str = "fbdcheck"
) -> Iterator[str]:
    """Canvas's gradebook import: Student, ID (the Canvas user id), SIS User ID (a Gradescope
    SID), SIS Login ID, Section, then one column named after the assignment; a Points
    Possible row (the key's points); a row per student (per member of a group) with the
    score, empty for an ungradable submission (Canvas then leaves its grade as it is)."""
    yield csv_line([*CANVAS_COLUMNS, cell(assignment)])
    most = None
    for r in records:
        if most is None:
            most = r["max"]
            yield csv_line([POINTS_POSSIBLE, "", "", "", "", number(most)])
        score = number(r["score"]) if r["status"] == "graded" else ""
        canvas_id = r.get("id", "") if r.get("id_kind") == "canvas" else ""
        people = [(p["name"] or p["email"] or p["sid"], p["sid"]) for p in r.get("submitters", [])]
        for name, sid in people or [(r["student"], "")]:
            yield csv_line([cell(name), cell(canvas_id), cell(sid), "", "", score])
    if most is None:
        yield csv_line([POINTS_POSSIBLE, "", "", "", "", number(0)])


def json_lines(records: Iterable[dict], columns: list[str] | None = None) -> Iterator[str]:
    """One JSON record per line (``columns`` unused: every record has its parts)."""
    return (json.dumps(r, sort_keys=True, ensure_ascii=False) + "\n" for r in records)


def pictured_html(feedback: str, svg: str) -> str:
    """The feedback (its Markdown as HTML) under the student's diagram, as the HTML
    Gradescope renders: the picture a ``data:`` URL (Gradescope keeps no files)."""
    from ..markup import clean, escape
    from .markdown_html import markdown_html

    return (
        f'<p><img alt="{escape(LABEL)}" src="{data_url(svg)}" style="max-width:100%"></p>'
        f"{clean(markdown_html(feedback))}"
    )


def gradescope_results(record: dict) -> dict:
    """Gradescope's autograder ``results.json``: a score and one test per rubric part."""
    if record["status"] == "ungradable":
        return {
            "score": 0.0,
            "output": f"Your submission could not be graded: {escape_text(record['reason'])}",
            "output_format": "md",
            "tests": [],
        }
    tests = []
    doc = record["result"] or {}
    feedback = feedback_markdown(record)
    for i, (name, points) in enumerate(record["parts"].items(), start=1):
        most = part_max(record, name)
        tests.append(
            {
                "name": name,
                "number": str(i),
                "score": points,
                "max_score": most,
                "status": "passed" if points >= most else "failed",
                "visibility": "visible",
            }
        )
    shown = {"output": feedback, "output_format": "md"}
    if record.get("svg"):  # Gradescope shows an image only in HTML output, embedded
        shown = {"output": pictured_html(feedback, record["svg"]), "output_format": "html"}
    return {
        "score": record["score"],
        **shown,
        "visibility": "visible",
        "tests": tests,
        "extra_data": {"status": doc.get("status")},
    }


PRAIRIELEARN_MAX_BYTES = 1_000_000
"""PrairieLearn takes a ``results.json`` of at most 1 MB: past it, the document goes
without its picture."""


def prairielearn_results(record: dict) -> dict:
    """PrairieLearn's external grader ``results.json``: score in [0, 1]; ``message`` and
    ``output`` in plain text (PrairieLearn shows each in a ``<pre>``, escaped); the diagram
    in ``images`` (an SVG ``data:`` URL) when there is one. An unparsable file is not
    gradable (it costs no attempt) and says why in ``format_errors``."""
    message = "\n".join(wrapped(score_line(record))) + "\n"
    if record["status"] == "ungradable":
        errors = [one_line(e) for e in record.get("format_errors") or [record["reason"]]]
        return {"gradable": False, "format_errors": errors, "message": message}
    total = record["max"] or 1.0
    doc = {
        "gradable": True,
        "score": round(max(0.0, min(1.0, record["score"] / total)), 6),
        "message": message,
        "output": feedback_text(record),
        "tests": [
            {"name": name, "points": points, "max_points": part_max(record, name)}
            for name, points in record["parts"].items()
        ],
    }
    if record.get("svg"):
        pictured = {**doc, "images": [image_entry(record["svg"])]}
        if len(dump(pictured).encode("utf-8")) <= PRAIRIELEARN_MAX_BYTES:
            return pictured
    return doc


def one_document(make: Callable[[dict], dict]) -> Render:
    """A renderer of the JSON document ``make`` builds for one submission's record."""

    def render(records: list[dict], columns: list[str]) -> list[str]:
        (record,) = records
        return [dump(make(record))]

    return render


GRADEBOOKS: dict[str, Gradebook] = {
    book.name: book
    for book in (
        Gradebook("csv", "a CSV gradebook: one row per student", gradebook_csv),
        Gradebook("jsonl", "JSON lines: one record per student, with its report", json_lines),
        Gradebook(
            "canvas",
            "a CSV for Canvas's gradebook import: one assignment column (--assignment)",
            canvas_gradebook,
            titled=True,
        ),
        Gradebook(
            "gradescope",
            "Gradescope's autograder results.json",
            one_document(gradescope_results),
            per_submission=True,
        ),
        Gradebook(
            "prairielearn",
            "PrairieLearn's external grader results.json",
            one_document(prairielearn_results),
            per_submission=True,
        ),
    )
}


def gradebook(name: str) -> Gradebook:
    """The gradebook registered as ``name``, or :class:`UnknownGradebook` saying which are."""
    try:
        return GRADEBOOKS[name]
    except KeyError:
        known = ", ".join(sorted(GRADEBOOKS))
        raise UnknownGradebook(f"unknown gradebook format {name!r} (known: {known})") from None


def formats_help() -> str:
    """Each format with its help, for ``--format``'s help text."""
    several = " (with several submissions, -o is a folder of STUDENT.json)"
    return "; ".join(
        f"{b.name}: {b.help}{several if b.per_submission else ''}" for b in GRADEBOOKS.values()
    )
