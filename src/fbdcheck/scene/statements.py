"""Section readers for what the student states: the unknowns, the constraints and
equations, the point each body's moments are taken about, the answers, the instant
and initial values, the tolerance, and the equilibrium to linearize about."""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

from ..load import Mapping, Node, Scalar, Sequence, cut, quote
from .nodes import spell_out
from .objects import CENTER, ICR, Scene
from .references import SceneReader

if TYPE_CHECKING:
    from .sections import Section


def read_unknowns(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``unknowns: [name, ...]``, each a plain name."""
    for item in r.sequence(root.get(section.name), section.name):
        s = r.scalar(item, "an unknown")
        if s is not None and r.name(s, section.item):
            scene.unknowns.append(s)


def read_find(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``find: [name, ...]``: the unknowns the equations must determine (default: all) — a
    declared unknown, or a coordinate's acceleration (``theta''``: only the motion asked)."""
    node = root.get(section.name)
    if node is None:
        return
    declared = {u.text for u in scene.unknowns}
    accelerations = {f"{q}''" for q in scene.coordinates}
    scene.find = []
    for item in r.sequence(node, section.name):
        s = r.scalar(item, "an unknown to find")
        if s is None:
            continue
        spell_out(s)  # θ'' is theta''
        if s.text not in declared | accelerations:
            r.error(
                s,
                f"{quote(s.text)} is not a declared unknown or a coordinate's acceleration "
                "(find: names unknowns, and accelerations such as x'')",
            )
        else:
            scene.find.append(s)


def read_texts(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``constraints:`` or ``equations:``, a list of texts (parsed in the next stage)."""
    target: list[Scalar] = getattr(scene, section.name)
    items: Iterable[Node] = r.sequence(root.get(section.name), section.name)
    if section.name == "equations":  # each equation is a part: one bad one costs that one
        items = r.parts(items, target)
    for item in items:
        if isinstance(item, Mapping) and len(item.entries) == 1:  # - N: m*g, a colon for =
            ((key, value),) = item.entries
            wrote = f"{key.text} = {value.text}" if isinstance(value, Scalar) else "lhs = rhs"
            r.error(
                item,
                f"{section.item} must be a single value, not a mapping: write - {wrote} "
                "(a colon after a name makes YAML read a key and a value)",
            )
            continue
        if isinstance(item, Sequence):  # - - a = b: a "- " after the "- " starts a list in it
            r.error(
                item,
                f"{section.item} must be a single value, not a list: YAML reads a minus and a "
                "space after the dash as a list inside the list; write the minus without the "
                'space (- -a*b = c), or quote the equation (- "- a*b = c")',
            )
            continue
        s = r.scalar(item, section.item)
        if s is not None:
            target.append(s)


def read_moments(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``moments: {body: point}``: C, ICR or a declared point, for a rigid body. Each entry
    is a part: one naming no body or point leaves that body's moments about C (and its
    error the part's, in a grade)."""
    kept: list[tuple[str, Scalar]] = []
    for key, value in r.parts(r.entries(root.get(section.name), section.name), kept):
        point = r.scalar(value, f"moment point of {cut(key.text)}")
        if not r.body_ref(key, scene, "moments for") or point is None:
            continue
        if scene.bodies[key.text].is_particle:
            r.error(
                key,
                f"{quote(key.text)} is a particle (no inertia:), so it has no moment equation",
            )
        elif point.text in (CENTER, ICR) or r.point_ref(point, scene, "moment point"):
            kept.append((key.text, point))
    scene.moments.update(kept)


def read_values(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``answers:``, ``instant:`` or ``initial:``, a mapping of expression -> value."""
    target: list[tuple[Scalar, Scalar]] = getattr(scene, section.name)
    entries: Iterable[tuple[Scalar, Node]] = r.entries(root.get(section.name), section.name)
    if section.name == "answers":  # each answer is a part, as each equation is
        entries = r.parts(entries, target)
    for k, v in entries:
        s = r.scalar(v, f"{section.name}: {cut(k.text)}")
        if s is not None:
            target.append((k, s))


def read_tolerance(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``tolerance:``, a single value (checked as a number in the next stage)."""
    scene.tolerance = r.scalar(root.get(section.name), section.name)


def read_linearize(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``linearize: {about: {theta: 0}}``: the equations are linearized about this
    equilibrium (each coordinate not named: about 0)."""
    spec = r.keyed(root.get(section.name), section.keys, section.name)
    if spec is None:
        return
    if not scene.coordinates:
        r.error(spec, "linearize: needs coordinates: (a motion about an equilibrium)")
        return
    about = {}
    for key, value in r.entries(spec.get("about"), "about") if spec.get("about") else []:
        v = r.scalar(value, f"the equilibrium value of {cut(key.text)}")
        spell_out(key)  # θ is theta, as where it is declared
        if key.text not in scene.coordinates:
            r.error(key, f"{quote(key.text)} is not a coordinate (linearize about coordinates)")
        elif v is not None:
            about[key.text] = v
    scene.linearize = about
