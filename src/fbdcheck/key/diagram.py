"""A student's free-body diagram compared with the instructor's key (``--key``).

Bodies are matched by name (or, one body each, to each other; or by the same mass
and centre); forces by the
body they act on and the position of their point of application, both
compared exactly on the key's motion. A known force must have the key's
vector (its negative is ``wrong_direction``); unknown reactions at one point
are compared as a whole — the student's unknowns solved for in terms of the
key's — so their names and senses are free (``N`` ↔ ``N_A``, ``F`` ↔ ``−F``)
and one student force may stand for two of the key's (``[Fx, Fy]`` at a pin).
The solution is the renaming used to judge the student's equations against
the key's physics.
"""

from __future__ import annotations

import dataclasses
import itertools
from dataclasses import dataclass, field

import sympy

from ..expressions import as_expr, coordinate_symbol
from ..feedback import Diagnosis, show
from ..feedback.kinds import REGISTRY, finding
from ..mechanics.model import CoupleModel, ForceModel, Model
from ..mechanics.trig import pythagorean
from ..mechanics.vectors import Vector
from ..results import DiagramMark
from ..verdicts import Judge

DIAGRAM_KINDS = tuple(k.name for k in REGISTRY.values() if k.diagram)
"""The diagnosis kinds a diagram comparison finds (registered in feedback.wording)."""


@dataclass
class Comparison:
    """What differs between the diagrams, and the student's unknowns in the key's terms."""

    findings: list[Diagnosis] = field(default_factory=list)
    renaming: dict[sympy.Symbol, sympy.Expr] = field(default_factory=dict)
    bodies: dict[str, str] = field(default_factory=dict)  # student body -> key body
    marks: list[DiagramMark] = field(default_factory=list)  # the findings about forces, to draw


def moment_text(moment: sympy.Expr | Vector) -> str:
    """A vector as ``[Fx, Fy]``; a couple's moment: a scalar in a plane, ``[Mx, My, Mz]`` in 3D."""
    if isinstance(moment, tuple):
        return f"[{', '.join(show(c) for c in moment)}]"
    return show(moment)


def unknowns_in(expr: sympy.Expr | Vector, model: Model) -> set[sympy.Symbol]:
    parts = expr if isinstance(expr, tuple) else (expr,)
    return set().union(*(as_expr(p).free_symbols for p in parts)) & set(model.unknowns)


@dataclass
class Renamings:
    """The student's unknowns in the key's terms (``renaming``), and the key's forces that
    fixed each, on which body."""

    renaming: dict[sympy.Symbol, sympy.Expr]
    named_by: dict[sympy.Symbol, tuple[str, list[ForceModel]]] = field(default_factory=dict)
    clashed: dict[sympy.Symbol, list[sympy.Expr]] = field(default_factory=dict)  # the values
    # two bodies gave one unknown

    def add(self, renaming: dict, body: str, group: list[ForceModel], same) -> tuple | None:
        """Keep what matching ``group`` (the key's forces on ``body``) gave. One unknown is
        one force: if another body's forces gave it another value — ``[Px, Py]`` on the rod
        and ``[Px, Py]`` again on the cart, where the key has ``[-Px, -Py]`` — the student
        broke Newton's third law. The key's own force then gives the renaming the equations
        are judged by, and its reaction (the ``(on cart)`` one) is the force drawn wrong:
        returned as ``(message, subject)``."""
        clash = [
            u for u, v in renaming.items() if u in self.renaming and not same(self.renaming[u], v)
        ]
        wrong_body, wrong, clashing = body, group, sorted(str(u) for u in clash)
        for u in clash:
            self.clashed.setdefault(u, [self.renaming[u]]).append(renaming[u])
        if clash and group:
            earlier_body, earlier = self.named_by[clash[0]]
            if _reactions(earlier) and not _reactions(group):  # this group is the key's own
                wrong_body, wrong, clash = earlier_body, earlier, []
        self.renaming.update({u: v for u, v in renaming.items() if u not in clash})
        self.named_by.update({u: (body, group) for u in renaming if u not in clash})
        if wrong is group and not clash or not group:
            return None
        wrong = _reactions(wrong) or wrong  # the pin's reaction, not the track beside it
        return (
            f"{', '.join(f.name for f in wrong)} on {wrong_body}: your diagram gives it "
            f"{', '.join(clashing)} "
            "with the same sense as on the other body, but the forces two bodies exert on "
            "each other are equal and opposite (Newton's third law)",
            ", ".join(f.name for f in wrong),
        )


