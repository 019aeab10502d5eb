"""The feedback stage: words for verdicts — what each equation is, and for a wrong one, why.

``kinds`` is the registry of diagnosis kinds, ``wording`` registers and words
each of them, ``explain`` picks the ones that explain an equation.
"""

from .explain import Diagnosis, Feedback, explain, explain_answer, show

__all__ = ["Diagnosis", "Feedback", "explain", "explain_answer", "show"]
