"""A seeded generator of fbdcheck problem files, mostly valid, for hunting crashes (issue 12).

``generate_case(seed)`` draws one scene from a family below — each family is a small
function that follows one part of docs/format.md (particles, rolling bodies on flat
and curved surfaces, pendulums with prescribed supports, rotating frames, systems of
bodies, 3D bodies) and writes the equations and answers a student would. The scene's
expressions are then dressed up (surds, rationals, decimals, huge and tiny numbers,
nested functions, unknowns squared), optional keys are added (``instant:``,
``draw:``, values of given constants, numbers in place of symbols), and — for a
fraction ``mutation_rate`` of the cases — the document is mutated: keys deleted,
types swapped, references pointed at the wrong thing, hostile strings put in.

Everything is decided by one ``random.Random(seed)``, so a seed names a file:

>>> case = generate_case(7)
>>> case.text == generate_case(7).text
True
"""

from __future__ import annotations

import copy
import random
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import yaml

Doc = dict[str, Any]
Path_ = tuple[Any, ...]  # a path into a document: keys and list indices


@dataclass
class Case:
    """One generated problem file."""

    seed: int
    family: str
    doc: Doc  # what is written: dressed, and mutated if ``mutations``
    clean: Doc  # the scene before mutation (a key to grade ``doc`` against)
    mutations: list[str] = field(default_factory=list)
    text: str = ""


# ---------------------------------------------------------------------------
# Expressions: numbers and dressings
# ---------------------------------------------------------------------------

SURDS = ["sqrt(3)", "3^(1/2)", "sqrt(12)/2", "sqrt(2)*sqrt(6)/2", "27^(1/6)", "3**0.5"]
SCALES = [
    "2",
    "-1",
    "3/7",
    "0.25",
    "2.5e-7",
    "1e300",
    "1e-300",
    "10^-64",
    "10^64",
    "12345678901234567890",
    "sqrt(3)",
    "3^(1/2)",
    "sqrt(12)",
    "1/(1e-300)",
    "0.1",
]
ZEROS = [
    "sin(pi)",
    "(sqrt(12) - 2*sqrt(3))",
    "log(1)",
    "(1e-64 - 10^-64)",
    "atan2(0, 1)",
    "cos(pi/2)",
    "abs(0)",
    "(3^(1/2) - sqrt(3))",
]
NUMBERS = ["2", "3", "0.5", "2.5", "9.81", "1e300", "1e-300", "0.1", "1e-9", "7/3", "sqrt(2)"]
NUMBERS += ["sqrt(3)", "3^(1/2)", "sqrt(12)", "pi/6", "1.5e-7", "123456789.123456789"]
HUGE_NUMBERS = ["10^4000", "10^300", "1e999", "9" * 450, "1e-999"]


def ones(rng: random.Random, names: list[str]) -> str:
    """An expression equal to 1, written the hard way (given constants are positive)."""
    a = rng.choice(names) if names else "2"
    return rng.choice(
        [
            "sqrt(3)/3^(1/2)",
            "sqrt(12)/(2*sqrt(3))",
            f"sqrt(2)*{a}/sqrt(2*{a}^2)",
            "exp(0)",
            "abs(-1)",
            "cos(0)",
            "4*atan2(1, 1)/pi",
            "(1/3 + 2/3)",
            "0.5*2",
            "1e300*1e-300",
            "10^64*10^-64",
            "2^(1/2)*2^(1/2)/2",
            "exp(log(2))/2",
            f"abs({a})/{a}",
            "4*atan(1)/pi",
        ]
    )


def wrap(expr: str) -> str:
    """``expr`` in parentheses unless it is a plain name or number."""
    return expr if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_']*|\d+(\.\d+)?", expr) else f"({expr})"


def dress(expr: str, rng: random.Random, names: list[str]) -> str:
    """The same value written differently: times one, plus zero, a surd over itself."""
    choice = rng.randrange(6)
    if choice == 0:
        return f"{wrap(expr)}*{ones(rng, names)}"
    if choice == 1:
        return f"{expr} + {rng.choice(ZEROS)}"
    if choice == 2:
        surd = rng.choice(SURDS)
        return f"{surd}*{wrap(expr)}/{surd}"
    if choice == 3:
        return f"-(-{wrap(expr)})"
    if choice == 4:
        return f"{wrap(expr)}/{ones(rng, names)}"
    return expr


def dress_equation(eq: str, rng: random.Random, names: list[str]) -> str:
    """An equation rearranged so that it stays right: scaled, moved, swapped, dressed."""
    lhs, _, rhs = eq.partition("=")
    lhs, rhs = lhs.strip(), rhs.strip()
    choice = rng.randrange(6)
    if choice == 0:
        k = rng.choice(SCALES)
        return f"{wrap(k)}*{wrap(lhs)} = {wrap(k)}*{wrap(rhs)}"
    if choice == 1:
        return f"{lhs} - {wrap(rhs)} = 0"
    if choice == 2:
        return f"{rhs} = {lhs}"
    if choice == 3:
        return f"{dress(lhs, rng, names)} = {dress(rhs, rng, names)}"
    if choice == 4:
        k = rng.choice(SCALES)
        return f"{wrap(lhs)}/{wrap(k)} = {wrap(rhs)}/{wrap(k)}"
    return eq


def spoil_equation(eq: str, rng: random.Random, unknowns: list[str], names: list[str]) -> str:
    """A student's slip: a sign, a nonlinear unknown, a tiny wrong term, a function."""
    lhs, _, rhs = eq.partition("=")
    lhs, rhs = lhs.strip(), rhs.strip()
    u = rng.choice(unknowns) if unknowns else (rng.choice(names) if names else "1")
    a = rng.choice(names) if names else "2"
    return rng.choice(
        [
            f"{lhs} = -{wrap(rhs)}",
            f"{lhs} = {rhs} + {u}^2",
            f"{lhs} = {wrap(rhs)}*1.001",
            f"{lhs} = {rhs} + 1e-300*{a}",
            f"{lhs} = abs({rhs})",
            f"{lhs} = {rhs} + atan2({a}, {u})",
            f"{lhs} = {rhs}*exp({wrap(rhs)} - {wrap(rhs)})",
            f"{lhs}^2 = {wrap(rhs)}^2",
            f"{lhs} = {rhs} + {u}*{u}",
            f"{lhs} = {rhs} + sqrt({u}^2)",
            f"{lhs} = {rhs} + 0*{u}^2",
            f"{wrap(lhs)}/{u} = {wrap(rhs)}/{u}",
            f"{lhs} = {rhs} + 10^4000",
            f"{lhs} = {rhs}",
        ]
    )


# ---------------------------------------------------------------------------
# Small builders shared by the families
# ---------------------------------------------------------------------------


def weight_or_gravity(doc: Doc, rng: random.Random, body: str, gx: str, gy: str) -> None:
    """Either ``gravity: [gx, gy]`` or an explicit weight force on ``body``."""
    mass = wrap(doc["bodies"][body]["mass"])
    if rng.random() < 0.6:
        doc["gravity"] = [gx, gy]
        return

    def times(g: str) -> str:
        if g == "0":
            return "0"
        return f"-{mass}*{g[1:]}" if g.startswith("-") else f"{mass}*{g}"

    doc.setdefault("forces", {})["weight"] = {"body": body, "vector": [times(gx), times(gy)]}


def instant_of(rng: random.Random, coordinate: str) -> dict[str, str]:
    """``instant:`` fixing one coordinate at a telling angle, and perhaps its rate."""
    angles = ["pi/6", "pi/2", "pi/3", "0", "pi/4", "sqrt(3)", "pi", "pi/5", "2*pi/7"]
    angles += ["acos(1/3)", "atan(sqrt(2))", "atan2(1, 2)", "-pi/12", "3^(1/2)/2"]
    state = {coordinate: rng.choice(angles)}
    if rng.random() < 0.7:
        state[f"{coordinate}'"] = rng.choice(["0", "1", "sqrt(2)", "1e300"])
    return state


# ---------------------------------------------------------------------------
# Families: one function per kind of problem in docs/format.md
# ---------------------------------------------------------------------------


