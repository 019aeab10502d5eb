"""What a teacher draws around a free-body diagram: the supports under the reactions,
the coordinates' positive senses and the angle of an incline.

- A **support** where reactions from outside the system act (none between two of its
  bodies): one reaction drawn in components (``[Ox, Oy]``) is a pin — a circle on a
  hatched base on the side away from the body; otherwise (a normal force, with friction
  or not) a surface, a hatched line through the point across the reaction that pushes
  the body, hatched on the far side; in 3D the floor under the point. Only a reaction
  that a support gives is drawn so (named or labelled as one: a normal, a pin, an axle,
  ``N``, ``Ox``); a push by a hand, a load and a string's pull have none.
- The **coordinates**, top right: a translation as a short arrow in the direction the
  body's centre moves as it grows, a rotation as a curved arrow in the sense the body
  turns (counter-clockwise for a body angle that grows with it).
- An **incline**: when a body's weight is not along its surface's normal, the angle
  between them is marked at the centre and named by the angle in the weight (β).
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence

import sympy

from ..expressions import as_expr, coordinate_symbol
from ..markup import escape
from ..mechanics.model import Model
from ..mechanics.symbols import TIME_SYMBOL
from .arrows import Arrow
from .values import _CTX, NotDrawable, _checked, number

STRING = re.compile(r"string|strand|rope|cable|cord|tension|^T\d*\b", re.I)
"""A force (or its label) that pulls along a string, not a support's push."""
SUPPORT = re.compile(
    r"normal|reaction|pin|hinge|axle|bearing|joint|support|roller|floor|ground|wall|track|"
    r"table|surface|incline|contact|tip|pivot|^N|^[A-Z]_?[xyz]$",
    re.I,
)
"""A force (or its label) a support gives: what a push by a hand or a load is not."""
FRICTION = re.compile(r"friction|^F$|^F_|μ|mu", re.I)
GROUND = 70  # px: a surface's length
HATCH = 8  # px between hatch strokes
INK = 'stroke="#444" stroke-width="1.5" fill="none"'


def supports(
    arrows: Sequence[Arrow],
    segments: Sequence[tuple[float, float, float, float]],
    internal: set[int],
    centre_of,
    under=lambda body: 0.0,
    spatial: bool = False,
) -> list[tuple[str, str, tuple[float, float], tuple[float, float]]]:
    """Each support of a panel: its kind ("pin" or "surface"), the body, its point in
    pixels and the unit normal (pixels, pointing towards the body); a surface lies
    ``under(body)`` pixels beyond the point (the half-size of a block drawn there)."""
    found = []
    at_points: dict[str, list[tuple[Arrow, tuple]]] = {}
    for a, s in zip(arrows, segments, strict=True):
        pulls = STRING.search(a.force) or STRING.search(a.label.plain)
        supported = SUPPORT.search(a.force) or SUPPORT.search(a.label.plain)
        if a.kind == "unknown" and id(a) not in internal and not a.difference:
            if supported and not pulls:
                at_points.setdefault(a.at, []).append((a, s))
    for here in at_points.values():
        tail = (here[0][1][0], here[0][1][1])
        body = here[0][0].body
        cx, cy = centre_of(body)
        towards = _unit((cx - tail[0], cy - tail[1]))
        dirs = [_unit((s[2] - s[0], s[3] - s[1])) for _, s in here]
        if spatial:  # 3D: the floor under the point (a top's tip, a coin's contact)
            found.append(("surface", body, tail, (0.0, -1.0)))
            continue
        names = [a.force for a, _ in here]
        components = len(set(names)) < len(names)  # one force in components: a pin's
        if components and any(abs(_cross(d, dirs[0])) > 0.1 for d in dirs[1:]):
            away = (-towards[0], -towards[1]) if any(towards) else (0.0, 1.0)
            snapped = _snapped(away)  # a pin's base is fixed: below, above or beside it
            found.append(("pin", body, tail, (-snapped[0], -snapped[1])))
            continue
        scores = [_pushes(a, d, towards) for (a, _), d in zip(here, dirs, strict=True)]
        normal = dirs[scores.index(max(scores))]
        push = normal[0] * towards[0] + normal[1] * towards[1]
        if any(towards) and push < 0.2:  # it pulls the body away, or acts along it: no push
            continue
        depth = under(body)
        found.append(
            ("surface", body, (tail[0] - depth * normal[0], tail[1] - depth * normal[1]), normal)
        )
    return found