def parts(m: CoupleModel) -> tuple:
    """A couple's moment as a tuple (one component in a plane)."""
    return m.moment if isinstance(m.moment, tuple) else (m.moment,)


def solve_sums(
    mine: list, theirs: list, width: int, student: Model, key: Model, same
) -> dict | None:
    """The student's unknowns (of ``student``) in terms of the key's making the sums of
    ``mine`` and ``theirs`` equal identically on the key's motion (``same``), if unique."""
    zero = tuple(sympy.Integer(0) for _ in range(width))
    total_mine = tuple(sum(c, sympy.Integer(0)) for c in zip(zero, *mine, strict=True))
    total_theirs = tuple(sum(c, sympy.Integer(0)) for c in zip(zero, *theirs, strict=True))
    # the key's unknowns become placeholders, so a shared name (F and F) cannot clash
    placeholders = {u: sympy.Dummy(str(u)) for u in unknowns_in(total_theirs, key)}
    total_theirs = tuple(as_expr(c).xreplace(placeholders) for c in total_theirs)
    variables = sorted(unknowns_in(total_mine, student), key=str)
    equations = [sympy.expand(a - b) for a, b in zip(total_mine, total_theirs, strict=True)]
    if not variables:
        return None
    try:
        solution = sympy.linsolve(equations, variables)
    except Exception:
        return None
    if not isinstance(solution, sympy.FiniteSet) or len(solution) != 1:
        return None
    values = next(iter(solution))
    if any(v.free_symbols & set(variables) for v in values):
        return None  # under-determined: an extra unknown the key's forces do not fix
    back = {d: u for u, d in placeholders.items()}
    renaming = {
        var: sympy.factor_terms(v).xreplace(back) for var, v in zip(variables, values, strict=True)
    }
    # check: the sums must agree identically on the motion, not just generically solve
    for a, b in zip(total_mine, total_theirs, strict=True):
        if not same(as_expr(a).xreplace(renaming), as_expr(b).xreplace(back)):
            return None
    return renaming


def agrees(renaming: dict, more: dict | None, same) -> bool:
    """Whether ``more`` solves a pair and agrees with ``renaming`` where both speak."""
    if more is None:
        return False
    return all(same(renaming[u], v) for u, v in more.items() if u in renaming)


def _reactions(forces: list[ForceModel]) -> list[ForceModel]:
    return [f for f in forces if f.kind == "reaction"]


def grouped(forces: list[ForceModel], position, same) -> list[list[ForceModel]]:
    """``forces`` grouped by ``position`` (equal by ``same``), in order."""
    out: list[list[ForceModel]] = []
    for f in forces:
        for group in out:
            if same(position(group[0]), position(f)):
                group.append(f)
                break
        else:
            out.append([f])
    return out


def places(key: Model, student: Model, theirs: ForceModel, mine: ForceModel) -> str:
    """Where the key's force and the student's act: ``P in the key, at C in your diagram``;
    by position where the point has one name and two places (a coordinate measured
    otherwise), not ``C in the key, at C in your diagram``."""
    if theirs.at != mine.at:
        return f"{theirs.at} in the key, at {mine.at} in your diagram"
    key_at = moment_text(tuple(key.points[theirs.at]))
    mine_at = moment_text(tuple(student.points[mine.at]))
    return f"{theirs.at} = {key_at} in the key, at {mine.at} = {mine_at} in your diagram"


def mark_of(
    kind: str, body: str, mine: ForceModel | None, key: ForceModel | None, where: tuple
) -> DiagramMark:
    """A :class:`DiagramMark` of the student's force ``mine`` on ``body`` (or, for one
    missing, the key's force ``key`` and where it acts)."""
    return DiagramMark(
        kind,
        body,
        mine.name if mine is not None else "",
        key.name if key is not None else "",
        tuple(key.vector) if key is not None and mine is None else (),
        where,
        key.at if key is not None else "",
    )