def particle_incline(rng: random.Random) -> Doc:
    """A block on an incline: optional kinetic friction (vector or ``friction:``), a spring
    and damper anchored up the slope, a slider contact."""
    given = {"m": "kg", "g": "m/s^2", "beta": "rad"}
    doc: Doc = {"title": "Block on an incline", "given": given, "coordinates": {"x": "m"}}
    doc["points"] = {"O": [0, 0], "C": ["x", "0"]}
    doc["bodies"] = {"block": {"mass": "m", "center": "C"}}
    forces: Doc = {"normal": {"body": "block", "vector": ["0", "N"]}}
    doc["forces"] = forces
    rhs, accel = ["m*g*sin(beta)"], ["g*sin(beta)"]
    kind = rng.choice(["smooth", "vector", "friction", "static"])
    unknowns = ["N"]
    if kind == "vector":
        given["mu"] = "1"
        forces["friction"] = {"body": "block", "vector": ["-mu*N", "0"]}
        rhs.append("- mu*N")
        accel.append("- mu*g*cos(beta)")
    elif kind == "friction":
        given["mu"] = "1"
        forces["rub"] = {
            "body": "block",
            "at": "C",
            "friction": {"mu": "mu", "normal": "N", "slip": ["1", "0"]},
        }
        rhs.append("- mu*N")
        accel.append("- mu*g*cos(beta)")
    elif kind == "static":
        forces["friction"] = {"body": "block", "vector": ["-F", "0"]}
        unknowns.append("F")
        rhs.append("- F")
    if rng.random() < 0.4:
        given.update({"k": "N/m", "c": "N*s/m", "l0": "m"})
        spring = {"body": "block", "at": "C", "anchor": "O", "stiffness": "k"}
        spring.update({"natural_length": "l0", "damping": "c"})
        if rng.random() < 0.6:
            spring["length"] = "x"
        doc["springs"] = {"mount": spring}
        rhs.append("- k*(x - l0) - c*x'")
        accel.append("- k*(x - l0)/m - c*x'/m")
    if rng.random() < 0.3:
        doc["contacts"] = {
            "slope": {"body": "block", "at": "C", "kind": "slider", "normal": [0, 1]}
        }
    weight_or_gravity(doc, rng, "block", "g*sin(beta)", "-g*cos(beta)")
    doc["unknowns"] = unknowns
    doc["equations"] = [f"m*x'' = {' '.join(rhs)}", "N = m*g*cos(beta)"]
    if kind != "static":
        doc["answers"] = {"x''": " ".join(accel), "N": "m*g*cos(beta)"}
    return doc


def projectile(rng: random.Random) -> Doc:
    """A particle in free flight; often numbers only (``mass: 2``, ``[0, -19.62]``)."""
    numbers = rng.random() < 0.5
    m, w, g = ("2", "-19.62", "9.81") if numbers else ("m", "-m*g", "g")
    doc: Doc = {"title": "Projectile"}
    if not numbers:
        doc["given"] = {"m": "kg", "g": "m/s^2"}
    doc["coordinates"] = rng.choice([{"x": "m", "y": "m"}, ["x", "y"]])
    doc["points"] = {"P": ["x", "y"]}
    doc["bodies"] = {"ball": {"mass": rng.choice([m, int(m)]) if numbers else m, "center": "P"}}
    doc["forces"] = {"weight": {"body": "ball", "vector": [0, w]}}
    doc["equations"] = [f"{m}*x'' = 0", f"{m}*y'' = {w}"]
    doc["answers"] = {"y''": f"-{g}", "x''": "0"}
    if rng.random() < 0.3:
        doc["instant"] = {"x": "0", "y": "1e300", "x'": "3", "y'": "-4"}
    return doc


ROUND_BODIES = [("disk", "1/2"), ("hoop", "1"), ("sphere", "2/5"), ("shell", "2/3")]


def rolling_flat(rng: random.Random) -> Doc:
    """A round body rolling (or sliding) on a flat incline: a constraint at position or
    velocity level, a rolling contact, moments about C, the contact point or the ICR, a
    motor couple."""
    shape, k = rng.choice(ROUND_BODIES)
    incline = rng.random() < 0.7
    given = {"m": "kg", "R": "m", "g": "m/s^2"}
    if incline:
        given["beta"] = "rad"
    s, c = ("sin(beta)", "cos(beta)") if incline else ("0", "1")
    doc: Doc = {"title": f"A {shape} rolling", "given": given}
    doc["coordinates"] = {"x": "m", "theta": "rad"}
    doc["points"] = {"C": ["x", "R"], "P": ["x", "0"]}
    doc["bodies"] = {
        shape: {"mass": "m", "center": "C", "inertia": f"{k}*m*R^2", "angle": "-theta"}
    }
    forces: Doc = {"normal": {"body": shape, "at": "P", "vector": [0, "N"]}}
    doc["forces"] = forces
    gx, gy = (f"g*{s}", f"-g*{c}") if incline else ("0", "-g")
    tau = ""
    if rng.random() < 0.3:
        given["tau"] = "N*m"
        doc["couples"] = {"motor": {"body": shape, "moment": "-tau"}}
        tau = " + tau"
    slipping = rng.random() < 0.25
    if slipping:
        given["mu"] = "1"
        forces["rub"] = {
            "body": shape,
            "at": "P",
            "friction": {"mu": "mu", "normal": "N", "slip": [1, 0]},
        }
        doc["unknowns"] = ["N"]
        doc["moments"] = {shape: "C"}
        doc["equations"] = [
            f"m*x'' = m*g*{s} - mu*N",
            f"N = m*g*{c}",
            f"{k}*m*R^2*theta'' = mu*N*R{tau}",
        ]
        doc["answers"] = {"x''": f"g*{s} - mu*g*{c}"}
    else:
        forces["friction"] = {"body": shape, "at": "P", "vector": ["-F", 0]}
        doc["unknowns"] = ["N", "F"]
        doc["constraints"] = [rng.choice(["x = R*theta", "x' = R*theta'"])]
        if rng.random() < 0.4:
            doc["contacts"] = {"ground": {"body": shape, "at": "P", "kind": "rolling"}}
        about = rng.choice(["C", "P", "ICR"])
        doc["moments"] = {shape: about}
        moment = (
            f"{k}*m*R^2*theta'' = F*R{tau}"
            if about == "C"
            else f"(1 + {k})*m*R^2*theta'' = m*g*R*{s}{tau}"
        )
        doc["equations"] = [f"m*x'' = m*g*{s} - F", f"N = m*g*{c}", moment]
        doc["answers"] = {"x''": f"(g*{s}{' + tau/(m*R)' if tau else ''})/(1 + {k})"}
    weight_or_gravity(doc, rng, shape, gx, gy)
    if rng.random() < 0.2 and not slipping:
        doc["instant"] = {"theta": "pi/4", "theta'": "0"}
    return doc


def rolling_curved(rng: random.Random) -> Doc:
    """A ball rolling inside (or on top of) a fixed cylinder: the surface's angle at the
    contact is the coordinate ``phi``."""
    shape, k = rng.choice(ROUND_BODIES)
    inside = rng.random() < 0.6
    d = "(R - r)" if inside else "(R + r)"
    doc: Doc = {"title": f"A {shape} rolling {'inside' if inside else 'on'} a cylinder"}
    doc["given"] = {"m": "kg", "r": "m", "R": "m", "g": "m/s^2"}
    doc["coordinates"] = {"phi": "rad", "theta": "rad"}
    if inside:
        doc["points"] = {
            "O": [0, 0],
            "C": [f"{d}*sin(phi)", f"-{d}*cos(phi)"],
            "P": ["R*sin(phi)", "-R*cos(phi)"],
        }
        normal, friction = ["-N*sin(phi)", "N*cos(phi)"], ["F*cos(phi)", "F*sin(phi)"]
        tangential = f"m*{d}*phi'' = F - m*g*sin(phi)"
        radial = f"m*{d}*phi'^2 = N - m*g*cos(phi)"
        answer = f"-g*sin(phi)/({d}*(1 + {k}))"
    else:
        doc["points"] = {
            "O": [0, 0],
            "C": [f"{d}*sin(phi)", f"{d}*cos(phi)"],
            "P": ["R*sin(phi)", "R*cos(phi)"],
        }
        normal, friction = ["N*sin(phi)", "N*cos(phi)"], ["F*cos(phi)", "-F*sin(phi)"]
        tangential = f"m*{d}*phi'' = m*g*sin(phi) + F"
        radial = f"-m*{d}*phi'^2 = N - m*g*cos(phi)"
        answer = f"g*sin(phi)/({d}*(1 + {k}))"
    doc["bodies"] = {
        "ball": {"mass": "m", "center": "C", "inertia": f"{k}*m*r^2", "angle": "theta"}
    }
    doc["forces"] = {
        "normal": {"body": "ball", "at": "P", "vector": normal},
        "friction": {"body": "ball", "at": "P", "vector": friction},
    }
    doc["gravity"] = [0, "-g"]
    doc["unknowns"] = ["N", "F"]
    doc["constraints"] = [
        rng.choice([f"theta = -{d}*phi/r", f"theta' = -{d}*phi'/r", f"r*theta = -{d}*phi"])
    ]
    if rng.random() < 0.5:
        doc["contacts"] = {"surface": {"body": "ball", "at": "P", "kind": "rolling"}}
    doc["moments"] = {"ball": rng.choice(["C", "C", "P", "ICR", "O"])}
    doc["equations"] = [tangential, radial, f"{k}*m*r^2*theta'' = r*F"]
    doc["answers"] = {"phi''": answer}
    if rng.random() < 0.4:
        doc["instant"] = instant_of(rng, "phi")
    return doc


