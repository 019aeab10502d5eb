"""What a feedback level reveals (``--feedback verdict|hint|full``; docs/feedback.md).

:func:`at_level` is the one place a result is cut down to a level: every report (text,
JSON, Markdown, HTML) and every grading output renders what it returns, and the
result it is given is left as it is (a grade is scored on the whole of it).

- ``full``: the result as it is.
- ``hint``: each message replaced by its hint, each diagnosis by its kind and concept
  (``message`` = its hint), the ``reference`` diagnosis (the expected equation) dropped,
  no ``term``, no aim; an answer's expected value withheld.
- ``verdict``: each equation and answer says right or wrong (an undecided or unparsed one
  keeps its reason, which holds no answer) with its line; no diagnosis, no target, no
  expected value; a diagram that differs from the key's is one finding saying so.
"""

from __future__ import annotations

from dataclasses import replace

from ..feedback.kinds import REGISTRY, Diagnosis
from ..feedback.levels import DIAGRAM_DIFFERS, FULL, VERDICT_WORDS, Levels
from ..results import AnswerResult, EquationResult, FileResult, KeyReport

__all__ = ["at_level", "hinted", "said"]


def at_level(result: FileResult, levels: Levels | str) -> FileResult:
    """A copy of ``result`` showing what ``levels`` reveal (a level for every part, or one
    per part: equations, answers, diagram)."""
    if isinstance(levels, str):
        levels = Levels.every(levels)
    if levels == FULL:
        return replace(result, feedback=FULL)
    return replace(
        result,
        equations=[_equation(e, levels) for e in result.equations],
        answers=[_answer(a, levels.answers) for a in result.answers],
        key=_key(result.key, levels.diagram) if result.key is not None else None,
        feedback=levels,
    )


def said(verdict: str, message: str) -> str:
    """An equation's message at ``verdict``: right or wrong; an undecided or unparsed one
    keeps its reason."""
    return VERDICT_WORDS.get(verdict, message)


def hinted(d: Diagnosis) -> Diagnosis | None:
    """A diagnosis at ``hint``: its kind and concept, no term; None for the expected
    equation. A finding without a hint of its own gets its kind's, else the kind in words."""
    if d.kind == "reference":
        return None
    entry = REGISTRY.get(d.kind)
    hint = d.hint or (entry.hinted(subject=d.subject) if entry is not None else "")
    hint = hint or d.kind.replace("_", " ")
    return Diagnosis(d.kind, hint, d.subject, hint)


def _equation(e: EquationResult, levels: Levels) -> EquationResult:
    """One equation at ``levels.equations`` (its ``diagram`` finding at ``levels.diagram``)."""
    level = levels.equations
    if level == "full":
        diagnosis = [_finding(d, levels.diagram) if d.kind == "diagram" else d for d in e.diagnosis]
        return replace(e, diagnosis=[d for d in diagnosis if d is not None])
    own = e.own_message
    if level == "verdict":
        message = said(e.verdict, e.message)
        if own is not None and e.own_verdict is not None:
            own = said(e.own_verdict, own)
        return replace(
            e,
            target=None,
            message=message,
            hint="",
            diagnosis=[],
            aim=None,
            own_message=own,
            own_hint="",
        )
    found = [_finding(d, levels.diagram if d.kind == "diagram" else "hint") for d in e.diagnosis]
    if own is not None:
        own = e.own_hint or own
    return replace(
        e,
        message=e.hint or e.message,
        hint="",
        diagnosis=[d for d in found if d is not None],
        aim=None,
        own_message=own,
        own_hint="",
    )


def _finding(d: Diagnosis, level: str) -> Diagnosis | None:
    """One finding at ``level``: as it is, its hint, or (``verdict``) none — but a finding of
    the diagram, which at ``verdict`` only says that the diagram differs."""
    if level == "full":
        return d
    if level == "hint":
        return hinted(d)
    return Diagnosis("diagram", DIAGRAM_DIFFERS) if d.kind == "diagram" else None


def _answer(a: AnswerResult, level: str) -> AnswerResult:
    """One answer at ``level``: below ``full`` no expected value; at ``verdict`` no diagnosis
    (its message, the reason it is undecided or unparsed, holds no answer)."""
    if level == "full":
        return a
    found = [hinted(d) for d in a.diagnosis] if level == "hint" else []
    return replace(a, expected=None, diagnosis=[d for d in found if d is not None])


def _key(k: KeyReport, level: str) -> KeyReport:
    """The diagram against the key at ``level``: its findings as they are, as hints, or one
    finding that it differs (with nothing of the key's at ``verdict``)."""
    if level == "full":
        return k
    if level == "hint":  # the student's own arrows marked; nothing of the key's drawn
        found = [hinted(d) for d in k.diagram]
        own = [replace(m, at=(), point="") for m in k.marks if m.kind != "missing"]
        return replace(k, diagram=[d for d in found if d is not None], marks=own)
    differs = [Diagnosis("diagram", DIAGRAM_DIFFERS)] if k.diagram else []
    return replace(k, diagram=differs, unknowns={}, aimed=[], marks=[])
