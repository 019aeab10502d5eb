"""The feedback as plain text, for an LMS that shows it as it is (PrairieLearn's ``message``
and ``output``, each shown in a ``<pre>``).

It is what :func:`outputs.feedback_markdown` says — the score, each rubric part's
points, the parts that could not be read, the diagram against the key, each equation's
verdict and message, the answers — with no Markdown and no HTML: the LMS escapes the
text itself (PrairieLearn passes it through ``ansi2html``, which escapes ``&``, ``<``
and ``>``), so an entity or a backslash here would be shown as typed.

What a student wrote (names, titles, equations, the names in messages) goes through
:func:`one_line` first: line breaks, control characters (``ESC``, which ``ansi2html``
reads as colours and links; ``CR``, which it reads as "overwrite the line") and
invisible format characters (bidirectional overrides) become a space or nothing, and
runs of blanks one space. So a student's text stays inside its own line and cannot forge
another. Every line is at most :data:`WIDTH` characters, with no trailing blank: a long
line is wrapped, its continuation indented deeper than any line of the structure.
"""

from __future__ import annotations

import re
import textwrap
import unicodedata

from ..results import further_diagnoses, undetermined_message
from .outputs import number

WIDTH = 100
HANG = 4  # a wrapped line's continuation, beyond its own indent
MARK = {"matches": "✓", "combination": "✓", "correct": "✓", "vacuous": "·", "undecided": "?"}

_BLANKS = re.compile(r"\s+")


def one_line(text: object) -> str:
    """``text`` on one line: controls and line breaks as spaces, format characters
    dropped, blanks collapsed.

    >>> one_line("F\\r\\n  2. ✓ forged\\x1b[32m  \\u202eok")
    'F 2. ✓ forged [32m ok'
    """
    kept = []
    for ch in str(text):
        kind = unicodedata.category(ch)
        if kind in ("Cc", "Zl", "Zp"):
            kept.append(" ")
        elif kind not in ("Cf", "Cs"):
            kept.append(ch)
    return _BLANKS.sub(" ", "".join(kept)).strip()


def wrapped(text: str, indent: int = 0) -> list[str]:
    """``text`` (already one line) as lines of at most :data:`WIDTH` characters."""
    lead = " " * indent
    wrapper = textwrap.TextWrapper(
        width=WIDTH,
        initial_indent=lead,
        subsequent_indent=lead + " " * HANG,
        break_long_words=True,
        break_on_hyphens=False,
    )
    return wrapper.wrap(text) or [""]


class Text:
    """Lines being written: each added piece is wrapped; sections are set apart."""

    def __init__(self) -> None:
        self.lines: list[str] = []

    def add(self, text: str, indent: int = 0) -> None:
        self.lines += wrapped(text, indent)

    def section(self, title: str) -> None:
        if self.lines and self.lines[-1]:
            self.lines.append("")
        self.lines.append(title)

    def text(self) -> str:
        return "\n".join(line.rstrip() for line in self.lines).strip("\n") + "\n"


def score_line(record: dict) -> str:
    """``Score: 12 / 14 points``, or ``Not graded:`` and why."""
    if record["status"] == "ungradable":
        return f"Not graded: {one_line(record['reason'])}"
    return f"Score: {number(record['score'])} / {number(record['max'])} points"


def feedback_text(record: dict) -> str:
    """The whole feedback of one record: the score, who, the points of each part, then
    what ``fbdcheck check`` says of the file."""
    out, doc = Text(), record.get("result")
    out.add(score_line(record))
    out.add(f"Student: {one_line(record['student'])}")
    if doc and doc.get("title"):
        out.add(one_line(doc["title"]))
    if record.get("note"):
        out.add(f"({one_line(record['note'])})")
    parts = [
        (name, points, record.get("part_max", {}).get(name, 0.0))
        for name, points in record["parts"].items()
    ]
    if parts:
        out.section("Points")
        for name, points, most in parts:
            if points or most:  # "extra forces" 0 / 0 says nothing
                out.add(f"{number(points)} / {number(most)}  {one_line(name)}", 2)
    if doc:
        document_text(doc, out, titled=False)
    return out.text()


def document_text(doc: dict, out: Text, titled: bool = True) -> None:
    """One file's report (a ``fbdcheck check`` JSON document) added to ``out`` (its title
    first, if ``titled``)."""
    if titled and doc.get("title"):
        out.section(one_line(doc["title"]))
    if doc["errors"]:
        out.section("Could not be read (these parts earned nothing)")
        for e in doc["errors"]:
            out.add(f"line {e['line']}, column {e['column']}: {one_line(e['message'])}", 2)
    for p in doc.get("problems", []):
        out.add(one_line(p))
    if doc.get("dof"):
        _dof_text(doc["dof"], out)
    key = doc.get("key")
    if key:
        out.section("Diagram against the key")
        for d in key["diagram"]:
            out.add(f"✗ {one_line(d['message'])}", 2)
        if not key["diagram"]:
            out.add("✓ the same forces and couples as the key's", 2)
    _equations_text(doc, out)
    _answers_text(doc, out)


def _dof_text(dof: dict, out: Text) -> None:
    """The DOF count (unknowns against equations), in three lines."""
    out.section("Degrees of freedom (unknowns against equations)")
    out.add(
        f"coordinates {dof['coordinates']}, constraints {dof['constraints']}, "
        f"degrees of freedom {dof['dof']}",
        2,
    )
    unknowns = one_line(", ".join(dof["unknowns"]))
    out.add(f"unknowns ({len(dof['unknowns'])}): {unknowns}", 2)
    squares = "yes" if dof["squares_away"] else "no"
    out.add(
        f"equations available {dof['equations_available']} (enough equations: {squares}); "
        f"you need {dof.get('needed', dof['equations_needed'])}",
        2,
    )
    if dof.get("indeterminate"):
        out.add(f"statically indeterminate: {one_line(', '.join(dof['indeterminate']))}", 2)


def _equations_text(doc: dict, out: Text) -> None:
    """Each equation: its mark, text and line, then its verdict and message; what is left
    undetermined."""
    if doc["equations"]:
        out.section("Equations")
    for e in doc["equations"]:
        mark = MARK.get(e["verdict"], "✗")
        out.add(f"{e['index']}. {mark} {one_line(e['text'])}   (line {e['line']})", 2)
        out.add(one_line(e["message"]), 7)
        found = [(d["kind"], d["message"]) for d in e["diagnosis"]]
        for label, kind, said in further_diagnoses(e["message"], found):
            label = label if kind == "reference" else f"{label} ({one_line(kind)})"
            out.add(f"{label}: {one_line(said)}", 7)
    if doc.get("undetermined"):
        numbered = [(e["index"], e["verdict"]) for e in doc["equations"]]
        out.add(one_line(undetermined_message(doc["undetermined"], numbered)), 2)


def _answers_text(doc: dict, out: Text) -> None:
    """Each answer with its verdict, the expected value when wrong, and its diagnosis."""
    if doc["answers"]:
        out.section("Answers")
    for a in doc["answers"]:
        mark = MARK.get(a["verdict"], "✗")
        said = (
            f"{mark} {one_line(a['quantity'])} = {one_line(a['given'])}: {one_line(a['verdict'])}"
        )
        if a["verdict"] != "correct" and a["expected"]:
            said += f"; expected {one_line(a['expected'])}"
        if a.get("message"):
            said += f" ({one_line(a['message'])})"
        out.add(said, 2)
        for d in a.get("diagnosis", []):
            out.add(one_line(d["message"]), 6)
