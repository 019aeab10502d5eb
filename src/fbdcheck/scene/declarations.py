"""Section readers for what the scene is made in: its dimension, the given quantities,
the coordinates and generalized speeds, the rotating frames and the points."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..load import Mapping, Scalar, Sequence, cut, quote
from .nodes import did_you_mean, finite_number, size, spell_out
from .objects import AXES, ICR, INERTIAL, Coordinate, Frame, Given, Scene
from .references import SceneReader

if TYPE_CHECKING:
    from .sections import Section


def read_dimension(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """Stated, or 3 if the scene has rotations or a 3-component point, else 2."""
    s = r.scalar(root.get(section.name), section.name)
    if s is not None:
        if s.text in ("2", "3"):
            scene.dimension = int(s.text)
        else:
            r.error(s, f"dimension must be 2 or 3, not {quote(s.text)}")
        return
    frames, points = root.get("frames"), root.get("points")
    if isinstance(frames, Mapping) and any(
        isinstance(f, Mapping) and f.get("rotations") is not None for _, f in frames.entries
    ):
        scene.dimension = 3
    elif isinstance(points, Mapping) and any(
        isinstance(v, Sequence) and len(v.items) == 3 for _, v in points.entries
    ):
        scene.dimension = 3


def read_given(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``given: {m: kg}`` or ``{m: {unit: kg, value: 2}}``."""
    for key, value in r.named(root.get(section.name), section.name, section.item):
        if isinstance(value, Mapping):
            r.keys(value, section.keys, f"given {quote(key.text)}")
            unit, val = value.get("unit"), value.get("value")
            scene.given[key.text] = Given(
                key,
                r.scalar(unit, "unit") if unit else None,
                r.scalar(val, "value") if val else None,
            )
        elif isinstance(value, Scalar) and value.text != "1" and finite_number(value.text):
            meant = "m/s^2" if key.text == "g" else "its unit"  # a value where a unit belongs
            r.error(
                value,
                f"{value.text} is a value, not a unit: write {key.text}: "
                f"{{unit: {meant}, value: {value.text}}} ({key.text}: 1 if it has no unit)",
            )
        else:
            scene.given[key.text] = Given(key, r.scalar(value, f"unit of {cut(key.text)}"), None)


def read_coordinates(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``coordinates: {x: m}``, or a plain list of names (units unstated)."""
    node = root.get(section.name)
    if isinstance(node, Sequence):
        seen: dict[str, str] = {}
        for item in node.items:
            s = r.scalar(item, "a coordinate")
            written = s.text if s is not None else ""
            if s is not None and r.name(s, section.item) and r.spelt_once(s, written, seen):
                scene.coordinates[s.text] = Coordinate(s, None)
        return
    for key, value in r.named(node, section.name, section.item):
        scene.coordinates[key.text] = Coordinate(key, r.scalar(value, f"unit of {cut(key.text)}"))


def read_speeds(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``speeds: {w1: expression}``, generalized speeds as rates of the coordinates."""
    for key, value in r.entries(root.get(section.name), section.name):
        expr = r.scalar(value, f"speed {cut(key.text)}")
        if r.name(key, section.item) and expr is not None:
            scene.speeds[key.text] = expr


def read_frames(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``frames: {B: {parent, angle | rotations | axis + angle}}``, each after its parent."""
    reserved = {INERTIAL: "'N' is the inertial frame; it needs no declaration"}
    node = root.get(section.name)
    specs = r.named_specs(node, section.name, section.item, section.keys, reserved=reserved)
    for key, spec in specs:
        parent = r.scalar(spec.get("parent"), "parent")
        if parent is not None:
            spell_out(parent)
        if parent is not None and parent.text != INERTIAL and parent.text not in scene.frames:
            hint = did_you_mean(parent.text, [INERTIAL, *scene.frames])
            r.error(parent, f"parent {quote(parent.text)} is not a frame declared above{hint}")
            continue
        rotations = rotations_of(r, spec, key, scene, section.part_limits["rotations"])
        axis = None
        if (axis_node := spec.get("axis")) is not None and spec.get("angle") is not None:
            if scene.dimension != 3:
                r.error(axis_node, "a planar frame turns about z: give angle: only")
                continue
            vec = r.vector(axis_node, "axis", key, scene)
            if vec is None:
                continue
            axis = vec.components
        if rotations is not None:
            scene.frames[key.text] = Frame(key, parent, rotations, axis)


def rotations_of(
    r: SceneReader, spec: Mapping, key: Scalar, scene: Scene, limit: int
) -> list[tuple[Scalar, Scalar]] | None:
    """A frame's ``angle:`` (about z) or its ``rotations: [[axis, angle], ...]``."""
    angle, rotations = spec.get("angle"), spec.get("rotations")
    if (angle is None) == (rotations is None):
        r.error(
            key,
            f"frame {quote(key.text)} needs angle: (about z) or rotations: [[axis, "
            "angle], ...] (not both)",
        )
        return None
    if angle is not None:
        a = r.scalar(angle, "angle")
        return [(Scalar(a.line, a.column, text="z"), a)] if a is not None else None
    if (axis := spec.get("axis")) is not None:
        r.error(axis, "axis: goes with angle: (a turn about that axis)")
        return None
    assert rotations is not None  # exactly one of angle and rotations is given
    if size(rotations) > limit:
        r.error(
            rotations,
            f"frame {quote(key.text)} has {size(rotations)} rotations; the limit is "
            f"{limit} (docs/format.md, Limits)",
        )
        return None
    out = []
    for item in r.sequence(rotations, "rotations"):
        if not isinstance(item, Sequence) or len(item.items) != 2:
            r.error(item, "each rotation is [axis, angle], like [z, psi]")
            return None
        axis, a = (r.scalar(i, "rotation") for i in item.items)
        if axis is None or a is None:
            return None
        if axis.text not in AXES:
            r.error(axis, f"rotation axis must be x, y or z, not {quote(axis.text)}")
            return None
        out.append((axis, a))
    if out and scene.dimension == 2 and any(axis.text != "z" for axis, _ in out):
        r.error(key, "a planar frame rotates about z only")
        return None
    return out


def read_points(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``points: {P: [x, y]}`` or ``{P: {in: B, from: Q, components: [...]}}``."""
    reserved = {ICR: "'ICR' is reserved: it names the instantaneous centre of rotation"}
    for key, value in r.named(root.get(section.name), section.name, section.item, reserved):
        vec = r.vector(value, f"point {cut(key.text)}", key, scene, point=True)
        if vec is not None:
            scene.points[key.text] = vec
