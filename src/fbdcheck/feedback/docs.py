"""docs/feedback.md's kinds, made from the registry: ``python -m fbdcheck.feedback.docs``.

The hand-written text of docs/feedback.md stays as it is; what lies between a
``<!-- begin NAME -->`` and an ``<!-- end NAME -->`` line is made here (a test
keeps the file in step): ``kinds``, a section per equation kind from its
docstring and what each feedback level shows of it (feedback.levels), and
``diagram-kinds``, the table of the diagram comparison's findings at each level.
``python -m fbdcheck.feedback.docs [docs/feedback.md]`` rewrites the file in place.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Callable
from pathlib import Path

from .kinds import Kind
from .levels import DIAGRAM_DIFFERS, VERDICT_WORDS
from .wording import REGISTRY

DOC = Path(__file__).resolve().parents[3] / "docs" / "feedback.md"
NOTE = (
    "<!-- made from the registry in src/fbdcheck/feedback/wording.py by "
    "`python -m fbdcheck.feedback.docs`: edit it there, not here -->"
)


def unwrapped(doc: str) -> str:
    """A docstring as Markdown, each quoted message joined onto one line (as it is printed)."""
    out: list[str] = []
    for line in doc.splitlines():
        if line.startswith("> ") and out and out[-1].startswith("> "):
            out[-1] += " " + line[2:]
        else:
            out.append(line)
    return "\n".join(out)


def credit(kind: Kind) -> str:
    """The default partial credit of a kind, as a rubric would write it."""
    return f"*Default partial credit: {kind.partial}.*"


PLACES = {
    "subject": "*the force*",
    "where": "*the sum*",
    "body": "*the body*",
    "point": "*the point*",
}
"""How a hint's facts read in the docs: what a finding fills in, in italics."""


class _Places(dict):
    """:data:`PLACES`; a fact it does not name reads as its name, in italics."""

    def __missing__(self, name: str) -> str:
        return f"*the {name}*"


def hint_text(kind: Kind, **places: str) -> str:
    """A kind's hint with its facts as :data:`PLACES` name them ("" if it has none)."""
    return kind.hint.format_map(_Places({**PLACES, **places})) if kind.hint else ""


def levels(kind: Kind) -> str:
    """What each feedback level shows of a kind's finding on an equation."""
    if kind.name == "reference":
        hint = "not shown: below `full` the expected equation is withheld"
    elif kind.hint:
        hint = f"> {hint_text(kind)}"
    else:
        hint = f"`{kind.name.replace('_', ' ')}` (the kind in words: it has no hint)"
    verdict = f"`{VERDICT_WORDS['wrong']}` and the line; no diagnosis, no kind"
    if kind.name == "diagram":
        verdict += f' (at `diagram: verdict`, this finding is "{DIAGRAM_DIFFERS}")'
    return (
        "- **full**: the message above; in the JSON also its `hint` and `term`\n"
        f"- **hint**:\n\n  {hint}\n\n"
        f"- **verdict**: {verdict}\n"
    )


def kind_sections() -> str:
    """A section per kind of an equation's diagnosis, in the registry's order: its
    docstring, what each feedback level shows, its default partial credit."""
    return "".join(
        f"\n### `{k.name}`\n\n{unwrapped(k.doc)}\n\n{levels(k)}\n{credit(k)}\n"
        for k in REGISTRY.values()
        if k.equation
    )


def diagram_table() -> str:
    """The kinds of the diagram comparison's findings, each with an example message (at
    ``full``), its hint and what ``verdict`` shows."""
    rows = "".join(
        f"| `{k.name}` | {k.diagram} | {hint_text(k, where='your diagram')} | {DIAGRAM_DIFFERS} |\n"
        for k in REGISTRY.values()
        if k.diagram
    )
    return "| kind | full (an example) | hint | verdict |\n|---|---|---|---|\n" + rows


REGIONS: dict[str, Callable[[], str]] = {"kinds": kind_sections, "diagram-kinds": diagram_table}


def feedback_markdown(text: str) -> str:
    """``text`` (docs/feedback.md) with every generated region made afresh."""
    for name, make in REGIONS.items():
        pattern = re.compile(
            rf"^<!-- begin {name} -->\n.*?^<!-- end {name} -->$", re.MULTILINE | re.DOTALL
        )
        if not pattern.search(text):
            raise ValueError(f"docs/feedback.md has no <!-- begin {name} --> … <!-- end --> lines")
        body = f"<!-- begin {name} -->\n{NOTE}\n{make()}<!-- end {name} -->"
        text = pattern.sub(lambda _: body, text, count=1)  # noqa: B023 - used at once
    return text


def main(argv: list[str]) -> int:
    """Rewrite docs/feedback.md (or the file named) in place."""
    path = Path(argv[0]) if argv else DOC
    path.write_text(feedback_markdown(path.read_text()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