class DiagramComparer:
    def __init__(
        self,
        student: Judge,
        key: Judge,
        fixed: dict | None = None,
        coordinates: dict[sympy.Symbol, sympy.Expr] | None = None,
        turn: Rotation | None = None,
    ):
        self.student, self.key = student, key
        self.s, self.k = student.mech.model, key.mech.model
        if coordinates:  # the student's coordinates named otherwise: read as the key's
            self.s = renamed_model(self.s, coordinates)
        turn = turn or axes_rotation(self.s, key)  # the student's axes along the incline
        if turn is not None:
            self.s = rotated_model(self.s, turn)
        self.out = Comparison(renaming=dict(coordinates or {}))
        self.names = Renamings(self.out.renaming)
        self.body = ""  # the student's body being compared
        self.fixed: dict[sympy.Symbol, sympy.Expr] = fixed or {}  # what a renaming must keep

    def mark(self, kind: str, mine: ForceModel | None, key: ForceModel | None = None) -> None:
        """A difference to draw: the student's force ``mine``, the key's ``key``."""
        where = tuple(self.position(self.k, key)) if key is not None else ()
        self.out.marks.append(mark_of(kind, self.body, mine, key, where))

    def same(self, a: sympy.Expr, b: sympy.Expr) -> bool:
        """Equal on the key's motion (its constraints), exactly."""
        return self.key.is_identity(as_expr(a) - as_expr(b))

    def same_vector(self, a: Vector, b: Vector) -> bool:
        return len(a) == len(b) and all(self.same(x, y) for x, y in zip(a, b, strict=True))

    def position(self, model: Model, f: ForceModel) -> Vector:
        return model.points[f.at]

    def report(self, kind: str, message: str, subject: str = "", body: str = "") -> None:
        """A finding; ``subject`` names the key's force or couple it concerns ("" for extras),
        ``body`` the body it is on (for the hint, where it is known)."""
        facts = {"where": "your diagram", **({"body": body} if body else {})}
        self.out.findings.append(finding(kind, message, subject, **facts))

    def missing(self, f: ForceModel, body: str) -> None:
        """The key's force ``f`` is not in the student's diagram."""
        message = (
            f"{f.name} on {body} at {f.at} is missing from your diagram "
            f"(the key has {moment_text(f.vector)})"
        )
        self.report("missing_force", message, subject=f.name, body=body)
        self.mark("missing", None, f)

    def extra(self, f: ForceModel, body: str) -> None:
        """The student's force ``f`` is not in the key's diagram."""
        self.report(
            "extra_force", f"{f.name} on {body} at {f.at} is not in the key's diagram", body=body
        )
        self.mark("extra", f)

    def compare(self) -> Comparison:
        match_bodies(self)
        for student_body, key_body in self.out.bodies.items():
            self.body = student_body
            self.forces(student_body, key_body)
            self.couples(student_body, key_body)
        return self.out

    def forces(self, student_body: str, key_body: str) -> None:
        mine = [f for f in self.s.forces if f.body == student_body]
        theirs = [f for f in self.k.forces if f.body == key_body]
        known_mine = [f for f in mine if not unknowns_in(f.vector, self.s)]
        known_theirs = [f for f in theirs if not unknowns_in(f.vector, self.k)]
        self.known_forces(known_mine, known_theirs, key_body)
        self.reactions(
            [f for f in mine if f not in known_mine],
            [f for f in theirs if f not in known_theirs],
            key_body,
        )

    def known_forces(self, mine: list[ForceModel], theirs: list[ForceModel], body: str) -> None:
        left = list(mine)
        unplaced = []
        for f in theirs:
            at = self.position(self.k, f)
            here = [g for g in left if self.same_vector(self.position(self.s, g), at)]
            equal = next((g for g in here if self.same_vector(g.vector, f.vector)), None)
            if equal is not None:
                left.remove(equal)
                continue
            reversed_ = next(
                (g for g in here if self.same_vector(g.vector, tuple(-c for c in f.vector))), None
            )
            if reversed_ is not None:
                left.remove(reversed_)
                self.mark("reversed", reversed_, f)
                self.report(
                    "wrong_direction",
                    f"{reversed_.name} on {body} points the wrong way: the key has "
                    f"{moment_text(f.vector)}",
                    subject=f.name,
                )
                continue
            unplaced.append(f)
        for f in unplaced:
            elsewhere = next((g for g in left if self.same_vector(g.vector, f.vector)), None)
            if elsewhere is not None:
                left.remove(elsewhere)
                self.mark("misplaced", elsewhere, f)
                self.report(
                    "wrong_point_of_application",
                    f"{elsewhere.name} on {body} acts at the wrong point: it is applied at "
                    f"{places(self.k, self.s, f, elsewhere)}",
                    subject=f.name,
                )
            elif (drawn := self.drawn_otherwise(f, left)) is not None:
                left.remove(drawn)  # one force with the wrong components: not missing + extra
                self.mark("wrong", drawn, f)
                self.report(
                    "wrong_components",
                    f"{drawn.name} on {body} has the wrong components: the key has "
                    f"{moment_text(f.vector)}, your diagram {moment_text(drawn.vector)}",
                    subject=f.name,
                )
            else:
                self.missing(f, body)
        for g in left:
            self.extra(g, body)

    def drawn_otherwise(self, f: ForceModel, left: list[ForceModel]) -> ForceModel | None:
        """The student's force of ``f``'s kind (a weight for a weight) at its point, if any."""
        at = self.position(self.k, f)
        same_point = (g for g in left if self.same_vector(self.position(self.s, g), at))
        return next((g for g in same_point if g.kind == f.kind), None)

    def groups(self, model: Model, forces: list[ForceModel]) -> list[list[ForceModel]]:
        """Forces grouped by the position of their point of application."""
        return grouped(forces, lambda f: model.points[f.at], self.same_vector)

    def solve(self, mine: list[ForceModel], theirs: list[ForceModel]) -> dict | None:
        """The student's unknowns in terms of the key's making the two sums equal, if unique."""
        return self.solve_sums(
            [tuple(f.vector) for f in mine], [tuple(f.vector) for f in theirs], self.k.dimension
        )

    def solve_sums(self, mine: list, theirs: list, width: int) -> dict | None:
        """The student's unknowns in the key's terms making two sums of vectors equal."""
        return solve_sums(mine, theirs, width, self.s, self.k, self.same)

    def reactions(self, mine: list[ForceModel], theirs: list[ForceModel], body: str) -> None:
        """Forces with unknowns, compared per point of application, as sums.

        What one point lacks and another has in excess is the same force drawn at
        the wrong point when the two solve into each other.
        """
        my_groups = self.groups(self.s, mine)
        missing: list[ForceModel] = []
        for group in self.groups(self.k, theirs):
            at = self.position(self.k, group[0])
            here = next(
                (g for g in my_groups if self.same_vector(self.position(self.s, g[0]), at)), None
            )
            if here is None:
                missing += group
                continue
            my_groups.remove(here)
            missing += self.reaction_group(here, group, body, my_groups)
        extra = [f for g in my_groups for f in g]
        for f in missing:
            moved = next((g for g in extra if self.solve([g], [f]) is not None), None)
            if moved is not None:
                extra.remove(moved)
                self.rename(self.solve([moved], [f]) or {}, body, [f])
                self.mark("misplaced", moved, f)
                self.report(
                    "wrong_point_of_application",
                    f"{moved.name} on {body} acts at the wrong point: at "
                    + places(self.k, self.s, f, moved),
                    subject=f.name,
                )
                continue
            self.missing(f, body)
        for f in extra:
            self.extra(f, body)

    def reaction_group(
        self,
        here: list[ForceModel],
        group: list[ForceModel],
        body: str,
        elsewhere: list[list[ForceModel]],
    ) -> list[ForceModel]:
        """Match the forces at one point; return the key's forces missing there (an excess
        of the student's is put back into ``elsewhere``)."""
        whole = self.solve(here, group)
        if whole is not None and self.fits(whole, here):
            self.rename(whole, body, group)
            return []
        pairs = self.pairwise(here, group)  # collinear forces at one point: match one by one
        if pairs is not None and self.fits(pairs, here):
            self.rename(pairs, body, group)
            return []
        for f in group:  # one of the key's forces left out?
            rest = [g for g in group if g is not f]
            renaming = self.solve(here, rest) if rest else None
            if renaming is not None and self.fits(renaming, here):
                self.rename(renaming, body, rest)
                return [f]
        for f in here:  # or one too many drawn?
            rest = [g for g in here if g is not f]
            renaming = self.solve(rest, group) if rest else None
            if renaming is not None and self.fits(renaming, here):
                self.rename(renaming, body, group)
                elsewhere.append([f])
                return []
        if whole is not None:  # nothing fits what is fixed: as the sums say
            self.rename(whole, body, group)
            return []
        names = ", ".join(f.name for f in here)
        expected = ", ".join(f.name for f in group)
        for f in here:
            self.mark("wrong", f, group[0])
        self.report(
            "different_forces",
            f"the forces on {body} at {here[0].at} ({names}) do not match the key's ({expected}):"
            " they cannot be the same forces with other names or senses",
            subject=", ".join(f.name for f in group),
        )
        return []

    def fits(self, renaming: dict, drawn: list[ForceModel]) -> bool:
        """Whether ``renaming`` keeps the unknowns fixed before comparing (``fixed``): each
        one the student drew at this point (``drawn``) given its fixed value — a renaming
        that leaves one out (its force set aside as extra) does not keep it."""
        here = set().union(*(unknowns_in(f.vector, self.s) for f in drawn))
        if any(u in here and u not in renaming for u in self.fixed):
            return False
        return agrees(self.fixed, renaming, self.same)

    def rename(self, renaming: dict, body: str, group: list[ForceModel]) -> None:
        """Keep what matching ``group`` (the key's on ``body``) gave: :meth:`Renamings.add`."""
        broken = self.names.add(renaming, body, group, self.same)
        if broken is not None:
            self.report("third_law", *broken)

    def pairwise(self, here: list[ForceModel], group: list[ForceModel]) -> dict | None:
        """Each of the key's forces matched to one of the student's, if all pair up with one
        value per unknown (``[0, -N]`` and ``[-mu*N, 0]`` cannot pair with the key's
        ``[0, N]`` and ``[-mu*N, 0]``: N would be -N for one and N for the other)."""
        if len(here) != len(group):
            return None
        left = list(here)
        renaming: dict[sympy.Symbol, sympy.Expr] = {}
        for f in group:
            g = next((g for g in left if agrees(renaming, self.solve([g], [f]), self.same)), None)
            if g is None:
                return None
            left.remove(g)
            renaming.update(self.solve([g], [f]) or {})
        return renaming

    def couples(self, student_body: str, key_body: str) -> None:
        mine = [c for c in self.s.couples if c.body == student_body]
        theirs = [c for c in self.k.couples if c.body == key_body]
        left = list(mine)
        for c in theirs:
            match = self.matching_couple(c, left)
            if match is None:
                self.report(
                    "missing_couple",
                    f"the couple {c.name} on {key_body} is missing from your diagram "
                    f"(the key has {moment_text(c.moment)})",
                    subject=c.name,
                )
                continue
            left.remove(match)
        for c in left:
            self.report(
                "extra_couple", f"the couple {c.name} on {key_body} is not in the key", subject=""
            )

    def matching_couple(self, c: CoupleModel, candidates: list[CoupleModel]) -> CoupleModel | None:
        for d in candidates:
            if not unknowns_in(parts(c), self.k) and self.same_vector(parts(d), parts(c)):
                return d
            if unknowns_in(parts(c), self.k):
                renaming = self.solve_sums([parts(d)], [parts(c)], len(parts(c)))
                if renaming is not None:
                    self.rename(renaming, "", [])
                    return d
        for d in candidates:
            if self.same_vector(parts(d), tuple(-x for x in parts(c))):
                self.report(
                    "wrong_direction",
                    f"the couple {d.name} turns the wrong way: the key has {moment_text(c.moment)}",
                    subject=c.name,
                )
                return d
        return None


