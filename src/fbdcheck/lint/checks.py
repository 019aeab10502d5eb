"""The checks of ``fbdcheck lint``: one small function each, registered with an id and a
default level; its docstring is its documentation (docs/checks.md is made from them).

A check takes the :class:`Context` of one key and yields :class:`Finding` s.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

from ..load import Mapping, Node, Scalar, Sequence
from ..names import normalize_name
from ..results import FileResult, ProblemKind
from ..scene import Scene

LEVELS = ("error", "warning")
MODELINE = "# yaml-language-server: $schema="
IDENTIFIER = re.compile(r"[^\W\d]\w*")  # a name, Greek letters and all (β, μ_A)


@dataclass
class Finding:
    check: str
    level: str
    line: int
    column: int
    message: str


@dataclass
class Context:
    """One problem file, as lint sees it: the text, the parsed tree, the check's result."""

    path: str
    text: str
    result: FileResult
    tree: Mapping | None = None
    scene: Scene | None = None


@dataclass
class Check:
    id: str
    level: str
    run: Callable[[Context], Iterator[tuple[int, int, str]]]
    can_disable: bool = True  # False: no flag, setting or file can switch it off

    @property
    def doc(self) -> str:
        return (self.run.__doc__ or "").strip()


REGISTRY: dict[str, Check] = {}


def check(id: str, level: str, can_disable: bool = True):
    """Register a check: ``@check("unused-symbol", "warning")``."""
    assert level in LEVELS

    def register(run: Callable[[Context], Iterator[tuple[int, int, str]]]):
        REGISTRY[id] = Check(id, level, run, can_disable)
        return run

    return register


