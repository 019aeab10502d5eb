"""Stage 5: the equivalence engine — verdicts by exact randomized rank tests."""

from .engine import CheckTimeout, RankTester, time_limit
from .judge import CORRECT, VERDICTS, AnswerVerdict, EquationVerdict, Judge

__all__ = [
    "CORRECT",
    "VERDICTS",
    "AnswerVerdict",
    "CheckTimeout",
    "EquationVerdict",
    "Judge",
    "RankTester",
    "time_limit",
]
