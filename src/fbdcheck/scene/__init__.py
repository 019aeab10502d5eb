"""The scene stage: the validated scene — what the student drew, still as located text.

:func:`build_scene` checks the structure of a problem file (keys, kinds of
values, references between bodies, points and forces) and reports *every*
problem at once. Expressions stay text here; the next stage parses them.

The package: :mod:`.objects` (the scene's dataclasses), :mod:`.nodes` (YAML-shape
primitives), :mod:`.references` (references to declared names, vectors),
:mod:`.sections` (the table of sections and their readers, in :mod:`.meta`,
:mod:`.declarations`, :mod:`.bodies`, :mod:`.loads`, :mod:`.contacts` and
:mod:`.statements`), :mod:`.equilibrium` (the bodies of a statics scene, completed) and
:mod:`.checks` (checks across sections).

>>> from fbdcheck.load import parse_yaml
>>> scene = build_scene(parse_yaml("coordinates: {x: m}\\npoints: {C: [x, 0]}\\n"
...     "bodies: {b: {mass: m, center: C}}\\ngiven: {m: kg}\\n"))
>>> scene.bodies["b"].is_particle
True
"""

from __future__ import annotations

from ..load import InputInvalid, Mapping, SourceError
from .checks import duplicate_names, within_limits
from .contacts import CONTACT_KEYS, CONTACT_KINDS, CONTACT_KINDS_TABLE, ContactKind, KindSpec
from .equilibrium import complete_bodies
from .nodes import MAX_HINT_NAME, did_you_mean, finite_number, listing, size
from .objects import (
    AXES,
    CENTER,
    ICR,
    INERTIAL,
    Body,
    Contact,
    Coordinate,
    Couple,
    DistributedSpec,
    Force,
    Frame,
    FrictionSpec,
    Given,
    Scene,
    Spring,
    VectorSpec,
)
from .references import VECTOR_KEYS, SceneReader
from .sections import (
    BODY_KEYS,
    COUPLE_KEYS,
    DISTRIBUTED_KEYS,
    FEEDBACK_KEYS,
    FORCE_KEYS,
    FRAME_KEYS,
    FRICTION_KEYS,
    GIVEN_KEYS,
    IMPACT_KEYS,
    LIMITS,
    LINEARIZE_KEYS,
    LINT_KEYS,
    MEMBER_KEYS,
    RUBRIC_KEYS,
    SECTION_LIMITS,
    SECTIONS,
    SPRING_KEYS,
    TOP_LEVEL_KEYS,
    Section,
    read_sections,
)


def build_scene(root: Mapping, partial: bool = False) -> Scene:
    """Validate a parsed problem file; raise :class:`InputInvalid` listing every problem.

    A section over its :data:`LIMITS` stops the build at once: nothing else is looked at.
    With ``partial``, a force or couple with errors is left out of the scene instead, its
    errors kept in ``scene.dropped`` (a grader charges that part, not the file); any other
    error still raises, with those.
    """
    reader = SceneReader()
    within_limits(reader, root, SECTION_LIMITS)
    if reader.errors:
        raise InputInvalid(reader.errors)
    scene = read_sections(reader, root)
    complete_bodies(reader, scene)
    duplicate_names(reader, scene)
    if reader.errors or (reader.dropped and not partial):
        raise InputInvalid(in_source_order(reader.errors + reader.dropped))
    scene.dropped = in_source_order(reader.dropped)
    return scene


def in_source_order(errors: list[SourceError]) -> list[SourceError]:
    """Errors by line and column, each once."""
    return sorted(set(errors), key=lambda e: (e.line, e.column))


__all__ = [
    "AXES",
    "BODY_KEYS",
    "CENTER",
    "CONTACT_KEYS",
    "CONTACT_KINDS",
    "CONTACT_KINDS_TABLE",
    "COUPLE_KEYS",
    "DISTRIBUTED_KEYS",
    "FEEDBACK_KEYS",
    "FORCE_KEYS",
    "FRAME_KEYS",
    "FRICTION_KEYS",
    "GIVEN_KEYS",
    "ICR",
    "INERTIAL",
    "LIMITS",
    "IMPACT_KEYS",
    "LINEARIZE_KEYS",
    "LINT_KEYS",
    "MEMBER_KEYS",
    "MAX_HINT_NAME",
    "RUBRIC_KEYS",
    "SECTIONS",
    "SECTION_LIMITS",
    "SPRING_KEYS",
    "TOP_LEVEL_KEYS",
    "VECTOR_KEYS",
    "Body",
    "Contact",
    "ContactKind",
    "Coordinate",
    "Couple",
    "DistributedSpec",
    "Force",
    "Frame",
    "FrictionSpec",
    "Given",
    "KindSpec",
    "Scene",
    "SceneReader",
    "Section",
    "Spring",
    "VectorSpec",
    "build_scene",
    "did_you_mean",
    "in_source_order",
    "finite_number",
    "listing",
    "size",
]
