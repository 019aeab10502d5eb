"""The load stage: read YAML into plain nodes that remember where they came from.

Nothing here builds objects from tags, and nothing turns text into numbers or
booleans: every scalar keeps the exact text the student wrote (``0.1`` stays
``"0.1"``, ``on`` stays ``"on"``) together with its line and column, so later
stages can read numbers exactly and point at the spot of every mistake.

>>> tree = parse_yaml("g: 9.81\\nbody: on\\n", "demo.yaml")
>>> tree.get("body").text, tree.get("body").line
('on', 2)
"""

from __future__ import annotations

import os
import re
import stat
from dataclasses import dataclass, field
from pathlib import Path

import yaml

# libyaml's parser where available: the same safe composer, several times faster.
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_LOADER_COUNTS_BYTES = _SAFE_LOADER is not yaml.SafeLoader  # libyaml: positions in bytes
_LINE_BREAK = re.compile(r"\r\n|\r|\n")

MAX_FILE_BYTES = 1_000_000
MAX_NODES = 20_000
MAX_TEXT = MAX_FILE_BYTES  # characters of scalar text, aliases expanded (a plain file has less)
MAX_ERRORS = 50  # errors shown per file; the rest are counted in one last line
MAX_QUOTE = 60  # characters of a YAML value or key quoted in a message
MAX_MESSAGE = 500  # characters of any one error message
MAX_NUMBER_DIGITS = 400  # digits of a number literal, and of its exponent

_STANDARD_TAGS = {
    "tag:yaml.org,2002:" + name
    for name in ("str", "int", "float", "bool", "null", "map", "seq", "timestamp")
}
# YAML 1.1 reads these words as booleans (the "Norway problem"); we keep the text.
BOOLEAN_WORDS = {"y", "yes", "n", "no", "on", "off", "true", "false"}


def cut(text: str, limit: int = MAX_QUOTE) -> str:
    """``text``, cut to ``limit`` characters with an ellipsis: safe in any message.

    >>> cut("x" * 100, 10)
    'xxxxxxxxx…'
    """
    return text if len(text) <= limit else text[: limit - 1] + "…"


def quote(text: str, limit: int = MAX_QUOTE) -> str:
    """``repr(text)``, cut to ``limit`` characters with an ellipsis (see :func:`cut`)."""
    return repr(cut(text, limit))


@dataclass(frozen=True)
class SourceError:
    """One problem in an input file, located for a human: ``file:line:col: message``.

    The message is cut to :data:`MAX_MESSAGE` characters, whatever built it.
    """

    line: int
    column: int
    message: str

    def __post_init__(self) -> None:
        if len(self.message) > MAX_MESSAGE:
            object.__setattr__(self, "message", self.message[: MAX_MESSAGE - 1] + "…")

    def format(self, path: str) -> str:
        return f"{path}:{self.line}:{self.column}: {self.message}"


@dataclass(frozen=True)
class MoreErrors(SourceError):
    """The last line of a capped list: how many errors were left out (at the first of them)."""

    count: int = 0


@dataclass(frozen=True)
class OutOfTimeError(SourceError):
    """The error of a file whose reading or checking ran out of its time: a fact about the
    machine's speed as much as the file (a grader does not store it)."""


def bounded(errors: list[SourceError]) -> list[SourceError]:
    """Each distinct error once, in order: the first :data:`MAX_ERRORS`, then one line
    ``... and N more errors``.

    >>> errs = [SourceError(i, 1, "bad") for i in range(1, MAX_ERRORS + 6)]
    >>> bounded(errs + errs)[-1].message
    '... and 5 more errors (the first 50 are shown)'
    """
    more = sum(e.count for e in errors if isinstance(e, MoreErrors))
    unique = list(dict.fromkeys(e for e in errors if not isinstance(e, MoreErrors)))
    kept, rest = unique[:MAX_ERRORS], unique[MAX_ERRORS:]
    more += len(rest)
    if more:
        at = rest[0] if rest else next(e for e in errors if isinstance(e, MoreErrors))
        message = (
            f"... and {more} more error{'s' if more > 1 else ''} (the first {len(kept)} are shown)"
        )
        kept.append(MoreErrors(at.line, at.column, message, more))
    return kept