SUPPORTS = [
    ("0", "0"),
    ("A*sin(w*t)", "-A*w^2*sin(w*t)"),
    ("v*t + b*t^2/2", "b"),
]


def pendulum(rng: random.Random) -> Doc:
    """A rod pinned at one end, its pivot perhaps moved in a prescribed way (``t``), at an
    instant, with a pin contact, perhaps with an energy equation."""
    a, acc = rng.choice(SUPPORTS)
    doc: Doc = {"title": "Rod on a pivot", "given": {"m": "kg", "L": "m", "g": "m/s^2"}}
    if "A" in a:
        doc["given"].update({"A": "m", "w": "rad/s"})
    elif "v" in a:
        doc["given"].update({"v": "m/s", "b": "m/s^2"})
    doc["coordinates"] = {"theta": "rad"}
    doc["points"] = {
        "O": [a, 0],
        "C": [f"{a} + L/2*sin(theta)" if a != "0" else "L/2*sin(theta)", "-L/2*cos(theta)"],
    }
    doc["bodies"] = {"rod": {"mass": "m", "center": "C", "inertia": "m*L^2/12", "angle": "theta"}}
    doc["forces"] = {"pin": {"body": "rod", "at": "O", "vector": ["Ox", "Oy"]}}
    weight_or_gravity(doc, rng, "rod", "0", "-g")
    doc["unknowns"] = ["Ox", "Oy"]
    if rng.random() < 0.4:
        doc["contacts"] = {"hinge": {"body": "rod", "at": "O", "kind": "pin"}}
    doc["moments"] = {"rod": rng.choice(["O", "C", "ICR"])}
    moved = acc != "0"
    doc["equations"] = [
        f"Ox = m*({wrap(acc) + ' + ' if moved else ''}"
        "L/2*(cos(theta)*theta'' - sin(theta)*theta'^2))",
        "Oy - m*g = m*L/2*(sin(theta)*theta'' + cos(theta)*theta'^2)",
        "-m*g*L/2*sin(theta) = m*L^2/3*theta''"
        + (f" + m*L/2*cos(theta)*{wrap(acc)}" if moved else ""),
    ]
    carried = f" + {wrap(acc)}*cos(theta)" if moved else ""
    doc["answers"] = {"theta''": f"-3*(g*sin(theta){carried})/(2*L)"}
    choice = rng.random()
    if choice < 0.35:
        doc["instant"] = instant_of(rng, "theta")
    elif choice < 0.55 and a == "0":
        doc["initial"] = {"theta": "pi/3", "theta'": "0"}
        doc["equations"].append("m*L^2/6*theta'^2 - m*g*L/2*cos(theta) = -m*g*L/4")
    return doc


def rotating_rod(rng: random.Random) -> Doc:
    """A bead sliding on a rod that is turned in a horizontal plane at a prescribed angle
    (a planar rotating frame, ``angle: Omega*t`` or ``Omega*t + alpha*t^2/2``)."""
    accelerating = rng.random() < 0.5
    angle = "Omega*t + alpha*t^2/2" if accelerating else "Omega*t"
    w = "(Omega + alpha*t)" if accelerating else "Omega"
    doc: Doc = {"title": "Bead on a spun rod", "given": {"m": "kg", "Omega": "rad/s"}}
    if accelerating:
        doc["given"]["alpha"] = "rad/s^2"
    doc["coordinates"] = {"r": "m"}
    doc["frames"] = {"H": {"angle": angle}}
    doc["points"] = {"P": {"in": "H", "components": ["r", 0]}}
    doc["bodies"] = {"bead": {"mass": "m", "center": "P"}}
    doc["forces"] = {"rod": {"body": "bead", "vector": {"in": "H", "components": [0, "N"]}}}
    doc["unknowns"] = ["N"]
    doc["equations"] = [
        f"m*(r'' - {w}^2*r) = 0",
        f"m*(2*r'*{w}{' + r*alpha' if accelerating else ''}) = N",
    ]
    doc["answers"] = {"r''": f"{w}^2*r"}
    return doc


def bead_hoop(rng: random.Random) -> Doc:
    """A bead on a hoop spun about its vertical diameter (3D, ``rotations: [[z, ...]]``)."""
    accelerating = rng.random() < 0.4
    angle = "Omega*t + alpha*t^2/2" if accelerating else "Omega*t"
    w = "(Omega + alpha*t)" if accelerating else "Omega"
    doc: Doc = {"title": "Bead on a spun hoop"}
    doc["given"] = {"m": "kg", "R": "m", "g": "m/s^2", "Omega": "rad/s"}
    if accelerating:
        doc["given"]["alpha"] = "rad/s^2"
    doc["coordinates"] = {"theta": "rad"}
    doc["frames"] = {"H": {"rotations": [["z", angle]]}}
    doc["points"] = {
        "P": {"in": "H", "components": ["R*sin(theta)", 0, "-R*cos(theta)"]},
    }
    doc["bodies"] = {"bead": {"mass": "m", "center": "P"}}
    doc["forces"] = {
        "hoop": {
            "body": "bead",
            "vector": {"in": "H", "components": ["-N1*sin(theta)", "N2", "N1*cos(theta)"]},
        }
    }
    doc["gravity"] = [0, 0, "-g"]
    doc["unknowns"] = ["N1", "N2"]
    extra = " + m*alpha*R*sin(theta)" if accelerating else ""
    doc["equations"] = [
        f"m*R*theta'' = m*{w}^2*R*sin(theta)*cos(theta) - m*g*sin(theta)",
        f"N1 - m*g*cos(theta) = m*(R*theta'^2 + {w}^2*R*sin(theta)^2)",
        f"N2 = 2*m*{w}*R*cos(theta)*theta'{extra}",
    ]
    doc["answers"] = {"theta''": f"{w}^2*sin(theta)*cos(theta) - g*sin(theta)/R"}
    if rng.random() < 0.3:
        doc["instant"] = instant_of(rng, "theta")
    return doc


def cart_pendulum(rng: random.Random) -> Doc:
    """A rod pinned to a cart (``between:``), the cart perhaps held by a spring."""
    doc: Doc = {
        "title": "Cart and pendulum",
        "given": {"M": "kg", "m": "kg", "L": "m", "g": "m/s^2"},
    }
    doc["coordinates"] = {"X": "m", "theta": "rad"}
    doc["points"] = {
        "O": [0, 0],
        "P": ["X", 0],
        "C": ["X + L/2*sin(theta)", "-L/2*cos(theta)"],
    }
    doc["bodies"] = {
        "cart": {"mass": "M", "center": "P"},
        "rod": {"mass": "m", "center": "C", "inertia": "m*L^2/12", "angle": "theta"},
    }
    doc["forces"] = {
        "pin": {"between": ["rod", "cart"], "at": "P", "vector": ["Px", "Py"]},
        "track": {"body": "cart", "vector": [0, "Nc"]},
    }
    if rng.random() < 0.3:  # the pin drawn on each body, equal and opposite (or not)
        del doc["forces"]["pin"]
        back = rng.choice([["-Px", "-Py"], ["Px", "Py"], ["-Px", "Py"]])
        doc["forces"]["pin_on_rod"] = {"body": "rod", "at": "P", "vector": ["Px", "Py"]}
        doc["forces"]["pin_on_cart"] = {"body": "cart", "at": "P", "vector": back}
    doc["gravity"] = [0, "-g"]
    doc["unknowns"] = ["Px", "Py", "Nc"]
    spring = ""
    if rng.random() < 0.4:
        doc["given"]["k"] = "N/m"
        doc["springs"] = {"wall": {"body": "cart", "at": "P", "anchor": "O", "stiffness": "k"}}
        if rng.random() < 0.5:
            doc["springs"]["wall"]["length"] = "X"
        spring = " - k*X"
    doc["moments"] = {"rod": rng.choice(["C", "P"])}
    doc["equations"] = [
        f"M*X'' = -Px{spring}",
        "Nc = M*g + Py",
        "Px = m*(X'' + L/2*(cos(theta)*theta'' - sin(theta)*theta'^2))",
        "Py - m*g = m*L/2*(sin(theta)*theta'' + cos(theta)*theta'^2)",
        "-L/2*(sin(theta)*Py + cos(theta)*Px) = m*L^2/12*theta''",
    ]
    if rng.random() < 0.3:
        doc["instant"] = instant_of(rng, "theta")
    return doc


