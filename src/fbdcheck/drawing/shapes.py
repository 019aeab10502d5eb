"""Each body's outline, from what its inertia says it is.

I_C = ½·m·r² is a disk of radius r, m·r² a ring, ⅖·m·r² a sphere (a circle with its
equator), m·L²/12 a rod of length L; a particle is a block (a dot when its name says
bead, ball, bullet or particle, or is a point's: a truss's joint). A 3D body whose
principal moments are those of a thin disk (A = B = C/2) is drawn as the ellipse its
rim projects to, a sphere as a circle. Anything else is drawn from its points: a bar
when they line up, else their polygon.

>>> import sympy
>>> m, R, L = sympy.symbols("m R L", positive=True)
>>> kind_of(m * R**2 / 2, m), kind_of(2 * m * R**2 / 5, m), kind_of(m * L**2 / 12, m)
(('disk', R), ('sphere', R), ('rod', L))
"""

from __future__ import annotations

import math
import re

import sympy

from ..markup import escape
from ..mechanics.model import BodyModel, Model
from .geometry import Canvas, Scene, project
from .values import NotDrawable, number

KINDS = {
    sympy.Rational(1, 2): "disk",
    sympy.Integer(1): "ring",
    sympy.Rational(2, 5): "sphere",
    sympy.Rational(2, 3): "shell",
    sympy.Rational(1, 12): "rod",
}
ROUND = ("disk", "ring", "sphere", "shell")
SMALL = re.compile(r"bead|ball|bullet|particle|point", re.I)
BLOCK = 22  # px, a particle's block
RIM = 24  # segments of a projected rim


def kind_of(inertia: sympy.Expr, mass: sympy.Expr) -> tuple[str, sympy.Expr] | None:
    """``("disk", R)`` for I_C = m·R²/2, and so on (:data:`KINDS`); None otherwise."""
    ratio = sympy.cancel(inertia / mass)
    coefficient, rest = ratio.as_coeff_Mul()
    base, exponent = rest.as_base_exp()
    if exponent != 2 or not base.free_symbols or base.has(sympy.Function):
        return None
    kind = KINDS.get(sympy.Rational(coefficient))
    return (kind, base) if kind else None


def particle_shape(model: Model, name: str) -> str:
    """How a particle is drawn: a ``dot`` (a bead, a ball, a truss's joint) or a ``block``."""
    return "dot" if SMALL.search(name) or name in model.points else "block"


def body_shape(
    model: Model, name: str, values: dict, canvas: Canvas, scene: Scene, own: list[str]
) -> str:
    """A body's outline (``data-body``, ``data-shape``), ``own`` its points in the panel."""
    body = model.bodies[name]
    center = scene.pos[body.center]
    tag = f'class="body" data-body="{escape(name)}"'
    shape = stated_shape(body)
    if shape in ("block", "dot") or (shape is None and body.is_particle):
        x, y = canvas(center)
        if (shape or particle_shape(model, name)) == "dot":
            return f'<circle {tag} data-shape="dot" cx="{x}" cy="{y}" r="6"/>'
        h = round(stated_size(body, values, canvas, scene, BLOCK), 2) / 2
        return (
            f'<rect {tag} data-shape="block" x="{x - h}" y="{y - h}" width="{2 * h}" '
            f'height="{2 * h}"/>'
        )
    round_shape = None if shape == "rod" else _round(model, body, values, canvas, scene, tag)
    if round_shape is not None:
        return round_shape
    symmetric = body.mass != 0  # a uniform rod about its centre; a massless link: its points
    return _from_points(tag, center, [scene.pos[p] for p in own], canvas, symmetric)


def round_of(
    body: BodyModel, from_inertia: tuple[str, sympy.Expr] | None = None
) -> tuple[str, sympy.Expr] | None:
    """A round body's kind and radius: what its ``draw:`` states, else what its inertia
    says (planar: I_C; in 3D the caller's ``from_inertia``); None for other bodies."""
    found = from_inertia
    if found is None and body.inertia is not None:
        found = kind_of(body.inertia, body.mass)
    shape, size, _ = body.look if body.look is not None else (None, None, None)
    if shape is not None and shape not in ROUND:
        return None
    kind = shape or (found[0] if found else None)
    radius = size if size is not None else (found[1] if found else None)
    if kind not in ROUND or radius is None:
        return None
    return kind, radius


def shape_centre(body: BodyModel) -> str:
    """The point a body's shape is centred on: its ``draw: {at}``, else its centre."""
    return body.look[2] if body.look is not None and body.look[2] else body.center


def stated_shape(body: BodyModel) -> str | None:
    """The shape the body's ``draw:`` states, if any."""
    return body.look[0] if body.look is not None else None


def stated_size(body: BodyModel, values: dict, canvas: Canvas, scene: Scene, default: float):
    """The body's ``draw: {size}`` in pixels, else ``default``."""
    size = body.look[1] if body.look is not None else None
    if size is None:
        return default
    try:
        pixels = scene.scaled(number(size, values)) * canvas.scale
    except NotDrawable:
        return default
    return pixels if math.isfinite(pixels) and 0 < pixels < 4 * canvas.width else default


