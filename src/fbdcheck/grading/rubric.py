"""Points per part of a problem, and a submission's score (docs/grading.md).

The parts come from the key: each force and couple of its diagram, the DOF
count, each reference equation (covered when the student's correct equations
span it, or earned by rank: docs/grading.md), each answer. A ``rubric:`` section
in the key, or a rubric file, sets the points; ``partial`` gives a fraction of an
equation's points for a wrong equation aimed at it whose diagnosis is of a given kind.

>>> Rubric().equation
Fraction(2, 1)
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import TYPE_CHECKING

from ..feedback.kinds import is_extra
from ..feedback.wording import REGISTRY
from ..load import (
    InputInvalid,
    Mapping,
    Node,
    Scalar,
    SourceError,
    literal_error,
    read_problem_file,
)
from ..scene import RUBRIC_KEYS

if TYPE_CHECKING:
    from ..derivation import Key
    from ..results import FileResult

DEFAULT_PARTIAL = {k.name: k.partial for k in REGISTRY.values() if k.equation and k.partial}
"""The registry's default partial credit, for the kinds that have some (the others: 0)."""


@dataclass
class Rubric:
    """Points per force (or couple), for the DOF count, per equation and per answer."""

    force: Fraction = Fraction(1)
    dof: Fraction = Fraction(1)
    equation: Fraction = Fraction(2)
    answer: Fraction = Fraction(2)
    partial: dict[str, Fraction] = field(default_factory=lambda: dict(DEFAULT_PARTIAL))
    file: str = ""  # the file to grade in each submission folder (--file wins)

    def digest(self) -> str:
        """A stable hash, for the result store."""
        text = json.dumps(
            {
                "force": str(self.force),
                "dof": str(self.dof),
                "equation": str(self.equation),
                "answer": str(self.answer),
                "partial": {k: str(v) for k, v in sorted(self.partial.items())},
            },
            sort_keys=True,
        )
        return hashlib.sha256(text.encode()).hexdigest()


def number(node: Scalar, what: str, errors: list[SourceError], at_most: Fraction | None = None):
    """A non-negative exact number from its source text (``0.5`` is 1/2)."""
    too_large = literal_error(node.text.strip())  # 1e5000 would build a 5,000-digit Fraction
    if too_large is not None:
        errors.append(node.error(f"{what}: {too_large}"))
        return None
    try:
        value = Fraction(node.text.strip())
    except (ValueError, ZeroDivisionError):
        errors.append(node.error(f"{what} must be a number, not {node.text!r}"))
        return None
    if value < 0 or (at_most is not None and value > at_most):
        limit = f" and at most {at_most}" if at_most is not None else ""
        errors.append(node.error(f"{what} must be at least 0{limit}"))
        return None
    return value


def file_name(node: Node, errors: list[SourceError]) -> str:
    """A rubric's ``file:``: a file's name or its path inside a submission folder."""
    text = node.text.strip() if isinstance(node, Scalar) else ""
    parts = text.replace("\\", "/").split("/")
    if not text or text.startswith(("/", "\\")) or ".." in parts or ":" in text:
        errors.append(node.error("file: the name of a file in each submission folder (hw3.yaml)"))
        return ""
    return text


def accepts(kind: str) -> bool:
    """Whether a rubric's ``partial:`` may name this diagnosis kind (an equation's kind)."""
    entry = REGISTRY.get(kind)
    return entry is not None and entry.equation


def rubric_from(node: Mapping | None) -> Rubric:
    """A rubric from a ``rubric:`` mapping (defaults for what it leaves out)."""
    rubric = Rubric()
    if node is None:
        return rubric
    errors: list[SourceError] = []
    for key, value in node.entries:
        if key.text == "partial":
            if not isinstance(value, Mapping):
                errors.append(value.error("partial must be a mapping: kind -> fraction"))
                continue
            for kind, fraction in value.entries:
                if not accepts(kind.text):
                    errors.append(kind.error(f"unknown diagnosis kind {kind.text!r}"))
                elif not isinstance(fraction, Scalar):
                    errors.append(fraction.error("a fraction must be a number"))
                elif (
                    f := number(fraction, f"partial {kind.text}", errors, Fraction(1))
                ) is not None:
                    rubric.partial[kind.text] = f
        elif key.text == "file":
            rubric.file = file_name(value, errors)
        elif key.text in RUBRIC_KEYS and isinstance(value, Scalar):
            if (points := number(value, key.text, errors)) is not None:
                setattr(rubric, key.text, points)
        elif key.text in RUBRIC_KEYS:
            errors.append(value.error(f"{key.text} must be a number of points"))
        else:
            errors.append(key.error(f"unknown rubric key {key.text!r}; expected {RUBRIC_KEYS}"))
    if errors:
        raise InputInvalid(errors)
    return rubric


def read_rubric(path: str | Path) -> Rubric:
    """A rubric file: the ``rubric:`` mapping at the top level, or under ``rubric:``."""
    root = read_problem_file(path)
    inner = root.get("rubric")
    return rubric_from(inner if isinstance(inner, Mapping) else root)


@dataclass
class Part:
    name: str  # a column of the gradebook: "force weight", "dof", "equation disk: ...", ...
    points: Fraction
    max: Fraction


@dataclass
class Score:
    parts: list[Part]

    @property
    def total(self) -> Fraction:
        return max(Fraction(0), sum((p.points for p in self.parts), Fraction(0)))

    @property
    def max(self) -> Fraction:
        return sum((p.max for p in self.parts), Fraction(0))


def part_names(key: Key) -> list[str]:
    """The gradebook's columns for a key, in a fixed order."""
    model = key.judge.mech.model
    names = [f"force {f.name}" for f in model.forces]
    names += [f"couple {c.name}" for c in model.couples]
    names += ["extra forces", "dof"]
    names += [f"equation {r.label}" for r in key.judge.mech.reference]
    names += [f"answer {q.text}" for q, _ in model.answers]
    return names


def score(result: FileResult, key: Key, rubric: Rubric) -> Score:
    """The points a graded submission earns, part by part."""
    assert result.key is not None
    model = key.judge.mech.model
    lost = {  # a finding's subject names one force, or several ("normal, friction")
        name
        for d in result.key.diagram
        if d.subject and not is_extra(d.kind)
        for name in d.subject.split(", ")
    }
    parts = [
        Part(f"force {f.name}", rubric.force * (f.name not in lost), rubric.force)
        for f in model.forces
    ]
    parts += [
        Part(f"couple {c.name}", rubric.force * (c.name not in lost), rubric.force)
        for c in model.couples
    ]
    extras = sum(is_extra(d.kind) for d in result.key.diagram)
    parts.append(Part("extra forces", -rubric.force * extras, Fraction(0)))
    parts.append(Part("dof", rubric.dof * result.key.same_dof, rubric.dof))
    for i, reference in enumerate(key.judge.mech.reference):
        if i < len(result.key.credited) and result.key.credited[i]:
            earned = rubric.equation
        else:
            kinds = result.key.aimed[i] if i < len(result.key.aimed) else []
            earned = rubric.equation * max((rubric.partial.get(k, 0) for k in kinds), default=0)
        parts.append(Part(f"equation {reference.label}", Fraction(earned), rubric.equation))
    for quantity, _ in model.answers:
        right = result.key.answers.get(quantity.text) == "correct"
        parts.append(Part(f"answer {quantity.text}", rubric.answer * right, rubric.answer))
    return Score(parts)