def coupled_blocks(rng: random.Random) -> Doc:
    """Two blocks on a smooth floor joined by a spring and damper (``springs: between:``)."""
    doc: Doc = {"title": "Two blocks and a spring"}
    doc["given"] = {"m1": "kg", "m2": "kg", "k": "N/m", "c": "N*s/m", "l0": "m", "g": "m/s^2"}
    doc["coordinates"] = {"x1": "m", "x2": "m"}
    doc["points"] = {"P1": ["x1", 0], "P2": ["x2", 0]}
    doc["bodies"] = {"b1": {"mass": "m1", "center": "P1"}, "b2": {"mass": "m2", "center": "P2"}}
    doc["forces"] = {
        "floor1": {"body": "b1", "vector": [0, "N1"]},
        "floor2": {"body": "b2", "vector": [0, "N2"]},
    }
    spring: Doc = {"between": ["b1", "b2"], "at": ["P1", "P2"], "stiffness": "k"}
    spring.update({"natural_length": "l0", "damping": "c"})
    if rng.random() < 0.7:
        spring["length"] = rng.choice(["x2 - x1", "x2 - x1", "x1 - x2", "x2 + x1", "abs(x2 - x1)"])
    if rng.random() < 0.15:
        del spring["stiffness"]  # a damper alone
    doc["springs"] = {"coupler": spring}
    doc["gravity"] = [0, "-g"]
    doc["unknowns"] = ["N1", "N2"]
    pull = "k*(x2 - x1 - l0) + c*(x2' - x1')"
    doc["equations"] = [f"m1*x1'' = {pull}", f"m2*x2'' = -({pull})", "N1 = m1*g", "N2 = m2*g"]
    doc["answers"] = {"x1''": f"({pull})/m1"}
    if rng.random() < 0.3:
        doc["forces"]["push"] = {"between": ["b2", "b1"], "at": "P2", "vector": ["Q", 0]}
        doc["unknowns"].append("Q")
    return doc


def atwood(rng: random.Random) -> Doc:
    """An Atwood machine: a string contact over a pulley, massive or not."""
    massive = rng.random() < 0.6
    doc: Doc = {"title": "Atwood machine"}
    doc["given"] = {"m1": "kg", "m2": "kg", "r": "m", "g": "m/s^2"}
    doc["coordinates"] = {"y1": "m", "y2": "m"}
    doc["points"] = {
        "O": [0, 0],
        "A": ["-r", 0],
        "B": ["r", 0],
        "C1": ["-r", "-y1"],
        "C2": ["r", "-y2"],
    }
    doc["bodies"] = {
        "block1": {"mass": "m1", "center": "C1"},
        "block2": {"mass": "m2", "center": "C2"},
    }
    doc["forces"] = {
        "strand1": {"body": "block1", "at": "C1", "vector": [0, "T1"]},
        "strand2": {"body": "block2", "at": "C2", "vector": [0, "T2"]},
    }
    doc["gravity"] = [0, "-g"]
    doc["unknowns"] = ["T1", "T2"]
    rope: Doc = {"kind": "string", "between": ["block1", "block2"], "at": ["C1", "C2"]}
    rope["over"] = ["A", "B"]
    if rng.random() < 0.6:
        rope["lengths"] = ["y1", "y2"]
    doc["contacts"] = {"rope": rope}
    doc["constraints"] = ["y2 = -y1"]
    doc["equations"] = ["m1*y1'' = m1*g - T1", "m2*y2'' = m2*g - T2"]
    if massive:
        doc["given"]["M"] = "kg"
        doc["coordinates"]["theta"] = "rad"
        doc["bodies"]["pulley"] = {
            "mass": "M",
            "center": "O",
            "inertia": "M*r^2/2",
            "angle": "theta",
        }
        doc["forces"].update(
            {
                "s1_on_pulley": {"body": "pulley", "at": "A", "vector": [0, "-T1"]},
                "s2_on_pulley": {"body": "pulley", "at": "B", "vector": [0, "-T2"]},
                "axle": {"body": "pulley", "at": "O", "vector": ["Ox", "Oy"]},
            }
        )
        doc["unknowns"] += ["Ox", "Oy"]
        doc["constraints"].append("y1 = r*theta")
        doc["moments"] = {"pulley": "O"}
        doc["equations"] += ["r*T1 - r*T2 = M*r^2/2*theta''", "Ox = 0", "Oy = M*g + T1 + T2"]
        doc["answers"] = {"y1''": "(m1 - m2)*g/(m1 + m2 + M/2)"}
    else:
        doc["answers"] = {"y1''": "(m1 - m2)*g/(m1 + m2)"}
    return doc


def disk_on_plank(rng: random.Random) -> Doc:
    """A disk rolling on a plank that slides (a rolling contact ``between:`` two bodies)."""
    doc: Doc = {"title": "Disk on a plank"}
    doc["given"] = {"m": "kg", "M": "kg", "R": "m", "h": "m", "g": "m/s^2", "P": "N"}
    doc["coordinates"] = {"x": "m", "theta": "rad", "X": "m"}
    doc["points"] = {"C": ["x", "R"], "Q": ["x", 0], "B": ["X", "-h"]}
    doc["bodies"] = {
        "disk": {"mass": "m", "center": "C", "inertia": "m*R^2/2", "angle": "-theta"},
        "plank": {"mass": "M", "center": "B"},
    }
    doc["forces"] = {
        "contact": {"between": ["disk", "plank"], "at": "Q", "vector": ["F", "N"]},
        "pull": {"body": "plank", "vector": ["P", 0]},
        "floor": {"body": "plank", "vector": [0, "Nf"]},
    }
    doc["gravity"] = [0, "-g"]
    doc["unknowns"] = ["F", "N", "Nf"]
    doc["contacts"] = {"grip": {"between": ["disk", "plank"], "at": "Q", "kind": "rolling"}}
    if rng.random() < 0.7:
        doc["constraints"] = ["x' - R*theta' = X'"]
    doc["moments"] = {"disk": rng.choice(["C", "Q", "ICR"])}
    doc["equations"] = [
        "m*x'' = F",
        "N = m*g",
        "1/2*m*R^2*theta'' = -F*R",
        "M*X'' = P - F",
        "Nf = M*g + N",
    ]
    doc["answers"] = {"X''": "3*P/(3*M + m)"}
    return doc


def double_pendulum(rng: random.Random) -> Doc:
    """Two rods, the joint between them declared once with ``between:``."""
    doc: Doc = {"title": "Double pendulum", "given": {"m": "kg", "L": "m", "g": "m/s^2"}}
    doc["coordinates"] = {"theta1": "rad", "theta2": "rad"}
    doc["points"] = {
        "O": [0, 0],
        "C1": ["L/2*sin(theta1)", "-L/2*cos(theta1)"],
        "J": ["L*sin(theta1)", "-L*cos(theta1)"],
        "C2": ["L*sin(theta1) + L/2*sin(theta2)", "-L*cos(theta1) - L/2*cos(theta2)"],
    }
    doc["bodies"] = {
        "rod1": {"mass": "m", "center": "C1", "inertia": "m*L^2/12", "angle": "theta1"},
        "rod2": {"mass": "m", "center": "C2", "inertia": "m*L^2/12", "angle": "theta2"},
    }
    doc["forces"] = {
        "hinge": {"body": "rod1", "at": "O", "vector": ["Ox", "Oy"]},
        "joint": {"between": ["rod2", "rod1"], "at": "J", "vector": ["X", "Y"]},
    }
    doc["gravity"] = [0, "-g"]
    doc["unknowns"] = ["Ox", "Oy", "X", "Y"]
    doc["moments"] = {"rod1": "O", "rod2": rng.choice(["J", "C2"])}
    if rng.random() < 0.4:
        doc["contacts"] = {
            "hinge": {"body": "rod1", "at": "O", "kind": "pin"},
            "joint": {"between": ["rod1", "rod2"], "at": "J", "kind": "pin"},
        }
    doc["equations"] = [
        "Ox - X = m*L/2*(cos(theta1)*theta1'' - sin(theta1)*theta1'^2)",
        "Oy - Y - m*g = m*L/2*(sin(theta1)*theta1'' + cos(theta1)*theta1'^2)",
        "-L*(cos(theta1)*X + sin(theta1)*Y) - m*g*L/2*sin(theta1) = m*L^2/3*theta1''",
    ]
    if rng.random() < 0.4:
        doc["instant"] = {"theta1": "pi/2", "theta2": "0", "theta1'": "0", "theta2'": "0"}
    return doc


def ladder(rng: random.Random) -> Doc:
    """A ladder on a smooth wall and floor, about the ICR; slider contacts."""
    doc: Doc = {"title": "Ladder", "given": {"m": "kg", "L": "m", "g": "m/s^2"}}
    doc["coordinates"] = {"theta": "rad"}
    doc["points"] = {
        "C": ["L/2*cos(theta)", "L/2*sin(theta)"],
        "A": ["L*cos(theta)", 0],
        "B": [0, "L*sin(theta)"],
    }
    doc["bodies"] = {
        "ladder": {"mass": "m", "center": "C", "inertia": "m*L^2/12", "angle": "pi - theta"}
    }
    doc["forces"] = {
        "floor": {"body": "ladder", "at": "A", "vector": [0, "NA"]},
        "wall": {"body": "ladder", "at": "B", "vector": ["NB", 0]},
    }
    doc["gravity"] = [0, "-g"]
    doc["unknowns"] = ["NA", "NB"]
    if rng.random() < 0.5:
        doc["contacts"] = {
            "floor": {"body": "ladder", "at": "A", "kind": "slider", "normal": [0, 1]},
            "wall": {"body": "ladder", "at": "B", "kind": "slider", "normal": [1, 0]},
        }
    doc["moments"] = {"ladder": rng.choice(["ICR", "C", "A"])}
    doc["equations"] = [
        "NB = m*L/2*(-sin(theta)*theta'' - cos(theta)*theta'^2)",
        "NA - m*g = m*L/2*(cos(theta)*theta'' - sin(theta)*theta'^2)",
        "m*g*L/2*cos(theta) = -m*L^2/3*theta''",
    ]
    doc["answers"] = {"theta''": "-3*g*cos(theta)/(2*L)"}
    if rng.random() < 0.4:
        doc["instant"] = instant_of(rng, "theta")
    return doc


