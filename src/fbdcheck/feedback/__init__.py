"""The feedback stage: words for verdicts — what each equation is, and for a wrong one, why.

``kinds`` is the registry of diagnosis kinds, ``wording`` registers and words
each of them, ``explanations`` picks the ones that explain an equation.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from .kinds import Diagnosis

if TYPE_CHECKING:
    from .explanations import Feedback, explain, explain_answer, show

__all__ = ["Diagnosis", "Feedback", "explain", "explain_answer", "show"]


def __getattr__(name: str) -> Any:
    """The explaining half, imported when first used: the registry and the diagnoses a
    result holds (``kinds``) need no sympy; a cached regrade never explains anything."""
    if name in __all__:
        return getattr(importlib.import_module(".explanations", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
