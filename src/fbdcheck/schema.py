"""The JSON Schema (draft-07) of the problem format, for editors (``fbdcheck schema``).

The structure is written here, one builder per section; its top-level keys, each
spec's keys and the contact kinds come from the scene's tables (``fbdcheck.scene``).
Every description and example comes from docs/format.md — the section of each key,
its first paragraph and its YAML example — so the two cannot drift.
``python -m fbdcheck.schema docs/format.md`` regenerates the packaged
``fbd.schema.json``; a test checks it is current.
"""

from __future__ import annotations

import json
import re
import sys
from collections.abc import Callable
from importlib import resources
from pathlib import Path

import yaml

from .scene import (
    BODY_KEYS,
    CONTACT_KEYS,
    CONTACT_KINDS,
    COUPLE_KEYS,
    DISTRIBUTED_KEYS,
    FEEDBACK_KEYS,
    FORCE_KEYS,
    FRAME_KEYS,
    FRICTION_KEYS,
    GIVEN_KEYS,
    IMPACT_KEYS,
    LINEARIZE_KEYS,
    LINT_KEYS,
    MEMBER_KEYS,
    RUBRIC_KEYS,
    SPRING_KEYS,
    TOP_LEVEL_KEYS,
    VECTOR_KEYS,
)
from .scene.impact import MOTION_KEYS, RESTITUTION_KEYS
from .scene.meta import FEEDBACK_LEVELS
from .scene.objects import LOOK_KEYS, SHAPES

SCHEMA_FILE = "fbd.schema.json"
SCHEMA_ID = "https://fbdcheck.example.org/fbd.schema.json"
NAME = {"type": "string", "pattern": r"^[A-Za-z_][A-Za-z0-9_]*$"}
EXPR = {"type": ["string", "number"]}
EXPRS = {"type": "array", "items": EXPR}
NAMES = {"type": "array", "items": NAME}
ENDS = {"oneOf": [NAME, NAMES]}


def obj(properties: dict, required: list[str] | None = None, doc: str = "") -> dict:
    """A mapping with exactly these keys; ``doc`` names its section in docs/format.md."""
    out = {"type": "object", "properties": properties, "additionalProperties": False}
    if required:
        out["required"] = required
    if doc:
        out["$doc"] = doc
    return out


def named(value: dict, doc: str = "") -> dict:
    """A mapping from names to ``value``."""
    out = {"type": "object", "propertyNames": NAME, "additionalProperties": value}
    if doc:
        out["$doc"] = doc
    return out


def documented(node: dict, doc: str) -> dict:
    """``node`` marked with the section of docs/format.md that documents it."""
    return {**node, "$doc": doc}


def vector(doc: str = "") -> dict:
    spec = keyed(
        VECTOR_KEYS,
        {
            "in": documented(NAME, "points/in"),
            "from": documented(NAME, "points/from"),
            "components": documented(EXPRS, "points/components"),
        },
        ["components"],
    )
    out: dict[str, object] = {
        "oneOf": [{"type": "array", "items": EXPR, "minItems": 2, "maxItems": 3}, spec]
    }
    if doc:
        out["$doc"] = doc
    return out


SectionSchema = Callable[[], dict]
SECTION_SCHEMAS: dict[str, SectionSchema] = {}
"""Each section's schema, by name; :func:`structure` lists them in ``TOP_LEVEL_KEYS`` order."""


def section(name: str) -> Callable[[SectionSchema], SectionSchema]:
    """Register the schema of the section ``name`` (a top-level key of the scene table)."""

    def register(build: SectionSchema) -> SectionSchema:
        SECTION_SCHEMAS[name] = build
        return build

    return register


def keyed(
    keys: tuple[str, ...], properties: dict, required: list[str] | None = None, doc: str = ""
) -> dict:
    """:func:`obj` with exactly the scene's ``keys`` for a spec, in their order."""
    if set(properties) != set(keys):
        raise ValueError(f"schema keys {sorted(properties)} are not the scene's {sorted(keys)}")
    return obj({k: properties[k] for k in keys}, required, doc)


def simple(name: str, node: dict) -> None:
    """Register a section whose schema is one documented node."""
    section(name)(lambda: documented(node, name))


