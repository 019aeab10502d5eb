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

>>> svg = draw_svg(model)  # doctest: +SKIP
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from xml.sax.saxutils import escape

import sympy

from .expressions import TIME, as_expr, coordinate_symbol
from .mechanics.model import Model

WIDTH, HEIGHT, MARGIN = 640, 480, 70
FONT = 13
ANGLE_DEFAULT = 0.5  # rad, for a coordinate or given in rad without a value
LENGTH_DEFAULT = 1.0


class DrawError(ValueError):
    pass


@dataclass
class Arrow:
    kind: str  # "force" or "unknown"
    name: str
    at: str
    start: tuple[float, float]  # scene coordinates
    direction: tuple[float, float]  # unit
    weight: float  # relative magnitude, 0..1


@dataclass
class Label:
    text: str
    x: float  # pixels: the text's anchor (left end of its baseline)
    y: float
    of: str  # what it names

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


def configuration(model: Model, at: dict[str, float] | None = None) -> dict[sympy.Symbol, float]:
    """Numbers for every symbol: ``at`` (``theta=0.3``), the instant, given values, else
    defaults (0.5 rad for angles, 1 for lengths and other constants)."""
    values: dict[sympy.Symbol, float] = {sympy.Symbol(TIME, real=True): 0.0}
    scene = model.scene
    for name, symbol in model.given.items():
        unit = scene.given[name].unit
        if symbol in model.given_values:
            values[symbol] = float(model.given_values[symbol])
        else:
            values[symbol] = ANGLE_DEFAULT if unit is not None and unit.text == "rad" else 1.0
    for name, c in scene.coordinates.items():
        angle = c.unit is not None and c.unit.text == "rad"
        values[coordinate_symbol(name)] = ANGLE_DEFAULT if angle else LENGTH_DEFAULT
        for order in (1, 2):
            values[coordinate_symbol(name, order)] = 0.0
    for symbol, value in model.instant.items():
        values[symbol] = float(value.xreplace(values))
    stated = {k: float(v.text) for k, v in scene.draw.items()}
    for key, value in {**stated, **(at or {})}.items():
        symbol = coordinate_symbol(key) if key in scene.coordinates else None
        symbol = symbol or model.given.get(key)
        if symbol is None:
            raise DrawError(f"--at {key}=…: {key!r} is not a coordinate or a given symbol")
        values[symbol] = value
    for u in model.unknowns:
        values[u] = 0.0
    return values


def number(expr: sympy.Expr, values: dict) -> float:
    """An expression's value at the configuration (values are floats)."""
    numbers = {k: sympy.Float(v) for k, v in values.items()}
    value = as_expr(expr).xreplace(numbers)
    try:
        return float(value.evalf() if isinstance(value, sympy.Basic) else value)
    except TypeError:
        raise DrawError(f"cannot evaluate {expr} at the drawn configuration") from None


def project(v: tuple[float, ...]) -> tuple[float, float]:
    """Planar: as it is. 3D: an oblique view — x to the right, z up, y receding."""
    if len(v) == 2:
        return v[0], v[1]
    return v[0] - 0.45 * v[1], v[2] - 0.3 * v[1]


def arrows(model: Model, values: dict) -> list[Arrow]:
    """One arrow per force; a force with unknowns: one dashed arrow per unknown component."""
    out = []
    for f in model.forces:
        start = project(tuple(number(c, values) for c in model.points[f.at]))
        unknowns = [
            u for u in model.unknowns if any(u in as_expr(c).free_symbols for c in f.vector)
        ]
        parts = [("force", f.name, tuple(number(c, values) for c in f.vector))]
        if unknowns:
            parts = []
            for u in unknowns:
                one = {**values, u: 1.0}
                d = tuple(number(c, one) - number(c, values) for c in f.vector)
                name = f"{f.name} ({u})" if len(unknowns) > 1 else f.name
                parts.append(("unknown", name, d))
        for kind, name, vec in parts:
            x, y = project(vec)
            size = math.hypot(x, y)
            if size < 1e-12:
                continue
            out.append(Arrow(kind, name, f.at, start, (x / size, y / size), size))
    known = [a.weight for a in out if a.kind == "force"] or [1.0]
    biggest = max(known)
    for a in out:
        a.weight = a.weight / biggest if a.kind == "force" and biggest else 1.0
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

    def __call__(self, p: tuple[float, float]) -> tuple[float, float]:
        return (
            round(WIDTH / 2 + (p[0] - self.cx) * self.scale, 2),
            round(HEIGHT / 2 - (p[1] - self.cy) * self.scale, 2),
        )


