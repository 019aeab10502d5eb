"""The free-body diagram drawn: the scene at one configuration, as SVG (``fbdcheck draw``).

Bodies are outlined (particles as dots; a rigid body as a circle when its
inertia and points suggest a disk, a bar when its points line up, otherwise the
polygon of its points), every point is labelled, every force is an arrow at its
point of application with its name — an unknown reaction dashed, one arrow per
unknown component, in its assumed sense — couples are curved arrows, the
moment point is marked and the inertial axes are drawn. Labels are placed
where they cross no arrow. Arrow lengths are a fraction of the scene's size,
so any units draw sensibly. No dependency beyond sympy: the SVG is written
here; PNG needs the ``draw`` extra (resvg).

Whatever the input, the result is a well-formed SVG with finite coordinates or a
:class:`DrawError` saying why not: every text goes through :func:`fbdcheck.markup.escape`,
the configuration is evaluated in bounded precision and size (:func:`number`), positions
of any scale are normalised, and drawing runs under a time limit of its own
(``PICTURE_SECONDS``).

>>> svg = draw_svg(model)  # doctest: +SKIP
"""

from __future__ import annotations

import decimal
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, TypeAlias

import mpmath
import sympy

from .deadline import OutOfTime, checkpoint, limit
from .expressions import as_expr, coordinate_symbol
from .markup import clean, escape
from .mechanics.model import CoupleModel, Model
from .mechanics.symbols import TIME_SYMBOL

WIDTH, HEIGHT, MARGIN = 640, 480, 70
FONT = 13
ANGLE_DEFAULT = 0.5  # rad, for a coordinate or given in rad without a value
LENGTH_DEFAULT = 1.0
PICTURE_SECONDS = 5.0
"""Wall-clock bound on drawing one picture; past it the picture is "too expensive"."""

MAX_MAGNITUDE = 1 << 14
"""Numbers are drawn within 2**±16384 (about 1e±4932): larger is "too large to draw",
smaller is zero."""
MAX_EXPONENT = 4900  # decimal exponent of a value typed in draw: or --at
MAX_NODES = 100_000  # distinct sub-expressions evaluated for one number
MAX_NOTES = 5

_CTX = mpmath.MPContext()  # private: the drawing never changes mpmath's global precision
_CTX.prec = 113
Real: TypeAlias = Any  # an mpf of ``_CTX``: 113 bits, an exponent bounded by MAX_MAGNITUDE


class DrawError(ValueError):
    pass


class NotDrawable(DrawError):
    """An expression has no finite real value of drawable size at the configuration."""


@dataclass
class Arrow:
    kind: str  # "force" or "unknown"
    name: str
    at: str
    start: tuple[float, float]  # scene coordinates (normalised, see :class:`Scene`)
    direction: tuple[float, float]  # unit
    weight: Real  # relative magnitude, 0..1 once normalised


@dataclass
class Label:
    text: str
    x: float  # pixels: the text's anchor (left end of its baseline)
    y: float
    of: str  # what it names
    kind: str = "label"  # or "note": something that could not be drawn

    @property
    def box(self) -> tuple[float, float, float, float]:
        width = 0.6 * FONT * len(self.text)
        return (self.x - 1, self.y - FONT, self.x + width + 1, self.y + 3)


@dataclass
class Picture:
    """Everything placed, in pixels, ready to be written as SVG."""

    shapes: list[str] = field(default_factory=list)
    segments: list[tuple[float, float, float, float]] = field(default_factory=list)
    labels: list[Label] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)


def parse_value(value: str | float, where: str) -> Real:
    """A value typed in ``draw:`` or ``--at`` as a number, or a :class:`DrawError` naming it.

    Text is read exactly (``1e400`` stays finite); NaN, infinities and values beyond
    1e±4900 are refused.
    """
    if isinstance(value, str):
        try:
            exact = decimal.Decimal(value.strip())
        except decimal.InvalidOperation:
            raise DrawError(f"{where}: {value.strip()!r} is not a number") from None
        if not exact.is_finite():
            raise DrawError(f"{where} is not a finite number")
        if exact and abs(exact.adjusted()) > MAX_EXPONENT:
            size = "large" if exact.adjusted() > 0 else "small"
            raise DrawError(f"{where} is too {size} to draw (beyond 1e±{MAX_EXPONENT})")
        with decimal.localcontext() as context:
            context.prec = 40  # more digits than drawn; a long mantissa is cut here
            return _CTX.mpf(str(+exact))
    if not isinstance(value, int | float) or not math.isfinite(value):
        raise DrawError(f"{where} is not a finite number")
    return _CTX.mpf(value)


