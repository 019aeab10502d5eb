"""The free-body diagram drawn: the scene at one configuration, as SVG (``fbdcheck draw``).

A free-body diagram isolates each body: a scene of several bodies is drawn as one
panel per body, side by side, each with every force acting on that body — an
internal force (a pin between two bodies) on both, equal and opposite, with the same
label; ``system=True`` draws the whole system in one panel with the internal forces
left out. The state drawn satisfies the constraints (:mod:`.configuration`); bodies
are outlined as their inertia says they are (:mod:`.shapes`); every force is an arrow
at its point of application labelled with its symbol (:mod:`.labels`) — an unknown
reaction dashed, one arrow per unknown component, in its assumed sense — couples are
curved arrows, the moment point is marked and named, and each panel has its axes.
Labels sit next to their arrow's head, clear of every arrow head and other label.

Every drawn element carries ``data-`` attributes (``data-body``, ``data-force``,
``data-point`` with the point's scene coordinates ``data-x``/``data-y``/``data-z``,
an arrow's ``data-tail``/``data-head``) so tests, and anyone embedding the SVG,
can find them.

Whatever the input, the result is a well-formed SVG with finite coordinates or a
:class:`DrawError` saying why not: every text goes through :func:`fbdcheck.markup.escape`,
the configuration is evaluated in bounded precision and size (:func:`.values.number`),
positions of any scale are normalised, and drawing runs under a time limit of its own
(``PICTURE_SECONDS``).

>>> svg = draw_svg(model)  # doctest: +SKIP
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from ..deadline import OutOfTime, checkpoint, limit
from ..expressions import coordinate_symbol
from ..feedback.written import names_of
from ..markup import escape
from ..mechanics.model import CoupleModel, Model
from ..results import DiagramMark
from ..scene import ICR
from .arrows import Arrow, arrows, force_label_of, internal_arrows, order_of
from .configuration import configuration
from .context import (
    angle_svg,
    coordinate_legend,
    incline_angle,
    instant_centre,
    strings_svg,
    support_svg,
    supports,
)
from .differences import TAGS, mark_arrows
from .geometry import OBLIQUE, Canvas, Scene, positions
from .labels import Text, plain, symbol_of
from .shapes import BLOCK, body_shape, drawn_radius, particle_shape, shape_centre
from .values import _CTX, DrawError, NotDrawable, number, parse_value

__all__ = ["DrawError", "NotDrawable", "draw_png", "draw_svg", "parse_value", "FORMATS"]

WIDTH, HEIGHT, MARGIN = 640, 480, 70  # one panel: a single body, or the whole system
PANEL_WIDTH, PANEL_HEIGHT, PANEL_MARGIN = 440, 400, 56  # one of a system's panels
COLUMNS = 3
FONT = 13
HEAD = 16  # px: an arrow head's length (the marker, at the arrows' stroke width)
CLEAR = 4  # px: how far a label keeps from an arrow head
PICTURE_SECONDS = 5.0
"""Wall-clock bound on drawing one picture; past it the picture is "too expensive"."""
INK = {"difference": ' fill="#a04000"', "missing": ' fill="#c0392b"'}  # labels of a difference
FORMATS = (".svg", ".png")
"""What ``fbdcheck draw -o`` writes, by the file's extension."""


@dataclass
class Label:
    text: Text
    x: float  # pixels: the text's anchor (left end of its baseline)
    y: float
    of: str  # what it names
    kind: str = "label"  # or "note": something that could not be drawn

    @property
    def box(self) -> tuple[float, float, float, float]:
        width = 0.6 * FONT * self.text.width
        return (self.x - 1, self.y - FONT, self.x + width + 1, self.y + 3)


@dataclass
class Picture:
    """One panel, everything placed in its pixels, ready to be written as SVG."""

    width: int
    height: int
    shapes: list[str] = field(default_factory=list)
    segments: list[tuple[float, float, float, float]] = field(default_factory=list)
    heads: list[tuple[float, float, float, float]] = field(default_factory=list)  # base, tip
    labels: list[Label] = field(default_factory=list)


@dataclass
class Panel:
    """What one panel shows: a body (or the system) and the forces acting on it."""

    title: str  # the body's name; "" for a single body or the whole system
    bodies: list[str]
    arrows: list[Arrow]


