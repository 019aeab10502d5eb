"""Stage 2: the validated scene — what the student drew, still as located text.

:func:`build_scene` checks the structure of a problem file (keys, kinds of
values, references between bodies, points and forces) and reports *every*
problem at once. Expressions stay text here; the next stage parses them.

>>> from fbdcheck.load import parse_yaml
>>> scene = build_scene(parse_yaml("coordinates: {x: m}\\npoints: {C: [x, 0]}\\n"
...     "bodies: {b: {mass: m, center: C}}\\ngiven: {m: kg}\\n"))
>>> scene.bodies["b"].is_particle
True
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .load import BOOLEAN_WORDS, InputInvalid, Mapping, Node, Scalar, Sequence, SourceError

TOP_LEVEL_KEYS = (
    "title",
    "dimension",
    "given",
    "coordinates",
    "points",
    "bodies",
    "forces",
    "couples",
    "springs",
    "gravity",
    "unknowns",
    "constraints",
    "moments",
    "equations",
    "answers",
    "instant",
    "initial",
    "tolerance",
)
BODY_KEYS = ("mass", "center", "inertia", "angle")
FORCE_KEYS = ("body", "between", "at", "vector")
SPRING_KEYS = (
    "body",
    "between",
    "at",
    "anchor",
    "stiffness",
    "natural_length",
    "damping",
    "length",
)
COUPLE_KEYS = ("body", "moment")
GIVEN_KEYS = ("unit", "value")
CENTER = "C"
ICR = "ICR"


def did_you_mean(word: str, choices: list[str] | tuple[str, ...]) -> str:
    """``"; did you mean 'P'?"`` when a close match exists, else ``""``."""
    from difflib import get_close_matches

    close = get_close_matches(word, list(choices), n=1, cutoff=0.5)
    return f"; did you mean {close[0]!r}?" if close else ""


@dataclass
class Given:
    name: Scalar
    unit: Scalar | None
    value: Scalar | None


@dataclass
class Coordinate:
    name: Scalar
    unit: Scalar | None


@dataclass
class Body:
    name: Scalar
    mass: Scalar
    center: Scalar
    inertia: Scalar | None
    angle: Scalar | None

    @property
    def is_particle(self) -> bool:
        return self.inertia is None


@dataclass
class Force:
    name: Scalar
    body: Scalar
    at: Scalar | None  # None: the body's centre
    vector: list[Scalar]
    reaction_on: Scalar | None = None  # `between: [A, B]`: B feels the opposite force


@dataclass
class Spring:
    """A linear spring and/or damper from point ``at[0]`` of ``bodies[0]`` to the other end."""

    name: Scalar
    bodies: list[Scalar]  # one body (the other end is the fixed ``anchor``) or two
    at: list[Scalar]  # the attachment point on each body
    anchor: Scalar | None
    stiffness: Scalar | None
    natural_length: Scalar | None
    damping: Scalar | None
    length: Scalar | None


@dataclass
class Couple:
    name: Scalar
    body: Scalar
    moment: Scalar


@dataclass
class Scene:
    """A problem as the student described it; every leaf remembers its line and column."""

    title: str = ""
    dimension: int = 2
    given: dict[str, Given] = field(default_factory=dict)
    coordinates: dict[str, Coordinate] = field(default_factory=dict)
    points: dict[str, list[Scalar]] = field(default_factory=dict)
    bodies: dict[str, Body] = field(default_factory=dict)
    forces: list[Force] = field(default_factory=list)
    couples: list[Couple] = field(default_factory=list)
    springs: list[Spring] = field(default_factory=list)
    gravity: list[Scalar] | None = None
    unknowns: list[Scalar] = field(default_factory=list)
    constraints: list[Scalar] = field(default_factory=list)
    moments: dict[str, Scalar] = field(default_factory=dict)
    equations: list[Scalar] = field(default_factory=list)
    answers: list[tuple[Scalar, Scalar]] = field(default_factory=list)
    instant: list[tuple[Scalar, Scalar]] = field(default_factory=list)
    initial: list[tuple[Scalar, Scalar]] = field(default_factory=list)
    tolerance: Scalar | None = None


class _Builder:
    def __init__(self) -> None:
        self.errors: list[SourceError] = []

    def error(self, node: Node, message: str) -> None:
        self.errors.append(node.error(message))

    def mapping(self, node: Node | None, what: str) -> Mapping | None:
        if node is None:
            return None
        if isinstance(node, Mapping):
            return node
        if isinstance(node, Scalar) and node.kind == "null":
            return Mapping(node.line, node.column)
        self.error(node, f"{what} must be a mapping (name: value)")
        return None

    def sequence(self, node: Node | None, what: str) -> list[Node]:
        if node is None:
            return []
        if isinstance(node, Sequence):
            return node.items
        if isinstance(node, Scalar) and node.kind == "null":
            return []
        self.error(node, f"{what} must be a list (one '- item' per line)")
        return []

    def scalar(self, node: Node | None, what: str) -> Scalar | None:
        if node is None:
            return None
        if isinstance(node, Scalar):
            if node.kind == "null" and not node.quoted:
                self.error(node, f"{what} is empty")
                return None
            return node
        self.error(node, f"{what} must be a single value, not a {type(node).__name__.lower()}")
        return None

    def keys(self, mapping: Mapping, allowed: tuple[str, ...], what: str) -> None:
        for key, _ in mapping.entries:
            if key.text not in allowed:
                hint = did_you_mean(key.text, allowed)
                if key.text.lower() in BOOLEAN_WORDS and not hint:
                    hint = (
                        " (note: YAML 1.1 reads this word as a boolean; fbdcheck keeps it as text)"
                    )
                if not hint:
                    hint = f"; expected one of: {', '.join(allowed)}"
                self.error(key, f"unknown key {key.text!r} in {what}{hint}")

    def name(self, key: Scalar, what: str) -> bool:
        text = key.text
        if (
            not text
            or not (text[0].isalpha() or text[0] == "_")
            or not text.replace("_", "a").isalnum()
        ):
            self.error(key, f"{what} name {text!r} must be a plain name (letters, digits, _)")
            return False
        return True

    def build(self, root: Mapping) -> Scene:
        scene = Scene()
        self.keys(root, TOP_LEVEL_KEYS, "the problem")
        title = root.get("title")
        if isinstance(title, Scalar):
            scene.title = title.text
        self.dimension(root.get("dimension"), scene)
        self.given(root, scene)
        self.coordinates(root, scene)
        self.points(root, scene)
        self.bodies(root, scene)
        self.forces(root, scene)
        self.couples(root, scene)
        self.springs(root, scene)
        self.gravity(root, scene)
        for item in self.sequence(root.get("unknowns"), "unknowns"):
            s = self.scalar(item, "an unknown")
            if s is not None and self.name(s, "unknown"):
                scene.unknowns.append(s)
        for key, what, target in (
            ("constraints", "a constraint", scene.constraints),
            ("equations", "an equation", scene.equations),
        ):
            for item in self.sequence(root.get(key), key):
                s = self.scalar(item, what)
                if s is not None:
                    target.append(s)
        self.moments(root, scene)
        for key in ("answers", "instant", "initial"):
            m = self.mapping(root.get(key), key)
            for k, v in m.entries if m else []:
                s = self.scalar(v, f"{key}: {k.text}")
                if s is not None:
                    getattr(scene, key).append((k, s))
        scene.tolerance = self.scalar(root.get("tolerance"), "tolerance")
        self.duplicate_names(scene)
        return scene

    def dimension(self, node: Node | None, scene: Scene) -> None:
        s = self.scalar(node, "dimension")
        if s is None:
            return
        if s.text == "3":
            self.error(s, "3D problems are not supported yet; this version checks planar scenes")
        elif s.text != "2":
            self.error(s, f"dimension must be 2 or 3, not {s.text!r}")

    def given(self, root: Mapping, scene: Scene) -> None:
        m = self.mapping(root.get("given"), "given")
        for key, value in m.entries if m else []:
            if not self.name(key, "given"):
                continue
            if isinstance(value, Mapping):
                self.keys(value, GIVEN_KEYS, f"given {key.text!r}")
                unit, val = value.get("unit"), value.get("value")
                scene.given[key.text] = Given(
                    key,
                    self.scalar(unit, "unit") if unit else None,
                    self.scalar(val, "value") if val else None,
                )
            else:
                scene.given[key.text] = Given(key, self.scalar(value, f"unit of {key.text}"), None)

    def coordinates(self, root: Mapping, scene: Scene) -> None:
        node = root.get("coordinates")
        if isinstance(node, Sequence):  # a plain list of names, units unstated
            for item in node.items:
                s = self.scalar(item, "a coordinate")
                if s is not None and self.name(s, "coordinate"):
                    scene.coordinates[s.text] = Coordinate(s, None)
            return
        m = self.mapping(node, "coordinates")
        for key, value in m.entries if m else []:
            if self.name(key, "coordinate"):
                scene.coordinates[key.text] = Coordinate(
                    key, self.scalar(value, f"unit of {key.text}")
                )

    def vector(self, node: Node | None, what: str, at: Node) -> list[Scalar] | None:
        if node is None:
            self.error(at, f"{what} is missing")
            return None
        if not isinstance(node, Sequence):
            self.error(node, f"{what} must be a list of components like [Fx, Fy]")
            return None
        if len(node.items) != 2:
            self.error(
                node,
                f"{what} has {len(node.items)} component{'s' if len(node.items) != 1 else ''}; "
                "a planar vector has 2: [x, y]",
            )
            return None
        parts = [self.scalar(item, f"a component of {what}") for item in node.items]
        return None if any(p is None for p in parts) else parts  # type: ignore[return-value]

    def points(self, root: Mapping, scene: Scene) -> None:
        m = self.mapping(root.get("points"), "points")
        for key, value in m.entries if m else []:
            if not self.name(key, "point"):
                continue
            if key.text == ICR:
                self.error(key, "'ICR' is reserved: it names the instantaneous centre of rotation")
                continue
            vec = self.vector(value, f"point {key.text}", key)
            if vec is not None:
                scene.points[key.text] = vec

    def point_ref(self, node: Scalar, scene: Scene, what: str) -> bool:
        if node.text in scene.points:
            return True
        self.error(
            node,
            f"{what} {node.text!r} is not a declared point"
            + (
                did_you_mean(node.text, list(scene.points))
                or f" (points: {', '.join(scene.points) or 'none'})"
            ),
        )
        return False

    def body_ref(self, node: Scalar | None, scene: Scene, what: str) -> bool:
        if node is None:
            return False
        if node.text in scene.bodies:
            return True
        hint = did_you_mean(node.text, list(scene.bodies))
        if node.kind == "bool" and not node.quoted:
            hint += " (YAML 1.1 would read this word as a boolean; fbdcheck keeps it as text)"
        self.error(node, f"{what} {node.text!r} is not a declared body{hint}")
        return False

    def bodies(self, root: Mapping, scene: Scene) -> None:
        node = root.get("bodies")
        if node is None:
            self.error(root, "the problem has no bodies: (declare at least one body)")
            return
        m = self.mapping(node, "bodies")
        for key, value in m.entries if m else []:
            if not self.name(key, "body"):
                continue
            spec = self.mapping(value, f"body {key.text}")
            if spec is None:
                continue
            self.keys(spec, BODY_KEYS, f"body {key.text!r}")
            mass = self.scalar(spec.get("mass"), "mass")
            center = self.scalar(spec.get("center"), "center")
            if mass is None and spec.get("mass") is None:
                self.error(key, f"body {key.text!r} has no mass:")
            if center is None and spec.get("center") is None:
                self.error(
                    key, f"body {key.text!r} has no center: (the point at its centre of mass)"
                )
            if center is not None and not self.point_ref(center, scene, "center"):
                center = None
            inertia = self.scalar(spec.get("inertia"), "inertia")
            angle = self.scalar(spec.get("angle"), "angle")
            if inertia is not None and angle is None:
                self.error(key, f"rigid body {key.text!r} needs angle: (its orientation, ccw)")
            if inertia is None and angle is not None:
                self.error(
                    angle,
                    f"body {key.text!r} has an angle but no inertia: (a particle has no angle)",
                )  # noqa: E501
            if mass is not None and center is not None:
                scene.bodies[key.text] = Body(key, mass, center, inertia, angle)

    def acted_on(self, spec: Mapping, key: Scalar, scene: Scene, what: str, count: int = 2):
        """The bodies a force or spring acts on: ``body: B`` or ``between: [A, B]``."""
        body, between = spec.get("body"), spec.get("between")
        if (body is None) == (between is None):
            self.error(
                key,
                f"{what} {key.text!r} needs body: B, or between: [A, B] for an "
                "interaction (not both)",
            )
            return None
        if body is not None:
            b = self.scalar(body, "body")
            return [b] if self.body_ref(b, scene, "body") else None
        items = [self.scalar(n, "a body") for n in self.sequence(between, "between")]
        if len(items) != count or any(i is None for i in items):
            self.error(between, f"between: names exactly {count} bodies, like [A, B]")
            return None
        if items[0].text == items[1].text:
            self.error(between, "between: names the same body twice")
            return None
        return items if all(self.body_ref(i, scene, "between") for i in items) else None

    def forces(self, root: Mapping, scene: Scene) -> None:
        m = self.mapping(root.get("forces"), "forces")
        for key, value in m.entries if m else []:
            spec = self.mapping(value, f"force {key.text}")
            if spec is None or not self.name(key, "force"):
                continue
            self.keys(spec, FORCE_KEYS, f"force {key.text!r}")
            bodies = self.acted_on(spec, key, scene, "force")
            at = self.scalar(spec.get("at"), "at")
            ok = bodies is not None
            if at is not None and not self.point_ref(at, scene, "at"):
                ok = False
            if bodies is not None and len(bodies) == 2 and at is None:
                self.error(key, f"interaction {key.text!r} needs at: (the point where it acts)")
                ok = False
            vec = self.vector(spec.get("vector"), f"vector of force {key.text}", key)
            if ok and vec is not None and bodies:
                reaction = bodies[1] if len(bodies) == 2 else None
                scene.forces.append(Force(key, bodies[0], at, vec, reaction))

    def springs(self, root: Mapping, scene: Scene) -> None:
        m = self.mapping(root.get("springs"), "springs")
        for key, value in m.entries if m else []:
            spec = self.mapping(value, f"spring {key.text}")
            if spec is None or not self.name(key, "spring"):
                continue
            self.keys(spec, SPRING_KEYS, f"spring {key.text!r}")
            bodies = self.acted_on(spec, key, scene, "spring")
            at_node = spec.get("at")
            points = (
                [self.scalar(n, "a point") for n in self.sequence(at_node, "at")]
                if isinstance(at_node, Sequence)
                else [self.scalar(at_node, "at")]
            )
            anchor = self.scalar(spec.get("anchor"), "anchor")
            if bodies is None:
                continue
            if len(points) != len(bodies) or any(p is None for p in points):
                where = "at: [P, Q], one point per body" if len(bodies) == 2 else "at: P"
                self.error(at_node or key, f"spring {key.text!r} needs {where}")
                continue
            if (len(bodies) == 1) != (anchor is not None):
                self.error(
                    key,
                    f"spring {key.text!r} on one body needs anchor: (its fixed "
                    "end); between two bodies it has none",
                )
                continue
            ends = [*points, anchor] if anchor is not None else points
            if not all(self.point_ref(p, scene, "at") for p in ends):
                continue
            stiffness, damping = (self.scalar(spec.get(k), k) for k in ("stiffness", "damping"))
            if stiffness is None and damping is None:
                self.error(key, f"spring {key.text!r} needs stiffness:, damping: or both")
                continue
            scene.springs.append(
                Spring(
                    key,
                    bodies,
                    points,
                    anchor,
                    stiffness,
                    self.scalar(spec.get("natural_length"), "natural_length"),
                    damping,
                    self.scalar(spec.get("length"), "length"),
                )
            )

    def couples(self, root: Mapping, scene: Scene) -> None:
        m = self.mapping(root.get("couples"), "couples")
        for key, value in m.entries if m else []:
            spec = self.mapping(value, f"couple {key.text}")
            if spec is None or not self.name(key, "couple"):
                continue
            self.keys(spec, COUPLE_KEYS, f"couple {key.text!r}")
            body = self.scalar(spec.get("body"), "body")
            moment = self.scalar(spec.get("moment"), "moment")
            if spec.get("moment") is None:
                self.error(key, f"couple {key.text!r} has no moment:")
            if self.body_ref(body, scene, "body") and body and moment:
                scene.couples.append(Couple(key, body, moment))

    def gravity(self, root: Mapping, scene: Scene) -> None:
        node = root.get("gravity")
        if node is not None:
            scene.gravity = self.vector(node, "gravity", node)

    def moments(self, root: Mapping, scene: Scene) -> None:
        m = self.mapping(root.get("moments"), "moments")
        for key, value in m.entries if m else []:
            point = self.scalar(value, f"moment point of {key.text}")
            if not self.body_ref(key, scene, "moments for") or point is None:
                continue
            if scene.bodies[key.text].is_particle:
                self.error(
                    key, f"{key.text!r} is a particle (no inertia:), so it has no moment equation"
                )  # noqa: E501
            elif point.text in (CENTER, ICR) or self.point_ref(point, scene, "moment point"):
                scene.moments[key.text] = point

    def duplicate_names(self, scene: Scene) -> None:
        seen: dict[str, tuple[str, Scalar]] = {}
        groups = [
            ("given", [g.name for g in scene.given.values()]),
            ("coordinate", [c.name for c in scene.coordinates.values()]),
            ("unknown", scene.unknowns),
        ]
        for kind, names in groups:
            for name in names:
                if name.text in seen:
                    other, first = seen[name.text]
                    self.error(
                        name,
                        f"{name.text!r} is declared twice: as {other} "
                        f"(line {first.line}) and as {kind}",
                    )
                else:
                    seen[name.text] = (kind, name)


def build_scene(root: Mapping) -> Scene:
    """Validate a parsed problem file; raise :class:`InputInvalid` listing every problem."""
    builder = _Builder()
    scene = builder.build(root)
    if builder.errors:
        raise InputInvalid(sorted(builder.errors, key=lambda e: (e.line, e.column)))
    return scene