def yoyo(rng: random.Random) -> Doc:
    """A yo-yo unwinding from a fixed string (a rolling contact at the string)."""
    doc: Doc = {"title": "Yo-yo", "given": {"m": "kg", "r": "m", "g": "m/s^2"}}
    doc["coordinates"] = {"y": "m", "theta": "rad"}
    doc["points"] = {"C": [0, "-y"], "P": ["-r", "-y"]}
    doc["bodies"] = {"yoyo": {"mass": "m", "center": "C", "inertia": "m*r^2/2", "angle": "-theta"}}
    doc["forces"] = {"string": {"body": "yoyo", "at": "P", "vector": [0, "T"]}}
    weight_or_gravity(doc, rng, "yoyo", "0", "-g")
    doc["unknowns"] = ["T"]
    doc["contacts"] = {"string": {"body": "yoyo", "at": "P", "kind": "rolling"}}
    doc["constraints"] = [rng.choice(["y' = r*theta'", "y = r*theta"])]
    doc["moments"] = {"yoyo": rng.choice(["C", "P", "ICR"])}
    doc["equations"] = ["m*y'' = m*g - T", "1/2*m*r^2*theta'' = T*r"]
    doc["answers"] = {"y''": "2/3*g", "T": "m*g/3"}
    if rng.random() < 0.3:
        doc["initial"] = {"theta": "0", "theta'": "0"}
        doc["equations"].append("1/2*m*y'^2 + 1/4*m*r^2*theta'^2 - m*g*y = 0")
    return doc


def cartesian_pendulum(rng: random.Random) -> Doc:
    """A bob on a string in Cartesian coordinates: a constraint that is not linear in any
    coordinate (``x^2 + y^2 = L^2``, kept implicitly)."""
    doc: Doc = {"title": "Pendulum in x and y", "given": {"m": "kg", "L": "m", "g": "m/s^2"}}
    doc["coordinates"] = {"x": "m", "y": "m"}
    doc["points"] = {"O": [0, 0], "P": ["x", "y"]}
    doc["bodies"] = {"bob": {"mass": "m", "center": "P"}}
    doc["forces"] = {"string": {"body": "bob", "vector": ["-T*x/L", "-T*y/L"]}}
    weight_or_gravity(doc, rng, "bob", "0", "-g")
    doc["unknowns"] = ["T"]
    doc["constraints"] = [rng.choice(["x^2 + y^2 = L^2", "x*x' + y*y' = 0", "sqrt(x^2 + y^2) = L"])]
    doc["equations"] = ["m*x'' = -T*x/L", "m*y'' = -T*y/L - m*g"]
    if rng.random() < 0.3:
        doc["instant"] = {"x": "0", "x'": "0"}
    return doc


WIRES = [  # the wire's height y(x), its slope y' and its curvature y''
    ("x^2/(2*a)", "x/a", "1/a"),
    ("-sqrt(a^2 - x^2)", "x/sqrt(a^2 - x^2)", "a^2/(a^2 - x^2)^(3/2)"),
    ("a*exp(x/a)", "exp(x/a)", "exp(x/a)/a"),
    ("abs(x)", "x/abs(x)", "0"),
    ("x^(3/2)/sqrt(a)", "3/2*sqrt(x/a)", "3/(4*sqrt(a*x))"),
    ("a*cos(x/a)", "-sin(x/a)", "-cos(x/a)/a"),
]


def bead_on_wire(rng: random.Random) -> Doc:
    """A bead on a parabolic wire: a slider whose normal turns with the coordinate."""
    doc: Doc = {"title": "Bead on a wire", "given": {"m": "kg", "a": "m", "g": "m/s^2"}}
    doc["coordinates"] = {"x": "m"}
    shape, slope, curvature = rng.choice(WIRES)
    s, k = wrap(slope), wrap(curvature)
    doc["points"] = {"P": ["x", shape]}
    doc["bodies"] = {"bead": {"mass": "m", "center": "P"}}
    doc["forces"] = {"wire": {"body": "bead", "vector": [f"-N*{wrap(slope)}", "N"]}}
    weight_or_gravity(doc, rng, "bead", "0", "-g")
    doc["unknowns"] = ["N"]
    if rng.random() < 0.5:
        slider = {"body": "bead", "at": "P", "kind": "slider", "normal": [f"-{wrap(slope)}", 1]}
        doc["contacts"] = {"wire": slider}
    doc["equations"] = [f"m*x'' = -N*{s}", f"m*({k}*x'^2 + {s}*x'') = N - m*g"]
    doc["answers"] = {"x''": f"-(g + {k}*x'^2)*{s}/(1 + {s}^2)"}
    if rng.random() < 0.4:
        doc["instant"] = {"x": rng.choice(["0", "a", "sqrt(3)"]), "x'": "0"}
    return doc


def driven_cart(rng: random.Random) -> Doc:
    """A pendulum on a cart whose motion is prescribed by a constraint in ``t``."""
    doc = cart_pendulum(rng)
    doc["title"] = "Pendulum on a driven cart"
    doc["given"].update({"A": "m", "w": "rad/s"})
    doc["forces"]["drive"] = {"body": "cart", "vector": ["Fd", 0]}
    doc["unknowns"].append("Fd")
    doc["constraints"] = [rng.choice(["X = A*sin(w*t)", "X' = A*w*cos(w*t)"])]
    doc["equations"][0] = doc["equations"][0].replace("-Px", "Fd - Px")
    return doc


def statics(rng: random.Random) -> Doc:
    """A ladder at rest against a wall at a fixed angle: no coordinates at all, only
    unknown forces (equilibrium)."""
    angle = rng.choice(["pi/3", "pi/4", "atan(2)", "1", "0.9"])
    doc: Doc = {"title": "Ladder in equilibrium", "given": {"m": "kg", "L": "m", "g": "m/s^2"}}
    doc["points"] = {
        "A": [f"L*cos({angle})", 0],
        "B": [0, f"L*sin({angle})"],
        "C": [f"L/2*cos({angle})", f"L/2*sin({angle})"],
    }
    doc["bodies"] = {"ladder": {"mass": "m", "center": "C", "inertia": "m*L^2/12"}}
    doc["bodies"]["ladder"]["angle"] = f"pi - {angle}"
    doc["forces"] = {
        "floor": {"body": "ladder", "at": "A", "vector": ["-F", "NA"]},
        "wall": {"body": "ladder", "at": "B", "vector": ["NB", 0]},
    }
    doc["gravity"] = [0, "-g"]
    doc["unknowns"] = ["F", "NA", "NB"]
    doc["moments"] = {"ladder": rng.choice(["A", "B", "C"])}
    doc["equations"] = ["F = NB", "NA = m*g", f"NB*L*sin({angle}) = m*g*L/2*cos({angle})"]
    doc["answers"] = {"F": f"m*g/(2*tan({angle}))", "NA": "m*g"}
    if rng.random() < 0.3:
        doc["coordinates"] = {}
    return doc


def chain(rng: random.Random) -> Doc:
    """An n-link pendulum of point masses (n up to 7): a large scene for the time limits."""
    n = rng.randint(2, 7)
    doc: Doc = {"title": f"{n}-link pendulum", "given": {"m": "kg", "L": "m", "g": "m/s^2"}}
    doc["coordinates"] = {f"q{i}": "rad" for i in range(1, n + 1)}
    doc["points"] = {"O": [0, 0]}
    xs, ys = "", ""
    for i in range(1, n + 1):
        xs += f" + L*sin(q{i})"
        ys += f" - L*cos(q{i})"
        doc["points"][f"P{i}"] = [xs.removeprefix(" + "), ys.strip()]
    doc["bodies"] = {f"bob{i}": {"mass": "m", "center": f"P{i}"} for i in range(1, n + 1)}
    doc["forces"] = {}
    for i in range(1, n + 1):
        ux, uy = f"sin(q{i})", f"cos(q{i})"
        doc["forces"][f"rod{i}"] = {"body": f"bob{i}", "vector": [f"-T{i}*{ux}", f"T{i}*{uy}"]}
        if i < n:
            doc["forces"][f"rod{i}_back"] = {
                "body": f"bob{i}",
                "vector": [f"T{i + 1}*sin(q{i + 1})", f"-T{i + 1}*cos(q{i + 1})"],
            }
    doc["gravity"] = [0, "-g"]
    doc["unknowns"] = [f"T{i}" for i in range(1, n + 1)]
    doc["equations"] = [f"m*L*q{n}'' = -m*g*sin(q{n})"]
    if rng.random() < 0.4:
        doc["instant"] = {f"q{i}": "0" for i in range(1, n + 1)}
    return doc