def configuration(
    model: Model, at: Mapping[str, float | str] | None = None
) -> dict[sympy.Symbol, Real]:
    """Numbers for every symbol: ``at`` (``theta=0.3``), the instant, given values, else
    defaults (0.5 rad for angles, 1 for lengths and other constants).

    Every value is finite and of drawable size; a value that is not is a :class:`DrawError`
    naming it.
    """
    values: dict[sympy.Symbol, Real] = {TIME_SYMBOL: _CTX.zero}
    scene = model.scene
    for name, symbol in model.given.items():
        unit = scene.given[name].unit
        if symbol in model.given_values:
            try:
                values[symbol] = number(model.given_values[symbol], {})
            except NotDrawable as exc:
                raise DrawError(f"the value of {name}: {exc}") from None
        else:
            angle = unit is not None and unit.text == "rad"
            values[symbol] = _CTX.mpf(ANGLE_DEFAULT if angle else LENGTH_DEFAULT)
    for name, c in scene.coordinates.items():
        angle = c.unit is not None and c.unit.text == "rad"
        values[coordinate_symbol(name)] = _CTX.mpf(ANGLE_DEFAULT if angle else LENGTH_DEFAULT)
        for order in (1, 2):
            values[coordinate_symbol(name, order)] = _CTX.zero
    for symbol, value in model.instant.items():
        try:
            values[symbol] = number(value, values)
        except NotDrawable as exc:
            raise DrawError(f"instant: {symbol}: {exc}") from None
    stated = {
        k: parse_value(v.text, f"draw: {short(k)}={short(v.text)} (line {v.line})")
        for k, v in scene.draw.items()
    }
    flags = {k: parse_value(v, f"--at {short(k)}={short(v)}") for k, v in (at or {}).items()}
    for key, value in {**stated, **flags}.items():
        symbol = coordinate_symbol(key) if key in scene.coordinates else None
        symbol = symbol or model.given.get(key)
        if symbol is None:
            raise DrawError(f"--at {key}=…: {key!r} is not a coordinate or a given symbol")
        values[symbol] = value
    for u in model.unknowns:
        values[u] = _CTX.zero
    return values


def short(expr: object, most: int = 60) -> str:
    """An expression's text, cut to ``most`` characters for a message."""
    try:
        text = str(expr)
    except ValueError:  # an integer too long to print (Python's 4300-digit limit)
        return "an expression with a number too long to print"
    return text if len(text) <= most else text[: most - 1] + "…"


def number(expr: sympy.Expr | int, values: dict) -> Real:
    """An expression's value at the configuration, in bounded precision and size.

    Evaluated node by node at 113 bits with every intermediate result checked, so the
    work is bounded by the expression's size whatever the numbers (``exp(exp(exp(100)))``
    is "too large to draw" at once, never an endless ``evalf``). Raises
    :class:`NotDrawable` for a value that is complex, infinite, undefined, too large, or
    of an expression too large to evaluate.
    """
    expr = as_expr(expr)
    memo: dict[sympy.Basic, Real] = {}
    try:
        return _value(expr, values, memo)
    except NotDrawable as exc:
        raise NotDrawable(f"{short(expr)} {exc}") from None
    except RecursionError:
        raise NotDrawable(f"{short(expr)} is nested too deeply to evaluate") from None
    except (ArithmeticError, ValueError, TypeError) as exc:
        why = str(exc) or type(exc).__name__
        raise NotDrawable(f"{short(expr)} cannot be evaluated ({why})") from None


def _checked(x: Real) -> Real:
    """``x`` if it is a finite real number of drawable size; tiny is zero."""
    if isinstance(x, _CTX.mpc):
        if x.imag:
            raise NotDrawable("is complex")
        x = x.real
    if not _CTX.isfinite(x):
        raise NotDrawable("is infinite or undefined")
    if x:
        size = _CTX.mag(x)
        if size > MAX_MAGNITUDE:
            raise NotDrawable("is too large to draw")
        if size < -MAX_MAGNITUDE:
            return _CTX.zero
    return x


