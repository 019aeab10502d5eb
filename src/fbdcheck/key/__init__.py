"""The stage that compares a submission with an instructor's key (``--key``, grading):
the diagrams (:mod:`.diagram`), then every equation and answer judged by the key's
physics (:mod:`.compare`). It returns what it found; it changes no result in place."""

from .compare import OWN_WRONG, judge_against_key, key_report
from .diagram import compare_diagrams

__all__ = ["OWN_WRONG", "compare_diagrams", "judge_against_key", "key_report"]
