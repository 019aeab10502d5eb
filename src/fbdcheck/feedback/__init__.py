"""Stage 6: words for verdicts — what each equation is, and for a wrong one, why."""

from .explain import Diagnosis, Feedback, explain, explain_answer, show

__all__ = ["Diagnosis", "Feedback", "explain", "explain_answer", "show"]
