"""The scene in sympy: every expression parsed, every name resolved.

Errors in the scene itself (points, bodies, forces, constraints ...) make the
file uncheckable and are raised together. Errors in the student's equations
and answers are kept per item, so the rest can still be checked.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import sympy

from ..expressions import (
    RESERVED,
    ExpressionError,
    Namespace,
    has_decimal,
    parse_equation,
    parse_expression,
)
from ..field import identically_zero
from ..load import InputInvalid, Scalar, SourceError
from ..names import normalize_name
from ..scene import (
    CENTER,
    INERTIAL,
    DistributedSpec,
    FrictionSpec,
    Scene,
    VectorSpec,
    in_source_order,
)
from ..scene.nodes import each_part
from .distributed import NotALoad, resultant
from .kinematics import time_derivative, vanishes
from .oscillation import is_oscillation_quantity, oscillation_symbol
from .symbols import coordinate_symbol, given_symbol, unknown_symbol
from .vectors import Vector, length, negated, rotation, scaled, squared_length, sub

if TYPE_CHECKING:  # annotations only: the scene's item classes, an impact's records
    from ..scene import Body, Frame, Spring
    from .impulse import Motion, RestitutionModel

__all__ = [
    "BodyModel",
    "CoupleModel",
    "ForceModel",
    "Model",
    "Parsed",
    "build_model",
    "locate",
]


ALONG = "s"  # the distance along a distributed load, in its per_length:


def locate(node: Scalar, offset: int, message: str) -> SourceError:
    """The source position of character ``offset`` of a scalar's text."""
    text = node.text
    first_line = text.split("\n", 1)[0]
    if offset > len(first_line) or "\n" in text:
        return SourceError(node.line, node.column, message)
    return SourceError(node.line, node.column + offset + (1 if node.quoted else 0), message)


@dataclass
class BodyModel:
    name: str
    mass: sympy.Expr
    center: str
    inertia: sympy.Expr | None  # about the centre, planar scalar; None: a particle
    angle: sympy.Expr | None
    source: Scalar
    rotation: sympy.Matrix | None = None  # 3D: body-frame components -> N components
    frame: str | None = None  # 3D: the body-fixed frame
    inertia_tensor: sympy.Matrix | None = None  # 3D: I_C in the body frame's components
    look: tuple[str | None, sympy.Expr | None, str | None] | None = None  # draw: shape, size, at

    @property
    def is_particle(self) -> bool:
        return self.inertia is None and self.inertia_tensor is None


@dataclass
class ForceModel:
    name: str
    body: str
    at: str
    vector: Vector
    source: Scalar
    kind: str = "applied"  # "applied", "reaction" (of a between:), "spring", "member", "weight"
    spread: tuple[str, str] | None = None  # a distributed load's resultant: the loaded segment


@dataclass
class CoupleModel:
    name: str
    body: str
    moment: sympy.Expr | Vector  # planar: a scalar; 3D: a vector
    source: Scalar


@dataclass
class Parsed:
    """A student's equation or answer: the text, where it is, and what it parsed to."""

    source: Scalar
    lhs: sympy.Expr | None = None
    rhs: sympy.Expr | None = None
    error: SourceError | None = None
    decimal: bool = False

    @property
    def text(self) -> str:
        return self.source.text

    @property
    def name(self) -> str:
        """The text with its Greek letters spelt out, as the names it stands for are:
        an answer's ``ω_n`` is ``omega_n``."""
        return normalize_name(self.source.text)


