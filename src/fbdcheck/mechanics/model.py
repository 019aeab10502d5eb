"""The scene in sympy: every expression parsed, every name resolved.

Errors in the scene itself (points, bodies, forces, constraints ...) make the
file uncheckable and are raised together. Errors in the student's equations
and answers are kept per item, so the rest can still be checked.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from ..expressions import (
    RESERVED,
    ExpressionError,
    Namespace,
    coordinate_symbol,
    has_decimal,
    parse_equation,
    parse_expression,
)
from ..load import InputInvalid, Scalar, SourceError
from ..scene import CENTER, Scene
from .kinematics import time_derivative

Vector = tuple[sympy.Expr, sympy.Expr]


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

    @property
    def is_particle(self) -> bool:
        return self.inertia is None


@dataclass
class ForceModel:
    name: str
    body: str
    at: str
    vector: Vector
    source: Scalar
    kind: str = "applied"  # "applied", "reaction" (of a between:), "spring", "weight"


@dataclass
class CoupleModel:
    name: str
    body: str
    moment: sympy.Expr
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

    @property
    def time(self) -> sympy.Symbol:
        return sympy.Symbol("t", real=True)


class _ModelBuilder:
    def __init__(self, scene: Scene):
        self.scene = scene
        self.errors: list[SourceError] = []
        self.ns = Namespace(
            given=set(scene.given),
            coordinates=set(scene.coordinates),
            unknowns={u.text for u in scene.unknowns},
        )

    def expr(self, node: Scalar, ns: Namespace | None = None) -> sympy.Expr | None:
        try:
            return parse_expression(node.text, ns or self.ns)
        except ExpressionError as exc:
            self.errors.append(locate(node, exc.offset, exc.message))
            return None

    def vector(self, nodes: list[Scalar]) -> Vector | None:
        parts = [self.expr(n) for n in nodes]
        if any(p is None for p in parts):
            return None
        return (parts[0], parts[1])  # type: ignore[return-value]

    def equation(self, node: Scalar, ns: Namespace | None = None) -> Parsed:
        try:
            lhs, rhs = parse_equation(node.text, ns or self.ns)
            return Parsed(node, lhs, rhs, decimal=has_decimal(node.text))
        except ExpressionError as exc:
            return Parsed(node, error=locate(node, exc.offset, exc.message))

    def expression_item(self, node: Scalar) -> Parsed:
        try:
            value = parse_expression(node.text, self.ns)
            return Parsed(node, value, decimal=has_decimal(node.text))
        except ExpressionError as exc:
            return Parsed(node, error=locate(node, exc.offset, exc.message))

    def build(self) -> Model:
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
        constants_only = Namespace(given=self.ns.given, time=False)
        given_values: dict[sympy.Symbol, sympy.Expr] = {}
        for name, g in scene.given.items():
            if g.value is not None:
                value = self.expr(g.value, constants_only)
                if value is not None:
                    given_values[sympy.Symbol(name, positive=True)] = value
        points: dict[str, Vector] = {}
        for name, comps in scene.points.items():
            vec = self.vector(comps)
            if vec is not None:
                points[name] = vec
        bodies: dict[str, BodyModel] = {}
        for name, b in scene.bodies.items():
            mass = self.expr(b.mass)
            inertia = self.expr(b.inertia) if b.inertia is not None else None
            angle = self.expr(b.angle) if b.angle is not None else None
            if (
                mass is not None
                and (b.inertia is None or inertia is not None)
                and (b.angle is None or angle is not None)
            ):
                bodies[name] = BodyModel(name, mass, b.center.text, inertia, angle, b.name)
        forces: list[ForceModel] = []
        for f in scene.forces:
            vec = self.vector(f.vector)
            body = scene.bodies.get(f.body.text)
            if vec is not None and body is not None:
                at = f.at.text if f.at is not None else body.center.text
                forces.append(ForceModel(f.name.text, f.body.text, at, vec, f.name))
                if f.reaction_on is not None:  # Newton's third law: equal and opposite
                    opposite = (-vec[0], -vec[1])
                    forces.append(
                        ForceModel(
                            f"{f.name.text} (on {f.reaction_on.text})",
                            f.reaction_on.text,
                            at,
                            opposite,
                            f.name,
                            "reaction",
                        )
                    )
        forces += self.spring_forces()
        if scene.gravity is not None:
            g = self.vector(scene.gravity)
            if g is not None:
                for name, b in bodies.items():
                    weight = (b.mass * g[0], b.mass * g[1])
                    forces.append(
                        ForceModel(f"weight of {name}", name, b.center, weight, b.source, "weight")
                    )
        couples = []
        for c in scene.couples:
            moment = self.expr(c.moment)
            if moment is not None:
                couples.append(CoupleModel(c.name.text, c.body.text, moment, c.name))
        constraints = []
        for node in scene.constraints:
            parsed = self.equation(node)
            if parsed.error:
                self.errors.append(parsed.error)
                continue
            residual = parsed.lhs - parsed.rhs  # type: ignore[operator]
            if any(coordinate_symbol(q, 2) in residual.free_symbols for q in scene.coordinates):
                self.errors.append(
                    node.error(
                        "constraints are written at position or velocity level, not with x''"
                    )
                )
                continue
            if not any(
                coordinate_symbol(q, k) in residual.free_symbols
                for q in scene.coordinates
                for k in (0, 1)
            ):
                self.errors.append(node.error("a constraint must relate coordinates (x, x')"))
                continue
            constraints.append((node, residual))
        instant, initial = self.state("instant"), self.state("initial")
        tolerance = sympy.Rational(1, 1000)
        if scene.tolerance is not None:
            tol = self.expr(scene.tolerance, Namespace(time=False))
            if tol is not None and not (tol.is_Rational and tol > 0):
                self.errors.append(scene.tolerance.error("tolerance must be a positive number"))
            elif tol is not None:
                tolerance = tol
        for name, b in bodies.items():
            if b.center != CENTER and b.center not in points:
                self.errors.append(b.source.error(f"centre of {name!r} is not a known point"))
        if self.errors:
            raise InputInvalid(sorted(set(self.errors), key=lambda e: (e.line, e.column)))
        return Model(
            scene=scene,
            namespace=self.ns,
            coordinates=list(scene.coordinates),
            given={n: sympy.Symbol(n, positive=True) for n in scene.given},
            given_values=given_values,
            unknowns=[sympy.Symbol(u.text, real=True) for u in scene.unknowns],
            points=points,
            bodies=bodies,
            forces=forces,
            couples=couples,
            constraints=constraints,
            moment_points=dict(scene.moments),
            equations=[self.equation(e) for e in scene.equations],
            answers=[(self.expression_item(q), self.expression_item(v)) for q, v in scene.answers],
            instant=instant,
            initial=initial,
            tolerance=tolerance,
        )

    def spring_forces(self) -> list[ForceModel]:
        """Each spring/damper pulls its ends together by k·(ℓ − ℓ0) + c·ℓ' along the spring."""
        out: list[ForceModel] = []
        coordinates = list(self.scene.coordinates)
        for spring in self.scene.springs:
            ends = [*spring.at, *([spring.anchor] if spring.anchor is not None else [])]
            p, q = (self.vector(self.scene.points[e.text]) for e in ends)
            if p is None or q is None:
                continue
            d = (q[0] - p[0], q[1] - p[1])
            length = self.spring_length(spring, d)
            if length is None:
                continue
            tension = sympy.Integer(0)
            if spring.stiffness is not None:
                k = self.expr(spring.stiffness)
                rest = self.expr(spring.natural_length) if spring.natural_length else 0
                if k is None or rest is None:
                    continue
                tension += k * (length - rest)
            if spring.damping is not None:
                c = self.expr(spring.damping)
                if c is None:
                    continue
                tension += c * time_derivative(length, coordinates)
            pull = (tension * d[0] / length, tension * d[1] / length)
            first = ForceModel(
                f"spring {spring.name.text}",
                spring.bodies[0].text,
                spring.at[0].text,
                pull,
                spring.name,
                "spring",
            )
            out.append(first)
            if len(spring.bodies) == 2:
                out.append(
                    ForceModel(
                        f"spring {spring.name.text} (other end)",
                        spring.bodies[1].text,
                        spring.at[1].text,
                        (-pull[0], -pull[1]),
                        spring.name,
                        "spring",
                    )
                )
        return out

    def spring_length(self, spring, d: Vector) -> sympy.Expr | None:  # noqa: ANN001
        """The stated ``length:`` (checked against the ends) or √(d·d)."""
        squared = d[0] ** 2 + d[1] ** 2
        if spring.length is None:
            return sympy.sqrt(squared)
        length = self.expr(spring.length)
        if length is not None and sympy.trigsimp(sympy.expand(length**2 - squared)) != 0:
            self.errors.append(
                spring.length.error(
                    f"length: {spring.length.text} is not the distance between the spring's ends "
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


def build_model(scene: Scene) -> Model:
    """Parse every expression of a scene; raise :class:`InputInvalid` on scene errors."""
    return _ModelBuilder(scene).build()
