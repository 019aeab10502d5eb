"""Little vector helpers of the mechanics stage: components in the inertial frame N.

A :data:`Vector` is a tuple of sympy expressions, two components for a planar
scene and three in 3D. Planar cross products give the z-component only.
Rotations are matrices whose columns are the N components of a turned frame's
unit vectors.

>>> import sympy
>>> a, b = (sympy.Integer(1), sympy.Integer(0)), (sympy.Integer(0), sympy.Integer(2))
>>> cross(a, b), sub(b, a), dot(a, b)
(2, (-1, 2), 0)
"""

from __future__ import annotations

import sympy

Vector = tuple[sympy.Expr, ...]  # components in the inertial frame N: 2 planar, 3 in 3D


def sub(a: Vector, b: Vector) -> Vector:
    """a − b (by :func:`difference`)."""
    return tuple(difference(x, y) for x, y in zip(a, b, strict=True))


def difference(a: sympy.Expr, b: sympy.Expr) -> sympy.Expr:
    """``a - b``, the terms two sums share cancelled before the sum is made: two points of a
    chain share every joint above them, and sympy would sort all of their terms to find
    the few that are left. The same expression as ``a - b``.

    >>> x, y, z = sympy.symbols("x y z")
    >>> difference(x + 2*y + z, x + y), difference(x + y, x + y)
    (y + z, 0)
    """
    if not (isinstance(a, sympy.Add) and isinstance(b, sympy.Add)):
        return a - b
    shared = set(a.args).intersection(b.args)  # the same term in both (a joint above)
    if not shared:
        return a - b
    left = sympy.Add(*(t for t in a.args if t not in shared))
    return left - sympy.Add(*(t for t in b.args if t not in shared))


def negated(a: Vector) -> Vector:
    """−a (the other side of an interaction)."""
    return tuple(-x for x in a)


def scaled(k: sympy.Expr, a: Vector) -> Vector:
    """k·a."""
    return tuple(k * x for x in a)


def dot(a: Vector, b: Vector) -> sympy.Expr:
    """a · b."""
    return sum((x * y for x, y in zip(a, b, strict=True)), sympy.Integer(0))


def squared_length(a: Vector) -> sympy.Expr:
    """a · a, as a sum of squares."""
    return sum(x**2 for x in a)


def cross(a: Vector, b: Vector) -> sympy.Expr:
    """The z-component of a × b for planar vectors."""
    return a[0] * b[1] - a[1] * b[0]


def cross3(a: Vector, b: Vector) -> Vector:
    """a × b for 3D vectors."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def spin(omega: sympy.Expr, r: Vector) -> Vector:
    """ω·ẑ × r for a planar vector r: (−ω·r_y, ω·r_x)."""
    return (-omega * r[1], omega * r[0])


def length(v: Vector) -> sympy.Expr:
    """|v|, its square briefly trig-simplified first: ``[cos(b), -sin(b)]`` has length 1,
    not a root of a sum (which the exact test can evaluate at only half its points)."""
    from ..deadline import OutOfTime, step_limit

    square = squared_length(v)
    try:
        with step_limit(0.5):
            square = sympy.trigsimp(square)
    except (OutOfTime, Exception):
        pass
    return sympy.sqrt(square)


def unit(axis: str | Vector) -> sympy.Matrix:
    """The unit vector of a coordinate axis (x, y, z) or of a direction."""
    if isinstance(axis, str):
        return sympy.Matrix([int(axis == "x"), int(axis == "y"), int(axis == "z")])
    k = sympy.Matrix(axis)
    return k / sympy.sqrt((k.T * k)[0])


def skew(k: sympy.Matrix) -> sympy.Matrix:
    """The matrix [k]× with [k]×·v = k × v."""
    return sympy.Matrix([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])


def rotation(axis: str | Vector, angle: sympy.Expr, dimension: int) -> sympy.Matrix:
    """Components in the parent frame of the unit vectors of a frame turned by ``angle``.

    ``axis`` is x, y or z, or a direction (Rodrigues: c·E + s·[k]× + (1 − c)·k·kᵀ).
    """
    c, s = sympy.cos(angle), sympy.sin(angle)
    if not isinstance(axis, str):
        k = unit(axis)
        return c * sympy.eye(3) + s * skew(k) + (1 - c) * k * k.T
    if dimension == 2:
        return sympy.Matrix([[c, -s], [s, c]])
    if axis == "x":
        return sympy.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return sympy.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return sympy.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])
