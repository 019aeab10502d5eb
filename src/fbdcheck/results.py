"""What checking a file found, as plain data: the reporters, the linter and the grader
read it; it knows nothing of rendering.

>>> FileResult("p.yaml").exit_code
0
"""

from __future__ import annotations

import enum
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from .feedback.kinds import Aim, Diagnosis
from .feedback.levels import FULL, Levels
from .load import SourceError

if TYPE_CHECKING:  # annotations only: reading a result needs no mechanics (nor sympy)
    from .mechanics import DegreesOfFreedom
    from .mechanics.model import Model


class ProblemKind(enum.Enum):
    """What a finding about the scene itself is about (lint reports each kind its own way)."""

    UNITS = "units"  # terms of different dimensions in a reference equation or constraint
    SQUARES_AWAY = "squares-away"  # unknowns the scene's equations leave free
    PHYSICS = "physics"  # the scene contradicts itself (third law, a contact)
    UNDEFINED = "undefined"  # no sample point where the scene is defined
    INCOMPLETE = "incomplete"  # a step ran out of time: not done
    MISSING = "missing"  # statics, indeterminate: an independent equation left out
    NO_EQUATIONS = "no-equations"  # neither equations nor answers written yet


class Problem(str):
    """A finding about the scene: the sentence reports print (it *is* that string, so
    reports and the JSON document are unchanged), its :class:`ProblemKind`, and where in
    the file it is, if one place is (``line``, ``column``: lint points there).

    >>> p = Problem("units: in ΣF_x on b, ...", ProblemKind.UNITS)
    >>> (p.kind.value, p.startswith("units"), p.line)
    ('units', True, None)
    """

    kind: ProblemKind
    line: int | None
    column: int | None

    def __new__(
        cls, message: str, kind: ProblemKind, line: int | None = None, column: int | None = None
    ) -> Problem:
        self = super().__new__(cls, message)
        self.kind, self.line, self.column = kind, line, column
        return self

    def __reduce__(self) -> tuple:  # worker processes send results back pickled
        return (Problem, (str(self), self.kind, self.line, self.column))


UNDEFINED = Problem(
    "no sample point was found where every expression of the scene is defined "
    "(a division by zero at the given instant, or square roots of sums, which are defined at "
    "half the points); equations that depend on them "
    "are undecided",
    ProblemKind.UNDEFINED,
)
"""The finding of a scene undefined at every sample point (in one wording everywhere)."""


@dataclass
class EquationResult:
    index: int
    line: int
    text: str
    verdict: str
    target: str | None
    message: str
    diagnosis: list[Diagnosis] = field(default_factory=list)
    hint: str = ""  # the message without any term of the answer ("" when message is one)
    aim: Aim | None = None  # for a wrong equation: what it was aimed at
    own_verdict: str | None = None  # with --key: the verdict against the student's own diagram
    own_message: str | None = None
    own_hint: str = ""  # own_message without any term of the answer ("" when it is one)
    sides: tuple | None = field(default=None, repr=False)  # (lhs, rhs) as parsed, for typesetting


@dataclass
class DiagramMark:
    """Where the student's diagram differs from the key's, for the picture of it: a force
    of the student's that is ``extra``, ``reversed``, ``misplaced`` (``at``: where the key
    applies it) or has the ``wrong`` components; or one of the key's ``missing`` from it
    (``vector`` and ``at``: the key's force and point, in the key's symbols)."""

    kind: str
    body: str  # the student's body
    force: str = ""  # the student's force ("" for a missing one)
    name: str = ""  # the key's force
    vector: tuple = ()
    at: tuple = ()
    point: str = ""  # the key's point of application, by name


@dataclass
class KeyReport:
    path: str
    diagram: list[Diagnosis] = field(default_factory=list)  # how the diagram differs
    unknowns: dict[str, str] = field(default_factory=dict)  # student's unknown -> key's terms
    covered: list[bool] = field(default_factory=list)  # per key reference equation
    credited: list[bool] = field(default_factory=list)  # covered, or earned by rank (turned axes)
    aimed: list[list[str]] = field(default_factory=list)  # kinds of wrong equations aimed at it
    answers: dict[str, str] = field(default_factory=dict)  # key's quantity -> verdict
    same_dof: bool = False  # the student's diagram has the key's DOF and enough equations
    marks: list[DiagramMark] = field(default_factory=list)  # the differences, to draw


