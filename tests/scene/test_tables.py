"""The scene's tables (issue 13): the sections and the contact kinds are each declared
once, and the schema, docs/format.md and the mechanics follow them."""

from __future__ import annotations

import importlib
import json
import re
from pathlib import Path

import pytest

from fbdcheck.load import InputInvalid, parse_yaml
from fbdcheck.mechanics.contacts import CONSTRAINTS
from fbdcheck.scene import (
    CONTACT_KEYS,
    CONTACT_KINDS,
    CONTACT_KINDS_TABLE,
    LIMITS,
    SECTIONS,
    TOP_LEVEL_KEYS,
    ContactKind,
    build_scene,
)
from fbdcheck.schema import SECTION_SCHEMAS, packaged_schema, structure
from tests.support import ROOT

FORMAT = (ROOT / "docs" / "format.md").read_text()
SCHEMA = json.loads(packaged_schema())
KEYS_PART = FORMAT.split("\n## Keys\n", 1)[1].split("\n## ", 1)[0]
CONTACTS_PART = KEYS_PART.split("\n### `contacts`\n", 1)[1].split("\n### ", 1)[0]


def test_top_level_keys_are_the_sections_each_listed_once():
    assert set(TOP_LEVEL_KEYS) == set(SECTIONS)
    assert sorted(s.listed for s in SECTIONS.values()) == list(range(len(SECTIONS)))
    assert all(name in TOP_LEVEL_KEYS for name in LIMITS if name != "rotations")


@pytest.mark.parametrize("name", list(SECTIONS))
def test_every_section_is_in_the_schema_and_has_a_heading_in_format_md(name):
    assert name in SCHEMA["properties"]
    assert name in SECTION_SCHEMAS
    assert re.search(rf"^### `{re.escape(name)}`$", KEYS_PART, re.M), f"no heading for {name}"


def test_the_schema_has_no_section_the_table_lacks():
    assert list(structure()["properties"]) == list(TOP_LEVEL_KEYS)
    assert set(SCHEMA["properties"]) == set(SECTIONS)


@pytest.mark.parametrize("name", [n for n, s in SECTIONS.items() if s.keys])
def test_a_sections_keys_are_the_schemas(name):
    node = SCHEMA["properties"][name]
    named = "properties" not in node and "oneOf" not in node  # not rubric, lint, feedback
    spec = node["additionalProperties"] if named else node
    if "oneOf" in spec:  # given: a unit or {unit, value}; feedback: a level or {equations, ...}
        spec = next(s for s in spec["oneOf"] if s.get("type") == "object")
    assert tuple(spec["properties"]) == SECTIONS[name].keys


@pytest.mark.parametrize("kind", list(ContactKind))
def test_every_contact_kind_is_in_the_schema_the_docs_and_the_mechanics(kind):
    enum = SCHEMA["properties"]["contacts"]["additionalProperties"]["properties"]["kind"]["enum"]
    assert kind.value in enum
    assert re.search(rf"`{kind.value}`|kind: {kind.value}\b", CONTACTS_PART), kind
    module = importlib.import_module(f"fbdcheck.mechanics.contacts.{kind.value}")
    assert CONSTRAINTS[kind] is module.constraints
    assert CONTACT_KINDS_TABLE[kind].doc


def test_the_contact_kinds_are_the_table_and_their_keys_the_contacts_keys():
    assert CONTACT_KINDS == tuple(k.value for k in ContactKind)
    # one module per kind in mechanics/contacts/, and no module without its kind
    folder = Path(importlib.import_module("fbdcheck.mechanics.contacts").__file__).parent
    modules = {p.stem for p in folder.glob("*.py")} - {"__init__", "relative"}
    assert modules == set(CONTACT_KINDS) == {k.value for k in CONSTRAINTS}
    for spec in CONTACT_KINDS_TABLE.values():
        assert set(spec.required) <= set(spec.keys) <= set(CONTACT_KEYS)
        assert "kind" in spec.required
    assert SECTIONS["contacts"].keys == CONTACT_KEYS


SCENE = """\
points: {C: [0, 0], P: [0, 0]}
bodies: {disk: {mass: m, center: C}}
contacts:
  ground: {body: disk, at: P, kind: %s}
"""


@pytest.mark.parametrize(
    "kind,hint",
    [("slidr", "; did you mean 'slider'?"), ("weld", ""), ("strings", "; did you mean 'string'?")],
)
def test_an_unknown_contact_kind_is_a_located_error_with_a_hint(kind, hint):
    with pytest.raises(InputInvalid) as info:
        build_scene(parse_yaml(SCENE % kind))
    (error,) = info.value.errors
    assert (error.line, error.column) == (4, 37)
    assert error.message.startswith("kind must be one of rolling, pin, slider, string")
    assert error.message.endswith(hint)
    if not hint:
        assert "did you mean" not in error.message


def test_a_known_contact_kind_is_read_as_its_table_says():
    scene = build_scene(parse_yaml(SCENE % "rolling"))
    (contact,) = scene.contacts
    assert contact.kind.text == ContactKind.ROLLING
    with pytest.raises(InputInvalid) as info:  # a slider requires normal:
        build_scene(parse_yaml(SCENE % "slider"))
    assert [e.message for e in info.value.errors] == ["normal is missing"]
