"""The picture of what differs from the key (``--key``): the student's diagram with a
force missing from it ghosted in red at the key's point, an extra one struck through, a
reversed one and one with the wrong components tagged, and a misplaced one with a dotted
arrow to where it belongs.

The marks come from the diagram comparison (:class:`fbdcheck.results.DiagramMark`); the
key's forces and points are in the key's symbols, evaluated here at the student's values
by name (a symbol the student does not have, such as the key's own unknowns, is 1).
"""

from __future__ import annotations

from collections.abc import Sequence

from ..expressions import as_expr
from ..mechanics.model import Model
from ..results import DiagramMark
from .arrows import Arrow, force_label_of, order_of
from .geometry import Scene, project
from .labels import plain
from .values import _CTX, NotDrawable, Real, _checked, number

TAGS = {"reversed": "reversed", "wrong": "wrong components", "extra": "not in the key"}
"""The words next to a marked arrow of the student's."""


def by_name(expr, values: dict) -> Real:
    """``expr`` (the key's symbols) at the student's ``values``, matched by name."""
    named = {str(s): v for s, v in values.items()}
    e = as_expr(expr)
    return number(e, {s: named.get(str(s), _CTX.one) for s in e.free_symbols})


def key_position(m: DiagramMark, values: dict, scene: Scene) -> tuple[float, float] | None:
    """Where the key applies the force of ``m``, in the picture's positions."""
    try:
        raw = project(tuple(_checked(by_name(c, values)) for c in m.at))
    except NotDrawable:
        return None
    return scene.placed(raw)


def mark_arrows(
    arrows: list[Arrow],
    marks: Sequence[DiagramMark],
    values: dict,
    scene: Scene,
    notes: list[str],
    model: Model,
) -> list[Arrow]:
    """``arrows`` with the student's marked ones flagged (``difference``, and for a misplaced
    one ``moved_to``), and a ghost arrow for each of the key's forces missing (its unknowns
    taken as 1, as a dashed reaction's are, whatever the student's unknowns are drawn at)."""
    for m in marks:
        if m.kind == "missing":
            continue
        for a in arrows:
            if a.body == m.body and a.force == m.force:
                a.difference = m.kind
                if m.kind == "misplaced" and m.at:
                    a.moved_to, a.belongs = key_position(m, values, scene), m.point
    missing = [m for m in marks if m.kind == "missing"]
    senses = {**values, **{u: _CTX.one for u in model.unknowns}}
    order = order_of(model)
    return arrows + [g for m in missing for g in ghosts(m, senses, values, scene, notes, order)]


def ghosts(
    m: DiagramMark,
    senses: dict,
    values: dict,
    scene: Scene,
    notes: list[str],
    order: Sequence[str] = (),
) -> list[Arrow]:
    """The key's missing force as a ghost arrow at the key's point (none, with a note, where
    it cannot be evaluated at the student's state); ``senses``: the values with every
    unknown 1."""
    start = key_position(m, values, scene)
    try:
        x, y = project(tuple(_checked(by_name(c, senses)) for c in m.vector))
    except NotDrawable as exc:
        notes.append(f"{m.name} (missing) not drawn: {exc}")
        return []
    size = _CTX.hypot(x, y)
    if start is None or not size:
        notes.append(f"{m.name} is missing from {m.body}")
        return []
    label = (force_label_of(m.vector, order) or plain(m.name)) + plain(" missing")
    direction = (float(x / size), float(y / size))
    ghost = Arrow("missing", f"{m.name} (missing)", m.point, start, direction, 1.0, m.body, label)
    # m.point is the key's name for the point: the student may have none of that name
    ghost.force, ghost.difference = m.name, "missing"
    return [ghost]