_LN2 = math.log(2)
_PLAIN = {  # sympy function -> mpmath function of the same real arguments
    sympy.sin: _CTX.sin,
    sympy.cos: _CTX.cos,
    sympy.tan: _CTX.tan,
    sympy.cot: _CTX.cot,
    sympy.sec: _CTX.sec,
    sympy.csc: _CTX.csc,
    sympy.asin: _CTX.asin,
    sympy.acos: _CTX.acos,
    sympy.atan: _CTX.atan,
    sympy.atan2: _CTX.atan2,
    sympy.exp: _CTX.exp,
    sympy.sinh: _CTX.sinh,
    sympy.cosh: _CTX.cosh,
    sympy.tanh: _CTX.tanh,
    sympy.asinh: _CTX.asinh,
    sympy.acosh: _CTX.acosh,
    sympy.atanh: _CTX.atanh,
    sympy.Abs: abs,
    sympy.sign: _CTX.sign,
    sympy.floor: _CTX.floor,
    sympy.ceiling: _CTX.ceil,
    sympy.Max: max,
    sympy.Min: min,
    sympy.re: lambda x: x,
    sympy.im: lambda x: _CTX.zero,
}


def _value(e: sympy.Basic, values: dict, memo: dict) -> Real:
    """One node's value (memoised: shared sub-expressions are evaluated once)."""
    if e in memo:
        return memo[e]
    if len(memo) >= MAX_NODES:
        raise NotDrawable("is too large an expression to draw")
    if len(memo) % 256 == 255:
        checkpoint()
    memo[e] = result = _checked(_node(e, values, memo))
    return result


def _node(e: sympy.Basic, values: dict, memo: dict) -> Real:
    if e.is_Symbol:
        if e not in values:
            raise NotDrawable(f"has no value for {e}")
        return values[e]
    if e.is_Integer:
        if int(e).bit_length() > MAX_MAGNITUDE + 1:
            raise NotDrawable("is too large to draw")
        return _CTX.mpf(int(e))
    if e.is_Rational:
        p, q = int(e.p), int(e.q)
        if p.bit_length() - q.bit_length() > MAX_MAGNITUDE + 1:
            raise NotDrawable("is too large to draw")
        if q.bit_length() - p.bit_length() > MAX_MAGNITUDE + 1:
            return _CTX.zero
        return _CTX.mpf(p) / q
    if e.is_Float:
        return +_CTX.make_mpf(e._mpf_)
    if isinstance(e, sympy.NumberSymbol):
        return _CTX.make_mpf(e._as_mpf_val(_CTX.prec))
    if e.is_Number or e is sympy.zoo or e is sympy.I:  # oo, -oo, nan, zoo, I
        raise NotDrawable("is infinite, undefined or complex")
    args = [_value(a, values, memo) for a in e.args]
    if e.is_Add:
        return _CTX.fsum(args)
    if e.is_Mul:
        return _CTX.fprod(args)
    if e.is_Pow:
        return _power(*args)
    if e.func in (sympy.exp, sympy.sinh, sympy.cosh, sympy.tanh):  # they grow like exp
        (x,) = args
        if e.func is sympy.tanh and abs(x) > 100:
            return _CTX.sign(x)
        if abs(x) > MAX_MAGNITUDE * _LN2:
            if e.func is sympy.exp and x < 0:
                return _CTX.zero
            raise NotDrawable("is too large to draw")
        return _PLAIN[e.func](x)
    if e.func is sympy.log:
        if args[0] <= 0:
            raise NotDrawable("takes the log of a number that is not positive")
        return _CTX.log(args[0])
    if e.func in _PLAIN:
        return _PLAIN[e.func](*args)
    raise NotDrawable(f"uses {type(e).__name__}, which the picture cannot evaluate")