@dataclass
class Model:
    scene: Scene
    namespace: Namespace
    coordinates: list[str]
    given: dict[str, sympy.Symbol]
    given_values: dict[sympy.Symbol, sympy.Expr]
    unknowns: list[sympy.Symbol]
    points: dict[str, Vector]
    bodies: dict[str, BodyModel]
    forces: list[ForceModel]
    couples: list[CoupleModel]
    constraints: list[tuple[Scalar, sympy.Expr]]
    moment_points: dict[str, Scalar]
    equations: list[Parsed]
    answers: list[tuple[Parsed, Parsed]]  # (quantity, value)
    instant: dict[sympy.Symbol, sympy.Expr] = field(default_factory=dict)
    initial: dict[sympy.Symbol, sympy.Expr] = field(default_factory=dict)  # for first integrals
    tolerance: sympy.Rational = sympy.Rational(1, 1000)
    dimension: int = 2
    frames: dict[str, sympy.Matrix] = field(default_factory=dict)  # N components of each basis
    frame_chain: dict[str, tuple[str, list[tuple[str | Vector, sympy.Expr]]]] = field(
        default_factory=dict
    )  # frame -> (parent, [(axis, angle), ...])
    speeds: dict[sympy.Symbol, sympy.Expr] = field(default_factory=dict)  # w, w' -> in q, q', q''
    contact_normals: dict[str, Vector] = field(default_factory=dict)  # slider contacts
    dropped: list[SourceError] = field(default_factory=list)  # forces/couples left out
    string_lengths: dict[tuple[str, int], sympy.Expr] = field(default_factory=dict)
    linearize: dict[str, sympy.Expr] | None = None  # linearize: coordinate -> equilibrium
    impact: dict[str, Motion] | None = None  # impact: each body's velocities before, after
    restitution: list[RestitutionModel] = field(default_factory=list)
    gravity: Vector | None = None  # the gravity vector (each weight is mass × it)
    finite_forces: list[ForceModel] = field(default_factory=list)  # impact: not impulses
    symbols: dict[sympy.Basic, frozenset[sympy.Symbol]] = field(
        default_factory=dict, repr=False, compare=False
    )  # the symbols of its expressions' parts (expressions.symbols_in), found once each


def with_look(body: BodyModel, b: Body, given: set[str]) -> BodyModel:
    """``body`` with its ``draw: {shape, size, at}``. The size is an expression of the
    givens; one that is not is left out (a picture's hint never invalidates a file: lint
    warns of it, check-draw-hint)."""
    if b.look is not None:
        size = None
        if b.look.size is not None:
            try:
                size = parse_expression(b.look.size.text, Namespace(given=given, time=False))
            except ExpressionError:
                size = None
        shape = b.look.shape.text if b.look.shape is not None else None
        body.look = shape, size, (b.look.at.text if b.look.at is not None else None)
    return body


