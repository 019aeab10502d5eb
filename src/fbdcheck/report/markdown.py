"""The report as Markdown: what ``fbdcheck check`` says, for a feedback file or an LMS.

It renders the JSON document of a file (``jsondoc.file_document``), so a stored
grading record can be turned into feedback again without re-checking.

Everything in the document may come from a student (titles, paths, names in
messages, equations), so every piece of text goes through :func:`escape_text` (HTML
escaped, Markdown's punctuation backslash-escaped, one line) or :func:`code_span`
(a code span no backtick can close early): no student text becomes HTML, a link,
an image or a new block.
"""

from __future__ import annotations

import html
import re
from typing import TextIO

from ..results import FileResult, further_diagnoses, undetermined_message
from .jsondoc import file_document

MARK = {"matches": "✓", "combination": "✓", "correct": "✓", "vacuous": "·", "undecided": "?"}


# line breaks of every kind, and other control characters: one line of text
_BREAKS = re.compile(r"[\x00-\x08\x0a-\x1f\x7f\x85\u2028\u2029]")
# Markdown's punctuation that can start a link, an image, emphasis, code, a table cell
_PUNCTUATION = re.compile(r"[\\`*\[\]|~#!{}]")
# ``_`` opens or closes emphasis only next to a non-alphanumeric (``ΣF_x`` stays)
_UNDERSCORE = re.compile(r"(?<![^\W_])_|_(?![^\W_])")


def escape_text(text: object) -> str:
    """Student text as inline Markdown that renders as exactly that text: on one line,
    ``<``, ``>`` and ``&`` as entities, Markdown's punctuation backslash-escaped."""
    one_line = _BREAKS.sub(" ", str(text))
    escaped = _PUNCTUATION.sub(lambda m: "\\" + m.group(), html.escape(one_line, quote=False))
    return _UNDERSCORE.sub(r"\_", escaped)


def code_span(text: object) -> str:
    """Student text as an inline code span: fenced by more backticks than it holds, on
    one line (HTML inside a code span is shown, never rendered)."""
    one_line = _BREAKS.sub(" ", str(text))
    fence = "`" * (1 + max((len(run) for run in re.findall("`+", one_line)), default=0))
    pad = " " if one_line[:1] in ("`", " ") or one_line[-1:] in ("`", " ") else ""
    return f"{fence}{pad}{one_line or ' '}{pad}{fence}"


def markdown_document(doc: dict) -> str:
    """One file's report in Markdown."""
    out = _heading_md(doc)
    if doc.get("dof"):
        out += _dof_md(doc["dof"])
    for p in doc.get("problems", []):
        out.append(f"- **{escape_text(p)}**")
    key = doc.get("key")
    if key:
        out += ["## Diagram against the key", ""]
        out += [f"- ✗ {escape_text(d['message'])}" for d in key["diagram"]] or [
            "- ✓ the same as the key's"
        ]
        out.append("")
    out += _equations_md(doc) + _answers_md(doc)
    return "\n".join(out).rstrip() + "\n"


def _heading_md(doc: dict) -> list[str]:
    """The title, the path and status, and the file's errors."""
    out = [
        f"# {escape_text(doc.get('title') or doc['path'])}",
        "",
        f"{code_span(doc['path'])} — **{escape_text(doc['status'].upper())}**",
        "",
    ]
    for e in doc["errors"]:
        out.append(f"- line {e['line']}, column {e['column']}: {escape_text(e['message'])}")
    if doc["errors"]:
        out.append("")
    return out


def _dof_md(dof: dict) -> list[str]:
    """The DOF table: unknowns against equations."""
    return [
        "## Degrees of freedom (unknowns against equations)",
        "",
        "| | |",
        "|---|---|",
        f"| coordinates | {dof['coordinates']} |",
        f"| constraints | {dof['constraints']} |",
        f"| degrees of freedom | {dof['dof']} |",
        f"| unknowns | {escape_text(', '.join(dof['unknowns']))} |",
        f"| equations available | {dof['equations_available']} |",
        f"| enough equations | {'yes' if dof['squares_away'] else 'no'} |",
        *(
            [f"| statically indeterminate | {escape_text(', '.join(dof['indeterminate']))} |"]
            if dof.get("indeterminate")
            else []
        ),
        *(
            [f"| zero-force members | {escape_text(', '.join(dof['zero_force']))} |"]
            if dof.get("zero_force")
            else []
        ),
        f"| you need | {escape_text(dof.get('needed', dof['equations_needed']))} |",
        "",
    ]


def _equations_md(doc: dict) -> list[str]:
    """Each equation with its verdict and diagnosis; what is left undetermined."""
    out = ["## Equations", ""] if doc["equations"] else []
    for e in doc["equations"]:
        mark = MARK.get(e["verdict"], "✗")
        text, message = code_span(e["text"]), escape_text(e["message"])
        out.append(f"{e['index']}. {mark} {text} (line {e['line']}) — {message}")
        found = [(d["kind"], d["message"]) for d in e["diagnosis"]]
        for label, kind, said in further_diagnoses(e["message"], found):
            label = label if kind == "reference" else f"{label} ({kind})"
            out.append(f"    - {escape_text(label)}: {escape_text(said)}")
    if doc["equations"]:
        out.append("")
    if doc.get("undetermined"):
        numbered = [(e["index"], e["verdict"]) for e in doc["equations"]]
        out += [escape_text(undetermined_message(doc["undetermined"], numbered)), ""]
    return out


def _answers_md(doc: dict) -> list[str]:
    """Each answer with its verdict, the expected value when wrong, and its diagnosis."""
    out = ["## Answers", ""] if doc["answers"] else []
    for a in doc["answers"]:
        mark = MARK.get(a["verdict"], "✗")
        expected = (
            f"; expected {code_span(a['expected'])}"
            if a["verdict"] != "correct" and a["expected"]
            else ""
        )
        given = code_span(f"{a['quantity']} = {a['given']}")
        out.append(f"- {mark} {given}: {escape_text(a['verdict'])}{expected}")
        out += [f"    - {escape_text(d['message'])}" for d in a.get("diagnosis", [])]
    return out


def render_markdown(results: list[FileResult], stream: TextIO) -> None:
    """Markdown, for an LMS comment or a pull request"""
    stream.write("\n".join(markdown_document(file_document(r)) for r in results))


def shown_points(points: float | None) -> str:
    """Points as a person reads them: ``18.79`` (not 18.785714), ``18``; ``—`` for none.

    >>> shown_points(131.5 / 7), shown_points(18.0), shown_points(None)
    ('18.79', '18', '—')
    """
    return "—" if points is None else f"{round(points, 2):g}"
