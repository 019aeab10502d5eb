"""The report as Markdown: what ``fbdcheck check`` says, for a feedback file or an LMS.

It renders the JSON document of a file (``jsondoc.file_document``), so a stored
grading record can be turned into feedback again without re-checking.
"""

from __future__ import annotations

from typing import TextIO

from ..check import FileResult
from .jsondoc import file_document

MARK = {"matches": "✓", "combination": "✓", "correct": "✓", "vacuous": "·", "undecided": "?"}


def _cell(text: object) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown_document(doc: dict) -> str:
    """One file's report in Markdown."""
    out = [
        f"# {doc.get('title') or doc['path']}",
        "",
        f"`{doc['path']}` — **{doc['status'].upper()}**",
        "",
    ]
    for e in doc["errors"]:
        out.append(f"- line {e['line']}, column {e['column']}: {e['message']}")
    if doc["errors"]:
        out.append("")
    dof = doc.get("dof")
    if dof:
        out += [
            "## Degrees of freedom (notes, TABLE 1)",
            "",
            "| | |",
            "|---|---|",
            f"| coordinates | {dof['coordinates']} |",
            f"| constraints | {dof['constraints']} |",
            f"| degrees of freedom | {dof['dof']} |",
            f"| unknowns | {_cell(', '.join(dof['unknowns']))} |",
            f"| equations available | {dof['equations_available']} |",
            f"| squares away | {'yes' if dof['squares_away'] else 'no'} |",
            f"| you need | {dof['equations_needed']} |",
            "",
        ]
    for p in doc.get("problems", []):
        out.append(f"- **{p}**")
    key = doc.get("key")
    if key:
        out += ["## Diagram against the key", ""]
        out += [f"- ✗ {d['message']}" for d in key["diagram"]] or ["- ✓ the same as the key's"]
        out.append("")
    if doc["equations"]:
        out += ["## Equations", ""]
    for e in doc["equations"]:
        mark = MARK.get(e["verdict"], "✗")
        out.append(f"{e['index']}. {mark} `{e['text']}` (line {e['line']}) — {e['message']}")
        for d in e["diagnosis"][1:]:
            label = "expected" if d["kind"] == "reference" else d["kind"]
            out.append(f"    - {label}: {d['message']}")
    if doc["equations"]:
        out.append("")
    if doc.get("undetermined"):
        names = ", ".join(doc["undetermined"])
        out += [f"Your correct equations leave {names} undetermined: an equation is missing.", ""]
    if doc["answers"]:
        out += ["## Answers", ""]
    for a in doc["answers"]:
        mark = MARK.get(a["verdict"], "✗")
        expected = (
            f"; expected `{a['expected']}`" if a["verdict"] != "correct" and a["expected"] else ""
        )
        out.append(f"- {mark} `{a['quantity']} = {a['given']}`: {a['verdict']}{expected}")
        out += [f"    - {d['message']}" for d in a.get("diagnosis", [])]
    return "\n".join(out).rstrip() + "\n"


def render_markdown(results: list[FileResult], stream: TextIO) -> None:
    stream.write("\n".join(markdown_document(file_document(r)) for r in results))