@check("invalid", "error", can_disable=False)
def invalid(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """The file cannot be checked: invalid YAML, an unknown key, an undeclared symbol, an
    expression that does not parse, a unit fbdcheck does not know. Each error is reported
    at its line and column; nothing else is checked until they are mended. It cannot be
    disabled: a file that cannot be read never passes."""
    for e in ctx.result.errors:
        yield e.line, e.column, e.message


@check("modeline", "warning")
def modeline(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """The file does not start with ``# yaml-language-server: $schema=...``, so an editor
    cannot underline mistakes as the student types (``fbdcheck schema`` prints the schema;
    ``fbdcheck new`` writes files that have the line)."""
    if not ctx.text.startswith(MODELINE):
        yield 1, 1, f"the first line should be '{MODELINE}<path or URL of fbd.schema.json>'"


@check("title", "warning")
def title(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """The key has no ``title:``; reports and gradebooks name it by its file only."""
    if ctx.scene is not None and not ctx.scene.title:
        yield 1, 1, "the problem has no title:"


@check("draw-hint", "warning")
def draw_hint(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """A body's ``draw:`` hint that the picture cannot use (a shape it does not draw, a size
    that is not an expression of the givens, a point not declared, an unknown key): the
    picture draws the body as its inertia says instead. A hint never invalidates a file."""
    from ..expressions import ExpressionError, Namespace, parse_expression
    from ..scene.objects import LOOK_KEYS, SHAPES

    bodies = ctx.tree.get("bodies") if ctx.tree is not None else None
    if ctx.scene is None or not isinstance(bodies, Mapping):
        return
    given = Namespace(given=set(ctx.scene.given), time=False)
    for name, spec in bodies.entries:
        look = spec.get("draw") if isinstance(spec, Mapping) else None
        if look is None:
            continue
        if not isinstance(look, Mapping):
            yield look.line, look.column, f"draw: of {name.text} must be {{shape, size, at}}"
            continue
        for key, value in look.entries:
            text = value.text if isinstance(value, Scalar) else ""
            if key.text not in LOOK_KEYS:
                yield key.line, key.column, f"unknown key {key.text!r} in draw: of {name.text}"
            elif key.text == "shape" and text not in SHAPES:
                shapes = ", ".join(SHAPES)
                yield value.line, value.column, f"{text!r} is not a shape drawn ({shapes})"
            elif key.text == "at" and text not in ctx.scene.points:
                yield value.line, value.column, f"{text!r} is not a declared point"
            elif key.text == "size":
                try:
                    parse_expression(text, given)
                except ExpressionError as exc:
                    message = f"size {text!r} is not an expression of the givens ({exc.message})"
                    yield value.line, value.column, message


@check("unused-symbol", "warning")
def unused_symbol(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """A given constant, coordinate or unknown is declared but used nowhere — not in a
    point, body, force, constraint, equation or answer. Usually a slip (a misspelt name in
    ``given:``, an unknown that no force carries)."""
    if ctx.tree is None:
        return
    declared: list[Scalar] = []
    for section in ("given", "coordinates"):
        node = ctx.tree.get(section)
        if isinstance(node, Mapping):
            declared += [k for k, _ in node.entries]
        elif isinstance(node, Sequence):
            declared += [i for i in node.items if isinstance(i, Scalar)]
    unknowns = ctx.tree.get("unknowns")
    if isinstance(unknowns, Sequence):
        declared += [i for i in unknowns.items if isinstance(i, Scalar)]
    used: set[str] = set()
    for key, value in ctx.tree.entries:
        if key.text not in ("given", "coordinates", "unknowns", "title", "lint", "rubric"):
            used |= identifiers(value)
    used = {normalize_name(u) for u in used}  # β in an equation is the beta declared
    for name in declared:
        if normalize_name(name.text) not in used:
            yield name.line, name.column, f"{name.text!r} is declared but never used"


def identifiers(node: Node) -> set[str]:
    """Every name in the scalars (and mapping keys) below a node."""
    if isinstance(node, Scalar):
        return set(IDENTIFIER.findall(node.text))
    if isinstance(node, Sequence):
        return set().union(*(identifiers(i) for i in node.items)) if node.items else set()
    if isinstance(node, Mapping):
        out: set[str] = set()
        for k, v in node.entries:
            out |= identifiers(k) | identifiers(v)
        return out
    return set()


@check("units", "error")
def units(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """The units in ``given:`` and ``coordinates:`` are inconsistent with the scene: a
    reference equation or a constraint adds terms of different dimensions (docs/feedback.md,
    ``dimension``)."""
    for p in ctx.result.problems:
        if p.kind is ProblemKind.UNITS:
            yield section_line(ctx, "given"), 1, p


@check("squares-away", "error")
def squares_away(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """The scene has not enough independent equations: its Newton–Euler equations and
    constraints leave an unknown undetermined (a reaction on a body that can move freely
    along it, say), or lose rank at the stated instant."""
    for p in ctx.result.problems:
        if p.kind is ProblemKind.SQUARES_AWAY:
            yield section_line(ctx, "unknowns"), 1, p


@check("physics", "error")
def physics(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """The scene contradicts itself: forces drawn separately on two bodies that break
    Newton's third law, or a constraint that contradicts a declared contact."""
    for p in ctx.result.problems:
        if p.kind not in (
            ProblemKind.UNITS,
            ProblemKind.SQUARES_AWAY,
            ProblemKind.MISSING,
            ProblemKind.NO_EQUATIONS,  # the no-equations check
        ):
            yield p.line or 1, p.column or 1, p  # a contradicted constraint: at it


@check("wrong-equation", "error")
def wrong_equation(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """An equation of the key does not follow from its own diagram. The key's solution must
    verify against itself before students see it."""
    for e in ctx.result.equations:
        if e.verdict == "wrong":
            yield e.line, 1, f"equation {e.index} ({e.text}) is {e.message}"


@check("undecided-equation", "warning")
def undecided_equation(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """An equation of the key could not be decided (a time limit, abs() or an inverse
    function): students' equations aimed at it may be undecided too."""
    for e in ctx.result.equations:
        if e.verdict == "undecided":
            yield e.line, 1, f"equation {e.index} ({e.text}): {e.message}"


@check("vacuous-equation", "warning")
def vacuous_equation(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """An equation of the key carries no information (0 = 0, or a restated given)."""
    for e in ctx.result.equations:
        if e.verdict == "vacuous":
            yield e.line, 1, f"equation {e.index} ({e.text}): {e.message}"


@check("underdetermined", "error")
def underdetermined(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """The key's correct equations (with the constraints) do not determine every unknown:
    its solution is incomplete, so answers and grading have nothing to compare with."""
    if ctx.result.undetermined and not ctx.result.errors:
        names = ", ".join(ctx.result.undetermined)
        yield section_line(ctx, "equations"), 1, f"the equations leave {names} undetermined"
    for p in ctx.result.problems:
        if p.kind is ProblemKind.MISSING:  # statically indeterminate: an equation left out
            yield section_line(ctx, "equations"), 1, p


@check("no-equations", "warning")
def no_equations(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """The key has no ``equations:``, so it cannot verify against itself."""
    if ctx.scene is not None and not ctx.scene.equations:
        yield 1, 1, "the key has no equations:"


@check("wrong-answer", "error")
def wrong_answer(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """An answer of the key does not follow from its equations of motion."""
    for a in ctx.result.answers:
        if a.verdict == "wrong":
            expected = f"; the reference gives {a.expected}" if a.expected else ""
            yield a.line, 1, f"the answer {a.quantity} = {a.given} is wrong{expected}"


@check("undecided-answer", "warning")
def undecided_answer(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """An answer of the key could not be decided."""
    for a in ctx.result.answers:
        if a.verdict == "undecided":
            yield a.line, 1, f"the answer {a.quantity} = {a.given} is undecided: {a.message}"


@check("no-answers", "warning")
def no_answers(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """The key has no ``answers:``; grading then awards nothing for final results."""
    if ctx.scene is not None and not ctx.result.errors and not ctx.result.answers:
        yield 1, 1, "the key has no answers:"


@check("unknown-check", "warning")
def unknown_check(ctx: Context) -> Iterator[tuple[int, int, str]]:
    """``lint: disable:`` names a check that does not exist (a typo silences nothing)."""
    if ctx.scene is None:
        return
    for s in ctx.scene.lint_disable:
        if s.text not in REGISTRY:
            yield s.line, s.column, f"there is no check {s.text!r}"


def section_line(ctx: Context, key: str) -> int:
    """The line of a top-level key (1 if it is absent)."""
    if ctx.tree is not None:
        for k, _ in ctx.tree.entries:
            if k.text == key:
                return k.line
    return 1


@dataclass
class FileFindings:
    path: str
    findings: list[Finding] = field(default_factory=list)
    checks: list[str] = field(default_factory=list)  # the checks that ran (for JUnit)
    skipped: list[str] = field(default_factory=list)  # not run: the file is invalid