def _power(base: Real, exponent: Real) -> Real:
    """``base**exponent`` for reals, with its size estimated before it is computed."""
    if not base:
        if exponent > 0:
            return _CTX.zero
        if exponent == 0:
            return _CTX.one
        raise NotDrawable("divides by zero")
    if base < 0 and not _CTX.isint(exponent):
        raise NotDrawable("is complex (a root of a negative number)")
    size = exponent * _CTX.log(abs(base), 2)  # log2 of the result's size
    if size > MAX_MAGNITUDE:
        raise NotDrawable("is too large to draw")
    if size < -MAX_MAGNITUDE:
        return _CTX.zero
    return _CTX.power(base, exponent)


def project(v: tuple[Real, ...]) -> tuple[Real, Real]:
    """Planar: as it is. 3D: an oblique view — x to the right, z up, y receding."""
    if len(v) == 2:
        return v[0], v[1]
    return v[0] - 0.45 * v[1], v[2] - 0.3 * v[1]


@dataclass
class Scene:
    """The points' projected positions as floats of a sensible size.

    Positions are used as they are when they are of ordinary size (so ordinary pictures
    are the same to the last digit); otherwise they are moved to the first point and
    scaled by a power of two to an extent of about 1, which changes nothing in the
    picture (units never matter) and keeps every later float finite.
    """

    pos: dict[str, tuple[float, float]]
    exponent: int  # pos = (raw - shift) * 2**exponent

    @property
    def extent(self) -> float:
        """The largest distance between two points (1 if they all coincide)."""
        most = 0.0
        for a in self.pos.values():
            checkpoint()
            most = max([most, *(math.dist(a, b) for b in self.pos.values())])
        return most or 1.0

    def length(self, scene_length: float) -> Real:
        """A length measured in ``pos`` as a length in the scene's own units."""
        return _CTX.ldexp(_CTX.mpf(scene_length), -self.exponent)


def positions(model: Model, values: dict) -> Scene:
    """Every point's projected position; a point that cannot be drawn is a DrawError."""
    raw: dict[str, tuple[Real, Real]] = {}
    for name, p in model.points.items():
        try:
            raw[name] = tuple(_checked(x) for x in project(tuple(number(c, values) for c in p)))
        except NotDrawable as exc:
            raise DrawError(f"point {name} cannot be drawn: {exc} at this configuration") from None
    coordinates = [x for p in raw.values() for x in p]
    extent = _CTX.zero
    for a in raw.values():
        checkpoint()
        for b in raw.values():
            extent = max(extent, _CTX.hypot(a[0] - b[0], a[1] - b[1]))
    ordinary = all(not x or _CTX.mag(x) <= 64 for x in coordinates)
    if ordinary and (not extent or _CTX.mag(extent) >= -20):
        return Scene({k: (float(x), float(y)) for k, (x, y) in raw.items()}, 0)
    sx, sy = next(iter(raw.values()))
    k = -int(_CTX.mag(extent)) if extent else 0
    scaled = {
        name: (float(_CTX.ldexp(x - sx, k)), float(_CTX.ldexp(y - sy, k)))
        for name, (x, y) in raw.items()
    }
    return Scene(scaled, k)


def arrows(model: Model, values: dict, scene: Scene, notes: list[str]) -> list[Arrow]:
    """One arrow per force; a force with unknowns: one dashed arrow per unknown component.

    A force whose vector cannot be evaluated at the configuration is left out, with a
    note saying why.
    """
    out = []
    for f in model.forces:
        checkpoint()
        unknowns = [
            u for u in model.unknowns if any(u in as_expr(c).free_symbols for c in f.vector)
        ]
        try:
            at = [number(c, values) for c in f.vector]
            parts = [("force", f.name, project(tuple(at)))]
            if unknowns:
                parts = []
                for u in unknowns:
                    one = [number(c, {**values, u: _CTX.one}) for c in f.vector]
                    d = project(tuple(_checked(a - b) for a, b in zip(one, at, strict=True)))
                    noise = 1e-12 * max(abs(x) for x in [*one, *at])
                    if _CTX.hypot(*d) <= noise:  # this unknown has no component here
                        continue
                    name = f"{f.name} ({u})" if len(unknowns) > 1 else f.name
                    parts.append(("unknown", name, d))
        except NotDrawable as exc:
            notes.append(f"{f.name} not drawn: {exc}")
            continue
        for kind, name, (x, y) in parts:
            size = _CTX.hypot(x, y)
            if not size:
                continue
            direction = (float(x / size), float(y / size))
            out.append(Arrow(kind, name, f.at, scene.pos[f.at], direction, size))
    biggest = max((a.weight for a in out if a.kind == "force"), default=_CTX.one)
    out = [a for a in out if a.kind != "force" or a.weight >= 1e-12 * biggest]
    for a in out:
        a.weight = float(a.weight / biggest) if a.kind == "force" else 1.0
    return out


