"""Checks across sections: every section within its size limit (before anything else
is read), and no name declared twice as a given, coordinate, speed or unknown."""

from __future__ import annotations

from ..load import Mapping, Scalar, quote
from .nodes import NodeReader, size
from .objects import Scene


def within_limits(r: NodeReader, root: Mapping, limits: dict[str, int]) -> None:
    """Every section within ``limits``, each one over it reported at its key."""
    for key, value in root.entries:
        limit = limits.get(key.text)
        if limit is not None and size(value) > limit:
            r.error(
                key,
                f"{key.text}: has {size(value)} entries; the limit is {limit} "
                "(docs/format.md, Limits)",
            )


def duplicate_names(r: NodeReader, scene: Scene) -> None:
    """Each name declared once among the given, coordinates, speeds and unknowns."""
    seen: dict[str, tuple[str, Scalar]] = {}
    groups = [
        ("given", [g.name for g in scene.given.values()]),
        ("coordinate", [c.name for c in scene.coordinates.values()]),
        ("speed", [Scalar(v.line, v.column, text=k) for k, v in scene.speeds.items()]),
        ("unknown", list(scene.unknowns)),  # a copy: a name listed twice is taken out
    ]
    for kind, names in groups:
        for name in names:
            if name.text not in seen:
                seen[name.text] = (kind, name)
                continue
            other, first = seen[name.text]
            if other == kind == "unknown":  # listed twice: one part of the diagram, not fatal
                lines = (
                    f"line {name.line}"
                    if first.line == name.line
                    else f"lines {first.line} and {name.line}"
                )
                message = f"{quote(name.text)} is listed twice under unknowns ({lines})"
                r.dropped.append(name.error(message))
                scene.unknowns.remove(name)
                continue
            r.error(
                name,
                f"{quote(name.text)} is declared twice: as {other} "
                f"(line {first.line}) and as {kind}",
            )