def match_bodies(c: DiagramComparer) -> None:
    """Pair the student's bodies with the key's: by name, the one body of each, or the
    same mass and centre (a body renamed); a key's body left without one is missing."""
    key_bodies, student_bodies = list(c.k.bodies), list(c.s.bodies)
    for name in student_bodies:
        if name in c.k.bodies:
            c.out.bodies[name] = name
    if len(key_bodies) == len(student_bodies) == 1 and not c.out.bodies:
        c.out.bodies[student_bodies[0]] = key_bodies[0]
    for name in key_bodies:  # renamed bodies: the same mass and centre
        if name in c.out.bodies.values():
            continue
        kb = c.k.bodies[name]
        for other in student_bodies:
            sb = c.s.bodies[other]
            if (
                other not in c.out.bodies
                and c.same(sb.mass, kb.mass)
                and c.same_vector(c.s.points[sb.center], c.k.points[kb.center])
            ):
                c.out.bodies[other] = name
                break
    for name in key_bodies:
        if name not in c.out.bodies.values():
            c.report(
                "missing_body",
                f"the key has a body {name!r} that your diagram lacks",
                subject=name,
            )


MAX_RENAMED_COORDINATES = 4  # coordinates matched by trying each pairing (4! = 24 at most)


def coordinate_renaming(
    student: Judge, key: Judge
) -> tuple[dict[sympy.Symbol, sympy.Expr], Rotation | None]:
    """The student's coordinates (and their rates) as the key's, where their names differ:
    ``xc, phi`` for the key's ``x, theta``. A coordinate of the key's name is the key's;
    the others are paired, of the same unit and either sense (``phi`` counter-clockwise for
    the key's clockwise ``theta``: ``phi = -theta``), where one pairing alone puts *every* point
    that uses them where one of the key's points is, gives each body of the key's name the
    key's angle, keeps every constraint of the student's true on the key's motion, and
    places a point or an angle with each renamed coordinate. Anything less (a coordinate
    measured the other way, a relative angle for an absolute one) is no renaming: the
    diagram is compared as written.

    Without it a renamed coordinate put every point elsewhere ("weight acts at the wrong
    point: at C in the key, at C in your diagram") and each equation out of the key's
    reach. The student's axes may be turned from the key's too (:func:`axes_rotation`):
    then the turn is what it takes as well, else None."""
    s, k = student.mech.model, key.mech.model
    mine = [q for q in s.coordinates if q not in k.coordinates]
    theirs = [q for q in k.coordinates if q not in s.coordinates]
    if not mine or len(mine) != len(theirs) or len(mine) > MAX_RENAMED_COORDINATES:
        return {}, None
    units = {q: str(s.scene.coordinates[q].unit) for q in mine}
    key_units = {q: str(k.scene.coordinates[q].unit) for q in theirs}
    found: list[tuple[dict, Rotation | None]] = []
    renamed = {coordinate_symbol(a) for a in mine}
    for offsets in (False, True):  # φ = π/2 − θ: an angle from another line, if none else
        if offsets and (found or sum(units[a] == "rad" for a in mine) > MAX_OFFSET_ANGLES):
            break
        for pairing in itertools.permutations(theirs):
            if any(units[a] != key_units[b] for a, b in zip(mine, pairing, strict=True)):
                continue
            for shifts in itertools.product(
                *(_shifts(units[a], offsets) for a in mine)
            ):  # sign and offset of each: φ = −θ, the other way
                renaming = {
                    coordinate_symbol(a, order): sign * coordinate_symbol(b, order)
                    + (shift if order == 0 else 0)
                    for a, b, (sign, shift) in zip(mine, pairing, shifts, strict=True)
                    for order in (0, 1, 2)
                }
                if _renaming_fits(key, s, renaming, renamed):
                    found.append((renaming, None))
                turn = axes_rotation(renamed_model(s, renaming), key)
                if turn is not None and _renaming_fits(
                    key, rotated_model(s, turn), renaming, renamed
                ):
                    found.append((renaming, turn))
    return _best_reading(key, s, found)


