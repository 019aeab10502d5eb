"""The table of sections: every top-level key of a problem file, with its reader, the
keys its entries take and its size limit — the one place a section is declared.

The table is in reading order: each reader may rely on the sections above it (points
are read after the frames they are given in, forces after the bodies they act on).
:data:`TOP_LEVEL_KEYS`, the per-section key tuples and :data:`LIMITS` are derived
from it; ``listed`` keeps the order messages list the top-level keys in.

>>> TOP_LEVEL_KEYS[:4]
('title', 'dimension', 'given', 'coordinates')
>>> SECTIONS["contacts"].keys == CONTACT_KEYS
True
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from ..load import Mapping
from .bodies import read_bodies
from .contacts import CONTACT_KEYS, read_contacts
from .declarations import (
    read_coordinates,
    read_dimension,
    read_frames,
    read_given,
    read_points,
    read_speeds,
)
from .impact import read_impact
from .loads import read_couples, read_forces, read_gravity, read_members, read_springs
from .meta import (
    FEEDBACK_PARTS,
    read_draw,
    read_feedback,
    read_lint,
    read_rubric,
    read_student,
    read_title,
)
from .objects import LOOK_KEYS, Scene
from .references import VECTOR_KEYS, SceneReader
from .statements import (
    read_find,
    read_linearize,
    read_moments,
    read_texts,
    read_tolerance,
    read_unknowns,
    read_values,
)

Reader = Callable[[SceneReader, "Section", Mapping, Scene], None]


@dataclass(frozen=True)
class Section:
    """One top-level key of a problem file and how it is read."""

    name: str
    read: Reader
    listed: int  # its place in TOP_LEVEL_KEYS, the order messages list the keys in
    item: str = ""  # one entry, as messages call it: "force"
    keys: tuple[str, ...] = ()  # the keys of an entry's spec (of the section, if one mapping)
    limit: int | None = None  # the most entries (docs/format.md, Limits)
    parts: dict[str, tuple[str, ...]] = field(default_factory=dict)  # keys of a nested spec
    part_limits: dict[str, int] = field(default_factory=dict)  # the most items, per entry


def _table(*sections: Section) -> dict[str, Section]:
    return {s.name: s for s in sections}


SECTIONS: dict[str, Section] = _table(
    Section("title", read_title, 0),
    Section("student", read_student, 25),
    Section(
        "rubric", read_rubric, 26, keys=("force", "dof", "equation", "answer", "partial", "file")
    ),
    Section("feedback", read_feedback, 27, keys=FEEDBACK_PARTS),
    Section("draw", read_draw, 29, limit=100),
    Section("lint", read_lint, 28, keys=("disable",)),
    Section("dimension", read_dimension, 1),
    Section("given", read_given, 2, "given", ("unit", "value"), 100),
    Section("coordinates", read_coordinates, 3, "coordinate", limit=50),
    Section("speeds", read_speeds, 10, "speed", limit=50),
    Section(
        "frames",
        read_frames,
        8,
        "frame",
        ("parent", "angle", "axis", "rotations"),
        20,
        part_limits={"rotations": 6},
    ),
    Section("points", read_points, 4, "point", VECTOR_KEYS, 200),
    Section(
        "bodies",
        read_bodies,
        5,
        "body",
        ("mass", "center", "inertia", "angle", "frame", "about", "particle", "draw"),
        50,
        parts={"draw": LOOK_KEYS},
    ),
    Section(
        "forces",
        read_forces,
        6,
        "force",
        ("body", "between", "at", "vector", "friction", "distributed"),
        200,
        parts={"friction": ("mu", "normal", "slip"), "distributed": ("from", "to", "per_length")},
    ),
    Section("couples", read_couples, 7, "couple", ("body", "moment"), 50),
    Section(
        "springs",
        read_springs,
        11,
        "spring",
        ("body", "between", "at", "anchor", "stiffness", "natural_length", "damping", "length"),
        100,
    ),
    Section("members", read_members, 12, "member", ("between", "at", "force"), 200),
    Section("contacts", read_contacts, 9, "contact", CONTACT_KEYS, 100),
    Section("gravity", read_gravity, 13),
    Section("impact", read_impact, 14, keys=("before", "after", "restitution")),
    Section("unknowns", read_unknowns, 15, "unknown", limit=200),
    Section("find", read_find, 16, "unknown", limit=200),
    Section("constraints", read_texts, 17, "a constraint", limit=50),
    Section("equations", read_texts, 19, "an equation", limit=200),
    Section("moments", read_moments, 18, limit=50),
    Section("answers", read_values, 20, limit=100),
    Section("instant", read_values, 21, limit=100),
    Section("initial", read_values, 22, limit=100),
    Section("tolerance", read_tolerance, 23),
    Section("linearize", read_linearize, 24, keys=("about",)),
)
"""Every section, in reading order."""

TOP_LEVEL_KEYS = tuple(s.name for s in sorted(SECTIONS.values(), key=lambda s: s.listed))
RUBRIC_KEYS = SECTIONS["rubric"].keys
LINT_KEYS = SECTIONS["lint"].keys
FEEDBACK_KEYS = SECTIONS["feedback"].keys
GIVEN_KEYS = SECTIONS["given"].keys
FRAME_KEYS = SECTIONS["frames"].keys
BODY_KEYS = SECTIONS["bodies"].keys
FORCE_KEYS = SECTIONS["forces"].keys
FRICTION_KEYS = SECTIONS["forces"].parts["friction"]
DISTRIBUTED_KEYS = SECTIONS["forces"].parts["distributed"]
MEMBER_KEYS = SECTIONS["members"].keys
LINEARIZE_KEYS = SECTIONS["linearize"].keys
IMPACT_KEYS = SECTIONS["impact"].keys
COUPLE_KEYS = SECTIONS["couples"].keys
SPRING_KEYS = SECTIONS["springs"].keys
SECTION_LIMITS = {s.name: s.limit for s in SECTIONS.values() if s.limit is not None}
LIMITS: dict[str, int] = {
    **SECTION_LIMITS,
    **{part: n for s in SECTIONS.values() for part, n in s.part_limits.items()},
}
"""The most entries each section may have (``rotations``: per frame); docs/format.md,
"Limits", lists the same numbers. Generous: the largest shipped problem has 7 equations
and 5 points, the 50-link pendulum of benchmarks/pendulum.py is within them all."""


def read_sections(r: SceneReader, root: Mapping) -> Scene:
    """The scene: the top-level keys checked (an unknown one is left out, its error among
    ``r.dropped``: fatal unless the scene is built ``partial``), then each section read
    in table order."""
    scene = Scene()
    mark = len(r.errors)
    r.keys(root, TOP_LEVEL_KEYS, "the problem", read_as_meant=False)  # a section left out
    r.dropped += r.errors[mark:]  # a misspelt section (answer:) is a part left out
    del r.errors[mark:]
    for section in SECTIONS.values():
        section.read(r, section, root, scene)
    return scene
