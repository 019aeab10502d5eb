"""Stage 1: read YAML into plain nodes that remember where they came from.

Nothing here builds objects from tags, and nothing turns text into numbers or
booleans: every scalar keeps the exact text the student wrote (``0.1`` stays
``"0.1"``, ``on`` stays ``"on"``) together with its line and column, so later
stages can read numbers exactly and point at the spot of every mistake.

>>> tree = parse_yaml("g: 9.81\\nbody: on\\n", "demo.yaml")
>>> tree.get("body").text, tree.get("body").line
('on', 2)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import yaml

# libyaml's parser where available: the same safe composer, several times faster.
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

MAX_FILE_BYTES = 1_000_000
MAX_NODES = 20_000

_STANDARD_TAGS = {
    "tag:yaml.org,2002:" + name
    for name in ("str", "int", "float", "bool", "null", "map", "seq", "timestamp")
}
# YAML 1.1 reads these words as booleans (the "Norway problem"); we keep the text.
BOOLEAN_WORDS = {"y", "yes", "n", "no", "on", "off", "true", "false"}


@dataclass(frozen=True)
class SourceError:
    """One problem in an input file, located for a human: ``file:line:col: message``."""

    line: int
    column: int
    message: str

    def format(self, path: str) -> str:
        return f"{path}:{self.line}:{self.column}: {self.message}"


class InputInvalid(Exception):
    """The input cannot be checked; carries every located error found."""

    def __init__(self, errors: list[SourceError]):
        super().__init__("; ".join(e.message for e in errors))
        self.errors = errors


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


def read_problem_file(path: str | Path) -> Mapping:
    """Read and parse a problem file; raise :class:`InputInvalid` with located errors."""
    p = Path(path)
    try:
        size = p.stat().st_size
        if size > MAX_FILE_BYTES:
            raise InputInvalid(
                [SourceError(1, 1, f"file is {size} bytes; the limit is {MAX_FILE_BYTES}")]
            )
        raw = p.read_bytes()
    except OSError as exc:
        raise InputInvalid([SourceError(1, 1, f"cannot read file: {exc.strerror}")]) from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputInvalid([SourceError(1, 1, f"file is not UTF-8 text ({exc.reason})")]) from None
    return parse_yaml(text, str(path))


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
        raise InputInvalid([SourceError(line, col, f"invalid YAML: {exc.problem}")]) from None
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
    def __init__(self, errors: list[SourceError]):
        self.errors = errors
        self.count = 0

    def convert(self, node: yaml.Node) -> Node:
        self.count += 1
        line, col = node.start_mark.line + 1, node.start_mark.column + 1
        if self.count > MAX_NODES:
            raise InputInvalid(
                [SourceError(line, col, f"more than {MAX_NODES} YAML nodes (alias bomb?)")]
            )
        if node.tag not in _STANDARD_TAGS:
            self.errors.append(
                SourceError(line, col, f"YAML tag {node.tag!r} is not allowed in a problem file")
            )
            return Scalar(line, col, text="", kind="null")
        if isinstance(node, yaml.ScalarNode):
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
                    key.error(f"duplicate key {key.text!r} (first at line {seen[key.text].line})")
                )
                continue
            seen[key.text] = key
            mapping.entries.append((key, value))
        return mapping