class _SceneReader:
    """Reads single items of the scene into sympy, collecting every error.

    The builder's reading half: an expression, a vector, an equation, a frame,
    a body, a spring's tension, a constraint. It holds what later readings refer
    to: the frames and the points read so far.
    """

    def __init__(self, scene: Scene):
        self.scene = scene
        self.errors: list[SourceError] = []
        self.dropped: list[SourceError] = list(scene.dropped)  # forces/couples left out
        self.ns = Namespace(
            given=set(scene.given),
            coordinates=set(scene.coordinates) | set(scene.speeds),
            unknowns={u.text for u in scene.unknowns},
        )
        self.positions = dataclasses.replace(self.ns, max_order=0)  # no rates in geometry
        self.frames: dict[str, sympy.Matrix] = {INERTIAL: sympy.eye(scene.dimension)}
        self.frame_chain: dict[str, tuple[str, list[tuple[str | Vector, sympy.Expr]]]] = {}
        self.points: dict[str, Vector] = {}
        self.given_values: dict[sympy.Symbol, sympy.Expr] = {}  # the givens stated a value

    def expr(self, node: Scalar, ns: Namespace | None = None) -> sympy.Expr | None:
        """An expression of the scene, or None (its error kept)."""
        try:
            return parse_expression(node.text, ns or self.ns)
        except ExpressionError as exc:
            self.errors.append(locate(node, exc.offset, exc.message))
            return None

    def vector(self, spec: VectorSpec, ns: Namespace | None = None) -> Vector | None:
        """Components in N: turned out of ``in:`` frame, added to ``from:`` point."""
        parsed = [self.expr(n, ns) for n in spec.components]
        parts = tuple(p for p in parsed if p is not None)
        if len(parts) != len(parsed):
            return None
        if not isinstance(spec, FrictionSpec) and spec.frame is None and spec.origin is None:
            return parts  # in N already: no matrix to make
        column = sympy.Matrix(parts)
        if isinstance(spec, FrictionSpec):  # −μ·N along the unit slip direction
            mu, normal = self.expr(spec.mu), self.expr(spec.normal)
            if mu is None or normal is None:
                return None
            if all(p == 0 for p in parts):
                self.errors.append(
                    spec.components[0].error(
                        "slip: a zero vector gives no direction for the friction"
                    )
                )
                return None
            column = -mu * normal * column / length(parts)
        if spec.frame is not None:
            if spec.frame.text not in self.frames:
                return None
            column = self.frames[spec.frame.text] * column
        if spec.origin is not None:
            if spec.origin.text not in self.points:
                return None
            column += sympy.Matrix(self.points[spec.origin.text])
        return tuple(column)

    def equation(self, node: Scalar, ns: Namespace | None = None) -> Parsed:
        """An equation ``lhs = rhs``; a parse error is kept in the result."""
        try:
            lhs, rhs = parse_equation(node.text, ns or self.ns)
            return Parsed(node, lhs, rhs, decimal=has_decimal(node.text))
        except ExpressionError as exc:
            return Parsed(node, error=locate(node, exc.offset, exc.message))

    def expression_item(self, node: Scalar) -> Parsed:
        """A quantity or value of an answer; a parse error is kept in the result."""
        try:
            value = parse_expression(node.text, self.ns)
            return Parsed(node, value, decimal=has_decimal(node.text))
        except ExpressionError as exc:
            return Parsed(node, error=locate(node, exc.offset, exc.message))

    def stated_length(self, node: Scalar, d: Vector) -> sympy.Expr | None:
        """A length the author states, checked: its square must be d·d."""
        squared = squared_length(d)
        length = self.expr(node)
        if length is not None and not vanishes(length**2 - squared):
            self.errors.append(
                node.error(
                    f"length {node.text} is not the distance between the ends "
                    f"(its square should be {sympy.sstr(sympy.factor(squared))})"
                )
            )
            return None
        return length

    def state(self, key_name: str) -> dict[sympy.Symbol, sympy.Expr]:
        """``instant:`` or ``initial:`` — values of coordinates and rates."""
        state: dict[sympy.Symbol, sympy.Expr] = {}
        constants = Namespace(given=self.ns.given, time=False)
        rates = Namespace(coordinates=self.ns.coordinates, time=False)
        for key, value in getattr(self.scene, key_name):
            try:
                symbol = parse_expression(key.text, rates)
            except ExpressionError as exc:
                self.errors.append(locate(key, exc.offset, exc.message))
                continue
            if not symbol.is_Symbol or str(symbol).endswith("''"):
                self.errors.append(
                    key.error(f"{key_name}: keys are coordinates or their rates (x, x')")
                )
                continue
            v = self.expr(value, constants)
            if v is not None:
                state[symbol] = v
        return state

    def frame(self, frame: Frame, parent: str) -> tuple[sympy.Matrix, list] | None:
        """The rotation matrix and chain of one frame, or None if a part did not parse."""
        matrix = self.frames[parent]
        chain = []
        direction = None
        if frame.axis is not None:
            parsed = [self.expr(c) for c in frame.axis]
            parts = tuple(p for p in parsed if p is not None)
            if len(parts) != len(parsed):
                return None
            if any(p.free_symbols for p in parts) or all(p == 0 for p in parts):
                self.errors.append(frame.name.error("axis: must be a constant, non-zero direction"))
                return None
            direction = parts
        for axis, node in frame.rotations:
            angle = self.expr(node, self.positions)
            if angle is None:
                return None
            chain.append((direction or axis.text, angle))
            matrix = matrix * rotation(direction or axis.text, angle, self.scene.dimension)
        return matrix, chain

    def planar_body(self, name: str, b: Body) -> BodyModel | None:
        """A planar body: scalar I_C about its centre and its angle (a particle: neither)."""
        mass = self.expr(b.mass, self.positions)
        if mass is None:
            return None
        inertia = self.expr(b.inertia, self.positions) if isinstance(b.inertia, Scalar) else None
        angle = self.expr(b.angle, self.positions) if b.angle is not None else None
        if (b.inertia is not None and inertia is None) or (b.angle is not None and angle is None):
            return None
        return BodyModel(name, mass, b.center.text, inertia, angle, b.name)

    def spatial_body(self, name: str, b: Body) -> BodyModel | None:
        """A 3D body: its frame and I_C in that frame's components (a particle: neither)."""
        mass = self.expr(b.mass, self.positions)
        if mass is None:
            return None
        if b.inertia is None:
            return BodyModel(name, mass, b.center.text, None, None, b.name)
        frame = b.frame
        assert frame is not None  # the scene gives a body with inertia: its frame:
        r = self.frames.get(frame.text)
        tensor = self.inertia_tensor(b, mass, r)
        if r is None or tensor is None:
            return None
        return BodyModel(
            name, mass, b.center.text, None, None, b.name, r, frame.text, inertia_tensor=tensor
        )

    def inertia_tensor(
        self, b: Body, mass: sympy.Expr, r: sympy.Matrix | None
    ) -> sympy.Matrix | None:
        """I_C in body components: a full matrix or principal moments, moved from ``about:``
        to the centre by the parallel-axis theorem."""
        inertia = b.inertia
        assert isinstance(inertia, list)  # 3D: principal moments, or the rows of a 3×3
        rows = [row for row in inertia if isinstance(row, list)]
        moments = [c for c in inertia if isinstance(c, Scalar)]
        entries = [[self.expr(c, self.positions) for c in row] for row in rows] if rows else None
        principal = None if rows else [self.expr(c, self.positions) for c in moments]
        if r is None or (entries and any(e is None for row in entries for e in row)):
            return None
        if principal is not None and any(e is None for e in principal):
            return None
        tensor = sympy.Matrix(entries) if principal is None else sympy.diag(*principal)
        if b.about is None or b.about.text == b.center.text:
            return tensor
        if b.center.text not in self.points or b.about.text not in self.points:
            return None  # a point that did not parse: its error is reported already
        offset = sympy.Matrix(self.points[b.center.text]) - sympy.Matrix(self.points[b.about.text])
        d = (r.T * offset).applyfunc(constant_form)  # the centre from the pivot, in the body
        return tensor - mass * ((d.T * d)[0] * sympy.eye(3) - d * d.T)  # parallel axis

    def distributed(self, name: str, spec: DistributedSpec) -> tuple[Vector | None, str | None]:
        """A distributed load's resultant and the point it acts at (its centroid, a point
        named ``resultant of NAME``: no declared name has a space)."""
        taken = self.ns.given | self.ns.coordinates | self.ns.unknowns
        if ALONG in taken:
            message = f"{ALONG!r} is the distance along a distributed load: rename your {ALONG!r}"
            self.errors.append(spec.node.error(message))
            return None, None
        q = self.vector(spec, dataclasses.replace(self.positions, given=self.ns.given | {ALONG}))
        start, end = self.points.get(spec.start.text), self.points.get(spec.end.text)
        if q is None or start is None or end is None:
            return None, None
        try:
            total, centroid = resultant(q, given_symbol(ALONG), start, end)
        except NotALoad as exc:
            self.errors.append(spec.node.error(str(exc)))
            return None, None
        point = f"resultant of {name}"
        self.points[point] = centroid
        return total, point

    def equilibrium(self) -> dict[str, sympy.Expr] | None:
        """``linearize:``: each coordinate's equilibrium value (0 where not stated)."""
        stated = self.scene.linearize
        if stated is None:
            return None
        values = {q: sympy.Integer(0) for q in self.scene.coordinates}
        for q, node in stated.items():
            value = self.expr(node, dataclasses.replace(self.positions, coordinates=set()))
            if value is not None:
                values[q] = value
        return values

    def answer_quantity(self, node: Scalar) -> Parsed:
        """An answer's quantity: an expression, in a ``linearize:`` problem one of the
        oscillation's quantities (``omega_n``, ``period``, ``zeta``, ``omega_1`` ...), or
        one of Lagrange's (``T``, ``V``, ``Q_theta``) where the scene does not declare it."""
        name = normalize_name(node.text)  # ω_n is omega_n, Q_θ is Q_theta (Parsed.name)
        if self.scene.linearize is not None and is_oscillation_quantity(name, self.ns):
            return Parsed(node, oscillation_symbol(name))
        from .lagrange import is_lagrange_quantity, lagrange_symbol  # it builds on the model

        if self.scene.coordinates and is_lagrange_quantity(name, self.ns):
            return Parsed(node, lagrange_symbol(name))
        return self.expression_item(node)

    def tension(self, spring: Spring, length: sympy.Expr) -> sympy.Expr | None:
        """k·(ℓ − ℓ0) + c·ℓ' of a spring of length ℓ, or None if a part did not parse."""
        tension = sympy.Integer(0)
        if spring.stiffness is not None:
            k = self.expr(spring.stiffness)
            rest = self.expr(spring.natural_length) if spring.natural_length else 0
            if k is None or rest is None:
                return None
            tension += k * (length - rest)
        if spring.damping is not None:
            c = self.expr(spring.damping)
            if c is None:
                return None
            tension += c * time_derivative(length, list(self.scene.coordinates))
        return tension

    def spring_length(self, spring: Spring, d: Vector) -> sympy.Expr | None:
        """The stated ``length:`` (checked against the ends) or √(d·d)."""
        if spring.length is None:
            return sympy.sqrt(squared_length(d))
        return self.stated_length(spring.length, d)

    def constraint(self, node: Scalar) -> sympy.Expr | None:
        """One constraint's residual, or None (its error kept)."""
        parsed = self.equation(node)
        if parsed.error:
            self.errors.append(parsed.error)
            return None
        residual = parsed.lhs - parsed.rhs  # type: ignore[operator]
        coordinates = self.scene.coordinates
        if any(coordinate_symbol(q, 2) in residual.free_symbols for q in coordinates):
            self.errors.append(
                node.error("constraints are written at position or velocity level, not with x''")
            )
            return None
        if not any(
            coordinate_symbol(q, k) in residual.free_symbols for q in coordinates for k in (0, 1)
        ):
            self.errors.append(node.error("a constraint must relate coordinates (x, x')"))
            return None
        return residual


