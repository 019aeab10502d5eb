"""The section reader for ``bodies:``: planar bodies (inertia about z, an angle), 3D
bodies (a principal or full inertia in a body-fixed frame) and particles (no inertia)."""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

from ..load import Mapping, Node, Scalar, Sequence, quote
from ..names import normalize_name
from .nodes import did_you_mean, spell_out
from .objects import INERTIAL, SHAPES, Body, Look, Scene
from .references import SceneReader

if TYPE_CHECKING:
    from .sections import Section


def read_bodies(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``bodies: {b: {mass, center, inertia, angle | frame, about}}``; at least one."""
    node = root.get(section.name)
    if node is None:
        r.error(root, "the problem has no bodies: (declare at least one body)")
        return
    instant = not scene.coordinates and root.get("impact") is not None  # an impact
    at_rest = not scene.coordinates and not instant  # statics: every body in equilibrium
    for key, spec in r.named_specs(node, section.name, section.item, section.keys, name_first=True):
        implied: frozenset[str] = frozenset()
        if at_rest:
            spec, implied = equilibrium_spec(r, key, spec, scene)
        elif instant and spec.get("inertia") is not None and spec.get("angle") is None:
            entries = [*spec.entries, (_at(key, "angle"), _at(key, "0"))]  # one instant
            spec = Mapping(spec.line, spec.column, entries=entries)
        elif (particle := spec.get("particle")) is not None and spec.get("inertia") is not None:
            r.error(particle, f"{quote(key.text)} has inertia: so it is not a particle")
        mass = r.scalar(spec.get("mass"), "mass")
        center = r.scalar(spec.get("center"), "center")
        if mass is None and spec.get("mass") is None:
            r.error(
                key,
                f"body {quote(key.text)} has no mass: write {key.text}: {{mass: m, center: C, "
                "...} with m declared under given: (a scene with coordinates is dynamics: "
                "every body has a mass)",
            )
        if center is None and spec.get("center") is None:
            r.error(key, f"body {quote(key.text)} has no center: (the point at its centre of mass)")
        unplaced = at_rest and center is not None and not center.text  # complete_bodies
        if center is not None and not unplaced and not r.point_ref(center, scene, "center"):
            center = None
        if scene.dimension == 3:
            body = spatial_body(r, key, spec, mass, center, scene)
        else:
            body = planar_body(r, key, spec, mass, center)
        if body is not None:
            body.implied = implied
            body.look = read_look(r, spec, key, scene)
            scene.bodies[key.text] = body
        elif key.text not in scene.bodies:  # its errors are said: its name still resolves,
            scene.bodies[key.text] = stand_in(key, scene)  # not "not a declared body" again


def read_look(r: SceneReader, spec: Mapping, key: Scalar, scene: Scene) -> Look | None:
    """A body's ``draw: {shape: disk, size: R, at: O}`` (any key may be left out). It is a
    hint for the picture only: what is wrong in it is left out, never an error of the file
    (``fbdcheck lint`` warns of it: the draw-hint check)."""
    node = spec.get("draw")
    if not isinstance(node, Mapping):
        return None
    shape = node.get("shape")
    size = node.get("size")
    at = node.get("at")
    return Look(
        shape if isinstance(shape, Scalar) and shape.text in SHAPES else None,
        size if isinstance(size, Scalar) and size.text else None,
        at if isinstance(at, Scalar) and normalize_name(at.text) in scene.points else None,
    )


def equilibrium_spec(
    r: SceneReader, key: Scalar, spec: Mapping, scene: Scene
) -> tuple[Mapping, frozenset[str]]:
    """A body of a scene without coordinates, completed: no ``mass`` is massless, no
    ``center`` is left for :func:`fbdcheck.scene.equilibrium.complete_bodies` to place
    (a massless body's centre is only where its unplaced forces act), and a body is rigid —
    zero inertia, angle 0, in 3D the inertial frame — unless ``particle: true``.

    The given keys win; what is added is located at the body's name, and named in the
    second value returned."""
    particle = spec.get("particle")
    if particle is not None and not (isinstance(particle, Scalar) and particle.kind == "bool"):
        r.error(particle, "particle: is true or false")
    is_particle = isinstance(particle, Scalar) and particle.text.lower() in ("true", "yes", "on")
    added = {"mass": "0", "center": ""}
    rigid = not is_particle or spec.get("inertia") is not None
    if rigid:  # planar: its angle (0, a body at rest); 3D: its frame (the inertial one)
        added |= (
            {"inertia": "0", "angle": "0"}
            if scene.dimension == 2
            else {"inertia": "", "frame": INERTIAL}
        )
    entries: list[tuple[Scalar, Node]] = [(k, v) for k, v in spec.entries if k.text != "particle"]
    implied = {name for name in added if spec.get(name) is None}
    if scene.dimension == 3 and "inertia" in implied:
        zero = _at(key, "0")
        entries.append((_at(key, "inertia"), Sequence(key.line, key.column, items=[zero] * 3)))
        del added["inertia"]
    entries += [(_at(key, name), _at(key, text)) for name, text in added.items() if name in implied]
    return Mapping(spec.line, spec.column, entries=entries), frozenset(implied)


def stand_in(key: Scalar, scene: Scene) -> Body:
    """A body whose errors are reported already, kept under its name so that the forces,
    contacts and moments naming it are not reported as naming no body (the scene is
    rejected with those errors; the stand-in is never modelled)."""
    zero = _at(key, "0")
    if scene.dimension == 3:
        return Body(key, zero, _at(key, ""), [zero, zero, zero], None, _at(key, INERTIAL))
    return Body(key, zero, _at(key, ""), zero, zero)


def _at(key: Scalar, text: str) -> Scalar:
    return Scalar(key.line, key.column, text=text)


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
    if frame is not None:
        spell_out(frame)  # a Greek letter spelt out, as declared
    if frame is not None and frame.text not in scene.frames and frame.text != INERTIAL:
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
