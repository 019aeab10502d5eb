"""The feedback's Markdown (``report.markdown``'s) as HTML, for an LMS that shows a picture
only in HTML (Gradescope's ``output_format: html``).

The Markdown is the report's own, a small part of the language: headings, paragraphs,
``- `` and ``1. `` lists (items nested four spaces in), pipe tables, ``**bold**``,
``*emphasis*`` and code spans. Its text is HTML-safe already (``&``, ``<``, ``>`` as
entities, Markdown's punctuation backslash-escaped: ``report.markdown.escape_text``); a
code span holds the student's text as written, and is escaped here. Shown in ``<pre>``,
the feedback read as raw Markdown with its entities escaped twice (``Bob &amp;amp; Carol``).

>>> print(markdown_html("## Equations\\n\\n1. ✓ `x'' = F` — **matches**, a \\\\* b"))
<h2>Equations</h2>
<ol><li>✓ <code>x&#x27;&#x27; = F</code> — <strong>matches</strong>, a * b</li></ol>
"""

from __future__ import annotations

import html
import re

_FENCE = re.compile(r"`+")
_ESCAPED = re.compile(r"\\([!-/:-@\[-`{-~])")  # a backslash before ASCII punctuation
_BOLD = re.compile(r"\*\*(.+?)\*\*")
_EMPHASIS = re.compile(r"\*(\S(?:.*?\S)?)\*")
_HEADING = re.compile(r"(#{1,6}) (.*)")
_ITEM = re.compile(r"( *)(?:[-*]|(\d+)\.) (.*)")
_RULE = re.compile(r"\|?\s*:?-+:?\s*(\|\s*:?-+:?\s*)*\|?")


def markdown_html(markdown: str) -> str:
    """The HTML of the feedback's Markdown, one block per line of output."""
    blocks: list[str] = []
    paragraph: list[str] = []
    lines = markdown.split("\n")
    i = 0

    def end_paragraph() -> None:
        if paragraph:
            blocks.append(f"<p>{' '.join(inline(p) for p in paragraph)}</p>")
            paragraph.clear()

    while i < len(lines):
        line = lines[i]
        heading = _HEADING.fullmatch(line)
        if not line.strip():
            end_paragraph()
        elif heading:
            end_paragraph()
            level = len(heading.group(1))
            blocks.append(f"<h{level}>{inline(heading.group(2))}</h{level}>")
        elif line.startswith("|"):
            end_paragraph()
            rows = []
            while i < len(lines) and lines[i].startswith("|"):
                rows.append(lines[i])
                i += 1
            blocks.append(_table(rows))
            continue
        elif _ITEM.fullmatch(line) and not line.startswith(" "):
            end_paragraph()
            items = []
            while i < len(lines) and _ITEM.fullmatch(lines[i]):
                items.append(lines[i])
                i += 1
            blocks.append(_list(items))
            continue
        else:
            paragraph.append(line)
        i += 1
    end_paragraph()
    return "\n".join(blocks)


def _list(items: list[str]) -> str:
    """A list of items at indent 0, each with the items nested under it."""
    tag = "ol" if _ITEM.fullmatch(items[0]).group(2) else "ul"  # type: ignore[union-attr]
    out: list[str] = []
    nested: list[str] = []
    for line in items:
        m = _ITEM.fullmatch(line)
        assert m is not None
        if m.group(1):  # indented: under the item before
            nested.append(line[len(m.group(1)) :] if len(m.group(1)) >= 4 else line.lstrip())
            continue
        if nested:
            out[-1] = out[-1].removesuffix("</li>") + _list(nested) + "</li>"
            nested = []
        out.append(f"<li>{inline(m.group(3))}</li>")
    if nested:
        out[-1] = out[-1].removesuffix("</li>") + _list(nested) + "</li>"
    return f"<{tag}>{''.join(out)}</{tag}>"


def _table(rows: list[str]) -> str:
    """A pipe table: its first row the header, the rule under it left out."""
    cells = [
        [c.strip() for c in row.strip().strip("|").split("|")]
        for row in rows
        if not _RULE.fullmatch(row.strip())
    ]
    if not cells:
        return ""
    head = "".join(f"<th>{inline(c)}</th>" for c in cells[0])
    body = "".join(
        "<tr>" + "".join(f"<td>{inline(c)}</td>" for c in row) + "</tr>" for row in cells[1:]
    )
    return f"<table><tr>{head}</tr>{body}</table>"


def inline(text: str) -> str:
    """A line's code spans (escaped), bold and emphasis; backslash escapes undone. Read
    left to right, as CommonMark does: an escaped backtick starts no code span, and a
    backslash inside one is itself."""
    out, plain, i = [], [], 0
    while i < len(text):
        if text[i] == "\\" and i + 1 < len(text) and _ESCAPED.match(text, i):
            plain.append(text[i : i + 2])
            i += 2
            continue
        if text[i] == "`":
            fence = _FENCE.match(text, i).group()  # type: ignore[union-attr]
            end = _closing(text, fence, i + len(fence))
            if end is not None:
                out.append(_text("".join(plain)))
                plain = []
                code = text[i + len(fence) : end]
                if code.startswith(" ") and code.endswith(" ") and code.strip():
                    code = code[1:-1]  # the space a fence keeps from a backtick inside
                out.append(f"<code>{html.escape(code)}</code>")
                i = end + len(fence)
                continue
            plain.append(fence)  # no closing run of its length: backticks as text
            i += len(fence)
            continue
        plain.append(text[i])
        i += 1
    out.append(_text("".join(plain)))
    return "".join(out)


def _closing(text: str, fence: str, start: int) -> int | None:
    """Where the backtick run equal to ``fence`` that closes a code span begins, or None."""
    for m in _FENCE.finditer(text, start):
        if m.group() == fence:
            return m.start()
    return None


def _text(text: str) -> str:
    """Text outside code: escaped punctuation kept aside while ``**`` and ``*`` are read."""
    kept: list[str] = []
    text = text.replace("\ue000", "").replace("\ue001", "")  # the markers used below

    def keep(m: re.Match) -> str:
        kept.append(m.group(1))
        return f"\ue000{len(kept) - 1}\ue001"

    text = _ESCAPED.sub(keep, text)
    text = _BOLD.sub(r"<strong>\1</strong>", text)
    text = _EMPHASIS.sub(r"<em>\1</em>", text)
    return re.sub("\ue000(\\d+)\ue001", lambda m: _safe(kept[int(m.group(1))]), text)


def _safe(ch: str) -> str:
    """An escaped character as HTML text (the markup characters as entities)."""
    return html.escape(ch, quote=False)