def panels(model: Model, forces: list[Arrow], system: bool, internal: set[int]) -> list[Panel]:
    """One panel per body (each isolated with every force on it); one for a single body,
    or for the whole system with the forces between its bodies (``internal``) left out."""
    if len(model.bodies) == 1:
        return [Panel("", list(model.bodies), forces)]
    if system:
        return [Panel("", list(model.bodies), [a for a in forces if id(a) not in internal])]
    return [Panel(name, [name], [a for a in forces if a.body == name]) for name in model.bodies]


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


def collinear_overlap(a: tuple, b: tuple, gap: float = 3.0, least: float = 4.0) -> bool:
    """Whether two segments lie on one line (within ``gap`` px) and share more than
    ``least`` px of it: one arrow drawn over another."""
    ax, ay, bx, by = a
    length = math.hypot(bx - ax, by - ay)
    other = math.hypot(b[2] - b[0], b[3] - b[1])
    if length < 1e-9 or other < 1e-9:
        return False
    ux, uy = (bx - ax) / length, (by - ay) / length
    vx, vy = (b[2] - b[0]) / other, (b[3] - b[1]) / other
    if abs(ux * vy - uy * vx) > 1e-3 or abs((b[0] - ax) * uy - (b[1] - ay) * ux) > gap:
        return False
    lo, hi = sorted(((b[0] - ax) * ux + (b[1] - ay) * uy, (b[2] - ax) * ux + (b[3] - ay) * uy))
    return min(hi, length) - max(lo, 0.0) > least


def overlaps(a: tuple, b: tuple) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def covers_head(
    box: tuple[float, float, float, float], head: tuple[float, float, float, float]
) -> bool:
    """Whether a label's box, with CLEAR to spare, touches an arrow head (its base to tip)."""
    grown = (box[0] - CLEAR, box[1] - CLEAR, box[2] + CLEAR, box[3] + CLEAR)
    return crosses(grown, head)


def head_of(segment: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
    """An arrow's head: the last HEAD pixels of its segment (all of a shorter one)."""
    x1, y1, x2, y2 = segment
    length = math.hypot(x2 - x1, y2 - y1) or 1.0
    k = min(1.0, HEAD / length)
    return (x2 - k * (x2 - x1), y2 - k * (y2 - y1), x2, y2)


def place(picture: Picture, text: Text, near: tuple[float, float], of: str, own=None) -> None:
    """A label near a point where it crosses no arrow (but its own), covers no arrow head
    and no other label."""
    width = 0.6 * FONT * text.width
    for radius in (10, 16, 26, 40, 60, 85, 115, 150, 190):
        for angle in range(0, 360, 15):
            checkpoint()
            dx = radius * math.cos(math.radians(angle))
            dy = radius * math.sin(math.radians(angle))
            x = near[0] + dx - (width if dx < 0 else 0)
            y = near[1] + dy + (FONT if dy > 0 else 0)
            label = Label(text, round(x, 2), round(y, 2), of)
            box = label.box
            inside = box[0] >= 0 and box[2] <= picture.width
            if not (inside and box[1] >= 0 and box[3] <= picture.height):
                continue
            if any(crosses(box, s) for s in picture.segments if s is not own):
                continue
            if any(covers_head(box, h) for h in picture.heads):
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
    system: bool = False,
    differences: Sequence[DiagramMark] = (),
) -> str:
    """The scene's free-body diagram as a self-contained SVG document: a panel per body,
    or with ``system`` the whole system in one; with ``differences`` (a comparison with
    a key) the picture of what differs (:mod:`.differences`).

    ``at`` maps coordinates and given symbols to numbers (or their text, read exactly).
    Drawing takes at most ``seconds``: past that the picture is "too expensive", a
    :class:`DrawError` like every other reason a picture cannot be drawn. An outer
    deadline (the file's) passing is not turned into one: it reaches its owner.
    """
    mine = None
    try:
        with limit(seconds, "the picture") as mine:
            return _draw(model, at, system, differences)
    except OutOfTime as exc:
        if mine is None or exc.deadline is not mine:
            raise
        raise DrawError(f"the picture is too expensive to draw ({exc})") from None
    except RecursionError:
        raise DrawError("the scene is nested too deeply to draw") from None