class Canvas:
    """Scene coordinates to pixels (y up to y down), fitted to the viewport."""

    def __init__(self, points: list[tuple[float, float]], reach: float):
        xs = [p[0] for p in points] or [0.0]
        ys = [p[1] for p in points] or [0.0]
        lo_x, hi_x = min(xs) - reach, max(xs) + reach
        lo_y, hi_y = min(ys) - reach, max(ys) + reach
        span = max(hi_x - lo_x, hi_y - lo_y, 1e-9)
        self.scale = min(WIDTH - 2 * MARGIN, HEIGHT - 2 * MARGIN) / span
        self.cx, self.cy = (lo_x + hi_x) / 2, (lo_y + hi_y) / 2
        if not all(map(math.isfinite, (self.scale, self.cx, self.cy))):
            raise DrawError("the scene has no finite extent at this configuration")

    def __call__(self, p: tuple[float, float]) -> tuple[float, float]:
        x = round(WIDTH / 2 + (p[0] - self.cx) * self.scale, 2)
        y = round(HEIGHT / 2 - (p[1] - self.cy) * self.scale, 2)
        if not (math.isfinite(x) and math.isfinite(y)):  # never written: a bug if reached
            raise DrawError(f"a position is not finite at this configuration: {p}")
        return x, y


def looks_round(model: Model, name: str, values: dict, far: Real, notes: list[str]) -> bool:
    """Whether a body's inertia about its centre is at least 0.45·m·far² (a disk or hoop)."""
    body = model.bodies[name]
    try:
        inertia = number(body.inertia, values) if body.inertia is not None else _CTX.zero
        mass = number(body.mass, values)
    except NotDrawable as exc:
        notes.append(f"{name} drawn by its points only: {exc}")
        return False
    return bool(far > 0 and mass > 0 and inertia / (mass * far * far) >= 0.45)


def body_shape(
    model: Model, name: str, values: dict, canvas: Canvas, scene: Scene, notes: list[str]
) -> str:
    """A body's outline: a dot, a circle, a bar or a polygon."""
    body = model.bodies[name]
    pos = scene.pos
    center = pos[body.center]
    if body.is_particle:
        x, y = canvas(center)
        return f'<circle class="body" data-body="{escape(name)}" cx="{x}" cy="{y}" r="6"/>'
    at = {f.at for f in model.forces if f.body == name}
    own = [pos[p] for p in sorted(at) if pos[p] != center]
    far = max((math.dist(center, p) for p in own), default=0.0)
    if looks_round(model, name, values, scene.length(far), notes):
        x, y = canvas(center)
        r = round(far * canvas.scale, 2)
        return f'<circle class="body" data-body="{escape(name)}" cx="{x}" cy="{y}" r="{r}"/>'
    if own:
        ux, uy = (own[0][0] - center[0], own[0][1] - center[1])
        size = math.hypot(ux, uy)
        ux, uy = ux / size, uy / size
        if all(
            abs((p[0] - center[0]) * uy - (p[1] - center[1]) * ux) < 1e-6 * (1 + far) for p in own
        ):
            ts = [(p[0] - center[0]) * ux + (p[1] - center[1]) * uy for p in own]
            reach = max(abs(t) for t in ts)
            a = canvas((center[0] - reach * ux, center[1] - reach * uy))
            b = canvas((center[0] + reach * ux, center[1] + reach * uy))
            return (
                f'<line class="body" data-body="{escape(name)}" x1="{a[0]}" y1="{a[1]}" '
                f'x2="{b[0]}" y2="{b[1]}"/>'
            )
        corners = [canvas(p) for p in [center, *own]]
        mid = (sum(c[0] for c in corners) / len(corners), sum(c[1] for c in corners) / len(corners))
        corners.sort(key=lambda c: math.atan2(c[1] - mid[1], c[0] - mid[0]))
        text = " ".join(f"{x},{y}" for x, y in corners)
        return f'<polygon class="body" data-body="{escape(name)}" points="{text}"/>'
    x, y = canvas(center)
    return f'<circle class="body" data-body="{escape(name)}" cx="{x}" cy="{y}" r="14"/>'


