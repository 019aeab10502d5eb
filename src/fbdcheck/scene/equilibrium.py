"""Statics: the bodies of a scene without coordinates, completed once everything that acts
on them is read.

A body in equilibrium needs neither mass, inertia nor angle (docs/format.md, Statics):
:func:`fbdcheck.scene.bodies.equilibrium_spec` fills those in as it reads the body, and
:func:`complete_bodies` then

- places a massless body's centre where it needs one: at the point of its own name (a
  truss joint ``A`` at point ``A``), else at its moment point, else at the first point a
  force acts on it (the centre of a massless body only stands for the point an
  ``at:``-less force or member acts at and the default moment point);
- makes a body all of whose loads act at one point a particle (a ring where cables meet,
  a truss joint): its moment equation says nothing and is not counted.

>>> from fbdcheck.load import parse_yaml
>>> from fbdcheck.scene import build_scene
>>> scene = build_scene(parse_yaml(
...     "points: {A: [0, 0], B: [1, 0]}\\nbodies: {ring: {}, bar: {}}\\nunknowns: [T, R]\\n"
...     "forces:\\n  t: {body: ring, at: A, vector: [T, 0]}\\n"
...     "  r: {body: ring, at: A, vector: [0, R]}\\n  p: {body: bar, at: B, vector: [0, R]}\\n"
...     "  q: {body: bar, at: A, vector: [0, -R]}\\n"))
>>> scene.bodies["ring"].is_particle, scene.bodies["bar"].is_particle
(True, False)
>>> scene.bodies["bar"].center.text
'B'
"""

from __future__ import annotations

from ..load import Scalar, quote
from .nodes import NodeReader
from .objects import DistributedSpec, Scene


def complete_bodies(r: NodeReader, scene: Scene) -> None:
    """Each body of a statics scene placed, and a particle if its loads meet at one point."""
    if scene.coordinates or scene.impact is not None:
        return
    for name, body in scene.bodies.items():
        if not body.center.text and "center" not in body.implied:
            continue  # a stand-in for a body whose errors are reported (scene.bodies)
        points = load_points(scene, name)
        if not body.center.text:
            own = name if name in scene.points else None
            place = own or _moment_point(scene, name) or next(iter(points), None)
            if "mass" not in body.implied:
                r.error(body.name, f"body {quote(name)} has a mass but no center:")
            elif place is None:
                r.error(body.name, f"nothing acts on {quote(name)}: give it center: (a point)")
            if place is None:
                continue
            body.center = Scalar(body.name.line, body.name.column, text=place)
        if "mass" not in body.implied:
            points.setdefault(body.center.text, None)  # its weight acts there
        if {"inertia"} <= body.implied and len(points) <= 1 and not _has_couple(scene, name):
            body.inertia, body.angle, body.frame = None, None, None
            scene.moments.pop(name, None)  # about any point: a combination of the forces'
            body.implied |= {"particle"}


def load_points(scene: Scene, body: str) -> dict[str, None]:
    """The points where forces and springs act on ``body``, in the order of the file
    (a force without ``at:`` acts at the centre)."""
    points: dict[str, None] = {}
    centre = scene.bodies[body].center.text
    for f in scene.forces:
        if body not in (f.body.text, f.reaction_on.text if f.reaction_on is not None else None):
            continue
        if isinstance(f.vector, DistributedSpec):  # spread along a segment: not at one point
            points.setdefault(f.vector.start.text, None)
            points.setdefault(f.vector.end.text, None)
        else:
            points.setdefault(f.at.text if f.at is not None else centre, None)
    for s in scene.springs:
        for on, at in zip(s.bodies, s.at, strict=False):
            if on.text == body:
                points.setdefault(at.text, None)
    for m in scene.members:
        for k, on in enumerate(m.bodies):
            if on.text == body:
                points.setdefault(m.at[k].text if m.at is not None else centre, None)
    points.pop("", None)  # an unplaced centre is not a point yet
    return points


def _moment_point(scene: Scene, body: str) -> str | None:
    point = scene.moments.get(body)
    return point.text if point is not None and point.text in scene.points else None


def _has_couple(scene: Scene, body: str) -> bool:
    return any(c.body.text == body for c in scene.couples)


__all__ = ["complete_bodies", "load_points"]
