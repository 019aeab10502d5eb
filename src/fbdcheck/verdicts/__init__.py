"""Stage 5: the equivalence engine — verdicts by exact randomized rank tests."""

from .engine import CheckTimeout, RankTester, time_limit
from .judge import CORRECT, VERDICTS, AnswerVerdict, EquationVerdict, Judge

__all__ = [
    "CORRECT",
    "VERDICTS",
    "AnswerVerdict",
    "CheckTimeout",  # an alias of deadline.OutOfTime, kept for feedback/ (to be removed)
    "EquationVerdict",
    "Judge",
    "RankTester",
    "time_limit",  # an alias of deadline.limit, kept for feedback/ (to be removed)
]