def crosses(box: tuple[float, float, float, float], seg: tuple[float, float, float, float]) -> bool:
    """Whether a segment meets a box (sampled along the segment: boxes are small)."""
    x0, y0, x1, y1 = box
    for k in range(21):
        t = k / 20
        x = seg[0] + t * (seg[2] - seg[0])
        y = seg[1] + t * (seg[3] - seg[1])
        if x0 <= x <= x1 and y0 <= y <= y1:
            return True
    return False


def overlaps(a: tuple, b: tuple) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def place(picture: Picture, text: str, near: tuple[float, float], of: str, own=None) -> None:
    """A label near a point where it crosses no arrow (but its own) and no other label."""
    text = clean(text)  # measured as it will be written
    width = 0.6 * FONT * len(text)
    for radius in (8, 16, 26, 40, 60, 85, 115, 150, 190):
        for angle in range(0, 360, 15):
            checkpoint()
            dx = radius * math.cos(math.radians(angle))
            dy = radius * math.sin(math.radians(angle))
            x = near[0] + dx - (width if dx < 0 else 0)
            y = near[1] + dy + (FONT if dy > 0 else 0)
            label = Label(text, round(x, 2), round(y, 2), of)
            box = label.box
            inside = box[0] >= 0 and box[2] <= WIDTH and box[1] >= 0 and box[3] <= HEIGHT
            if not inside:
                continue
            if any(crosses(box, s) for s in picture.segments if s is not own):
                continue
            if any(overlaps(box, other.box) for other in picture.labels):
                continue
            picture.labels.append(label)
            return
    picture.labels.append(Label(text, round(near[0] + 8, 2), round(near[1] - 8, 2), of))


def draw_svg(
    model: Model,
    at: Mapping[str, float | str] | None = None,
    seconds: float | None = PICTURE_SECONDS,
) -> str:
    """The scene's free-body diagram as a self-contained SVG document.

    ``at`` maps coordinates and given symbols to numbers (or their text, read exactly).
    Drawing takes at most ``seconds``: past that the picture is "too expensive", a
    :class:`DrawError` like every other reason a picture cannot be drawn. An outer
    deadline (the file's) passing is not turned into one: it reaches its owner.
    """
    mine = None
    try:
        with limit(seconds, "the picture") as mine:
            return _draw(model, at)
    except OutOfTime as exc:
        if mine is None or exc.deadline is not mine:
            raise
        raise DrawError(f"the picture is too expensive to draw ({exc})") from None
    except RecursionError:
        raise DrawError("the scene is nested too deeply to draw") from None


def _draw(model: Model, at: Mapping[str, float | str] | None) -> str:
    """The SVG at the configuration ``at``: everything placed, then written out."""
    values = configuration(model, at)
    scene = positions(model, values)
    pos = scene.pos
    notes: list[str] = []
    forces = arrows(model, values, scene, notes)
    reach = 0.35 * scene.extent
    canvas = _fitted_canvas(model, pos, reach)
    picture = Picture()
    for name in model.bodies:
        picture.shapes.append(body_shape(model, name, values, canvas, scene, notes))
    drawn = _arrow_segments(forces, canvas, reach, picture)
    for name, p in sorted(pos.items()):
        x, y = canvas(p)
        picture.shapes.append(
            f'<circle class="point" data-point="{escape(name)}" cx="{x}" cy="{y}" r="2.5"/>'
        )
    senses = _couple_senses(model, values, notes)
    axes = axes_svg(picture)
    note_labels(picture, notes)
    couples = [
        couple_svg(picture, c.name, canvas(pos[model.bodies[c.body].center]), sense)
        for c, sense in senses
    ]
    marks = _moment_marks(model, pos, canvas)
    lines = [_force_line(a, segment) for a, segment in drawn]
    for a, segment in drawn:
        place(picture, a.name, (segment[2], segment[3]), a.name, segment)
    for name, p in sorted(pos.items()):
        place(picture, name, canvas(p), f"point {name}")
    texts = [
        f'<text class="{lb.kind}" data-of="{escape(lb.of)}" x="{lb.x}" y="{lb.y}">'
        f"{escape(lb.text)}</text>"
        for lb in picture.labels
    ]
    title = escape(model.scene.title or "free-body diagram")
    return _svg_document(title, picture, axes, lines + couples, marks, texts)


