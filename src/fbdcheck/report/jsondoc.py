"""The ``--format json`` document (docs/design.md §5, a contract).

What it holds follows the result's feedback level (``report.levels.at_level``): at
``full`` each equation aimed at a reference equation also has its ``expected`` equation,
``quantity``, ``body``, ``along`` and ``point``, and each diagnosis its ``hint`` and
``term``; below ``full`` none of these, and an answer's ``expected`` is null.
"""

from __future__ import annotations

import json
from typing import Any, TextIO

from ..feedback.kinds import Aim, Diagnosis
from ..results import EquationResult, FileResult, KeyReport


def file_document(r: FileResult) -> dict[str, Any]:
    dof = None
    if r.dof is not None:
        dof = {
            "coordinates": r.dof.coordinates,
            "constraints": r.dof.constraints,
            "dof": r.dof.dof,
            "unknowns": r.dof.unknowns,
            "equations_needed": r.dof.equations_needed,
            "needed": r.dof.needed,
            "equations_available": r.dof.equations_available,
            "squares_away": r.dof.squares_away,
            "statics": r.dof.statics,
            "indeterminate": r.dof.indeterminate,
            "zero_force": r.dof.zero_force,
            "linearized_about": r.dof.linearized_about,
        }
    return {
        "path": r.path,
        "title": r.title,
        **({"student": r.student} if r.student else {}),
        "status": r.status,
        "errors": [{"line": e.line, "column": e.column, "message": e.message} for e in r.errors],
        "dof": dof,
        "equations": [equation_document(e, r) for e in r.equations],
        "answers": [
            {
                "quantity": a.quantity,
                "verdict": a.verdict,
                "expected": a.expected,
                "given": a.given,
                "line": a.line,
                "message": a.message,
                "diagnosis": diagnosis_document(a.diagnosis, r.feedback.answers),
            }
            for a in r.answers
        ],
        "undetermined": r.undetermined,
        "problems": r.problems,
        **({"key": key_document(r.key, r.feedback.diagram)} if r.key is not None else {}),
        "feedback": r.feedback.shown(),
    }


def equation_document(e: EquationResult, r: FileResult) -> dict[str, Any]:
    """One equation; at ``full``, what it was aimed at too (:func:`aim_document`)."""
    full = r.feedback.equations == "full"
    return {
        "index": e.index,
        "line": e.line,
        "text": e.text,
        "verdict": e.verdict,
        "target": e.target,
        "message": e.message,
        "diagnosis": diagnosis_document(e.diagnosis, r.feedback.equations),
        **(aim_document(e) if full else {}),
        **(
            {"own_verdict": e.own_verdict, "own_message": e.own_message}
            if r.key is not None
            else {}
        ),
    }


def aim_document(e: EquationResult) -> dict[str, str]:
    """What a wrong equation was aimed at: the equation as it should read (``expected``),
    its ``quantity`` (force, moment, energy, constraint), ``body``, ``along`` and ``point``
    (each left out where it does not apply; all of them for an equation aimed at none)."""
    reference = [d.message for d in e.diagnosis if d.kind == "reference"]
    aim = e.aim or Aim("", expected=reference[-1] if reference else "")
    found = {
        "expected": aim.expected,
        "quantity": aim.quantity,
        "body": aim.body,
        "along": aim.along,
        "point": aim.point,
    }
    return {k: v for k, v in found.items() if v}


def diagnosis_document(diagnosis: list[Diagnosis], level: str) -> list[dict[str, str]]:
    """The findings: ``kind`` and ``message``; at ``full`` their ``hint`` and ``term`` too."""
    if level != "full":
        return [{"kind": d.kind, "message": d.message} for d in diagnosis]
    return [
        {"kind": d.kind, "message": d.message, "hint": d.hint, "term": d.term} for d in diagnosis
    ]


def key_document(k: KeyReport, level: str = "full") -> dict:
    """With ``--key``: the diagram's differences and the renaming of the unknowns."""
    return {
        "path": k.path,
        "diagram": diagnosis_document(k.diagram, level),
        "unknowns": k.unknowns,
    }


def render_json(results: list[FileResult], stream: TextIO) -> None:
    """one JSON document (docs/design.md §5, a contract)"""
    json.dump({"files": [file_document(r) for r in results]}, stream, indent=2, ensure_ascii=False)
    stream.write("\n")