MAX_OFFSET_ANGLES = 2  # renamed angles tried with offsets (8 readings each)
ANGLE_OFFSETS = (sympy.pi / 2, -sympy.pi / 2, sympy.pi)  # from the other axis, or opposite


def _shifts(unit: str, offsets: bool) -> list[tuple[int, sympy.Expr]]:
    """The signs and offsets a renamed coordinate is tried with: either sense; and for an
    angle, when ``offsets``, measured from another line too (φ = π/2 − θ)."""
    zero = sympy.Integer(0)
    if not offsets:
        return [(1, zero), (-1, zero)]
    if unit != "rad":
        return []
    return [(sign, c) for c in ANGLE_OFFSETS for sign in (1, -1)]


def _best_reading(
    key: Judge, s: Model, found: list[tuple[dict, Rotation | None]]
) -> tuple[dict, Rotation | None]:
    """Of the renamings (each with its turn, or none) that fit, the one under which most
    of the student's known forces are the key's, if no other does as well; else none."""
    if len(found) <= 1:
        return found[0] if found else ({}, None)
    scored = []
    for renaming, turn in found:
        model = renamed_model(s, renaming)
        scored.append((known_matches(key, rotated_model(model, turn) if turn else model), turn))
    best = max(score for score, _ in scored)
    top = [i for i, (score, _) in enumerate(scored) if score == best]
    return found[top[0]] if len(top) == 1 else ({}, None)


