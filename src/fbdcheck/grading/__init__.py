"""Batch grading (``fbdcheck grade``): a class against one key, reproducibly.

After the report stage: it checks submissions (check), serializes the results
(report.jsondoc) and writes gradebooks (one :class:`Gradebook` per ``--format``, in
:data:`GRADEBOOKS`). The CLI adds the progress bar.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .batch import Grader, Options, grade
    from .gradebooks import GRADEBOOKS, Gradebook
    from .isolation import Limits
    from .rubric import Rubric
    from .store import ResultStore
    from .submissions import NoSubmissions, Submission, find_submissions, layout_warnings

_HOMES = {
    "Grader": "batch",
    "Options": "batch",
    "grade": "batch",
    "GRADEBOOKS": "gradebooks",
    "Gradebook": "gradebooks",
    "Limits": "isolation",
    "Rubric": "rubric",
    "ResultStore": "store",
    "NoSubmissions": "submissions",
    "Submission": "submissions",
    "find_submissions": "submissions",
    "layout_warnings": "submissions",
}
__all__ = [
    "GRADEBOOKS",
    "Gradebook",
    "Grader",
    "Limits",
    "NoSubmissions",
    "Options",
    "ResultStore",
    "Rubric",
    "Submission",
    "find_submissions",
    "grade",
    "layout_warnings",
]


def __getattr__(name: str) -> Any:
    """Each name from its module, imported when first used: ``fbdcheck --help`` and a
    regrade served from the store import only what they use."""
    if name in _HOMES:
        return getattr(importlib.import_module(f".{_HOMES[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