def _draw(
    model: Model,
    at: Mapping[str, float | str] | None,
    system: bool,
    differences: Sequence[DiagramMark],
) -> str:
    """The SVG at the configuration ``at``: every panel placed, then written out."""
    notes: list[str] = []
    values = configuration(model, at, notes)
    scene = positions(model, values)
    forces = arrows(model, values, scene, notes)
    forces = mark_arrows(forces, differences, values, scene, notes, model)
    internal = internal_arrows(forces)
    shown = panels(model, forces, system, internal)
    single = len(shown) == 1
    size = (WIDTH, HEIGHT, MARGIN) if single else (PANEL_WIDTH, PANEL_HEIGHT, PANEL_MARGIN)
    reach = 0.35 * scene.extent
    senses = _couple_senses(model, values, notes)
    owns = [_points_of(model, p) for p in shown]
    canvases = [
        _fitted_canvas(model, p, own, scene, reach, size, values)
        for p, own in zip(shown, owns, strict=True)
    ]
    scale = min(c.scale for c in canvases)  # one scale: the panels' arrows compare
    for c in canvases:
        c.scale = scale
    groups = [
        _panel(
            model,
            p,
            View(values, scene, canvas, reach, own, internal),
            senses,
            notes if k == 0 else [],
        )
        for k, (p, canvas, own) in enumerate(zip(shown, canvases, owns, strict=True))
    ]
    columns = min(len(groups), COLUMNS)
    rows = -(-len(groups) // columns)
    width, height = size[0] * columns, size[1] * rows
    placed = []
    for k, (panel, body) in enumerate(zip(shown, groups, strict=True)):
        ox, oy = size[0] * (k % columns), size[1] * (k // columns)
        who = escape(panel.title or "system" if len(model.bodies) > 1 else panel.bodies[0])
        placed.append(
            f'<g class="panel" data-body="{who}" transform="translate({ox},{oy})">{body}</g>'
        )
    title = escape(model.scene.title or "free-body diagram")
    state = ";".join(
        f"{q}={_CTX.nstr(values[coordinate_symbol(q)], 12)}" for q in model.coordinates
    )
    return _svg_document(title, width, height, placed, escape(state))


@dataclass
class View:
    """How one panel sees the scene: the values, positions and its canvas."""

    values: dict
    scene: Scene
    canvas: Canvas
    reach: float
    own: list[str]  # the points it shows
    internal: set[int]  # the ids of the arrows of forces between two of the system's bodies


def _panel(
    model: Model,
    panel: Panel,
    view: View,
    senses: list[tuple[CoupleModel, int]],
    notes: list[str],
) -> str:
    """One panel's SVG: its bodies, their points, the forces on them, couples, moment
    points, axes and labels, in the panel's own pixels; ``notes`` at its top left."""
    values, scene, canvas, reach, own = view.values, view.scene, view.canvas, view.reach, view.own
    pos = scene.pos
    declared = names_of(model.scene)  # a point or body labelled as declared: Ω, not Omega
    picture = Picture(canvas.width, canvas.height)
    for name in panel.bodies:
        picture.shapes.append(
            body_shape(model, name, values, canvas, scene, points_of(model, name))
        )
    if panel.title:
        shown = declared.get(panel.title, panel.title)
        title = Label(plain(shown), 8, FONT + 4, f"body {panel.title}", "title")
        picture.labels.append(title)
    note_labels(picture, notes, 1 if panel.title else 0)
    drawn = _arrow_segments(panel.arrows, canvas, reach, picture)
    picture.shapes += _context(model, panel, view, drawn, picture)
    points = [_point_svg(name, canvas(pos[name]), scene.raw[name]) for name in sorted(own)]
    axes = axes_svg(picture, model.dimension)
    couples = [
        couple_svg(
            picture, c.name, canvas(pos[model.bodies[c.body].center]), sense, couple_label(model, c)
        )
        for c, sense in senses
        if c.body in panel.bodies
    ]
    marks = _moment_marks(model, panel, view, picture)
    lines = [_force_line(a, segment) for a, segment in drawn]
    for a, segment in drawn:
        place(picture, a.label, (segment[2], segment[3]), a.name, segment)
        if a.difference == "missing":
            picture.labels[-1].kind = "missing"
    lines += [mark for a, segment in drawn for mark in _difference(a, segment, canvas, picture)]
    for name in sorted(own):
        place(picture, plain(declared.get(name, name)), canvas(pos[name]), f"point {name}")
    return _layers(picture, points, axes, lines + couples, marks)


def _layers(
    picture: Picture, points: list[str], axes: str, arrows: list[str], marks: list[str]
) -> str:
    """A panel's SVG, layer by layer: bodies, points, axes, forces and couples, moment
    points, labels."""
    texts = [
        f'<text class="{lb.kind}" data-of="{escape(lb.of)}" data-label="{escape(lb.text.plain)}" '
        f'x="{lb.x}" y="{lb.y}"{INK.get(lb.kind, "")}>{lb.text.svg()}</text>'
        for lb in picture.labels
    ]
    return "\n".join(
        [
            '<g fill="none" stroke="#555" stroke-width="2">',
            *picture.shapes,
            "</g>",
            '<g fill="#222">',
            *points,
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
        ]
    )


def _context(
    model: Model,
    panel: Panel,
    view: View,
    drawn: list[tuple[Arrow, tuple[float, float, float, float]]],
    picture: Picture,
) -> list[str]:
    """The supports, the coordinates' senses and an incline's angle (:mod:`.context`),
    their lines kept clear by the labels placed after them."""
    canvas, pos = view.canvas, view.scene.pos

    def centre_of(body: str) -> tuple[float, float]:
        return canvas(pos[model.bodies[body].center])

    out: list[str] = []
    normals: dict[str, tuple[float, float]] = {}

    def under(body: str) -> float:  # a block's surface is under the block, not at its centre
        block = model.bodies[body].is_particle and particle_shape(model, body) == "block"
        return BLOCK / 2 if block else 0.0

    found = supports(
        [a for a, _ in drawn],
        [s for _, s in drawn],
        view.internal,
        centre_of,
        under,
        model.dimension == 3,
    )
    for kind, body, at, normal in found:
        out.append(support_svg(kind, at, normal))
        tx, ty = -normal[1], normal[0]
        picture.segments.append(
            (at[0] - 35 * tx, at[1] - 35 * ty, at[0] + 35 * tx, at[1] + 35 * ty)
        )
        if kind == "surface":
            normals.setdefault(body, normal)
    if not panel.title:  # the whole system (or one body): its strings as they run
        out += strings_svg(model, canvas, pos)
    legend, names = coordinate_legend(model, panel.bodies, view.values, picture.width)
    out += legend
    for q, x, y in names:
        picture.labels.append(Label(symbol_of(q), x, y, f"coordinate {q}", "coordinate"))
    for a, normal, name in incline_angle(model, [a for a, _ in drawn], normals):
        marked = angle_svg(centre_of(a.body), (a.direction[0], -a.direction[1]), normal, name)
        if marked is not None:
            out.append(marked[0])
            place(picture, symbol_of(name), marked[1], f"angle {name}")
    return out


def points_of(model: Model, body: str) -> list[str]:
    """A body's own points but its centre: where its forces act, its moment point."""
    names = {f.at for f in model.forces if f.body == body}
    moment = model.moment_points.get(body)
    if moment is not None and moment.text in model.points:
        names.add(moment.text)
    return sorted(names - {model.bodies[body].center})


def _points_of(model: Model, panel: Panel) -> list[str]:
    """The points a panel shows: its bodies' centres, where its forces act, its moment
    points (every point for the whole system)."""
    if not panel.title:
        return sorted(model.points)
    names = {model.bodies[b].center for b in panel.bodies}
    names |= {a.at for a in panel.arrows if a.at in model.points}  # a ghost's may be the key's
    names |= {
        n.text
        for b, n in model.moment_points.items()
        if b in panel.bodies and n.text in model.points
    }
    return sorted(names)


def _point_svg(name: str, xy: tuple[float, float], raw: tuple[float, ...]) -> str:
    """A point's dot, with its scene coordinates."""
    where = " ".join(f'data-{axis}="{v:.12g}"' for axis, v in zip("xyz", raw, strict=False))
    return (
        f'<circle class="point" data-point="{escape(name)}" {where} cx="{xy[0]}" cy="{xy[1]}" '
        'r="2.5"/>'
    )


def _fitted_canvas(
    model: Model,
    panel: Panel,
    own: list[str],
    scene: Scene,
    reach: float,
    size: tuple[int, int, int],
    values: dict,
) -> Canvas:
    """The canvas that holds the panel's points, and each round body's rim, with
    ``reach`` to spare."""
    pos = scene.pos
    outline = [pos[p] for p in own]
    for name in panel.bodies:  # a round body reaches beyond its points
        body = model.bodies[name]
        c = pos[shape_centre(body)]
        r = max((math.dist(c, a.start) for a in panel.arrows if a.body == name), default=0.0)
        found = drawn_radius(body, values, scene)
        if found is not None:
            r = max(r, found[1])
        outline += [(c[0] - r, c[1] - r), (c[0] + r, c[1] + r)]
    return Canvas(outline, reach, *size)


def _arrow_segments(
    forces: list[Arrow], canvas: Canvas, reach: float, picture: Picture
) -> list[tuple[Arrow, tuple[float, float, float, float]]]:
    """Each arrow's segment in pixels (kept in ``picture`` for label placement, with its
    head); arrows along the same line from the same point are set side by side, 8 px apart."""
    drawn: list[tuple[Arrow, tuple[float, float, float, float]]] = []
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
        for _ in range(3):  # one on another's line (a weight down onto a normal force up)
            if not any(collinear_overlap(segment, other) for _, other in drawn):
                break
            dx, dy = -a.direction[1] * 8, -a.direction[0] * 8
            segment = (
                round(segment[0] + dx, 2),
                round(segment[1] + dy, 2),
                round(segment[2] + dx, 2),
                round(segment[3] + dy, 2),
            )
        picture.segments.append(segment)
        picture.heads.append(head_of(segment))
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


def _moment_marks(model: Model, panel: Panel, view: View, picture: Picture) -> list[str]:
    """A crossed circle at each of the panel's bodies' moment point (named by the point's
    own label; the instantaneous centre, found at the drawn state, labelled ICR)."""
    canvas, scene = view.canvas, view.scene
    marks = []
    for body, node in model.moment_points.items():
        if body not in panel.bodies:
            continue
        if node.text == ICR:
            found = instant_centre(model, body, view.values)
            if found is None:
                continue
            x, y = canvas(scene.placed(found))
            place(picture, plain(ICR), (x, y), f"moment point {body}")
        elif node.text in scene.pos:
            x, y = canvas(scene.pos[node.text])
        else:
            continue
        marks.append(
            f'<g class="moment-point" data-body="{escape(body)}" '
            f'data-point="{escape(node.text)}"><circle cx="{x}" cy="{y}" r="7"/>'
            f'<line x1="{x - 7}" y1="{y}" x2="{x + 7}" y2="{y}"/>'
            f'<line x1="{x}" y1="{y - 7}" x2="{x}" y2="{y + 7}"/></g>'
        )
    return marks


def _difference(
    a: Arrow, segment: tuple[float, float, float, float], canvas: Canvas, picture: Picture
) -> list[str]:
    """What marks an arrow that differs from the key: an extra one struck through, a
    misplaced one with a dotted arrow to the key's point, a tag saying how it differs."""
    if not a.difference or a.difference == "missing":
        return []
    x1, y1, x2, y2 = segment
    mx, my = (x1 + x2) / 2, (y1 + y2) / 2
    out = []
    if a.difference == "extra":  # struck through: a cross on its middle
        out.append(
            f'<path class="struck" data-force="{escape(a.name)}" stroke="#7b241c" '
            f'd="M{mx - 7:.2f},{my - 7:.2f} L{mx + 7:.2f},{my + 7:.2f} '
            f'M{mx - 7:.2f},{my + 7:.2f} L{mx + 7:.2f},{my - 7:.2f}"/>'
        )
    if a.difference == "misplaced" and a.moved_to is not None:
        tx, ty = canvas(a.moved_to)
        picture.segments.append((x1, y1, tx, ty))
        out.append(
            f'<line class="moved" data-force="{escape(a.name)}" x1="{x1}" y1="{y1}" x2="{tx}" '
            f'y2="{ty}" stroke="#7b241c" stroke-dasharray="2 3" marker-end="url(#head)"/>'
        )
    tag = TAGS.get(a.difference) or (f"belongs at {a.belongs}" if a.belongs else "misplaced")
    place(picture, plain(tag), (mx, my), f"difference {a.name}", segment)
    picture.labels[-1].kind = "difference"
    return out


def _force_line(a: Arrow, segment: tuple[float, float, float, float]) -> str:
    """One force's arrow: dashed for an unknown reaction, a pale ghost for one missing
    (``--key``); its tail and head in pixels."""
    x1, y1, x2, y2 = segment
    dash = ' stroke-dasharray="6 4"' if a.kind == "unknown" else ""
    if a.difference:
        dash += f' data-difference="{a.difference}"'
    if a.difference == "missing":
        dash += ' stroke="#e74c3c" stroke-opacity="0.45" stroke-dasharray="3 3"'
    return (
        f'<line class="force" data-force="{escape(a.name)}" data-body="{escape(a.body)}" '
        f'data-at="{escape(a.at)}" data-label="{escape(a.label.plain)}" '
        f'data-unknown="{str(a.kind == "unknown").lower()}" data-tail="{x1},{y1}" '
        f'data-head="{x2},{y2}" data-direction="{a.direction[0]:.9g},{a.direction[1]:.9g}" '
        f'x1="{x1}" y1="{y1}" x2="{x2}" y2="{y2}" marker-end="url(#head)"{dash}/>'
    )


def _svg_document(title: str, width: int, height: int, panels: list[str], state: str) -> str:
    """The SVG document of the panels, with the coordinates drawn at (``data-state``; the
    texts already escaped)."""
    return "\n".join(
        [
            f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {width} {height}" '
            f'width="{width}" height="{height}" font-family="DejaVu Sans, sans-serif" '
            f'font-size="{FONT}" data-state="{state}">',
            f"<title>{title}</title>",
            '<defs><marker id="head" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" '
            'markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" '
            'fill="context-stroke"/></marker></defs>',
            '<rect width="100%" height="100%" fill="white"/>',
            *panels,
            "</svg>",
            "",
        ]
    )


MAX_NOTES = 5


def note_labels(picture: Picture, notes: list[str], skip: int = 0) -> None:
    """What could not be drawn, one line each at the top left (kept clear by the labels),
    below ``skip`` lines (the panel's title)."""
    if len(notes) > MAX_NOTES:
        notes = [*notes[: MAX_NOTES - 1], f"and {len(notes) - MAX_NOTES + 1} more not drawn"]
    most = int((picture.width - 16) / (0.6 * FONT))
    for i, note in enumerate(notes, start=skip):
        text = note if len(note) <= most else note[: most - 1] + "…"
        y = FONT + 4 + (FONT + 4) * i
        picture.labels.append(Label(plain(text), 8, y, f"note {i - skip + 1}", "note"))


def axes_svg(picture: Picture, dimension: int = 2) -> str:
    """The inertial frame's axes, bottom left: x and y, or in 3D x, y and z as the oblique
    view draws them (x right, z up, y receding into the page: a right-handed frame)."""
    ox, oy = 40, picture.height - 30
    ends = {"x": (40.0, 0.0), "y": (0.0, 40.0)}
    if dimension == 3:
        ends = {"x": (40.0, 0.0), "y": (40.0 * OBLIQUE[0], 40.0 * OBLIQUE[1]), "z": (0.0, 40.0)}
    lines = []
    for axis, (dx, dy) in ends.items():
        end = (ox + dx, oy - dy)
        picture.segments.append((ox, oy, end[0], end[1]))
        picture.heads.append(head_of((ox, oy, end[0], end[1])))
        lx = end[0] + (4 if dx > 0 else -12 if dx < 0 else -4)
        ly = end[1] + (4 if dy == 0 else -6 if dy > 0 else 14)
        picture.labels.append(Label(plain(axis), round(lx, 2), round(ly, 2), f"axis {axis}"))
        lines.append(
            f'<line data-axis="{axis}" x1="{ox}" y1="{oy}" x2="{end[0]:.2f}" y2="{end[1]:.2f}" '
            'marker-end="url(#head)"/>'
        )
    return '<g class="axes" stroke="#333" stroke-width="1.5">' + "".join(lines) + "</g>"


def couple_label(model: Model, c: CoupleModel) -> Text:
    """A couple's symbol: its moment (``τ``), else its name."""
    moment = c.moment if isinstance(c.moment, tuple) else (c.moment,)
    return force_label_of(moment, order_of(model)) or symbol_of(c.name)


def couple_svg(
    picture: Picture, name: str, centre: tuple[float, float], sense: int, label: Text | None = None
) -> str:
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
    picture.heads.append((ex, ey, ex, ey))
    place(picture, label or symbol_of(name), (ex, ey), name)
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