UNIT = {"type": ["string", "number"]}
TEXTS = {"type": "array", "items": {"type": "string"}}
VALUES = {"type": "object", "additionalProperties": EXPR}
for _name, _node in (
    ("title", {"type": "string"}),
    ("student", {"type": ["string", "number"]}),
    ("dimension", {"enum": [2, 3]}),
    ("unknowns", NAMES),
    ("find", NAMES),
    ("constraints", EXPRS),
    ("equations", {**TEXTS, "type": ["array", "null"]}),  # none yet: a student's skeleton
    ("answers", VALUES),
    ("instant", VALUES),
    ("initial", VALUES),
    ("tolerance", EXPR),
):
    simple(_name, _node)


@section("given")
def given_schema() -> dict:
    """A unit, or ``{unit, value}``."""
    spec = keyed(GIVEN_KEYS, {"unit": UNIT, "value": EXPR}, doc="given/unit and value")
    return named({"oneOf": [UNIT, spec]}, "given")


@section("coordinates")
def coordinates_schema() -> dict:
    """Names with their units, or a plain list of names."""
    return {"oneOf": [named(UNIT), NAMES], "$doc": "coordinates"}


@section("speeds")
def speeds_schema() -> dict:
    """Names of generalized speeds, each an expression."""
    return named(EXPR, "speeds")


@section("frames")
def frames_schema() -> dict:
    """Frames: a parent and an angle, rotations, or an axis and an angle."""
    rotations = {"type": "array", "items": {"type": "array", "items": EXPR, "minItems": 2}}
    frame = keyed(
        FRAME_KEYS,
        {
            "parent": documented(NAME, "frames/parent"),
            "angle": EXPR,
            "axis": documented(EXPRS, "frames/axis"),
            "rotations": documented(rotations, "frames/rotations"),
        },
    )
    return named(frame, "frames")


@section("points")
def points_schema() -> dict:
    """Points, each a vector (components, or ``{in, from, components}``)."""
    return named(vector(), "points")


@section("bodies")
def bodies_schema() -> dict:
    """Bodies: a mass and a centre, an inertia with an angle (planar) or a frame (3D)."""
    inertia = {
        "oneOf": [EXPR, EXPRS, {"type": "array", "items": EXPRS}],
        "$doc": "bodies/inertia",
    }
    body = keyed(
        BODY_KEYS,
        {
            "mass": documented(EXPR, "bodies/mass"),
            "center": documented(NAME, "bodies/center"),
            "inertia": inertia,
            "angle": documented(EXPR, "bodies/angle"),
            "frame": documented(NAME, "bodies/frame"),
            "about": documented(NAME, "bodies/about"),
            "particle": documented({"type": "boolean"}, "bodies/particle"),
            "draw": keyed(
                LOOK_KEYS,
                {"shape": {"enum": list(SHAPES)}, "size": EXPR, "at": NAME},
                doc="bodies/draw",
            ),
        },
    )  # mass and center are required with coordinates: (structure), not in statics
    return named(body, "bodies")


@section("forces")
def forces_schema() -> dict:
    """Forces: on a body or between two, at a point, a vector or kinetic friction."""
    friction = keyed(
        FRICTION_KEYS,
        {
            "mu": documented(EXPR, "forces/friction/mu"),
            "normal": documented(EXPR, "forces/friction/normal"),
            "slip": documented(vector(), "forces/friction/slip"),
        },
        ["mu", "normal", "slip"],
        "forces/friction",
    )
    distributed = keyed(
        DISTRIBUTED_KEYS,
        {
            "from": documented(NAME, "forces/distributed/from"),
            "to": documented(NAME, "forces/distributed/to"),
            "per_length": documented(vector(), "forces/distributed/per_length"),
        },
        ["from", "to", "per_length"],
        "forces/distributed",
    )
    force = keyed(
        FORCE_KEYS,
        {
            "body": documented(NAME, "forces/body"),
            "between": documented(NAMES, "forces/between"),
            "at": documented(ENDS, "forces/at"),
            "vector": vector("forces/vector"),
            "friction": friction,
            "distributed": distributed,
        },
    )
    return named(force, "forces")


@section("couples")
def couples_schema() -> dict:
    """Couples: a body and a moment (a scalar, or a 3D vector)."""
    moment = documented({"oneOf": [EXPR, EXPRS]}, "couples/moment")
    couple = keyed(COUPLE_KEYS, {"body": NAME, "moment": moment}, ["body", "moment"])
    return named(couple, "couples")


