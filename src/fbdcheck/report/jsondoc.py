"""The ``--format json`` document (docs/design.md §5, a contract)."""

from __future__ import annotations

import json
from typing import Any, TextIO

from ..results import FileResult, KeyReport


def file_document(r: FileResult) -> dict[str, Any]:
    dof = None
    if r.dof is not None:
        dof = {
            "coordinates": r.dof.coordinates,
            "constraints": r.dof.constraints,
            "dof": r.dof.dof,
            "unknowns": r.dof.unknowns,
            "equations_needed": r.dof.equations_needed,
            "equations_available": r.dof.equations_available,
            "squares_away": r.dof.squares_away,
        }
    return {
        "path": r.path,
        "title": r.title,
        **({"student": r.student} if r.student else {}),
        "status": r.status,
        "errors": [{"line": e.line, "column": e.column, "message": e.message} for e in r.errors],
        "dof": dof,
        "equations": [
            {
                "index": e.index,
                "line": e.line,
                "text": e.text,
                "verdict": e.verdict,
                "target": e.target,
                "message": e.message,
                "diagnosis": [{"kind": d.kind, "message": d.message} for d in e.diagnosis],
                **(
                    {"own_verdict": e.own_verdict, "own_message": e.own_message}
                    if r.key is not None
                    else {}
                ),
            }
            for e in r.equations
        ],
        "answers": [
            {
                "quantity": a.quantity,
                "verdict": a.verdict,
                "expected": a.expected,
                "given": a.given,
                "line": a.line,
                "message": a.message,
                "diagnosis": [{"kind": d.kind, "message": d.message} for d in a.diagnosis],
            }
            for a in r.answers
        ],
        "undetermined": r.undetermined,
        "problems": r.problems,
        **({"key": key_document(r.key)} if r.key is not None else {}),
    }


def key_document(k: KeyReport) -> dict:
    """With ``--key``: the diagram's differences and the renaming of the unknowns."""
    return {
        "path": k.path,
        "diagram": [{"kind": d.kind, "message": d.message} for d in k.diagram],
        "unknowns": k.unknowns,
    }


def render_json(results: list[FileResult], stream: TextIO) -> None:
    """one JSON document (docs/design.md §5, a contract)"""
    json.dump({"files": [file_document(r) for r in results]}, stream, indent=2, ensure_ascii=False)
    stream.write("\n")