def _renaming_fits(key: Judge, s: Model, renaming: dict, renamed: set[sympy.Symbol]) -> bool:
    """Whether ``renaming`` reads the student's diagram as the key's (see
    :func:`coordinate_renaming`)."""
    k = key.mech.model
    targets = [sympy.Matrix(p) for p in k.points.values()]
    confirmed: set[sympy.Symbol] = set()
    for p in s.points.values():
        uses = as_expr_set(p) & renamed
        if not uses:
            continue
        moved = sympy.Matrix(p).xreplace(renaming)
        if not any(_same_point(key, moved, t) for t in targets):
            return False
        confirmed |= uses
    for name, body in s.bodies.items():
        theirs = k.bodies.get(name)
        if body.angle is None or not (as_expr(body.angle).free_symbols & renamed):
            continue
        if theirs is None or theirs.angle is None:
            return False
        turned = sympy.expand(as_expr(body.angle).xreplace(renaming) - as_expr(theirs.angle))
        if not turned.is_number and not key.is_identity(turned):  # from another line: a
            return False  # constant between them, the same rates
        confirmed |= as_expr(body.angle).free_symbols & renamed
    for _, residual in s.constraints:
        if not key.is_identity(as_expr(residual).xreplace(renaming)):
            return False
    return confirmed == renamed