@section("springs")
def springs_schema() -> dict:
    """Springs and dampers: their ends, stiffness, natural length, damping."""
    spring = keyed(
        SPRING_KEYS,
        {
            "body": NAME,
            "between": NAMES,
            "at": ENDS,
            "anchor": documented(NAME, "springs/anchor"),
            "stiffness": documented(EXPR, "springs/stiffness"),
            "natural_length": documented(EXPR, "springs/natural_length"),
            "damping": documented(EXPR, "springs/damping"),
            "length": documented(EXPR, "springs/length"),
        },
    )
    return named(spring, "springs")


@section("members")
def members_schema() -> dict:
    """Two-force members: the two bodies they pin together, the pins, the axial force."""
    member = keyed(
        MEMBER_KEYS,
        {
            "between": documented(NAMES, "members/between"),
            "at": documented(NAMES, "members/at"),
            "force": documented(EXPR, "members/force"),
        },
        ["between", "force"],
    )
    return named(member, "members")


@section("contacts")
def contacts_schema() -> dict:
    """Contacts: a kind (from the scene's table of kinds) and what that kind takes."""
    contact = keyed(
        CONTACT_KEYS,
        {
            "body": NAME,
            "between": NAMES,
            "at": ENDS,
            "kind": documented({"enum": list(CONTACT_KINDS)}, "contacts/kind"),
            "normal": documented(EXPRS, "contacts/normal"),
            "over": documented(NAMES, "contacts/over"),
            "lengths": documented(EXPRS, "contacts/lengths"),
        },
        ["kind"],
    )
    return named(contact, "contacts")


@section("gravity")
def gravity_schema() -> dict:
    """Gravity, a vector."""
    return vector("gravity")


@section("impact")
def impact_schema() -> dict:
    """An impact: the bodies' velocities before and after, the restitutions."""
    motion = keyed(
        MOTION_KEYS,
        {
            "velocity": documented(vector(), "impact/after/velocity"),
            "omega": documented(EXPR, "impact/after/omega"),
        },
    )
    restitution = keyed(
        RESTITUTION_KEYS,
        {
            "body": NAME,
            "between": NAMES,
            "at": NAME,
            "normal": EXPRS,
            "e": documented(EXPR, "impact/restitution/e"),
        },
        ["at", "normal", "e"],
    )
    return keyed(
        IMPACT_KEYS,
        {
            "before": documented(named(motion), "impact/before"),
            "after": documented(named(motion), "impact/after"),
            "restitution": documented(
                {"type": "array", "items": restitution}, "impact/restitution"
            ),
        },
        ["after"],
        "impact",
    )


@section("linearize")
def linearize_schema() -> dict:
    """The equilibrium to linearize about: each coordinate's value."""
    about = documented(VALUES, "linearize/about")
    return keyed(LINEARIZE_KEYS, {"about": about}, doc="linearize")


@section("moments")
def moments_schema() -> dict:
    """For each body, the point its moments are taken about."""
    return named(NAME, "moments")


@section("rubric")
def rubric_schema() -> dict:
    """A key's points per part, and partial credit per diagnosis kind."""
    points = {"type": "number", "minimum": 0}
    fraction = named({"type": "number", "minimum": 0, "maximum": 1})
    numbers = [k for k in RUBRIC_KEYS if k not in ("partial", "file")]
    properties = {k: documented(points, f"rubric/{k}") for k in numbers}
    properties["partial"] = documented(fraction, "rubric/partial")
    properties["file"] = documented({"type": "string", "minLength": 1}, "rubric/file")
    return keyed(RUBRIC_KEYS, properties, doc="rubric")


@section("feedback")
def feedback_schema() -> dict:
    """A key's feedback level for ``grade``: one for every part, or one per part."""
    level = {"enum": list(FEEDBACK_LEVELS)}
    parts = keyed(FEEDBACK_KEYS, {k: documented(level, f"feedback/{k}") for k in FEEDBACK_KEYS})
    return {"oneOf": [level, parts], "$doc": "feedback"}


@section("draw")
def draw_schema() -> dict:
    """The configuration drawn: a number for each name."""
    return named({"type": "number"}, "draw")