class InputInvalid(Exception):
    """The input cannot be checked; carries the located errors found (see :func:`bounded`)."""

    def __init__(self, errors: list[SourceError]):
        self.errors = bounded(errors)
        super().__init__("; ".join(e.message for e in self.errors))


@dataclass
class Node:
    line: int  # 1-based
    column: int  # 1-based

    def error(self, message: str) -> SourceError:
        return SourceError(self.line, self.column, message)


@dataclass
class Scalar(Node):
    text: str = ""
    kind: str = "str"  # what YAML 1.1 would have made of it: str, int, float, bool, null
    quoted: bool = False
    written: str = ""  # the text as written, where the scene spelt a name out (``θ``)

    def __str__(self) -> str:
        return self.text


@dataclass
class Sequence(Node):
    items: list[Node] = field(default_factory=list)


@dataclass
class Mapping(Node):
    entries: list[tuple[Scalar, Node]] = field(default_factory=list)

    def get(self, key: str) -> Node | None:
        for k, v in self.entries:
            if k.text == key:
                return v
        return None

    def keys(self) -> list[str]:
        return [k.text for k, _ in self.entries]


DEFAULT_PATTERNS = ("*.yaml", "*.yml")  # the problem files looked for in a folder


class NoFiles(ValueError):
    """A path that is neither a file nor a folder."""


def find_files(paths: list[str], patterns: tuple[str, ...] = DEFAULT_PATTERNS) -> list[Path]:
    """The files named, and the files matching ``patterns`` below the folders named."""
    out: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            out += sorted({f for pattern in patterns for f in p.rglob(pattern) if f.is_file()})
        elif os.path.lexists(p):  # a pipe or a device too: reading it refuses it, located
            out.append(p)
        else:
            raise NoFiles(f"{p}: no such file or folder")
    return out


def read_problem_file(path: str | Path) -> Mapping:
    """Read and parse a problem file; raise :class:`InputInvalid` with located errors."""
    p = Path(path)
    try:
        status = p.stat()
        if stat.S_ISREG(status.st_mode):
            size = status.st_size
            if size > MAX_FILE_BYTES:
                raise InputInvalid([SourceError(1, 1, too_big(size))])
            raw = p.read_bytes()
        else:
            raw = read_stream(p, status.st_mode)
    except OSError as exc:
        raise InputInvalid([SourceError(1, 1, f"cannot read file: {exc.strerror}")]) from None
    if raw.startswith(b"PK\x03\x04"):  # an LMS's download, given whole
        message = "a zip archive, not a problem file: unzip it and give the folder"
        raise InputInvalid([SourceError(1, 1, message)])
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        start = raw.rfind(b"\n", 0, exc.start) + 1  # the line's; valid UTF-8 up to the byte
        column = len(raw[start : exc.start].decode("utf-8")) + 1
        message = (
            f"file is not UTF-8 text ({exc.reason}, byte 0x{raw[exc.start]:02x}): save it "
            "as UTF-8 (an editor's 'Save with encoding', or iconv -f latin1 -t utf-8)"
        )
        raise InputInvalid([SourceError(line, column, message)]) from None
    return parse_yaml(text, str(path))


STREAM_SECONDS = 5.0  # a pipe's writer (``cat file |``) has this long to send the file


def too_big(size: int) -> str:
    return f"file is {size} bytes; the limit is {MAX_FILE_BYTES}"