def impact_of(reader: _SceneReader) -> tuple[dict[str, Motion] | None, list[RestitutionModel]]:
    """``impact:``'s motions and restitutions (none without one: then its module, the
    impulse model, is not even loaded)."""
    if reader.scene.impact is None:
        return None, []
    from .impulse import impact_motions, restitutions

    return impact_motions(reader), restitutions(reader)


def constant_form(expr: sympy.Expr) -> sympy.Expr:
    """``expr`` as the constant it is, where it is one: its value with the coordinates (the
    symbols that are not given, positive quantities) at zero, if that equals ``expr``
    identically (the field's test); else ``expr`` trig-simplified.

    >>> theta, l = sympy.Symbol("theta", real=True), sympy.Symbol("l", positive=True)
    >>> constant_form(l * sympy.sin(theta) ** 2 + l * sympy.cos(theta) ** 2)
    l
    """
    symbols = [s for s in expr.free_symbols if not s.is_positive]  # coordinates: real only
    candidate = expr.xreplace({s: 0 for s in symbols})
    if not candidate.has(sympy.nan, sympy.zoo) and identically_zero(expr - candidate):
        return candidate
    return sympy.trigsimp(expr)


class _ModelBuilder(_SceneReader):
    """Builds the :class:`Model` of a scene in named phases, each filling its part.

    :meth:`build` runs them in order (frames before the points given in them,
    points before bodies and forces) and raises all scene errors together.
    """

    def __init__(self, scene: Scene, partial: bool = False):
        super().__init__(scene)
        self.partial = partial  # leave out a force or couple with errors (build_model)
        self.bodies: dict[str, BodyModel] = {}
        self.forces: list[ForceModel] = []
        self.couples: list[CoupleModel] = []
        self.constraints: list[tuple[Scalar, sympy.Expr]] = []
        self.instant: dict[sympy.Symbol, sympy.Expr] = {}
        self.initial: dict[sympy.Symbol, sympy.Expr] = {}
        self.linearize: dict[str, sympy.Expr] | None = None
        self.impact: dict[str, Motion] | None = None
        self.restitution: list[RestitutionModel] = []
        self.gravity: Vector | None = None
        self.tolerance: sympy.Rational = sympy.Rational(1, 1000)
        self.speeds: dict[sympy.Symbol, sympy.Expr] = {}
        self.string_lengths: dict[tuple[str, int], sympy.Expr] = {}
        self.contact_normals: dict[str, Vector] = {}

    def build(self) -> Model:
        """Every phase in order, then the model (or :class:`InputInvalid`)."""
        self._check_names()
        self._initialize_given_values()
        self._initialize_frames()
        self._initialize_points()
        self._initialize_bodies()
        self._initialize_forces()
        self._initialize_couples()
        self._initialize_constraints()
        self._initialize_states()
        self._initialize_tolerance()
        self._check_centres()
        self._initialize_speeds()
        self._initialize_string_lengths()
        self._initialize_contact_normals()
        self._raise_errors()
        return self._model()

    def _check_names(self) -> None:
        """No given, coordinate or unknown may be a function name, pi or time t."""
        scene = self.scene
        for name in [*scene.given, *scene.coordinates, *(u.text for u in scene.unknowns)]:
            if name in RESERVED or name == "t":
                node = (
                    scene.given[name].name
                    if name in scene.given
                    else scene.coordinates[name].name
                    if name in scene.coordinates
                    else next(u for u in scene.unknowns if u.text == name)
                )
                self.errors.append(node.error(f"{name!r} is reserved (a function, pi or time t)"))

    def _initialize_given_values(self) -> None:
        """The stated values of given symbols (constants only)."""
        constants_only = Namespace(given=self.ns.given, time=False)
        for name, g in self.scene.given.items():
            if g.value is not None:
                value = self.expr(g.value, constants_only)
                if value is not None:
                    self.given_values[given_symbol(name)] = value

    def _initialize_frames(self) -> None:
        """Each frame's unit vectors in N and its chain of rotations from its parent."""
        for name, frame in self.scene.frames.items():
            parent = frame.parent.text if frame.parent is not None else INERTIAL
            if parent not in self.frames:
                continue
            built = self.frame(frame, parent)
            if built is not None:
                self.frames[name], chain = built
                self.frame_chain[name] = (parent, chain)

    def _initialize_points(self) -> None:
        """Point positions in N (positions only: no rates)."""
        for name, spec in self.scene.points.items():
            vec = self.vector(spec, self.positions)
            if vec is not None:
                self.points[name] = vec

    def _initialize_bodies(self) -> None:
        """Mass, centre and inertia of every body that parsed."""
        for name, b in self.scene.bodies.items():
            body = (
                self.planar_body(name, b)
                if self.scene.dimension == 2
                else self.spatial_body(name, b)
            )
            if body is not None:
                self.bodies[name] = with_look(body, b, set(self.ns.given))

    def _initialize_forces(self) -> None:
        """Applied forces (with their reactions), then springs and dampers, then weights."""
        self.forces += self._applied_forces()
        self.forces += self._spring_forces()
        self.forces += self._member_forces()
        self.forces += self._weights()

    def _applied_forces(self) -> list[ForceModel]:
        """The declared forces; one ``between:`` bodies also acts, opposite, on the other."""
        out: list[ForceModel] = []
        for f in each_part(self.scene.forces, out, self.errors, self.dropped):
            body = self.scene.bodies.get(f.body.text)
            centre = body.center.text if body is not None else None
            at = f.at.text if f.at is not None else centre
            spread = None
            if isinstance(f.vector, DistributedSpec):
                vec, at = self.distributed(f.name.text, f.vector)
                spread = (f.vector.start.text, f.vector.end.text)
            else:
                vec = self.vector(f.vector)
            if vec is None or body is None or at is None:
                continue
            out.append(ForceModel(f.name.text, f.body.text, at, vec, f.name, spread=spread))
            if f.reaction_on is not None:  # Newton's third law: equal and opposite
                name = f"{f.name.text} (on {f.reaction_on.text})"
                out.append(
                    ForceModel(name, f.reaction_on.text, at, negated(vec), f.name, "reaction")
                )
        return out

    def _spring_forces(self) -> list[ForceModel]:
        """Each spring/damper pulls its ends together by k·(ℓ − ℓ0) + c·ℓ' along the spring."""
        out: list[ForceModel] = []
        for spring in self.scene.springs:
            ends = [*spring.at, *([spring.anchor] if spring.anchor is not None else [])]
            p, q = (self.points.get(e.text) for e in ends)
            if p is None or q is None:
                continue
            d = sub(q, p)
            length = self.spring_length(spring, d)
            tension = None if length is None else self.tension(spring, length)
            if tension is None:
                continue
            pull = tuple(tension * di / length for di in d)
            name, source = f"spring {spring.name.text}", spring.name
            at, bodies = spring.at, spring.bodies
            out.append(ForceModel(name, bodies[0].text, at[0].text, pull, source, "spring"))
            if len(bodies) == 2:
                other = f"{name} (other end)"
                far = negated(pull)
                out.append(ForceModel(other, bodies[1].text, at[1].text, far, source, "spring"))
        return out

    def _member_forces(self) -> list[ForceModel]:
        """Each two-force member pulls its two pins towards each other by its tension."""
        out: list[ForceModel] = []
        for member in self.scene.members:
            bodies = [self.scene.bodies.get(b.text) for b in member.bodies]
            if bodies[0] is None or bodies[1] is None:
                continue
            ends = member.at or [bodies[0].center, bodies[1].center]
            p, q = (self.points.get(e.text) for e in ends)
            tension = self.expr(member.force)
            if p is None or q is None or tension is None:
                continue
            d = sub(q, p)
            pull = tuple(tension * di / sympy.sqrt(squared_length(d)) for di in d)
            name, source = f"member {member.name.text}", member.name
            first, second = (b.text for b in member.bodies)
            out.append(ForceModel(name, first, ends[0].text, pull, source, "member"))
            far = f"{name} (at {second})"
            out.append(ForceModel(far, second, ends[1].text, negated(pull), source, "member"))
        return out

    def _weights(self) -> list[ForceModel]:
        """m·g at the centre of every body, if the scene has gravity (over an impact none:
        a weight gives no impulse in an instant)."""
        if self.scene.gravity is None:
            return []
        for gravity in each_part([self.scene.gravity], [], self.errors, self.dropped):
            self.gravity = self.vector(gravity)  # gravity: [0, -gg] leaves out the weights
        g = self.gravity
        if g is None or self.scene.impact is not None:
            return []
        return [
            ForceModel(f"weight of {name}", name, b.center, scaled(b.mass, g), b.source, "weight")
            for name, b in self.bodies.items()
            if b.mass != 0  # a massless body (a link, a pulley, a beam in statics) has none
        ]

    def _initialize_couples(self) -> None:
        """Couples: a scalar moment in a planar scene, a vector in 3D."""
        for c in each_part(self.scene.couples, self.couples, self.errors, self.dropped):
            moment = (  # planar: a scalar; 3D: a vector
                self.vector(c.moment) if isinstance(c.moment, VectorSpec) else self.expr(c.moment)
            )
            if moment is not None:
                self.couples.append(CoupleModel(c.name.text, c.body.text, moment, c.name))

    def _initialize_constraints(self) -> None:
        """The student's constraints as residuals, at position or velocity level."""
        for node in self.scene.constraints:
            residual = self.constraint(node)
            if residual is not None:
                self.constraints.append((node, residual))

    def _initialize_states(self) -> None:
        """The ``instant:`` to evaluate at, the ``initial:`` state of first integrals and
        the equilibrium to linearize about."""
        self.instant, self.initial = self.state("instant"), self.state("initial")
        self.linearize = self.equilibrium()
        self.impact, self.restitution = impact_of(self)

    def _initialize_tolerance(self) -> None:
        """The relative tolerance of decimal answers (default 1e-3)."""
        node = self.scene.tolerance
        if node is None:
            return
        tol = self.expr(node, Namespace(time=False))
        if tol is not None and not (tol.is_Rational and tol > 0):
            self.errors.append(node.error("tolerance must be a positive number"))
        elif tol is not None:
            self.tolerance = tol

    def _check_centres(self) -> None:
        """Every body's centre is C or a known point."""
        for name, b in self.bodies.items():
            if b.center != CENTER and b.center not in self.points:
                self.errors.append(b.source.error(f"centre of {name!r} is not a known point"))

    def _initialize_speeds(self) -> None:
        """Generalized speeds (``w1: psi'*sin(theta) + ...``) and their rates, in coordinates."""
        rates = Namespace(given=self.ns.given, coordinates=set(self.scene.coordinates))
        coordinates = list(self.scene.coordinates)
        for name, node in self.scene.speeds.items():
            value = self.expr(node, rates)
            if value is None:
                continue
            if any(coordinate_symbol(q, 2) in value.free_symbols for q in coordinates):
                self.errors.append(node.error("a speed is written with rates (x'), not x''"))
                continue
            self.speeds[coordinate_symbol(name)] = value
            self.speeds[coordinate_symbol(name, 1)] = time_derivative(value, coordinates)

    def _initialize_string_lengths(self) -> None:
        """The stated strand lengths of strings, each checked against its two end points."""
        for c in self.scene.contacts:
            if c.lengths is None or c.over is None or c.other_at is None:
                continue  # not a string, or one with no stated lengths
            for i, node in enumerate(c.lengths):
                at = (c.at, c.other_at)[i]
                p, q = self.points.get(at.text), self.points.get(c.over[i].text)
                if p is None or q is None:
                    continue
                length = self.stated_length(node, sub(p, q))
                if length is not None:
                    self.string_lengths[(c.name.text, i)] = length

    def _initialize_contact_normals(self) -> None:
        """The normals of slider contacts, in N."""
        for c in self.scene.contacts:
            if c.normal is not None and (v := self.vector(c.normal)) is not None:
                self.contact_normals[c.name.text] = v

    def _raise_errors(self) -> None:
        """All scene errors together, in source order (those of the parts left out too,
        unless the model is ``partial``: then it is built without them)."""
        if self.errors or (self.dropped and not self.partial):
            raise InputInvalid(in_source_order(self.errors + self.dropped))

    def _model(self) -> Model:
        """The model, with the student's equations and answers parsed one by one."""
        scene = self.scene
        return Model(
            scene=scene,
            namespace=self.ns,
            coordinates=list(scene.coordinates),
            given={n: given_symbol(n) for n in scene.given},
            given_values=self.given_values,
            unknowns=[unknown_symbol(u.text) for u in scene.unknowns],
            points=self.points,
            bodies=self.bodies,
            forces=self.forces,
            couples=self.couples,
            constraints=self.constraints,
            moment_points=dict(scene.moments),
            equations=[self.equation(e) for e in scene.equations],
            answers=[(self.answer_quantity(q), self.expression_item(v)) for q, v in scene.answers],
            instant=self.instant,
            initial=self.initial,
            tolerance=self.tolerance,
            dimension=scene.dimension,
            frames=self.frames,
            frame_chain=self.frame_chain,
            speeds=self.speeds,
            string_lengths=self.string_lengths,
            contact_normals=self.contact_normals,
            dropped=in_source_order(self.dropped),
            linearize=self.linearize,
            impact=self.impact,
            restitution=self.restitution,
            gravity=self.gravity,
        )


def build_model(scene: Scene, partial: bool = False) -> Model:
    """Parse every expression of a scene; raise :class:`InputInvalid` on scene errors (with
    ``partial``, a force or couple with errors is left out: ``model.dropped``)."""
    return _ModelBuilder(scene, partial).build()
