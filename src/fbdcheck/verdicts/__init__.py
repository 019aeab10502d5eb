"""The verdicts stage: the equivalence engine — verdicts by exact randomized rank tests."""

from .engine import RankTester
from .judge import CORRECT, VERDICTS, AnswerVerdict, EquationVerdict, Judge

__all__ = [
    "CORRECT",
    "VERDICTS",
    "AnswerVerdict",
    "EquationVerdict",
    "Judge",
    "RankTester",
]