def _fitted_canvas(model: Model, pos: dict[str, tuple[float, float]], reach: float) -> Canvas:
    """The canvas that holds every point, and each round body's rim, with ``reach`` to spare."""
    outline = list(pos.values())
    for name, body in model.bodies.items():  # a round body reaches beyond its points
        c = pos[body.center]
        r = max((math.dist(c, pos[f.at]) for f in model.forces if f.body == name), default=0.0)
        outline += [(c[0] - r, c[1] - r), (c[0] + r, c[1] + r)]
    return Canvas(outline, reach)


def _arrow_segments(
    forces: list[Arrow], canvas: Canvas, reach: float, picture: Picture
) -> list[tuple[Arrow, tuple[float, float, float, float]]]:
    """Each arrow's segment in pixels (kept in ``picture`` for label placement); arrows
    along the same line from the same point are set side by side, 8 px apart."""
    drawn = []
    seen: dict[tuple, int] = {}
    for a in forces:
        length = reach * (0.55 + 0.45 * a.weight)
        s = canvas(a.start)
        e = canvas((a.start[0] + length * a.direction[0], a.start[1] + length * a.direction[1]))
        same = (a.at, round(a.direction[0], 3), round(a.direction[1], 3))
        k = seen[same] = seen.get(same, -1) + 1
        nx, ny = -a.direction[1] * 8 * k, -a.direction[0] * 8 * k  # perpendicular, in pixels
        s, e = (s[0] + nx, s[1] + ny), (e[0] + nx, e[1] + ny)
        segment = (round(s[0], 2), round(s[1], 2), round(e[0], 2), round(e[1], 2))
        picture.segments.append(segment)
        drawn.append((a, segment))
    return drawn


def _couple_senses(model: Model, values: dict, notes: list[str]) -> list[tuple[CoupleModel, int]]:
    """Each couple with the sense of its moment (+1 counter-clockwise), unknowns taken as 1;
    one that cannot be evaluated is a note instead."""
    senses = []
    for c in model.couples:
        value = c.moment if not isinstance(c.moment, tuple) else c.moment[-1]
        try:
            moment = number(value, {**values, **{u: _CTX.one for u in model.unknowns}})
        except NotDrawable as exc:
            notes.append(f"{c.name} not drawn: {exc}")
            continue
        senses.append((c, 1 if moment >= 0 else -1))
    return senses


def _moment_marks(model: Model, pos: dict[str, tuple[float, float]], canvas: Canvas) -> list[str]:
    """A crossed circle at each body's moment point."""
    marks = []
    for body, node in model.moment_points.items():
        if node.text in pos:
            x, y = canvas(pos[node.text])
            marks.append(
                f'<g class="moment-point" data-body="{escape(body)}" '
                f'data-point="{escape(node.text)}"><circle cx="{x}" cy="{y}" r="7"/>'
                f'<line x1="{x - 7}" y1="{y}" x2="{x + 7}" y2="{y}"/>'
                f'<line x1="{x}" y1="{y - 7}" x2="{x}" y2="{y + 7}"/></g>'
            )
    return marks


def _force_line(a: Arrow, segment: tuple[float, float, float, float]) -> str:
    """One force's arrow: dashed for an unknown reaction."""
    x1, y1, x2, y2 = segment
    dash = ' stroke-dasharray="6 4"' if a.kind == "unknown" else ""
    return (
        f'<line class="force" data-force="{escape(a.name)}" data-at="{escape(a.at)}" '
        f'data-unknown="{str(a.kind == "unknown").lower()}" x1="{x1}" y1="{y1}" x2="{x2}" '
        f'y2="{y2}" marker-end="url(#head)"{dash}/>'
    )