def read_stream(path: Path, mode: int) -> bytes:
    """A pipe's or a character device's bytes (``fbdcheck check /dev/stdin``), read without
    blocking: to its end, to :data:`MAX_FILE_BYTES` (``/dev/zero`` never ends) or for
    :data:`STREAM_SECONDS` (a pipe no one writes to is empty at once). A folder, a socket
    or a block device, and any of them where reads cannot be made non-blocking (Windows),
    is refused."""
    nonblocking = getattr(os, "O_NONBLOCK", 0)
    if not (stat.S_ISFIFO(mode) or stat.S_ISCHR(mode)) or not nonblocking:
        raise InputInvalid([SourceError(1, 1, "not a regular file (a folder or a device)")])
    import select
    import time

    fd = os.open(path, os.O_RDONLY | nonblocking)
    chunks: list[bytes] = []
    size = 0
    deadline = time.monotonic() + STREAM_SECONDS
    try:
        while True:
            try:
                chunk = os.read(fd, 1 << 16)
            except BlockingIOError:  # a writer that has not written yet
                left = deadline - time.monotonic()
                if left <= 0:
                    message = f"nothing more came from the stream in {STREAM_SECONDS:g} s"
                    raise InputInvalid([SourceError(1, 1, message)]) from None
                select.select([fd], [], [], min(left, 0.1))
                continue
            if not chunk:
                return b"".join(chunks)
            size += len(chunk)
            if size > MAX_FILE_BYTES:
                raise InputInvalid([SourceError(1, 1, too_big(size) + " (or more)")])
            chunks.append(chunk)
    finally:
        os.close(fd)


def unreadable_character(text: str, exc: yaml.reader.ReaderError) -> SourceError:
    """A control character YAML does not take (a raw ESC pasted from a terminal), at its own
    line and column: "line 1, column 1 … position 586" said where only by offset."""
    # the C reader counts the position in UTF-8 bytes (a BOM's included), Python's in
    # characters: the bytes before it, read back, are the characters before it either way
    encoded = text.encode("utf-8")
    if _LOADER_COUNTS_BYTES:
        before = encoded[: exc.position].decode("utf-8", "ignore")
    else:
        before = text[: exc.position]
    lines = _LINE_BREAK.split(before)  # YAML's breaks: \r\n, \r and \n alike
    line, column = len(lines), len(lines[-1]) + 1
    code = exc.character if isinstance(exc.character, int) else ord(str(exc.character)[:1] or "?")
    message = f"a control character (U+{code:04X}) is not allowed in YAML: remove it"
    return SourceError(line, column, message)


def yaml_error(text: str, line: int, col: int, problem: str) -> SourceError:
    """PyYAML's complaint at ``line:col``, said so a student knows what to write: a tab
    (which YAML does not take for indentation) named as such, at its own column."""
    lines = text.splitlines()
    here = lines[line - 1] if 0 < line <= len(lines) else ""
    if "\t" in here[: max(col, 1)] or (here.lstrip(" ").startswith("\t")):
        at = here.index("\t") + 1
        message = (
            f"a tab character at column {at}: YAML indents with spaces, not tabs "
            "(replace the tab with spaces)"
        )
        return SourceError(line, at, message)
    return SourceError(line, col, f"invalid YAML: {problem}")


def parse_yaml(text: str, name: str = "<string>") -> Mapping:
    """Parse YAML text into a :class:`Mapping` of located nodes."""
    if len(text.encode("utf-8")) > MAX_FILE_BYTES:
        raise InputInvalid([SourceError(1, 1, f"input is larger than {MAX_FILE_BYTES} bytes")])
    try:
        root = yaml.compose(text, Loader=_SAFE_LOADER)
    except RecursionError:
        raise InputInvalid([SourceError(1, 1, "the YAML is nested too deeply")]) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        raise InputInvalid([yaml_error(text, line, col, str(exc.problem))]) from None
    except yaml.reader.ReaderError as exc:  # a character YAML refuses: where it is
        raise InputInvalid([unreadable_character(text, exc)]) from None
    except yaml.YAMLError as exc:
        raise InputInvalid([SourceError(1, 1, f"invalid YAML: {exc}")]) from None
    if root is None:
        raise InputInvalid([SourceError(1, 1, "the file is empty; expected a problem mapping")])
    errors: list[SourceError] = []
    try:
        tree = _Converter(errors).convert(root)
    except RecursionError:
        raise InputInvalid([SourceError(1, 1, "the YAML is nested too deeply")]) from None
    if not errors and not isinstance(tree, Mapping):
        errors.append(tree.error("the file must be a mapping of keys (title:, bodies:, ...)"))
    if errors:
        raise InputInvalid(errors)
    assert isinstance(tree, Mapping)
    return tree


