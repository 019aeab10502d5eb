"""Section readers for what acts on the bodies: forces (given by components or as
kinetic friction), couples, springs and dampers, two-force members, and gravity."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..load import Mapping, Node, Scalar, Sequence, cut, quote
from .objects import (
    Couple,
    DistributedSpec,
    Force,
    FrictionSpec,
    Member,
    Scene,
    Spring,
    VectorSpec,
)
from .references import SceneReader

if TYPE_CHECKING:
    from .sections import Section


def read_forces(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``forces: {F: {body | between, at, vector | friction}}``."""
    node = root.get(section.name)
    specs = r.named_specs(node, section.name, section.item, section.keys)
    for key, spec in r.parts(specs, scene.forces):
        bodies = r.acted_on(spec, key, scene, "force")
        at = r.scalar(spec.get("at"), "at")
        ok = bodies is not None
        if at is not None and not r.point_ref(at, scene, "at"):
            ok = False
        if bodies is not None and len(bodies) == 2 and at is None:
            r.error(key, f"interaction {quote(key.text)} needs at: (the point where it acts)")
            ok = False
        given = [k for k in ("vector", "friction", "distributed") if spec.get(k) is not None]
        if len(given) > 1:
            r.error(key, f"force {quote(key.text)} has {' and '.join(given)}: give one")
            continue
        friction, spread = spec.get("friction"), spec.get("distributed")
        vec: VectorSpec | None
        if friction is not None:
            vec = kinetic_friction(r, friction, key, scene, section.parts["friction"])
        elif spread is not None:
            if at is not None:
                r.error(at, f"distributed load {quote(key.text)} acts from: to:, not at: a point")
                continue
            vec = distributed_load(r, spread, key, scene, section.parts["distributed"])
        else:
            vec = r.vector(spec.get("vector"), f"vector of force {cut(key.text)}", key, scene)
        if ok and vec is not None and bodies:
            reaction = bodies[1] if len(bodies) == 2 else None
            scene.forces.append(Force(key, bodies[0], at, vec, reaction))


def kinetic_friction(
    r: SceneReader, node: Node, key: Scalar, scene: Scene, allowed: tuple[str, ...]
) -> VectorSpec | None:
    """``friction: {mu, normal, slip}``: μ·N against the stated slip direction."""
    spec = r.mapping(node, f"friction of {cut(key.text)}")
    if spec is None:
        return None
    r.keys(spec, allowed, f"friction of {quote(key.text)}")
    mu, normal = r.scalar(spec.get("mu"), "mu"), r.scalar(spec.get("normal"), "normal")
    slip = r.vector(spec.get("slip"), "slip direction", node, scene)
    if mu is None or normal is None or slip is None:
        if spec.get("mu") is None or spec.get("normal") is None:
            r.error(node, "friction needs mu:, normal: (the normal force) and slip:")
        return None
    return FrictionSpec(slip.components, slip.node, slip.frame, None, mu=mu, normal=normal)


def distributed_load(
    r: SceneReader, node: Node, key: Scalar, scene: Scene, allowed: tuple[str, ...]
) -> DistributedSpec | None:
    """``distributed: {from: A, to: B, per_length: [qx, qy]}``: a load along AB, its force per
    unit length a polynomial in ``s`` (the distance from A): ``[0, -w]`` is uniform."""
    spec = r.mapping(node, f"distributed load {cut(key.text)}")
    if spec is None:
        return None
    r.keys(spec, allowed, f"distributed load {quote(key.text)}")
    if None in (spec.get("from"), spec.get("to"), spec.get("per_length")):
        r.error(node, "a distributed load needs from:, to: (two points) and per_length:")
        return None
    start, end = r.scalar(spec.get("from"), "from"), r.scalar(spec.get("to"), "to")
    per_length = r.vector(spec.get("per_length"), "per_length", node, scene)
    if start is None or end is None or per_length is None:
        return None
    if not (r.point_ref(start, scene, "from") and r.point_ref(end, scene, "to")):
        return None
    if start.text == end.text:
        r.error(end, "a distributed load runs from one point to another: from: and to: differ")
        return None
    return DistributedSpec(
        per_length.components, per_length.node, per_length.frame, None, start=start, end=end
    )


