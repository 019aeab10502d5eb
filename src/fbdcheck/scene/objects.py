"""The validated scene's objects: what the student drew, every leaf still located text."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..load import Mapping, Node, Scalar, SourceError

INERTIAL = "N"  # the inertial frame, never declared
CENTER = "C"  # a body's centre of mass, in moments:
ICR = "ICR"  # the instantaneous centre of rotation, in moments:
AXES = ("x", "y", "z")


@dataclass
class Given:
    """A given quantity: its unit and, optionally, its value."""

    name: Scalar
    unit: Scalar | None
    value: Scalar | None


@dataclass
class Coordinate:
    """A generalized coordinate and its unit (if stated)."""

    name: Scalar
    unit: Scalar | None


@dataclass
class VectorSpec:
    """Components, in the inertial frame or in ``frame``; a point may be ``origin`` + vector."""

    components: list[Scalar]
    node: Node
    frame: Scalar | None = None
    origin: Scalar | None = None


@dataclass
class FrictionSpec(VectorSpec):
    """Kinetic friction: magnitude mu*normal, opposite to the slip direction (components)."""

    mu: Scalar = field(kw_only=True)
    normal: Scalar = field(kw_only=True)


@dataclass
class DistributedSpec(VectorSpec):
    """A load spread along a body from ``start`` to ``end``: its force per unit length
    (components, polynomials in ``s``, the distance from ``start``)."""

    start: Scalar = field(kw_only=True)
    end: Scalar = field(kw_only=True)


@dataclass
class Frame:
    """A frame rotating relative to its parent: successive body-fixed rotations."""

    name: Scalar
    parent: Scalar | None  # None: the inertial frame N
    rotations: list[tuple[Scalar, Scalar]]  # (axis x|y|z, angle expression)
    axis: list[Scalar] | None = None  # axis-angle: one turn by ``angle`` about this axis


SHAPES = ("disk", "ring", "sphere", "shell", "rod", "block", "dot")
"""What ``draw: {shape: …}`` of a body may say (docs/pictures.md)."""
LOOK_KEYS = ("shape", "size", "at")


@dataclass
class Look:
    """A body's ``draw: {shape, size, at}``: its outline in the picture, the radius (round
    shapes), length (a rod) or side (a block), an expression of the givens, and the point
    the shape is centred on (an unbalanced wheel's geometric centre)."""

    shape: Scalar | None
    size: Scalar | None
    at: Scalar | None = None  # the shape's centre, a point (default: the centre of mass)


@dataclass
class Body:
    """A rigid body (with inertia) or a particle (without)."""

    name: Scalar
    mass: Scalar
    center: Scalar
    inertia: Scalar | list[Scalar] | list[list[Scalar]] | None
    angle: Scalar | None
    frame: Scalar | None = None  # 3D: the body-fixed frame
    about: Scalar | None = None  # the point the inertia is given about (default: the centre)
    implied: frozenset[str] = frozenset()  # statics: the keys the scene filled in (massless ...)
    look: Look | None = None  # draw: how the picture draws it (else as its inertia says)

    @property
    def is_particle(self) -> bool:
        """No inertia: a point mass."""
        return self.inertia is None


@dataclass
class Force:
    """A force on a body at a point; ``between`` two bodies, a pair (third law)."""

    name: Scalar
    body: Scalar
    at: Scalar | None  # None: the body's centre
    vector: VectorSpec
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
class Member:
    """A two-force member (a truss bar, a link): massless, pinned at its two ends ``at`` on
    ``bodies`` (default each body's centre), it pulls them towards each other with its
    axial force ``force`` — tension positive."""

    name: Scalar
    bodies: list[Scalar]
    at: list[Scalar] | None
    force: Scalar


@dataclass
class Contact:
    """A kinematic fact: the body's material point at ``at`` is at rest (rolling, pin) or
    slides along a surface (slider: no velocity along ``normal``) — relative to the
    ``other`` body's material point there, when the contact is ``between`` two bodies."""

    name: Scalar
    body: Scalar
    at: Scalar
    kind: Scalar
    normal: VectorSpec | None = None
    # string: from ``at`` on ``body`` over fixed points ``over`` to ``other_at`` on ``other``
    other: Scalar | None = None
    other_at: Scalar | None = None
    over: list[Scalar] | None = None
    lengths: list[Scalar] | None = None  # the two strand lengths (optional, checked)


@dataclass
class BodyMotion:
    """A body's velocity (of its centre) and angular velocity before and after an impact
    (before: None is at rest)."""

    body: Scalar
    velocity_before: VectorSpec | None
    omega_before: Scalar | None
    velocity_after: VectorSpec | None
    omega_after: Scalar | None


@dataclass
class Restitution:
    """The normal velocities at a contact point: after = −e × before (relative, when the
    contact is ``between`` two bodies; against the fixed surface for one)."""

    bodies: list[Scalar]
    at: Scalar
    normal: VectorSpec
    e: Scalar


@dataclass
class Impact:
    """An impact over an instant: each body's motion before and after, the restitutions."""

    motions: list[BodyMotion]
    restitutions: list[Restitution]


@dataclass
class Couple:
    """A pure moment on a body."""

    name: Scalar
    body: Scalar
    moment: Scalar | VectorSpec  # planar: a scalar (ccw); 3D: a vector


@dataclass
class Scene:
    """A problem as the student described it; every leaf remembers its line and column."""

    title: str = ""
    student: Scalar | None = None  # who submitted it (batch grading)
    rubric: Mapping | None = None  # a key's points per part (validated by grading)
    feedback: str | dict[str, str] | None = None  # a key's feedback level(s) for grade
    lint_disable: list[Scalar] = field(default_factory=list)  # lint checks silenced here
    draw: dict[str, Scalar] = field(default_factory=dict)  # the configuration drawn: name -> value
    dimension: int = 2
    given: dict[str, Given] = field(default_factory=dict)
    coordinates: dict[str, Coordinate] = field(default_factory=dict)
    speeds: dict[str, Scalar] = field(default_factory=dict)  # generalized speeds, as rates
    frames: dict[str, Frame] = field(default_factory=dict)
    points: dict[str, VectorSpec] = field(default_factory=dict)
    bodies: dict[str, Body] = field(default_factory=dict)
    forces: list[Force] = field(default_factory=list)
    couples: list[Couple] = field(default_factory=list)
    springs: list[Spring] = field(default_factory=list)
    members: list[Member] = field(default_factory=list)
    contacts: list[Contact] = field(default_factory=list)
    gravity: VectorSpec | None = None
    unknowns: list[Scalar] = field(default_factory=list)
    constraints: list[Scalar] = field(default_factory=list)
    moments: dict[str, Scalar] = field(default_factory=dict)
    equations: list[Scalar] = field(default_factory=list)
    answers: list[tuple[Scalar, Scalar]] = field(default_factory=list)
    instant: list[tuple[Scalar, Scalar]] = field(default_factory=list)
    initial: list[tuple[Scalar, Scalar]] = field(default_factory=list)
    tolerance: Scalar | None = None
    linearize: dict[str, Scalar] | None = None  # coordinate -> equilibrium value (else 0)
    find: list[Scalar] | None = None  # the unknowns the equations must determine (None: all)
    impact: Impact | None = None  # a collision or blow: velocities before and after
    dropped: list[SourceError] = field(default_factory=list)  # forces/couples left out