def support_svg(kind: str, at: tuple[float, float], normal: tuple[float, float]) -> str:
    """A pin (circle, triangle, hatched base) or a surface (hatched line) at ``at``; the
    hatching is on the side away from ``normal``."""
    nx, ny = normal
    tx, ty = -ny, nx  # along the surface
    x, y = at
    parts = []
    if kind == "pin":
        base = (x - 22 * nx, y - 22 * ny)
        left = (base[0] - 12 * tx, base[1] - 12 * ty)
        right = (base[0] + 12 * tx, base[1] + 12 * ty)
        parts.append(f'<circle cx="{x:.2f}" cy="{y:.2f}" r="5"/>')
        parts.append(
            f'<path d="M{x - 4 * nx:.2f},{y - 4 * ny:.2f} L{left[0]:.2f},{left[1]:.2f} '
            f'L{right[0]:.2f},{right[1]:.2f} z"/>'
        )
        x, y, half = base[0], base[1], 20.0
    else:
        half = GROUND / 2
    a = (x - half * tx, y - half * ty)
    b = (x + half * tx, y + half * ty)
    parts.append(f'<line x1="{a[0]:.2f}" y1="{a[1]:.2f}" x2="{b[0]:.2f}" y2="{b[1]:.2f}"/>')
    steps = int(2 * half // HATCH)
    hatch = []
    for k in range(steps + 1):
        px, py = a[0] + k * HATCH * tx, a[1] + k * HATCH * ty
        qx, qy = px - 7 * nx - 5 * tx, py - 7 * ny - 5 * ty
        hatch.append(f"M{px:.2f},{py:.2f} L{qx:.2f},{qy:.2f}")
    parts.append(f'<path d="{" ".join(hatch)}"/>')
    return (
        f'<g class="support" data-kind="{kind}" data-normal="{nx:.6g},{-ny:.6g}" {INK}>'
        + "".join(parts)
        + "</g>"
    )


def coordinate_legend(
    model: Model, bodies: Sequence[str], values: dict, width: int
) -> tuple[list[str], list[tuple[str, float, float]]]:
    """The panel's coordinates, top right: the SVG, and each label (text, x, y) to place."""
    shown: list[str] = []
    labels: list[tuple[str, float, float]] = []
    row = 0
    for q in model.coordinates:
        sense = _sense(model, bodies, q, values)
        if sense is None:
            continue
        x, y = width - 70, 24 + 26 * row
        row += 1
        if sense[0] == "turn":
            sweep = 0 if sense[1] > 0 else 1
            start, end = (x - 8, y + 8), (x + 8, y + 8)
            path = f"M{start[0]},{start[1]} A11,11 0 1,{sweep} {end[0]},{end[1]}"
            turn = "counter-clockwise" if sense[1] > 0 else "clockwise"
            shown.append(
                f'<path class="coordinate" data-coordinate="{escape(q)}" data-sense="{turn}" '
                f'd="{path}" marker-end="url(#head)"/>'
            )
        else:
            dx, dy = sense[1]
            shown.append(
                f'<line class="coordinate" data-coordinate="{escape(q)}" '
                f'data-direction="{dx:.6g},{-dy:.6g}" x1="{x - 14 * dx:.2f}" '
                f'y1="{y - 14 * dy:.2f}" x2="{x + 14 * dx:.2f}" y2="{y + 14 * dy:.2f}" '
                'marker-end="url(#head)"/>'
            )
        labels.append((q, x + 22, y + 5))
    return shown, labels


def _sense(model: Model, bodies: Sequence[str], q: str, values: dict):
    """How the panel's bodies move as ``q`` grows: ("turn", ±1), ("move", unit in pixels)
    or None (they do not)."""
    symbol = coordinate_symbol(q)
    for name in bodies:
        body = model.bodies[name]
        if body.angle is not None and symbol in as_expr(body.angle).free_symbols:
            try:
                rate = number(sympy.diff(body.angle, symbol), values)
            except NotDrawable:
                continue
            if rate:
                return ("turn", 1 if rate > 0 else -1)
    for name in bodies:
        centre = model.points[model.bodies[name].center]
        if not any(symbol in as_expr(c).free_symbols for c in centre):
            continue
        try:
            rates = [float(number(sympy.diff(c, symbol), values)) for c in centre]
        except NotDrawable:
            continue
        from .geometry import project

        px, py = (float(v) for v in project(tuple(rates)))
        if px or py:
            d = _unit((px, -py))  # pixels: y down
            return ("move", d)
    return None


def incline_angle(model: Model, arrows: Sequence[Arrow], normals: dict[str, tuple]):
    """The weight arrows not along their body's surface normal, with the angle's name:
    (arrow, the normal in pixels, the name) each."""
    out = []
    for a in arrows:
        if a.kind != "force" or a.body not in normals:
            continue
        force = next((f for f in model.forces if f.name == a.force), None)
        if force is None or force.kind != "weight" and not a.force.startswith("weight"):
            continue
        angles = sorted(
            n
            for n, s in model.given.items()
            if any(s in as_expr(c).free_symbols for c in force.vector) and _is_angle(model, n)
        )
        if len(angles) == 1:
            out.append((a, normals[a.body], angles[0]))
    return out


def angle_svg(centre: tuple[float, float], weight: tuple[float, float], normal, name: str):
    """An arc at ``centre`` from the inward normal's opposite to the weight's direction
    (pixels), and where its label goes."""
    down = (-normal[0], -normal[1])
    a0, a1 = math.atan2(down[1], down[0]), math.atan2(weight[1], weight[0])
    if abs(a1 - a0) < 0.02:
        return None
    r = 34
    s = (centre[0] + r * math.cos(a0), centre[1] + r * math.sin(a0))
    e = (centre[0] + r * math.cos(a1), centre[1] + r * math.sin(a1))
    sweep = 1 if math.sin(a1 - a0) > 0 else 0
    guide = f"M{centre[0]:.2f},{centre[1]:.2f} L{centre[0] + 1.3 * r * down[0]:.2f}," + (
        f"{centre[1] + 1.3 * r * down[1]:.2f}"
    )
    svg = (
        f'<g class="angle" data-angle="{escape(name)}" {INK}><path d="{guide}" '
        f'stroke-dasharray="3 3"/><path d="M{s[0]:.2f},{s[1]:.2f} A{r},{r} 0 0,{sweep} '
        f'{e[0]:.2f},{e[1]:.2f}"/></g>'
    )
    mid = (a0 + a1) / 2
    return svg, (centre[0] + (r + 10) * math.cos(mid), centre[1] + (r + 10) * math.sin(mid))


def _is_angle(model: Model, name: str) -> bool:
    unit = model.scene.given[name].unit
    return unit is not None and unit.text == "rad"


def _pushes(a: Arrow, d: tuple[float, float], towards: tuple[float, float]) -> float:
    """How much an arrow looks like a support's normal push (friction never does)."""
    friction = FRICTION.search(a.force) or FRICTION.search(a.label.plain)
    return abs(d[0] * towards[0] + d[1] * towards[1]) - (2.0 if friction else 0.0)


def _snapped(v: tuple[float, float]) -> tuple[float, float]:
    """The one of down, up, left and right (pixels) closest to ``v``."""
    return max(
        ((0.0, 1.0), (0.0, -1.0), (-1.0, 0.0), (1.0, 0.0)), key=lambda d: d[0] * v[0] + d[1] * v[1]
    )


def _unit(v: tuple[float, float]) -> tuple[float, float]:
    size = math.hypot(*v)
    return (v[0] / size, v[1] / size) if size else (0.0, 0.0)


def _cross(a: tuple[float, float], b: tuple[float, float]) -> float:
    return a[0] * b[1] - a[1] * b[0]


def instant_centre(model: Model, name: str, values: dict):
    """Where a planar body's instantaneous centre is at the drawn state (its rates meet
    the constraints): C + (−v_y, v_x)/ω, in the scene's units (exact reals, so a scene of
    any size is placed as its points are); None when it does not turn."""
    body = model.bodies[name]
    if body.angle is None or model.dimension != 2:
        return None
    rates = [(coordinate_symbol(q), values[coordinate_symbol(q, 1)]) for q in model.coordinates]
    rates.append((TIME_SYMBOL, _CTX.one))

    def rate(e):
        return _CTX.fsum(number(sympy.diff(e, s), values) * r for s, r in rates)

    try:
        cx, cy = (number(c, values) for c in model.points[body.center])
        vx, vy = (rate(c) for c in model.points[body.center])
        w = rate(body.angle)
        if not w or abs(w) < 1e-12 * (1 + abs(vx) + abs(vy)):
            return None
        return _checked(cx - vy / w), _checked(cy + vx / w)
    except (NotDrawable, ZeroDivisionError):
        return None


def strings_svg(model: Model, canvas, pos: dict) -> list[str]:
    """Each string of the scene (``contacts: … kind: string``) as its strands: from one end
    to where it meets its pulley, and from where it leaves it to the other end (the whole
    system's picture; a body's own shows the string cut, its tension an arrow)."""
    out = []
    for c in model.scene.contacts:
        if c.kind.text != "string" or c.other_at is None:
            continue
        over = [o.text for o in c.over or []]
        ends = [(c.at.text, over[0] if over else c.other_at.text)]
        if over:  # round the pulley between its points is its rim, drawn already
            ends.append((over[-1], c.other_at.text))
        if not all(n in pos for pair in ends for n in pair):
            continue
        strands = [(canvas(pos[a]), canvas(pos[b])) for a, b in ends]
        path = " ".join(f"M{p[0]:.2f},{p[1]:.2f} L{q[0]:.2f},{q[1]:.2f}" for p, q in strands)
        out.append(
            f'<path class="string" data-contact="{escape(c.name.text)}" d="{path}" '
            'stroke="#8a6d3b" stroke-width="1.5" fill="none"/>'
        )
    return out
