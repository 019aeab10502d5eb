"""Text for a terminal or a pipe: lines wrapped at word boundaries, none ending in a blank,
colour (ANSI SGR) only on a terminal.

A line is written as segments, each a piece of text and its style (``"bold red"``);
:class:`Terminal` wraps it to the width at the spaces between words, indents the
continuation by ``hang`` beyond the line's own indent and writes the styles as escape
codes when colour is on. Colour follows the conventions: ``NO_COLOR`` set turns it off,
``FORCE_COLOR`` set turns it on, otherwise it is on for a terminal that is not ``dumb``.
The width is the one asked for, else ``COLUMNS``, else the terminal's, else 80.

>>> import io
>>> out = io.StringIO()
>>> t = Terminal(out, width=20, colour=False)
>>> t.line(("PASS", "bold green"), " a long line that wraps", indent=2, hang=4)
>>> print(out.getvalue(), end="")
  PASS a long line
      that wraps
"""

from __future__ import annotations

import os
import re
import shutil
from typing import TextIO

Segment = tuple[str, str]
"""A piece of a line and its style: words among ``bold underline red green yellow``."""

SGR = {"bold": "1", "underline": "4", "red": "31", "green": "32", "yellow": "33"}
_TOKENS = re.compile(r"\s+|\S+")
_CONTROLS = re.compile("[\x00-\x1f\x7f-\x9f]")


def colour_wanted(stream: TextIO) -> bool:
    """Whether to write colour to ``stream`` (``NO_COLOR``, ``FORCE_COLOR``, a terminal)."""
    if os.environ.get("NO_COLOR"):
        return False
    if os.environ.get("FORCE_COLOR"):
        return True
    isatty = getattr(stream, "isatty", None)
    return bool(isatty and isatty()) and os.environ.get("TERM") != "dumb"


def width_wanted(stream: TextIO) -> int:
    """``COLUMNS`` if set, else the terminal's width, else 80 (a pipe or a file)."""
    columns = os.environ.get("COLUMNS", "")
    if columns.isdigit() and int(columns) >= 20:
        return int(columns)
    isatty = getattr(stream, "isatty", None)
    if isatty and isatty():
        return shutil.get_terminal_size((80, 24)).columns
    return 80


def plain(text: object) -> str:
    """``text`` with control characters (escape codes, line breaks) as spaces, so what a
    student wrote can neither colour the terminal nor start a line of its own."""
    return _CONTROLS.sub(" ", str(text))


class Terminal:
    """Lines written to a stream, wrapped and (on a terminal) coloured."""

    def __init__(self, stream: TextIO, width: int | None = None, colour: bool | None = None):
        self.stream = stream
        self.width = max(20, width or width_wanted(stream))
        self.colour = colour_wanted(stream) if colour is None else colour

    def line(
        self, *segments: Segment | str, indent: int = 0, hang: int = 0, wrap: bool = True
    ) -> None:
        """Write one logical line, wrapped unless ``wrap`` is false (a located error stays
        on one line for editors and grep); a bare string is a segment without style."""
        pieces = [(s, "") if isinstance(s, str) else s for s in segments]
        rows = self._wrap(pieces, indent, hang) if wrap else [[(" " * indent, ""), *pieces]]
        for row in rows:
            self.stream.write(self._styled(row).rstrip() + "\n")

    def blank(self) -> None:
        self.stream.write("\n")

    def _wrap(self, pieces: list[Segment], indent: int, hang: int) -> list[list[Segment]]:
        rows: list[list[Segment]] = []
        start = indent  # where the words of the row being filled start
        row: list[Segment] = [(" " * start, "")]
        used, gap, gap_style = start, "", ""
        for text, style in pieces:
            for token in _TOKENS.findall(plain(text)):
                if token.isspace():
                    gap, gap_style = gap + token, style
                    continue
                if used + len(gap) + len(token) > self.width and used > start:
                    rows.append(row)  # the word goes on to the next row
                    start = indent + hang
                    row, used, gap = [(" " * start, "")], start, ""
                while used + len(gap) + len(token) > self.width and len(token) > 1:
                    room = max(self.width - used - len(gap), 1)  # a word too long for any row
                    rows.append(row + [(gap, ""), (token[:room], style)])
                    token, start = token[room:], indent + hang
                    row, used, gap = [(" " * start, "")], start, ""
                row += [(gap, style if gap_style == style else ""), (token, style)]
                used, gap = used + len(gap) + len(token), ""
        rows.append(row)
        return rows

    def _styled(self, row: list[Segment]) -> str:
        row = [(plain(text), style) for text, style in row]
        if not self.colour:
            return "".join(text for text, _ in row)
        runs: list[Segment] = []
        for text, style in row:  # a style's run written once, spaces and all
            if runs and runs[-1][1] == style:
                runs[-1] = (runs[-1][0] + text, style)
            elif text:
                runs.append((text, style))
        out = []
        for text, style in runs:
            codes = ";".join(SGR[w] for w in style.split() if w in SGR)
            out.append(f"\x1b[{codes}m{text}\x1b[0m" if codes and text.strip() else text)
        return "".join(out)
