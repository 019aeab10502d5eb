"""Contacts and joints: the table of contact kinds, and the reader of ``contacts:``.

:data:`CONTACT_KINDS_TABLE` is the one place a kind is declared: the keys it takes,
those it requires, how it is read (at one point, or as a string with two ends) and
its one-line doc. The reader below, the JSON schema (``fbdcheck.schema``) and the
mechanics (``fbdcheck.mechanics.contacts``, one module per kind, named after it)
all follow it.

>>> CONTACT_KINDS[:2]
('rolling', 'pin')
>>> ContactKind("slider") == "slider"
True
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

from ..load import Mapping, Scalar, quote
from .nodes import did_you_mean
from .objects import Contact, Scene
from .references import SceneReader

if TYPE_CHECKING:
    from .sections import Section


class ContactKind(str, enum.Enum):
    """The kinds of contact (a ``str``, so ``ContactKind.PIN == "pin"``)."""

    ROLLING = "rolling"
    PIN = "pin"
    SLIDER = "slider"
    STRING = "string"


@dataclass(frozen=True)
class KindSpec:
    """What a contact kind takes: its keys, the ones it needs, its shape and its doc."""

    keys: tuple[str, ...]
    required: tuple[str, ...]
    shape: Literal["point", "string"]  # at one point ``at``; or two ends over two points
    doc: str


AT_A_POINT = ("body", "between", "at", "kind")
CONTACT_KINDS_TABLE: dict[ContactKind, KindSpec] = {
    ContactKind.ROLLING: KindSpec(
        AT_A_POINT,
        ("at", "kind"),
        "point",
        "rolls without slipping: the body's material point at `at` is at rest",
    ),
    ContactKind.PIN: KindSpec(
        AT_A_POINT,
        ("at", "kind"),
        "point",
        "a joint: the body's material point at `at` is at rest",
    ),
    ContactKind.SLIDER: KindSpec(
        (*AT_A_POINT, "normal"),
        ("at", "kind", "normal"),
        "point",
        "slides on a surface: the point at `at` has no velocity along `normal`",
    ),
    ContactKind.STRING: KindSpec(
        ("between", "at", "kind", "over", "lengths"),
        ("between", "at", "kind", "over"),
        "string",
        "an inextensible string over a fixed pulley: its strands change by opposite amounts",
    ),
}
"""Every contact kind, in the order messages list them."""

CONTACT_KINDS = tuple(kind.value for kind in CONTACT_KINDS_TABLE)
CONTACT_KEYS = tuple(dict.fromkeys(k for spec in CONTACT_KINDS_TABLE.values() for k in spec.keys))
"""The keys any contact may have (each kind's, in order of first appearance)."""


def read_contacts(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``contacts: {c: {kind, body | between, at, ...}}``, read as its kind says."""
    node = root.get(section.name)
    for key, spec in r.named_specs(node, section.name, section.item, section.keys):
        kind = r.scalar(spec.get("kind"), "kind")
        if kind is not None and kind.text not in CONTACT_KINDS:
            r.error(
                kind,
                f"kind must be one of {', '.join(CONTACT_KINDS)}"
                + did_you_mean(kind.text, CONTACT_KINDS),
            )
            continue
        kind_spec = CONTACT_KINDS_TABLE[ContactKind(kind.text)] if kind is not None else None
        if kind is not None and kind_spec is not None and kind_spec.shape == "string":
            contact = string_contact(r, key, spec, kind, kind_spec, scene)
        else:
            contact = point_contact(r, key, spec, kind, kind_spec, scene)
        if contact is not None:
            scene.contacts.append(contact)


def point_contact(
    r: SceneReader,
    key: Scalar,
    spec: Mapping,
    kind: Scalar | None,
    kind_spec: KindSpec | None,
    scene: Scene,
) -> Contact | None:
    """A contact at the point ``at`` of ``body`` (or shared ``between`` two bodies)."""
    at = r.scalar(spec.get("at"), "at")
    if at is None or kind is None or kind_spec is None:
        r.error(key, f"contact {quote(key.text)} needs body: (or between:), at: and kind:")
        return None
    bodies = r.acted_on(spec, key, scene, "contact")
    normal = None
    if "normal" in kind_spec.required:
        normal = r.vector(spec.get("normal"), "normal", key, scene)
        if normal is None:
            return None
    if bodies and r.point_ref(at, scene, "at"):
        other = bodies[1] if len(bodies) == 2 else None  # the two move together at P
        return Contact(key, bodies[0], at, kind, normal, other, at if other else None)
    return None


def string_contact(
    r: SceneReader, key: Scalar, spec: Mapping, kind: Scalar, kind_spec: KindSpec, scene: Scene
) -> Contact | None:
    """``{kind: string, between: [A, B], at: [P, Q], over: [S, T], lengths: [l1, l2]}``."""
    bodies = r.acted_on(spec, key, scene, "string")
    lists: dict[str, list[Scalar]] = {}
    for name in ("at", "over", "lengths"):
        node = spec.get(name)
        named = [r.scalar(n, name) for n in r.sequence(node, name)] if node else []
        items = [i for i in named if i is not None]
        if name in kind_spec.required or node is not None:
            if len(named) != 2 or len(items) != len(named):
                r.error(node or key, f"a string needs {name}: [first, second]")
                return None
        lists[name] = items
    if bodies is None or len(bodies) != 2:
        r.error(key, "a string joins two bodies: between: [A, B]")
        return None
    if not all(r.point_ref(p, scene, "at") for p in [*lists["at"], *lists["over"]]):
        return None
    first, second = lists["at"]
    return Contact(
        key,
        bodies[0],
        first,
        kind,
        None,
        bodies[1],
        second,
        lists["over"],
        lists["lengths"] or None,
    )