EULER_313 = [["z", "psi"], ["x", "theta"], ["z", "phi"]]
BODY_SPEEDS = {
    "w1": "psi'*sin(theta)*sin(phi) + theta'*cos(phi)",
    "w2": "psi'*sin(theta)*cos(phi) - theta'*sin(phi)",
    "w3": "psi'*cos(theta) + phi'",
}


def inertia_3d(rng: random.Random, a: str, c: str) -> list[Any]:
    """An axisymmetric inertia, principal or as a full tensor."""
    if rng.random() < 0.6:
        return [a, a, c]
    return [[a, 0, 0], [0, a, 0], [0, 0, c]]


def torque_free(rng: random.Random) -> Doc:
    """A torque-free axisymmetric body in 3-1-3 Euler angles, with body-frame speeds."""
    doc: Doc = {"title": "Torque-free body", "given": {"m": "kg", "A": "kg*m^2", "C3": "kg*m^2"}}
    doc["dimension"] = 3
    doc["coordinates"] = {"psi": "rad", "theta": "rad", "phi": "rad"}
    doc["frames"] = {"B": {"rotations": copy.deepcopy(EULER_313)}}
    doc["speeds"] = dict(BODY_SPEEDS)
    doc["points"] = {"G": [0, 0, 0]}
    doc["bodies"] = {
        "body": {"mass": "m", "center": "G", "frame": "B", "inertia": inertia_3d(rng, "A", "C3")}
    }
    doc["equations"] = [
        "A*w1' + (C3 - A)*w2*w3 = 0",
        "A*w2' + (A - C3)*w3*w1 = 0",
        "C3*w3' = 0",
    ]
    if rng.random() < 0.3:
        doc["instant"] = {"theta": "pi/2", "theta'": "0"}
    return doc


def heavy_top(rng: random.Random) -> Doc:
    """A heavy top on a fixed tip: inertia about the tip (``about: O``) or about C."""
    doc: Doc = {"title": "Heavy top"}
    doc["given"] = {"m": "kg", "l": "m", "g": "m/s^2", "A0": "kg*m^2", "C3": "kg*m^2"}
    doc["coordinates"] = {"psi": "rad", "theta": "rad", "phi": "rad"}
    doc["frames"] = {"B": {"rotations": copy.deepcopy(EULER_313)}}
    doc["speeds"] = dict(BODY_SPEEDS)
    doc["points"] = {"O": [0, 0, 0], "C": {"from": "O", "in": "B", "components": [0, 0, "l"]}}
    top: Doc = {"mass": "m", "center": "C", "frame": "B"}
    if rng.random() < 0.6:
        top.update({"inertia": inertia_3d(rng, "A0", "C3"), "about": "O"})
    else:
        top["inertia"] = inertia_3d(rng, "A0 - m*l^2", "C3")
    doc["bodies"] = {"top": top}
    doc["forces"] = {"tip": {"body": "top", "at": "O", "vector": ["Rx", "Ry", "Rz"]}}
    doc["gravity"] = [0, 0, "-g"]
    doc["unknowns"] = ["Rx", "Ry", "Rz"]
    doc["moments"] = {"top": rng.choice(["O", "C"])}
    doc["equations"] = [
        "A0*w1' + (C3 - A0)*w2*w3 = m*g*l*sin(theta)*cos(phi)",
        "A0*w2' + (A0 - C3)*w3*w1 = -m*g*l*sin(theta)*sin(phi)",
        "C3*w3' = 0",
        "Rz - m*g = m*l*(-sin(theta)*theta'' - cos(theta)*theta'^2)",
    ]
    if rng.random() < 0.4:
        doc["instant"] = rng.choice([{"theta'": "0"}, {"theta": "pi/6", "phi": "0"}])
    return doc


def spinner(rng: random.Random) -> Doc:
    """A rotor turned about a fixed axis (axis–angle frame), driven by a 3D couple."""
    axis = rng.choice([[0, 0, 1], [0, 0, 2], [1, 1, 0], ["0", "0", "sqrt(2)"]])
    doc: Doc = {"title": "Rotor on a fixed axis", "dimension": 3}
    doc["given"] = {"m": "kg", "A": "kg*m^2", "C3": "kg*m^2", "g": "m/s^2", "tau": "N*m"}
    doc["coordinates"] = {"theta": "rad"}
    doc["frames"] = {"B": {"axis": axis, "angle": "theta"}}
    doc["points"] = {"O": [0, 0, 0]}
    doc["bodies"] = {
        "rotor": {"mass": "m", "center": "O", "frame": "B", "inertia": inertia_3d(rng, "A", "C3")}
    }
    doc["forces"] = {"bearing": {"body": "rotor", "at": "O", "vector": ["Rx", "Ry", "Rz"]}}
    doc["couples"] = {
        "motor": {"body": "rotor", "moment": {"in": "B", "components": [0, 0, "tau"]}},
        "hold": {"body": "rotor", "moment": ["Mx", "My", 0]},
    }
    doc["gravity"] = [0, 0, "-g"]
    doc["unknowns"] = ["Rx", "Ry", "Rz", "Mx", "My"]
    doc["equations"] = ["C3*theta'' = tau", "Rx = 0", "Ry = 0", "Rz = m*g", "Mx = 0", "My = 0"]
    doc["answers"] = {"theta''": "tau/C3"}
    return doc


def coin(rng: random.Random) -> Doc:
    """A coin rolling on a table (3D rolling contact; the slowest shipped problem)."""
    doc: Doc = {"title": "Rolling coin", "given": {"m": "kg", "R": "m", "g": "m/s^2"}}
    doc["coordinates"] = {"x": "m", "y": "m", "psi": "rad", "theta": "rad", "phi": "rad"}
    doc["frames"] = {
        "A": {"rotations": [["z", "psi"]]},
        "L": {"parent": "A", "rotations": [["x", "theta"]]},
        "B": {"parent": "L", "rotations": [["y", "phi"]]},
    }
    doc["points"] = {
        "C": ["x", "y", "R*cos(theta)"],
        "P": {"from": "C", "in": "L", "components": [0, 0, "-R"]},
    }
    doc["bodies"] = {
        "coin": {
            "mass": "m",
            "center": "C",
            "frame": "B",
            "inertia": ["m*R^2/4", "m*R^2/2", "m*R^2/4"],
        }
    }
    doc["forces"] = {"table": {"body": "coin", "at": "P", "vector": ["Fx", "Fy", "Fz"]}}
    doc["gravity"] = [0, 0, "-g"]
    doc["unknowns"] = ["Fx", "Fy", "Fz"]
    doc["contacts"] = {"table": {"body": "coin", "at": "P", "kind": "rolling"}}
    doc["moments"] = {"coin": "C"}
    doc["equations"] = [
        "Fx = m*x''",
        "Fy = m*y''",
        "Fz - m*g = m*R*(-sin(theta)*theta'' - cos(theta)*theta'^2)",
    ]
    if rng.random() < 0.5:
        doc["instant"] = {"theta": "0", "theta'": "0"}
    return doc


Family = Callable[[random.Random], Doc]
FAMILIES: dict[str, tuple[Family, int]] = {  # name -> (builder, weight)
    "particle_incline": (particle_incline, 10),
    "projectile": (projectile, 6),
    "rolling_flat": (rolling_flat, 12),
    "rolling_curved": (rolling_curved, 12),
    "pendulum": (pendulum, 10),
    "rotating_rod": (rotating_rod, 6),
    "bead_hoop": (bead_hoop, 5),
    "cart_pendulum": (cart_pendulum, 6),
    "coupled_blocks": (coupled_blocks, 6),
    "atwood": (atwood, 6),
    "disk_on_plank": (disk_on_plank, 5),
    "double_pendulum": (double_pendulum, 5),
    "ladder": (ladder, 6),
    "yoyo": (yoyo, 5),
    "torque_free": (torque_free, 3),
    "heavy_top": (heavy_top, 3),
    "spinner": (spinner, 4),
    "coin": (coin, 1),
    "cartesian_pendulum": (cartesian_pendulum, 5),
    "bead_on_wire": (bead_on_wire, 5),
    "driven_cart": (driven_cart, 4),
    "statics": (statics, 4),
    "chain": (chain, 3),
}


# ---------------------------------------------------------------------------
# Dressing a valid scene: expressions, values, numbers, optional keys
# ---------------------------------------------------------------------------


