"""Where things are: the points' projected positions, normalised to a sensible size, and
the map from the scene to a panel's pixels."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..deadline import checkpoint
from ..mechanics.model import Model
from .values import _CTX, DrawError, NotDrawable, Real, _checked, number

OBLIQUE = (0.45, 0.3)  # 3D: how far y recedes into the page, right and up, per unit


def project(v: tuple[Real, ...]) -> tuple[Real, Real]:
    """Planar: as it is. 3D: an oblique view of a right-handed frame — x to the right, z
    up, y into the page (drawn receding up and to the right)."""
    if len(v) == 2:
        return v[0], v[1]
    return v[0] + OBLIQUE[0] * v[1], v[2] + OBLIQUE[1] * v[1]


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
    raw: dict[str, tuple[float, ...]]  # the points' scene coordinates (data-x, data-y, data-z)
    shift: tuple[Real, Real] = (0, 0)

    def placed(self, raw: tuple[Real, Real]) -> tuple[float, float]:
        """A projected position (in the scene's units) as a position in ``pos``."""
        if not self.exponent and not any(self.shift):
            return float(raw[0]), float(raw[1])
        return tuple(  # type: ignore[return-value]
            float(_CTX.ldexp(r - s, self.exponent)) for r, s in zip(raw, self.shift, strict=True)
        )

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

    def scaled(self, length: Real) -> float:
        """A length in the scene's units as a length in ``pos``."""
        return float(_CTX.ldexp(length, self.exponent))


def positions(model: Model, values: dict) -> Scene:
    """Every point's projected position; a point that cannot be drawn is a DrawError."""
    raw: dict[str, tuple[Real, Real]] = {}
    spatial: dict[str, tuple[float, ...]] = {}
    for name, p in model.points.items():
        try:
            at = tuple(_checked(number(c, values)) for c in p)
            raw[name] = tuple(_checked(x) for x in project(at))
        except NotDrawable as exc:
            raise DrawError(f"point {name} cannot be drawn: {exc} at this configuration") from None
        spatial[name] = tuple(_readable(x) for x in at)
    coordinates = [x for p in raw.values() for x in p]
    extent = _CTX.zero
    for a in raw.values():
        checkpoint()
        for b in raw.values():
            extent = max(extent, _CTX.hypot(a[0] - b[0], a[1] - b[1]))
    ordinary = all(not x or _CTX.mag(x) <= 64 for x in coordinates)
    if ordinary and (not extent or _CTX.mag(extent) >= -20):
        return Scene({k: (float(x), float(y)) for k, (x, y) in raw.items()}, 0, spatial)
    sx, sy = next(iter(raw.values()))
    k = -int(_CTX.mag(extent)) if extent else 0
    scaled = {
        name: (float(_CTX.ldexp(x - sx, k)), float(_CTX.ldexp(y - sy, k)))
        for name, (x, y) in raw.items()
    }
    return Scene(scaled, k, spatial, (sx, sy))


def _readable(x: Real) -> float:
    """A coordinate as a float for ``data-`` attributes (0 where it would overflow)."""
    value = float(x)
    return value if math.isfinite(value) else 0.0


class Canvas:
    """Scene coordinates to a panel's pixels (y up to y down), fitted to it."""

    def __init__(
        self, points: list[tuple[float, float]], reach: float, width: int, height: int, margin: int
    ):
        xs = [p[0] for p in points] or [0.0]
        ys = [p[1] for p in points] or [0.0]
        lo_x, hi_x = min(xs) - reach, max(xs) + reach
        lo_y, hi_y = min(ys) - reach, max(ys) + reach
        span = max(hi_x - lo_x, hi_y - lo_y, 1e-9)
        self.width, self.height = width, height
        self.scale = min(width - 2 * margin, height - 2 * margin) / span
        self.cx, self.cy = (lo_x + hi_x) / 2, (lo_y + hi_y) / 2
        if not all(map(math.isfinite, (self.scale, self.cx, self.cy))):
            raise DrawError("the scene has no finite extent at this configuration")

    def __call__(self, p: tuple[float, float]) -> tuple[float, float]:
        x = round(self.width / 2 + (p[0] - self.cx) * self.scale, 2)
        y = round(self.height / 2 - (p[1] - self.cy) * self.scale, 2)
        if not (math.isfinite(x) and math.isfinite(y)):  # never written: a bug if reached
            raise DrawError(f"a position is not finite at this configuration: {p}")
        return x, y