Rotation = tuple[sympy.Expr, sympy.Expr]  # (cos γ, sin γ): the student's axes turned by γ


def axes_rotation(s: Model, key: Judge) -> Rotation | None:
    """(cos γ, sin γ) of the turn that takes a planar student's axes to the key's, where
    they are drawn otherwise — x along the incline for the key's horizontal x, the weight
    ``[-m*g*sin(beta), -m*g*cos(beta)]`` for the key's ``[0, -m*g]``: found from a known
    force of the student's with the length of one of the key's on the same body, and kept
    only if every point the student places with a coordinate is then one of the key's.
    None where the axes are the key's, or no turn fits (the diagram is compared as written).

    Without it a correct diagram on incline axes had each of its forces missing and extra
    (a new instructor's: 3 of 13)."""
    k = key.mech.model
    if s.dimension != 2 or k.dimension != 2:
        return None
    one_body = len(k.bodies) == len(s.bodies) == 1
    turns: list[Rotation] = []
    for theirs in (f for f in k.forces if not unknowns_in(f.vector, k)):
        for f in s.forces:
            if (f.body != theirs.body and not one_body) or unknowns_in(f.vector, s):
                continue
            turn = _turn(key, f.vector, theirs.vector)
            if turn is not None and turn not in turns and _points_fit(key, s, turn):
                turns.append(turn)
    return _best_turn(key, s, turns)


def _best_turn(key: Judge, s: Model, turns: list[Rotation]) -> Rotation | None:
    """The turn under which most of the student's known forces are the key's, if it is
    more than without one and no other turn does as well; else None. Two known forces of
    one length (a weight and a push of m·g) fit two turns, and points that coordinates move
    in both directions fit any: the forces decide (found by review: a correct puck with
    its coordinates renamed lost 6 of 7 to a turn of 90° that fitted as well)."""
    plain = known_matches(key, s)
    scored = sorted(
        ((known_matches(key, rotated_model(s, t)), t) for t in turns), key=lambda pair: pair[0]
    )
    if not scored or scored[-1][0] <= plain:
        return None
    if len(scored) > 1 and scored[-2][0] == scored[-1][0]:
        return None
    return scored[-1][1]


def known_matches(key: Judge, s: Model) -> tuple[int, int]:
    """How many of the student's known forces have a vector of one of the key's known forces
    on the same body (any body, with one each), and how many of those are the key's weights
    (gravity is down in both: a turn that puts the weight right beats one that puts a push
    right, where each puts one force right)."""
    k = key.mech.model
    one_body = len(k.bodies) == len(s.bodies) == 1
    theirs = [f for f in k.forces if not unknowns_in(f.vector, k)]

    def matched(f: ForceModel) -> ForceModel | None:
        for t in theirs:
            same = (t.body == f.body or one_body) and len(t.vector) == len(f.vector)
            if same and all(
                key.is_identity(as_expr(a) - as_expr(b))
                for a, b in zip(f.vector, t.vector, strict=True)
            ):
                return t
        return None

    found = [matched(f) for f in s.forces if not unknowns_in(f.vector, s)]
    return sum(t is not None for t in found), sum(t is not None and _a_weight(t) for t in found)


def _a_weight(f: ForceModel) -> bool:
    return f.kind == "weight" or f.name.casefold() in ("weight", "w", "gravity", "mg")


def _turn(key: Judge, u: Vector, v: Vector) -> Rotation | None:
    """(cos γ, sin γ) with u turned by γ equal to v, for u and v of one length (a turn of
    constant angle: free of the coordinates); None if they differ in length, or are one."""
    u0, u1, v0, v1 = (as_expr(x) for x in (*u, *v))
    square = u0**2 + u1**2
    if square == 0 or not key.is_identity(square - v0**2 - v1**2):
        return None
    cos, sin = (pythagorean(x / square) for x in (u0 * v0 + u1 * v1, u0 * v1 - u1 * v0))
    if cos is None or sin is None or sin == 0:
        return None
    moving = {coordinate_symbol(q, k) for q in key.mech.model.coordinates for k in range(3)}
    if (cos.free_symbols | sin.free_symbols) & moving:
        return None
    return cos, sin