def odd_bodies(doc: Doc, rng: random.Random) -> None:
    """Bodies a checker must survive: no mass, no inertia, a mass that varies, an unknown
    inside a force's function, an unknown in the geometry."""
    bodies = doc.get("bodies")
    if not isinstance(bodies, dict) or not bodies:
        return
    name = rng.choice(list(bodies))
    body = bodies[name]
    coordinates = coordinate_names(doc)
    unknowns = doc.get("unknowns") or ["1"]
    choice = rng.randrange(8)
    if choice == 0:
        body["mass"] = rng.choice(["0", "0*m", "-1", "1e-300", "1e300"])
    elif choice == 1 and "inertia" in body and not isinstance(body["inertia"], list):
        body["inertia"] = rng.choice(["0", "-m", "1e-300", f"{body['inertia']}*0"])
    elif choice == 2 and coordinates:
        body["mass"] = f"{wrap(str(body['mass']))}*(1 + {rng.choice(coordinates)}^2)"
    elif choice == 3:
        force = rng.choice(list(doc.get("forces", {}).values()) or [{}])
        vector = force.get("vector")
        if isinstance(vector, list) and vector:
            u = rng.choice(unknowns)
            f = rng.choice([f"sin({u})", f"abs({u})", f"exp({u})", f"sqrt({u})", f"1/{u}"])
            vector[rng.randrange(len(vector))] = f
    elif choice == 4:
        points = doc.get("points")
        if isinstance(points, dict) and points:
            p = rng.choice(list(points))
            if isinstance(points[p], list):
                points[p][0] = f"{points[p][0]} + 0*{rng.choice(unknowns)}"
    elif choice == 5 and rng.random() < 0.5:
        points = doc.get("points")
        if isinstance(points, dict) and points:  # a scene far too large to draw
            p = rng.choice(list(points))
            if isinstance(points[p], list):
                points[p][0] = f"{wrap(str(points[p][0]))}*{rng.choice(['1e300', 'exp(1000)'])}"
    elif choice == 5:
        points = doc.setdefault("points", {})
        lists = [p for p in points.values() if isinstance(p, list)]
        points["Z"] = [0] * (len(lists[0]) if lists else 2)
        body["center"] = "Z"
    elif choice == 6:
        body["mass"] = f"{wrap(str(body['mass']))}*(1 + t)"
    elif coordinates:  # a rate where a position belongs (angle: theta', a point at x')
        q = rng.choice(coordinates)
        if isinstance(body.get("angle"), str):
            body["angle"] = f"{body['angle']} + {q}'"
        elif isinstance(doc.get("points"), dict) and isinstance(
            doc["points"].get(body["center"]), list
        ):
            doc["points"][body["center"]][0] = f"{doc['points'][body['center']][0]} + {q}'"


def given_names(doc: Doc) -> list[str]:
    given = doc.get("given")
    return list(given) if isinstance(given, dict) else []


def coordinate_names(doc: Doc) -> list[str]:
    coords = doc.get("coordinates")
    return list(coords) if isinstance(coords, dict | list) else []


def dress_scene(doc: Doc, rng: random.Random) -> None:
    """Rewrite equations, answers and force components without changing (most of) them."""
    names = given_names(doc)
    unknowns = [u for u in doc.get("unknowns", []) if isinstance(u, str)]
    equations = doc.get("equations", [])
    for i, eq in enumerate(equations):
        if rng.random() < 0.35:
            eq = dress_equation(eq, rng, names)
        if rng.random() < 0.12:
            eq = spoil_equation(eq, rng, unknowns, names)
        equations[i] = eq
    if equations and rng.random() < 0.1:
        equations.pop(rng.randrange(len(equations)))
    if equations and rng.random() < 0.08:
        equations.append(rng.choice(equations))
    for quantity, value in list(doc.get("answers", {}).items()):
        choice = rng.random()
        if choice < 0.2:
            doc["answers"][quantity] = dress(value, rng, names)
        elif choice < 0.3:
            doc["answers"][quantity] = f"-{wrap(value)}"
        elif choice < 0.35:
            doc["answers"][quantity] = f"{wrap(value)}*{rng.choice(SCALES)}"
    odd_equations_and_answers(doc, rng)
    for force in doc.get("forces", {}).values():
        vector = force.get("vector")
        if isinstance(vector, dict):
            vector = vector.get("components")
        if isinstance(vector, list) and rng.random() < 0.15:
            i = rng.randrange(len(vector))
            if rng.random() < 0.8:
                vector[i] = dress(str(vector[i]), rng, names)
            elif unknowns:  # an unknown entering a force nonlinearly
                vector[i] = f"{vector[i]} + {rng.choice(unknowns)}^2"


def odd_equations_and_answers(doc: Doc, rng: random.Random) -> None:
    """What students also hand in: an equation that is not one, a vacuous or kinematic one,
    an answer for a rate or for something that is no unknown, a decimal answer."""
    coordinates = coordinate_names(doc)
    q = rng.choice(coordinates) if coordinates else "x"
    equations = doc.setdefault("equations", [])
    if rng.random() < 0.1:
        odd = [f"{q}'' = {q}''", f"m*{q}''", f"{q}' = {q}'", "0 = 0", f"{q}'' = 1 = 2"]
        odd += [f"{q} = {q} + t", f"{q}'^2 = 2*{q}'*{q}'/2", "t = 0", f"{q}'' = 0.3333333*{q}''*3"]
        equations.append(rng.choice(odd))
    answers = doc.setdefault("answers", {})
    if rng.random() < 0.1:
        quantity = rng.choice([f"{q}'", q, "Q", q + "'" * 3, "t", f"{q}''"])
        answers[quantity] = rng.choice(["0", "1.5", "0.6667*g", "g/3", "t", "1e300", f"{q}''"])
    if not answers:
        del doc["answers"]
    if not equations:
        del doc["equations"]


def add_values(doc: Doc, rng: random.Random) -> None:
    """Give some constants values (long form), now and then absurd ones."""
    given = doc.get("given")
    if not isinstance(given, dict):
        return
    for name in list(given):
        if rng.random() < 0.3:
            pool = NUMBERS if rng.random() < 0.97 else [*HUGE_NUMBERS, "0", "-1"]
            given[name] = {"unit": given[name], "value": rng.choice(pool)}


EXPRESSION_KEYS = (
    "mass",
    "inertia",
    "angle",
    "vector",
    "components",
    "moment",
    "stiffness",
    "damping",
    "natural_length",
    "length",
    "lengths",
    "mu",
    "normal",
    "slip",
    "axis",
    "rotations",
    "gravity",
    "points",
    "speeds",
    "equations",
    "constraints",
    "answers",
    "instant",
    "initial",
)


def substitute(value: Any, pattern: re.Pattern[str], number: str) -> Any:
    """``value`` (a string or nested lists and mappings of them) with a name replaced."""
    if isinstance(value, str):
        return pattern.sub(number, value)
    if isinstance(value, list):
        return [substitute(v, pattern, number) for v in value]
    if isinstance(value, dict):
        return {k: substitute(v, pattern, number) for k, v in value.items()}
    return value


def numberize(doc: Doc, rng: random.Random) -> None:
    """Numbers in place of some given constants (``mass: 2``, ``[0, -19.62]``)."""
    given = doc.get("given")
    if not isinstance(given, dict):
        return
    for name in list(given):
        if rng.random() < 0.5:
            continue
        number = "9.81" if name == "g" and rng.random() < 0.7 else rng.choice(NUMBERS)
        pattern = re.compile(rf"(?<![A-Za-z0-9_']){re.escape(name)}(?![A-Za-z0-9_(])")
        replacement = wrap(number).replace("\\", "\\\\")
        del given[name]
        walk_expressions(doc, lambda v, p=pattern, r=replacement: substitute(v, p, r))
    if not given:
        del doc["given"]


def walk_expressions(node: Any, change: Callable[[Any], Any], key: str = "") -> Any:
    """Apply ``change`` to every value under an expression key (in place where possible)."""
    if isinstance(node, dict):
        for k in list(node):
            if k in EXPRESSION_KEYS and k != "points":
                node[k] = change(node[k])
            elif k == "points" and isinstance(node[k], dict):
                for p, v in node[k].items():
                    node[k][p] = (
                        change(v)
                        if not isinstance(v, dict)
                        else {**v, "components": change(v.get("components"))}
                    )
            elif k not in ("given", "coordinates", "unknowns", "title", "draw", "moments"):
                walk_expressions(node[k], change, k)
    elif isinstance(node, list):
        for item in node:
            walk_expressions(item, change, key)
    return node


def add_draw(doc: Doc, rng: random.Random) -> None:
    """``draw:`` with a configuration, rarely with numbers float() takes but a picture
    cannot use (nan, inf, 1e308)."""
    names = coordinate_names(doc) + given_names(doc)
    if not names:
        return
    odd = ["nan", "inf", "-inf", "1e308", "-1e308", "1e-320", "1_000", " 2 "]
    draw = {}
    for name in rng.sample(names, k=min(len(names), rng.randint(1, 3))):
        draw[name] = (
            rng.choice(odd)
            if rng.random() < 0.08
            else rng.choice(["0.6", "1.5", "0", "-2", "1e3", "3.14159", "1"])
        )
    doc["draw"] = draw


