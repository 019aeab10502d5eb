"""The report stage: reporters, looked up by name. Results know nothing about rendering."""

from __future__ import annotations

from collections.abc import Callable
from typing import TextIO

from ..results import FileResult
from .html import render_html
from .jsondoc import render_json
from .markdown import render_markdown
from .text import render_text

Reporter = Callable[[list[FileResult], TextIO], None]

REPORTERS: dict[str, Reporter] = {
    "text": render_text,
    "json": render_json,
    "markdown": render_markdown,
    "html": render_html,
}


def reporters_help() -> str:
    """Each format with its one line (its renderer's docstring), for ``--format``'s help."""
    return "; ".join(f"{name}: {fn.__doc__}" for name, fn in REPORTERS.items())


def render(name: str, results: list[FileResult], stream: TextIO) -> None:
    """Write results in the named format (a key of :data:`REPORTERS`)."""
    REPORTERS[name](results, stream)


__all__ = ["REPORTERS", "render"]
