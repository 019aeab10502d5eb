"""The section reader for ``impact:``: a collision or a blow, over an instant.

The configuration is the one at the instant (no coordinates); each body's velocity (of
its centre) and angular velocity are given before and stated after — the after values
in the unknowns, with any kinematics of the motion after written into them (a rod that
turns about a pin afterwards: ``velocity: [L/2*w, 0], omega: w``). The forces of the
scene are the impulses; weights and other finite forces do nothing over the instant.
A coefficient of restitution relates the normal velocities of the two contact points.

>>> from fbdcheck.load import parse_yaml
>>> from fbdcheck.scene import build_scene
>>> scene = build_scene(parse_yaml(
...     "given: {m: kg, J: N*s}\\npoints: {C: [0, 0]}\\nbodies: {b: {mass: m, center: C}}\\n"
...     "impact: {after: {b: {velocity: [v, 0]}}}\\nunknowns: [v]\\n"
...     "forces: {blow: {body: b, vector: [J, 0]}}\\n"))
>>> [m.body.text for m in scene.impact.motions], scene.impact.motions[0].velocity_before
(['b'], None)
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..load import Mapping, Node, Scalar, quote
from .nodes import finite_number
from .objects import BodyMotion, Impact, Restitution, Scene, VectorSpec
from .references import SceneReader

if TYPE_CHECKING:
    from .sections import Section

MOTION_KEYS = ("velocity", "omega")
RESTITUTION_KEYS = ("body", "between", "at", "normal", "e")


def read_impact(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``impact: {before: {b: {velocity, omega}}, after: {...}, restitution: [...]}``."""
    spec = r.keyed(root.get(section.name), section.keys, section.name)
    if spec is None:
        return
    if scene.coordinates or scene.dimension == 3:
        r.error(spec, "impact: is planar and has no coordinates: (the instant is one state)")
        return
    before = _motions(r, spec.get("before"), "before", scene)
    after = _motions(r, spec.get("after"), "after", scene)
    motions = []
    for name in scene.bodies:
        if name not in after:
            r.error(spec.get("after") or spec, f"after: needs {quote(name)}'s velocity after")
            continue
        key, velocity, omega = after[name]
        _, was, spun = before.get(name, (key, None, None))
        motions.append(BodyMotion(key, was, spun, velocity, omega))
    restitutions = []
    listed = spec.get("restitution")
    for item in r.sequence(listed, "restitution") if listed is not None else []:
        found = _restitution(r, item, scene)
        if found is not None:
            restitutions.append(found)
    scene.impact = Impact(motions, restitutions)


Motion = tuple[Scalar, VectorSpec | None, Scalar | None]  # the body's key, v, ω


def _motions(r: SceneReader, node: Node | None, what: str, scene: Scene) -> dict[str, Motion]:
    out: dict[str, Motion] = {}
    for key, value in r.entries(node, what) if node is not None else []:
        if not r.body_ref(key, scene, what):
            continue
        spec = r.mapping(value, f"{what}: {key.text}")
        if spec is None:
            continue
        r.keys(spec, MOTION_KEYS, f"{what}: {quote(key.text)}")
        velocity = r.vector(spec.get("velocity"), f"velocity of {key.text} {what}", key, scene)
        omega = r.scalar(spec.get("omega"), "omega") if spec.get("omega") is not None else None
        if omega is not None and scene.bodies[key.text].is_particle:
            r.error(omega, f"{quote(key.text)} is a particle (no inertia:): it has no omega")
        out[key.text] = (key, velocity, omega)
    return out


def _restitution(r: SceneReader, node: Node, scene: Scene) -> Restitution | None:
    spec = r.mapping(node, "a restitution")
    if spec is None:
        return None
    r.keys(spec, RESTITUTION_KEYS, "restitution")
    where = Scalar(spec.line, spec.column, text="restitution")
    bodies = r.acted_on(spec, where, scene, "restitution")
    at, e = r.scalar(spec.get("at"), "at"), r.scalar(spec.get("e"), "e")
    normal = r.vector(spec.get("normal"), "normal of the restitution", spec, scene)
    if at is None or e is None:
        missing = [k for k in ("at", "normal", "e") if spec.get(k) is None]
        r.error(spec, f"restitution needs {', '.join(f'{k}:' for k in missing)}")
        return None
    if bodies is None or normal is None or not r.point_ref(at, scene, "at"):
        return None
    if all(c.text.strip() in ("0", "0.0") for c in normal.components):
        r.error(normal.node, "the normal of a restitution is not zero: give its direction")
        return None
    if finite_number(e.text) and not 0 <= float(e.text) <= 1:
        r.error(e, f"a coefficient of restitution is between 0 and 1, not {e.text}")
        return None
    return Restitution(bodies, at, normal, e)


__all__ = ["MOTION_KEYS", "RESTITUTION_KEYS", "read_impact"]
