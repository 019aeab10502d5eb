"""The stage that compares a submission with an instructor's key (``--key``, grading):
the diagrams (:mod:`.diagram`), then every equation and answer judged by the key's
physics (:mod:`.compare`). It returns what it found; it changes no result in place."""

from .compare import KeyJudgement, judge_against_key, translated
from .diagram import Comparison, compare_diagrams

__all__ = ["Comparison", "KeyJudgement", "compare_diagrams", "judge_against_key", "translated"]