def _svg_document(
    title: str, picture: Picture, axes: str, arrows: list[str], marks: list[str], texts: list[str]
) -> str:
    """The SVG document, layer by layer: bodies, points, axes, forces and couples, moment
    points, labels (``title`` already escaped)."""
    return "\n".join(
        [
            f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {WIDTH} {HEIGHT}" '
            f'width="{WIDTH}" height="{HEIGHT}" font-family="DejaVu Sans, sans-serif" '
            f'font-size="{FONT}">',
            f"<title>{title}</title>",
            '<defs><marker id="head" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" '
            'markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" '
            'fill="context-stroke"/></marker></defs>',
            '<rect width="100%" height="100%" fill="white"/>',
            '<g fill="none" stroke="#555" stroke-width="2">',
            *[s for s in picture.shapes if 'class="body"' in s],
            "</g>",
            '<g fill="#222">',
            *[s for s in picture.shapes if 'class="point"' in s],
            "</g>",
            axes,
            '<g stroke="#b03a2e" stroke-width="2.2" fill="none">',
            *arrows,
            "</g>",
            '<g stroke="#1f618d" stroke-width="1.5" fill="none">',
            *marks,
            "</g>",
            '<g fill="#111">',
            *texts,
            "</g>",
            "</svg>",
            "",
        ]
    )


def note_labels(picture: Picture, notes: list[str]) -> None:
    """What could not be drawn, one line each at the top left (kept clear by the labels)."""
    if len(notes) > MAX_NOTES:
        notes = [*notes[: MAX_NOTES - 1], f"and {len(notes) - MAX_NOTES + 1} more not drawn"]
    most = int((WIDTH - 16) / (0.6 * FONT))
    for i, note in enumerate(notes):
        text = note if len(note) <= most else note[: most - 1] + "…"
        picture.labels.append(Label(text, 8, FONT + 4 + (FONT + 4) * i, f"note {i + 1}", "note"))


def axes_svg(picture: Picture) -> str:
    """The inertial frame's x and y axes, bottom left."""
    ox, oy = 24, HEIGHT - 24
    x_axis = (ox, oy, ox + 40, oy)
    y_axis = (ox, oy, ox, oy - 40)
    picture.segments += [x_axis, y_axis]
    picture.labels.append(Label("x", ox + 44, oy + 4, "axis x"))
    picture.labels.append(Label("y", ox - 4, oy - 46, "axis y"))
    return (
        '<g class="axes" stroke="#333" stroke-width="1.5">'
        f'<line x1="{ox}" y1="{oy}" x2="{ox + 40}" y2="{oy}" marker-end="url(#head)"/>'
        f'<line x1="{ox}" y1="{oy}" x2="{ox}" y2="{oy - 40}" marker-end="url(#head)"/></g>'
    )


def couple_svg(picture: Picture, name: str, centre: tuple[float, float], sense: int) -> str:
    """A curved arrow round a body's centre, counter-clockwise for a positive moment."""
    r = 26
    start, end = (200, -40) if sense > 0 else (-40, 200)  # degrees, drawn on screen (y down)
    sx = centre[0] + r * math.cos(math.radians(start))
    sy = centre[1] - r * math.sin(math.radians(start))
    ex = centre[0] + r * math.cos(math.radians(end))
    ey = centre[1] - r * math.sin(math.radians(end))
    sweep = 1 if sense < 0 else 0
    for k in range(8):  # the arc, as segments, for label placement
        a0 = math.radians(start + (end - start) * k / 8)
        a1 = math.radians(start + (end - start) * (k + 1) / 8)
        picture.segments.append(
            (
                centre[0] + r * math.cos(a0),
                centre[1] - r * math.sin(a0),
                centre[0] + r * math.cos(a1),
                centre[1] - r * math.sin(a1),
            )
        )
    place(picture, name, (ex, ey), name)
    return (
        f'<path class="couple" data-couple="{escape(name)}" d="M{sx:.2f},{sy:.2f} '
        f'A{r},{r} 0 1,{sweep} {ex:.2f},{ey:.2f}" marker-end="url(#head)"/>'
    )


def draw_png(svg: str) -> bytes:
    """The picture as PNG (needs the ``draw`` extra: ``pip install 'fbdcheck[draw]'``)."""
    try:
        import resvg_py
    except ImportError:
        raise DrawError("PNG needs the draw extra: pip install 'fbdcheck[draw]'") from None
    return bytes(resvg_py.svg_to_bytes(svg_string=svg, zoom=2))
