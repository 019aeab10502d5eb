"""The n-link pendulum family: n uniform rods, pinned end to end, absolute angles.

    python benchmarks/pendulum.py 4 > four-links.yaml

Link i (length L, mass m, angle theta_i from the downward vertical) gets the
pin force [X_i, Y_i] from the link above and [-X_{i+1}, -Y_{i+1}] from the one
below; the student equations are the hand-derived ΣF = m·a_C and ΣM_C = I_C·α.
"""

from __future__ import annotations

import sys


def acceleration(i: int) -> tuple[str, str]:
    """The centre acceleration of link i, as text: each joint above adds L, the link L/2."""
    xs, ys = [], []
    for k in range(1, i + 1):
        c = "L" if k < i else "L/2"
        t = f"theta{k}"
        xs.append(f"{c}*(cos({t})*{t}'' - sin({t})*{t}'^2)")
        ys.append(f"{c}*(sin({t})*{t}'' + cos({t})*{t}'^2)")
    return " + ".join(xs), " + ".join(ys)


def position(i: int, last: str) -> str:
    """[x, y] of a point on link i: the joints above it, then ``last`` along link i."""
    x = [f"L*sin(theta{k})" for k in range(1, i)] + ([f"{last}*sin(theta{i})"] if last else [])
    y = [f"L*cos(theta{k})" for k in range(1, i)] + ([f"{last}*cos(theta{i})"] if last else [])
    return f"[{' + '.join(x) or '0'}, {'-' + ' - '.join(y) if y else '0'}]"


def pendulum(n: int) -> str:
    """A problem file for the n-link pendulum, with its correct equations."""
    out = [
        f"title: {n}-link pendulum (absolute angles)",
        "given: {m: kg, L: m, g: m/s^2}",
        "coordinates: {" + ", ".join(f"theta{i}: rad" for i in range(1, n + 1)) + "}",
        "points:",
    ]
    for i in range(1, n + 1):
        out.append(f"  J{i}: {position(i, '')}")
        out.append(f"  C{i}: {position(i, 'L/2')}")
    out.append("bodies:")
    out += [
        f"  link{i}: {{mass: m, center: C{i}, inertia: m*L^2/12, angle: theta{i}}}"
        for i in range(1, n + 1)
    ]
    out.append("forces:")
    for i in range(1, n + 1):
        out.append(f"  pin{i}: {{body: link{i}, at: J{i}, vector: [X{i}, Y{i}]}}")
        if i > 1:
            out.append(
                f"  pin{i}_reaction: {{body: link{i - 1}, at: J{i}, vector: [-X{i}, -Y{i}]}}"
            )
    out.append("gravity: [0, -g]")
    out.append("unknowns: [" + ", ".join(f"X{i}, Y{i}" for i in range(1, n + 1)) + "]")
    out.append("moments: {" + ", ".join(f"link{i}: C" for i in range(1, n + 1)) + "}")
    out.append("equations:")
    for i in range(1, n + 1):
        ax, ay = acceleration(i)
        below_x = f" - X{i + 1}" if i < n else ""
        below_y = f" - Y{i + 1}" if i < n else ""
        sum_x = f"X{i} + X{i + 1}" if i < n else f"X{i}"
        sum_y = f"Y{i} + Y{i + 1}" if i < n else f"Y{i}"
        out.append(f"  - X{i}{below_x} = m*({ax})")
        out.append(f"  - Y{i}{below_y} - m*g = m*({ay})")
        out.append(
            f"  - -L/2*(sin(theta{i})*({sum_y}) + cos(theta{i})*({sum_x})) = m*L^2/12*theta{i}''"
        )
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    sys.stdout.write(pendulum(int(sys.argv[1]) if len(sys.argv) > 1 else 2))
