"""The report stage: reporters, looked up by name. Results know nothing about rendering."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from importlib import import_module
from typing import TextIO

from ..results import FileResult

Reporter = Callable[[list[FileResult], TextIO], None]

_WHERE = {  # format -> (module of this package, its renderer)
    "text": ("text", "render_text"),
    "json": ("jsondoc", "render_json"),
    "markdown": ("markdown", "render_markdown"),
    "html": ("html", "render_html"),
}


class _Reporters(Mapping[str, Reporter]):
    """The reporters by name, each module imported when its format is asked for (a text
    report does not load the HTML one's XML and MathML machinery)."""

    def __getitem__(self, name: str) -> Reporter:
        module, function = _WHERE[name]
        return getattr(import_module(f"{__name__}.{module}"), function)

    def __iter__(self) -> Iterator[str]:
        return iter(_WHERE)

    def __len__(self) -> int:
        return len(_WHERE)


REPORTERS: Mapping[str, Reporter] = _Reporters()


def reporters_help() -> str:
    """Each format with its one line (its renderer's docstring), for ``--format``'s help."""
    return "; ".join(f"{name}: {fn.__doc__}" for name, fn in REPORTERS.items())


def render(name: str, results: list[FileResult], stream: TextIO, width: int | None = None) -> None:
    """Write results in the named format (a key of :data:`REPORTERS`); ``width`` is the text
    report's line length (default: the terminal's, 80 in a pipe)."""
    if name == "text":
        from .text import render_text

        render_text(results, stream, width)
        return
    REPORTERS[name](results, stream)


__all__ = ["REPORTERS", "render"]
