"""Feedback levels: how much of the feedback a student is shown (``--feedback``, and a key's
``feedback:`` for ``fbdcheck grade``), per part of the report.

- ``full``: everything — the diagnoses, the expected equation, the expected answer;
- ``hint``: each finding's kind and concept (:attr:`Diagnosis.hint`), never a term of the
  answer: no expected equation or answer, no ``term``;
- ``verdict``: right or wrong, and the line; no diagnosis, no kind.

The parts are the ``equations``, the ``answers`` and, against a key, the ``diagram``
(its findings). ``report.levels.at_level`` applies a :class:`Levels` to a result.

>>> Levels.every("hint").of("answers")
'hint'
>>> Levels.read({"answers": "verdict"}, default="hint").shown()
{'equations': 'hint', 'answers': 'verdict', 'diagram': 'hint'}
"""

from __future__ import annotations

from dataclasses import dataclass, fields

from ..scene.meta import FEEDBACK_LEVELS, FEEDBACK_PARTS

LEVELS = FEEDBACK_LEVELS
"""The levels, least revealing first."""
PARTS = FEEDBACK_PARTS
"""The parts of a report a level is set for."""

VERDICT_WORDS = {
    "matches": "correct",
    "combination": "correct",
    "wrong": "wrong",
    "vacuous": "vacuous: it carries no information",
}
"""An equation's message at ``verdict``, by its verdict (``undecided`` and ``unparsed``
keep theirs: the reason, which holds no answer)."""
DIAGRAM_DIFFERS = "your diagram differs from the key's"
"""The one finding of a diagram that differs from the key's, at ``verdict``."""


@dataclass(frozen=True)
class Levels:
    """The level of each part of a report."""

    equations: str = "full"
    answers: str = "full"
    diagram: str = "full"

    def __post_init__(self) -> None:
        for f in fields(self):
            if getattr(self, f.name) not in LEVELS:
                raise ValueError(
                    f"feedback {f.name}: {getattr(self, f.name)!r} is not one of "
                    f"{', '.join(LEVELS)}"
                )

    @classmethod
    def every(cls, level: str) -> Levels:
        """One level for every part."""
        return cls(*[level] * len(PARTS))

    @classmethod
    def read(cls, value: str | dict[str, str], default: str = "full") -> Levels:
        """A level for every part, or a mapping of parts to levels (a part not named gets
        ``default``)."""
        if isinstance(value, str):
            return cls.every(value)
        return cls(**{part: value.get(part, default) for part in PARTS})

    def of(self, part: str) -> str:
        return getattr(self, part)

    @property
    def full(self) -> bool:
        """Whether every part is shown in full (nothing is withheld)."""
        return all(self.of(p) == "full" for p in PARTS)

    def shown(self) -> dict[str, str]:
        """Each part's level, as the JSON document's ``feedback`` spells it."""
        return {p: self.of(p) for p in PARTS}

    def digest(self) -> str:
        """The levels as one string (for the result store's keys)."""
        return ",".join(f"{p}={self.of(p)}" for p in PARTS)


FULL = Levels()
HINT = Levels.every("hint")