def body_shape(model: Model, name: str, values: dict, canvas: Canvas, pos: dict) -> str:
    """A body's outline: a dot, a circle, a bar or a polygon."""
    body = model.bodies[name]
    center = pos[body.center]
    if body.is_particle:
        x, y = canvas(center)
        return f'<circle class="body" data-body="{escape(name)}" cx="{x}" cy="{y}" r="6"/>'
    at = {f.at for f in model.forces if f.body == name}
    own = [pos[p] for p in sorted(at) if pos[p] != center]
    far = max((math.dist(center, p) for p in own), default=0.0)
    inertia = number(body.inertia, values) if body.inertia is not None else 0.0
    mass = number(body.mass, values)
    if far > 0 and mass > 0 and inertia / (mass * far * far) >= 0.45:  # disk or hoop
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


def place(picture: Picture, text: str, near: tuple[float, float], of: str, own=None) -> None:  # noqa: ANN001
    """A label near a point where it crosses no arrow (but its own) and no other label."""
    width = 0.6 * FONT * len(text)
    for radius in (8, 16, 26, 40, 60, 85, 115, 150, 190):
        for angle in range(0, 360, 15):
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


def draw_svg(model: Model, at: dict[str, float] | None = None) -> str:
    """The scene's free-body diagram as a self-contained SVG document."""
    values = configuration(model, at)
    pos = {name: project(tuple(number(c, values) for c in p)) for name, p in model.points.items()}
    forces = arrows(model, values)
    extent = max((math.dist(a, b) for a in pos.values() for b in pos.values()), default=0.0) or 1.0
    reach = 0.35 * extent
    outline = list(pos.values())
    for name, body in model.bodies.items():  # a round body reaches beyond its points
        c = pos[body.center]
        r = max((math.dist(c, pos[f.at]) for f in model.forces if f.body == name), default=0.0)
        outline += [(c[0] - r, c[1] - r), (c[0] + r, c[1] + r)]
    canvas = Canvas(outline, reach)
    picture = Picture()
    for name in model.bodies:
        picture.shapes.append(body_shape(model, name, values, canvas, pos))
    drawn = []
    seen: dict[tuple, int] = {}
    for a in forces:
        length = reach * (0.55 + 0.45 * a.weight)
        s = canvas(a.start)
        e = canvas((a.start[0] + length * a.direction[0], a.start[1] + length * a.direction[1]))
        # arrows along the same line from the same point are set side by side, 8 px apart
        same = (a.at, round(a.direction[0], 3), round(a.direction[1], 3))
        k = seen[same] = seen.get(same, -1) + 1
        nx, ny = -a.direction[1] * 8 * k, -a.direction[0] * 8 * k  # perpendicular, in pixels
        s, e = (s[0] + nx, s[1] + ny), (e[0] + nx, e[1] + ny)
        segment = (round(s[0], 2), round(s[1], 2), round(e[0], 2), round(e[1], 2))
        picture.segments.append(segment)
        drawn.append((a, segment))
    for name, p in sorted(pos.items()):
        x, y = canvas(p)
        picture.shapes.append(
            f'<circle class="point" data-point="{escape(name)}" cx="{x}" cy="{y}" r="2.5"/>'
        )
    axes = axes_svg(picture)
    couples = []
    for c in model.couples:
        centre = canvas(pos[model.bodies[c.body].center])
        value = c.moment if not isinstance(c.moment, tuple) else c.moment[-1]
        sense = 1 if number(value, {**values, **{u: 1.0 for u in model.unknowns}}) >= 0 else -1
        couples.append(couple_svg(picture, c.name, centre, sense))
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
    lines = []
    for a, (x1, y1, x2, y2) in drawn:
        dash = ' stroke-dasharray="6 4"' if a.kind == "unknown" else ""
        lines.append(
            f'<line class="force" data-force="{escape(a.name)}" data-at="{escape(a.at)}" '
            f'data-unknown="{str(a.kind == "unknown").lower()}" x1="{x1}" y1="{y1}" x2="{x2}" '
            f'y2="{y2}" marker-end="url(#head)"{dash}/>'
        )
    for a, segment in drawn:
        place(picture, a.name, (segment[2], segment[3]), a.name, segment)
    for name, p in sorted(pos.items()):
        place(picture, name, canvas(p), f"point {name}")
    texts = [
        f'<text class="label" data-of="{escape(lb.of)}" x="{lb.x}" y="{lb.y}">'
        f"{escape(lb.text)}</text>"
        for lb in picture.labels
    ]
    title = escape(model.scene.title or "free-body diagram")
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
            *lines,
            *couples,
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
