"""The registry of diagnosis kinds: one entry per kind, the single list of them.

A kind is registered where it is worded (feedback.wording): with
``@diagnosis("missing_force", partial=Fraction(1, 4))`` on the function that
words a :class:`~fbdcheck.mechanics.mistakes.Mistake` of that kind, or with
:func:`declare` for a kind whose message is made elsewhere (a dimension
mismatch, the expected equation, a finding of the diagram comparison). The
entry's docstring is the kind's section of docs/feedback.md
(``python -m fbdcheck.feedback.docs``); its ``partial`` is the rubric's
default partial credit (docs/grading.md); the rubric accepts exactly the
``equation`` kinds in ``partial:``.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

Words = Callable[..., str]


@dataclass
class Diagnosis:
    """One finding about an equation, an answer or a diagram.

    ``message`` is the full explanation (``feedback: full``), ``hint`` the kind and its
    concept without any term of the answer (``feedback: hint``), ``term`` the term to add,
    remove or change, as text ("" where none applies).
    """

    kind: str
    message: str
    subject: str = ""  # the force, couple or body concerned (for rubrics)
    hint: str = ""
    term: str = ""


@dataclass(frozen=True)
class Aim:
    """What a wrong equation was aimed at, for the JSON ``diagnosis`` of docs/feedback.md.

    ``quantity`` is ``force``, ``moment``, ``energy`` or ``constraint``; ``along`` the
    direction of a force or moment equation (``x``, ``normal to the incline``) and
    ``point`` a moment equation's point; ``expected`` the equation as it should read.
    """

    quantity: str
    body: str = ""
    along: str = ""
    point: str = ""
    expected: str = ""


@dataclass(frozen=True)
class Kind:
    """One diagnosis kind: its name, documentation, default credit and message function."""

    name: str
    doc: str  # Markdown: the kind's section of docs/feedback.md ("" for none)
    words: Words | None = None  # (mistake, reference equation, where) -> message
    partial: Fraction = Fraction(0)  # default partial credit in a rubric (0: none)
    equation: bool = True  # in an equation's diagnosis (so a rubric's partial: may name it)
    diagram: str = ""  # as a finding of the diagram comparison (--key): an example message
    extra: bool = False  # an extra force or couple in the diagram (costs the rubric's points)
    hint: str = ""  # the concept, no term: a template of {subject}, {where}, {body}, {point}

    def finding(self, message: str, subject: str = "", **hint: str) -> Diagnosis:
        """A diagnosis of this kind, its hint filled in from ``subject`` and ``hint``."""
        return Diagnosis(self.name, message, subject, self.hinted(subject=subject, **hint))

    def hinted(self, **facts: str) -> str:
        """The hint with the facts of one finding: ``the moment of inertia about P …``."""
        return self.hint.format_map(_Facts(facts)) if self.hint else ""


class _Facts(dict):
    """Facts a hint names; one a finding lacks reads as a neutral word."""

    def __missing__(self, name: str) -> str:
        neutral = {"where": "this equation", "body": "the body", "point": "that point"}
        return neutral.get(name, "the declared point" if name == "about" else "a force")


REGISTRY: dict[str, Kind] = {}


def declare(name: str, doc: str = "", **facts: Any) -> Kind:
    """Register a kind worded elsewhere: ``declare("dimension", "Terms of ...")``."""
    assert name not in REGISTRY, f"diagnosis kind {name!r} registered twice"
    REGISTRY[name] = entry = Kind(name, inspect.cleandoc(doc), **facts)
    return entry


def diagnosis(name: str, **facts: Any) -> Callable[[Words], Words]:
    """Register the message function of a kind; its docstring documents the kind."""

    def register(words: Words) -> Words:
        declare(name, words.__doc__ or "", words=words, **facts)
        return words

    return register


def finding(kind: str, message: str, subject: str = "", **hint: str) -> Diagnosis:
    """A diagnosis of a registered kind (``KeyError`` for a kind nobody registered)."""
    return REGISTRY[kind].finding(message, subject, **hint)


def is_extra(kind: str) -> bool:
    """Whether a diagram finding of this kind is an extra force or couple."""
    entry = REGISTRY.get(kind)
    return entry is not None and entry.extra
