"""docs/feedback.md's kinds, made from the registry: ``python -m fbdcheck.feedback.docs``.

The hand-written text of docs/feedback.md stays as it is; what lies between a
``<!-- begin NAME -->`` and an ``<!-- end NAME -->`` line is made here (a test
keeps the file in step): ``kinds``, a section per equation kind from its
docstring, and ``diagram-kinds``, the table of the diagram comparison's
findings. ``python -m fbdcheck.feedback.docs [docs/feedback.md]`` rewrites the
file in place.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Callable
from pathlib import Path

from .kinds import Kind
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


def kind_sections() -> str:
    """A section per kind of an equation's diagnosis, in the registry's order."""
    return "".join(
        f"\n### `{k.name}`\n\n{unwrapped(k.doc)}\n\n{credit(k)}\n"
        for k in REGISTRY.values()
        if k.equation
    )


def diagram_table() -> str:
    """The kinds of the diagram comparison's findings, each with an example message."""
    rows = "".join(f"| `{k.name}` | {k.diagram} |\n" for k in REGISTRY.values() if k.diagram)
    return "| kind | example |\n|---|---|\n" + rows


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