@dataclass
class AnswerResult:
    quantity: str
    verdict: str
    expected: str | None
    given: str
    line: int
    message: str = ""
    diagnosis: list[Diagnosis] = field(default_factory=list)


@dataclass
class FileResult:
    path: str
    title: str = ""
    student: str = ""  # the student: field, if the file has one
    status: str = "pass"  # "pass", "fail", "invalid"
    errors: list[SourceError] = field(default_factory=list)
    dof: DegreesOfFreedom | None = None
    equations: list[EquationResult] = field(default_factory=list)
    answers: list[AnswerResult] = field(default_factory=list)
    undetermined: list[str] = field(default_factory=list)
    problems: list[Problem] = field(default_factory=list)  # scene-level findings
    key: KeyReport | None = None  # with --key: how the diagram and equations compare
    model: Model | None = field(default=None, repr=False)  # for the picture (not serialized)
    feedback: Levels = FULL  # what it reveals, per part (report.levels.at_level)

    @property
    def exit_code(self) -> int:
        return {"pass": 0, "fail": 1, "invalid": 2}[self.status]


def status_of(result: FileResult) -> str:
    """``invalid`` (errors), ``fail`` (any mistake, undecided or finding) or ``pass``."""
    if result.errors:
        return "invalid"
    mistakes = (
        any(e.verdict in ("wrong", "undecided") for e in result.equations)
        or any(a.verdict != "correct" for a in result.answers)
        or result.undetermined
        or result.problems
        or (result.key is not None and result.key.diagram)
    )
    return "fail" if mistakes else "pass"


def further_diagnoses(message: str, found: Sequence[tuple[str, str]]) -> list[tuple[str, str, str]]:
    """What to show under an equation's message of its diagnoses (kind, message), each as
    (label, kind, message): the expected equation (``expected``) and each other reading
    (``or perhaps``: it explains the equation alone) — not the first, which is the message,
    nor the second slip of a pair, which the message already says."""
    return [
        ("expected" if kind == "reference" else "or perhaps", kind, text)
        for kind, text in found[1:]
        if text not in message
    ]


def undetermined_message(names: list[str], equations: list[tuple[int, str]]) -> str:
    """What a report says when the correct equations leave ``names`` undetermined — in one
    wording everywhere. An equation may be missing, or be there and not right yet
    (``equations``: each one's number and verdict): then the sentence says which.

    >>> undetermined_message(["N"], [(1, "matches")])
    'Your correct equations leave N undetermined: an equation is missing.'
    >>> undetermined_message(["N"], [(1, "matches"), (2, "unparsed")]).split(": ")[1]
    'equation 2 cannot be read yet; fix it, or an equation is missing.'
    >>> undetermined_message(["N"], [(1, "undecided")]).split(": ")[1]
    'equation 1 could not be decided, or an equation is missing.'
    """
    unread = [i for i, verdict in equations if verdict == "unparsed"]
    open_ = [i for i, verdict in equations if verdict == "undecided"]  # perhaps right
    settled = ("matches", "combination", "unparsed", "undecided")
    other = [i for i, verdict in equations if verdict not in settled]
    parts = []
    if unread:
        parts.append(f"{_numbered(unread)} cannot be read yet")
    if other:
        parts.append(f"{_numbered(other)} {'is' if len(other) == 1 else 'are'} not right yet")
    if open_:
        parts.append(f"{_numbered(open_)} could not be decided")
    start = f"Your correct equations leave {', '.join(names)} undetermined: "
    if not parts:
        return start + "an equation is missing."
    if not unread and not other:  # undecided only: nothing to fix for certain
        return start + f"{parts[0]}, or an equation is missing."
    fix = "it" if len(unread) + len(other) == 1 else "them"
    return start + f"{' and '.join(parts)}; fix {fix}, or an equation is missing."


def _numbered(indices: list[int]) -> str:
    """``equation 2``, ``equations 2 and 3``, ``equations 1, 2 and 4``."""
    if len(indices) == 1:
        return f"equation {indices[0]}"
    return "equations " + ", ".join(map(str, indices[:-1])) + f" and {indices[-1]}"


class KeyInvalid(Exception):
    """The key itself cannot be checked; ``result`` says why (file, line, column)."""

    def __init__(self, result: FileResult):
        super().__init__(f"the key {result.path} is not valid")
        self.result = result