def read_couples(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``couples: {M: {body, moment}}``; planar, a scalar (ccw); 3D, a vector."""
    node = root.get(section.name)
    specs = r.named_specs(node, section.name, section.item, section.keys)
    for key, spec in r.parts(specs, scene.couples):
        body = r.scalar(spec.get("body"), "body")
        if spec.get("moment") is None:
            r.error(key, f"couple {quote(key.text)} has no moment:")
            continue
        moment: Scalar | VectorSpec | None
        if scene.dimension == 3:
            moment = r.vector(spec.get("moment"), f"moment of couple {cut(key.text)}", key, scene)
        else:
            moment = r.scalar(spec.get("moment"), "moment")
        if r.body_ref(body, scene, "body") and body and moment:
            scene.couples.append(Couple(key, body, moment))


def read_springs(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``springs: {s: {body + anchor | between, at, stiffness, damping, ...}}``."""
    node = root.get(section.name)
    for key, spec in r.named_specs(node, section.name, section.item, section.keys):
        bodies = r.acted_on(spec, key, scene, "spring")
        at_node = spec.get("at")
        named = (
            [r.scalar(n, "a point") for n in r.sequence(at_node, "at")]
            if isinstance(at_node, Sequence)
            else [r.scalar(at_node, "at")]
        )
        points = [p for p in named if p is not None]
        anchor = r.scalar(spec.get("anchor"), "anchor")
        if bodies is None:
            continue
        if len(named) != len(bodies) or len(points) != len(named):
            where = "at: [P, Q], one point per body" if len(bodies) == 2 else "at: P"
            r.error(at_node or key, f"spring {quote(key.text)} needs {where}")
            continue
        if (len(bodies) == 1) != (anchor is not None):
            r.error(
                key,
                f"spring {quote(key.text)} on one body needs anchor: (its fixed "
                "end); between two bodies it has none",
            )
            continue
        ends = [*points, anchor] if anchor is not None else points
        if not all(r.point_ref(p, scene, "at") for p in ends):
            continue
        stiffness, damping = (r.scalar(spec.get(k), k) for k in ("stiffness", "damping"))
        if stiffness is None and damping is None:
            r.error(key, f"spring {quote(key.text)} needs stiffness:, damping: or both")
            continue
        natural_length = r.scalar(spec.get("natural_length"), "natural_length")
        length = r.scalar(spec.get("length"), "length")
        spring = Spring(key, bodies, points, anchor, stiffness, natural_length, damping, length)
        scene.springs.append(spring)


def read_members(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``members: {AB: {between: [A, B], at: [P, Q], force: F_AB}}``: a two-force member
    pinned to two bodies (``at`` optional: each body's centre), tension positive."""
    node = root.get(section.name)
    for key, spec in r.named_specs(node, section.name, section.item, section.keys):
        if spec.get("body") is not None:
            r.error(key, f"member {quote(key.text)} joins two bodies: between: [A, B]")
            continue
        bodies = r.acted_on(spec, key, scene, "member")
        force = r.scalar(spec.get("force"), "force")
        if force is None and spec.get("force") is None:
            r.error(key, f"member {quote(key.text)} needs force: (its tension, an unknown)")
        at_node = spec.get("at")
        at = None
        if at_node is not None:
            named = [r.scalar(n, "a point") for n in r.sequence(at_node, "at")]
            at = [p for p in named if p is not None]
            if len(named) != 2 or len(at) != 2:
                r.error(at_node, f"member {quote(key.text)} needs at: [P, Q], one pin per body")
                continue
            if not all(r.point_ref(p, scene, "at") for p in at):
                continue
        if bodies is not None and force is not None:
            scene.members.append(Member(key, bodies, at, force))


def read_gravity(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``gravity: [gx, gy]``: each body's weight, mass × gravity, at its centre."""
    node = root.get(section.name)
    if node is not None:
        scene.gravity = r.vector(node, section.name, node, scene)