def _turned(turn: Rotation, vector: Vector) -> tuple[sympy.Expr, sympy.Expr]:
    cos, sin = turn
    x, y = (as_expr(c) for c in vector)
    return sympy.expand(cos * x - sin * y), sympy.expand(sin * x + cos * y)


def _points_fit(key: Judge, s: Model, turn: Rotation) -> bool:
    """Whether every point of the student's that a coordinate moves, turned, is the key's."""
    k = key.mech.model
    targets = [sympy.Matrix(p) for p in k.points.values()]
    coordinates = {coordinate_symbol(q) for q in [*s.coordinates, *k.coordinates]}  # renamed
    moving = [p for p in s.points.values() if as_expr_set(p) & coordinates]
    return bool(moving) and all(
        any(_same_point(key, sympy.Matrix(_turned(turn, p)), t) for t in targets) for p in moving
    )


def rotated_model(model: Model, turn: Rotation) -> Model:
    """The student's planar model with its axes turned as the key's: points and forces."""
    return dataclasses.replace(
        model,
        points={n: _turned(turn, p) for n, p in model.points.items()},
        forces=[dataclasses.replace(f, vector=_turned(turn, f.vector)) for f in model.forces],
        symbols={},
    )


def as_expr_set(point: Vector) -> set[sympy.Symbol]:
    """The symbols of a point's position."""
    return set().union(*(as_expr(c).free_symbols for c in point))


def _same_point(key: Judge, a: sympy.Matrix, b: sympy.Matrix) -> bool:
    return a.shape == b.shape and all(key.is_identity(x - y) for x, y in zip(a, b, strict=True))


def renamed_model(model: Model, renaming: dict[sympy.Symbol, sympy.Expr]) -> Model:
    """The student's model with its coordinates renamed as the key's (what the diagram
    comparison reads: points, forces, couples, bodies)."""

    def to(e):
        return (
            tuple(as_expr(c).xreplace(renaming) for c in e)
            if isinstance(e, tuple)
            else (as_expr(e).xreplace(renaming))
        )

    return dataclasses.replace(
        model,
        points={n: to(p) for n, p in model.points.items()},
        forces=[dataclasses.replace(f, vector=to(f.vector)) for f in model.forces],
        couples=[dataclasses.replace(c, moment=to(c.moment)) for c in model.couples],
        bodies={n: dataclasses.replace(b, mass=to(b.mass)) for n, b in model.bodies.items()},
        symbols={},
    )


def compare_diagrams(student: Judge, key: Judge) -> Comparison:
    """How the student's diagram differs from the key's, and the renaming of unknowns.

    A clash — one unknown given two values by two bodies, reported as Newton's third law —
    can instead be a force left out (or added) on one body, whose difference the sums there
    put into the unknown (friction left off one block: its ``T`` is the key's ``T − μ·N``
    there, ``T`` on the other block). So the comparison is made again with the clashing
    unknowns fixed — as the key's unknowns of the same names, else each as one of the key's
    unknowns a body gave it — and the first that leaves only forces missing or extra, no
    more of them than there were findings, is kept."""
    coordinates, turn = coordinate_renaming(student, key)
    first = DiagramComparer(student, key, coordinates=coordinates, turn=turn)
    found = first.compare()
    for fixed in _fixings(first.names.clashed, key.mech.model):
        again = DiagramComparer(student, key, fixed, coordinates, turn)
        other = again.compare()
        plain = all(f.kind in ("missing_force", "extra_force") for f in other.findings)
        if plain and not again.names.clashed and len(other.findings) <= len(found.findings):
            return other
    return found


def _fixings(clashed: dict[sympy.Symbol, list[sympy.Expr]], key: Model) -> list[dict]:
    """What to fix the clashing unknowns to, in turn: the key's unknowns of the same names;
    then, for each, a value a body gave it that is one of the key's unknowns (± itself)."""
    unknowns = {str(u): u for u in key.unknowns}
    out = []
    same_name = {u: unknowns[str(u)] for u in clashed if str(u) in unknowns}
    if same_name:
        out.append(same_name)
    for u, values in clashed.items():
        for v in values:
            if any(v == w or v == -w for w in key.unknowns) and {u: v} not in out:
                out.append({u: v})
    return out
