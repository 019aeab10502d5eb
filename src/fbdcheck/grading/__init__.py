"""Batch grading (``fbdcheck grade``): a class against one key, reproducibly.

After the report stage: it checks submissions (check), serializes the results
(report.jsondoc) and writes gradebooks (one :class:`Gradebook` per ``--format``, in
:data:`GRADEBOOKS`). The CLI adds the progress bar.
"""

from .batch import Grader, Options, grade
from .gradebooks import GRADEBOOKS, Gradebook
from .isolation import Limits
from .rubric import Rubric
from .store import ResultStore
from .submissions import NoSubmissions, Submission, find_submissions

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
]
