"""The forces as arrows: one per force, one per unknown component of a reaction, each
with its direction at the drawn state and the symbol a teacher writes beside it."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import sympy

from ..deadline import checkpoint
from ..expressions import as_expr
from ..mechanics.model import ForceModel, Model
from .geometry import Scene, project
from .labels import Text, magnitude_text, plain, symbol_of
from .values import _CTX, NotDrawable, Real, _checked, number


@dataclass
class Arrow:
    kind: str  # "force" or "unknown"
    name: str  # the force's name, with the unknown for one of several components
    at: str
    start: tuple[float, float]  # scene coordinates (normalised, see :class:`Scene`)
    direction: tuple[float, float]  # unit
    weight: Real  # relative magnitude, 0..1 once normalised
    body: str = ""
    label: Text = field(default_factory=lambda: plain(""))
    source: object = None  # the force's declaration: a between: pair shares it
    force: str = ""  # the force's name (one force may be several arrows)
    difference: str = ""  # against a key: "missing", "extra", "reversed", "misplaced", "wrong"
    moved_to: tuple[float, float] | None = None  # misplaced: where the key applies it
    belongs: str = ""  # misplaced: the key's point, by name
    unknown: str = ""  # the unknown this arrow is a component of ("" for a known force)


def order_of(model: Model) -> list[str]:
    """The names in the order a teacher writes a product: given:, then the unknowns."""
    return [*model.given, *(str(u) for u in model.unknowns)]


def force_label(model: Model, f: ForceModel, unknown: sympy.Symbol | None) -> Text:
    """An arrow's symbol: the unknown's part of the force (``N``, ``μ·N``, ``P_x``), or a
    known force's magnitude (``m·g``), else the force's name."""
    if f.kind == "spring":
        return spring_label(model, f)
    vector = f.vector
    if unknown is not None:
        vector = tuple(sympy.expand(as_expr(c)).coeff(unknown) * unknown for c in f.vector)
    found = force_label_of(vector, order_of(model))
    if found is None and unknown is not None:
        return symbol_of(str(unknown))
    return found or plain(f.name)


def spring_label(model: Model, f: ForceModel) -> Text:
    """A spring's pull as a teacher writes it: k·Δℓ, c·ℓ' for a damper, or both."""
    spring = next((s for s in model.scene.springs if s.name is f.source), None)
    if spring is None:
        return plain(f.name)
    parts = []
    if spring.stiffness is not None:
        parts.append(symbol_of(spring.stiffness.text) + plain("·Δℓ"))
    if spring.damping is not None:
        parts.append(symbol_of(spring.damping.text) + plain("·ℓ'"))
    if not parts or any(len(p.plain) > 8 for p in parts):
        return plain(f.name)
    return parts[0] if len(parts) == 1 else parts[0] + plain(" + ") + parts[1]


def force_label_of(vector: Sequence, order: Sequence[str] = ()) -> Text | None:
    """A vector's magnitude as a short label, or None (see :func:`.labels.magnitude_text`)."""
    try:
        return magnitude_text(vector, order)
    except (TypeError, ValueError, sympy.PolynomialError):
        return None


def arrows(model: Model, values: dict, scene: Scene, notes: list[str]) -> list[Arrow]:
    """One arrow per force; a force with unknowns: one dashed arrow per unknown component.

    A force whose vector cannot be evaluated at the configuration is left out, with a
    note saying why.
    """
    out = []
    for f in model.forces:
        checkpoint()
        unknowns = [
            u for u in model.unknowns if any(u in as_expr(c).free_symbols for c in f.vector)
        ]
        try:
            at = [number(c, values) for c in f.vector]
            parts = [("force", f.name, project(tuple(at)), None)]
            if unknowns:
                parts = []
                for u in unknowns:
                    one = [number(c, {**values, u: _CTX.one}) for c in f.vector]
                    d = project(tuple(_checked(a - b) for a, b in zip(one, at, strict=True)))
                    noise = 1e-12 * max(abs(x) for x in [*one, *at])
                    if _CTX.hypot(*d) <= noise:  # this unknown has no component here
                        continue
                    name = f"{f.name} ({u})" if len(unknowns) > 1 else f.name
                    parts.append(("unknown", name, d, u))
        except NotDrawable as exc:
            notes.append(f"{f.name} not drawn: {exc}")
            continue
        for kind, name, (x, y), u in parts:
            size = _CTX.hypot(x, y)
            if not size:
                continue
            direction = (float(x / size), float(y / size))
            label = force_label(model, f, u)
            start = scene.pos[f.at]
            arrow = Arrow(kind, name, f.at, start, direction, size, f.body, label, f.source)
            arrow.force, arrow.unknown = f.name, str(u) if u is not None else ""
            out.append(arrow)
    biggest = max((a.weight for a in out if a.kind == "force"), default=_CTX.one)
    out = [a for a in out if a.kind != "force" or a.weight >= 1e-12 * biggest]
    for a in out:
        a.weight = float(a.weight / biggest) if a.kind == "force" else 1.0
    return out


def internal_arrows(forces: Sequence[Arrow]) -> set[int]:
    """The ids of the arrows of forces between two of the system's bodies: a ``between:``
    pair (one declaration, two bodies), or an unknown on two bodies (a string's tension
    ``T1`` on a block and on the pulley it runs over, a pin drawn on each body)."""
    by_source: dict[int, set[str]] = {}
    by_unknown: dict[str, set[str]] = {}
    for a in forces:
        by_source.setdefault(id(a.source), set()).add(a.body)
        if a.unknown:
            by_unknown.setdefault(a.unknown, set()).add(a.body)
    return {
        id(a)
        for a in forces
        if len(by_source[id(a.source)]) > 1 or (a.unknown and len(by_unknown[a.unknown]) > 1)
    }