def drawn_radius(body: BodyModel, values: dict, scene: Scene) -> tuple[str, float, int] | None:
    """A round body's kind, its radius in the picture's positions and (3D) the axis of a
    disk; None for a body not drawn round — or whose radius is negative, zero or beyond
    the scene (then it is drawn by its points)."""
    spatial = _kind_3d(body) if body.inertia_tensor is not None else None
    found = round_of(body, spatial[:2] if spatial else None)
    if found is None:
        return None
    try:
        r = scene.scaled(number(found[1], values))
    except NotDrawable:
        return None
    if not (math.isfinite(r) and 0 < r <= 10 * scene.extent):
        return None
    return found[0], r, spatial[2] if spatial else 2


def _round(
    model: Model, body: BodyModel, values: dict, canvas: Canvas, scene: Scene, tag: str
) -> str | None:
    """A disk, ring or sphere of the radius its inertia gives, or its ``draw:`` states;
    None for other bodies."""
    found = drawn_radius(body, values, scene)
    if found is None:
        return None
    kind, r, axis = found
    x, y = canvas(scene.pos[shape_centre(body)])
    pixels = round(r * canvas.scale, 2)
    if body.inertia_tensor is not None and kind == "disk" and body.rotation is not None:
        return _rim(body, values, canvas, scene, (r, axis), tag)
    extra = ""
    if kind == "sphere":  # its equator, so it reads as a ball, not a disk
        extra = (
            f'<ellipse class="equator" cx="{x}" cy="{y}" rx="{pixels}" '
            f'ry="{round(pixels * 0.3, 2)}" stroke-dasharray="4 3"/>'
        )
    elif kind == "ring":
        extra = f'<circle class="rim" cx="{x}" cy="{y}" r="{round(pixels * 0.85, 2)}"/>'
    return f'<g {tag} data-shape="{kind}"><circle cx="{x}" cy="{y}" r="{pixels}"/>{extra}</g>'


def _kind_3d(body: BodyModel) -> tuple[str, sympy.Expr, int] | None:
    """A sphere (A = B = C = ⅖m r²), or a thin disk: two equal principal moments and the
    third, about the disk's axis (its index returned), twice them."""
    tensor = body.inertia_tensor
    assert tensor is not None
    if any(tensor[i, j] != 0 for i in range(3) for j in range(3) if i != j):
        return None
    moments = [tensor[i, i] for i in range(3)]
    if all(sympy.simplify(moments[0] - m) == 0 for m in moments[1:]):
        found = kind_of(moments[0], body.mass)
        return (*found, 2) if found and found[0] == "sphere" else None
    for axis in range(3):
        a, b = (moments[i] for i in range(3) if i != axis)
        if sympy.simplify(a - b) == 0 and sympy.simplify(2 * a - moments[axis]) == 0:
            found = kind_of(moments[axis], body.mass)
            return (*found, axis) if found and found[0] == "disk" else None
    return None


def _rim(
    body: BodyModel, values: dict, canvas: Canvas, scene: Scene, disk: tuple[float, int], tag: str
) -> str:
    """A 3D disk of radius ``r`` about its body axis ``axis``: its rim, as the polygon it
    projects to."""
    assert body.rotation is not None
    r, axis = disk
    plane = [j for j in range(3) if j != axis]
    try:
        axes = [[float(number(body.rotation[i, j], values)) for i in range(3)] for j in plane]
    except NotDrawable:
        axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
    cx, cy = scene.pos[body.center]
    corners = []
    for k in range(RIM):
        t = 2 * math.pi * k / RIM
        v = tuple(r * (math.cos(t) * axes[0][i] + math.sin(t) * axes[1][i]) for i in range(3))
        dx, dy = project(v)
        corners.append(canvas((cx + float(dx), cy + float(dy))))
    text = " ".join(f"{x},{y}" for x, y in corners)
    return f'<polygon {tag} data-shape="disk" points="{text}"/>'


def _from_points(
    tag: str,
    center: tuple[float, float],
    own: list[tuple[float, float]],
    canvas: Canvas,
    symmetric: bool = True,
) -> str:
    """A bar when the points line up with the centre (as far each way as the farthest
    point, for a body with mass: a uniform rod; else from point to point), else their
    polygon."""
    own = [p for p in own if p != center]
    if not own:
        x, y = canvas(center)
        return f'<circle {tag} data-shape="body" cx="{x}" cy="{y}" r="14"/>'
    far = max(math.dist(center, p) for p in own)
    ux, uy = (own[0][0] - center[0], own[0][1] - center[1])
    size = math.hypot(ux, uy)
    ux, uy = ux / size, uy / size
    if all(abs((p[0] - center[0]) * uy - (p[1] - center[1]) * ux) < 1e-6 * (1 + far) for p in own):
        ts = [(p[0] - center[0]) * ux + (p[1] - center[1]) * uy for p in own]
        reach = max(abs(t) for t in ts)
        lo, hi = (-reach, reach) if symmetric else (min(0.0, *ts), max(0.0, *ts))
        a = canvas((center[0] + lo * ux, center[1] + lo * uy))
        b = canvas((center[0] + hi * ux, center[1] + hi * uy))
        return f'<line {tag} data-shape="rod" x1="{a[0]}" y1="{a[1]}" x2="{b[0]}" y2="{b[1]}"/>'
    corners = [canvas(p) for p in [center, *own]]
    mid = (sum(c[0] for c in corners) / len(corners), sum(c[1] for c in corners) / len(corners))
    corners.sort(key=lambda c: math.atan2(c[1] - mid[1], c[0] - mid[0]))
    text = " ".join(f"{x},{y}" for x, y in corners)
    return f'<polygon {tag} data-shape="polygon" points="{text}"/>'