@section("lint")
def lint_schema() -> dict:
    """The lint checks silenced in this file."""
    return keyed(LINT_KEYS, {"disable": documented(TEXTS, "lint/disable")}, doc="lint")


def structure() -> dict:
    """The schema without its words: ``$doc`` marks where each section's text goes.

    Its top-level keys are the scene's sections, in ``TOP_LEVEL_KEYS`` order.
    """
    if set(SECTION_SCHEMAS) != set(TOP_LEVEL_KEYS):
        raise ValueError(f"no schema for {set(TOP_LEVEL_KEYS) ^ set(SECTION_SCHEMAS)}")
    return {
        "$schema": "http://json-schema.org/draft-07/schema#",
        "$id": SCHEMA_ID,
        "title": "fbdcheck problem file (version 1)",
        "type": "object",
        "properties": {name: SECTION_SCHEMAS[name]() for name in TOP_LEVEL_KEYS},
        "required": ["bodies"],
        "additionalProperties": False,
        "if": {"required": ["coordinates"]},  # dynamics: every body has a mass and a centre
        "then": {
            "properties": {"bodies": {"additionalProperties": {"required": ["mass", "center"]}}}
        },
    }


HEADING = re.compile(r"^(#{3,5}) (.*)$")


def sections(markdown: str) -> dict[str, tuple[str, object]]:
    """``{"bodies/mass": (first paragraph, example value)}`` from docs/format.md."""
    out: dict[str, tuple[str, object]] = {}
    path: list[str] = []
    lines = markdown.split("\n")
    for i, line in enumerate(lines):
        m = HEADING.match(line)
        if not m:
            continue
        depth = len(m.group(1)) - 3
        keys = re.findall(r"`([^`]+)`", m.group(2))
        if not keys:
            continue
        label = " and ".join(keys) if " and " in m.group(2) else keys[0]
        path = [*path[:depth], label]
        body = []
        for rest in lines[i + 1 :]:
            if rest.startswith("#"):
                break
            body.append(rest)
        text = "\n".join(body)
        paragraph = text.strip().split("\n\n")[0]
        description = " ".join(paragraph.split()) if not paragraph.startswith("```") else ""
        example = None
        block = re.search(r"```yaml\n(.*?)```", text, re.S)
        if block:
            example = dig(yaml.safe_load(block.group(1)), keys[-1])
        out["/".join(path)] = (description, example)
    return out


def dig(value: object, key: str) -> object:
    """The value of ``key`` anywhere in a loaded example (``rubric: {force: 2}`` -> 2)."""
    if isinstance(value, dict):
        if key in value:
            return value[key]
        for v in value.values():
            found = dig(v, key)
            if found is not None:
                return found
    return None


def fill(node: object, docs: dict[str, tuple[str, object]], missing: list[str]) -> object:
    """Replace each ``$doc`` by the description and example of its section."""
    if isinstance(node, list):
        return [fill(n, docs, missing) for n in node]
    if not isinstance(node, dict):
        return node
    out = {k: fill(v, docs, missing) for k, v in node.items() if k != "$doc"}
    if "$doc" in node:
        if node["$doc"] not in docs:
            missing.append(node["$doc"])
        else:
            description, example = docs[node["$doc"]]
            if description:
                out["description"] = description
            if example is not None:
                out["examples"] = [example]
    return out


def build_schema(markdown: str) -> dict:
    """The schema, its words taken from the text of docs/format.md."""
    missing: list[str] = []
    schema = fill(structure(), sections(markdown), missing)
    if missing:
        raise ValueError(f"docs/format.md has no section for {', '.join(missing)}")
    return schema  # type: ignore[return-value]


def schema_text(schema: dict) -> str:
    """The schema as the packaged file spells it."""
    return json.dumps(schema, indent=2, ensure_ascii=False) + "\n"


def packaged_schema() -> str:
    """The schema shipped with fbdcheck (what ``fbdcheck schema`` prints)."""
    return resources.files("fbdcheck").joinpath(SCHEMA_FILE).read_text(encoding="utf-8")


if __name__ == "__main__":  # python -m fbdcheck.schema docs/format.md
    source = Path(sys.argv[1] if len(sys.argv) > 1 else "docs/format.md")
    target = Path(__file__).with_name(SCHEMA_FILE)
    target.write_text(schema_text(build_schema(source.read_text())), encoding="utf-8")
    print(f"wrote {target}")
