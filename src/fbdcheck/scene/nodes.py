"""The node reader: YAML-shape primitives that check a node and record located errors.

Nothing here knows what a body or a force is: a :class:`NodeReader` checks that a
node is a mapping, a list or a single value, that a mapping has only the allowed
keys, that a name is plain — and :meth:`NodeReader.named_specs` walks a section of
``name: {spec}`` entries, the shape most sections share.

>>> from fbdcheck.load import parse_yaml
>>> r = NodeReader()
>>> [k.text for k, _ in r.named_specs(parse_yaml("a: {x: 1}\\n2b: {}\\n"), "s", "item", ("x",))]
['a']
>>> [e.message for e in r.errors]
["item name '2b' must be a plain name (letters, digits, _)"]
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Iterator
from typing import TypeVar

from ..load import BOOLEAN_WORDS, Mapping, Node, Scalar, Sequence, SourceError, cut, quote
from ..names import normalize_name, respelt

SYNONYMS = {"on": "body", "point": "at", "where": "at", "force": "vector", "components": "vector"}
"""Words a newcomer writes for a key that is spelt otherwise (no spelling hint finds them)."""
_QUOTED = re.compile(r"'([^'\n]*)'")  # a name an error quotes
MAX_HINT_NAME = 100  # longer words get no "did you mean" (difflib is quadratic in length)
T = TypeVar("T")


def closest(word: str, choices: list[str] | tuple[str, ...]) -> str | None:
    """The choice ``word`` is probably a misspelling of, if any."""
    from difflib import get_close_matches

    if len(word) > MAX_HINT_NAME:
        return None
    names = [c for c in choices if len(c) <= MAX_HINT_NAME]
    close = get_close_matches(word, names, n=1, cutoff=0.5)
    return close[0] if close else None


def did_you_mean(word: str, choices: list[str] | tuple[str, ...]) -> str:
    """``"; did you mean 'P'?"`` when a close match exists, else ``""``."""
    meant = closest(word, choices)
    return f"; did you mean {quote(meant)}?" if meant is not None else ""


def listing(names: list[str], most: int = 10) -> str:
    """The first ``most`` names, comma-separated, each cut short: ``"A, B, C, …"``."""
    shown = [cut(n, 20) for n in names[:most]]
    return ", ".join(shown + (["…"] if len(names) > most else []))


def size(node: Node | None) -> int:
    """The number of entries of a mapping or items of a list (0 for anything else)."""
    if isinstance(node, Mapping):
        return len(node.entries)
    if isinstance(node, Sequence):
        return len(node.items)
    return 0


def finite_number(text: str) -> bool:
    """A decimal number that is finite and small enough to read (``nan``, ``1e999`` are not)."""
    from ..load import literal_error

    try:
        value = float(text)
    except ValueError:
        return False
    return math.isfinite(value) and literal_error(text.strip()) is None


def each_part(
    items: Iterable[T], kept: list, errors: list[SourceError], dropped: list[SourceError]
) -> Iterator[T]:
    """Each of ``items`` read as one part of the diagram (a force, a couple): the errors
    found reaching and reading it are its own. They move from ``errors`` to ``dropped``
    and what it added to ``kept`` is taken out again, so that a grader can charge one bad
    force that force rather than the file (``build_scene(..., partial=True)``).

    >>> errors, dropped, kept = [], [], []
    >>> for n in each_part([1, 2, 3], kept, errors, dropped):
    ...     kept.append(n)
    ...     if n == 2:
    ...         errors.append(SourceError(2, 1, "bad"))
    >>> kept, errors, [e.message for e in dropped]
    ([1, 3], [], ['bad'])
    """
    mark, size = len(errors), len(kept)
    for item in items:
        yield item
        if len(errors) > mark:
            dropped += errors[mark:]
            del errors[mark:], kept[size:]
        mark, size = len(errors), len(kept)
    dropped += errors[mark:]  # entries skipped after the last one
    del errors[mark:]


def spell_out(node: Scalar) -> None:
    """A name's Greek letters spelt out in place (``β`` is ``beta``), the text as written
    kept (``node.written``) for feedback to give back."""
    spelt = normalize_name(node.text)
    if spelt != node.text:
        node.written, node.text = node.text, spelt


class NodeReader:
    """Checks the shape of nodes; every problem found is appended to :attr:`errors`."""

    def __init__(self) -> None:
        self.errors: list[SourceError] = []
        self.dropped: list[SourceError] = []  # the errors of parts left out (see parts)
        self.declared: dict[str, str] = {}  # a name declared in Greek, spelt out -> as written

    def error(self, node: Node, message: str, as_written: bool = True) -> None:
        """Record ``message`` at the line and column of ``node``, the names it quotes as the
        student wrote them (``'ρx' is not a declared body; did you mean 'ρ'?``; a key the
        format spells, ``friction needs mu:``, is not a name), unless it names the spelt-out
        form on purpose (not ``as_written``)."""
        if not as_written:
            self.errors.append(node.error(message))
            return
        names = self.declared
        if isinstance(node, Scalar) and node.written:
            names = {**names, node.text: node.written}
        quoted = _QUOTED.sub(lambda m: f"'{respelt(m[1], names)}'", message) if names else message
        self.errors.append(node.error(quoted))

    def parts(self, items: Iterable[T], kept: list) -> Iterator[T]:
        """Each of ``items`` read as one part of the diagram: :func:`each_part`."""
        return each_part(items, kept, self.errors, self.dropped)

    def mapping(self, node: Node | None, what: str) -> Mapping | None:
        """``node`` as a mapping (an empty value is an empty mapping), or None."""
        if node is None:
            return None
        if isinstance(node, Mapping):
            return node
        if isinstance(node, Scalar) and node.kind == "null":
            return Mapping(node.line, node.column)
        self.error(node, f"{what} must be a mapping (name: value)")
        return None

    def keyed(self, node: Node | None, allowed: tuple[str, ...], what: str) -> Mapping | None:
        """``node`` as a mapping of ``allowed`` keys (an unknown one reported), or None."""
        spec = self.mapping(node, what)
        if spec is not None:
            self.keys(spec, allowed, what)
        return spec

    def sequence(self, node: Node | None, what: str) -> list[Node]:
        """The items of ``node`` as a list (an empty value has none)."""
        if node is None:
            return []
        if isinstance(node, Sequence):
            return node.items
        if isinstance(node, Scalar) and node.kind == "null":
            return []
        self.error(node, f"{what} must be a list (one '- item' per line)")
        return []

    def scalar(self, node: Node | None, what: str) -> Scalar | None:
        """``node`` as a single, non-empty value (a quoted empty string counts), or None."""
        if node is None:
            return None
        if isinstance(node, Scalar):
            if node.kind == "null" and not node.quoted:
                self.error(node, f"{what} is empty")
                return None
            return node
        self.error(node, f"{what} must be a single value, not a {type(node).__name__.lower()}")
        return None

    def keys(
        self, mapping: Mapping, allowed: tuple[str, ...], what: str, read_as_meant: bool = True
    ) -> None:
        """Each key of ``mapping`` one of ``allowed``; an unknown one gets a hint. A key that
        is probably a misspelling of an allowed key the mapping lacks (``vectr:``, ``on:``
        for ``body:``) is then read as that key (unless not ``read_as_meant``: a misspelt
        section stays out, as graders count it), so it is reported once, not again as a
        key missing; the part it is in still has its error."""
        present = {key.text for key, _ in mapping.entries}
        for key, _ in mapping.entries:
            if key.text not in allowed:
                hint, meant = self._hint(key.text, allowed)
                self.error(key, f"unknown key {quote(key.text)} in {what}{hint}")
                if read_as_meant and meant is not None and meant not in present:
                    key.text = meant
                    present.add(meant)

    @staticmethod
    def _hint(word: str, allowed: tuple[str, ...]) -> tuple[str, str | None]:
        """What an unknown key probably meant: the hint, and the key (None if no guess)."""
        meant = closest(word, allowed)
        if meant is None and SYNONYMS.get(word.lower()) in allowed:
            meant = SYNONYMS[word.lower()]
        if meant is not None:
            return f"; did you mean {quote(meant)}?", meant
        if word.lower() in BOOLEAN_WORDS:
            return " (note: YAML 1.1 reads this word as a boolean; fbdcheck keeps it as text)", None
        return f"; expected one of: {', '.join(allowed)}", None

    def name(self, key: Scalar, what: str) -> bool:
        """Whether ``key`` is a plain name (letters, digits, _; not starting with a digit).
        A Greek letter is spelt out in place (``β`` is ``beta``), as in expressions."""
        text = key.text
        if (
            not text
            or not (text[0].isalpha() or text[0] == "_")
            or not text.replace("_", "a").isalnum()
        ):
            self.error(key, f"{what} name {quote(text)} must be a plain name (letters, digits, _)")
            return False
        spell_out(key)
        if key.written:
            self.declared.setdefault(key.text, key.written)
        return True

    def entries(self, node: Node | None, what: str) -> list[tuple[Scalar, Node]]:
        """The ``key: value`` entries of a mapping section (none if absent or not a mapping)."""
        m = self.mapping(node, what)
        return m.entries if m else []

    def named(
        self, node: Node | None, what: str, item: str, reserved: dict[str, str] | None = None
    ) -> Iterator[tuple[Scalar, Node]]:
        """The ``name: value`` entries of section ``what`` whose name is plain and not
        ``reserved`` (a reserved name is reported with its message)."""
        seen: dict[str, str] = {}
        for key, value in self.entries(node, what):
            written = key.text
            if not self.name(key, item) or not self.spelt_once(key, written, seen):
                continue
            if reserved and key.text in reserved:
                self.error(key, reserved[key.text])
                continue
            yield key, value

    def spelt_once(self, key: Scalar, written: str, seen: dict[str, str]) -> bool:
        """Whether ``key`` (as ``written``) is the first of its section to spell its name:
        ``β`` after ``beta`` is the same name twice, an error (YAML sees two keys)."""
        first = seen.setdefault(key.text, written)
        if first == written:
            return True
        self.error(
            key,
            f"{quote(written)} and {quote(first)} are the same name, {key.text} (a Greek "
            "letter is the name it spells): declare it once",
            as_written=False,
        )
        return False

    def named_specs(
        self,
        node: Node | None,
        what: str,
        item: str,
        allowed: tuple[str, ...],
        *,
        name_first: bool = False,
        reserved: dict[str, str] | None = None,
    ) -> Iterator[tuple[Scalar, Mapping]]:
        """The ``name: {spec}`` entries of section ``what``: each value a mapping, each name
        plain and not ``reserved``, each spec's keys checked against ``allowed``.

        The value is checked before the name (and a bad value hides a bad name), unless
        ``name_first``; a reserved name is reported with its message, its keys unchecked.
        """
        for key, value in self.entries(node, what):
            if name_first and not self.name(key, item):
                continue
            spec = self.mapping(value, f"{item} {cut(key.text)}")
            if spec is None or not (name_first or self.name(key, item)):
                continue
            if reserved and key.text in reserved:
                self.error(key, reserved[key.text])
                continue
            self.keys(spec, allowed, f"{item} {quote(key.text)}")
            yield key, spec

    def literals(self, node: Node) -> None:
        """Each number in ``node`` (and below) small enough to read (a rubric's points)."""
        from ..load import literal_error

        if isinstance(node, Mapping):
            for _, value in node.entries:
                self.literals(value)
        elif isinstance(node, Sequence):
            for item in node.items:
                self.literals(item)
        elif isinstance(node, Scalar) and (problem := literal_error(node.text.strip())):
            self.error(node, problem)