class _Converter:
    """Copies the composed YAML into located nodes; each alias is expanded, so both the
    number of nodes and the characters of text are bounded as expanded."""

    def __init__(self, errors: list[SourceError]):
        self.errors = errors
        self.count = 0
        self.text = 0

    def convert(self, node: yaml.Node) -> Node:
        self.count += 1
        line, col = node.start_mark.line + 1, node.start_mark.column + 1
        if self.count > MAX_NODES:
            raise InputInvalid(
                [SourceError(line, col, f"more than {MAX_NODES} YAML nodes (alias bomb?)")]
            )
        if node.tag not in _STANDARD_TAGS:
            self.errors.append(
                SourceError(
                    line, col, f"YAML tag {quote(node.tag)} is not allowed in a problem file"
                )
            )
            return Scalar(line, col, text="", kind="null")
        if isinstance(node, yaml.ScalarNode):
            self.text += len(node.value)
            if self.text > MAX_TEXT:
                raise InputInvalid(
                    [
                        SourceError(
                            line,
                            col,
                            f"aliases expand the file to more than {MAX_TEXT} characters "
                            "of text (alias bomb?)",
                        )
                    ]
                )
            kind = node.tag.rsplit(":", 1)[-1]
            return Scalar(line, col, text=node.value, kind=kind, quoted=node.style in ("'", '"'))
        if isinstance(node, yaml.SequenceNode):
            return Sequence(line, col, items=[self.convert(n) for n in node.value])
        mapping = Mapping(line, col)
        seen: dict[str, Scalar] = {}
        for key_node, value_node in node.value:
            key = self.convert(key_node)
            value = self.convert(value_node)
            if not isinstance(key, Scalar):
                self.errors.append(key.error("a key must be a plain name"))
                continue
            if key.text in seen:
                self.errors.append(
                    key.error(
                        f"duplicate key {quote(key.text)} (first at line {seen[key.text].line})"
                    )
                )
                continue
            seen[key.text] = key
            mapping.entries.append((key, value))
        return mapping


def literal_error(text: str) -> str | None:
    """Why a number literal is too large to read, or ``None`` (also for what is no number).

    A literal (``1.5e-3``, or a fraction ``a/b`` of two) may have at most
    ``MAX_NUMBER_DIGITS`` digits and an exponent of at most that size, so its value
    has a bounded number of digits; the exponent's digits are counted before
    ``int()`` ever sees them (Python refuses to convert very long ones).

    >>> literal_error("1e401")
    'number too large: the exponent of 1e401 is over 400 (the limit is 10^±400)'
    """
    shown = text if len(text) <= 20 else text[:19] + "…"
    for part in text.split("/", 1):
        mantissa, _, exponent = part.strip().lower().partition("e")
        digits = sum(ch.isdigit() for ch in mantissa)
        if digits > MAX_NUMBER_DIGITS:
            return (
                f"number too large: {shown} has {digits} digits (the limit is {MAX_NUMBER_DIGITS})"
            )
        power = exponent.strip().lstrip("+-").replace("_", "").lstrip("0")
        if power.isascii() and power.isdigit():
            if len(power) > len(str(MAX_NUMBER_DIGITS)) or int(power) > MAX_NUMBER_DIGITS:
                return (
                    f"number too large: the exponent of {shown} is over {MAX_NUMBER_DIGITS} "
                    f"(the limit is 10^±{MAX_NUMBER_DIGITS})"
                )
    return None
