"""The JSON Schema (draft-07) of the problem format, for editors (``fbdcheck schema``).

The structure is written here; every description and example comes from
docs/format.md — the section of each key, its first paragraph and its YAML
example — so the two cannot drift. ``python -m fbdcheck.schema docs/format.md``
regenerates the packaged ``fbd.schema.json``; a test checks it is current.
"""

from __future__ import annotations

import json
import re
import sys
from importlib import resources
from pathlib import Path

import yaml

SCHEMA_FILE = "fbd.schema.json"
SCHEMA_ID = "https://fbdcheck.example.org/fbd.schema.json"
NAME = {"type": "string", "pattern": r"^[A-Za-z_][A-Za-z0-9_]*$"}
EXPR = {"type": ["string", "number"]}
EXPRS = {"type": "array", "items": EXPR}
NAMES = {"type": "array", "items": NAME}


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
    return {**node, "$doc": doc}


def vector(doc: str = "") -> dict:
    spec = obj(
        {
            "in": documented(NAME, "points/in"),
            "from": documented(NAME, "points/from"),
            "components": documented(EXPRS, "points/components"),
        },
        ["components"],
    )
    out = {"oneOf": [{"type": "array", "items": EXPR, "minItems": 2, "maxItems": 3}, spec]}
    if doc:
        out["$doc"] = doc
    return out


def structure() -> dict:
    """The schema without its words: ``$doc`` marks where each section's text goes."""
    unit = {"type": ["string", "number"]}
    frame = obj(
        {
            "parent": documented(NAME, "frames/parent"),
            "angle": EXPR,
            "axis": documented(EXPRS, "frames/axis"),
            "rotations": documented(
                {"type": "array", "items": {"type": "array", "items": EXPR, "minItems": 2}},
                "frames/rotations",
            ),
        }
    )
    inertia = {
        "oneOf": [EXPR, EXPRS, {"type": "array", "items": EXPRS}],
        "$doc": "bodies/inertia",
    }
    body = obj(
        {
            "mass": documented(EXPR, "bodies/mass"),
            "center": documented(NAME, "bodies/center"),
            "inertia": inertia,
            "angle": documented(EXPR, "bodies/angle"),
            "frame": documented(NAME, "bodies/frame"),
            "about": documented(NAME, "bodies/about"),
        },
        ["mass", "center"],
    )
    ends = {"oneOf": [NAME, NAMES]}
    friction = obj(
        {
            "mu": documented(EXPR, "forces/friction/mu"),
            "normal": documented(EXPR, "forces/friction/normal"),
            "slip": documented(vector(), "forces/friction/slip"),
        },
        ["mu", "normal", "slip"],
        "forces/friction",
    )
    force = obj(
        {
            "body": documented(NAME, "forces/body"),
            "between": documented(NAMES, "forces/between"),
            "at": documented(ends, "forces/at"),
            "vector": vector("forces/vector"),
            "friction": friction,
        }
    )
    couple = obj(
        {"body": NAME, "moment": documented({"oneOf": [EXPR, EXPRS]}, "couples/moment")},
        ["body", "moment"],
    )
    spring = obj(
        {
            "body": NAME,
            "between": NAMES,
            "at": ends,
            "anchor": documented(NAME, "springs/anchor"),
            "stiffness": documented(EXPR, "springs/stiffness"),
            "natural_length": documented(EXPR, "springs/natural_length"),
            "damping": documented(EXPR, "springs/damping"),
            "length": documented(EXPR, "springs/length"),
        }
    )
    contact = obj(
        {
            "body": NAME,
            "between": NAMES,
            "at": ends,
            "kind": documented({"enum": ["rolling", "pin", "slider", "string"]}, "contacts/kind"),
            "normal": documented(EXPRS, "contacts/normal"),
            "over": documented(NAMES, "contacts/over"),
            "lengths": documented(EXPRS, "contacts/lengths"),
        },
        ["kind"],
    )
    given = {
        "oneOf": [
            unit,
            obj({"unit": unit, "value": EXPR}, doc="given/unit and value"),
        ]
    }
    rubric = obj(
        {
            "force": documented({"type": "number", "minimum": 0}, "rubric/force"),
            "dof": documented({"type": "number", "minimum": 0}, "rubric/dof"),
            "equation": documented({"type": "number", "minimum": 0}, "rubric/equation"),
            "answer": documented({"type": "number", "minimum": 0}, "rubric/answer"),
            "partial": documented(
                named({"type": "number", "minimum": 0, "maximum": 1}), "rubric/partial"
            ),
        },
        doc="rubric",
    )
    top = {
        "title": documented({"type": "string"}, "title"),
        "student": documented({"type": ["string", "number"]}, "student"),
        "dimension": documented({"enum": [2, 3]}, "dimension"),
        "given": named(given, "given"),
        "coordinates": {"oneOf": [named(unit), NAMES], "$doc": "coordinates"},
        "speeds": named(EXPR, "speeds"),
        "frames": named(frame, "frames"),
        "points": named(vector(), "points"),
        "bodies": named(body, "bodies"),
        "forces": named(force, "forces"),
        "couples": named(couple, "couples"),
        "springs": named(spring, "springs"),
        "contacts": named(contact, "contacts"),
        "gravity": vector("gravity"),
        "unknowns": documented(NAMES, "unknowns"),
        "constraints": documented(EXPRS, "constraints"),
        "moments": named(NAME, "moments"),
        "equations": documented({"type": "array", "items": {"type": "string"}}, "equations"),
        "answers": documented({"type": "object", "additionalProperties": EXPR}, "answers"),
        "instant": documented({"type": "object", "additionalProperties": EXPR}, "instant"),
        "initial": documented({"type": "object", "additionalProperties": EXPR}, "initial"),
        "tolerance": documented(EXPR, "tolerance"),
        "rubric": rubric,
        "draw": named({"type": "number"}, "draw"),
        "lint": obj(
            {"disable": documented({"type": "array", "items": {"type": "string"}}, "lint/disable")},
            doc="lint",
        ),
    }
    return {
        "$schema": "http://json-schema.org/draft-07/schema#",
        "$id": SCHEMA_ID,
        "title": "fbdcheck problem file (version 1)",
        "type": "object",
        "properties": top,
        "required": ["bodies"],
        "additionalProperties": False,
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
    return json.dumps(schema, indent=2, ensure_ascii=False) + "\n"


def packaged_schema() -> str:
    """The schema shipped with fbdcheck (what ``fbdcheck schema`` prints)."""
    return resources.files("fbdcheck").joinpath(SCHEMA_FILE).read_text(encoding="utf-8")


if __name__ == "__main__":  # python -m fbdcheck.schema docs/format.md
    source = Path(sys.argv[1] if len(sys.argv) > 1 else "docs/format.md")
    target = Path(__file__).with_name(SCHEMA_FILE)
    target.write_text(schema_text(build_schema(source.read_text())), encoding="utf-8")
    print(f"wrote {target}")