def add_optional_keys(doc: Doc, rng: random.Random) -> None:
    """The keys of docs/format.md no family needs: draw, tolerance, student, rubric, lint."""
    if rng.random() < 0.3:
        add_draw(doc, rng)
    if rng.random() < 0.1:
        doc["tolerance"] = rng.choice(["1e-2", "0.5", "0", "1e-300"])
    if rng.random() < 0.1:
        doc["student"] = rng.choice(["ada.lovelace", "Émilie du Châtelet", "s123"])
    if rng.random() < 0.05:
        doc["rubric"] = {"force": 1, "dof": 1, "equation": 2, "answer": 2, "partial": {"sign": 0.5}}
    if rng.random() < 0.1:
        doc["lint"] = {"disable": ["no-answers", "unused-symbol"]}
    if rng.random() < 0.1:
        doc["title"] = rng.choice(
            ["", "θ̈ — ünïcödé ☃", "x" * 300, "<b>&amp;</b> ]]>", "on", "<script>x</script>"]
            + ["[/bold] [red", "a\x07b\x1b[31m", "# `` * _ |", "\ud7ff\ufffd"]
        )


# ---------------------------------------------------------------------------
# Mutations: what makes a file invalid (or merely strange)
# ---------------------------------------------------------------------------

HOSTILE = [
    "",
    " ",
    "\x00",
    "θ''",
    "1e999",
    "nan",
    "inf",
    "-0",
    "9^9^9",
    "(" * 60 + "x" + ")" * 60,
    "x'''",
    "sin(",
    "on",
    "~",
    "a" * 2100,
    "10^4000",
    "__import__('os')",
    "1/0",
    "0^-1",
    "log(0)",
    "sqrt(-1)",
    "atan2(0, 0)",
    "acos(2)",
    "t",
    "pi",
    "x'' = x''",
    "==",
    "=",
    "☃",
    "\u202egnp.exe",
    "m*g*" * 400 + "1",
    "exp(exp(exp(exp(10))))",
    "sin(" * 39 + "1" + ")" * 39,
    "2^64",
    "(-8)^(1/3)",
    "0^0",
    "tan(pi/2)",
    "1e-300^64",
    "N'",
    "ICR",
    "x'' = 1 = 2",
    "θ₁",
    "m g",
    "abs(x'')",
    "exp(1000)",
    "1e300*1e300",
    "-exp(700)*exp(700)",
    "<script>alert(1)</script>",
    "[/bold]",
    "x\x01y",
]
REFERENCE_KEYS = ("body", "center", "at", "anchor", "frame", "parent", "in", "from", "about")


def all_paths(node: Any, prefix: Path_ = ()) -> list[Path_]:
    """Every path to a node under ``node`` (not the root itself), depth first."""
    out: list[Path_] = []
    items = (
        node.items()
        if isinstance(node, dict)
        else enumerate(node)
        if isinstance(node, list)
        else ()
    )
    for k, v in items:
        out.append((*prefix, k))
        out += all_paths(v, (*prefix, k))
    return out


def get_at(doc: Any, path: Path_) -> Any:
    for k in path:
        doc = doc[k]
    return doc


def set_at(doc: Any, path: Path_, value: Any) -> None:
    get_at(doc, path[:-1])[path[-1]] = value


def delete_at(doc: Any, path: Path_) -> None:
    parent = get_at(doc, path[:-1])
    del parent[path[-1]]


def declared_names(doc: Doc) -> list[str]:
    """Names a reference could point at, right or wrong."""
    names: list[str] = ["N", "ICR", "C", "nobody", "", "x", "block"]
    for key in ("bodies", "points", "frames", "given", "coordinates", "forces"):
        section = doc.get(key)
        if isinstance(section, dict | list):
            names += [str(k) for k in section]
    return names


def mutate_delete(doc: Doc, rng: random.Random) -> str:
    path = rng.choice(all_paths(doc))
    delete_at(doc, path)
    return f"delete {path}"


def mutate_type(doc: Doc, rng: random.Random) -> str:
    path = rng.choice(all_paths(doc))
    old = get_at(doc, path)
    new = rng.choice(
        [
            [old],
            {"x": old},
            None,
            True,
            0,
            1.5,
            -7,
            [],
            {},
            str(old),
            [[old, old]],
            {"components": old},
        ]
    )
    set_at(doc, path, new)
    return f"retype {path} -> {type(new).__name__}"


def mutate_reference(doc: Doc, rng: random.Random) -> str:
    paths = [
        p
        for p in all_paths(doc)
        if (p[-1] in REFERENCE_KEYS and isinstance(get_at(doc, p), str))
        or (len(p) >= 2 and p[-2] in ("between", "over", "at") and isinstance(p[-1], int))
        or (len(p) == 2 and p[0] == "moments")
    ]
    if not paths:
        return mutate_delete(doc, rng)
    path = rng.choice(paths)
    name = rng.choice(declared_names(doc))
    set_at(doc, path, name)
    return f"reference {path} -> {name!r}"


def mutate_string(doc: Doc, rng: random.Random) -> str:
    paths = [p for p in all_paths(doc) if isinstance(get_at(doc, p), str | int | float)]
    if not paths:
        return mutate_delete(doc, rng)
    path = rng.choice(paths)
    hostile = rng.choice(HOSTILE)
    set_at(doc, path, hostile if rng.random() < 0.7 else f"{get_at(doc, path)} + {hostile}")
    return f"hostile {path}"


def mutate_duplicate(doc: Doc, rng: random.Random) -> str:
    """A second entry copied from another (a clash of names, two forces at one point)."""
    sections = [k for k in ("bodies", "forces", "points", "unknowns", "equations") if doc.get(k)]
    if not sections:
        return mutate_delete(doc, rng)
    key = rng.choice(sections)
    section = doc[key]
    if isinstance(section, dict):
        name = rng.choice(list(section))
        section[rng.choice([f"{name}2", name.upper(), "x", "m", "N"])] = copy.deepcopy(
            section[name]
        )
    elif isinstance(section, list):
        section.append(rng.choice(section + declared_names(doc)))
    return f"duplicate in {key}"


def mutate_rename(doc: Doc, rng: random.Random) -> str:
    """A declared name made to clash with another kind (an unknown named like a constant)."""
    unknowns = doc.get("unknowns")
    names = given_names(doc) + coordinate_names(doc) + ["t", "pi", "sin", "ICR", "N"]
    if isinstance(unknowns, list) and unknowns:
        unknowns[rng.randrange(len(unknowns))] = rng.choice(names)
        return "rename an unknown"
    return mutate_type(doc, rng)


MUTATIONS: list[Callable[[Doc, random.Random], str]] = [
    mutate_delete,
    mutate_type,
    mutate_reference,
    mutate_string,
    mutate_duplicate,
    mutate_rename,
]


def mutate(doc: Doc, rng: random.Random) -> list[str]:
    """One to three mutations, each described."""
    done = []
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        if not all_paths(doc):
            break
        done.append(rng.choice(MUTATIONS)(doc, rng))
    return done


# ---------------------------------------------------------------------------
# Rendering and the entry point
# ---------------------------------------------------------------------------


def render(doc: Doc, rng: random.Random | None = None) -> str:
    """The document as YAML: flow style for short collections (like the shipped problems)
    or block style throughout."""
    flow = None if rng is None or rng.random() < 0.8 else False
    return yaml.safe_dump(
        doc, sort_keys=False, allow_unicode=True, default_flow_style=flow, width=10**6
    )


def pick_family(rng: random.Random) -> str:
    names = list(FAMILIES)
    return rng.choices(names, weights=[FAMILIES[n][1] for n in names])[0]


def generate_case(seed: int, mutation_rate: float = 0.25, family: str | None = None) -> Case:
    """The problem file named by ``seed``; mutated with probability ``mutation_rate``."""
    rng = random.Random(seed)
    name = family or pick_family(rng)
    doc = FAMILIES[name][0](rng)
    dress_scene(doc, rng)
    if rng.random() < 0.1:
        odd_bodies(doc, rng)
    if rng.random() < 0.15:
        numberize(doc, rng)
    if rng.random() < 0.25:
        add_values(doc, rng)
    add_optional_keys(doc, rng)
    case = Case(seed, name, doc, copy.deepcopy(doc))
    if rng.random() < mutation_rate:
        case.mutations = mutate(doc, rng)
    case.text = render(doc, rng)
    return case


def generate(seed: int, n: int, mutation_rate: float = 0.25) -> list[Case]:
    """N cases; case ``i`` is ``generate_case(seed * 1_000_003 + i)``."""
    return [generate_case(seed * 1_000_003 + i, mutation_rate) for i in range(n)]
