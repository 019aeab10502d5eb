"""The section reader for ``bodies:``: planar bodies (inertia about z, an angle), 3D
bodies (a principal or full inertia in a body-fixed frame) and particles (no inertia)."""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

from ..load import Mapping, Scalar, Sequence, quote
from .nodes import did_you_mean
from .objects import Body, Scene
from .references import SceneReader

if TYPE_CHECKING:
    from .sections import Section


def read_bodies(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``bodies: {b: {mass, center, inertia, angle | frame, about}}``; at least one."""
    node = root.get(section.name)
    if node is None:
        r.error(root, "the problem has no bodies: (declare at least one body)")
        return
    for key, spec in r.named_specs(node, section.name, section.item, section.keys, name_first=True):
        mass = r.scalar(spec.get("mass"), "mass")
        center = r.scalar(spec.get("center"), "center")
        if mass is None and spec.get("mass") is None:
            r.error(key, f"body {quote(key.text)} has no mass:")
        if center is None and spec.get("center") is None:
            r.error(key, f"body {quote(key.text)} has no center: (the point at its centre of mass)")
        if center is not None and not r.point_ref(center, scene, "center"):
            center = None
        if scene.dimension == 3:
            body = spatial_body(r, key, spec, mass, center, scene)
        else:
            body = planar_body(r, key, spec, mass, center)
        if body is not None:
            scene.bodies[key.text] = body


def planar_body(
    r: SceneReader, key: Scalar, spec: Mapping, mass: Scalar | None, center: Scalar | None
) -> Body | None:
    """A planar body: ``inertia`` (about z) with its ``angle``, or a particle with neither."""
    inertia = r.scalar(spec.get("inertia"), "inertia")
    angle = r.scalar(spec.get("angle"), "angle")
    for extra in ("frame", "about"):
        if (given := spec.get(extra)) is not None:
            r.error(given, f"{extra}: is for 3D bodies (dimension: 3)")
    if inertia is not None and angle is None:
        r.error(key, f"rigid body {quote(key.text)} needs angle: (its orientation, ccw)")
    if inertia is None and angle is not None:
        r.error(angle, f"body {quote(key.text)} has an angle but no inertia: (a particle has none)")
    if mass is None or center is None:
        return None
    return Body(key, mass, center, inertia, angle)


def spatial_body(
    r: SceneReader,
    key: Scalar,
    spec: Mapping,
    mass: Scalar | None,
    center: Scalar | None,
    scene: Scene,
) -> Body | None:
    """A 3D body: inertia [I1, I2, I3] (principal, in ``frame``) or a 3×3 tensor."""
    node, frame = spec.get("inertia"), r.scalar(spec.get("frame"), "frame")
    about = r.scalar(spec.get("about"), "about")
    if (angle := spec.get("angle")) is not None:
        r.error(angle, "a 3D body's orientation is its frame: (not angle:)")
    inertia: list[Scalar | None] | list[list[Scalar | None]] | None = None
    if node is not None:
        rows = node.items if isinstance(node, Sequence) else []
        tensor = [row.items for row in rows if isinstance(row, Sequence) and len(row.items) == 3]
        if len(rows) == 3 and all(isinstance(row, Scalar) for row in rows):
            inertia = [r.scalar(row, "a principal moment") for row in rows]
        elif len(rows) == 3 and len(tensor) == 3:
            inertia = [[r.scalar(c, "an inertia component") for c in row] for row in tensor]
        else:
            r.error(node, "a 3D inertia is [I1, I2, I3] (principal) or a 3×3 [[...], ...]")
            return None
        if frame is None:
            r.error(key, f"rigid body {quote(key.text)} needs frame: (its body-fixed frame)")
            return None
    if frame is not None and frame.text not in scene.frames:
        r.error(
            frame,
            f"{quote(frame.text)} is not a declared frame"
            + did_you_mean(frame.text, list(scene.frames)),
        )
        return None
    if about is not None and not r.point_ref(about, scene, "about"):
        return None
    if mass is None or center is None:
        return None
    # a None entry had its error recorded, so the scene is rejected before this body is used
    principal_or_tensor = cast("list[Scalar] | list[list[Scalar]] | None", inertia)
    return Body(key, mass, center, principal_or_tensor, None, frame, about)
